/* The dribbler keeps the ball when driving slowly and aligned, and loses it in a hard turn
 * or a hard stop; the held ball sits SR_DRIBBLER_OFFSET ahead of the robot centre. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "sim_test.h"
#include <math.h>

#include "soccer_trials.h"

static void holds_the_ball_driving_straight_at_0_3_m_s(void **state)
{
    (void)state;
    sim_soccer *w = sim_soccer_create(NULL);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, 0.0, 0.0, 0.0, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.3, 0.0, 6.0, 0.0, &r), SIM_OK);
    assert_true(r.held_throughout);
    assert_near(r.last.v, 0.3, 0.005);
    assert_near(r.last.x, -6.0 + 0.3 * 6.0, 0.1);
    /* the ball rides SR_DRIBBLER_OFFSET ahead, on the heading */
    assert_near(r.last.ball_rel_x, SIM_SOCCER_DRIBBLER_OFFSET, 0.002);
    assert_near(r.last.ball_rel_y, 0.0, 0.002);
    sim_soccer_destroy(w);
}

static void holds_the_ball_in_a_gentle_curve(void **state)
{
    (void)state;
    sim_soccer *w = sim_soccer_create(NULL);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, -3.0, 0.0, 0.3, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.3, 0.25, 4.0, 0.0, &r), SIM_OK);
    assert_true(r.held_throughout);
    sim_soccer_destroy(w);
}

static void loses_the_ball_in_a_hard_turn(void **state)
{
    (void)state;
    sim_soccer *w = sim_soccer_create(NULL);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, -3.0, 0.0, 0.3, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.3, 3.0, 3.0, 0.0, &r), SIM_OK);
    assert_false(r.held_throughout);
    assert_true(r.first_lost < 1.0);
    assert_false(r.last.ball_held);
    sim_soccer_destroy(w);
}

static void loses_the_ball_in_a_hard_stop(void **state)
{
    (void)state;
    sim_soccer_params p;
    sim_soccer_params_default(&p);
    p.drive.accel_limit = 6.0; /* a firmware that brakes harder than the roller can hold */
    p.wheel_torque_limit = 20.0;
    sim_soccer *w = sim_soccer_create(&p);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, 0.0, 0.0, 1.0, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.0, 0.0, 2.0, 0.0, &r), SIM_OK);
    assert_false(r.held_throughout);
    assert_true(r.last.ball_rel_x > SIM_SOCCER_DRIBBLER_OFFSET + 0.1); /* rolled away */
    sim_soccer_destroy(w);
}

static void stops_gently_with_the_ball(void **state)
{
    (void)state;
    sim_soccer_params p;
    sim_soccer_params_default(&p);
    p.drive.accel_limit = 1.0;
    sim_soccer *w = sim_soccer_create(&p);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, 0.0, 0.0, 1.0, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.0, 0.0, 2.0, 0.0, &r), SIM_OK);
    assert_true(r.held_throughout);
    assert_near(r.last.v, 0.0, 0.005);
    sim_soccer_destroy(w);
}

/* ---- the guide robot: a passive concave bar, no roller ------------------------------------ */

static sim_soccer *guide_world(double accel_limit)
{
    sim_soccer_params p;
    assert_int_equal(sim_soccer_params_for(SIM_ROBOT_GUIDE, &p), SIM_OK);
    if (accel_limit > 0.0)
        p.drive.accel_limit = accel_limit;
    sim_soccer *w = sim_soccer_create(&p);
    assert_non_null(w);
    return w;
}

static void guide_robot_holds_the_ball_straight_at_top_speed(void **state)
{
    (void)state;
    sim_soccer *w = guide_world(0.0);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-8.5, 0.0, 0.0, 0.0, &in);
    assert_int_equal(sim_trial_drive(w, &in, 2.0, 0.0, 5.0, 0.0, &r), SIM_OK);
    assert_true(r.held_throughout);
    assert_near(r.last.v, 2.0, 0.01);
    /* a ball resting on the bar's back sits at the dribbler offset, as in the roller robot */
    assert_near(r.last.ball_rel_x, SIM_SOCCER_DRIBBLER_OFFSET, 0.002);
    sim_soccer_destroy(w);
}

