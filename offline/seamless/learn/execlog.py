"""Training rows from LCM logs of execution events (a babbling log or a robot's own log).

Every SR_EXEC event of an action that reached its post-condition is one row: the executed
parameters and the measured duration. Anything else is reported with a count and a reason
and the rest is used: unknown channels, events that do not decode, events that make no
sense (an unknown action, a parameter count that does not match, a duration that is not a
positive finite number), failed actions, and a log cut short.
"""
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import lcm
import numpy as np

from seamless.learn import features
from seamless.native import import_lcm_types

EXEC_CHANNEL = "SR_EXEC"
# Channels seamless writes or a robot's log of seamless traffic holds; read but not used.
# A name before any name it starts with: a suffix follows an underscore.
KNOWN_CHANNELS = ("SR_CHAIN_REPORT", "SR_CHAIN", "SR_CMD", "SR_PLAN_REQUEST", "SR_PLAN",
                  "SR_REFINE", "SR_RT_STATUS", "SR_SIM_CTRL", "SR_SIM_STATUS", "SR_STATE")


# An event on disk: sync word, event number, timestamp, channel length, data length.
_EVENT_HEADER = 4 + 8 + 8 + 4 + 4


def _base(channel):
    """SR_EXEC_robot2 -> SR_EXEC: several robots on one bus use channel suffixes."""
    for name in (EXEC_CHANNEL, *KNOWN_CHANNELS):
        if channel == name or channel.startswith(name + "_"):
            return name
    return None


@dataclass
class Rows:
    """The rows of one action, and what was left out of them and why."""
    action: str
    params: list = field(default_factory=list)
    durations: list = field(default_factory=list)
    skipped: Counter = field(default_factory=Counter)   # reason -> count

    def arrays(self):
        return (np.array(self.params, dtype=np.float64).reshape(-1, 8),
                np.array(self.durations, dtype=np.float64))


@dataclass
class LogReport:
    events: int = 0
    exec_events: int = 0
    unknown_channels: Counter = field(default_factory=Counter)
    corrupt: Counter = field(default_factory=Counter)   # reason -> count
    truncated: str = ""

    def lines(self):
        out = [f"{self.events} events, {self.exec_events} execution events"]
        for ch, k in sorted(self.unknown_channels.items()):
            out.append(f"{k} events on unknown channel {ch!r} ignored")
        for why, k in sorted(self.corrupt.items()):
            out.append(f"{k} corrupt execution events dropped: {why}")
        if self.truncated:
            out.append(f"log cut short: {self.truncated}")
        return out


def read(paths, actions):
    """(rows by action name, LogReport) from one or more LCM log files."""
    sr = import_lcm_types()
    rows = {a: Rows(a) for a in actions}
    report = LogReport()
    for path in map(Path, paths):
        try:
            log = lcm.EventLog(str(path), "r")
        except OSError as exc:
            raise RuntimeError(f"{path}: cannot read the log: {exc}") from None
        consumed = 0
        try:
            for ev in log:
                report.events += 1
                consumed += _EVENT_HEADER + len(ev.channel.encode()) + len(ev.data)
                base = _base(ev.channel)
                if base is None:
                    report.unknown_channels[ev.channel] += 1
                    continue
                if base != EXEC_CHANNEL:
                    continue
                report.exec_events += 1
                try:
                    e = sr.exec_event_t.decode(ev.data)
                except Exception as exc:          # wrong fingerprint, truncated buffer
                    report.corrupt[f"does not decode ({type(exc).__name__})"] += 1
                    continue
                _add(e, rows, report)
            # The reader stops quietly at a torn last event (a logger that was killed).
            size = path.stat().st_size
            if consumed < size:
                report.truncated = (f"{path}: {size - consumed} bytes after event "
                                    f"{report.events} are not a whole event")
        except Exception as exc:
            report.truncated = f"{path}: after {report.events} events ({exc})"
        finally:
            log.close()
    return rows, report


def _add(e, rows, report):
    spec = features.ACTIONS.get(e.name)
    if spec is None or spec.type != e.action_type:
        report.corrupt[f"unknown action {e.name!r} (type {e.action_type})"] += 1
        return
    if e.n_params != spec.transform.n_params:
        report.corrupt[f"{e.name} with {e.n_params} parameters"] += 1
        return
    params = list(e.param[:e.n_params])
    if not all(math.isfinite(p) for p in params):
        report.corrupt[f"{e.name} with a non-finite parameter"] += 1
        return
    if not (math.isfinite(e.executed_duration) and e.executed_duration > 0.0):
        report.corrupt[f"{e.name} with duration {e.executed_duration!r}"] += 1
        return
    if e.name not in rows:
        return
    if e.status != 0:
        rows[e.name].skipped[f"action failed (status {e.status})"] += 1
        return
    rows[e.name].params.append(params)
    rows[e.name].durations.append(e.executed_duration)
