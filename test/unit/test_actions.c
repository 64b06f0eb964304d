/* Controllers in closed loop against the kinematic plant of plant.c: each reaches its goal
 * pose with the right heading and speed, within the limits; approachBall goes around the
 * ball without touching it; paths have no loops and stay close to the shortest forward
 * path; dribbleBall keeps the ball within the measured limits. Property tests:
 * SR_TEST_CASES cases (default 64) from a fixed seed (SR_TEST_SEED overrides), the seed and
 * case printed on failure. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "plant.h"
#include "sr/actions.h"
#include "sr/config.h"
/* The planner's internals, for the Dubins reference lengths. */
#include "sr_internal/path.h"

#define PI 3.14159265358979323846
#define DT 0.01

static sr_config_t cfg;

static int setup(void **state)
{
    (void)state;
    sr_config_default(&cfg);
    return sr_config_validate(&cfg) == SR_OK ? 0 : -1;
}

static double wrap(double a) { return atan2(sin(a), cos(a)); }

typedef struct {
    int ticks;             /* until the post-condition held; -1: never */
    sr_status status;
    double min_gap;        /* body to ball, over the run */
    double max_v, max_abs_omega, max_dv, max_domega;
    double max_omega_held; /* |omega| of the plant while holding the ball */
    double swept;          /* angle the robot travelled around the ball [rad] */
} run_t;

/* Runs one action from the plant's state until its post-condition, a failure or t_max. */
static run_t run(plant_t *p, int32_t type, const double goal[4], double t_max)
{
    double params[8] = {0, 0, 0, 0, goal[0], goal[1], goal[2], goal[3]};
    sr_actions_t a;
    const sr_actions_cmd_t prev = {p->v, p->omega};
    assert_int_equal(sr_actions_start(&a, &cfg, type, params, &prev), SR_OK);
    run_t r = {.ticks = -1, .min_gap = INFINITY};
    sr_actions_cmd_t last = prev;
    double bearing = atan2(p->y - p->ball_y, p->x - p->ball_x);
    for (int k = 0; k < (int)(t_max / DT); ++k) {
        sr_actions_state_t s;
        plant_state(p, &s);
        r.min_gap = fmin(r.min_gap, plant_ball_gap(p));
        sr_actions_cmd_t cmd;
        r.status = sr_actions_step(&a, &s, &cmd);
        if (r.status == SR_DONE) {
            r.ticks = k;
            return r;
        }
        if (r.status != SR_OK)
            return r;
        r.max_v = fmax(r.max_v, cmd.v);
        r.max_abs_omega = fmax(r.max_abs_omega, fabs(cmd.omega));
        r.max_dv = fmax(r.max_dv, fabs(cmd.v - last.v));
        r.max_domega = fmax(r.max_domega, fabs(cmd.omega - last.omega));
        assert_true(cmd.v >= 0.0);
        last = cmd;
        plant_step(p, &cmd, DT);
        if (p->held)
            r.max_omega_held = fmax(r.max_omega_held, fabs(p->omega));
        const double b = atan2(p->y - p->ball_y, p->x - p->ball_x);
        r.swept += fabs(wrap(b - bearing));
        bearing = b;
    }
    return r;
}

/* The reference point (centre or dribbler) against the goal, measured on the plant. */
static void assert_arrived(const plant_t *p, double off, const double goal[4])
{
    const double x = p->x + off * cos(p->phi), y = p->y + off * sin(p->phi);
    if (hypot(x - goal[0], y - goal[1]) > SR_TOL_POS || fabs(wrap(p->phi - goal[2])) > SR_TOL_PHI
        || fabs(p->v - goal[3]) > SR_TOL_V)
        fail_msg("ended at (%.3f, %.3f, %.3f) v=%.3f, goal (%.3f, %.3f, %.3f) v=%.3f", x, y,
                 p->phi, p->v, goal[0], goal[1], goal[2], goal[3]);
}

static void assert_limits(const run_t *r, double v_max, double omega_max, double accel,
                          double alpha)
{
    assert_true(r->max_v <= v_max + 1e-9);
    assert_true(r->max_abs_omega <= omega_max + 1e-9);
    assert_true(r->max_dv <= accel * DT + 1e-9);
    assert_true(r->max_domega <= alpha * DT + 1e-9);
}

/* Shortest forward path (Dubins, over the planner's radii) from the plant's centre pose to
 * the pre-pose `lead` behind the reference goal, plus the lead. */
