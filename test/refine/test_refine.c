/* The refiner (sr/refine.h): options and problems refused with their codes; determinism
 * for a seed; the budget spent exactly; the deadline, on a test clock that advances with
 * every read; never worse than the start point; known optima found by both strategies on
 * hand-made model tables; sr_refine_chain on the soccer chain (refined, greedy, default,
 * measured starts, missing models, bad indices); and no heap: malloc, calloc, realloc and
 * free are wrapped at link time (refine.mk) and counted around every refinement.
 *
 * Property tests draw from RP_SEED (printed on failure); SR_TEST_CASES sets their count. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "bnb.h"
#include "refine_problems.h"
#include "sr/refine.h"
#include "sr_models.h"

/* ---- allocation counting (linked with -Wl,--wrap=malloc,...) ------------------------ */

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static long heap_calls;

void *__wrap_malloc(size_t n)
{
    ++heap_calls;
    return __real_malloc(n);
}

void *__wrap_calloc(size_t n, size_t size)
{
    ++heap_calls;
    return __real_calloc(n, size);
}

void *__wrap_realloc(void *p, size_t n)
{
    ++heap_calls;
    return __real_realloc(p, n);
}

void __wrap_free(void *p)
{
    ++heap_calls;
    __real_free(p);
}

/* ---- helpers ---------------------------------------------------------------------- */

static int test_cases(int fallback)
{
    const char *s = getenv("SR_TEST_CASES");
    const int n = s != NULL ? atoi(s) : 0;
    return n > 0 ? n : fallback;
}

static sr_model_registry_t registry;
static sr_refine_work_t work;

static int setup_models(void **state)
{
    (void)state;
    return sr_model_registry_init(&registry, sr_models_roller, SR_MODELS_ROLLER_COUNT) == SR_OK ? 0 : -1;
}

static sr_refine_opts_t opts_of(int32_t strategy, int64_t evals, uint64_t seed)
{
    sr_refine_opts_t o;
    sr_refine_opts_default(&o);
    o.strategy = strategy;
    o.max_evals = evals;
    o.seed = seed;
    return o;
}

static const int32_t strategies[2] = {SR_REFINE_COMPASS, SR_REFINE_GA};

/* A test clock: every read returns `step` microseconds more than the one before. */
typedef struct {
    int64_t now, step;
    int64_t reads;
} tick_clock_t;

static int64_t tick_now(void *ctx)
{
    tick_clock_t *c = ctx;
    const int64_t t = c->now;
    c->now += c->step;
    ++c->reads;
    return t;
}

/* ---- hand-made models -------------------------------------------------------------- */

/* pose_to_pose features: dist, a_goal, a_at_goal, vtra, vtrag.
 *   a_at_goal <= 1 ? 5 - a_at_goal + 0.5 a_goal - vtrag : 4.5 - a_at_goal + 0.5 a_goal - vtrag
 * A cliff at a_at_goal = 1: descending from 0 stops at the edge (4), across it the
 * descent goes on to 4.5 - pi. */
static const sr_model_node_t cliff_nodes[3] = {
    {SR_FEATURES_P2P_A_AT_GOAL, 1, 2, -1, 1.0},
    {SR_MODEL_LEAF, -1, -1, 0, 0.0},
    {SR_MODEL_LEAF, -1, -1, 1, 0.0},
};
static const double cliff_coef[2][6] = {
    {5.0, 0.0, 0.5, -1.0, 0.0, -1.0},
    {4.5, 0.0, 0.5, -1.0, 0.0, -1.0},
};
static const double cliff_lo[5] = {0.0, 0.0, -RP_PI, 0.0, 0.0};
static const double cliff_hi[5] = {10.0, RP_PI, RP_PI, 2.0, 2.0};

static const sr_model_t cliff_model = {
    .abi = SR_MODEL_ABI, .action_type = SR_ACTIONS_APPROACH_BALL, .action_name = "cliff",
    .transform = SR_FEATURES_POSE_TO_POSE, .n_features = 5, .n_nodes = 3, .n_leaves = 2,
    .nodes = cliff_nodes, .coef = &cliff_coef[0][0], .x_min = cliff_lo, .x_max = cliff_hi,
};

/* A term of the cliff model from (x, y, phi, v) to (xg, yg, phig, vg), all fixed. */
static sr_refine_term_t cliff_term(double x, double y, double phi, double v, double xg,
                                   double yg, double phig, double vg)
{
    sr_refine_term_t t = {.model = &cliff_model, .n_params = 8,
                          .params = {x, y, phi, v, xg, yg, phig, vg}};
    for (int i = 0; i < 8; ++i)
        t.var[i] = SR_REFINE_NO_VAR;
    return t;
}

/* Two terms, two variables: (0,0) heading 0 -> (2,0) arriving at heading v0 and speed v1,
 * then on to (2,2) heading pi/2. The cost is
 *   f(|v0|) - v1 + 5 + 0.5 |wrap(pi/2 - v0)|,  f(a) = a <= 1 ? 5 - a : 4.5 - a,
 * least at v0 = +-pi, v1 = 0.5: 9 - 3 pi / 4. From x0 = (0, 0) a plain descent stops at the
 * cliff's edge v0 = 1 unless it looks across it. */
