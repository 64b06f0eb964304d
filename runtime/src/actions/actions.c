/* actions: goToPose, approachBall and dribbleBall on top of the path planner.
 *
 * All three re-plan every step (docs/runtime.md) between two phases:
 *   PLAN   the fastest forward path (path.c: Dubins words, a few turning radii, ranked by a
 *          speed profile; for approachBall clear of the ball) from the robot centre to the
 *          pre-pose, the lead distance behind the goal along phig; follow its first metres.
 *   FINAL  the reference point is in the corridor behind the goal, nearly aligned: track
 *          the straight line into the goal pose (control.c; into the ball for
 *          approachBall).
 *   BACKOFF approachBall starting with the ball touching or beside the body: straight away
 *          from it first (a ball already in the dribbler: SR_E_BALL_TOO_CLOSE at once).
 * goToPose's reference point is the centre; approachBall's and dribbleBall's the dribbler
 * point. dribbleBall plans with the dribbling limits. The ball is taken to be at (xg, yg),
 * as approachBall's parameters say. */
#include "sr/actions.h"

#include <math.h>
#include <stddef.h>

#include "sr/reach.h"

#include "sr_internal/control.h"
#include "sr_internal/path.h"

bool sr_actions_type_soccer(int32_t type)
{
    return type == SR_ACTIONS_GOTO_POSE || type == SR_ACTIONS_APPROACH_BALL
        || type == SR_ACTIONS_DRIBBLE_BALL;
}

bool sr_actions_type_known(int32_t type)
{
    return sr_actions_type_soccer(type) || type == SR_ACTIONS_REACH;
}

int32_t sr_actions_n_params(int32_t type)
{
    if (type == SR_ACTIONS_REACH)
        return SR_REACH_N_PARAMS;
    return sr_actions_type_soccer(type) ? SR_ACTIONS_N_PARAMS : 0;
}

const char *sr_actions_name(int32_t type)
{
    switch (type) {
    case SR_ACTIONS_GOTO_POSE:
        return "goToPose";
    case SR_ACTIONS_APPROACH_BALL:
        return "approachBall";
    case SR_ACTIONS_DRIBBLE_BALL:
        return "dribbleBall";
    case SR_ACTIONS_REACH:
        return "reach";
    default:
        return "unknown";
    }
}

bool sr_actions_param_is_speed(int32_t index)
{
    return index == SR_ACTIONS_P_VTRA || index == SR_ACTIONS_P_VTRAG;
}

bool sr_actions_param_is_heading(int32_t type, int32_t index)
{
    return sr_actions_type_soccer(type) && (index == SR_ACTIONS_P_PHI || index == SR_ACTIONS_P_PHIG);
}

/* Offset of the reference point ahead of the robot centre. */
static double ref_offset(int32_t type)
{
    return type == SR_ACTIONS_GOTO_POSE ? 0.0 : SR_DRIBBLER_OFFSET;
}

sr_status sr_actions_start_params(int32_t type, const sr_actions_state_t *s,
                                  double start[SR_ACTIONS_N_START])
{
    if (s == NULL || start == NULL)
        return SR_E_ARG;
    if (!sr_actions_type_soccer(type))
        return SR_E_ACTION_TYPE;
    const double off = ref_offset(type);
    start[SR_ACTIONS_P_X] = s->x + off * cos(s->phi);
    start[SR_ACTIONS_P_Y] = s->y + off * sin(s->phi);
    start[SR_ACTIONS_P_PHI] = s->phi;
    start[SR_ACTIONS_P_VTRA] = s->v;
    return SR_OK;
}

/* A soccer type and finite parameters: the checks of every entry taking an action's
 * parameters. */
static sr_status check_params(int32_t type, const double params[SR_ACTIONS_N_PARAMS])
{
    if (!sr_actions_type_soccer(type))
        return SR_E_ACTION_TYPE;
    for (int i = 0; i < SR_ACTIONS_N_PARAMS; ++i)
        if (!isfinite(params[i]))
            return SR_E_NOT_FINITE;
    return SR_OK;
}

