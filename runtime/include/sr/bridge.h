/* sr/bridge.h: the runtime on LCM (docs/protocol.md). The only module that knows LCM.
 *
 * The protocol logic is transport-free: messages come in through sr_bridge_handle() with
 * the wall time, go out through a publish callback, and sr_bridge_poll() does the
 * periodic work (stale inputs, 1 Hz status). sr_runtime (main.c) wires it to an lcm_t;
 * tests drive it directly. This header does not include LCM's.
 *
 * One bridge serves one domain (sr_runtime --domain): the soccer robot (state_t and cmd_t
 * on SR_STATE and SR_CMD, sr_exec, plans) or the arm (arm_state_t and arm_cmd_t on
 * SR_STATE_ARM and SR_CMD_ARM, sr_arm_exec; every channel named with the "_ARM" infix
 * before the suffix). The protocol is the same; where the soccer bridge commands zero, the
 * arm's holds (sr/arm_exec.h). Plans are soccer's only: the arm bridge ignores SR_PLAN_ARM. */
#ifndef SR_BRIDGE_H
#define SR_BRIDGE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "sr/sr.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SR_BRIDGE_CHANNEL_MAX 64   /* longest channel name, suffix and NUL included */
#define SR_BRIDGE_TX_MAX 2048      /* largest encoded message the bridge publishes: a
                                      chain_report_t of 8 actions (test_bridge checks it) */
#define SR_BRIDGE_CMD_MAX 64       /* largest encoded command: an arm_cmd_t (test_bridge
                                      checks it) */
/* Await-plan mode: plan requests at most this often while no chain runs (wall time). */
#define SR_BRIDGE_PLAN_REQUEST_US 500000

/* Returns 0 on success, like lcm_publish. */
typedef int (*sr_bridge_publish_fn)(void *ctx, const char *channel, const void *buf,
                                    size_t len);

typedef enum { SR_BRIDGE_SOCCER = 0, SR_BRIDGE_ARM = 1 } sr_bridge_domain;

/* A decoded state_t. */
typedef struct {
    int64_t utime, tick;
    int32_t epoch;
    int32_t robot;          /* state_t.robot: sr_robot_id */
    sr_actions_state_t state;
} sr_bridge_state_msg_t;

/* A decoded arm_state_t (the joints the arm executor reads). */
typedef struct {
    int64_t utime, tick;
    int32_t epoch;
    sr_arm_exec_joints_t joints;
} sr_bridge_arm_state_msg_t;

/* A decoded chain_t, validated and filled (also the scratch a plan is instantiated in). */
typedef struct {
    int32_t seq, epoch;
    int8_t mode;
    sr_chain_t chain;
} sr_bridge_chain_msg_t;

typedef struct {
    char state[SR_BRIDGE_CHANNEL_MAX], cmd[SR_BRIDGE_CHANNEL_MAX],
        chain[SR_BRIDGE_CHANNEL_MAX], exec[SR_BRIDGE_CHANNEL_MAX],
        status[SR_BRIDGE_CHANNEL_MAX], refine[SR_BRIDGE_CHANNEL_MAX],
        plan[SR_BRIDGE_CHANNEL_MAX], plan_request[SR_BRIDGE_CHANNEL_MAX],
        chain_report[SR_BRIDGE_CHANNEL_MAX];
} sr_bridge_channels_t;

/* A command as it went out (encoded), and the state (epoch, tick) it answered. */
typedef struct {
    bool valid;
    int32_t epoch;
    int64_t tick;
    size_t len;
    uint8_t bytes[SR_BRIDGE_CMD_MAX];
} sr_bridge_answer_t;

/* What the next plan request says (plan_request_t). */
typedef struct {
    int32_t epoch;                 /* -1: none made yet */
    int32_t plan_seq;              /* the plan rejected or failed, -1: none */
    int32_t status;                /* why: SR_IDLE (no plan yet), or the failure */
    int32_t step, link;
} sr_bridge_plan_request_t;

