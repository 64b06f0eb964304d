/* The arm kinematics shim (sr/arm_kin.h) through its C interface: configuration checks,
 * FK/IK round trips, the Jacobian against finite differences, refused points (off the
 * sphere, beyond the limits, at a pole, not finite), the letter mapping, the least-squares
 * joint velocity and its singularity check, and that no call touches the heap.
 *
 * Property tests draw from the tests' seeded splitmix64 stream (MODEL_TEST_SEED, printed);
 * SR_TEST_CASES overrides their case count. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "model_test.h"
#include "sr/arm_kin.h"
#include "sr/status.h"

#define PI 3.14159265358979323846
/* math.h's are floats: clang's -Wdouble-promotion flags them */
#define DNAN ((double)NAN)
#define DINF ((double)INFINITY)
#define SENTINEL 123.25 /* in outputs that a refused call must not write */

/* The status by name, so that a failure says which code came back. */
#define assert_status(expr, want) \
    assert_string_equal(sr_status_name((int)(expr)), sr_status_name((int)(want)))

/* cmocka 1.1 compares only floats; this prints both values in full. */
#define assert_near(a, b, eps) near_((a), (b), (eps), #a, __FILE__, __LINE__)
static void near_(double a, double b, double eps, const char *what, const char *file, int line)
{
    if (!(fabs(a - b) <= eps))
        fail_msg("%s:%d: %s = %.17g, expected %.17g within %g", file, line, what, a, b, eps);
}

static sr_arm_kin_config_t default_config(void)
{
    sr_arm_kin_config_t c;
    assert_status(sr_arm_kin_config_default(&c), SR_OK);
    assert_status(sr_arm_kin_config_validate(&c), SR_OK);
    return c;
}

static void random_q(const sr_arm_kin_config_t *c, uint64_t *rng, double q[2])
{
    for (int j = 0; j < 2; ++j) /* strictly inside: IK has no tolerance at the limits */
        q[j] = model_test_uniform(rng, c->q_lo[j] + 1e-9, c->q_hi[j] - 1e-9);
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void fk(const sr_arm_kin_config_t *c, double q1, double q2, double p[3])
{
    const double q[2] = {q1, q2};
    assert_status(sr_arm_kin_fk(c, q, p), SR_OK);
}

/* ---- configuration ------------------------------------------------------------------ */

static void test_config(void **state)
{
    (void)state;
    const sr_arm_kin_config_t d = default_config();
    assert_near(d.link_length, 0.6, 0.0);
    assert_status(sr_arm_kin_config_default(NULL), SR_E_ARG);
    assert_status(sr_arm_kin_config_validate(NULL), SR_E_ARG);

    const double bad[] = {DNAN, DINF, -DINF, 0.0, -1.0};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        sr_arm_kin_config_t c = d;
        double *const fields[] = {&c.link_length, &c.plane_distance, &c.sphere_tol,
                                  &c.sing_tol};
        for (int f = 0; f < 4; ++f) {
            c = d;
            *fields[f] = bad[i];
            assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
        }
        if (isfinite(bad[i]))
            continue; /* any finite limit alone is fine; NaN and inf are not */
        for (int j = 0; j < 2; ++j) {
            c = d;
            c.q_lo[j] = bad[i];
            assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
            c = d;
            c.q_hi[j] = bad[i];
            assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
        }
    }

    sr_arm_kin_config_t c = d;
    c.q_lo[0] = c.q_hi[0] = 0.5; /* lo == hi */
    assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
    c = d;
    c.q_lo[1] = 0.3, c.q_hi[1] = 0.2; /* lo > hi */
    assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
    c = d;
    c.q_lo[1] = -1.6; /* past the pole */
    assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
    c = d;
    c.q_hi[1] = 1.6;
    assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
    c = d;
    c.q_lo[1] = -PI / 2, c.q_hi[1] = PI / 2; /* up to the poles is allowed */
    c.q_lo[0] = -10.0, c.q_hi[0] = 10.0;   /* so is a pan of several turns */
    assert_status(sr_arm_kin_config_validate(&c), SR_OK);
    c = d;
    c.sphere_tol = c.link_length;
    assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);
    c = d;
    c.sing_tol = 1.0;
    assert_status(sr_arm_kin_config_validate(&c), SR_E_CONFIG);

    /* Every call checks the configuration and its pointers. */
    c = d;
    c.link_length = DNAN;
    const double q[2] = {0.1, 0.2}, p[3] = {0.6, 0.0, 0.0}, uv[2] = {0.0, 0.0};
    double out[6] = {SENTINEL, SENTINEL, SENTINEL, SENTINEL, SENTINEL, SENTINEL};
    assert_status(sr_arm_kin_fk(&c, q, out), SR_E_CONFIG);
    assert_status(sr_arm_kin_jacobian(&c, q, out), SR_E_CONFIG);
    assert_status(sr_arm_kin_ik(&c, p, out), SR_E_CONFIG);
    assert_status(sr_arm_kin_letter_point(&c, q, uv, out), SR_E_CONFIG);
    assert_status(sr_arm_kin_letter_joint(&c, q, uv, out), SR_E_CONFIG);
    assert_status(sr_arm_kin_joint_velocity(&c, q, p, out), SR_E_CONFIG);
    assert_status(sr_arm_kin_fk(NULL, q, out), SR_E_ARG);
    assert_status(sr_arm_kin_fk(&d, NULL, out), SR_E_ARG);
    assert_status(sr_arm_kin_fk(&d, q, NULL), SR_E_ARG);
    assert_status(sr_arm_kin_jacobian(&d, q, NULL), SR_E_ARG);
    assert_status(sr_arm_kin_ik(&d, NULL, out), SR_E_ARG);
    assert_status(sr_arm_kin_letter_point(&d, NULL, uv, out), SR_E_ARG);
    assert_status(sr_arm_kin_letter_joint(&d, q, NULL, out), SR_E_ARG);
    assert_status(sr_arm_kin_joint_velocity(&d, q, NULL, out), SR_E_ARG);
    for (int i = 0; i < 6; ++i)
        assert_near(out[i], SENTINEL, 0.0);
}

