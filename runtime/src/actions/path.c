/* The shortest-forward-path planner (docs/runtime.md, "Path planner").
 *
 * Geometry. A forward-only robot of minimum turning radius R goes from one pose to another
 * on a shortest path made of at most three arcs of radius R and straight segments, one of
 * six words LSL, RSR, LSR, RSL, RLR, LRL (Dubins 1957). The closed forms below are the
 * standard ones in the frame where the start is at the origin and the goal on the x axis
 * at d = distance / R, with a and b the start and goal headings in that frame.
 *
 * Time. The robot's top speed on an arc of radius R is capped (yaw rate, lateral
 * acceleration, dribbling trade-off), so a tighter radius is shorter but slower. Each tick
 * tries the six words for SR_PATH_N_RADII radii and ranks them by the time of a trapezoidal
 * speed profile (acceleration and deceleration limits, the cap of each segment, the present
 * speed at the start and the goal speed at the end of the lead).
 *
 * Collision (approachBall). The body rectangle is sampled along each candidate, fastest
 * first, until one keeps the margin off the ball; segments far from the ball are skipped
 * without sampling. */
#include "sr_internal/path.h"

#include <math.h>

#define SR_PI 3.14159265358979323846
#define SR_TWO_PI (2.0 * SR_PI)
#define N_CAND (SR_PATH_N_RADII * SR_PATH_N_WORDS)
#define N_SEG 4 /* three Dubins segments and the lead */

static double mod2pi(double x)
{
    double w = fmod(x, SR_TWO_PI);
    if (w < 0.0)
        w += SR_TWO_PI;
    return w;
}

double sr_path_radius(const sr_actions_limits_t *lim, int i)
{
    if (SR_PATH_N_RADII == 1 || lim->r_max <= lim->r_min)
        return lim->r_min;
    const double f = (double)i / (double)(SR_PATH_N_RADII - 1);
    return lim->r_min * pow(lim->r_max / lim->r_min, f);
}

void sr_path_frame(sr_actions_pose_t a, sr_actions_pose_t b, sr_path_frame_t *f)
{
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double theta = atan2(dy, dx);
    f->dist = sqrt(dx * dx + dy * dy);
    f->a = mod2pi(a.phi - theta);
    f->b = mod2pi(b.phi - theta);
    f->sa = sin(f->a);
    f->sb = sin(f->b);
    f->ca = cos(f->a);
    f->cb = cos(f->b);
    f->cab = cos(f->a - f->b);
}

/* Normalised segment lengths (t, p, q) of a word at d = dist / r; false if it does not
 * exist. */
static bool word_lengths(int w, double d, const sr_path_frame_t *f, double out[3])
{
    const double a = f->a, b = f->b;
    const double sa = f->sa, sb = f->sb, ca = f->ca, cb = f->cb, cab = f->cab;
    double p2, th, tmp;
    switch (w) {
    case SR_PATH_LSL:
        p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
        if (p2 < 0.0)
            return false;
        th = atan2(cb - ca, d + sa - sb);
        out[0] = mod2pi(th - a);
        out[1] = sqrt(p2);
        out[2] = mod2pi(b - th);
        return true;
    case SR_PATH_RSR:
        p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
        if (p2 < 0.0)
            return false;
        th = atan2(ca - cb, d - sa + sb);
        out[0] = mod2pi(a - th);
        out[1] = sqrt(p2);
        out[2] = mod2pi(th - b);
        return true;
    case SR_PATH_LSR:
        p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
        if (p2 < 0.0)
            return false;
        out[1] = sqrt(p2);
        th = atan2(-ca - cb, d + sa + sb) - atan2(-2.0, out[1]);
        out[0] = mod2pi(th - a);
        out[2] = mod2pi(th - b);
        return true;
    case SR_PATH_RSL:
        p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
        if (p2 < 0.0)
            return false;
        out[1] = sqrt(p2);
        th = atan2(ca + cb, d - sa - sb) - atan2(2.0, out[1]);
        out[0] = mod2pi(a - th);
        out[2] = mod2pi(b - th);
        return true;
    case SR_PATH_RLR:
        tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
        if (fabs(tmp) > 1.0)
            return false;
        out[1] = SR_TWO_PI - acos(tmp);
        out[0] = mod2pi(a - atan2(ca - cb, d - sa + sb) + 0.5 * out[1]);
        out[2] = mod2pi(a - b - out[0] + out[1]);
        return true;
    case SR_PATH_LRL:
        tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
        if (fabs(tmp) > 1.0)
            return false;
        out[1] = SR_TWO_PI - acos(tmp);
        out[0] = mod2pi(-a + atan2(-ca + cb, d + sa - sb) + 0.5 * out[1]);
        out[2] = mod2pi(b - a - out[0] + out[1]);
        return true;
    default:
        return false;
    }
}

