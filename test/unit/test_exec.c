/* Executor: approachBall -> dribbleBall in closed loop without stopping at the switch, one
 * event per action with the executed parameters, deterministic, and the clock-driven time
 * limit. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "exec_test.h"
#include "plant.h"
#include "sr/sr.h"

#define PI EXEC_TEST_PI
#define MAX_TICKS 3000

typedef struct {
    events_t events;
    int n_ticks;
    sr_status status;
    double v[MAX_TICKS];  /* plant speed per tick */
    double cmd_v[MAX_TICKS];
    double x[MAX_TICKS];
} episode_t;

/* Robot at (0, 0) heading 0, ball at (2, 1), dribble the ball to (4, 3). */
static void soccer_chain(sr_chain_t *c)
{
    sr_chain_reset(c);
    const sr_chain_action_t a = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(11, 2),
                   bound(12, 1), range(13, -PI, PI), range(14, 0, 2)}};
    const sr_chain_action_t d = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, 2), bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3),
                   bound(21, 4), bound(22, 3), bound(23, PI / 2), bound(24, 0)}};
    sr_chain_add(c, &a);
    sr_chain_add(c, &d);
    assert_int_equal(sr_chain_validate(c), SR_OK);
    assert_int_equal(sr_chain_fill(c, SR_CHAIN_MODE_DEFAULT), SR_OK);
}

static void run_episode(const sr_chain_t *chain, const sr_config_t *cfg, episode_t *out)
{
    static sr_exec_t exec;
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 1000000);
    memset(out, 0, sizeof *out);
    assert_int_equal(sr_exec_init(&exec, cfg, &clock, record, &out->events, NULL), SR_OK);
    assert_int_equal(sr_exec_load(&exec, chain), SR_OK);
    plant_t p;
    plant_init(&p, 0, 0, 0, 0, 2, 1);
    out->status = SR_OK;
    for (int k = 0; k < MAX_TICKS; ++k) {
        sr_clock_manual_set(&manual, 1000000 + (int64_t)k * SR_CONTROL_PERIOD_US);
        sr_actions_state_t s;
        plant_state(&p, &s);
        sr_actions_cmd_t cmd;
        out->status = sr_exec_step(&exec, &s, k, &cmd);
        out->v[k] = p.v;
        out->cmd_v[k] = cmd.v;
        out->x[k] = p.x;
        out->n_ticks = k + 1;
        if (out->status != SR_OK) {
            assert_true(cmd.v == 0.0 && cmd.omega == 0.0);
            break;
        }
        plant_step(&p, &cmd, cfg->dt);
    }
}

static void test_chain_runs_seamlessly(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static episode_t ep;
    sr_config_t cfg;
    sr_config_default(&cfg);
    soccer_chain(&chain);
    run_episode(&chain, &cfg, &ep);
    assert_int_equal(ep.status, SR_DONE);
    assert_int_equal(ep.events.n, 2);
    const sr_exec_event_t *e0 = &ep.events.ev[0], *e1 = &ep.events.ev[1];
    assert_int_equal(e0->action_index, 0);
    assert_int_equal(e1->action_index, 1);
    assert_string_equal(e0->name, "approachBall");
    assert_string_equal(e1->name, "dribbleBall");
    assert_int_equal(e0->status, SR_OK);
    assert_int_equal(e1->status, SR_OK);
    /* The dribble starts on the tick the approach ends. */
    assert_int_equal(e1->start_tick, e0->end_tick);
    assert_true(e0->start_tick == 0 && e1->end_tick == ep.n_ticks - 1);
    assert_true(fabs(e0->executed_duration - (double)(e0->end_tick - e0->start_tick) * 0.01) < 1e-12);
    assert_true(e0->predicted_duration < 0.0);
    /* No stop at the switch: moving at about vtrag = 0.3 (the dribble's top), and the
     * command of that very tick already comes from the dribble and keeps moving. */
    const int64_t k = e0->end_tick;
    assert_true(fabs(e0->param[SR_ACTIONS_P_VTRAG] - 0.3) < 1e-12);
    assert_true(ep.v[k] > 0.15);
    assert_true(ep.cmd_v[k] > 0.15);
    /* Start parameters are the measured ones: the dribble's start speed is the plant's. */
    assert_true(fabs(e1->param[SR_ACTIONS_P_VTRA] - ep.v[k]) < 1e-12);
    assert_true(e0->is_free[SR_ACTIONS_P_PHIG] && !e0->is_free[SR_ACTIONS_P_XG]);
    assert_int_equal(e0->param_id[SR_ACTIONS_P_PHIG], 13);
    /* Default fill: arrive heading from the ball (2,1) to the goal (4,3). */
    assert_true(fabs(e0->param[SR_ACTIONS_P_PHIG] - PI / 4) < 1e-12);
    /* A typical approach + dribble over a few metres. */
    const double total = (double)(e1->end_tick - e0->start_tick) * 0.01;
    assert_true(total > 3.0 && total < 15.0);
}

static void test_deterministic(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static episode_t a, b;
    sr_config_t cfg;
    sr_config_default(&cfg);
    soccer_chain(&chain);
    run_episode(&chain, &cfg, &a);
    run_episode(&chain, &cfg, &b);
    assert_int_equal(a.n_ticks, b.n_ticks);
    assert_memory_equal(a.x, b.x, sizeof a.x);
    assert_memory_equal(a.cmd_v, b.cmd_v, sizeof a.cmd_v);
    assert_int_equal(a.events.n, b.events.n);
    for (int i = 0; i < a.events.n; ++i) {
        assert_memory_equal(a.events.ev[i].param, b.events.ev[i].param, sizeof a.events.ev[i].param);
        assert_true(a.events.ev[i].end_tick == b.events.ev[i].end_tick);
    }
}

