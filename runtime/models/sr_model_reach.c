/* sr_model_reach.c: the action model of reach (action type 4), a model tree.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make models`.
 * generator: seamless.codegen 1, model ABI 1
 * data: arm_reach.lcmlog
 *   1101 rows, sha256 703587056c261580f7c4efb0456732c020368406c03358c31b51c11f23feee70
 * options: sha256 1dfa5f2e97b9c7447d9b46d5953b6bd73f84bf779e62d57339a8d121fdab7886
 *   {"action":"reach","action_type":4,"learner":{"alpha":1e-06,"class":"ModelTreeRegressor","criterion":"linear","max_depth":12,"min_samples_leaf":20,"n_thresholds":64,"prune":true,"smoothing":5.0},"search":{"cv":"KFold(5) on the training rows","cv_mae":0.009324723754169498,"grid":{"prune":[true,false],"smoothing":[0.0,5.0,15.0]},"transforms":["reach"]},"split":{"seed":0,"test_rows":"floor(n/3)"},"transform":"reach"}
 * test MAE 0.0086 s on 367 held-out rows (fit on the other 734); these tables are fit on all 1101.
 * tree: 24 leaves, 47 nodes; features (reach): d_pan, d_tilt, u0_pan, u0_tilt, u1_pan, u1_tilt, d_max */

#include "sr_model_reach.h"

#if SR_MODEL_ABI != 1
#error "model ABI mismatch: regenerate with make models (sr_model_reach.c was generated for model ABI 1)"
#endif

/* { feature, left, right, leaf, threshold }: left when x[feature] <= threshold */
static const sr_model_node_t nodes[SR_MODEL_REACH_N_NODES] = {
    { 0, 1, 20, -1, 0x1.7d30b61c0bd39p-3 }, /* 0: d_pan <= 0.1861280658062954, 1101 rows */
    { 1, 2, 9, -1, 0x1.2be761b13aa2ap-3 }, /* 1: d_tilt <= 0.14643741914854164, 508 rows */
    { 0, 3, 4, -1, 0x1.3cab923334868p-5 }, /* 2: d_pan <= 0.03865603022281122, 154 rows */
    { -1, -1, -1, 0, 0x0p+0 }, /* 3: leaf 0, 38 rows */
    { 1, 5, 8, -1, 0x1.b52feb182fc09p-4 }, /* 4: d_tilt <= 0.1067351516130516, 116 rows */
    { 0, 6, 7, -1, 0x1.f6dc280acec88p-4 }, /* 5: d_pan <= 0.12276855126849473, 85 rows */
    { -1, -1, -1, 1, 0x0p+0 }, /* 6: leaf 1, 43 rows */
    { -1, -1, -1, 2, 0x0p+0 }, /* 7: leaf 2, 42 rows */
    { -1, -1, -1, 3, 0x0p+0 }, /* 8: leaf 3, 31 rows */
    { 3, 10, 17, -1, 0x1.321ad28a11431p-2 }, /* 9: u0_tilt <= 0.2989304444093391, 354 rows */
    { 1, 11, 12, -1, 0x1.cd2d43ee19f82p-3 }, /* 10: d_tilt <= 0.22518399305704057, 292 rows */
    { -1, -1, -1, 4, 0x0p+0 }, /* 11: leaf 4, 80 rows */
    { 5, 13, 16, -1, 0x1.9d2de9bc4f8acp-2 }, /* 12: u1_tilt <= 0.4034954568086373, 212 rows */
    { 1, 14, 15, -1, 0x1.48c53e0c6645ap-2 }, /* 13: d_tilt <= 0.32106491995506803, 191 rows */
    { -1, -1, -1, 5, 0x0p+0 }, /* 14: leaf 5, 73 rows */
    { -1, -1, -1, 6, 0x0p+0 }, /* 15: leaf 6, 118 rows */
    { -1, -1, -1, 7, 0x0p+0 }, /* 16: leaf 7, 21 rows */
    { 6, 18, 19, -1, 0x1.06bc326936a8bp-2 }, /* 17: d_max <= 0.2565772892682296, 62 rows */
    { -1, -1, -1, 8, 0x0p+0 }, /* 18: leaf 8, 25 rows */
    { -1, -1, -1, 9, 0x0p+0 }, /* 19: leaf 9, 37 rows */
    { 1, 21, 34, -1, 0x1.19a791b7198d9p-2 }, /* 20: d_tilt <= 0.2750532882695445, 593 rows */
    { 2, 22, 31, -1, 0x1.5b43b8b719ceep-2 }, /* 21: u0_pan <= 0.3391255246883266, 371 rows */
    { 4, 23, 30, -1, 0x1.430f50227e36ap-2 }, /* 22: u1_pan <= 0.31548810205963795, 326 rows */
    { 0, 24, 25, -1, 0x1.adf093103c2f1p-3 }, /* 23: d_pan <= 0.20993151562972615, 289 rows */
    { -1, -1, -1, 10, 0x0p+0 }, /* 24: leaf 10, 28 rows */
    { 0, 26, 29, -1, 0x1.6174c0353a544p-2 }, /* 25: d_pan <= 0.34517193150403025, 261 rows */
    { 5, 27, 28, -1, 0x1.1a2f18b05e248p-4 }, /* 26: u1_tilt <= 0.06889257091632672, 139 rows */
    { -1, -1, -1, 11, 0x0p+0 }, /* 27: leaf 11, 112 rows */
    { -1, -1, -1, 12, 0x0p+0 }, /* 28: leaf 12, 27 rows */
    { -1, -1, -1, 13, 0x0p+0 }, /* 29: leaf 13, 122 rows */
    { -1, -1, -1, 14, 0x0p+0 }, /* 30: leaf 14, 37 rows */
    { 2, 32, 33, -1, 0x1.0efaa31ce229cp-1 }, /* 31: u0_pan <= 0.5292559597738378, 45 rows */
    { -1, -1, -1, 15, 0x0p+0 }, /* 32: leaf 15, 20 rows */
    { -1, -1, -1, 16, 0x0p+0 }, /* 33: leaf 16, 25 rows */
    { 3, 35, 46, -1, 0x1.44ed3a865b07ap-2 }, /* 34: u0_tilt <= 0.3173112053398267, 222 rows */
    { 0, 36, 45, -1, 0x1.d0b28d5daff76p-2 }, /* 35: d_pan <= 0.45380612263033215, 198 rows */
    { 5, 37, 44, -1, 0x1.1fe43ea02e4c4p-2 }, /* 36: u1_tilt <= 0.2811441216723092, 170 rows */
    { 4, 38, 43, -1, 0x1.e595e7ec59460p-5 }, /* 37: u1_pan <= 0.05927558228976504, 148 rows */
    { 6, 39, 42, -1, 0x1.7c6579584ed82p-2 }, /* 38: d_max <= 0.37148084260453385, 115 rows */
    { 0, 40, 41, -1, 0x1.21c941ce9fc0ap-2 }, /* 39: d_pan <= 0.2829942972529699, 41 rows */
    { -1, -1, -1, 17, 0x0p+0 }, /* 40: leaf 17, 20 rows */
    { -1, -1, -1, 18, 0x0p+0 }, /* 41: leaf 18, 21 rows */
    { -1, -1, -1, 19, 0x0p+0 }, /* 42: leaf 19, 74 rows */
    { -1, -1, -1, 20, 0x0p+0 }, /* 43: leaf 20, 33 rows */
    { -1, -1, -1, 21, 0x0p+0 }, /* 44: leaf 21, 22 rows */
    { -1, -1, -1, 22, 0x0p+0 }, /* 45: leaf 22, 28 rows */
    { -1, -1, -1, 23, 0x0p+0 }, /* 46: leaf 23, 24 rows */
};

