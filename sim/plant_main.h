/* The command line both plant executables share (main.c: sr_sim, arm_main.c: sr_sim_arm):
 * the options into a sim_plant_config, SIGINT and SIGTERM, run until OP_QUIT. */
#ifndef SIM_PLANT_MAIN_H
#define SIM_PLANT_MAIN_H

#include "plant_loop.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sim_plant_program {
    const char *name;  /* the executable's name, in its messages */
    const char *usage; /* the --help text: the options, the channels the suffix applies to */
    sim_plant *(*create)(const sim_plant_config *cfg);
    /* --robot NAME into sim_plant_config.robot (0: unknown name); NULL: no such option */
    int (*robot_from_name)(const char *name);
} sim_plant_program;

/* Parses [--robot NAME] [--lcm URL] [--lcm-state URL] [--lcm-cmd URL] [--suffix S] [--quiet]
 * [--help], creates the plant and runs it until OP_QUIT, SIGINT or SIGTERM. Returns main's
 * exit status: 0, 1 when the plant cannot start or LCM fails, 2 on an unknown argument or
 * robot. */
int sim_plant_main(int argc, char **argv, const sim_plant_program *program);

#ifdef __cplusplus
}
#endif
#endif
