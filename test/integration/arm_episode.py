"""Chains of reach actions on the arm over real LCM: sr_sim_arm and sr_runtime --domain arm
as processes on udpm, in lock-step (run in a private network namespace).

Runs the same three-way-point path twice: once with the inner way-point velocities free
(the default fill sets them to 0: the arm stops at each way-point) and once with non-zero
velocities bound in the chain. Prints one JSON object with what it observed;
test_arm_episode.py asserts on it.
"""
import json
import subprocess
import sys
import time

import lcm

from seamless.native import import_lcm_types
from seamless.paths import SR_RUNTIME, SR_SIM_ARM

URL = "udpm://239.255.76.67:7667?ttl=0"
WAY_POINTS = [(-0.6, -0.3), (-0.1, 0.2), (0.4, 0.6), (0.9, 0.3)]
# Free ranges of the inner way-points' velocities (the pan moves on through 1 and 2, the
# tilt rises through 1 and turns at 2: bound 0 there), and the velocities of the chain that
# keeps moving.
RANGES = {1: ((0.0, 1.2), (0.0, 1.0)), 2: ((0.0, 1.2), (0.0, 0.0))}
MOVING = {1: (0.8, 0.6), 2: (0.8, 0.0)}
MAX_TICKS = 1500           # the simulator pauses itself after 15 s of plant time
EPISODE_WALL_S = 30.0      # and the script gives up on an episode after this wall time

sr = import_lcm_types()
lc = lcm.LCM(URL)
seen = {"status": None, "events": [], "states": {}, "sim_status": None}


def on_status(channel, data):
    seen["status"] = sr.runtime_status_t.decode(data)


def on_exec(channel, data):
    seen["events"].append(sr.exec_event_t.decode(data))


def on_state(channel, data):
    s = sr.arm_state_t.decode(data)
    seen["states"][(s.epoch, s.tick)] = s


def on_sim_status(channel, data):
    seen["sim_status"] = sr.sim_status_t.decode(data)


lc.subscribe("SR_RT_STATUS_ARM", on_status)
lc.subscribe("SR_EXEC_ARM", on_exec)
lc.subscribe("SR_STATE_ARM", on_state)
lc.subscribe("SR_SIM_STATUS_ARM", on_sim_status)

procs = [subprocess.Popen([str(SR_SIM_ARM), "--lcm", URL, "--quiet"], stderr=subprocess.PIPE),
         subprocess.Popen([str(SR_RUNTIME), "--lcm", URL, "--domain", "arm", "--quiet"],
                          stderr=subprocess.PIPE)]


def alive():
    return all(p.poll() is None for p in procs)


def wait(cond, seconds, what):
    end = time.monotonic() + seconds
    while not cond():
        if time.monotonic() > end or not alive():
            raise SystemExit(f"timed out waiting for {what} "
                             f"(rc: {[p.poll() for p in procs]})")
        lc.handle_timeout(5)


def chain(seq, velocities=None):
    """The chain_t of the path: way-point w's q pan, q tilt, v pan, v tilt have ids
    10 w + 1..4; velocities bound where given (and at the ends), else free in RANGES."""
    c = sr.chain_t()
    c.seq = c.epoch = seq
    c.mode = sr.chain_t.MODE_DEFAULT
    c.n_actions = len(WAY_POINTS) - 1
    for k in range(c.n_actions):
        a = sr.action_t()
        a.type = sr.action_t.ACTION_REACH
        a.n_params = 8
        for side, w in ((0, k), (4, k + 1)):
            for j in range(2):
                a.param_id[side + j] = 10 * w + j + 1
                a.value[side + j] = WAY_POINTS[w][j]
                i = side + 2 + j
                a.param_id[i] = 10 * w + 2 + j + 1
                lo, hi = RANGES[w][j] if w in RANGES else (0.0, 0.0)
                if velocities is not None and w in velocities:
                    a.value[i] = velocities[w][j]
                elif lo < hi:
                    a.is_free[i], a.lo[i], a.hi[i] = True, lo, hi
        c.actions[k] = a
    return c


def episode(seq, velocities=None):
    """One lock-stepped episode of the chain; its events and states."""
    lc.publish("SR_CHAIN_ARM", chain(seq, velocities).encode())
    wait(lambda: seen["status"] is not None and seen["status"].chain_seq == seq,
         5, f"chain {seq} accepted")
    reset = sr.arm_ctrl_t()
    reset.op, reset.seq, reset.lockstep, reset.max_ticks = sr.arm_ctrl_t.OP_RESET, seq, True, \
        MAX_TICKS
    reset.q = list(WAY_POINTS[0])
    reset.qdot = [0.0, 0.0]
    seen["events"] = []
    t0 = time.monotonic()
    lc.publish("SR_SIM_CTRL_ARM", reset.encode())
    ended = (sr.runtime_status_t.STATE_DONE, sr.runtime_status_t.STATE_FAILED)
    wait(lambda: seen["status"].epoch == seq and seen["status"].state in ended,
         EPISODE_WALL_S, f"episode {seq} to end")
    wall = time.monotonic() - t0
    events = [e for e in seen["events"] if e.chain_seq == seq]
    last = max((e.end_tick for e in events), default=0)
    wait(lambda: (seq, last) in seen["states"], 2, f"the state of tick {last}")
    pause = sr.arm_ctrl_t()
    pause.op, pause.seq = sr.arm_ctrl_t.OP_PAUSE, seq
    lc.publish("SR_SIM_CTRL_ARM", pause.encode())
    states = {t: s for (e, t), s in seen["states"].items() if e == seq}
    out = {"state": seen["status"].state, "last_status": seen["status"].last_status,
           "wall_s": wall, "actions": []}
    for e in events:
        end = states[e.end_tick]
        out["actions"].append({
            "index": e.action_index, "status": e.status, "name": e.name,
            "start_tick": e.start_tick, "end_tick": e.end_tick,
            "executed_duration": e.executed_duration,
            "goal": list(e.param[4:6]), "goal_velocity": list(e.param[6:8]),
            "start": list(e.param[0:4]),
            "start_state": list(states[e.start_tick].q) + list(states[e.start_tick].qdot),
            "q_end": list(end.q), "qdot_end": list(end.qdot),
            "is_free": list(e.is_free)})
    out["ticks"] = sorted(states)
    return out


out = {}
try:
    wait(lambda: seen["status"] is not None and seen["sim_status"] is not None, 10,
         "the runtime and the simulator to come up")
    out["default"] = episode(1)
    out["moving"] = episode(2, MOVING)
    out["alive"] = alive()
    out["n_malformed"] = seen["status"].n_malformed
finally:
    quit_msg = sr.arm_ctrl_t()
    quit_msg.op = sr.arm_ctrl_t.OP_QUIT
    lc.publish("SR_SIM_CTRL_ARM", quit_msg.encode())
    for p in procs:
        if p is procs[1]:
            p.terminate()
        try:
            p.wait(timeout=3)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait(timeout=3)
print(json.dumps(out))
sys.exit(0)
