"""The paper's Table II, manipulation: every letter of the stroke font drawn by the simulated
arm with zero way-point velocities (the paper's baseline), greedy and refined.

    seamless experiment --domain arm --json

Paired tests of refined against the baseline and against greedy, the smoothness figures
(stops at way-points, integrated squared jerk) and the paper's Figure 6 as a PNG. Runs
inside a private network namespace (the CLI re-executes itself into one).
"""
import json
import math
import time
from pathlib import Path

import numpy as np

from seamless import native
from seamless.domain import letters
from seamless.run import episode
from seamless.run.session import Session
from seamless.study.stats import paired_stats

MODES = native.mode_names()   # default (zero velocities), greedy, refined


def run(out_dir, letters_=None, figures=True, progress=True):
    """Table II, manipulation: every letter drawn in the three modes; paired tests of
    refined against the paper's baseline (zero velocities, default) and against greedy;
    the smoothness figures; Figure 6 as a PNG. Returns the result object."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(letters_ or sorted(letters.FONT))
    runs = {m: [] for m in MODES}
    t0 = time.monotonic()
    with Session(domain="arm") as s:
        for i, letter in enumerate(names):
            for mode in MODES:
                runs[mode].append(episode.run_letter(s, letter, mode))
            if progress:
                d, r = runs["default"][-1], runs["refined"][-1]
                print(f"  {letter}: default {d['total_executed_duration']:.2f} s, "
                      f"refined {r['total_executed_duration']:.2f} s "
                      f"({i + 1}/{len(names)})", flush=True)
    ok = [k for k in range(len(names)) if all(runs[m][k]["success"] for m in MODES)]

    def times(mode):
        return [runs[mode][k]["total_executed_duration"] for k in ok]

    def smooth(mode):
        rs = [runs[mode][k] for k in ok]
        return {"stops": int(sum(r["stops"] for r in rs)),
                "interior_way_points": int(sum(r["interior_way_points"] for r in rs)),
                "mean_squared_jerk": float(np.mean([r["squared_jerk"] for r in rs]))
                if rs else None,
                "median_squared_jerk": float(np.median([r["squared_jerk"] for r in rs]))
                if rs else None}
    result = {
        "domain": "arm", "letters": names, "n_letters": len(names), "n_succeeded": len(ok),
        "failed": {m: [names[k] for k in range(len(names)) if not runs[m][k]["success"]]
                   for m in MODES},
        "refined_vs_default": paired_stats(times("default"), times("refined")),
        "refined_vs_greedy": paired_stats(times("greedy"), times("refined")),
        "greedy_vs_default": paired_stats(times("default"), times("greedy")),
        "smoothness": {m: smooth(m) for m in MODES},
        "paper": {"n": 4, "improvement": 0.057, "p": 0.08},
        "wall_time_s": round(time.monotonic() - t0, 1),
        "runs": runs,
    }
    (out_dir / "result.json").write_text(json.dumps(result, indent=1) + "\n")
    if figures:
        figure6(out_dir / "figure6.png", runs, names)
    return result


def text_report(res):
    """The experiment's result as the text `seamless experiment --domain arm` prints."""
    lines = [f"Table II, manipulation (simulated PowerCube-like arm): {res['n_succeeded']} of "
             f"{res['n_letters']} letters drawn in every mode"]
    for key, label in (("refined_vs_default", "refined vs zero velocities (paper's baseline)"),
                       ("refined_vs_greedy", "refined vs greedy"),
                       ("greedy_vs_default", "greedy vs zero velocities")):
        st = res[key]
        if st["n"] == 0:
            continue
        lines.append(f"  {label:<46} {st['mean_base']:.3f} s -> {st['mean_new']:.3f} s: "
                     f"{st['mean_improvement'] * 100:5.1f} % per letter, "
                     f"{st['improvement_of_means'] * 100:5.1f} % of the means, "
                     f"p = {st['p_ttest']:.2g} (Wilcoxon {st['p_wilcoxon']:.2g})")
    for m, sm in res["smoothness"].items():
        lines.append(f"  {m:<8} stops at way-points {sm['stops']}/{sm['interior_way_points']}, "
                     f"integrated squared jerk median {sm['median_squared_jerk']:.3g} "
                     "rad^2/s^5")
    lines.append("  paper: 4 letters, 5.7 %, p = 0.08")
    return "\n".join(lines)


def figure6(path, runs, names):
    """The paper's Figure 6: joint-space paths without (default) and with refinement."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cols = 7
    rows = int(math.ceil(len(names) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.2 * cols, 2.2 * rows), squeeze=False)
    for k, letter in enumerate(names):
        ax = axes[k // cols][k % cols]
        wp = np.array(letters.joint_path(letter))
        for mode, style in (("default", dict(color="tab:green", ls="--", lw=1.2)),
                            ("refined", dict(color="tab:blue", ls="-", lw=1.4))):
            q = np.array(runs[mode][k]["joint_path"])
            if len(q):
                ax.plot(q[:, 0], q[:, 1], **style)
        ax.plot(wp[:, 0], wp[:, 1], "k.", ms=5)
        d = runs["default"][k]["total_executed_duration"]
        r = runs["refined"][k]["total_executed_duration"]
        ax.set_title(f"{letter}: {d:.2f} s -> {r:.2f} s", fontsize=9)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
    for k in range(len(names), rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("Joint-space paths (pan, tilt [rad]): zero velocities at the way-points "
                 "(green, dashed) and refined (blue)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
