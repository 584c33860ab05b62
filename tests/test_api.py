"""The public API: snmotion.solve / decompose on every backend, the batch,
families, bad input, and snmotion.homography against the reference and
against OpenCV's decomposeHomographyMat.

Answers are compared with the 60-digit reference solver run on the same
float64 data (verify/reference.py, an independent implementation)."""
from __future__ import annotations

import numpy as np
import pytest

import snmotion
from snmotion import Case, InputError, Status, homography
from snmotion.verify import instances, scenes
from snmotion.verify.linalg import to_floats

KINDS = ("generic", "eps_minus", "small_translation", "pure_rotation", "case_I", "case_II", "case_III",
         "inconsistent_signs", "not_in_general_position")


def _data(n, kind, seed=0):
    inst = instances.make(n, kind, seed)
    return np.array(to_floats(inst.x)), np.array(to_floats(inst.y))


def _exact(n, kind, seed=0):
    """The reference's answer on the instance's exact (80-digit) data: for n >= 4
    rounding to float64 breaks the multiplicity (19) at the reference's 60 digits."""
    from snmotion.api import _ref_result
    from snmotion.verify.reference import solve as ref_solve
    inst = instances.make(n, kind, seed)
    return _ref_result(ref_solve(inst.x, inst.y))


def _key(s):
    return np.concatenate([s.U.ravel(), s.t, s.p])


def _match(sols, ref, tol):
    """Every solution of sols within tol (max norm of U, t, p) of one of ref, one to one."""
    assert len(sols) == len(ref)
    left = [_key(s) for s in ref]
    for s in sols:
        d = [np.abs(_key(s) - r).max() / max(1.0, np.abs(r).max()) for r in left]
        j = int(np.argmin(d))
        assert d[j] <= tol, f"no reference solution within {tol}: nearest {d[j]:.3g}"
        left.pop(j)


@pytest.mark.parametrize("backend", ["c", "numpy"])
@pytest.mark.parametrize("n", [3, 4, 5, 6])
@pytest.mark.parametrize("kind", KINDS)
def test_solve_agrees_with_the_reference_on_every_kind(kind, n, backend):
    if kind == "inconsistent_signs" and n > 3:
        pytest.skip("one n suffices for a status")
    x, y = _data(n, kind)
    ref = _exact(n, kind)
    r = snmotion.solve(x, y, backend=backend)
    assert isinstance(r, snmotion.Result) and r.backend == backend
    assert (r.status, r.case, r.family) == (ref.status, ref.case, ref.family), (r, ref)
    if r.family:
        assert len(r.solutions) == 1             # one member; others by member()
    else:
        # |t| = 1e-8 of the plane's distance: t's direction is that ill-conditioned
        _match(r.solutions, ref.solutions, 1e-5 if kind == "small_translation" else 1e-7)
    for s in r.solutions:
        assert (s.alpha > 0).all() and (s.beta > 0).all() and s.alpha.shape == (n + 1,)
        assert np.isfinite(s.U).all() and s.residual < 1e-6


@pytest.mark.parametrize("backend", ["c", "numpy", "reference"])
def test_family_members_are_drawn_and_bad_parameters_named(backend):
    x, y = _data(3, "pure_rotation")
    # the reference is exact: on the rounded data L^T L = I no longer holds, so it gets the exact data
    r = snmotion.solve(x, y, backend=backend) if backend != "reference" else _exact(3, "pure_rotation")
    assert r.family and r.case == Case.PURE_ROTATION
    assert r.L.shape == (3, 3) and r.sigma.shape == (3,)      # reading the map first leaves member() intact
    p = r.solutions[0].p * 1.5                   # another plane in front of every point
    s = r.member(p)
    assert np.allclose(s.p, p) and np.allclose(s.alpha * (p @ x), 1.0)
    with pytest.raises(InputError, match="gives no member"):
        r.member(-p)
    with pytest.raises(InputError, match="param must have 3 entries"):
        r.member([1.0, 2.0])
    g = snmotion.solve(*_data(3, "generic"), backend=backend)
    assert g.status == Status.SOLVED
    with pytest.raises(InputError, match="not a family"):
        g.member(p)


