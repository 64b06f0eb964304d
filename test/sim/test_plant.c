/* The soccer plant over memq:// (in-process, no network; the harness is plant_test.h):
 * resets and epochs, lock-step, malformed input, pause, quit, real time with a fake clock,
 * and the profile perturbations. */
#include "plant.h"
#include "srmsg_cmd_t.h"
#include "srmsg_sim_ctrl_t.h"
#include "srmsg_state_t.h"

#define SIM_TEST_STATE_T srmsg_state_t
#define SIM_TEST_STATE_DECODE srmsg_state_t_decode
#define SIM_TEST_CTRL_T srmsg_sim_ctrl_t
#define SIM_TEST_CTRL_PUBLISH srmsg_sim_ctrl_t_publish
#define SIM_TEST_TAG ""
#define SIM_TEST_CREATE sim_plant_create
#include "plant_test.h"

static srmsg_sim_ctrl_t reset_msg(int32_t seq, int lockstep)
{
    srmsg_sim_ctrl_t m;
    memset(&m, 0, sizeof m);
    m.seq = seq;
    m.op = SRMSG_SIM_CTRL_T_OP_RESET;
    m.lockstep = (int8_t)lockstep;
    m.seed = 5;
    m.domain = SRMSG_STATE_T_DOMAIN_SOCCER;
    m.robot = SRMSG_STATE_T_ROBOT_ROLLER;
    m.robot_x = -3.0;
    m.robot_y = 1.0;
    m.robot_v = 0.2;
    m.ball_x = -3.0 + 0.34;
    m.ball_y = 1.0;
    return m;
}

static void send_cmd(fixture *f, int64_t tick, int32_t epoch, double v, double omega,
                     int8_t flags)
{
    srmsg_cmd_t c;
    memset(&c, 0, sizeof c);
    c.tick = tick;
    c.epoch = epoch;
    c.v = v;
    c.omega = omega;
    c.flags = flags;
    srmsg_cmd_t_publish(f->lcm, "SR_CMD_T", &c);
    pump(f);
}

static void send_plain_cmd(fixture *f, int64_t tick, int32_t epoch)
{
    send_cmd(f, tick, epoch, 0.3, 0.0, 0);
}

static void reset_publishes_tick_zero_of_its_epoch(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(11, 1);
    start_episode(f, &m);
    assert_int_equal(f->n_states, 1);
    const srmsg_state_t *s = last_state(f);
    assert_int_equal(s->tick, 0);
    assert_int_equal(s->epoch, 11);
    assert_int_equal(s->utime, 0);
    assert_int_equal(s->domain, SRMSG_STATE_T_DOMAIN_SOCCER);
    assert_int_equal(s->robot, SRMSG_STATE_T_ROBOT_ROLLER);
    assert_near(s->robot_x, -3.0, 0.0);
    assert_near(s->robot_v, 0.2, 1e-12);
    assert_true(s->ball_held);
    /* the ball placed in the pocket travels with the robot */
    assert_near(s->ball_vx, 0.2, 1e-12);
}

static void lockstep_advances_only_on_the_matching_command(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(12, 1);
    start_episode(f, &m);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);

    send_cmd(f, 1, 12, 0.3, 0.0, 0);              /* wrong tick */
    send_cmd(f, 0, 11, 0.3, 0.0, 0);              /* wrong epoch */
    send_cmd(f, SRMSG_CMD_T_TICK_NONE, 12, 0.0, 0.0, SRMSG_CMD_T_FLAG_STOP); /* unsolicited stop */
    send_cmd(f, 0, 12, 0.0, 0.0, SRMSG_CMD_T_FLAG_STOP);                   /* stop flag */
    assert_int_equal(f->n_states, 1);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd_ignored - c0.n_cmd_ignored, 4);
    assert_int_equal(c1.n_cmd, c0.n_cmd);

    for (int64_t t = 0; t < 10; t++)
        send_cmd(f, t, 12, 0.3, 0.0, 0);
    assert_int_equal(f->n_states, 11);
    const srmsg_state_t *s = last_state(f);
    assert_int_equal(s->tick, 10);
    assert_int_equal(s->utime, 100000);
    assert_true(s->robot_x > -3.0);
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd - c0.n_cmd, 10);
}

