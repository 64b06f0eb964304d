"""sr_runtime, sr_sim and sr_sim_arm cannot outlive their parent (run in a private netns).

A parent process starts the three and is killed with SIGKILL (no chance to clean up). This
script is their subreaper, so it sees them end and how: each must be gone within 2 s, having
stopped cleanly on the SIGTERM of PR_SET_PDEATHSIG (exit status 0), and the runtime must
have published its final stop (cmd_t: zero, FLAG_STOP, TICK_NONE) on the way out.

Prints one JSON object; test_parent_death_c13.py asserts on it.
"""
import ctypes
import json
import os
import signal
import subprocess
import sys
import time

import lcm

from seamless.native import import_lcm_types
from seamless.paths import SR_RUNTIME, SR_SIM, SR_SIM_ARM

PR_SET_CHILD_SUBREAPER = 36
libc = ctypes.CDLL(None, use_errno=True)
if libc.prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) != 0:
    raise SystemExit(f"prctl(PR_SET_CHILD_SUBREAPER): errno {ctypes.get_errno()}")

sr = import_lcm_types()
lc = lcm.LCM("udpm://239.255.76.67:7667?ttl=0")
seen = {"rt_status": 0, "sim_status": 0, "arm_status": 0, "cmds": []}


def count(key):
    return lambda c, d: seen.__setitem__(key, seen[key] + 1)


lc.subscribe("SR_RT_STATUS", count("rt_status"))
lc.subscribe("SR_SIM_STATUS", count("sim_status"))
lc.subscribe("SR_SIM_STATUS_ARM", count("arm_status"))
lc.subscribe("SR_CMD", lambda c, d: seen["cmds"].append(sr.cmd_t.decode(d)))

PARENT = """
import subprocess, sys, time
procs = [subprocess.Popen([exe, "--quiet"]) for exe in sys.argv[1:]]
print(*(p.pid for p in procs), flush=True)
time.sleep(3600)
"""
parent = subprocess.Popen([sys.executable, "-c", PARENT, str(SR_RUNTIME), str(SR_SIM),
                           str(SR_SIM_ARM)], stdout=subprocess.PIPE, text=True)
names = ["sr_runtime", "sr_sim", "sr_sim_arm"]
pids = dict(zip(names, map(int, parent.stdout.readline().split())))
out = {"pids": pids}
try:
    # All three up: each has published a status.
    end = time.monotonic() + 10
    while not (seen["rt_status"] and seen["sim_status"] and seen["arm_status"]):
        if time.monotonic() > end:
            raise SystemExit(f"not all started: {seen}")
        lc.handle_timeout(20)
    out["alive_before"] = {n: os.path.exists(f"/proc/{p}") for n, p in pids.items()}
    seen["cmds"].clear()

    os.kill(parent.pid, signal.SIGKILL)
    killed = time.monotonic()
    parent.wait(timeout=5)
    exits = {}
    while len(exits) < len(pids) and time.monotonic() - killed < 5:
        for n, p in pids.items():
            if n in exits:
                continue
            try:
                done, status = os.waitpid(p, os.WNOHANG)
            except ChildProcessError:   # not ours after all: gone if /proc says so
                done, status = (p, 0) if not os.path.exists(f"/proc/{p}") else (0, 0)
            if done:
                exits[n] = {"after_s": time.monotonic() - killed,
                            "exit_code": os.waitstatus_to_exitcode(status)}
        lc.handle_timeout(10)
    out["exits"] = exits
    stops = [c for c in seen["cmds"] if c.tick == sr.cmd_t.TICK_NONE
             and c.flags & sr.cmd_t.FLAG_STOP and c.v == 0.0 and c.omega == 0.0]
    out["final_stop_published"] = len(stops) >= 1
finally:
    for n, p in pids.items():
        try:
            os.kill(p, signal.SIGKILL)
            os.waitpid(p, 0)
        except (ProcessLookupError, ChildProcessError):
            pass
    if parent.poll() is None:
        parent.kill()
print(json.dumps(out))
