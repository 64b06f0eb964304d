/* sr/config.h: every capacity and every default of the runtime, in one place.
 *
 * Capacities are compile-time constants (no heap: every array in the runtime is sized by
 * them). Physical limits, tolerances and gains are defaults for sr_config_t, which the
 * application may change between sr_config_default() and sr_config_validate(). Values
 * marked "provisional" are to be replaced by measurements from the simulator's physics. */
#ifndef SR_CONFIG_H
#define SR_CONFIG_H

#include <stdint.h>

#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- capacities ---------------------------------------------------------------------- */
#define SR_MAX_ACTIONS 8            /* actions in a chain (chain_t.actions[8]) */
#define SR_MAX_PARAMS_PER_ACTION 8  /* parameters of one action (action_t.value[8]) */
#define SR_MAX_VALUES (SR_MAX_ACTIONS * SR_MAX_PARAMS_PER_ACTION) /* distinct ids in a chain */
#define SR_MAX_FREE_PARAMS 16       /* distinct free ids in a chain: the refinement's dimension */
#define SR_ACTION_NAME_MAX 16       /* longest action name, with its terminating NUL */

/* ---- timing -------------------------------------------------------------------------- */
#define SR_CONTROL_PERIOD_US 10000          /* dt = 10 ms, 100 Hz (docs/protocol.md) */
#define SR_CONTROL_PERIOD_S 0.01
#define SR_ACTION_TIME_LIMIT_S 30.0         /* an action still running after this fails */
/* Bridge: no state for 1.5 periods (one state missed, plus jitter) -> stop. With the bridge
 * polled every half period the stop goes out within two control periods of the last state. */
#define SR_STALE_US 15000
#define SR_BRIDGE_POLL_US (SR_CONTROL_PERIOD_US / 2)

/* ---- the soccer robots (docs/dribbler.md) ------------------------------------------- *
 * Both share the chassis, the drive and the geometry below; they hold the ball differently,
 * so their dribbling limits differ. The ids are state_t.ROBOT_* (the bridge checks them). */
typedef enum {
    SR_ROBOT_ROLLER = 1,        /* a driven roller: brakes and turns with the ball */
    SR_ROBOT_GUIDE = 2          /* the paper's robot: a passive concave ball guide */
} sr_robot_id;

/* ---- soccer geometry (docs/protocol.md) ---------------------------------------------- */
#define SR_DRIBBLER_OFFSET 0.34     /* held-ball centre ahead of the robot centre [m] */
#define SR_BALL_RADIUS 0.11         /* FIFA size 5 [m] */
#define SR_ROBOT_LENGTH 0.45        /* along the heading [m] */
#define SR_ROBOT_WIDTH 0.36         /* [m] */
#define SR_ROBOT_TRACK 0.33         /* wheel separation [m] */

/* ---- robot limits -------------------------------------------------------------------- */
#define SR_ROBOT_V_MAX 2.0          /* top speed, also the top wheel rim speed [m/s] */
#define SR_ROBOT_OMEGA_MAX 4.0      /* yaw rate [rad/s] */
#define SR_ROBOT_ACCEL_MAX 1.5      /* [m/s^2] (the firmware ramps each wheel at 2.5) */
#define SR_ROBOT_DECEL_MAX 2.0      /* [m/s^2] */
#define SR_ROBOT_ALPHA_MAX 10.0     /* yaw acceleration [rad/s^2] (firmware: <= 15) */
#define SR_ROBOT_WHEEL_ACCEL 2.5    /* the firmware's ramp of each wheel's rim speed [m/s^2] */
#define SR_ROBOT_LAT_ACCEL_MAX 2.0  /* v * omega on planned arcs: v <= sqrt(a_lat R) [m/s^2] */

/* ---- dribbling limits --------------------------------------------------------------- *
 * The simulator's dribbler, measured by `make sim-measure` (the figures: docs/dribbler.md,
 * and docs/runtime.md "dribbleBall" beside each default), holds the ball only within
 * limits that depend on how the robot turns and brakes. The defaults keep a margin below
 * those figures and follow the kinematic study the project relies on (speed falling
 * linearly with the turn rate from aligned to turning). */
