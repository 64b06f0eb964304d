/* Arm executor: a chain of three reach actions on the test's own 2-joint arm at 100 Hz.
 * Hand-overs on the tick the post-condition holds, without stopping when the way-point
 * velocities are not zero and with a stop at each way-point with the default fill; events
 * (the measured start, the executed duration, refinement); the time limit and the reach's
 * own overrun; refused and rescued starts (a way-point velocity lowered, a start velocity
 * shifted); NaN states; and the hold that keeps the arm up
 * after the chain, on a failure and without a chain. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "arm_plant.h"
#include "exec_test.h"
#include "sr/arm_exec.h"
#include "sr/sr.h"

#define DT 0.01
#define MAX_TICKS 1500
#define PAN SR_REACH_PAN
#define TILT SR_REACH_TILT

/* ---- the plant (arm_plant.h) ---------------------------------------------------------- */

static void arm_apply(arm_t *a, const sr_arm_exec_cmd_t *cmd)
{
    arm_step(a, cmd->torque);
}

static sr_arm_exec_joints_t joints(const arm_t *a)
{
    return (sr_arm_exec_joints_t){{a->q[0], a->q[1]}, {a->qd[0], a->qd[1]}};
}

/* ---- chains --------------------------------------------------------------------------- */

/* The way-points: the pan moves on through 1 and 2, the tilt rises through 1 and turns at 2,
 * so the velocities below are feasible ramps (docs/reach.md). */
static const double WP[4][2] = {{-0.6, -0.3}, {-0.1, 0.2}, {0.4, 0.6}, {0.9, 0.3}};
/* Velocities at the way-points that keep the arm moving. */
static const double MOVING[4][2] = {{0, 0}, {0.8, 0.6}, {0.8, 0.0}, {0, 0}};

static int32_t pid(int w, int i) /* way-point w's q pan, q tilt, v pan, v tilt */
{
    return 10 * w + i + 1;
}

/* A chain of reaches through way-points w0..w0+n, mode `mode`. vel: the velocities bound
 * at the way-points (NULL: free at the inner ones, within feasible ranges; bound 0 at the
 * ends and where the tilt turns). */
static void make_chain(sr_chain_t *c, const double wp[][2], int n, const double (*vel)[2],
                       int32_t mode)
{
    static const double v_hi[4][2] = {{0, 0}, {1.2, 1.0}, {1.2, 0.0}, {0, 0}};
    sr_chain_reset(c);
    for (int k = 0; k < n; ++k) {
        sr_chain_action_t a = {.type = SR_ACTIONS_REACH, .n_params = 8};
        for (int side = 0; side < 2; ++side) {
            const int w = k + side;
            for (int j = 0; j < 2; ++j) {
                a.params[4 * side + j] = bound(pid(w, j), wp[w][j]);
                const bool inner = w > 0 && w < n;
                a.params[4 * side + 2 + j] =
                    vel != NULL || !inner || v_hi[w][j] == 0.0
                        ? bound(pid(w, 2 + j), vel != NULL ? vel[w][j] : 0.0)
                        : range(pid(w, 2 + j), 0.0, v_hi[w][j]);
            }
        }
        assert_int_equal(sr_chain_add(c, &a), SR_OK);
    }
    assert_int_equal(sr_chain_validate(c), SR_OK);
    assert_int_equal(sr_chain_fill(c, mode), SR_OK);
}

/* ---- running it ----------------------------------------------------------------------- */

typedef struct {
    events_t events;
    sr_status status;    /* of the last step */
    int n_ticks;         /* steps taken */
    int end_tick;        /* the first tick that did not return SR_OK, -1: none */
    double q[MAX_TICKS][2], qd[MAX_TICKS][2], tau[MAX_TICKS][2];
} run_t;

static sr_arm_exec_t exec;
static sr_clock_manual_t manual;
static sr_clock_t clock_;

static void start_exec(const sr_arm_exec_config_t *cfg, run_t *out)
{
    memset(out, 0, sizeof *out);
    out->end_tick = -1;
    sr_clock_init_manual(&clock_, &manual, 0);
    assert_int_equal(sr_arm_exec_init(&exec, cfg, &clock_, record, &out->events, NULL), SR_OK);
}

/* Steps the executor on the plant for ticks k0..k0+n-1, recording everything, the plant
 * stepped with every command. stop: return after the first tick that is not SR_OK (the
 * chain's end or failure); otherwise keep going (the hold). */
static void run_ticks(arm_t *arm, run_t *out, int k0, int n, bool stop)
{
    for (int k = k0; k < k0 + n && k < MAX_TICKS; ++k) {
        sr_clock_manual_set(&manual, (int64_t)k * SR_CONTROL_PERIOD_US);
        const sr_arm_exec_joints_t s = joints(arm);
        sr_arm_exec_cmd_t cmd;
        out->status = sr_arm_exec_step(&exec, &s, k, &cmd);
        for (int i = 0; i < 2; ++i) {
            out->q[k][i] = arm->q[i];
            out->qd[k][i] = arm->qd[i];
            out->tau[k][i] = cmd.torque[i];
            assert_true(fabs(cmd.torque[i]) <= SR_REACH_TORQUE_MAX);
        }
        out->n_ticks = k + 1;
        arm_apply(arm, &cmd);
        if (out->status != SR_OK && out->end_tick < 0)
            out->end_tick = k;
        if (stop && out->status != SR_OK)
            return;
    }
}

