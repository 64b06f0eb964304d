/* The arm plant loop (see arm_plant.h and docs/simulator.md, "The arm"). It follows plant.c
 * rule by rule; what differs is the world, the messages and the safe stop: where the soccer
 * plant commands zero speed, the arm's servos stop and hold (sim_arm_step_stop), since zero
 * torque would drop the tilt link. */
#include "arm_plant.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcm_bus.h"
#include "srmsg_arm_cmd_t.h"
#include "srmsg_arm_ctrl_t.h"
#include "srmsg_arm_state_t.h"
#include "srmsg_sim_status_t.h"

#define STATUS_PERIOD 1.0      /* [s] wall time between status messages */
#define MAX_CATCH_UP_TICKS 5   /* real time: ticks run in one spin when late */
#define CHANNEL_LEN (32 + SIM_PLANT_MAX_SUFFIX)

typedef struct arm_cmd {
    int stop; /* the servos' stop instead of the torques */
    double torque[SIM_ARM_N_JOINTS];
} arm_cmd;

struct sim_arm_plant {
    sim_plant_config cfg;
    lcm_t *lcm;       /* lcm_url: SR_SIM_CTRL_ARM in, SR_SIM_STATUS_ARM out */
    lcm_t *lcm_state; /* SR_STATE_ARM out */
    lcm_t *lcm_cmd;   /* SR_CMD_ARM in */
    char ch_ctrl[CHANNEL_LEN], ch_cmd[CHANNEL_LEN], ch_state[CHANNEL_LEN],
        ch_status[CHANNEL_LEN];

    sim_arm *world;
    int have_world; /* a reset was accepted */
    int quit;

    /* episode */
    int32_t epoch;
    int lockstep;
    int paused;
    int64_t max_ticks;

    /* real time */
    arm_cmd latest;
    double latest_wall;    /* when `latest` arrived */
    double tick_base_wall; /* wall time of tick 0 (moved when the plant fell behind) */

    double reset_wall;
    double next_status_wall;
    sim_plant_counters counters;
};

static double now(const sim_arm_plant *p)
{
    return p->cfg.clock(p->cfg.clock_ctx);
}

static void log_line(const sim_arm_plant *p, const char *what, const char *detail)
{
    if (!p->cfg.quiet)
        fprintf(stderr, "sr_sim_arm: %s%s%s\n", what, detail ? ": " : "",
                detail ? detail : "");
}

static int64_t current_tick(const sim_arm_plant *p)
{
    sim_arm_state s;
    sim_arm_get_state(p->world, &s);
    return s.tick;
}

/* ---- publishing ------------------------------------------------------------------------ */

static void publish_state(sim_arm_plant *p)
{
    sim_arm_state s;
    srmsg_arm_state_t msg;
    sim_arm_get_state(p->world, &s);
    memset(&msg, 0, sizeof msg);
    msg.utime = s.tick * (int64_t)SIM_ARM_CONTROL_PERIOD_US;
    msg.tick = s.tick;
    msg.epoch = p->epoch;
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        msg.q[i] = s.q[i];
        msg.qdot[i] = s.qdot[i];
        msg.torque[i] = s.torque[i];
    }
    for (int k = 0; k < 3; k++)
        msg.tool[k] = s.tool[k];
    if (srmsg_arm_state_t_publish(p->lcm_state, p->ch_state, &msg) == 0)
        p->counters.n_state++;
}

static void publish_status(sim_arm_plant *p)
{
    srmsg_sim_status_t msg;
    memset(&msg, 0, sizeof msg);
    const int64_t tick = p->have_world ? current_tick(p) : 0;
    const double wall = now(p) - p->reset_wall;
    msg.utime = tick * (int64_t)SIM_ARM_CONTROL_PERIOD_US;
    msg.epoch = p->epoch;
    msg.tick = tick;
    msg.lockstep = (int8_t)(p->lockstep != 0);
    msg.paused = (int8_t)(p->paused || !p->have_world);
    msg.n_cmd = p->counters.n_cmd;
    msg.n_cmd_ignored = p->counters.n_cmd_ignored;
    msg.n_malformed = p->counters.n_malformed;
    msg.realtime_factor =
        (p->have_world && wall > 0.0) ? (double)tick * SIM_ARM_CONTROL_PERIOD / wall : 0.0;
    srmsg_sim_status_t_publish(p->lcm, p->ch_status, &msg);
}

/* ---- stepping ---------------------------------------------------------------------------- */

static void pause_plant(sim_arm_plant *p, const char *why)
{
    if (p->paused)
        return;
    p->paused = 1;
    log_line(p, "paused", why);
    publish_status(p);
}

