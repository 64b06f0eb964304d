/* The soccer world in ODE (see soccer_world.h and docs/simulator.md).
 *
 * Choices that the results depend on, measured on this machine (docs/simulator.md):
 * - dWorldStep (the exact LCP solver), not QuickStep: as fast for five bodies, and it held a
 *   dribbled ball every time where QuickStep dropped it a third of the time.
 * - dContactApprox1 everywhere, so `mu` is a Coulomb coefficient instead of a force.
 * - Contact softness from a spring-damper (ERP = h kp / (h kp + kd), CFM = 1 / (h kp + kd)),
 *   so the contact behaves the same at any step size.
 * - Wheels are spheres: one contact each, no scrub when turning.
 * - The ball has rolling friction (dContactRolling), else it would roll forever. */
#include "soccer_world.h"

#include "sim_reset.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#define PHYSICS_STEP (SIM_SOCCER_CONTROL_PERIOD / SIM_SOCCER_STEPS_PER_PERIOD)
#define MAX_CONTACTS_PER_PAIR 4
#define GRAVITY 9.81

/* Collision categories: robot parts never collide with each other. */
enum {
    CAT_FLOOR = 1u << 0,
    CAT_WALL = 1u << 1,
    CAT_ROBOT = 1u << 2,
    CAT_BALL = 1u << 3
};

typedef enum geom_role {
    ROLE_NONE = 0,
    ROLE_FLOOR,
    ROLE_WALL,
    ROLE_CHASSIS,
    ROLE_WHEEL,
    ROLE_CASTER,
    ROLE_BACKPLATE,
    ROLE_GUIDE,
    ROLE_ROLLER,
    ROLE_BAR,
    ROLE_BALL
} geom_role;

struct sim_soccer {
    sim_soccer_params p;

    dWorldID world;
    dSpaceID space;
    dJointGroupID contacts;

    dBodyID chassis;
    dBodyID wheel[2];
    dBodyID ball;
    dJointID hinge[2];

    dGeomID floor, wall[4];
    dGeomID chassis_box, caster[2], wheel_geom[2];
    dGeomID backplate, guide[2], roller;      /* the roller robot's dribbler */
    dGeomID bar[SIM_SOCCER_BAR_MAX_SEGMENTS]; /* the guide robot's */
    int n_bar;
    dGeomID ball_geom;

    sim_diff_drive drive;
    double wheel_slip;
    double ball_rho;
    int64_t tick;
};

static int ode_users;
static int64_t solver_messages;

/* ODE reports recoverable solver trouble (e.g. "LCP internal error, s <= 0" on a degenerate
 * contact set) through dMessage; the step still completes. Count instead of printing. */
static void count_ode_message(int num, const char *msg, va_list ap)
{
    (void)num;
    (void)msg;
    (void)ap;
    solver_messages++;
}

int64_t sim_soccer_solver_messages(void)
{
    return solver_messages;
}

/* ---- parameters ------------------------------------------------------------------------- */

const char *sim_soccer_robot_name(int robot)
{
    switch (robot) {
    case SIM_ROBOT_ROLLER:
        return "roller";
    case SIM_ROBOT_GUIDE:
        return "guide";
    default:
        return NULL;
    }
}

int sim_soccer_robot_from_name(const char *name)
{
    for (int r = SIM_ROBOT_ROLLER; r <= SIM_ROBOT_GUIDE; r++)
        if (name && strcmp(name, sim_soccer_robot_name(r)) == 0)
            return r;
    return 0;
}

void sim_soccer_params_default(sim_soccer_params *p)
{
    memset(p, 0, sizeof *p);
    p->robot = SIM_ROBOT_ROLLER;
    p->drive.track = 0.33;
    p->drive.top_speed = 2.0;
    /* A Pioneer's firmware ramps wheel speeds; 2.5 m/s^2 reaches top speed in 0.8 s. */
    p->drive.accel_limit = 2.5;

    p->chassis_length = 0.45;
    p->chassis_width = 0.36;
    p->chassis_height = 0.20;
    p->chassis_clearance = 0.05;
    p->chassis_mass = 9.0;
    p->wheel_radius = 0.0825;
    p->wheel_mass = 0.5;
    /* 2.5 N m per wheel = 30 N of traction each: the motors are never the limit of the
       firmware's ramp on a 10 kg robot, but a robot pushing a wall stalls. */
    p->wheel_torque_limit = 2.5;
    p->wheel_mu = 1.0; /* rubber tyre on carpet */
    p->caster_radius = 0.025;

    p->ball_radius = 0.11;
    p->ball_mass = 0.43;
    p->ball_floor_mu = 0.5;
    /* Rolling coefficient for a ball on carpet: about 0.5 m/s^2 of rolling deceleration
       (measured by sim_measure, docs/dribbler.md). */
    p->ball_rolling_rho = 0.0094;

    p->guide_radius = 0.01;
    p->guide_clearance = 0.002;
    p->guide_depth_frac = 1.0 / 3.0;
    p->bar_segments = 7;
    p->guide_mu = 0.2;     /* smooth plastic posts */
    p->backplate_mu = 0.3; /* felt-covered plate */
    p->roller_radius = 0.02;
    p->roller_contact_angle = 25.0 * M_PI / 180.0;
    p->roller_preload_depth = 0.002;
    p->roller_stiffness = 500.0;
    p->roller_damping = 10.0;
    p->roller_mu = 0.8;
    p->roller_surface_speed = 2.5;

    p->floor_stiffness = 2.0e5;
    p->floor_damping = 1.5e3;
    p->hard_stiffness = 5.0e4;
    p->hard_damping = 3.0e2;

    p->held_back_tol = 0.02;
    p->held_front_tol = 0.03;
    p->held_side_tol = 0.04;
}

