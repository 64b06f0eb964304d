"""What the soccer models miss, measured: the shipped models against the same models with
the controller's own time estimate as one more feature, scored on an experiment's oracle.

    python -m seamless.study.feature_study build/experiment/clean/result.json [MORE.json] [--json]

The input is what `seamless experiment --domain soccer --oracle K --json` wrote: for each
episode the oracle searched, every approach heading of its grid (36 angles at the top
arrival speed) was simulated, so the executed chain time at each is known. A set of models
picks, per episode, the grid heading of least predicted chain duration (approachBall from
the measured start plus dribbleBall from the ball); its executed time there is set against
the greedy mode's executed time and the oracle's best (its grid and local search):

    share = sum(greedy - picked) / sum(greedy - oracle)

the oracle share of `seamless experiment`, for a pick restricted to the grid. The grid's
own best is the ceiling of any pick. Two model sets, trained on the committed babbling logs
(runtime/models/data/) exactly as `seamless train` trains them (transform, smoothing and
pruning chosen by 5-fold CV on the 2/3 training rows, test MAE on the other 1/3), and
predicting as the runtime does (C features, clamping; ActionModel.predict_params):

    shipped    `seamless train`: the lead-pose transforms
    planned    `seamless train --planned`: also the planned transforms, whose last feature
               is the controller's own time estimate (sr_actions_path_time, sr/actions.h)

The planned models are not shipped: a prediction costs too much for the refiner's time
goals (docs/refinement.md, "What the models miss", with the figures of `make bench-models`).
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

from seamless.learn.models import train_shipped
from seamless.study.stats import oracle_share

ACTION_TYPES = ("approachBall", "dribbleBall")
TOP_SPEED = 0.3     # the arrival speed every mode and the oracle choose (docs/refinement.md)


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
    """The experiment's aggregate oracle share, for a pick in place of refined."""
    return oracle_share(greedy, picked, oracle)["aggregate"]


def run(result_paths):
    sets = {name: {b.action: m for b, m, _, _ in train_shipped(planned=name == "planned",
                                                             only=ACTION_TYPES)}
            for name in ("shipped", "planned")}
    out = {"models": {name: {a: {"test_mae_s": m.test_mae, "leaves": int(m.tree.n_leaves_),
                                 "transform": m.action.transform.name}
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
            picked = [g["executed"][np.argmin(s["approachBall"].predict_params(g["approach"])[0]
                                              + s["dribbleBall"].predict_params(g["dribble"])[0])]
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
    ap = argparse.ArgumentParser(prog="python -m seamless.study.feature_study", description=__doc__,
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
