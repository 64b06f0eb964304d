"""`make bench`: timing figures, each printed with the baseline measured in the same run.

- LCM round trip per control tick: a Python plant publishes a state and waits for the
  runtime's command, against a Python echo of the same message sizes (the transport's floor).
- Lock-step episodes over LCM: simulated time per wall time (the real-time factor of the whole
  loop: simulator, runtime and two LCM hops per tick), and wall time per episode.
- The runtime core's code and static data (`size` on build/runtime/libsr_core.a).
- The planning path: plan request -> first motor command, against the planner alone.

Runs in a private network namespace. Writes build/bench/foundation.json.
"""
import json
import statistics
import subprocess
import sys
import threading
import time

import lcm

from seamless.domain import scenario
from seamless.native import import_lcm_types
from seamless.paths import BUILD, SCENARIOS, SR_RUNTIME
from seamless.run import episode, netns
from seamless.run.session import Session

ROUND_TRIPS = 2000          # bounded in count ...
ROUND_TRIP_WALL_LIMIT = 60  # ... and in time [s]


def _percentile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def _ping(lc, publish, received, n):
    samples = []
    deadline = time.monotonic() + ROUND_TRIP_WALL_LIMIT
    for tick in range(n):
        if time.monotonic() > deadline:
            break
        t0 = time.perf_counter()
        publish(tick)
        while received[0] < tick:
            if lc.handle_timeout(100) == 0 and time.monotonic() > deadline:
                break
        samples.append(time.perf_counter() - t0)
    return samples


def round_trip_runtime(sr, n):
    """State -> sr_runtime -> command, as seen by a Python plant."""
    lc = lcm.LCM()
    received = [-1]

    def on_cmd(_, data):
        c = sr.cmd_t.decode(data)
        if c.tick >= 0:
            received[0] = max(received[0], c.tick)

    lc.subscribe("SR_CMD", on_cmd)
    status = []
    lc.subscribe("SR_RT_STATUS", lambda c, d: status.append(sr.runtime_status_t.decode(d)))
    proc = subprocess.Popen([str(SR_RUNTIME), "--quiet"])
    try:
        end = time.monotonic() + 5
        while not status and time.monotonic() < end:
            lc.handle_timeout(20)
        s = sr.state_t()
        s.domain, s.robot = sr.state_t.DOMAIN_SOCCER, sr.state_t.ROBOT_ROLLER
        s.robot_x, s.robot_y, s.ball_x, s.ball_y = 0.0, 0.0, 3.0, 1.0

        def publish(tick):
            s.tick, s.utime = tick, tick * 10000
            lc.publish("SR_STATE", s.encode())

        return _ping(lc, publish, received, n)
    finally:
        proc.terminate()
        proc.wait(timeout=5)


def round_trip_echo(sr, n):
    """The same exchange with a Python echo in a thread: LCM's own cost, the baseline."""
    lc, peer = lcm.LCM(), lcm.LCM()
    received = [-1]
    stop = threading.Event()
    cmd = sr.cmd_t()

    def echo(_, data):
        cmd.tick = sr.state_t.decode(data).tick
        peer.publish("ECHO_CMD", cmd.encode())

    def on_cmd(_, data):
        received[0] = max(received[0], sr.cmd_t.decode(data).tick)

    peer.subscribe("ECHO_STATE", echo)
    lc.subscribe("ECHO_CMD", on_cmd)

    def serve():
        while not stop.is_set():
            peer.handle_timeout(50)

    th = threading.Thread(target=serve, daemon=True)
    th.start()
    s = sr.state_t()

    def publish(tick):
        s.tick = tick
        lc.publish("ECHO_STATE", s.encode())

    try:
        return _ping(lc, publish, received, n)
    finally:
        stop.set()
        th.join(timeout=2)


def episodes(files):
    out = []
    with Session() as session:
        for f in files:
            sc = scenario.load(f)
            r = episode.run(session, sc)
            sim_time = r["ticks"] * 0.010
            out.append({"scenario": sc.name, "ticks": r["ticks"], "sim_time": sim_time,
                        "wall_time": r["wall_time"], "success": r["success"],
                        "realtime_factor": sim_time / r["wall_time"]})
    return out


PLAN_EPISODES = 5