def test_batch_is_one_call_with_the_single_answers():
    xs, ys = [], []
    for k, kind in enumerate(KINDS * 3):
        x, y = _data(3, kind, seed=k)
        xs.append(x)
        ys.append(y)
    X, Y = np.array(xs), np.array(ys)
    for backend in ("c", "numpy"):
        b = snmotion.solve(X, Y, backend=backend)
        assert isinstance(b, snmotion.BatchResult) and len(b) == len(X)
        assert b.U.shape == (len(X), 2, 3, 3) and b.alpha.shape == (len(X), 2, 4)
        for k in range(len(X)):
            one = snmotion.solve(X[k], Y[k], backend=backend)
            assert (b.status[k], b.case[k], b.nsol[k]) == (one.status, one.case, len(one.solutions))
            assert Status(b.status[k]) == b[k].status and b[k].case == one.case
            for j, s in enumerate(one.solutions):
                assert np.array_equal(b.U[k, j], s.U) and np.array_equal(b.t[k, j], s.t)
        assert (b.status[b.nsol == 0] != 0).all() or b.family[b.nsol == 0].all()
    empty = snmotion.solve(np.zeros((0, 3, 4)), np.zeros((0, 3, 4)))
    assert len(empty) == 0


def test_a_batch_on_threads_is_bitwise_the_batch_on_one():
    xs, ys = zip(*(_data(3, kind, seed=k) for k, kind in enumerate(KINDS * 5)))
    X, Y = np.ascontiguousarray(xs), np.ascontiguousarray(ys)
    one = snmotion.solve(X, Y, threads=1)
    for t in (2, 3, 7):
        many = snmotion.solve(X, Y, threads=t)
        for q in ("status", "case", "nsol", "U", "t", "p", "alpha", "beta", "residual"):
            assert np.array_equal(getattr(one, q), getattr(many, q)), (t, q)
    for bad in (0, -1, 1.5, "2", True):
        with pytest.raises(InputError, match="threads must be a positive integer"):
            snmotion.solve(X, Y, threads=bad)
    with pytest.raises(InputError, match="threads"):
        snmotion.solve(X[0], Y[0], threads=0)


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_the_c_batch_writes_every_byte_of_its_results(n):
    """BatchResult hands out an uninitialised buffer to the C: every byte of
    every result must be written, whatever the buffer held before."""
    from snmotion import _native
    from snmotion.api import _c_layout
    xs, ys = zip(*(_data(n, kind, seed=k) for k, kind in enumerate(KINDS * 2)))
    X, Y = np.ascontiguousarray(xs), np.ascontiguousarray(ys)
    size = _c_layout(n)[0]
    outs = []
    for fill in (0x00, 0xAB, 0xFF):
        raw = np.full(len(X) * size, fill, dtype=np.uint8)
        assert _native.solve_batch(n, len(X), X, Y, raw) == 0
        outs.append(raw.tobytes())
    assert outs[0] == outs[1] == outs[2]


@pytest.mark.parametrize("backend", ["c", "numpy", "reference"])
def test_decompose_with_points_agrees_with_solve(backend):
    n = 3 if backend == "reference" else 4      # the reference is exact: (19) fails on rounded n = 4 data
    x, y = _data(n, "generic", seed=3)
    ref = _exact(n, "generic", seed=3)
    r = snmotion.decompose(ref.L, x, y, backend=backend)
    assert r.status == Status.SOLVED and r.case == ref.case
    _match(r.solutions, ref.solutions, 1e-7)


