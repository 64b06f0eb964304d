"""Motor babbling: execute an action for random parameterisations and log every execution.

    seamless babble --domain soccer --action approachBall -n 750 --seed S --out FILE.lcmlog

Each episode resets the plant to a random start (the only message a simulator needs beyond
what a robot gets), sends a chain whose parameters are all bound to random values, and
records the runtime's execution events. dribbleBall is babbled the way it runs in a plan,
after an approachBall with a random approach angle and speed, so its start states are the
real ones; those episodes log both actions.

Episodes are independent and seeded by (seed, index), so the log is the same whatever the
number of parallel simulator instances; it is written in episode order. With
--until-stable, babbling stops early once the test MAE of a model trained on what has been
gathered stops improving (the paper's criterion, section III.C); the learning curve is
printed and plotted.

The arm's reach is babbled by `run_arm`: random chains of reach actions through random
way-points, every action of a chain a row.
"""
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import lcm
import numpy as np

from seamless.domain import arm, soccer
from seamless.domain.scenario import Pose, Scenario
from seamless.native import import_lcm_types
from seamless.run import netns
from seamless.run.pool import Pool
from seamless.run.session import Session, max_ticks, reset_message

# Where babbling draws from: the field's play area less a margin for the robot to turn.
X_HALF, Y_HALF = 7.5, 4.5
AREA = (X_HALF, Y_HALF)
START_SPEED_MAX = 1.0        # [m/s] the robot may already be moving when an action starts
APPROACH_DIST = (0.5, 7.0)   # dribbler point to ball [m]
BALL_CLEAR_OF_ROBOT = 0.5    # robot centre to ball [m]: half the chassis diagonal + r + play
# Ball to its goal [m]: the soccer task's domain (docs/models.md). A goal pose closer than
# 1.5 m with an arbitrary heading is a manoeuvre, not a dribble; the models clamp and flag
# such inputs, and the experiments draw scenarios from the same domain.
DRIBBLE_DIST = (1.5, 6.0)
# [s] of plant time; a longer episode is logged as failed: an approach's 10 s at most and
# the dribble's time limit
EPISODE_MAX_TIME = {r: 10.0 + limit for r, limit in soccer.ACTION_TIME_LIMIT.items()}
BATCH = 50                   # --until-stable: episodes between two learning-curve points
STABLE_MIN = 150             # ... fewest episodes before it may stop
STABLE_WINDOW = 3            # ... points whose MAE must agree
STABLE_REL = 0.05            # ... within this fraction


@dataclass(frozen=True)
class Episode:
    index: int
    scenario: Scenario
    approach: tuple     # approachBall's arrival heading and speed (phig, vtrag)


def draw(action, seed, index, robot=soccer.DEFAULT_ROBOT):
    """The random parameterisation of episode `index` (independent of every other one); the
    robot changes no draw, so both robots babble the same episodes."""
    rng = np.random.default_rng([seed, index])
    rx, ry = soccer.random_point(rng, AREA)
    phi = rng.uniform(-math.pi, math.pi)
    v0 = rng.uniform(0.0, START_SPEED_MAX)
    dx, dy = soccer.dribbler_point(rx, ry, phi)
    while True:     # a ball drawn inside the robot's body is drawn again
        bx, by = soccer.random_point(rng, AREA, near=(dx, dy), dist=APPROACH_DIST)
        if math.hypot(bx - rx, by - ry) >= BALL_CLEAR_OF_ROBOT:
            break
    phig = rng.uniform(-math.pi, math.pi)
    vtrag = rng.uniform(*soccer.DRIBBLE_ENTRY_SPEED)
    if action == "dribbleBall":
        gx, gy = soccer.random_point(rng, AREA, near=(bx, by), dist=DRIBBLE_DIST)
        goal = Pose(gx, gy, rng.uniform(-math.pi, math.pi))
    else:
        goal = Pose(bx, by, phig)      # unused by an approach-only chain
    sc = Scenario(name=f"babble-{action}-{seed}-{index}", domain="soccer",
                  seed=int(rng.integers(0, 2**31)), robot=Pose(rx, ry, phi, v0),
                  ball=Pose(bx, by), goal=goal, max_time=EPISODE_MAX_TIME[robot],
                  robot_type=robot)
    return Episode(index, sc, (phig, vtrag))


def chain_for(sr, action, ep):
    """A chain with every parameter bound: babbling measures, it does not choose."""
    c = soccer.chain(ep.scenario, seq=0, epoch=0)
    phig, vtrag = ep.approach
    for a, (i_phi, i_v) in ((c.actions[0], (6, 7)), (c.actions[1], (2, 3))):
        for i, value in ((i_phi, phig), (i_v, vtrag)):
            a.is_free[i] = False
            a.value[i] = a.lo[i] = a.hi[i] = value
    if action == "dribbleBall":
        d = c.actions[1]
        d.value[7] = d.lo[7] = d.hi[7] = 0.0
    else:
        c.n_actions = 1
        c.actions[1] = sr.action_t()
    return c


def _episode(session, task):
    """One babbling episode in a pool worker: (encoded chain, encoded events, timed out)."""
    action, seed, index = task
    sr = session.sr
    ep = draw(action, seed, index, session.robot)
    chain = chain_for(sr, action, ep)
    # seq from the episode, not the worker: the log is the same for any --jobs.
    trace = session.run(chain, reset_message(sr, ep.scenario), max_ticks(ep.scenario),
                        seq=index + 1)
    return chain.encode(), trace.raw_events, trace.timed_out


