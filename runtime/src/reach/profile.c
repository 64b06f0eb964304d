/* reach: the synchronised ramp profile (docs/reach.md, "Profile").
 *
 * Per joint, with the direction of travel made positive (d = |q1 - q0|, velocities mirrored),
 * a profile is fixed by its peak vp >= 0: ramp from v0 to vp at |a|, cruise at vp, ramp from
 * vp to v1 at |a|. The ramps alone cover f(vp); the cruise covers the rest, d - f(vp) >= 0.
 * f falls on [0, min(v0, v1)], is flat up to max(v0, v1) and rises after it, so the peaks
 * that fit form one interval [lo, hi]; empty means the joint would have to reverse. The
 * duration falls with vp on that interval, which is what makes the synchronisation a
 * one-dimensional monotone search. */
#include "sr/reach.h"

#include <math.h>
#include <stddef.h>

/* Slack on "the ramps fit": the boundary cases (stop exactly at q1) are computed, not exact. */
#define FIT_EPS 1e-12
/* Bisection on the peak: enough halvings to reach adjacent doubles from any start. */
#define BISECT_MAX 200

/* Displacement of a ramp at |a| from v to w. */
static double ramp(double v, double w, double a) { return fabs(w - v) * (w + v) / (2.0 * a); }

/* One joint, mirrored so d >= 0. */
typedef struct {
    double d, v0, v1, a;
    double lo, hi;   /* the peaks that fit */
} joint_prob_t;

static double ramps(const joint_prob_t *j, double vp)
{
    return ramp(j->v0, vp, j->a) + ramp(vp, j->v1, j->a);
}

static double cruise_time(const joint_prob_t *j, double vp)
{
    return vp > 0.0 ? fmax(0.0, (j->d - ramps(j, vp)) / vp) : 0.0;
}

static double duration(const joint_prob_t *j, double vp)
{
    /* summed in the order of the profile's own end time (build) */
    return fabs(vp - j->v0) / j->a + cruise_time(j, vp) + fabs(j->v1 - vp) / j->a;
}

/* The interval of peaks; false if empty. d == 0 allows only vp = 0 (rest between ramps):
 * any other peak would leave q0 and come back. */
