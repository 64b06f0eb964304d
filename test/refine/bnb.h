/* bnb.h: a certified lower bound of a refinement problem's cost over a box of its
 * variables, and a best-first branch and bound on it: the exact optimum of the benchmark's
 * soccer chain (issue 4: "against the exact optimum where it can be computed"). Host-side,
 * for the benchmark and its tests only; it allocates nothing (the caller's arrays).
 *
 * Bound of one term over a box:
 *   1. The action's parameters as intervals (fixed ones are points).
 *   2. The lead-pose features as intervals, by interval arithmetic on the transform of
 *      sr/features.h: the lead pose q = (xg, yg) - L (cos phig, sin phig), the offset
 *      (dx, dy) = q - (x, y), dist = |(dx, dy)|, theta = atan2(dy, dx) (over a box that
 *      does not hold the origin the extreme angles are at its corners; one that does gives
 *      every angle), the two angles wrapped (an interval across the cut in two pieces),
 *      a_goal's pieces split at 0, each mirrored as the transform mirrors it, and point
 *      boxes for the mirror's special cases: a union of feature boxes, tight as the
 *      parameter box shrinks (one wide box along the cut or the mirror line would keep
 *      the bound loose there at any size). Each feature interval is then widened by
 *      BNB_WIDEN (relative and absolute), which covers the transform's table trigonometry
 *      (a few ulp) and the rounding of this arithmetic.
 *   3. Clamped into the training domain as the evaluator clamps (monotone, so the ends).
 *   4. The tree walked with each box: a split the box straddles visits both children with
 *      the box cut at the threshold; at a leaf the linear model's least value over the box
 *      (each coefficient times the end that makes it smallest); the least over the leaves
 *      reached and the boxes, and at least 0 (the evaluator's floor).
 * The cost's bound is the sum of the terms' bounds. Only lead-pose and pose-to-pose
 * transforms are bounded; any other kind gives -inf (no bound), so a problem with such a
 * term is never "proven".
 *
 * Branch and bound: boxes ordered by their bound (a binary heap); the one of least bound
 * is split in half along the variable widest relative to its range; each half's centre is
 * evaluated (sr_refine_cost) as a candidate. It stops when the least bound of the open
 * boxes is within `tol` (relative) of the best cost found: that cost is then optimal
 * within tol. A run that exhausts its box capacity or its split count returns the interval
 * [least bound, best cost] that holds the optimum, proven = false. */
#ifndef BNB_H
#define BNB_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "sr/features.h"
#include "sr/model.h"
#include "sr/refine.h"
/* The transform's own lead of each pose kind (private to the runtime). */
#include "sr_internal/transform.h"

#define BNB_PI 0x1.921fb54442d18p+1
#define BNB_TWO_PI 0x1.921fb54442d18p+2
#define BNB_WIDEN 1e-12
#define BNB_MAX_VARS 4 /* branch and bound in few dimensions only (the soccer chain has 2) */

typedef struct {
    double lo, hi;
} bnb_iv_t;

static inline bnb_iv_t bnb_iv(double lo, double hi) { return (bnb_iv_t){lo, hi}; }
static inline bnb_iv_t bnb_add(bnb_iv_t a, bnb_iv_t b) { return bnb_iv(a.lo + b.lo, a.hi + b.hi); }
static inline bnb_iv_t bnb_sub(bnb_iv_t a, bnb_iv_t b) { return bnb_iv(a.lo - b.hi, a.hi - b.lo); }
static inline bnb_iv_t bnb_neg(bnb_iv_t a) { return bnb_iv(-a.hi, -a.lo); }
static inline bnb_iv_t bnb_scale(double k, bnb_iv_t a)
{
    return k >= 0.0 ? bnb_iv(k * a.lo, k * a.hi) : bnb_iv(k * a.hi, k * a.lo);
}
static inline bnb_iv_t bnb_hull(bnb_iv_t a, bnb_iv_t b)
{
    return bnb_iv(fmin(a.lo, b.lo), fmax(a.hi, b.hi));
}
static inline bnb_iv_t bnb_sqr(bnb_iv_t a)
{
    const double l = a.lo * a.lo, h = a.hi * a.hi;
    if (a.lo <= 0.0 && a.hi >= 0.0)
        return bnb_iv(0.0, fmax(l, h));
    return bnb_iv(fmin(l, h), fmax(l, h));
}
static inline bnb_iv_t bnb_widen(bnb_iv_t a)
{
    return bnb_iv(a.lo - BNB_WIDEN * (1.0 + fabs(a.lo)), a.hi + BNB_WIDEN * (1.0 + fabs(a.hi)));
}

