"""Scenario files: every bad field is named, through the library and through the CLI."""
import copy
import json

import pytest

from seamless.domain import scenario

GOOD = {
    "format": "seamless-scenario/1", "name": "t", "domain": "soccer", "seed": 3,
    "robot": {"x": 0.0, "y": 1.0, "phi": 0.0, "v": 0.0},
    "ball": {"x": 3.0, "y": 1.0},
    "goal": {"x": 1.0, "y": 3.0, "phi": 2.6},
}


def mutate(path, value):
    obj = copy.deepcopy(GOOD)
    *parents, last = path.split(".")
    node = obj
    for p in parents:
        node = node[p]
    if value is KeyError:
        del node[last]
    else:
        node[last] = value
    return obj


def test_good_scenario_round_trips(tmp_path):
    sc = scenario.parse(GOOD)
    assert sc.goal.phi == 2.6 and sc.max_time == 60.0
    f = tmp_path / "s.json"
    sc.write(f)
    assert scenario.load(f).to_json() == sc.to_json()


@pytest.mark.parametrize("path,value,message", [
    ("robot.x", KeyError, "robot.x: missing field"),
    ("ball", KeyError, "ball: missing field"),
    ("format", KeyError, "format: missing field"),
    ("robot.phi", "north", 'robot.phi: expected a number, got "north"'),
    ("robot.v", True, "robot.v: expected a number, got true"),
    ("seed", 1.5, "seed: expected an integer"),
    ("goal", [1, 2], "goal: expected an object"),
    ("domain", "hockey", 'domain: "hockey" is not one of'),
    ("ball.y", 40.0, "ball.y: 40 is out of range [-6, 6]"),
    ("robot.v", 3.0, "robot.v: 3 is out of range [0, 2]"),
    ("goal.phi", 7.0, "goal.phi: 7 is out of range"),
    ("max_time", 0.0, "max_time: 0 is out of range"),
    ("robot.z", 1.0, "robot.z: unknown field"),
    ("profile", {"wheel_slip": 2.0}, "profile.wheel_slip: 2 is out of range"),
])
def test_bad_field_is_named(path, value, message):
    with pytest.raises(scenario.ScenarioError) as err:
        scenario.parse(mutate(path, value), "bad.json")
    assert str(err.value).startswith("bad.json: ")
    assert message in str(err.value)


def test_non_finite_is_rejected():
    # JSON has no NaN, but Python's json module accepts it: reject it by name.
    with pytest.raises(scenario.ScenarioError, match="robot.y: must be finite"):
        scenario.parse(mutate("robot.y", float("nan")))


def test_cli_names_the_field_and_starts_nothing(cli, tmp_path):
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(mutate("goal.x", "far")))
    r = cli("episode", f, "--json")
    assert r.returncode == 2
    assert 'goal.x: expected a number, got "far"' in r.stderr
    assert r.stdout == ""


def test_cli_reports_broken_json_with_line(cli, tmp_path):
    f = tmp_path / "broken.json"
    f.write_text('{\n  "format": "seamless-scenario/1",\n  "robot": {\n')
    r = cli("episode", f)
    assert r.returncode == 2
    assert "broken.json: not JSON" in r.stderr and "line" in r.stderr


def test_cli_missing_file(cli, tmp_path):
    r = cli("episode", tmp_path / "nope.json")
    assert r.returncode == 2 and "cannot read" in r.stderr


def test_shipped_scenarios_are_valid():
    from seamless.paths import SCENARIOS
    files = sorted((SCENARIOS / "soccer").glob("*.json"))
    assert len(files) >= 5
    for f in files:
        scenario.load(f)


def test_help_lists_verbs(cli):
    r = cli("--help")
    assert r.returncode == 0 and "episode" in r.stdout and "demo" in r.stdout


# ---- the simulator's limits (issue 13): what the simulator refuses, the loader refuses

def _c_params():
    """sim_soccer_default_params' `p->NAME = VALUE;` of sim/soccer_world.c, evaluated."""
    import math
    import re

    from conftest import ROOT
    text = (ROOT / "sim" / "soccer_world.c").read_text()
    out = {}
    for name, expr in re.findall(r"p->([a-z_.]+) = ([0-9.eM_PI*/ +-]+);", text):
        out[name] = eval(expr.replace("M_PI", "math.pi"), {"math": math})
    return out, text


def test_profile_and_body_limits_are_the_simulators():
    import re

    from conftest import ROOT
    params, text = _c_params()
    for name in ("chassis_length", "chassis_width", "ball_radius", "guide_radius",
                 "guide_clearance", "guide_depth_frac", "roller_radius",
                 "roller_contact_angle", "roller_preload_depth", "held_back_tol",
                 "held_front_tol", "held_side_tol", "bar_segments"):
        assert getattr(scenario, name.upper()) == pytest.approx(params[name], abs=1e-12), name
    header = (ROOT / "sim" / "soccer_world.h").read_text()
    off = float(re.search(r"#define SIM_SOCCER_DRIBBLER_OFFSET ([0-9.]+)", header).group(1))
    assert scenario.soccer.DRIBBLER_OFFSET == off
    assert float(re.search(r"double r = p->ball_radius, tol = ([0-9.]+);", text).group(1)) \
        == scenario.OVERLAP_TOL
    for field, const in (("wheel_slip", scenario.SIM_MAX_WHEEL_SLIP),
                         ("ball_rolling_friction", scenario.SIM_MAX_BALL_ROLLING_FRICTION)):
        m = re.search(rf"in->{field} >= 0\.0 && in->{field} <= ([0-9.]+)\)", text)
        assert float(m.group(1)) == const, field
    plant = (ROOT / "sim" / "plant.h").read_text()
    assert int(re.search(r"#define SIM_PLANT_MAX_DELAY (\d+)", plant).group(1)) == \
        scenario.SIM_MAX_ACTUATION_DELAY
    assert float(re.search(r"#define SIM_PLANT_MAX_SENSOR_NOISE ([0-9.]+)", plant).group(1)) \
        == scenario.SIM_MAX_SENSOR_NOISE
    # the loader's ranges lie within the simulator's
    assert scenario.MAX_SENSOR_NOISE <= scenario.SIM_MAX_SENSOR_NOISE
    assert scenario.MAX_ACTUATION_DELAY <= scenario.SIM_MAX_ACTUATION_DELAY
    assert scenario.MAX_WHEEL_SLIP == scenario.SIM_MAX_WHEEL_SLIP
    assert scenario.MAX_BALL_ROLLING_FRICTION == scenario.SIM_MAX_BALL_ROLLING_FRICTION


