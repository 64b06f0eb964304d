/* The arm world in ODE (see arm_world.h and docs/simulator.md, "The arm").
 *
 * Each joint is an ODE hinge (its stops are the hard stops) plus two angular motors on the
 * same axis, both exact velocity-level constraints solved with the rest of the step:
 * - the servo: two rows bounding the joint's next velocity to a window [v_lo, v_hi], with
 *   force bounds chosen so that inside the window the net servo torque is exactly the clipped
 *   command, and at an edge the servo gives up torque (acceleration limit: down to zero) or
 *   brakes (velocity limit: down to minus the torque limit);
 * - the gear's Coulomb friction: one row towards zero velocity bounded by the friction
 *   torque, so the joint sticks below it.
 * The viscous friction is an explicit torque. Nothing collides: the arm moves in free space. */
#include "arm_world.h"

#include "sim_reset.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#include "sr/config.h"

#define PHYSICS_STEP (SIM_ARM_CONTROL_PERIOD / SIM_ARM_STEPS_PER_PERIOD)
/* ODE's default in double precision, set explicitly: it regularises the parallel rows on
 * each axis (servo, friction, stop) and costs a velocity error of 1e-7 rad/s per N m. */
#define MOTOR_CFM 1e-10

_Static_assert(SIM_ARM_CONTROL_PERIOD_US == SR_CONTROL_PERIOD_US, "the runtime's period");
/* sim_arm_params_validate reads the parameters as one array of doubles: every field is one */
_Static_assert(sizeof(sim_arm_params) % sizeof(double) == 0, "params: doubles only");

typedef struct arm_joint {
    dJointID hinge;
    dJointID servo;    /* AMotor, axis 0: upper edge of the window, axis 1: lower edge */
    dJointID friction; /* AMotor, one axis */
    dJointFeedback feedback; /* the servo's constraint torque */
    double explicit_torque;  /* the servo's part applied as a plain torque this step */
    dVector3 axis;           /* the axis the rows of this step act along (the step turns it) */
} arm_joint;

struct sim_arm {
    sim_arm_params p;
    dWorldID world;
    dBodyID pan;  /* carries the tilt module */
    dBodyID link; /* tube, distal module and tool */
    arm_joint j[SIM_ARM_N_JOINTS];
    double link_com; /* body origin (centre of mass) from the joint centre along the link */
    double torque_mean[SIM_ARM_N_JOINTS]; /* the servos' torques over the last period */
    int stopping;
    int64_t tick;
};

static int ode_users;
static int64_t solver_messages;
static dMessageFunction *previous_handler;

const char *sim_arm_status_str(int status)
{
#define SIM_ARM_STATUS_CASE_(name, value, text) \
    case name:                                  \
        return text;
    switch (status) {
        SIM_ARM_STATUS_LIST(SIM_ARM_STATUS_CASE_)
    default:
        return "unknown status";
    }
#undef SIM_ARM_STATUS_CASE_
}

/* Counted, then passed on: in a process that also runs a soccer world, its counter sees the
 * message too. */
static void count_ode_message(int num, const char *msg, va_list ap)
{
    solver_messages++;
    if (previous_handler)
        previous_handler(num, msg, ap);
}

int64_t sim_arm_solver_messages(void)
{
    return solver_messages;
}

/* ---- parameters ------------------------------------------------------------------------- */

