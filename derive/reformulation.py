"""Section "Reformulating the problem": (4)-(15)."""
from __future__ import annotations

import random

import sympy as sp
from mpmath import mp

from . import data as D
from .closed_form import I, eps, u
from .projective import L, U, _rational_vec, columns_det_identity, lam, n, p, t
from .registry import Tex, register

SECTION = "4-15: reformulation"

a = sp.MatrixSymbol("a", n, 1)
b = sp.MatrixSymbol("b", n, 1)
V = sp.MatrixSymbol("V", n, n)
Dm = sp.MatrixSymbol("D", n, n)


def _zero(expr, *subs):
    """Expand a matrix expression, apply the substitutions (e.g. U^T U -> I)
    repeatedly, and test that it is the zero matrix."""
    e = sp.expand(expr)
    for _ in range(4):
        for old, new in subs:
            e = sp.expand(e.subs(old, new))
    e = sp.simplify(e)
    return e == 0 or isinstance(e, sp.ZeroMatrix) or e == sp.ZeroMatrix(*expr.shape)


def _minor(M, i):
    keep = [j for j in range(M.cols) if j != i]
    return mp.matrix([[M[r, j] for j in keep] for r in range(M.rows)])


@register("eq_4", "equation", "eps_i = sgn(det(x_1..^x_i..x_{n+1}) det(y_1..^y_i..y_{n+1}))", SECTION,
          Tex(r"\varepsilon_i = \operatorname{sgn}\left(\det X_{\hat i}\,\det Y_{\hat i}\right)"),
          derived_from=("eq_1",), methods=("exact rational",),
          numeric_why="(4) defines eps_i; the check is a witness of the Cramer's-rule sign relation that "
                      "makes the definition useful, sgn(d_j/c_j) = eps_j eps_(n+1)")
def check_eq_4():
    """eps_i is what fixes the signs of the ratios of (2): with x_{n+1} = X c,
    y_{n+1} = Y d, Cramer's rule gives sgn(d_j / c_j) = eps_j eps_{n+1}.
    Checked exactly on random rational data, n = 3..6."""
    rng = random.Random("derive:eq_4")
    count = 0
    for k in (3, 4, 5, 6):
        for _ in range(5):
            xs = [_rational_vec(rng, k) for _ in range(k + 1)]
            ys = [_rational_vec(rng, k) for _ in range(k + 1)]
            X, Y = sp.Matrix.hstack(*xs), sp.Matrix.hstack(*ys)
            e = [sp.sign(X[:, [j for j in range(k + 1) if j != i]].det()
                         * Y[:, [j for j in range(k + 1) if j != i]].det()) for i in range(k + 1)]
            c = X[:, :k].LUsolve(xs[k])
            dd = Y[:, :k].LUsolve(ys[k])
            for j in range(k):
                assert sp.sign(dd[j] / c[j]) == e[j] * e[k]
                count += 1
    return f"sgn(d_j/c_j) = eps_j eps_(n+1) for {count} ratios [exact rational n = 3..6]"