int sim_soccer_params_for(int robot, sim_soccer_params *p)
{
    if (!sim_soccer_robot_name(robot))
        return SIM_E_INVALID;
    /* The paper's robot differs only in its ball handling (docs/dribbler.md lists why each
       of the other figures stays): the bar takes the plate's, the posts' and the roller's
       place, of the posts' material, at most a third of the ball inside the hull. */
    sim_soccer_params_default(p);
    p->robot = robot;
    return SIM_OK;
}

const sim_soccer_params *sim_soccer_get_params(const sim_soccer *w)
{
    return &w->p;
}

/* ---- geometry derived from the parameters ------------------------------------------------- */

static double chassis_centre_height(const sim_soccer_params *p)
{
    return p->chassis_clearance + 0.5 * p->chassis_height;
}

/* Guide post centre in the robot frame (left post; the right one mirrors y). */
static void guide_position(const sim_soccer_params *p, double out[2])
{
    double cos_t = 1.0 - 2.0 * p->guide_depth_frac; /* contact this far behind the centre */
    double sin_t = sqrt(1.0 - cos_t * cos_t);
    double reach = p->ball_radius + p->guide_radius + p->guide_clearance;
    out[0] = SIM_SOCCER_DRIBBLER_OFFSET - reach * cos_t;
    out[1] = reach * sin_t;
}

/* Roller axis centre in the robot frame (x, z above the floor). */
static void roller_position(const sim_soccer_params *p, double out[2])
{
    double reach = p->ball_radius + p->roller_radius - p->roller_preload_depth;
    out[0] = SIM_SOCCER_DRIBBLER_OFFSET - reach * sin(p->roller_contact_angle);
    out[1] = p->ball_radius + reach * cos(p->roller_contact_angle);
}

/* The guide robot's bar: n segments whose centrelines are tangent, at their midpoints, to
 * the arc of radius r + clearance + guide_radius around (DRIBBLER_OFFSET + clearance, 0),
 * so a ball resting on the back segment has its centre at the dribbler offset. The arc
 * spans +-theta_end from the back, where theta_end puts the ends' front (the last vertex
 * plus the capsule's cap) 2 r guide_depth_frac ahead of the ball's back: the line joining
 * the ends is the front of the convex hull. vx, vy: the n + 1 vertices, robot frame. */
static int bar_vertices(const sim_soccer_params *p, double vx[], double vy[])
{
    const int n = p->bar_segments;
    const double c = p->guide_clearance, r = p->ball_radius, rb = p->guide_radius;
    const double cx = SIM_SOCCER_DRIBBLER_OFFSET + c, rc = r + c + rb;
    const double back = SIM_SOCCER_DRIBBLER_OFFSET - r;
    const double end_x = back + 2.0 * r * p->guide_depth_frac - rb;
    double theta = acos(fmin(1.0, (cx - end_x) / rc));
    for (int k = 0; k < 50; k++) { /* the vertices lie out at rc / cos(half a segment) */
        const double rv = rc / cos(theta / n);
        theta = acos(fmin(1.0, (cx - end_x) / rv));
    }
    const double rv = rc / cos(theta / n);
    for (int i = 0; i <= n; i++) {
        const double a = -theta + 2.0 * theta * i / n;
        vx[i] = cx - rv * cos(a);
        vy[i] = rv * sin(a);
    }
    return n;
}

/* 2D distance from (x, y) to the segment (ax, ay)-(bx, by). */
static double segment_distance(double x, double y, double ax, double ay, double bx, double by)
{
    const double ux = bx - ax, uy = by - ay;
    const double len2 = ux * ux + uy * uy;
    double t = len2 > 0.0 ? ((x - ax) * ux + (y - ay) * uy) / len2 : 0.0;
    t = fmin(1.0, fmax(0.0, t));
    return hypot(x - ax - t * ux, y - ay - t * uy);
}

