"""Binding tables: from a domain's PDDL operators and causal links to executable actions.

One source per domain, offline/domains/<domain>/bindings.json, next to its domain.pddl
(docs/planning.md, "Binding tables"). It says, per PDDL operator, which controller runs it
and where each of the controller's parameters comes from (the measured state, a coordinate
of an argument's anchored symbol, a free range, a constant); and, per (consumer operator,
precondition), the ranges that precondition puts on the producing step's end-state
parameters and which of those the consumer's start shares (one parameter id). A
producer's free range is the intersection over all its outgoing links.

The same file generates both sides:
  * Python: `load(domain)` -> Bindings, `instantiate(...)` -> the executable chain, used by
    `seamless plan --json` and the planner node (which sends the plan, not the chain);
  * C: `generate()` -> runtime/bindings/ (`seamless bindings`; `--check` in make test), the
    integer-id tables that runtime/src/plan/plan.c instantiates from, emitted by
    seamless_codegen.bindings with the conventions of every generated file (docs/design.md,
    "Generated code").

Ids: symbol kinds are the domain's PDDL types in sorted order; operators in sorted order of
their names; preconditions (link rules) in sorted order of (consumer, precondition).
"""
import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path

from seamless import native
from seamless.domain import soccer
from seamless.domain.soccer import N_START, PARAMS
from seamless.paths import BINDINGS_DIR, DOMAINS
from seamless.plan import pddl
from seamless_codegen import bindings as codegen
from seamless_codegen.bindings import (MAX_ARGS, MAX_LINKS, MAX_RANGES, MAX_SHARED,  # noqa: F401
                                       MAX_STEPS, MAX_SYMBOLS, PLAN_ABI)

FORMAT = "seamless-bindings/1"
COORDS = ("x", "y", "phi", "v")
SRC_MEASURED, SRC_ARG, SRC_FREE, SRC_CONST = 0, 1, 2, 3   # sr_plan_source


def controllers():
    """The controllers a binding table may name: the runtime's soccer controllers, by name,
    with their action types."""
    return {name: native.action_type(name) for name in soccer.ACTIONS}


class BindingError(ValueError):
    """A binding table is malformed or does not fit its domain; names the file and field."""


@dataclass(frozen=True)
class Rule:
    """Where one controller parameter comes from."""
    source: int
    arg: int = -1          # argument index (SRC_ARG, relative SRC_FREE)
    coord: int = 0
    value: float = 0.0     # SRC_CONST
    lo: float = 0.0        # SRC_FREE, relative to the coordinate when arg >= 0
    hi: float = 0.0
    at_end: bool = False   # bound to end_value in the plan's last step
    end_value: float = 0.0


@dataclass(frozen=True)
class Operator:
    id: int
    name: str
    action_type: int       # 0: no controller in this runtime
    controller: str        # its name, or None
    args: tuple            # ((variable, type), ...) as in the domain
    rules: tuple           # Rule per PARAMS entry; () without controller


@dataclass(frozen=True)
class Range:
    param: int
    lo: float
    hi: float
    arg: int = -1          # the consumer's argument it is relative to
    coord: int = 0


@dataclass(frozen=True)
class LinkRule:
    id: int
    consumer: int          # operator id
    precondition: str      # as written in the domain
    index: int             # its position in the consumer's precondition list
    ranges: tuple          # Range
    shared: tuple          # ((producer param, consumer param), ...)


@dataclass(frozen=True)
class Bindings:
    domain: pddl.Domain
    id: int
    name: str
    path: str
    sha256: str
    kinds: tuple           # PDDL types, by kind id
    operators: tuple       # Operator, by id
    links: tuple           # LinkRule, by id
    params: tuple = PARAMS  # the controllers' parameter names, by index

    def operator(self, name):
        for op in self.operators:
            if op.name.lower() == name.lower():
                return op
        raise KeyError(name)

    def link_rule(self, op_id, index):
        for lk in self.links:
            if lk.consumer == op_id and lk.index == index:
                return lk
        return None


def _number(v, where):
    if isinstance(v, str) and v in ("pi", "-pi"):
        return math.pi if v == "pi" else -math.pi
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise BindingError(f"{where}: expected a finite number or \"pi\"/\"-pi\", got {v!r}")
    return float(v)


def _pair(v, where):
    if not isinstance(v, list) or len(v) != 2:
        raise BindingError(f"{where}: expected [lo, hi], got {v!r}")
    lo, hi = _number(v[0], where + "[0]"), _number(v[1], where + "[1]")
    if lo > hi:
        raise BindingError(f"{where}: empty range [{lo:g}, {hi:g}]")
    return lo, hi


