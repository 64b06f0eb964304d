/* The arm world in ODE: two PowerCube-like joints of the arm the paper draws letters with
 * (pan about the vertical, then tilt), one link carrying the tool. No LCM here: the arm plant
 * (arm_plant.c) wraps this module; tests drive it directly.
 *
 * Frames: world z up, origin at the joint centre, where the pan and tilt axes meet. At
 * q = (0, 0) the link points along +x. The tool tip is at
 *     p(q) = L (cos q2 cos q1, cos q2 sin q1, sin q2):
 * positive pan turns the link towards +y, positive tilt raises the tip. */
#ifndef SIM_ARM_WORLD_H
#define SIM_ARM_WORLD_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SIM_ARM_N_JOINTS 2
#define SIM_ARM_PAN 0
#define SIM_ARM_TILT 1
#define SIM_ARM_CONTROL_PERIOD 0.01      /* one sim_arm_step [s]: SR_CONTROL_PERIOD_S */
#define SIM_ARM_CONTROL_PERIOD_US 10000
#define SIM_ARM_STEPS_PER_PERIOD 10      /* ODE steps per period: the servo runs at 1 kHz */

/* X(name, value, description): one list for the codes and sim_arm_status_str(). */
#define SIM_ARM_STATUS_LIST(X)                                                           \
    X(SIM_ARM_OK, 0, "ok")                                                               \
    X(SIM_ARM_E_INVALID, -1, "a value is out of range (joint stops, speed, parameters)") \
    X(SIM_ARM_E_NOMEM, -2, "out of memory")                                              \
    X(SIM_ARM_E_NOT_FINITE, -3, "a value is NaN or infinite")

#define SIM_ARM_STATUS_ENUM_(name, value, text) name = value,
enum { SIM_ARM_STATUS_LIST(SIM_ARM_STATUS_ENUM_) };
#undef SIM_ARM_STATUS_ENUM_

const char *sim_arm_status_str(int status);

/* One joint: a servo (torque source with the module's limits), its gear's friction and the
 * mechanical stops. */
typedef struct sim_arm_joint_params {
    double torque_limit;   /* the servo clips its command to +-this [N m] */
    double velocity_limit; /* the servo holds |qdot| <= this, braking with up to the torque
                              limit [rad/s] */
    double accel_limit;    /* the servo lowers its torque so that it never drives the joint
                              faster than this [rad/s^2] (and ramps a stop at this rate) */
    double viscous;        /* gear friction: viscous part [N m s/rad] ... */
    double coulomb;        /* ... and Coulomb part, sticking below it [N m] */
    double lo_stop, hi_stop; /* hard stops [rad] */
} sim_arm_joint_params;

/* Every physical constant of the arm (docs/simulator.md, "The arm", gives the sources). */
typedef struct sim_arm_params {
    sim_arm_joint_params joint[SIM_ARM_N_JOINTS];
    double link_length;   /* joint centre to tool tip, L [m] */
    double tube_mass;     /* the link's tube, a solid cylinder from the joint centre to L [kg] */
    double tube_radius;   /* [m] */
    double tip_mass;      /* the distal module and tool, a cube ... [kg] */
    double tip_size;      /* ... of this edge [m] ... */
    double tip_offset;    /* ... centred this far from the joint centre [m] */
    double tilt_module_mass; /* the tilt module, a cube centred on the joint centre, turned
                                by the pan joint [kg] ... */
    double tilt_module_size; /* ... of this edge [m] */
    double gravity;       /* [m/s^2] */
    double stop_stiffness, stop_damping; /* the stops' buffers [N m/rad, N m s/rad] */
} sim_arm_params;

void sim_arm_params_default(sim_arm_params *p);

/* SIM_ARM_OK, or SIM_ARM_E_INVALID naming the first problem in *why (if not NULL). */
int sim_arm_params_validate(const sim_arm_params *p, const char **why);

