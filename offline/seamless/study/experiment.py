"""The paper's Table II for the soccer chain: greedy against refined on random scenarios.

    seamless experiment --domain soccer --episodes 100 --seed S --json \
        [--robot roller|guide] [--out DIR] [--oracle K] [--profile clean|perturbed] [--jobs 2]

1. Random scenarios, seeded by (seed, index), the same worlds for either robot and
   profile: robot, ball and goal anywhere in the area the
   models were babbled in (babble.X_HALF x babble.Y_HALF, 1.5 m inside the field's edge),
   the ball 1 to 6 m from the dribbler point, the goal 1.5 to 6 m from the ball (the
   dribble's trained domain), both at least 1 m from the robot's start; random robot and
   goal headings; the robot starts at rest. Each one is written to DIR/scenarios/NNN.json
   and replays with `seamless episode DIR/scenarios/NNN.json --mode M`.
2. Every scenario is executed in mode default, greedy and refined (same file, same plant
   seed), spread over parallel simulator/runtime pairs.
3. The Table II row: n, the mean greedy and refined times, the mean of the per-episode
   improvements, the improvement of the means, the p-values of the paired t-test and of the
   Wilcoxon signed-rank test, and the default mode beside them. An episode in which any
   mode failed is counted and listed, and left out of every row (n says how many remain).
4. Oracle (the first K episodes in which every mode succeeded): the free parameters
   chosen by the simulator itself, each candidate (phig, vtrag) bound in the chain and
   executed: a grid over phig at a couple of arrival speeds, the three modes' own choices,
   then a compass search around the best, bounded in rounds. Reported: its best executed
   time and the share of its improvement over greedy that refinement captures,
   (greedy - refined) / (greedy - oracle), per episode and as
   sum(greedy - refined) / sum(greedy - oracle).
5. --profile perturbed: the same worlds on a perturbed plant (PROFILES: sensor noise,
   actuation delay, wheel slip, heavier rolling friction), with the models trained on the
   clean one: the paper's "Soccer (Real)" row.
6. Figures (DIR/*.png): the paper's Figure 3 (predicted durations against phig, from the
   runtime's own models through ctypes, with the simulator's executed durations along the
   same sweep) and Figure 1 (the executed greedy and refined paths) for one episode.

Runs inside a private network namespace (the CLI re-executes itself into one).
"""
import math
import os
import time
from pathlib import Path

import numpy as np

from seamless import native
from seamless.domain import scenario as scenario_mod, soccer
from seamless.domain.scenario import Pose, Profile, Scenario
from seamless.learn import predict
from seamless.learn.babble import AREA, DRIBBLE_DIST
from seamless.paths import BUILD
from seamless.run import episode as episode_mod
from seamless.run.pool import Pool
from seamless.run.session import max_ticks, reset_message
from seamless.study.oracle import (ORACLE_ANGLES, ORACLE_DEFAULT_K, ORACLE_ROUNDS, ORACLE_SPEEDS,
                                   OracleSearch)
from seamless.study.stats import oracle_share, paired_stats

MODES = native.mode_names()   # default, greedy, refined
NOMINAL_ROLLING_RHO = 0.0094     # [m] sim/soccer_world.c: ball_rolling_rho
# The perturbed plant standing in for the real robot (Table II, "Soccer (Real)"): 1 cm /
# 0.01 rad of localisation noise per tick (the ball, perceived from the robot, moves with
# the pose error: sim/plant.c), commands applied 20 ms late, 5 % wheel slip and a 1.5 times
# heavier rolling friction (a slower carpet).
PROFILES = {
    "clean": Profile(),
    "perturbed": Profile(sensor_noise=0.01, actuation_delay=2, wheel_slip=0.05,
                         ball_rolling_friction=round(1.5 * NOMINAL_ROLLING_RHO, 6)),
}
TABLE_NAMES = {"clean": "Soccer (Simu.)", "perturbed": "Soccer (Real)"}

APPROACH_DIST = (1.0, 6.0)       # dribbler point to ball [m]
CLEAR_OF_ROBOT = 1.0             # robot centre to ball and to goal [m]
# [s] of plant time: both actions' time limits (30 s each for the roller robot)
EPISODE_MAX_TIME = {r: 2 * limit for r, limit in soccer.ACTION_TIME_LIMIT.items()}
FREE_PHIG, FREE_VTRAG = soccer.FREE_ID["phig"], soccer.FREE_ID["vtrag"]

