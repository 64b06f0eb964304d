/* The plant loop (see plant.h and docs/simulator.md). */
#include "plant.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcm_bus.h"
#include "sim_rng.h"
#include "srmsg_cmd_t.h"
#include "srmsg_sim_ctrl_t.h"
#include "srmsg_sim_status_t.h"
#include "srmsg_state_t.h"

#define STATUS_PERIOD 1.0      /* [s] wall time between status messages */
#define MAX_CATCH_UP_TICKS 5   /* real time: ticks run in one spin when late */
#define CHANNEL_LEN (32 + SIM_PLANT_MAX_SUFFIX)

typedef struct plant_cmd {
    double v, omega;
} plant_cmd;

struct sim_plant {
    sim_plant_config cfg;
    lcm_t *lcm;       /* lcm_url: SR_SIM_CTRL in, SR_SIM_STATUS out */
    lcm_t *lcm_state; /* SR_STATE out: == lcm, or an instance that only publishes (no
                         receive socket: LCM opens it on the first subscribe) */
    lcm_t *lcm_cmd;   /* SR_CMD in: == lcm, or an instance of its own */
    char ch_ctrl[CHANNEL_LEN], ch_cmd[CHANNEL_LEN], ch_state[CHANNEL_LEN],
        ch_status[CHANNEL_LEN];

    sim_soccer *world;
    int have_world;  /* a reset was accepted */
    int quit;

    /* episode */
    int32_t epoch;
    int lockstep;
    int paused;
    int64_t max_ticks;
    double sensor_noise;
    sim_rng noise_rng;

    /* actuation delay: a FIFO of `delay` commands, prefilled with the initial speed */
    int delay;
    plant_cmd fifo[SIM_PLANT_MAX_DELAY + 1];
    int fifo_head;

    /* real time */
    plant_cmd latest;
    double latest_wall;  /* when `latest` arrived */
    double tick_base_wall; /* wall time of tick 0 (moved when the plant fell behind) */

    double reset_wall;
    double next_status_wall;
    sim_plant_counters counters;
};

static double now(const sim_plant *p)
{
    return p->cfg.clock(p->cfg.clock_ctx);
}

