/* Chain: validation with every bad input and its code, shared-id resolution, the default
 * filling rule. The chain of the paper's Fig. 1 is the running example. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "sr/actions.h"
#include "sr/chain.h"

#define assert_near(a, b, eps) assert_true(fabs((a) - (b)) <= (eps))

#define PI 3.14159265358979323846

static sr_chain_param_t bound(int32_t id, double v)
{
    return (sr_chain_param_t){.id = id, .is_free = false, .value = v};
}

static sr_chain_param_t range(int32_t id, double lo, double hi)
{
    return (sr_chain_param_t){.id = id, .is_free = true, .lo = lo, .hi = hi};
}

/* approachBall(1:x=0, 2:y=1, 3:phi=0, 4:vtra=0, 11:xg=3, 12:yg=1, 13:phig=[-pi,pi],
 *              14:vtrag=[0,1])
 * dribbleBall(11:x=3, 12:y=1, 13:phi=[-pi,pi], 14:vtra=[0,0.3], 21:xg=1, 22:yg=3,
 *             23:phig=2.6, 24:vtrag=0) */
static void paper_chain(sr_chain_t *c)
{
    sr_chain_reset(c);
    sr_chain_action_t a = {.type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
                           .params = {bound(1, 0), bound(2, 1), bound(3, 0), bound(4, 0),
                                      bound(11, 3), bound(12, 1), range(13, -PI, PI),
                                      range(14, 0, 1)}};
    sr_chain_action_t d = {.type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
                           .params = {bound(11, 3), bound(12, 1), range(13, -PI, PI),
                                      range(14, 0, 0.3), bound(21, 1), bound(22, 3),
                                      bound(23, 2.6), bound(24, 0)}};
    assert_int_equal(sr_chain_add(c, &a), SR_OK);
    assert_int_equal(sr_chain_add(c, &d), SR_OK);
}

static void expect(sr_chain_t *c, sr_status st, int32_t action, int32_t param)
{
    assert_int_equal(sr_chain_validate(c), st);
    assert_false(c->valid);
    assert_int_equal(c->err_action, action);
    assert_int_equal(c->err_param, param);
}

static void test_paper_chain(void **state)
{
    (void)state;
    static sr_chain_t c;
    paper_chain(&c);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_true(c.valid);
    assert_int_equal(c.n_values, 12);
    assert_int_equal(c.n_free, 2);
    /* id 14 is one value: [0, 1] intersected with [0, 0.3]. */
    const sr_chain_value_t *v14 = &c.values[c.slot[0][SR_ACTIONS_P_VTRAG]];
    assert_int_equal(v14->id, 14);
    assert_ptr_equal(v14, &c.values[c.slot[1][SR_ACTIONS_P_VTRA]]);
    assert_true(v14->lo == 0.0 && v14->hi == 0.3);

    double p[8];
    assert_int_equal(sr_chain_params(&c, 0, p), SR_E_LIFECYCLE);
    assert_int_equal(sr_chain_fill(&c, SR_CHAIN_MODE_DEFAULT), SR_OK);
    assert_int_equal(sr_chain_params(&c, 0, p), SR_OK);
    /* The approach arrives heading from the ball (3,1) to the dribble goal (1,3)... */
    assert_near(p[SR_ACTIONS_P_PHIG], atan2(2.0, -2.0), 1e-12);
    /* ...as fast as the dribble allows. */
    assert_true(p[SR_ACTIONS_P_VTRAG] == 0.3);
    double q[8];
    assert_int_equal(sr_chain_params(&c, 1, q), SR_OK);
    assert_true(q[SR_ACTIONS_P_PHI] == p[SR_ACTIONS_P_PHIG]);
    assert_true(q[SR_ACTIONS_P_XG] == 1.0 && q[SR_ACTIONS_P_PHIG] == 2.6);
    assert_int_equal(sr_chain_params(&c, 2, q), SR_E_ARG);
}

