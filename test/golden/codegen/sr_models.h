/* sr_models.h: every generated action model, for sr_model_registry_init.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * dribbleBall (type 3): data sha256 c112d21617180131e7c8fbdd8cb308807502576bb98c493a4bc85d1d0feb7fc1 */

#ifndef SR_MODELS_H
#define SR_MODELS_H

#include "sr/model.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_models.h was generated for model ABI 2)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SR_MODELS_COUNT 1

/* Every model, in the order of their action type, then a NULL. */
extern const sr_model_t *const sr_models_all[SR_MODELS_COUNT + 1];

#ifdef __cplusplus
}
#endif
#endif /* SR_MODELS_H */
