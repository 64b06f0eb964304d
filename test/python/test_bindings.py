"""Binding tables, anchoring and the planner node's plan (no LCM: the message is encoded and
decoded in memory). The runtime's side of the same tables is tested in test/unit/test_plan.c,
and the whole path over LCM in test/integration/test_plan_episode.py."""
import json
import math
import shutil
import subprocess
import sys

import pytest

from seamless.domain import soccer
from seamless.domain.scenario import Pose, Scenario
from seamless.native import import_lcm_types
from seamless.plan import anchoring, bindings, node as plan_node, planner
from seamless_codegen import bindings as codegen

DOMAINS = planner.DOMAINS


def _world(domain, problem):
    return anchoring.load_world(anchoring.world_path(DOMAINS / domain / f"{problem}.pddl"))


def _plan(domain, problem, belief=None, symbols=None):
    b, s = _world(domain, problem)
    base = DOMAINS / domain
    return plan_node.make_plan(base / "domain.pddl", base / f"{problem}.pddl",
                               belief or b, symbols or s)


# ---------------------------------------------------------------- the tables

def test_shipped_tables_load_with_distinct_ids():
    tables = bindings.shipped()
    assert sorted(t.name for t in tables) == ["doors", "kitchen", "soccer"]
    assert len({t.id for t in tables}) == 3


def test_generated_c_is_committed_and_reproducible():
    first = codegen.c_files(bindings.shipped())
    second = codegen.c_files(bindings.shipped())
    assert first == second
    names, stale = bindings.generate(check=True)
    assert stale == [], f"run seamless bindings: {stale}"
    for text in first.values():
        assert "GENERATED FILE, DO NOT EDIT" in text and "sha256" in text
        assert "/work" not in text and "/home" not in text


def test_generated_c_has_exact_floats_and_sorted_operators():
    c = codegen.c_files(bindings.shipped())["sr_bindings_soccer.c"]
    assert "0x1.3333333333333p-2" in c            # 0.3 exactly
    assert c.index("approachBall") < c.index("dribbleBall")


def _copy_domain(tmp_path, domain):
    d = tmp_path / domain
    shutil.copytree(DOMAINS / domain, d)
    return d


@pytest.mark.parametrize("edit, message", [
    (lambda j: j["operators"]["approachBall"].update(controller="kick"),
     "operators.approachBall.controller: 'kick' is not a controller"),
    (lambda j: j["operators"].pop("dribbleBall"),
     "operators: dribbleBall of the domain has no binding"),
    (lambda j: j["links"][0].update(precondition="(at ?to)"),
     "links[0].precondition: '(at ?to)' is not a precondition of dribbleBall"),
    (lambda j: j["links"][0]["ranges"].update(vtrag={"range": [0.5, 0.3]}),
     "links[0].ranges.vtrag.range: empty range"),
    (lambda j: j["links"][0]["ranges"].update(speed={"range": [0, 1]}),
     "links[0].ranges.speed: unknown parameter"),
    (lambda j: j["links"][0]["ranges"].update(vtra={"range": [0, 1]}),
     "links[0].ranges.vtra: a link constrains the producer's end state"),
    (lambda j: j["operators"]["approachBall"]["params"].update(xg="measured"),
     "params.xg: only start parameters are measured"),
    (lambda j: j["operators"]["approachBall"]["params"].update(phig={"free": [0, "tau"]}),
     "params.phig.free[1]: expected a finite number"),
    (lambda j: j["operators"]["approachBall"]["params"]["xg"].update(arg="?ball"),
     "params.xg.arg: '?ball' is not a parameter of approachBall"),
    (lambda j: j.update(domain="football"), "domain: 'football' but"),
    # issue 13: unknown fields everywhere, and a rule both free and const
    (lambda j: j.update(operator={}), "soccer/bindings.json: operator: unknown field"),
    (lambda j: j["operators"]["approachBall"].update(controler="goToPose"),
     "operators.approachBall.controler: unknown field"),
    (lambda j: j["links"][0].update(range={}), "links[0].range: unknown field"),
    (lambda j: j["links"][0]["ranges"]["vtrag"].update(lo=0.1),
     "links[0].ranges.vtrag.lo: unknown field"),
    (lambda j: j["operators"]["approachBall"]["params"].update(
        phig={"free": [0, 1], "const": 0.5}),
     "operators.approachBall.params.phig: both \"free\" and \"const\""),
    (lambda j: j.update(links={}), "links: expected a list"),
    (lambda j: j["links"][0].update(ranges=[]), "links[0].ranges: expected an object"),
])
def test_bad_table_names_the_field(tmp_path, edit, message):
    d = _copy_domain(tmp_path, "soccer")
    spec = json.loads((d / "bindings.json").read_text())
    edit(spec)
    (d / "bindings.json").write_text(json.dumps(spec))
    with pytest.raises(bindings.BindingError) as e:
        bindings.load_file(d / "bindings.json", d / "domain.pddl")
    assert message in str(e.value)
    assert str(e.value).startswith("soccer/bindings.json")


