/* Problems of the refiner's tests and benchmark, from the shipped models (sr_models.h):
 *
 *   soccer chain    approachBall (robot -> ball) then dribbleBall (ball -> goal), as the
 *                   executor refines it: ids 1-4 the measured start, 11-12 the ball, 13 the
 *                   approach heading phig, free in [-pi, pi], 14 the arrival speed vtrag,
 *                   free in [0, 0.3]; the dribble starts at 11-14 and ends at 21-24, bound.
 *   waypoint chain  a start pose, k intermediate waypoints and a goal pose, one
 *                   approachBall or dribbleBall leg between consecutive ones; at each
 *                   intermediate waypoint the heading (in [-pi, pi]) and the speed (in
 *                   [0, 0.3], within the models' training domains of vtrag and vtra) are free,
 *                   and shared by the leg that ends there and the leg that starts there:
 *                   2 k variables, k + 1 terms. Built directly as an sr_refine_problem_t
 *                   (10 waypoints exceed a chain's SR_MAX_ACTIONS).
 * Scenarios are drawn over the 9 x 6 m field from a seeded splitmix64 stream. */
#ifndef REFINE_PROBLEMS_H
#define REFINE_PROBLEMS_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "sr/actions.h"
#include "sr/chain.h"
#include "sr/model.h"
#include "sr/refine.h"

#include "exec_test.h"  /* bound(), range(): test/unit */
#include "model_test.h" /* the seeded splitmix64 stream: test/model */

#define RP_PI 3.14159265358979323846
#define RP_FIELD_X 4.5 /* half length [m] */
#define RP_FIELD_Y 3.0 /* half width [m] */
#define RP_V_HI 0.3    /* hand-over speed range [m/s] */
#define RP_SEED 20070410u

typedef struct {
    double robot[4]; /* x, y, phi, v: the measured start of approachBall */
    double ball[2];
    double goal[3];  /* x, y, heading; the dribble ends at speed 0 */
} rp_soccer_t;

/* A random soccer scenario: robot-ball 0.5-7 m, ball-goal 1-6 m (the models' domains). */
static inline void rp_soccer_draw(uint64_t *rng, rp_soccer_t *s)
{
    for (int tries = 0; tries < 1000; ++tries) {
        s->robot[0] = model_test_uniform(rng, -RP_FIELD_X, RP_FIELD_X);
        s->robot[1] = model_test_uniform(rng, -RP_FIELD_Y, RP_FIELD_Y);
        s->robot[2] = model_test_uniform(rng, -RP_PI, RP_PI);
        s->robot[3] = model_test_uniform(rng, 0.0, 0.5);
        s->ball[0] = model_test_uniform(rng, -RP_FIELD_X, RP_FIELD_X);
        s->ball[1] = model_test_uniform(rng, -RP_FIELD_Y, RP_FIELD_Y);
        s->goal[0] = model_test_uniform(rng, -RP_FIELD_X, RP_FIELD_X);
        s->goal[1] = model_test_uniform(rng, -RP_FIELD_Y, RP_FIELD_Y);
        s->goal[2] = model_test_uniform(rng, -RP_PI, RP_PI);
        const double d1 = hypot(s->ball[0] - s->robot[0], s->ball[1] - s->robot[1]);
        const double d2 = hypot(s->goal[0] - s->ball[0], s->goal[1] - s->ball[1]);
        if (d1 >= 0.5 && d1 <= 7.0 && d2 >= 1.0 && d2 <= 6.0)
            return;
    }
}

/* The soccer chain of a scenario, validated and filled in `mode` (0 if all went well). */
static inline sr_status rp_soccer_chain(sr_chain_t *c, const rp_soccer_t *s, int32_t mode)
{
    sr_chain_reset(c);
    const sr_chain_action_t a = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, s->robot[0]), bound(2, s->robot[1]), bound(3, s->robot[2]),
                   bound(4, s->robot[3]), bound(11, s->ball[0]), bound(12, s->ball[1]),
                   range(13, -RP_PI, RP_PI), range(14, 0.0, RP_V_HI)}};
    const sr_chain_action_t d = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, s->ball[0]), bound(12, s->ball[1]),
                   range(13, -RP_PI, RP_PI), range(14, 0.0, RP_V_HI),
                   bound(21, s->goal[0]), bound(22, s->goal[1]), bound(23, s->goal[2]),
                   bound(24, 0.0)}};
    sr_status st = sr_chain_add(c, &a);
    if (st == SR_OK)
        st = sr_chain_add(c, &d);
    if (st == SR_OK)
        st = sr_chain_validate(c);
    if (st == SR_OK)
        st = sr_chain_fill(c, mode);
    return st;
}

#define RP_MAX_WAYPOINTS 14

