/* sr_model_roller_dribble_ball.c: the action model of dribbleBall (action type 3) on the roller robot, a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: roller_dribbleBall.lcmlog
 *   750 rows, sha256 51524a7228268618cc360f6f8745b6c05a17e1e7eddddb5573e5fba30ff7d4ed
 * options: sha256 89d6ce9db3ef3293ef78e18561c35e0d0ecd36b47f13c56217c3d74e420aa48c
 *   {"action":"dribbleBall","action_type":3,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":true,"smoothing":0.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.09137629235339355,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["lead_pose_50cm","lead_pose_30cm","pose_to_pose"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"lead_pose_50cm"}
 * test MAE 0.0916 s on 250 held-out rows (fit on the other 500); these tables are fit on all 750.
 * tree: 21 leaves, 41 nodes; features (lead_pose_50cm): dist, a_goal, a_at_goal, vtra, vtrag */

#include "sr_model_roller_dribble_ball.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_roller_dribble_ball.c was generated for model ABI 2)"
#endif

/* { feature, left, right, leaf, threshold }: left when x[feature] <= threshold */
static const sr_model_node_t nodes[SR_MODEL_ROLLER_DRIBBLE_BALL_N_NODES] = {
    { 2, 1, 22, -1, 0x1.152f185b310bcp-3 }, /* 0: a_at_goal <= 0.13534373310370096, 750 rows */
    { 1, 2, 15, -1, 0x1.2dbaae4452c06p+1 }, /* 1: a_goal <= 2.3572595437631234, 381 rows */
    { 0, 3, 8, -1, 0x1.1c9843de141e7p+1 }, /* 2: dist <= 2.2233967623108017, 280 rows */
    { 2, 4, 7, -1, -0x1.d2bd62d91fee6p-1 }, /* 3: a_at_goal <= -0.9116011514706457, 62 rows */
    { 1, 5, 6, -1, 0x1.3011360ee34edp+0 }, /* 4: a_goal <= 1.1877626215312447, 42 rows */
    { -1, -1, -1, 0, 0x0p+0 }, /* 5: leaf 0, 21 rows */
    { -1, -1, -1, 1, 0x0p+0 }, /* 6: leaf 1, 21 rows */
    { -1, -1, -1, 2, 0x0p+0 }, /* 7: leaf 2, 20 rows */
    { 1, 9, 14, -1, 0x1.201180920a86cp+0 }, /* 8: a_goal <= 1.1252670628114414, 218 rows */
    { 2, 10, 13, -1, -0x1.291af0095060ap+0 }, /* 9: a_at_goal <= -1.1605672857989497, 105 rows */
    { 0, 11, 12, -1, 0x1.f92836ddcb65dp+1 }, /* 10: dist <= 3.9465397437077585, 75 rows */
    { -1, -1, -1, 3, 0x0p+0 }, /* 11: leaf 3, 36 rows */
    { -1, -1, -1, 4, 0x0p+0 }, /* 12: leaf 4, 39 rows */
    { -1, -1, -1, 5, 0x0p+0 }, /* 13: leaf 5, 30 rows */
    { -1, -1, -1, 6, 0x0p+0 }, /* 14: leaf 6, 113 rows */
    { 0, 16, 17, -1, 0x1.3229b1483b9e0p+1 }, /* 15: dist <= 2.391897354383431, 101 rows */
    { -1, -1, -1, 7, 0x0p+0 }, /* 16: leaf 7, 21 rows */
    { 1, 18, 21, -1, 0x1.71839cca56ca2p+1 }, /* 17: a_goal <= 2.8868289936049942, 80 rows */
    { 0, 19, 20, -1, 0x1.19c7fff0a9e99p+2 }, /* 18: dist <= 4.402832016966976, 54 rows */
    { -1, -1, -1, 8, 0x0p+0 }, /* 19: leaf 8, 33 rows */
    { -1, -1, -1, 9, 0x0p+0 }, /* 20: leaf 9, 21 rows */
    { -1, -1, -1, 10, 0x0p+0 }, /* 21: leaf 10, 26 rows */
    { 1, 23, 30, -1, 0x1.40880a7c5908ep+0 }, /* 22: a_goal <= 1.2520758203109241, 369 rows */
    { 1, 24, 29, -1, 0x1.c599849879490p-2 }, /* 23: a_goal <= 0.4429684370100597, 156 rows */
    { 0, 25, 26, -1, 0x1.9c880e75fd26fp+1 }, /* 24: dist <= 3.2229021144979053, 68 rows */
    { -1, -1, -1, 11, 0x0p+0 }, /* 25: leaf 11, 28 rows */
    { 3, 27, 28, -1, 0x1.a25c314cc0190p-3 }, /* 26: vtra <= 0.2042774058863981, 40 rows */
    { -1, -1, -1, 12, 0x0p+0 }, /* 27: leaf 12, 20 rows */
    { -1, -1, -1, 13, 0x0p+0 }, /* 28: leaf 13, 20 rows */
    { -1, -1, -1, 14, 0x0p+0 }, /* 29: leaf 14, 88 rows */
    { 1, 31, 40, -1, 0x1.7d9d7522a9b0ep+1 }, /* 30: a_goal <= 2.981367723393652, 213 rows */
    { 2, 32, 37, -1, 0x1.afc1b9bbabd7ep+0 }, /* 31: a_at_goal <= 1.6865497668439668, 190 rows */
    { 1, 33, 34, -1, 0x1.feb479b39b383p+0 }, /* 32: a_goal <= 1.9949413360111243, 89 rows */
    { -1, -1, -1, 15, 0x0p+0 }, /* 33: leaf 15, 40 rows */
    { 2, 35, 36, -1, 0x1.6975095dd9a04p-1 }, /* 34: a_at_goal <= 0.7059710433066475, 49 rows */
    { -1, -1, -1, 16, 0x0p+0 }, /* 35: leaf 16, 22 rows */
    { -1, -1, -1, 17, 0x0p+0 }, /* 36: leaf 17, 27 rows */
    { 1, 38, 39, -1, 0x1.0bed1dbd12222p+1 }, /* 37: a_goal <= 2.0931737111279896, 101 rows */
    { -1, -1, -1, 18, 0x0p+0 }, /* 38: leaf 18, 48 rows */
    { -1, -1, -1, 19, 0x0p+0 }, /* 39: leaf 19, 53 rows */
    { -1, -1, -1, 20, 0x0p+0 }, /* 40: leaf 20, 23 rows */
};

