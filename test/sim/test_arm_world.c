/* The arm world: pendulum physics, the servo's torque, velocity and acceleration limits, the
 * stops, the servo stop, a PD hold, determinism, the tool geometry and input validation. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "sim_test.h"
#include <math.h>
#include <string.h>

#include "arm_world.h"

#define DT SIM_ARM_CONTROL_PERIOD

static sim_arm *make_world(const sim_arm_params *p, double q1, double q2, double qd1,
                           double qd2)
{
    sim_arm *w = sim_arm_create(p);
    assert_non_null(w);
    sim_arm_init in;
    memset(&in, 0, sizeof in);
    in.q[0] = q1;
    in.q[1] = q2;
    in.qdot[0] = qd1;
    in.qdot[1] = qd2;
    assert_int_equal(sim_arm_reset(w, &in), SIM_ARM_OK);
    return w;
}

static sim_arm_state step(sim_arm *w, double t1, double t2)
{
    const double tau[2] = {t1, t2};
    assert_int_equal(sim_arm_step(w, tau), SIM_ARM_OK);
    sim_arm_state s;
    sim_arm_get_state(w, &s);
    return s;
}

/* No friction: the pure rigid-body pendulum. */
static void frictionless(sim_arm_params *p)
{
    sim_arm_params_default(p);
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
        p->joint[i].viscous = p->joint[i].coulomb = 0.0;
}

static void link_figures_are_the_documented_ones(void **state)
{
    (void)state;
    sim_arm_params p;
    sim_arm_params_default(&p);
    double m, com, inertia;
    sim_arm_link_inertia(&p, &m, &com, &inertia);
    /* docs/simulator.md: 2.5 kg, centre of mass 0.45 m out, 0.575 kg m^2 about the tilt axis */
    assert_near(m, 2.5, 1e-12);
    assert_near(com, 0.45, 1e-12);
    assert_near(inertia, 0.5753, 1e-4);
    /* the link can be held level with margin */
    assert_true(m * p.gravity * com < 0.6 * p.joint[SIM_ARM_TILT].torque_limit);
}

/* Released at q2 from rest with zero torque: the tilt starts at -m g l_c cos q2 / I (less the
 * dry friction). Over one 10 ms period qdot = alpha t, and q2 - q0 = alpha t (t + h) / 2 with
 * ODE's semi-implicit Euler steps h, to 0.5 %. */
static void check_release(const sim_arm_params *p, double q2, double friction)
{
    double m, lc, inertia;
    sim_arm_link_inertia(p, &m, &lc, &inertia);
    const double alpha = -(m * p->gravity * lc * cos(q2) - friction) / inertia;
    sim_arm *w = make_world(p, 0.3, q2, 0.0, 0.0);
    sim_arm_state s = step(w, 0.0, 0.0);
    assert_near(s.qdot[SIM_ARM_TILT] / DT, alpha, 0.005 * fabs(alpha));
    const double h = DT / SIM_ARM_STEPS_PER_PERIOD;
    assert_near(2.0 * (s.q[SIM_ARM_TILT] - q2) / (DT * (DT + h)), alpha, 0.005 * fabs(alpha));
    assert_near(s.q[SIM_ARM_PAN], 0.3, 1e-9); /* gravity has no moment about the pan axis */
    assert_near(s.torque[SIM_ARM_TILT], 0.0, 1e-9);
    sim_arm_destroy(w);
}

static void free_fall_starts_at_the_pendulum_acceleration(void **state)
{
    (void)state;
    sim_arm_params p;
    frictionless(&p);
    check_release(&p, 0.0, 0.0);
    check_release(&p, 0.8, 0.0);
    check_release(&p, -1.0, 0.0);
    /* with the nominal dry friction, which acts from the first step (the viscous part, 1 %
       of the torque over this period, is left out) */
    sim_arm_params_default(&p);
    p.joint[SIM_ARM_TILT].viscous = 0.0;
    check_release(&p, 0.0, p.joint[SIM_ARM_TILT].coulomb);
    check_release(&p, 1.2, p.joint[SIM_ARM_TILT].coulomb);
}