RESULT_TIMEOUT = 240.0           # [s] wall, for any one result (an episode takes < 2 s)
RUN_DEADLINE = 3600.0            # [s] wall, for a whole experiment


# ---- scenarios --------------------------------------------------------------------------
def draw(seed, index, profile_name="clean", profile=None, robot=soccer.DEFAULT_ROBOT):
    """Scenario `index` of the experiment with `seed` (independent of every other one, and
    the same world for every profile and robot). profile: a Profile instead of
    PROFILES[name]; robot: the robot that plays it."""
    return draw_from(np.random.default_rng([seed, index]),
                     f"experiment-{robot}-{profile_name}-{seed}-{index:03d}",
                     PROFILES[profile_name] if profile is None else profile, robot)


def draw_from(rng, name, profile, robot=soccer.DEFAULT_ROBOT):
    """The experiment's geometry drawn from `rng`: the robot at rest in the area, the ball
    APPROACH_DIST from its dribbler point, the goal DRIBBLE_DIST from the ball, both clear
    of the robot."""
    rx, ry = soccer.random_point(rng, AREA)
    phi = rng.uniform(-math.pi, math.pi)
    d = soccer.dribbler_point(rx, ry, phi)
    bx, by = soccer.random_point(rng, AREA, near=d, dist=APPROACH_DIST,
                                clear=[((rx, ry), CLEAR_OF_ROBOT)])
    gx, gy = soccer.random_point(rng, AREA, near=(bx, by), dist=DRIBBLE_DIST,
                                clear=[((rx, ry), CLEAR_OF_ROBOT)])
    gphi = rng.uniform(-math.pi, math.pi)
    return Scenario(name=name, domain="soccer",
                    seed=int(rng.integers(0, 2**31)), robot=Pose(rx, ry, phi, 0.0),
                    ball=Pose(bx, by), goal=Pose(gx, gy, gphi), max_time=EPISODE_MAX_TIME[robot],
                    profile=profile, robot_type=robot)


def write_scenarios(seed, n, profile_name, directory, profile=None, robot=soccer.DEFAULT_ROBOT):
    """Draw, write and re-load (validate) n scenarios; returns the loaded Scenarios."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    out = []
    for i in range(n):
        path = directory / f"{i:03d}.json"
        draw(seed, i, profile_name, profile, robot).write(path)
        out.append(scenario_mod.load(path))
    return out


# ---- episodes in the pool's workers ----------------------------------------------------
def _compact_states(trace):
    return [(int(s.tick), s.robot_x, s.robot_y, s.robot_phi, s.ball_x, s.ball_y)
            for s in trace.states]


def _episode(session, task):
    """One episode in a pool worker: (its summary, its compact states or None)."""
    path, mode, bind, want_states = task
    sc = scenario_mod.load(path)
    chain = soccer.chain(sc, seq=0, epoch=0, mode=native.modes()[mode], bind=bind)
    trace = session.run(chain, reset_message(session.sr, sc), max_ticks(sc))
    result = episode_mod.summarise(sc, mode, trace)
    return result, (_compact_states(trace) if want_states else None)


# ---- records ----------------------------------------------------------------------------
def _record(result, error=None):
    """The compact per-episode, per-mode record kept in the experiment's JSON."""
    if result is None:
        return {"success": False, "error": error, "total_executed_duration": None}
    a0 = result["actions"][0]["params"] if result["actions"] else None
    return {
        "success": result["success"],
        "total_executed_duration": result["total_executed_duration"],
        "predicted_total_duration": result["predicted_total_duration"],
        "free": episode_mod.free_values(result),
        # approachBall's measured start (dribbler point x, y, heading, speed)
        "approach_start": None if a0 is None else [a0["x"], a0["y"], a0["phi"], a0["vtra"]],
        "actions": [{"name": a["name"], "executed_duration": a["executed_duration"],
                     "predicted_duration": a["predicted_duration"], "status": a["status"],
                     "refinement_evaluations": a["refinement"]["evaluations"],
                     "refinement_deadline_hit": a["refinement"]["deadline_hit"],
                     "predicted_chosen": a["refinement"]["predicted_chosen"]}
                    for a in result["actions"]],
        "refinement_wall_time": result["refinement_wall_time"],
        "refinement_evaluations": result["refinement_evaluations"],
        "ball_goal_error": result["ball_goal_error"],
        "timed_out": result["timed_out"],
        "failure": None if result["success"] else _failure_text(result),
    }


