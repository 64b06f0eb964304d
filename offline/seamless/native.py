"""The one loader of what `make` builds for Python: the generated LCM classes and the C
libraries, and the facts they define (modes, action types, status codes, limits).

Python calls the C reference implementation instead of re-writing it: status names,
feature transforms, model predictions, the arm's kinematics. Enumerations come from the
generated LCM classes (lcm_types/*.lcm) and names from the runtime itself, never restated.
"""
import ctypes
import functools
import os
import sys
from pathlib import Path

from seamless.paths import LCM_PYTHON, MODEL_LIB, RUNTIME_LIB, SHIM_LIB

SR_OK = 0


def import_lcm_types():
    """The generated `srmsg` message package (it lives in build/, made by make)."""
    if not (LCM_PYTHON / "srmsg" / "__init__.py").exists():
        raise RuntimeError(f"LCM bindings missing in {LCM_PYTHON}: run `make` first")
    if str(LCM_PYTHON) not in sys.path:
        sys.path.insert(0, str(LCM_PYTHON))
    import srmsg
    return srmsg


@functools.lru_cache(maxsize=None)
def _cdll(path):
    return ctypes.CDLL(str(path))


def load(candidates, symbol, make):
    """The first of the library paths `candidates` that exists and exports `symbol`."""
    for path in candidates:
        if Path(path).exists():
            lib = _cdll(Path(path))
            if hasattr(lib, symbol):
                return lib
    raise RuntimeError(f"no library exporting {symbol} in {[str(p) for p in candidates]}: "
                       f"run `{make}`")


@functools.lru_cache(maxsize=1)
def runtime():
    """build/runtime/libsr_runtime.so: the runtime's core."""
    lib = load([RUNTIME_LIB], "sr_status_name", "make")
    for name in ("sr_status_str", "sr_status_name", "sr_actions_name"):
        f = getattr(lib, name)
        f.argtypes = [ctypes.c_int32]
        f.restype = ctypes.c_char_p
    lib.sr_limit.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_double)]
    lib.sr_limit.restype = ctypes.c_int
    lib.sr_limit_name.argtypes = [ctypes.c_int32]
    lib.sr_limit_name.restype = ctypes.c_char_p
    lib.sr_limit_count.restype = ctypes.c_int32
    return lib


def limit(name):
    """The runtime's own value of a named capacity, code or configured limit (sr/limits.h),
    for the tests that check the Python copies of C facts."""
    value = ctypes.c_double()
    if runtime().sr_limit(name.encode(), ctypes.byref(value)) != SR_OK:
        raise KeyError(f"the runtime has no limit {name!r}")
    return value.value


def limit_names():
    lib = runtime()
    return [lib.sr_limit_name(i).decode() for i in range(lib.sr_limit_count())]


def model_library():
    """The C feature transforms and model evaluator: $SEAMLESS_MODEL_LIB, the runtime's
    library, or the library of codegen/codegen.mk (features and evaluator alone)."""
    candidates = [Path(os.environ["SEAMLESS_MODEL_LIB"])] if "SEAMLESS_MODEL_LIB" in os.environ \
        else [RUNTIME_LIB, MODEL_LIB]
    return load(candidates, "sr_features_compute", "make model-lib")


def shim():
    """build/shim/libsr_arm_kin.so: the arm's kinematics over Eigen."""
    return load([SHIM_LIB], "sr_arm_kin_fk", "make shim")


def status_name(code):
    """The symbol of an sr_status code, e.g. 0 -> 'SR_OK'."""
    return runtime().sr_status_name(int(code)).decode()


def status_text(code):
    """The symbol and its description, e.g. 'SR_E_BALL_LOST: the ball left the dribbler'."""
    return runtime().sr_status_str(int(code)).decode()


def _constants(cls, prefix):
    return {k[len(prefix):]: getattr(cls, k) for k in dir(cls) if k.startswith(prefix)}


@functools.lru_cache(maxsize=1)
def modes():
    """{name: chain_t.MODE_*} in the order of their values: default, greedy, refined."""
    m = _constants(import_lcm_types().chain_t, "MODE_")
    return {k.lower(): v for k, v in sorted(m.items(), key=lambda kv: kv[1])}


def mode_names():
    return tuple(modes())


@functools.lru_cache(maxsize=1)
def action_types():
    """{name: action_t.ACTION_*}: every action type of the LCM classes, named as the
    runtime names it (sr_actions_name, the name its events carry: "approachBall")."""
    lib = runtime()
    types = sorted(_constants(import_lcm_types().action_t, "ACTION_").values())
    return {lib.sr_actions_name(t).decode(): t for t in types}


def action_type(name):
    types = action_types()
    if name not in types:
        raise KeyError(f"no action {name!r} in this runtime ({', '.join(types)})")
    return types[name]
