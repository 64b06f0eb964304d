"""Code generation: golden files, byte-identical regeneration, the ABI lock, and the
generated C against the Python model, bit for bit on every row (compiled with the
runtime's flags, -std=c11 -ffp-contract=off, at several optimisation levels)."""
import ctypes
import math
import os
import re
import subprocess

import numpy as np
import pytest

from seamless.learn import features, synthetic, train
from seamless.paths import ROOT
from seamless_codegen import models as codegen

GOLDEN = ROOT / "test" / "golden" / "codegen"
CFLAGS = ["-std=c11", "-ffp-contract=off", "-Wall", "-Wextra", "-Wpedantic", "-Wundef",
          "-Wdouble-promotion", "-Wfloat-conversion", "-Wconversion",
          "-Wmissing-prototypes", "-Werror", "-fPIC"]
# The model code and what its planned transforms call (the controllers' estimate).
C_SOURCES = sorted(str(p) for d in ("features", "model", "actions")
                   for p in (ROOT / "runtime" / "src" / d).glob("*.c")) + \
    [str(ROOT / "runtime" / "src" / "config" / "config.c")]


@pytest.fixture(scope="module", autouse=True)
def model_lib():
    subprocess.run(["make", "-s", "-f", "codegen/codegen.mk", "model-lib"], cwd=ROOT,
                   check=True)


def golden_rows():
    """A small fixed data set: seeded parameters, durations from a closed formula."""
    rng = np.random.default_rng(2007)
    n = 120
    p = np.column_stack([rng.uniform(-4, 4, n), rng.uniform(-3, 3, n),
                         rng.uniform(-3, 3, n), rng.uniform(0, 1, n),
                         rng.uniform(-4, 4, n), rng.uniform(-3, 3, n),
                         rng.uniform(-3, 3, n), rng.uniform(0, 0.5, n)])
    d = [math.hypot(r[4] - r[0], r[5] - r[1]) / 1.5 + 0.4 * abs(r[2]) + (1.0 if r[7] > 0.25
         else 0.0) for r in p.tolist()]
    return p, np.array(d)


def golden_model():
    p, d = golden_rows()
    return train.train_action(p, d, "dribbleBall", source="golden rows of "
                              "test/python/test_codegen.py", min_samples_leaf=10)


def compile_lib(tmp_path, files, opt, name="libgen.so"):
    gen = tmp_path / ("gen" + re.sub(r"\W", "_", opt))
    codegen.write(files, gen)
    out = tmp_path / name
    cmd = ["cc", *CFLAGS, *opt.split(), "-shared", f"-I{ROOT / 'runtime' / 'include'}",
           f"-I{ROOT / 'runtime' / 'internal'}", f"-I{gen}", *C_SOURCES,
           *sorted(str(gen / f) for f in files if f.endswith(".c")), "-o", str(out), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return ctypes.CDLL(str(out))


class Result(ctypes.Structure):
    _fields_ = [("duration", ctypes.c_double), ("clamped_mask", ctypes.c_uint32)]


def bind(lib):
    dp = ctypes.POINTER(ctypes.c_double)
    lib.sr_model_tree_eval.argtypes = [ctypes.c_void_p, dp, dp]
    lib.sr_model_tree_eval.restype = ctypes.c_int
    lib.sr_model_predict_one.argtypes = [ctypes.c_void_p, dp, ctypes.c_int32,
                                         ctypes.POINTER(Result)]
    lib.sr_model_predict_one.restype = ctypes.c_int
    lib.sr_model_validate.argtypes = [ctypes.c_void_p]
    lib.sr_model_validate.restype = ctypes.c_int
    return lib


def model_ptr(lib, m):
    return ctypes.addressof(ctypes.c_char.in_dll(lib, f"sr_model_{m.action.c_name}"))


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.int64)


# ---- golden and determinism -------------------------------------------------------------
def test_golden_files():
    files = codegen.generate([golden_model()])
    if os.environ.get("SR_UPDATE_GOLDEN") == "1":
        codegen.write(files, GOLDEN)
    stale = codegen.differing(files, GOLDEN)
    assert not stale, (f"{stale} differ from {GOLDEN}; if the change is intended, "
                       "regenerate with SR_UPDATE_GOLDEN=1 pytest test/python/test_codegen.py")


def test_generating_twice_gives_identical_bytes():
    a = codegen.generate([golden_model()])
    b = codegen.generate([golden_model()])  # trained again from the same rows
    assert a == b
    p, d = synthetic.navigation_dataset(300, seed=4)
    m1 = train.train_action(p, d, "goToPose")
    m2 = train.train_action(p.copy(), d.copy(), "goToPose")
    assert codegen.generate([m1]) == codegen.generate([m2])


