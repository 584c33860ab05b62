"""Section "Mathematical formulation" and "Reformulating the problem", part 1:
problem (1), the projective map (2) and the lemma (3) with its proof.

The appendix with the paper's proof of the lemma is not in the text; the
proof here is:

  step 1  (U + t p^T)(alpha_i x_i) = U alpha_i x_i + t = beta_i y_i      [(1)(i),(ii)]
  step 2  M = U + t p^T = U (I + u p^T) has det M = 1 + p^T u            [(12)]
  step 3  M is non-singular: Y_i D_beta = M X_i D_alpha (the columns
          beta_j y_j = M alpha_j x_j, j != i) gives det Y_i prod beta_j =
          det M det X_i prod alpha_j, so det M = 0 would make every n of the
          y_i dependent, against (1)
  step 4  so M is a non-singular map with M x_i in [y_i]; by the
          uniqueness in (2), M = lambda L, and lambda is unique since
          L x_1 != 0; with L x_i = mu_i y_i, mu_i > 0 (the sign rule),
          lambda mu_i alpha_i = beta_i gives lambda > 0.
          Hence lambda L alpha_i x_i = beta_i y_i.

``columns_det_identity`` is the determinant identity behind step 3, (5),
(6) and the general position of the new points, proved for every n with
matrix symbols (det is multiplicative, det(c A) = c^n det A).
"""
from __future__ import annotations

import random
from fractions import Fraction

import sympy as sp
from mpmath import mp

from . import data as D
from .closed_form import L, lam, n, p
from .registry import Tex, register

SECTION = "1-3: problem, projective map, lemma"

U = sp.MatrixSymbol("U", n, n)
t = sp.MatrixSymbol("t", n, 1)
x_i = sp.MatrixSymbol("x_i", n, 1)
y_i = sp.MatrixSymbol("y_i", n, 1)
alpha_i, beta_i = sp.symbols("alpha_i beta_i", positive=True)


# --------------------------------------------------------------------------
# helpers used by the checks and by derive.data
# --------------------------------------------------------------------------

def epsilon_i(X, Y):
    """(4) on mpmath data: eps_i = sgn det(x_1..^x_i..) det(y_1..^y_i..)."""
    m = X.cols
    out = []
    for i in range(m):
        keep = [j for j in range(m) if j != i]
        dx = mp.det(mp.matrix([[X[r, j] for j in keep] for r in range(X.rows)]))
        dy = mp.det(mp.matrix([[Y[r, j] for j in keep] for r in range(Y.rows)]))
        out.append(1 if dx * dy > 0 else -1)
    return out


def projective_map(X, Y):
    """(2): L = mu Y diag(d_j / c_j) X^{-1} with x_{n+1} = X c, y_{n+1} = Y d,
    |det L| = 1 and mu > 0 (the sign rule of erratum_7_sign_of_L)."""
    k = X.rows
    Xn = X[:, 0:k]
    Yn = Y[:, 0:k]
    c = mp.lu_solve(Xn, X[:, k])
    d = mp.lu_solve(Yn, Y[:, k])
    L0 = Yn * mp.diag([d[j] / c[j] for j in range(k)]) * mp.inverse(Xn)
    return L0 / abs(mp.det(L0)) ** (mp.one / k)


def _rational_rotation(rng, k):
    """An exactly orthogonal rational matrix with det 1: the Cayley transform
    (I - K)(I + K)^{-1} of a random skew-symmetric rational K."""
    K = sp.zeros(k, k)
    for r in range(k):
        for c in range(r + 1, k):
            v = sp.Rational(rng.randint(-9, 9), rng.randint(1, 9))
            K[r, c], K[c, r] = v, -v
    return (sp.eye(k) - K) * (sp.eye(k) + K).inv()


def _rational_vec(rng, k):
    return sp.Matrix([sp.Rational(rng.randint(-20, 20), rng.randint(1, 7)) for _ in range(k)])


