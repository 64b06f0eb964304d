/* The plant loop's LCM plumbing (see lcm_bus.h). */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* ppoll */
#endif
#include "lcm_bus.h"

#include <errno.h>
#include <poll.h>
#include <string.h>
#include <time.h>

double sim_monotonic_now(void *ctx)
{
    (void)ctx;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* An override that is absent or names the same URL shares the instance (one socket). */
static int same_url(const char *base, const char *over)
{
    return over == NULL || (base != NULL && strcmp(base, over) == 0);
}

int sim_lcm_bus_open(const char *url, const char *state_url, const char *cmd_url,
                     lcm_t **bus, lcm_t **state, lcm_t **cmd)
{
    *state = *cmd = NULL;
    *bus = lcm_create(url);
    if (!*bus)
        return -1;
    *state = same_url(url, state_url) ? *bus : lcm_create(state_url);
    *cmd = same_url(url, cmd_url)
               ? *bus
               : same_url(state_url, cmd_url) && state_url ? *state : lcm_create(cmd_url);
    if (!*state || !*cmd) {
        sim_lcm_bus_close(*bus, *state, *cmd);
        *bus = *state = *cmd = NULL;
        return -1;
    }
    return 0;
}

void sim_lcm_bus_close(lcm_t *bus, lcm_t *state, lcm_t *cmd)
{
    if (cmd && cmd != bus && cmd != state)
        lcm_destroy(cmd);
    if (state && state != bus)
        lcm_destroy(state);
    if (bus)
        lcm_destroy(bus);
}

int sim_lcm_bus_wait(lcm_t *bus, lcm_t *cmd, double wait_s)
{
    lcm_t *in[2] = {bus, cmd};
    const int n_in = cmd == bus ? 1 : 2;
    struct pollfd pfd[2];
    for (int i = 0; i < n_in; i++) {
        pfd[i].fd = lcm_get_fileno(in[i]);
        pfd[i].events = POLLIN;
        pfd[i].revents = 0;
    }
    if (wait_s < 0.0)
        wait_s = 0.0;
    struct timespec ts;
    ts.tv_sec = (time_t)wait_s;
    ts.tv_nsec = (long)((wait_s - (double)ts.tv_sec) * 1e9);
    int ready = ppoll(pfd, (nfds_t)n_in, &ts, NULL);
    if (ready < 0 && errno != EINTR)
        return -1;
    for (int i = 0; ready > 0 && i < n_in; i++) {
        if (pfd[i].revents & POLLNVAL)
            return -1;
        /* like select(): an error condition counts as readable, lcm_handle reports it */
        if ((pfd[i].revents & (POLLIN | POLLERR | POLLHUP)) && lcm_handle(in[i]) != 0)
            return -1;
    }
    return 0;
}