static void guide_robot_brakes_only_as_fast_as_the_ball_rolls_out(void **state)
{
    (void)state;
    /* Nothing pulls the ball back: braking harder than its rolling deceleration (0.5 m/s^2)
     * loses it, braking at that holds it. */
    sim_soccer *w = guide_world(1.0);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, 0.0, 0.0, 1.0, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.0, 0.0, 3.0, 0.0, &r), SIM_OK);
    assert_false(r.held_throughout);
    sim_soccer_destroy(w);
    w = guide_world(0.4);
    assert_int_equal(sim_trial_drive(w, &in, 0.0, 0.0, 4.0, 0.0, &r), SIM_OK);
    assert_true(r.held_throughout);
    sim_soccer_destroy(w);
}

static void guide_robot_cannot_turn_in_place_with_the_ball(void **state)
{
    (void)state;
    sim_soccer *w = guide_world(0.5);
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, 0.0, 0.0, 0.0, &in);
    assert_int_equal(sim_trial_drive(w, &in, 0.0, 0.5, 6.0, M_PI / 2, &r), SIM_OK);
    assert_false(r.held_throughout);
    sim_soccer_destroy(w);
}

static void guide_robot_holds_a_slow_wide_curve_but_not_the_roller_robots(void **state)
{
    (void)state;
    sim_soccer_init in;
    sim_trial_result r;
    sim_trial_init_held(-6.0, -3.0, 0.0, 0.3, &in);
    sim_soccer *w = guide_world(0.5);
    assert_int_equal(sim_trial_drive(w, &in, 0.3, 0.2, 4.0, 0.0, &r), SIM_OK);
    assert_true(r.held_throughout);
    /* the roller robot holds 1.25 rad/s here (docs/dribbler.md); the guide does not */
    assert_int_equal(sim_trial_drive(w, &in, 0.3, 1.0, 4.0, 0.0, &r), SIM_OK);
    assert_false(r.held_throughout);
    sim_soccer_destroy(w);
}

static void guide_robot_refuses_a_ball_inside_its_bar(void **state)
{
    (void)state;
    sim_soccer_params p;
    sim_soccer_params_for(SIM_ROBOT_GUIDE, &p);
    sim_soccer_init in;
    const char *why = NULL;
    sim_trial_init_held(0.0, 0.0, 0.0, 0.0, &in);
    assert_int_equal(sim_soccer_validate_init(&p, &in, &why), SIM_OK);
    in.ball_x = SIM_SOCCER_DRIBBLER_OFFSET - 0.02; /* 2 cm into the bar's back */
    assert_int_equal(sim_soccer_validate_init(&p, &in, &why), SIM_E_INVALID);
    assert_string_equal(why, "ball overlaps the robot");
    in.ball_x = 0.40;
    in.ball_y = 0.13; /* beside the pocket, through the bar's side: clear of the chassis */
    assert_int_equal(sim_soccer_validate_init(&p, &in, &why), SIM_E_INVALID);
}

static void robots_are_named_and_unknown_ones_refused(void **state)
{
    (void)state;
    assert_string_equal(sim_soccer_robot_name(SIM_ROBOT_ROLLER), "roller");
    assert_string_equal(sim_soccer_robot_name(SIM_ROBOT_GUIDE), "guide");
    assert_null(sim_soccer_robot_name(0));
    assert_int_equal(sim_soccer_robot_from_name("guide"), SIM_ROBOT_GUIDE);
    assert_int_equal(sim_soccer_robot_from_name("pioneer"), 0);
    assert_int_equal(sim_soccer_robot_from_name(NULL), 0);
    sim_soccer_params p;
    sim_soccer_params_default(&p);
    assert_int_equal(p.robot, SIM_ROBOT_ROLLER);
    assert_int_equal(sim_soccer_params_for(3, &p), SIM_E_INVALID);
    p.robot = 3;
    assert_null(sim_soccer_create(&p));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(holds_the_ball_driving_straight_at_0_3_m_s),
        cmocka_unit_test(holds_the_ball_in_a_gentle_curve),
        cmocka_unit_test(loses_the_ball_in_a_hard_turn),
        cmocka_unit_test(loses_the_ball_in_a_hard_stop),
        cmocka_unit_test(stops_gently_with_the_ball),
        cmocka_unit_test(guide_robot_holds_the_ball_straight_at_top_speed),
        cmocka_unit_test(guide_robot_brakes_only_as_fast_as_the_ball_rolls_out),
        cmocka_unit_test(guide_robot_cannot_turn_in_place_with_the_ball),
        cmocka_unit_test(guide_robot_holds_a_slow_wide_curve_but_not_the_roller_robots),
        cmocka_unit_test(guide_robot_refuses_a_ball_inside_its_bar),
        cmocka_unit_test(robots_are_named_and_unknown_ones_refused),
    };
    return cmocka_run_group_tests_name("sim_dribbler", tests, NULL, NULL);
}
