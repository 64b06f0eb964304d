"""A garbage burst with a valid 100 Hz state stream (issue 13, item 3): every malformed
message counted, no valid state lost, the robot never stopped (a private netns)."""
import json
from pathlib import Path

import pytest

SCRIPT = Path(__file__).with_name("garbage_burst.py")


def test_garbage_burst_every_message_counted_no_state_lost_no_stop(netns_script):
    r = netns_script(SCRIPT, timeout=40)
    assert r.returncode == 0, r.stderr + r.stdout
    out = json.loads(r.stdout.strip().splitlines()[-1])
    sent = out["sent"]
    assert sent == {"state": 300, "garbage_state": 10000, "garbage_chain": 500}, out
    assert out["bursts_done_before_last_state"], out
    # Nothing lost between the socket and the bridge: sent == received, each one accounted.
    assert out["n_received"] == sum(sent.values()) + 1, out     # + the final chain
    assert out["n_malformed"] == sent["garbage_state"] + sent["garbage_chain"], out
    assert out["n_state"] == sent["state"], out
    assert out["n_chain"] == 1, out
    assert out["answered"] == sent["state"], out                 # one command per state
    assert out["udp_rcvbuf_errors"] == 0, out
    assert out["alive"], out
    if not out["rt"]:
        pytest.skip("no SCHED_FIFO here: the 15 ms stale watchdog is at the mercy of other "
                    "jobs on a loaded machine, so n_stale is not asserted (counts were)")
    # The states left on time (the stream runs above the runtime), so any stop is the
    # runtime's: none, and it ran throughout (READY before the first state, then RUNNING).
    assert out["max_gap_ms"] < 14.0, out
    assert out["n_stale"] == 0, out
    assert out["states_during"] in ([2], [1, 2]), out
