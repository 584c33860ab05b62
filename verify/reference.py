"""The mpmath reference solver of problem (1), written by hand from the paper.

This is the oracle against which every generated backend is checked.  It
follows Svensson & Naeve (1987) step by step; each function names the
equations it implements.  Where the printed text is wrong or leaves a gap, the
code does what is mathematically true and a comment marked ``ERRATUM`` or
``GAP`` says what was changed (the derivation package registers each one with
its counterexample).

Pipeline (equation numbers of the paper)::

    (1)      general position of the x_i and of the y_i
    (4)-(5)  epsilon_i = sgn det(x_1..^x_i..x_{n+1}) det(y_1..^y_i..y_{n+1}), all equal
    (2),(7)  L with L x_i in [y_i], |det L| = 1, sign fixed so that lambda > 0
    (15)     L^T L = V^T D V,  D = diag(delta_1^2..delta_n^2)
    (16)     D = I, det L = 1                -> pure rotation (a family in p)
    (48)     D = I, det L = -1               -> case III (a family in u)
    (19)-(22) the n-2 middle singular values equal delta, lambda = 1/delta
    (33)     kappa_1 = delta^2/delta_2^2, kappa_2 = delta^2/delta_1^2
             (the paper's alpha_1^2, alpha_2^2; renamed, alpha_i are depths)
    I, II    kappa_1 = 1 or kappa_2 = 1: w = +-e_1 or +-e_2
    VI       (49) four w, (31) v, (50)-(51) the four sign matrices S
    (37)     p = V^T a, u = V^T b, U = lambda L (I - u p^T / (lambda^n eps)), t = U u
    (40)     the sign check, applied to every x_i, then every condition of (1)

Precision: input is read and all work is done at ``dps + GUARD_DIGITS``
digits; decisions of equality (singular values, kappa = 1, general position)
and the residual checks use the scale-free tolerance ``tol`` (default
10**(-dps/2)).  Exact instances (see verify.instances) are consistent to far
below that; float input that is only consistent to 1e-16 needs a looser tol
passed explicitly, and otherwise is (correctly) judged by its exact value.
"""
from __future__ import annotations

import mpmath
from mpmath import mp

from . import linalg as la
from .problem import Problem, ProblemError, parse_matrix, parse_problem
from .result import Candidate, Family, FamilyError, Result, Solution, check_solution

__all__ = ["solve", "decompose", "GUARD_DIGITS", "default_tol", "projective_map", "epsilons"]

GUARD_DIGITS = 20


def default_tol(dps: int):
    return mp.mpf(10) ** (-(mp.mpf(dps) / 2))


# --------------------------------------------------------------------------
# (1) and (4)-(5): checks on the data
# --------------------------------------------------------------------------

def general_position(problem: Problem, tol):
    """(1): [x_1..^x_i..x_{n+1}] = R^n for all i, and the same for y.

    Returns None, or a message naming the first view and index that fails.
    The test is scale-free: the Hadamard ratio |det| / prod |columns| of each
    n x n minor must exceed tol."""
    for name, m in (("x", problem.x), ("y", problem.y)):
        for j in range(m.cols):
            if la.norm(m[:, j]) == 0:
                return f"{name}_{j + 1} is the zero vector"
        for i in range(m.cols):
            h = la.hadamard_ratio(la.drop_col(m, i))
            if h <= tol:
                return (f"the directions {name}_j, j != {i + 1}, are linearly dependent "
                        f"(Hadamard ratio {mp.nstr(h, 3)} <= tol)")
    return None


def epsilons(problem: Problem) -> list[int]:
    """(4): eps_i = sgn(det(x_1..^x_i..x_{n+1}) det(y_1..^y_i..y_{n+1}))."""
    return [la.sign(la.det(la.drop_col(problem.x, i)) * la.det(la.drop_col(problem.y, i)))
            for i in range(problem.n + 1)]


# --------------------------------------------------------------------------
# (2) and (7): the projective map
# --------------------------------------------------------------------------

