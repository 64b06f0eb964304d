/* sr/refine.h: subgoal refinement, choosing a chain's free parameters for the predicted
 * duration of the whole chain (Stulp & Beetz, ICRA 2007, II.3 and III.D).
 *
 * A problem is a sum of action models: each term is one action's model and its parameter
 * vector, some of whose entries are variables of the problem, each with a range. The cost
 * of a point is the sum of the terms' predicted durations (sr/model.h). The refiner
 * minimises it within an evaluation budget and a wall-time deadline, whichever comes
 * first, and returns the best point found (anytime). Strategies:
 *
 *   SR_REFINE_COMPASS  multistart compass search (the default): from the start point and
 *                      then alternately from seeded uniform points and perturbations of the
 *                      best, a coordinate pattern search that doubles a step while it
 *                      improves and halves all steps when no move does; the best over all
 *                      starts. When the variables fall into blocks (those the same terms
 *                      use: a chain's hand-over values) on which the terms form a chain or
 *                      a forest, the distinct local optima found are archived, and after
 *                      each start the best combination of their blocks, found exactly by
 *                      min-sum dynamic programming over the archive, is searched from too.
 *   SR_REFINE_GA       the paper's genetic algorithm: one float gene per variable,
 *                      tournament selection, blend crossover, Gaussian mutation, elitism.
 *
 * A variable whose range spans a full turn (hi - lo >= 2 pi) and that only ever enters a
 * term as a heading (phi or phig of a soccer action's pose transform) is periodic: the
 * compass search wraps it around instead of stopping at the bounds (the GA clamps it, a
 * textbook GA). Nothing else is (the arm's reach velocities are clamped).
 *
 * Evaluations are counted in model predictions: a move of one variable predicts only the
 * terms that use it again. The budget and the reported evals are in cost evaluations of
 * n_terms predictions each, so that a budget buys the same work whatever the strategy.
 *
 * docs/refinement.md gives the measured reasons for the default (make bench-refine).
 *
 * Everything is in caller-owned fixed memory (sr_refine_work_t), nothing allocates, and a
 * run is deterministic for a seed whenever the evaluation budget, not the deadline, ends
 * it. The greedy baseline of the paper is the same optimiser on one action's own term
 * (sr_refine_chain with SR_CHAIN_MODE_GREEDY). */
#ifndef SR_REFINE_H
#define SR_REFINE_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/chain.h"
#include "sr/clock.h"
#include "sr/config.h"
#include "sr/model.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SR_REFINE_MAX_VARS 24  /* variables of one problem (a chain has <= SR_MAX_FREE_PARAMS) */
#define SR_REFINE_MAX_TERMS 16 /* actions of one problem */
#define SR_REFINE_POP_MAX 40   /* largest GA population */
#define SR_REFINE_NO_VAR (-1)  /* sr_refine_term_t.var of a fixed parameter */

typedef enum { SR_REFINE_COMPASS = 0, SR_REFINE_GA = 1 } sr_refine_strategy;

typedef struct {
    const sr_model_t *model; /* validated (sr_model_registry_init) */
    int32_t n_params;
    double params[SR_MAX_PARAMS_PER_ACTION];  /* fixed values; variables overwrite theirs */
    int8_t var[SR_MAX_PARAMS_PER_ACTION];     /* variable index, or SR_REFINE_NO_VAR */
} sr_refine_term_t;

typedef struct {
    int32_t n_vars, n_terms;
    double lo[SR_REFINE_MAX_VARS], hi[SR_REFINE_MAX_VARS]; /* finite, lo <= hi */
    double x0[SR_REFINE_MAX_VARS];                         /* start point, inside the box */
    sr_refine_term_t terms[SR_REFINE_MAX_TERMS];
} sr_refine_problem_t;

typedef struct {
    int32_t strategy;       /* sr_refine_strategy */
    uint64_t seed;
    int64_t max_evals;      /* >= 1 */
    int64_t deadline_us;    /* wall time from the start of a run, >= 1 (read only with a
                               wall clock) */
    int32_t ga_population;  /* 4..SR_REFINE_POP_MAX */
} sr_refine_opts_t;