void sim_arm_params_default(sim_arm_params *p)
{
    memset(p, 0, sizeof *p);
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        sim_arm_joint_params *j = &p->joint[i];
        /* The wrist-size modules of the PowerCube-built LWA arm (ipa320/schunk_modular_robotics
           lwa.urdf.xacro: efforts 41.6, 20.1 and 9.6 N m, velocity 2.0 rad/s on every joint).
           20.1 N m holds the link level (11.0 N m) with margin. */
        j->torque_limit = 20.1;
        j->velocity_limit = 2.0;
        /* Our choice: top speed in 0.2 s. Below what the torque could give the light link, so
           moves are acceleration-limited, as a module's ramp makes them. */
        j->accel_limit = 10.0;
        /* Harmonic-drive friction, our choice: 1 N m at top speed plus 0.4 N m dry (5 % and
           2 % of the torque limit). The LWA's URDF damping, 5-10 N m s/rad, would damp this
           link critically or more. */
        j->viscous = 0.5;
        j->coulomb = 0.4;
    }
    p->joint[SIM_ARM_PAN].lo_stop = -170.0 * M_PI / 180.0;
    p->joint[SIM_ARM_PAN].hi_stop = 170.0 * M_PI / 180.0;
    /* the LWA's tilt joints: +-1.97 rad */
    p->joint[SIM_ARM_TILT].lo_stop = -1.97;
    p->joint[SIM_ARM_TILT].hi_stop = 1.97;

    p->link_length = 0.6;
    p->tube_mass = 1.0;     /* 70 mm aluminium tube with flanges */
    p->tube_radius = 0.035;
    p->tip_mass = 1.5;      /* a 70 mm module with the tool */
    p->tip_size = 0.07;
    p->tip_offset = 0.55;   /* its far face at the tool tip's plane */
    p->tilt_module_mass = 2.0;
    p->tilt_module_size = 0.09;
    p->gravity = 9.81;
    /* Rubber buffers: 20 N m of torque presses 1 mrad in; damping ratio about 0.5. */
    p->stop_stiffness = 2.0e4;
    p->stop_damping = 100.0;
}

const sim_arm_params *sim_arm_get_params(const sim_arm *w)
{
    return &w->p;
}

static int all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

int sim_arm_params_validate(const sim_arm_params *p, const char **why)
{
    const char *problem = NULL;
    if (!all_finite((const double *)(const void *)p, sizeof *p / sizeof(double))) {
        problem = "a parameter is not finite";
    } else if (!(p->link_length > 0.0 && p->tube_mass > 0.0 && p->tube_radius > 0.0 &&
                 p->tip_mass >= 0.0 && p->tip_size > 0.0 && p->tilt_module_mass > 0.0 &&
                 p->tilt_module_size > 0.0 && p->gravity >= 0.0)) {
        problem = "a length or mass is not positive";
    } else if (!(p->tip_offset > 0.0 && p->tip_offset <= p->link_length)) {
        problem = "tip_offset outside (0, link_length]";
    } else if (!(p->stop_stiffness > 0.0 && p->stop_damping >= 0.0)) {
        problem = "stop spring not positive";
    } else {
        for (int i = 0; i < SIM_ARM_N_JOINTS && !problem; i++) {
            const sim_arm_joint_params *j = &p->joint[i];
            if (!(j->torque_limit > 0.0 && j->velocity_limit > 0.0 && j->accel_limit > 0.0))
                problem = "a servo limit is not positive";
            else if (!(j->viscous >= 0.0 && j->coulomb >= 0.0))
                problem = "a friction coefficient is negative";
            else if (!(j->lo_stop < j->hi_stop && j->lo_stop > -M_PI && j->hi_stop < M_PI))
                problem = "stops not ordered within (-pi, pi)"; /* the hinge angle wraps */
        }
    }
    if (why)
        *why = problem;
    return problem ? SIM_ARM_E_INVALID : SIM_ARM_OK;
}

void sim_arm_link_inertia(const sim_arm_params *p, double *mass, double *com, double *inertia)
{
    const double L = p->link_length, r = p->tube_radius, s = p->tip_size;
    const double mt = p->tube_mass, mc = p->tip_mass, d = p->tip_offset;
    *mass = mt + mc;
    *com = (mt * 0.5 * L + mc * d) / (mt + mc);
    /* parallel axes: a cylinder across its axis, a cube about any axis */
    *inertia = mt * (3.0 * r * r + L * L) / 12.0 + mt * 0.25 * L * L + mc * s * s / 6.0 +
               mc * d * d;
}

void sim_arm_tool_position(double link_length, const double q[SIM_ARM_N_JOINTS],
                           double out[3])
{
    const double c2 = cos(q[SIM_ARM_TILT]);
    out[0] = link_length * c2 * cos(q[SIM_ARM_PAN]);
    out[1] = link_length * c2 * sin(q[SIM_ARM_PAN]);
    out[2] = link_length * sin(q[SIM_ARM_TILT]);
}

