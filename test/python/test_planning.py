"""Abstract planning: every shipped PDDL problem is planned by the real Fast Downward, the plan is
valid under pddl.py's semantics, its causal links equal the hand-checked ones, and bad input
(syntax errors, unsolvable problems, unknown actions) is reported as such."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from seamless.plan import causal, pddl, planner
from seamless.plan.pddl import PddlError, PlanError

ROOT = Path(__file__).resolve().parents[2]
DOMAINS = ROOT / "offline" / "domains"

# Hand-checked plans and causal links, "producer (condition) consumer"; 0 is the initial
# state, n+1 the goal. Each consumer's preconditions appear in the domain file's order.
EXPECTED = {
    ("soccer", "dribble"): (
        ["(approachBall startpose ballpos)", "(dribbleBall ballpos goalpose)"],
        ["0 (at startpose) 1", "0 (ball-at ballpos) 1", "0 (not (at ballpos)) 1",
         # the paper's link: approachBall achieves (at ballpos) for dribbleBall
         "1 (at ballpos) 2", "0 (ball-at ballpos) 2", "0 (not (ball-at goalpose)) 2",
         "2 (ball-at goalpose) 3", "2 (at goalpose) 3"]),
    ("kitchen", "one_cup"): (
        ["(goToPose start place1)", "(grip cup1 table1 place1)",
         "(goToPose place1 place2)", "(put cup1 table2 place2)"],
        ["0 (at start) 1", "0 (not (at place1)) 1",
         "1 (at place1) 2", "0 (reaches place1 table1) 2", "0 (on cup1 table1) 2",
         "0 (not (gripper-full)) 2",
         "1 (at place1) 3", "0 (not (at place2)) 3",
         "3 (at place2) 4", "0 (reaches place2 table2) 4", "2 (holding cup1) 4",
         "4 (on cup1 table2) 5"]),
    ("kitchen", "two_cups"): (
        ["(goToPose start place1)", "(grip cup1 table1 place1)",
         "(goToPose place1 place2)", "(put cup1 table2 place2)",
         "(goToPose place2 place1)", "(grip cup2 table1 place1)",
         "(goToPose place1 place2)", "(put cup2 table2 place2)"],
        ["0 (at start) 1", "0 (not (at place1)) 1",
         "1 (at place1) 2", "0 (reaches place1 table1) 2", "0 (on cup1 table1) 2",
         "0 (not (gripper-full)) 2",
         "1 (at place1) 3", "0 (not (at place2)) 3",
         "3 (at place2) 4", "0 (reaches place2 table2) 4", "2 (holding cup1) 4",
         # step 3 left place1, so the way back needs (not (at place1)) from step 3
         "3 (at place2) 5", "3 (not (at place1)) 5",
         # put (step 4) emptied the gripper for the second grip
         "5 (at place1) 6", "0 (reaches place1 table1) 6", "0 (on cup2 table1) 6",
         "4 (not (gripper-full)) 6",
         "5 (at place1) 7", "5 (not (at place2)) 7",
         "7 (at place2) 8", "0 (reaches place2 table2) 8", "6 (holding cup2) 8",
         "4 (on cup1 table2) 9", "8 (on cup2 table2) 9"]),
    ("doors", "door1_door2"): (
        ["(goto door1 door2)"],
        ["0 (at door1) 1", "0 (connected door1 door2) 1", "0 (not (locked door2)) 1",
         "1 (at door2) 2"]),
    ("doors", "corridor"): (
        ["(goto door1 door2)", "(goto door2 door4)", "(goto door4 door5)"],
        ["0 (at door1) 1", "0 (connected door1 door2) 1", "0 (not (locked door2)) 1",
         "1 (at door2) 2", "0 (connected door2 door4) 2", "0 (not (locked door4)) 2",
         "2 (at door4) 3", "0 (connected door4 door5) 3", "0 (not (locked door5)) 3",
         "3 (at door5) 4"]),
}

# Threats that forced an ordering, "k: link" (hand-checked): the robot is in one place, so
# every domain here ends up totally ordered.
EXPECTED_THREATS = {
    ("soccer", "dribble"): ["2: 0 (ball-at ballpos) 1"],
    ("kitchen", "one_cup"): ["3: 1 (at place1) 2"],
    ("doors", "door1_door2"): [],
    ("doors", "corridor"): [],
}


def files(domain, problem):
    return DOMAINS / domain / "domain.pddl", DOMAINS / domain / f"{problem}.pddl"


def link_str(lk):
    return f"{lk.producer} {lk.condition} {lk.consumer}"


@pytest.fixture(scope="module")
def plans():
    """Each shipped problem planned twice by Fast Downward (for the determinism check)."""
    out = {}
    for dom, prob in planner.shipped_problems():
        key = (dom.parent.name, prob.stem)
        out[key] = (planner.plan(dom, prob), planner.plan(dom, prob))
    return out


def test_every_shipped_problem_has_expected_links():
    assert sorted(EXPECTED) == sorted((d.parent.name, p.stem)
                                      for d, p in planner.shipped_problems())


@pytest.mark.parametrize("key", sorted(EXPECTED), ids=lambda k: "/".join(k))
def test_plan_valid_links_and_order(plans, key):
    steps, again = plans[key]
    assert steps == again, "Fast Downward gave different plans in two runs"
    want_steps, want_links = EXPECTED[key]
    assert [str(s) for s in steps] == want_steps
    problem = pddl.load_problem(files(*key)[1], pddl.load_domain(files(*key)[0]))
    final = pddl.check_plan(problem, steps)
    assert pddl.goal_holds(problem, final)
    cp = causal.causal_plan(problem, steps)
    assert [link_str(lk) for lk in cp.links] == want_links
    if key in EXPECTED_THREATS:
        assert sorted(f"{k}: {link_str(lk)}" for k, lk in cp.threats) == \
            sorted(EXPECTED_THREATS[key])
    # one robot: every step is ordered after the one before it
    n = len(steps)
    assert cp.orderings == tuple((k, k + 1) for k in range(n + 1))
    # the links and threats are protected by the partial order
    for lk in cp.links:
        assert cp.before(lk.producer, lk.consumer)
    for k, lk in cp.threats:
        assert cp.before(k, lk.producer) or cp.before(lk.consumer, k)


def test_plan_step_names_keep_domain_spelling(plans):
    steps, _ = plans[("soccer", "dribble")]
    assert steps[0] == pddl.Step("approachBall", ("startpose", "ballpos"))


INDEPENDENT = """
(define (domain paint)
  (:requirements :strips :typing :negative-preconditions)
  (:types wall)
  (:predicates (painted ?w - wall) (dry ?w - wall) (wet-paint))
  (:action paint :parameters (?w - wall)
    :precondition (and (not (painted ?w)) (not (wet-paint)))
    :effect (and (painted ?w)))
  (:action smear :parameters (?w - wall)
    :precondition (painted ?w)
    :effect (and (wet-paint) (not (dry ?w)))))
