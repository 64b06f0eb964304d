/* sr/exec.h: the executor. Runs a chain tick by tick.
 *
 * At each state it steps the current action's controller. When the post-condition holds,
 * it reports an execution event through the callback and starts the next action on the
 * same tick, so the command of that tick already comes from the next controller and the
 * robot does not stop between actions. An action binds its start parameters (x, y, phi,
 * vtra) from the measured state when it starts. After the last action, or on a failure,
 * the command is zero. Time comes only from the injected clock.
 *
 * Refinement (sr/refine.h): with models set (sr_exec_set_models), a chain filled in greedy
 * or refined mode is refined as each action starts, from the measured state, before the
 * action's first command; the event of the action reports it. Without models, or when an
 * action has no model, the action runs on the values it has (the default fill, or an
 * earlier refinement) and its event says why (refine_status). */
#ifndef SR_EXEC_H
#define SR_EXEC_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/actions.h"
#include "sr/chain.h"
#include "sr/clock.h"
#include "sr/config.h"
#include "sr/log.h"
#include "sr/model.h"
#include "sr/refine.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    SR_EXEC_IDLE = 0,   /* no chain */
    SR_EXEC_LOADED,     /* chain loaded, its first action starts at the next step */
    SR_EXEC_RUNNING,
    SR_EXEC_DONE,       /* every post-condition held */
    SR_EXEC_FAILED      /* an action failed; last_status says why */
} sr_exec_state;

/* The end of one action. Pointers are valid during the callback only. */
typedef struct {
    int32_t action_index, n_actions, action_type;
    const char *name;
    int32_t n_params;
    int32_t param_id[SR_MAX_PARAMS_PER_ACTION];
    bool is_free[SR_MAX_PARAMS_PER_ACTION];
    double param[SR_MAX_PARAMS_PER_ACTION];  /* executed: measured start, filled goal */
    double predicted_duration;               /* [s] at the start, from the values executed;
                                                negative: no model predicted it */
    double executed_duration;                /* (end_tick - start_tick) * dt [s] */
    int64_t start_tick, end_tick;
    int64_t start_us, end_us;                /* clock time */
    sr_status status;                        /* SR_OK: post-condition held */
    /* The refinement run as this action started (greedy or refined mode). */
    sr_status refine_status;                 /* SR_OK, or why it did not run */
    int32_t refine_n_vars;                   /* free values it chose */
    int64_t refine_evals;
    int64_t refine_wall_us;                  /* wall time (the wall clock of set_models) */
    bool refine_deadline_hit;                /* the deadline ended it, not the budget */
    int32_t refine_mode, refine_strategy;    /* sr_chain_mode, sr_refine_strategy */
    double refine_cost_start, refine_cost;   /* predicted duration of the actions it
                                                covered, at the start point and chosen [s] */
} sr_exec_event_t;

typedef void (*sr_exec_event_fn)(void *ctx, const sr_exec_event_t *event);

/* The refinement an executor runs as each action starts (set by sr_exec_set_models, or
 * sr_arm_exec_set_models for the arm): its models, options and wall clock, and the last
 * run's problem and result, for the event. Read-only for the application. */
typedef struct {
    const sr_model_registry_t *models;
    const sr_clock_t *wall;
    sr_refine_opts_t opts;
    sr_refine_work_t work;
    sr_refine_problem_t problem;
    sr_refine_result_t result;
    sr_status status;
} sr_exec_refiner_t;

/* Caller-owned; all fields read-only for the application. */
typedef struct {
    bool initialised;
    sr_config_t cfg;
    const sr_clock_t *clock;
    sr_exec_event_fn on_event;
    void *event_ctx;
    sr_log_t log;

    sr_exec_state state;
    sr_status last_status;
    sr_chain_t chain;
    int32_t index;                           /* current action */
    double params[SR_MAX_PARAMS_PER_ACTION]; /* of the current action, as executed */
    sr_actions_t ctl;
    int64_t start_tick, start_us;
    sr_actions_cmd_t last_cmd;

    sr_exec_refiner_t refiner;               /* set by sr_exec_set_models */
    double predicted;                        /* of the current action */
} sr_exec_t;

/* cfg must pass sr_config_validate (checked: SR_E_CONFIG); clock must outlive exec;
 * on_event and log may be NULL. */
sr_status sr_exec_init(sr_exec_t *exec, const sr_config_t *cfg, const sr_clock_t *clock,
                       sr_exec_event_fn on_event, void *event_ctx, const sr_log_t *log);

/* The action models for predictions and refinement, the refiner's options, and the wall
 * clock that bounds it (the injected clock is plant time). models and wall must outlive
 * exec; models NULL turns refinement off. SR_E_CONFIG for options that do not validate. */
sr_status sr_exec_set_models(sr_exec_t *exec, const sr_model_registry_t *models,
                             const sr_refine_opts_t *opts, const sr_clock_t *wall);

/* Copies a validated and filled chain (SR_E_LIFECYCLE otherwise) of soccer actions
 * (SR_E_ACTION_TYPE for another type: the arm's reach runs on sr/arm_exec.h) and replaces
 * any chain that was running, without an event for it. */
sr_status sr_exec_load(sr_exec_t *exec, const sr_chain_t *chain);

/* Drops the chain: IDLE, zero commands. */
sr_status sr_exec_abort(sr_exec_t *exec);

/* One control period on the measured state of `tick`. Writes *cmd in every case and
 * returns SR_OK while running, SR_DONE on and after the end of the last action, SR_IDLE
 * without a chain, or the failure (SR_E_TIMEOUT, SR_E_BALL_LOST, SR_E_NOT_FINITE for a
 * state with NaN/inf, which commands zero but leaves the chain running). */
sr_status sr_exec_step(sr_exec_t *exec, const sr_actions_state_t *state, int64_t tick,
                       sr_actions_cmd_t *cmd);

sr_exec_state sr_exec_get_state(const sr_exec_t *exec);

#ifdef __cplusplus
}
#endif
#endif /* SR_EXEC_H */
