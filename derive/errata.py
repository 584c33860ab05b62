"""The errata: where the printed paper is wrong or leaves a gap.

Each entry records the printed form, the corrected form, what the correction
changes, and a function ``prop(form)`` that asserts the paper's statement in
the given form on the erratum's data (see ``derive.registry.erratum``): the
registered check requires the corrected form to pass and the printed form to
fail, so the counterexample is part of every run, and a test feeds the
printed form alone and expects the failure.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp
from mpmath import mp

from . import data as D
from .chain import depths, run, run_from_L
from .classification import W1_SQ, W2_SQ
from .registry import Tex, erratum
from .translation import CIRCLE, DTILDE, ELLIPSE, k1, k2, w1, w2

lam_, d_i = sp.symbols("lambda delta_i", positive=True)
FORMS = ("corrected", "printed")


def _form(form):
    if form not in FORMS:
        raise ValueError(f"form must be one of {FORMS}, got {form!r}")
    return form == "printed"


def _satisfies_1(X, Y, U, t, p):
    """Every condition of (1) for a candidate, via verify.result.check_solution
    (the one definition of (1) in the project; not the solver)."""
    from ..verify.problem import parse_problem
    from ..verify.result import check_solution
    al, be = depths(X, Y, U, t, p)
    if not all(a > 0 for a in al):
        return False
    _, fails = check_solution(parse_problem(X, Y), U, t, p, al, be, D.TOL)
    return not fails


# --------------------------------------------------------------------------
# (4)-(15)
# --------------------------------------------------------------------------

@erratum("erratum_7_sign_of_L", "(7): 'choose lambda > 0' does fix the sign of L, but lambda is unknown at (7); "
         "the paper gives no way to read that sign from the data, and for even n its data condition "
         "det L = eps holds for both +-L",
         "4-15: reformulation",
         printed=Tex(r"n\ \mathrm{even}:\ \text{choose } \lambda > 0;\ \det L = \varepsilon"),
         corrected=Tex(r"\text{the sign of } L \text{ with } y_i^T L x_i > 0\ \forall i\ "
                       r"(\text{then } \lambda > 0,\ \det L = \varepsilon)"),
         effect="the rule 'lambda > 0' names the right sign but cannot be evaluated before lambda is known; "
                "what it means on the data is that L x_i is a positive multiple of y_i (lemma (3) with "
                "alpha_i, beta_i, lambda > 0), a test valid for every n; for odd n det L = eps already selects",
         derived_from=("eq_7", "lemma_3"), methods=("mpmath 60 digits",))
def check_erratum_7(form="corrected"):
    """The data rule of each form must select exactly one of +-L, the one with
    lambda > 0 (the lemma's U + t p^T = lambda L).  Printed: the only
    condition on the data the paper states is det L = eps; for n = 4, 6 both
    signs pass it.  Corrected: y_i^T L x_i > 0 for every i.  For n = 3 the
    determinant selects (a check that the odd case is right)."""
    printed = _form(form)
    with mp.workdps(D.WORK):
        for k in (3, 4, 6):
            d = D.instance_data(k, "generic", 0)
            M = d.U + d.t * d.p.T
            for S, lam_S in ((d.L, d.lam), (-d.L, -d.lam)):
                assert D.small(D.maxabs(M - S * lam_S))               # lambda for -L is -lambda
            if printed:
                chosen = [S for S in (d.L, -d.L) if D.small(mp.det(S) - d.eps)]
            else:
                chosen = [S for S in (d.L, -d.L)
                          if all((d.Y[:, i].T * S * d.X[:, i])[0] > 0 for i in range(k + 1))]
            assert len(chosen) == 1, f"n = {k}: the rule of the {form} form admits {len(chosen)} of +-L"
            assert D.small(D.maxabs(chosen[0] - d.L)) and d.lam > 0
    return "n = 3, 4, 6: y_i^T L x_i > 0 selects the L with lambda > 0"


@erratum("erratum_15_delta_positive", "after (9) and in (15): 'delta_i != 0' must be delta_i > 0 (singular "
         "values); the paper uses delta > 0 in case III and delta = 1/lambda in (21)", "4-15: reformulation",
         printed=Tex(r"\delta_i \ne 0"), corrected=Tex(r"\delta_i > 0"),
         effect="with delta_i != 0 only, lambda^2 delta^2 = 1 also has the root delta = -1/lambda, (20) no "
                "longer gives (22) (delta = 1, delta_1 = -2, delta_2 = 1/2 for n = 3), and case III's "
                "delta^(2n) = 1 allows delta = -1",
         derived_from=("eq_15", "eq_20", "eq_21", "eq_22", "eq_42"), methods=("symbolic", "exact rational"))
def check_erratum_15_delta(form="corrected"):
    """Under the form's condition on the delta's: lambda^2 delta^2 = 1 must
    have the one root 1/lambda (21); (20) must give (22); and for n = 3
    delta^(2n) = 1 must give delta = 1 (case III)."""
    printed = _form(form)
    assume = dict(real=True, nonzero=True) if printed else dict(positive=True)
    dl, d1, d2 = (sp.Symbol(s_, **assume) for s_ in ("delta", "delta_1", "delta_2"))
    lam = sp.Symbol("lambda", positive=True)
    roots = sp.solve(sp.Eq(lam ** 2 * dl ** 2, 1), dl)
    assert roots == [1 / lam], f"lambda^2 delta^2 = 1 has the roots {roots} under the {form} condition"
    roots3 = sp.solve(sp.Eq(dl ** 6, 1), dl)
    assert roots3 == [1], f"delta^6 = 1 has the real roots {roots3}"
    # (20) => (22) for n = 3: every admissible (delta, delta_1, delta_2) from a finite exact list
    vals = [sp.Rational(v) for v in ("-2", "-1/2", "1/2", "2", "1", "-1")]
    for a_ in vals:
        for b_ in vals:
            for c_ in vals:
                if not all(sp.ask(sp.Q.positive(v)) or printed for v in (a_, b_, c_)):
                    continue
                if a_ ** 2 * b_ ** 2 * c_ ** 2 == 1:                     # (20), n = 3
                    assert b_ * c_ == 1 / a_, f"(20) holds but (22) fails: delta = {a_}, delta_1 = {b_}, delta_2 = {c_}"
    return "with delta_i > 0: one root 1/lambda, delta^6 = 1 only at 1, (20) => (22) on every exact triple"


# --------------------------------------------------------------------------
# (16)
# --------------------------------------------------------------------------

@erratum("erratum_16_lambda_delta_squared", "(16): 'lambda^2 delta_i = 1' should read lambda^2 delta_i^2 = 1",
         "16: pure rotation", printed=sp.Eq(lam_ ** 2 * d_i, 1), corrected=sp.Eq(lam_ ** 2 * d_i ** 2, 1),
         effect="a misprint (D = diag(delta_i^2)); the conclusion D = I is unchanged",
         derived_from=("eq_16",), methods=("symbolic",))
def check_erratum_16_lambda(form="corrected"):
    """The diagonal entries of lambda^2 D = I, D = diag(delta_i^2), must be the
    form's equation: at lambda = 2, delta_i = 1/2 (lambda^2 D = I holds)."""
    rel = (lam_ ** 2 * d_i) if _form(form) else (lam_ ** 2 * d_i ** 2)
    sub = {lam_: 2, d_i: sp.Rational(1, 2)}
    entry = (lam_ ** 2 * sp.diag(d_i ** 2, d_i ** 2))[0, 0]
    assert sp.simplify(entry - rel) == 0, f"the entry of lambda^2 D is {entry}, the {form} form says {rel}"
    assert entry.subs(sub) == 1 and rel.subs(sub) == 1
    return "lambda^2 D = I has the entries lambda^2 delta_i^2 = 1 (lambda = 2, delta_i = 1/2)"


@erratum("erratum_16_p_cone", "(16): p is not 'completely undetermined'; it ranges over an open cone, "
         "possibly empty", "16: pure rotation",
         printed=Tex(r"p \in \mathbb{R}^n\ \text{free}"),
         corrected=Tex(r"p \in \{p : p^T x_i > 0,\ i = 1..n+1\}"),
         effect="pure rotation has no solution at all when the x_i positively span R^n",
         derived_from=("eq_16", "eq_1"), methods=("mpmath 60 digits",))
def check_erratum_16_p(form="corrected"):
    """Every p of the form's set must give a solution (U, t) = (L, 0) of (1):
    tried on p_truth and -p_truth of pure-rotation instances, and on data
    whose x_i positively span R^n ((16) holds there, and the printed form
    offers every p)."""
    from ..verify import instances
    from .projective import projective_map
    printed = _form(form)

    def offered(X, p):
        return True if printed else all((p.T * X[:, i])[0] > 0 for i in range(X.cols))
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "pure_rotation", 0)
            Lr = projective_map(inst.x, inst.y)
            zero = mp.matrix(k, 1)
            for p in (inst.truth.p, -inst.truth.p):
                if offered(inst.x, p):
                    assert _satisfies_1(inst.x, inst.y, Lr, zero, p), f"n = {k}: an offered p is no solution"
            empty = instances.make(k, "no_positive_depths_pure_rotation", 0)
            Le = projective_map(empty.x, empty.y)
            assert D.small(D.maxabs(Le.T * Le - mp.eye(k))) and D.small(mp.det(Le) - 1)   # (16) holds
            c = mp.lu_solve(empty.x[:, 0:k], empty.x[:, k])
            assert all(cj < 0 for cj in c)    # x_(n+1) = X c, c < 0: 0 inside the hull, no p has p^T x_i > 0
            for j in range(k):
                p = empty.x[:, j]
                if offered(empty.x, p):
                    assert _satisfies_1(empty.x, empty.y, Le, mp.matrix(k, 1), p), \
                        f"n = {k}: positively spanning x_i, an offered p is no solution"
    return "p_truth solves (1), -p_truth is not offered; positively spanning x_i: no p is offered (n = 3..6)"


