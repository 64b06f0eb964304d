"""End to end (issue 13): a ball touching the robot's front, side or back, or lying beside
it (scenarios/close/), ends approachBall well before its 30 s time limit in every mode:
backed off and approached (success), or refused at once with SR_E_BALL_TOO_CLOSE (a ball
already in the dribbler, off phig), the reason printed by the CLI."""
import json

import pytest

from seamless.domain import scenario
from seamless.domain.scenario import Pose, ball_overlap
from seamless.paths import SCENARIOS

CLOSE = sorted((SCENARIOS / "close").glob("*.json"))
MODES = ("default", "greedy", "refined")
REFUSED = "SR_E_BALL_TOO_CLOSE"
LIMIT = 30.0


def test_placements_touch_or_lie_beside_the_robot():
    names = {p.stem for p in CLOSE}
    assert {"touch_front", "touch_front_corner", "touch_side_front", "touch_side_wheel",
            "touch_side_back", "touch_back", "beside", "beside_behind"} <= names
    for path in CLOSE:
        sc = scenario.load(path)          # valid: the simulator accepts the reset
        assert ball_overlap(sc.robot, sc.ball) is None


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("path", CLOSE, ids=lambda p: p.stem)
def test_close_ball_ends_well_before_the_time_limit(path, mode):
    from conftest import run_cli
    r = run_cli("episode", path, "--mode", mode, "--json")
    res = json.loads(r.stdout)
    assert res["actions"], r.stderr
    a = res["actions"][0]
    assert a["name"] == "approachBall"
    assert a["executed_duration"] < LIMIT / 3, (path.stem, mode, a)
    if res["success"]:
        assert r.returncode == 0
        assert [x["status"] for x in res["actions"]] == ["SR_OK", "SR_OK"]
    else:
        assert r.returncode == 1
        assert a["status"] == REFUSED and a["executed_duration"] < 0.1, (path.stem, mode, a)
        assert "in the dribbler" in a["status_text"]


def test_ball_in_the_dribbler_off_the_goal_heading_is_refused_with_its_reason(cli):
    r = cli("episode", SCENARIOS / "close" / "touch_front.json", "--mode", "default")
    assert r.returncode == 1
    line = r.stdout.splitlines()[0]
    assert line.startswith("approachBall") and REFUSED in line and "in the dribbler" in line


def test_ball_overlapping_a_wheel_is_refused_before_any_process_starts(tmp_path, cli):
    # The wheels (spheres at +-0.165 m) stand out of the chassis: a ball there was kicked
    # away by the contact at the first step and the approach timed out.
    sc = json.loads((SCENARIOS / "close" / "touch_side_wheel.json").read_text())
    sc["ball"] = {"x": 0.0, "y": 0.291}       # touches the chassis side, inside the wheel
    assert ball_overlap(Pose(0.0, 0.0, 0.0), Pose(0.0, 0.291)) == "wheel"
    f = tmp_path / "wheel.json"
    f.write_text(json.dumps(sc))
    r = cli("episode", f)
    assert r.returncode != 0 and "its wheel" in r.stderr
