/* What the bridge fuzzers share (test/fuzz/fuzz_*.c): one bridge per process, of either
 * domain, with the compiled binding tables and action models (refinement runs in greedy and
 * refined chains, on 60 evaluations, no wall-clock deadline), and a publish sink that checks what comes out:
 * every message the bridge publishes decodes as its type, and a command that moves the robot
 * answers a state of the running chain's epoch with that state's tick. Any broken invariant
 * traps; ASan and UBSan do the rest. */
#ifndef FUZZ_COMMON_H
#define FUZZ_COMMON_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "sr/bridge.h"
#include "sr_bindings.h"
#include "sr_internal/lcm_msgs.h"
#include "sr_models.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static sr_bridge_t fz_bridge;
static sr_plan_registry_t fz_bindings;
static sr_model_registry_t fz_models;
static bool fz_ready;
/* The state being handled (tick, epoch), for the sink's check; -1: none. */
static int64_t fz_tick = -1;
static int32_t fz_epoch = -1;
static int64_t fz_n_cmd;

static void fz_check(int ok)
{
    if (!ok)
        __builtin_trap();
}

static srmsg_cmd_t fz_cmd;
static srmsg_arm_cmd_t fz_arm_cmd;
static srmsg_runtime_status_t fz_status;

static int fz_publish(void *ctx, const char *channel, const void *buf, size_t len)
{
    (void)ctx;
    const sr_bridge_t *b = &fz_bridge;
    fz_check(len <= SR_BRIDGE_TX_MAX);
    if (strcmp(channel, b->ch.cmd) == 0) {
        fz_n_cmd++;
        if (b->domain == SR_BRIDGE_ARM) {
            fz_check(srmsg_arm_cmd_t_decode(buf, 0, (int)len, &fz_arm_cmd) == (int)len);
            fz_check(isfinite(fz_arm_cmd.torque[0]) && isfinite(fz_arm_cmd.torque[1]));
            fz_check(fz_arm_cmd.tick == SRMSG_ARM_CMD_T_TICK_NONE ||
                     (fz_arm_cmd.tick == fz_tick && fz_arm_cmd.epoch == fz_epoch));
        } else {
            fz_check(srmsg_cmd_t_decode(buf, 0, (int)len, &fz_cmd) == (int)len);
            fz_check(isfinite(fz_cmd.v) && isfinite(fz_cmd.omega));
            const bool moving = fz_cmd.v != 0.0 || fz_cmd.omega != 0.0;
            if (fz_cmd.tick == SRMSG_CMD_T_TICK_NONE) {
                fz_check(!moving); /* the unsolicited stop */
            } else {
                /* An answer: to the state being handled, never to a dropped one. */
                fz_check(fz_tick >= 0 && fz_cmd.tick == fz_tick && fz_cmd.epoch == fz_epoch);
                /* Motion only from a chain of that epoch. */
                fz_check(!moving || fz_cmd.epoch == b->chain_epoch);
                fz_check(!moving || !(fz_cmd.flags & SRMSG_CMD_T_FLAG_STOP));
            }
        }
    } else if (strcmp(channel, b->ch.status) == 0) {
        fz_check(srmsg_runtime_status_t_decode(buf, 0, (int)len, &fz_status) == (int)len);
        fz_check(fz_status.n_malformed >= 0 && fz_status.n_state >= 0);
    }
    return 0;
}

/* A fresh bridge of `domain` (the first call also makes the tables). */
static void fz_init(int32_t domain)
{
    if (!fz_ready) {
        fz_check(sr_plan_registry_init(&fz_bindings, sr_bindings_all, SR_BINDINGS_COUNT) ==
                 SR_OK);
        fz_check(sr_model_registry_init(&fz_models, sr_models_roller, SR_MODELS_ROLLER_COUNT) == SR_OK);
        fz_ready = true;
    }
    fz_check(sr_bridge_init_domain(&fz_bridge, domain, "", fz_publish, NULL, NULL, 0) == SR_OK);
    fz_check(sr_bridge_set_bindings(&fz_bridge, &fz_bindings) == SR_OK);
    /* A small evaluation budget: the refiner's paths all run, and many inputs per second. */
    sr_refine_opts_t o;
    sr_refine_opts_default(&o);
    o.max_evals = 60;
    fz_check(sr_bridge_set_models(&fz_bridge, &fz_models, &o, NULL) == SR_OK);
    fz_tick = -1;
    fz_epoch = -1;
}

static uint8_t fz_buf[8192];

/* The n encoded bytes of a state of (tick, epoch) in fz_buf, handled at wall_us. */
__attribute__((unused)) static sr_status fz_handle_state(int n, int64_t tick, int32_t epoch,
                                                         int64_t wall_us)
{
    fz_check(n > 0);
    fz_tick = tick;
    fz_epoch = epoch;
    const sr_status st = sr_bridge_handle(&fz_bridge, fz_bridge.ch.state, fz_buf, (size_t)n,
                                          wall_us);
    fz_tick = -1;
    return st;
}

/* A soccer state, encoded into fz_buf and handled at wall_us; returns the status. */
__attribute__((unused)) static sr_status fz_send_state(const srmsg_state_t *m, int64_t wall_us)
{
    return fz_handle_state(srmsg_state_t_encode(fz_buf, 0, (int)sizeof fz_buf, m), m->tick,
                           m->epoch, wall_us);
}

__attribute__((unused)) static sr_status fz_send_arm_state(const srmsg_arm_state_t *m, int64_t wall_us)
{
    return fz_handle_state(srmsg_arm_state_t_encode(fz_buf, 0, (int)sizeof fz_buf, m), m->tick,
                           m->epoch, wall_us);
}

/* Raw bytes on a channel of the bridge; a state channel's answer is checked against the
 * bytes' own tick and epoch when they decode. */
static sr_status fz_handle_raw(const char *channel, const uint8_t *data, size_t size,
                               int64_t wall_us)
{
    fz_tick = -1;
    if (strcmp(channel, fz_bridge.ch.state) == 0) {
        if (fz_bridge.domain == SR_BRIDGE_ARM) {
            sr_bridge_arm_state_msg_t m;
            if (sr_bridge_decode_arm_state(data, size, &m) == SR_OK) {
                fz_tick = m.tick;
                fz_epoch = m.epoch;
            }
        } else {
            sr_bridge_state_msg_t m;
            if (sr_bridge_decode_state(data, size, &m) == SR_OK) {
                fz_tick = m.tick;
                fz_epoch = m.epoch;
            }
        }
    }
    /* A plan of the latest state's epoch is started on that state, which is answered
     * again from the new chain. */
    if (strcmp(channel, fz_bridge.ch.plan) == 0 && fz_bridge.have_state) {
        fz_tick = fz_bridge.last_state.tick;
        fz_epoch = fz_bridge.last_state.epoch;
    }
    const sr_status st = sr_bridge_handle(&fz_bridge, channel, data, size, wall_us);
    fz_tick = -1;
    return st;
}

#endif /* FUZZ_COMMON_H */
