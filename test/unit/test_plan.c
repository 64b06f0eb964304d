/* Plan: the compiled binding tables validate (and broken copies do not, with their codes);
 * the paper's soccer plan instantiates into the chain offline/seamless/domain/soccer.py chain()
 * builds; the doors plan through the corridor; every rejection with its code and where
 * (err step / link); relative ranges; a producer's range intersected over two outgoing
 * links; NaN and inf in symbols, ranges and the state; the capacities.
 *
 * The registry the plans go through is the test's own: the compiled tables
 * (sr_bindings_all) and test-only domains after them, as any application builds one. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sr_bindings.h"
#include "sr/plan.h"

#define PI 3.14159265358979323846
#define N_START SR_ACTIONS_N_START

/* ---- test-only domains --------------------------------------------------------------- */

#define TEST_DOMAIN 90      /* relative link ranges, two outgoing links, bound producers */
#define WIDE_DOMAIN 91      /* more free values than a chain may refine */
#define BROKEN_DOMAIN 92    /* a table that does not validate */

enum { K_POSE = 0, K_TABLE = 1 };
enum { OP_GO = 0, OP_LOOK = 1, OP_NOCTL = 2 };
enum { PRE_AT = 0, PRE_NEAR = 1, PRE_CLEAR = 2, PRE_FIXED = 3 };

static const char *const test_kinds[] = {"pose", "table"};

#define MEAS {.source = SR_PLAN_SRC_MEASURED, .arg = -1}
#define ARG(a, c) {.source = SR_PLAN_SRC_ARG, .arg = (a), .coord = (c)}
#define FREE(a, c, l, h) {.source = SR_PLAN_SRC_FREE, .arg = (a), .coord = (c), .lo = (l), .hi = (h)}
#define CONST(v) {.source = SR_PLAN_SRC_CONST, .arg = -1, .value = (v)}

static const sr_plan_operator_t test_ops[] = {
    /* (go ?from ?to - pose): anywhere within 1 m of ?to, its heading, at most 2 m/s */
    {.name = "go", .action_type = SR_ACTIONS_GOTO_POSE, .arity = 2, .arg_kind = {K_POSE, K_POSE},
     .n_params = 8,
     .params = {MEAS, MEAS, MEAS, MEAS, FREE(1, 0, -1.0, 1.0), FREE(1, 1, -1.0, 1.0), ARG(1, 2),
                FREE(-1, 0, 0.0, 2.0)}},
    /* (look ?from - pose ?t - table): to the table's pose, at rest */
    {.name = "look", .action_type = SR_ACTIONS_GOTO_POSE, .arity = 2,
     .arg_kind = {K_POSE, K_TABLE}, .n_params = 8,
     .params = {MEAS, MEAS, MEAS, MEAS, ARG(1, 0), ARG(1, 1), ARG(1, 2), CONST(0.0)}},
    {.name = "wave", .action_type = 0, .arity = 1, .arg_kind = {K_POSE}, .n_params = 0},
};

static const sr_plan_link_rule_t test_links[] = {
    /* go (at ?from): the start is the producer's end, passed at most at 1 m/s */
    {.precondition = "(at ?from)", .consumer_op = OP_GO, .n_ranges = 1, .range_param = {7},
     .range_arg = {-1}, .lo = {0.0}, .hi = {1.0}, .n_shared = 4,
     .shared_producer = {4, 5, 6, 7}, .shared_consumer = {0, 1, 2, 3}},
    /* look (near ?t): the producer stops within 0.2 m (x) and 0.3 m (y) of the table */
    {.precondition = "(near ?t)", .consumer_op = OP_LOOK, .n_ranges = 2, .range_param = {4, 5},
     .range_arg = {1, 1}, .range_coord = {0, 1}, .lo = {-0.2, -0.3}, .hi = {0.2, 0.3},
     .n_shared = 4, .shared_producer = {4, 5, 6, 7}, .shared_consumer = {0, 1, 2, 3}},
    /* go (clear): a later go wants the producer through at 0.2 .. 0.5 m/s; shares nothing */
    {.precondition = "(clear)", .consumer_op = OP_GO, .n_ranges = 1, .range_param = {7},
     .range_arg = {-1}, .lo = {0.2}, .hi = {0.5}},
    /* look (fixed): the producer's heading (bound) within 0.1 rad of 0 */
    {.precondition = "(fixed)", .consumer_op = OP_LOOK, .n_ranges = 1, .range_param = {6},
     .range_arg = {-1}, .lo = {-0.1}, .hi = {0.1}},
};

static const sr_plan_domain_t test_domain = {
    .abi = SR_PLAN_ABI, .id = TEST_DOMAIN, .name = "test", .n_kinds = 2,
    .kind_names = test_kinds, .n_ops = 3, .ops = test_ops, .n_links = 4, .links = test_links};

/* Six free values per step, three of them handed on: three steps have 6 + 5 + 5 = 16
 * free ids, four 21. */
static const sr_plan_operator_t wide_ops[] = {
    {.name = "roam", .action_type = SR_ACTIONS_GOTO_POSE, .arity = 1, .arg_kind = {0},
     .n_params = 8,
     .params = {MEAS, MEAS, FREE(-1, 0, -1.0, 1.0), FREE(-1, 0, 0.0, 1.0),
                FREE(0, 0, -1.0, 1.0), FREE(0, 1, -1.0, 1.0), FREE(0, 2, -1.0, 1.0),
                FREE(-1, 0, 0.0, 1.0)}},
};
static const sr_plan_link_rule_t wide_links[] = {
    {.precondition = "(at)", .consumer_op = 0, .n_shared = 3, .shared_producer = {4, 5, 6},
     .shared_consumer = {0, 1, 2}},
};
static const sr_plan_domain_t wide_domain = {
    .abi = SR_PLAN_ABI, .id = WIDE_DOMAIN, .name = "wide", .n_kinds = 1,
    .kind_names = test_kinds, .n_ops = 1, .ops = wide_ops, .n_links = 1, .links = wide_links};

/* An argument of a kind the table does not have. */
static const sr_plan_operator_t broken_ops[] = {
    {.name = "go", .action_type = SR_ACTIONS_GOTO_POSE, .arity = 2, .arg_kind = {K_POSE, 5},
     .n_params = 8,
     .params = {MEAS, MEAS, MEAS, MEAS, ARG(1, 0), ARG(1, 1), ARG(1, 2), CONST(0.0)}},
};
static const sr_plan_domain_t broken_domain = {
    .abi = SR_PLAN_ABI, .id = BROKEN_DOMAIN, .name = "broken", .n_kinds = 1,
    .kind_names = test_kinds, .n_ops = 1, .ops = broken_ops};

