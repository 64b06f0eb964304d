/* plan: an anchored plan turned into an executable chain through a domain's binding table
 * (sr/plan.h, docs/runtime.md "Plans"). The Python reference of the same steps is
 * offline/seamless/plan/bindings.py: instantiate(); both give the same chain.
 *
 * Fixed memory: the chain is the caller's, everything else lives in a few bytes of stack.
 * Every index read from the plan is checked before it is used, so any bytes that decode
 * as a plan_t are safe here (test/fuzz/fuzz_plan.c). */
#include "sr/plan.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

_Static_assert(SR_PLAN_MAX_STEPS <= SR_MAX_ACTIONS, "a plan's steps fit a chain");
_Static_assert(SR_MAX_PARAMS_PER_ACTION <= 8, "a step's parameters fit one byte of flags");
_Static_assert(SR_ACTIONS_N_START <= SR_MAX_PARAMS_PER_ACTION, "start parameters");

/* ---- the binding tables ---------------------------------------------------------------- */

sr_status sr_plan_registry_init(sr_plan_registry_t *r, const sr_plan_domain_t *const *domains,
                                int32_t n)
{
    if (r == NULL)
        return SR_E_ARG;
    *r = (sr_plan_registry_t){NULL, 0};
    if (n < 0 || (n > 0 && domains == NULL))
        return SR_E_ARG;
    for (int32_t i = 0; i < n; ++i) {
        const sr_status st = sr_plan_domain_validate(domains[i]);
        if (st != SR_OK)
            return st == SR_E_ARG ? SR_E_CONFIG : st;
        for (int32_t j = 0; j < i; ++j)
            if (domains[j]->id == domains[i]->id)
                return SR_E_CONFIG; /* a plan_t.domain must name one table */
    }
    *r = (sr_plan_registry_t){domains, n};
    return SR_OK;
}

const sr_plan_domain_t *sr_plan_find_domain(const sr_plan_registry_t *r, int32_t id)
{
    if (r == NULL)
        return NULL;
    for (int32_t i = 0; i < r->n_domains; ++i)
        if (r->domains[i]->id == id)
            return r->domains[i];
    return NULL;
}

/* A range of a table: finite (the generator writes no infinities) and not empty. */
static sr_status check_range(double lo, double hi)
{
    if (!isfinite(lo) || !isfinite(hi))
        return SR_E_NOT_FINITE;
    return lo <= hi ? SR_OK : SR_E_RANGE;
}

static bool is_coord(int32_t c)
{
    return c >= 0 && c < SR_PLAN_N_COORDS;
}

/* Rule i of an operator with a controller. */
static sr_status check_param_rule(const sr_plan_operator_t *op, int32_t i)
{
    const sr_plan_param_rule_t *r = &op->params[i];
    const bool has_arg = r->arg >= 0 && r->arg < op->arity;
    if (r->at_end != 0 && r->at_end != 1)
        return SR_E_CONFIG;
    if (r->at_end && !isfinite(r->end_value))
        return SR_E_NOT_FINITE;
    switch (r->source) {
    case SR_PLAN_SRC_MEASURED:
        /* sr_actions_start_params gives the start (x, y, phi, vtra) only. */
        return i < SR_ACTIONS_N_START && !r->at_end ? SR_OK : SR_E_CONFIG;
    case SR_PLAN_SRC_ARG:
        return has_arg && is_coord(r->coord) ? SR_OK : SR_E_CONFIG;
    case SR_PLAN_SRC_FREE:
        if (r->arg != -1 && !(has_arg && is_coord(r->coord)))
            return SR_E_CONFIG;
        return check_range(r->lo, r->hi);
    case SR_PLAN_SRC_CONST:
        return isfinite(r->value) ? SR_OK : SR_E_NOT_FINITE;
    default:
        return SR_E_CONFIG;
    }
}

