"""Where the project's build products are, seen from the installed package."""
import os
import sys
from pathlib import Path

# The package is installed editable from offline/, so the checkout is two levels up.
ROOT = Path(os.environ.get("SEAMLESS_ROOT", Path(__file__).resolve().parents[2]))
BUILD = ROOT / "build"
BIN = BUILD / "bin"
SR_SIM = BIN / "sr_sim"
SR_SIM_ARM = BIN / "sr_sim_arm"
SR_RUNTIME = BIN / "sr_runtime"
LCM_PYTHON = BUILD / "lcm" / "python"
SCENARIOS = ROOT / "scenarios"


def import_lcm_types():
    """Make the generated `srmsg` message package importable (it lives in build/, made by make)."""
    if not (LCM_PYTHON / "srmsg" / "__init__.py").exists():
        raise RuntimeError(f"LCM bindings missing in {LCM_PYTHON}: run `make` first")
    if str(LCM_PYTHON) not in sys.path:
        sys.path.insert(0, str(LCM_PYTHON))
    import srmsg
    return srmsg


def require_binaries():
    for exe in (SR_SIM, SR_SIM_ARM, SR_RUNTIME):
        if not os.access(exe, os.X_OK):
            raise RuntimeError(f"{exe} is missing: run `make` first")