# --------------------------------------------------------------------------
# (17)-(35)
# --------------------------------------------------------------------------

@erratum("erratum_19_which_delta", "(19)-(21): the paper never says which singular value is delta; it must be "
         "the middle one(s)", "17-35: non-zero translation",
         printed=Tex(r"\delta = \delta_3 = \dots = \delta_n\ \text{(any } n-2 \text{ singular values)}"),
         corrected=Tex(r"\delta = \sigma_2 = \dots = \sigma_{n-1},\ \delta_1 = \sigma_1,\ \delta_2 = \sigma_n"),
         effect="for n = 3 taking the smallest or largest singular value as delta gives cases V/IV (no solution) "
                "although a solution exists; with the middle one kappa_1 <= 1 <= kappa_2 always "
                "(claim_p_perp_isotropic proves it for every n)",
         derived_from=("eq_19", "eq_35", "claim_p_perp_isotropic"), methods=("symbolic general n", "mpmath 60 digits"))
def check_erratum_19(form="corrected"):
    """Every choice of delta the form allows must give (35) a real point
    (kappa_1 <= 1 <= kappa_2) on consistent n = 3 data, which has a
    solution.  Corrected: only the middle singular value, proved by
    claim_p_perp_isotropic.  Printed: any of the three."""
    from .translation import index_bound
    ev = index_bound()
    printed = _form(form)
    with mp.workdps(D.WORK):
        for s in range(4):
            d = D.instance_data(3, "generic", s)
            assert D.small(d.lam * d.sigma[1] - 1)                    # the truth: delta = sigma_2
            for j in ((0, 1, 2) if printed else (1,)):
                dl = d.sigma[j]
                rest = [d.sigma[i] for i in range(3) if i != j]
                kk1, kk2 = (dl / rest[1]) ** 2, (dl / rest[0]) ** 2
                assert kk1 <= 1 <= kk2, f"seed {s}: delta = sigma_{j + 1} gives kappa = ({mp.nstr(kk1, 5)}, " \
                                        f"{mp.nstr(kk2, 5)}), no real point of (35)"
    return f"{ev}; delta = sigma_2 gives kappa_1 < 1 < kappa_2 on 4 instances (n = 3)"