/* Small swings about hanging straight down: period 2 pi sqrt(I / (m g l_c)) to 0.3 %. */
static void small_swings_have_the_pendulum_period(void **state)
{
    (void)state;
    sim_arm_params p;
    frictionless(&p);
    double m, lc, inertia;
    sim_arm_link_inertia(&p, &m, &lc, &inertia);
    const double period = 2.0 * M_PI * sqrt(inertia / (m * p.gravity * lc));
    sim_arm *w = make_world(&p, 0.0, -M_PI / 2 + 0.05, 0.0, 0.0);
    double crossings[8];
    int n = 0;
    double prev = 0.0;
    for (int k = 0; k < 800 && n < 8; k++) {
        sim_arm_state s = step(w, 0.0, 0.0);
        const double x = s.q[SIM_ARM_TILT] + M_PI / 2;
        if (k > 0 && (prev < 0.0) != (x < 0.0)) /* interpolated zero crossing */
            crossings[n++] = ((double)k + prev / (prev - x)) * DT;
        prev = x;
    }
    assert_int_equal(n, 8);
    const double measured = (crossings[7] - crossings[1]) / 3.0;
    assert_near(measured, period, 0.003 * period);
    sim_arm_destroy(w);
}

static void torque_is_clipped_to_the_limit(void **state)
{
    (void)state;
    sim_arm_params p;
    frictionless(&p);
    const double tmax = p.joint[SIM_ARM_TILT].torque_limit;
    /* With a high acceleration limit, lifting from level at 100 N m accelerates at
       (tmax - m g l_c) / I: the command is clipped to the torque limit. */
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
        p.joint[i].accel_limit = 1000.0;
    double m, lc, inertia;
    sim_arm_link_inertia(&p, &m, &lc, &inertia);
    sim_arm *w = make_world(&p, 0.0, 0.0, 0.0, 0.0);
    sim_arm_state s = step(w, 0.0, 100.0);
    const double alpha = (tmax - m * p.gravity * lc) / inertia;
    assert_near(s.qdot[SIM_ARM_TILT] / DT, alpha, 0.005 * alpha);
    assert_near(s.torque[SIM_ARM_TILT], tmax, 1e-9);
    s = step(w, 0.0, -100.0);
    assert_near(s.torque[SIM_ARM_TILT], -tmax, 1e-9);
    sim_arm_destroy(w);

    /* Nominal arm pressed against a stop: nothing moves, the full limit is applied. */
    sim_arm_params_default(&p);
    w = make_world(&p, 0.0, p.joint[SIM_ARM_TILT].hi_stop, 0.0, 0.0);
    for (int k = 0; k < 50; k++)
        s = step(w, 0.0, 1e6);
    assert_near(s.torque[SIM_ARM_TILT], tmax, 1e-9);
    sim_arm_destroy(w);
}

static void stops_hold_against_the_full_torque(void **state)
{
    (void)state;
    sim_arm_params p;
    sim_arm_params_default(&p);
    const sim_arm_joint_params *pan = &p.joint[SIM_ARM_PAN], *tilt = &p.joint[SIM_ARM_TILT];
    /* driven at top speed into the upper stops, then held there for 3 s */
    sim_arm *w = make_world(&p, pan->hi_stop - 0.5, tilt->hi_stop - 0.5, 0.0, 0.0);
    double worst[2] = {-10.0, -10.0};
    for (int k = 0; k < 400; k++) {
        sim_arm_state s = step(w, 50.0, 50.0);
        for (int i = 0; i < 2; i++)
            worst[i] = fmax(worst[i], s.q[i]);
        if (k == 399)
            for (int i = 0; i < 2; i++)
                assert_near(s.qdot[i], 0.0, 1e-6);
    }
    /* the buffers give a few mrad at 2 rad/s and hold the torque at 1 mrad */
    assert_true(worst[SIM_ARM_PAN] < pan->hi_stop + 0.02);
    assert_true(worst[SIM_ARM_TILT] < tilt->hi_stop + 0.02);
    sim_arm_state s;
    sim_arm_get_state(w, &s);
    assert_near(s.q[SIM_ARM_PAN], pan->hi_stop, 0.002);
    assert_near(s.q[SIM_ARM_TILT], tilt->hi_stop, 0.002);
    sim_arm_destroy(w);

    /* and the lower ones */
    w = make_world(&p, pan->lo_stop + 0.5, tilt->lo_stop + 0.5, 0.0, 0.0);
    for (int k = 0; k < 400; k++)
        s = step(w, -50.0, -50.0);
    assert_near(s.q[SIM_ARM_PAN], pan->lo_stop, 0.002);
    assert_near(s.q[SIM_ARM_TILT], tilt->lo_stop, 0.002);
    sim_arm_destroy(w);
}

