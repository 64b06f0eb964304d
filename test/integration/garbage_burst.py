"""A garbage burst at the runtime's LCM boundary with a valid 100 Hz state stream interleaved
(issue 13, item 3), played by a Python plant in a private netns (no simulator).

A chain runs on the states; between them go bursts of malformed messages, N_GARBAGE on
SR_STATE and N_GARBAGE_CHAIN on SR_CHAIN, published by a second process of this script
(`garbage START` mode) so that the states keep their 100 Hz whatever a burst costs the
publisher; its bursts end before the stream does. At the end a second chain (another epoch) is
published right after the last state: the runtime loads it at once and its status, sent on
loading, carries the counters of everything before it (one LCM instance, one FIFO), before
the stale-input watchdog could fire. Prints one JSON object; test_garbage_burst.py asserts.

Usage: garbage_burst.py [LCM_URL_QUERY]  (default recv_buf_size=4194304; "" for none)
       garbage_burst.py garbage START URL  (the burst publisher; START: CLOCK_MONOTONIC, s)
"""
import gc
import json
import os
import random
import subprocess
import sys
import time

import lcm

from seamless.domain import soccer
from seamless.domain.scenario import parse
from seamless.native import import_lcm_types
from seamless.paths import SR_RUNTIME
from soccer_states import state, stop_runtime

N_TICKS = 300              # 3 s of states at 100 Hz
PERIOD = 0.010
# malformed messages on SR_STATE and on SR_CHAIN (GARBAGE_BURST_N, _CHAIN: for a baseline)
N_GARBAGE = int(os.environ.get("GARBAGE_BURST_N", "10000"))
N_GARBAGE_CHAIN = int(os.environ.get("GARBAGE_BURST_N_CHAIN", "500"))
N_BURSTS = int(os.environ.get("GARBAGE_BURST_BURSTS", "100"))             # bursts, over the first BURST_SPAN of the stream
BURST_SPAN = 0.8
WALL_LIMIT = 15.0          # the whole script, seconds

GARBAGE = len(sys.argv) > 1 and sys.argv[1] == "garbage"
if GARBAGE:
    URL = sys.argv[3]
else:
    query = sys.argv[1] if len(sys.argv) > 1 else "recv_buf_size=4194304"
    URL = "udpm://239.255.76.67:7667?ttl=0" + ("&" + query if query else "")
T0 = time.monotonic()


def realtime(prio):
    """SCHED_FIFO at prio for this process (and the threads it starts), as a robot runs its
    control loop; False where not permitted."""
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(prio))
        return True
    except (PermissionError, OSError, AttributeError):
        return False


# The state stream and the runtime run SCHED_FIFO (the stream above the runtime, so that the
# states leave on time whatever the runtime does with a burst), the burst
# publisher does not: on a loaded 2-core machine a 15 ms watchdog is otherwise at the mercy
# of other jobs' scheduling, not of the burst (docs/protocol.md, "What is counted where").
RT = False if GARBAGE or os.environ.get("GARBAGE_BURST_NO_RT") else realtime(30)
sr = import_lcm_types()
lc = lcm.LCM(URL)
SCENARIO = {"format": "seamless-scenario/1", "domain": "soccer",
            "robot": {"x": 0.0, "y": 1.0, "phi": 0.0}, "ball": {"x": 3.0, "y": 1.0},
            "goal": {"x": 1.0, "y": 3.0, "phi": 2.6}}


rng = random.Random(13)


def garbage_state(i, tick):
    """Malformed on SR_STATE: every kind fails to decode or validate (none is of another
    epoch, which the runtime would answer instead)."""
    kind = i % 6
    if kind == 0:
        return bytes(rng.getrandbits(8) for _ in range(rng.randrange(0, 120)))
    if kind == 1:
        return state(tick, 5).encode()[: rng.randrange(0, 60)]          # truncated
    if kind == 2:
        return state(tick, 5, robot_x=float("nan")).encode()            # not finite
    if kind == 3:
        return state(tick, 5).encode() + b"\x00"                        # trailing byte
    if kind == 4:
        return state(-1, 5).encode()                                    # negative tick
    return state(tick, 5, domain=sr.state_t.DOMAIN_SOCCER + 7).encode()  # another domain


