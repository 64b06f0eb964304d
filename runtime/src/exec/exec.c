/* exec: runs a chain of controllers without stopping between them. */
#include "sr/exec.h"

#include <math.h>
#include <stddef.h>

#include "sr_internal/exec_shared.h"

sr_status sr_exec_init(sr_exec_t *exec, const sr_config_t *cfg, const sr_clock_t *clock,
                       sr_exec_event_fn on_event, void *event_ctx, const sr_log_t *log)
{
    if (exec == NULL || cfg == NULL || clock == NULL || clock->now == NULL)
        return SR_E_ARG;
    const sr_status st = sr_config_validate(cfg);
    if (st != SR_OK)
        return st;
    exec->cfg = *cfg;
    exec->clock = clock;
    exec->on_event = on_event;
    exec->event_ctx = event_ctx;
    exec->log = log != NULL ? *log : (sr_log_t){NULL, NULL};
    exec->state = SR_EXEC_IDLE;
    exec->last_status = SR_OK;
    exec->index = -1;
    exec->last_cmd = (sr_actions_cmd_t){0.0, 0.0};
    sr_chain_reset(&exec->chain);
    sr_exec_refiner_init_(&exec->refiner);
    exec->predicted = -1.0;
    exec->initialised = true;
    return SR_OK;
}

sr_status sr_exec_set_models(sr_exec_t *exec, const sr_model_registry_t *models,
                             const sr_refine_opts_t *opts, const sr_clock_t *wall)
{
    if (exec == NULL || !exec->initialised)
        return SR_E_ARG;
    /* Another robot's models would mispredict every duration, silently. */
    if (models != NULL && models->robot != 0 && models->robot != exec->cfg.soccer_robot)
        return SR_E_ROBOT;
    return sr_exec_refiner_set_(&exec->refiner, models, opts, wall);
}

sr_status sr_exec_load(sr_exec_t *exec, const sr_chain_t *chain)
{
    if (exec == NULL || chain == NULL)
        return SR_E_ARG;
    const sr_status st = sr_exec_check_load_(exec->initialised, chain, sr_actions_type_soccer);
    if (st != SR_OK)
        return st;
    exec->chain = *chain;
    exec->state = SR_EXEC_LOADED;
    exec->last_status = SR_OK;
    exec->index = -1;
    sr_log_write(&exec->log, SR_LOG_INFO, "exec: chain loaded");
    return SR_OK;
}

sr_status sr_exec_abort(sr_exec_t *exec)
{
    if (exec == NULL || !exec->initialised)
        return SR_E_ARG;
    exec->state = SR_EXEC_IDLE;
    exec->index = -1;
    return SR_OK;
}

sr_exec_state sr_exec_get_state(const sr_exec_t *exec)
{
    return exec != NULL ? exec->state : SR_EXEC_IDLE;
}

static bool state_finite(const sr_actions_state_t *s)
{
    return isfinite(s->x) && isfinite(s->y) && isfinite(s->phi) && isfinite(s->v)
        && isfinite(s->omega) && isfinite(s->ball_x) && isfinite(s->ball_y);
}

static sr_status start_action(sr_exec_t *exec, int32_t index, const sr_actions_state_t *s,
                              int64_t tick, int64_t now_us, const sr_actions_cmd_t *prev)
{
    const sr_chain_action_t *act = &exec->chain.actions[index];
    double start[SR_ACTIONS_N_START];
    sr_status st = sr_actions_start_params(act->type, s, start);
    if (st == SR_OK)
        st = sr_exec_action_params_(&exec->refiner, &exec->chain, index, start, &exec->log,
                                    exec->params);
    if (st == SR_OK)
        st = sr_actions_start(&exec->ctl, &exec->cfg, act->type, exec->params, prev);
    exec->predicted = st == SR_OK ? sr_exec_refiner_predict_(&exec->refiner, act->type,
                                                             exec->params, act->n_params)
                                  : -1.0;
    exec->index = index;
    exec->start_tick = tick;
    exec->start_us = now_us;
    return st;
}

static void emit(const sr_exec_t *exec, int64_t tick, int64_t now_us, sr_status status)
{
    sr_exec_emit_(&SR_EXEC_ACTION_VIEW_(exec), tick, now_us, status);
}

static sr_status finish(sr_exec_t *exec, sr_exec_state state, sr_status status,
                        sr_actions_cmd_t *cmd)
{
    exec->state = state;
    exec->last_status = status;
    *cmd = (sr_actions_cmd_t){0.0, 0.0};
    exec->last_cmd = *cmd;
    return sr_exec_chain_end_(&exec->log, state, status, "exec: chain done");
}

sr_status sr_exec_step(sr_exec_t *exec, const sr_actions_state_t *s, int64_t tick,
                       sr_actions_cmd_t *cmd)
{
    if (exec == NULL || s == NULL || cmd == NULL)
        return SR_E_ARG;
    *cmd = (sr_actions_cmd_t){0.0, 0.0};
    if (!exec->initialised)
        return SR_E_LIFECYCLE;
    if (!state_finite(s))
        return SR_E_NOT_FINITE;
    switch (exec->state) {
    case SR_EXEC_IDLE:
        return SR_IDLE;
    case SR_EXEC_DONE:
        return SR_DONE;
    case SR_EXEC_FAILED:
        return exec->last_status;
    case SR_EXEC_LOADED:
    case SR_EXEC_RUNNING:
        break;
    }

    const int64_t now = sr_clock_now_us(exec->clock);
    if (exec->state == SR_EXEC_LOADED) {
        const sr_actions_cmd_t moving = {s->v, s->omega};
        const sr_status st = start_action(exec, 0, s, tick, now, &moving);
        if (st != SR_OK)
            return finish(exec, SR_EXEC_FAILED, st, cmd);
        exec->state = SR_EXEC_RUNNING;
    }
    /* Each pass either returns or starts the next action: at most n_actions passes, so a
     * chain whose post-conditions all hold already ends on this tick. */
    for (int32_t pass = 0; pass <= exec->chain.n_actions; ++pass) {
        sr_actions_cmd_t out;
        const sr_status st = sr_exec_action_outcome_(sr_actions_step(&exec->ctl, s, &out), now,
                                                     exec->start_us, tick, exec->start_tick,
                                                     exec->cfg.dt, exec->cfg.action_time_limit);
        if (st == SR_OK) {
            *cmd = out;
            exec->last_cmd = out;
            return SR_OK;
        }
        if (st != SR_DONE) {
            emit(exec, tick, now, st);
            return finish(exec, SR_EXEC_FAILED, st, cmd);
        }
        emit(exec, tick, now, SR_OK);
        if (exec->index + 1 >= exec->chain.n_actions)
            return finish(exec, SR_EXEC_DONE, SR_OK, cmd);
        /* The next controller starts from the command in force: no stop in between. */
        const sr_actions_cmd_t prev = exec->last_cmd;
        const sr_status st2 = start_action(exec, exec->index + 1, s, tick, now, &prev);
        if (st2 != SR_OK)
            return finish(exec, SR_EXEC_FAILED, st2, cmd);
    }
    return finish(exec, SR_EXEC_FAILED, SR_E_LIFECYCLE, cmd); /* unreachable by the bound */
}