sr_status sr_actions_start(sr_actions_t *a, const sr_config_t *cfg, int32_t type,
                           const double params[SR_ACTIONS_N_PARAMS],
                           const sr_actions_cmd_t *prev)
{
    if (a == NULL || cfg == NULL || params == NULL || prev == NULL)
        return SR_E_ARG;
    const sr_status st = check_params(type, params);
    if (st != SR_OK)
        return st;
    a->cfg = cfg;
    a->type = (sr_actions_type)type;
    for (int i = 0; i < 4; ++i)
        a->goal[i] = params[SR_ACTIONS_P_XG + i];
    a->last = *prev;
    a->phase = SR_ACTIONS_PHASE_PLAN;
    a->plan_word = -1;
    a->plan_radius = -1;
    a->path_s = 0.0;
    for (int i = 0; i < 3; ++i)
        a->path_start[i] = a->path_len[i] = a->path_kappa[i] = 0.0;
    a->lost_steps = 0;
    a->seat_steps = 0;
    a->backoff_dir = 0.0;
    a->checked = false;
    return SR_OK;
}

static sr_actions_pose_t robot_pose(const sr_actions_state_t *s)
{
    return (sr_actions_pose_t){s->x, s->y, s->phi};
}

/* The robot-centre pose that puts the reference point at (x, y) with heading phi. */
static sr_actions_pose_t centre_for(double x, double y, double phi, double off)
{
    return (sr_actions_pose_t){x - off * cos(phi), y - off * sin(phi), phi};
}

static bool ball_in_dribbler(const sr_config_t *cfg, const sr_actions_state_t *s)
{
    const double dx = s->x + SR_DRIBBLER_OFFSET * cos(s->phi) - s->ball_x;
    const double dy = s->y + SR_DRIBBLER_OFFSET * sin(s->phi) - s->ball_y;
    return s->ball_held || dx * dx + dy * dy <= cfg->tol.capture_radius * cfg->tol.capture_radius;
}

/* Distance of the ball centre from the dribbler point (where a seated ball is). */
static double ball_offset(const sr_actions_state_t *s)
{
    return hypot(s->x + SR_DRIBBLER_OFFSET * cos(s->phi) - s->ball_x,
                 s->y + SR_DRIBBLER_OFFSET * sin(s->phi) - s->ball_y);
}

bool sr_actions_post(const sr_actions_t *a, const sr_actions_state_t *s)
{
    if (a == NULL || s == NULL || a->cfg == NULL)
        return false;
    const sr_config_t *cfg = a->cfg;
    const double off = ref_offset(a->type);
    const double dx = s->x + off * cos(s->phi) - a->goal[0];
    const double dy = s->y + off * sin(s->phi) - a->goal[1];
    if (dx * dx + dy * dy > cfg->tol.pos * cfg->tol.pos)
        return false;
    if (fabs(sr_actions_wrap(s->phi - a->goal[2])) > cfg->tol.phi)
        return false;
    if (fabs(s->v - a->goal[3]) > cfg->tol.v)
        return false;
    return a->type == SR_ACTIONS_GOTO_POSE || ball_in_dribbler(cfg, s);
}

/* ---- the plan ------------------------------------------------------------------------ */

/* Where the reference point of a robot at pose p is, in the approach frame of the goal at
 * (gx, gy) approached along phig: along < 0 behind the goal, lat sideways. */
static void approach_frame(sr_actions_pose_t p, double off, double gx, double gy, double phig,
                           double *along, double *lat)
{
    const double c = cos(phig), s = sin(phig);
    const double dx = p.x + off * cos(p.phi) - gx;
    const double dy = p.y + off * sin(p.phi) - gy;
    *along = c * dx + s * dy;
    *lat = -s * dx + c * dy;
}

/* In the funnel behind the goal: far enough behind, nearly aligned, and laterally within
 * a width that grows with the distance behind; from here the line-following law's path to
 * the goal is straight or nearly so, without a loop. `slack` widens the test (hysteresis). */
