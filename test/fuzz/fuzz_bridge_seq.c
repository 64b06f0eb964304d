/* libFuzzer target: SEQUENCES of messages to the soccer bridge (sr_bridge_handle,
 * sr_bridge_poll), made from the input a record at a time:
 *   op 0  a state_t built from 8 bytes: tick step (may go back or below 0), epoch (of 4),
 *         utime step (may go back), domain (mostly soccer), pose and ball nudges
 *   op 1  raw bytes (length byte, then as many) on SR_STATE
 *   op 2  a valid chain (approachBall, dribbleBall) for an epoch and mode from 2 bytes
 *   op 3  raw bytes on SR_CHAIN
 *   op 4  raw bytes on SR_PLAN
 *   op 5  a poll, the wall clock advanced by a byte's worth of milliseconds
 * Checked besides fz_publish's invariants: within one epoch the plant clock never goes back,
 * the counters only grow, and a state that is dropped gets no answer. */
#include "fuzz_common.h"
#include "fuzz_soccer_chain.h"

static srmsg_chain_t chain_msg;

static int encode_chain(int32_t seq, int32_t epoch, int8_t mode)
{
    fz_soccer_chain(&chain_msg, seq, epoch, mode);
    return srmsg_chain_t_encode(fz_buf, 0, (int)sizeof fz_buf, &chain_msg);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_init(SR_BRIDGE_SOCCER);
    sr_bridge_t *b = &fz_bridge;
    int64_t wall = 0, tick = 0, utime = 0;
    size_t i = 0;
    int steps = 0;
    while (i < size && steps++ < 256) {
        const uint8_t op = data[i++] % 6;
        const int64_t n_state = b->n_state, n_bad = b->n_malformed, cmds = fz_n_cmd;
        const bool had_clock = b->have_clock;
        const int32_t clock_epoch = b->clock_epoch;
        const int64_t clock_before = b->plant_time.now_us;
        wall += 1000;
        if (op == 0) {
            if (size - i < 8)
                break;
            const uint8_t *r = &data[i];
            i += 8;
            tick += (int8_t)r[0];
            utime += (int64_t)(int8_t)r[2] * 1000;
            srmsg_state_t m = {
                .utime = utime, .tick = tick, .epoch = 1 + (r[1] & 3),
                .domain = (int8_t)((r[3] & 7) == 7 ? r[3] >> 3 : SRMSG_STATE_T_DOMAIN_SOCCER),
                .robot = (int8_t)((r[2] & 15) == 15 ? r[2] >> 4 : SRMSG_STATE_T_ROBOT_ROLLER),
                .robot_x = (int8_t)r[4] * 0.02, .robot_y = (int8_t)r[5] * 0.02,
                .robot_phi = (int8_t)r[6] * 0.025, .robot_v = (r[7] & 15) * 0.1,
                .ball_x = 2.0 + (int8_t)r[7] * 0.01, .ball_y = 0.0,
                .ball_held = (r[3] & 8) != 0,
            };
            const sr_status st = fz_send_state(&m, wall);
            if (SR_FAILED(st)) {
                fz_check(fz_n_cmd == cmds && b->n_malformed == n_bad + 1 &&
                         b->n_state == n_state);
            } else {
                fz_check(fz_n_cmd >= cmds + 1 && b->n_malformed == n_bad);
            }
        } else if (op == 1 || op == 3 || op == 4) {
            if (i >= size)
                break;
            size_t len = data[i++];
            if (len > size - i)
                len = size - i;
            const char *ch = op == 1 ? b->ch.state : op == 3 ? b->ch.chain : b->ch.plan;
            const sr_status st = fz_handle_raw(ch, &data[i], len, wall);
            i += len;
            if (op == 1 && SR_FAILED(st))
                fz_check(fz_n_cmd == cmds && b->n_state == n_state);
        } else if (op == 2) {
            if (size - i < 2)
                break;
            const int32_t epoch = 1 + (data[i] & 3);
            const int8_t mode = (int8_t)(data[i + 1] % 3);
            i += 2;
            const int n = encode_chain((int32_t)steps, epoch, mode);
            fz_check(n > 0);
            fz_check(sr_bridge_handle(b, b->ch.chain, fz_buf, (size_t)n, wall) == SR_OK);
            fz_check(b->state == SRMSG_RUNTIME_STATUS_T_STATE_READY);
        } else {
            if (i >= size)
                break;
            wall += (int64_t)data[i++] * 1000;
            fz_check(sr_bridge_poll(b, wall) == SR_OK);
        }
        /* The plant clock never goes back within an epoch. */
        if (had_clock && b->clock_epoch == clock_epoch)
            fz_check(b->plant_time.now_us >= clock_before);
        fz_check(b->n_state >= n_state && b->n_malformed >= n_bad);
    }
    return 0;
}