static void advance(sim_arm_plant *p, const arm_cmd *cmd)
{
    /* Commands were validated finite; the world cannot refuse them. */
    if (cmd->stop)
        (void)sim_arm_step_stop(p->world);
    else
        (void)sim_arm_step(p->world, cmd->torque);
    publish_state(p);
    if (p->max_ticks > 0 && current_tick(p) >= p->max_ticks)
        pause_plant(p, "max_ticks reached");
}

static void run_realtime_ticks(sim_arm_plant *p)
{
    if (!p->have_world || p->lockstep || p->paused)
        return;
    const double dt = SIM_ARM_CONTROL_PERIOD;
    for (int k = 0; k < MAX_CATCH_UP_TICKS && !p->paused; k++) {
        const int64_t tick = current_tick(p);
        const double due = p->tick_base_wall + (double)(tick + 1) * dt;
        const double t = now(p);
        if (t < due)
            return;
        if (t > due + MAX_CATCH_UP_TICKS * dt) {
            /* Too far behind (machine stalled): resume from now instead of bursting. */
            p->tick_base_wall = t - (double)(tick + 1) * dt;
        }
        arm_cmd cmd = p->latest;
        if (t - p->latest_wall > SIM_PLANT_WATCHDOG_PERIODS * dt)
            cmd.stop = 1; /* watchdog: no fresh command, the servos stop and hold */
        advance(p, &cmd);
    }
}

/* ---- handlers ---------------------------------------------------------------------------- */

static int reset_world(sim_arm_plant *p, const srmsg_arm_ctrl_t *m)
{
    const char *why = NULL;
    sim_arm_init in;
    memset(&in, 0, sizeof in);
    in.seed = (uint64_t)m->seed;
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        in.q[i] = m->q[i];
        in.qdot[i] = m->qdot[i];
    }
    if (m->max_ticks < 0)
        why = "max_ticks < 0";
    else
        sim_arm_validate_init(sim_arm_get_params(p->world), &in, &why);
    if (why || sim_arm_reset(p->world, &in) != SIM_ARM_OK) {
        p->counters.n_malformed++;
        log_line(p, "reset ignored", why ? why : "the world refused it");
        return -1;
    }
    p->have_world = 1;
    p->epoch = m->seq;
    p->lockstep = m->lockstep != 0;
    p->paused = 0;
    p->max_ticks = m->max_ticks;
    /* Until the first command arrives the servos stop and hold (the arm brakes its initial
       speed): zero torque would drop the tilt link. */
    memset(&p->latest, 0, sizeof p->latest);
    p->latest.stop = 1;
    p->reset_wall = now(p);
    p->latest_wall = p->reset_wall;
    p->tick_base_wall = p->reset_wall;
    p->counters.n_reset++;
    publish_state(p); /* tick 0 of the new epoch */
    return 0;
}

static void on_ctrl(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    sim_arm_plant *p = user;
    srmsg_arm_ctrl_t m;
    (void)channel;
    int n = srmsg_arm_ctrl_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m);
    if (n < 0 || (uint32_t)n != rbuf->data_size) {
        if (n >= 0)
            srmsg_arm_ctrl_t_decode_cleanup(&m);
        p->counters.n_malformed++;
        return;
    }
    srmsg_arm_ctrl_t_decode_cleanup(&m); /* fixed-size type: frees nothing */
    switch (m.op) {
    case SRMSG_ARM_CTRL_T_OP_RESET:
        reset_world(p, &m);
        break;
    case SRMSG_ARM_CTRL_T_OP_PAUSE:
        if (p->have_world)
            pause_plant(p, "OP_PAUSE");
        break;
    case SRMSG_ARM_CTRL_T_OP_QUIT:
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
    sim_arm_plant *p = user;
    srmsg_arm_cmd_t m;
    (void)channel;
    int n = srmsg_arm_cmd_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m);
    if (n < 0 || (uint32_t)n != rbuf->data_size || !isfinite(m.torque[0]) ||
        !isfinite(m.torque[1])) {
        if (n >= 0)
            srmsg_arm_cmd_t_decode_cleanup(&m);
        p->counters.n_malformed++;
        return;
    }
    srmsg_arm_cmd_t_decode_cleanup(&m);
    const int is_stop =
        m.tick == SRMSG_ARM_CMD_T_TICK_NONE || (m.flags & SRMSG_ARM_CMD_T_FLAG_STOP) != 0;
    if (!p->have_world || p->paused) {
        p->counters.n_cmd_ignored++;
        return;
    }
    arm_cmd cmd;
    memset(&cmd, 0, sizeof cmd);
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
        cmd.torque[i] = m.torque[i];
    if (p->lockstep) {
        if (is_stop || m.epoch != p->epoch || m.tick != current_tick(p)) {
            p->counters.n_cmd_ignored++;
            return;
        }
        p->counters.n_cmd++;
        advance(p, &cmd);
        return;
    }
    /* Real time: the latest command of this epoch, or a stop from anyone, is applied. */
    if (!is_stop && m.epoch != p->epoch) {
        p->counters.n_cmd_ignored++;
        return;
    }
    if (is_stop) {
        memset(&cmd, 0, sizeof cmd);
        cmd.stop = 1;
    }
    p->counters.n_cmd++;
    p->latest = cmd;
    p->latest_wall = now(p);
}