def test_banner_and_literals():
    m = golden_model()
    files = codegen.generate([m])
    for name, text in files.items():
        assert text.startswith(f"/* {name}: ")
        assert "GENERATED FILE, DO NOT EDIT. Regenerate with `make models`" in text
        assert f"generator: seamless_codegen.models {codegen.GENERATOR_VERSION}" in text
        assert str(ROOT) not in text and "/home/" not in text and "/tmp" not in text
        assert not re.search(r"\b20\d\d-\d\d-\d\d\b", text)  # no dates
    c = files["sr_model_dribble_ball.c"]
    assert f"sha256 {m.data_sha256}" in c and f"sha256 {m.options_sha256}" in c
    # Outside comments, every float in the tables is a hex literal that round-trips.
    code = re.sub(r"/\*.*?\*/", "", c, flags=re.S)
    decimals = re.findall(r"(?<![\w.])\d+\.\d*(?:[eE][-+]?\d+)?", code)
    assert decimals == []
    hexes = [float.fromhex(h) for h in re.findall(r"-?0x[0-9a-f.]+p[-+]\d+", code)]
    expected = ([float(t) for t, f in zip(m.tree.tree_threshold_, m.tree.tree_feature_)]
                + m.tree.leaf_coef_.ravel().tolist() + m.tree.domain_min_.tolist()
                + m.tree.domain_max_.tolist())
    assert hexes == expected  # leaves carry 0x0p+0 as threshold, as the tree does


def test_abi_in_generator_equals_runtime_header():
    h = (ROOT / "runtime" / "include" / "sr" / "model.h").read_text()
    assert re.search(r"#define SR_MODEL_ABI (\d+)", h).group(1) == str(codegen.MODEL_ABI)


def test_abi_mismatch_fails_the_build(tmp_path):
    files = codegen.generate([golden_model()], abi=codegen.MODEL_ABI + 1)
    codegen.write(files, tmp_path)
    r = subprocess.run(["cc", *CFLAGS, f"-I{ROOT / 'runtime' / 'include'}",
                        f"-I{ROOT / 'runtime' / 'internal'}", f"-I{tmp_path}",
                        "-c", str(tmp_path / "sr_model_dribble_ball.c"), "-o",
                        str(tmp_path / "x.o")], capture_output=True, text=True)
    assert r.returncode != 0
    assert "model ABI mismatch: regenerate with make models" in r.stderr


# ---- C against Python, bit for bit --------------------------------------------------------
@pytest.fixture(scope="module")
def nav_models():
    out = []
    for spec, seed in (("approachBall", 11), ("dribbleBall", 12)):
        p, d = synthetic.navigation_dataset(600, seed=seed)
        out.append((train.train_action(p, d, spec), p))
    return out


@pytest.mark.parametrize("opt", ["-O0", "-O2", "-O3 -march=native"])
def test_c_equals_python_on_every_row(tmp_path, nav_models, opt):
    models = [m for m, _ in nav_models]
    lib = bind(compile_lib(tmp_path, codegen.generate(models), opt))
    for m, params in nav_models:
        ptr = model_ptr(lib, m)
        assert lib.sr_model_validate(ptr) == 0
        # Every training row, the held-out third included, and rows far outside.
        rng = np.random.default_rng(99)
        outside = np.column_stack([rng.uniform(-30, 30, (300, 2)), rng.uniform(-9, 9, 300),
                                   rng.uniform(-1, 4, 300), rng.uniform(-30, 30, (300, 2)),
                                   rng.uniform(-9, 9, 300), rng.uniform(-1, 4, 300)])
        rows = np.vstack([params, outside])
        x = features.transform(m.action, rows)
        py = m.tree.predict(x)
        y = ctypes.c_double()
        c = np.empty(len(x))
        xs = np.ascontiguousarray(x)
        for i in range(len(xs)):
            assert lib.sr_model_tree_eval(ptr, xs[i].ctypes.data_as(
                ctypes.POINTER(ctypes.c_double)), ctypes.byref(y)) == 0
            c[i] = y.value
        assert np.array_equal(bits(c), bits(py)), f"{m.action.name}: tree differs ({opt})"
        # The whole prediction from parameters: features, clamp and its flags, floor.
        dur, mask = m.predict_params(rows)
        res = Result()
        cd, cm = np.empty(len(rows)), np.empty(len(rows), dtype=np.uint32)
        pr = np.ascontiguousarray(rows)
        for i in range(len(pr)):
            assert lib.sr_model_predict_one(ptr, pr[i].ctypes.data_as(
                ctypes.POINTER(ctypes.c_double)), 8, ctypes.byref(res)) == 0
            cd[i], cm[i] = res.duration, res.clamped_mask
        assert np.array_equal(bits(cd), bits(dur)), f"{m.action.name}: duration ({opt})"
        assert np.array_equal(cm, mask)
        assert mask[:len(params)].max() == 0        # training rows lie in the domain
        assert np.count_nonzero(mask[len(params):]) > 250  # the outside rows are flagged


def test_clamped_prediction_is_the_domain_edge(nav_models):
    m, params = nav_models[0]
    row = params[:1].copy()
    row[0, 4] = row[0, 0] + 500.0  # a goal 500 m away
    row[0, 5] = row[0, 1]
    dur, mask = m.predict_params(row)
    assert mask[0] & 1  # dist
    x = features.transform(m.action, row)
    x[0, 0] = m.tree.domain_max_[0]
    assert dur[0] == max(m.tree.predict(x)[0], 0.0)


