/* The arm plant over memq:// (in-process, no network; the harness is plant_test.h): resets
 * and epochs, lock-step, malformed input, pause, the 1 Hz status, real time with a fake clock
 * and its safe stop, determinism over LCM, quit. */
#include "arm_plant.h"
#include "srmsg_arm_cmd_t.h"
#include "srmsg_arm_ctrl_t.h"
#include "srmsg_arm_state_t.h"
#include "srmsg_cmd_t.h"

#define SIM_TEST_STATE_T srmsg_arm_state_t
#define SIM_TEST_STATE_DECODE srmsg_arm_state_t_decode
#define SIM_TEST_CTRL_T srmsg_arm_ctrl_t
#define SIM_TEST_CTRL_PUBLISH srmsg_arm_ctrl_t_publish
#define SIM_TEST_TAG "_ARM"
#define SIM_TEST_CREATE sim_arm_plant_create
#include "plant_test.h"

static srmsg_arm_ctrl_t reset_msg(int32_t seq, int lockstep)
{
    srmsg_arm_ctrl_t m;
    memset(&m, 0, sizeof m);
    m.seq = seq;
    m.op = SRMSG_ARM_CTRL_T_OP_RESET;
    m.lockstep = (int8_t)lockstep;
    m.seed = 5;
    m.q[0] = -0.5;
    m.q[1] = 0.3;
    m.qdot[0] = 0.4;
    return m;
}

static void send_cmd(fixture *f, int64_t tick, int32_t epoch, double t1, double t2,
                     int8_t flags)
{
    srmsg_arm_cmd_t c;
    memset(&c, 0, sizeof c);
    c.tick = tick;
    c.epoch = epoch;
    c.torque[0] = t1;
    c.torque[1] = t2;
    c.flags = flags;
    srmsg_arm_cmd_t_publish(f->lcm, "SR_CMD_ARM_T", &c);
    pump(f);
}

static void send_plain_cmd(fixture *f, int64_t tick, int32_t epoch)
{
    send_cmd(f, tick, epoch, 0.0, 10.0, 0);
}

static void reset_publishes_tick_zero_of_its_epoch(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t m = reset_msg(11, 1);
    start_episode(f, &m);
    assert_int_equal(f->n_states, 1);
    const srmsg_arm_state_t *s = last_state(f);
    assert_int_equal(s->tick, 0);
    assert_int_equal(s->epoch, 11);
    assert_int_equal(s->utime, 0);
    assert_near(s->q[0], -0.5, 1e-12);
    assert_near(s->q[1], 0.3, 1e-12);
    assert_near(s->qdot[0], 0.4, 1e-12);
    double tip[3];
    const double q[2] = {-0.5, 0.3};
    sim_arm_tool_position(0.6, q, tip);
    for (int k = 0; k < 3; k++)
        assert_near(s->tool[k], tip[k], 1e-12);
}

/* reset, state 0, cmd (tick 0), state 1, ... */
static void lockstep_round_trip_advances_only_on_the_matching_command(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t m = reset_msg(12, 1);
    start_episode(f, &m);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);

    send_cmd(f, 1, 12, 5.0, 11.0, 0);                                      /* wrong tick */
    send_cmd(f, 0, 11, 5.0, 11.0, 0);                                      /* wrong epoch */
    send_cmd(f, SRMSG_ARM_CMD_T_TICK_NONE, 12, 0.0, 0.0, SRMSG_ARM_CMD_T_FLAG_STOP);
    send_cmd(f, 0, 12, 0.0, 0.0, SRMSG_ARM_CMD_T_FLAG_STOP);
    assert_int_equal(f->n_states, 1);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd_ignored - c0.n_cmd_ignored, 4);
    assert_int_equal(c1.n_cmd, c0.n_cmd);

    send_cmd(f, 0, 12, 5.0, 11.0, 0);
    assert_int_equal(f->n_states, 2);
    const srmsg_arm_state_t *s = last_state(f);
    assert_int_equal(s->tick, 1);
    assert_int_equal(s->epoch, 12);
    assert_int_equal(s->utime, 10000);
    assert_true(s->qdot[0] > 0.4); /* the pan torque sped it up */
    assert_true(s->torque[0] > 0.0 && s->torque[0] <= 5.0 + 1e-9);
    for (int64_t t = 1; t < 10; t++)
        send_cmd(f, t, 12, 5.0, 11.0, 0);
    assert_int_equal(f->n_states, 11);
    assert_int_equal(last_state(f)->tick, 10);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd - c0.n_cmd, 10);
}