/* Turn direction of each segment: +1 left, -1 right, 0 straight. */
static const int word_dirs[SR_PATH_N_WORDS][3] = {
    {1, 0, 1}, {-1, 0, -1}, {1, 0, -1}, {-1, 0, 1}, {-1, 1, -1}, {1, -1, 1},
};

bool sr_path_dubins(int word, double r, sr_actions_pose_t a, sr_actions_pose_t b,
                    sr_path_t *out)
{
    if (word < 0 || word >= SR_PATH_N_WORDS || !(r > 0.0))
        return false;
    sr_path_frame_t f;
    sr_path_frame(a, b, &f);
    return sr_path_dubins_in(&f, word, r, a, out);
}

bool sr_path_dubins_in(const sr_path_frame_t *f, int word, double r, sr_actions_pose_t a,
                       sr_path_t *out)
{
    if (word < 0 || word >= SR_PATH_N_WORDS || !(r > 0.0))
        return false;
    double n[3];
    if (!word_lengths(word, f->dist / r, f, n))
        return false;
    /* Already on the first arc's end (rounding): no full circle. */
    if (n[0] > SR_TWO_PI - 1e-9)
        n[0] = 0.0;
    out->start = a;
    out->lead_used = 0.0;
    out->word = word;
    out->r = r;
    out->length = 0.0;
    for (int i = 0; i < 3; ++i) {
        out->len[i] = n[i] * r;
        out->kappa[i] = (double)word_dirs[word][i] / r;
        out->length += out->len[i];
    }
    out->time = INFINITY;
    out->min_gap = INFINITY;
    return true;
}

/* The pose after l metres at curvature kappa. */
static sr_actions_pose_t advance(sr_actions_pose_t p, double kappa, double l)
{
    if (kappa == 0.0) {
        p.x += l * cos(p.phi);
        p.y += l * sin(p.phi);
        return p;
    }
    const double phi1 = p.phi + kappa * l;
    p.x += (sin(phi1) - sin(p.phi)) / kappa;
    p.y -= (cos(phi1) - cos(p.phi)) / kappa;
    p.phi = phi1;
    return p;
}

sr_actions_pose_t sr_path_pose_at(const sr_path_t *path, sr_actions_pose_t start, double s)
{
    sr_actions_pose_t p = start;
    s = fmax(s, 0.0);
    for (int i = 0; i < 3; ++i) {
        const double l = fmin(s, path->len[i]);
        p = advance(p, path->kappa[i], l);
        s -= l;
    }
    p.phi = sr_actions_wrap(p.phi);
    return p;
}

/* Time over a segment of length L entered at u, left at w, capped at c. */
static double segment_time(double L, double u, double w, double c, double acc, double dec)
{
    if (L <= 0.0)
        return 0.0;
    u = fmin(u, c);
    w = fmin(w, c);
    const double vp2 = (2.0 * acc * dec * L + dec * u * u + acc * w * w) / (acc + dec);
    const double vp = fmax(fmin(c, sqrt(vp2)), fmax(1e-3, fmax(u, w)));
    const double ramp = (vp * vp - u * u) / (2.0 * acc) + (vp * vp - w * w) / (2.0 * dec);
    return (vp - u) / acc + (vp - w) / dec + fmax(0.0, L - ramp) / vp;
}

/* Speed at the end of the lead's braking part (the settle part follows at settle_decel). */
static double lead_end_speed(const sr_actions_limits_t *lim, double v_goal)
{
    return sqrt(v_goal * v_goal + 2.0 * lim->settle_decel * fmin(lim->settle, lim->lead));
}

