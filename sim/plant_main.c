/* The plant executables' command line (see plant_main.h). */
#include "plant_main.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <sys/prctl.h>

static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
}

int sim_plant_main(int argc, char **argv, const sim_plant_program *program)
{
    const char *name = program->name;
    sim_plant_config cfg;
    memset(&cfg, 0, sizeof cfg);
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--lcm") == 0 && i + 1 < argc) {
            cfg.lcm_url = argv[++i];
        } else if (strcmp(argv[i], "--lcm-state") == 0 && i + 1 < argc) {
            cfg.lcm_state_url = argv[++i];
        } else if (strcmp(argv[i], "--lcm-cmd") == 0 && i + 1 < argc) {
            cfg.lcm_cmd_url = argv[++i];
        } else if (strcmp(argv[i], "--suffix") == 0 && i + 1 < argc) {
            cfg.suffix = argv[++i];
        } else if (program->robot_from_name && strcmp(argv[i], "--robot") == 0 &&
                   i + 1 < argc) {
            cfg.robot = program->robot_from_name(argv[++i]);
            if (!cfg.robot) {
                fprintf(stderr, "%s: unknown robot '%s'\n", name, argv[i]);
                fputs(program->usage, stderr);
                return 2;
            }
        } else if (strcmp(argv[i], "--quiet") == 0) {
            cfg.quiet = 1;
        } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(program->usage, stdout);
            return 0;
        } else {
            fprintf(stderr, "%s: unknown argument '%s'\n", name, argv[i]);
            fputs(program->usage, stderr);
            return 2;
        }
    }

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    /* Never outlive the parent (the session, a harness): its death is a SIGTERM, which
     * ends the loop below. A parent gone before the request took effect is seen here. */
    const pid_t parent = getppid();
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) {
        fprintf(stderr, "%s: the parent is gone (or PR_SET_PDEATHSIG failed)\n", name);
        return 1;
    }

    sim_plant *plant = program->create(&cfg);
    if (!plant) {
        fprintf(stderr,
                "%s: cannot start (LCM URLs '%s', state '%s', cmd '%s'; suffix at most %d "
                "chars)\n",
                name, cfg.lcm_url ? cfg.lcm_url : "default",
                cfg.lcm_state_url ? cfg.lcm_state_url : "same",
                cfg.lcm_cmd_url ? cfg.lcm_cmd_url : "same", SIM_PLANT_MAX_SUFFIX);
        return 1;
    }
    if (!cfg.quiet)
        fprintf(stderr, "%s: ready (suffix '%s')\n", name, cfg.suffix ? cfg.suffix : "");
    int rc = sim_plant_run(plant, &stop_requested);
    sim_plant_destroy(plant);
    return rc == 0 ? 0 : 1;
}