def _arg_index(action, name, where):
    names = [p for p, _ in action.parameters]
    if name not in names:
        raise BindingError(f"{where}: {name!r} is not a parameter of {action.name} "
                           f"({', '.join(names)})")
    return names.index(name)


def _coord(v, where):
    if v not in COORDS:
        raise BindingError(f"{where}: coord must be one of {', '.join(COORDS)}, got {v!r}")
    return COORDS.index(v)


def _rule(spec, action, where):
    if spec == "measured":
        return Rule(SRC_MEASURED)
    if not isinstance(spec, dict):
        raise BindingError(f"{where}: expected \"measured\" or an object, got {spec!r}")
    known = {"arg", "coord", "free", "const", "at_end", "why"}
    extra = sorted(set(spec) - known)
    if extra:
        raise BindingError(f"{where}: unknown field {extra[0]!r}")
    if "free" in spec and "const" in spec:
        raise BindingError(f"{where}: both \"free\" and \"const\": a parameter is either")
    arg = _arg_index(action, spec["arg"], where + ".arg") if "arg" in spec else -1
    coord = _coord(spec.get("coord", "x"), where + ".coord")
    end = {}
    if "at_end" in spec:
        end = {"at_end": True, "end_value": _number(spec["at_end"], where + ".at_end")}
    if "free" in spec:
        lo, hi = _pair(spec["free"], where + ".free")
        return Rule(SRC_FREE, arg, coord, lo=lo, hi=hi, **end)
    if "const" in spec:
        return Rule(SRC_CONST, value=_number(spec["const"], where + ".const"), **end)
    if arg < 0:
        raise BindingError(f"{where}: needs \"arg\", \"free\" or \"const\"")
    return Rule(SRC_ARG, arg, coord, **end)


def _param(name, where):
    if name not in PARAMS:
        raise BindingError(f"{where}: unknown parameter {name!r} (one of {', '.join(PARAMS)})")
    return PARAMS.index(name)


def load(domain_name):
    """The Bindings of offline/domains/<domain_name>/, checked against its domain.pddl."""
    base = DOMAINS / domain_name
    return load_file(base / "bindings.json", base / "domain.pddl")