def _map_system(xs, ys):
    """The homogeneous linear system L x_i = mu_i y_i in (vec L, mu_1..mu_m)."""
    k = xs[0].rows
    m = len(xs)
    rows = []
    for i, (xv, yv) in enumerate(zip(xs, ys)):
        for a in range(k):
            row = [0] * (k * k + m)
            for b in range(k):
                row[a * k + b] = xv[b]
            row[k * k + i] = -yv[a]
            rows.append(row)
    return sp.Matrix(rows)


def columns_det_identity():
    """For every n: if Y D_beta = M X D_alpha (columns beta_j y_j = M alpha_j x_j)
    with D_alpha, D_beta diagonal and positive, then
        det X det Y = det M (det X)^2 det D_alpha / det D_beta,
    whose sign is sgn det M whenever det X != 0.  Returns the simplified
    sign (a SymPy expression in the symbol det M)."""
    X = sp.MatrixSymbol("X", n, n)
    M = sp.MatrixSymbol("M", n, n)
    Da = sp.MatrixSymbol("D_alpha", n, n)
    Db = sp.MatrixSymbol("D_beta", n, n)
    Ymat = M * X * Da * Db.I
    dA, dB = sp.symbols("det_D_alpha det_D_beta", positive=True)
    dX = sp.Symbol("det_X", real=True, nonzero=True)
    dM = sp.Symbol("det_M", real=True)
    sub = {sp.det(Da): dA, sp.Determinant(Db.I): 1 / dB, sp.det(Db.I): 1 / dB, sp.det(X): dX, sp.det(M): dM}
    dY = sp.det(Ymat).subs(sub)
    assert sp.simplify(dY - dM * dX * dA / dB) == 0, dY
    prod = sp.expand(dX * dY)
    assert sp.simplify(prod - dM * dX ** 2 * dA / dB) == 0
    sgn = sp.simplify(sp.sign(prod))
    assert sgn == sp.sign(dM), sgn
    return dM, dY, sgn


# --------------------------------------------------------------------------
# (1)
# --------------------------------------------------------------------------

@register("eq_1", "equation", "problem (1): U a_i x_i + t = b_i y_i, p^T a_i x_i = 1, a_i, b_i > 0, U in SO(n)",
          SECTION, (sp.Eq(U * x_i * alpha_i + t, beta_i * y_i), sp.Eq((p.T * x_i * alpha_i)[0, 0], 1)),
          methods=("mpmath 60 digits",),
          numeric_why="(1) is the definition of the problem; the data check only confirms that the seeded "
                      "scenes every data check uses are instances of it")
def check_eq_1():
    """The seeded scenes used by every data check satisfy (1) (they are built
    from a motion, not from a solver), with x_i and y_i in general position."""
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            assert D.small(D.maxabs(d.U.T * d.U - mp.eye(d.n))) and D.small(mp.det(d.U) - 1)
            for i in range(d.n + 1):
                xi, yi = d.X[:, i], d.Y[:, i]
                assert d.alpha[i] > 0 and d.beta[i] > 0
                assert D.small(D.maxabs(d.U * xi * d.alpha[i] + d.t - yi * d.beta[i]))
                assert D.small((d.p.T * xi)[0] * d.alpha[i] - 1)
    return f"(1) holds for the ground truth of {D.describe(ds)}"


@register("claim_isometry_proper", "claim",
          "(1) asks det U = 1 although the paper moves the plane by an 'isometry': no loss, since an improper "
          "isometry agrees on pi_x with a proper one (compose with the reflection in pi_x)", SECTION,
          Tex(r"R z = z - 2\,\frac{p^T z - 1}{p^T p}\,p:\ R|_{\pi_x} = \mathrm{id},\ "
              r"\det\left(I - 2\frac{p p^T}{p^T p}\right) = -1"),
          derived_from=("eq_1", "eq_12"), methods=("symbolic general n",))
