/* The soccer plant (see plant.h and docs/simulator.md): the soccer world, its messages and
 * the plant-profile perturbations as a domain of the plant loop (plant_loop.c). Its safe
 * stop is zero speed: the robot brakes. */
#include "plant.h"

#include <math.h>
#include <string.h>

#include "sim_reset.h"
#include "sim_rng.h"
#include "srmsg_cmd_t.h"
#include "srmsg_sim_ctrl_t.h"
#include "srmsg_state_t.h"

_Static_assert(SRMSG_SIM_CTRL_T_OP_RESET == SIM_PLANT_OP_RESET &&
                   SRMSG_SIM_CTRL_T_OP_PAUSE == SIM_PLANT_OP_PAUSE &&
                   SRMSG_SIM_CTRL_T_OP_QUIT == SIM_PLANT_OP_QUIT,
               "sim_ctrl_t's ops are the plant loop's");

_Static_assert(SIM_ROBOT_ROLLER == SRMSG_STATE_T_ROBOT_ROLLER &&
                   SIM_ROBOT_GUIDE == SRMSG_STATE_T_ROBOT_GUIDE,
               "the world's robot ids are state_t's ROBOT_*");

typedef struct soccer_cmd {
    double v, omega;
} soccer_cmd;

typedef struct soccer_plant {
    sim_soccer *world;
    srmsg_sim_ctrl_t ctrl; /* the control message last decoded */
    soccer_cmd received;   /* the command last decoded */
    soccer_cmd latest;     /* the command to apply */
    srmsg_state_t sent;    /* the state last published, as it went out (for a resend) */

    double sensor_noise;
    sim_rng noise_rng;

    /* actuation delay: a FIFO of `delay` commands, prefilled with the initial speed */
    int delay;
    soccer_cmd fifo[SIM_PLANT_MAX_DELAY + 1];
    int fifo_head;
} soccer_plant;

static int64_t soccer_tick(const void *ctx)
{
    const soccer_plant *s = ctx;
    sim_soccer_state st;
    sim_soccer_get_state(s->world, &st);
    return st.tick;
}

static int soccer_publish_state(void *ctx, lcm_t *lcm, const char *channel, int32_t epoch,
                                sim_plant_snapshot *world)
{
    soccer_plant *p = ctx;
    sim_soccer_state s;
    srmsg_state_t msg;
    sim_soccer_get_state(p->world, &s);
    memset(&msg, 0, sizeof msg);
    msg.utime = s.tick * SIM_SOCCER_CONTROL_PERIOD_US;
    msg.tick = s.tick;
    msg.epoch = epoch;
    msg.domain = SRMSG_STATE_T_DOMAIN_SOCCER;
    msg.robot = (int8_t)sim_soccer_get_params(p->world)->robot;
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
    memset(world, 0, sizeof *world);
    world->tick = msg.tick;
    world->robot_x = msg.robot_x;
    world->robot_y = msg.robot_y;
    world->robot_phi = msg.robot_phi;
    world->robot_v = msg.robot_v;
    world->ball_x = msg.ball_x;
    world->ball_y = msg.ball_y;
    p->sent = msg;
    return srmsg_state_t_publish(lcm, channel, &msg);
}

static int soccer_republish_state(void *ctx, lcm_t *lcm, const char *channel)
{
    const soccer_plant *p = ctx;
    return srmsg_state_t_publish(lcm, channel, &p->sent);
}

/* ---- stepping ---------------------------------------------------------------------------- */

/* Pushes the command received now and returns the one to apply (delay ticks older). */
static soccer_cmd delay_line(soccer_plant *p, soccer_cmd in)
{
    if (p->delay == 0)
        return in;
    soccer_cmd out = p->fifo[p->fifo_head];
    p->fifo[p->fifo_head] = in;
    p->fifo_head = (p->fifo_head + 1) % p->delay;
    return out;
}

static void soccer_step(void *ctx, int stop)
{
    soccer_plant *p = ctx;
    const soccer_cmd zero = {0.0, 0.0}; /* the safe stop: brake like a real robot */
    soccer_cmd applied = delay_line(p, stop ? zero : p->latest);
    /* Commands were validated finite; the world cannot refuse them. */
    (void)sim_soccer_step(p->world, applied.v, applied.omega);
}

/* ---- messages ---------------------------------------------------------------------------- */

static int soccer_decode_ctrl(void *ctx, const void *data, uint32_t size, sim_plant_ctrl *out)
{
    soccer_plant *p = ctx;
    srmsg_sim_ctrl_t *m = &p->ctrl;
    int n = srmsg_sim_ctrl_t_decode(data, 0, (int)size, m);
    if (n < 0)
        return -1;
    srmsg_sim_ctrl_t_decode_cleanup(m); /* fixed-size type: frees nothing */
    if ((uint32_t)n != size)
        return -1;
    out->op = m->op;
    out->seq = m->seq;
    out->lockstep = m->lockstep != 0;
    out->max_ticks = m->max_ticks;
    return 0;
}