def _failure_text(result):
    for a in result["actions"]:
        if a["status"] != "SR_OK":
            return f"{a['name']}: {a['status_text']}"
    if result["timed_out"]:
        return "timed out (wall)"
    if len(result["actions"]) < 2:
        return f"only {len(result['actions'])} action event(s)"
    err = result["ball_goal_error"]
    return f"ball {err:.2f} m from the goal" if err is not None else "no final state"


# ---- the experiment ---------------------------------------------------------------------
def _table_row(name, s_gr, s_dr):
    def f(x, fmt):
        return "-" if x is None else format(x, fmt)
    return (f"{name:<16}{s_gr['n']:>4}  {f(s_gr['mean_base'], '.2f'):>6} s "
            f"{f(s_gr['mean_new'], '.2f'):>6} s  {f(s_gr['mean_improvement'], '.1%'):>7} "
            f"{f(s_gr['improvement_of_means'], '.1%'):>7}  {f(s_gr['p_ttest'], '.1e'):>8} "
            f"{f(s_gr['p_wilcoxon'], '.1e'):>8} | {f(s_dr['mean_base'], '.2f'):>6} s "
            f"{f(s_dr['mean_improvement'], '.1%'):>7} {f(s_dr['improvement_of_means'], '.1%'):>7}")


TABLE_HEAD = (f"{'scenario':<16}{'n':>4}  {'t_g':>8} {'t_s':>8}  {'mean':>7} {'1-ts/tg':>7}  "
              f"{'p(t)':>8} {'p(W)':>8} | {'t_d':>8} {'vs t_d':>7} {'1-ts/td':>7}")


def text_report(res):
    lines = ["Table II (greedy t_g against refined t_s; mean = mean of per-episode "
             "(t_g - t_s) / t_g; p: paired t-test, Wilcoxon signed-rank, two-sided; "
             "t_d: default mode):", TABLE_HEAD, "-" * len(TABLE_HEAD),
             res["table_ii"]["row"]]
    fl = res["failures"]
    lines.append(f"\n{res['episodes']} episodes, {fl['count']} with a failed mode "
                 f"(left out: the row is on n = {res['table_ii']['n']}); failures by mode: "
                 f"{fl['by_mode']}")
    for e in fl["episodes"][:10]:
        lines.append(f"  {e['index']:03d}: " + "; ".join(f"{m}: {t}" for m, t in
                                                      e["failed"].items()))
    if fl["count"] > 10:
        lines.append(f"  ... and {fl['count'] - 10} more (result.json)")
    o = res.get("oracle")
    if o and o.get("share"):
        s = o["share"]
        agg = "-" if s["aggregate"] is None else f"{s['aggregate']:.1%}"
        mr = "-" if s["mean_of_ratios"] is None else f"{s['mean_of_ratios']:.1%}"
        lines.append(f"\noracle on {o['k']} episodes ({s['n']} usable, "
                     f"{o['evaluations']} simulated candidates): greedy {s['mean_greedy']:.2f} s,"
                     f" refined {s['mean_refined']:.2f} s, oracle {s['mean_oracle']:.2f} s; "
                     f"share of the oracle's gain captured: {agg} (sum ratio), {mr} (mean of "
                     "ratios)")
    for k, v in res.get("figures", {}).items():
        if k.endswith("_png"):
            lines.append(f"{k}: {v}")
    w = res["wall_time"]
    lines.append(f"\nwall time {w['total_s']:.1f} s (modes {w['modes_s']:.1f} s, oracle "
                 f"{w['oracle_s']:.1f} s, figures {w['figures_s']:.1f} s), {res['jobs']} jobs")
    lines.append(f"results: {res['result_json']}")
    return "\n".join(lines)


