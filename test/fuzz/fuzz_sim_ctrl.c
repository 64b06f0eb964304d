/* libFuzzer target: bytes from SR_SIM_CTRL (SR_SIM_CTRL_ARM with -DFUZZ_ARM), as the
 * simulator takes them: its own decoder (plant.c's soccer_decode_ctrl, arm_plant.c's
 * arm_decode_ctrl, included here to reach the static functions) and, for OP_RESET, its
 * validation and the reset of a world made once (the ODE world is linked: the validation
 * asks it for its parameters). The same bytes go to the command decoder too. Invariants:
 * a refused reset always has a reason (the one that reaches the CLI); an accepted reset
 * leaves a finite state; a command that decodes is finite. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#ifdef FUZZ_ARM
#include "arm_plant.c"
#else
#include "plant.c"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check(int ok)
{
    if (!ok)
        __builtin_trap();
}

#ifdef FUZZ_ARM
static arm_plant plant;
#define DOMAIN arm_domain
#else
static soccer_plant plant;
#define DOMAIN soccer_domain
#endif
static int have_world;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!have_world) {
        static const sim_plant_config cfg = {0};   /* soccer: the roller robot */
        check(DOMAIN.init(&plant, &cfg) == 0);
        have_world = 1;
    }
    if (size > UINT32_MAX)
        return 0;
    sim_plant_ctrl c;
    if (DOMAIN.decode_ctrl(&plant, data, (uint32_t)size, &c) == 0 && c.op == SIM_PLANT_OP_RESET) {
        const char *why = NULL;
        const int rc = DOMAIN.reset(&plant, &why);
        check(rc == 0 || (rc > 0 && why != NULL && why[0] != '\0'));
        if (rc == 0) {
#ifdef FUZZ_ARM
            sim_arm_state s;
            sim_arm_get_state(plant.world, &s);
            for (int i = 0; i < SIM_ARM_N_JOINTS; ++i)
                check(isfinite(s.q[i]) && isfinite(s.qdot[i]));
#else
            sim_soccer_state s;
            sim_soccer_get_state(plant.world, &s);
            check(isfinite(s.x) && isfinite(s.y) && isfinite(s.phi) && isfinite(s.ball_x) &&
                  isfinite(s.ball_y));
#endif
        }
    }
    sim_plant_cmd cmd;
    if (DOMAIN.decode_cmd(&plant, data, (uint32_t)size, &cmd) == 0)
        check(cmd.stop == 0 || cmd.stop == 1);
    return 0;
}
