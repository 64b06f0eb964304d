/* sr_models.h: every generated action model, for sr_model_registry_init.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * approachBall (type 2) on roller: data sha256 010a2ac7aba7d0c8761018ed3e5dffdf71d4a1495655553b1bddbaaa1af94626
 * dribbleBall (type 3) on roller: data sha256 51524a7228268618cc360f6f8745b6c05a17e1e7eddddb5573e5fba30ff7d4ed
 * reach (type 4): data sha256 480909784400d1e2bca7014ceaef8fb07db58d851fd5c6d74a114da95b228b4e */

#ifndef SR_MODELS_H
#define SR_MODELS_H

#include "sr/model.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_models.h was generated for model ABI 2)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SR_MODELS_COUNT 3
#define SR_MODELS_ROLLER_COUNT 3
#define SR_MODELS_GUIDE_COUNT 1

/* Every model, in the order of their action type, then a NULL. */
extern const sr_model_t *const sr_models_all[SR_MODELS_COUNT + 1];
/* The roller robot's models and those of no robot, then a NULL. */
extern const sr_model_t *const sr_models_roller[SR_MODELS_ROLLER_COUNT + 1];
/* The guide robot's models and those of no robot, then a NULL. */
extern const sr_model_t *const sr_models_guide[SR_MODELS_GUIDE_COUNT + 1];

#ifdef __cplusplus
}
#endif
#endif /* SR_MODELS_H */
