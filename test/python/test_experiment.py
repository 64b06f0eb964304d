"""`seamless experiment`: the statistics on synthetic numbers, the scenario generator, the
chain's binding of free parameters, and a tiny experiment through the CLI (which runs it in
a private network namespace of its own)."""
import json
import math

import numpy as np
import pytest
from scipy import stats

from seamless.domain import scenario, soccer
from seamless.learn import predict
from seamless.study import experiment

EPISODES = 3


# ---- statistics, no simulation -----------------------------------------------------------
def test_paired_stats_on_synthetic_numbers():
    g = [10.0, 12.0, 8.0, 11.0, 9.0]
    r = [9.0, 11.4, 8.0, 10.0, 9.3]
    s = experiment.paired_stats(g, r)
    assert s["n"] == 5
    assert s["mean_base"] == pytest.approx(10.0)
    assert s["mean_new"] == pytest.approx(9.54)
    per = [(a - b) / a for a, b in zip(g, r)]         # 0.1, 0.05, 0, 1/11, -1/30
    assert s["mean_improvement"] == pytest.approx(sum(per) / 5)
    assert s["improvement_of_means"] == pytest.approx(1 - 9.54 / 10.0)
    d = np.subtract(g, r)
    t = d.mean() / (d.std(ddof=1) / math.sqrt(5))    # the dependent t statistic by hand
    assert s["t_statistic"] == pytest.approx(t)
    assert s["p_ttest"] == pytest.approx(2 * stats.t.sf(abs(t), df=4))
    assert s["p_ttest_one_sided"] == pytest.approx(stats.t.sf(t, df=4))
    assert s["p_wilcoxon"] == pytest.approx(stats.wilcoxon(g, r).pvalue)
    assert (s["n_better"], s["n_worse"], s["n_equal"]) == (3, 1, 1)


def test_paired_stats_degenerate_cases():
    same = experiment.paired_stats([5.0, 6.0, 7.0], [5.0, 6.0, 7.0])
    assert same["mean_improvement"] == 0.0
    assert same["p_ttest"] is None and same["p_wilcoxon"] is None
    empty = experiment.paired_stats([], [])
    assert empty["n"] == 0 and empty["mean_base"] is None
    with pytest.raises(ValueError):
        experiment.paired_stats([1.0, 2.0], [1.0])


def test_oracle_share():
    s = experiment.oracle_share(greedy=[10.0, 10.0, 8.0], refined=[9.0, 10.0, 8.0],
                                oracle=[8.0, 9.5, 8.0])
    assert s["per_episode"] == [pytest.approx(0.5), pytest.approx(0.0), None]
    assert s["aggregate"] == pytest.approx(1.0 / 2.5)
    assert s["mean_of_ratios"] == pytest.approx(0.25)


# ---- scenarios and chains, no simulation --------------------------------------------------
def test_scenarios_are_seeded_valid_and_in_the_trained_domain(tmp_path):
    loaded = experiment.write_scenarios(7, 25, "perturbed", tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"{i:03d}.json" for i in range(25)]
    for i, sc in enumerate(loaded):
        assert sc == scenario.load(tmp_path / f"{i:03d}.json")
        assert sc.to_json() == experiment.draw(7, i, "perturbed").to_json()   # replayable
        assert sc.profile == experiment.PROFILES["perturbed"]
        for p in (sc.robot, sc.ball, sc.goal):
            assert abs(p.x) <= experiment.AREA[0] and abs(p.y) <= experiment.AREA[1]
        d = soccer.dribbler_point(sc.robot.x, sc.robot.y, sc.robot.phi)
        assert 1.0 <= math.dist(d, (sc.ball.x, sc.ball.y)) <= 6.0
        assert math.dist((sc.robot.x, sc.robot.y), (sc.ball.x, sc.ball.y)) >= 1.0
        assert math.dist((sc.robot.x, sc.robot.y), (sc.goal.x, sc.goal.y)) >= 1.0
        assert 1.5 <= math.dist((sc.ball.x, sc.ball.y), (sc.goal.x, sc.goal.y)) <= 6.0
    # The same worlds for every profile, other worlds for another seed.
    clean = experiment.draw(7, 3, "clean")
    assert (clean.robot, clean.ball, clean.goal) == (loaded[3].robot, loaded[3].ball,
                                                     loaded[3].goal)
    assert experiment.draw(8, 3, "clean").robot != clean.robot


def test_chain_binds_free_parameters():
    sc = experiment.draw(1, 0)
    free = soccer.chain(sc, 0, 0)
    assert [bool(free.actions[0].is_free[i]) for i in (6, 7)] == [True, True]
    c = soccer.chain(sc, 0, 0, bind={13: 1.25, 14: 0.1})
    for a, (ip, iv) in ((c.actions[0], (6, 7)), (c.actions[1], (2, 3))):
        assert not a.is_free[ip] and not a.is_free[iv]
        assert (a.value[ip], a.lo[ip], a.hi[ip]) == (1.25, 1.25, 1.25)
        assert (a.value[iv], a.lo[iv], a.hi[iv]) == (0.1, 0.1, 0.1)
    assert c.actions[1].value[6] == free.actions[1].value[6]     # the goal heading stays
    with pytest.raises(ValueError):
        soccer.chain(sc, 0, 0, bind={21: 0.0})                  # not a free parameter
    with pytest.raises(ValueError):
        soccer.chain(sc, 0, 0, bind={14: 0.5})                  # outside [0, 0.3]


