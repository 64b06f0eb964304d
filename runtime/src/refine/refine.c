/* refine: the optimisers of sr/refine.h and the problem of a chain. */
#include "sr/refine.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "sr/actions.h"

/* ---- options and problems ------------------------------------------------------------ */

sr_status sr_refine_opts_default(sr_refine_opts_t *o)
{
    if (o == NULL)
        return SR_E_ARG;
    *o = (sr_refine_opts_t){
        .strategy = SR_REFINE_COMPASS, .seed = 1, .max_evals = 20000, .deadline_us = 20000,
        .ga_population = 40,
    };
    return SR_OK;
}

sr_status sr_refine_opts_validate(const sr_refine_opts_t *o)
{
    if (o == NULL)
        return SR_E_ARG;
    if ((o->strategy != SR_REFINE_COMPASS && o->strategy != SR_REFINE_GA) || o->max_evals < 1 ||
        o->deadline_us < 1 || o->ga_population < 4 || o->ga_population > SR_REFINE_POP_MAX)
        return SR_E_CONFIG;
    return SR_OK;
}

sr_status sr_refine_problem_validate(const sr_refine_problem_t *p)
{
    if (p == NULL)
        return SR_E_ARG;
    if (p->n_vars < 0 || p->n_vars > SR_REFINE_MAX_VARS || p->n_terms < 1 ||
        p->n_terms > SR_REFINE_MAX_TERMS)
        return SR_E_CAPACITY;
    for (int32_t v = 0; v < p->n_vars; ++v) {
        if (!isfinite(p->lo[v]) || !isfinite(p->hi[v]) || !isfinite(p->x0[v]))
            return SR_E_NOT_FINITE;
        if (!(p->lo[v] <= p->hi[v]) || p->x0[v] < p->lo[v] || p->x0[v] > p->hi[v])
            return SR_E_RANGE;
    }
    for (int32_t t = 0; t < p->n_terms; ++t) {
        const sr_refine_term_t *term = &p->terms[t];
        if (term->model == NULL || term->n_params < 0 ||
            term->n_params > SR_MAX_PARAMS_PER_ACTION ||
            term->n_params != sr_features_n_params(term->model->transform))
            return SR_E_CONFIG;
        for (int32_t i = 0; i < term->n_params; ++i) {
            if (term->var[i] == SR_REFINE_NO_VAR) {
                if (!isfinite(term->params[i]))
                    return SR_E_NOT_FINITE;
            } else if (term->var[i] < 0 || term->var[i] >= p->n_vars) {
                return SR_E_CONFIG;
            }
        }
    }
    return SR_OK;
}

double sr_refine_cost(const sr_refine_problem_t *p, const double *x)
{
    double total = 0.0;
    for (int32_t t = 0; t < p->n_terms; ++t) {
        const sr_refine_term_t *term = &p->terms[t];
        double params[SR_MAX_PARAMS_PER_ACTION];
        for (int32_t i = 0; i < term->n_params; ++i)
            params[i] = term->var[i] == SR_REFINE_NO_VAR ? term->params[i] : x[term->var[i]];
        sr_model_result_t r;
        if (sr_model_predict_one(term->model, params, term->n_params, &r) != SR_OK)
            return INFINITY;
        total += r.duration;
    }
    return total;
}

/* ---- the run: budget, deadline, best so far ------------------------------------------ */

typedef struct {
    const sr_refine_problem_t *p;
    const sr_refine_opts_t *o;
    const sr_clock_t *wall;
    int64_t t0_us;
    int64_t evals;
    bool stop, deadline_hit;
    uint64_t rng;
    double best_x[SR_REFINE_MAX_VARS];
    double best;
} run_t;

/* xorshift64*, seeded through splitmix64 so that nearby seeds give unrelated streams. */
static uint64_t rng_seed(uint64_t seed)
{
    uint64_t z = seed + 0x9e3779b97f4a7c15u;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    z ^= z >> 31;
    return z != 0 ? z : 0x2545f4914f6cdd1du;
}

