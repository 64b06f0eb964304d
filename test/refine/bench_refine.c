/* bench_refine: the refiner's optimality gap and wall time, side by side with NLopt's global
 * optimisers on the same objective (sr_refine_cost), in one run. Problems
 * (refine_problems.h, the shipped models):
 *   soccer chain  2 free parameters (phig, vtrag), 2 terms; also timed through
 *                 sr_refine_chain with the default options, as the executor refines it
 *   wp3, wp5, wp10  waypoint chains of 3, 5 and 10 intermediate waypoints: 6, 10 and 20
 *                 free parameters, 4, 6 and 11 terms
 * Each set runs every method at the same evaluation budget (the default options' unless
 * the set says otherwise), then at the same wall time: the default strategy's median time
 * at that budget (NLopt's maxtime, the refiner's deadline_us, budgets unbounded). The gap
 * of a result is relative to the best value any run found for that instance, including
 * reference runs: the default strategy from REF_SEEDS other seeds with max(REF_FACTOR x the
 * budget, REF_MIN) evaluations, and for two variables a 720 x 61 grid; then, for at most
 * BNB_MAX_VARS variables (the soccer chain), the branch and bound of bnb.h, whose proven
 * optimum (within BNB_TOL) becomes the reference. Elsewhere the reference is the best known
 * value, not a proven optimum. Timing: each run alone, CLOCK_MONOTONIC,
 * also as ratios to baselines of the same run: ns per cost evaluation (sr_refine_cost at
 * the start points), and the GA's median time at the same budget. Every loop is bounded in
 * count, and each set's first pass also by SET_TIME_CAP_S.
 *
 * usage: bench_refine [OUT.json] [SCALE]   (default build/bench/refine.json, 1: SCALE < 1
 * scales the instance counts down, for a quicker look) */
#include <errno.h>
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "bnb.h"
#include "refine_problems.h"
#include "sr/refine.h"
#include "sr_models.h"

#define MAX_INSTANCES 1000
#define MAX_METHODS 12
#define REF_SEEDS 2
#define REF_FACTOR 10
#define REF_MIN 100000L
#define SET_TIME_CAP_S 12.0 /* the equal-budget pass of a set stops after this [s] */

/* ---- clocks -------------------------------------------------------------------------- */

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int64_t wall_us(void *ctx)
{
    (void)ctx;
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (int64_t)t.tv_sec * 1000000 + (int64_t)(t.tv_nsec / 1000);
}

/* ---- methods ------------------------------------------------------------------------- */

typedef struct {
    const char *name;
    int own;               /* 1: sr_refine_run with `strategy`; 0: NLopt `alg` */
    int32_t strategy;
    nlopt_algorithm alg;
    nlopt_algorithm local; /* MLSL's local optimiser, or NLOPT_NUM_ALGORITHMS */
} method_t;

static const method_t methods[] = {
    {"compass (default)", 1, SR_REFINE_COMPASS, NLOPT_NUM_ALGORITHMS, NLOPT_NUM_ALGORITHMS},
    {"ga (paper)", 1, SR_REFINE_GA, NLOPT_NUM_ALGORITHMS, NLOPT_NUM_ALGORITHMS},
    {"nlopt GN_ESCH", 0, 0, NLOPT_GN_ESCH, NLOPT_NUM_ALGORITHMS},
    {"nlopt GN_CRS2_LM", 0, 0, NLOPT_GN_CRS2_LM, NLOPT_NUM_ALGORITHMS},
    {"nlopt GN_ISRES", 0, 0, NLOPT_GN_ISRES, NLOPT_NUM_ALGORITHMS},
    {"nlopt GN_DIRECT_L", 0, 0, NLOPT_GN_DIRECT_L, NLOPT_NUM_ALGORITHMS},
    {"nlopt G_MLSL_LDS+LN_BOBYQA", 0, 0, NLOPT_G_MLSL_LDS, NLOPT_LN_BOBYQA},
};
#define N_METHODS ((int)(sizeof methods / sizeof methods[0]))
#define DEFAULT_METHOD 0
#define GA_METHOD 1

