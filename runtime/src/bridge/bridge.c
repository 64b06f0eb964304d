/* bridge: docs/protocol.md on top of the core. Decodes with lcm-gen's fixed-size decoders
 * (no allocation for these types) and encodes into a buffer of its own. */
#include "sr/bridge.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sr_internal/lcm_msgs.h"

/* The core's capacities and codes must match the wire types. */
#define SR_ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))
_Static_assert(SR_ARRAY_LEN(((srmsg_chain_t *)0)->actions) == SR_MAX_ACTIONS, "chain_t.actions");
_Static_assert(SR_ARRAY_LEN(((srmsg_action_t *)0)->value) == SR_MAX_PARAMS_PER_ACTION,
               "action_t.value");
_Static_assert(SR_ARRAY_LEN(((srmsg_exec_event_t *)0)->param) == SR_MAX_PARAMS_PER_ACTION,
               "exec_event_t.param");
_Static_assert(SR_ACTIONS_GOTO_POSE == SRMSG_ACTION_T_ACTION_GOTO_POSE, "ACTION_GOTO_POSE");
_Static_assert(SR_ACTIONS_APPROACH_BALL == SRMSG_ACTION_T_ACTION_APPROACH_BALL, "ACTION_APPROACH");
_Static_assert(SR_ACTIONS_DRIBBLE_BALL == SRMSG_ACTION_T_ACTION_DRIBBLE_BALL, "ACTION_DRIBBLE");
_Static_assert(SR_ACTIONS_REACH == SRMSG_ACTION_T_ACTION_REACH, "ACTION_REACH");
_Static_assert(SRMSG_CMD_T_TICK_NONE == SRMSG_ARM_CMD_T_TICK_NONE, "one TICK_NONE");
_Static_assert(SR_ARRAY_LEN(((srmsg_arm_state_t *)0)->q) == SR_REACH_N_JOINTS &&
               SR_ARRAY_LEN(((srmsg_arm_state_t *)0)->qdot) == SR_REACH_N_JOINTS &&
               SR_ARRAY_LEN(((srmsg_arm_cmd_t *)0)->torque) == SR_REACH_N_JOINTS,
               "arm_state_t, arm_cmd_t joints");
_Static_assert(SR_CHAIN_MODE_DEFAULT == SRMSG_CHAIN_T_MODE_DEFAULT, "MODE_DEFAULT");
_Static_assert(SR_CHAIN_MODE_GREEDY == SRMSG_CHAIN_T_MODE_GREEDY, "MODE_GREEDY");
_Static_assert(SR_CHAIN_MODE_REFINED == SRMSG_CHAIN_T_MODE_REFINED, "MODE_REFINED");
_Static_assert(SR_REFINE_COMPASS == SRMSG_REFINE_REPORT_T_STRATEGY_COMPASS, "STRATEGY_COMPASS");
_Static_assert(SR_REFINE_GA == SRMSG_REFINE_REPORT_T_STRATEGY_GA, "STRATEGY_GA");
_Static_assert(SR_ARRAY_LEN(((srmsg_plan_t *)0)->symbols) == SR_PLAN_MAX_SYMBOLS, "plan_t.symbols");
_Static_assert(SR_ARRAY_LEN(((srmsg_plan_t *)0)->steps) == SR_PLAN_MAX_STEPS, "plan_t.steps");
_Static_assert(SR_ARRAY_LEN(((srmsg_plan_t *)0)->links) == SR_PLAN_MAX_LINKS, "plan_t.links");
_Static_assert(SR_ARRAY_LEN(((srmsg_plan_symbol_t *)0)->coord) == SR_PLAN_N_COORDS,
               "plan_symbol_t.coord");
_Static_assert(SR_ARRAY_LEN(((srmsg_plan_step_t *)0)->args) == SR_PLAN_MAX_ARGS, "plan_step_t.args");
_Static_assert(SR_ARRAY_LEN(((srmsg_plan_link_t *)0)->param) == SR_PLAN_MAX_RANGES &&
               SR_ARRAY_LEN(((srmsg_plan_link_t *)0)->lo) == SR_PLAN_MAX_RANGES &&
               SR_ARRAY_LEN(((srmsg_plan_link_t *)0)->hi) == SR_PLAN_MAX_RANGES,
               "plan_link_t ranges");

/* Decode targets: fixed-size, so static storage suffices (one bridge per process). */
static srmsg_state_t rx_state;
static srmsg_arm_state_t rx_arm_state;
static srmsg_chain_t rx_chain;
static srmsg_plan_t rx_plan;
/* The latest accepted state as received, for the plan requests (valid while the bridge's
 * have_state is set). */
static srmsg_state_t rx_last_state;
/* The report of the chain just loaded: 8 actions of 5 arrays each, kept off the stack. */
static srmsg_chain_report_t tx_report;
/* A bridge given no binding tables knows no domain. */
static const sr_plan_registry_t no_bindings = {NULL, 0};

/* An lcm-gen decoder takes the buffer (its length is an int)... */
static bool decodable(const void *buf, const void *out, size_t len)
{
    return buf != NULL && out != NULL && len <= INT_MAX;
}

/* ... and its result n says it read the message whole: not truncated, nothing trailing. */
static bool decoded_whole(int n, size_t len)
{
    return n >= 0 && (size_t)n == len;
}

/* SR_E_NOT_FINITE for NaN/inf in any of v. */
static sr_status check_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return SR_E_NOT_FINITE;
    return SR_OK;
}

