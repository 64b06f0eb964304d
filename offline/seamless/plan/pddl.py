"""A small PDDL reader and the STRIPS semantics the planner's plans are checked against.

The subset is what the domains in offline/domains/ use: :strips, :typing and
:negative-preconditions. Preconditions and goals are a literal or a conjunction of literals
(an atom or (not atom)); effects are a conjunction of atoms (add) and negated atoms (delete).
Anything else is rejected with `file:line: expected X, found Y`, so a bad file never reaches
the planner. PDDL is case-insensitive: names are compared in lower case, and the spelling of
the file is kept for display (an action `approachBall` stays `approachBall`).

Semantics (the same as Fast Downward's): a ground step is applicable in a state when its
positive preconditions hold and its negative ones do not; applying it removes the deleted
atoms, then adds the added ones (an atom both added and deleted ends up true).
"""
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

SUPPORTED_REQUIREMENTS = (":strips", ":typing", ":negative-preconditions")


class PddlError(ValueError):
    """A PDDL file is malformed or inconsistent; str() is `file:line: message`."""

    def __init__(self, path, line, message):
        self.path = str(path)
        self.line = line
        self.message = message
        super().__init__(f"{self.path}:{line}: {message}")


class PlanError(ValueError):
    """A plan does not fit the domain and problem (unknown action, bad argument, not applicable)."""


# ---------------------------------------------------------------- s-expressions

class Sym(str):
    """A symbol with the line it was read on; compares as its lower-case text."""

    def __new__(cls, text, line):
        s = super().__new__(cls, text.lower())
        s.line = line
        s.text = text
        return s


class Lst(list):
    """A parenthesised list with the line of its opening parenthesis."""

    def __init__(self, items, line):
        super().__init__(items)
        self.line = line


def _tokens(text, path):
    line = 1
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif c.isspace():
            i += 1
        elif c == ";":
            while i < n and text[i] != "\n":
                i += 1
        elif c in "()":
            yield c, line
            i += 1
        else:
            j = i
            while j < n and not text[j].isspace() and text[j] not in "();":
                j += 1
            yield text[i:j], line
            i = j


def read_sexpr(text, path):
    """The one top-level s-expression of `text`; errors name `path` and the line."""
    stack = []
    top = None
    last_line = 1
    for tok, line in _tokens(text, path):
        last_line = line
        if top is not None:
            raise PddlError(path, line, f"expected end of file after the (define ...) closed, "
                                        f"found {tok!r}")
        if tok == "(":
            stack.append(Lst([], line))
        elif tok == ")":
            if not stack:
                raise PddlError(path, line, "expected '(' before ')', found an unmatched ')'")
            done = stack.pop()
            if stack:
                stack[-1].append(done)
            else:
                top = done
        else:
            if not stack:
                raise PddlError(path, line, f"expected '(', found {tok!r}")
            stack[-1].append(Sym(tok, line))
    if stack:
        raise PddlError(path, last_line, f"expected ')' to close the '(' opened at line "
                                         f"{stack[-1].line}, found end of file")
    if top is None:
        raise PddlError(path, last_line, "expected (define ...), found an empty file")
    return top


# ---------------------------------------------------------------- data model

class Atom(NamedTuple):
    predicate: str
    args: tuple

    def __str__(self):
        return "(" + " ".join((self.predicate, *self.args)) + ")"


class Literal(NamedTuple):
    atom: Atom
    positive: bool

    def __str__(self):
        return str(self.atom) if self.positive else f"(not {self.atom})"


class Step(NamedTuple):
    """One step of a plan: the action's name as the domain spells it, and its arguments."""
    name: str
    args: tuple

    def __str__(self):
        return "(" + " ".join((self.name, *self.args)) + ")"


@dataclass(frozen=True)
class Action:
    name: str                 # as spelled in the domain
    parameters: tuple         # ((variable, type), ...), variables with their '?'
    precondition: tuple       # (Literal, ...) over variables and constants
    add: tuple                # (Atom, ...)
    delete: tuple             # (Atom, ...)
    line: int


@dataclass(frozen=True)
class GroundAction:
    step: Step
    precondition: tuple       # (Literal, ...) ground, in the order of the domain file
    add: frozenset
    delete: frozenset         # the atoms the step really removes (deleted and not added)

    def applicable(self, state):
        return all((lit.atom in state) == lit.positive for lit in self.precondition)

    def apply(self, state):
        return (state - self.delete) | self.add


