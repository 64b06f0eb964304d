/* Feature transforms: known values, the mirror symmetry, zero distance, the angle wrap at
 * +-pi, the lead-pose transforms against the same formula with glibc's atan2, cos and sin,
 * and every refused input. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "model_test.h"
#include "sr/actions.h"
#include "sr/config.h"
#include "sr/features.h"

#define PI 0x1.921fb54442d18p+1

static void features_of(const double p[8], double out[SR_FEATURES_MAX])
{
    assert_int_equal(sr_features_compute(SR_FEATURES_POSE_TO_POSE, p, 8, out), SR_OK);
}

static void test_table(void **state)
{
    (void)state;
    assert_int_equal(sr_features_count(SR_FEATURES_POSE_TO_POSE), 5);
    assert_int_equal(sr_features_n_params(SR_FEATURES_POSE_TO_POSE), 8);
    assert_string_equal(sr_features_name(SR_FEATURES_POSE_TO_POSE), "pose_to_pose");
    assert_int_equal(sr_features_count(0), 0);
    assert_int_equal(sr_features_n_params(99), 0);
    assert_string_equal(sr_features_name(-1), "unknown");
}

/* The planned kinds: the lead_pose_50cm features bit for bit, then the controller's
 * estimate of that kind's action; refusals as for the pose kinds. */
static void test_planned(void **state)
{
    (void)state;
    const int32_t kinds[3] = {SR_FEATURES_PLANNED_GOTO_POSE, SR_FEATURES_PLANNED_APPROACH_BALL,
                              SR_FEATURES_PLANNED_DRIBBLE_BALL};
    const char *names[3] = {"planned_goto_pose", "planned_approach_ball",
                            "planned_dribble_ball"};
    const double p[8] = {1.0, -0.5, 0.3, 0.4, -2.0, 2.5, 2.0, 0.3};
    double lead[SR_FEATURES_MAX], f[SR_FEATURES_MAX];
    assert_int_equal(sr_features_compute(SR_FEATURES_LEAD_POSE_50CM, p, 8, lead), SR_OK);
    for (int k = 0; k < 3; ++k) {
        assert_int_equal(sr_features_count(kinds[k]), 6);
        assert_int_equal(sr_features_n_params(kinds[k]), 8);
        assert_string_equal(sr_features_name(kinds[k]), names[k]);
        assert_int_equal(sr_features_compute(kinds[k], p, 8, f), SR_OK);
        for (int i = 0; i < SR_FEATURES_P2P_N; ++i)
            assert_memory_equal(&f[i], &lead[i], sizeof(double));
        double t;
        assert_int_equal(sr_actions_path_time(NULL, SR_ACTIONS_GOTO_POSE + k, p, &t), SR_OK);
        assert_memory_equal(&f[SR_FEATURES_PLANNED_T_PLAN], &t, sizeof(double));
        assert_int_equal(sr_features_compute(kinds[k], p, 7, f), SR_E_PARAM_COUNT);
        double q[8];
        memcpy(q, p, sizeof q);
        q[6] = NAN;
        assert_int_equal(sr_features_compute(kinds[k], q, 8, f), SR_E_NOT_FINITE);
    }
}

/* Goal 3 m ahead-left at 90 degrees, arriving heading back towards the start's x. */
static void test_known_values(void **state)
{
    (void)state;
    double f[SR_FEATURES_MAX];
    const double p[8] = {1.0, 1.0, 0.0, 0.5, 1.0, 4.0, PI, 0.2};
    features_of(p, f);
    assert_true(f[SR_FEATURES_P2P_DIST] == 3.0);
    assert_true(f[SR_FEATURES_P2P_A_GOAL] == atan2(3.0, 0.0)); /* pi/2 */
    assert_true(fabs(f[SR_FEATURES_P2P_A_AT_GOAL] - PI / 2.0) < 1e-15);
    assert_true(f[SR_FEATURES_P2P_VTRA] == 0.5);
    assert_true(f[SR_FEATURES_P2P_VTRAG] == 0.2);
    /* Goal to the right: mirrored, a_goal positive and a_at_goal negated. */
    const double q[8] = {1.0, 1.0, 0.0, 0.5, 1.0, -2.0, PI / 4.0, 0.2};
    features_of(q, f);
    assert_true(f[SR_FEATURES_P2P_A_GOAL] == -atan2(-3.0, 0.0));
    assert_true(fabs(f[SR_FEATURES_P2P_A_AT_GOAL] - -(PI / 4.0 + PI / 2.0)) < 1e-15);
}

