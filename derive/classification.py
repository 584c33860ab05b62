"""Section "Classifying solutions": (36)-(51) and the cases I-VI.

Cases are stated with the paper's alpha_1^2, alpha_2^2 of (33), named
kappa_1, kappa_2 in the code (alpha_i are the depths of (1)).
"""
from __future__ import annotations

import itertools

import sympy as sp
from mpmath import mp

from . import data as D
from .algebra import Gram
from .closed_form import LAMBDA_OF_DELTA, U_FORMULA, W1_SQ, W2_SQ, p
from .reformulation import I, L
from .reformulation import a, b, eps, lam, n, t, u, V, _zero
from .registry import Tex, register
from .translation import (CIRCLE, DELTA2_OF, DTILDE, ELLIPSE, EPS, G1, G2, KAPPA1, KAPPA2, V_OF_W, delta,
                          delta1, delta2, k1, k2, w1, w2)

SECTION = "36-51: classification"

U = sp.MatrixSymbol("U", n, n)

#: W1_SQ, W2_SQ (49), LAMBDA_OF_DELTA (21) and U_FORMULA (37): derive.closed_form
#: (50)
SIGNS = ((1, 1), (1, -1), (-1, 1), (-1, -1))


def _chain_on(kind, ns=(3, 4, 5, 6), seeds=(0, 1)):
    from .chain import run
    out = []
    with mp.workdps(D.WORK):
        for k in ns:
            for s in seeds:
                d = D.instance_data(k, kind, s)
                out.append((d, run(d.X, d.Y)))
    return out


def _is_truth(c, d):
    with mp.workdps(D.WORK):
        return _is_truth_at(c, d)


def _is_truth_at(c, d):
    return D.small(D.maxabs(c.U - d.U)) and D.small(D.maxabs(c.t - d.t)) and \
        D.small(D.maxabs(c.p - d.p) / max(1, D.maxabs(d.p)))


@register("eq_36", "equation", "U = lambda L (I + u p^T)^(-1) = lambda L (I - u p^T / (lambda^n eps))", SECTION,
          sp.Eq(U, U_FORMULA), derived_from=("eq_15", "eq_27", "eq_13"),
          methods=("symbolic general n",))
def check_eq_36():
    """(I + u p^T)(I - u p^T/(1 + p.u)) = I in the rank-one algebra; p^T u =
    a^T V V^T b = a^T b (V orthogonal); and 1 + a^T b = lambda^n eps by (13)."""
    g = Gram(["u", "p"])
    Uu, Pp = g.vec("u"), g.vec("p")
    prod = (g.eye() + g.outer(Uu, Pp)) * (g.eye() - g.outer(Uu, Pp).scale(1 / (1 + g.dot("p", "u"))))
    assert (prod - g.eye()).is_zero()
    assert _zero((V.T * a).T * (V.T * b) - a.T * b, (V * V.T, I))
    return "Sherman-Morrison for I + u p^T [every n]; p^T u = a^T b"