/* The checks of sim_arm_validate_init; *reason the SIM_RESET_* code (sim_reset.h). */
static int check_init(const sim_arm_params *p, const sim_arm_init *in, const char **why,
                      int *reason)
{
    const char *problem = NULL;
    int rc = SIM_ARM_OK;
    *reason = SIM_RESET_OK;
    if (!all_finite(in->q, SIM_ARM_N_JOINTS) || !all_finite(in->qdot, SIM_ARM_N_JOINTS)) {
        problem = "a joint value is not finite";
        rc = SIM_ARM_E_NOT_FINITE;
        *reason = SIM_RESET_NOT_FINITE;
    } else {
        for (int i = 0; i < SIM_ARM_N_JOINTS && !problem; i++) {
            const sim_arm_joint_params *j = &p->joint[i];
            if (in->q[i] < j->lo_stop || in->q[i] > j->hi_stop) {
                problem = i == SIM_ARM_PAN ? "pan angle outside its stops"
                                           : "tilt angle outside its stops";
                *reason = SIM_RESET_OUT_OF_STOPS;
            } else if (fabs(in->qdot[i]) > j->velocity_limit) {
                problem = i == SIM_ARM_PAN ? "pan speed beyond its velocity limit"
                                           : "tilt speed beyond its velocity limit";
                *reason = SIM_RESET_BAD_SPEED;
            }
        }
        if (problem)
            rc = SIM_ARM_E_INVALID;
    }
    if (why)
        *why = problem;
    return rc;
}

int sim_arm_validate_init(const sim_arm_params *p, const sim_arm_init *in, const char **why)
{
    int reason;
    return check_init(p, in, why, &reason);
}

int sim_arm_init_reason(const sim_arm_params *p, const sim_arm_init *in, const char **why)
{
    int reason;
    (void)check_init(p, in, why, &reason);
    return reason;
}

/* ---- building the world ------------------------------------------------------------------ */

static void destroy_ode_objects(sim_arm *w)
{
    if (w->world)
        dWorldDestroy(w->world); /* destroys bodies and joints */
    w->world = NULL;
}

/* Spring-damper to ERP/CFM, so the stop acts as that spring at any step size. */
static void set_stop_spring(dJointID hinge, double kp, double kd)
{
    const double h = PHYSICS_STEP;
    dJointSetHingeParam(hinge, dParamStopERP, h * kp / (h * kp + kd));
    dJointSetHingeParam(hinge, dParamStopCFM, 1.0 / (h * kp + kd));
    dJointSetHingeParam(hinge, dParamBounce, 0.0);
}

static dJointID make_amotor(dWorldID world, dBodyID b1, dBodyID b2, int n_axes,
                            const double axis[3])
{
    dJointID m = dJointCreateAMotor(world, 0);
    dJointAttach(m, b1, b2);
    dJointSetAMotorMode(m, dAMotorUser);
    dJointSetAMotorNumAxes(m, n_axes);
    static const int fmax_param[3] = {dParamFMax, dParamFMax2, dParamFMax3};
    static const int cfm_param[3] = {dParamCFM, dParamCFM2, dParamCFM3};
    for (int a = 0; a < n_axes; a++) {
        dJointSetAMotorAxis(m, a, 1, axis[0], axis[1], axis[2]); /* fixed in body 1 */
        dJointSetAMotorParam(m, fmax_param[a], 0.0);
        dJointSetAMotorParam(m, cfm_param[a], MOTOR_CFM);
    }
    return m;
}

/* Builds the arm at q = 0 (ODE takes the hinge angles to be zero as the axes are set), then
 * turns it to init's pose and speeds. */