@dataclass(frozen=True)
class Domain:
    name: str
    path: str
    requirements: tuple
    types: dict               # type -> parent type ("object" is the root)
    constants: dict           # name -> type
    predicates: dict          # name -> (type, ...)
    actions: dict             # lower-case name -> Action

    def is_subtype(self, t, ancestor):
        return _subtype(self.types, t, ancestor)


@dataclass(frozen=True)
class Problem:
    name: str
    path: str
    domain: Domain
    objects: dict             # name -> type (the domain's constants included)
    spelling: dict            # name -> the spelling of the file
    init: frozenset           # of Atom
    goal: tuple               # (Literal, ...)


# ---------------------------------------------------------------- parsing helpers

def _found(x):
    if isinstance(x, Lst):
        return "a list (...)" if x else "()"
    return repr(x.text)


def _expect_sym(x, path, what, line):
    if not isinstance(x, Sym):
        raise PddlError(path, getattr(x, "line", line), f"expected {what}, found {_found(x)}")
    return x


def _expect_list(x, path, what, line):
    if not isinstance(x, Lst):
        raise PddlError(path, getattr(x, "line", line), f"expected {what}, found {_found(x)}")
    return x


def _name(x, path, what, line):
    s = _expect_sym(x, path, what, line)
    if s.startswith("?") or s.startswith(":") or s == "-":
        raise PddlError(path, s.line, f"expected {what}, found {s.text!r}")
    return s


def _typed_list(items, path, line, variables, types):
    """[(name, type)] of a PDDL typed list `a b - t c`; `types` None means untyped allowed."""
    out, pending = [], []
    i = 0
    while i < len(items):
        x = _expect_sym(items[i], path, "a name or '-'", line)
        if x == "-":
            if not pending:
                raise PddlError(path, x.line, "expected a name before '-', found '-'")
            if i + 1 >= len(items):
                raise PddlError(path, x.line, "expected a type after '-', found ')'")
            t = items[i + 1]
            if isinstance(t, Lst):
                raise PddlError(path, t.line, "expected a type name after '-' ((either ...) "
                                              "is not supported), found a list")
            t = _name(t, path, "a type name after '-'", line)
            if types is not None and t not in types and t != "object":
                raise PddlError(path, t.line, f"expected a declared type, found {t.text!r}")
            out.extend((p, str(t)) for p in pending)
            pending = []
            i += 2
            continue
        if variables and not x.startswith("?"):
            raise PddlError(path, x.line, f"expected a variable ?name, found {x.text!r}")
        if not variables:
            _name(x, path, "a name", line)
        pending.append(x)
        i += 1
    out.extend((p, "object") for p in pending)
    return out


def _sections(form, path, start):
    """The (:keyword ...) sections of a define form after index `start`, in order."""
    out = []
    for sec in form[start:]:
        sec = _expect_list(sec, path, "a section (:keyword ...)", form.line)
        if not sec or not isinstance(sec[0], Sym) or not sec[0].startswith(":"):
            raise PddlError(path, sec.line, "expected a section keyword like :types or :action, "
                                            f"found {_found(sec[0]) if sec else '()'}")
        out.append(sec)
    return out


def _atom(x, path, line, predicates, resolve, what):
    """An Atom from (pred t1 ...); `resolve(term) -> type` checks each argument."""
    x = _expect_list(x, path, what, line)
    if not x:
        raise PddlError(path, x.line, f"expected {what}, found ()")
    pred = _name(x[0], path, "a predicate name", x.line)
    if pred in ("and", "not", "or", "forall", "exists", "when", "imply", "="):
        raise PddlError(path, pred.line, f"expected {what}, found {pred.text!r} (only atoms, "
                                         "(not atom) and one (and ...) are supported)")
    if pred not in predicates:
        raise PddlError(path, pred.line, f"expected a declared predicate, found {pred.text!r}")
    sig = predicates[pred]
    args = x[1:]
    if len(args) != len(sig):
        raise PddlError(path, x.line, f"expected {len(sig)} argument(s) for {pred.text!r}, "
                                      f"found {len(args)}")
    for a in args:
        _expect_sym(a, path, "a variable or an object name", x.line)
    for a, t in zip(args, sig):
        resolve(a, t)
    return Atom(str(pred), tuple(str(a) for a in args))