static void test_zero_distance(void **state)
{
    (void)state;
    double f[SR_FEATURES_MAX];
    /* On the spot: no approach direction, the heading stands in for it. */
    const double p[8] = {2.0, -1.0, 0.3, 0.0, 2.0, -1.0, 1.3, 0.0};
    features_of(p, f);
    assert_true(f[SR_FEATURES_P2P_DIST] == 0.0);
    assert_true(f[SR_FEATURES_P2P_A_GOAL] == 0.0);
    assert_true(f[SR_FEATURES_P2P_A_AT_GOAL] == 1.3 - 0.3);
    /* a_goal is 0, so the turn's sign is mirrored away: a right turn looks like a left. */
    const double q[8] = {2.0, -1.0, 0.3, 0.0, 2.0, -1.0, -0.7, 0.0};
    features_of(q, f);
    assert_true(f[SR_FEATURES_P2P_A_GOAL] == 0.0);
    assert_true(f[SR_FEATURES_P2P_A_AT_GOAL] == -(-0.7 - 0.3));
}

static void test_wrap(void **state)
{
    (void)state;
    assert_true(sr_features_wrap(PI) == PI);
    assert_true(sr_features_wrap(-PI) == PI);         /* (-pi, pi] */
    assert_true(sr_features_wrap(3.0 * PI) == PI);
    assert_true(sr_features_wrap(0.5) == 0.5);
    assert_true(sr_features_wrap(-0.5) == -0.5);
    assert_true(fabs(sr_features_wrap(2.0 * PI + 0.25) - 0.25) < 1e-15);
    assert_true(fabs(sr_features_wrap(-2.0 * PI - 0.25) + 0.25) < 1e-15);
    assert_true(fabs(sr_features_wrap(1000.0) - (1000.0 - 159.0 * 2.0 * PI)) < 1e-12);
    /* -2 pi: fmod's -0.0, not the +0.0 of -2 pi + 2 pi; the one-step range ends at 3 pi. */
    assert_true(sr_features_wrap(-2.0 * PI) == 0.0 && signbit(sr_features_wrap(-2.0 * PI)));
    assert_true(!signbit(sr_features_wrap(2.0 * PI)) && sr_features_wrap(2.0 * PI) == 0.0);
    assert_true(sr_features_wrap(-3.0 * PI) == PI);
    assert_true(sr_features_wrap(nextafter(3.0 * PI, 10.0)) < -PI + 1e-14);
    assert_true(sr_features_wrap(nextafter(3.0 * PI, 10.0)) > -PI);
    assert_true(sr_features_wrap(-PI - 0.5) == -PI - 0.5 + 2.0 * PI);
    for (int k = -50; k <= 50; ++k) {
        const double w = sr_features_wrap(0.1 + 2.0 * PI * k);
        assert_true(w > -PI && w <= PI);
    }
}

/* Heading exactly opposite the goal direction: a_goal = pi either way round, and the mirror
 * makes a_at_goal non-negative. */
static void test_goal_behind(void **state)
{
    (void)state;
    double f[SR_FEATURES_MAX], g[SR_FEATURES_MAX];
    const double p[8] = {0.0, 0.0, PI, 0.0, 2.0, 0.0, -0.5, 0.0};
    const double q[8] = {0.0, 0.0, -PI, 0.0, 2.0, 0.0, 0.5, 0.0};
    features_of(p, f);
    features_of(q, g);
    assert_true(f[SR_FEATURES_P2P_A_GOAL] == PI && g[SR_FEATURES_P2P_A_GOAL] == PI);
    assert_true(f[SR_FEATURES_P2P_A_AT_GOAL] == 0.5 && g[SR_FEATURES_P2P_A_AT_GOAL] == 0.5);
}

