/* The model-tree evaluator (sr/model.h). The order of compares and additions here is the
 * contract with ModelTreeRegressor.predict in offline/seamless/learn/modeltree.py: change one,
 * change both (test/python/test_codegen.py checks them bit for bit). */
#include "sr/model.h"

#include "sr/config.h"

#include <math.h>
#include <stddef.h>

#include "sr_internal/transform.h"

static int all_finite(const double *v, int32_t n)
{
    for (int32_t i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

sr_status sr_model_validate(const sr_model_t *m)
{
    if (m == NULL)
        return SR_E_ARG;
    if (m->abi != SR_MODEL_ABI || m->nodes == NULL || m->coef == NULL || m->x_min == NULL ||
        m->x_max == NULL || (m->robot != 0 && sr_robot_name(m->robot) == NULL))
        return SR_E_CONFIG;
    const int32_t nf = m->n_features;
    if (nf <= 0 || nf > SR_FEATURES_MAX || nf != sr_features_count(m->transform))
        return SR_E_CONFIG;
    if (m->n_nodes < 1 || m->n_nodes > SR_MODEL_MAX_NODES || m->n_leaves < 1 ||
        m->n_leaves > m->n_nodes)
        return SR_E_CONFIG;
    if (!all_finite(m->x_min, nf) || !all_finite(m->x_max, nf) ||
        !all_finite(m->coef, m->n_leaves * (nf + 1)))
        return SR_E_CONFIG;
    for (int32_t i = 0; i < nf; ++i)
        if (!(m->x_min[i] <= m->x_max[i]))
            return SR_E_CONFIG;
    /* Preorder: leaves numbered in the order met, children after their parent. That makes
     * every walk finite and every leaf reachable from exactly one node. */
    int32_t next_leaf = 0;
    for (int32_t i = 0; i < m->n_nodes; ++i) {
        const sr_model_node_t *n = &m->nodes[i];
        if (n->feature == SR_MODEL_LEAF) {
            if (n->leaf != next_leaf)
                return SR_E_CONFIG;
            ++next_leaf;
        } else {
            if (n->feature < 0 || n->feature >= nf || !isfinite(n->threshold))
                return SR_E_CONFIG;
            /* The walk takes the left child as the next node (preorder); left is kept in
             * the table for readers and checked here. */
            if (n->left != i + 1 || n->right <= n->left || n->right >= m->n_nodes)
                return SR_E_CONFIG;
        }
    }
    /* A binary tree with L leaves has 2L - 1 nodes: no node is shared or orphaned. */
    if (next_leaf != m->n_leaves || m->n_nodes != 2 * m->n_leaves - 1)
        return SR_E_CONFIG;
    return SR_OK;
}

/* The walk and the leaf's dot product. The table must have passed sr_model_validate: then
 * every step moves to a later node (left is next, right beyond it), so the walk ends at a
 * leaf within n_nodes steps without counting them. */
static inline double tree_eval_(const sr_model_t *m, const double *x)
{
    const sr_model_node_t *nodes = m->nodes;
    int32_t i = 0;
    int32_t f;
    while ((f = nodes[i].feature) != SR_MODEL_LEAF)
        i = x[f] <= nodes[i].threshold ? i + 1 : nodes[i].right;
    const double *c = m->coef + (ptrdiff_t)nodes[i].leaf * (m->n_features + 1);
    double acc = c[0];
    for (int32_t k = 0; k < m->n_features; ++k)
        acc += c[k + 1] * x[k];
    return acc;
}

sr_status sr_model_tree_eval(const sr_model_t *m, const double *x, double *y)
{
    if (m == NULL || x == NULL || y == NULL)
        return SR_E_ARG;
    *y = tree_eval_(m, x);
    return SR_OK;
}

sr_status sr_model_predict_one(const sr_model_t *m, const double *params, int32_t n_params,
                               sr_model_result_t *out)
{
    if (m == NULL || params == NULL || out == NULL)
        return SR_E_ARG;
    double x[SR_FEATURES_MAX] = {0.0}; /* the transform writes n_features of them */
    const sr_status s = sr_tf_compute(m->transform, params, n_params, x);
    if (s != SR_OK)
        return s;
    uint32_t mask = 0;
    for (int32_t k = 0; k < m->n_features; ++k) {
        if (x[k] < m->x_min[k]) {
            x[k] = m->x_min[k];
            mask |= 1u << k;
        } else if (x[k] > m->x_max[k]) {
            x[k] = m->x_max[k];
            mask |= 1u << k;
        }
    }
    const double y = tree_eval_(m, x);
    /* A linear leaf can dip below zero at a corner of its cell; a negative duration would
     * be a free lunch for the refinement's optimiser. A NaN (unreachable from validated
     * tables and finite features, but never 0 s) is infinitely slow. */
    out->duration = isnan(y) ? SR_MODEL_NAN_DURATION : (y > 0.0 ? y : 0.0);
    out->clamped_mask = mask;
    return SR_OK;
}
