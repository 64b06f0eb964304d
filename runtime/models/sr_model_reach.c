/* sr_model_reach.c: the action model of reach (action type 4), a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless_codegen.models 1, model ABI 2
 * data: arm_reach.lcmlog
 *   1101 rows, sha256 480909784400d1e2bca7014ceaef8fb07db58d851fd5c6d74a114da95b228b4e
 * options: sha256 f0d846aa561ca30ce7bfe6147ee85a36b2e99461eb8828366430414e63154d21
 *   {"action":"reach","action_type":4,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":true,"smoothing":5.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.01380130543062354,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["reach"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"reach"}
 * test MAE 0.0152 s on 367 held-out rows (fit on the other 734); these tables are fit on all 1101.
 * tree: 25 leaves, 49 nodes; features (reach): d_pan, d_tilt, u0_pan, u0_tilt, u1_pan, u1_tilt, d_max */

#include "sr_model_reach.h"

#if SR_MODEL_ABI != 2
#error "model ABI mismatch: regenerate with make models (sr_model_reach.c was generated for model ABI 2)"
#endif

/* { feature, left, right, leaf, threshold }: left when x[feature] <= threshold */
static const sr_model_node_t nodes[SR_MODEL_REACH_N_NODES] = {
    { 0, 1, 22, -1, 0x1.808ff4b876e94p-3 }, /* 0: d_pan <= 0.18777457416478127, 1101 rows */
    { 1, 2, 9, -1, 0x1.a719ff3363278p-4 }, /* 1: d_tilt <= 0.10329627692972021, 508 rows */
    { 0, 3, 4, -1, 0x1.3a3ec49424aa8p-5 }, /* 2: d_pan <= 0.03836000818514168, 109 rows */
    { -1, -1, -1, 0, 0x0p+0 }, /* 3: leaf 0, 25 rows */
    { 2, 5, 8, -1, 0x1.3c7263879add8p-4 }, /* 4: u0_pan <= 0.07725752714912149, 84 rows */
    { 6, 6, 7, -1, 0x1.a48f528431d58p-4 }, /* 5: d_max <= 0.10267574532473611, 59 rows */
    { -1, -1, -1, 1, 0x0p+0 }, /* 6: leaf 1, 20 rows */
    { -1, -1, -1, 2, 0x0p+0 }, /* 7: leaf 2, 39 rows */
    { -1, -1, -1, 3, 0x0p+0 }, /* 8: leaf 3, 25 rows */
    { 3, 10, 19, -1, 0x1.11e53cd10d2c2p-1 }, /* 9: u0_tilt <= 0.5349520688237919, 399 rows */
    { 5, 11, 18, -1, 0x1.34d1262a37de3p-1 }, /* 10: u1_tilt <= 0.6031581808601313, 341 rows */
    { 1, 12, 13, -1, 0x1.cf1ff129d2c92p-3 }, /* 11: d_tilt <= 0.22613514336476165, 298 rows */
    { -1, -1, -1, 4, 0x0p+0 }, /* 12: leaf 4, 110 rows */
    { 3, 14, 17, -1, 0x1.a384f3a079232p-4 }, /* 13: u0_tilt <= 0.10242171446550044, 188 rows */
    { 1, 15, 16, -1, 0x1.4680de24c0dc8p-2 }, /* 14: d_tilt <= 0.3188509664471124, 150 rows */
    { -1, -1, -1, 5, 0x0p+0 }, /* 15: leaf 5, 50 rows */
    { -1, -1, -1, 6, 0x0p+0 }, /* 16: leaf 6, 100 rows */
    { -1, -1, -1, 7, 0x0p+0 }, /* 17: leaf 7, 38 rows */
    { -1, -1, -1, 8, 0x0p+0 }, /* 18: leaf 8, 43 rows */
    { 2, 20, 21, -1, -0x1.0652dd709c9dfp-6 }, /* 19: u0_pan <= -0.016010967492954605, 58 rows */
    { -1, -1, -1, 9, 0x0p+0 }, /* 20: leaf 9, 21 rows */
    { -1, -1, -1, 10, 0x0p+0 }, /* 21: leaf 10, 37 rows */
    { 1, 23, 38, -1, 0x1.1b8e7ebcaf0cfp-2 }, /* 22: d_tilt <= 0.2769107630408713, 593 rows */
    { 2, 24, 35, -1, 0x1.0cbd425ad8b12p-1 }, /* 23: u0_pan <= 0.5248814330956029, 371 rows */
    { 4, 25, 34, -1, 0x1.31bfa8d8cfbdcp-1 }, /* 24: u1_pan <= 0.5971653713858092, 320 rows */
    { 0, 26, 27, -1, 0x1.ac1f7d598817cp-3 }, /* 25: d_pan <= 0.20904443673590467, 283 rows */
    { -1, -1, -1, 11, 0x0p+0 }, /* 26: leaf 11, 24 rows */
    { 0, 28, 29, -1, 0x1.361e5f25565b3p-2 }, /* 27: d_pan <= 0.30285023370160075, 259 rows */
    { -1, -1, -1, 12, 0x0p+0 }, /* 28: leaf 12, 93 rows */
    { 4, 30, 33, -1, 0x1.95bbd9914598cp-3 }, /* 29: u1_pan <= 0.1981122014482931, 166 rows */
    { 2, 31, 32, -1, -0x1.f7e9a99b5967ap-5 }, /* 30: u0_pan <= -0.061512786162706015, 144 rows */
    { -1, -1, -1, 13, 0x0p+0 }, /* 31: leaf 13, 57 rows */
    { -1, -1, -1, 14, 0x0p+0 }, /* 32: leaf 14, 87 rows */
    { -1, -1, -1, 15, 0x0p+0 }, /* 33: leaf 15, 22 rows */
    { -1, -1, -1, 16, 0x0p+0 }, /* 34: leaf 16, 37 rows */
    { 1, 36, 37, -1, 0x1.1953cbc040537p-3 }, /* 35: d_tilt <= 0.13736685924963307, 51 rows */
    { -1, -1, -1, 17, 0x0p+0 }, /* 36: leaf 17, 27 rows */
    { -1, -1, -1, 18, 0x0p+0 }, /* 37: leaf 18, 24 rows */
    { 3, 39, 48, -1, 0x1.23f822ec54978p-1 }, /* 38: u0_tilt <= 0.570252505635195, 222 rows */
    { 5, 40, 47, -1, 0x1.687d7b961a861p-2 }, /* 39: u1_tilt <= 0.3520411787382099, 199 rows */
    { 4, 41, 46, -1, 0x1.9a3e6368b22f1p-4 }, /* 40: u1_pan <= 0.1001571543848845, 162 rows */
    { 2, 42, 45, -1, 0x1.0b4254a8f2dd1p-3 }, /* 41: u0_pan <= 0.13049760952558967, 123 rows */
    { 0, 43, 44, -1, 0x1.74240749b85e7p-2 }, /* 42: d_pan <= 0.36341868770077074, 94 rows */
    { -1, -1, -1, 19, 0x0p+0 }, /* 43: leaf 19, 61 rows */
    { -1, -1, -1, 20, 0x0p+0 }, /* 44: leaf 20, 33 rows */
    { -1, -1, -1, 21, 0x0p+0 }, /* 45: leaf 21, 29 rows */
    { -1, -1, -1, 22, 0x0p+0 }, /* 46: leaf 22, 39 rows */
    { -1, -1, -1, 23, 0x0p+0 }, /* 47: leaf 23, 37 rows */
    { -1, -1, -1, 24, 0x0p+0 }, /* 48: leaf 24, 23 rows */
};