static void segments(const sr_path_problem_t *pb, const sr_path_t *path, double L[N_SEG],
                     double c[N_SEG])
{
    const sr_actions_limits_t *lim = pb->lim;
    /* On an arc the yaw rate is also kept low enough that ramping it in and out at the
     * yaw acceleration limit takes little heading (omega^2 / alpha <= SR_PATH_RAMP_HEADING):
     * the robot then stays close to the planned arc. */
    const double w_arc = sqrt(SR_PATH_RAMP_HEADING * lim->alpha);
    for (int i = 0; i < 3; ++i) {
        L[i] = path->len[i];
        c[i] = sr_actions_speed_cap(lim, path->kappa[i]);
        if (path->kappa[i] != 0.0)
            c[i] = fmin(c[i], w_arc / fabs(path->kappa[i]));
    }
    L[3] = fmax(0.0, lim->lead - lim->settle - path->lead_used);
    c[3] = sr_actions_speed_cap(lim, 0.0);
}

/* Length of the window the commanded curvature is averaged over: at least the distance the
 * yaw rate needs to ramp through each curvature jump of the path at the speed the robot will
 * have there (no more than now, no more than the cap after the jump), so the averaged
 * curvature never asks for more than the yaw acceleration. */
static double window_length(const sr_actions_limits_t *lim, const sr_path_t *path,
                            const double c[N_SEG], double v)
{
    double w = fmax(lim->lookahead_min, v * lim->lookahead);
    double prev = 0.0, u = v;
    for (int i = 0; i < N_SEG; ++i) {
        const double k = i < 3 ? path->kappa[i] : 0.0;
        if (i < 3 && path->len[i] <= 0.0)
            continue;
        u = fmin(u, c[i]); /* the speed at the junction: within the caps on both sides */
        w = fmax(w, u * u * fabs(k - prev) / lim->alpha);
        prev = k;
        u = fmin(v, c[i]);
    }
    return w;
}

double sr_path_time(const sr_path_problem_t *pb, const sr_path_t *path)
{
    const sr_actions_limits_t *lim = pb->lim;
    double L[N_SEG], c[N_SEG], B[N_SEG + 1], F[N_SEG + 1];
    segments(pb, path, L, c);
    const double v_end = lead_end_speed(lim, pb->v_goal);
    /* Backward pass: the fastest speed at each segment start from which the rest can be
     * braked; forward pass: the speed reachable from the present one. */
    B[N_SEG] = v_end;
    for (int k = N_SEG - 1; k >= 1; --k)
        B[k] = fmin(fmin(c[k], c[k - 1]), sqrt(B[k + 1] * B[k + 1] + 2.0 * lim->brake * L[k]));
    B[0] = pb->v0;
    F[0] = pb->v0;
    double t = 0.0;
    for (int k = 0; k < N_SEG; ++k) {
        F[k + 1] = fmin(B[k + 1], sqrt(F[k] * F[k] + 2.0 * lim->accel * L[k]));
        t += segment_time(L[k], F[k], F[k + 1], c[k], lim->accel, lim->brake);
    }
    /* The settle part, at its mean speed. */
    const double s = fmin(lim->settle, lim->lead);
    if (s > 0.0)
        t += 2.0 * s / (v_end + pb->v_goal + 1e-3);
    /* Too fast for a first arc longer than the averaging window: it would be driven wider
     * than planned, after braking. */
    const double window = window_length(lim, path, c, pb->v0);
    if (path->kappa[0] != 0.0 && path->len[0] > window && pb->v0 > c[0])
        t += 2.0 * (pb->v0 - c[0]) / lim->decel;
    return t;
}