static void run_chain(const sr_chain_t *chain, const sr_arm_exec_config_t *cfg, arm_t *arm,
                      run_t *out)
{
    start_exec(cfg, out);
    assert_int_equal(sr_arm_exec_load(&exec, chain), SR_OK);
    run_ticks(arm, out, 0, MAX_TICKS, true);
}

static double speed(const run_t *r, int64_t k)
{
    return hypot(r->qd[k][0], r->qd[k][1]);
}

static double total(const run_t *r)
{
    const events_t *e = &r->events;
    return (double)(e->ev[e->n - 1].end_tick - e->ev[0].start_tick) * DT;
}

/* Every event of a completed chain: consecutive, the measured start, the goal reached. */
static void check_events(const run_t *r, const sr_chain_t *chain, const double (*vel)[2])
{
    assert_int_equal(r->events.n, chain->n_actions);
    for (int k = 0; k < r->events.n; ++k) {
        const sr_exec_event_t *e = &r->events.ev[k];
        assert_int_equal(e->action_index, k);
        assert_int_equal(e->n_actions, chain->n_actions);
        assert_int_equal(e->action_type, SR_ACTIONS_REACH);
        assert_string_equal(e->name, "reach");
        assert_int_equal(e->n_params, 8);
        assert_int_equal(e->status, SR_OK);
        assert_true(e->start_tick == (k == 0 ? 0 : r->events.ev[k - 1].end_tick));
        assert_true(e->executed_duration == (double)(e->end_tick - e->start_tick) * DT);
        assert_true(e->end_us == e->end_tick * SR_CONTROL_PERIOD_US);
        /* The start is the measured state of the start tick, bit for bit. */
        const int64_t s = e->start_tick, t = e->end_tick;
        for (int j = 0; j < 2; ++j) {
            assert_true(e->param[SR_REACH_P_Q0_PAN + j] == r->q[s][j]);
            assert_true(e->param[SR_REACH_P_V0_PAN + j] == r->qd[s][j]);
            assert_true(e->param[SR_REACH_P_Q1_PAN + j] == WP[k + 1][j]);
            assert_int_equal(e->param_id[SR_REACH_P_Q1_PAN + j], pid(k + 1, j));
            /* The arm is at the way-point at the way-point's velocity when the event goes. */
            const double v1 = e->param[SR_REACH_P_V1_PAN + j];
            if (vel != NULL)
                assert_true(v1 == vel[k + 1][j]);
            if (fabs(r->q[t][j] - WP[k + 1][j]) > SR_REACH_TOL_Q ||
                fabs(r->qd[t][j] - v1) > SR_REACH_TOL_V)
                fail_msg("action %d joint %d ended at (%.4f, %.4f), goal (%.4f, %.4f)", k, j,
                         r->q[t][j], r->qd[t][j], WP[k + 1][j], v1);
        }
    }
}

/* ---- tests ---------------------------------------------------------------------------- */

/* Non-zero way-point velocities: the next reach starts on the tick the previous one is
 * done, and the arm passes the way-points at speed. Then it holds at the last one. */
static void test_chain_without_stopping(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    make_chain(&chain, WP, 3, MOVING, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_DONE);
    check_events(&r, &chain, MOVING);
    for (int k = 0; k + 1 < r.events.n; ++k) {
        const int64_t t = r.events.ev[k].end_tick;
        if (speed(&r, t) < 0.6)
            fail_msg("hand-over %d at %.3f rad/s", k, speed(&r, t));
        /* and the torque of that tick already comes from the next reach: the arm goes on */
        assert_true(speed(&r, t + 1) > 0.6);
    }
    assert_int_equal(sr_arm_exec_get_state(&exec), SR_EXEC_DONE);
    assert_true(total(&r) > 1.0 && total(&r) < 4.0);
}

/* The default fill: every free way-point velocity is 0, so the arm stops at each; it takes
 * longer than the chain that keeps moving. */
static void test_default_fill_stops(void **state)
{
    (void)state;
    static sr_chain_t chain, moving;
    static run_t r, m;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    assert_int_equal(chain.n_free, 3); /* pan and tilt at 1, pan at 2 */
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_DONE);
    check_events(&r, &chain, NULL);
    for (int k = 0; k < r.events.n; ++k) {
        const sr_exec_event_t *e = &r.events.ev[k];
        assert_true(e->param[SR_REACH_P_V1_PAN] == 0.0 && e->param[SR_REACH_P_V1_TILT] == 0.0);
        assert_true(speed(&r, e->end_tick) <= SR_REACH_TOL_V * 1.5);
    }
    assert_true(r.events.ev[0].is_free[SR_REACH_P_V1_PAN]);
    assert_false(r.events.ev[0].is_free[SR_REACH_P_Q1_PAN]);

    make_chain(&moving, WP, 3, MOVING, SR_CHAIN_MODE_DEFAULT);
    arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&moving, &cfg, &arm, &m);
    assert_int_equal(m.status, SR_DONE);
    if (!(total(&m) < total(&r) - 0.3))
        fail_msg("moving on took %.2f s, stopping %.2f s", total(&m), total(&r));
}

