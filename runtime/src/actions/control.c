/* Limits, speed caps, the output stage and the final-approach pose law shared by the
 * controllers. See docs/runtime.md.
 *
 * Final approach (FINAL). Inside the funnel behind the goal the robot follows the straight
 * line through the goal along phig: kappa = -e / d^2 - 2 sin(th) / d for the lateral offset e
 * and the heading error th, a critically damped second order in arc length (both decay
 * over about d metres without overshoot), braking over the distance left to the goal.
 *
 * Output. The reference speed and curvature are rate-limited against the previous command
 * (acceleration, deceleration, yaw acceleration), so consecutive actions join smoothly, and
 * scaled so the outer wheel stays below its top rim speed. */
#include "sr_internal/control.h"

#include <math.h>

#define SR_PI 3.14159265358979323846

double sr_actions_wrap(double a)
{
    double w = fmod(a + SR_PI, 2.0 * SR_PI);
    if (w < 0.0)
        w += 2.0 * SR_PI;
    return w - SR_PI;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

void sr_actions_limits(const sr_config_t *cfg, bool holding, sr_actions_limits_t *lim)
{
    lim->holding = holding;
    if (holding) {
        lim->v_max = cfg->dribble.v_aligned;
        lim->v_turning = cfg->dribble.v_turning;
        lim->omega_max = cfg->dribble.omega_max;
        lim->omega_spin = cfg->dribble.omega_spin;
        lim->turn_v_floor = cfg->dribble.turn_v_floor;
        lim->accel = cfg->dribble.accel_max;
        lim->decel = cfg->dribble.decel_max;
        lim->alpha = cfg->dribble.alpha_max;
        lim->r_min = cfg->dribble.r_min;
        lim->r_max = cfg->dribble.r_max;
        lim->lookahead = cfg->dribble.lookahead;
        lim->lead = cfg->dribble.lead;
    } else {
        lim->v_max = cfg->robot.v_max;
        lim->v_turning = cfg->robot.v_max;
        lim->omega_max = cfg->robot.omega_max;
        lim->omega_spin = cfg->robot.omega_max;
        lim->turn_v_floor = 0.0;
        lim->accel = cfg->robot.accel_max;
        lim->decel = cfg->robot.decel_max;
        lim->alpha = cfg->robot.alpha_max;
        lim->r_min = cfg->pose.r_min;
        lim->r_max = cfg->pose.r_max;
        lim->lookahead = cfg->pose.lookahead;
        lim->lead = cfg->pose.lead;
    }
    lim->lat_accel = cfg->robot.lat_accel_max;
    lim->rim_max = cfg->robot.v_max;
    lim->wheel_accel = cfg->robot.wheel_accel;
    lim->track = cfg->robot.track;
    lim->lookahead_min = cfg->pose.lookahead_min;
    lim->settle = 0.0;
    lim->settle_decel = lim->decel;
    lim->brake = SR_PATH_BRAKE_MARGIN * lim->decel;
    lim->seating = false;
    lim->seat_omega = lim->omega_max;
    lim->seat_decel = lim->decel;
    lim->seat_omega_ref = 0.0;
    lim->seat_v_max = lim->v_max;
    lim->seat_v_min = 0.0;
}

double sr_actions_braking_speed(const sr_actions_limits_t *lim, double v_goal, double s)
{
    s = fmax(s, 0.0);
    const double s1 = fmin(s, lim->settle);
    const double v1 = sqrt(v_goal * v_goal + 2.0 * lim->settle_decel * s1);
    return sqrt(v1 * v1 + 2.0 * lim->brake * (s - s1));
}

double sr_actions_speed_cap(const sr_actions_limits_t *lim, double kappa)
{
    const double k = fabs(kappa);
    double cap = lim->v_max;
    if (lim->holding) {
        /* The trade-off line from (omega 0, v_max) to (omega_max, v_turning) in the (omega,
         * v) plane, met by v = omega / k. */
        cap = lim->v_max / (1.0 + (lim->v_max - lim->v_turning) * k / lim->omega_max);
        /* Below v_turning the turn rate held falls towards omega_spin in place:
         * omega <= omega_spin + (omega_max - omega_spin) v / v_turning. */
        const double slope = (lim->omega_max - lim->omega_spin) / lim->v_turning;
        if (k > slope) /* unless slowing down does not tighten the turn: turn_v_floor */
            cap = fmin(cap, fmax(lim->omega_spin / (k - slope), lim->turn_v_floor));
    } else if (k > 0.0) {
        cap = fmin(cap, sqrt(lim->lat_accel / k));
    }
    if (k > 0.0)
        cap = fmin(cap, lim->omega_max / k);
    return fmin(cap, lim->rim_max / (1.0 + 0.5 * lim->track * k));
}

void sr_actions_output(const sr_config_t *cfg, const sr_actions_limits_t *lim, double v_ref,
                       double kappa, bool use_omega, double omega_ref, sr_actions_cmd_t *last,
                       sr_actions_cmd_t *cmd)
{
    const double dt = cfg->dt;
    const double decel = lim->seating ? fmin(lim->decel, lim->seat_decel) : lim->decel;
    if (lim->seating) /* no faster than now (or seat_v_max), no slower than seat_v_min */
        v_ref = fmax(fmin(v_ref, fmax(last->v, lim->seat_v_max)), lim->seat_v_min);
    double v = clamp(v_ref, last->v - decel * dt, last->v + lim->accel * dt);
    v = fmax(v, 0.0);
    double w = use_omega ? omega_ref : v * kappa;
    double w_max = use_omega ? lim->omega_spin : lim->omega_max;
    if (lim->seating) {
        w = lim->seat_omega_ref;
        w_max = fmin(w_max, lim->seat_omega);
    }
    w = clamp(w, -w_max, w_max);
    w = clamp(w, last->omega - lim->alpha * dt, last->omega + lim->alpha * dt);
    /* The firmware ramps each wheel's rim speed at wheel_accel: a change of speed and yaw
     * rate together must fit within it, or the robot lags the command. */
    const double dv = v - last->v, dw = w - last->omega;
    const double dwheel = fabs(dv) + 0.5 * lim->track * fabs(dw);
    if (dwheel > lim->wheel_accel * dt) {
        const double f = lim->wheel_accel * dt / dwheel;
        v = fmax(0.0, last->v + f * dv);
        w = last->omega + f * dw;
    }
    /* Differential drive: the outer wheel's rim speed is bounded too. Scale both, which
     * keeps the curvature. */
    const double rim = v + 0.5 * lim->track * fabs(w);
    if (rim > lim->rim_max) {
        const double s = lim->rim_max / rim;
        v *= s;
        w *= s;
    }
    cmd->v = v;
    cmd->omega = w;
    *last = *cmd;
}

void sr_actions_track(const sr_config_t *cfg, const sr_actions_limits_t *lim,
                      sr_actions_pose_t robot, sr_actions_pose_t goal, double off,
                      double v_goal, sr_actions_cmd_t *last, sr_actions_cmd_t *cmd)
{
    const double c = cos(goal.phi), sn = sin(goal.phi);
    const double dx = robot.x - goal.x, dy = robot.y - goal.y;
    const double ahead = -(c * dx + sn * dy);   /* distance left along the goal heading */
    const double e = -sn * dx + c * dy;        /* left of the goal line: positive */
    const double th = sr_actions_wrap(robot.phi - goal.phi);
    /* Inside the goal disc (of the reference point, as the post-condition tests it; with a
     * heading error the centres are off by off * th): turn on the spot. */
    const double rx = dx + off * (cos(robot.phi) - c), ry = dy + off * (sin(robot.phi) - sn);
    if (rx * rx + ry * ry <= cfg->tol.pos * cfg->tol.pos) {
        const double v_ref = fmin(sr_actions_braking_speed(lim, v_goal, 0.0),
                                  sr_actions_speed_cap(lim, 0.0));
        sr_actions_output(cfg, lim, v_ref, 0.0, true, -cfg->pose.k_phi * th, last, cmd);
        return;
    }
    /* Line following: offset and heading error decay over about d metres (critically
     * damped in arc length), so the path into the goal is straight, without overshoot. */
    const double d = fmax(cfg->pose.track_dist, last->v * lim->lookahead);
    const double kappa = -e / (d * d) - 2.0 * sin(th) / d;
    /* Brake over the distance left (never speeding up again once level with the goal),
     * reaching v_goal half a tolerance early, so the post-condition holds with margin. */
    double v_ref = sr_actions_braking_speed(lim, v_goal, fmax(0.0, ahead - 0.5 * cfg->tol.pos));
    v_ref = fmin(v_ref, sr_actions_speed_cap(lim, kappa));
    v_ref = fmax(v_ref, cfg->pose.v_min);
    sr_actions_output(cfg, lim, v_ref, kappa, false, 0.0, last, cmd);
}

double sr_actions_ball_gap(sr_actions_pose_t robot, double ball_x, double ball_y)
{
    /* Ball centre in the body frame, then its distance to the rectangle. */
    const double c = cos(robot.phi), s = sin(robot.phi);
    const double dx = ball_x - robot.x, dy = ball_y - robot.y;
    const double bx = c * dx + s * dy;
    const double by = -s * dx + c * dy;
    const double qx = clamp(bx, -0.5 * SR_ROBOT_LENGTH, 0.5 * SR_ROBOT_LENGTH);
    const double qy = clamp(by, -0.5 * SR_ROBOT_WIDTH, 0.5 * SR_ROBOT_WIDTH);
    const double ex = bx - qx, ey = by - qy;
    return sqrt(ex * ex + ey * ey) - SR_BALL_RADIUS;
}