typedef struct {
    const sr_refine_problem_t *p;
    long evals;
} nl_ctx_t;

static double nl_objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)grad;
    nl_ctx_t *c = data;
    double xc[SR_REFINE_MAX_VARS];
    for (unsigned i = 0; i < n; ++i) /* NLopt keeps to the bounds; this makes sure */
        xc[i] = fmax(c->p->lo[i], fmin(c->p->hi[i], x[i]));
    ++c->evals;
    const double f = sr_refine_cost(c->p, xc);
    return isfinite(f) ? f : 1e30;
}

typedef struct {
    double cost, time_s;
    long evals;
} outcome_t;

/* One run of method m on p: at most max_evals evaluations, at most max_time_s (<= 0: no
 * time limit for NLopt; the refiner always has its deadline). */
static outcome_t run_method(const method_t *m, const sr_refine_problem_t *p, long max_evals,
                            double max_time_s, uint64_t seed, sr_refine_work_t *work)
{
    outcome_t o = {INFINITY, 0.0, 0};
    if (m->own) {
        sr_refine_opts_t opts;
        sr_refine_opts_default(&opts);
        opts.strategy = m->strategy;
        opts.seed = seed;
        opts.max_evals = max_evals;
        opts.deadline_us = max_time_s > 0.0 ? (int64_t)(max_time_s * 1e6) : 1000000000;
        if (opts.deadline_us < 1)
            opts.deadline_us = 1;
        const sr_clock_t wall = {wall_us, NULL};
        sr_refine_result_t res;
        const double t0 = now_s();
        const sr_status st = sr_refine_run(p, &opts, &wall, work, &res);
        o.time_s = now_s() - t0;
        if (st == SR_OK) {
            o.cost = res.cost;
            o.evals = (long)res.evals;
        }
        return o;
    }
    const unsigned n = (unsigned)p->n_vars;
    nl_ctx_t ctx = {p, 0};
    double x[SR_REFINE_MAX_VARS];
    memcpy(x, p->x0, sizeof(double) * n);
    nlopt_srand((unsigned long)seed);
    const double t0 = now_s();
    nlopt_opt opt = nlopt_create(m->alg, n);
    nlopt_opt local = NULL;
    nlopt_set_lower_bounds(opt, p->lo);
    nlopt_set_upper_bounds(opt, p->hi);
    nlopt_set_min_objective(opt, nl_objective, &ctx);
    nlopt_set_maxeval(opt, (int)max_evals);
    if (max_time_s > 0.0)
        nlopt_set_maxtime(opt, max_time_s);
    if (m->local != NLOPT_NUM_ALGORITHMS) {
        local = nlopt_create(m->local, n);
        nlopt_set_xtol_rel(local, 1e-4);
        nlopt_set_ftol_rel(local, 1e-7);
        nlopt_set_local_optimizer(opt, local);
    }
    double f = INFINITY;
    const nlopt_result r = nlopt_optimize(opt, x, &f);
    o.time_s = now_s() - t0;
    nlopt_destroy(opt);
    if (local != NULL)
        nlopt_destroy(local);
    o.evals = ctx.evals;
    if (r > 0 || r == NLOPT_ROUNDOFF_LIMITED || r == NLOPT_FORCED_STOP) {
        /* f is the best value NLopt saw; recompute it at the clamped point it returns */
        for (unsigned i = 0; i < n; ++i)
            x[i] = fmax(p->lo[i], fmin(p->hi[i], x[i]));
        o.cost = sr_refine_cost(p, x);
    }
    return o;
}

/* The least cost on a g0 x g1 grid over the box (one or two variables). */
static double grid_min(const sr_refine_problem_t *p, int g0, int g1)
{
    double x[SR_REFINE_MAX_VARS], best = INFINITY;
    if (p->n_vars < 2)
        g1 = 1;
    for (int a = 0; a < g0; ++a) {
        x[0] = p->lo[0] + (p->hi[0] - p->lo[0]) * (double)a / (double)(g0 - 1);
        for (int b = 0; b < g1; ++b) {
            if (p->n_vars >= 2)
                x[1] = p->lo[1] + (p->hi[1] - p->lo[1]) * (double)b / (double)(g1 - 1);
            best = fmin(best, sr_refine_cost(p, x));
        }
    }
    return best;
}

