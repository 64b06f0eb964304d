/* shared.h (private to the runtime): the parts of the executors that do not depend on the
 * controllers, used by both sr_exec (exec.c, the soccer actions) and sr_arm_exec
 * (arm_exec/arm_exec.c, the arm's reach): the refinement as an action starts, the predicted
 * duration, and the action's event. One definition, so both executors refine and report
 * alike. */
#ifndef SR_EXEC_SHARED_H
#define SR_EXEC_SHARED_H

#include <stdint.h>

#include "sr/exec.h"

/* No models, the default options, status SR_OK. */
void sr_exec_refiner_init_(sr_exec_refiner_t *r);

/* sr_exec_set_models: opts NULL takes the defaults; SR_E_CONFIG for options that do not
 * validate (nothing changed then). */
sr_status sr_exec_refiner_set_(sr_exec_refiner_t *r, const sr_model_registry_t *models,
                               const sr_refine_opts_t *opts, const sr_clock_t *wall);

/* Refines the chain's free values for action `index`, about to start from the measured
 * start parameters (greedy and refined mode; nothing in default mode). A failure leaves
 * the values as they were, is logged and kept in r->status for the event: it never stops
 * the robot. */
void sr_exec_refiner_run_(sr_exec_refiner_t *r, sr_chain_t *chain, int32_t index,
                          const double start[SR_ACTIONS_N_START], const sr_log_t *log);

/* The predicted duration of an action with these parameters, -1 without a model. */
double sr_exec_refiner_predict_(const sr_exec_refiner_t *r, int32_t type, const double *params,
                                int32_t n_params);

/* The end of action `index` of `chain`, executed with params (measured start, filled goal),
 * from (start_tick, start_us) to (end_tick, end_us), with status, through on_event (may be
 * NULL: nothing happens). */
typedef struct {
    const sr_chain_t *chain;
    int32_t index;
    const double *params;
    double predicted;      /* -1: no model */
    double dt;             /* control period [s] */
    int64_t start_tick, start_us;
    const sr_exec_refiner_t *refiner;
} sr_exec_action_view_t;

void sr_exec_emit_(sr_exec_event_fn on_event, void *ctx, const sr_exec_action_view_t *a,
                   int64_t end_tick, int64_t end_us, sr_status status);

#endif /* SR_EXEC_SHARED_H */
