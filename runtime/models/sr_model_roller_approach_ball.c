/* sr_model_roller_approach_ball.c: the action model of approachBall (action type 2) on the roller robot, a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: roller_approachBall.lcmlog
 *   747 rows, sha256 010a2ac7aba7d0c8761018ed3e5dffdf71d4a1495655553b1bddbaaa1af94626
 * options: sha256 b232916e24e54d7ac15965986ee9e46d20b677c325c7ba371f48573fd2d37d80
 *   {"action":"approachBall","action_type":2,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":false,"smoothing":5.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.11224527042781193,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["lead_pose_50cm","lead_pose_30cm","pose_to_pose"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"lead_pose_50cm"}
 * test MAE 0.0891 s on 249 held-out rows (fit on the other 498); these tables are fit on all 747.
 * tree: 29 leaves, 57 nodes; features (lead_pose_50cm): dist, a_goal, a_at_goal, vtra, vtrag */

#include "sr_model_roller_approach_ball.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_roller_approach_ball.c was generated for model ABI 2)"
#endif

/* { feature, left, right, leaf, threshold }: left when x[feature] <= threshold */
static const sr_model_node_t nodes[SR_MODEL_ROLLER_APPROACH_BALL_N_NODES] = {
    { 2, 1, 32, -1, 0x1.39d649c10fe6dp-3 }, /* 0: a_at_goal <= 0.15324075336865253, 747 rows */
    { 0, 2, 5, -1, 0x1.2142b4d4a0306p+0 }, /* 1: dist <= 1.129924108419972, 402 rows */
    { 1, 3, 4, -1, 0x1.359dbb7b7b986p+0 }, /* 2: a_goal <= 1.2094380547019639, 60 rows */
    { -1, -1, -1, 0, 0x0p+0 }, /* 3: leaf 0, 21 rows */
    { -1, -1, -1, 1, 0x0p+0 }, /* 4: leaf 1, 39 rows */
    { 1, 6, 21, -1, 0x1.f09d66fcd16fdp+0 }, /* 5: a_goal <= 1.9399017684203834, 342 rows */
    { 1, 7, 14, -1, 0x1.f1c0f49739810p-1 }, /* 6: a_goal <= 0.9721752581215259, 188 rows */
    { 2, 8, 13, -1, -0x1.affb54d50aef6p-1 }, /* 7: a_at_goal <= -0.8437143812238606, 98 rows */
    { 3, 9, 12, -1, 0x1.4391b3aa51aa4p-1 }, /* 8: vtra <= 0.6319709916504803, 75 rows */
    { 0, 10, 11, -1, 0x1.9d9e1226222bap+1 }, /* 9: dist <= 3.2313864408682464, 49 rows */
    { -1, -1, -1, 2, 0x0p+0 }, /* 10: leaf 2, 28 rows */
    { -1, -1, -1, 3, 0x0p+0 }, /* 11: leaf 3, 21 rows */
    { -1, -1, -1, 4, 0x0p+0 }, /* 12: leaf 4, 26 rows */
    { -1, -1, -1, 5, 0x0p+0 }, /* 13: leaf 5, 23 rows */
    { 0, 15, 16, -1, 0x1.520fba325c20ep+1 }, /* 14: dist <= 2.6411049600503764, 90 rows */
    { -1, -1, -1, 6, 0x0p+0 }, /* 15: leaf 6, 27 rows */
    { 1, 17, 18, -1, 0x1.4a69db4e185cap+0 }, /* 16: a_goal <= 1.2906777444517155, 63 rows */
    { -1, -1, -1, 7, 0x0p+0 }, /* 17: leaf 7, 20 rows */
    { 3, 19, 20, -1, 0x1.f1504c837e848p-2 }, /* 18: vtra <= 0.4856578784234711, 43 rows */
    { -1, -1, -1, 8, 0x0p+0 }, /* 19: leaf 8, 23 rows */
    { -1, -1, -1, 9, 0x0p+0 }, /* 20: leaf 9, 20 rows */
    { 2, 22, 23, -1, -0x1.4ba855e2e73f9p+1 }, /* 21: a_at_goal <= -2.591074691574701, 154 rows */
    { -1, -1, -1, 10, 0x0p+0 }, /* 22: leaf 10, 34 rows */
    { 1, 24, 31, -1, 0x1.68cfd7b49b61bp+1 }, /* 23: a_goal <= 2.8188428527707976, 120 rows */
    { 2, 25, 30, -1, -0x1.a8b77b47d26c6p-1 }, /* 24: a_at_goal <= -0.8295248532460497, 97 rows */
    { 0, 26, 27, -1, 0x1.40728ce7efc60p+1 }, /* 25: dist <= 2.50349580121069, 69 rows */
    { -1, -1, -1, 11, 0x0p+0 }, /* 26: leaf 11, 24 rows */
    { 0, 28, 29, -1, 0x1.0eeacb00a1c72p+2 }, /* 27: dist <= 4.233080626122602, 45 rows */
    { -1, -1, -1, 12, 0x0p+0 }, /* 28: leaf 12, 25 rows */
    { -1, -1, -1, 13, 0x0p+0 }, /* 29: leaf 13, 20 rows */
    { -1, -1, -1, 14, 0x0p+0 }, /* 30: leaf 14, 28 rows */
    { -1, -1, -1, 15, 0x0p+0 }, /* 31: leaf 15, 23 rows */
    { 0, 33, 34, -1, 0x1.e15752ef1cad2p-1 }, /* 32: dist <= 0.9401193539509569, 345 rows */
    { -1, -1, -1, 16, 0x0p+0 }, /* 33: leaf 16, 20 rows */
    { 1, 35, 44, -1, 0x1.54879c68cc7a4p+0 }, /* 34: a_goal <= 1.3301942592483806, 325 rows */
    { 3, 36, 41, -1, 0x1.461a70ab5843cp-1 }, /* 35: vtra <= 0.6369204720650781, 129 rows */
    { 2, 37, 38, -1, 0x1.2549608021ed4p+0 }, /* 36: a_at_goal <= 1.1456508934806395, 86 rows */
    { -1, -1, -1, 17, 0x0p+0 }, /* 37: leaf 17, 22 rows */
    { 0, 39, 40, -1, 0x1.adda2cbb883b8p+1 }, /* 38: dist <= 3.3582206645664563, 64 rows */
    { -1, -1, -1, 18, 0x0p+0 }, /* 39: leaf 18, 27 rows */
    { -1, -1, -1, 19, 0x0p+0 }, /* 40: leaf 19, 37 rows */
    { 0, 42, 43, -1, 0x1.7e4cbeb7e7c83p+1 }, /* 41: dist <= 2.986717071340139, 43 rows */
    { -1, -1, -1, 20, 0x0p+0 }, /* 42: leaf 20, 21 rows */
    { -1, -1, -1, 21, 0x0p+0 }, /* 43: leaf 21, 22 rows */
    { 1, 45, 52, -1, 0x1.2892fcc89c76ap+1 }, /* 44: a_goal <= 2.3169857005640795, 196 rows */
    { 3, 46, 47, -1, 0x1.389fdc687b990p-2 }, /* 45: vtra <= 0.3052973212023966, 107 rows */
    { -1, -1, -1, 22, 0x0p+0 }, /* 46: leaf 22, 33 rows */
    { 3, 48, 51, -1, 0x1.ab1899ede69ecp-1 }, /* 47: vtra <= 0.8341720679193805, 74 rows */
    { 4, 49, 50, -1, 0x1.0680f6e516d0bp-3 }, /* 48: vtrag <= 0.1281756676351978, 53 rows */
    { -1, -1, -1, 23, 0x0p+0 }, /* 49: leaf 23, 23 rows */
    { -1, -1, -1, 24, 0x0p+0 }, /* 50: leaf 24, 30 rows */
    { -1, -1, -1, 25, 0x0p+0 }, /* 51: leaf 25, 21 rows */
    { 0, 53, 54, -1, 0x1.c601d6c9eff71p+0 }, /* 52: dist <= 1.7734655612002508, 89 rows */
    { -1, -1, -1, 26, 0x0p+0 }, /* 53: leaf 26, 21 rows */
    { 3, 55, 56, -1, 0x1.c1800ddef394fp-2 }, /* 54: vtra <= 0.43896505044258033, 68 rows */
    { -1, -1, -1, 27, 0x0p+0 }, /* 55: leaf 27, 29 rows */
    { -1, -1, -1, 28, 0x0p+0 }, /* 56: leaf 28, 39 rows */
};

