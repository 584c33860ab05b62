"""The package as a user gets it: the sdist and, built from it, the wheel;
the wheel installed into a fresh virtual environment (numpy and mpmath, no
SymPy); every public function run from a directory outside the repository
with a PATH that holds no C compiler, its answers checked against the
reference solver of the same installation; nothing written into
site-packages."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

SCRIPT = textwrap.dedent(r'''
    import json, shutil, subprocess, sys
    import numpy as np
    import snmotion
    from snmotion import homography, Status, Case, InputError
    from snmotion.verify import instances, scenes
    from snmotion.verify.linalg import to_floats

    assert shutil.which("cc") is None and shutil.which("gcc") is None, "a compiler is on PATH"
    assert "site-packages" in snmotion.__file__, snmotion.__file__
    out = {"version": snmotion.__version__}
    # solve, every float backend, against the reference on the exact data
    for n in (3, 4, 5, 6):
        inst = instances.make(n, "generic", 1)
        x, y = np.array(to_floats(inst.x)), np.array(to_floats(inst.y))
        from snmotion.api import _ref_result
        from snmotion.verify.reference import solve as ref_solve
        ref = _ref_result(ref_solve(inst.x, inst.y))
        for backend in ("c", "numpy"):
            r = snmotion.solve(x, y, backend=backend)
            assert r.status == ref.status == Status.SOLVED and len(r.solutions) == len(ref.solutions)
            for s in r.solutions:
                e = min(np.abs(np.concatenate([s.U.ravel() - q.U.ravel(), s.t - q.t, s.p - q.p])).max()
                        for q in ref.solutions)
                assert e < 1e-9, (n, backend, e)
        X, Y = np.repeat(x[None], 5, 0), np.repeat(y[None], 5, 0)
        b = snmotion.solve(X, Y)
        assert (b.status == 0).all() and (b.nsol == len(ref.solutions)).all()
        d = snmotion.decompose(ref.L, x, y)
        assert d.status == Status.SOLVED
    # a family and its members
    inst = instances.make(3, "pure_rotation", 0)
    r = snmotion.solve(np.array(to_floats(inst.x)), np.array(to_floats(inst.y)))
    assert r.family and r.case == Case.PURE_ROTATION and r.member(r.solutions[0].p * 2).p is not None
    # homography with intrinsics, the second camera beyond the plane
    K = np.array([[700., 0, 320], [0, 700, 240], [0, 0, 1]])
    for kind in ("front", "opposite"):
        sc = scenes.make(kind, 0)
        H = K @ sc.H @ np.linalg.inv(K)
        pix = lambda rays: ((K @ rays)[:2] / (K @ rays)[2]).T
        poses = homography.decompose(H, K, K, pix(sc.x), pix(sc.y))
        assert sum(scenes.truth_error(sc, q.U, q.t, q.p) < 1e-6 for q in poses) == 1, kind
        assert len(homography.from_points(pix(sc.x), pix(sc.y), K)) >= 1
        q = poses[0]
        R, tn, nn = homography.from_paper(q.U, q.t, q.p)
        assert all(np.allclose(a, b) for a, b in zip(homography.to_paper(R, tn, nn), (q.U, q.t, q.p)))
    try:
        snmotion.solve(np.full((3, 4), np.nan), np.ones((3, 4)))
    except InputError as e:
        assert "x has a non-finite entry" in str(e)
    else:
        raise AssertionError("NaN accepted")
    # the CLI: solve with every backend, check
    prob = json.dumps([{"x": to_floats(instances.make(3, "generic", 2).x),
                        "y": to_floats(instances.make(3, "generic", 2).y)}])
    for backend in ("c", "numpy", "reference"):
        p = subprocess.run(["snmotion", "solve", "--backend", backend, "-"], input=prob, capture_output=True,
                           text=True)
        assert p.returncode == 0, p.stderr
        assert json.loads(p.stdout)["case"] == "VI"
    p = subprocess.run(["snmotion", "instances", "--n", "4", "--kind", "case_III"], capture_output=True, text=True)
    assert p.returncode == 0 and json.loads(p.stdout)[0]["expected"]["case"] == "III", p.stderr
    mp_ = json.dumps([{"L": [[1.0, 0.1, 0.0], [0.0, 1.0, 0.2], [0.1, 0.0, 1.0]], "x": [[0.1, 0.2], [0.0, 0.1], [1.0, 1.0]]}])
    for backend in ("c", "reference"):
        p = subprocess.run(["snmotion", "decompose", "--backend", backend, "-"], input=mp_, capture_output=True,
                           text=True)
        assert p.returncode == 0 and json.loads(p.stdout)["n"] == 3, p.stderr
    p = subprocess.run(["snmotion", "check", "--n", "3", "6", "--trials", "3", "--no-progress"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    p = subprocess.run(["snmotion", "report"], capture_output=True, text=True)
    assert p.returncode == 2 and "snmotion[derive]" in p.stderr, p.stderr
    print(json.dumps(out))
''')


def _run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r.stdout


def _tree(d: Path) -> set:
    return {str(p.relative_to(d)) for p in d.rglob("*") if "__pycache__" not in p.parts}



def test_wheel_from_sdist_installs_and_runs_without_a_compiler(tmp_path):
    # `python -m build` builds the sdist, then the wheel from the unpacked sdist: the sdist compiles
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "build", "--outdir", str(dist), str(ROOT)])
    sdist = next(dist.glob("snmotion-*.tar.gz"))
    wheel = next(dist.glob("snmotion-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    assert {n.split("/")[0] for n in names} == {"snmotion", wheel.name.split("-")[0] + "-"
                                                + wheel.name.split("-")[1] + ".dist-info"}
    for must in ("snmotion/py.typed", "snmotion/generated/c/snm_n3.c", "snmotion/generated/c/snm_n6.h",
                 "snmotion/generated/c/CMakeLists.txt", "snmotion/generated/python/snm_n3.py",
                 "snmotion/generated/vectors/snm_n3.json"):
        assert must in names, must
    assert any(n.startswith("snmotion/_native") and n.endswith(".so") for n in names)
    assert any(n.endswith("licenses/LICENSE") or n.endswith("/LICENSE") for n in names)
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", str(venv)])
    py = venv / "bin" / "python"
    _run([str(py), "-m", "pip", "install", "--quiet", str(wheel)])
    site = Path(_run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).strip())
    assert not (site / "sympy").exists(), "a solver-only install must not need SymPy"
    before = _tree(site / "snmotion")
    work = tmp_path / "elsewhere"
    work.mkdir()
    (work / "script.py").write_text(SCRIPT)
    env = {"PATH": str(venv / "bin"), "HOME": str(tmp_path), "LANG": "C.UTF-8"}
    out = _run([str(py), "script.py"], cwd=work, env=env)
    assert '"version"' in out
    assert _tree(site / "snmotion") == before, "files were written into site-packages"