@erratum("erratum_29_inverse", "(29): multiply by w^T (I + v w^T)^(-1), not w^T (I - v w^T)^(-1)",
         "17-35: non-zero translation",
         printed=Tex(r"w^T (I - v w^T)^{-1}"), corrected=Tex(r"w^T (I + v w^T)^{-1}"),
         effect="a misprint; (29)-(31) follow with the corrected factor",
         derived_from=("eq_29",), methods=("exact rational",))
def check_erratum_29(form="corrected"):
    """(26)(i) multiplied on the left by the form's factor must give the left
    side of (29), w^T + v^T: v = (1, 2), w = (3/5, 4/5)."""
    v = sp.Matrix([1, 2])
    w = sp.Matrix([sp.Rational(3, 5), sp.Rational(4, 5)])       # |w| = 1
    s = 1 + (v.T * w)[0]                                         # = eps delta^-n by (26)(ii)
    kap = 1 / s                                                  # eps delta^n
    Dt = (sp.eye(2) + v * w.T) * (sp.eye(2) + w * v.T)          # (26)(i)
    F = (sp.eye(2) - v * w.T).inv() if _form(form) else (sp.eye(2) + v * w.T).inv()
    got = (w.T * F) * Dt
    assert got == (w + v).T, f"the {form} factor gives {list(got)}, not w^T + v^T = {list((w + v).T)}"
    assert got == (w.T - kap * (w.T * v)[0] * w.T) * Dt          # (29) as printed on the right
    return f"v = (1, 2), w = (3/5, 4/5): w^T (I + v w^T)^-1 Dtilde = {list(got)} = w^T + v^T"