/* Leaf models, M5 smoothing folded in: y = c0 + c1 x0 + c2 x1 + ... */
static const double coef[SR_MODEL_ROLLER_APPROACH_BALL_N_LEAVES][SR_MODEL_ROLLER_APPROACH_BALL_N_FEATURES + 1] = {
    { 0x1.b07a4c7198783p+0, 0x1.38c45518ca25ep-4, 0x1.1eba7fe97547cp-2, -0x1.a1d65358fd9e1p-1, 0x1.a47a760d7b27ap-4, -0x1.b786d215b6124p-1 }, /* leaf 0 */
    { 0x1.e0866825fa69fp+1, -0x1.47cfe8d3bd208p-4, -0x1.a5da748505f37p-4, -0x1.f35696dfda0eep-2, -0x1.94b7bc55a6e53p-3, -0x1.113c43b1a129ep+0 }, /* leaf 1 */
    { 0x1.d797e4293794fp+0, 0x1.c7c457b6e79a0p-2, 0x1.a9c00f21505cap-4, -0x1.5b8a5e51d46b6p-1, -0x1.adf87b03a7368p-2, -0x1.e3f5bb0a04f45p-1 }, /* leaf 2 */
    { 0x1.bd49b24f6e488p+0, 0x1.e289ec88eb7afp-2, 0x1.d0df2b2e95516p-5, -0x1.638e70a84d205p-1, -0x1.b51810618583ep-2, -0x1.d5c83d157e0dbp-1 }, /* leaf 3 */
    { 0x1.c9bbc54389ccdp+0, 0x1.d4b0e3e205843p-2, 0x1.6b4c00ecaa6a0p-3, -0x1.4b4e9881d2d28p-1, -0x1.f3806c9ed088dp-3, -0x1.ec58d63db9052p-1 }, /* leaf 4 */
    { 0x1.c62aee66861ccp+0, 0x1.e345c9b47fa65p-2, 0x1.0ed9d703e6502p-3, -0x1.d548d82d8b968p-2, -0x1.3cc0c4a148f30p-2, -0x1.b843c500f8113p-1 }, /* leaf 5 */
    { 0x1.ea6783f4bde8ap+0, 0x1.564e32e60d431p-2, 0x1.72f4d7b9fb70bp-3, -0x1.4c5b3804d0632p-1, 0x1.45e24c710d261p-5, -0x1.b6eff134c15a9p-1 }, /* leaf 6 */
    { 0x1.6f65972b0de35p+0, 0x1.dae581000050bp-2, 0x1.7ff90811be40fp-2, -0x1.41dbdd0b7b42bp-1, -0x1.8240681474454p-5, -0x1.b7c801d2b538ap-1 }, /* leaf 7 */
    { 0x1.6951e836415c5p+0, 0x1.d7da8e6664746p-2, 0x1.9857266d52d55p-2, -0x1.55d08fc45121fp-1, -0x1.0e18271c5d7afp-3, -0x1.2c3f3bb424fb1p+0 }, /* leaf 8 */
    { 0x1.59a570a9faf37p+0, 0x1.d064054577485p-2, 0x1.578993ebb72ccp-2, -0x1.6953d668f11bcp-1, -0x1.39e3306b3d541p-7, -0x1.f66e8463a1746p-1 }, /* leaf 9 */
    { 0x1.3b9a19e12e03ap+1, 0x1.e57e033e9d106p-2, 0x1.a4f44a9f6a1b8p-2, -0x1.238e1e015ab5bp-2, -0x1.4a6cff17b49a8p-4, -0x1.4b34a2f2331b5p+0 }, /* leaf 10 */
    { 0x1.7031081261a08p+0, 0x1.7dfce42c28d2ep-2, 0x1.0cb2fb2d444ddp-1, -0x1.72262d2a4fc45p-1, 0x1.2003f4f966dd1p-5, -0x1.26fe396abdf09p+0 }, /* leaf 11 */
    { 0x1.381fa0ae0a7d3p+0, 0x1.8e18c1a9e9d11p-2, 0x1.2b6bd156ef004p-1, -0x1.7613702d9b3bdp-1, -0x1.73fddfb43d14cp-4, -0x1.03f91015fad67p+0 }, /* leaf 12 */
    { 0x1.2dcc2fa2a7e85p+0, 0x1.b793db68daf9dp-2, 0x1.16c85d94fd915p-1, -0x1.71ee64e1606f9p-1, -0x1.2946d1a165a4ep-3, -0x1.f291cd72093c0p-1 }, /* leaf 13 */
    { 0x1.314d219f6b498p+0, 0x1.c153b5dd71cd3p-2, 0x1.19014bd323625p-1, -0x1.3e8c7d49bb5c7p-1, -0x1.9a2abff575a83p-3, -0x1.734d31c992f8fp-1 }, /* leaf 14 */
    { 0x1.1a9f36fa69ceep+2, 0x1.f75460bb0bc58p-2, -0x1.41ac641242ed5p-1, -0x1.4d85e35e02c8fp-1, -0x1.3d717a352a403p-4, -0x1.dc54b760728ffp-1 }, /* leaf 15 */
    { 0x1.516466e326b60p+1, -0x1.e3ca81f2c83e7p-1, 0x1.e69e3e19f2678p-4, 0x1.8139bdde275e9p-1, 0x1.4d42950764569p-4, -0x1.2aad3747b9666p-1 }, /* leaf 16 */
    { 0x1.d12661cf8599bp+0, 0x1.e7993720439f4p-2, 0x1.8bc9d7bad75d4p-5, 0x1.3571532f20271p-1, -0x1.2b50a1f56b095p-1, -0x1.f961f96c3ee6bp-1 }, /* leaf 17 */
    { 0x1.e036bb2ad1c3bp+0, 0x1.c543c8f82efc1p-2, 0x1.63bb160381f50p-5, 0x1.621d57a6171a7p-1, -0x1.05f2b8692031dp-1, -0x1.fee6d905b7bedp-1 }, /* leaf 18 */
    { 0x1.c28c7ebeb7bd9p+0, 0x1.eb78941183581p-2, 0x1.e1b5ce1e20298p-6, 0x1.5f5370771b30ap-1, -0x1.fe96c195f2c0fp-2, -0x1.f3390af0a74b4p-1 }, /* leaf 19 */
    { 0x1.9ebc0ff22cf36p+0, 0x1.ca2ca0345d6f0p-2, 0x1.9a0c0f97bcd16p-4, 0x1.6a556a6cf5388p-1, -0x1.0adfd1f9bf41dp-2, -0x1.eaa3652417748p-1 }, /* leaf 20 */
    { 0x1.824944b309252p+0, 0x1.ebe590f6c4d76p-2, 0x1.f9f539a060c2fp-4, 0x1.7fe8abc9f1adep-1, -0x1.7f0f7ad9fbbc1p-2, -0x1.efcf4cd59e909p-1 }, /* leaf 21 */
    { 0x1.62e3d3af2e640p+0, 0x1.ebaca557a5161p-2, 0x1.1eff02678b01fp-2, 0x1.5e7a62edfd76cp-1, -0x1.d6316a27752ecp-2, -0x1.0addc1106c517p+0 }, /* leaf 22 */
    { 0x1.22584816eb6d7p+0, 0x1.fc92719959b49p-2, 0x1.76c9d687b7b25p-2, 0x1.50c7ed3470532p-1, -0x1.c65902747fac4p-4, -0x1.6e39aab60e71fp+0 }, /* leaf 23 */
    { 0x1.3686e6059639fp+0, 0x1.f7b69ff1894bbp-2, 0x1.309bd51016740p-2, 0x1.4d960c9aace1bp-1, -0x1.5f7b74b6f0e10p-4, -0x1.7623b9ed7eaecp-1 }, /* leaf 24 */
    { 0x1.c683a0631d088p-1, 0x1.f698c4b2f343dp-2, 0x1.10adea30032dfp-1, 0x1.412452da3a8edp-1, -0x1.bfb011f431edap-6, -0x1.391a74af2a686p+0 }, /* leaf 25 */
    { 0x1.11d7e4324a425p-2, 0x1.8e41d4fd4d8c8p-1, 0x1.27da57b7edbedp-1, 0x1.586398f507c1fp-1, -0x1.c94086947a7d1p-3, -0x1.84f7471e82a38p+0 }, /* leaf 26 */
    { 0x1.706427b0aa414p-1, 0x1.f9ec803f3c2b5p-2, 0x1.0da5263608598p-1, 0x1.5bd92e394498cp-1, -0x1.53c609614f0e9p-2, -0x1.a22765dd510fcp-1 }, /* leaf 27 */
    { 0x1.db72ee3ae4335p-2, 0x1.02a984be8c688p-1, 0x1.26a364ca7c91cp-1, 0x1.59e1be9e0317fp-1, -0x1.a71a2fd327c74p-5, -0x1.acd186d45022ap-1 }, /* leaf 28 */
};

