/* reach: the ramp profile (shapes, exact arrival, synchronisation, every refusal) and the
 * PID in closed loop against a small 2-joint arm plant at 100 Hz (exact model, wrong model,
 * torque-limited, a way-point sequence). Property tests: SR_TEST_CASES cases (default 256)
 * from a fixed seed (SR_TEST_SEED overrides), the seed and case printed on failure. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "sr/config.h"
#include "sr/reach.h"

#define DT 0.01
#define PAN SR_REACH_PAN
#define TILT SR_REACH_TILT

static sr_reach_config_t cfg;

static int setup(void **state)
{
    (void)state;
    sr_reach_config_default(&cfg);
    return sr_reach_config_validate(&cfg) == SR_OK ? 0 : -1;
}

static uint64_t rng_next(uint64_t *s)
{
    /* splitmix64 */
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double rng_uniform(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * (double)(rng_next(s) >> 11) * 0x1.0p-53;
}

static long env_long(const char *name, long dflt)
{
    const char *v = getenv(name);
    return v != NULL ? strtol(v, NULL, 0) : dflt;
}

/* A segment from per-joint (q0, v0, q1, v1), with one vc and one a for both joints. */
static sr_reach_segment_t seg2(const double q0[2], const double v0[2], const double q1[2],
                               const double v1[2], double vc, double a)
{
    sr_reach_segment_t s;
    for (int i = 0; i < 2; ++i) {
        s.q0[i] = q0[i];
        s.v0[i] = v0[i];
        s.q1[i] = q1[i];
        s.v1[i] = v1[i];
        s.vc[i] = vc;
        s.a[i] = a;
    }
    return s;
}

/* Joint 0 moves as given, joint 1 stays at rest at 0. */
static sr_reach_segment_t seg1(double q0, double v0, double q1, double v1, double vc, double a)
{
    const double Q0[2] = {q0, 0}, V0[2] = {v0, 0}, Q1[2] = {q1, 0}, V1[2] = {v1, 0};
    return seg2(Q0, V0, Q1, V1, vc, a);
}

static void ev(const sr_reach_profile_t *p, double t, double q[2], double qd[2], double qdd[2])
{
    assert_int_equal(sr_reach_profile_eval(p, t, q, qd, qdd), SR_OK);
}

/* Walks the whole profile in steps of h and checks what any profile must satisfy: it starts
 * at (q0, v0), ends at (q1, v1) exactly, position and velocity are continuous, |qdd| = a
 * or 0, |qd| no more than the largest of |v0|, vc, |v1|, positions within the joint limits,
 * and the trapezoidal integral of qd over [0, end] is q1 - q0. */
static void check_profile(const sr_reach_profile_t *p, const sr_reach_segment_t *s,
                          const char *what)
{
    /* steps of at most 0.2 ms: the trapezoid rule's error at a kink of qd is a h^2 / 8 */
    const int n = (int)fmax(2000.0, ceil(p->duration / 2e-4));
    for (int i = 0; i < 2; ++i) {
        const sr_reach_joint_profile_t *j = &p->joint[i];
        if (fabs(j->end - p->duration) > 1e-9)
            fail_msg("%s: joint %d ends at %.12f, profile at %.12f", what, i, j->end,
                     p->duration);
    }
    const double T = p->duration, h = T / n;
    double q[2], qd[2], qdd[2], integral[2] = {0, 0};
    ev(p, 0.0, q, qd, qdd);
    for (int i = 0; i < 2; ++i)
        if (fabs(q[i] - s->q0[i]) > 1e-9 || fabs(qd[i] - s->v0[i]) > 1e-9)
            fail_msg("%s: joint %d starts at (%.9f, %.9f), not (%.9f, %.9f)", what, i, q[i],
                     qd[i], s->q0[i], s->v0[i]);
    for (int k = 1; k <= n && T > 0.0; ++k) {
        double q2[2], qd2[2];
        ev(p, k == n ? T : k * h, q2, qd2, qdd);
        for (int i = 0; i < 2; ++i) {
            const double vb = fmax(fmax(fabs(s->v0[i]), fabs(s->v1[i])), s->vc[i]);
            integral[i] += 0.5 * (qd[i] + qd2[i]) * h;
            if (fabs(qd2[i]) > vb + 1e-9 || fabs(q2[i] - q[i]) > vb * h + 1e-9
                || fabs(qd2[i] - qd[i]) > s->a[i] * h * (1 + 1e-9) + 1e-12
                || !(qdd[i] == 0.0 || fabs(fabs(qdd[i]) - s->a[i]) < 1e-12)
                || q2[i] < cfg.q_lo[i] - 1e-12 || q2[i] > cfg.q_hi[i] + 1e-12)
                fail_msg("%s: joint %d at t = %.6f: q %.9f -> %.9f, qd %.9f -> %.9f, qdd %.3f",
                         what, i, k * h, q[i], q2[i], qd[i], qd2[i], qdd[i]);
            q[i] = q2[i];
            qd[i] = qd2[i];
        }
    }
    ev(p, T, q, qd, qdd);
    for (int i = 0; i < 2; ++i) {
        const sr_reach_joint_profile_t *j = &p->joint[i];
        /* exactly, at the joint's own end ... */
        ev(p, j->end, q, qd, qdd);
        if (q[i] != s->q1[i] || qd[i] != s->v1[i])
            fail_msg("%s: joint %d ends at (%.17g, %.17g), not (%.17g, %.17g)", what, i, q[i],
                     qd[i], s->q1[i], s->v1[i]);
        /* ... and by integration */
        if (T > 0.0 && fabs(integral[i] - (s->q1[i] - s->q0[i])) > 1e-6)
            fail_msg("%s: joint %d: the integral of qd is %.9f, q1 - q0 = %.9f (T %.3f; "
                     "%.17g %.17g %.17g %.17g %.17g %.17g  %.17g %.17g %.17g %.17g %.17g %.17g)",
                     what, i, integral[i], s->q1[i] - s->q0[i], T, s->q0[0], s->v0[0],
                     s->vc[0], s->q1[0], s->v1[0], s->a[0], s->q0[1], s->v0[1], s->vc[1],
                     s->q1[1], s->v1[1], s->a[1]);
    }
}

/* The largest |qd| over the profile, sampled. */
static double peak_speed(const sr_reach_profile_t *p, int joint)
{
    double m = 0.0;
    for (int k = 0; k <= 4000; ++k) {
        double qd[2];
        ev(p, p->duration * k / 4000.0, NULL, qd, NULL);
        m = fmax(m, fabs(qd[joint]));
    }
    return m;
}

/* ---- config -------------------------------------------------------------------------- */

static void test_config(void **state)
{
    (void)state;
    sr_reach_config_t c;
    assert_int_equal(sr_reach_config_default(NULL), SR_E_ARG);
    assert_int_equal(sr_reach_config_validate(NULL), SR_E_ARG);
    assert_int_equal(sr_reach_config_default(&c), SR_OK);
    assert_int_equal(sr_reach_config_validate(&c), SR_OK);
    assert_true(c.v_max[PAN] == SR_REACH_V_MAX && c.torque_max[TILT] == SR_REACH_TORQUE_MAX);
    /* fields that must be positive: 0, -1, NaN and inf refused */
    double *pos[] = {&c.v_max[0], &c.v_max[1], &c.a_max[0], &c.a_max[1], &c.v_cruise[0],
                     &c.v_cruise[1], &c.accel[0], &c.accel[1], &c.torque_max[0],
                     &c.torque_max[1], &c.pan_inertia, &c.tilt_inertia, &c.kp, &c.kd,
                     &c.tol_q, &c.tol_v, &c.overrun};
    const double bad[] = {0.0, -1.0, NAN, INFINITY};
    for (size_t f = 0; f < sizeof pos / sizeof pos[0]; ++f)
        for (size_t b = 0; b < 4; ++b) {
            sr_reach_config_default(&c);
            *pos[f] = bad[b];
            if (sr_reach_config_validate(&c) != SR_E_CONFIG)
                fail_msg("field %zu = %g accepted", f, bad[b]);
        }
    /* may be zero, not negative or NaN */
    double *nonneg[] = {&c.pan_link_inertia, &c.viscous[0], &c.viscous[1], &c.gravity_torque,
                        &c.ki, &c.i_max};
    for (size_t f = 0; f < sizeof nonneg / sizeof nonneg[0]; ++f) {
        sr_reach_config_default(&c);
        *nonneg[f] = 0.0;
        assert_int_equal(sr_reach_config_validate(&c), SR_OK);
        *nonneg[f] = -0.1;
        assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
        *nonneg[f] = NAN;
        assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    }
    sr_reach_config_default(&c);
    c.q_lo[TILT] = c.q_hi[TILT];
    assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    sr_reach_config_default(&c);
    c.q_hi[PAN] = INFINITY;
    assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    sr_reach_config_default(&c);
    c.v_cruise[PAN] = c.v_max[PAN] + 0.1;
    assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    sr_reach_config_default(&c);
    c.accel[TILT] = c.a_max[TILT] + 0.1;
    assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    sr_reach_config_default(&c);
    c.torque_max[TILT] = c.gravity_torque; /* cannot hold the level arm */
    assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    sr_reach_config_default(&c);
    c.tol_q = 0.49 * c.v_max[PAN] * SR_CONTROL_PERIOD_S; /* steps over the window */
    assert_int_equal(sr_reach_config_validate(&c), SR_E_CONFIG);
    /* an invalid config is refused by the planner too */
    const sr_reach_segment_t s = seg1(0, 0, 1, 0, 1, 4);
    sr_reach_profile_t p;
    assert_int_equal(sr_reach_profile_plan(&c, &s, &p, NULL), SR_E_CONFIG);
}