/* The link's mass, its centre's distance from the joint centre, and its moment of inertia
 * about the tilt axis (through the joint centre), as the world builds them. */
void sim_arm_link_inertia(const sim_arm_params *p, double *mass, double *com, double *inertia);

/* The initial state of an episode. */
typedef struct sim_arm_init {
    uint64_t seed;    /* reseeds ODE's global RNG (dRandSetSeed); the arm draws nothing */
    double q[SIM_ARM_N_JOINTS];    /* within the stops [rad] */
    double qdot[SIM_ARM_N_JOINTS]; /* |qdot| <= the velocity limit [rad/s] */
} sim_arm_init;

typedef struct sim_arm_state {
    int64_t tick;     /* control periods since the reset */
    double time;      /* tick * control period [s] */
    double q[SIM_ARM_N_JOINTS];      /* encoder angles [rad] */
    double qdot[SIM_ARM_N_JOINTS];   /* [rad/s] */
    double torque[SIM_ARM_N_JOINTS]; /* the servo's torque, mean over the last period (after
                                        clipping and the limits; without friction) [N m] */
    double tool[3];   /* tool tip in the world frame [m] */
    int stopping;     /* the last period was a servo stop (sim_arm_step_stop) */
} sim_arm_state;

/* Both bodies' position, quaternion, linear and angular velocity, the servo torques and the
 * tick: what two runs must agree on, bit for bit. */
#define SIM_ARM_N_BODIES 2
#define SIM_ARM_SNAPSHOT_LEN (SIM_ARM_N_BODIES * 13 + SIM_ARM_N_JOINTS + 1)

typedef struct sim_arm sim_arm;

/* A world with the given parameters (NULL: defaults) at q = qdot = 0; NULL if the
 * parameters are invalid or memory runs out. Calls dInitODE2 on first use. */
sim_arm *sim_arm_create(const sim_arm_params *params);
void sim_arm_destroy(sim_arm *w);

/* Checks an initial state: finite (SIM_ARM_E_NOT_FINITE), within the stops and the velocity
 * limits (SIM_ARM_E_INVALID); *why names the problem. */
int sim_arm_validate_init(const sim_arm_params *p, const sim_arm_init *init, const char **why);
/* The same checks, as the reason the plant publishes: SIM_RESET_OK or the SIM_RESET_* code
 * (sim_reset.h) of the first problem, named in *why if not NULL. */
int sim_arm_init_reason(const sim_arm_params *p, const sim_arm_init *init, const char **why);

/* Rebuilds both bodies and every joint from init (after validating it), so the same init and
 * the same commands give bit-identical trajectories. On error the world is unchanged. */
int sim_arm_reset(sim_arm *w, const sim_arm_init *init);

/* One control period with these torque commands [N m] (pan, tilt). A command that is not
 * finite is refused: SIM_ARM_E_NOT_FINITE and the world does not move. */
int sim_arm_step(sim_arm *w, const double torque[SIM_ARM_N_JOINTS]);

/* One control period of the servos' own stop: each joint's speed ramps to zero at its
 * acceleration limit (within the torque limit) and is held there, so the arm stops and holds
 * its pose against gravity. The plant's watchdog and FLAG_STOP use it. */
int sim_arm_step_stop(sim_arm *w);

void sim_arm_get_state(const sim_arm *w, sim_arm_state *out);
void sim_arm_snapshot(const sim_arm *w, double out[SIM_ARM_SNAPSHOT_LEN]);
const sim_arm_params *sim_arm_get_params(const sim_arm *w);

/* p(q) of the header comment, for the given link length. */
void sim_arm_tool_position(double link_length, const double q[SIM_ARM_N_JOINTS],
                           double out[3]);

/* Recoverable ODE solver messages counted while an arm world existed (the handler is ODE's
 * one global; see arm_world.c). */
int64_t sim_arm_solver_messages(void);

#ifdef __cplusplus
}
#endif
#endif
