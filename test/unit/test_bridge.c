/* Bridge: the decoders on truncated, garbage and wrong-type buffers, and the protocol of
 * docs/protocol.md through a fake transport (no sockets): epochs, one command per state,
 * events, malformed input, stale inputs; plans (SR_PLAN) and await-plan mode: stop answers,
 * plan requests and their rate limit, rejected plans, a plan before its epoch's first
 * state, a failed chain asking for a new plan; the chain report (SR_CHAIN_REPORT) of a
 * fixed chain, a planned one and a chain of reaches; the arm's domain (sr_runtime --domain
 * arm): its channels and types, the hold, a chain of reaches in closed loop, stale inputs. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sr_bindings.h"
#include "sr_internal/lcm_msgs.h"
#include "arm_plant.h"
#include "plant.h"
#include "sr/bridge.h"

#define PI 3.14159265358979323846

static uint8_t buf[4096];

static int encode_state(const srmsg_state_t *m) { return srmsg_state_t_encode(buf, 0, sizeof buf, m); }

static srmsg_state_t a_state(int64_t tick, int32_t epoch)
{
    return (srmsg_state_t){.utime = 1000 + tick * 10000, .tick = tick, .epoch = epoch,
                            .domain = 1, .robot = SRMSG_STATE_T_ROBOT_ROLLER,
                            .robot_x = 0.5, .robot_phi = 0.1, .ball_x = 2};
}

static void test_decode_state(void **state)
{
    (void)state;
    const srmsg_state_t m = a_state(3, 7);
    const int n = encode_state(&m);
    assert_true(n > 0);
    sr_bridge_state_msg_t out;
    assert_int_equal(sr_bridge_decode_state(buf, (size_t)n, &out), SR_OK);
    assert_true(out.tick == 3 && out.epoch == 7 && out.state.x == 0.5 && out.state.phi == 0.1);
    for (int len = 0; len < n; ++len) /* every truncation */
        assert_int_equal(sr_bridge_decode_state(buf, (size_t)len, &out), SR_E_DECODE);
    assert_int_equal(sr_bridge_decode_state(buf, (size_t)n + 1, &out), SR_E_DECODE); /* trailing */
    /* Garbage: a fixed pseudo-random fill. */
    uint32_t x = 12345;
    for (int trial = 0; trial < 200; ++trial) {
        for (int i = 0; i < n; ++i) {
            x = x * 1664525u + 1013904223u;
            buf[i] = (uint8_t)(x >> 24);
        }
        assert_int_equal(sr_bridge_decode_state(buf, (size_t)n, &out), SR_E_DECODE);
    }
    /* Another type on the channel. */
    const srmsg_cmd_t c = {.tick = 1};
    const int nc = srmsg_cmd_t_encode(buf, 0, sizeof buf, &c);
    assert_int_equal(sr_bridge_decode_state(buf, (size_t)nc, &out), SR_E_DECODE);
    /* NaN and inf. */
    srmsg_state_t bad = m;
    bad.robot_v = NAN;
    assert_int_equal(sr_bridge_decode_state(buf, (size_t)encode_state(&bad), &out), SR_E_NOT_FINITE);
    bad = m;
    bad.ball_vy = -INFINITY;
    assert_int_equal(sr_bridge_decode_state(buf, (size_t)encode_state(&bad), &out), SR_E_NOT_FINITE);
    assert_int_equal(sr_bridge_decode_state(NULL, 10, &out), SR_E_DECODE);
}

static srmsg_action_t msg_action(int32_t type, const int32_t ids[8], const double v[8],
                                  uint8_t free_mask, double lo, double hi)
{
    srmsg_action_t a = {.type = type, .n_params = 8};
    for (int i = 0; i < 8; ++i) {
        a.param_id[i] = ids[i];
        a.value[i] = v[i];
        a.is_free[i] = (int8_t)((free_mask >> i) & 1);
        a.lo[i] = lo;
        a.hi[i] = hi;
    }
    return a;
}

/* approachBall to the ball at (2, 0) from the robot at (0, 0), then dribble to (4, 0). */
static int encode_chain(int32_t seq, int32_t epoch)
{
    static srmsg_chain_t c;
    memset(&c, 0, sizeof c);
    c.seq = seq;
    c.epoch = epoch;
    c.n_actions = 2;
    const int32_t ia[8] = {1, 2, 3, 4, 11, 12, 13, 14}, id[8] = {11, 12, 13, 14, 21, 22, 23, 24};
    const double va[8] = {0, 0, 0, 0, 2, 0, 0, 0}, vd[8] = {2, 0, 0, 0, 4, 0, 0, 0};
    c.actions[0] = msg_action(SRMSG_ACTION_T_ACTION_APPROACH_BALL, ia, va, 0xC0, 0.0, 0.3);
    c.actions[0].lo[6] = -PI;
    c.actions[0].hi[6] = PI;
    c.actions[1] = msg_action(SRMSG_ACTION_T_ACTION_DRIBBLE_BALL, id, vd, 0x0C, 0.0, 0.3);
    c.actions[1].lo[2] = -PI;
    c.actions[1].hi[2] = PI;
    return srmsg_chain_t_encode(buf, 0, sizeof buf, &c);
}

static void test_decode_chain(void **state)
{
    (void)state;
    static sr_bridge_chain_msg_t out;
    const int n = encode_chain(4, 9);
    assert_true(n > 0);
    assert_int_equal(sr_bridge_decode_chain(buf, (size_t)n, &out), SR_OK);
    assert_true(out.seq == 4 && out.epoch == 9 && out.chain.n_actions == 2 && out.chain.filled);
    for (int len = 0; len < n; len += 7)
        assert_int_equal(sr_bridge_decode_chain(buf, (size_t)len, &out), SR_E_DECODE);
    /* Decodes, but is not a valid chain: the validation status comes back. */
    static srmsg_chain_t c;
    srmsg_chain_t_decode(buf, 0, n, &c);
    c.n_actions = 100;
    assert_int_equal(sr_bridge_decode_chain(buf, (size_t)srmsg_chain_t_encode(buf, 0, sizeof buf, &c), &out),
                     SR_E_CAPACITY);
    c.n_actions = 2;
    c.actions[1].type = 42;
    assert_int_equal(sr_bridge_decode_chain(buf, (size_t)srmsg_chain_t_encode(buf, 0, sizeof buf, &c), &out),
                     SR_E_ACTION_TYPE);
    c.actions[1].type = SRMSG_ACTION_T_ACTION_DRIBBLE_BALL;
    c.actions[1].n_params = -5;
    assert_int_equal(sr_bridge_decode_chain(buf, (size_t)srmsg_chain_t_encode(buf, 0, sizeof buf, &c), &out),
                     SR_E_CAPACITY);
    c.actions[1].n_params = 8;
    c.mode = 3;
    assert_int_equal(sr_bridge_decode_chain(buf, (size_t)srmsg_chain_t_encode(buf, 0, sizeof buf, &c), &out),
                     SR_E_MODE);
}

/* ---- the protocol through a fake transport ------------------------------------------- */

typedef struct {
    int n_cmd, n_status, n_exec, n_request, n_moving, n_stop, n_report;
    int n_status_at_report; /* statuses published before the latest report */
    srmsg_cmd_t cmd;
    srmsg_runtime_status_t status;
    srmsg_exec_event_t exec[4];
    srmsg_plan_request_t request;
    srmsg_chain_report_t report;
} sink_t;

static void take_report(const void *data, size_t len, srmsg_chain_report_t *r, int *n)
{
    assert_int_equal(srmsg_chain_report_t_decode(data, 0, (int)len, r), (int)len);
    ++*n;
}

static int sink_publish(void *ctx, const char *channel, const void *data, size_t len)
{
    sink_t *s = ctx;
    if (strcmp(channel, "SR_CMD_t1") == 0) {
        assert_int_equal(srmsg_cmd_t_decode(data, 0, (int)len, &s->cmd), (int)len);
        s->n_cmd++;
        s->n_stop += (s->cmd.flags & SRMSG_CMD_T_FLAG_STOP) != 0;
        s->n_moving += !(s->cmd.flags & SRMSG_CMD_T_FLAG_STOP) &&
                       (s->cmd.v != 0.0 || s->cmd.omega != 0.0);
        /* a stop is zero */
        assert_true(!(s->cmd.flags & SRMSG_CMD_T_FLAG_STOP) ||
                    (s->cmd.v == 0.0 && s->cmd.omega == 0.0));
    } else if (strcmp(channel, "SR_RT_STATUS_t1") == 0) {
        assert_int_equal(srmsg_runtime_status_t_decode(data, 0, (int)len, &s->status), (int)len);
        s->n_status++;
    } else if (strcmp(channel, "SR_EXEC_t1") == 0) {
        assert_true(s->n_exec < 4);
        srmsg_exec_event_t *e = &s->exec[s->n_exec++];
        assert_int_equal(srmsg_exec_event_t_decode(data, 0, (int)len, e), (int)len);
    } else if (strcmp(channel, "SR_PLAN_REQUEST_t1") == 0) {
        assert_int_equal(srmsg_plan_request_t_decode(data, 0, (int)len, &s->request), (int)len);
        s->n_request++;
    } else if (strcmp(channel, "SR_CHAIN_REPORT_t1") == 0) {
        take_report(data, len, &s->report, &s->n_report);
        s->n_status_at_report = s->n_status;
    } else if (strcmp(channel, "SR_REFINE_t1") == 0) {
        /* greedy and refined chains only; these tests run default ones */
        fail_msg("published on %s", channel);
    } else {
        fail_msg("published on %s", channel);
    }
    return 0;
}

static sr_bridge_t bridge;
static sink_t sink;
/* The compiled binding tables, as sr_runtime hands them to its bridge. */
static sr_plan_registry_t bindings;

static int setup_bindings(void **state)
{
    (void)state;
    return sr_plan_registry_init(&bindings, sr_bindings_all, SR_BINDINGS_COUNT) == SR_OK ? 0 : -1;
}

static void send_state(const srmsg_state_t *m, int64_t wall)
{
    const int n = encode_state(m);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_t1", buf, (size_t)n, wall), SR_OK);
}

