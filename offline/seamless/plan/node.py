"""The planner node: belief state -> anchoring -> Fast Downward -> causal links -> SR_PLAN.

It runs beside the runtime on the host, not in it (docs/design.md, "Processes"): it
allocates, and a plan takes about a tenth of a second. `make_plan` is the whole path for one belief state; `PlanNode` serves it
over LCM: at the first state of each new epoch, and whenever the runtime asks
(SR_PLAN_REQUEST: it rejected a plan or a chain failed), it anchors the latest state,
plans and publishes a plan_t on SR_PLAN. `seamless plan DOMAIN PROBLEM --json` prints the
same path without a robot (the belief from the problem's world file or a scenario).
"""
import math
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from seamless.native import import_lcm_types
from seamless.plan import anchoring, bindings, causal, pddl, planner


@dataclass
class PlanResult:
    domain: str
    problem: pddl.Problem       # the anchored one
    anchored: anchoring.Anchored
    steps: tuple                # pddl.Step
    causal: causal.CausalPlan
    table: bindings.Bindings
    symbol_names: tuple         # index -> object name
    msg_steps: tuple            # (op id, (symbol index, ...))
    msg_links: tuple            # (producer, consumer, rule id, ((param, lo, hi), ...))
    planning_time: float        # [s] anchoring + planner + links
    chain: list = None          # bindings.instantiate, or None (with chain_error)
    chain_error: bindings.InstantiationError = None


def _domain_dir(domain_path):
    return Path(domain_path).resolve().parent


def make_plan(domain_path, problem_path, belief, symbols, timeout=10.0):
    """Anchor `belief` (anchoring.Belief) and `symbols` into the problem, plan, derive the
    links and the message's steps and links. Raises PddlError, AnchoringError,
    planner.PlannerError (UnsolvableError, PlannerTimeout), BindingError."""
    t0 = time.monotonic()
    domain = pddl.load_domain(domain_path)
    task = pddl.load_problem(problem_path, domain)
    table = bindings.load_file(_domain_dir(domain_path) / "bindings.json", domain_path)
    anchored = anchoring.anchor(task, belief, symbols)
    with tempfile.TemporaryDirectory(prefix="seamless-anchored-") as tmp:
        p = Path(tmp) / f"{Path(problem_path).stem}.pddl"
        p.write_text(anchored.text)
        steps = planner.plan(domain_path, p, timeout=timeout,
                             source=f"{problem_path} (as anchored)")
    cp = causal.causal_plan(anchored.problem, steps)
    names = tuple(anchored.symbols)            # sorted
    if len(names) > bindings.MAX_SYMBOLS or len(steps) > bindings.MAX_STEPS:
        raise bindings.BindingError(f"the plan has {len(steps)} steps over {len(names)} "
                                    f"symbols; a plan_t holds {bindings.MAX_STEPS} and "
                                    f"{bindings.MAX_SYMBOLS}")
    msg_steps = tuple((table.operator(s.name).id,
                       tuple(names.index(a.lower()) for a in s.args))   # steps keep the
                      for s in steps)                                   # files' spelling
    msg_links = []
    for lk in cp.links:
        if lk.consumer > len(steps):
            continue                              # the goal's: nothing to execute
        g = cp.ground[lk.consumer - 1]
        op = table.operator(g.step.name)
        rule = table.link_rule(op.id, g.precondition.index(lk.condition))
        if rule is None:
            continue                              # a link with no numeric meaning
        ranges = ()
        if lk.producer > 0:
            args = msg_steps[lk.consumer - 1][1]
            ranges = tuple(
                (r.param,
                 r.lo + (anchored.symbols[names[args[r.arg]]][r.coord] if r.arg >= 0 else 0),
                 r.hi + (anchored.symbols[names[args[r.arg]]][r.coord] if r.arg >= 0 else 0))
                for r in rule.ranges)
        msg_links.append((lk.producer, lk.consumer, rule.id, ranges))
    if len(msg_links) > bindings.MAX_LINKS:
        raise bindings.BindingError(f"{len(msg_links)} links; a plan_t holds "
                                    f"{bindings.MAX_LINKS}")
    res = PlanResult(domain.name, anchored.problem, anchored, tuple(steps), cp, table, names,
                     msg_steps, tuple(msg_links), time.monotonic() - t0)
    symbols_kv = [(table.kinds.index(anchored.problem.objects[n]), anchored.symbols[n])
                  for n in names]
    try:
        res.chain = bindings.instantiate(table, symbols_kv, msg_steps, msg_links,
                                         (belief.x, belief.y, belief.phi, belief.v))
    except bindings.InstantiationError as e:
        res.chain_error = e
    return res


