"""Lock-step that tolerates loss (issue 13, item 1): through a relay that drops 5 % of the
states and commands every episode completes, exactly as without loss, and an episode that
cannot go on ends within a second naming what was lost. The episodes run in
lossy_lockstep.py, in a private network namespace."""
import json
from pathlib import Path

import pytest

SCRIPT = Path(__file__).with_name("lossy_lockstep.py")
KEYS = ("scenario", "mode", "success", "total_executed_duration", "ticks", "ball_final")


@pytest.fixture(scope="module")
def observed():
    from conftest import run_in_netns
    r = run_in_netns(SCRIPT, 0.05, 11, timeout=300)
    assert r.returncode == 0, r.stderr + r.stdout
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_every_episode_completes_through_5_percent_loss_as_without(observed):
    ref, lossy = observed["reference"], observed["lossy"]
    assert len(ref) == len(lossy) == 15
    for a, b in zip(ref, lossy):
        assert a["success"] and a["lost"] is None, a
        assert b["lost"] is None, b
        assert {k: b[k] for k in KEYS} == {k: a[k] for k in KEYS}
    # The link lost something in every direction, and the two ends made up for it.
    dropped = [link["dropped"] for link in observed["relay"]["links"]]
    assert len(dropped) == 2 and all(d > 100 for d in dropped), observed["relay"]
    # Every loss is made up for by a resend, except that an episode's last exchange may be
    # lost after the runtime has reported the chain done (on its status channel, not through
    # the relay) and the session has paused the simulator: nothing is left to resend then.
    assert sum(b["link"]["states_resent"] for b in lossy) >= sum(dropped) - len(lossy)
    assert sum(b["link"]["commands_resent"] for b in lossy) > 0
    # Without loss a resend is rare (a late process on a loaded machine), never lost.
    assert all(a["link"]["round_trip"] > 0 for a in ref)


def test_the_arm_completes_through_loss_as_without(observed):
    a, b = observed["arm_reference"], observed["arm_lossy"]
    assert a["success"] and b["success"] and b["lost"] is None
    assert b["total_executed_duration"] == a["total_executed_duration"]
    assert b["link"]["states_resent"] > 0


def test_a_runtime_that_stops_answering_ends_the_episode_within_a_second(observed):
    st = observed["stalled_runtime"]
    assert not st["success"]
    assert st["lost"].startswith("lock-step stalled: the simulator got no command for tick")
    assert st["seconds_after_stop"] < 1.0, st


def test_a_simulator_that_stops_ends_the_episode_within_a_second(observed):
    st = observed["stopped_sim"]
    assert not st["success"]
    assert st["lost"].startswith("the states stopped"), st
    assert st["seconds_after_stop"] < 1.0, st


def test_the_session_goes_on_after_the_stops(observed):
    ref = observed["reference"][:3]
    assert [{k: e[k] for k in KEYS} for e in observed["after_stops"]] == \
        [{k: e[k] for k in KEYS} for e in ref]