@register("eq_37", "equation", "p = V^T a, u = V^T b, U = lambda L (I - u p^T / (lambda^n eps)), t = U u", SECTION,
          (sp.Eq(p, V.T * a), sp.Eq(u, V.T * b), sp.Eq(U, U_FORMULA), sp.Eq(t, U * u)),
          derived_from=("eq_15", "eq_36"), methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_37():
    """(37) inverts the substitutions (15): V^T (V p) = p and V^T (V u) = u with
    V^T V = I; U (U^T t) = t with U U^T = I; U is (36).  Every n, matrix
    symbols.  Second witness: given only the truth's (a, b) and the data's
    L, V, lambda, eps, (37) gives back the truth's p, U and t."""
    assert _zero(V.T * (V * p) - p, (V.T * V, I))
    assert _zero(V.T * (V * u) - u, (V.T * V, I))
    assert _zero(U * (U.T * t) - t, (U * U.T, I))
    assert not _zero(V.T * (V * p) - p)                      # needs V orthogonal
    ds = D.consistent(kinds=("generic", "eps_minus", "case_I", "case_II"))
    with mp.workdps(D.WORK):
        for d in ds:
            pp, uu = d.V.T * d.a, d.V.T * d.b
            UU = d.L * d.lam * (mp.eye(d.n) - uu * pp.T / (d.lam ** d.n * d.eps))
            assert D.small(D.maxabs(UU - d.U)) and D.small(D.maxabs(UU * uu - d.t))
            assert D.small(D.maxabs(pp - d.p) / D.maxabs(d.p))
    return f"p = V^T V p, u = V^T V u, t = U U^T t [symbolic general n]; (37) reproduces U, t, p on {D.describe(ds)}"


def _solve35(kk1, kk2):
    return sp.solve([ELLIPSE.subs({k1: kk1, k2: kk2}), CIRCLE], [w1, w2], dict=True)


@register("case_I", "case", "case I (alpha_1^2 = 1, alpha_2^2 != 1): w = psi (1, 0), one solution after (40)",
          SECTION, sp.Eq(sp.Matrix([w1, w2]), sp.Matrix([sp.Symbol("psi"), 0])),
          derived_from=("eq_35", "eq_31", "eq_40"), methods=("symbolic", "mpmath 60 digits"))
def check_case_I():
    """(35) with kappa_1 = 1 != kappa_2 has exactly the solutions (+-1, 0);
    (31) gives v = psi (eps delta^(n-2) delta_1^2 - 1, 0) = psi (eps delta^-n kappa_1 - 1, 0).
    On case-I instances the chain finds case I and exactly one candidate with
    all depths positive, the truth."""
    kk2 = sp.Symbol("kappa_2", positive=True)
    sols = sp.solve([ELLIPSE.subs({k1: 1, k2: kk2}), CIRCLE], [w1, w2], dict=True)
    sols = [s for s in sols if sp.simplify(kk2 - 1) != 0]
    got = {(s[w1], s[w2]) for s in sols}
    assert got == {(1, 0), (-1, 0)}, got
    # the identity delta^(n-2) delta_1^2 = delta^-n kappa_1 with kappa_1 = delta^(2n-2) delta_1^2 (33)
    assert sp.simplify(delta ** (n - 2) * delta1 ** 2 - delta ** (-n) * delta ** (2 * n - 2) * delta1 ** 2) == 0
    res = _chain_on("case_I")
    for d, ch in res:
        assert ch.case == "I", ch.case
        ok = [c for c in ch.candidates if c.alpha_signs_ok]
        assert len(ok) == 1 and _is_truth(ok[0], d)
    return f"(35) gives w = (+-1, 0); chain: case I, one solution = truth on {len(res)} instances (n = 3..6)"


@register("eq_38", "equation", "a = psi (eps delta^-n - 1)(1, 0, ..., 0), b = psi (1, 0, ..., 0)", SECTION,
          (sp.Eq(a, sp.Matrix([sp.Symbol("psi") * (eps * delta ** (-n) - 1), 0, sp.Symbol(r"\vdots"), 0]),
                 evaluate=False),
           sp.Eq(b, sp.Matrix([sp.Symbol("psi"), 0, sp.Symbol(r"\vdots"), 0]), evaluate=False)),
          derived_from=("case_I", "eq_23", "eq_24"), methods=("symbolic",))
def check_eq_38():
    """In case I, kappa_1 = 1 means delta_2 = delta, so delta_1 = delta^(1-n) by
    (22) and g_1 = eps delta^(n-2) delta_1^2 - 1 = eps delta^-n - 1."""
    g1 = G1.subs(delta1, DELTA2_OF.subs(delta1, delta)).subs(delta2, delta)
    assert sp.simplify(sp.powsimp(sp.expand(g1 - (eps * delta ** (-n) - 1)), force=True)) == 0
    assert sp.simplify(KAPPA1.subs(delta2, delta) - 1) == 0
    return "g_1 = eps delta^-n - 1 when delta_2 = delta (every n)"


@register("eq_39", "equation", "p = V^T a", SECTION, sp.Eq(p, V.T * a), derived_from=("eq_15", "eq_38"),
          methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_39():
    """a = V p gives p = V^T a (V^T V = I, every n), and with (38)
    p = psi (eps delta^-n - 1) V^T e_1: the two psi give p and -p.  Second
    witness: on case-I instances the truth's p is V^T a for a of (38) with
    exactly one psi."""
    assert _zero(V.T * (V * p) - p, (V.T * V, I))
    ps = sp.Symbol("psi")
    e1 = sp.MatrixSymbol("e_1", n, 1)
    pa = V.T * (ps * (eps * delta ** (-n) - 1) * e1)
    assert _zero(pa.subs(ps, -1) + pa.subs(ps, 1))
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            for s in (0, 1):
                d = D.instance_data(k, "case_I", s)
                dl = d.sigma[-1]
                e1 = d.V[0, :].T
                hits = [psi for psi in (1, -1)
                        if D.small(D.maxabs(e1 * (psi * (d.eps * dl ** (-k) - 1)) - d.p) / D.maxabs(d.p))]
                assert len(hits) == 1
    return "p = V^T V p; p(-psi) = -p(psi) [symbolic general n]; truth p = V^T a(psi) for exactly one psi on 8 case-I instances"


@register("eq_40", "equation", "p^T x_1 > 0", SECTION, Tex(r"p^T x_1 > 0"),
          derived_from=("eq_1", "eq_39"), methods=("symbolic", "mpmath 60 digits"))
def check_eq_40():
    """(1)(ii) gives p^T x_1 = 1/alpha_1 > 0; since the two psi give p and -p,
    exactly one passes (on case-I instances)."""
    al = sp.Symbol("alpha_1", positive=True)
    assert (1 / al).is_positive
    for d, ch in _chain_on("case_I"):
        assert sum(c.passes_x1 for c in ch.candidates) == 1
    return "p^T x_1 = 1/alpha_1 > 0; exactly one psi passes on 8 case-I instances"


@register("case_II", "case", "case II (alpha_1^2 != 1, alpha_2^2 = 1): indices 1 and 2 interchanged", SECTION,
          sp.Eq(sp.Matrix([w1, w2]), sp.Matrix([0, sp.Symbol("psi")])),
          derived_from=("case_I",), methods=("symbolic", "mpmath 60 digits"))
def check_case_II():
    kk1 = sp.Symbol("kappa_1", positive=True)
    sols = sp.solve([ELLIPSE.subs({k1: kk1, k2: 1}), CIRCLE], [w1, w2], dict=True)
    assert {(s[w1], s[w2]) for s in sols} == {(0, 1), (0, -1)}
    res = _chain_on("case_II")
    for d, ch in res:
        assert ch.case == "II"
        ok = [c for c in ch.candidates if c.alpha_signs_ok]
        assert len(ok) == 1 and _is_truth(ok[0], d)
    return f"(35) gives w = (0, +-1); chain: case II, one solution = truth on {len(res)} instances"


@register("eq_41", "equation", "delta_1 = delta_2 = delta", SECTION, sp.Eq(delta1, delta2),
          derived_from=("eq_33",), methods=("symbolic",))
def check_eq_41():
    assert sp.solve(sp.Eq(KAPPA1, 1), delta2) == [delta] and sp.solve(sp.Eq(KAPPA2, 1), delta1) == [delta]
    return "kappa_1 = 1 iff delta_2 = delta; kappa_2 = 1 iff delta_1 = delta (positive roots)"


@register("eq_42", "equation", "v = (eps delta^n - 1) w, hence delta = 1", SECTION,
          sp.Eq(sp.Matrix([sp.Symbol("v_1"), sp.Symbol("v_2")]), (eps * delta ** n - 1) * sp.Matrix([w1, w2])),
          derived_from=("eq_31", "eq_41", "eq_26"), methods=("symbolic",))
def check_eq_42():
    """(31) with Dtilde = I; then 1 + v^T w = eps delta^n must equal eps delta^-n,
    whose only positive root is delta = 1."""
    vv = V_OF_W.subs({delta1: delta, delta2: delta})
    assert sp.simplify(vv - (eps * delta ** n - 1) * sp.Matrix([w1, w2])) == sp.zeros(2, 1)
    for k in (3, 4, 5, 6):
        for e in EPS:
            assert sp.solve(sp.Eq(e * delta ** k, e * delta ** (-k)), delta) == [1]
    return "v = (eps delta^n - 1) w; eps delta^n = eps delta^-n only at delta = 1 (n = 3..6)"


@register("claim_42_delta_squared", "claim",
          "(42): from eps delta^n = eps delta^-n the paper writes delta^2 = 1; the equation gives delta^(2n) = 1, "
          "which for real delta is the same statement (t -> t^n is one-to-one on t >= 0), so with delta > 0 "
          "(erratum_15_delta_positive) the conclusion delta = 1 is right: the line skips a step, no misprint",
          SECTION,
          Tex(r"\varepsilon\delta^{n} = \varepsilon\delta^{-n} \iff \delta^{2n} = 1 \iff \delta^{2} = 1 "
              r"\iff \delta = 1 \quad (\delta > 0)"),
          derived_from=("eq_42", "erratum_15_delta_positive"), methods=("symbolic general n",))
def check_claim_42_delta_squared():
    """For every n: multiplying eps delta^n = eps delta^-n by eps delta^n
    (non-zero, eps^2 = 1) gives delta^(2n) = 1, and back; for t = delta^2 > 0,
    t^n = 1 iff n log t = 0 iff t = 1 (n > 0), so delta^(2n) = 1, delta^2 = 1
    and delta = 1 are one statement for delta > 0 (a real negative delta would
    satisfy the last two forms but not delta = 1, which is why delta > 0 is
    needed, as erratum_15_delta_positive registers)."""
    d, t = sp.Symbol("delta", positive=True), sp.Symbol("t", positive=True)
    k, e = sp.Symbol("n", integer=True, positive=True), sp.Symbol("epsilon")
    lhs = sp.expand((e * d ** k - e * d ** (-k)) * e * d ** k).subs(e ** 2, 1)
    assert sp.simplify(lhs - (d ** (2 * k) - 1)) == 0                      # the equation is delta^(2n) = 1
    assert sp.expand_log(sp.log(t ** k)) == k * sp.log(t)
    assert sp.solve(sp.Eq(k * sp.log(t), 0), t) == [1]                    # t^n = 1 iff t = 1 for t > 0
    assert sp.solve(sp.Eq(d ** 2, 1), d) == [1]                           # delta^2 = 1 iff delta = 1 for delta > 0
    r = sp.Symbol("r", real=True)
    assert set(sp.solve(sp.Eq(r ** 2, 1), r)) == {-1, 1}                  # without delta > 0, also delta = -1
    return ("eps delta^n = eps delta^-n iff delta^(2n) = 1; with t = delta^2 > 0, t^n = 1 iff t = 1; "
            "delta^2 = 1 iff delta = 1 for delta > 0 [symbolic general n]")


@register("eq_43", "equation", "a = (eps - 1) b, b = (w_1, w_2, 0, ..., 0), |w| = 1", SECTION,
          sp.Eq(a, (eps - 1) * b), derived_from=("eq_42", "eq_23"), methods=("symbolic",))
def check_eq_43():
    assert sp.simplify((eps * delta ** n - 1).subs(delta, 1) - (eps - 1)) == 0
    return "eps delta^n - 1 = eps - 1 at delta = 1"


@register("eq_44", "equation", "p = V^T a = (eps - 1) V^T b", SECTION, sp.Eq(p, (eps - 1) * V.T * b),
          derived_from=("eq_43", "eq_15"), methods=("symbolic general n",))
def check_eq_44():
    assert _zero(V.T * ((eps - 1) * b) - (eps - 1) * V.T * b)
    return "V^T (eps - 1) b = (eps - 1) V^T b"


@register("eq_45", "equation", "eps = -1", SECTION, sp.Eq(eps, -1), derived_from=("eq_44", "eq_1"),
          methods=("symbolic",))
def check_eq_45():
    """eps is +-1; eps = 1 gives p = 0, impossible by (1)(ii)."""
    allowed = [e for e in EPS if (sp.Integer(e) - 1) != 0]
    assert allowed == [-1]
    return "eps = 1 makes p = (eps - 1) V^T b = 0"


@register("eq_46", "equation", "lambda L = U V^T (I - 2 b b^T) V", SECTION,
          sp.Eq(lam * L, U * V.T * (I - 2 * b * b.T) * V), derived_from=("eq_8", "eq_45"),
          methods=("symbolic general n",))
def check_eq_46():
    lhs = U * (I + (V.T * b) * (-2 * V.T * b).T)
    rhs = U * V.T * (I - 2 * b * b.T) * V
    assert _zero(lhs - rhs, (V.T * V, I))
    return "U (I + u p^T) with u = V^T b, p = -2 V^T b equals U V^T (I - 2 b b^T) V [every n]"


@register("eq_47", "equation", "U = lambda L V^T (I - 2 b b^T) V", SECTION,
          sp.Eq(U, lam * L * V.T * (I - 2 * b * b.T) * V), derived_from=("eq_46", "eq_17"),
          methods=("symbolic general n",))
def check_eq_47():
    """(I - 2 b b^T)^2 = I when |b| = 1 (rank-one algebra, every n), and then
    (V^T (I - 2bb^T) V)^2 = I."""
    g = Gram(["b"], {("b", "b"): 1})
    B = g.vec("b")
    R = g.eye() - g.outer(B, B).scale(2)
    assert (R * R - g.eye()).is_zero()
    g2 = Gram(["b"])
    B2 = g2.vec("b")
    R2 = g2.eye() - g2.outer(B2, B2).scale(2)
    assert not (R2 * R2 - g2.eye()).is_zero()       # the hypothesis |b| = 1 is needed
    return "(I - 2 b b^T)^2 = I iff |b| = 1 [every n]"


@register("eq_48", "equation", "lambda = 1 and L is orthogonal with det L = -1 (a priori condition of case III)",
          SECTION, (sp.Eq(lam, 1), sp.Eq(L.T * L, I), sp.Eq(sp.Determinant(L), -1)),
          derived_from=("eq_47", "eq_7", "eq_45"), methods=("symbolic", "mpmath 60 digits"))
def check_eq_48():
    """U and V^T (I - 2bb^T) V orthogonal make lambda L orthogonal; with
    |det L| = 1, lambda^(2n) = 1, so lambda = 1.  On case-III instances L is
    orthogonal with det -1."""
    for k in (3, 4, 5, 6):
        assert sp.solve(sp.Eq(lam ** (2 * k), 1), lam) == [1]
    from ..verify import instances
    from .projective import projective_map
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "case_III", 0)
            Lr = projective_map(inst.x, inst.y)
            assert D.small(D.maxabs(Lr.T * Lr - mp.eye(k))) and D.small(mp.det(Lr) + 1)
    return "lambda^(2n) = 1 has the positive root 1 only; L orthogonal, det -1 on 4 case-III instances"


@register("case_III", "case", "case III (alpha_1^2 = alpha_2^2 = 1): a family, eps = -1, L orthogonal, det L = -1",
          SECTION, sp.Eq(k1, k2), derived_from=("eq_41", "eq_42", "eq_43", "eq_44", "eq_45", "eq_46", "eq_47", "eq_48"),
          methods=("symbolic", "mpmath 60 digits"))
def check_case_III():
    """(35) with kappa_1 = kappa_2 = 1 is the circle alone; the chain reports
    case III on case-III instances (the family is checked in
    erratum_43_case_III_family)."""
    assert sp.simplify(ELLIPSE.subs({k1: 1, k2: 1}) - CIRCLE) == 0
    from ..verify import instances
    from .chain import run
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "case_III", 1)
            assert run(inst.x, inst.y).case == "III"
    return "ellipse = circle; chain: case III on 4 instances"