static double dubins_length(const plant_t *p, double off, double lead, const double goal[4])
{
    sr_actions_limits_t lim;
    sr_actions_limits(&cfg, false, &lim);
    const sr_actions_pose_t a = {p->x, p->y, p->phi};
    const sr_actions_pose_t b = {goal[0] - (off + lead) * cos(goal[2]),
                                 goal[1] - (off + lead) * sin(goal[2]), goal[2]};
    double best = INFINITY;
    for (int i = 0; i < SR_PATH_N_RADII; ++i)
        for (int w = 0; w < SR_PATH_N_WORDS; ++w) {
            sr_path_t path;
            if (sr_path_dubins(w, sr_path_radius(&lim, i), a, b, &path))
                best = fmin(best, path.length);
        }
    return best + lead;
}

/* No loop: the heading turned in total is at most what the change of heading needs plus
 * one full turn (a forward path to a pose behind, same heading, needs two half-turns), and
 * the path is no longer than 1.6 times the shortest forward path plus 1 m (going around
 * the ball costs some). */
static void assert_no_loop(const plant_t *p0, const plant_t *p, double off, double lead,
                           const double goal[4], const char *what)
{
    const double need = fabs(wrap(goal[2] - p0->phi));
    const double ref = dubins_length(p0, off, lead, goal);
    if (p->turned > need + 2.0 * PI + 1.0 || p->path_length > 1.6 * ref + 1.0)
        fail_msg("%s: turned %.2f rad (needs %.2f), path %.2f m (Dubins %.2f m)", what,
                 p->turned, need, p->path_length, ref);
}

static void test_goto_pose(void **state)
{
    (void)state;
    const double cases[][7] = {
        /* start x, y, phi, goal x, y, phi, v */
        {0, 0, 0, 3, 2, PI / 2, 0},       {0, 0, 0, 3, 2, PI / 2, 0.8},
        {0, 0, PI, 3, 2, 0, 0},           {1, 1, 0, -2, 3, PI, 0.5}, /* goal behind */
        {0, 0, 0, 0.02, 0, PI / 2, 0},    /* turn on the spot */
        {-4, -3, 1, 5, 4, -2.5, 1.5},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        const double *c = cases[i];
        plant_t p;
        plant_init(&p, c[0], c[1], c[2], 0.0, 100.0, 100.0);
        const double goal[4] = {c[3], c[4], c[5], c[6]};
        const plant_t p0 = p;
        const run_t r = run(&p, SR_ACTIONS_GOTO_POSE, goal, 20.0);
        if (r.status != SR_DONE)
            fail_msg("case %zu: status %d", i, r.status);
        assert_arrived(&p, 0.0, goal);
        assert_limits(&r, SR_ROBOT_V_MAX, SR_ROBOT_OMEGA_MAX, SR_ROBOT_DECEL_MAX,
                      SR_ROBOT_ALPHA_MAX);
        if (i != 4)
            assert_no_loop(&p0, &p, 0.0, SR_POSE_LEAD, goal, "goToPose");
        assert_true(r.ticks * DT < (i == 4 ? 2.0 : 10.0)); /* turning on the spot is quick */
    }
}

/* The worst case of a forward-only robot: the goal straight behind, heading the same way.
 * The shortest forward path is two half-turns; the polar law of the old controller drove a
 * wide loop here (docs/runtime.md "Controllers"). */
static void test_goto_pose_goal_behind_same_heading(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 1, 1, 0, 0.0, 100.0, 100.0);
    const plant_t p0 = p;
    const double goal[4] = {-2, 1, 0, 0.5};
    const run_t r = run(&p, SR_ACTIONS_GOTO_POSE, goal, SR_ACTION_TIME_LIMIT_S);
    assert_int_equal(r.status, SR_DONE);
    assert_arrived(&p, 0.0, goal);
    assert_no_loop(&p0, &p, 0.0, SR_POSE_LEAD, goal, "goal behind");
    assert_true(r.ticks * DT < 7.0);
}

/* Arriving at speed: the last commands are near vtrag, not a stop. */
static void test_goto_pose_passes_at_speed(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 0, 0, 0, 0, 100, 100);
    const double goal[4] = {4, 0, 0, 1.2};
    const run_t r = run(&p, SR_ACTIONS_GOTO_POSE, goal, 10.0);
    assert_int_equal(r.status, SR_DONE);
    assert_true(fabs(p.v - 1.2) <= SR_TOL_V);
    assert_true(r.max_v > 1.2); /* it went faster on the way */
}

static void test_approach_near_side(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 0, 1, 0, 0, 3, 1);
    const double goal[4] = {3, 1, 0, 0.3};
    const run_t r = run(&p, SR_ACTIONS_APPROACH_BALL, goal, 20.0);
    assert_int_equal(r.status, SR_DONE);
    assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
    assert_true(p.held && !p.dropped);
    assert_true(r.min_gap >= 0.0);
    assert_true(r.ticks * DT < 3.5);
}

