"""Trained action models -> plain C tables for the runtime.

Each model becomes runtime/models/sr_model_<action>.{c,h} (sr_model_<robot>_<action> for a
model of one soccer robot): `static const` node, coefficient and domain tables sized by
generated macros, read by the one evaluator in runtime/src/model/model.c. An index,
sr_models.{c,h}, lists them for sr_model_registry_init: all of them, and one list per
soccer robot (its models and those of no robot), so a program links one robot's alone.
The output is a pure function of the models (emit.py): exact hex-float literals with the shortest round-trip decimal beside them in a comment for the
reader; models in the order of their action type; the banner names the generator version,
the sha256 of the training rows and of the options, and how to regenerate; every file checks
SR_MODEL_ABI, so tables generated for another layout stop the build.

A model is any object with the attributes of the toolchain's ActionModel: action (name,
type, c_name, transform with name, kind and features), tree (the fitted model tree), n,
n_test, test_mae, source, data_sha256, options_sha256, options_json, and robot (a soccer
robot's name, or None).
"""
from . import emit
from .emit import c_double

GENERATOR_VERSION = 1
MODEL_ABI = 2  # = SR_MODEL_ABI in runtime/include/sr/model.h (a test checks it)
REGENERATE = "make models"
GENERATOR = emit.Generator("seamless_codegen.models", GENERATOR_VERSION, REGENERATE,
                           "SR_MODEL_ABI", "model ABI")
INDEX = "sr_models"
PATTERNS = ("sr_model_*.[ch]", INDEX + ".[ch]")


def _robot(m):
    """The soccer robot a model was learned on, or None (a model object may lack it)."""
    return getattr(m, "robot", None)


def _model_banner(m, filename, abi):
    t = m.tree
    robot = _robot(m)
    of = f" on the {robot} robot" if robot else ""
    return GENERATOR.banner(filename, f"the action model of {m.action.name} (action type "
                             f"{m.action.type}){of}, a model tree.", [
        f"data: {m.source}",
        f"  {m.n} rows, sha256 {m.data_sha256}",
        f"options: sha256 {m.options_sha256}",
        f"  {m.options_json}",
        f"test MAE {m.test_mae:.4f} s on {m.n_test} held-out rows (fit on the other "
        f"{m.n - m.n_test}); these tables are fit on all {m.n}.",
        f"tree: {t.n_leaves_} leaves, {len(t.tree_feature_)} nodes; features "
        f"({m.action.transform.name}): {', '.join(m.action.transform.features)}",
    ], abi)


def symbol(m):
    """The C name of a model's table (and the stem of its files): its robot's, if any."""
    robot = _robot(m)
    return f"sr_model_{robot}_{m.action.c_name}" if robot else f"sr_model_{m.action.c_name}"


def model_files(m, robots=None, abi=MODEL_ABI):
    """{filename: text} of one ActionModel. robots: {name: sr_robot_id} of the soccer robots
    (needed for a model of one). abi is for the test of the ABI lock only."""
    t = m.tree
    base = symbol(m)
    robot = _robot(m)
    if robot and robot not in (robots or {}):
        raise ValueError(f"{m.action.name}: unknown robot {robot!r} (robots: "
                         f"{sorted(robots or {})})")
    robot_id = robots[robot] if robot else 0
    macro = base.upper()
    names = m.action.transform.features
    nf = len(names)
    if t.n_features_in_ != nf:
        raise ValueError(f"{m.action.name}: tree has {t.n_features_in_} features, "
                         f"{m.action.transform.name} makes {nf}")
    n_nodes, n_leaves = len(t.tree_feature_), t.n_leaves_

    h = [_model_banner(m, base + ".h", abi),
         f"#ifndef {macro}_H", f"#define {macro}_H", "", '#include "sr/model.h"', "",
         GENERATOR.abi_check(base + ".h", abi),
         "#ifdef __cplusplus", 'extern "C" {', "#endif", "",
         f"#define {macro}_ACTION_TYPE {m.action.type}",
         f"#define {macro}_N_FEATURES {nf}",
         f"#define {macro}_N_NODES {n_nodes}",
         f"#define {macro}_N_LEAVES {n_leaves}", "",
         f"extern const sr_model_t {base};", "",
         "#ifdef __cplusplus", "}", "#endif", f"#endif /* {macro}_H */", ""]

    c = [_model_banner(m, base + ".c", abi), f'#include "{base}.h"', "",
         GENERATOR.abi_check(base + ".c", abi),
         "/* { feature, left, right, leaf, threshold }: left when x[feature] <= threshold */",
         f"static const sr_model_node_t nodes[{macro}_N_NODES] = {{"]
    for i in range(n_nodes):
        f = int(t.tree_feature_[i])
        n_rows = int(t.tree_n_[i])
        if f < 0:
            c.append(f"    {{ -1, -1, -1, {int(t.tree_leaf_[i])}, 0x0p+0 }}, "
                     f"/* {i}: leaf {int(t.tree_leaf_[i])}, {n_rows} rows */")
        else:
            thr = float(t.tree_threshold_[i])
            c.append(f"    {{ {f}, {int(t.tree_left_[i])}, {int(t.tree_right_[i])}, -1, "
                     f"{c_double(thr)} }}, /* {i}: {names[f]} <= {thr!r}, {n_rows} rows */")
    c += ["};", "",
          "/* Leaf models, M5 smoothing folded in: y = c0 + c1 x0 + c2 x1 + ... */",
          f"static const double coef[{macro}_N_LEAVES][{macro}_N_FEATURES + 1] = {{"]
    for j, row in enumerate(t.leaf_coef_):
        c.append("    { " + ", ".join(c_double(v) for v in row) + f" }}, /* leaf {j} */")
    c += ["};", "", "/* The training domain: inputs outside it are clamped (and flagged). */"]
    for arr, vals in (("x_min", t.domain_min_), ("x_max", t.domain_max_)):
        c.append(f"static const double {arr}[{macro}_N_FEATURES] = {{")
        for name, v in zip(names, vals):
            c.append(f"    {c_double(v)}, /* {name} = {float(v)!r} */")
        c.append("};")
    c += ["", f"const sr_model_t {base} = {{",
          f"    .abi = {abi},",
          f"    .action_type = {macro}_ACTION_TYPE,",
          f"    .robot = {robot_id},{f' /* {robot} */' if robot else ''}",
          f'    .action_name = "{m.action.name}",',
          f"    .transform = {m.action.transform.kind}, /* {m.action.transform.name} */",
          f"    .n_features = {macro}_N_FEATURES,",
          f"    .n_nodes = {macro}_N_NODES,",
          f"    .n_leaves = {macro}_N_LEAVES,",
          "    .nodes = nodes,",
          "    .coef = &coef[0][0],",
          "    .x_min = x_min,",
          "    .x_max = x_max,",
          "};", ""]
    return {base + ".h": "\n".join(h), base + ".c": "\n".join(c)}


