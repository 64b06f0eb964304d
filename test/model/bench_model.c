/* bench_model: the time of one prediction, features included, against baselines measured
 * in the same run on the same rows:
 *   dot5      a plain 6-coefficient, 5-feature dot product (the leaf model alone)
 *   features  sr_features_compute alone, per model: the transform that model uses
 *   predict   sr_model_predict: registry lookup, features, clamp, tree walk, dot product
 *   path_time sr_actions_path_time, the controller's own estimate (not a model input: what
 *             it would cost as one, docs/refinement.md "What the models miss")
 * Rows are random parameterisations over the field (seeded); each figure is the best of 7
 * rounds of 2^20 calls (2^14 for the estimate). Goal (issue 3): predict <= 50 ns. Models: the shipped ones,
 * runtime/models (codegen/codegen.mk). */
#include <stdint.h>
#include <stdio.h>
#include <time.h>

#include "model_test.h"
#include "sr/actions.h"
#include "sr/model.h"
#include "sr_models.h"

#define ROWS 1024
#define CALLS (1L << 20)
#define ROUNDS 7

static double params[ROWS][8];
static double feats[ROWS][SR_FEATURES_MAX];
static volatile double sink;

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static double bench_dot5(const double *c)
{
    double best = 1e30;
    for (int r = 0; r < ROUNDS; ++r) {
        double acc = 0.0;
        const double t0 = now_ns();
        for (long i = 0; i < CALLS; ++i) {
            const double *x = feats[i & (ROWS - 1)];
            double y = c[0];
            for (int k = 0; k < 5; ++k)
                y += c[k + 1] * x[k];
            acc += y;
        }
        const double dt = (now_ns() - t0) / (double)CALLS;
        sink = acc;
        best = dt < best ? dt : best;
    }
    return best;
}

static double bench_features(int32_t kind)
{
    double best = 1e30;
    for (int r = 0; r < ROUNDS; ++r) {
        double acc = 0.0;
        double x[SR_FEATURES_MAX];
        const double t0 = now_ns();
        for (long i = 0; i < CALLS; ++i) {
            if (sr_features_compute(kind, params[i & (ROWS - 1)], 8, x) != SR_OK)
                return -1.0;
            acc += x[0] + x[2];
        }
        const double dt = (now_ns() - t0) / (double)CALLS;
        sink = acc;
        best = dt < best ? dt : best;
    }
    return best;
}

static double bench_predict(const sr_model_registry_t *reg, int32_t type)
{
    double best = 1e30;
    for (int r = 0; r < ROUNDS; ++r) {
        double acc = 0.0;
        sr_model_result_t res;
        const double t0 = now_ns();
        for (long i = 0; i < CALLS; ++i) {
            if (sr_model_predict(reg, type, params[i & (ROWS - 1)], 8, &res) != SR_OK)
                return -1.0;
            acc += res.duration;
        }
        const double dt = (now_ns() - t0) / (double)CALLS;
        sink = acc;
        best = dt < best ? dt : best;
    }
    return best;
}

static double bench_path_time(int32_t type)
{
    const long calls = 1L << 14;
    double best = 1e30;
    for (int r = 0; r < ROUNDS; ++r) {
        double acc = 0.0, t;
        const double t0 = now_ns();
        for (long i = 0; i < calls; ++i) {
            if (sr_actions_path_time(NULL, type, params[i & (ROWS - 1)], &t) != SR_OK)
                return -1.0;
            acc += t;
        }
        const double dt = (now_ns() - t0) / (double)calls;
        sink = acc;
        best = dt < best ? dt : best;
    }
    return best;
}

int main(void)
{
    sr_model_registry_t reg;
    if (SR_MODELS_ROLLER_COUNT < 1 ||
        sr_model_registry_init(&reg, sr_models_roller, SR_MODELS_ROLLER_COUNT) != SR_OK) {
        fprintf(stderr, "bench_model: the shipped models do not validate\n");
        return 1;
    }
    uint64_t rng = MODEL_TEST_SEED;
    for (int i = 0; i < ROWS; ++i) {
        const double lo[8] = {-9.0, -6.0, -3.14, 0.0, -9.0, -6.0, -3.14, 0.0};
        const double hi[8] = {9.0, 6.0, 3.14, 1.5, 9.0, 6.0, 3.14, 0.5};
        for (int k = 0; k < 8; ++k)
            params[i][k] = model_test_uniform(&rng, lo[k], hi[k]);
        if (sr_features_compute(sr_models_roller[0]->transform, params[i], 8, feats[i]) != SR_OK)
            return 1;
    }
    const double dot = bench_dot5(sr_models_roller[0]->coef);
    printf("bench_model: %d rows, best of %d rounds of %ld calls, ns per call\n", ROWS, ROUNDS,
           CALLS);
    printf("  %-34s %8.1f ns\n", "baseline: 5-term dot product", dot);
    const double p2p = bench_features(SR_FEATURES_POSE_TO_POSE);
    if (p2p < 0.0)
        return 1;
    printf("  %-34s %8.1f ns  (%.1fx the dot product)\n", "features pose_to_pose (reference)",
           p2p, p2p / dot);
    int ok = 1;
    for (int i = 0; i < SR_MODELS_ROLLER_COUNT; ++i) {
        const sr_model_t *m = sr_models_roller[i];
        char label[64];
        const double feat = bench_features(m->transform);
        const double t = bench_predict(&reg, m->action_type);
        if (feat < 0.0 || t < 0.0)
            return 1;
        snprintf(label, sizeof label, "features %s", sr_features_name(m->transform));
        printf("  %-34s %8.1f ns  (%.1fx the dot product)\n", label, feat, feat / dot);
        snprintf(label, sizeof label, "predict %s", m->action_name);
        printf("  %-34s %8.1f ns  (%.1fx the dot product, %.2fx its features; %d leaves)\n",
               label, t, t / dot, t / feat, m->n_leaves);
        ok = ok && t <= 50.0;
        if (sr_actions_type_soccer(m->action_type)) {
            const double e = bench_path_time(m->action_type);
            if (e < 0.0)
                return 1;
            snprintf(label, sizeof label, "path_time %s", m->action_name);
            printf("  %-34s %8.1f ns  (%.1fx its prediction)\n", label, e, e / t);
        }
    }
    printf("  goal <= 50 ns per prediction: %s\n", ok ? "met" : "NOT met");
    return 0;
}