static void malformed_messages_are_counted_and_dropped(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(13, 1);
    start_episode(f, &m);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);

    uint8_t buf[256];
    srmsg_cmd_t c;
    memset(&c, 0, sizeof c);
    int n = srmsg_cmd_t_encode(buf, 0, sizeof buf, &c);
    assert_true(n > 8);
    lcm_publish(f->lcm, "SR_CMD_T", buf, (unsigned)(n - 3));   /* truncated */
    buf[0] ^= 0xff;                                            /* wrong fingerprint */
    lcm_publish(f->lcm, "SR_CMD_T", buf, (unsigned)n);
    lcm_publish(f->lcm, "SR_SIM_CTRL_T", "junk", 4);
    lcm_publish(f->lcm, "SR_CMD_T", buf, 0);
    pump(f);
    /* a state message on the command channel: decodes as nothing we know */
    srmsg_state_t st;
    memset(&st, 0, sizeof st);
    srmsg_state_t_publish(f->lcm, "SR_CMD_T", &st);
    pump(f);
    send_cmd(f, 0, 13, NAN, 0.0, 0); /* not finite */

    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_malformed - c0.n_malformed, 6);
    assert_int_equal(c1.n_cmd, c0.n_cmd);
    assert_int_equal(f->n_states, 1); /* nothing advanced */
}

static void spoil_overlap(srmsg_sim_ctrl_t *m)
{
    m->ball_x = m->robot_x; /* inside the chassis */
    m->ball_y = m->robot_y;
}

static void spoil_friction(srmsg_sim_ctrl_t *m)
{
    m->ball_rolling_friction = 0.5;
}

static void spoil_robot_x(srmsg_sim_ctrl_t *m)
{
    m->robot_x = 30.0;
}

static void spoil_ball_y(srmsg_sim_ctrl_t *m)
{
    m->ball_y = NAN;
}

static void spoil_domain(srmsg_sim_ctrl_t *m)
{
    m->domain = 0;
}

static void spoil_robot(srmsg_sim_ctrl_t *m)
{
    m->robot = SRMSG_STATE_T_ROBOT_GUIDE; /* a scenario for the robot not simulated */
}

static void bad_resets_are_counted_and_ignored(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t good = reset_msg(14, 1);
    start_episode(f, &good);
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);

    srmsg_sim_ctrl_t bad = good;
    bad.seq = 99;
    bad.robot_x = 30.0; /* outside the field */
    send_ctrl(f, &bad);
    bad = good;
    bad.seq = 99;
    bad.ball_y = INFINITY;
    send_ctrl(f, &bad);
    bad = good;
    bad.seq = 99;
    bad.domain = 0;
    send_ctrl(f, &bad);
    bad = good;
    bad.seq = 99;
    bad.actuation_delay = -1;
    send_ctrl(f, &bad);

    /* Each refusal goes out at once on the status, with the reset's seq and its reason. */
    struct {
        void (*spoil)(srmsg_sim_ctrl_t *m);
        int32_t reason;
    } const cases[] = {
        {spoil_overlap, SRMSG_SIM_STATUS_T_RESET_OVERLAP},
        {spoil_friction, SRMSG_SIM_STATUS_T_RESET_BAD_PROFILE},
        {spoil_robot_x, SRMSG_SIM_STATUS_T_RESET_ROBOT_OUT_OF_FIELD},
        {spoil_ball_y, SRMSG_SIM_STATUS_T_RESET_NOT_FINITE},
        {spoil_domain, SRMSG_SIM_STATUS_T_RESET_BAD_DOMAIN},
        {spoil_robot, SRMSG_SIM_STATUS_T_RESET_WRONG_ROBOT},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        bad = good;
        bad.seq = 100 + (int32_t)k;
        cases[k].spoil(&bad);
        const int before = f->n_status;
        send_ctrl(f, &bad);
        assert_true(f->n_status > before);
        assert_int_equal(f->status.reset_seq, 100 + (int32_t)k);
        assert_int_equal(f->status.reset_status, cases[k].reason);
        assert_int_equal(f->status.epoch, 14); /* the world of episode 14 stays */
    }
    /* An accepted reset clears the reason. */
    srmsg_sim_ctrl_t again = good;
    again.seq = 15;
    start_episode(f, &again);
    srmsg_sim_ctrl_t pause;
    memset(&pause, 0, sizeof pause);
    pause.op = SRMSG_SIM_CTRL_T_OP_PAUSE;
    pause.max_ticks = -1;
    send_ctrl(f, &pause);
    assert_int_equal(f->status.reset_seq, 15);
    assert_int_equal(f->status.reset_status, SRMSG_SIM_STATUS_T_RESET_OK);
    start_episode(f, &good);

    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_malformed - c0.n_malformed, 4 + 6);
    assert_int_equal(c1.n_reset, c0.n_reset + 2); /* 15, then 14 again */
    assert_int_equal(sim_plant_epoch(f->plant), 14);
    assert_int_equal(f->n_states, 1);
}