/* After the chain the arm holds its last position against gravity: it neither falls nor
 * drifts, and the tilt's torque is the gravity torque. */
static void test_hold_after_the_end(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_DONE);
    const int k_end = r.n_ticks - 1;
    const double q_end[2] = {r.q[k_end][0], r.q[k_end][1]};
    const int n = 300; /* 3 s */
    run_ticks(&arm, &r, k_end + 1, n, false);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.n, 3); /* no more events */
    const int last = k_end + n;
    for (int k = k_end; k <= last; ++k)
        for (int j = 0; j < 2; ++j)
            if (fabs(r.q[k][j] - q_end[j]) > 0.003)
                fail_msg("tick %d joint %d at %.4f, held at %.4f", k, j, r.q[k][j], q_end[j]);
    assert_true(fabs(r.qd[last][0]) < 1e-3 && fabs(r.qd[last][1]) < 1e-3);
    assert_true(fabs(r.tau[last][TILT] - 11.0 * cos(r.q[last][TILT])) < 0.5);
    /* Zero torque would not do: the same arm left alone falls. */
    arm_t alone = arm;
    const sr_arm_exec_cmd_t zero = {{0.0, 0.0}};
    for (int k = 0; k < 50; ++k)
        arm_apply(&alone, &zero);
    assert_true(alone.q[TILT] < arm.q[TILT] - 0.2);
}

/* Without a chain the executor holds where the first state finds the arm (SR_IDLE); after
 * sr_arm_exec_hold_reset it holds where the next state is (a new episode). */
static void test_idle_hold(void **state)
{
    (void)state;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    start_exec(&cfg, &r);
    arm_t arm = arm_at(0.2, 0.4);
    run_ticks(&arm, &r, 0, 200, false);
    assert_int_equal(r.status, SR_IDLE);
    assert_true(fabs(arm.q[0] - 0.2) < 0.003 && fabs(arm.q[1] - 0.4) < 0.003);
    /* Reset elsewhere: without re-anchoring the hold would pull the arm back. */
    assert_int_equal(sr_arm_exec_hold_reset(&exec), SR_OK);
    arm = arm_at(-0.3, -0.2);
    run_ticks(&arm, &r, 200, 200, false);
    assert_true(fabs(arm.q[0] + 0.3) < 0.003 && fabs(arm.q[1] + 0.2) < 0.003);
    /* sr_arm_exec_hold holds without starting a loaded chain. */
    static sr_chain_t chain;
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    assert_int_equal(sr_arm_exec_load(&exec, &chain), SR_OK);
    const sr_arm_exec_joints_t s = joints(&arm);
    sr_arm_exec_cmd_t cmd;
    assert_int_equal(sr_arm_exec_hold(&exec, &s, &cmd), SR_OK);
    assert_int_equal(sr_arm_exec_get_state(&exec), SR_EXEC_LOADED);
    assert_true(fabs(cmd.torque[TILT] - 11.0 * cos(arm.q[TILT])) < 0.5);
    /* abort: IDLE, and the hold re-anchors at the next state */
    assert_int_equal(sr_arm_exec_abort(&exec), SR_OK);
    arm = arm_at(0.5, 0.1);
    run_ticks(&arm, &r, 400, 100, false);
    assert_int_equal(r.status, SR_IDLE);
    assert_true(fabs(arm.q[0] - 0.5) < 0.003 && fabs(arm.q[1] - 0.1) < 0.003);
    assert_int_equal(r.events.n, 0);
    /* A chain from there: at its end the hold begins anew, at the end. */
    const double wp[2][2] = {{0.5, 0.1}, {0.8, 0.4}};
    const double vel[2][2] = {{0, 0}, {0, 0}};
    make_chain(&chain, wp, 1, vel, SR_CHAIN_MODE_DEFAULT);
    assert_int_equal(sr_arm_exec_load(&exec, &chain), SR_OK);
    run_ticks(&arm, &r, 500, 300, false);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.n, 1);
    const int64_t t = r.events.ev[0].end_tick;
    assert_true(fabs(arm.q[0] - r.q[t][0]) < 0.003 && fabs(arm.q[1] - r.q[t][1]) < 0.003);
}

/* The time limit reads the injected clock: an action still running after it fails with
 * SR_E_TIMEOUT and an event, and the arm is braked and held, not dropped. */