static const sr_plan_domain_t *const test_domains[] = {&test_domain, &wide_domain,
                                                       &broken_domain};
#define N_TEST_DOMAINS ((int32_t)(sizeof test_domains / sizeof test_domains[0]))

/* The compiled tables, then the test's (all but the broken one, which no registry takes). */
static const sr_plan_domain_t *all_domains[SR_BINDINGS_COUNT + N_TEST_DOMAINS];
static sr_plan_registry_t domains;

static int setup_domains(void **state)
{
    (void)state;
    int32_t n = 0;
    for (int32_t i = 0; i < SR_BINDINGS_COUNT; ++i)
        all_domains[n++] = sr_bindings_all[i];
    for (int32_t i = 0; i < N_TEST_DOMAINS; ++i)
        if (test_domains[i] != &broken_domain)
            all_domains[n++] = test_domains[i];
    return sr_plan_registry_init(&domains, all_domains, n) == SR_OK ? 0 : -1;
}

/* Through the test's registry. */
static sr_status instantiate(const sr_plan_t *p, const sr_actions_state_t *s, sr_chain_t *c,
                             sr_plan_error_t *err)
{
    return sr_plan_instantiate(&domains, p, s, c, err);
}

/* ---- helpers ------------------------------------------------------------------------- */

static sr_chain_t chain, ref;
static sr_plan_t plan;

static int32_t op_id(const sr_plan_domain_t *d, const char *name)
{
    for (int32_t i = 0; i < d->n_ops; ++i)
        if (strcmp(d->ops[i].name, name) == 0)
            return i;
    fail_msg("operator %s not in %s", name, d->name);
    return -1;
}

static int32_t rule_id(const sr_plan_domain_t *d, int32_t consumer_op, const char *pre)
{
    for (int32_t i = 0; i < d->n_links; ++i)
        if (d->links[i].consumer_op == consumer_op && strcmp(d->links[i].precondition, pre) == 0)
            return i;
    fail_msg("no rule (%s, %s) in %s", d->ops[consumer_op].name, pre, d->name);
    return -1;
}

static int32_t kind_id(const sr_plan_domain_t *d, const char *name)
{
    for (int32_t i = 0; i < d->n_kinds; ++i)
        if (strcmp(d->kind_names[i], name) == 0)
            return i;
    fail_msg("no kind %s in %s", name, d->name);
    return -1;
}

static void expect_fail(sr_status st, int32_t step, int32_t link)
{
    sr_plan_error_t err = {-7, -7};
    const sr_status got = instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err);
    if (got != st || err.step != step || err.link != link)
        fail_msg("expected %s at step %d link %d, got %s at step %d link %d",
                 sr_status_name(st), step, link, sr_status_name(got), err.step, err.link);
    assert_false(chain.valid);
}

static sr_chain_param_t bound(int32_t id, double v)
{
    return (sr_chain_param_t){.id = id, .is_free = false, .value = v};
}

static sr_chain_param_t range(int32_t id, double lo, double hi)
{
    return (sr_chain_param_t){.id = id, .is_free = true, .lo = lo, .hi = hi};
}

/* The resolved value of action a's parameter i. */
static const sr_chain_value_t *val(const sr_chain_t *c, int32_t a, int32_t i)
{
    return &c->values[c->slot[a][i]];
}

/* The actions as instantiated, field by field (not the padding). */
static void assert_same_actions(const sr_chain_t *a, const sr_chain_t *b)
{
    assert_int_equal(a->n_actions, b->n_actions);
    for (int32_t k = 0; k < a->n_actions; ++k) {
        assert_int_equal(a->actions[k].type, b->actions[k].type);
        assert_int_equal(a->actions[k].n_params, b->actions[k].n_params);
        for (int32_t i = 0; i < a->actions[k].n_params; ++i) {
            const sr_chain_param_t *p = &a->actions[k].params[i], *q = &b->actions[k].params[i];
            assert_int_equal(p->id, q->id);
            assert_int_equal(p->is_free, q->is_free);
            if (p->is_free)
                assert_true(p->lo == q->lo && p->hi == q->hi);
            else
                assert_memory_equal(&p->value, &q->value, sizeof p->value);
        }
    }
}

/* Same actions, same free/bound parameters with the same resolved ranges and values, and
 * the same sharing (which parameters are one value), whatever the ids. */
static void assert_same_chain(const sr_chain_t *a, const sr_chain_t *b)
{
    assert_int_equal(a->n_actions, b->n_actions);
    assert_int_equal(a->n_values, b->n_values);
    assert_int_equal(a->n_free, b->n_free);
    for (int32_t k = 0; k < a->n_actions; ++k) {
        assert_int_equal(a->actions[k].type, b->actions[k].type);
        assert_int_equal(a->actions[k].n_params, b->actions[k].n_params);
        for (int32_t i = 0; i < a->actions[k].n_params; ++i) {
            const sr_chain_value_t *va = val(a, k, i), *vb = val(b, k, i);
            if (va->is_free != vb->is_free || va->value != vb->value ||
                (va->is_free && (va->lo != vb->lo || va->hi != vb->hi)))
                fail_msg("action %d param %d: free %d/%d value %.17g/%.17g range "
                         "[%.17g, %.17g]/[%.17g, %.17g]", k, i, va->is_free, vb->is_free,
                         va->value, vb->value, va->lo, va->hi, vb->lo, vb->hi);
            for (int32_t l = 0; l < a->n_actions; ++l)
                for (int32_t j = 0; j < a->actions[l].n_params; ++j)
                    assert_int_equal(a->slot[k][i] == a->slot[l][j],
                                     b->slot[k][i] == b->slot[l][j]);
        }
    }
}

/* ---- soccer: the paper's plan -------------------------------------------------------- */

/* The scenario: robot, ball, goal (soccer.py's scenario.robot/ball/goal). */
static const double RX = -2.5, RY = 1.25, RPHI = 0.4, RV = 0.3;
static const double BX = 1.5, BY = -0.75, GX = 5.0, GY = 2.0, GPHI = 0.6;

