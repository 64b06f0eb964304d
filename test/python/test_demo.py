"""The demo's table says when refinement did not run, per robot and mode, and why."""
from seamless.study import demo


def _result(robot, mode, outcome, why):
    return {"scenario": "s", "robot": robot, "mode": mode, "refinement_summary": why,
            "actions": [{"refinement": {"outcome": outcome}}]}


def test_only_the_modes_whose_refinement_did_not_run_are_named():
    results = [_result("roller", "refined", "ran_and_chose", "refinement ran at 1 of 1"),
               _result("guide", "refined", "did_not_run", "SR_E_NO_MODEL at action 0"),
               _result("guide", "default", "not_in_mode", None)]
    assert demo.not_refined(results) == ["guide, refined (e.g. s): SR_E_NO_MODEL at action 0"]