static void cliff_problem(sr_refine_problem_t *p)
{
    memset(p, 0, sizeof *p);
    p->n_vars = 2;
    p->n_terms = 2;
    p->lo[0] = -RP_PI;
    p->hi[0] = RP_PI;
    p->lo[1] = 0.0;
    p->hi[1] = 0.5;
    p->terms[0] = cliff_term(0, 0, 0, 0, 2, 0, 0, 0);
    p->terms[0].var[SR_ACTIONS_P_PHIG] = 0;
    p->terms[0].var[SR_ACTIONS_P_VTRAG] = 1;
    p->terms[1] = cliff_term(2, 0, 0, 0, 2, 2, RP_PI / 2, 0);
    p->terms[1].var[SR_ACTIONS_P_PHI] = 0;
    p->terms[1].var[SR_ACTIONS_P_VTRA] = 1;
}

/* Three legs, two hand-overs (heading and speed each): (0,0) -> (2,0) -> (2,2) -> (0,2),
 * a chain of two blocks, the compass search's recombination in play. */
static void cliff_chain(sr_refine_problem_t *p)
{
    memset(p, 0, sizeof *p);
    p->n_vars = 4;
    p->n_terms = 3;
    for (int v = 0; v < 4; v += 2) {
        p->lo[v] = -RP_PI;
        p->hi[v] = RP_PI;
        p->lo[v + 1] = 0.0;
        p->hi[v + 1] = 0.5;
    }
    p->terms[0] = cliff_term(0, 0, 0, 0, 2, 0, 0, 0);
    p->terms[1] = cliff_term(2, 0, 0, 0, 2, 2, 0, 0);
    p->terms[2] = cliff_term(2, 2, 0, 0, 0, 2, RP_PI, 0);
    for (int t = 0; t < 3; ++t) {
        if (t > 0) {
            p->terms[t].var[SR_ACTIONS_P_PHI] = (int8_t)(2 * (t - 1));
            p->terms[t].var[SR_ACTIONS_P_VTRA] = (int8_t)(2 * (t - 1) + 1);
        }
        if (t < 2) {
            p->terms[t].var[SR_ACTIONS_P_PHIG] = (int8_t)(2 * t);
            p->terms[t].var[SR_ACTIONS_P_VTRAG] = (int8_t)(2 * t + 1);
        }
    }
}

/* A small valid problem for the validation tests: the cliff problem. */
static void valid_problem(sr_refine_problem_t *p)
{
    cliff_problem(p);
    assert_int_equal(sr_refine_problem_validate(p), SR_OK);
}

/* ---- options and problems ---------------------------------------------------------- */

static void test_opts(void **state)
{
    (void)state;
    sr_refine_opts_t o;
    assert_int_equal(sr_refine_opts_default(NULL), SR_E_ARG);
    assert_int_equal(sr_refine_opts_default(&o), SR_OK);
    assert_int_equal(o.strategy, SR_REFINE_COMPASS);
    assert_int_equal(o.max_evals, 3000);
    assert_int_equal(o.deadline_us, 5000);
    assert_int_equal(o.seed, 1);
    assert_int_equal(o.ga_population, 40);
    assert_int_equal(sr_refine_opts_validate(&o), SR_OK);
    assert_int_equal(sr_refine_opts_validate(NULL), SR_E_ARG);

    const sr_refine_opts_t d = o;
    const int32_t bad_strategy[] = {-1, 2, 99};
    for (size_t i = 0; i < sizeof bad_strategy / sizeof bad_strategy[0]; ++i) {
        o = d;
        o.strategy = bad_strategy[i];
        assert_int_equal(sr_refine_opts_validate(&o), SR_E_CONFIG);
    }
    const int64_t bad_evals[] = {0, -1, INT64_MIN};
    for (size_t i = 0; i < sizeof bad_evals / sizeof bad_evals[0]; ++i) {
        o = d;
        o.max_evals = bad_evals[i];
        assert_int_equal(sr_refine_opts_validate(&o), SR_E_CONFIG);
    }
    const int64_t bad_deadline[] = {0, -1, -20000, INT64_MIN};
    for (size_t i = 0; i < sizeof bad_deadline / sizeof bad_deadline[0]; ++i) {
        o = d;
        o.deadline_us = bad_deadline[i];
        assert_int_equal(sr_refine_opts_validate(&o), SR_E_CONFIG);
    }
    const int32_t bad_pop[] = {-4, 0, 3, SR_REFINE_POP_MAX + 1, 1000};
    for (size_t i = 0; i < sizeof bad_pop / sizeof bad_pop[0]; ++i) {
        o = d;
        o.ga_population = bad_pop[i];
        assert_int_equal(sr_refine_opts_validate(&o), SR_E_CONFIG);
    }
    const int32_t good_pop[] = {4, SR_REFINE_POP_MAX};
    for (size_t i = 0; i < 2; ++i) {
        o = d;
        o.ga_population = good_pop[i];
        assert_int_equal(sr_refine_opts_validate(&o), SR_OK);
    }
    o = d;
    o.max_evals = 1;
    o.deadline_us = 1;
    assert_int_equal(sr_refine_opts_validate(&o), SR_OK);

    /* sr_refine_run refuses them too, and leaves the result alone. */
    sr_refine_problem_t p;
    valid_problem(&p);
    sr_refine_result_t res;
    memset(&res, 0x5a, sizeof res);
    const sr_refine_result_t before = res;
    o = d;
    o.deadline_us = 0;
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_E_CONFIG);
    o = d;
    o.max_evals = 0;
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_E_CONFIG);
    assert_memory_equal(&res, &before, sizeof res);
}