/* ---- profile shapes ------------------------------------------------------------------ */

/* 0 -> 1 rad from and to rest at vc 1.2, a 4: ramps of 0.3 s cover 0.18 rad each, the
 * cruise 0.64 rad in 0.5333 s. */
static void test_trapezoid(void **state)
{
    (void)state;
    const sr_reach_segment_t s = seg1(0, 0, 1, 0, 1.2, 4);
    sr_reach_profile_t p;
    double T = -1;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    const sr_reach_joint_profile_t *j = &p.joint[PAN];
    assert_true(T == p.duration);
    assert_true(fabs(j->t1 - 0.3) < 1e-12 && fabs(j->t3 - 0.3) < 1e-12);
    assert_true(fabs(j->tc - 0.64 / 1.2) < 1e-12);
    assert_true(fabs(T - (0.6 + 0.64 / 1.2)) < 1e-12);
    assert_true(j->vp == 1.2 && j->acc1 == 4.0 && j->acc3 == -4.0);
    double q[2], qd[2], qdd[2];
    ev(&p, 0.15, q, qd, qdd);
    assert_true(fabs(q[PAN] - 0.045) < 1e-12 && fabs(qd[PAN] - 0.6) < 1e-12 && qdd[PAN] == 4.0);
    ev(&p, 0.5, q, qd, qdd);
    assert_true(fabs(q[PAN] - (0.18 + 1.2 * 0.2)) < 1e-12 && qd[PAN] == 1.2 && qdd[PAN] == 0.0);
    check_profile(&p, &s, "trapezoid");
}

/* 0 -> 0.2 rad: too short to reach 1.2 rad/s (the ramps would need 0.36 rad); the peak is
 * sqrt(a d) = 0.894 rad/s, no cruise. */
static void test_triangle(void **state)
{
    (void)state;
    const sr_reach_segment_t s = seg1(0, 0, 0.2, 0, 1.2, 4);
    sr_reach_profile_t p;
    double T;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    const sr_reach_joint_profile_t *j = &p.joint[PAN];
    assert_true(fabs(j->vp - sqrt(0.8)) < 1e-12 && j->tc == 0.0);
    assert_true(fabs(T - 2.0 * sqrt(0.8) / 4.0) < 1e-12);
    assert_true(fabs(peak_speed(&p, PAN) - sqrt(0.8)) < 1e-3);
    check_profile(&p, &s, "triangle");
}

