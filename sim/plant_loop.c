/* The plant loop (see plant_loop.h and docs/simulator.md). */
#include "plant_loop.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcm_bus.h"
#include "sim_reset.h"
#include "srmsg_sim_status_t.h"

_Static_assert(SRMSG_SIM_STATUS_T_RESET_OK == SIM_RESET_OK &&
                   SRMSG_SIM_STATUS_T_RESET_NOT_FINITE == SIM_RESET_NOT_FINITE &&
                   SRMSG_SIM_STATUS_T_RESET_BAD_DOMAIN == SIM_RESET_BAD_DOMAIN &&
                   SRMSG_SIM_STATUS_T_RESET_BAD_MAX_TICKS == SIM_RESET_BAD_MAX_TICKS &&
                   SRMSG_SIM_STATUS_T_RESET_BAD_PROFILE == SIM_RESET_BAD_PROFILE &&
                   SRMSG_SIM_STATUS_T_RESET_ROBOT_OUT_OF_FIELD == SIM_RESET_ROBOT_OUT_OF_FIELD &&
                   SRMSG_SIM_STATUS_T_RESET_BALL_OUT_OF_FIELD == SIM_RESET_BALL_OUT_OF_FIELD &&
                   SRMSG_SIM_STATUS_T_RESET_BAD_POSE == SIM_RESET_BAD_POSE &&
                   SRMSG_SIM_STATUS_T_RESET_BAD_SPEED == SIM_RESET_BAD_SPEED &&
                   SRMSG_SIM_STATUS_T_RESET_OVERLAP == SIM_RESET_OVERLAP &&
                   SRMSG_SIM_STATUS_T_RESET_OUT_OF_STOPS == SIM_RESET_OUT_OF_STOPS &&
                   SRMSG_SIM_STATUS_T_RESET_WORLD_REFUSED == SIM_RESET_WORLD_REFUSED &&
                   SRMSG_SIM_STATUS_T_RESET_WRONG_ROBOT == SIM_RESET_WRONG_ROBOT,
               "sim_status_t's RESET_* are sim_reset.h's");

#define STATUS_PERIOD 1.0      /* [s] wall time between status messages */
#define MAX_CATCH_UP_TICKS 5   /* real time: ticks run in one spin when late */
#define CHANNEL_LEN (32 + SIM_PLANT_MAX_SUFFIX)

struct sim_plant {
    sim_plant_config cfg;
    const sim_plant_domain *domain;
    void *ctx;        /* the domain's state */
    lcm_t *lcm;       /* lcm_url: SR_SIM_CTRL in, SR_SIM_STATUS out */
    lcm_t *lcm_state; /* SR_STATE out: == lcm, or an instance that only publishes (no
                         receive socket: LCM opens it on the first subscribe) */
    lcm_t *lcm_cmd;   /* SR_CMD in: == lcm, or an instance of its own */
    char ch_ctrl[CHANNEL_LEN], ch_cmd[CHANNEL_LEN], ch_state[CHANNEL_LEN],
        ch_status[CHANNEL_LEN];

    int have_world;  /* a reset was accepted */
    int quit;

    /* episode */
    int32_t epoch;
    int lockstep;
    int paused;
    int64_t max_ticks;

    /* real time */
    double latest_wall;    /* when the latched command arrived */
    double tick_base_wall; /* wall time of tick 0 (moved when the plant fell behind) */

    double reset_wall;
    double next_status_wall;
    sim_plant_counters counters;

    /* the latest reset received: its seq (-1: none) and SIM_RESET_* */
    int32_t reset_seq;
    int32_t reset_status;

    /* what the states of the epoch's latest ticks reported, at tick % SIM_PLANT_HISTORY */
    sim_plant_snapshot history[SIM_PLANT_HISTORY];
    int64_t latest_tick; /* -1: no state of this epoch published */

    /* lock-step: the current tick's state and its answer (SIM_PLANT_RESEND_*, _STALL_S) */
    double state_first_wall; /* the current tick's state first went out */
    double state_sent_wall;  /* ... and last went out (first or resent) */
    double answer_wall;      /* the latest sign of the runtime for this tick: its state's
                                first publish, or a stop that answered it */
    int state_resent;        /* the state went out again: its answer is no round-trip sample */
    int resends_unanswered;  /* resends since answer_wall */
    int held;                /* a stop answered the tick (await-plan: the planner plans) */
    double round_trip;       /* smoothed state-to-command time [s], 0: no sample yet */
    double resend_after;     /* the resend period: 2 round trips, doubled at each resend
                                until the next clean sample (Karn), within the bounds */
    int64_t stalled_tick;    /* the current tick while reported stalled, -1: none */
    int64_t report_tick; /* the tick the status reports (an OP_PAUSE's); -1: the latest */
};

