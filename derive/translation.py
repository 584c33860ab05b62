"""Section "The case of non-zero translation": (17)-(35).

The 2-dimensional algebra uses the scalar symbols below, with n a symbolic
positive integer: every identity here holds for all n at once.  epsilon is
+-1; identities that need epsilon^2 = 1 are checked for both values.
"""
from __future__ import annotations

import sympy as sp
from mpmath import mp

from . import data as D
from .algebra import Gram
from .closed_form import G1, G2, KAPPA1, KAPPA2, delta, delta1, delta2, k1, k2
from .reformulation import Dm, I, a, b, eps, lam, n, t, u, V, _zero
from .projective import p
from .registry import Tex, register

SECTION = "17-35: non-zero translation"

w1, w2, v1, v2 = sp.symbols("w_1 w_2 v_1 v_2", real=True)
psi = sp.Symbol("psi")
EPS = (1, -1)

# -- the registered expressions that the closed form (derive.chain) is built from --
#: (24) Dtilde = diag(delta_1^2, delta_2^2) / delta^2
DTILDE = sp.diag(delta1 ** 2, delta2 ** 2) / delta ** 2
#: (31) v = (eps delta^n Dtilde - I) w, as the two factors on w_1, w_2
V_OF_W = ((eps * delta ** n * DTILDE - sp.eye(2)) * sp.Matrix([w1, w2]))
#: G1, G2 (31), the factors of V_OF_W: derive.closed_form
#: (22) delta_2 in terms of delta, delta_1
DELTA2_OF = delta ** (2 - n) / delta1
#: (33) the paper's alpha_1^2, alpha_2^2 (kappa here: alpha_i are depths): KAPPA1, KAPPA2 and the
#: symbols k1, k2 in derive.closed_form; as printed:
KAPPA1_PRINTED = delta ** (2 * n - 2) * delta1 ** 2
KAPPA2_PRINTED = delta ** (2 * n - 2) * delta2 ** 2
#: (35)
CIRCLE = w1 ** 2 + w2 ** 2 - 1
ELLIPSE = k1 * w1 ** 2 + k2 * w2 ** 2 - 1


def _mpdata(kinds=("generic", "eps_minus")):
    return D.consistent(kinds=kinds)


def a_perp_isotropic():
    """For every n: z^T ((I + a b^T)(I + b a^T) - I) z = 0 whenever a^T z = 0,
    i.e. the hyperplane a^perp (p^perp before the change of basis V) is
    isotropic for the symmetric form lambda^2 D - I of (11)."""
    g = Gram(["a", "b", "z"], {("a", "z"): 0})
    A, B, Z = g.vec("a"), g.vec("b"), g.vec("z")
    N = (g.eye() + g.outer(A, B)) * (g.eye() + g.outer(B, A)) - g.eye()
    q = Z.dot(N * Z)
    assert sp.simplify(sp.expand(q)) == 0, q
    g2 = Gram(["a", "b", "z"])                      # without a^T z = 0 the form does not vanish
    A, B, Z = g2.vec("a"), g2.vec("b"), g2.vec("z")
    N2 = (g2.eye() + g2.outer(A, B)) * (g2.eye() + g2.outer(B, A)) - g2.eye()
    assert sp.simplify(sp.expand(Z.dot(N2 * Z))) != 0
    return "z^T (lambda^2 D - I) z = 0 for a^T z = 0 [rank-one algebra, every n]"


def index_bound():
    """A symmetric form with an isotropic hyperplane a^perp has at most one
    positive and at most one negative eigenvalue: if m_1, m_2 had the same
    strict sign, with orthonormal eigenvectors e_1, e_2 and pi_k = a^T e_k, the
    vector z = pi_2 e_1 - pi_1 e_2 (or e_1 when pi_1 = pi_2 = 0) lies in a^perp
    and has z^T N z = m_1 pi_2^2 + m_2 pi_1^2 (resp. m_1) of that strict sign,
    not 0.  Symbolic, every n (the argument lives in span(e_1, e_2))."""
    p1, p2 = sp.symbols("pi_1 pi_2", real=True)
    r = sp.Symbol("r", nonzero=True, real=True)
    for sign in (1, -1):
        m1, m2 = (sign * sp.Symbol(f"mu_{k}", positive=True) for k in (1, 2))
        g = Gram(["e1", "e2", "a"], {("e1", "e1"): 1, ("e2", "e2"): 1, ("e1", "e2"): 0,
                                       ("e1", "a"): p1, ("e2", "a"): p2})
        E1, E2, A = g.vec("e1"), g.vec("e2"), g.vec("a")
        z = E1 * p2 - E2 * p1
        assert sp.expand(A.dot(z)) == 0                                   # z in a^perp
        Nz = E1 * (m1 * p2) - E2 * (m2 * p1)                              # N e_k = m_k e_k
        q = sp.expand(z.dot(Nz))
        assert sp.expand(q - (m1 * p2 ** 2 + m2 * p1 ** 2)) == 0
        for branch in ({p1: r}, {p1: 0, p2: r}):
            v = sp.expand((sign * q).subs(branch))
            assert v.is_positive, (sign, branch, v)                       # strictly of one sign: not isotropic
        assert (sign * m1).is_positive                                    # pi_1 = pi_2 = 0: z = e_1, z^T N z = m_1
    return "two eigenvalues of one strict sign give a non-isotropic z in a^perp [symbolic, every n]"


