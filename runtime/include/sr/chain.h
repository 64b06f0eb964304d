/* sr/chain.h: an executable action chain in fixed memory.
 *
 * A chain is a sequence of actions, each with typed parameters. Every parameter has an id;
 * equal ids anywhere in the chain are one value (the goal of one action is the start of
 * the next). A parameter is either bound (value) or free (a range [lo, hi] to choose from).
 *
 * Lifecycle: sr_chain_reset -> sr_chain_add per action (or fill `actions` directly) ->
 * sr_chain_validate (checks, and resolves shared ids into `values`) -> sr_chain_fill
 * (chooses the free values) -> sr_chain_params per action. */
#ifndef SR_CHAIN_H
#define SR_CHAIN_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/config.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How free parameters are filled; values equal chain_t.MODE_*. */
typedef enum {
    SR_CHAIN_MODE_DEFAULT = 0, /* as a naive controller would: docs/runtime.md */
    SR_CHAIN_MODE_GREEDY = 1,  /* each action's free values for its own predicted duration */
    SR_CHAIN_MODE_REFINED = 2  /* all free values for the chain's predicted duration */
} sr_chain_mode;

typedef struct {
    int32_t id;       /* >= 0 */
    bool is_free;
    double value;     /* bound value; ignored when free */
    double lo, hi;    /* range of a free parameter; ignored when bound */
} sr_chain_param_t;

typedef struct {
    int32_t type;     /* sr_actions_type */
    int32_t n_params;
    sr_chain_param_t params[SR_MAX_PARAMS_PER_ACTION];
} sr_chain_action_t;

/* One distinct id after validation: the intersection of its ranges, and its value (bound,
 * or chosen by sr_chain_fill). */
typedef struct {
    int32_t id;
    bool is_free;     /* no action binds it */
    double lo, hi;    /* [-inf, inf] when no action gives a range */
    double value;
} sr_chain_value_t;

typedef struct {
    int32_t n_actions;
    sr_chain_action_t actions[SR_MAX_ACTIONS];

    /* Written by sr_chain_validate / sr_chain_fill; read-only for the application. */
    bool valid, filled;
    int32_t mode;     /* sr_chain_mode given to sr_chain_fill */
    int32_t n_values, n_free;
    sr_chain_value_t values[SR_MAX_VALUES];
    uint8_t slot[SR_MAX_ACTIONS][SR_MAX_PARAMS_PER_ACTION]; /* index into values */
    int32_t err_action, err_param; /* where validation failed; -1 when not at one */
} sr_chain_t;

sr_status sr_chain_reset(sr_chain_t *chain);

/* Appends a copy of *action; SR_E_CAPACITY when SR_MAX_ACTIONS are there already. */
sr_status sr_chain_add(sr_chain_t *chain, const sr_chain_action_t *action);

/* Checks, in this order per action and parameter, and returns the first failure:
 *   SR_E_CAPACITY      n_actions outside 1..SR_MAX_ACTIONS, n_params outside
 *                      0..SR_MAX_PARAMS_PER_ACTION, more than SR_MAX_FREE_PARAMS free ids
 *   SR_E_ACTION_TYPE   unknown type
 *   SR_E_PARAM_COUNT   n_params not what the type takes
 *   SR_E_PARAM_ID      negative id
 *   SR_E_NOT_FINITE    NaN/inf in a bound value or in a free range
 *   SR_E_RANGE         lo > hi
 *   SR_E_RANGE_EMPTY   the ranges of one id do not intersect
 *   SR_E_OUT_OF_RANGE  a bound value outside the range of its id
 *   SR_E_CONFLICT      one id bound to two different values (compared exactly)
 * and sets err_action / err_param. On SR_OK, `values` and `slot` hold the shared ids. */
sr_status sr_chain_validate(sr_chain_t *chain);

/* Chooses every free value by the default rule and records the mode (SR_E_LIFECYCLE if
 * not validated, SR_E_MODE if unknown mode). In greedy and refined mode these values are
 * the refiner's start point: the executor refines them as each action starts
 * (sr/refine.h). */
sr_status sr_chain_fill(sr_chain_t *chain, int32_t mode);

/* The resolved parameter values of one action (SR_E_LIFECYCLE if not filled). */
sr_status sr_chain_params(const sr_chain_t *chain, int32_t action,
                          double out[SR_MAX_PARAMS_PER_ACTION]);

#ifdef __cplusplus
}
#endif
#endif /* SR_CHAIN_H */