def load_file(path, domain_path):
    path = Path(path)
    src = f"{path.parent.name}/{path.name}"   # as in offline/domains/: no absolute path
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise BindingError(f"{path}: cannot read the binding table: {e.strerror} (a domain's "
                           "bindings.json sits next to its domain.pddl)") from None
    try:
        spec = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as e:
        raise BindingError(f"{src}: not UTF-8 text (byte {e.start})") from None
    except json.JSONDecodeError as e:
        raise BindingError(f"{src}:{e.lineno}: {e.msg}") from None
    except RecursionError:
        raise BindingError(f"{src}: not JSON this loader can read: nested too deeply") from None
    domain = pddl.load_domain(domain_path)

    def need(obj, key, where):
        if not isinstance(obj, dict) or key not in obj:
            raise BindingError(f"{src}: {where}{key}: missing")
        return obj[key]

    def only(obj, known, where):
        """Refuses a key of obj (a dict) that is not in known."""
        extra = sorted(set(obj) - set(known))
        if extra:
            raise BindingError(f"{src}: {where}{extra[0]}: unknown field (expected "
                               f"{', '.join(sorted(known))})")

    def of_type(value, kind, what, where):
        if not isinstance(value, kind):
            raise BindingError(f"{src}: {where}: expected {what}, got {value!r}")
        return value

    of_type(spec, dict, "a JSON object", "top level")
    only(spec, {"format", "domain", "id", "about", "operators", "links"}, "")

    if need(spec, "format", "") != FORMAT:
        raise BindingError(f"{src}: format: expected {FORMAT!r}, got {spec['format']!r}")
    if need(spec, "domain", "") != domain.name:
        raise BindingError(f"{src}: domain: {spec['domain']!r} but {domain_path} defines "
                           f"{domain.name!r}")
    dom_id = need(spec, "id", "")
    if isinstance(dom_id, bool) or not isinstance(dom_id, int) or not 0 < dom_id < 2**31:
        raise BindingError(f"{src}: id: expected a positive integer, got {dom_id!r}")
    kinds = tuple(sorted(t for t in domain.types if t != "object"))

    ops_spec = of_type(need(spec, "operators", ""), dict, "an object", "operators")
    names = sorted(ops_spec, key=str.lower)
    missing = sorted(set(a.name for a in domain.actions.values()) - set(ops_spec))
    if missing:
        raise BindingError(f"{src}: operators: {missing[0]} of the domain has no binding")
    operators = []
    for i, name in enumerate(names):
        where = f"{src}: operators.{name}"
        action = domain.actions.get(name.lower())
        if action is None:
            raise BindingError(f"{where}: the domain has no action {name!r}")
        if len(action.parameters) > MAX_ARGS:
            raise BindingError(f"{where}: more than {MAX_ARGS} parameters")
        o = ops_spec[name]
        ctrl = need(o, "controller", f"operators.{name}.")
        params = need(o, "params", f"operators.{name}.")
        only(o, {"controller", "params", "why"}, f"operators.{name}.")
        of_type(params, dict, "an object", f"operators.{name}.params")
        if ctrl is None:
            if params:
                raise BindingError(f"{where}.params: an operator without controller has none")
            operators.append(Operator(i, action.name, 0, None, action.parameters, ()))
            continue
        if ctrl not in controllers():
            raise BindingError(f"{where}.controller: {ctrl!r} is not a controller of this "
                               f"runtime ({', '.join(sorted(controllers()))})")
        extra = sorted(set(params) - set(PARAMS))
        if extra:
            raise BindingError(f"{where}.params.{extra[0]}: unknown parameter")
        rules = []
        for k, p in enumerate(PARAMS):
            if p not in params:
                raise BindingError(f"{where}.params.{p}: missing")
            r = _rule(params[p], action, f"{where}.params.{p}")
            if r.source == SRC_MEASURED and k >= N_START:
                raise BindingError(f"{where}.params.{p}: only start parameters are measured")
            rules.append(r)
        operators.append(Operator(i, action.name, controllers()[ctrl], ctrl,
                                  action.parameters, tuple(rules)))
    by_name = {op.name.lower(): op for op in operators}

    links = []
    seen = set()
    for j, lk in enumerate(of_type(need(spec, "links", ""), list, "a list", "links")):
        where = f"{src}: links[{j}]"
        cname = need(lk, "consumer", f"links[{j}].")
        only(lk, {"consumer", "precondition", "ranges", "shared", "why"}, f"links[{j}].")
        of_type(cname, str, "an operator name", f"links[{j}].consumer")
        for key in ("ranges", "shared"):
            of_type(need(lk, key, f"links[{j}]."), dict, "an object", f"links[{j}].{key}")
        if cname.lower() not in by_name:
            raise BindingError(f"{where}.consumer: unknown operator {cname!r}")
        op = by_name[cname.lower()]
        action = domain.actions[cname.lower()]
        pre = need(lk, "precondition", f"links[{j}].")
        texts = [str(x) for x in action.precondition]
        if pre not in texts:
            raise BindingError(f"{where}.precondition: {pre!r} is not a precondition of "
                               f"{action.name} ({' '.join(texts)})")
        if (op.id, pre) in seen:
            raise BindingError(f"{where}: ({cname}, {pre}) bound twice")
        seen.add((op.id, pre))
        ranges = []
        for pname, r in sorted(need(lk, "ranges", f"links[{j}].").items(),
                               key=lambda kv: PARAMS.index(kv[0]) if kv[0] in PARAMS else -1):
            w = f"{where}.ranges.{pname}"
            k = _param(pname, w)
            if k < N_START:
                raise BindingError(f"{w}: a link constrains the producer's end state "
                                   f"({', '.join(PARAMS[N_START:])})")
            if not isinstance(r, dict) or "range" not in r:
                raise BindingError(f"{w}: expected {{\"range\": [lo, hi], ...}}")
            only(r, {"range", "arg", "coord", "why"}, f"links[{j}].ranges.{pname}.")
            lo, hi = _pair(r["range"], w + ".range")
            arg = _arg_index(action, r["arg"], w + ".arg") if "arg" in r else -1
            ranges.append(Range(k, lo, hi, arg, _coord(r.get("coord", "x"), w + ".coord")))
        if len(ranges) > MAX_RANGES:
            raise BindingError(f"{where}.ranges: more than {MAX_RANGES}")
        shared = []
        for pp, cp in sorted(need(lk, "shared", f"links[{j}].").items(),
                             key=lambda kv: PARAMS.index(kv[0]) if kv[0] in PARAMS else -1):
            a, b = _param(pp, f"{where}.shared"), _param(cp, f"{where}.shared.{pp}")
            if a < N_START or b >= N_START:
                raise BindingError(f"{where}.shared.{pp}: shares a producer's end-state "
                                   f"parameter with a consumer's start parameter")
            if op.action_type == 0:
                raise BindingError(f"{where}.shared: {cname} has no controller, no parameters")
            shared.append((a, b))
        if len(shared) > MAX_SHARED:
            raise BindingError(f"{where}.shared: more than {MAX_SHARED}")
        links.append((op.name.lower(), pre, op.id, texts.index(pre), tuple(ranges),
                      tuple(shared)))
    links.sort(key=lambda t: (t[0], t[1]))
    rules = tuple(LinkRule(i, t[2], t[1], t[3], t[4], t[5]) for i, t in enumerate(links))
    return Bindings(domain, dom_id, domain.name, src, hashlib.sha256(raw).hexdigest(),
                    kinds, tuple(operators), rules)


