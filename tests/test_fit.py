"""Many and noisy correspondences (verify/fit.py): the normalised
DLT fit is exact on exact data, extra points resolve the two-fold ambiguity
exactly when they can, noise shows in the consistency residual at the noise
level and a wrong model far above it, and bad input is named."""
import numpy as np
import pytest
from mpmath import mp

from snmotion.verify import fit, instances, solve
from snmotion.verify.linalg import to_floats

NS = [3, 4, 5, 6]


def _f(m):
    return np.array(to_floats(m))


def _terr(sol, tr):
    return float(np.abs(np.array(sol["t"], float) - _f(tr.t).ravel()).max())


@pytest.mark.parametrize("n", NS)
def test_fit_is_exact_on_minimal_exact_data(n):
    for seed in range(3):
        inst = instances.make(n, "generic", seed, digits=30)
        ref = solve(inst.x, inst.y, dps=30)
        L, resid = fit.fit_map(_f(inst.x), _f(inst.y))
        assert np.abs(L - _f(ref.L)).max() < 1e-10 * np.abs(L).max()
        assert resid < 1e-12
        out = fit.solve_many(_f(inst.x), _f(inst.y), "c")
        assert out.survivors == len(ref.solutions)
        assert out.consistency < 1e-10


@pytest.mark.parametrize("n", [3, 4, 6])
def test_more_points_resolve_the_twofold_ambiguity_when_they_can(n):
    """For instances with two solutions: with 25 more points on the plane, the
    other solution survives iff every added point is in front of its plane
    (p'^T x > 0, checked here independently); the true one always does."""
    checked, branches = 0, set()
    for seed in range(60):
        inst = instances.make(n, "generic", seed, digits=30)
        ref = solve(inst.x, inst.y, dps=30)
        if len(ref.solutions) != 2:
            continue
        # alternately points anywhere on the plane and inside the points' hull
        # (which every candidate's cone contains: then nothing is resolved)
        X, Y = instances.with_more_points(inst, 25, seed=1, convex=bool(checked % 2))
        other = [s for s in ref.solutions if abs(float(s.t[0] - inst.truth.t[0])) > 1e-8][0]
        with mp.workdps(30):
            keeps = all((other.p.T * X[:, i])[0] > 0 for i in range(X.cols))
        branches.add(keeps)
        for backend in ("c", "python", "reference"):
            out = fit.solve_many(_f(X), _f(Y), backend)
            assert out.survivors == (2 if keeps else 1), (seed, backend)
            assert min(_terr(s, inst.truth) for s in out.result["solutions"]) < 1e-9
        checked += 1
        if checked == 6:
            break
    assert checked == 6 and branches == {True, False}


@pytest.mark.parametrize("n", [4, 5, 6])
def test_consistency_residual_tells_noise_from_a_wrong_model(n):
    for seed in range(3):
        inst = instances.make(n, "generic", seed, digits=30)
        for noise in ("1e-9", "1e-6"):
            X, Y = instances.with_more_points(inst, 30, seed=2, noise=noise)
            out = fit.solve_many(_f(X), _f(Y), "c")
            assert out.consistency < 300 * float(noise), (seed, noise, out.consistency)
            assert out.residual < 30 * float(noise)
            if out.survivors > 0:
                assert min(_terr(s, inst.truth) for s in out.result["solutions"]) < 1e5 * float(noise)
        # a wrong model: y_i = M x_i for a generic M (not U + t p^T: no (19))
        rng = np.random.default_rng(seed)
        M = rng.normal(size=(n, n))
        x = rng.normal(size=(n, 30))
        out = fit.solve_many(x, M @ x, "c")
        assert out.residual < 1e-10            # the fit itself is exact
        assert out.consistency > 0.05, out.consistency


def test_explain_names_the_rejecting_point():
    inst = instances.make(3, "generic", 2, digits=30)
    X, Y = instances.with_more_points(inst, 10, seed=3)
    L, _ = fit.fit_map(_f(X), _f(Y))
    lines = fit.explain(L, _f(X), _f(Y))
    assert len(lines) == 4 and any("survives (all 14 points" in s for s in lines)
    assert all("survives" in s or "first: (40): p^T x_" in s for s in lines)


def test_fit_bad_input():
    x = np.random.default_rng(0).normal(size=(3, 6))
    with pytest.raises(fit.FitError, match="same shape"):
        fit.fit_map(x, x[:, :5])
    with pytest.raises(fit.FitError, match="at least n \\+ 1 = 4"):
        fit.fit_map(x[:, :3], x[:, :3])
    bad = x.copy()
    bad[1, 4] = np.nan
    with pytest.raises(fit.FitError, match="non-finite entry at row 1, column 4"):
        fit.fit_map(bad, x)
    bad = x.copy()
    bad[:, 2] = 0
    with pytest.raises(fit.FitError, match="y_3 is the zero vector"):
        fit.fit_map(x, bad)
    flat = x.copy()
    flat[2] = 0
    with pytest.raises(fit.FitError, match="proper subspace"):
        fit.fit_map(flat, x)
    with pytest.raises(fit.FitError, match="unknown backend"):
        fit.solve_many(x, x, "fortran")


@pytest.mark.parametrize("n", [3, 4, 6])
def test_refinement_reaches_a_consistent_configuration_nearer_the_data(n):
    """LM over (U, t, p): exact data stays exact; on noisy data the refined
    motion is a motion (U orthogonal, |t| = 1), its RMS image angle is at most
    the unrefined solution's, and it lies near the truth."""
    inst = instances.make(n, "generic", 4, digits=30)
    X, Y = instances.with_more_points(inst, 30, seed=5)
    out = fit.solve_many(_f(X), _f(Y), "c")
    assert out.refined and min(float(np.abs(t - _f(inst.truth.t).ravel()).max())
                               for _, t, _, _ in out.refined) < 1e-10
    X, Y = instances.with_more_points(inst, 30, seed=5, noise="1e-6")
    x, y = _f(X), _f(Y)
    out = fit.solve_many(x, y, "c")
    assert out.refined
    for (U, t, p, rms), s in zip(out.refined, out.result["solutions"]):
        assert np.abs(U.T @ U - np.eye(n)).max() < 1e-12 and abs(np.linalg.norm(t) - 1) < 1e-12
        U0, t0, p0 = (np.array(s[k], float) for k in ("U", "t", "p"))
        rms0 = np.sqrt(np.mean(np.sum(fit._angles(U0 + np.outer(t0, p0), x, y).reshape(-1, n) ** 2, axis=1)))
        assert rms <= rms0 * (1 + 1e-9)
    assert min(float(np.abs(t - _f(inst.truth.t).ravel()).max()) for _, t, _, _ in out.refined) < 1e-3