/* The paused status reports the world of the tick an OP_PAUSE names (max_ticks >= 0) exactly
 * as that tick's state reported it, else the latest tick's. */
static void paused_status_reports_the_asked_tick(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(21, 1);
    m.ball_x = 2.0;
    start_episode(f, &m);
    for (int64_t k = 0; k < 10; k++)
        send_cmd(f, k, 21, 1.0, 0.5, 0);
    assert_int_equal(f->n_states, 11);

    srmsg_sim_ctrl_t pause;
    memset(&pause, 0, sizeof pause);
    pause.op = SRMSG_SIM_CTRL_T_OP_PAUSE;
    pause.seq = 21;
    pause.max_ticks = -1;
    int before = f->n_status;
    send_ctrl(f, &pause);
    assert_int_equal(f->n_status, before + 1);
    assert_true(f->status.paused);
    assert_int_equal(f->status.epoch, 21);
    assert_int_equal(f->status.tick, 10);
    assert_int_equal(f->status.final_tick, 10); /* in lock-step: the last state sent */
    assert_true(f->status.robot_x == f->states[10].robot_x);

    pause.max_ticks = 4; /* again while paused: published again, for tick 4 */
    send_ctrl(f, &pause);
    assert_int_equal(f->n_status, before + 2);
    const srmsg_state_t *s4 = &f->states[4];
    assert_int_equal(f->status.final_tick, 4);
    assert_true(f->status.robot_x == s4->robot_x && f->status.robot_y == s4->robot_y &&
                f->status.robot_phi == s4->robot_phi && f->status.robot_v == s4->robot_v &&
                f->status.ball_x == s4->ball_x && f->status.ball_y == s4->ball_y);
    assert_true(f->status.robot_x != f->states[10].robot_x);

    pause.max_ticks = 1000; /* not (yet) a tick of this epoch: the latest */
    send_ctrl(f, &pause);
    assert_int_equal(f->status.final_tick, 10);
    assert_int_equal(f->n_states, 11); /* nothing advanced */
}

static void realtime_steps_with_the_wall_clock_and_brakes_without_commands(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(17, 0);
    m.robot_v = 1.0;
    m.ball_x = 2.0; /* not in the pocket */
    start_episode(f, &m);
    int start = f->n_states;
    pump(f);
    assert_int_equal(f->n_states, start); /* no time has passed */

    /* a command for any tick of this epoch is applied; each 10 ms of clock is one tick */
    send_cmd(f, 0, 17, 1.0, 0.0, 0);
    for (int k = 0; k < 4; k++) {
        f->clock += 0.01;
        pump(f);
    }
    assert_int_equal(f->n_states, start + 4);
    assert_near(last_state(f)->robot_v, 1.0, 0.01);

    /* no command for more than 5 periods: the watchdog brakes to zero */
    for (int k = 0; k < 100; k++) {
        f->clock += 0.01;
        pump(f);
    }
    assert_near(last_state(f)->robot_v, 0.0, 0.01);
    /* an unsolicited stop is applied in real time too (and does not count as ignored) */
    sim_plant_counters c0, c1;
    sim_plant_get_counters(f->plant, &c0);
    send_cmd(f, SRMSG_CMD_T_TICK_NONE, 3, 0.0, 0.0, SRMSG_CMD_T_FLAG_STOP);
    send_cmd(f, 5, 16, 1.0, 0.0, 0); /* another epoch: ignored */
    sim_plant_get_counters(f->plant, &c1);
    assert_int_equal(c1.n_cmd - c0.n_cmd, 1);
    assert_int_equal(c1.n_cmd_ignored - c0.n_cmd_ignored, 1);
}

/* Runs a lock-stepped episode and copies its states out. */
static int run_episode(fixture *f, const srmsg_sim_ctrl_t *reset, int n, srmsg_state_t *out)
{
    start_episode(f, reset);
    for (int64_t t = 0; t < n; t++)
        send_cmd(f, t, reset->seq, 0.5, t < n / 2 ? 0.0 : 0.8, 0);
    memcpy(out, f->states, sizeof(srmsg_state_t) * (size_t)f->n_states);
    return f->n_states;
}

static srmsg_state_t episode_a[64], episode_b[64];

static void episodes_over_lcm_are_deterministic(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(18, 1);
    assert_int_equal(run_episode(f, &m, 60, episode_a), 61);
    assert_int_equal(run_episode(f, &m, 60, episode_b), 61);
    assert_memory_equal(episode_a, episode_b, sizeof(srmsg_state_t) * 61);
}

