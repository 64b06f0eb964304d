/* Executor with refinement: greedy and refined chains are refined from the measured state
 * as each action starts, with the shipped models; the events report it; a chain whose
 * models are missing runs on its default values and says why; bad options are refused. */
#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "exec_test.h"
#include "plant.h"
#include "sr/sr.h"
#include "sr_models.h"

#define PI EXEC_TEST_PI
#define MAX_TICKS 4000

/* Robot at (0, 0) heading 0, ball at (3, 1), dribble it to (1, 3) facing 2.6 rad: the
 * paper's Figure 1, where the default heading (ball to goal) is far from the best. */
static void soccer_chain(sr_chain_t *c, int32_t mode)
{
    sr_chain_reset(c);
    const sr_chain_action_t a = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(11, 3),
                   bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3)}};
    const sr_chain_action_t d = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, 3), bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3),
                   bound(21, 1), bound(22, 3), bound(23, 2.6), bound(24, 0)}};
    sr_chain_add(c, &a);
    sr_chain_add(c, &d);
    assert_int_equal(sr_chain_validate(c), SR_OK);
    assert_int_equal(sr_chain_fill(c, mode), SR_OK);
}

typedef struct {
    events_t events;
    sr_status status;
    int n_ticks;
} episode_t;

static sr_model_registry_t models;

/* Runs a validated, filled chain on the test plant (robot at the origin, ball at (3, 1))
 * until it ends or max_ticks pass. */
static void run_chain(const sr_chain_t *chain, bool with_models, int max_ticks,
                      episode_t *out)
{
    static sr_exec_t exec;
    sr_config_t cfg;
    sr_config_default(&cfg);
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 0);
    memset(out, 0, sizeof *out);
    assert_int_equal(sr_exec_init(&exec, &cfg, &clock, record, &out->events, NULL), SR_OK);
    /* No wall clock: the budget alone ends each refinement, so runs are reproducible. */
    assert_int_equal(sr_exec_set_models(&exec, with_models ? &models : NULL, NULL, NULL), SR_OK);
    assert_int_equal(sr_exec_load(&exec, chain), SR_OK);
    plant_t p;
    plant_init(&p, 0, 0, 0, 0, 3, 1);
    for (int k = 0; k < max_ticks; ++k) {
        sr_clock_manual_set(&manual, (int64_t)k * SR_CONTROL_PERIOD_US);
        sr_actions_state_t s;
        plant_state(&p, &s);
        sr_actions_cmd_t cmd;
        out->status = sr_exec_step(&exec, &s, k, &cmd);
        out->n_ticks = k + 1;
        if (out->status != SR_OK)
            break;
        plant_step(&p, &cmd, cfg.dt);
    }
}

static void run(int32_t mode, bool with_models, episode_t *out)
{
    static sr_chain_t chain;
    soccer_chain(&chain, mode);
    run_chain(&chain, with_models, MAX_TICKS, out);
}

static int setup(void **state)
{
    (void)state;
    return sr_model_registry_init(&models, sr_models_roller, SR_MODELS_ROLLER_COUNT) == SR_OK ? 0 : -1;
}

static double total(const episode_t *e)
{
    return (double)(e->events.ev[e->events.n - 1].end_tick - e->events.ev[0].start_tick) * 0.01;
}

/* An executed refined chain may be slower than the default one by at most this [s]. */
#define EXEC_MARGIN_S 0.05

/* The models' predicted total of an episode's two actions on the values it executed: the
 * approach from its measured start, the dribble from the approach's goal. */
static double predicted_total(const episode_t *e)
{
    const sr_exec_event_t *a = &e->events.ev[0], *d = &e->events.ev[1];
    sr_model_result_t ra, rd;
    assert_int_equal(sr_model_predict(&models, SR_ACTIONS_APPROACH_BALL, a->param, 8, &ra),
                     SR_OK);
    double dp[8];
    for (int i = 0; i < 4; ++i) {
        dp[i] = a->param[4 + i];
        dp[4 + i] = d->param[4 + i];
    }
    assert_int_equal(sr_model_predict(&models, SR_ACTIONS_DRIBBLE_BALL, dp, 8, &rd), SR_OK);
    return ra.duration + rd.duration;
}