/* ---- statistics -------------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The q-quantile (nearest rank) of v[0..n-1]; sorts a copy. */
static double quantile(const double *v, int n, double q)
{
    static double tmp[MAX_INSTANCES];
    if (n < 1)
        return NAN;
    memcpy(tmp, v, sizeof(double) * (size_t)n);
    qsort(tmp, (size_t)n, sizeof(double), cmp_double);
    int k = (int)ceil(q * (double)n) - 1;
    k = k < 0 ? 0 : (k >= n ? n - 1 : k);
    return tmp[k];
}

/* ---- problem sets ------------------------------------------------------------------ */

typedef struct {
    const char *name;
    int32_t waypoints; /* 0: the soccer chain */
    int n_instances;
    long budget;       /* evaluations of one run; 0: the default options' */
} set_def_t;

typedef struct {
    double gap_med, gap_p90, gap_max, t_med, t_p99, evals_med;
} figures_t;

typedef struct {
    const set_def_t *def;
    int n, n_vars, n_terms;
    long budget;
    double eval_ns;          /* ns per sr_refine_cost, the baseline */
    double time_equal_s;     /* the wall time of the equal-time pass */
    double chain_t_med, chain_t_p99; /* soccer: sr_refine_chain with the default options */
    int chain_deadline_hits;
    /* Branch and bound (bnb.h), sets of at most BNB_MAX_VARS variables: instances whose
     * optimum it proved, the worst excess of the best-known value over the proven optimum,
     * its median and p99 time and its most splits. */
    int bnb_tried, bnb_proven;
    double bnb_excess_max, bnb_t_med, bnb_t_p99;
    long bnb_splits_max;
    figures_t by_evals[MAX_METHODS], by_time[MAX_METHODS];
} set_result_t;

static sr_refine_problem_t problems[MAX_INSTANCES];
static rp_soccer_t scenarios[MAX_INSTANCES];
static double cost_e[MAX_METHODS][MAX_INSTANCES], time_e[MAX_METHODS][MAX_INSTANCES];
static double evals_e[MAX_METHODS][MAX_INSTANCES];
static double cost_t[MAX_METHODS][MAX_INSTANCES], time_t_[MAX_METHODS][MAX_INSTANCES];
static double evals_t[MAX_METHODS][MAX_INSTANCES];
static double ref[MAX_INSTANCES];
static double chain_times[MAX_INSTANCES];
static double bnb_times[MAX_INSTANCES];
#define BNB_CAP 400000L        /* open boxes of one branch and bound (bnb_heap: static) */
#define BNB_SPLITS 2000000L
#define BNB_TOL 1e-7           /* relative: optimal to within 1 us in a 10 s chain */
static bnb_box_t bnb_heap[BNB_CAP];
static sr_refine_work_t work;
static volatile double sink;

static figures_t figures_of(const double *cost, const double *time, const double *evals, int n)
{
    static double gap[MAX_INSTANCES];
    for (int i = 0; i < n; ++i)
        gap[i] = (cost[i] - ref[i]) / ref[i];
    figures_t f;
    f.gap_med = quantile(gap, n, 0.5);
    f.gap_p90 = quantile(gap, n, 0.9);
    f.gap_max = quantile(gap, n, 1.0);
    f.t_med = quantile(time, n, 0.5);
    f.t_p99 = quantile(time, n, 0.99);
    f.evals_med = quantile(evals, n, 0.5);
    return f;
}

static double measure_eval_ns(int n)
{
    const int calls = 2000;
    double acc = 0.0;
    const double t0 = now_s();
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < calls; ++c)
            acc += sr_refine_cost(&problems[i], problems[i].x0);
    const double dt = now_s() - t0;
    sink = acc;
    return dt * 1e9 / ((double)n * calls);
}

