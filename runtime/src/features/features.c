/* Feature transforms (sr/features.h): the public entry points, and the tables of
 * transform.h (where the transforms are, documented). */
#include "sr/features.h"

#include "sr_internal/transform.h"

const double sr_features_wrap_step_[4] = {0.0, SR_FEATURES_TWO_PI_, -SR_FEATURES_TWO_PI_, 0.0};
const double sr_features_wrap_low_[4] = {-SR_FEATURES_PI_, -SR_FEATURES_PI_, 0.0, 0.0};

const double sr_features_sincos_tab_[32][2] = {
    {0x0.0p+0, 0x1.0000000000000p+0}, /* 0 */
    {0x1.8f8b83c69a60bp-3, 0x1.f6297cff75cb0p-1}, /* 1 */
    {0x1.87de2a6aea963p-2, 0x1.d906bcf328d46p-1}, /* 2 */
    {0x1.1c73b39ae68c8p-1, 0x1.a9b66290ea1a3p-1}, /* 3 */
    {0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bcdp-1}, /* 4 */
    {0x1.a9b66290ea1a3p-1, 0x1.1c73b39ae68c8p-1}, /* 5 */
    {0x1.d906bcf328d46p-1, 0x1.87de2a6aea963p-2}, /* 6 */
    {0x1.f6297cff75cb0p-1, 0x1.8f8b83c69a60bp-3}, /* 7 */
    {0x1.0000000000000p+0, 0x0.0p+0}, /* 8 */
    {0x1.f6297cff75cb0p-1, -0x1.8f8b83c69a60bp-3}, /* 9 */
    {0x1.d906bcf328d46p-1, -0x1.87de2a6aea963p-2}, /* 10 */
    {0x1.a9b66290ea1a3p-1, -0x1.1c73b39ae68c8p-1}, /* 11 */
    {0x1.6a09e667f3bcdp-1, -0x1.6a09e667f3bcdp-1}, /* 12 */
    {0x1.1c73b39ae68c8p-1, -0x1.a9b66290ea1a3p-1}, /* 13 */
    {0x1.87de2a6aea963p-2, -0x1.d906bcf328d46p-1}, /* 14 */
    {0x1.8f8b83c69a60bp-3, -0x1.f6297cff75cb0p-1}, /* 15 */
    {0x0.0p+0, -0x1.0000000000000p+0}, /* 16 */
    {-0x1.8f8b83c69a60bp-3, -0x1.f6297cff75cb0p-1}, /* 17 */
    {-0x1.87de2a6aea963p-2, -0x1.d906bcf328d46p-1}, /* 18 */
    {-0x1.1c73b39ae68c8p-1, -0x1.a9b66290ea1a3p-1}, /* 19 */
    {-0x1.6a09e667f3bcdp-1, -0x1.6a09e667f3bcdp-1}, /* 20 */
    {-0x1.a9b66290ea1a3p-1, -0x1.1c73b39ae68c8p-1}, /* 21 */
    {-0x1.d906bcf328d46p-1, -0x1.87de2a6aea963p-2}, /* 22 */
    {-0x1.f6297cff75cb0p-1, -0x1.8f8b83c69a60bp-3}, /* 23 */
    {-0x1.0000000000000p+0, 0x0.0p+0}, /* 24 */
    {-0x1.f6297cff75cb0p-1, 0x1.8f8b83c69a60bp-3}, /* 25 */
    {-0x1.d906bcf328d46p-1, 0x1.87de2a6aea963p-2}, /* 26 */
    {-0x1.a9b66290ea1a3p-1, 0x1.1c73b39ae68c8p-1}, /* 27 */
    {-0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bcdp-1}, /* 28 */
    {-0x1.1c73b39ae68c8p-1, 0x1.a9b66290ea1a3p-1}, /* 29 */
    {-0x1.87de2a6aea963p-2, 0x1.d906bcf328d46p-1}, /* 30 */
    {-0x1.8f8b83c69a60bp-3, 0x1.f6297cff75cb0p-1}, /* 31 */
};

