/* sr_runtime: the runtime as a process on LCM. Usage in docs/runtime.md. */
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <sys/prctl.h>

#include <lcm/lcm.h>

#include "sr/bridge.h"
#include "sr/model.h"
#include "sr/refine.h"
#include "sr_bindings.h"
#include "sr_models.h"

/* liblcm keeps a queue per subscription and drops, silently, what arrives while it is full
 * (its default: 30 messages). --lcm-queue raises it; the loop below drains every instance
 * each iteration, at most a queue's worth of messages per instance. */
#define SR_RUNTIME_LCM_QUEUE_DEFAULT 10000

static volatile sig_atomic_t quit;
static sr_bridge_t bridge; /* large (the refiners' workspaces, docs/runtime.md): static */

/* The LCM instances: `bus` (--lcm) carries SR_CHAIN and SR_PLAN in and SR_EXEC,
 * SR_REFINE, SR_RT_STATUS, SR_PLAN_REQUEST, SR_CHAIN_REPORT out;
 * `state` receives SR_STATE and `cmd` only publishes SR_CMD (so LCM never opens a receive
 * socket for it). Either is `bus` when its URL is absent or the same. With --domain arm
 * the channels are the _ARM ones (SR_STATE_ARM, ...) and there is no SR_PLAN. */
typedef struct {
    lcm_t *bus, *state, *cmd;
} lcm_set_t;
static lcm_set_t lcms;

static void on_signal(int sig)
{
    (void)sig;
    quit = 1;
}

static int64_t wall_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static int publish(void *ctx, const char *channel, const void *buf, size_t len)
{
    const lcm_set_t *l = ctx;
    lcm_t *to = strcmp(channel, bridge.ch.cmd) == 0 ? l->cmd : l->bus;
    return lcm_publish(to, channel, buf, (unsigned int)len);
}

/* An override that is absent or names the same URL shares the instance (one socket). */
static int same_url(const char *base, const char *over)
{
    return over == NULL || (base != NULL && strcmp(base, over) == 0);
}

static void destroy_lcms(lcm_set_t *l)
{
    if (l->cmd && l->cmd != l->bus && l->cmd != l->state)
        lcm_destroy(l->cmd);
    if (l->state && l->state != l->bus)
        lcm_destroy(l->state);
    if (l->bus)
        lcm_destroy(l->bus);
    l->bus = l->state = l->cmd = NULL;
}

/* The refiner's deadline is wall time; the executor's own clock is plant time. */
static int64_t wall_clock_now(void *ctx)
{
    (void)ctx;
    return wall_us();
}

/* A whole decimal int64 >= lo, or -1 (then usage). */
static long long parse_count(const char *s, long long lo)
{
    char *end = NULL;
    const long long v = strtoll(s, &end, 10);
    return (end == s || *end != '\0' || v < lo) ? -1 : v;
}

static void on_message(const lcm_recv_buf_t *rbuf, const char *channel, void *ctx)
{
    sr_bridge_handle(ctx, channel, rbuf->data, rbuf->data_size, wall_us());
}

static void log_stderr(void *ctx, sr_log_level level, const char *msg)
{
    (void)ctx;
    static const char *const names[] = {"error", "warn", "info", "debug"};
    fprintf(stderr, "sr_runtime: %s: %s\n", names[level], msg);
}