/* Leaf models, M5 smoothing folded in: y = c0 + c1 x0 + c2 x1 + ... */
static const double coef[SR_MODEL_REACH_N_LEAVES][SR_MODEL_REACH_N_FEATURES + 1] = {
    { 0x1.0d52427b08e71p-3, 0x1.cdb1a8bdedbbdp-2, 0x1.e5f0068c9daadp+3, -0x1.24ac43d463671p-4, -0x1.dd5d2783f671dp-4, -0x1.0a1d245756d6ep-5, -0x1.8363b83369b08p-4, -0x1.b388e83c712abp+3 }, /* leaf 0 */
    { 0x1.f191f79704c7fp-4, 0x1.52781f945be3ep+0, 0x1.1068e467d00f1p-3, -0x1.16491c20c0829p-2, -0x1.e1629529d753cp-6, -0x1.4c24425ebe7ebp-3, -0x1.f632b2f2bc7eep-7, 0x1.ba6a5a45a2f41p-2 }, /* leaf 1 */
    { 0x1.4e09ba925cf15p-3, 0x1.55815b75c2ddap-1, 0x1.2b1064a121a07p-5, -0x1.32eced0cfb6adp-2, -0x1.689c9fda65823p-7, -0x1.d50abe144b381p-4, -0x1.cff3a18c9b5fbp-7, 0x1.587310bcef891p-1 }, /* leaf 2 */
    { 0x1.0d41b17d3b067p-3, -0x1.4f4284cf293ddp-2, 0x1.6e3c991b89fffp-3, -0x1.d3d0c742bfebdp-4, -0x1.76f360d515becp-6, -0x1.0719f7f60efccp-4, -0x1.32f9fa54710dap-3, 0x1.c1719a3e5c6adp+0 }, /* leaf 3 */
    { 0x1.8a7cce7759ed1p-3, 0x1.deee70709f92fp-8, 0x1.c91c8f15802cep-1, -0x1.14f8cce142d84p-9, -0x1.8e664b2fc61c6p-3, -0x1.20dd11a4703b5p-7, -0x1.70ef8360d37c6p-3, 0x1.2ba531a442fd3p-2 }, /* leaf 4 */
    { 0x1.0242df997124dp-2, 0x1.eb79786ce635fp-8, 0x1.e76ed2ad2eefdp-2, -0x1.d93089563a169p-10, -0x1.0bf8a7ea9c8efp-2, -0x1.232bf1ff43b4bp-8, -0x1.8d0b6e35502afp-3, 0x1.bcba33b07a7e5p-2 }, /* leaf 5 */
    { 0x1.1a9f76638b94cp-2, -0x1.881d7517d6f38p-14, 0x1.c5e240e5e67dcp-2, -0x1.e8db8d76d870fp-12, -0x1.ead75c926e31cp-3, 0x1.9e99cfda0a43ap-10, -0x1.99259e7d9e5b7p-3, 0x1.9b2da1e782354p-2 }, /* leaf 6 */
    { 0x1.0b679e340416dp-2, -0x1.d6e16fceb086ep-7, 0x1.d04251959a146p-2, -0x1.3ab079b7085f2p-8, -0x1.74642a3f0697dp-3, -0x1.03e102014802dp-7, -0x1.780df6a83424bp-3, 0x1.a58db2980c629p-2 }, /* leaf 7 */
    { 0x1.741d8afd4c5c7p-3, 0x1.4770bb669bd7cp-3, -0x1.0992066697b60p-1, -0x1.06b99aa5aa6f8p-5, -0x1.52a8d391b5e0dp-3, -0x1.89e1148bf95c5p-6, -0x1.0a54dab8500b2p-5, 0x1.584b6f3524f96p+0 }, /* leaf 8 */
    { 0x1.46306a61758acp-3, 0x1.17000d9d2d77cp-2, -0x1.704a5781413c0p+2, -0x1.aa168fa403db8p-6, -0x1.4d28a9fab151cp-6, -0x1.31856a9b7f3abp-6, -0x1.e633fa5b6298bp-4, 0x1.a3749205e14c5p+2 }, /* leaf 9 */
    { 0x1.82bbb5d6ac8e7p-3, 0x1.79eeedd62366ep-6, -0x1.d67299bcc23d5p+0, 0x1.bebe480efc864p-9, -0x1.de4ad45cf83cbp-5, -0x1.49d5e026c285dp-8, -0x1.71f2ae5fa4652p-3, 0x1.58d500c546c43p+1 }, /* leaf 10 */
    { 0x1.87b08995f5b7bp-4, 0x1.a1340f78fc9cdp-1, -0x1.44bdc9d68cf69p-6, -0x1.0f167467c91e4p-3, -0x1.96b3d47c5405cp-8, -0x1.62ef472152998p-3, -0x1.33d2ed9f36ec8p-7, 0x1.d094a48beb067p-1 }, /* leaf 11 */
    { 0x1.f6f2128cdeb8dp-3, 0x1.cc310430f65bdp-1, 0x1.3f694f39d61b7p-7, -0x1.9b8abf221d2f4p-3, -0x1.881bd16677f3bp-8, -0x1.6e1ef141e790fp-3, -0x1.5509bb7c01391p-9, 0x1.9731d647a789ep-5 }, /* leaf 12 */
    { 0x1.1d6be4f1e4d96p-2, 0x1.b138879b6f046p-2, -0x1.81f0b28029344p-12, -0x1.ed5112c1ce24ap-3, -0x1.1313f56873c62p-10, -0x1.e63570141d8c8p-3, 0x1.698ffb748590dp-11, 0x1.aa9c2c504f868p-2 }, /* leaf 13 */
    { 0x1.1c5a446529756p-2, 0x1.b067819ea5357p-2, 0x1.f5df2bab09000p-10, -0x1.a51092349db2fp-3, -0x1.080e10734be43p-13, -0x1.b3fa067531626p-3, 0x1.1b9ecabec6b53p-9, 0x1.a9cb265574713p-2 }, /* leaf 14 */
    { 0x1.150d69cef1b4ep-2, 0x1.adcace86f9646p-2, 0x1.a435accf60a69p-7, -0x1.a06f63f5ea86fp-3, -0x1.d7063b62f4892p-8, -0x1.6151dc71e8d6ep-3, -0x1.82824572e044fp-9, 0x1.a72e733b81768p-2 }, /* leaf 15 */
    { 0x1.bf499333a14cdp-3, -0x1.564744d4b181fp-2, 0x1.b77908a81ef55p-3, -0x1.d3b0978f76f66p-3, -0x1.2419f2308bd5fp-9, -0x1.bd16b62c95a2ep-5, -0x1.af26df92e7169p-6, 0x1.15f3f948522b8p+0 }, /* leaf 16 */
    { 0x1.bcbc64a747059p-3, 0x1.787d4c1d2f427p+0, 0x1.708568beed59ep-4, -0x1.2bef896c00aa0p-4, -0x1.5efc3f875c449p-6, -0x1.2a189cb58b54ap-3, -0x1.7a49a7e16f5e6p-6, -0x1.4de9a89a5ab5fp-1 }, /* leaf 17 */
    { 0x1.52586f80646bap-2, 0x1.09946fb1c3499p+3, 0x1.f7c504ecf3ed4p-4, -0x1.056f4b3410a2dp-3, -0x1.277bd18f1e780p-4, -0x1.4b76c7c78fc32p-5, -0x1.7b15088226afap-4, -0x1.e762f58a4058cp+2 }, /* leaf 18 */
    { 0x1.1f45eb3308293p-2, 0x1.4104febacf2a2p-7, 0x1.af77e80ef9dd9p-4, -0x1.a6e03654c5f5dp-6, -0x1.a20d1cf1b6d69p-3, -0x1.6f25d4bfd4877p-7, -0x1.a865fce13d106p-3, 0x1.738e0ba3c12adp-1 }, /* leaf 19 */
    { 0x1.217ab910c0816p-2, 0x1.b04a25455803dp-5, 0x1.2cca23b9e9bdep-5, -0x1.b4c14505fd3a2p-3, -0x1.fa9865b04f6d1p-6, -0x1.5f8e2d967bc25p-3, -0x1.8c6432cf91febp-5, 0x1.7ec7d6dd06121p-1 }, /* leaf 20 */
    { 0x1.2a2c2b8f891cfp-2, 0x1.36db48e257caap-5, 0x1.adbfbc53fa46fp-2, -0x1.2ef3d88b320ccp-6, -0x1.445e7f4773f04p-3, 0x1.b4d62a8ac5865p-10, -0x1.954e52715e206p-3, 0x1.88576a2efa595p-2 }, /* leaf 21 */
    { 0x1.174522ebc959bp-2, 0x1.984ed6af99725p-7, 0x1.5b7e693791603p-1, -0x1.3b77a789dd462p-7, -0x1.8d5f135d2b122p-3, -0x1.3108e9644504fp-7, -0x1.9b11f86968a1dp-3, 0x1.6200008a4504ap-3 }, /* leaf 22 */
    { 0x1.10881f141c496p-2, 0x1.1d029e12b4281p-2, 0x1.a52830e4958d3p-3, -0x1.f0383d3cc792dp-5, -0x1.639ea54a780f9p-4, -0x1.943c374950456p-5, -0x1.8c5f3b905ead3p-6, 0x1.6bd74b85acb4dp-2 }, /* leaf 23 */
    { 0x1.191f9ab864403p-2, 0x1.2707550aa8503p-1, 0x1.2c5e7fa6d5b86p-4, -0x1.018316a21cf8fp-3, -0x1.0f86104017c04p-9, -0x1.11f03ee3a1fd3p-3, -0x1.ef9f735091e4ap-6, 0x1.51405fc9c1e5ep-3 }, /* leaf 24 */
};