static void test_refined_chain(void **state)
{
    (void)state;
    static episode_t def, ref;
    run(SR_CHAIN_MODE_DEFAULT, true, &def);
    run(SR_CHAIN_MODE_REFINED, true, &ref);
    assert_int_equal(def.status, SR_DONE);
    assert_int_equal(ref.status, SR_DONE);
    assert_int_equal(ref.events.n, 2);
    const sr_exec_event_t *a = &ref.events.ev[0], *d = &ref.events.ev[1];
    /* Before the approach: both free values, for the sum of both models. */
    assert_int_equal(a->refine_status, SR_OK);
    assert_int_equal(a->refine_n_vars, 2);
    assert_true(a->refine_evals > 1);
    assert_true(a->refine_cost <= a->refine_cost_start);
    /* The approach's predicted duration is the model's on the values executed. */
    assert_true(a->predicted_duration > 0.0 && a->predicted_duration < a->refine_cost);
    /* The chosen values are inside their ranges and were executed. */
    assert_true(a->param[SR_ACTIONS_P_VTRAG] >= 0.0 && a->param[SR_ACTIONS_P_VTRAG] <= 0.3);
    assert_true(fabs(a->param[SR_ACTIONS_P_PHIG]) <= PI);
    /* Before the dribble its start is measured: nothing left to choose. */
    assert_int_equal(d->refine_status, SR_OK);
    assert_int_equal(d->refine_n_vars, 0);
    assert_true(d->predicted_duration > 0.0);
    /* Default mode reports predictions but refines nothing. */
    assert_int_equal(def.events.ev[0].refine_n_vars, 0);
    assert_int_equal(def.events.ev[0].refine_evals, 0);
    assert_true(def.events.ev[0].predicted_duration > 0.0);
    /* The refined heading predicts a shorter chain than the default one, and the ball
     * still gets there. */
    assert_true(a->refine_cost < def.events.ev[0].predicted_duration +
                                     def.events.ev[1].predicted_duration);
    /* The predicted totals of the three modes from the same measured start, computed here
     * from the models on the values each mode executed (the approach from its measured
     * start to its goal, the dribble from that goal: what the refined mode minimises). */
    static episode_t gre;
    run(SR_CHAIN_MODE_GREEDY, true, &gre);
    assert_int_equal(gre.status, SR_DONE);
    const double p_def = predicted_total(&def), p_gre = predicted_total(&gre),
                 p_ref = predicted_total(&ref);
    assert_memory_equal(def.events.ev[0].param, ref.events.ev[0].param,
                        SR_ACTIONS_N_START * sizeof(double)); /* the same start */
    assert_memory_equal(gre.events.ev[0].param, ref.events.ev[0].param,
                        SR_ACTIONS_N_START * sizeof(double));
    assert_true(fabs(p_ref - a->refine_cost) < 1e-9); /* the report is the models' sum */
    assert_true(p_ref <= p_def && p_ref <= p_gre);
    /* Executed: the refined chain is not slower than the default one on the test plant
     * by more than EXEC_MARGIN_S (measured: 8.71 s against 8.90 s, greedy 8.87 s; the plant
     * is not the models' world, so only a margin is promised). */
    printf("predicted default %.3f s, greedy %.3f s, refined %.3f s; executed default "
           "%.2f s, greedy %.2f s, refined %.2f s\n", p_def, p_gre, p_ref, total(&def),
           total(&gre), total(&ref));
    assert_true(total(&ref) <= total(&def) + EXEC_MARGIN_S);
    /* And its executed total is the one of those values: the same chain with the refined
     * heading and speed bound, run in default mode, takes the same ticks exactly. */
    static sr_chain_t bound_chain;
    sr_chain_reset(&bound_chain);
    const double phig = a->param[SR_ACTIONS_P_PHIG], vtrag = a->param[SR_ACTIONS_P_VTRAG];
    const sr_chain_action_t ba = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(11, 3),
                   bound(12, 1), bound(13, phig), bound(14, vtrag)}};
    const sr_chain_action_t bd = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, 3), bound(12, 1), bound(13, phig), bound(14, vtrag),
                   bound(21, 1), bound(22, 3), bound(23, 2.6), bound(24, 0)}};
    sr_chain_add(&bound_chain, &ba);
    sr_chain_add(&bound_chain, &bd);
    assert_int_equal(sr_chain_validate(&bound_chain), SR_OK);
    assert_int_equal(sr_chain_fill(&bound_chain, SR_CHAIN_MODE_DEFAULT), SR_OK);
    static episode_t same;
    run_chain(&bound_chain, true, MAX_TICKS, &same);
    assert_int_equal(same.status, SR_DONE);
    assert_int_equal(same.n_ticks, ref.n_ticks);
    assert_true(total(&same) == total(&ref));
}

