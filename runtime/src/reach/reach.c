/* reach: configuration, the 8-parameter action and the tracking controller
 * (docs/reach.md, "Controller").
 *
 * Computed-torque PID: the PID acts in acceleration units and is scaled by the model inertia,
 * so one set of gains keeps the same closed-loop poles on the pan whether the link is level
 * (J ~ 0.58 kg m^2) or steep (J ~ 0.02 at 1.4 rad), where torque-unit gains tuned for the
 * level arm would make the 100 Hz loop unstable. */
#include "sr/reach.h"

#include <math.h>
#include <stddef.h>

#include "sr/config.h"

_Static_assert(SR_REACH_N_PARAMS <= SR_MAX_PARAMS_PER_ACTION, "reach parameters per action");
_Static_assert(SR_REACH_N_START * 2 == SR_REACH_N_PARAMS, "start and goal halves");

sr_status sr_reach_config_default(sr_reach_config_t *cfg)
{
    if (cfg == NULL)
        return SR_E_ARG;
    *cfg = (sr_reach_config_t){
        .q_lo = {SR_REACH_PAN_LO, SR_REACH_TILT_LO},
        .q_hi = {SR_REACH_PAN_HI, SR_REACH_TILT_HI},
        .v_max = {SR_REACH_V_MAX, SR_REACH_V_MAX},
        .a_max = {SR_REACH_A_MAX, SR_REACH_A_MAX},
        .v_cruise = {SR_REACH_V_CRUISE, SR_REACH_V_CRUISE},
        .accel = {SR_REACH_ACCEL, SR_REACH_ACCEL},
        .torque_max = {SR_REACH_TORQUE_MAX, SR_REACH_TORQUE_MAX},
        .pan_inertia = SR_REACH_PAN_INERTIA,
        .pan_link_inertia = SR_REACH_PAN_LINK_INERTIA,
        .tilt_inertia = SR_REACH_TILT_INERTIA,
        .viscous = {SR_REACH_VISCOUS, SR_REACH_VISCOUS},
        .gravity_torque = SR_REACH_GRAVITY_TORQUE,
        .kp = SR_REACH_KP,
        .kd = SR_REACH_KD,
        .ki = SR_REACH_KI,
        .i_max = SR_REACH_I_MAX,
        .tol_q = SR_REACH_TOL_Q,
        .tol_v = SR_REACH_TOL_V,
        .overrun = SR_REACH_OVERRUN_S,
    };
    return SR_OK;
}

sr_status sr_reach_config_validate(const sr_reach_config_t *c)
{
    if (c == NULL)
        return SR_E_ARG;
    const double scalars[] = {c->pan_inertia, c->pan_link_inertia, c->tilt_inertia,
                              c->gravity_torque, c->kp, c->kd, c->ki, c->i_max,
                              c->tol_q, c->tol_v, c->overrun};
    for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; ++k)
        if (!isfinite(scalars[k]))
            return SR_E_CONFIG;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        const double v[] = {c->q_lo[i], c->q_hi[i], c->v_max[i], c->a_max[i], c->v_cruise[i],
                            c->accel[i], c->torque_max[i], c->viscous[i]};
        for (size_t k = 0; k < sizeof v / sizeof v[0]; ++k)
            if (!isfinite(v[k]))
                return SR_E_CONFIG;
        if (!(c->q_lo[i] < c->q_hi[i]) || !(c->v_max[i] > 0.0) || !(c->a_max[i] > 0.0)
            || !(c->v_cruise[i] > 0.0 && c->v_cruise[i] <= c->v_max[i])
            || !(c->accel[i] > 0.0 && c->accel[i] <= c->a_max[i])
            || !(c->torque_max[i] > 0.0) || !(c->viscous[i] >= 0.0))
            return SR_E_CONFIG;
        /* one control period must not step over the whole window at the top speed */
        if (2.0 * c->tol_q < c->v_max[i] * SR_CONTROL_PERIOD_S)
            return SR_E_CONFIG;
    }
    if (!(c->pan_inertia > 0.0) || !(c->pan_link_inertia >= 0.0) || !(c->tilt_inertia > 0.0)
        || !(c->gravity_torque >= 0.0) || !(c->kp > 0.0) || !(c->kd > 0.0) || !(c->ki >= 0.0)
        || !(c->i_max >= 0.0) || !(c->tol_q > 0.0) || !(c->tol_v > 0.0) || !(c->overrun > 0.0))
        return SR_E_CONFIG;
    /* the servo must at least hold the level arm */
    if (!(c->gravity_torque < c->torque_max[SR_REACH_TILT]))
        return SR_E_CONFIG;
    return SR_OK;
}

