/* sim_measure: measures what the soccer world's physics allow, for docs/dribbler.md and
 * docs/simulator.md: the ball's rolling deceleration, the robot's top speed and acceleration,
 * the dribbler's limits (straight speed, acceleration, braking, turn rate vs. speed) and the
 * real-time factor in lock-step, with and without the LCM plant round trip.
 *
 *   sim_measure [--robot roller|guide] [--lcm URL]
 *       --robot  the robot measured (default roller; docs/dribbler.md)
 *       --lcm    default memq://, in-process; a udpm URL needs a private network namespace,
 *                see docs/simulator.md
 *
 * Each limit is the largest value of a grid for which the trial and every smaller value of
 * the grid kept the ball in the pocket on every tick. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "plant.h"
#include "soccer_trials.h"
#include "srmsg_cmd_t.h"
#include "srmsg_sim_ctrl_t.h"
#include "srmsg_state_t.h"

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The robot measured (--robot). */
static int robot = SIM_ROBOT_ROLLER;

static void robot_params(sim_soccer_params *p)
{
    sim_soccer_params_for(robot, p);
}

/* ---- trials -------------------------------------------------------------------------------- */

static int held_trial(const sim_soccer_params *p, const sim_soccer_init *in, double v,
                      double omega, double duration, double max_turn, sim_trial_result *r)
{
    sim_soccer *w = sim_soccer_create(p);
    int rc = w ? sim_trial_drive(w, in, v, omega, duration, max_turn, r) : SIM_E_NOMEM;
    sim_soccer_destroy(w);
    return rc == SIM_OK && r->held_throughout;
}

/* Largest omega of the grid held while driving at v; ramp is the firmware's limit. */
static double turn_limit(double v, double accel_limit)
{
    sim_soccer_params p;
    robot_params(&p);
    p.drive.accel_limit = accel_limit;
    double best = 0.0;
    for (double om = 0.125; om <= 6.0 + 1e-9; om += 0.125) {
        sim_soccer_init in;
        sim_trial_result r;
        sim_trial_init_held(-6.0, -4.0, 0.0, v, &in);
        /* a quarter turn, or 6 s at most */
        if (!held_trial(&p, &in, v, om, 6.0, M_PI / 2, &r))
            break;
        best = om;
    }
    return best;
}

/* Largest deceleration of the grid with which the robot stops from v0 holding the ball. */
static double brake_limit(double v0)
{
    double best = 0.0;
    for (double a = 0.25; a <= 8.0 + 1e-9; a += 0.25) {
        sim_soccer_params p;
        robot_params(&p);
        p.drive.accel_limit = a;
        p.wheel_torque_limit = 20.0; /* the motors must not be the limit here */
        sim_soccer_init in;
        sim_trial_result r;
        sim_trial_init_held(-6.0, 0.0, 0.0, v0, &in);
        if (!held_trial(&p, &in, 0.0, 0.0, v0 / a + 1.5, 0.0, &r))
            break;
        best = a;
    }
    return best;
}

/* Largest acceleration of the grid from rest to v1 holding the ball; also the peak measured. */
static double accel_limit_held(double v1, double *peak_seen)
{
    double best = 0.0;
    *peak_seen = 0.0;
    for (double a = 0.5; a <= 8.0 + 1e-9; a += 0.5) {
        sim_soccer_params p;
        robot_params(&p);
        p.drive.accel_limit = a;
        p.wheel_torque_limit = 20.0;
        sim_soccer_init in;
        sim_trial_result r;
        sim_trial_init_held(-8.0, 0.0, 0.0, 0.0, &in);
        if (!held_trial(&p, &in, v1, 0.0, v1 / a + 1.5, 0.0, &r))
            break;
        best = a;
        *peak_seen = r.peak_accel;
    }
    return best;
}

static void measure_ball(void)
{
    sim_soccer_params p;
    robot_params(&p);
    printf("\n[ball] free roll on the carpet (rolling coefficient rho = %.4g m)\n",
           p.ball_rolling_rho);
    printf("  v0 [m/s]  stop time [s]  distance [m]  mean deceleration [m/s^2]\n");
    const double speeds[] = {0.5, 1.0, 2.0, 4.0};
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        sim_soccer *w = sim_soccer_create(&p);
        sim_soccer_state s;
        const double stop = sim_trial_roll(w, speeds[i], 0.0, 30.0, &s);
        const double d = s.ball_x - (-7.0);
        printf("  %8.2f  %13.2f  %12.3f  %.3f\n", speeds[i], stop, d,
               speeds[i] * speeds[i] / (2.0 * d));
        sim_soccer_destroy(w);
    }
}