def test_converted_inputs_are_not_misread():
    x, y = _data(3, "generic", seed=5)
    base = snmotion.solve(x, y)
    xf = np.asfortranarray(x)
    assert not xf.flags.c_contiguous
    wide = np.zeros((3, 8))
    wide[:, ::2] = x
    for xx in (xf, wide[:, ::2], x.tolist()):
        r = snmotion.solve(xx, y)
        assert all(np.array_equal(a.U, b.U) for a, b in zip(r.solutions, base.solutions))
    xi, yi = np.round(x * 100).astype(np.int64), np.round(y * 100).astype(np.int32)
    r = snmotion.solve(xi, yi)
    ref = snmotion.solve(xi.astype(float), yi.astype(float), backend="reference")
    assert r.status == ref.status and len(r.solutions) == len(ref.solutions)
    r32 = snmotion.solve(x.astype(np.float32), y.astype(np.float32))
    ref32 = snmotion.solve(x.astype(np.float32).astype(float), y.astype(np.float32).astype(float),
                           backend="reference")
    _match(r32.solutions, ref32.solutions, 1e-6)


BAD_SOLVE = [
    (lambda x, y: (x[:, :3], y[:, :3]), "shape"),
    (lambda x, y: (x, y[:, :3]), "y must have the shape of x"),
    (lambda x, y: (x, np.ascontiguousarray(y.T)), "y must have the shape of x"),     # as many entries, misread
    (lambda x, y: (np.ascontiguousarray(x.T), np.ascontiguousarray(y.T)), "shape"),
    (lambda x, y: (x[:2, :3], y[:2, :3]), "n must be at least 3"),
    (lambda x, y: (np.where(np.eye(3, 4) > 0, np.nan, x), y), r"x has a non-finite entry nan at index \(0, 0\)"),
    (lambda x, y: (x, np.where(np.eye(3, 4) > 0, np.inf, y)), "y has a non-finite entry inf"),
    (lambda x, y: (x.astype(object), y), "real numeric array"),
    (lambda x, y: (x.astype(complex), y), "real numeric array"),
    (lambda x, y: ([[1, 2], [3]], y), "not a numeric array|real numeric"),
    (lambda x, y: (np.zeros((0, 1)), y), "shape"),
    (lambda x, y: (np.array(["a"] * 12).reshape(3, 4), y), "real numeric array"),
]


@pytest.mark.parametrize("make,msg", BAD_SOLVE)
@pytest.mark.parametrize("backend", ["c", "numpy", "reference"])
def test_bad_input_to_solve_is_an_input_error_naming_it(make, msg, backend):
    x, y = _data(3, "generic")
    with pytest.raises(InputError, match=msg):
        snmotion.solve(*make(x, y), backend=backend)


def test_bad_backend_and_n_out_of_range():
    x, y = _data(3, "generic")
    with pytest.raises(InputError, match="backend must be one of"):
        snmotion.solve(x, y, backend="gpu")
    x7, y7 = _data(7, "generic")
    for b in ("c", "numpy"):
        with pytest.raises(InputError, match="generated for n = 3..6"):
            snmotion.solve(x7, y7, backend=b)
    r7 = snmotion.solve(x7, y7, backend="reference")         # any n for the reference
    # exact on the rounded data, where the n - 2 middle singular values are no longer equal
    assert r7.n == 7 and r7.status == Status.MULTIPLICITY_FAILS
    assert issubclass(InputError, ValueError)


def test_bad_input_to_decompose():
    x, y = _data(3, "generic")
    L = snmotion.solve(x, y, backend="reference").L
    for args, msg in [((L[:2], x), "square"), ((L, x[:2]), r"x must have shape \(3, m\)"),
                      ((L, np.zeros((3, 0))), "at least one point"), ((L, x, y[:, :2]), "shape of x"),
                      ((L * np.nan, x), "L has a non-finite"), ((L, x * np.inf), "x has a non-finite")]:
        with pytest.raises(InputError, match=msg):
            snmotion.decompose(*args)
    assert snmotion.decompose(np.zeros((3, 3)), x).status == Status.SINGULAR_MAP


# ---------------------------------------------------------------------------
# homography: pixels, intrinsics, OpenCV's conventions

K1 = np.array([[800.0, 0.0, 320.0], [0.0, 780.0, 240.0], [0.0, 0.0, 1.0]])
K2 = np.array([[650.0, 2.5, 300.0], [0.0, 660.0, 250.0], [0.0, 0.0, 1.0]])   # with a skew


