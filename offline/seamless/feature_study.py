"""What the soccer models miss, measured: the shipped models against the same models with
the controller's own time estimate as one more feature, scored on an experiment's oracle.

    python -m seamless.feature_study build/experiment/clean/result.json [MORE.json] [--json]

The input is what `seamless experiment --domain soccer --oracle K --json` wrote: for each
episode the oracle searched, every approach heading of its grid (36 angles at the top
arrival speed) was simulated, so the executed chain time at each is known. A set of models
picks, per episode, the grid heading of least predicted chain duration (approachBall from
the measured start plus dribbleBall from the ball); its executed time there is set against
the greedy mode's executed time and the oracle's best (its grid and local search):

    share = sum(greedy - picked) / sum(greedy - oracle)

the oracle share of `seamless experiment`, for a pick restricted to the grid. The grid's
own best is the ceiling of any pick. Two model sets, trained alike on the committed
babbling logs (runtime/models/data/), as `seamless train` trains (the transform, smoothing
and pruning chosen by 5-fold CV on the 2/3 training rows, test MAE on the other 1/3):

    shipped    the features of the action's transform
    plan_time  the same features and sr_actions_plan_time (sr/actions.h): the controller's
               estimate from its own path planner, the fastest Dubins word at the tightest
               radius through its speed profile

Neither set is compiled; predictions are the Python trees' (unclamped). The estimate is not
a model input of the runtime: it costs about 30 predictions (`make bench-models`), which
the refiner's budget cannot pay (docs/refinement.md, "What the models miss").
"""
import argparse
import ctypes
import json
import sys
from pathlib import Path

import numpy as np
from sklearn.base import clone
from sklearn.model_selection import GridSearchCV, KFold

from . import execlog, features, train
from .models import SHIPPED
from .modeltree import ModelTreeRegressor
from .runtime_lib import library

SR_OK = 0
ACTION_TYPES = {"approachBall": 2, "dribbleBall": 3}    # action_t.ACTION_*
TOP_SPEED = 0.3     # the arrival speed every mode and the oracle choose (docs/refinement.md)


def plan_time(action, params):
    """sr_actions_plan_time of every row (default configuration)."""
    lib = library()
    f = lib.sr_actions_plan_time
    f.argtypes = [ctypes.c_void_p, ctypes.c_int32, ctypes.POINTER(ctypes.c_double),
                  ctypes.POINTER(ctypes.c_double)]
    f.restype = ctypes.c_int
    out = np.empty(len(params))
    t = ctypes.c_double()
    for i, row in enumerate(np.ascontiguousarray(params, dtype=np.float64)):
        p = (ctypes.c_double * 8)(*row)
        status = f(None, ACTION_TYPES[action], p, ctypes.byref(t))
        if status != SR_OK:
            raise ValueError(f"row {i}: sr_actions_plan_time returned {status}")
        out[i] = t.value
    return out


class _Variant:
    """One action's model of one set: the shipped training, then (plan_time) a refit of the
    chosen transform's features with the estimate appended, searched the same way."""

    def __init__(self, action, params, durations, with_plan_time):
        self.action = action
        self.with_plan_time = with_plan_time
        shipped = train.train_action(params, durations, action)
        self.spec = shipped.action
        if not with_plan_time:
            self.tree, self.test_mae = shipped.tree, shipped.test_mae
            return
        x = self.features(params)
        tr, te = train.split(len(x))
        grid = GridSearchCV(ModelTreeRegressor(), {k: list(v) for k, v in train.SEARCH.items()},
                            cv=KFold(train.CV_FOLDS), scoring="neg_mean_absolute_error")
        grid.fit(x[tr], durations[tr])
        self.test_mae = float(np.mean(np.abs(grid.best_estimator_.predict(x[te])
                                             - durations[te])))
        self.tree = clone(grid.best_estimator_).fit(x, durations)

    def features(self, params):
        x = features.transform(self.spec, params)
        return np.c_[x, plan_time(self.action, params)] if self.with_plan_time else x

    def predict(self, params):
        return self.tree.predict(self.features(params))


