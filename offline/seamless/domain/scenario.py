"""Scenario files: one JSON object that fully describes an episode (docs/design.md,
"Scenario files").

Loading validates every field and names the offending one in the error, e.g.
`scenario.json: robot.phi: expected a number, got "north"`.
"""
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from seamless.domain import soccer
from seamless.paths import DOMAINS

FORMAT = "seamless-scenario/1"

# Play area of a RoboCup mid-size field, 18 m x 12 m centred on the origin (docs/protocol.md).
FIELD_HALF_LENGTH = 9.0
FIELD_HALF_WIDTH = 6.0


class ScenarioError(ValueError):
    """A scenario file is missing a field, has a mistyped one or one out of range."""


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    phi: float = 0.0
    v: float = 0.0


@dataclass(frozen=True)
class Profile:
    """Plant perturbations (0 = the nominal simulator); a perturbed one stands in for a robot."""
    sensor_noise: float = 0.0
    actuation_delay: int = 0
    wheel_slip: float = 0.0
    ball_rolling_friction: float = 0.0


@dataclass(frozen=True)
class PlanTask:
    """The scenario's task as a PDDL problem: the episode then runs the planning path
    (anchoring, the planner node, SR_PLAN) instead of a fixed chain."""
    domain: str            # a directory of offline/domains/
    problem: str           # a problem file there, without .pddl

    @property
    def domain_path(self):
        return DOMAINS / self.domain / "domain.pddl"

    @property
    def problem_path(self):
        return DOMAINS / self.domain / f"{self.problem}.pddl"


@dataclass(frozen=True)
class Scenario:
    name: str
    domain: str
    seed: int
    robot: Pose
    ball: Pose
    goal: Pose
    max_time: float = 60.0
    profile: Profile = field(default_factory=Profile)
    source: str = "<memory>"
    plan: PlanTask = None

    def to_json(self):
        return {
            "format": FORMAT, "name": self.name, "domain": self.domain, "seed": self.seed,
            "robot": {"x": self.robot.x, "y": self.robot.y, "phi": self.robot.phi,
                      "v": self.robot.v},
            "ball": {"x": self.ball.x, "y": self.ball.y},
            "goal": {"x": self.goal.x, "y": self.goal.y, "phi": self.goal.phi},
            "max_time": self.max_time,
            "profile": {"sensor_noise": self.profile.sensor_noise,
                        "actuation_delay": self.profile.actuation_delay,
                        "wheel_slip": self.profile.wheel_slip,
                        "ball_rolling_friction": self.profile.ball_rolling_friction},
            **({"plan": {"domain": self.plan.domain, "problem": self.plan.problem}}
               if self.plan else {}),
        }

    def write(self, path):
        Path(path).write_text(json.dumps(self.to_json(), indent=2, sort_keys=True) + "\n")


class _Reader:
    """Typed access to a JSON object that reports errors by dotted field name."""

    def __init__(self, source, obj, prefix=""):
        self.source, self.obj, self.prefix = source, obj, prefix

    def fail(self, name, message):
        raise ScenarioError(f"{self.source}: {self.prefix}{name}: {message}")

    def _get(self, name, default, required):
        if name not in self.obj:
            if required:
                self.fail(name, "missing field")
            return default
        return self.obj[name]

    def number(self, name, lo, hi, default=None, required=True):
        value = self._get(name, default, required)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(name, f"expected a number, got {json.dumps(value)}")
        value = float(value)
        if not math.isfinite(value):
            self.fail(name, "must be finite")
        if not lo <= value <= hi:
            self.fail(name, f"{value:g} is out of range [{lo:g}, {hi:g}]")
        return value

    def integer(self, name, lo, hi, default=None, required=True):
        value = self._get(name, default, required)
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(name, f"expected an integer, got {json.dumps(value)}")
        if not lo <= value <= hi:
            self.fail(name, f"{value} is out of range [{lo}, {hi}]")
        return value

    def string(self, name, choices=None, default=None, required=True):
        value = self._get(name, default, required)
        if not isinstance(value, str):
            self.fail(name, f"expected a string, got {json.dumps(value)}")
        if choices is not None and value not in choices:
            self.fail(name, f"{json.dumps(value)} is not one of {', '.join(choices)}")
        return value

    def child(self, name, required=True):
        value = self._get(name, {}, required)
        if not isinstance(value, dict):
            self.fail(name, f"expected an object, got {json.dumps(value)}")
        return _Reader(self.source, value, f"{self.prefix}{name}.")

    def no_unknown(self, known):
        for key in sorted(self.obj):
            if key not in known:
                self.fail(key, "unknown field")


