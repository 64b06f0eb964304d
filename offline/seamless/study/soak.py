"""The soak test (`make soak`, `seamless soak`): many lock-step soccer episodes through ONE
long-running Session, one sr_sim and one sr_runtime for the whole run, with both cores
loaded by busy-loop workers of its own.

A fixed set of scenarios is drawn from a seeded generator (the experiment's geometry, on a
seed stream of its own: [SEED_STREAM, seed, index], clear of babbling's and the
experiment's [seed, index]) and cycled with the three modes. Episodes in lock-step are
deterministic, so the first run of each (scenario, mode) is its reference, and every
repeat must give the same outcome: the success flag, each event's action, status,
executed duration and end tick, and the final ball from the simulator's paused status
(trace.sim_final). Counted apart:

- failures: episodes that did not succeed (a reference that fails and repeats just as it
  did is a hard scenario, not a fault of the processes);
- false failures: episodes that timed out, raised (SessionError or another error), came
  without the simulator's final status, or differ from their reference.

Every few episodes the resident set (VmRSS, /proc/PID/status) of sr_sim, sr_runtime and
this process is sampled, with the load average; the report gives the first sample after
the warm-up, the last, the maximum and the growth after the warm-up.

Session keeps its processes in `_procs` (name -> (Popen, log file)) and has no public
accessor for their pids: this module reads `_procs` (session.py is not changed here).
Runs inside a private network namespace (seamless.run.netns).
"""
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np

from seamless import native
from seamless.domain import soccer
from seamless.run import episode as episode_mod
from seamless.run import netns
from seamless.run.session import Session, SessionError, max_ticks, reset_message
from seamless.study.experiment import PROFILES, draw_from

SEED_STREAM = 0x50AC          # the first word of every soak scenario's seed sequence
DEFAULT_EPISODES = 10_000
DEFAULT_SCENARIOS = 50        # x 3 modes = 150 references, each repeated ~66 times
DEFAULT_SEED = 1
DEFAULT_SAMPLE_EVERY = 100
WARMUP_SHARE = 0.10           # the RSS baseline: the first sample at or after 10 % of the run
RSS_GOAL_PERCENT = 1.0        # the goal reported against: growth after warm-up below 1 %
DEFAULT_TIME_LIMIT = 6 * 3600.0
MAX_LISTED = 10               # failures and false failures listed with their reason
# The refinement ends at its evaluation budget, not at the wall-clock deadline (5 ms by
# default): on a loaded machine the deadline changes the refiner's answer, and a repeat
# would differ from its reference for a reason that is not the plumbing under test.
SOAK_RUNTIME_ARGS = ("--refine-deadline-us", "1000000")
MAX_CONSECUTIVE_ERRORS = 20   # SessionErrors in a row (processes alive) before giving up
EPISODE_WALL_MIN = 5.0        # [s] the least wall time an episode is given near the limit


# ---- scenarios --------------------------------------------------------------------------
def draw(seed, index):
    """Soak scenario `index` of `seed`: the experiment's geometry (robot, ball and goal in
    the area, the robot at rest, the clean plant) on the soak's own seed stream."""
    return draw_from(np.random.default_rng([SEED_STREAM, seed, index]),
                     f"soak-{seed}-{index:03d}", PROFILES["clean"])


# ---- measurements -------------------------------------------------------------------------
def vm_rss_kib(pid):
    """VmRSS [KiB] of a process from /proc/PID/status; None if it has gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        return None
    return None


def load_average():
    """The machine's 1, 5 and 15 minute load averages (/proc/loadavg)."""
    with open("/proc/loadavg") as f:
        return [float(v) for v in f.read().split()[:3]]


def session_pids(session):
    """{"sim": pid, "runtime": pid} of a spawned Session (its private _procs)."""
    return {name: proc.pid for name, (proc, _) in session._procs.items()
            if name in ("sim", "runtime")}