/* The training domain: inputs outside it are clamped (and flagged). */
static const double x_min[SR_MODEL_REACH_N_FEATURES] = {
    0x1.9c3ab59fef000p-14, /* d_pan = 9.82831320461286e-05 */
    0x1.f9d751213f000p-13, /* d_tilt = 0.00024120382389714035 */
    -0x1.995932e261347p-4, /* u0_pan = -0.09993858219793338 */
    -0x1.973e5e242e9a4p-4, /* u0_tilt = -0.09942471288642324 */
    -0x0.0p+0, /* u1_pan = -0.0 */
    -0x0.0p+0, /* u1_tilt = -0.0 */
    0x1.4f0cd96a42980p-6, /* d_max = 0.020449840850270018 */
};
static const double x_max[SR_MODEL_REACH_N_FEATURES] = {
    0x1.039072336525dp-1, /* d_pan = 0.5069614112604303 */
    0x1.045040222f4d2p-1, /* d_tilt = 0.5084247628907639 */
    0x1.7501c9375554cp+0, /* u0_pan = 1.457058502205956 */
    0x1.70d130f9cfea4p+0, /* u0_tilt = 1.4406920061009396 */
    0x1.79f35a9acabf6p+0, /* u1_pan = 1.4763695362005342 */
    0x1.7cd1f8c5b2a37p+0, /* u1_tilt = 1.4875789148960743 */
    0x1.045040222f4d2p-1, /* d_max = 0.5084247628907639 */
};

const sr_model_t sr_model_reach = {
    .abi = 2,
    .action_type = SR_MODEL_REACH_ACTION_TYPE,
    .robot = 0,
    .action_name = "reach",
    .transform = 4, /* reach */
    .n_features = SR_MODEL_REACH_N_FEATURES,
    .n_nodes = SR_MODEL_REACH_N_NODES,
    .n_leaves = SR_MODEL_REACH_N_LEAVES,
    .nodes = nodes,
    .coef = &coef[0][0],
    .x_min = x_min,
    .x_max = x_max,
};
