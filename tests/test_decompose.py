"""The map entry point (decompose) in every backend.  A homography
estimator's L comes at any scale and either sign; given it and the
directions x_i (and their matches y_i when the caller has them), every
backend returns what the point entry point returns for the same problem."""
import numpy as np
import pytest
from mpmath import mp

from snmotion.verify import cbackend, decompose, instances, pybackend, solve
from snmotion.verify.linalg import to_floats

NS = [3, 4, 5, 6]
KINDS = ["generic", "eps_minus", "case_I", "case_II", "pure_rotation", "case_III"]


_f = to_floats


def _key(sols):
    return sorted(sols, key=lambda s: tuple(float(v) for v in _flat(s.t)))


def _flat(m):
    return [m[r, c] for r in range(m.rows) for c in range(m.cols)]


def _close(a, b, tol):
    with mp.workdps(60):
        du = max(abs(u - v) for u, v in zip(_flat(a.U), _flat(b.U)))
        dt = max(abs(u - v) for u, v in zip(_flat(a.t), _flat(b.t)))
        dp = max(abs(u - v) for u, v in zip(_flat(a.p), _flat(b.p))) / max(1, max(abs(v) for v in _flat(b.p)))
        return max(du, dt, dp) < tol


@pytest.mark.parametrize("n", NS)
def test_reference_decompose_equals_solve_for_any_scale_and_sign(n):
    for kind in KINDS:
        inst = instances.make(n, kind, 0, digits=40)
        ref = solve(inst.x, inst.y, dps=40)
        for scale in ("1", "-2.5", "1e-7", "-3e5"):
            with mp.workdps(80):
                L = ref.L * mp.mpf(scale)
            got = decompose(L, inst.x, inst.y, dps=40)
            assert (got.case, got.reason, len(got.solutions)) == (ref.case, ref.reason, len(ref.solutions)), \
                (kind, scale)
            assert got.eps == ref.eps
            for a, b in zip(_key(got.solutions), _key(ref.solutions)):
                assert _close(a, b, mp.mpf(10) ** -30)
                with mp.workdps(60):
                    assert max(abs(u - v) for u, v in zip(a.beta, b.beta)) < mp.mpf(10) ** -30
            if ref.family is not None:
                assert got.family is not None and got.family.kind == ref.family.kind
                assert got.family.canonical is not None


@pytest.mark.parametrize("n", NS)
def test_reference_decompose_without_y_takes_the_sign_given(n):
    inst = instances.make(n, "generic", 1, digits=40)
    ref = solve(inst.x, inst.y, dps=40)
    with mp.workdps(80):
        L = ref.L * 7
    got = decompose(L, inst.x, None, dps=40)
    assert len(got.solutions) == len(ref.solutions)
    for a, b in zip(_key(got.solutions), _key(ref.solutions)):
        assert _close(a, b, mp.mpf(10) ** -30)


@pytest.mark.parametrize("n", NS)
def test_float_backends_decompose_like_the_reference(n):
    for kind in KINDS + ["small_translation"]:
        for seed in range(2):
            inst = instances.make(n, kind, seed, digits=40)
            ref = solve(inst.x, inst.y, dps=40)
            Lf = np.array(_f(ref.L)) * (-1.7 if seed else 3.0)
            x, y = _f(inst.x), _f(inst.y)
            rc = cbackend.decompose_json(Lf.tolist(), x, y)
            rp = pybackend.result_json(pybackend.decompose_batch(Lf[None], np.array(x)[None],
                                                                np.array(y)[None]), 0, n)
            exp_case = ref.case
            for r in (rc, rp):
                assert r["case"] == exp_case and r["reason"] == ref.reason, (kind, seed, r["case"], r["reason"])
                if ref.family is None:
                    assert len(r["solutions"]) == len(ref.solutions)
                    for s in ref.solutions:
                        tol = 1e-9 if kind != "small_translation" else 1e-5
                        err = min(max(np.abs(np.array(g["t"], float) - np.array(_f(s.t)).ravel()).max(),
                                      np.abs(np.array(g["U"], float) - np.array(_f(s.U))).max())
                                  for g in r["solutions"])
                        assert err < tol, (kind, seed, err)


