/* libFuzzer target: bytes from SR_CHAIN (SR_CHAIN_ARM with -DFUZZ_ARM: the same chain_t on
 * the arm executor). Decoded by sr_bridge_decode_chain; handled by a fresh bridge; a chain
 * that loads is then run for up to FUZZ_CHAIN_TICKS states of its epoch from a fixed robot
 * (or arm) state, so validation, filling, refinement and the first controller steps all see
 * the input. */
#include "fuzz_common.h"

#define FUZZ_CHAIN_TICKS 20

static sr_bridge_chain_msg_t out;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
#ifdef FUZZ_ARM
    const int32_t domain = SR_BRIDGE_ARM;
#else
    const int32_t domain = SR_BRIDGE_SOCCER;
#endif
    const sr_status st = sr_bridge_decode_chain(data, size, &out);
    if (st == SR_OK)
        fz_check(out.chain.valid && out.chain.filled && out.chain.n_actions >= 0 &&
                 out.chain.n_actions <= SR_MAX_ACTIONS);
    fz_init(domain);
    const sr_status hs = fz_handle_raw(fz_bridge.ch.chain, data, size, 0);
    if (st != SR_OK) {
        fz_check(hs == st && fz_bridge.n_malformed == 1 && fz_bridge.n_chain == 0);
        return 0;
    }
    /* A valid chain of the other domain is refused by the executor (SR_E_ACTION_TYPE). */
    if (hs != SR_OK) {
        fz_check(hs == SR_E_ACTION_TYPE && fz_bridge.n_chain == 0);
        return 0;
    }
    fz_check(fz_bridge.state == SRMSG_RUNTIME_STATUS_T_STATE_READY);
    const int32_t epoch = out.epoch;
    for (int64_t k = 0; k < FUZZ_CHAIN_TICKS; ++k) {
        const int64_t cmds = fz_n_cmd;
#ifdef FUZZ_ARM
        const srmsg_arm_state_t m = {.utime = k * 10000, .tick = k, .epoch = epoch,
                                     .q = {0.2, -0.1}, .tool = {0.6, 0.0, 0.0}};
        fz_check(fz_send_arm_state(&m, k * 10000) == SR_OK);
#else
        const srmsg_state_t m = {.utime = k * 10000, .tick = k, .epoch = epoch,
                                 .domain = SRMSG_STATE_T_DOMAIN_SOCCER,
                                 .robot = SRMSG_STATE_T_ROBOT_ROLLER, .robot_x = 0.5,
                                 .robot_y = -0.25, .robot_phi = 0.3, .robot_v = 0.4,
                                 .ball_x = 2.0, .ball_y = 0.5};
        fz_check(fz_send_state(&m, k * 10000) == SR_OK);
#endif
        fz_check(fz_n_cmd == cmds + 1); /* one answer per state */
        fz_check(sr_bridge_poll(&fz_bridge, k * 10000 + 5000) == SR_OK);
    }
    return 0;
}
