"""Binding tables -> plain C for the runtime's plan module (runtime/bindings/).

One table per domain, sr_bindings_<domain>.c, and an index, sr_bindings.{c,h}: the integer-id
tables runtime/src/plan/plan.c instantiates a plan from (docs/planning.md, "Binding
tables"), with the conventions of every generated file (emit.py): banner with the sha256 of
the source, exact hex floats, ABI lock, sorted order, identical bytes on every run.

A binding table is any object with the attributes of the toolchain's Bindings: name, id,
path, sha256, kinds, operators (id, name, action_type, controller, args, rules), links (id,
consumer, precondition, ranges, shared) and params (the parameter names, for comments).
"""
from . import emit
from .emit import c_double, c_string

GENERATOR_VERSION = 1
REGENERATE = "seamless bindings (make bindings)"
GENERATOR = emit.Generator("seamless_codegen.bindings", GENERATOR_VERSION, REGENERATE,
                           "SR_PLAN_ABI", "plan ABI")
PATTERNS = ("sr_bindings*",)

# The tables' layout (runtime/include/sr/plan.h; test_limits checks these against the C):
PLAN_ABI = 1
MAX_SYMBOLS, MAX_STEPS, MAX_ARGS, MAX_LINKS, MAX_RANGES, MAX_SHARED = 16, 8, 4, 32, 4, 4


def _domain_c(b):
    fn = f"sr_bindings_{b.name}.c"
    sym = f"sr_bindings_{b.name}"
    out = [GENERATOR.banner(fn, f"the binding table of the {b.name} domain (id {b.id}).",
                   [f"source: offline/domains/{b.path}, sha256 {b.sha256}"], PLAN_ABI),
           '#include "sr_bindings.h"', "", GENERATOR.abi_check(fn, PLAN_ABI)]
    out.append(f"static const char *const kinds[{len(b.kinds)}] = {{")
    out += [f"    {c_string(k)}, /* kind {i} */" for i, k in enumerate(b.kinds)]
    out.append("};\n")
    out.append(f"static const sr_plan_operator_t ops[{len(b.operators)}] = {{")
    for op in b.operators:
        kinds = [b.kinds.index(t) for _, t in op.args] + [0] * (MAX_ARGS - len(op.args))
        out.append(f"    {{ /* operator {op.id}: ({op.name} "
                   f"{' '.join(v for v, _ in op.args)}) -> {op.controller or 'no controller'} */")
        out.append(f"        .name = {c_string(op.name)}, .action_type = {op.action_type}, "
                   f".arity = {len(op.args)},")
        out.append(f"        .arg_kind = {{{', '.join(map(str, kinds))}}},")
        out.append(f"        .n_params = {len(op.rules)},")
        if op.rules:
            out.append("        .params = {")
            for p, r in zip(b.params, op.rules):
                out.append(f"            {{.source = {r.source}, .arg = {r.arg}, "
                           f".coord = {r.coord}, .value = {c_double(r.value)}, "
                           f".lo = {c_double(r.lo)}, .hi = {c_double(r.hi)}, "
                           f".at_end = {int(r.at_end)}, .end_value = "
                           f"{c_double(r.end_value)}}}, /* {p} */")
            out.append("        },")
        out.append("    },")
    out.append("};\n")
    n_links = max(1, len(b.links))   # C has no empty arrays
    out.append(f"static const sr_plan_link_rule_t links[{n_links}] = {{")
    for lk in b.links:
        rs = list(lk.ranges)
        pad = MAX_RANGES - len(rs)
        out.append(f"    {{ /* precondition {lk.id}: {b.operators[lk.consumer].name} "
                   f"{lk.precondition} */")
        out.append(f"        .precondition = {c_string(lk.precondition)}, "
                   f".consumer_op = {lk.consumer}, .n_ranges = {len(rs)},")
        out.append("        .range_param = {" + ", ".join(
            [str(r.param) for r in rs] + ["0"] * pad) + "},")
        out.append("        .range_arg = {" + ", ".join(
            [str(r.arg) for r in rs] + ["-1"] * pad) + "},")
        out.append("        .range_coord = {" + ", ".join(
            [str(r.coord) for r in rs] + ["0"] * pad) + "},")
        out.append("        .lo = {" + ", ".join(
            [c_double(r.lo) for r in rs] + ["0x0.0p+0"] * pad) + "},")
        out.append("        .hi = {" + ", ".join(
            [c_double(r.hi) for r in rs] + ["0x0.0p+0"] * pad) + "},")
        sp = MAX_SHARED - len(lk.shared)
        out.append(f"        .n_shared = {len(lk.shared)},")
        out.append("        .shared_producer = {" + ", ".join(
            [str(a) for a, _ in lk.shared] + ["0"] * sp) + "},")
        out.append("        .shared_consumer = {" + ", ".join(
            [str(c) for _, c in lk.shared] + ["0"] * sp) + "},")
        out.append("    },")
    if not b.links:
        out.append("    {0},")
    out.append("};\n")
    out.append(f"const sr_plan_domain_t {sym} = {{")
    out.append(f"    .abi = {PLAN_ABI}, .id = {b.id}, .name = {c_string(b.name)},")
    out.append(f"    .n_kinds = {len(b.kinds)}, .kind_names = kinds,")
    out.append(f"    .n_ops = {len(b.operators)}, .ops = ops,")
    out.append(f"    .n_links = {len(b.links)}, .links = links,")
    out.append("};")
    return fn, "\n".join(out) + "\n"