/* Leaf models, M5 smoothing folded in: y = c0 + c1 x0 + c2 x1 + ... */
static const double coef[SR_MODEL_ROLLER_DRIBBLE_BALL_N_LEAVES][SR_MODEL_ROLLER_DRIBBLE_BALL_N_FEATURES + 1] = {
    { 0x1.d57eadba5aa54p+0, 0x1.bc010edeafe70p-1, 0x1.c26b5d63268f7p-1, -0x1.673bef1c65ec0p+0, -0x1.fa7bfc0b05d35p-2, 0x0.0p+0 }, /* leaf 0 */
    { 0x1.74c118443e858p+0, 0x1.04a67c81ebf2ep-1, 0x1.66d6caf3779ddp+0, -0x1.8d1a08c4e35fcp+0, -0x1.02b1d3656a316p-3, 0x0.0p+0 }, /* leaf 1 */
    { 0x1.59e176ec95740p-1, 0x1.2b91b9e0e476bp+0, 0x1.062b881ed549cp+0, -0x1.e00e33ac7b641p+0, 0x1.d5b056f97b893p-2, 0x0.0p+0 }, /* leaf 2 */
    { 0x1.fa6ecdaa19114p+0, 0x1.ccaf03ea3921ap-1, 0x1.a5b1555a6eb1ap-1, -0x1.4547601164b8cp+0, -0x1.29c282223ede6p-2, 0x0.0p+0 }, /* leaf 3 */
    { 0x1.9c023a9060100p+0, 0x1.f657d31759572p-1, 0x1.5b3f02e6c0d05p-1, -0x1.5414a7bc0c57fp+0, -0x1.fed0a45c3666dp-2, 0x0.0p+0 }, /* leaf 4 */
    { 0x1.893095c44c750p+0, 0x1.ff82288f044dbp-1, 0x1.59f693a5bc61dp-1, -0x1.4725ce69d0cffp+0, -0x1.e6d53a4dc0c8ep-2, 0x0.0p+0 }, /* leaf 5 */
    { 0x1.ab900dbad9a6cp+0, 0x1.d4d69d1d5cbf8p-1, 0x1.04467a8b6de14p+0, -0x1.41956c1d52749p+0, -0x1.51cec6e8a6220p-2, 0x0.0p+0 }, /* leaf 6 */
    { 0x1.0ea148d7bfd00p+3, 0x1.542745d14ff94p-2, -0x1.a1a21ac6eda29p-1, -0x1.1a2c7bd2e433fp+0, -0x1.4902eec34e654p+0, 0x0.0p+0 }, /* leaf 7 */
    { 0x1.8e4eb8d094958p+0, 0x1.947e67a082e6ap-1, 0x1.32fad6e099f03p+0, -0x1.562d64ee9e995p+0, 0x1.3ab012260dd83p-3, 0x0.0p+0 }, /* leaf 8 */
    { 0x1.861f11b5f48f0p-1, 0x1.ce6a088f84401p-1, 0x1.6cb5b5a0fd272p+0, -0x1.4b5acb139b2e7p+0, -0x1.18703299ab051p-1, 0x0.0p+0 }, /* leaf 9 */
    { 0x1.0dcdf6117fbedp+3, 0x1.ea1d43ad865eap-1, -0x1.4996d0cd12aecp+0, -0x1.3b21a260bbaeep+0, -0x1.4f309db420b00p-4, 0x0.0p+0 }, /* leaf 10 */
    { 0x1.e5dd90fb8f9f0p+0, 0x1.cf0084833ad11p-1, 0x1.a09fcd0c5297cp-7, 0x1.641962c7562a8p+0, -0x1.09b473614f3a0p+0, 0x0.0p+0 }, /* leaf 11 */
    { 0x1.96d622d539514p+0, 0x1.f2c2def2e001fp-1, 0x1.95a53767619f9p-4, 0x1.5da0faf74b127p+0, -0x1.59c209a667eb6p-2, 0x0.0p+0 }, /* leaf 12 */
    { 0x1.cdbbab780fe38p+0, 0x1.f63b72ab2f2f7p-1, 0x1.1e4b7a997a09bp-3, 0x1.5b33a59e58b71p+0, -0x1.803808db28bb4p+0, 0x0.0p+0 }, /* leaf 13 */
    { 0x1.64295c46b0d04p+0, 0x1.f4887863c6928p-1, 0x1.815a748ed473bp-1, 0x1.5595a5529b0cbp+0, -0x1.1da1dd5bdaab2p-1, 0x0.0p+0 }, /* leaf 14 */
    { 0x1.bf5bcd54ec158p-1, 0x1.08d033ff3a88bp+0, 0x1.22b9af76e26e0p+0, 0x1.5f342549cd584p+0, -0x1.8a892e947ba5bp+0, 0x0.0p+0 }, /* leaf 15 */
    { 0x1.7629ecbfe07f0p-1, 0x1.0afb93c493d4dp+0, 0x1.1884a2e8ae281p+0, 0x1.2179168979545p+0, -0x1.0056666b8b51bp-1, 0x0.0p+0 }, /* leaf 16 */
    { 0x1.3d48cb6d7830cp+0, 0x1.04c39bce17a24p+0, 0x1.010aebe05add4p+0, 0x1.13198c44e9489p+0, -0x1.81b1b0e04c1fap-2, 0x0.0p+0 }, /* leaf 17 */
    { 0x1.595b9314a68b8p+0, 0x1.f33c54067244ep-1, 0x1.9be7b0ce93d4dp-1, 0x1.4fa8fbd00ed60p+0, -0x1.1aeac945f02dcp-1, 0x0.0p+0 }, /* leaf 18 */
    { 0x1.03eea23409df0p-1, 0x1.feded533ee8bfp-1, 0x1.22eb039cfc4f2p+0, 0x1.4f14c81106b14p+0, -0x1.4c0af9c659980p-2, 0x0.0p+0 }, /* leaf 19 */
    { -0x1.2c38423999c20p+0, 0x1.cc28e731e4e32p-1, 0x1.eb8b97996a06fp+0, 0x1.2e1e82c715089p+0, -0x1.78d31e1a34f2ap-1, 0x0.0p+0 }, /* leaf 20 */
};