def _pixels_of(sc, K1, K2):
    """The scene's rays (image points with z = 1) seen through K1, K2: (N, 2) pixel arrays and H."""
    def pix(K, rays):
        h = K @ rays
        return (h[:2] / h[2]).T
    H = K2 @ sc.H @ np.linalg.inv(K1)
    return pix(K1, sc.x), pix(K2, sc.y), H


def _truth_found(poses, sc, tol=1e-6):
    return [q for q in poses if scenes.truth_error(sc, q.U, q.t, q.p) <= tol]


@pytest.mark.parametrize("kind", ["front", "opposite", "small_translation"])
def test_homography_decompose_finds_the_truth_with_intrinsics(kind):
    for seed in range(5):
        sc = scenes.make(kind, seed)
        p1, p2, H = _pixels_of(sc, K1, K2)
        poses = homography.decompose(H * -3.7, K1, K2, p1, p2)      # any scale and sign of H
        assert len(_truth_found(poses, sc)) == 1, (kind, seed)
        ref = snmotion.decompose(np.linalg.solve(K2, H) @ K1, np.linalg.solve(K1, np.vstack([p1.T, np.ones(4)])),
                                 np.linalg.solve(K2, np.vstack([p2.T, np.ones(4)])), backend="reference")
        assert len(poses) == len(ref.solutions)
        for q in poses:
            assert np.allclose(q.R @ q.R.T, np.eye(3)) and abs(np.linalg.norm(q.normal) - 1) < 1e-12
            assert np.allclose(q.t_over_d, q.t * np.linalg.norm(q.p))
            X1 = q.solution.alpha * np.linalg.solve(K1, np.vstack([p1.T, np.ones(4)]))
            assert (q.normal @ X1 > 0).all()                       # n^T X1 = d > 0 in camera 1
        pts_only = homography.decompose(H, K1, K2, p1)               # points2 from H
        assert len(_truth_found(pts_only, sc)) == 1
        fp = homography.from_points(p1, p2, K1, K2)
        assert len(_truth_found(fp, sc)) == 1


def _same_poses(a, b, tol=1e-9):
    assert len(a) == len(b)
    for q, r in zip(a, b):
        for f in ("R", "t", "t_over_d", "U"):
            assert np.abs(getattr(q, f) - getattr(r, f)).max() <= tol, f
        assert (q.normal is None) == (r.normal is None) and (q.p is None) == (r.p is None)
        if q.normal is not None:
            assert np.abs(q.normal - r.normal).max() <= tol
            assert np.abs(q.p - r.p).max() <= tol * np.abs(r.p).max()
        assert np.abs(q.solution.alpha - r.solution.alpha).max() <= tol * np.abs(r.solution.alpha).max()


def test_homography_decompose_in_one_c_call_is_the_general_path():
    """float64 arrays take one C call (homography._decompose_c); anything
    else the general path (numpy, then snmotion.decompose): the same poses
    to rounding, for every call form, and the pure rotation."""
    calls = 0
    for kind in ("front", "opposite", "small_translation"):
        for seed in range(8):
            sc = scenes.make(kind, seed)
            p1, p2, H = _pixels_of(sc, K1, K2)
            H = H * (-2.5 if seed % 2 else 1e3)
            for args in ((H, K1, K2, p1, p2), (H, K1, K2, p1), (H, K1, K2), (H, K1, None, p1),
                         (H, K1, K2, p1[:, None, :], p2[:, None, :])):
                fast = homography._decompose_c(*args, *([None] * (5 - len(args))))
                assert fast is not None
                calls += 1
                slow = homography.decompose(*[None if a is None else a.tolist() for a in args])
                _same_poses(fast, slow)
                _same_poses(homography.decompose(*args), slow)
    assert calls == 120
    R = scenes.make("front", 0).U
    H = K1 @ R @ np.linalg.inv(K1)
    fast = homography._decompose_c(H, K1, None, None, None)
    assert len(fast) == 1 and fast[0].normal is None and not fast[0].t.any() and np.allclose(fast[0].R, R)
    _same_poses(fast, homography.decompose(H.tolist(), K1.tolist()))
    # what the general path must see for itself
    p1 = _pixels_of(scenes.make("front", 1), K1, K2)[0]
    for args in ((np.zeros((3, 3)), K1), (H, K1.T), (H, K1, np.zeros((3, 3))), (H * np.nan, K1),
                 (H, K1, None, p1 * np.inf), (H, K1, None, np.zeros((0, 2))), (H.astype(np.float32), K1),
                 (np.array([[1.0, 0, 0], [0, 1, 0], [1, 0, 1e-20]]), K1, None, np.array([[1e20, 0.0]]))):
        assert homography._decompose_c(*args, *([None] * (5 - len(args)))) is None, args