/* The paper's figure 1 (robot (0, 1) heading 0, ball (3, 1), arrival heading 135 deg): past
 * the ball, one turn round it, no loop; the old polar controller looped on the simulator
 * (docs/runtime.md "Controllers" gives its time). */
static void test_approach_paper_figure1(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 0, 1, 0, 0, 3, 1);
    const plant_t p0 = p;
    const double goal[4] = {3, 1, 0.75 * PI, 0.3};
    const run_t r = run(&p, SR_ACTIONS_APPROACH_BALL, goal, 20.0);
    assert_int_equal(r.status, SR_DONE);
    assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
    assert_true(p.held && r.min_gap >= 0.0);
    assert_no_loop(&p0, &p, SR_DRIBBLER_OFFSET, SR_APPROACH_LEAD, goal, "figure 1");
    assert_true(r.ticks * DT < 6.0);
}

/* The robot faces the ball from the wrong side: it must drive around it. */
static void test_approach_far_side_goes_around(void **state)
{
    (void)state;
    const double starts[][3] = {{6, 1, PI}, {4, 1, PI}, {5, 1.3, PI}, {3.5, 0.7, PI / 2}};
    for (size_t i = 0; i < sizeof starts / sizeof starts[0]; ++i) {
        plant_t p;
        plant_init(&p, starts[i][0], starts[i][1], starts[i][2], 0, 3, 1);
        const double goal[4] = {3, 1, 0, 0.3};
        const plant_t p0 = p;
        const run_t r = run(&p, SR_ACTIONS_APPROACH_BALL, goal, 20.0);
        if (r.status != SR_DONE)
            fail_msg("start %zu: status %d", i, r.status);
        assert_no_loop(&p0, &p, SR_DRIBBLER_OFFSET, SR_APPROACH_LEAD, goal, "far side");
        assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
        assert_true(p.held && !p.dropped);
        if (r.min_gap < 0.0)
            fail_msg("start %zu: body overlapped the ball by %.3f m", i, -r.min_gap);
        assert_true(r.swept > PI / 2); /* it went around, not through */
    }
}