/* cos over [lo, hi]: the ends, and +-1 where a multiple of pi lies inside. */
static inline bnb_iv_t bnb_cos(bnb_iv_t a)
{
    if (a.hi - a.lo >= BNB_TWO_PI)
        return bnb_iv(-1.0, 1.0);
    double lo = fmin(cos(a.lo), cos(a.hi)), hi = fmax(cos(a.lo), cos(a.hi));
    const double k_max = ceil(a.lo / BNB_TWO_PI), k_min = ceil((a.lo - BNB_PI) / BNB_TWO_PI);
    if (k_max * BNB_TWO_PI <= a.hi)
        hi = 1.0;
    if (k_min * BNB_TWO_PI + BNB_PI <= a.hi)
        lo = -1.0;
    return bnb_iv(lo, hi);
}
static inline bnb_iv_t bnb_sin(bnb_iv_t a)
{
    return bnb_cos(bnb_iv(a.lo - 0.5 * BNB_PI, a.hi - 0.5 * BNB_PI));
}

/* The wrap to (-pi, pi] of every value of an interval: one piece, or two when it crosses
 * the cut (the pieces may include -pi, harmlessly). Returns the number of pieces. */
static inline int bnb_wrap(bnb_iv_t a, bnb_iv_t out[2])
{
    if (a.hi - a.lo >= BNB_TWO_PI) {
        out[0] = bnb_iv(-BNB_PI, BNB_PI);
        return 1;
    }
    const double k = round(0.5 * (a.lo + a.hi) / BNB_TWO_PI);
    const bnb_iv_t s = bnb_iv(a.lo - k * BNB_TWO_PI, a.hi - k * BNB_TWO_PI);
    if (s.hi > BNB_PI) {
        out[0] = bnb_iv(s.lo, BNB_PI);
        out[1] = bnb_iv(-BNB_PI, s.hi - BNB_TWO_PI);
        return 2;
    }
    if (s.lo <= -BNB_PI) {
        out[0] = bnb_iv(s.lo + BNB_TWO_PI, BNB_PI);
        out[1] = bnb_iv(-BNB_PI, s.hi);
        return 2;
    }
    out[0] = s;
    return 1;
}

static inline bnb_iv_t bnb_abs(bnb_iv_t a)
{
    if (a.lo >= 0.0)
        return a;
    if (a.hi <= 0.0)
        return bnb_neg(a);
    return bnb_iv(0.0, fmax(-a.lo, a.hi));
}

/* theta = atan2(dy, dx) over a box; with the origin inside, every angle. */
static inline bnb_iv_t bnb_atan2(bnb_iv_t dy, bnb_iv_t dx)
{
    if (dx.lo <= 0.0 && dx.hi >= 0.0 && dy.lo <= 0.0 && dy.hi >= 0.0)
        return bnb_iv(-BNB_PI, BNB_PI);
    const double c = atan2(0.5 * (dy.lo + dy.hi), 0.5 * (dx.lo + dx.hi));
    const double ys[2] = {dy.lo, dy.hi}, xs[2] = {dx.lo, dx.hi};
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            double d = atan2(ys[i], xs[j]) - c;
            d -= BNB_TWO_PI * round(d / BNB_TWO_PI);
            lo = fmin(lo, c + d);
            hi = fmax(hi, c + d);
        }
    return bnb_iv(lo, hi);
}