#define SR_DRIBBLE_V_ALIGNED 1.0    /* top speed with the ball, driving straight [m/s] */
#define SR_DRIBBLE_V_TURNING 0.3    /* top speed with the ball at the turn-rate limit [m/s] */
#define SR_DRIBBLE_OMEGA_MAX 1.0    /* yaw rate with the ball, below the sustained one [rad/s] */
#define SR_DRIBBLE_OMEGA_SPIN 0.6   /* yaw rate with the ball, turning in place [rad/s] */
#define SR_DRIBBLE_ALPHA_MAX 2.0    /* yaw acceleration with the ball, ramped [rad/s^2] */
#define SR_DRIBBLE_ACCEL_MAX 1.0    /* speeding up with the ball (the plate pushes it) [m/s^2] */
#define SR_DRIBBLE_DECEL_MAX 1.0    /* braking with the ball, below what braking into a turn
                                       holds [m/s^2] */
#define SR_DRIBBLE_R_MIN 0.3        /* tightest planned arc: v_turning / omega_max [m] */
#define SR_DRIBBLE_R_MAX 2.0        /* widest planned arc [m] */
#define SR_DRIBBLE_LEAD 0.3         /* straight run into the goal pose [m] */
#define SR_DRIBBLE_LOOKAHEAD 0.30   /* curvature averaged over v * this [s] */
#define SR_DRIBBLE_TURN_V_FLOOR 0.0 /* a curve's speed cap at least this: none, the roller
                                       turns tighter when slower [m/s] */
#define SR_DRIBBLE_LOST_S 0.5       /* ball out of the dribbler this long: dribbleBall fails */
/* Seating the ball. approachBall hands over when the ball centre is within the capture
 * radius, ahead of the pocket; the roller pulls it back onto the plate if the robot neither
 * brakes nor turns hard meanwhile. Turning at the held-ball rate before that lost most of
 * the balls lost in babbling, stuck against a guide post, and so did an off-centre
 * hand-over even at a slow turn (docs/runtime.md "Seating the ball" gives the figures and
 * the babbling run). So until the ball has sat on the plate for SEAT_S, the robot steers the
 * pocket under the ball (yaw rate SEAT_K times the ball's bearing, at most SEAT_OMEGA),
 * brakes at SEAT_DECEL at most and keeps driving into a ball ahead of the pocket at SEAT_V. */
#define SR_DRIBBLE_SEAT_TOL 0.004   /* ball centre this close to the dribbler point: seated [m] */
#define SR_DRIBBLE_SEAT_S 0.15      /* ... for this long: turning at the held-ball rate [s] */
#define SR_DRIBBLE_SEAT_OMEGA 0.3   /* yaw rate until then [rad/s] ... */
#define SR_DRIBBLE_SEAT_K 5.0       /* ... SEAT_K x the bearing of the ball from the heading [1/s] */
#define SR_DRIBBLE_SEAT_DECEL 0.3   /* braking until then [m/s^2] */
#define SR_DRIBBLE_SEAT_V 0.2       /* speed into a ball ahead of the pocket, at least; and
                                       no faster than this or the hand-over speed [m/s] */

/* ---- the guide robot's dribbling limits ------------------------------------------------ *
 * `make sim-measure` (docs/dribbler.md, "The paper's robot"): with nothing pulling the ball
 * back, it holds the ball braking at 0.5 m/s^2 and turning at 0.25 to 0.375 rad/s up to
 * 1 m/s (0.125 at 1.5 and 2 m/s), and not at all turning in place. The defaults keep a
 * margin below those figures; every other dribbling limit is the roller robot's. */