static sr_actions_state_t soccer_state(void)
{
    return (sr_actions_state_t){.x = RX, .y = RY, .phi = RPHI, .v = RV, .omega = 0.1,
                                .ball_x = BX, .ball_y = BY};
}

/* (approachBall startpose ballpos) (dribbleBall ballpos goalpose), symbols in the planner
 * node's order (sorted names: ballpos, goalpose, startpose), one link 1 -> 2 on dribbleBall's
 * (at ?from) with the table's vtrag range [0, 0.3] again, as the node sends it. */
static void soccer_plan(sr_plan_t *p)
{
    const sr_plan_domain_t *d = &sr_bindings_soccer;
    const int32_t pose = kind_id(d, "pose");
    const int32_t approach = op_id(d, "approachBall"), dribble = op_id(d, "dribbleBall");
    memset(p, 0, sizeof *p);
    p->seq = 7;
    p->epoch = 3;
    p->mode = SR_CHAIN_MODE_DEFAULT;
    p->domain = d->id;
    p->abi = SR_PLAN_ABI;
    p->n_symbols = 3;
    p->symbols[0] = (sr_plan_symbol_t){pose, {BX, BY, 0.0, 0.0}};
    p->symbols[1] = (sr_plan_symbol_t){pose, {GX, GY, GPHI, 0.0}};
    p->symbols[2] = (sr_plan_symbol_t){pose, {RX, RY, RPHI, RV}};
    p->n_steps = 2;
    p->steps[0] = (sr_plan_step_t){approach, 2, {2, 0}};
    p->steps[1] = (sr_plan_step_t){dribble, 2, {0, 1}};
    p->n_links = 1;
    p->links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2,
                                   .precondition = rule_id(d, dribble, "(at ?from)"),
                                   .n_ranges = 1, .param = {SR_ACTIONS_P_VTRAG}, .lo = {0.0},
                                   .hi = {0.3}};
}

/* offline/seamless/domain/soccer.py chain(), transcribed: approachBall from the dribbler point of
 * the robot to the ball, phig free in HEADING, vtrag in ROBOT_SPEED; dribbleBall from the
 * ball (ids 11-14 shared) with phi in HEADING and vtra in DRIBBLE_ENTRY_SPEED, to the goal
 * pose at rest. */
static void soccer_py_chain(sr_chain_t *c)
{
    const double sx = RX + 0.34 * cos(RPHI), sy = RY + 0.34 * sin(RPHI);
    sr_chain_reset(c);
    const sr_chain_action_t a = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, sx), bound(2, sy), bound(3, RPHI), bound(4, RV), bound(11, BX),
                   bound(12, BY), range(13, -PI, PI), range(14, 0.0, 2.0)}};
    const sr_chain_action_t d = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, BX), bound(12, BY), range(13, -PI, PI), range(14, 0.0, 0.3),
                   bound(21, GX), bound(22, GY), bound(23, GPHI), bound(24, 0.0)}};
    assert_int_equal(sr_chain_add(c, &a), SR_OK);
    assert_int_equal(sr_chain_add(c, &d), SR_OK);
    assert_int_equal(sr_chain_validate(c), SR_OK);
}

static void test_tables_validate(void **state)
{
    (void)state;
    /* The generated list: SR_BINDINGS_COUNT tables by name, then a NULL. */
    for (int32_t i = 0; i < SR_BINDINGS_COUNT; ++i) {
        const sr_plan_domain_t *d = sr_bindings_all[i];
        assert_non_null(d);
        if (sr_plan_domain_validate(d) != SR_OK)
            fail_msg("table %s: %s", d->name, sr_status_str(sr_plan_domain_validate(d)));
        assert_ptr_equal(sr_plan_find_domain(&domains, d->id), d); /* ids unique */
        if (i > 0)
            assert_true(strcmp(sr_bindings_all[i - 1]->name, d->name) < 0);
    }
    assert_null(sr_bindings_all[SR_BINDINGS_COUNT]);
    sr_plan_registry_t shipped;
    assert_int_equal(sr_plan_registry_init(&shipped, sr_bindings_all, SR_BINDINGS_COUNT), SR_OK);
    assert_int_equal(shipped.n_domains, SR_BINDINGS_COUNT);
    assert_ptr_equal(sr_plan_find_domain(&shipped, 1), &sr_bindings_soccer);
    assert_null(sr_plan_find_domain(&shipped, TEST_DOMAIN));
    assert_null(sr_plan_find_domain(NULL, 1));
    assert_int_equal(domains.n_domains, SR_BINDINGS_COUNT + 2);
    assert_ptr_equal(sr_plan_find_domain(&domains, TEST_DOMAIN), &test_domain);
    assert_ptr_equal(sr_plan_find_domain(&domains, 1), &sr_bindings_soccer);
    assert_string_equal(sr_plan_find_domain(&domains, 2)->name, "doors");
    assert_string_equal(sr_plan_find_domain(&domains, 3)->name, "kitchen");
    assert_null(sr_plan_find_domain(&domains, 77));
    assert_int_equal(sr_plan_domain_validate(&test_domain), SR_OK);
    assert_int_equal(sr_plan_domain_validate(&wide_domain), SR_OK);
    assert_int_equal(sr_plan_domain_validate(NULL), SR_E_ARG);
}

/* A copy of the soccer table to break, one field at a time. */
static sr_plan_domain_t dom;
static sr_plan_operator_t ops[2];
static sr_plan_link_rule_t links[1];

static void fresh_soccer_copy(void)
{
    dom = sr_bindings_soccer;
    assert_int_equal(dom.n_ops, 2);
    assert_int_equal(dom.n_links, 1);
    memcpy(ops, dom.ops, sizeof ops);
    memcpy(links, dom.links, sizeof links);
    dom.ops = ops;
    dom.links = links;
    assert_int_equal(sr_plan_domain_validate(&dom), SR_OK);
}

#define BROKEN(stmt, code)                                                                 \
    do {                                                                                   \
        fresh_soccer_copy();                                                               \
        stmt;                                                                              \
        assert_int_equal(sr_plan_domain_validate(&dom), (code));                           \
    } while (0)