/* A waypoint chain with k intermediate waypoints (1..RP_MAX_WAYPOINTS): the start pose,
 * then k + 1 legs of 1-3.5 m each within the field; the first leg is an approachBall, the
 * others approachBall or dribbleBall at random. x0 is the default fill: each heading
 * towards the next waypoint, each speed at the top of its range. */
static inline sr_status rp_waypoint_problem(uint64_t *rng, int32_t k,
                                            const sr_model_registry_t *reg,
                                            sr_refine_problem_t *p)
{
    if (k < 1 || k > RP_MAX_WAYPOINTS || k + 1 > SR_REFINE_MAX_TERMS ||
        2 * k > SR_REFINE_MAX_VARS)
        return SR_E_CAPACITY;
    const sr_model_t *approach = NULL, *dribble = NULL;
    sr_status st = sr_model_find(reg, SR_ACTIONS_APPROACH_BALL, &approach);
    if (st == SR_OK)
        st = sr_model_find(reg, SR_ACTIONS_DRIBBLE_BALL, &dribble);
    if (st != SR_OK)
        return st;
    double wx[RP_MAX_WAYPOINTS + 2], wy[RP_MAX_WAYPOINTS + 2];
    wx[0] = model_test_uniform(rng, -RP_FIELD_X, RP_FIELD_X);
    wy[0] = model_test_uniform(rng, -RP_FIELD_Y, RP_FIELD_Y);
    for (int32_t i = 1; i <= k + 1; ++i) {
        for (int tries = 0; tries < 1000; ++tries) {
            const double d = model_test_uniform(rng, 1.0, 3.5), a = model_test_uniform(rng, -RP_PI, RP_PI);
            wx[i] = wx[i - 1] + d * cos(a);
            wy[i] = wy[i - 1] + d * sin(a);
            if (fabs(wx[i]) <= RP_FIELD_X && fabs(wy[i]) <= RP_FIELD_Y)
                break;
        }
        wx[i] = fmax(-RP_FIELD_X, fmin(RP_FIELD_X, wx[i]));
        wy[i] = fmax(-RP_FIELD_Y, fmin(RP_FIELD_Y, wy[i]));
    }
    memset(p, 0, sizeof *p);
    p->n_vars = 2 * k;
    p->n_terms = k + 1;
    for (int32_t i = 1; i <= k; ++i) {
        const int32_t h = 2 * (i - 1), v = h + 1;
        p->lo[h] = -RP_PI;
        p->hi[h] = RP_PI;
        p->x0[h] = atan2(wy[i + 1] - wy[i], wx[i + 1] - wx[i]);
        p->lo[v] = 0.0;
        p->hi[v] = RP_V_HI;
        p->x0[v] = RP_V_HI;
    }
    const double phi0 = model_test_uniform(rng, -RP_PI, RP_PI), v0 = model_test_uniform(rng, 0.0, 0.5);
    const double phig = model_test_uniform(rng, -RP_PI, RP_PI);
    for (int32_t leg = 0; leg <= k; ++leg) {
        sr_refine_term_t *t = &p->terms[leg];
        t->model = leg == 0 || (model_test_next(rng) & 1u) ? approach : dribble;
        t->n_params = SR_ACTIONS_N_PARAMS;
        for (int32_t i = 0; i < SR_ACTIONS_N_PARAMS; ++i)
            t->var[i] = SR_REFINE_NO_VAR;
        t->params[SR_ACTIONS_P_X] = wx[leg];
        t->params[SR_ACTIONS_P_Y] = wy[leg];
        t->params[SR_ACTIONS_P_XG] = wx[leg + 1];
        t->params[SR_ACTIONS_P_YG] = wy[leg + 1];
        if (leg == 0) {
            t->params[SR_ACTIONS_P_PHI] = phi0;
            t->params[SR_ACTIONS_P_VTRA] = v0;
        } else {
            t->var[SR_ACTIONS_P_PHI] = (int8_t)(2 * (leg - 1));
            t->var[SR_ACTIONS_P_VTRA] = (int8_t)(2 * (leg - 1) + 1);
            t->params[SR_ACTIONS_P_PHI] = p->x0[2 * (leg - 1)];
            t->params[SR_ACTIONS_P_VTRA] = p->x0[2 * (leg - 1) + 1];
        }
        if (leg == k) {
            t->params[SR_ACTIONS_P_PHIG] = phig;
            t->params[SR_ACTIONS_P_VTRAG] = 0.0;
        } else {
            t->var[SR_ACTIONS_P_PHIG] = (int8_t)(2 * leg);
            t->var[SR_ACTIONS_P_VTRAG] = (int8_t)(2 * leg + 1);
            t->params[SR_ACTIONS_P_PHIG] = p->x0[2 * leg];
            t->params[SR_ACTIONS_P_VTRAG] = p->x0[2 * leg + 1];
        }
    }
    return sr_refine_problem_validate(p);
}

#endif /* REFINE_PROBLEMS_H */