static void goto_chain(sr_chain_t *c, double xg)
{
    sr_chain_reset(c);
    const sr_chain_action_t g = {
        .type = SR_ACTIONS_GOTO_POSE, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(5, xg),
                   bound(6, 0), bound(7, 0), bound(8, 0)}};
    sr_chain_add(c, &g);
    sr_chain_validate(c);
    sr_chain_fill(c, SR_CHAIN_MODE_DEFAULT);
}

/* The time limit reads the injected clock, not the tick count. */
static void test_time_limit(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static sr_exec_t exec;
    static events_t evs;
    sr_config_t cfg;
    sr_config_default(&cfg);
    cfg.action_time_limit = 2.0;
    goto_chain(&chain, 50.0); /* cannot be reached in 2 s */
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 0);
    memset(&evs, 0, sizeof evs);
    assert_int_equal(sr_exec_init(&exec, &cfg, &clock, record, &evs, NULL), SR_OK);
    assert_int_equal(sr_exec_load(&exec, &chain), SR_OK);
    const sr_actions_state_t s = {0};
    sr_actions_cmd_t cmd;
    /* The clock jumps 0.9 s per tick: the limit is passed at the fourth tick (2.7 s). */
    for (int k = 0; k < 3; ++k) {
        sr_clock_manual_set(&manual, (int64_t)k * 900000);
        assert_int_equal(sr_exec_step(&exec, &s, k, &cmd), SR_OK);
    }
    sr_clock_manual_set(&manual, 3 * 900000);
    assert_int_equal(sr_exec_step(&exec, &s, 3, &cmd), SR_E_TIMEOUT);
    assert_true(cmd.v == 0.0 && cmd.omega == 0.0);
    assert_int_equal(sr_exec_get_state(&exec), SR_EXEC_FAILED);
    assert_int_equal(evs.n, 1);
    assert_int_equal(evs.ev[0].status, SR_E_TIMEOUT);
    assert_true(evs.ev[0].end_tick == 3);
    /* Failed stays failed, commanding zero. */
    assert_int_equal(sr_exec_step(&exec, &s, 4, &cmd), SR_E_TIMEOUT);
    assert_int_equal(evs.n, 1);
}

static void test_lifecycle(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static sr_exec_t exec;
    sr_config_t cfg;
    sr_config_default(&cfg);
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 0);
    sr_actions_state_t s = {0};
    sr_actions_cmd_t cmd = {1, 1};

    memset(&exec, 0, sizeof exec);
    assert_int_equal(sr_exec_step(&exec, &s, 0, &cmd), SR_E_LIFECYCLE);
    assert_true(cmd.v == 0.0);
    cfg.dt = -1;
    assert_int_equal(sr_exec_init(&exec, &cfg, &clock, NULL, NULL, NULL), SR_E_CONFIG);
    sr_config_default(&cfg);
    assert_int_equal(sr_exec_init(&exec, &cfg, &clock, NULL, NULL, NULL), SR_OK);
    assert_int_equal(sr_exec_step(&exec, &s, 0, &cmd), SR_IDLE);

    goto_chain(&chain, 3.0);
    chain.filled = false;
    assert_int_equal(sr_exec_load(&exec, &chain), SR_E_LIFECYCLE);
    goto_chain(&chain, 3.0);
    assert_int_equal(sr_exec_load(&exec, &chain), SR_OK);
    s.x = NAN;
    assert_int_equal(sr_exec_step(&exec, &s, 0, &cmd), SR_E_NOT_FINITE);
    assert_true(cmd.v == 0.0 && cmd.omega == 0.0);
    s.x = 0.0;
    assert_int_equal(sr_exec_step(&exec, &s, 1, &cmd), SR_OK);
    assert_true(cmd.v > 0.0);
    assert_int_equal(sr_exec_abort(&exec), SR_OK);
    assert_int_equal(sr_exec_step(&exec, &s, 2, &cmd), SR_IDLE);
}

/* An action whose post-condition already holds ends on its first tick (duration 0), and the
 * next one starts on that tick too. */
static void test_already_there(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static sr_exec_t exec;
    static events_t evs;
    sr_config_t cfg;
    sr_config_default(&cfg);
    sr_chain_reset(&chain);
    const sr_chain_action_t here = {
        .type = SR_ACTIONS_GOTO_POSE, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(5, 0), bound(6, 0),
                   bound(7, 0), bound(8, 0)}};
    sr_chain_add(&chain, &here);
    sr_chain_action_t there = here;
    there.params[4] = bound(9, 2.0);
    sr_chain_add(&chain, &there);
    assert_int_equal(sr_chain_validate(&chain), SR_OK);
    sr_chain_fill(&chain, SR_CHAIN_MODE_DEFAULT);
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 0);
    memset(&evs, 0, sizeof evs);
    sr_exec_init(&exec, &cfg, &clock, record, &evs, NULL);
    sr_exec_load(&exec, &chain);
    const sr_actions_state_t s = {0};
    sr_actions_cmd_t cmd;
    assert_int_equal(sr_exec_step(&exec, &s, 7, &cmd), SR_OK);
    assert_int_equal(evs.n, 1);
    assert_true(evs.ev[0].start_tick == 7 && evs.ev[0].end_tick == 7);
    assert_true(evs.ev[0].executed_duration == 0.0);
    assert_int_equal(exec.index, 1);
    assert_true(cmd.v > 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_runs_seamlessly),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_time_limit),
        cmocka_unit_test(test_lifecycle),
        cmocka_unit_test(test_already_there),
    };
    return cmocka_run_group_tests_name("exec", tests, NULL, NULL);
}