/* Property: a task and its mirror image about the x axis have the same features, to
 * rounding (the mirror negates y, phi and phig), and every output is in range. */
static void test_mirror_property(void **state)
{
    (void)state;
    uint64_t rng = MODEL_TEST_SEED;
    const int cases = model_test_cases(100000);
    for (int c = 0; c < cases; ++c) {
        double p[8], m[8], f[SR_FEATURES_MAX], g[SR_FEATURES_MAX];
        p[0] = model_test_uniform(&rng, -9.0, 9.0);
        p[1] = model_test_uniform(&rng, -6.0, 6.0);
        p[2] = model_test_uniform(&rng, -3.0 * PI, 3.0 * PI);
        p[3] = model_test_uniform(&rng, 0.0, 2.0);
        p[4] = model_test_uniform(&rng, -9.0, 9.0);
        p[5] = model_test_uniform(&rng, -6.0, 6.0);
        p[6] = model_test_uniform(&rng, -PI, PI);
        p[7] = model_test_uniform(&rng, 0.0, 2.0);
        for (int i = 0; i < 8; ++i)
            m[i] = (i == 1 || i == 2 || i == 5 || i == 6) ? -p[i] : p[i];
        features_of(p, f);
        features_of(m, g);
        if (!(f[1] >= 0.0 && f[1] <= PI && f[2] > -PI && f[2] <= PI && f[0] >= 0.0))
            fail_msg("seed %u case %d: features out of range", MODEL_TEST_SEED, c);
        for (int i = 0; i < SR_FEATURES_P2P_N; ++i) {
            double d = fabs(f[i] - g[i]);
            if (i == 2 && d > PI) /* both near +-pi */
                d = 2.0 * PI - d;
            if (d > 1e-9 && !(i == 2 && fabs(f[1]) < 1e-9))
                fail_msg("seed %u case %d: feature %d %.17g vs mirrored %.17g",
                         MODEL_TEST_SEED, c, i, f[i], g[i]);
        }
    }
}

/* The lead-pose features by the formula of sr/features.h with glibc's functions. */
static void libm_lead_pose(const double p[8], double lead, double out[5])
{
    const double dx = (p[4] - lead * cos(p[6])) - p[0];
    const double dy = (p[5] - lead * sin(p[6])) - p[1];
    const double dist = sqrt(dx * dx + dy * dy);
    const double theta = dist > 0.0 ? atan2(dy, dx) : p[2];
    double a = sr_features_wrap(theta - p[2]), b = sr_features_wrap(p[6] - theta);
    if (a < 0.0 || ((a == 0.0 || a == PI) && b < 0.0)) {
        a = sr_features_wrap(-a);
        b = sr_features_wrap(-b);
    }
    out[0] = dist;
    out[1] = a;
    out[2] = b;
    out[3] = p[3];
    out[4] = p[7];
}

/* The transform's own sincos and atan2 move the features by ~1e-16, not more: checked on
 * random rows away from the mirror and wrap seams (where a last bit may flip a sign). */