static void test_time_limit(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    cfg.action_time_limit = 0.5;
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_E_TIMEOUT);
    assert_int_equal(r.end_tick, 51); /* 0.51 s > 0.5 s */
    assert_int_equal(r.events.n, 1);
    assert_int_equal(r.events.ev[0].status, SR_E_TIMEOUT);
    assert_true(r.events.ev[0].end_tick == 51);
    assert_int_equal(sr_arm_exec_get_state(&exec), SR_EXEC_FAILED);
    const double q_fail[2] = {r.q[51][0], r.q[51][1]}; /* where the hold began */
    assert_true(speed(&r, 51) > 0.5);                  /* it was moving */
    run_ticks(&arm, &r, 52, 300, false);
    assert_int_equal(r.status, SR_E_TIMEOUT); /* failed stays failed, holding */
    assert_int_equal(r.events.n, 1);
    for (int j = 0; j < 2; ++j)
        assert_true(fabs(arm.q[j] - q_fail[j]) < 0.1 && fabs(arm.qd[j]) < 1e-3);
}

/* A plant that cannot follow (40x the pan inertia): the reach's own overrun ends it. */
static void test_reach_overrun(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    arm.j_pan *= 40;
    arm.j_pan_link *= 40;
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_E_TIMEOUT);
    assert_int_equal(r.events.n, 1);
    assert_int_equal(r.events.ev[0].status, SR_E_TIMEOUT);
    /* after the profile (about 0.72 s) and the overrun of 1 s */
    assert_true(r.end_tick > 160 && r.end_tick < 200);
}

/* A NaN state is refused: the last command again, no event, the chain goes on after it. */
static void test_nan_state(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    start_exec(&cfg, &r);
    assert_int_equal(sr_arm_exec_load(&exec, &chain), SR_OK);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_ticks(&arm, &r, 0, 20, false);
    assert_int_equal(r.status, SR_OK);
    sr_arm_exec_joints_t s = joints(&arm);
    s.qdot[TILT] = NAN;
    sr_arm_exec_cmd_t cmd;
    assert_int_equal(sr_arm_exec_step(&exec, &s, 20, &cmd), SR_E_NOT_FINITE);
    assert_true(cmd.torque[0] == r.tau[19][0] && cmd.torque[1] == r.tau[19][1]);
    s = joints(&arm);
    s.q[PAN] = INFINITY;
    assert_int_equal(sr_arm_exec_hold(&exec, &s, &cmd), SR_E_NOT_FINITE);
    assert_int_equal(sr_arm_exec_get_state(&exec), SR_EXEC_RUNNING);
    assert_int_equal(r.events.n, 0);
    run_ticks(&arm, &r, 20, MAX_TICKS - 20, true);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.n, 3);
}

/* A start that no way-point velocity rescues: the pan comes in at 1.5 rad/s 0.1 rad before
 * a way-point, too fast to stop there (0.28 rad) and too fast to keep up the 1.5 rad/s
 * asked of it for the 0.55 s the tilt needs, at any v1 and with any start shift within
 * tol_v. The start is refused with an event naming the action, and the arm holds. */
static void test_start_refused(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    const double wp[3][2] = {{0.0, 0.0}, {0.1, 0.3}, {0.5, 0.6}};
    const double vel[3][2] = {{0, 0}, {1.5, 0.0}, {0, 0}};
    make_chain(&chain, wp, 2, vel, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(0.0, 0.0);
    arm.qd[PAN] = 1.5;
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_E_RAMP_INFEASIBLE);
    assert_int_equal(r.end_tick, 0);
    assert_int_equal(r.events.n, 1);
    const sr_exec_event_t *e = &r.events.ev[0];
    assert_int_equal(e->action_index, 0);
    assert_int_equal(e->status, SR_E_RAMP_INFEASIBLE);
    assert_true(e->executed_duration == 0.0 && e->start_tick == 0 && e->end_tick == 0);
    assert_true(e->param[SR_REACH_P_V1_PAN] == 1.5);
    assert_true(fabs(r.tau[0][TILT] - 11.0) < 0.5); /* the hold, at once */
    run_ticks(&arm, &r, 1, 100, false);
    assert_true(fabs(arm.q[0]) < 0.003 && fabs(arm.q[1]) < 0.003);
}

/* The reach of (start, requested goal) as the event reports it, v1 scaled by k: whether it
 * plans. */
static sr_status plan_event(const sr_exec_event_t *e, const double v1[2], double k)
{
    sr_reach_config_t rc;
    sr_reach_config_default(&rc);
    double p[8];
    for (int i = 0; i < 8; ++i)
        p[i] = e->param[i];
    p[SR_REACH_P_V1_PAN] = k * v1[PAN];
    p[SR_REACH_P_V1_TILT] = k * v1[TILT];
    sr_reach_segment_t seg;
    assert_int_equal(sr_reach_segment_from_params(&rc, p, &seg), SR_OK);
    sr_reach_profile_t prof;
    return sr_reach_profile_plan(&rc, &seg, &prof, NULL);
}

/* A way-point velocity that no ramp reaches from rest (1.5 rad/s after 0.1 rad; sqrt(2 a d)
 * = 0.894): the reach lowers it, the largest factor that plans, and the chain runs to its
 * end. The event reports the v1 executed, the chain keeps the value asked for, v1_clips
 * counts the action, and the next action starts from the measured state. */