static void log_line(const sim_plant *p, const char *what, const char *detail)
{
    if (!p->cfg.quiet)
        fprintf(stderr, "sr_sim: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
}

/* ---- publishing ------------------------------------------------------------------------ */

static int64_t sim_utime(int64_t tick)
{
    return tick * (int64_t)llround(SIM_SOCCER_CONTROL_PERIOD * 1e6);
}

static void publish_state(sim_plant *p)
{
    sim_soccer_state s;
    srmsg_state_t msg;
    sim_soccer_get_state(p->world, &s);
    memset(&msg, 0, sizeof msg);
    msg.utime = sim_utime(s.tick);
    msg.tick = s.tick;
    msg.epoch = p->epoch;
    msg.domain = SRMSG_STATE_T_DOMAIN_SOCCER;
    msg.robot_x = s.x;
    msg.robot_y = s.y;
    msg.robot_phi = s.phi;
    msg.ball_x = s.ball_x;
    msg.ball_y = s.ball_y;
    msg.ball_vx = s.ball_vx;
    msg.ball_vy = s.ball_vy;
    if (p->sensor_noise > 0.0) {
        /* Localisation noise: the pose is off, and the ball, which a robot perceives from
         * its own body, is off with it (its position relative to the robot is exact). */
        const double ex = p->sensor_noise * sim_rng_gauss(&p->noise_rng);
        const double ey = p->sensor_noise * sim_rng_gauss(&p->noise_rng);
        const double ephi = p->sensor_noise * sim_rng_gauss(&p->noise_rng);
        double phi = atan2(sin(s.phi + ephi), cos(s.phi + ephi));
        msg.robot_x = s.x + ex;
        msg.robot_y = s.y + ey;
        msg.robot_phi = phi <= -M_PI ? M_PI : phi;
        const double c = cos(ephi), sn = sin(ephi);
        const double bx = s.ball_x - s.x, by = s.ball_y - s.y;
        msg.ball_x = msg.robot_x + c * bx - sn * by;
        msg.ball_y = msg.robot_y + sn * bx + c * by;
        msg.ball_vx = c * s.ball_vx - sn * s.ball_vy;
        msg.ball_vy = sn * s.ball_vx + c * s.ball_vy;
    }
    msg.robot_v = s.v;
    msg.robot_omega = s.omega;
    msg.wheel_speed[0] = s.wheel_speed[SIM_WHEEL_LEFT];
    msg.wheel_speed[1] = s.wheel_speed[SIM_WHEEL_RIGHT];
    msg.ball_held = (int8_t)(s.ball_held != 0);
    if (srmsg_state_t_publish(p->lcm_state, p->ch_state, &msg) == 0)
        p->counters.n_state++;
}

static void publish_status(sim_plant *p)
{
    srmsg_sim_status_t msg;
    memset(&msg, 0, sizeof msg);
    int64_t tick = 0;
    if (p->have_world) {
        sim_soccer_state s;
        sim_soccer_get_state(p->world, &s);
        tick = s.tick;
    }
    double wall = now(p) - p->reset_wall;
    msg.utime = sim_utime(tick);
    msg.epoch = p->epoch;
    msg.tick = tick;
    msg.lockstep = (int8_t)(p->lockstep != 0);
    msg.paused = (int8_t)(p->paused || !p->have_world);
    msg.n_cmd = p->counters.n_cmd;
    msg.n_cmd_ignored = p->counters.n_cmd_ignored;
    msg.n_malformed = p->counters.n_malformed;
    msg.realtime_factor =
        (p->have_world && wall > 0.0) ? (double)tick * SIM_SOCCER_CONTROL_PERIOD / wall : 0.0;
    srmsg_sim_status_t_publish(p->lcm, p->ch_status, &msg);
}

/* ---- stepping ---------------------------------------------------------------------------- */

/* Pushes the command received now and returns the one to apply (delay ticks older). */
static plant_cmd delay_line(sim_plant *p, plant_cmd in)
{
    if (p->delay == 0)
        return in;
    plant_cmd out = p->fifo[p->fifo_head];
    p->fifo[p->fifo_head] = in;
    p->fifo_head = (p->fifo_head + 1) % p->delay;
    return out;
}

static void pause_plant(sim_plant *p, const char *why)
{
    if (p->paused)
        return;
    p->paused = 1;
    log_line(p, "paused", why);
    publish_status(p);
}

static void advance(sim_plant *p, plant_cmd cmd)
{
    plant_cmd applied = delay_line(p, cmd);
    /* Commands were validated finite; the world cannot refuse them. */
    (void)sim_soccer_step(p->world, applied.v, applied.omega);
    publish_state(p);
    sim_soccer_state s;
    sim_soccer_get_state(p->world, &s);
    if (p->max_ticks > 0 && s.tick >= p->max_ticks)
        pause_plant(p, "max_ticks reached");
}

static void run_realtime_ticks(sim_plant *p)
{
    if (!p->have_world || p->lockstep || p->paused)
        return;
    double dt = SIM_SOCCER_CONTROL_PERIOD;
    for (int k = 0; k < MAX_CATCH_UP_TICKS && !p->paused; k++) {
        sim_soccer_state s;
        sim_soccer_get_state(p->world, &s);
        double due = p->tick_base_wall + (double)(s.tick + 1) * dt;
        double t = now(p);
        if (t < due)
            return;
        if (t > due + MAX_CATCH_UP_TICKS * dt) {
            /* Too far behind (machine stalled): resume from now instead of bursting. */
            p->tick_base_wall = t - (double)(s.tick + 1) * dt;
        }
        plant_cmd cmd = p->latest;
        if (t - p->latest_wall > SIM_PLANT_WATCHDOG_PERIODS * dt) {
            cmd.v = 0.0; /* watchdog: no fresh command, brake like a real robot */
            cmd.omega = 0.0;
        }
        advance(p, cmd);
    }
}

/* ---- handlers ---------------------------------------------------------------------------- */

static int reset_world(sim_plant *p, const srmsg_sim_ctrl_t *m)
{
    const sim_soccer_params *params = sim_soccer_get_params(p->world);
    const char *why = NULL;
    sim_soccer_init in;
    memset(&in, 0, sizeof in);
    in.seed = (uint64_t)m->seed;
    in.robot_x = m->robot_x;
    in.robot_y = m->robot_y;
    in.robot_phi = m->robot_phi;
    in.robot_v = m->robot_v;
    in.ball_x = m->ball_x;
    in.ball_y = m->ball_y;
    in.wheel_slip = m->wheel_slip;
    in.ball_rolling_friction = m->ball_rolling_friction;

    if (m->domain != SRMSG_STATE_T_DOMAIN_SOCCER)
        why = "domain is not DOMAIN_SOCCER";
    else if (m->max_ticks < 0)
        why = "max_ticks < 0";
    else if (m->actuation_delay < 0 || m->actuation_delay > SIM_PLANT_MAX_DELAY)
        why = "actuation_delay outside [0, 100] ticks";
    else if (!(m->sensor_noise >= 0.0 && m->sensor_noise <= SIM_PLANT_MAX_SENSOR_NOISE))
        why = "sensor_noise outside [0, 1]";
    else
        sim_soccer_validate_init(params, &in, &why);
    if (why) {
        p->counters.n_malformed++;
        log_line(p, "reset ignored", why);
        return -1;
    }
    /* A ball placed in the pocket travels with the robot. */
    if (sim_soccer_pocket_contains(params, in.robot_x, in.robot_y, in.robot_phi, in.ball_x,
                                   in.ball_y)) {
        in.ball_vx = in.robot_v * cos(in.robot_phi);
        in.ball_vy = in.robot_v * sin(in.robot_phi);
    }
    if (sim_soccer_reset(p->world, &in) != SIM_OK) {
        p->counters.n_malformed++;
        return -1;
    }
    p->have_world = 1;
    p->epoch = m->seq;
    p->lockstep = m->lockstep != 0;
    p->paused = 0;
    p->max_ticks = m->max_ticks;
    p->sensor_noise = m->sensor_noise;
    sim_rng_seed(&p->noise_rng, (uint64_t)m->seed);
    p->delay = m->actuation_delay;
    p->fifo_head = 0;
    for (int i = 0; i < SIM_PLANT_MAX_DELAY + 1; i++) {
        p->fifo[i].v = in.robot_v; /* until the first command comes through, keep going */
        p->fifo[i].omega = 0.0;
    }
    p->latest.v = in.robot_v;
    p->latest.omega = 0.0;
    p->reset_wall = now(p);
    p->latest_wall = p->reset_wall;
    p->tick_base_wall = p->reset_wall;
    p->counters.n_reset++;
    publish_state(p); /* tick 0 of the new epoch */
    return 0;
}

static void on_ctrl(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    sim_plant *p = user;
    srmsg_sim_ctrl_t m;
    (void)channel;
    int n = srmsg_sim_ctrl_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m);
    if (n < 0 || (uint32_t)n != rbuf->data_size) {
        if (n >= 0)
            srmsg_sim_ctrl_t_decode_cleanup(&m);
        p->counters.n_malformed++;
        return;
    }
    srmsg_sim_ctrl_t_decode_cleanup(&m); /* fixed-size type: frees nothing */
    switch (m.op) {
    case SRMSG_SIM_CTRL_T_OP_RESET:
        reset_world(p, &m);
        break;
    case SRMSG_SIM_CTRL_T_OP_PAUSE:
        if (p->have_world)
            pause_plant(p, "OP_PAUSE");
        break;
    case SRMSG_SIM_CTRL_T_OP_QUIT:
        p->quit = 1;
        log_line(p, "quit", NULL);
        break;
    default:
        p->counters.n_malformed++;
        break;
    }
}

