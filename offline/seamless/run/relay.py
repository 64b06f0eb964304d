"""A lossy, slow link between two LCM URLs, for fault experiments (docs/faults.md).

The kernel here has no netem, so loss and delay are made by a process in the middle: it
receives every message on each input URL and publishes it on the paired output URL after
`delay` seconds, unless it drops it (probability `loss`, from its own seeded stream). The
simulator and the runtime then use different URLs for the same channel (Session(relay=...)):
the simulator publishes its states where the relay listens and the runtime listens where the
relay publishes, and the same for the commands the other way.

    python -m seamless.run.relay --link IN OUT [--link IN OUT ...] --loss P --delay S
                                 --seed N --report FILE

It runs until SIGTERM or SIGINT (or its parent's death) and then writes `report` (JSON): per
link, messages received, dropped, forwarded and still queued. Nothing is written while it
relays: a write that waits for the disk would hold every message in flight. It must run inside the private network namespace of its session.
"""
import argparse
import collections
import ctypes
import json
import os
import random
import select
import signal
import sys
import time
from dataclasses import dataclass

import lcm

WAIT_MAX = 0.2        # [s] the longest wait for a message (signals are seen this often)


@dataclass(frozen=True)
class Link:
    """What the relay does to every message: drop it with probability `loss`, delay the rest
    by `delay` seconds. `seed` makes the drops repeatable."""
    loss: float = 0.0
    delay: float = 0.0
    seed: int = 1

    def __post_init__(self):
        if not 0.0 <= self.loss < 1.0:
            raise ValueError(f"relay loss {self.loss!r}: must be in [0, 1)")
        if not 0.0 <= self.delay <= 1.0:
            raise ValueError(f"relay delay {self.delay!r}: must be in [0, 1] s")

    def args(self):
        return ["--loss", repr(self.loss), "--delay", repr(self.delay), "--seed", str(self.seed)]


def _die_with_parent():
    """PR_SET_PDEATHSIG: a SIGTERM when the session that started the relay dies."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM, 0, 0, 0)   # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


class _Direction:
    def __init__(self, url_in, url_out, loss, delay, rng):
        self.url_in, self.url_out = url_in, url_out
        self.lc_in, self.lc_out = lcm.LCM(url_in), lcm.LCM(url_out)
        self.loss, self.delay, self.rng = loss, delay, rng
        self.queue = collections.deque()   # (due, channel, data): one delay, so FIFO
        self.received = self.dropped = self.forwarded = 0
        self.lc_in.subscribe(".*", self._on_message)

    def _on_message(self, channel, data):
        self.received += 1
        if self.rng.random() < self.loss:
            self.dropped += 1
            return
        if self.delay <= 0.0:
            self._forward(channel, data)
        else:
            self.queue.append((time.monotonic() + self.delay, channel, data))

    def _forward(self, channel, data):
        self.lc_out.publish(channel, data)
        self.forwarded += 1

    def deliver_due(self, now):
        while self.queue and self.queue[0][0] <= now:
            _, channel, data = self.queue.popleft()
            self._forward(channel, data)

    def next_due(self):
        return self.queue[0][0] if self.queue else None

    def counts(self):
        return {"in": self.url_in, "out": self.url_out, "received": self.received,
                "dropped": self.dropped, "forwarded": self.forwarded,
                "queued": len(self.queue)}


def _write_report(path, directions):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"links": [d.counts() for d in directions]}, f)
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m seamless.run.relay",
                                 description="a lossy, delayed LCM link (fault experiments)")
    ap.add_argument("--link", nargs=2, action="append", metavar=("IN", "OUT"), required=True,
                    help="forward every message received on URL IN to URL OUT")
    ap.add_argument("--loss", type=float, default=0.0, help="drop probability per message")
    ap.add_argument("--delay", type=float, default=0.0, help="delay per message [s]")
    ap.add_argument("--seed", type=int, default=1, help="seed of the drop stream")
    ap.add_argument("--report", required=True, help="JSON file of the counters")
    a = ap.parse_args(argv)
    try:
        Link(a.loss, a.delay, a.seed)
    except ValueError as e:
        ap.error(str(e))
    _die_with_parent()
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    # A stream per link: what one link drops does not depend on the other's traffic.
    directions = [_Direction(i, o, a.loss, a.delay, random.Random(f"{a.seed}/{k}"))
                  for k, (i, o) in enumerate(a.link)]
    fds = {d.lc_in.fileno(): d for d in directions}
    print("relay: ready", file=sys.stderr, flush=True)
    while not stop:
        now = time.monotonic()
        dues = [t for t in (d.next_due() for d in directions) if t is not None]
        timeout = max(0.0, min([WAIT_MAX] + [t - now for t in dues]))
        try:
            ready, _, _ = select.select(list(fds), [], [], timeout)
        except InterruptedError:
            continue
        for fd in ready:
            fds[fd].lc_in.handle()
        now = time.monotonic()
        for d in directions:
            d.deliver_due(now)
    _write_report(a.report, directions)
    return 0


if __name__ == "__main__":
    sys.exit(main())
