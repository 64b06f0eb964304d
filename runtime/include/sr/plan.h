/* sr/plan.h: an anchored abstract plan, and its instantiation into an executable chain.
 *
 * The planner node (offline/seamless/plan/node.py) sends a plan as steps (ground operators
 * over anchored symbols) and causal links (docs/planning.md). The runtime turns it into a
 * chain through a domain's binding table: each operator names its controller and says
 * where each action parameter comes from; each (consumer operator, precondition) says
 * which end-state parameters of the producer it constrains, to which range, and which of
 * them the consumer's start shares. A producer's free range is the intersection over all
 * its outgoing links. The tables are generated from offline/domains/<d>/bindings.json
 * into runtime/bindings/ (seamless bindings), like the action models, and handed to the
 * core as data: the caller fills an sr_plan_registry_t from the generated list, as it fills
 * the model registry from sr_models_all; the core never calls into generated code.
 *
 * Lifecycle: sr_plan_registry_init once (validates every table) -> per plan: fill an
 * sr_plan_t (the bridge decodes plan_t into one) -> sr_plan_instantiate (validates the
 * plan, builds and validates the chain) -> sr_chain_fill. */
#ifndef SR_PLAN_H
#define SR_PLAN_H

#include <stdint.h>

#include "sr/actions.h"
#include "sr/chain.h"
#include "sr/config.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The binding tables' layout; generator (offline/seamless/plan/bindings.py: PLAN_ABI) and
 * runtime must agree, and plan_t.abi carries the planner node's. */
#define SR_PLAN_ABI 1

/* ---- capacities (plan_t's fixed arrays) ------------------------------------------- */
#define SR_PLAN_MAX_SYMBOLS 16
#define SR_PLAN_MAX_STEPS SR_MAX_ACTIONS
#define SR_PLAN_MAX_ARGS 4
#define SR_PLAN_MAX_LINKS 32
#define SR_PLAN_MAX_RANGES 4        /* ranges one link puts on its producer */
#define SR_PLAN_MAX_SHARED 4        /* end-state parameters one link hands to its consumer */
#define SR_PLAN_N_COORDS 4          /* x, y, phi, v of a symbol */

/* Where an action parameter's value comes from. */
typedef enum {
    SR_PLAN_SRC_MEASURED = 0, /* the measured state (start parameters of the first step
                                 only); a later step's start comes from its link */
    SR_PLAN_SRC_ARG = 1,      /* coordinate `coord` of the symbol of argument `arg` */
    SR_PLAN_SRC_FREE = 2,     /* free in [lo, hi] (+ that coordinate when arg >= 0): the
                                 action's own limits; its links narrow it */
    SR_PLAN_SRC_CONST = 3     /* bound to `value` */
} sr_plan_source;

typedef struct {
    int8_t source;            /* sr_plan_source */
    int8_t arg;               /* argument index, or -1 */
    int8_t coord;             /* 0..SR_PLAN_N_COORDS-1 */
    double value;             /* SRC_CONST */
    double lo, hi;            /* SRC_FREE, relative to the coordinate when arg >= 0 */
    int8_t at_end;            /* 1: in the plan's last step the parameter is instead bound
                                 to end_value (the robot comes to rest when the plan ends) */
    double end_value;
} sr_plan_param_rule_t;

typedef struct {
    const char *name;         /* PDDL operator name */
    int32_t action_type;      /* sr_actions_type; 0: no controller in this runtime */
    int32_t arity;
    int32_t arg_kind[SR_PLAN_MAX_ARGS]; /* the symbol kind each argument must have */
    int32_t n_params;         /* sr_actions_n_params(action_type), 0 without controller */
    sr_plan_param_rule_t params[SR_MAX_PARAMS_PER_ACTION];
} sr_plan_operator_t;

/* One (consumer operator, precondition) of the binding table. */
typedef struct {
    const char *precondition; /* as written in the domain, e.g. "(at ?from)" */
    int32_t consumer_op;      /* operator index */
    int32_t n_ranges;
    int32_t range_param[SR_PLAN_MAX_RANGES]; /* producer parameter index */
    int8_t range_arg[SR_PLAN_MAX_RANGES];    /* consumer argument the range is relative to,
                                                -1: absolute */
    int8_t range_coord[SR_PLAN_MAX_RANGES];  /* ... and which of its coordinates */
    double lo[SR_PLAN_MAX_RANGES], hi[SR_PLAN_MAX_RANGES];
    int32_t n_shared;         /* producer param shared_producer[i] is the consumer's */
    int32_t shared_producer[SR_PLAN_MAX_SHARED]; /* param shared_consumer[i]: one id */
    int32_t shared_consumer[SR_PLAN_MAX_SHARED];
} sr_plan_link_rule_t;