static void test_boundary_velocities(void **state)
{
    (void)state;
    /* at speed in and out: 0.5 -> 1.2 (0.14875 rad), cruise, 1.2 -> 0.8 (0.1 rad) */
    sr_reach_segment_t s = seg1(-0.5, 0.5, 0.7, 0.8, 1.2, 4);
    sr_reach_profile_t p;
    double T;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    const sr_reach_joint_profile_t *j = &p.joint[PAN];
    assert_true(fabs(j->t1 - 0.175) < 1e-12 && fabs(j->t3 - 0.1) < 1e-12);
    assert_true(fabs(j->tc - (1.2 - 0.14875 - 0.1) / 1.2) < 1e-12);
    check_profile(&p, &s, "in and out at speed");

    /* short, with a lower peak between v0 and v1 = 0: 0.6 -> vp -> 0 over 0.1 rad */
    s = seg1(0, 0.6, 0.1, 0, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(p.joint[PAN].vp < 1.2 && p.joint[PAN].tc == 0.0);
    check_profile(&p, &s, "lower peak");

    /* v0 and v1 above the cruise speed and no room to slow down to it: the dip stops short
     * of vc (1.5 -> 1.38 -> 1.5 over 0.05 rad), faster than vc, no cruise */
    s = seg1(0, 1.5, 0.05, 1.5, 0.8, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(p.joint[PAN].vp > 0.8 && p.joint[PAN].vp < 1.5 && p.joint[PAN].tc == 0.0);
    check_profile(&p, &s, "dip above vc");

    /* v0 pointing away: back up (0.3^2 / 8 = 11 mm), turn, go; v1 pointing away: overshoot
     * q1 and come back to it */
    s = seg1(0, -0.3, 1, -0.4, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    double lo = 0, hi = 0;
    for (int k = 0; k <= 4000; ++k) {
        double q[2];
        ev(&p, T * k / 4000.0, q, NULL, NULL);
        lo = fmin(lo, q[PAN]);
        hi = fmax(hi, q[PAN]);
    }
    assert_true(fabs(lo - (-0.09 / 8)) < 1e-4 && fabs(hi - (1 + 0.16 / 8)) < 1e-4);
    check_profile(&p, &s, "pointing away");

    /* stop exactly at q1 from v0 = 0.8: a ramp alone, the boundary of what fits */
    s = seg1(0, 0.8, 0.08, 0, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(fabs(T - 0.2) < 1e-9);
    check_profile(&p, &s, "one ramp");
}

/* The mirror image of a profile is the profile of the mirrored segment. */
static void test_negative_direction(void **state)
{
    (void)state;
    const double cases[][4] = {{0.3, 0, -0.9, 0}, {0.2, -0.5, -0.8, -0.3}, {0, 0.2, -0.15, 0}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        const double *k = cases[c];
        const sr_reach_segment_t s = seg1(k[0], k[1], k[2], k[3], 1.2, 4);
        const sr_reach_segment_t m = seg1(-k[0], -k[1], -k[2], -k[3], 1.2, 4);
        sr_reach_profile_t p, pm;
        double T, Tm;
        assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
        assert_int_equal(sr_reach_profile_plan(&cfg, &m, &pm, &Tm), SR_OK);
        assert_true(T == Tm);
        assert_true(p.joint[PAN].vp < 0.0);
        for (int i = 0; i <= 100; ++i) {
            double q[2], qd[2], qdd[2], qm[2], qdm[2], qddm[2];
            ev(&p, T * i / 100.0, q, qd, qdd);
            ev(&pm, T * i / 100.0, qm, qdm, qddm);
            assert_true(q[PAN] == -qm[PAN] && qd[PAN] == -qdm[PAN] && qdd[PAN] == -qddm[PAN]);
        }
        check_profile(&p, &s, "negative direction");
    }
}

/* Equal positions and rest at both ends: duration 0, the joint stays; synchronised with a
 * moving joint it stays put the whole time. A bounce (v1 = -v0) rests between its ramps. */
static void test_equal_positions(void **state)
{
    (void)state;
    const double z[2] = {0.4, -0.2}, zero[2] = {0, 0};
    sr_reach_segment_t s = seg2(z, zero, z, zero, 1.2, 4);
    sr_reach_profile_t p;
    double T = -1;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(T == 0.0);
    double q[2], qd[2], qdd[2];
    ev(&p, 0.0, q, qd, qdd);
    assert_true(q[0] == 0.4 && q[1] == -0.2 && qd[0] == 0 && qd[1] == 0 && qdd[0] == 0);
    ev(&p, 3.0, q, qd, qdd); /* past the end: still there */
    assert_true(q[0] == 0.4 && q[1] == -0.2 && qd[0] == 0 && qd[1] == 0);

    const double q1[2] = {1.2, -0.2};
    s = seg2(z, zero, q1, zero, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(T > 0.5);
    for (int i = 0; i <= 200; ++i) {
        ev(&p, T * i / 200.0, q, qd, qdd);
        assert_true(q[TILT] == -0.2 && qd[TILT] == 0.0 && qdd[TILT] == 0.0);
    }
    check_profile(&p, &s, "one joint at rest");

    s = seg1(0.3, 0.6, 0.3, -0.6, 1.2, 4);
    s.q0[TILT] = 0;
    s.q1[TILT] = 1.0; /* long: the bounce must wait at zero speed */
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(p.joint[PAN].vp == 0.0 && p.joint[PAN].tc > 0.5);
    check_profile(&p, &s, "bounce with a rest");
}

/* Both joints end together; the faster one cruises slower than its vc, the slower one at
 * its vc; planned alone the faster one would be done sooner. */
static void test_synchronised(void **state)
{
    (void)state;
    const double q0[2] = {-1.0, 0.1}, v0[2] = {0.0, 0.2}, q1[2] = {1.0, 0.5}, v1[2] = {0.3, 0};
    const sr_reach_segment_t s = seg2(q0, v0, q1, v1, 1.2, 4);
    sr_reach_profile_t p;
    double T;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    assert_true(p.joint[PAN].vp == 1.2);
    assert_true(p.joint[TILT].vp > 0.0 && p.joint[TILT].vp < 1.2);
    assert_true(fabs(p.joint[PAN].end - T) < 1e-12 && fabs(p.joint[TILT].end - T) < 1e-9);
    /* alone (the pan at rest), the tilt is faster */
    sr_reach_segment_t alone = s;
    alone.q0[PAN] = alone.q1[PAN] = 0;
    alone.v0[PAN] = alone.v1[PAN] = 0;
    sr_reach_profile_t pa;
    double Ta;
    assert_int_equal(sr_reach_profile_plan(&cfg, &alone, &pa, &Ta), SR_OK);
    assert_true(Ta < T - 0.5);
    check_profile(&p, &s, "synchronised");

    /* a stretched triangle: the short joint becomes a trapezoid at a lower cruise */
    const double a0[2] = {0, 0}, a1[2] = {1.5, 0.1}, zero[2] = {0, 0};
    const sr_reach_segment_t t = seg2(a0, zero, a1, zero, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &t, &p, &T), SR_OK);
    assert_true(p.joint[TILT].tc > 0.0 && p.joint[TILT].vp < sqrt(0.4));
    /* its cruise speed is that of the trapezoid with 0.1 rad in T: vp (T - vp / a) = d */
    const double vp = p.joint[TILT].vp;
    assert_true(fabs(vp * (T - vp / 4.0) - 0.1) < 1e-9);
    check_profile(&p, &t, "stretched triangle");
}

/* Seeded random segments: every accepted one passes check_profile; every refusal is one
 * that an independent brute-force search over peak speeds confirms. */
static double ramps_ref(double v0, double vp, double v1, double a)
{
    /* the ramps' displacement phase by phase: constant acceleration +-a over |dv| / a */
    const double a1 = vp >= v0 ? a : -a, a3 = v1 >= vp ? a : -a;
    const double t1 = (vp - v0) / a1, t3 = (v1 - vp) / a3;
    return v0 * t1 + 0.5 * a1 * t1 * t1 + vp * t3 + 0.5 * a3 * t3 * t3;
}

/* Over a grid of peaks in the direction of travel (d >= 0 after mirroring): whether one fits
 * with margin, and the longest duration among those that fit. */
static bool brute_fits(double d, double v0, double v1, double a, double vmax, double *t_max)
{
    const double s = d < 0 ? -1.0 : 1.0;
    d *= s;
    v0 *= s;
    v1 *= s;
    bool any = false;
    *t_max = 0.0;
    for (int k = 1; k <= 20000; ++k) {
        const double vp = vmax * k / 20000.0;
        const double r = ramps_ref(v0, vp, v1, a);
        if (r <= d - 1e-7) {
            any = true;
            *t_max = fmax(*t_max, fabs(vp - v0) / a + fabs(v1 - vp) / a + (d - r) / vp);
        }
    }
    return any;
}

static void test_profile_property(void **state)
{
    (void)state;
    const uint64_t seed = (uint64_t)env_long("SR_TEST_SEED", 20070410);
    const long n = env_long("SR_TEST_CASES", 256);
    uint64_t rs = seed;
    sr_reach_config_t wide = cfg; /* to see the profiles that overshoot the limits */
    for (int i = 0; i < 2; ++i) {
        wide.q_lo[i] -= 10.0;
        wide.q_hi[i] += 10.0;
    }
    int n_ok = 0, n_unreach = 0, n_limit = 0;
    for (long c = 0; c < n; ++c) {
        sr_reach_segment_t s;
        for (int i = 0; i < 2; ++i) {
            s.q0[i] = rng_uniform(&rs, cfg.q_lo[i], cfg.q_hi[i]);
            /* often short moves, where the refusals are */
            s.q1[i] = (rng_next(&rs) & 1) ? rng_uniform(&rs, cfg.q_lo[i], cfg.q_hi[i])
                                          : fmin(fmax(s.q0[i] + rng_uniform(&rs, -0.3, 0.3),
                                                      cfg.q_lo[i]), cfg.q_hi[i]);
            s.v0[i] = rng_uniform(&rs, -cfg.v_max[i], cfg.v_max[i]);
            s.v1[i] = rng_uniform(&rs, -cfg.v_max[i], cfg.v_max[i]);
            if (rng_next(&rs) % 4 == 0)
                s.v0[i] = 0.0;
            if (rng_next(&rs) % 4 == 0)
                s.v1[i] = 0.0;
            s.vc[i] = rng_uniform(&rs, 0.1, cfg.v_max[i]);
            s.a[i] = rng_uniform(&rs, 0.5, cfg.a_max[i]);
        }
        char what[160];
        snprintf(what, sizeof what, "seed %llu case %ld", (unsigned long long)seed, c);
        sr_reach_profile_t p;
        double T;
        const sr_status st = sr_reach_profile_plan(&cfg, &s, &p, &T);
        if (st == SR_OK) {
            ++n_ok;
            check_profile(&p, &s, what);
            continue;
        }
        if (st == SR_E_JOINT_LIMIT) {
            ++n_limit;
            /* planned without the limits, the profile does leave them */
            assert_int_equal(sr_reach_profile_plan(&wide, &s, &p, &T), SR_OK);
            double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
            for (int k = 0; k <= 20000; ++k) {
                double q[2];
                ev(&p, T * k / 20000.0, q, NULL, NULL);
                for (int i = 0; i < 2; ++i) {
                    lo[i] = fmin(lo[i], q[i]);
                    hi[i] = fmax(hi[i], q[i]);
                }
            }
            if (!(lo[0] < cfg.q_lo[0] + 1e-6 || hi[0] > cfg.q_hi[0] - 1e-6
                  || lo[1] < cfg.q_lo[1] + 1e-6 || hi[1] > cfg.q_hi[1] - 1e-6))
                fail_msg("%s: refused for a joint limit it stays within", what);
            continue;
        }
        if (st != SR_E_RAMP_INFEASIBLE)
            fail_msg("%s: status %d", what, st);
        ++n_unreach;
        bool fits[2];
        double t_max[2];
        for (int i = 0; i < 2; ++i)
            fits[i] = brute_fits(s.q1[i] - s.q0[i], s.v0[i], s.v1[i], s.a[i], cfg.v_max[i],
                                 &t_max[i]);
        if (fits[0] && fits[1]) {
            /* both fit alone: then the faster cannot take as long as the slower needs */
            sr_reach_segment_t one = s;
            double Ti[2];
            for (int i = 0; i < 2; ++i) {
                one = s;
                const int o = 1 - i;
                one.q0[o] = one.q1[o] = 0.0;
                one.v0[o] = one.v1[o] = 0.0;
                const sr_status st1 = sr_reach_profile_plan(&wide, &one, &p, &Ti[i]);
                if (st1 != SR_OK)
                    fail_msg("%s: joint %d alone: status %d (d %.17g v0 %.17g v1 %.17g a %.17g vc %.17g)",
                             what, i, st1, s.q1[i] - s.q0[i], s.v0[i], s.v1[i], s.a[i], s.vc[i]);
            }
            const int fast = Ti[0] < Ti[1] ? 0 : 1;
            if (!(t_max[fast] < Ti[1 - fast] + 1e-3))
                fail_msg("%s: refused, but joint %d can take %.4f s >= %.4f s", what, fast,
                         t_max[fast], Ti[1 - fast]);
        }
    }
    /* enough cases exercise every outcome (accepted, unreachable, over a limit; the shares:
     * docs/reach.md) */
    if (n >= 64 && !(n_ok > n / 4 && n_unreach > 0 && n_limit > 0))
        fail_msg("seed %llu: %d accepted, %d unreachable, %d over a limit of %ld",
                 (unsigned long long)seed, n_ok, n_unreach, n_limit, n);
    printf("segments: %d accepted, %d unreachable, %d over a limit of %ld\n", n_ok, n_unreach,
           n_limit, n);
}

/* ---- refusals ------------------------------------------------------------------------ */

static void test_infeasible(void **state)
{
    (void)state;
    sr_reach_profile_t p, before;
    memset(&before, 0x5a, sizeof before);
    p = before;
    double T = 42.0;
    struct {
        const char *what;
        sr_reach_segment_t s;
    } cases[] = {
        /* v0 1.5 needs 0.28 rad to stop; 0.1 rad left */
        {"too fast to stop", seg1(0, 1.5, 0.1, 0, 1.2, 4)},
        {"too fast to stop, negative", seg1(0, -1.5, -0.1, 0, 1.2, 4)},
        /* v1 1.5 needs 0.28 rad to reach from rest */
        {"v1 not reachable", seg1(0, 0, 0.1, 1.5, 1.2, 4)},
        /* 1.5 -> 0.2 needs 0.276 rad */
        {"cannot slow to v1", seg1(0, 1.5, 0.2, 0.2, 1.2, 4)},
        /* equal positions, both speeds forward: it would have to loop */
        {"loop at equal positions", seg1(0.5, 0.5, 0.5, 0.5, 1.2, 4)},
        {"leave and return", seg1(0.5, 0.0, 0.5, 0.4, 1.2, 4)},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        if (sr_reach_profile_plan(&cfg, &cases[c].s, &p, &T) != SR_E_RAMP_INFEASIBLE)
            fail_msg("%s: accepted", cases[c].what);
        assert_memory_equal(&p, &before, sizeof p); /* nothing written */
        assert_true(T == 42.0);
    }
    /* Each joint fine alone, not together: the tilt must pass 0.05 rad at 1.2 rad/s and so
     * cannot take the pan's 2 s. */
    const double q0[2] = {-1.0, 0.0}, v0[2] = {0, 1.2}, q1[2] = {1.0, 0.05}, v1[2] = {0, 1.2};
    sr_reach_segment_t s = seg2(q0, v0, q1, v1, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_RAMP_INFEASIBLE);
    s.q1[PAN] = s.q0[PAN] = 0.0;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    /* out of the limits: speeds, cruise, acceleration */
    s = seg1(0, 0, 1, 0, 1.2, 4);
    s.v0[TILT] = 1.6;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    s = seg1(0, 0, 1, -1.51, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    s = seg1(0, 0, 1, 0, 0.0, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    s = seg1(0, 0, 1, 0, -1.0, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    s = seg1(0, 0, 1, 0, 1.6, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    s = seg1(0, 0, 1, 0, 1.2, 0.0);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    s = seg1(0, 0, 1, 0, 1.2, 5.5);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_E_LIMIT);
    /* null pointers */
    s = seg1(0, 0, 1, 0, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(NULL, &s, &p, &T), SR_E_ARG);
    assert_int_equal(sr_reach_profile_plan(&cfg, NULL, &p, &T), SR_E_ARG);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, NULL, &T), SR_E_ARG);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_OK);
}

/* ---- lowering v1 (sr_reach_clip_v1) --------------------------------------------------- */

/* The segment with v1 scaled by s; whether it plans. */
static sr_status plan_v1_scaled(const sr_reach_segment_t *s, double k)
{
    sr_reach_segment_t x = *s;
    for (int i = 0; i < 2; ++i)
        x.v1[i] = k * s->v1[i];
    sr_reach_profile_t p;
    return sr_reach_profile_plan(&cfg, &x, &p, NULL);
}

/* What any lowered v1 satisfies: the segment as given but v1 = sc * v1, sc in [0, 1), the
 * profile valid (check_profile), sc the largest by the bisection's resolution (sc + 2^-32
 * does not plan), and v1 = 0 plans. */
static void check_clipped(const sr_reach_segment_t *s, const sr_reach_segment_t *out, double sc,
                          const char *what)
{
    const double eps = ldexp(1.0, -SR_REACH_CLIP_BISECT);
    if (!(sc >= 0.0 && sc < 1.0))
        fail_msg("%s: factor %.17g", what, sc);
    for (int i = 0; i < 2; ++i)
        if (out->q0[i] != s->q0[i] || out->v0[i] != s->v0[i] || out->vc[i] != s->vc[i]
            || out->q1[i] != s->q1[i] || out->a[i] != s->a[i] || out->v1[i] != sc * s->v1[i])
            fail_msg("%s: joint %d changed beyond v1 = s v1", what, i);
    sr_reach_profile_t p;
    assert_int_equal(sr_reach_profile_plan(&cfg, out, &p, NULL), SR_OK);
    check_profile(&p, out, what);
    if (plan_v1_scaled(s, sc + eps) == SR_OK)
        fail_msg("%s: %.17g plans, %.17g + 2^-%d too", what, sc, sc, SR_REACH_CLIP_BISECT);
    assert_int_equal(plan_v1_scaled(s, 0.0), SR_OK);
}

/* A segment that plans is kept bit for bit. A v1 the ramp cannot honour is lowered, both
 * joints by one factor, to the bound the ramp gives by hand; a segment that no v1 rescues
 * is refused as the plan refuses it, with nothing written. sr_reach_profile_plan and
 * sr_reach_start keep refusing the segment as given. */
static void test_clip_v1(void **state)
{
    (void)state;
    sr_reach_segment_t out, before;
    memset(&before, 0x5a, sizeof before);
    double sc = -1.0;
    sr_reach_t r;
    sr_reach_profile_t p;
    /* plans as given */
    sr_reach_segment_t s = seg1(0, 0, 1, 0.8, 1.2, 4);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, &sc), SR_OK);
    assert_true(sc == 1.0);
    assert_memory_equal(&out, &s, sizeof s);
    /* v1 1.5 after 0.1 rad from rest: the ramp reaches at most sqrt(2 a d) = sqrt(0.8) */
    s = seg1(0, 0, 0.1, 1.5, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_E_RAMP_INFEASIBLE);
    assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_E_RAMP_INFEASIBLE);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, &sc), SR_OK);
    check_clipped(&s, &out, sc, "v1 not reachable");
    if (!(fabs(out.v1[PAN] - sqrt(0.8)) < 1e-6))
        fail_msg("v1 lowered to %.9f, the ramp reaches %.9f", out.v1[PAN], sqrt(0.8));
    assert_int_equal(sr_reach_start(&r, &cfg, &out), SR_OK);
    assert_true(r.prof.joint[PAN].v1 == out.v1[PAN]);
    /* Both joints by one factor, the bound from the synchronisation: the tilt (0.1 rad,
     * from 0.3 rad/s) cannot keep moving for the pan's second unless its ramps through
     * zero fit, v0^2 + v1^2 <= 2 a d: v1 tilt at most sqrt(0.71). */
    const double q0[2] = {-0.5, 0.0}, v0[2] = {0.0, 0.3}, q1[2] = {0.5, 0.1},
                 v1[2] = {0.6, 0.85};
    s = seg2(q0, v0, q1, v1, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_E_RAMP_INFEASIBLE);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, &sc), SR_OK);
    check_clipped(&s, &out, sc, "synchronisation");
    if (!(fabs(out.v1[TILT] - sqrt(0.71)) < 1e-6))
        fail_msg("tilt v1 lowered to %.9f, the bound is %.9f", out.v1[TILT], sqrt(0.71));
    assert_true(out.v1[PAN] == sc * 0.6 && out.v1[PAN] > 0.59);
    /* in place */
    sr_reach_segment_t in = s;
    double sc2 = -1.0;
    assert_int_equal(sr_reach_clip_v1(&cfg, &in, &in, &sc2), SR_OK);
    assert_true(sc2 == sc);
    assert_memory_equal(&in, &out, sizeof in);
    /* Not even v1 = 0 plans: refused, nothing written. The tilt passes 0.05 rad at 1.2
     * rad/s (0.18 rad to stop) and cannot take the pan's 2 s at speed; v0 1.5 needs 0.28
     * rad to stop, and cannot run on at 1.5 for the 0.55 s the tilt needs for 0.3 rad. */
    const double q0b[2] = {-1.0, 0.0}, v0b[2] = {0, 1.2}, q1b[2] = {1.0, 0.05},
                 v1b[2] = {0, 1.2};
    const double q0c[2] = {0.0, 0.0}, v0c[2] = {1.5, 0}, q1c[2] = {0.1, 0.3},
                 v1c[2] = {1.5, 0};
    const sr_reach_segment_t refused[] = {seg2(q0b, v0b, q1b, v1b, 1.2, 4),
                                          seg2(q0c, v0c, q1c, v1c, 1.2, 4),
                                          seg1(0, 1.5, 0.1, 0, 1.2, 4),
                                          seg1(0.5, 0.5, 0.5, 0.5, 1.2, 4)};
    for (size_t c = 0; c < sizeof refused / sizeof refused[0]; ++c) {
        out = before;
        sc = -1.0;
        assert_int_equal(sr_reach_clip_v1(&cfg, &refused[c], &out, &sc), SR_E_RAMP_INFEASIBLE);
        assert_int_equal(plan_v1_scaled(&refused[c], 0.0), SR_E_RAMP_INFEASIBLE);
        assert_memory_equal(&out, &before, sizeof out);
        assert_true(sc == -1.0);
    }
    /* Any other refusal as the plan gives it: no lowering of v1 for those. */
    s = seg1(0, 0, 0.1, 1.6, 1.2, 4);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, &sc), SR_E_LIMIT);
    s = seg1(0, 0, 3.0, 0.5, 1.2, 4);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, &sc), SR_E_JOINT_LIMIT);
    s = seg1(0, 0, 0.1, NAN, 1.2, 4);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, &sc), SR_E_NOT_FINITE);
    sr_reach_config_t bad = cfg;
    bad.kp = -1.0;
    s = seg1(0, 0, 0.1, 1.5, 1.2, 4);
    assert_int_equal(sr_reach_clip_v1(&bad, &s, &out, &sc), SR_E_CONFIG);
    assert_memory_equal(&out, &before, sizeof out);
    assert_int_equal(sr_reach_clip_v1(NULL, &s, &out, &sc), SR_E_ARG);
    assert_int_equal(sr_reach_clip_v1(&cfg, NULL, &out, &sc), SR_E_ARG);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, NULL, &sc), SR_E_ARG);
    assert_int_equal(sr_reach_clip_v1(&cfg, &s, &out, NULL), SR_E_ARG);
}