static double now(const sim_plant *p)
{
    return p->cfg.clock(p->cfg.clock_ctx);
}

static int64_t current_tick(const sim_plant *p)
{
    return p->domain->tick(p->ctx);
}

static void log_line(const sim_plant *p, const char *what, const char *detail)
{
    if (!p->cfg.quiet)
        fprintf(stderr, "%s: %s%s%s\n", p->domain->name, what, detail ? ": " : "",
                detail ? detail : "");
}

/* ---- publishing ------------------------------------------------------------------------ */

static void publish_status(sim_plant *p);

static void publish_state(sim_plant *p)
{
    sim_plant_snapshot w;
    memset(&w, 0, sizeof w);
    w.tick = -1;
    if (p->domain->publish_state(p->ctx, p->lcm_state, p->ch_state, p->epoch, &w) == 0)
        p->counters.n_state++;
    /* Remembered even if the publish failed: the status reports the world, not the packet. */
    if (w.tick >= 0) {
        p->history[w.tick % SIM_PLANT_HISTORY] = w;
        p->latest_tick = w.tick;
    }
    p->state_first_wall = p->state_sent_wall = p->answer_wall = now(p);
    if (p->stalled_tick >= 0) {
        p->stalled_tick = -1; /* the answer came after all: said at once */
        publish_status(p);
    }
    p->state_resent = 0;
    p->resends_unanswered = 0;
    p->held = 0;
}

/* Lock-step: when a late state goes out again; a held tick is only asked about now and
 * then. The period backs off at each resend and stays backed off until a tick is answered
 * without one: a link slower than the period would otherwise carry every state twice or
 * more, and a loaded relay or runtime fall further behind (congestion collapse). */
static double resend_period(const sim_plant *p)
{
    return p->held ? SIM_PLANT_RESEND_MAX_S : p->resend_after;
}

static double bounded_period(double s)
{
    return fmin(SIM_PLANT_RESEND_MAX_S, fmax(SIM_PLANT_RESEND_MIN_S, s));
}

static int awaits_command(const sim_plant *p)
{
    return p->have_world && p->lockstep && !p->paused && p->latest_tick >= 0;
}

/* The world the status reports: report_tick's while remembered, else the latest. */
static const sim_plant_snapshot *reported_world(const sim_plant *p)
{
    if (!p->have_world || p->latest_tick < 0)
        return NULL;
    int64_t t = p->report_tick;
    if (t >= 0 && t <= p->latest_tick && p->history[t % SIM_PLANT_HISTORY].tick == t)
        return &p->history[t % SIM_PLANT_HISTORY];
    return &p->history[p->latest_tick % SIM_PLANT_HISTORY];
}

static void publish_status(sim_plant *p)
{
    srmsg_sim_status_t msg;
    memset(&msg, 0, sizeof msg);
    const int64_t tick = p->have_world ? current_tick(p) : 0;
    const double wall = now(p) - p->reset_wall;
    msg.utime = tick * p->domain->period_us;
    msg.epoch = p->epoch;
    msg.tick = tick;
    msg.lockstep = (int8_t)(p->lockstep != 0);
    msg.paused = (int8_t)(p->paused || !p->have_world);
    msg.n_cmd = p->counters.n_cmd;
    msg.n_cmd_ignored = p->counters.n_cmd_ignored;
    msg.n_malformed = p->counters.n_malformed;
    msg.realtime_factor =
        (p->have_world && wall > 0.0) ? (double)tick * p->domain->period / wall : 0.0;
    const sim_plant_snapshot *w = reported_world(p);
    msg.final_tick = w ? w->tick : -1;
    if (w) {
        msg.robot_x = w->robot_x;
        msg.robot_y = w->robot_y;
        msg.robot_phi = w->robot_phi;
        msg.robot_v = w->robot_v;
        msg.ball_x = w->ball_x;
        msg.ball_y = w->ball_y;
        msg.q[0] = w->q[0];
        msg.q[1] = w->q[1];
    }
    msg.reset_seq = p->reset_seq;
    msg.reset_status = p->reset_status;
    msg.n_state = p->counters.n_state;
    msg.n_state_resent = p->counters.n_state_resent;
    msg.n_stall = p->counters.n_stall;
    msg.stalled_tick = p->stalled_tick;
    msg.round_trip = p->round_trip;
    srmsg_sim_status_t_publish(p->lcm, p->ch_status, &msg);
}