def shipped():
    """The Bindings of every domain under offline/domains/ (each domain.pddl there needs its
    bindings.json)."""
    for d in sorted(DOMAINS.iterdir()):
        if (d / "domain.pddl").is_file() and not (d / "bindings.json").is_file():
            raise BindingError(f"{d / 'bindings.json'}: missing: every domain under "
                               f"offline/domains/ needs its binding table next to its "
                               "domain.pddl")
    return [load(p.parent.name) for p in sorted(DOMAINS.glob("*/bindings.json"))]


# ---------------------------------------------------------------- instantiation (Python side)

class InstantiationError(ValueError):
    """The plan does not fit the binding table (the runtime's SR_E_PLAN_* codes)."""

    def __init__(self, status, message, step=0, link=-1):
        super().__init__(message)
        self.status, self.step, self.link = status, step, link


@dataclass
class ChainParam:
    id: int
    free: bool
    value: float
    lo: float
    hi: float


def _start_params(action_type, measured):
    """sr_actions_start_params: approachBall/dribbleBall start at the dribbler point."""
    x, y, phi, v = measured
    if action_type in (native.action_type(a) for a in soccer.DRIBBLER_ACTIONS):
        x, y = soccer.dribbler_point(x, y, phi)
    return (x, y, phi, v)