def plan_message(res, seq, epoch, mode):
    """The plan_t of a PlanResult."""
    sr = import_lcm_types()
    m = sr.plan_t()
    m.utime = int(time.time() * 1e6)
    m.seq, m.epoch, m.mode = seq, epoch, mode
    m.domain, m.abi = res.table.id, bindings.PLAN_ABI
    m.n_symbols = len(res.symbol_names)
    for i, n in enumerate(res.symbol_names):
        s = m.symbols[i]
        s.kind = res.table.kinds.index(res.problem.objects[n])
        s.coord = list(res.anchored.symbols[n])
    m.n_steps = len(res.msg_steps)
    for i, (op, args) in enumerate(res.msg_steps):
        st = m.steps[i]
        st.op, st.n_args = op, len(args)
        st.args = list(args) + [0] * (bindings.MAX_ARGS - len(args))
    m.n_links = len(res.msg_links)
    for i, (prod, cons, rule, ranges) in enumerate(res.msg_links):
        lk = m.links[i]
        lk.producer, lk.consumer, lk.precondition = prod, cons, rule
        lk.n_ranges = len(ranges)
        pad = bindings.MAX_RANGES - len(ranges)
        lk.param = [r[0] for r in ranges] + [0] * pad
        lk.lo = [float(r[1]) for r in ranges] + [0.0] * pad
        lk.hi = [float(r[2]) for r in ranges] + [0.0] * pad
    return m


def _num(v):
    return None if v is None or not math.isfinite(v) else round(v, 6)


def to_json(res):
    """The abstract plan, the causal links with their consumers' preconditions, and the
    executable chain with its free ranges."""
    t = res.table
    names = res.symbol_names
    out = {
        "domain": res.domain,
        "problem": res.problem.name,
        "planning_time": round(res.planning_time, 4),
        "symbols": {n: {"type": res.problem.objects[n],
                        **dict(zip(bindings.COORDS, map(_num, res.anchored.symbols[n])))}
                    for n in names},
        "init": sorted(str(a) for a in res.problem.init),
        "anchoring_overrides": [{"predicate": o.predicate, "problem": list(o.problem),
                                 "anchored": list(o.anchored)}
                                for o in res.anchored.overrides],
        "plan": [str(s) for s in res.steps],
        "causal_links": [],
        "orderings": [list(p) for p in res.causal.orderings],
    }
    for lk in res.causal.links:
        item = {"producer": lk.producer, "consumer": lk.consumer,
                "condition": str(lk.condition)}
        if lk.consumer <= len(res.steps):
            g = res.causal.ground[lk.consumer - 1]
            action = t.domain.actions[g.step.name.lower()]
            k = g.precondition.index(lk.condition)
            item["consumer_precondition"] = f"({action.name} ...): {action.precondition[k]}"
            rule = t.link_rule(t.operator(g.step.name).id, k)
            item["binding"] = None if rule is None else rule.id
        else:
            item["consumer_precondition"] = "goal"
            item["binding"] = None
        out["causal_links"].append(item)
    out["message_links"] = [
        {"producer": p, "consumer": c, "precondition": t.links[r].precondition,
         "ranges": {bindings.PARAMS[k]: [_num(lo), _num(hi)] for k, lo, hi in rs}}
        for p, c, r, rs in res.msg_links]
    chain = []
    if res.chain is not None:
        for (op_id, args), (atype, params) in zip(res.msg_steps, res.chain):
            op = t.operators[op_id]
            chain.append({
                "step": f"({op.name} {' '.join(names[a] for a in args)})",
                "action": op.controller,
                "params": {bindings.PARAMS[i]: (
                    {"id": p.id, "free": [_num(p.lo), _num(p.hi)]} if p.free else
                    {"id": p.id, "value": _num(p.value)}) for i, p in enumerate(params)}})
    out["executable_chain"] = chain
    out["free_parameters"] = sorted(
        {p.id: {"id": p.id, "range": [_num(p.lo), _num(p.hi)]}
         for _, params in (res.chain or []) for p in params if p.free}.values(),
        key=lambda d: d["id"])
    if res.chain_error is not None:
        e = res.chain_error
        out["executable_chain_error"] = {"status": e.status, "message": str(e),
                                         "step": e.step}
    return out



# ---------------------------------------------------------------- the node on LCM