static int run_set(const set_def_t *def, const sr_model_registry_t *reg, set_result_t *out)
{
    memset(out, 0, sizeof *out);
    out->def = def;
    sr_refine_opts_t dflt;
    sr_refine_opts_default(&dflt);
    out->budget = def->budget > 0 ? def->budget : (long)dflt.max_evals;
    uint64_t rng = RP_SEED + (uint64_t)def->waypoints;
    const int n = def->n_instances < MAX_INSTANCES ? def->n_instances : MAX_INSTANCES;

    /* Instances. The soccer problems are the ones sr_refine_chain makes. */
    static sr_chain_t chain, copy;
    for (int i = 0; i < n; ++i) {
        if (def->waypoints == 0) {
            rp_soccer_draw(&rng, &scenarios[i]);
            if (rp_soccer_chain(&chain, &scenarios[i], SR_CHAIN_MODE_REFINED) != SR_OK)
                return 1;
            sr_refine_result_t res;
            sr_refine_opts_t o = dflt;
            o.max_evals = 1;
            if (sr_refine_chain(&chain, 0, scenarios[i].robot, SR_CHAIN_MODE_REFINED, reg, &o,
                                NULL, &work, &problems[i], &res) != SR_OK)
                return 1;
        } else if (rp_waypoint_problem(&rng, def->waypoints, reg, &problems[i]) != SR_OK) {
            return 1;
        }
    }
    out->n_vars = problems[0].n_vars;
    out->n_terms = problems[0].n_terms;
    out->eval_ns = measure_eval_ns(n);

    /* The soccer chain as the executor refines it: default options, real deadline. */
    if (def->waypoints == 0) {
        const sr_clock_t wall = {wall_us, NULL};
        for (int i = 0; i < n; ++i) {
            rp_soccer_chain(&chain, &scenarios[i], SR_CHAIN_MODE_REFINED);
            copy = chain;
            sr_refine_problem_t prob;
            sr_refine_result_t res;
            const double t0 = now_s();
            const sr_status st = sr_refine_chain(&copy, 0, scenarios[i].robot,
                                                 SR_CHAIN_MODE_REFINED, reg, &dflt, &wall,
                                                 &work, &prob, &res);
            chain_times[i] = now_s() - t0;
            if (st != SR_OK)
                return 1;
            out->chain_deadline_hits += res.deadline_hit ? 1 : 0;
        }
        out->chain_t_med = quantile(chain_times, n, 0.5);
        out->chain_t_p99 = quantile(chain_times, n, 0.99);
    }

    /* Equal evaluations. */
    const double t_set = now_s();
    int done = 0;
    for (int i = 0; i < n; ++i) {
        for (int m = 0; m < N_METHODS; ++m) {
            const outcome_t o = run_method(&methods[m], &problems[i], out->budget, 0.0, 1, &work);
            cost_e[m][i] = o.cost;
            time_e[m][i] = o.time_s;
            evals_e[m][i] = (double)o.evals;
        }
        done = i + 1;
        if (now_s() - t_set > SET_TIME_CAP_S)
            break;
    }
    out->n = done;
    /* Equal wall time: the default's median at the budget. */
    out->time_equal_s = quantile(time_e[DEFAULT_METHOD], done, 0.5);
    for (int i = 0; i < done; ++i) {
        for (int m = 0; m < N_METHODS; ++m) {
            const long cap = m == DEFAULT_METHOD ? out->budget : 1000000000L;
            const outcome_t o =
                run_method(&methods[m], &problems[i], cap, out->time_equal_s, 1, &work);
            cost_t[m][i] = o.cost;
            time_t_[m][i] = o.time_s;
            evals_t[m][i] = (double)o.evals;
        }
    }
    /* References: the best of every run, and of large runs from other seeds (REF_MIN for
     * the waypoint chains); for two variables also a 720 x 61 grid. */
    const long ref_budget = def->waypoints == 0             ? out->budget * REF_FACTOR
                            : out->budget * REF_FACTOR > REF_MIN ? out->budget * REF_FACTOR
                                                                 : REF_MIN;
    for (int i = 0; i < done; ++i) {
        double best = INFINITY;
        for (int m = 0; m < N_METHODS; ++m)
            best = fmin(best, fmin(cost_e[m][i], cost_t[m][i]));
        for (int s = 0; s < REF_SEEDS; ++s) {
            const outcome_t o = run_method(&methods[DEFAULT_METHOD], &problems[i], ref_budget,
                                           0.0, 1000 + (uint64_t)s, &work);
            best = fmin(best, o.cost);
        }
        if (problems[i].n_vars <= 2)
            best = fmin(best, grid_min(&problems[i], 720, 61));
        ref[i] = best;
    }
    /* Where it can be computed, the exact optimum: the reference becomes the proven one. */
    out->bnb_excess_max = 0.0;
    for (int i = 0; i < done && problems[i].n_vars <= BNB_MAX_VARS; ++i) {
        const double t0 = now_s();
        const bnb_result_t b = bnb_solve(&problems[i], BNB_TOL, BNB_SPLITS, bnb_heap, BNB_CAP,
                                         ref[i], problems[i].x0);
        bnb_times[out->bnb_tried++] = now_s() - t0;
        if (b.splits > out->bnb_splits_max)
            out->bnb_splits_max = b.splits;
        if (!b.proven)
            continue;
        ++out->bnb_proven;
        out->bnb_excess_max = fmax(out->bnb_excess_max, (ref[i] - b.best) / b.best);
        ref[i] = fmin(ref[i], b.best);
    }
    if (out->bnb_tried > 0) {
        out->bnb_t_med = quantile(bnb_times, out->bnb_tried, 0.5);
        out->bnb_t_p99 = quantile(bnb_times, out->bnb_tried, 0.99);
    }
    for (int m = 0; m < N_METHODS; ++m) {
        out->by_evals[m] = figures_of(cost_e[m], time_e[m], evals_e[m], done);
        out->by_time[m] = figures_of(cost_t[m], time_t_[m], evals_t[m], done);
    }
    return 0;
}

