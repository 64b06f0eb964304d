/* The memq:// harness of the plant tests (test_plant.c, test_arm_plant.c): one plant per
 * group on a fake clock, in one process, the states and statuses it publishes recorded, and
 * the tests that read nothing of the domain. The two plants differ in their message types
 * and channel tag, so a test defines them before it includes this file:
 *
 *   SIM_TEST_STATE_T, SIM_TEST_STATE_DECODE   the state message type and its decoder
 *   SIM_TEST_CTRL_T, SIM_TEST_CTRL_PUBLISH    the control message type and its publisher
 *   SIM_TEST_TAG                              the channel tag ("" or "_ARM")
 *   SIM_TEST_CREATE                           the plant's create function
 *
 * and defines reset_msg and send_plain_cmd (below). The suffix of the group's plant is "_T". */
#ifndef SIM_PLANT_TEST_H
#define SIM_PLANT_TEST_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <string.h>

#include "plant_loop.h"
#include "sim_test.h"
#include "srmsg_sim_status_t.h"

#define SIM_TEST_MAX_STATES 512
/* A channel of the group's plant: SIM_TEST_CHANNEL("SR_CMD") is "SR_CMD_T" or "SR_CMD_ARM_T". */
#define SIM_TEST_CHANNEL(name) name SIM_TEST_TAG "_T"

typedef struct fixture {
    sim_plant *plant;
    lcm_t *lcm;
    double clock; /* fake wall clock [s] */
    SIM_TEST_STATE_T states[SIM_TEST_MAX_STATES];
    int n_states;
    srmsg_sim_status_t status;
    int n_status;
} fixture;

/* The test's own: a reset that starts episode seq, lock-stepped or in real time; a command
 * for (tick, epoch) that steps the world with nothing asked of it, then a pump. */
static SIM_TEST_CTRL_T reset_msg(int32_t seq, int lockstep);
static void send_plain_cmd(fixture *f, int64_t tick, int32_t epoch);

static double fake_clock(void *ctx)
{
    return ((fixture *)ctx)->clock;
}

static void on_state(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    fixture *f = user;
    (void)channel;
    if (f->n_states < SIM_TEST_MAX_STATES &&
        SIM_TEST_STATE_DECODE(rbuf->data, 0, (int)rbuf->data_size, &f->states[f->n_states]) >=
            0)
        f->n_states++;
}

static void on_status(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    fixture *f = user;
    (void)channel;
    if (srmsg_sim_status_t_decode(rbuf->data, 0, (int)rbuf->data_size, &f->status) >= 0)
        f->n_status++;
}

/* A plant over memq://, quiet, on f's clock; no suffix. */
static sim_plant_config fixture_config(fixture *f)
{
    sim_plant_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.lcm_url = "memq://";
    cfg.quiet = 1;
    cfg.clock = fake_clock;
    cfg.clock_ctx = f;
    return cfg;
}

static int setup(void **state)
{
    static fixture f;
    memset(&f, 0, sizeof f);
    sim_plant_config cfg = fixture_config(&f);
    cfg.suffix = "_T";
    f.plant = SIM_TEST_CREATE(&cfg);
    if (!f.plant)
        return -1;
    f.lcm = sim_plant_lcm(f.plant);
    lcm_subscribe(f.lcm, SIM_TEST_CHANNEL("SR_STATE"), on_state, &f);
    lcm_subscribe(f.lcm, SIM_TEST_CHANNEL("SR_SIM_STATUS"), on_status, &f);
    *state = &f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    sim_plant_destroy(f->plant);
    return 0;
}

/* Handles every queued message (bounded). */
static void pump(fixture *f)
{
    for (int i = 0; i < 64; i++)
        assert_true(sim_plant_spin(f->plant, 0.0) >= 0);
}

static void send_ctrl(fixture *f, const SIM_TEST_CTRL_T *m)
{
    SIM_TEST_CTRL_PUBLISH(f->lcm, SIM_TEST_CHANNEL("SR_SIM_CTRL"), m);
    pump(f);
}

/* A reset that starts a new episode: the recorded states start again with its tick 0. */
static void start_episode(fixture *f, const SIM_TEST_CTRL_T *m)
{
    f->n_states = 0;
    send_ctrl(f, m);
}

static const SIM_TEST_STATE_T *last_state(const fixture *f)
{
    assert_true(f->n_states > 0);
    return &f->states[f->n_states - 1];
}

static void status_is_published_at_1_hz(void **state)
{
    fixture *f = *state;
    int before = f->n_status;
    f->clock += 1.01;
    pump(f);
    assert_int_equal(f->n_status, before + 1);
    pump(f);
    assert_int_equal(f->n_status, before + 1);
}