int sim_soccer_pocket_contains(const sim_soccer_params *p, double rx, double ry, double rphi,
                               double bx, double by)
{
    double dx = bx - rx, dy = by - ry;
    double c = cos(rphi), s = sin(rphi);
    double fwd = c * dx + s * dy - SIM_SOCCER_DRIBBLER_OFFSET;
    double side = -s * dx + c * dy;
    return fwd >= -p->held_back_tol && fwd <= p->held_front_tol &&
           fabs(side) <= p->held_side_tol;
}

/* ---- validation -------------------------------------------------------------------------- */

static int all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* 2D distance from (x, y) to the box [x0, x1] x [-half_w, half_w] (0 inside). */
static double rect_distance(double x, double y, double x0, double x1, double half_w)
{
    double ox = x < x0 ? x0 - x : (x > x1 ? x - x1 : 0.0);
    double oy = fabs(y) > half_w ? fabs(y) - half_w : 0.0;
    return hypot(ox, oy);
}

int sim_soccer_init_reason(const sim_soccer_params *p, const sim_soccer_init *in,
                           const char **why)
{
    const char *problem = NULL;
    int reason = SIM_RESET_OK;
    const double values[] = {in->robot_x, in->robot_y, in->robot_phi, in->robot_v,
                             in->ball_x, in->ball_y, in->ball_vx, in->ball_vy,
                             in->wheel_slip, in->ball_rolling_friction};
    double wall_x = SIM_SOCCER_FIELD_HALF_LENGTH + SIM_SOCCER_WALL_MARGIN;
    double wall_y = SIM_SOCCER_FIELD_HALF_WIDTH + SIM_SOCCER_WALL_MARGIN;
    double robot_reach = 0.5 * hypot(p->chassis_length, p->chassis_width);

    if (!all_finite(values, sizeof values / sizeof values[0])) {
        problem = "a value is not finite";
        reason = SIM_RESET_NOT_FINITE;
    } else if (fabs(in->robot_x) > wall_x - robot_reach ||
               fabs(in->robot_y) > wall_y - robot_reach) {
        problem = "robot outside the walls";
        reason = SIM_RESET_ROBOT_OUT_OF_FIELD;
    } else if (fabs(in->ball_x) > wall_x - p->ball_radius ||
               fabs(in->ball_y) > wall_y - p->ball_radius) {
        problem = "ball outside the walls";
        reason = SIM_RESET_BALL_OUT_OF_FIELD;
    } else if (fabs(in->robot_phi) > 4.0 * M_PI) {
        problem = "robot_phi beyond +-4 pi";
        reason = SIM_RESET_BAD_POSE;
    } else if (fabs(in->robot_v) > p->drive.top_speed) {
        problem = "robot_v beyond the top speed";
        reason = SIM_RESET_BAD_SPEED;
    } else if (hypot(in->ball_vx, in->ball_vy) > 10.0) {
        problem = "ball speed beyond 10 m/s";
        reason = SIM_RESET_BAD_SPEED;
    } else if (!(in->wheel_slip >= 0.0 && in->wheel_slip <= 0.9)) {
        problem = "wheel_slip outside [0, 0.9]";
        reason = SIM_RESET_BAD_PROFILE;
    } else if (!(in->ball_rolling_friction >= 0.0 && in->ball_rolling_friction <= 0.1)) {
        problem = "ball_rolling_friction outside [0, 0.1] m";
        reason = SIM_RESET_BAD_PROFILE;
    } else {
        /* The ball must not overlap the chassis, wheels, back plate or posts (1 mm of tolerance,
           so a ball put exactly at the dribbler offset passes), nor the roller unless it is
           in the pocket, where the roller overlaps it by design. */
        double dx = in->ball_x - in->robot_x, dy = in->ball_y - in->robot_y;
        double c = cos(in->robot_phi), s = sin(in->robot_phi);
        double fx = c * dx + s * dy, fy = -s * dx + c * dy;
        double r = p->ball_radius, tol = 0.001;
        double guide[2], roller[2];
        guide_position(p, guide);
        roller_position(p, roller);
        double plate_face = SIM_SOCCER_DRIBBLER_OFFSET - r;
        int clear_chassis = rect_distance(fx, fy, -0.5 * p->chassis_length,
                                          0.5 * p->chassis_length, 0.5 * p->chassis_width) >=
                            r - tol;
        int clear_plate = rect_distance(fx, fy, plate_face - 0.01, plate_face, guide[1]) >=
                          r - tol;
        int clear_posts = hypot(fx - guide[0], fabs(fy) - guide[1]) >= r + p->guide_radius - tol;
        /* roller: a segment along y, |y| <= 0.06, at (roller[0], roller[1]) */
        double ry = fabs(fy) > 0.06 ? fabs(fy) - 0.06 : 0.0;
        double roller_gap = sqrt((fx - roller[0]) * (fx - roller[0]) + ry * ry +
                                 (r - roller[1]) * (r - roller[1]));
        int clear_roller = roller_gap >= r + p->roller_radius;
        /* the wheels: spheres at (0, +-track/2, wheel_radius), wider than the chassis */
        double wy = fabs(fy) - 0.5 * p->drive.track, wz = r - p->wheel_radius;
        int clear_wheels = sqrt(fx * fx + wy * wy + wz * wz) >= r + p->wheel_radius - tol;
        int in_pocket = sim_soccer_pocket_contains(p, in->robot_x, in->robot_y, in->robot_phi,
                                                   in->ball_x, in->ball_y);
        int clear_dribbler = clear_plate && clear_posts && (clear_roller || in_pocket);
        if (p->robot == SIM_ROBOT_GUIDE) {
            /* the bar: segments at the ball centre's height, so the 2D distance decides */
            double vx[SIM_SOCCER_BAR_MAX_SEGMENTS + 1], vy[SIM_SOCCER_BAR_MAX_SEGMENTS + 1];
            int n = bar_vertices(p, vx, vy);
            clear_dribbler = 1;
            for (int i = 0; i < n; i++)
                if (segment_distance(fx, fy, vx[i], vy[i], vx[i + 1], vy[i + 1]) <
                    r + p->guide_radius - tol)
                    clear_dribbler = 0;
        }
        if (!clear_chassis || !clear_wheels || !clear_dribbler) {
            problem = "ball overlaps the robot";
            reason = SIM_RESET_OVERLAP;
        }
    }
    if (why)
        *why = problem;
    return reason;
}