def test_table_that_is_not_json_names_the_line(tmp_path):
    d = _copy_domain(tmp_path, "soccer")
    (d / "bindings.json").write_text('{\n "format": "seamless-bindings/1",\n oops\n}')
    with pytest.raises(bindings.BindingError, match=r"soccer/bindings.json:3:"):
        bindings.load_file(d / "bindings.json", d / "domain.pddl")


# ---------------------------------------------------------------- instantiation

def _by_name(chain):
    return [{bindings.PARAMS[i]: p for i, p in enumerate(params)} for _, params in chain]


def test_soccer_plan_instantiates_the_papers_chain():
    """The chain of the plan is soccer.chain()'s: same values, same free ranges, and the
    same sharing (dribbleBall starts where approachBall ends)."""
    belief, symbols = _world("soccer", "dribble")
    res = _plan("soccer", "dribble")
    assert [str(s) for s in res.steps] == ["(approachBall startpose ballpos)",
                                          "(dribbleBall ballpos goalpose)"]
    g = symbols["goalpose"]
    sc = Scenario("t", "soccer", 0, Pose(belief.x, belief.y, belief.phi, belief.v),
                  Pose(belief.ball_x, belief.ball_y), Pose(g[0], g[1], g[2]))
    ref = soccer.chain(sc, seq=1, epoch=1)
    got = bindings.chain_message(res.chain, 1, 1, 0)
    assert got.n_actions == ref.n_actions == 2
    for a, b in zip(got.actions[:2], ref.actions[:2]):
        assert a.type == b.type
        for i in range(8):
            assert bool(a.is_free[i]) == bool(b.is_free[i]), bindings.PARAMS[i]
            if a.is_free[i]:
                # the chain's range is the intersection over every use of the id
                continue
            assert a.value[i] == pytest.approx(b.value[i], abs=1e-12), bindings.PARAMS[i]
    approach, dribble = _by_name(res.chain)
    assert approach["phig"] is dribble["phi"] and approach["vtrag"] is dribble["vtra"]
    assert (approach["vtrag"].lo, approach["vtrag"].hi) == (0.0, 0.3)
    assert (approach["phig"].lo, approach["phig"].hi) == (-math.pi, math.pi)
    assert dribble["vtrag"].value == 0.0 and not dribble["vtrag"].free


def test_kitchen_links_carry_relative_ranges_resolved():
    """grip's (at ?p) bounds the goToPose before it to +-0.2 m around the place ?p; the
    message carries it resolved to field coordinates. The chain is not executable here:
    grip has no controller in this runtime."""
    res = _plan("kitchen", "one_cup")
    assert res.chain is None and res.chain_error.status == "SR_E_NO_CONTROLLER"
    assert res.chain_error.step == 2
    t = res.table
    grip = next(lk for lk in res.msg_links if t.links[lk[2]].precondition == "(at ?p)")
    place1 = res.anchored.symbols["place1"]
    ranges = {bindings.PARAMS[k]: (lo, hi) for k, lo, hi in grip[3]}
    assert ranges["xg"] == pytest.approx((place1[0] - 0.2, place1[0] + 0.2))
    assert ranges["vtrag"] == (0.0, 0.0)


