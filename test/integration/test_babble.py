"""`seamless babble`: real simulators and runtimes over LCM, a log that does not depend on
the number of parallel instances, and rows that read back."""
import json

from seamless.learn import execlog


def test_babble_log_is_deterministic_and_reads_back(cli, tmp_path):
    logs = []
    for jobs in (1, 2):
        out = tmp_path / f"d{jobs}.lcmlog"
        r = cli("babble", "--action", "dribbleBall", "-n", 6, "--seed", 5, "--jobs", jobs,
                "--out", out, "--json")
        assert r.returncode == 0, r.stderr
        s = json.loads(r.stdout)
        assert s["episodes"] == 6 and s["jobs"] == jobs
        logs.append(out.read_bytes())
    assert logs[0] == logs[1]
    rows, report = execlog.read([tmp_path / "d1.lcmlog"], ["approachBall", "dribbleBall"])
    assert report.exec_events == sum(s["events"].values())
    assert not report.corrupt and not report.unknown_channels and not report.truncated
    # Every episode approaches; those that got the ball dribble it.
    approach = rows["approachBall"]
    assert len(approach.params) + sum(approach.skipped.values()) == 6
    assert len(rows["dribbleBall"].params) == s["rows"]


def test_babble_talks_to_an_external_robot_over_lcm_only(netns_script, tmp_path):
    from pathlib import Path
    out = tmp_path / "robot.lcmlog"
    r = netns_script(Path(__file__).with_name("babble_external.py"), out)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["jobs"] == 1 and s["episodes"] == 3
    rows, _ = execlog.read([out], ["approachBall"])
    assert len(rows["approachBall"].params) == s["rows"] > 0