/* Property test: random segments of the letters' kind (v0 and v1 along the travel or 0,
 * often short moves and fast way-points, where v1 does not fit). Every infeasible one is
 * either lowered (check_clipped) or refused with v1 = 0 refused too. */
static void test_clip_v1_property(void **state)
{
    (void)state;
    const uint64_t seed = (uint64_t)env_long("SR_TEST_SEED", 20070410);
    const long n = env_long("SR_TEST_CASES", 256);
    uint64_t rs = seed;
    long n_ok = 0, n_clipped = 0, n_refused = 0;
    for (long c = 0; c < n; ++c) {
        sr_reach_segment_t s;
        for (int i = 0; i < 2; ++i) {
            s.q0[i] = rng_uniform(&rs, -0.8, 0.8);
            const double d = rng_uniform(&rs, -0.6, 0.6), dir = d < 0.0 ? -1.0 : 1.0;
            s.q1[i] = s.q0[i] + d;
            /* a hand-over: slightly backwards at most, as the post-condition allows */
            s.v0[i] = (rng_next(&rs) % 4 == 0) ? 0.0 : dir * rng_uniform(&rs, -0.1, 1.5);
            s.v1[i] = (rng_next(&rs) % 4 == 0) ? 0.0 : dir * rng_uniform(&rs, 0.0, 1.5);
            s.vc[i] = cfg.v_cruise[i];
            s.a[i] = cfg.accel[i];
        }
        char what[96];
        snprintf(what, sizeof what, "seed %llu case %ld", (unsigned long long)seed, c);
        sr_reach_segment_t out, before;
        memset(&before, 0x5a, sizeof before);
        out = before;
        double sc = -1.0;
        const sr_status plan = plan_v1_scaled(&s, 1.0);
        const sr_status st = sr_reach_clip_v1(&cfg, &s, &out, &sc);
        if (plan != SR_E_RAMP_INFEASIBLE) {
            assert_int_equal(st, plan);
            if (st == SR_OK) {
                ++n_ok;
                assert_true(sc == 1.0);
                assert_memory_equal(&out, &s, sizeof s);
            }
            continue;
        }
        if (st == SR_OK) {
            ++n_clipped;
            check_clipped(&s, &out, sc, what);
        } else {
            ++n_refused;
            if (st != SR_E_RAMP_INFEASIBLE || plan_v1_scaled(&s, 0.0) == SR_OK)
                fail_msg("%s: refused (%d), but v1 = 0 plans", what, st);
            assert_memory_equal(&out, &before, sizeof out);
        }
    }
    /* every outcome occurs: planned as given, lowered, refused (the shares: docs/reach.md) */
    if (n >= 64 && !(n_ok > n / 4 && n_clipped > n / 10 && n_refused > 0))
        fail_msg("seed %llu: %ld as given, %ld lowered, %ld refused of %ld",
                 (unsigned long long)seed, n_ok, n_clipped, n_refused, n);
    printf("v1 lowering: %ld as given, %ld lowered, %ld refused of %ld\n", n_ok, n_clipped,
           n_refused, n);
}