static void test_fill_generic_and_clamped(void **state)
{
    (void)state;
    static sr_chain_t c;
    paper_chain(&c);
    /* A free goal position takes the middle of its range. */
    c.actions[1].params[SR_ACTIONS_P_XG] = range(21, -2.0, 1.0);
    /* The heading rule respects the range: 3pi/4 is outside [0, 1], 1 is nearer. */
    c.actions[0].params[SR_ACTIONS_P_PHIG] = range(13, 0.0, 1.0);
    c.actions[1].params[SR_ACTIONS_P_PHI] = range(13, 0.0, 1.0);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(sr_chain_fill(&c, SR_CHAIN_MODE_DEFAULT), SR_OK);
    double p[8], q[8];
    sr_chain_params(&c, 0, p);
    sr_chain_params(&c, 1, q);
    assert_true(q[SR_ACTIONS_P_XG] == -0.5);
    assert_true(p[SR_ACTIONS_P_PHIG] == 1.0);

    /* A range beyond [-pi, pi] gets the representative inside it. */
    paper_chain(&c);
    c.actions[0].params[SR_ACTIONS_P_PHIG] = range(13, 2.0, 6.0);
    c.actions[1].params[SR_ACTIONS_P_PHI] = range(13, 2.0, 6.0);
    c.actions[1].params[SR_ACTIONS_P_XG] = bound(21, 3.0);
    c.actions[1].params[SR_ACTIONS_P_YG] = bound(22, -1.0); /* straight down: -pi/2 */
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(sr_chain_fill(&c, SR_CHAIN_MODE_DEFAULT), SR_OK);
    sr_chain_params(&c, 0, p);
    assert_near(p[SR_ACTIONS_P_PHIG], 1.5 * PI, 1e-12);

    /* The middle of a finite range near DBL_MAX is finite and inside it. */
    paper_chain(&c);
    c.actions[1].params[SR_ACTIONS_P_XG] = range(21, 1.3e308, 1.5e308);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(sr_chain_fill(&c, SR_CHAIN_MODE_DEFAULT), SR_OK);
    sr_chain_params(&c, 1, q);
    assert_true(isfinite(q[SR_ACTIONS_P_XG]) && q[SR_ACTIONS_P_XG] >= 1.3e308 &&
                q[SR_ACTIONS_P_XG] <= 1.5e308);
}

static void test_fill_lifecycle_and_mode(void **state)
{
    (void)state;
    static sr_chain_t c;
    paper_chain(&c);
    assert_int_equal(sr_chain_fill(&c, SR_CHAIN_MODE_DEFAULT), SR_E_LIFECYCLE);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(sr_chain_fill(&c, 7), SR_E_MODE);
    assert_false(c.filled);
}

static void test_not_finite(void **state)
{
    (void)state;
    static sr_chain_t c;
    paper_chain(&c);
    c.actions[0].params[0].value = NAN;
    expect(&c, SR_E_NOT_FINITE, 0, 0);
    paper_chain(&c);
    c.actions[1].params[4].value = INFINITY;
    expect(&c, SR_E_NOT_FINITE, 1, 4);
    paper_chain(&c);
    c.actions[0].params[7].hi = NAN;
    expect(&c, SR_E_NOT_FINITE, 0, 7);
    paper_chain(&c);
    c.actions[0].params[6].lo = -INFINITY;
    expect(&c, SR_E_NOT_FINITE, 0, 6);
    /* A free parameter's value field is not read: NaN there is fine. */
    paper_chain(&c);
    c.actions[0].params[6].value = NAN;
    assert_int_equal(sr_chain_validate(&c), SR_OK);
}