static void test_broken_table(void **state)
{
    (void)state;
    const int32_t a = op_id(&sr_bindings_soccer, "approachBall");
    BROKEN(dom.abi = SR_PLAN_ABI + 1, SR_E_PLAN_DOMAIN);
    BROKEN(dom.n_ops = -1, SR_E_CAPACITY);
    BROKEN(dom.ops = NULL, SR_E_CONFIG);
    BROKEN(dom.name = NULL, SR_E_CONFIG);
    BROKEN(ops[a].action_type = 42, SR_E_ACTION_TYPE);
    BROKEN(ops[a].n_params = 7, SR_E_PARAM_COUNT);
    BROKEN(ops[a].action_type = 0, SR_E_PARAM_COUNT); /* no controller, but 8 params */
    BROKEN(ops[a].arity = 5, SR_E_CAPACITY);
    BROKEN(ops[a].arg_kind[1] = 1, SR_E_CONFIG);      /* soccer has one kind */
    BROKEN(ops[a].params[6].source = 9, SR_E_CONFIG);
    BROKEN(ops[a].params[4].arg = 2, SR_E_CONFIG);    /* ARG outside the arity */
    BROKEN(ops[a].params[4].coord = 4, SR_E_CONFIG);
    BROKEN(ops[a].params[4].source = SR_PLAN_SRC_MEASURED, SR_E_CONFIG); /* not a start */
    BROKEN(ops[a].params[6].lo = 4.0, SR_E_RANGE);
    BROKEN(ops[a].params[6].hi = NAN, SR_E_NOT_FINITE);
    BROKEN(ops[a].params[6].hi = INFINITY, SR_E_NOT_FINITE);
    BROKEN((ops[a].params[6].arg = 1, ops[a].params[6].coord = -1), SR_E_CONFIG);
    BROKEN((ops[a].params[7].source = SR_PLAN_SRC_CONST, ops[a].params[7].value = NAN),
           SR_E_NOT_FINITE);
    BROKEN(ops[a].params[7].at_end = 2, SR_E_CONFIG);
    BROKEN((ops[a].params[7].at_end = 1, ops[a].params[7].end_value = INFINITY),
           SR_E_NOT_FINITE);
    BROKEN(ops[a].params[0].at_end = 1, SR_E_CONFIG);  /* a measured start at the end */
    BROKEN(links[0].consumer_op = 2, SR_E_CONFIG);
    BROKEN(links[0].precondition = NULL, SR_E_CONFIG);
    BROKEN(links[0].n_ranges = 5, SR_E_CAPACITY);
    BROKEN(links[0].n_shared = -1, SR_E_CAPACITY);
    BROKEN(links[0].range_param[0] = 8, SR_E_CONFIG);  /* past any action */
    BROKEN(links[0].range_param[0] = 3, SR_E_CONFIG);  /* a start, not the end state */
    BROKEN(links[0].range_arg[0] = 2, SR_E_CONFIG);
    BROKEN((links[0].range_arg[0] = 0, links[0].range_coord[0] = 4), SR_E_CONFIG);
    BROKEN(links[0].lo[0] = 0.5, SR_E_RANGE);
    BROKEN(links[0].hi[0] = NAN, SR_E_NOT_FINITE);
    BROKEN(links[0].shared_consumer[0] = 4, SR_E_CONFIG);
    BROKEN(links[0].shared_producer[0] = 2, SR_E_CONFIG);
}

static void test_soccer_plan_is_the_soccer_py_chain(void **state)
{
    (void)state;
    const sr_actions_state_t s = soccer_state();
    for (int32_t mode = SR_CHAIN_MODE_DEFAULT; mode <= SR_CHAIN_MODE_REFINED; ++mode) {
        soccer_plan(&plan);
        plan.mode = (int8_t)mode;
        sr_plan_error_t err = {-7, -7};
        assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_OK);
        assert_true(err.step == 0 && err.link == -1);
        assert_true(chain.valid);
        soccer_py_chain(&ref);
        assert_same_chain(&chain, &ref);
        assert_int_equal(chain.n_free, 2);
        /* The ids: step k's parameter i is 8k + i, dribbleBall's start is approachBall's
         * end (one id each). */
        for (int32_t i = 0; i < 8; ++i)
            assert_int_equal(chain.actions[0].params[i].id, 8 + i);
        for (int32_t i = 0; i < N_START; ++i)
            assert_int_equal(chain.actions[1].params[i].id, 8 + N_START + i);
        for (int32_t i = N_START; i < 8; ++i)
            assert_int_equal(chain.actions[1].params[i].id, 16 + i);
        /* Each action's own ranges read like the Python reference's: vtrag and vtra are
         * one id, [0, 2] cut to [0, 0.3] by the link. */
        assert_true(chain.actions[0].params[7].lo == 0.0 && chain.actions[0].params[7].hi == 0.3);
        assert_true(chain.actions[1].params[3].lo == 0.0 && chain.actions[1].params[3].hi == 0.3);
        assert_true(chain.actions[0].params[6].lo == -PI && chain.actions[0].params[6].hi == PI);
        /* Filled, the two chains give the same values bit for bit. */
        assert_int_equal(sr_chain_fill(&chain, plan.mode), SR_OK);
        assert_int_equal(sr_chain_fill(&ref, plan.mode), SR_OK);
        for (int32_t k = 0; k < 2; ++k) {
            double p[8], q[8];
            assert_int_equal(sr_chain_params(&chain, k, p), SR_OK);
            assert_int_equal(sr_chain_params(&ref, k, q), SR_OK);
            assert_memory_equal(p, q, sizeof p);
        }
    }
    /* Without the message's range the table's alone gives the same chain. */
    soccer_py_chain(&ref);
    soccer_plan(&plan);
    plan.links[0].n_ranges = 0;
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_OK);
    assert_same_chain(&chain, &ref);
    /* The message may narrow it further. */
    plan.links[0].n_ranges = 1;
    plan.links[0].lo[0] = 0.1;
    plan.links[0].hi[0] = 0.2;
    assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_OK);
    assert_true(val(&chain, 0, 7)->lo == 0.1 && val(&chain, 0, 7)->hi == 0.2);
    /* Instantiation does not depend on what the chain held before (same bits twice). */
    static sr_chain_t again;
    memset(&again, 0xA5, sizeof again);
    assert_int_equal(instantiate(&plan, &s, &again, &err), SR_OK);
    assert_same_actions(&again, &chain);
}

/* The doors corridor (goto door1 door2) (goto door2 door4) (goto door4 door5): the
 * heading through each door free within 1 rad of the door's, the speed through the first
 * two at most 1 m/s (the link), at rest at the last. */
