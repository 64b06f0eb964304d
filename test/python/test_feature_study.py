"""seamless.study.feature_study: the oracle grid read from an experiment's JSON and the share
arithmetic (the training is `seamless train`'s; the planned transform is tested in
test_features.py)."""
import json

import pytest

from seamless.study import feature_study


def _result(tmp_path, oracle_episodes):
    scen = {"ball": {"x": 1.0, "y": 0.0}, "goal": {"x": 3.0, "y": 1.0, "phi": 0.5}}
    detail = [{"index": 0, "scenario": scen,
               "greedy": {"total_executed_duration": 10.0},
               "refined": {"total_executed_duration": 9.5,
                           "approach_start": [0.0, 0.0, 0.0, 0.0]}}]
    path = tmp_path / "result.json"
    path.write_text(json.dumps({"seed": 5, "episodes_detail": detail,
                                "oracle": {"episodes": oracle_episodes}}))
    return path


def test_oracle_grid_keeps_the_top_speed_grid_and_names_a_missing_oracle(tmp_path):
    cands = [{"phig": p, "vtrag": v, "source": s, "success": ok, "total_executed_duration": t}
             for p, v, s, ok, t in ((0.0, 0.3, "grid", True, 9.8), (1.0, 0.3, "grid", True, 9.2),
                                    (1.0, 0.15, "grid", True, 9.0), (1.1, 0.3, "local", True, 9.1),
                                    (2.0, 0.3, "grid", False, 0.0))]
    path = _result(tmp_path, [{"index": 0, "candidates": cands,
                               "best": {"total_executed_duration": 9.0}}])
    seed, grids = feature_study.oracle_grids(path)
    assert seed == 5 and len(grids) == 1
    g = grids[0]
    assert g["executed"].tolist() == [9.8, 9.2]          # top speed, grid, succeeded
    assert g["approach"][1].tolist() == [0, 0, 0, 0, 1.0, 0.0, 1.0, 0.3]
    assert g["dribble"][1].tolist() == [1.0, 0.0, 1.0, 0.3, 3.0, 1.0, 0.5, 0.0]
    assert (g["greedy"], g["refined"], g["oracle"]) == (10.0, 9.5, 9.0)
    with pytest.raises(ValueError, match="no oracle episodes"):
        feature_study.oracle_grids(_result(tmp_path, []))


def test_share():
    assert feature_study._share([10, 10], [9.5, 10], [9, 9]) == pytest.approx(0.25)
    assert feature_study._share([10], [10], [10]) is None
