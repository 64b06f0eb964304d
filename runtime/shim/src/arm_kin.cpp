// arm_kin: sr/arm_kin.h over fixed-size Eigen. Built with -fno-exceptions -fno-rtti
// -DEIGEN_NO_MALLOC: an Eigen temporary that needed the heap would assert, not allocate.
#include "sr/arm_kin.h"

#include <cmath>

#include <Eigen/Core>
#include <Eigen/QR>

namespace {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Vec3 = Eigen::Matrix<double, 3, 1>;
using Jac = Eigen::Matrix<double, 3, 2>;
using JacRowMajor = Eigen::Matrix<double, 3, 2, Eigen::RowMajor>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = kPi / 2.0;
constexpr double kTwoPi = 2.0 * kPi;

bool finite(const double *x, int n)
{
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(x[i]))
            return false;
    return true;
}

// Not written as `x <= 0` so that NaN fails too.
bool positive(double x) { return std::isfinite(x) && x > 0.0; }

bool config_ok(const sr_arm_kin_config_t &c)
{
    if (!positive(c.link_length) || !positive(c.plane_distance))
        return false;
    if (!finite(c.q_lo, 2) || !finite(c.q_hi, 2) || !(c.q_lo[0] < c.q_hi[0]) ||
        !(c.q_lo[1] < c.q_hi[1]))
        return false;
    // Beyond +-pi/2 the tilt reaches the same points a second way, through the pole.
    if (c.q_lo[1] < -kHalfPi || c.q_hi[1] > kHalfPi)
        return false;
    if (!positive(c.sphere_tol) || !(c.sphere_tol < c.link_length))
        return false;
    return positive(c.sing_tol) && c.sing_tol < 1.0;
}

Vec3 direction(double q1, double q2)
{
    const double c2 = std::cos(q2);
    return Vec3(c2 * std::cos(q1), c2 * std::sin(q1), std::sin(q2));
}

Jac jacobian(double L, double q1, double q2)
{
    const double c1 = std::cos(q1), s1 = std::sin(q1), c2 = std::cos(q2), s2 = std::sin(q2);
    Jac J;
    J << -L * c2 * s1, -L * s2 * c1,
          L * c2 * c1, -L * s2 * s1,
          0.0,          L * c2;
    return J;
}

// The joint angles of a point's direction (its length does not matter), within the limits.
sr_status angles(const sr_arm_kin_config_t &c, const Vec3 &p, Vec2 &q)
{
    if (p.x() == 0.0 && p.y() == 0.0)
        return SR_E_SINGULAR;
    double q1 = std::atan2(p.y(), p.x());
    const double q2 = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    // The turn nearest the middle of the pan range; atan2's own value (exact) when it is.
    const double mid = 0.5 * (c.q_lo[0] + c.q_hi[0]);
    if (q1 < c.q_lo[0] || q1 > c.q_hi[0] || std::fabs(q1 - mid) > kPi)
        q1 = mid + std::remainder(q1 - mid, kTwoPi);
    if (!(q1 >= c.q_lo[0] && q1 <= c.q_hi[0] && q2 >= c.q_lo[1] && q2 <= c.q_hi[1]))
        return SR_E_JOINT_LIMIT;
    q = Vec2(q1, q2);
    return SR_OK;
}

// The letter frame's plane point, scaled by its largest coordinate so that the norm of a
// huge (u, v) does not overflow (only the direction is used).
Vec3 letter_ray(const sr_arm_kin_config_t &c, const double centre[2], const double uv[2])
{
    const double c1 = std::cos(centre[0]), s1 = std::sin(centre[0]);
    const double c2 = std::cos(centre[1]), s2 = std::sin(centre[1]);
    const Vec3 axis = direction(centre[0], centre[1]);
    const Vec3 eu(-s1, c1, 0.0), ev(-s2 * c1, -s2 * s1, c2);
    const double D = c.plane_distance;
    const double scale = std::fmax(D, std::fmax(std::fabs(uv[0]), std::fabs(uv[1])));
    return (D / scale) * axis + (uv[0] / scale) * eu + (uv[1] / scale) * ev;
}

// Written only once a result is complete, so that outputs may alias inputs.
template <typename Stored, typename Value> void store(double *dst, const Value &v)
{
    Eigen::Map<Stored> out(dst);
    out = v;
}

