/* sr_bindings.h: every generated binding table (sr/plan.h).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `seamless bindings (make bindings)`.
 * generator: seamless_codegen.bindings 1, plan ABI 1
 * doors: offline/domains/doors/bindings.json, sha256 ef7a84b1e3446d7109e02a260c52d8c2f8cb606bc42d4567ab2de003628ccb2a
 * kitchen: offline/domains/kitchen/bindings.json, sha256 904af18a81c8f435c49e6f8f86a40a6bf233e98332fabfa2955eba4a4cee06f3
 * soccer: offline/domains/soccer/bindings.json, sha256 e667eb23477b8ab0044e82f30900e3b221a8fbe1f0999002372d37327a6912bc */

#ifndef SR_BINDINGS_H
#define SR_BINDINGS_H

#include "sr/plan.h"

#if SR_PLAN_ABI != 1
#error "plan ABI mismatch: regenerate with seamless bindings (make bindings) (sr_bindings.h was generated for plan ABI 1)"
#endif

#define SR_BINDINGS_COUNT 3

extern const sr_plan_domain_t sr_bindings_doors;
extern const sr_plan_domain_t sr_bindings_kitchen;
extern const sr_plan_domain_t sr_bindings_soccer;

/* In the order of their domain name, then a NULL: for sr_plan_registry_init. */
extern const sr_plan_domain_t *const sr_bindings_all[SR_BINDINGS_COUNT + 1];

#endif /* SR_BINDINGS_H */