static void test_problem(void **state)
{
    (void)state;
    sr_refine_problem_t p;
    assert_int_equal(sr_refine_problem_validate(NULL), SR_E_ARG);
    valid_problem(&p);

    const int32_t bad_vars[] = {-1, SR_REFINE_MAX_VARS + 1};
    for (int i = 0; i < 2; ++i) {
        valid_problem(&p);
        p.n_vars = bad_vars[i];
        assert_int_equal(sr_refine_problem_validate(&p), SR_E_CAPACITY);
    }
    const int32_t bad_terms[] = {0, -1, SR_REFINE_MAX_TERMS + 1};
    for (int i = 0; i < 3; ++i) {
        valid_problem(&p);
        p.n_terms = bad_terms[i];
        assert_int_equal(sr_refine_problem_validate(&p), SR_E_CAPACITY);
    }

    const double non_finite[] = {NAN, INFINITY, -INFINITY};
    for (int i = 0; i < 3; ++i) {
        valid_problem(&p);
        p.lo[1] = non_finite[i];
        assert_int_equal(sr_refine_problem_validate(&p), SR_E_NOT_FINITE);
        valid_problem(&p);
        p.hi[0] = non_finite[i];
        assert_int_equal(sr_refine_problem_validate(&p), SR_E_NOT_FINITE);
        valid_problem(&p);
        p.x0[0] = non_finite[i];
        assert_int_equal(sr_refine_problem_validate(&p), SR_E_NOT_FINITE);
        valid_problem(&p);
        p.terms[1].params[SR_ACTIONS_P_XG] = non_finite[i]; /* a fixed parameter */
        assert_int_equal(sr_refine_problem_validate(&p), SR_E_NOT_FINITE);
    }

    valid_problem(&p);
    p.lo[1] = 0.6; /* above hi = 0.5 */
    p.x0[1] = 0.55;
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_RANGE);
    valid_problem(&p);
    p.x0[1] = -0.01;
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_RANGE);
    valid_problem(&p);
    p.x0[0] = RP_PI + 1e-9;
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_RANGE);
    valid_problem(&p);
    p.lo[1] = p.hi[1] = p.x0[1] = 0.25; /* an empty range is a fixed value */
    assert_int_equal(sr_refine_problem_validate(&p), SR_OK);

    valid_problem(&p);
    p.terms[0].var[SR_ACTIONS_P_VTRAG] = 2; /* n_vars is 2 */
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_CONFIG);
    valid_problem(&p);
    p.terms[1].var[SR_ACTIONS_P_X] = -2;
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_CONFIG);
    valid_problem(&p);
    p.terms[1].model = NULL;
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_CONFIG);
    valid_problem(&p);
    p.terms[0].n_params = 7;
    assert_int_equal(sr_refine_problem_validate(&p), SR_E_CONFIG);

    /* sr_refine_run returns the same codes, and refuses null arguments. */
    sr_refine_opts_t o;
    sr_refine_opts_default(&o);
    sr_refine_result_t res;
    valid_problem(&p);
    p.n_vars = SR_REFINE_MAX_VARS + 1;
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_E_CAPACITY);
    valid_problem(&p);
    p.lo[0] = NAN;
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_E_NOT_FINITE);
    valid_problem(&p);
    p.x0[1] = 1.0;
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_E_RANGE);
    valid_problem(&p);
    p.terms[0].model = NULL;
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_E_CONFIG);
    valid_problem(&p);
    assert_int_equal(sr_refine_run(NULL, &o, NULL, &work, &res), SR_E_ARG);
    assert_int_equal(sr_refine_run(&p, NULL, NULL, &work, &res), SR_E_ARG);
    assert_int_equal(sr_refine_run(&p, &o, NULL, NULL, &res), SR_E_ARG);
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, NULL), SR_E_ARG);
    const sr_clock_t no_fn = {NULL, NULL};
    assert_int_equal(sr_refine_run(&p, &o, &no_fn, &work, &res), SR_E_ARG);
    assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_OK);
}

/* ---- runs ------------------------------------------------------------------------ */

/* Waypoint chains of 1..5 intermediate waypoints and soccer chains, seeded. */
static void draw_problem(uint64_t *rng, int i, sr_refine_problem_t *p)
{
    if (i % 3 == 0) {
        rp_soccer_t s;
        static sr_chain_t chain;
        rp_soccer_draw(rng, &s);
        assert_int_equal(rp_soccer_chain(&chain, &s, SR_CHAIN_MODE_REFINED), SR_OK);
        sr_refine_opts_t o = opts_of(SR_REFINE_COMPASS, 1, 1);
        sr_refine_result_t res;
        assert_int_equal(sr_refine_chain(&chain, 0, s.robot, SR_CHAIN_MODE_REFINED, &registry,
                                         &o, NULL, &work, p, &res),
                         SR_OK);
    } else {
        assert_int_equal(rp_waypoint_problem(rng, 1 + i % 5, &registry, p), SR_OK);
    }
}

