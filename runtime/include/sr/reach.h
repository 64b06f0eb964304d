/* sr/reach.h: the reach action of the manipulation domain (Stulp et al. ICRA 2007, IV.B).
 *
 * A 2-joint arm (joint 0 pan, joint 1 tilt; docs/arm_kinematics.md) moves from one joint-space
 * way-point to the next along a ramp (trapezoidal) velocity profile per joint, tracked by a
 * PID controller with feed-forward that commands joint torques once per control period.
 * Per joint the profile is parameterised as in the paper: initial position and velocity,
 * cruise velocity, final position and velocity, acceleration. The joints are synchronised:
 * the slower one sets the duration, the other cruises slower so both arrive together.
 * Equations, figures and the choices made: docs/reach.md.
 *
 * Lifecycle: sr_reach_config_default -> (edit) -> sr_reach_config_validate, then per segment
 * sr_reach_start (plans the profile, may reject it) and sr_reach_step once per control period.
 * Starting from a chain, sr_reach_clip_v1 first lowers a way-point velocity v1 that the ramp
 * cannot honour (the arm executor does).
 * No heap, bounded time, no clock: the step is given dt. */
#ifndef SR_REACH_H
#define SR_REACH_H

#include <stdbool.h>
#include <stdint.h>

#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SR_REACH_N_JOINTS 2
#define SR_REACH_PAN 0
#define SR_REACH_TILT 1

/* ---- defaults (docs/reach.md gives the sources) --------------------------------------- */
#define SR_REACH_PAN_LO (-2.9)       /* joint limits [rad]: inside the sim's +-170 deg stops */
#define SR_REACH_PAN_HI 2.9
#define SR_REACH_TILT_LO (-1.4)      /* the tilt range of sr/arm_kin.h */
#define SR_REACH_TILT_HI 1.4
#define SR_REACH_V_MAX 1.5           /* |qdot| [rad/s]: the module's 2.0 less a margin */
#define SR_REACH_A_MAX 5.0           /* |qddot| [rad/s^2] */
#define SR_REACH_V_CRUISE 1.2        /* cruise speed of the 8-parameter action [rad/s] */
#define SR_REACH_ACCEL 4.0           /* ramp acceleration of the 8-parameter action [rad/s^2] */
#define SR_REACH_TORQUE_MAX 20.0     /* |torque| [N m]: the wrist module's 20.1 */
#define SR_REACH_PAN_INERTIA 0.0045  /* pan inertia that does not turn with the tilt [kg m^2] */
#define SR_REACH_PAN_LINK_INERTIA 0.5735 /* ... plus this times cos^2(q_tilt) [kg m^2] */
#define SR_REACH_TILT_INERTIA 0.575  /* the link about the tilt axis [kg m^2] */
#define SR_REACH_VISCOUS 0.5         /* gear friction [N m s/rad] */
#define SR_REACH_GRAVITY_TORQUE 11.0 /* m g c of the link: gravity torque with the arm level [N m] */
#define SR_REACH_KP 432.0            /* PID gains in acceleration units (scaled by the model */
#define SR_REACH_KD 36.0             /* inertia): (s + 12)^3, [1/s^2], [1/s], [1/s^3] */
#define SR_REACH_KI 1728.0
#define SR_REACH_I_MAX 4.0           /* |ki * integral| at most this [rad/s^2] (anti-windup) */
#define SR_REACH_TOL_Q 0.02          /* post-condition: |q - q1| [rad] ... */
#define SR_REACH_TOL_V 0.10          /* ... and |qdot - v1| [rad/s], on both joints */
#define SR_REACH_OVERRUN_S 1.0       /* not done this long after the profile ended: timeout */

/* Arm limits and model. Arrays are indexed by joint. */
typedef struct {
    double q_lo[SR_REACH_N_JOINTS], q_hi[SR_REACH_N_JOINTS]; /* way-points within [lo, hi] */
    double v_max[SR_REACH_N_JOINTS];      /* |v0|, |vc|, |v1| at most this [rad/s] */
    double a_max[SR_REACH_N_JOINTS];      /* |a| at most this [rad/s^2] */
    double v_cruise[SR_REACH_N_JOINTS];   /* cruise speed of sr_reach_segment_from_params */
    double accel[SR_REACH_N_JOINTS];      /* acceleration of sr_reach_segment_from_params */
    double torque_max[SR_REACH_N_JOINTS]; /* commands are clipped to +-this [N m] */
    /* Model: J_pan = pan_inertia + pan_link_inertia cos^2(q_tilt), J_tilt = tilt_inertia;
     * viscous friction; gravity torque on the tilt, gravity_torque cos(q_tilt). */
    double pan_inertia, pan_link_inertia, tilt_inertia;
    double viscous[SR_REACH_N_JOINTS];
    double gravity_torque;
    double kp, kd, ki;                    /* per joint the same, acceleration units */
    double i_max;                         /* bound on |ki * integral| [rad/s^2] */
    double tol_q, tol_v;                  /* post-condition */
    double overrun;                       /* [s] */
} sr_reach_config_t;