static void malformed_messages_are_counted_and_dropped(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t m = reset_msg(13, 1);
    start_episode(f, &m);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);

    uint8_t buf[256];
    srmsg_arm_cmd_t c;
    memset(&c, 0, sizeof c);
    int n = srmsg_arm_cmd_t_encode(buf, 0, sizeof buf, &c);
    assert_true(n > 8);
    lcm_publish(f->lcm, "SR_CMD_ARM_T", buf, (unsigned)(n - 3)); /* truncated */
    buf[0] ^= 0xff;                                              /* wrong fingerprint */
    lcm_publish(f->lcm, "SR_CMD_ARM_T", buf, (unsigned)n);
    lcm_publish(f->lcm, "SR_SIM_CTRL_ARM_T", "junk", 4);
    lcm_publish(f->lcm, "SR_CMD_ARM_T", buf, 0);
    pump(f);
    /* a soccer command on the arm's channel: another type */
    srmsg_cmd_t soccer;
    memset(&soccer, 0, sizeof soccer);
    soccer.epoch = 13;
    srmsg_cmd_t_publish(f->lcm, "SR_CMD_ARM_T", &soccer);
    pump(f);
    send_cmd(f, 0, 13, (double)NAN, 0.0, 0); /* not finite */
    send_cmd(f, 0, 13, 0.0, (double)INFINITY, 0);
    srmsg_arm_ctrl_t op = m;
    op.op = 42;                           /* unknown op */
    send_ctrl(f, &op);

    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_malformed - c0.n_malformed, 8);
    assert_int_equal(c1.n_cmd, c0.n_cmd);
    assert_int_equal(f->n_states, 1); /* nothing advanced */
    send_cmd(f, 0, 13, 0.0, 0.0, 0);  /* and the plant goes on */
    assert_int_equal(f->n_states, 2);
}

static void bad_resets_are_counted_and_ignored(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t good = reset_msg(14, 1);
    start_episode(f, &good);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);

    srmsg_arm_ctrl_t bad = good;
    bad.seq = 99;
    bad.q[1] = 2.5; /* beyond the tilt's stop */
    send_ctrl(f, &bad);
    bad = good;
    bad.seq = 99;
    bad.q[0] = (double)NAN;
    send_ctrl(f, &bad);
    bad = good;
    bad.seq = 99;
    bad.qdot[1] = -3.0; /* beyond the velocity limit */
    send_ctrl(f, &bad);
    bad = good;
    bad.seq = 99;
    bad.max_ticks = -1;
    send_ctrl(f, &bad);

    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_malformed - c0.n_malformed, 4);
    assert_int_equal(c1.n_reset, c0.n_reset);
    assert_int_equal(sim_plant_epoch(f->plant), 14);
    assert_int_equal(f->n_states, 1);
}

/* Real time: one tick per 10 ms of clock with the latest command; without commands for 5
 * periods the servos stop and hold the arm (it does not fall). */
static void realtime_stale_commands_bring_a_safe_stop(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t m = reset_msg(17, 0);
    m.qdot[0] = 0.0;
    start_episode(f, &m);
    int start = f->n_states;
    pump(f);
    assert_int_equal(f->n_states, start); /* no time has passed */

    /* a pan torque and too little tilt torque to hold the link: it falls while commanded */
    send_cmd(f, 0, 17, 4.0, 2.0, 0);
    for (int k = 0; k < 4; k++) {
        f->clock += 0.01;
        pump(f);
    }
    assert_int_equal(f->n_states, start + 4);
    const srmsg_arm_state_t *s = last_state(f);
    assert_true(s->qdot[0] > 0.2);
    assert_true(s->qdot[1] < -0.2);
    assert_false(f->states[f->n_states - 1].torque[1] > 2.0 + 1e-9);

    /* then silence: the watchdog stops both joints and the link is held */
    for (int k = 0; k < 100; k++) {
        f->clock += 0.01;
        pump(f);
    }
    s = last_state(f);
    assert_near(s->qdot[0], 0.0, 1e-5);
    assert_near(s->qdot[1], 0.0, 1e-5);
    const double held = s->q[1];
    assert_true(s->torque[1] > 5.0); /* the servo carries the link */
    for (int k = 0; k < 100; k++) {
        f->clock += 0.01;
        pump(f);
    }
    assert_near(last_state(f)->q[1], held, 1e-4);
    assert_true(held > 0.0); /* it fell only while commanded and stopping, from 0.3 rad */

    /* a fresh command resumes; an unsolicited stop from anyone stops again */
    send_cmd(f, 0, 17, 0.0, 15.0, 0);
    for (int k = 0; k < 4; k++) {
        f->clock += 0.01;
        pump(f);
    }
    assert_true(last_state(f)->qdot[1] > 0.05);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);
    send_cmd(f, SRMSG_ARM_CMD_T_TICK_NONE, 3, 0.0, 0.0, SRMSG_ARM_CMD_T_FLAG_STOP);
    send_cmd(f, 5, 16, 20.0, 20.0, 0); /* another epoch: ignored */
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd - c0.n_cmd, 1);
    assert_int_equal(c1.n_cmd_ignored - c0.n_cmd_ignored, 1);
    for (int k = 0; k < 30; k++) {
        f->clock += 0.01;
        pump(f);
    }
    assert_near(last_state(f)->qdot[1], 0.0, 1e-5);
}