static void test_v1_lowered(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    const double wp[3][2] = {{0.0, 0.0}, {0.1, 0.3}, {0.5, 0.6}};
    const double vel[3][2] = {{0, 0}, {1.5, 0.0}, {0, 0}};
    make_chain(&chain, wp, 2, vel, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(0.0, 0.0);
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.n, 2);
    assert_int_equal(exec.v1_clips, 1);
    assert_true(exec.v1_scale == 1.0); /* the last action: v1 = 0 as asked */
    const sr_exec_event_t *e = &r.events.ev[0];
    assert_int_equal(e->status, SR_OK);
    /* as asked, the reach is infeasible; the v1 executed is s times it, s the largest */
    const double v1[2] = {1.5, 0.0}, eps = ldexp(1.0, -SR_REACH_CLIP_BISECT);
    assert_int_equal(plan_event(e, v1, 1.0), SR_E_RAMP_INFEASIBLE);
    const double s = e->param[SR_REACH_P_V1_PAN] / 1.5;
    assert_true(s > 0.5 && s < 1.0);
    assert_true(e->param[SR_REACH_P_V1_PAN] == s * 1.5 && e->param[SR_REACH_P_V1_TILT] == 0.0);
    assert_int_equal(plan_event(e, v1, s), SR_OK);
    assert_true(plan_event(e, v1, s + eps) != SR_OK);
    assert_true(fabs(e->param[SR_REACH_P_V1_PAN] - sqrt(0.8)) < 1e-6);
    /* the arm passed the way-point at the v1 executed, and went on from the measured state */
    const int64_t t = e->end_tick;
    assert_true(fabs(r.q[t][PAN] - 0.1) <= SR_REACH_TOL_Q);
    assert_true(fabs(r.qd[t][PAN] - e->param[SR_REACH_P_V1_PAN]) <= SR_REACH_TOL_V);
    const sr_exec_event_t *e1 = &r.events.ev[1];
    assert_true(e1->start_tick == t && e1->param[SR_REACH_P_V0_PAN] == r.qd[t][PAN]);
    assert_true(e1->param[SR_REACH_P_V1_PAN] == 0.0);
    /* the chain's value is unchanged */
    double p[8];
    assert_int_equal(sr_chain_params(&exec.chain, 0, p), SR_OK);
    assert_true(p[SR_REACH_P_V1_PAN] == 1.5);
    assert_int_equal(sr_chain_params(&exec.chain, 1, p), SR_OK);
    assert_true(p[SR_REACH_P_V0_PAN] == 1.5);
    /* a new chain starts counting anew */
    assert_int_equal(sr_arm_exec_load(&exec, &chain), SR_OK);
    assert_int_equal(exec.v1_clips, 0);
}

/* Both rescues in one start: the pan creeps towards a way-point a hair away (the start
 * velocity shift), and the tilt is asked for 1.5 rad/s after 0.1 rad from rest. Not even
 * v1 = 0 plans from the measured start, nor the requested v1 from any shift: the least
 * shift at which v1 = 0 plans, then v1 lowered there. */
static void test_shift_and_lower(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    const double wp[2][2] = {{0.5, 0.0}, {0.5001, 0.1}};
    const double vel[2][2] = {{0, 0}, {0, 1.5}};
    make_chain(&chain, wp, 1, vel, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(0.5, 0.0);
    arm.qd[PAN] = 0.05;
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.n, 1);
    const sr_exec_event_t *e = &r.events.ev[0];
    assert_int_equal(e->status, SR_OK);
    assert_true(e->param[SR_REACH_P_V0_PAN] == 0.05); /* as measured */
    assert_true(exec.start_shift > 0.0 && exec.start_shift < 1.0);
    assert_true(exec.v1_scale > 0.0 && exec.v1_scale < 1.0);
    assert_int_equal(exec.v1_clips, 1);
    assert_true(e->param[SR_REACH_P_V1_TILT] == exec.v1_scale * 1.5);
    assert_true(e->param[SR_REACH_P_V1_PAN] == 0.0);
    const sr_reach_joint_profile_t *p = &exec.ctl.prof.joint[PAN];
    assert_true(p->v0 >= 0.0 && p->v0 < 0.05);
    assert_true(exec.ctl.prof.joint[TILT].v1 == e->param[SR_REACH_P_V1_TILT]);
    /* from rest the tilt reaches at most sqrt(2 a d) = sqrt(0.8) in 0.1 rad */
    assert_true(e->param[SR_REACH_P_V1_TILT] < sqrt(0.8) + 1e-6 &&
                e->param[SR_REACH_P_V1_TILT] > 0.8);
    const int64_t t = e->end_tick;
    assert_true(fabs(r.qd[t][TILT] - e->param[SR_REACH_P_V1_TILT]) <= SR_REACH_TOL_V);
}

/* A joint that does not move in a reach but was measured a hair from its way-point, still
 * creeping towards it faster than it could stop there: the start velocity is shifted (by
 * less than tol_v) so the ramp plans, and the reach runs. Too fast to be measurement noise,
 * the start is refused. */
