/* arm_exec: runs a chain of reaches without stopping between them, and holds the arm when
 * there is nothing to run (sr/arm_exec.h). The parts that do not depend on the controller
 * (the load checks, the refinement and values as an action starts, the prediction, the
 * time limit, the end of the chain, the event) are sr_exec's own (sr_internal/exec_shared.h). */
#include "sr/arm_exec.h"

#include <math.h>
#include <stddef.h>

#include "sr_internal/exec_shared.h"

_Static_assert(SR_REACH_N_START == SR_ACTIONS_N_START, "start parameters 0..3");

sr_status sr_arm_exec_config_default(sr_arm_exec_config_t *cfg)
{
    if (cfg == NULL)
        return SR_E_ARG;
    cfg->dt = SR_CONTROL_PERIOD_S;
    cfg->action_time_limit = SR_ACTION_TIME_LIMIT_S;
    return sr_reach_config_default(&cfg->reach);
}

sr_status sr_arm_exec_config_validate(const sr_arm_exec_config_t *cfg)
{
    if (cfg == NULL)
        return SR_E_ARG;
    if (!isfinite(cfg->dt) || !(cfg->dt > 0.0) || !isfinite(cfg->action_time_limit) ||
        !(cfg->action_time_limit > 0.0) || sr_reach_config_validate(&cfg->reach) != SR_OK)
        return SR_E_CONFIG;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        if (2.0 * cfg->reach.tol_q < cfg->reach.v_max[i] * cfg->dt)
            return SR_E_CONFIG;
    return SR_OK;
}

sr_status sr_arm_exec_init(sr_arm_exec_t *exec, const sr_arm_exec_config_t *cfg,
                           const sr_clock_t *clock, sr_exec_event_fn on_event, void *event_ctx,
                           const sr_log_t *log)
{
    if (exec == NULL || cfg == NULL || clock == NULL || clock->now == NULL)
        return SR_E_ARG;
    const sr_status st = sr_arm_exec_config_validate(cfg);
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
    exec->start_shift = 0.0;
    exec->v1_scale = 1.0;
    exec->v1_clips = 0;
    exec->last_cmd = (sr_arm_exec_cmd_t){{0.0, 0.0}};
    exec->hold_anchored = false;
    sr_chain_reset(&exec->chain);
    sr_exec_refiner_init_(&exec->refiner);
    exec->predicted = -1.0;
    exec->initialised = true;
    return SR_OK;
}

sr_status sr_arm_exec_set_models(sr_arm_exec_t *exec, const sr_model_registry_t *models,
                                 const sr_refine_opts_t *opts, const sr_clock_t *wall)
{
    if (exec == NULL || !exec->initialised)
        return SR_E_ARG;
    return sr_exec_refiner_set_(&exec->refiner, models, opts, wall);
}

static bool is_reach(int32_t type)
{
    return type == SR_ACTIONS_REACH;
}

sr_status sr_arm_exec_load(sr_arm_exec_t *exec, const sr_chain_t *chain)
{
    if (exec == NULL || chain == NULL)
        return SR_E_ARG;
    const sr_status st = sr_exec_check_load_(exec->initialised, chain, is_reach);
    if (st != SR_OK)
        return st;
    exec->chain = *chain;
    exec->state = SR_EXEC_LOADED;
    exec->last_status = SR_OK;
    exec->index = -1;
    exec->v1_clips = 0;
    sr_log_write(&exec->log, SR_LOG_INFO, "arm_exec: chain loaded");
    return SR_OK;
}

sr_status sr_arm_exec_abort(sr_arm_exec_t *exec)
{
    if (exec == NULL || !exec->initialised)
        return SR_E_ARG;
    exec->state = SR_EXEC_IDLE;
    exec->index = -1;
    exec->hold_anchored = false;
    return SR_OK;
}

sr_status sr_arm_exec_hold_reset(sr_arm_exec_t *exec)
{
    if (exec == NULL || !exec->initialised)
        return SR_E_ARG;
    exec->hold_anchored = false;
    return SR_OK;
}

sr_exec_state sr_arm_exec_get_state(const sr_arm_exec_t *exec)
{
    return exec != NULL ? exec->state : SR_EXEC_IDLE;
}

static bool joints_finite(const sr_arm_exec_joints_t *s)
{
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        if (!isfinite(s->q[i]) || !isfinite(s->qdot[i]))
            return false;
    return true;
}

/* The hold's command on s (anchored at s first when it is not). On an error (a state whose
 * speeds overflow the arm's model) *cmd is the last command again, never a NaN. */
static sr_status hold_step(sr_arm_exec_t *exec, const sr_arm_exec_joints_t *s,
                           sr_arm_exec_cmd_t *cmd)
{
    sr_status st = SR_OK;
    if (!exec->hold_anchored) {
        st = sr_reach_hold(&exec->hold, &exec->cfg.reach, s->q);
        exec->hold_anchored = st == SR_OK;
    }
    sr_arm_exec_cmd_t out;
    if (st == SR_OK)
        st = sr_reach_step(&exec->hold, s->q, s->qdot, exec->cfg.dt, out.torque);
    if (st == SR_OK)
        exec->last_cmd = out;
    *cmd = exec->last_cmd;
    return st;
}