def _no_real_point(kk1, kk2):
    """(49) as the only candidates: w_1^2 w_2^2 < 0, or for kappa_1 = kappa_2
    the difference ellipse - circle = (kappa - 1) is non-zero."""
    prod = (W1_SQ * W2_SQ).subs({k1: kk1, k2: kk2})
    return sp.simplify(prod).is_negative


@register("case_IV", "case", "case IV (alpha_1^2 > 1, alpha_2^2 > 1): no solution", SECTION,
          (sp.Gt(k1, 1), sp.Gt(k2, 1)), derived_from=("eq_35",), methods=("symbolic",))
def check_case_IV():
    """Eliminating w_2^2 from (35) leaves w_1^2 = (kappa_2 - 1)/(kappa_2 - kappa_1),
    w_2^2 = (1 - kappa_1)/(kappa_2 - kappa_1): with kappa_i = 1 + s_i, s_i > 0,
    their product is -s_1 s_2/(s_2 - s_1)^2 < 0, so no real w; for kappa_1 =
    kappa_2 = kappa > 1, ellipse - kappa circle = kappa - 1 != 0."""
    s1, s2 = sp.symbols("s_1 s_2", positive=True)
    assert sp.simplify(sp.expand(ELLIPSE - k1 * CIRCLE - ((k2 - k1) * w2 ** 2 - 1 + k1))) == 0
    assert _no_real_point(1 + s1, 1 + s1 + s2)
    kk = sp.Symbol("kappa", positive=True)
    assert sp.simplify(ELLIPSE.subs({k1: 1 + kk, k2: 1 + kk}) - (1 + kk) * CIRCLE - kk) == 0
    return "w_1^2 w_2^2 < 0 for kappa_1, kappa_2 > 1; equal kappa: ellipse - kappa circle = kappa - 1"


