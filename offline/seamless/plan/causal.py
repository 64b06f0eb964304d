"""Causal links and a protecting partial order, derived from a total-order plan.

Fast Downward returns a totally ordered plan; the paper's VHPOP returned a partial-order plan
with causal links. The links are what subgoal refinement needs: a link (i, p, j) says that
step i produces the condition p that step j's precondition needs, so step j's precondition p
constrains the end state of step i (for example dribbleBall's (at ballpos) bounds the speed at
the end of approachBall).

Steps are numbered as in POCL planning: 0 is the initial state (it "adds" every initial atom
and, in the closed world, "deletes" every other one), 1..n are the plan's steps, n+1 is the
goal (it only has preconditions, the goal's literals).

Links. For each precondition literal of step j (1..n+1), in the order of the domain file:
  - a positive atom p: the latest earlier step i < j whose add effects contain p, else 0;
  - a negative literal (not p): the latest earlier step i < j that really deletes p (deletes
    and does not also add it), else 0.
The plan is valid (it is simulated first), so nothing between i and j undoes the condition.

Orderings. Each link (i, p, j) orders i before j. A step k outside {i, j} threatens the link
when it undoes p (deletes a positive p, adds a negated p); since the plan is valid, k lies
before i or after j in the total order, and that side becomes an ordering: k < i (demotion)
or j < k (promotion). With 0 before and n+1 after every step, every linearisation of these
orderings keeps every link intact. `orderings` is the transitive reduction.
"""
from dataclasses import dataclass

from seamless.plan import pddl
from seamless.plan.pddl import Literal, PlanError


@dataclass(frozen=True)
class CausalLink:
    producer: int       # 0 = initial state, 1..n = plan step
    condition: Literal  # the consumer's ground precondition literal
    consumer: int       # 1..n = plan step, n+1 = goal

    def __str__(self):
        return f"{self.producer} --{self.condition}--> {self.consumer}"


@dataclass(frozen=True)
class CausalPlan:
    steps: tuple        # Step, index k-1 for step k
    ground: tuple       # GroundAction, index k-1 for step k
    links: tuple        # CausalLink, sorted by (consumer, precondition order)
    orderings: tuple    # (a, b) pairs meaning a before b: the transitive reduction, sorted
    threats: tuple      # (k, link): the threats that forced an ordering

    @property
    def goal(self):
        return len(self.steps) + 1

    def before(self, a, b):
        """True if step a is ordered before step b in the partial order."""
        return b in _closure(self.orderings, self.goal + 1)[a]

    def links_into(self, consumer):
        return [lk for lk in self.links if lk.consumer == consumer]

    def links_from(self, producer):
        return [lk for lk in self.links if lk.producer == producer]


def _closure(pairs, n):
    succ = [set() for _ in range(n)]
    for a, b in pairs:
        succ[a].add(b)
    out = []
    for a in range(n):
        seen, todo = set(), list(succ[a])
        while todo:
            b = todo.pop()
            if b not in seen:
                seen.add(b)
                todo.extend(succ[b])
        out.append(seen)
    return out


def _reduction(pairs, n):
    reach = _closure(pairs, n)
    keep = set()
    for a, b in set(pairs):
        if not any(b in reach[c] for c in reach[a] if c != b):
            keep.add((a, b))
    return tuple(sorted(keep))


def causal_plan(problem, steps):
    """The CausalPlan of the total-order plan `steps` (Step or (name, args)) for `problem`.
    Raises PlanError if a step is unknown or ill-typed, or the plan is not valid."""
    ground = tuple(pddl.ground(problem, s) for s in steps)
    pddl.check_plan(problem, [g.step for g in ground])
    n = len(ground)
    goal = n + 1
    consumers = [(j, g.precondition) for j, g in enumerate(ground, start=1)]
    consumers.append((goal, problem.goal))

    links = []
    for j, pre in consumers:
        for lit in pre:
            producer = 0
            for i in range(j - 1, 0, -1):
                eff = ground[i - 1].add if lit.positive else ground[i - 1].delete
                if lit.atom in eff:
                    producer = i
                    break
            if producer == 0 and (lit.atom in problem.init) != lit.positive:
                raise PlanError(f"no step before {j} achieves {lit}")   # check_plan prevents it
            links.append(CausalLink(producer, lit, j))

    pairs = {(0, k) for k in range(1, goal + 1)} | {(k, goal) for k in range(0, goal)}
    threats = []
    for lk in links:
        pairs.add((lk.producer, lk.consumer))
        for k in range(1, n + 1):
            if k in (lk.producer, lk.consumer):
                continue
            g = ground[k - 1]
            undoes = lk.condition.atom in (g.delete if lk.condition.positive else g.add)
            if not undoes:
                continue
            threats.append((k, lk))
            if k < lk.producer:
                pairs.add((k, lk.producer))
            elif k > lk.consumer:
                pairs.add((lk.consumer, k))
            else:   # cannot happen in a valid plan; kept as a guard
                raise PlanError(f"step {k} {g.step} undoes {lk} between producer and consumer")
    pairs.discard((0, 0))
    return CausalPlan(tuple(g.step for g in ground), ground, tuple(links),
                      _reduction(pairs, goal + 1), tuple(threats))


def from_files(domain_path, problem_path, steps):
    return causal_plan(pddl.load_problem(problem_path, pddl.load_domain(domain_path)), steps)
