"""Command line of seamless: `seamless --help` lists the verbs, `seamless VERB --help` each."""
import argparse
import json
import math
import os
import sys
from pathlib import Path

from seamless.domain.scenario import ScenarioError
from seamless.domain.soccer import DEFAULT_ROBOT, ROBOTS
from seamless.run import netns

ROBOT_NAMES = list(ROBOTS)

INT64_MAX = 2**63 - 1   # sr_runtime's --refine-evals, --refine-deadline-us: int64 counts >= 1
                        # (parse_count in runtime/src/bridge/main.c)


def _integer(lo, hi=None):
    """argparse type: an integer in [lo, hi] (hi None: no upper bound)."""
    what = f"an integer >= {lo}" if hi is None else f"an integer in [{lo}, {hi}]"

    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if v < lo or (hi is not None and v > hi):
            raise argparse.ArgumentTypeError(f"{v} is out of range: expected {what}")
        return v
    return parse


def _positive_seconds(text):
    """argparse type: a finite number of seconds > 0."""
    try:
        v = float(text)
    except ValueError:
        v = None
    if v is None or not math.isfinite(v) or v <= 0:
        raise argparse.ArgumentTypeError(f"expected a finite number of seconds > 0, got "
                                         f"{text!r}")
    return v


def _cmd_episode(args):
    from seamless.domain import scenario
    from seamless.run import episode
    from seamless.run.session import Session
    sc = scenario.load(args.scenario, robot=args.robot)  # validated before any process starts
    again = netns.reexec_inside()
    if again is not None:
        return again
    log = Path(args.log) if args.log else None
    if log is not None:
        log.parent.mkdir(parents=True, exist_ok=True)
    with Session(runtime_args=episode.runtime_args(sc), robot=sc.robot_type) as session:
        result = episode.run(session, sc, mode=args.mode, log_path=log)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        for a in result["actions"]:
            text = a.get("status_text") or ""
            why = "" if a["status"] == "SR_OK" else ": " + text.partition(": ")[2]
            print(f"{a['name']:<14} {a['executed_duration']:7.2f} s  {a['status']}{why}")
            if args.mode != "default":
                print(f"  refinement ({args.mode}, action {a['index']}): "
                      f"{episode.refinement_words(a['refinement'])}")
        print(f"{'total':<14} {result['total_executed_duration']:7.2f} s  "
              f"{'success' if result['success'] else 'FAILED'}")
        if result["refinement_summary"] is not None:
            print(result["refinement_summary"])
    return 0 if result["success"] else 1


def _cmd_demo(args):
    from seamless.study import demo
    again = netns.reexec_inside()
    if again is not None:
        return again
    return demo.run(args.scenarios, json_out=args.json, robots=args.robot)


def _cmd_faults(args):
    from seamless.study import faults
    again = netns.reexec_inside()
    if again is not None:
        return again
    faults.main(out=args.out, quick=args.quick)
    return 0


def _cmd_babble(args):
    from seamless.learn import babble
    if args.external is None:   # simulators here: in a private network namespace
        again = netns.reexec_inside()
        if again is not None:
            return again
    s = babble.run(args.action, args.n, args.seed, args.out, jobs=args.jobs,
                   until_stable=args.until_stable, progress=not args.json,
                   external_url=args.external, robot=args.robot)
    curve_png = Path(args.curve) if args.curve else Path(args.out).with_suffix(".curve.png")
    if s["learning_curve"]:
        babble.plot_curve(s["learning_curve"], args.action, curve_png)
        s["learning_curve_png"] = str(curve_png)
    if args.json:
        print(json.dumps(s, indent=2))
    else:
        print(f"{s['episodes']} episodes in {s['wall_time_s']:.1f} s wall ({s['jobs']} "
              f"simulators), {s['rows']} {args.robot} {args.action} rows, {s['failed']} failed"
              f"{', stopped early: the test error stabilised' if s['stopped_early'] else ''}")
        print("learning curve (n, test MAE):")
        for n, mae in s["learning_curve"]:
            print(f"  {n:5d}  {mae:.3f} s")
        if s["learning_curve"]:
            print(f"plotted in {curve_png}")
        print(f"log: {s['log']}")
    return 0


