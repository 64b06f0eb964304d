"""Feature transforms: the C reference (through ctypes) against a Python transcription of
its formula, bit for bit on every row, edge cases included."""
import ctypes
import math
import re
import subprocess
from decimal import Decimal, localcontext
from fractions import Fraction

import numpy as np
import pytest

from seamless.learn import features
from seamless.paths import ROOT

PI = math.pi  # the double nearest pi, = SR_FEATURES_PI_
SEED = 20070410


@pytest.fixture(scope="module", autouse=True)
def model_lib():
    subprocess.run(["make", "-s", "-f", "codegen/codegen.mk", "model-lib"], cwd=ROOT,
                   check=True)


def ref_wrap(a):
    if -PI < a <= PI:
        return a
    r = math.fmod(a, 2.0 * PI)
    if r > PI:
        r -= 2.0 * PI
    elif r <= -PI:
        r += 2.0 * PI
    return r


# ---- The transform's own sin, cos and atan2 (runtime/internal/sr_internal/transform.h) -
# The tables and polynomial coefficients are derived here from exact arithmetic (Decimal,
# Fraction); a test checks that the C literals are these doubles, and another that the
# functions are within a few ulp of the exact values.

_PREC = 60


def _d_pi():
    """pi to 60 digits (Machin's formula)."""
    with localcontext() as ctx:
        ctx.prec = _PREC + 10

        def atan_inv(n):
            x = Decimal(1) / n
            s, term, k = x, x, 1
            while True:
                term *= -x * x
                k += 2
                if abs(term / k) < Decimal(10) ** -(_PREC + 5):
                    return s
                s += term / k
        return +(16 * atan_inv(5) - 4 * atan_inv(239))


D_PI = _d_pi()


