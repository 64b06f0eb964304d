"""The abstract planner: Fast Downward (from the up-fast-downward wheel) run as a separate process.

Fast Downward is GPL-3.0; seamless is Apache-2.0. So it is never imported: this module only
locates the wheel's files (importlib.util.find_spec does not execute the package) and runs the
wheel's driver script `fast-downward.py` in a child process, with its output files (output.sas,
sas_plan) in a temporary directory of its own. Our own PDDL reader (pddl.py) checks both files
first, so a syntax error names the file and the line, and the returned plan is checked by
simulation against the same files.

Search configuration: A* with the LM-cut heuristic, `astar(lmcut())`: optimal for the unit-cost
domains here, so the plan is a shortest chain of actions (each action boundary is a transition
the subgoal refinement must make smooth), deterministic, and as fast as `lama-first` on these
tasks (the 0.1 s of a run is mostly process start and translation). See docs/planning.md.

    python -m seamless.plan.planner DOMAIN.pddl PROBLEM.pddl     print the plan
    python -m seamless.plan.planner --bench [--runs 5]           time every shipped problem
"""
import argparse
import importlib.util
import math
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from seamless.paths import DOMAINS
from seamless.plan import pddl
from seamless.plan.pddl import PddlError, PlanError, Step  # noqa: F401  (re-exported for callers)

SEARCH = "astar(lmcut())"

# Exit codes of the Fast Downward driver (driver/returncodes.py of the wheel).
_UNSOLVABLE = {10: "the translator proved the goal unreachable",
               11: "the search proved that no plan exists"}
_OUT_OF_TIME = {21, 23}


class PlannerError(RuntimeError):
    """The planner failed (missing, crashed, or printed a plan we cannot read)."""


class UnsolvableError(PlannerError):
    """The problem has no plan: the planner proved that the goal cannot be reached."""


class PlannerTimeout(PlannerError):
    """The planner did not finish within the time limit; it has been killed."""


