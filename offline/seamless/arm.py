"""The manipulation domain: letters drawn by the 2-joint arm as chains of reach actions.

A letter's way-points (seamless.letters, in joint space through the Eigen shim) become one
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
every way-point); greedy and refined are the runtime's refinement (chain_t.MODE_*).
"""
import math
import time

import numpy as np

from . import letters
from .paths import import_lcm_types

# sr/reach.h (the runtime's defaults): the 8-parameter reach ramps at ACCEL [rad/s^2];
# joint velocities at most V_MAX [rad/s].
V_MAX = 1.5
ACCEL = 4.0
ACTION_REACH = 4               # action_t.ACTION_REACH
# A stop at a way-point: the arm passes it slower than this (the joint-speed norm measured
# at the hand-over, which starts the next action: its executed v0). The reach hands over
# within 0.1 rad/s of the way-point velocity, so a "zero" hand-over still creeps.
STOP_SPEED = 0.2         # [rad/s], a sixth of the cruise speed
MODES = {"default": 0, "greedy": 1, "refined": 2}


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
        a.type = getattr(sr.action_t, "ACTION_REACH", ACTION_REACH)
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


def run_letter(session, letter, mode="default", seq=None, velocities=None, centre=(0.0, 0.0)):
    """Draw one letter; the episode's JSON object."""
    from .runtime_lib import status_name
    sr = session.sr
    path = letters.joint_path(letter, centre=centre)
    c = chain(path, mode=MODES[mode], velocities=velocities)
    max_ticks = 3000
    trace = session.run(c, reset_message(sr, path[0]), max_ticks, seq=seq)
    evs = trace.events
    ok = len(evs) == c.n_actions and all(e.status == 0 for e in evs) and not trace.timed_out
    stops, jerk = smoothness(trace.states, evs)
    free = {}
    for e in evs:
        is_free = list(e.is_free)   # lcm-gen's Python decodes boolean arrays as a map
        for i in range(e.n_params):
            if is_free[i] and i >= 4:
                free[e.param_id[i]] = e.param[i]
    reports = {r.action_index: r for r in trace.refinements}
    return {
        "letter": letter, "mode": mode, "success": ok,
        "way_points": len(path),
        "total_executed_duration": sum(e.executed_duration for e in evs),
        "predicted_total_duration": (sum(e.predicted_duration for e in evs)
                                     if evs and all(e.predicted_duration >= 0 for e in evs)
                                     else None),
        "stops": stops, "interior_way_points": len(path) - 2,
        "squared_jerk": jerk,
        "free_velocities": {str(k): v for k, v in sorted(free.items())},
        "refinement_wall_time": sum(r.wall_us for r in trace.refinements) * 1e-6,
        "refinement_status": sorted({status_name(r.status) for r in reports.values()}),
        "actions": [{"index": e.action_index, "executed_duration": e.executed_duration,
                     "predicted_duration": e.predicted_duration,
                     "status": status_name(e.status)} for e in evs],
        "joint_path": [list(s.q) for s in trace.states[::2]
                       if not evs or s.tick <= evs[-1].end_tick],
        "wall_time": trace.wall_time,
    }


# ---------------------------------------------------------------- babbling

def random_path(rng, n_points):
    """Random way-points in the letters' part of joint space (a letter spans about 0.5 rad
    around the centre; babbling covers twice that), each segment at least 0.02 rad long."""
    pts = [tuple(rng.uniform(-0.5, 0.5, 2))]
    while len(pts) < n_points:
        p = tuple(np.clip(np.array(pts[-1]) + rng.uniform(-0.5, 0.5, 2), -0.6, 0.6))
        if max(abs(p[0] - pts[-1][0]), abs(p[1] - pts[-1][1])) >= 0.02:
            pts.append(p)
    return pts


def babble(n_rows, seed, log_path, progress=True):
    """Execute random chains of reach actions with random feasible way-point velocities
    until n_rows reach events are logged (every action of a chain is a row: its start is
    the measured state, so later actions start moving). Returns a summary."""
    from . import netns
    from .session import Session
    if not netns.inside():
        raise RuntimeError("arm babbling opens LCM multicast sockets: run it inside a private "
                           "network namespace (seamless.netns)")
    import lcm
    rng = np.random.default_rng(seed)
    t0 = time.monotonic()
    rows = failed = chains = 0
    log = lcm.EventLog(str(log_path), "w", overwrite=True)
    with Session(domain="arm") as s:
        while rows < n_rows and chains < 4 * n_rows:
            path = random_path(rng, 4)
            ranges = way_point_ranges(path)
            vel = {w: tuple(rng.uniform(lo, hi) for lo, hi in ranges[w])
                   for w in range(1, len(path) - 1)}
            c = chain(path, mode=0, velocities=vel)
            trace = s.run(c, reset_message(s.sr, path[0], seed=int(rng.integers(1 << 31))),
                          3000)
            chains += 1
            for data, ev in zip(trace.raw_events, trace.events):
                log.write_event(int(time.time() * 1e6), s.channel("SR_EXEC"), data)
                if ev.status == 0:
                    rows += 1
                else:
                    failed += 1
            if progress and chains % 50 == 0:
                print(f"  arm babbling: {rows}/{n_rows} rows, {chains} chains", flush=True)
    log.close()
    return {"action": "reach", "rows": rows, "failed": failed, "episodes": chains,
            "wall_time_s": round(time.monotonic() - t0, 1), "jobs": 1}