def run(domain="soccer", episodes=100, seed=1, out=None, oracle=ORACLE_DEFAULT_K,
        profile="clean", jobs=None, figures=True, figure_episode=None,
        oracle_angles=ORACLE_ANGLES, oracle_speeds=ORACLE_SPEEDS, oracle_rounds=ORACLE_ROUNDS,
        sensor_noise=None, progress=None, refine_evals=None, refine_deadline_us=None,
        robot=soccer.DEFAULT_ROBOT):
    """The whole experiment; returns the result dict (also written to OUT/result.json).
    sensor_noise: overrides the profile's (to study the runtime's sensitivity to it).
    refine_evals, refine_deadline_us: the runtime's refinement budget and deadline (None:
    its defaults), e.g. for models whose predictions cost more. robot: the soccer robot
    (soccer.ROBOTS) that plays every scenario; its own models refine."""
    import json
    if domain != "soccer":
        raise ValueError(f"unknown domain {domain!r}")
    if profile not in PROFILES:
        raise ValueError(f"unknown profile {profile!r} (one of {', '.join(PROFILES)})")
    if episodes < 1:
        raise ValueError("episodes must be >= 1")
    soccer.robot_id(robot)       # a ValueError for an unknown robot
    t_start = time.monotonic()
    out = Path(out) if out else BUILD / "experiment" / robot / profile
    out.mkdir(parents=True, exist_ok=True)
    scen_dir = out / "scenarios"
    for old in scen_dir.glob("*.json"):       # a previous, longer run's files
        old.unlink()
    plant = PROFILES[profile]
    if sensor_noise is not None:
        plant = Profile(sensor_noise=float(sensor_noise), actuation_delay=plant.actuation_delay,
                        wheel_slip=plant.wheel_slip,
                        ball_rolling_friction=plant.ball_rolling_friction)
    scenarios = write_scenarios(seed, episodes, profile, scen_dir, plant, robot)
    paths = [Path(s.source) for s in scenarios]
    k_oracle = max(0, min(oracle, episodes))
    jobs = max(1, jobs or os.cpu_count() or 1)
    deadline = time.monotonic() + RUN_DEADLINE
    say = progress or (lambda msg: None)

    refine_options = {k: v for k, v in (("--refine-evals", refine_evals),
                                        ("--refine-deadline-us", refine_deadline_us))
                      if v is not None}
    pool = Pool(_episode, jobs,
                {"runtime_args": tuple(str(a) for kv in refine_options.items() for a in kv),
                 "robot": robot},
                what="experiment workers")
    runs = {}                 # (index, mode) -> (result, error)
    fig_runs = {}
    try:
        def collect(handle):
            if time.monotonic() > deadline:
                raise RuntimeError(f"the experiment ran past its {RUN_DEADLINE:g} s deadline")
            key, out, error = pool.get(RESULT_TIMEOUT)
            result, states = out if out is not None else (None, None)
            handle(key, result, states, error)

        # 2. every scenario in every mode
        for i, p in enumerate(paths):
            for m in MODES:
                pool.submit(("mode", i, m), (str(p), m, None, False))
        t0 = time.monotonic()
        n_mode_tasks = len(paths) * len(MODES)

        def on_mode(key, result, states, error):
            runs[(key[1], key[2])] = (result, error)

        for k in range(n_mode_tasks):
            collect(on_mode)
            if (k + 1) % 30 == 0 or k + 1 == n_mode_tasks:
                say(f"modes: {k + 1}/{n_mode_tasks} episodes")
        t_modes = time.monotonic() - t0

        # 4. the oracle on the first K episodes in which every mode succeeded (no share can
        # be computed for the others)
        t0 = time.monotonic()
        searches = {}
        for i in [i for i in range(len(paths)) if _all_ok(runs, i)][:k_oracle]:
            chosen = {m: episode_mod.free_values(runs[(i, m)][0]) for m in MODES}
            seeds = [(m, (chosen[m]["phig"], chosen[m]["vtrag"])) for m in MODES]
            s = OracleSearch(i, paths[i], seeds, oracle_angles, oracle_speeds, oracle_rounds)
            searches[i] = s
            for p_, v_, src in s.candidates():
                pool.submit(("oracle", i, p_, v_, src),
                            (str(paths[i]), "default", {FREE_PHIG: p_, FREE_VTRAG: v_}, False))
        n_oracle = 0

        def on_oracle(key, result, states, error):
            _, i, p_, v_, src = key
            s = searches[i]
            s.add(p_, v_, src, _record(result, error))
            if not s.outstanding:
                for p2, v2, src2 in s.next_round():
                    pool.submit(("oracle", i, p2, v2, src2),
                                (str(paths[i]), "default", {FREE_PHIG: p2, FREE_VTRAG: v2},
                                 False))

        max_oracle_tasks = k_oracle * (oracle_angles * len(oracle_speeds) + 3 +
                                       4 * oracle_rounds)
        while pool.pending and n_oracle <= max_oracle_tasks:
            collect(on_oracle)
            n_oracle += 1
            if n_oracle % 100 == 0:
                say(f"oracle: {n_oracle} candidates simulated")
        t_oracle = time.monotonic() - t0

        # 6. the figure episode: its greedy and refined paths again (with states), and the
        # simulator along the phig sweep at the refined arrival speed
        t0 = time.monotonic()
        fig_index = None
        if figures:
            fig_index = _figure_episode(runs, len(paths), figure_episode)
        if fig_index is not None:
            for m in ("greedy", "refined"):
                pool.submit(("fig", m), (str(paths[fig_index]), m, None, True))
            v_ref = episode_mod.free_values(runs[(fig_index, "refined")][0])["vtrag"]
            for k in range(oracle_angles):
                p_ = -math.pi + 2 * math.pi * k / oracle_angles
                pool.submit(("sweep", p_), (str(paths[fig_index]), "default",
                                            {FREE_PHIG: p_, FREE_VTRAG: v_ref}, False))

            def on_fig(key, result, states, error):
                if key[0] in ("fig", "sweep"):
                    fig_runs[key] = (result, states, error)

            for _ in range(pool.pending):     # what is left of the oracle is dropped
                collect(on_fig)
    finally:
        pool.close()

    # 3. the rows
    records = []
    failed = []
    by_mode = {m: 0 for m in MODES}
    for i, sc in enumerate(scenarios):
        rec = {"index": i, "file": str(paths[i]), "scenario": sc.to_json()}
        fails = {}
        for m in MODES:
            result, error = runs[(i, m)]
            rec[m] = _record(result, error)
            if not rec[m]["success"]:
                fails[m] = rec[m]["failure"] or rec[m].get("error")
                by_mode[m] += 1
        rec["all_succeeded"] = not fails
        if fails:
            failed.append({"index": i, "file": str(paths[i]), "failed": fails})
        records.append(rec)
    ok = [r for r in records if r["all_succeeded"]]
    t = {m: [r[m]["total_executed_duration"] for r in ok] for m in MODES}
    models = predict.Models(robot)
    for r in ok:
        g, s = r["greedy"]["total_executed_duration"], r["refined"]["total_executed_duration"]
        r["improvement_refined_over_greedy"] = (g - s) / g
        # What the models say of each mode's choice, from the same start: the predicted
        # gain against the executed one shows where they mispredict.
        sc = scenarios[r["index"]]
        for m in MODES:
            f = r[m]["free"]
            r[m]["predicted_sum_at_start"] = _predicted_sum(models, sc, r[m]["approach_start"],
                                                            f["phig"], f["vtrag"])
        r["predicted_gain_refined_over_greedy"] = \
            r["greedy"]["predicted_sum_at_start"] - r["refined"]["predicted_sum_at_start"]
        r["executed_gain_refined_over_greedy"] = g - s
    gr = paired_stats(t["greedy"], t["refined"])
    dr = paired_stats(t["default"], t["refined"])
    dg = paired_stats(t["default"], t["greedy"])
    name = TABLE_NAMES[profile]
    table = {"name": name, "n": gr["n"], "greedy_vs_refined": gr, "default_vs_refined": dr,
             "default_vs_greedy": dg, "head": TABLE_HEAD, "row": _table_row(name, gr, dr)}

    # 4. the oracle's figures
    oracle_out = None
    if k_oracle:
        per, usable = [], []
        for i, s in searches.items():
            summ = s.summary()
            rec = records[i]
            entry = {"index": i, "file": str(paths[i]), **summ,
                     "greedy": rec["greedy"]["total_executed_duration"],
                     "refined": rec["refined"]["total_executed_duration"],
                     "default": rec["default"]["total_executed_duration"],
                     "usable": bool(rec["all_succeeded"] and summ["best"] is not None)}
            if entry["usable"]:
                entry["oracle"] = summ["best"]["total_executed_duration"]
                b = summ["best"]
                # The models' view of the oracle's choice: above the refined one's, they
                # mispredict; below it, the refiner missed it.
                entry["predicted_sum_oracle_choice"] = _predicted_sum(
                    models, scenarios[i], rec["refined"]["approach_start"], b["phig"],
                    b["vtrag"])
                entry["predicted_sum_refined_choice"] = rec["refined"]["predicted_sum_at_start"]
                usable.append(entry)
            records[i]["oracle"] = {k: entry[k] for k in ("best", "evaluations", "usable")}
            per.append(entry)
        share = oracle_share([e["greedy"] for e in usable], [e["refined"] for e in usable],
                             [e["oracle"] for e in usable]) if usable else None
        if share:
            for e, ratio in zip(usable, share["per_episode"]):
                e["share"] = ratio
        oracle_out = {"k": k_oracle, "episodes_searched": sorted(searches),
                      "selection": "the first K episodes in which every mode succeeded",
                      "angles": oracle_angles, "speeds": list(oracle_speeds),
                      "rounds": oracle_rounds, "evaluations": sum(e["evaluations"] for e in per),
                      "share": share, "episodes": per,
                      "best_sources": {src: sum(1 for e in usable
                                                if e["best"]["source"] == src)
                                       for src in ("grid", "local", *MODES)}}

    # 6. figures
    fig_out = {}
    if fig_index is not None:
        from seamless.study import figures as figures_mod
        fig_out = figures_mod.make(out, scenarios[fig_index], fig_index, runs, fig_runs)
    t_figures = time.monotonic() - t0

    # Refinements the wall-time deadline ended before the evaluation budget (the runtime
    # reports it): those runs depend on the machine's load.
    evals_cut = sum(1 for r in ok for m in ("greedy", "refined")
                    for a in r[m]["actions"] if a.get("refinement_deadline_hit"))
    share = oracle_out["share"] if oracle_out else None
    res = {
        "domain": domain, "robot": robot, "profile": profile,
        "profile_values": dict(plant.__dict__),
        "seed": seed, "episodes": episodes, "jobs": jobs, "out_dir": str(out),
        "scenario_dir": str(scen_dir),
        "replay": f"seamless episode {scen_dir}/NNN.json --mode default|greedy|refined --json",
        "table_ii": table,
        "failures": {"count": len(failed), "by_mode": by_mode, "episodes": failed,
                     "handling": "an episode in which any mode failed is left out of every "
                                 "row and the oracle share; n counts the episodes left"},
        "refinements_cut_by_deadline": evals_cut,
        "runtime_refine_options": {k.lstrip("-"): v for k, v in refine_options.items()},
        "analysis": analysis(ok, scenarios),
        "oracle": oracle_out,
        "figures": fig_out,
        "goals": {
            "mean_improvement_ge_6.6pct": gr["mean_improvement"] is not None
            and gr["mean_improvement"] >= 0.066,
            "p_ttest_lt_0.001": gr["p_ttest"] is not None and gr["p_ttest"] < 0.001,
            "oracle_share_ge_90pct": None if not share or share["aggregate"] is None
            else share["aggregate"] >= 0.9,
        },
        "wall_time": {"modes_s": t_modes, "oracle_s": t_oracle, "figures_s": t_figures,
                      "total_s": time.monotonic() - t_start},
        "result_json": str(out / "result.json"),
        "episodes_detail": records,
    }
    (out / "result.json").write_text(json.dumps(res, indent=2) + "\n")
    return res