@erratum("erratum_rays_oriented", "introduction, (1): the method frees the points from being in front of the "
         "camera only if x_i, y_i are oriented rays; a pinhole camera's image point gives its ray only up to "
         "sign, and the sign tests (4)-(5) and alpha_i, beta_i > 0 then presuppose every point in front of "
         "both cameras", "1-3: problem, projective map, lemma",
         printed=Tex(r"\text{removes the restriction that all points be in front of the image plane}"),
         corrected=Tex(r"x_i, y_i \text{ oriented: } \alpha_i x_i, \beta_i y_i \text{ are the points}; "
                       r"(u_i, v_i, 1) \text{ negated for a point behind the camera}"),
         effect="with pinhole representatives a scene with a point behind a camera fails the sign test (5) or "
                "loses the true motion, although a rigid motion exists; the restriction of [5] the paper "
                "removes returns unless the ray orientation is known by other means",
         derived_from=("eq_1", "eq_4", "eq_5"), methods=("mpmath 60 digits",))
def check_erratum_rays(form="corrected"):
    """On consistent n = 3 scenes seen by cameras looking along e_3 with one
    point behind a camera (negative third coordinate of one x_i or one y_i,
    the others in front), the data written in the form's way must pass (5)
    and the chain must find the true motion among the solutions.  Printed:
    the data as an image plane gives them, the pinhole representatives
    (u, v, 1) = x_i / x_i[3]."""
    from .projective import epsilon_i
    printed = _form(form)
    used = []
    with mp.workdps(D.WORK):
        for s in range(40):
            d = D.instance_data(3, "generic", s)
            bx = [i for i in range(4) if d.X[2, i] < 0]
            by = [i for i in range(4) if d.Y[2, i] < 0]
            if len(bx) + len(by) != 1:
                continue
            behind = bx + by
            X, Y = d.X.copy(), d.Y.copy()
            if printed:
                for i in range(4):
                    X[:, i] = X[:, i] / X[2, i]
                    Y[:, i] = Y[:, i] / Y[2, i]
            e = epsilon_i(X, Y)
            assert len(set(e)) == 1, f"seed {s}: point {behind[0] + 1} behind a camera, eps_i = {e}: (5) fails"
            ch = run(X, Y)
            found = [c for c in ch.candidates if c.alpha_signs_ok and _satisfies_1(X, Y, c.U, c.t, c.p)
                     and D.small(D.maxabs(c.U - d.U)) and D.small(D.maxabs(c.t - d.t))]
            assert found, f"seed {s}: point {behind[0] + 1} behind a camera, the true motion is not found"
            used.append(s)
            if len(used) == 3:
                break
    assert len(used) == 3
    return f"oriented rays: the true motion found on seeds {used} (n = 3), each with one point behind a camera"


@erratum("erratum_50_D_tilde", "(50): 'S D S = D S S = D' must read S Dtilde S = Dtilde S S = Dtilde; D is the "
         "n x n matrix of (15), S 2 x 2 (and S, the problem's name for the isometry, is reused for the sign "
         "matrices)",
         "36-51: classification",
         printed=Tex(r"S D S = D S S = D"), corrected=Tex(r"S \tilde D S = \tilde D S S = \tilde D"),
         effect="a misprint; the invariance of (26)(i) under S holds with Dtilde",
         derived_from=("eq_50", "eq_26"), methods=("symbolic",))
