/* sr_bindings.c: the index of the binding tables, by domain name.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `seamless bindings (make bindings)`.
 * generator: seamless_codegen.bindings 1, plan ABI 1
 * doors: offline/domains/doors/bindings.json, sha256 ef7a84b1e3446d7109e02a260c52d8c2f8cb606bc42d4567ab2de003628ccb2a
 * kitchen: offline/domains/kitchen/bindings.json, sha256 904af18a81c8f435c49e6f8f86a40a6bf233e98332fabfa2955eba4a4cee06f3
 * soccer: offline/domains/soccer/bindings.json, sha256 e667eb23477b8ab0044e82f30900e3b221a8fbe1f0999002372d37327a6912bc */

#include "sr_bindings.h"

#if SR_PLAN_ABI != 1
#error "plan ABI mismatch: regenerate with seamless bindings (make bindings) (sr_bindings.c was generated for plan ABI 1)"
#endif

const sr_plan_domain_t *const sr_bindings_all[SR_BINDINGS_COUNT + 1] = {
    &sr_bindings_doors, /* id 2 */
    &sr_bindings_kitchen, /* id 3 */
    &sr_bindings_soccer, /* id 1 */
    0,
};
