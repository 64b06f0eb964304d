"""End to end on the arm: sr_sim_arm and sr_runtime --domain arm over udpm in a private
network namespace run a chain of three reach actions in lock-step. The arm reaches each
way-point, the executed durations are the ticks between hand-overs, and the default fill
(the arm stops at every way-point) takes longer than non-zero way-point velocities."""
import json
import math
from pathlib import Path

import pytest

from seamless.native import status_name

SCRIPT = Path(__file__).with_name("arm_episode.py")
TOL_Q, TOL_V = 0.02, 0.10        # the reach's post-condition (sr/reach.h)
DT = 0.010


@pytest.fixture(scope="module")
def run():
    from conftest import run_in_netns
    r = run_in_netns(SCRIPT, timeout=120)
    assert r.returncode == 0, r.stderr + r.stdout
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("mode", ["default", "moving"])
def test_the_arm_reaches_every_way_point(run, mode):
    ep = run[mode]
    assert status_name(ep["last_status"]) == "SR_OK"
    actions = ep["actions"]
    assert [a["index"] for a in actions] == [0, 1, 2]
    assert all(a["name"] == "reach" and status_name(a["status"]) == "SR_OK" for a in actions)
    for a in actions:
        for j in range(2):
            assert abs(a["q_end"][j] - a["goal"][j]) <= TOL_Q
            assert abs(a["qdot_end"][j] - a["goal_velocity"][j]) <= TOL_V
        # the start is the measured state of the start tick
        assert a["start"] == a["start_state"]
    assert run["alive"] and run["n_malformed"] == 0


@pytest.mark.parametrize("mode", ["default", "moving"])
def test_executed_durations_are_the_ticks_between_hand_overs(run, mode):
    actions = run[mode]["actions"]
    assert actions[0]["start_tick"] == 0
    for prev, nxt in zip(actions, actions[1:]):
        assert nxt["start_tick"] == prev["end_tick"]   # hand-over on the same tick
    for a in actions:
        assert math.isclose(a["executed_duration"], (a["end_tick"] - a["start_tick"]) * DT)
        assert 0.3 < a["executed_duration"] < 2.0
    # lock-step: every tick of the episode was answered, none skipped
    ticks = run[mode]["ticks"]
    assert ticks[:actions[-1]["end_tick"] + 1] == list(range(actions[-1]["end_tick"] + 1))


def test_default_stops_at_the_way_points_and_takes_longer(run):
    default, moving = run["default"]["actions"], run["moving"]["actions"]
    assert all(a["goal_velocity"] == [0.0, 0.0] for a in default)
    assert default[0]["is_free"][6] and default[0]["is_free"][7]   # filled, not bound
    for a in default[:-1]:
        assert math.hypot(*a["qdot_end"]) <= 1.5 * TOL_V
    for a in moving[:-1]:
        assert math.hypot(*a["qdot_end"]) > 0.5                   # passes the way-point
    t_default = sum(a["executed_duration"] for a in default)
    t_moving = sum(a["executed_duration"] for a in moving)
    assert t_moving < 0.9 * t_default, (t_moving, t_default)
