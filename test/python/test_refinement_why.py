"""The episode JSON says, per action, what became of its refinement and why (outcome,
reason, status), and in one line for the episode (refinement_summary): built here from
made-up runtime reports, no LCM socket. The same on real episodes:
test/integration/test_plan_episode.py (doors, SR_E_NO_MODEL) and test_episode_modes.py."""
import pytest

from seamless.domain import scenario
from seamless.native import import_lcm_types, status_text
from seamless.paths import SCENARIOS
from seamless.run import episode
from seamless.run.session import EpisodeTrace

SR_E_NO_MODEL = -18   # sr/status.h; checked against the runtime's name below


def _trace(mode, types, predicted, reports):
    """An episode's trace: one action per type, its event's predicted duration (None: the
    runtime had no model), and per action a refine report (status, n_vars, deadline_hit)
    or None (never arrived)."""
    sr = import_lcm_types()
    t = EpisodeTrace(chain_seq=1, epoch=0)
    t.chain_report = sr.chain_report_t()
    t.chain_report.n_actions = len(types)
    for i, (ty, p, rep) in enumerate(zip(types, predicted, reports)):
        t.chain_report.actions[i].type = ty
        ev = sr.exec_event_t()
        ev.action_index, ev.n_actions, ev.action_type = i, len(types), ty
        ev.name = {1: "goToPose", 2: "approachBall", 3: "dribbleBall"}[ty]
        ev.predicted_duration = -1.0 if p is None else p
        ev.executed_duration, ev.start_tick, ev.end_tick = 1.0, 100 * i, 100 * (i + 1)
        t.events.append(ev)
        if rep is not None:
            r = sr.refine_report_t()
            r.action_index, r.mode = i, 2 if mode == "refined" else 1
            r.status, r.n_vars, r.deadline_hit = rep
            r.evals, r.wall_us, r.cost_start, r.cost = (3000, 400, 9.0, 8.5) if r.n_vars \
                else (0, 0, 0.0, 0.0)
            t.refinements.append(r)
    return t


def _summary(mode, types, predicted, reports):
    sc = scenario.load(SCENARIOS / "soccer" / "paper_figure1.json")
    return episode.summarise(sc, mode, _trace(mode, types, predicted, reports))


def test_the_status_code_is_the_runtimes():
    assert status_text(SR_E_NO_MODEL).startswith("SR_E_NO_MODEL: ")


@pytest.mark.parametrize("mode", ["greedy", "refined"])
def test_no_model_names_the_action_and_says_refinement_did_not_run(mode):
    res = _summary(mode, [1, 1], [None, None], [(SR_E_NO_MODEL, 0, False)] * 2)
    for a in res["actions"]:
        r = a["refinement"]
        assert (r["status"], r["outcome"]) == ("SR_E_NO_MODEL", "did_not_run")
        assert r["reason"] == "no model of goToPose is linked into the runtime"
        assert episode.refinement_words(r) == \
            "did not run: SR_E_NO_MODEL: no model of goToPose is linked into the runtime"
    assert res["refinement_summary"] == (
        f"refinement did not run ({mode} mode): SR_E_NO_MODEL at actions 0, 1: "
        "no model of goToPose is linked into the runtime")


def test_refined_no_model_names_only_the_covered_actions_without_one():
    """Refined covers the rest of the chain: the ball actions have models (their events
    carry predictions), the goToPose after them has none."""
    res = _summary("refined", [2, 3, 1], [3.0, 5.0, None], [(SR_E_NO_MODEL, 0, False)] * 3)
    assert {a["refinement"]["reason"] for a in res["actions"]} == \
        {"no model of goToPose is linked into the runtime"}


def test_no_model_without_a_known_culprit_takes_the_runtimes_words():
    res = _summary("greedy", [2, 3], [3.0, 5.0], [(SR_E_NO_MODEL, 0, False)] * 2)
    assert res["actions"][0]["refinement"]["reason"] == \
        status_text(SR_E_NO_MODEL).partition(": ")[2]


def test_ran_and_chose_ran_nothing_free_and_the_deadline_are_told_apart():
    res = _summary("refined", [2, 3], [3.0, 5.0], [(0, 2, True), (0, 0, False)])
    a, d = (x["refinement"] for x in res["actions"])
    assert a["outcome"] == "ran_and_chose"
    assert a["reason"] == "2 free values; the deadline, not the evaluation budget, ended it"
    assert episode.refinement_words(a) == (
        "ran and chose: 2 free values; the deadline, not the evaluation budget, ended it "
        "(predicted 9.00 s at the start, 8.50 s as chosen, 3000 evaluations)")
    assert d["outcome"] == "ran_nothing_free"
    assert episode.refinement_words(d).startswith("ran, nothing free: ")
    assert res["refinement_summary"] == \
        "refinement ran at 2 of 2 actions (refined mode): ran and chose at action 0; " \
        "ran, nothing free at action 1"


def test_a_report_that_never_arrived_is_said_so():
    res = _summary("greedy", [2, 3], [3.0, 5.0], [(0, 2, False), None])
    d = res["actions"][1]["refinement"]
    assert (d["status"], d["outcome"]) == (None, "no_report")
    assert "never arrived" in d["reason"]
    assert res["refinement_summary"].startswith(
        "refinement ran at 1 of 2 actions (greedy mode): ran and chose at action 0; "
        "no report at action 1: the runtime's refinement report (SR_REFINE)")
    none = _summary("refined", [2, 3], [3.0, 5.0], [None, None])
    assert none["refinement_summary"].startswith("refinement did not run (refined mode): "
                                                 "no report at actions 0, 1: ")


def test_other_errors_take_the_runtimes_words_and_default_mode_has_no_summary():
    sr_e_capacity = -4
    res = _summary("refined", [2, 3], [3.0, 5.0], [(sr_e_capacity, 0, False), (0, 0, False)])
    r = res["actions"][0]["refinement"]
    assert r["reason"] == status_text(sr_e_capacity).partition(": ")[2]
    assert res["refinement_summary"] == (
        "refinement ran at 1 of 2 actions (refined mode): did not run at action 0: "
        f"SR_E_CAPACITY: {r['reason']}; ran, nothing free at action 1")
    default = _summary("default", [2, 3], [3.0, 5.0], [None, None])
    assert default["refinement_summary"] is None
    assert {a["refinement"]["outcome"] for a in default["actions"]} == {"not_in_mode"}