/* ---- forward and inverse kinematics --------------------------------------------------- */

static void test_fk_known(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const double L = c.link_length;
    const struct {
        double q1, q2, p[3];
    } cases[] = {
        {0.0, 0.0, {L, 0.0, 0.0}},       {PI / 2, 0.0, {0.0, L, 0.0}},
        {-PI / 2, 0.0, {0.0, -L, 0.0}},  {PI, 0.0, {-L, 0.0, 0.0}},
        {0.0, PI / 2, {0.0, 0.0, L}},    {0.0, -PI / 2, {0.0, 0.0, -L}},
        {PI / 4, PI / 4, {L / 2, L / 2, L * sqrt(0.5)}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        double p[3];
        fk(&c, cases[i].q1, cases[i].q2, p);
        for (int k = 0; k < 3; ++k)
            assert_near(p[k], cases[i].p[k], 1e-15);
    }
}

/* IK(FK(q)) == q, and FK(IK(p)) == p, over seeded joint angles inside the limits: with the
 * default limits, with a pan range of [1, 7] rad, which IK reaches by whole turns, and with
 * link lengths whose squares overflow and underflow. */
static void test_round_trip(void **state)
{
    (void)state;
    enum { N_CONFIGS = 4 };
    sr_arm_kin_config_t configs[N_CONFIGS];
    for (int k = 0; k < N_CONFIGS; ++k)
        configs[k] = default_config();
    configs[1].q_lo[0] = 1.0, configs[1].q_hi[0] = 7.0;
    configs[1].q_lo[1] = -PI / 2, configs[1].q_hi[1] = PI / 2;
    configs[1].link_length = 1.3;
    configs[2].link_length = 1e200, configs[2].sphere_tol = 1e194;
    configs[3].link_length = 1e-200, configs[3].sphere_tol = 1e-206;
    const int n = model_test_cases(20000);
    print_message("round trip: seed %u, %d cases per config\n", MODEL_TEST_SEED, n);
    for (int k = 0; k < N_CONFIGS; ++k) {
        const sr_arm_kin_config_t *c = &configs[k];
        uint64_t rng = MODEL_TEST_SEED;
        for (int i = 0; i < n; ++i) {
            double q[2], p[3], qi[2] = {SENTINEL, SENTINEL}, pi[3];
            random_q(c, &rng, q);
            fk(c, q[0], q[1], p);
            const double L = c->link_length, r = hypot(hypot(p[0], p[1]), p[2]);
            if (fabs(r - L) > 2e-15 * L)
                fail_msg("seed %u config %d case %d: |p| = %.17g", MODEL_TEST_SEED, k, i, r);
            const sr_status s = sr_arm_kin_ik(c, p, qi);
            /* the pan's error is amplified by 1 / cos q2 near the poles */
            const double tol1 = 1e-14 / fmax(cos(q[1]), 1e-6);
            if (s != SR_OK || fabs(qi[0] - q[0]) > tol1 || fabs(qi[1] - q[1]) > 1e-14)
                fail_msg("seed %u config %d case %d: q (%.17g, %.17g) -> %s (%.17g, %.17g)",
                         MODEL_TEST_SEED, k, i, q[0], q[1], sr_status_name(s), qi[0],
                         qi[1]);
            fk(c, qi[0], qi[1], pi);
            for (int j = 0; j < 3; ++j)
                if (fabs(pi[j] - p[j]) > 1e-14 * L)
                    fail_msg("seed %u config %d case %d: FK(IK(p)) != p", MODEL_TEST_SEED, k,
                             i);
        }
    }
}

/* J against central differences of FK, and FK's dp/dq is tangent to the sphere. */
static void test_jacobian(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const int n = model_test_cases(5000);
    const double h = 1e-6;
    print_message("jacobian: seed %u, %d cases\n", MODEL_TEST_SEED, n);
    uint64_t rng = MODEL_TEST_SEED ^ 0x4a;
    for (int i = 0; i < n; ++i) {
        double q[2], J[6], p[3];
        /* anywhere, not only inside the limits: FK and J take any finite q */
        q[0] = model_test_uniform(&rng, -7.0, 7.0);
        q[1] = model_test_uniform(&rng, -3.5, 3.5);
        assert_status(sr_arm_kin_jacobian(&c, q, J), SR_OK);
        fk(&c, q[0], q[1], p);
        for (int j = 0; j < 2; ++j) {
            double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, pp[3], pm[3], col[3];
            qp[j] += h;
            qm[j] -= h;
            fk(&c, qp[0], qp[1], pp);
            fk(&c, qm[0], qm[1], pm);
            for (int r = 0; r < 3; ++r) {
                const double fd = (pp[r] - pm[r]) / (2 * h);
                col[r] = J[2 * r + j];
                if (fabs(fd - col[r]) > 1e-8)
                    fail_msg("seed %u case %d: J[%d][%d] = %.17g, finite difference %.17g",
                             MODEL_TEST_SEED ^ 0x4a, i, r, j, col[r], fd);
            }
            if (fabs(dot3(col, p)) > 1e-14)
                fail_msg("seed %u case %d: column %d not tangent", MODEL_TEST_SEED ^ 0x4a, i,
                         j);
        }
    }
}

static void expect_ik(const sr_arm_kin_config_t *c, const double p[3], sr_status want)
{
    double q[2] = {SENTINEL, SENTINEL};
    assert_status(sr_arm_kin_ik(c, p, q), want);
    if (want != SR_OK) {
        assert_near(q[0], SENTINEL, 0.0);
        assert_near(q[1], SENTINEL, 0.0);
    }
}

/* A point off the sphere by more than sphere_tol is refused, within it accepted. */
static void test_ik_off_sphere(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const double L = c.link_length, tol = c.sphere_tol;
    const int n = model_test_cases(2000);
    uint64_t rng = MODEL_TEST_SEED ^ 0x51;
    for (int i = 0; i < n; ++i) {
        double q[2], p[3], scaled[3];
        random_q(&c, &rng, q);
        fk(&c, q[0], q[1], p);
        const double factors[] = {1 + 2 * tol / L, 1 - 2 * tol / L, 2.0, 0.5, 1e-3, 1e3};
        for (size_t f = 0; f < sizeof factors / sizeof factors[0]; ++f) {
            for (int k = 0; k < 3; ++k)
                scaled[k] = p[k] * factors[f];
            expect_ik(&c, scaled, SR_E_UNREACHABLE);
        }
        const double inside[] = {1 + 0.5 * tol / L, 1 - 0.5 * tol / L};
        for (size_t f = 0; f < 2; ++f) {
            double qi[2];
            for (int k = 0; k < 3; ++k)
                scaled[k] = p[k] * inside[f];
            assert_status(sr_arm_kin_ik(&c, scaled, qi), SR_OK);
            assert_near(qi[1], q[1], 1e-12);
        }
    }
    const double zero[3] = {0.0, 0.0, 0.0}, huge[3] = {1e300, 1e300, 0.0};
    expect_ik(&c, zero, SR_E_UNREACHABLE);
    expect_ik(&c, huge, SR_E_UNREACHABLE); /* |p| overflows */
}

/* A solution outside the joint limits is refused, and the pan is found by whole turns. */
static void test_ik_joint_limits(void **state)
{
    (void)state;
    sr_arm_kin_config_t c = default_config();
    c.q_lo[0] = -1.0, c.q_hi[0] = 1.0;
    c.q_lo[1] = -0.5, c.q_hi[1] = 0.8;
    assert_status(sr_arm_kin_config_validate(&c), SR_OK);
    const double refused[][2] = {{1.2, 0.0}, {-1.2, 0.0}, {0.0, 0.9}, {0.0, -0.6},
                                 {1.0 + 1e-9, 0.3}, {PI, 0.0}, {3.0, 1.2}};
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; ++i) {
        double p[3];
        fk(&c, refused[i][0], refused[i][1], p);
        expect_ik(&c, p, SR_E_JOINT_LIMIT);
    }
    const double accepted[][2] = {{0.999, 0.0}, {-0.999, 0.79}, {0.5, -0.49}};
    for (size_t i = 0; i < sizeof accepted / sizeof accepted[0]; ++i) {
        double p[3], q[2];
        fk(&c, accepted[i][0], accepted[i][1], p);
        assert_status(sr_arm_kin_ik(&c, p, q), SR_OK);
        assert_near(q[0], accepted[i][0], 1e-14);
        assert_near(q[1], accepted[i][1], 1e-14);
    }

    /* Pan [0, pi]: atan2(-0, -L) = -pi is pi a whole turn later. */
    c = default_config();
    c.q_lo[0] = 0.0, c.q_hi[0] = PI;
    const double behind[3] = {-c.link_length, -0.0, 0.0};
    double q[2];
    assert_status(sr_arm_kin_ik(&c, behind, q), SR_OK);
    assert_near(q[0], PI, 1e-15);
    /* Pans of several turns: the equivalent angle nearest the middle of the range. */
    const double wide[][3] = {/* lo, hi, expected pan of atan2 = 0.5 */
                              {-10.0, 10.0, 0.5},
                              {2.0, 12.0, 0.5 + 2 * PI},
                              {-1.0, 12.0, 0.5 + 2 * PI},
                              {-13.0, 1.0, 0.5 - 2 * PI}};
    for (size_t i = 0; i < sizeof wide / sizeof wide[0]; ++i) {
        double p[3];
        c.q_lo[0] = wide[i][0], c.q_hi[0] = wide[i][1];
        fk(&c, 0.5, 0.25, p);
        assert_status(sr_arm_kin_ik(&c, p, q), SR_OK);
        assert_near(q[0], wide[i][2], 1e-14);
        assert_near(q[1], 0.25, 1e-15);
    }
}