/* Caller-owned and large (the executors' refiner workspaces and two plans; its size:
 * docs/runtime.md): make it static. Fields read-only for the application. */
typedef struct {
    int32_t domain;                /* sr_bridge_domain */
    sr_bridge_channels_t ch;
    sr_bridge_publish_fn publish;
    void *publish_ctx;
    sr_log_t log;

    sr_config_t cfg;
    sr_clock_manual_t plant_time;  /* set to each state's utime */
    sr_clock_t clock;
    sr_exec_t exec;                /* soccer */
    sr_arm_exec_t arm;             /* arm */
    int32_t hold_epoch;            /* arm: the episode the hold is anchored in, -1: none */
    sr_bridge_chain_msg_t rx_chain;

    /* Plans (SR_PLAN) and await-plan mode (docs/protocol.md). */
    bool await_plan;               /* stop-answer states and ask while no chain is there */
    bool chain_from_plan;          /* the loaded chain (chain_seq) was made from a plan */
    bool plan_pending;             /* `pending` waits for the first state of its epoch */
    const sr_plan_registry_t *bindings; /* the tables plans are instantiated through */
    sr_plan_t rx_plan;             /* the plan being handled */
    sr_plan_t pending;
    sr_plan_error_t plan_err;      /* where the last rejected plan failed */
    bool have_state;               /* last_state holds the latest accepted state */
    bool last_state_running;       /* ... and a running chain answered it */
    sr_bridge_state_msg_t last_state;
    sr_bridge_plan_request_t request;
    int64_t n_plan, n_plan_rejected, n_plan_duplicate, n_plan_request;
    int64_t wall_last_request_us;

    int8_t state;                  /* runtime_status_t.STATE_* */
    int32_t chain_seq, chain_epoch;
    int32_t action_index;
    int64_t last_tick;
    int32_t last_status;
    int64_t n_state, n_chain, n_malformed, n_stale, n_publish_failed;
    int64_t n_received;            /* every sr_bridge_handle call with a bridge and a channel,
                                      whatever the channel and the outcome */
    int64_t n_malformed_reported; /* n_malformed in the last status published */
    /* The input checks (docs/protocol.md): states of another epoch while a chain ran
     * (answered with zero, not taken), states dropped because their utime went back within
     * their epoch (also in n_malformed). */
    int64_t n_state_other_epoch, n_state_time_back;
    bool have_clock;               /* a state was taken: clock_epoch, clock_utime hold */
    int32_t clock_epoch;           /* the epoch of the last state taken */
    int64_t clock_utime;           /* ... and its utime */
    bool last_state_taken;         /* last_state was taken (not of another epoch) */

    /* The latest answer to a state taken: a lock-stepped plant whose command was lost
     * sends that state again; it gets this command again (n_cmd_resent), not a second step
     * of the chain (docs/protocol.md). */
    sr_bridge_answer_t answer;
    int64_t n_cmd_resent;

    int64_t wall_last_state_us, wall_last_status_us, wall_last_stop_us;
    uint8_t tx[SR_BRIDGE_TX_MAX];
} sr_bridge_t;

/* A soccer bridge: sr_bridge_init_domain(bridge, SR_BRIDGE_SOCCER, ...). */
sr_status sr_bridge_init(sr_bridge_t *bridge, const char *suffix, sr_bridge_publish_fn publish,
                         void *publish_ctx, const sr_log_t *log, int64_t wall_us);

/* A bridge for `domain` (SR_E_ARG for another value). suffix (may be NULL) is appended to
 * every channel name; SR_E_CAPACITY if too long. Publishes nothing: the first status goes
 * out at the first sr_bridge_poll. */
sr_status sr_bridge_init_domain(sr_bridge_t *bridge, int32_t domain, const char *suffix,
                                sr_bridge_publish_fn publish, void *publish_ctx,
                                const sr_log_t *log, int64_t wall_us);