static void on_cmd(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    sim_plant *p = user;
    srmsg_cmd_t m;
    (void)channel;
    int n = srmsg_cmd_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m);
    if (n < 0 || (uint32_t)n != rbuf->data_size || !isfinite(m.v) || !isfinite(m.omega)) {
        if (n >= 0)
            srmsg_cmd_t_decode_cleanup(&m);
        p->counters.n_malformed++;
        return;
    }
    srmsg_cmd_t_decode_cleanup(&m);
    int is_stop = m.tick == SRMSG_CMD_T_TICK_NONE || (m.flags & SRMSG_CMD_T_FLAG_STOP) != 0;
    if (!p->have_world || p->paused) {
        p->counters.n_cmd_ignored++;
        return;
    }
    plant_cmd cmd = {m.v, m.omega};
    if (p->lockstep) {
        sim_soccer_state s;
        sim_soccer_get_state(p->world, &s);
        if (is_stop || m.epoch != p->epoch || m.tick != s.tick) {
            p->counters.n_cmd_ignored++;
            return;
        }
        p->counters.n_cmd++;
        advance(p, cmd);
        return;
    }
    /* Real time: the latest command of this epoch, or a stop from anyone, is applied. */
    if (!is_stop && m.epoch != p->epoch) {
        p->counters.n_cmd_ignored++;
        return;
    }
    if (is_stop) {
        cmd.v = 0.0;
        cmd.omega = 0.0;
    }
    p->counters.n_cmd++;
    p->latest = cmd;
    p->latest_wall = now(p);
}