def middle_forced(ns=(3, 4, 5, 6)):
    """Eigenvalues lambda^2 sigma_k^2 - 1 in ascending order (as sigma) with at
    most one < 0 and at most one > 0: every sign pattern shows
    sigma_2 = .. = sigma_(n-1) = 1/lambda and sigma_1 <= 1/lambda <= sigma_n
    (all non-decreasing patterns enumerated for each n)."""
    import itertools
    for k in ns:
        for pat in itertools.product((-1, 0, 1), repeat=k):
            if list(pat) != sorted(pat) or pat.count(-1) > 1 or pat.count(1) > 1:
                continue
            assert all(s == 0 for s in pat[1:k - 1]) and pat[0] <= 0 <= pat[-1]
    return f"the middle eigenvalues vanish for every admissible sign pattern, n = {ns[0]}..{ns[-1]}"


def zero_components():
    """(23) for every n: N = (I + a b^T)(I + b a^T) - I is diagonal (= lambda^2 D
    - I), so N e = 0 for a basis vector e with lambda^2 delta_e^2 = 1;
    N e = (b.e + |b|^2 a.e) a + (a.e) b.  For a, b independent this forces
    a.e = b.e = 0.  For a = c b it is (2c + c^2 |b|^2)(b.e) b: b.e = 0 unless
    N = 0, i.e. lambda^2 D = I, when every orthonormal V diagonalises and V
    can be chosen with b along its first row."""
    al, be = sp.symbols("a_e b_e", real=True)
    g = Gram(["a", "b", "e"], {("a", "e"): al, ("b", "e"): be})
    A, B, E = g.vec("a"), g.vec("b"), g.vec("e")
    N = (g.eye() + g.outer(A, B)) * (g.eye() + g.outer(B, A)) - g.eye()
    coef = (N * E).simplified()
    assert set(coef) == {"a", "b"}
    sol = sp.solve([coef["a"], coef["b"]], [al, be], dict=True)
    assert sol == [{al: 0, be: 0}], sol
    c = sp.Symbol("c", nonzero=True, real=True)
    g2 = Gram(["b", "e"], {("b", "e"): be})
    B2, E2 = g2.vec("b"), g2.vec("e")
    A2 = B2 * c
    N2 = (g2.eye() + g2.outer(A2, B2)) * (g2.eye() + g2.outer(B2, A2)) - g2.eye()
    coef2 = (N2 * E2).simplified()
    assert sp.factor(coef2["b"] - (2 * c + c ** 2 * g2.dot("b", "b")) * be) == 0
    _, t2 = N2.simplified()
    assert sp.factor(t2[("b", "b")] - c * (2 + c * g2.dot("b", "b"))) == 0   # N = (2c + c^2|b|^2) b b^T
    return ("N e = 0 forces a.e = b.e = 0 (a, b independent); a = c b: b.e = 0 unless N = 0 "
            "[rank-one algebra, every n]")


@register("eq_17", "equation", "|t| = 1, equivalently |b| = 1", SECTION, sp.Eq((b.T * b)[0, 0], 1),
          derived_from=("claim_only_trivial_solution_b0",), methods=("symbolic general n",))
def check_eq_17():
    """|b|^2 - |t|^2 = 0 for every n (b = V U^T t, U and V orthogonal), so |t| = 1 iff |b| = 1."""
    U = sp.MatrixSymbol("U", n, n)
    bb = (V * U.T * t).T * (V * U.T * t)
    assert _zero(bb - t.T * t, (V.T * V, I), (U * U.T, I))
    return "|b| = |t| [symbolic general n]"


@register("claim_scale_invariance", "claim",
          "|t| = 1 is no loss of generality: (alpha, beta, U, t, p) solves (1) iff (k alpha, k beta, U, k t, p/k) "
          "does, for every k > 0", SECTION,
          Tex(r"(\alpha_i, \beta_i, U, t, p) \mapsto (k\alpha_i, k\beta_i, U, kt, p/k),\ k > 0"),
          derived_from=("eq_1",), methods=("symbolic general n",))
def check_scale_invariance():
    """U (k alpha x) + k t - k beta y = k (U alpha x + t - beta y) and
    (p/k)^T (k alpha x) = p^T alpha x, for every n; k alpha, k beta > 0; and
    k = 1/|t| gives |k t| = 1 when t != 0."""
    Um = sp.MatrixSymbol("U", n, n)
    xx, yy = sp.MatrixSymbol("x", n, 1), sp.MatrixSymbol("y", n, 1)
    al, be, k = sp.symbols("alpha beta k", positive=True)
    lhs = Um * xx * (k * al) + k * t - yy * (k * be)
    assert sp.expand(lhs - k * (Um * xx * al + t - yy * be)) == sp.ZeroMatrix(n, 1)
    assert sp.expand(((p / k).T * xx * (k * al)) - p.T * xx * al) == sp.ZeroMatrix(1, 1)
    assert (k * al).is_positive and (k * be).is_positive
    tn = sp.Symbol("|t|", positive=True)
    assert sp.simplify(sp.Abs(k * tn).subs(k, 1 / tn)) == 1                 # |k t| = k |t| = 1 at k = 1/|t|
    return "(1)(i) scales by k, (1)(ii) is unchanged, depths stay positive [symbolic general n]"