sr_status sr_bridge_decode_state(const void *buf, size_t len, sr_bridge_state_msg_t *out)
{
    if (!decodable(buf, out, len) ||
        !decoded_whole(srmsg_state_t_decode(buf, 0, (int)len, &rx_state), len))
        return SR_E_DECODE;
    const srmsg_state_t *m = &rx_state;
    if (m->domain != SRMSG_STATE_T_DOMAIN_SOCCER)
        return SR_E_DOMAIN;
    if (m->tick < 0)
        return SR_E_TICK;
    out->utime = m->utime;
    out->tick = m->tick;
    out->epoch = m->epoch;
    out->robot = m->robot;
    out->state = (sr_actions_state_t){
        .x = m->robot_x, .y = m->robot_y, .phi = m->robot_phi, .v = m->robot_v,
        .omega = m->robot_omega, .ball_x = m->ball_x, .ball_y = m->ball_y,
        .ball_held = m->ball_held != 0,
    };
    const double all[] = {m->robot_x, m->robot_y, m->robot_phi, m->robot_v, m->robot_omega,
                          m->wheel_speed[0], m->wheel_speed[1], m->ball_x, m->ball_y,
                          m->ball_vx, m->ball_vy};
    return check_finite(all, SR_ARRAY_LEN(all));
}

sr_status sr_bridge_decode_arm_state(const void *buf, size_t len, sr_bridge_arm_state_msg_t *out)
{
    if (!decodable(buf, out, len) ||
        !decoded_whole(srmsg_arm_state_t_decode(buf, 0, (int)len, &rx_arm_state), len))
        return SR_E_DECODE;
    const srmsg_arm_state_t *m = &rx_arm_state;
    if (m->tick < 0)
        return SR_E_TICK;
    out->utime = m->utime;
    out->tick = m->tick;
    out->epoch = m->epoch;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        out->joints.q[i] = m->q[i];
        out->joints.qdot[i] = m->qdot[i];
    }
    const double all[] = {m->q[0], m->q[1], m->qdot[0], m->qdot[1], m->torque[0],
                          m->torque[1], m->tool[0], m->tool[1], m->tool[2]};
    return check_finite(all, SR_ARRAY_LEN(all));
}

sr_status sr_bridge_decode_chain(const void *buf, size_t len, sr_bridge_chain_msg_t *out)
{
    if (!decodable(buf, out, len) ||
        !decoded_whole(srmsg_chain_t_decode(buf, 0, (int)len, &rx_chain), len))
        return SR_E_DECODE;
    const srmsg_chain_t *m = &rx_chain;
    out->seq = m->seq;
    out->epoch = m->epoch;
    out->mode = m->mode;
    sr_chain_t *c = &out->chain;
    sr_chain_reset(c);
    /* Counts are copied as sent, so validation reports them; only in-range entries are
     * read from the message. */
    c->n_actions = m->n_actions;
    const int32_t na = m->n_actions < 0 ? 0 : (m->n_actions > SR_MAX_ACTIONS ? SR_MAX_ACTIONS
                                                                            : m->n_actions);
    for (int32_t a = 0; a < na; ++a) {
        const srmsg_action_t *ma = &m->actions[a];
        sr_chain_action_t *ca = &c->actions[a];
        ca->type = ma->type;
        ca->n_params = ma->n_params;
        const int32_t np = ma->n_params < 0 ? 0
                         : (ma->n_params > SR_MAX_PARAMS_PER_ACTION ? SR_MAX_PARAMS_PER_ACTION
                                                                    : ma->n_params);
        for (int32_t i = 0; i < np; ++i)
            ca->params[i] = (sr_chain_param_t){.id = ma->param_id[i],
                                               .is_free = ma->is_free[i] != 0,
                                               .value = ma->value[i],
                                               .lo = ma->lo[i],
                                               .hi = ma->hi[i]};
    }
    const sr_status st = sr_chain_validate(c);
    if (st != SR_OK)
        return st;
    return sr_chain_fill(c, m->mode);
}

static int32_t in_array(int32_t n, int32_t cap)
{
    return n < 0 ? 0 : (n > cap ? cap : n);
}

sr_status sr_bridge_decode_plan(const void *buf, size_t len, sr_plan_t *out)
{
    if (!decodable(buf, out, len) ||
        !decoded_whole(srmsg_plan_t_decode(buf, 0, (int)len, &rx_plan), len))
        return SR_E_DECODE;
    const srmsg_plan_t *m = &rx_plan;
    memset(out, 0, sizeof *out);
    out->seq = m->seq;
    out->epoch = m->epoch;
    out->mode = m->mode;
    out->domain = m->domain;
    out->abi = m->abi;
    /* Counts as sent (sr_plan_instantiate checks them); entries up to the arrays' size. */
    out->n_symbols = m->n_symbols;
    for (int32_t i = 0; i < in_array(m->n_symbols, SR_PLAN_MAX_SYMBOLS); ++i) {
        out->symbols[i].kind = m->symbols[i].kind;
        for (int32_t c = 0; c < SR_PLAN_N_COORDS; ++c)
            out->symbols[i].coord[c] = m->symbols[i].coord[c];
    }
    out->n_steps = m->n_steps;
    for (int32_t k = 0; k < in_array(m->n_steps, SR_PLAN_MAX_STEPS); ++k) {
        out->steps[k].op = m->steps[k].op;
        out->steps[k].n_args = m->steps[k].n_args;
        for (int32_t j = 0; j < SR_PLAN_MAX_ARGS; ++j)
            out->steps[k].args[j] = m->steps[k].args[j];
    }
    out->n_links = m->n_links;
    for (int32_t l = 0; l < in_array(m->n_links, SR_PLAN_MAX_LINKS); ++l) {
        const srmsg_plan_link_t *ml = &m->links[l];
        sr_plan_link_t *ol = &out->links[l];
        ol->producer = ml->producer;
        ol->consumer = ml->consumer;
        ol->precondition = ml->precondition;
        ol->n_ranges = ml->n_ranges;
        for (int32_t j = 0; j < SR_PLAN_MAX_RANGES; ++j) {
            ol->param[j] = ml->param[j];
            ol->lo[j] = ml->lo[j];
            ol->hi[j] = ml->hi[j];
        }
    }
    return SR_OK;
}

/* ---- publishing ---------------------------------------------------------------------- */

static void publish(sr_bridge_t *b, const char *channel, int len)
{
    if (len < 0 || b->publish(b->publish_ctx, channel, b->tx, (size_t)len) != 0)
        b->n_publish_failed++;
}