sr_status sr_arm_exec_hold(sr_arm_exec_t *exec, const sr_arm_exec_joints_t *s,
                           sr_arm_exec_cmd_t *cmd)
{
    if (exec == NULL || s == NULL || cmd == NULL)
        return SR_E_ARG;
    if (!exec->initialised)
        return SR_E_LIFECYCLE;
    *cmd = exec->last_cmd;
    if (!joints_finite(s))
        return SR_E_NOT_FINITE;
    return hold_step(exec, s, cmd);
}

/* The start velocity moved towards zero by `shift` times at most tol_v per joint. */
static void shift_start(sr_reach_segment_t *seg, const double v0[SR_REACH_N_JOINTS],
                        double tol_v, double shift)
{
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        seg->v0[i] = v0[i] - shift * fmin(fmax(v0[i], -tol_v), tol_v);
}

static bool plans(const sr_reach_config_t *rc, const sr_reach_segment_t *seg)
{
    sr_reach_profile_t prof;
    return sr_reach_profile_plan(rc, seg, &prof, NULL) == SR_OK;
}

/* The least shift of the measured start velocity v0 (bisection) at which seg plans with its
 * v1 scaled by v1_scale (1: as requested, 0: at rest). On success seg->v0 is shifted by it
 * (seg->v1 is left as requested) and *shift is the fraction; false, seg untouched, if even
 * the full shift does not plan. SR_ARM_EXEC_START_BISECT + 1 plans. */
static bool shift_to_plan(const sr_reach_config_t *rc, sr_reach_segment_t *seg,
                          const double v0[SR_REACH_N_JOINTS], double v1_scale, double *shift)
{
    sr_reach_segment_t trial = *seg;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        trial.v1[i] = v1_scale * seg->v1[i];
    shift_start(&trial, v0, rc->tol_v, 1.0);
    if (!plans(rc, &trial))
        return false;
    double ok = 1.0, bad = 0.0; /* plans at ok, not at bad */
    for (int k = 0; k < SR_ARM_EXEC_START_BISECT; ++k) {
        const double mid = bad + 0.5 * (ok - bad);
        shift_start(&trial, v0, rc->tol_v, mid);
        if (plans(rc, &trial))
            ok = mid;
        else
            bad = mid;
    }
    shift_start(seg, v0, rc->tol_v, ok);
    *shift = ok;
    return true;
}

/* Starts the reach of exec->params from the measured start. A way-point velocity the ramp
 * cannot honour is lowered (sr_reach_clip_v1); a start velocity from which not even v1 = 0
 * plans is shifted, and v1 then lowered if need be (sr/arm_exec.h). On success
 * exec->params[6..7] is the v1 executed. */
static sr_status start_reach(sr_arm_exec_t *exec)
{
    const sr_reach_config_t *rc = &exec->cfg.reach;
    sr_reach_segment_t seg, run;
    double scale = 1.0, shift = 0.0;
    exec->ctl.started = false; /* as a refused sr_reach_start leaves it */
    exec->start_shift = 0.0;
    exec->v1_scale = 1.0;
    sr_status st = sr_reach_segment_from_params(rc, exec->params, &seg);
    if (st == SR_OK)
        st = sr_reach_clip_v1(rc, &seg, &run, &scale);
    if (st == SR_E_RAMP_INFEASIBLE) {
        /* Not even v1 = 0 plans from the measured start: a matter of the measurement, if a
         * shift within tol_v makes it plan, at the requested v1 or else at rest. */
        const double v0[SR_REACH_N_JOINTS] = {seg.v0[0], seg.v0[1]};
        if (!shift_to_plan(rc, &seg, v0, 1.0, &shift) &&
            !shift_to_plan(rc, &seg, v0, 0.0, &shift))
            return st;
        st = sr_reach_clip_v1(rc, &seg, &run, &scale);
    }
    if (st == SR_OK)
        st = sr_reach_start(&exec->ctl, rc, &run);
    if (st != SR_OK)
        return st;
    exec->start_shift = shift;
    exec->v1_scale = scale;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        exec->params[SR_REACH_P_V1_PAN + i] = run.v1[i];
    if (shift > 0.0)
        sr_log_write(&exec->log, SR_LOG_INFO, "arm_exec: start velocity shifted to plan");
    if (scale < 1.0) {
        exec->v1_clips += 1;
        sr_log_write(&exec->log, SR_LOG_INFO, "arm_exec: way-point velocity lowered to plan");
    }
    return SR_OK;
}

/* Binds action `index`'s start from s, refines, and starts its reach. exec->params holds
 * what it runs on (as far as it got) whatever the outcome. */