int sim_soccer_validate_init(const sim_soccer_params *p, const sim_soccer_init *in,
                             const char **why)
{
    return sim_soccer_init_reason(p, in, why) == SIM_RESET_OK ? SIM_OK : SIM_E_INVALID;
}

/* ---- building the world ------------------------------------------------------------------ */

static void destroy_ode_objects(sim_soccer *w)
{
    if (w->contacts)
        dJointGroupDestroy(w->contacts);
    if (w->space)
        dSpaceDestroy(w->space); /* destroys the geoms it contains */
    if (w->world)
        dWorldDestroy(w->world); /* destroys bodies and joints */
    w->contacts = NULL;
    w->space = NULL;
    w->world = NULL;
}

static dGeomID add_geom(dGeomID g, dBodyID body, unsigned category, unsigned collide)
{
    if (body)
        dGeomSetBody(g, body);
    dGeomSetCategoryBits(g, category);
    dGeomSetCollideBits(g, collide);
    return g;
}

static void set_offset_robot(dGeomID g, double x, double y, double z_above_floor,
                             const sim_soccer_params *p)
{
    dGeomSetOffsetPosition(g, x, y, z_above_floor - chassis_centre_height(p));
}

static void build_field(sim_soccer *w)
{
    double wx = SIM_SOCCER_FIELD_HALF_LENGTH + SIM_SOCCER_WALL_MARGIN;
    double wy = SIM_SOCCER_FIELD_HALF_WIDTH + SIM_SOCCER_WALL_MARGIN;
    unsigned hits = CAT_ROBOT | CAT_BALL;
    w->floor = add_geom(dCreatePlane(w->space, 0, 0, 1, 0), NULL, CAT_FLOOR, hits);
    /* Planes n . p = d with the normal pointing into the field. */
    w->wall[0] = add_geom(dCreatePlane(w->space, -1, 0, 0, -wx), NULL, CAT_WALL, hits);
    w->wall[1] = add_geom(dCreatePlane(w->space, 1, 0, 0, -wx), NULL, CAT_WALL, hits);
    w->wall[2] = add_geom(dCreatePlane(w->space, 0, -1, 0, -wy), NULL, CAT_WALL, hits);
    w->wall[3] = add_geom(dCreatePlane(w->space, 0, 1, 0, -wy), NULL, CAT_WALL, hits);
}