def _d_sin_cos(x):
    with localcontext() as ctx:
        ctx.prec = _PREC
        x = Decimal(x)
        s, c, term, k = Decimal(0), Decimal(0), Decimal(1), 0
        while abs(term) > Decimal(10) ** -(_PREC + 5):
            sign = 1 if (k // 2) % 2 == 0 else -1
            if k % 2 == 0:
                c += sign * term
            else:
                s += sign * term
            k += 1
            term = term * x / k
        return s, c


def _d_atan(x):
    with localcontext() as ctx:
        ctx.prec = _PREC
        x, m = Decimal(x), 1
        for _ in range(3):  # atan x = 2 atan(x / (1 + sqrt(1 + x^2)))
            x = x / (1 + (1 + x * x).sqrt())
            m *= 2
        s, term, k = x, x, 1
        while True:
            term *= -x * x
            k += 2
            if abs(term / k) < Decimal(10) ** -(_PREC + 5):
                return m * s
            s += term / k


def _solve(a, b):
    """Exact Gauss-Jordan on Fractions."""
    n = len(b)
    m = [row[:] + [v] for row, v in zip(a, b)]
    for i in range(n):
        piv = next(r for r in range(i, n) if m[r][i] != 0)
        m[i], m[piv] = m[piv], m[i]
        for r in range(n):
            if r != i and m[r][i] != 0:
                f = m[r][i] / m[i][i]
                m[r] = [x - f * y for x, y in zip(m[r], m[i])]
    return [m[i][n] / m[i][i] for i in range(n)]


def _sincos_table():
    """(sin, cos) of j pi/16, j = 0..31, nearest doubles; exact zeros +0.0."""
    out = []
    for j in range(32):
        q, m = divmod(j, 8)
        s, c = (Decimal(0), Decimal(1)) if m == 0 else _d_sin_cos(D_PI * m / 16)
        for _ in range(q):
            s, c = c, -s
        out.append((float(s) + 0.0, float(c) + 0.0))
    return out


def _atan_table():
    """Coefficients of d^0..d^7 of atan(j/32 + d), |d| <= 1/64: interpolation at the
    Chebyshev nodes; j = 0 odd, t + t^3 (c3 + c5 t^2 + c7 t^4), interpolating
    (atan t - t) / t^3 in u = t^2."""
    h = Fraction(1, 64)
    z3 = [Fraction(math.cos((2 * i + 1) * math.pi / 6)) for i in range(3)]
    us = [h * h * (1 + z) / 2 for z in z3]
    vals = []
    for u in us:
        t = Decimal(u.numerator).sqrt() / Decimal(u.denominator).sqrt()
        vals.append(Fraction((_d_atan(t) - t) / (t * t * t)))
    c = _solve([[u ** k for k in range(3)] for u in us], vals)
    rows = [(0.0, 1.0, 0.0, float(c[0]), 0.0, float(c[1]), 0.0, float(c[2]))]
    z8 = [Fraction(math.cos((2 * i + 1) * math.pi / 16)) for i in range(8)]
    for j in range(1, 33):
        ds = [h * z for z in z8]
        vals = [Fraction(_d_atan(Decimal((Fraction(j, 32) + d).numerator)
                                 / Decimal((Fraction(j, 32) + d).denominator))) for d in ds]
        co = _solve([[d ** k for k in range(8)] for d in ds], vals)
        rows.append(tuple(float(x) for x in co))
    return rows


with localcontext() as _ctx:
    _ctx.prec = _PREC
    SINCOS_TAB = _sincos_table()
    ATAN_TAB = _atan_table()
ROUND = float.fromhex("0x1.8p52")                    # SR_FEATURES_ROUND_
SC_16_OVER_PI = float(16 / D_PI)                     # SR_SC_16_OVER_PI_
_m, _e = math.frexp(float(D_PI / 16))
SC_C1 = math.ldexp(math.floor(_m * 2 ** 34), _e - 34)  # pi/16 to 34 bits
SC_C2 = float(D_PI / 16 - Decimal(SC_C1))
SC_MAX = 65536.0
SIN_C = [float(Fraction((-1) ** n, math.factorial(2 * n + 1))) for n in range(1, 5)]
COS_C = [float(Fraction((-1) ** n, math.factorial(2 * n))) for n in range(1, 5)]
ATAN2_OFF = [0.0, PI / 2, PI, PI / 2, -0.0, -PI / 2, -PI, -PI / 2]
ATAN2_MUL = [1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0]


def ref_sincos(a):
    """sr_tf_sincos of transform.h, operation by operation."""
    if not abs(a) <= SC_MAX:
        return math.sin(a), math.cos(a)
    kd = (a * SC_16_OVER_PI + ROUND) - ROUND
    s, c = SINCOS_TAB[int(kd) & 31]
    r = (a - kd * SC_C1) - kd * SC_C2
    r2 = r * r
    r4 = r2 * r2
    s1, s2, s3, s4 = SIN_C
    c1, c2, c3, c4 = COS_C
    sr = r + (r * r2) * ((s1 + r2 * s2) + r4 * (s3 + r2 * s4))
    cm = r2 * ((c1 + r2 * c2) + r4 * (c3 + r2 * c4))
    return s + (c * sr + s * cm), c + (c * cm - s * sr)


def ref_atan2(y, x):
    """sr_tf_atan2 of transform.h (finite x, y, not both zero), operation by operation."""
    ax, ay = abs(x), abs(y)
    hi = ay if ay > ax else ax
    lo = ax if ay > ax else ay
    q = int(ay > ax) | int(x < 0.0) << 1 | int(math.copysign(1.0, y) < 0.0) << 2
    t = lo / hi
    kd = (t * 32.0 + ROUND) - ROUND
    c = ATAN_TAB[int(kd)]
    d = t - kd * 0.03125
    d2 = d * d
    d4 = d2 * d2
    a = ((c[0] + c[1] * d) + d2 * (c[2] + c[3] * d)) + \
        d4 * ((c[4] + c[5] * d) + d2 * (c[6] + c[7] * d))
    return ATAN2_OFF[q] + ATAN2_MUL[q] * a


def ref_pose_to_pose(p):
    """The formula of sr/features.h, transcribed operation by operation. (The C code wraps
    and mirrors without branches; these are the specified operations, which it equals bit
    for bit.)"""
    x, y, phi, vtra, xg, yg, phig, vtrag = (float(v) for v in p)
    dx, dy = xg - x, yg - y
    dist = math.sqrt(dx * dx + dy * dy)
    theta = phi
    if dist > 0.0:
        theta = ref_atan2(dy, dx) if math.isfinite(dist) else math.atan2(dy, dx)
    a_goal = ref_wrap(theta - phi)
    a_at_goal = ref_wrap(phig - theta)
    if a_goal < 0.0 or ((a_goal == 0.0 or a_goal == PI) and a_at_goal < 0.0):
        a_goal, a_at_goal = ref_wrap(-a_goal), ref_wrap(-a_at_goal)
    return [dist, a_goal, a_at_goal, vtra, vtrag]


# The leads of the lead-pose kinds (sr/features.h).
LEADS = {"lead_pose_50cm": 0.5, "lead_pose_30cm": 0.3}


def ref_lead_pose(p, lead):
    """sr/features.h's lead-pose transform: pose-to-pose towards the goal moved back."""
    q = [float(v) for v in p]
    s, c = ref_sincos(q[6])
    q[4] = q[4] - lead * c
    q[5] = q[5] - lead * s
    return ref_pose_to_pose(q)


def libm_lead_pose(p, lead):
    """The same features with glibc's atan2, cos and sin: the accuracy yardstick."""
    x, y, phi, vtra, xg, yg, phig, vtrag = (float(v) for v in p)
    dx = (xg - lead * math.cos(phig)) - x
    dy = (yg - lead * math.sin(phig)) - y
    dist = math.hypot(dx, dy)
    theta = math.atan2(dy, dx) if dist > 0.0 else phi
    a_goal, a_at_goal = ref_wrap(theta - phi), ref_wrap(phig - theta)
    if a_goal < 0.0 or ((a_goal == 0.0 or a_goal == PI) and a_at_goal < 0.0):
        a_goal, a_at_goal = ref_wrap(-a_goal), ref_wrap(-a_at_goal)
    return [dist, a_goal, a_at_goal, vtra, vtrag]


EDGES = [
    (0, 0, 0, 0, 0, 0, 0, 0),                    # nothing to do
    (1, 2, 0.3, 0, 1, 2, -0.7, 0),               # zero distance, turn right: mirrored
    (1, 2, 0.3, 0, 1, 2, 0.3 + PI, 0),           # zero distance, half turn
    (0, 0, 0, 0, -1, 0, 0, 0),                   # goal behind: atan2 = pi
    (0, 0, 0, 0, -1, -0.0, 0, 0),                # atan2(-0.0, -1) = -pi
    (0, 0.0, 0, 0, -1, -0.0, 0.5, 0),
    (0, 0, PI, 0, 2, 0, -0.5, 0),                # a_goal = pi exactly
    (0, 0, -PI, 0, 2, 0, 0.5, 0),
    (0, 0, 3 * PI, 0, 2, 0, -PI, 0),             # headings outside (-pi, pi]
    (0, 0, -7.5, 1, 3, 4, 9.0, 2),
    (5, 5, 0, 0, 5 + 1e-300, 5, 0, 0),           # tiny displacement
    (0, 0, 0, 0, 0, 1, 0, 0),                    # exactly left: pi/2
    (0, 0, 0, 0, 0, -1, 0, 0),                   # exactly right: mirrored to pi/2
    (-9, -6, 1e3, 2, 9, 6, -1e3, 2),             # large angles: the fmod path
    (0, 0, 0, 0, 1, 1, 65536.0, 0),              # the largest heading of the fast sincos
    (0, 0, 0, 0, 1, 1, -65536.5, 0),             # beyond: glibc's sin and cos
    (0, 0, 1e300, 0, 1, 1, -1e300, 0),           # huge angles
    (-1e308, 0, 0, 0, 1e308, 0, 0.25, 0),        # dx overflows: dist = inf, glibc's atan2
    (0, -1e200, 0, 0, 0, 1e200, 0, 0),           # dx*dx overflows, dist = inf
    (0, 0, 0, 0, 3e-160, -2e-160, 0, 0),         # tiny but nonzero distance
    (0, 0, -PI, 0, -1, 0, PI, 0),                # theta - phi = 2 pi exactly
    (0, 0, PI, 0, -1, -0.0, -PI, 0),             # theta = -pi, phi = pi: -2 pi
    (0, 0, 0, 0, 1, 1, 0, 0),                    # |dx| == |dy|: t = 1
    (0, 0, 0, 0, -1, 1, 0, 0),
    (0, 0, 0, 0, -3, -1, 3 * PI, 0),
]


def random_rows(n, seed=SEED):
    rng = np.random.default_rng(seed)
    lo = np.array([-9, -6, -3 * PI, 0, -9, -6, -3 * PI, 0])
    hi = np.array([9, 6, 3 * PI, 2, 9, 6, 3 * PI, 2])
    return lo + (hi - lo) * rng.random((n, 8))


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


def test_c_table_matches_python():
    lib = features.library()  # raises if the tables disagree
    for t in features.TRANSFORMS.values():
        assert lib.sr_features_count(t.kind) == len(t.features)
    assert {a.transform.name for a in features.ACTIONS.values()} <= set(features.TRANSFORMS)


@pytest.mark.parametrize("row", EDGES, ids=range(len(EDGES)))
def test_edges_bit_for_bit(row):
    got = features.transform("pose_to_pose", [row])[0]
    assert same_bits(got, ref_pose_to_pose(row)), (row, got.tolist(), ref_pose_to_pose(row))
    assert got[1] >= 0.0 and -PI < got[2] <= PI


def test_random_rows_bit_for_bit():
    rows = random_rows(20000)
    got = features.transform(features.POSE_TO_POSE, rows)
    ref = np.array([ref_pose_to_pose(r) for r in rows])
    bad = np.flatnonzero(~np.all(got.view(np.int64) == ref.view(np.int64), axis=1))
    assert bad.size == 0, f"seed {SEED}: rows {bad[:5].tolist()} differ"


@pytest.mark.parametrize("name", sorted(LEADS))
def test_lead_pose_rows_bit_for_bit(name):
    rows = np.vstack([random_rows(5000), np.array(EDGES, dtype=float)])
    got = features.transform(name, rows)
    ref = np.array([ref_lead_pose(r, LEADS[name]) for r in rows])
    bad = np.flatnonzero(~np.all(got.view(np.int64) == ref.view(np.int64), axis=1))
    assert bad.size == 0, f"seed {SEED}: rows {bad[:5].tolist()} differ"


def test_lead_pose_is_pose_to_pose_of_the_lead_pose():
    # Going to (1, 0) facing +x with a 0.5 m lead: the lead pose is (0.5, 0), straight ahead.
    got = features.transform("lead_pose_50cm", [(0, 0, 0, 0.2, 1, 0, 0, 0.1)])[0]
    assert got.tolist() == [0.5, 0.0, 0.0, 0.2, 0.1]


def test_wrap_bit_for_bit():
    # Around the ends of the branch-free one-step range (|a| <= 3 pi) and of (-pi, pi].
    ends = [s * k * PI for s in (1, -1) for k in (1, 2, 3, 4, 5)]
    near = [math.nextafter(e, d) for e in ends for d in (-math.inf, math.inf)]
    values = [PI, -PI, 3 * PI, -3 * PI, 2 * PI, -2 * PI, 0.0, -0.0, 1e-300, 1e6, -1e6,
              math.nextafter(PI, 10), math.nextafter(-PI, -10), *ends, *near,
              *random_rows(2000)[:, 2], *(random_rows(2000)[:, 2] * 3)]
    for v in values:
        w = features.wrap(v)
        assert same_bits(w, ref_wrap(v)), v
        assert -PI < w <= PI


def test_zero_distance_uses_heading():
    f = features.transform("pose_to_pose", [(1, 2, 0.3, 0.1, 1, 2, 1.3, 0.2)])[0]
    assert f.tolist() == [0.0, 0.0, 1.3 - 0.3, 0.1, 0.2]


def test_mirror_image_same_features():
    rows = random_rows(2000, seed=SEED + 1)
    mirrored = rows * np.array([1, -1, -1, 1, 1, -1, -1, 1])
    a = features.transform("pose_to_pose", rows)
    b = features.transform("pose_to_pose", mirrored)
    d = np.abs(a - b)
    d[:, 2] = np.minimum(d[:, 2], 2 * PI - d[:, 2])
    assert d.max() < 1e-9


def test_bad_rows_refused_with_row_number():
    rows = random_rows(5)
    rows[3, 6] = np.nan
    with pytest.raises(ValueError, match="row 3"):
        features.transform("pose_to_pose", rows)
    with pytest.raises(ValueError, match="8 parameters"):
        features.transform("pose_to_pose", np.zeros((4, 7)))


def ref_reach(p):
    out = []
    d = [p[4] - p[0], p[5] - p[1]]
    s = [-1.0 if x < 0.0 else 1.0 for x in d]
    out = [s[0] * d[0], s[1] * d[1], s[0] * p[2], s[1] * p[3], s[0] * p[6], s[1] * p[7]]
    return out + [out[0] if out[0] > out[1] else out[1]]


def test_reach_rows_bit_for_bit():
    rng = np.random.default_rng(SEED)
    rows = rng.uniform(-2.0, 2.0, (5000, 8))
    rows[:50, 4:6] = rows[:50, 0:2]                  # zero distances: s = +1
    got = features.transform("reach", rows)
    ref = np.array([ref_reach(r) for r in rows])
    assert same_bits(got, ref), f"seed {SEED}"


def test_reach_mirror_and_refusals():
    row = np.array([0.1, 0.2, 0.5, -0.3, -0.2, 0.9, 0.0, 1.0])
    mirrored = row * np.array([-1, 1, -1, 1, -1, 1, -1, 1])   # the pan moved the other way
    assert same_bits(features.transform("reach", [row]), features.transform("reach",
                                                                            [mirrored]))
    assert features.transform("reach", [row])[0].tolist() == [0.30000000000000004, 0.7, -0.5,
                                                               -0.3, -0.0, 1.0, 0.7]
    bad = row.copy()
    bad[6] = np.inf
    with pytest.raises(ValueError, match="row 0"):
        features.transform("reach", [bad])


def test_action_names():
    assert features.ACTIONS["approachBall"].c_name == "approach_ball"
    assert features.ACTIONS["goToPose"].c_name == "go_to_pose"
    assert [a.type for a in features.ACTIONS.values()] == [1, 2, 3, 4]


# The transforms are in transform.h, their tables in features.c.
FEATURES_SRC = ["runtime/internal/sr_internal/transform.h", "runtime/src/features/features.c"]


def _c_source():
    return "\n".join((ROOT / f).read_text() for f in FEATURES_SRC)


def _c_literals(name):
    """The hex-float literals of the C table `name` (its definition, in features.c)."""
    src = (ROOT / FEATURES_SRC[1]).read_text()
    body = re.search(name + r"\[[^=]*=\s*\{(.*?)\n\};", src, re.S).group(1)
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    return [float.fromhex(v) for v in re.findall(r"-?0x[0-9a-fA-F.]+p[-+]?\d+", body)]


def _c_define(name):
    src = _c_source()
    return float.fromhex(re.search(r"#define " + name + r" (\S+)", src).group(1))


def test_c_tables_are_the_derived_doubles():
    assert same_bits(_c_literals("sincos_tab_"), [v for e in SINCOS_TAB for v in e])
    assert same_bits(_c_literals("atan_tab_"), [v for r in ATAN_TAB for v in r])
    for name, value in [("SR_SC_16_OVER_PI_", SC_16_OVER_PI), ("SR_SC_C1_", SC_C1),
                        ("SR_SC_C2_", SC_C2), ("SR_SC_MAX_", SC_MAX),
                        ("SR_FEATURES_ROUND_", ROUND), ("SR_FEATURES_PI_", PI),
                        ("SR_FEATURES_PI_2_", PI / 2), ("SR_FEATURES_TWO_PI_", 2 * PI)]:
        assert same_bits(_c_define(name), value), name
    src = _c_source()
    for v in SIN_C + COS_C:  # the polynomial coefficients, written in the expressions
        assert re.search(re.escape(v.hex().replace("+0x", "0x")) + r"\b", src) or \
            v.hex() in src, v.hex()


def _ulps(got, exact):
    return float(abs(Decimal(got) - exact) / Decimal(math.ulp(abs(float(exact)))))


def test_sincos_and_atan2_within_a_few_ulp():
    rng = np.random.default_rng(SEED)
    worst = [0.0, 0.0, 0.0]
    for i in range(3000):
        a = float(rng.uniform(-3 * PI, 3 * PI) if i % 3 else rng.uniform(-2e3, 2e3))
        s, c = ref_sincos(a)
        with localcontext() as ctx:
            ctx.prec = _PREC
            red = Decimal(a) - 2 * D_PI * round(Decimal(a) / (2 * D_PI))
        es, ec = _d_sin_cos(red)
        worst[0] = max(worst[0], _ulps(s, es))
        worst[1] = max(worst[1], _ulps(c, ec))
        y, x = (float(v) for v in rng.uniform(-9, 9, 2))
        y = y * 1e-9 if i % 4 == 0 else y
        with localcontext() as ctx:
            ctx.prec = _PREC
            e = _d_atan(Decimal(abs(y)) / Decimal(abs(x)))
            e = D_PI - e if x < 0 else e
            e = -e if y < 0 else e
        worst[2] = max(worst[2], _ulps(ref_atan2(y, x), e))
    assert max(worst) < 3.0, worst  # sin, cos, atan2 [ulp]


@pytest.mark.parametrize("name", sorted(LEADS))
def test_lead_pose_as_accurate_as_libm(name):
    """The features barely move from the glibc formula (|error| ~ 1e-16): away from the
    mirror and wrap seams, where a last-bit difference may flip a sign."""
    rows = random_rows(5000)
    got = features.transform(name, rows)
    ref = np.array([libm_lead_pose(r, LEADS[name]) for r in rows])
    ok = (ref[:, 1] > 1e-9) & (ref[:, 1] < PI - 1e-9) & (np.abs(ref[:, 2]) < PI - 1e-9)
    assert ok.mean() > 0.99
    rel = np.abs(got[ok, 0] - ref[ok, 0]) / np.maximum(ref[ok, 0], 1e-300)
    assert rel.max() < 1e-14
    assert np.abs(got[ok, 1:3] - ref[ok, 1:3]).max() < 1e-14
    assert same_bits(got[:, 3:], ref[:, 3:])


def spec_type(action):
    return features.ACTIONS[action].type


@pytest.mark.parametrize("action", ["goToPose", "approachBall", "dribbleBall"])
def test_planned_is_lead_pose_and_the_controllers_estimate(action):
    """A planned transform: the lead_pose_50cm features bit for bit, then t_plan, the
    controller's estimate of that action (sr_actions_path_time); offered to training only on
    request (features.with_planned)."""
    rows = random_rows(200)
    planned = features.PLANNED[action]
    x = features.transform(planned, rows)
    assert x.shape == (200, 6) and planned.features[-1] == "t_plan"
    assert same_bits(x[:, :5], features.transform(features.LEAD_POSE_50CM, rows))
    lib = features.library()
    lib.sr_actions_path_time.restype = ctypes.c_int
    t = ctypes.c_double()
    for row, got in zip(rows[:20], x[:20, 5]):
        p = (ctypes.c_double * 8)(*row)
        assert lib.sr_actions_path_time(None, ctypes.c_int32(spec_type(action)), p,
                                        ctypes.byref(t)) == 0
        assert same_bits(got, t.value)
    assert np.all(x[:, 5] > 0)
    spec = features.ACTIONS[action]
    assert planned not in spec.candidates
    assert features.with_planned(spec).candidates == spec.candidates + (planned,)
    assert features.with_planned(features.ACTIONS["reach"]) is features.ACTIONS["reach"]