/* The training domain: inputs outside it are clamped (and flagged). */
static const double x_min[SR_MODEL_ROLLER_APPROACH_BALL_N_FEATURES] = {
    0x1.dad70a17dbf8ap-4, /* dist = 0.1159277338281283 */
    0x1.8c9f732aeed00p-7, /* a_goal = 0.012103968843681034 */
    -0x1.9003b493c4fc3p+1, /* a_at_goal = -3.125113079217017 */
    0x1.de1b9db063fffp-15, /* vtra = 5.699490009469787e-05 */
    0x1.b60aba8b848cdp-10, /* vtrag = 0.0016709972723032874 */
};
static const double x_max[SR_MODEL_ROLLER_APPROACH_BALL_N_FEATURES] = {
    0x1.d938a6fc64ab9p+2, /* dist = 7.394082781293656 */
    0x1.917f011cb9db4p+1, /* a_goal = 3.1366883650077515 */
    0x1.9172fda4ed346p+1, /* a_at_goal = 3.13632174065643 */
    0x1.ff1bebe291798p-1, /* vtra = 0.9982598985741218 */
    0x1.332bf9946b0b1p-2, /* vtrag = 0.29997243851063177 */
};

const sr_model_t sr_model_roller_approach_ball = {
    .abi = 2,
    .action_type = SR_MODEL_ROLLER_APPROACH_BALL_ACTION_TYPE,
    .robot = 1, /* roller */
    .action_name = "approachBall",
    .transform = 2, /* lead_pose_50cm */
    .n_features = SR_MODEL_ROLLER_APPROACH_BALL_N_FEATURES,
    .n_nodes = SR_MODEL_ROLLER_APPROACH_BALL_N_NODES,
    .n_leaves = SR_MODEL_ROLLER_APPROACH_BALL_N_LEAVES,
    .nodes = nodes,
    .coef = &coef[0][0],
    .x_min = x_min,
    .x_max = x_max,
};
