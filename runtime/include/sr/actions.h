/* sr/actions.h: the executable actions of the soccer domain, as closed-loop controllers.
 *
 * Each action is parameterised as in Stulp et al. (ICRA 2007): a start (x, y, phi, vtra)
 * and a goal (xg, yg, phig, vtrag). For goToPose (x, y) is the robot centre; for
 * approachBall and dribbleBall it is the dribbler point, SR_DRIBBLER_OFFSET ahead of the
 * centre, where the held ball's centre is. phi is the robot's heading, vtra its speed.
 *
 * A controller is started once (sr_actions_start) and then stepped once per control period
 * (sr_actions_step): the step first checks the post-condition on the measured state, and
 * only if it does not hold computes a command. Steps take bounded time, allocate nothing
 * and read no clock: the executor owns the time limit. Equations: docs/runtime.md. */
#ifndef SR_ACTIONS_H
#define SR_ACTIONS_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/config.h"
#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Every action type of the runtime; values equal action_t.ACTION_* (checked in the bridge).
 * The soccer controllers are here; the arm's reach (8 parameters, docs/reach.md) is run by
 * sr/arm_exec.h on sr/reach.h's controller. */
typedef enum {
    SR_ACTIONS_GOTO_POSE = 1,
    SR_ACTIONS_APPROACH_BALL = 2,
    SR_ACTIONS_DRIBBLE_BALL = 3,
    SR_ACTIONS_REACH = 4
} sr_actions_type;

/* Parameter order of every soccer action; 0..3 are the start, 4..7 the goal. */
enum {
    SR_ACTIONS_P_X = 0,
    SR_ACTIONS_P_Y,
    SR_ACTIONS_P_PHI,
    SR_ACTIONS_P_VTRA,
    SR_ACTIONS_P_XG,
    SR_ACTIONS_P_YG,
    SR_ACTIONS_P_PHIG,
    SR_ACTIONS_P_VTRAG,
    SR_ACTIONS_N_PARAMS
};
#define SR_ACTIONS_N_START 4

/* Measured state of the robot and the ball, in the field frame. */
typedef struct {
    double x, y;        /* robot centre [m] */
    double phi;         /* heading [rad] */
    double v;           /* speed along the heading [m/s] */
    double omega;       /* yaw rate [rad/s] */
    double ball_x, ball_y;
    bool ball_held;     /* dribbler sensor */
} sr_actions_state_t;

/* Motor command: forward speed (never negative) and yaw rate. */
typedef struct {
    double v, omega;
} sr_actions_cmd_t;

/* The phase of a controller, re-chosen each step (docs/runtime.md). */
typedef enum {
    SR_ACTIONS_PHASE_PLAN = 0,    /* fastest forward path to the pre-pose behind the goal */
    SR_ACTIONS_PHASE_FINAL,       /* straight final approach along phig (into the ball) */
    SR_ACTIONS_PHASE_BACKOFF      /* approachBall from beside the ball: straight away first */
} sr_actions_phase;

/* A running controller. Fields are read-only for the application. */
typedef struct {
    const sr_config_t *cfg;   /* validated; must outlive the controller */
    sr_actions_type type;
    double goal[4];           /* xg, yg, phig, vtrag of the reference point */
    sr_actions_cmd_t last;    /* previous command: the acceleration limits act on it */
    sr_actions_phase phase;
    int plan_word;            /* PLAN: the Dubins word followed, -1: none (no path) */
    int plan_radius;          /* ... its radius index */
    double path_start[3];     /* ... the path followed: start pose (x, y, phi), */
    double path_len[3];       /* segment lengths [m], */
    double path_kappa[3];     /* segment curvatures [1/m], */
    double path_s;            /* and how far along it the robot is [m] */
    int32_t lost_steps;       /* dribbleBall: consecutive steps without the ball */
    int32_t seat_steps;       /* dribbleBall: consecutive steps with the ball seated */
    double backoff_dir;       /* BACKOFF: +1 forwards, -1 in reverse */
    bool checked;             /* approachBall: the first step's checks of the ball are done */
} sr_actions_t;

/* Any action type above (a chain may hold it: sr_chain_validate). */
bool sr_actions_type_known(int32_t type);

/* The soccer actions, the ones whose controllers are here (sr_exec runs them). */
bool sr_actions_type_soccer(int32_t type);

/* Parameters a type takes (SR_ACTIONS_N_PARAMS; SR_REACH_N_PARAMS = 8 for reach), 0 for an
 * unknown type. */
int32_t sr_actions_n_params(int32_t type);

/* "goToPose", "approachBall", "dribbleBall", "reach"; "unknown" otherwise. */
const char *sr_actions_name(int32_t type);

/* True for the speed parameters (vtra, vtrag), the ones the default fill takes at the top. */
bool sr_actions_param_is_speed(int32_t index);

/* True for the parameters of a soccer action that are headings (phi, phig): angles the
 * refiner may wrap around (sr/refine.h). False for every other type and index. */
bool sr_actions_param_is_heading(int32_t type, int32_t index);

/* The start parameters (x, y, phi, vtra) of a soccer action of this type in state *s
 * (SR_E_ACTION_TYPE for any other type). */
sr_status sr_actions_start_params(int32_t type, const sr_actions_state_t *s,
                                  double start[SR_ACTIONS_N_START]);

/* Starts a soccer controller towards params[4..7] (SR_E_ACTION_TYPE for any other type).
 * prev is the command in force (the previous action's last one, or the measured motion), so
 * a hand-over is continuous. */
sr_status sr_actions_start(sr_actions_t *a, const sr_config_t *cfg, int32_t type,
                           const double params[SR_ACTIONS_N_PARAMS],
                           const sr_actions_cmd_t *prev);

/* The controller's own estimate of a soccer action's duration from its parameters alone:
 * the fastest of the six Dubins words at the tightest turning radius from the start to the
 * pre-pose, timed by the speed profile the planner ranks its paths with (plus the lead),
 * without the ball check and without the final approach's corrections. It is what the
 * controller would plan at its first step from rest at those parameters, so it carries the
 * path geometry a model tree otherwise has to learn from the pose features (docs/
 * refinement.md, "What the models miss"); the planned feature transforms (sr/features.h)
 * carry it. It costs many predictions' time (docs/refinement.md, make bench-models), so the
 * shipped models do without it. cfg NULL: the default configuration.
 * SR_E_ACTION_TYPE for a type that is not soccer, SR_E_NOT_FINITE for a NaN or infinite
 * parameter, SR_E_ARG for a null params or seconds. */
sr_status sr_actions_path_time(const sr_config_t *cfg, int32_t type,
                               const double params[SR_ACTIONS_N_PARAMS], double *seconds);

/* One control period. SR_DONE: the post-condition holds in *s and *cmd is untouched;
 * SR_OK: *cmd is the command; SR_E_BALL_LOST (dribbleBall): the ball left the dribbler
 * for cfg->dribble.lost_time, *cmd is zero; SR_E_BALL_TOO_CLOSE (approachBall, first step):
 * the ball starts in the dribbler off phig or vtrag, *cmd is zero. */
sr_status sr_actions_step(sr_actions_t *a, const sr_actions_state_t *s, sr_actions_cmd_t *cmd);

/* The post-condition alone (see docs/runtime.md for the tolerances). */
bool sr_actions_post(const sr_actions_t *a, const sr_actions_state_t *s);

#ifdef __cplusplus
}
#endif
#endif /* SR_ACTIONS_H */