/* Least gap between the body and the ball along the path, sampled. */
static double path_gap(const sr_path_problem_t *pb, const sr_path_t *path)
{
    /* Beyond this distance of the robot centre the ball cannot touch the body. */
    const double reach = 0.5 * sqrt(SR_ROBOT_LENGTH * SR_ROBOT_LENGTH
                                    + SR_ROBOT_WIDTH * SR_ROBOT_WIDTH)
                         + SR_BALL_RADIUS + pb->margin + SR_PATH_SAMPLE_STEP;
    double step = fmax(SR_PATH_SAMPLE_STEP, path->length / (double)SR_PATH_MAX_SAMPLES);
    double gap = INFINITY;
    sr_actions_pose_t p = path->start;
    for (int i = 0; i < 3; ++i) {
        const double l = path->len[i], k = path->kappa[i];
        /* Distance from the ball to the segment's circle or line: skip it if far. */
        double far;
        if (k == 0.0) {
            const double ux = cos(p.phi), uy = sin(p.phi);
            const double bx = pb->ball_x - p.x, by = pb->ball_y - p.y;
            const double t = fmin(fmax(bx * ux + by * uy, 0.0), l);
            far = hypot(bx - t * ux, by - t * uy);
        } else {
            const double cx = p.x - sin(p.phi) / k, cy = p.y + cos(p.phi) / k;
            far = fabs(hypot(pb->ball_x - cx, pb->ball_y - cy) - 1.0 / fabs(k));
        }
        if (far <= reach && l > 0.0) {
            const int n = (int)ceil(l / step);
            const int m = n < SR_PATH_MAX_SAMPLES ? n : SR_PATH_MAX_SAMPLES;
            for (int j = 1; j <= m; ++j) {
                const sr_actions_pose_t q = advance(p, k, l * (double)j / (double)m);
                gap = fmin(gap, sr_actions_ball_gap(q, pb->ball_x, pb->ball_y));
            }
        }
        p = advance(p, k, l);
    }
    return gap;
}

bool sr_path_choose(const sr_path_problem_t *pb, sr_path_t *out)
{
    sr_path_t cand[N_CAND];
    int order[N_CAND];
    int n = 0;
    sr_path_frame_t f;
    sr_path_frame(pb->start, pb->target, &f);
    for (int i = 0; i < SR_PATH_N_RADII; ++i) {
        const double r = sr_path_radius(pb->lim, i);
        for (int w = 0; w < SR_PATH_N_WORDS; ++w) {
            sr_path_t *c = &cand[n];
            if (!sr_path_dubins_in(&f, w, r, pb->start, c))
                continue;
            c->radius = i;
            c->time = sr_path_time(pb, c);
            /* Insertion by time (stable: equal times keep the order of generation). */
            int j = n;
            while (j > 0 && cand[order[j - 1]].time > c->time) {
                order[j] = order[j - 1];
                --j;
            }
            order[j] = n;
            ++n;
        }
    }
    if (n == 0)
        return false;
    /* With the ball, the gap required is the margin, or no less than the gap there is now
     * when the robot starts closer than that. */
    double need = -INFINITY;
    if (pb->ball) {
        const double gap0 = sr_actions_ball_gap(pb->start, pb->ball_x, pb->ball_y);
        need = fmin(pb->margin, gap0 - 0.01);
    }
    int best = -1, widest = -1;
    for (int j = 0; j < n; ++j) {
        sr_path_t *c = &cand[order[j]];
        if (pb->ball) {
            c->min_gap = path_gap(pb, c);
            if (widest < 0 || c->min_gap > cand[widest].min_gap)
                widest = order[j];
            if (c->min_gap < need)
                continue;
        }
        best = order[j];
        break;
    }
    if (best < 0) {
        *out = cand[widest];
        return true;
    }
    *out = cand[best];
    return true;
}

void sr_path_tail(const sr_path_t *path, double s, sr_path_t *out)
{
    *out = *path;
    s = fmax(s, 0.0);
    out->start = sr_path_pose_at(path, path->start, s);
    out->length = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double l = fmin(s, path->len[i]);
        out->len[i] = path->len[i] - l;
        out->length += out->len[i];
        s -= l;
    }
    if (s > 0.0) {
        /* Beyond the end, along the extension. */
        out->start.x += s * cos(out->start.phi);
        out->start.y += s * sin(out->start.phi);
        out->lead_used = path->lead_used + s;
    }
}

