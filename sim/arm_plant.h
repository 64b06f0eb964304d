/* The arm plant: the arm world in the plant loop (plant_loop.h), behind the LCM protocol of
 * docs/protocol.md ("The arm"). Consumes SR_SIM_CTRL_ARM (arm_ctrl_t) and SR_CMD_ARM
 * (arm_cmd_t), publishes SR_STATE_ARM (arm_state_t) and SR_SIM_STATUS_ARM (sim_status_t),
 * each name followed by the configured suffix. Lock-step or real time, with the soccer
 * plant's rules; its safe stop holds the arm (the servos' stop) instead of zero torque. */
#ifndef SIM_ARM_PLANT_H
#define SIM_ARM_PLANT_H

#include "arm_world.h"
#include "plant_loop.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NULL on failure (LCM could not be opened, or the suffix is longer than
 * SIM_PLANT_MAX_SUFFIX). The sim_plant_* functions of plant_loop.h run it. */
sim_plant *sim_arm_plant_create(const sim_plant_config *cfg);

/* The current world: NULL before the first reset, or if plant is not an arm plant. */
const sim_arm *sim_arm_plant_world(const sim_plant *plant);

#ifdef __cplusplus
}
#endif
#endif