/* ---- the benchmark's branch and bound (bnb.h) ------------------------------------- */

static double uniform01(uint64_t *rng) { return model_test_uniform(rng, 0.0, 1.0); }

/* The bound never exceeds the cost anywhere in its box, and it closes on the cost as the
 * box shrinks to a point: soccer and waypoint problems, boxes of every size. */
static void test_bnb_bound(void **state)
{
    (void)state;
    uint64_t rng = RP_SEED ^ 0xb0b;
    const int n = test_cases(30);
    int tight = 0, points = 0;
    for (int i = 0; i < n; ++i) {
        sr_refine_problem_t p;
        draw_problem(&rng, i, &p);
        for (int b = 0; b < 40; ++b) {
            double lo[SR_REFINE_MAX_VARS], hi[SR_REFINE_MAX_VARS], x[SR_REFINE_MAX_VARS];
            const double size = pow(10.0, -9.0 * uniform01(&rng)); /* 1e-9 .. 1 of the range */
            for (int32_t v = 0; v < p.n_vars; ++v) {
                const double w = size * (p.hi[v] - p.lo[v]);
                const double c = p.lo[v] + (p.hi[v] - p.lo[v]) * uniform01(&rng);
                lo[v] = fmax(p.lo[v], c - 0.5 * w);
                hi[v] = fmin(p.hi[v], c + 0.5 * w);
            }
            const double lb = bnb_bound(&p, lo, hi);
            assert_true(isfinite(lb));
            for (int k = 0; k < 10; ++k) {
                for (int32_t v = 0; v < p.n_vars; ++v)
                    x[v] = lo[v] + (hi[v] - lo[v]) * uniform01(&rng);
                const double c = sr_refine_cost(&p, x);
                if (lb > c + 1e-12 * fabs(c))
                    fail_msg("problem %d box %d (size %.1e): bound %.17g above the cost "
                             "%.17g", i, b, size, lb, c);
                if (size < 1e-7) {
                    ++points;
                    tight += lb >= c - 1e-6 * fabs(c);
                }
            }
        }
    }
    /* Tiny boxes still straddle a split now and then: most, not all, are tight. */
    if (points > 0 && tight < 0.9 * points)
        fail_msg("only %d of %d tiny boxes bound within 1e-6 of the cost", tight, points);
}

/* On soccer chains the branch and bound, started from the box's centre and never from the
 * refiner's answer, proves an optimum: no grid point and no refiner run lies below its lower
 * bound, and where it is proven the refiner's default run is within BNB_GAP_TOL of it
 * (relative: the refiner's cost at most (1 + BNB_GAP_TOL) times the optimum). */
#define BNB_GAP_TOL 1e-3
static bnb_box_t bnb_heap[200000];

static void test_bnb_soccer_optimum(void **state)
{
    (void)state;
    uint64_t rng = RP_SEED ^ 0x50cce2;
    const int n = test_cases(6);
    int proven = 0;
    double worst_gap = -INFINITY;
    for (int i = 0; i < n; ++i) {
        rp_soccer_t s;
        static sr_chain_t chain;
        sr_refine_problem_t p;
        rp_soccer_draw(&rng, &s);
        assert_int_equal(rp_soccer_chain(&chain, &s, SR_CHAIN_MODE_REFINED), SR_OK);
        sr_refine_opts_t o = opts_of(SR_REFINE_COMPASS, 1, 1);
        sr_refine_result_t res;
        assert_int_equal(sr_refine_chain(&chain, 0, s.robot, SR_CHAIN_MODE_REFINED, &registry,
                                         &o, NULL, &work, &p, &res),
                         SR_OK);
        sr_refine_opts_default(&o);
        assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_OK);
        const double tol = 1e-7;
        double centre[SR_REFINE_MAX_VARS];
        for (int32_t v = 0; v < p.n_vars; ++v)
            centre[v] = 0.5 * (p.lo[v] + p.hi[v]);
        const bnb_result_t b = bnb_solve(&p, tol, 300000, bnb_heap, 200000,
                                         sr_refine_cost(&p, centre), centre);
        assert_true(b.lower <= b.best);
        /* The refiner cannot beat a proven lower bound (a bound that is not one fails here). */
        if (res.cost < b.lower)
            fail_msg("case %d: the refiner's %.17g below the bound %.17g", i, res.cost, b.lower);
        const double gap = (res.cost - b.best) / fabs(b.best);
        if (gap > worst_gap)
            worst_gap = gap;
        if (b.proven && gap > BNB_GAP_TOL)
            fail_msg("case %d: the refiner's cost %.9f is %.2f %% above the proven optimum %.9f",
                     i, res.cost, 100.0 * gap, b.best);
        double x[2];
        for (int g = 0; g < 90; ++g)
            for (int h = 0; h < 7; ++h) {
                x[0] = p.lo[0] + (p.hi[0] - p.lo[0]) * g / 89.0;
                x[1] = p.lo[1] + (p.hi[1] - p.lo[1]) * h / 6.0;
                assert_true(sr_refine_cost(&p, x) >= b.lower);
            }
        proven += b.proven;
        if (b.proven)
            assert_true(fabs(sr_refine_cost(&p, b.x_best) - b.best) == 0.0);
    }
    /* Nearly all are proven, a few may run out of splits (printed below; docs/refinement.md
     * "Figures" for the benchmark's 250). */
    if (proven < n - (n + 9) / 10)
        fail_msg("%d of %d soccer optima proven", proven, n);
    printf("branch and bound: %d of %d soccer optima proven; the refiner's worst gap "
           "%+.3f %% (tolerance %.1f %%)\n", proven, n, 100.0 * worst_gap, 100.0 * BNB_GAP_TOL);
}

