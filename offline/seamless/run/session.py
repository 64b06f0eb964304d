"""One simulator and one runtime as separate processes, driven over LCM.

A Session starts `sr_sim` and `sr_runtime`, then runs episodes in lock-step: it sends the
executable chain to the runtime, resets the simulator to the scenario's world (the reset's
seq is the epoch the chain runs in), and collects the runtime's execution events until the
chain ends. It must run inside a private network namespace (seamless.run.netns).
"""
import math
import os
import select
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import lcm

from seamless.domain import soccer
from seamless.native import import_lcm_types
from seamless.paths import SR_RUNTIME, SR_SIM, SR_SIM_ARM, require_binaries
from seamless.run import netns

CONTROL_PERIOD = 0.010    # [s], docs/protocol.md


def lcm_url(port=7667):
    """The multicast URL of one simulator/runtime pair. A lock-stepped pair exchanges about
    10,000 messages a second; a 4 MiB receive buffer (the kernel's rmem_max here) lets this
    Python process fall behind for a moment without the kernel dropping states."""
    return f"udpm://239.255.76.67:{port}?ttl=0&recv_buf_size=4194304"


DEFAULT_PORT = 7667


def lcm_urls(port=DEFAULT_PORT):
    """The three URLs of one spawned pair (docs/protocol.md): `port` carries the control
    channels, `port + 1` SR_STATE and `port + 2` SR_CMD, so that the kernel delivers each
    state to the runtime only (and to this process when it records states) and each command
    to the simulator only. Pairs running side by side need ports 3 apart."""
    return lcm_url(port), lcm_url(port + 1), lcm_url(port + 2)


def relay_urls(port=DEFAULT_PORT):
    """With a relay in the middle (Session(relay=...)): the simulator publishes states on
    port + 1 and the runtime hears them on port + 3; the runtime publishes commands on
    port + 2 and the simulator hears them on port + 4. Returns (sim_state, runtime_state,
    runtime_cmd, sim_cmd)."""
    return lcm_url(port + 1), lcm_url(port + 3), lcm_url(port + 2), lcm_url(port + 4)


class SessionError(RuntimeError):
    """A process died or did not answer in time, or the simulator refused a reset."""


# Why a simulator refuses a reset: sim_status_t.reset_status, RESET_* (sim/sim_reset.h).
RESET_REASONS = {
    "RESET_NOT_FINITE": "a value is NaN or infinite",
    "RESET_BAD_DOMAIN": "the reset's domain is not the simulator's",
    "RESET_BAD_MAX_TICKS": "max_ticks < 0",
    "RESET_BAD_PROFILE": "a plant-profile value (actuation delay, sensor noise, wheel slip, "
                         "ball rolling friction) is out of range",
    "RESET_ROBOT_OUT_OF_FIELD": "the robot is outside the walls",
    "RESET_BALL_OUT_OF_FIELD": "the ball is outside the walls",
    "RESET_BAD_POSE": "robot_phi beyond +-4 pi",
    "RESET_BAD_SPEED": "a speed (robot, ball or joint) is beyond its limit",
    "RESET_OVERLAP": "the ball overlaps the robot",
    "RESET_OUT_OF_STOPS": "a joint is outside its stops",
    "RESET_WORLD_REFUSED": "the world refused it",
    "RESET_WRONG_ROBOT": "the scenario's robot is not the one the simulator simulates",
}

FINAL_STATUS_TIMEOUT = 1.0  # [s] to wait for the simulator's paused status of an episode
FINAL_STATUS_RETRY = 0.1    # [s] between pauses asking for it
# [s] the runtime may report its states stale before an episode ends as lost (the
# simulator's own limit for a tick without a command is sim/plant_loop.h SIM_PLANT_STALL_S)
STALE_LIMIT = 0.5


def reset_reason(sr, code):
    """'RESET_NAME (text)' of a sim_status_t.reset_status code."""
    for name in RESET_REASONS:
        if getattr(sr.sim_status_t, name, None) == code:
            return f"{name} ({RESET_REASONS[name]})"
    return f"reset_status {code}"