static void build_robot(sim_soccer *w, const sim_soccer_init *in)
{
    const sim_soccer_params *p = &w->p;
    unsigned robot_hits = CAT_FLOOR | CAT_WALL | CAT_BALL;
    double c = cos(in->robot_phi), s = sin(in->robot_phi);
    double zc = chassis_centre_height(p);
    dMatrix3 R;
    dMass m;

    dRFromAxisAndAngle(R, 0, 0, 1, in->robot_phi);

    /* Chassis: its body origin is the robot centre (axle midpoint), at the box's centre. */
    w->chassis = dBodyCreate(w->world);
    dMassSetBoxTotal(&m, p->chassis_mass, p->chassis_length, p->chassis_width,
                     p->chassis_height);
    dBodySetMass(w->chassis, &m);
    dBodySetPosition(w->chassis, in->robot_x, in->robot_y, zc);
    dBodySetRotation(w->chassis, R);
    dBodySetLinearVel(w->chassis, in->robot_v * c, in->robot_v * s, 0);

    w->chassis_box = add_geom(dCreateBox(w->space, p->chassis_length, p->chassis_width,
                                         p->chassis_height),
                              w->chassis, CAT_ROBOT, robot_hits);

    /* Frictionless supports fore and aft: they carry load but add no force in the plane. */
    for (int i = 0; i < 2; i++) {
        double x = (i == 0 ? 1.0 : -1.0) * (0.5 * p->chassis_length - p->caster_radius);
        w->caster[i] = add_geom(dCreateSphere(w->space, p->caster_radius), w->chassis,
                                CAT_ROBOT, robot_hits);
        set_offset_robot(w->caster[i], x, 0, p->caster_radius, p);
    }

    if (p->robot == SIM_ROBOT_GUIDE) {
        /* The concave bar: one capsule per segment, horizontal, at the ball centre's height
           (a capsule's axis is its local z: turn it into the segment's direction). */
        double vx[SIM_SOCCER_BAR_MAX_SEGMENTS + 1], vy[SIM_SOCCER_BAR_MAX_SEGMENTS + 1];
        w->n_bar = bar_vertices(p, vx, vy);
        for (int i = 0; i < w->n_bar; i++) {
            double ux = vx[i + 1] - vx[i], uy = vy[i + 1] - vy[i];
            double len = hypot(ux, uy);
            dMatrix3 Rs;
            w->bar[i] = add_geom(dCreateCapsule(w->space, p->guide_radius, len), w->chassis,
                                 CAT_ROBOT, CAT_BALL);
            set_offset_robot(w->bar[i], 0.5 * (vx[i] + vx[i + 1]), 0.5 * (vy[i] + vy[i + 1]),
                             p->ball_radius, p);
            /* z onto (ux, uy, 0): about the axis (-uy, ux, 0) by a quarter turn */
            dRFromAxisAndAngle(Rs, -uy / len, ux / len, 0, M_PI / 2);
            dGeomSetOffsetRotation(w->bar[i], Rs);
        }
    } else {
        /* Dribbler pocket: the back plate's face is where the held ball's back touches. */
        double thick = 0.01, height = 0.10;
        double guide[2];
        guide_position(p, guide);
        double width = 2.0 * guide[1];
        w->backplate = add_geom(dCreateBox(w->space, thick, width, height), w->chassis,
                                CAT_ROBOT, CAT_BALL);
        set_offset_robot(w->backplate,
                         SIM_SOCCER_DRIBBLER_OFFSET - p->ball_radius - 0.5 * thick, 0,
                         p->ball_radius, p);
        for (int i = 0; i < 2; i++) {
            /* Vertical posts (a capsule's axis is its local z). */
            w->guide[i] = add_geom(dCreateCapsule(w->space, p->guide_radius, 0.08), w->chassis,
                                   CAT_ROBOT, CAT_BALL);
            set_offset_robot(w->guide[i], guide[0], i == 0 ? guide[1] : -guide[1],
                             p->ball_radius, p);
        }
        /* Roller: a capsule along the robot's y axis above the ball's back. */
        double roller[2];
        dMatrix3 Ry;
        roller_position(p, roller);
        w->roller = add_geom(dCreateCapsule(w->space, p->roller_radius, 0.12), w->chassis,
                             CAT_ROBOT, CAT_BALL);
        set_offset_robot(w->roller, roller[0], 0, roller[1], p);
        dRFromAxisAndAngle(Ry, 1, 0, 0, M_PI / 2);
        dGeomSetOffsetRotation(w->roller, Ry);
    }

    /* Driven wheels on hinges (rate = wheel relative to chassis, positive = forward). */
    for (int i = 0; i < 2; i++) {
        double side = (i == SIM_WHEEL_LEFT ? 0.5 : -0.5) * p->drive.track;
        double wx = in->robot_x - s * side, wy = in->robot_y + c * side;
        w->wheel[i] = dBodyCreate(w->world);
        dMassSetSphereTotal(&m, p->wheel_mass, p->wheel_radius);
        dBodySetMass(w->wheel[i], &m);
        dBodySetPosition(w->wheel[i], wx, wy, p->wheel_radius);
        dBodySetRotation(w->wheel[i], R);
        dBodySetLinearVel(w->wheel[i], in->robot_v * c, in->robot_v * s, 0);
        double spin = in->robot_v / p->wheel_radius;
        dBodySetAngularVel(w->wheel[i], -s * spin, c * spin, 0);
        w->wheel_geom[i] = add_geom(dCreateSphere(w->space, p->wheel_radius), w->wheel[i],
                                    CAT_ROBOT, robot_hits);

        w->hinge[i] = dJointCreateHinge(w->world, 0);
        dJointAttach(w->hinge[i], w->wheel[i], w->chassis);
        dJointSetHingeAnchor(w->hinge[i], wx, wy, p->wheel_radius);
        dJointSetHingeAxis(w->hinge[i], -s, c, 0);
        dJointSetHingeParam(w->hinge[i], dParamFMax, p->wheel_torque_limit);
    }
}

