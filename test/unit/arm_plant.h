/* The 2-joint arm of the arm executor and bridge tests, written from the physics, not from
 * the controller (test_reach.c keeps one of its own, with dry friction): pan inertia
 * a + b cos^2(tilt) with the velocity-product torques of its change, tilt inertia, viscous
 * friction, gravity on the tilt, torques clipped by the servo; each command held for the
 * 10 ms period, integrated in 1 ms steps (semi-implicit Euler). The figures are the
 * simulator's link (docs/reach.md, "Figures"). */
#ifndef TEST_ARM_PLANT_H
#define TEST_ARM_PLANT_H

#include <math.h>

#define ARM_PLANT_DT 0.01

typedef struct {
    double q[2], qd[2];
    double j_pan, j_pan_link, j_tilt, b, mgc, tmax;
} arm_t;

static inline arm_t arm_at(double pan, double tilt)
{
    return (arm_t){.q = {pan, tilt}, .j_pan = 0.0045, .j_pan_link = 0.5735, .j_tilt = 0.575,
                   .b = 0.5, .mgc = 11.0, .tmax = 20.0};
}

/* One control period with the joint torques cmd[2]. */
static inline void arm_step(arm_t *a, const double cmd[2])
{
    double tau[2];
    for (int i = 0; i < 2; ++i)
        tau[i] = fmax(-a->tmax, fmin(a->tmax, cmd[i]));
    const double h = ARM_PLANT_DT / 10;
    for (int k = 0; k < 10; ++k) {
        const double c = cos(a->q[1]), s = sin(a->q[1]);
        const double j1 = a->j_pan + a->j_pan_link * c * c, dj1 = -2 * a->j_pan_link * s * c;
        const double acc0 = (tau[0] - a->b * a->qd[0] - dj1 * a->qd[0] * a->qd[1]) / j1;
        const double acc1 =
            (tau[1] - a->b * a->qd[1] + 0.5 * dj1 * a->qd[0] * a->qd[0] - a->mgc * c) / a->j_tilt;
        a->qd[0] += acc0 * h;
        a->qd[1] += acc1 * h;
        a->q[0] += a->qd[0] * h;
        a->q[1] += a->qd[1] * h;
    }
}

#endif /* TEST_ARM_PLANT_H */
