"""One episode: a chain executed by the runtime on the simulator, summarised as JSON.

A soccer scenario file (its fixed chain, or its PDDL task on the planning path), or a
letter drawn by the arm. The JSON (docs/design.md, "Episode JSON"): per action its name,
parameters (bound and chosen), predicted and executed duration, what became of its
refinement and why; the total executed duration; success; and the refinement's wall time.
"""
import math
from types import SimpleNamespace

from seamless import native
from seamless.domain import arm, letters, soccer
from seamless.native import status_name, status_text
from seamless.run.session import max_ticks, reset_message

# Success is judged by the plant, not by the runtime: the ball must end near the goal.
BALL_GOAL_TOLERANCE = 0.30   # [m]
ROBOT_GOAL_TOLERANCE = 0.30  # [m], a plan without a ball: the robot's centre at the end


def run(session, scenario, mode="default", log_path=None):
    """Execute `scenario` in `session` and return the episode's JSON object. A scenario that
    names a PDDL problem runs the planning path (the session's runtime must run with
    --await-plan: `runtime_args(scenario)`)."""
    if scenario.plan is not None:
        return run_planned(session, scenario, mode, log_path)
    sr = session.sr
    chain = soccer.chain(scenario, seq=0, epoch=0, mode=native.modes()[mode])
    trace = session.run(chain, reset_message(sr, scenario), max_ticks(scenario),
                        log_path=log_path)
    return summarise(scenario, mode, trace, log_path)


def runtime_args(scenario):
    """The sr_runtime options an episode of `scenario` needs."""
    return ["--await-plan"] if scenario.plan is not None else []


def run_planned(session, scenario, mode, log_path=None):
    """The planning path: the runtime asks, the planner node anchors its belief state and
    plans, the runtime instantiates the plan through its binding table and executes."""
    from seamless.plan import bindings
    g = scenario.goal
    session.start_plan_node(scenario.plan, (g.x, g.y, g.phi), native.modes()[mode])
    trace = session.run_plan(reset_message(session.sr, scenario), max_ticks(scenario),
                             log_path=log_path)
    if trace.plan is None:
        raise RuntimeError(f"{scenario.source}: no plan arrived (the planner node's log: "
                           f"{session.log_dir / 'plan_node.stderr'})")
    out = summarise(scenario, mode, trace, log_path)
    chain = trace.chain_report
    if scenario.plan.domain != "soccer" and chain is not None:
        # No ball to deliver: the robot must end where the last action was to take it.
        last = chain.actions[chain.n_actions - 1]
        final = final_world(trace)
        err = None if final is None else math.hypot(final.robot_x - last.value[4],
                                                    final.robot_y - last.value[5])
        ok = len(out["actions"]) == chain.n_actions and \
            all(a["status"] == "SR_OK" for a in out["actions"])
        out.update(ball_goal_error=None, robot_goal_error=err,
                   success=bool(ok and not trace.timed_out and trace.lost is None
                                and err is not None
                                and err <= ROBOT_GOAL_TOLERANCE))
    b = bindings.by_id(trace.plan.domain)
    names = {i: b.operators[s.op].name for i, s in enumerate(trace.plan.steps[:trace.plan.n_steps])}
    out["plan"] = {
        "domain": scenario.plan.domain, "problem": scenario.plan.problem,
        "seq": trace.plan.seq,
        "steps": [names[i] for i in range(trace.plan.n_steps)],
        "requests": len(trace.plan_requests),
        "request_to_plan": trace.plan_wall - trace.plan_request_wall,
        "request_to_first_command": None if trace.first_cmd_wall is None else
        trace.first_cmd_wall - trace.plan_request_wall,
    }
    return out


