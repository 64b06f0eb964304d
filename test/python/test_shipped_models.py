"""The shipped action models (runtime/models/): the runtime's own compiled tables predict
exactly what Python predicts, bit for bit, on every row of the logs they came from."""
import ctypes

import numpy as np
import pytest

from seamless.learn import execlog, models, train
from seamless.paths import BUILD
from seamless_codegen import models as codegen


class Result(ctypes.Structure):
    _fields_ = [("duration", ctypes.c_double), ("clamped_mask", ctypes.c_uint32)]


@pytest.fixture(scope="module")
def runtime_lib():
    lib = ctypes.CDLL(str(BUILD / "runtime" / "libsr_runtime.so"))
    lib.sr_model_predict_one.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double),
                                         ctypes.c_int32, ctypes.POINTER(Result)]
    lib.sr_model_predict_one.restype = ctypes.c_int
    return lib


@pytest.mark.parametrize("babbling", models.SHIPPED, ids=lambda b: b.name)
def test_runtime_tables_equal_python_on_every_logged_row(runtime_lib, babbling):
    rows, _ = execlog.read([babbling.log], [babbling.action])
    params, durations = rows[babbling.action].arrays()
    m = train.train_action(params, durations, babbling.action, source=babbling.log.name,
                           robot=babbling.robot)
    want, want_mask = m.predict_params(params)
    table = ctypes.addressof(ctypes.c_char.in_dll(runtime_lib, codegen.symbol(m)))
    res = Result()
    got = np.empty(len(params))
    p = np.ascontiguousarray(params)
    for i in range(len(p)):
        assert runtime_lib.sr_model_predict_one(
            table, p[i].ctypes.data_as(ctypes.POINTER(ctypes.c_double)), 8,
            ctypes.byref(res)) == 0
        got[i] = res.duration
        assert res.clamped_mask == want_mask[i] == 0    # logged rows lie in the domain
    assert np.array_equal(got.view(np.int64), want.view(np.int64))
    # And the figures the manifest reports are the ones this training gives.
    fig = next(f for f in models.manifest() if f["action"] == babbling.action)
    assert fig["test_mae_s"] == m.test_mae and fig["leaves"] == m.tree.n_leaves_