static void test_greedy_chain(void **state)
{
    (void)state;
    static episode_t g;
    run(SR_CHAIN_MODE_GREEDY, true, &g);
    assert_int_equal(g.status, SR_DONE);
    const sr_exec_event_t *a = &g.events.ev[0];
    assert_int_equal(a->refine_status, SR_OK);
    assert_int_equal(a->refine_n_vars, 2);
    /* Greedy: the approach's own duration only, so its cost is that one prediction. */
    assert_true(fabs(a->refine_cost - a->predicted_duration) < 1e-9);
    assert_true(a->refine_cost <= a->refine_cost_start);
}

static void test_refinement_reproducible(void **state)
{
    (void)state;
    static episode_t x, y;
    run(SR_CHAIN_MODE_REFINED, true, &x);
    run(SR_CHAIN_MODE_REFINED, true, &y);
    assert_int_equal(x.n_ticks, y.n_ticks);
    assert_int_equal(x.events.n, y.events.n);
    for (int i = 0; i < x.events.n; ++i) {
        assert_memory_equal(x.events.ev[i].param, y.events.ev[i].param,
                            sizeof x.events.ev[i].param);
        assert_true(x.events.ev[i].refine_evals == y.events.ev[i].refine_evals);
    }
}

/* A longer chain re-plans at the switch: approachBall, then two dribbles through a
 * way-point whose heading and speed are free. Before the approach all four free values
 * are chosen for the three actions; when the first dribble starts (its start measured),
 * the way-point's two are chosen again for the two dribbles left. */
static void test_replans_at_each_switch(void **state)
{
    (void)state;
    static sr_chain_t chain;
    static episode_t e;
    sr_chain_reset(&chain);
    const sr_chain_action_t a = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(11, 3),
                   bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3)}};
    const sr_chain_action_t d1 = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, 3), bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3),
                   bound(21, 4.5), bound(22, 2.5), range(23, -PI, PI), range(24, 0, 0.3)}};
    const sr_chain_action_t d2 = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(21, 4.5), bound(22, 2.5), range(23, -PI, PI), range(24, 0, 0.3),
                   bound(31, 3), bound(32, 4), bound(33, 2.0), bound(34, 0)}};
    sr_chain_add(&chain, &a);
    sr_chain_add(&chain, &d1);
    sr_chain_add(&chain, &d2);
    assert_int_equal(sr_chain_validate(&chain), SR_OK);
    assert_int_equal(sr_chain_fill(&chain, SR_CHAIN_MODE_REFINED), SR_OK);
    run_chain(&chain, true, 2 * MAX_TICKS, &e);
    const events_t *evs = &e.events;
    assert_int_equal(e.status, SR_DONE);
    assert_int_equal(evs->n, 3);
    assert_int_equal(evs->ev[0].refine_n_vars, 4);
    assert_int_equal(evs->ev[1].refine_n_vars, 2);
    assert_int_equal(evs->ev[2].refine_n_vars, 0);
    for (int i = 0; i < 2; ++i) {
        assert_int_equal(evs->ev[i].refine_status, SR_OK);
        assert_true(evs->ev[i].refine_cost <= evs->ev[i].refine_cost_start);
    }
    /* The way-point's values chosen at the switch are the ones the first dribble ran to. */
    const double *d1p = evs->ev[1].param;
    assert_true(fabs(d1p[SR_ACTIONS_P_PHIG]) <= PI);
    assert_true(d1p[SR_ACTIONS_P_VTRAG] >= 0.0 && d1p[SR_ACTIONS_P_VTRAG] <= 0.3);
}