void sr_path_project(const sr_path_t *path, sr_actions_pose_t p, double s_prev,
                     double back, double ahead, double *s, double *e, double *th)
{
    const double lo = s_prev - back, hi = s_prev + ahead;
    double best = INFINITY, s0 = 0.0;
    sr_actions_pose_t q = path->start;
    *s = fmax(s_prev, 0.0);
    *e = 0.0;
    *th = sr_actions_wrap(p.phi - sr_path_pose_at(path, path->start, *s).phi);
    for (int i = 0; i < 4; ++i) {
        /* Segment 3 is the straight extension beyond the end. */
        const double l = i < 3 ? path->len[i] : HUGE_VAL;
        const double k = i < 3 ? path->kappa[i] : 0.0;
        const double t_lo = fmax(0.0, lo - s0), t_hi = fmin(l, hi - s0);
        if (t_lo <= t_hi && (i == 3 || l > 0.0)) {
            double t, ei;
            if (k == 0.0) {
                const double ux = cos(q.phi), uy = sin(q.phi);
                const double dx = p.x - q.x, dy = p.y - q.y;
                t = fmin(fmax(dx * ux + dy * uy, t_lo), t_hi);
                ei = ux * (dy - t * uy) - uy * (dx - t * ux);
            } else {
                const double r = 1.0 / fabs(k), sg = k > 0.0 ? 1.0 : -1.0;
                const double cx = q.x - sin(q.phi) / k, cy = q.y + cos(q.phi) / k;
                const double psi0 = atan2(q.y - cy, q.x - cx);
                const double dpsi = mod2pi(sg * (atan2(p.y - cy, p.x - cx) - psi0));
                /* Past the end of the arc: the nearer end. */
                const double span = l / r;
                t = dpsi <= span ? dpsi * r
                                 : (dpsi - span < SR_TWO_PI - dpsi ? l : 0.0);
                t = fmin(fmax(t, t_lo), t_hi);
                ei = 0.0; /* from the foot point below */
            }
            const sr_actions_pose_t f = advance(q, k, t);
            const double dx = p.x - f.x, dy = p.y - f.y;
            const double d2 = dx * dx + dy * dy;
            if (k != 0.0)
                ei = cos(f.phi) * dy - sin(f.phi) * dx;
            if (d2 < best) {
                best = d2;
                *s = s0 + t;
                *e = ei;
                *th = sr_actions_wrap(p.phi - f.phi);
            }
        }
        if (i < 3) {
            q = advance(q, k, l);
            s0 += l;
        }
    }
}

void sr_path_reference(const sr_path_problem_t *pb, const sr_path_t *tail, double e,
                       double th, double track_dist, double v_min, double *v_ref,
                       double *kappa)
{
    const sr_actions_limits_t *lim = pb->lim;
    double L[N_SEG], c[N_SEG];
    segments(pb, tail, L, c);
    /* Feed-forward: the mean curvature over the window, the heading change of the path
     * over it, so the yaw rate ramps in before a junction. */
    const double window = window_length(lim, tail, c, pb->v0);
    double s = 0.0, turn = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double l = fmax(0.0, fmin(L[i], window - s));
        turn += tail->kappa[i] * l;
        s += L[i];
    }
    /* Feedback: the offset and heading error decay over about track_dist metres (a
     * critically damped second order in arc length). */
    const double d = fmax(track_dist, pb->v0 * lim->lookahead);
    *kappa = turn / window - e / (d * d) - 2.0 * sin(th) / d;
    double v = sr_actions_speed_cap(lim, *kappa);
    /* Brake in time for every later segment's cap, at the start of the window before it
     * (braking is over before the yaw rate ramps: the ball is never braked and turned hard
     * at once), and for the end of the lead. */
    s = L[0];
    for (int k = 1; k < N_SEG; ++k) {
        const double before = k < 3 && tail->kappa[k] != 0.0 ? window : 0.0;
        v = fmin(v, sqrt(c[k] * c[k] + 2.0 * lim->brake * fmax(0.0, s - before)));
        s += L[k];
    }
    const double v_end = lead_end_speed(lim, pb->v_goal);
    v = fmin(v, sqrt(v_end * v_end + 2.0 * lim->brake * s));
    *v_ref = fmax(v, v_min);
}