def _cmd_babble_all(args):
    from seamless.learn import models
    actions = [b.action for b in models.SHIPPED]
    for a in args.action or ():
        if a not in actions:
            print(f"seamless: babble-all: --action: {a!r} is not one of {', '.join(actions)}",
                  file=sys.stderr)
            return 2
    again = netns.reexec_inside()
    if again is not None:
        return again
    for s in models.babble_all(jobs=args.jobs, only=args.action, robot=args.robot):
        print(f"{s.get('robot') or s['domain']} {s['action']}: {s['episodes']} episodes in "
              f"{s['wall_time_s']:.1f} s wall "
              f"({s['jobs']} simulators), {s['rows']} rows, {s['failed']} failed -> {s['log']}")
    return 0


def _cmd_train(args):
    from seamless.learn import models
    figures, reports, stale = models.train_all(check=args.check, planned=args.planned)
    if args.robot:       # every model is trained (the generated C holds them all); shown: one
        figures = [f for f in figures if f.get("robot") == args.robot]
        reports = {k: v for k, v in reports.items() if k.startswith(args.robot + "_")}
    for action, report in reports.items():
        for line in report.lines():
            print(f"{action}: {line}", file=sys.stderr)
    if args.json:
        print(json.dumps(figures, indent=2))
    else:
        print(models.table(figures))
    if args.check:
        for name in stale:
            print(f"{models.MODEL_DIR / name}: differs from what the committed logs generate: "
                  "run `make models` (or `seamless train` after babbling)", file=sys.stderr)
        return 1 if stale else 0
    return 0


def _cmd_models(args):
    from seamless.learn import models
    figures = [f for f in models.manifest()
               if args.robot is None or f.get("robot") == args.robot]
    if args.json:
        keys = ("robot", "action", "n", "gathering_wall_time_s", "test_mae_s", "leaves")
        print(json.dumps([{k: f.get(k) for k in keys} for f in figures], indent=2))
    else:
        print(models.table(figures))
    return 0


def _cmd_experiment(args):
    from seamless.domain import soccer
    from seamless.study import experiment
    if args.domain == "arm":
        from seamless.study import arm_experiment
        again = netns.reexec_inside()
        if again is not None:
            return again
        res = arm_experiment.run(args.out or "build/experiment/arm",
                                 figures=not args.no_figures, progress=not args.json)
        if args.json:
            print(json.dumps({k: v for k, v in res.items() if k != "runs"}, indent=2))
        else:
            print(arm_experiment.text_report(res))
        return 0
    v_lo, v_hi = soccer.DRIBBLE_ENTRY_SPEED
    try:
        speeds = tuple(float(v) for v in args.oracle_speeds.split(",")) \
            if args.oracle_speeds else experiment.ORACLE_SPEEDS
    except ValueError:
        speeds = ()
    if args.episodes < 1 or args.oracle < 0 or args.oracle_angles < 1 or \
            args.oracle_rounds < 0 or not speeds or \
            any(not v_lo <= v <= v_hi for v in speeds) or \
            (args.sensor_noise is not None and not 0.0 <= args.sensor_noise <= 0.5):
        print("seamless: experiment: --episodes >= 1, --oracle >= 0, --oracle-angles >= 1, "
              f"--oracle-rounds >= 0, --oracle-speeds in [{v_lo:g}, {v_hi:g}], "
              "--sensor-noise in [0, 0.5]", file=sys.stderr)
        return 2
    again = netns.reexec_inside()
    if again is not None:
        return again
    res = experiment.run(
        domain=args.domain, episodes=args.episodes, seed=args.seed, out=args.out,
        oracle=args.oracle, profile=args.profile, jobs=args.jobs,
        figures=not args.no_figures, figure_episode=args.figure_episode,
        oracle_angles=args.oracle_angles, oracle_speeds=speeds,
        oracle_rounds=args.oracle_rounds, sensor_noise=args.sensor_noise, robot=args.robot,
        refine_evals=args.refine_evals, refine_deadline_us=args.refine_deadline_us,
        progress=None if args.json else (lambda m: print(m, file=sys.stderr, flush=True)))
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(experiment.text_report(res))
    return 0