static sr_status check_operator(const sr_plan_domain_t *d, const sr_plan_operator_t *op)
{
    if (op->name == NULL)
        return SR_E_CONFIG;
    if (op->action_type != 0 && !sr_actions_type_known(op->action_type))
        return SR_E_ACTION_TYPE;
    if (op->arity < 0 || op->arity > SR_PLAN_MAX_ARGS || op->n_params < 0 ||
        op->n_params > SR_MAX_PARAMS_PER_ACTION)
        return SR_E_CAPACITY;
    if (op->n_params != sr_actions_n_params(op->action_type))
        return SR_E_PARAM_COUNT;
    for (int32_t j = 0; j < op->arity; ++j)
        if (op->arg_kind[j] < 0 || op->arg_kind[j] >= d->n_kinds)
            return SR_E_CONFIG;
    for (int32_t i = 0; i < op->n_params; ++i) {
        const sr_status st = check_param_rule(op, i);
        if (st != SR_OK)
            return st;
    }
    return SR_OK;
}

/* A link rule constrains the producer's end state (SR_ACTIONS_N_START..) and hands parts
 * of it to the consumer's start (..SR_ACTIONS_N_START - 1), as the generator requires;
 * which operator produces is the plan's business, so producer indices are only checked
 * against the largest action here and against the producer in sr_plan_instantiate. */
static sr_status check_link_rule(const sr_plan_domain_t *d, const sr_plan_link_rule_t *lr)
{
    if (lr->precondition == NULL || lr->consumer_op < 0 || lr->consumer_op >= d->n_ops)
        return SR_E_CONFIG;
    const sr_plan_operator_t *cons = &d->ops[lr->consumer_op];
    if (lr->n_ranges < 0 || lr->n_ranges > SR_PLAN_MAX_RANGES || lr->n_shared < 0 ||
        lr->n_shared > SR_PLAN_MAX_SHARED)
        return SR_E_CAPACITY;
    for (int32_t j = 0; j < lr->n_ranges; ++j) {
        if (lr->range_param[j] < SR_ACTIONS_N_START ||
            lr->range_param[j] >= SR_MAX_PARAMS_PER_ACTION)
            return SR_E_CONFIG;
        if (lr->range_arg[j] != -1 &&
            !(lr->range_arg[j] >= 0 && lr->range_arg[j] < cons->arity &&
              is_coord(lr->range_coord[j])))
            return SR_E_CONFIG;
        const sr_status st = check_range(lr->lo[j], lr->hi[j]);
        if (st != SR_OK)
            return st;
    }
    if (lr->n_shared > 0 && cons->action_type == 0)
        return SR_E_CONFIG; /* nothing to share with */
    for (int32_t j = 0; j < lr->n_shared; ++j) {
        if (lr->shared_producer[j] < SR_ACTIONS_N_START ||
            lr->shared_producer[j] >= SR_MAX_PARAMS_PER_ACTION ||
            lr->shared_consumer[j] < 0 || lr->shared_consumer[j] >= SR_ACTIONS_N_START ||
            lr->shared_consumer[j] >= cons->n_params)
            return SR_E_CONFIG;
    }
    return SR_OK;
}

sr_status sr_plan_domain_validate(const sr_plan_domain_t *d)
{
    if (d == NULL)
        return SR_E_ARG;
    if (d->abi != SR_PLAN_ABI)
        return SR_E_PLAN_DOMAIN;
    if (d->n_kinds < 0 || d->n_ops < 0 || d->n_links < 0)
        return SR_E_CAPACITY;
    if (d->name == NULL || (d->n_kinds > 0 && d->kind_names == NULL) ||
        (d->n_ops > 0 && d->ops == NULL) || (d->n_links > 0 && d->links == NULL))
        return SR_E_CONFIG;
    for (int32_t i = 0; i < d->n_kinds; ++i)
        if (d->kind_names[i] == NULL)
            return SR_E_CONFIG;
    for (int32_t i = 0; i < d->n_ops; ++i) {
        const sr_status st = check_operator(d, &d->ops[i]);
        if (st != SR_OK)
            return st;
    }
    for (int32_t i = 0; i < d->n_links; ++i) {
        const sr_status st = check_link_rule(d, &d->links[i]);
        if (st != SR_OK)
            return st;
    }
    return SR_OK;
}

/* ---- instantiation --------------------------------------------------------------------- */

typedef struct {
    const sr_plan_t *plan;
    const sr_plan_domain_t *dom;
    sr_chain_t *chain;
    sr_plan_error_t *err;
    uint8_t pending[SR_PLAN_MAX_STEPS]; /* bit i: measured start i of a later step, unshared */
    uint8_t shared[SR_PLAN_MAX_STEPS];  /* bit i: parameter i took its id from a link */
} inst_t;