static void build_world(sim_arm *w, const sim_arm_init *in)
{
    const sim_arm_params *p = &w->p;
    const double tilt_axis[3] = {0.0, -1.0, 0.0}; /* at q1 = 0: +q2 raises the tip (+x to +z) */
    const double pan_axis[3] = {0.0, 0.0, 1.0};
    dMass m, part;
    double mass, inertia;

    dRandSetSeed((unsigned long)in->seed);
    w->world = dWorldCreate();
    dWorldSetGravity(w->world, 0, 0, -p->gravity);
    sim_arm_link_inertia(p, &mass, &w->link_com, &inertia);

    w->pan = dBodyCreate(w->world);
    dMassSetBoxTotal(&m, p->tilt_module_mass, p->tilt_module_size, p->tilt_module_size,
                     p->tilt_module_size);
    dBodySetMass(w->pan, &m);
    dBodySetPosition(w->pan, 0, 0, 0);

    /* The link from its parts, in a frame at the joint centre with x along the link, then
       moved so that the body origin is the centre of mass (ODE requires it). */
    dMassSetCylinderTotal(&m, p->tube_mass, 1, p->tube_radius, p->link_length);
    dMassTranslate(&m, 0.5 * p->link_length, 0, 0);
    if (p->tip_mass > 0.0) {
        dMassSetBoxTotal(&part, p->tip_mass, p->tip_size, p->tip_size, p->tip_size);
        dMassTranslate(&part, p->tip_offset, 0, 0);
        dMassAdd(&m, &part);
    }
    dMassTranslate(&m, -m.c[0], -m.c[1], -m.c[2]);
    w->link = dBodyCreate(w->world);
    dBodySetMass(w->link, &m);
    dBodySetPosition(w->link, w->link_com, 0, 0);

    arm_joint *pan = &w->j[SIM_ARM_PAN], *tilt = &w->j[SIM_ARM_TILT];
    pan->hinge = dJointCreateHinge(w->world, 0);
    dJointAttach(pan->hinge, w->pan, 0);
    dJointSetHingeAnchor(pan->hinge, 0, 0, 0);
    dJointSetHingeAxis(pan->hinge, pan_axis[0], pan_axis[1], pan_axis[2]);
    pan->servo = make_amotor(w->world, w->pan, 0, 2, pan_axis);
    pan->friction = make_amotor(w->world, w->pan, 0, 1, pan_axis);

    tilt->hinge = dJointCreateHinge(w->world, 0);
    dJointAttach(tilt->hinge, w->link, w->pan);
    dJointSetHingeAnchor(tilt->hinge, 0, 0, 0);
    dJointSetHingeAxis(tilt->hinge, tilt_axis[0], tilt_axis[1], tilt_axis[2]);
    tilt->servo = make_amotor(w->world, w->link, w->pan, 2, tilt_axis);
    tilt->friction = make_amotor(w->world, w->link, w->pan, 1, tilt_axis);

    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        arm_joint *j = &w->j[i];
        dJointSetHingeParam(j->hinge, dParamLoStop, p->joint[i].lo_stop);
        dJointSetHingeParam(j->hinge, dParamHiStop, p->joint[i].hi_stop);
        set_stop_spring(j->hinge, p->stop_stiffness, p->stop_damping);
        dJointSetFeedback(j->servo, &j->feedback);
        j->explicit_torque = 0.0;
        w->torque_mean[i] = 0.0;
    }

    /* The pose: pan rotation Rz(q1); the link turned by q2 about the tilt axis after it. */
    const double q1 = in->q[SIM_ARM_PAN], q2 = in->q[SIM_ARM_TILT];
    const double qd1 = in->qdot[SIM_ARM_PAN], qd2 = in->qdot[SIM_ARM_TILT];
    dMatrix3 Rpan, Rtilt, Rlink;
    dRFromAxisAndAngle(Rpan, 0, 0, 1, q1);
    dRFromAxisAndAngle(Rtilt, tilt_axis[0], tilt_axis[1], tilt_axis[2], q2);
    dMultiply0(Rlink, Rpan, Rtilt, 3, 3, 3);
    dBodySetRotation(w->pan, Rpan);
    dBodySetRotation(w->link, Rlink);
    dBodySetAngularVel(w->pan, 0, 0, qd1);
    dVector3 axis_w, com_w;
    dBodyVectorToWorld(w->pan, tilt_axis[0], tilt_axis[1], tilt_axis[2], axis_w);
    dBodyVectorToWorld(w->link, w->link_com, 0, 0, com_w);
    const double omega[3] = {qd2 * axis_w[0], qd2 * axis_w[1], qd1 + qd2 * axis_w[2]};
    dBodySetPosition(w->link, com_w[0], com_w[1], com_w[2]);
    dBodySetAngularVel(w->link, omega[0], omega[1], omega[2]);
    dBodySetLinearVel(w->link, omega[1] * com_w[2] - omega[2] * com_w[1],
                      omega[2] * com_w[0] - omega[0] * com_w[2],
                      omega[0] * com_w[1] - omega[1] * com_w[0]);

    w->stopping = 0;
    w->tick = 0;
}

