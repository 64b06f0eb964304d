"""The runtime refuses the states of another robot than its own, over real LCM."""
import json
from pathlib import Path

from seamless.domain import soccer
from seamless.native import status_name

SCRIPT = Path(__file__).with_name("runtime_robot.py")


def test_a_runtime_drops_another_robots_states_with_a_status(netns_script):
    r = netns_script(SCRIPT)
    assert r.returncode == 0, r.stderr + r.stdout
    out = json.loads(r.stdout.strip().splitlines()[-1])
    rc, err = out["unknown_robot"]
    assert rc == 2 and "tank is not roller or guide" in err
    assert out["status_robot"] == soccer.ROBOTS["guide"]
    assert out["foreign_dropped"] == 5
    assert status_name(out["foreign_status"]) == "SR_E_ROBOT"
    assert not out["foreign_answered"]
    assert out["own_answered"] == list(range(5))
    assert "drives the guide robot, not the roller robot" in out["session_refused"]
