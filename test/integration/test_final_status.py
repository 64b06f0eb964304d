"""Success is judged from the simulator's final status, not from catching one state (issue
13, item 2); the simulator's reason for refusing a reset reaches the session at once (item 6).
The scenario runs in final_status.py, in a private network namespace."""
import json
from pathlib import Path

SCRIPT = Path(__file__).with_name("final_status.py")


def test_lost_final_states_do_not_fail_and_refused_resets_name_the_reason(netns_script):
    r = netns_script(SCRIPT, 5)
    assert r.returncode == 0, r.stderr + r.stdout
    out = json.loads(r.stdout.strip().splitlines()[-1])
    ref, dropped = out["reference"], out["dropped"]
    assert ref["success"] and out["reference_final_source"] == "sim_status"
    # The states of the last 5 ticks, the end tick's among them, never reached the session...
    assert out["dropped_last_state_tick"] <= out["dropped_end_tick"] - 5
    # ... which the states alone cannot tell (the old judgement failed such an episode) ...
    assert out["dropped_without_status"] is False
    # ... but the simulator's status of the end tick can: the same episode, bit for bit.
    assert out["dropped_final_source"] == "sim_status"
    assert dropped == ref

    soccer = out["soccer_refused"]
    assert soccer["error"] is not None and "RESET_OVERLAP" in soccer["error"], soccer
    assert "the ball overlaps the robot" in soccer["error"]
    assert soccer["seconds"] < 2.0, soccer
    assert out["after_refusal"] is True

    arm = out["arm_refused"]
    assert arm["error"] is not None and "RESET_OUT_OF_STOPS" in arm["error"], arm
    assert arm["seconds"] < 2.0, arm

    cli = out["cli"]
    assert cli["rc"] == 1, cli
    assert cli["stderr"].startswith("seamless: the simulator refused the reset"), cli
    assert "RESET_OVERLAP" in cli["stderr"] and "Traceback" not in cli["stderr"], cli
    assert cli["seconds"] < 2.0 + 3.0, cli   # 2 s, and the two processes' start and end
