/* sr_bindings_kitchen.c: the binding table of the kitchen domain (id 3).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `seamless bindings (make bindings)`.
 * generator: seamless_codegen.bindings 1, plan ABI 1
 * source: offline/domains/kitchen/bindings.json, sha256 904af18a81c8f435c49e6f8f86a40a6bf233e98332fabfa2955eba4a4cee06f3 */

#include "sr_bindings.h"

#if SR_PLAN_ABI != 1
#error "plan ABI mismatch: regenerate with seamless bindings (make bindings) (sr_bindings_kitchen.c was generated for plan ABI 1)"
#endif

static const char *const kinds[3] = {
    "cup", /* kind 0 */
    "place", /* kind 1 */
    "table", /* kind 2 */
};

static const sr_plan_operator_t ops[3] = {
    { /* operator 0: (goToPose ?from ?to) -> goToPose */
        .name = "goToPose", .action_type = 1, .arity = 2,
        .arg_kind = {1, 1, 0, 0},
        .n_params = 8,
        .params = {
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* x */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* y */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* phi */
            {.source = 0, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x0.0p+0, .at_end = 0, .end_value = 0x0.0p+0}, /* vtra */
            {.source = 2, .arg = 1, .coord = 0, .value = 0x0.0p+0, .lo = -0x1.0000000000000p-1, .hi = 0x1.0000000000000p-1, .at_end = 0, .end_value = 0x0.0p+0}, /* xg */
            {.source = 2, .arg = 1, .coord = 1, .value = 0x0.0p+0, .lo = -0x1.0000000000000p-1, .hi = 0x1.0000000000000p-1, .at_end = 0, .end_value = 0x0.0p+0}, /* yg */
            {.source = 2, .arg = 1, .coord = 2, .value = 0x0.0p+0, .lo = -0x1.0000000000000p-1, .hi = 0x1.0000000000000p-1, .at_end = 0, .end_value = 0x0.0p+0}, /* phig */
            {.source = 2, .arg = -1, .coord = 0, .value = 0x0.0p+0, .lo = 0x0.0p+0, .hi = 0x1.0000000000000p+1, .at_end = 1, .end_value = 0x0.0p+0}, /* vtrag */
        },
    },
    { /* operator 1: (grip ?c ?t ?p) -> no controller */
        .name = "grip", .action_type = 0, .arity = 3,
        .arg_kind = {0, 2, 1, 0},
        .n_params = 0,
    },
    { /* operator 2: (put ?c ?t ?p) -> no controller */
        .name = "put", .action_type = 0, .arity = 3,
        .arg_kind = {0, 2, 1, 0},
        .n_params = 0,
    },
};

static const sr_plan_link_rule_t links[3] = {
    { /* precondition 0: goToPose (at ?from) */
        .precondition = "(at ?from)", .consumer_op = 0, .n_ranges = 0,
        .range_param = {0, 0, 0, 0},
        .range_arg = {-1, -1, -1, -1},
        .range_coord = {0, 0, 0, 0},
        .lo = {0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
        .hi = {0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
        .n_shared = 4,
        .shared_producer = {4, 5, 6, 7},
        .shared_consumer = {0, 1, 2, 3},
    },
    { /* precondition 1: grip (at ?p) */
        .precondition = "(at ?p)", .consumer_op = 1, .n_ranges = 3,
        .range_param = {4, 5, 7, 0},
        .range_arg = {2, 2, -1, -1},
        .range_coord = {0, 1, 0, 0},
        .lo = {-0x1.999999999999ap-3, -0x1.999999999999ap-3, 0x0.0p+0, 0x0.0p+0},
        .hi = {0x1.999999999999ap-3, 0x1.999999999999ap-3, 0x0.0p+0, 0x0.0p+0},
        .n_shared = 0,
        .shared_producer = {0, 0, 0, 0},
        .shared_consumer = {0, 0, 0, 0},
    },
    { /* precondition 2: put (at ?p) */
        .precondition = "(at ?p)", .consumer_op = 2, .n_ranges = 3,
        .range_param = {4, 5, 7, 0},
        .range_arg = {2, 2, -1, -1},
        .range_coord = {0, 1, 0, 0},
        .lo = {-0x1.999999999999ap-3, -0x1.999999999999ap-3, 0x0.0p+0, 0x0.0p+0},
        .hi = {0x1.999999999999ap-3, 0x1.999999999999ap-3, 0x0.0p+0, 0x0.0p+0},
        .n_shared = 0,
        .shared_producer = {0, 0, 0, 0},
        .shared_consumer = {0, 0, 0, 0},
    },
};

const sr_plan_domain_t sr_bindings_kitchen = {
    .abi = 1, .id = 3, .name = "kitchen",
    .n_kinds = 3, .kind_names = kinds,
    .n_ops = 3, .ops = ops,
    .n_links = 3, .links = links,
};
