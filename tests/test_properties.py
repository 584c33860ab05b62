"""Property-based tests (hypothesis) on every backend.  Each
transformation of the data changes the solutions exactly as the mathematics
says:

* rotating the coordinate frames of the two views (x -> Q1 x, y -> Q2 y):
  U -> Q2 U Q1^T, t -> Q2 t, p -> Q1 p;
* a positive scaling of any x_i or y_i: U, t, p unchanged, alpha_i / s or
  beta_i / s;
* relabelling the points (the same permutation of x's and y's columns):
  U, t, p unchanged, the depths permuted;
* swapping the two views: the inverse motion U^T, -U^T t, p' = U p / (1 + p^T
  U^T t) (the plane seen from the second eye), alpha and beta exchanged.

The data is transformed in float64 and every backend solves it: the
reference (exact, on the float data), the C and the numpy backends."""
from functools import lru_cache

import mpmath
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from snmotion.verify import cbackend, instances, pybackend, solve
from snmotion.verify.linalg import to_floats

BACKENDS = ["reference", "c", "python"]
SETTINGS = settings(max_examples=12, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])
TOL = 1e-8


def _f(m):
    return np.array(to_floats(m))


@lru_cache(maxsize=None)
def _good_seeds(n):
    """Generic instances whose map is well conditioned (cond(L) < 30), so that
    float rounding of the transformed data moves the solutions by < TOL."""
    out = []
    for s in range(40):
        inst = instances.make(n, "generic", s, digits=25)
        r = solve(inst.x, inst.y, dps=25)
        if float(r.sigma[-1] / r.sigma[0]) < 30 and r.solutions:
            out.append(s)
        if len(out) == 8:
            break
    return tuple(out)


def _solve(backend, x, y):
    """[(U, t, p, alpha, beta)] as float arrays."""
    n = x.shape[0]
    if backend == "reference":
        # exact arithmetic on float data: (19)'s equality holds to the data's
        # rounding only, so the equality tolerance is float64's, not 1e-15
        r = solve(mpmath.matrix(x.tolist()), mpmath.matrix(y.tolist()), dps=30, tol="1e-10")
        return [(_f(s.U), _f(s.t).ravel(), _f(s.p).ravel(), np.array([float(v) for v in s.alpha]),
                 np.array([float(v) for v in s.beta])) for s in r.solutions]
    if backend == "c":
        rv, res = cbackend.solve_floats(x.tolist(), y.tolist())
        return [(np.array(res.sol[j].U).reshape(n, n), np.array(res.sol[j].t), np.array(res.sol[j].p),
                 np.array(res.sol[j].alpha), np.array(res.sol[j].beta)) for j in range(max(rv, 0))]
    r = pybackend.solve_batch(x[None], y[None])
    k = int(r["nsol"][0]) if r["status"][0] > 0 else 0
    return [(r["U"][0, j], r["t"][0, j], r["p"][0, j], r["alpha"][0, j], r["beta"][0, j]) for j in range(k)]


def _match(got, want):
    """Same number of solutions, each wanted one within TOL of a got one."""
    assert len(got) == len(want)
    for w in want:
        errs = [max(np.abs(g[0] - w[0]).max(), np.abs(g[1] - w[1]).max(),
                    np.abs(g[2] - w[2]).max() / max(1.0, np.abs(w[2]).max()),
                    np.abs(g[3] - w[3]).max() / np.abs(w[3]).max(), np.abs(g[4] - w[4]).max() / np.abs(w[4]).max())
                for g in got]
        assert min(errs) < TOL, min(errs)