static void build_ball(sim_soccer *w, const sim_soccer_init *in)
{
    const sim_soccer_params *p = &w->p;
    double r = p->ball_radius;
    double inertia = 2.0 / 3.0 * p->ball_mass * r * r; /* thin shell */
    dMass m;
    w->ball = dBodyCreate(w->world);
    dMassSetParameters(&m, p->ball_mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
    dBodySetMass(w->ball, &m);
    dBodySetPosition(w->ball, in->ball_x, in->ball_y, r);
    dBodySetLinearVel(w->ball, in->ball_vx, in->ball_vy, 0);
    dBodySetAngularVel(w->ball, -in->ball_vy / r, in->ball_vx / r, 0); /* rolling */
    w->ball_geom = add_geom(dCreateSphere(w->space, r), w->ball, CAT_BALL,
                            CAT_FLOOR | CAT_WALL | CAT_ROBOT);
}

static void build_world(sim_soccer *w, const sim_soccer_init *in)
{
    dRandSetSeed((unsigned long)in->seed);
    w->world = dWorldCreate();
    w->space = dSimpleSpaceCreate(0); /* fixed pair order: deterministic */
    w->contacts = dJointGroupCreate(0);
    dWorldSetGravity(w->world, 0, 0, -GRAVITY);
    dWorldSetContactSurfaceLayer(w->world, 0.0001);
    build_field(w);
    build_robot(w, in);
    build_ball(w, in);

    sim_diff_drive_reset(&w->drive, &w->p.drive, in->robot_v);
    w->wheel_slip = in->wheel_slip;
    w->ball_rho = in->ball_rolling_friction > 0.0 ? in->ball_rolling_friction
                                                   : w->p.ball_rolling_rho;
    w->tick = 0;
}

sim_soccer *sim_soccer_create(const sim_soccer_params *params)
{
    if (params && (!sim_soccer_robot_name(params->robot) || params->bar_segments < 1 ||
                   params->bar_segments > SIM_SOCCER_BAR_MAX_SEGMENTS))
        return NULL;
    sim_soccer *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    if (params)
        w->p = *params;
    else
        sim_soccer_params_default(&w->p);
    if (ode_users++ == 0) {
        dInitODE2(0);
        dSetMessageHandler(count_ode_message);
    }
    sim_soccer_init in;
    memset(&in, 0, sizeof in);
    in.ball_x = 1.0;
    build_world(w, &in);
    return w;
}

void sim_soccer_destroy(sim_soccer *w)
{
    if (!w)
        return;
    destroy_ode_objects(w);
    free(w);
    if (--ode_users == 0)
        dCloseODE();
}

int sim_soccer_reset(sim_soccer *w, const sim_soccer_init *init)
{
    int rc = sim_soccer_validate_init(&w->p, init, NULL);
    if (rc != SIM_OK)
        return rc;
    destroy_ode_objects(w);
    build_world(w, init);
    return SIM_OK;
}

/* ---- contacts ---------------------------------------------------------------------------- */

static geom_role role_of(const sim_soccer *w, dGeomID g)
{
    if (g == w->ball_geom)
        return ROLE_BALL;
    if (g == w->floor)
        return ROLE_FLOOR;
    for (int i = 0; i < 4; i++)
        if (g == w->wall[i])
            return ROLE_WALL;
    if (g == w->chassis_box)
        return ROLE_CHASSIS;
    for (int i = 0; i < 2; i++) {
        if (g == w->wheel_geom[i])
            return ROLE_WHEEL;
        if (g == w->caster[i])
            return ROLE_CASTER;
        if (g == w->guide[i])
            return ROLE_GUIDE;
    }
    if (g == w->backplate)
        return ROLE_BACKPLATE;
    if (g == w->roller)
        return ROLE_ROLLER;
    for (int i = 0; i < w->n_bar; i++)
        if (g == w->bar[i])
            return ROLE_BAR;
    return ROLE_NONE;
}

/* Spring-damper to ERP/CFM: the contact acts as that spring at any step size. */
static void set_spring(dSurfaceParameters *s, double kp, double kd)
{
    double h = PHYSICS_STEP;
    s->mode |= dContactSoftERP | dContactSoftCFM;
    s->soft_erp = h * kp / (h * kp + kd);
    s->soft_cfm = 1.0 / (h * kp + kd);
}

static void set_bounce(dSurfaceParameters *s, double restitution)
{
    s->mode |= dContactBounce;
    s->bounce = restitution;
    s->bounce_vel = 0.1; /* slower impacts do not bounce: no jitter at rest */
}

/* Surface of a ball contact with `other`; returns 1 if the contact is the roller. */
static int ball_surface(const sim_soccer *w, geom_role other, dSurfaceParameters *s)
{
    const sim_soccer_params *p = &w->p;
    switch (other) {
    case ROLE_FLOOR:
        s->mu = p->ball_floor_mu;
        s->mode |= dContactRolling;
        s->rho = s->rho2 = w->ball_rho;
        s->rhoN = w->ball_rho; /* spin about the vertical decays too */
        set_spring(s, p->hard_stiffness, p->hard_damping);
        return 0;
    case ROLE_WALL:
        s->mu = 0.3;
        set_bounce(s, 0.5);
        break;
    case ROLE_BACKPLATE:
        s->mu = p->backplate_mu;
        break;
    case ROLE_GUIDE:
    case ROLE_BAR:
        s->mu = p->guide_mu;
        break;
    case ROLE_ROLLER:
        s->mu = p->roller_mu;
        set_spring(s, p->roller_stiffness, p->roller_damping);
        return 1;
    default: /* chassis, wheels, casters */
        s->mu = 0.3;
        set_bounce(s, 0.3);
        break;
    }
    set_spring(s, p->hard_stiffness, p->hard_damping);
    return 0;
}

static void robot_surface(const sim_soccer *w, geom_role part, geom_role other,
                          dSurfaceParameters *s)
{
    const sim_soccer_params *p = &w->p;
    if (other == ROLE_FLOOR)
        s->mu = part == ROLE_WHEEL ? p->wheel_mu : (part == ROLE_CASTER ? 0.0 : 0.5);
    else
        s->mu = 0.3; /* walls */
    set_spring(s, p->floor_stiffness, p->floor_damping);
}

/* The roller's friction direction 1 is the tangent pointing back towards the robot in the
 * robot's x-z plane; Motion1 makes the roller surface move that way, so the friction spins
 * the ball backwards and pulls it into the pocket, up to mu times the roller's normal force.
 *
 * ODE bounds each friction direction by its own mu (a pyramid). The roller always slips fast
 * along direction 1, so the pyramid would also give it full grip sideways, a drag the real
 * rubber (Coulomb's cone: the force opposes the slip) does not have. The roller's mu is
 * therefore split along the present slip velocity: mu1 = mu |s1| / |s|, mu2 = mu |s2| / |s|. */
static void roller_frame(const sim_soccer *w, dContact *c)
{
    const dReal *R = dBodyGetRotation(w->chassis);
    const dReal *n = c->geom.normal;
    const dReal *pos = c->geom.pos;
    double back[3] = {-R[0], -R[4], -R[8]};
    double along = back[0] * n[0] + back[1] * n[1] + back[2] * n[2];
    double t1[3] = {back[0] - along * n[0], back[1] - along * n[1], back[2] - along * n[2]};
    double len = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    if (len < 1e-9)
        return; /* degenerate: plain friction */
    for (int i = 0; i < 3; i++)
        t1[i] /= len;
    double t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2],
                    n[0] * t1[1] - n[1] * t1[0]};
    dVector3 vb, vc;
    dBodyGetPointVel(w->ball, pos[0], pos[1], pos[2], vb);
    dBodyGetPointVel(w->chassis, pos[0], pos[1], pos[2], vc);
    double rel[3] = {vb[0] - vc[0], vb[1] - vc[1], vb[2] - vc[2]};
    double s1 = rel[0] * t1[0] + rel[1] * t1[1] + rel[2] * t1[2] - w->p.roller_surface_speed;
    double s2 = rel[0] * t2[0] + rel[1] * t2[1] + rel[2] * t2[2];
    double slip = hypot(s1, s2);
    double mu = c->surface.mu;
    if (slip > 1e-6) {
        c->surface.mu = mu * fabs(s1) / slip;
        c->surface.mu2 = mu * fabs(s2) / slip;
    } else {
        c->surface.mu = c->surface.mu2 = mu * M_SQRT1_2;
    }
    for (int i = 0; i < 3; i++)
        c->fdir1[i] = t1[i];
    c->surface.mode |= dContactFDir1 | dContactMotion1 | dContactMu2;
    c->surface.motion1 = w->p.roller_surface_speed;
}

