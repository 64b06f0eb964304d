/* sr_internal/exec_shared.h (private to the runtime): the parts of the executors that do not depend on the
 * controllers, used by both sr_exec (exec.c, the soccer actions) and sr_arm_exec
 * (arm_exec/arm_exec.c, the arm's reach): the checks of a chain to load, the refinement and
 * the values as an action starts, the predicted duration, how a stepped action stands (the
 * time limit), the end of the chain, and the action's event. One definition, so both
 * executors load, refine, time out and report alike.
 *
 * Each executor keeps its own fields (sr_exec_t, sr_arm_exec_t are public, and applications
 * and tests read them by name, so they cannot move into one shared member): these take what
 * they need as arguments, the event a view of the fields both name alike. */
#ifndef SR_EXEC_SHARED_H
#define SR_EXEC_SHARED_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/exec.h"

/* No models, the default options, status SR_OK. */
void sr_exec_refiner_init_(sr_exec_refiner_t *r);

/* sr_exec_set_models: opts NULL takes the defaults; SR_E_ARG for a wall clock without now,
 * SR_E_CONFIG for options that do not validate (nothing changed then). */
sr_status sr_exec_refiner_set_(sr_exec_refiner_t *r, const sr_model_registry_t *models,
                               const sr_refine_opts_t *opts, const sr_clock_t *wall);

/* The predicted duration of an action with these parameters, -1 without a model. */
double sr_exec_refiner_predict_(const sr_exec_refiner_t *r, int32_t type, const double *params,
                                int32_t n_params);

/* What sr_exec_load and sr_arm_exec_load accept: SR_E_LIFECYCLE before init or for a chain
 * not validated and filled, SR_E_ACTION_TYPE for an action that `runs` refuses. */
sr_status sr_exec_check_load_(bool initialised, const sr_chain_t *chain,
                              bool (*runs)(int32_t type));

/* The values action `index` runs on, into params: the chain's, with the measured start
 * parameters `start` in place of the first SR_ACTIONS_N_START. In greedy and refined mode
 * the chain's free values are refined from `start` first; a refinement that fails leaves
 * them as they were, is logged and kept in r->status for the event: it never stops the
 * robot. */
sr_status sr_exec_action_params_(sr_exec_refiner_t *r, sr_chain_t *chain, int32_t index,
                                 const double start[SR_ACTIONS_N_START], const sr_log_t *log,
                                 double params[SR_MAX_PARAMS_PER_ACTION]);

/* a - b, saturated to the int64 range instead of overflowing (the operands come from
 * messages: plant time and ticks). */
static inline int64_t sr_sat_sub_i64_(int64_t a, int64_t b)
{
    if (b < 0 && a > INT64_MAX + b)
        return INT64_MAX;
    if (b > 0 && a < INT64_MIN + b)
        return INT64_MIN;
    return a - b;
}

/* How the current action stands after its controller's step returned `ctl` at now_us, on
 * tick `tick`: SR_OK running, SR_DONE its post-condition held, else why it failed: ctl's
 * failure, or SR_E_TIMEOUT when it still runs more than time_limit_s after start_us, or
 * more than time_limit_s worth of control periods dt after start_tick (so a plant time that
 * stands still cannot keep an action alive). Differences saturate, never overflow. */
sr_status sr_exec_action_outcome_(sr_status ctl, int64_t now_us, int64_t start_us,
                                  int64_t tick, int64_t start_tick, double dt,
                                  double time_limit_s);

/* The end of the chain (state SR_EXEC_DONE, logged as done_msg) or its failure
 * (SR_EXEC_FAILED, logged as status): what the step returns, SR_DONE or status. */
sr_status sr_exec_chain_end_(const sr_log_t *log, sr_exec_state state, sr_status status,
                             const char *done_msg);

/* The current action of an executor, for its event. */
typedef struct {
    sr_exec_event_fn on_event; /* NULL: no events */
    void *event_ctx;
    const sr_chain_t *chain;
    int32_t index;
    const double *params;
    double predicted;      /* -1: no model */
    double dt;             /* control period [s] */
    int64_t start_tick, start_us;
    const sr_exec_refiner_t *refiner;
} sr_exec_action_view_t;

/* That view of `exec`, an sr_exec_t or sr_arm_exec_t: both name these fields alike. */
#define SR_EXEC_ACTION_VIEW_(exec)                                                            \
    ((sr_exec_action_view_t){.on_event = (exec)->on_event, .event_ctx = (exec)->event_ctx,   \
                             .chain = &(exec)->chain, .index = (exec)->index,                \
                             .params = (exec)->params, .predicted = (exec)->predicted,       \
                             .dt = (exec)->cfg.dt, .start_tick = (exec)->start_tick,         \
                             .start_us = (exec)->start_us, .refiner = &(exec)->refiner})

/* The end of action a->index of a->chain, executed with a->params (measured start, filled
 * goal), from (a->start_tick, a->start_us) to (end_tick, end_us), with status, through
 * a->on_event. */
void sr_exec_emit_(const sr_exec_action_view_t *a, int64_t end_tick, int64_t end_us,
                   sr_status status);

#endif /* SR_EXEC_SHARED_H */