#define BNB_MAX_FBOXES 32

/* The features of a lead-pose (or pose-to-pose) kind over parameter intervals p[8], as a
 * union of boxes f[n][SR_FEATURES_P2P_N] whose union holds every feature vector of the
 * parameter box: the wrap's pieces, a_goal's pieces split at 0 so each mirrors one way, and
 * point boxes for the mirror's special cases (a_goal 0 or pi with a_at_goal negative,
 * a_at_goal pi when mirrored). Returns n, or 0 for a kind it cannot bound. */
static inline int bnb_features(int32_t kind, const bnb_iv_t p[8],
                               bnb_iv_t f[BNB_MAX_FBOXES][SR_FEATURES_P2P_N])
{
    const double lead = sr_tf_lead_of(kind);
    if (lead < 0.0 || sr_features_count(kind) != SR_FEATURES_P2P_N) /* not the planned kinds */
        return 0;
    const bnb_iv_t qx = bnb_sub(p[4], bnb_scale(lead, bnb_cos(p[6])));
    const bnb_iv_t qy = bnb_sub(p[5], bnb_scale(lead, bnb_sin(p[6])));
    const bnb_iv_t dx = bnb_sub(qx, p[0]), dy = bnb_sub(qy, p[1]);
    const bnb_iv_t d2 = bnb_add(bnb_sqr(dx), bnb_sqr(dy));
    const bnb_iv_t dist = bnb_iv(sqrt(d2.lo), sqrt(d2.hi));
    bnb_iv_t theta = bnb_atan2(dy, dx);
    if (dist.lo <= 0.0) /* at zero distance the transform takes the heading */
        theta = bnb_hull(theta, p[2]);
    bnb_iv_t aw[2], bw[2], as[4];
    const int na = bnb_wrap(bnb_sub(theta, p[2]), aw);
    const int nb = bnb_wrap(bnb_sub(p[6], theta), bw);
    int ns = 0;
    for (int i = 0; i < na; ++i) {
        if (aw[i].lo < 0.0 && aw[i].hi > 0.0) {
            as[ns++] = bnb_iv(aw[i].lo, 0.0);
            as[ns++] = bnb_iv(0.0, aw[i].hi);
        } else {
            as[ns++] = aw[i];
        }
    }
    int n = 0;
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < nb; ++j) {
            const bnb_iv_t a = as[i], b = bw[j];
            if (a.lo >= 0.0) {
                f[n][SR_FEATURES_P2P_A_GOAL] = a; /* no mirror */
                f[n++][SR_FEATURES_P2P_A_AT_GOAL] = b;
            } else {
                f[n][SR_FEATURES_P2P_A_GOAL] = bnb_neg(a); /* mirrored */
                f[n++][SR_FEATURES_P2P_A_AT_GOAL] = bnb_neg(b);
                if (b.hi >= BNB_PI) { /* a_at_goal = pi is not negated */
                    f[n][SR_FEATURES_P2P_A_GOAL] = bnb_neg(a);
                    f[n++][SR_FEATURES_P2P_A_AT_GOAL] = bnb_iv(BNB_PI, BNB_PI);
                }
            }
            /* a_goal exactly 0 or pi (or -pi, which is pi): a_at_goal < 0 is negated. */
            const double ends[2] = {0.0, BNB_PI};
            for (int e = 0; e < 2; ++e) {
                const bool on = (a.lo <= ends[e] && a.hi >= ends[e])
                                || (e == 1 && a.lo <= -BNB_PI);
                if (on) {
                    f[n][SR_FEATURES_P2P_A_GOAL] = bnb_iv(ends[e], ends[e]);
                    f[n++][SR_FEATURES_P2P_A_AT_GOAL] = bnb_abs(b);
                }
            }
        }
    for (int k = 0; k < n; ++k) {
        f[k][SR_FEATURES_P2P_DIST] = bnb_widen(dist);
        f[k][SR_FEATURES_P2P_A_GOAL] = bnb_widen(f[k][SR_FEATURES_P2P_A_GOAL]);
        f[k][SR_FEATURES_P2P_A_AT_GOAL] = bnb_widen(f[k][SR_FEATURES_P2P_A_AT_GOAL]);
        f[k][SR_FEATURES_P2P_VTRA] = bnb_widen(p[3]);
        f[k][SR_FEATURES_P2P_VTRAG] = bnb_widen(p[7]);
    }
    return n;
}