static uint64_t rng_next(uint64_t *s)
{
    /* splitmix64 */
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double rng_uniform(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * (double)(rng_next(s) >> 11) * 0x1.0p-53;
}

static long env_long(const char *name, long dflt)
{
    const char *v = getenv(name);
    return v != NULL ? strtol(v, NULL, 0) : dflt;
}

/* Random starts around the ball, random approach directions and speeds. */
static void test_approach_property(void **state)
{
    (void)state;
    const uint64_t seed = (uint64_t)env_long("SR_TEST_SEED", 20070410);
    const long n = env_long("SR_TEST_CASES", 64);
    uint64_t s = seed;
    for (long i = 0; i < n; ++i) {
        const double dist = rng_uniform(&s, 1.0, 4.0), bearing = rng_uniform(&s, -PI, PI);
        const double phi = rng_uniform(&s, -PI, PI), phig = rng_uniform(&s, -PI, PI);
        const double vg = rng_uniform(&s, 0.0, 0.5);
        plant_t p;
        plant_init(&p, dist * cos(bearing), dist * sin(bearing), phi, 0, 0, 0);
        const double goal[4] = {0, 0, phig, vg};
        const plant_t p0 = p;
        const run_t r = run(&p, SR_ACTIONS_APPROACH_BALL, goal, 25.0);
        if (r.status != SR_DONE || r.min_gap < 0.0 || !p.held || p.dropped)
            fail_msg("seed %llu case %ld (dist %.2f bearing %.2f phi %.2f phig %.2f vg %.2f): "
                     "status %d gap %.3f held %d dropped %d",
                     (unsigned long long)seed, i, dist, bearing, phi, phig, vg, r.status,
                     r.min_gap, p.held, p.dropped);
        assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
        assert_limits(&r, SR_ROBOT_V_MAX, SR_ROBOT_OMEGA_MAX, SR_ROBOT_DECEL_MAX,
                      SR_ROBOT_ALPHA_MAX);
        char what[96];
        snprintf(what, sizeof what, "seed %llu case %ld", (unsigned long long)seed, i);
        assert_no_loop(&p0, &p, SR_DRIBBLER_OFFSET, SR_APPROACH_LEAD, goal, what);
    }
}

static void hold_ball(plant_t *p) { plant_hold(p, 0.0, 0.0); }

static void test_dribble(void **state)
{
    (void)state;
    const double cases[][8] = {
        /* start x, y, phi, v, goal x, y, phi, v (dribbler point) */
        {0, 0, 0, 0.0, 3, 2, PI / 2, 0},
        {0, 0, 0, 0.3, 4, 0, 0, 0},
        {0, 0, 0, 0.3, -2, -1, PI, 0}, /* goal behind: a long turn with the ball */
        {1, 0, 0.5, 0.2, 3, 3, 2.6, 0.2},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        const double *c = cases[i];
        plant_t p;
        plant_init(&p, c[0], c[1], c[2], c[3], 0, 0);
        hold_ball(&p);
        const double goal[4] = {c[4], c[5], c[6], c[7]};
        const run_t r = run(&p, SR_ACTIONS_DRIBBLE_BALL, goal, 25.0);
        if (r.status != SR_DONE)
            fail_msg("case %zu: status %d, dropped %d", i, r.status, p.dropped);
        assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
        assert_true(p.held && !p.dropped);
        assert_limits(&r, SR_DRIBBLE_V_ALIGNED, SR_DRIBBLE_OMEGA_MAX,
                      fmax(SR_DRIBBLE_ACCEL_MAX, SR_DRIBBLE_DECEL_MAX), SR_DRIBBLE_ALPHA_MAX);
        assert_true(r.max_omega_held <= SR_DRIBBLE_OMEGA_MAX + 1e-9);
    }
}

/* With the ball the speed falls linearly with the turn rate: turning at the limit, the
 * dribble is no faster than SR_DRIBBLE_V_TURNING. */
static void test_dribble_slow_in_turns(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 0, 0, 0, 0, 0, 0);
    hold_ball(&p);
    double params[8] = {0, 0, 0, 0, -1, 0.5, PI, 0};
    sr_actions_t a;
    const sr_actions_cmd_t prev = {0, 0};
    sr_actions_start(&a, &cfg, SR_ACTIONS_DRIBBLE_BALL, params, &prev);
    int turning = 0;
    sr_actions_cmd_t last = prev;
    for (int k = 0; k < 2000; ++k) {
        sr_actions_state_t s;
        plant_state(&p, &s);
        sr_actions_cmd_t cmd;
        if (sr_actions_step(&a, &s, &cmd) != SR_OK)
            break;
        /* Not still braking into a turn: on or below the trade-off line from (0, v_aligned)
         * to (omega_max, v_turning), so at the turn-rate limit no faster than v_turning. */
        const double line = SR_DRIBBLE_V_ALIGNED
                            - (SR_DRIBBLE_V_ALIGNED - SR_DRIBBLE_V_TURNING) * fabs(cmd.omega)
                                  / SR_DRIBBLE_OMEGA_MAX;
        if (cmd.v >= last.v && cmd.v > line + 1e-9)
            fail_msg("tick %d: v %.6f at omega %.6f, above the line %.6f", k, cmd.v, cmd.omega,
                     line);
        /* (Near the limit: the straight start while the ball settles shifts the path.) */
        if (fabs(cmd.omega) >= 0.97 * SR_DRIBBLE_OMEGA_MAX)
            ++turning;
        last = cmd;
        plant_step(&p, &cmd, DT);
    }
    assert_true(turning > 50);
}

static void test_dribble_ball_lost(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 0, 0, 0, 0, 5, 5); /* the ball is elsewhere */
    const double goal[4] = {3, 0, 0, 0};
    const run_t r = run(&p, SR_ACTIONS_DRIBBLE_BALL, goal, 5.0);
    assert_int_equal(r.status, SR_E_BALL_LOST);
    /* After lost_time of steps, not before: it has driven about as far as it accelerates in
     * that time, no farther. */
    const double reach = 0.5 * SR_DRIBBLE_ACCEL_MAX * SR_DRIBBLE_LOST_S * SR_DRIBBLE_LOST_S;
    assert_true(r.ticks < 0 && fabs(p.x) <= reach + 0.02 && fabs(p.x) > 0.5 * reach);
}

/* Random dribbles from a held ball at a hand-over speed to random goal poses: arrival,
 * the ball never lost by the plant's measured limits, no loop. */
static void test_dribble_property(void **state)
{
    (void)state;
    const uint64_t seed = (uint64_t)env_long("SR_TEST_SEED", 20070410) + 1;
    const long n = env_long("SR_TEST_CASES", 64);
    uint64_t s = seed;
    for (long i = 0; i < n; ++i) {
        const double dist = rng_uniform(&s, 1.5, 6.0), bearing = rng_uniform(&s, -PI, PI);
        const double phi = rng_uniform(&s, -PI, PI), phig = rng_uniform(&s, -PI, PI);
        const double v0 = rng_uniform(&s, 0.0, 0.3);
        plant_t p;
        plant_init(&p, 0, 0, phi, v0, 0, 0);
        hold_ball(&p);
        const double goal[4] = {dist * cos(bearing), dist * sin(bearing), phig, 0.0};
        const run_t r = run(&p, SR_ACTIONS_DRIBBLE_BALL, goal, 30.0);
        if (r.status != SR_DONE || p.dropped || p.turned > fabs(wrap(phig - phi)) + 2.0 * PI + 0.6)
            fail_msg("seed %llu case %ld (goal %.2f %.2f %.2f phi %.2f v0 %.2f): status %d "
                     "dropped %d turned %.2f",
                     (unsigned long long)seed, i, goal[0], goal[1], phig, phi, v0, r.status,
                     p.dropped, p.turned);
        assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
    }
}