def final_world(trace):
    """The world at the chain's last tick (the end tick of its last event; with no event, the
    latest tick): from the simulator's paused status, which reports that tick's state as the
    simulator published it (trace.sim_final), so that a state lost on the way here costs
    nothing; from the received state of that tick only when no such status came (an old
    simulator). An object with tick, robot_x, robot_y, ball_x, ball_y; None if neither."""
    end_tick = trace.events[-1].end_tick if trace.events else None
    st = trace.sim_final
    if st is not None and st.final_tick >= 0 and (end_tick is None or st.final_tick == end_tick):
        return SimpleNamespace(tick=st.final_tick, robot_x=st.robot_x, robot_y=st.robot_y,
                               ball_x=st.ball_x, ball_y=st.ball_y, source="sim_status")
    # The plant runs on (commanded to stand still) until the pause arrives, a number of
    # ticks that depends on the machine's load: the state of the end tick, not the last one.
    if end_tick is not None:
        return next((s for s in trace.states if s.tick == end_tick), None)
    return trace.states[-1] if trace.states else None


# What became of an action's refinement (refinement.outcome), in words.
OUTCOME_WORDS = {
    "ran_and_chose": "ran and chose",         # SR_OK and free values chosen
    "ran_nothing_free": "ran, nothing free",  # SR_OK, no value left to choose
    "did_not_run": "did not run",             # an error status: the action ran on its fill
    "no_report": "no report",                 # its refine_report_t never arrived
    "not_in_mode": "not in this mode",        # default mode does not refine
}


def _refinement_outcome(rep, mode):
    if rep is None:
        return "not_in_mode" if mode == "default" else "no_report"
    if rep.status != native.SR_OK:
        return "did_not_run"
    return "ran_and_chose" if rep.n_vars else "ran_nothing_free"


def _refinement_reason(outcome, rep, without_model):
    """Why, in plain words (the one place for them): an error status in the runtime's own
    words (sr/status.h), SR_E_NO_MODEL with the actions it lacked a model of."""
    if outcome == "not_in_mode":
        return "default mode keeps the default fill"
    if outcome == "no_report":
        return "the runtime's refinement report (SR_REFINE) for this action never arrived"
    if outcome == "ran_nothing_free":
        return "every value it would choose is bound or measured at the action's start"
    if outcome == "ran_and_chose":
        deadline = "; the deadline, not the evaluation budget, ended it"
        return f"{rep.n_vars} free value{'s' if rep.n_vars != 1 else ''}" \
            f"{deadline if rep.deadline_hit else ''}"
    if status_name(rep.status) == "SR_E_NO_MODEL" and without_model:
        return f"no model of {' or '.join(without_model)} is linked into the runtime"
    return status_text(rep.status).partition(": ")[2]


def _refinement_json(rep, mode, without_model=()):
    """The refinement run as an action started (refine_report_t): none in default mode;
    status None if a greedy or refined action's report never arrived. outcome and reason:
    what became of it and why. without_model: the actions it covered that have no model."""
    outcome = _refinement_outcome(rep, mode)
    reason = _refinement_reason(outcome, rep, without_model)
    if rep is None:
        return {"status": "SR_OK" if mode == "default" else None, "outcome": outcome,
                "reason": reason, "free_values": 0,
                "evaluations": 0, "wall_time": 0.0, "deadline_hit": False,
                "predicted_at_start": None, "predicted_chosen": None}
    return {
        "status": status_name(rep.status),
        "outcome": outcome,
        "reason": reason,
        "free_values": rep.n_vars,
        "evaluations": rep.evals,
        "wall_time": rep.wall_us * 1e-6,
        "deadline_hit": bool(rep.deadline_hit),
        "predicted_at_start": rep.cost_start if rep.n_vars else None,
        "predicted_chosen": rep.cost if rep.n_vars else None,
    }


def refinement_words(ref):
    """One action's refinement in words: "did not run: SR_E_NO_MODEL: no model of ...",
    "ran and chose: 2 free values (predicted 8.75 s at the start, 8.07 s as chosen)"."""
    status = f"{ref['status']}: " if ref["outcome"] == "did_not_run" else ""
    cost = "" if ref["predicted_chosen"] is None else \
        f" (predicted {ref['predicted_at_start']:.2f} s at the start, " \
        f"{ref['predicted_chosen']:.2f} s as chosen, {ref['evaluations']} evaluations)"
    return f"{OUTCOME_WORDS[ref['outcome']]}: {status}{ref['reason']}{cost}"


