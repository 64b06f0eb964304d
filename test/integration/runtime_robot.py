"""A runtime started for one soccer robot, played states of the other (run in a private
netns): it reports its robot, drops each foreign state with SR_E_ROBOT and answers none,
then drives its own robot's states. Prints one JSON object; test_runtime_robot.py asserts.
"""
import json
import subprocess
import sys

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
lc.subscribe("SR_CMD", lambda c, d: seen["cmds"].append(sr.cmd_t.decode(d)))
out = {}
bad = subprocess.run([str(SR_RUNTIME), "--robot", "tank"], capture_output=True, text=True,
                     timeout=10)
out["unknown_robot"] = [bad.returncode, bad.stderr.strip()]
proc = subprocess.Popen([str(SR_RUNTIME), "--quiet", "--robot", "guide"],
                        stderr=subprocess.PIPE)


def wait(cond, seconds, what):
    wait_on(lc, proc, cond, seconds, what)


try:
    wait(lambda: seen["status"] is not None, 5, "the first runtime status")
    out["status_robot"] = seen["status"].robot
    sc = parse({"format": "seamless-scenario/1", "domain": "soccer", "robot_type": "guide",
                "robot": {"x": 0.0, "y": 1.0, "phi": 0.0}, "ball": {"x": 3.0, "y": 1.0},
                "goal": {"x": 1.0, "y": 3.0, "phi": 2.6}})
    lc.publish("SR_CHAIN", soccer.chain(sc, seq=7, epoch=5).encode())
    wait(lambda: seen["status"].chain_seq == 7, 3, "the chain accepted")
    base = seen["status"].n_malformed
    for tick in range(5):           # the roller robot's states
        lc.publish("SR_STATE", state(tick, 5).encode())
    wait(lambda: seen["status"].n_malformed >= base + 5, 3, "the foreign states dropped")
    out["foreign_dropped"] = seen["status"].n_malformed - base
    out["foreign_status"] = seen["status"].last_status
    out["foreign_answered"] = any(c.tick != sr.cmd_t.TICK_NONE for c in seen["cmds"])
    seen["cmds"].clear()
    for tick in range(5):           # its own
        lc.publish("SR_STATE", state(tick, 5, robot=sr.state_t.ROBOT_GUIDE).encode())
        wait(lambda: any(c.tick == tick for c in seen["cmds"]), 2, f"the command of {tick}")
    out["own_answered"] = sorted({c.tick for c in seen["cmds"] if c.tick != sr.cmd_t.TICK_NONE})
    # A session of the other robot driving this runtime refuses before any episode.
    from seamless.run.session import Session, SessionError
    try:
        Session(spawn=False, url="udpm://239.255.76.67:7667?ttl=0", robot="roller").close()
        out["session_refused"] = None
    except SessionError as exc:
        out["session_refused"] = str(exc)
finally:
    stop_runtime(proc)
print(json.dumps(out))
sys.exit(0)
