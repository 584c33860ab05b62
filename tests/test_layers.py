"""The layers of docs/architecture.md: the import-linter contracts of
pyproject.toml ([tool.importlinter]) hold, and printing the solvers does not
load the derivation's registry, its instances or the reference.

lint-imports reads the package from the file system.  The source tree is not
laid out as the package: derive/, verify/, codegen/ and generated/ are
subpackages of snmotion only through [tool.setuptools.package-dir].  So the
test builds the installed layout out of symbolic links and runs lint-imports
(the dev extra's, from this interpreter's bin) on it."""
from __future__ import annotations

import ast
import json
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def installed_layout(dest: Path) -> Path:
    """dest/snmotion as pip installs it, every entry a symbolic link into
    the source tree; returns dest."""
    mapping = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-dir"]
    pkg = dest / "snmotion"
    pkg.mkdir(parents=True)
    for entry in (ROOT / "snmotion").iterdir():
        if entry.name != "__pycache__":
            (pkg / entry.name).symlink_to(entry)
    for name, folder in mapping.items():
        parent, _, sub = name.rpartition(".")
        assert parent == "snmotion", f"{name}: only subpackages of snmotion are mapped"
        (pkg / sub).symlink_to(ROOT / folder, target_is_directory=True)
    return dest


def lint_imports(cwd: Path, config: Path) -> subprocess.CompletedProcess:
    exe = shutil.which("lint-imports", path=str(Path(sys.executable).parent))
    assert exe, "lint-imports is not installed beside this Python: make setup (the dev extra has import-linter)"
    env = {**os.environ, "PYTHONPATH": str(cwd)}
    return subprocess.run([exe, "--no-cache", "--no-logo", str(config)], cwd=cwd, env=env, capture_output=True,
                          text=True)


def test_import_contracts_are_kept(tmp_path):
    r = lint_imports(installed_layout(tmp_path), ROOT / "pyproject.toml")
    assert r.returncode == 0, f"an import contract is broken:\n{r.stdout}\n{r.stderr}"
    assert "0 broken" in r.stdout and "KEPT" in r.stdout, r.stdout


def test_lint_imports_sees_every_subpackage_and_fails_on_a_backwards_import(tmp_path):
    """The run above is not vacuous: with one backwards import added (the
    reference importing the public API) the layers contract breaks, and the
    report names the import."""
    layout = installed_layout(tmp_path / "layout")
    verify = layout / "snmotion" / "verify"
    verify.unlink()                    # a copy of verify/ with one module that imports upwards
    shutil.copytree(ROOT / "verify", verify, ignore=shutil.ignore_patterns("__pycache__"))
    with open(verify / "reference.py", "a", encoding="utf-8") as fh:
        fh.write("\n\ndef _backwards():\n    from ..api import solve\n    return solve\n")
    r = lint_imports(layout, ROOT / "pyproject.toml")
    assert r.returncode != 0, r.stdout
    assert "snmotion.verify.reference -> snmotion.api" in r.stdout, r.stdout


CODEGEN_PROBE = """
import json, sys, snmotion.cli
rc = snmotion.cli.main(["codegen", "--out", sys.argv[1], "--n", "3"])
print(json.dumps({"rc": rc, "modules": sorted(m for m in sys.modules if m.startswith("snmotion"))}))
"""


def test_codegen_does_not_load_the_registry_or_the_reference(tmp_path):
    """`snmotion codegen` (here for n = 3, into a temporary folder) imports
    derive.closed_form and no other module of snmotion.derive, and nothing
    of snmotion.verify (the instances, the mpmath reference)."""
    r = subprocess.run([sys.executable, "-c", CODEGEN_PROBE, str(tmp_path)], capture_output=True, text=True,
                       cwd=ROOT)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["rc"] == 0
    mods = set(out["modules"])
    assert "snmotion.codegen.files" in mods and "snmotion.derive.closed_form" in mods
    derive = {m for m in mods if m.startswith("snmotion.derive.")}
    assert derive == {"snmotion.derive.closed_form"}, sorted(derive)
    assert not {m for m in mods if m == "snmotion.verify" or m.startswith("snmotion.verify.")}, sorted(mods)
    assert (tmp_path / "c" / "snm_n3.c").exists() and (tmp_path / "python" / "snm_n3.py").exists()


def test_derive_package_import_is_light_and_the_registry_complete():
    """import snmotion.derive loads no section; REGISTRY, run_check and the
    section modules are attributes that load on first use, and the first
    read of the registry gives every entry in the order of the sections."""
    probe = """
import json, sys
import snmotion.derive as derive
before = sorted(m for m in sys.modules if m.startswith("snmotion.derive."))
from snmotion.derive import translation
from snmotion.derive import REGISTRY, run_check
ids = list(REGISTRY)
print(json.dumps({"before": before, "ids": ids, "sections": [(getattr(REGISTRY[i], "prop", None) or REGISTRY[i].check).__module__
                                                for i in ids],
                  "same": derive.translation is translation and REGISTRY is derive.registry.REGISTRY}))
"""
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["before"] == [] and out["same"]
    from snmotion.derive.registry import SECTIONS
    order = [m.rsplit(".", 1)[1] for m in out["sections"]]
    assert [s for s in SECTIONS if s in order] == list(SECTIONS)
    ranks = [SECTIONS.index(s) if s in SECTIONS else -1 for s in order]
    assert ranks == sorted(ranks), "the entries are not in the order of the sections"
    assert len(out["ids"]) > 80


def test_the_generated_numpy_modules_import_only_numpy():
    """generated/ is output: its numpy modules, loaded from their files by
    verify.pybackend, import nothing of snmotion (and nothing but numpy)."""
    for path in sorted((ROOT / "generated" / "python").glob("snm_n*.py")):
        names = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom):
                names.add("." if node.level else node.module.split(".")[0])
        assert names == {"numpy"}, (path.name, names)


def test_the_closed_form_is_what_the_sections_register():
    """One definition: the sections' names are the objects of
    derive.closed_form, which the generator prints."""
    from snmotion.derive import classification as C, closed_form as F, projective as P, reformulation as R
    from snmotion.derive import translation as T
    for mod, names in ((P, ("n", "L", "p", "lam")), (R, ("n", "L", "p", "lam", "u", "eps", "I")),
                       (T, ("delta", "delta1", "delta2", "eps", "n", "KAPPA1", "KAPPA2", "G1", "G2", "k1", "k2")),
                       (C, ("W1_SQ", "W2_SQ", "LAMBDA_OF_DELTA", "U_FORMULA", "p"))):
        for name in names:
            assert getattr(mod, name) is getattr(F, name), f"{mod.__name__}.{name}"
    from snmotion.derive.registry import REGISTRY
    assert REGISTRY["eq_36"].statement.rhs is F.U_FORMULA          # (36) states the U the generator prints


if __name__ == "__main__":           # pragma: no cover - by hand: python tests/test_layers.py
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        res = lint_imports(installed_layout(Path(d)), ROOT / "pyproject.toml")
        print(res.stdout, res.stderr, sep="")
        raise SystemExit(res.returncode)