/* ---- lifecycle --------------------------------------------------------------------------- */

sim_plant *sim_plant_create(const sim_plant_config *cfg)
{
    const char *suffix = cfg && cfg->suffix ? cfg->suffix : "";
    if (strlen(suffix) > SIM_PLANT_MAX_SUFFIX)
        return NULL;
    sim_plant *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    if (cfg)
        p->cfg = *cfg;
    if (!p->cfg.clock)
        p->cfg.clock = sim_monotonic_now;
    snprintf(p->ch_ctrl, sizeof p->ch_ctrl, "SR_SIM_CTRL%s", suffix);
    snprintf(p->ch_cmd, sizeof p->ch_cmd, "SR_CMD%s", suffix);
    snprintf(p->ch_state, sizeof p->ch_state, "SR_STATE%s", suffix);
    snprintf(p->ch_status, sizeof p->ch_status, "SR_SIM_STATUS%s", suffix);
    p->world = sim_soccer_create(NULL);
    if (!p->world || sim_lcm_bus_open(p->cfg.lcm_url, p->cfg.lcm_state_url,
                                      p->cfg.lcm_cmd_url, &p->lcm, &p->lcm_state,
                                      &p->lcm_cmd) != 0) {
        sim_plant_destroy(p);
        return NULL;
    }
    /* Subscriptions live as long as the plant: never unsubscribe in a handler (liblcm
       1.3.1 crashes then). */
    if (!lcm_subscribe(p->lcm, p->ch_ctrl, on_ctrl, p) ||
        !lcm_subscribe(p->lcm_cmd, p->ch_cmd, on_cmd, p)) {
        sim_plant_destroy(p);
        return NULL;
    }
    p->reset_wall = now(p);
    p->next_status_wall = p->reset_wall + STATUS_PERIOD;
    return p;
}

void sim_plant_destroy(sim_plant *p)
{
    if (!p)
        return;
    sim_lcm_bus_close(p->lcm, p->lcm_state, p->lcm_cmd);
    sim_soccer_destroy(p->world);
    free(p);
}

lcm_t *sim_plant_lcm(sim_plant *p)
{
    return p->lcm;
}

lcm_t *sim_plant_state_lcm(sim_plant *p)
{
    return p->lcm_state;
}

lcm_t *sim_plant_cmd_lcm(sim_plant *p)
{
    return p->lcm_cmd;
}

int sim_plant_spin(sim_plant *p, double timeout_s)
{
    if (p->quit)
        return 0;
    double t = now(p);
    double wait = fmin(timeout_s, p->next_status_wall - t);
    if (p->have_world && !p->lockstep && !p->paused) {
        sim_soccer_state s;
        sim_soccer_get_state(p->world, &s);
        double due = p->tick_base_wall + (double)(s.tick + 1) * SIM_SOCCER_CONTROL_PERIOD;
        wait = fmin(wait, due - t);
    }
    /* the control instance and, when it is another one, the command instance */
    if (sim_lcm_bus_wait(p->lcm, p->lcm_cmd, wait) != 0)
        return -1;

    run_realtime_ticks(p);
    t = now(p);
    if (t >= p->next_status_wall) {
        publish_status(p);
        p->next_status_wall = t + STATUS_PERIOD;
    }
    return p->quit ? 0 : 1;
}

int sim_plant_run(sim_plant *p, volatile sig_atomic_t *stop)
{
    int rc = 1;
    while (rc > 0 && !(stop && *stop))
        rc = sim_plant_spin(p, 0.1);
    return rc < 0 ? rc : 0;
}

void sim_plant_get_counters(const sim_plant *p, sim_plant_counters *out)
{
    *out = p->counters;
}

const sim_soccer *sim_plant_world(const sim_plant *p)
{
    return p->have_world ? p->world : NULL;
}

int32_t sim_plant_epoch(const sim_plant *p)
{
    return p->epoch;
}

int sim_plant_paused(const sim_plant *p)
{
    return p->paused;
}