def check_erratum_50(form="corrected"):
    """S X S = X S S = X must be a valid identity for each sign matrix S of
    (50), with X = D (n x n, n = 3, symbolic diagonal) or Dtilde (2 x 2)."""
    if _form(form):
        X = sp.diag(*sp.symbols("delta_1:4", positive=True)) ** 2
    else:
        X = DTILDE
    for s in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
        S = sp.diag(*s)
        try:
            lhs, mid = S * X * S, X * S * S
        except sp.ShapeError as ex:
            raise AssertionError(f"S is 2 x 2 and the {form} form's matrix {X.shape[0]} x {X.shape[1]}: {ex}")
        assert lhs == X and mid == X
    return "S Dtilde S = Dtilde S S = Dtilde for the four S"


# --------------------------------------------------------------------------
# (36)-(51) and the cases
# --------------------------------------------------------------------------

@erratum("erratum_33_alpha_two_meanings", "(33): alpha_1^2, alpha_2^2 name new quantities although alpha_i are "
         "the depths of (1), on which (40) rests in the same section; read as depths the case conditions are "
         "wrong", "36-51: classification",
         printed=Tex(r"\alpha_1^2 = 1\ \text{(case I)},\ \alpha_1 \text{ the depth of (1)}"),
         corrected=Tex(r"\kappa_1 = \delta^2/\delta_2^2 = 1\ \text{(case I)}"),
         effect="the code names the quantities of (33) kappa_1, kappa_2; alpha_i are always depths",
         derived_from=("eq_33", "case_I", "eq_40"), methods=("mpmath 60 digits",))
def check_erratum_33(form="corrected"):
    """The case-I test 'alpha_1^2 = 1' must hold on every case-I instance and
    fail on generic ones, with alpha_1 read the form's way: the depth
    alpha_1 of (1) (ground truth, |t| = 1) or kappa_1 of (33)."""
    from .chain import _f
    printed = _form(form)

    def alpha1_sq(d):
        if printed:
            return d.alpha[0] ** 2
        mid = d.sigma[1:d.n - 1]
        dl = mp.exp(mp.fsum(mp.log(v) for v in mid) / len(mid))
        return _f("kappa_1 (33)")(dl, d.sigma[0], d.sigma[-1], d.eps, d.n)
    with mp.workdps(D.WORK):
        for kind, want in (("case_I", True), ("generic", False)):
            for k in (3, 4):
                for s in (0, 1):
                    d = D.instance_data(k, kind, s)
                    got = D.small(alpha1_sq(d) - 1)
                    assert got == want, f"{kind} n = {k} seed {s}: alpha_1^2 = {mp.nstr(alpha1_sq(d), 6)}"
    return "kappa_1 = 1 exactly on the case-I instances (n = 3, 4)"


@erratum("erratum_case_V_condition", "case V is printed with the condition of case VI; it must be "
         "alpha_1^2 < 1, alpha_2^2 < 1", "36-51: classification",
         printed=sp.And(sp.Lt(k1, 1), sp.Gt(k2, 1)), corrected=sp.And(sp.Lt(k1, 1), sp.Lt(k2, 1)),
         effect="as printed, case V ('no solution') contradicts case VI (four candidates) on the same data",
         derived_from=("case_V", "case_VI"), methods=("symbolic",))
def check_erratum_case_V(form="corrected"):
    """Every kappa meeting the form's condition must leave (35) without a real
    point ('no solution'): tried on kappa = (1/2, 2) and (1/2, 3/4)."""
    cond = sp.And(sp.Lt(k1, 1), sp.Gt(k2, 1)) if _form(form) else sp.And(sp.Lt(k1, 1), sp.Lt(k2, 1))
    tried = 0
    for kk in ((sp.Rational(1, 2), 2), (sp.Rational(1, 2), sp.Rational(3, 4))):
        sub = {k1: kk[0], k2: kk[1]}
        if not cond.subs(sub):
            continue
        tried += 1
        w1s, w2s = W1_SQ.subs(sub), W2_SQ.subs(sub)
        real = w1s >= 0 and w2s >= 0
        if real:
            point = {w1: sp.sqrt(w1s), w2: sp.sqrt(w2s)}
            assert CIRCLE.subs(point) == 0 and sp.simplify(ELLIPSE.subs(sub).subs(point)) == 0
        assert not real, f"kappa = {kk} meets the {form} condition, yet (35) has the real point " \
                         f"({sp.sqrt(w1s)}, {sp.sqrt(w2s)})"
    assert tried == 1
    return "kappa = (1/2, 3/4): w_1^2 w_2^2 < 0, no real point"


