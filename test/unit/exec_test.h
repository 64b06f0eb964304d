/* Helpers of the executor tests (test_exec.c, test_exec_refine.c): an event recorder and
 * parameter builders for hand-made chains. */
#ifndef TEST_EXEC_TEST_H
#define TEST_EXEC_TEST_H

#include "sr/sr.h"

#define EXEC_TEST_PI 3.14159265358979323846
#define EXEC_TEST_MAX_EVENTS 8

typedef struct {
    int n;
    sr_exec_event_t ev[EXEC_TEST_MAX_EVENTS];
} events_t;

/* sr_exec_event_fn: keeps the first EXEC_TEST_MAX_EVENTS events in the events_t *ctx. */
static inline void record(void *ctx, const sr_exec_event_t *e)
{
    events_t *evs = ctx;
    if (evs->n < EXEC_TEST_MAX_EVENTS)
        evs->ev[evs->n++] = *e;
}

static inline sr_chain_param_t bound(int32_t id, double v)
{
    return (sr_chain_param_t){.id = id, .is_free = false, .value = v};
}

static inline sr_chain_param_t range(int32_t id, double lo, double hi)
{
    return (sr_chain_param_t){.id = id, .is_free = true, .lo = lo, .hi = hi};
}

#endif /* TEST_EXEC_TEST_H */
