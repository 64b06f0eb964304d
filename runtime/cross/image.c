/* The Cortex-M4 image of `make cross`: the runtime core as a robot controller would link
 * it, with one executor (its refiner workspace included) in static memory, one soccer
 * robot's models (a robot links the models of its own actions, not the arm's nor the
 * other robot's: here the roller robot's), and a
 * refined soccer chain stepped on a fixed state. It is never run: it exists
 * so that the linker keeps exactly what a deployment keeps, and its sizes are the figures
 * (runtime/cross/cross.mk). */
#include <stddef.h>

#include "sr/sr.h"
#include "sr_model_roller_approach_ball.h"
#include "sr_model_roller_dribble_ball.h"

#define PI 3.14159265358979323846

static const sr_model_t *const soccer_models[] = {&sr_model_roller_approach_ball,
                                                   &sr_model_roller_dribble_ball};

static sr_exec_t exec;
static sr_model_registry_t models;
static sr_chain_t chain;
static sr_clock_manual_t plant_time;
static sr_clock_t plant_clock, wall_clock;

static sr_chain_param_t bound(int32_t id, double v)
{
    return (sr_chain_param_t){.id = id, .is_free = false, .value = v};
}

static sr_chain_param_t range(int32_t id, double lo, double hi)
{
    return (sr_chain_param_t){.id = id, .is_free = true, .lo = lo, .hi = hi};
}

/* A board's timer would go here; the image only needs a clock to link. */
static volatile int64_t timer_us;

static int64_t board_now_us(void *ctx)
{
    (void)ctx;
    return timer_us;
}

int main(void)
{
    sr_config_t cfg;
    sr_status st = sr_config_default(&cfg);
    if (st == SR_OK)
        st = sr_clock_init_manual(&plant_clock, &plant_time, 0);
    if (st == SR_OK)
        st = sr_clock_init(&wall_clock, board_now_us, NULL);
    if (st == SR_OK)
        st = sr_model_registry_init(&models, soccer_models,
                                    (int32_t)(sizeof soccer_models / sizeof soccer_models[0]));
    if (st == SR_OK)
        st = sr_exec_init(&exec, &cfg, &plant_clock, NULL, NULL, NULL);
    if (st == SR_OK)
        st = sr_exec_set_models(&exec, &models, NULL, &wall_clock);
    const sr_chain_action_t approach = {
        .type = SR_ACTIONS_APPROACH_BALL, .n_params = 8,
        .params = {bound(1, 0), bound(2, 0), bound(3, 0), bound(4, 0), bound(11, 2),
                   bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3)}};
    const sr_chain_action_t dribble = {
        .type = SR_ACTIONS_DRIBBLE_BALL, .n_params = 8,
        .params = {bound(11, 2), bound(12, 1), range(13, -PI, PI), range(14, 0, 0.3),
                   bound(21, 4), bound(22, 3), bound(23, PI / 2), bound(24, 0)}};
    if (st == SR_OK)
        st = sr_chain_reset(&chain);
    if (st == SR_OK)
        st = sr_chain_add(&chain, &approach);
    if (st == SR_OK)
        st = sr_chain_add(&chain, &dribble);
    if (st == SR_OK)
        st = sr_chain_validate(&chain);
    if (st == SR_OK)
        st = sr_chain_fill(&chain, SR_CHAIN_MODE_REFINED);
    if (st == SR_OK)
        st = sr_exec_load(&exec, &chain);
    const sr_actions_state_t s = {.x = 0.0, .y = 0.0, .phi = 0.0};
    sr_actions_cmd_t cmd = {0.0, 0.0};
    for (int64_t k = 0; st == SR_OK && k < 100; ++k) {
        st = sr_clock_manual_set(&plant_time, k * SR_CONTROL_PERIOD_US);
        if (st == SR_OK)
            st = sr_exec_step(&exec, &s, k, &cmd);
    }
    return st == SR_OK && cmd.v >= 0.0 ? 0 : 1;
}
