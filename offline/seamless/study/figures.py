"""The experiment's figures for one episode (matplotlib, Agg backend):

- figure3.png, the paper's Figure 3: each action's predicted duration and their sum against
  the approach angle phig, at the arrival speed refinement chose, from the runtime's own
  compiled models (seamless.learn.predict); the greedy and refined choices marked, and beside the
  predictions what the simulator executed for the same phig (the experiment's sweep);
- figure1.png, the paper's Figure 1: the executed greedy and refined paths of the robot
  and the ball, with the ball, the goal pose and the hand-over marked.
"""
import math
from pathlib import Path

import numpy as np

from seamless.domain import scenario as scenario_mod, soccer
from seamless.learn import predict

COLORS = {"greedy": "tab:red", "refined": "tab:blue", "default": "tab:gray"}


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _start(result):
    p = result["actions"][0]["params"]
    return [p["x"], p["y"], p["phi"], p["vtra"]]


def _free(result):
    return {f["name"]: f["value"] for f in result["free_parameters"]}


def predicted_curves(models, start, ball, goal, vtrag, phis):
    """Predicted approach, dribble and total durations along phis at arrival speed vtrag."""
    a = np.empty(len(phis))
    d = np.empty(len(phis))
    for k, phig in enumerate(phis):
        pa, pd = soccer.chain_params(start, ball, goal, phig, vtrag)
        a[k] = models.duration("approachBall", pa)
        d[k] = models.duration("dribbleBall", pd)
    return a, d, a + d