/* Under the full torque the speed never exceeds the velocity limit, and the acceleration the
 * servo drives never exceeds the acceleration limit. TOL: the rate read after a step is off
 * the servo's constraint by O((omega h)^2) relative, as the pan turns the tilt axis within the
 * step (2e-6 at 1.5 rad/s). */
#define TOL 1e-5
static void velocity_and_acceleration_limits_hold_under_full_torque(void **state)
{
    (void)state;
    sim_arm_params p;
    sim_arm_params_default(&p);
    const double vmax = p.joint[SIM_ARM_PAN].velocity_limit;
    const double amax = p.joint[SIM_ARM_PAN].accel_limit;
    /* pan and tilt (downwards, with gravity) both driven at the full torque */
    sim_arm *w = make_world(&p, -2.5, 1.5, 0.0, 0.0);
    double prev[2] = {0.0, 0.0}, top[2] = {0.0, 0.0};
    for (int k = 0; k < 150; k++) {
        sim_arm_state s = step(w, 1e3, -1e3);
        for (int i = 0; i < 2; i++) {
            assert_true(fabs(s.qdot[i]) <= vmax + TOL);
            assert_true(fabs(s.qdot[i] - prev[i]) <= amax * DT + TOL);
            top[i] = fmax(top[i], fabs(s.qdot[i]));
            prev[i] = s.qdot[i];
        }
    }
    /* the limits are reached, at the rate allowed: top speed after 0.2 s */
    assert_near(top[SIM_ARM_PAN], vmax, TOL);
    assert_near(top[SIM_ARM_TILT], vmax, TOL);
    sim_arm_destroy(w);

    /* the pan from rest: exactly the acceleration limit until the top speed */
    w = make_world(&p, -2.5, 0.0, 0.0, 0.0);
    sim_arm_state s = step(w, 1e3, 0.0);
    assert_near(s.qdot[SIM_ARM_PAN], amax * DT, 1e-7);
    sim_arm_destroy(w);

    /* falling from the top with zero torque: gravity alone would pass the velocity limit
       (about 6 rad/s at the bottom); the servo brakes at it */
    w = make_world(&p, 0.0, 1.4, 0.0, 0.0); /* leaning forwards from vertical */
    double fastest = 0.0;
    for (int k = 0; k < 200; k++) {
        s = step(w, 0.0, 0.0);
        fastest = fmax(fastest, fabs(s.qdot[SIM_ARM_TILT]));
        assert_true(fabs(s.qdot[SIM_ARM_TILT]) <= vmax + TOL);
    }
    assert_near(fastest, vmax, TOL);
    sim_arm_destroy(w);
}

/* A gentle command is not touched by the limits: the link accelerates at tau / I. */
static void a_gentle_command_is_applied_as_is(void **state)
{
    (void)state;
    sim_arm_params p;
    frictionless(&p);
    double m, lc, inertia;
    sim_arm_link_inertia(&p, &m, &lc, &inertia);
    sim_arm *w = make_world(&p, 0.0, 0.0, 0.0, 0.0);
    /* hold level plus 2 N m: 3.5 rad/s^2, inside the 10 rad/s^2 limit */
    const double hold = m * p.gravity * lc;
    sim_arm_state s = step(w, 0.0, hold + 2.0);
    assert_near(s.torque[SIM_ARM_TILT], hold + 2.0, 1e-9);
    assert_near(s.qdot[SIM_ARM_TILT] / DT, 2.0 / inertia, 0.005 * 2.0 / inertia);
    sim_arm_destroy(w);
}

