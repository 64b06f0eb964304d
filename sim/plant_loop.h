/* The plant loop both simulators run (sr_sim: plant.h, sr_sim_arm: arm_plant.h): a world
 * behind the LCM protocol of docs/protocol.md. The loop owns what the two share: the
 * configuration and counters, the LCM instances and channel names, resets, epochs and pauses,
 * lock-step and real-time pacing, the watchdog, the 1 Hz SR_SIM_STATUS and spin/run. A domain
 * (sim_plant_domain) supplies the rest: its messages, its world and its safe stop. */
#ifndef SIM_PLANT_LOOP_H
#define SIM_PLANT_LOOP_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include <lcm/lcm.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SIM_PLANT_WATCHDOG_PERIODS 5 /* real time: the safe stop after this many periods
                                        without a command */
#define SIM_PLANT_MAX_SUFFIX 64

/* Lock-step over a lossy link (docs/protocol.md): the current tick's state is sent again
 * when its command is late, after twice the smoothed round trip (doubled at each resend
 * until a tick is answered without one), within these bounds. A tick that gets no answer
 * at all for SIM_PLANT_STALL_S, in which its state went out again at least
 * SIM_PLANT_STALL_RESENDS times, is reported at once (sim_status_t.stalled_tick) and the
 * resends go on: the session judges whether the episode is lost. The count keeps a
 * simulator that itself did not get the CPU for a while from reporting the moment it runs
 * again. A tick held by the runtime (a stop that answers it: the planner plans) is asked
 * about every SIM_PLANT_RESEND_MAX_S. */
#define SIM_PLANT_RESEND_MIN_S 0.002
#define SIM_PLANT_RESEND_MAX_S 0.030
#define SIM_PLANT_STALL_S 0.5
#define SIM_PLANT_STALL_RESENDS 10

/* Monotonic wall clock [s]; injected so tests can drive the real-time mode. */
typedef double (*sim_plant_clock_fn)(void *ctx);

typedef struct sim_plant_config {
    const char *lcm_url;   /* NULL: LCM's default */
    const char *lcm_state_url; /* where the state is published; NULL or equal to lcm_url:
                                  the lcm_url instance */
    const char *lcm_cmd_url;   /* where commands are subscribed; NULL or equal: likewise */
    const char *suffix;    /* appended to every channel name; NULL: none */
    int quiet;             /* no log lines on stderr */
    int robot;             /* soccer: the robot simulated (sim_soccer_robot), 0: roller */
    sim_plant_clock_fn clock; /* NULL: CLOCK_MONOTONIC */
    void *clock_ctx;
} sim_plant_config;

typedef struct sim_plant_counters {
    int64_t n_cmd;         /* commands applied */
    int64_t n_cmd_ignored; /* well-formed but for another tick/epoch, stops in lock-step,
                              or while paused */
    int64_t n_malformed;   /* failed to decode or validate (including bad resets), dropped */
    int64_t n_reset;       /* resets accepted */
    int64_t n_state;       /* states published (resends not included) */
    int64_t n_state_resent; /* lock-step: states sent again because their command was late */
    int64_t n_stall;       /* lock-step: episodes ended because a tick got no answer */
} sim_plant_counters;

/* Either plant: sim_plant_create (plant.h) makes the soccer one, sim_arm_plant_create
 * (arm_plant.h) the arm one; everything below serves both. */
typedef struct sim_plant sim_plant;

/* Also destroys the domain's world. NULL is ignored. */
void sim_plant_destroy(sim_plant *plant);

/* The plant's LCM instances, for in-process tests over memq://: the one of lcm_url (the
 * control channel in, the status out), the one the state is published on and the one
 * commands are received on (the first one unless lcm_state_url / lcm_cmd_url name another
 * URL). */
lcm_t *sim_plant_lcm(sim_plant *plant);
lcm_t *sim_plant_state_lcm(sim_plant *plant);
lcm_t *sim_plant_cmd_lcm(sim_plant *plant);

/* Waits up to timeout_s for one message and handles it, then does whatever is due: a
 * real-time tick (at most a few to catch up), the 1 Hz status. Returns 1 while running,
 * 0 once OP_QUIT was received, negative on an LCM error. */
int sim_plant_spin(sim_plant *plant, double timeout_s);

/* Spins until OP_QUIT or until *stop becomes non-zero (a signal handler sets it). */
int sim_plant_run(sim_plant *plant, volatile sig_atomic_t *stop);

void sim_plant_get_counters(const sim_plant *plant, sim_plant_counters *out);

