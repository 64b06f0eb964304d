"""Bad inputs from issue 13 (item 6): each refused with a clear error naming the file and
field (or the option), exit 2, and no traceback."""
import subprocess

import pytest

from conftest import PYTHON, ROOT
from seamless.domain.scenario import PlanTask
from seamless.plan import node as plan_node
from seamless.run.session import plan_node_args

SOCCER = ROOT / "offline" / "domains" / "soccer"


def _no_traceback(r):
    assert "Traceback" not in r.stderr, r.stderr


# ---------------------------------------------------------------- 1. the planner node's --goal

@pytest.mark.parametrize("goal", [(-2.0, 1.5, -3.0), (-0.0, -6.0, 0.5), (3.0, 0.0, 0.0)])
def test_session_passes_a_negative_goal_the_node_can_parse(goal):
    """The session's arguments for the node, parsed by the node's own parser: a goal with a
    negative x is one `--goal=` word, not an option."""
    args = plan_node_args(PlanTask("soccer", "dribble"), goal, 2, "udpm://239.255.76.67:7667")
    a = plan_node.parser().parse_args(args)
    assert a.goal == goal
    assert a.problem.endswith("dribble.pddl") and a.mode == 2


def _node(*args):
    return subprocess.run([str(PYTHON), "-m", "seamless.plan.node", str(SOCCER / "domain.pddl"),
                           str(SOCCER / "dribble.pddl"), *args, "--max-time", "0"],
                          capture_output=True, text=True, timeout=60, cwd=ROOT)


@pytest.mark.parametrize("goal", ["1,2", "1,2,3,4", "a,b,c", "1,nan,0", ""])
def test_node_goal_needs_three_numbers(goal):
    r = _node(f"--goal={goal}")
    assert r.returncode == 2, r.stderr
    _no_traceback(r)
    assert "--goal" in r.stderr and "three finite numbers" in r.stderr


# ---------------------------------------------------------------- 2. unreadable files

DEEP = "[" * 100_000 + "]" * 100_000


def _soccer_copy(tmp_path, bindings_json=True):
    d = tmp_path / "soccer"
    d.mkdir()
    for name in ("domain.pddl", "dribble.pddl", "dribble.world.json") + \
            (("bindings.json",) if bindings_json else ()):
        (d / name).write_bytes((SOCCER / name).read_bytes())
    return d


def test_plan_non_utf8_pddl(cli, tmp_path):
    d = _soccer_copy(tmp_path)
    p = d / "dribble.pddl"
    p.write_bytes(b"; caf\xe9\n" + p.read_bytes())
    r = cli("plan", d / "domain.pddl", p)
    assert r.returncode == 2, r.stderr
    _no_traceback(r)
    assert f"{p}:1: expected UTF-8 text, found the byte 0xe9" in r.stderr


def test_plan_domain_without_bindings_json(cli, tmp_path):
    d = _soccer_copy(tmp_path, bindings_json=False)
    r = cli("plan", d / "domain.pddl", d / "dribble.pddl")
    assert r.returncode == 2, r.stderr
    _no_traceback(r)
    assert f"{d / 'bindings.json'}: cannot read the binding table" in r.stderr


def _bindings_cli(monkeypatch, tmp_path, capsys):
    from seamless import cli as seamless_cli
    from seamless.plan import bindings
    monkeypatch.setattr(bindings, "DOMAINS", tmp_path)
    code = seamless_cli.main(["bindings", "--check"])
    return code, capsys.readouterr().err


def test_bindings_domain_without_bindings_json(monkeypatch, tmp_path, capsys):
    d = _soccer_copy(tmp_path, bindings_json=False)
    code, err = _bindings_cli(monkeypatch, tmp_path, capsys)
    assert code == 2
    assert f"{d / 'bindings.json'}: missing" in err


def test_bindings_domain_pddl_that_does_not_parse(monkeypatch, tmp_path, capsys):
    d = _soccer_copy(tmp_path)
    (d / "domain.pddl").write_text("(define (domain soccer)\n  (:requirements :strips)\n")
    code, err = _bindings_cli(monkeypatch, tmp_path, capsys)
    assert code == 2
    assert f"{d / 'domain.pddl'}:" in err and "expected ')'" in err


