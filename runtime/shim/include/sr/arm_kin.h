/* sr/arm_kin.h: kinematics of the 2-joint letter-drawing arm (Stulp et al., ICRA 2007: a
 * PowerCube arm, two joints used, letters drawn on a virtual sphere), a C interface over a
 * C++ implementation with fixed-size Eigen matrices (runtime/shim, docs/arm_kinematics.md).
 *
 * Joint 1 (pan, q1) turns about the world z axis, joint 2 (tilt, q2) about the horizontal
 * axis perpendicular to the link after the pan. The tool tip is at the link length L from
 * the joint centre (the origin):
 *
 *     p(q) = L (cos q2 cos q1, cos q2 sin q1, sin q2)
 *
 * so the reachable points lie on the sphere of radius L. Tilt is limited to the front
 * hemisphere, -pi/2 <= q2 <= pi/2, where every point off the poles has one solution (up to
 * whole turns of the pan). At the poles (q2 = +-pi/2) the pan axis runs through the tool:
 * the pan is undefined and the Jacobian loses rank.
 *
 * Letters are drawn in a letter frame (u, v) [m] on a virtual plane at distance D from the
 * joint centre, perpendicular to a centre direction c = p(qc) / L, with u along the pan
 * tangent (-sin qc1, cos qc1, 0) and v along the tilt tangent; a letter point goes onto
 * the sphere by central projection, p = L (D c + u e_u + v e_v) / |D c + u e_u + v e_v|.
 * At qc = (0, 0) that is L (D, u, v) / |(D, u, v)|: u to the right and v up as seen by
 * someone facing the arm.
 *
 * Every call checks its configuration (SR_E_CONFIG) and its pointers (SR_E_ARG), returns
 * SR_E_NOT_FINITE for a NaN or infinite input, and writes its outputs only on SR_OK;
 * outputs may alias inputs. Nothing allocates; every call is bounded in time. */
#ifndef SR_ARM_KIN_H
#define SR_ARM_KIN_H

#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double link_length;    /* L [m], > 0 */
    double q_lo[2];        /* joint limits [rad], lo < hi: pan any, */
    double q_hi[2];        /* tilt within [-pi/2, pi/2] */
    double plane_distance; /* D [m] of the letter plane, > 0 */
    double sphere_tol;     /* [m], in (0, L): IK accepts a point with | |p| - L | <= tol */
    double sing_tol;       /* in (0, 1): the least inverse condition number of the Jacobian
                              (|cos q2|) for which a joint velocity is computed */
} sr_arm_kin_config_t;

/* Fills *cfg with the defaults: L = 0.6 m, pan [-pi, pi], tilt [-1.4, 1.4] rad,
 * D = 0.6 m, sphere_tol = 1e-6 m, sing_tol = 1e-2. */
sr_status sr_arm_kin_config_default(sr_arm_kin_config_t *cfg);

/* SR_OK, or SR_E_CONFIG if a value is not finite or outside its range above. */
sr_status sr_arm_kin_config_validate(const sr_arm_kin_config_t *cfg);

/* Forward kinematics: the tool point p [m] of joint angles q [rad]. Any finite q (joint
 * limits are not checked). */
sr_status sr_arm_kin_fk(const sr_arm_kin_config_t *cfg, const double q[2], double p[3]);

/* The Jacobian dp/dq at q, 3 x 2, row-major: J[2 * i + j] = dp_i / dq_j. */
sr_status sr_arm_kin_jacobian(const sr_arm_kin_config_t *cfg, const double q[2],
                              double J[6]);

/* Inverse kinematics: the joint angles that put the tool at p. Of the pan angles equal to
 * atan2(p_y, p_x) modulo 2 pi, the one nearest the middle of the pan range (for a range
 * narrower than a full turn, the only one it can hold).
 *   SR_E_UNREACHABLE   | |p| - L | > sphere_tol
 *   SR_E_SINGULAR      p on the z axis (a pole): the pan is undefined
 *   SR_E_JOINT_LIMIT   the solution lies outside the joint limits (no tolerance) */
sr_status sr_arm_kin_ik(const sr_arm_kin_config_t *cfg, const double p[3], double q[2]);

/* The tool point [m] of the letter point uv = (u, v) [m] in the letter frame centred on the
 * direction of joint angles centre[2] [rad] (the header comment). Any finite uv. */
sr_status sr_arm_kin_letter_point(const sr_arm_kin_config_t *cfg, const double centre[2],
                                  const double uv[2], double p[3]);

/* The joint angles of that tool point: sr_arm_kin_ik without the sphere check (the point is
 * on the sphere by construction), so SR_E_SINGULAR or SR_E_JOINT_LIMIT as there. */
sr_status sr_arm_kin_letter_joint(const sr_arm_kin_config_t *cfg, const double centre[2],
                                  const double uv[2], double q[2]);

/* The joint velocity qdot [rad/s] whose tool velocity J(q) qdot is nearest to pdot [m/s]
 * (least squares: the radial part of pdot, which no joint velocity produces, is dropped).
 * SR_E_SINGULAR if the inverse condition number of J(q), |cos q2|, is below sing_tol: near
 * a pole a small pdot needs an unbounded pan velocity. */
sr_status sr_arm_kin_joint_velocity(const sr_arm_kin_config_t *cfg, const double q[2],
                                    const double pdot[3], double qdot[2]);

#ifdef __cplusplus
}
#endif
#endif /* SR_ARM_KIN_H */