@pytest.mark.parametrize("n", [3, 5])
def test_decompose_uses_every_point_for_the_depth_checks(n):
    """Two solutions from n+1 points; more points on the same plane, seen by
    the true motion, keep the true one; a point behind the plane of the other
    candidate removes that one (the two-fold ambiguity resolved)."""
    for seed in range(40):
        inst = instances.make(n, "generic", seed, digits=40)
        ref = solve(inst.x, inst.y, dps=40)
        if len(ref.solutions) == 2:
            break
    else:  # pragma: no cover
        pytest.skip("no two-solution instance")
    tr = inst.truth
    # extra points on the true plane: P = X c with p^T X c = 1, positive depth under the truth
    rng = np.random.default_rng(seed)
    with mp.workdps(60):
        other = [s for s in ref.solutions if max(abs(s.t[i] - tr.t[i]) for i in range(n)) > mp.mpf(10) ** -10][0]
        xs = [inst.x[:, i] for i in range(n + 1)]
        added = 0
        while added < 30:
            q = mp.matrix([mp.mpf(float(v)) for v in rng.normal(size=n)])
            if (tr.p.T * q)[0] <= 0:
                q = -q
            if (other.p.T * q)[0] < 0:          # behind the other candidate's plane
                xs.append(q)
                added += 1
        X = mp.matrix(n, len(xs))
        for i, v in enumerate(xs):
            X[:, i] = v
        L = ref.L
    got = decompose(L, X, None, dps=40)
    assert len(got.solutions) == 1 and _close(got.solutions[0], [s for s in ref.solutions
                                                                  if s is not other][0], mp.mpf(10) ** -30)
    Xf = np.array(_f(X))
    Lf = np.array(_f(L))
    rc = cbackend.decompose_json(Lf.tolist(), Xf.tolist())
    rp = pybackend.result_json(pybackend.decompose_batch(Lf[None], Xf[None]), 0, n)
    for r in (rc, rp):
        assert len(r["solutions"]) == 1
        assert np.abs(np.array(r["solutions"][0]["t"], float) - np.array(_f(tr.t)).ravel()).max() < 1e-9