sr_status sr_reach_start_params(const double q[SR_REACH_N_JOINTS],
                                const double qdot[SR_REACH_N_JOINTS],
                                double start[SR_REACH_N_START])
{
    if (q == NULL || qdot == NULL || start == NULL)
        return SR_E_ARG;
    start[SR_REACH_P_Q0_PAN] = q[SR_REACH_PAN];
    start[SR_REACH_P_Q0_TILT] = q[SR_REACH_TILT];
    start[SR_REACH_P_V0_PAN] = qdot[SR_REACH_PAN];
    start[SR_REACH_P_V0_TILT] = qdot[SR_REACH_TILT];
    return SR_OK;
}

sr_status sr_reach_segment_from_params(const sr_reach_config_t *cfg,
                                       const double params[SR_REACH_N_PARAMS],
                                       sr_reach_segment_t *seg)
{
    if (cfg == NULL || params == NULL || seg == NULL)
        return SR_E_ARG;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        seg->q0[i] = params[SR_REACH_P_Q0_PAN + i];
        seg->v0[i] = params[SR_REACH_P_V0_PAN + i];
        seg->q1[i] = params[SR_REACH_P_Q1_PAN + i];
        seg->v1[i] = params[SR_REACH_P_V1_PAN + i];
        seg->vc[i] = cfg->v_cruise[i];
        seg->a[i] = cfg->accel[i];
    }
    return SR_OK;
}

sr_status sr_reach_start(sr_reach_t *r, const sr_reach_config_t *cfg,
                         const sr_reach_segment_t *seg)
{
    if (r == NULL)
        return SR_E_ARG;
    r->started = false;
    r->holding = false;
    sr_reach_profile_t prof;
    const sr_status st = sr_reach_profile_plan(cfg, seg, &prof, NULL);
    if (st != SR_OK)
        return st;
    r->cfg = cfg;
    r->prof = prof;
    r->t = 0.0;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        r->integ[i] = 0.0;
        r->err[i] = 0.0;
        r->saturated[i] = false;
    }
    r->steps = 0;
    r->started = true;
    return SR_OK;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

sr_status sr_reach_hold(sr_reach_t *r, const sr_reach_config_t *cfg,
                        const double q_ref[SR_REACH_N_JOINTS])
{
    if (r == NULL || cfg == NULL || q_ref == NULL)
        return SR_E_ARG;
    r->started = false;
    r->holding = false;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        if (!isfinite(q_ref[i]))
            return SR_E_NOT_FINITE;
    if (sr_reach_config_validate(cfg) != SR_OK)
        return SR_E_CONFIG;
    /* At rest at one position: a profile of duration 0 (docs/reach.md, equal positions),
     * after whose end the reference stays at q1 with zero velocity. */
    sr_reach_segment_t seg;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        seg.q0[i] = seg.q1[i] = clamp(q_ref[i], cfg->q_lo[i], cfg->q_hi[i]);
        seg.v0[i] = seg.v1[i] = 0.0;
        seg.vc[i] = cfg->v_cruise[i];
        seg.a[i] = cfg->accel[i];
    }
    const sr_status st = sr_reach_start(r, cfg, &seg);
    r->holding = st == SR_OK;
    return st;
}

bool sr_reach_post(const sr_reach_t *r, const double q[SR_REACH_N_JOINTS],
                   const double qdot[SR_REACH_N_JOINTS])
{
    if (r == NULL || q == NULL || qdot == NULL || !r->started)
        return false;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        const sr_reach_joint_profile_t *j = &r->prof.joint[i];
        if (!(fabs(q[i] - j->p1) <= r->cfg->tol_q && fabs(qdot[i] - j->v1) <= r->cfg->tol_v))
            return false;
    }
    return true;
}