static void measure_robot(void)
{
    sim_soccer_params params;
    robot_params(&params);
    sim_soccer *w = sim_soccer_create(&params);
    const sim_soccer_params *p = sim_soccer_get_params(w);
    sim_soccer_init in;
    memset(&in, 0, sizeof in);
    in.robot_x = -8.0;
    in.ball_x = 8.0;
    sim_soccer_reset(w, &in);
    sim_soccer_state s;
    double t_19 = -1.0, peak_v = 0.0, peak_a = 0.0, prev_v = 0.0;
    for (int t = 0; t < 300; t++) {
        sim_soccer_step(w, 3.0, 0.0); /* more than the top speed */
        sim_soccer_get_state(w, &s);
        if (t_19 < 0.0 && s.v >= 1.9)
            t_19 = s.time;
        peak_v = fmax(peak_v, s.v);
        peak_a = fmax(peak_a, (s.v - prev_v) / SIM_SOCCER_CONTROL_PERIOD);
        prev_v = s.v;
    }
    printf("\n[robot] command v = 3 m/s from rest (firmware ramp %.2f m/s^2, top speed %.2f "
           "m/s)\n",
           p->drive.accel_limit, p->drive.top_speed);
    printf("  time to 1.9 m/s %.2f s, top speed %.4f m/s, peak acceleration %.2f m/s^2\n",
           t_19, peak_v, peak_a);
    sim_soccer_destroy(w);
}

static void measure_dribbler(void)
{
    sim_soccer_params p;
    robot_params(&p);

    printf("\n[dribbler] straight from rest with the default ramp, 5 s, ball held?\n  ");
    const double speeds[] = {0.3, 0.5, 1.0, 1.5, 2.0};
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        sim_soccer_init in;
        sim_trial_result r;
        sim_trial_init_held(-8.5, 0.0, 0.0, 0.0, &in);
        int held = held_trial(&p, &in, speeds[i], 0.0, 5.0, 0.0, &r);
        printf("v=%.1f:%s  ", speeds[i], held ? "held" : "LOST");
    }
    printf("\n");

    double peak;
    double acc = accel_limit_held(1.0, &peak);
    printf("\n[dribbler] accelerating from rest to 1 m/s, ramp grid 0.5 .. 8 m/s^2\n");
    printf("  largest ramp held %.2f m/s^2 (peak measured acceleration %.2f m/s^2)%s\n", acc,
           peak, acc >= 8.0 ? "  [the whole grid held]" : "");

    printf("\n[dribbler] stopping (command v = 0) from v0, ramp grid 0.25 .. 8 m/s^2\n");
    const double v0s[] = {0.3, 0.5, 1.0, 2.0};
    for (size_t i = 0; i < sizeof v0s / sizeof v0s[0]; i++)
        printf("  from %.1f m/s: largest deceleration held %.2f m/s^2\n", v0s[i],
               brake_limit(v0s[i]));

    printf("\n[dribbler] largest turn rate held [rad/s] while driving at v (grid step 0.125,"
           " a quarter turn or 6 s)\n");
    printf("  v [m/s]   gentle ramp (0.5 m/s^2/wheel)   default ramp (%.1f m/s^2/wheel)\n",
           p.drive.accel_limit);
    const double vs[] = {0.0, 0.3, 0.5, 1.0, 1.5, 2.0};
    for (size_t i = 0; i < sizeof vs / sizeof vs[0]; i++)
        printf("  %7.1f   %29.3f   %30.3f\n", vs[i], turn_limit(vs[i], 0.5),
               turn_limit(vs[i], p.drive.accel_limit));
}

/* How a lost ball goes: a full stop with the default ramp from v0, and a stepped turn. The
 * robot stops; the ball rolls on until it stops too. */
