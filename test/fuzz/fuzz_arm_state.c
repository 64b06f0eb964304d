/* libFuzzer target: bytes from SR_STATE_ARM, as the arm runtime takes them
 * (sr_bridge_decode_arm_state, then an arm bridge): a dropped state is counted and never
 * answered, an accepted one answered once with finite torques. */
#include "fuzz_common.h"

static sr_bridge_arm_state_msg_t out;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const sr_status st = sr_bridge_decode_arm_state(data, size, &out);
    if (st == SR_OK)
        fz_check(out.tick >= 0 && isfinite(out.joints.q[0]) && isfinite(out.joints.q[1]) &&
                 isfinite(out.joints.qdot[0]) && isfinite(out.joints.qdot[1]));
    else
        fz_check(st == SR_E_DECODE || st == SR_E_NOT_FINITE || st == SR_E_TICK);
    fz_init(SR_BRIDGE_ARM);
    const int64_t cmds = fz_n_cmd, bad = fz_bridge.n_malformed;
    fz_check(fz_handle_raw(fz_bridge.ch.state, data, size, 1000) == st);
    fz_check(st == SR_OK ? fz_n_cmd == cmds + 1 && fz_bridge.n_malformed == bad
                         : fz_n_cmd == cmds && fz_bridge.n_malformed == bad + 1);
    return 0;
}