typedef struct {
    int32_t abi;              /* SR_PLAN_ABI of the generator */
    int32_t id;               /* plan_t.domain */
    const char *name;
    int32_t n_kinds;
    const char *const *kind_names;     /* PDDL types, by kind id */
    int32_t n_ops;
    const sr_plan_operator_t *ops;     /* by operator id (plan_t.steps[].op) */
    int32_t n_links;
    const sr_plan_link_rule_t *links;  /* by precondition id (plan_t.links[].precondition) */
} sr_plan_domain_t;

/* ---- a decoded plan ------------------------------------------------------------------ */
typedef struct {
    int32_t kind;
    double coord[SR_PLAN_N_COORDS];
} sr_plan_symbol_t;

typedef struct {
    int32_t op;
    int32_t n_args;
    int32_t args[SR_PLAN_MAX_ARGS];
} sr_plan_step_t;

typedef struct {
    int32_t producer, consumer, precondition;
    int32_t n_ranges;
    int32_t param[SR_PLAN_MAX_RANGES];
    double lo[SR_PLAN_MAX_RANGES], hi[SR_PLAN_MAX_RANGES];
} sr_plan_link_t;

typedef struct {
    int32_t seq, epoch;
    int8_t mode;
    int32_t domain, abi;
    int32_t n_symbols;
    sr_plan_symbol_t symbols[SR_PLAN_MAX_SYMBOLS];
    int32_t n_steps;
    sr_plan_step_t steps[SR_PLAN_MAX_STEPS];
    int32_t n_links;
    sr_plan_link_t links[SR_PLAN_MAX_LINKS];
} sr_plan_t;

/* Where instantiation failed: step (1-based, 0: none), link (0-based, -1: none). */
typedef struct {
    int32_t step, link;
} sr_plan_error_t;

/* Checks a table (ABI, sizes, indices, ranges) the way sr_model_validate checks a model. */
sr_status sr_plan_domain_validate(const sr_plan_domain_t *domain);

/* The binding tables plans are instantiated through, filled once at init from a list such
 * as the generated one (runtime/bindings/sr_bindings.h: sr_bindings_all,
 * SR_BINDINGS_COUNT). Caller-owned; it points into the list, which must outlive it (the
 * generated one is static). Fields read-only for the application. */
typedef struct {
    const sr_plan_domain_t *const *domains;
    int32_t n_domains;
} sr_plan_registry_t;

/* Validates every table once, so instantiation need not: SR_E_ARG for a null registry, a
 * negative n, or a null list with n > 0; the code of sr_plan_domain_validate for a table
 * that fails it (SR_E_CONFIG for a null one); SR_E_CONFIG for two tables with one id. On
 * error the registry is left empty (every plan then fails with SR_E_PLAN_DOMAIN). */
sr_status sr_plan_registry_init(sr_plan_registry_t *r, const sr_plan_domain_t *const *domains,
                                int32_t n);

/* The table with domain id `id` in the registry, NULL if none (or a null registry). */
const sr_plan_domain_t *sr_plan_find_domain(const sr_plan_registry_t *r, int32_t id);

/* Builds the executable chain of `plan` from the measured state `s` through its domain's
 * table in registry r (initialised by sr_plan_registry_init): validates the plan against
 * the table and returns the first failure, with *err saying where:
 *   SR_E_ARG            a null argument
 *   SR_E_PLAN_DOMAIN    no table in r with plan->domain, abi != SR_PLAN_ABI
 *   SR_E_CAPACITY       a count outside its array
 *   SR_E_NOT_FINITE     NaN/inf in a coordinate, a range or the measured state
 *   SR_E_PLAN_OPERATOR  unknown operator id
 *   SR_E_NO_CONTROLLER  an operator this runtime has no controller for
 *   SR_E_PLAN_ARITY     n_args != the operator's arity
 *   SR_E_PLAN_SYMBOL    an argument outside the symbols, or of the wrong kind
 *   SR_E_PLAN_LINK      producer not before consumer, unknown precondition id or one of
 *                       another operator, a range on a parameter the rule does not name,
 *                       a later step's start that no link shares
 *   SR_E_RANGE          a range with lo > hi
 *   SR_E_RANGE_EMPTY    the ranges on one parameter do not intersect
 * and the chain's own validation (sr_chain_validate) after that. Parameter ids: step k's
 * parameter i is k * SR_MAX_PARAMS_PER_ACTION + i, unless a link shares it with its
 * producer's. On SR_OK *chain is validated, ready for sr_chain_fill(chain, plan->mode). */
sr_status sr_plan_instantiate(const sr_plan_registry_t *r, const sr_plan_t *plan,
                              const sr_actions_state_t *s, sr_chain_t *chain,
                              sr_plan_error_t *err);

#ifdef __cplusplus
}
#endif
#endif /* SR_PLAN_H */