static sr_status fail(sr_plan_error_t *err, int32_t step, int32_t link, sr_status st)
{
    err->step = step;
    err->link = link;
    return st;
}

static sr_chain_param_t bound(int32_t id, double v)
{
    return (sr_chain_param_t){.id = id, .is_free = false, .value = v, .lo = v, .hi = v};
}

static sr_chain_param_t free_in(int32_t id, double lo, double hi)
{
    return (sr_chain_param_t){.id = id, .is_free = true, .value = 0.0, .lo = lo, .hi = hi};
}

static bool state_finite(const sr_actions_state_t *s)
{
    return isfinite(s->x) && isfinite(s->y) && isfinite(s->phi) && isfinite(s->v) &&
           isfinite(s->omega) && isfinite(s->ball_x) && isfinite(s->ball_y);
}

/* Coordinate `coord` of the symbol of argument `arg` of step k; both checked already. */
static double arg_coord(const sr_plan_t *p, int32_t k, int32_t arg, int32_t coord)
{
    return p->symbols[p->steps[k - 1].args[arg]].coord[coord];
}

/* Step k (1-based): its operator, arguments, and the action with every parameter's id,
 * value or range from the operator's rules. */
static sr_status build_step(inst_t *t, int32_t k, const sr_actions_state_t *s)
{
    const sr_plan_t *p = t->plan;
    const sr_plan_step_t *st = &p->steps[k - 1];
    if (st->op < 0 || st->op >= t->dom->n_ops)
        return fail(t->err, k, -1, SR_E_PLAN_OPERATOR);
    const sr_plan_operator_t *op = &t->dom->ops[st->op];
    if (op->action_type == 0)
        return fail(t->err, k, -1, SR_E_NO_CONTROLLER);
    if (st->n_args < 0 || st->n_args > SR_PLAN_MAX_ARGS)
        return fail(t->err, k, -1, SR_E_CAPACITY);
    if (st->n_args != op->arity)
        return fail(t->err, k, -1, SR_E_PLAN_ARITY);
    for (int32_t j = 0; j < st->n_args; ++j) {
        const int32_t a = st->args[j];
        if (a < 0 || a >= p->n_symbols || p->symbols[a].kind != op->arg_kind[j])
            return fail(t->err, k, -1, SR_E_PLAN_SYMBOL);
    }
    double start[SR_ACTIONS_N_START] = {0.0};
    if (k == 1) {
        const sr_status ss = sr_actions_start_params(op->action_type, s, start);
        if (ss != SR_OK)
            return fail(t->err, k, -1, ss);
    }
    sr_chain_action_t *act = &t->chain->actions[k - 1];
    act->type = op->action_type;
    act->n_params = op->n_params;
    for (int32_t i = 0; i < op->n_params; ++i) {
        const sr_plan_param_rule_t *r = &op->params[i];
        const int32_t id = k * SR_MAX_PARAMS_PER_ACTION + i;
        /* Only ARG and FREE read an argument (validated for those two alone). */
        const bool reads_arg = r->source == SR_PLAN_SRC_ARG
                            || (r->source == SR_PLAN_SRC_FREE && r->arg >= 0);
        const double c = reads_arg ? arg_coord(p, k, r->arg, r->coord) : 0.0;
        sr_chain_param_t *q = &act->params[i];
        if (r->at_end && k == p->n_steps) {
            *q = bound(id, r->end_value);
        } else if (r->source == SR_PLAN_SRC_MEASURED) {
            if (k == 1) {
                *q = bound(id, start[i]);
            } else {
                /* A later step starts where its producer ends: a link must share it. */
                *q = free_in(id, -INFINITY, INFINITY);
                t->pending[k - 1] = (uint8_t)(t->pending[k - 1] | (1u << i));
            }
        } else if (r->source == SR_PLAN_SRC_ARG) {
            *q = bound(id, c);
        } else if (r->source == SR_PLAN_SRC_CONST) {
            *q = bound(id, r->value);
        } else {
            *q = free_in(id, r->lo + c, r->hi + c);
        }
    }
    return SR_OK;
}

static bool rule_names(const sr_plan_link_rule_t *lr, int32_t param)
{
    for (int32_t j = 0; j < lr->n_ranges; ++j)
        if (lr->range_param[j] == param)
            return true;
    return false;
}

