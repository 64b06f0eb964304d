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
    assert (a["refinement"]["outcome"], d["refinement"]["outcome"]) == \
        ("ran_and_chose", "ran_nothing_free")
    assert res["refinement_summary"] == (f"refinement ran at 2 of 2 actions ({mode} mode): "
                                         "ran and chose at action 0; ran, nothing free at "
                                         "action 1")
    assert res["refinement_wall_time"] is not None and res["refinement_wall_time"] >= 0.0
    assert res["refinement_evaluations"] >= a["refinement"]["evaluations"]


def test_refined_text_says_refinement_ran():
    from conftest import run_cli
    r = run_cli("episode", SCENARIO, "--mode", "refined")
    assert r.returncode == 0, r.stderr + r.stdout
    lines = r.stdout.splitlines()
    assert lines[1].startswith("  refinement (refined, action 0): ran and chose: 2 free "
                               "values (predicted "), lines
    assert lines[3].startswith("  refinement (refined, action 1): ran, nothing free: "), lines
    assert lines[-1] == ("refinement ran at 2 of 2 actions (refined mode): ran and chose at "
                         "action 0; ran, nothing free at action 1")


def test_greedy_optimises_the_approach_alone(episodes):
    a = episodes["greedy"]["actions"][0]
    # Greedy's cost is the approach's own predicted duration.
    assert a["refinement"]["predicted_chosen"] == pytest.approx(a["predicted_duration"])


def _approach_start(res):
    """approachBall's measured start (dribbler point x, y, heading, speed), as executed."""
    p = res["actions"][0]["params"]
    return [p["x"], p["y"], p["phi"], p["vtra"]]


def test_refined_predicts_a_shorter_chain_than_default_and_greedy(episodes):
    """What docs/refinement.md ("Where the runtime refines") claims: refined chooses the free
    values that minimise the predicted duration of the whole chain from the measured start;
    greedy chooses them for the approach's own prediction. So, from the same measured start
    and with the same models, greedy's choice predicts a chain at least as long as refined's:
    asserted with no slack.

    Both episodes start from the same reset in lock-step, so the measured start is the same
    (asserted). Greedy's choice is scored for the whole chain here with the runtime's own
    models (predict.py, the same C); the JSON's `predicted_total_duration` of greedy is not
    that number: its dribble term is predicted from the state measured when the dribble
    starts, after an approach executed with the models' error (why the old test needed 50 ms
    of slack). The executed totals are not compared either: they differ from the predictions
    by the models' error, in either direction."""
    from seamless.domain import scenario, soccer
    from seamless.learn import predict
    from seamless.run import episode
    ref, gre = episodes["refined"], episodes["greedy"]
    start = _approach_start(ref)
    assert _approach_start(gre) == start
    sc = scenario.load(SCENARIO)
    models = predict.Models()

    def chain_prediction(res):
        free = episode.free_values(res)
        pa, pd = soccer.chain_params(start, (sc.ball.x, sc.ball.y),
                                     (sc.goal.x, sc.goal.y, sc.goal.phi), free["phig"],
                                     free["vtrag"])
        return models.duration("approachBall", pa) + models.duration("dribbleBall", pd)

    chosen = ref["actions"][0]["refinement"]["predicted_chosen"]
    assert chain_prediction(ref) == pytest.approx(chosen, abs=1e-9)  # the runtime's own cost
    assert chosen <= chain_prediction(gre)
    assert chosen < episodes["default"]["predicted_total_duration"]


def test_default_mode_reports_no_refinement(episodes):
    res = episodes["default"]
    assert res["refinement_wall_time"] is None and res["refinement_summary"] is None
    assert all(a["refinement"]["free_values"] == 0 for a in res["actions"])
    assert all(a["refinement"]["outcome"] == "not_in_mode" for a in res["actions"])
    assert all(a["predicted_duration"] > 0 for a in res["actions"])
