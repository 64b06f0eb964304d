/* Why a simulator refused a reset (sim_ctrl_t / arm_ctrl_t OP_RESET): the codes both plants
 * publish in sim_status_t.reset_status, at once on a refusal (docs/protocol.md). They are
 * sim_status_t's RESET_* constants (plant_loop.c asserts it); the session names them
 * (offline/seamless/run/session.py, RESET_REASONS). */
#ifndef SIM_RESET_H
#define SIM_RESET_H

#define SIM_RESET_OK 0                /* accepted (or no reset yet: reset_seq is -1) */
#define SIM_RESET_NOT_FINITE 1        /* a value is NaN or infinite */
#define SIM_RESET_BAD_DOMAIN 2        /* sim_ctrl_t.domain is not DOMAIN_SOCCER */
#define SIM_RESET_BAD_MAX_TICKS 3     /* max_ticks < 0 */
#define SIM_RESET_BAD_PROFILE 4       /* actuation delay, sensor noise, wheel slip or ball
                                         rolling friction out of range */
#define SIM_RESET_ROBOT_OUT_OF_FIELD 5 /* the robot outside the walls */
#define SIM_RESET_BALL_OUT_OF_FIELD 6 /* the ball outside the walls */
#define SIM_RESET_BAD_POSE 7          /* robot_phi beyond +-4 pi */
#define SIM_RESET_BAD_SPEED 8         /* robot, ball or joint speed beyond its limit */
#define SIM_RESET_OVERLAP 9           /* the ball overlaps the robot */
#define SIM_RESET_OUT_OF_STOPS 10     /* an arm joint outside its stops */
#define SIM_RESET_WORLD_REFUSED 11    /* the checks passed but the world refused it */
#define SIM_RESET_WRONG_ROBOT 12      /* sim_ctrl_t.robot is not the robot simulated */

#endif