#define SR_GUIDE_DRIBBLE_OMEGA_MAX 0.20 /* yaw rate with the ball, moving [rad/s] */
#define SR_GUIDE_DRIBBLE_OMEGA_SPIN 0.02 /* ... at a standstill: next to none [rad/s] */
#define SR_GUIDE_DRIBBLE_ALPHA_MAX 1.0  /* yaw acceleration with the ball [rad/s^2] */
#define SR_GUIDE_DRIBBLE_DECEL_MAX 0.40 /* braking with the ball [m/s^2] */
#define SR_GUIDE_DRIBBLE_R_MIN 1.5      /* tightest planned arc: v_turning / omega_max [m] */
#define SR_GUIDE_DRIBBLE_R_MAX 5.0      /* widest planned arc: v_aligned / omega_max [m] */
/* Slowing down does not tighten the guide robot's turn (it holds next to none at a
 * standstill): a curve tighter than it can follow is driven at v_turning, and wider. */
#define SR_GUIDE_DRIBBLE_TURN_V_FLOOR 0.3 /* [m/s] */
#define SR_GUIDE_DRIBBLE_SEAT_OMEGA 0.02 /* yaw rate until the ball is seated [rad/s] */
#define SR_GUIDE_APPROACH_SETTLE_DECEL 0.3 /* the last metres into the ball [m/s^2] */
/* Turning at 0.2 rad/s, a dribble whose path turns a full circle takes 31 s for the turns
 * alone; the worst path of the dribble's domain turns about 2 pi and runs 6 m besides. */
#define SR_GUIDE_ACTION_TIME_LIMIT_S 60.0 /* an action still running after this fails [s] */

/* ---- post-condition tolerances ------------------------------------------------------- */
#define SR_TOL_POS 0.05             /* reference point within this of the goal [m] */
#define SR_TOL_PHI 0.10             /* heading within this of phig [rad] */
#define SR_TOL_V 0.10               /* speed within this of vtrag [m/s] */
#define SR_CAPTURE_RADIUS 0.05      /* ball centre this close to the dribbler point: held [m] */

/* ---- path planner and pose tracker (see docs/runtime.md) ----------------------------- */
#define SR_PATH_N_RADII 4           /* turning radii tried per tick, geometric r_min..r_max */
#define SR_PATH_N_WORDS 6           /* Dubins words LSL RSR LSR RSL RLR LRL */
#define SR_PATH_MAX_SAMPLES 256     /* collision samples per candidate path (bounds the time) */
#define SR_PATH_SAMPLE_STEP 0.04    /* ... spaced at most this far apart [m] */
#define SR_PATH_BRAKE_MARGIN 0.8    /* profiles brake at this fraction of decel (room for lag) */
#define SR_PATH_RAMP_HEADING 0.5    /* arcs: omega^2 / alpha <= this (ramping costs little) [rad] */
#define SR_POSE_R_MIN 0.2           /* tightest planned arc (v <= 0.45 m/s on it) [m] */
#define SR_POSE_R_MAX 1.6           /* widest planned arc (v <= 1.79 m/s on it) [m] */
#define SR_POSE_LEAD 0.50           /* goToPose: straight run into the goal pose [m] */
#define SR_POSE_LOOKAHEAD 0.15      /* curvature averaged over v * this [s] ... */
#define SR_POSE_LOOKAHEAD_MIN 0.05  /* ... but at least this far [m] */
#define SR_POSE_TRACK_DIST 0.35     /* path following: offsets decay over about this [m] */
#define SR_POSE_REPLAN_DIST 0.25    /* off the path by more than this: a new path [m] */
#define SR_POSE_REPLAN_PHI 0.80     /* ... or heading off by more than this [rad] */
#define SR_POSE_HYST_TIME 0.15      /* a new path must be this much faster to replace ... [s] */
#define SR_POSE_HYST_FRAC 0.05      /* ... plus this fraction of the plan's time */
#define SR_POSE_K_PHI 3.0           /* heading gain turning on the spot in the goal disc [1/s] */
#define SR_POSE_V_MIN 0.05          /* creep speed: the controller never stalls short [m/s] */

