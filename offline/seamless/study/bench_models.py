"""Benchmark of the action-model learner: test MAE against scikit-learn's regressors.

    python -m seamless.study.bench_models [--synthetic] [-n 1000] [--seed 0] [--json]

Every learner sees the same features (the C transform of the action) and the same 2/3-1/3
split of one data set, the paper's Table I protocol. The data sets are the shipped models'
babbling logs (runtime/models/data/); --synthetic uses the kinematic navigation set of
seamless.learn.synthetic instead. Figures are measured on each run; written to
build/bench/models.json.
"""
import argparse
import json
import sys
import time

import numpy as np
from sklearn.ensemble import GradientBoostingRegressor
from sklearn.linear_model import LinearRegression
from sklearn.model_selection import GridSearchCV
from sklearn.tree import DecisionTreeRegressor

from seamless.learn import features, synthetic
from seamless.learn.modeltree import ModelTreeRegressor
from seamless.learn.train import split, train_action


def learners():
    """(name, estimator, note): the tree variants isolate the split criterion's effect."""
    cart_grid = GridSearchCV(DecisionTreeRegressor(random_state=0),
                             {"min_samples_leaf": [1, 2, 5, 10, 20]}, cv=5,
                             scoring="neg_mean_absolute_error")
    return [
        ("ModelTree, as shipped", None,
         "transform, smoothing and pruning by 5-fold CV on train rows"),
        ("ModelTree, goal features", features.POSE_TO_POSE,
         "as shipped, but pose-to-pose features of the goal, not of a lead pose"),
        ("ModelTree (linear-fit splits)", ModelTreeRegressor(), "this learner, defaults"),
        ("ModelTree, no smoothing", ModelTreeRegressor(smoothing=0.0), ""),
        ("ModelTree, no pruning", ModelTreeRegressor(prune=False), ""),
        ("ModelTree, variance splits", ModelTreeRegressor(criterion="variance"),
         "M5P-like: CART split, linear leaves"),
        ("DecisionTreeRegressor (CART)", cart_grid, "min_samples_leaf by 5-fold CV"),
        ("LinearRegression", LinearRegression(), ""),
        ("GradientBoostingRegressor", GradientBoostingRegressor(n_estimators=300,
                                                                random_state=0),
         "300 trees, reference"),
    ]


def run(params, durations, spec, data):
    X = features.transform(spec, params)
    tr, te = split(len(X))
    rows = []
    for name, est, note in learners():
        if est is None or isinstance(est, features.Transform):
            # The shipped configuration: seamless.learn.train itself, on the same split (with its
            # choice of transform, or with just the one given).
            t = spec if est is None else spec.with_transform(est).with_candidates((est,))
            t0 = time.perf_counter()
            m = train_action(params, durations, t)
            rows.append({"learner": name, "test_mae_s": m.test_mae,
                         "fit_s": time.perf_counter() - t0, "leaves": None,
                         "note": f"{note}; {m.action.transform.name}"})
            continue
        Xl = X
        t0 = time.perf_counter()
        est.fit(Xl[tr], durations[tr])
        fit_s = time.perf_counter() - t0
        mae = float(np.mean(np.abs(est.predict(Xl[te]) - durations[te])))
        leaves = getattr(est, "n_leaves_", None)
        best = getattr(est, "best_estimator_", None)
        if leaves is None and best is not None:
            leaves = int(getattr(best, "n_leaves_", None) or best.get_n_leaves())
        rows.append({"learner": name, "test_mae_s": mae, "fit_s": fit_s, "leaves": leaves,
                     "note": note})
    return {"data": data, "action": spec.name, "n": int(len(X)),
            "n_train": int(len(tr)), "n_test": int(len(te)),
            "duration_mean_s": float(durations.mean()), "results": rows}


def datasets(synthetic_n=None, seed=0):
    """(params, durations, ActionSpec, description) of every data set to compare on."""
    if synthetic_n:
        p, d = synthetic.navigation_dataset(synthetic_n, seed=seed)
        return [(p, d, features.ACTIONS["goToPose"],
                 f"synthetic navigation, seamless.learn.synthetic, seed {seed}")]
    from seamless.learn import execlog, models
    out = []
    for b in models.SHIPPED:
        rows, _ = execlog.read([b.log], [b.action])
        p, d = rows[b.action].arrays()
        out.append((p, d, features.ACTIONS[b.action], f"babbling log {b.log.name}"))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m seamless.study.bench_models", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--synthetic", action="store_true",
                    help="the synthetic navigation set instead of the babbling logs")
    ap.add_argument("-n", type=int, default=1000, help="--synthetic: episodes (default 1000)")
    ap.add_argument("--seed", type=int, default=0, help="data set seed (default 0)")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    a = ap.parse_args(argv)
    results = [run(p, d, spec, data)
               for p, d, spec, data in datasets(a.n if a.synthetic else None, a.seed)]
    from seamless.paths import BUILD
    (BUILD / "bench").mkdir(parents=True, exist_ok=True)
    (BUILD / "bench" / "models.json").write_text(json.dumps(results, indent=2) + "\n")
    if a.json:
        json.dump(results, sys.stdout, indent=2)
        print()
        return 0
    for r in results:
        print(f"{r['action']} on {r['data']}: n = {r['n']} (train {r['n_train']}, test "
              f"{r['n_test']}), mean duration {r['duration_mean_s']:.2f} s")
        print(f"  {'learner':32s} {'test MAE [s]':>12s} {'fit [s]':>8s} {'leaves':>7s}  note")
        for row in r["results"]:
            leaves = "" if row["leaves"] is None else str(row["leaves"])
            print(f"  {row['learner']:32s} {row['test_mae_s']:12.3f} {row['fit_s']:8.2f} "
                  f"{leaves:>7s}  {row['note']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
