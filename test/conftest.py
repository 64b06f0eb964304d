import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SEAMLESS = ROOT / ".venv" / "bin" / "seamless"
PYTHON = ROOT / ".venv" / "bin" / "python"


def run_cli(*args, timeout=300):
    """Run the `seamless` command as a user would; returns the CompletedProcess."""
    return subprocess.run([str(SEAMLESS), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def run_in_netns(script, *args, timeout=120):
    """Run a Python test script in a private network namespace of its own."""
    return subprocess.run([str(PYTHON), "-m", "seamless.run.netns", str(PYTHON), str(script),
                           *map(str, args)], capture_output=True, text=True, timeout=timeout,
                          cwd=ROOT)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def netns_script():
    return run_in_netns
