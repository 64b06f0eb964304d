"""Parallel episodes: simulator/runtime pairs, each driven by a worker process of its own.

Each worker holds one Session on three multicast ports of its own (control, state, cmd:
docs/protocol.md), clear of the default session's, so that the kernel keeps the pairs'
traffic apart, and pins its pair to a CPU of its own (pairs beyond the CPUs share; see
Session's cpus). A task is any picklable value; the worker runs `run_task(session, task)`
(a module-level function) and answers (key, result, None), or (key, None, error text) when
the task raised. A session that broke (a process died or stopped answering) is started
again, at most `restarts` times per worker. Runs inside a private network namespace.
"""
import multiprocessing as mp
import os
import queue
import time

from seamless.run.session import DEFAULT_PORT, Session, SessionError, lcm_urls


def _worker(run_task, tasks, results, session_args, restarts):
    session = Session(**session_args)
    try:
        while True:
            item = tasks.get()
            if item is None:
                return
            key, task = item
            try:
                results.put((key, run_task(session, task), None))
            except (SessionError, OSError) as exc:
                results.put((key, None, f"{type(exc).__name__}: {exc}"))
                session.close()
                restarts -= 1
                if restarts < 0:
                    return
                session = Session(**session_args)
            except Exception as exc:      # noqa: BLE001 - reported with the task, run goes on
                results.put((key, None, f"{type(exc).__name__}: {exc}"))
    finally:
        session.close()


class Pool:
    """`jobs` workers running `run_task`. session_args: more Session options (e.g.
    record_states, runtime_args). external_url: one worker driving a robot whose runtime and
    plant already run on that LCM network (one bus, nothing started)."""

    def __init__(self, run_task, jobs, session_args=None, external_url=None, restarts=3,
                 what="episode workers"):
        ctx = mp.get_context("fork")
        self.tasks, self.results = ctx.Queue(), ctx.Queue()
        self.what = what
        if external_url:
            urls, spawn = [(external_url, None, None)], False
        else:
            urls, spawn = [lcm_urls(DEFAULT_PORT + 3 + 3 * k) for k in range(jobs)], True
        allowed = sorted(os.sched_getaffinity(0))
        self.procs = []
        for k, (url, state_url, cmd_url) in enumerate(urls):
            args = dict(session_args or {}, url=url, state_url=state_url, cmd_url=cmd_url,
                        spawn=spawn, cpus={allowed[k % len(allowed)]})
            self.procs.append(ctx.Process(target=_worker, daemon=True,
                                          args=(run_task, self.tasks, self.results, args,
                                                restarts)))
        for p in self.procs:
            p.start()
        self.pending = 0

    def submit(self, key, task):
        self.tasks.put((key, task))
        self.pending += 1

    def get(self, timeout):
        """The next (key, result, error) to arrive; raises RuntimeError when every worker
        has stopped, or none answered within timeout [s]."""
        deadline = time.monotonic() + timeout
        while True:
            try:
                out = self.results.get(timeout=0.5)
                self.pending -= 1
                return out
            except queue.Empty:
                alive = [p for p in self.procs if p.is_alive()]
                if not alive or time.monotonic() > deadline:
                    raise RuntimeError(f"{self.what} stopped answering (exit codes: "
                                       f"{[p.exitcode for p in self.procs]})") from None

    def close(self):
        for _ in self.procs:
            self.tasks.put(None)
        for p in self.procs:
            p.join(timeout=15)
            if p.is_alive():
                p.terminate()
                p.join(timeout=5)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
