/* sr/limits.h: the runtime's capacities, codes and configured defaults by name, so that the
 * Python toolchain can check its own copies of them against this build (through ctypes).
 *
 * Only in build/runtime/libsr_runtime.so, not in the embedded core libsr_core.a: a
 * controller has the macros and sr_config_t, it needs no lookup by string. The values are
 * the macros of sr/config.h, sr/plan.h, sr/model.h, sr/features.h, sr/actions.h,
 * sr/chain.h, and the defaults of sr_config_default and sr_reach_config_default (what the
 * runtime runs with); the names are listed in docs/runtime.md. */
#ifndef SR_LIMITS_H
#define SR_LIMITS_H

#include <stdint.h>

#include "sr/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The value of the limit `name` (e.g. "max_actions", "robot_v_max") in *value: SR_OK, or
 * SR_E_ARG for an unknown name or a null argument (*value then untouched). Allocates
 * nothing, prints nothing. */
sr_status sr_limit(const char *name, double *value);

/* The name of limit i, 0 <= i < sr_limit_count(); NULL otherwise. */
const char *sr_limit_name(int32_t i);
int32_t sr_limit_count(void);

#ifdef __cplusplus
}
#endif
#endif /* SR_LIMITS_H */