@register("eq_18", "equation", "lambda^2 D c = c for every c in [a, b]^perp", SECTION,
          sp.Eq(lam ** 2 * Dm * sp.MatrixSymbol("c", n, 1), sp.MatrixSymbol("c", n, 1)),
          derived_from=("eq_11",), methods=("symbolic general n",))
def check_eq_18():
    """(I + a b^T)(I + b a^T) c = c when a.c = b.c = 0, in the rank-one algebra
    (every n); and the hypothesis matters: with a.c != 0 it fails."""
    g = Gram(["a", "b", "c"], {("a", "c"): 0, ("b", "c"): 0})
    A, B, C = g.vec("a"), g.vec("b"), g.vec("c")
    M = (g.eye() + g.outer(A, B)) * (g.eye() + g.outer(B, A))
    assert (M * C - C).is_zero()
    g2 = Gram(["a", "b", "c"], {("b", "c"): 0})
    A, B, C = g2.vec("a"), g2.vec("b"), g2.vec("c")
    M2 = (g2.eye() + g2.outer(A, B)) * (g2.eye() + g2.outer(B, A))
    assert not (M2 * C - C).is_zero()
    return "M c - c = 0 given a.c = b.c = 0 [rank-one algebra, every n]; nonzero without a.c = 0"


@register("eq_19", "equation", "lambda^2 D = diag(lambda^2 delta_1^2, lambda^2 delta_2^2, 1, ..., 1)", SECTION,
          Tex(r"\lambda^2 D = \operatorname{diag}(\lambda^2\delta_1^2, \lambda^2\delta_2^2, 1, \dots, 1)"),
          derived_from=("eq_18", "claim_p_perp_isotropic"), methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_19():
    """lambda^2 D - I has at most one positive and one negative eigenvalue
    (claim_p_perp_isotropic), so at least n - 2 of the lambda^2 delta_k^2
    equal 1, and they are the middle ones: renumbering gives (19), with
    sigma_1 <= 1/lambda <= sigma_n.  Second witness: on instances
    sigma_2..sigma_(n-1) = 1/lambda."""
    ev = "; ".join((a_perp_isotropic(), index_bound(), middle_forced()))
    ds = _mpdata(("generic", "eps_minus", "case_I", "case_II"))
    with mp.workdps(D.WORK):
        for d in ds:
            for s in d.sigma[1:d.n - 1]:
                assert D.small(s * d.lam - 1)
            assert d.sigma[0] * d.lam <= 1 + D.TOL and d.sigma[-1] * d.lam >= 1 - D.TOL
    return f"{ev}; sigma_2..sigma_(n-1) = 1/lambda on {D.describe(ds)}"


@register("eq_20", "equation", "det L^T L = 1 = det D = delta_1^2 delta_2^2 (delta^2)^(n-2)", SECTION,
          sp.Eq(delta1 ** 2 * delta2 ** 2 * (delta ** 2) ** (n - 2), 1), derived_from=("eq_7", "eq_19"),
          methods=("symbolic", "mpmath 60 digits"))
def check_eq_20():
    """det L^T L = (det L)^2 = eps^2 = 1 for both eps; and on instances the
    product of the squared singular values is 1."""
    for e in EPS:
        assert sp.Integer(e) ** 2 == 1
    ds = _mpdata()
    with mp.workdps(D.WORK):
        for d in ds:
            assert D.small(mp.fprod(s ** 2 for s in d.sigma) - 1)
    return f"(det L)^2 = eps^2 = 1; det D = 1 on {D.describe(ds)}"


@register("eq_21", "equation", "delta = delta_3 = ... = delta_n = 1/lambda", SECTION,
          sp.Eq(delta, 1 / lam), derived_from=("eq_19",), methods=("symbolic", "mpmath 60 digits"))
def check_eq_21():
    """lambda^2 delta^2 = 1 has the single positive root delta = 1/lambda."""
    assert sp.solve(sp.Eq(lam ** 2 * delta ** 2, 1), delta) == [1 / lam]
    ds = _mpdata()
    with mp.workdps(D.WORK):
        for d in ds:
            assert D.small(d.sigma[1] - 1 / d.lam)
    return f"positive root of lambda^2 delta^2 = 1 is 1/lambda; sigma_2 = 1/lambda on {D.describe(ds)}"


@register("eq_22", "equation", "delta_1 delta_2 = delta^(2-n)", SECTION, sp.Eq(delta1 * delta2, delta ** (2 - n)),
          derived_from=("eq_20", "eq_21"), methods=("symbolic",))
def check_eq_22():
    """delta_1 = delta^(2-n)/delta_2 solves (20) for every n, and it is the only
    positive root ((20) is increasing in delta_1 > 0)."""
    lhs = delta1 ** 2 * delta2 ** 2 * (delta ** 2) ** (n - 2)
    assert sp.simplify(sp.powsimp(lhs.subs(delta1, delta ** (2 - n) / delta2), force=True) - 1) == 0
    assert sp.diff(lhs, delta1).is_positive
    return "substitution into (20) gives 1; d(20)/d delta_1 > 0 [symbolic, every n]"


@register("claim_11_lambda_unknown", "claim",
          "(11) calls lambda known; it is an unknown of (11)-(14) (lambda^n eps = 1 + a^T b depends on a, b) "
          "that (14) determines: lambda = 1/delta, delta the middle singular value, when t != 0; lambda = 1 "
          "when t = 0", SECTION,
          Tex(r"\lambda = 1/\sigma_2 = \dots = 1/\sigma_{n-1}\ (t \ne 0),\quad \lambda = 1\ (t = 0)"),
          derived_from=("eq_13", "eq_16", "eq_19", "eq_21"), methods=("symbolic", "mpmath 60 digits"))
def check_lambda_unknown():
    """Before (14) is solved nothing determines lambda: (13) ties lambda^n eps
    to 1 + a^T b, which depends on the unknown a, b, and the normalisation
    |det L| = 1 only fixes L.  By eq_19 every solution with t != 0 has
    lambda^2 sigma_k^2 = 1 for the middle k, whose one positive root is
    lambda = 1/sigma_k; with t = 0, lambda = 1 (eq_16).  Second witness: on
    generic instances the lemma's lambda is not 1 (the data's normalisation
    does not give it) and equals 1/sigma_2."""
    ab = sp.Symbol("a^T b", real=True)
    sol = sp.solve(sp.Eq(lam ** 3 * eps, 1 + ab), lam)
    assert sol and all(s_.has(ab) for s_ in sol)                          # (13): lambda depends on a^T b
    sg = sp.Symbol("sigma", positive=True)
    assert sp.solve(sp.Eq(lam ** 2 * sg ** 2, 1), lam) == [1 / sg]
    ds = _mpdata()
    with mp.workdps(D.WORK):
        for d in ds:
            assert not D.small(d.lam - 1) and D.small(d.lam * d.sigma[1] - 1)
    return (f"lambda^n eps = 1 + a^T b depends on a, b; lambda^2 sigma^2 = 1 has the one positive root 1/sigma "
            f"[symbolic]; lambda != 1, lambda = 1/sigma_2 on {D.describe(ds)}")


@register("claim_p_perp_isotropic", "claim",
          "p^perp is isotropic for lambda^2 L^T L - I, so lambda^2 D - I has at most one positive and at most "
          "one negative eigenvalue", SECTION,
          Tex(r"z^T(\lambda^2 L^T L - I)z = 0\ \forall z \perp p \implies "
              r"\#\{k: \lambda\sigma_k > 1\} \le 1,\ \#\{k: \lambda\sigma_k < 1\} \le 1"),
          derived_from=("eq_9", "eq_11"), methods=("symbolic general n",))
def check_p_perp_isotropic():
    """lambda^2 L^T L - I = V^T (lambda^2 D - I) V with p = V^T a (eq_10), so
    the form's isotropic hyperplane p^perp is V^T a^perp; the proof is in
    a_perp_isotropic and index_bound."""
    return a_perp_isotropic() + "; " + index_bound()


@register("claim_19_two_dimensional", "claim",
          "(19) makes the problem 2-dimensional: a, b lie in [e_1, e_2], the eigenvectors of the eigenvalues "
          "!= 1; [a, b] = [e_1, e_2] iff a, b are independent (case VI), a, b in [e_1] in case I, [e_2] in "
          "case II; in case III lambda^2 D = I and V can be chosen so", SECTION,
          Tex(r"a, b \in [e_1, e_2];\quad [a, b] = [e_1, e_2] \iff a, b\ \text{independent}"),
          derived_from=("eq_18", "eq_19"), methods=("symbolic general n", "mpmath 60 digits"))
def check_two_dimensional():
    """zero_components (every n): a and b have no component along an
    eigenvector of the eigenvalue 1 (or, when lambda^2 D = I, V can be chosen
    so).  Independent a, b then span the 2-plane of the other two; a = c b
    lies in the one line left (or anywhere, when lambda^2 D = I).  Second
    witness, in each case (sorted V: e_1 the smallest singular value, e_n the
    largest): VI a, b in [e_1, e_n] and independent; I a, b in [e_1]; II a, b
    in [e_n]; III all singular values 1, so every V diagonalises."""
    ev = zero_components()
    with mp.workdps(D.WORK):
        count = 0
        for d in _mpdata():
            for k in range(1, d.n - 1):
                assert D.small(d.a[k]) and D.small(d.b[k])
            g = mp.matrix([[d.a[0], d.b[0]], [d.a[d.n - 1], d.b[d.n - 1]]])
            assert abs(mp.det(g)) > mp.mpf("1e-6")
            count += 1
        for kind, keep in (("case_I", 0), ("case_II", -1)):
            for k in (3, 4, 5, 6):
                for seed in (0, 1):
                    d = D.instance_data(k, kind, seed)
                    j = keep % k
                    for c in range(k):
                        if c != j:
                            assert D.small(d.a[c]) and D.small(d.b[c]), (kind, k, c)
                    assert not D.small(d.b[j])
                    count += 1
        from ..verify import instances
        from .projective import projective_map
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "case_III", 0)
            Lr = projective_map(inst.x, inst.y)
            assert D.small(D.maxabs(Lr.T * Lr - mp.eye(k)))
            count += 1
    return f"{ev}; cases VI, I, II, III on {count} instances, n = 3..6"


