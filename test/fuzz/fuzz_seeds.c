/* The seed corpora of the bridge fuzzers, written at build time (nothing binary is
 * committed): fuzz_seeds TARGET DIR writes valid inputs for TARGET (state, arm_state,
 * chain, arm_chain, bridge_seq, sim_ctrl, arm_ctrl), one per file. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_soccer_chain.h"
#include "sr_internal/lcm_msgs.h"
#include "srmsg_arm_ctrl_t.h"
#include "srmsg_sim_ctrl_t.h"

static uint8_t buf[1 << 14];
static int n_written;
static const char *dir;

static void write_seed(const void *data, int n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/seed-%03d", dir, n_written++);
    FILE *f = fopen(path, "wb");
    if (f == NULL || n < 0 || fwrite(data, 1, (size_t)n, f) != (size_t)n) {
        perror(path);
        exit(1);
    }
    fclose(f);
}

static srmsg_state_t state(int64_t k, int32_t e)
{
    return (srmsg_state_t){.utime = k * 10000, .tick = k, .epoch = e,
                           .domain = SRMSG_STATE_T_DOMAIN_SOCCER,
                           .robot = SRMSG_STATE_T_ROBOT_ROLLER, .robot_x = 0.5,
                           .robot_phi = 0.1, .ball_x = 2.0};
}

static srmsg_chain_t c;

static void reach_chain(int8_t mode)
{
    static const double wp[4][2] = {{-0.6, -0.3}, {-0.1, 0.2}, {0.4, 0.6}, {0.9, 0.3}};
    memset(&c, 0, sizeof c);
    c.seq = 2;
    c.epoch = 1;
    c.mode = mode;
    c.n_actions = 3;
    for (int k = 0; k < 3; ++k) {
        srmsg_action_t *ma = &c.actions[k];
        ma->type = SRMSG_ACTION_T_ACTION_REACH;
        ma->n_params = 8;
        for (int side = 0; side < 2; ++side)
            for (int i = 0; i < 4; ++i) {
                const int j = 4 * side + i;
                ma->param_id[j] = 10 * (k + side) + i + 1;
                ma->value[j] = i < 2 ? wp[k + side][i] : 0.0;
                ma->is_free[j] = (int8_t)(i >= 2 && ((side == 0 && k > 0) || (side == 1 && k < 2)));
                ma->lo[j] = 0.0;
                ma->hi[j] = 1.0;
            }
    }
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: fuzz_seeds TARGET DIR\n");
        return 2;
    }
    const char *t = argv[1];
    dir = argv[2];
    if (strcmp(t, "state") == 0) {
        for (int k = 0; k < 3; ++k) {
            srmsg_state_t m = state(k, 1 + k);
            m.ball_held = k == 2;
            write_seed(buf, srmsg_state_t_encode(buf, 0, sizeof buf, &m));
        }
    } else if (strcmp(t, "arm_state") == 0) {
        for (int k = 0; k < 3; ++k) {
            const srmsg_arm_state_t m = {.utime = k * 10000, .tick = k, .epoch = 1,
                                         .q = {0.1 * k, -0.2}, .tool = {0.6, 0.0, 0.0}};
            write_seed(buf, srmsg_arm_state_t_encode(buf, 0, sizeof buf, &m));
        }
    } else if (strcmp(t, "chain") == 0 || strcmp(t, "arm_chain") == 0) {
        for (int8_t mode = 0; mode < 3; ++mode) {
            fz_soccer_chain(&c, 1, 1, mode);
            write_seed(buf, srmsg_chain_t_encode(buf, 0, sizeof buf, &c));
            reach_chain(mode);
            write_seed(buf, srmsg_chain_t_encode(buf, 0, sizeof buf, &c));
        }
    } else if (strcmp(t, "bridge_seq") == 0) {
        for (int mode = 0; mode < 3; ++mode) {
            uint8_t r[1024];
            int n = 0;
            r[n++] = 2, r[n++] = 0, r[n++] = (uint8_t)mode; /* chain for epoch 1 */
            for (int k = 0; k < 60 && n + 12 < (int)sizeof r; ++k) {
                r[n++] = 0;             /* a state */
                r[n++] = k == 0 ? 0 : 1; /* tick + 1 */
                r[n++] = 0;             /* epoch 1 */
                r[n++] = 10;            /* utime + 10 ms */
                r[n++] = 0;             /* soccer */
                r[n++] = (uint8_t)(25 + k), r[n++] = 0, r[n++] = 4, r[n++] = 3;
                if (k % 10 == 9)
                    r[n++] = 5, r[n++] = 30; /* a poll after 30 ms: stale */
            }
            write_seed(r, n);
        }
    } else if (strcmp(t, "sim_ctrl") == 0) {
        for (int k = 0; k < 3; ++k) {
            const srmsg_sim_ctrl_t m = {
                .utime = 1, .seq = 1 + k, .op = SRMSG_SIM_CTRL_T_OP_RESET, .lockstep = k != 1,
                .seed = 7 + k, .max_ticks = 3000, .domain = SRMSG_STATE_T_DOMAIN_SOCCER,
                .robot_x = 0.0, .robot_y = 0.5 * k, .robot_phi = 0.3 * k, .robot_v = 0.1 * k,
                .ball_x = 3.0, .ball_y = 1.0, .sensor_noise = 0.01 * k, .actuation_delay = k,
                .wheel_slip = 0.0, .ball_rolling_friction = 0.0};
            write_seed(buf, srmsg_sim_ctrl_t_encode(buf, 0, sizeof buf, &m));
        }
        const srmsg_cmd_t cmd = {.utime = 5, .tick = 3, .epoch = 1, .v = 0.5, .omega = 0.1};
        write_seed(buf, srmsg_cmd_t_encode(buf, 0, sizeof buf, &cmd));
    } else if (strcmp(t, "arm_ctrl") == 0) {
        for (int k = 0; k < 3; ++k) {
            const srmsg_arm_ctrl_t m = {.utime = 1, .seq = 1 + k, .op = SRMSG_ARM_CTRL_T_OP_RESET,
                                        .lockstep = 1, .seed = 3, .max_ticks = 2000,
                                        .q = {0.2 * k, -0.1 * k}, .qdot = {0.0, 0.05 * k}};
            write_seed(buf, srmsg_arm_ctrl_t_encode(buf, 0, sizeof buf, &m));
        }
        const srmsg_arm_cmd_t cmd = {.utime = 5, .tick = 3, .epoch = 1, .torque = {0.1, -0.2}};
        write_seed(buf, srmsg_arm_cmd_t_encode(buf, 0, sizeof buf, &cmd));
    } else {
        fprintf(stderr, "fuzz_seeds: unknown target %s\n", t);
        return 2;
    }
    return 0;
}
