/* sr_bindings_soccer.c: the binding table of the soccer domain (id 1).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `seamless bindings (make bindings)`.
 * generator: seamless_codegen.bindings 1, plan ABI 1
 * source: offline/domains/soccer/bindings.json, sha256 e667eb23477b8ab0044e82f30900e3b221a8fbe1f0999002372d37327a6912bc */

#include "sr_bindings.h"

#if SR_PLAN_ABI != 1
#error "plan ABI mismatch: regenerate with seamless bindings (make bindings) (sr_bindings_soccer.c was generated for plan ABI 1)"
#endif

static const char *const kinds[1] = {
    "pose", /* kind 0 */
};

static const sr_plan_operator_t ops[2] = {
    { /* operator 0: (approachBall ?from ?to) -> approachBall */
        .name = "approachBall", .action_type = 2, .arity = 2,
        .arg_kind = {0, 0, 0, 0},
        .n_params = 8,
        .params = {
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* x */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* y */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* phi */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* vtra */
            {.source = 1, .arg = 1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* xg */
            {.source = 1, .arg = 1, .coord = 1, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* yg */
            {.source = 2, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = -0x1.921fb54442d18p+1, .hi = 0x1.921fb54442d18p+1, .at_end = 0, .end_value = 0x0.0p+0}, /* phig */
            {.source = 2, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x1.0000000000000p+1, .at_end = 0, .end_value = 0x0.0p+0}, /* vtrag */
        },
    },
    { /* operator 1: (dribbleBall ?from ?to) -> dribbleBall */
        .name = "dribbleBall", .action_type = 3, .arity = 2,
        .arg_kind = {0, 0, 0, 0},
        .n_params = 8,
        .params = {
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* x */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* y */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* phi */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* vtra */
            {.source = 1, .arg = 1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* xg */
            {.source = 1, .arg = 1, .coord = 1, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* yg */
            {.source = 1, .arg = 1, .coord = 2, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* phig */
            {.source = 3, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* vtrag */
        },
    },
};

static const sr_plan_link_rule_t links[1] = {
    { /* precondition 0: dribbleBall (at ?from) */
        .precondition = "(at ?from)", .consumer_op = 1, .n_ranges = 1,
        .range_param = {7, 0, 0, 0},
        .range_arg = {-1, -1, -1, -1},
        .range_coord = {0, 0, 0, 0},
        .lo = {0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
        .hi = {0x1.3333333333333p-2, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
        .n_shared = 4,
        .shared_producer = {4, 5, 6, 7},
        .shared_consumer = {0, 1, 2, 3},
    },
};

const sr_plan_domain_t sr_bindings_soccer = {
    .abi = 1, .id = 1, .name = "soccer",
    .n_kinds = 1, .kind_names = kinds,
    .n_ops = 2, .ops = ops,
    .n_links = 1, .links = links,
};
