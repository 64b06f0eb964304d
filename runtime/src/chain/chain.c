/* chain: validation, shared-id resolution and default filling of an action chain. */
#include "sr/chain.h"

#include <math.h>
#include <stddef.h>

#include "sr/actions.h"
#include "sr/reach.h"

#define SR_PI 3.14159265358979323846

/* Forget everything derived from the actions: validation, values, free ids, the error. */
static void clear_derived(sr_chain_t *chain)
{
    chain->valid = false;
    chain->filled = false;
    chain->mode = SR_CHAIN_MODE_DEFAULT;
    chain->n_values = 0;
    chain->n_free = 0;
    chain->err_action = -1;
    chain->err_param = -1;
}

sr_status sr_chain_reset(sr_chain_t *chain)
{
    if (chain == NULL)
        return SR_E_ARG;
    chain->n_actions = 0;
    clear_derived(chain);
    return SR_OK;
}

sr_status sr_chain_add(sr_chain_t *chain, const sr_chain_action_t *action)
{
    if (chain == NULL || action == NULL)
        return SR_E_ARG;
    if (chain->n_actions < 0 || chain->n_actions >= SR_MAX_ACTIONS)
        return SR_E_CAPACITY;
    chain->actions[chain->n_actions++] = *action;
    chain->valid = false;
    chain->filled = false;
    return SR_OK;
}

static sr_status fail_at(sr_chain_t *chain, int32_t a, int32_t i, sr_status st)
{
    chain->err_action = a;
    chain->err_param = i;
    return st;
}

/* Merges parameter p into the table entry v of its id. */
static sr_status merge(sr_chain_value_t *v, bool bound_before, const sr_chain_param_t *p)
{
    if (p->is_free) {
        v->lo = fmax(v->lo, p->lo);
        v->hi = fmin(v->hi, p->hi);
        if (v->lo > v->hi)
            return SR_E_RANGE_EMPTY;
        if (bound_before && (v->value < v->lo || v->value > v->hi))
            return SR_E_OUT_OF_RANGE;
        return SR_OK;
    }
    if (bound_before && p->value != v->value)
        return SR_E_CONFLICT;
    if (p->value < v->lo || p->value > v->hi)
        return SR_E_OUT_OF_RANGE;
    v->value = p->value;
    v->is_free = false;
    return SR_OK;
}

static sr_status check_param(const sr_chain_param_t *p)
{
    if (p->id < 0)
        return SR_E_PARAM_ID;
    if (p->is_free) {
        if (!isfinite(p->lo) || !isfinite(p->hi))
            return SR_E_NOT_FINITE;
        if (p->lo > p->hi)
            return SR_E_RANGE;
    } else if (!isfinite(p->value)) {
        return SR_E_NOT_FINITE;
    }
    return SR_OK;
}

sr_status sr_chain_validate(sr_chain_t *chain)
{
    if (chain == NULL)
        return SR_E_ARG;
    clear_derived(chain);
    if (chain->n_actions < 1 || chain->n_actions > SR_MAX_ACTIONS)
        return SR_E_CAPACITY;

    for (int32_t a = 0; a < chain->n_actions; ++a) {
        const sr_chain_action_t *act = &chain->actions[a];
        if (act->n_params < 0 || act->n_params > SR_MAX_PARAMS_PER_ACTION)
            return fail_at(chain, a, -1, SR_E_CAPACITY);
        if (!sr_actions_type_known(act->type))
            return fail_at(chain, a, -1, SR_E_ACTION_TYPE);
        if (act->n_params != sr_actions_n_params(act->type))
            return fail_at(chain, a, -1, SR_E_PARAM_COUNT);
        for (int32_t i = 0; i < act->n_params; ++i) {
            const sr_chain_param_t *p = &act->params[i];
            sr_status st = check_param(p);
            if (st != SR_OK)
                return fail_at(chain, a, i, st);
            int32_t k = 0;
            while (k < chain->n_values && chain->values[k].id != p->id)
                ++k;
            const bool known = k < chain->n_values;
            if (!known) {
                /* n_values <= n_actions * n_params <= SR_MAX_VALUES: no overflow here. */
                chain->values[k] = (sr_chain_value_t){
                    .id = p->id, .is_free = true, .lo = -INFINITY, .hi = INFINITY, .value = 0.0};
                chain->n_values++;
            }
            const bool bound_before = known && !chain->values[k].is_free;
            st = merge(&chain->values[k], bound_before, p);
            if (st != SR_OK)
                return fail_at(chain, a, i, st);
            chain->slot[a][i] = (uint8_t)k;
        }
    }
    int32_t n_free = 0;
    for (int32_t k = 0; k < chain->n_values; ++k)
        n_free += chain->values[k].is_free ? 1 : 0;
    if (n_free > SR_MAX_FREE_PARAMS)
        return SR_E_CAPACITY;
    chain->n_free = n_free;
    chain->valid = true;
    return SR_OK;
}