static void test_ranges(void **state)
{
    (void)state;
    static sr_chain_t c;
    paper_chain(&c);
    c.actions[0].params[7] = range(14, 0.5, 0.2); /* lo > hi */
    expect(&c, SR_E_RANGE, 0, 7);
    paper_chain(&c);
    c.actions[0].params[7] = range(14, 0.5, 1.0); /* does not meet [0, 0.3] */
    expect(&c, SR_E_RANGE_EMPTY, 1, 3);
    paper_chain(&c);
    c.actions[1].params[3] = bound(14, 1.5); /* bound outside [0, 1] given before */
    expect(&c, SR_E_OUT_OF_RANGE, 1, 3);
    paper_chain(&c);
    c.actions[0].params[7] = bound(14, 0.5); /* bound before, range [0, 0.3] after */
    expect(&c, SR_E_OUT_OF_RANGE, 1, 3);
    paper_chain(&c);
    c.actions[1].params[0] = bound(11, 3.5); /* id 11 is 3 in the approach */
    expect(&c, SR_E_CONFLICT, 1, 0);
    /* Touching ranges intersect in one point, which is fine. */
    paper_chain(&c);
    c.actions[0].params[7] = range(14, 0.3, 1.0);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(c.n_free, 2);
    /* A bound value inside the range binds the id: one free id fewer. */
    paper_chain(&c);
    c.actions[1].params[3] = bound(14, 0.2);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(c.n_free, 1);
}

static void test_structure(void **state)
{
    (void)state;
    static sr_chain_t c;
    paper_chain(&c);
    c.actions[1].type = 7;
    expect(&c, SR_E_ACTION_TYPE, 1, -1);
    paper_chain(&c);
    c.actions[0].n_params = 7;
    expect(&c, SR_E_PARAM_COUNT, 0, -1);
    paper_chain(&c);
    c.actions[0].n_params = SR_MAX_PARAMS_PER_ACTION + 1;
    expect(&c, SR_E_CAPACITY, 0, -1);
    paper_chain(&c);
    c.actions[0].n_params = -1;
    expect(&c, SR_E_CAPACITY, 0, -1);
    paper_chain(&c);
    c.actions[1].params[5].id = -3;
    expect(&c, SR_E_PARAM_ID, 1, 5);
    paper_chain(&c);
    c.n_actions = SR_MAX_ACTIONS + 1;
    expect(&c, SR_E_CAPACITY, -1, -1);
    sr_chain_reset(&c);
    expect(&c, SR_E_CAPACITY, -1, -1); /* empty */
    assert_int_equal(sr_chain_validate(NULL), SR_E_ARG);
}

static void test_capacity(void **state)
{
    (void)state;
    static sr_chain_t c;
    sr_chain_reset(&c);
    /* SR_MAX_ACTIONS goToPose actions with 4 distinct free goal values each. */
    for (int32_t a = 0; a < SR_MAX_ACTIONS; ++a) {
        sr_chain_action_t g = {.type = SR_ACTIONS_GOTO_POSE, .n_params = 8};
        for (int32_t i = 0; i < 8; ++i)
            g.params[i] = i < 4 ? bound(100 * a + i, 0.0) : range(100 * a + i, 0.0, 1.0);
        assert_int_equal(sr_chain_add(&c, &g), SR_OK);
    }
    sr_chain_action_t extra = c.actions[0];
    assert_int_equal(sr_chain_add(&c, &extra), SR_E_CAPACITY);
    _Static_assert(4 * SR_MAX_ACTIONS > SR_MAX_FREE_PARAMS, "this test needs too many free");
    expect(&c, SR_E_CAPACITY, -1, -1);
    /* Binding enough of them brings it within capacity. */
    for (int32_t a = 0; a < SR_MAX_ACTIONS; ++a)
        for (int32_t i = 4; i < 6; ++i)
            c.actions[a].params[i] = bound(100 * a + i, 0.5);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(c.n_free, 2 * SR_MAX_ACTIONS);
    assert_int_equal(c.n_values, 8 * SR_MAX_ACTIONS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper_chain),
        cmocka_unit_test(test_fill_generic_and_clamped),
        cmocka_unit_test(test_fill_lifecycle_and_mode),
        cmocka_unit_test(test_not_finite),
        cmocka_unit_test(test_ranges),
        cmocka_unit_test(test_structure),
        cmocka_unit_test(test_capacity),
    };
    return cmocka_run_group_tests_name("chain", tests, NULL, NULL);
}