/* The cause of most balls lost in babbling on the simulator (docs/runtime.md "Seating the
 * ball"): approachBall
 * hands over with the ball up to the capture radius ahead of the pocket, often ~2 cm off
 * the centre line, and a dribble that turns at once at the held-ball rate loses it before
 * the roller has pulled it onto the plate. The plant models that (plant.h): first, that it
 * does (the same ramped turn keeps a seated ball and loses an unseated one); then dribbles
 * from such hand-overs, at every heading and speed of the babbling ranges, never lose it. */
static void test_plant_loses_unseated_ball_in_turn(void **state)
{
    (void)state;
    for (int seated = 0; seated <= 1; ++seated) {
        plant_t p;
        plant_init(&p, 0, 0, 0, 0.2, 0, 0);
        plant_hold(&p, seated ? 0.0 : 0.035, seated ? 0.0 : -0.02);
        sr_actions_cmd_t cmd = {0.2, 0.0};
        for (int k = 0; k < 100; ++k) {
            cmd.omega = fmin(0.9, cmd.omega + SR_DRIBBLE_ALPHA_MAX * DT);
            plant_step(&p, &cmd, DT);
        }
        assert_true(seated ? (p.held && !p.dropped) : p.dropped);
    }
}

static void test_dribble_from_unseated_handover(void **state)
{
    (void)state;
    const uint64_t seed = (uint64_t)env_long("SR_TEST_SEED", 20070410) + 2;
    const long n = env_long("SR_TEST_CASES", 64);
    uint64_t s = seed;
    for (long i = 0; i < n; ++i) {
        const double fwd = rng_uniform(&s, 0.01, 0.045), side = rng_uniform(&s, -0.025, 0.025);
        const double dist = rng_uniform(&s, 0.5, 6.0), bearing = rng_uniform(&s, -PI, PI);
        const double phi = rng_uniform(&s, -PI, PI), phig = rng_uniform(&s, -PI, PI);
        const double v0 = rng_uniform(&s, 0.0, 0.3);
        plant_t p;
        plant_init(&p, 0, 0, phi, v0, 0, 0);
        plant_hold(&p, fwd, side);
        double bx, by;
        plant_dribbler(&p, &bx, &by);
        const double goal[4] = {bx + dist * cos(bearing), by + dist * sin(bearing), phig, 0.0};
        const plant_t p0 = p;
        const run_t r = run(&p, SR_ACTIONS_DRIBBLE_BALL, goal, 30.0);
        if (r.status != SR_DONE || p.dropped)
            fail_msg("seed %llu case %ld (ball %.3f %+.3f ahead, phi %.2f v0 %.2f, goal %.2f "
                     "%.2f %.2f): status %d dropped %d",
                     (unsigned long long)seed, i, fwd, side, phi, v0, goal[0], goal[1], phig,
                     r.status, p.dropped);
        assert_arrived(&p, SR_DRIBBLER_OFFSET, goal);
        char what[96];
        snprintf(what, sizeof what, "seed %llu case %ld", (unsigned long long)seed, i);
        if (p.turned > fabs(wrap(phig - p0.phi)) + 2.0 * PI + 0.6)
            fail_msg("%s: turned %.2f", what, p.turned);
    }
}

/* Arriving aligned with the dribble's direction makes the dribble faster: the duration
 * depends plausibly on the approach's phig (later work optimises it). */
static void test_dribble_faster_when_aligned(void **state)
{
    (void)state;
    double t[3];
    const double phis[3] = {0.0, 0.6, 1.6}; /* goal straight ahead along 0 */
    for (int k = 0; k < 3; ++k) {
        plant_t p;
        plant_init(&p, 0, 0, phis[k], 0.3, 0, 0);
        hold_ball(&p);
        const double goal[4] = {4.0 + SR_DRIBBLER_OFFSET, 0, 0, 0};
        const run_t r = run(&p, SR_ACTIONS_DRIBBLE_BALL, goal, 30.0);
        assert_int_equal(r.status, SR_DONE);
        t[k] = r.ticks * DT;
    }
    if (!(t[0] < t[1] && t[1] < t[2]))
        fail_msg("dribble times %.2f %.2f %.2f not increasing with misalignment", t[0], t[1],
                 t[2]);
}

/* approachBall then dribbleBall on the same plant, the second started from the first's last
 * command as the executor does: the robot never stops at the hand-over. */