static void near_callback(void *data, dGeomID a, dGeomID b)
{
    sim_soccer *w = data;
    geom_role ra = role_of(w, a), rb = role_of(w, b);
    /* Ball first, so the contact's body 1 is the ball and the normal points into it. */
    if (rb == ROLE_BALL) {
        dGeomID g = a;
        geom_role r = ra;
        a = b;
        b = g;
        ra = rb;
        rb = r;
    }
    dContact contact[MAX_CONTACTS_PER_PAIR];
    int n = dCollide(a, b, MAX_CONTACTS_PER_PAIR, &contact[0].geom, sizeof(dContact));
    for (int i = 0; i < n; i++) {
        dContact *c = &contact[i];
        dSurfaceParameters *s = &c->surface;
        memset(s, 0, sizeof *s);
        s->mode = dContactApprox1;
        if (ra == ROLE_BALL) {
            if (ball_surface(w, rb, s))
                roller_frame(w, c);
        } else {
            geom_role part = (ra == ROLE_FLOOR || ra == ROLE_WALL) ? rb : ra;
            geom_role other = (ra == ROLE_FLOOR || ra == ROLE_WALL) ? ra : rb;
            robot_surface(w, part, other, s);
        }
        dJointID j = dJointCreateContact(w->world, w->contacts, c);
        dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
    }
}

