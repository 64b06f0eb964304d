/* The plan fuzzer's seed corpus, written at build time (nothing binary is committed):
 * fuzz_plan_seeds DIR writes one encoded plan_t per file, plans the planner node would
 * send for each compiled domain and a few it must not (each of sr/plan.h's rejections).
 * Operator, precondition and kind ids are looked up by name in the compiled tables. */
#include <stdio.h>
#include <string.h>

#include "sr/plan.h"
#include "sr_bindings.h"
#include "sr_internal/lcm_msgs.h"

static uint8_t buf[1 << 14];
static srmsg_plan_t m;
static int n_written;

static int32_t op_id(const sr_plan_domain_t *d, const char *name)
{
    for (int32_t i = 0; i < d->n_ops; ++i)
        if (strcmp(d->ops[i].name, name) == 0)
            return i;
    return -1;
}

static int32_t rule_id(const sr_plan_domain_t *d, const char *op, const char *pre)
{
    const int32_t o = op_id(d, op);
    for (int32_t i = 0; i < d->n_links; ++i)
        if (d->links[i].consumer_op == o && strcmp(d->links[i].precondition, pre) == 0)
            return i;
    return -1;
}

static int32_t kind_id(const sr_plan_domain_t *d, const char *name)
{
    for (int32_t i = 0; i < d->n_kinds; ++i)
        if (strcmp(d->kind_names[i], name) == 0)
            return i;
    return -1;
}

static void begin(const sr_plan_domain_t *d, int32_t seq, int8_t mode)
{
    memset(&m, 0, sizeof m);
    m.utime = 1000000 + seq;
    m.seq = seq;
    m.epoch = 1;
    m.mode = mode;
    m.domain = d->id;
    m.abi = SR_PLAN_ABI;
}

static void symbol(int32_t kind, double x, double y, double phi, double v)
{
    srmsg_plan_symbol_t *s = &m.symbols[m.n_symbols++];
    s->kind = kind;
    s->coord[0] = x;
    s->coord[1] = y;
    s->coord[2] = phi;
    s->coord[3] = v;
}

static void step(int32_t op, int32_t n_args, int32_t a0, int32_t a1, int32_t a2)
{
    srmsg_plan_step_t *s = &m.steps[m.n_steps++];
    s->op = op;
    s->n_args = n_args;
    s->args[0] = a0;
    s->args[1] = a1;
    s->args[2] = a2;
}

static srmsg_plan_link_t *link_(int32_t producer, int32_t consumer, int32_t pre)
{
    srmsg_plan_link_t *l = &m.links[m.n_links++];
    l->producer = producer;
    l->consumer = consumer;
    l->precondition = pre;
    return l;
}

static void range(srmsg_plan_link_t *l, int32_t param, double lo, double hi)
{
    l->param[l->n_ranges] = param;
    l->lo[l->n_ranges] = lo;
    l->hi[l->n_ranges] = hi;
    l->n_ranges++;
}

static int write_seed(const char *dir, const char *name)
{
    const int n = srmsg_plan_t_encode(buf, 0, (int)sizeof buf, &m);
    char path[4096];
    if (n <= 0 || snprintf(path, sizeof path, "%s/%s", dir, name) >= (int)sizeof path)
        return 1;
    FILE *f = fopen(path, "wb");
    if (f == NULL)
        return 1;
    const int ok = fwrite(buf, 1, (size_t)n, f) == (size_t)n;
    n_written++;
    return (fclose(f) == 0 && ok) ? 0 : 1;
}

/* (approachBall startpose ballpos) (dribbleBall ballpos goalpose). */
static void soccer(const sr_plan_domain_t *d, int32_t seq, int8_t mode)
{
    const int32_t pose = kind_id(d, "pose");
    begin(d, seq, mode);
    symbol(pose, 2.0, 0.5, 0.0, 0.0);   /* ballpos */
    symbol(pose, 6.0, 1.0, 0.3, 0.0);   /* goalpose */
    symbol(pose, -1.0, -2.0, 0.8, 0.2); /* startpose */
    step(op_id(d, "approachBall"), 2, 2, 0, 0);
    step(op_id(d, "dribbleBall"), 2, 0, 1, 0);
    range(link_(1, 2, rule_id(d, "dribbleBall", "(at ?from)")), 7, 0.0, 0.3);
}

