"""The runtime process against bad input over real LCM (a Python plant in a private netns)."""
import json
from pathlib import Path

from seamless.native import status_name

SCRIPT = Path(__file__).with_name("runtime_inputs.py")


def test_bad_messages_are_counted_dropped_and_inputs_stopping_stops_the_robot(netns_script):
    r = netns_script(SCRIPT)
    assert r.returncode == 0, r.stderr + r.stdout
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["malformed_counted"] == 6
    assert out["alive_after_garbage"] and out["alive_at_end"]
    assert status_name(out["empty_range_status"]) == "SR_E_RANGE_EMPTY"
    assert out["answered_ticks"] == list(range(20))
    assert out["answers_match_epoch"] and out["moving"]
    assert not out["nan_answered"] and out["stale_after_nan"]
    assert out["stop_is_zero"]
    # Two control periods (20 ms) plus one period of wait granularity; generous for a loaded
    # machine (the figure itself is reported by the test's output and the closing note).
    assert 0.010 < out["stop_latency_s"] < 0.2
    assert out["n_stale"] >= 1 and out["stops_repeat"] >= 2
    assert out["resumed"]