def check_isometry_proper():
    """The reflection R in pi_x = {p^T z = 1} fixes every point of pi_x (rank-one
    algebra, every n) and its linear part I - 2 p p^T/|p|^2 has determinant
    1 - 2 = -1 (eq_12); so for an isometry S = (U', t') with det U' = -1,
    S o R has linear part U' (I - 2 p p^T/|p|^2) of determinant 1 and moves
    every point of the plane as S does."""
    from .algebra import Gram
    g = Gram(["p", "z"], {("p", "z"): 1})
    P, Z = g.vec("p"), g.vec("z")
    Rz = Z - P * (2 * (g.dot("p", "z") - 1) / g.dot("p", "p"))
    assert (Rz - Z).is_zero()
    g2 = Gram(["p", "z"])
    P2, Z2 = g2.vec("p"), g2.vec("z")
    assert not (Z2 - P2 * (2 * (g2.dot("p", "z") - 1) / g2.dot("p", "p")) - Z2).is_zero()   # off the plane it moves
    pp = sp.Symbol("pp", positive=True)
    det_R = sp.simplify(1 + (-2 / pp) * pp)                           # det(I + a b^T) = 1 + b^T a, a = -2p/|p|^2
    assert det_R == -1
    det_U_improper = sp.Integer(-1)
    assert det_U_improper * det_R == 1                                # S o R is proper
    return "R fixes pi_x, det of its linear part -1, det U'(I - 2pp^T/|p|^2) = 1 [symbolic general n]"


@register("claim_general_position_preserved", "claim",
          "the new points beta_i y_i are in general position when the old ones are",
          SECTION, Tex(r"\det Y_{\hat i} = \det(U + t p^T)\,\det X_{\hat i} \prod_{j \ne i} \alpha_j / \beta_j"),
          derived_from=("eq_1", "eq_12"), methods=("symbolic general n", "mpmath 60 digits"))
def check_general_position_preserved():
    """Y_i D_beta = (U + t p^T) X_i D_alpha, so det Y_i = det(U + t p^T) det X_i
    prod alpha_j / beta_j (columns_det_identity, every n), and
    det(U + t p^T) = 1 + p^T u (eq_12) is non-zero because pi_y does not
    contain the origin: z = U x + t with p^T x = 1 satisfies
    (U p)^T z = 1 + p^T u (U^T U = I), so 0 in pi_y iff 1 + p^T u = 0.
    Second witness: the identity on seeded instances."""
    dM, dY, _ = columns_det_identity()
    assert sp.simplify(dY / dM).is_nonzero                  # det Y_i = 0 iff det M = 0 (det X_i != 0)
    xx = sp.MatrixSymbol("x", n, 1)
    z = U * xx + t
    lhs = sp.expand((U * p).T * z)
    want = sp.expand(p.T * xx + p.T * U.T * t)
    assert sp.simplify(sp.expand(lhs.subs(U.T * U, sp.Identity(n))) - want) == sp.ZeroMatrix(1, 1) or \
        sp.expand(lhs.subs(U.T * U, sp.Identity(n)) - want) == sp.ZeroMatrix(1, 1)
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            M = d.U + d.t * d.p.T
            dM = mp.det(M)
            assert D.small(dM - (1 + (d.p.T * d.u)[0])) and abs(dM) > mp.mpf("0.01")
            for i in range(d.n + 1):
                keep = [j for j in range(d.n + 1) if j != i]
                Xi = mp.matrix([[d.X[r, j] for j in keep] for r in range(d.n)])
                Yi = mp.matrix([[d.Y[r, j] for j in keep] for r in range(d.n)])
                ratio = mp.fprod(d.alpha[j] / d.beta[j] for j in keep)
                assert D.small((mp.det(Yi) - dM * mp.det(Xi) * ratio) / mp.det(Yi))
    return ("det Y_i = det M det X_i prod alpha/beta [symbolic general n]; (Up)^T (Ux + t) = p^T x + p^T u, "
            f"so 0 not in pi_y iff 1 + p^T u != 0; numeric witness on {D.describe(ds)}")


