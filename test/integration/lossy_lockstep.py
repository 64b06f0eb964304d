"""Lock-step over a lossy link (issue 13, item 1; run in a private netns by
test_lossy_lockstep.py). Prints one JSON object with what it observed.

1. The committed soccer scenarios in every mode, and one arm letter, once directly and once
   through a relay (seamless.run.relay) that drops `loss` of the states and of the
   commands: lock-step is deterministic and a resend repeats the same bytes, so every
   episode must complete exactly as without loss.
2. A runtime that stops answering mid-episode (SIGSTOP): the simulator stalls and the
   episode ends, naming the tick that got no command, within a second of the stop.
3. A simulator that stops mid-episode: the runtime reports its states stale and the
   episode ends within a second, saying the states stopped.
"""
import json
import signal
import sys
import time
from pathlib import Path

from seamless.domain.scenario import load
from seamless.run import episode
from seamless.run.relay import Link
from seamless.run.session import Session

ROOT = Path(__file__).resolve().parents[2]
LOSS = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05
SEED = int(sys.argv[2]) if len(sys.argv) > 2 else 11
MODES = ("default", "greedy", "refined")
KEYS = ("success", "total_executed_duration", "ticks", "ball_final")
scenarios = [load(p) for p in sorted((ROOT / "scenarios" / "soccer").glob("*.json"))]


def soccer_episodes(s):
    out = []
    for scn in scenarios:
        for mode in MODES:
            r = episode.run(s, scn, mode)
            out.append({"scenario": scn.name, "mode": mode, "lost": r["lost"],
                        "link": r["link"], **{k: r[k] for k in KEYS}})
    return out


def letter(s):
    r = episode.run_letter(s, "L", "refined")
    return {k: r[k] for k in ("success", "total_executed_duration", "lost", "link")}


def stopped_mid_episode(s, name, tick):
    """Run straight_run with process `name` stopped (SIGSTOP) as the state of `tick` comes;
    the seconds from the stop to the episode's end, and what the episode said."""
    scn = load(ROOT / "scenarios" / "soccer" / "straight_run.json")
    proc = s._procs[name][0]
    stop_at = []

    def at_state(t):
        if t == tick and not stop_at:
            proc.send_signal(signal.SIGSTOP)
            stop_at.append(time.monotonic())
        return False    # every state is kept
    s.drop_state = at_state
    try:
        r = episode.run(s, scn, "default")
    finally:
        s.drop_state = None
        proc.send_signal(signal.SIGCONT)
    return {"seconds_after_stop": time.monotonic() - stop_at[0], "lost": r["lost"],
            "success": r["success"]}


out = {"loss": LOSS, "seed": SEED}
with Session() as s:
    out["reference"] = soccer_episodes(s)
    out["stalled_runtime"] = stopped_mid_episode(s, "runtime", 300)
    out["stopped_sim"] = stopped_mid_episode(s, "sim", 300)
    out["after_stops"] = soccer_episodes(s)[:3]
with Session(relay=Link(LOSS, 0.0, SEED)) as s:
    out["lossy"] = soccer_episodes(s)
out["relay"] = s.relay_final
with Session(domain="arm") as s:
    out["arm_reference"] = letter(s)
with Session(domain="arm", relay=Link(LOSS, 0.0, SEED)) as s:
    out["arm_lossy"] = letter(s)
out["arm_relay"] = s.relay_final
print(json.dumps(out))
