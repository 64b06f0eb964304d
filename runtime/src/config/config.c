/* config: defaults and validation of sr_config_t. */
#include "sr/config.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

_Static_assert(SR_MAX_FREE_PARAMS <= SR_MAX_VALUES, "more free ids than ids");
_Static_assert(SR_MAX_VALUES <= 255, "value slots are stored as uint8_t");
_Static_assert(SR_CONTROL_PERIOD_US == 10000, "dt is fixed by docs/protocol.md");

sr_status sr_config_default(sr_config_t *cfg)
{
    if (cfg == NULL)
        return SR_E_ARG;
    cfg->soccer_robot = SR_ROBOT_ROLLER;
    cfg->dt = SR_CONTROL_PERIOD_S;
    cfg->action_time_limit = SR_ACTION_TIME_LIMIT_S;
    cfg->robot = (sr_config_robot_t){
        .v_max = SR_ROBOT_V_MAX,
        .omega_max = SR_ROBOT_OMEGA_MAX,
        .accel_max = SR_ROBOT_ACCEL_MAX,
        .decel_max = SR_ROBOT_DECEL_MAX,
        .alpha_max = SR_ROBOT_ALPHA_MAX,
        .lat_accel_max = SR_ROBOT_LAT_ACCEL_MAX,
        .track = SR_ROBOT_TRACK,
        .wheel_accel = SR_ROBOT_WHEEL_ACCEL,
    };
    cfg->dribble = (sr_config_dribble_t){
        .v_aligned = SR_DRIBBLE_V_ALIGNED,
        .v_turning = SR_DRIBBLE_V_TURNING,
        .omega_max = SR_DRIBBLE_OMEGA_MAX,
        .accel_max = SR_DRIBBLE_ACCEL_MAX,
        .lost_time = SR_DRIBBLE_LOST_S,
        .omega_spin = SR_DRIBBLE_OMEGA_SPIN,
        .alpha_max = SR_DRIBBLE_ALPHA_MAX,
        .decel_max = SR_DRIBBLE_DECEL_MAX,
        .r_min = SR_DRIBBLE_R_MIN,
        .r_max = SR_DRIBBLE_R_MAX,
        .lead = SR_DRIBBLE_LEAD,
        .lookahead = SR_DRIBBLE_LOOKAHEAD,
        .turn_v_floor = SR_DRIBBLE_TURN_V_FLOOR,
        .seat_tol = SR_DRIBBLE_SEAT_TOL,
        .seat_time = SR_DRIBBLE_SEAT_S,
        .seat_omega = SR_DRIBBLE_SEAT_OMEGA,
        .seat_k = SR_DRIBBLE_SEAT_K,
        .seat_decel = SR_DRIBBLE_SEAT_DECEL,
        .seat_v = SR_DRIBBLE_SEAT_V,
    };
    cfg->tol = (sr_config_tol_t){
        .pos = SR_TOL_POS,
        .phi = SR_TOL_PHI,
        .v = SR_TOL_V,
        .capture_radius = SR_CAPTURE_RADIUS,
    };
    cfg->pose = (sr_config_pose_t){
        .k_phi = SR_POSE_K_PHI,
        .v_min = SR_POSE_V_MIN,
        .r_min = SR_POSE_R_MIN,
        .r_max = SR_POSE_R_MAX,
        .lead = SR_POSE_LEAD,
        .lookahead = SR_POSE_LOOKAHEAD,
        .lookahead_min = SR_POSE_LOOKAHEAD_MIN,
        .hyst_time = SR_POSE_HYST_TIME,
        .hyst_frac = SR_POSE_HYST_FRAC,
        .track_dist = SR_POSE_TRACK_DIST,
        .replan_dist = SR_POSE_REPLAN_DIST,
        .replan_phi = SR_POSE_REPLAN_PHI,
    };
    cfg->approach = (sr_config_approach_t){
        .lead = SR_APPROACH_LEAD,
        .corridor = SR_APPROACH_CORRIDOR,
        .corridor_phi = SR_APPROACH_CORRIDOR_PHI,
        .margin = SR_APPROACH_MARGIN,
        .settle = SR_APPROACH_SETTLE,
        .settle_decel = SR_APPROACH_SETTLE_DECEL,
        .funnel = SR_APPROACH_FUNNEL,
        .funnel_max = SR_APPROACH_FUNNEL_MAX,
    };
    return SR_OK;
}