static void usage(FILE *f)
{
    fprintf(f, "usage: sr_runtime [--domain soccer|arm] [--robot NAME] [--lcm URL]\n"
               "                  [--lcm-state URL] [--lcm-cmd URL] [--suffix S]\n"
               "                  [--refine-strategy compass|ga] [--refine-evals N]\n"
               "                  [--refine-deadline-us N] [--refine-seed N] [--await-plan]\n"
               "                  [--lcm-queue N] [--quiet]\n"
               "  --domain D    soccer (default: state_t/cmd_t on SR_STATE/SR_CMD, ...) or arm\n"
               "                (arm_state_t/arm_cmd_t, chains of reach actions, every channel\n"
               "                with the _ARM infix: SR_STATE_ARM, SR_CMD_ARM, SR_CHAIN_ARM, ...)\n"
               "  --robot NAME  the soccer robot driven: roller (default) or guide, the paper's\n"
               "                robot (docs/dribbler.md): its controllers' limits and its models;\n"
               "                a state of the other robot is dropped (SR_E_ROBOT)\n"
               "  --lcm URL     LCM provider (default: LCM's default, udpm)\n"
               "  --lcm-state URL  receive SR_STATE there instead (default: --lcm)\n"
               "  --lcm-cmd URL    publish SR_CMD there instead (default: --lcm)\n"
               "  --suffix S    appended to every channel name\n"
               "  --refine-strategy  optimiser of greedy and refined chains (default compass)\n"
               "  --refine-evals N   evaluation budget of one refinement (default 3000)\n"
               "  --refine-deadline-us N  wall-time bound of one refinement (default 5000)\n"
               "  --refine-seed N    the refiner's seed (default 1)\n"
               "  --await-plan  no chain for a state's epoch: answer it with a stop and ask\n"
               "                for a plan on SR_PLAN_REQUEST (at most every 0.5 s; soccer only)\n"
               "  --lcm-queue N  liblcm's queue capacity of every subscription, in messages\n"
               "                (default 10000; liblcm's own is 30): a message that arrives while\n"
               "                its subscription has N waiting is dropped inside liblcm, uncounted.\n"
               "                Each loop iteration handles up to N waiting messages per instance\n"
               "  --quiet       no log output\n"
               "Runs chains from SR_CHAIN, and plans from SR_PLAN made into chains through the\n"
               "compiled binding tables, against states on SR_STATE (docs/protocol.md); with\n"
               "--domain arm, chains of reach actions from SR_CHAIN_ARM on SR_STATE_ARM.\n");
}