static void test_start_velocity_shift(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    const double wp[2][2] = {{0.5, 0.0}, {0.5001, 0.5}};
    const double vel[2][2] = {{0, 0}, {0, 0}};
    make_chain(&chain, wp, 1, vel, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(0.5, 0.0);
    arm.qd[PAN] = 0.05; /* needs 0.3 mrad to stop, has 0.1 */
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.n, 1);
    assert_int_equal(r.events.ev[0].status, SR_OK);
    assert_true(r.events.ev[0].param[SR_REACH_P_V0_PAN] == 0.05); /* as measured */
    assert_true(exec.start_shift > 0.0 && exec.start_shift < 1.0);
    const sr_reach_joint_profile_t *p = &exec.ctl.prof.joint[PAN];
    assert_true(p->v0 > 0.0 && p->v0 < 0.05 && p->v0 >= 0.05 - SR_REACH_TOL_V);

    arm = arm_at(0.5, 0.0);
    arm.qd[PAN] = 1.0; /* 0.125 rad to stop: no shift within tol_v helps */
    const double wp2[2][2] = {{0.5, 0.0}, {0.51, 0.5}};
    make_chain(&chain, wp2, 1, vel, SR_CHAIN_MODE_DEFAULT);
    run_chain(&chain, &cfg, &arm, &r);
    assert_int_equal(r.status, SR_E_RAMP_INFEASIBLE);
    assert_int_equal(r.events.n, 1);
}

/* A hand-made reach model (the pose transform over the reach's parameters, one leaf:
 * 1 + 0.5 dist - 0.5 v1_tilt), so that the refinement has something to choose: the
 * fastest tilt velocity its range allows. */
static const sr_model_node_t leaf_nodes[1] = {{SR_MODEL_LEAF, -1, -1, 0, 0.0}};
static const double leaf_coef[6] = {1.0, 0.5, 0.0, 0.0, 0.0, -0.5};
static const double leaf_lo[5] = {0.0, 0.0, -EXEC_TEST_PI, -2.0, -2.0};
static const double leaf_hi[5] = {10.0, EXEC_TEST_PI, EXEC_TEST_PI, 2.0, 2.0};
static const sr_model_t reach_model = {
    .abi = SR_MODEL_ABI, .action_type = SR_ACTIONS_REACH, .action_name = "reach",
    .transform = SR_FEATURES_POSE_TO_POSE, .n_features = 5, .n_nodes = 1, .n_leaves = 1,
    .nodes = leaf_nodes, .coef = leaf_coef, .x_min = leaf_lo, .x_max = leaf_hi,
};

/* Refinement as each action starts, from the measured state, exactly as sr_exec does: the
 * events report it, the chosen values are run; greedy alike; without models the chain runs
 * on its defaults and says why. */
static void test_refinement(void **state)
{
    (void)state;
    static sr_model_registry_t models;
    const sr_model_t *const list[] = {&reach_model};
    assert_int_equal(sr_model_registry_init(&models, list, 1), SR_OK);
    static sr_chain_t chain;
    static run_t r;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    const int32_t modes[2] = {SR_CHAIN_MODE_REFINED, SR_CHAIN_MODE_GREEDY};
    for (int m = 0; m < 2; ++m) {
        make_chain(&chain, WP, 3, NULL, modes[m]);
        start_exec(&cfg, &r);
        assert_int_equal(sr_arm_exec_set_models(&exec, &models, NULL, NULL), SR_OK);
        assert_int_equal(sr_arm_exec_load(&exec, &chain), SR_OK);
        arm_t arm = arm_at(WP[0][0], WP[0][1]);
        run_ticks(&arm, &r, 0, MAX_TICKS, true);
        assert_int_equal(r.status, SR_DONE);
        check_events(&r, &chain, NULL);
        const sr_exec_event_t *e = r.events.ev;
        for (int k = 0; k < 3; ++k) {
            assert_int_equal(e[k].refine_status, SR_OK);
            assert_int_equal(e[k].refine_mode, modes[m]);
            assert_true(e[k].predicted_duration > 0.0);
            assert_true(e[k].refine_cost <= e[k].refine_cost_start);
        }
        /* The tilt at way-point 1 passes at the top of its range: the cost falls with it. */
        assert_true(fabs(e[0].param[SR_REACH_P_V1_TILT] - 1.0) < 1e-12);
        assert_true(e[0].refine_evals > 0);
        /* refined: the free values of the rest of the chain (3 at the first action, 1 at
         * the second: way-point 2's pan, none at the last); greedy: the action's own. */
        assert_int_equal(e[0].refine_n_vars, modes[m] == SR_CHAIN_MODE_REFINED ? 3 : 2);
        assert_int_equal(e[1].refine_n_vars, 1);
        assert_int_equal(e[2].refine_n_vars, 0);
    }
    /* No models: the default values, and the event says why. */
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_REFINED);
    start_exec(&cfg, &r);
    assert_int_equal(sr_arm_exec_load(&exec, &chain), SR_OK);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_ticks(&arm, &r, 0, MAX_TICKS, true);
    assert_int_equal(r.status, SR_DONE);
    assert_int_equal(r.events.ev[0].refine_status, SR_E_NO_MODEL);
    assert_true(r.events.ev[0].predicted_duration < 0.0);
    assert_true(r.events.ev[0].param[SR_REACH_P_V1_TILT] == 0.0);
    /* Bad options are refused, the old ones kept. */
    sr_refine_opts_t bad;
    sr_refine_opts_default(&bad);
    bad.max_evals = 0;
    assert_int_equal(sr_arm_exec_set_models(&exec, &models, &bad, NULL), SR_E_CONFIG);
    assert_true(exec.refiner.models == NULL);
}

