/* The soccer world in ODE: a Pioneer-like differential-drive robot with a physical dribbler,
 * a FIFA size-5 ball and a RoboCup mid-size field. Two robots share the chassis and drive and
 * differ in how they hold the ball (docs/dribbler.md): "roller" (a back plate, two guide
 * posts and a driven roller) and "guide" (the paper's robot: a passive concave bar, no
 * driven parts). No LCM here: the plant loop (plant.c)
 * wraps this module; tests and the measurement program drive it directly.
 *
 * Frames: field frame x right, y up (the field's long side along x), z vertical, origin at
 * the centre spot. Robot frame: x forward along the heading, y to the left, origin at the
 * robot centre (midpoint of the driven wheels' axle). */
#ifndef SIM_SOCCER_WORLD_H
#define SIM_SOCCER_WORLD_H

#include <stdint.h>

#include "diff_drive.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Geometry shared with the runtime (docs/protocol.md). */
#define SIM_SOCCER_DRIBBLER_OFFSET 0.34 /* held ball centre ahead of the robot centre [m] */
#define SIM_SOCCER_CONTROL_PERIOD 0.01  /* one sim_soccer_step [s] */
#define SIM_SOCCER_CONTROL_PERIOD_US 10000 /* the same in utime [us] */
#define SIM_SOCCER_STEPS_PER_PERIOD 5   /* ODE steps per control period (500 Hz) */
#define SIM_SOCCER_FIELD_HALF_LENGTH 9.0 /* lines at x = +-9 m */
#define SIM_SOCCER_FIELD_HALF_WIDTH 6.0  /* lines at y = +-6 m */
#define SIM_SOCCER_WALL_MARGIN 1.0       /* walls 1 m outside the lines */

/* The robots, by the ids state_t.ROBOT_* and sim_ctrl_t carry. */
typedef enum sim_soccer_robot {
    SIM_ROBOT_ROLLER = 1, /* driven roller: brakes and turns with the ball */
    SIM_ROBOT_GUIDE = 2   /* the paper's robot: a passive concave ball guide */
} sim_soccer_robot;
#define SIM_SOCCER_BAR_MAX_SEGMENTS 15

/* "roller", "guide"; NULL for any other id. */
const char *sim_soccer_robot_name(int robot);
/* The id of a robot's name, 0 if there is no such robot. */
int sim_soccer_robot_from_name(const char *name);

/* Return codes: 0 ok, negative errors. */
enum {
    SIM_OK = 0,
    SIM_E_INVALID = -1, /* an argument is out of range or not finite */
    SIM_E_NOMEM = -2
};

/* Every physical constant of the world. sim_soccer_params_default() gives the nominal robot;
 * the measurement program varies some of them (e.g. the acceleration limit). */
typedef struct sim_soccer_params {
    int robot;                   /* sim_soccer_robot: which ball handling is built */
    sim_diff_drive_params drive; /* firmware: track, top speed, acceleration limit */

    /* robot */
    double chassis_length, chassis_width, chassis_height; /* [m] */
    double chassis_clearance; /* chassis bottom above the floor [m] */
    double chassis_mass;      /* [kg] */
    double wheel_radius;      /* [m] */
    double wheel_mass;        /* [kg] each */
    double wheel_torque_limit; /* stall torque of each wheel motor [N m] */
    double wheel_mu;          /* tyre-floor Coulomb friction coefficient */
    double caster_radius;     /* frictionless supports fore and aft [m] */

    /* ball */
    double ball_radius;        /* [m] */
    double ball_mass;          /* [kg] */
    double ball_floor_mu;      /* sliding friction ball-floor */
    double ball_rolling_rho;   /* ODE rolling-friction coefficient (torque / normal force) [m] */

    /* dribbler of the roller robot: a back plate, two vertical guide posts and a driven,
       compliant roller; of the guide robot: a concave bar of horizontal capsule segments
       around the held ball's back, at its centre's height. Both keep at most a third of the
       ball's diameter inside the robot's convex hull (the RoboCup mid-size rule). */
    double guide_radius;       /* posts; the bar's segments [m] */
    double guide_clearance;    /* play of the held ball: between the posts; from the bar's
                                  arc, whose back touches a ball at the dribbler offset [m] */
    double guide_depth_frac;   /* how much of the ball's diameter lies inside the hull:
                                  behind the posts' contact points, or behind the line
                                  joining the bar's ends (RoboCup: at most 1/3) */
    int bar_segments;          /* the bar's straight segments (odd: one at the back) */
    double guide_mu;           /* posts; the bar */
    double backplate_mu;
    double roller_radius;      /* [m] */
    double roller_contact_angle; /* roller-ball contact, from the ball's top towards the
                                    robot [rad] */
    double roller_preload_depth; /* designed overlap of roller and held ball [m] */
    double roller_stiffness;   /* roller rubber, normal spring [N/m] */
    double roller_damping;     /* [N s/m] */
    double roller_mu;          /* roller rubber on the ball */
    double roller_surface_speed; /* roller surface speed, pulling the ball in [m/s] */

    /* contact springs (ERP and CFM are derived from them and the step size) */
    double floor_stiffness, floor_damping; /* robot and ball on the floor [N/m, N s/m] */
    double hard_stiffness, hard_damping;   /* ball on plate, posts, chassis, walls */

    /* dribbler sensor: "ball held" when the ball centre, in the robot frame, lies in this box
       around (SIM_SOCCER_DRIBBLER_OFFSET, 0) */
    double held_back_tol, held_front_tol, held_side_tol; /* [m] */
} sim_soccer_params;