/* The least leaf value the tree reaches from node i over the feature box f. */
static inline double bnb_tree_min(const sr_model_t *m, int32_t i, bnb_iv_t f[SR_FEATURES_MAX])
{
    const sr_model_node_t *n = &m->nodes[i];
    if (n->feature == SR_MODEL_LEAF) {
        const double *c = m->coef + (int64_t)n->leaf * (m->n_features + 1);
        double y = c[0];
        for (int32_t k = 0; k < m->n_features; ++k)
            y += fmin(c[k + 1] * f[k].lo, c[k + 1] * f[k].hi);
        return y;
    }
    const int32_t k = n->feature;
    const double t = n->threshold;
    if (f[k].hi <= t)
        return bnb_tree_min(m, n->left, f);
    if (f[k].lo > t)
        return bnb_tree_min(m, n->right, f);
    const bnb_iv_t keep = f[k];
    f[k].hi = t;
    const double l = bnb_tree_min(m, n->left, f);
    f[k] = bnb_iv(t, keep.hi);
    const double r = bnb_tree_min(m, n->right, f);
    f[k] = keep;
    return fmin(l, r);
}

/* A lower bound of the problem's cost over the box [lo, hi] of its variables (-inf when a
 * term's transform cannot be bounded). */
static inline double bnb_bound(const sr_refine_problem_t *p, const double *lo, const double *hi)
{
    double total = 0.0;
    for (int32_t t = 0; t < p->n_terms; ++t) {
        const sr_refine_term_t *term = &p->terms[t];
        const sr_model_t *m = term->model;
        if (term->n_params != 8 || m->n_features != SR_FEATURES_P2P_N)
            return -INFINITY;
        bnb_iv_t pi[8], f[BNB_MAX_FBOXES][SR_FEATURES_P2P_N];
        for (int i = 0; i < 8; ++i) {
            const int v = term->var[i];
            pi[i] = v == SR_REFINE_NO_VAR ? bnb_iv(term->params[i], term->params[i])
                                          : bnb_iv(lo[v], hi[v]);
        }
        const int nf = bnb_features(m->transform, pi, f);
        if (nf == 0)
            return -INFINITY;
        double least = INFINITY;
        for (int j = 0; j < nf; ++j) {
            bnb_iv_t box[SR_FEATURES_MAX];
            for (int32_t k = 0; k < m->n_features; ++k) /* the evaluator's clamp, both ends */
                box[k] = bnb_iv(fmin(fmax(f[j][k].lo, m->x_min[k]), m->x_max[k]),
                                fmin(fmax(f[j][k].hi, m->x_min[k]), m->x_max[k]));
            least = fmin(least, bnb_tree_min(m, 0, box));
        }
        total += fmax(0.0, least);
    }
    return total;
}

typedef struct {
    double lb;
    double lo[BNB_MAX_VARS], hi[BNB_MAX_VARS];
} bnb_box_t;

typedef struct {
    double best;             /* the least cost found (at x_best) */
    double x_best[SR_REFINE_MAX_VARS];
    double lower;            /* a lower bound of the optimum */
    bool proven;             /* lower >= best - tol * |best| */
    long splits, max_open;
} bnb_result_t;