static bool in_corridor(const sr_config_t *cfg, sr_actions_pose_t p, double off, double lead,
                        const double goal[4], double slack)
{
    double along, lat;
    approach_frame(p, off, goal[0], goal[1], goal[2], &along, &lat);
    const double behind = -along - 0.5 * lead;
    const double width = fmin(cfg->approach.corridor + cfg->approach.funnel * fmax(0.0, behind),
                              cfg->approach.funnel_max);
    return fabs(lat) <= slack * width
        && fabs(sr_actions_wrap(p.phi - goal[2])) <= slack * cfg->approach.corridor_phi
        && (slack > 1.0 ? along <= cfg->tol.pos : behind >= 0.0);
}

/* The limits a controller plans with: the robot's or the dribbling ones, and approachBall's
 * own lead and settling. */
static void plan_limits(const sr_config_t *cfg, int32_t type, sr_actions_limits_t *lim)
{
    sr_actions_limits(cfg, type == SR_ACTIONS_DRIBBLE_BALL, lim);
    if (type == SR_ACTIONS_APPROACH_BALL) {
        lim->lead = cfg->approach.lead;
        lim->settle = cfg->approach.settle;
        lim->settle_decel = cfg->approach.settle_decel;
    }
}

/* BACKOFF: straight along the heading (forwards or in reverse, away from the ball at
 * (xg, yg)) until the gap is SR_APPROACH_BACKOFF_CLEAR, then to a stop. True once stopped
 * there: the normal approach takes over. */
static bool backoff_step(sr_actions_t *a, const sr_actions_state_t *s,
                         const sr_actions_limits_t *lim, sr_actions_cmd_t *cmd)
{
    const sr_config_t *cfg = a->cfg;
    const double dt = cfg->dt;
    const bool clear = sr_actions_ball_gap(robot_pose(s), a->goal[0], a->goal[1])
                       >= SR_APPROACH_BACKOFF_CLEAR;
    if (clear && a->last.v == 0.0 && a->last.omega == 0.0)
        return true;
    const double v_ref = clear ? 0.0 : a->backoff_dir * SR_APPROACH_BACKOFF_V;
    const double v0 = a->last.v, w0 = a->last.omega;
    /* sr_actions_output keeps v >= 0; the same rate limits, signed. */
    const bool faster = fabs(v_ref) > fabs(v0) && v_ref * v0 >= 0.0;
    const double dv_max = (faster ? lim->accel : lim->decel) * dt;
    double dv = fmin(fmax(v_ref - v0, -dv_max), dv_max);
    double dw = fmin(fmax(-w0, -lim->alpha * dt), lim->alpha * dt);
    const double dwheel = fabs(dv) + 0.5 * lim->track * fabs(dw);
    if (dwheel > lim->wheel_accel * dt) {
        const double f = lim->wheel_accel * dt / dwheel;
        dv *= f;
        dw *= f;
    }
    /* Land on zero exactly, so the stop is seen. */
    cmd->v = fabs(v0 + dv) < 1e-9 ? 0.0 : v0 + dv;
    cmd->omega = fabs(w0 + dw) < 1e-9 ? 0.0 : w0 + dw;
    a->last = *cmd;
    return false;
}

/* One step of any of the three controllers (the dribbleBall ball check is the caller's;
 * `seating`: dribbleBall with the ball not yet seated). */