# ---- a tiny experiment through the CLI ------------------------------------------------------
@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    from conftest import run_cli
    out = tmp_path_factory.mktemp("experiment")
    r = run_cli("experiment", "--domain", "soccer", "--episodes", EPISODES, "--seed", 3,
                "--oracle", 1, "--oracle-angles", 4, "--oracle-speeds", "0.3",
                "--oracle-rounds", 1, "--jobs", 2, "--refine-evals", 1500,
                "--refine-deadline-us", 20000, "--json", "--out", out, timeout=120)
    assert r.returncode == 0, r.stderr[-3000:] + r.stdout[-2000:]
    return json.loads(r.stdout), out


def test_refine_options_reach_every_runtime(tiny):
    res, _ = tiny
    assert res["runtime_refine_options"] == {"refine-evals": 1500, "refine-deadline-us": 20000}
    checked = 0
    for e in res["episodes_detail"]:
        for m in ("greedy", "refined"):
            first = e[m]["actions"][0]
            assert first["refinement_evaluations"] == 1500 or first["refinement_deadline_hit"]
            checked += 1
    assert checked == 2 * EPISODES


def test_refine_options_refused_before_anything_runs():
    from conftest import run_cli
    for bad in (("--refine-evals", 0), ("--refine-deadline-us", -5)):
        r = run_cli("experiment", "--episodes", 1, *bad, timeout=30)
        assert r.returncode == 2 and f"argument {bad[0]}: " in r.stderr
        assert "expected an integer in [1, 9223372036854775807]" in r.stderr


def test_json_structure(tiny):
    res, out = tiny
    assert res["episodes"] == EPISODES and res["profile"] == "clean"
    assert json.loads((out / "result.json").read_text()) == res
    table = res["table_ii"]
    ok = [e for e in res["episodes_detail"] if e["all_succeeded"]]
    assert ok, "no episode in which every mode succeeded: the row checks below check nothing"
    assert table["n"] == len(ok) == EPISODES - res["failures"]["count"]
    for key in ("greedy_vs_refined", "default_vs_refined", "default_vs_greedy"):
        for field in ("n", "mean_base", "mean_new", "mean_improvement",
                      "improvement_of_means", "p_ttest", "p_wilcoxon"):
            assert field in table[key]
    assert table["row"].startswith("Soccer (Simu.)")
    assert len(res["episodes_detail"]) == EPISODES
    for e in res["episodes_detail"]:
        for m in experiment.MODES:
            rec = e[m]
            assert isinstance(rec["success"], bool)
            assert rec["total_executed_duration"] > 0
            assert set(rec["free"]) == {"phig", "vtrag"}
    # The row is computed from the per-episode records.
    g = [e["greedy"]["total_executed_duration"] for e in ok]
    s = [e["refined"]["total_executed_duration"] for e in ok]
    assert table["greedy_vs_refined"]["mean_base"] == pytest.approx(np.mean(g))
    assert table["greedy_vs_refined"]["mean_new"] == pytest.approx(np.mean(s))
    assert res["wall_time"]["total_s"] > 0


def test_oracle_runs_bounded_and_beats_nobody_it_saw(tiny):
    """The oracle ran on exactly one episode (--oracle 1; the tiny experiment's episodes all
    succeed, test_json_structure checks that), and every mode's choice is among its
    candidates, found by its (phig, vtrag) rather than by a source label a grid point or
    another mode's identical choice may have taken: so the three checks below always run."""
    res, _ = tiny
    o = res["oracle"]
    assert o["k"] == 1 and len(o["episodes"]) == 1
    checked = 0
    for e in o["episodes"]:
        # 4 grid angles at one speed + the three modes' choices + one compass round (<= 4)
        assert e["evaluations"] <= 4 + 3 + 4
        assert e["usable"]
        # The modes' own choices are candidates: the oracle is never worse than them,
        # and binding a mode's choice reproduces its execution (lock-step, seeded).
        assert e["oracle"] <= min(e["greedy"], e["refined"], e["default"]) + 1e-9
        detail = res["episodes_detail"][e["index"]]
        for m in experiment.MODES:
            free = detail[m]["free"]
            match = [c for c in e["candidates"]
                     if c["phig"] == pytest.approx(free["phig"], abs=1e-9)
                     and c["vtrag"] == pytest.approx(free["vtrag"], abs=1e-9)]
            assert len(match) == 1, (m, free, e["candidates"])
            assert match[0]["success"]
            assert match[0]["total_executed_duration"] == pytest.approx(e[m])
            checked += 1
    assert checked == len(experiment.MODES)


def test_scenario_files_written_and_valid(tiny):
    res, out = tiny
    files = sorted((out / "scenarios").glob("*.json"))
    assert [f.name for f in files] == [f"{i:03d}.json" for i in range(EPISODES)]
    for i, f in enumerate(files):
        sc = scenario.load(f)
        assert sc.to_json() == res["episodes_detail"][i]["scenario"]


def test_figures_written(tiny):
    res, out = tiny
    fig = res["figures"]
    for name in ("figure1.png", "figure3.png"):
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    assert fig["replay_matches"] and all(fig["replay_matches"].values())


def test_predictions_are_the_runtimes(tiny):
    """predict.py through ctypes gives what the runtime predicted in the episode."""
    res, _ = tiny
    m = predict.Models()
    assert m.n_models >= 2
    e = res["episodes_detail"][0]
    rec = e["refined"]
    sc = e["scenario"]
    pa, _ = soccer.chain_params(rec["approach_start"], (sc["ball"]["x"],
                                        sc["ball"]["y"]),
                                        (sc["goal"]["x"], sc["goal"]["y"], sc["goal"]["phi"]),
                                        rec["free"]["phig"], rec["free"]["vtrag"])
    assert m.duration("approachBall", pa) == rec["actions"][0]["predicted_duration"]
