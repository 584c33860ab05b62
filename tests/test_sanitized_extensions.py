"""The two compiled extensions (snmotion._native and snmotion._estimate)
built with AddressSanitizer and UndefinedBehaviorSanitizer, and driven
through the public API and directly with malformed buffers: any invalid
memory access, leak-free misuse of a buffer or undefined behaviour aborts
the run.  The generated solvers themselves are sanitized by
tests/test_codegen.py; this covers the CPython glue and the RANSAC loop."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CC = os.environ.get("CC", "cc")

SCRIPT = textwrap.dedent('''
    import numpy as np, snmotion
    from snmotion import _native, _estimate, homography
    from snmotion.verify import instances, robust_scenes
    from snmotion.verify.linalg import to_floats
    assert "sanitized" in _native.__file__ and "sanitized" in _estimate.__file__
    kinds = ("generic", "pure_rotation", "case_I", "case_III", "inconsistent_signs", "not_in_general_position")
    for n in (3, 4, 5, 6):
        data = [instances.make(n, k, s) for s in range(3) for k in kinds]
        X = np.array([to_floats(d.x) for d in data]); Y = np.array([to_floats(d.y) for d in data])
        for x, y in zip(X, Y):
            r = snmotion.solve(x, y)
            r.solutions, r.L, r.sigma
            if r.family:
                try:
                    r.member(r.solutions[0].p if r.case.name == "PURE_ROTATION" else -r.solutions[0].p)
                except snmotion.InputError:
                    pass
            if r.L is not None:
                d = snmotion.decompose(r.L, x, y); d.solutions
                snmotion.decompose(r.L, x[:, :1])
        b = snmotion.solve(X, Y, threads=2); b[0].solutions
    # the C module called directly with bad arguments: errors, never a bad access
    x, y = X[0], Y[0]
    buf = bytearray(4096)
    for call in (lambda: _native.solve(3, x[:, :2].copy(), y, buf), lambda: _native.solve(3, x, y, bytearray(8)),
                 lambda: _native.solve(9, x, y, buf), lambda: _native.solve(3, x.astype(np.float32), y, buf),
                 lambda: _native.solve(3, x, None, buf), lambda: _native.solve_batch(6, 2, X[:1], Y[:1], buf),
                 lambda: _native.decompose(6, np.eye(6), x, y, 999, buf),
                 lambda: _native.family_member(6, bytearray(8), x, y, x[:, 0].copy(), buf),
                 lambda: _native.solve(6, x, y)):
        try:
            call()
        except (ValueError, TypeError, BufferError):
            pass
        else:
            raise AssertionError("a malformed call was accepted")
    xe = np.ascontiguousarray(np.random.default_rng(0).normal(size=(3, 10)))
    for call in (lambda: _estimate.estimate(3, xe, xe, None, 1e-6, 0.9, 10, 0, 0, True, bytearray(9), np.empty(200)),
                 lambda: _estimate.estimate(3, xe, xe, None, 1e-6, 0.9, 10, 0, 0, True, bytearray(10), np.empty(50)),
                 lambda: _estimate.estimate(3, xe, xe[:, :5].copy(), None, 1e-6, 0.9, 10, 0, 0, True, bytearray(10),
                                            np.empty(200)),
                 lambda: _estimate.estimate(4, xe, xe, np.ones(6), 1e-6, 0.9, 10, 0, 0, True, bytearray(10),
                                            np.empty(200)),
                 lambda: _estimate.estimate(3, xe, xe, None, -1.0, 0.9, 10, 0, 0, True, bytearray(10), np.empty(200))):
        try:
            call()
        except (ValueError, TypeError, BufferError):
            pass
        else:
            raise AssertionError("a malformed call was accepted")
    for kind in ("front", "opposite"):
        sc = robust_scenes.make(kind, 0, n_matches=60, outlier_ratio=0.5, noise=1.0)
        est = homography.estimate(sc.points1, sc.points2, sc.K1, sc.K2, threshold=3.0, seed=1)
        assert est and est.poses
    sc = robust_scenes.make("front", 1, n_matches=8, outlier_ratio=0.0, noise=0.0)
    homography.estimate(sc.points1, sc.points2, sc.K1, threshold=1.0)
    rng = np.random.default_rng(1)                  # pure noise: the chance test's path
    homography.estimate(rng.uniform(0, 2000, (30, 2)), rng.uniform(0, 2000, (30, 2)), sc.K1, threshold=2.0)
    for n in (4, 5):                                # directions: the loop and the map back to Python
        x = rng.normal(size=(n, 12)); snmotion.estimate(x, x + 1e-3 * rng.normal(size=x.shape), threshold=1e-2)
    print("ok")
''')


def _runtime(name):
    p = subprocess.run([CC, f"-print-file-name={name}"], capture_output=True, text=True).stdout.strip()
    return p if os.path.isabs(p) and os.path.exists(p) else None


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
def test_extensions_under_address_and_undefined_sanitizers(tmp_path):
    asan, ubsan = _runtime("libasan.so"), _runtime("libubsan.so")
    if not (asan and ubsan):
        pytest.skip("the compiler has no sanitizer runtimes")
    tree = tmp_path / "sanitized"
    for part in ("snmotion", "generated"):
        shutil.copytree(ROOT / part, tree / part, ignore=shutil.ignore_patterns("*.so", "__pycache__"))
    # at -O0: the sanitizers check as much, and the large generated solvers compile in a third of the time
    setup = (ROOT / "setup.py").read_text()
    assert '"-O2"' in setup
    (tree / "setup.py").write_text(setup.replace('"-O2"', '"-O0"'))
    # without the 4- and 8-lane copies of the batches (their statements are the two lanes', tested
    # bitwise against each other in tests/test_api.py): the build stays within CI's time
    flags = "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -DSNM_NO_WIDE_LANES"
    env = dict(os.environ, CFLAGS=flags, LDFLAGS="-fsanitize=address,undefined")
    r = subprocess.run([sys.executable, "setup.py", "-q", "build_ext", "--inplace"], cwd=tree, env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    env = dict(os.environ, PYTHONPATH=str(tree), LD_PRELOAD=f"{asan}:{ubsan}", ASAN_OPTIONS="detect_leaks=0")
    (tmp_path / "drive.py").write_text(SCRIPT)
    r = subprocess.run([sys.executable, str(tmp_path / "drive.py")], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok"), (r.stdout[-2000:], r.stderr[-4000:])