static void sensor_noise_is_seeded(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t clean = reset_msg(19, 1);
    srmsg_sim_ctrl_t noisy = clean;
    noisy.sensor_noise = 0.01;
    run_episode(f, &clean, 40, episode_a);
    run_episode(f, &noisy, 40, episode_b);
    double sq = 0.0;
    for (int i = 1; i <= 40; i++) {
        const srmsg_state_t *c = &episode_a[i], *n = &episode_b[i];
        double e = n->robot_x - c->robot_x;
        sq += e * e;
        /* the noise is on the sensor only: the speed is untouched, and the ball, seen
         * from the robot, keeps its exact position relative to the robot */
        assert_near(n->robot_v, c->robot_v, 0.0);
        const double dphi = n->robot_phi - c->robot_phi;
        const double rx = c->ball_x - c->robot_x, ry = c->ball_y - c->robot_y;
        assert_near(n->ball_x - n->robot_x, cos(dphi) * rx - sin(dphi) * ry, 1e-9);
        assert_near(n->ball_y - n->robot_y, sin(dphi) * rx + cos(dphi) * ry, 1e-9);
    }
    double rms = sqrt(sq / 40.0);
    assert_true(rms > 0.004 && rms < 0.02);
    /* the same seed gives the same noise */
    static srmsg_state_t again[64];
    run_episode(f, &noisy, 40, again);
    assert_memory_equal(again, episode_b, sizeof(srmsg_state_t) * 41);
}

static void actuation_delay_applies_commands_late(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(20, 1);
    m.robot_v = 0.0;
    m.ball_x = 2.0;
    m.actuation_delay = 5;
    start_episode(f, &m);
    for (int64_t t = 0; t < 10; t++)
        send_cmd(f, t, 20, 1.0, 0.0, 0);
    /* ticks 1..5 ran the initial speed (0); the first command acts from tick 6 */
    assert_near(f->states[5].robot_v, 0.0, 1e-3);
    assert_true(f->states[7].robot_v > 0.01);
}

/* Spins the plant, then delivers what it published on a publish-only instance (memq queues
 * it for the subscribers of that instance, which the plant does not listen to). */
static void pump_split(sim_plant *p, lcm_t *out)
{
    for (int i = 0; i < 8; i++)
        assert_true(sim_plant_spin(p, 0.0) >= 0);
    for (int i = 0; i < 64 && lcm_handle_timeout(out, 0) > 0; i++)
        ;
}

/* A plant made for the guide robot simulates it, says so in every state, and refuses a
 * scenario for the roller robot. */
static void a_guide_plant_simulates_the_guide_robot(void **state)
{
    (void)state;
    static fixture g;
    memset(&g, 0, sizeof g);
    sim_plant_config cfg = fixture_config(&g);
    cfg.suffix = "_T";
    cfg.robot = SIM_ROBOT_GUIDE;
    g.plant = sim_plant_create(&cfg);
    assert_non_null(g.plant);
    g.lcm = sim_plant_lcm(g.plant);
    lcm_subscribe(g.lcm, "SR_STATE_T", on_state, &g);
    lcm_subscribe(g.lcm, "SR_SIM_STATUS_T", on_status, &g);
    srmsg_sim_ctrl_t m = reset_msg(3, 1);
    send_ctrl(&g, &m);
    assert_int_equal(g.status.reset_status, SRMSG_SIM_STATUS_T_RESET_WRONG_ROBOT);
    assert_int_equal(g.n_states, 0);
    m.robot = SRMSG_STATE_T_ROBOT_GUIDE;
    start_episode(&g, &m);
    assert_int_equal(last_state(&g)->robot, SRMSG_STATE_T_ROBOT_GUIDE);
    assert_int_equal(sim_soccer_get_params(sim_plant_world(g.plant))->robot, SIM_ROBOT_GUIDE);
    sim_plant_destroy(g.plant);
}

/* --lcm-state / --lcm-cmd: SR_STATE goes out and SR_CMD comes in on instances of their own
 * (distinct memq:// instances stand for distinct multicast ports); overrides equal to
 * lcm_url, or absent, share its instance. */