static bool window(joint_prob_t *j)
{
    const double s2 = 0.5 * (j->v0 * j->v0 + j->v1 * j->v1);
    if (j->d == 0.0) {
        j->lo = j->hi = 0.0;
        return fabs(ramps(j, 0.0)) <= FIT_EPS;
    }
    const double vm = fmax(fmin(j->v0, j->v1), 0.0), vM = fmax(fmax(j->v0, j->v1), 0.0);
    if (ramps(j, vm) > j->d + FIT_EPS)
        return false;
    /* below min(v0, v1) f = (v0^2 + v1^2 - 2 vp^2) / 2a, above max(v0, v1) the mirror image */
    j->lo = ramps(j, 0.0) <= j->d ? 0.0 : fmin(sqrt(fmax(0.0, s2 - j->a * j->d)), vm);
    j->hi = fmax(sqrt(j->a * j->d + s2), vM);
    return true;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

/* A peak of duration target on [lo, vp_fast], where duration(vp_fast) <= target; returns
 * false if the joint cannot take that long. *rest: use vp = 0 with a pause of *pause. */
static bool stretch(const joint_prob_t *j, double vp_fast, double target, double *vp,
                    bool *rest, double *pause)
{
    *rest = false;
    *pause = 0.0;
    if (duration(j, vp_fast) >= target) {
        *vp = vp_fast;
        return true;
    }
    if (fabs(j->d - ramps(j, 0.0)) <= FIT_EPS) {
        /* The ramps through zero alone cover d: resting at zero speed fills any time. */
        const double t_ramps = fabs(j->v0) / j->a + fabs(j->v1) / j->a;
        if (t_ramps <= target) {
            *vp = 0.0;
            *rest = true;
            *pause = target - t_ramps;
            return true;
        }
    }
    if (j->lo > 0.0 && duration(j, j->lo) < target)
        return false;
    double lo = j->lo, hi = vp_fast; /* duration(lo) >= target > duration(hi) */
    for (int i = 0; i < BISECT_MAX; ++i) {
        const double mid = lo + 0.5 * (hi - lo);
        if (mid <= lo || mid >= hi)
            break;
        if (duration(j, mid) > target)
            lo = mid;
        else
            hi = mid;
    }
    *vp = hi;
    return true;
}

/* The joint's profile in its own frame (s = +-1 undoes the mirroring). */
static void build(sr_reach_joint_profile_t *o, double p0, double v0, double p1, double v1,
                  double a, double s, double vp_m, double tc)
{
    const double vp = s * vp_m;
    o->p0 = p0;
    o->v0 = v0;
    o->p1 = p1;
    o->v1 = v1;
    o->vp = vp;
    o->acc1 = vp >= v0 ? a : -a;
    o->acc3 = v1 >= vp ? a : -a;
    o->t1 = fabs(vp - v0) / a;
    o->t3 = fabs(v1 - vp) / a;
    o->tc = tc;
    o->pa = p0 + v0 * o->t1 + 0.5 * o->acc1 * o->t1 * o->t1;
    o->end = o->t1 + o->tc + o->t3;
}

/* Lowest and highest position of a joint's profile: the phase ends and where the speed
 * passes zero inside a ramp. */
static void excursion(const sr_reach_joint_profile_t *o, double *lo, double *hi)
{
    const double pts[4] = {o->p0, o->pa, o->pa + o->vp * o->tc, o->p1};
    *lo = *hi = pts[0];
    for (int i = 1; i < 4; ++i) {
        *lo = fmin(*lo, pts[i]);
        *hi = fmax(*hi, pts[i]);
    }
    const double ts = -o->v0 / o->acc1;
    if (ts > 0.0 && ts < o->t1) {
        const double z = o->p0 - o->v0 * o->v0 / (2.0 * o->acc1);
        *lo = fmin(*lo, z);
        *hi = fmax(*hi, z);
    }
    const double tau = o->v1 / o->acc3; /* before the end */
    if (tau > 0.0 && tau < o->t3) {
        const double z = o->p1 - o->v1 * o->v1 / (2.0 * o->acc3);
        *lo = fmin(*lo, z);
        *hi = fmax(*hi, z);
    }
}

sr_status sr_reach_profile_plan(const sr_reach_config_t *cfg, const sr_reach_segment_t *seg,
                                sr_reach_profile_t *prof, double *duration_out)
{
    if (cfg == NULL || seg == NULL || prof == NULL)
        return SR_E_ARG;
    if (sr_reach_config_validate(cfg) != SR_OK)
        return SR_E_CONFIG;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        const double v[6] = {seg->q0[i], seg->v0[i], seg->vc[i],
                             seg->q1[i], seg->v1[i], seg->a[i]};
        for (int k = 0; k < 6; ++k)
            if (!isfinite(v[k]))
                return SR_E_NOT_FINITE;
    }
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        if (!(seg->q0[i] >= cfg->q_lo[i] && seg->q0[i] <= cfg->q_hi[i]
              && seg->q1[i] >= cfg->q_lo[i] && seg->q1[i] <= cfg->q_hi[i]))
            return SR_E_JOINT_LIMIT;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        if (fabs(seg->v0[i]) > cfg->v_max[i] || fabs(seg->v1[i]) > cfg->v_max[i]
            || !(seg->vc[i] > 0.0 && seg->vc[i] <= cfg->v_max[i])
            || !(seg->a[i] > 0.0 && seg->a[i] <= cfg->a_max[i]))
            return SR_E_LIMIT;

    joint_prob_t jp[SR_REACH_N_JOINTS];
    double sgn[SR_REACH_N_JOINTS], vp_fast[SR_REACH_N_JOINTS];
    double t_sync = 0.0;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        const double d = seg->q1[i] - seg->q0[i];
        sgn[i] = d < 0.0 ? -1.0 : 1.0;
        jp[i] = (joint_prob_t){.d = fabs(d), .v0 = sgn[i] * seg->v0[i],
                               .v1 = sgn[i] * seg->v1[i], .a = seg->a[i]};
        if (!window(&jp[i]))
            return SR_E_RAMP_INFEASIBLE;
        /* As near the cruise speed as the ramps fit: below it when the distance is short,
         * above it when v0 and v1 are faster than vc and there is no room to slow down. */
        vp_fast[i] = clamp(seg->vc[i], jp[i].lo, jp[i].hi);
        t_sync = fmax(t_sync, duration(&jp[i], vp_fast[i]));
    }

    sr_reach_profile_t out;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        double vp, pause;
        bool rest;
        if (!stretch(&jp[i], vp_fast[i], t_sync, &vp, &rest, &pause))
            return SR_E_RAMP_INFEASIBLE;
        /* a peak clamped to the edge of the window is where the ramps alone cover d */
        const bool edge = !rest && vp == vp_fast[i] && vp != seg->vc[i];
        const double tc = rest ? pause : (edge ? 0.0 : cruise_time(&jp[i], vp));
        build(&out.joint[i], seg->q0[i], seg->v0[i], seg->q1[i], seg->v1[i], seg->a[i],
              sgn[i], vp, tc);
    }
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        double lo, hi;
        excursion(&out.joint[i], &lo, &hi);
        if (lo < cfg->q_lo[i] || hi > cfg->q_hi[i])
            return SR_E_JOINT_LIMIT;
    }
    /* The slowest joint's own end, bit for bit; the others' differ by rounding only. */
    out.duration = fmax(out.joint[0].end, out.joint[1].end);
    *prof = out;
    if (duration_out != NULL)
        *duration_out = out.duration;
    return SR_OK;
}

