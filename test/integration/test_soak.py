"""`seamless soak` (make soak, docs/soak.md) in small: 30 lock-step episodes, 5 scenarios
in the three modes (so each (scenario, mode) runs twice and its repeat is compared with
its reference), no load, through one Session in a private namespace of its own."""
import json

import pytest


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    from conftest import run_cli
    out = tmp_path_factory.mktemp("soak") / "report.json"
    r = run_cli("soak", "--episodes", "30", "--scenarios", "5", "--no-load",
                "--sample-every", "5", "--time-limit", "120", "--out", out, timeout=180)
    assert r.returncode == 0, r.stderr[-3000:] + r.stdout
    assert "false failures: 0" in r.stdout
    return json.loads(out.read_text())


def test_no_failures_and_one_session(report):
    assert report["episodes_run"] == 30 and report["stopped_early"] is None
    assert report["failures"] == 0 and report["false_failures"] == 0
    assert report["references"] == 15 and report["load_workers"] == 0
    assert set(report["pids"]) == {"sim", "runtime"}
    assert report["seed_stream"][:2] == [0x50AC, 1]


def test_rss_sampled(report):
    samples = report["rss_samples"]
    assert [s["episode"] for s in samples] == [0, 5, 10, 15, 20, 25, 30]
    for s in samples:
        assert s["rss_kib"]["sim"] > 0 and s["rss_kib"]["runtime"] > 0
        assert len(s["loadavg"]) == 3
    for name in ("sim", "runtime"):
        rss = report["rss"][name]
        assert rss["after_warmup_kib"] > 0 and rss["max_kib"] >= rss["last_kib"] > 0
        assert rss["growth_after_warmup_percent"] is not None


def test_a_repeat_that_differs_is_named():
    from seamless.study import soak
    ref = {"success": True, "events": [(0, 0, 3.2, 320), (1, 0, 4.0, 720)],
           "ball_final": (1.0, 2.0)}
    assert soak.difference(ref, dict(ref)) is None
    got = dict(ref, events=[(0, 0, 3.2, 320), (1, 0, 4.01, 721)], ball_final=(1.0, 2.5))
    text = soak.difference(ref, got)
    assert "action 1" in text and "ball_final" in text
    assert "success True -> False" in soak.difference(ref, dict(ref, success=False))


@pytest.mark.parametrize("args, message", [
    (["--episodes", "0"], "out of range"),
    (["--episodes", "ten"], "expected an integer"),
    (["--time-limit", "-1"], "seconds > 0"),
    (["--sample-every", "0"], "out of range"),
    (["--seed", "-1"], "out of range"),
    (["--scenarios", "0"], "out of range"),
    (["--out", "/proc/no/such/report.json"], "--out"),
])
def test_bad_options_exit_2(cli, args, message):
    r = cli("soak", *args, timeout=30)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr and "Traceback" not in r.stderr