def _cmd_plan(args):
    from seamless.domain import scenario
    from seamless.plan import anchoring, bindings, node as plan_node, pddl, planner
    try:
        sc = scenario.load(args.scenario) if args.scenario else None
        belief, symbols = anchoring.task_world(
            args.problem, None if sc is None else (sc.goal.x, sc.goal.y, sc.goal.phi),
            args.world)
        if sc is not None:
            belief = anchoring.Belief.from_scenario(sc)
        res = plan_node.make_plan(args.domain, args.problem, belief, symbols,
                                  timeout=args.timeout)
    except planner.UnsolvableError as exc:
        print(f"seamless: {exc}", file=sys.stderr)
        return 3
    except (pddl.PddlError, anchoring.AnchoringError, bindings.BindingError,
            planner.PlannerError) as exc:
        print(f"seamless: {exc}", file=sys.stderr)
        return 2
    for o in res.anchored.overrides:
        print(f"seamless: warning: {args.problem}: {o}", file=sys.stderr)
    out = plan_node.to_json(res)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print("\n".join(out["plan"]))
        for lk in out["causal_links"]:
            print(f"  {lk['producer']} --{lk['condition']}--> {lk['consumer']}   "
                  f"{lk['consumer_precondition']}")
        for f in out["free_parameters"]:
            print(f"  free id {f['id']}: [{f['range'][0]:g}, {f['range'][1]:g}]")
        if "executable_chain_error" in out:
            e = out["executable_chain_error"]
            print(f"  not executable here: {e['status']}: {e['message']}")
    return 0


def _cmd_bindings(args):
    from seamless.plan import bindings, pddl
    try:
        names, stale = bindings.generate(check=args.check)
    except (bindings.BindingError, pddl.PddlError) as exc:
        print(f"seamless: {exc}", file=sys.stderr)
        return 2
    if args.check:
        if stale:
            print("seamless: runtime/bindings/ is not what offline/domains/*/bindings.json "
                  f"generate: {', '.join(stale)} (run seamless bindings)", file=sys.stderr)
            return 1
        print(f"check-bindings: ok, runtime/bindings/ ({len(names)} files) is what the "
              "binding tables generate")
        return 0
    print(f"wrote runtime/bindings/: {', '.join(names)}")
    return 0