static void states_and_commands_on_their_own_instances(void **state)
{
    (void)state;
    static fixture g;
    memset(&g, 0, sizeof g);
    sim_plant_config cfg = fixture_config(&g);

    cfg.lcm_state_url = "memq://";
    cfg.lcm_cmd_url = NULL;
    sim_plant *same = sim_plant_create(&cfg);
    assert_non_null(same);
    assert_ptr_equal(sim_plant_state_lcm(same), sim_plant_lcm(same));
    assert_ptr_equal(sim_plant_cmd_lcm(same), sim_plant_lcm(same));
    sim_plant_destroy(same);

    cfg.lcm_state_url = "memq://?state";
    cfg.lcm_cmd_url = "memq://?cmd";
    sim_plant *p = sim_plant_create(&cfg);
    assert_non_null(p);
    lcm_t *bus = sim_plant_lcm(p), *st = sim_plant_state_lcm(p), *cmd = sim_plant_cmd_lcm(p);
    assert_true(bus != st && bus != cmd && st != cmd);
    static fixture on_bus; /* counts states that would (wrongly) come out on the bus */
    memset(&on_bus, 0, sizeof on_bus);
    lcm_subscribe(st, "SR_STATE", on_state, &g);
    lcm_subscribe(bus, "SR_STATE", on_state, &on_bus);

    srmsg_sim_ctrl_t m = reset_msg(30, 1);
    srmsg_sim_ctrl_t_publish(bus, "SR_SIM_CTRL", &m);
    pump_split(p, st);
    assert_int_equal(g.n_states, 1);
    assert_int_equal(g.states[0].tick, 0);
    assert_int_equal(g.states[0].epoch, 30);

    srmsg_cmd_t c;
    memset(&c, 0, sizeof c);
    c.epoch = 30;
    c.v = 0.5;
    /* a command on the bus is not listened to any more */
    srmsg_cmd_t_publish(bus, "SR_CMD", &c);
    pump_split(p, st);
    assert_int_equal(g.n_states, 1);
    for (int64_t t = 0; t < 5; t++) {
        c.tick = t;
        srmsg_cmd_t_publish(cmd, "SR_CMD", &c);
        pump_split(p, st);
    }
    assert_int_equal(g.n_states, 6);
    assert_int_equal(g.states[5].tick, 5);
    for (int i = 0; i < 64 && lcm_handle_timeout(bus, 0) > 0; i++)
        ;
    assert_int_equal(on_bus.n_states, 0);
    sim_plant_counters k;
    sim_plant_get_counters(p, &k);
    assert_int_equal(k.n_cmd, 5);
    assert_int_equal(k.n_state, 6);
    sim_plant_destroy(p);
}

/* A stop for the current tick holds it (await-plan: the planner plans): no stall however
 * long, as long as each ask, every SIM_PLANT_RESEND_MAX_S, is answered. */
static void a_held_tick_does_not_stall(void **state)
{
    fixture *f = *state;
    srmsg_sim_ctrl_t m = reset_msg(33, 1);
    start_episode(f, &m);
    send_cmd(f, 0, 33, 0.0, 0.0, SRMSG_CMD_T_FLAG_STOP);
    for (int k = 0; k < 100; k++) {   /* 2 s */
        const int n = f->n_states;
        f->clock += 0.02;
        pump(f);
        if (f->n_states > n)
            send_cmd(f, 0, 33, 0.0, 0.0, SRMSG_CMD_T_FLAG_STOP);
    }
    assert_false(sim_plant_paused(f->plant));
    assert_true(f->n_states > 1 + 30);  /* asked every 50 ms */
    assert_int_equal(last_state(f)->tick, 0);
    send_plain_cmd(f, 0, 33);
    assert_int_equal(last_state(f)->tick, 1);
    srmsg_sim_ctrl_t pause = m;
    pause.op = SRMSG_SIM_CTRL_T_OP_PAUSE;
    send_ctrl(f, &pause);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reset_publishes_tick_zero_of_its_epoch),
        cmocka_unit_test(lockstep_advances_only_on_the_matching_command),
        cmocka_unit_test(malformed_messages_are_counted_and_dropped),
        cmocka_unit_test(bad_resets_are_counted_and_ignored),
        cmocka_unit_test(pauses_after_max_ticks_and_on_request),
        cmocka_unit_test(paused_status_reports_the_asked_tick),
        cmocka_unit_test(status_is_published_at_1_hz),
        cmocka_unit_test(realtime_steps_with_the_wall_clock_and_brakes_without_commands),
        cmocka_unit_test(episodes_over_lcm_are_deterministic),
        cmocka_unit_test(sensor_noise_is_seeded),
        cmocka_unit_test(actuation_delay_applies_commands_late),
        cmocka_unit_test(lockstep_resends_late_states_and_reports_a_stall),
        cmocka_unit_test(a_held_tick_does_not_stall),
        cmocka_unit_test(quit_ends_the_loop),
        cmocka_unit_test(states_and_commands_on_their_own_instances),
        cmocka_unit_test(a_guide_plant_simulates_the_guide_robot),
    };
    /* one plant for the group: the tests run in order and share it */
    return cmocka_run_group_tests_name("sim_plant", tests, setup, teardown);
}