def projective_map(problem: Problem) -> mpmath.matrix:
    """(2): the non-singular L with L x_i in [y_i] and |det L| = 1.

    Write x_{n+1} = sum_j c_j x_j and y_{n+1} = sum_j d_j y_j; then
    L x_j = mu_j y_j forces mu_j = mu_{n+1} d_j / c_j, so
    L = mu_{n+1} Y diag(d_j / c_j) X^{-1} with X = (x_1..x_n), Y = (y_1..y_n).
    General position makes every c_j and d_j non-zero.

    (7) GAP: the paper fixes the sign of L by det L = eps for odd n and by
    "lambda > 0" for even n; but lambda is unknown until the problem is
    solved, and for even n det(-L) = det L, so that rule does not pick a
    sign.  What lambda > 0 means on the data is: L x_i is a *positive*
    multiple of y_i (lemma (3) with alpha_i, beta_i > 0).  We choose
    mu_{n+1} > 0; when (5) holds every mu_i is then positive (sgn(d_j/c_j) =
    eps_j eps_{n+1} by Cramer's rule), and for odd n this is the paper's
    det L = eps."""
    n = problem.n
    X = problem.x[:, 0:n]
    Y = problem.y[:, 0:n]
    c = mp.lu_solve(X, problem.x[:, n])
    d = mp.lu_solve(Y, problem.y[:, n])
    M = mp.diag([d[j] / c[j] for j in range(n)])
    L0 = Y * M * mp.inverse(X)
    s = abs(la.det(L0)) ** (mp.mpf(1) / n)
    return L0 / s


# --------------------------------------------------------------------------
# From a candidate (U, t, p) to a verified solution: (40) and (1)
# --------------------------------------------------------------------------

def _depths(problem: Problem, U, t, p, tol):
    """alpha_i from (1)(ii), beta_i from (1)(i) by projection on y_i.

    ERRATUM (40): the paper checks the sign of p^T x_1 only and concludes
    that two solutions remain.  p^T x_1 > 0 only fixes the overall sign of
    (p, u); every other alpha_i = 1/(p^T x_i) must be positive too, and in
    general one of the two remaining candidates fails that.  So the check is
    made for every i, and the count of solutions is 1 or 2, not 2."""
    alpha, beta, why = [], [], []
    for i in range(problem.x.cols):
        xi, yi = problem.x[:, i], problem.y[:, i]
        s = la.dot(p, xi)
        if not s > tol * la.norm(p) * la.norm(xi):
            why.append(f"(40): p^T x_{i + 1} = {mp.nstr(s, 8)} is not positive, so alpha_{i + 1} <= 0")
            alpha.append(1 / s if s != 0 else mp.inf)
            beta.append(mp.nan)
            continue
        a_i = 1 / s
        b_i = la.dot(yi, U * (xi * a_i) + t) / la.dot(yi, yi)
        alpha.append(a_i)
        beta.append(b_i)
    return alpha, beta, why


def _candidate(problem: Problem, label: str, U, t, p, tol) -> Candidate:
    alpha, beta, why = _depths(problem, U, t, p, tol)
    if why:
        return Candidate(label, Solution(U, t, p, alpha, beta, label=label), False, why)
    residuals, fails = check_solution(problem, U, t, p, alpha, beta, tol)
    sol = Solution(U, t, p, alpha, beta, residuals, label)
    return Candidate(label, sol, not fails, fails)


def _from_ab(problem, L, lam, eps, e1, e2, a, b, n):
    """(37): p = V^T a, u = V^T b, U = lambda L (I - u p^T / (lambda^n eps)), t = U u.
    a, b are given by their components on e_1, e_2 (the other components are
    zero by (23) and (51))."""
    p = e1 * a[0] + e2 * a[1]
    u = e1 * b[0] + e2 * b[1]
    U = lam * L * (la.eye(n) - la.outer(u, p) / (lam ** n * eps))
    t = U * u
    return U, t, p