@register("case_V", "case", "case V (corrected: alpha_1^2 < 1, alpha_2^2 < 1): no solution", SECTION,
          (sp.Lt(k1, 1), sp.Lt(k2, 1)), derived_from=("eq_35",), methods=("symbolic",))
def check_case_V():
    """kappa_i = 1 - s_i with 0 < s_i < 1: the product w_1^2 w_2^2 is again
    negative; see erratum_case_V_condition for the printed condition."""
    s1, s2 = sp.symbols("s_1 s_2", positive=True)
    prod = sp.simplify((W1_SQ * W2_SQ).subs({k1: 1 - s1 - s2, k2: 1 - s1}))
    assert prod.is_negative
    kk = sp.Symbol("kappa", positive=True)
    assert sp.simplify(ELLIPSE.subs({k1: 1 - kk, k2: 1 - kk}) - (1 - kk) * CIRCLE + kk) == 0
    return "w_1^2 w_2^2 < 0 for kappa_1, kappa_2 < 1; equal kappa: ellipse - kappa circle = -kappa"


@register("eq_49", "equation", "w_1 = +-sqrt((alpha_2^2 - 1)/(alpha_2^2 - alpha_1^2)), "
          "w_2 = +-sqrt((1 - alpha_1^2)/(alpha_2^2 - alpha_1^2))", SECTION,
          (sp.Eq(w1 ** 2, W1_SQ), sp.Eq(w2 ** 2, W2_SQ)), derived_from=("eq_35",), methods=("symbolic",))