/* Without models a refined chain still runs, on its default values, and says why. */
static void test_no_models(void **state)
{
    (void)state;
    static episode_t e, def;
    run(SR_CHAIN_MODE_REFINED, false, &e);
    run(SR_CHAIN_MODE_DEFAULT, false, &def);
    assert_int_equal(e.status, SR_DONE);
    assert_int_equal(e.events.ev[0].refine_status, SR_E_NO_MODEL);
    assert_true(e.events.ev[0].predicted_duration < 0.0);
    assert_int_equal(e.n_ticks, def.n_ticks);
    assert_memory_equal(e.events.ev[0].param, def.events.ev[0].param,
                        sizeof e.events.ev[0].param);
}

static void test_bad_options(void **state)
{
    (void)state;
    static sr_exec_t exec;
    sr_config_t cfg;
    sr_config_default(&cfg);
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 0);
    assert_int_equal(sr_exec_set_models(&exec, &models, NULL, NULL), SR_E_ARG); /* not init */
    assert_int_equal(sr_exec_init(&exec, &cfg, &clock, NULL, NULL, NULL), SR_OK);
    sr_refine_opts_t o;
    sr_refine_opts_default(&o);
    o.deadline_us = 0;
    assert_int_equal(sr_exec_set_models(&exec, &models, &o, &clock), SR_E_CONFIG);
    sr_refine_opts_default(&o);
    o.max_evals = 0;
    assert_int_equal(sr_exec_set_models(&exec, &models, &o, &clock), SR_E_CONFIG);
    sr_refine_opts_default(&o);
    o.strategy = 7;
    assert_int_equal(sr_exec_set_models(&exec, &models, &o, &clock), SR_E_CONFIG);
    const sr_clock_t broken = {NULL, NULL};
    assert_int_equal(sr_exec_set_models(&exec, &models, NULL, &broken), SR_E_ARG);
    assert_int_equal(sr_exec_set_models(&exec, &models, NULL, &clock), SR_OK);
}

/* An executor of one robot takes no other robot's models: they would mispredict silently. */
static void test_models_of_another_robot(void **state)
{
    (void)state;
    static sr_exec_t exec;
    sr_config_t cfg;
    assert_int_equal(sr_config_for_robot(&cfg, SR_ROBOT_GUIDE), SR_OK);
    assert_int_equal(cfg.soccer_robot, SR_ROBOT_GUIDE);
    assert_int_equal(sr_config_for_robot(&cfg, 99), SR_E_ROBOT);
    assert_int_equal(sr_config_for_robot(&cfg, SR_ROBOT_GUIDE), SR_OK);
    sr_clock_manual_t manual;
    sr_clock_t clock;
    sr_clock_init_manual(&clock, &manual, 0);
    assert_int_equal(sr_exec_init(&exec, &cfg, &clock, NULL, NULL, NULL), SR_OK);
    assert_int_equal(models.robot, SR_ROBOT_ROLLER);
    assert_int_equal(sr_exec_set_models(&exec, &models, NULL, &clock), SR_E_ROBOT);
    static sr_model_registry_t guide;
    assert_int_equal(sr_model_registry_init(&guide, sr_models_guide, SR_MODELS_GUIDE_COUNT),
                     SR_OK);
    assert_int_equal(sr_exec_set_models(&exec, &guide, NULL, &clock), SR_OK);
    assert_int_equal(sr_exec_set_models(&exec, NULL, NULL, &clock), SR_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refined_chain),
        cmocka_unit_test(test_greedy_chain),
        cmocka_unit_test(test_refinement_reproducible),
        cmocka_unit_test(test_replans_at_each_switch),
        cmocka_unit_test(test_no_models),
        cmocka_unit_test(test_bad_options),
        cmocka_unit_test(test_models_of_another_robot),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
