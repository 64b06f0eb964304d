/* shared: what both executors do alike (sr_internal/exec_shared.h). */
#include "sr_internal/exec_shared.h"

#include <stddef.h>

void sr_exec_refiner_init_(sr_exec_refiner_t *r)
{
    r->models = NULL;
    r->wall = NULL;
    sr_refine_opts_default(&r->opts);
    r->problem.n_vars = 0;
    r->result = (sr_refine_result_t){.evals = 0};
    r->status = SR_OK;
}

sr_status sr_exec_refiner_set_(sr_exec_refiner_t *r, const sr_model_registry_t *models,
                               const sr_refine_opts_t *opts, const sr_clock_t *wall)
{
    if (wall != NULL && wall->now == NULL)
        return SR_E_ARG;
    sr_refine_opts_t o;
    if (opts != NULL)
        o = *opts;
    else
        sr_refine_opts_default(&o);
    const sr_status st = sr_refine_opts_validate(&o);
    if (st != SR_OK)
        return st;
    r->models = models;
    r->opts = o;
    r->wall = wall;
    return SR_OK;
}

double sr_exec_refiner_predict_(const sr_exec_refiner_t *r, int32_t type, const double *params,
                                int32_t n_params)
{
    sr_model_result_t pr;
    if (r->models != NULL && sr_model_predict(r->models, type, params, n_params, &pr) == SR_OK)
        return pr.duration;
    return -1.0;
}

sr_status sr_exec_check_load_(bool initialised, const sr_chain_t *chain,
                              bool (*runs)(int32_t type))
{
    if (!initialised || !chain->valid || !chain->filled)
        return SR_E_LIFECYCLE;
    for (int32_t a = 0; a < chain->n_actions; ++a)
        if (!runs(chain->actions[a].type))
            return SR_E_ACTION_TYPE;
    return SR_OK;
}

/* Refines the chain's free values for action `index` from the measured start (greedy and
 * refined mode; nothing in default mode). */
static void refiner_run(sr_exec_refiner_t *r, sr_chain_t *chain, int32_t index,
                        const double start[SR_ACTIONS_N_START], const sr_log_t *log)
{
    r->result = (sr_refine_result_t){.evals = 0};
    r->problem.n_vars = 0;
    if (chain->mode == SR_CHAIN_MODE_DEFAULT) {
        r->status = SR_OK;
        return;
    }
    if (r->models == NULL) {
        r->status = SR_E_NO_MODEL;
        return;
    }
    r->status = sr_refine_chain(chain, index, start, chain->mode, r->models, &r->opts, r->wall,
                                &r->work, &r->problem, &r->result);
    if (r->status != SR_OK) {
        /* Nothing was chosen: the report must not show a half-built problem. */
        r->result = (sr_refine_result_t){.evals = 0};
        r->problem.n_vars = 0;
        sr_log_write(log, SR_LOG_WARN, sr_status_str(r->status));
    }
}

sr_status sr_exec_action_params_(sr_exec_refiner_t *r, sr_chain_t *chain, int32_t index,
                                 const double start[SR_ACTIONS_N_START], const sr_log_t *log,
                                 double params[SR_MAX_PARAMS_PER_ACTION])
{
    refiner_run(r, chain, index, start, log);
    const sr_status st = sr_chain_params(chain, index, params);
    if (st != SR_OK)
        return st;
    for (int32_t i = 0; i < SR_ACTIONS_N_START; ++i)
        params[i] = start[i];
    return SR_OK;
}

sr_status sr_exec_action_outcome_(sr_status ctl, int64_t now_us, int64_t start_us,
                                  int64_t tick, int64_t start_tick, double dt,
                                  double time_limit_s)
{
    if (ctl != SR_OK)
        return ctl;
    const double limit_us = time_limit_s * 1e6;
    if ((double)sr_sat_sub_i64_(now_us, start_us) > limit_us)
        return SR_E_TIMEOUT;
    /* The same limit in ticks: plant time frozen (or sent wrong) does not stop it. */
    if (dt > 0.0 && (double)sr_sat_sub_i64_(tick, start_tick) * dt > time_limit_s)
        return SR_E_TIMEOUT;
    return SR_OK;
}

sr_status sr_exec_chain_end_(const sr_log_t *log, sr_exec_state state, sr_status status,
                             const char *done_msg)
{
    const bool done = state == SR_EXEC_DONE;
    sr_log_write(log, done ? SR_LOG_INFO : SR_LOG_ERROR, done ? done_msg : sr_status_str(status));
    return done ? SR_DONE : status;
}

void sr_exec_emit_(const sr_exec_action_view_t *a, int64_t end_tick, int64_t end_us,
                   sr_status status)
{
    if (a->on_event == NULL)
        return;
    const sr_chain_action_t *act = &a->chain->actions[a->index];
    const sr_exec_refiner_t *r = a->refiner;
    sr_exec_event_t ev = {
        .action_index = a->index,
        .n_actions = a->chain->n_actions,
        .action_type = act->type,
        .name = sr_actions_name(act->type),
        .n_params = act->n_params,
        .predicted_duration = a->predicted,
        .executed_duration = (double)sr_sat_sub_i64_(end_tick, a->start_tick) * a->dt,
        .start_tick = a->start_tick,
        .end_tick = end_tick,
        .start_us = a->start_us,
        .end_us = end_us,
        .status = status,
        .refine_status = r->status,
        .refine_n_vars = r->problem.n_vars,
        .refine_evals = r->result.evals,
        .refine_wall_us = r->result.wall_us,
        .refine_deadline_hit = r->result.deadline_hit,
        .refine_mode = a->chain->mode,
        .refine_strategy = r->opts.strategy,
        .refine_cost_start = r->result.cost_x0,
        .refine_cost = r->result.cost,
    };
    for (int32_t i = 0; i < act->n_params; ++i) {
        ev.param_id[i] = act->params[i].id;
        ev.is_free[i] = act->params[i].is_free;
        ev.param[i] = a->params[i];
    }
    a->on_event(a->event_ctx, &ev);
}