/* A command (encoded in tx, len bytes) goes out; one that answers a state (not an
 * unsolicited stop) is kept, to be sent again if the plant resends that state. */
static void publish_answer(sr_bridge_t *b, int64_t tick, int32_t epoch, int len)
{
    sr_bridge_answer_t *a = &b->answer;
    if (tick != SRMSG_CMD_T_TICK_NONE && len > 0 && (size_t)len <= sizeof a->bytes) {
        memcpy(a->bytes, b->tx, (size_t)len);
        a->len = (size_t)len;
        a->tick = tick;
        a->epoch = epoch;
        a->valid = true;
    }
    publish(b, b->ch.cmd, len);
}

static void publish_cmd(sr_bridge_t *b, int64_t tick, int32_t epoch, const sr_actions_cmd_t *c,
                        int8_t flags)
{
    const srmsg_cmd_t m = {
        .utime = sr_clock_now_us(&b->clock), .tick = tick, .epoch = epoch,
        .v = c->v, .omega = c->omega, .flags = flags,
    };
    publish_answer(b, tick, epoch, srmsg_cmd_t_encode(b->tx, 0, (int)sizeof b->tx, &m));
}

static void publish_arm_cmd(sr_bridge_t *b, int64_t tick, int32_t epoch,
                            const sr_arm_exec_cmd_t *c, int8_t flags)
{
    const srmsg_arm_cmd_t m = {
        .utime = sr_clock_now_us(&b->clock), .tick = tick, .epoch = epoch,
        .torque = {c->torque[0], c->torque[1]}, .flags = flags,
    };
    publish_answer(b, tick, epoch, srmsg_arm_cmd_t_encode(b->tx, 0, (int)sizeof b->tx, &m));
}

/* The unsolicited stop of stale inputs: zero speed, or zero torque with FLAG_STOP (the
 * arm's servos then stop and hold it themselves, docs/protocol.md). */
static void publish_stop(sr_bridge_t *b)
{
    if (b->domain == SR_BRIDGE_ARM) {
        const sr_arm_exec_cmd_t zero = {{0.0, 0.0}};
        publish_arm_cmd(b, SRMSG_ARM_CMD_T_TICK_NONE, b->chain_epoch, &zero,
                        SRMSG_ARM_CMD_T_FLAG_STOP);
    } else {
        const sr_actions_cmd_t zero = {0.0, 0.0};
        publish_cmd(b, SRMSG_CMD_T_TICK_NONE, b->chain_epoch, &zero, SRMSG_CMD_T_FLAG_STOP);
    }
}

/* The executor of the bridge's domain: the current action, loading, dropping a chain. */
static int32_t action_index(const sr_bridge_t *b)
{
    return b->domain == SR_BRIDGE_ARM ? b->arm.index : b->exec.index;
}

static sr_status exec_load(sr_bridge_t *b, const sr_chain_t *c)
{
    return b->domain == SR_BRIDGE_ARM ? sr_arm_exec_load(&b->arm, c) : sr_exec_load(&b->exec, c);
}

static void exec_abort(sr_bridge_t *b)
{
    if (b->domain == SR_BRIDGE_ARM)
        sr_arm_exec_abort(&b->arm);
    else
        sr_exec_abort(&b->exec);
}

static void publish_status(sr_bridge_t *b, int64_t wall_us)
{
    const srmsg_runtime_status_t m = {
        .utime = sr_clock_now_us(&b->clock),
        .chain_seq = b->chain_seq,
        .epoch = b->chain_epoch,
        .state = b->state,
        .action_index = action_index(b),
        .last_tick = b->last_tick,
        .last_status = b->last_status,
        .robot = (int8_t)(b->domain == SR_BRIDGE_SOCCER ? b->cfg.soccer_robot : 0),
        .n_state = b->n_state,
        .n_chain = b->n_chain,
        .n_malformed = b->n_malformed,
        .n_stale = b->n_stale,
        .n_received = b->n_received,
        .n_cmd_resent = b->n_cmd_resent,
    };
    publish(b, b->ch.status, srmsg_runtime_status_t_encode(b->tx, 0, (int)sizeof b->tx, &m));
    b->wall_last_status_us = wall_us;
    b->n_malformed_reported = b->n_malformed;
}

static void set_state(sr_bridge_t *b, int8_t state, int64_t wall_us)
{
    if (b->state == state)
        return;
    b->state = state;
    publish_status(b, wall_us);
}

/* As set_state, but the status goes out also when the state stays: a new chain, or a new
 * refusal, is news in the same state. */
static void announce_state(sr_bridge_t *b, int8_t state, int64_t wall_us)
{
    b->state = state;
    publish_status(b, wall_us);
}

/* plan_request_t from b->request, with the latest state as received. */
static void publish_request(sr_bridge_t *b, int64_t wall_us)
{
    srmsg_plan_request_t m;
    memset(&m, 0, sizeof m);
    m.utime = sr_clock_now_us(&b->clock);
    m.epoch = b->request.epoch;
    m.plan_seq = b->request.plan_seq;
    m.status = b->request.status;
    m.step = b->request.step;
    m.link = b->request.link;
    if (b->have_state)
        m.state = rx_last_state;
    publish(b, b->ch.plan_request, srmsg_plan_request_t_encode(b->tx, 0, (int)sizeof b->tx, &m));
    b->n_plan_request++;
    b->wall_last_request_us = wall_us;
}

static void request_plan(sr_bridge_t *b, int32_t epoch, int32_t plan_seq, sr_status status,
                         int32_t step, int32_t link, int64_t wall_us)
{
    b->request = (sr_bridge_plan_request_t){
        .epoch = epoch, .plan_seq = plan_seq, .status = status, .step = step, .link = link};
    publish_request(b, wall_us);
}

/* The chain as loaded (validated and filled): per parameter its id, free flag and value,
 * and a free one's range intersected over its id (sr_chain_validate's `values`), so that no
 * reader recomputes them or instantiates a plan again (docs/protocol.md). */
