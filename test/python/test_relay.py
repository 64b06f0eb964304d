"""The relay of the fault experiments refuses a loss or delay it cannot make, with a clear
error (the link itself is exercised by test/integration/test_lossy_lockstep.py)."""
import subprocess
import sys

import pytest

from seamless.run.relay import Link


@pytest.mark.parametrize("kw, field", [({"loss": 1.0}, "loss"), ({"loss": -0.1}, "loss"),
                                       ({"delay": -1e-3}, "delay"), ({"delay": 2.0}, "delay")])
def test_a_link_out_of_range_names_its_field(kw, field):
    with pytest.raises(ValueError, match=f"relay {field}"):
        Link(**kw)


def test_the_relay_command_refuses_a_bad_loss_without_a_traceback():
    r = subprocess.run([sys.executable, "-m", "seamless.run.relay", "--link", "a", "b",
                        "--loss", "1.5", "--report", "/dev/null"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert "relay loss 1.5" in r.stderr and "Traceback" not in r.stderr