static void test_protocol(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    int64_t wall = 5000000;
    assert_int_equal(sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall), SR_OK);
    /* Nothing before the application has subscribed; the first poll announces IDLE. */
    assert_int_equal(sink.n_status, 0);
    assert_int_equal(sr_bridge_poll(&bridge, wall), SR_OK);
    assert_int_equal(sink.n_status, 1);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_IDLE);

    /* Idle: every state gets one zero command with its tick and epoch. */
    srmsg_state_t m = a_state(0, 8);
    send_state(&m, wall);
    assert_int_equal(sink.n_cmd, 1);
    assert_true(sink.cmd.tick == 0 && sink.cmd.epoch == 8 && sink.cmd.v == 0.0);

    /* Garbage on SR_CHAIN is counted and dropped. */
    memset(buf, 0xAB, 64);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, 64, wall), SR_E_DECODE);
    assert_int_equal(bridge.n_malformed, 1);
    /* A message on another suffix's channel is not ours. */
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE", buf, 64, wall), SR_OK);
    assert_int_equal(bridge.n_malformed, 1);

    /* A chain for epoch 9: READY, and states of epoch 8 still get zeros. */
    int n = encode_chain(21, 9);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall), SR_OK);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    assert_int_equal(sink.status.chain_seq, 21);
    m = a_state(1, 8);
    send_state(&m, wall);
    assert_true(sink.cmd.v == 0.0 && bridge.state == SRMSG_RUNTIME_STATUS_T_STATE_READY);

    /* Closed loop over the bridge on epoch 9. */
    plant_t p;
    plant_init(&p, 0, 0, 0, 0, 2, 0);
    int ticks = 0;
    for (int64_t k = 0; k < 2000 && bridge.state != SRMSG_RUNTIME_STATUS_T_STATE_DONE; ++k) {
        wall += 10000;
        const srmsg_state_t s = {.utime = k * 10000, .tick = k, .epoch = 9, .domain = 1,
                                  .robot = SRMSG_STATE_T_ROBOT_ROLLER, .robot_x = p.x, .robot_y = p.y, .robot_phi = p.phi,
                                  .robot_v = p.v, .robot_omega = p.omega, .ball_x = p.ball_x,
                                  .ball_y = p.ball_y, .ball_held = p.held};
        const int before = sink.n_cmd;
        send_state(&s, wall);
        assert_int_equal(sink.n_cmd, before + 1); /* exactly one command per state */
        assert_true(sink.cmd.tick == k && sink.cmd.epoch == 9 && sink.cmd.flags == 0);
        const sr_actions_cmd_t cmd = {sink.cmd.v, sink.cmd.omega};
        plant_step(&p, &cmd, 0.01);
        sr_bridge_poll(&bridge, wall);
        ticks++;
    }
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_DONE);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_DONE);
    assert_int_equal(sink.n_exec, 2);
    assert_string_equal(sink.exec[0].name, "approachBall");
    assert_string_equal(sink.exec[1].name, "dribbleBall");
    assert_true(sink.exec[0].chain_seq == 21 && sink.exec[0].epoch == 9);
    assert_true(sink.exec[1].start_tick == sink.exec[0].end_tick);
    assert_true(sink.exec[0].predicted_duration == -1.0 && sink.exec[0].status == 0);
    assert_true(fabs(sink.exec[1].executed_duration
                     - (double)(sink.exec[1].end_tick - sink.exec[1].start_tick) * 0.01) < 1e-12);
    for (int i = 0; i < sink.n_exec; ++i)
        srmsg_exec_event_t_decode_cleanup(&sink.exec[i]);
    assert_true(bridge.n_state == 2 + ticks && bridge.n_chain == 1);
    assert_true(sink.cmd.v == 0.0); /* done: zero */

    /* An invalid chain that decodes: counted, and the runtime goes back to IDLE. */
    static srmsg_chain_t c;
    n = encode_chain(22, 10);
    srmsg_chain_t_decode(buf, 0, n, &c);
    c.actions[0].lo[7] = 1.0; /* [1, 0.3]: lo > hi */
    n = srmsg_chain_t_encode(buf, 0, sizeof buf, &c);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall), SR_E_RANGE);
    assert_int_equal(bridge.n_malformed, 2);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_IDLE);
    assert_int_equal(sink.status.last_status, SR_E_RANGE);
    /* NaN state: counted, dropped, no command. */
    m = a_state(5, 10);
    m.robot_x = NAN;
    const int cmds = sink.n_cmd;
    n = encode_state(&m);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_t1", buf, (size_t)n, wall), SR_E_NOT_FINITE);
    assert_int_equal(bridge.n_malformed, 3);
    assert_int_equal(sink.n_cmd, cmds);
    /* Await-plan mode off: no stop answers, no plan requests, ever. */
    assert_int_equal(sink.n_stop, 0);
    assert_int_equal(sink.n_request, 0);
}

/* n_received: every message handed to the bridge, any channel and outcome; with states and
 * chains only, n_received = n_state + n_chain + n_malformed (docs/protocol.md, "What is
 * counted where"). */
static void test_received(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    int64_t wall = 0;
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall);
    assert_int_equal(bridge.n_received, 0);
    const int n = encode_chain(1, 3);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall), SR_OK);
    srmsg_state_t m = a_state(0, 3);
    send_state(&m, wall);
    static const uint8_t junk[] = {1, 2, 3};
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_t1", junk, sizeof junk, wall),
                     SR_E_DECODE);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", junk, sizeof junk, wall),
                     SR_E_DECODE);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_t1", junk, 0, wall), SR_E_DECODE);
    m = a_state(1, 3);
    send_state(&m, wall + 10000);
    assert_int_equal(bridge.n_received, 6);
    assert_int_equal(bridge.n_received, bridge.n_state + bridge.n_chain + bridge.n_malformed);
    /* a channel the bridge does not serve: received, nothing else */
    assert_int_equal(sr_bridge_handle(&bridge, "SR_OTHER_t1", junk, sizeof junk, wall), SR_OK);
    assert_int_equal(bridge.n_received, 7);
    assert_int_equal(bridge.n_malformed, 3);
    assert_int_equal(sr_bridge_handle(NULL, "SR_STATE_t1", junk, sizeof junk, wall), SR_E_ARG);
    sr_bridge_poll(&bridge, wall + 20000); /* the status carries it */
    assert_int_equal(sink.status.n_received, 7);
    assert_int_equal(sink.status.n_malformed, 3);
    assert_int_equal(sink.status.n_state, 2);
}

static void test_stale(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    int64_t wall = 0;
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall);
    const int n = encode_chain(1, 3);
    sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall);
    srmsg_state_t m = a_state(0, 3);
    send_state(&m, wall);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    const int cmds = sink.n_cmd;

    /* Less than SR_STALE_US of silence: nothing. */
    sr_bridge_poll(&bridge, wall + SR_STALE_US - 1);
    assert_int_equal(sink.n_cmd, cmds);
    /* SR_STALE_US, checked at the next half-period poll, which is within 2 periods: stop,
     * STALE, counted once. */
    _Static_assert(SR_STALE_US + SR_BRIDGE_POLL_US <= 2 * SR_CONTROL_PERIOD_US, "stop in 2 periods");
    sr_bridge_poll(&bridge, wall + 20000);
    assert_int_equal(sink.n_cmd, cmds + 1);
    assert_true(sink.cmd.tick == SRMSG_CMD_T_TICK_NONE && sink.cmd.flags == SRMSG_CMD_T_FLAG_STOP);
    assert_true(sink.cmd.v == 0.0 && sink.cmd.omega == 0.0);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_STALE);
    assert_int_equal(bridge.n_stale, 1);
    /* Repeated each period, not more often. */
    sr_bridge_poll(&bridge, wall + 25000);
    assert_int_equal(sink.n_cmd, cmds + 1);
    sr_bridge_poll(&bridge, wall + 30000);
    assert_int_equal(sink.n_cmd, cmds + 2);
    assert_int_equal(bridge.n_stale, 1);
    /* States come back: RUNNING, answered with a real command. */
    m = a_state(1, 3);
    send_state(&m, wall + 31000);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_true(sink.cmd.tick == 1 && sink.cmd.flags == 0);
    /* Status at 1 Hz with the counters, while states keep coming every period. */
    const int st = sink.n_status;
    for (int64_t k = 2; k <= 101; ++k) {
        m = a_state(k, 3);
        send_state(&m, wall + 21000 + k * 10000);
        sr_bridge_poll(&bridge, wall + 21000 + k * 10000);
    }
    assert_int_equal(sink.n_status, st + 1);
    assert_int_equal(sink.status.n_state, 102);
    assert_int_equal(sink.status.n_stale, 1);
    assert_int_equal(sink.status.n_chain, 1);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    /* Channel names that do not fit are refused. */
    char longname[100];
    memset(longname, 'x', sizeof longname - 1);
    longname[sizeof longname - 1] = 0;
    static sr_bridge_t other;
    assert_int_equal(sr_bridge_init(&other, longname, sink_publish, &sink, NULL, 0), SR_E_CAPACITY);
}


/* ---- plans ----------------------------------------------------------------------------- */

static uint8_t pbuf[8192];

/* The paper's soccer plan on the geometry of encode_chain: robot at (0, 0), ball at (2, 0),
 * goal (4, 0); symbols as the planner node sorts them (ballpos, goalpose, startpose). */
static sr_plan_t a_plan(int32_t seq, int32_t epoch)
{
    const sr_plan_domain_t *d = &sr_bindings_soccer;
    int32_t approach = -1, dribble = -1, at = -1;
    for (int32_t i = 0; i < d->n_ops; ++i) {
        approach = strcmp(d->ops[i].name, "approachBall") == 0 ? i : approach;
        dribble = strcmp(d->ops[i].name, "dribbleBall") == 0 ? i : dribble;
    }
    for (int32_t i = 0; i < d->n_links; ++i)
        if (d->links[i].consumer_op == dribble && strcmp(d->links[i].precondition, "(at ?from)") == 0)
            at = i;
    assert_true(approach >= 0 && dribble >= 0 && at >= 0);
    sr_plan_t p;
    memset(&p, 0, sizeof p);
    p.seq = seq;
    p.epoch = epoch;
    p.mode = SR_CHAIN_MODE_DEFAULT;
    p.domain = d->id;
    p.abi = SR_PLAN_ABI;
    p.n_symbols = 3;
    p.symbols[0] = (sr_plan_symbol_t){0, {2.0, 0.0, 0.0, 0.0}};
    p.symbols[1] = (sr_plan_symbol_t){0, {4.0, 0.0, 0.0, 0.0}};
    p.symbols[2] = (sr_plan_symbol_t){0, {0.0, 0.0, 0.0, 0.0}};
    p.n_steps = 2;
    p.steps[0] = (sr_plan_step_t){approach, 2, {2, 0}};
    p.steps[1] = (sr_plan_step_t){dribble, 2, {0, 1}};
    p.n_links = 1;
    p.links[0] = (sr_plan_link_t){.producer = 1, .consumer = 2, .precondition = at,
                                  .n_ranges = 1, .param = {7}, .lo = {0.0}, .hi = {0.3}};
    return p;
}