# --------------------------------------------------------------------------
# (2)
# --------------------------------------------------------------------------

@register("eq_2", "equation",
          "there is a unique pair +-L of non-singular maps with |det L| = 1 and L x_i in [y_i]; "
          "n points do not determine it, n+2 overdetermine it",
          SECTION, sp.Eq(L, sp.Symbol("mu") * sp.MatrixSymbol("Y", n, n)
                         * sp.MatrixSymbol(r"\operatorname{diag}(d_j/c_j)", n, n)
                         * sp.MatrixSymbol("X", n, n) ** -1),
          derived_from=("eq_1",), methods=("exact rational",),
          numeric_why="(2) is the fundamental theorem of projective geometry (cited by the paper, [1]), an "
                      "existence and uniqueness statement; the exact null-space dimensions on random "
                      "rational data are a witness of it, not a proof")
def check_eq_2():
    """On random rational data in general position, for n = 3..6: the
    linear system L x_i = mu_i y_i (i = 1..n+1) has a 1-dimensional null
    space (L unique up to scale, so +-L after |det L| = 1), spanned by the
    formula L = Y diag(d/c) X^{-1}; with n points the null space is larger;
    with n+2 points (an extra random one) it is {0}."""
    rng = random.Random("derive:eq_2")
    dims = []
    for k in (3, 4, 5, 6):
        xs = [_rational_vec(rng, k) for _ in range(k + 2)]
        ys = [_rational_vec(rng, k) for _ in range(k + 2)]
        ns_full = _map_system(xs[:k + 1], ys[:k + 1]).nullspace()
        assert len(ns_full) == 1, f"n={k}: null space of dimension {len(ns_full)}"
        Xn = sp.Matrix.hstack(*xs[:k])
        Yn = sp.Matrix.hstack(*ys[:k])
        c = Xn.LUsolve(xs[k])
        dd = Yn.LUsolve(ys[k])
        Lf = Yn * sp.diag(*[dd[j] / c[j] for j in range(k)]) * Xn.inv()
        for i in range(k + 1):
            img = Lf * xs[i]
            assert sp.Matrix.hstack(img, ys[i]).rank() == 1          # L x_i in [y_i]
        vecL = ns_full[0][:k * k]
        ratio = [vecL[a * k + b] / Lf[a, b] for a in range(k) for b in range(k) if Lf[a, b] != 0]
        assert len(set(ratio)) == 1                                 # the null vector is the formula
        assert Lf.det() != 0
        fewer = _map_system(xs[:k], ys[:k]).nullspace()
        more = _map_system(xs[:k + 2], ys[:k + 2]).nullspace()
        assert len(fewer) > 1 and len(more) == 0
        dims.append(f"n={k}: {len(fewer)}/1/0")
    return "null-space dimensions with n / n+1 / n+2 points: " + ", ".join(dims)


# --------------------------------------------------------------------------
# Lemma (3)
# --------------------------------------------------------------------------

def lemma_step_1():
    """(U + t p^T)(alpha x) - (U alpha x + t (p^T alpha x)) = 0 for every n."""
    lhs = (U + t * p.T) * x_i * alpha_i
    rhs = U * x_i * alpha_i + t * (p.T * x_i * alpha_i)
    assert sp.expand(lhs - rhs) == sp.ZeroMatrix(n, 1) or sp.simplify(sp.expand(lhs - rhs)) == 0
    return "step 1: (U + t p^T) alpha_i x_i = U alpha_i x_i + t p^T alpha_i x_i = beta_i y_i [symbolic general n]"