def _turn_angle(sc):
    """How far the dribble's direction turns from the straight approach's [rad, 0..pi]."""
    a = math.atan2(sc.ball.y - sc.robot.y, sc.ball.x - sc.robot.x)
    d = math.atan2(sc.goal.y - sc.ball.y, sc.goal.x - sc.ball.x)
    return abs(math.remainder(d - a, 2 * math.pi))


def analysis(ok, scenarios):
    """Where the improvement comes from and where the models mispredict (episodes where
    every mode succeeded)."""
    if not ok:
        return None
    out = {}
    same = [r for r in ok if
            abs(math.remainder(r["greedy"]["free"]["phig"] - r["refined"]["free"]["phig"],
                               2 * math.pi)) < math.radians(0.1) and
            abs(r["greedy"]["free"]["vtrag"] - r["refined"]["free"]["vtrag"]) < 1e-3]
    out["same_choice"] = {
        "n": len(same), "n_same_executed_time": sum(
            1 for r in same if abs(r["executed_gain_refined_over_greedy"]) < 1e-9),
        "what": "greedy and refined chose the same (phig, vtrag) within 0.1 deg and 1 mm/s: "
                "the chain's predicted optimum is approachBall's own"}
    acc = {}
    for m in MODES:
        e = np.array([r[m]["total_executed_duration"] for r in ok])
        pr = np.array([r[m]["predicted_sum_at_start"] for r in ok])
        acc[m] = {"mae_s": float(np.abs(e - pr).mean()), "bias_s": float((e - pr).mean())}
    out["chain_prediction_error"] = acc
    pg = np.array([r["predicted_gain_refined_over_greedy"] for r in ok])
    eg = np.array([r["executed_gain_refined_over_greedy"] for r in ok])
    diff = [k for k in range(len(ok)) if ok[k] not in same]
    out["predicted_vs_executed_gain"] = {
        "mean_predicted_s": float(pg.mean()), "mean_executed_s": float(eg.mean()),
        "n_predicted_better_executed_worse": int(sum(1 for k in diff if eg[k] < 0)),
        "correlation": float(np.corrcoef(pg[diff], eg[diff])[0, 1]) if len(diff) > 2 else None,
    }
    bins = [(0, 45), (45, 90), (90, 135), (135, 181)]
    turn = np.degrees([_turn_angle(scenarios[r["index"]]) for r in ok])
    imp = np.array([r["improvement_refined_over_greedy"] for r in ok])
    out["by_turn_angle"] = [
        {"turn_deg": [lo, min(hi, 180)], "n": int(((turn >= lo) & (turn < hi)).sum()),
         "mean_improvement": float(imp[(turn >= lo) & (turn < hi)].mean())
         if ((turn >= lo) & (turn < hi)).any() else None,
         "n_same_choice": int(sum(1 for k, r in enumerate(ok) if lo <= turn[k] < hi and
                                  r in same))}
        for lo, hi in bins]
    return out


