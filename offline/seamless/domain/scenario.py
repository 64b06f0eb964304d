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

# The simulator's limits on a reset (sim/plant.c sim_plant reset, sim/soccer_world.c
# sim_soccer_validate_init): the loader refuses what the simulator would refuse, so a bad
# scenario is an error here and not a reset the simulator ignores (then a timeout).
# test_scenario.py reads each number from the C source and compares.
SIM_MAX_SENSOR_NOISE = 1.0         # SIM_PLANT_MAX_SENSOR_NOISE (sim/plant.h)
SIM_MAX_ACTUATION_DELAY = 100      # SIM_PLANT_MAX_DELAY (sim/plant.h) [ticks]
SIM_MAX_WHEEL_SLIP = 0.9           # sim_soccer_validate_init: wheel_slip <= 0.9
SIM_MAX_BALL_ROLLING_FRICTION = 0.1  # sim_soccer_validate_init: ball_rolling_friction <= 0.1
# The loader's own ranges, within the simulator's: sensor noise and delay beyond these are
# not experiments the models were meant for (docs/design.md, "Scenario files").
MAX_SENSOR_NOISE = 0.5
MAX_ACTUATION_DELAY = 50
MAX_WHEEL_SLIP = SIM_MAX_WHEEL_SLIP
MAX_BALL_ROLLING_FRICTION = SIM_MAX_BALL_ROLLING_FRICTION