static void pauses_after_max_ticks_and_on_request(void **state)
{
    fixture *f = *state;
    SIM_TEST_CTRL_T m = reset_msg(15, 1);
    m.max_ticks = 3;
    start_episode(f, &m);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);
    for (int64_t t = 0; t < 5; t++)
        send_plain_cmd(f, t, 15);
    assert_int_equal(last_state(f)->tick, 3);
    assert_true(sim_plant_paused(f->plant));
    assert_true(f->n_status >= 1);
    assert_true(f->status.paused);
    assert_int_equal(f->status.tick, 3);
    assert_int_equal(f->status.epoch, 15);
    assert_true(f->status.lockstep);
    /* the status went out at the pause, with the counters of then */
    assert_int_equal(f->status.n_cmd, c0.n_cmd + 3);
    /* the commands for ticks 3 and 4 came after the pause */
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd_ignored - c0.n_cmd_ignored, 2);

    m = reset_msg(16, 1);
    start_episode(f, &m);
    assert_false(sim_plant_paused(f->plant));
    send_plain_cmd(f, 0, 16);
    int before = f->n_status;
    SIM_TEST_CTRL_T pause = m;
    pause.op = SIM_PLANT_OP_PAUSE;
    send_ctrl(f, &pause);
    assert_true(sim_plant_paused(f->plant));
    assert_int_equal(f->n_status, before + 1);
    send_plain_cmd(f, 1, 16);
    assert_int_equal(last_state(f)->tick, 1);
}

static void quit_ends_the_loop(void **state)
{
    fixture *f = *state;
    SIM_TEST_CTRL_T m = reset_msg(21, 1);
    m.op = SIM_PLANT_OP_QUIT;
    SIM_TEST_CTRL_PUBLISH(f->lcm, SIM_TEST_CHANNEL("SR_SIM_CTRL"), &m);
    int rc = 1;
    for (int i = 0; i < 10 && rc > 0; i++)
        rc = sim_plant_spin(f->plant, 0.0);
    assert_int_equal(rc, 0);
}

/* Lock-step over a lossy link: a state whose command is late goes out again, the same bytes;
 * a tick that gets no answer for SIM_PLANT_STALL_S (and SIM_PLANT_STALL_RESENDS resends) is
 * reported at once (stalled_tick) while the resends go on, and the report ends when the
 * answer comes. A simulator that was itself frozen (one jump of the clock) does not report
 * at once: the runtime gets its resends first. */
static void lockstep_resends_late_states_and_reports_a_stall(void **state)
{
    fixture *f = *state;
    SIM_TEST_CTRL_T m = reset_msg(31, 1);
    start_episode(f, &m);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);
    f->clock += 0.5 * SIM_PLANT_RESEND_MIN_S;
    pump(f);
    assert_int_equal(f->n_states, 1);
    f->clock += SIM_PLANT_RESEND_MIN_S;
    pump(f);
    assert_int_equal(f->n_states, 2);
    assert_memory_equal(&f->states[1], &f->states[0], sizeof f->states[0]);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_state_resent - c0.n_state_resent, 1);
    assert_int_equal(c1.n_state - c0.n_state, 0); /* resends are not states */
    /* The answer comes: the next tick. */
    send_plain_cmd(f, 0, 31);
    assert_int_equal(f->n_states, 3);
    assert_int_equal(last_state(f)->tick, 1);

    /* Frozen for 5 s, then running again: one resend, no report. */
    const int statuses = f->n_status;
    f->clock += 5.0;
    pump(f);
    assert_int_equal(f->n_states, 4);
    assert_int_equal(f->n_status, statuses + 1); /* the 1 Hz status only */
    assert_int_equal(f->status.stalled_tick, -1);
    /* No answer at all: the resends back off, then the report, and the resends go on. */
    for (int k = 0; k < 1000 && f->status.stalled_tick < 0; k++) {
        f->clock += 0.001;
        pump(f);
    }
    assert_int_equal(f->status.stalled_tick, 1);
    assert_int_equal(f->status.epoch, 31);
    assert_false(f->status.paused);
    assert_true(f->status.n_state_resent - c0.n_state_resent >= SIM_PLANT_STALL_RESENDS);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_stall - c0.n_stall, 1);
    /* the period backed off to its bound: at most one resend per SIM_PLANT_RESEND_MAX_S */
    const int n = f->n_states;
    for (int k = 0; k < 10; k++) {
        f->clock += 0.1 * SIM_PLANT_RESEND_MAX_S;
        pump(f);
    }
    assert_int_equal(f->n_states, n + 1);
    /* The answer comes after all: the report ends at once. */
    const int before = f->n_status;
    send_plain_cmd(f, 1, 31);
    assert_int_equal(last_state(f)->tick, 2);
    assert_int_equal(f->n_status, before + 1);
    assert_int_equal(f->status.stalled_tick, -1);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_stall - c0.n_stall, 1);
    SIM_TEST_CTRL_T pause = m;
    pause.op = SIM_PLANT_OP_PAUSE;
    send_ctrl(f, &pause);
}

#endif
