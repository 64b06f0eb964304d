/* sr_sim_arm: the arm simulator as an LCM plant (docs/simulator.md, docs/protocol.md).
 *
 *   sr_sim_arm [--lcm URL] [--lcm-state URL] [--lcm-cmd URL] [--suffix S] [--quiet]
 *
 * Runs until OP_QUIT on SR_SIM_CTRL_ARM<S>, SIGINT or SIGTERM. */
#include "arm_plant.h"
#include "plant_main.h"

int main(int argc, char **argv)
{
    static const sim_plant_program program = {
        "sr_sim_arm",
        "usage: sr_sim_arm [--lcm URL] [--lcm-state URL] [--lcm-cmd URL] [--suffix S] "
        "[--quiet]\n"
        "  --lcm URL    LCM provider (default: LCM's default udpm URL)\n"
        "  --lcm-state URL  publish SR_STATE_ARM there instead (default: --lcm)\n"
        "  --lcm-cmd URL    receive SR_CMD_ARM there instead (default: --lcm)\n"
        "  --suffix S   appended to every channel name (SR_SIM_CTRL_ARM, SR_CMD_ARM,\n"
        "               SR_STATE_ARM, SR_SIM_STATUS_ARM), so several simulators share one\n"
        "               network\n"
        "  --quiet      no log lines on stderr\n",
        sim_arm_plant_create,
        NULL, /* one arm: no --robot */
    };
    return sim_plant_main(argc, argv, &program);
}