def refinement_summary(actions, mode):
    """The episode's refinement in one line; None in default mode. When no action's
    refinement ran: "refinement did not run (refined mode): SR_E_... at actions ...: why"."""
    if mode == "default":
        return None
    if not actions:
        return f"refinement did not run ({mode} mode): no action started"
    groups = {}   # (outcome, status, reason) -> action indices
    for a in actions:
        r = a["refinement"]
        key = (r["outcome"], r["status"] if r["outcome"] == "did_not_run" else None,
               r["reason"] if r["outcome"] in ("did_not_run", "no_report") else None)
        groups.setdefault(key, []).append(a["index"])
    ran = sum(len(i) for (o, _, _), i in groups.items() if o.startswith("ran_"))
    parts = []
    for (outcome, status, reason), idx in groups.items():
        where = f"action{'s' if len(idx) > 1 else ''} {', '.join(map(str, idx))}"
        if outcome == "did_not_run" and not ran:
            parts.append(f"{status} at {where}: {reason}")
        else:
            why = "".join(f": {x}" for x in (status, reason) if x)
            parts.append(f"{OUTCOME_WORDS[outcome]} at {where}{why}")
    head = f"refinement ran at {ran} of {len(actions)} actions" if ran else \
        "refinement did not run"
    return f"{head} ({mode} mode): " + "; ".join(parts)


def _without_model(chain, events, mode):
    """{action index: names of the actions its refinement covers (greedy: it; refined: it
    and the rest) that have no model}: those whose events carry no prediction (the runtime
    predicts every action it has a model of, exec_event_t.predicted_duration)."""
    predicted = {e.name for e in events if e.predicted_duration >= 0}
    unmodelled = {e.name for e in events if e.predicted_duration < 0} - predicted
    names = {t: n for n, t in native.action_types().items()}
    out = {}
    for i in range(chain.n_actions):
        last = chain.n_actions if mode == "refined" else i + 1
        covered = dict.fromkeys(names.get(chain.actions[k].type) for k in range(i, last))
        out[i] = [n for n in covered if n in unmodelled]
    return out


def _action_json(ev, chain_action, mode, rep=None, without_model=()):
    """One action's JSON: its event, and from the runtime's chain report which parameters
    were free and the range each had (intersected over its id by the runtime)."""
    names = soccer.PARAMS
    n = ev.n_params
    params = {names[i]: ev.param[i] for i in range(n)}
    is_free = list(chain_action.is_free) if chain_action is not None else [False] * n
    free = [{"id": ev.param_id[i], "name": names[i],
             "range": [chain_action.lo[i], chain_action.hi[i]], "value": ev.param[i]}
            for i in range(n) if is_free[i]]
    return {
        "name": ev.name,
        "index": ev.action_index,
        "params": params,
        "param_ids": {names[i]: ev.param_id[i] for i in range(n)},
        "free": free,
        "predicted_duration": ev.predicted_duration if ev.predicted_duration >= 0 else None,
        "refinement": _refinement_json(rep, mode, without_model),
        "executed_duration": ev.executed_duration,
        "start_tick": ev.start_tick,
        "end_tick": ev.end_tick,
        "status": status_name(ev.status),
        "status_text": status_text(ev.status),
    }


def _unique_free(actions):
    seen, out = set(), []
    for a in actions:
        for f in a["free"]:
            if f["id"] not in seen:
                seen.add(f["id"])
                out.append(dict(f, action=a["name"]))
    return out


def free_values(result):
    """{name: chosen value} of an episode's free parameters (its JSON object)."""
    return {f["name"]: f["value"] for f in result["free_parameters"]}


def _predicted_total(actions):
    p = [a["predicted_duration"] for a in actions]
    return None if not p or any(v is None for v in p) else sum(p)


