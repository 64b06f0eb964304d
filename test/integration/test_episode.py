"""End to end: `seamless episode` runs sr_sim and sr_runtime as processes over udpm in a
private network namespace, and the ball reaches the goal."""
import json
import math
from pathlib import Path

import lcm
import pytest

from seamless.native import import_lcm_types
from seamless.paths import SCENARIOS

SCENARIO = SCENARIOS / "soccer" / "paper_figure1.json"


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    from conftest import run_cli
    log = tmp_path_factory.mktemp("ep") / "events.lcmlog"
    r = run_cli("episode", SCENARIO, "--json", "--log", log)
    assert r.returncode == 0, r.stderr + r.stdout
    return json.loads(r.stdout), log


def test_ball_reaches_goal(episode):
    result, _ = episode
    sc = json.loads(SCENARIO.read_text())
    assert result["success"]
    ball = result["ball_final"]
    assert math.hypot(ball["x"] - sc["goal"]["x"], ball["y"] - sc["goal"]["y"]) < 0.3
    assert [a["name"] for a in result["actions"]] == ["approachBall", "dribbleBall"]
    assert all(a["status"] == "SR_OK" and a["executed_duration"] > 0 for a in result["actions"])
    # Hand-over on the same tick: the dribble starts where the approach ended.
    a, d = result["actions"]
    assert d["start_tick"] == a["end_tick"]
    assert math.isclose(result["total_executed_duration"],
                        sum(x["executed_duration"] for x in result["actions"]))


def test_default_mode_fills_free_parameters_naively(episode):
    result, _ = episode
    sc = json.loads(SCENARIO.read_text())
    free = {(f["id"], f["name"]): f for f in result["free_parameters"]}
    phig = free[(13, "phig")]["value"]
    to_goal = math.atan2(sc["goal"]["y"] - sc["ball"]["y"], sc["goal"]["x"] - sc["ball"]["x"])
    assert abs(math.remainder(phig - to_goal, 2 * math.pi)) < 1e-9
    assert free[(14, "vtrag")]["value"] == pytest.approx(0.3)


def test_log_holds_one_event_per_action(episode):
    result, log = episode
    sr = import_lcm_types()
    events = [sr.exec_event_t.decode(e.data) for e in lcm.EventLog(str(log), "r")
              if e.channel == "SR_EXEC"]
    assert [e.name for e in events] == ["approachBall", "dribbleBall"]
    assert [e.action_index for e in events] == [0, 1]
    assert [e.executed_duration for e in events] == \
        [a["executed_duration"] for a in result["actions"]]


def test_lcm_logplayer_replays_the_log(episode, netns_script):
    _, log = episode
    r = netns_script(Path(__file__).with_name("replay_log.py"), log)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["player_rc"] == 0
    assert out["names"] == ["approachBall", "dribbleBall"]


def test_episode_is_deterministic(episode, cli):
    first, _ = episode
    r = cli("episode", SCENARIO, "--json")
    assert r.returncode == 0, r.stderr
    again = json.loads(r.stdout)
    strip = lambda res: [(a["params"], a["start_tick"], a["end_tick"]) for a in res["actions"]]
    assert strip(again) == strip(first)
    assert again["ball_final"] == first["ball_final"]