/* NaN or inf anywhere in a segment, in the time of eval, the measured state or dt. */
static void test_not_finite(void **state)
{
    (void)state;
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int f = 0; f < 12; ++f)
        for (int b = 0; b < 3; ++b) {
            sr_reach_segment_t s = seg1(0, 0, 1, 0, 1.2, 4);
            double *fields[12] = {&s.q0[0], &s.q0[1], &s.v0[0], &s.v0[1], &s.vc[0], &s.vc[1],
                                  &s.q1[0], &s.q1[1], &s.v1[0], &s.v1[1], &s.a[0], &s.a[1]};
            *fields[f] = bad[b];
            sr_reach_profile_t p;
            if (sr_reach_profile_plan(&cfg, &s, &p, NULL) != SR_E_NOT_FINITE)
                fail_msg("field %d = %g not refused", f, bad[b]);
            sr_reach_t r;
            assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_E_NOT_FINITE);
            assert_false(r.started);
        }
    const sr_reach_segment_t s = seg1(0, 0, 1, 0, 1.2, 4);
    sr_reach_profile_t p;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_OK);
    double q[2] = {7, 7};
    assert_int_equal(sr_reach_profile_eval(&p, NAN, q, NULL, NULL), SR_E_NOT_FINITE);
    assert_int_equal(sr_reach_profile_eval(&p, INFINITY, q, NULL, NULL), SR_E_NOT_FINITE);
    assert_int_equal(sr_reach_profile_eval(&p, -0.01, q, NULL, NULL), SR_E_ARG);
    assert_int_equal(sr_reach_profile_eval(NULL, 0.0, q, NULL, NULL), SR_E_ARG);
    assert_true(q[0] == 7 && q[1] == 7);

    sr_reach_t r;
    assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_OK);
    const double good_q[2] = {0, 0}, good_qd[2] = {0, 0};
    for (int k = 0; k < 4; ++k)
        for (int b = 0; b < 3; ++b) {
            double mq[2] = {0, 0}, mqd[2] = {0, 0};
            if (k < 2)
                mq[k] = bad[b];
            else
                mqd[k - 2] = bad[b];
            double tau[2] = {7, 7};
            assert_int_equal(sr_reach_step(&r, mq, mqd, DT, tau), SR_E_NOT_FINITE);
            assert_true(tau[0] == 7 && tau[1] == 7);
            assert_false(sr_reach_post(&r, mq, mqd));
        }
    double tau[2] = {7, 7};
    assert_int_equal(sr_reach_step(&r, good_q, good_qd, NAN, tau), SR_E_NOT_FINITE);
    assert_int_equal(sr_reach_step(&r, good_q, good_qd, 0.0, tau), SR_E_ARG);
    assert_int_equal(sr_reach_step(&r, good_q, good_qd, -DT, tau), SR_E_ARG);
    assert_true(tau[0] == 7 && tau[1] == 7);
    assert_true(r.t == 0.0 && r.steps == 0); /* refused steps leave no trace */
    /* Finite speeds the arm's model overflows on (velocity products: inf - inf). */
    const double tilted[2] = {0.0, 0.5};   /* the pan's inertia then turns with the tilt */
    const double huge[2][2] = {{1e300, 1e300}, {-1e300, 1e300}};
    for (int k = 0; k < 2; ++k) {
        const double integ0 = r.integ[0], integ1 = r.integ[1];
        assert_int_equal(sr_reach_step(&r, tilted, huge[k], DT, tau), SR_E_NOT_FINITE);
        assert_true(tau[0] == 7 && tau[1] == 7);
        assert_true(r.integ[0] == integ0 && r.integ[1] == integ1);
    }
    assert_true(r.t == 0.0 && r.steps == 0);
    assert_int_equal(sr_reach_step(&r, good_q, good_qd, DT, tau), SR_OK);
}