static void the_servo_stop_ramps_down_and_holds(void **state)
{
    (void)state;
    sim_arm_params p;
    sim_arm_params_default(&p);
    const double amax = p.joint[SIM_ARM_TILT].accel_limit;
    sim_arm *w = make_world(&p, 0.0, 0.2, 1.5, -1.5);
    sim_arm_state s;
    double prev[2] = {1.5, -1.5};
    for (int k = 0; k < 100; k++) {
        assert_int_equal(sim_arm_step_stop(w), SIM_ARM_OK);
        sim_arm_get_state(w, &s);
        for (int i = 0; i < 2; i++) {
            assert_true(fabs(s.qdot[i]) <= fabs(prev[i]) + TOL); /* never speeds up */
            assert_true(fabs(s.qdot[i] - prev[i]) <= amax * DT + TOL);
            prev[i] = s.qdot[i];
        }
    }
    assert_true(s.stopping);
    /* stopped from 1.5 rad/s in 0.15 s, and holding against gravity since */
    assert_near(s.qdot[SIM_ARM_PAN], 0.0, 1e-6);
    assert_near(s.qdot[SIM_ARM_TILT], 0.0, 1e-6);
    const double q2 = s.q[SIM_ARM_TILT];
    assert_near(q2, 0.2 - 0.5 * 1.5 * 1.5 / amax, 0.02);
    for (int k = 0; k < 300; k++)
        sim_arm_step_stop(w);
    sim_arm_get_state(w, &s);
    assert_near(s.q[SIM_ARM_TILT], q2, 1e-4);
    assert_true(s.torque[SIM_ARM_TILT] > 5.0); /* carrying the link */
    sim_arm_destroy(w);
}

/* PD on both joints with gravity feed-forward reaches the set-point and stays. */
static void a_pd_hold_converges(void **state)
{
    (void)state;
    sim_arm_params p;
    sim_arm_params_default(&p);
    double m, lc, inertia;
    sim_arm_link_inertia(&p, &m, &lc, &inertia);
    const double goal[2] = {0.8, 0.4}, kp = 200.0, kd = 30.0;
    sim_arm *w = make_world(&p, -0.5, -0.6, 0.0, 0.0);
    sim_arm_state s;
    sim_arm_get_state(w, &s);
    for (int k = 0; k < 400; k++) {
        double tau[2];
        for (int i = 0; i < 2; i++)
            tau[i] = kp * (goal[i] - s.q[i]) - kd * s.qdot[i];
        tau[SIM_ARM_TILT] += m * p.gravity * lc * cos(s.q[SIM_ARM_TILT]);
        assert_int_equal(sim_arm_step(w, tau), SIM_ARM_OK);
        sim_arm_get_state(w, &s);
    }
    /* within the dry friction's dead band (0.4 N m / kp = 2 mrad) after 4 s */
    for (int i = 0; i < 2; i++) {
        assert_near(s.q[i], goal[i], 0.003);
        assert_near(s.qdot[i], 0.0, 1e-3);
    }
    double tip[3];
    sim_arm_tool_position(p.link_length, goal, tip);
    for (int k = 0; k < 3; k++)
        assert_near(s.tool[k], tip[k], 0.003);
    sim_arm_destroy(w);
}