/* The wire form of p; counts are sent as they are, entries up to the arrays' size. */
static int encode_plan(const sr_plan_t *p)
{
    static srmsg_plan_t m;
    memset(&m, 0, sizeof m);
    m.utime = 123;
    m.seq = p->seq;
    m.epoch = p->epoch;
    m.mode = p->mode;
    m.domain = p->domain;
    m.abi = p->abi;
    m.n_symbols = p->n_symbols;
    for (int i = 0; i < SR_PLAN_MAX_SYMBOLS; ++i) {
        m.symbols[i].kind = p->symbols[i].kind;
        memcpy(m.symbols[i].coord, p->symbols[i].coord, sizeof m.symbols[i].coord);
    }
    m.n_steps = p->n_steps;
    for (int k = 0; k < SR_PLAN_MAX_STEPS; ++k) {
        m.steps[k].op = p->steps[k].op;
        m.steps[k].n_args = p->steps[k].n_args;
        memcpy(m.steps[k].args, p->steps[k].args, sizeof m.steps[k].args);
    }
    m.n_links = p->n_links;
    for (int l = 0; l < SR_PLAN_MAX_LINKS; ++l) {
        const sr_plan_link_t *a = &p->links[l];
        srmsg_plan_link_t *b = &m.links[l];
        b->producer = a->producer;
        b->consumer = a->consumer;
        b->precondition = a->precondition;
        b->n_ranges = a->n_ranges;
        memcpy(b->param, a->param, sizeof b->param);
        memcpy(b->lo, a->lo, sizeof b->lo);
        memcpy(b->hi, a->hi, sizeof b->hi);
    }
    const int n = srmsg_plan_t_encode(pbuf, 0, sizeof pbuf, &m);
    assert_true(n > 0);
    return n;
}

static sr_status send_plan(const sr_plan_t *p, int64_t wall)
{
    const int n = encode_plan(p);
    return sr_bridge_handle(&bridge, "SR_PLAN_t1", pbuf, (size_t)n, wall);
}

static void test_decode_plan(void **state)
{
    (void)state;
    static sr_plan_t out;
    sr_plan_t p = a_plan(12, 4);
    p.links[0].lo[3] = -1.5; /* outside the count: carried all the same */
    int n = encode_plan(&p);
    assert_int_equal(sr_bridge_decode_plan(pbuf, (size_t)n, &out), SR_OK);
    assert_true(out.seq == 12 && out.epoch == 4 && out.domain == 1 && out.abi == SR_PLAN_ABI);
    assert_memory_equal(&out.symbols, &p.symbols, sizeof p.symbols);
    assert_memory_equal(&out.steps, &p.steps, sizeof p.steps);
    for (int l = 0; l < SR_PLAN_MAX_LINKS; ++l) {
        assert_true(out.links[l].producer == p.links[l].producer &&
                    out.links[l].precondition == p.links[l].precondition &&
                    out.links[l].n_ranges == p.links[l].n_ranges);
        assert_memory_equal(out.links[l].lo, p.links[l].lo, sizeof p.links[l].lo);
    }
    static sr_chain_t c;
    sr_plan_error_t err;
    const sr_actions_state_t s = {0};
    assert_int_equal(sr_plan_instantiate(&bindings, &out, &s, &c, &err), SR_OK);
    /* Every truncation, a trailing byte, garbage, another type: SR_E_DECODE. */
    for (int len = 0; len < n; len += 13)
        assert_int_equal(sr_bridge_decode_plan(pbuf, (size_t)len, &out), SR_E_DECODE);
    assert_int_equal(sr_bridge_decode_plan(pbuf, (size_t)n - 1, &out), SR_E_DECODE);
    assert_int_equal(sr_bridge_decode_plan(pbuf, (size_t)n + 1, &out), SR_E_DECODE);
    uint32_t x = 777;
    for (int trial = 0; trial < 50; ++trial) {
        for (int i = 0; i < n; ++i) {
            x = x * 1664525u + 1013904223u;
            pbuf[i] = (uint8_t)(x >> 24);
        }
        assert_int_equal(sr_bridge_decode_plan(pbuf, (size_t)n, &out), SR_E_DECODE);
    }
    const int nc = encode_chain(1, 1);
    assert_int_equal(sr_bridge_decode_plan(buf, (size_t)nc, &out), SR_E_DECODE);
    assert_int_equal(sr_bridge_decode_plan(NULL, 10, &out), SR_E_DECODE);
    assert_int_equal(sr_bridge_decode_plan(pbuf, 10, NULL), SR_E_DECODE);
    /* Counts outside the arrays decode as sent (and only the arrays are read): the
     * instantiation refuses them. */
    p.n_steps = 1000;
    p.n_symbols = -3;
    p.n_links = 99;
    p.steps[0].n_args = 77;
    n = encode_plan(&p);
    assert_int_equal(sr_bridge_decode_plan(pbuf, (size_t)n, &out), SR_OK);
    assert_true(out.n_steps == 1000 && out.n_symbols == -3 && out.n_links == 99 &&
                out.steps[0].n_args == 77);
    assert_int_equal(sr_plan_instantiate(&bindings, &out, &s, &c, &err), SR_E_CAPACITY);
}

/* The plant-fed state of tick k, epoch e. */
static srmsg_state_t state_of(const plant_t *p, int64_t k, int32_t e)
{
    return (srmsg_state_t){.utime = k * 10000, .tick = k, .epoch = e, .domain = 1,
                            .robot = SRMSG_STATE_T_ROBOT_ROLLER, .robot_x = p->x, .robot_y = p->y, .robot_phi = p->phi,
                            .robot_v = p->v, .robot_omega = p->omega, .ball_x = p->ball_x,
                            .ball_y = p->ball_y, .ball_held = p->held};
}

static void expect_request(int32_t epoch, int32_t seq, sr_status status, int32_t step,
                           int32_t link)
{
    const srmsg_plan_request_t *r = &sink.request;
    if (r->epoch != epoch || r->plan_seq != seq || r->status != status || r->step != step ||
        r->link != link)
        fail_msg("request epoch %d seq %d %s step %d link %d, expected epoch %d seq %d %s step "
                 "%d link %d", r->epoch, r->plan_seq, sr_status_name(r->status), r->step,
                 r->link, epoch, seq, sr_status_name(status), step, link);
}