def index_files(models, robots=None, abi=MODEL_ABI):
    """{filename: text} of the lists of models, for sr_model_registry_init: every model
    (sr_models_all), and per robot of robots ({name: id}) its own and those of no robot
    (sr_models_<robot>)."""
    models = sorted(models, key=lambda m: (m.action.type, _robot(m) or ""))
    keys = [(m.action.type, _robot(m)) for m in models]
    if len(set(keys)) != len(keys):
        raise ValueError(f"two models for one action type: {keys}")
    bases = [symbol(m) for m in models]
    lists = {"all": (bases, "SR_MODELS_COUNT",
                     "Every model, in the order of their action type, then a NULL.")}
    for robot in robots or {}:
        own = [symbol(m) for m in models if _robot(m) in (None, robot)]
        lists[robot] = (own, f"SR_MODELS_{robot.upper()}_COUNT",
                        f"The {robot} robot's models and those of no robot, then a NULL.")
    listing = [f"{m.action.name} (type {m.action.type})"
               f"{' on ' + _robot(m) if _robot(m) else ''}: data sha256 "
               f"{m.data_sha256}" for m in models] or \
        ["no models: no action has been trained yet"]
    h = [GENERATOR.banner(INDEX + ".h", "every generated action model, for sr_model_registry_init.",
                 listing, abi),
         "#ifndef SR_MODELS_H", "#define SR_MODELS_H", "", '#include "sr/model.h"', "",
         GENERATOR.abi_check(INDEX + ".h", abi),
         "#ifdef __cplusplus", 'extern "C" {', "#endif", "",
         *[f"#define {count} {len(b)}" for b, count, _ in lists.values()], "",
         *[line for name, (_, count, what) in lists.items() for line in
           (f"/* {what} */", f"extern const sr_model_t *const sr_models_{name}[{count} + 1];")],
         "",
         "#ifdef __cplusplus", "}", "#endif", "#endif /* SR_MODELS_H */", ""]
    c = [GENERATOR.banner(INDEX + ".c", "every generated action model, for sr_model_registry_init.",
                 listing, abi),
         f'#include "{INDEX}.h"', *[f'#include "{b}.h"' for b in bases], "",
         GENERATOR.abi_check(INDEX + ".c", abi),
         *[line for name, (b, count, _) in lists.items() for line in
           (f"const sr_model_t *const sr_models_{name}[{count} + 1] = {{",
            *[f"    &{x}," for x in b], "    0,", "};", "")]]
    return {INDEX + ".h": "\n".join(h), INDEX + ".c": "\n".join(c)}


def generate(models, robots=None, abi=MODEL_ABI):
    """Every file for a set of models, {filename: text}, in sorted order. robots: {name:
    sr_robot_id} of the soccer robots, a list each (None: sr_models_all alone)."""
    files = index_files(models, robots, abi)
    for m in models:
        files.update(model_files(m, robots, abi))
    return dict(sorted(files.items()))


def write(files, out_dir):
    """Writes the files, removing generated files of models no longer in the set."""
    emit.write(files, out_dir, PATTERNS)


def differing(files, out_dir):
    """Names of the files missing in out_dir, not byte-identical there, or left over."""
    return emit.differing(files, out_dir, PATTERNS)
