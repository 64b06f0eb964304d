/* limits: sr/limits.h. One X-macro list makes the names and the values, so the two cannot
 * drift apart; the configured values come from the same defaults the runtime starts with. */
#include "sr/limits.h"

#include <stddef.h>
#include <string.h>

#include "sr/actions.h"
#include "sr/chain.h"
#include "sr/config.h"
#include "sr/features.h"
#include "sr/model.h"
#include "sr/plan.h"
#include "sr/reach.h"

/* X(name, value): value may read cfg (sr_config_default) and reach (sr_reach_config_default);
 * both joints of the arm have the same reach defaults, the pan's stand for them. */
#define SR_LIMITS(X)                                                \
    X(max_actions, SR_MAX_ACTIONS)                                  \
    X(max_params_per_action, SR_MAX_PARAMS_PER_ACTION)              \
    X(max_free_params, SR_MAX_FREE_PARAMS)                          \
    X(plan_abi, SR_PLAN_ABI)                                        \
    X(plan_max_symbols, SR_PLAN_MAX_SYMBOLS)                        \
    X(plan_max_steps, SR_PLAN_MAX_STEPS)                            \
    X(plan_max_args, SR_PLAN_MAX_ARGS)                              \
    X(plan_max_links, SR_PLAN_MAX_LINKS)                            \
    X(plan_max_ranges, SR_PLAN_MAX_RANGES)                          \
    X(plan_max_shared, SR_PLAN_MAX_SHARED)                          \
    X(plan_n_coords, SR_PLAN_N_COORDS)                              \
    X(plan_src_measured, SR_PLAN_SRC_MEASURED)                      \
    X(plan_src_arg, SR_PLAN_SRC_ARG)                                \
    X(plan_src_free, SR_PLAN_SRC_FREE)                              \
    X(plan_src_const, SR_PLAN_SRC_CONST)                            \
    X(model_abi, SR_MODEL_ABI)                                      \
    X(model_max_types, SR_MODEL_MAX_TYPES)                          \
    X(model_leaf, SR_MODEL_LEAF)                                    \
    X(model_nan_duration, SR_MODEL_NAN_DURATION)                    \
    X(model_registry_size, sizeof(sr_model_registry_t))             \
    X(features_max, SR_FEATURES_MAX)                                \
    X(actions_n_params, SR_ACTIONS_N_PARAMS)                        \
    X(actions_n_start, SR_ACTIONS_N_START)                          \
    X(action_goto_pose, SR_ACTIONS_GOTO_POSE)                       \
    X(action_approach_ball, SR_ACTIONS_APPROACH_BALL)               \
    X(action_dribble_ball, SR_ACTIONS_DRIBBLE_BALL)                 \
    X(action_reach, SR_ACTIONS_REACH)                               \
    X(robot_roller, SR_ROBOT_ROLLER)                                \
    X(robot_guide, SR_ROBOT_GUIDE)                                  \
    X(chain_mode_default, SR_CHAIN_MODE_DEFAULT)                    \
    X(chain_mode_greedy, SR_CHAIN_MODE_GREEDY)                      \
    X(chain_mode_refined, SR_CHAIN_MODE_REFINED)                    \
    X(control_period, cfg.dt)                                       \
    X(action_time_limit, cfg.action_time_limit)                     \
    X(guide_action_time_limit, SR_GUIDE_ACTION_TIME_LIMIT_S)        \
    X(dribbler_offset, SR_DRIBBLER_OFFSET)                          \
    X(ball_radius, SR_BALL_RADIUS)                                  \
    X(robot_v_max, cfg.robot.v_max)                                 \
    X(robot_accel_max, cfg.robot.accel_max)                         \
    X(robot_decel_max, cfg.robot.decel_max)                         \
    X(robot_omega_max, cfg.robot.omega_max)                         \
    X(robot_alpha_max, cfg.robot.alpha_max)                         \
    X(tol_pos, cfg.tol.pos)                                         \
    X(tol_phi, cfg.tol.phi)                                         \
    X(tol_v, cfg.tol.v)                                             \
    X(reach_v_max, reach.v_max[SR_REACH_PAN])                       \
    X(reach_accel, reach.accel[SR_REACH_PAN])                       \
    X(reach_v_cruise, reach.v_cruise[SR_REACH_PAN])                 \
    X(reach_tol_v, reach.tol_v)

#define SR_LIMIT_NAME(n, v) #n,
#define SR_LIMIT_VALUE(n, v) (double)(v),

static const char *const names[] = {SR_LIMITS(SR_LIMIT_NAME)};
#define N_LIMITS ((int32_t)(sizeof names / sizeof names[0]))

int32_t sr_limit_count(void)
{
    return N_LIMITS;
}

const char *sr_limit_name(int32_t i)
{
    return i >= 0 && i < N_LIMITS ? names[i] : NULL;
}

sr_status sr_limit(const char *name, double *value)
{
    if (name == NULL || value == NULL)
        return SR_E_ARG;
    sr_config_t cfg;
    sr_reach_config_t reach;
    if (sr_config_default(&cfg) != SR_OK || sr_reach_config_default(&reach) != SR_OK)
        return SR_E_CONFIG;
    const double values[] = {SR_LIMITS(SR_LIMIT_VALUE)};
    _Static_assert(sizeof values / sizeof values[0] == sizeof names / sizeof names[0],
                   "one value per name");
    for (int32_t i = 0; i < N_LIMITS; ++i) {
        if (strcmp(name, names[i]) == 0) {
            *value = values[i];
            return SR_OK;
        }
    }
    return SR_E_ARG;
}
