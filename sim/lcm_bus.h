/* The plant loop's LCM plumbing (plant_loop.c): the set of instances for the control bus,
 * the state and the command channels, the wait on them, the wall clock. */
#ifndef SIM_LCM_BUS_H
#define SIM_LCM_BUS_H

#include <lcm/lcm.h>

#ifdef __cplusplus
extern "C" {
#endif

/* CLOCK_MONOTONIC [s]; ctx is unused (the signature of an injected clock). */
double sim_monotonic_now(void *ctx);

/* Opens the instance of url (NULL: LCM's default) and, for a state or command URL that is
 * neither absent nor equal to url (or, for the command URL, to the state URL), an instance of
 * its own; else *state / *cmd share one. Returns 0, or -1 with nothing left open. */
int sim_lcm_bus_open(const char *url, const char *state_url, const char *cmd_url,
                     lcm_t **bus, lcm_t **state, lcm_t **cmd);

/* Closes what sim_lcm_bus_open opened (each instance once; NULL pointers are skipped). */
void sim_lcm_bus_close(lcm_t *bus, lcm_t *state, lcm_t *cmd);

/* Waits up to wait_s for a message on bus or (if another instance) cmd and handles what is
 * ready, bus first (a reset before the commands of its epoch). Never listens on a
 * publish-only state instance: its fd would open a receive socket. 0, or -1 on an LCM
 * error. */
int sim_lcm_bus_wait(lcm_t *bus, lcm_t *cmd, double wait_s);

#ifdef __cplusplus
}
#endif
#endif
