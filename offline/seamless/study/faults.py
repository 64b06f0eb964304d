"""The fault table (`make faults`, `seamless faults`; docs/faults.md).

Episodes of the committed soccer scenarios under one fault at a time, each row against the
same episodes without it (lock-step is deterministic, so a row's episode either equals its
reference or says what it lost):

- loss: a relay (seamless.run.relay) drops 1, 5 or 20 % of the states and of the commands;
- delay: the relay delays every state and command by 5 or 20 ms;
- kills: the simulator or the runtime is killed (SIGKILL) at a tick of an episode, in
  lock-step and in real time: how long until the robot is stopped safely, how long until the
  episode ends, and what it says;
- flood: a second publisher sends valid states of another episode at 1 kHz (ten times the
  control rate) to the runtime during the episodes;
- garbage: a second publisher sends 10,000 malformed messages to the runtime's state channel
  in bursts during the episodes.

For each row: episodes completed (equal to their reference), episodes lost (with the
reason), wall time per episode, what was resent, and the messages counted where they were
counted (the relay, the simulator's and the runtime's statuses). Runs inside a private
network namespace (seamless.run.netns); every loop is bounded in count and time.
"""
import json
import os
import random
import signal
import threading
import time

import lcm

from seamless import native
from seamless.domain import soccer
from seamless.domain.scenario import load
from seamless.paths import SCENARIOS
from seamless.run import episode as episode_mod
from seamless.run.relay import Link
from seamless.run.session import Session, SessionError, max_ticks, reset_message

MODES = ("default", "greedy", "refined")
KEYS = ("success", "total_executed_duration", "ticks", "ball_final")
LOSSES = (0.01, 0.05, 0.20)
DELAYS = (0.005, 0.020)
KILL_TICK = 300               # the tick of straight_run at which a process is killed
FLOOD_RATE = 1000.0           # [Hz] valid states of another episode (10 x the control rate)
FLOOD_EPOCH = 1_000_000       # ... of this epoch, which no episode of the session uses
GARBAGE_MESSAGES = 10_000
GARBAGE_BURST = 100           # messages per burst, one burst every GARBAGE_PERIOD
GARBAGE_PERIOD = 0.02         # [s]
STOP_WATCH = 1.0              # [s] how long the kill rows watch the commands and states
STANDSTILL_SPEED = 0.01       # [m/s] the robot stands still below this speed
SEED = 13                     # the relay's drop stream (written in the report)
# As the soak: the refinement ends at its evaluation budget, not at the wall-clock deadline,
# so that a slower, loaded episode still equals its reference.
RUNTIME_ARGS = ("--refine-deadline-us", "1000000")


def scenarios():
    return [load(p) for p in sorted((SCENARIOS / "soccer").glob("*.json"))]


def straight_run():
    return load(SCENARIOS / "soccer" / "straight_run.json")


def _outcome(r):
    return {k: r[k] for k in KEYS}


def run_episodes(session, items):
    """Each (scenario, mode) once: a list of {scenario, mode, outcome, lost, link, wall}."""
    out = []
    for scn, mode in items:
        t0 = time.monotonic()
        try:
            r = episode_mod.run(session, scn, mode)
            out.append({"scenario": scn.name, "mode": mode, "outcome": _outcome(r),
                        "lost": r["lost"], "link": r["link"],
                        "wall": time.monotonic() - t0})
        except SessionError as exc:
            out.append({"scenario": scn.name, "mode": mode, "outcome": None,
                        "lost": f"SessionError: {exc}", "link": {},
                        "wall": time.monotonic() - t0})
    return out


def _fresh_status(session, timeout=2.0):
    """The runtime's and the simulator's statuses published after now (1 Hz)."""
    rt0, sim0 = session._rt_status, session._sim_status
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and (session._rt_status is rt0 or
                                           session._sim_status is sim0):
        session._handle(20)
    return session._rt_status, session._sim_status