static void test_await_plan(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    int64_t wall = 1000000;
    assert_int_equal(sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall), SR_OK);
    assert_int_equal(sr_bridge_set_bindings(&bridge, &bindings), SR_OK);
    assert_int_equal(sr_bridge_set_bindings(NULL, &bindings), SR_E_ARG);
    assert_int_equal(sr_bridge_set_await_plan(&bridge, true), SR_OK);
    assert_int_equal(sr_bridge_set_await_plan(NULL, true), SR_E_ARG);
    sr_bridge_poll(&bridge, wall);
    assert_int_equal(sink.n_request, 0); /* no state yet: no epoch to ask for */

    /* The first state of epoch 5: a stop with its tick, and a request with the state. */
    plant_t pl;
    plant_init(&pl, 0, 0, 0, 0, 2, 0);
    srmsg_state_t m = state_of(&pl, 0, 5);
    m.ball_vx = 0.25; /* carried as received */
    send_state(&m, wall);
    assert_int_equal(sink.n_cmd, 1);
    assert_true(sink.cmd.tick == 0 && sink.cmd.epoch == 5 && sink.cmd.flags == SRMSG_CMD_T_FLAG_STOP);
    assert_int_equal(sink.n_request, 1);
    expect_request(5, -1, SR_IDLE, 0, -1);
    assert_true(sink.request.state.epoch == 5 && sink.request.state.ball_x == 2.0 &&
                sink.request.state.ball_vx == 0.25 && sink.request.state.domain == 1);
    /* The same state again (a resent reset): another stop, no request (rate limit). */
    send_state(&m, wall + 1000);
    assert_true(sink.n_cmd == 2 && sink.n_stop == 2 && sink.n_request == 1);
    /* A lock-stepped plant holds: the poll repeats the request every 500 ms, no sooner. */
    sr_bridge_poll(&bridge, wall + SR_BRIDGE_PLAN_REQUEST_US - 1);
    assert_int_equal(sink.n_request, 1);
    sr_bridge_poll(&bridge, wall + SR_BRIDGE_PLAN_REQUEST_US);
    assert_int_equal(sink.n_request, 2);
    expect_request(5, -1, SR_IDLE, 0, -1);
    sr_bridge_poll(&bridge, wall + SR_BRIDGE_PLAN_REQUEST_US + 100000);
    assert_int_equal(sink.n_request, 2);
    wall += SR_BRIDGE_PLAN_REQUEST_US + 200000;

    /* Garbage and a truncated plan: counted, dropped, nothing else. */
    memset(pbuf, 0x5A, 100);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_PLAN_t1", pbuf, 100, wall), SR_E_DECODE);
    sr_plan_t good = a_plan(40, 5);
    const int n = encode_plan(&good);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_PLAN_t1", pbuf, (size_t)n / 2, wall),
                     SR_E_DECODE);
    assert_int_equal(bridge.n_malformed, 2);
    assert_true(sink.n_request == 2 && bridge.state == SRMSG_RUNTIME_STATUS_T_STATE_IDLE);

    /* Rejected plans: IDLE, counted, last_status, a request at once naming plan and fault.
     * Without binding tables the bridge knows no domain. */
    sr_bridge_set_bindings(&bridge, NULL);
    assert_int_equal(send_plan(&good, wall), SR_E_PLAN_DOMAIN);
    expect_request(5, 40, SR_E_PLAN_DOMAIN, 0, -1);
    assert_int_equal(bridge.n_malformed, 3);
    sr_bridge_set_bindings(&bridge, &bindings);
    sr_plan_t bad = a_plan(41, 5);
    bad.steps[0].op = 99;
    assert_int_equal(send_plan(&bad, wall), SR_E_PLAN_OPERATOR);
    assert_int_equal(sink.n_request, 4);
    expect_request(5, 41, SR_E_PLAN_OPERATOR, 1, -1);
    assert_int_equal(bridge.n_malformed, 4);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_IDLE);
    assert_int_equal(bridge.last_status, SR_E_PLAN_OPERATOR);
    bad = a_plan(42, 5);
    bad.links[0].lo[0] = 0.5;
    bad.links[0].hi[0] = 0.6;
    assert_int_equal(send_plan(&bad, wall), SR_E_RANGE_EMPTY);
    expect_request(5, 42, SR_E_RANGE_EMPTY, 1, 0);
    bad = a_plan(43, 5);
    bad.mode = 9;
    assert_int_equal(send_plan(&bad, wall), SR_E_MODE);
    expect_request(5, 43, SR_E_MODE, 0, -1);
    assert_int_equal(sink.n_request, 6);
    /* Still stopped; the periodic request repeats the last fault. */
    send_state(&m, wall);
    assert_true(sink.cmd.flags == SRMSG_CMD_T_FLAG_STOP && sink.n_request == 6);
    sr_bridge_poll(&bridge, wall + SR_BRIDGE_PLAN_REQUEST_US);
    assert_int_equal(sink.n_request, 7);
    expect_request(5, 43, SR_E_MODE, 0, -1);
    wall += SR_BRIDGE_PLAN_REQUEST_US;
    sr_bridge_poll(&bridge, wall + 20000); /* the status with the counters */
    assert_int_equal(sink.status.n_malformed, 6);
    assert_int_equal(sink.status.last_status, SR_E_MODE);
    assert_int_equal(sink.n_moving, 0);

    /* The good plan: made from the stored state of tick 0 and started on it at once, so the
     * held plant gets its command for tick 0. */
    const int cmds = sink.n_cmd;
    assert_int_equal(send_plan(&good, wall), SR_OK);
    assert_int_equal(sink.n_cmd, cmds + 1);
    assert_true(sink.cmd.tick == 0 && sink.cmd.epoch == 5 && sink.cmd.flags == 0);
    assert_true(sink.cmd.v > 0.0 || sink.cmd.omega != 0.0);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_int_equal(sink.status.chain_seq, 40);
    assert_int_equal(sink.status.epoch, 5);
    assert_true(bridge.n_chain == 1 && bridge.n_plan == 1);
    /* The node's answer to a repeated request, the same plan again: no restart. */
    assert_int_equal(send_plan(&good, wall), SR_OK);
    assert_true(sink.n_cmd == cmds + 1 && bridge.n_plan_duplicate == 1 && bridge.n_plan == 1);

    /* Closed loop to the end; no stop, no request while the chain runs. */
    const int requests = sink.n_request;
    sr_actions_cmd_t c = {sink.cmd.v, sink.cmd.omega};
    plant_step(&pl, &c, 0.01);
    int64_t k = 1;
    for (; k < 2000 && bridge.state != SRMSG_RUNTIME_STATUS_T_STATE_DONE; ++k) {
        wall += 10000;
        const srmsg_state_t s = state_of(&pl, k, 5);
        const int before = sink.n_cmd;
        send_state(&s, wall);
        assert_int_equal(sink.n_cmd, before + 1);
        assert_true(sink.cmd.tick == k && sink.cmd.flags == 0);
        c = (sr_actions_cmd_t){sink.cmd.v, sink.cmd.omega};
        plant_step(&pl, &c, 0.01);
        sr_bridge_poll(&bridge, wall);
    }
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_DONE);
    assert_int_equal(sink.n_exec, 2);
    assert_true(sink.exec[0].chain_seq == 40 && sink.exec[1].status == SR_OK);
    for (int i = 0; i < sink.n_exec; ++i)
        srmsg_exec_event_t_decode_cleanup(&sink.exec[i]);
    assert_int_equal(sink.n_request, requests);
    /* Done: zeros, not stops; the episode is over, not waiting. */
    m = state_of(&pl, k, 5);
    send_state(&m, wall + 10000);
    assert_true(sink.cmd.flags == 0 && sink.cmd.v == 0.0 && sink.n_request == requests);
    sr_bridge_poll(&bridge, wall + 10 * SR_BRIDGE_PLAN_REQUEST_US);
    assert_int_equal(sink.n_request, requests);

    /* A new episode: stop, and a request for it at once. */
    m = state_of(&pl, 0, 6);
    send_state(&m, wall + 20000);
    assert_true(sink.cmd.flags == SRMSG_CMD_T_FLAG_STOP && sink.cmd.epoch == 6);
    assert_int_equal(sink.n_request, requests + 1);
    expect_request(6, -1, SR_IDLE, 0, -1);
}

/* A plan that comes before any state of its epoch: checked at once, made from the epoch's
 * first state and started on it. */
static void test_plan_before_its_state(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    int64_t wall = 0;
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall);
    sr_bridge_set_bindings(&bridge, &bindings);
    sr_bridge_set_await_plan(&bridge, true);
    /* A bad one is refused at once, before its state. */
    sr_plan_t bad = a_plan(60, 8);
    bad.steps[1].n_args = 1;
    assert_int_equal(send_plan(&bad, wall), SR_E_PLAN_ARITY);
    assert_int_equal(sink.n_request, 1);
    expect_request(8, 60, SR_E_PLAN_ARITY, 2, -1);
    /* A good one waits: READY with its seq, nothing commanded. */
    const sr_plan_t good = a_plan(61, 8);
    assert_int_equal(send_plan(&good, wall), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    assert_true(sink.status.state == SRMSG_RUNTIME_STATUS_T_STATE_READY && sink.status.chain_seq == 61);
    assert_int_equal(sink.n_cmd, 0);
    /* A state of the episode before: stopped and asked for (no chain for epoch 7). */
    plant_t pl;
    plant_init(&pl, 0, 0, 0, 0, 2, 0);
    srmsg_state_t m = state_of(&pl, 3, 7);
    send_state(&m, wall);
    assert_true(sink.cmd.flags == SRMSG_CMD_T_FLAG_STOP && sink.cmd.epoch == 7);
    expect_request(7, -1, SR_IDLE, 0, -1);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    /* The first state of epoch 8: made from it, and it gets the chain's first command. */
    m = state_of(&pl, 0, 8);
    m.robot_x = 0.5;
    send_state(&m, wall + 10000);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_true(sink.cmd.tick == 0 && sink.cmd.epoch == 8 && sink.cmd.flags == 0 && sink.cmd.v > 0.0);
    assert_int_equal(sink.status.chain_seq, 61);
    assert_true(bridge.exec.chain.actions[0].params[0].value == 0.5 + SR_DRIBBLER_OFFSET);
    /* An SR_CHAIN replaces a plan's chain as it always did. */
    const int nc = encode_chain(62, 8);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)nc, wall), SR_OK);
    assert_true(bridge.state == SRMSG_RUNTIME_STATUS_T_STATE_READY && !bridge.chain_from_plan);
}

/* A chain made from a plan fails: a request at once naming the plan, the fault and the
 * step; stopped until a new plan, which starts on the stored state at once. Without
 * await-plan mode the request goes out too (once), the answers stay plain zeros. */
static void test_failed_plan_chain_asks_again(void **state)
{
    (void)state;
    for (int await = 0; await < 2; ++await) {
        memset(&sink, 0, sizeof sink);
        int64_t wall = 0;
        sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall);
        sr_bridge_set_bindings(&bridge, &bindings);
        sr_bridge_set_await_plan(&bridge, await != 0);
        /* One dribbleBall with no ball anywhere near: SR_E_BALL_LOST after 0.5 s. */
        sr_plan_t p = a_plan(70, 2);
        p.n_steps = 1;
        p.steps[0] = p.steps[1];
        p.steps[0].args[0] = 2;
        p.n_links = 0;
        srmsg_state_t m = a_state(0, 2);
        m.ball_x = 9.0;
        send_state(&m, wall);
        assert_int_equal(sink.n_request, await);
        assert_int_equal(send_plan(&p, wall), SR_OK);
        assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
        int64_t k = 1;
        for (; k < 200 && bridge.state == SRMSG_RUNTIME_STATUS_T_STATE_RUNNING; ++k) {
            m = a_state(k, 2);
            m.ball_x = 9.0;
            send_state(&m, wall += 10000);
        }
        assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_FAILED);
        assert_int_equal(bridge.last_status, SR_E_BALL_LOST);
        assert_int_equal(sink.n_request, await + 1);
        expect_request(2, 70, SR_E_BALL_LOST, 1, -1);
        assert_int_equal(sink.cmd.flags, await ? SRMSG_CMD_T_FLAG_STOP : 0);
        assert_true(sink.cmd.v == 0.0 && sink.cmd.omega == 0.0);
        /* Failed: stops (await) and the request repeated at the rate limit. */
        m = a_state(k, 2);
        send_state(&m, wall += 10000);
        assert_int_equal(sink.cmd.flags, await ? SRMSG_CMD_T_FLAG_STOP : 0);
        sr_bridge_poll(&bridge, wall + SR_BRIDGE_PLAN_REQUEST_US);
        assert_int_equal(sink.n_request, await ? 3 : 1);
        expect_request(2, 70, SR_E_BALL_LOST, 1, -1);
        /* A new plan: started on the stored state at once. */
        const int cmds = sink.n_cmd;
        const sr_plan_t again = a_plan(71, 2);
        assert_int_equal(send_plan(&again, wall), SR_OK);
        assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
        assert_int_equal(sink.n_cmd, cmds + 1);
        assert_true(sink.cmd.tick == k && sink.cmd.flags == 0);
        assert_int_equal(sink.n_exec, 1); /* the failed action's event */
        assert_int_equal(sink.exec[0].status, SR_E_BALL_LOST);
        srmsg_exec_event_t_decode_cleanup(&sink.exec[0]);
    }
}

/* ---- the chain report ------------------------------------------------------------------ */

/* The report against the loaded chain c: types, ids, free flags, values, and the free
 * ranges as sr_chain_validate resolved them over each id; bound ones lo = hi = value. */
static void assert_report_is_chain(const srmsg_chain_report_t *r, const sr_chain_t *c)
{
    assert_int_equal(r->n_actions, c->n_actions);
    for (int32_t a = 0; a < c->n_actions; ++a) {
        const srmsg_action_t *ra = &r->actions[a];
        assert_int_equal(ra->type, c->actions[a].type);
        assert_int_equal(ra->n_params, c->actions[a].n_params);
        for (int32_t i = 0; i < ra->n_params; ++i) {
            const sr_chain_value_t *v = &c->values[c->slot[a][i]];
            assert_int_equal(ra->param_id[i], c->actions[a].params[i].id);
            assert_int_equal(ra->is_free[i], v->is_free);
            assert_memory_equal(&ra->value[i], &v->value, sizeof v->value);
            if (v->is_free)
                assert_true(ra->lo[i] == v->lo && ra->hi[i] == v->hi);
            else
                assert_true(ra->lo[i] == v->value && ra->hi[i] == v->value);
        }
    }
}

