"""The arm's letters and chains (no LCM): the font, the mapping through the Eigen shim, the
way-point velocity ranges, the chain's shared ids, the smoothness figures. The letters drawn
by the runtime on the simulator: test/integration/test_arm_letters.py."""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from seamless.domain import arm, letters


def test_font_has_every_capital_within_a_chain():
    assert sorted(letters.FONT) == [chr(c) for c in range(ord("A"), ord("Z") + 1)]
    for name, pts in letters.FONT.items():
        assert 2 <= len(pts) <= letters.MAX_POINTS, name
        assert all(a != b for a, b in zip(pts, pts[1:])), name
        assert all(0.0 <= u <= 0.8 and 0.0 <= v <= 1.0 for u, v in pts), name


def test_letters_map_through_the_shim_onto_the_sphere():
    cfg = letters.config()
    for name in letters.FONT:
        path = letters.joint_path(name)
        for (u, v), q in zip(letters.letter_points(name), path):
            p = letters.tool_point(q, cfg)
            assert math.isclose(math.hypot(*p), cfg.link_length, rel_tol=1e-12)
            # central projection: the tool point lies on the ray through (D, u, v)
            d = cfg.plane_distance
            assert p[1] / p[0] == pytest.approx(u / d, abs=1e-12)
            assert p[2] / p[0] == pytest.approx(v / d, abs=1e-12)


def test_bad_letters_are_refused():
    with pytest.raises(letters.LetterError, match="no letter 'a'"):
        letters.joint_path("a")
    # a letter centred near the top of the tilt range pokes beyond the joint limit
    with pytest.raises(letters.LetterError, match="SR_E_JOINT_LIMIT"):
        letters.joint_path("A", centre=(0.0, 1.3))


def test_way_point_ranges_follow_the_joints_directions():
    path = [(0.0, 0.0), (0.1, 0.0), (0.2, 0.1), (0.1, 0.2)]
    r = arm.way_point_ranges(path)
    assert r[0] == r[-1] == [(0.0, 0.0), (0.0, 0.0)]
    (pan1, tilt1), (pan2, tilt2) = r[1], r[2]
    top = math.sqrt(2 * arm.ACCEL * 0.1)     # below V_MAX: reachable and stoppable
    assert pan1 == pytest.approx((0.0, top))      # pan keeps going +
    assert tilt1 == (0.0, 0.0)                    # tilt starts moving here
    assert pan2 == (0.0, 0.0)                     # pan reverses
    assert tilt2 == pytest.approx((0.0, top))     # tilt keeps going +
    down = arm.way_point_ranges([(0.0, 0.0), (-0.1, 0.0), (-0.2, 0.0)])
    assert down[1][0] == pytest.approx((-top, 0.0))


def test_chain_shares_way_points_and_leaves_the_velocities_free():
    path = letters.joint_path("O")
    c = arm.chain(path, seq=3, epoch=3, mode=2)
    assert c.n_actions == len(path) - 1 and c.mode == 2
    for a, b in zip(c.actions[:c.n_actions], c.actions[1:c.n_actions]):
        assert list(a.param_id[4:8]) == list(b.param_id[0:4])
    free = [(a.param_id[i], a.lo[i], a.hi[i]) for a in c.actions[:c.n_actions]
            for i in range(8) if a.is_free[i]]
    assert free and all(lo < hi for _, lo, hi in free)
    last = c.actions[c.n_actions - 1]
    assert not last.is_free[6] and not last.is_free[7] and last.value[6] == last.value[7] == 0


def test_bound_velocities_must_lie_in_their_range():
    path = [(0.0, 0.0), (0.1, 0.0), (0.2, 0.0)]
    arm.chain(path, velocities={1: (0.5, 0.0)})
    with pytest.raises(ValueError, match="way-point 1 joint 0"):
        arm.chain(path, velocities={1: (1.0, 0.0)})
    with pytest.raises(ValueError, match="2 to 9 way-points"):
        arm.chain([(0.0, 0.0)] * 10)


def _states(qs):
    return [SimpleNamespace(tick=t, q=q) for t, q in enumerate(qs)]


def _event(end_tick, v0):
    return SimpleNamespace(end_tick=end_tick, param=[0.0, 0.0, v0[0], v0[1]] + [0.0] * 4)


def test_smoothness_counts_stops_and_skips_lost_states():
    t = np.arange(60) * 0.01
    q = [(0.5 * x, 0.0) for x in t]                     # constant velocity: no jerk
    evs = [_event(20, (0.0, 0.0)), _event(40, (0.1, 0.1)), _event(59, (0.5, 0.0))]
    stops, jerk = arm.smoothness(_states(q), evs)
    assert stops == 1                                   # the hand-over at 0.14 rad/s
    assert jerk == pytest.approx(0.0, abs=1e-6)
    kink = [(0.5 * x if x < 0.3 else 0.15, 0.0) for x in t]
    full = arm.smoothness(_states(kink), evs)[1]
    lost = [s for s in _states(kink) if s.tick != 45]   # far from the kink: scaled up by
    assert full > 0.0                                   # the share of differences lost
    assert arm.smoothness(lost, evs)[1] == pytest.approx(full * 57 / 53)
    spiky = [s for s in _states(kink) if s.tick != 29]  # at the kink: a gap, not a spike
    assert arm.smoothness(spiky, evs)[1] <= full