/* ---- output ------------------------------------------------------------------------ */

static void print_set(const set_result_t *r)
{
    printf("\n== %s: %d free parameters, %d terms, %d instances; %.1f ns per cost evaluation "
           "(baseline)\n",
           r->def->name, r->n_vars, r->n_terms, r->n, r->eval_ns);
    if (r->def->waypoints == 0)
        printf("   sr_refine_chain, default options: median %.1f us, p99 %.1f us "
               "(%.0f / %.0f evaluations' worth), deadline hit %d times\n",
               r->chain_t_med * 1e6, r->chain_t_p99 * 1e6, r->chain_t_med * 1e9 / r->eval_ns,
               r->chain_t_p99 * 1e9 / r->eval_ns, r->chain_deadline_hits);
    if (r->bnb_tried > 0)
        printf("   branch and bound (interval bounds over leaf boxes): optimum proven within "
               "%.0e on %d of %d instances (most splits %ld, median %.1f ms, p99 %.1f ms); "
               "the best known was above it by at most %.2e%%; gaps below are against it "
               "where proven\n",
               BNB_TOL, r->bnb_proven, r->bnb_tried, r->bnb_splits_max, r->bnb_t_med * 1e3,
               r->bnb_t_p99 * 1e3, 100.0 * r->bnb_excess_max);
    const double ga_t = r->by_evals[GA_METHOD].t_med;
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 0)
            printf("   equal budget, %ld evaluations:\n", r->budget);
        else
            printf("   equal wall time, %.1f us (the default's median above):\n",
                   r->time_equal_s * 1e6);
        printf("   %-28s %9s %9s %9s %10s %10s %7s %9s %8s\n", "method", "gap med%", "gap p90%",
               "gap max%", "t med us", "t p99 us", "t/GA", "evals med", "ns/eval");
        for (int m = 0; m < N_METHODS; ++m) {
            const figures_t *f = pass == 0 ? &r->by_evals[m] : &r->by_time[m];
            printf("   %-28s %9.4f %9.4f %9.4f %10.1f %10.1f %7.2f %9.0f %8.1f\n",
                   methods[m].name, 100.0 * f->gap_med, 100.0 * f->gap_p90, 100.0 * f->gap_max,
                   f->t_med * 1e6, f->t_p99 * 1e6, f->t_med / ga_t, f->evals_med,
                   f->t_med * 1e9 / f->evals_med);
        }
    }
}

