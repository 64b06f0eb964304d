"""Bad input at the runtime's LCM boundary, played by a Python plant (run in a private netns).

Prints one JSON object with what it observed; test_runtime_inputs.py asserts on it.
"""
import json
import math
import subprocess
import sys
import time

import lcm

from seamless.domain import soccer
from seamless.domain.scenario import parse
from seamless.native import import_lcm_types
from seamless.paths import SR_RUNTIME
from soccer_states import state, stop_runtime, wait as wait_on

sr = import_lcm_types()
lc = lcm.LCM("udpm://239.255.76.67:7667?ttl=0")
seen = {"status": None, "cmds": []}
lc.subscribe("SR_RT_STATUS", lambda c, d: seen.__setitem__("status", sr.runtime_status_t.decode(d)))
lc.subscribe("SR_CMD", lambda c, d: seen["cmds"].append((time.monotonic(), sr.cmd_t.decode(d))))
proc = subprocess.Popen([str(SR_RUNTIME), "--quiet"], stderr=subprocess.PIPE)
out = {}


def pump(seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        lc.handle_timeout(5)


def wait(cond, seconds, what):
    wait_on(lc, proc, cond, seconds, what)


try:
    wait(lambda: seen["status"] is not None, 5, "the first runtime status")
    base = seen["status"].n_malformed
    sc = parse({"format": "seamless-scenario/1", "domain": "soccer",
                "robot": {"x": 0.0, "y": 1.0, "phi": 0.0}, "ball": {"x": 3.0, "y": 1.0},
                "goal": {"x": 1.0, "y": 3.0, "phi": 2.6}})
    good = soccer.chain(sc, seq=7, epoch=5).encode()
    bad = [("SR_CHAIN", b"\x00garbage\xff" * 3),                 # wrong fingerprint
           ("SR_CHAIN", good[: len(good) // 2]),                # truncated
           ("SR_CHAIN", state(0, 5).encode()),                  # another type
           ("SR_CHAIN", b""),                                   # empty
           ("SR_STATE", b"\x01\x02\x03"),                       # garbage state
           ("SR_STATE", state(0, 5).encode()[:-9])]             # truncated state
    for ch, data in bad:
        lc.publish(ch, data)
    wait(lambda: seen["status"].n_malformed >= base + len(bad), 3,
         lambda: f"malformed counts ({seen['status'].n_malformed - base} of {len(bad)})")
    pump(0.05)
    out["malformed_counted"] = seen["status"].n_malformed - base
    out["alive_after_garbage"] = proc.poll() is None

    # A chain whose shared id 14 (arrival speed) has ranges that do not intersect, [0.5, 1]
    # in approachBall and [0, 0.3] in dribbleBall, is refused with a status, not run.
    empty = soccer.chain(sc, seq=8, epoch=5)
    empty.actions[0].lo[7], empty.actions[0].hi[7] = 0.5, 1.0
    before = seen["status"].n_malformed
    lc.publish("SR_CHAIN", empty.encode())
    wait(lambda: seen["status"].n_malformed > before, 3, "the empty-range chain rejected")
    out["empty_range_status"] = seen["status"].last_status
    out["empty_range_state"] = seen["status"].state

    # A good chain runs on its epoch: one command per state, same tick and epoch.
    lc.publish("SR_CHAIN", good)
    wait(lambda: seen["status"].chain_seq == 7, 3, "the chain accepted")
    seen["cmds"].clear()
    for tick in range(20):
        lc.publish("SR_STATE", state(tick, 5).encode())
        wait(lambda: any(c.tick == tick for _, c in seen["cmds"]), 2, f"the command of {tick}")
    answers = [c for _, c in seen["cmds"] if c.tick != sr.cmd_t.TICK_NONE]
    out["answered_ticks"] = sorted({c.tick for c in answers})
    out["answers_match_epoch"] = all(c.epoch == 5 for c in answers)
    out["moving"] = any(abs(c.v) > 1e-6 or abs(c.omega) > 1e-6 for c in answers)

    # The state stops arriving: the runtime stops the robot and says so.
    last_state = time.monotonic()            # just after the command of the last state
    seen["cmds"].clear()
    wait(lambda: any(c.flags & sr.cmd_t.FLAG_STOP for _, c in seen["cmds"]), 2, "a stop")
    first_stop = next(t for t, c in seen["cmds"] if c.flags & sr.cmd_t.FLAG_STOP)
    stop = next(c for _, c in seen["cmds"] if c.flags & sr.cmd_t.FLAG_STOP)
    out["stop_latency_s"] = first_stop - last_state
    out["stop_is_zero"] = stop.v == 0.0 and stop.omega == 0.0 and stop.tick == sr.cmd_t.TICK_NONE
    wait(lambda: seen["status"].state == sr.runtime_status_t.STATE_STALE, 2, "status STALE")
    out["n_stale"] = seen["status"].n_stale
    pump(0.1)
    out["stops_repeat"] = sum(1 for _, c in seen["cmds"] if c.flags & sr.cmd_t.FLAG_STOP)

    # NaN in a state: counted and dropped, no command answers it, and it does not count as
    # the state coming back.
    before = seen["status"].n_malformed
    lc.publish("SR_STATE", state(20, 5, robot_x=math.nan).encode())
    wait(lambda: seen["status"].n_malformed > before, 3, "the NaN state rejected")
    out["nan_answered"] = any(c.tick == 20 for _, c in seen["cmds"])
    out["stale_after_nan"] = seen["status"].state == sr.runtime_status_t.STATE_STALE

    # States come back: it resumes the chain.
    lc.publish("SR_STATE", state(21, 5).encode())
    wait(lambda: seen["status"].state == sr.runtime_status_t.STATE_RUNNING, 2, "resume")
    out["resumed"] = True
    out["alive_at_end"] = proc.poll() is None
finally:
    stop_runtime(proc)
print(json.dumps(out))
sys.exit(0)