/* At a pole the pan is undefined: SR_E_SINGULAR, even where the tilt limits reach it. */
static void test_ik_pole(void **state)
{
    (void)state;
    sr_arm_kin_config_t c = default_config();
    c.q_lo[1] = -PI / 2, c.q_hi[1] = PI / 2;
    const double L = c.link_length;
    const double poles[][3] = {{0.0, 0.0, L}, {0.0, 0.0, -L}, {-0.0, -0.0, L}};
    for (size_t i = 0; i < 3; ++i)
        expect_ik(&c, poles[i], SR_E_SINGULAR);
    /* next to the pole the pan is defined again */
    const double near[3] = {1e-300, 0.0, L};
    double q[2];
    assert_status(sr_arm_kin_ik(&c, near, q), SR_OK);
    assert_near(q[0], 0.0, 0.0);
    assert_near(q[1], PI / 2, 1e-15);
}

/* NaN and infinities in any input of any call: SR_E_NOT_FINITE, outputs not written. */
static void test_not_finite(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const double bad[] = {DNAN, DINF, -DINF};
    for (size_t b = 0; b < 3; ++b) {
        for (int k = 0; k < 3; ++k) {
            double q[2] = {0.1, 0.2}, p[3] = {c.link_length, 0.0, 0.0}, uv[2] = {0.01, 0.02};
            double out[6] = {SENTINEL, SENTINEL, SENTINEL, SENTINEL, SENTINEL, SENTINEL};
            p[k] = bad[b];
            assert_status(sr_arm_kin_ik(&c, p, out), SR_E_NOT_FINITE);
            assert_status(sr_arm_kin_joint_velocity(&c, q, p, out), SR_E_NOT_FINITE);
            if (k < 2) {
                double qb[2] = {0.1, 0.2}, uvb[2] = {0.01, 0.02};
                const double pv[3] = {0.0, 0.1, 0.0};
                qb[k] = bad[b];
                uvb[k] = bad[b];
                assert_status(sr_arm_kin_fk(&c, qb, out), SR_E_NOT_FINITE);
                assert_status(sr_arm_kin_jacobian(&c, qb, out), SR_E_NOT_FINITE);
                assert_status(sr_arm_kin_joint_velocity(&c, qb, pv, out), SR_E_NOT_FINITE);
                assert_status(sr_arm_kin_letter_point(&c, qb, uv, out), SR_E_NOT_FINITE);
                assert_status(sr_arm_kin_letter_joint(&c, qb, uv, out), SR_E_NOT_FINITE);
                assert_status(sr_arm_kin_letter_point(&c, q, uvb, out), SR_E_NOT_FINITE);
                assert_status(sr_arm_kin_letter_joint(&c, q, uvb, out), SR_E_NOT_FINITE);
            }
            for (int i = 0; i < 6; ++i)
                assert_near(out[i], SENTINEL, 0.0);
        }
    }
}