def figure3(path, sc, index, greedy, refined, sweep=()):
    """sweep: [(phig, executed episode result)] at refined's arrival speed."""
    plt = _pyplot()
    models = predict.Models(sc.robot_type)
    ball, goal = (sc.ball.x, sc.ball.y), (sc.goal.x, sc.goal.y, sc.goal.phi)
    fr, fg = _free(refined), _free(greedy)
    v = fr["vtrag"]
    phis = np.linspace(-math.pi, math.pi, 721)
    a, d, tot = predicted_curves(models, _start(refined), ball, goal, v, phis)
    deg = np.degrees(phis)
    fig, ax = plt.subplots(figsize=(7.6, 5.6))
    ax.plot(deg, a, color="tab:orange", label="approachBall (predicted)")
    ax.plot(deg, d, color="tab:green", label="dribbleBall (predicted)")
    ax.plot(deg, tot, color="k", lw=2, label="sum (predicted)")
    ok = [(p, r) for p, r in sweep if r is not None and r["success"]]
    if ok:
        sp = np.degrees([p for p, _ in ok])
        ex = [[x["executed_duration"] for x in r["actions"]] for _, r in ok]
        ax.plot(sp, [e[0] for e in ex], "o", ms=3, color="tab:orange", alpha=0.6,
                label="approachBall (executed)")
        ax.plot(sp, [e[1] for e in ex], "o", ms=3, color="tab:green", alpha=0.6,
                label="dribbleBall (executed)")
        ax.plot(sp, [sum(e) for e in ex], "o", ms=3, color="k", alpha=0.6,
                label="sum (executed)")
    # The choices: greedy minimises approachBall alone, refined the sum.
    pa, pd = soccer.chain_params(_start(greedy), ball, goal, fg["phig"], fg["vtrag"])
    ga = models.duration("approachBall", pa)
    gsum = ga + models.duration("dribbleBall", pd)
    pa, pd = soccer.chain_params(_start(refined), ball, goal, fr["phig"], v)
    rsum = models.duration("approachBall", pa) + models.duration("dribbleBall", pd)
    for name, f, pts, executed in (
            ("greedy", fg, (ga, gsum), greedy["total_executed_duration"]),
            ("refined", fr, (rsum,), refined["total_executed_duration"])):
        c = COLORS[name]
        x = math.degrees(f["phig"])
        ax.axvline(x, color=c, ls="--", lw=1)
        ax.plot([x] * len(pts), pts, "D", color=c, ms=7)
        ax.plot([x], [executed], "*", color=c, ms=13,
                label=f"{name}: phig {x:.0f} deg, {f['vtrag']:.2f} m/s, "
                      f"executed {executed:.2f} s")
    ax.set_xlim(-180, 180)
    ax.set_xticks(range(-180, 181, 45))
    ax.set_xlabel("approach angle phig [deg]")
    ax.set_ylabel("duration [s]")
    ax.set_title(f"Figure 3, episode {index:03d}: durations against phig at vtrag = {v:.2f} m/s"
                 "\n(diamonds: predicted at the choice, stars: executed)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3)
    ax.set_ylim(0, max(float(tot.max()), max((sum(x["executed_duration"] for x in r["actions"])
                                              for _, r in ok), default=0.0)) * 1.08)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    i_min = int(np.argmin(tot))
    return {"vtrag": v, "predicted_sum_min": float(tot[i_min]),
            "predicted_sum_argmin_phig": float(phis[i_min]),
            "predicted_approach_min": float(a.min()),
            "greedy_predicted": {"approach": ga, "sum": gsum},
            "refined_predicted_sum": rsum}


def _arrow(ax, x, y, phi, color, length=0.45):
    ax.annotate("", xy=(x + length * math.cos(phi), y + length * math.sin(phi)), xytext=(x, y),
                arrowprops=dict(arrowstyle="->", color=color, lw=1.5))


def figure1(path, sc, index, paths):
    """paths: {mode: (episode result, states [(tick, rx, ry, rphi, bx, by)])}."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    xs, ys = [sc.robot.x, sc.ball.x, sc.goal.x], [sc.robot.y, sc.ball.y, sc.goal.y]
    for mode, (result, states) in paths.items():
        end = result["actions"][-1]["end_tick"]
        hand = result["actions"][0]["end_tick"]
        st = [s for s in states if s[0] <= end]
        if not st:
            continue
        c = COLORS[mode]
        rx, ry = [s[1] for s in st], [s[2] for s in st]
        bx, by = [s[4] for s in st], [s[5] for s in st]
        xs += rx + bx
        ys += ry + by
        ax.plot(rx, ry, color=c, lw=1.8,
                label=f"{mode}: robot, {result['total_executed_duration']:.2f} s "
                      f"(phig {math.degrees(_free(result)['phig']):.0f} deg)")
        ax.plot(bx, by, color=c, lw=1, ls=":", label=f"{mode}: ball")
        h = next((s for s in st if s[0] == hand), None)
        if h is not None:
            ax.plot([h[1]], [h[2]], "o", color=c, ms=6, mfc="white")
            _arrow(ax, h[1], h[2], h[3], c, 0.35)
    ax.add_patch(plt.Circle((sc.ball.x, sc.ball.y), soccer.BALL_RADIUS, color="orange", zorder=3,
                            label="ball"))
    ax.plot([sc.goal.x], [sc.goal.y], "kx", ms=10, mew=2, label="goal pose")
    _arrow(ax, sc.goal.x, sc.goal.y, sc.goal.phi, "k")
    ax.plot([sc.robot.x], [sc.robot.y], "ks", ms=7, mfc="none", label="robot start")
    _arrow(ax, sc.robot.x, sc.robot.y, sc.robot.phi, "k")
    hl, hw = scenario_mod.FIELD_HALF_LENGTH, scenario_mod.FIELD_HALF_WIDTH
    ax.plot([-hl, hl, hl, -hl, -hl], [-hw, -hw, hw, hw, -hw], color="g", lw=1, alpha=0.5)
    m = 0.8
    ax.set_xlim(min(xs) - m, max(xs) + m)
    ax.set_ylim(min(ys) - m, max(ys) + m)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"Figure 1, episode {index:03d}: executed paths (circle: hand-over)",
                 fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def make(out, sc, index, runs, fig_runs):
    """Both figures for episode `index` into directory `out`; returns their description.
    runs: {(index, mode): (result, error)} of the experiment; fig_runs: {("fig", mode):
    (result, states, error), ("sweep", phig): (result, states, error)}."""
    out = Path(out)
    greedy, refined = runs[(index, "greedy")][0], runs[(index, "refined")][0]
    sweep = sorted((k[1], v[0]) for k, v in fig_runs.items() if k[0] == "sweep")
    f3 = out / "figure3.png"
    info = {"episode": index, "file": sc.source, "figure3_png": str(f3)}
    info["figure3"] = figure3(f3, sc, index, greedy, refined, sweep)
    info["figure3"]["sweep"] = [
        {"phig": p, "success": None if r is None else r["success"],
         "executed": None if r is None else [a["executed_duration"] for a in r["actions"]]}
        for p, r in sweep]
    paths = {m: (fig_runs[("fig", m)][0], fig_runs[("fig", m)][1]) for m in ("greedy", "refined")
             if fig_runs.get(("fig", m)) and fig_runs[("fig", m)][0] is not None}
    # The replays must be the runs of the table (lock-step plant, seeded noise).
    info["replay_matches"] = {m: paths[m][0]["total_executed_duration"] ==
                              runs[(index, m)][0]["total_executed_duration"] for m in paths}
    if paths:
        f1 = out / "figure1.png"
        figure1(f1, sc, index, paths)
        info["figure1_png"] = str(f1)
    return info