/* One report per accepted chain, before its READY: a fixed chain's ranges intersected over
 * each id; a planned chain as the registry instantiates it (from the latest state, or from
 * the first state of its epoch when the plan came before it); none for a refused chain or
 * plan, nor for a plan repeated. */
static void test_chain_report(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    int64_t wall = 0;
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall);
    sr_bridge_set_bindings(&bridge, &bindings);
    assert_string_equal(bridge.ch.chain_report, "SR_CHAIN_REPORT_t1");

    /* A fixed chain in greedy mode whose two actions give ids 13 and 14 different ranges. */
    static srmsg_chain_t c;
    int n = encode_chain(5, 2);
    srmsg_chain_t_decode(buf, 0, n, &c);
    c.mode = SRMSG_CHAIN_T_MODE_GREEDY;
    c.actions[0].hi[7] = 2.0;  /* id 14: [0, 2] here, [0.1, 0.3] in dribbleBall */
    c.actions[1].lo[3] = 0.1;
    c.actions[1].lo[2] = -1.0; /* id 13: [-pi, pi] in approachBall, [-1, 2] here */
    c.actions[1].hi[2] = 2.0;
    n = srmsg_chain_t_encode(buf, 0, sizeof buf, &c);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall), SR_OK);
    assert_int_equal(sink.n_report, 1);
    assert_int_equal(sink.n_status_at_report, 0); /* before the READY it announces */
    assert_int_equal(sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    const srmsg_chain_report_t *r = &sink.report;
    assert_true(r->chain_seq == 5 && r->epoch == 2 && r->mode == SRMSG_CHAIN_T_MODE_GREEDY &&
                r->status == SR_OK && !r->from_plan && r->n_actions == 2);
    for (int a = 0; a < 2; ++a) {
        const srmsg_action_t *ra = &r->actions[a];
        const int p13 = a == 0 ? 6 : 2, p14 = a == 0 ? 7 : 3;
        assert_true(ra->param_id[p13] == 13 && ra->is_free[p13]);
        assert_true(ra->lo[p13] == -1.0 && ra->hi[p13] == 2.0);
        assert_true(ra->param_id[p14] == 14 && ra->is_free[p14]);
        assert_true(ra->lo[p14] == 0.1 && ra->hi[p14] == 0.3);
        assert_true(ra->value[p14] == 0.3); /* the default fill: the top of a speed range */
    }
    assert_true(!r->actions[0].is_free[4] && r->actions[0].value[4] == 2.0 &&
                r->actions[0].lo[4] == 2.0 && r->actions[0].hi[4] == 2.0);
    assert_true(r->actions[1].param_id[4] == 21 && r->actions[1].value[4] == 4.0);
    assert_report_is_chain(r, &bridge.rx_chain.chain);
    /* A refused chain: no report. */
    c.actions[0].lo[7] = 3.0;
    n = srmsg_chain_t_encode(buf, 0, sizeof buf, &c);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall), SR_E_RANGE);
    assert_int_equal(sink.n_report, 1);

    /* A plan for the epoch of the latest state: the chain the registry makes from that
     * state, reported once, shared ids and the link's range on vtrag included. */
    plant_t pl;
    plant_init(&pl, 0.5, -0.25, 0.3, 0.4, 2, 0);
    srmsg_state_t m = state_of(&pl, 0, 3);
    send_state(&m, wall);
    const sr_plan_t p = a_plan(80, 3);
    assert_int_equal(send_plan(&p, wall), SR_OK);
    assert_int_equal(sink.n_report, 2);
    r = &sink.report;
    assert_true(r->chain_seq == 80 && r->epoch == 3 && r->from_plan && r->n_actions == 2 &&
                r->mode == SR_CHAIN_MODE_DEFAULT && r->status == SR_OK);
    static sr_chain_t expect;
    sr_plan_error_t err;
    const sr_actions_state_t s = {.x = pl.x, .y = pl.y, .phi = pl.phi, .v = pl.v,
                                  .omega = pl.omega, .ball_x = pl.ball_x, .ball_y = pl.ball_y};
    assert_int_equal(sr_plan_instantiate(&bindings, &p, &s, &expect, &err), SR_OK);
    assert_int_equal(sr_chain_fill(&expect, p.mode), SR_OK);
    assert_report_is_chain(r, &expect);
    const srmsg_action_t *ap = &r->actions[0], *dr = &r->actions[1];
    assert_true(ap->type == SRMSG_ACTION_T_ACTION_APPROACH_BALL &&
                dr->type == SRMSG_ACTION_T_ACTION_DRIBBLE_BALL);
    assert_true(fabs(ap->value[0] - (0.5 + SR_DRIBBLER_OFFSET * cos(0.3))) < 1e-12);
    assert_true(!ap->is_free[0] && ap->value[3] == 0.4);
    for (int i = 0; i < 4; ++i) /* dribbleBall starts where approachBall ends: one id */
        assert_int_equal(dr->param_id[i], ap->param_id[4 + i]);
    assert_true(ap->is_free[6] && ap->lo[6] == -PI && ap->hi[6] == PI);
    assert_true(ap->is_free[7] && ap->lo[7] == 0.0 && ap->hi[7] == 0.3); /* [0, 2] and the link */
    assert_true(dr->is_free[3] && dr->lo[3] == 0.0 && dr->hi[3] == 0.3);
    assert_true(!dr->is_free[7] && dr->value[7] == 0.0); /* at rest at the plan's end */
    /* The same plan again (the node's answer to a repeated request): no second report. */
    assert_int_equal(send_plan(&p, wall), SR_OK);
    assert_int_equal(sink.n_report, 2);
    /* A plan that does not instantiate: no report. */
    sr_plan_t bad = a_plan(81, 3);
    bad.steps[0].op = 99;
    assert_int_equal(send_plan(&bad, wall), SR_E_PLAN_OPERATOR);
    assert_int_equal(sink.n_report, 2);
    /* A plan before its epoch's first state: reported when that state makes its chain. */
    const sr_plan_t later = a_plan(82, 4);
    assert_int_equal(send_plan(&later, wall), SR_OK);
    assert_int_equal(sink.n_report, 2);
    plant_init(&pl, -1.0, 0.5, 0.0, 0.0, 2, 0);
    m = state_of(&pl, 0, 4);
    send_state(&m, wall + 10000);
    assert_int_equal(sink.n_report, 3);
    assert_true(sink.report.chain_seq == 82 && sink.report.epoch == 4 && sink.report.from_plan);
    assert_true(sink.report.actions[0].value[0] == -1.0 + SR_DRIBBLER_OFFSET);
    assert_report_is_chain(&sink.report, &bridge.rx_chain.chain);

    /* The largest report fits the bridge's buffer. */
    static srmsg_chain_report_t full;
    memset(&full, 0, sizeof full);
    full.n_actions = SR_MAX_ACTIONS;
    for (int a = 0; a < SR_MAX_ACTIONS; ++a)
        full.actions[a].n_params = SR_MAX_PARAMS_PER_ACTION;
    assert_true(srmsg_chain_report_t_encoded_size(&full) <= SR_BRIDGE_TX_MAX);
}

/* ---- the arm (sr_runtime --domain arm) ------------------------------------------------- */

static int encode_arm_state(const srmsg_arm_state_t *m)
{
    return srmsg_arm_state_t_encode(buf, 0, sizeof buf, m);
}

static srmsg_arm_state_t an_arm_state(int64_t tick, int32_t epoch, const arm_t *a)
{
    srmsg_arm_state_t m = {.utime = tick * 10000, .tick = tick, .epoch = epoch,
                           .tool = {0.6, 0.0, 0.0}};
    for (int i = 0; i < 2; ++i) {
        m.q[i] = a->q[i];
        m.qdot[i] = a->qd[i];
    }
    return m;
}

static void test_decode_arm_state(void **state)
{
    (void)state;
    const arm_t a = arm_at(0.3, -0.2);
    const srmsg_arm_state_t m = an_arm_state(4, 6, &a);
    const int n = encode_arm_state(&m);
    assert_true(n > 0);
    sr_bridge_arm_state_msg_t out;
    assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)n, &out), SR_OK);
    assert_true(out.tick == 4 && out.epoch == 6 && out.utime == 40000);
    assert_true(out.joints.q[0] == 0.3 && out.joints.q[1] == -0.2 && out.joints.qdot[1] == 0.0);
    for (int len = 0; len < n; ++len)
        assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)len, &out), SR_E_DECODE);
    assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)n + 1, &out), SR_E_DECODE);
    uint32_t x = 54321; /* garbage: a fixed pseudo-random fill */
    for (int trial = 0; trial < 200; ++trial) {
        for (int i = 0; i < n; ++i) {
            x = x * 1664525u + 1013904223u;
            buf[i] = (uint8_t)(x >> 24);
        }
        assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)n, &out), SR_E_DECODE);
    }
    /* The soccer state on the arm's channel is another type. */
    const srmsg_state_t soccer = a_state(4, 6);
    assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)encode_state(&soccer), &out),
                     SR_E_DECODE);
    /* NaN or inf in any field. */
    for (int f = 0; f < 9; ++f) {
        srmsg_arm_state_t bad = m;
        double *fields[9] = {&bad.q[0], &bad.q[1], &bad.qdot[0], &bad.qdot[1], &bad.torque[0],
                             &bad.torque[1], &bad.tool[0], &bad.tool[1], &bad.tool[2]};
        *fields[f] = f % 2 ? NAN : -INFINITY;
        assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)encode_arm_state(&bad), &out),
                         SR_E_NOT_FINITE);
    }
    assert_int_equal(sr_bridge_decode_arm_state(NULL, 10, &out), SR_E_DECODE);
}

typedef struct {
    int n_cmd, n_status, n_exec, n_stop, n_report;
    srmsg_arm_cmd_t cmd;
    srmsg_runtime_status_t status;
    srmsg_exec_event_t exec[4];
    srmsg_chain_report_t report;
} arm_sink_t;