/* ---- letter mapping -------------------------------------------------------------------- */

/* The letter frame of centre qc: axis c, u along the pan tangent, v along the tilt tangent
 * (the header's definition, written out here independently of the shim). */
static void letter_frame(const double qc[2], double c[3], double eu[3], double ev[3])
{
    c[0] = cos(qc[1]) * cos(qc[0]), c[1] = cos(qc[1]) * sin(qc[0]), c[2] = sin(qc[1]);
    eu[0] = -sin(qc[0]), eu[1] = cos(qc[0]), eu[2] = 0.0;
    ev[0] = -sin(qc[1]) * cos(qc[0]), ev[1] = -sin(qc[1]) * sin(qc[0]), ev[2] = cos(qc[1]);
}

/* At centre (0, 0) a letter point goes to L (D, u, v) / |(D, u, v)|, u to the right of a
 * viewer facing the arm (+pan), v up (+tilt); the centre to the centre. */
static void test_letter_front(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const double L = c.link_length, D = c.plane_distance, qc[2] = {0.0, 0.0};
    const double uvs[][2] = {{0.0, 0.0}, {0.1, 0.0}, {0.0, 0.1}, {-0.07, 0.03}, {0.2, -0.15}};
    for (size_t i = 0; i < sizeof uvs / sizeof uvs[0]; ++i) {
        const double u = uvs[i][0], v = uvs[i][1], n = sqrt(D * D + u * u + v * v);
        double p[3], q[2];
        assert_status(sr_arm_kin_letter_point(&c, qc, uvs[i], p), SR_OK);
        assert_near(p[0], L * D / n, 1e-15);
        assert_near(p[1], L * u / n, 1e-15);
        assert_near(p[2], L * v / n, 1e-15);
        assert_status(sr_arm_kin_letter_joint(&c, qc, uvs[i], q), SR_OK);
        assert_near(q[0], atan2(u, D), 1e-15);
        assert_near(q[1], atan2(v, sqrt(D * D + u * u)), 1e-15);
    }
    /* a huge letter point: the direction of u, without overflow */
    const double far[2] = {1e300, 0.0};
    double q[2];
    assert_status(sr_arm_kin_letter_joint(&c, qc, far, q), SR_OK);
    assert_near(q[0], PI / 2, 1e-15);
    assert_near(q[1], 0.0, 1e-15);
}