def summarise(scenario, mode, trace, log_path=None):
    """The episode's JSON from what the runtime and the simulator reported: the chain report
    (the chain as executed, its free ranges), the events, the refinement reports, and the
    simulator's final status (the world at the chain's last tick: final_world)."""
    reports = {rep.action_index: rep for rep in trace.refinements}
    chain = trace.chain_report
    if chain is None:
        raise RuntimeError(f"{scenario.source}: the runtime's chain report "
                           "(SR_CHAIN_REPORT) never arrived")
    without_model = _without_model(chain, trace.events, mode)
    actions = [_action_json(ev, chain.actions[ev.action_index], mode,
                            reports.get(ev.action_index), without_model[ev.action_index])
               for ev in trace.events]
    final = final_world(trace)   # the world at the chain's last tick
    goal_error = math.hypot(final.ball_x - scenario.goal.x, final.ball_y - scenario.goal.y) \
        if final is not None else None
    all_ok = (len(actions) == chain.n_actions and all(a["status"] == "SR_OK" for a in actions))
    success = bool(all_ok and not trace.timed_out and trace.lost is None
                   and goal_error is not None and goal_error <= BALL_GOAL_TOLERANCE)
    # One tick = one control period; a lock-stepped episode's time is the plant's time.
    return {
        "scenario": scenario.name,
        "file": scenario.source,
        "domain": scenario.domain,
        "robot": scenario.robot_type,
        "mode": mode,
        "actions": actions,
        # One entry per free id, from the action that chose it (the next one starts from
        # the measured state, which it reports as executed).
        "free_parameters": _unique_free(actions),
        "total_executed_duration": sum(a["executed_duration"] for a in actions),
        "success": success,
        "ball_final": None if final is None else {"x": final.ball_x, "y": final.ball_y},
        "ball_goal_error": goal_error,
        "runtime_state": None if trace.final_status is None else int(trace.final_status.state),
        "timed_out": trace.timed_out,
        "lost": trace.lost,
        "link": trace.link,
        "ticks": 0 if final is None else int(final.tick),
        "predicted_total_duration": _predicted_total(actions),
        "refinement_wall_time": None if mode == "default" else
        sum(a["refinement"]["wall_time"] for a in actions),
        "refinement_evaluations": None if mode == "default" else
        sum(a["refinement"]["evaluations"] for a in actions),
        "refinement_summary": refinement_summary(actions, mode),
        "wall_time": trace.wall_time,
        "log": None if log_path is None else str(log_path),
    }


def run_letter(session, letter, mode="default", seq=None, velocities=None, centre=(0.0, 0.0)):
    """Draw one letter with the arm (a session of domain "arm"); the episode's JSON
    object."""
    sr = session.sr
    path = letters.joint_path(letter, centre=centre)
    c = arm.chain(path, mode=native.modes()[mode], velocities=velocities)
    max_ticks = 3000
    trace = session.run(c, arm.reset_message(sr, path[0]), max_ticks, seq=seq)
    evs = trace.events
    ok = len(evs) == c.n_actions and all(e.status == 0 for e in evs) and \
        not trace.timed_out and trace.lost is None
    stops, jerk = arm.smoothness(trace.states, evs)
    free = {}
    for e in evs:
        is_free = list(e.is_free)   # lcm-gen's Python decodes boolean arrays as a map
        for i in range(e.n_params):
            if is_free[i] and i >= 4:
                free[e.param_id[i]] = e.param[i]
    reports = {r.action_index: r for r in trace.refinements}
    return {
        "letter": letter, "mode": mode, "success": ok,
        "way_points": len(path),
        "total_executed_duration": sum(e.executed_duration for e in evs),
        "predicted_total_duration": (sum(e.predicted_duration for e in evs)
                                     if evs and all(e.predicted_duration >= 0 for e in evs)
                                     else None),
        "stops": stops, "interior_way_points": len(path) - 2,
        "squared_jerk": jerk,
        "free_velocities": {str(k): v for k, v in sorted(free.items())},
        "refinement_wall_time": sum(r.wall_us for r in trace.refinements) * 1e-6,
        "refinement_status": sorted({status_name(r.status) for r in reports.values()}),
        "lost": trace.lost, "link": trace.link,
        "actions": [{"index": e.action_index, "executed_duration": e.executed_duration,
                     "predicted_duration": e.predicted_duration,
                     "status": status_name(e.status)} for e in evs],
        "joint_path": [list(s.q) for s in trace.states[::2]
                       if not evs or s.tick <= evs[-1].end_tick],
        "wall_time": trace.wall_time,
    }