@dataclass
class EpisodeTrace:
    """What one episode produced, as received over LCM."""
    chain_seq: int
    epoch: int
    events: list = field(default_factory=list)       # decoded srmsg.exec_event_t, in order
    refinements: list = field(default_factory=list)  # decoded srmsg.refine_report_t, in order
    chain_report: object = None                      # srmsg.chain_report_t: the chain as the
                                                     # runtime executes it (ranges intersected)
    raw_events: list = field(default_factory=list)   # ... and as received
    raw_states: list = field(default_factory=list)   # encoded srmsg.state_t of the epoch
    final_status: object = None                      # last srmsg.runtime_status_t of the chain
    # The simulator's paused srmsg.sim_status_t of the epoch, reporting the world at
    # sim_final.final_tick: the chain's end tick when the simulator still had it (None: no
    # such status came, e.g. an old simulator; then the states tell, docs/protocol.md).
    sim_final: object = None
    wall_time: float = 0.0
    timed_out: bool = False
    state_type: object = None
    # The planning path (run_plan): the plan answered, the runtime's requests, and the wall
    # times [s, monotonic] of the first request, the plan, and the first motor command.
    plan: object = None
    plan_requests: list = field(default_factory=list)
    plan_request_wall: float = None
    plan_wall: float = None
    first_cmd_wall: float = None
    sim_paused: list = field(default_factory=list)   # the paused sim_status_t of the epoch
    # Why the episode could not go on, naming what was lost (None: it could): the simulator
    # reported a tick that got no command, or the runtime's states stopped.
    lost: str = None
    # What the link cost in this episode: states the simulator sent again, commands the
    # runtime sent again, the simulator's smoothed round trip [s].
    link: dict = field(default_factory=dict)

    @property
    def states(self):
        """The states, decoded on first use: decoding each one as it arrives would take CPU
        from the simulator and the runtime on a small machine."""
        if not hasattr(self, "_states") or len(self._states) != len(self.raw_states):
            self._states = [self.state_type.decode(d) for d in self.raw_states]
        return self._states


def state_tick(data):
    """The tick of an encoded srmsg.state_t: the int64 after the fingerprint and utime."""
    return int.from_bytes(data[16:24], "big", signed=True)


def state_epoch(data):
    """The epoch of an encoded srmsg.state_t without decoding it all: the int32 after the
    8-byte fingerprint and the two int64 fields utime and tick (test_session checks it)."""
    return int.from_bytes(data[24:28], "big", signed=True)


def plan_node_args(task, goal, mode, url, suffix=""):
    """The planner node's command-line arguments (python -m seamless.plan.node ...). The goal
    is one word `--goal=x,y,phi`: as two words, a negative x (`--goal -2.0,...`) would be
    read by argparse as an option."""
    args = [str(task.domain_path), str(task.problem_path),
            "--goal=" + ",".join(f"{float(v)!r}" for v in goal),
            "--mode", str(mode), "--lcm", url]
    if suffix:
        args += ["--suffix", suffix]
    return args