int main(int argc, char **argv)
{
    const char *url = NULL, *state_url = NULL, *cmd_url = NULL, *suffix = "";
    int quiet = 0, await_plan = 0;
    long long lcm_queue = SR_RUNTIME_LCM_QUEUE_DEFAULT;
    int32_t domain = SR_BRIDGE_SOCCER;
    int32_t robot = SR_ROBOT_ROLLER;
    const char *robot_option = NULL;
    sr_refine_opts_t ropts;
    sr_refine_opts_default(&ropts);
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--domain") == 0 && i + 1 < argc) {
            const char *v = argv[++i];
            if (strcmp(v, "soccer") == 0) {
                domain = SR_BRIDGE_SOCCER;
            } else if (strcmp(v, "arm") == 0) {
                domain = SR_BRIDGE_ARM;
            } else {
                fprintf(stderr, "sr_runtime: --domain: %s is not soccer or arm\n", v);
                return 2;
            }
        } else if (strcmp(argv[i], "--robot") == 0 && i + 1 < argc) {
            robot_option = argv[++i];
            robot = sr_robot_from_name(robot_option);
            if (robot == 0) {
                fprintf(stderr, "sr_runtime: --robot: %s is not roller or guide\n",
                        robot_option);
                return 2;
            }
        } else if (strcmp(argv[i], "--lcm") == 0 && i + 1 < argc) {
            url = argv[++i];
        } else if (strcmp(argv[i], "--lcm-state") == 0 && i + 1 < argc) {
            state_url = argv[++i];
        } else if (strcmp(argv[i], "--lcm-cmd") == 0 && i + 1 < argc) {
            cmd_url = argv[++i];
        } else if (strcmp(argv[i], "--suffix") == 0 && i + 1 < argc) {
            suffix = argv[++i];
        } else if (strcmp(argv[i], "--refine-strategy") == 0 && i + 1 < argc) {
            const char *v = argv[++i];
            if (strcmp(v, "compass") == 0) {
                ropts.strategy = SR_REFINE_COMPASS;
            } else if (strcmp(v, "ga") == 0) {
                ropts.strategy = SR_REFINE_GA;
            } else {
                fprintf(stderr, "sr_runtime: --refine-strategy: %s is not compass or ga\n", v);
                return 2;
            }
        } else if ((strcmp(argv[i], "--refine-evals") == 0 ||
                    strcmp(argv[i], "--refine-deadline-us") == 0 ||
                    strcmp(argv[i], "--refine-seed") == 0) && i + 1 < argc) {
            const char *opt = argv[i];
            const long long v = parse_count(argv[++i], strcmp(opt, "--refine-seed") != 0);
            if (v < 0) {
                fprintf(stderr, "sr_runtime: %s: %s is not a count\n", opt, argv[i]);
                return 2;
            }
            if (strcmp(opt, "--refine-evals") == 0)
                ropts.max_evals = v;
            else if (strcmp(opt, "--refine-deadline-us") == 0)
                ropts.deadline_us = v;
            else
                ropts.seed = (uint64_t)v;
        } else if (strcmp(argv[i], "--lcm-queue") == 0 && i + 1 < argc) {
            lcm_queue = parse_count(argv[++i], 1);
            if (lcm_queue < 0 || lcm_queue > INT_MAX) {
                fprintf(stderr, "sr_runtime: --lcm-queue: %s is not a count from 1 to %d\n",
                        argv[i], INT_MAX);
                return 2;
            }
        } else if (strcmp(argv[i], "--await-plan") == 0) {
            await_plan = 1;
        } else if (strcmp(argv[i], "--quiet") == 0) {
            quiet = 1;
        } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        } else {
            usage(stderr);
            return 2;
        }
    }
    if (robot_option != NULL && domain != SR_BRIDGE_SOCCER) {
        fprintf(stderr, "sr_runtime: --robot: robots are for the soccer domain only\n");
        return 2;
    }
    if (await_plan && domain != SR_BRIDGE_SOCCER) {
        fprintf(stderr, "sr_runtime: --await-plan: plans are for the soccer domain only\n");
        return 2;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    /* Never outlive the parent (the session, a harness): its death is a SIGTERM, which
     * stops the robot below. A parent gone before the request took effect is seen here. */
    const pid_t parent = getppid();
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) {
        fprintf(stderr, "sr_runtime: the parent is gone (or PR_SET_PDEATHSIG failed)\n");
        return 1;
    }

    lcms.bus = lcm_create(url);
    if (lcms.bus != NULL) {
        lcms.state = same_url(url, state_url) ? lcms.bus : lcm_create(state_url);
        lcms.cmd = same_url(url, cmd_url)                       ? lcms.bus
                   : (state_url != NULL && same_url(state_url, cmd_url)) ? lcms.state
                                                                 : lcm_create(cmd_url);
    }
    if (lcms.bus == NULL || lcms.state == NULL || lcms.cmd == NULL) {
        fprintf(stderr, "sr_runtime: cannot open LCM provider %s (state %s, cmd %s)\n",
                url ? url : "(default)", state_url ? state_url : "(same)",
                cmd_url ? cmd_url : "(same)");
        destroy_lcms(&lcms);
        return 1;
    }
    const sr_log_t log = {quiet ? NULL : log_stderr, NULL};
    const sr_status st =
        sr_bridge_init_domain(&bridge, domain, suffix, publish, &lcms, &log, wall_us());
    if (st != SR_OK) {
        fprintf(stderr, "sr_runtime: %s\n", sr_status_str(st));
        destroy_lcms(&lcms);
        return 1;
    }
    if (domain == SR_BRIDGE_SOCCER && sr_bridge_set_robot(&bridge, robot) != SR_OK) {
        fprintf(stderr, "sr_runtime: the %s robot's configuration is refused\n",
                sr_robot_name(robot));
        destroy_lcms(&lcms);
        return 1;
    }
    sr_bridge_set_await_plan(&bridge, await_plan != 0);
    /* The generated binding tables (runtime/bindings/): each must validate, ids unique. */
    static sr_plan_registry_t bindings;
    const sr_status bs = sr_plan_registry_init(&bindings, sr_bindings_all, SR_BINDINGS_COUNT);
    if (bs != SR_OK) {
        int32_t bad = 0; /* the first that fails alone; none: two share an id */
        while (bad < SR_BINDINGS_COUNT && sr_plan_domain_validate(sr_bindings_all[bad]) == SR_OK)
            ++bad;
        const sr_plan_domain_t *d = bad < SR_BINDINGS_COUNT ? sr_bindings_all[bad] : NULL;
        fprintf(stderr, "sr_runtime: binding table %s: %s\n",
                d != NULL && d->name != NULL ? d->name : "?",
                bad < SR_BINDINGS_COUNT ? sr_status_str(bs) : "domain id used twice");
        destroy_lcms(&lcms);
        return 1;
    }
    sr_bridge_set_bindings(&bridge, &bindings);
    /* The generated action models (runtime/models/), for predictions and refinement. */
    static sr_model_registry_t models;
    static sr_clock_t wall;
    /* The robot's own models (and those of no robot: the arm's) */
    sr_status ms = robot == SR_ROBOT_GUIDE
                       ? sr_model_registry_init(&models, sr_models_guide, SR_MODELS_GUIDE_COUNT)
                       : sr_model_registry_init(&models, sr_models_roller, SR_MODELS_ROLLER_COUNT);
    if (ms == SR_OK)
        ms = sr_clock_init(&wall, wall_clock_now, NULL);
    if (ms == SR_OK)
        ms = sr_bridge_set_models(&bridge, &models, &ropts, &wall);
    if (ms != SR_OK) {
        fprintf(stderr, "sr_runtime: models or refiner options: %s\n", sr_status_str(ms));
        destroy_lcms(&lcms);
        return 1;
    }
    /* Raw handlers: the bridge decodes into its own fixed storage. Never unsubscribed in a
     * handler (liblcm 1.3.1 crashes); lcm_destroy drops them. */
    lcm_subscription_t *subs[3] = {
        lcm_subscribe(lcms.state, bridge.ch.state, on_message, &bridge),
        lcm_subscribe(lcms.bus, bridge.ch.chain, on_message, &bridge),
        domain == SR_BRIDGE_SOCCER ? lcm_subscribe(lcms.bus, bridge.ch.plan, on_message, &bridge)
                                   : NULL};
    for (int i = 0; i < 3; ++i) {
        if (i < 2 && subs[i] == NULL) {
            fprintf(stderr, "sr_runtime: cannot subscribe\n");
            destroy_lcms(&lcms);
            return 1;
        }
        if (subs[i] != NULL)
            lcm_subscription_set_queue_capacity(subs[i], (int)lcm_queue);
    }
    if (!quiet)
        fprintf(stderr, "sr_runtime: listening on %s, %s%s%s%s\n", bridge.ch.state,
                bridge.ch.chain, domain == SR_BRIDGE_SOCCER ? ", " : "",
                domain == SR_BRIDGE_SOCCER ? bridge.ch.plan : "",
                await_plan ? " (awaiting a plan)" : "");

    /* Poll every instance something is subscribed on (not a publish-only cmd instance:
     * asking LCM for its fd would open a receive socket). When both are ready, the bus
     * first (a chain or plan before the states it runs on). */
    lcm_t *in[2] = {lcms.bus, lcms.state};
    const int n_in = lcms.state == lcms.bus ? 1 : 2;
    struct pollfd pfd[2];
    for (int i = 0; i < n_in; ++i)
        pfd[i] = (struct pollfd){.fd = lcm_get_fileno(in[i]), .events = POLLIN};
    const int poll_ms = SR_BRIDGE_POLL_US / 1000;
    int rc = 0;
    while (!quit && rc == 0) {
        const int n = poll(pfd, (nfds_t)n_in, poll_ms);
        for (int i = 0; n > 0 && rc == 0 && i < n_in; ++i) {
            /* like select(): an error condition counts as readable, lcm_handle reports it */
            if (!(pfd[i].revents & (POLLIN | POLLERR | POLLHUP | POLLNVAL)))
                continue;
            /* Drain: handle until none is waiting (liblcm's notify pipe is readable while its
             * receive thread has queued messages), at most lcm_queue of them, so that the
             * queues never fill between iterations and the watchdog below sees a backlog's
             * states before it judges them late. */
            for (long long k = 0; k < lcm_queue && rc == 0; ++k) {
                if ((pfd[i].revents & POLLNVAL) || lcm_handle(in[i]) != 0) {
                    fprintf(stderr, "sr_runtime: lcm_handle failed\n");
                    rc = 1;
                    break;
                }
                struct pollfd more = {.fd = pfd[i].fd, .events = POLLIN};
                if (poll(&more, 1, 0) <= 0 || !(more.revents & POLLIN))
                    break;
            }
        }
        if (rc == 0)
            sr_bridge_poll(&bridge, wall_us());
    }
    /* Stopped by a signal (or a failed transport): the robot brakes if the stop gets out. */
    if (sr_bridge_shutdown(&bridge) != SR_OK && !quiet)
        fprintf(stderr, "sr_runtime: the final stop may not have gone out\n");
    else if (!quiet)
        fprintf(stderr, "sr_runtime: stopped%s\n", quit ? " on a signal" : "");
    destroy_lcms(&lcms);
    return rc;
}
