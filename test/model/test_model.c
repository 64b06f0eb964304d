/* The evaluator on hand-made tables: the walk, the order of the dot product, clamping and
 * its flags, the floor at zero, the registry, and every malformed table refused. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sr/model.h"

/* dist <= 2 ? (a_goal <= 1 ? leaf 0 : leaf 1) : leaf 2 */
static const sr_model_node_t nodes3[5] = {
    {0, 1, 4, -1, 2.0},
    {1, 2, 3, -1, 1.0},
    {SR_MODEL_LEAF, -1, -1, 0, 0.0},
    {SR_MODEL_LEAF, -1, -1, 1, 0.0},
    {SR_MODEL_LEAF, -1, -1, 2, 0.0},
};
static const double coef3[3][6] = {
    {1.0, 0.5, 0.0, 0.0, 0.0, 0.0},
    {2.0, 0.5, 1.0, 0.0, 0.0, 0.0},
    {-3.0, 1.0, 0.0, 0.25, -1.0, 0.0},
};
static const double lo3[5] = {0.0, 0.0, -3.0, 0.0, 0.0};
static const double hi3[5] = {8.0, 3.0, 3.0, 2.0, 1.0};

static sr_model_t model3(void)
{
    sr_model_t m = {
        .abi = SR_MODEL_ABI, .action_type = 2, .action_name = "approachBall",
        .transform = SR_FEATURES_POSE_TO_POSE, .n_features = 5, .n_nodes = 5, .n_leaves = 3,
        .nodes = nodes3, .coef = &coef3[0][0], .x_min = lo3, .x_max = hi3,
    };
    return m;
}

/* model3 reduced to one leaf with coefficients c over the domain [lo, hi]. */
static sr_model_t one_leaf(const double *c, const double *lo, const double *hi)
{
    static const sr_model_node_t leaf[1] = {{SR_MODEL_LEAF, -1, -1, 0, 0.0}};
    sr_model_t m = model3();
    m.nodes = leaf;
    m.n_nodes = 1;
    m.n_leaves = 1;
    m.coef = c;
    m.x_min = lo;
    m.x_max = hi;
    return m;
}

static void test_walk(void **state)
{
    (void)state;
    const sr_model_t m = model3();
    assert_int_equal(sr_model_validate(&m), SR_OK);
    double y;
    const double a[5] = {2.0, 1.0, 0.0, 0.0, 0.0}; /* both compares at equality: left */
    assert_int_equal(sr_model_tree_eval(&m, a, &y), SR_OK);
    assert_true(y == 1.0 + 0.5 * 2.0);
    const double b[5] = {1.0, 1.5, 0.0, 0.0, 0.0};
    assert_int_equal(sr_model_tree_eval(&m, b, &y), SR_OK);
    assert_true(y == 2.0 + 0.5 + 1.5);
    const double c[5] = {4.0, 0.0, 2.0, 1.0, 0.5};
    assert_int_equal(sr_model_tree_eval(&m, c, &y), SR_OK);
    assert_true(y == -3.0 + 4.0 + 0.5 - 1.0); /* c3 a_at_goal + c4 vtra */
    assert_int_equal(sr_model_tree_eval(NULL, c, &y), SR_E_ARG);
    assert_int_equal(sr_model_tree_eval(&m, NULL, &y), SR_E_ARG);
    assert_int_equal(sr_model_tree_eval(&m, c, NULL), SR_E_ARG);
}

/* y = c0 + c1 x0 + ...: additions strictly left to right. Here that gives 1, where
 * adding the two large terms first would give 2: the order is part of the contract. */
static void test_order_of_additions(void **state)
{
    (void)state;
    static const double c[6] = {1e16, 1.0, -1.0, 1.0, 0.0, 0.0};
    static const double lo[5] = {-1e17, -1e17, -1e17, -1e17, -1e17};
    static const double hi[5] = {1e17, 1e17, 1e17, 1e17, 1e17};
    const sr_model_t m = one_leaf(c, lo, hi);
    assert_int_equal(sr_model_validate(&m), SR_OK);
    const double x[5] = {1.0, 1e16, 1.0, 0.0, 0.0};
    double y;
    assert_int_equal(sr_model_tree_eval(&m, x, &y), SR_OK);
    double expect = 1e16;
    expect += 1.0;
    expect += -1e16;
    expect += 1.0;
    assert_true(y == expect);
    assert_true(y == 1.0); /* ((1e16 + 1) - 1e16) + 1, with 1e16 + 1 rounding to 1e16 */
}