static void test_doors_corridor(void **state)
{
    (void)state;
    const sr_plan_domain_t *d = sr_plan_find_domain(&domains, 2);
    assert_non_null(d);
    const int32_t go = op_id(d, "goto"), at = rule_id(d, go, "(at ?from)");
    memset(&plan, 0, sizeof plan);
    plan.domain = d->id;
    plan.abi = SR_PLAN_ABI;
    plan.n_symbols = 4;
    const double doors[4][4] = {{0, 0, 0, 0}, {0, 3, 1.2, 0}, {4, 3, 0.1, 0}, {4, 0, -1.5, 0}};
    for (int32_t i = 0; i < 4; ++i) {
        plan.symbols[i].kind = kind_id(d, "door");
        memcpy(plan.symbols[i].coord, doors[i], sizeof doors[i]);
    }
    plan.n_steps = 3;
    for (int32_t k = 0; k < 3; ++k)
        plan.steps[k] = (sr_plan_step_t){go, 2, {k, k + 1}};
    plan.n_links = 2;
    plan.links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = at};
    plan.links[1] = (sr_plan_link_t){.producer = 2, .consumer = 3, .precondition = at};
    const sr_actions_state_t s = {.x = 0.1, .y = -0.1, .phi = 1.5, .v = 0.0};
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_OK);
    assert_int_equal(chain.n_actions, 3);
    assert_int_equal(chain.n_free, 5); /* three headings, two speeds */
    for (int32_t k = 0; k < 3; ++k) {
        const sr_chain_action_t *a = &chain.actions[k];
        assert_int_equal(a->type, SR_ACTIONS_GOTO_POSE);
        assert_true(a->params[4].value == doors[k + 1][0] && a->params[5].value == doors[k + 1][1]);
        assert_true(a->params[6].is_free);
        assert_true(a->params[6].lo == doors[k + 1][2] - 1.0 && a->params[6].hi == doors[k + 1][2] + 1.0);
        if (k < 2) {
            assert_true(a->params[7].is_free && a->params[7].lo == 0.0 && a->params[7].hi == 1.0);
            for (int32_t i = 0; i < N_START; ++i) /* the next start is this end */
                assert_int_equal(chain.actions[k + 1].params[i].id, a->params[N_START + i].id);
        } else {
            assert_false(a->params[7].is_free); /* at_end: at rest */
            assert_true(a->params[7].value == 0.0);
        }
    }
    assert_true(chain.actions[0].params[0].value == s.x && chain.actions[0].params[2].value == s.phi);
    /* A door's heading near DBL_MAX (finite): the relative range is finite and the fill
     * stays inside it (the fuzzer's first find: the middle overflowed to inf). */
    plan.symbols[2].coord[2] = 1.3482698511467369e308;
    assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_OK);
    assert_int_equal(sr_chain_fill(&chain, SR_CHAIN_MODE_DEFAULT), SR_OK);
    double p[8];
    assert_int_equal(sr_chain_params(&chain, 1, p), SR_OK);
    assert_true(isfinite(p[6]) && p[6] >= val(&chain, 1, 6)->lo && p[6] <= val(&chain, 1, 6)->hi);
    plan.symbols[2].coord[2] = doors[2][2];
    /* A single step is the last one: its speed is bound to rest, its heading free. */
    plan.n_steps = 1;
    plan.n_links = 0;
    assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_OK);
    assert_int_equal(chain.n_free, 1);
}

static void test_kitchen_has_no_controller_for_grip(void **state)
{
    (void)state;
    const sr_plan_domain_t *d = sr_plan_find_domain(&domains, 3);
    assert_non_null(d);
    memset(&plan, 0, sizeof plan);
    plan.domain = d->id;
    plan.abi = SR_PLAN_ABI;
    /* (goToPose start place1) (grip cup1 table1 place1) */
    plan.n_symbols = 4;
    plan.symbols[0].kind = kind_id(d, "cup");
    plan.symbols[1].kind = kind_id(d, "place");
    plan.symbols[2].kind = kind_id(d, "place");
    plan.symbols[3].kind = kind_id(d, "table");
    plan.n_steps = 2;
    plan.steps[0] = (sr_plan_step_t){op_id(d, "goToPose"), 2, {2, 1}};
    plan.steps[1] = (sr_plan_step_t){op_id(d, "grip"), 3, {0, 3, 1}};
    expect_fail(SR_E_NO_CONTROLLER, 2, -1);
    plan.n_steps = 1; /* the goToPose alone is fine */
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
}