def _learning_point(action, rows):
    from seamless.learn import train
    params = np.array([r[0] for r in rows])
    durations = np.array([r[1] for r in rows])
    return train.train_action(params, durations, action).test_mae


def _stable(curve):
    if len(curve) < STABLE_WINDOW or curve[-1][0] < STABLE_MIN:
        return False
    maes = [m for _, m in curve[-STABLE_WINDOW:]]
    return (max(maes) - min(maes)) <= STABLE_REL * max(maes)


def plot_curve(curve, action, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot([n for n, _ in curve], [m for _, m in curve], "o-")
    ax.set_xlabel("episodes n")
    ax.set_ylabel("test MAE [s]")
    ax.set_title(f"{action}: learning curve (2/3 train, 1/3 test)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(action, n, seed, out, jobs=None, until_stable=False, progress=True,
        external_url=None, robot=soccer.DEFAULT_ROBOT):
    """Babble `n` episodes (fewer with until_stable) and write them to the LCM log `out`.
    external_url: babble a robot (its runtime and plant already running there) instead of
    simulators started here; the reset message is then the robot's to honour.
    robot: the soccer robot babbled (soccer.ROBOTS).

    Returns a summary dict: episodes, events per action, failures, wall time, curve."""
    from tqdm import tqdm
    sr = import_lcm_types()
    jobs = 1 if external_url else (jobs or max(1, min(os.cpu_count() or 1, n)))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    pool = Pool(_episode, jobs, {"record_states": False, "robot": robot},
                external_url=external_url,
                what="babbling workers")
    done, next_to_write = {}, 0
    rows, curve, failures = [], [], 0
    counts = {}
    log = lcm.EventLog(str(out), "w", overwrite=True)
    bar = tqdm(total=n, desc=f"babble {action}", unit="ep", disable=not progress)
    target = min(n, BATCH) if until_stable else n


    def submit(indices):
        for i in indices:
            pool.submit(i, (action, seed, i))
    try:
        submit(range(0, target))
        while next_to_write < target:
            index, result, error = pool.get(timeout=120)
            if error is not None:
                raise RuntimeError(f"babbling episode {index}: {error}")
            done[index] = result
            bar.update(1)
            # Write in episode order, so the log does not depend on the number of workers.
            while next_to_write in done:
                chain_data, events, timed_out = done.pop(next_to_write)
                utime = next_to_write * 1_000_000
                log.write_event(utime, "SR_CHAIN", chain_data)
                ok = False
                for k, data in enumerate(events):
                    log.write_event(utime + 1 + k, "SR_EXEC", data)
                    ev = sr.exec_event_t.decode(data)
                    counts[ev.name] = counts.get(ev.name, 0) + 1
                    if ev.name == action and ev.status == 0:
                        rows.append((list(ev.param[:ev.n_params]), ev.executed_duration))
                        ok = True
                failures += 0 if ok else 1
                next_to_write += 1
                if until_stable and next_to_write == target and len(rows) >= 3:
                    curve.append((len(rows), _learning_point(action, rows)))
                    bar.write(f"  n = {len(rows):4d}  test MAE {curve[-1][1]:.3f} s")
                    if not _stable(curve) and target < n:
                        more = min(n, target + BATCH)
                        submit(range(target, more))
                        target = more
    finally:
        bar.close()
        log.close()
        pool.close()
    wall = time.monotonic() - t0
    if not until_stable and len(rows) >= 3:
        # The learning curve of the whole log, at the batch sizes (the paper's criterion).
        sizes = list(range(STABLE_MIN, len(rows), BATCH)) + [len(rows)]
        curve = [(k, _learning_point(action, rows[:k])) for k in sizes]
    return {"action": action, "robot": robot, "episodes": next_to_write, "rows": len(rows),
            "failed": failures, "events": counts, "wall_time_s": wall, "jobs": jobs,
            "log": str(out), "learning_curve": curve,
            "stopped_early": until_stable and next_to_write < n}


def run_arm(n_rows, seed, log_path, progress=True):
    """Execute random chains of reach actions with random feasible way-point velocities
    until n_rows reach events are logged (every action of a chain is a row: its start is
    the measured state, so later actions start moving). Returns a summary."""
    if not netns.inside():
        raise RuntimeError("arm babbling opens LCM multicast sockets: run it inside a private "
                           "network namespace (seamless.run.netns)")
    rng = np.random.default_rng(seed)
    t0 = time.monotonic()
    rows = failed = chains = 0
    log = lcm.EventLog(str(log_path), "w", overwrite=True)
    with Session(domain="arm") as s:
        while rows < n_rows and chains < 4 * n_rows:
            path = arm.random_path(rng, 4)
            ranges = arm.way_point_ranges(path)
            vel = {w: tuple(rng.uniform(lo, hi) for lo, hi in ranges[w])
                   for w in range(1, len(path) - 1)}
            c = arm.chain(path, mode=0, velocities=vel)
            trace = s.run(c, arm.reset_message(s.sr, path[0], seed=int(rng.integers(1 << 31))),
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