typedef struct {
    double x[SR_REFINE_MAX_VARS]; /* the best point found */
    double cost;                  /* its predicted total duration [s] */
    double cost_x0;               /* the start point's [s] */
    int64_t evals;                /* cost evaluations made: predictions / n_terms, rounded
                                     down (a run the budget ends has evals == max_evals) */
    int64_t wall_us;              /* wall time of the run (0 without a wall clock) */
    bool deadline_hit;            /* the deadline, not the budget, ended the run */
    int64_t predictions;          /* model predictions made */
} sr_refine_result_t;

/* The GA's populations; the compass search's archive of local optima (pop, fit) and its
 * dynamic programme's tables (next). */
typedef struct {
    double pop[SR_REFINE_POP_MAX][SR_REFINE_MAX_VARS];
    double next[SR_REFINE_POP_MAX][SR_REFINE_MAX_VARS];
    double fit[SR_REFINE_POP_MAX], next_fit[SR_REFINE_POP_MAX];
} sr_refine_work_t;

/* Compass search, 3,000 evaluations, a 5 ms deadline, seed 1, GA population 40. The budget,
 * not the deadline, ends a soccer chain's refinement, well inside the deadline (its time:
 * docs/refinement.md, make bench-refine), so that the run is deterministic; the deadline is
 * a safety net. */
sr_status sr_refine_opts_default(sr_refine_opts_t *opts);

/* SR_E_ARG (null), SR_E_CONFIG (unknown strategy, budget < 1, a deadline of zero or less,
 * population outside 4..SR_REFINE_POP_MAX). */
sr_status sr_refine_opts_validate(const sr_refine_opts_t *opts);

/* SR_E_CAPACITY (counts out of range), SR_E_CONFIG (a term without a model, a variable
 * index out of range, a parameter count not the model's), SR_E_NOT_FINITE, SR_E_RANGE
 * (lo > hi, or x0 outside [lo, hi]). */
sr_status sr_refine_problem_validate(const sr_refine_problem_t *p);

/* The predicted total duration at x[0..n_vars-1] (x must lie in the box); +inf when a term
 * cannot be predicted (a non-finite feature). */
double sr_refine_cost(const sr_refine_problem_t *p, const double *x);

/* Minimises the cost over the box. wall may be NULL (no deadline, wall_us 0). Errors of the
 * two validations; the result is written only on SR_OK. */
sr_status sr_refine_run(const sr_refine_problem_t *p, const sr_refine_opts_t *opts,
                        const sr_clock_t *wall, sr_refine_work_t *work,
                        sr_refine_result_t *result);

/* Refines the free values of a validated, filled chain before its action `first` starts,
 * with that action's start parameters 0..3 measured, `start` (soccer: x, y, phi, vtra;
 * the arm's reach: q0 pan, q0 tilt, v0 pan, v0 tilt):
 *   SR_CHAIN_MODE_REFINED  every free value used by actions first..n-1 (except those of the
 *                          measured start) for the sum of those actions' durations;
 *   SR_CHAIN_MODE_GREEDY   the free values of action `first` alone for its own duration;
 *   SR_CHAIN_MODE_DEFAULT  nothing (result: no variables, no evaluations).
 * The chosen values are written into chain->values; *problem is the problem solved (kept
 * for reports). SR_E_NO_MODEL if an action involved has no model (the chain's values are
 * left as they were), SR_E_CAPACITY beyond SR_REFINE_MAX_TERMS actions, errors of
 * sr_refine_run. */
sr_status sr_refine_chain(sr_chain_t *chain, int32_t first, const double start[4], int32_t mode,
                          const sr_model_registry_t *models, const sr_refine_opts_t *opts,
                          const sr_clock_t *wall, sr_refine_work_t *work,
                          sr_refine_problem_t *problem, sr_refine_result_t *result);

#ifdef __cplusplus
}
#endif
#endif /* SR_REFINE_H */