def test_message_range_on_a_parameter_the_rule_does_not_name_is_rejected():
    res = _plan("doors", "corridor")
    t = res.table
    syms = [(t.kinds.index(res.problem.objects[n]), res.anchored.symbols[n])
            for n in res.symbol_names]
    links = [(p, c, r, ((4, -10.0, 10.0),) if p == 1 else rs)
             for p, c, r, rs in res.msg_links]          # xg: not in the (at ?from) rule
    with pytest.raises(bindings.InstantiationError) as e:
        bindings.instantiate(t, syms, res.msg_steps, links, (-3.0, 2.0, 0.0, 0.0))
    assert e.value.status == "SR_E_PLAN_LINK"


def test_doors_corridor_shares_and_rests_at_the_end():
    res = _plan("doors", "corridor")
    assert [str(s) for s in res.steps] == ["(goto door1 door2)", "(goto door2 door4)",
                                          "(goto door4 door5)"]
    steps = _by_name(res.chain)
    for a, b in zip(steps, steps[1:]):
        assert a["xg"] is b["x"] and a["vtrag"] is b["vtra"]
        assert (a["vtrag"].lo, a["vtrag"].hi) == (0.0, 1.0)   # through a door
    assert not steps[-1]["vtrag"].free and steps[-1]["vtrag"].value == 0.0
    door5 = res.anchored.symbols["door5"]
    assert steps[-1]["phig"].lo == pytest.approx(door5[2] - 1.0)


def test_the_papers_goto_listing():
    """(goto door1 door2) -> goToPose(x=2.68, y=2.12, ..., xg=4.17, yg=3.40, ...)."""
    res = _plan("doors", "door1_door2")
    (go,) = _by_name(res.chain)
    assert (go["x"].value, go["y"].value) == (2.68, 2.12)
    assert (go["xg"].value, go["yg"].value) == (4.17, 3.40)


def test_message_round_trip_instantiates_the_same_chain():
    sr = import_lcm_types()
    belief, _ = _world("doors", "corridor")
    res = _plan("doors", "corridor")
    m = sr.plan_t.decode(plan_node.plan_message(res, 17, 3, 2).encode())
    assert (m.seq, m.epoch, m.mode, m.domain, m.abi) == (17, 3, 2, 2, bindings.PLAN_ABI)
    _, chain = bindings.instantiate_message(m, (belief.x, belief.y, belief.phi, belief.v))
    assert [[(p.id, p.free, p.value, p.lo, p.hi) for p in ps] for _, ps in chain] == \
        [[(p.id, p.free, p.value, p.lo, p.hi) for p in ps] for _, ps in res.chain]


def test_empty_range_in_a_message_is_rejected():
    res = _plan("soccer", "dribble")
    bad = [(p, c, r, ((7, 0.5, 0.6),)) for p, c, r, _ in res.msg_links]
    t = res.table
    syms = [(t.kinds.index(res.problem.objects[n]), res.anchored.symbols[n])
            for n in res.symbol_names]
    with pytest.raises(bindings.InstantiationError) as e:
        bindings.instantiate(t, syms, res.msg_steps, bad, (0, 0, 0, 0))
    assert e.value.status == "SR_E_RANGE_EMPTY" and e.value.step == 1


# ---------------------------------------------------------------- anchoring

def test_held_ball_anchors_at_the_ball_and_plans_only_the_dribble():
    belief, symbols = _world("soccer", "dribble")
    held = anchoring.Belief(belief.x, belief.y, belief.phi, 0.2, belief.x + 0.34,
                            belief.y, True)
    res = _plan("soccer", "dribble", belief=held, symbols=symbols)
    assert [s.name for s in res.steps] == ["dribbleBall"]
    (dribble,) = _by_name(res.chain)
    assert dribble["vtra"].value == 0.2 and not dribble["vtra"].free   # measured