/* Way-points beyond the joint limits, and profiles that would overshoot them. */
static void test_joint_limits(void **state)
{
    (void)state;
    sr_reach_profile_t p;
    for (int i = 0; i < 2; ++i) {
        const double lim[2] = {cfg.q_lo[i], cfg.q_hi[i]};
        for (int side = 0; side < 2; ++side) {
            const double out = lim[side] + (side ? 1e-9 : -1e-9);
            for (int which = 0; which < 2; ++which) {
                const double z[2] = {0, 0};
                double a[2] = {0, 0}, b[2] = {0.1, 0.1};
                if (which == 0)
                    a[i] = out;
                else
                    b[i] = out;
                const sr_reach_segment_t s = seg2(a, z, b, z, 1.2, 4);
                if (sr_reach_profile_plan(&cfg, &s, &p, NULL) != SR_E_JOINT_LIMIT)
                    fail_msg("joint %d %s at %.9f accepted", i, which ? "q1" : "q0", out);
                sr_reach_t r;
                assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_E_JOINT_LIMIT);
            }
            /* on the limit itself is fine */
            const double z[2] = {0, 0};
            double b[2] = {0.1, 0.1};
            b[i] = lim[side];
            const sr_reach_segment_t s = seg2(z, z, b, z, 1.2, 4);
            assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_OK);
        }
    }
    /* tilt 1.0 -> 1.39 arriving at -1.0 rad/s: overshoots q1 by 1/8 rad past 1.4 */
    double a[2] = {0, 1.0}, b[2] = {0, 1.39}, z[2] = {0, 0}, v1[2] = {0, -1.0};
    sr_reach_segment_t s = seg2(a, z, b, v1, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_E_JOINT_LIMIT);
    b[TILT] = 1.38;
    v1[TILT] = -0.3; /* 11 mm past 1.38: within */
    s = seg2(a, z, b, v1, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_OK);
    /* pan starting at -2.85 moving away at -1 rad/s: backs up past -2.9 */
    a[PAN] = -2.85;
    b[PAN] = -2.0;
    double v0[2] = {-1.0, 0};
    s = seg2(a, v0, b, z, 1.2, 4);
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, NULL), SR_E_JOINT_LIMIT);
}

static void test_params(void **state)
{
    (void)state;
    const double q[2] = {0.1, -0.2}, qd[2] = {0.3, -0.4};
    double params[SR_REACH_N_PARAMS];
    assert_int_equal(sr_reach_start_params(q, qd, params), SR_OK);
    params[SR_REACH_P_Q1_PAN] = 0.9;
    params[SR_REACH_P_Q1_TILT] = 0.5;
    params[SR_REACH_P_V1_PAN] = 0.6;
    params[SR_REACH_P_V1_TILT] = 0.0;
    sr_reach_segment_t s;
    assert_int_equal(sr_reach_segment_from_params(&cfg, params, &s), SR_OK);
    assert_true(s.q0[0] == 0.1 && s.q0[1] == -0.2 && s.v0[0] == 0.3 && s.v0[1] == -0.4);
    assert_true(s.q1[0] == 0.9 && s.q1[1] == 0.5 && s.v1[0] == 0.6 && s.v1[1] == 0.0);
    assert_true(s.vc[0] == SR_REACH_V_CRUISE && s.a[1] == SR_REACH_ACCEL);
    assert_int_equal(sr_reach_segment_from_params(NULL, params, &s), SR_E_ARG);
    assert_int_equal(sr_reach_start_params(NULL, qd, params), SR_E_ARG);
    assert_int_equal(SR_REACH_N_PARAMS, SR_MAX_PARAMS_PER_ACTION);
}

/* ---- closed loop --------------------------------------------------------------------- */

/* The test's own 2-joint arm, written from the physics, not from the controller: pan
 * inertia a + b cos^2(q_tilt), tilt inertia, viscous damping, gravity on the tilt, the
 * velocity-product torques of the pan inertia changing with the tilt, torques clipped by
 * the servo; the torque held over each 10 ms period, integrated in 1 ms sub-steps
 * (semi-implicit Euler). */
typedef struct {
    double q[2], qd[2];
    double j_pan, j_pan_link, j_tilt, b[2], mgc, tmax[2];
    double coulomb;  /* dry friction [N m], smoothed over 0.01 rad/s */
} arm_t;

static arm_t arm_default(void)
{
    return (arm_t){.j_pan = 0.0045, .j_pan_link = 0.5735, .j_tilt = 0.575, .b = {0.5, 0.5},
                   .mgc = 11.0, .tmax = {20.0, 20.0}};
}

static void arm_step(arm_t *a, const double cmd[2])
{
    double tau[2];
    for (int i = 0; i < 2; ++i)
        tau[i] = fmax(-a->tmax[i], fmin(a->tmax[i], cmd[i]));
    const double h = DT / 10;
    for (int k = 0; k < 10; ++k) {
        const double c = cos(a->q[1]), s = sin(a->q[1]);
        const double j1 = a->j_pan + a->j_pan_link * c * c, dj1 = -2 * a->j_pan_link * s * c;
        const double f0 = a->coulomb * tanh(a->qd[0] / 0.01);
        const double f1 = a->coulomb * tanh(a->qd[1] / 0.01);
        const double acc0 = (tau[0] - a->b[0] * a->qd[0] - f0 - dj1 * a->qd[0] * a->qd[1]) / j1;
        const double acc1 = (tau[1] - a->b[1] * a->qd[1] - f1
                             + 0.5 * dj1 * a->qd[0] * a->qd[0] - a->mgc * c) / a->j_tilt;
        a->qd[0] += acc0 * h;
        a->qd[1] += acc1 * h;
        a->q[0] += a->qd[0] * h;
        a->q[1] += a->qd[1] * h;
    }
}

typedef struct {
    sr_status status;
    int ticks;            /* until SR_DONE */
    double max_err;       /* |reference - plant| over the profile, both joints [rad] */
    double max_tau;       /* |command| */
    int sat_ticks;        /* ticks with a clipped command */
    double overshoot;     /* past q1 along the direction of travel (v1 = 0) [rad] */
} loop_t;

static loop_t run_reach(arm_t *arm, const sr_reach_config_t *c, const sr_reach_segment_t *s,
                        double t_max)
{
    sr_reach_t r;
    loop_t out = {.status = SR_OK, .ticks = -1};
    assert_int_equal(sr_reach_start(&r, c, s), SR_OK);
    for (int k = 0; k < (int)(t_max / DT); ++k) {
        double tau[2];
        out.status = sr_reach_step(&r, arm->q, arm->qd, DT, tau);
        if (out.status == SR_DONE) {
            out.ticks = k;
            return out;
        }
        if (out.status != SR_OK)
            return out;
        const double t = k * DT;
        if (t <= r.prof.duration) {
            double qr[2];
            ev(&r.prof, t, qr, NULL, NULL);
            for (int i = 0; i < 2; ++i)
                out.max_err = fmax(out.max_err, fabs(qr[i] - arm->q[i]));
        }
        for (int i = 0; i < 2; ++i) {
            const double dir = s->q1[i] >= s->q0[i] ? 1.0 : -1.0;
            if (s->v1[i] == 0.0)
                out.overshoot = fmax(out.overshoot, dir * (arm->q[i] - s->q1[i]));
        }
        for (int i = 0; i < 2; ++i) {
            out.max_tau = fmax(out.max_tau, fabs(tau[i]));
            assert_true(fabs(tau[i]) <= c->torque_max[i]);
        }
        out.sat_ticks += r.saturated[0] || r.saturated[1];
        arm_step(arm, tau);
    }
    return out;
}