def c_files(all_bindings):
    """{filename: text} of runtime/bindings/: one table per domain and the index."""
    bs = sorted(all_bindings, key=lambda b: b.name)
    ids = [b.id for b in bs]
    if len(set(ids)) != len(ids):
        raise ValueError(f"two domains share an id: {sorted(ids)}")
    files = dict(_domain_c(b) for b in bs)
    srcs = [f"{b.name}: offline/domains/{b.path}, sha256 {b.sha256}" for b in bs]
    h = [GENERATOR.banner("sr_bindings.h", "every generated binding table (sr/plan.h).", srcs,
                          PLAN_ABI),
         "#ifndef SR_BINDINGS_H", "#define SR_BINDINGS_H", "", '#include "sr/plan.h"', "",
         GENERATOR.abi_check("sr_bindings.h", PLAN_ABI),
         f"#define SR_BINDINGS_COUNT {len(bs)}", ""]
    h += [f"extern const sr_plan_domain_t sr_bindings_{b.name};" for b in bs]
    h += ["", "/* In the order of their domain name, then a NULL: for sr_plan_registry_init. */",
          "extern const sr_plan_domain_t *const sr_bindings_all[SR_BINDINGS_COUNT + 1];",
          "", "#endif /* SR_BINDINGS_H */"]
    files["sr_bindings.h"] = "\n".join(h) + "\n"
    c = [GENERATOR.banner("sr_bindings.c", "the index of the binding tables, by domain name.",
                          srcs, PLAN_ABI),
         '#include "sr_bindings.h"', "", GENERATOR.abi_check("sr_bindings.c", PLAN_ABI),
         "const sr_plan_domain_t *const sr_bindings_all[SR_BINDINGS_COUNT + 1] = {"]
    c += [f"    &sr_bindings_{b.name}, /* id {b.id} */" for b in bs]
    c += ["    0,", "};"]
    files["sr_bindings.c"] = "\n".join(c) + "\n"
    return files


def write(files, out_dir):
    """Writes the files, removing generated tables of domains no longer in the set."""
    emit.write(files, out_dir, PATTERNS)


def differing(files, out_dir):
    """Names of the files missing in out_dir, not byte-identical there, or left over."""
    return emit.differing(files, out_dir, PATTERNS)