const double sr_features_atan_tab_[33][8] = {
    {0x0.0p+0, 0x1.0000000000000p+0, 0x0.0p+0, -0x1.55555555551c7p-2,
     0x0.0p+0, 0x1.99999919a30d7p-3, 0x0.0p+0, -0x1.247cf5095a941p-3}, /* 0/32 */
    {0x1.ffd55bba97624p-6, 0x1.ff801ff801ff8p-1, -0x1.ff005fe0021bcp-6, -0x1.535694c03a36ep-2,
     0x1.fd81bc9a04dd1p-6, 0x1.93a0934cb499fp-3, -0x1.fb1b850f3a5cep-6, -0x1.1c86055f64f8ap-3}, /* 1/32 */
    {0x1.ff55bb72cfdeap-5, 0x1.fe01fe01fe020p-1, -0x1.fc05f809ec83dp-5, -0x1.4d69303ba6fe6p-2,
     0x1.f61bc21219bafp-5, 0x1.82084bbeec280p-3, -0x1.ed6bfc9fbccd6p-5, -0x1.0566906daec4ep-3}, /* 2/32 */
    {0x1.7ee182602f10ep-4, 0x1.fb8a096acfaccp-1, -0x1.7956846630885p-4, -0x1.43b8f2037a75fp-2,
     0x1.6f8855ebf7b05p-4, 0x1.65c1f38a65641p-3, -0x1.618c4eb59e7d8p-4, -0x1.c222c6d2539e9p-4}, /* 3/32 */
    {0x1.fd5ba9aac2f6ep-4, 0x1.f81f81f81f81fp-1, -0x1.f05e09d0d5c41p-4, -0x1.368c3aa76d644p-2,
     0x1.d9b16940d562ep-4, 0x1.404898d0c8ff0p-3, -0x1.ba236bec88740p-4, -0x1.651727bb1d5aep-4}, /* 4/32 */
    {0x1.3d6eee8c6626cp-3, 0x1.f3cc435b0713cp-1, -0x1.30eddb7d132ffp-3, -0x1.264053fd626c5p-2,
     0x1.1b795d7ba1895p-3, 0x1.1381bbbc954b0p-3, -0x1.fcd1011913541p-4, -0x1.f622e7aad9637p-5}, /* 5/32 */
    {0x1.7b97b4bce5b02p-3, 0x1.ee9c7f8458e02p-1, -0x1.665c226d6676ap-3, -0x1.1344bb737eb50p-2,
     0x1.42aca7a3a3a69p-3, 0x1.c32d8f9779058p-4, -0x1.13cdebfb9e0e5p-3, -0x1.17fd613c281b0p-5}, /* 6/32 */
    {0x1.b90d7529260a2p-3, 0x1.e89e6b5ccf172p-1, -0x1.980467f798b61p-3, -0x1.fc2b8650d4380p-3,
     0x1.61d22c5c1335dp-3, 0x1.59979a8ac8badp-4, -0x1.1d20c83dc8ebbp-3, -0x1.f7d55e1a5a77cp-8}, /* 7/32 */
    {0x1.f5b75f92c80ddp-3, 0x1.e1e1e1e1e1e1ep-1, -0x1.c5894d10d1b11p-3, -0x1.ce6de0253ec22p-3,
     0x1.78a39fa541b9dp-3, 0x1.dd5f28a6f19d4p-5, -0x1.1b08742fa71ffp-3, 0x1.0f5d4f02a3f68p-6}, /* 8/32 */
    {0x1.18bf5a30bf178p-2, 0x1.da7801da7801ep-1, -0x1.eea659814a4bbp-3, -0x1.9e5aef76fbf2bp-3,
     0x1.872ffd30df7bap-3, 0x1.0d08bab6afa42p-5, -0x1.0ed0f7a302383p-3, 0x1.31cf4f56c24eep-5}, /* 9/32 */
    {0x1.362773707ebccp-2, 0x1.d272ca3fc5b1ap-1, -0x1.0997e8aec8f0bp-2, -0x1.6cf6666d5e334p-3,
     0x1.8dd1e861484c5p-3, 0x1.2483bdea11639p-7, -0x1.f478cd8e5960fp-4, 0x1.b8c4f454d773cp-5}, /* 10/32 */
    {0x1.530ad9951cd4ap-2, 0x1.c9e4b91ff8d87p-1, -0x1.1988d432f4f58p-2, -0x1.3b34934040270p-3,
     0x1.8d22991c32736p-3, -0x1.a34641936347ep-7, -0x1.bea09fe356605p-4, 0x1.0cc3ae268343ap-4}, /* 11/32 */
    {0x1.6f61941e4def1p-2, 0x1.c0e070381c0e0p-1, -0x1.2726dd135bc62p-2, -0x1.09f37b38ce827p-3,
     0x1.85eacd4aee156p-3, -0x1.04d6959cf410ap-5, -0x1.804a9dc6de1c2p-4, 0x1.2a2888791ae4bp-4}, /* 12/32 */
    {0x1.8b24d394a1b25p-2, 0x1.b77861d9cdc98p-1, -0x1.327cb9d57b802p-2, -0x1.b3ebc8761e76cp-4,
     0x1.79132795e85dfp-3, -0x1.8882836a36010p-5, -0x1.3d7aef5742943p-4, 0x1.3600f4055e8cbp-4}, /* 13/32 */
    {0x1.a64eec3cc23fdp-2, 0x1.adbe87f94905ep-1, -0x1.3b9d8eab54d76p-2, -0x1.57c09645aab2bp-4,
     0x1.679531997a80fp-3, -0x1.f2d8be3d689e7p-5, -0x1.f3920d57fdf1dp-5, 0x1.32ae8608b4e26p-4}, /* 14/32 */
    {0x1.c0db4c94ec9f0p-2, 0x1.a3c4268881899p-1, -0x1.42a378d380c96p-2, -0x1.006f45a37120ep-4,
     0x1.526defa5b652bp-3, -0x1.220d25d96eeffp-4, -0x1.706b7f48dc838p-5, 0x1.2320a8b844ce2p-4}, /* 15/32 */
    {0x1.dac670561bb4fp-2, 0x1.999999999999ap-1, -0x1.47ae147ae1b86p-2, -0x1.5d867c3ed0d7cp-5,
     0x1.3a92a34bc09a5p-3, -0x1.3ec4608267655p-4, -0x1.ec5a0e6bf59a9p-6, 0x1.0a79e9fc6ecb7p-4}, /* 16/32 */
    {0x1.f40dd0b541418p-2, 0x1.8f4e2f2efd135p-1, -0x1.4ae10df24bb03p-2, -0x1.8d31fd7368dadp-6,
     0x1.20e80bc75d12ap-3, -0x1.5092721377cbbp-4, -0x1.104a1492ee385p-6, 0x1.d78c499c10fdep-5}, /* 17/32 */
    {0x1.0657e94db30d0p-1, 0x1.84f00c2780614p-1, -0x1.4c62cb562cedbp-2, -0x1.e6495b3a4f20dp-8,
     0x1.063c2fcfde2dfp-3, -0x1.58b78449411e3p-4, -0x1.42defa7c9c81cp-8, 0x1.938a147986660p-5}, /* 18/32 */
    {0x1.1255d9bfbd2a9p-1, 0x1.7a8c1b5b1ffa1p-1, -0x1.4c5b37feade6cp-2, 0x1.fcb3101e4fc9ep-8,
     0x1.d68510465cce0p-4, -0x1.5896c542f3f15p-4, 0x1.421794735344ap-8, 0x1.4d92319e1ee99p-5}, /* 19/32 */
    {0x1.1e00babdefeb4p-1, 0x1.702e05c0b8170p-1, -0x1.4af2b782162c4p-2, 0x1.5d0b7e9e4c9c1p-6,
     0x1.a1247d4c37b7ep-4, -0x1.519e112827421p-4, 0x1.a6d449b191a99p-7, 0x1.095149d4d97f4p-5}, /* 20/32 */
    {0x1.2958e59308e31p-1, 0x1.65e032538713cp-1, -0x1.485142f6d4d14p-2, 0x1.1049793871371p-5,
     0x1.6d4c4494d6002p-4, -0x1.4532a80221cb0p-4, 0x1.3954e17aa0e59p-6, 0x1.92f4ea3034607p-6}, /* 21/32 */
    {0x1.345f01cce37bbp-1, 0x1.5babcc647fa91p-1, -0x1.449db09428d94p-2, 0x1.655caac4d0aeep-5,
     0x1.3bbbd31a8b689p-4, -0x1.34a2f9a43a575p-4, 0x1.84a0faea46992p-6, 0x1.1fb4bce4eef9cp-6}, /* 22/32 */
    {0x1.3f13fb89e96f4p-1, 0x1.5198cf0ab6f99p-1, -0x1.3ffd23da05fc7p-2, 0x1.ae63f4c5d5222p-5,
     0x1.0d00c225f5296p-4, -0x1.211d2654c3275p-4, 0x1.b8461ad1f6a1bp-6, 0x1.75db985a0cdcdp-7}, /* 23/32 */
    {0x1.4978fa3269ee1p-1, 0x1.47ae147ae147bp-1, -0x1.3a92a30553740p-2, 0x1.ec21b514da3c3p-5,
     0x1.c2f8b950aeb57p-5, -0x1.0ba990cfbdd7cp-4, 0x1.d789d34a11552p-6, 0x1.95a4e1c12b076p-8}, /* 24/32 */
    {0x1.538f57b89061fp-1, 0x1.3df1682b78014p-1, -0x1.347ecdb5be6d6p-2, 0x1.0fb5da3a12892p-4,
     0x1.72d372054cd2fp-5, -0x1.ea517dcba2977p-5, 0x1.e5c175f5ec087p-6, 0x1.efa0af4f16ee5p-10}, /* 25/32 */
    {0x1.5d58987169b18p-1, 0x1.34679ace01346p-1, -0x1.2ddfb039140bap-2, 0x1.2491307b47486p-4,
     0x1.29c7e5352c7ccp-5, -0x1.bca7826382668p-5, 0x1.e6242c4febaa4p-6, -0x1.93b96adb3026bp-10}, /* 26/32 */
    {0x1.66d663923e087p-1, 0x1.2b14974aea886p-1, -0x1.26d0aed655973p-2, 0x1.3514c8be13dbfp-4,
     0x1.cfb0b3bb9670cp-6, -0x1.8f7ccf99e7121p-5, 0x1.dbaba8a3591ffp-6, -0x1.121280c238d3bp-8}, /* 27/32 */
    {0x1.700a7c5784634p-1, 0x1.21fb78121fb78p-1, -0x1.1f6a8499e4a35p-2, 0x1.41b15e5ded3c0p-4,
     0x1.59bc949000886p-6, -0x1.63b5445769652p-5, 0x1.c90124ca671a9p-6, -0x1.91b2424f03873p-8}, /* 28/32 */
    {0x1.78f6bbd5d315ep-1, 0x1.191e9c35424cap-1, -0x1.17c35177d9ba3p-2, 0x1.4ad44145006e5p-4,
     0x1.e25170650ad48p-7, -0x1.39f90ae9f5101p-5, 0x1.b0742de35cc99p-6, -0x1.ea594d6125f4ep-8}, /* 29/32 */
    {0x1.819d0b7158a4dp-1, 0x1.107fbbe011080p-1, -0x1.0feeb40895074p-2, 0x1.50e5afb912bd3p-4,
     0x1.2a7c28ac9c269p-7, -0x1.12bd24ef49ee3p-5, 0x1.93f8d0f5dc73fp-6, -0x1.113f6c10b57b0p-7}, /* 30/32 */
    {0x1.89ff5ff57f1f8p-1, 0x1.081ffbdf80108p-1, -0x1.07fdeba010972p-2, 0x1.5447b0136eb42p-4,
     0x1.149fc5acfa4efp-8, -0x1.dc97c01b47733p-6, 0x1.752afea974412p-6, -0x1.201c026c7ea97p-7}, /* 31/32 */
    {0x1.921fb54442d18p-1, 0x1.0000000000000p-1, -0x1.0000000000000p-2, 0x1.55555555558e4p-4,
     0x1.cccccc50cccb8p-44, -0x1.999999e0b9511p-6, 0x1.555554c88888bp-6, -0x1.24840fc108106p-7}, /* 32/32 */
};

