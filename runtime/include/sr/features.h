/* sr/features.h: feature transforms, from an action's parameters to the inputs of its model.
 *
 * An action model does not see raw parameters: it sees features that make the duration
 * easy to fit (Stulp et al., ICRA 2007, II.4). Each action type names one transform; a
 * domain adds its transforms here and nothing else changes. This C code is the one
 * definition: the offline toolchain calls it through ctypes (offline/seamless/learn/features.py)
 * to make its training rows, so training and run time cannot disagree.
 *
 * Pose-to-pose transform (goToPose, approachBall, dribbleBall), parameters
 * (x, y, phi, vtra, xg, yg, phig, vtrag):
 *   0  dist      distance from start to goal,                  sqrt(dx*dx + dy*dy) [m]
 *   1  a_goal    angle to the goal relative to the heading,   wrap(theta - phi) [rad]
 *   2  a_at_goal goal heading relative to the approach line,  wrap(phig - theta) [rad]
 *   3  vtra      start speed [m/s]
 *   4  vtrag     goal speed [m/s]
 * theta = atan2(dy, dx) is the approach direction; at zero distance there is none and
 * theta = phi (the robot turns on the spot). wrap() maps to (-pi, pi]. Left-right mirror
 * symmetry: reflecting the task about the start-goal line negates both angles and leaves
 * the duration unchanged, so the transform mirrors to a_goal >= 0 (and a_at_goal >= 0 when
 * a_goal is 0 or pi, where the mirror image is the same a_goal). Half the input space is
 * then learned from all the data.
 *
 * Lead-pose transforms (same parameters and features): the pose-to-pose transform of the
 * start and a "lead pose", the goal moved back by a lead distance L along phig. The soccer
 * controllers plan to such a pose and then drive straight in (docs/runtime.md; their leads
 * are 0.5 m and 0.3 m), so the duration is closer to piecewise linear in these features.
 * One kind per lead:
 *   LEAD_POSE_50CM      L = 0.5 m
 *   LEAD_POSE_30CM      L = 0.3 m
 * Training chooses each action's transform by cross-validation (docs/models.md).
 *
 * Planned transforms (same parameters): the LEAD_POSE_50CM features and one more,
 *   5  t_plan    the controller's own estimate of the action's time, sr_actions_path_time
 *                (sr/actions.h) with the default configuration [s]
 * One kind per soccer action, as the estimate plans with that action's limits and lead:
 *   PLANNED_GOTO_POSE, PLANNED_APPROACH_BALL, PLANNED_DRIBBLE_BALL
 * The estimate carries the path geometry (which Dubins word, how much turning at which
 * speed) that the tree otherwise has to approximate from the pose features. It uses libm
 * (not the tables below) and mirrors to within rounding, not bit for bit. It costs about
 * 20 predictions (make bench-models).
 *
 * Reach transform (the arm's reach action), parameters (q0 pan, q0 tilt, v0 pan, v0 tilt,
 * q1 pan, q1 tilt, v1 pan, v1 tilt):
 *   0, 1  d_pan, d_tilt    distance to go per joint, |q1_j - q0_j| [rad]
 *   2, 3  u0_pan, u0_tilt  start velocity along the motion, s_j v0_j [rad/s]
 *   4, 5  u1_pan, u1_tilt  way-point velocity along the motion, s_j v1_j [rad/s]
 *   6     d_max            max(d_pan, d_tilt): the slower joint sets a synchronised
 *                          ramp's duration (docs/reach.md)
 * with s_j = -1 when q1_j < q0_j, else +1. Mirror symmetry again: a joint moved the other
 * way with its velocities negated takes as long.
 *
 * atan2, cos and sin here are the transform's own (transform.h: a table and a polynomial
 * each, within 3 ulp of the exact functions; glibc's only for headings beyond 2^16 rad or
 * infinite distances), so that the runtime and the Python reference of
 * test/python/test_features.py agree bit for bit and a transform takes no libm call. */
#ifndef SR_FEATURES_H
#define SR_FEATURES_H

#include <stdint.h>

#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SR_FEATURES_MAX 8 /* most features of any transform */

/* Transform ids. Stable: generated model tables store them (append, never renumber). */
typedef enum {
    SR_FEATURES_POSE_TO_POSE = 1,
    SR_FEATURES_LEAD_POSE_50CM = 2,
    SR_FEATURES_LEAD_POSE_30CM = 3,
    SR_FEATURES_REACH = 4,
    SR_FEATURES_PLANNED_GOTO_POSE = 5,
    SR_FEATURES_PLANNED_APPROACH_BALL = 6,
    SR_FEATURES_PLANNED_DRIBBLE_BALL = 7
} sr_features_kind;

enum {
    SR_FEATURES_P2P_DIST = 0,
    SR_FEATURES_P2P_A_GOAL,
    SR_FEATURES_P2P_A_AT_GOAL,
    SR_FEATURES_P2P_VTRA,
    SR_FEATURES_P2P_VTRAG,
    SR_FEATURES_P2P_N,
    SR_FEATURES_PLANNED_T_PLAN = SR_FEATURES_P2P_N,
    SR_FEATURES_PLANNED_N
};
#define SR_FEATURES_P2P_N_PARAMS 8

enum {
    SR_FEATURES_REACH_D_PAN = 0,
    SR_FEATURES_REACH_D_TILT,
    SR_FEATURES_REACH_U0_PAN,
    SR_FEATURES_REACH_U0_TILT,
    SR_FEATURES_REACH_U1_PAN,
    SR_FEATURES_REACH_U1_TILT,
    SR_FEATURES_REACH_D_MAX,
    SR_FEATURES_REACH_N
};
#define SR_FEATURES_REACH_N_PARAMS 8

/* Features a transform makes, parameters it takes; 0 for an unknown kind. */
int32_t sr_features_count(int32_t kind);
int32_t sr_features_n_params(int32_t kind);

/* "pose_to_pose", "lead_pose_50cm", "lead_pose_30cm", "reach", "planned_goto_pose",
 * "planned_approach_ball", "planned_dribble_ball"; "unknown" otherwise. */
const char *sr_features_name(int32_t kind);

/* Writes the sr_features_count(kind) features of params[0..n_params-1] to out[].
 * SR_E_ARG: null pointer or unknown kind; SR_E_PARAM_COUNT: n_params differs from the
 * kind's; SR_E_NOT_FINITE: a parameter is NaN or infinite (out is untouched). */
sr_status sr_features_compute(int32_t kind, const double *params, int32_t n_params,
                              double out[SR_FEATURES_MAX]);

/* The angle wrap of the transforms, exposed for the parity tests: a finite angle mapped to
 * (-pi, pi], exactly (fmod is exact; the corrections are exact by Sterbenz's lemma). */
double sr_features_wrap(double a);

#ifdef __cplusplus
}
#endif
#endif /* SR_FEATURES_H */