/* ---- stepping ---------------------------------------------------------------------------- */

static void pause_plant(sim_plant *p, const char *why)
{
    if (p->paused)
        return;
    p->paused = 1;
    log_line(p, "paused", why);
    publish_status(p);
}

static void advance(sim_plant *p, int stop)
{
    p->domain->step(p->ctx, stop);
    publish_state(p);
    if (p->max_ticks > 0 && current_tick(p) >= p->max_ticks)
        pause_plant(p, "max_ticks reached");
}

static void run_realtime_ticks(sim_plant *p)
{
    if (!p->have_world || p->lockstep || p->paused)
        return;
    const double dt = p->domain->period;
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
        /* watchdog: no fresh command, the domain's safe stop (like a real robot's) */
        advance(p, t - p->latest_wall > SIM_PLANT_WATCHDOG_PERIODS * dt);
    }
}

/* Lock-step: the state of a tick whose command is late goes out again; a tick with no
 * answer for SIM_PLANT_STALL_S is reported at once (stalled_tick), checked as each resend
 * falls due. */
static void resend_due(sim_plant *p)
{
    if (!awaits_command(p))
        return;
    const double t = now(p);
    if (p->stalled_tick < 0 && t - p->answer_wall >= SIM_PLANT_STALL_S &&
        p->resends_unanswered >= SIM_PLANT_STALL_RESENDS) {
        /* Reported at once; whoever drives the episode judges (a runtime that is only late
         * still answers, and the stall ends). The resends go on. */
        p->stalled_tick = current_tick(p);
        p->counters.n_stall++;
        log_line(p, "stalled", "no command for the current tick");
        publish_status(p);
    }
    if (t - p->state_sent_wall < resend_period(p))
        return;
    if (p->domain->republish_state(p->ctx, p->lcm_state, p->ch_state) == 0)
        p->counters.n_state_resent++;
    p->state_sent_wall = t;
    p->state_resent = 1;
    p->resends_unanswered++;
    p->resend_after = bounded_period(2.0 * p->resend_after);
}

/* When resend_due has something to do next [s of the clock]. */
static double resend_deadline(const sim_plant *p)
{
    if (!awaits_command(p))
        return INFINITY;
    return p->state_sent_wall + resend_period(p);
}

/* ---- handlers ---------------------------------------------------------------------------- */

static void reset_plant(sim_plant *p, const sim_plant_ctrl *c)
{
    const char *why = NULL;
    const int reason = p->domain->reset(p->ctx, &why);
    p->reset_seq = c->seq;
    p->reset_status = reason;
    if (reason != SIM_RESET_OK) {
        /* The previous world (if any) stays as it was; the refusal goes out at once. */
        p->counters.n_malformed++;
        if (why)
            log_line(p, "reset ignored", why);
        publish_status(p);
        return;
    }
    for (int i = 0; i < SIM_PLANT_HISTORY; i++)
        p->history[i].tick = -1;
    p->latest_tick = -1;
    p->report_tick = -1;
    p->stalled_tick = -1;
    p->have_world = 1;
    p->epoch = c->seq;
    p->lockstep = c->lockstep;
    p->paused = 0;
    p->max_ticks = c->max_ticks;
    p->reset_wall = now(p);
    p->latest_wall = p->reset_wall;
    p->tick_base_wall = p->reset_wall;
    p->counters.n_reset++;
    publish_state(p); /* tick 0 of the new epoch */
}