/* The tool tip is where p(q) says, wherever the joints are (sign conventions). */
static void the_tool_tip_follows_the_kinematics(void **state)
{
    (void)state;
    sim_arm_params p;
    sim_arm_params_default(&p);
    const double qs[][2] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 0.7}, {-2.5, -1.2}, {2.9, 1.9}};
    for (size_t c = 0; c < sizeof qs / sizeof qs[0]; c++) {
        sim_arm *w = make_world(&p, qs[c][0], qs[c][1], 0.0, 0.0);
        sim_arm_state s;
        sim_arm_get_state(w, &s);
        double tip[3];
        sim_arm_tool_position(p.link_length, qs[c], tip);
        for (int i = 0; i < 2; i++)
            assert_near(s.q[i], qs[c][i], 1e-12);
        for (int k = 0; k < 3; k++)
            assert_near(s.tool[k], tip[k], 1e-12);
        /* and after moving: read angles and tip agree (to the joints' few-um drift) */
        for (int k = 0; k < 30; k++)
            s = step(w, 3.0, 8.0);
        sim_arm_tool_position(p.link_length, s.q, tip);
        for (int k = 0; k < 3; k++)
            assert_near(s.tool[k], tip[k], 1e-5);
        sim_arm_destroy(w);
    }
    /* +pan turns towards +y, +tilt raises the tip */
    const double q[2] = {0.5, 0.5};
    double tip[3];
    sim_arm_tool_position(0.6, q, tip);
    assert_true(tip[1] > 0.0 && tip[2] > 0.0);
}

/* Initial speeds are taken over exactly (both joints, coupled bodies). */
static void reset_speeds_are_the_joint_speeds(void **state)
{
    (void)state;
    sim_arm *w = make_world(NULL, 0.4, -0.3, 1.2, -0.7);
    sim_arm_state s;
    sim_arm_get_state(w, &s);
    assert_near(s.qdot[SIM_ARM_PAN], 1.2, 1e-12);
    assert_near(s.qdot[SIM_ARM_TILT], -0.7, 1e-12);
    sim_arm_destroy(w);
}

static void command(int64_t k, double tau[2])
{
    const double t = (double)k * DT;
    tau[0] = 8.0 * sin(1.7 * t) + (k % 97 == 0 ? 30.0 : 0.0);
    tau[1] = 9.0 + 6.0 * sin(2.3 * t);
}

#define N_TICKS 500
static double run_a[N_TICKS][SIM_ARM_SNAPSHOT_LEN];
static double run_b[N_TICKS][SIM_ARM_SNAPSHOT_LEN];

static void run_and_record(sim_arm *w, const sim_arm_init *in,
                           double (*out)[SIM_ARM_SNAPSHOT_LEN])
{
    assert_int_equal(sim_arm_reset(w, in), SIM_ARM_OK);
    for (int64_t k = 0; k < N_TICKS; k++) {
        double tau[2];
        command(k, tau);
        if (k >= 400)
            assert_int_equal(sim_arm_step_stop(w), SIM_ARM_OK);
        else
            assert_int_equal(sim_arm_step(w, tau), SIM_ARM_OK);
        sim_arm_snapshot(w, out[k]);
    }
}

static void same_reset_and_commands_give_identical_trajectories(void **state)
{
    (void)state;
    sim_arm_init in;
    memset(&in, 0, sizeof in);
    in.seed = 7;
    in.q[0] = -1.0;
    in.q[1] = 0.3;
    in.qdot[0] = 0.5;
    sim_arm *w1 = sim_arm_create(NULL), *w2 = sim_arm_create(NULL);
    run_and_record(w1, &in, run_a);
    /* a second world, after an unrelated episode in it */
    sim_arm_init other = in;
    other.q[1] = 1.5;
    assert_int_equal(sim_arm_reset(w2, &other), SIM_ARM_OK);
    for (int k = 0; k < 100; k++) {
        const double tau[2] = {20.0, -20.0};
        sim_arm_step(w2, tau);
    }
    run_and_record(w2, &in, run_b);
    assert_memory_equal(run_a, run_b, sizeof run_a);
    run_and_record(w1, &in, run_b); /* and the same world again */
    assert_memory_equal(run_a, run_b, sizeof run_a);
    /* not trivial: the pan swept, the tilt moved */
    assert_true(fabs(run_a[399][13 + 0] - run_a[0][13 + 0]) > 0.05);
    sim_arm_destroy(w1);
    sim_arm_destroy(w2);
}

