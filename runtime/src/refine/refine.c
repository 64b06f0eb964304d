/* refine: the optimisers of sr/refine.h and the problem of a chain. */
#include "sr/refine.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "sr/actions.h"
#include "sr/reach.h"

_Static_assert(SR_REACH_N_START == SR_ACTIONS_N_START, "the measured start of every action");

/* ---- options and problems ------------------------------------------------------------ */

sr_status sr_refine_opts_default(sr_refine_opts_t *o)
{
    if (o == NULL)
        return SR_E_ARG;
    *o = (sr_refine_opts_t){
        .strategy = SR_REFINE_COMPASS, .seed = 1, .max_evals = 3000, .deadline_us = 5000,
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

/* One term's predicted duration at x; +inf when it cannot be predicted. */
static double term_cost(const sr_refine_term_t *term, const double *x)
{
    double params[SR_MAX_PARAMS_PER_ACTION];
    for (int32_t i = 0; i < term->n_params; ++i)
        params[i] = term->var[i] == SR_REFINE_NO_VAR ? term->params[i] : x[term->var[i]];
    sr_model_result_t res;
    if (sr_model_predict_one(term->model, params, term->n_params, &res) != SR_OK)
        return INFINITY;
    return res.duration;
}

double sr_refine_cost(const sr_refine_problem_t *p, const double *x)
{
    double total = 0.0;
    for (int32_t t = 0; t < p->n_terms; ++t) {
        const double d = term_cost(&p->terms[t], x);
        if (isinf(d))
            return INFINITY;
        total += d;
    }
    return total;
}

/* ---- the run: budget, deadline, best so far ------------------------------------------ */

#define TWO_PI 0x1.921fb54442d18p+2 /* twice the double nearest pi, exactly */

typedef struct {
    const sr_refine_problem_t *p;
    const sr_refine_opts_t *o;
    const sr_clock_t *wall;
    int64_t t0_us;
    int64_t preds, budget;          /* model predictions made, and allowed */
    int64_t next_check, check_every; /* the deadline is read when preds passes next_check */
    bool stop, deadline_hit;
    uint64_t rng;
    uint32_t var_terms[SR_REFINE_MAX_VARS]; /* bit t: term t uses the variable */
    int32_t var_n_terms[SR_REFINE_MAX_VARS];
    bool periodic[SR_REFINE_MAX_VARS];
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

/* A value for variable v: a periodic one wrapped into [lo, lo + 2 pi) (then clamped, for a
 * range a few ulps short of a turn), any other clamped into [lo, hi]. */
static double put_var(const run_t *r, int32_t v, double val)
{
    const double lo = r->p->lo[v], hi = r->p->hi[v];
    if (r->periodic[v] && (val < lo || val > hi)) {
        if (val >= lo - TWO_PI && val < lo)
            val += TWO_PI;
        else if (val > hi && val < lo + 2.0 * TWO_PI)
            val -= TWO_PI;
        else if (isfinite(val)) {
            val = lo + fmod(val - lo, TWO_PI);
            if (val < lo)
                val += TWO_PI;
        }
    }
    return clampd(val, lo, hi);
}

/* Which terms use each variable, and which variables are periodic: a full turn of range
 * and only ever a heading (phi, phig) of a soccer action's pose transform, whose features
 * see the angle through wraps and sin/cos alone (sr/features.h). Other actions' parameters
 * (the arm's reach velocities) are never wrapped, whatever their range. */
static void run_index(run_t *r)
{
    const sr_refine_problem_t *p = r->p;
    for (int32_t v = 0; v < p->n_vars; ++v) {
        r->var_terms[v] = 0;
        r->var_n_terms[v] = 0;
        r->periodic[v] = p->hi[v] - p->lo[v] >= TWO_PI;
    }
    for (int32_t t = 0; t < p->n_terms; ++t) {
        const sr_refine_term_t *term = &p->terms[t];
        const int32_t kind = term->model->transform;
        const bool pose = kind == SR_FEATURES_POSE_TO_POSE || kind == SR_FEATURES_LEAD_POSE_50CM ||
                          kind == SR_FEATURES_LEAD_POSE_30CM;
        for (int32_t i = 0; i < term->n_params; ++i) {
            const int32_t v = term->var[i];
            if (v == SR_REFINE_NO_VAR)
                continue;
            if ((r->var_terms[v] & (1u << t)) == 0) {
                r->var_terms[v] |= 1u << t;
                ++r->var_n_terms[v];
            }
            if (!pose || !sr_actions_param_is_heading(term->model->action_type, i))
                r->periodic[v] = false;
        }
    }
    for (int32_t v = 0; v < p->n_vars; ++v)
        if (r->var_n_terms[v] == 0)
            r->periodic[v] = false;
}

/* Counts k predictions against the budget; the deadline is read every 64 evaluations'
 * worth of them (a clock read costs about as much as one prediction). */
static void charge(run_t *r, int64_t k)
{
    r->preds += k;
    if (r->preds >= r->budget) {
        r->stop = true;
    } else if (r->wall != NULL && r->preds >= r->next_check) {
        r->next_check = r->preds + r->check_every;
        if (sr_clock_now_us(r->wall) - r->t0_us >= r->o->deadline_us) {
            r->stop = true;
            r->deadline_hit = true;
        }
    }
}

/* The sum in term order from 0.0, as sr_refine_cost adds: the same bits. */
static double sum_terms(const double *tc, int32_t n)
{
    double total = 0.0;
    for (int32_t t = 0; t < n; ++t)
        total += tc[t];
    return total;
}

static double record(run_t *r, const double *x, double c)
{
    if (c < r->best) {
        r->best = c;
        memcpy(r->best_x, x, sizeof(double) * (size_t)r->p->n_vars);
    }
    return c;
}

/* The cost at x, every term predicted; tc (may be NULL) receives the terms' values. */
static double evaluate_all(run_t *r, const double *x, double *tc)
{
    double own[SR_REFINE_MAX_TERMS];
    double *out = tc != NULL ? tc : own;
    for (int32_t t = 0; t < r->p->n_terms; ++t)
        out[t] = term_cost(&r->p->terms[t], x);
    const double c = record(r, x, sum_terms(out, r->p->n_terms));
    charge(r, r->p->n_terms);
    return c;
}

static double evaluate(run_t *r, const double *x)
{
    return evaluate_all(r, x, NULL);
}

/* The cost at x after a change of variable v alone from the point whose terms are tc:
 * only the terms using v are predicted again, into tc_new. */
static double evaluate_move(run_t *r, const double *x, int32_t v, const double *tc,
                            double *tc_new)
{
    const uint32_t uses = r->var_terms[v];
    for (int32_t t = 0; t < r->p->n_terms; ++t)
        tc_new[t] = (uses >> t) & 1u ? term_cost(&r->p->terms[t], x) : tc[t];
    const double c = record(r, x, sum_terms(tc_new, r->p->n_terms));
    charge(r, r->var_n_terms[v]);
    return c;
}

/* ---- compass search ---------------------------------------------------------------- */

#define COMPASS_STEP0 0.25    /* first step of a start, a fraction of each range */
#define COMPASS_STEP_MIN 1e-4 /* a start ends when every step is below this fraction */
#define COMPASS_PERTURB 0.2   /* a perturbed start: the best within this fraction of a range */
#define COMPASS_ARCHIVE 8     /* distinct local optima kept for recombination (<= POP_MAX) */
#define COMPASS_SAME 1e-3     /* optima this close, a fraction of each range, are one */
#define COMPASS_STEP_MIXED 0.05 /* first step from a recombined point, a fraction of a range */

_Static_assert(COMPASS_ARCHIVE <= SR_REFINE_POP_MAX, "the archive lives in the GA's rows");
_Static_assert(COMPASS_ARCHIVE <= 256, "candidate indices are bytes");

/* One pattern search from x (overwritten) with first steps step0 (NULL: COMPASS_STEP0 of
 * each range): along each variable in turn, a step up or down; one that improves is taken
 * and doubled while that keeps improving (the optima of model trees sit at the edges of
 * their pieces, often far off); a sweep without an improvement halves every step, until all
 * are below COMPASS_STEP_MIN of their range. A move re-predicts the terms of its variable
 * only. Returns the cost at x. */
static double compass_from(run_t *r, double *x, const double *step0)
{
    const sr_refine_problem_t *p = r->p;
    const int32_t n = p->n_vars;
    const size_t tbytes = sizeof(double) * (size_t)p->n_terms;
    double step[SR_REFINE_MAX_VARS], stop_at[SR_REFINE_MAX_VARS];
    for (int32_t v = 0; v < n; ++v) {
        const double range = p->hi[v] - p->lo[v];
        step[v] = r->var_n_terms[v] == 0 ? 0.0
                  : step0 != NULL        ? step0[v]
                                         : COMPASS_STEP0 * range;
        stop_at[v] = COMPASS_STEP_MIN * range;
    }
    double tc[SR_REFINE_MAX_TERMS], tc_new[SR_REFINE_MAX_TERMS];
    double fx = evaluate_all(r, x, tc);
    bool wide = true;
    while (!r->stop && wide) {
        bool improved = false;
        for (int32_t v = 0; v < n && !r->stop; ++v) {
            if (step[v] <= stop_at[v])
                continue;
            for (int dir = 0; dir < 2 && !r->stop; ++dir) {
                double s = dir == 0 ? step[v] : -step[v];
                bool moved = false;
                while (!r->stop) {
                    const double keep = x[v];
                    const double cand = put_var(r, v, keep + s);
                    if (cand == keep)
                        break;
                    x[v] = cand;
                    const double fc = evaluate_move(r, x, v, tc, tc_new);
                    if (!(fc < fx)) {
                        x[v] = keep;
                        break;
                    }
                    fx = fc;
                    memcpy(tc, tc_new, tbytes);
                    moved = true;
                    s *= 2.0;
                }
                if (moved) {
                    improved = true;
                    break;
                }
            }
        }
        if (!improved) {
            wide = false;
            for (int32_t v = 0; v < n; ++v) {
                step[v] *= 0.5;
                wide = wide || step[v] > stop_at[v];
            }
        }
    }
    return fx;
}

/* ---- recombination of local optima --------------------------------------------------- */

/* Blocks: the variables used by the same set of terms (a chain of actions: the values of
 * one hand-over). A term on one block is unary, on two an edge. When the edges make the
 * blocks a forest, the best combination of blocks taken from several points is found
 * exactly by min-sum dynamic programming, leaves first. */
typedef struct {
    int32_t n_blocks;
    int8_t first[SR_REFINE_MAX_VARS + 1]; /* block b's variables: vars[first[b]..first[b+1]) */
    int8_t vars[SR_REFINE_MAX_VARS];
    int8_t order[SR_REFINE_MAX_VARS];  /* children before parents */
    int8_t parent[SR_REFINE_MAX_VARS]; /* -1: a root */
    uint16_t unary[SR_REFINE_MAX_VARS]; /* terms on the block alone (bit t) */
    uint16_t edge[SR_REFINE_MAX_VARS];  /* terms on the block and its parent */
    int8_t n_unary[SR_REFINE_MAX_VARS], n_edge[SR_REFINE_MAX_VARS];
} forest_t; /* small (a few arrays of SR_REFINE_MAX_TERMS): it lives on the stack of a run */

_Static_assert(SR_REFINE_MAX_TERMS <= 16, "term sets are 16-bit masks");
_Static_assert(SR_REFINE_MAX_VARS <= 127, "variable and block indices are bytes");

static int32_t count_bits(uint32_t m)
{
    int32_t n = 0;
    for (; m != 0; m &= m - 1)
        ++n;
    return n;
}

/* The blocks and their forest; false without one, or with a single block. */
static bool forest_plan(const run_t *r, forest_t *f)
{
    const sr_refine_problem_t *p = r->p;
    uint32_t mask[SR_REFINE_MAX_VARS];
    f->n_blocks = 0;
    for (int32_t v = 0; v < p->n_vars; ++v) {
        if (r->var_terms[v] == 0)
            continue;
        int32_t b = 0;
        while (b < f->n_blocks && mask[b] != r->var_terms[v])
            ++b;
        if (b == f->n_blocks) {
            mask[b] = r->var_terms[v];
            f->unary[b] = f->edge[b] = 0;
            f->n_unary[b] = f->n_edge[b] = 0;
            f->parent[b] = -1;
            ++f->n_blocks;
        }
    }
    int32_t at = 0; /* the variables in block order */
    for (int32_t b = 0; b < f->n_blocks; ++b) {
        f->first[b] = (int8_t)at;
        for (int32_t v = 0; v < p->n_vars; ++v)
            if (r->var_terms[v] == mask[b])
                f->vars[at++] = (int8_t)v;
    }
    f->first[f->n_blocks] = (int8_t)at;
    if (f->n_blocks < 2)
        return false;
    uint32_t adj[SR_REFINE_MAX_VARS] = {0};
    int32_t ends[SR_REFINE_MAX_TERMS][2];
    for (int32_t t = 0; t < p->n_terms; ++t) {
        int32_t k = 0;
        ends[t][0] = ends[t][1] = -1;
        for (int32_t b = 0; b < f->n_blocks; ++b) {
            if ((mask[b] >> t) & 1u) {
                if (k == 2)
                    return false; /* a term on three blocks */
                ends[t][k++] = b;
            }
        }
        if (k == 1) {
            f->unary[ends[t][0]] = (uint16_t)(f->unary[ends[t][0]] | (1u << t));
            ++f->n_unary[ends[t][0]];
        } else if (k == 2) {
            adj[ends[t][0]] |= 1u << ends[t][1];
            adj[ends[t][1]] |= 1u << ends[t][0];
        }
    }
    bool gone[SR_REFINE_MAX_VARS] = {false};
    for (int32_t k = 0; k < f->n_blocks; ++k) { /* peel leaves */
        int32_t b = 0;
        while (b < f->n_blocks && (gone[b] || count_bits(adj[b]) > 1))
            ++b;
        if (b == f->n_blocks)
            return false; /* a cycle */
        gone[b] = true;
        f->order[k] = (int8_t)b;
        if (adj[b] != 0) {
            int32_t c = 0;
            while (((adj[b] >> c) & 1u) == 0)
                ++c;
            f->parent[b] = (int8_t)c;
            adj[c] &= ~(1u << b);
            adj[b] = 0;
        }
    }
    for (int32_t t = 0; t < p->n_terms; ++t) {
        if (ends[t][1] < 0)
            continue;
        const int32_t a = ends[t][0], b = ends[t][1];
        const int32_t child = f->parent[a] == b ? a : b;
        f->edge[child] = (uint16_t)(f->edge[child] | (1u << t));
        ++f->n_edge[child];
    }
    return true;
}

static void block_take(const forest_t *f, int32_t b, const double *from, double *x)
{
    for (int32_t i = f->first[b]; i < f->first[b + 1]; ++i)
        x[f->vars[i]] = from[f->vars[i]];
}

static double terms_at(const run_t *r, uint32_t terms, const double *x)
{
    double c = 0.0;
    for (int32_t t = 0; terms != 0; ++t, terms >>= 1)
        if (terms & 1u)
            c += term_cost(&r->p->terms[t], x);
    return c;
}

/* The least cost over the combinations of blocks taken from the m archived points
 * (w->pop, m <= COMPASS_ARCHIVE), into x; false if it is one of them, or if stopped. The
 * tables live in w->next: next[candidate][block], a block's cost with its subtree's. */
static bool recombine(run_t *r, const forest_t *f, sr_refine_work_t *w, int32_t m, double *x)
{
    uint8_t arg[SR_REFINE_MAX_VARS][COMPASS_ARCHIVE];
    int32_t choice[SR_REFINE_MAX_VARS];
    memcpy(x, r->best_x, sizeof(double) * (size_t)r->p->n_vars);
    for (int32_t b = 0; b < f->n_blocks; ++b) {
        for (int32_t c = 0; c < m; ++c) {
            double v = 0.0;
            if (f->n_unary[b] > 0) {
                block_take(f, b, w->pop[c], x);
                v = terms_at(r, f->unary[b], x);
                charge(r, f->n_unary[b]);
            }
            w->next[c][b] = v;
        }
    }
    for (int32_t k = 0; k < f->n_blocks; ++k) {
        const int32_t b = f->order[k], pa = f->parent[b];
        if (pa < 0)
            continue;
        for (int32_t cp = 0; cp < m; ++cp) {
            block_take(f, pa, w->pop[cp], x);
            double best = INFINITY;
            int32_t at = 0;
            for (int32_t cb = 0; cb < m; ++cb) {
                block_take(f, b, w->pop[cb], x);
                const double v = w->next[cb][b] + terms_at(r, f->edge[b], x);
                charge(r, f->n_edge[b]); /* at most n_terms at a time: the budget is exact */
                if (r->stop)
                    return false;
                if (v < best) {
                    best = v;
                    at = cb;
                }
            }
            w->next[cp][pa] += best;
            arg[b][cp] = (uint8_t)at;
        }
    }
    if (r->stop)
        return false;
    for (int32_t k = f->n_blocks - 1; k >= 0; --k) {
        const int32_t b = f->order[k], pa = f->parent[b];
        if (pa >= 0) {
            choice[b] = arg[b][choice[pa]];
        } else {
            int32_t at = 0;
            for (int32_t c = 1; c < m; ++c)
                if (w->next[c][b] < w->next[at][b])
                    at = c;
            choice[b] = at;
        }
    }
    bool mixed = false;
    for (int32_t b = 0; b < f->n_blocks; ++b) {
        block_take(f, b, w->pop[choice[b]], x);
        mixed = mixed || choice[b] != choice[0];
    }
    return mixed;
}

/* Keeps the COMPASS_ARCHIVE best distinct local optima in w->pop / w->fit (n of them): a
 * point within COMPASS_SAME of a range of a kept one in every variable replaces it if
 * better. */
static int32_t archive_add(const run_t *r, sr_refine_work_t *w, int32_t n, const double *x,
                           double fx)
{
    const sr_refine_problem_t *p = r->p;
    const size_t row = sizeof(double) * (size_t)p->n_vars;
    int32_t worst = 0;
    for (int32_t i = 0; i < n; ++i) {
        bool same = true;
        for (int32_t v = 0; v < p->n_vars && same; ++v) {
            double d = fabs(x[v] - w->pop[i][v]);
            if (r->periodic[v] && d > 0.5 * TWO_PI)
                d = TWO_PI - d;
            same = d <= COMPASS_SAME * (p->hi[v] - p->lo[v]);
        }
        if (same) {
            if (fx < w->fit[i]) {
                memcpy(w->pop[i], x, row);
                w->fit[i] = fx;
            }
            return n;
        }
        if (w->fit[i] > w->fit[worst])
            worst = i;
    }
    if (n < COMPASS_ARCHIVE) {
        memcpy(w->pop[n], x, row);
        w->fit[n] = fx;
        return n + 1;
    }
    if (fx < w->fit[worst]) {
        memcpy(w->pop[worst], x, row);
        w->fit[worst] = fx;
    }
    return n;
}

/* Starts: the given point, then alternately a uniform point of the box and a perturbation
 * of the best so far (within a tenth of each range), until the budget or the deadline.
 * With a forest of blocks, each start's optimum joins the archive, and a search from the
 * best combination of the archived optima's blocks follows (when that is a new mixture). */
static void compass(run_t *r, sr_refine_work_t *w)
{
    const sr_refine_problem_t *p = r->p;
    forest_t f;
    const bool forest = forest_plan(r, &f);
    double x[SR_REFINE_MAX_VARS], step0[SR_REFINE_MAX_VARS];
    int32_t n_arch = 0;
    memcpy(x, p->x0, sizeof(double) * (size_t)p->n_vars);
    for (int32_t v = 0; v < p->n_vars; ++v)
        step0[v] = COMPASS_STEP_MIXED * (p->hi[v] - p->lo[v]);
    for (int64_t start = 0; !r->stop; ++start) {
        if (start > 0) {
            for (int32_t v = 0; v < p->n_vars; ++v) {
                const double wv = p->hi[v] - p->lo[v];
                const double u = rng_unit(&r->rng);
                x[v] = (start & 1) ? p->lo[v] + wv * u
                                   : put_var(r, v, r->best_x[v] + COMPASS_PERTURB * wv * (u - 0.5));
            }
        }
        const double fx = compass_from(r, x, NULL);
        if (!forest || r->stop)
            continue;
        n_arch = archive_add(r, w, n_arch, x, fx);
        if (n_arch >= 2 && recombine(r, &f, w, n_arch, x) && !r->stop) {
            const double fy = compass_from(r, x, step0);
            n_arch = archive_add(r, w, n_arch, x, fy);
        }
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
    const int64_t nt = p->n_terms;
    r.budget = o->max_evals > INT64_MAX / nt ? INT64_MAX : o->max_evals * nt;
    r.check_every = 64 * nt;
    r.next_check = r.check_every;
    run_index(&r);
    r.t0_us = wall != NULL ? sr_clock_now_us(wall) : 0;
    memcpy(r.best_x, p->x0, sizeof(double) * (size_t)p->n_vars);
    const double c0 = sr_refine_cost(p, p->x0);
    if (p->n_vars == 0) {
        r.best = c0;
        r.preds = nt;
    } else if (o->strategy == SR_REFINE_GA) {
        ga(&r, w);
    } else {
        compass(&r, w);
    }
    memcpy(res->x, r.best_x, sizeof(double) * (size_t)p->n_vars);
    res->cost = r.best;
    res->cost_x0 = c0;
    res->evals = r.preds / nt;
    res->predictions = r.preds;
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
     * are not measured, in order of first use. Every action type has its start in
     * parameters 0..3 (soccer: x, y, phi, vtra; reach: q0, v0 of both joints). */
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
