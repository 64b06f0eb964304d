"""The manipulation domain: letters drawn by the 2-joint arm as chains of reach actions.

A letter's way-points (seamless.domain.letters, in joint space through the Eigen shim) become one
chain of reach actions (sr/reach.h: q0, v0 | q1, v1 of both joints). The free parameters are
the joint velocities at the interior way-points (the paper's). Their ranges come from the
geometry (docs/arm.md):

* a joint that keeps its direction through a way-point may pass it at a speed in
  [0, min(v_max, sqrt(2 a min(d_in, d_out)))] along that direction (d_in, d_out: the
  joint's distances of the segments before and after): reachable from rest within the
  segment before, stoppable within the one after; what a pair of neighbours cannot do
  together the runtime lowers at the action's start (sr_reach_clip_v1);
* a joint that reverses or stands still there must pass at 0 (bound);
* the arm rests at the last way-point (bound 0).

Modes: default fills every free velocity with 0, the paper's baseline (the arm stops at
every way-point); greedy and refined are the runtime's refinement (chain_t.MODE_*). Letters
are drawn by seamless.run.episode.run_letter, babbled by seamless.learn.babble.run_arm and
compared by seamless.study.arm_experiment.
"""
import math

import numpy as np

from seamless.native import import_lcm_types

# sr/reach.h (the runtime's defaults; test_limits checks them): the 8-parameter reach ramps
# at ACCEL [rad/s^2]; joint velocities at most V_MAX [rad/s].
V_MAX = 1.5
ACCEL = 4.0
# A stop at a way-point: the arm passes it slower than this (the joint-speed norm measured
# at the hand-over, which starts the next action: its executed v0). The reach hands over
# within 0.1 rad/s of the way-point velocity, so a "zero" hand-over still creeps.
STOP_SPEED = 0.2         # [rad/s], a sixth of the cruise speed


def way_point_ranges(path):
    """[(lo, hi) per joint] of the velocity at each way-point (the first and last: (0, 0))."""
    out = [[(0.0, 0.0), (0.0, 0.0)]]
    for k in range(1, len(path) - 1):
        r = []
        for j in range(2):
            d_in = path[k][j] - path[k - 1][j]
            d_out = path[k + 1][j] - path[k][j]
            if d_in * d_out <= 0.0:
                r.append((0.0, 0.0))
                continue
            # Each velocity alone: reachable from rest within the segment before and
            # stoppable within the one after. A pair of neighbours may still ask too much of
            # the segment between them (v_k^2 + v_k+1^2 > 2 a d when the other joint makes
            # it long): the runtime then lowers the way-point velocity at the action's start
            # (sr_reach_clip_v1) instead of refusing; stopping stays possible.
            top = min(V_MAX, math.sqrt(2.0 * ACCEL * min(abs(d_in), abs(d_out))))
            if top <= 0.0:
                r.append((0.0, 0.0))
                continue
            r.append((0.0, top) if d_in > 0 else (-top, 0.0))
        out.append(r)
    out.append([(0.0, 0.0), (0.0, 0.0)])
    return out


def _pid(w, i):
    return 10 * w + i + 1      # way-point w's q pan, q tilt, v pan, v tilt: ids 10w+1..4


def chain(path, seq=0, epoch=0, mode=0, velocities=None):
    """The chain_t of a joint-space path. velocities: {way-point: (v pan, v tilt)} binds
    those way-points' velocities (each inside its range), as babbling and tests do."""
    sr = import_lcm_types()
    if not 2 <= len(path) <= 9:
        raise ValueError(f"a letter chain has 2 to 9 way-points, got {len(path)}")
    ranges = way_point_ranges(path)
    c = sr.chain_t()
    c.seq, c.epoch, c.mode, c.n_actions = seq, epoch, mode, len(path) - 1
    for k in range(len(path) - 1):
        a = sr.action_t()
        a.type = sr.action_t.ACTION_REACH
        a.n_params = 8
        for side, w in ((0, k), (4, k + 1)):
            for j in range(2):
                i = side + j
                a.param_id[i] = _pid(w, j)
                a.is_free[i] = False
                a.value[i] = a.lo[i] = a.hi[i] = float(path[w][j])
                i = side + 2 + j
                a.param_id[i] = _pid(w, 2 + j)
                lo, hi = ranges[w][j]
                if velocities is not None and w in velocities:
                    v = float(velocities[w][j])
                    if not lo <= v <= hi:
                        raise ValueError(f"way-point {w} joint {j}: {v:g} outside "
                                         f"[{lo:g}, {hi:g}]")
                    a.is_free[i] = False
                    a.value[i] = a.lo[i] = a.hi[i] = v
                elif lo == hi:
                    a.is_free[i] = False
                    a.value[i] = a.lo[i] = a.hi[i] = lo
                else:
                    a.is_free[i] = True
                    a.value[i], a.lo[i], a.hi[i] = 0.0, lo, hi
        c.actions[k] = a
    return c


def reset_message(sr, q, qdot=(0.0, 0.0), seed=0):
    m = sr.arm_ctrl_t()
    m.op = sr.arm_ctrl_t.OP_RESET
    m.seed = seed
    m.q, m.qdot = list(map(float, q)), list(map(float, qdot))
    return m


def smoothness(states, events, dt=0.010):
    """Stops at the interior way-points and the integrated squared jerk [rad^2/s^5] of the
    executed motion, up to the chain's end (the plant holds on until the pause, a number of
    ticks the machine's load sets). A stop is read from the events (each action reports the
    measured start it executed from), which the session receives in full; the jerk from the
    states (third differences of the measured joint angles), which arrive over UDP with a
    receive buffer that can overflow on a busy machine: a difference is taken only over
    four consecutive ticks that all arrived, so a lost state leaves a gap, not a spike, and
    the sum is scaled by the share of differences that could be taken (1 without loss)."""
    stops = sum(1 for ev in events[1:] if math.hypot(ev.param[2], ev.param[3]) < STOP_SPEED)
    end = events[-1].end_tick if events else None
    q = {s.tick: np.asarray(s.q, dtype=float) for s in states
         if end is None or s.tick <= end}
    jerk, taken = 0.0, 0
    for t in sorted(q):
        if t + 3 in q and t + 2 in q and t + 1 in q:
            j3 = (q[t + 3] - 3.0 * q[t + 2] + 3.0 * q[t + 1] - q[t]) / dt ** 3
            jerk += float(np.sum(j3 ** 2)) * dt
            taken += 1
    possible = max(q) - min(q) - 2 if q else 0
    if taken and possible > taken:
        jerk *= possible / taken
    return stops, jerk


def random_path(rng, n_points):
    """Random way-points in the letters' part of joint space (a letter spans about 0.5 rad
    around the centre; babbling covers twice that), each segment at least 0.02 rad long."""
    pts = [tuple(rng.uniform(-0.5, 0.5, 2))]
    while len(pts) < n_points:
        p = tuple(np.clip(np.array(pts[-1]) + rng.uniform(-0.5, 0.5, 2), -0.6, 0.6))
        if max(abs(p[0] - pts[-1][0]), abs(p[1] - pts[-1][1])) >= 0.02:
            pts.append(p)
    return pts