/* Link l on its own: counts, order, precondition, and the message's ranges. */
static sr_status check_link(inst_t *t, int32_t l)
{
    const sr_plan_t *p = t->plan;
    const sr_plan_link_t *lk = &p->links[l];
    if (lk->n_ranges < 0 || lk->n_ranges > SR_PLAN_MAX_RANGES)
        return fail(t->err, 0, l, SR_E_CAPACITY);
    if (lk->consumer < 1 || lk->consumer > p->n_steps || lk->producer < 0 ||
        lk->producer >= lk->consumer)
        return fail(t->err, 0, l, SR_E_PLAN_LINK);
    if (lk->precondition < 0 || lk->precondition >= t->dom->n_links)
        return fail(t->err, 0, l, SR_E_PLAN_LINK);
    const sr_plan_link_rule_t *lr = &t->dom->links[lk->precondition];
    if (lr->consumer_op != p->steps[lk->consumer - 1].op)
        return fail(t->err, 0, l, SR_E_PLAN_LINK);
    if (lk->producer == 0)
        /* The initial state is no action: nothing to narrow, nothing to share. */
        return lk->n_ranges == 0 ? SR_OK : fail(t->err, 0, l, SR_E_PLAN_LINK);
    const int32_t np = t->dom->ops[p->steps[lk->producer - 1].op].n_params;
    for (int32_t j = 0; j < lr->n_ranges; ++j)
        if (lr->range_param[j] >= np)
            return fail(t->err, 0, l, SR_E_PLAN_LINK);
    for (int32_t j = 0; j < lr->n_shared; ++j)
        if (lr->shared_producer[j] >= np)
            return fail(t->err, 0, l, SR_E_PLAN_LINK);
    for (int32_t j = 0; j < lk->n_ranges; ++j) {
        if (!rule_names(lr, lk->param[j]))
            return fail(t->err, 0, l, SR_E_PLAN_LINK);
        if (!isfinite(lk->lo[j]) || !isfinite(lk->hi[j]))
            return fail(t->err, 0, l, SR_E_NOT_FINITE);
        if (lk->lo[j] > lk->hi[j])
            return fail(t->err, 0, l, SR_E_RANGE);
    }
    return SR_OK;
}

/* Narrows the producer's parameter q to [lo, hi]: a free one to the intersection, a bound
 * one must lie inside. */
static sr_status narrow(sr_chain_param_t *q, double lo, double hi)
{
    if (!q->is_free)
        return q->value >= lo && q->value <= hi ? SR_OK : SR_E_OUT_OF_RANGE;
    q->lo = fmax(q->lo, lo);
    q->hi = fmin(q->hi, hi);
    return q->lo <= q->hi ? SR_OK : SR_E_RANGE_EMPTY;
}

/* Link l (checked): the table's ranges (relative ones from the consumer's argument) and
 * the message's on the producer's end state, then the shared parameters. */
static sr_status apply_link(inst_t *t, int32_t l)
{
    const sr_plan_t *p = t->plan;
    const sr_plan_link_t *lk = &p->links[l];
    if (lk->producer == 0)
        return SR_OK;
    const sr_plan_link_rule_t *lr = &t->dom->links[lk->precondition];
    sr_chain_action_t *prod = &t->chain->actions[lk->producer - 1];
    sr_chain_action_t *cons = &t->chain->actions[lk->consumer - 1];
    for (int32_t j = 0; j < lr->n_ranges; ++j) {
        const double c = lr->range_arg[j] >= 0
                             ? arg_coord(p, lk->consumer, lr->range_arg[j], lr->range_coord[j])
                             : 0.0;
        const sr_status st = narrow(&prod->params[lr->range_param[j]], lr->lo[j] + c,
                                    lr->hi[j] + c);
        if (st != SR_OK)
            return fail(t->err, lk->producer, l, st);
    }
    for (int32_t j = 0; j < lk->n_ranges; ++j) {
        const sr_status st = narrow(&prod->params[lk->param[j]], lk->lo[j], lk->hi[j]);
        if (st != SR_OK)
            return fail(t->err, lk->producer, l, st);
    }
    for (int32_t j = 0; j < lr->n_shared; ++j) {
        const int32_t pi = lr->shared_producer[j], ci = lr->shared_consumer[j];
        const uint8_t bit = (uint8_t)(1u << ci);
        const sr_chain_param_t *src = &prod->params[pi];
        if (t->shared[lk->consumer - 1] & bit) {
            /* Shared twice: fine if it is the same value (the same id). */
            if (cons->params[ci].id != src->id)
                return fail(t->err, lk->consumer, l, SR_E_PLAN_LINK);
            continue;
        }
        /* One id, as in the Python reference's one object: the consumer's start is the
         * producer's end (free with its range, or bound to its value). */
        cons->params[ci] = *src;
        t->shared[lk->consumer - 1] = (uint8_t)(t->shared[lk->consumer - 1] | bit);
        t->pending[lk->consumer - 1] = (uint8_t)(t->pending[lk->consumer - 1] & ~bit);
    }
    return SR_OK;
}

