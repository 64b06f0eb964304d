"""Where the project's files and build products are, seen from the installed package."""
import os
from pathlib import Path

# The package is installed editable from offline/, so the checkout is two levels up.
ROOT = Path(os.environ.get("SEAMLESS_ROOT", Path(__file__).resolve().parents[2]))
BUILD = ROOT / "build"
BIN = BUILD / "bin"
SR_SIM = BIN / "sr_sim"
SR_SIM_ARM = BIN / "sr_sim_arm"
SR_RUNTIME = BIN / "sr_runtime"
LCM_PYTHON = BUILD / "lcm" / "python"
# The C libraries Python calls (seamless.native loads them).
RUNTIME_LIB = BUILD / "runtime" / "libsr_runtime.so"
MODEL_LIB = BUILD / "model" / "libsr_model.so"          # codegen/codegen.mk: make model-lib
SHIM_LIB = BUILD / "shim" / "libsr_arm_kin.so"
SCENARIOS = ROOT / "scenarios"
DOMAINS = ROOT / "offline" / "domains"                  # PDDL domains, bindings, worlds
MODEL_DIR = ROOT / "runtime" / "models"                 # the generated action models
MODEL_DATA = MODEL_DIR / "data"                         # ... and the logs they came from
BINDINGS_DIR = ROOT / "runtime" / "bindings"            # the generated binding tables


def require_binaries():
    for exe in (SR_SIM, SR_SIM_ARM, SR_RUNTIME):
        if not os.access(exe, os.X_OK):
            raise RuntimeError(f"{exe} is missing: run `make` first")