static void test_handover_without_stop(void **state)
{
    (void)state;
    plant_t p;
    plant_init(&p, 0, 1, 0, 0, 3, 1);
    const double ga[8] = {0, 0, 0, 0, 3, 1, 0.75 * PI, 0.3};
    const double gd[8] = {0, 0, 0, 0, 1, 3, 2.6, 0.0};
    sr_actions_t a;
    sr_actions_cmd_t last = {0, 0};
    assert_int_equal(sr_actions_start(&a, &cfg, SR_ACTIONS_APPROACH_BALL, ga, &last), SR_OK);
    int phase = 0, k = 0, since = 0;
    double v_min_after = INFINITY;
    for (; k < 4000; ++k) {
        sr_actions_state_t s;
        plant_state(&p, &s);
        sr_actions_cmd_t cmd;
        sr_status st = sr_actions_step(&a, &s, &cmd);
        if (st == SR_DONE && phase == 0) {
            assert_true(p.v > 0.15); /* arrived at vtrag, not stopped */
            assert_int_equal(sr_actions_start(&a, &cfg, SR_ACTIONS_DRIBBLE_BALL, gd, &last),
                             SR_OK);
            phase = 1;
            st = sr_actions_step(&a, &s, &cmd);
        }
        if (st == SR_DONE)
            break;
        assert_int_equal(st, SR_OK);
        if (phase == 1 && since++ < 50)
            v_min_after = fmin(v_min_after, cmd.v);
        last = cmd;
        plant_step(&p, &cmd, DT);
    }
    assert_int_equal(phase, 1);
    assert_true(k < 4000);
    assert_true(!p.dropped);
    if (!(v_min_after > 0.15))
        fail_msg("the dribble slowed to %.3f m/s right after the hand-over", v_min_after);
}

/* Same input, same commands, bit for bit. */
static void test_deterministic(void **state)
{
    (void)state;
    double v[2][600], w[2][600];
    for (int run_i = 0; run_i < 2; ++run_i) {
        plant_t p;
        plant_init(&p, 5, 1.3, PI, 0, 3, 1);
        const double params[8] = {0, 0, 0, 0, 3, 1, 0, 0.3};
        sr_actions_t a;
        const sr_actions_cmd_t prev = {0, 0};
        sr_actions_start(&a, &cfg, SR_ACTIONS_APPROACH_BALL, params, &prev);
        for (int k = 0; k < 600; ++k) {
            sr_actions_state_t s;
            plant_state(&p, &s);
            sr_actions_cmd_t cmd = {0, 0};
            sr_actions_step(&a, &s, &cmd);
            v[run_i][k] = cmd.v;
            w[run_i][k] = cmd.omega;
            plant_step(&p, &cmd, DT);
        }
    }
    assert_memory_equal(v[0], v[1], sizeof v[0]);
    assert_memory_equal(w[0], w[1], sizeof w[0]);
}

/* The six Dubins words, where they exist, end exactly at the target pose, and some word
 * always exists. */
static void test_dubins_words(void **state)
{
    (void)state;
    uint64_t s = 7;
    for (int i = 0; i < 2000; ++i) {
        const sr_actions_pose_t a = {rng_uniform(&s, -3, 3), rng_uniform(&s, -3, 3),
                                     rng_uniform(&s, -PI, PI)};
        const sr_actions_pose_t b = {rng_uniform(&s, -3, 3), rng_uniform(&s, -3, 3),
                                     rng_uniform(&s, -PI, PI)};
        const double r = rng_uniform(&s, 0.2, 1.6);
        int n = 0;
        for (int w = 0; w < SR_PATH_N_WORDS; ++w) {
            sr_path_t path;
            if (!sr_path_dubins(w, r, a, b, &path))
                continue;
            ++n;
            const sr_actions_pose_t e = sr_path_pose_at(&path, a, path.length);
            if (hypot(e.x - b.x, e.y - b.y) > 1e-6 || fabs(wrap(e.phi - b.phi)) > 1e-6)
                fail_msg("case %d word %d misses the target by %.3g m", i, w,
                         hypot(e.x - b.x, e.y - b.y));
        }
        assert_true(n >= 1);
    }
}