static void publish_chain_report(sr_bridge_t *b, const sr_bridge_chain_msg_t *m, bool from_plan)
{
    const sr_chain_t *c = &m->chain;
    srmsg_chain_report_t *r = &tx_report;
    memset(r, 0, sizeof *r);
    r->utime = sr_clock_now_us(&b->clock);
    r->chain_seq = m->seq;
    r->epoch = m->epoch;
    r->mode = m->mode;
    r->status = SR_OK;
    r->from_plan = from_plan;
    r->n_actions = c->n_actions;
    for (int32_t a = 0; a < c->n_actions && a < SR_MAX_ACTIONS; ++a) {
        const sr_chain_action_t *ca = &c->actions[a];
        srmsg_action_t *ra = &r->actions[a];
        ra->type = ca->type;
        ra->n_params = ca->n_params;
        for (int32_t i = 0; i < ca->n_params && i < SR_MAX_PARAMS_PER_ACTION; ++i) {
            const sr_chain_value_t *v = &c->values[c->slot[a][i]];
            ra->param_id[i] = ca->params[i].id;
            ra->is_free[i] = v->is_free;
            ra->value[i] = v->value;
            ra->lo[i] = v->is_free ? v->lo : v->value;
            ra->hi[i] = v->is_free ? v->hi : v->value;
        }
    }
    publish(b, b->ch.chain_report, srmsg_chain_report_t_encode(b->tx, 0, (int)sizeof b->tx, r));
}

/* The refinement of a greedy or refined chain's action, just before its event. */
static void publish_refine(sr_bridge_t *b, const sr_exec_event_t *ev)
{
    const srmsg_refine_report_t m = {
        .utime = ev->start_us,
        .chain_seq = b->chain_seq,
        .epoch = b->chain_epoch,
        .action_index = ev->action_index,
        .mode = (int8_t)ev->refine_mode,
        .strategy = (int8_t)ev->refine_strategy,
        .status = ev->refine_status,
        .n_vars = ev->refine_n_vars,
        .evals = ev->refine_evals,
        .wall_us = ev->refine_wall_us,
        .deadline_hit = ev->refine_deadline_hit,
        .cost_start = ev->refine_cost_start,
        .cost = ev->refine_cost,
    };
    publish(b, b->ch.refine, srmsg_refine_report_t_encode(b->tx, 0, (int)sizeof b->tx, &m));
}

static void on_event(void *ctx, const sr_exec_event_t *ev)
{
    sr_bridge_t *b = ctx;
    if (ev->refine_mode != SR_CHAIN_MODE_DEFAULT)
        publish_refine(b, ev);
    srmsg_exec_event_t m = {
        .utime = ev->end_us,
        .chain_seq = b->chain_seq,
        .epoch = b->chain_epoch,
        .action_index = ev->action_index,
        .n_actions = ev->n_actions,
        .action_type = ev->action_type,
        .name = (char *)(uintptr_t)ev->name, /* encode only reads it */
        .n_params = ev->n_params,
        .predicted_duration = ev->predicted_duration,
        .executed_duration = ev->executed_duration,
        .start_tick = ev->start_tick,
        .end_tick = ev->end_tick,
        .status = ev->status,
    };
    for (int32_t i = 0; i < ev->n_params && i < SR_MAX_PARAMS_PER_ACTION; ++i) {
        m.param_id[i] = ev->param_id[i];
        m.is_free[i] = ev->is_free[i];
        m.param[i] = ev->param[i];
    }
    publish(b, b->ch.exec, srmsg_exec_event_t_encode(b->tx, 0, (int)sizeof b->tx, &m));
}

/* ---- protocol ------------------------------------------------------------------------ */

static sr_status channel_name(char *dst, const char *base, const char *suffix)
{
    const int n = snprintf(dst, SR_BRIDGE_CHANNEL_MAX, "%s%s", base, suffix);
    return n < 0 || n >= SR_BRIDGE_CHANNEL_MAX ? SR_E_CAPACITY : SR_OK;
}

sr_status sr_bridge_init(sr_bridge_t *b, const char *suffix, sr_bridge_publish_fn publish_fn,
                         void *publish_ctx, const sr_log_t *log, int64_t wall_us)
{
    return sr_bridge_init_domain(b, SR_BRIDGE_SOCCER, suffix, publish_fn, publish_ctx, log,
                                 wall_us);
}

