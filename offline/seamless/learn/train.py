"""Training of action models from execution rows, the paper's Table I protocol.

An action model is trained on 2/3 of the episodes and its mean absolute error measured on
the other 1/3; the model that ships is then trained on all of them (Stulp et al., V).
Training reads plain arrays, one row per executed action: its parameters and its measured
duration, so any source (babbling logs, a real robot's logs, the synthetic set) feeds it.

    python -m seamless.learn.train --data approachBall=A.npz --data dribbleBall=D.npz --out DIR
    python -m seamless.learn.train --synthetic 750 --seed 1 --out build/model/gen  (test models)
    ... --check   compares with the files in DIR instead of writing them

An .npz holds `params` (n x n_params) and `durations` (n), both float64.
"""
import argparse
import dataclasses
import hashlib
import json
import sys
from pathlib import Path

import numpy as np
from sklearn.base import clone
from sklearn.model_selection import GridSearchCV, KFold

from seamless.learn import features
from seamless.learn.modeltree import ModelTreeRegressor

SPLIT_SEED = 0
NAN_DURATION = 1e9       # [s] a NaN prediction (SR_MODEL_NAN_DURATION; test_limits)
# M5 smoothing (k = 15 in M5) and pruning trade variance for bias: they help with noisy
# durations (a real robot) and can cost accuracy on a deterministic simulator's. Both are
# chosen per action by 5-fold cross-validation on the training rows only (never on the test
# third).
SEARCH = {"smoothing": (0.0, 5.0, 15.0), "prune": (True, False)}
CV_FOLDS = 5


def split(n, seed=SPLIT_SEED):
    """(train, test) row indices: a seeded permutation, floor(n/3) rows for the test."""
    perm = np.random.default_rng(seed).permutation(n)
    n_test = n // 3
    return np.sort(perm[n_test:]), np.sort(perm[:n_test])


def data_sha256(params, durations):
    """Hash of the training rows, independent of the array's memory layout."""
    h = hashlib.sha256(b"seamless-train-rows/1")
    p = np.ascontiguousarray(params, dtype="<f8")
    h.update(np.array(p.shape, dtype="<i8").tobytes())
    h.update(p.tobytes())
    h.update(np.ascontiguousarray(durations, dtype="<f8").tobytes())
    return h.hexdigest()


@dataclasses.dataclass
class ActionModel:
    """A trained action model: what codegen compiles and what seamless models reports."""
    action: features.ActionSpec
    tree: ModelTreeRegressor   # fitted on all rows
    n: int
    test_mae: float            # of the tree fitted on the 2/3 split, on the 1/3
    n_test: int
    data_sha256: str
    options: dict              # learner parameters, split, transform: what made the tree
    source: str                # where the rows came from, for the generated banner
    robot: str = None          # the soccer robot it was learned on (soccer.ROBOTS), or None

    @property
    def options_json(self):
        return json.dumps(self.options, sort_keys=True, separators=(",", ":"))

    @property
    def options_sha256(self):
        return hashlib.sha256(self.options_json.encode()).hexdigest()

    def predict_params(self, params):
        """(durations, clamped masks) for rows of parameters, as sr_model_predict_one
        computes them: C features, clamp into the training domain, tree, floor at 0, and a
        NaN as NAN_DURATION (infinitely slow: an optimiser never picks it)."""
        x = features.transform(self.action, params)
        lo, hi = self.tree.domain_min_, self.tree.domain_max_
        below, above = x < lo, x > hi
        bits = np.left_shift(1, np.arange(x.shape[1], dtype=np.int64))
        mask = ((below | above) * bits).sum(axis=1)
        x = np.where(below, lo, np.where(above, hi, x))  # copies values, no arithmetic
        y = self.tree.predict(x)
        return (np.array([NAN_DURATION if v != v else v if v > 0.0 else 0.0 for v in y.tolist()]),
                mask.astype(np.uint32))


def _check_rows(params, durations, action):
    p = np.asarray(params, dtype=np.float64)
    d = np.asarray(durations, dtype=np.float64)
    n_params = action.transform.n_params
    if p.ndim != 2 or p.shape[1] != n_params:
        raise ValueError(f"{action.name}: params must be n x {n_params}, got {p.shape}")
    if d.shape != (p.shape[0],):
        raise ValueError(f"{action.name}: {p.shape[0]} parameter rows but durations of "
                         f"shape {d.shape}")
    if p.shape[0] < 3:
        raise ValueError(f"{action.name}: {p.shape[0]} rows, a 2/3-1/3 split needs 3")
    bad = ~np.isfinite(d) | (d < 0)
    if bad.any():
        raise ValueError(f"{action.name}: {int(bad.sum())} durations are negative or not "
                         f"finite, first at row {int(np.argmax(bad))}")
    return p, d