def _rotation(rng, n):
    q, r = np.linalg.qr(rng.normal(size=(n, n)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


problem = st.tuples(st.sampled_from([3, 4, 5, 6]), st.integers(0, 7), st.integers(0, 2 ** 32 - 1))


def _base(n, k):
    seeds = _good_seeds(n)
    inst = instances.make(n, "generic", seeds[k % len(seeds)], digits=25)
    return _f(inst.x), _f(inst.y)


@pytest.mark.parametrize("backend", BACKENDS)
@SETTINGS
@given(problem)
def test_rotating_the_frames_rotates_the_solutions(backend, prob):
    n, k, seed = prob
    x, y = _base(n, k)
    rng = np.random.default_rng(seed)
    Q1, Q2 = _rotation(rng, n), _rotation(rng, n)
    want = [(Q2 @ U @ Q1.T, Q2 @ t, Q1 @ p, a, b) for U, t, p, a, b in _solve(backend, x, y)]
    _match(_solve(backend, Q1 @ x, Q2 @ y), want)


@pytest.mark.parametrize("backend", BACKENDS)
@SETTINGS
@given(problem, st.floats(-3, 3), st.booleans())
def test_scaling_a_direction_scales_its_depth(backend, prob, logs, which):
    n, k, seed = prob
    x, y = _base(n, k)
    i = seed % (n + 1)
    s = 10.0 ** logs
    x2, y2 = x.copy(), y.copy()
    (x2 if which else y2)[:, i] *= s
    want = []
    for U, t, p, a, b in _solve(backend, x, y):
        a, b = a.copy(), b.copy()
        (a if which else b)[i] /= s
        want.append((U, t, p, a, b))
    _match(_solve(backend, x2, y2), want)


@pytest.mark.parametrize("backend", BACKENDS)
@SETTINGS
@given(problem)
def test_relabelling_the_points_permutes_the_depths(backend, prob):
    n, k, seed = prob
    x, y = _base(n, k)
    perm = np.random.default_rng(seed).permutation(n + 1)
    want = [(U, t, p, a[perm], b[perm]) for U, t, p, a, b in _solve(backend, x, y)]
    _match(_solve(backend, x[:, perm], y[:, perm]), want)


@pytest.mark.parametrize("backend", BACKENDS)
@SETTINGS
@given(problem)
def test_swapping_the_views_gives_the_inverse_motion(backend, prob):
    n, k, _ = prob
    x, y = _base(n, k)
    want = []
    for U, t, p, a, b in _solve(backend, x, y):
        q = 1.0 + p @ (U.T @ t)
        want.append((U.T, -U.T @ t, U @ p / q, b, a))
    # p'^T (b y) = (p^T a x + p^T U^T t) / q = 1 and the depths are the old
    # ones exchanged, so the inverse is a solution for either epsilon
    got = _solve(backend, y, x)
    _match(got, want)


def _decompose(backend, L, x, y):
    """decompose in a backend: [(U, t, p)] as float arrays."""
    n = x.shape[0]
    if backend == "reference":
        from snmotion.verify import decompose
        r = decompose(mpmath.matrix(L.tolist()), mpmath.matrix(x.tolist()), mpmath.matrix(y.tolist()),
                      dps=30, tol="1e-10")
        return [(_f(s.U), _f(s.t).ravel(), _f(s.p).ravel()) for s in r.solutions]
    if backend == "c":
        rv, res = cbackend.decompose_floats(L.tolist(), x.tolist(), y.tolist())
        return [(np.array(res.sol[j].U).reshape(n, n), np.array(res.sol[j].t), np.array(res.sol[j].p))
                for j in range(max(rv, 0))]
    r = pybackend.decompose_batch(L[None], x[None], y[None])
    k = int(r["nsol"][0]) if r["status"][0] > 0 else 0
    return [(r["U"][0, j], r["t"][0, j], r["p"][0, j]) for j in range(k)]


@pytest.mark.parametrize("backend", BACKENDS)
@SETTINGS
@given(problem, st.floats(-6, 6), st.booleans())
def test_decompose_accepts_any_scale_and_sign_of_the_map(backend, prob, logc, negative):
    """The map entry point: c L for any c != 0 (either sign, so either
    determinant sign for odd n) gives the solutions of the points."""
    n, k, _ = prob
    x, y = _base(n, k)
    L = np.array(_f(solve(mpmath.matrix(x.tolist()), mpmath.matrix(y.tolist()), dps=30, tol="1e-10").L))
    c = (-1.0 if negative else 1.0) * 10.0 ** logc
    want = [(U, t, p, np.ones(1), np.ones(1)) for U, t, p, _, _ in _solve(backend, x, y)]
    got = [(U, t, p, np.ones(1), np.ones(1)) for U, t, p in _decompose(backend, c * L, x, y)]
    _match(got, want)