def _counters(session):
    rt, sim = _fresh_status(session)
    return {"runtime": {k: int(getattr(rt, k)) for k in
                        ("n_received", "n_state", "n_chain", "n_malformed", "n_stale",
                         "n_cmd_resent")},
            "sim": {k: int(getattr(sim, k)) for k in
                    ("n_state", "n_state_resent", "n_cmd", "n_cmd_ignored", "n_stall")}}


def _delta(after, before):
    return {side: {k: after[side][k] - before[side][k] for k in after[side]}
            for side in after}


def summarise_row(name, episodes, refs, counters=None, extra=None):
    ref = {(e["scenario"], e["mode"]): e["outcome"] for e in refs}
    same = [e for e in episodes if e["outcome"] is not None and e["lost"] is None
            and e["outcome"] == ref[(e["scenario"], e["mode"])]]
    row = {
        "row": name, "episodes": len(episodes), "completed_as_reference": len(same),
        "lost": [f"{e['scenario']}/{e['mode']}: {e['lost']}" for e in episodes if e["lost"]],
        "differ": [f"{e['scenario']}/{e['mode']}" for e in episodes
                   if e["lost"] is None and e not in same],
        "wall_per_episode": sum(e["wall"] for e in episodes) / max(1, len(episodes)),
        "states_resent": sum(e["link"].get("states_resent", 0) for e in episodes),
        "commands_resent": sum(e["link"].get("commands_resent", 0) for e in episodes),
    }
    if counters is not None:
        row["counted"] = counters
    if extra:
        row.update(extra)
    return row


# ---- rows -------------------------------------------------------------------------------
def relay_row(name, link, items, refs):
    with Session(relay=link, runtime_args=RUNTIME_ARGS) as s:
        before = _counters(s)
        eps = run_episodes(s, items)
        counted = _delta(_counters(s), before)
    relay = s.relay_final     # written by the relay as it stopped
    links = relay["links"] if relay else []
    return summarise_row(name, eps, refs, counted, {
        "relay": {"states": links[0] if links else None, "commands": links[1] if len(links) > 1
                  else None}})


class _Watch:
    """Records (monotonic time, decoded message) of one channel on one URL in a thread, for
    the kill rows: the commands that reach the simulator, or the states of the plant."""

    def __init__(self, url, channel, msg_type):
        self.lc = lcm.LCM(url)
        self.msgs = []
        self.lc.subscribe(channel, lambda c, d: self.msgs.append((time.monotonic(),
                                                                  msg_type.decode(d))))
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _loop(self):
        while not self._stop.is_set():
            self.lc.handle_timeout(10)

    def stop(self):
        self._stop.set()
        self._thread.join(timeout=2.0)