/* The soccer robot the bridge drives (sr_robot_id; SR_ROBOT_ROLLER after init): its
 * controllers' limits (sr_config_for_robot), and the only robot whose states it takes, a
 * state of another robot being counted in n_malformed and dropped (SR_E_ROBOT). Resets the
 * executor: call before sr_bridge_set_models. SR_E_ROBOT for an unknown id, SR_E_CONFIG on
 * an arm bridge or with a chain loaded. */
sr_status sr_bridge_set_robot(sr_bridge_t *bridge, int32_t robot);

/* The action models and the refiner's options of the domain's executor
 * (sr_exec_set_models, sr_arm_exec_set_models): SR_E_ROBOT for a soccer bridge given the
 * models of another robot than its own. */
sr_status sr_bridge_set_models(sr_bridge_t *bridge, const sr_model_registry_t *models,
                               const sr_refine_opts_t *opts, const sr_clock_t *wall);

/* The binding tables plans are instantiated through (sr_plan_registry_init), caller-owned;
 * they must outlive the bridge. NULL, as after init: none, every plan is rejected with
 * SR_E_PLAN_DOMAIN. */
sr_status sr_bridge_set_bindings(sr_bridge_t *bridge, const sr_plan_registry_t *bindings);

/* Await-plan mode (off after init; soccer only, SR_E_CONFIG on an arm bridge): while there is no chain for a state's epoch (IDLE,
 * FAILED, a rejected plan) every state is answered with a zero command flagged FLAG_STOP,
 * and a plan_request_t goes out on the first such state of an epoch and then every
 * SR_BRIDGE_PLAN_REQUEST_US of wall time (docs/protocol.md). */
sr_status sr_bridge_set_await_plan(sr_bridge_t *bridge, bool on);

/* One received message, counted in n_received (any channel). Unknown channels are ignored; anything that fails to decode is
 * counted in n_malformed and dropped, as is a state of another domain, with a negative tick,
 * or older (utime) than the last state taken of its epoch; the epoch is checked first:
 * while a chain runs, a state of another epoch is answered with zero speed and not taken
 * (n_state_other_epoch). A state of the epoch and tick the latest command answered is the
 * plant's resend (the command was lost): that command goes out again (n_cmd_resent), the
 * state is not taken again. Returns the decode/validation status. */
sr_status sr_bridge_handle(sr_bridge_t *bridge, const char *channel, const void *buf,
                           size_t len, int64_t wall_us);

/* The process ends (SIGTERM, SIGINT, its parent died): whatever runs is dropped and the
 * unsolicited stop goes out once (zero speed, or the arm's zero torque, with FLAG_STOP and
 * TICK_NONE), so the robot brakes. SR_E_IO if any publish of this bridge failed so far. */
sr_status sr_bridge_shutdown(sr_bridge_t *bridge);

/* Periodic work; call at least once per control period. */
sr_status sr_bridge_poll(sr_bridge_t *bridge, int64_t wall_us);

/* The decoders, socket-free. State, arm state: SR_E_DECODE, SR_E_DOMAIN for a state_t whose
 * domain is not DOMAIN_SOCCER, SR_E_TICK for a negative tick, or SR_E_NOT_FINITE for
 * NaN/inf in any field.
 * Chain: SR_E_DECODE, or the status of sr_chain_validate / sr_chain_fill.
 * Plan: SR_E_DECODE (truncated, trailing bytes, another type) or SR_OK; the counts are
 * copied as sent and only the entries inside the arrays are read, so sr_plan_instantiate
 * reports a count outside its array (SR_E_CAPACITY). */
sr_status sr_bridge_decode_state(const void *buf, size_t len, sr_bridge_state_msg_t *out);
sr_status sr_bridge_decode_arm_state(const void *buf, size_t len, sr_bridge_arm_state_msg_t *out);
sr_status sr_bridge_decode_chain(const void *buf, size_t len, sr_bridge_chain_msg_t *out);
sr_status sr_bridge_decode_plan(const void *buf, size_t len, sr_plan_t *out);

#ifdef __cplusplus
}
#endif
#endif /* SR_BRIDGE_H */