def test_second_camera_beyond_the_plane_has_negative_det():
    sc = scenes.make("opposite", 0)
    p1, p2, H = _pixels_of(sc, K1, K2)
    L = np.linalg.solve(K2, H) @ K1
    x1 = np.linalg.solve(K1, np.vstack([p1.T, np.ones(4)]))
    x2 = np.linalg.solve(K2, np.vstack([p2.T, np.ones(4)]))
    s = np.sign(x2[2] @ (L @ x1)[2])                            # the sign that maps forward rays forward
    assert np.linalg.det(s * L) < 0
    assert len(_truth_found(homography.decompose(H, K1, K2, p1, p2), sc)) == 1


def test_conversions_are_inverse_and_match_opencv():
    cv2 = pytest.importorskip("cv2")
    found = 0
    for seed in range(10):
        sc = scenes.make("front", seed)
        p1, p2, H = _pixels_of(sc, K1, K1)
        _, Rs, Ts, Ns = cv2.decomposeHomographyMat(H, K1)
        ours = homography.decompose(H, K1, K1, p1, p2)
        truth = _truth_found(ours, sc)
        assert len(truth) == 1
        q = truth[0]
        R, tn, nn = homography.from_paper(q.U, q.t, q.p)
        U, t, p = homography.to_paper(R, tn, nn)
        assert np.allclose(U, q.U) and np.allclose(t, q.t) and np.allclose(p, q.p)
        for Rc, tc, nc in zip(Rs, Ts, Ns):
            if np.abs(Rc - q.R).max() < 1e-6 and np.abs(tc.ravel() - q.t_over_d).max() < 1e-6:
                assert np.abs(nc.ravel() - q.normal).max() < 1e-6
                found += 1
    assert found == 10


def test_homography_bad_input():
    sc = scenes.make("front", 1)
    p1, p2, H = _pixels_of(sc, K1, K2)
    cases = [
        (dict(H=np.zeros((3, 3)), K1=K1), "H is singular"),
        (dict(H=H * np.nan, K1=K1), "H has a non-finite"),
        (dict(H=H[:2], K1=K1), r"H must have shape \(3, 3\)"),
        (dict(H=H, K1=K1.T), "K1 must be upper triangular"),
        (dict(H=H, K1=np.diag([800.0, 0.0, 1.0])), "K1 is singular"),
        (dict(H=H, K1=K1, K2=np.zeros((3, 3))), "K2 is singular"),
        (dict(H=H, K1=K1, points1=p1, points2=p2[:3]), "same length"),
        (dict(H=H, K1=K1, points1=p1[:, :1]), r"points1 must be an \(N, 2\) array"),
        (dict(H=H, K1=K1, points1=np.zeros((0, 2))), "points1 is empty"),
        (dict(H=H, K1=K1, points2=p2), "points2 given without points1"),
        (dict(H=H, K1=K1, points1=p1 * np.inf), "points1 has a non-finite"),
    ]
    for kw, msg in cases:
        with pytest.raises(InputError, match=msg):
            homography.decompose(**kw)
    with pytest.raises(InputError, match="at least 4 matches"):
        homography.from_points(p1[:3], p2[:3], K1)
    with pytest.raises(InputError, match="zero"):
        homography.to_paper(np.eye(3), np.zeros(3), np.array([0, 0, 1.0]))


