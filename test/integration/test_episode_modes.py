"""End to end: `seamless episode --mode greedy|refined` over udpm in a private namespace.
The runtime refines the free parameters with the shipped models before the approach, the
JSON says which were free, what was chosen and how long the refinement took."""
import json
import math

import pytest

from seamless.paths import SCENARIOS

SCENARIO = SCENARIOS / "soccer" / "paper_figure1.json"
RANGES = {"phig": (-math.pi, math.pi), "vtrag": (0.0, 0.3)}


@pytest.fixture(scope="module")
def episodes():
    from conftest import run_cli
    out = {}
    for mode in ("default", "greedy", "refined"):
        r = run_cli("episode", SCENARIO, "--mode", mode, "--json")
        assert r.returncode == 0, r.stderr + r.stdout
        out[mode] = json.loads(r.stdout)
    return out


@pytest.mark.parametrize("mode", ["greedy", "refined"])
def test_free_parameters_chosen_in_range(episodes, mode):
    res = episodes[mode]
    assert res["success"] and res["mode"] == mode
    free = {f["name"]: f for f in res["free_parameters"]}
    assert set(free) == {"phig", "vtrag"}
    for name, (lo, hi) in RANGES.items():
        assert free[name]["id"] == {"phig": 13, "vtrag": 14}[name]
        assert free[name]["action"] == "approachBall"
        assert free[name]["range"] == pytest.approx([lo, hi])
        assert lo <= free[name]["value"] <= hi
    a, d = res["actions"]
    # Refined before the approach: two free values; the dribble starts from the measured
    # state, nothing left to choose.
    assert a["refinement"]["status"] == "SR_OK" and a["refinement"]["free_values"] == 2
    assert a["refinement"]["evaluations"] > 1
    assert a["refinement"]["predicted_chosen"] <= a["refinement"]["predicted_at_start"]
    assert d["refinement"]["free_values"] == 0
    assert res["refinement_wall_time"] is not None and res["refinement_wall_time"] >= 0.0
    assert res["refinement_evaluations"] >= a["refinement"]["evaluations"]


def test_greedy_optimises_the_approach_alone(episodes):
    a = episodes["greedy"]["actions"][0]
    # Greedy's cost is the approach's own predicted duration.
    assert a["refinement"]["predicted_chosen"] == pytest.approx(a["predicted_duration"])


def test_refined_predicts_a_shorter_chain_than_default_and_greedy(episodes):
    ref = episodes["refined"]["actions"][0]["refinement"]["predicted_chosen"]
    default = episodes["default"]["predicted_total_duration"]
    assert ref < default
    # Greedy's choice, scored for the whole chain, is what refined started from or worse:
    # refined optimised the sum, greedy only its first term.
    greedy = episodes["greedy"]["predicted_total_duration"]
    assert ref <= greedy + 0.05  # the dribble's prediction starts from the measured state


def test_default_mode_reports_no_refinement(episodes):
    res = episodes["default"]
    assert res["refinement_wall_time"] is None
    assert all(a["refinement"]["free_values"] == 0 for a in res["actions"])
    assert all(a["predicted_duration"] > 0 for a in res["actions"])
