/* libFuzzer target: bytes from SR_STATE, as the soccer runtime takes them. Decoded by
 * sr_bridge_decode_state (a state that decodes has a soccer domain, a tick >= 0 and finite
 * fields), then handled by a bridge of the roller robot whose chain (approachBall,
 * dribbleBall) waits for epoch 1: a dropped state (of another robot too: SR_E_ROBOT) is
 * counted and never answered, an accepted one answered once. */
#include "fuzz_common.h"

static sr_bridge_state_msg_t out;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const sr_status st = sr_bridge_decode_state(data, size, &out);
    if (st == SR_OK) {
        fz_check(out.tick >= 0);
        const double f[] = {out.state.x, out.state.y, out.state.phi, out.state.v,
                            out.state.omega, out.state.ball_x, out.state.ball_y};
        for (size_t i = 0; i < sizeof f / sizeof f[0]; ++i)
            fz_check(isfinite(f[i]));
    } else {
        fz_check(st == SR_E_DECODE || st == SR_E_NOT_FINITE || st == SR_E_DOMAIN ||
                 st == SR_E_TICK);
    }
    fz_init(SR_BRIDGE_SOCCER);
    const int64_t cmds = fz_n_cmd, bad = fz_bridge.n_malformed;
    const sr_status hs = fz_handle_raw(fz_bridge.ch.state, data, size, 1000);
    const sr_status expect =
        st == SR_OK && out.robot != fz_bridge.cfg.soccer_robot ? SR_E_ROBOT : st;
    fz_check(hs == expect);
    fz_check(hs == SR_E_ROBOT ? fz_bridge.last_status == SR_E_ROBOT : 1);
    fz_check(hs == SR_OK ? fz_n_cmd == cmds + 1 && fz_bridge.n_malformed == bad
                         : fz_n_cmd == cmds && fz_bridge.n_malformed == bad + 1);
    return 0;
}