static void assert_post(const arm_t *arm, const sr_reach_segment_t *s, const char *what)
{
    for (int i = 0; i < 2; ++i)
        if (fabs(arm->q[i] - s->q1[i]) > SR_REACH_TOL_Q || fabs(arm->qd[i] - s->v1[i]) > SR_REACH_TOL_V)
            fail_msg("%s: joint %d ended at (%.4f, %.4f), goal (%.4f, %.4f)", what, i,
                     arm->q[i], arm->qd[i], s->q1[i], s->v1[i]);
}

static void test_closed_loop(void **state)
{
    (void)state;
    const struct {
        double q0[2], v0[2], q1[2], v1[2];
    } cases[] = {
        {{-0.5, -0.3}, {0, 0}, {0.8, 0.4}, {0, 0}},
        {{0.8, 0.4}, {0, 0}, {-0.5, -0.3}, {0, 0}},
        {{0.0, 1.0}, {0, 0}, {1.5, 1.3}, {0, 0}},   /* steep: light pan */
        {{0.0, -0.5}, {0, 0}, {0.1, 0.6}, {0, 0}},
        {{-1.0, 0.0}, {0.4, 0.3}, {0.5, 0.5}, {0.8, 0.4}}, /* arriving at speed */
        {{0.2, 0.2}, {0.0, 0.0}, {0.2, 0.9}, {0.0, -0.5}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        const sr_reach_segment_t s = seg2(cases[c].q0, cases[c].v0, cases[c].q1, cases[c].v1,
                                          SR_REACH_V_CRUISE, SR_REACH_ACCEL);
        arm_t arm = arm_default();
        for (int i = 0; i < 2; ++i) {
            arm.q[i] = s.q0[i];
            arm.qd[i] = s.v0[i];
        }
        sr_reach_profile_t p;
        double T;
        assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
        const loop_t r = run_reach(&arm, &cfg, &s, T + 2.0);
        char what[64];
        snprintf(what, sizeof what, "case %zu", c);
        if (r.status != SR_DONE)
            fail_msg("%s: status %d", what, r.status);
        assert_post(&arm, &s, what);
        if (r.max_err > 0.001 || r.ticks * DT > T + 0.2 || r.ticks * DT < T - 0.1
            || r.overshoot > 0.005)
            fail_msg("%s: max tracking error %.4f rad, done at %.2f s for T = %.2f s", what,
                     r.max_err, r.ticks * DT, T);
        assert_int_equal(r.sat_ticks, 0);
    }
}

/* The plant is not the model: 30 % more inertia, 15 % more gravity, twice the damping and
 * the simulator's 0.4 N m of dry friction; or 30 % less, 15 % less, no damping. */
static void test_closed_loop_wrong_model(void **state)
{
    (void)state;
    const double q0[2] = {-0.8, -0.4}, q1[2] = {0.9, 0.7}, z[2] = {0, 0};
    const sr_reach_segment_t s = seg2(q0, z, q1, z, SR_REACH_V_CRUISE, SR_REACH_ACCEL);
    const double scale[][3] = {{1.3, 1.15, 2.0}, {0.7, 0.85, 0.0}};
    for (size_t c = 0; c < 2; ++c) {
        arm_t arm = arm_default();
        arm.j_pan *= scale[c][0];
        arm.j_pan_link *= scale[c][0];
        arm.j_tilt *= scale[c][0];
        arm.mgc *= scale[c][1];
        arm.b[0] *= scale[c][2];
        arm.b[1] *= scale[c][2];
        arm.coulomb = c == 0 ? 0.4 : 0.0;
        for (int i = 0; i < 2; ++i)
            arm.q[i] = s.q0[i];
        sr_reach_profile_t p;
        double T;
        assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
        const loop_t r = run_reach(&arm, &cfg, &s, T + 2.0);
        assert_int_equal(r.status, SR_DONE);
        assert_post(&arm, &s, "wrong model");
        if (r.max_err > 0.015 || r.ticks * DT > T + 0.5)
            fail_msg("case %zu: max tracking error %.4f rad, done at %.2f s for T = %.2f s", c,
                     r.max_err, r.ticks * DT, T);
    }
}

/* A heavy payload (3x the inertia, 13 N m of gravity) and commands limited to 14 N m:
 * lifting saturates, the arm lags the profile, then settles on q1 without a wind-up
 * overshoot, the commands never beyond the limit. (Without the anti-windup the tilt
 * overshoots by 0.16 rad and the reach times out.) */
static void test_closed_loop_torque_limited(void **state)
{
    (void)state;
    sr_reach_config_t c = cfg;
    c.torque_max[PAN] = c.torque_max[TILT] = 14.0;
    assert_int_equal(sr_reach_config_validate(&c), SR_OK);
    const double q0[2] = {-1.0, -0.6}, q1[2] = {1.0, 0.8}, z[2] = {0, 0};
    const sr_reach_segment_t s = seg2(q0, z, q1, z, SR_REACH_V_CRUISE, SR_REACH_ACCEL);
    arm_t arm = arm_default();
    arm.j_pan *= 3.0;
    arm.j_pan_link *= 3.0;
    arm.j_tilt *= 3.0;
    arm.mgc = 13.0;
    for (int i = 0; i < 2; ++i)
        arm.q[i] = s.q0[i];
    sr_reach_profile_t p;
    double T;
    assert_int_equal(sr_reach_profile_plan(&c, &s, &p, &T), SR_OK);
    const loop_t r = run_reach(&arm, &c, &s, T + c.overrun);
    if (r.status != SR_DONE)
        fail_msg("status %d (max error %.3f, saturated %d ticks)", r.status, r.max_err,
                 r.sat_ticks);
    assert_post(&arm, &s, "torque-limited");
    assert_true(r.sat_ticks >= 20);     /* it was torque-limited */
    assert_true(r.max_tau <= 14.0);
    assert_true(r.max_err > 0.02);      /* and lagged for it */
    if (r.overshoot > 0.03)
        fail_msg("overshoot %.4f rad past q1", r.overshoot);
}

/* A letter-like sequence of way-points with free velocities at the inner ones, each reach
 * started from the measured state (the executor's binding of parameters 0..3) as soon as
 * the previous one is done, in the same tick: no stop at the way-points, commands without
 * jumps. */
static void test_waypoint_sequence(void **state)
{
    (void)state;
    const double wp[][4] = {
        /* q pan, q tilt, v pan, v tilt */
        {-0.6, -0.2, 0.0, 0.0},
        {0.0, 0.3, 0.8, 0.4},
        {0.6, -0.1, 0.5, -0.6},
        {0.9, 0.5, 0.0, 0.0},
    };
    const int n_wp = 4;
    arm_t arm = arm_default();
    arm.q[0] = wp[0][0];
    arm.q[1] = wp[0][1];
    sr_reach_t r;
    int seg = 1, k = 0;
    double params[SR_REACH_N_PARAMS], last[2] = {0, 0}, max_jump = 0.0, min_speed = INFINITY;
    double t_planned = 0.0;
    sr_reach_segment_t s;
    for (; k < 1000; ++k) {
        if (k == 0 || sr_reach_post(&r, arm.q, arm.qd)) {
            if (k > 0 && ++seg == n_wp)
                break;
            sr_reach_start_params(arm.q, arm.qd, params);
            for (int i = 0; i < 4; ++i)
                params[SR_REACH_N_START + i] = wp[seg][i];
            assert_int_equal(sr_reach_segment_from_params(&cfg, params, &s), SR_OK);
            assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_OK);
            t_planned += r.prof.duration;
        }
        double tau[2];
        const sr_status st = sr_reach_step(&r, arm.q, arm.qd, DT, tau);
        assert_int_equal(st, SR_OK);
        if (k > 0)
            for (int i = 0; i < 2; ++i)
                max_jump = fmax(max_jump, fabs(tau[i] - last[i]));
        if ((seg > 1 || r.t > 0.3) && (seg < n_wp - 1 || r.t < r.prof.duration - 0.3))
            min_speed = fmin(min_speed, hypot(arm.qd[0], arm.qd[1]));
        last[0] = tau[0];
        last[1] = tau[1];
        arm_step(&arm, tau);
    }
    assert_int_equal(seg, n_wp);
    assert_post(&arm, &s, "last way-point");
    /* the profile's own steps of acceleration: J (a - -a) = 4.6 N m */
    if (k * DT > t_planned + 0.3 || max_jump > 5.5 || min_speed < 0.2)
        fail_msg("took %.2f s for %.2f s planned, command jumps %.2f N m, slowest %.3f rad/s",
                 k * DT, t_planned, max_jump, min_speed);
}