@erratum("erratum_cases_need_ordering", "the six cases are complete only if delta_1 <= delta_2 "
         "(alpha_1^2 <= alpha_2^2), which the paper does not state", "36-51: classification",
         printed=Tex(r"\text{cases I--VI for any } \alpha_1^2, \alpha_2^2"),
         corrected=Tex(r"\delta_1 \le \delta_2\ (\alpha_1^2 \le \alpha_2^2)"),
         effect="alpha_1^2 > 1 > alpha_2^2 fits no printed case but (35) has four real points there; sorting "
                "the singular values removes it",
         derived_from=("claim_cases_disjoint_complete",), methods=("symbolic",))
def check_erratum_ordering(form="corrected"):
    """Every (kappa_1, kappa_2) the form admits must fall in one of the
    printed cases: kappa = (2, 1/2) (admitted only without the ordering) and
    (1/2, 2)."""
    tried = 0
    for a1, a2 in ((sp.Integer(2), sp.Rational(1, 2)), (sp.Rational(1, 2), sp.Integer(2))):
        if not _form(form) and not a1 <= a2:
            continue
        tried += 1
        printed_cases = {"I": a1 == 1 and a2 != 1, "II": a1 != 1 and a2 == 1, "III": a1 == 1 and a2 == 1,
                         "IV": a1 > 1 and a2 > 1, "V": a1 < 1 and a2 > 1, "VI": a1 < 1 < a2}
        sub = {k1: a1, k2: a2}
        real = 0 < W1_SQ.subs(sub) < 1 and 0 < W2_SQ.subs(sub) < 1
        assert any(printed_cases.values()), f"kappa = ({a1}, {a2}) fits no case (real points of (35): {real})"
    return f"{tried} ordered kappa: each fits a case"


def _family_member(X, Y, L, u):
    k = X.rows
    u = u / mp.sqrt((u.T * u)[0])
    U = L * (mp.eye(k) - 2 * u * u.T)
    return U, U * u, -2 * u


@erratum("erratum_43_case_III_family", "(43): the family of case III is the unit sphere of R^n cut by "
         "u^T x_i < 0 (dimension n-1), not a circle", "36-51: classification",
         printed=Tex(r"b = (w_1, w_2, 0, \dots, 0),\ |w| = 1"),
         corrected=Tex(r"u \in S^{n-1},\ u^T x_i < 0\ \forall i,\ U = L(I - 2uu^T),\ t = -Lu,\ p = -2u"),
         effect="L^T L = I, so every orthogonal V diagonalises it and b is any unit vector; the family has "
                "dimension n-1",
         derived_from=("case_III", "eq_43"), methods=("mpmath 60 digits",))
def check_erratum_43(form="corrected"):
    """Solutions of case-III instances (n = 3, 4): n members with linearly
    independent u, each satisfying (1).  The form's family must hold them
    all: printed, a circle in one 2-plane [V^T e_1, V^T e_2] (the plane of
    the first two members: every choice of V gives some plane, and the
    members must all lie in it); corrected, the unit sphere with
    u^T x_i < 0."""
    from ..verify import instances
    from .projective import projective_map
    printed = _form(form)
    with mp.workdps(D.WORK):
        for k in (3, 4):
            inst = instances.make(k, "case_III", 0)
            Lr = projective_map(inst.x, inst.y)
            u0 = inst.truth.u
            us = []
            for j in range(k):
                e = mp.matrix(k, 1)
                e[j] = mp.mpf("0.01")
                U, t, p = _family_member(inst.x, inst.y, Lr, u0 + e)
                assert _satisfies_1(inst.x, inst.y, U, t, p)
                us.append(-p / 2)
            if printed:
                P = mp.matrix(k, 2)
                P[:, 0], P[:, 1] = us[0], us[1]
                for uu in us[2:]:
                    coef = mp.lu_solve(P.T * P, P.T * uu)
                    assert D.small(D.maxabs(P * coef - uu)), f"n = {k}: a member's u is not in the circle's plane"
            else:
                for uu in us:
                    assert D.small((uu.T * uu)[0] - 1) and all((uu.T * inst.x[:, i])[0] < 0 for i in range(k + 1))
            M = mp.matrix(k, k)
            for j, uu in enumerate(us):
                M[:, j] = uu
            assert abs(mp.det(M)) > mp.mpf("1e-8")
    return "n = 3, 4: n members with linearly independent u, each on the sphere with u^T x_i < 0 and solving (1)"


