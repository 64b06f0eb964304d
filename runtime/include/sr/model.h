/* sr/model.h: action models, the predicted duration of an action from its parameters.
 *
 * A model is a model tree learned offline (offline/seamless/learn/modeltree.py) and compiled into
 * `static const` tables by the code generator (codegen/seamless_codegen/models.py), one pair
 * runtime/models/sr_model_<action>.{c,h} per action. This module is the one evaluator of
 * those tables:
 *
 *   features = transform(params)                      (sr/features.h)
 *   clamp every feature into the training domain      (flagged per feature)
 *   walk the nodes: x[f] <= threshold ? left : right  (until a leaf)
 *   y = c0; y += c[i+1] * x[i] for i = 0..n-1         (in this order: the Python
 *                                                      predict adds in the same order, so
 *                                                      both agree bit for bit)
 *   duration = max(y, 0), and SR_MODEL_NAN_DURATION for a NaN y
 *
 * Leaves hold one linear model each, M5 smoothing already folded in. Nodes are in preorder
 * (children after their parent, the left child next), which sr_model_validate checks, so a
 * walk ends within n_nodes steps. Nothing allocates; a prediction takes bounded time. */
#ifndef SR_MODEL_H
#define SR_MODEL_H

#include <stdint.h>

#include "sr/features.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Layout version of the generated tables. The generator writes the same number into every
 * file it makes, and a mismatch is an #error there. Bump both on any change to the structs
 * below (codegen/seamless_codegen/models.py: MODEL_ABI). */
#define SR_MODEL_ABI 2

#define SR_MODEL_MAX_TYPES 16   /* action types 0..15 have a registry slot */
#define SR_MODEL_MAX_NODES 4096 /* largest tree sr_model_validate accepts */
#define SR_MODEL_LEAF (-1)      /* sr_model_node_t.feature of a leaf */
/* The duration of a NaN prediction [s]: infinitely slow for an optimiser (finite, so that
 * sums and differences of costs stay ordered), never a free lunch. */
#define SR_MODEL_NAN_DURATION 1e9

/* One tree node. Inner: go left when x[feature] <= threshold. Leaf: feature is
 * SR_MODEL_LEAF and leaf indexes the coefficient rows. */
typedef struct {
    int32_t feature;
    int32_t left, right;
    int32_t leaf;
    double threshold;
} sr_model_node_t;

typedef struct {
    int32_t abi;                  /* SR_MODEL_ABI of the generator */
    int32_t action_type;          /* the action it predicts (sr/actions.h for soccer) */
    int32_t robot;                /* the soccer robot it was learned on (sr_robot_id); 0:
                                     not a soccer robot's (the arm's reach) */
    const char *action_name;
    int32_t transform;            /* sr_features_kind */
    int32_t n_features;           /* = sr_features_count(transform) */
    int32_t n_nodes, n_leaves;
    const sr_model_node_t *nodes; /* [n_nodes], root first */
    const double *coef;           /* [n_leaves][n_features + 1]: c0, c1..cn */
    const double *x_min, *x_max;  /* [n_features]: the training domain */
} sr_model_t;

typedef struct {
    double duration;       /* predicted duration [s], never negative */
    uint32_t clamped_mask; /* bit i: feature i lay outside the training domain, clamped */
} sr_model_result_t;

/* Checks a table: ABI, transform and sizes, nodes in preorder with indices in range, every
 * leaf index used once, finite thresholds, coefficients and domain with x_min <= x_max.
 * SR_OK, SR_E_ARG (null), SR_E_CONFIG (anything else). Generated tables pass; this guards
 * hand-made or corrupted ones, once at init. */
sr_status sr_model_validate(const sr_model_t *m);

/* The tree alone on a feature vector x[0..n_features-1], no clamping: the function the
 * Python predict reproduces. The model must have passed sr_model_validate. */
sr_status sr_model_tree_eval(const sr_model_t *m, const double *x, double *y);

/* Features, clamping, tree and the floor at zero, for one action's parameters. The model
 * must have passed sr_model_validate (sr_model_registry_init validates each). */
sr_status sr_model_predict_one(const sr_model_t *m, const double *params, int32_t n_params,
                               sr_model_result_t *out);

/* Action type -> model, filled once at init from the generated list
 * (runtime/models/sr_models.h: one list per robot, e.g. sr_models_roller). Caller-owned. */
typedef struct {
    const sr_model_t *by_type[SR_MODEL_MAX_TYPES];
    int32_t n_models;
    int32_t robot;         /* the soccer robot of its soccer models; 0: it has none */
} sr_model_registry_t;

/* Validates every model and indexes it by action type. SR_E_ARG: null registry, or null
 * list with n > 0; SR_E_CONFIG: a model fails sr_model_validate, or two share a type;
 * SR_E_CAPACITY: an action type outside 0..SR_MODEL_MAX_TYPES-1; SR_E_ROBOT: models of two
 * soccer robots. On error the registry is left empty. */
sr_status sr_model_registry_init(sr_model_registry_t *r, const sr_model_t *const *models,
                                 int32_t n);

/* The model of an action type: SR_OK and *m; SR_E_NO_MODEL when none is registered for a
 * known type (not yet trained: `make models`), SR_E_ACTION_TYPE for a type outside
 * [0, SR_MODEL_MAX_TYPES). */
sr_status sr_model_find(const sr_model_registry_t *r, int32_t action_type,
                        const sr_model_t **m);

/* The predicted duration of one action of a chain, from its parameters. Errors of
 * sr_model_find and sr_features_compute; SR_E_PARAM_COUNT if n_params is not the model's. */
sr_status sr_model_predict(const sr_model_registry_t *r, int32_t action_type,
                           const double *params, int32_t n_params, sr_model_result_t *out);

#ifdef __cplusplus
}
#endif
#endif /* SR_MODEL_H */