"""
INDEPENDENT_PROBLEM = """
(define (problem two-walls) (:domain paint)
  (:objects a b - wall)
  (:init)
  (:goal (and (painted a) (painted b))))
"""


def test_independent_steps_stay_unordered(tmp_path):
    """The partial order only keeps the orderings the links need."""
    (tmp_path / "d.pddl").write_text(INDEPENDENT)
    (tmp_path / "p.pddl").write_text(INDEPENDENT_PROBLEM)
    steps = planner.plan(tmp_path / "d.pddl", tmp_path / "p.pddl")
    assert sorted(str(s) for s in steps) == ["(paint a)", "(paint b)"]
    cp = causal.from_files(tmp_path / "d.pddl", tmp_path / "p.pddl", steps)
    assert cp.orderings == ((0, 1), (0, 2), (1, 3), (2, 3))
    assert not cp.before(1, 2) and not cp.before(2, 1)
    # a smear between the paints would threaten the second paint's (not (wet-paint))
    cp = causal.from_files(tmp_path / "d.pddl", tmp_path / "p.pddl",
                           [("paint", ("a",)), ("paint", ("b",)), ("smear", ("a",))])
    assert [f"{k}: {link_str(lk)}" for k, lk in cp.threats] == \
        ["3: 0 (not (wet-paint)) 1", "3: 0 (not (wet-paint)) 2"]
    assert cp.orderings == ((0, 1), (0, 2), (1, 3), (2, 3), (3, 4))


# ---------------------------------------------------------------- bad input

def test_syntax_error_names_file_line_and_expectation(tmp_path):
    text = (DOMAINS / "kitchen" / "domain.pddl").read_text()
    line = next(n for n, s in enumerate(text.splitlines(), 1) if ":action grip" in s) + 2
    bad = tmp_path / "domain.pddl"
    bad.write_text(text.replace(":precondition (and (at ?p) (reaches",
                                ":precondtion (and (at ?p) (reaches"))
    with pytest.raises(PddlError) as e:
        planner.plan(bad, DOMAINS / "kitchen" / "one_cup.pddl")
    assert e.value.path == str(bad) and e.value.line == line
    assert str(e.value).startswith(f"{bad}:{line}: expected :parameters, :precondition or "
                                   ":effect, found ':precondtion'")


@pytest.mark.parametrize("text, line, expected", [
    ("(define (domain d)\n  (:requirements :strips)\n  (:predicates (p)))\n  )\n", 4,
     "expected end of file"),
    ("(define (domain d)\n  (:predicates (p))\n  (:action a :parameters ()\n", 3,
     "expected ')' to close the '(' opened at line 3"),
    ("(define (domain d)\n (:requirements :strips)\n (:predicates (p))\n"
     " (:action a :precondition (not (p)) :effect (p)))\n", 4,
     "expected :negative-preconditions"),
    ("(define (domain d)\n (:requirements :strips)\n (:predicates (p ?x))\n"
     " (:action a :parameters (?x)\n   :precondition (q ?x) :effect (p ?x)))\n", 5,
     "expected a declared predicate, found 'q'"),
    ("(define (domain d)\n (:requirements :strips)\n (:predicates (p ?x))\n"
     " (:action a :parameters (?x)\n   :effect (p ?y)))\n", 5,
     "expected a parameter of 'a', found '?y'"),
    ("(define (domain d)\n (:requirements :strips :fluents)\n)\n", 2,
     "expected one of :strips, :typing, :negative-preconditions, found ':fluents'"),
])
def test_domain_errors(tmp_path, text, line, expected):
    f = tmp_path / "bad.pddl"
    f.write_text(text)
    with pytest.raises(PddlError) as e:
        pddl.load_domain(f)
    assert e.value.line == line, str(e.value)
    assert str(e.value).startswith(f"{f}:{line}: {expected}"), str(e.value)


def test_problem_error_names_problem_file(tmp_path):
    dom, prob = files("doors", "corridor")
    bad = tmp_path / "p.pddl"
    bad.write_text(prob.read_text().replace("(locked door3)", "(locked door9)"))
    with pytest.raises(PddlError) as e:
        planner.plan(dom, bad)
    assert str(e.value).startswith(f"{bad}:")
    assert "expected a declared object, found 'door9'" in str(e.value)


def test_unsolvable_problem(tmp_path):
    dom, prob = files("doors", "corridor")
    bad = tmp_path / "walled_in.pddl"
    bad.write_text(prob.read_text().replace("(locked door3)", "(locked door3) (locked door5)"))
    with pytest.raises(planner.UnsolvableError, match="unsolvable"):
        planner.plan(dom, bad)


def test_timeout_is_bounded_and_kills_the_planner():
    dom, prob = files("kitchen", "two_cups")
    with pytest.raises(planner.PlannerTimeout):
        planner.plan(dom, prob, timeout=0.01)


def test_planner_output_stays_out_of_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    planner.plan(*files("doors", "door1_door2"))
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("steps, message", [
    ([("fly", ("door1", "door2"))], "unknown action 'fly'"),
    ([("goto", ("door1",))], "goto takes 2 argument(s), got 1"),
    ([("goto", ("door1", "door7"))], "unknown object 'door7'"),
    ([("goto", ("door1", "door3"))], "step 1 (goto door1 door3): precondition "
                                     "(not (locked door3)) does not hold"),
    ([("goto", ("door1", "door2"))], "the plan ends without the goal: (at door5)"),
])
def test_bad_plans_are_rejected(steps, message):
    with pytest.raises(PlanError) as e:
        causal.from_files(*files("doors", "corridor"), steps)
    assert message in str(e.value)


def test_wrong_type_in_plan():
    with pytest.raises(PlanError, match=r"grip: \?c needs a cup, got 'table1'"):
        causal.from_files(*files("kitchen", "one_cup"),
                          [("grip", ("table1", "table1", "place1"))])


def test_planner_is_a_separate_process():
    """Fast Downward is GPL: nothing of it is imported into our process."""
    code = ("import sys; from seamless.plan import planner; "
            "planner.plan(*sys.argv[1:]); "
            "bad = [m for m in sys.modules if 'downward' in m]; "
            "assert not bad, bad")
    r = subprocess.run([sys.executable, "-c", code, *map(str, files("doors", "door1_door2"))],
                       capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, PYTHONPATH=str(ROOT / "offline")))
    assert r.returncode == 0, r.stderr