/* n_steps gotos through doors 0, 1, ..., n_steps. */
static void doors(const sr_plan_domain_t *d, int32_t seq, int32_t n_steps)
{
    const int32_t door = kind_id(d, "door"), go = op_id(d, "goto");
    const int32_t at = rule_id(d, "goto", "(at ?from)");
    begin(d, seq, 0);
    for (int32_t i = 0; i <= n_steps; ++i)
        symbol(door, 1.5 * i, (i % 2) ? 2.0 : 0.0, 0.25 * i, 0.0);
    for (int32_t k = 0; k < n_steps; ++k)
        step(go, 2, k, k + 1, 0);
    for (int32_t k = 1; k < n_steps; ++k)
        range(link_(k, k + 1, at), 7, 0.0, 0.8);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: fuzz_plan_seeds DIR\n");
        return 2;
    }
    const char *dir = argv[1];
    sr_plan_registry_t tables;
    if (sr_plan_registry_init(&tables, sr_bindings_all, SR_BINDINGS_COUNT) != SR_OK) {
        fprintf(stderr, "fuzz_plan_seeds: the compiled tables do not validate\n");
        return 1;
    }
    const sr_plan_domain_t *s = sr_plan_find_domain(&tables, 1),
                           *d = sr_plan_find_domain(&tables, 2),
                           *k = sr_plan_find_domain(&tables, 3);
    if (s == NULL || d == NULL || k == NULL || op_id(s, "dribbleBall") < 0 ||
        op_id(d, "goto") < 0 || op_id(k, "grip") < 0) {
        fprintf(stderr, "fuzz_plan_seeds: the soccer, doors and kitchen tables are needed\n");
        return 1;
    }
    int bad = 0;
    for (int8_t mode = 0; mode < 3; ++mode) {
        char name[32];
        snprintf(name, sizeof name, "soccer_mode%d", mode);
        soccer(s, 10 + mode, mode);
        bad |= write_seed(dir, name);
    }
    doors(d, 20, 3);
    bad |= write_seed(dir, "doors_corridor");
    doors(d, 22, 3);
    m.symbols[2].coord[2] = 1.3482698511467369e308; /* the first find: a fill overflowed */
    bad |= write_seed(dir, "doors_huge_heading");
    doors(d, 21, 8);
    for (int32_t i = 0; m.n_links < 32; ++i) /* full arrays: the rest from the initial state */
        link_(0, 1 + i % 8, rule_id(d, "goto", "(at ?from)"));
    for (int32_t i = m.n_symbols; i < 16; ++i)
        symbol(0, -1.0 * i, 0.5, 0.0, 0.0);
    bad |= write_seed(dir, "doors_full");
    /* kitchen: (goToPose start place1) (grip cup1 table1 place1): no controller for grip. */
    begin(k, 30, 2);
    symbol(kind_id(k, "cup"), 3.0, 1.0, 0.0, 0.0);
    symbol(kind_id(k, "place"), 2.4, 1.0, 0.0, 0.0);
    symbol(kind_id(k, "place"), 0.0, 0.0, 0.0, 0.0);
    symbol(kind_id(k, "table"), 3.0, 1.0, 0.0, 0.0);
    step(op_id(k, "goToPose"), 2, 2, 1, 0);
    step(op_id(k, "grip"), 3, 0, 3, 1);
    link_(1, 2, rule_id(k, "grip", "(at ?p)"));
    bad |= write_seed(dir, "kitchen_grip");
    /* Rejections, one each. */
    soccer(s, 40, 0), m.abi = SR_PLAN_ABI + 1, bad |= write_seed(dir, "bad_abi");
    soccer(s, 41, 0), m.steps[0].op = 99, bad |= write_seed(dir, "bad_operator");
    soccer(s, 42, 0), m.steps[1].n_args = 1, bad |= write_seed(dir, "bad_arity");
    soccer(s, 43, 0), m.steps[0].args[1] = 7, bad |= write_seed(dir, "bad_symbol");
    soccer(s, 44, 0), m.links[0].producer = 2, bad |= write_seed(dir, "bad_link_order");
    soccer(s, 45, 0), m.links[0].lo[0] = 0.5, m.links[0].hi[0] = 0.6,
        bad |= write_seed(dir, "bad_empty_range");
    soccer(s, 46, 0), m.links[0].lo[0] = 0.2, m.links[0].hi[0] = 0.1,
        bad |= write_seed(dir, "bad_range");
    soccer(s, 47, 0), m.n_links = 0, bad |= write_seed(dir, "bad_unshared_start");
    soccer(s, 48, 0), m.n_steps = 9, bad |= write_seed(dir, "bad_capacity");
    soccer(s, 49, 5), bad |= write_seed(dir, "bad_mode");
    if (bad) {
        fprintf(stderr, "fuzz_plan_seeds: cannot write to %s\n", dir);
        return 1;
    }
    printf("fuzz_plan_seeds: %d plans in %s\n", n_written, dir);
    return 0;
}