static void test_predict_clamps_and_flags(void **state)
{
    (void)state;
    const sr_model_t m = model3();
    sr_model_result_t r;
    /* 1 m straight ahead at 0.5 m/s: inside the domain, no flags; leaf 0: 1 + 0.5 * 1. */
    const double in[8] = {0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.5};
    assert_int_equal(sr_model_predict_one(&m, in, 8, &r), SR_OK);
    assert_true(r.duration == 1.5);
    assert_int_equal(r.clamped_mask, 0u);
    /* 10 m away (dist clamped to 8) at 3 m/s (vtra clamped to 2): leaf 2. */
    const double out[8] = {0.0, 0.0, 0.0, 3.0, 10.0, 0.0, 0.0, 0.5};
    assert_int_equal(sr_model_predict_one(&m, out, 8, &r), SR_OK);
    assert_int_equal(r.clamped_mask, (1u << 0) | (1u << 3));
    assert_true(r.duration == -3.0 + 8.0 - 2.0); /* c1 dist + c4 vtra, both clamped */
    /* Negative speed below the domain's 0: clamped and flagged. */
    const double neg[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0};
    assert_int_equal(sr_model_predict_one(&m, neg, 8, &r), SR_OK);
    assert_int_equal(r.clamped_mask, 1u << 4);
}

static void test_floor_at_zero(void **state)
{
    (void)state;
    const sr_model_t m = model3();
    sr_model_result_t r;
    /* leaf 2 at dist 2.5, everything else 0: -3 + 2.5 < 0 */
    const double p[8] = {0.0, 0.0, 0.0, 0.0, 2.5, 0.0, 0.0, 0.0};
    assert_int_equal(sr_model_predict_one(&m, p, 8, &r), SR_OK);
    assert_true(r.duration == 0.0);
}

/* Finite coefficients and clamped features can still overflow to inf - inf: such a NaN
 * prediction is infinitely slow (SR_MODEL_NAN_DURATION), never 0 s, so an optimiser that
 * minimises the predicted duration never prefers it. */
static void test_nan_is_infinitely_slow(void **state)
{
    (void)state;
    static const double c[6] = {0.0, 1e300, -1e300, 0.0, 0.0, 0.0};
    /* Features 0 and 1 pinned at 1e17 by their domain: every input clamps to it. */
    static const double lo[5] = {1e17, 1e17, -1e17, -1e17, -1e17};
    static const double hi[5] = {1e17, 1e17, 1e17, 1e17, 1e17};
    const sr_model_t m = one_leaf(c, lo, hi);
    assert_int_equal(sr_model_validate(&m), SR_OK);
    const double x[5] = {1e17, 1e17, 0.0, 0.0, 0.0};
    double y;
    assert_int_equal(sr_model_tree_eval(&m, x, &y), SR_OK);
    assert_true(y != y); /* NaN: the raw leaf: 1e300 * 1e17 - 1e300 * 1e17 = inf - inf */
    const double p[8] = {0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.5};
    sr_model_result_t r = {-1.0, 0u};
    assert_int_equal(sr_model_predict_one(&m, p, 8, &r), SR_OK);
    assert_true(r.duration == r.duration); /* not NaN */
    assert_true(r.duration == SR_MODEL_NAN_DURATION);
    /* Slower than any finite prediction of the ordinary table, on the same or any input. */
    const sr_model_t ok = model3();
    const double far[8] = {0.0, 0.0, 0.0, 2.0, 8.0, 0.0, 0.0, 2.0};
    sr_model_result_t rf;
    assert_int_equal(sr_model_predict_one(&ok, p, 8, &rf), SR_OK);
    assert_true(rf.duration < r.duration);
    assert_int_equal(sr_model_predict_one(&ok, far, 8, &rf), SR_OK);
    assert_true(rf.duration < r.duration);
}