// Pointers, then the configuration, then the inputs' values: a or a and b (nb > 0).
sr_status check(const sr_arm_kin_config_t *cfg, const void *out, const double *a, int na,
                const double *b = nullptr, int nb = 0)
{
    if (cfg == nullptr || out == nullptr || a == nullptr || (nb > 0 && b == nullptr))
        return SR_E_ARG;
    if (!config_ok(*cfg))
        return SR_E_CONFIG;
    return finite(a, na) && finite(b, nb) ? SR_OK : SR_E_NOT_FINITE;
}

} // namespace

extern "C" {

sr_status sr_arm_kin_config_default(sr_arm_kin_config_t *cfg)
{
    if (cfg == nullptr)
        return SR_E_ARG;
    cfg->link_length = 0.6;
    cfg->q_lo[0] = -kPi;
    cfg->q_hi[0] = kPi;
    cfg->q_lo[1] = -1.4;
    cfg->q_hi[1] = 1.4;
    cfg->plane_distance = 0.6;
    cfg->sphere_tol = 1e-6;
    cfg->sing_tol = 1e-2;
    return SR_OK;
}

sr_status sr_arm_kin_config_validate(const sr_arm_kin_config_t *cfg)
{
    if (cfg == nullptr)
        return SR_E_ARG;
    return config_ok(*cfg) ? SR_OK : SR_E_CONFIG;
}

sr_status sr_arm_kin_fk(const sr_arm_kin_config_t *cfg, const double q[2], double p[3])
{
    const sr_status s = check(cfg, p, q, 2);
    if (s != SR_OK)
        return s;
    const Vec3 r = cfg->link_length * direction(q[0], q[1]);
    store<Vec3>(p, r);
    return SR_OK;
}

sr_status sr_arm_kin_jacobian(const sr_arm_kin_config_t *cfg, const double q[2], double J[6])
{
    const sr_status s = check(cfg, J, q, 2);
    if (s != SR_OK)
        return s;
    const Jac r = jacobian(cfg->link_length, q[0], q[1]);
    store<JacRowMajor>(J, r);
    return SR_OK;
}

sr_status sr_arm_kin_ik(const sr_arm_kin_config_t *cfg, const double p[3], double q[2])
{
    sr_status s = check(cfg, q, p, 3);
    if (s != SR_OK)
        return s;
    const Vec3 pv = Eigen::Map<const Vec3>(p);
    // hypot, not norm(): the sum of squares of a large (but finite) p would overflow.
    if (!(std::fabs(std::hypot(p[0], p[1], p[2]) - cfg->link_length) <= cfg->sphere_tol))
        return SR_E_UNREACHABLE;
    Vec2 r;
    s = angles(*cfg, pv, r);
    if (s == SR_OK)
        store<Vec2>(q, r);
    return s;
}

sr_status sr_arm_kin_letter_point(const sr_arm_kin_config_t *cfg, const double centre[2],
                                  const double uv[2], double p[3])
{
    const sr_status s = check(cfg, p, centre, 2, uv, 2);
    if (s != SR_OK)
        return s;
    const Vec3 r = cfg->link_length * letter_ray(*cfg, centre, uv).normalized();
    store<Vec3>(p, r);
    return SR_OK;
}

sr_status sr_arm_kin_letter_joint(const sr_arm_kin_config_t *cfg, const double centre[2],
                                  const double uv[2], double q[2])
{
    sr_status s = check(cfg, q, centre, 2, uv, 2);
    if (s != SR_OK)
        return s;
    Vec2 r;
    s = angles(*cfg, letter_ray(*cfg, centre, uv), r);
    if (s == SR_OK)
        store<Vec2>(q, r);
    return s;
}

sr_status sr_arm_kin_joint_velocity(const sr_arm_kin_config_t *cfg, const double q[2],
                                    const double pdot[3], double qdot[2])
{
    const sr_status s = check(cfg, qdot, q, 2, pdot, 3);
    if (s != SR_OK)
        return s;
    // Column pivoting puts the longer column first, so |R11| / |R00| is the inverse
    // condition number of J exactly when, as here, its columns are orthogonal.
    const Eigen::ColPivHouseholderQR<Jac> qr(jacobian(cfg->link_length, q[0], q[1]));
    const double r00 = std::fabs(qr.matrixQR()(0, 0)), r11 = std::fabs(qr.matrixQR()(1, 1));
    if (!(r11 >= cfg->sing_tol * r00))
        return SR_E_SINGULAR;
    const Vec2 r = qr.solve(Eigen::Map<const Vec3>(pdot));
    store<Vec2>(qdot, r);
    return SR_OK;
}

} // extern "C"