static void test_start_errors(void **state)
{
    (void)state;
    sr_actions_t a;
    double params[8] = {0};
    const sr_actions_cmd_t prev = {0, 0};
    assert_int_equal(sr_actions_start(&a, &cfg, 9, params, &prev), SR_E_ACTION_TYPE);
    params[5] = NAN;
    assert_int_equal(sr_actions_start(&a, &cfg, SR_ACTIONS_GOTO_POSE, params, &prev),
                     SR_E_NOT_FINITE);
    assert_int_equal(sr_actions_start(NULL, &cfg, 1, params, &prev), SR_E_ARG);
    assert_string_equal(sr_actions_name(SR_ACTIONS_APPROACH_BALL), "approachBall");
    assert_string_equal(sr_actions_name(0), "unknown");
    assert_int_equal(sr_actions_n_params(SR_ACTIONS_DRIBBLE_BALL), 8);
    /* The arm's reach is a known type with 8 parameters, but no soccer controller. */
    assert_int_equal(sr_actions_n_params(SR_ACTIONS_REACH), 8);
    assert_string_equal(sr_actions_name(SR_ACTIONS_REACH), "reach");
    assert_true(sr_actions_type_known(SR_ACTIONS_REACH));
    assert_false(sr_actions_type_soccer(SR_ACTIONS_REACH));
    assert_int_equal(sr_actions_n_params(5), 0);
    assert_int_equal(sr_actions_start(&a, &cfg, SR_ACTIONS_REACH, params, &prev),
                     SR_E_ACTION_TYPE);
    assert_false(sr_actions_param_is_heading(SR_ACTIONS_REACH, SR_ACTIONS_P_PHIG));
    assert_true(sr_actions_param_is_heading(SR_ACTIONS_GOTO_POSE, SR_ACTIONS_P_PHIG));
    /* Start parameters of a ball action are the dribbler point. */
    const sr_actions_state_t s = {.x = 1, .y = 2, .phi = PI / 2, .v = 0.4};
    double start[4];
    assert_int_equal(sr_actions_start_params(SR_ACTIONS_APPROACH_BALL, &s, start), SR_OK);
    assert_true(fabs(start[0] - 1.0) < 1e-12 && fabs(start[1] - (2.0 + SR_DRIBBLER_OFFSET)) < 1e-12);
    assert_true(start[2] == s.phi && start[3] == 0.4);
    assert_int_equal(sr_actions_start_params(SR_ACTIONS_REACH, &s, start), SR_E_ACTION_TYPE);
}

/* The controller's estimate (sr_actions_path_time): refused input, mirror symmetry, and
 * close to the closed-loop time of goToPose from rest over random cases. */