static inline void bnb_heap_push(bnb_box_t *h, long *n, const bnb_box_t *b)
{
    long i = (*n)++;
    h[i] = *b;
    while (i > 0 && h[(i - 1) / 2].lb > h[i].lb) {
        const bnb_box_t t = h[i];
        h[i] = h[(i - 1) / 2];
        h[(i - 1) / 2] = t;
        i = (i - 1) / 2;
    }
}

static inline void bnb_heap_pop(bnb_box_t *h, long *n, bnb_box_t *out)
{
    *out = h[0];
    h[0] = h[--*n];
    long i = 0;
    for (;;) {
        const long l = 2 * i + 1, r = l + 1;
        long s = i;
        if (l < *n && h[l].lb < h[s].lb)
            s = l;
        if (r < *n && h[r].lb < h[s].lb)
            s = r;
        if (s == i)
            break;
        const bnb_box_t t = h[i];
        h[i] = h[s];
        h[s] = t;
        i = s;
    }
}

/* Branch and bound over p's box (at most BNB_MAX_VARS variables, else nothing is proven);
 * heap: the caller's array of cap boxes. best0: a known cost (or +inf), x0 its point. */
static inline bnb_result_t bnb_solve(const sr_refine_problem_t *p, double tol, long max_splits,
                                     bnb_box_t *heap, long cap, double best0, const double *x0)
{
    bnb_result_t r = {.best = best0, .lower = -INFINITY};
    const int32_t n = p->n_vars;
    for (int32_t v = 0; v < n; ++v)
        r.x_best[v] = x0[v];
    if (n > BNB_MAX_VARS || cap < 3)
        return r;
    long open = 0;
    bnb_box_t b;
    for (int32_t v = 0; v < n; ++v) {
        b.lo[v] = p->lo[v];
        b.hi[v] = p->hi[v];
    }
    b.lb = bnb_bound(p, b.lo, b.hi);
    bnb_heap_push(heap, &open, &b);
    while (open > 0) {
        if (heap[0].lb >= r.best - tol * fabs(r.best))
            break;
        if (r.splits >= max_splits || open + 2 > cap)
            break;
        bnb_heap_pop(heap, &open, &b);
        int32_t w = 0;
        double wide = -1.0;
        for (int32_t v = 0; v < n; ++v) {
            const double rel = p->hi[v] > p->lo[v] ? (b.hi[v] - b.lo[v]) / (p->hi[v] - p->lo[v])
                                                   : 0.0;
            if (rel > wide) {
                wide = rel;
                w = v;
            }
        }
        const double mid = 0.5 * (b.lo[w] + b.hi[w]);
        ++r.splits;
        for (int half = 0; half < 2; ++half) {
            bnb_box_t c = b;
            if (half == 0)
                c.hi[w] = mid;
            else
                c.lo[w] = mid;
            double x[SR_REFINE_MAX_VARS];
            for (int32_t v = 0; v < n; ++v)
                x[v] = 0.5 * (c.lo[v] + c.hi[v]);
            const double cost = sr_refine_cost(p, x);
            if (cost < r.best) {
                r.best = cost;
                for (int32_t v = 0; v < n; ++v)
                    r.x_best[v] = x[v];
            }
            c.lb = bnb_bound(p, c.lo, c.hi);
            if (c.lb < r.best - tol * fabs(r.best))
                bnb_heap_push(heap, &open, &c);
        }
        if (open > r.max_open)
            r.max_open = open;
    }
    /* Every box dropped had a bound within tol of a best at least the final one. */
    r.lower = open > 0 ? fmin(heap[0].lb, r.best) : r.best - tol * fabs(r.best);
    r.proven = r.lower >= r.best - tol * fabs(r.best); /* the loop's own test, same rounding */
    return r;
}

#endif /* BNB_H */
