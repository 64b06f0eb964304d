/* sr_model_roller_dribble_ball.h: the action model of dribbleBall (action type 3) on the roller robot, a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: roller_dribbleBall.lcmlog
 *   750 rows, sha256 51524a7228268618cc360f6f8745b6c05a17e1e7eddddb5573e5fba30ff7d4ed
 * options: sha256 89d6ce9db3ef3293ef78e18561c35e0d0ecd36b47f13c56217c3d74e420aa48c
 *   {"action":"dribbleBall","action_type":3,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":true,"smoothing":0.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.09137629235339355,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["lead_pose_50cm","lead_pose_30cm","pose_to_pose"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"lead_pose_50cm"}
 * test MAE 0.0916 s on 250 held-out rows (fit on the other 500); these tables are fit on all 750.
 * tree: 21 leaves, 41 nodes; features (lead_pose_50cm): dist, a_goal, a_at_goal, vtra, vtrag */

#ifndef SR_MODEL_ROLLER_DRIBBLE_BALL_H
#define SR_MODEL_ROLLER_DRIBBLE_BALL_H

#include "sr/model.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_roller_dribble_ball.h was generated for model ABI 2)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SR_MODEL_ROLLER_DRIBBLE_BALL_ACTION_TYPE 3
#define SR_MODEL_ROLLER_DRIBBLE_BALL_N_FEATURES 5
#define SR_MODEL_ROLLER_DRIBBLE_BALL_N_NODES 41
#define SR_MODEL_ROLLER_DRIBBLE_BALL_N_LEAVES 21

extern const sr_model_t sr_model_roller_dribble_ball;

#ifdef __cplusplus
}
#endif
#endif /* SR_MODEL_ROLLER_DRIBBLE_BALL_H */