/* Leaf models, M5 smoothing folded in: y = c0 + c1 x0 + c2 x1 + ... */
static const double coef[SR_MODEL_REACH_N_LEAVES][SR_MODEL_REACH_N_FEATURES + 1] = {
    { 0x1.02a980742c787p-3, 0x1.ed5731e1d38f9p-4, 0x1.93521c6c322dcp+3, -0x1.4182b6cdf203cp-5, -0x1.730ab61c824dcp-3, -0x1.42ef853547171p-6, -0x1.31fe9f22f6334p-3, -0x1.5e82e2d65c569p+3 }, /* leaf 0 */
    { 0x1.fb81ba16a35bep-4, 0x1.ea0d722ddced5p-2, 0x1.2d6d02bf48c56p-6, -0x1.90a55722fe674p-3, -0x1.6701891e4fab2p-6, -0x1.6d049faa91877p-3, -0x1.59db3a35054aap-5, 0x1.485a3ee1623d4p+0 }, /* leaf 1 */
    { 0x1.62859f706a5d8p-3, 0x1.24cf3e5f3a557p-1, -0x1.8a255786f412fp-6, -0x1.a741f72801514p-3, -0x1.3a1253641e8bap-10, -0x1.62eb5d0fa9938p-3, 0x1.829b9c7762146p-6, 0x1.7de4096da3a77p-1 }, /* leaf 2 */
    { 0x1.128855f055977p-3, 0x1.75278a5282568p-3, 0x1.a6e97d349f685p-1, -0x1.eefadb922ffcfp-5, -0x1.6ddcde52547d5p-3, -0x1.35dddd88f40dbp-4, -0x1.ce8f9a9147262p-4, 0x1.4b62ddd8544edp-1 }, /* leaf 3 */
    { 0x1.aabcac7a257e4p-3, -0x1.11f6ea56c84fap-8, 0x1.c0e4b12634d2ep-1, -0x1.da664dc1ce823p-10, -0x1.db8805ef12b2cp-3, -0x1.eea566cecbcd8p-8, -0x1.719fb2d85eeb7p-3, 0x1.ca5ee34b1e08ap-3 }, /* leaf 4 */
    { 0x1.01118924a83f4p-2, -0x1.e385de6f15c24p-9, 0x1.bdea551e25e29p-2, 0x1.bcf70705764ebp-10, -0x1.e5e73ae786dadp-3, -0x1.2a0fa437d05a8p-7, -0x1.9ce950d9e8185p-3, 0x1.f48029e4abbc4p-2 }, /* leaf 5 */
    { 0x1.1edc2d2601522p-2, -0x1.4882c5247cef1p-10, 0x1.919581facf18bp-2, -0x1.c6f4d5b465c32p-9, -0x1.df15547937bc4p-3, -0x1.3bc9e83fb9e73p-8, -0x1.adec56ca209a8p-3, 0x1.c82b56c233c3ep-2 }, /* leaf 6 */
    { 0x1.cddcf928c2452p-3, 0x1.6ee1cb2626dbbp-5, 0x1.9fe497333cf22p-2, -0x1.816594cee4b73p-5, -0x1.3754c09669104p-2, -0x1.c73a2c8e64d12p-6, -0x1.b76bf47c83e35p-4, 0x1.d67a6bf8dfdb1p-2 }, /* leaf 7 */
    { 0x1.43bfdb036c98fp-3, 0x1.4f85a5cedfe14p-3, -0x1.7c4eaefdf4afcp+1, -0x1.ba2ae0c1eef46p-5, -0x1.3ca765f967304p-4, -0x1.8ccf9f69d8624p-5, -0x1.1bd0d364bcaf8p-4, 0x1.03c58267ad91ap+2 }, /* leaf 8 */
    { 0x1.e4c84006c58b4p-3, 0x1.ffca785c32ef3p-6, -0x1.fabc21e5c5a20p-5, -0x1.7c21970ddc2e4p-10, -0x1.ff7d14da2f24dp-4, -0x1.f046c14832fe4p-7, -0x1.463d5a6e1d02ep-3, 0x1.d6462b7811d8dp-1 }, /* leaf 9 */
    { 0x1.c92d99bf30bf7p-4, 0x1.73b32b31692f4p-1, 0x1.d73010c485e6cp-10, -0x1.8e51bf266f65ap-3, -0x1.93611a8e25c5cp-7, -0x1.c2be836f14b5ap-3, -0x1.88c7e1a9c1bd3p-6, 0x1.c8cce3488e4aap-1 }, /* leaf 10 */
    { 0x1.0236e1d3ea84ap-2, 0x1.4864f16d5ebffp-1, 0x1.637809ddc0b38p-9, -0x1.da4181ba803d5p-3, 0x1.46a65d627ce43p-9, -0x1.adaea3fe80fd6p-3, -0x1.2f5d720dece5fp-4, 0x1.1feafff58071ep-2 }, /* leaf 11 */
    { 0x1.f64f2f201959bp-3, -0x1.76a15ffdbbcfap-1, 0x1.113ae9593823ep-5, -0x1.b963d72514ba2p-3, -0x1.ccf3a756a1407p-6, -0x1.fa33803362d6bp-3, -0x1.4161ef6ca2c63p-7, 0x1.ab0c71063f6b5p+0 }, /* leaf 12 */
    { 0x1.20279a1b9ab1bp-2, 0x1.69cbdb3741cbcp-2, -0x1.a1d0bf819a152p-9, -0x1.e4cb8cde0580ap-3, -0x1.05f1727de1ffap-9, -0x1.d7502b02baa9fp-3, -0x1.9ab92a797b327p-9, 0x1.ec53a81081725p-2 }, /* leaf 13 */
    { 0x1.031a49bef4a77p-2, -0x1.1d57ccaf09c4bp+2, 0x1.f290346285050p-4, -0x1.f1e4a33bce538p-3, -0x1.dae27cb2d6a89p-8, -0x1.161f4f66a04b8p-3, -0x1.2fa9788f2b9e8p-5, 0x1.51a3dff5e242dp+2 }, /* leaf 14 */
    { 0x1.28f6d58e16c74p-2, -0x1.47206d2bec67bp+4, 0x1.10fd66998c103p-3, -0x1.b154c4d29c2f9p-3, -0x1.abea95056613ap-5, 0x1.5224e44cb8913p-10, 0x1.4d8b68ac89070p-5, 0x1.5403e2ed0480cp+4 }, /* leaf 15 */
    { 0x1.e3ecefffe0bdep-3, -0x1.ac1f1dc529d3ap+1, 0x1.4c8a95a0f8b27p-5, -0x1.ca2bd55afaf55p-4, -0x1.27a50634df99dp-6, -0x1.96d4070428034p-3, -0x1.0bfb8aba9da3ap-6, 0x1.0b5e81e2febebp+2 }, /* leaf 16 */
    { 0x1.263d07a2f93cep-2, 0x1.728c13a3aee0bp-5, 0x1.7865f31a27afbp-2, -0x1.db742cb491f0dp-7, -0x1.bb6eee1d4c77ap-3, -0x1.a79aa6d07075fp-2, -0x1.61e1b49f6094bp-3, 0x1.ad8abc00454e7p-2 }, /* leaf 17 */
    { 0x1.028a2cddf7cefp-2, 0x1.e114753cbdeecp-4, 0x1.030899488bcb8p-1, -0x1.4b61f8b7ed8bep-6, -0x1.6819f7d2b3f9ep-3, -0x1.2783fcef5a856p-3, -0x1.7d00261d366f1p-4, 0x1.491af4dc99d5ap-2 }, /* leaf 18 */
    { 0x1.14894195e1ce4p-2, 0x1.bb2310ea5ff4ap-6, 0x1.61c74052285abp-5, -0x1.ec9feff056f17p-7, -0x1.b315807b43d63p-3, -0x1.f79d2d484b7acp-3, -0x1.ada345d784306p-3, 0x1.9a5c7e36e04a4p-1 }, /* leaf 19 */
    { 0x1.17a2b3c294297p-2, 0x1.bc2aee788c895p-11, 0x1.bd0f3bfe1b15ap-2, -0x1.a898fccc29aa2p-7, -0x1.4c214408894ebp-3, -0x1.559903c5f69b0p-7, -0x1.9eea98df0e0f9p-3, 0x1.adf2682dd588cp-2 }, /* leaf 20 */
    { 0x1.2e2a7ffffc3a4p-2, 0x1.64be0fceebad3p-3, 0x1.e075aa898fa67p-3, -0x1.310c8744d706dp-4, -0x1.366cae169dcf7p-4, -0x1.085485f463e72p-4, -0x1.32978daa38057p-4, 0x1.a63243a8163d9p-2 }, /* leaf 21 */
    { 0x1.ff0b9a26688a3p-3, -0x1.f0a23a752b6d3p-1, 0x1.df8f4fc2b4e65p-5, -0x1.86a5ec9af4107p-3, -0x1.172b050fcfb92p-6, -0x1.1845b32a49f46p-3, -0x1.aacebcd857d81p-5, 0x1.d2e86e385c254p+0 }, /* leaf 22 */
    { 0x1.f3d4774566725p-3, 0x1.19eb032eebf84p-1, 0x1.087bda3b1c6cdp-4, -0x1.4375c663508c4p-3, -0x1.7a824b00aeb61p-5, -0x1.0cbad49e38e93p-3, -0x1.8d7139d514cc3p-6, 0x1.6c34dd455a3e8p-2 }, /* leaf 23 */
};

