"""The runtime's action models, called from Python through ctypes.

The predictions are the runtime's own: the compiled tables (runtime/models/, one robot's
`sr_models_<robot>`)
registered with `sr_model_registry_init` and evaluated by `sr_model_predict` in
build/runtime/libsr_runtime.so, features, clamping and all, so a plot of predicted durations
shows exactly what the refiner minimises.

    m = Models("roller")
    m.predict("approachBall", [x, y, phi, vtra, xg, yg, phig, vtrag])  # -> (duration, mask)
"""
import ctypes
import functools

from seamless import native
from seamless.domain import soccer

# The runtime's capacities (sr/model.h, sr/actions.h; test_limits checks them).
SR_MODEL_MAX_TYPES = 16
N_PARAMS = 8                     # an action's parameters at most


class _Registry(ctypes.Structure):
    _fields_ = [("by_type", ctypes.c_void_p * SR_MODEL_MAX_TYPES), ("n_models", ctypes.c_int32),
                ("robot", ctypes.c_int32)]


class _Result(ctypes.Structure):
    _fields_ = [("duration", ctypes.c_double), ("clamped_mask", ctypes.c_uint32)]


@functools.lru_cache(maxsize=1)
def _lib():
    lib = native.runtime()          # raises if the library is not built
    lib.sr_model_registry_init.argtypes = [ctypes.POINTER(_Registry), ctypes.c_void_p,
                                           ctypes.c_int32]
    lib.sr_model_registry_init.restype = ctypes.c_int
    lib.sr_model_predict.argtypes = [ctypes.POINTER(_Registry), ctypes.c_int32,
                                     ctypes.POINTER(ctypes.c_double), ctypes.c_int32,
                                     ctypes.POINTER(_Result)]
    lib.sr_model_predict.restype = ctypes.c_int
    return lib


class Models:
    """The registry of one soccer robot's shipped models and those of no robot (the arm's):
    sr_models_<robot>, NULL-terminated, as sr_runtime --robot registers them."""

    def __init__(self, robot=soccer.DEFAULT_ROBOT):
        soccer.robot_id(robot)       # a ValueError for an unknown robot
        self.robot = robot
        lib = _lib()
        table = (ctypes.c_void_p * (SR_MODEL_MAX_TYPES + 1)).in_dll(lib, f"sr_models_{robot}")
        n = 0
        while n < SR_MODEL_MAX_TYPES and table[n]:
            n += 1
        self.n_models = n
        self._registry = _Registry()
        status = lib.sr_model_registry_init(ctypes.byref(self._registry),
                                            ctypes.addressof(table), n)
        if status != native.SR_OK:
            raise RuntimeError(f"sr_model_registry_init returned {status}")
        self._params = (ctypes.c_double * N_PARAMS)()
        self._result = _Result()

    def predict(self, action, params):
        """(predicted duration [s], clamped feature mask) of one action's 8 parameters."""
        kind = native.action_type(action) if isinstance(action, str) else int(action)
        if len(params) != N_PARAMS:
            raise ValueError(f"{action}: expected {N_PARAMS} parameters, got {len(params)}")
        for i, v in enumerate(params):
            self._params[i] = float(v)
        status = _lib().sr_model_predict(ctypes.byref(self._registry), kind, self._params,
                                         N_PARAMS, ctypes.byref(self._result))
        if status != native.SR_OK:
            raise RuntimeError(f"sr_model_predict({action}) returned {status} for "
                               f"{list(params)}")
        return self._result.duration, int(self._result.clamped_mask)

    def duration(self, action, params):
        return self.predict(action, params)[0]