/* The factor of v1 that sr_reach_clip_v1 tries: the segment with v1 = s * seg->v1. */
static sr_status plan_scaled(const sr_reach_config_t *cfg, const sr_reach_segment_t *seg,
                             double s, sr_reach_segment_t *out)
{
    *out = *seg;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        out->v1[i] = s * seg->v1[i];
    sr_reach_profile_t prof;
    return sr_reach_profile_plan(cfg, out, &prof, NULL);
}

sr_status sr_reach_clip_v1(const sr_reach_config_t *cfg, const sr_reach_segment_t *seg,
                           sr_reach_segment_t *clipped, double *scale)
{
    if (cfg == NULL || seg == NULL || clipped == NULL || scale == NULL)
        return SR_E_ARG;
    sr_reach_segment_t trial;
    const sr_status st = plan_scaled(cfg, seg, 1.0, &trial);
    if (st != SR_E_RAMP_INFEASIBLE) {
        if (st == SR_OK) {
            *clipped = trial; /* bit for bit seg: 1.0 * v1 == v1 */
            *scale = 1.0;
        }
        return st;
    }
    sr_reach_segment_t best;
    if (plan_scaled(cfg, seg, 0.0, &best) != SR_OK)
        return st; /* not a matter of v1: refused as the plan refuses it */
    /* best (at ok) plans, bad does not; the halvings of [0, 1] are exact (dyadic) */
    double ok = 0.0, bad = 1.0;
    for (int k = 0; k < SR_REACH_CLIP_BISECT; ++k) {
        const double mid = ok + 0.5 * (bad - ok);
        if (plan_scaled(cfg, seg, mid, &trial) == SR_OK) {
            ok = mid;
            best = trial;
        } else {
            bad = mid;
        }
    }
    *clipped = best;
    *scale = ok;
    return SR_OK;
}

static void eval_joint(const sr_reach_joint_profile_t *o, double t, double *q, double *qd,
                       double *qdd)
{
    if (t < o->t1) {
        *q = o->p0 + o->v0 * t + 0.5 * o->acc1 * t * t;
        *qd = o->v0 + o->acc1 * t;
        *qdd = o->acc1;
    } else if (t < o->t1 + o->tc) {
        *q = o->pa + o->vp * (t - o->t1);
        *qd = o->vp;
        *qdd = 0.0;
    } else if (t < o->end) {
        /* from the end backwards, so that q(end) = p1 and qd(end) = v1 exactly */
        const double tau = o->end - t;
        *q = o->p1 - o->v1 * tau + 0.5 * o->acc3 * tau * tau;
        *qd = o->v1 - o->acc3 * tau;
        *qdd = o->acc3;
    } else {
        *q = o->p1 + o->v1 * (t - o->end);
        *qd = o->v1;
        *qdd = 0.0;
    }
}

sr_status sr_reach_profile_eval(const sr_reach_profile_t *prof, double t,
                                double q[SR_REACH_N_JOINTS], double qd[SR_REACH_N_JOINTS],
                                double qdd[SR_REACH_N_JOINTS])
{
    if (prof == NULL)
        return SR_E_ARG;
    if (!isfinite(t))
        return SR_E_NOT_FINITE;
    if (t < 0.0)
        return SR_E_ARG;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        double a, b, c;
        eval_joint(&prof->joint[i], t, &a, &b, &c);
        if (q != NULL)
            q[i] = a;
        if (qd != NULL)
            qd[i] = b;
        if (qdd != NULL)
            qdd[i] = c;
    }
    return SR_OK;
}
