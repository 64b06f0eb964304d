"""`make demo`: the shipped soccer scenarios, each executed with the default, greedy and
refined parameters; one table of executed times and the choices made."""
import json
from pathlib import Path

from seamless import native
from seamless.domain import scenario
from seamless.paths import BUILD, SCENARIOS
from seamless.run import episode
from seamless.run.session import Session
from seamless.study.stats import paired_stats

MODES = native.mode_names()   # default, greedy, refined


def run(paths=None, json_out=False, modes=MODES, robots=None):
    """robots: play every scenario with each of these robots in turn (None: with each
    file's robot_type)."""
    files = [Path(p) for p in paths] if paths else sorted((SCENARIOS / "soccer").glob("*.json"))
    scenarios = [scenario.load(f, robot=r) for r in (robots or [None]) for f in files]
    out_dir = BUILD / "demo"
    out_dir.mkdir(parents=True, exist_ok=True)
    results = []
    robots = list(dict.fromkeys(sc.robot_type for sc in scenarios))
    for r in robots:     # one simulator and runtime per robot, one after the other
        with Session(robot=r) as session:
            for sc in (sc for sc in scenarios if sc.robot_type == r):
                for mode in modes:
                    results.append(episode.run(
                        session, sc, mode=mode,
                        log_path=out_dir / f"{sc.name}.{r}.{mode}.lcmlog"))
    if json_out:
        print(json.dumps(results, indent=2))
    else:
        print(table(results))
        print(summary(results))
        for line in not_refined(results):
            print(line)
        print(f"\nexecution events logged in {out_dir}/<scenario>.<robot>.<mode>.lcmlog")
    return 0 if all(r["success"] for r in results) else 1


def table(results):
    names = []
    for r in results:
        for a in r["actions"]:
            if a["name"] not in names:
                names.append(a["name"])
    head = (f"{'scenario':<20}{'robot':<8}{'mode':<9}" + "".join(f"{n:>14}" for n in names) +
            f"{'total':>10}{'phig':>8}{'vtrag':>7}{'refine':>9}{'ball error':>12}  success")
    lines = [head, "-" * len(head)]
    for r in results:
        by_name = {a["name"]: a["executed_duration"] for a in r["actions"]}
        cells = "".join(f"{by_name[n]:>12.2f} s" if n in by_name else f"{'-':>14}"
                        for n in names)
        err = r["ball_goal_error"]
        free = episode.free_values(r)
        phig, vtrag = free.get("phig"), free.get("vtrag")
        wall = r["refinement_wall_time"]
        lines.append(
            f"{r['scenario']:<20}{r.get('robot', '-'):<8}{r['mode']:<9}{cells}"
            f"{r['total_executed_duration']:>8.2f} s"
            f"{'-' if phig is None else f'{phig:.2f}':>8}"
            f"{'-' if vtrag is None else f'{vtrag:.2f}':>7}"
            f"{'-' if wall is None else f'{wall * 1e3:.1f} ms':>9}"
            f"{'-' if err is None else f'{err:.2f} m':>12}  "
            f"{'yes' if r['success'] else 'NO'}")
    return "\n".join(lines)


def not_refined(results):
    """One line per robot and mode whose refinement did not run in some scenario, and why
    (the episodes' refinement_summary): else the table's equal times say nothing."""
    seen = {}
    for r in results:
        why = r.get("refinement_summary")
        if any(a["refinement"]["outcome"] in ("did_not_run", "no_report")
               for a in r["actions"]):
            seen.setdefault((r.get("robot"), r["mode"]), (r["scenario"], why))
    return [f"{robot}, {mode} (e.g. {name}): {why}" for (robot, mode), (name, why)
            in seen.items()]


def summary(results):
    """Per robot, the mean executed time per mode and refined's improvement over the others,
    on the scenarios where every mode succeeded."""
    by = {}
    for r in results:
        by.setdefault(r.get("robot"), {}).setdefault(r["scenario"], {})[r["mode"]] = r
    lines = []
    for robot, scenarios in by.items():
        ok = [m for m in scenarios.values() if all(k in m and m[k]["success"] for k in MODES)]
        if not ok:
            continue
        times = {k: [m[k]["total_executed_duration"] for m in ok] for k in MODES}
        vs = {base: paired_stats(times[base], times["refined"]) for base in ("greedy", "default")}
        parts = ", ".join(f"{k} {sum(times[k]) / len(ok):.2f} s" for k in MODES)
        lines.append(f"\n{robot}: mean over {len(ok)} scenarios: {parts}; refined is "
                     f"{100 * vs['greedy']['mean_improvement']:.1f} % faster than greedy and "
                     f"{100 * vs['default']['mean_improvement']:.1f} % faster than default "
                     f"(mean of per-scenario improvements)")
    return "".join(lines)