def garbage_chain(i, good):
    """Malformed on SR_CHAIN: none decodes (a chain that decodes and is refused would stop
    the running one, which is another test's matter)."""
    if i % 2 == 0:
        return good[: rng.randrange(0, len(good))]
    return bytes(rng.getrandbits(8) for _ in range(rng.randrange(1, 200)))




def run_garbage(start):
    """The burst publisher: N_BURSTS bursts from `start` over BURST_SPAN of the stream;
    prints what it sent and when it finished."""
    good = soccer.chain(parse(SCENARIO), seq=7, epoch=5).encode()
    per = [N_GARBAGE // N_BURSTS + (k < N_GARBAGE % N_BURSTS) for k in range(N_BURSTS)]
    per_chain = [N_GARBAGE_CHAIN // N_BURSTS + (k < N_GARBAGE_CHAIN % N_BURSTS)
                 for k in range(N_BURSTS)]
    bursts, g = [], 0
    for k in range(N_BURSTS):     # made before the stream starts
        msgs = []
        for j in range(per[k]):
            msgs.append(("SR_STATE", garbage_state(g, 10 + k)))
            g += 1
            if j % 10 == 0 and j // 10 < per_chain[k]:
                msgs.append(("SR_CHAIN", garbage_chain(j, good)))
        bursts.append(msgs)
    sent = {"garbage_state": 0, "garbage_chain": 0}
    burst_s = []
    span = N_TICKS * PERIOD * BURST_SPAN
    for k, msgs in enumerate(bursts):
        at = start + (k + 0.5) * span / N_BURSTS
        while time.monotonic() < at:
            if time.monotonic() - T0 > WALL_LIMIT:
                raise SystemExit("the bursts ran out of time")
            time.sleep(min(0.002, max(0.0, at - time.monotonic())))
        t = time.monotonic()
        for ch, data in msgs:
            lc.publish(ch, data)
            sent["garbage_state" if ch == "SR_STATE" else "garbage_chain"] += 1
        burst_s.append(time.monotonic() - t)
    print(json.dumps({"sent": sent, "done": time.monotonic(),
                      "max_burst_ms": round(max(burst_s, default=0.0) * 1e3, 2)}))


if GARBAGE:
    run_garbage(float(sys.argv[2]))
    sys.exit(0)

seen = {"status": None, "statuses": [], "cmd_ticks": []}


def on_status(c, d):
    s = sr.runtime_status_t.decode(d)
    seen["status"] = s
    seen["statuses"].append(s)


lc.subscribe("SR_RT_STATUS", on_status)
lc.subscribe("SR_CMD", lambda c, d: seen["cmd_ticks"].append((sr.cmd_t.decode(d).tick,
                                                               time.monotonic())))
# GARBAGE_BURST_LCM_QUEUE: the runtime's --lcm-queue (default: its own), to see liblcm drop.
QUEUE = os.environ.get("GARBAGE_BURST_LCM_QUEUE")
proc = subprocess.Popen([str(SR_RUNTIME), "--lcm", URL, "--quiet",
                         *(["--lcm-queue", QUEUE] if QUEUE else [])], stderr=subprocess.PIPE,
                        preexec_fn=(lambda: realtime(20)) if RT else None)
out = {"url": URL, "rt": RT}


def udp_errors():
    """This namespace's UDP receive-buffer overflows and input errors (/proc/net/snmp)."""
    with open("/proc/net/snmp") as f:
        rows = [line.split() for line in f if line.startswith("Udp:")]
    named = dict(zip(rows[0][1:], map(int, rows[1][1:])))
    return {"RcvbufErrors": named.get("RcvbufErrors", 0), "InErrors": named.get("InErrors", 0)}


def wait(cond, seconds, what):
    end = time.monotonic() + seconds
    while not cond():
        if time.monotonic() > end or proc.poll() is not None or time.monotonic() - T0 > WALL_LIMIT:
            raise SystemExit(f"timed out waiting for {what} (runtime rc={proc.poll()})")
        lc.handle_timeout(5)


try:
    before_udp = udp_errors()
    wait(lambda: seen["status"] is not None, 5, "the first runtime status")
    sc = parse(SCENARIO)
    good = soccer.chain(sc, seq=7, epoch=5).encode()
    final = soccer.chain(sc, seq=8, epoch=6).encode()
    lc.publish("SR_CHAIN", good)
    wait(lambda: seen["status"].chain_seq == 7, 3, "the chain accepted")
    base = seen["status"]
    seen["statuses"].clear()
    seen["cmd_ticks"].clear()

    # N_TICKS states, and more (up to 3 times as many) while the publisher is not done yet:
    # the bursts always end before the stream does.
    states = [state(tick, 5).encode() for tick in range(3 * N_TICKS)]
    start = time.monotonic() + 1.0   # the publisher makes its bursts meanwhile
    pub = subprocess.Popen([sys.executable, __file__, "garbage", repr(start), URL],
                           stdout=subprocess.PIPE, text=True,
                           preexec_fn=(lambda: os.sched_setscheduler(
                               0, os.SCHED_OTHER, os.sched_param(0))) if RT else None)
    n_sent = 0
    sent_at = []                 # when each state left
    gc.disable()                 # no collector pause in the stream
    for tick in range(3 * N_TICKS):
        if tick >= N_TICKS and pub.poll() is not None:
            break
        deadline = start + tick * PERIOD
        while time.monotonic() < deadline:
            lc.handle_timeout(max(0, min(1, int((deadline - time.monotonic()) * 1e3))))
        sent_at.append(time.monotonic())
        lc.publish("SR_STATE", states[tick])
        n_sent += 1
        if time.monotonic() - T0 > WALL_LIMIT:
            raise SystemExit("the stream ran out of time")
    last_state = time.monotonic()
    gc.enable()
    lc.publish("SR_CHAIN", final)    # at once: the runtime reports before it could go stale
    wait(lambda: seen["status"].chain_seq == 8, 3, "the final chain accepted")
    end = seen["status"]
    after_udp = udp_errors()
    g_out, _ = pub.communicate(timeout=5)
    if pub.returncode != 0:
        raise SystemExit(f"the burst publisher failed (rc={pub.returncode})")
    g = json.loads(g_out.strip().splitlines()[-1])
    during = seen["statuses"][:-1]   # every status before the final chain's
    # Each STALE status carries the plant time of the last state taken: the tick after which
    # the states stopped. The send gap after it says whether the sender was late (a real gap
    # of SR_STALE_US, 15 ms) or the runtime was (the burst delayed the next state).
    gaps = [b - a for a, b in zip(sent_at, sent_at[1:])]
    answered_at = {t: at for t, at in seen["cmd_ticks"] if 0 <= t < n_sent}
    stale = []
    for s in during:
        if s.state == sr.runtime_status_t.STATE_STALE:
            t = s.utime // 10000
            stale.append({"tick": t, "send_gap_ms": round(gaps[t] * 1e3, 2) if t < len(gaps)
                          else None})
    rtt = [answered_at[t] - sent_at[t] for t in answered_at]
    out.update(
        sent=dict(state=n_sent, **g["sent"]),
        bursts_done_before_last_state=g["done"] < last_state,
        n_state=end.n_state - base.n_state,
        n_malformed=end.n_malformed - base.n_malformed,
        n_received=end.n_received - base.n_received,
        n_chain=end.n_chain - base.n_chain,
        n_stale=end.n_stale - base.n_stale,
        states_during=sorted({s.state for s in during}),
        answered=len({t for t, _ in seen["cmd_ticks"] if 0 <= t < n_sent}),
        udp_rcvbuf_errors=after_udp["RcvbufErrors"] - before_udp["RcvbufErrors"],
        udp_in_errors=after_udp["InErrors"] - before_udp["InErrors"],
        max_gap_ms=round(max(gaps) * 1e3, 2),
        n_gaps_over_14ms=sum(1 for x in gaps if x >= 0.014),
        stale_events=stale,
        max_answer_ms=round(max(rtt) * 1e3, 2),
        max_burst_ms=g["max_burst_ms"],
        alive=proc.poll() is None,
        wall_s=round(time.monotonic() - T0, 2),
    )
finally:
    stop_runtime(proc)
print(json.dumps(out))
sys.exit(0)
