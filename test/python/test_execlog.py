"""Training rows from LCM logs: bad content is reported with a count and a reason, the rest
is used."""
import lcm
import numpy as np

from seamless.learn import execlog
from seamless.native import import_lcm_types


def event(sr, name="approachBall", type_=2, status=0, duration=2.5, n_params=8, x=0.0):
    e = sr.exec_event_t()
    e.name, e.action_type, e.status, e.n_params = name, type_, status, n_params
    e.param = [x, 1.0, 0.0, 0.0, 3.0, 1.0, 0.5, 0.2]
    e.param_id = list(range(8))
    e.is_free = [False] * 8
    e.executed_duration = duration
    return e.encode()


def write_log(path, entries, tail=b""):
    log = lcm.EventLog(str(path), "w", overwrite=True)
    for k, (channel, data) in enumerate(entries):
        log.write_event(k, channel, data)
    log.close()
    if tail:
        with open(path, "ab") as f:
            f.write(tail)


def test_good_rows_are_used_and_everything_else_is_reported(tmp_path):
    sr = import_lcm_types()
    path = tmp_path / "robot.lcmlog"
    write_log(path, [
        ("SR_EXEC", event(sr, x=1.0)),
        ("SR_EXEC_robot2", event(sr, x=2.0)),               # a suffixed robot: used
        ("SR_EXEC", event(sr, name="dribbleBall", type_=3)),  # another action: not asked
        ("SR_EXEC", event(sr, status=-14)),                 # failed: skipped, counted
        ("SR_EXEC", b"\x00not an event\xff" * 4),           # does not decode
        ("SR_EXEC", event(sr)[:40]),                        # truncated
        ("SR_EXEC", event(sr, name="kickBall", type_=9)),   # unknown action
        ("SR_EXEC", event(sr, duration=float("nan"))),      # no duration
        ("SR_EXEC", event(sr, n_params=5)),                 # wrong parameter count
        ("SR_STATE", sr.state_t().encode()),                # known channel, not used
        ("CAMERA_FRAMES", b"jpeg..."),                      # unknown channel
        ("CAMERA_FRAMES", b"jpeg..."),
    ], tail=b"\xed\xa1\xda\x01\x00\x00")                    # a torn last event
    rows, report = execlog.read([path], ["approachBall"])
    p, d = rows["approachBall"].arrays()
    assert p.shape == (2, 8) and list(p[:, 0]) == [1.0, 2.0]
    assert list(d) == [2.5, 2.5]
    assert rows["approachBall"].skipped == {"action failed (status -14)": 1}
    assert report.unknown_channels == {"CAMERA_FRAMES": 2}
    assert sum(report.corrupt.values()) == 5
    assert sum(v for k, v in report.corrupt.items() if k.startswith("does not decode")) == 2
    assert any("kickBall" in k for k in report.corrupt)
    assert any("5 parameters" in k for k in report.corrupt)
    assert report.truncated
    text = "\n".join(report.lines())
    assert "unknown channel 'CAMERA_FRAMES'" in text and "cut short" in text


def test_missing_log_is_a_clear_error(tmp_path):
    import pytest
    with pytest.raises(RuntimeError, match="cannot read the log"):
        execlog.read([tmp_path / "none.lcmlog"], ["approachBall"])