static void test_deterministic(void **state)
{
    (void)state;
    uint64_t rng = RP_SEED;
    const int n = test_cases(12);
    for (int i = 0; i < n; ++i) {
        sr_refine_problem_t p;
        draw_problem(&rng, i, &p);
        for (int s = 0; s < 2; ++s) {
            const sr_refine_opts_t o = opts_of(strategies[s], 600 + 37 * i, 7 + (uint64_t)i);
            sr_refine_result_t a, b;
            memset(&a, 0, sizeof a);
            memset(&b, 0xff, sizeof b);
            assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &a), SR_OK);
            memset(&work, 0xa5, sizeof work); /* nothing may depend on the workspace */
            assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &b), SR_OK);
            if (memcmp(a.x, b.x, sizeof(double) * (size_t)p.n_vars) != 0 || a.cost != b.cost ||
                a.evals != b.evals || a.predictions != b.predictions)
                fail_msg("case %d strategy %d (seed %u): two runs differ", i, strategies[s],
                         RP_SEED);
        }
    }
}

/* The budget ends the run at exactly max_evals evaluations (in whole-cost units). */
static void test_budget_exact(void **state)
{
    (void)state;
    uint64_t rng = RP_SEED + 1;
    const int64_t budgets[] = {1, 2, 3, 7, 64, 65, 129, 1000, 2345};
    const int n = test_cases(9);
    for (int i = 0; i < n; ++i) {
        sr_refine_problem_t p;
        draw_problem(&rng, i, &p);
        for (int s = 0; s < 2; ++s) {
            const int64_t b = budgets[i % 9];
            const sr_refine_opts_t o = opts_of(strategies[s], b, 3);
            sr_refine_result_t res;
            assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_OK);
            if (res.evals != b || res.predictions < b * p.n_terms ||
                res.predictions >= (b + 1) * p.n_terms || res.deadline_hit || res.wall_us != 0)
                fail_msg("case %d strategy %d (seed %u): budget %lld, %lld evaluations, "
                         "%lld predictions of %d terms",
                         i, strategies[s], RP_SEED, (long long)b, (long long)res.evals,
                         (long long)res.predictions, p.n_terms);
        }
    }
    /* With a wall clock that never reaches the deadline, the same. */
    sr_clock_manual_t manual;
    sr_clock_t wall;
    sr_clock_init_manual(&wall, &manual, 123);
    sr_refine_problem_t p;
    assert_int_equal(rp_waypoint_problem(&rng, 3, &registry, &p), SR_OK);
    for (int s = 0; s < 2; ++s) {
        const sr_refine_opts_t o = opts_of(strategies[s], 777, 3);
        sr_refine_result_t res;
        assert_int_equal(sr_refine_run(&p, &o, &wall, &work, &res), SR_OK);
        assert_int_equal(res.evals, 777);
        assert_false(res.deadline_hit);
        assert_int_equal(res.wall_us, 0);
    }
    /* No variables: one evaluation, the start point. */
    sr_refine_problem_t fixed = p;
    fixed.n_vars = 0;
    for (int t = 0; t < fixed.n_terms; ++t)
        for (int i = 0; i < 8; ++i)
            if (fixed.terms[t].var[i] != SR_REFINE_NO_VAR) {
                fixed.terms[t].params[i] = p.x0[fixed.terms[t].var[i]];
                fixed.terms[t].var[i] = SR_REFINE_NO_VAR;
            }
    sr_refine_opts_t o = opts_of(SR_REFINE_COMPASS, 500, 1);
    sr_refine_result_t res;
    assert_int_equal(sr_refine_run(&fixed, &o, NULL, &work, &res), SR_OK);
    assert_int_equal(res.evals, 1);
    assert_true(res.cost == res.cost_x0 && res.cost == sr_refine_cost(&fixed, NULL));
}

/* The deadline: a clock advancing 100 us per read, a 1000 us deadline. The start is read
 * once, then the clock every 64 evaluations' worth of predictions: the 10th check after the
 * start reads 1000 us and ends the run, after about 640 evaluations, the same ones each
 * time. */
