"""Feature transforms of the action models: the C reference, called through ctypes.

The transforms are defined once, in runtime/internal/sr_internal/transform.h (documented in
runtime/include/sr/features.h); training rows are made by that same code, so a model never
sees features computed differently from the runtime's. A domain adds a transform there, a
`Transform` entry here, and its actions to `ACTIONS`.
"""
import ctypes
import dataclasses
import functools

import numpy as np

from seamless import native

FEATURES_MAX = 8      # features of one transform at most (SR_FEATURES_MAX; test_limits)


@dataclasses.dataclass(frozen=True)
class Transform:
    name: str        # = sr_features_name(kind)
    kind: int        # sr_features_kind
    n_params: int
    features: tuple  # names, in the order of the C output


@dataclasses.dataclass(frozen=True)
class ActionSpec:
    name: str        # as in the plan and sr_actions_name(): "approachBall"
    transform: Transform         # the one in use (training may choose among candidates)
    candidates: tuple = ()       # transforms training chooses from by cross-validation

    @property
    def type(self):
        """action_t.ACTION_* of the action (seamless.native.action_types)."""
        return native.action_type(self.name)

    def with_transform(self, transform):
        return dataclasses.replace(self, transform=transform)

    def with_candidates(self, candidates):
        return dataclasses.replace(self, candidates=tuple(candidates))

    @property
    def c_name(self):
        """approachBall -> approach_ball: the generated file and symbol names."""
        out = []
        for ch in self.name:
            if ch.isupper():
                out.append("_")
            out.append(ch.lower())
        return "".join(out).lstrip("_")


_P2P_FEATURES = ("dist", "a_goal", "a_at_goal", "vtra", "vtrag")
POSE_TO_POSE = Transform("pose_to_pose", 1, 8, _P2P_FEATURES)
# The same towards a lead pose, the goal moved back along phig (sr/features.h): the kind of
# pose the soccer controllers aim at before their straight run in (leads 0.5 m and 0.3 m).
LEAD_POSE_50CM = Transform("lead_pose_50cm", 2, 8, _P2P_FEATURES)
LEAD_POSE_30CM = Transform("lead_pose_30cm", 3, 8, _P2P_FEATURES)
# The arm's reach (q0, v0, q1, v1 of both joints): distances and boundary velocities along
# the motion per joint, and the larger distance (sr/features.h).
REACH = Transform("reach", 4, 8, ("d_pan", "d_tilt", "u0_pan", "u0_tilt", "u1_pan",
                                  "u1_tilt", "d_max"))
# The lead-pose features and the controller's own time estimate (sr_actions_path_time), one
# kind per soccer action: the estimate plans with that action's limits. More accurate models
# at a far higher prediction cost (docs/refinement.md, "What the models miss", measures it),
# so offered to training only on request (`seamless train --planned`).
_PLANNED_FEATURES = _P2P_FEATURES + ("t_plan",)
PLANNED_GOTO_POSE = Transform("planned_goto_pose", 5, 8, _PLANNED_FEATURES)
PLANNED_APPROACH_BALL = Transform("planned_approach_ball", 6, 8, _PLANNED_FEATURES)
PLANNED_DRIBBLE_BALL = Transform("planned_dribble_ball", 7, 8, _PLANNED_FEATURES)
TRANSFORMS = {t.name: t for t in (POSE_TO_POSE, LEAD_POSE_50CM, LEAD_POSE_30CM, REACH,
                                  PLANNED_GOTO_POSE, PLANNED_APPROACH_BALL,
                                  PLANNED_DRIBBLE_BALL)}

# Soccer (lcm_types/action_t.lcm): goToPose moves the robot centre, the ball actions the
# dribbler point. Training picks each one's transform among these by 5-fold CV on its
# training rows (docs/models.md); the first is the default without a choice.
_SOCCER_CANDIDATES = (LEAD_POSE_50CM, LEAD_POSE_30CM, POSE_TO_POSE)
ACTIONS = {a.name: a for a in (
    ActionSpec("goToPose", LEAD_POSE_50CM, _SOCCER_CANDIDATES),
    ActionSpec("approachBall", LEAD_POSE_50CM, _SOCCER_CANDIDATES),
    ActionSpec("dribbleBall", LEAD_POSE_30CM, _SOCCER_CANDIDATES),
    ActionSpec("reach", REACH, (REACH,)),
)}
PLANNED = {"goToPose": PLANNED_GOTO_POSE, "approachBall": PLANNED_APPROACH_BALL,
           "dribbleBall": PLANNED_DRIBBLE_BALL}


def with_planned(spec):
    """The action's spec with its planned transform among the candidates (soccer only)."""
    return spec.with_candidates(spec.candidates + (PLANNED[spec.name],)) \
        if spec.name in PLANNED else spec


def _bind(lib):
    dp = ctypes.POINTER(ctypes.c_double)
    lib.sr_features_compute.argtypes = [ctypes.c_int32, dp, ctypes.c_int32, dp]
    lib.sr_features_compute.restype = ctypes.c_int
    lib.sr_features_count.argtypes = [ctypes.c_int32]
    lib.sr_features_count.restype = ctypes.c_int32
    lib.sr_features_n_params.argtypes = [ctypes.c_int32]
    lib.sr_features_n_params.restype = ctypes.c_int32
    lib.sr_features_name.argtypes = [ctypes.c_int32]
    lib.sr_features_name.restype = ctypes.c_char_p
    lib.sr_features_wrap.argtypes = [ctypes.c_double]
    lib.sr_features_wrap.restype = ctypes.c_double
    # The Python table must describe the C one.
    for t in TRANSFORMS.values():
        got = (lib.sr_features_name(t.kind).decode(), lib.sr_features_count(t.kind),
               lib.sr_features_n_params(t.kind))
        if got != (t.name, len(t.features), t.n_params):
            raise RuntimeError(f"features.py describes {t} but the C library says {got}")
    return lib


@functools.lru_cache(maxsize=1)
def library():
    """The C feature code (seamless.native.model_library), its prototypes bound."""
    return _bind(native.model_library())


def wrap(a):
    """sr_features_wrap: an angle to (-pi, pi]."""
    return library().sr_features_wrap(float(a))


def transform(spec, params):
    """Features of every row of params (n x n_params), computed by the C reference.

    spec is an ActionSpec, a Transform or a transform name. Raises ValueError on a row the
    C code refuses (wrong width, NaN or infinity), naming the row.
    """
    t = spec.transform if isinstance(spec, ActionSpec) else \
        TRANSFORMS[spec] if isinstance(spec, str) else spec
    p = np.ascontiguousarray(params, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != t.n_params:
        raise ValueError(f"{t.name} takes rows of {t.n_params} parameters, got {p.shape}")
    lib = library()
    n_out = len(t.features)
    out = np.empty((p.shape[0], n_out), dtype=np.float64)
    row = (ctypes.c_double * FEATURES_MAX)()
    base = p.ctypes.data
    step = p.strides[0]
    dp = ctypes.POINTER(ctypes.c_double)
    for i in range(p.shape[0]):
        status = lib.sr_features_compute(t.kind, ctypes.cast(base + i * step, dp),
                                         t.n_params, row)
        if status != native.SR_OK:
            raise ValueError(f"row {i}: sr_features_compute returned {status} for "
                             f"{p[i].tolist()}")
        out[i] = row[:n_out]
    return out
