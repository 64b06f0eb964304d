"""The simulator's final status against lost states and refused resets (run in a private
netns by test_final_status.py). Prints one JSON object with what it observed.

1. One soccer episode as is, then the same lock-stepped (deterministic) episode with this
   process dropping the states of its last ticks (Session.drop_state, as if the network had
   lost them): the episode must still succeed with the same final ball, from the
   simulator's paused status of the chain's end tick.
2. A reset the Python loader would take but the simulator refuses (the ball overlapping the
   robot), sent through Session.run: a SessionError naming the reason, at once.
3. The same for the arm: a joint outside its stops.
4. The CLI (`seamless episode`) on a file the loader takes (its overlap check switched off
   here) and the simulator refuses: `seamless: ...` naming the reason, exit 1, at once.
"""
import json
import sys
import time
from pathlib import Path

from seamless import native
from seamless.domain import arm, letters, soccer
from seamless.domain.scenario import load
from seamless.run import episode
from seamless.run.session import Session, SessionError, max_ticks, reset_message

ROOT = Path(__file__).resolve().parents[2]
DROP = int(sys.argv[1]) if len(sys.argv) > 1 else 5
out = {}


def run_soccer(s, scn):
    chain = soccer.chain(scn, seq=0, epoch=0, mode=native.modes()["default"])
    trace = s.run(chain, reset_message(s.sr, scn), max_ticks(scn))
    return trace, episode.summarise(scn, "default", trace)


def refused(s, chain, reset, ticks):
    t0 = time.monotonic()
    try:
        s.run(chain, reset, ticks)
    except SessionError as exc:
        return {"error": str(exc), "seconds": time.monotonic() - t0}
    return {"error": None, "seconds": time.monotonic() - t0}


scn = load(ROOT / "scenarios" / "soccer" / "straight_run.json")
with Session() as s:
    trace, ref = run_soccer(s, scn)
    end = trace.events[-1].end_tick
    out["reference"] = {k: ref[k] for k in ("success", "ball_final", "ball_goal_error", "ticks")}
    out["reference_final_source"] = getattr(episode.final_world(trace), "source", "state")

    s.drop_state = lambda tick: tick > end - DROP
    trace2, dropped = run_soccer(s, scn)
    s.drop_state = None
    out["dropped"] = {k: dropped[k] for k in ("success", "ball_final", "ball_goal_error",
                                              "ticks")}
    out["dropped_end_tick"] = trace2.events[-1].end_tick
    out["dropped_last_state_tick"] = trace2.states[-1].tick if trace2.states else None
    out["dropped_final_source"] = getattr(episode.final_world(trace2), "source", "state")
    # Without the simulator's status (an old simulator) the states alone have no final ball.
    # (summarise reads the chain report once: lcm-gen decodes its boolean arrays as maps.)
    trace2.sim_final = None
    out["dropped_without_status"] = episode.final_world(trace2) is not None

    bad = reset_message(s.sr, scn)
    bad.ball_x, bad.ball_y = bad.robot_x, bad.robot_y   # the ball inside the chassis
    chain = soccer.chain(scn, seq=0, epoch=0, mode=native.modes()["default"])
    out["soccer_refused"] = refused(s, chain, bad, max_ticks(scn))
    # The session goes on after a refusal: the next good episode runs.
    _, again = run_soccer(s, scn)
    out["after_refusal"] = again["success"]

with Session(domain="arm") as s:
    path = letters.joint_path("L")
    c = arm.chain(path, mode=native.modes()["default"])
    out["arm_refused"] = refused(s, c, arm.reset_message(s.sr, (0.0, 10.0)), 3000)

# 4. The CLI: a scenario file whose ball overlaps the robot, with the loader's own overlap
# check switched off (it refuses such a file today), so that only the simulator refuses it.
import contextlib
import io
import tempfile

from seamless import cli
from seamless.domain import scenario as scenario_module

scenario_module.ball_overlap = lambda robot, ball, robot_type=None: None
doc = json.loads((ROOT / "scenarios" / "soccer" / "straight_run.json").read_text())
doc["ball"] = {"x": doc["robot"]["x"], "y": doc["robot"]["y"]}
with tempfile.TemporaryDirectory() as tmp:
    path = Path(tmp) / "overlap.json"
    path.write_text(json.dumps(doc))
    err = io.StringIO()
    t0 = time.monotonic()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = cli.main(["episode", str(path)])
    out["cli"] = {"rc": rc, "stderr": err.getvalue(), "seconds": time.monotonic() - t0}

print(json.dumps(out))
