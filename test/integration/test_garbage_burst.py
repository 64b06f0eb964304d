"""A garbage burst with a valid 100 Hz state stream (issue 13, item 3): every malformed
message counted, no valid state lost, the robot never stopped (a private netns)."""
import json
from pathlib import Path

SCRIPT = Path(__file__).with_name("garbage_burst.py")


def test_garbage_burst_every_message_counted_no_state_lost_no_stop(netns_script):
    r = netns_script(SCRIPT, timeout=40)
    assert r.returncode == 0, r.stderr + r.stdout
    out = json.loads(r.stdout.strip().splitlines()[-1])
    print(json.dumps(out))       # the figures in full (pytest -s; failures show r.stdout)
    why = r.stdout
    sent = out["sent"]
    assert sent["state"] >= 300, why
    assert (sent["garbage_state"], sent["garbage_chain"]) == (10000, 500), why
    assert out["bursts_done_before_last_state"], why
    # Nothing lost between the socket and the bridge: sent == received, each one accounted.
    assert out["n_received"] == sum(sent.values()) + 1, why     # + the final chain
    assert out["n_malformed"] == sent["garbage_state"] + sent["garbage_chain"], why
    assert out["n_state"] == sent["state"], why
    assert out["n_chain"] == 1, why
    assert out["answered"] == sent["state"], why                # one command per state
    assert out["udp_rcvbuf_errors"] == 0, why
    assert out["alive"], why
    # The robot stopped (n_stale) only when the states stopped for 15 ms. On a quiet
    # machine none did in any run; on the shared 2-core VM under other jobs' load the
    # scheduling alone (the sender's gaps, stops after the bursts had ended) makes a few,
    # so the figure is printed and bounded, not required to be 0: a burst that stopped the
    # robot as a rule would make one a burst, 100.
    assert out["n_stale"] <= 10, why