def test_robot_at_no_door_is_an_anchoring_error():
    _, symbols = _world("doors", "door1_door2")
    lost = anchoring.Belief(0.0, -4.0, 0.0, 0.0)
    with pytest.raises(anchoring.AnchoringError, match="is at no door: the nearest, door1"):
        _plan("doors", "door1_door2", belief=lost, symbols=symbols)


def test_not_finite_belief_is_an_anchoring_error():
    _, symbols = _world("soccer", "dribble")
    with pytest.raises(anchoring.AnchoringError, match="x is not finite"):
        _plan("soccer", "dribble", belief=anchoring.Belief(math.nan, 0, 0, 0),
              symbols=symbols)


def test_world_file_errors_name_the_field(tmp_path):
    w = tmp_path / "p.world.json"
    w.write_text(json.dumps({"format": "seamless-world/1", "robot": {"x": 0, "y": "a"}}))
    with pytest.raises(anchoring.AnchoringError, match=r"robot.y: expected a finite number"):
        anchoring.load_world(w)
    w.write_text(json.dumps({"format": "seamless-world/1", "robot": {"x": 0, "y": 0,
                                                                      "phi": 0}, "map": 1}))
    with pytest.raises(anchoring.AnchoringError, match="map: unknown field"):
        anchoring.load_world(w)


# ---------------------------------------------------------------- the CLI

def _seamless(*args):
    return subprocess.run([sys.executable, "-m", "seamless", *args], capture_output=True,
                          text=True, timeout=60)


@pytest.mark.parametrize("domain, problem", [("soccer", "dribble"), ("doors", "corridor"),
                                             ("kitchen", "two_cups")])
def test_plan_cli_prints_plan_links_and_chain(domain, problem):
    base = DOMAINS / domain
    r = _seamless("plan", str(base / "domain.pddl"), str(base / f"{problem}.pddl"), "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["plan"] and out["causal_links"]
    assert all("consumer_precondition" in lk for lk in out["causal_links"])
    if domain == "kitchen":
        assert out["executable_chain_error"]["status"] == "SR_E_NO_CONTROLLER"
    else:
        assert len(out["executable_chain"]) == len(out["plan"])
        assert out["free_parameters"]


def test_plan_cli_unsolvable_and_syntax_errors(tmp_path):
    base = DOMAINS / "doors"
    p = tmp_path / "walled.pddl"
    p.write_text((base / "corridor.pddl").read_text().replace(
        "(connected door4 door5) (connected door5 door4)", "").replace(
        "(locked door3)", "(locked door3) (locked door5)"))
    shutil.copy(base / "corridor.world.json", tmp_path / "walled.world.json")
    r = _seamless("plan", str(base / "domain.pddl"), str(p))
    assert r.returncode == 3 and "unsolvable" in r.stderr
    p.write_text("(define (problem x)\n  (:domain doors)\n  (:objects door1 - door\n")
    r = _seamless("plan", str(base / "domain.pddl"), str(p))
    assert r.returncode == 2 and "walled.pddl:" in r.stderr


def test_bindings_cli_check():
    r = _seamless("bindings", "--check")
    assert r.returncode == 0 and "check-bindings: ok" in r.stdout


def test_ranges_on_the_initial_state_and_double_sharing_are_rejected():
    res = _plan("doors", "corridor")
    t = res.table
    syms = [(t.kinds.index(res.problem.objects[n]), res.anchored.symbols[n])
            for n in res.symbol_names]
    measured = (-3.0, 2.0, 0.0, 0.0)
    from_init = [(p, c, r, ((7, 0.0, 1.0),) if p == 0 else rs) for p, c, r, rs in res.msg_links]
    with pytest.raises(bindings.InstantiationError) as e:
        bindings.instantiate(t, syms, res.msg_steps, from_init, measured)
    assert e.value.status == "SR_E_PLAN_LINK"
    twice = list(res.msg_links) + [res.msg_links[1]]
    with pytest.raises(bindings.InstantiationError, match="shared by link 1 already"):
        bindings.instantiate(t, syms, res.msg_steps, twice, measured)