@pytest.mark.parametrize("value, ok", [(0.1, True), (0.0094, True), (0.1001, False),
                                       (1.0, False)])
def test_rolling_friction_the_simulator_refuses(value, ok):
    obj = copy.deepcopy(GOOD)
    obj["profile"] = {"ball_rolling_friction": value}
    if ok:
        assert scenario.parse(obj, "s.json").profile.ball_rolling_friction == value
    else:
        with pytest.raises(scenario.ScenarioError,
                           match=r"s.json: profile.ball_rolling_friction: .* out of range "
                                 r"\[0, 0.1\]"):
            scenario.parse(obj, "s.json")


@pytest.mark.parametrize("ball, part", [
    ((0.0, 1.0), "chassis"),            # at the robot's centre
    ((0.25, 1.0), "chassis"),           # touching the front
    ((-0.3, 1.0), "chassis"),           # behind
    ((0.0, 1.25), "chassis"),           # beside
    ((0.36, 1.02), "guide posts"),      # 2 cm beside the pocket: on a post
    ((0.34, 1.0), None),                # held: in the pocket
    ((0.35, 1.0), None),
    ((0.5, 1.0), None),                 # clear ahead
    ((0.0, 1.31), "wheel"),             # clear of the chassis, not of the wheel (y 0.165)
    ((0.2, 1.31), None),                # beside the chassis, ahead of the wheel
    ((0.0, 1.36), None),                # clear beside the wheel (0.165 + 0.19 + tolerance)
])
def test_ball_overlapping_the_robot(ball, part):
    obj = mutate("ball.x", ball[0])
    obj["ball"]["y"] = ball[1]
    if part is None:
        scenario.parse(obj, "s.json")
    else:
        with pytest.raises(scenario.ScenarioError,
                           match=rf"s.json: ball: the ball at .* overlaps the robot at "
                                 rf"\(0, 1, phi 0\) \(its {part};"):
            scenario.parse(obj, "s.json")


def test_robot_type_defaults_to_the_roller_robot_and_names_a_bad_one():
    assert scenario.parse(copy.deepcopy(GOOD), "s.json").robot_type == "roller"
    obj = copy.deepcopy(GOOD)
    obj["robot_type"] = "guide"
    sc = scenario.parse(obj, "s.json")
    assert sc.robot_type == "guide" and sc.to_json()["robot_type"] == "guide"
    obj["robot_type"] = "pioneer"
    with pytest.raises(scenario.ScenarioError,
                       match=r's.json: robot_type: "pioneer" is not one of roller, guide'):
        scenario.parse(obj, "s.json")


@pytest.mark.parametrize("ball, part", [
    ((0.34, 1.0), None),                # held: resting on the bar's back
    ((0.335, 1.0), "bar"),              # 5 mm into the bar's back
    ((0.40, 1.13), "bar"),              # through the bar's side, off the pocket
    ((0.36, 1.0), None),                # 2 cm ahead of the back, on the axis
    ((0.0, 1.31), "wheel"),             # the body is the roller robot's
])
def test_the_guide_robots_bar(ball, part):
    obj = mutate("ball.x", ball[0])
    obj["ball"]["y"] = ball[1]
    obj["robot_type"] = "guide"
    if part is None:
        scenario.parse(obj, "s.json")
    else:
        with pytest.raises(scenario.ScenarioError, match=rf"\(its {part};"):
            scenario.parse(obj, "s.json")


def test_overlap_follows_the_heading():
    import math
    obj = mutate("robot.phi", math.pi / 2)          # facing +y: the pocket is at y + 0.34
    obj["ball"] = {"x": 0.0, "y": 1.34}
    scenario.parse(obj, "s.json")
    obj["ball"] = {"x": 0.36, "y": 1.0}             # beside the wheel now
    scenario.parse(obj, "s.json")
    obj["ball"] = {"x": 0.3, "y": 1.0}              # beside the chassis, on the wheel
    with pytest.raises(scenario.ScenarioError, match="its wheel"):
        scenario.parse(obj, "s.json")
    obj["ball"] = {"x": 0.25, "y": 1.0}
    with pytest.raises(scenario.ScenarioError, match="its chassis"):
        scenario.parse(obj, "s.json")


def test_cli_refuses_an_overlapping_ball(cli, tmp_path):
    obj = mutate("ball.x", 0.1)
    p = tmp_path / "touching.json"
    p.write_text(json.dumps(obj))
    r = cli("episode", p)
    assert r.returncode == 2 and f"{p}: ball: the ball at (0.1, 1) overlaps the robot" \
        in r.stderr, r.stderr