def check_eq_49():
    """(49) solves (35), and they are the only solutions (linear in w_1^2, w_2^2
    with determinant kappa_2 - kappa_1 != 0)."""
    sub = {w1: sp.sqrt(W1_SQ), w2: sp.sqrt(W2_SQ)}
    assert sp.simplify(CIRCLE.subs(sub)) == 0 and sp.simplify(ELLIPSE.subs(sub)) == 0
    X1, X2 = sp.symbols("X_1 X_2")
    lin = sp.solve([k1 * X1 + k2 * X2 - 1, X1 + X2 - 1], [X1, X2], dict=True)
    assert len(lin) == 1 and sp.simplify(lin[0][X1] - W1_SQ) == 0 and sp.simplify(lin[0][X2] - W2_SQ) == 0
    return "(49) on the circle and the ellipse; unique in (w_1^2, w_2^2)"


@register("case_VI", "case", "case VI (alpha_1^2 < 1 < alpha_2^2): four candidates for w", SECTION,
          sp.And(sp.Lt(k1, 1), sp.Lt(1, k2)), derived_from=("eq_49", "eq_50", "eq_51", "eq_37", "eq_40"),
          methods=("symbolic", "mpmath 60 digits"))
def check_case_VI():
    """For kappa_1 < 1 < kappa_2 both w_1^2 and w_2^2 lie in (0, 1): four
    distinct real w.  On generic instances the chain finds case VI and the
    truth among the candidates with all depths positive."""
    s1, s2 = sp.symbols("s_1 s_2", positive=True)
    sub = {k1: 1 - s1 / (1 + s1), k2: 1 + s2}        # kappa_1 in (0, 1), kappa_2 > 1
    for wsq in (W1_SQ, W2_SQ):
        val = sp.simplify(wsq.subs(sub))
        assert val.is_positive and sp.simplify(1 - val).is_positive
    res = _chain_on("generic") + _chain_on("eps_minus")
    for d, ch in res:
        assert ch.case == "VI" and len(ch.candidates) == 4
        assert sum(_is_truth(c, d) and c.alpha_signs_ok for c in ch.candidates) == 1
    return f"0 < w_i^2 < 1; chain: case VI with the truth among the valid candidates on {len(res)} instances"


