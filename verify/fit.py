"""Beyond the minimal case: many and noisy correspondences.

    from snmotion.verify import fit
    out = fit.solve_many(x, y)             # x, y: n x m float arrays, m >= n+1
    out.L, out.result, out.survivors, out.residual, out.consistency

The paper solves the exact minimal problem (n+1 points).  With m > n+1
points, or with noise, we:

1. **Fit the map** L with x_i -> y_i by the *normalised direct linear
   transform*: each direction is scaled to unit length, each view is
   whitened (T = (sum x_i x_i^T / m)^(-1/2), Hartley's isotropic scaling
   generalised to directions in R^n: it makes the fit invariant to the
   choice of coordinates and keeps the linear system well conditioned), and
   the n(n-1)/2 equations y_j (L x)_k - y_k (L x)_j = 0 per point are solved
   for vec(L) by the SVD (the right singular vector of the smallest singular
   value).  It is the standard estimator that needs no starting point and is
   exact on exact data; it minimises an algebraic, not a geometric, error
   (a caller wanting the maximum-likelihood estimate under image noise can
   refine L with any bundle adjuster and call ``decompose``).
2. **Project on the consistent maps** (n >= 4): (19) needs the n-2 middle
   singular values of L equal; noise breaks that.  We replace them by their
   mean: with L's singular vectors fixed, that is the nearest matrix of that
   structure in the Frobenius norm.  ``consistency`` is the relative spread
   max_k |sigma_k - delta| / delta of the middle singular values before the
   projection: at the noise level for noisy data, large for data that is not
   the motion of a plane.  (For n = 3 every L is consistent and this is 0.)
3. **Decompose** L with every point in the depth checks (``decompose`` of the
   chosen backend): a solution survives only if all m points are in front of
   the plane in both views, which resolves the two-fold ambiguity of the
   minimal case wherever the points allow.  ``explain`` gives, from the exact
   reference, each candidate of the closed form and the first point that
   rejects it.

4. **Refine** (``refine=True``, the default): each surviving solution is the
   start of a Levenberg-Marquardt minimisation of the sum of squared sines of
   the angles between y_i and (U + t p^T) x_i over the motion and the plane
   themselves (U by a Cayley parametrisation, t, p; |t| = 1 restored at the
   end): the nearest consistent configuration in the image-angle sense, for
   every n (for n >= 4 this is a genuinely smaller manifold than the maps).
   A refined solution is kept only if its depths stay positive on all points.

``residual`` is the fit's geometric residual: the largest angle (radians)
between y_i and L x_i (taken with the sign of L fixed by y); ``refined``
holds the refined solutions and their RMS angle.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["fit_map", "make_consistent", "refine", "solve_many", "explain", "FitError", "ManyResult"]


class FitError(ValueError):
    pass


def _check(x, y, n_min=3):
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim != 2 or y.shape != x.shape:
        raise FitError(f"x and y must be n x m arrays of the same shape; got {x.shape} and {y.shape}")
    n, m = x.shape
    if n < n_min:
        raise FitError(f"n = {n}: problem (1) needs n >= 3")
    if m < n + 1:
        raise FitError(f"m = {m} correspondences: a fit of the n x n map needs at least n + 1 = {n + 1}")
    if not (np.isfinite(x).all() and np.isfinite(y).all()):
        bad = np.argwhere(~(np.isfinite(x) & np.isfinite(y)))[0]
        raise FitError(f"x or y has a non-finite entry at row {bad[0]}, column {bad[1]}")
    for name, a in (("x", x), ("y", y)):
        z = np.nonzero(~(np.linalg.norm(a, axis=0) > 0))[0]
        if len(z):
            raise FitError(f"{name}_{z[0] + 1} is the zero vector")
    return x, y


def _whiten(a):
    """T with T a having second moment I / n (a: unit columns)."""
    C = a @ a.T / a.shape[1]
    w, Q = np.linalg.eigh(C)
    if not w[0] > 1e-12 * w[-1]:
        raise FitError("the directions of one view lie in a proper subspace: no map is determined")
    return Q @ np.diag(1.0 / np.sqrt(w * a.shape[0])) @ Q.T


def fit_map(x, y):
    """The normalised DLT estimate of L (x_i -> y_i up to scale), any n and
    m >= n+1; returns (L, residual) with |det L| = 1, the sign of L such that
    most y_i^T L x_i > 0, and residual the largest angle between y_i and L x_i."""
    return _fit(*_check(x, y))


def _fit(x, y):
    """fit_map for checked float arrays."""
    n, m = x.shape
    xn = x / np.linalg.norm(x, axis=0)
    yn = y / np.linalg.norm(y, axis=0)
    Tx, Ty = _whiten(xn), _whiten(yn)
    xw, yw = Tx @ xn, Ty @ yn
    xw /= np.linalg.norm(xw, axis=0)
    yw /= np.linalg.norm(yw, axis=0)
    rows = []
    for j in range(n):
        for k in range(j + 1, n):
            # y_j (L x)_k - y_k (L x)_j = sum_c L[k, c] y_j x_c - L[j, c] y_k x_c
            r = np.zeros((m, n, n))
            r[:, k, :] = (yw[j] * xw).T
            r[:, j, :] -= (yw[k] * xw).T
            rows.append(r.reshape(m, n * n))
    A = np.vstack(rows)
    _, s, Vt = np.linalg.svd(A, full_matrices=False)
    Lw = Vt[-1].reshape(n, n)
    L = np.linalg.solve(Ty, Lw @ Tx)
    d = np.linalg.det(L)
    if not (np.isfinite(d) and abs(d) > 0):
        raise FitError("the fitted map is singular: the correspondences do not determine L")
    L = L / abs(d) ** (1.0 / n)
    Lx = L @ x
    if np.sum(np.sign((y * Lx).sum(axis=0))) < 0:
        L = -L
        Lx = -Lx
    yu = y / np.linalg.norm(y, axis=0)
    lu = Lx / np.linalg.norm(Lx, axis=0)
    c = (yu * lu).sum(axis=0)
    sn = np.linalg.norm(yu - c * lu, axis=0)       # sin of the angle, accurate near 0
    residual = float(np.max(np.arctan2(sn, c)))
    return L, residual


def make_consistent(L):
    """(19) for noisy L, n >= 4: the middle n-2 singular values replaced by
    their mean (the nearest such matrix in the Frobenius norm with L's
    singular vectors), rescaled to |det| = 1.  Returns (L', consistency) with
    consistency = max |sigma_k - delta| / delta over the middle ones."""
    L = np.asarray(L, dtype=float)
    n = L.shape[0]
    if n == 3:
        return L.copy(), 0.0
    W, s, Vt = np.linalg.svd(L)            # s descending
    mid = s[1:n - 1]
    delta = mid.mean()
    consistency = float(np.max(np.abs(mid - delta)) / delta)
    s2 = s.copy()
    s2[1:n - 1] = delta
    Lc = W @ np.diag(s2) @ Vt
    Lc = Lc / abs(np.linalg.det(Lc)) ** (1.0 / n)
    return Lc, consistency


def _skew(w, n):
    S = np.zeros((n, n))
    iu = np.triu_indices(n, 1)
    S[iu] = w
    return S - S.T


def _angles(H, x, y):
    """sin of the angle between y_i and H x_i, as the n-vector rejection."""
    hx = H @ x
    hx = hx / np.linalg.norm(hx, axis=0)
    yu = y / np.linalg.norm(y, axis=0)
    return (hx - yu * (yu * hx).sum(axis=0)).ravel(order="F")


def refine(x, y, U, t, p, iterations: int = 30):
    """Levenberg-Marquardt on the image angles over (U, t, p) (see the module
    docstring, step 4).  Returns (U, t, p, rms_angle) with |t| = 1."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    n = x.shape[0]
    k = n * (n - 1) // 2
    I = np.eye(n)

    def model(th, U0, t0, p0):
        S = _skew(th[:k], n) / 2
        R = np.linalg.solve(I - S, I + S)             # Cayley: a rotation for skew S
        return U0 @ R, t0 + th[k:k + n], p0 + th[k + n:]

    def resid(th, U0, t0, p0):
        Ui, ti, pi = model(th, U0, t0, p0)
        return _angles(Ui + np.outer(ti, pi), x, y)

    U0, t0, p0 = np.array(U, float), np.array(t, float), np.array(p, float)
    lam = 1e-3
    r = resid(np.zeros(k + 2 * n), U0, t0, p0)
    cost = r @ r
    for _ in range(iterations):
        th0 = np.zeros(k + 2 * n)
        J = np.empty((r.size, th0.size))
        hs = 1e-7 * np.maximum(1.0, np.abs(np.concatenate([np.zeros(k), t0, p0])))
        for j in range(th0.size):
            h = hs[j]
            e = th0.copy()
            e[j] = h
            J[:, j] = (resid(e, U0, t0, p0) - resid(-e, U0, t0, p0)) / (2 * h)
        g = J.T @ r
        A = J.T @ J
        improved = False
        for _ in range(10):
            step = -np.linalg.solve(A + lam * np.diag(np.diag(A) + 1e-12), g)
            Ui, ti, pi = model(step, U0, t0, p0)
            ri = _angles(Ui + np.outer(ti, pi), x, y)
            if ri @ ri < cost:
                U0, t0, p0, r, cost = Ui, ti, pi, ri, ri @ ri
                lam = max(lam / 10, 1e-12)
                improved = True
                break
            lam *= 10
        if not improved or np.linalg.norm(step) < 1e-15:
            break
    s = np.linalg.norm(t0)
    W, _, Vt = np.linalg.svd(U0)                       # re-orthonormalise the accumulated rotation
    U0 = W @ Vt
    return U0, t0 / s, p0 * s, float(np.sqrt(cost / x.shape[1]))


@dataclass
class ManyResult:
    L: np.ndarray                 # the fitted (and, n >= 4, projected) map, |det| = 1
    residual: float               # largest angle between y_i and L x_i (radians), before projection
    consistency: float            # relative spread of the middle singular values (0 for n = 3)
    result: dict                  # the backend's decompose result (JSON layout of `verify solve`)
    survivors: int                # solutions with every one of the m points in front in both views
    refined: list | None = None   # [(U, t, p, rms angle)] per survivor that stays valid (refine=True)


def solve_many(x, y, backend: str = "c", refine_solutions: bool = True) -> ManyResult:
    """Fit, project, decompose with every point (see the module docstring).
    backend: "c" (verify.cbackend), "python" (the numpy backend) or
    "reference" (mpmath at 30 digits, on the float L)."""
    x, y = _check(x, y)
    n = x.shape[0]
    L, residual = _fit(x, y)
    Lc, consistency = make_consistent(L)
    if backend == "c":
        from . import cbackend
        res = cbackend.decompose_json(Lc.tolist(), x.tolist(), y.tolist())
    elif backend == "python":
        from . import pybackend
        res = pybackend.result_json(pybackend.decompose_batch(Lc[None], x[None], y[None]), 0, n)
    elif backend == "reference":
        from .jsonio import result_to_json
        from .reference import decompose
        res = result_to_json(decompose(Lc, x, y, dps=30))
    else:
        raise FitError(f"unknown backend {backend!r}; use c, python or reference")
    refined = None
    if refine_solutions:
        refined = []
        for sol in res["solutions"]:
            U, t, p, rms = refine(x, y, np.array(sol["U"], float), np.array(sol["t"], float),
                                  np.array(sol["p"], float))
            a = 1.0 / (p @ x)
            b = ((U @ (x * a) + t[:, None]) * y).sum(axis=0)
            if (a > 0).all() and (b > 0).all() and np.isfinite(U).all():
                refined.append((U, t, p, rms))
    return ManyResult(Lc, residual, consistency, res, len(res["solutions"]), refined)


def explain(L, x, y=None, dps: int = 30) -> list[str]:
    """Each candidate of the closed form for the map L and why it survives or
    which point rejects it (from the exact reference)."""
    from .reference import decompose
    r = decompose(np.asarray(L, float), np.asarray(x, float), None if y is None else np.asarray(y, float), dps=dps)
    out = []
    for c in r.candidates:
        if c.accepted:
            out.append(f"{c.label}: survives (all {np.asarray(x).shape[1]} points in front in both views)")
        else:
            out.append(f"{c.label}: rejected by {len(c.why)} condition(s), first: {c.why[0]}")
    if r.family is not None:
        out.append(f"{r.family.kind}: a family ({r.family.description})")
    if not out:
        out.append(f"case {r.case}: {r.reason or ''} {r.detail}".strip())
    return out
