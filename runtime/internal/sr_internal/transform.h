/* sr_internal/transform.h (private to the runtime): the feature transforms of sr/features.h
 * as static inline functions, shared by features.c (the public entry points) and the model
 * evaluator (model.c), which inlines them into every prediction: the call was a large part
 * of a prediction's time (docs/models.md, make bench-models).
 *
 * Bits: every operation here is an IEEE operation (+ - * / sqrt, exact fmod, compares) in a
 * fixed order, or a glibc call shared with Python (the rare fallbacks below), so the Python
 * reference in test/python/test_features.py, which transcribes this file operation by
 * operation, reproduces these bits. Compiled without contraction (-ffp-contract=off): no
 * a*b+c is fused.
 *
 * Speed (a lead-pose transform is on the path of every chain prediction, and its time is
 * mostly one long dependency chain: sincos -> lead pose -> atan2 -> wraps -> mirror): no
 * libm call in the common case. sr_tf_atan2 and sr_tf_sincos below are a table lookup and a short
 * polynomial each, within a few ulp of the exact value (tables and polynomials derived, and
 * their accuracy checked against a bound of 3 ulp, in test/python/test_features.py). The wrap, the quadrant of
 * atan2 and the mirror select from small tables by comparison bits instead of taking
 * data-dependent branches. The branches left go one way except on inputs the field never
 * makes (headings beyond 2^16 rad, infinite distances, angle differences beyond 3 pi), or
 * resolve early (|dy| > |dx|).
 *
 * The tables are defined once, in features.c. */
#ifndef SR_FEATURES_TRANSFORM_H
#define SR_FEATURES_TRANSFORM_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "sr/actions.h"
#include "sr/features.h"

/* The double nearest pi, twice and half it (exact): C11 has no M_PI. */
#define SR_FEATURES_PI_ 0x1.921fb54442d18p+1
#define SR_FEATURES_TWO_PI_ 0x1.921fb54442d18p+2
#define SR_FEATURES_PI_2_ 0x1.921fb54442d18p+0
/* 1.5 * 2^52: (x + M) - M is x rounded to an integer (ties to even) for |x| < 2^51. */
#define SR_FEATURES_ROUND_ 0x1.8p+52