static int arm_sink_publish(void *ctx, const char *channel, const void *data, size_t len)
{
    arm_sink_t *s = ctx;
    if (strcmp(channel, "SR_CMD_ARM_t1") == 0) {
        assert_int_equal(srmsg_arm_cmd_t_decode(data, 0, (int)len, &s->cmd), (int)len);
        s->n_cmd++;
        s->n_stop += (s->cmd.flags & SRMSG_ARM_CMD_T_FLAG_STOP) != 0;
    } else if (strcmp(channel, "SR_RT_STATUS_ARM_t1") == 0) {
        assert_int_equal(srmsg_runtime_status_t_decode(data, 0, (int)len, &s->status), (int)len);
        s->n_status++;
    } else if (strcmp(channel, "SR_EXEC_ARM_t1") == 0) {
        assert_true(s->n_exec < 4);
        srmsg_exec_event_t *e = &s->exec[s->n_exec++];
        assert_int_equal(srmsg_exec_event_t_decode(data, 0, (int)len, e), (int)len);
    } else if (strcmp(channel, "SR_CHAIN_REPORT_ARM_t1") == 0) {
        take_report(data, len, &s->report, &s->n_report);
    } else {
        fail_msg("published on %s", channel); /* no plan requests, no soccer channels */
    }
    return 0;
}

static arm_sink_t arm_sink;

/* A chain of reaches through (-0.6, -0.3), (-0.1, 0.2), (0.4, 0.6), (0.9, 0.3), resting at
 * each way-point (the velocities free in [0, 1], filled with 0), seq and epoch given. */
static int encode_reach_chain(int32_t seq, int32_t epoch)
{
    static const double wp[4][2] = {{-0.6, -0.3}, {-0.1, 0.2}, {0.4, 0.6}, {0.9, 0.3}};
    static srmsg_chain_t c;
    memset(&c, 0, sizeof c);
    c.seq = seq;
    c.epoch = epoch;
    c.n_actions = 3;
    for (int k = 0; k < 3; ++k) {
        int32_t ids[8];
        double v[8];
        for (int side = 0; side < 2; ++side)
            for (int i = 0; i < 4; ++i) {
                ids[4 * side + i] = 10 * (k + side) + i + 1;
                v[4 * side + i] = i < 2 ? wp[k + side][i] : 0.0;
            }
        /* the inner way-points' velocities free in [0, 1] */
        const uint8_t free_mask = (uint8_t)((k > 0 ? 0x0C : 0) | (k < 2 ? 0xC0 : 0));
        c.actions[k] = msg_action(SRMSG_ACTION_T_ACTION_REACH, ids, v, free_mask, 0.0, 1.0);
    }
    return srmsg_chain_t_encode(buf, 0, sizeof buf, &c);
}

static sr_status send_arm_state(const srmsg_arm_state_t *m, int64_t wall)
{
    const int n = encode_arm_state(m);
    return sr_bridge_handle(&bridge, "SR_STATE_ARM_t1", buf, (size_t)n, wall);
}

/* The arm's protocol: the _ARM channels, one arm_cmd_t per state with its tick and epoch,
 * the hold where soccer commands zero, a chain of reaches run to the end in closed loop,
 * events, malformed and foreign input counted and dropped, plans ignored. */
static void test_arm_protocol(void **state)
{
    (void)state;
    memset(&arm_sink, 0, sizeof arm_sink);
    int64_t wall = 1000000;
    assert_int_equal(sr_bridge_init_domain(&bridge, 7, "_t1", arm_sink_publish, &arm_sink, NULL,
                                           wall), SR_E_ARG);
    assert_int_equal(sr_bridge_init_domain(&bridge, SR_BRIDGE_ARM, "_t1", arm_sink_publish,
                                           &arm_sink, NULL, wall), SR_OK);
    assert_string_equal(bridge.ch.state, "SR_STATE_ARM_t1");
    assert_string_equal(bridge.ch.cmd, "SR_CMD_ARM_t1");
    assert_string_equal(bridge.ch.chain, "SR_CHAIN_ARM_t1");
    assert_string_equal(bridge.ch.exec, "SR_EXEC_ARM_t1");
    assert_string_equal(bridge.ch.refine, "SR_REFINE_ARM_t1");
    assert_string_equal(bridge.ch.status, "SR_RT_STATUS_ARM_t1");
    assert_string_equal(bridge.ch.chain_report, "SR_CHAIN_REPORT_ARM_t1");
    assert_int_equal(sr_bridge_set_await_plan(&bridge, true), SR_E_CONFIG);
    assert_int_equal(sr_bridge_set_await_plan(&bridge, false), SR_OK);
    assert_int_equal(sr_bridge_poll(&bridge, wall), SR_OK);
    assert_int_equal(arm_sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_IDLE);

    /* Idle: each state is answered with the hold, not zero torque (the link would fall). */
    arm_t arm = arm_at(-0.6, -0.3);
    srmsg_arm_state_t m = an_arm_state(0, 8, &arm);
    assert_int_equal(send_arm_state(&m, wall), SR_OK);
    assert_int_equal(arm_sink.n_cmd, 1);
    assert_true(arm_sink.cmd.tick == 0 && arm_sink.cmd.epoch == 8 && arm_sink.cmd.flags == 0);
    assert_true(fabs(arm_sink.cmd.torque[1] - 11.0 * cos(-0.3)) < 1e-9);

    /* Foreign and malformed input: counted and dropped, nothing answered. */
    const srmsg_state_t soccer = a_state(1, 8);
    int n = encode_state(&soccer);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_ARM_t1", buf, (size_t)n, wall),
                     SR_E_DECODE);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_t1", buf, (size_t)n, wall), SR_OK);
    assert_int_equal(bridge.n_malformed, 1);
    m = an_arm_state(1, 8, &arm);
    m.qdot[0] = NAN;
    assert_int_equal(send_arm_state(&m, wall), SR_E_NOT_FINITE);
    assert_int_equal(bridge.n_malformed, 2);
    assert_int_equal(arm_sink.n_cmd, 1);
    /* A soccer chain is not the arm's: refused like an invalid chain. */
    n = encode_chain(30, 9);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_ARM_t1", buf, (size_t)n, wall),
                     SR_E_ACTION_TYPE);
    assert_int_equal(bridge.n_malformed, 3);
    assert_int_equal(arm_sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_IDLE);
    assert_int_equal(arm_sink.status.last_status, SR_E_ACTION_TYPE);
    /* Plans are soccer's: SR_PLAN_ARM is not listened to. */
    const sr_plan_t plan = a_plan(40, 9);
    n = encode_plan(&plan);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_PLAN_ARM_t1", pbuf, (size_t)n, wall), SR_OK);
    assert_int_equal(bridge.n_plan, 0);

    /* A chain of reaches for epoch 9: READY; a state of epoch 8 is held, the chain waits. */
    assert_int_equal(arm_sink.n_report, 0); /* refused chains are not reported */
    n = encode_reach_chain(31, 9);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_ARM_t1", buf, (size_t)n, wall), SR_OK);
    assert_int_equal(arm_sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    /* Its report: three reaches, the inner way-points' velocities free in [0, 1] (each shared
     * by two reaches, one id), filled with 0; the rest bound. */
    assert_int_equal(arm_sink.n_report, 1);
    const srmsg_chain_report_t *rep = &arm_sink.report;
    assert_true(rep->chain_seq == 31 && rep->epoch == 9 && rep->n_actions == 3 &&
                rep->status == SR_OK && !rep->from_plan && rep->mode == SR_CHAIN_MODE_DEFAULT);
    for (int k = 0; k < 3; ++k) {
        const srmsg_action_t *a = &rep->actions[k];
        assert_true(a->type == SRMSG_ACTION_T_ACTION_REACH && a->n_params == 8);
        for (int i = 0; i < 8; ++i) {
            const int wp = k + i / 4;
            assert_int_equal(a->param_id[i], 10 * wp + i % 4 + 1);
            const bool free_v = i % 4 >= 2 && wp > 0 && wp < 3;
            assert_int_equal(a->is_free[i], free_v);
            if (free_v)
                assert_true(a->lo[i] == 0.0 && a->hi[i] == 1.0 && a->value[i] == 0.0);
            else
                assert_true(a->lo[i] == a->value[i] && a->hi[i] == a->value[i]);
        }
    }
    assert_int_equal(arm_sink.status.chain_seq, 31);
    m = an_arm_state(1, 8, &arm);
    assert_int_equal(send_arm_state(&m, wall), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    assert_int_equal(sr_arm_exec_get_state(&bridge.arm), SR_EXEC_LOADED);

    /* Closed loop on epoch 9: one command per state, its tick and epoch. */
    int ticks = 0;
    for (int64_t k = 0; k < 1000 && bridge.state != SRMSG_RUNTIME_STATUS_T_STATE_DONE; ++k) {
        wall += 10000;
        m = an_arm_state(k, 9, &arm);
        const int before = arm_sink.n_cmd;
        assert_int_equal(send_arm_state(&m, wall), SR_OK);
        assert_int_equal(arm_sink.n_cmd, before + 1);
        assert_true(arm_sink.cmd.tick == k && arm_sink.cmd.epoch == 9 && arm_sink.cmd.flags == 0);
        arm_step(&arm, arm_sink.cmd.torque);
        sr_bridge_poll(&bridge, wall);
        ticks++;
    }
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_DONE);
    assert_int_equal(arm_sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_DONE);
    assert_int_equal(arm_sink.status.action_index, 2);
    assert_int_equal(arm_sink.n_exec, 3);
    for (int i = 0; i < 3; ++i) {
        const srmsg_exec_event_t *e = &arm_sink.exec[i];
        assert_string_equal(e->name, "reach");
        assert_true(e->chain_seq == 31 && e->epoch == 9 && e->action_index == i);
        assert_true(e->action_type == SRMSG_ACTION_T_ACTION_REACH && e->status == 0);
        assert_true(i == 0 || e->start_tick == arm_sink.exec[i - 1].end_tick);
        assert_true(e->param[6] == 0.0 && e->param[7] == 0.0); /* the default fill */
        assert_true(fabs(e->executed_duration - (double)(e->end_tick - e->start_tick) * 0.01)
                    < 1e-12);
    }
    for (int i = 0; i < arm_sink.n_exec; ++i)
        srmsg_exec_event_t_decode_cleanup(&arm_sink.exec[i]);
    assert_true(fabs(arm.q[0] - 0.9) < 0.02 && fabs(arm.q[1] - 0.3) < 0.02);
    assert_true(bridge.n_state == 2 + ticks && bridge.n_chain == 1);

    /* Done: the states of the episode are still answered, with the hold at the end. */
    const double q_end[2] = {arm.q[0], arm.q[1]};
    for (int64_t k = ticks; k < ticks + 200; ++k) {
        wall += 10000;
        m = an_arm_state(k, 9, &arm);
        assert_int_equal(send_arm_state(&m, wall), SR_OK);
        assert_true(arm_sink.cmd.tick == k && arm_sink.cmd.flags == 0);
        arm_step(&arm, arm_sink.cmd.torque);
    }
    assert_true(fabs(arm.q[0] - q_end[0]) < 0.003 && fabs(arm.q[1] - q_end[1]) < 0.003);
    assert_int_equal(arm_sink.n_stop, 0);

    /* A new episode elsewhere: the hold takes the new position, it does not pull the arm
     * back to the old one. */
    arm = arm_at(0.2, 0.1);
    m = an_arm_state(0, 10, &arm);
    assert_int_equal(send_arm_state(&m, wall), SR_OK);
    assert_true(fabs(arm_sink.cmd.torque[0]) < 1e-9);
    assert_true(fabs(arm_sink.cmd.torque[1] - 11.0 * cos(0.1)) < 1e-9);
}

