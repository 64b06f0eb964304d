/* sr_model_reach.h: the action model of reach (action type 4), a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: arm_reach.lcmlog
 *   1101 rows, sha256 480909784400d1e2bca7014ceaef8fb07db58d851fd5c6d74a114da95b228b4e
 * options: sha256 f0d846aa561ca30ce7bfe6147ee85a36b2e99461eb8828366430414e63154d21
 *   {"action":"reach","action_type":4,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":true,"smoothing":5.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.01380130543062354,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["reach"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"reach"}
 * test MAE 0.0152 s on 367 held-out rows (fit on the other 734); these tables are fit on all 1101.
 * tree: 25 leaves, 49 nodes; features (reach): d_pan, d_tilt, u0_pan, u0_tilt, u1_pan, u1_tilt, d_max */

#ifndef SR_MODEL_REACH_H
#define SR_MODEL_REACH_H

#include "sr/model.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_reach.h was generated for model ABI 2)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SR_MODEL_REACH_ACTION_TYPE 4
#define SR_MODEL_REACH_N_FEATURES 7
#define SR_MODEL_REACH_N_NODES 49
#define SR_MODEL_REACH_N_LEAVES 25

extern const sr_model_t sr_model_reach;

#ifdef __cplusplus
}
#endif
#endif /* SR_MODEL_REACH_H */
