/* sr_model_roller_approach_ball.h: the action model of approachBall (action type 2) on the roller robot, a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: roller_approachBall.lcmlog
 *   747 rows, sha256 010a2ac7aba7d0c8761018ed3e5dffdf71d4a1495655553b1bddbaaa1af94626
 * options: sha256 b232916e24e54d7ac15965986ee9e46d20b677c325c7ba371f48573fd2d37d80
 *   {"action":"approachBall","action_type":2,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":false,"smoothing":5.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.11224527042781193,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["lead_pose_50cm","lead_pose_30cm","pose_to_pose"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"lead_pose_50cm"}
 * test MAE 0.0891 s on 249 held-out rows (fit on the other 498); these tables are fit on all 747.
 * tree: 29 leaves, 57 nodes; features (lead_pose_50cm): dist, a_goal, a_at_goal, vtra, vtrag */

#ifndef SR_MODEL_ROLLER_APPROACH_BALL_H
#define SR_MODEL_ROLLER_APPROACH_BALL_H

#include "sr/model.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_roller_approach_ball.h was generated for model ABI 2)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SR_MODEL_ROLLER_APPROACH_BALL_ACTION_TYPE 2
#define SR_MODEL_ROLLER_APPROACH_BALL_N_FEATURES 5
#define SR_MODEL_ROLLER_APPROACH_BALL_N_NODES 57
#define SR_MODEL_ROLLER_APPROACH_BALL_N_LEAVES 29

extern const sr_model_t sr_model_roller_approach_ball;

#ifdef __cplusplus
}
#endif
#endif /* SR_MODEL_ROLLER_APPROACH_BALL_H */