static void plan_step(sr_actions_t *a, const sr_actions_state_t *s, bool seating,
                      sr_actions_cmd_t *cmd)
{
    const sr_config_t *cfg = a->cfg;
    const double *g = a->goal;
    const bool ball = a->type == SR_ACTIONS_APPROACH_BALL;
    const double off = ref_offset(a->type);
    const sr_actions_pose_t p = robot_pose(s);
    sr_actions_limits_t lim;
    plan_limits(cfg, a->type, &lim);
    if (seating) {
        /* Turn little and brake gently until the roller has pulled the ball onto the plate;
         * keep driving into a ball still ahead of the pocket, but not past the goal. */
        lim.seating = true;
        lim.seat_omega = cfg->dribble.seat_omega;
        lim.seat_decel = cfg->dribble.seat_decel;
        const double to_goal = hypot(p.x + off * cos(p.phi) - g[0], p.y + off * sin(p.phi) - g[1]);
        lim.seat_v_max = cfg->dribble.seat_v;
        if (ball_offset(s) > cfg->dribble.seat_tol)
            lim.seat_v_min = fmin(cfg->dribble.seat_v,
                                  sqrt(2.0 * lim.seat_decel * fmax(0.0, to_goal - cfg->tol.pos)));
        /* The bearing of the ball from the heading, seen from the robot centre: turning
         * towards it slides the pocket under it, off the guide post it leans on. */
        const double c = cos(p.phi), sn = sin(p.phi);
        const double bx = s->ball_x - p.x, by = s->ball_y - p.y;
        lim.seat_omega_ref = cfg->dribble.seat_k * atan2(-sn * bx + c * by, c * bx + sn * by);
    }

    if (a->phase == SR_ACTIONS_PHASE_BACKOFF) {
        if (!backoff_step(a, s, &lim, cmd))
            return;
        a->phase = SR_ACTIONS_PHASE_PLAN;
    }
    /* Already at the goal point: only the heading (and speed) is left, turn there. */
    const double ex = p.x + off * cos(p.phi) - g[0], ey = p.y + off * sin(p.phi) - g[1];
    if (ex * ex + ey * ey <= cfg->tol.pos * cfg->tol.pos)
        a->phase = SR_ACTIONS_PHASE_FINAL;
    else if (a->phase == SR_ACTIONS_PHASE_FINAL && !in_corridor(cfg, p, off, lim.lead, g, 2.0))
        a->phase = SR_ACTIONS_PHASE_PLAN;
    if (a->phase != SR_ACTIONS_PHASE_FINAL && in_corridor(cfg, p, off, lim.lead, g, 1.0))
        a->phase = SR_ACTIONS_PHASE_FINAL;
    if (a->phase == SR_ACTIONS_PHASE_FINAL) {
        a->plan_word = -1;
        a->plan_radius = -1;
        sr_actions_track(cfg, &lim, p, centre_for(g[0], g[1], g[2], off), off, g[3],
                         &a->last, cmd);
        return;
    }

    const sr_path_problem_t pb = {
        .lim = &lim,
        .start = p,
        .target = centre_for(g[0], g[1], g[2], off + lim.lead),
        .v0 = a->last.v,
        .v_goal = g[3],
        .ball = ball,
        .ball_x = g[0],
        .ball_y = g[1],
        .margin = cfg->approach.margin,
    };
    /* The path followed so far, if the robot is still on it. */
    sr_path_t path, tail, best;
    double e = 0.0, th = 0.0;
    bool keep = false;
    if (a->plan_word >= 0) {
        path = (sr_path_t){.start = {a->path_start[0], a->path_start[1], a->path_start[2]},
                                .word = a->plan_word, .radius = a->plan_radius};
        path.length = 0.0;
        for (int i = 0; i < 3; ++i) {
            path.len[i] = a->path_len[i];
            path.kappa[i] = a->path_kappa[i];
            path.length += path.len[i];
        }
        double s_now;
        sr_path_project(&path, p, a->path_s, 0.05, 0.05 + 5.0 * fabs(a->last.v) * cfg->dt,
                        &s_now, &e, &th);
        keep = fabs(e) <= cfg->pose.replan_dist && fabs(th) <= cfg->pose.replan_phi;
        /* Level with the goal or past it without having reached it (it missed the funnel
         * by a little): following the path's straight extension would creep away for
         * ever, so plan anew (a loop back). */
        double along, lat;
        approach_frame(p, off, g[0], g[1], g[2], &along, &lat);
        if (along >= 0.0)
            keep = false;
        if (keep) {
            a->path_s = s_now;
            sr_path_tail(&path, s_now, &tail);
        }
    }
    /* A new path from here, adopted if the old one is lost or this one is clearly faster
     * (hysteresis: near-equal candidates do not alternate). */
    if (sr_path_choose(&pb, &best)) {
        const double t_keep = keep ? sr_path_time(&pb, &tail) : HUGE_VAL;
        if (!keep
            || best.time < t_keep - cfg->pose.hyst_time - cfg->pose.hyst_frac * t_keep) {
            keep = true;
            path = best;
            tail = best;
            e = 0.0;
            th = 0.0;
            a->plan_word = best.word;
            a->plan_radius = best.radius;
            a->path_start[0] = best.start.x;
            a->path_start[1] = best.start.y;
            a->path_start[2] = best.start.phi;
            for (int i = 0; i < 3; ++i) {
                a->path_len[i] = best.len[i];
                a->path_kappa[i] = best.kappa[i];
            }
            a->path_s = 0.0;
        }
    }
    if (!keep) {
        /* No word exists (only for degenerate input): hold the course, slowing down. */
        a->plan_word = -1;
        sr_actions_output(cfg, &lim, 0.0, 0.0, false, 0.0, &a->last, cmd);
        return;
    }
    double v_ref, kappa;
    sr_path_reference(&pb, &tail, e, th, cfg->pose.track_dist, cfg->pose.v_min, &v_ref, &kappa);
    sr_actions_output(cfg, &lim, v_ref, kappa, false, 0.0, &a->last, cmd);
}