def fast_downward_driver():
    """Path of the wheel's `fast-downward.py` driver (the package itself is not imported)."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        raise PlannerError("Fast Downward is not installed: pip install -r requirements.txt "
                           "(up-fast-downward)")
    driver = Path(list(spec.submodule_search_locations)[0]) / "downward" / "fast-downward.py"
    binary = driver.parent / "builds" / "release" / "bin" / "downward"
    if not driver.is_file() or not os.access(binary, os.X_OK):
        raise PlannerError(f"Fast Downward driver or binary missing under {driver.parent}")
    return driver


def _read_plan(text, problem, plan_file):
    steps = []
    for n, line in enumerate(text.splitlines(), start=1):
        line = line.strip()
        if not line or line.startswith(";"):
            continue
        if not (line.startswith("(") and line.endswith(")")):
            raise PlannerError(f"{plan_file}:{n}: expected (action args ...), found {line!r}")
        name, *args = line[1:-1].split()
        try:
            steps.append(pddl.ground(problem, (name, tuple(args))).step)
        except PlanError as e:
            raise PlannerError(f"the planner's plan does not fit the domain: {e}") from None
    return steps


def plan(domain_path, problem_path, timeout=10.0, source=None):
    """A total-order plan for the problem: a list of Step(name, args), names spelled as in the
    PDDL files. Raises PddlError (file:line: expected ...), UnsolvableError, PlannerTimeout
    (after killing the planner) or PlannerError. source: the file the planner's messages
    name (default problem_path; the planner node plans a temporary anchored copy of the
    user's problem and names the user's file)."""
    domain_path, problem_path = Path(domain_path).resolve(), Path(problem_path).resolve()
    name = problem_path if source is None else source
    problem = pddl.load_problem(problem_path, pddl.load_domain(domain_path))
    driver = fast_downward_driver()
    with tempfile.TemporaryDirectory(prefix="seamless-fd-") as tmp:
        plan_file = Path(tmp) / "sas_plan"
        cmd = [sys.executable, str(driver),
               "--overall-time-limit", str(max(1, math.ceil(timeout))),   # CPU time, per part
               "--plan-file", str(plan_file), "--sas-file", str(Path(tmp) / "output.sas"),
               str(domain_path), str(problem_path), "--search", SEARCH]
        env = dict(os.environ, PYTHONHASHSEED="0")   # the translator iterates over sets
        proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, start_new_session=True)
        try:
            out, _ = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)    # the driver and its search child
            proc.communicate()
            raise PlannerTimeout(f"Fast Downward gave no plan for {name} within "
                                 f"{timeout:g} s (killed)") from None
        code = proc.returncode
        if code in _UNSOLVABLE:
            raise UnsolvableError(f"{name}: unsolvable: {_UNSOLVABLE[code]} "
                                  f"(Fast Downward exit code {code})")
        if code in _OUT_OF_TIME:
            raise PlannerTimeout(f"Fast Downward ran out of time on {name} "
                                 f"(exit code {code})")
        if code != 0 or not plan_file.exists():
            tail = "\n".join(out.splitlines()[-15:])
            raise PlannerError(f"Fast Downward failed on {name} (exit code {code}):\n"
                               f"{tail}")
        steps = _read_plan(plan_file.read_text(), problem, plan_file)
    try:
        pddl.check_plan(problem, steps)
    except PlanError as e:
        raise PlannerError(f"the planner's plan for {name} is not valid: {e}") from None
    return steps


def shipped_problems():
    """[(domain_path, problem_path)] of every problem in offline/domains/, sorted."""
    out = []
    for d in sorted(DOMAINS.iterdir()):
        dom = d / "domain.pddl"
        if dom.is_file():
            out.extend((dom, p) for p in sorted(d.glob("*.pddl")) if p.name != "domain.pddl")
    return out


def bench(runs=5, out=sys.stdout):
    """Median wall-clock planning time (files to checked plan) of every shipped problem."""
    print(f"planner: Fast Downward --search {SEARCH!r}, median of {runs} runs", file=out)
    rows = []
    for dom, prob in shipped_problems():
        times, steps = [], None
        for _ in range(runs):
            t0 = time.perf_counter()
            steps = plan(dom, prob)
            times.append(time.perf_counter() - t0)
        med = statistics.median(times)
        rows.append((dom.parent.name, prob.stem, len(steps), med))
        print(f"{dom.parent.name:<8} {prob.stem:<12} {len(steps):2d} steps  median "
              f"{med * 1000:6.0f} ms  (min {min(times) * 1000:.0f}, max "
              f"{max(times) * 1000:.0f})", file=out)
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m seamless.plan.planner",
                                 description="Run Fast Downward on a PDDL domain and problem.")
    ap.add_argument("domain", nargs="?", help="domain.pddl")
    ap.add_argument("problem", nargs="?", help="problem.pddl")
    ap.add_argument("--timeout", type=float, default=10.0, help="seconds (default 10)")
    ap.add_argument("--bench", action="store_true",
                    help="time every problem in offline/domains/ and print the medians")
    ap.add_argument("--runs", type=int, default=5, help="runs per problem for --bench")
    args = ap.parse_args(argv)
    if args.bench and args.runs < 1:
        ap.error(f"argument --runs: expected an integer >= 1, got {args.runs}")
    if args.bench:
        bench(args.runs)
        return 0
    if not (args.domain and args.problem):
        ap.error("give DOMAIN and PROBLEM, or --bench")
    if not (math.isfinite(args.timeout) and args.timeout > 0):
        ap.error(f"argument --timeout: expected a finite number of seconds > 0, got "
                 f"{args.timeout:g}")
    # The exit codes of `seamless plan`: 3 unsolvable, 2 bad input or planner failure.
    try:
        steps = plan(args.domain, args.problem, args.timeout)
    except (PddlError, PlannerError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 3 if isinstance(e, UnsolvableError) else 2
    for k, s in enumerate(steps, start=1):
        print(f"{k}: {s}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