/* Every rejection of sr/plan.h, each on a copy of the good soccer plan, with where. */
static void test_rejections(void **state)
{
    (void)state;
    const sr_plan_domain_t *d = &sr_bindings_soccer;
    const int32_t approach = op_id(d, "approachBall"), dribble = op_id(d, "dribbleBall");
    const int32_t at = rule_id(d, dribble, "(at ?from)");

    soccer_plan(&plan), plan.abi = SR_PLAN_ABI + 1, expect_fail(SR_E_PLAN_DOMAIN, 0, -1);
    soccer_plan(&plan), plan.domain = 77, expect_fail(SR_E_PLAN_DOMAIN, 0, -1);
    soccer_plan(&plan), plan.n_steps = 0, expect_fail(SR_E_CAPACITY, 0, -1);
    soccer_plan(&plan), plan.n_steps = SR_PLAN_MAX_STEPS + 1, expect_fail(SR_E_CAPACITY, 0, -1);
    soccer_plan(&plan), plan.n_symbols = -1, expect_fail(SR_E_CAPACITY, 0, -1);
    soccer_plan(&plan), plan.n_symbols = SR_PLAN_MAX_SYMBOLS + 1, expect_fail(SR_E_CAPACITY, 0, -1);
    soccer_plan(&plan), plan.n_links = -2, expect_fail(SR_E_CAPACITY, 0, -1);
    soccer_plan(&plan), plan.n_links = SR_PLAN_MAX_LINKS + 1, expect_fail(SR_E_CAPACITY, 0, -1);

    /* Steps. */
    soccer_plan(&plan), plan.steps[1].op = 2, expect_fail(SR_E_PLAN_OPERATOR, 2, -1);
    soccer_plan(&plan), plan.steps[0].op = -1, expect_fail(SR_E_PLAN_OPERATOR, 1, -1);
    soccer_plan(&plan), plan.steps[1].n_args = 1, expect_fail(SR_E_PLAN_ARITY, 2, -1);
    soccer_plan(&plan), plan.steps[0].n_args = 3, expect_fail(SR_E_PLAN_ARITY, 1, -1);
    soccer_plan(&plan), plan.steps[0].n_args = SR_PLAN_MAX_ARGS + 1,
        expect_fail(SR_E_CAPACITY, 1, -1);
    soccer_plan(&plan), plan.steps[0].n_args = -1, expect_fail(SR_E_CAPACITY, 1, -1);
    soccer_plan(&plan), plan.steps[1].args[1] = 3, expect_fail(SR_E_PLAN_SYMBOL, 2, -1);
    soccer_plan(&plan), plan.steps[0].args[0] = -1, expect_fail(SR_E_PLAN_SYMBOL, 1, -1);
    soccer_plan(&plan), plan.symbols[1].kind = 7, expect_fail(SR_E_PLAN_SYMBOL, 2, -1);
    /* A symbol of a wrong kind that no step names is no fault. */
    soccer_plan(&plan), plan.n_symbols = 4, plan.symbols[3].kind = 7;
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);

    /* Links: order, precondition, ranges. */
    soccer_plan(&plan), plan.links[0].producer = 2, expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].producer = -1, expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].consumer = 3, expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].consumer = 0, expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].precondition = d->n_links, expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].precondition = -1, expect_fail(SR_E_PLAN_LINK, 0, 0);
    /* dribbleBall's precondition given to approachBall (from the initial state). */
    soccer_plan(&plan), plan.n_links = 2,
        plan.links[1] = (sr_plan_link_t){.producer = 0, .consumer = 1, .precondition = at},
        expect_fail(SR_E_PLAN_LINK, 0, 1);
    /* From the initial state: fine without ranges, refused with. */
    soccer_plan(&plan), plan.n_links = 2,
        plan.links[1] = (sr_plan_link_t){.producer = 0, .consumer = 2, .precondition = at};
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    plan.links[1].n_ranges = 1;
    plan.links[1].param[0] = SR_ACTIONS_P_VTRAG;
    expect_fail(SR_E_PLAN_LINK, 0, 1);
    /* A range on a parameter the rule does not name (phig). */
    soccer_plan(&plan), plan.links[0].param[0] = SR_ACTIONS_P_PHIG,
        expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].param[0] = 99, expect_fail(SR_E_PLAN_LINK, 0, 0);
    soccer_plan(&plan), plan.links[0].n_ranges = SR_PLAN_MAX_RANGES + 1,
        expect_fail(SR_E_CAPACITY, 0, 0);
    soccer_plan(&plan), plan.links[0].n_ranges = -1, expect_fail(SR_E_CAPACITY, 0, 0);
    soccer_plan(&plan), plan.links[0].lo[0] = 0.2, plan.links[0].hi[0] = 0.1,
        expect_fail(SR_E_RANGE, 0, 0);
    /* Empty: the message's [0.5, 0.8] against the table's [0, 0.3] on step 1's vtrag. */
    soccer_plan(&plan), plan.links[0].lo[0] = 0.5, plan.links[0].hi[0] = 0.8,
        expect_fail(SR_E_RANGE_EMPTY, 1, 0);
    /* No link: dribbleBall's start is neither measured nor shared. */
    soccer_plan(&plan), plan.n_links = 0, expect_fail(SR_E_PLAN_LINK, 2, -1);
    soccer_plan(&plan), plan.links[0].producer = 0, plan.links[0].n_ranges = 0,
        expect_fail(SR_E_PLAN_LINK, 2, -1);
    /* approach, dribble, dribble: step 3's start from step 2, and from step 1 as well: two
     * values for one parameter. */
    soccer_plan(&plan);
    plan.n_symbols = 4;
    plan.symbols[3] = (sr_plan_symbol_t){0, {7.0, 0.0, 0.0, 0.0}};
    plan.n_steps = 3;
    plan.steps[2] = (sr_plan_step_t){dribble, 2, {1, 3}};
    plan.n_links = 2;
    plan.links[1] = (sr_plan_link_t){.producer = 2, .consumer = 3, .precondition = at};
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    plan.n_links = 3;
    plan.links[2] = (sr_plan_link_t){.producer = 1, .consumer = 3, .precondition = at};
    expect_fail(SR_E_PLAN_LINK, 3, 2);
    /* The same link twice shares the same ids: no fault. */
    plan.links[2] = plan.links[1];
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    (void)approach;
}

/* NaN and inf: in a coordinate (named or not), in a message range, in the state. */
static void test_not_finite(void **state)
{
    (void)state;
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        for (int32_t c = 0; c < SR_PLAN_N_COORDS; ++c) {
            soccer_plan(&plan), plan.symbols[0].coord[c] = bad[i];
            expect_fail(SR_E_NOT_FINITE, 0, -1);
        }
        soccer_plan(&plan), plan.n_symbols = 4, plan.symbols[3].coord[2] = bad[i];
        expect_fail(SR_E_NOT_FINITE, 0, -1); /* even a symbol no step names */
        soccer_plan(&plan), plan.links[0].lo[0] = bad[i], expect_fail(SR_E_NOT_FINITE, 0, 0);
        soccer_plan(&plan), plan.links[0].hi[0] = bad[i], expect_fail(SR_E_NOT_FINITE, 0, 0);
        soccer_plan(&plan);
        sr_actions_state_t s = soccer_state();
        double *fields[] = {&s.x, &s.y, &s.phi, &s.v, &s.omega, &s.ball_x, &s.ball_y};
        for (size_t f = 0; f < sizeof fields / sizeof fields[0]; ++f) {
            s = soccer_state();
            *fields[f] = bad[i];
            sr_plan_error_t err;
            assert_int_equal(instantiate(&plan, &s, &chain, &err), SR_E_NOT_FINITE);
            assert_true(err.step == 0 && err.link == -1);
        }
    }
    /* A range outside the message's count is not read. */
    soccer_plan(&plan), plan.links[0].lo[1] = NAN;
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_int_equal(instantiate(NULL, &(sr_actions_state_t){0}, &chain, &err), SR_E_ARG);
    assert_int_equal(instantiate(&plan, NULL, &chain, &err), SR_E_ARG);
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, NULL, &err), SR_E_ARG);
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, NULL), SR_E_ARG);
}

