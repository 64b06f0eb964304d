/* The arm plant (see arm_plant.h and docs/simulator.md, "The arm"): the arm world and its
 * messages as a domain of the plant loop (plant_loop.c). Its safe stop is the servos' stop
 * and hold (sim_arm_step_stop): zero torque, the soccer plant's stop, would drop the tilt
 * link. */
#include "arm_plant.h"

#include <math.h>
#include <string.h>

#include "sim_reset.h"
#include "srmsg_arm_cmd_t.h"
#include "srmsg_arm_ctrl_t.h"
#include "srmsg_arm_state_t.h"

_Static_assert(SRMSG_ARM_CTRL_T_OP_RESET == SIM_PLANT_OP_RESET &&
                   SRMSG_ARM_CTRL_T_OP_PAUSE == SIM_PLANT_OP_PAUSE &&
                   SRMSG_ARM_CTRL_T_OP_QUIT == SIM_PLANT_OP_QUIT,
               "arm_ctrl_t's ops are the plant loop's");

typedef struct arm_cmd {
    int stop; /* the servos' stop instead of the torques */
    double torque[SIM_ARM_N_JOINTS];
} arm_cmd;

typedef struct arm_plant {
    sim_arm *world;
    srmsg_arm_ctrl_t ctrl; /* the control message last decoded */
    arm_cmd received;      /* the command last decoded */
    arm_cmd latest;        /* the command to apply */
    srmsg_arm_state_t sent; /* the state last published, as it went out (for a resend) */
} arm_plant;

static int64_t arm_tick(const void *ctx)
{
    const arm_plant *p = ctx;
    sim_arm_state s;
    sim_arm_get_state(p->world, &s);
    return s.tick;
}

static int arm_publish_state(void *ctx, lcm_t *lcm, const char *channel, int32_t epoch,
                             sim_plant_snapshot *world)
{
    arm_plant *p = ctx;
    sim_arm_state s;
    srmsg_arm_state_t msg;
    sim_arm_get_state(p->world, &s);
    memset(&msg, 0, sizeof msg);
    msg.utime = s.tick * (int64_t)SIM_ARM_CONTROL_PERIOD_US;
    msg.tick = s.tick;
    msg.epoch = epoch;
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        msg.q[i] = s.q[i];
        msg.qdot[i] = s.qdot[i];
        msg.torque[i] = s.torque[i];
    }
    for (int k = 0; k < 3; k++)
        msg.tool[k] = s.tool[k];
    memset(world, 0, sizeof *world);
    world->tick = msg.tick;
    for (int i = 0; i < SIM_ARM_N_JOINTS && i < 2; i++)
        world->q[i] = msg.q[i];
    p->sent = msg;
    return srmsg_arm_state_t_publish(lcm, channel, &msg);
}

static int arm_republish_state(void *ctx, lcm_t *lcm, const char *channel)
{
    const arm_plant *p = ctx;
    return srmsg_arm_state_t_publish(lcm, channel, &p->sent);
}

static void arm_step(void *ctx, int stop)
{
    arm_plant *p = ctx;
    /* Commands were validated finite; the world cannot refuse them. */
    if (stop || p->latest.stop)
        (void)sim_arm_step_stop(p->world);
    else
        (void)sim_arm_step(p->world, p->latest.torque);
}

/* ---- messages ---------------------------------------------------------------------------- */

static int arm_decode_ctrl(void *ctx, const void *data, uint32_t size, sim_plant_ctrl *out)
{
    arm_plant *p = ctx;
    srmsg_arm_ctrl_t *m = &p->ctrl;
    int n = srmsg_arm_ctrl_t_decode(data, 0, (int)size, m);
    if (n < 0)
        return -1;
    srmsg_arm_ctrl_t_decode_cleanup(m); /* fixed-size type: frees nothing */
    if ((uint32_t)n != size)
        return -1;
    out->op = m->op;
    out->seq = m->seq;
    out->lockstep = m->lockstep != 0;
    out->max_ticks = m->max_ticks;
    return 0;
}