sr_status sr_bridge_init_domain(sr_bridge_t *b, int32_t domain, const char *suffix,
                                sr_bridge_publish_fn publish_fn, void *publish_ctx,
                                const sr_log_t *log, int64_t wall_us)
{
    if (b == NULL || publish_fn == NULL || (domain != SR_BRIDGE_SOCCER && domain != SR_BRIDGE_ARM))
        return SR_E_ARG;
    /* The domain's channels: SR_STATE<S> for soccer, SR_STATE_ARM<S> for the arm, ... */
    char sfx[SR_BRIDGE_CHANNEL_MAX];
    const int ns = snprintf(sfx, sizeof sfx, "%s%s", domain == SR_BRIDGE_ARM ? "_ARM" : "",
                            suffix != NULL ? suffix : "");
    if (ns < 0 || ns >= (int)sizeof sfx)
        return SR_E_CAPACITY;
    sr_status st = SR_OK;
    if (st == SR_OK)
        st = channel_name(b->ch.state, "SR_STATE", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.cmd, "SR_CMD", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.chain, "SR_CHAIN", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.exec, "SR_EXEC", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.status, "SR_RT_STATUS", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.refine, "SR_REFINE", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.plan, "SR_PLAN", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.plan_request, "SR_PLAN_REQUEST", sfx);
    if (st == SR_OK)
        st = channel_name(b->ch.chain_report, "SR_CHAIN_REPORT", sfx);
    if (st != SR_OK)
        return st;
    b->domain = domain;
    b->publish = publish_fn;
    b->publish_ctx = publish_ctx;
    b->log = log != NULL ? *log : (sr_log_t){NULL, NULL};
    if ((st = sr_config_default(&b->cfg)) != SR_OK)
        return st;
    if ((st = sr_clock_init_manual(&b->clock, &b->plant_time, 0)) != SR_OK)
        return st;
    if ((st = sr_exec_init(&b->exec, &b->cfg, &b->clock, on_event, b, &b->log)) != SR_OK)
        return st;
    sr_arm_exec_config_t arm_cfg;
    if ((st = sr_arm_exec_config_default(&arm_cfg)) != SR_OK ||
        (st = sr_arm_exec_init(&b->arm, &arm_cfg, &b->clock, on_event, b, &b->log)) != SR_OK)
        return st;
    b->hold_epoch = -1;
    b->state = SRMSG_RUNTIME_STATUS_T_STATE_IDLE;
    b->chain_seq = -1;
    b->chain_epoch = -1;
    b->last_tick = -1;
    b->last_status = SR_OK;
    b->n_state = b->n_chain = b->n_malformed = b->n_stale = b->n_publish_failed = 0;
    b->n_received = 0;
    b->n_state_other_epoch = b->n_state_time_back = 0;
    b->have_clock = false;
    b->clock_epoch = -1;
    b->clock_utime = 0;
    b->last_state_taken = false;
    b->answer = (sr_bridge_answer_t){.valid = false, .epoch = -1, .tick = -1, .len = 0};
    b->n_cmd_resent = 0;
    b->wall_last_state_us = wall_us;
    b->wall_last_stop_us = wall_us;
    b->await_plan = false;
    b->chain_from_plan = false;
    b->plan_pending = false;
    b->bindings = &no_bindings;
    b->plan_err = (sr_plan_error_t){0, -1};
    b->have_state = false;
    b->last_state_running = false;
    b->request = (sr_bridge_plan_request_t){
        .epoch = -1, .plan_seq = -1, .status = SR_IDLE, .step = 0, .link = -1};
    b->n_plan = b->n_plan_rejected = b->n_plan_duplicate = b->n_plan_request = 0;
    b->wall_last_request_us = wall_us - SR_BRIDGE_PLAN_REQUEST_US;
    /* The first status goes out at the first sr_bridge_poll, after the application has
     * subscribed: LCM opens its receive socket on the first subscription, and a peer that
     * sees the status may send at once. */
    b->wall_last_status_us = wall_us - 1000000;
    return SR_OK;
}

sr_status sr_bridge_set_bindings(sr_bridge_t *b, const sr_plan_registry_t *bindings)
{
    if (b == NULL)
        return SR_E_ARG;
    b->bindings = bindings != NULL ? bindings : &no_bindings;
    return SR_OK;
}

sr_status sr_bridge_set_await_plan(sr_bridge_t *b, bool on)
{
    if (b == NULL)
        return SR_E_ARG;
    if (on && b->domain != SR_BRIDGE_SOCCER)
        return SR_E_CONFIG;
    b->await_plan = on;
    return SR_OK;
}

sr_status sr_bridge_set_robot(sr_bridge_t *b, int32_t robot)
{
    if (b == NULL)
        return SR_E_ARG;
    if (b->domain != SR_BRIDGE_SOCCER || b->state != SRMSG_RUNTIME_STATUS_T_STATE_IDLE)
        return SR_E_CONFIG;
    sr_config_t cfg;
    sr_status st = sr_config_for_robot(&cfg, robot);
    if (st != SR_OK)
        return st;
    b->cfg = cfg;
    return sr_exec_init(&b->exec, &b->cfg, &b->clock, on_event, b, &b->log);
}

sr_status sr_bridge_set_models(sr_bridge_t *b, const sr_model_registry_t *models,
                               const sr_refine_opts_t *opts, const sr_clock_t *wall)
{
    if (b == NULL)
        return SR_E_ARG;
    return b->domain == SR_BRIDGE_ARM ? sr_arm_exec_set_models(&b->arm, models, opts, wall)
                                      : sr_exec_set_models(&b->exec, models, opts, wall);
}

/* A chain for states of this epoch: loaded (or a plan waiting for the epoch's first
 * state), running or done. IDLE and FAILED have none. */
static bool has_chain_for(const sr_bridge_t *b, int32_t epoch)
{
    if (epoch != b->chain_epoch)
        return false;
    return b->state == SRMSG_RUNTIME_STATUS_T_STATE_READY
        || b->state == SRMSG_RUNTIME_STATUS_T_STATE_RUNNING
        || b->state == SRMSG_RUNTIME_STATUS_T_STATE_STALE
        || b->state == SRMSG_RUNTIME_STATUS_T_STATE_DONE;
}

/* A message that does not decode (st): counted in n_malformed, logged, dropped. */
static sr_status dropped(sr_bridge_t *b, sr_status st, const char *what)
{
    b->n_malformed++;
    sr_log_write(&b->log, SR_LOG_WARN, what);
    return st;
}

/* Whether a chain runs (RUNNING, or STALE waiting for its states). */
static bool chain_running(const sr_bridge_t *b)
{
    return b->state == SRMSG_RUNTIME_STATUS_T_STATE_RUNNING
        || b->state == SRMSG_RUNTIME_STATUS_T_STATE_STALE;
}

/* The epoch, checked first: while a chain runs, a state of another epoch is not taken (it
 * feeds neither the stale-input watchdog nor the clock, and does not end STALE); it is only
 * answered with zero speed (docs/protocol.md). */
static bool of_other_epoch(const sr_bridge_t *b, int32_t epoch)
{
    return chain_running(b) && epoch != b->chain_epoch;
}

/* Plant time is monotonic within an epoch: a state older than the last one taken of its
 * epoch would rewind the clock. */
static bool time_went_back(const sr_bridge_t *b, int32_t epoch, int64_t utime)
{
    return b->have_clock && epoch == b->clock_epoch && utime < b->clock_utime;
}

/* An accepted state of `epoch` and `tick` at plant time utime: counted, the watchdog, and
 * the core's clock (restarted by the first state of another epoch: a new episode). */
