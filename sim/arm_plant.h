/* The arm plant loop: the arm world behind the LCM protocol of docs/protocol.md ("The arm").
 * Consumes SR_SIM_CTRL_ARM (arm_ctrl_t) and SR_CMD_ARM (arm_cmd_t), publishes SR_STATE_ARM
 * (arm_state_t) and SR_SIM_STATUS_ARM (sim_status_t), each name followed by the configured
 * suffix. Lock-step or real time, with the same semantics as the soccer plant (plant.h);
 * its configuration and counters are the soccer plant's types. */
#ifndef SIM_ARM_PLANT_H
#define SIM_ARM_PLANT_H

#include <signal.h>
#include <stdint.h>

#include <lcm/lcm.h>

#include "arm_world.h"
#include "plant.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sim_arm_plant sim_arm_plant;

/* NULL on failure (LCM could not be opened, or the suffix is longer than
 * SIM_PLANT_MAX_SUFFIX). */
sim_arm_plant *sim_arm_plant_create(const sim_plant_config *cfg);
void sim_arm_plant_destroy(sim_arm_plant *plant);

/* The LCM instances, as sim_plant_lcm / sim_plant_state_lcm / sim_plant_cmd_lcm. */
lcm_t *sim_arm_plant_lcm(sim_arm_plant *plant);
lcm_t *sim_arm_plant_state_lcm(sim_arm_plant *plant);
lcm_t *sim_arm_plant_cmd_lcm(sim_arm_plant *plant);

/* Waits up to timeout_s for one message and handles it, then does whatever is due (a
 * real-time tick, the 1 Hz status). 1 while running, 0 after OP_QUIT, negative on an LCM
 * error. */
int sim_arm_plant_spin(sim_arm_plant *plant, double timeout_s);

/* Spins until OP_QUIT or until *stop becomes non-zero (a signal handler sets it). */
int sim_arm_plant_run(sim_arm_plant *plant, volatile sig_atomic_t *stop);

void sim_arm_plant_get_counters(const sim_arm_plant *plant, sim_plant_counters *out);

/* The current world (NULL before the first reset) and episode. */
const sim_arm *sim_arm_plant_world(const sim_arm_plant *plant);
int32_t sim_arm_plant_epoch(const sim_arm_plant *plant);
int sim_arm_plant_paused(const sim_arm_plant *plant);

#ifdef __cplusplus
}
#endif
#endif
