/* The soccer plant: the soccer world in the plant loop (plant_loop.h), behind the LCM
 * protocol of docs/protocol.md. Consumes SR_SIM_CTRL (sim_ctrl_t) and SR_CMD (cmd_t),
 * publishes SR_STATE (state_t) and SR_SIM_STATUS (sim_status_t), each name followed by the
 * configured suffix. Lock-step or real time; plant-profile perturbations (sensor noise,
 * actuation delay, wheel slip, ball friction). */
#ifndef SIM_PLANT_H
#define SIM_PLANT_H

#include "plant_loop.h"
#include "soccer_world.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SIM_PLANT_MAX_DELAY 100      /* largest actuation_delay [ticks] */
#define SIM_PLANT_MAX_SENSOR_NOISE 1.0 /* largest sensor_noise std-dev [m, rad] */

/* NULL on failure (LCM could not be opened, or the suffix is too long). The sim_plant_*
 * functions of plant_loop.h run it. */
sim_plant *sim_plant_create(const sim_plant_config *cfg);

/* The current world: NULL before the first reset, or if plant is not a soccer plant. */
const sim_soccer *sim_plant_world(const sim_plant *plant);

#ifdef __cplusplus
}
#endif
#endif