static void take_state(sr_bridge_t *b, int32_t epoch, int64_t utime, int64_t tick,
                       int64_t wall_us)
{
    b->n_state++;
    b->last_tick = tick;
    b->wall_last_state_us = wall_us;
    if (!b->have_clock || epoch != b->clock_epoch ||
        sr_clock_manual_set(&b->plant_time, utime) != SR_OK)
        b->plant_time.now_us = utime;
    b->have_clock = true;
    b->clock_epoch = epoch;
    b->clock_utime = utime;
}

/* The checks of a decoded state before anything of it is taken: SR_OK to take it,
 * SR_DONE for a state of another epoch while a chain runs (answered, not taken), else
 * the state is dropped (counted in n_malformed). */
static sr_status screen_state(sr_bridge_t *b, int32_t epoch, int64_t utime)
{
    if (of_other_epoch(b, epoch)) {
        b->n_state_other_epoch++;
        return SR_DONE;
    }
    if (time_went_back(b, epoch, utime)) {
        b->n_state_time_back++;
        return SR_E_TIME_BACK;
    }
    return SR_OK;
}

/* The plant sent the state of (epoch, tick) again: the answer was lost on its way. */
static bool resent_state(const sr_bridge_t *b, int32_t epoch, int64_t tick)
{
    return b->answer.valid && epoch == b->answer.epoch && tick == b->answer.tick;
}

/* The kept answer again. The state is fresh input (the plant is there and waits), so it
 * feeds the stale-input watchdog and ends STALE, but the chain does not step twice. */
static void answer_again(sr_bridge_t *b, int32_t epoch, int64_t wall_us)
{
    b->n_cmd_resent++;
    if (b->publish(b->publish_ctx, b->ch.cmd, b->answer.bytes, b->answer.len) != 0)
        b->n_publish_failed++;
    if (epoch == b->chain_epoch) {
        b->wall_last_state_us = wall_us;
        if (b->state == SRMSG_RUNTIME_STATUS_T_STATE_STALE)
            set_state(b, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING, wall_us);
    }
}

/* Whether the chain answers an accepted state of `epoch`: states come again (STALE ends),
 * and a chain loaded for its epoch starts on the first (READY -> RUNNING). */
static bool chain_runs_on(sr_bridge_t *b, int32_t epoch, int64_t wall_us)
{
    const bool ours = epoch == b->chain_epoch;
    if (b->state == SRMSG_RUNTIME_STATUS_T_STATE_STALE && ours)
        set_state(b, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING, wall_us);
    if (b->state == SRMSG_RUNTIME_STATUS_T_STATE_READY && ours)
        set_state(b, SRMSG_RUNTIME_STATUS_T_STATE_RUNNING, wall_us);
    return b->state == SRMSG_RUNTIME_STATUS_T_STATE_RUNNING && ours;
}

/* The executor's step returned es: DONE at the end of the chain, FAILED on a failure
 * (last_status says which); running otherwise. */
static void chain_stepped(sr_bridge_t *b, sr_status es, int64_t wall_us)
{
    if (es == SR_DONE) {
        b->last_status = SR_OK;
        set_state(b, SRMSG_RUNTIME_STATUS_T_STATE_DONE, wall_us);
    } else if (SR_FAILED(es)) {
        b->last_status = es;
        set_state(b, SRMSG_RUNTIME_STATUS_T_STATE_FAILED, wall_us);
    }
}

/* A chain or plan that decoded but is refused (st): counted in n_malformed, whatever ran
 * stops, IDLE (the planner wanted something else). */
static void refuse(sr_bridge_t *b, sr_status st, int64_t wall_us)
{
    b->n_malformed++;
    b->last_status = st;
    exec_abort(b);
    b->chain_seq = -1;
    b->chain_epoch = -1;
    b->answer.valid = false; /* a resend must not get a command of the chain that stopped */
    sr_log_write(&b->log, SR_LOG_WARN, sr_status_str(st));
    announce_state(b, SRMSG_RUNTIME_STATUS_T_STATE_IDLE, wall_us);
}

/* A chain (seq, epoch) loaded, or a plan waiting for that epoch's first state: READY. */
static void ready(sr_bridge_t *b, int32_t seq, int32_t epoch, int64_t wall_us)
{
    b->chain_seq = seq;
    b->chain_epoch = epoch;
    b->last_status = SR_OK;
    b->answer.valid = false; /* nor one of the chain this one replaces */
    announce_state(b, SRMSG_RUNTIME_STATUS_T_STATE_READY, wall_us);
}

/* The one command for an accepted state: from the chain when one runs on its epoch, else
 * zero (flagged FLAG_STOP in await-plan mode, with a plan request on the first such state
 * of an epoch). */
static void answer_state(sr_bridge_t *b, const sr_bridge_state_msg_t *m, int64_t wall_us)
{
    const bool runs = chain_runs_on(b, m->epoch, wall_us);
    sr_actions_cmd_t cmd = {0.0, 0.0};
    bool failed = false;
    b->last_state_running = false;
    if (runs) {
        const sr_status es = sr_exec_step(&b->exec, &m->state, m->tick, &cmd);
        chain_stepped(b, es, wall_us);
        failed = SR_FAILED(es);
        b->last_state_running = es != SR_DONE && !failed;
    }
    const bool stop = b->await_plan && !has_chain_for(b, m->epoch);
    publish_cmd(b, m->tick, m->epoch, &cmd, stop ? SRMSG_CMD_T_FLAG_STOP : 0);
    if (failed && (b->chain_from_plan || b->await_plan))
        /* A chain made from a plan failed: ask for a new one, naming the action. */
        request_plan(b, m->epoch, b->chain_from_plan ? b->chain_seq : -1, b->last_status,
                     b->exec.index + 1, -1, wall_us);
    else if (stop && b->request.epoch != m->epoch)
        request_plan(b, m->epoch, -1, SR_IDLE, 0, -1, wall_us); /* a new episode */
}