def _predicted_sum(models, sc, start, phig, vtrag):
    pa, pd = soccer.chain_params(start, (sc.ball.x, sc.ball.y),
                                         (sc.goal.x, sc.goal.y, sc.goal.phi), phig, vtrag)
    return models.duration("approachBall", pa) + models.duration("dribbleBall", pd)


def _all_ok(runs, i):
    return all(runs[(i, m)][0] is not None and runs[(i, m)][0]["success"] for m in MODES)


def _choices_differ(runs, i):
    g = episode_mod.free_values(runs[(i, "greedy")][0])
    r = episode_mod.free_values(runs[(i, "refined")][0])
    return abs(math.remainder(g["phig"] - r["phig"], 2 * math.pi)) > math.radians(1.0) or \
        abs(g["vtrag"] - r["vtrag"]) > 0.01


def _figure_episode(runs, n, chosen=None):
    """The episode the figures show: `chosen`, else, among the episodes where every mode
    succeeded and greedy and refined chose differently (elsewhere the two paths are one),
    the one with the median improvement of refined over greedy: typical, not the best."""
    ok = [i for i in range(n) if _all_ok(runs, i)]
    if chosen is not None:
        if chosen not in ok:
            raise RuntimeError(f"--figure-episode {chosen}: not an episode in which every "
                               "mode succeeded")
        return chosen
    if not ok:
        return None
    ok = [i for i in ok if _choices_differ(runs, i)] or ok

    def imp(i):
        g = runs[(i, "greedy")][0]["total_executed_duration"]
        return (g - runs[(i, "refined")][0]["total_executed_duration"]) / g
    ranked = sorted(ok, key=lambda i: (imp(i), i))
    return ranked[(len(ranked) - 1) // 2]