static void test_predict_refuses(void **state)
{
    (void)state;
    const sr_model_t m = model3();
    sr_model_result_t r = {7.0, 7u};
    const double p[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 0.0, NAN, 0.0};
    assert_int_equal(sr_model_predict_one(&m, p, 8, &r), SR_E_NOT_FINITE);
    assert_int_equal(sr_model_predict_one(&m, p, 7, &r), SR_E_PARAM_COUNT);
    assert_int_equal(sr_model_predict_one(NULL, p, 8, &r), SR_E_ARG);
    assert_int_equal(sr_model_predict_one(&m, NULL, 8, &r), SR_E_ARG);
    assert_int_equal(sr_model_predict_one(&m, p, 8, NULL), SR_E_ARG);
    assert_true(r.duration == 7.0 && r.clamped_mask == 7u); /* untouched on error */
}

/* Each edit breaks one invariant of sr_model_validate. */
static void expect_invalid(const char *what, void (*edit)(sr_model_t *, sr_model_node_t *))
{
    sr_model_node_t nodes[5];
    memcpy(nodes, nodes3, sizeof nodes);
    sr_model_t m = model3();
    m.nodes = nodes;
    edit(&m, nodes);
    if (sr_model_validate(&m) != SR_E_CONFIG)
        fail_msg("accepted a table with %s", what);
}

static void e_abi(sr_model_t *m, sr_model_node_t *n) { (void)n; m->abi = SR_MODEL_ABI + 1; }
static void e_nf(sr_model_t *m, sr_model_node_t *n) { (void)n; m->n_features = 4; }
static void e_kind(sr_model_t *m, sr_model_node_t *n) { (void)n; m->transform = 9; }
static void e_cycle(sr_model_t *m, sr_model_node_t *n) { (void)m; n[1].left = 0; }
static void e_self(sr_model_t *m, sr_model_node_t *n) { (void)m; n[1].right = 1; }
static void e_range(sr_model_t *m, sr_model_node_t *n) { (void)m; n[0].right = 5; }
static void e_same(sr_model_t *m, sr_model_node_t *n) { (void)m; n[1].right = 2; }
static void e_left(sr_model_t *m, sr_model_node_t *n)
{
    (void)m; /* a binary tree still, but the left child is not the next node */
    n[0].left = 4;
    n[0].right = 1;
}
static void e_feat(sr_model_t *m, sr_model_node_t *n) { (void)m; n[0].feature = 5; }
static void e_feat_neg(sr_model_t *m, sr_model_node_t *n) { (void)m; n[0].feature = -2; }
static void e_thr(sr_model_t *m, sr_model_node_t *n) { (void)m; n[0].threshold = NAN; }
static void e_leaf(sr_model_t *m, sr_model_node_t *n) { (void)m; n[3].leaf = 2; }
static void e_leaves(sr_model_t *m, sr_model_node_t *n) { (void)n; m->n_leaves = 2; }
static void e_nodes(sr_model_t *m, sr_model_node_t *n) { (void)n; m->n_nodes = 4; }
static void e_null(sr_model_t *m, sr_model_node_t *n) { (void)n; m->coef = NULL; }
static void e_domain(sr_model_t *m, sr_model_node_t *n)
{
    (void)n;
    static const double lo[5] = {9.0, 0.0, 0.0, 0.0, 0.0}; /* above x_max */
    m->x_min = lo;
}
static void e_coef(sr_model_t *m, sr_model_node_t *n)
{
    (void)n;
    static const double c[3][6] = {{0.0}, {INFINITY}, {0.0}};
    m->coef = &c[0][0];
}