def instantiate(b, symbols, steps, links, measured):
    """The executable chain, as the runtime builds it (runtime/src/plan/plan.c).

    symbols: [(kind, (x, y, phi, v))]; steps: [(op id, (symbol index, ...))];
    links: [(producer, consumer, link-rule id, ((param, lo, hi), ...))] (the message's);
    measured: the robot's (x, y, phi, v). Returns [(action_type, [ChainParam] * 8)] with
    ranges intersected per id; raises InstantiationError."""
    W = len(PARAMS)
    chain = []
    n = len(steps)
    for k, (op_id, args) in enumerate(steps, start=1):
        op = b.operators[op_id]
        if op.action_type == 0:
            raise InstantiationError("SR_E_NO_CONTROLLER", f"step {k}: {op.name} has no "
                                     "controller in this runtime", step=k)
        start = _start_params(op.action_type, measured) if k == 1 else None
        params = []
        for i, r in enumerate(op.rules):
            pid = k * W + i
            coord = symbols[args[r.arg]][1][r.coord] if r.arg >= 0 else 0.0
            if r.at_end and k == n:
                params.append(ChainParam(pid, False, r.end_value, 0, 0))
            elif r.source == SRC_MEASURED:
                params.append(ChainParam(pid, False, start[i], 0, 0) if start else
                              ChainParam(pid, None, 0.0, 0, 0))   # must be shared
            elif r.source == SRC_ARG:
                params.append(ChainParam(pid, False, coord, 0, 0))
            elif r.source == SRC_CONST:
                params.append(ChainParam(pid, False, r.value, 0, 0))
            else:
                params.append(ChainParam(pid, True, 0.0, r.lo + coord, r.hi + coord))
        chain.append((op.action_type, params))
    shared_by = {}
    for li, (prod, cons, rule_id, msg_ranges) in enumerate(links):
        if prod == 0:
            if msg_ranges:
                raise InstantiationError("SR_E_PLAN_LINK", f"link {li}: the initial state "
                                         "has no end state to constrain", link=li)
            continue
        rule = b.links[rule_id]
        _, cargs = steps[cons - 1]
        pparams = chain[prod - 1][1]
        cuts = [(r.param, r.lo + (symbols[cargs[r.arg]][1][r.coord] if r.arg >= 0 else 0.0),
                 r.hi + (symbols[cargs[r.arg]][1][r.coord] if r.arg >= 0 else 0.0))
                for r in rule.ranges]
        named = {r.param for r in rule.ranges}
        for param, _, _ in msg_ranges:
            if param not in named:
                raise InstantiationError("SR_E_PLAN_LINK", f"link {li}: a range on "
                                         f"{PARAMS[param]}, which {rule.precondition} does "
                                         "not constrain", step=cons, link=li)
        cuts += list(msg_ranges)
        for param, lo, hi in cuts:
            p = pparams[param]
            if p.free:
                p.lo, p.hi = max(p.lo, lo), min(p.hi, hi)
                if p.lo > p.hi:
                    raise InstantiationError("SR_E_RANGE_EMPTY", f"link {li}: the ranges on "
                                             f"step {prod}'s {PARAMS[param]} do not intersect",
                                             step=prod, link=li)
            elif not lo <= p.value <= hi:
                raise InstantiationError("SR_E_OUT_OF_RANGE", f"link {li}: step {prod}'s "
                                         f"{PARAMS[param]} = {p.value:g} outside "
                                         f"[{lo:g}, {hi:g}]", step=prod, link=li)
        cparams = chain[cons - 1][1]
        for pp, cp in rule.shared:
            if (cons, cp) in shared_by:
                raise InstantiationError("SR_E_PLAN_LINK", f"link {li}: step {cons}'s "
                                         f"{PARAMS[cp]} is shared by link "
                                         f"{shared_by[(cons, cp)]} already", step=cons, link=li)
            shared_by[(cons, cp)] = li
            cparams[cp] = pparams[pp]   # one id, one object: later cuts apply to both
    for k, (_, params) in enumerate(chain, start=1):
        for i, p in enumerate(params):
            if p.free is None:
                raise InstantiationError("SR_E_PLAN_LINK", f"step {k}: start parameter "
                                         f"{PARAMS[i]} is neither measured nor shared by a "
                                         "link", step=k)
    return chain


# ---------------------------------------------------------------- the generated C

def generate(out_dir=BINDINGS_DIR, check=False):
    """Writes runtime/bindings/ from every shipped table (seamless_codegen.bindings); with
    check, writes nothing. Returns (file names, names of the files that differ)."""
    try:
        files = codegen.c_files(shipped())
    except ValueError as exc:       # two tables that cannot be one index
        raise BindingError(str(exc)) from None
    if check:
        return sorted(files), codegen.differing(files, out_dir)
    codegen.write(files, out_dir)
    return sorted(files), []


def by_id(domain_id):
    """The shipped Bindings with this id (plan_t.domain), or None."""
    return next((b for b in shipped() if b.id == domain_id), None)


def instantiate_message(m, measured):
    """bindings.instantiate of a received plan_t: the chain the runtime builds from it."""
    b = by_id(m.domain)
    if b is None:
        raise InstantiationError("SR_E_PLAN_DOMAIN", f"no binding table with id {m.domain}")
    symbols = [(s.kind, tuple(s.coord)) for s in m.symbols[:m.n_symbols]]
    steps = [(s.op, tuple(s.args[:s.n_args])) for s in m.steps[:m.n_steps]]
    links = [(lk.producer, lk.consumer, lk.precondition,
              tuple((lk.param[i], lk.lo[i], lk.hi[i]) for i in range(lk.n_ranges)))
             for lk in m.links[:m.n_links]]
    return b, instantiate(b, symbols, steps, links, measured)


def chain_message(chain, seq, epoch, mode):
    """An srmsg.chain_t of an instantiated chain (what the runtime executes)."""
    from seamless.native import import_lcm_types
    sr = import_lcm_types()
    c = sr.chain_t()
    c.seq, c.epoch, c.mode, c.n_actions = seq, epoch, mode, len(chain)
    for k, (atype, params) in enumerate(chain):
        a = sr.action_t()
        a.type, a.n_params = atype, len(params)
        for i, p in enumerate(params):
            a.param_id[i] = p.id
            a.is_free[i] = bool(p.free)
            if p.free:
                a.value[i], a.lo[i], a.hi[i] = 0.0, p.lo, p.hi
            else:
                a.value[i] = a.lo[i] = a.hi[i] = p.value
        c.actions[k] = a
    return c