/* Over seeded centres and letter points: the centre maps to the centre direction, the tool
 * point is on the sphere and on the ray through the plane point, letter_joint is IK of
 * letter_point, and nearby (u, v) give nearby q (a Lipschitz bound, 1 / (D cos q2)). */
static void test_letter_properties(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const double L = c.link_length, D = c.plane_distance, delta = 1e-7;
    const int n = model_test_cases(5000);
    print_message("letter: seed %u, %d cases\n", MODEL_TEST_SEED ^ 0x1e, n);
    uint64_t rng = MODEL_TEST_SEED ^ 0x1e;
    for (int i = 0; i < n; ++i) {
        const double qc[2] = {model_test_uniform(&rng, -1.5, 1.5),
                              model_test_uniform(&rng, -1.0, 1.0)};
        const double zero[2] = {0.0, 0.0};
        double q[2], p[3], cax[3], eu[3], ev[3];
        assert_status(sr_arm_kin_letter_joint(&c, qc, zero, q), SR_OK);
        if (fabs(q[0] - qc[0]) > 1e-14 || fabs(q[1] - qc[1]) > 1e-14)
            fail_msg("seed %u case %d: centre (%.17g, %.17g) -> (%.17g, %.17g)",
                     MODEL_TEST_SEED ^ 0x1e, i, qc[0], qc[1], q[0], q[1]);

        const double uv[2] = {model_test_uniform(&rng, -0.15, 0.15),
                              model_test_uniform(&rng, -0.15, 0.15)};
        assert_status(sr_arm_kin_letter_point(&c, qc, uv, p), SR_OK);
        assert_near(sqrt(dot3(p, p)), L, 1e-15);
        letter_frame(qc, cax, eu, ev);
        const double t = D / dot3(p, cax); /* p scaled onto the plane */
        assert_true(t > 0.0);
        for (int k = 0; k < 3; ++k)
            assert_near(t * p[k], D * cax[k] + uv[0] * eu[k] + uv[1] * ev[k], 1e-14);

        double qj[2], qi[2];
        assert_status(sr_arm_kin_letter_joint(&c, qc, uv, qj), SR_OK);
        assert_status(sr_arm_kin_ik(&c, p, qi), SR_OK);
        assert_near(qj[0], qi[0], 1e-14);
        assert_near(qj[1], qi[1], 1e-14);

        const double a = model_test_uniform(&rng, 0.0, 2 * PI);
        const double uv2[2] = {uv[0] + delta * cos(a), uv[1] + delta * sin(a)};
        double q2[2];
        assert_status(sr_arm_kin_letter_joint(&c, qc, uv2, q2), SR_OK);
        const double bound = 1.01 * delta / (D * cos(fabs(qj[1]) + 1e-6)) + 1e-14;
        if (fabs(q2[0] - qj[0]) > bound || fabs(q2[1] - qj[1]) > bound)
            fail_msg("seed %u case %d: a step of %g m moved q by (%g, %g) > %g",
                     MODEL_TEST_SEED ^ 0x1e, i, delta, q2[0] - qj[0], q2[1] - qj[1], bound);
    }
}