void sim_soccer_params_default(sim_soccer_params *p);
/* The parameters of one robot (the default is the roller robot's); SIM_E_INVALID, and *p
 * untouched, for an unknown robot. */
int sim_soccer_params_for(int robot, sim_soccer_params *p);

/* The initial world of an episode. */
typedef struct sim_soccer_init {
    uint64_t seed;       /* reseeds ODE's global RNG (dRandSetSeed) */
    double robot_x, robot_y, robot_phi; /* robot centre pose [m, m, rad] */
    double robot_v;      /* initial speed along the heading [m/s], |v| <= top speed */
    double ball_x, ball_y;   /* ball centre [m], on the floor */
    double ball_vx, ball_vy; /* ball velocity [m/s], rolling without slip */
    double wheel_slip;   /* fraction of wheel speed lost to slip, 0 <= s <= 0.9 */
    double ball_rolling_friction; /* ODE rolling coefficient [m]; 0 = nominal */
} sim_soccer_init;

/* What the robot's sensors see (noise-free; the plant adds its perturbations). */
typedef struct sim_soccer_state {
    int64_t tick;         /* control periods since the reset */
    double time;          /* tick * control period [s] */
    double x, y, phi;     /* robot centre pose, phi in (-pi, pi] */
    double v, omega;      /* speed along the heading [m/s], yaw rate [rad/s] */
    double wheel_speed[2]; /* encoders, left and right [rad/s] */
    double wheel_target[2]; /* firmware's ramped wheel ground-speed targets [m/s] */
    double ball_x, ball_y, ball_z;
    double ball_vx, ball_vy;
    double ball_rel_x, ball_rel_y; /* ball centre in the robot frame [m] */
    int ball_held;        /* dribbler sensor */
} sim_soccer_state;

/* Every body's position, quaternion, linear and angular velocity, the firmware ramp and the
 * tick: what two runs must agree on, bit for bit. */
#define SIM_SOCCER_N_BODIES 4
#define SIM_SOCCER_SNAPSHOT_LEN (SIM_SOCCER_N_BODIES * 13 + 3)

typedef struct sim_soccer sim_soccer;

/* Creates a world with the given parameters (NULL: defaults), in the state of a default
 * reset (robot at the origin facing +x, ball 1 m ahead). Calls dInitODE2 on first use.
 * NULL for an unknown robot or a bar_segments outside 1..SIM_SOCCER_BAR_MAX_SEGMENTS. */
sim_soccer *sim_soccer_create(const sim_soccer_params *params);
void sim_soccer_destroy(sim_soccer *w);

/* Checks an initial world: finite values, robot and ball inside the walls, ball not inside
 * the robot, speeds and perturbations in range. Returns SIM_OK or SIM_E_INVALID and, if why
 * is not NULL, a static string naming the first problem. */
int sim_soccer_validate_init(const sim_soccer_params *p, const sim_soccer_init *init,
                             const char **why);
/* The same checks, as the reason the plant publishes: SIM_RESET_OK or the SIM_RESET_* code
 * of the first problem (sim_reset.h), named in *why if not NULL. */
int sim_soccer_init_reason(const sim_soccer_params *p, const sim_soccer_init *init,
                           const char **why);

/* Rebuilds every body, joint and contact of the world from init (after validating it), so
 * the same init and the same commands give bit-identical trajectories. On error the world is
 * unchanged. */
int sim_soccer_reset(sim_soccer *w, const sim_soccer_init *init);

/* One control period (5 ODE steps) with the command (v [m/s], omega [rad/s]) going to the
 * firmware. Returns SIM_E_INVALID (and does nothing) for a non-finite command. */
int sim_soccer_step(sim_soccer *w, double v, double omega);

void sim_soccer_get_state(const sim_soccer *w, sim_soccer_state *out);
void sim_soccer_snapshot(const sim_soccer *w, double out[SIM_SOCCER_SNAPSHOT_LEN]);
const sim_soccer_params *sim_soccer_get_params(const sim_soccer *w);

/* Recoverable ODE solver messages (dMessage) since the program started, all worlds. */
int64_t sim_soccer_solver_messages(void);

/* True if a ball at (bx, by) lies in the dribbler pocket of a robot at (rx, ry, rphi),
 * by the same test as the dribbler sensor. */
int sim_soccer_pocket_contains(const sim_soccer_params *p, double rx, double ry, double rphi,
                               double bx, double by);

#ifdef __cplusplus
}
#endif
#endif