@pytest.mark.parametrize("n", NS)
def test_decompose_bad_input(n):
    inst = instances.make(n, "generic", 0, digits=30)
    ref = solve(inst.x, inst.y, dps=30)
    L = np.array(_f(ref.L))
    x, y = np.array(_f(inst.x)), np.array(_f(inst.y))
    sing = L.copy()
    sing[:, 0] = sing[:, 1]
    cases = {
        "singular_map": (sing, x, y),
        "non_finite_input": (np.where(np.eye(n) > 0, np.nan, L), x, y),
        "inconsistent_signs": (L, x, np.hstack([-y[:, :1], y[:, 1:]])),
        "not_in_general_position": (L, np.hstack([np.zeros((n, 1)), x[:, 1:]]), None),
        "bad_count": (L, np.zeros((n, 0)), None),
    }
    for reason, (Lb, xb, yb) in cases.items():
        rc = cbackend.decompose_json(Lb.tolist(), xb.tolist(), None if yb is None else yb.tolist())
        rp = pybackend.result_json(pybackend.decompose_batch(Lb[None], xb[None], None if yb is None else yb[None]),
                                   0, n)
        assert rc["reason"] == reason and rp["reason"] == reason, (reason, rc["reason"], rp["reason"])
        assert rc["solutions"] == [] and rp["solutions"] == []
        if reason not in ("non_finite_input",):
            if reason == "bad_count":
                r = decompose(Lb, [[] for _ in range(n)], None, dps=30)
            else:
                r = decompose(Lb, xb, yb, dps=30)
            assert r.case == "none" and r.reason == reason, (reason, r.reason)
    with pytest.raises(ValueError, match="L must have shape"):
        pybackend.module(n).decompose(np.zeros((1, n, n + 1)), x[None])


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_float_backends_decompose_directions_of_any_finite_length(n):
    """Directions scaled by 1e-200 .. 1e250 (their squared lengths overflow or
    underflow double): the same case and U, t, p, depths divided by the scale,
    with and without y, in C and numpy (before: C said inconsistent_signs at
    1e100, numpy not_in_general_position at 1e-200)."""
    for s in range(4):
        inst = instances.make(n, "generic", s, digits=25)
        x, y = np.array(to_floats(inst.x)), np.array(to_floats(inst.y))
        L = np.array(to_floats(solve(inst.x, inst.y, dps=30).L))
        rng = np.random.default_rng(s)
        for scale in (1e-200, 1e100, 1e250):
            ex, ey = rng.uniform(0.5, 2, n + 1) * scale, rng.uniform(0.5, 2, n + 1) / scale
            for with_y in (True, False):
                yy, yys = (y, y * ey) if with_y else (None, None)
                want_c = cbackend.decompose_json(L.tolist(), x.tolist(), None if yy is None else yy.tolist())
                got_c = cbackend.decompose_json(L.tolist(), (x * ex).tolist(), None if yys is None else yys.tolist())
                want_p = pybackend.module(n).decompose(L[None], x[None], None if yy is None else yy[None])
                got_p = pybackend.module(n).decompose(L[None], (x * ex)[None], None if yys is None else yys[None])
                assert got_c["case"] == want_c["case"] and len(got_c["solutions"]) == len(want_c["solutions"]) > 0
                assert got_p["status"][0] == want_p["status"][0] > 0 and got_p["case"][0] == want_p["case"][0]
                fy = ey if with_y else ex
                for a in want_c["solutions"]:
                    errs = [max(np.abs(np.subtract(np.array(a[k], float), np.array(b[k], float))).max() for k in ("U", "t", "p"))
                            + np.abs(np.array(b["alpha"], float) * ex / np.array(a["alpha"], float) - 1).max()
                            + np.abs(np.array(b["beta"], float) * fy / np.array(a["beta"], float) - 1).max()
                            for b in got_c["solutions"]]
                    assert min(errs) < 1e-11, (scale, with_y, errs)
                k = want_p["nsol"][0]
                for j in range(k):
                    errs = [np.abs(got_p["U"][0, jj] - want_p["U"][0, j]).max()
                            + np.abs(got_p["alpha"][0, jj] * ex / want_p["alpha"][0, j] - 1).max()
                            + np.abs(got_p["beta"][0, jj] * fy / want_p["beta"][0, j] - 1).max() for jj in range(k)]
                    assert min(errs) < 1e-11, (scale, with_y, errs)


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_a_family_from_points_of_very_different_lengths(n):
    """Pure rotation and case III with x_0 times 2^600 and y_1 times 2^-600
    (exactly): the same family, its member satisfying every depth condition,
    in C and numpy (before: the C's cone point of the points as given had no
    margin at x_0 and the C said family_member_not_found)."""
    for kind in ("pure_rotation", "case_III"):
        inst = instances.make(n, kind, 0, digits=25)
        x, y = np.array(to_floats(inst.x)), np.array(to_floats(inst.y))
        L = np.array(to_floats(solve(inst.x, inst.y, dps=30).L))
        xs, ys = x.copy(), y.copy()
        xs[:, 0], ys[:, 1] = np.ldexp(x[:, 0], 600), np.ldexp(y[:, 1], -600)
        for xx, yy in ((x, y), (xs, ys)):
            c = cbackend.decompose_json(L.tolist(), xx.tolist(), yy.tolist())
            assert c["status"] == 1 and c["family"] and c["family"]["kind"] == kind.replace("case_", ""), c
            mem = c["family"]["member"]
            unit = xx / np.abs(xx).max(axis=0)          # the points' directions, exactly scaled
            assert (np.array(mem["p"], float) @ unit > 0).all()
            depths = np.array(mem["alpha"] + mem["beta"], float)
            assert (depths > 0).all() and np.isfinite(depths).all(), depths
            p = pybackend.module(n).decompose(L[None], xx[None], yy[None])
            assert p["status"][0] == 1 and p["family"][0] == 1, p["status"]