static void test_deadline(void **state)
{
    (void)state;
    uint64_t rng = RP_SEED + 2;
    sr_refine_problem_t p;
    assert_int_equal(rp_waypoint_problem(&rng, 4, &registry, &p), SR_OK);
    for (int s = 0; s < 2; ++s) {
        sr_refine_opts_t o = opts_of(strategies[s], 1000000, 5);
        o.deadline_us = 1000;
        sr_refine_result_t a, b;
        for (int k = 0; k < 2; ++k) {
            tick_clock_t tc = {.now = 5000, .step = 100, .reads = 0};
            sr_clock_t wall;
            assert_int_equal(sr_clock_init(&wall, tick_now, &tc), SR_OK);
            sr_refine_result_t *res = k == 0 ? &a : &b;
            assert_int_equal(sr_refine_run(&p, &o, &wall, &work, res), SR_OK);
            assert_true(res->deadline_hit);
            /* moves predict fewer terms than a whole evaluation: checks drift a little */
            assert_true(res->evals >= 640 && res->evals <= 650);
            assert_int_equal(tc.reads, 1 + 10 + 1); /* start, 10 checks, the final time */
            assert_int_equal(res->wall_us, 1100);
            assert_true(res->cost <= res->cost_x0);
        }
        assert_memory_equal(a.x, b.x, sizeof(double) * (size_t)p.n_vars);
        assert_true(a.cost == b.cost && a.evals == b.evals);
    }
    /* A deadline of 1 us ends the run at the first check; the start point is evaluated. */
    sr_refine_opts_t o = opts_of(SR_REFINE_COMPASS, 1000000, 5);
    o.deadline_us = 1;
    tick_clock_t tc = {.now = 0, .step = 1, .reads = 0};
    sr_clock_t wall;
    sr_clock_init(&wall, tick_now, &tc);
    sr_refine_result_t res;
    assert_int_equal(sr_refine_run(&p, &o, &wall, &work, &res), SR_OK);
    assert_true(res.deadline_hit);
    assert_true(res.evals >= 64 && res.evals <= 65);
    assert_true(res.cost <= res.cost_x0);
}

/* Never worse than the start point, the reported cost is the cost of the reported point
 * (bit for bit), and the point lies in the box. */
static void test_never_worse(void **state)
{
    (void)state;
    uint64_t rng = RP_SEED + 3;
    const int64_t budgets[] = {1, 2, 5, 30, 200, 1500};
    const int n = test_cases(30);
    for (int i = 0; i < n; ++i) {
        sr_refine_problem_t p;
        draw_problem(&rng, i, &p);
        for (int s = 0; s < 2; ++s) {
            const sr_refine_opts_t o = opts_of(strategies[s], budgets[i % 6], (uint64_t)i);
            sr_refine_result_t res;
            assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_OK);
            const double c0 = sr_refine_cost(&p, p.x0);
            bool inside = true;
            for (int v = 0; v < p.n_vars; ++v)
                inside = inside && res.x[v] >= p.lo[v] && res.x[v] <= p.hi[v];
            if (!(res.cost <= c0) || res.cost_x0 != c0 || res.cost != sr_refine_cost(&p, res.x) ||
                !inside)
                fail_msg("case %d strategy %d (seed %u): cost %.17g, start %.17g, inside %d",
                         i, strategies[s], RP_SEED, res.cost, c0, inside);
        }
    }
}

/* ---- known optima ------------------------------------------------------------------ */

static void test_known_optimum(void **state)
{
    (void)state;
    assert_int_equal(sr_model_validate(&cliff_model), SR_OK);
    sr_refine_problem_t p;
    cliff_problem(&p);
    assert_int_equal(sr_refine_problem_validate(&p), SR_OK);
    /* The model as described: the start, the cliff's edge, the optimum at both ends. */
    const double opt = 9.0 - 0.75 * RP_PI;
    const double edge[2] = {1.0, 0.5}, at_pi[2] = {RP_PI, 0.5}, at_mpi[2] = {-RP_PI, 0.5};
    assert_true(fabs(sr_refine_cost(&p, p.x0) - (10.0 + 0.25 * RP_PI)) < 1e-12);
    assert_true(fabs(sr_refine_cost(&p, edge) - (8.5 + 0.5 * (RP_PI / 2 - 1.0))) < 1e-12);
    assert_true(fabs(sr_refine_cost(&p, at_pi) - opt) < 1e-12);
    assert_true(fabs(sr_refine_cost(&p, at_mpi) - opt) < 1e-12);
    for (int s = 0; s < 2; ++s) {
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            const sr_refine_opts_t o = opts_of(strategies[s], 4000, seed);
            sr_refine_result_t res;
            assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_OK);
            if (!(res.cost >= opt - 1e-12 && res.cost <= opt + 2e-3) ||
                fabs(fabs(res.x[0]) - RP_PI) > 2e-3 || res.x[1] < 0.5 - 2e-3)
                fail_msg("strategy %d seed %llu: cost %.9f at (%.6f, %.6f), optimum %.9f",
                         strategies[s], (unsigned long long)seed, res.cost, res.x[0], res.x[1],
                         opt);
        }
    }
}

/* The chain of two hand-overs: both strategies at least as good as the best point of a
 * 181 x 181 grid over the two headings (the speeds at the top: every leaf falls with
 * vtrag, and vtra does not count), and within 2e-3 of each other. */
static void test_known_optimum_chain(void **state)
{
    (void)state;
    sr_refine_problem_t p;
    cliff_chain(&p);
    assert_int_equal(sr_refine_problem_validate(&p), SR_OK);
    double grid = INFINITY;
    const int g = 181;
    for (int a = 0; a < g; ++a) {
        for (int b = 0; b < g; ++b) {
            const double x[4] = {-RP_PI + 2.0 * RP_PI * a / (g - 1), 0.5,
                                 -RP_PI + 2.0 * RP_PI * b / (g - 1), 0.5};
            grid = fmin(grid, sr_refine_cost(&p, x));
        }
    }
    double found[2];
    for (int s = 0; s < 2; ++s) {
        const sr_refine_opts_t o = opts_of(strategies[s], 20000, 1);
        sr_refine_result_t res;
        assert_int_equal(sr_refine_run(&p, &o, NULL, &work, &res), SR_OK);
        found[s] = res.cost;
        if (!(res.cost <= grid + 1e-9))
            fail_msg("strategy %d: %.9f, above the grid's %.9f", strategies[s], res.cost, grid);
    }
    assert_true(fabs(found[0] - found[1]) <= 2e-3);
}