def _field_pose(reader, name, with_speed, with_heading=True):
    r = reader.child(name)
    known = {"x", "y"}
    x = r.number("x", -FIELD_HALF_LENGTH, FIELD_HALF_LENGTH)
    y = r.number("y", -FIELD_HALF_WIDTH, FIELD_HALF_WIDTH)
    phi = v = 0.0
    if with_heading:
        known.add("phi")
        phi = r.number("phi", -math.pi, math.pi)
    if with_speed:
        known.add("v")
        v = r.number("v", *soccer.ROBOT_SPEED, default=0.0, required=False)
    r.no_unknown(known)
    return Pose(x, y, phi, v)


def parse(obj, source="<memory>"):
    """Validate a decoded scenario object and return a Scenario."""
    if not isinstance(obj, dict):
        raise ScenarioError(f"{source}: expected a JSON object at the top level")
    r = _Reader(source, obj)
    r.string("format", choices=[FORMAT])
    domain = r.string("domain", choices=["soccer"])
    name = r.string("name", default=Path(source).stem, required=False)
    seed = r.integer("seed", 0, 2**63 - 1, default=0, required=False)
    robot = _field_pose(r, "robot", with_speed=True)
    ball = _field_pose(r, "ball", with_speed=False, with_heading=False)
    goal = _field_pose(r, "goal", with_speed=False)
    max_time = r.number("max_time", 1.0, 600.0, default=60.0, required=False)
    p = r.child("profile", required=False)
    profile = Profile(
        sensor_noise=p.number("sensor_noise", 0.0, 0.5, default=0.0, required=False),
        actuation_delay=p.integer("actuation_delay", 0, 50, default=0, required=False),
        wheel_slip=p.number("wheel_slip", 0.0, 0.9, default=0.0, required=False),
        ball_rolling_friction=p.number("ball_rolling_friction", 0.0, 1.0, default=0.0,
                                       required=False))
    p.no_unknown({"sensor_noise", "actuation_delay", "wheel_slip", "ball_rolling_friction"})
    task = None
    if "plan" in obj:
        t = r.child("plan")
        choices = sorted(d.name for d in DOMAINS.iterdir() if (d / "bindings.json").exists())
        task = PlanTask(t.string("domain", choices=choices), t.string("problem"))
        if not task.problem_path.exists():
            t.fail("problem", f"no {task.problem}.pddl in offline/domains/{task.domain}/")
        t.no_unknown({"domain", "problem"})
    r.no_unknown({"format", "domain", "name", "seed", "robot", "ball", "goal", "max_time",
                  "profile", "plan"})
    return Scenario(name, domain, seed, robot, ball, goal, max_time, profile, source, task)


def load(path):
    """Read and validate a scenario file."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not JSON: not UTF-8 text (the byte "
                            f"0x{raw[exc.start]:02x} at byte {exc.start})") from None
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ScenarioError(f"{path}: not JSON: {exc.msg} at line {exc.lineno}, "
                            f"column {exc.colno}") from None
    except RecursionError:
        raise ScenarioError(f"{path}: not JSON this loader can read: nested too deeply") \
            from None
    return parse(obj, str(path))