# ---------------------------------------------------------------- the experiment

def experiment(out_dir, letters_=None, figures=True, progress=True):
    """Table II, manipulation: every letter drawn in the three modes; paired tests of
    refined against the paper's baseline (zero velocities, default) and against greedy;
    the smoothness figures; Figure 6 as a PNG. Returns the result object."""
    import json
    from pathlib import Path

    from .experiment import paired_stats
    from .session import Session
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(letters_ or sorted(letters.FONT))
    runs = {m: [] for m in MODES}
    t0 = time.monotonic()
    with Session(domain="arm") as s:
        for i, letter in enumerate(names):
            for mode in MODES:
                runs[mode].append(run_letter(s, letter, mode))
            if progress:
                d, r = runs["default"][-1], runs["refined"][-1]
                print(f"  {letter}: default {d['total_executed_duration']:.2f} s, "
                      f"refined {r['total_executed_duration']:.2f} s "
                      f"({i + 1}/{len(names)})", flush=True)
    ok = [k for k in range(len(names)) if all(runs[m][k]["success"] for m in MODES)]

    def times(mode):
        return [runs[mode][k]["total_executed_duration"] for k in ok]

    def smooth(mode):
        rs = [runs[mode][k] for k in ok]
        return {"stops": int(sum(r["stops"] for r in rs)),
                "interior_way_points": int(sum(r["interior_way_points"] for r in rs)),
                "mean_squared_jerk": float(np.mean([r["squared_jerk"] for r in rs]))
                if rs else None,
                "median_squared_jerk": float(np.median([r["squared_jerk"] for r in rs]))
                if rs else None}
    result = {
        "domain": "arm", "letters": names, "n_letters": len(names), "n_succeeded": len(ok),
        "failed": {m: [names[k] for k in range(len(names)) if not runs[m][k]["success"]]
                   for m in MODES},
        "refined_vs_default": paired_stats(times("default"), times("refined")),
        "refined_vs_greedy": paired_stats(times("greedy"), times("refined")),
        "greedy_vs_default": paired_stats(times("default"), times("greedy")),
        "smoothness": {m: smooth(m) for m in MODES},
        "paper": {"n": 4, "improvement": 0.057, "p": 0.08},
        "wall_time_s": round(time.monotonic() - t0, 1),
        "runs": runs,
    }
    (out_dir / "result.json").write_text(json.dumps(result, indent=1) + "\n")
    if figures:
        figure6(out_dir / "figure6.png", runs, names)
    return result


def text_report(res):
    """The experiment's result as the text `seamless experiment --domain arm` prints."""
    lines = [f"Table II, manipulation (simulated PowerCube-like arm): {res['n_succeeded']} of "
             f"{res['n_letters']} letters drawn in every mode"]
    for key, label in (("refined_vs_default", "refined vs zero velocities (paper's baseline)"),
                       ("refined_vs_greedy", "refined vs greedy"),
                       ("greedy_vs_default", "greedy vs zero velocities")):
        st = res[key]
        if st["n"] == 0:
            continue
        lines.append(f"  {label:<46} {st['mean_base']:.3f} s -> {st['mean_new']:.3f} s: "
                     f"{st['mean_improvement'] * 100:5.1f} % per letter, "
                     f"{st['improvement_of_means'] * 100:5.1f} % of the means, "
                     f"p = {st['p_ttest']:.2g} (Wilcoxon {st['p_wilcoxon']:.2g})")
    for m, sm in res["smoothness"].items():
        lines.append(f"  {m:<8} stops at way-points {sm['stops']}/{sm['interior_way_points']}, "
                     f"integrated squared jerk median {sm['median_squared_jerk']:.3g} "
                     "rad^2/s^5")
    lines.append("  paper: 4 letters, 5.7 %, p = 0.08")
    return "\n".join(lines)


def figure6(path, runs, names):
    """The paper's Figure 6: joint-space paths without (default) and with refinement."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cols = 7
    rows = int(math.ceil(len(names) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.2 * cols, 2.2 * rows), squeeze=False)
    for k, letter in enumerate(names):
        ax = axes[k // cols][k % cols]
        wp = np.array(letters.joint_path(letter))
        for mode, style in (("default", dict(color="tab:green", ls="--", lw=1.2)),
                            ("refined", dict(color="tab:blue", ls="-", lw=1.4))):
            q = np.array(runs[mode][k]["joint_path"])
            if len(q):
                ax.plot(q[:, 0], q[:, 1], **style)
        ax.plot(wp[:, 0], wp[:, 1], "k.", ms=5)
        d = runs["default"][k]["total_executed_duration"]
        r = runs["refined"][k]["total_executed_duration"]
        ax.set_title(f"{letter}: {d:.2f} s -> {r:.2f} s", fontsize=9)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
    for k in range(len(names), rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("Joint-space paths (pan, tilt [rad]): zero velocities at the way-points "
                 "(green, dashed) and refined (blue)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