def kill_row(victim, lockstep):
    """straight_run in default mode with `victim` ("sim" or "runtime") killed as the state of
    KILL_TICK arrives. Measures the time from the kill to the robot's safe stop (the sim
    killed: the runtime's first unsolicited stop; the runtime killed: in lock-step the world
    no longer advances, in real time the first state standing still after the simulator's
    watchdog braked) and to the episode's end."""
    name = f"{victim} killed ({'lock-step' if lockstep else 'real time'})"
    scn = straight_run()
    s = Session(runtime_args=RUNTIME_ARGS)
    sr = s.sr
    cmds = _Watch(s.cmd_url, s.channel("SR_CMD"), sr.cmd_t)
    states = _Watch(s.state_url, s.channel("SR_STATE"), sr.state_t)
    proc = s._procs[victim][0]
    killed = []

    def at_state(tick):
        if tick >= KILL_TICK and not killed:
            proc.send_signal(signal.SIGKILL)
            killed.append(time.monotonic())
        return False
    s.drop_state = at_state
    chain = soccer.chain(scn, seq=0, epoch=0, mode=native.modes()["default"])
    reason = None
    try:
        trace = s.run(chain, reset_message(sr, scn), max_ticks(scn), lockstep=lockstep,
                      wall_timeout=30.0)
        reason = trace.lost or ("timed out" if trace.timed_out else "not lost")
    except SessionError as exc:
        reason = str(exc).splitlines()[0]
    ended = time.monotonic()
    time.sleep(STOP_WATCH)
    cmds.stop()
    states.stop()
    try:
        s.close()
    except (OSError, SessionError):
        pass
    if not killed:
        return {"row": name, "error": "the kill tick was never reached", "reason": reason}
    k = killed[0]
    after_states = [(t, m) for t, m in states.msgs if t >= k]
    row = {"row": name, "episodes": 1, "reason": reason, "seconds_to_end": ended - k}
    if victim == "sim":
        stop = next((t for t, m in cmds.msgs if t >= k and m.tick == sr.cmd_t.TICK_NONE
                     and m.flags & sr.cmd_t.FLAG_STOP), None)
        row["seconds_to_safe_stop"] = None if stop is None else stop - k
        row["safe_stop"] = "the runtime's unsolicited stop (FLAG_STOP, TICK_NONE)"
    elif lockstep:
        ticks = sorted({m.tick for _, m in after_states})
        row["ticks_after_kill"] = len([t for t in ticks if t > KILL_TICK + 1])
        row["seconds_to_safe_stop"] = 0.0 if row["ticks_after_kill"] == 0 else None
        row["safe_stop"] = "the lock-stepped world does not advance without a command"
    else:
        still = next((t for t, m in after_states if abs(m.robot_v) < STANDSTILL_SPEED), None)
        row["seconds_to_safe_stop"] = None if still is None else still - k
        row["speed_at_kill"] = next((abs(m.robot_v) for _, m in after_states), None)
        row["safe_stop"] = (f"the simulator's watchdog brakes; the first state below "
                            f"{STANDSTILL_SPEED} m/s")
    return row


def _publisher_thread(url, channel, messages, rate, stop):
    """Publishes `messages` (a generator of bytes) on `channel` at `rate` [Hz] or in bursts
    (rate None: GARBAGE_BURST every GARBAGE_PERIOD) until exhausted or stopped; the count."""
    lc = lcm.LCM(url)
    sent = [0]

    def loop():
        next_t = time.monotonic()
        for data in messages:
            if stop.is_set():
                return
            lc.publish(channel, data)
            sent[0] += 1
            if rate is not None:
                next_t += 1.0 / rate
            elif sent[0] % GARBAGE_BURST == 0:
                next_t += GARBAGE_PERIOD
            else:
                continue
            delay = next_t - time.monotonic()
            if delay > 0:
                time.sleep(delay)
    t = threading.Thread(target=loop, daemon=True)
    t.start()
    return t, sent


def _flood_states(sr, limit):
    for k in range(limit):
        m = sr.state_t()
        m.utime, m.tick, m.epoch = k * 1000, k, FLOOD_EPOCH
        m.domain, m.robot = sr.state_t.DOMAIN_SOCCER, sr.state_t.ROBOT_ROLLER
        m.robot_x, m.ball_x = -2.0, -1.66
        yield m.encode()


def _garbage(limit, seed):
    rng = random.Random(seed)
    for _ in range(limit):
        yield bytes(rng.getrandbits(8) for _ in range(rng.randint(0, 200)))


def injected_row(name, kind, items, refs):
    """The episodes with a second publisher on the runtime's state channel."""
    with Session(runtime_args=RUNTIME_ARGS) as s:
        before = _counters(s)
        stop = threading.Event()
        limit = 10 ** 7 if kind == "flood" else GARBAGE_MESSAGES
        msgs = _flood_states(s.sr, limit) if kind == "flood" else _garbage(limit, SEED)
        t, sent = _publisher_thread(s._rt_state_url, s.channel("SR_STATE"), msgs,
                                    FLOOD_RATE if kind == "flood" else None, stop)
        eps = run_episodes(s, items)
        stop.set()
        t.join(timeout=5.0)
        counted = _delta(_counters(s), before)
    return summarise_row(name, eps, refs, counted, {"injected": sent[0]})


