/* sr_sim_arm: the arm simulator as an LCM plant (docs/simulator.md, docs/protocol.md).
 *
 *   sr_sim_arm [--lcm URL] [--lcm-state URL] [--lcm-cmd URL] [--suffix S] [--quiet]
 *
 * Runs until OP_QUIT on SR_SIM_CTRL_ARM<S>, SIGINT or SIGTERM. */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "arm_plant.h"

static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
}

static void usage(FILE *out)
{
    fprintf(out,
            "usage: sr_sim_arm [--lcm URL] [--lcm-state URL] [--lcm-cmd URL] [--suffix S] "
            "[--quiet]\n"
            "  --lcm URL    LCM provider (default: LCM's default udpm URL)\n"
            "  --lcm-state URL  publish SR_STATE_ARM there instead (default: --lcm)\n"
            "  --lcm-cmd URL    receive SR_CMD_ARM there instead (default: --lcm)\n"
            "  --suffix S   appended to every channel name (SR_SIM_CTRL_ARM, SR_CMD_ARM,\n"
            "               SR_STATE_ARM, SR_SIM_STATUS_ARM), so several simulators share one\n"
            "               network\n"
            "  --quiet      no log lines on stderr\n");
}

int main(int argc, char **argv)
{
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
        } else if (strcmp(argv[i], "--quiet") == 0) {
            cfg.quiet = 1;
        } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        } else {
            fprintf(stderr, "sr_sim_arm: unknown argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    sim_arm_plant *plant = sim_arm_plant_create(&cfg);
    if (!plant) {
        fprintf(stderr,
                "sr_sim_arm: cannot start (LCM URLs '%s', state '%s', cmd '%s'; suffix at "
                "most %d chars)\n",
                cfg.lcm_url ? cfg.lcm_url : "default",
                cfg.lcm_state_url ? cfg.lcm_state_url : "same",
                cfg.lcm_cmd_url ? cfg.lcm_cmd_url : "same", SIM_PLANT_MAX_SUFFIX);
        return 1;
    }
    if (!cfg.quiet)
        fprintf(stderr, "sr_sim_arm: ready (suffix '%s')\n", cfg.suffix ? cfg.suffix : "");
    int rc = sim_arm_plant_run(plant, &stop_requested);
    sim_arm_plant_destroy(plant);
    return rc == 0 ? 0 : 1;
}
