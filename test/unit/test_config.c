/* Config: the defaults validate, and every way to break one is refused. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "sr/config.h"

static void test_defaults_valid(void **state)
{
    (void)state;
    sr_config_t c;
    assert_int_equal(sr_config_default(&c), SR_OK);
    assert_int_equal(sr_config_validate(&c), SR_OK);
    assert_true(c.dt == SR_CONTROL_PERIOD_S);
    assert_true(c.robot.v_max == 2.0);
    assert_true(c.dribble.omega_max == SR_DRIBBLE_OMEGA_MAX);
    assert_int_equal(sr_config_default(NULL), SR_E_ARG);
    assert_int_equal(sr_config_validate(NULL), SR_E_ARG);
}

/* Every field that must be positive and finite: 0, -1, NaN and inf are refused. */
static void test_positive_fields(void **state)
{
    (void)state;
    sr_config_t c;
    double *fields[] = {
        &c.dt, &c.action_time_limit, &c.robot.v_max, &c.robot.omega_max, &c.robot.accel_max,
        &c.robot.decel_max, &c.robot.alpha_max, &c.robot.lat_accel_max, &c.robot.track,
        &c.dribble.v_aligned, &c.dribble.v_turning, &c.dribble.omega_max, &c.dribble.accel_max,
        &c.dribble.lost_time, &c.tol.pos, &c.tol.phi, &c.tol.v, &c.tol.capture_radius,
        &c.pose.k_phi, &c.pose.v_min, &c.pose.r_min, &c.pose.r_max, &c.pose.lead,
        &c.approach.lead, &c.approach.corridor, &c.approach.corridor_phi,
        &c.approach.margin, &c.approach.settle,
        &c.dribble.seat_tol, &c.dribble.seat_time, &c.dribble.seat_omega, &c.dribble.seat_k,
        &c.dribble.seat_decel, &c.dribble.seat_v,
    };
    const double bad[] = {0.0, -1.0, NAN, INFINITY};
    for (size_t f = 0; f < sizeof fields / sizeof fields[0]; ++f) {
        for (size_t b = 0; b < sizeof bad / sizeof bad[0]; ++b) {
            sr_config_default(&c);
            *fields[f] = bad[b];
            if (sr_config_validate(&c) != SR_E_CONFIG)
                fail_msg("field %zu with value %g accepted", f, bad[b]);
        }
    }
}

static void expect_bad(void (*edit)(sr_config_t *))
{
    sr_config_t c;
    sr_config_default(&c);
    edit(&c);
    assert_int_equal(sr_config_validate(&c), SR_E_CONFIG);
}

static void radii_reversed(sr_config_t *c) { c->pose.r_min = c->pose.r_max + 0.1; }
static void hysteresis_nan(sr_config_t *c) { c->pose.hyst_frac = NAN; }
static void funnel_too_wide(sr_config_t *c) { c->approach.corridor_phi = 2.0; }
static void dribble_faster(sr_config_t *c) { c->dribble.v_aligned = 2.5; }
static void turning_faster(sr_config_t *c) { c->dribble.v_turning = 1.5; }
static void dribble_turns_faster(sr_config_t *c) { c->dribble.omega_max = 5.0; }
static void creep_not_stopped(sr_config_t *c) { c->pose.v_min = c->tol.v; }
static void capture_too_wide(sr_config_t *c) { c->tol.capture_radius = 0.2; }
static void limit_below_dt(sr_config_t *c) { c->action_time_limit = 0.001; }
static void settle_too_long(sr_config_t *c) { c->approach.settle = c->approach.lead; }
static void seat_turns_faster(sr_config_t *c) { c->dribble.seat_omega = c->dribble.omega_spin + 0.1; }
static void seat_brakes_harder(sr_config_t *c) { c->dribble.seat_decel = c->dribble.decel_max + 0.1; }
static void seat_faster(sr_config_t *c) { c->dribble.seat_v = c->dribble.v_turning + 0.1; }
static void seat_wider_than_capture(sr_config_t *c) { c->dribble.seat_tol = c->tol.capture_radius; }
static void floor_above_turning(sr_config_t *c) { c->dribble.turn_v_floor = c->dribble.v_turning + 0.1; }
static void floor_negative(sr_config_t *c) { c->dribble.turn_v_floor = -0.1; }
static void floor_nan(sr_config_t *c) { c->dribble.turn_v_floor = NAN; }
static void robot_unknown(sr_config_t *c) { c->soccer_robot = 3; }

static void test_relations(void **state)
{
    (void)state;
    expect_bad(radii_reversed);
    expect_bad(hysteresis_nan);
    expect_bad(funnel_too_wide);
    expect_bad(dribble_faster);
    expect_bad(turning_faster);
    expect_bad(dribble_turns_faster);
    expect_bad(creep_not_stopped);
    expect_bad(capture_too_wide);
    expect_bad(limit_below_dt);
    expect_bad(settle_too_long);
    expect_bad(seat_turns_faster);
    expect_bad(seat_brakes_harder);
    expect_bad(seat_faster);
    expect_bad(seat_wider_than_capture);
    expect_bad(floor_above_turning);
    expect_bad(floor_negative);
    expect_bad(floor_nan);
    expect_bad(robot_unknown);
    /* A single planned radius is a valid (degenerate) range. */
    sr_config_t c;
    sr_config_default(&c);
    c.pose.r_min = c.pose.r_max;
    assert_int_equal(sr_config_validate(&c), SR_OK);
}

/* Each robot's limits are valid; the guide's differ where docs/dribbler.md says. */
static void test_robots(void **state)
{
    (void)state;
    sr_config_t roller, guide, c;
    assert_int_equal(sr_config_default(&c), SR_OK);
    assert_int_equal(sr_config_for_robot(&roller, SR_ROBOT_ROLLER), SR_OK);
    assert_int_equal(c.soccer_robot, SR_ROBOT_ROLLER); /* the default is the roller robot */
    assert_true(roller.dribble.omega_max == c.dribble.omega_max &&
                roller.action_time_limit == c.action_time_limit);
    assert_int_equal(sr_config_for_robot(&guide, SR_ROBOT_GUIDE), SR_OK);
    assert_int_equal(sr_config_validate(&guide), SR_OK);
    assert_int_equal(guide.soccer_robot, SR_ROBOT_GUIDE);
    assert_true(guide.dribble.omega_max == SR_GUIDE_DRIBBLE_OMEGA_MAX);
    assert_true(guide.dribble.turn_v_floor == SR_GUIDE_DRIBBLE_TURN_V_FLOOR);
    assert_true(guide.action_time_limit == SR_GUIDE_ACTION_TIME_LIMIT_S);
    assert_true(roller.dribble.turn_v_floor == 0.0);
    assert_int_equal(sr_config_for_robot(&c, 0), SR_E_ROBOT);
    assert_int_equal(sr_config_for_robot(NULL, SR_ROBOT_GUIDE), SR_E_ARG);
    assert_string_equal(sr_robot_name(SR_ROBOT_GUIDE), "guide");
    assert_int_equal(sr_robot_from_name("roller"), SR_ROBOT_ROLLER);
    assert_int_equal(sr_robot_from_name("tank"), 0);
    assert_int_equal(sr_robot_from_name(NULL), 0);
    assert_null(sr_robot_name(7));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_valid),
        cmocka_unit_test(test_positive_fields),
        cmocka_unit_test(test_relations),
        cmocka_unit_test(test_robots),
    };
    return cmocka_run_group_tests_name("config", tests, NULL, NULL);
}