/* ---- the controller's estimate --------------------------------------------------------- */

/* A lower bound of sr_path_time for a path of length len: no faster than accelerating from
 * v0 (at most v_max) at lim->accel up to v_max and holding it, whatever the path's caps, its
 * braking and its lead (each only adds time). */
static double least_time(const sr_actions_limits_t *lim, double v0, double len)
{
    const double v_top = fmax(lim->v_max, 1e-3); /* 1e-3: segment_time's least speed */
    const double u = fmin(v0, v_top);
    const double ramp = (v_top * v_top - u * u) / (2.0 * lim->accel);
    if (len <= ramp)
        return (sqrt(u * u + 2.0 * lim->accel * len) - u) / lim->accel;
    return (v_top - u) / lim->accel + (len - ramp) / v_top;
}

sr_status sr_actions_path_time(const sr_config_t *cfg, int32_t type,
                               const double params[SR_ACTIONS_N_PARAMS], double *seconds)
{
    if (params == NULL || seconds == NULL)
        return SR_E_ARG;
    const sr_status st = check_params(type, params);
    if (st != SR_OK)
        return st;
    sr_config_t defaults;
    if (cfg == NULL) {
        sr_config_default(&defaults);
        cfg = &defaults;
    }
    /* The limits and the pre-pose plan_step plans with. */
    const double off = ref_offset(type);
    sr_actions_limits_t lim;
    plan_limits(cfg, type, &lim);
    const double phi = params[SR_ACTIONS_P_PHI];
    const sr_path_problem_t pb = {
        .lim = &lim,
        .start = centre_for(params[SR_ACTIONS_P_X], params[SR_ACTIONS_P_Y], phi, off),
        .target = centre_for(params[SR_ACTIONS_P_XG], params[SR_ACTIONS_P_YG],
                             params[SR_ACTIONS_P_PHIG], off + lim.lead),
        .v0 = params[SR_ACTIONS_P_VTRA],
        .v_goal = params[SR_ACTIONS_P_VTRAG],
    };
    /* The six words, shortest first; one whose length alone takes as long as the best time
     * so far (least_time) cannot beat it, nor can any longer one: the same minimum as
     * timing all six (a margin of 1e-9 keeps rounding out of that). */
    const double r = sr_path_radius(&lim, 0);
    sr_path_frame_t frame;
    sr_path_frame(pb.start, pb.target, &frame);
    sr_path_t paths[SR_PATH_N_WORDS];
    int n = 0;
    for (int w = 0; w < SR_PATH_N_WORDS; ++w) {
        if (!sr_path_dubins_in(&frame, w, r, pb.start, &paths[n]))
            continue;
        for (int j = n++; j > 0 && paths[j - 1].length > paths[j].length; --j) {
            const sr_path_t t = paths[j];
            paths[j] = paths[j - 1];
            paths[j - 1] = t;
        }
    }
    double best = INFINITY;
    for (int j = 0; j < n && least_time(&lim, pb.v0, paths[j].length) < best * (1.0 + 1e-9);
         ++j)
        best = fmin(best, sr_path_time(&pb, &paths[j]));
    /* LSL and RSR exist between any two poses (their p2 is a squared distance); only if
     * rounding refused all six would there be no estimate, then 0. */
    *seconds = isfinite(best) ? best : 0.0;
    return SR_OK;
}

