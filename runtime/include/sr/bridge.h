/* sr/bridge.h: the runtime on LCM (docs/protocol.md). The only module that knows LCM.
 *
 * The protocol logic is transport-free: messages come in through sr_bridge_handle() with
 * the wall time, go out through a publish callback, and sr_bridge_poll() does the
 * periodic work (stale inputs, 1 Hz status). sr_runtime (main.c) wires it to an lcm_t;
 * tests drive it directly. This header does not include LCM's. */
#ifndef SR_BRIDGE_H
#define SR_BRIDGE_H

#include <stddef.h>
#include <stdint.h>

#include "sr/sr.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SR_BRIDGE_CHANNEL_MAX 64   /* longest channel name, suffix and NUL included */
#define SR_BRIDGE_TX_MAX 512       /* largest encoded message the bridge publishes */

/* Returns 0 on success, like lcm_publish. */
typedef int (*sr_bridge_publish_fn)(void *ctx, const char *channel, const void *buf,
                                    size_t len);

/* A decoded state_t. */
typedef struct {
    int64_t utime, tick;
    int32_t epoch;
    sr_actions_state_t state;
} sr_bridge_state_msg_t;

/* A decoded chain_t, validated and filled. */
typedef struct {
    int32_t seq, epoch;
    int8_t mode;
    sr_chain_t chain;
} sr_bridge_chain_msg_t;

typedef struct {
    char state[SR_BRIDGE_CHANNEL_MAX], cmd[SR_BRIDGE_CHANNEL_MAX],
        chain[SR_BRIDGE_CHANNEL_MAX], exec[SR_BRIDGE_CHANNEL_MAX],
        status[SR_BRIDGE_CHANNEL_MAX], refine[SR_BRIDGE_CHANNEL_MAX];
} sr_bridge_channels_t;

/* Caller-owned (about 39 kB, the executor's refiner workspace included: make it static). Fields read-only for the application. */
typedef struct {
    sr_bridge_channels_t ch;
    sr_bridge_publish_fn publish;
    void *publish_ctx;
    sr_log_t log;

    sr_config_t cfg;
    sr_clock_manual_t plant_time;  /* set to each state's utime */
    sr_clock_t clock;
    sr_exec_t exec;
    sr_bridge_chain_msg_t rx_chain;

    int8_t state;                  /* runtime_status_t.STATE_* */
    int32_t chain_seq, chain_epoch;
    int32_t action_index;
    int64_t last_tick;
    int32_t last_status;
    int64_t n_state, n_chain, n_malformed, n_stale, n_publish_failed;
    int64_t n_malformed_reported; /* n_malformed in the last status published */

    int64_t wall_last_state_us, wall_last_status_us, wall_last_stop_us;
    uint8_t tx[SR_BRIDGE_TX_MAX];
} sr_bridge_t;

/* suffix (may be NULL) is appended to every channel name; SR_E_CAPACITY if too long. */
/* Publishes nothing: the first status goes out at the first sr_bridge_poll. */
sr_status sr_bridge_init(sr_bridge_t *bridge, const char *suffix, sr_bridge_publish_fn publish,
                         void *publish_ctx, const sr_log_t *log, int64_t wall_us);

/* One received message. Unknown channels are ignored; anything that fails to decode is
 * counted in n_malformed and dropped. Returns the decode/validation status. */
sr_status sr_bridge_handle(sr_bridge_t *bridge, const char *channel, const void *buf,
                           size_t len, int64_t wall_us);

/* Periodic work; call at least once per control period. */
sr_status sr_bridge_poll(sr_bridge_t *bridge, int64_t wall_us);

/* The decoders, socket-free. State: SR_E_DECODE, or SR_E_NOT_FINITE for NaN/inf.
 * Chain: SR_E_DECODE, or the status of sr_chain_validate / sr_chain_fill. */
sr_status sr_bridge_decode_state(const void *buf, size_t len, sr_bridge_state_msg_t *out);
sr_status sr_bridge_decode_chain(const void *buf, size_t len, sr_bridge_chain_msg_t *out);

#ifdef __cplusplus
}
#endif
#endif /* SR_BRIDGE_H */