sim_arm *sim_arm_create(const sim_arm_params *params)
{
    sim_arm_params p;
    if (params)
        p = *params;
    else
        sim_arm_params_default(&p);
    if (sim_arm_params_validate(&p, NULL) != SIM_ARM_OK)
        return NULL;
    sim_arm *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->p = p;
    if (ode_users++ == 0) {
        dInitODE2(0); /* ODE counts its users: a soccer world in the same process is safe */
        previous_handler = dGetMessageHandler();
        dSetMessageHandler(count_ode_message);
    }
    sim_arm_init in;
    memset(&in, 0, sizeof in);
    build_world(w, &in);
    return w;
}

void sim_arm_destroy(sim_arm *w)
{
    if (!w)
        return;
    destroy_ode_objects(w);
    free(w);
    if (--ode_users == 0) {
        if (dGetMessageHandler() == count_ode_message) /* else a soccer world took over */
            dSetMessageHandler(previous_handler);
        dCloseODE();
    }
}

int sim_arm_reset(sim_arm *w, const sim_arm_init *init)
{
    int rc = sim_arm_validate_init(&w->p, init, NULL);
    if (rc != SIM_ARM_OK)
        return rc;
    destroy_ode_objects(w);
    build_world(w, init);
    return SIM_ARM_OK;
}

/* ---- the servo --------------------------------------------------------------------------- */

/* Sets one joint's servo and friction rows for the next ODE step. stop: the servo's own stop
 * (velocity ramped to zero); else the torque command tau (finite). */
static void servo_rows(sim_arm *w, int i, int stop, double tau)
{
    const sim_arm_joint_params *jp = &w->p.joint[i];
    arm_joint *j = &w->j[i];
    const double h = PHYSICS_STEP;
    const double qd = dJointGetHingeAngleRate(j->hinge);
    const double tmax = jp->torque_limit, vmax = jp->velocity_limit, dv = jp->accel_limit * h;
    double v_hi, v_lo, f_hi, f_lo, e;

    if (stop) {
        /* one row: the next speed a ramp step closer to zero, with up to the full torque */
        v_hi = qd > dv ? qd - dv : (qd < -dv ? qd + dv : 0.0);
        v_hi = fmin(fmax(v_hi, -vmax), vmax);
        v_lo = 0.0;
        f_hi = tmax;
        f_lo = 0.0;
        e = 0.0;
    } else {
        const double tc = fmin(fmax(tau, -tmax), tmax);
        /* Upper edge: the velocity limit, where the servo may brake down to -tmax; or, while
           it drives forwards, the acceleration limit, where it may give its torque up to 0. */
        double lu = -tmax, ul = tmax;
        v_hi = vmax;
        if (tc > 0.0 && qd + dv < vmax) {
            v_hi = qd + dv;
            lu = 0.0;
        }
        v_lo = -vmax;
        if (tc < 0.0 && qd - dv > -vmax) {
            v_lo = qd - dv;
            ul = 0.0;
        }
        /* A hair past the limit (the rates are exact to 1e-5), braking: keep the edges apart,
           or the two rows would coincide. */
        if (v_hi - v_lo < dv) {
            if (qd > 0.0)
                v_lo = v_hi - dv;
            else
                v_hi = v_lo + dv;
        }
        /* Net torque = e + f_up + f_down with f_up in [-f_hi, f_hi] towards v_hi and f_down
           in [-f_lo, f_lo] towards v_lo: both saturate inside the window (net tc), and at an
           edge the net spans [lu, tc] or [tc, ul]. */
        e = 0.5 * (lu + ul);
        f_hi = 0.5 * (tc - lu);
        f_lo = 0.5 * (ul - tc);
    }
    dJointSetAMotorParam(j->servo, dParamVel, v_hi);
    dJointSetAMotorParam(j->servo, dParamFMax, f_hi);
    dJointSetAMotorParam(j->servo, dParamVel2, v_lo);
    dJointSetAMotorParam(j->servo, dParamFMax2, f_lo);
    dJointSetAMotorParam(j->friction, dParamVel, 0.0);
    dJointSetAMotorParam(j->friction, dParamFMax, jp->coulomb);
    j->explicit_torque = e;
    dJointGetHingeAxis(j->hinge, j->axis);
    /* Explicit: the servo's share and the viscous friction (h b / I < 0.2 even with the link
       vertical, so explicit is stable). */
    dJointAddHingeTorque(j->hinge, e - jp->viscous * qd);
}