/* ---- step ---------------------------------------------------------------------------- */

sr_status sr_actions_step(sr_actions_t *a, const sr_actions_state_t *s, sr_actions_cmd_t *cmd)
{
    if (a == NULL || s == NULL || cmd == NULL || a->cfg == NULL)
        return SR_E_ARG;
    if (sr_actions_post(a, s))
        return SR_DONE;
    const sr_config_t *cfg = a->cfg;
    if (a->type == SR_ACTIONS_APPROACH_BALL && !a->checked) {
        a->checked = true;
        const sr_actions_pose_t p = robot_pose(s);
        const double dx = p.x + SR_DRIBBLER_OFFSET * cos(p.phi) - a->goal[0];
        const double dy = p.y + SR_DRIBBLER_OFFSET * sin(p.phi) - a->goal[1];
        if (dx * dx + dy * dy <= cfg->tol.capture_radius * cfg->tol.capture_radius) {
            /* Already in the dribbler, off phig or vtrag: backing off drags the ball along
             * (the roller) and turning pushes it off (xg, yg); fail now, not in 30 s. */
            cmd->v = 0.0;
            cmd->omega = 0.0;
            a->last = *cmd;
            return SR_E_BALL_TOO_CLOSE;
        }
        /* Touching or beside the body: every path around the ball pushes it off (xg, yg)
         * and the approach times out, so first drive straight away from it. */
        if (sr_actions_ball_gap(p, a->goal[0], a->goal[1]) < SR_APPROACH_BACKOFF_GAP) {
            const double ahead =
                cos(p.phi) * (a->goal[0] - p.x) + sin(p.phi) * (a->goal[1] - p.y);
            a->phase = SR_ACTIONS_PHASE_BACKOFF;
            a->backoff_dir = ahead > 0.0 ? -1.0 : 1.0;
        }
    }
    switch (a->type) {
    case SR_ACTIONS_GOTO_POSE:
    case SR_ACTIONS_APPROACH_BALL:
        plan_step(a, s, false, cmd);
        return SR_OK;
    case SR_ACTIONS_DRIBBLE_BALL:
        a->lost_steps = ball_in_dribbler(cfg, s) ? 0 : a->lost_steps + 1;
        if ((double)a->lost_steps * cfg->dt >= cfg->dribble.lost_time) {
            cmd->v = 0.0;
            cmd->omega = 0.0;
            a->last = *cmd;
            return SR_E_BALL_LOST;
        }
        /* Seated: close to the dribbler point; unseated again only beyond twice that
         * (hysteresis), so a ball on the edge does not toggle the limits. */
        const double off_b = ball_offset(s);
        const int32_t seat_need = (int32_t)ceil(cfg->dribble.seat_time / cfg->dt - 1e-9);
        if (a->lost_steps > 0 || off_b > 2.0 * cfg->dribble.seat_tol)
            a->seat_steps = 0;
        else if (off_b <= cfg->dribble.seat_tol && a->seat_steps < seat_need)
            ++a->seat_steps;
        plan_step(a, s, a->seat_steps < seat_need, cmd);
        return SR_OK;
    case SR_ACTIONS_REACH: /* not a soccer controller: sr_actions_start refuses it */
        break;
    }
    return SR_E_ACTION_TYPE;
}