def _literals(x, path, line, predicates, resolve, what, allow_negative, negative_ok):
    """A tuple of Literal from L, (and L...) or (); L is atom or (not atom)."""
    x = _expect_list(x, path, what, line)
    if not x:
        return ()
    items = x[1:] if isinstance(x[0], Sym) and x[0] == "and" else [x]
    out = []
    for it in items:
        it = _expect_list(it, path, "a literal (pred ...) or (not (pred ...))", x.line)
        if it and isinstance(it[0], Sym) and it[0] == "not":
            if len(it) != 2:
                raise PddlError(path, it.line, "expected exactly one atom inside (not ...), "
                                               f"found {len(it) - 1}")
            if not allow_negative:
                raise PddlError(path, it.line, "expected a positive atom here, found (not ...)")
            if not negative_ok:
                raise PddlError(path, it.line, "expected :negative-preconditions in the "
                                               "domain's :requirements for (not ...)")
            out.append(Literal(_atom(it[1], path, it.line, predicates, resolve, "an atom"),
                               False))
        else:
            out.append(Literal(_atom(it, path, x.line, predicates, resolve,
                                     "a literal (pred ...) or (not (pred ...))"), True))
    return tuple(out)


def _read(path):
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise PddlError(path, 0, f"expected a readable PDDL file ({e.strerror})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[:e.start].count(b"\n") + 1
        raise PddlError(path, line, f"expected UTF-8 text, found the byte 0x{raw[e.start]:02x} "
                                    f"(byte {e.start} of the file)") from None
    form = read_sexpr(text, path)
    if not form or not isinstance(form[0], Sym) or form[0] != "define":
        raise PddlError(path, form.line, "expected (define ...), found "
                                         f"{_found(form[0]) if form else '()'}")
    return path, form


# ---------------------------------------------------------------- domain

def _define_head(form, path, kind):
    """The NAME of `(define (KIND NAME) ...)`, kind "domain" or "problem"."""
    head = _expect_list(form[1] if len(form) > 1 else Lst([], form.line), path,
                        f"({kind} NAME)", form.line)
    if len(head) != 2 or head[0] != kind:
        raise PddlError(path, head.line, f"expected ({kind} NAME) after define")
    return _name(head[1], path, f"a {kind} name", head.line)


def load_domain(path):
    """Parse a domain file; raises PddlError naming the file, the line and what was expected."""
    path, form = _read(path)
    name = _define_head(form, path, "domain")
    requirements, types, constants, predicates, actions = [], {}, {}, {}, {}
    negative_ok = False
    for sec in _sections(form, path, 2):
        key = sec[0]
        if key == ":requirements":
            for r in sec[1:]:
                r = _expect_sym(r, path, "a requirement like :strips", sec.line)
                if r not in SUPPORTED_REQUIREMENTS:
                    raise PddlError(path, r.line, "expected one of "
                                    f"{', '.join(SUPPORTED_REQUIREMENTS)}, found {r.text!r}")
                requirements.append(str(r))
            negative_ok = ":negative-preconditions" in requirements
        elif key == ":types":
            declared = {str(x) for x in sec[1:] if isinstance(x, Sym) and x != "-"}
            for t, parent in _typed_list(sec[1:], path, sec.line, False, None):
                if parent != "object" and parent not in declared:
                    raise PddlError(path, sec.line, f"expected a declared type, found {parent!r}")
                types[str(t)] = parent
        elif key == ":constants":
            for c, t in _typed_list(sec[1:], path, sec.line, False, types):
                constants[str(c)] = t
        elif key == ":predicates":
            for p in sec[1:]:
                p = _expect_list(p, path, "a predicate (name ?x - type ...)", sec.line)
                if not p:
                    raise PddlError(path, p.line, "expected a predicate name, found ()")
                pname = _name(p[0], path, "a predicate name", p.line)
                params = _typed_list(p[1:], path, p.line, True, types)
                predicates[str(pname)] = tuple(t for _, t in params)
        elif key == ":action":
            a = _action(sec, path, types, constants, predicates, negative_ok)
            if a.name.lower() in actions:
                raise PddlError(path, sec.line, f"expected a new action name, found {a.name!r} "
                                                "a second time")
            actions[a.name.lower()] = a
        else:
            raise PddlError(path, key.line, "expected :requirements, :types, :constants, "
                                            f":predicates or :action, found {key.text!r}")
    if ":typing" not in requirements and types:
        raise PddlError(path, form.line, "expected :typing in :requirements for :types")
    if not actions:
        raise PddlError(path, form.line, "expected at least one (:action ...)")
    return Domain(str(name), str(path), tuple(requirements), types, constants, predicates,
                  actions)


def _action(sec, path, types, constants, predicates, negative_ok):
    if len(sec) < 2:
        raise PddlError(path, sec.line, "expected an action name after :action")
    name = _name(sec[1], path, "an action name", sec.line)
    fields = {}
    rest = sec[2:]
    for i in range(0, len(rest), 2):
        k = _expect_sym(rest[i], path, ":parameters, :precondition or :effect", sec.line)
        if k not in (":parameters", ":precondition", ":effect"):
            raise PddlError(path, k.line, "expected :parameters, :precondition or :effect, "
                                          f"found {k.text!r}")
        if i + 1 >= len(rest):
            raise PddlError(path, k.line, f"expected a value after {k.text}, found ')'")
        fields[str(k)] = rest[i + 1]
    params = []
    if ":parameters" in fields:
        plist = _expect_list(fields[":parameters"], path, "a parameter list (?x - type ...)",
                             sec.line)
        params = [(str(v), t) for v, t in _typed_list(plist, path, plist.line, True, types)]
    ptype = dict(params)
    if len(ptype) != len(params):
        raise PddlError(path, sec.line, f"expected distinct parameter names in {name.text!r}")

    def resolve(term, expected):
        if term.startswith("?"):
            if term not in ptype:
                raise PddlError(path, term.line, "expected a parameter of "
                                                 f"{name.text!r}, found {term.text!r}")
            t = ptype[term]
        elif term in constants:
            t = constants[term]
        else:
            raise PddlError(path, term.line, f"expected a parameter or a constant, "
                                             f"found {term.text!r}")
        if not (_subtype(types, t, expected) or _subtype(types, expected, t)):
            raise PddlError(path, term.line, f"expected an argument of type {expected!r}, "
                                             f"found {term.text!r} of type {t!r}")

    pre = ()
    if ":precondition" in fields:
        pre = _literals(fields[":precondition"], path, sec.line, predicates, resolve,
                        "a precondition", True, negative_ok)
    if ":effect" not in fields:
        raise PddlError(path, sec.line, f"expected :effect in action {name.text!r}")
    eff = _literals(fields[":effect"], path, sec.line, predicates, resolve, "an effect", True,
                    True)
    return Action(name.text, tuple(params), pre,
                  tuple(lit.atom for lit in eff if lit.positive),
                  tuple(lit.atom for lit in eff if not lit.positive), sec.line)


def _subtype(types, t, ancestor):
    seen = set()
    while t not in seen:
        if t == ancestor:
            return True
        seen.add(t)
        if t == "object":
            return False
        t = types.get(t, "object")
    return False


# ---------------------------------------------------------------- problem

def load_problem(path, domain):
    """Parse a problem file of `domain`; raises PddlError naming the file and the line."""
    path, form = _read(path)
    name = _define_head(form, path, "problem")
    objects = dict(domain.constants)
    spelling = {c: c for c in domain.constants}
    init, goal = None, None
    seen_domain = False
    for sec in _sections(form, path, 2):
        key = sec[0]
        if key == ":domain":
            if len(sec) != 2:
                raise PddlError(path, sec.line, "expected (:domain NAME)")
            d = _name(sec[1], path, "a domain name", sec.line)
            if d != domain.name:
                raise PddlError(path, d.line, f"expected domain {domain.name!r} (the domain "
                                              f"file), found {d.text!r}")
            seen_domain = True
        elif key == ":requirements":
            continue
        elif key == ":objects":
            for o, t in _typed_list(sec[1:], path, sec.line, False, domain.types):
                if o in objects:
                    raise PddlError(path, o.line, f"expected a new object name, found {o.text!r} "
                                                  "a second time")
                objects[str(o)] = t
                spelling[str(o)] = o.text
        elif key == ":init":
            init = set()

            def ground_only(term, expected):
                _check_object(term, expected, objects, domain, path)
            for a in sec[1:]:
                if isinstance(a, Lst) and a and isinstance(a[0], Sym) and a[0] == "not":
                    raise PddlError(path, a.line, "expected a positive atom in :init (the "
                                                  "closed world makes the rest false), found "
                                                  "(not ...)")
                init.add(_atom(a, path, sec.line, domain.predicates, ground_only,
                               "an atom (pred obj ...)"))
        elif key == ":goal":
            if len(sec) != 2:
                raise PddlError(path, sec.line, "expected one goal condition in (:goal ...)")

            def ground_only(term, expected):
                _check_object(term, expected, objects, domain, path)
            goal = _literals(sec[1], path, sec.line, domain.predicates, ground_only, "a goal",
                             True, ":negative-preconditions" in domain.requirements)
        else:
            raise PddlError(path, key.line, "expected :domain, :objects, :init or :goal, "
                                            f"found {key.text!r}")
    if not seen_domain:
        raise PddlError(path, form.line, "expected (:domain NAME)")
    if init is None:
        raise PddlError(path, form.line, "expected (:init ...)")
    if goal is None:
        raise PddlError(path, form.line, "expected (:goal ...)")
    return Problem(str(name), str(path), domain, objects, spelling, frozenset(init), goal)


def _check_object(term, expected, objects, domain, path):
    if term.startswith("?"):
        raise PddlError(path, term.line, f"expected an object name, found {term.text!r}")
    if term not in objects:
        raise PddlError(path, term.line, f"expected a declared object, found {term.text!r}")
    if not domain.is_subtype(objects[term], expected):
        raise PddlError(path, term.line, f"expected an object of type {expected!r}, found "
                                         f"{term.text!r} of type {objects[term]!r}")


def load(domain_path, problem_path):
    domain = load_domain(domain_path)
    return domain, load_problem(problem_path, domain)


# ---------------------------------------------------------------- grounding and semantics

def ground(problem, step):
    """The GroundAction of `step` (name, args); raises PlanError on an unknown action,
    a wrong arity, an unknown object or an object of the wrong type."""
    domain = problem.domain
    name, args = step
    action = domain.actions.get(str(name).lower())
    if action is None:
        raise PlanError(f"unknown action {name!r} (domain {domain.name!r} has "
                        f"{', '.join(a.name for a in domain.actions.values())})")
    args = tuple(str(a).lower() for a in args)
    if len(args) != len(action.parameters):
        raise PlanError(f"{action.name} takes {len(action.parameters)} argument(s), "
                        f"got {len(args)}")
    binding = {}
    for (var, t), a in zip(action.parameters, args):
        if a not in problem.objects:
            raise PlanError(f"unknown object {a!r} in ({action.name} {' '.join(args)})")
        if not domain.is_subtype(problem.objects[a], t):
            raise PlanError(f"{action.name}: {var} needs a {t}, got {a!r} of type "
                            f"{problem.objects[a]!r}")
        binding[var] = a

    def g(atom):
        return Atom(atom.predicate, tuple(binding.get(x, x) for x in atom.args))
    add = frozenset(g(a) for a in action.add)
    delete = frozenset(g(a) for a in action.delete) - add
    pre = tuple(Literal(g(lit.atom), lit.positive) for lit in action.precondition)
    shown = Step(action.name, tuple(problem.spelling.get(a, a) for a in args))
    return GroundAction(shown, pre, add, delete)


def simulate(problem, steps):
    """The states s0..sn along `steps` from the initial state; raises PlanError naming the
    first step whose precondition fails and the literal that is false."""
    state = problem.init
    states = [state]
    for k, step in enumerate(steps, start=1):
        g = ground(problem, step)
        for lit in g.precondition:
            if (lit.atom in state) != lit.positive:
                raise PlanError(f"step {k} {g.step}: precondition {lit} does not hold")
        state = g.apply(state)
        states.append(state)
    return states


def goal_holds(problem, state):
    return all((lit.atom in state) == lit.positive for lit in problem.goal)


def check_plan(problem, steps):
    """Simulate `steps` and check the goal; raises PlanError if the plan is not valid."""
    final = simulate(problem, steps)[-1]
    missing = [str(lit) for lit in problem.goal if (lit.atom in final) != lit.positive]
    if missing:
        raise PlanError(f"the plan ends without the goal: {' '.join(missing)} does not hold")
    return final