static void json_figures(FILE *f, const figures_t *x, double eval_ns, double ga_t)
{
    fprintf(f,
            "{\"gap_median\": %.9g, \"gap_p90\": %.9g, \"gap_max\": %.9g, "
            "\"time_median_s\": %.9g, \"time_p99_s\": %.9g, \"evals_median\": %.9g, "
            "\"time_median_in_evals\": %.9g, \"time_median_over_ga\": %.9g}",
            x->gap_med, x->gap_p90, x->gap_max, x->t_med, x->t_p99, x->evals_med,
            x->t_med * 1e9 / eval_ns, x->t_med / ga_t);
}

static int write_json(const char *path, const set_result_t *sets, int n_sets, double total_s)
{
    FILE *f = fopen(path, "w");
    if (f == NULL)
        return 1;
    sr_refine_opts_t d;
    sr_refine_opts_default(&d);
    fprintf(f, "{\n  \"default_options\": {\"strategy\": %d, \"max_evals\": %lld, "
               "\"deadline_us\": %lld, \"seed\": %llu},\n",
            d.strategy, (long long)d.max_evals, (long long)d.deadline_us,
            (unsigned long long)d.seed);
    const figures_t *d10 = &sets[2].by_evals[DEFAULT_METHOD];
    fprintf(f, "  \"goals\": {\"gap_median_10d\": 0.001, \"soccer_p99_s\": 0.001, "
               "\"p99_10d_s\": 0.005, \"met\": {\"gap_median_10d\": %s, "
               "\"soccer_p99\": %s, \"p99_10d\": %s}},\n",
            d10->gap_med <= 1e-3 ? "true" : "false",
            sets[0].chain_t_p99 <= 1e-3 ? "true" : "false", d10->t_p99 <= 5e-3 ? "true" : "false");
    fprintf(f, "  \"reference\": \"per instance, the best value of any run, including the "
               "default strategy from %d other seeds with max(%d x budget, %ld) evaluations "
               "(soccer: %d x budget, and a 720 x 61 grid); the best known, not a proven "
               "optimum, except where branch_and_bound proved one (then that)\",\n",
            REF_SEEDS, REF_FACTOR, REF_MIN, REF_FACTOR);
    fprintf(f, "  \"total_s\": %.3f,\n  \"sets\": [\n", total_s);
    for (int s = 0; s < n_sets; ++s) {
        const set_result_t *r = &sets[s];
        fprintf(f, "    {\"name\": \"%s\", \"n_vars\": %d, \"n_terms\": %d, \"instances\": %d, "
                   "\"budget\": %ld, \"eval_ns\": %.6g, \"equal_time_s\": %.9g,\n",
                r->def->name, r->n_vars, r->n_terms, r->n, r->budget, r->eval_ns,
                r->time_equal_s);
        if (r->def->waypoints == 0)
            fprintf(f, "     \"chain_default\": {\"time_median_s\": %.9g, \"time_p99_s\": %.9g, "
                       "\"deadline_hits\": %d},\n",
                    r->chain_t_med, r->chain_t_p99, r->chain_deadline_hits);
        if (r->bnb_tried > 0)
            fprintf(f, "     \"branch_and_bound\": {\"tol\": %g, \"tried\": %d, "
                       "\"proven\": %d, \"splits_max\": %ld, \"time_median_s\": %.9g, "
                       "\"time_p99_s\": %.9g, \"best_known_excess_max\": %.9g},\n",
                    BNB_TOL, r->bnb_tried, r->bnb_proven, r->bnb_splits_max, r->bnb_t_med,
                    r->bnb_t_p99, r->bnb_excess_max);
        const double ga_t = r->by_evals[GA_METHOD].t_med;
        for (int pass = 0; pass < 2; ++pass) {
            fprintf(f, "     \"%s\": {", pass == 0 ? "equal_evals" : "equal_time");
            for (int m = 0; m < N_METHODS; ++m) {
                fprintf(f, "%s\n       \"%s\": ", m == 0 ? "" : ",", methods[m].name);
                json_figures(f, pass == 0 ? &r->by_evals[m] : &r->by_time[m], r->eval_ns,
                             ga_t);
            }
            fprintf(f, "}%s\n", pass == 0 ? "," : "");
        }
        fprintf(f, "    }%s\n", s + 1 < n_sets ? "," : "");
    }
    fprintf(f, "  ]\n}\n");
    return fclose(f) != 0;
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "build/bench/refine.json";
    const double scale = argc > 2 ? atof(argv[2]) : 1.0;
    sr_model_registry_t reg;
    if (sr_model_registry_init(&reg, sr_models_roller, SR_MODELS_ROLLER_COUNT) != SR_OK) {
        fprintf(stderr, "bench_refine: the shipped models do not validate\n");
        return 1;
    }
    static set_def_t defs[] = {
        {"soccer chain", 0, 250, 0},
        {"wp3 (6-D)", 3, 100, 0},
        {"wp5 (10-D)", 5, 100, 0},
        {"wp5 (10-D), 8000 evaluations", 5, 50, 8000},
        {"wp10 (20-D)", 10, 40, 0},
    };
    const int n_sets = (int)(sizeof defs / sizeof defs[0]);
    static set_result_t sets[sizeof defs / sizeof defs[0]];
    const double t0 = now_s();
    for (int s = 0; s < n_sets; ++s) {
        if (scale > 0.0 && scale < 1.0)
            defs[s].n_instances = (int)fmax(5.0, scale * defs[s].n_instances);
        if (run_set(&defs[s], &reg, &sets[s]) != 0) {
            fprintf(stderr, "bench_refine: %s: a problem failed to build or run\n",
                    defs[s].name);
            return 1;
        }
        print_set(&sets[s]);
        fprintf(stderr, "bench_refine: %s done at %.1f s\n", defs[s].name, now_s() - t0);
        fflush(stdout);
    }
    const double total = now_s() - t0;
    sr_refine_opts_t d;
    sr_refine_opts_default(&d);
    const set_result_t *soccer = &sets[0], *d10 = &sets[2];
    printf("\ngoals: soccer chain p99 %.1f us (<= 1000: %s); 10-D median gap %.4f%% "
           "(<= 0.1%%: %s), p99 %.1f us (<= 5000: %s)\n",
           soccer->chain_t_p99 * 1e6, soccer->chain_t_p99 <= 1e-3 ? "met" : "NOT met",
           100.0 * d10->by_evals[DEFAULT_METHOD].gap_med,
           d10->by_evals[DEFAULT_METHOD].gap_med <= 1e-3 ? "met" : "NOT met",
           d10->by_evals[DEFAULT_METHOD].t_p99 * 1e6,
           d10->by_evals[DEFAULT_METHOD].t_p99 <= 5e-3 ? "met" : "NOT met");
    printf("default options: strategy %d, %lld evaluations, deadline %lld us; total %.1f s\n",
           d.strategy, (long long)d.max_evals, (long long)d.deadline_us, total);
    const char *slash = strrchr(out, '/');
    if (slash != NULL) {
        char dir[512];
        const size_t len = (size_t)(slash - out);
        if (len < sizeof dir) {
            memcpy(dir, out, len);
            dir[len] = '\0';
            if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
                /* a parent may be missing: make build/ first, then the rest */
                char *p = strchr(dir, '/');
                if (p != NULL) {
                    *p = '\0';
                    mkdir(dir, 0777);
                    *p = '/';
                }
                mkdir(dir, 0777);
            }
        }
    }
    if (write_json(out, sets, n_sets, total) != 0) {
        fprintf(stderr, "bench_refine: cannot write %s\n", out);
        return 1;
    }
    printf("written %s\n", out);
    return 0;
}