@register("eq_50", "equation", "the sign matrices S = diag(+-1, +-1) map solutions of (26) to solutions", SECTION,
          Tex(r"S \in \{\operatorname{diag}(\pm 1, \pm 1)\}"), derived_from=("eq_26",), methods=("symbolic",))
def check_eq_50():
    vv = sp.Matrix([sp.Symbol("v_1"), sp.Symbol("v_2")])
    ww = sp.Matrix([w1, w2])
    for s in SIGNS:
        S = sp.diag(*s)
        lhs = (sp.eye(2) + S * vv * (S * ww).T) * (sp.eye(2) + S * ww * (S * vv).T)
        rhs = S * (sp.eye(2) + vv * ww.T) * (sp.eye(2) + ww * vv.T) * S
        assert sp.expand(lhs - rhs) == sp.zeros(2, 2)
        assert S * DTILDE * S == DTILDE
        assert sp.expand((S * vv).T * (S * ww) - vv.T * ww) == sp.zeros(1, 1)
        assert sp.expand((S * ww).T * (S * ww) - ww.T * ww) == sp.zeros(1, 1)
    return "for all four S: (26)(i)-(iii) are invariant"


@register("eq_51", "equation", "a = (v, 0), b = (w, 0), S extended by the identity: all solutions of (14) are S a, S b",
          SECTION, Tex(r"S \leftarrow \operatorname{diag}(S, 1, \dots, 1)"), derived_from=("eq_50", "eq_26"),
          methods=("symbolic n = 2..6",))
def check_eq_51():
    for k in range(3, 7):
        av = sp.Matrix([sp.Symbol("v_1"), sp.Symbol("v_2")] + [0] * (k - 2))
        bv = sp.Matrix([w1, w2] + [0] * (k - 2))
        lD = sp.diag(*([sp.Symbol("d_1"), sp.Symbol("d_2")] + [1] * (k - 2)))
        for s in SIGNS:
            S = sp.diag(*(list(s) + [1] * (k - 2)))
            lhs = (sp.eye(k) + S * av * (S * bv).T) * (sp.eye(k) + S * bv * (S * av).T)
            rhs = S * (sp.eye(k) + av * bv.T) * (sp.eye(k) + bv * av.T) * S
            assert sp.expand(lhs - rhs) == sp.zeros(k, k) and S * lD * S == lD
    return "the extended S preserve (14) for n = 3..6"


@register("claim_cases_disjoint_complete", "claim",
          "with delta_1 <= delta_2 (so alpha_1^2 <= alpha_2^2) the six cases, V corrected, are disjoint and complete",
          SECTION, Tex(r"\{\mathrm{I}, \mathrm{II}, \mathrm{III}, \mathrm{IV}, \mathrm{V}, \mathrm{VI}\}\ \text{disjoint and complete}"), derived_from=("case_I", "case_II", "case_III",
                                                                          "case_IV", "case_V", "case_VI"),
          methods=("symbolic",))