/* ---- approachBall geometry ----------------------------------------------------------- */
#define SR_APPROACH_LEAD 0.50       /* length of the straight final approach [m] */
#define SR_APPROACH_CORRIDOR 0.06   /* funnel behind the goal that starts the final approach
                                       (all three actions): lateral offset ... [m] */
#define SR_APPROACH_FUNNEL 0.30     /* ... plus this per metre farther behind [m/m] ... */
#define SR_APPROACH_FUNNEL_MAX 0.20 /* ... up to this [m] */
#define SR_APPROACH_CORRIDOR_PHI 0.35 /* ... and heading error [rad] */
#define SR_APPROACH_MARGIN 0.05     /* least gap between body and ball on a planned path [m] */
#define SR_APPROACH_SETTLE 0.30   /* the last metres into the ball brake at the settle rate [m] */
#define SR_APPROACH_SETTLE_DECEL 0.5 /* ... this gently, so the pocket is not braking hard [m/s^2] */
/* A ball starting this close to the body: drive straight away from it first (issue 13). */
#define SR_APPROACH_BACKOFF_GAP 0.10  /* start gap below which approachBall backs off [m] */
#define SR_APPROACH_BACKOFF_CLEAR 0.25 /* ... until the gap is this wide, then stops [m] */
#define SR_APPROACH_BACKOFF_V 0.5     /* ... at this speed, forwards or in reverse [m/s] */

_Static_assert(SR_PATH_N_RADII >= 1 && SR_PATH_N_RADII <= 8, "radii tried per tick");
_Static_assert(SR_PATH_MAX_SAMPLES >= 16, "collision samples per path");

typedef struct {
    double v_max, omega_max, accel_max, decel_max, alpha_max, lat_accel_max, track;
    double wheel_accel;
} sr_config_robot_t;

typedef struct {
    double v_aligned, v_turning, omega_max, accel_max, lost_time;
    double omega_spin, alpha_max, decel_max, r_min, r_max, lead, lookahead, turn_v_floor;
    double seat_tol, seat_time, seat_omega, seat_k, seat_decel, seat_v;
} sr_config_dribble_t;

typedef struct {
    double pos, phi, v, capture_radius;
} sr_config_tol_t;

typedef struct {
    double k_phi, v_min;
    double r_min, r_max, lead, lookahead, lookahead_min, hyst_time, hyst_frac;
    double track_dist, replan_dist, replan_phi;
} sr_config_pose_t;

typedef struct {
    double lead, corridor, corridor_phi, margin, settle;
    double settle_decel, funnel, funnel_max;
} sr_config_approach_t;

/* Run-time configuration of the controllers and the executor. */
typedef struct {
    int32_t soccer_robot;       /* sr_robot_id these limits are for */
    double dt;                  /* control period [s] */
    double action_time_limit;   /* [s] */
    sr_config_robot_t robot;
    sr_config_dribble_t dribble;
    sr_config_tol_t tol;
    sr_config_pose_t pose;
    sr_config_approach_t approach;
} sr_config_t;

/* Fills *cfg with the defaults above: the roller robot's. */
sr_status sr_config_default(sr_config_t *cfg);

/* Fills *cfg with the defaults of a soccer robot (sr_robot_id); SR_E_ROBOT, *cfg untouched,
 * for another value. */
sr_status sr_config_for_robot(sr_config_t *cfg, int32_t robot);

/* "roller", "guide"; NULL for another id. */
const char *sr_robot_name(int32_t robot);

/* The id of a robot's name; 0 for any other name (or NULL). */
int32_t sr_robot_from_name(const char *name);

/* SR_OK, or SR_E_CONFIG if a value is not finite, not positive where it must be, a dribbling
 * limit exceeds the robot's, a range of radii is empty, or a tolerance cannot be met. */
sr_status sr_config_validate(const sr_config_t *cfg);

#ifdef __cplusplus
}
#endif
#endif /* SR_CONFIG_H */