def run(quick=False):
    """Every row; `quick` runs fewer episodes per row (the smoke test)."""
    scns = scenarios()
    items = [(scn, m) for scn in scns for m in MODES]
    if quick:
        items = items[:3]
    slow_items = [(straight_run(), m) for m in MODES][:1 if quick else 3]
    t0 = time.monotonic()
    keys = {(scn.name, m) for scn, m in items}
    with Session(runtime_args=RUNTIME_ARGS) as s:
        refs = run_episodes(s, items + [(scn, m) for scn, m in slow_items
                                        if (scn.name, m) not in keys])
    rows = [summarise_row("none (reference)", [r for r in refs
                                               if (r["scenario"], r["mode"]) in keys], refs)]
    for p in LOSSES:
        rows.append(relay_row(f"loss {p:.0%}", Link(p, 0.0, SEED), items, refs))
    for d in DELAYS:
        rows.append(relay_row(f"delay {d * 1e3:g} ms", Link(0.0, d, SEED), slow_items,
                              [r for r in refs if r["scenario"] == "straight_run"]))
    for victim in ("sim", "runtime"):
        for lockstep in (True, False):
            rows.append(kill_row(victim, lockstep))
    rows.append(injected_row(f"flood of valid states at {FLOOD_RATE:g} Hz", "flood",
                             items, refs))
    rows.append(injected_row(f"garbage burst ({GARBAGE_MESSAGES} malformed)", "garbage",
                             items, refs))
    return {"seed": SEED, "kill_tick": KILL_TICK, "wall_time": time.monotonic() - t0,
            "rows": rows}


def _cell(v, fmt="{:.3f}"):
    return "-" if v is None else fmt.format(v)


def markdown(report):
    """The table of docs/faults.md."""
    lines = ["| fault | episodes completed as without it | lost | wall per episode [s] | "
             "states / commands resent | safe stop after [s] | episode ended after [s] | "
             "counted |",
             "|---|---|---|---|---|---|---|---|"]
    for r in report["rows"]:
        if "seconds_to_end" in r or "error" in r:
            lines.append(f"| {r['row']} | - | {r.get('reason', r.get('error'))} | - | - | "
                         f"{_cell(r.get('seconds_to_safe_stop'))} | "
                         f"{_cell(r.get('seconds_to_end'))} | {r.get('safe_stop', '')} |")
            continue
        c = r.get("counted", {})
        rt, sim = c.get("runtime", {}), c.get("sim", {})
        counted = []
        if r.get("relay"):
            st, cm = r["relay"]["states"], r["relay"]["commands"]
            counted.append(f"relay dropped {st['dropped']} of {st['received']} states, "
                           f"{cm['dropped']} of {cm['received']} commands")
        if "injected" in r:
            counted.append(f"injected {r['injected']}")
        if rt:
            counted.append(f"runtime received {rt['n_received']}, malformed "
                           f"{rt['n_malformed']}, stale stops {rt['n_stale']}")
        if sim:
            counted.append(f"simulator stalls {sim['n_stall']}")
        lost = len(r["lost"])
        lines.append(f"| {r['row']} | {r['completed_as_reference']} of {r['episodes']} | "
                     f"{lost}{': ' + '; '.join(r['lost'][:2]) if lost else ''} | "
                     f"{r['wall_per_episode']:.2f} | {r['states_resent']} / "
                     f"{r['commands_resent']} | - | - | {'; '.join(counted)} |")
    return "\n".join(lines)


def main(out=None, quick=False):
    report = run(quick=quick)
    if out:
        os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
        with open(out, "w") as f:
            json.dump(report, f, indent=1)
    print(markdown(report))
    return report