def test_bindings_non_utf8_and_deep_json(tmp_path):
    from seamless.plan import bindings
    d = _soccer_copy(tmp_path)
    for text, message in ((b"{\"format\": \"caf\xe9\"}", "not UTF-8 text"),
                          (DEEP.encode(), "not JSON this loader can read: nested too deeply")):
        (d / "bindings.json").write_bytes(text)
        with pytest.raises(bindings.BindingError, match=f"soccer/bindings.json: {message}"):
            bindings.load_file(d / "bindings.json", d / "domain.pddl")


@pytest.mark.parametrize("content, message", [
    (bytes(range(256)), "not JSON: not UTF-8 text"),
    (b"\x7fELF\x02\x01\x01\x00" + bytes(200), "not JSON"),
    (DEEP.encode(), "not JSON this loader can read: nested too deeply"),
])
def test_episode_unreadable_scenario(cli, tmp_path, content, message):
    p = tmp_path / "bad.json"
    p.write_bytes(content)
    r = cli("episode", p)
    assert r.returncode == 2, r.stderr
    _no_traceback(r)
    assert f"seamless: {p}: {message}" in r.stderr


def test_plan_deep_world_file(cli, tmp_path):
    w = tmp_path / "w.json"
    w.write_text(DEEP)
    r = cli("plan", SOCCER / "domain.pddl", SOCCER / "dribble.pddl", "--world", w)
    assert r.returncode == 2, r.stderr
    _no_traceback(r)
    assert f"{w}: not JSON this loader can read: nested too deeply" in r.stderr


# ---------------------------------------------------------------- 3. the user's file in messages

DOMAINS = ROOT / "offline" / "domains"


def test_plan_unsolvable_names_the_users_problem(cli, tmp_path):
    prob = DOMAINS / "doors" / "corridor.pddl"
    bad = tmp_path / "walled_in.pddl"
    bad.write_text(prob.read_text().replace("(locked door3)", "(locked door3) (locked door5)"))
    r = cli("plan", DOMAINS / "doors" / "domain.pddl", bad,
            "--world", DOMAINS / "doors" / "corridor.world.json")
    assert r.returncode == 3, r.stderr
    assert f"seamless: {bad} (as anchored): unsolvable" in r.stderr
    assert "seamless-anchored" not in r.stderr


def test_plan_timeout_names_the_users_problem(cli):
    prob = DOMAINS / "kitchen" / "two_cups.pddl"
    r = cli("plan", DOMAINS / "kitchen" / "domain.pddl", prob, "--timeout", "0.01")
    assert r.returncode == 2, r.stderr
    assert f"gave no plan for {prob} (as anchored) within 0.01 s" in r.stderr
    assert "seamless-anchored" not in r.stderr


# ---------------------------------------------------------------- 4. option ranges

BIG = "99999999999999999999"   # beyond int64, which sr_runtime's parse_count reads


@pytest.mark.parametrize("args, option, expected", [
    (("plan", "D", "P", "--timeout", "0"), "--timeout", "seconds > 0"),
    (("plan", "D", "P", "--timeout", "-1"), "--timeout", "seconds > 0"),
    (("plan", "D", "P", "--timeout", "nan"), "--timeout", "seconds > 0"),
    (("plan", "D", "P", "--timeout", "inf"), "--timeout", "seconds > 0"),
    (("experiment", "--refine-evals", BIG), "--refine-evals",
     "out of range: expected an integer in [1, 9223372036854775807]"),
    (("experiment", "--refine-evals", "0"), "--refine-evals", "in [1, 9223372036854775807]"),
    (("experiment", "--refine-deadline-us", BIG), "--refine-deadline-us",
     "in [1, 9223372036854775807]"),
    (("experiment", "--refine-deadline-us", "-5"), "--refine-deadline-us",
     "in [1, 9223372036854775807]"),
    (("experiment", "--jobs", "0"), "--jobs", "an integer >= 1"),
    (("experiment", "--jobs", "-2"), "--jobs", "an integer >= 1"),
    (("babble", "--action", "approachBall", "--out", "x.lcmlog", "-n", "-1"), "-n",
     "an integer >= 1"),
    (("babble", "--action", "approachBall", "--out", "x.lcmlog", "-n", "0"), "-n",
     "an integer >= 1"),
    (("babble", "--action", "approachBall", "--out", "x.lcmlog", "-n", "5", "--jobs", "0"),
     "--jobs", "an integer >= 1"),
    (("babble-all", "--jobs", "0"), "--jobs", "an integer >= 1"),
    (("babble-all", "--jobs", "-1"), "--jobs", "an integer >= 1"),
])
def test_option_out_of_range(cli, args, option, expected):
    r = cli(*args, timeout=60)
    assert r.returncode == 2, r.stderr
    _no_traceback(r)
    assert f"argument {option}" in r.stderr and expected in r.stderr, r.stderr


