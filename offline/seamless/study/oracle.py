"""The simulated oracle of the Table II experiment: the free parameters (phig, vtrag) of the
soccer chain chosen by executing candidates in the simulator, not by the models."""
import math

from seamless.domain import soccer

ORACLE_DEFAULT_K = 10
ORACLE_ANGLES = 36               # grid over phig: every 10 degrees
ORACLE_SPEEDS = (0.15, 0.3)      # ... at these arrival speeds
ORACLE_ROUNDS = 8                # compass search rounds after the grid (<= 4 candidates each)
ORACLE_STEP_PHI = math.pi / 36   # first compass steps: half the grid spacing, 5 degrees
ORACLE_STEP_V = 0.05
PHIG_RANGE = soccer.HEADING
VTRAG_RANGE = soccer.DRIBBLE_ENTRY_SPEED


def _wrap(a):
    """An angle to [-pi, pi] (pi stays pi)."""
    w = math.remainder(a, 2 * math.pi)
    return math.pi if w == -math.pi and a > 0 else w


class OracleSearch:
    """The simulator as the objective over (phig, vtrag) for one scenario: a grid, the
    modes' own choices, then a compass search around the best, in rounds of <= 4."""

    def __init__(self, index, path, seeds, angles, speeds, rounds):
        self.index, self.path = index, path
        self.rounds_left = rounds
        # First compass steps: half the grid's spacing in phig (ORACLE_STEP_PHI at 36).
        self.step_phi = min(math.pi / 2, math.pi / max(angles, 1))
        self.step_v = ORACLE_STEP_V
        self._round_best = math.inf
        self.evaluated = {}           # (phig, vtrag) -> record
        self.outstanding = set()
        grid = [(-math.pi + 2 * math.pi * k / angles, v) for k in range(angles) for v in speeds]
        self.first = [(p, v, "grid") for p, v in grid] + [(p, v, s) for s, (p, v) in seeds]
        self.best = None
        self.round = 0
        self.done = False

    @staticmethod
    def key(p, v):
        return (round(p, 9), round(v, 9))

    def candidates(self):
        """The first batch: the grid and the seeds."""
        return self._new(self.first)

    def _new(self, cands):
        out = []
        for p, v, src in cands:
            p = min(max(p, PHIG_RANGE[0]), PHIG_RANGE[1])
            v = min(max(v, VTRAG_RANGE[0]), VTRAG_RANGE[1])
            k = self.key(p, v)
            if k in self.evaluated or k in self.outstanding:
                continue
            self.outstanding.add(k)
            out.append((p, v, src))
        return out

    def add(self, p, v, src, rec):
        k = self.key(p, v)
        self.outstanding.discard(k)
        rec = dict(rec, phig=p, vtrag=v, source=src)
        self.evaluated[k] = rec
        t = rec["total_executed_duration"]
        if rec["success"] and t is not None and \
                (self.best is None or t < self.best["total_executed_duration"]):
            self.best = rec

    def next_round(self):
        """Called when nothing is outstanding: the next compass candidates, or [] when done.
        A round that did not improve on the best halves the steps."""
        if self.best is not None and self.round > 0 and \
                self.best["total_executed_duration"] >= self._round_best:
            self.step_phi /= 2
            self.step_v /= 2
        for _ in range(64):      # bounded: a pass whose candidates are all known halves
            if self.best is None or self.rounds_left <= 0:
                self.done = True
                return []
            b = self.best
            new = self._new([(_wrap(b["phig"] + self.step_phi), b["vtrag"], "local"),
                             (_wrap(b["phig"] - self.step_phi), b["vtrag"], "local"),
                             (b["phig"], b["vtrag"] + self.step_v, "local"),
                             (b["phig"], b["vtrag"] - self.step_v, "local")])
            if new:
                self.rounds_left -= 1
                self.round += 1
                self._round_best = b["total_executed_duration"]
                return new
            self.step_phi /= 2
            self.step_v /= 2
        self.done = True
        return []

    def summary(self):
        cands = sorted(self.evaluated.values(), key=lambda r: (r["phig"], r["vtrag"]))
        return {
            "best": None if self.best is None else {
                k: self.best[k] for k in ("phig", "vtrag", "source", "total_executed_duration")},
            "evaluations": len(self.evaluated),
            "failed_candidates": sum(1 for r in cands if not r["success"]),
            "rounds": self.round,
            "candidates": [{"phig": r["phig"], "vtrag": r["vtrag"], "source": r["source"],
                            "success": r["success"],
                            "total_executed_duration": r["total_executed_duration"]}
                           for r in cands],
        }