static int soccer_reset(void *ctx, const char **why)
{
    soccer_plant *p = ctx;
    const srmsg_sim_ctrl_t *m = &p->ctrl;
    const sim_soccer_params *params = sim_soccer_get_params(p->world);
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

    int reason = SIM_RESET_OK;
    *why = NULL;
    if (m->domain != SRMSG_STATE_T_DOMAIN_SOCCER) {
        *why = "domain is not DOMAIN_SOCCER";
        reason = SIM_RESET_BAD_DOMAIN;
    } else if (m->robot != params->robot) {
        *why = params->robot == SIM_ROBOT_GUIDE ? "robot is not ROBOT_GUIDE, the one simulated"
                                                : "robot is not ROBOT_ROLLER, the one simulated";
        reason = SIM_RESET_WRONG_ROBOT;
    } else if (m->max_ticks < 0) {
        *why = "max_ticks < 0";
        reason = SIM_RESET_BAD_MAX_TICKS;
    } else if (m->actuation_delay < 0 || m->actuation_delay > SIM_PLANT_MAX_DELAY) {
        *why = "actuation_delay outside [0, 100] ticks";
        reason = SIM_RESET_BAD_PROFILE;
    } else if (!isfinite(m->sensor_noise)) {
        *why = "sensor_noise is not finite";
        reason = SIM_RESET_NOT_FINITE;
    } else if (!(m->sensor_noise >= 0.0 && m->sensor_noise <= SIM_PLANT_MAX_SENSOR_NOISE)) {
        *why = "sensor_noise outside [0, 1]";
        reason = SIM_RESET_BAD_PROFILE;
    } else {
        reason = sim_soccer_init_reason(params, &in, why);
    }
    if (reason != SIM_RESET_OK)
        return reason;
    /* A ball placed in the pocket travels with the robot. */
    if (sim_soccer_pocket_contains(params, in.robot_x, in.robot_y, in.robot_phi, in.ball_x,
                                   in.ball_y)) {
        in.ball_vx = in.robot_v * cos(in.robot_phi);
        in.ball_vy = in.robot_v * sin(in.robot_phi);
    }
    if (sim_soccer_reset(p->world, &in) != SIM_OK) {
        *why = "the world refused it"; /* unreachable: the checks above passed */
        return SIM_RESET_WORLD_REFUSED;
    }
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
    return 0;
}

static int soccer_decode_cmd(void *ctx, const void *data, uint32_t size, sim_plant_cmd *out)
{
    soccer_plant *p = ctx;
    srmsg_cmd_t m;
    int n = srmsg_cmd_t_decode(data, 0, (int)size, &m);
    if (n < 0)
        return -1;
    srmsg_cmd_t_decode_cleanup(&m);
    if ((uint32_t)n != size || !isfinite(m.v) || !isfinite(m.omega))
        return -1;
    out->tick = m.tick;
    out->epoch = m.epoch;
    out->stop = m.tick == SRMSG_CMD_T_TICK_NONE || (m.flags & SRMSG_CMD_T_FLAG_STOP) != 0;
    p->received.v = m.v;
    p->received.omega = m.omega;
    return 0;
}

static void soccer_latch_cmd(void *ctx, int stop)
{
    soccer_plant *p = ctx;
    const soccer_cmd zero = {0.0, 0.0};
    p->latest = stop ? zero : p->received;
}

/* ---- lifecycle --------------------------------------------------------------------------- */

static int soccer_init(void *ctx, const sim_plant_config *cfg)
{
    soccer_plant *p = ctx;
    sim_soccer_params params;
    if (sim_soccer_params_for(cfg->robot ? cfg->robot : SIM_ROBOT_ROLLER, &params) != SIM_OK)
        return -1;
    p->world = sim_soccer_create(&params);
    return p->world ? 0 : -1;
}

static void soccer_destroy(void *ctx)
{
    soccer_plant *p = ctx;
    sim_soccer_destroy(p->world);
}

static const sim_plant_domain soccer_domain = {
    .name = "sr_sim",
    .channel_tag = "",
    .period = SIM_SOCCER_CONTROL_PERIOD,
    .period_us = SIM_SOCCER_CONTROL_PERIOD_US,
    .ctx_size = sizeof(soccer_plant),
    .init = soccer_init,
    .decode_ctrl = soccer_decode_ctrl,
    .reset = soccer_reset,
    .decode_cmd = soccer_decode_cmd,
    .latch_cmd = soccer_latch_cmd,
    .step = soccer_step,
    .tick = soccer_tick,
    .publish_state = soccer_publish_state,
    .republish_state = soccer_republish_state,
    .destroy = soccer_destroy,
};

sim_plant *sim_plant_create(const sim_plant_config *cfg)
{
    return sim_plant_create_domain(cfg, &soccer_domain);
}

const sim_soccer *sim_plant_world(const sim_plant *plant)
{
    const soccer_plant *p = sim_plant_domain_ctx(plant, &soccer_domain);
    return p ? p->world : NULL;
}
