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
