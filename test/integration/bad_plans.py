"""Bad plan messages against a real runtime (--await-plan) and simulator, over udpm; run
inside a private network namespace (test_plan_episode.py). Prints a JSON report.

For each case a plan the node would send is corrupted in one way and published on SR_PLAN;
the runtime must answer with a plan request naming the plan and the status, and must never
command a motion meanwhile (every SR_CMD of the episode is a stop). Then the good plan: the
robot moves. Every wait is bounded."""
import json
import math
import sys
import time

import lcm

from seamless.domain import scenario
from seamless.native import status_name
from seamless.paths import SCENARIOS
from seamless.plan import anchoring, node as plan_node
from seamless.run.session import Session, reset_message

SC = scenario.load(SCENARIOS / "plan" / "soccer_dribble.json")
TASK = SC.plan


def corrupt(name, m):
    if name == "unknown operator":
        m.steps[0].op = 99
    elif name == "wrong arity":
        m.steps[1].n_args = 1
    elif name == "unknown symbol":
        m.steps[0].args[1] = m.n_symbols + 3
    elif name == "wrong symbol kind":
        m.symbols[m.steps[0].args[1]].kind = 7
    elif name == "empty range":
        lk = m.links[0]
        lk.n_ranges, lk.param[0], lk.lo[0], lk.hi[0] = 1, 7, 0.5, 0.6   # vtrag vs [0, 0.3]
    elif name == "not finite":
        m.symbols[0].coord[0] = math.nan
    elif name == "unknown domain":
        m.domain = 77
    elif name == "link out of order":
        m.links[0].producer = 2
    return m


EXPECTED = {
    "unknown operator": "SR_E_PLAN_OPERATOR",
    "wrong arity": "SR_E_PLAN_ARITY",
    "unknown symbol": "SR_E_PLAN_SYMBOL",
    "wrong symbol kind": "SR_E_PLAN_SYMBOL",
    "empty range": "SR_E_RANGE_EMPTY",
    "not finite": "SR_E_NOT_FINITE",
    "unknown domain": "SR_E_PLAN_DOMAIN",
    "link out of order": "SR_E_PLAN_LINK",
}


def main():
    report = {"cases": {}}
    with Session(runtime_args=["--await-plan"]) as s:
        sr = s.sr
        requests, moving = [], [0]
        s.lc.subscribe(s.channel("SR_PLAN_REQUEST"),
                       lambda ch, data: requests.append(sr.plan_request_t.decode(data)))
        cmd_lc = lcm.LCM(s.cmd_url)

        def on_cmd(ch, data):
            c = sr.cmd_t.decode(data)
            if not c.flags & sr.cmd_t.FLAG_STOP and (c.v != 0.0 or c.omega != 0.0):
                moving[0] += 1
        cmd_lc.subscribe(s.channel("SR_CMD"), on_cmd)

        def pump(until, timeout):
            end = time.monotonic() + timeout
            while time.monotonic() < end:
                s._check_alive()
                s._handle(5)
                cmd_lc.handle_timeout(1)
                if until():
                    return True
            return False

        reset = reset_message(sr, SC)
        reset.op, reset.seq, reset.lockstep, reset.max_ticks = sr.sim_ctrl_t.OP_RESET, 5, \
            True, 6000
        s._publish("SR_SIM_CTRL", reset)
        if not pump(lambda: any(r.epoch == 5 for r in requests), 10.0):
            raise SystemExit("no plan request after the reset")
        first = next(r for r in requests if r.epoch == 5)
        belief = anchoring.Belief.from_state(first.state)
        _, symbols = anchoring.task_world(TASK.problem_path, (SC.goal.x, SC.goal.y, SC.goal.phi))
        good = plan_node.make_plan(TASK.domain_path, TASK.problem_path, belief, symbols)

        for i, name in enumerate(EXPECTED):
            seq = 100 + i
            m = corrupt(name, plan_node.plan_message(good, seq, 5, 2))
            n0 = len(requests)
            s.lc.publish(s.channel("SR_PLAN"), m.encode())
            ok = pump(lambda: any(r.plan_seq == seq for r in requests[n0:]), 5.0)
            r = next((r for r in requests[n0:] if r.plan_seq == seq), None)
            report["cases"][name] = {
                "expected": EXPECTED[name],
                "status": status_name(r.status) if ok else None,
                "step": r.step if ok else None, "link": r.link if ok else None,
                "moving_commands": moving[0]}

        # A truncated message does not decode: counted and dropped, nothing else.
        data = plan_node.plan_message(good, 200, 5, 2).encode()
        s.lc.publish(s.channel("SR_PLAN"), data[:len(data) // 2])
        pump(lambda: False, 0.3)
        report["truncated_moving_commands"] = moving[0]

        s.lc.publish(s.channel("SR_PLAN"), plan_node.plan_message(good, 300, 5, 2).encode())
        pump(lambda: moving[0] > 0, 10.0)
        report["good_plan_moves"] = moving[0] > 0
        del cmd_lc
    print(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