/* The training domain: inputs outside it are clamped (and flagged). */
static const double x_min[SR_MODEL_REACH_N_FEATURES] = {
    0x1.b8cd6e6651800p-14, /* d_pan = 0.00010509549756418379 */
    0x1.f9d751213f000p-13, /* d_tilt = 0.00024120382389714035 */
    -0x1.994f89b1b7dacp-4, /* u0_pan = -0.0999293688469069 */
    -0x1.99322a0db4737p-4, /* u0_tilt = -0.0999013560024452 */
    -0x0.0p+0, /* u1_pan = -0.0 */
    -0x0.0p+0, /* u1_tilt = -0.0 */
    0x1.4ed87bf99c980p-6, /* d_max = 0.02043735606134467 */
};
static const double x_max[SR_MODEL_REACH_N_FEATURES] = {
    0x1.012f6812b5478p-1, /* d_pan = 0.5023148081624091 */
    0x1.0244140d508e1p-1, /* d_tilt = 0.5044256464246041 */
    0x1.ef90f5a28add9p-1, /* u0_pan = 0.9679028283039158 */
    0x1.1a72e2c6d7a2bp+0, /* u0_tilt = 1.103315518899431 */
    0x1.d49057331824ep-1, /* u1_pan = 0.9151637315627086 */
    0x1.0bc414c23d5acp+0, /* u1_tilt = 1.045960709974092 */
    0x1.0244140d508e1p-1, /* d_max = 0.5044256464246041 */
};

const sr_model_t sr_model_reach = {
    .abi = 1,
    .action_type = SR_MODEL_REACH_ACTION_TYPE,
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