/* A stroke drawn in small steps is a path in joint space without jumps. */
static void test_letter_stroke(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const double qc[2] = {0.4, 0.3}, D = c.plane_distance;
    const int steps = 2000;
    const double step = 0.3 * sqrt(2.0) / steps;
    double prev[2];
    for (int i = 0; i <= steps; ++i) {
        const double s = -0.15 + 0.3 * i / steps, uv[2] = {s, -s};
        double q[2];
        assert_status(sr_arm_kin_letter_joint(&c, qc, uv, q), SR_OK);
        if (i > 0) {
            const double bound = 1.01 * step / (D * cos(fabs(q[1]) + 0.01));
            assert_true(fabs(q[0] - prev[0]) <= bound);
            assert_true(fabs(q[1] - prev[1]) <= bound);
        }
        prev[0] = q[0], prev[1] = q[1];
    }
    /* a letter point whose direction is beyond the limits is refused */
    sr_arm_kin_config_t narrow = c;
    narrow.q_lo[0] = -0.1, narrow.q_hi[0] = 0.1;
    const double centre[2] = {0.0, 0.0}, wide[2] = {0.2, 0.0};
    double q[2] = {SENTINEL, SENTINEL};
    assert_status(sr_arm_kin_letter_joint(&narrow, centre, wide, q), SR_E_JOINT_LIMIT);
    assert_near(q[0], SENTINEL, 0.0);
}

/* ---- joint velocity --------------------------------------------------------------------- */

static void jmul(const double J[6], const double qd[2], double pd[3])
{
    for (int r = 0; r < 3; ++r)
        pd[r] = J[2 * r] * qd[0] + J[2 * r + 1] * qd[1];
}

/* For a tangent pdot = J qdot the least squares give qdot back; a radial part added to pdot
 * changes nothing; for any pdot the residual is orthogonal to the columns of J. */
