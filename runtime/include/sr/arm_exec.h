/* sr/arm_exec.h: the arm executor. Runs a chain of reach actions (SR_ACTIONS_REACH,
 * sr/reach.h) tick by tick on the measured joint state, commanding joint torques.
 *
 * The semantics are sr_exec's (sr/exec.h), with the reach controller in place of the soccer
 * ones: each action binds its start parameters (q0, v0 of both joints) from the measured
 * state when it starts; at each state the current reach is stepped, and when its
 * post-condition holds, its event goes out and the next reach starts on the same tick, so
 * the torque of that tick already comes from the next controller and the arm passes the
 * way-point at the velocity the chain gives it (with the default fill, 0: it stops). An
 * action still running after cfg.action_time_limit on the injected clock fails with
 * SR_E_TIMEOUT, as does a reach whose own overrun passes (sr_reach_step). Events are
 * sr_exec_event_t, filled by the same code as sr_exec's. With models set
 * (sr_arm_exec_set_models) a greedy or refined chain is refined from the measured start as
 * each action starts, exactly as sr_exec does (sr_refine_chain).
 *
 * Where sr_exec commands zero, the arm holds: zero torque would drop the tilt link. After the
 * last action, on a failure, and without a chain, the torque is that of a hold
 * (sr_reach_hold): the PID of the reach with gravity feed-forward on a fixed reference at
 * zero velocity, the position measured when the hold began (the end of the chain, the tick
 * of the failure, or the first state after init, sr_arm_exec_abort or
 * sr_arm_exec_hold_reset). A moving arm is braked by it and settles back there.
 *
 * Differences from sr_exec, because a reach can refuse to start where a soccer controller
 * cannot (sr_reach_profile_plan: a ramp that does not fit, a limit):
 *   - A way-point velocity v1 that the ramp cannot honour from the measured start (v1 not
 *     reachable within the distance, or no room to slow the faster joint down to the
 *     slower one's duration: SR_E_RAMP_INFEASIBLE) is lowered: both joints' v1 scaled
 *     towards zero by one factor, the largest that plans to 2^-32 (sr_reach_clip_v1,
 *     bisection).
 *     The reach runs to that v1, and the event's param[6..7] are the v1 executed, so
 *     logs and models see the velocities actually used; the chain's values are not
 *     changed (the next action starts from the measured state anyway). The event has no
 *     field for the clip: v1_scale is the factor of the current action (1: as
 *     requested), v1_clips counts the chain's actions started with a lowered v1, and the
 *     log says so (param[6..7] then differ from the values in exec->chain).
 *   - A measured start velocity from which not even v1 = 0 plans (typically a joint that
 *     does not move in this reach: it ended the previous one within tol_v of rest but a
 *     hair from the way-point, too fast to stop there) is moved towards zero, by at most
 *     cfg.reach.tol_v per joint, the least fraction of that which plans (bisection) with
 *     the requested v1, or else with v1 = 0, after which v1 is lowered as above; the PID
 *     takes up the difference. The event reports the measured start, start_shift the
 *     fraction taken.
 *   - A start that still fails ends the chain (FAILED, hold) with an event for that action
 *     (executed_duration 0, the refusal's status, the requested v1), so the failing action
 *     is reported.
 *   - A state with NaN/inf is refused (SR_E_NOT_FINITE) and *cmd repeats the last
 *     command (nothing can be computed from it, and zero would drop the arm); the chain is
 *     left as it was.
 *
 * Lifecycle: sr_arm_exec_config_default -> (edit) -> sr_arm_exec_init (validates) ->
 * [sr_arm_exec_set_models] -> sr_arm_exec_load per chain -> sr_arm_exec_step once per
 * control period. Fixed memory, no heap, bounded time (planning a reach bisects at most
 * 200 times per joint; an action's start plans at most 2 (SR_REACH_CLIP_BISECT + 2) +
 * 2 (SR_ARM_EXEC_START_BISECT + 1) + 1 times, 119 with the defaults). */
#ifndef SR_ARM_EXEC_H
#define SR_ARM_EXEC_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/chain.h"
#include "sr/clock.h"
#include "sr/exec.h"
#include "sr/log.h"
#include "sr/model.h"
#include "sr/reach.h"
#include "sr/refine.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SR_ARM_EXEC_START_BISECT 24 /* halvings of the start-velocity shift, at most */

/* The measured joint state ([0] pan, [1] tilt). */
typedef struct {
    double q[SR_REACH_N_JOINTS];    /* [rad] */
    double qdot[SR_REACH_N_JOINTS]; /* [rad/s] */
} sr_arm_exec_joints_t;

/* The command: joint torques [N m], within +-cfg.reach.torque_max. */
typedef struct {
    double torque[SR_REACH_N_JOINTS];
} sr_arm_exec_cmd_t;