/* ---- sr_refine_chain ------------------------------------------------------------- */

static const rp_soccer_t paper_scene = {
    .robot = {0.0, 1.0, 0.0, 0.0}, .ball = {3.0, 1.0}, .goal = {1.0, 3.0, 2.6}};

static void test_chain_modes(void **state)
{
    (void)state;
    static sr_chain_t chain, before;
    sr_refine_opts_t o;
    sr_refine_opts_default(&o);
    sr_refine_problem_t p;
    sr_refine_result_t res;

    /* Refined: phig (13) and vtrag (14) are variables of both terms. */
    assert_int_equal(rp_soccer_chain(&chain, &paper_scene, SR_CHAIN_MODE_REFINED), SR_OK);
    before = chain;
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_REFINED,
                                     &registry, &o, NULL, &work, &p, &res),
                     SR_OK);
    assert_int_equal(p.n_vars, 2);
    assert_int_equal(p.n_terms, 2);
    assert_true(p.lo[0] == -RP_PI && p.hi[0] == RP_PI && p.lo[1] == 0.0 && p.hi[1] == RP_V_HI);
    for (int t = 0; t < 2; ++t) {
        assert_int_equal(p.terms[t].var[SR_ACTIONS_P_PHIG - 4 * t], 0);
        assert_int_equal(p.terms[t].var[SR_ACTIONS_P_VTRAG - 4 * t], 1);
    }
    for (int i = 0; i < SR_ACTIONS_N_START; ++i) { /* the measured start, never a variable */
        assert_int_equal(p.terms[0].var[i], SR_REFINE_NO_VAR);
        assert_true(p.terms[0].params[i] == paper_scene.robot[i]);
    }
    assert_true(res.evals == o.max_evals && res.cost <= res.cost_x0);
    assert_true(res.cost == sr_refine_cost(&p, res.x));
    for (int32_t k = 0; k < chain.n_values; ++k) {
        const sr_chain_value_t *v = &chain.values[k];
        if (v->id == 13)
            assert_true(v->value == res.x[0]);
        else if (v->id == 14)
            assert_true(v->value == res.x[1]);
        else
            assert_true(v->value == before.values[k].value);
    }
    /* The refined choice is at least as good for the chain as the default fill. */
    assert_true(res.cost_x0 == sr_refine_cost(&p, p.x0));

    /* Greedy: the same two variables, the approach's own term only. */
    assert_int_equal(rp_soccer_chain(&chain, &paper_scene, SR_CHAIN_MODE_GREEDY), SR_OK);
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_GREEDY,
                                     &registry, &o, NULL, &work, &p, &res),
                     SR_OK);
    assert_int_equal(p.n_vars, 2);
    assert_int_equal(p.n_terms, 1);
    assert_int_equal(res.evals, o.max_evals);

    /* Default: nothing to do, nothing changed. */
    assert_int_equal(rp_soccer_chain(&chain, &paper_scene, SR_CHAIN_MODE_DEFAULT), SR_OK);
    before = chain;
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_DEFAULT,
                                     &registry, &o, NULL, &work, &p, &res),
                     SR_OK);
    assert_int_equal(p.n_vars, 0);
    assert_int_equal(res.evals, 0);
    assert_memory_equal(chain.values, before.values, sizeof chain.values);

    /* As the dribble starts, its start (11-14) is measured: no variable is left. */
    assert_int_equal(rp_soccer_chain(&chain, &paper_scene, SR_CHAIN_MODE_REFINED), SR_OK);
    const double at_ball[4] = {3.0, 1.0, 0.7, 0.2};
    before = chain;
    assert_int_equal(sr_refine_chain(&chain, 1, at_ball, SR_CHAIN_MODE_REFINED, &registry, &o,
                                     NULL, &work, &p, &res),
                     SR_OK);
    assert_int_equal(p.n_vars, 0);
    assert_int_equal(p.n_terms, 1);
    for (int i = 0; i < SR_ACTIONS_N_START; ++i) {
        assert_int_equal(p.terms[0].var[i], SR_REFINE_NO_VAR);
        assert_true(p.terms[0].params[i] == at_ball[i]);
    }
    assert_int_equal(res.evals, 1);
    assert_memory_equal(chain.values, before.values, sizeof chain.values);
}

