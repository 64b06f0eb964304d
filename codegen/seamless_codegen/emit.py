"""What every generated C file shares: its banner, its ABI lock, exact literals, and one way
to write the files and to check committed files for drift.

The output is a pure function of the input: no timestamps, host names or absolute paths,
floats as C99 hex-float literals (float.hex(): exact, no decimal rounding), and a file whose
bytes would not change is not rewritten (make then sees it unchanged).
"""
import math
from dataclasses import dataclass
from pathlib import Path


def c_double(v):
    """The exact C literal of a finite double."""
    v = float(v)
    if not math.isfinite(v):
        raise ValueError(f"{v} has no C literal in a generated table")
    return v.hex()


def c_string(s):
    """A C string literal of s."""
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def comment(text):
    """A C block comment body: text can never close it early."""
    return text.replace("*/", "* /")


@dataclass(frozen=True)
class Generator:
    """One generator's identity, as its files state it."""
    name: str            # the module that emits, e.g. "seamless_codegen.models"
    version: int
    regenerate: str      # the command that regenerates its files
    abi_macro: str       # the runtime's macro the tables are laid out for, e.g. SR_MODEL_ABI
    abi_name: str        # ... in words, e.g. "model ABI"

    def banner(self, filename, title, lines, abi):
        """The leading comment: what the file is, DO NOT EDIT, how to regenerate, the
        generator and ABI, then `lines` (sources and their hashes)."""
        body = [f"{filename}: {title}", "",
                f"GENERATED FILE, DO NOT EDIT. Regenerate with `{self.regenerate}`.",
                f"generator: {self.name} {self.version}, {self.abi_name} {abi}", *lines]
        out = ["/* " + comment(body[0])]
        out += [" *" + (" " + comment(s) if s else "") for s in body[1:]]
        return "\n".join(out) + " */\n"

    def abi_check(self, filename, abi):
        """Stops the build when the runtime's layout is not the one the file was made for."""
        return (f"#if {self.abi_macro} != {abi}\n"
                f"#error \"{self.abi_name} mismatch: regenerate with {self.regenerate} "
                f"({filename} was generated for {self.abi_name} {abi})\"\n"
                "#endif\n")


def _generated_in(out, patterns):
    return sorted({p.name for pat in patterns for p in Path(out).glob(pat)})


def write(files, out_dir, patterns):
    """Writes {filename: text} into out_dir and removes the files matching `patterns` (the
    generator's own) that are no longer in the set; unchanged files are left alone."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name in _generated_in(out, patterns):
        if name not in files:
            (out / name).unlink()
    for name, text in files.items():
        path = out / name
        data = text.encode()
        if not path.exists() or path.read_bytes() != data:
            path.write_bytes(data)


def differing(files, out_dir, patterns):
    """Names of the files missing in out_dir, not byte-identical there, or left over."""
    out = Path(out_dir)
    stale = [n for n, t in files.items()
             if not (out / n).exists() or (out / n).read_bytes() != t.encode()]
    return sorted(stale + [n for n in _generated_in(out, patterns) if n not in files])