def test_babble_all_unknown_action(cli):
    r = cli("babble-all", "--action", "kickBall", timeout=60)
    assert r.returncode == 2, r.stderr
    assert "--action: 'kickBall' is not one of approachBall, dribbleBall, reach" in r.stderr


# ---------------------------------------------------------------- 6. anchoring overrides

def test_plan_reports_the_at_anchoring_overrides(cli, tmp_path):
    import json
    d = DOMAINS / "doors"
    prob = tmp_path / "corridor.pddl"
    prob.write_text((d / "corridor.pddl").read_text().replace("(at door1)", "(at door3)"))
    r = cli("plan", d / "domain.pddl", prob, "--world", d / "corridor.world.json", "--json")
    assert r.returncode == 0, r.stderr
    assert (f"seamless: warning: {prob}: the problem's (at door3) replaced by (at door1) "
            "(from the belief state)") in r.stderr
    out = json.loads(r.stdout)
    assert out["anchoring_overrides"] == [
        {"predicate": "at", "problem": ["(at door3)"], "anchored": ["(at door1)"]}]
    r = cli("plan", d / "domain.pddl", prob, "--world", d / "corridor.world.json")
    assert r.returncode == 0 and "replaced by (at door1)" in r.stderr


def test_plan_no_override_no_warning(cli):
    import json
    d = DOMAINS / "doors"
    r = cli("plan", d / "domain.pddl", d / "corridor.pddl", "--json")
    assert r.returncode == 0 and "warning" not in r.stderr
    assert json.loads(r.stdout)["anchoring_overrides"] == []


# ---------------------------------------------------------------- 8. the planner module's codes

def _planner(*args):
    return subprocess.run([str(PYTHON), "-m", "seamless.plan.planner", *map(str, args)],
                          capture_output=True, text=True, timeout=60, cwd=ROOT)


def test_planner_module_exit_codes_are_seamless_plans(tmp_path):
    d = DOMAINS / "doors"
    assert _planner(d / "domain.pddl", d / "corridor.pddl").returncode == 0
    bad = tmp_path / "walled_in.pddl"
    bad.write_text((d / "corridor.pddl").read_text()
                   .replace("(locked door3)", "(locked door3) (locked door5)"))
    r = _planner(d / "domain.pddl", bad)
    assert r.returncode == 3 and "unsolvable" in r.stderr, r.stderr
    broken = tmp_path / "broken.pddl"
    broken.write_text("(define (problem p)\n")
    r = _planner(d / "domain.pddl", broken)
    assert r.returncode == 2 and f"{broken}:" in r.stderr, r.stderr
    r = _planner(DOMAINS / "kitchen" / "domain.pddl", DOMAINS / "kitchen" / "two_cups.pddl",
                 "--timeout", "0.01")
    assert r.returncode == 2 and "within 0.01 s" in r.stderr, r.stderr
    for usage in ((), ("--timeout", "0", d / "domain.pddl", d / "corridor.pddl"),
                  ("--timeout", "nan", d / "domain.pddl", d / "corridor.pddl"),
                  ("--bench", "--runs", "0")):
        r = _planner(*usage)
        assert r.returncode == 2 and "usage:" in r.stderr, (usage, r.stderr)
        _no_traceback(r)


def test_a_reader_that_goes_away_gets_no_traceback():
    """`seamless episode ... | head`: the pipe closes before the JSON is written."""
    import subprocess
    from conftest import SEAMLESS, ROOT
    p = subprocess.Popen([str(SEAMLESS), "episode", str(ROOT / "scenarios" / "soccer" /
                                                        "straight_run.json"), "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 1
    assert "Traceback" not in err and "BrokenPipeError" not in err, err