static void measure_losing(void)
{
    sim_soccer_params p;
    robot_params(&p);
    printf("\n[losing] full stop (command v = 0, default ramp %.1f m/s^2) from v0 with the"
           " ball: when it left the pocket, where it came to rest ahead of the pocket\n",
           p.drive.accel_limit);
    printf("  v0 [m/s]  lost at [s]  robot stopped after [m]  ball at rest, ahead of the"
           " pocket [m]\n");
    const double v0s[] = {0.3, 0.5, 1.0, 2.0};
    for (size_t i = 0; i < sizeof v0s / sizeof v0s[0]; i++) {
        sim_soccer *w = sim_soccer_create(&p);
        sim_soccer_init in;
        sim_trial_result r;
        sim_trial_init_held(-6.0, 0.0, 0.0, v0s[i], &in);
        sim_trial_drive(w, &in, 0.0, 0.0, 12.0, 0.0, &r);
        const sim_soccer_state *s = &r.last;
        char lost[32];
        if (r.held_throughout)
            snprintf(lost, sizeof lost, "held");
        else
            snprintf(lost, sizeof lost, "%.2f", r.first_lost);
        printf("  %8.1f  %11s  %23.3f  %.3f\n", v0s[i], lost, s->x + 6.0,
               s->ball_rel_x - SIM_SOCCER_DRIBBLER_OFFSET);
        sim_soccer_destroy(w);
    }
    printf("\n[losing] stepped turn (command omega at once, default ramp) while driving at v:"
           " time until the ball left the pocket (6 s or a half turn at most)\n");
    printf("  v [m/s]  omega 0.5  omega 1.0  omega 2.0 [rad/s]\n");
    const double vs[] = {0.3, 1.0, 2.0}, oms[] = {0.5, 1.0, 2.0};
    for (size_t i = 0; i < sizeof vs / sizeof vs[0]; i++) {
        printf("  %7.1f", vs[i]);
        for (size_t j = 0; j < sizeof oms / sizeof oms[0]; j++) {
            sim_soccer_init in;
            sim_trial_result r;
            sim_trial_init_held(-6.0, -3.0, 0.0, vs[i], &in);
            if (held_trial(&p, &in, vs[i], oms[j], 6.0, M_PI, &r))
                printf("  %9s", "held");
            else
                printf("  %8.2fs", r.first_lost);
        }
        printf("\n");
    }
}

/* Taking the ball: the robot drives at constant v into a ball at rest 1 m ahead of the
 * pocket. Held: the sensor sees it on every tick from 1 s after the first contact to 3 s. */
static void measure_capture(void)
{
    sim_soccer_params p;
    robot_params(&p);
    printf("\n[capture] driving at v into a ball at rest, keeping v: held from 1 s after"
           " the first sight until 3 s later?\n  ");
    const double vs[] = {0.3, 0.5, 1.0, 1.5, 2.0};
    for (size_t i = 0; i < sizeof vs / sizeof vs[0]; i++) {
        sim_soccer *w = sim_soccer_create(&p);
        sim_soccer_init in;
        memset(&in, 0, sizeof in);
        in.robot_x = -8.0;
        in.robot_v = vs[i];
        in.ball_x = -8.0 + SIM_SOCCER_DRIBBLER_OFFSET + 1.0;
        sim_soccer_reset(w, &in);
        sim_soccer_state s;
        double first = -1.0;
        int held = 1;
        for (int t = 0; t < 800; t++) {
            sim_soccer_step(w, vs[i], 0.0);
            sim_soccer_get_state(w, &s);
            if (first < 0.0 && s.ball_held)
                first = s.time;
            if (first >= 0.0 && s.time >= first + 1.0 && s.time <= first + 4.0 && !s.ball_held)
                held = 0;
            if (first >= 0.0 && s.time > first + 4.0)
                break;
        }
        printf("v=%.1f:%s  ", vs[i], first < 0.0 ? "NEVER" : (held ? "held" : "LOST"));
        sim_soccer_destroy(w);
    }
    printf("\n");
}

/* ---- real-time factor ------------------------------------------------------------------ */

/* A command schedule with turns and speed changes, so contacts come and go. */
static void schedule(int64_t tick, double *v, double *omega)
{
    double t = (double)tick * SIM_SOCCER_CONTROL_PERIOD;
    *v = 0.3 + 0.2 * sin(0.5 * t);
    *omega = 0.4 * sin(0.3 * t);
}

static void measure_world_rtf(void)
{
    const int64_t n = 3000; /* 30 s of simulated time */
    sim_soccer_params p;
    robot_params(&p);
    sim_soccer *w = sim_soccer_create(&p);
    sim_soccer_init in;
    sim_trial_init_held(-8.0, 0.0, 0.0, 0.0, &in);
    sim_soccer_reset(w, &in);
    double t0 = wall_now();
    for (int64_t k = 0; k < n; k++) {
        double v, om;
        schedule(k, &v, &om);
        sim_soccer_step(w, v, om);
    }
    double wall = wall_now() - t0;
    printf("\n[speed] world only: %lld ticks (%.0f s simulated, %d ODE steps each) in %.3f s "
           "wall: %.0f ticks/s, real-time factor %.0fx\n",
           (long long)n, (double)n * SIM_SOCCER_CONTROL_PERIOD, SIM_SOCCER_STEPS_PER_PERIOD,
           wall, (double)n / wall, (double)n * SIM_SOCCER_CONTROL_PERIOD / wall);
    sim_soccer_destroy(w);
}