/* The training domain: inputs outside it are clamped (and flagged). */
static const double x_min[SR_MODEL_ROLLER_DRIBBLE_BALL_N_FEATURES] = {
    0x1.fdfc55fbc2178p-1, /* dist = 0.9960657949277865 */
    0x1.fc0a875388000p-10, /* a_goal = 0.0019380230995764691 */
    -0x1.91d02745d5d9dp+1, /* a_at_goal = -3.1391648379319137 */
    0x1.520d2de67c09ep-6, /* vtra = 0.020633025002041998 */
    0x0.0p+0, /* vtrag = 0.0 */
};
static const double x_max[SR_MODEL_ROLLER_DRIBBLE_BALL_N_FEATURES] = {
    0x1.9e46474684556p+2, /* dist = 6.473039454330623 */
    0x1.918663f7e0ac7p+1, /* a_goal = 3.1369137726154324 */
    0x1.91c32fb7652dcp+1, /* a_at_goal = 3.1387691159710425 */
    0x1.5982b62d070a1p-2, /* vtra = 0.3374126877768138 */
    0x0.0p+0, /* vtrag = 0.0 */
};

const sr_model_t sr_model_roller_dribble_ball = {
    .abi = 2,
    .action_type = SR_MODEL_ROLLER_DRIBBLE_BALL_ACTION_TYPE,
    .robot = 1, /* roller */
    .action_name = "dribbleBall",
    .transform = 2, /* lead_pose_50cm */
    .n_features = SR_MODEL_ROLLER_DRIBBLE_BALL_N_FEATURES,
    .n_nodes = SR_MODEL_ROLLER_DRIBBLE_BALL_N_NODES,
    .n_leaves = SR_MODEL_ROLLER_DRIBBLE_BALL_N_LEAVES,
    .nodes = nodes,
    .coef = &coef[0][0],
    .x_min = x_min,
    .x_max = x_max,
};