static void test_velocity(void **state)
{
    (void)state;
    const sr_arm_kin_config_t c = default_config();
    const int n = model_test_cases(5000);
    print_message("velocity: seed %u, %d cases\n", MODEL_TEST_SEED ^ 0x7e, n);
    uint64_t rng = MODEL_TEST_SEED ^ 0x7e;
    for (int i = 0; i < n; ++i) {
        double q[2], J[6], p[3], pd[3], qd_out[2];
        random_q(&c, &rng, q);
        const double qd[2] = {model_test_uniform(&rng, -1.0, 1.0),
                              model_test_uniform(&rng, -1.0, 1.0)};
        assert_status(sr_arm_kin_jacobian(&c, q, J), SR_OK);
        fk(&c, q[0], q[1], p);
        jmul(J, qd, pd);
        const double radial = model_test_uniform(&rng, -2.0, 2.0);
        for (int pass = 0; pass < 2; ++pass) {
            assert_status(sr_arm_kin_joint_velocity(&c, q, pd, qd_out), SR_OK);
            const double tol = 1e-13 / cos(q[1]);
            if (fabs(qd_out[0] - qd[0]) > tol || fabs(qd_out[1] - qd[1]) > tol)
                fail_msg("seed %u case %d pass %d: qdot (%.17g, %.17g) -> (%.17g, %.17g)",
                         MODEL_TEST_SEED ^ 0x7e, i, pass, qd[0], qd[1], qd_out[0], qd_out[1]);
            for (int k = 0; k < 3; ++k)
                pd[k] += radial * p[k];
        }
        double any[3], res[3];
        for (int k = 0; k < 3; ++k)
            any[k] = model_test_uniform(&rng, -1.0, 1.0);
        assert_status(sr_arm_kin_joint_velocity(&c, q, any, qd_out), SR_OK);
        jmul(J, qd_out, res);
        for (int k = 0; k < 3; ++k)
            res[k] -= any[k];
        for (int j = 0; j < 2; ++j) {
            const double col[3] = {J[j], J[2 + j], J[4 + j]};
            assert_near(dot3(col, res), 0.0, 1e-14);
        }
    }
    /* the input may be the output */
    double q[2] = {0.3, 0.2}, J[6], v[3];
    const double qd[2] = {0.25, -0.5};
    assert_status(sr_arm_kin_jacobian(&c, q, J), SR_OK);
    jmul(J, qd, v);
    assert_status(sr_arm_kin_joint_velocity(&c, q, v, q), SR_OK);
    assert_near(q[0], qd[0], 1e-14);
    assert_near(q[1], qd[1], 1e-14);
}

/* At and next to a pole the velocity is refused, not huge; just outside sing_tol it is
 * computed. */
static void test_velocity_singular(void **state)
{
    (void)state;
    sr_arm_kin_config_t c = default_config();
    const double pd[3] = {0.0, 0.05, 0.0};
    const double tilts[] = {PI / 2, -PI / 2, acos(0.5 * c.sing_tol), -acos(0.9 * c.sing_tol)};
    for (size_t i = 0; i < sizeof tilts / sizeof tilts[0]; ++i) {
        const double q[2] = {0.7, tilts[i]};
        double qd[2] = {SENTINEL, SENTINEL};
        assert_status(sr_arm_kin_joint_velocity(&c, q, pd, qd), SR_E_SINGULAR);
        assert_near(qd[0], SENTINEL, 0.0);
        assert_near(qd[1], SENTINEL, 0.0);
    }
    const double q[2] = {0.0, acos(1.1 * c.sing_tol)};
    double qd[2];
    assert_status(sr_arm_kin_joint_velocity(&c, q, pd, qd), SR_OK);
    /* the pan velocity is |pdot| / (L cos q2), large but bounded by the threshold */
    assert_near(qd[0], 0.05 / (c.link_length * 1.1 * c.sing_tol), 1e-9);
    c.sing_tol = 0.5; /* a stricter threshold refuses the same pose */
    assert_status(sr_arm_kin_joint_velocity(&c, q, pd, qd), SR_E_SINGULAR);
}

/* ---- no heap ------------------------------------------------------------------------------ */

/* The test is linked with --wrap for malloc, calloc, realloc, free and operator new/delete
 * (shim.mk), so every such call from this file and from the shim comes through here. */
static struct {
    int malloc, calloc, realloc, free, new_, delete_;
} heap;

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__real__Znwm(size_t n);
void *__real__Znam(size_t n);
void __real__ZdlPv(void *p);
void __real__ZdaPv(void *p);
void __real__ZdlPvm(void *p, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);
void *__wrap__Znwm(size_t n);
void *__wrap__Znam(size_t n);
void __wrap__ZdlPv(void *p);
void __wrap__ZdaPv(void *p);
void __wrap__ZdlPvm(void *p, size_t n);
void *_Znwm(size_t n);  /* operator new(size_t) */
void _ZdlPv(void *p);   /* operator delete(void *) */

