"""The toolchain's layers (offline/.importlinter) are checked by a real tool, and the check
fails on an upward import."""
import shutil
import subprocess

from seamless.paths import ROOT

LINT = ROOT / ".venv" / "bin" / "lint-imports"


def _lint(offline_dir):
    return subprocess.run([str(LINT), "--no-cache", "--config", ".importlinter"],
                          cwd=offline_dir, capture_output=True, text=True, timeout=120,
                          env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(offline_dir)})


def _copy(tmp_path):
    dst = tmp_path / "offline"
    shutil.copytree(ROOT / "offline" / "seamless", dst / "seamless",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "offline" / ".importlinter", dst)
    return dst


def test_the_layers_are_kept(tmp_path):
    r = _lint(_copy(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 kept, 0 broken" in r.stdout


def test_an_upward_import_breaks_the_layers(tmp_path):
    offline = _copy(tmp_path)
    soccer = offline / "seamless" / "domain" / "soccer.py"
    soccer.write_text(soccer.read_text() + "\nfrom seamless.study import demo  # noqa\n")
    r = _lint(offline)
    assert r.returncode != 0
    assert "BROKEN" in r.stdout
    assert "seamless.domain.soccer -> seamless.study.demo" in r.stdout, r.stdout


def test_the_code_generators_import_nothing_of_the_toolchain(tmp_path):
    offline = _copy(tmp_path)
    gen = tmp_path / "codegen" / "seamless_codegen"
    shutil.copytree(ROOT / "codegen" / "seamless_codegen", gen,
                    ignore=shutil.ignore_patterns("__pycache__"))
    (gen / "emit.py").write_text((gen / "emit.py").read_text() + "\nimport seamless.paths  # noqa\n")
    r = subprocess.run([str(LINT), "--no-cache", "--config", ".importlinter"], cwd=offline,
                       capture_output=True, text=True, timeout=120,
                       env={"PATH": "/usr/bin:/bin",
                            "PYTHONPATH": f"{offline}:{tmp_path / 'codegen'}"})
    assert r.returncode != 0
    assert "seamless_codegen.emit -> seamless.paths" in r.stdout, r.stdout