@register("claim_n_gt_3_not_generic", "claim",
          "for n > 3 problem (1) has no solution in the generic case (n-2 equal eigenvalues is non-generic)",
          SECTION, Tex(r"n > 3:\ \operatorname{disc}\,\chi_{L^T L} = 0\ \text{for every solvable data set}"),
          derived_from=("eq_16", "eq_19", "eq_48"), methods=("symbolic n = 2..6", "exact rational", "mpmath 60 digits"))
def check_not_generic():
    """Every solvable data set has a repeated eigenvalue of L^T L: t != 0 gives
    sigma_2 = .. = sigma_(n-1) (eq_19), n - 2 >= 2 of them for n >= 4; t = 0
    and case III give L^T L = I.  A polynomial with a double root has
    discriminant 0 (symbolic, the characteristic polynomial of degree n =
    4, 5, 6 with a double root r and free other coefficients).  The
    discriminant of chi_{L^T L} is a polynomial in the entries of L, and L a
    rational function of the data (formula of (2)); it is not identically
    zero: exact rational data (x_i = e_i, x_(n+1) = (1..1), y_i = L_0 x_i) give
    a non-zero value.  So the solvable data lie in the zero set of a non-zero
    rational function: a closed set of measure zero.  Second witness: 15
    random sign-consistent inputs, none with equal middle singular values."""
    x, r = sp.symbols("x r")
    for k in (4, 5, 6):
        cs = sp.symbols(f"c0:{k - 2}")
        q = x ** (k - 2) + sum(c * x ** i for i, c in enumerate(cs))
        assert sp.expand(sp.discriminant(sp.expand((x - r) ** 2 * q), x)) == 0
    witnesses = []
    for k in (4, 5, 6):
        L0 = sp.Matrix(k, k, lambda i, j: sp.Integer(i + 2) if i == j else (sp.Rational(1, i + j + 2) if j > i else 0))
        xs = [sp.eye(k)[:, j] for j in range(k)] + [sp.ones(k, 1)]
        ys = [L0 * v for v in xs]
        Xn = sp.Matrix.hstack(*xs[:k])
        Yn = sp.Matrix.hstack(*ys[:k])
        c = Xn.LUsolve(xs[k])
        dd = Yn.LUsolve(ys[k])
        Lf = Yn * sp.diag(*[dd[j] / c[j] for j in range(k)]) * Xn.inv()       # the formula of (2), exact
        disc = sp.discriminant((Lf.T * Lf).charpoly(x).as_expr(), x)
        assert disc != 0
        witnesses.append(k)
    from ..verify import instances
    from .projective import projective_map
    gaps = []
    with mp.workdps(D.WORK):
        for k in (4, 5, 6):
            for s in range(5):
                inst = instances.make(k, "multiplicity_fails", s)
                Lr = projective_map(inst.x, inst.y)
                E = sorted(mp.eigsy(Lr.T * Lr)[0])
                gap = min(abs(E[j + 1] - E[j]) / E[j + 1] for j in range(1, k - 2))
                assert gap > mp.mpf("1e-6")
                gaps.append(gap)
    return ("double root => discriminant 0 [symbolic n = 4..6]; discriminant of chi_{L^T L} non-zero at exact "
            f"data for n = {', '.join(map(str, witnesses))}; 15 random sign-consistent inputs, smallest relative "
            f"gap {mp.nstr(min(gaps), 3)}")


