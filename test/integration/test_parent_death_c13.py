"""The runtime and the simulators stop when their parent dies (PR_SET_PDEATHSIG), cleanly:
run in a private network namespace, as every process that opens LCM here."""
import json
from pathlib import Path

SCRIPT = Path(__file__).with_name("parent_death_c13.py")


def test_children_end_within_2_s_of_their_parents_sigkill(netns_script):
    r = netns_script(SCRIPT, timeout=60)
    assert r.returncode == 0, r.stderr + r.stdout
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert all(out["alive_before"].values()), out
    assert set(out["exits"]) == {"sr_runtime", "sr_sim", "sr_sim_arm"}, out
    for name, e in out["exits"].items():
        assert e["after_s"] < 2.0, (name, e)
        assert e["exit_code"] == 0, (name, e)   # stopped on the SIGTERM, not killed
    assert out["final_stop_published"], out