/* Until the first command, a real-time episode holds its initial pose (braking its speed). */
static void realtime_holds_until_the_first_command(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t m = reset_msg(18, 0);
    start_episode(f, &m);
    for (int k = 0; k < 20; k++) {
        f->clock += 0.01;
        pump(f);
    }
    const srmsg_arm_state_t *s = last_state(f);
    assert_true(s->tick >= 19); /* 20 periods of a clock summed in steps of 0.01 */
    assert_near(s->qdot[0], 0.0, 1e-5);
    assert_near(s->q[1], 0.3, 1e-3); /* the tilt did not drop */
}

static int run_episode(fixture *f, const srmsg_arm_ctrl_t *reset, int n,
                       srmsg_arm_state_t *out)
{
    start_episode(f, reset);
    for (int64_t t = 0; t < n; t++)
        send_cmd(f, t, reset->seq, t < n / 2 ? 6.0 : -6.0, 9.0, 0);
    memcpy(out, f->states, sizeof(srmsg_arm_state_t) * (size_t)f->n_states);
    return f->n_states;
}

static srmsg_arm_state_t episode_a[64], episode_b[64];

static void episodes_over_lcm_are_deterministic(void **state)
{
    fixture *f = *state;
    srmsg_arm_ctrl_t m = reset_msg(19, 1);
    assert_int_equal(run_episode(f, &m, 60, episode_a), 61);
    assert_int_equal(run_episode(f, &m, 60, episode_b), 61);
    assert_memory_equal(episode_a, episode_b, sizeof(srmsg_arm_state_t) * 61);
    assert_true(fabs(episode_a[60].q[0] - episode_a[0].q[0]) > 0.05);
}

/* Without a suffix the channels are the soccer ones with _ARM; the soccer names are not
 * listened to. */
static void channels_carry_the_arm_suffix(void **state)
{
    (void)state;
    static fixture g;
    memset(&g, 0, sizeof g);
    sim_plant_config cfg = fixture_config(&g);
    sim_plant *p = sim_arm_plant_create(&cfg);
    assert_non_null(p);
    lcm_t *lcm = sim_plant_lcm(p);
    lcm_subscribe(lcm, "SR_STATE_ARM", on_state, &g);
    srmsg_arm_ctrl_t m = reset_msg(30, 1);
    srmsg_arm_ctrl_t_publish(lcm, "SR_SIM_CTRL", &m);
    for (int i = 0; i < 8; i++)
        sim_plant_spin(p, 0.0);
    assert_int_equal(g.n_states, 0);
    srmsg_arm_ctrl_t_publish(lcm, "SR_SIM_CTRL_ARM", &m);
    for (int i = 0; i < 8; i++)
        sim_plant_spin(p, 0.0);
    assert_int_equal(g.n_states, 1);
    srmsg_arm_cmd_t c;
    memset(&c, 0, sizeof c);
    c.epoch = 30;
    srmsg_arm_cmd_t_publish(lcm, "SR_CMD", &c);
    srmsg_arm_cmd_t_publish(lcm, "SR_CMD_ARM", &c);
    for (int i = 0; i < 8; i++)
        sim_plant_spin(p, 0.0);
    assert_int_equal(g.n_states, 2);
    assert_int_equal(g.states[1].tick, 1);
    sim_plant_destroy(p);
    /* a suffix longer than the limit is refused */
    char longer[SIM_PLANT_MAX_SUFFIX + 2];
    memset(longer, 'x', sizeof longer - 1);
    longer[sizeof longer - 1] = '\0';
    cfg.suffix = longer;
    assert_null(sim_arm_plant_create(&cfg));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reset_publishes_tick_zero_of_its_epoch),
        cmocka_unit_test(lockstep_round_trip_advances_only_on_the_matching_command),
        cmocka_unit_test(malformed_messages_are_counted_and_dropped),
        cmocka_unit_test(bad_resets_are_counted_and_ignored),
        cmocka_unit_test(pauses_after_max_ticks_and_on_request),
        cmocka_unit_test(status_is_published_at_1_hz),
        cmocka_unit_test(realtime_stale_commands_bring_a_safe_stop),
        cmocka_unit_test(realtime_holds_until_the_first_command),
        cmocka_unit_test(episodes_over_lcm_are_deterministic),
        cmocka_unit_test(lockstep_resends_late_states_and_reports_a_stall),
        cmocka_unit_test(quit_ends_the_loop),
        cmocka_unit_test(channels_carry_the_arm_suffix),
    };
    /* one plant for the group: the tests run in order and share it */
    return cmocka_run_group_tests_name("sim_arm_plant", tests, setup, teardown);
}
