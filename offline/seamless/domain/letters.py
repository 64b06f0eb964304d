"""Letters for the arm: a small stroke font, and its way-points in joint space.

The paper (section V, Figure 6) had the arm draw F, W, A and M through way-points; here every
capital A-Z is one path of way-points (a 2-joint arm cannot lift a pen: a move from the end
of one stroke to the start of the next is drawn too, as the paper's letters are). Points
are in a unit letter box, u to the right and v up, v in [0, 1], u in [0, 0.8]; `joint_path`
scales a letter to `height` metres, centres it, and maps each point through the arm's
kinematics (runtime/shim, sr_arm_kin_letter_joint: central projection onto the sphere the
tool moves on) into joint angles.
"""
import ctypes
import functools

from seamless import native

# Capitals as way-point paths. Consecutive points differ; a path may retrace a stroke. At
# most MAX_POINTS points: a letter is one chain, and a chain holds SR_MAX_ACTIONS = 8 actions.
FONT = {
    "A": [(0.0, 0.0), (0.4, 1.0), (0.8, 0.0), (0.6, 0.5), (0.2, 0.5)],
    "B": [(0.0, 0.0), (0.0, 1.0), (0.55, 1.0), (0.7, 0.8), (0.5, 0.55), (0.75, 0.3),
          (0.6, 0.0), (0.0, 0.0)],
    "C": [(0.8, 0.85), (0.6, 1.0), (0.2, 1.0), (0.0, 0.8), (0.0, 0.2), (0.2, 0.0),
          (0.6, 0.0), (0.8, 0.15)],
    "D": [(0.0, 0.0), (0.0, 1.0), (0.5, 1.0), (0.8, 0.7), (0.8, 0.3), (0.5, 0.0),
          (0.0, 0.0)],
    "E": [(0.8, 0.0), (0.0, 0.0), (0.0, 0.5), (0.6, 0.5), (0.0, 0.5), (0.0, 1.0),
          (0.8, 1.0)],
    "F": [(0.0, 0.0), (0.0, 1.0), (0.8, 1.0), (0.0, 1.0), (0.0, 0.5), (0.6, 0.5)],
    "G": [(0.8, 0.9), (0.2, 1.0), (0.0, 0.8), (0.0, 0.2), (0.2, 0.0), (0.6, 0.0),
          (0.8, 0.2), (0.8, 0.45), (0.45, 0.45)],
    "H": [(0.0, 1.0), (0.0, 0.0), (0.0, 0.5), (0.8, 0.5), (0.8, 1.0), (0.8, 0.0)],
    "I": [(0.2, 1.0), (0.6, 1.0), (0.4, 1.0), (0.4, 0.0), (0.2, 0.0), (0.6, 0.0)],
    "J": [(0.2, 1.0), (0.8, 1.0), (0.6, 1.0), (0.6, 0.2), (0.45, 0.0), (0.15, 0.0),
          (0.0, 0.2)],
    "K": [(0.0, 1.0), (0.0, 0.0), (0.0, 0.4), (0.8, 1.0), (0.25, 0.6), (0.8, 0.0)],
    "L": [(0.0, 1.0), (0.0, 0.0), (0.8, 0.0)],
    "M": [(0.0, 0.0), (0.0, 1.0), (0.4, 0.4), (0.8, 1.0), (0.8, 0.0)],
    "N": [(0.0, 0.0), (0.0, 1.0), (0.8, 0.0), (0.8, 1.0)],
    "O": [(0.2, 0.0), (0.0, 0.2), (0.0, 0.8), (0.2, 1.0), (0.6, 1.0), (0.8, 0.8),
          (0.8, 0.2), (0.6, 0.0), (0.2, 0.0)],
    "P": [(0.0, 0.0), (0.0, 1.0), (0.6, 1.0), (0.8, 0.85), (0.8, 0.6), (0.6, 0.45),
          (0.0, 0.45)],
    "Q": [(0.2, 0.0), (0.0, 0.2), (0.0, 0.8), (0.2, 1.0), (0.6, 1.0), (0.8, 0.8),
          (0.8, 0.2), (0.5, 0.25), (0.8, 0.0)],
    "R": [(0.0, 0.0), (0.0, 1.0), (0.6, 1.0), (0.8, 0.85), (0.8, 0.6), (0.6, 0.45),
          (0.0, 0.45), (0.3, 0.45), (0.8, 0.0)],
    "S": [(0.8, 0.85), (0.2, 1.0), (0.0, 0.8), (0.15, 0.55), (0.65, 0.45), (0.8, 0.2),
          (0.6, 0.0), (0.2, 0.0), (0.0, 0.15)],
    "T": [(0.0, 1.0), (0.8, 1.0), (0.4, 1.0), (0.4, 0.0)],
    "U": [(0.0, 1.0), (0.0, 0.2), (0.2, 0.0), (0.6, 0.0), (0.8, 0.2), (0.8, 1.0)],
    "V": [(0.0, 1.0), (0.4, 0.0), (0.8, 1.0)],
    "W": [(0.0, 1.0), (0.2, 0.0), (0.4, 0.6), (0.6, 0.0), (0.8, 1.0)],
    "X": [(0.0, 0.0), (0.8, 1.0), (0.4, 0.5), (0.0, 1.0), (0.8, 0.0)],
    "Y": [(0.0, 1.0), (0.4, 0.5), (0.8, 1.0), (0.4, 0.5), (0.4, 0.0)],
    "Z": [(0.0, 1.0), (0.8, 1.0), (0.0, 0.0), (0.8, 0.0)],
}
MAX_POINTS = 9
PAPER_LETTERS = ("F", "W", "A", "M")   # the first letters of the authors' first names