sr_status sr_reach_config_default(sr_reach_config_t *cfg);

/* SR_OK, or SR_E_CONFIG if a value is not finite, not positive where it must be, a joint
 * range is empty, the cruise or ramp defaults exceed the limits, the torque cannot hold the
 * level arm, or tol_q is so tight that a joint passing q1 at v_max could step over the
 * window in one control period (2 tol_q < v_max * SR_CONTROL_PERIOD_S). */
sr_status sr_reach_config_validate(const sr_reach_config_t *cfg);

/* One way-point segment, the paper's parameters per joint. vc and a are magnitudes (> 0);
 * v0, v1 are signed and may point either way. */
typedef struct {
    double q0[SR_REACH_N_JOINTS], v0[SR_REACH_N_JOINTS];
    double vc[SR_REACH_N_JOINTS];
    double q1[SR_REACH_N_JOINTS], v1[SR_REACH_N_JOINTS];
    double a[SR_REACH_N_JOINTS];
} sr_reach_segment_t;

/* The executor's action takes at most SR_MAX_PARAMS_PER_ACTION (8) parameters: the start
 * (0..3, bound from the measured state like the soccer actions' start) and the goal (4..7,
 * the way-point and the free velocities there). Cruise and acceleration come from the
 * configuration. */
enum {
    SR_REACH_P_Q0_PAN = 0,
    SR_REACH_P_Q0_TILT,
    SR_REACH_P_V0_PAN,
    SR_REACH_P_V0_TILT,
    SR_REACH_P_Q1_PAN,
    SR_REACH_P_Q1_TILT,
    SR_REACH_P_V1_PAN,
    SR_REACH_P_V1_TILT,
    SR_REACH_N_PARAMS
};
#define SR_REACH_N_START 4

/* The start parameters (q0, v0) of a reach from the measured joint state. */
sr_status sr_reach_start_params(const double q[SR_REACH_N_JOINTS],
                                const double qdot[SR_REACH_N_JOINTS],
                                double start[SR_REACH_N_START]);

/* A segment from the 8 action parameters, vc = cfg->v_cruise and a = cfg->accel. */
sr_status sr_reach_segment_from_params(const sr_reach_config_t *cfg,
                                       const double params[SR_REACH_N_PARAMS],
                                       sr_reach_segment_t *seg);

/* One joint's profile: a ramp at acc1 from v0 to the peak vp, a cruise at vp, a ramp at acc3
 * from vp to v1, ending at t = end. Read-only. */
typedef struct {
    double p0, v0, vp, p1, v1;
    double acc1, acc3;     /* signed, |acc| = a */
    double t1, tc, t3;     /* phase durations [s] */
    double pa;             /* position at the end of the first ramp */
    double end;            /* t1 + tc + t3 */
} sr_reach_joint_profile_t;

typedef struct {
    sr_reach_joint_profile_t joint[SR_REACH_N_JOINTS];
    double duration;       /* the common arrival time [s] */
} sr_reach_profile_t;

/* Plans the synchronised profile of a segment; *duration (may be NULL) is its duration.
 * Checks, in this order, and returns the first failure (writing nothing):
 *   SR_E_ARG           a null cfg, seg or prof
 *   SR_E_CONFIG        cfg does not validate
 *   SR_E_NOT_FINITE    NaN/inf in the segment
 *   SR_E_JOINT_LIMIT   q0 or q1 outside [q_lo, q_hi]
 *   SR_E_LIMIT         |v0| or |v1| above v_max, vc outside (0, v_max], a outside (0, a_max]
 *   SR_E_RAMP_INFEASIBLE   a joint cannot reach q1 at v1 from q0 at v0 within the distance at
 *                      |a| (it would have to reverse), or the faster joint cannot be slowed
 *                      down to the slower joint's duration
 *   SR_E_JOINT_LIMIT   the profile overshoots a joint limit (v0 or v1 pointing away) */
sr_status sr_reach_profile_plan(const sr_reach_config_t *cfg, const sr_reach_segment_t *seg,
                                sr_reach_profile_t *prof, double *duration);