static void test_path_time(void **state)
{
    (void)state;
    double params[8] = {0, 0, 0, 0, 3, 0, 0, 0}, t = -1.0;
    assert_int_equal(sr_actions_path_time(&cfg, 1, NULL, &t), SR_E_ARG);
    assert_int_equal(sr_actions_path_time(&cfg, 1, params, NULL), SR_E_ARG);
    assert_int_equal(sr_actions_path_time(&cfg, SR_ACTIONS_REACH, params, &t),
                     SR_E_ACTION_TYPE);
    params[6] = NAN;
    assert_int_equal(sr_actions_path_time(&cfg, 1, params, &t), SR_E_NOT_FINITE);
    assert_true(t == -1.0);
    params[6] = 0.0;
    /* Straight ahead: farther takes longer; arriving turned around takes longer still. */
    double t3, t4, t_back;
    assert_int_equal(sr_actions_path_time(&cfg, 1, params, &t3), SR_OK);
    params[4] = 4.0;
    assert_int_equal(sr_actions_path_time(&cfg, 1, params, &t4), SR_OK);
    params[6] = PI;
    assert_int_equal(sr_actions_path_time(&cfg, 1, params, &t_back), SR_OK);
    assert_true(t3 > 0.0 && t4 > t3 && t_back > t4);
    assert_int_equal(sr_actions_path_time(NULL, 1, params, &t), SR_OK); /* the defaults */
    assert_true(t == t_back);

    const uint64_t seed = (uint64_t)env_long("SR_TEST_SEED", 20070410);
    const long n = env_long("SR_TEST_CASES", 64);
    uint64_t s = seed;
    double worst = 0.0, sum = 0.0;
    long far = 0; /* cases more than 30 % off */
    for (long i = 0; i < n; ++i) {
        const int32_t type = (int32_t)(1 + i % 3);
        const double q[8] = {rng_uniform(&s, -3, 3), rng_uniform(&s, -3, 3),
                             rng_uniform(&s, -PI, PI), rng_uniform(&s, 0, 0.5),
                             rng_uniform(&s, -3, 3), rng_uniform(&s, -3, 3),
                             rng_uniform(&s, -PI, PI), rng_uniform(&s, 0, 0.3)};
        /* Reflected about the x axis: the same path mirrored, the same time. */
        const double m[8] = {q[0], -q[1], -q[2], q[3], q[4], -q[5], -q[6], q[7]};
        double tq, tm;
        assert_int_equal(sr_actions_path_time(&cfg, type, q, &tq), SR_OK);
        assert_int_equal(sr_actions_path_time(&cfg, type, m, &tm), SR_OK);
        if (!(isfinite(tq) && tq > 0.0 && fabs(tq - tm) <= 1e-9 * tq))
            fail_msg("seed %llu case %ld: %.12g, mirrored %.12g", (unsigned long long)seed,
                     i, tq, tm);
        if (type != SR_ACTIONS_GOTO_POSE)
            continue;
        plant_t p;
        plant_init(&p, q[0], q[1], q[2], 0.0, 100.0, 100.0);
        const double goal[4] = {q[4], q[5], q[6], q[7]};
        const double rest[8] = {q[0], q[1], q[2], 0.0, q[4], q[5], q[6], q[7]};
        double te;
        assert_int_equal(sr_actions_path_time(&cfg, type, rest, &te), SR_OK);
        const run_t r = run(&p, SR_ACTIONS_GOTO_POSE, goal, 20.0);
        assert_int_equal(r.status, SR_DONE);
        const double err = fabs(te - r.ticks * DT) / (r.ticks * DT);
        worst = fmax(worst, err);
        sum += err;
        far += err > 0.3;
    }
    /* Timing only the words that can win gives the minimum over all six, bit for bit. */
    for (long i = 0; i < 50 * n; ++i) {
        const int32_t type = (int32_t)(1 + i % 3);
        const double q[8] = {rng_uniform(&s, -4, 4), rng_uniform(&s, -3, 3),
                             rng_uniform(&s, -7, 7), rng_uniform(&s, 0, 2),
                             rng_uniform(&s, -4, 4), rng_uniform(&s, -3, 3),
                             rng_uniform(&s, -7, 7), rng_uniform(&s, 0, 1)};
        sr_actions_limits_t lim;
        sr_actions_limits(&cfg, type == SR_ACTIONS_DRIBBLE_BALL, &lim);
        if (type == SR_ACTIONS_APPROACH_BALL) {
            lim.lead = cfg.approach.lead;
            lim.settle = cfg.approach.settle;
            lim.settle_decel = cfg.approach.settle_decel;
        }
        const double off = type == SR_ACTIONS_GOTO_POSE ? 0.0 : SR_DRIBBLER_OFFSET;
        const sr_path_problem_t pb = {
            .lim = &lim,
            .start = {q[0] - off * cos(q[2]), q[1] - off * sin(q[2]), q[2]},
            .target = {q[4] - (off + lim.lead) * cos(q[6]), q[5] - (off + lim.lead) * sin(q[6]),
                       q[6]},
            .v0 = q[3],
            .v_goal = q[7],
        };
        double all = INFINITY, got;
        for (int w = 0; w < SR_PATH_N_WORDS; ++w) {
            sr_path_t path;
            if (sr_path_dubins(w, sr_path_radius(&lim, 0), pb.start, pb.target, &path))
                all = fmin(all, sr_path_time(&pb, &path));
        }
        assert_int_equal(sr_actions_path_time(&cfg, type, q, &got), SR_OK);
        if (memcmp(&got, &all, sizeof got) != 0)
            fail_msg("seed %llu row %ld: %.17g, all six words %.17g", (unsigned long long)seed,
                     i, got, all);
    }
    /* The bounds leave room above what the defaults give (printed below; docs/refinement.md
     * "What the models miss"): the estimate plans with the tightest radius only and ignores
     * the final approach's corridor. */
    const long n_goto = (n + 2) / 3;
    const double mean = sum / (double)n_goto;
    printf("path_time against goToPose: mean relative error %.3f, worst %.3f, %ld of %ld "
           "beyond 30 %%\n", mean, worst, far, n_goto);
    assert_true(mean < 0.2 && far * 10 <= n_goto);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_goto_pose),
        cmocka_unit_test(test_goto_pose_goal_behind_same_heading),
        cmocka_unit_test(test_goto_pose_passes_at_speed),
        cmocka_unit_test(test_approach_near_side),
        cmocka_unit_test(test_approach_paper_figure1),
        cmocka_unit_test(test_approach_far_side_goes_around),
        cmocka_unit_test(test_approach_property),
        cmocka_unit_test(test_dribble),
        cmocka_unit_test(test_dribble_slow_in_turns),
        cmocka_unit_test(test_dribble_ball_lost),
        cmocka_unit_test(test_dribble_property),
        cmocka_unit_test(test_plant_loses_unseated_ball_in_turn),
        cmocka_unit_test(test_dribble_from_unseated_handover),
        cmocka_unit_test(test_dribble_faster_when_aligned),
        cmocka_unit_test(test_handover_without_stop),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_dubins_words),
        cmocka_unit_test(test_start_errors),
        cmocka_unit_test(test_path_time),
    };
    return cmocka_run_group_tests_name("actions", tests, setup, NULL);
}