/* Same inputs, same torques, bit for bit. */
static void test_deterministic(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static run_t a, b;
    sr_arm_exec_config_t cfg;
    sr_arm_exec_config_default(&cfg);
    make_chain(&chain, WP, 3, MOVING, SR_CHAIN_MODE_DEFAULT);
    arm_t arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&chain, &cfg, &arm, &a);
    arm = arm_at(WP[0][0], WP[0][1]);
    run_chain(&chain, &cfg, &arm, &b);
    assert_int_equal(a.n_ticks, b.n_ticks);
    assert_memory_equal(a.tau, b.tau, sizeof a.tau);
    for (int k = 0; k < a.events.n; ++k)
        assert_true(a.events.ev[k].end_tick == b.events.ev[k].end_tick);
}

static void test_lifecycle(void **state)
{
    (void)state;
    sr_arm_exec_config_t cfg, bad;
    sr_arm_exec_config_default(&cfg);
    assert_int_equal(sr_arm_exec_config_validate(&cfg), SR_OK);
    assert_int_equal(sr_arm_exec_config_validate(NULL), SR_E_ARG);
    const double dts[] = {0.0, -0.01, NAN, INFINITY, 0.1 /* steps over the window */};
    for (size_t i = 0; i < sizeof dts / sizeof dts[0]; ++i) {
        bad = cfg;
        bad.dt = dts[i];
        assert_int_equal(sr_arm_exec_config_validate(&bad), SR_E_CONFIG);
    }
    bad = cfg;
    bad.action_time_limit = 0.0;
    assert_int_equal(sr_arm_exec_config_validate(&bad), SR_E_CONFIG);
    bad = cfg;
    bad.reach.kp = NAN;
    assert_int_equal(sr_arm_exec_config_validate(&bad), SR_E_CONFIG);

    static sr_arm_exec_t e;
    sr_clock_manual_t man;
    sr_clock_t clk;
    sr_clock_init_manual(&clk, &man, 0);
    memset(&e, 0, sizeof e);
    const sr_arm_exec_joints_t s = {{0.1, 0.2}, {0.0, 0.0}};
    sr_arm_exec_cmd_t cmd = {{5.0, 5.0}};
    assert_int_equal(sr_arm_exec_step(&e, &s, 0, &cmd), SR_E_LIFECYCLE);
    assert_true(cmd.torque[0] == 0.0 && cmd.torque[1] == 0.0);
    assert_int_equal(sr_arm_exec_hold(&e, &s, &cmd), SR_E_LIFECYCLE);
    assert_int_equal(sr_arm_exec_init(&e, &bad, &clk, NULL, NULL, NULL), SR_E_CONFIG);
    assert_int_equal(sr_arm_exec_init(NULL, &cfg, &clk, NULL, NULL, NULL), SR_E_ARG);
    assert_int_equal(sr_arm_exec_init(&e, &cfg, &clk, NULL, NULL, NULL), SR_OK);
    assert_int_equal(sr_arm_exec_step(&e, NULL, 0, &cmd), SR_E_ARG);
    assert_int_equal(sr_arm_exec_step(&e, &s, 0, &cmd), SR_IDLE);
    assert_int_equal(sr_arm_exec_get_state(NULL), SR_EXEC_IDLE);

    static sr_chain_t chain;
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    chain.filled = false;
    assert_int_equal(sr_arm_exec_load(&e, &chain), SR_E_LIFECYCLE);
    /* A soccer chain is not the arm's, and a reach chain not sr_exec's. */
    sr_chain_reset(&chain);
    const sr_chain_action_t go = {
        .type = SR_ACTIONS_GOTO_POSE, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(5, 1), bound(6, 0),
                   bound(7, 0), bound(8, 0)}};
    sr_chain_add(&chain, &go);
    assert_int_equal(sr_chain_validate(&chain), SR_OK);
    assert_int_equal(sr_chain_fill(&chain, SR_CHAIN_MODE_DEFAULT), SR_OK);
    assert_int_equal(sr_arm_exec_load(&e, &chain), SR_E_ACTION_TYPE);
    make_chain(&chain, WP, 3, NULL, SR_CHAIN_MODE_DEFAULT);
    static sr_exec_t soccer;
    sr_config_t scfg;
    sr_config_default(&scfg);
    assert_int_equal(sr_exec_init(&soccer, &scfg, &clk, NULL, NULL, NULL), SR_OK);
    assert_int_equal(sr_exec_load(&soccer, &chain), SR_E_ACTION_TYPE);
    assert_int_equal(sr_arm_exec_load(&e, &chain), SR_OK);
    assert_int_equal(sr_arm_exec_abort(NULL), SR_E_ARG);
    assert_int_equal(sr_arm_exec_hold_reset(NULL), SR_E_ARG);
}