/* The current episode. */
int32_t sim_plant_epoch(const sim_plant *plant);
int sim_plant_paused(const sim_plant *plant);

/* ---- for a domain (plant.c, arm_plant.c) ------------------------------------------------ */

/* The control operations; every domain's control message uses these values (the protocol's
 * OP_RESET, OP_PAUSE, OP_QUIT). */
#define SIM_PLANT_OP_RESET 1
#define SIM_PLANT_OP_PAUSE 2
#define SIM_PLANT_OP_QUIT 3

/* What the loop reads of a decoded control message. */
typedef struct sim_plant_ctrl {
    int op;            /* SIM_PLANT_OP_*, anything else is malformed */
    int32_t seq;       /* a reset's seq becomes the epoch */
    int lockstep;
    int64_t max_ticks; /* the loop pauses after this many ticks (0: no limit) */
} sim_plant_ctrl;

/* What the loop reads of a decoded command. */
typedef struct sim_plant_cmd {
    int64_t tick;  /* the tick of the state it answers */
    int32_t epoch;
    int stop;      /* an unsolicited stop (TICK_NONE) or FLAG_STOP */
} sim_plant_cmd;

/* The world as one state reported it (what sim_status_t carries): the soccer domain fills
 * the robot and ball, the arm q; the rest stays 0. */
typedef struct sim_plant_snapshot {
    int64_t tick; /* -1: none */
    double robot_x, robot_y, robot_phi, robot_v, ball_x, ball_y;
    double q[2];
} sim_plant_snapshot;

/* Ticks of the world the loop remembers for an OP_PAUSE that asks for a past one (the chain's
 * end tick; the lock-stepped plant runs on until the pause arrives). */
#define SIM_PLANT_HISTORY 4096

/* The domain's part; ctx is the domain's state (its world and whatever else it keeps),
 * which the loop allocates, zeroed, and frees. */
typedef struct sim_plant_domain {
    const char *name;        /* prefix of the log lines: the executable's name */
    const char *channel_tag; /* between a channel's name and the suffix: SR_CMD<tag><suffix> */
    double period;           /* one step of the world [s] */
    int64_t period_us;       /* the same in utime [us] */
    size_t ctx_size;

    /* Makes the world; 0, or -1 (destroy follows either way). */
    int (*init)(void *ctx, const sim_plant_config *cfg);

    /* Decodes a control message (exactly size bytes) and keeps it for reset; 0, or -1 when
     * malformed. */
    int (*decode_ctrl)(void *ctx, const void *data, uint32_t size, sim_plant_ctrl *out);
    /* Validates the reset last decoded and starts the world on it, with the command to apply
     * until the first one arrives. SIM_RESET_OK (0), or the SIM_RESET_* code (sim_reset.h)
     * of the refusal with *why the reason to log. */
    int (*reset)(void *ctx, const char **why);
    /* Decodes a command (exactly size bytes, finite) and keeps it for latch_cmd; 0, or -1
     * when malformed. */
    int (*decode_cmd)(void *ctx, const void *data, uint32_t size, sim_plant_cmd *out);
    /* Makes the command last decoded, or the safe stop if stop, the one to apply: in real
     * time until the next one, in lock-step for the one step it answers. */
    void (*latch_cmd)(void *ctx, int stop);
    /* One period with the latched command, or with the safe stop if stop (the watchdog). */
    void (*step)(void *ctx, int stop);
    /* The world's tick: periods stepped since the reset. */
    int64_t (*tick)(const void *ctx);
    /* Publishes the current state and fills *world with what it published; 0 when
     * published. */
    int (*publish_state)(void *ctx, lcm_t *lcm, const char *channel, int32_t epoch,
                         sim_plant_snapshot *world);
    /* Publishes the state last published again, byte for byte; 0 when published. */
    int (*republish_state)(void *ctx, lcm_t *lcm, const char *channel);
    /* Frees what init made (a world that init did not make is NULL). */
    void (*destroy)(void *ctx);
} sim_plant_domain;

/* Makes a plant of domain; NULL on failure (the world or LCM could not be made, the suffix
 * is longer than SIM_PLANT_MAX_SUFFIX). domain must outlive the plant. */
sim_plant *sim_plant_create_domain(const sim_plant_config *cfg, const sim_plant_domain *domain);

/* The domain's state once a reset was accepted; NULL before, or if plant is not of domain. */
const void *sim_plant_domain_ctx(const sim_plant *plant, const sim_plant_domain *domain);

#ifdef __cplusplus
}
#endif
#endif