/* Instantiates and fills the chain of plan p from the measured state s (in rx_chain). */
static sr_status make_chain(sr_bridge_t *b, const sr_plan_t *p, const sr_actions_state_t *s)
{
    sr_status st = sr_plan_instantiate(b->bindings, p, s, &b->rx_chain.chain, &b->plan_err);
    if (st == SR_OK) {
        st = sr_chain_fill(&b->rx_chain.chain, p->mode);
        b->plan_err = (sr_plan_error_t){0, -1};
    }
    b->rx_chain.seq = p->seq;
    b->rx_chain.epoch = p->epoch;
    b->rx_chain.mode = p->mode;
    return st;
}

/* A plan that does not instantiate: like an invalid chain, counted, whatever ran stops,
 * IDLE; and a plan request at once saying why. */
static void reject_plan(sr_bridge_t *b, const sr_plan_t *p, sr_status st, int64_t wall_us)
{
    const int32_t epoch = p->epoch, seq = p->seq; /* p may be b->pending */
    b->n_plan_rejected++;
    b->chain_from_plan = false;
    b->plan_pending = false;
    b->last_state_running = false;
    refuse(b, st, wall_us);
    request_plan(b, epoch, seq, st, b->plan_err.step, b->plan_err.link, wall_us);
}

/* Plan p's chain from state s, loaded: READY (the caller starts it). */
static sr_status load_plan(sr_bridge_t *b, const sr_plan_t *p, const sr_actions_state_t *s,
                           int64_t wall_us)
{
    sr_status st = make_chain(b, p, s);
    if (st == SR_OK)
        st = sr_exec_load(&b->exec, &b->rx_chain.chain);
    if (st != SR_OK) {
        reject_plan(b, p, st, wall_us);
        return st;
    }
    b->n_plan++;
    b->n_chain++;
    b->chain_from_plan = true;
    b->plan_pending = false;
    publish_chain_report(b, &b->rx_chain, true);
    ready(b, p->seq, p->epoch, wall_us);
    return SR_OK;
}

static sr_status handle_state(sr_bridge_t *b, const void *buf, size_t len, int64_t wall_us)
{
    sr_bridge_state_msg_t m;
    const sr_status st = sr_bridge_decode_state(buf, len, &m);
    if (st != SR_OK)
        return dropped(b, st, "bridge: state dropped (malformed, not finite, another "
                              "domain or a negative tick)");
    if (m.robot != b->cfg.soccer_robot) {
        b->last_status = SR_E_ROBOT; /* a setup fault, not noise: the status says so */
        return dropped(b, SR_E_ROBOT, "bridge: state dropped (of another robot than the "
                                      "runtime's: its limits and models do not hold)");
    }
    if (resent_state(b, m.epoch, m.tick)) {
        answer_again(b, m.epoch, wall_us);
        return SR_OK;
    }
    const sr_status sc = screen_state(b, m.epoch, m.utime);
    if (SR_FAILED(sc))
        return dropped(b, sc, "bridge: state dropped (utime older than its epoch's last)");
    /* The latest state as received, for plans and their requests (of any epoch). */
    b->last_state = m;
    b->have_state = true;
    b->last_state_taken = sc == SR_OK;
    rx_last_state = rx_state;
    if (sc == SR_DONE) {
        /* Zero: the running chain is of another epoch. Its answer is not kept: the kept one
         * is for the running chain's resends. */
        const sr_bridge_answer_t kept = b->answer;
        answer_state(b, &m, wall_us);
        b->answer = kept;
        return SR_OK;
    }
    take_state(b, m.epoch, m.utime, m.tick, wall_us);

    /* A plan that came before any state of its epoch is made from this one. */
    if (b->plan_pending && m.epoch == b->pending.epoch)
        load_plan(b, &b->pending, &m.state, wall_us);
    answer_state(b, &m, wall_us);
    return SR_OK;
}

/* The arm's answer to an accepted state: from the chain when one runs on its epoch, else
 * the hold (anchored anew in each episode: the arm was reset elsewhere). */
static void answer_arm_state(sr_bridge_t *b, const sr_bridge_arm_state_msg_t *m, int64_t wall_us)
{
    const bool runs = chain_runs_on(b, m->epoch, wall_us);
    sr_arm_exec_cmd_t cmd = {{0.0, 0.0}};
    if (runs) {
        const sr_status es = sr_arm_exec_step(&b->arm, &m->joints, m->tick, &cmd);
        b->hold_epoch = m->epoch; /* after the chain its hold goes on in this episode */
        chain_stepped(b, es, wall_us);
    } else {
        if (m->epoch != b->hold_epoch) {
            sr_arm_exec_hold_reset(&b->arm);
            b->hold_epoch = m->epoch;
        }
        sr_arm_exec_hold(&b->arm, &m->joints, &cmd);
    }
    publish_arm_cmd(b, m->tick, m->epoch, &cmd, 0);
}

static sr_status handle_arm_state(sr_bridge_t *b, const void *buf, size_t len, int64_t wall_us)
{
    sr_bridge_arm_state_msg_t m;
    const sr_status st = sr_bridge_decode_arm_state(buf, len, &m);
    if (st != SR_OK)
        return dropped(b, st, "bridge: arm state dropped (malformed, not finite or a "
                              "negative tick)");
    if (resent_state(b, m.epoch, m.tick)) {
        answer_again(b, m.epoch, wall_us);
        return SR_OK;
    }
    const sr_status sc = screen_state(b, m.epoch, m.utime);
    if (SR_FAILED(sc))
        return dropped(b, sc, "bridge: arm state dropped (utime older than its epoch's last)");
    if (sc == SR_OK) {
        take_state(b, m.epoch, m.utime, m.tick, wall_us);
        answer_arm_state(b, &m, wall_us);
    } else {
        const sr_bridge_answer_t kept = b->answer; /* as for soccer: not kept */
        answer_arm_state(b, &m, wall_us);
        b->answer = kept;
    }
    return SR_OK;
}

