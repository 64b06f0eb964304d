/* sr_bindings_doors.c: the binding table of the doors domain (id 2).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `seamless bindings (make bindings)`.
 * generator: seamless_codegen.bindings 1, plan ABI 1
 * source: offline/domains/doors/bindings.json, sha256 ef7a84b1e3446d7109e02a260c52d8c2f8cb606bc42d4567ab2de003628ccb2a */

#include "sr_bindings.h"

#if SR_PLAN_ABI != 1
#error "plan ABI mismatch: regenerate with seamless bindings (make bindings) (sr_bindings_doors.c was generated for plan ABI 1)"
#endif

static const char *const kinds[1] = {
    "door", /* kind 0 */
};

static const sr_plan_operator_t ops[1] = {
    { /* operator 0: (goto ?from ?to) -> goToPose */
        .name = "goto", .action_type = 1, .arity = 2,
        .arg_kind = {0, 0, 0, 0},
        .n_params = 8,
        .params = {
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* x */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* y */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* phi */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* vtra */
            {.source = 1, .arg = 1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* xg */
            {.source = 1, .arg = 1, .coord = 1, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* yg */
            {.source = 2, .arg = 1, .coord = 2, .value = 0x0.0p+0, .lo = -0x1.0000000000000p+0, .hi = 0x1.0000000000000p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* phig */
            {.source = 2, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x1.0000000000000p+1, .at_end = 1, .end_value = 0x0.0p+0}, /* vtrag */
        },
    },
};

static const sr_plan_link_rule_t links[1] = {
    { /* precondition 0: goto (at ?from) */
        .precondition = "(at ?from)", .consumer_op = 0, .n_ranges = 1,
        .range_param = {7, 0, 0, 0},
        .range_arg = {-1, -1, -1, -1},
        .range_coord = {0, 0, 0, 0},
        .lo = {0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
        .hi = {0x1.0000000000000p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
        .n_shared = 4,
        .shared_producer = {4, 5, 6, 7},
        .shared_consumer = {0, 1, 2, 3},
    },
};

const sr_plan_domain_t sr_bindings_doors = {
    .abi = 1, .id = 2, .name = "doors",
    .n_kinds = 1, .kind_names = kinds,
    .n_ops = 1, .ops = ops,
    .n_links = 1, .links = links,
};
