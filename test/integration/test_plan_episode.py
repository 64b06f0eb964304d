"""End to end on the planning path, over udpm in a private namespace: the runtime
(--await-plan) asks, the planner node (its own process, Fast Downward in a child) anchors
the runtime's belief state and plans, the runtime instantiates the plan through its compiled
binding table, refines and executes it on the simulator. And the bad plans: the runtime
refuses them with a status code, keeps the robot stopped and asks again."""
import json
import math

import pytest

from seamless.paths import SCENARIOS

HERE = __import__("pathlib").Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def soccer_refined():
    from conftest import run_cli
    r = run_cli("episode", SCENARIOS / "plan" / "soccer_dribble.json", "--mode", "refined",
                "--json")
    assert r.returncode == 0, r.stderr + r.stdout
    return json.loads(r.stdout)


def test_soccer_plan_is_executed_and_refined(soccer_refined):
    res = soccer_refined
    assert res["success"], res
    assert res["plan"]["steps"] == ["approachBall", "dribbleBall"]
    assert [a["name"] for a in res["actions"]] == ["approachBall", "dribbleBall"]
    free = {f["name"]: f for f in res["free_parameters"]}
    assert set(free) == {"phig", "vtrag"}
    assert free["vtrag"]["range"] == pytest.approx([0.0, 0.3])     # the binding table
    assert free["phig"]["range"] == pytest.approx([-math.pi, math.pi])
    assert 0.0 <= free["vtrag"]["value"] <= 0.3
    a = res["actions"][0]
    assert a["refinement"]["status"] == "SR_OK" and a["refinement"]["free_values"] == 2
    assert a["refinement"]["outcome"] == "ran_and_chose"
    assert res["refinement_summary"].startswith("refinement ran at 2 of 2 actions")


def test_latency_from_request_to_first_command_is_measured(soccer_refined):
    p = soccer_refined["plan"]
    assert p["requests"] >= 1
    assert 0.0 < p["request_to_plan"] <= p["request_to_first_command"]
    assert p["request_to_first_command"] < 10.0    # a bound, not a benchmark


def test_planned_chain_matches_the_fixed_chain():
    """The same scenario without "plan" runs soccer.chain(): the planned episode must bind
    the same values (robot start, ball, goal) and leave the same parameters free."""
    from conftest import run_cli
    r = run_cli("episode", SCENARIOS / "soccer" / "paper_figure1.json", "--mode", "default",
                "--json")
    fixed = json.loads(r.stdout)
    r = run_cli("episode", SCENARIOS / "plan" / "soccer_dribble.json", "--mode", "default",
                "--json")
    planned = json.loads(r.stdout)
    assert planned["success"] and fixed["success"]
    for f, p in zip(fixed["actions"], planned["actions"]):
        assert f["name"] == p["name"]
        for k in ("xg", "yg", "phig", "vtrag"):
            assert p["params"][k] == pytest.approx(f["params"][k], abs=1e-9), k
    assert [x["name"] for x in planned["free_parameters"]] == \
        [x["name"] for x in fixed["free_parameters"]]


def test_doors_plan_goes_round_the_locked_door():
    from conftest import run_cli
    r = run_cli("episode", SCENARIOS / "plan" / "doors_corridor.json", "--mode", "default",
                "--json")
    assert r.returncode == 0, r.stderr + r.stdout
    res = json.loads(r.stdout)
    assert res["plan"]["steps"] == ["goto", "goto", "goto"]
    assert [a["name"] for a in res["actions"]] == ["goToPose"] * 3
    assert res["success"] and res["robot_goal_error"] <= 0.30


@pytest.mark.parametrize("mode", ["greedy", "refined"])
def test_doors_episode_says_why_refinement_did_not_run(mode):
    """No goToPose model is linked into the runtime: greedy and refined execute the default
    fill, and both outputs say so per action and for the episode."""
    from conftest import run_cli
    why = "no model of goToPose is linked into the runtime"
    r = run_cli("episode", SCENARIOS / "plan" / "doors_corridor.json", "--mode", mode, "--json")
    assert r.returncode == 0, r.stderr + r.stdout
    res = json.loads(r.stdout)
    for a in res["actions"]:
        assert a["refinement"]["status"] == "SR_E_NO_MODEL", a
        assert a["refinement"]["outcome"] == "did_not_run"
        assert a["refinement"]["reason"] == why
    assert res["refinement_summary"] == \
        f"refinement did not run ({mode} mode): SR_E_NO_MODEL at actions 0, 1, 2: {why}"
    r = run_cli("episode", SCENARIOS / "plan" / "doors_corridor.json", "--mode", mode)
    assert r.returncode == 0, r.stderr + r.stdout
    lines = r.stdout.splitlines()
    for i in range(3):
        assert f"  refinement ({mode}, action {i}): did not run: SR_E_NO_MODEL: {why}" in lines
    assert lines[-1] == res["refinement_summary"]


def test_bad_plans_are_refused_and_the_robot_stays_stopped():
    from conftest import run_in_netns
    r = run_in_netns(HERE / "bad_plans.py", timeout=180)
    assert r.returncode == 0, r.stdout + r.stderr
    report = json.loads(r.stdout)
    for case, got in report["cases"].items():
        assert got["status"] == got["expected"], (case, got)
        assert got["moving_commands"] == 0, case       # stopped the whole time
    assert report["good_plan_moves"], report


def test_planned_episode_with_a_negative_goal_x(tmp_path):
    """Issue 13: the session passed `--goal -2.0,...` to the planner node, whose argparse read
    it as an option, so every planned episode with a goal at negative x failed. The shipped
    planned scenario mirrored in x (goal x < 0) must run and dribble to the mirrored goal."""
    from conftest import run_cli
    sc = json.loads((SCENARIOS / "plan" / "soccer_dribble.json").read_text())

    def mirror_phi(phi):
        return math.remainder(math.pi - phi, 2 * math.pi)
    for k in ("robot", "ball", "goal"):
        sc[k]["x"] = -sc[k]["x"]
        if "phi" in sc[k]:
            sc[k]["phi"] = mirror_phi(sc[k]["phi"])
    assert sc["goal"]["x"] < 0
    p = tmp_path / "mirrored.json"
    p.write_text(json.dumps(sc))
    r = run_cli("episode", p, "--mode", "default", "--json")
    assert r.returncode == 0, r.stderr + r.stdout
    res = json.loads(r.stdout)
    assert res["success"] and res["plan"]["steps"] == ["approachBall", "dribbleBall"]
    d = res["actions"][1]["params"]
    assert (d["xg"], d["yg"]) == pytest.approx((sc["goal"]["x"], sc["goal"]["y"]), abs=1e-9)
