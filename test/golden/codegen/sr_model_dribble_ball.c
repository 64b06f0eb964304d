/* sr_model_dribble_ball.c: the action model of dribbleBall (action type 3), a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: golden rows of test/python/test_codegen.py
 *   120 rows, sha256 c112d21617180131e7c8fbdd8cb308807502576bb98c493a4bc85d1d0feb7fc1
 * options: sha256 124b97c839e78880fd7e60b31485c06a81af2f15f5f3833353e9083b4815deb0
 *   {"action":"dribbleBall","action_type":3,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":10,"n_thresholds":64,"prune":true,"smoothing":15.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.3815089835711656,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["lead_pose_50cm","lead_pose_30cm","pose_to_pose"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"pose_to_pose"}
 * test MAE 0.3207 s on 40 held-out rows (fit on the other 80); these tables are fit on all 120.
 * tree: 6 leaves, 11 nodes; features (pose_to_pose): dist, a_goal, a_at_goal, vtra, vtrag */

#include "sr_model_dribble_ball.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_dribble_ball.c was generated for model ABI 2)"
#endif

/* { feature, left, right, leaf, threshold }: left when x[feature] <= threshold */
static const sr_model_node_t nodes[SR_MODEL_DRIBBLE_BALL_N_NODES] = {
    { 4, 1, 8, -1, 0x1.04e4529027cacp-2 }, /* 0: vtrag <= 0.2547772312627312, 120 rows */
    { 0, 2, 3, -1, 0x1.03cf1fe97a704p+1 }, /* 1: dist <= 2.0297584428816453, 66 rows */
    { -1, -1, -1, 0, 0x0p+0 }, /* 2: leaf 0, 11 rows */
    { 0, 4, 5, -1, 0x1.a1fa8713621c0p+1 }, /* 3: dist <= 3.2654579968113637, 55 rows */
    { -1, -1, -1, 1, 0x0p+0 }, /* 4: leaf 1, 20 rows */
    { 0, 6, 7, -1, 0x1.2533a31b91ce6p+2 }, /* 5: dist <= 4.581276680873293, 35 rows */
    { -1, -1, -1, 2, 0x0p+0 }, /* 6: leaf 2, 16 rows */
    { -1, -1, -1, 3, 0x0p+0 }, /* 7: leaf 3, 19 rows */
    { 2, 9, 10, -1, -0x1.a4ccc72ec88ebp-2 }, /* 8: a_at_goal <= -0.41093741629641894, 54 rows */
    { -1, -1, -1, 4, 0x0p+0 }, /* 9: leaf 4, 18 rows */
    { -1, -1, -1, 5, 0x0p+0 }, /* 10: leaf 5, 36 rows */
};

/* Leaf models, M5 smoothing folded in: y = c0 + c1 x0 + c2 x1 + ... */
static const double coef[SR_MODEL_DRIBBLE_BALL_N_LEAVES][SR_MODEL_DRIBBLE_BALL_N_FEATURES + 1] = {
    { -0x1.59303ba6952e5p-6, 0x1.af1ef89b573aep-1, -0x1.9a83b6f1172fap-4, -0x1.ee3160ee01b4ap-7, 0x1.09df44dfde2cdp-1, 0x1.fc638c1f8b19bp+0 }, /* leaf 0 */
    { -0x1.286c5242f8b9dp-2, 0x1.01f3f1da68175p+0, 0x1.c11089acb6acdp-5, -0x1.367f63619e8c3p-6, -0x1.4fb78e768b419p-2, 0x1.bae68d4b5b84ap-3 }, /* leaf 1 */
    { 0x1.51324cd6d9631p-7, 0x1.73f587020d176p-1, 0x1.9b490f5accd42p-6, -0x1.a04705b25a020p-5, 0x1.21afe7ad1ceb7p-2, 0x1.1094d2a2fde89p+0 }, /* leaf 2 */
    { -0x1.72b12c6f85c79p-3, 0x1.74cfc4ca68cdcp-1, 0x1.9b8872d7ba93cp-5, -0x1.57bb97233dcc0p-6, 0x1.9159e2c07b9d6p-4, 0x1.cd5a41bbd8877p+0 }, /* leaf 3 */
    { 0x1.5ec5eee55b783p+0, 0x1.6a552b8a2a94bp-1, -0x1.abf117ace5bb0p-5, 0x1.00341d3293aa9p-5, 0x1.a7aaec0a7155ap-4, 0x1.710ada04b97bdp-4 }, /* leaf 4 */
    { 0x1.cc8b0c73e8f3bp+0, 0x1.65fbf4687ab93p-1, 0x1.0bfbe58af5fc6p-4, -0x1.575f21ab20600p-4, -0x1.0ae1855091ed0p-2, -0x1.441e04fa4d31ap-1 }, /* leaf 5 */
};

/* The training domain: inputs outside it are clamped (and flagged). */
static const double x_min[SR_MODEL_DRIBBLE_BALL_N_FEATURES] = {
    0x1.bf7d1dfd535bap-2, /* dist = 0.43700072153736935 */
    0x1.04ae417e5aa00p-7, /* a_goal = 0.007955343226702105 */
    -0x1.8fc21f0e6f10bp+1, /* a_at_goal = -3.1231116123655105 */
    0x1.b45ef7c729200p-10, /* vtra = 0.001664623139540855 */
    0x1.ac97d8600e800p-13, /* vtrag = 0.00020436913746540997 */
};
static const double x_max[SR_MODEL_DRIBBLE_BALL_N_FEATURES] = {
    0x1.d01f82ab622dep+2, /* dist = 7.251923243872367 */
    0x1.91a69b91b6069p+1, /* a_goal = 3.1378969632606197 */
    0x1.88c06850c74bcp+1, /* a_at_goal = 3.0683718103815334 */
    0x1.f822104230c57p-1, /* vtra = 0.9846348839568105 */
    0x1.ff305477b5885p-2, /* vtrag = 0.49920780163427764 */
};

const sr_model_t sr_model_dribble_ball = {
    .abi = 2,
    .action_type = SR_MODEL_DRIBBLE_BALL_ACTION_TYPE,
    .robot = 0,
    .action_name = "dribbleBall",
    .transform = 1, /* pose_to_pose */
    .n_features = SR_MODEL_DRIBBLE_BALL_N_FEATURES,
    .n_nodes = SR_MODEL_DRIBBLE_BALL_N_NODES,
    .n_leaves = SR_MODEL_DRIBBLE_BALL_N_LEAVES,
    .nodes = nodes,
    .coef = &coef[0][0],
    .x_min = x_min,
    .x_max = x_max,
};