/* ---- stepping and state ------------------------------------------------------------------ */

int sim_soccer_step(sim_soccer *w, double v, double omega)
{
    if (!isfinite(v) || !isfinite(omega))
        return SIM_E_INVALID;
    /* The ground speed is (1 - slip) of what the wheel turns: the motor is driven at the
       reduced rate and the encoder reading is scaled back up (get_state). */
    double ground = 1.0 - w->wheel_slip;
    for (int k = 0; k < SIM_SOCCER_STEPS_PER_PERIOD; k++) {
        sim_diff_drive_update(&w->drive, &w->p.drive, v, omega, PHYSICS_STEP);
        for (int i = 0; i < 2; i++)
            dJointSetHingeParam(w->hinge[i], dParamVel,
                                ground * w->drive.target[i] / w->p.wheel_radius);
        dSpaceCollide(w->space, w, near_callback);
        dWorldStep(w->world, PHYSICS_STEP);
        dJointGroupEmpty(w->contacts);
    }
    w->tick++;
    return SIM_OK;
}

void sim_soccer_get_state(const sim_soccer *w, sim_soccer_state *out)
{
    const sim_soccer_params *p = &w->p;
    const dReal *pos = dBodyGetPosition(w->chassis);
    const dReal *R = dBodyGetRotation(w->chassis);
    const dReal *lin = dBodyGetLinearVel(w->chassis);
    const dReal *ang = dBodyGetAngularVel(w->chassis);
    const dReal *bpos = dBodyGetPosition(w->ball);
    const dReal *bvel = dBodyGetLinearVel(w->ball);
    dVector3 rel;

    memset(out, 0, sizeof *out);
    out->tick = w->tick;
    out->time = (double)w->tick * SIM_SOCCER_CONTROL_PERIOD;
    out->x = pos[0];
    out->y = pos[1];
    double heading[2] = {R[0], R[4]};
    out->phi = atan2(heading[1], heading[0]);
    if (out->phi <= -M_PI)
        out->phi = M_PI;
    double hn = hypot(heading[0], heading[1]);
    out->v = (lin[0] * heading[0] + lin[1] * heading[1]) / hn;
    out->omega = ang[2];
    for (int i = 0; i < 2; i++) {
        out->wheel_speed[i] = dJointGetHingeAngleRate(w->hinge[i]) / (1.0 - w->wheel_slip);
        out->wheel_target[i] = w->drive.target[i];
    }
    out->ball_x = bpos[0];
    out->ball_y = bpos[1];
    out->ball_z = bpos[2];
    out->ball_vx = bvel[0];
    out->ball_vy = bvel[1];
    dBodyGetPosRelPoint(w->chassis, bpos[0], bpos[1], bpos[2], rel);
    out->ball_rel_x = rel[0];
    out->ball_rel_y = rel[1];
    out->ball_held = sim_soccer_pocket_contains(p, out->x, out->y, out->phi, bpos[0], bpos[1]) &&
                     bpos[2] < p->ball_radius + 0.03; /* on the floor, not bouncing over */
}

void sim_soccer_snapshot(const sim_soccer *w, double out[SIM_SOCCER_SNAPSHOT_LEN])
{
    dBodyID bodies[SIM_SOCCER_N_BODIES] = {w->chassis, w->wheel[0], w->wheel[1], w->ball};
    size_t k = 0;
    for (int b = 0; b < SIM_SOCCER_N_BODIES; b++) {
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
    out[k++] = w->drive.target[0];
    out[k++] = w->drive.target[1];
    out[k++] = (double)w->tick;
}