def train_action(params, durations, action, source="arrays", search=SEARCH, robot=None,
                 **learner):
    """Train the model of one action (an ActionSpec or its name) on rows of parameters and
    measured durations. learner: fixed ModelTreeRegressor parameters; search: parameters
    chosen by cross-validation on the training rows (None: no search). Returns an
    ActionModel with the test MAE of the 2/3-1/3 split and the tree refitted on all rows
    with the chosen parameters. robot: the soccer robot the rows are of (None: no robot's,
    e.g. the arm or synthetic rows)."""
    action = features.ACTIONS[action] if isinstance(action, str) else action
    p, d = _check_rows(params, durations, action)
    tr, te = split(len(p))
    candidates = action.candidates if search and action.candidates else (action.transform,)
    best = None
    for transform in candidates:     # the feature transform is chosen like the learner's
        x = features.transform(transform, p)
        tree = ModelTreeRegressor(**learner)
        if search and len(tr) >= 2 * CV_FOLDS:
            grid = GridSearchCV(tree, {k: list(v) for k, v in search.items()},
                                cv=KFold(CV_FOLDS), scoring="neg_mean_absolute_error")
            grid.fit(x[tr], d[tr])
            score, tree = -grid.best_score_, grid.best_estimator_
        else:
            score = 0.0
            tree.fit(x[tr], d[tr])
        if best is None or score < best[0]:
            best = (score, transform, x, tree)
    cv_mae, transform, x, tree = best
    action = action.with_transform(transform)
    test_mae = float(np.mean(np.abs(tree.predict(x[te]) - d[te])))
    tree = clone(tree).fit(x, d)
    options = {
        "action": action.name, "action_type": action.type, "transform": action.transform.name,
        "learner": {"class": "ModelTreeRegressor", **tree.get_params()},
        "split": {"seed": SPLIT_SEED, "test_rows": "floor(n/3)"},
        "search": {"grid": {k: list(v) for k, v in (search or {}).items()},
                   "transforms": [c.name for c in candidates],
                   "cv": f"KFold({CV_FOLDS}) on the training rows", "cv_mae": cv_mae},
    }
    return ActionModel(action=action, tree=tree, n=len(x), test_mae=test_mae, n_test=len(te),
                       data_sha256=data_sha256(p, d), options=options, source=source,
                       robot=robot)


def synthetic_models(n, seed):
    """Models of the soccer actions trained on the synthetic navigation set (test data
    for the C tests and the benchmark, never shipped: the banner says so)."""
    from seamless.learn import synthetic
    out = []
    for spec in sorted(features.ACTIONS.values(), key=lambda a: a.type):
        if spec.transform is features.REACH:
            continue    # the navigation set is soccer motion, not an arm's
        s = seed * 100 + spec.type
        p, d = synthetic.navigation_dataset(n, seed=s)
        out.append(train_action(p, d, spec, source=f"SYNTHETIC navigation set "
                                f"(seamless.learn.synthetic, seed {s}), not the robot"))
    return out


def main(argv=None):
    from seamless_codegen import models as codegen
    ap = argparse.ArgumentParser(prog="python -m seamless.learn.train", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--data", action="append", metavar="ACTION=FILE.npz",
                     help="rows of one action (repeat per action)")
    src.add_argument("--synthetic", type=int, metavar="N",
                     help="N synthetic episodes per soccer action (test models)")
    ap.add_argument("--seed", type=int, default=0, help="seed of --synthetic")
    ap.add_argument("--out", required=True, type=Path, help="directory of the C files")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 if the files in --out differ from what would be generated")
    ap.add_argument("--json", action="store_true", help="print the models' figures as JSON")
    a = ap.parse_args(argv)
    if a.synthetic is not None:
        models = synthetic_models(a.synthetic, a.seed)
    else:
        models = []
        for item in a.data:
            name, _, path = item.partition("=")
            if name not in features.ACTIONS or not path:
                ap.error(f"--data {item!r}: expected ACTION=FILE.npz, ACTION one of "
                         f"{sorted(features.ACTIONS)}")
            with np.load(path) as z:
                models.append(train_action(z["params"], z["durations"], name,
                                           source=Path(path).name))
    files = codegen.generate(models)
    summary = [{"action": m.action.name, "n": m.n, "test_mae_s": m.test_mae,
                "n_test": m.n_test, "leaves": m.tree.n_leaves_} for m in models]
    if a.json:
        print(json.dumps(summary, indent=2))
    else:
        for s in summary:
            print(f"{s['action']:14s} n {s['n']:5d}  test MAE {s['test_mae_s']:.3f} s "
                  f"({s['n_test']} rows)  {s['leaves']} leaves")
    if a.check:
        stale = codegen.differing(files, a.out)
        for name in stale:
            print(f"{a.out / name}: differs from what the data generate: run `make models`",
                  file=sys.stderr)
        return 1 if stale else 0
    codegen.write(files, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