/* The representation of x: the low bits of x + SR_FEATURES_ROUND_ are the rounded integer. */
static inline uint64_t sr_tf_bits_of(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* The wrap of sr/features.h, as specified: fmod, then one correction. */
static inline double sr_tf_wrap_fmod(double a)
{
    double r = fmod(a, SR_FEATURES_TWO_PI_); /* exact, |r| < 2 pi, sign of a */
    if (r > SR_FEATURES_PI_)
        r -= SR_FEATURES_TWO_PI_;
    else if (r <= -SR_FEATURES_PI_)
        r += SR_FEATURES_TWO_PI_;
    return r;
}

/* The same bits without a data-dependent branch for the angle differences of the field
 * (|a| < 2 pi): a in range is returned as is (a - +0.0 == a, -0.0 included); a > pi gives
 * a - 2 pi and a <= -pi gives a + 2 pi, exact by Sterbenz's lemma when they land in
 * (-pi, pi] (then |a| <= 3 pi < 4 pi), and then what sr_tf_wrap_fmod returns (fmod(a, 2 pi) is a
 * or a -+ 2 pi there, corrected once or not at all). a + 2 pi must also be positive: at
 * a = -2 pi fmod keeps the sign, -0.0, where a + 2 pi is +0.0. Anything else takes
 * sr_tf_wrap_fmod. */
extern const double sr_features_wrap_step_[4];
extern const double sr_features_wrap_low_[4];

static inline double sr_tf_wrap(double a)
{
    const int i = (a > SR_FEATURES_PI_) | ((a <= -SR_FEATURES_PI_) << 1);
    const double r = a - sr_features_wrap_step_[i];
    if ((r > sr_features_wrap_low_[i]) & (r <= SR_FEATURES_PI_))
        return r;
    return sr_tf_wrap_fmod(a);
}

/* sin and cos of j pi/16, j = 0..31, rounded to nearest (exact zeros are +0.0). */
extern const double sr_features_sincos_tab_[32][2];

/* Polynomial of atan(j/32 + d) for |d| <= 1/64, coefficients of d^0..d^7: interpolation at
 * the Chebyshev nodes (j >= 1); j = 0 is odd, t + t^3 (c3 + c5 t^2 + c7 t^4), so that atan
 * of a tiny t keeps its relative accuracy. */
extern const double sr_features_atan_tab_[33][8];

/* Range reduction of sr_tf_sincos: a = k pi/16 + r, |r| <= pi/32 (+ an ulp); pi/16 = C1 + C2 with
 * C1 of 34 significant bits, so k C1 is exact for |k| < 2^19, i.e. |a| <= 2^16. */
#define SR_SC_16_OVER_PI_ 0x1.45f306dc9c883p+2
#define SR_SC_C1_ 0x1.921fb54400000p-3
#define SR_SC_C2_ 0x1.0b4611a626331p-37
#define SR_SC_MAX_ 0x1p+16

/* sin a and cos a, within a few ulp: table entry (s, c) of the nearest k pi/16 and the
 * Taylor polynomials of sin r (to r^9) and cos r - 1 (to r^8), coefficients the doubles
 * nearest (-1)^n/(2n+1)! and (-1)^n/(2n)!, truncation below 1e-16 for |r| <= pi/32; sin a = s + (c sin r + s (cos r - 1)), cos a = c + (c (cos r - 1) - s sin r).
 * |a| > 2^16 (never a heading): glibc's sin and cos. */
static inline void sr_tf_sincos(double a, double *sn, double *cs)
{
    if (!(fabs(a) <= SR_SC_MAX_)) {
        *sn = sin(a);
        *cs = cos(a);
        return;
    }
    const double ar = a * SR_SC_16_OVER_PI_ + SR_FEATURES_ROUND_; /* low bits: k mod 2^32 */
    const double kd = ar - SR_FEATURES_ROUND_;
    const double *e = sr_features_sincos_tab_[sr_tf_bits_of(ar) & 31u];
    const double r = (a - kd * SR_SC_C1_) - kd * SR_SC_C2_;
    const double r2 = r * r;
    const double r4 = r2 * r2;
    const double sr = r + (r * r2) * ((-0x1.5555555555555p-3 + r2 * 0x1.1111111111111p-7) +
                                      r4 * (-0x1.a01a01a01a01ap-13 + r2 * 0x1.71de3a556c734p-19));
    const double cm = r2 * ((-0x1.0000000000000p-1 + r2 * 0x1.5555555555555p-5) +
                            r4 * (-0x1.6c16c16c16c17p-10 + r2 * 0x1.a01a01a01a01ap-16));
    *sn = e[0] + (e[1] * sr + e[0] * cm);
    *cs = e[1] + (e[1] * cm - e[0] * sr);
}

/* The quadrant of sr_tf_atan2, by q = [|y| > |x|] + 2 [x < 0] + 4 [sign bit of y]: the result is
 * off[q] + mul[q] a, a = atan(min/max) in [0, pi/4] (one rounding; off[q] +0.0 or -0.0 keeps
 * the sign of a zero: atan2(-0.0, 1) = -0.0). */
extern const double sr_features_atan2_off_[8];
extern const double sr_features_atan2_mul_[8];

/* sr_tf_atan2(y, x): atan2 for finite x, y, not both zero, within a few ulp, with glibc's values on
 * the axes (+-0, +-pi/2, +-pi, signed zeros). t = min/max of |x|, |y| in [0, 1]; atan t from
 * the table polynomial of the nearest j/32 (d = t - j/32 is exact), in Estrin's order; then
 * the quadrant. GCC compiles the min/max to a branch, which resolves at once (a select
 * through the integer registers measured slower). */
static inline double sr_tf_atan2(double y, double x)
{
    const double ax = fabs(x), ay = fabs(y);
    const double hi = ay > ax ? ay : ax;
    const double lo = ay > ax ? ax : ay;
    const int q = (ay > ax) | ((x < 0.0) << 1) | ((signbit(y) != 0) << 2);
    const double t = lo / hi;
    const double tr = t * 32.0 + SR_FEATURES_ROUND_; /* low bits: round(32 t) */
    const double kd = tr - SR_FEATURES_ROUND_;
    const double *c = sr_features_atan_tab_[sr_tf_bits_of(tr) & 63u];
    const double d = t - kd * 0x1p-5;
    const double d2 = d * d;
    const double d4 = d2 * d2;
    const double a = ((c[0] + c[1] * d) + d2 * (c[2] + c[3] * d)) +
                     d4 * ((c[4] + c[5] * d) + d2 * (c[6] + c[7] * d));
    return sr_features_atan2_off_[q] + sr_features_atan2_mul_[q] * a;
}

extern const double sr_features_sign_of_[2];

/* The pose-to-pose transform of a displacement (dx, dy) from a start heading phi to a goal
 * heading phig. */
static inline void sr_tf_pose_to_pose(double dx, double dy, double phi, double phig,
                                      double vtra, double vtrag,
                                      double out[SR_FEATURES_MAX])
{
    const double dist = sqrt(dx * dx + dy * dy);
    /* Without a displacement there is no approach direction: take the heading. A finite
     * dist bounds dx and dy; an infinite one (|dx| beyond 1e154) takes glibc's atan2. */
    double theta = phi;
    if (dist > 0.0)
        theta = isfinite(dist) ? sr_tf_atan2(dy, dx) : atan2(dy, dx);
    double a_goal = sr_tf_wrap(theta - phi);
    double a_at_goal = sr_tf_wrap(phig - theta);
    /* Mirror about the start-goal line: both angles change sign, the duration does not.
     * The spec: mirror when a_goal < 0, or a_goal is 0 or pi and a_at_goal < 0; then negate
     * and wrap both (-pi, the mirror of pi, is pi again). The same bits: a_goal flips when
     * negative, or zero with a_at_goal < 0; a_at_goal flips when mirrored and not pi (and
     * a_at_goal == pi is not negative). Multiplying by +-1.0 is exact, signed zeros too. */
    const int neg = a_goal < 0.0;
    const int at_neg = a_at_goal < 0.0;
    const int zero = a_goal == 0.0;
    const int flip_goal = neg | (zero & at_neg);
    const int flip_at = (neg & (a_at_goal != SR_FEATURES_PI_)) |
                        ((zero | (a_goal == SR_FEATURES_PI_)) & at_neg);
    a_goal *= sr_features_sign_of_[flip_goal];
    a_at_goal *= sr_features_sign_of_[flip_at];
    out[SR_FEATURES_P2P_DIST] = dist;
    out[SR_FEATURES_P2P_A_GOAL] = a_goal;
    out[SR_FEATURES_P2P_A_AT_GOAL] = a_at_goal;
    out[SR_FEATURES_P2P_VTRA] = vtra;
    out[SR_FEATURES_P2P_VTRAG] = vtrag;
}

/* The lead of a lead-pose kind; 0 for pose_to_pose, negative for an unknown kind. */
static inline double sr_tf_lead_of(int32_t kind)
{
    switch (kind) {
    case SR_FEATURES_POSE_TO_POSE: return 0.0;
    case SR_FEATURES_LEAD_POSE_50CM: return 0.5;
    case SR_FEATURES_LEAD_POSE_30CM: return 0.3;
    case SR_FEATURES_PLANNED_GOTO_POSE:
    case SR_FEATURES_PLANNED_APPROACH_BALL:
    case SR_FEATURES_PLANNED_DRIBBLE_BALL: return 0.5;
    default: return -1.0;
    }
}

/* p - p is 0 for a finite p and NaN for NaN or an infinity: one test for all eight
 * parameters, instead of a compare and a branch each. */
_Static_assert(SR_FEATURES_REACH_N_PARAMS == SR_FEATURES_P2P_N_PARAMS, "one finiteness test");
static inline int sr_tf_all_finite(const double *params)
{
    double z = 0.0;
    for (int32_t i = 0; i < SR_FEATURES_P2P_N_PARAMS; ++i)
        z += params[i] - params[i];
    return z == 0.0;
}

/* The reach transform of sr/features.h. The sign multiplications are exact, so mirrored
 * motions give the same bits. */
static inline sr_status sr_tf_reach(const double *params, int32_t n_params,
                                    double out[SR_FEATURES_MAX])
{
    if (n_params != SR_FEATURES_REACH_N_PARAMS)
        return SR_E_PARAM_COUNT;
    if (!sr_tf_all_finite(params))
        return SR_E_NOT_FINITE;
    for (int j = 0; j < 2; ++j) {
        const double d = params[4 + j] - params[j];
        const double s = sr_features_sign_of_[d < 0.0];
        out[SR_FEATURES_REACH_D_PAN + j] = s * d;
        out[SR_FEATURES_REACH_U0_PAN + j] = s * params[2 + j];
        out[SR_FEATURES_REACH_U1_PAN + j] = s * params[6 + j];
    }
    const double a = out[SR_FEATURES_REACH_D_PAN], b = out[SR_FEATURES_REACH_D_TILT];
    out[SR_FEATURES_REACH_D_MAX] = a > b ? a : b;
    return SR_OK;
}

/* sr_features_compute, inlined into the prediction path (sr/model.h). */
static inline sr_status sr_tf_compute(int32_t kind, const double *params, int32_t n_params,
                                      double out[SR_FEATURES_MAX])
{
    if (params == NULL || out == NULL)
        return SR_E_ARG;
    const double lead = sr_tf_lead_of(kind);
    /* Not a pose kind: the reach, or unknown. Inside the branch the pose kinds never take,
     * so the soccer predictions run exactly the branches they ran before the reach. */
    if (lead < 0.0)
        return kind == SR_FEATURES_REACH ? sr_tf_reach(params, n_params, out) : SR_E_ARG;
    if (n_params != SR_FEATURES_P2P_N_PARAMS)
        return SR_E_PARAM_COUNT;
    if (!sr_tf_all_finite(params))
        return SR_E_NOT_FINITE;
    /* A lead-pose kind: pose-to-pose towards the goal moved back by the lead along phig,
     * q = (xg - lead cos phig, yg - lead sin phig). One call site, so it inlines. */
    double qx = params[4], qy = params[5];
    if (kind != SR_FEATURES_POSE_TO_POSE) {
        double s, c;
        sr_tf_sincos(params[6], &s, &c);
        qx = params[4] - lead * c;
        qy = params[5] - lead * s;
    }
    sr_tf_pose_to_pose(qx - params[0], qy - params[1], params[2], params[6], params[3],
                       params[7], out);
    if (kind >= SR_FEATURES_PLANNED_GOTO_POSE) /* the planned kinds: the estimate too */
        return sr_actions_path_time(NULL, kind - SR_FEATURES_PLANNED_GOTO_POSE
                                              + SR_ACTIONS_GOTO_POSE,
                                    params, &out[SR_FEATURES_PLANNED_T_PLAN]);
    return SR_OK;
}

#endif /* SR_FEATURES_TRANSFORM_H */