# ---- the index, the training entry point -------------------------------------------------
def test_empty_index_compiles(tmp_path):
    files = codegen.generate([])
    assert "#define SR_MODELS_COUNT 0" in files["sr_models.h"]
    lib = compile_lib(tmp_path, files, "-O2", name="libempty.so")
    first = ctypes.c_void_p.in_dll(lib, "sr_models_all")
    assert first.value is None  # just the NULL terminator


def test_index_orders_by_action_type(nav_models):
    files = codegen.generate([m for m, _ in reversed(nav_models)])
    c = files["sr_models.c"]
    assert c.index("&sr_model_approach_ball") < c.index("&sr_model_dribble_ball")
    with pytest.raises(ValueError, match="two models"):
        codegen.generate([nav_models[0][0], nav_models[0][0]])


def test_train_split_is_two_thirds():
    tr, te = train.split(750)
    assert len(te) == 250 and len(tr) == 500
    assert sorted(np.concatenate([tr, te]).tolist()) == list(range(750))
    assert np.array_equal(train.split(750)[1], te)


def test_train_refuses_bad_rows():
    p, d = golden_rows()
    with pytest.raises(ValueError, match="durations"):
        train.train_action(p, -d, "dribbleBall")
    with pytest.raises(ValueError, match="n x 8"):
        train.train_action(p[:, :7], d, "dribbleBall")
    with pytest.raises(ValueError, match="row 5"):
        bad = p.copy()
        bad[5, 2] = np.inf
        train.train_action(bad, d, "dribbleBall")


def test_train_cli_writes_checks_and_removes_stale(tmp_path):
    p, d = golden_rows()
    np.savez(tmp_path / "dribble.npz", params=p, durations=d)
    out = tmp_path / "models"
    args = ["--data", f"dribbleBall={tmp_path / 'dribble.npz'}", "--out", str(out)]
    (out).mkdir()
    (out / "sr_model_go_to_pose.c").write_text("/* a model no longer trained */\n")
    assert train.main(args + ["--check"]) == 1
    assert train.main(args) == 0
    assert sorted(f.name for f in out.iterdir()) == [
        "sr_model_dribble_ball.c", "sr_model_dribble_ball.h", "sr_models.c", "sr_models.h"]
    assert train.main(args + ["--check"]) == 0
    text = (out / "sr_model_dribble_ball.c").read_text()
    (out / "sr_model_dribble_ball.c").write_text(text.replace("0x", "0X", 1))
    assert train.main(args + ["--check"]) == 1


# ---- models of a robot ---------------------------------------------------------------------
class _Registry(ctypes.Structure):       # sr_model_registry_t (test_limits checks its size)
    _fields_ = [("by_type", ctypes.c_void_p * 16), ("n_models", ctypes.c_int32),
                ("robot", ctypes.c_int32)]


def test_robot_models_are_named_and_listed_per_robot(tmp_path, nav_models):
    """A robot's model carries its id and its name; each robot's list holds its own models
    and those of no robot; a registry of two robots' models is refused (SR_E_ROBOT)."""
    import dataclasses
    from seamless import native
    from seamless.domain import soccer
    (approach, _), (dribble, _) = nav_models
    roller = [dataclasses.replace(m, robot="roller") for m in (approach, dribble)]
    guide = [dataclasses.replace(m, robot="guide") for m in (approach, dribble)]
    files = codegen.generate(roller, soccer.ROBOTS)
    assert f".robot = {soccer.ROBOTS['roller']}," in files["sr_model_roller_dribble_ball.c"]
    assert "#define SR_MODELS_ROLLER_COUNT 2" in files["sr_models.h"]
    assert "#define SR_MODELS_GUIDE_COUNT 0" in files["sr_models.h"]
    with pytest.raises(ValueError, match="unknown robot"):
        codegen.generate([dataclasses.replace(dribble, robot="tank")], soccer.ROBOTS)

    lib = compile_lib(tmp_path, codegen.generate(roller + guide, soccer.ROBOTS), "-O2",
                      name="librobots.so")
    lib.sr_model_registry_init.argtypes = [ctypes.POINTER(_Registry), ctypes.c_void_p,
                                           ctypes.c_int32]

    def init(models):
        table = (ctypes.c_void_p * len(models))(
            *(ctypes.addressof(ctypes.c_char.in_dll(lib, name)) for name in models))
        reg = _Registry()
        return native.status_name(lib.sr_model_registry_init(
            ctypes.byref(reg), ctypes.addressof(table), len(models))), reg.robot

    for robot, robot_id in soccer.ROBOTS.items():
        table = (ctypes.c_void_p * 3).in_dll(lib, f"sr_models_{robot}")
        assert table[0] and table[1] and table[2] is None      # its two models, then NULL
        assert init([f"sr_model_{robot}_approach_ball", f"sr_model_{robot}_dribble_ball"]) \
            == ("SR_OK", robot_id)
    assert init(["sr_model_roller_approach_ball", "sr_model_guide_dribble_ball"])[0] == \
        "SR_E_ROBOT"
