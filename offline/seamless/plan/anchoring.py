"""Anchoring: the belief state becomes PDDL objects and initial facts, and back.

The planner only sees symbols (docs/planning.md, "Anchoring"). Before planning, the robot's
belief state (what SR_STATE says: robot pose and speed, the ball, whether it is held) and
the task's world (the coordinates of the symbols the state does not carry: the goal pose,
the doors of a map, the places before the tables) become the objects and the initial facts
of the problem; the problem file contributes its static facts (which doors are connected,
which place reaches which table) and the goal. After planning, each symbol carries its
coordinates to the runtime in the plan message, so a step (goto door1 door2) becomes
goToPose(x=2.68, y=2.12, ..., xg=4.17, yg=3.40, ...).

A world file (offline/domains/<domain>/<problem>.world.json) gives the symbols'
coordinates, and a belief state for planning without a robot (`seamless plan`):

    {"format": "seamless-world/1",
     "robot": {"x": 2.68, "y": 2.12, "phi": 0.7, "v": 0.0},
     "ball": {"x": 0.0, "y": 0.0, "held": false},           (soccer only)
     "symbols": {"door1": {"x": 2.68, "y": 2.12, "phi": 0.7}, ...}}
"""
import json
import math
from dataclasses import dataclass
from pathlib import Path

from seamless.plan import pddl

FORMAT = "seamless-world/1"
# A robot within this distance of a door or place is "at" it (the doors' and places'
# anchoring); farther than that it is at no symbol, and anchoring says so.
AT_TOLERANCE = 0.5   # [m]


class AnchoringError(ValueError):
    """The belief state or the world cannot be mapped to the problem's symbols."""


@dataclass(frozen=True)
class Belief:
    """What the runtime's SR_STATE says (state_t), in the field frame."""
    x: float
    y: float
    phi: float
    v: float
    ball_x: float = 0.0
    ball_y: float = 0.0
    ball_held: bool = False

    @classmethod
    def from_state(cls, s):
        return cls(s.robot_x, s.robot_y, s.robot_phi, s.robot_v, s.ball_x, s.ball_y,
                   bool(s.ball_held))

    @classmethod
    def from_scenario(cls, sc):
        return cls(sc.robot.x, sc.robot.y, sc.robot.phi, sc.robot.v, sc.ball.x, sc.ball.y)


@dataclass(frozen=True)
class Anchored:
    problem: pddl.Problem     # objects, init from the belief, goal from the task
    text: str                 # the same as PDDL, for the planner
    symbols: dict             # name -> (x, y, phi, v)
    overrides: tuple = ()     # Override: the problem file's facts the belief replaced


@dataclass(frozen=True)
class Override:
    """The problem file's initial facts of a predicate the belief state decides, where the
    belief says otherwise: the file's are dropped, the belief's planned from."""
    predicate: str
    problem: tuple            # the file's facts, as PDDL text, sorted
    anchored: tuple           # the belief's

    def __str__(self):
        return (f"the problem's {' '.join(self.problem)} replaced by "
                f"{' '.join(self.anchored) or 'nothing'} (from the belief state)")


def _pose(obj, where, need_heading=True):
    if not isinstance(obj, dict):
        raise AnchoringError(f"{where}: expected an object")
    out = []
    for k in ("x", "y", "phi", "v"):
        v = obj.get(k, 0.0 if k == "v" or (k == "phi" and not need_heading) else None)
        if v is None:
            raise AnchoringError(f"{where}.{k}: missing")
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise AnchoringError(f"{where}.{k}: expected a finite number, got {v!r}")
        out.append(float(v))
    return tuple(out)