@register("eq_23", "equation", "in a suitable basis a = (a_1, a_2, 0, ..., 0), b = (b_1, b_2, 0, ..., 0)", SECTION,
          (sp.Eq(a, sp.Matrix([sp.Symbol("a_1"), sp.Symbol("a_2"), 0, sp.Symbol(r"\vdots"), 0]), evaluate=False),
           sp.Eq(b, sp.Matrix([sp.Symbol("b_1"), sp.Symbol("b_2"), 0, sp.Symbol(r"\vdots"), 0]), evaluate=False)),
          derived_from=("claim_19_two_dimensional",), methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_23():
    """With the renumbering of (19), places 3..n are those with
    lambda^2 delta_k^2 = 1, where a and b vanish (zero_components, every n;
    with lambda^2 D = I by the choice of V).  Second witness: after
    renumbering, a and b vanish beyond place 2 on instances."""
    ev = zero_components()
    ds = _mpdata()
    with mp.workdps(D.WORK):
        for d in ds:
            order = [0, d.n - 1] + list(range(1, d.n - 1))
            for vec in (d.a, d.b):
                assert all(D.small(vec[k]) for k in order[2:])
    return f"{ev}; after renumbering, a and b vanish beyond place 2 on {D.describe(ds)}"


@register("eq_24", "equation", "v = (a_1, a_2), w = (b_1, b_2), Dtilde = diag(delta_1^2, delta_2^2)/delta^2", SECTION,
          sp.Eq(sp.MatrixSymbol(r"\tilde{D}", 2, 2), DTILDE, evaluate=False), derived_from=("eq_19", "eq_21", "eq_23"), methods=("symbolic",))
def check_eq_24():
    """With lambda = 1/delta (21), the 2x2 block of lambda^2 D is Dtilde, and
    lambda^n eps = eps delta^(-n)."""
    block = sp.diag(delta1 ** 2, delta2 ** 2) * (1 / delta) ** 2
    assert sp.simplify(block - DTILDE) == sp.zeros(2, 2)
    assert sp.simplify((1 / delta) ** n * eps - eps * delta ** (-n)) == 0
    return "lambda^2 diag(delta_1^2, delta_2^2) = Dtilde and lambda^n = delta^-n at lambda = 1/delta"


@register("eq_25", "equation", "|w| = 1", SECTION, sp.Eq(w1 ** 2 + w2 ** 2, 1), derived_from=("eq_17", "eq_23"),
          methods=("symbolic n = 2..6",))
def check_eq_25():
    for k in range(3, 7):
        bvec = sp.Matrix([w1, w2] + [0] * (k - 2))
        assert (bvec.T * bvec)[0] == w1 ** 2 + w2 ** 2
    return "b = (w_1, w_2, 0..0) has |b|^2 = w_1^2 + w_2^2 [n = 3..6]"


@register("eq_26", "equation", "(I + v w^T)(I + w v^T) = Dtilde, 1 + v^T w = eps delta^(-n), |w| = 1", SECTION,
          (Tex(r"(I + v w^T)(I + w v^T) = \tilde D"),
           sp.Eq(1 + v1 * w1 + v2 * w2, eps * delta ** (-n)), sp.Eq(w1 ** 2 + w2 ** 2, 1)),
          derived_from=("eq_14", "eq_23", "eq_24", "eq_25"), methods=("symbolic n = 2..6",))
def check_eq_26():
    """For n = 3..6 with a = (v, 0), b = (w, 0) and lambda^2 D =
    diag(Dtilde, 1, ..., 1): (I + a b^T)(I + b a^T) - lambda^2 D is
    block-diag((I + v w^T)(I + w v^T) - Dtilde, 0) identically, and
    1 + a^T b = 1 + v^T w: so (14) with (23) is exactly (26)."""
    for k in range(3, 7):
        av = sp.Matrix([v1, v2] + [0] * (k - 2))
        bv = sp.Matrix([w1, w2] + [0] * (k - 2))
        lD = sp.diag(*([DTILDE[0, 0], DTILDE[1, 1]] + [1] * (k - 2)))
        M = (sp.eye(k) + av * bv.T) * (sp.eye(k) + bv * av.T) - lD
        vv, ww = sp.Matrix([v1, v2]), sp.Matrix([w1, w2])
        top = (sp.eye(2) + vv * ww.T) * (sp.eye(2) + ww * vv.T) - DTILDE
        for r in range(k):
            for c in range(k):
                want = top[r, c] if r < 2 and c < 2 else 0
                assert sp.expand(M[r, c] - want) == 0
        assert sp.expand((av.T * bv)[0] - (vv.T * ww)[0]) == 0
    return "(14) restricted to (23) is (26) for n = 3..6"


@register("eq_27", "equation", "Sherman-Morrison: (I + v w^T)^(-1) = I - v w^T / (1 + v^T w)", SECTION,
          Tex(r"(I + v w^T)^{-1} = I - \frac{v w^T}{1 + v^T w}"),
          methods=("symbolic general n", "symbolic n = 2..6"))
def check_eq_27():
    g = Gram(["v", "w"])
    Vv, Ww = g.vec("v"), g.vec("w")
    s = 1 + g.dot("v", "w")
    prod = (g.eye() + g.outer(Vv, Ww)) * (g.eye() - g.outer(Vv, Ww).scale(1 / s))
    assert (prod - g.eye()).is_zero()
    prod2 = (g.eye() - g.outer(Vv, Ww).scale(1 / s)) * (g.eye() + g.outer(Vv, Ww))
    assert (prod2 - g.eye()).is_zero()
    for k in range(2, 7):
        vv = sp.Matrix(sp.symbols(f"v1:{k + 1}"))
        ww = sp.Matrix(sp.symbols(f"w1:{k + 1}"))
        sk = 1 + (vv.T * ww)[0]
        P = (sp.eye(k) + vv * ww.T) * (sp.eye(k) - vv * ww.T / sk)
        assert (P - sp.eye(k)).applyfunc(sp.cancel) == sp.zeros(k, k)
    return "both one-sided inverses in the rank-one algebra [every n]; explicit [n = 2..6]"


@register("eq_28", "equation", "(I + v w^T)^(-1) = I - eps delta^n v w^T", SECTION,
          Tex(r"(I + v w^T)^{-1} = I - \varepsilon\delta^n v w^T"),
          derived_from=("eq_26", "eq_27"), methods=("symbolic general n",))
def check_eq_28():
    """With v.w = eps delta^-n - 1, for eps = +1 and -1."""
    for e in EPS:
        g = Gram(["v", "w"], {("v", "w"): e * delta ** (-n) - 1})
        Vv, Ww = g.vec("v"), g.vec("w")
        prod = (g.eye() + g.outer(Vv, Ww)) * (g.eye() - g.outer(Vv, Ww).scale(e * delta ** n))
        assert (prod - g.eye()).is_zero()
    return "(I + v w^T)(I - eps delta^n v w^T) = I given (26)(ii), eps = +-1 [every n]"


def _gram26(e):
    g = Gram(["v", "w"], {("w", "w"): 1, ("v", "w"): e * delta ** (-n) - 1})
    Vv, Ww = g.vec("v"), g.vec("w")
    Dt = (g.eye() + g.outer(Vv, Ww)) * (g.eye() + g.outer(Ww, Vv))     # (26)(i) as a definition
    return g, Vv, Ww, Dt


@register("eq_29", "equation", "w^T + v^T = (w^T - eps delta^n w^T v w^T) Dtilde", SECTION,
          Tex(r"w^T + v^T = (w^T - \varepsilon\delta^n w^T v w^T)\tilde D"),
          derived_from=("eq_26", "eq_28"), methods=("symbolic general n",))
def check_eq_29():
    """Multiplying (26)(i) on the left by w^T (I + v w^T)^{-1} (see
    erratum_29_inverse for the printed (I - v w^T)^{-1}): the right side,
    with Dtilde replaced by (I + v w^T)(I + w v^T) and (26)(ii),(iii), reduces
    to w^T + v^T, for eps = +-1."""
    for e in EPS:
        g, Vv, Ww, Dt = _gram26(e)
        row = (g.eye() - g.outer(Vv, Ww).scale(e * delta ** n)) * Dt     # M = (I - k v w^T) Dtilde
        assert (row.T * Ww - (Ww + Vv)).is_zero()                         # w^T M = (M^T w)^T
    return "w^T (I - eps delta^n v w^T) Dtilde = w^T + v^T given (26) [rank-one algebra, every n]"


@register("eq_30", "equation", "w + v = eps delta^n Dtilde w", SECTION,
          Tex(r"w + v = \varepsilon\delta^n\tilde D w"),
          derived_from=("eq_29",), methods=("symbolic general n", "symbolic"))
def check_eq_30():
    """Transposing (29) and 1 - eps delta^n v^T w = eps delta^n; checked
    directly: eps delta^n Dtilde w - w - v = 0 given (26)."""
    for e in EPS:
        g, Vv, Ww, Dt = _gram26(e)
        assert ((Dt * Ww) * (e * delta ** n) - Ww - Vv).is_zero()
        assert sp.simplify(1 - e * delta ** n * (e * delta ** (-n) - 1) - e * delta ** n) == 0
    return "eps delta^n Dtilde w = w + v given (26) [every n]; the scalar identity"


@register("eq_31", "equation", "v = (eps delta^n Dtilde - I) w", SECTION,
          sp.Eq(sp.Matrix([v1, v2]), V_OF_W), derived_from=("eq_30",), methods=("symbolic", "mpmath 60 digits"))
def check_eq_31():
    """(31) is (30) solved for v; and on instances the truth's v, w satisfy it."""
    ww = sp.Matrix([w1, w2])
    vv = sp.Matrix([v1, v2])
    thirty = ww + vv - eps * delta ** n * DTILDE * ww
    assert sp.expand(thirty + (V_OF_W - vv)) == sp.zeros(2, 1)
    ds = _mpdata()
    with mp.workdps(D.WORK):
        for d in ds:
            dl = d.sigma[1]
            ww_ = [d.b[0], d.b[d.n - 1]]
            vv_ = [d.a[0], d.a[d.n - 1]]
            for k_, s in ((0, d.sigma[0]), (1, d.sigma[-1])):
                assert D.small(vv_[k_] - (d.eps * dl ** (d.n - 2) * s ** 2 - 1) * ww_[k_])
    return f"(30) rearranged; (31) on {D.describe(ds)}"


@register("eq_32", "equation", "w^T delta^(2n) Dtilde w = 1", SECTION,
          sp.Eq(delta ** (2 * n) * (DTILDE[0, 0] * w1 ** 2 + DTILDE[1, 1] * w2 ** 2), 1),
          derived_from=("eq_31", "eq_26"), methods=("symbolic",))
def check_eq_32():
    """With v from (31) and w_1^2 + w_2^2 = 1:
    (1 + v^T w) - eps delta^-n = eps delta^n (w^T Dtilde w - delta^(-2n)),
    so (26)(ii) holds iff (32) does (eps delta^n != 0)."""
    for e in EPS:
        vv = V_OF_W.subs(eps, e)
        lhs = 1 + w1 * vv[0] + w2 * vv[1] - e * delta ** (-n)
        rhs = e * delta ** n * (DTILDE[0, 0] * w1 ** 2 + DTILDE[1, 1] * w2 ** 2 - delta ** (-2 * n))
        diff = sp.expand(lhs - rhs).subs(w2 ** 2, 1 - w1 ** 2)
        assert sp.simplify(sp.expand(diff)) == 0
    return "(26)(ii) with (31) equals eps delta^n ((32) - 1) on the circle, eps = +-1"


@register("eq_33", "equation", "alpha_1^2 = delta^(2n-2) delta_1^2 = delta^2/delta_2^2, "
          "alpha_2^2 = delta^(2n-2) delta_2^2 = delta^2/delta_1^2", SECTION,
          (sp.Eq(KAPPA1_PRINTED, KAPPA1), sp.Eq(KAPPA2_PRINTED, KAPPA2)),
          derived_from=("eq_22", "eq_32"), methods=("symbolic",))
def check_eq_33():
    """Both forms agree under (22), for every n."""
    for printed, ratio in ((KAPPA1_PRINTED, KAPPA1), (KAPPA2_PRINTED, KAPPA2)):
        dd = (printed - ratio).subs(delta2, DELTA2_OF) if printed.has(delta1) else (printed - ratio).subs(delta1, delta ** (2 - n) / delta2)
        assert sp.simplify(sp.powsimp(sp.expand(dd), force=True)) == 0
    return "delta^(2n-2) delta_1^2 = delta^2/delta_2^2 etc. under delta_1 delta_2 = delta^(2-n)"


@register("eq_34", "equation", "w^T diag(alpha_1^2, alpha_2^2) w = 1", SECTION,
          sp.Eq(k1 * w1 ** 2 + k2 * w2 ** 2, 1), derived_from=("eq_32", "eq_33"), methods=("symbolic",))
def check_eq_34():
    """delta^(2n) Dtilde = diag(delta^(2n-2) delta_1^2, delta^(2n-2) delta_2^2)."""
    assert sp.simplify(delta ** (2 * n) * DTILDE - sp.diag(KAPPA1_PRINTED, KAPPA2_PRINTED)) == sp.zeros(2, 2)
    return "delta^(2n) Dtilde = diag of (33)"


def _reduce_on_35(expr, e):
    """Reduce a polynomial in w_1, w_2 modulo w_i^2 = the (49) values, with
    delta_2 eliminated by (22)."""
    s1 = (k2 - 1) / (k2 - k1)
    s2 = (1 - k1) / (k2 - k1)
    sub = {k1: KAPPA1, k2: KAPPA2}
    s1, s2 = s1.subs(sub), s2.subs(sub)
    ex = sp.expand(expr)
    r = sp.reduced(ex, [w1 ** 2 - s1, w2 ** 2 - s2], w1, w2)[1]
    return sp.simplify(sp.powsimp(sp.expand(r.subs(delta2, DELTA2_OF)), force=True))


@register("eq_35", "equation", "the circle-ellipse system: alpha_1^2 w_1^2 + alpha_2^2 w_2^2 = 1, "
          "w_1^2 + w_2^2 = 1", SECTION, (sp.Eq(k1 * w1 ** 2 + k2 * w2 ** 2, 1), sp.Eq(w1 ** 2 + w2 ** 2, 1)),
          derived_from=("eq_26", "eq_31", "eq_34"), methods=("symbolic general n", "symbolic"))
def check_eq_35():
    """(26) => (31) and (35), for every n and eps = +-1: (26) gives (30)
    (rank-one algebra, every n), which is (31); with (31), (26)(ii) is (32) =
    (34), and (26)(iii) is the circle.  The converse is claim_35_converse."""
    out = []
    for e in EPS:
        g, Vv, Ww, Dt = _gram26(e)
        assert ((Dt * Ww) * (e * delta ** n) - Ww - Vv).is_zero()      # (26) => (30)/(31)
        vv = V_OF_W.subs(eps, e)
        ww = sp.Matrix([w1, w2])
        ii = 1 + (vv.T * ww)[0] - e * delta ** (-n)
        ell = sp.expand(ii - e * delta ** n * (sp.expand(delta ** (2 * n) * (DTILDE[0, 0] * w1 ** 2 + DTILDE[1, 1] * w2 ** 2)) - 1) * delta ** (-2 * n))
        assert sp.simplify(ell.subs(w2 ** 2, 1 - w1 ** 2)) == 0       # (26)(ii) <=> ellipse on the circle
        out.append(f"eps={e:+d}")
    return "(26) => (31), (35) for " + ", ".join(out)


@register("claim_35_converse", "claim",
          "the converse the paper uses at (35) without stating it: every real solution w of (35), with v from "
          "(31), solves (26) (needs (22))", SECTION,
          Tex(r"(35) \wedge v = (\varepsilon\delta^n\tilde D - I)w \implies (26)"),
          derived_from=("eq_22", "eq_31", "eq_35"), methods=("symbolic",))
def check_35_converse():
    """With w on the circle and the ellipse (w_i^2 as in (49)) and v from
    (31), every entry of (I + v w^T)(I + w v^T) - Dtilde and 1 + v^T w -
    eps delta^-n reduces to 0 under (22), for every n and eps = +-1; the
    off-diagonal entry needs (22) (kappa_1 kappa_2 = 1 in the form
    eps delta^n Dtilde).  The paper's S-argument at (50) only maps a solution
    of (26) to others: it presupposes this."""
    out = []
    for e in EPS:
        vv = V_OF_W.subs(eps, e)
        ww = sp.Matrix([w1, w2])
        ii = 1 + (vv.T * ww)[0] - e * delta ** (-n)
        E = (sp.eye(2) + vv * ww.T) * (sp.eye(2) + ww * vv.T) - DTILDE
        for r in range(2):
            for c in range(2):
                assert _reduce_on_35(E[r, c], e) == 0, (e, r, c)        # (26)(i)
        assert _reduce_on_35(ii, e) == 0                                # (26)(ii)
        out.append(f"eps={e:+d}")
    return "(35) + (31) => (26)(i), (ii) under (22) for " + ", ".join(out) + " [symbolic, every n]"
