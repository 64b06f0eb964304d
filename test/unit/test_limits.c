/* Limits by name (sr/limits.h): every name the Python side checks resolves to the C value it
 * stands for, the list enumerates without repeats, and anything else is refused. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sr/actions.h"
#include "sr/chain.h"
#include "sr/config.h"
#include "sr/features.h"
#include "sr/limits.h"
#include "sr/model.h"
#include "sr/plan.h"
#include "sr/reach.h"

static double limit(const char *name)
{
    double v = NAN;
    if (sr_limit(name, &v) != SR_OK)
        fail_msg("sr_limit(\"%s\") refused", name);
    return v;
}

static void test_named_values(void **state)
{
    (void)state;
    const struct {
        const char *name;
        double value;
    } expect[] = {
        {"max_actions", SR_MAX_ACTIONS},
        {"max_params_per_action", SR_MAX_PARAMS_PER_ACTION},
        {"max_free_params", SR_MAX_FREE_PARAMS},
        {"plan_abi", SR_PLAN_ABI},
        {"plan_max_symbols", SR_PLAN_MAX_SYMBOLS},
        {"plan_max_steps", SR_PLAN_MAX_STEPS},
        {"plan_max_args", SR_PLAN_MAX_ARGS},
        {"plan_max_links", SR_PLAN_MAX_LINKS},
        {"plan_max_ranges", SR_PLAN_MAX_RANGES},
        {"plan_max_shared", SR_PLAN_MAX_SHARED},
        {"plan_n_coords", SR_PLAN_N_COORDS},
        {"plan_src_measured", SR_PLAN_SRC_MEASURED},
        {"plan_src_arg", SR_PLAN_SRC_ARG},
        {"plan_src_free", SR_PLAN_SRC_FREE},
        {"plan_src_const", SR_PLAN_SRC_CONST},
        {"model_abi", SR_MODEL_ABI},
        {"model_max_types", SR_MODEL_MAX_TYPES},
        {"model_leaf", SR_MODEL_LEAF},
        {"model_nan_duration", SR_MODEL_NAN_DURATION},
        {"model_registry_size", (double)sizeof(sr_model_registry_t)},
        {"features_max", SR_FEATURES_MAX},
        {"actions_n_params", SR_ACTIONS_N_PARAMS},
        {"actions_n_start", SR_ACTIONS_N_START},
        {"action_goto_pose", SR_ACTIONS_GOTO_POSE},
        {"action_approach_ball", SR_ACTIONS_APPROACH_BALL},
        {"action_dribble_ball", SR_ACTIONS_DRIBBLE_BALL},
        {"action_reach", SR_ACTIONS_REACH},
        {"robot_roller", SR_ROBOT_ROLLER},
        {"robot_guide", SR_ROBOT_GUIDE},
        {"chain_mode_default", SR_CHAIN_MODE_DEFAULT},
        {"chain_mode_greedy", SR_CHAIN_MODE_GREEDY},
        {"chain_mode_refined", SR_CHAIN_MODE_REFINED},
        {"control_period", SR_CONTROL_PERIOD_S},
        {"action_time_limit", SR_ACTION_TIME_LIMIT_S},
        {"guide_action_time_limit", SR_GUIDE_ACTION_TIME_LIMIT_S},
        {"dribbler_offset", SR_DRIBBLER_OFFSET},
        {"ball_radius", SR_BALL_RADIUS},
        {"robot_v_max", SR_ROBOT_V_MAX},
        {"robot_accel_max", SR_ROBOT_ACCEL_MAX},
        {"robot_decel_max", SR_ROBOT_DECEL_MAX},
        {"robot_omega_max", SR_ROBOT_OMEGA_MAX},
        {"robot_alpha_max", SR_ROBOT_ALPHA_MAX},
        {"tol_pos", SR_TOL_POS},
        {"tol_phi", SR_TOL_PHI},
        {"tol_v", SR_TOL_V},
        {"reach_v_max", SR_REACH_V_MAX},
        {"reach_accel", SR_REACH_ACCEL},
        {"reach_v_cruise", SR_REACH_V_CRUISE},
        {"reach_tol_v", SR_REACH_TOL_V},
    };
    const int32_t n = (int32_t)(sizeof expect / sizeof expect[0]);
    for (int32_t i = 0; i < n; ++i)
        if (limit(expect[i].name) != expect[i].value)
            fail_msg("%s: %.17g, expected %.17g", expect[i].name, limit(expect[i].name),
                     expect[i].value);
    assert_int_equal(sr_limit_count(), n); /* nothing the list above does not check */

    /* A few as numbers, the ones the Python side restates most. */
    assert_true(limit("max_actions") == 8.0 && limit("dribbler_offset") == 0.34);
    assert_true(limit("robot_v_max") == 2.0 && limit("reach_v_max") == 1.5 &&
                limit("reach_accel") == 4.0);

    /* What the runtime runs with: the configured defaults, not only the macros. */
    sr_config_t cfg;
    sr_reach_config_t reach;
    assert_int_equal(sr_config_default(&cfg), SR_OK);
    assert_int_equal(sr_reach_config_default(&reach), SR_OK);
    assert_true(limit("robot_v_max") == cfg.robot.v_max && limit("control_period") == cfg.dt);
    for (int j = 0; j < SR_REACH_N_JOINTS; ++j)
        assert_true(limit("reach_v_max") == reach.v_max[j] &&
                    limit("reach_accel") == reach.accel[j]);
}

static void test_enumeration(void **state)
{
    (void)state;
    const int32_t n = sr_limit_count();
    assert_true(n > 0);
    for (int32_t i = 0; i < n; ++i) {
        const char *name = sr_limit_name(i);
        assert_non_null(name);
        double v = NAN;
        assert_int_equal(sr_limit(name, &v), SR_OK);
        assert_true(isfinite(v));
        for (int32_t j = 0; j < i; ++j)
            assert_string_not_equal(sr_limit_name(j), name);
    }
    assert_null(sr_limit_name(n));
    assert_null(sr_limit_name(-1));
}

static void test_refused(void **state)
{
    (void)state;
    double v = 7.0;
    assert_int_equal(sr_limit("no_such_limit", &v), SR_E_ARG);
    assert_int_equal(sr_limit("", &v), SR_E_ARG);
    assert_int_equal(sr_limit("MAX_ACTIONS", &v), SR_E_ARG); /* names are exact */
    assert_int_equal(sr_limit("max_actions ", &v), SR_E_ARG);
    assert_int_equal(sr_limit("dribble_v_max_entry", &v), SR_E_ARG); /* a binding table's */
    assert_true(v == 7.0);
    assert_int_equal(sr_limit(NULL, &v), SR_E_ARG);
    assert_int_equal(sr_limit("max_actions", NULL), SR_E_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_named_values),
        cmocka_unit_test(test_enumeration),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests_name("limits", tests, NULL, NULL);
}