/* The plant and a client in one process on one LCM instance: every state is answered with
 * the command for its tick, as the runtime does. */
typedef struct rtf_client {
    lcm_t *lcm;
    const char *cmd_channel;
    int64_t last_tick;
    int32_t epoch;
} rtf_client;

static void on_state(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    rtf_client *c = user;
    srmsg_state_t s;
    (void)channel;
    if (srmsg_state_t_decode(rbuf->data, 0, (int)rbuf->data_size, &s) < 0)
        return;
    c->last_tick = s.tick;
    c->epoch = s.epoch;
    srmsg_cmd_t cmd;
    memset(&cmd, 0, sizeof cmd);
    cmd.tick = s.tick;
    cmd.epoch = s.epoch;
    schedule(s.tick, &cmd.v, &cmd.omega);
    srmsg_cmd_t_publish(c->lcm, c->cmd_channel, &cmd);
}

static void measure_plant_rtf(const char *url)
{
    const int64_t n = 3000;
    sim_plant_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.lcm_url = url;
    cfg.suffix = "_MEASURE";
    cfg.quiet = 1;
    cfg.robot = robot;
    sim_plant *plant = sim_plant_create(&cfg);
    if (!plant) {
        printf("\n[speed] plant over %s: cannot open LCM\n", url);
        return;
    }
    rtf_client client = {sim_plant_lcm(plant), "SR_CMD_MEASURE", -1, 0};
    lcm_subscribe(client.lcm, "SR_STATE_MEASURE", on_state, &client);

    srmsg_sim_ctrl_t ctrl;
    memset(&ctrl, 0, sizeof ctrl);
    ctrl.seq = 7;
    ctrl.op = SRMSG_SIM_CTRL_T_OP_RESET;
    ctrl.lockstep = 1;
    ctrl.seed = 1;
    ctrl.max_ticks = n;
    ctrl.domain = SRMSG_STATE_T_DOMAIN_SOCCER;
    ctrl.robot = (int8_t)robot;
    ctrl.robot_x = -8.0;
    ctrl.ball_x = -8.0 + SIM_SOCCER_DRIBBLER_OFFSET;
    double t0 = wall_now();
    srmsg_sim_ctrl_t_publish(client.lcm, "SR_SIM_CTRL_MEASURE", &ctrl);
    /* bounded: at most 60 s of wall time */
    while (client.last_tick < n && wall_now() - t0 < 60.0 && sim_plant_spin(plant, 0.2) > 0) {
    }
    double wall = wall_now() - t0;
    double ticks = (double)(client.last_tick < 0 ? 0 : client.last_tick);
    printf("[speed] lock-step plant over %s (state -> cmd round trip in one process): %.0f "
           "ticks in %.3f s wall: %.0f ticks/s, real-time factor %.0fx\n",
           url, ticks, wall, ticks / wall, ticks * SIM_SOCCER_CONTROL_PERIOD / wall);
    sim_plant_destroy(plant);
}

int main(int argc, char **argv)
{
    const char *url = "memq://";
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--lcm") == 0 && i + 1 < argc) {
            url = argv[++i];
        } else if (strcmp(argv[i], "--robot") == 0 && i + 1 < argc) {
            robot = sim_soccer_robot_from_name(argv[++i]);
            if (!robot) {
                fprintf(stderr, "sim_measure: unknown robot '%s' (roller, guide)\n", argv[i]);
                return 2;
            }
        } else {
            fprintf(stderr, "usage: sim_measure [--robot roller|guide] [--lcm URL]\n");
            return 2;
        }
    }
    printf("sim_measure: soccer world, robot '%s', ODE dWorldStep at %d Hz, control period"
           " %.0f ms\n",
           sim_soccer_robot_name(robot),
           (int)lround(SIM_SOCCER_STEPS_PER_PERIOD / SIM_SOCCER_CONTROL_PERIOD),
           SIM_SOCCER_CONTROL_PERIOD * 1e3);
    measure_ball();
    measure_robot();
    measure_dribbler();
    measure_losing();
    measure_capture();
    measure_world_rtf();
    measure_plant_rtf(url);
    printf("\n[solver] recoverable ODE messages during all of the above: %lld\n",
           (long long)sim_soccer_solver_messages());
    return 0;
}