static void on_ctrl(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    sim_plant *p = user;
    sim_plant_ctrl c;
    (void)channel;
    if (p->domain->decode_ctrl(p->ctx, rbuf->data, rbuf->data_size, &c) != 0) {
        p->counters.n_malformed++;
        return;
    }
    switch (c.op) {
    case SIM_PLANT_OP_RESET:
        reset_plant(p, &c);
        break;
    case SIM_PLANT_OP_PAUSE:
        /* Its max_ticks, if >= 0, names the tick whose world the status reports (the chain's
           end tick). A pause while paused publishes the status again (the session's retry). */
        if (p->have_world) {
            p->report_tick = c.max_ticks >= 0 ? c.max_ticks : -1;
            if (p->paused)
                publish_status(p);
            else
                pause_plant(p, "OP_PAUSE");
        }
        break;
    case SIM_PLANT_OP_QUIT:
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
    sim_plant_cmd c;
    (void)channel;
    if (p->domain->decode_cmd(p->ctx, rbuf->data, rbuf->data_size, &c) != 0) {
        p->counters.n_malformed++;
        return;
    }
    if (!p->have_world || p->paused) {
        p->counters.n_cmd_ignored++;
        return;
    }
    if (p->lockstep) {
        if (c.epoch != p->epoch || c.tick != current_tick(p)) {
            p->counters.n_cmd_ignored++;
            return;
        }
        if (c.stop) {
            /* The runtime holds this tick (it waits for a plan): alive, but no step. */
            p->counters.n_cmd_ignored++;
            p->held = 1;
            p->answer_wall = now(p);
            p->resends_unanswered = 0;
            if (p->stalled_tick >= 0) {
                p->stalled_tick = -1;
                publish_status(p);
            }
            return;
        }
        if (!p->state_resent) {
            /* A round trip sample (Karn: never one of a resent state, it is ambiguous). */
            const double rtt = now(p) - p->state_first_wall;
            p->round_trip = p->round_trip > 0.0 ? 0.875 * p->round_trip + 0.125 * rtt : rtt;
            p->resend_after = bounded_period(2.0 * p->round_trip);
        }
        p->counters.n_cmd++;
        p->domain->latch_cmd(p->ctx, 0);
        advance(p, 0);
        return;
    }
    /* Real time: the latest command of this epoch, or a stop from anyone, is applied. */
    if (!c.stop && c.epoch != p->epoch) {
        p->counters.n_cmd_ignored++;
        return;
    }
    p->counters.n_cmd++;
    p->domain->latch_cmd(p->ctx, c.stop);
    p->latest_wall = now(p);
}

/* ---- lifecycle --------------------------------------------------------------------------- */

sim_plant *sim_plant_create_domain(const sim_plant_config *cfg, const sim_plant_domain *domain)
{
    const char *suffix = cfg && cfg->suffix ? cfg->suffix : "";
    if (strlen(suffix) > SIM_PLANT_MAX_SUFFIX)
        return NULL;
    sim_plant *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->domain = domain;
    p->ctx = calloc(1, domain->ctx_size);
    if (!p->ctx || domain->init(p->ctx, cfg) != 0) {
        sim_plant_destroy(p);
        return NULL;
    }
    if (cfg)
        p->cfg = *cfg;
    if (!p->cfg.clock)
        p->cfg.clock = sim_monotonic_now;
    const char *tag = domain->channel_tag;
    snprintf(p->ch_ctrl, sizeof p->ch_ctrl, "SR_SIM_CTRL%s%s", tag, suffix);
    snprintf(p->ch_cmd, sizeof p->ch_cmd, "SR_CMD%s%s", tag, suffix);
    snprintf(p->ch_state, sizeof p->ch_state, "SR_STATE%s%s", tag, suffix);
    snprintf(p->ch_status, sizeof p->ch_status, "SR_SIM_STATUS%s%s", tag, suffix);
    if (sim_lcm_bus_open(p->cfg.lcm_url, p->cfg.lcm_state_url, p->cfg.lcm_cmd_url, &p->lcm,
                         &p->lcm_state, &p->lcm_cmd) != 0) {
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
    p->reset_seq = -1;
    p->reset_status = SIM_RESET_OK;
    p->latest_tick = -1;
    p->report_tick = -1;
    p->stalled_tick = -1;
    p->resend_after = SIM_PLANT_RESEND_MIN_S;
    return p;
}

void sim_plant_destroy(sim_plant *p)
{
    if (!p)
        return;
    sim_lcm_bus_close(p->lcm, p->lcm_state, p->lcm_cmd);
    if (p->ctx)
        p->domain->destroy(p->ctx);
    free(p->ctx);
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
        const double due =
            p->tick_base_wall + (double)(current_tick(p) + 1) * p->domain->period;
        wait = fmin(wait, due - t);
    }
    wait = fmin(wait, resend_deadline(p) - t);
    /* the control instance and, when it is another one, the command instance */
    if (sim_lcm_bus_wait(p->lcm, p->lcm_cmd, wait) != 0)
        return -1;

    run_realtime_ticks(p);
    resend_due(p);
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

int32_t sim_plant_epoch(const sim_plant *p)
{
    return p->epoch;
}

int sim_plant_paused(const sim_plant *p)
{
    return p->paused;
}

const void *sim_plant_domain_ctx(const sim_plant *p, const sim_plant_domain *domain)
{
    return p->have_world && p->domain == domain ? p->ctx : NULL;
}
