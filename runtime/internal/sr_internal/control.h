/* sr_internal/control.h (the actions module, and test_actions through path.h): the limits,
 * the speed caps, the final-approach law and the geometry the controllers share. Not part
 * of the public API. */
#ifndef SR_ACTIONS_CONTROL_H
#define SR_ACTIONS_CONTROL_H

#include <stdbool.h>

#include "sr/actions.h"
#include "sr/config.h"

typedef struct {
    double x, y, phi;
} sr_actions_pose_t;

/* The speed and turn limits a controller works within. */
typedef struct {
    bool holding;      /* the dribbling limits: speed falls linearly with the yaw rate */
    double v_max;      /* top speed on a straight path */
    double v_turning;  /* holding: top speed at omega_max */
    double omega_max;  /* yaw rate on a path */
    double omega_spin; /* yaw rate turning in place (inside the goal disc) */
    double turn_v_floor; /* holding: a curve's speed cap is never below this [m/s] */
    double accel, decel, alpha, lat_accel;
    double brake;      /* the deceleration speed profiles plan with: a margin below decel */
    double rim_max, track;       /* outer wheel rim speed, wheel separation */
    double wheel_accel;          /* firmware ramp of each wheel's rim speed */
    double settle, settle_decel; /* the last `settle` metres brake at settle_decel only */
    double r_min, r_max;         /* planned turning radii */
    double lookahead, lookahead_min; /* curvature averaging window: v * lookahead [s], >= min [m] */
    double lead;                 /* straight run into the goal pose */
    /* dribbleBall until the ball is seated (output stage only, not planned with): */
    bool seating;
    double seat_omega, seat_decel; /* caps on |omega| and on braking */
    double seat_omega_ref;         /* the yaw rate asked for instead of the path's */
    double seat_v_max;             /* the speed is kept below the present one or this, ... */
    double seat_v_min;             /* ... above this (into a ball ahead of the pocket) */
} sr_actions_limits_t;

/* Angle in [-pi, pi). */
double sr_actions_wrap(double a);

/* Robot limits, or the dribbling ones while holding the ball. */
void sr_actions_limits(const sr_config_t *cfg, bool holding, sr_actions_limits_t *lim);

/* Top speed on a path of curvature kappa: yaw rate, lateral acceleration (free), the
 * speed/turn-rate trade-off (holding) and the outer wheel's rim speed. */
double sr_actions_speed_cap(const sr_actions_limits_t *lim, double kappa);

/* Speed from which the robot brakes to v_goal over s metres: piecewise-constant
 * deceleration, gentle (settle_decel) over the last lim->settle metres. */
double sr_actions_braking_speed(const sr_actions_limits_t *lim, double v_goal, double s);

/* Applies the rate limits against *last and the rim-speed limit to a reference speed and
 * either a curvature (omega = v kappa) or, if use_omega, a yaw rate; updates *last. */
void sr_actions_output(const sr_config_t *cfg, const sr_actions_limits_t *lim, double v_ref,
                       double kappa, bool use_omega, double omega_ref, sr_actions_cmd_t *last,
                       sr_actions_cmd_t *cmd);

/* One step of the final approach: the straight line through `goal` (a robot-centre pose)
 * along its heading, braking to arrive at v_goal; all limits applied to *last, which is
 * updated. With the reference point (off ahead of the centre) inside the goal disc: turn on
 * the spot. */
void sr_actions_track(const sr_config_t *cfg, const sr_actions_limits_t *lim,
                      sr_actions_pose_t robot, sr_actions_pose_t goal, double off,
                      double v_goal, sr_actions_cmd_t *last, sr_actions_cmd_t *cmd);

/* Gap [m] between the robot's body rectangle and the ball (negative: they overlap). */
double sr_actions_ball_gap(sr_actions_pose_t robot, double ball_x, double ball_y);

#endif /* SR_ACTIONS_CONTROL_H */