def lemma_step_2():
    """det(U + t p^T) = det U det(I + u p^T) = 1 + p^T u with fully symbolic
    u, p for n = 2..6 (the factor det U = 1)."""
    for k in range(2, 7):
        uu = sp.Matrix(sp.symbols(f"u1:{k + 1}"))
        pp = sp.Matrix(sp.symbols(f"p1:{k + 1}"))
        dd = (sp.eye(k) + uu * pp.T).det(method="berkowitz")
        assert sp.expand(dd - 1 - (pp.T * uu)[0]) == 0
    return "step 2: det(I + u p^T) = 1 + p^T u [symbolic n = 2..6]"


def lemma_step_3():
    """If det M = 0 every n of the y_i are dependent: det Y_i prod beta_j =
    det M det X_i prod alpha_j (columns_det_identity, every n).  Second
    witness: with 1 + p^T u = 0 (exact rationals, n = 3..6) every n x n minor
    of the images vanishes."""
    dM, dY, _ = columns_det_identity()
    assert sp.simplify(dY.subs(dM, 0)) == 0
    rng = random.Random("derive:lemma_3")
    for k in (3, 4, 5, 6):
        Ur = _rational_rotation(rng, k)
        pr = _rational_vec(rng, k)
        while pr.norm() == 0:
            pr = _rational_vec(rng, k)
        # u with p^T u = -1
        ur = _rational_vec(rng, k)
        ur = ur - pr * ((pr.T * ur)[0] + 1) / (pr.T * pr)[0]
        assert (pr.T * ur)[0] == -1
        assert Ur.T * Ur == sp.eye(k) and Ur.det() == 1
        M = Ur * (sp.eye(k) + ur * pr.T)
        assert M.det() == 0
        ys = [M * _rational_vec(rng, k) for _ in range(k + 1)]
        for i in range(k + 1):
            assert sp.Matrix.hstack(*[ys[j] for j in range(k + 1) if j != i]).det() == 0
    return ("step 3: det Y_i = det M det X_i prod alpha/beta, so det M = 0 forces every n x n minor of the y_i "
            "to vanish [symbolic general n; exact rational n = 3..6]")


def lemma_step_4():
    """By the uniqueness in (2), M = lambda L; then M alpha_i x_i = beta_i y_i and
    L x_i = mu_i y_i (mu_i > 0, the sign rule) give lambda mu_i alpha_i = beta_i,
    so lambda = beta_i / (mu_i alpha_i) > 0 (symbolic, positive symbols).
    Second witness: on consistent instances M = lambda L with lambda > 0."""
    mu = sp.Symbol("mu_i", positive=True)
    lam_sol = sp.solve(sp.Eq(lam * mu * alpha_i, beta_i), lam)
    assert len(lam_sol) == 1 and lam_sol[0].is_positive
    lam_free = sp.Symbol("lambda", real=True)
    assert sp.solve(sp.Eq(lam_free * mu * alpha_i, beta_i), lam_free)[0].is_positive
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            M = d.U + d.t * d.p.T
            assert D.small(D.maxabs(M - d.L * d.lam)) and d.lam > 0
            for i in range(d.n + 1):
                xi, yi = d.X[:, i], d.Y[:, i]
                assert D.small(D.maxabs(d.L * xi * (d.lam * d.alpha[i]) - yi * d.beta[i]))
    return ("step 4: lambda mu_i alpha_i = beta_i forces lambda > 0 [symbolic]; U + t p^T = lambda L, "
            f"lambda L alpha_i x_i = beta_i y_i [mpmath, {D.describe(ds)}]")


LEMMA_STEPS = (lemma_step_1, lemma_step_2, lemma_step_3, lemma_step_4)


@register("lemma_3", "lemma", "lemma (3): lambda L alpha_i x_i = beta_i y_i for a unique lambda",
          SECTION, sp.Eq(lam * L * x_i * alpha_i, beta_i * y_i), derived_from=("eq_1", "eq_2", "eq_12"),
          methods=("symbolic general n", "symbolic n = 2..6", "exact rational", "mpmath 60 digits"))
def check_lemma_3():
    """The proof, step by step (see the module docstring)."""
    return "; ".join(step() for step in LEMMA_STEPS)
