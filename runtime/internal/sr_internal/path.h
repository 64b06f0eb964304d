/* sr_internal/path.h (the actions module, and test_actions): the shortest-forward-path planner (Dubins words with a
 * few turning radii, a speed profile to rank them by time, a collision check against the
 * ball) and the command that follows the chosen path. Re-run every control period from the
 * measured pose; every loop has a compile-time bound. */
#ifndef SR_ACTIONS_PATH_H
#define SR_ACTIONS_PATH_H

#include <stdbool.h>

#include "sr_internal/control.h"

enum { SR_PATH_LSL = 0, SR_PATH_RSR, SR_PATH_LSR, SR_PATH_RSL, SR_PATH_RLR, SR_PATH_LRL };

/* One candidate: a Dubins word of radius r from the start to the target pose. */
typedef struct {
    sr_actions_pose_t start; /* where the path begins */
    double lead_used;  /* of the lead after the path, the part already behind (tails) [m] */
    int word;          /* SR_PLAN_*, -1: none */
    int radius;        /* index into the radii r_min .. r_max */
    double r;          /* turning radius [m] */
    double len[3];     /* segment lengths [m] */
    double kappa[3];   /* segment curvatures [1/m] (+ left, 0 straight, - right) */
    double length;     /* sum of len [m] */
    double time;       /* estimated time to the goal, lead included [s] */
    double min_gap;    /* least body-ball gap along the path [m] (ball problems only) */
} sr_path_t;

typedef struct {
    const sr_actions_limits_t *lim;
    sr_actions_pose_t start;  /* robot centre now */
    sr_actions_pose_t target; /* the pre-pose: robot centre lim->lead behind the goal */
    double v0;                /* speed now (the previous command) */
    double v_goal;            /* at the goal, lim->lead after the target */
    bool ball;                /* approachBall: the ball is an obstacle */
    double ball_x, ball_y, margin;
} sr_path_problem_t;

/* The frame of the Dubins closed forms between two poses, shared by every word and radius:
 * the distance, and the start and goal headings relative to the line between them (a, b,
 * in [0, 2 pi)) with their sines and cosines. */
typedef struct {
    double dist, a, b, sa, sb, ca, cb, cab;
} sr_path_frame_t;

void sr_path_frame(sr_actions_pose_t a, sr_actions_pose_t b, sr_path_frame_t *f);

/* Radius i of n, geometric from lim->r_min to lim->r_max. */
double sr_path_radius(const sr_actions_limits_t *lim, int i);

/* The Dubins path of word w and radius r from a to b: false if the word does not exist. */
bool sr_path_dubins(int word, double r, sr_actions_pose_t a, sr_actions_pose_t b,
                    sr_path_t *out);

/* The same from a's frame to b (sr_path_frame), the same bits. */
bool sr_path_dubins_in(const sr_path_frame_t *f, int word, double r, sr_actions_pose_t a,
                       sr_path_t *out);

/* The pose s metres along the path from start (s clamped to the path). */
sr_actions_pose_t sr_path_pose_at(const sr_path_t *path, sr_actions_pose_t start, double s);

/* Chooses the fastest path from pb->start (clear of the ball for a ball problem; if none is
 * clear, the one with the widest gap). False if no word exists. */
bool sr_path_choose(const sr_path_problem_t *pb, sr_path_t *out);

/* Estimated time from the start of `path` (speed pb->v0 there) to the goal. */
double sr_path_time(const sr_path_problem_t *pb, const sr_path_t *path);

/* The part of `path` from s on (s beyond its end eats into the lead). */
void sr_path_tail(const sr_path_t *path, double s, sr_path_t *out);

/* Projects p on the path (extended straight beyond its end) near s_prev, within
 * [s_prev - back, s_prev + ahead]: *s the arc length there, *e the lateral offset of p
 * (left of the path positive), *th the heading error (p's heading minus the path's). */
void sr_path_project(const sr_path_t *path, sr_actions_pose_t p, double s_prev,
                     double back, double ahead, double *s, double *e, double *th);

/* The reference speed and curvature that follow `tail` (a path beginning at the robot's
 * projection, the robot e and th off it): the curvature averaged over the look-ahead window
 * plus feedback on e and th over the distance track_dist, the speed capped by that
 * curvature and by braking for every later arc and for the goal speed at the end of the
 * lead. */
void sr_path_reference(const sr_path_problem_t *pb, const sr_path_t *tail, double e,
                       double th, double track_dist, double v_min, double *v_ref,
                       double *kappa);

#endif /* SR_ACTIONS_PATH_H */