/* Stale inputs while a chain runs on the arm: arm_cmd_t stops (FLAG_STOP, TICK_NONE, zero
 * torque: the servos then hold the arm), STALE, and the chain resumes with the states. */
static void test_arm_stale(void **state)
{
    (void)state;
    memset(&arm_sink, 0, sizeof arm_sink);
    int64_t wall = 0;
    sr_bridge_init_domain(&bridge, SR_BRIDGE_ARM, "_t1", arm_sink_publish, &arm_sink, NULL, wall);
    int n = encode_reach_chain(2, 4);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_ARM_t1", buf, (size_t)n, wall), SR_OK);
    arm_t arm = arm_at(-0.6, -0.3);
    srmsg_arm_state_t m = an_arm_state(0, 4, &arm);
    send_arm_state(&m, wall);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    const int cmds = arm_sink.n_cmd;
    sr_bridge_poll(&bridge, wall + SR_STALE_US - 1);
    assert_int_equal(arm_sink.n_cmd, cmds);
    sr_bridge_poll(&bridge, wall + 20000);
    assert_int_equal(arm_sink.n_cmd, cmds + 1);
    assert_true(arm_sink.cmd.tick == SRMSG_ARM_CMD_T_TICK_NONE &&
                arm_sink.cmd.flags == SRMSG_ARM_CMD_T_FLAG_STOP && arm_sink.cmd.epoch == 4);
    assert_true(arm_sink.cmd.torque[0] == 0.0 && arm_sink.cmd.torque[1] == 0.0);
    assert_int_equal(arm_sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_STALE);
    assert_int_equal(bridge.n_stale, 1);
    sr_bridge_poll(&bridge, wall + 30000);
    assert_int_equal(arm_sink.n_cmd, cmds + 2);
    m = an_arm_state(1, 4, &arm);
    send_arm_state(&m, wall + 31000);
    assert_int_equal(arm_sink.status.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_true(arm_sink.cmd.tick == 1 && arm_sink.cmd.flags == 0);
    /* Not a chain of the soccer bridge either: reaches on SR_CHAIN are refused as before
     * the arm had them (an unknown type then, the wrong domain now). */
    memset(&sink, 0, sizeof sink);
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, wall);
    n = encode_reach_chain(3, 4);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, wall),
                     SR_E_ACTION_TYPE);
    assert_int_equal(bridge.n_malformed, 1);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_IDLE);
}

/* ---- the input checks (issue 13, item 4) ------------------------------------------------ */

static sr_status handle_state_msg(const srmsg_state_t *m, int64_t wall)
{
    const int n = encode_state(m);
    return sr_bridge_handle(&bridge, "SR_STATE_t1", buf, (size_t)n, wall);
}

/* A bridge running chain (1, epoch 3) from a_state(0, 3) at wall 0. */
static void running_bridge(void)
{
    memset(&sink, 0, sizeof sink);
    assert_int_equal(sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, 0), SR_OK);
    const int n = encode_chain(1, 3);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, 0), SR_OK);
    const srmsg_state_t m = a_state(0, 3);
    send_state(&m, 0);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
}

/* state_t.domain: anything but DOMAIN_SOCCER is dropped (counted), never answered, never
 * starts or drives a chain; an arm state on the soccer channel does not decode. */
static void test_state_domain_checked(void **state)
{
    (void)state;
    srmsg_state_t m = a_state(2, 7);
    sr_bridge_state_msg_t out;
    for (int d = -128; d < 128; ++d) {
        m.domain = (int8_t)d;
        const sr_status st = sr_bridge_decode_state(buf, (size_t)encode_state(&m), &out);
        assert_int_equal(st, d == SRMSG_STATE_T_DOMAIN_SOCCER ? SR_OK : SR_E_DOMAIN);
    }
    /* A chain waits (READY) for epoch 3: a state of epoch 3 with domain 0 must not start it. */
    memset(&sink, 0, sizeof sink);
    assert_int_equal(sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, 0), SR_OK);
    int n = encode_chain(1, 3);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, 0), SR_OK);
    m = a_state(0, 3);
    m.domain = 0;
    assert_int_equal(handle_state_msg(&m, 1000), SR_E_DOMAIN);
    m.domain = 2;
    assert_int_equal(handle_state_msg(&m, 2000), SR_E_DOMAIN);
    assert_int_equal(bridge.n_malformed, 2);
    assert_int_equal(bridge.n_state, 0);
    assert_int_equal(sink.n_cmd, 0);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    /* An arm state on SR_STATE: another type. */
    const arm_t a = arm_at(0.1, 0.2);
    const srmsg_arm_state_t arm = an_arm_state(0, 3, &a);
    n = encode_arm_state(&arm);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_STATE_t1", buf, (size_t)n, 3000), SR_E_DECODE);
    assert_int_equal(bridge.n_malformed, 3);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_READY);
    /* While running: a foreign-domain state of the chain's epoch is dropped, no command. */
    running_bridge();
    const int cmds = sink.n_cmd;
    m = a_state(1, 3);
    m.domain = 0;
    assert_int_equal(handle_state_msg(&m, 10000), SR_E_DOMAIN);
    assert_int_equal(sink.n_cmd, cmds);
    assert_int_equal(bridge.n_malformed, 1);
    assert_int_equal(bridge.last_tick, 0);
    /* The drop is reported in the next status (sooner than 1 Hz). */
    sr_bridge_poll(&bridge, 10000 + SR_CONTROL_PERIOD_US);
    assert_int_equal(sink.status.n_malformed, 1);
}

/* A negative tick is dropped (counted), never answered with a motion command. */
static void test_negative_tick_dropped(void **state)
{
    (void)state;
    running_bridge();
    const int cmds = sink.n_cmd;
    const int64_t ticks[] = {-1, -2, INT64_MIN};
    for (int i = 0; i < 3; ++i) {
        srmsg_state_t m = a_state(1, 3);
        m.tick = ticks[i];
        assert_int_equal(handle_state_msg(&m, 1000 * (i + 1)), SR_E_TICK);
    }
    assert_int_equal(sink.n_cmd, cmds);
    assert_int_equal(bridge.n_malformed, 3);
    assert_int_equal(bridge.n_state, 1);
    /* Idle, too: no zero either (a dropped state gets no answer). */
    memset(&sink, 0, sizeof sink);
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, 0);
    srmsg_state_t m = a_state(0, 1);
    m.tick = -1;
    assert_int_equal(handle_state_msg(&m, 0), SR_E_TICK);
    assert_int_equal(sink.n_cmd, 0);
    /* The arm's decoder too. */
    const arm_t a = arm_at(0.0, 0.0);
    srmsg_arm_state_t arm = an_arm_state(0, 3, &a);
    arm.tick = -1;
    sr_bridge_arm_state_msg_t out;
    assert_int_equal(sr_bridge_decode_arm_state(buf, (size_t)encode_arm_state(&arm), &out),
                     SR_E_TICK);
}

/* The epoch first: while chain (1, 3) runs, states of epoch 4 get zero but feed neither the
 * watchdog nor the clock, and do not end STALE. */
static void test_other_epoch_not_taken(void **state)
{
    (void)state;
    running_bridge();
    const int64_t clock0 = bridge.plant_time.now_us;
    const int64_t n_state = bridge.n_state;
    int64_t wall = 0;
    for (int k = 0; k < 10; ++k) {
        wall += 5000;
        srmsg_state_t m = a_state(k, 4);
        m.utime = 999999999 + k; /* would move the clock far ahead */
        const int before = sink.n_cmd;
        assert_int_equal(handle_state_msg(&m, wall), SR_OK);
        assert_int_equal(sink.n_cmd, before + 1);
        assert_true(sink.cmd.epoch == 4 && sink.cmd.tick == k && sink.cmd.v == 0.0 &&
                    sink.cmd.omega == 0.0);
        sr_bridge_poll(&bridge, wall);
    }
    assert_int_equal(bridge.plant_time.now_us, clock0);
    assert_int_equal(bridge.n_state, n_state);
    assert_int_equal(bridge.n_state_other_epoch, 10);
    assert_int_equal(bridge.n_malformed, 0);
    /* The watchdog saw no state of epoch 3 for 50 ms: stale, stopped. */
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_STALE);
    assert_int_equal(bridge.n_stale, 1);
    srmsg_state_t m = a_state(10, 4);
    assert_int_equal(handle_state_msg(&m, wall + 1000), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_STALE);
    /* A state of epoch 3 ends it. */
    m = a_state(1, 3);
    assert_int_equal(handle_state_msg(&m, wall + 2000), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_int_equal(bridge.plant_time.now_us, m.utime);
    assert_true(sink.cmd.epoch == 3 && sink.cmd.tick == 1);
}

/* utime monotonic per epoch: an older state of the same epoch is dropped (counted) and
 * does not rewind the clock; the same utime again is taken; a new epoch restarts it. */