const double sr_features_atan2_off_[8] = {0.0, SR_FEATURES_PI_2_, SR_FEATURES_PI_,
                                         SR_FEATURES_PI_2_, -0.0, -SR_FEATURES_PI_2_,
                                         -SR_FEATURES_PI_, -SR_FEATURES_PI_2_};

const double sr_features_atan2_mul_[8] = {1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0};

const double sr_features_sign_of_[2] = {1.0, -1.0};

int32_t sr_features_count(int32_t kind)
{
    if (kind == SR_FEATURES_REACH)
        return SR_FEATURES_REACH_N;
    if (kind >= SR_FEATURES_PLANNED_GOTO_POSE && sr_tf_lead_of(kind) >= 0.0)
        return SR_FEATURES_PLANNED_N;
    return sr_tf_lead_of(kind) >= 0.0 ? SR_FEATURES_P2P_N : 0;
}

int32_t sr_features_n_params(int32_t kind)
{
    if (kind == SR_FEATURES_REACH)
        return SR_FEATURES_REACH_N_PARAMS;
    return sr_tf_lead_of(kind) >= 0.0 ? SR_FEATURES_P2P_N_PARAMS : 0;
}

const char *sr_features_name(int32_t kind)
{
    switch (kind) {
    case SR_FEATURES_POSE_TO_POSE: return "pose_to_pose";
    case SR_FEATURES_LEAD_POSE_50CM: return "lead_pose_50cm";
    case SR_FEATURES_LEAD_POSE_30CM: return "lead_pose_30cm";
    case SR_FEATURES_REACH: return "reach";
    case SR_FEATURES_PLANNED_GOTO_POSE: return "planned_goto_pose";
    case SR_FEATURES_PLANNED_APPROACH_BALL: return "planned_approach_ball";
    case SR_FEATURES_PLANNED_DRIBBLE_BALL: return "planned_dribble_ball";
    default: return "unknown";
    }
}

sr_status sr_features_compute(int32_t kind, const double *params, int32_t n_params,
                              double out[SR_FEATURES_MAX])
{
    return sr_tf_compute(kind, params, n_params, out);
}

double sr_features_wrap(double a)
{
    return sr_tf_wrap(a);
}