/* The test domain's symbols: p0 .. p3 poses, t a table. */
static void test_plan_base(int32_t n_steps)
{
    memset(&plan, 0, sizeof plan);
    plan.domain = TEST_DOMAIN;
    plan.abi = SR_PLAN_ABI;
    plan.n_symbols = 5;
    plan.symbols[0] = (sr_plan_symbol_t){K_POSE, {0.0, 0.0, 0.0, 0.0}};
    plan.symbols[1] = (sr_plan_symbol_t){K_POSE, {2.0, 1.0, 0.05, 0.0}};
    plan.symbols[2] = (sr_plan_symbol_t){K_POSE, {4.0, -1.0, 0.7, 0.0}};
    plan.symbols[3] = (sr_plan_symbol_t){K_POSE, {6.0, 0.5, -0.3, 0.0}};
    plan.symbols[4] = (sr_plan_symbol_t){K_TABLE, {2.3, 0.4, 1.0, 0.0}};
    plan.n_steps = n_steps;
}

/* (go p0 p1) (look p1 t): the go's end is free within 1 m of p1 (its own rule, relative to
 * ?to) and within 0.2 / 0.3 m of the table (the link's rule, relative to the consumer's
 * ?t): both relative ranges intersected. */
static void test_relative_ranges(void **state)
{
    (void)state;
    test_plan_base(2);
    plan.steps[0] = (sr_plan_step_t){OP_GO, 2, {0, 1}};
    plan.steps[1] = (sr_plan_step_t){OP_LOOK, 2, {1, 4}};
    plan.n_links = 1;
    plan.links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = PRE_NEAR};
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    const sr_chain_value_t *x = val(&chain, 0, 4), *y = val(&chain, 0, 5);
    assert_true(x->is_free && y->is_free);
    assert_true(x->lo == fmax(2.0 + -1.0, 2.3 + -0.2) && x->hi == fmin(2.0 + 1.0, 2.3 + 0.2));
    assert_true(y->lo == fmax(1.0 + -1.0, 0.4 + -0.3) && y->hi == fmin(1.0 + 1.0, 0.4 + 0.3));
    assert_ptr_equal(val(&chain, 1, 0), x); /* the look starts where the go ends */
    /* A message range on a relative parameter narrows it further (absolute). */
    plan.links[0].n_ranges = 1;
    plan.links[0].param[0] = 4;
    plan.links[0].lo[0] = 2.2;
    plan.links[0].hi[0] = 2.4;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_true(val(&chain, 0, 4)->lo == 2.2 && val(&chain, 0, 4)->hi == 2.4);
    /* The table 2 m off p1: the two relative ranges do not meet. */
    plan.links[0].n_ranges = 0;
    plan.symbols[4].coord[0] = 4.5;
    expect_fail(SR_E_RANGE_EMPTY, 1, 0);
    /* A range on a bound end (the go's heading, p1's 0.05 rad) must contain it. */
    test_plan_base(2);
    plan.steps[0] = (sr_plan_step_t){OP_GO, 2, {0, 1}};
    plan.steps[1] = (sr_plan_step_t){OP_LOOK, 2, {1, 4}};
    plan.n_links = 2;
    plan.links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = PRE_NEAR};
    plan.links[1] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = PRE_FIXED};
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    plan.symbols[1].coord[2] = 0.2;
    expect_fail(SR_E_OUT_OF_RANGE, 1, 1);
    /* Wrong kind: a pose where the look wants a table. */
    plan.symbols[1].coord[2] = 0.0;
    plan.steps[1].args[1] = 2;
    expect_fail(SR_E_PLAN_SYMBOL, 2, -1);
    /* An operator without controller. */
    plan.steps[1] = (sr_plan_step_t){OP_NOCTL, 1, {1}};
    expect_fail(SR_E_NO_CONTROLLER, 2, -1);
}

/* (go p0 p1) (go p1 p2) (go p2 p3): step 1's speed at the end is cut by its link to step 2
 * ([0, 1]) and by a second outgoing link, to step 3 ([0.2, 0.5]): [0.2, 0.5], and the
 * message's range on the first link narrows it again. */
static void test_two_outgoing_links(void **state)
{
    (void)state;
    test_plan_base(3);
    for (int32_t k = 0; k < 3; ++k)
        plan.steps[k] = (sr_plan_step_t){OP_GO, 2, {k, k + 1}};
    plan.n_links = 3;
    plan.links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = PRE_AT};
    plan.links[1] = (sr_plan_link_t){.producer = 2, .consumer = 3, .precondition = PRE_AT};
    plan.links[2] = (sr_plan_link_t){.producer = 1, .consumer = 3, .precondition = PRE_CLEAR};
    sr_plan_error_t err;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    const sr_chain_value_t *v1 = val(&chain, 0, 7);
    assert_true(v1->is_free && v1->lo == 0.2 && v1->hi == 0.5);
    assert_ptr_equal(val(&chain, 1, 3), v1); /* step 2's start speed: the same value */
    /* ... and both actions' own ranges say so (the cut came after the share). */
    assert_true(chain.actions[1].params[3].lo == 0.2 && chain.actions[1].params[3].hi == 0.5);
    const sr_chain_value_t *v2 = val(&chain, 1, 7);
    assert_true(v2->lo == 0.0 && v2->hi == 1.0);
    /* Links in another order: the same chain. */
    static sr_chain_t first;
    first = chain;
    const sr_plan_link_t l0 = plan.links[0];
    plan.links[0] = plan.links[2];
    plan.links[2] = l0;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_same_actions(&chain, &first);
    /* The message's range on the first link as well. */
    plan.links[2].n_ranges = 1;
    plan.links[2].param[0] = 7;
    plan.links[2].lo[0] = 0.3;
    plan.links[2].hi[0] = 0.9;
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_true(val(&chain, 0, 7)->lo == 0.3 && val(&chain, 0, 7)->hi == 0.5);
    /* Disjoint: [0.6, 0.9] after [0.2, 0.5]: empty, at the link that emptied it. */
    plan.links[2].lo[0] = 0.6;
    expect_fail(SR_E_RANGE_EMPTY, 1, 2);
}