@erratum("erratum_case_III_sign_check", "case III: the paper applies no sign check; u^T x_i < 0 is needed "
         "for every i", "36-51: classification",
         printed=Tex(r"\text{all } |w| = 1 \text{ are solutions}"),
         corrected=Tex(r"u^T x_i < 0,\ i = 1..n+1"),
         effect="half of the sphere (or more) gives negative depths; the family can be empty",
         derived_from=("case_III", "eq_40"), methods=("mpmath 60 digits",))
def check_erratum_III_sign(form="corrected"):
    """Every unit u the form admits must give a solution: tried on u_truth and
    -u_truth of case-III instances, n = 3..6."""
    from ..verify import instances
    from .projective import projective_map
    printed = _form(form)
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "case_III", 1)
            Lr = projective_map(inst.x, inst.y)
            for uu in (inst.truth.u, -inst.truth.u):
                if printed or all((uu.T * inst.x[:, i])[0] < 0 for i in range(k + 1)):
                    assert _satisfies_1(inst.x, inst.y, *_family_member(inst.x, inst.y, Lr, uu)), \
                        f"n = {k}: an admitted unit u gives no solution"
    return "u_truth is a solution, -u_truth (also |w| = 1) is not admitted, n = 3..6"


@lru_cache(maxsize=None)
def _generic_chains(limit=60):
    with mp.workdps(D.WORK):
        out = []
        for s in range(limit):
            d = D.instance_data(3, "generic", s)
            out.append((s, d, run(d.X, d.Y)))
        return out


@erratum("erratum_40_all_points", "(40): the sign check must be applied to every x_i, not to x_1 alone",
         "36-51: classification", printed=Tex(r"p^T x_1 > 0"),
         corrected=Tex(r"p^T x_i > 0,\ i = 1..n+1"),
         effect="a candidate that passes p^T x_1 > 0 can have another alpha_i < 0 and is then no solution",
         derived_from=("eq_40", "case_VI", "claim_37_converse"), methods=("mpmath 60 digits",))
def check_erratum_40(form="corrected"):
    """Every candidate passing the form's sign check must solve (1), on 60
    generic n = 3 instances."""
    printed = _form(form)
    with mp.workdps(D.WORK):
        n_ok = 0
        for s, d, ch in _generic_chains():
            for c in ch.candidates:
                if c.passes_x1 if printed else c.alpha_signs_ok:
                    assert _satisfies_1(d.X, d.Y, c.U, c.t, c.p), \
                        f"n = 3 generic seed {s}: a candidate with p^T x_1 > 0 has some p^T x_j < 0"
                    n_ok += 1
    return f"every one of the {n_ok} candidates with p^T x_i > 0 for all i solves (1) (60 instances)"


@erratum("erratum_count_two_solutions", "'two solutions to problem (1) in the general case': there are 1 or 2",
         "36-51: classification", printed=Tex(r"N = 2"),
         corrected=Tex(r"N \in \{1, 2\}\ \text{(consistent data)}"),
         effect="the count depends on where the points lie; callers must not assume two",
         derived_from=("erratum_40_all_points", "case_VI"), methods=("mpmath 60 digits",))
def check_erratum_count(form="corrected"):
    """The number of solutions of each consistent generic n = 3 instance (60)
    must lie in the form's set, and each value of the set must occur."""
    allowed = {2} if _form(form) else {1, 2}
    counts = {}
    with mp.workdps(D.WORK):
        for s, d, ch in _generic_chains():
            counts[s] = sum(1 for c in ch.candidates if c.alpha_signs_ok and _satisfies_1(d.X, d.Y, c.U, c.t, c.p))
    seen = set(counts.values())
    assert seen == allowed, f"solution counts seen {sorted(seen)}, the {form} form says {sorted(allowed)}"
    ones = sum(1 for v in counts.values() if v == 1)
    return f"n = 3, {len(counts)} generic instances: {ones} with exactly 1 solution, {len(counts) - ones} with 2"


@erratum("erratum_beta_never_checked", "the paper's chain checks alpha_i > 0 (40) but never beta_i > 0; with "
         "the sign of L that its data rule also admits for even n (-L, det(-L) = eps), it returns "
         "(-U, -t, p): U in SO(n), every alpha_i > 0, every beta_i < 0",
         "36-51: classification",
         printed=Tex(r"\text{accept a candidate when } p^T x_i > 0"),
         corrected=Tex(r"\text{and } \beta_i > 0 \text{ (automatic iff } y_i^T L x_i > 0\text{)}"),
         effect="for even n the printed chain can return motions that put every point behind the second "
                "camera; the sign rule of erratum_7_sign_of_L (or a check of beta_i) excludes them",
         derived_from=("erratum_7_sign_of_L", "claim_37_converse", "eq_40"),
         methods=("symbolic", "mpmath 60 digits"))