# The robot's body as the simulator builds it (sim_soccer_default_params in
# sim/soccer_world.c, names as there), for the simulator's overlap check of ball and robot.
CHASSIS_LENGTH = 0.45              # chassis_length [m]
CHASSIS_WIDTH = 0.36               # chassis_width [m]
BALL_RADIUS = soccer.BALL_RADIUS   # ball_radius 0.11 m
GUIDE_RADIUS = 0.01                # guide_radius: the dribbler's two posts [m]
GUIDE_CLEARANCE = 0.002            # guide_clearance [m]
GUIDE_DEPTH_FRAC = 1.0 / 3.0       # guide_depth_frac
BAR_SEGMENTS = 7                   # bar_segments: the guide robot's concave bar
ROLLER_RADIUS = 0.02               # roller_radius [m]
ROLLER_CONTACT_ANGLE = 25.0 * math.pi / 180.0   # roller_contact_angle [rad]
ROLLER_PRELOAD_DEPTH = 0.002       # roller_preload_depth [m]
HELD_BACK_TOL = 0.02               # held_back_tol: the pocket [m]
HELD_FRONT_TOL = 0.03              # held_front_tol [m]
HELD_SIDE_TOL = 0.04               # held_side_tol [m]
OVERLAP_TOL = 0.001                # sim_soccer_validate_init's tol [m]
TRACK = 0.33                       # drive.track: the wheels' centres at +-track/2 [m]
WHEEL_RADIUS = 0.0825              # wheel_radius: spheres, wider than the chassis [m]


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
    robot_type: str = soccer.DEFAULT_ROBOT   # which robot (soccer.ROBOTS)

    def to_json(self):
        return {
            "format": FORMAT, "name": self.name, "domain": self.domain, "seed": self.seed,
            "robot_type": self.robot_type,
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


def _rect_distance(x, y, x0, x1, half_w):
    ox = x0 - x if x < x0 else (x - x1 if x > x1 else 0.0)
    oy = abs(y) - half_w if abs(y) > half_w else 0.0
    return math.hypot(ox, oy)


def bar_vertices():
    """The guide robot's concave bar, robot frame: bar_vertices in sim/soccer_world.c."""
    n, c, r, rb = BAR_SEGMENTS, GUIDE_CLEARANCE, BALL_RADIUS, GUIDE_RADIUS
    cx, rc = soccer.DRIBBLER_OFFSET + c, r + c + rb
    end_x = soccer.DRIBBLER_OFFSET - r + 2.0 * r * GUIDE_DEPTH_FRAC - rb
    theta = math.acos(min(1.0, (cx - end_x) / rc))
    for _ in range(50):
        theta = math.acos(min(1.0, (cx - end_x) * math.cos(theta / n) / rc))
    rv = rc / math.cos(theta / n)
    angles = [-theta + 2.0 * theta * i / n for i in range(n + 1)]
    return [(cx - rv * math.cos(a), rv * math.sin(a)) for a in angles]


def _segment_distance(x, y, a, b):
    ux, uy = b[0] - a[0], b[1] - a[1]
    t = ((x - a[0]) * ux + (y - a[1]) * uy) / (ux * ux + uy * uy)
    t = min(1.0, max(0.0, t))
    return math.hypot(x - a[0] - t * ux, y - a[1] - t * uy)


def ball_overlap(robot, ball, robot_type=soccer.DEFAULT_ROBOT):
    """The part of the robot the ball overlaps ("chassis", "wheel", "back plate", "guide posts",
    "roller", "bar"), or None: sim_soccer_validate_init's check (sim/soccer_world.c), the
    same geometry. A ball in the roller robot's pocket may overlap the roller (by design)."""
    dx, dy = ball.x - robot.x, ball.y - robot.y
    c, s = math.cos(robot.phi), math.sin(robot.phi)
    fx, fy = c * dx + s * dy, -s * dx + c * dy
    r, tol = BALL_RADIUS, OVERLAP_TOL
    off = soccer.DRIBBLER_OFFSET
    cos_t = 1.0 - 2.0 * GUIDE_DEPTH_FRAC
    reach = r + GUIDE_RADIUS + GUIDE_CLEARANCE
    guide = (off - reach * cos_t, reach * math.sqrt(1.0 - cos_t * cos_t))
    reach = r + ROLLER_RADIUS - ROLLER_PRELOAD_DEPTH
    roller = (off - reach * math.sin(ROLLER_CONTACT_ANGLE),
              r + reach * math.cos(ROLLER_CONTACT_ANGLE))
    plate_face = off - r
    if _rect_distance(fx, fy, -0.5 * CHASSIS_LENGTH, 0.5 * CHASSIS_LENGTH,
                      0.5 * CHASSIS_WIDTH) < r - tol:
        return "chassis"
    wy, wz = abs(fy) - 0.5 * TRACK, r - WHEEL_RADIUS
    if math.sqrt(fx * fx + wy * wy + wz * wz) < r + WHEEL_RADIUS - tol:
        return "wheel"
    if robot_type == "guide":
        bar = bar_vertices()
        if any(_segment_distance(fx, fy, a, b) < r + GUIDE_RADIUS - tol
               for a, b in zip(bar, bar[1:])):
            return "bar"
        return None
    if _rect_distance(fx, fy, plate_face - 0.01, plate_face, guide[1]) < r - tol:
        return "back plate"
    if math.hypot(fx - guide[0], abs(fy) - guide[1]) < r + GUIDE_RADIUS - tol:
        return "guide posts"
    ry = abs(fy) - 0.06 if abs(fy) > 0.06 else 0.0
    gap = math.sqrt((fx - roller[0]) ** 2 + ry * ry + (r - roller[1]) ** 2)
    fwd = fx - off
    in_pocket = -HELD_BACK_TOL <= fwd <= HELD_FRONT_TOL and abs(fy) <= HELD_SIDE_TOL
    if gap < r + ROLLER_RADIUS and not in_pocket:
        return "roller"
    return None


def parse(obj, source="<memory>"):
    """Validate a decoded scenario object and return a Scenario."""
    if not isinstance(obj, dict):
        raise ScenarioError(f"{source}: expected a JSON object at the top level")
    r = _Reader(source, obj)
    r.string("format", choices=[FORMAT])
    domain = r.string("domain", choices=["soccer"])
    name = r.string("name", default=Path(source).stem, required=False)
    seed = r.integer("seed", 0, 2**63 - 1, default=0, required=False)
    robot_type = r.string("robot_type", choices=list(soccer.ROBOTS),
                          default=soccer.DEFAULT_ROBOT, required=False)
    robot = _field_pose(r, "robot", with_speed=True)
    ball = _field_pose(r, "ball", with_speed=False, with_heading=False)
    part = ball_overlap(robot, ball, robot_type)
    if part is not None:
        r.fail("ball", f"the ball at ({ball.x:g}, {ball.y:g}) overlaps the robot at "
               f"({robot.x:g}, {robot.y:g}, phi {robot.phi:g}) (its {part}; radius "
               f"{BALL_RADIUS:g} m, chassis {CHASSIS_LENGTH:g} m x {CHASSIS_WIDTH:g} m, "
               f"dribbler point {soccer.DRIBBLER_OFFSET:g} m ahead); the simulator refuses "
               "such a reset")
    goal = _field_pose(r, "goal", with_speed=False)
    max_time = r.number("max_time", 1.0, 600.0, default=60.0, required=False)
    p = r.child("profile", required=False)
    profile = Profile(
        sensor_noise=p.number("sensor_noise", 0.0, MAX_SENSOR_NOISE, default=0.0,
                              required=False),
        actuation_delay=p.integer("actuation_delay", 0, MAX_ACTUATION_DELAY, default=0,
                                  required=False),
        wheel_slip=p.number("wheel_slip", 0.0, MAX_WHEEL_SLIP, default=0.0, required=False),
        ball_rolling_friction=p.number("ball_rolling_friction", 0.0,
                                       MAX_BALL_ROLLING_FRICTION, default=0.0,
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
    r.no_unknown({"format", "domain", "name", "seed", "robot_type", "robot", "ball", "goal",
                  "max_time", "profile", "plan"})
    return Scenario(name, domain, seed, robot, ball, goal, max_time, profile, source, task,
                    robot_type)


def load(path, robot=None):
    """Read and validate a scenario file. robot: play it with this robot (soccer.ROBOTS)
    instead of the file's robot_type, validated as if the file named it."""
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
    if robot is not None and isinstance(obj, dict):
        obj = dict(obj, robot_type=robot)
    return parse(obj, str(path))