/* The representative of angle a (mod 2 pi) inside [lo, hi], or the nearer end. */
static double angle_into(double a, double lo, double hi)
{
    const double two_pi = 2.0 * SR_PI;
    const double k = ceil((lo - a) / two_pi);
    const double first = a + k * two_pi; /* smallest representative >= lo */
    if (first <= hi)
        return first;
    /* None inside: compare the angular distances to both ends. */
    const double d_lo = fabs(remainder(a - lo, two_pi));
    const double d_hi = fabs(remainder(a - hi, two_pi));
    return d_lo <= d_hi ? lo : hi;
}

/* First parameter index at which value slot k is used, for its kind, and the type of the
 * action that uses it there. */
static int32_t first_use(const sr_chain_t *chain, int32_t k, int32_t *type)
{
    for (int32_t a = 0; a < chain->n_actions; ++a)
        for (int32_t i = 0; i < chain->actions[a].n_params; ++i)
            if (chain->slot[a][i] == k) {
                *type = chain->actions[a].type;
                return i;
            }
    *type = 0;
    return -1;
}

static bool reach_velocity(int32_t index)
{
    return index == SR_REACH_P_V0_PAN || index == SR_REACH_P_V0_TILT
        || index == SR_REACH_P_V1_PAN || index == SR_REACH_P_V1_TILT;
}

/* The default of a free value in [lo, hi] first used as parameter `index` of a `type`. */
static double default_value(int32_t type, int32_t index, double lo, double hi)
{
    if (type == SR_ACTIONS_REACH) /* a velocity: the arm stops at the way-point */
        return reach_velocity(index) ? fmin(fmax(0.0, lo), hi) : 0.5 * lo + 0.5 * hi;
    return sr_actions_param_is_speed(index) ? hi : 0.5 * lo + 0.5 * hi;
}

static bool slot_free(const sr_chain_t *chain, int32_t a, int32_t i)
{
    return chain->values[chain->slot[a][i]].is_free;
}

static double slot_value(const sr_chain_t *chain, int32_t a, int32_t i)
{
    return chain->values[chain->slot[a][i]].value;
}

sr_status sr_chain_fill(sr_chain_t *chain, int32_t mode)
{
    if (chain == NULL)
        return SR_E_ARG;
    if (!chain->valid)
        return SR_E_LIFECYCLE;
    if (mode != SR_CHAIN_MODE_DEFAULT && mode != SR_CHAIN_MODE_GREEDY &&
        mode != SR_CHAIN_MODE_REFINED)
        return SR_E_MODE;
    chain->mode = mode;

    /* Generic rule, by the first use of each value: a soccer speed goes as fast as its range
     * allows, a reach velocity is 0 clamped into its range (the arm stops at its way-points:
     * the paper's baseline), anything else takes the middle. A range open on one side (only
     * bound uses elsewhere cannot leave that) is impossible here: every free value has at
     * least one finite range. The middle is 0.5 lo + 0.5 hi, not 0.5 (lo + hi): the same
     * bits (halving is exact), but no overflow to inf for a finite range near DBL_MAX
     * (found by test/fuzz/fuzz_plan.c). */
    for (int32_t k = 0; k < chain->n_values; ++k) {
        sr_chain_value_t *v = &chain->values[k];
        if (!v->is_free)
            continue;
        int32_t type;
        const int32_t index = first_use(chain, k, &type);
        v->value = default_value(type, index, v->lo, v->hi);
    }
    /* approachBall followed by dribbleBall: arrive heading from the ball to the dribble's
     * goal, the way the naive controller would line up for the push. */
    for (int32_t a = 0; a + 1 < chain->n_actions; ++a) {
        if (chain->actions[a].type != SR_ACTIONS_APPROACH_BALL
            || chain->actions[a + 1].type != SR_ACTIONS_DRIBBLE_BALL
            || !slot_free(chain, a, SR_ACTIONS_P_PHIG))
            continue;
        const double dx = slot_value(chain, a + 1, SR_ACTIONS_P_XG)
                        - slot_value(chain, a, SR_ACTIONS_P_XG);
        const double dy = slot_value(chain, a + 1, SR_ACTIONS_P_YG)
                        - slot_value(chain, a, SR_ACTIONS_P_YG);
        sr_chain_value_t *v = &chain->values[chain->slot[a][SR_ACTIONS_P_PHIG]];
        if (dx != 0.0 || dy != 0.0)
            v->value = angle_into(atan2(dy, dx), v->lo, v->hi);
    }
    chain->filled = true;
    return SR_OK;
}

sr_status sr_chain_params(const sr_chain_t *chain, int32_t action,
                          double out[SR_MAX_PARAMS_PER_ACTION])
{
    if (chain == NULL || out == NULL)
        return SR_E_ARG;
    if (!chain->filled)
        return SR_E_LIFECYCLE;
    if (action < 0 || action >= chain->n_actions)
        return SR_E_ARG;
    for (int32_t i = 0; i < chain->actions[action].n_params; ++i)
        out[i] = slot_value(chain, action, i);
    return SR_OK;
}
