"""sr_runtime's refiner options: a bad value is a usage error (exit 2) that names the
option, before any LCM socket opens; good ones start the runtime. Run in a private network
namespace all the same, as every runtime process here."""
import os
import signal
import subprocess
import time

import pytest

from seamless.paths import BIN

PYTHON_NETNS = [".venv/bin/python", "-m", "seamless.run.netns"]


def runtime(*args, timeout=10):
    return subprocess.run([*PYTHON_NETNS, str(BIN / "sr_runtime"), *args], capture_output=True,
                          text=True, timeout=timeout)


@pytest.mark.parametrize("args, names", [
    (["--refine-deadline-us", "0"], "--refine-deadline-us"),
    (["--refine-deadline-us", "-5"], "--refine-deadline-us"),
    (["--refine-evals", "0"], "--refine-evals"),
    (["--refine-evals", "many"], "--refine-evals"),
    (["--refine-seed", "x1"], "--refine-seed"),
    (["--refine-strategy", "annealing"], "--refine-strategy"),
])
def test_bad_refiner_option_is_a_usage_error(args, names):
    r = runtime(*args)
    assert r.returncode == 2, r.stderr
    assert names in r.stderr


def test_good_refiner_options_start_the_runtime():
    # It runs until told to stop: still running after a second means it started.
    proc = subprocess.Popen([*PYTHON_NETNS, str(BIN / "sr_runtime"), "--refine-strategy", "ga",
                             "--refine-evals", "500", "--refine-deadline-us", "2000",
                             "--refine-seed", "7", "--quiet"], start_new_session=True,
                            stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(1.0)
        assert proc.poll() is None, proc.stderr.read()
    finally:
        os.killpg(proc.pid, signal.SIGTERM)   # the runtime and the namespace's wrapper
        proc.wait(timeout=10)