typedef struct {
    double dt;                 /* control period [s] */
    double action_time_limit;  /* an action still running after this fails [s] */
    sr_reach_config_t reach;   /* limits, model, gains and tolerances of the reach */
} sr_arm_exec_config_t;

/* SR_CONTROL_PERIOD_S, SR_ACTION_TIME_LIMIT_S and sr_reach_config_default. */
sr_status sr_arm_exec_config_default(sr_arm_exec_config_t *cfg);

/* SR_E_ARG (null), SR_E_CONFIG: dt or the time limit not finite and positive, the reach
 * configuration does not validate, or dt so long that a joint at v_max could step over the
 * post-condition's window in one period (2 tol_q < v_max dt). */
sr_status sr_arm_exec_config_validate(const sr_arm_exec_config_t *cfg);

/* Caller-owned and large with the refiner's workspace (its size: docs/runtime.md): make it
 * static; fields are read-only for the application. */
typedef struct {
    bool initialised;
    sr_arm_exec_config_t cfg;
    const sr_clock_t *clock;
    sr_exec_event_fn on_event;
    void *event_ctx;
    sr_log_t log;

    sr_exec_state state;                     /* as sr_exec's */
    sr_status last_status;
    sr_chain_t chain;
    int32_t index;                           /* current action, -1: none */
    double params[SR_MAX_PARAMS_PER_ACTION]; /* of the current action, as executed */
    sr_reach_t ctl;
    double start_shift;                      /* of the start velocity, the fraction of tol_v
                                                taken (0: as measured) */
    double v1_scale;                         /* of the current action's v1 (1: as requested,
                                                less: lowered to plan) */
    int32_t v1_clips;                        /* actions of the chain started with v1
                                                lowered (reset by sr_arm_exec_load) */
    int64_t start_tick, start_us;
    sr_arm_exec_cmd_t last_cmd;

    bool hold_anchored;                      /* false: the next hold anchors where it is */
    sr_reach_t hold;

    sr_exec_refiner_t refiner;               /* set by sr_arm_exec_set_models */
    double predicted;                        /* of the current action, -1: no model */
} sr_arm_exec_t;

/* cfg must pass sr_arm_exec_config_validate (SR_E_CONFIG); clock must outlive exec;
 * on_event and log may be NULL. IDLE, holding from the first state. */
sr_status sr_arm_exec_init(sr_arm_exec_t *exec, const sr_arm_exec_config_t *cfg,
                           const sr_clock_t *clock, sr_exec_event_fn on_event, void *event_ctx,
                           const sr_log_t *log);

/* As sr_exec_set_models: the action models, the refiner's options (NULL: the defaults) and
 * the wall clock that bounds a refinement (may be NULL). models NULL turns refinement off.
 * SR_E_CONFIG for options that do not validate. */
sr_status sr_arm_exec_set_models(sr_arm_exec_t *exec, const sr_model_registry_t *models,
                                 const sr_refine_opts_t *opts, const sr_clock_t *wall);

/* Copies a validated and filled chain (SR_E_LIFECYCLE otherwise) whose actions are all
 * reaches (SR_E_ACTION_TYPE otherwise) and replaces any chain that was running, without an
 * event for it; its first action starts at the next step. */
sr_status sr_arm_exec_load(sr_arm_exec_t *exec, const sr_chain_t *chain);

/* Drops the chain: IDLE, holding where the next state finds the arm. */
sr_status sr_arm_exec_abort(sr_arm_exec_t *exec);

/* One control period on the measured state of `tick`. Writes *cmd in every case but a
 * null argument and returns SR_OK while running, SR_DONE on and after the end of the last
 * action, SR_IDLE without a chain (these two holding), the failure (SR_E_TIMEOUT, the
 * refusals of sr_reach_start; holding), SR_E_NOT_FINITE for a state with NaN/inf (the last
 * command again, the chain unchanged) or SR_E_LIFECYCLE before init (zero). */
sr_status sr_arm_exec_step(sr_arm_exec_t *exec, const sr_arm_exec_joints_t *state, int64_t tick,
                           sr_arm_exec_cmd_t *cmd);

/* The hold alone on this state, the chain untouched (neither started nor stepped): for
 * states the chain must not see (another episode's, in the bridge). SR_OK, SR_E_NOT_FINITE
 * (the last command again), SR_E_ARG, SR_E_LIFECYCLE. */
sr_status sr_arm_exec_hold(sr_arm_exec_t *exec, const sr_arm_exec_joints_t *state,
                           sr_arm_exec_cmd_t *cmd);

/* The next hold anchors at the position of the state it gets (a new episode: the arm was
 * reset elsewhere). */
sr_status sr_arm_exec_hold_reset(sr_arm_exec_t *exec);

sr_exec_state sr_arm_exec_get_state(const sr_arm_exec_t *exec);

#ifdef __cplusplus
}
#endif
#endif /* SR_ARM_EXEC_H */