sr_status sr_config_for_robot(sr_config_t *cfg, int32_t robot)
{
    if (cfg == NULL)
        return SR_E_ARG;
    if (sr_robot_name(robot) == NULL)
        return SR_E_ROBOT;
    sr_config_default(cfg);
    cfg->soccer_robot = robot;
    if (robot == SR_ROBOT_GUIDE) {
        cfg->dribble.omega_max = SR_GUIDE_DRIBBLE_OMEGA_MAX;
        cfg->dribble.omega_spin = SR_GUIDE_DRIBBLE_OMEGA_SPIN;
        cfg->dribble.alpha_max = SR_GUIDE_DRIBBLE_ALPHA_MAX;
        cfg->dribble.decel_max = SR_GUIDE_DRIBBLE_DECEL_MAX;
        cfg->dribble.r_min = SR_GUIDE_DRIBBLE_R_MIN;
        cfg->dribble.r_max = SR_GUIDE_DRIBBLE_R_MAX;
        cfg->dribble.seat_omega = SR_GUIDE_DRIBBLE_SEAT_OMEGA;
        cfg->dribble.turn_v_floor = SR_GUIDE_DRIBBLE_TURN_V_FLOOR;
        cfg->approach.settle_decel = SR_GUIDE_APPROACH_SETTLE_DECEL;
        cfg->action_time_limit = SR_GUIDE_ACTION_TIME_LIMIT_S;
    }
    return SR_OK;
}

const char *sr_robot_name(int32_t robot)
{
    switch (robot) {
    case SR_ROBOT_ROLLER:
        return "roller";
    case SR_ROBOT_GUIDE:
        return "guide";
    default:
        return NULL;
    }
}

int32_t sr_robot_from_name(const char *name)
{
    for (int32_t r = SR_ROBOT_ROLLER; r <= SR_ROBOT_GUIDE; ++r)
        if (name != NULL && strcmp(name, sr_robot_name(r)) == 0)
            return r;
    return 0;
}

static int positive(double x) { return isfinite(x) && x > 0.0; }

sr_status sr_config_validate(const sr_config_t *cfg)
{
    if (cfg == NULL)
        return SR_E_ARG;
    const sr_config_robot_t *r = &cfg->robot;
    const sr_config_dribble_t *d = &cfg->dribble;
    const sr_config_tol_t *t = &cfg->tol;
    const sr_config_pose_t *p = &cfg->pose;
    const sr_config_approach_t *a = &cfg->approach;
    if (sr_robot_name(cfg->soccer_robot) == NULL)
        return SR_E_CONFIG;
    const double all_positive[] = {
        cfg->dt, cfg->action_time_limit,
        r->v_max, r->omega_max, r->accel_max, r->decel_max, r->alpha_max, r->lat_accel_max,
        r->track, r->wheel_accel,
        d->v_aligned, d->v_turning, d->omega_max, d->accel_max, d->lost_time,
        d->omega_spin, d->alpha_max, d->decel_max, d->r_min, d->r_max, d->lead, d->lookahead,
        d->seat_tol, d->seat_time, d->seat_omega, d->seat_k, d->seat_decel, d->seat_v,
        t->pos, t->phi, t->v, t->capture_radius,
        p->k_phi, p->v_min,
        p->r_min, p->r_max, p->lead, p->lookahead, p->lookahead_min, p->hyst_time,
        p->track_dist, p->replan_dist, p->replan_phi,
        a->lead, a->corridor, a->corridor_phi, a->margin,
        a->settle, a->settle_decel, a->funnel, a->funnel_max,
    };
    for (size_t i = 0; i < sizeof all_positive / sizeof all_positive[0]; ++i)
        if (!positive(all_positive[i]))
            return SR_E_CONFIG;
    if (!isfinite(p->hyst_frac) || p->hyst_frac < 0.0)
        return SR_E_CONFIG;
    /* The dribbling limits are a subset of the robot's. */
    if (d->v_aligned > r->v_max || d->v_turning > d->v_aligned || d->omega_max > r->omega_max
        || d->accel_max > r->accel_max || d->decel_max > r->decel_max
        || d->omega_spin > d->omega_max || d->alpha_max > r->alpha_max
        || a->settle_decel > d->decel_max || d->seat_omega > d->omega_spin
        || d->seat_decel > d->decel_max || d->seat_v > d->v_turning
        || !(d->turn_v_floor >= 0.0) || d->turn_v_floor > d->v_turning)
        return SR_E_CONFIG;
    /* Planned turning radii: an ordered, non-empty range. */
    if (p->r_min > p->r_max || d->r_min > d->r_max)
        return SR_E_CONFIG;
    /* A stop must be detectable: the creep speed has to count as "stopped". */
    if (p->v_min >= t->v)
        return SR_E_CONFIG;
    /* The final-approach funnel opens at most a quarter turn. */
    if (a->corridor_phi > 1.5707963267948966)
        return SR_E_CONFIG;
    if (a->settle >= a->lead || t->capture_radius >= SR_BALL_RADIUS
        || d->seat_tol >= t->capture_radius || cfg->action_time_limit < cfg->dt)
        return SR_E_CONFIG;
    return SR_OK;
}