def check_erratum_beta(form="corrected"):
    """Run the chain from -L (det(-L) = det L = eps for even n) on n = 4, 6
    instances: every candidate the form accepts must solve (1).  Printed:
    accepted when every p^T x_i > 0 (and U in SO(n), automatic);
    corrected: and every beta_i > 0.  Symbolic part: det(-U) = (-1)^n det U
    = det U for even n."""
    nn = sp.Symbol("n", integer=True, even=True)
    assert sp.simplify((-1) ** nn) == 1
    printed = _form(form)
    accepted = 0
    with mp.workdps(D.WORK):
        for k in (4, 6):
            d = D.instance_data(k, "generic", 0)
            ch = run_from_L(d.X, d.Y, -d.L, d.eps)
            for c in ch.candidates:
                if not c.alpha_signs_ok:
                    continue
                assert D.small(D.maxabs(c.U.T * c.U - mp.eye(k))) and D.small(mp.det(c.U) - 1)
                al, be = depths(d.X, d.Y, c.U, c.t, c.p)
                if printed or all(b_ > 0 for b_ in be):
                    accepted += 1
                    assert _satisfies_1(d.X, d.Y, c.U, c.t, c.p), \
                        f"n = {k}: from -L a candidate with U in SO(n), all alpha_i > 0 has beta = " \
                        f"{[mp.nstr(b_, 4) for b_ in be]}"
            ch2 = run(d.X, d.Y)
            assert any(c.alpha_signs_ok and _satisfies_1(d.X, d.Y, c.U, c.t, c.p) for c in ch2.candidates)
    return f"from -L (n = 4, 6) no candidate has every beta_i > 0 ({accepted} accepted); from L the truth is found"


@erratum("erratum_case_I_unique", "case I: '(38) into (37) gives the unique solution' holds only when a "
         "solution exists; there is at most one, none when the candidate with p^T x_1 > 0 fails p^T x_i > 0 "
         "for another i", "36-51: classification",
         printed=Tex(r"\text{case I: exactly one solution}"),
         corrected=Tex(r"\text{case I: at most one; one iff } p^T x_i > 0\ \forall i \text{ for the } "
                       r"\psi \text{ with } p^T x_1 > 0"),
         effect="case-I data that pass (5) can have no solution: negating x_2 and y_2 of a consistent case-I "
                "instance (the same images for a pinhole camera) keeps L, eps and the case, and leaves no "
                "candidate with every depth positive",
         derived_from=("case_I", "eq_40", "erratum_40_all_points", "claim_37_converse"),
         methods=("mpmath 60 digits",))
def check_erratum_case_I(form="corrected"):
    """On case-I instances (n = 3, 4) and on the same data with (x_2, y_2)
    negated (still in general position, (5) holds, the chain finds case I):
    the number of solutions must be what the form says."""
    from .projective import epsilon_i
    printed = _form(form)
    seen = []
    with mp.workdps(D.WORK):
        for k in (3, 4):
            for s in (0, 1):
                d = D.instance_data(k, "case_I", s)
                X2, Y2 = d.X.copy(), d.Y.copy()
                X2[:, 1], Y2[:, 1] = -X2[:, 1], -Y2[:, 1]
                for X, Y in ((d.X, d.Y), (X2, Y2)):
                    assert len(set(epsilon_i(X, Y))) == 1
                    ch = run(X, Y)
                    assert ch.case == "I"
                    sols = [c for c in ch.candidates if c.alpha_signs_ok and _satisfies_1(X, Y, c.U, c.t, c.p)]
                    first = [c for c in ch.candidates if c.passes_x1]
                    if printed:
                        assert len(sols) == 1, f"case I, n = {k}, seed {s}: {len(sols)} solutions"
                    else:
                        assert len(first) == 1 and len(sols) == (1 if first[0].alpha_signs_ok else 0)
                    seen.append(len(sols))
    return f"case-I data (n = 3, 4): solution counts {seen}, one exactly when the sign check passes on every x_i"