def _cmd_soak(args):
    import os
    import signal
    import subprocess
    from seamless.study import soak
    if args.out:   # checked before anything starts: no traceback at the end of a long run
        out = Path(args.out)
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            if out.is_dir() or not os.access(out.parent, os.W_OK):
                raise OSError(f"{out} is a directory or not writable")
        except OSError as exc:
            print(f"seamless: soak: --out: {exc}", file=sys.stderr)
            return 2
    if not netns.inside():
        # As reexec_inside, but forwarding SIGTERM to the child (SIGINT from a terminal
        # reaches both): the soak stops its load workers and its session, and reports.
        argv = list(sys.argv)
        if argv[0].endswith("__main__.py"):
            argv[0:1] = ["-m", "seamless"]
        env = dict(os.environ, **{netns.ENV_FLAG: "1"})
        child = subprocess.Popen(netns.command([sys.executable, *argv]), env=env)

        def forward(signum, frame):
            if child.poll() is None:
                child.send_signal(signum)
        old = {s: signal.signal(s, forward) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            # The child bounds itself by --time-limit; this wait is a backstop.
            try:
                return child.wait(timeout=args.time_limit + 300.0)
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()
                print(f"seamless: soak: the run passed its time limit ({args.time_limit:g} s) "
                      "by 300 s and was killed", file=sys.stderr)
                return 1
        finally:
            for s, h in old.items():
                signal.signal(s, h)
    res = soak.run(episodes=args.episodes, seed=args.seed, load=args.load,
                   time_limit=args.time_limit, scenarios=args.scenarios,
                   sample_every=args.sample_every,
                   progress=lambda m: print(m, file=sys.stderr, flush=True))
    print(soak.text_report(res))
    if args.out:
        try:
            with open(args.out, "w") as f:
                json.dump(res, f, indent=2)
                f.write("\n")
        except OSError as exc:
            print(f"seamless: soak: --out: {exc}", file=sys.stderr)
            return 1
        print(f"report: {args.out}")
    stopped = res["stopped_early"] or ""
    if stopped.endswith("received"):
        return 130
    return 1 if res["false_failures"] or (stopped and "time limit" not in stopped) else 0


def _parser():
    p = argparse.ArgumentParser(prog="seamless", description=(
        "seamless: subgoal refinement for robot action chains. Every verb that talks LCM "
        "runs in a private network namespace of its own."))
    verbs = p.add_subparsers(dest="verb", required=True, metavar="VERB")

    e = verbs.add_parser("episode", help="run one scenario file (simulator + runtime over LCM)")
    e.add_argument("scenario", help="scenario JSON file")
    e.add_argument("--mode", choices=["default", "greedy", "refined"], default="default",
                   help="how free parameters are filled: default (a naive controller), greedy "
                   "(each action for itself), refined (for the whole chain)")
    e.add_argument("--json", action="store_true", help="print the episode as JSON")
    e.add_argument("--log", help="write the execution events to this LCM log file")
    e.add_argument("--robot", choices=ROBOT_NAMES, help="play the scenario with this robot "
                   "(default: the file's robot_type, else roller)")
    e.set_defaults(func=_cmd_episode)

    d = verbs.add_parser("demo", help="run the shipped soccer scenarios and print a table")
    d.add_argument("scenarios", nargs="*", help="scenario files (default: scenarios/soccer)")
    d.add_argument("--json", action="store_true", help="print the results as JSON")
    d.add_argument("--robot", choices=ROBOT_NAMES, action="append",
                   help="play every scenario with this robot (repeatable: with each in turn; "
                   "default: each file's robot_type)")
    d.set_defaults(func=_cmd_demo)

    fl = verbs.add_parser("faults", help="the fault table: episodes under lost and delayed "
                          "messages, killed processes, floods and garbage (docs/faults.md)")
    fl.add_argument("--out", help="write the report as JSON to this file")
    fl.add_argument("--quick", action="store_true",
                    help="fewer episodes per row (a smoke test of the harness)")
    fl.set_defaults(func=_cmd_faults)

    b = verbs.add_parser("babble", help="execute an action for random parameters and log it")
    b.add_argument("--domain", choices=["soccer"], default="soccer")
    b.add_argument("--action", required=True, choices=["approachBall", "dribbleBall"],
                   help="the action to babble (dribbleBall runs after an approachBall)")
    b.add_argument("-n", type=_integer(1), required=True, help="episodes (at most, with "
                   "--until-stable)")
    b.add_argument("--seed", type=int, default=0)
    b.add_argument("--out", required=True, help="LCM log of the execution events")
    b.add_argument("--jobs", type=_integer(1),
                   help="parallel simulator instances, >= 1 (default: cores)")
    b.add_argument("--external", metavar="LCM_URL",
                   help="babble a robot whose runtime and plant already run on this LCM "
                   "network (nothing is started, no private namespace)")
    b.add_argument("--until-stable", action="store_true",
                   help="stop once the test MAE of a model trained on the data stabilises")
    b.add_argument("--curve", help="PNG of the learning curve (default: next to --out)")
    b.add_argument("--json", action="store_true", help="print the summary as JSON")
    b.add_argument("--robot", choices=ROBOT_NAMES, default=DEFAULT_ROBOT,
                   help=f"the soccer robot babbled (default {DEFAULT_ROBOT})")
    b.set_defaults(func=_cmd_babble)

    ba = verbs.add_parser("babble-all", help="babble every shipped model's action into "
                          "runtime/models/data/ (make models)")
    ba.add_argument("--jobs", type=_integer(1),
                    help="parallel simulator instances, >= 1 (default: cores)")
    ba.add_argument("--action", action="append", help="only this action (repeatable; the "
                    "other logs stay as they are)")
    ba.add_argument("--robot", choices=ROBOT_NAMES, help="only this robot's soccer models "
                    "(the arm's and the other robot's logs stay as they are)")
    ba.set_defaults(func=_cmd_babble_all)

    t = verbs.add_parser("train", help="train the shipped models from their logs and "
                         "generate the C (runtime/models/)")
    t.add_argument("--check", action="store_true", help="only check that the committed C is "
                   "what the committed logs generate")
    t.add_argument("--planned", action="store_true", help="also offer the soccer actions' "
                   "planned transforms (the controller's own time estimate as a feature) to "
                   "the cross-validated choice: more accurate models, predictions about 20 "
                   "times slower; not the shipped models (docs/refinement.md)")
    t.add_argument("--json", action="store_true")
    t.add_argument("--robot", choices=ROBOT_NAMES, help="show only this robot's models (all "
                   "are trained: the generated C holds every robot's)")
    t.set_defaults(func=_cmd_train)

    m = verbs.add_parser("models", help="the shipped models' figures, beside the paper's")
    m.add_argument("--json", action="store_true")
    m.add_argument("--robot", choices=ROBOT_NAMES, help="only this robot's models")
    m.set_defaults(func=_cmd_models)

    pl = verbs.add_parser("plan", help="plan a PDDL problem: the abstract plan, its causal "
                          "links, and the executable chain with its free ranges")
    pl.add_argument("domain", help="DOMAIN.pddl (its bindings.json sits next to it)")
    pl.add_argument("problem", help="PROBLEM.pddl")
    pl.add_argument("--world", help="symbol coordinates and belief state (default: "
                    "PROBLEM.world.json next to the problem)")
    pl.add_argument("--scenario", help="take the belief state (robot, ball) and the goal "
                    "pose from this scenario file")
    pl.add_argument("--timeout", type=_positive_seconds, default=10.0,
                    help="planner time limit [s], > 0 (default 10)")
    pl.add_argument("--json", action="store_true", help="print the result as JSON")
    pl.set_defaults(func=_cmd_plan)

    bi = verbs.add_parser("bindings", help="generate runtime/bindings/ from the binding "
                          "tables offline/domains/*/bindings.json")
    bi.add_argument("--check", action="store_true", help="only check that the committed C "
                    "is what the tables generate")
    bi.set_defaults(func=_cmd_bindings)

    x = verbs.add_parser("experiment", help="Table II: greedy against refined (and default) "
                         "on random scenarios, an oracle, Figures 1 and 3; --domain arm: "
                         "every letter, Figure 6")
    x.add_argument("--domain", choices=["soccer", "arm"], default="soccer",
                   help="soccer: random scenarios; arm: every letter of the stroke font "
                   "(A-Z), zero velocities at the way-points against refinement")
    x.add_argument("--episodes", type=int, default=100, help="random scenarios (default 100)")
    x.add_argument("--seed", type=int, default=1, help="seed of the scenario generator")
    x.add_argument("--out", help="output directory (default build/experiment/PROFILE): "
                   "scenarios/NNN.json, result.json, figure1.png, figure3.png")
    x.add_argument("--oracle", type=int, default=10, metavar="K",
                   help="simulate candidate free values for the first K episodes in which "
                   "every mode succeeded (default 10; 0: none)")
    x.add_argument("--oracle-angles", type=int, default=36,
                   help="the oracle's grid over phig (default 36, every 10 degrees)")
    x.add_argument("--oracle-speeds", help="the oracle grid's arrival speeds, comma "
                   "separated (default 0.15,0.3)")
    x.add_argument("--oracle-rounds", type=int, default=8,
                   help="compass-search rounds after the grid (default 8)")
    x.add_argument("--profile", choices=["clean", "perturbed"], default="clean",
                   help="the plant: nominal, or perturbed (noise, delay, slip, friction) "
                   "with the models trained on the nominal one")
    x.add_argument("--sensor-noise", type=float, metavar="SIGMA",
                   help="override the profile's pose noise [m, rad] (e.g. to measure the "
                   "runtime's sensitivity to it)")
    x.add_argument("--refine-evals", type=_integer(1, INT64_MAX), metavar="N",
                   help="the runtime's refinement budget in evaluations, 1 to 2^63 - 1 "
                   "(default: its own, 3000)")
    x.add_argument("--refine-deadline-us", type=_integer(1, INT64_MAX), metavar="N",
                   help="the runtime's refinement deadline [us], 1 to 2^63 - 1 (default: its "
                   "own, 5000)")
    x.add_argument("--jobs", type=_integer(1),
                   help="parallel simulator instances, >= 1 (default: cores)")
    x.add_argument("--figure-episode", type=int, help="the episode of the figures (default: "
                   "of those where greedy and refined chose differently, the one with the "
                   "median improvement)")
    x.add_argument("--no-figures", action="store_true", help="skip the figures")
    x.add_argument("--json", action="store_true", help="print the results as JSON")
    x.add_argument("--robot", choices=ROBOT_NAMES, default=DEFAULT_ROBOT,
                   help=f"soccer: the robot (default {DEFAULT_ROBOT}; guide: the paper's)")
    x.set_defaults(func=_cmd_experiment)

    sk = verbs.add_parser("soak", help="many lock-step soccer episodes in all three modes "
                          "through one simulator and one runtime, with both cores loaded: "
                          "failures, false failures (a repeat that differs from its "
                          "scenario's first run) and the processes' RSS over time")
    sk.add_argument("--episodes", type=_integer(1), default=10_000,
                    help="episodes, >= 1 (default 10000)")
    sk.add_argument("--scenarios", type=_integer(1), default=50,
                    help="distinct scenarios cycled with the three modes, >= 1 (default 50)")
    sk.add_argument("--seed", type=_integer(0), default=1,
                    help="seed of the scenario generator, >= 0 (its own stream; default 1)")
    sk.add_argument("--load", action=argparse.BooleanOptionalAction, default=True,
                    help="load every core with a busy-loop worker during the run "
                    "(default: --load)")
    sk.add_argument("--sample-every", type=_integer(1), default=100, metavar="K",
                    help="sample the RSS every K episodes, >= 1 (default 100)")
    sk.add_argument("--time-limit", type=_positive_seconds, default=6 * 3600.0, metavar="S",
                    help="bound on the whole run [s wall], > 0 (default 21600); the "
                    "episodes not run by then are reported")
    sk.add_argument("--out", metavar="FILE", help="write the JSON report here")
    sk.set_defaults(func=_cmd_soak)
    return p


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        rc = args.func(args)
        sys.stdout.flush()   # a closed pipe is seen here, not as the interpreter exits
        return rc
    except ScenarioError as exc:
        print(f"seamless: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:
        print(f"seamless: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # The reader went away (`seamless ... | head`): nothing more to say to it, and no
        # traceback as the interpreter flushes stdout at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