class PlanNode:
    """Answers the runtime's plan requests for one task (domain, problem, world).

    A request for an epoch it has not planned yet, or one that says the runtime rejected or
    failed the node's plan, is planned from the request's belief state and answered on
    SR_PLAN. A repeated request for a plan already sent (UDP may have dropped it) gets the
    same plan again. At most `max_attempts` plans per epoch: a task the runtime keeps
    rejecting is reported, not replanned forever."""

    def __init__(self, lc, domain_path, problem_path, symbols, mode, suffix="",
                 timeout=10.0, max_attempts=3, log=None):
        self.sr = import_lcm_types()
        self.lc, self.suffix = lc, suffix
        self.domain_path, self.problem_path = domain_path, problem_path
        self.symbols, self.mode, self.timeout = symbols, mode, timeout
        self.max_attempts, self.log = max_attempts, log or (lambda s: None)
        self.sent = {}          # epoch -> (plan seq, encoded plan_t)
        self.attempts = {}      # epoch -> plans made
        self.n_requests = self.n_plans = self.n_failed = 0
        lc.subscribe("SR_PLAN_REQUEST" + suffix, self._on_request)

    def _on_request(self, channel, data):
        try:
            req = self.sr.plan_request_t.decode(data)
        except Exception:   # a malformed request is counted and dropped
            self.n_failed += 1
            self.log("plan node: a request failed to decode, dropped")
            return
        self.n_requests += 1
        sent = self.sent.get(req.epoch)
        if sent is not None and req.plan_seq != sent[0]:
            self.lc.publish("SR_PLAN" + self.suffix, sent[1])   # not received yet
            return
        if self.attempts.get(req.epoch, 0) >= self.max_attempts:
            return
        if sent is not None:
            self.log(f"plan node: epoch {req.epoch}: plan {req.plan_seq} ended with status "
                     f"{req.status} (step {req.step}, link {req.link}); replanning")
        self.attempts[req.epoch] = n = self.attempts.get(req.epoch, 0) + 1
        belief = anchoring.Belief.from_state(req.state)
        try:
            res = make_plan(self.domain_path, self.problem_path, belief, self.symbols,
                            timeout=self.timeout)
        except (pddl.PddlError, anchoring.AnchoringError, bindings.BindingError,
                planner.PlannerError) as e:
            self.n_failed += 1
            self.log(f"plan node: epoch {req.epoch}: no plan: {e}")
            return
        for o in res.anchored.overrides:
            self.log(f"plan node: epoch {req.epoch}: {self.problem_path}: {o}")
        seq = req.epoch * 16 + n      # unique per epoch and attempt
        data = plan_message(res, seq, req.epoch, self.mode).encode()
        self.sent[req.epoch] = (seq, data)
        self.n_plans += 1
        self.log(f"plan node: epoch {req.epoch}: plan {seq}: {' '.join(map(str, res.steps))} "
                 f"({res.planning_time * 1e3:.0f} ms)")
        self.lc.publish("SR_PLAN" + self.suffix, data)


def _goal(text):
    """argparse type of --goal: three finite numbers x,y,phi."""
    import argparse
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = None
    if values is None or len(values) != 3 or not all(map(math.isfinite, values)):
        raise argparse.ArgumentTypeError(f"expected three finite numbers x,y,phi, got {text!r} "
                                         "(with a negative x: --goal=-2,0,0)")
    return tuple(values)


def parser():
    """The planner node's argument parser (serve)."""
    import argparse
    p = argparse.ArgumentParser(prog="seamless plan-node", description=(
        "The planner node: answers SR_PLAN_REQUEST with an anchored plan on SR_PLAN."))
    p.add_argument("domain")
    p.add_argument("problem")
    p.add_argument("--world", help="symbol coordinates (default PROBLEM.world.json)")
    p.add_argument("--goal", type=_goal, help="x,y,phi of the goal pose (soccer: goalpose); "
                   "one word --goal=X,Y,PHI when X is negative")
    p.add_argument("--mode", type=int, default=2, help="chain_t.MODE_* (default 2, refined)")
    p.add_argument("--lcm", default=None, help="LCM URL of the runtime's bus")
    p.add_argument("--suffix", default="")
    p.add_argument("--max-time", type=float, default=3600.0,
                   help="exit after this many seconds (default 3600)")
    p.add_argument("--quiet", action="store_true")
    return p


def serve(argv=None):
    """`python -m seamless.plan.node DOMAIN PROBLEM ...`: the planner node as a process."""
    import signal
    import sys

    import lcm
    a = parser().parse_args(argv)
    try:
        _, symbols = anchoring.task_world(a.problem, a.goal, a.world)
    except anchoring.AnchoringError as e:
        print(f"seamless plan-node: {e}", file=sys.stderr)
        return 2
    lc = lcm.LCM(a.lcm) if a.lcm else lcm.LCM()
    log = (lambda s: None) if a.quiet else (lambda s: print(s, file=sys.stderr, flush=True))
    node = PlanNode(lc, a.domain, a.problem, symbols, a.mode, a.suffix, log=log)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    end = time.monotonic() + a.max_time
    log("plan node: ready")
    try:
        while not stop and time.monotonic() < end:
            lc.handle_timeout(100)
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    raise SystemExit(serve())