/* The default fill of reach velocities: 0 clamped into the range; a free way-point
 * position takes the middle; soccer's rule is unchanged (test_chain.c). */
static void test_default_fill(void **state)
{
    (void)state;
    static sr_chain_t c;
    sr_chain_reset(&c);
    const sr_chain_action_t a = {
        .type = SR_ACTIONS_REACH, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), range(5, 0.2, 0.6),
                   bound(6, 0.5), range(7, 0.3, 1.0), range(8, -1.0, 0.5)}};
    const sr_chain_action_t b = {
        .type = SR_ACTIONS_REACH, .n_params = 8,
        .params = {range(5, 0.2, 0.6), bound(6, 0.5), range(7, 0.3, 1.0), range(8, -1.0, 0.5),
                   bound(9, 1.0), bound(10, 1.0), range(11, -0.8, -0.2), bound(12, 0)}};
    sr_chain_add(&c, &a);
    sr_chain_add(&c, &b);
    assert_int_equal(sr_chain_validate(&c), SR_OK);
    assert_int_equal(sr_chain_fill(&c, SR_CHAIN_MODE_DEFAULT), SR_OK);
    double p[8], q[8];
    sr_chain_params(&c, 0, p);
    sr_chain_params(&c, 1, q);
    assert_true(fabs(p[SR_REACH_P_Q1_PAN] - 0.4) < 1e-15); /* a position: the middle */
    assert_true(p[SR_REACH_P_V1_PAN] == 0.3);     /* 0 clamped into [0.3, 1] */
    assert_true(p[SR_REACH_P_V1_TILT] == 0.0);    /* 0 is inside [-1, 0.5] */
    assert_true(q[SR_REACH_P_V0_PAN] == 0.3 && q[SR_REACH_P_V0_TILT] == 0.0); /* shared ids */
    assert_true(q[SR_REACH_P_V1_PAN] == -0.2);    /* 0 clamped into [-0.8, -0.2] */
    /* A reach is an 8-parameter action; another count is refused. */
    c.actions[1].n_params = 6;
    assert_int_equal(sr_chain_validate(&c), SR_E_PARAM_COUNT);
}

/* sr_reach_hold on its own: always a command (never SR_DONE, never a timeout, the time
 * stays 0), the reference clamped into the joint limits, NaN refused. */
static void test_reach_hold(void **state)
{
    (void)state;
    sr_reach_config_t rc;
    sr_reach_config_default(&rc);
    sr_reach_t h;
    const double q_ref[2] = {0.3, 0.2};
    assert_int_equal(sr_reach_hold(&h, &rc, q_ref), SR_OK);
    arm_t arm = arm_at(0.3, 0.2);
    for (int k = 0; k < 3000; ++k) { /* 30 s: far beyond any overrun */
        sr_arm_exec_cmd_t cmd;
        assert_int_equal(sr_reach_step(&h, arm.q, arm.qd, DT, cmd.torque), SR_OK);
        arm_apply(&arm, &cmd);
    }
    assert_true(h.t == 0.0 && h.holding);
    assert_true(fabs(arm.q[0] - 0.3) < 1e-3 && fabs(arm.q[1] - 0.2) < 1e-3);
    const double beyond[2] = {3.5, -2.0};
    assert_int_equal(sr_reach_hold(&h, &rc, beyond), SR_OK);
    assert_true(h.prof.joint[PAN].p1 == SR_REACH_PAN_HI && h.prof.joint[TILT].p1 == SR_REACH_TILT_LO);
    const double nan_ref[2] = {NAN, 0.0};
    assert_int_equal(sr_reach_hold(&h, &rc, nan_ref), SR_E_NOT_FINITE);
    assert_false(h.started || h.holding);
    assert_int_equal(sr_reach_hold(NULL, &rc, q_ref), SR_E_ARG);
    /* a start after a hold is a reach again */
    const sr_reach_segment_t seg = {.q0 = {0.3, 0.2}, .q1 = {0.5, 0.2}, .vc = {1.2, 1.2},
                                    .a = {4.0, 4.0}};
    assert_int_equal(sr_reach_start(&h, &rc, &seg), SR_OK);
    assert_false(h.holding);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_without_stopping),
        cmocka_unit_test(test_default_fill_stops),
        cmocka_unit_test(test_hold_after_the_end),
        cmocka_unit_test(test_idle_hold),
        cmocka_unit_test(test_time_limit),
        cmocka_unit_test(test_reach_overrun),
        cmocka_unit_test(test_nan_state),
        cmocka_unit_test(test_start_refused),
        cmocka_unit_test(test_start_velocity_shift),
        cmocka_unit_test(test_v1_lowered),
        cmocka_unit_test(test_shift_and_lower),
        cmocka_unit_test(test_refinement),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_lifecycle),
        cmocka_unit_test(test_default_fill),
        cmocka_unit_test(test_reach_hold),
    };
    return cmocka_run_group_tests_name("arm_exec", tests, NULL, NULL);
}