/* The way-point sequence again, with velocities that the ramps cannot honour (the pan
 * asked for 1.4 rad/s after 0.15 rad from rest, then for 1.5 rad/s after 0.2 rad): each
 * reach is started from the measured state with v1 lowered (sr_reach_clip_v1), as the arm
 * executor starts a chain's actions, and the sequence runs to its end, passing each
 * way-point at the v1 executed. */
static void test_waypoint_sequence_clipped(void **state)
{
    (void)state;
    const double wp[][4] = {
        /* q pan, q tilt, v pan, v tilt */
        {-0.6, -0.2, 0.0, 0.0},
        {-0.45, 0.3, 1.4, 0.4},
        {-0.25, 0.5, 1.5, 0.0},
        {0.6, 0.1, 0.0, 0.0},
    };
    const int n_wp = 4;
    arm_t arm = arm_default();
    arm.q[0] = wp[0][0];
    arm.q[1] = wp[0][1];
    sr_reach_t r;
    int seg = 1, k = 0, n_lowered = 0;
    double params[SR_REACH_N_PARAMS], scale[4] = {0, 0, 0, 0}, handover[4] = {0, 0, 0, 0};
    sr_reach_segment_t s, run;
    for (; k < 1000; ++k) {
        if (k == 0 || sr_reach_post(&r, arm.q, arm.qd)) {
            if (k > 0) {
                handover[seg] = arm.qd[PAN];
                if (++seg == n_wp)
                    break;
            }
            sr_reach_start_params(arm.q, arm.qd, params);
            for (int i = 0; i < 4; ++i)
                params[SR_REACH_N_START + i] = wp[seg][i];
            assert_int_equal(sr_reach_segment_from_params(&cfg, params, &s), SR_OK);
            assert_int_equal(sr_reach_clip_v1(&cfg, &s, &run, &scale[seg]), SR_OK);
            if (scale[seg] < 1.0) {
                ++n_lowered;
                assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_E_RAMP_INFEASIBLE);
                char what[32];
                snprintf(what, sizeof what, "segment %d", seg);
                check_clipped(&s, &run, scale[seg], what);
            }
            assert_int_equal(sr_reach_start(&r, &cfg, &run), SR_OK);
        }
        double tau[2];
        assert_int_equal(sr_reach_step(&r, arm.q, arm.qd, DT, tau), SR_OK);
        arm_step(&arm, tau);
    }
    assert_int_equal(seg, n_wp);
    assert_post(&arm, &run, "last way-point");
    /* The first two were lowered, below the ramp's bound from the hand-over (sqrt(2 a d)
     * from rest: 1.095 rad/s), and the arm passed them at about that speed. */
    assert_int_equal(n_lowered, 2);
    assert_true(scale[1] > 0.5 && scale[1] * 1.4 < sqrt(1.2) + 1e-6);
    assert_true(scale[2] > 0.5 && scale[2] < 1.0 && scale[3] == 1.0);
    for (int w = 1; w <= 2; ++w)
        if (!(fabs(handover[w] - scale[w] * wp[w][2]) <= SR_REACH_TOL_V))
            fail_msg("way-point %d passed at %.3f rad/s, v1 executed %.3f", w, handover[w],
                     scale[w] * wp[w][2]);
}

/* A plant that cannot follow (100x the inertia): SR_E_TIMEOUT once overrun has passed after
 * the profile's end, and the step refuses to go on. */
static void test_timeout(void **state)
{
    (void)state;
    const sr_reach_segment_t s = seg1(0, 0, 1, 0, 1.2, 4);
    arm_t arm = arm_default();
    arm.j_pan *= 100;
    arm.j_pan_link *= 100;
    sr_reach_profile_t p;
    double T;
    assert_int_equal(sr_reach_profile_plan(&cfg, &s, &p, &T), SR_OK);
    sr_reach_t r;
    assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_OK);
    int k = 0;
    sr_status st = SR_OK;
    for (; k < 1000 && st == SR_OK; ++k) {
        double tau[2];
        st = sr_reach_step(&r, arm.q, arm.qd, DT, tau);
        if (st == SR_OK)
            arm_step(&arm, tau);
    }
    assert_int_equal(st, SR_E_TIMEOUT);
    assert_true(fabs((k - 1) * DT - (T + cfg.overrun)) <= 2 * DT);
    double tau[2];
    assert_int_equal(sr_reach_step(&r, arm.q, arm.qd, DT, tau), SR_E_TIMEOUT);
    /* never started, or a failed start */
    sr_reach_t fresh = {0};
    assert_int_equal(sr_reach_step(&fresh, arm.q, arm.qd, DT, tau), SR_E_LIFECYCLE);
    const sr_reach_segment_t bad = seg1(0, 1.5, 0.1, 0, 1.2, 4);
    assert_int_equal(sr_reach_start(&r, &cfg, &bad), SR_E_RAMP_INFEASIBLE);
    assert_int_equal(sr_reach_step(&r, arm.q, arm.qd, DT, tau), SR_E_LIFECYCLE);
    assert_int_equal(sr_reach_step(NULL, arm.q, arm.qd, DT, tau), SR_E_ARG);
    assert_false(sr_reach_post(&r, arm.q, arm.qd));
}

/* Done at once where the post-condition already holds, with the torque untouched. */
static void test_done_at_start(void **state)
{
    (void)state;
    const double q[2] = {0.3, 0.2}, z[2] = {0, 0};
    const sr_reach_segment_t s = seg2(q, z, q, z, 1.2, 4);
    sr_reach_t r;
    assert_int_equal(sr_reach_start(&r, &cfg, &s), SR_OK);
    double tau[2] = {7, 7};
    assert_int_equal(sr_reach_step(&r, q, z, DT, tau), SR_DONE);
    assert_true(tau[0] == 7 && tau[1] == 7);
}

/* Same inputs, same commands, bit for bit. */
static void test_deterministic(void **state)
{
    (void)state;
    double log[2][300][2];
    for (int run = 0; run < 2; ++run) {
        const double q0[2] = {-0.5, 0.1}, q1[2] = {0.7, 0.6}, v0[2] = {0.2, 0}, v1[2] = {0.5, 0};
        const sr_reach_segment_t s = seg2(q0, v0, q1, v1, 1.2, 4);
        arm_t arm = arm_default();
        arm.q[0] = q0[0];
        arm.q[1] = q0[1];
        arm.qd[0] = v0[0];
        sr_reach_t r;
        sr_reach_start(&r, &cfg, &s);
        for (int k = 0; k < 300; ++k) {
            double tau[2] = {0, 0};
            sr_reach_step(&r, arm.q, arm.qd, DT, tau);
            log[run][k][0] = tau[0];
            log[run][k][1] = tau[1];
            arm_step(&arm, tau);
        }
    }
    assert_memory_equal(log[0], log[1], sizeof log[0]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config),
        cmocka_unit_test(test_trapezoid),
        cmocka_unit_test(test_triangle),
        cmocka_unit_test(test_boundary_velocities),
        cmocka_unit_test(test_negative_direction),
        cmocka_unit_test(test_equal_positions),
        cmocka_unit_test(test_synchronised),
        cmocka_unit_test(test_profile_property),
        cmocka_unit_test(test_infeasible),
        cmocka_unit_test(test_clip_v1),
        cmocka_unit_test(test_clip_v1_property),
        cmocka_unit_test(test_not_finite),
        cmocka_unit_test(test_joint_limits),
        cmocka_unit_test(test_params),
        cmocka_unit_test(test_closed_loop),
        cmocka_unit_test(test_closed_loop_wrong_model),
        cmocka_unit_test(test_closed_loop_torque_limited),
        cmocka_unit_test(test_waypoint_sequence),
        cmocka_unit_test(test_waypoint_sequence_clipped),
        cmocka_unit_test(test_timeout),
        cmocka_unit_test(test_done_at_start),
        cmocka_unit_test(test_deterministic),
    };
    return cmocka_run_group_tests_name("reach", tests, setup, NULL);
}