static void test_lead_pose_accuracy(void **state)
{
    (void)state;
    static const int32_t kinds[] = {SR_FEATURES_LEAD_POSE_50CM, SR_FEATURES_LEAD_POSE_30CM};
    static const double leads[] = {0.5, 0.3};
    uint64_t rng = MODEL_TEST_SEED;
    const int cases = model_test_cases(100000);
    double worst = 0.0;
    for (int c = 0; c < cases; ++c) {
        double p[8], f[SR_FEATURES_MAX], g[5];
        const double lo[8] = {-9.0, -6.0, -3.0 * PI, 0.0, -9.0, -6.0, -3.0 * PI, 0.0};
        const double hi[8] = {9.0, 6.0, 3.0 * PI, 2.0, 9.0, 6.0, 3.0 * PI, 2.0};
        for (int i = 0; i < 8; ++i)
            p[i] = model_test_uniform(&rng, lo[i], hi[i]);
        const int k = c % 2;
        assert_int_equal(sr_features_compute(kinds[k], p, 8, f), SR_OK);
        libm_lead_pose(p, leads[k], g);
        if (!(f[1] >= 0.0 && f[1] <= PI && f[2] > -PI && f[2] <= PI))
            fail_msg("seed %u case %d: features out of range", MODEL_TEST_SEED, c);
        if (g[1] < 1e-9 || g[1] > PI - 1e-9 || fabs(g[2]) > PI - 1e-9)
            continue;
        const double e[3] = {fabs(f[0] - g[0]) / g[0], fabs(f[1] - g[1]), fabs(f[2] - g[2])};
        for (int i = 0; i < 3; ++i) {
            worst = e[i] > worst ? e[i] : worst;
            if (e[i] > 1e-14)
                fail_msg("seed %u case %d: feature %d %.17g vs glibc's %.17g",
                         MODEL_TEST_SEED, c, i, f[i], g[i]);
        }
        assert_true(f[3] == g[3] && f[4] == g[4]);
    }
    assert_true(worst < 1e-14);
}

/* Headings outside the fast sincos range, and distances that overflow, take glibc. */
static void test_lead_pose_extremes(void **state)
{
    (void)state;
    double f[SR_FEATURES_MAX], g[5];
    const double rows[][8] = {
        {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 65536.0, 0.0},
        {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, -1e300, 0.0},
        {0.0, 0.0, 1e300, 0.0, 1.0, 2.0, 7e5, 0.0},
        {-1e308, 0.0, 0.0, 0.0, 1e308, 0.0, 0.0, 0.0},
    };
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; ++r) {
        assert_int_equal(sr_features_compute(SR_FEATURES_LEAD_POSE_50CM, rows[r], 8, f),
                         SR_OK);
        libm_lead_pose(rows[r], 0.5, g);
        for (int i = 0; i < 5; ++i)
            assert_true(fabs(f[i] - g[i]) <= 1e-12 * fabs(g[i]) || f[i] == g[i]);
    }
    /* Going to (1, 0) facing +x with a 0.5 m lead: the lead pose is (0.5, 0), straight. */
    const double p[8] = {0.0, 0.0, 0.0, 0.2, 1.0, 0.0, 0.0, 0.1};
    assert_int_equal(sr_features_compute(SR_FEATURES_LEAD_POSE_50CM, p, 8, f), SR_OK);
    assert_true(f[0] == 1.0 - 0.5 && f[1] == 0.0 && f[2] == 0.0);
}

static void test_refused(void **state)
{
    (void)state;
    double f[SR_FEATURES_MAX] = {42.0};
    double p[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0};
    assert_int_equal(sr_features_compute(SR_FEATURES_POSE_TO_POSE, NULL, 8, f), SR_E_ARG);
    assert_int_equal(sr_features_compute(SR_FEATURES_POSE_TO_POSE, p, 8, NULL), SR_E_ARG);
    assert_int_equal(sr_features_compute(8, p, 8, f), SR_E_ARG); /* no kind 8 */
    assert_int_equal(sr_features_compute(SR_FEATURES_POSE_TO_POSE, p, 7, f), SR_E_PARAM_COUNT);
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int i = 0; i < 8; ++i) {
        for (size_t b = 0; b < sizeof bad / sizeof bad[0]; ++b) {
            double q[8];
            for (int j = 0; j < 8; ++j)
                q[j] = p[j];
            q[i] = bad[b];
            assert_int_equal(sr_features_compute(SR_FEATURES_POSE_TO_POSE, q, 8, f),
                             SR_E_NOT_FINITE);
        }
    }
    assert_true(f[0] == 42.0); /* untouched on error */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),          cmocka_unit_test(test_planned),
        cmocka_unit_test(test_known_values),
        cmocka_unit_test(test_zero_distance),  cmocka_unit_test(test_wrap),
        cmocka_unit_test(test_goal_behind),    cmocka_unit_test(test_mirror_property),
        cmocka_unit_test(test_lead_pose_accuracy), cmocka_unit_test(test_lead_pose_extremes),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