def test_status_and_case_codes_are_the_c_headers():
    import re
    from pathlib import Path
    for n in (3, 4, 5, 6):
        h = (Path(__file__).resolve().parent.parent / "generated" / "c" / f"snm_n{n}.h").read_text()
        codes = {m[0]: int(m[1]) for m in re.findall(r"#define SNM_([A-Z_]+)\s+\((-\d+)\)", h)}
        assert codes == {s.name: s.value for s in Status if s < 0}
        cases = {m[0]: int(m[1]) for m in re.findall(r"#define SNM_CASE_([A-Z_]+)\s+(\d+)", h)}
        assert cases == {c.name: c.value for c in Case}


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_every_lane_width_of_the_batch_is_bitwise_the_single_solve(n):
    """The extension runs the batches on the widest vectors the CPU has
    (snmotion._native.lanes(): 8 with AVX-512F, 4 with AVX2, else 2); every
    width available here writes, byte for byte, what snm_solve_n<n> writes for
    each problem: instances of every kind, scaled, degenerate and non-finite
    data, shuffled so that lanes leave the common path next to ones that stay."""
    from snmotion import _native
    from snmotion.verify import instances
    from snmotion.verify.linalg import to_floats
    rng = np.random.default_rng(11)
    xs, ys = [], []
    for kind in instances.KINDS:
        if kind in instances.N_ONLY_ABOVE_3 and n == 3:
            continue
        for s in range(8 if n == 3 else 4):
            inst = instances.make(n, kind, s, digits=25)
            xs.append(np.array(to_floats(inst.x)))
            ys.append(np.array(to_floats(inst.y)))
    for k in range(600 if n == 3 else 150):
        x, y = rng.standard_normal((n, n + 1)), rng.standard_normal((n, n + 1))
        if k % 5 == 1:
            x *= 10.0 ** rng.integers(-200, 200, size=n + 1)
        if k % 5 == 2:
            y[rng.integers(n), rng.integers(n + 1)] = [np.nan, np.inf, 0.0][rng.integers(3)]
        if k % 5 == 3:
            y = -y
        xs.append(x)
        ys.append(y)
    order = rng.permutation(len(xs))
    x = np.ascontiguousarray(np.array(xs)[order])
    y = np.ascontiguousarray(np.array(ys)[order])
    size = _native.layout(n)[0]
    single = bytearray(size * len(x))
    for k in range(len(x)):
        one = bytearray(size)
        _native.solve(n, x[k], y[k], one)
        single[k * size:(k + 1) * size] = one
    chosen = _native.lanes()
    tried = []
    try:
        for width in (2, 4, 8):
            try:
                _native.lanes(width)
            except ValueError:
                continue
            out = bytearray(size * len(x))
            assert _native.solve_batch(n, len(x), x, y, out) == 0
            assert out == single, f"{width} lanes"
            tried.append(width)
    finally:
        _native.lanes(chosen)
    assert 2 in tried and chosen == max(tried)


def test_wide_lane_builds_use_their_instructions():
    """The 4- and 8-lane copies of the batches in the extension are compiled
    for AVX2 and AVX-512F (on x86-64 with GCC): their code uses the ymm and
    zmm registers, not only SSE2's xmm (bitwise results cannot tell)."""
    import shutil
    import subprocess
    from pathlib import Path
    from snmotion import _native
    objdump = shutil.which("objdump")
    if not objdump or not Path("/proc/cpuinfo").exists() or "avx512f" not in Path("/proc/cpuinfo").read_text():
        pytest.skip("needs objdump and an x86-64 CPU with AVX-512F")
    text = subprocess.run([objdump, "-d", "--no-show-raw-insn", _native.__file__], capture_output=True,
                          text=True).stdout
    for w in (4, 8):
        for n in (3, 4, 5, 6):
            assert f"<snm_l{w}_solve_batch_n{n}>:" in text, (w, n)
    # only those units may use the wider registers; split generic vectors would use xmm alone
    assert text.count("%ymm") > 1000 and text.count("%zmm") > 1000