static void non_finite_torques_are_refused(void **state)
{
    (void)state;
    sim_arm *w = make_world(NULL, 0.1, 0.2, 0.3, 0.0);
    double before[SIM_ARM_SNAPSHOT_LEN], after[SIM_ARM_SNAPSHOT_LEN];
    sim_arm_snapshot(w, before);
    const double nan = (double)NAN, inf = (double)INFINITY;
    const double bad[][2] = {{nan, 0.0}, {0.0, nan}, {inf, 0.0}, {0.0, -inf}};
    for (size_t c = 0; c < 4; c++)
        assert_int_equal(sim_arm_step(w, bad[c]), SIM_ARM_E_NOT_FINITE);
    sim_arm_snapshot(w, after);
    assert_memory_equal(before, after, sizeof before);
    assert_string_equal(sim_arm_status_str(SIM_ARM_E_NOT_FINITE), "a value is NaN or infinite");
    sim_arm_destroy(w);
}

static void bad_initial_states_are_refused(void **state)
{
    (void)state;
    sim_arm *w = make_world(NULL, 0.1, 0.2, 0.0, 0.0);
    const sim_arm_params *p = sim_arm_get_params(w);
    double before[SIM_ARM_SNAPSHOT_LEN], after[SIM_ARM_SNAPSHOT_LEN];
    sim_arm_snapshot(w, before);
    sim_arm_init in;
    const char *why = NULL;
    memset(&in, 0, sizeof in);
    in.q[1] = p->joint[SIM_ARM_TILT].hi_stop + 0.01;
    assert_int_equal(sim_arm_validate_init(p, &in, &why), SIM_ARM_E_INVALID);
    assert_string_equal(why, "tilt angle outside its stops");
    assert_int_equal(sim_arm_reset(w, &in), SIM_ARM_E_INVALID);
    memset(&in, 0, sizeof in);
    in.qdot[0] = p->joint[SIM_ARM_PAN].velocity_limit + 0.01;
    assert_int_equal(sim_arm_reset(w, &in), SIM_ARM_E_INVALID);
    memset(&in, 0, sizeof in);
    in.q[0] = (double)NAN;
    assert_int_equal(sim_arm_reset(w, &in), SIM_ARM_E_NOT_FINITE);
    sim_arm_snapshot(w, after);
    assert_memory_equal(before, after, sizeof before);
    sim_arm_destroy(w);

    sim_arm_params bad;
    sim_arm_params_default(&bad);
    bad.joint[SIM_ARM_PAN].hi_stop = 4.0; /* the hinge angle wraps at pi */
    assert_null(sim_arm_create(&bad));
    sim_arm_params_default(&bad);
    bad.tube_mass = (double)NAN;
    assert_int_equal(sim_arm_params_validate(&bad, &why), SIM_ARM_E_INVALID);
    assert_null(sim_arm_create(&bad));
}

/* Last: ODE had nothing to complain about in any of the above (the servo's parallel rows). */
static void the_solver_never_complained(void **state)
{
    (void)state;
    assert_int_equal(sim_arm_solver_messages(), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(link_figures_are_the_documented_ones),
        cmocka_unit_test(free_fall_starts_at_the_pendulum_acceleration),
        cmocka_unit_test(small_swings_have_the_pendulum_period),
        cmocka_unit_test(torque_is_clipped_to_the_limit),
        cmocka_unit_test(stops_hold_against_the_full_torque),
        cmocka_unit_test(velocity_and_acceleration_limits_hold_under_full_torque),
        cmocka_unit_test(a_gentle_command_is_applied_as_is),
        cmocka_unit_test(the_servo_stop_ramps_down_and_holds),
        cmocka_unit_test(a_pd_hold_converges),
        cmocka_unit_test(the_tool_tip_follows_the_kinematics),
        cmocka_unit_test(reset_speeds_are_the_joint_speeds),
        cmocka_unit_test(same_reset_and_commands_give_identical_trajectories),
        cmocka_unit_test(non_finite_torques_are_refused),
        cmocka_unit_test(bad_initial_states_are_refused),
        cmocka_unit_test(the_solver_never_complained),
    };
    return cmocka_run_group_tests_name("sim_arm_world", tests, NULL, NULL);
}