def check_cases_complete():
    """Each of the 9 sign patterns of (kappa_1 - 1, kappa_2 - 1) compatible
    with kappa_1 <= kappa_2 falls in exactly one case; the 3 others are
    excluded by the ordering."""
    cases = {
        "I": lambda s1, s2: s1 == 0 and s2 != 0,
        "II": lambda s1, s2: s1 != 0 and s2 == 0,
        "III": lambda s1, s2: s1 == 0 and s2 == 0,
        "IV": lambda s1, s2: s1 > 0 and s2 > 0,
        "V": lambda s1, s2: s1 < 0 and s2 < 0,
        "VI": lambda s1, s2: s1 < 0 < s2,
    }
    covered = 0
    for s1, s2 in itertools.product((-1, 0, 1), repeat=2):
        hits = [c for c, f in cases.items() if f(s1, s2)]
        if s1 > s2:                       # kappa_1 > kappa_2: excluded by the ordering
            assert hits in ([], ["I"], ["II"]) and not (s1 > 0 > s2 and hits)
            continue
        assert len(hits) == 1, (s1, s2, hits)
        covered += 1
    assert covered == 6
    # the ordering is automatic: sorting the singular values ascending gives kappa_1 <= kappa_2
    assert sp.simplify(KAPPA2 - KAPPA1 - delta ** 2 * (delta2 ** 2 - delta1 ** 2) / (delta1 ** 2 * delta2 ** 2)) == 0
    return "6 ordered patterns, one case each; kappa_2 - kappa_1 has the sign of delta_2 - delta_1"


@register("claim_pairwise_negations", "claim",
          "the four candidates are pairwise negations (p, u) -> (-p, -u); U is unchanged, t and p change sign",
          SECTION, Tex(r"\lambda L\left(I - \frac{(-u)(-p)^T}{\lambda^n\varepsilon}\right) = "
                       r"\lambda L\left(I - \frac{u p^T}{\lambda^n\varepsilon}\right)"),
          derived_from=("eq_37", "eq_50"),
          methods=("symbolic general n",))
def check_pairwise_negations():
    Um = lam * L * (I - (-u) * (-p).T / (lam ** n * eps))
    assert _zero(Um - U_FORMULA)
    for s in SIGNS:
        neg = (-s[0], -s[1])
        assert neg in SIGNS
    return "U(-u, -p) = U(u, p) [every n]; S and -S pair up the four candidates"


@register("claim_37_converse", "claim",
          "the exact converse the solver relies on: a solution (a, b) of (14), through (37), solves (1) iff "
          "p^T x_i > 0 for every i; U in SO(n), (1)(ii) with alpha_i = 1/p^T x_i and (1)(i) with "
          "beta_i = lambda alpha_i mu_i > 0 then follow (L x_i = mu_i y_i, mu_i > 0)", SECTION,
          Tex(r"(14) \wedge (37) \implies \left[(1) \iff p^T x_i > 0\ \forall i\right]"),
          derived_from=("eq_10", "eq_12", "eq_14", "eq_36", "eq_37", "lemma_3"),
          methods=("symbolic general n",))
def check_37_converse():
    """Every n.  N = I + u p^T, N^-1 = I - u p^T/(1 + p.u) (rank-one algebra).
    (14)(i) through V is lambda^2 L^T L = N^T N (eq_10), so U = lambda L N^-1
    has U^T U = N^-T N^T N N^-1 = I (matrix symbols with these
    substitutions).  det U = lambda^n det L / (1 + p.u) = lambda^n eps /
    (lambda^n eps) = 1 by (14)(ii) (det lemma).  With alpha = 1/p^T x:
    p^T alpha x = 1, and U alpha x + t - lambda L alpha x = U u (1 - p^T alpha x)
    = 0 (t = U u, U N = lambda L), so beta = lambda alpha mu, positive iff alpha
    is.  Conversely a solution of (1) has alpha_i = 1/p^T x_i > 0."""
    g = Gram(["u", "p"])
    Uu, Pp = g.vec("u"), g.vec("p")
    s_ = 1 + g.dot("p", "u")
    Nm = g.eye() + g.outer(Uu, Pp)
    Ni = g.eye() - g.outer(Uu, Pp).scale(1 / s_)
    assert (Nm * Ni - g.eye()).is_zero() and (Ni * Nm - g.eye()).is_zero()
    Ns, Nis = sp.MatrixSymbol("N", n, n), sp.MatrixSymbol("N_inv", n, n)
    Um = lam * L * Nis
    e = sp.expand(Um.T * Um).subs(L.T * L, Ns.T * Ns / lam ** 2)
    e = sp.expand(e).subs(Ns * Nis, I)
    e = sp.expand(e).subs(Nis.T * Ns.T, I)
    assert e == I, e                                                     # U^T U = I
    pu, dL = sp.Symbol("p^T u", real=True), sp.Symbol("det_L", real=True)
    det_Ni = 1 - pu / (1 + pu)                                           # det(I + a b^T) = 1 + b^T a
    assert sp.simplify(det_Ni - 1 / (1 + pu)) == 0
    detU = (lam ** n * dL * det_Ni).subs(dL, eps).subs(pu, lam ** n * eps - 1)   # det L = eps, (14)(ii)
    assert sp.simplify(detU) == 1
    xx = sp.MatrixSymbol("x", n, 1)
    al = sp.Symbol("alpha", real=True, nonzero=True)
    Us = sp.MatrixSymbol("U", n, n)
    resid = Us * xx * al + Us * u - Us * (I + u * p.T) * xx * al         # U alpha x + t - U N alpha x
    assert sp.expand(resid - Us * u * (sp.Identity(1) - al * p.T * xx)) == sp.ZeroMatrix(n, 1)
    mu = sp.Symbol("mu", positive=True)
    alp = sp.Symbol("alpha", positive=True)
    assert (lam * alp * mu).is_positive and (lam * (-alp) * mu).is_negative
    return ("N N^-1 = I; U^T U = I; det U = 1; U alpha x + t = lambda L alpha x when p^T alpha x = 1; "
            "beta = lambda alpha mu > 0 iff alpha > 0 [symbolic general n]")


