"""An independent enumeration of the solutions of (1) with t != 0, for tests.

It shares no code and no formula with verify.reference beyond mpmath itself,
so that agreement between the two establishes the *count* of solutions
rather than assuming the paper's:

* L from one square linear system in vec(L) and the ratios mu_i
  (L x_i = mu_i y_i), not from the coordinates c, d of verify.reference;
  both signs of L are tried;
* every singular value of L is tried as 1/lambda (not only the middle one);
* lambda^2 L^T L - I = p u^T + u p^T + p p^T = z z^T - u u^T with z = p + u,
  |u| = 1 (since |t| = |u| = 1).  All such factorisations of the indefinite
  rank-2 matrix M are [z u] = F Sigma^(1/2) Lambda with Lambda in O(1,1),
  i.e. z = sqrt(mu+) s1 cosh(th) f+ + sqrt(|mu-|) sinh(th) f-,
  u = s2 (sqrt(mu+) sinh(th) f+ + s1 sqrt(|mu-|) cosh(th) f-), where |u| = 1
  fixes sinh(th)^2; rank 1 (u parallel to p) is handled separately;
* U = lambda L (I + u p^T)^(-1), and each candidate is checked against (1)
  directly here.

Families (pure rotation, case III) are not enumerated.
"""
from __future__ import annotations

from mpmath import mp


def _vec(m, j):
    return [m[r, j] for r in range(m.rows)]


def _dot(a, b):
    return mp.fsum(x * y for x, y in zip(a, b))


def dlt_map(x, y):
    """L from the square linear system L x_i = mu_i y_i (i <= n), L x_{n+1} = y_{n+1}
    in the n^2 + n unknowns vec(L), mu_1..mu_n; scaled to |det L| = 1 (sign arbitrary)."""
    n = x.rows
    N = n * n + n
    A = mp.matrix(N, N)
    rhs = mp.matrix(N, 1)
    row = 0
    for i in range(n + 1):
        for a in range(n):
            for b in range(n):
                A[row, a * n + b] = x[b, i]
            if i < n:
                A[row, n * n + i] = -y[a, i]
            else:
                rhs[row] = y[a, i]
            row += 1
    v = mp.lu_solve(A, rhs)
    L = mp.matrix(n, n)
    for a in range(n):
        for b in range(n):
            L[a, b] = v[a * n + b]
    return L / abs(mp.det(L)) ** (mp.one / n)


def _check(x, y, U, t, p, tol):
    """(1) checked from scratch: depths from (ii) and (i), then every
    condition, by `violations` below."""
    n = x.rows
    alpha, beta = [], []
    for i in range(n + 1):
        xi, yi = _vec(x, i), _vec(y, i)
        s = _dot(p, xi)
        if not s > 0:
            return None
        a = 1 / s
        img = [mp.fsum(U[r, k] * xi[k] for k in range(n)) * a + t[r] for r in range(n)]
        alpha.append(a)
        beta.append(_dot(img, yi) / _dot(yi, yi))
    if violations(x, y, U, t, p, alpha, beta, tol):
        return None
    return dict(U=U, t=t, p=p, alpha=alpha, beta=beta)


def enumerate_solutions(x, y, tol):
    """All solutions of (1) with |t| = 1 found by the factorisation above,
    deduplicated (two are the same when U, t, p agree to sqrt(tol))."""
    n = x.rows
    L0 = dlt_map(x, y)
    sols = []
    E, Q = mp.eigsy(L0.T * L0)
    for k in range(n):
        lam2 = 1 / E[k]
        lam = mp.sqrt(lam2)
        M = L0.T * L0 * lam2 - mp.eye(n)
        mu, F = mp.eigsy(M)
        order = sorted(range(n), key=lambda j: mu[j])
        big = [j for j in order if abs(mu[j]) > tol]
        pairs = []
        if len(big) == 2 and mu[big[0]] < 0 < mu[big[1]]:
            jm, jp = big
            mp_, mm = mu[jp], -mu[jm]
            fp, fm = _vec(F, jp), _vec(F, jm)
            sh2 = (1 - mm) / (mp_ + mm)
            if sh2 >= 0:
                for sgn_th in (1, -1):
                    sh = sgn_th * mp.sqrt(sh2)
                    ch = mp.sqrt(1 + sh2)
                    for s1 in (1, -1):
                        for s2 in (1, -1):
                            z = [mp.sqrt(mp_) * s1 * ch * fp[r] + mp.sqrt(mm) * sh * fm[r] for r in range(n)]
                            u = [s2 * (mp.sqrt(mp_) * sh * fp[r] + s1 * mp.sqrt(mm) * ch * fm[r]) for r in range(n)]
                            pairs.append((z, u))
        elif len(big) == 1:
            j = big[0]
            f = _vec(F, j)
            if mu[j] >= -1:
                for sz in (1, -1):
                    for su in (1, -1):
                        z = [sz * mp.sqrt(mu[j] + 1) * f[r] for r in range(n)]
                        u = [su * f[r] for r in range(n)]
                        pairs.append((z, u))
        for z, u in pairs:
            p = [z[r] - u[r] for r in range(n)]
            G = mp.eye(n) + mp.matrix([[u[r] * p[c] for c in range(n)] for r in range(n)])
            if abs(mp.det(G)) < tol:
                continue
            Gi = mp.inverse(G)
            for sL in (1, -1):
                U = L0 * (sL * lam) * Gi
                t = [mp.fsum(U[r, c] * u[c] for c in range(n)) for r in range(n)]
                s = _check(x, y, U, t, p, tol)
                if s is None:
                    continue
                if not any(_same(s, o, tol) for o in sols):
                    sols.append(s)
    return sols


def _same(a, b, tol):
    g = mp.sqrt(tol)
    n = len(a["t"])
    return (all(abs(a["t"][r] - b["t"][r]) < g for r in range(n))
            and all(abs(a["p"][r] - b["p"][r]) < g * (1 + abs(b["p"][r])) for r in range(n))
            and all(abs(a["U"][r, c] - b["U"][r, c]) < g for r in range(n) for c in range(n)))


def violations(x, y, U, t, p, alpha, beta, tol):
    """Every condition of (1) for a *given* (U, t, p, alpha, beta), computed here
    from scratch; returns the list of conditions that fail (empty: a solution)."""
    n = x.rows
    bad = []
    for r in range(n):
        for c in range(n):
            e = mp.fsum(U[k, r] * U[k, c] for k in range(n)) - (1 if r == c else 0)
            if abs(e) > tol:
                bad.append(f"U^T U - I has entry {e} at ({r},{c})")
    if abs(mp.det(U) - 1) > tol:
        bad.append(f"det U = {mp.det(U)}")
    tl = [t[r] for r in range(n)]
    pl = [p[r] for r in range(n)]
    for i in range(n + 1):
        xi, yi = _vec(x, i), _vec(y, i)
        a, b = alpha[i], beta[i]
        if not (a > 0 and b > 0):
            bad.append(f"depths of point {i + 1}: alpha = {a}, beta = {b}")
            continue
        lhs = [mp.fsum(U[r, k] * xi[k] for k in range(n)) * a + tl[r] for r in range(n)]
        rhs = [b * yi[r] for r in range(n)]
        size = max(1, mp.sqrt(_dot(lhs, lhs)))
        if mp.sqrt(mp.fsum((lhs[r] - rhs[r]) ** 2 for r in range(n))) > tol * size:
            bad.append(f"(1)(i) fails for point {i + 1}")
        if abs(_dot(pl, xi) * a - 1) > tol:
            bad.append(f"(1)(ii) fails for point {i + 1}")
    return bad