# --------------------------------------------------------------------------
# Families: pure rotation (16) and case III (48)
# --------------------------------------------------------------------------

def _cone_point(problem: Problem):
    """A q with q^T x_i > 0 for every column x_i of problem.x, or None if
    there is none: n+1 columns by (16)'s construction below, any other number
    by ``_cone_point_any``."""
    if problem.x.cols != problem.n + 1:
        return _cone_point_any(problem.x)
    return _cone_point_n1(problem)


def _cone_point_any(x):
    """A q with q^T x_i > 0 for all columns x_i, or None: exact for any m.

    Work in an orthonormal basis B of span{x_i} (rank r); q outside the span
    changes nothing.  The closed cone K = {z : z^T z_i >= 0} in R^r is pointed
    (the z_i span R^r), so it is the conic hull of its extreme rays, each
    orthogonal to r-1 linearly independent z_i; the open cone is non-empty
    iff K has interior, and then the sum of the unit extreme rays lies in it.
    The extreme rays are found by enumerating the (r-1)-subsets (O(m^r))."""
    from itertools import combinations
    n, m = x.rows, x.cols
    cols = [x[:, i] / la.norm(x[:, i]) for i in range(m)]
    if any(not mp.isfinite(la.norm(c)) for c in cols):
        return None
    small = mp.mpf(10) ** (-(mp.dps * 2 // 3))
    basis = []
    for c in cols:
        w = c
        for b in basis:
            w = w - b * la.dot(b, w)
        if la.norm(w) > small:
            basis.append(w / la.norm(w))
    r = len(basis)
    z = [la.vec([la.dot(b, c) for b in basis]) for c in cols]
    rays = []
    if r == 1:
        rays = [la.vec([1]), la.vec([-1])]
    else:
        for S in combinations(range(m), r - 1):
            A = la.cols([z[j] for j in S])           # r x (r-1)
            # generalised cross product: v_k = (-1)^k det(A without row k)
            v = la.vec([(-1) ** k * la.det(mp.matrix([[A[i, j] for j in range(r - 1)]
                                                      for i in range(r) if i != k]))
                        for k in range(r)])
            nv = la.norm(v)
            if nv <= small:
                continue
            v = v / nv
            rays += [v, -v]
    good = [v for v in rays if all(la.dot(v, zi) >= -small for zi in z)]
    if not good:
        return None
    q = sum(good[1:], good[0])
    if not all(la.dot(q, zi) > small for zi in z):
        return None
    return sum((basis[k] * q[k] for k in range(1, r)), basis[0] * q[0])


def _cone_point_n1(problem: Problem):
    """A q with q^T x_i > 0 for all i = 1..n+1, or None if there is none.

    With X = (x_1..x_n) and x_{n+1} = X c, put q = X^{-T} w; then q^T x_j = w_j
    and q^T x_{n+1} = c^T w.  Such a w > 0 exists iff some c_j > 0 (all
    c_j < 0 means the x_i positively span R^n, so no half-space holds them).
    Take w_j = 1 except at the largest c_k > 0, where
    w_k = (1 + sum_{j != k} |c_j|) / c_k, giving c^T w >= 1."""
    n = problem.n
    X = problem.x[:, 0:n]
    c = mp.lu_solve(X, problem.x[:, n])
    k = max(range(n), key=lambda j: c[j])
    if not c[k] > 0:
        return None
    w = [mp.one] * n
    w[k] = (1 + mp.fsum(abs(c[j]) for j in range(n) if j != k)) / c[k]
    return mp.lu_solve(X.T, la.vec(w))


def _to_vec(param, n, what):
    """A family parameter as an n-vector of finite mpf, or FamilyError."""
    if isinstance(param, mpmath.matrix):
        vals = [param[k] for k in range(param.rows * param.cols)]
    elif hasattr(param, "tolist"):
        vals = list(param.tolist())
    else:
        try:
            vals = list(param)
        except TypeError:
            raise FamilyError(f"{what} must be a sequence of {n} real numbers") from None
    if len(vals) != n:
        raise FamilyError(f"{what} must have {n} components, got {len(vals)}")
    try:
        out = la.vec([v.strip() if isinstance(v, str) else v for v in vals])
    except (TypeError, ValueError):
        raise FamilyError(f"{what} must be a sequence of {n} real numbers, got {vals!r}") from None
    if not all(mp.isfinite(out[k]) for k in range(n)):
        raise FamilyError(f"{what} has a non-finite component")
    return out


def _pure_rotation(problem: Problem, L, tol) -> Family:
    """(16): L^T L = I, det L = 1: U = L, t = 0.

    ERRATUM (16): "p is completely undetermined" is not right; (1)(ii) with
    alpha_i > 0 requires p^T x_i > 0 for every i, so p ranges over the open
    polyhedral cone {p : p^T x_i > 0, i = 1..n+1}, which is empty when the
    x_i positively span R^n (then (1) has no solution at all)."""
    n = problem.n
    zero = mp.matrix(n, 1)

    def member(p=None):
        if p is None:
            p = _cone_point(problem)
            if p is None:
                raise FamilyError("the family is empty: no p has p^T x_i > 0 for all i")
        else:
            p = _to_vec(p, n, "p")
        cand = _candidate(problem, "pure_rotation", L, zero, p, tol)
        if not cand.accepted:
            raise FamilyError("p is not in the family: " + "; ".join(cand.why))
        return cand.solution

    q = _cone_point(problem)
    fam = Family(
        kind="pure_rotation",
        description=("U = L, t = 0; p is any vector with p^T x_i > 0 for i = 1..n+1 "
                     "(an open polyhedral cone); alpha_i = 1/(p^T x_i), beta_i = alpha_i |L x_i|/|y_i|"),
        parameter="p",
        U=L, constraint_normals=[problem.x[:, i] for i in range(problem.x.cols)],
        constraint_sign=+1, empty=q is None, _member=member, prec=mp.prec)
    if q is not None:
        fam.canonical = member(q)
    return fam


def _case_III(problem: Problem, L, tol) -> Family:
    """(41)-(48): L orthogonal, det L = -1 (so eps = -1, lambda = 1).

    U = L (I - 2 u u^T), p = -2u, t = U u = -L u for a unit vector u.

    ERRATUM (43): the paper writes b = (w_1, w_2, 0..0) with |w| = 1, a circle
    in a plane fixed by the arbitrary choice of V; but here L^T L = I and
    every orthogonal V diagonalises it, so b (and u = V^T b) may be any unit
    vector of R^n: the family is (n-1)-dimensional.  GAP: the paper applies no
    sign check in case III; alpha_i = 1/(p^T x_i) > 0 requires u^T x_i < 0 for
    every i, which cuts the sphere to an open spherical polyhedron, possibly
    empty.  (The camera is moved to the mirror image of the eye in the plane.)"""
    n = problem.n

    def member(u=None):
        if u is None:
            q = _cone_point(problem)
            if q is None:
                raise FamilyError("the family is empty: no u has u^T x_i < 0 for all i")
            u = -q
        else:
            u = _to_vec(u, n, "u")
        nu = la.norm(u)
        if nu == 0:
            raise FamilyError("u must be non-zero")
        u = u / nu
        U = L * (la.eye(n) - 2 * la.outer(u, u))
        cand = _candidate(problem, "III", U, U * u, -2 * u, tol)
        if not cand.accepted:
            raise FamilyError("u is not in the family: " + "; ".join(cand.why))
        return cand.solution

    q = _cone_point(problem)
    fam = Family(
        kind="III",
        description=("u is any unit vector with u^T x_i < 0 for i = 1..n+1; "
                     "U = L (I - 2 u u^T), t = U u = -L u, p = -2u, |t| = 1"),
        parameter="u",
        U=None, constraint_normals=[problem.x[:, i] for i in range(problem.x.cols)],
        constraint_sign=-1, empty=q is None, _member=member, prec=mp.prec)
    if q is not None:
        fam.canonical = member(-q)
    return fam


# --------------------------------------------------------------------------
# The solver
# --------------------------------------------------------------------------

def _rel_equal(a, b, tol) -> bool:
    return abs(a - b) <= tol * max(abs(a), abs(b))


def solve(x, y, dps: int = 60, tol=None) -> Result:
    """Solve problem (1) for directions x, y (n x (n+1), column i = point i).

    Returns a Result whose ``case`` is one of pure_rotation, I, II, III, VI
    or none.  Every solution in ``solutions`` (and every member a ``family``
    produces) has passed check_solution; ``candidates`` lists all candidates
    of the closed form with the reason each was accepted or rejected.
    Raises ProblemError for malformed input."""
    if not isinstance(dps, int) or isinstance(dps, bool) or dps < 15:
        raise ProblemError(f"dps must be an integer >= 15, got {dps!r}")
    with mp.workdps(dps + GUARD_DIGITS):
        problem = parse_problem(x, y)
        tol = default_tol(dps) if tol is None else mp.mpf(tol)
        if not (tol > 0 and tol < 1):
            raise ProblemError(f"tol must be in (0, 1), got {tol}")
        return _solve(problem, dps, tol)


def _none(problem, reason, detail, dps, tol, **kw) -> Result:
    return Result(problem.n, "none", reason, detail, [], dps=dps, tol=tol, **kw)


def _solve(problem: Problem, dps: int, tol) -> Result:
    n = problem.n
    # (1): general position
    gp = general_position(problem, tol)
    if gp:
        return _none(problem, "not_in_general_position", gp, dps, tol)

    # (4)-(5): one epsilon for all i
    eps_i = epsilons(problem)
    if len(set(eps_i)) != 1:
        return _none(problem, "inconsistent_signs", f"epsilon_i of (4) = {eps_i}", dps, tol)
    eps = eps_i[0]

    # (2), (7)
    L = projective_map(problem)
    if la.sign(la.det(L)) != eps:  # pragma: no cover - a theorem, checked as an internal invariant
        raise RuntimeError("internal error: det L = eps must follow from (5) and mu_i > 0")

    return _from_L(problem, L, eps, dps, tol)


def _from_L(problem: Problem, L, eps: int, dps: int, tol) -> Result:
    """(15)-(51) from the map L (|det L| = 1, L x_i a positive multiple of
    y_i, det L of sign eps) and the problem's directions (any number)."""
    n = problem.n
    # (15): L^T L = V^T D V, eigenvalues ascending; sigma_k = delta_k > 0
    evals, Q = la.sorted_eigsy(L.T * L)
    sigma = [mp.sqrt(e) for e in evals]
    info = dict(eps=eps, L=L, sigma=sigma)

    # (16) and (48): all singular values equal (hence equal to 1, as |det L| = 1)
    if _rel_equal(sigma[0], sigma[-1], tol):
        fam = _pure_rotation(problem, L, tol) if eps == 1 else _case_III(problem, L, tol)
        kind = fam.kind
        if fam.empty:
            return _none(problem, "no_positive_depths",
                         f"{kind}: the family is empty, no plane has every alpha_i > 0",
                         dps, tol, candidate_case=kind, family=fam, lam=mp.one, **info)
        return Result(n, kind, None, fam.description, [], family=fam, lam=mp.one,
                      dps=dps, tol=tol, **info)

    # (18)-(19): 1 is an eigenvalue of lambda^2 D of multiplicity >= n-2.
    # GAP: the paper does not say *which* n-2 singular values are equal, nor,
    # for n = 3, which of the three singular values is delta.  A real
    # intersection in (35) needs delta_1 <= delta <= delta_2 (kappa_1 <= 1 <=
    # kappa_2), so delta must be the middle singular values sigma_2..sigma_{n-1}
    # (for n = 3: the middle one).  n-2 equal values at the bottom or top of
    # the spectrum give cases V or IV: no solution.
    middle = sigma[1:n - 1]
    if not _rel_equal(middle[0], middle[-1], tol):
        if _rel_equal(sigma[0], sigma[n - 3], tol):
            return _none(problem, "no_real_intersection",
                         "case V: the n-2 smallest singular values are equal, so "
                         "kappa_1 < 1 and kappa_2 < 1 in (35)", dps, tol, **info)
        if _rel_equal(sigma[2], sigma[n - 1], tol):
            return _none(problem, "no_real_intersection",
                         "case IV: the n-2 largest singular values are equal, so "
                         "kappa_1 > 1 and kappa_2 > 1 in (35)", dps, tol, **info)
        return _none(problem, "multiplicity_fails",
                     "(19) needs n-2 equal singular values of L; sigma = "
                     + ", ".join(mp.nstr(s, 10) for s in sigma), dps, tol, **info)

    # (21)-(22): delta and lambda
    delta = mp.exp(mp.fsum(mp.log(s) for s in middle) / len(middle))
    lam = 1 / delta
    d1, d2 = sigma[0], sigma[-1]
    e1, e2 = Q[:, 0], Q[:, n - 1]      # rows of V: V e_k-th row = eigenvector k
    # (33): kappa_1 = delta^2 / delta_2^2, kappa_2 = delta^2 / delta_1^2
    k1, k2 = (delta / d2) ** 2, (delta / d1) ** 2
    info.update(lam=lam, kappa=(k1, k2))
    # (31): v = (eps delta^n Dtilde - I) w, Dtilde = diag(d1^2, d2^2) / delta^2
    g1 = eps * delta ** (n - 2) * d1 ** 2 - 1
    g2 = eps * delta ** (n - 2) * d2 ** 2 - 1

    cands = []
    if abs(k1 - 1) <= tol:
        # case I: w = psi (1, 0), v = psi (eps delta^{n-2} delta_1^2 - 1, 0)  (38)
        case = "I"
        for psi in (1, -1):
            U, t, p = _from_ab(problem, L, lam, eps, e1, e2, (psi * g1, 0), (psi, 0), n)
            cands.append(_candidate(problem, f"I psi={psi:+d}", U, t, p, tol))
    elif abs(k2 - 1) <= tol:
        # case II: indices 1 and 2 interchanged: w = psi (0, 1)
        case = "II"
        for psi in (1, -1):
            U, t, p = _from_ab(problem, L, lam, eps, e1, e2, (0, psi * g2), (0, psi), n)
            cands.append(_candidate(problem, f"II psi={psi:+d}", U, t, p, tol))
    else:
        # case VI (49): kappa_1 < 1 < kappa_2 by the ordering of sigma
        case = "VI"
        w1 = mp.sqrt((k2 - 1) / (k2 - k1))
        w2 = mp.sqrt((1 - k1) / (k2 - k1))
        v1, v2 = g1 * w1, g2 * w2
        for s1, s2 in ((1, 1), (1, -1), (-1, 1), (-1, -1)):      # (50)
            U, t, p = _from_ab(problem, L, lam, eps, e1, e2, (s1 * v1, s2 * v2), (s1 * w1, s2 * w2), n)
            cands.append(_candidate(problem, f"VI S=diag({s1:+d},{s2:+d})", U, t, p, tol))

    sols = [c.solution for c in cands if c.accepted]
    if not sols:
        return _none(problem, "no_positive_depths",
                     f"case {case}: none of the {len(cands)} candidates has all depths positive",
                     dps, tol, candidate_case=case, candidates=cands, **info)
    return Result(n, case, None, f"{len(sols)} of {len(cands)} candidates pass (40) and (1)",
                  sols, candidates=cands, dps=dps, tol=tol, **info)


# --------------------------------------------------------------------------
# The map entry point
# --------------------------------------------------------------------------

def decompose(L, x, y=None, dps: int = 60, tol=None) -> Result:
    """Decompose a given map: L (n x n, n >= 3, any non-zero scale, either
    sign, as a homography estimator returns it), the directions x (n x m,
    m >= 1, column i = x_i) and optionally their matches y (n x m).

    The sign of L is fixed by y: every y_i^T L x_i must have one sign (else
    reason inconsistent_signs); without y, L is taken to map each x_i to a
    positive multiple of y_i.  L is scaled to |det L| = 1, eps = sgn det, and
    (15)-(51) run as in ``solve`` with y_i replaced by L x_i (exactly parallel
    to the solutions' images): the depth checks of (40) and beta_i > 0 are made
    on all m points; beta_i is the projection of the image on y_i (on L x_i
    without y).  The answer is the one
    ``solve`` gives for n+1 points whose map is L.  Malformed input raises
    ProblemError; a singular L gives case none with reason singular_map."""
    if not isinstance(dps, int) or isinstance(dps, bool) or dps < 15:
        raise ProblemError(f"dps must be an integer >= 15, got {dps!r}")
    with mp.workdps(dps + GUARD_DIGITS):
        Lm = parse_matrix(L, "L")
        n = Lm.rows
        if Lm.cols != n:
            raise ProblemError(f"L is {n} x {Lm.cols}; it must be square")
        if n < 3:
            raise ProblemError(f"L is {n} x {n}: n = {n}, but problem (1) needs n >= 3")
        from .problem import _rows
        xr = _rows(x, "x")
        if len(xr) == n and all(len(r) == 0 for r in xr):
            return Result(n, "none", "bad_count", "x has no columns: at least one direction is needed", [],
                          dps=dps, tol=default_tol(dps) if tol is None else mp.mpf(tol))
        xm = parse_matrix(x, "x", rows=n)
        ym = None if y is None else parse_matrix(y, "y", rows=n, cols=xm.cols)
        tol = default_tol(dps) if tol is None else mp.mpf(tol)
        if not (tol > 0 and tol < 1):
            raise ProblemError(f"tol must be in (0, 1), got {tol}")
        m = xm.cols
        dummy = Problem(xm, xm)
        h = la.hadamard_ratio(Lm)
        if not h > tol:
            return _none(dummy, "singular_map", f"Hadamard ratio of L's columns {mp.nstr(h, 3)} <= tol",
                         dps, tol)
        for name, mat_ in (("x", xm), ("y", ym)):
            if mat_ is None:
                continue
            for i in range(m):
                if la.norm(mat_[:, i]) == 0:
                    return _none(dummy, "not_in_general_position", f"{name}_{i + 1} is the zero vector",
                                 dps, tol)
        s = 1
        if ym is not None:
            signs = []
            for i in range(m):
                Lx = Lm * xm[:, i]
                v = la.dot(ym[:, i], Lx)
                signs.append(0 if abs(v) <= tol * la.norm(Lx) * la.norm(ym[:, i]) else la.sign(v))
            if 0 in signs or len(set(signs)) != 1:
                return _none(dummy, "inconsistent_signs",
                             f"sgn y_i^T L x_i = {signs}: the matches do not fix one sign of L", dps, tol)
            s = signs[0]
        d = la.det(Lm)
        Ln = Lm * (s / abs(d) ** (mp.mpf(1) / n))
        eps = la.sign(la.det(Ln))
        # y_i replaced by L x_i, scaled by y_i^T y_i / y_i^T L x_i > 0 when y is
        # given: then beta_i is the projection of the image on y_i, as in the
        # float backends, and equals solve's beta_i for exact data
        yv = Ln * xm
        if ym is not None:
            for i in range(m):
                yv[:, i] = yv[:, i] * (la.dot(ym[:, i], ym[:, i]) / la.dot(ym[:, i], yv[:, i]))
        return _from_L(Problem(xm, yv), Ln, eps, dps, tol)