# ---- load -------------------------------------------------------------------------------------
# A busy loop that ends by itself at its deadline or as soon as its parent is gone.
_BUSY = ("import os, sys, time\n"
         "p, end = os.getppid(), time.monotonic() + float(sys.argv[1])\n"
         "while time.monotonic() < end and os.getppid() == p:\n"
         "    for _ in range(200000):\n"
         "        pass\n")


class Load:
    """`n` busy-loop worker processes at this process's priority, each bounded by
    `seconds` and by this process's life; stop() ends them (also called on SIGINT and
    SIGTERM through the run's cleanup)."""

    def __init__(self, n, seconds):
        self.procs = [subprocess.Popen([sys.executable, "-c", _BUSY, f"{seconds:.3f}"],
                                       stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                       stderr=subprocess.DEVNULL) for _ in range(n)]

    def alive(self):
        return sum(p.poll() is None for p in self.procs)

    def stop(self):
        for p in self.procs:
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=3.0)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


# ---- one episode --------------------------------------------------------------------------
def outcome(result, trace):
    """What a repeat must reproduce exactly: success, the events (action index, status,
    executed duration, end tick), and the final ball from the simulator's paused status."""
    fin = trace.sim_final
    return {
        "success": bool(result["success"]),
        "events": [(int(e.action_index), int(e.status), float(e.executed_duration),
                    int(e.end_tick)) for e in trace.events],
        "ball_final": None if fin is None else (float(fin.ball_x), float(fin.ball_y)),
    }


def difference(ref, got):
    """A short text of how `got` differs from `ref` (None: the same)."""
    diffs = []
    if ref["success"] != got["success"]:
        diffs.append(f"success {ref['success']} -> {got['success']}")
    if len(ref["events"]) != len(got["events"]):
        diffs.append(f"{len(ref['events'])} events -> {len(got['events'])}")
    for a, b in zip(ref["events"], got["events"]):
        if a != b:
            diffs.append(f"action {a[0]}: (status, duration, end tick) "
                         f"({a[1]}, {a[2]!r}, {a[3]}) -> ({b[1]}, {b[2]!r}, {b[3]})")
            break
    if ref["ball_final"] != got["ball_final"]:
        diffs.append(f"ball_final {ref['ball_final']} -> {got['ball_final']}")
    return "; ".join(diffs) or None


def failure_class(result):
    """Why an episode did not succeed: the first action not SR_OK, too few actions, or the
    ball too far from the goal."""
    if result.get("timed_out"):
        return "timed out"
    bad = [a for a in result["actions"] if a["status"] != "SR_OK"]
    if bad:
        return f"{bad[0]['name']} {bad[0]['status']}"
    if result["ball_goal_error"] is None:
        return "no final world"
    if result["ball_goal_error"] > episode_mod.BALL_GOAL_TOLERANCE:
        return f"ball more than {episode_mod.BALL_GOAL_TOLERANCE:.2f} m from the goal"
    return "fewer actions than the chain"


def run_episode(session, scenario, mode, wall_timeout):
    """One lock-step episode of `scenario` in `mode`: (episode JSON, trace)."""
    sr = session.sr
    chain = soccer.chain(scenario, seq=0, epoch=0, mode=native.modes()[mode])
    trace = session.run(chain, reset_message(sr, scenario), max_ticks(scenario),
                        wall_timeout=wall_timeout)
    return episode_mod.summarise(scenario, mode, trace), trace


# ---- the run ------------------------------------------------------------------------------
def _rss_summary(samples, warmup_episode):
    out = {}
    for name in ("sim", "runtime", "harness"):
        vals = [(s["episode"], s["rss_kib"].get(name)) for s in samples
                if s["rss_kib"].get(name) is not None]
        after = [v for e, v in vals if e >= warmup_episode]
        if not vals:
            out[name] = None
            continue
        first = after[0] if after else None
        last = vals[-1][1]
        out[name] = {
            "first_kib": vals[0][1],
            "after_warmup_kib": first,
            "last_kib": last,
            "max_kib": max(v for _, v in vals),
            "growth_after_warmup_percent": None if not first or len(after) < 2 else
            100.0 * (last - first) / first,
        }
    return out