static sr_status handle_chain(sr_bridge_t *b, const void *buf, size_t len, int64_t wall_us)
{
    sr_status st = sr_bridge_decode_chain(buf, len, &b->rx_chain);
    if (st == SR_E_DECODE)
        return dropped(b, st, "bridge: chain dropped (does not decode)");
    /* A valid, filled chain loads unless an action is of the other domain: the executor
     * refuses it (SR_E_ACTION_TYPE) and keeps what it had, which refuse() stops. */
    if (st == SR_OK)
        st = exec_load(b, &b->rx_chain.chain);
    b->plan_pending = false;
    b->chain_from_plan = false;
    if (st != SR_OK) {
        refuse(b, st, wall_us);
        return st;
    }
    b->n_chain++;
    publish_chain_report(b, &b->rx_chain, false);
    ready(b, b->rx_chain.seq, b->rx_chain.epoch, wall_us);
    return SR_OK;
}

/* A plan (docs/protocol.md): made into a chain from the latest state of its epoch and
 * started on that state at once; before any state of its epoch it is checked now and made
 * when that state comes. */
static sr_status handle_plan(sr_bridge_t *b, const void *buf, size_t len, int64_t wall_us)
{
    const sr_status ds = sr_bridge_decode_plan(buf, len, &b->rx_plan);
    if (ds != SR_OK)
        return dropped(b, ds, "bridge: plan dropped (does not decode)");
    const sr_plan_t *p = &b->rx_plan;
    /* The planner node answers a repeated request with the plan it sent already: that
     * plan again must not restart the chain made from it. */
    if (b->chain_from_plan && p->seq == b->chain_seq && p->epoch == b->chain_epoch &&
        has_chain_for(b, p->epoch)) {
        b->n_plan_duplicate++;
        return SR_OK;
    }
    if (b->have_state && b->last_state.epoch == p->epoch) {
        const bool answered = b->last_state_running;
        const sr_status st = load_plan(b, p, &b->last_state.state, wall_us);
        /* A state that came while a chain of another epoch ran was not taken: the new
         * chain runs on it, so it is taken now (its clock, the watchdog). */
        if (st == SR_OK && !b->last_state_taken) {
            take_state(b, b->last_state.epoch, b->last_state.utime, b->last_state.tick,
                       wall_us);
            b->last_state_taken = true;
        }
        /* The latest state got a stop (or zero) while the plan was made: answer it again
         * from the new chain, so a lock-stepped plant moves on. A state a running chain
         * answered already is not answered twice: the new chain starts on the next. */
        if (st == SR_OK && !answered)
            answer_state(b, &b->last_state, wall_us);
        return st;
    }
    /* No state of its epoch yet: check all but the measured start now, from a neutral
     * state, so a bad plan is refused at once; make it when the epoch's first state
     * comes. */
    const sr_actions_state_t neutral = {0};
    const sr_status st = make_chain(b, p, &neutral);
    if (st != SR_OK) {
        reject_plan(b, p, st, wall_us);
        return st;
    }
    sr_exec_abort(&b->exec);
    b->pending = *p;
    b->plan_pending = true;
    b->chain_from_plan = true;
    ready(b, p->seq, p->epoch, wall_us);
    return SR_OK;
}

sr_status sr_bridge_handle(sr_bridge_t *b, const char *channel, const void *buf, size_t len,
                           int64_t wall_us)
{
    if (b == NULL || channel == NULL)
        return SR_E_ARG;
    b->n_received++;
    const bool arm = b->domain == SR_BRIDGE_ARM;
    if (strcmp(channel, b->ch.state) == 0)
        return arm ? handle_arm_state(b, buf, len, wall_us) : handle_state(b, buf, len, wall_us);
    if (strcmp(channel, b->ch.chain) == 0)
        return handle_chain(b, buf, len, wall_us);
    if (!arm && strcmp(channel, b->ch.plan) == 0)
        return handle_plan(b, buf, len, wall_us);
    return SR_OK;
}

sr_status sr_bridge_shutdown(sr_bridge_t *b)
{
    if (b == NULL)
        return SR_E_ARG;
    exec_abort(b);
    publish_stop(b);
    return b->n_publish_failed == 0 ? SR_OK : SR_E_IO;
}

sr_status sr_bridge_poll(sr_bridge_t *b, int64_t wall_us)
{
    if (b == NULL)
        return SR_E_ARG;
    const int64_t period = SR_CONTROL_PERIOD_US;
    const bool running = chain_running(b);
    if (running && wall_us - b->wall_last_state_us >= SR_STALE_US) {
        if (b->state == SRMSG_RUNTIME_STATUS_T_STATE_RUNNING) {
            b->n_stale++;
            set_state(b, SRMSG_RUNTIME_STATUS_T_STATE_STALE, wall_us);
            b->wall_last_stop_us = wall_us - period; /* stop now */
            sr_log_write(&b->log, SR_LOG_WARN, "bridge: state stale, stopping");
        }
        if (wall_us - b->wall_last_stop_us >= period) {
            publish_stop(b);
            b->wall_last_stop_us = wall_us;
        }
    }
    /* Await-plan mode: ask again every SR_BRIDGE_PLAN_REQUEST_US while the latest state's
     * epoch has no chain (a lock-stepped plant holds its tick meanwhile, so this is the
     * only repeat the planner gets). */
    if (b->await_plan && b->have_state && !has_chain_for(b, b->last_state.epoch) &&
        wall_us - b->wall_last_request_us >= SR_BRIDGE_PLAN_REQUEST_US) {
        if (b->request.epoch != b->last_state.epoch)
            b->request = (sr_bridge_plan_request_t){.epoch = b->last_state.epoch,
                                                    .plan_seq = -1, .status = SR_IDLE,
                                                    .step = 0, .link = -1};
        publish_request(b, wall_us);
    }
    /* 1 Hz, and sooner when messages were dropped (at most once a period, so a flood of
     * garbage is not echoed back as a flood of statuses). */
    const int64_t since = wall_us - b->wall_last_status_us;
    if (since >= 1000000 || (b->n_malformed != b->n_malformed_reported && since >= period))
        publish_status(b, wall_us);
    return SR_OK;
}