static void test_utime_monotonic_per_epoch(void **state)
{
    (void)state;
    running_bridge();
    srmsg_state_t m = a_state(5, 3);
    assert_int_equal(handle_state_msg(&m, 1000), SR_OK);
    const int64_t t5 = bridge.plant_time.now_us;
    assert_int_equal(t5, m.utime);
    const int cmds = sink.n_cmd;
    m = a_state(6, 3);
    m.utime = t5 - 1;
    assert_int_equal(handle_state_msg(&m, 2000), SR_E_TIME_BACK);
    m.utime = INT64_MIN;
    assert_int_equal(handle_state_msg(&m, 3000), SR_E_TIME_BACK);
    assert_int_equal(bridge.plant_time.now_us, t5);
    assert_int_equal(sink.n_cmd, cmds);
    assert_int_equal(bridge.n_malformed, 2);
    assert_int_equal(bridge.n_state_time_back, 2);
    assert_int_equal(bridge.last_tick, 5);
    m.utime = t5; /* the same time: taken (a frozen clock is not a rewind) */
    assert_int_equal(handle_state_msg(&m, 4000), SR_OK);
    assert_int_equal(sink.n_cmd, cmds + 1);
    /* Another chain, a new episode whose clock starts at 0: restarted, not refused. */
    const int n = encode_chain(2, 8);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, 5000), SR_OK);
    m = a_state(0, 8);
    m.utime = 0;
    assert_int_equal(handle_state_msg(&m, 6000), SR_OK);
    assert_int_equal(bridge.plant_time.now_us, 0);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    /* The arm bridge checks the same. */
    memset(&arm_sink, 0, sizeof arm_sink);
    assert_int_equal(sr_bridge_init_domain(&bridge, SR_BRIDGE_ARM, "_t1", arm_sink_publish,
                                           &arm_sink, NULL, 0), SR_OK);
    const arm_t a = arm_at(0.0, 0.0);
    srmsg_arm_state_t arm = an_arm_state(3, 2, &a);
    assert_int_equal(send_arm_state(&arm, 0), SR_OK);
    arm.tick = 4;
    arm.utime -= 1;
    assert_int_equal(send_arm_state(&arm, 1000), SR_E_TIME_BACK);
    assert_int_equal(arm_sink.n_cmd, 1);
    assert_int_equal(bridge.n_malformed, 1);
    assert_int_equal(bridge.plant_time.now_us, 30000);
}

/* A plant time that stands still does not keep an action alive: the 30 s limit holds in
 * ticks of the control period too. */
static void test_frozen_utime_times_out(void **state)
{
    (void)state;
    running_bridge(); /* the robot never moves: approachBall never ends by itself */
    const int64_t limit_ticks = (int64_t)(SR_ACTION_TIME_LIMIT_S / 0.01);
    int64_t failed_at = -1;
    for (int64_t k = 1; k <= limit_ticks + 2 && failed_at < 0; ++k) {
        srmsg_state_t m = a_state(k, 3);
        m.utime = a_state(0, 3).utime; /* frozen */
        assert_int_equal(handle_state_msg(&m, k * 10000), SR_OK);
        if (bridge.state == SRMSG_RUNTIME_STATUS_T_STATE_FAILED)
            failed_at = k;
    }
    assert_true(failed_at >= limit_ticks && failed_at <= limit_ticks + 1);
    assert_int_equal(bridge.last_status, SR_E_TIMEOUT);
    assert_int_equal(sink.n_exec, 1);
    assert_int_equal(sink.exec[0].status, SR_E_TIMEOUT);
    srmsg_exec_event_t_decode_cleanup(&sink.exec[0]);
}

/* Crafted plant times and ticks: differences saturate (the ASan + UBSan build of this test
 * traps on an overflow), and the action fails at once instead of running on. */
static void test_extreme_times_do_not_overflow(void **state)
{
    (void)state;
    memset(&sink, 0, sizeof sink);
    sr_bridge_init(&bridge, "_t1", sink_publish, &sink, NULL, 0);
    int n = encode_chain(1, 3);
    sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, 0);
    srmsg_state_t m = a_state(0, 3);
    m.utime = INT64_MIN;
    assert_int_equal(handle_state_msg(&m, 0), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    m = a_state(1, 3);
    m.tick = INT64_MAX;
    m.utime = INT64_MAX;
    assert_int_equal(handle_state_msg(&m, 10000), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_FAILED);
    assert_int_equal(bridge.last_status, SR_E_TIMEOUT);
    assert_int_equal(sink.n_exec, 1);
    assert_true(sink.exec[0].executed_duration > 1e15 && isfinite(sink.exec[0].executed_duration));
    srmsg_exec_event_t_decode_cleanup(&sink.exec[0]);
}

/* Lock-step over a lossy link: a state of the tick the latest command answered is the
 * plant's resend (that command was lost). It gets the same command again, byte for byte,
 * counted in n_cmd_resent; it is not taken again (the chain does not step twice), but it is
 * fresh input for the watchdog (it ends STALE). */
static void test_resent_state_answered_again(void **state)
{
    (void)state;
    running_bridge();
    srmsg_state_t m = a_state(1, 3);
    assert_int_equal(handle_state_msg(&m, 1000), SR_OK);
    const srmsg_cmd_t first = sink.cmd;
    const int64_t n_state = bridge.n_state, clock = bridge.plant_time.now_us;
    const int cmds = sink.n_cmd;
    for (int k = 1; k <= 3; ++k) {
        assert_int_equal(handle_state_msg(&m, 1000 + 100 * k), SR_OK);
        assert_int_equal(sink.n_cmd, cmds + k);
        assert_memory_equal(&sink.cmd, &first, sizeof first);
    }
    assert_int_equal(bridge.n_cmd_resent, 3);
    assert_int_equal(bridge.n_state, n_state);
    assert_int_equal(bridge.plant_time.now_us, clock);
    assert_int_equal(bridge.n_malformed, 0);
    /* The next tick is taken as usual. */
    m = a_state(2, 3);
    assert_int_equal(handle_state_msg(&m, 2000), SR_OK);
    assert_int_equal(bridge.n_state, n_state + 1);
    assert_true(sink.cmd.tick == 2 && sink.cmd.epoch == 3);
    /* Stale, then the resend of tick 2 comes: running again, answered as before. */
    const srmsg_cmd_t second = sink.cmd;
    sr_bridge_poll(&bridge, 2000 + SR_STALE_US);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_STALE);
    assert_true(sink.cmd.tick == SRMSG_CMD_T_TICK_NONE);
    assert_int_equal(handle_state_msg(&m, 3000 + SR_STALE_US), SR_OK);
    assert_int_equal(bridge.state, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING);
    assert_memory_equal(&sink.cmd, &second, sizeof second);
    assert_int_equal(bridge.n_cmd_resent, 4);
    /* The same tick of another epoch is no resend, and its answer (zero: the chain runs in
     * epoch 3) does not replace the kept one: tick 2 of epoch 3 again gets that. */
    m = a_state(2, 4);
    assert_int_equal(handle_state_msg(&m, 4000 + SR_STALE_US), SR_OK);
    assert_int_equal(bridge.n_cmd_resent, 4);
    assert_true(sink.cmd.epoch == 4 && sink.cmd.v == 0.0);
    m = a_state(2, 3);
    assert_int_equal(handle_state_msg(&m, 4500 + SR_STALE_US), SR_OK);
    assert_int_equal(bridge.n_cmd_resent, 5);
    assert_memory_equal(&sink.cmd, &second, sizeof second);
    /* The status reports the count. */
    sr_bridge_poll(&bridge, 5000000);
    assert_int_equal(sink.status.n_cmd_resent, 5);
    /* Another chain loads: a late resend of the old episode gets no command of the old
     * chain (it is a state like any other: zero, the new chain waits for its epoch). */
    const int n = encode_chain(2, 5);
    assert_int_equal(sr_bridge_handle(&bridge, "SR_CHAIN_t1", buf, (size_t)n, 5000100), SR_OK);
    m = a_state(2, 3);
    assert_int_equal(handle_state_msg(&m, 5000200), SR_OK);
    assert_int_equal(bridge.n_cmd_resent, 5);
    assert_true(sink.cmd.epoch == 3 && sink.cmd.v == 0.0 && sink.cmd.omega == 0.0);
    /* Every command fits the kept answer. */
    const srmsg_cmd_t c = {0};
    const srmsg_arm_cmd_t a = {0};
    assert_true(srmsg_cmd_t_encoded_size(&c) <= SR_BRIDGE_CMD_MAX);
    assert_true(srmsg_arm_cmd_t_encoded_size(&a) <= SR_BRIDGE_CMD_MAX);
}

/* The arm bridge answers a resend the same way. */
static void test_arm_resent_state_answered_again(void **state)
{
    (void)state;
    memset(&arm_sink, 0, sizeof arm_sink);
    assert_int_equal(sr_bridge_init_domain(&bridge, SR_BRIDGE_ARM, "_t1", arm_sink_publish,
                                           &arm_sink, NULL, 0), SR_OK);
    const arm_t a = arm_at(0.2, 0.1);
    srmsg_arm_state_t m = an_arm_state(3, 2, &a);
    assert_int_equal(send_arm_state(&m, 0), SR_OK);
    const srmsg_arm_cmd_t first = arm_sink.cmd;
    const int64_t n_state = bridge.n_state;
    assert_int_equal(send_arm_state(&m, 100), SR_OK);
    assert_int_equal(arm_sink.n_cmd, 2);
    assert_memory_equal(&arm_sink.cmd, &first, sizeof first);
    assert_int_equal(bridge.n_cmd_resent, 1);
    assert_int_equal(bridge.n_state, n_state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_decode_state),
        cmocka_unit_test(test_decode_chain),
        cmocka_unit_test(test_protocol),
        cmocka_unit_test(test_received),
        cmocka_unit_test(test_stale),
        cmocka_unit_test(test_decode_plan),
        cmocka_unit_test(test_await_plan),
        cmocka_unit_test(test_plan_before_its_state),
        cmocka_unit_test(test_failed_plan_chain_asks_again),
        cmocka_unit_test(test_chain_report),
        cmocka_unit_test(test_decode_arm_state),
        cmocka_unit_test(test_arm_protocol),
        cmocka_unit_test(test_arm_stale),
        cmocka_unit_test(test_state_domain_checked),
        cmocka_unit_test(test_negative_tick_dropped),
        cmocka_unit_test(test_other_epoch_not_taken),
        cmocka_unit_test(test_utime_monotonic_per_epoch),
        cmocka_unit_test(test_frozen_utime_times_out),
        cmocka_unit_test(test_extreme_times_do_not_overflow),
        cmocka_unit_test(test_resent_state_answered_again),
        cmocka_unit_test(test_arm_resent_state_answered_again),
    };
    return cmocka_run_group_tests_name("bridge", tests, setup_bindings, NULL);
}