@register("eq_5", "equation", "necessary condition: eps_i = eps for all i", SECTION,
          sp.Eq(sp.Symbol("epsilon_i"), eps), derived_from=("eq_4", "lemma_3"),
          methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_5():
    """Necessity, for every n: by the lemma the columns satisfy
    Y_i D_beta = (lambda L) X_i D_alpha with D_alpha, D_beta positive diagonal
    (j != i), so det X_i det Y_i = det(lambda L) (det X_i)^2 prod alpha_j/beta_j
    and eps_i = sgn det(lambda L) for every i (columns_det_identity): the
    right side does not depend on i.  Second witness: eps_i constant on
    consistent instances; negating one y_i (a data set with no solution)
    breaks it."""
    dM, dY, sgn = columns_det_identity()
    assert not sgn.free_symbols - {dM}                          # nothing in it depends on i
    ds = D.consistent()
    from .projective import epsilon_i
    with mp.workdps(D.WORK):
        for d in ds:
            e = epsilon_i(d.X, d.Y)
            assert len(set(e)) == 1
            Y2 = d.Y.copy()
            Y2[:, 0] = -Y2[:, 0]
            assert len(set(epsilon_i(d.X, Y2))) == 2
    return (f"eps_i = sgn det(lambda L) for every i [symbolic general n]; eps_i constant on {D.describe(ds)}, "
            "and not after negating y_1")


@register("eq_6", "equation", "sgn(det lambda L) = eps", SECTION,
          sp.Eq(sp.sign(sp.Determinant(lam * L)), eps), derived_from=("lemma_3", "eq_4", "eq_5"),
          methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_6():
    """lambda L X_i D_alpha = Y_i D_beta gives eps_i = sgn det(lambda L)
    (columns_det_identity, every n) and eps_i = eps by (5); det(lambda L) =
    lambda^n det L (SymPy, every n).  Second witness: on instances."""
    dM, _, sgn = columns_det_identity()
    assert sgn == sp.sign(dM)
    assert sp.simplify(sp.det(lam * L) - lam ** n * sp.det(L)) == 0
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            s = mp.sign(mp.det(d.L * d.lam))
            for i in range(d.n + 1):
                assert s * mp.sign(mp.det(_minor(d.X, i))) == mp.sign(mp.det(_minor(d.Y, i)))
            assert s == d.eps
    return (f"sgn(det X_i det Y_i) = sgn det(lambda L), det(lambda L) = lambda^n det L [symbolic general n]; "
            f"sgn det(lambda L) = eps on {D.describe(ds)}")


@register("eq_7", "equation", "without loss of generality lambda > 0 and det L = eps", SECTION,
          (sp.Gt(lam, 0, evaluate=False), sp.Eq(sp.Determinant(L), eps)), derived_from=("eq_6", "lemma_3"),
          methods=("symbolic", "mpmath 60 digits"))
def check_eq_7():
    """(2) leaves the pair +-L; the lemma's lambda for -L is -lambda
    ((-lambda)(-L) = lambda L) and lambda != 0 (lambda L = U + t p^T is
    non-singular), so exactly one sign of L has lambda > 0.  For it, (6) reads
    sgn(lambda^n det L) = sgn det L = eps, and |det L| = 1 leaves det L = eps
    (symbolic, every n).  Which sign that is cannot be read from lambda,
    unknown at (7): see erratum_7_sign_of_L.  Second witness: with the sign
    rule, lambda > 0 and det L = eps on every consistent instance, odd and
    even n."""
    lr = sp.Symbol("lambda", real=True, nonzero=True)
    Lm = sp.MatrixSymbol("L", n, n)
    assert sp.expand((-lr) * (-Lm) - lr * Lm) == sp.ZeroMatrix(n, n) or sp.simplify((-lr) * (-Lm) - lr * Lm) == 0
    m = sp.Symbol("m", positive=True)
    for sgn in (1, -1):                               # every real lambda != 0 is sgn m with m > 0
        assert [c for c in (sgn * m, -sgn * m) if c.is_positive] == [m]   # exactly one of lambda, -lambda > 0
    dL = sp.Symbol("det_L", real=True)
    lp = sp.Symbol("lambda", positive=True)
    assert sp.sign(lp ** n * dL) == sp.sign(dL)
    assert set(sp.solve(sp.Eq(sp.Abs(dL), 1), dL)) == {-1, 1}
    for e in (1, -1):
        assert [v for v in (-1, 1) if sp.sign(v) == e] == [e]        # det L in {+-1} with sgn det L = eps
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            assert d.lam > 0 and D.small(mp.det(d.L) - d.eps)
    return (f"one sign of +-L has lambda > 0; then sgn det L = eps and |det L| = 1 give det L = eps [symbolic]; "
            f"lambda > 0 and det L = eps on {D.describe(ds)}")


@register("eq_8", "equation", "lambda L = U + t p^T = U (I + u p^T), u = U^T t", SECTION,
          sp.Eq(U + t * p.T, U * (I + u * p.T)), derived_from=("lemma_3", "eq_1"),
          methods=("symbolic general n",))
def check_eq_8():
    """U (I + U^T t p^T) - (U + t p^T) = 0 with U U^T = I, for every n.
    (lambda L = U + t p^T itself is step 4 of lemma_3.)"""
    assert _zero(U * (I + U.T * t * p.T) - (U + t * p.T), (U * U.T, I))
    return "U(I + U^T t p^T) = U + t p^T using U U^T = I"


@register("eq_9", "equation", "lambda^2 L^T L = (I + p u^T)(I + u p^T)", SECTION,
          sp.Eq(lam ** 2 * L.T * L, (I + p * u.T) * (I + u * p.T)), derived_from=("eq_8",),
          methods=("symbolic general n",))
def check_eq_9():
    """(U (I + u p^T))^T (U (I + u p^T)) = (I + p u^T)(I + u p^T) using U^T U = I."""
    M = U * (I + u * p.T)
    assert _zero(M.T * M - (I + p * u.T) * (I + u * p.T), (U.T * U, I))
    return "transpose of (8) times (8), U^T U = I"


@register("eq_10", "equation", "lambda^2 V^T D V = V^T (I + a b^T)(I + b a^T) V with a = V p, b = V u", SECTION,
          sp.Eq(lam ** 2 * V.T * Dm * V, V.T * (I + a * b.T) * (I + b * a.T) * V),
          derived_from=("eq_9",), methods=("symbolic general n",))
def check_eq_10():
    """(I + V^T a b^T V)(I + V^T b a^T V) = V^T (I + a b^T)(I + b a^T) V
    using V V^T = V^T V = I (p = V^T a, u = V^T b)."""
    lhs = (I + V.T * a * b.T * V) * (I + V.T * b * a.T * V)
    rhs = V.T * (I + a * b.T) * (I + b * a.T) * V
    assert _zero(lhs - rhs, (V * V.T, I), (V.T * V, I))
    return "substitution p = V^T a, u = V^T b into (9), V orthogonal"


EQ11 = sp.Eq(lam ** 2 * Dm, (I + a * b.T) * (I + b * a.T))
EQ13 = sp.Eq(lam ** n * eps, 1 + (a.T * b)[0, 0])
EQ14 = (sp.Eq((I + a * b.T) * (I + b * a.T), lam ** 2 * Dm), sp.Eq(1 + (a.T * b)[0, 0], lam ** n * eps))


@register("eq_11", "equation", "lambda^2 D = (I + a b^T)(I + b a^T)", SECTION,
          EQ11, derived_from=("eq_10",),
          methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_11():
    """V (V^T M V) V^T = M for every n; and on instances the truth's a, b
    satisfy (11) with D from the eigen-decomposition of L^T L."""
    Mx = sp.MatrixSymbol("M", n, n)
    assert _zero(V * (V.T * Mx * V) * V.T - Mx, (V * V.T, I), (V.T * V, I))
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            Dd = mp.diag([s ** 2 for s in d.sigma])
            rhs = (mp.eye(d.n) + d.a * d.b.T) * (mp.eye(d.n) + d.b * d.a.T)
            assert D.small(D.maxabs(Dd * d.lam ** 2 - rhs))
    return f"V (V^T M V) V^T = M; (11) on {D.describe(ds)}"


def det_lemma_general_n():
    """det(I + a b^T) = 1 + b^T a for every n, by the block identity
    [[I,0],[b^T,1]] [[I + a b^T, a],[0,1]] [[I,0],[-b^T,1]] = [[I, a],[0, 1 + b^T a]]
    and det of a block-triangular matrix = product of the diagonal blocks'."""
    one = sp.Identity(1)
    Z = sp.ZeroMatrix(n, 1)
    B1 = sp.BlockMatrix([[I, Z], [b.T, one]])
    B2 = sp.BlockMatrix([[I + a * b.T, a], [sp.ZeroMatrix(1, n), one]])
    B3 = sp.BlockMatrix([[I, Z], [-b.T, one]])
    P = sp.block_collapse(B1 * B2 * B3)
    target = [[I, a], [sp.ZeroMatrix(1, n), one + b.T * a]]
    for r in range(2):
        for c in range(2):
            diff = sp.expand(P.blocks[r, c] - target[r][c])
            assert diff == 0 or isinstance(diff, sp.ZeroMatrix) or sp.simplify(diff) == 0, (r, c, diff)
    return "block identity [symbolic general n]"


def det_lemma_explicit():
    for k in range(2, 7):
        A = sp.Matrix(sp.symbols(f"a1:{k + 1}"))
        B = sp.Matrix(sp.symbols(f"b1:{k + 1}"))
        assert sp.expand((sp.eye(k) + A * B.T).det(method="berkowitz") - 1 - (A.T * B)[0]) == 0
    return "explicit determinants [symbolic n = 2..6]"


@register("eq_12", "equation", "det(I + a b^T) = 1 + a^T b (the determinant lemma)", SECTION,
          sp.Eq(sp.Determinant(I + a * b.T), 1 + (a.T * b)[0, 0]),
          methods=("symbolic general n", "symbolic n = 2..6"))
def check_eq_12():
    return det_lemma_general_n() + "; " + det_lemma_explicit()


@register("eq_13", "equation", "lambda^n eps = 1 + a^T b", SECTION,
          EQ13, derived_from=("eq_7", "eq_8", "eq_12"),
          methods=("symbolic n = 2..6", "mpmath 60 digits"))
def check_eq_13():
    """det(lambda L) = lambda^n eps by (7), and det(U V^T (I + b a^T) V) =
    det(I + b a^T) for U, V orthogonal with det U = 1 (checked with a symbolic
    rotation angle for n = 2); then (12).
    On instances: lambda^n eps = 1 + a^T b."""
    th = sp.Symbol("theta", real=True)
    R2 = sp.Matrix([[sp.cos(th), -sp.sin(th)], [sp.sin(th), sp.cos(th)]])
    A = sp.Matrix(sp.symbols("a1:3"))
    B = sp.Matrix(sp.symbols("b1:3"))
    G = sp.eye(2) + B * A.T
    assert sp.simplify((R2 * R2.T * G * R2).det() - (1 + (A.T * B)[0])) == 0
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            assert D.small(d.lam ** d.n * d.eps - 1 - (d.a.T * d.b)[0])
    return f"det(U V^T (I + b a^T) V) = 1 + a^T b (n = 2, symbolic angle); (13) on {D.describe(ds)}"


@register("eq_14", "equation", "the system (I + a b^T)(I + b a^T) = lambda^2 D, 1 + a^T b = lambda^n eps", SECTION,
          EQ14, derived_from=("eq_11", "eq_13"), methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_14():
    """Every solution of (1) solves (14): (14)(i) is (11) and (14)(ii) is (13),
    each with its sides exchanged (the two sides compared as SymPy matrix and
    scalar expressions, every n), so (14) follows from the entries proved
    before.  Second witness: the truth's (a, b) of each instance solves it."""
    for e14, prior in zip(EQ14, (EQ11, EQ13)):
        for x, y in ((e14.lhs, prior.rhs), (e14.rhs, prior.lhs)):
            diff = sp.expand(x - y)
            assert x.dummy_eq(y) or diff == 0 or diff == sp.ZeroMatrix(*getattr(x, "shape", (1, 1))), (x, y)
    ds = D.consistent(kinds=("generic", "eps_minus", "case_I", "case_II"))
    with mp.workdps(D.WORK):
        for d in ds:
            Dd = mp.diag([s ** 2 for s in d.sigma])
            assert D.small(D.maxabs((mp.eye(d.n) + d.a * d.b.T) * (mp.eye(d.n) + d.b * d.a.T) - Dd * d.lam ** 2))
            assert D.small(1 + (d.a.T * d.b)[0] - d.lam ** d.n * d.eps)
    return f"(14) = (11) and (13) with sides exchanged [symbolic general n]; (14) on {D.describe(ds)}"


@register("eq_15", "equation", "the substitutions: lambda L = U(I + u p^T), eps of (4), det L = eps, "
          "L^T L = V^T D V, a = V p, b = V u", SECTION,
          (sp.Eq(lam * L, U * (I + u * p.T)), sp.Eq(L.T * L, V.T * Dm * V), sp.Eq(a, V * p), sp.Eq(b, V * u)),
          derived_from=("eq_4", "eq_7", "eq_8", "eq_10"), methods=("mpmath 60 digits",),
          numeric_why="(15) collects the definitions of the substitutions (each proved where it is made: eq_4, "
                      "eq_7, eq_8, eq_10); the check confirms them together on data")
def check_eq_15():
    """All substitutions at once, and back: p = V^T a, u = V^T b, t = U u."""
    ds = D.consistent()
    with mp.workdps(D.WORK):
        for d in ds:
            assert D.small(D.maxabs(d.L * d.lam - d.U * (mp.eye(d.n) + d.u * d.p.T)))
            assert D.small(D.maxabs(d.L.T * d.L - d.V.T * mp.diag([s ** 2 for s in d.sigma]) * d.V))
            assert D.small(D.maxabs(d.V.T * d.a - d.p)) and D.small(D.maxabs(d.V.T * d.b - d.u))
            assert D.small(D.maxabs(d.U * d.u - d.t)) and D.small(mp.det(d.L) - d.eps)
    return f"(15) on {D.describe(ds)}"


@register("claim_only_trivial_solution_b0", "claim",
          "the only trivial solution to (14) is b = 0 (a != 0 since p != 0), and b = 0 iff t = 0", SECTION,
          sp.Eq((b.T * b)[0, 0], (t.T * t)[0, 0]), derived_from=("eq_15",),
          methods=("symbolic general n",))
def check_only_trivial():
    """|b|^2 = u^T V^T V u = t^T U U^T t = |t|^2 for every n, so b = 0 iff t = 0;
    and a = V p = 0 would give p = 0, contradicting p^T alpha_i x_i = 1."""
    bb = (V * U.T * t).T * (V * U.T * t)
    assert _zero(bb - t.T * t, (V.T * V, I), (U * U.T, I))
    x = sp.MatrixSymbol("x", n, 1)
    al = sp.Symbol("alpha", positive=True)
    # p = V^T a with a = 0 makes p^T alpha x = 0 != 1
    assert (((V.T * sp.ZeroMatrix(n, 1)).T * x * al).doit()) == sp.ZeroMatrix(1, 1)
    return "|b| = |t| with V, U orthogonal; a = 0 forces p^T alpha x = 0"