def run(episodes=DEFAULT_EPISODES, seed=DEFAULT_SEED, load=True,
        time_limit=DEFAULT_TIME_LIMIT, scenarios=DEFAULT_SCENARIOS,
        sample_every=DEFAULT_SAMPLE_EVERY, progress=None):
    """Run the soak; returns the report (a JSON-able dict). progress: callable(text) or
    None. Bounded by `episodes` and by `time_limit` [s] wall (the episodes not run are
    reported). Must run inside a private network namespace."""
    if not netns.inside():
        raise RuntimeError("the soak opens LCM multicast sockets: run it inside a private "
                           "network namespace (seamless soak does)")
    if episodes < 1 or scenarios < 1 or sample_every < 1 or not time_limit > 0:
        raise ValueError("episodes, scenarios and sample_every >= 1, time_limit > 0")
    modes = native.mode_names()
    pool = [draw(seed, i) for i in range(scenarios)]
    pairs = [(i, m) for i in range(scenarios) for m in modes]
    t0 = time.monotonic()
    deadline = t0 + time_limit
    warmup_episode = int(math.ceil(WARMUP_SHARE * episodes))

    refs = {}                 # (scenario index, mode) -> outcome of the first clean run
    ref_failures = {}         # class -> [(scenario, mode)]
    failures, false_failures = [], []
    n_failures = n_false = n_deadline_hits = n_false_deadline = 0
    samples, loads = [], []
    stopped = None
    done = 0
    consecutive_errors = 0
    load_procs = None
    session = None

    # SIGINT and SIGTERM end the run between episodes: blocked while the episodes run (a
    # signal in the middle of one would interrupt LCM's select, an OSError the run would
    # count as a false failure), taken with sigtimedwait before each episode. An episode is
    # bounded by its wall timeout. While the processes start (the mask would be inherited),
    # a handler records them.
    stop_sigs = {signal.SIGINT, signal.SIGTERM}
    signalled = []

    def on_signal(signum, frame):
        signalled.append(signal.Signals(signum).name)

    def pending_stop():
        if not signalled:
            got = signal.sigtimedwait(stop_sigs, 0)
            if got is not None:
                signalled.append(signal.Signals(got.si_signo).name)
        return signalled[0] if signalled else None
    old = {s: signal.signal(s, on_signal) for s in stop_sigs}
    blocked = False

    def sample(i):
        rss = {name: vm_rss_kib(pid) for name, pid in pids.items()}
        rss["harness"] = vm_rss_kib(os.getpid())
        la = load_average()
        loads.append(la[0])
        samples.append({"episode": i, "wall_s": round(time.monotonic() - t0, 3),
                        "rss_kib": rss, "loadavg": la,
                        "load_workers": 0 if load_procs is None else load_procs.alive()})

    try:
        if load:
            load_procs = Load(os.cpu_count() or 2, time_limit + 60.0)
        try:
            session = Session(record_states=False, runtime_args=SOAK_RUNTIME_ARGS)
        except OSError as exc:    # e.g. a signal interrupting LCM's select as it comes up
            raise RuntimeError(f"the Session did not come up: {type(exc).__name__}: {exc}"
                               + (f" ({signalled[0]} received)" if signalled else "")) \
                from None
        pids = session_pids(session)
        signal.pthread_sigmask(signal.SIG_BLOCK, stop_sigs)
        blocked = True
        sample(0)
        for i in range(episodes):
            if pending_stop():
                stopped = f"{signalled[0]} received"
                break
            remaining = deadline - time.monotonic()
            if remaining < EPISODE_WALL_MIN:
                stopped = f"time limit ({time_limit:g} s) reached"
                break
            k, mode = pairs[i % len(pairs)]
            sc = pool[k]
            key = (k, mode)
            where = {"episode": i, "scenario": sc.name, "mode": mode}
            try:
                result, trace = run_episode(session, sc, mode,
                                            min(30.0 + max_ticks(sc) * 0.01, remaining))
                consecutive_errors = 0
            except (SessionError, RuntimeError, OSError) as exc:
                if pending_stop():  # from a terminal, SIGINT reaches the processes too
                    stopped = f"{signalled[0]} received"
                    break
                n_false += 1
                consecutive_errors += 1
                if len(false_failures) < MAX_LISTED:
                    false_failures.append({**where, "reason": f"{type(exc).__name__}: {exc}"})
                done = i + 1
                dead = [n for n, (p, _) in session._procs.items() if p.poll() is not None]
                if dead:
                    stopped = f"{', '.join(dead)} exited (code " \
                        f"{session._procs[dead[0]][0].returncode}) at episode {i}"
                    break
                if consecutive_errors >= MAX_CONSECUTIVE_ERRORS:
                    stopped = f"{consecutive_errors} errors in a row at episode {i}"
                    break
                if done % sample_every == 0:
                    sample(done)
                continue
            done = i + 1
            hit = any(a["refinement"]["deadline_hit"] for a in result["actions"])
            n_deadline_hits += hit
            got = outcome(result, trace)
            got["deadline_hit"] = hit          # not compared: the reason says so
            if trace.timed_out and time.monotonic() >= deadline - 1e-3:
                stopped = f"time limit ({time_limit:g} s) reached during episode {i}"
                done = i                       # cut by the limit: not counted
                break
            if not got["success"]:
                n_failures += 1
                if len(failures) < MAX_LISTED:
                    failures.append({**where, "reason": failure_class(result)})
            reason = None
            if trace.timed_out:
                reason = "timed out"
            elif got["ball_final"] is None:
                reason = "no final status from the simulator (sim_final)"
            elif key in refs:
                reason = difference(refs[key], got)
                whose = [w for w, h in (("this episode", hit),
                                        ("the reference", refs[key]["deadline_hit"])) if h]
                if reason is not None and whose:
                    reason += f" (the refinement of {' and '.join(whose)} hit its deadline)"
                    n_false_deadline += 1
            else:
                refs[key] = got
                if not got["success"]:
                    ref_failures.setdefault(failure_class(result), []).append(
                        f"{sc.name}/{mode}")
            if reason is not None:
                n_false += 1
                if len(false_failures) < MAX_LISTED:
                    false_failures.append({**where, "reason": reason})
            if done % sample_every == 0:
                sample(done)
            if progress is not None and done % max(1, episodes // 20) == 0:
                progress(f"soak: {done}/{episodes} episodes, {n_failures} failed, "
                         f"{n_false} false failures, {time.monotonic() - t0:.0f} s")
    finally:
        if blocked:
            pending_stop()
            signal.pthread_sigmask(signal.SIG_UNBLOCK, stop_sigs)   # on_signal takes more
        try:
            if session is not None and (not samples or samples[-1]["episode"] != done):
                sample(done)
        finally:
            if load_procs is not None:
                load_procs.stop()
            if session is not None:
                session.close()
            for s, h in old.items():
                signal.signal(s, h)
    if stopped is None and signalled:
        stopped = f"{signalled[0]} received"
    wall = time.monotonic() - t0
    rss = _rss_summary(samples, warmup_episode)
    growth = [rss[n]["growth_after_warmup_percent"] for n in ("sim", "runtime") if rss[n]]
    return {
        "episodes_requested": episodes,
        "episodes_run": done,
        "stopped_early": stopped,
        "seed": seed,
        "seed_stream": [SEED_STREAM, seed, "index"],
        "scenarios": scenarios,
        "modes": list(modes),
        "load_workers": 0 if not load else (os.cpu_count() or 2),
        "time_limit_s": time_limit,
        "wall_time_s": round(wall, 3),
        "episodes_per_s": round(done / wall, 3) if wall > 0 else None,
        "one_session": True,
        "pids": pids if session is not None else None,
        "failures": n_failures,
        "false_failures": n_false,
        "failures_listed": failures,
        "false_failures_listed": false_failures,
        "references": len(refs),
        "reference_failures_by_class": {c: {"count": len(v), "examples": v[:MAX_LISTED]}
                                        for c, v in sorted(ref_failures.items())},
        "refinement_deadline_hits": n_deadline_hits,
        "false_failures_after_a_deadline_hit": n_false_deadline,
        "loadavg_1min": None if not loads else {
            "min": min(loads), "mean": round(sum(loads) / len(loads), 3), "max": max(loads)},
        "rss_warmup_episode": warmup_episode,
        "rss": rss,
        "rss_samples": samples,
        "goal": {
            "rss_growth_below_percent": RSS_GOAL_PERCENT,
            "rss_met": None if len(growth) < 2 or any(g is None for g in growth) else
            all(g < RSS_GOAL_PERCENT for g in growth),
            "zero_false_failures": n_false == 0,
        },
    }


def text_report(r):
    """The summary table printed to stdout."""
    lines = [f"soak: {r['episodes_run']}/{r['episodes_requested']} episodes "
             f"({r['scenarios']} scenarios x {len(r['modes'])} modes, seed {r['seed']}) "
             f"through one Session in {r['wall_time_s']:.1f} s "
             f"({r['episodes_per_s']} episodes/s), load workers: {r['load_workers']}"]
    if r["stopped_early"]:
        lines.append(f"  stopped early: {r['stopped_early']}")
    la = r["loadavg_1min"]
    if la:
        lines.append(f"  load average (1 min): min {la['min']:.2f}, mean {la['mean']:.2f}, "
                     f"max {la['max']:.2f}")
    lines.append(f"  failures: {r['failures']}   false failures: {r['false_failures']}   "
                 f"episodes whose refinement hit its deadline: "
                 f"{r['refinement_deadline_hits']} "
                 f"({r['false_failures_after_a_deadline_hit']} of the false failures)")
    for f in r["false_failures_listed"]:
        lines.append(f"    false: #{f['episode']} {f['scenario']}/{f['mode']}: {f['reason']}")
    for f in r["failures_listed"]:
        lines.append(f"    failed: #{f['episode']} {f['scenario']}/{f['mode']}: {f['reason']}")
    if r["reference_failures_by_class"]:
        lines.append(f"  references that fail ({r['references']} references):")
        for c, v in r["reference_failures_by_class"].items():
            lines.append(f"    {v['count']:4d}  {c}")
    lines.append(f"  RSS [KiB] (warm-up: samples from episode {r['rss_warmup_episode']}):")
    lines.append(f"    {'process':<9}{'first':>9}{'warm':>9}{'last':>9}{'max':>9}{'growth':>10}")
    for name, s in r["rss"].items():
        if s is None:
            lines.append(f"    {name:<9}  (no sample)")
            continue
        g = s["growth_after_warmup_percent"]

        def k(v):
            return "-" if v is None else str(v)
        lines.append(f"    {name:<9}{k(s['first_kib']):>9}{k(s['after_warmup_kib']):>9}"
                     f"{k(s['last_kib']):>9}{k(s['max_kib']):>9}"
                     f"{'-' if g is None else f'{g:+.2f} %':>10}")
    goal = r["goal"]
    met = {True: "met", False: "NOT met", None: "not measured"}
    lines.append(f"  goal: RSS growth of sr_sim and sr_runtime < "
                 f"{goal['rss_growth_below_percent']:g} % after warm-up: "
                 f"{met[goal['rss_met']]}; zero false failures: "
                 f"{met[goal['zero_false_failures']]}")
    return "\n".join(lines)
