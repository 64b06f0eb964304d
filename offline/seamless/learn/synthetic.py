"""A synthetic navigation data set: a kinematic unicycle driving to a pose, seeded.

This stands in for motor babbling until the simulator's logs exist, so the learner, the
benchmark and the code generator can be developed and tested without it. It is NOT the
robot: no dynamics, no ball, a textbook polar-coordinate pose controller (Siegwart &
Nourbakhsh, Introduction to Autonomous Mobile Robots, 3.6) with the robot's speed,
acceleration and turn-rate limits. Rows are (x, y, phi, vtra, xg, yg, phig, vtrag) as for the
soccer actions; the target is the time to reach the goal pose within the runtime's
tolerances. All episodes are stepped together as numpy arrays (one row per episode).
"""
import numpy as np

DT = 0.01                # control period [s]
V_MAX, ACCEL, DECEL = 2.0, 1.5, 2.0
OMEGA_MAX, ALPHA_MAX = 4.0, 10.0
K_RHO, K_ALPHA, K_BETA = 1.0, 4.0, -1.5
TOL_POS, TOL_PHI, TOL_V = 0.05, 0.10, 0.10
TIME_LIMIT = 30.0
FIELD = (9.0, 6.0)       # half length, half width [m]


def _wrap(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def draw_params(n, rng, vtra=(0.0, 1.5), vtrag=(0.0, 0.5), max_dist=8.0):
    """n random parameterisations: start and goal over the field, goal within max_dist."""
    out = np.empty((n, 8))
    hx, hy = FIELD
    out[:, 0] = rng.uniform(-hx, hx, n)
    out[:, 1] = rng.uniform(-hy, hy, n)
    out[:, 2] = rng.uniform(-np.pi, np.pi, n)
    out[:, 3] = rng.uniform(*vtra, n)
    r = max_dist * np.sqrt(rng.uniform(0.0, 1.0, n))
    b = rng.uniform(-np.pi, np.pi, n)
    out[:, 4] = np.clip(out[:, 0] + r * np.cos(b), -hx, hx)
    out[:, 5] = np.clip(out[:, 1] + r * np.sin(b), -hy, hy)
    out[:, 6] = rng.uniform(-np.pi, np.pi, n)
    out[:, 7] = rng.uniform(*vtrag, n)
    return out


def simulate(params):
    """Duration [s] of every row of params, NaN where the goal was not reached in time."""
    p = np.asarray(params, dtype=np.float64)
    x, y, phi, v = (p[:, i].copy() for i in range(4))
    xg, yg, phig, vg = (p[:, i] for i in range(4, 8))
    omega = np.zeros(len(p))
    done = np.full(len(p), np.nan)
    running = np.ones(len(p), dtype=bool)
    for tick in range(int(round(TIME_LIMIT / DT)) + 1):
        dx, dy = xg - x, yg - y
        rho = np.hypot(dx, dy)
        reached = running & (rho < TOL_POS) & (np.abs(_wrap(phi - phig)) < TOL_PHI) \
            & (np.abs(v - vg) < TOL_V)
        done[reached] = tick * DT
        running &= ~reached
        if not running.any():
            break
        heading = np.arctan2(dy, dx)
        alpha = _wrap(heading - phi)
        beta = _wrap(phig - heading)
        # Inside the goal disc the heading is what is left: turn to it at the goal speed.
        near = rho < TOL_POS
        w_cmd = np.where(near, 3.0 * _wrap(phig - phi), K_ALPHA * alpha + K_BETA * beta)
        # Forward only: slow down while the goal is off the nose; brake in time for vg.
        v_cmd = np.minimum(V_MAX, K_RHO * rho + vg) * np.maximum(np.cos(alpha), 0.0)
        v_brake = np.sqrt(vg * vg + 2.0 * DECEL * np.maximum(rho - TOL_POS, 0.0))
        v_cmd = np.where(near, vg, np.minimum(v_cmd, v_brake))
        v = np.clip(v_cmd, v - DECEL * DT, v + ACCEL * DT)
        w_cmd = np.clip(w_cmd, -OMEGA_MAX, OMEGA_MAX)
        omega = np.clip(w_cmd, omega - ALPHA_MAX * DT, omega + ALPHA_MAX * DT)
        x = np.where(running, x + v * np.cos(phi) * DT, x)
        y = np.where(running, y + v * np.sin(phi) * DT, y)
        phi = np.where(running, _wrap(phi + omega * DT), phi)
    return done


def navigation_dataset(n, seed=0, **ranges):
    """n episodes that reached their goal: (params n x 8, durations n). Seeded."""
    rng = np.random.default_rng(seed)
    params, durations = [], []
    have = 0
    while have < n:
        p = draw_params(max(2 * (n - have), 64), rng, **ranges)
        d = simulate(p)
        ok = np.isfinite(d)
        params.append(p[ok])
        durations.append(d[ok])
        have += int(ok.sum())
    return np.concatenate(params)[:n], np.concatenate(durations)[:n]