static sr_status start_action(sr_arm_exec_t *exec, int32_t index, const sr_arm_exec_joints_t *s,
                              int64_t tick, int64_t now_us)
{
    const sr_chain_action_t *act = &exec->chain.actions[index];
    double start[SR_REACH_N_START];
    sr_status st = sr_reach_start_params(s->q, s->qdot, start);
    if (st == SR_OK)
        st = sr_exec_action_params_(&exec->refiner, &exec->chain, index, start, &exec->log,
                                    exec->params);
    if (st == SR_OK)
        st = start_reach(exec);
    exec->predicted = st == SR_OK ? sr_exec_refiner_predict_(&exec->refiner, act->type,
                                                             exec->params, act->n_params)
                                  : -1.0;
    exec->index = index;
    exec->start_tick = tick;
    exec->start_us = now_us;
    return st;
}

static void emit(const sr_arm_exec_t *exec, int64_t tick, int64_t now_us, sr_status status)
{
    sr_exec_emit_(&SR_EXEC_ACTION_VIEW_(exec), tick, now_us, status);
}

/* The end of the chain or a failure: the hold begins where the arm is now. */
static sr_status finish(sr_arm_exec_t *exec, sr_exec_state state, sr_status status,
                        const sr_arm_exec_joints_t *s, sr_arm_exec_cmd_t *cmd)
{
    exec->state = state;
    exec->last_status = status;
    exec->hold_anchored = false;
    const sr_status result =
        sr_exec_chain_end_(&exec->log, state, status, "arm_exec: chain done, holding");
    (void)hold_step(exec, s, cmd); /* the chain's end is reported whatever the hold says */
    return result;
}

/* A holding state's step: the hold's command, and `result`. */
static sr_status held(sr_arm_exec_t *exec, const sr_arm_exec_joints_t *s, sr_arm_exec_cmd_t *cmd,
                      sr_status result)
{
    const sr_status st = hold_step(exec, s, cmd);
    return st == SR_OK ? result : st;
}

sr_status sr_arm_exec_step(sr_arm_exec_t *exec, const sr_arm_exec_joints_t *s, int64_t tick,
                           sr_arm_exec_cmd_t *cmd)
{
    if (exec == NULL || s == NULL || cmd == NULL)
        return SR_E_ARG;
    if (!exec->initialised) {
        *cmd = (sr_arm_exec_cmd_t){{0.0, 0.0}};
        return SR_E_LIFECYCLE;
    }
    *cmd = exec->last_cmd;
    if (!joints_finite(s))
        return SR_E_NOT_FINITE;
    switch (exec->state) {
    case SR_EXEC_IDLE:
        return held(exec, s, cmd, SR_IDLE);
    case SR_EXEC_DONE:
        return held(exec, s, cmd, SR_DONE);
    case SR_EXEC_FAILED:
        return held(exec, s, cmd, exec->last_status);
    case SR_EXEC_LOADED:
    case SR_EXEC_RUNNING:
        break;
    }

    const int64_t now = sr_clock_now_us(exec->clock);
    if (exec->state == SR_EXEC_LOADED) {
        exec->state = SR_EXEC_RUNNING;
        const sr_status st = start_action(exec, 0, s, tick, now);
        if (st != SR_OK) {
            emit(exec, tick, now, st);
            return finish(exec, SR_EXEC_FAILED, st, s, cmd);
        }
    }
    /* Each pass either returns or starts the next action: at most n_actions passes, so a
     * chain whose post-conditions all hold already ends on this tick. */
    for (int32_t pass = 0; pass <= exec->chain.n_actions; ++pass) {
        sr_arm_exec_cmd_t out;
        const sr_status st = sr_exec_action_outcome_(
            sr_reach_step(&exec->ctl, s->q, s->qdot, exec->cfg.dt, out.torque), now,
            exec->start_us, tick, exec->start_tick, exec->cfg.dt, exec->cfg.action_time_limit);
        if (st == SR_OK) {
            *cmd = out;
            exec->last_cmd = out;
            return SR_OK;
        }
        if (st != SR_DONE) {
            emit(exec, tick, now, st);
            return finish(exec, SR_EXEC_FAILED, st, s, cmd);
        }
        emit(exec, tick, now, SR_OK);
        if (exec->index + 1 >= exec->chain.n_actions)
            return finish(exec, SR_EXEC_DONE, SR_OK, s, cmd);
        /* The next reach starts from the measured state: no stop in between. */
        const sr_status st2 = start_action(exec, exec->index + 1, s, tick, now);
        if (st2 != SR_OK) {
            emit(exec, tick, now, st2);
            return finish(exec, SR_EXEC_FAILED, st2, s, cmd);
        }
    }
    return finish(exec, SR_EXEC_FAILED, SR_E_LIFECYCLE, s, cmd); /* unreachable by the bound */
}