static void test_capacities(void **state)
{
    (void)state;
    sr_plan_error_t err;
    /* Full arrays, through the doors: 16 doors, 8 gotos, 32 links (7 from step to step,
     * the rest from the initial state). */
    const sr_plan_domain_t *d = sr_plan_find_domain(&domains, 2);
    const int32_t go = op_id(d, "goto"), at = rule_id(d, go, "(at ?from)");
    memset(&plan, 0, sizeof plan);
    plan.domain = d->id;
    plan.abi = SR_PLAN_ABI;
    plan.n_symbols = SR_PLAN_MAX_SYMBOLS;
    for (int32_t i = 0; i < SR_PLAN_MAX_SYMBOLS; ++i)
        plan.symbols[i] = (sr_plan_symbol_t){kind_id(d, "door"), {(double)i, 0.5 * i, 0.1, 0.0}};
    plan.n_steps = SR_PLAN_MAX_STEPS;
    for (int32_t k = 0; k < SR_PLAN_MAX_STEPS; ++k)
        plan.steps[k] = (sr_plan_step_t){go, 2, {2 * k, 2 * k + 1}};
    plan.n_links = SR_PLAN_MAX_LINKS;
    for (int32_t l = 0; l < SR_PLAN_MAX_LINKS; ++l)
        plan.links[l] = l < SR_PLAN_MAX_STEPS - 1
                            ? (sr_plan_link_t){.producer = l + 1, .consumer = l + 2,
                                               .precondition = at, .n_ranges = 1,
                                               .param = {7}, .lo = {0.0}, .hi = {0.8}}
                            : (sr_plan_link_t){.producer = 0, .consumer = 1 + l % 8,
                                               .precondition = at};
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_int_equal(chain.n_actions, SR_PLAN_MAX_STEPS);
    /* 8 headings and 7 speeds (the last at rest): the refiner's 16 with one to spare. */
    assert_int_equal(chain.n_free, 2 * SR_PLAN_MAX_STEPS - 1);
    /* Four ranges on one link (all the rule names, twice). */
    plan.links[0].n_ranges = SR_PLAN_MAX_RANGES;
    for (int32_t j = 0; j < SR_PLAN_MAX_RANGES; ++j) {
        plan.links[0].param[j] = 7;
        plan.links[0].lo[j] = 0.1 * j;
        plan.links[0].hi[j] = 0.8;
    }
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_true(val(&chain, 0, 7)->lo == 0.1 * 3);
    /* One too many free values for the refiner: the chain's own validation says so. */
    memset(&plan, 0, sizeof plan);
    plan.domain = WIDE_DOMAIN;
    plan.abi = SR_PLAN_ABI;
    plan.n_symbols = 1;
    plan.n_steps = 3;
    plan.n_links = 2;
    for (int32_t k = 0; k < 3; ++k)
        plan.steps[k] = (sr_plan_step_t){0, 1, {0}};
    plan.links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = 0};
    plan.links[1] = (sr_plan_link_t){.producer = 2, .consumer = 3, .precondition = 0};
    assert_int_equal(instantiate(&plan, &(sr_actions_state_t){0}, &chain, &err), SR_OK);
    assert_int_equal(chain.n_free, 16); /* 6 + 5 + 5 */
    plan.n_steps = 4;
    plan.n_links = 3;
    plan.steps[3] = plan.steps[0];
    plan.links[2] = (sr_plan_link_t){.producer = 3, .consumer = 4, .precondition = 0};
    expect_fail(SR_E_CAPACITY, 0, -1);
}

/* The registry validates its tables once: a table that fails, or two with one id, and it
 * stays empty (every plan then names an unknown domain); bad arguments. */
static void test_registry_refuses_bad_tables(void **state)
{
    (void)state;
    assert_int_equal(sr_plan_domain_validate(&broken_domain), SR_E_CONFIG);
    sr_plan_registry_t r;
    const sr_plan_domain_t *with_broken[] = {&sr_bindings_soccer, &broken_domain};
    assert_int_equal(sr_plan_registry_init(&r, with_broken, 2), SR_E_CONFIG);
    assert_int_equal(r.n_domains, 0);
    assert_null(sr_plan_find_domain(&r, 1));
    soccer_plan(&plan);
    sr_plan_error_t err = {-7, -7};
    assert_int_equal(sr_plan_instantiate(&r, &plan, &(sr_actions_state_t){0}, &chain, &err),
                     SR_E_PLAN_DOMAIN);
    assert_true(err.step == 0 && err.link == -1);
    dom = sr_bindings_soccer;
    dom.abi = SR_PLAN_ABI + 1;
    const sr_plan_domain_t *other_abi[] = {&dom};
    assert_int_equal(sr_plan_registry_init(&r, other_abi, 1), SR_E_PLAN_DOMAIN);
    const sr_plan_domain_t *with_null[] = {&sr_bindings_soccer, NULL};
    assert_int_equal(sr_plan_registry_init(&r, with_null, 2), SR_E_CONFIG);
    dom = sr_bindings_doors;
    dom.id = sr_bindings_soccer.id;
    const sr_plan_domain_t *one_id[] = {&sr_bindings_soccer, &dom};
    assert_int_equal(sr_plan_registry_init(&r, one_id, 2), SR_E_CONFIG);
    assert_int_equal(r.n_domains, 0);
    assert_int_equal(sr_plan_registry_init(NULL, sr_bindings_all, 1), SR_E_ARG);
    assert_int_equal(sr_plan_registry_init(&r, NULL, 1), SR_E_ARG);
    assert_int_equal(sr_plan_registry_init(&r, sr_bindings_all, -1), SR_E_ARG);
    assert_int_equal(sr_plan_registry_init(&r, NULL, 0), SR_OK); /* empty: knows no domain */
    assert_int_equal(sr_plan_instantiate(NULL, &plan, &(sr_actions_state_t){0}, &chain, &err),
                     SR_E_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tables_validate),
        cmocka_unit_test(test_broken_table),
        cmocka_unit_test(test_soccer_plan_is_the_soccer_py_chain),
        cmocka_unit_test(test_doors_corridor),
        cmocka_unit_test(test_kitchen_has_no_controller_for_grip),
        cmocka_unit_test(test_rejections),
        cmocka_unit_test(test_not_finite),
        cmocka_unit_test(test_relative_ranges),
        cmocka_unit_test(test_two_outgoing_links),
        cmocka_unit_test(test_capacities),
        cmocka_unit_test(test_registry_refuses_bad_tables),
    };
    return cmocka_run_group_tests_name("plan", tests, setup_domains, NULL);
}