static void test_validate(void **state)
{
    (void)state;
    assert_int_equal(sr_model_validate(NULL), SR_E_ARG);
    expect_invalid("another ABI", e_abi);
    expect_invalid("a feature count that is not the transform's", e_nf);
    expect_invalid("an unknown transform", e_kind);
    expect_invalid("a child before its parent (a cycle)", e_cycle);
    expect_invalid("a node its own child", e_self);
    expect_invalid("a child index out of range", e_range);
    expect_invalid("both children the same", e_same);
    expect_invalid("a left child that is not the next node", e_left);
    expect_invalid("a feature index out of range", e_feat);
    expect_invalid("a negative feature index", e_feat_neg);
    expect_invalid("a NaN threshold", e_thr);
    expect_invalid("leaves out of order", e_leaf);
    expect_invalid("a wrong leaf count", e_leaves);
    expect_invalid("a wrong node count", e_nodes);
    expect_invalid("no coefficients", e_null);
    expect_invalid("x_min above x_max", e_domain);
    expect_invalid("an infinite coefficient", e_coef);
}

static void test_registry(void **state)
{
    (void)state;
    const sr_model_t a = model3();
    sr_model_t b = model3();
    b.action_type = 3;
    const sr_model_t *list[] = {&a, &b};
    sr_model_registry_t r;
    assert_int_equal(sr_model_registry_init(&r, list, 2), SR_OK);
    assert_int_equal(r.n_models, 2);
    const sr_model_t *m = NULL;
    assert_int_equal(sr_model_find(&r, 3, &m), SR_OK);
    assert_ptr_equal(m, &b);
    /* No model for goToPose (1): SR_E_NO_MODEL; a type out of range: SR_E_ACTION_TYPE. */
    assert_int_equal(sr_model_find(&r, 1, &m), SR_E_NO_MODEL);
    assert_int_equal(sr_model_find(&r, -1, &m), SR_E_ACTION_TYPE);
    assert_int_equal(sr_model_find(&r, SR_MODEL_MAX_TYPES, &m), SR_E_ACTION_TYPE);
    sr_model_result_t res;
    const double p[8] = {0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.5};
    assert_int_equal(sr_model_predict(&r, 2, p, 8, &res), SR_OK);
    assert_true(res.duration == 1.5);
    assert_int_equal(sr_model_predict(&r, 1, p, 8, &res), SR_E_NO_MODEL);
    /* Empty registry: every type has no model. */
    assert_int_equal(sr_model_registry_init(&r, NULL, 0), SR_OK);
    assert_int_equal(sr_model_predict(&r, 2, p, 8, &res), SR_E_NO_MODEL);
}

static void test_registry_refuses(void **state)
{
    (void)state;
    const sr_model_t a = model3();
    sr_model_t bad = model3();
    bad.abi = 0;
    sr_model_t big = model3();
    big.action_type = SR_MODEL_MAX_TYPES;
    sr_model_registry_t r;
    const sr_model_t *dup[] = {&a, &a};
    assert_int_equal(sr_model_registry_init(&r, dup, 2), SR_E_CONFIG);
    assert_int_equal(r.n_models, 0);
    const sr_model_t *inv[] = {&a, &bad};
    assert_int_equal(sr_model_registry_init(&r, inv, 2), SR_E_CONFIG);
    const sr_model_t *nul[] = {&a, NULL};
    assert_int_equal(sr_model_registry_init(&r, nul, 2), SR_E_CONFIG);
    const sr_model_t *out[] = {&big};
    assert_int_equal(sr_model_registry_init(&r, out, 1), SR_E_CAPACITY);
    assert_int_equal(sr_model_registry_init(NULL, out, 1), SR_E_ARG);
    assert_int_equal(sr_model_registry_init(&r, NULL, 1), SR_E_ARG);
    assert_int_equal(sr_model_registry_init(&r, out, -1), SR_E_ARG);
    const sr_model_t *m;
    assert_int_equal(sr_model_find(&r, 2, &m), SR_E_NO_MODEL); /* left empty */
    assert_int_equal(sr_model_find(NULL, 2, &m), SR_E_ARG);
    assert_int_equal(sr_model_find(&r, 2, NULL), SR_E_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_walk),
        cmocka_unit_test(test_order_of_additions),
        cmocka_unit_test(test_predict_clamps_and_flags),
        cmocka_unit_test(test_floor_at_zero),
        cmocka_unit_test(test_nan_is_infinitely_slow),
        cmocka_unit_test(test_predict_refuses),
        cmocka_unit_test(test_validate),
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_registry_refuses),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