def load_world(path):
    """(Belief, {symbol: (x, y, phi, v)}) of a world file; errors name the field."""
    path = Path(path)
    try:
        w = json.loads(path.read_bytes().decode("utf-8"))
    except OSError as e:
        raise AnchoringError(f"{path}: cannot read: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise AnchoringError(f"{path}: not UTF-8 text (byte {e.start})") from None
    except json.JSONDecodeError as e:
        raise AnchoringError(f"{path}: not JSON: {e}") from None
    except RecursionError:
        raise AnchoringError(f"{path}: not JSON this loader can read: nested too deeply") \
            from None
    src = path.name
    if not isinstance(w, dict) or w.get("format") != FORMAT:
        raise AnchoringError(f"{src}: format: expected {FORMAT!r}")
    unknown = sorted(set(w) - {"format", "robot", "ball", "symbols", "about"})
    if unknown:
        raise AnchoringError(f"{src}: {unknown[0]}: unknown field")
    if "robot" not in w:
        raise AnchoringError(f"{src}: robot: missing")
    x, y, phi, v = _pose(w["robot"], f"{src}: robot")
    ball = w.get("ball", {"x": 0.0, "y": 0.0})
    bx, by, _, _ = _pose(ball, f"{src}: ball", need_heading=False)
    held = ball.get("held", False)
    if not isinstance(held, bool):
        raise AnchoringError(f"{src}: ball.held: expected true or false")
    symbols = {}
    for name, p in sorted(w.get("symbols", {}).items()):
        symbols[name.lower()] = _pose(p, f"{src}: symbols.{name}", need_heading=False)
    return Belief(x, y, phi, v, bx, by, held), symbols


def world_path(problem_path):
    p = Path(problem_path)
    return p.with_name(p.stem + ".world.json")


def task_world(problem_path, goal=None, world=None):
    """(Belief, symbols) of a problem's world file (`world`, default PROBLEM.world.json),
    with the task's goal pose (x, y, phi), when given, as the symbol `goalpose`: a scenario
    names the goal, the world file the rest."""
    belief, symbols = load_world(world or world_path(problem_path))
    if goal is not None:
        symbols["goalpose"] = (float(goal[0]), float(goal[1]), float(goal[2]), 0.0)
    return belief, symbols


# ---------------------------------------------------------------- per domain

def _nearest(belief, names, coords):
    best = min(names, key=lambda n: math.hypot(coords[n][0] - belief.x,
                                               coords[n][1] - belief.y))
    d = math.hypot(coords[best][0] - belief.x, coords[best][1] - belief.y)
    return best, d


def _soccer(problem, belief, symbols):
    """The robot's pose is `startpose`, the ball's `ballpos`; the goal pose is the task's.
    A held ball means the robot is at the ball: the plan starts with the dribble."""
    need = {"startpose", "ballpos", "goalpose"}
    missing = sorted(need - set(problem.objects))
    if missing:
        raise AnchoringError(f"{problem.path}: the soccer anchoring needs the object "
                             f"{missing[0]}")
    if "goalpose" not in symbols:
        raise AnchoringError("the soccer task names no goal pose (symbols.goalpose)")
    coords = dict(symbols)
    coords["startpose"] = (belief.x, belief.y, belief.phi, belief.v)
    coords["ballpos"] = (belief.ball_x, belief.ball_y, 0.0, 0.0)
    at = "ballpos" if belief.ball_held else "startpose"
    dynamic = {pddl.Atom("at", (at,)), pddl.Atom("ball-at", ("ballpos",))}
    return {"at", "ball-at"}, dynamic, coords


def _by_position(problem, belief, symbols, kind):
    """The robot is at the symbol of `kind` it stands within AT_TOLERANCE of."""
    names = sorted(n for n, t in problem.objects.items() if t == kind)
    missing = [n for n in names if n not in symbols]
    if missing:
        raise AnchoringError(f"the world gives no coordinates for {kind} {missing[0]}")
    coords = dict(symbols)
    best, d = _nearest(belief, names, coords)
    if d > AT_TOLERANCE:
        raise AnchoringError(f"the robot at ({belief.x:.2f}, {belief.y:.2f}) is at no "
                             f"{kind}: the nearest, {best}, is {d:.2f} m away (at most "
                             f"{AT_TOLERANCE} m)")
    return {"at"}, {pddl.Atom("at", (best,))}, coords


def _doors(problem, belief, symbols):
    return _by_position(problem, belief, symbols, "door")


def _kitchen(problem, belief, symbols):
    """As the doors, with places; `start` (if the problem has it) is wherever the robot
    stands when it is at no other place. Cups and tables keep the problem's facts: the
    belief state (state_t) has no perception of them yet."""
    symbols = dict(symbols)
    if "start" in problem.objects:
        symbols["start"] = (belief.x, belief.y, belief.phi, belief.v)
    names = sorted(n for n, t in problem.objects.items() if t == "place")
    others = [n for n in names if n != "start"]
    if others:
        best, d = _nearest(belief, others, symbols)
        if d <= AT_TOLERANCE or "start" not in problem.objects:
            return _by_position(problem, belief, symbols, "place")
    for n, t in problem.objects.items():
        if n not in symbols:
            symbols[n] = (0.0, 0.0, 0.0, 0.0)   # tables and cups: not used by a controller
    return {"at"}, {pddl.Atom("at", ("start",))}, symbols


ANCHORS = {"soccer": _soccer, "doors": _doors, "kitchen": _kitchen}


def anchor(problem, belief, symbols):
    """The Anchored problem: `problem`'s objects, its static facts, its goal; the facts of
    the predicates the belief state decides replaced by the belief's."""
    fn = ANCHORS.get(problem.domain.name)
    if fn is None:
        raise AnchoringError(f"no anchoring for domain {problem.domain.name!r}")
    for k, v in (("x", belief.x), ("y", belief.y), ("phi", belief.phi), ("v", belief.v),
                 ("ball_x", belief.ball_x), ("ball_y", belief.ball_y)):
        if not math.isfinite(v):
            raise AnchoringError(f"belief state: {k} is not finite")
    decided, facts, coords = fn(problem, belief, symbols)
    init = frozenset(a for a in problem.init if a.predicate not in decided) | facts
    overrides = []
    for pred in sorted(decided):
        given = {a for a in problem.init if a.predicate == pred}
        now = {a for a in facts if a.predicate == pred}
        if given and given != now:
            overrides.append(Override(pred, tuple(sorted(map(str, given))),
                                      tuple(sorted(map(str, now)))))
    missing = sorted(n for n in problem.objects if n not in coords)
    if missing:
        raise AnchoringError(f"the world gives no coordinates for {missing[0]}")
    anchored = pddl.Problem(problem.name, problem.path, problem.domain, problem.objects,
                            problem.spelling, init, problem.goal)
    return Anchored(anchored, to_pddl(anchored),
                    {n: coords[n] for n in sorted(problem.objects)}, tuple(overrides))


def to_pddl(problem):
    """A problem as PDDL text, in sorted order (the same text for the same problem)."""
    sp = problem.spelling
    by_type = {}
    for n, t in sorted(problem.objects.items()):
        if n in problem.domain.constants:
            continue
        by_type.setdefault(t, []).append(sp.get(n, n))
    objs = " ".join(" ".join(ns) + f" - {t}" for t, ns in sorted(by_type.items()))
    init = " ".join(str(pddl.Atom(a.predicate, tuple(sp.get(x, x) for x in a.args)))
                    for a in sorted(problem.init))

    def lit(x):
        a = pddl.Atom(x.atom.predicate, tuple(sp.get(v, v) for v in x.atom.args))
        return str(a) if x.positive else f"(not {a})"
    goal = " ".join(lit(x) for x in problem.goal)
    return (f"(define (problem {problem.name})\n  (:domain {problem.domain.name})\n"
            f"  (:objects {objs})\n  (:init {init})\n  (:goal (and {goal})))\n")