/* A way-point velocity the ramp cannot honour, lowered: the policy of starting a reach
 * from a chain (the arm executor; docs/reach.md, "Lowering v1"). If seg plans, *clipped =
 * seg and *scale = 1. If the plan refuses it with SR_E_RAMP_INFEASIBLE but plans with
 * v1 = 0, both joints' v1 are scaled by one factor s in [0, 1], found by
 * SR_REACH_CLIP_BISECT halvings of [0, 1]: s plans and s + 2^-SR_REACH_CLIP_BISECT does
 * not; *clipped = seg with v1 = s * seg->v1 (q0, v0, vc, a and q1 as given), *scale = s.
 * Otherwise returns the plan's refusal of seg (SR_E_RAMP_INFEASIBLE when even v1 = 0 does
 * not plan) and writes nothing. SR_E_ARG for a null argument. At most
 * SR_REACH_CLIP_BISECT + 2 plans. sr_reach_profile_plan and sr_reach_start refuse such a
 * segment as before. */
#define SR_REACH_CLIP_BISECT 32
sr_status sr_reach_clip_v1(const sr_reach_config_t *cfg, const sr_reach_segment_t *seg,
                           sr_reach_segment_t *clipped, double *scale);

/* The reference at time t >= 0 since the start; after a joint's end it continues from q1 at
 * v1 with zero acceleration. Any output may be NULL. SR_E_NOT_FINITE for a NaN/inf t,
 * SR_E_ARG for t < 0 or a null prof. */
sr_status sr_reach_profile_eval(const sr_reach_profile_t *prof, double t,
                                double q[SR_REACH_N_JOINTS], double qd[SR_REACH_N_JOINTS],
                                double qdd[SR_REACH_N_JOINTS]);

/* A running reach. Fields are read-only for the application. */
typedef struct {
    const sr_reach_config_t *cfg;   /* validated; must outlive the controller */
    sr_reach_profile_t prof;
    double t;                       /* time since the start [s] */
    double integ[SR_REACH_N_JOINTS]; /* integral of the position error [rad s] */
    double err[SR_REACH_N_JOINTS];  /* last position error, reference - measured [rad] */
    bool saturated[SR_REACH_N_JOINTS]; /* the last command was clipped */
    int32_t steps;
    bool started;
    bool holding;                   /* started by sr_reach_hold */
} sr_reach_t;

/* Plans the segment (as sr_reach_profile_plan, same refusals) and resets the controller;
 * on failure *r is left not started. */
sr_status sr_reach_start(sr_reach_t *r, const sr_reach_config_t *cfg,
                         const sr_reach_segment_t *seg);

/* Starts holding the arm at rest at q_ref, clamped into [q_lo, q_hi]: the controller of
 * sr_reach_step on the fixed reference (q_ref, zero velocity), with the same feed-forward
 * (gravity on the tilt), gains and integral, but no post-condition and no time limit, so
 * that every step commands a torque (SR_OK) and the time does not advance. The arm's safe
 * state (zero torque would drop the tilt link): the arm executor holds after its chain and
 * on a failure. SR_E_ARG (null), SR_E_NOT_FINITE (q_ref), SR_E_CONFIG. */
sr_status sr_reach_hold(sr_reach_t *r, const sr_reach_config_t *cfg,
                        const double q_ref[SR_REACH_N_JOINTS]);

/* One control period of length dt with the measured joint state. SR_DONE: the
 * post-condition holds and *torque is untouched; SR_OK: *torque is the command, within
 * +-torque_max; SR_E_TIMEOUT: still not done cfg->overrun after the profile's end.
 * SR_E_NOT_FINITE for a NaN/inf state or dt, SR_E_ARG for dt <= 0, SR_E_LIFECYCLE if not
 * started; on any error *torque is untouched. A holding controller (sr_reach_hold) returns
 * SR_OK or an error, never SR_DONE or SR_E_TIMEOUT. */
sr_status sr_reach_step(sr_reach_t *r, const double q[SR_REACH_N_JOINTS],
                        const double qdot[SR_REACH_N_JOINTS], double dt,
                        double torque[SR_REACH_N_JOINTS]);

/* The post-condition alone: on both joints |q - q1| <= tol_q and |qdot - v1| <= tol_v. */
bool sr_reach_post(const sr_reach_t *r, const double q[SR_REACH_N_JOINTS],
                   const double qdot[SR_REACH_N_JOINTS]);

#ifdef __cplusplus
}
#endif
#endif /* SR_REACH_H */