/* ---- lifecycle --------------------------------------------------------------------------- */

sim_arm_plant *sim_arm_plant_create(const sim_plant_config *cfg)
{
    const char *suffix = cfg && cfg->suffix ? cfg->suffix : "";
    if (strlen(suffix) > SIM_PLANT_MAX_SUFFIX)
        return NULL;
    sim_arm_plant *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    if (cfg)
        p->cfg = *cfg;
    if (!p->cfg.clock)
        p->cfg.clock = sim_monotonic_now;
    snprintf(p->ch_ctrl, sizeof p->ch_ctrl, "SR_SIM_CTRL_ARM%s", suffix);
    snprintf(p->ch_cmd, sizeof p->ch_cmd, "SR_CMD_ARM%s", suffix);
    snprintf(p->ch_state, sizeof p->ch_state, "SR_STATE_ARM%s", suffix);
    snprintf(p->ch_status, sizeof p->ch_status, "SR_SIM_STATUS_ARM%s", suffix);
    p->world = sim_arm_create(NULL);
    if (!p->world || sim_lcm_bus_open(p->cfg.lcm_url, p->cfg.lcm_state_url,
                                      p->cfg.lcm_cmd_url, &p->lcm, &p->lcm_state,
                                      &p->lcm_cmd) != 0) {
        sim_arm_plant_destroy(p);
        return NULL;
    }
    /* Subscriptions live as long as the plant: never unsubscribe in a handler (liblcm
       1.3.1 crashes then). */
    if (!lcm_subscribe(p->lcm, p->ch_ctrl, on_ctrl, p) ||
        !lcm_subscribe(p->lcm_cmd, p->ch_cmd, on_cmd, p)) {
        sim_arm_plant_destroy(p);
        return NULL;
    }
    p->reset_wall = now(p);
    p->next_status_wall = p->reset_wall + STATUS_PERIOD;
    return p;
}

void sim_arm_plant_destroy(sim_arm_plant *p)
{
    if (!p)
        return;
    sim_lcm_bus_close(p->lcm, p->lcm_state, p->lcm_cmd);
    sim_arm_destroy(p->world);
    free(p);
}

lcm_t *sim_arm_plant_lcm(sim_arm_plant *p)
{
    return p->lcm;
}

lcm_t *sim_arm_plant_state_lcm(sim_arm_plant *p)
{
    return p->lcm_state;
}

lcm_t *sim_arm_plant_cmd_lcm(sim_arm_plant *p)
{
    return p->lcm_cmd;
}

int sim_arm_plant_spin(sim_arm_plant *p, double timeout_s)
{
    if (p->quit)
        return 0;
    double t = now(p);
    double wait = fmin(timeout_s, p->next_status_wall - t);
    if (p->have_world && !p->lockstep && !p->paused) {
        const double due = p->tick_base_wall +
                           (double)(current_tick(p) + 1) * SIM_ARM_CONTROL_PERIOD;
        wait = fmin(wait, due - t);
    }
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

int sim_arm_plant_run(sim_arm_plant *p, volatile sig_atomic_t *stop)
{
    int rc = 1;
    while (rc > 0 && !(stop && *stop))
        rc = sim_arm_plant_spin(p, 0.1);
    return rc < 0 ? rc : 0;
}

void sim_arm_plant_get_counters(const sim_arm_plant *p, sim_plant_counters *out)
{
    *out = p->counters;
}

const sim_arm *sim_arm_plant_world(const sim_arm_plant *p)
{
    return p->have_world ? p->world : NULL;
}

int32_t sim_arm_plant_epoch(const sim_arm_plant *p)
{
    return p->epoch;
}

int sim_arm_plant_paused(const sim_arm_plant *p)
{
    return p->paused;
}
