"""The soccer domain's executable chain: approachBall then dribbleBall (the paper's listing).

Parameter ids follow the paper: the end state of approachBall (11-14) is the start state of
dribbleBall, so the two actions share those ids. Poses of both actions are poses of the
dribbler point (the centre of a held ball, DRIBBLER_OFFSET ahead of the robot centre).
"""
import math

from seamless.native import import_lcm_types

# The runtime's own values of these (sr_limit) are checked against them by test_limits.
DRIBBLER_OFFSET = 0.34          # [m], docs/protocol.md
BALL_RADIUS = 0.11              # [m], a FIFA size-5 ball
# The soccer robots (docs/dribbler.md), by name: their ids are state_t.ROBOT_* (test_limits
# checks), what a simulator and a runtime are started with (--robot) and a scenario names.
ROBOTS = {"roller": 1,      # a driven roller holds the ball: brakes and turns with it
          "guide": 2}       # the paper's robot: a passive concave ball guide, no driven parts
DEFAULT_ROBOT = "roller"
# An action still running after this fails (SR_ACTION_TIME_LIMIT_S, SR_GUIDE_...): the guide
# robot turns with the ball at 0.2 rad/s, so its dribbles take up to twice as long.
ACTION_TIME_LIMIT = {"roller": 30.0, "guide": 60.0}


def robot_id(name):
    """state_t.ROBOT_* of a robot's name; a ValueError naming the robots for any other."""
    if name not in ROBOTS:
        raise ValueError(f"unknown robot {name!r} (the robots: {', '.join(ROBOTS)})")
    return ROBOTS[name]


# dribbleBall's precondition: the robot can only take the ball at a slow speed (the paper).
DRIBBLE_ENTRY_SPEED = (0.0, 0.3)
# The robot's own limit on any speed parameter (SR_ROBOT_V_MAX, docs/simulator.md).
ROBOT_SPEED = (0.0, 2.0)
HEADING = (-math.pi, math.pi)
# Every soccer action's parameters, in the order of sr/actions.h: its start state, then
# its end state (the goal pose and speed).
PARAMS = ("x", "y", "phi", "vtra", "xg", "yg", "phig", "vtrag")
N_START = 4
# The soccer controllers of the runtime (their type ids: seamless.native.action_types).
ACTIONS = ("goToPose", "approachBall", "dribbleBall")
# The actions whose poses are poses of the dribbler point (sr_actions_start_params).
DRIBBLER_ACTIONS = ("approachBall", "dribbleBall")


def random_point(rng, area, near=None, dist=None, clear=()):
    """A random point in the area |x| <= area[0], |y| <= area[1]; near/dist: at a distance
    in dist from near; clear: (point, d) pairs it keeps at least d from. The draws are the
    same for a given rng whatever the caller (two uniforms an attempt)."""
    for _ in range(10000):
        if near is None:
            p = (rng.uniform(-area[0], area[0]), rng.uniform(-area[1], area[1]))
        else:
            r, a = rng.uniform(*dist), rng.uniform(-math.pi, math.pi)
            p = (near[0] + r * math.cos(a), near[1] + r * math.sin(a))
        if abs(p[0]) <= area[0] and abs(p[1]) <= area[1] and \
                all(math.hypot(p[0] - q[0], p[1] - q[1]) >= d for q, d in clear):
            return p
    raise RuntimeError(f"cannot place a point in the area {area[0]:g} m x {area[1]:g} m")


def dribbler_point(x, y, phi):
    return x + DRIBBLER_OFFSET * math.cos(phi), y + DRIBBLER_OFFSET * math.sin(phi)


def _action(sr, kind, ids, values, free_ranges=None):
    a = sr.action_t()
    a.type = kind
    a.n_params = len(ids)
    free_ranges = free_ranges or {}
    for i, (pid, value) in enumerate(zip(ids, values)):
        a.param_id[i] = pid
        if i in free_ranges:
            a.is_free[i] = True
            a.lo[i], a.hi[i] = free_ranges[i]
            a.value[i] = 0.0
        else:
            a.is_free[i] = False
            a.value[i] = float(value)
            a.lo[i] = a.hi[i] = float(value)
    return a


FREE_IDS = {13: "phig", 14: "vtrag"}    # the chain's free parameters, by id
FREE_ID = {name: pid for pid, name in FREE_IDS.items()}


def _bind(bind, actions):
    for pid, value in bind.items():
        if pid not in FREE_IDS:
            raise ValueError(f"parameter id {pid} is not a free parameter of the soccer chain "
                             f"(free: {sorted(FREE_IDS)})")
        value = float(value)
        for a in actions:
            for i in range(a.n_params):
                if a.param_id[i] != pid or not a.is_free[i]:
                    continue
                if not (a.lo[i] <= value <= a.hi[i]):
                    raise ValueError(f"{FREE_IDS[pid]} (id {pid}) = {value:g} is outside its "
                                     f"range [{a.lo[i]:g}, {a.hi[i]:g}]")
                a.is_free[i] = False
                a.value[i] = a.lo[i] = a.hi[i] = value


def chain(scenario, seq, epoch, mode=0, bind=None):
    """The chain_t for a soccer scenario; free: approach heading and arrival speed.

    Each action states the range its own constraints give a free parameter: approachBall's
    arrival speed is limited by the robot, dribbleBall's start speed by its precondition;
    the runtime intersects them ([0, 0.3] m/s), as it would any number of constraints.

    bind: {parameter id: value} binds those free parameters (ids in FREE_IDS) to the given
    values in every action that uses them, as if the plan had fixed them; each value must
    lie in the parameter's free range. None (the default) leaves them free."""
    sr = import_lcm_types()
    r, b, g = scenario.robot, scenario.ball, scenario.goal
    sx, sy = dribbler_point(r.x, r.y, r.phi)
    approach = _action(
        sr, sr.action_t.ACTION_APPROACH_BALL,
        (1, 2, 3, 4, 11, 12, 13, 14),
        (sx, sy, r.phi, r.v, b.x, b.y, 0.0, 0.0),
        {6: HEADING, 7: ROBOT_SPEED})
    dribble = _action(
        sr, sr.action_t.ACTION_DRIBBLE_BALL,
        (11, 12, 13, 14, 21, 22, 23, 24),
        (b.x, b.y, 0.0, 0.0, g.x, g.y, g.phi, 0.0),
        {2: HEADING, 3: DRIBBLE_ENTRY_SPEED})
    if bind:
        _bind(bind, (approach, dribble))
    c = sr.chain_t()
    c.seq, c.epoch, c.mode = seq, epoch, mode
    c.n_actions = 2
    c.actions[0], c.actions[1] = approach, dribble
    return c


def chain_params(start, ball, goal, phig, vtrag):
    """The two actions' parameter vectors of the soccer chain for a choice (phig, vtrag):
    start = the approach's measured start (x, y, phi, vtra of the dribbler point), ball =
    (x, y), goal = (x, y, phi). The dribble starts where the approach ends (shared ids)."""
    approach = [*start, ball[0], ball[1], phig, vtrag]
    dribble = [ball[0], ball[1], phig, vtrag, goal[0], goal[1], goal[2], 0.0]
    return approach, dribble