static double servo_torque(const sim_arm *w, int i)
{
    const arm_joint *j = &w->j[i];
    const double *t = j->feedback.t1, *a = j->axis;
    return j->explicit_torque + t[0] * a[0] + t[1] * a[1] + t[2] * a[2];
}

static void run_period(sim_arm *w, int stop, const double *torque)
{
    double sum[SIM_ARM_N_JOINTS] = {0.0, 0.0};
    for (int k = 0; k < SIM_ARM_STEPS_PER_PERIOD; k++) {
        for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
            servo_rows(w, i, stop, stop ? 0.0 : torque[i]);
        dWorldStep(w->world, PHYSICS_STEP);
        for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
            sum[i] += servo_torque(w, i);
    }
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
        w->torque_mean[i] = sum[i] / SIM_ARM_STEPS_PER_PERIOD;
    w->stopping = stop;
    w->tick++;
}

int sim_arm_step(sim_arm *w, const double torque[SIM_ARM_N_JOINTS])
{
    if (!all_finite(torque, SIM_ARM_N_JOINTS))
        return SIM_ARM_E_NOT_FINITE;
    run_period(w, 0, torque);
    return SIM_ARM_OK;
}

int sim_arm_step_stop(sim_arm *w)
{
    run_period(w, 1, NULL);
    return SIM_ARM_OK;
}

/* ---- state ------------------------------------------------------------------------------- */

void sim_arm_get_state(const sim_arm *w, sim_arm_state *out)
{
    memset(out, 0, sizeof *out);
    out->tick = w->tick;
    out->time = (double)w->tick * SIM_ARM_CONTROL_PERIOD;
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++) {
        out->q[i] = dJointGetHingeAngle(w->j[i].hinge);
        out->qdot[i] = dJointGetHingeAngleRate(w->j[i].hinge);
        out->torque[i] = w->torque_mean[i];
    }
    dVector3 tip;
    dBodyGetRelPointPos(w->link, w->p.link_length - w->link_com, 0, 0, tip);
    for (int k = 0; k < 3; k++)
        out->tool[k] = tip[k];
    out->stopping = w->stopping;
}

void sim_arm_snapshot(const sim_arm *w, double out[SIM_ARM_SNAPSHOT_LEN])
{
    const dBodyID bodies[SIM_ARM_N_BODIES] = {w->pan, w->link};
    size_t k = 0;
    for (int b = 0; b < SIM_ARM_N_BODIES; b++) {
        const dReal *v;
        v = dBodyGetPosition(bodies[b]);
        for (int i = 0; i < 3; i++)
            out[k++] = v[i];
        v = dBodyGetQuaternion(bodies[b]);
        for (int i = 0; i < 4; i++)
            out[k++] = v[i];
        v = dBodyGetLinearVel(bodies[b]);
        for (int i = 0; i < 3; i++)
            out[k++] = v[i];
        v = dBodyGetAngularVel(bodies[b]);
        for (int i = 0; i < 3; i++)
            out[k++] = v[i];
    }
    for (int i = 0; i < SIM_ARM_N_JOINTS; i++)
        out[k++] = w->torque_mean[i];
    out[k++] = (double)w->tick;
}
