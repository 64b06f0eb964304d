"""The manipulation row of Table II end to end: every letter of the font drawn by
sr_runtime --domain arm on sr_sim_arm over udpm (private namespace), with zero way-point
velocities (the paper's baseline), greedy and refined, using the shipped reach model."""
import json

import pytest


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    from conftest import run_cli
    out = tmp_path_factory.mktemp("arm")
    r = run_cli("experiment", "--domain", "arm", "--out", out, "--json", timeout=600)
    assert r.returncode == 0, r.stderr + r.stdout
    res = json.loads(r.stdout)
    res["figure"] = out / "figure6.png"
    return res


def test_every_letter_is_drawn_in_every_mode(result):
    assert result["n_letters"] == 26 and result["n_succeeded"] == 26
    assert result["failed"] == {"default": [], "greedy": [], "refined": []}
    assert result["figure"].stat().st_size > 10000


def test_refinement_is_faster_and_stops_less_than_zero_velocities(result):
    st = result["refined_vs_default"]
    assert st["n"] == 26 and st["n_worse"] == 0
    assert st["mean_improvement"] > 0.0 and st["p_ttest"] < 0.01
    sm = result["smoothness"]
    assert sm["default"]["stops"] == sm["default"]["interior_way_points"]
    assert sm["refined"]["stops"] < sm["default"]["stops"]