static void test_chain_errors(void **state)
{
    (void)state;
    static sr_chain_t chain, before;
    sr_refine_opts_t o;
    sr_refine_opts_default(&o);
    sr_refine_problem_t p;
    sr_refine_result_t res;
    assert_int_equal(rp_soccer_chain(&chain, &paper_scene, SR_CHAIN_MODE_REFINED), SR_OK);
    before = chain;

    /* No dribbleBall model: SR_E_NO_MODEL, the values as they were. */
    const sr_model_t *approach = NULL;
    assert_int_equal(sr_model_find(&registry, SR_ACTIONS_APPROACH_BALL, &approach), SR_OK);
    const sr_model_t *only[1] = {approach};
    sr_model_registry_t partial;
    assert_int_equal(sr_model_registry_init(&partial, only, 1), SR_OK);
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_REFINED,
                                     &partial, &o, NULL, &work, &p, &res),
                     SR_E_NO_MODEL);
    assert_memory_equal(chain.values, before.values, sizeof chain.values);
    /* ... though greedy refinement of the approach alone needs only its own model. */
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_GREEDY,
                                     &partial, &o, NULL, &work, &p, &res),
                     SR_OK);
    chain = before;
    sr_model_registry_t empty;
    assert_int_equal(sr_model_registry_init(&empty, NULL, 0), SR_OK);
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_GREEDY, &empty,
                                     &o, NULL, &work, &p, &res),
                     SR_E_NO_MODEL);
    assert_memory_equal(chain.values, before.values, sizeof chain.values);

    /* Bad indices, modes, arguments and lifecycle. */
    const int32_t bad_first[] = {-1, 2, 100};
    for (int i = 0; i < 3; ++i)
        assert_int_equal(sr_refine_chain(&chain, bad_first[i], paper_scene.robot,
                                         SR_CHAIN_MODE_REFINED, &registry, &o, NULL, &work, &p,
                                         &res),
                         SR_E_ARG);
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, 7, &registry, &o, NULL, &work,
                                     &p, &res),
                     SR_E_MODE);
    assert_int_equal(sr_refine_chain(&chain, 0, NULL, SR_CHAIN_MODE_REFINED, &registry, &o, NULL,
                                     &work, &p, &res),
                     SR_E_ARG);
    assert_int_equal(sr_refine_chain(NULL, 0, paper_scene.robot, SR_CHAIN_MODE_REFINED, &registry,
                                     &o, NULL, &work, &p, &res),
                     SR_E_ARG);
    sr_refine_opts_t bad = o;
    bad.deadline_us = 0;
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_REFINED,
                                     &registry, &bad, NULL, &work, &p, &res),
                     SR_E_CONFIG);
    assert_memory_equal(chain.values, before.values, sizeof chain.values);
    chain.filled = false;
    assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, SR_CHAIN_MODE_REFINED,
                                     &registry, &o, NULL, &work, &p, &res),
                     SR_E_LIFECYCLE);
}

/* ---- no heap ----------------------------------------------------------------------- */

static void test_no_heap(void **state)
{
    (void)state;
    /* The counter counts: this file's own calls go through the wrappers too. */
    const long c0 = heap_calls;
    void *volatile q = malloc(16);
    assert_non_null(q);
    free(q);
    assert_int_equal(heap_calls - c0, 2);

    uint64_t rng = RP_SEED + 4;
    static sr_refine_problem_t problems[4];
    assert_int_equal(rp_waypoint_problem(&rng, 5, &registry, &problems[0]), SR_OK);
    assert_int_equal(rp_waypoint_problem(&rng, 10, &registry, &problems[1]), SR_OK);
    cliff_chain(&problems[2]);
    cliff_problem(&problems[3]);
    static sr_chain_t chain;
    assert_int_equal(rp_soccer_chain(&chain, &paper_scene, SR_CHAIN_MODE_REFINED), SR_OK);
    sr_clock_manual_t manual;
    sr_clock_t wall;
    sr_clock_init_manual(&wall, &manual, 0);

    const long before = heap_calls;
    for (int s = 0; s < 2; ++s) {
        for (int i = 0; i < 4; ++i) {
            const sr_refine_opts_t o = opts_of(strategies[s], 3000, 1);
            sr_refine_result_t res;
            assert_int_equal(sr_refine_run(&problems[i], &o, i % 2 ? &wall : NULL, &work, &res),
                             SR_OK);
        }
        sr_refine_opts_t o = opts_of(strategies[s], 3000, 1);
        sr_refine_problem_t p;
        sr_refine_result_t res;
        for (int32_t mode = 0; mode <= 2; ++mode)
            assert_int_equal(sr_refine_chain(&chain, 0, paper_scene.robot, mode, &registry, &o,
                                             &wall, &work, &p, &res),
                             SR_OK);
        /* the deadline path too */
        tick_clock_t tc = {.now = 0, .step = 1000, .reads = 0};
        sr_clock_t ticking;
        sr_clock_init(&ticking, tick_now, &tc);
        o.deadline_us = 2000;
        sr_refine_result_t r2;
        assert_int_equal(sr_refine_run(&problems[0], &o, &ticking, &work, &r2), SR_OK);
        assert_true(r2.deadline_hit);
    }
    assert_int_equal(heap_calls - before, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_opts),
        cmocka_unit_test(test_problem),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_budget_exact),
        cmocka_unit_test(test_deadline),
        cmocka_unit_test(test_never_worse),
        cmocka_unit_test(test_known_optimum),
        cmocka_unit_test(test_known_optimum_chain),
        cmocka_unit_test(test_chain_modes),
        cmocka_unit_test(test_chain_errors),
        cmocka_unit_test(test_no_heap),
        cmocka_unit_test(test_bnb_bound),
        cmocka_unit_test(test_bnb_soccer_optimum),
    };
    return cmocka_run_group_tests(tests, setup_models, NULL);
}