void *__wrap_malloc(size_t n) { return ++heap.malloc, __real_malloc(n); }
void *__wrap_calloc(size_t n, size_t size) { return ++heap.calloc, __real_calloc(n, size); }
void *__wrap_realloc(void *p, size_t n) { return ++heap.realloc, __real_realloc(p, n); }
void __wrap_free(void *p) { ++heap.free, __real_free(p); }
void *__wrap__Znwm(size_t n) { return ++heap.new_, __real__Znwm(n); }
void *__wrap__Znam(size_t n) { return ++heap.new_, __real__Znam(n); }
void __wrap__ZdlPv(void *p) { ++heap.delete_, __real__ZdlPv(p); }
void __wrap__ZdaPv(void *p) { ++heap.delete_, __real__ZdaPv(p); }
void __wrap__ZdlPvm(void *p, size_t n) { ++heap.delete_, __real__ZdlPvm(p, n); }

static int heap_calls(void)
{
    return heap.malloc + heap.calloc + heap.realloc + heap.free + heap.new_ + heap.delete_;
}

static void *volatile keep; /* so that the compiler cannot drop a malloc/free pair */

/* First that the wrappers count (each kind once), then that no shim call, on any path,
 * makes a heap call. */
static void test_no_heap(void **state)
{
    (void)state;
    heap.malloc = heap.calloc = heap.realloc = heap.free = heap.new_ = heap.delete_ = 0;
    keep = malloc(16);
    keep = realloc(keep, 32);
    free(keep);
    keep = calloc(2, 8);
    free(keep);
    keep = _Znwm(8);
    _ZdlPv(keep);
    assert_int_equal(heap.malloc, 1);
    assert_int_equal(heap.realloc, 1);
    assert_int_equal(heap.calloc, 1);
    assert_int_equal(heap.free, 2);
    assert_int_equal(heap.new_, 1);
    assert_int_equal(heap.delete_, 1);

    sr_arm_kin_config_t c = default_config();
    sr_arm_kin_config_t bad = c;
    bad.sing_tol = DNAN;
    heap.malloc = heap.calloc = heap.realloc = heap.free = heap.new_ = heap.delete_ = 0;
    uint64_t rng = MODEL_TEST_SEED ^ 0x4ea9;
    const int n = model_test_cases(2000);
    int ok = 0;
    for (int i = 0; i < n; ++i) {
        double q[2], p[3], J[6], qo[2], qd[2];
        random_q(&c, &rng, q);
        const double uv[2] = {model_test_uniform(&rng, -0.2, 0.2),
                              model_test_uniform(&rng, -0.2, 0.2)};
        const double pd[3] = {0.01, -0.02, 0.03}, pole[2] = {0.0, PI / 2};
        ok += sr_arm_kin_config_validate(&c) == SR_OK;
        ok += sr_arm_kin_fk(&c, q, p) == SR_OK;
        ok += sr_arm_kin_jacobian(&c, q, J) == SR_OK;
        ok += sr_arm_kin_ik(&c, p, qo) == SR_OK;
        ok += sr_arm_kin_letter_point(&c, q, uv, p) == SR_OK;
        ok += sr_arm_kin_letter_joint(&c, q, uv, qo) == SR_OK;
        ok += sr_arm_kin_joint_velocity(&c, q, pd, qd) == SR_OK;
        /* the refusals */
        ok -= sr_arm_kin_joint_velocity(&c, pole, pd, qd) == SR_OK;
        ok -= sr_arm_kin_ik(&bad, p, qo) == SR_OK;
        ok -= sr_arm_kin_ik(&c, pd, qo) == SR_OK;
    }
    assert_true(ok >= 6 * n); /* letter_joint may leave the limits */
    assert_int_equal(heap_calls(), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config),
        cmocka_unit_test(test_fk_known),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_jacobian),
        cmocka_unit_test(test_ik_off_sphere),
        cmocka_unit_test(test_ik_joint_limits),
        cmocka_unit_test(test_ik_pole),
        cmocka_unit_test(test_not_finite),
        cmocka_unit_test(test_letter_front),
        cmocka_unit_test(test_letter_properties),
        cmocka_unit_test(test_letter_stroke),
        cmocka_unit_test(test_velocity),
        cmocka_unit_test(test_velocity_singular),
        cmocka_unit_test(test_no_heap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