/* The reference; past a joint's end it runs on at v1, but never beyond the joint limits. */
static void reference(const sr_reach_t *r, double t, double q[SR_REACH_N_JOINTS],
                      double qd[SR_REACH_N_JOINTS])
{
    sr_reach_profile_eval(&r->prof, t, q, qd, NULL);
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        const double c = clamp(q[i], r->cfg->q_lo[i], r->cfg->q_hi[i]);
        if (c != q[i]) {
            q[i] = c;
            qd[i] = 0.0;
        }
    }
}

sr_status sr_reach_step(sr_reach_t *r, const double q[SR_REACH_N_JOINTS],
                        const double qdot[SR_REACH_N_JOINTS], double dt,
                        double torque[SR_REACH_N_JOINTS])
{
    if (r == NULL || q == NULL || qdot == NULL || torque == NULL)
        return SR_E_ARG;
    if (!r->started || r->cfg == NULL)
        return SR_E_LIFECYCLE;
    if (!isfinite(dt))
        return SR_E_NOT_FINITE;
    if (!(dt > 0.0))
        return SR_E_ARG;
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i)
        if (!isfinite(q[i]) || !isfinite(qdot[i]))
            return SR_E_NOT_FINITE;
    const sr_reach_config_t *c = r->cfg;
    if (!r->holding) {
        if (sr_reach_post(r, q, qdot))
            return SR_DONE;
        if (r->t > r->prof.duration + c->overrun)
            return SR_E_TIMEOUT;
    }

    double qr[SR_REACH_N_JOINTS], qdr[SR_REACH_N_JOINTS];
    double qr_next[SR_REACH_N_JOINTS], qdr_next[SR_REACH_N_JOINTS];
    reference(r, r->t, qr, qdr);
    reference(r, r->t + dt, qr_next, qdr_next);

    /* Model at the measured pose: the pan's inertia turns with the tilt, and so do the
     * velocity-product torques that come with it (Lagrange: d/dt (J_pan qd_pan) = tau_pan). */
    const double ct = cos(q[SR_REACH_TILT]), st = sin(q[SR_REACH_TILT]);
    const double dj = -2.0 * c->pan_link_inertia * st * ct; /* dJ_pan / dq_tilt */
    const double inertia[SR_REACH_N_JOINTS] = {c->pan_inertia + c->pan_link_inertia * ct * ct,
                                               c->tilt_inertia};
    const double bias[SR_REACH_N_JOINTS] = {
        dj * qdot[SR_REACH_PAN] * qdot[SR_REACH_TILT],
        -0.5 * dj * qdot[SR_REACH_PAN] * qdot[SR_REACH_PAN] + c->gravity_torque * ct};

    double e[SR_REACH_N_JOINTS], tau[SR_REACH_N_JOINTS];
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        e[i] = qr[i] - q[i];
        const double ed = qdr[i] - qdot[i];
        /* the mean reference acceleration over the period the torque is held for */
        const double ff = (qdr_next[i] - qdr[i]) / dt;
        const double acc = ff + c->kp * e[i] + c->kd * ed + c->ki * r->integ[i];
        tau[i] = inertia[i] * acc + c->viscous[i] * qdr[i] + bias[i];
        /* Finite but absurd measured speeds overflow the model (inf - inf): no torque is
         * better than a wrong one, and nothing of the controller's state changes. */
        if (!isfinite(tau[i]))
            return SR_E_NOT_FINITE;
    }
    for (int i = 0; i < SR_REACH_N_JOINTS; ++i) {
        const double lim = c->torque_max[i];
        r->saturated[i] = fabs(tau[i]) > lim;
        /* Anti-windup: no integration that would push a clipped command further out. */
        if (!(r->saturated[i] && tau[i] * e[i] > 0.0)) {
            r->integ[i] += e[i] * dt;
            if (c->ki > 0.0)
                r->integ[i] = clamp(r->integ[i], -c->i_max / c->ki, c->i_max / c->ki);
            else
                r->integ[i] = 0.0;
        }
        r->err[i] = e[i];
        torque[i] = clamp(tau[i], -lim, lim);
    }
    if (!r->holding) { /* a hold's reference never changes: its time stays at 0 */
        r->t += dt;
        r->steps += 1;
    }
    return SR_OK;
}
