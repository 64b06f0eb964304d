/* sr_models.c: every generated action model, for sr_model_registry_init.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * dribbleBall (type 3): data sha256 c112d21617180131e7c8fbdd8cb308807502576bb98c493a4bc85d1d0feb7fc1 */

#include "sr_models.h"
#include "sr_model_dribble_ball.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_models.c was generated for model ABI 2)"
#endif

const sr_model_t *const sr_models_all[SR_MODELS_COUNT + 1] = {
    &sr_model_dribble_ball,
    0,
};