def plan_latency(n=PLAN_EPISODES):
    """Plan request -> first motor command on the planning path (runtime --await-plan, the
    planner node, Fast Downward), against Fast Downward alone on the same anchored problem
    in this run (the baseline: what the rest of the path adds to the planner)."""
    from seamless.plan import anchoring, node as plan_node
    f = SCENARIOS / "plan" / "soccer_dribble.json"
    sc = scenario.load(f)
    lat, to_plan = [], []
    with Session(runtime_args=episode.runtime_args(sc)) as session:
        for _ in range(n):
            r = episode.run(session, sc, mode="refined")
            if r["plan"]["request_to_first_command"] is not None:
                lat.append(r["plan"]["request_to_first_command"])
                to_plan.append(r["plan"]["request_to_plan"])
    belief = anchoring.Belief.from_scenario(sc)
    _, symbols = anchoring.task_world(sc.plan.problem_path, (sc.goal.x, sc.goal.y, sc.goal.phi))
    alone = []
    for _ in range(n):
        res = plan_node.make_plan(sc.plan.domain_path, sc.plan.problem_path, belief, symbols)
        alone.append(res.planning_time)
    return {"n": len(lat), "request_to_first_command_s": statistics.median(lat) if lat else None,
            "request_to_plan_s": statistics.median(to_plan) if to_plan else None,
            "planner_alone_s": statistics.median(alone), "samples": lat}


def core_size():
    lib = BUILD / "runtime" / "libsr_core.a"
    text = subprocess.run(["size", "--totals", str(lib)], capture_output=True, text=True,
                          check=True).stdout.strip().splitlines()[-1].split()
    return {"text": int(text[0]), "data": int(text[1]), "bss": int(text[2])}


def main():
    again = netns.reexec_inside(["-m", "seamless.study.bench"])
    if again is not None:
        return again
    sr = import_lcm_types()
    rt = round_trip_runtime(sr, ROUND_TRIPS)
    echo = round_trip_echo(sr, ROUND_TRIPS)
    eps = episodes(sorted((SCENARIOS / "soccer").glob("*.json")))
    res = {
        "round_trip_runtime_s": {"n": len(rt), "median": statistics.median(rt),
                                 "p99": _percentile(rt, 0.99)},
        "round_trip_echo_s": {"n": len(echo), "median": statistics.median(echo),
                              "p99": _percentile(echo, 0.99)},
        "episodes": eps,
        "core_size_bytes": core_size(),
        "plan_latency": plan_latency(),
    }
    rtm, em = res["round_trip_runtime_s"]["median"], res["round_trip_echo_s"]["median"]
    print("LCM round trip per control tick (Python plant <-> process, udpm, private netns)")
    print(f"  sr_runtime      median {rtm * 1e6:8.1f} us  p99 "
          f"{res['round_trip_runtime_s']['p99'] * 1e6:8.1f} us  n={len(rt)}")
    print(f"  Python echo     median {em * 1e6:8.1f} us  p99 "
          f"{res['round_trip_echo_s']['p99'] * 1e6:8.1f} us  n={len(echo)}  (baseline)")
    print(f"  ratio runtime/echo: {rtm / em:.2f}; runtime round trip = "
          f"{rtm / 0.010 * 100:.1f}% of the 10 ms control period")
    print("\nLock-step episodes (sr_sim + sr_runtime over LCM), real-time factor = sim/wall")
    for e in eps:
        print(f"  {e['scenario']:<22} {e['sim_time']:6.2f} s simulated in "
              f"{e['wall_time']:6.3f} s wall: x{e['realtime_factor']:6.1f}"
              f"{'' if e['success'] else '  (FAILED)'}")
    tot_sim = sum(e["sim_time"] for e in eps)
    tot_wall = sum(e["wall_time"] for e in eps)
    res["episodes_realtime_factor"] = tot_sim / tot_wall
    print(f"  all: x{tot_sim / tot_wall:.1f} real time; mean wall per episode "
          f"{tot_wall / len(eps):.3f} s")
    pl = res["plan_latency"]
    print("\nPlanning path, soccer (scenarios/plan/soccer_dribble.json, refined), median of "
          f"{pl['n']}")
    if pl["request_to_first_command_s"] is not None:
        print(f"  plan request -> first motor command {pl['request_to_first_command_s'] * 1e3:7.1f}"
              f" ms (request -> plan received {pl['request_to_plan_s'] * 1e3:.1f} ms)")
    print(f"  anchoring + Fast Downward + links alone {pl['planner_alone_s'] * 1e3:7.1f} ms"
          "  (baseline)")
    if pl["request_to_first_command_s"] is not None:
        print(f"  ratio end-to-end/planner: {pl['request_to_first_command_s'] / pl['planner_alone_s']:.2f}")
    cs = res["core_size_bytes"]
    print(f"\nRuntime core (libsr_core.a): code {cs['text']} B, data {cs['data']} B, "
          f"bss {cs['bss']} B")
    out = BUILD / "bench"
    out.mkdir(parents=True, exist_ok=True)
    (out / "foundation.json").write_text(json.dumps(res, indent=2) + "\n")
    print(f"\nwritten {out / 'foundation.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