static int arm_reset(void *ctx, const char **why)
{
    arm_plant *p = ctx;
    const srmsg_arm_ctrl_t *m = &p->ctrl;
    sim_arm_init in;
    memset(&in, 0, sizeof in);
    in.seed = (uint64_t)m->seed;
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        in.q[i] = m->q[i];
        in.qdot[i] = m->qdot[i];
    }
    int reason = SIM_RESET_OK;
    *why = NULL;
    if (m->max_ticks < 0) {
        *why = "max_ticks < 0";
        reason = SIM_RESET_BAD_MAX_TICKS;
    } else {
        reason = sim_arm_init_reason(sim_arm_get_params(p->world), &in, why);
    }
    if (reason != SIM_RESET_OK)
        return reason;
    if (sim_arm_reset(p->world, &in) != SIM_ARM_OK) {
        *why = "the world refused it";
        return SIM_RESET_WORLD_REFUSED;
    }
    /* Until the first command arrives the servos stop and hold (the arm brakes its initial
       speed): zero torque would drop the tilt link. */
    memset(&p->latest, 0, sizeof p->latest);
    p->latest.stop = 1;
    return 0;
}

static int arm_decode_cmd(void *ctx, const void *data, uint32_t size, sim_plant_cmd *out)
{
    arm_plant *p = ctx;
    srmsg_arm_cmd_t m;
    int n = srmsg_arm_cmd_t_decode(data, 0, (int)size, &m);
    if (n < 0)
        return -1;
    srmsg_arm_cmd_t_decode_cleanup(&m);
    if ((uint32_t)n != size || !isfinite(m.torque[0]) || !isfinite(m.torque[1]))
        return -1;
    out->tick = m.tick;
    out->epoch = m.epoch;
    out->stop =
        m.tick == SRMSG_ARM_CMD_T_TICK_NONE || (m.flags & SRMSG_ARM_CMD_T_FLAG_STOP) != 0;
    memset(&p->received, 0, sizeof p->received);
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
        p->received.torque[i] = m.torque[i];
    return 0;
}

static void arm_latch_cmd(void *ctx, int stop)
{
    arm_plant *p = ctx;
    if (stop) {
        memset(&p->latest, 0, sizeof p->latest);
        p->latest.stop = 1;
    } else {
        p->latest = p->received;
    }
}

/* ---- lifecycle --------------------------------------------------------------------------- */

static int arm_init(void *ctx, const sim_plant_config *cfg)
{
    (void)cfg;
    arm_plant *p = ctx;
    p->world = sim_arm_create(NULL);
    return p->world ? 0 : -1;
}

static void arm_destroy(void *ctx)
{
    arm_plant *p = ctx;
    sim_arm_destroy(p->world);
}

static const sim_plant_domain arm_domain = {
    .name = "sr_sim_arm",
    .channel_tag = "_ARM",
    .period = SIM_ARM_CONTROL_PERIOD,
    .period_us = SIM_ARM_CONTROL_PERIOD_US,
    .ctx_size = sizeof(arm_plant),
    .init = arm_init,
    .decode_ctrl = arm_decode_ctrl,
    .reset = arm_reset,
    .decode_cmd = arm_decode_cmd,
    .latch_cmd = arm_latch_cmd,
    .step = arm_step,
    .tick = arm_tick,
    .publish_state = arm_publish_state,
    .republish_state = arm_republish_state,
    .destroy = arm_destroy,
};

sim_plant *sim_arm_plant_create(const sim_plant_config *cfg)
{
    return sim_plant_create_domain(cfg, &arm_domain);
}

const sim_arm *sim_arm_plant_world(const sim_plant *plant)
{
    const arm_plant *p = sim_plant_domain_ctx(plant, &arm_domain);
    return p ? p->world : NULL;
}