@register("claim_eigenbasis_choice", "claim",
          "the eigenbasis V of (15), (19), (23) is not unique whenever eigenvalues repeat; the candidates of "
          "cases I, II, VI do not depend on the choice (delta_1, delta_2 simple there, their sign absorbed by "
          "psi and S); only in case III (and pure rotation) does the choice matter", SECTION,
          Tex(r"u = w_1 e_1 + w_2 e_2,\ p = g_1 w_1 e_1 + g_2 w_2 e_2:\ "
              r"e_1 \mapsto -e_1 \equiv S = \operatorname{diag}(-1, 1)"),
          derived_from=("eq_23", "eq_37", "eq_50", "case_I", "case_VI", "erratum_43_case_III_family"),
          methods=("symbolic general n",))
def check_eigenbasis_choice():
    """Every n.  The candidates are u = w_1 e_1 + w_2 e_2, p = g_1 w_1 e_1 +
    g_2 w_2 e_2 (e_k = V^T e_k) and U, t of (37), functions of (u, p) only.
    The eigenvectors of the middle eigenvalue never enter (eq_23).  In case
    VI, kappa_1 < 1 < kappa_2 means delta_1 < delta < delta_2: delta_1,
    delta_2 are simple, e_1, e_2 unique up to sign, and e_1 -> -e_1 gives the
    candidate of S = diag(-1, 1) w (likewise e_2), so the set of four is the
    same.  In case I kappa_1 = 1 < kappa_2 gives delta_1 < delta = delta_2:
    e_1 is unique up to the sign psi, and e_2 (any unit vector of the
    (n-1)-dimensional eigenspace) has coefficient w_2 = 0.  In case III every
    V diagonalises (erratum_43_case_III_family)."""
    g1_, g2_ = sp.symbols("g_1 g_2", real=True)
    W1, W2 = sp.symbols("w_1 w_2", real=True)
    g = Gram(["e1", "e2"], {("e1", "e1"): 1, ("e2", "e2"): 1, ("e1", "e2"): 0})
    E1, E2 = g.vec("e1"), g.vec("e2")

    def cand(w_1, w_2, f1, f2):
        return f1 * w_1 + f2 * w_2, f1 * (g1_ * w_1) + f2 * (g2_ * w_2)
    for flip in ((-1, 1), (1, -1)):
        u1, p1 = cand(W1, W2, E1 * flip[0], E2 * flip[1])
        u2, p2 = cand(flip[0] * W1, flip[1] * W2, E1, E2)
        assert (u1 - u2).is_zero() and (p1 - p2).is_zero()
    uI, pI = cand(sp.Symbol("psi"), 0, E1, E2 * sp.Symbol("c"))     # case I: any e_2 in its eigenspace
    assert "e2" not in uI.simplified() and "e2" not in pI.simplified()
    assert set(sp.solve(sp.Eq(KAPPA1, 1), delta2)) == {delta}             # kappa_1 = 1 iff delta_2 = delta
    # kappa_1 - 1 has the sign of delta - delta_2, kappa_2 - 1 that of delta - delta_1 (positive factors)
    for kap, dk in ((KAPPA1, delta2), (KAPPA2, delta1)):
        assert sp.simplify(kap - 1 - (delta - dk) * ((delta + dk) / dk ** 2)) == 0
        assert ((delta + dk) / dk ** 2).is_positive
    return ("e_k -> -e_k is the sign matrix S; in case I e_2 has coefficient 0; kappa_1 < 1 < kappa_2 makes "
            "delta_1, delta_2 simple [symbolic general n]")