class Session:
    def __init__(self, suffix="", url=None, log_dir=None, record_states=True,
                 spawn=True, state_url=None, cmd_url=None, cpus=None, runtime_args=(),
                 domain="soccer", relay=None, robot=soccer.DEFAULT_ROBOT):
        """record_states: keep every state of an episode (trajectories, the final ball);
        babbling needs only the events and leaves the states to the two processes.
        spawn=False: drive a runtime and a plant that are already running (a robot on its
        own network, at url): nothing is started, and only the runtime must answer.
        url, state_url, cmd_url: where the control channels, SR_STATE and SR_CMD go. With no
        url at all, lcm_urls() (three ports); with a url only, one bus for everything.
        cpus: CPUs to pin the simulator and the runtime to (None: wherever the kernel likes).
        One CPU per pair keeps their lock-step ping-pong on one core: waking a process on
        the other core costs an inter-processor interrupt, dear in a virtual machine.
        runtime_args: more options of sr_runtime (e.g. --await-plan for the planning path).
        domain: "soccer" (sr_sim) or "arm" (sr_sim_arm, sr_runtime --domain arm, the _ARM
        channels, arm_state_t and arm_ctrl_t).
        relay: a seamless.run.relay.Link: states and commands pass through a relay process
        that drops and delays them (relay_urls; spawned sessions on the default URLs only).
        robot: the soccer robot (soccer.ROBOTS) the simulator simulates; its scenarios must
        name it (else the simulator refuses the reset: RESET_WRONG_ROBOT)."""
        if spawn and not netns.inside():
            raise SessionError("a Session opens LCM multicast sockets: run it inside a "
                               "private network namespace (seamless.run.netns)")
        if spawn:
            require_binaries()
        self.sr = import_lcm_types()
        self.suffix = suffix
        if domain not in ("soccer", "arm"):
            raise SessionError(f"unknown domain {domain!r}")
        self.domain = domain
        soccer.robot_id(robot)     # a ValueError for an unknown robot, before any process
        self.robot = robot
        self._channel_domain = "_ARM" if domain == "arm" else ""
        self.state_type = self.sr.arm_state_t if domain == "arm" else self.sr.state_t
        self.ctrl_type = self.sr.arm_ctrl_t if domain == "arm" else self.sr.sim_ctrl_t
        if relay is not None and not (spawn and url is None and state_url is None
                                      and cmd_url is None):
            raise SessionError("a relay needs a spawned session on the default URLs")
        if url is None:
            url, d_state, d_cmd = lcm_urls()
            state_url, cmd_url = state_url or d_state, cmd_url or d_cmd
        self.url = url
        self.state_url = state_url or url    # where the simulator publishes states
        self.cmd_url = cmd_url or url        # where the runtime publishes commands
        # ... and where each one listens: the same, unless a relay sits in between.
        self._rt_state_url, self._sim_cmd_url = self.state_url, self.cmd_url
        self.relay = relay
        if relay is not None:
            self.state_url, self._rt_state_url, self.cmd_url, self._sim_cmd_url = relay_urls()
        self._tmp = tempfile.TemporaryDirectory(prefix="seamless-")
        self.log_dir = Path(log_dir or self._tmp.name)
        self.lc = lcm.LCM(self.url)
        self.lc_state = None    # an instance of its own for SR_STATE, when recorded there
        self._procs = {}
        self._cpus = set(cpus) if cpus else None
        self._seq = 0
        self._trace = None
        self._rt_status = None
        self._sim_status = None
        self._sim_status_undecodable = 0  # statuses of another sim_status_t (old simulator)
        # A test hook: a callable(tick) that says which states this process drops as if the
        # network had lost them (test_final_status.py); None keeps every state.
        self.drop_state = None
        self._log = None
        self._runtime_args = list(runtime_args) + (["--domain", "arm"] if domain == "arm"
                                                   else [])
        handlers = [("SR_EXEC", self._on_exec), ("SR_REFINE", self._on_refine),
                    ("SR_CHAIN_REPORT", self._on_chain_report),
                    ("SR_RT_STATUS", self._on_rt_status), ("SR_SIM_STATUS", self._on_sim_status),
                    ("SR_PLAN", self._on_plan), ("SR_PLAN_REQUEST", self._on_plan_request)]
        for name, handler in handlers:
            self.lc.subscribe(self.channel(name), handler)
        if record_states:
            # Subscribing opens the receive socket: without record_states this process
            # never sees a state (nor, on their own URL, a command).
            if self.state_url == self.url:
                self.lc.subscribe(self.channel("SR_STATE"), self._on_state)
            else:
                self.lc_state = lcm.LCM(self.state_url)
                self.lc_state.subscribe(self.channel("SR_STATE"), self._on_state)
                self._fds = [self.lc_state.fileno(), self.lc.fileno()]
        self._link_base = (0, 0)   # the counters of SR_SIM_STATUS and SR_RT_STATUS so far
        try:
            if spawn and relay is not None:
                self._start_relay(relay)
            if spawn:
                self._start("sim", SR_SIM_ARM if domain == "arm" else SR_SIM)
                self._start("runtime", SR_RUNTIME)
                self._wait(lambda: self._rt_status is not None and self._sim_status is not None,
                           timeout=10.0, what="simulator and runtime to come up")
            else:
                self._wait(lambda: self._rt_status is not None, timeout=10.0,
                           what=f"a runtime status on {self.channel('SR_RT_STATUS')} at "
                           f"{self.url}")
            self._check_robot()
        except BaseException:
            if spawn:           # what it started goes with it (a robot's plant stays)
                self.close()
            raise

    def _check_robot(self):
        """A runtime driving another robot would drop every state (SR_E_ROBOT): say so now."""
        if self.domain != "soccer":
            return
        want = soccer.robot_id(self.robot)
        got = self._rt_status.robot
        if got != want:
            names = {v: k for k, v in soccer.ROBOTS.items()}
            raise SessionError(f"the runtime at {self.url} drives the "
                               f"{names.get(got, f'unknown ({got})')} robot, not the "
                               f"{self.robot} robot of this session (sr_runtime --robot)")

    # ---- plumbing ---------------------------------------------------------------------------
    def channel(self, name):
        return name + self._channel_domain + self.suffix

    def _start(self, name, exe):
        out = open(self.log_dir / f"{name}.stderr", "wb")
        args = [str(exe), "--lcm", self.url, "--quiet"]
        if name == "runtime":
            args += self._runtime_args
        if self.domain == "soccer":
            args += ["--robot", self.robot]
        state_url = self._rt_state_url if name == "runtime" else self.state_url
        cmd_url = self.cmd_url if name == "runtime" else self._sim_cmd_url
        if state_url != self.url:
            args += ["--lcm-state", state_url]
        if cmd_url != self.url:
            args += ["--lcm-cmd", cmd_url]
        if self.suffix:
            args += ["--suffix", self.suffix]
        proc = subprocess.Popen(args, stdout=out, stderr=out)
        self._procs[name] = (proc, out)
        if self._cpus:
            os.sched_setaffinity(proc.pid, self._cpus)

    def _start_module(self, name, module, args, ready, what):
        """Starts `python -m module args` as process `name` (its output in the log dir) and
        waits until its output says `ready`."""
        import sys
        log = self.log_dir / f"{name}.stderr"
        out = open(log, "wb")
        self._procs[name] = (subprocess.Popen([sys.executable, "-m", module, *args],
                                              stdout=out, stderr=out), out)
        self._wait(lambda: ready in log.read_bytes(), timeout=20.0,
                   what=f"{what} to come up")

    def _start_relay(self, link):
        self.relay_report = self.log_dir / "relay.json"
        self._start_module("relay", "seamless.run.relay",
                           ["--link", self.state_url, self._rt_state_url,
                            "--link", self.cmd_url, self._sim_cmd_url,
                            *link.args(), "--report", str(self.relay_report)],
                           b"relay: ready", "the relay")

    def _relay_counts(self):
        """The relay's counters, from the report it writes as it stops (relay.py)."""
        import json
        try:
            return json.loads(self.relay_report.read_text())
        except (OSError, ValueError):
            return None

    def _late(self):
        """Whether a thread of a process this session spawned is waiting for a CPU (state R
        in /proc; LCM receives in a thread of its own): on a loaded machine one can wait
        half a second, and then the episode is late, not lost."""
        for proc, _ in self._procs.values():
            try:
                tasks = list(Path(f"/proc/{proc.pid}/task").iterdir())
            except OSError:
                continue
            for task in tasks:
                try:
                    stat = (task / "stat").read_text()
                except OSError:
                    continue
                if stat[stat.rindex(")") + 2:].startswith("R"):
                    return True
        return False

    def _check_alive(self):
        for name, (proc, _) in self._procs.items():
            if proc.poll() is not None:
                tail = (self.log_dir / f"{name}.stderr").read_text(errors="replace")[-2000:]
                raise SessionError(f"{name} exited with code {proc.returncode}:\n{tail}")

    def _wait(self, done, timeout, what, poll_ms=20):
        deadline = time.monotonic() + timeout
        while not done():
            if time.monotonic() > deadline:
                raise SessionError(f"timed out after {timeout:g} s waiting for {what}")
            self._check_alive()
            self._handle(poll_ms)

    def _handle(self, timeout_ms):
        """Handle what arrives within timeout_ms (at most one message per instance)."""
        if self.lc_state is None:
            self.lc.handle_timeout(timeout_ms)
            return
        ready, _, _ = select.select(self._fds, [], [], timeout_ms / 1000.0)
        if self._fds[0] in ready:
            self._drain_states()
        if self._fds[1] in ready:
            self.lc.handle()

    def _drain_states(self, limit=100000, wait_s=0.0):
        """Handle the states queued for this process (each wait at most wait_s)."""
        fd = self._fds[0]
        for _ in range(limit):
            if not select.select([fd], [], [], wait_s)[0]:
                return
            self.lc_state.handle()

    def _catch_up_states(self, trace, timeout=1.0):
        """On their own URL the states reach this process through another LCM instance,
        whose receive thread may lag behind the bus's: the status that ends a chain can be
        handled before the state of the chain's last tick (which the simulator sent before
        the runtime could react to it). Wait for that state, so that trace.states holds what
        one shared socket gave; without an event to know the tick, until 20 ms pass quiet."""
        want = trace.events[-1].end_tick if trace.events else None
        deadline = time.monotonic() + timeout
        while want is not None and time.monotonic() < deadline:
            if trace.raw_states and state_tick(trace.raw_states[-1]) >= want:
                break
            self._drain_states(limit=1, wait_s=0.005)
        self._drain_states(wait_s=0.0 if want is not None else 0.02)

    def _publish(self, name, msg):
        data = msg.encode()
        self.lc.publish(self.channel(name), data)
        self._record(name, data)

    def _record(self, name, data):
        if self._log is not None:
            self._log.write_event(int(time.time() * 1e6), self.channel(name), data)

    # ---- handlers (never unsubscribe in here) -----------------------------------------------
    def _on_exec(self, channel, data):
        ev = self.sr.exec_event_t.decode(data)
        t = self._trace
        if t is not None and ev.chain_seq == t.chain_seq:
            t.events.append(ev)
            t.raw_events.append(data)
            self._record("SR_EXEC", data)

    def _on_refine(self, channel, data):
        rep = self.sr.refine_report_t.decode(data)
        t = self._trace
        if t is not None and rep.chain_seq == t.chain_seq:
            t.refinements.append(rep)
            self._record("SR_REFINE", data)

    def _on_chain_report(self, channel, data):
        rep = self.sr.chain_report_t.decode(data)
        t = self._trace
        if t is not None and t.chain_report is None and rep.epoch == t.epoch and \
                (t.chain_seq is None or rep.chain_seq == t.chain_seq):
            t.chain_report = rep
            self._record("SR_CHAIN_REPORT", data)

    def _on_rt_status(self, channel, data):
        self._rt_status = self.sr.runtime_status_t.decode(data)

    def _on_sim_status(self, channel, data):
        try:
            st = self.sr.sim_status_t.decode(data)
        except ValueError:   # another fingerprint: a simulator older than final_tick
            self._sim_status_undecodable += 1
            return
        self._sim_status = st
        t = self._trace
        if t is not None and st.epoch == t.epoch and st.paused:
            t.sim_paused.append(st)

    def _on_plan(self, channel, data):
        t = self._trace
        if t is not None and t.plan is None:
            m = self.sr.plan_t.decode(data)
            if m.epoch == t.epoch:
                t.plan, t.chain_seq = m, m.seq
                t.plan_wall = time.monotonic()
                self._record("SR_PLAN", data)

    def _on_plan_request(self, channel, data):
        t = self._trace
        if t is not None:
            m = self.sr.plan_request_t.decode(data)
            if m.epoch == t.epoch:
                t.plan_requests.append(m)
                if t.plan_request_wall is None:
                    t.plan_request_wall = time.monotonic()
                self._record("SR_PLAN_REQUEST", data)

    def _on_state(self, channel, data):
        t = self._trace
        if t is not None and state_epoch(data) == t.epoch:
            if self.drop_state is not None and self.drop_state(state_tick(data)):
                return
            t.raw_states.append(data)

    # ---- episodes ---------------------------------------------------------------------------
    def run(self, chain, reset, max_ticks, log_path=None, wall_timeout=None, seq=None,
            lockstep=True):
        """Run one chain from one reset in lock-step (or, lockstep=False, in real time: the
        fault experiments' failsafe rows); returns an EpisodeTrace.

        `chain` is an srmsg.chain_t and `reset` an srmsg.sim_ctrl_t (OP_RESET) without
        seq/epoch: both are stamped here (with `seq`, unique within the session, or the next
        number) so that the chain runs on the states of this reset only.
        """
        sr = self.sr
        self._seq = self._seq + 1 if seq is None else seq
        epoch = chain.seq = chain.epoch = reset.seq = self._seq
        reset.op, reset.lockstep, reset.max_ticks = self.ctrl_type.OP_RESET, lockstep, max_ticks
        trace = EpisodeTrace(chain_seq=chain.seq, epoch=epoch, state_type=self.state_type)
        self._log = lcm.EventLog(str(log_path), "w", overwrite=True) if log_path else None
        t0 = time.monotonic()
        try:
            # The chain first: the runtime holds it READY until the reset's first state. Its
            # report goes out as it is accepted, before that status.
            self._trace = trace
            self._send_until(lambda: self._rt_is(chain.seq, sr.runtime_status_t.STATE_READY),
                             "SR_CHAIN", chain, "the runtime to accept the chain")
            # The runtime leaves READY at the reset's first state; a refusal ends at once.
            self._send_until(lambda: self._reset_refused(reset.seq) or
                             self._rt_left_ready(chain.seq), "SR_SIM_CTRL", reset,
                             lambda: "the simulator's first state after the reset (a reset "
                             "the simulator finds invalid is counted in its n_malformed: "
                             f"{getattr(self._sim_status, 'n_malformed', '?')} so far)")
            self._run_to_end(trace, lambda: chain.n_actions, max_ticks, wall_timeout)
        finally:
            self._trace = None
            if self._log is not None:
                self._log.close()
                self._log = None
        trace.wall_time = time.monotonic() - t0
        return trace

    def start_plan_node(self, task, goal, mode):
        """Starts the planner node for a scenario's PlanTask (offline/seamless/plan/node.py),
        the goal pose (x, y, phi) given to its anchoring, chain_t.MODE_* `mode`. It runs
        until the session closes; the runtime must run with --await-plan."""
        if "plan_node" in self._procs:
            proc, out = self._procs.pop("plan_node")
            proc.terminate()
            proc.wait()
            out.close()
        # Subscribed before the reset, so that the runtime's first request is heard (a
        # later one would come 0.5 s on and count in the episode's planning latency).
        self._start_module("plan_node", "seamless.plan.node",
                           plan_node_args(task, goal, mode, self.url, self.suffix),
                           b"plan node: ready", "the planner node")

    def run_plan(self, reset, max_ticks, log_path=None, wall_timeout=None, seq=None):
        """Run one episode on the planning path: reset, and the runtime (--await-plan) asks
        the planner node for a plan, instantiates, refines and executes it. Ends when the
        first plan's chain ends (or the simulator pauses at max_ticks). The trace holds the
        plan, the runtime's requests and the wall times of request, plan and first motor
        command (first_cmd_wall, seen on SR_CMD)."""
        sr = self.sr
        self._seq = self._seq + 1 if seq is None else seq
        epoch = reset.seq = self._seq
        reset.op, reset.lockstep, reset.max_ticks = sr.sim_ctrl_t.OP_RESET, True, max_ticks
        trace = EpisodeTrace(chain_seq=None, epoch=epoch, state_type=sr.state_t)
        self._log = lcm.EventLog(str(log_path), "w", overwrite=True) if log_path else None
        # The first motor command goes to the simulator on its own URL: listen there only
        # until it has come (the lock-step flood after it is not for this process).
        cmd_lc = lcm.LCM(self.cmd_url)

        def on_cmd(channel, data):
            m = sr.cmd_t.decode(data)
            if trace.first_cmd_wall is None and m.epoch == epoch and \
                    not m.flags & sr.cmd_t.FLAG_STOP:
                trace.first_cmd_wall = time.monotonic()
        cmd_lc.subscribe(self.channel("SR_CMD"), on_cmd)
        t0 = time.monotonic()
        self._trace = trace
        try:
            self._send_until(lambda: self._reset_refused(reset.seq) or
                             trace.plan_request_wall is not None, "SR_SIM_CTRL", reset,
                             "the runtime's plan request after the reset (is it running "
                             "with --await-plan?)")
            self._run_to_end(trace, lambda: None if trace.plan is None else trace.plan.n_steps,
                             max_ticks, wall_timeout,
                             poll=lambda: cmd_lc.handle_timeout(5)
                             if trace.first_cmd_wall is None and trace.plan is not None else None)
        finally:
            self._trace = None
            del cmd_lc
            if self._log is not None:
                self._log.close()
                self._log = None
        trace.wall_time = time.monotonic() - t0
        return trace

    def _run_to_end(self, trace, n_actions, max_ticks, wall_timeout, poll=None):
        """Handle messages until the chain of trace.chain_seq ends (DONE or FAILED, with the
        events that ending implies: n_actions(), None while unknown) or the simulator pauses
        at max_ticks; then wait briefly for events still in flight, catch up on the states,
        and pause the simulator. poll: called each round (more sockets to serve)."""
        sr = self.sr
        ended = (sr.runtime_status_t.STATE_DONE, sr.runtime_status_t.STATE_FAILED)
        wall_timeout = wall_timeout or 30.0 + max_ticks * CONTROL_PERIOD
        deadline = time.monotonic() + wall_timeout

        def expected():
            n, st = n_actions(), self._rt_status
            if n is None or st is None:
                return None
            # A failed chain publishes the event of the action that failed, then stops.
            return n if st.state == sr.runtime_status_t.STATE_DONE else \
                min(n, st.action_index + 1)

        stale_since = [None]
        sim_silent = [False]   # the states stopped: no status will come either

        def states_stopped(st):
            """The runtime has reported this chain's states stale for STALE_LIMIT."""
            if st is None or st.chain_seq != trace.chain_seq or \
                    st.state != sr.runtime_status_t.STATE_STALE:
                stale_since[0] = None
                return False
            stale_since[0] = stale_since[0] or time.monotonic()
            if time.monotonic() - stale_since[0] < STALE_LIMIT or self._late():
                return False
            trace.lost = (f"the states stopped: the runtime has had none for {STALE_LIMIT:g} s "
                          f"after tick {st.last_tick} (STATE_STALE)")
            sim_silent[0] = True
            return True

        def stalled(sim):
            """The simulator reports a tick of this epoch that got no command."""
            if sim is None or sim.epoch != trace.epoch or sim.stalled_tick < 0 or self._late():
                return False
            trace.lost = (f"lock-step stalled: the simulator got no command for tick "
                          f"{sim.stalled_tick} within its limit (SIM_PLANT_STALL_S) after "
                          f"sending its state again (the states or commands were lost, or "
                          "the runtime stopped answering)")
            return True

        def finished():
            st, want = self._rt_status, expected()
            if want is not None and st.chain_seq == trace.chain_seq and st.state in ended \
                    and len(trace.events) >= want:
                return True
            sim = self._sim_status
            if sim is not None and sim.epoch == trace.epoch and sim.paused:
                return True
            return stalled(sim) or states_stopped(st)

        while not finished():
            if time.monotonic() > deadline:
                trace.timed_out = True
                break
            self._check_alive()
            if poll is not None:
                poll()
            self._handle(5 if poll is not None else 20)
        # Pause at once: in lock-step the plant runs on (commanded zero speed) after the
        # chain's end until the pause arrives, and the simulator remembers only its latest
        # SIM_PLANT_HISTORY ticks for the status that reports the end tick.
        self._pause(trace.epoch, -1)
        # The runtime publishes an action's event before the status that ends the chain,
        # but UDP may reorder: wait briefly for an event still in flight.
        end = time.monotonic() + 0.05
        while not trace.timed_out and time.monotonic() < end and expected() is not None \
                and len(trace.events) < expected():
            self._handle(5)
        if self.lc_state is not None:
            self._catch_up_states(trace)
        trace.final_status = self._rt_status
        if not sim_silent[0]:
            self._await_final_status(trace)
        self._judge_link(trace)

    def _judge_link(self, trace):
        """trace.link from the counters the simulator and the runtime reported."""
        sim = trace.sim_final or next((st for st in reversed(trace.sim_paused)), None)
        rt = trace.final_status
        if sim is None or rt is None:
            return
        resent = (sim.n_state_resent, rt.n_cmd_resent)
        trace.link = {"states_resent": resent[0] - self._link_base[0],
                      "commands_resent": resent[1] - self._link_base[1],
                      "round_trip": sim.round_trip}
        self._link_base = resent

    def _reset_refused(self, seq):
        """Raises SessionError naming the simulator's reason if it refused the reset of
        `seq` (sim_status_t.reset_status, published at once on a refusal); else False."""
        st = self._sim_status
        if st is not None and st.reset_seq == seq and \
                st.reset_status != self.sr.sim_status_t.RESET_OK:
            raise SessionError(f"the simulator refused the reset (seq {seq}): "
                               f"{reset_reason(self.sr, st.reset_status)}")
        return False

    def _pause(self, epoch, report_tick):
        pause = self.ctrl_type()
        pause.op, pause.seq, pause.max_ticks = self.ctrl_type.OP_PAUSE, epoch, report_tick
        self._publish("SR_SIM_CTRL", pause)

    def _await_final_status(self, trace):
        """Pause the simulator asking for the world at the chain's end tick (OP_PAUSE's
        max_ticks; -1: the latest) and wait for its paused status of the epoch, pausing
        again every FINAL_STATUS_RETRY s, at most FINAL_STATUS_TIMEOUT s. The status is kept
        in trace.sim_final when its final_tick is that tick (with no end tick, any one)."""
        want = trace.events[-1].end_tick if trace.events else None

        def match():
            for st in reversed(trace.sim_paused):
                if want is None or st.final_tick == want:
                    return st
            return None
        deadline = time.monotonic() + FINAL_STATUS_TIMEOUT
        while True:
            self._pause(trace.epoch, -1 if want is None else want)
            if self._sim_status is None and self._sim_status_undecodable:
                return   # an old simulator: nothing to wait for
            resend = min(deadline, time.monotonic() + FINAL_STATUS_RETRY)
            while time.monotonic() < resend:
                st = match()
                if st is not None:
                    trace.sim_final = st
                    return
                self._check_alive()
                self._handle(5)
            if time.monotonic() >= deadline:
                return

    def _rt_left_ready(self, seq):
        st = self._rt_status
        return st is not None and st.chain_seq == seq and \
            st.state != self.sr.runtime_status_t.STATE_READY

    def _rt_is(self, seq, state):
        st = self._rt_status
        return st is not None and st.chain_seq == seq and st.state == state

    def _send_until(self, done, channel, msg, what, timeout=5.0, retry=0.25):
        """Publish, and publish again every `retry` s until `done()` (UDP may drop a packet
        sent before a subscriber is ready; resending these two messages is harmless)."""
        deadline = time.monotonic() + timeout
        while True:
            self._publish(channel, msg)
            resend = time.monotonic() + retry
            while time.monotonic() < resend:
                if done():
                    return
                self._check_alive()
                self._handle(5)
            if time.monotonic() > deadline:
                what = what() if callable(what) else what
                raise SessionError(f"timed out after {timeout:g} s waiting for {what}")

    def close(self):
        quit_msg = self.ctrl_type()
        quit_msg.op = self.ctrl_type.OP_QUIT
        try:
            self._publish("SR_SIM_CTRL", quit_msg)
        except OSError:
            pass
        for name, (proc, out) in self._procs.items():
            if name == "sim":
                try:
                    proc.wait(timeout=1.0)
                except subprocess.TimeoutExpired:
                    pass
            if proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(timeout=3.0)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
            out.close()
        # The relay's counters, written as it stopped (None without a relay).
        self.relay_final = self._relay_counts() if self.relay is not None else None
        self._tmp.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def reset_message(sr, scenario):
    """sim_ctrl_t OP_RESET with the scenario's initial world and plant profile."""
    m = sr.sim_ctrl_t()
    m.op = sr.sim_ctrl_t.OP_RESET
    m.domain = sr.state_t.DOMAIN_SOCCER
    m.robot = soccer.robot_id(scenario.robot_type)
    m.seed = scenario.seed
    m.robot_x, m.robot_y = scenario.robot.x, scenario.robot.y
    m.robot_phi, m.robot_v = scenario.robot.phi, scenario.robot.v
    m.ball_x, m.ball_y = scenario.ball.x, scenario.ball.y
    p = scenario.profile
    m.sensor_noise, m.actuation_delay = p.sensor_noise, p.actuation_delay
    m.wheel_slip, m.ball_rolling_friction = p.wheel_slip, p.ball_rolling_friction
    return m


def max_ticks(scenario):
    return int(math.ceil(scenario.max_time / CONTROL_PERIOD))