HEIGHT = 0.30          # [m] of a letter on the virtual plane


class LetterError(ValueError):
    """A letter that is not in the font, or a way-point the arm cannot reach."""


class _Config(ctypes.Structure):
    _fields_ = [("link_length", ctypes.c_double), ("q_lo", ctypes.c_double * 2),
                ("q_hi", ctypes.c_double * 2), ("plane_distance", ctypes.c_double),
                ("sphere_tol", ctypes.c_double), ("sing_tol", ctypes.c_double)]


@functools.lru_cache(maxsize=1)
def _shim():
    lib = native.shim()
    D2 = ctypes.c_double * 2
    lib.sr_arm_kin_config_default.argtypes = [ctypes.POINTER(_Config)]
    lib.sr_arm_kin_letter_joint.argtypes = [ctypes.POINTER(_Config), D2, D2, D2]
    lib.sr_arm_kin_fk.argtypes = [ctypes.POINTER(_Config), D2, ctypes.c_double * 3]
    for f in ("sr_arm_kin_config_default", "sr_arm_kin_letter_joint", "sr_arm_kin_fk"):
        getattr(lib, f).restype = ctypes.c_int
    return lib


def config():
    cfg = _Config()
    _shim().sr_arm_kin_config_default(ctypes.byref(cfg))
    return cfg


def letter_points(letter, height=HEIGHT):
    """The letter's way-points (u, v) [m], centred on the letter frame's origin."""
    if letter not in FONT:
        raise LetterError(f"no letter {letter!r} in the font (A-Z)")
    pts = FONT[letter]
    return [((u - 0.4) * height, (v - 0.5) * height) for u, v in pts]


def joint_path(letter, centre=(0.0, 0.0), height=HEIGHT, cfg=None):
    """The letter's way-points in joint space [(q1, q2)] [rad], through the shim."""
    lib, cfg = _shim(), cfg or config()
    c = (ctypes.c_double * 2)(*centre)
    out = []
    for k, (u, v) in enumerate(letter_points(letter, height)):
        q = (ctypes.c_double * 2)()
        st = lib.sr_arm_kin_letter_joint(ctypes.byref(cfg), c, (ctypes.c_double * 2)(u, v), q)
        if st != 0:
            raise LetterError(f"letter {letter}: way-point {k} ({u:.3f}, {v:.3f}) m: "
                              f"{native.status_name(st)}")
        out.append((q[0], q[1]))
    return out


def tool_point(q, cfg=None):
    """The tool point [m] of joint angles q (forward kinematics, through the shim)."""
    lib, cfg = _shim(), cfg or config()
    p = (ctypes.c_double * 3)()
    lib.sr_arm_kin_fk(ctypes.byref(cfg), (ctypes.c_double * 2)(*q), p)
    return tuple(p)
