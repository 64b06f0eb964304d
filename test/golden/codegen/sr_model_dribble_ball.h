/* sr_model_dribble_ball.h: the action model of dribbleBall (action type 3), a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: golden rows of test/python/test_codegen.py
 *   120 rows, sha256 c112d21617180131e7c8fbdd8cb308807502576bb98c493a4bc85d1d0feb7fc1
 * options: sha256 124b97c839e78880fd7e60b31485c06a81af2f15f5f3833353e9083b4815deb0
 *   {"action":"dribbleBall","action_type":3,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":10,"n_thresholds":64,"prune":true,"smoothing":15.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.3815089835711656,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["lead_pose_50cm","lead_pose_30cm","pose_to_pose"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"pose_to_pose"}
 * test MAE 0.3207 s on 40 held-out rows (fit on the other 80); these tables are fit on all 120.
 * tree: 6 leaves, 11 nodes; features (pose_to_pose): dist, a_goal, a_at_goal, vtra, vtrag */

#ifndef SR_MODEL_DRIBBLE_BALL_H
#define SR_MODEL_DRIBBLE_BALL_H

#include "sr/model.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_dribble_ball.h was generated for model ABI 2)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SR_MODEL_DRIBBLE_BALL_ACTION_TYPE 3
#define SR_MODEL_DRIBBLE_BALL_N_FEATURES 5
#define SR_MODEL_DRIBBLE_BALL_N_NODES 11
#define SR_MODEL_DRIBBLE_BALL_N_LEAVES 6

extern const sr_model_t sr_model_dribble_ball;

#ifdef __cplusplus
}
#endif
#endif /* SR_MODEL_DRIBBLE_BALL_H */
