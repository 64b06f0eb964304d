/* libFuzzer target: bytes from SR_PLAN, as the runtime takes them. Decodes them as plan_t
 * (sr_bridge_decode_plan); a plan that decodes is instantiated through the compiled binding
 * tables from a fixed measured state (sr_plan_instantiate), and a chain that comes out is
 * filled in all three modes (sr_chain_fill). ASan and UBSan do the checking; the few
 * invariants below trap when broken. Built and run by test/fuzz/fuzz.mk. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "sr/bridge.h"
#include "sr_bindings.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static sr_plan_t plan;
static sr_chain_t chain;
static sr_plan_registry_t bindings;
static bool have_bindings;

static const sr_actions_state_t measured = {
    .x = 0.5, .y = -0.25, .phi = 0.3, .v = 0.4, .omega = 0.1, .ball_x = 2.0, .ball_y = 0.0,
    .ball_held = false};

static void check(int ok)
{
    if (!ok)
        __builtin_trap();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!have_bindings) {
        check(sr_plan_registry_init(&bindings, sr_bindings_all, SR_BINDINGS_COUNT) == SR_OK);
        have_bindings = true;
    }
    if (sr_bridge_decode_plan(data, size, &plan) != SR_OK)
        return 0;
    sr_plan_error_t err = {-9, -9};
    const sr_status st = sr_plan_instantiate(&bindings, &plan, &measured, &chain, &err);
    /* Where it failed is always inside the plan, or "none". */
    check(err.step >= 0 && err.step <= SR_PLAN_MAX_STEPS);
    check(err.link >= -1 && err.link < SR_PLAN_MAX_LINKS);
    if (st != SR_OK) {
        check(SR_FAILED(st) && !chain.valid);
        return 0;
    }
    check(chain.valid && chain.n_actions == plan.n_steps && err.step == 0 && err.link == -1);
    check(chain.n_free <= SR_MAX_FREE_PARAMS);
    for (int32_t mode = SR_CHAIN_MODE_DEFAULT; mode <= SR_CHAIN_MODE_REFINED; ++mode) {
        check(sr_chain_fill(&chain, mode) == SR_OK);
        for (int32_t a = 0; a < chain.n_actions; ++a) {
            double p[SR_MAX_PARAMS_PER_ACTION];
            check(sr_chain_params(&chain, a, p) == SR_OK);
            for (int32_t i = 0; i < chain.actions[a].n_params; ++i)
                check(isfinite(p[i]));
        }
        for (int32_t k = 0; k < chain.n_values; ++k) {
            const sr_chain_value_t *v = &chain.values[k];
            check(!v->is_free || (v->lo <= v->value && v->value <= v->hi));
        }
    }
    (void)sr_chain_fill(&chain, plan.mode); /* whatever the plan asks for */
    return 0;
}