static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 0x2545f4914f6cdd1du;
}

static double rng_unit(uint64_t *s) /* [0, 1) */
{
    return (double)(rng_next(s) >> 11) * 0x1.0p-53;
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* The deadline is read every 64 evaluations: a clock read costs about as much as one. */
static double evaluate(run_t *r, const double *x)
{
    const double c = sr_refine_cost(r->p, x);
    ++r->evals;
    if (c < r->best) {
        r->best = c;
        memcpy(r->best_x, x, sizeof(double) * (size_t)r->p->n_vars);
    }
    if (r->evals >= r->o->max_evals)
        r->stop = true;
    else if (r->wall != NULL && (r->evals & 63) == 0 &&
             sr_clock_now_us(r->wall) - r->t0_us >= r->o->deadline_us) {
        r->stop = true;
        r->deadline_hit = true;
    }
    return c;
}

/* ---- compass search ---------------------------------------------------------------- */

#define COMPASS_STEP0 0.25    /* first step, a fraction of each range */
#define COMPASS_STEP_MIN 1e-4 /* a start ends when every step is below this fraction */

/* One pattern search from x (overwritten): along each variable in turn, a step up or down
 * that improves is taken at once; a sweep without one halves every step. */
static void compass_from(run_t *r, double *x)
{
    const sr_refine_problem_t *p = r->p;
    const int32_t n = p->n_vars;
    double step[SR_REFINE_MAX_VARS];
    for (int32_t v = 0; v < n; ++v)
        step[v] = COMPASS_STEP0 * (p->hi[v] - p->lo[v]);
    double fx = evaluate(r, x);
    double scale = COMPASS_STEP0;
    while (!r->stop && scale >= COMPASS_STEP_MIN) {
        bool improved = false;
        for (int32_t v = 0; v < n && !r->stop; ++v) {
            if (step[v] <= 0.0)
                continue;
            const double keep = x[v];
            for (int dir = 0; dir < 2 && !r->stop; ++dir) {
                const double cand = clampd(keep + (dir == 0 ? step[v] : -step[v]), p->lo[v],
                                           p->hi[v]);
                if (cand == keep)
                    continue;
                x[v] = cand;
                const double fc = evaluate(r, x);
                if (fc < fx) {
                    fx = fc;
                    improved = true;
                    break;
                }
                x[v] = keep;
            }
        }
        if (!improved) {
            scale *= 0.5;
            for (int32_t v = 0; v < n; ++v)
                step[v] *= 0.5;
        }
    }
}

/* Starts: the given point, then alternately a uniform point of the box and a perturbation
 * of the best so far (within a tenth of each range), until the budget or the deadline. */
static void compass(run_t *r)
{
    const sr_refine_problem_t *p = r->p;
    double x[SR_REFINE_MAX_VARS];
    memcpy(x, p->x0, sizeof(double) * (size_t)p->n_vars);
    for (int64_t start = 0; !r->stop; ++start) {
        if (start > 0) {
            for (int32_t v = 0; v < p->n_vars; ++v) {
                const double w = p->hi[v] - p->lo[v];
                x[v] = (start & 1) ? p->lo[v] + w * rng_unit(&r->rng)
                                   : clampd(r->best_x[v] + 0.2 * w * (rng_unit(&r->rng) - 0.5),
                                            p->lo[v], p->hi[v]);
            }
        }
        compass_from(r, x);
    }
}

/* ---- genetic algorithm ------------------------------------------------------------- */

#define GA_ELITE 2
#define GA_TOURNAMENT 3
#define GA_BLEND 0.5    /* BLX-alpha: a child gene within the parents' span widened by this */
#define GA_MUT_SIGMA 0.1 /* mutation std-dev, a fraction of the range */

static int32_t tournament(run_t *r, const double *fit, int32_t n)
{
    int32_t best = (int32_t)(rng_next(&r->rng) % (uint64_t)n);
    for (int k = 1; k < GA_TOURNAMENT; ++k) {
        const int32_t c = (int32_t)(rng_next(&r->rng) % (uint64_t)n);
        if (fit[c] < fit[best])
            best = c;
    }
    return best;
}

static double gauss(run_t *r) /* Irwin-Hall: the sum of 4 uniforms, unit variance */
{
    double s = 0.0;
    for (int k = 0; k < 4; ++k)
        s += rng_unit(&r->rng);
    return (s - 2.0) * 1.7320508075688772;
}

static void ga(run_t *r, sr_refine_work_t *w)
{
    const sr_refine_problem_t *p = r->p;
    const int32_t n = p->n_vars, np = r->o->ga_population;
    const size_t row = sizeof(double) * (size_t)n;
    for (int32_t i = 0; i < np && !r->stop; ++i) {
        for (int32_t v = 0; v < n; ++v)
            w->pop[i][v] = i == 0 ? p->x0[v]
                                  : p->lo[v] + (p->hi[v] - p->lo[v]) * rng_unit(&r->rng);
        w->fit[i] = evaluate(r, w->pop[i]);
    }
    if (r->stop)
        return;
    const double pmut = 1.0 / (double)(n > 0 ? n : 1);
    while (!r->stop) {
        /* Elites: the best GA_ELITE, by selection without replacement. */
        bool taken[SR_REFINE_POP_MAX] = {false};
        for (int32_t e = 0; e < GA_ELITE; ++e) {
            int32_t b = -1;
            for (int32_t i = 0; i < np; ++i)
                if (!taken[i] && (b < 0 || w->fit[i] < w->fit[b]))
                    b = i;
            taken[b] = true;
            memcpy(w->next[e], w->pop[b], row);
            w->next_fit[e] = w->fit[b];
        }
        int32_t made = GA_ELITE;
        for (; made < np && !r->stop; ++made) {
            const int32_t a = tournament(r, w->fit, np), b = tournament(r, w->fit, np);
            for (int32_t v = 0; v < n; ++v) {
                const double ga_ = w->pop[a][v], gb = w->pop[b][v];
                const double lo = ga_ < gb ? ga_ : gb, hi = ga_ < gb ? gb : ga_;
                const double span = hi - lo;
                double g = lo - GA_BLEND * span + (1.0 + 2.0 * GA_BLEND) * span * rng_unit(&r->rng);
                if (rng_unit(&r->rng) < pmut)
                    g += GA_MUT_SIGMA * (p->hi[v] - p->lo[v]) * gauss(r);
                w->next[made][v] = clampd(g, p->lo[v], p->hi[v]);
            }
            w->next_fit[made] = evaluate(r, w->next[made]);
        }
        if (made < np)
            return; /* stopped mid-generation: the best is recorded already */
        memcpy(w->pop, w->next, sizeof w->pop);
        memcpy(w->fit, w->next_fit, sizeof w->fit);
    }
}

sr_status sr_refine_run(const sr_refine_problem_t *p, const sr_refine_opts_t *o,
                        const sr_clock_t *wall, sr_refine_work_t *w, sr_refine_result_t *res)
{
    if (p == NULL || o == NULL || w == NULL || res == NULL ||
        (wall != NULL && wall->now == NULL))
        return SR_E_ARG;
    sr_status st = sr_refine_opts_validate(o);
    if (st == SR_OK)
        st = sr_refine_problem_validate(p);
    if (st != SR_OK)
        return st;
    run_t r = {.p = p, .o = o, .wall = wall, .rng = rng_seed(o->seed), .best = INFINITY};
    r.t0_us = wall != NULL ? sr_clock_now_us(wall) : 0;
    memcpy(r.best_x, p->x0, sizeof(double) * (size_t)p->n_vars);
    const double c0 = sr_refine_cost(p, p->x0);
    if (p->n_vars == 0) {
        r.best = c0;
        r.evals = 1;
    } else if (o->strategy == SR_REFINE_GA) {
        ga(&r, w);
    } else {
        compass(&r);
    }
    memcpy(res->x, r.best_x, sizeof(double) * (size_t)p->n_vars);
    res->cost = r.best;
    res->cost_x0 = c0;
    res->evals = r.evals;
    res->wall_us = wall != NULL ? sr_clock_now_us(wall) - r.t0_us : 0;
    res->deadline_hit = r.deadline_hit;
    return SR_OK;
}

/* ---- the problem of a chain -------------------------------------------------------- */

sr_status sr_refine_chain(sr_chain_t *chain, int32_t first, const double start[4], int32_t mode,
                          const sr_model_registry_t *models, const sr_refine_opts_t *opts,
                          const sr_clock_t *wall, sr_refine_work_t *work,
                          sr_refine_problem_t *p, sr_refine_result_t *res)
{
    if (chain == NULL || start == NULL || models == NULL || opts == NULL || work == NULL ||
        p == NULL || res == NULL)
        return SR_E_ARG;
    if (!chain->valid || !chain->filled)
        return SR_E_LIFECYCLE;
    if (first < 0 || first >= chain->n_actions)
        return SR_E_ARG;
    memset(res, 0, sizeof *res);
    memset(p, 0, sizeof *p);
    if (mode == SR_CHAIN_MODE_DEFAULT)
        return SR_OK;
    if (mode != SR_CHAIN_MODE_GREEDY && mode != SR_CHAIN_MODE_REFINED)
        return SR_E_MODE;
    const int32_t last = mode == SR_CHAIN_MODE_REFINED ? chain->n_actions - 1 : first;
    if (last - first + 1 > SR_REFINE_MAX_TERMS)
        return SR_E_CAPACITY;

    /* The measured start values, then the variables: the free values the terms use that
     * are not measured, in order of first use. */
    bool measured[SR_MAX_VALUES] = {false};
    double measured_value[SR_MAX_VALUES];
    for (int32_t i = 0; i < SR_ACTIONS_N_START; ++i) {
        const int32_t k = chain->slot[first][i];
        measured[k] = true;
        measured_value[k] = start[i];
    }
    int8_t var_of[SR_MAX_VALUES];
    memset(var_of, SR_REFINE_NO_VAR, sizeof var_of);
    for (int32_t a = first; a <= last; ++a) {
        const sr_chain_action_t *act = &chain->actions[a];
        sr_refine_term_t *t = &p->terms[a - first];
        const sr_status fs = sr_model_find(models, act->type, &t->model);
        if (fs != SR_OK)
            return fs;
        t->n_params = act->n_params;
        for (int32_t i = 0; i < act->n_params; ++i) {
            const int32_t k = chain->slot[a][i];
            const sr_chain_value_t *v = &chain->values[k];
            if (measured[k]) {
                t->params[i] = measured_value[k];
                t->var[i] = SR_REFINE_NO_VAR;
                continue;
            }
            if (v->is_free && var_of[k] == SR_REFINE_NO_VAR) {
                if (p->n_vars >= SR_REFINE_MAX_VARS)
                    return SR_E_CAPACITY;
                const int32_t n = p->n_vars++;
                var_of[k] = (int8_t)n;
                p->lo[n] = v->lo;
                p->hi[n] = v->hi;
                p->x0[n] = clampd(v->value, v->lo, v->hi);
            }
            t->params[i] = v->value;
            t->var[i] = var_of[k];
        }
    }
    p->n_terms = last - first + 1;
    const sr_status rs = sr_refine_run(p, opts, wall, work, res);
    if (rs != SR_OK)
        return rs;
    for (int32_t k = 0; k < chain->n_values; ++k)
        if (var_of[k] != SR_REFINE_NO_VAR)
            chain->values[k].value = res->x[var_of[k]];
    return SR_OK;
}
