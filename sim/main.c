/* sr_sim: the soccer simulator as an LCM plant (docs/simulator.md, docs/protocol.md).
 *
 *   sr_sim [--robot NAME] [--lcm URL] [--lcm-state URL] [--lcm-cmd URL] [--suffix S] [--quiet]
 *
 * Runs until OP_QUIT on SR_SIM_CTRL<S>, SIGINT or SIGTERM. */
#include "plant.h"
#include "plant_main.h"

int main(int argc, char **argv)
{
    static const sim_plant_program program = {
        "sr_sim",
        "usage: sr_sim [--robot NAME] [--lcm URL] [--lcm-state URL] [--lcm-cmd URL]\n"
        "              [--suffix S] [--quiet]\n"
        "  --robot NAME the soccer robot simulated: roller (default: a driven roller holds\n"
        "               the ball) or guide (the paper's robot: a passive concave ball guide)\n"
        "  --lcm URL    LCM provider (default: LCM's default udpm URL)\n"
        "  --lcm-state URL  publish SR_STATE there instead (default: --lcm)\n"
        "  --lcm-cmd URL    receive SR_CMD there instead (default: --lcm)\n"
        "  --suffix S   appended to every channel name (SR_SIM_CTRL, SR_CMD, SR_STATE,\n"
        "               SR_SIM_STATUS), so several simulators share one network\n"
        "  --quiet      no log lines on stderr\n",
        sim_plant_create,
        sim_soccer_robot_from_name,
    };
    return sim_plant_main(argc, argv, &program);
}