def oracle_grids(result_path):
    """Per oracle episode: approachBall and dribbleBall parameters at each simulated grid
    heading, the executed times there, and greedy's, refined's and the oracle's."""
    r = json.loads(Path(result_path).read_text())
    if not r.get("oracle") or not r["oracle"].get("episodes"):
        raise ValueError(f"{result_path}: no oracle episodes (run seamless experiment with "
                         "--oracle K)")
    detail = {e["index"]: e for e in r["episodes_detail"]}
    out = []
    for oe in r["oracle"]["episodes"]:
        d = detail[oe["index"]]
        sc, start = d["scenario"], d["refined"]["approach_start"]
        grid = [c for c in oe["candidates"] if c["source"] == "grid" and c["success"]
                and abs(c["vtrag"] - TOP_SPEED) < 1e-9]
        if not grid:
            continue
        ball, goal = sc["ball"], sc["goal"]
        approach = np.array([[*start[:4], ball["x"], ball["y"], c["phig"], TOP_SPEED]
                             for c in grid])
        dribble = np.array([[ball["x"], ball["y"], c["phig"], TOP_SPEED, goal["x"], goal["y"],
                             goal["phi"], 0.0] for c in grid])
        out.append({"index": oe["index"], "approach": approach, "dribble": dribble,
                    "executed": np.array([c["total_executed_duration"] for c in grid]),
                    "greedy": d["greedy"]["total_executed_duration"],
                    "refined": d["refined"]["total_executed_duration"],
                    "oracle": oe["best"]["total_executed_duration"]})
    return r.get("seed"), out


def _share(greedy, picked, oracle):
    g, p, o = (np.asarray(v, dtype=float) for v in (greedy, picked, oracle))
    return float((g - p).sum() / (g - o).sum()) if (g - o).sum() > 0 else None


def run(result_paths):
    rows = {}
    for b in SHIPPED:
        if b.action in ACTION_TYPES:
            logged, _ = execlog.read([b.log], [b.action])
            rows[b.action] = logged[b.action].arrays()
    sets = {name: {a: _Variant(a, *rows[a], with_plan_time=name == "plan_time")
                   for a in ACTION_TYPES} for name in ("shipped", "plan_time")}
    out = {"models": {name: {a: {"test_mae_s": m.test_mae, "leaves": int(m.tree.n_leaves_),
                                 "transform": m.spec.transform.name}
                             for a, m in s.items()} for name, s in sets.items()},
           "experiments": []}
    for path in result_paths:
        seed, grids = oracle_grids(path)
        greedy = [g["greedy"] for g in grids]
        oracle = [g["oracle"] for g in grids]
        entry = {"result": str(path), "seed": seed, "episodes": len(grids),
                 "mean_greedy_s": float(np.mean(greedy)), "mean_oracle_s": float(np.mean(oracle)),
                 "share": {"refined (executed)": _share(greedy, [g["refined"] for g in grids],
                                                        oracle),
                           "grid best (ceiling)": _share(greedy, [g["executed"].min()
                                                                  for g in grids], oracle)}}
        for name, s in sets.items():
            picked = [g["executed"][np.argmin(s["approachBall"].predict(g["approach"])
                                              + s["dribbleBall"].predict(g["dribble"]))]
                      for g in grids]
            entry["share"][f"{name} models, grid pick"] = _share(greedy, picked, oracle)
            entry[f"mean_{name}_pick_s"] = float(np.mean(picked))
        out["experiments"].append(entry)
    return out


def text_report(res):
    lines = ["models (trained on the committed babbling logs; test MAE on the held-out third)"]
    for name, s in res["models"].items():
        parts = ", ".join(f"{a} {m['test_mae_s']:.3f} s ({m['leaves']} leaves)"
                          for a, m in s.items())
        lines.append(f"  {name:<10} {parts}")
    for e in res["experiments"]:
        lines.append(f"\n{e['result']} (seed {e['seed']}, {e['episodes']} oracle episodes; "
                     f"greedy {e['mean_greedy_s']:.2f} s, oracle {e['mean_oracle_s']:.2f} s)")
        for k, v in e["share"].items():
            lines.append(f"  share of the oracle's gain, {k:<28} "
                         + ("-" if v is None else f"{100 * v:.0f} %"))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m seamless.feature_study", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+", type=Path,
                    help="result.json of seamless experiment --domain soccer --oracle K")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    a = ap.parse_args(argv)
    try:
        res = run(a.results)
    except (OSError, ValueError, KeyError) as e:
        print(f"feature_study: {e}", file=sys.stderr)
        return 2
    print(json.dumps(res, indent=2) if a.json else text_report(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