/* A range cut into a producer after its end was copied to a consumer narrowed only the
 * producer's copy: give every parameter of an id the intersection over the id, so each
 * action's ranges read the same as the Python reference's (sr_chain_validate would
 * intersect them anyway). Copies of one id are all free or all bound. */
static void share_ranges(sr_chain_t *c)
{
    for (int32_t a = 0; a < c->n_actions; ++a) {
        for (int32_t i = 0; i < c->actions[a].n_params; ++i) {
            sr_chain_param_t *q = &c->actions[a].params[i];
            if (!q->is_free)
                continue;
            for (int32_t b = 0; b < c->n_actions; ++b) {
                for (int32_t j = 0; j < c->actions[b].n_params; ++j) {
                    const sr_chain_param_t *o = &c->actions[b].params[j];
                    if (o->id == q->id && o->is_free) {
                        q->lo = fmax(q->lo, o->lo);
                        q->hi = fmin(q->hi, o->hi);
                    }
                }
            }
        }
    }
}

sr_status sr_plan_instantiate(const sr_plan_registry_t *r, const sr_plan_t *plan,
                              const sr_actions_state_t *s, sr_chain_t *chain,
                              sr_plan_error_t *err)
{
    if (err != NULL)
        *err = (sr_plan_error_t){0, -1};
    if (r == NULL || plan == NULL || s == NULL || chain == NULL || err == NULL)
        return SR_E_ARG;
    sr_chain_reset(chain);
    if (plan->abi != SR_PLAN_ABI)
        return SR_E_PLAN_DOMAIN;
    /* The registry validated its tables once (sr_plan_registry_init). */
    const sr_plan_domain_t *dom = sr_plan_find_domain(r, plan->domain);
    if (dom == NULL)
        return SR_E_PLAN_DOMAIN;
    if (plan->n_symbols < 0 || plan->n_symbols > SR_PLAN_MAX_SYMBOLS || plan->n_steps < 1 ||
        plan->n_steps > SR_PLAN_MAX_STEPS || plan->n_links < 0 ||
        plan->n_links > SR_PLAN_MAX_LINKS)
        return SR_E_CAPACITY;
    if (!state_finite(s))
        return SR_E_NOT_FINITE;
    for (int32_t i = 0; i < plan->n_symbols; ++i)
        for (int32_t c = 0; c < SR_PLAN_N_COORDS; ++c)
            if (!isfinite(plan->symbols[i].coord[c]))
                return SR_E_NOT_FINITE;

    inst_t t = {.plan = plan, .dom = dom, .chain = chain, .err = err};
    chain->n_actions = plan->n_steps;
    for (int32_t k = 1; k <= plan->n_steps; ++k) {
        const sr_status st = build_step(&t, k, s);
        if (st != SR_OK) {
            sr_chain_reset(chain);
            return st;
        }
    }
    sr_status st = SR_OK;
    for (int32_t l = 0; l < plan->n_links && st == SR_OK; ++l)
        st = check_link(&t, l);
    for (int32_t l = 0; l < plan->n_links && st == SR_OK; ++l)
        st = apply_link(&t, l);
    for (int32_t k = 2; k <= plan->n_steps && st == SR_OK; ++k)
        if (t.pending[k - 1] != 0)
            st = fail(err, k, -1, SR_E_PLAN_LINK);
    if (st != SR_OK) {
        sr_chain_reset(chain);
        return st;
    }
    share_ranges(chain);
    st = sr_chain_validate(chain);
    if (st != SR_OK)
        return fail(err, chain->err_action >= 0 ? chain->err_action + 1 : 0, -1, st);
    return SR_OK;
}
