"""The errata: where the printed paper is wrong or leaves a gap.

Each entry records the printed form, the corrected form, what the correction
changes, and a check that exhibits a counterexample to the printed form and
verifies the corrected one.
"""
from __future__ import annotations

import sympy as sp
from mpmath import mp

from . import data as D
from .chain import depths, run
from .classification import W1_SQ, W2_SQ
from .registry import Tex, erratum
from .translation import CIRCLE, ELLIPSE, k1, k2, w1, w2

lam_, d_i = sp.symbols("lambda delta_i", positive=True)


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


@erratum("erratum_7_sign_of_L", "(7), even n: 'choose lambda > 0 and det L = eps is given automatically' "
         "does not fix the sign of L", "4-15: reformulation",
         printed=Tex(r"n\ \mathrm{even}:\ \lambda > 0,\ \det L = \varepsilon"),
         corrected=Tex(r"\text{choose the sign of } L \text{ with } y_i^T L x_i > 0"),
         effect="for even n det(-L) = det L, so det L = eps accepts both signs; the sign must come from "
                "L x_i being a positive multiple of y_i (valid for every n)",
         derived_from=("eq_7", "lemma_3"), methods=("mpmath 60 digits",))
def check_erratum_7():
    with mp.workdps(D.WORK):
        for k in (4, 6):
            d = D.instance_data(k, "generic", 0)
            assert D.small(mp.det(-d.L) - d.eps) and D.small(mp.det(d.L) - d.eps)   # printed rule: both pass
            # with -L the lemma's lambda is negative: U + t p^T = (-lambda)(-L)
            M = d.U + d.t * d.p.T
            assert D.small(D.maxabs(M - (-d.L) * (-d.lam))) and -d.lam < 0
            # corrected rule picks L: y_i^T L x_i > 0 for all i, and never -L
            assert all((d.Y[:, i].T * d.L * d.X[:, i])[0] > 0 for i in range(k + 1))
            assert all((d.Y[:, i].T * (-d.L) * d.X[:, i])[0] < 0 for i in range(k + 1))
        d3 = D.instance_data(3, "generic", 0)
        assert D.small(mp.det(-d3.L) + d3.eps)                  # odd n: det = eps does select
    return "n = 4, 6: both +-L have det L = eps, only L has lambda > 0 (y_i^T L x_i > 0); n = 3: det selects"


@erratum("erratum_16_lambda_delta_squared", "(16): 'lambda^2 delta_i = 1' should read lambda^2 delta_i^2 = 1",
         "16: pure rotation", printed=sp.Eq(lam_ ** 2 * d_i, 1), corrected=sp.Eq(lam_ ** 2 * d_i ** 2, 1),
         effect="a misprint (D = diag(delta_i^2)); the conclusion D = I is unchanged",
         derived_from=("eq_16",), methods=("symbolic",))
def check_erratum_16_lambda():
    sub = {lam_: 2, d_i: sp.Rational(1, 2)}
    assert (lam_ ** 2 * d_i ** 2).subs(sub) == 1          # the entry of lambda^2 D = I holds
    assert (lam_ ** 2 * d_i).subs(sub) != 1               # the printed form does not follow
    return "lambda = 2, delta_i = 1/2: lambda^2 delta_i^2 = 1 but lambda^2 delta_i = 2"


@erratum("erratum_16_p_cone", "(16): p is not 'completely undetermined'; it ranges over an open cone, "
         "possibly empty", "16: pure rotation",
         printed=Tex(r"p \in \mathbb{R}^n\ \text{free}"),
         corrected=Tex(r"p \in \{p : p^T x_i > 0,\ i = 1..n+1\}"),
         effect="pure rotation has no solution at all when the x_i positively span R^n",
         derived_from=("eq_16", "eq_1"), methods=("mpmath 60 digits",))
def check_erratum_16_p():
    from ..verify import instances
    from .projective import projective_map
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "pure_rotation", 0)
            Lr = projective_map(inst.x, inst.y)
            zero = mp.matrix(k, 1)
            assert _satisfies_1(inst.x, inst.y, Lr, zero, inst.truth.p)          # corrected: p in the cone
            assert not _satisfies_1(inst.x, inst.y, Lr, zero, -inst.truth.p)     # printed: "any p" fails
            empty = instances.make(k, "no_positive_depths_pure_rotation", 0)
            Le = projective_map(empty.x, empty.y)
            assert D.small(D.maxabs(Le.T * Le - mp.eye(k))) and D.small(mp.det(Le) - 1)   # (16) holds
            c = mp.lu_solve(empty.x[:, 0:k], empty.x[:, k])
            assert all(cj < 0 for cj in c)   # x_{n+1} = X c, c < 0: 0 in the interior of the hull: no p exists
    return "p = -p_truth is not a solution; with positively spanning x_i, (16) holds and no p exists (n = 3..6)"


@erratum("erratum_19_which_delta", "(19)-(21): the paper never says which singular value is delta; it must be "
         "the middle one(s)", "17-35: non-zero translation",
         printed=Tex(r"\delta = \delta_3 = \dots = \delta_n\ \text{(unspecified)}"),
         corrected=Tex(r"\delta = \sigma_2 = \dots = \sigma_{n-1},\ \delta_1 = \sigma_1,\ \delta_2 = \sigma_n"),
         effect="for n = 3 taking the smallest or largest singular value as delta gives cases V/IV (no solution) "
                "although a solution exists; with the middle one kappa_1 <= 1 <= kappa_2 always",
         derived_from=("eq_19", "eq_35"), methods=("mpmath 60 digits",))
def check_erratum_19():
    with mp.workdps(D.WORK):
        for s in range(4):
            d = D.instance_data(3, "generic", s)
            s1, s2, s3 = d.sigma
            assert D.small(d.lam * s2 - 1)                    # the truth: delta = sigma_2
            for dl, rest, side in ((s1, (s2, s3), "V"), (s3, (s1, s2), "IV")):
                kk1, kk2 = (dl / rest[1]) ** 2, (dl / rest[0]) ** 2
                assert (kk1 < 1 and kk2 < 1) if side == "V" else (kk1 > 1 and kk2 > 1)
            kk1, kk2 = (s2 / s3) ** 2, (s2 / s1) ** 2
            assert kk1 < 1 < kk2
    return "4 instances, n = 3: delta = sigma_1 gives case V, sigma_3 case IV, sigma_2 (the truth) case VI"


@erratum("erratum_29_inverse", "(29): multiply by w^T (I + v w^T)^(-1), not w^T (I - v w^T)^(-1)",
         "17-35: non-zero translation",
         printed=Tex(r"w^T (I - v w^T)^{-1}"), corrected=Tex(r"w^T (I + v w^T)^{-1}"),
         effect="a misprint; (29)-(31) follow with the corrected factor",
         derived_from=("eq_29",), methods=("exact rational",))
def check_erratum_29():
    v = sp.Matrix([1, 2])
    w = sp.Matrix([sp.Rational(3, 5), sp.Rational(4, 5)])       # |w| = 1
    s = 1 + (v.T * w)[0]                                         # = eps delta^-n by (26)(ii)
    kap = 1 / s                                                  # eps delta^n
    Dt = (sp.eye(2) + v * w.T) * (sp.eye(2) + w * v.T)          # (26)(i)
    target = (w + v).T
    corrected = (w.T * (sp.eye(2) + v * w.T).inv()) * Dt
    printed = (w.T * (sp.eye(2) - v * w.T).inv()) * Dt
    assert corrected == target and printed != target
    assert corrected == (w.T - kap * (w.T * v)[0] * w.T) * Dt     # (29) as printed on the right
    return f"v = (1, 2), w = (3/5, 4/5): corrected gives {list(corrected)} = w^T + v^T, printed {list(printed)}"


@erratum("erratum_case_V_condition", "case V is printed with the condition of case VI; it must be "
         "alpha_1^2 < 1, alpha_2^2 < 1", "36-51: classification",
         printed=sp.And(sp.Lt(k1, 1), sp.Gt(k2, 1)), corrected=sp.And(sp.Lt(k1, 1), sp.Lt(k2, 1)),
         effect="as printed, case V ('no solution') contradicts case VI (four candidates) on the same data",
         derived_from=("case_V", "case_VI"), methods=("symbolic",))
def check_erratum_case_V():
    sub = {k1: sp.Rational(1, 2), k2: 2}                       # satisfies the printed case V condition
    w1s, w2s = W1_SQ.subs(sub), W2_SQ.subs(sub)
    assert 0 < w1s < 1 and 0 < w2s < 1
    point = {w1: sp.sqrt(w1s), w2: sp.sqrt(w2s)}
    assert CIRCLE.subs(point) == 0 and sp.simplify(ELLIPSE.subs(sub).subs(point)) == 0
    sub2 = {k1: sp.Rational(1, 2), k2: sp.Rational(3, 4)}     # corrected: both < 1
    assert W1_SQ.subs(sub2) * W2_SQ.subs(sub2) < 0
    return "kappa = (1/2, 2) meets the printed V but (35) has the real point (sqrt(2/3), sqrt(1/3)); " \
           "kappa = (1/2, 3/4): no real point"


@erratum("erratum_cases_need_ordering", "the six cases are complete only if delta_1 <= delta_2 "
         "(alpha_1^2 <= alpha_2^2), which the paper does not state", "36-51: classification",
         printed=Tex(r"\text{cases I--VI for any } \alpha_1^2, \alpha_2^2"),
         corrected=Tex(r"\delta_1 \le \delta_2\ (\alpha_1^2 \le \alpha_2^2)"),
         effect="alpha_1^2 > 1 > alpha_2^2 fits no printed case but has four real solutions; sorting the "
                "singular values removes it",
         derived_from=("claim_cases_disjoint_complete",), methods=("symbolic",))
def check_erratum_ordering():
    a1, a2 = sp.Integer(2), sp.Rational(1, 2)
    printed = {"I": a1 == 1 and a2 != 1, "II": a1 != 1 and a2 == 1, "III": a1 == 1 and a2 == 1,
               "IV": a1 > 1 and a2 > 1, "V": a1 < 1 and a2 > 1, "VI": a1 < 1 < a2}
    assert not any(printed.values())
    sub = {k1: a1, k2: a2}
    assert 0 < W1_SQ.subs(sub) < 1 and 0 < W2_SQ.subs(sub) < 1
    return "kappa = (2, 1/2): no printed case applies, yet w_1^2 = 1/3, w_2^2 = 2/3 are real"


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
def check_erratum_43():
    from ..verify import instances
    from .projective import projective_map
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
            M = mp.matrix(k, k)
            for j, uu in enumerate(us):
                M[:, j] = uu
            assert abs(mp.det(M)) > mp.mpf("1e-8")         # n independent members: no 2-plane holds them
    return "n = 3, 4: n members with linearly independent u, each satisfying (1)"


@erratum("erratum_case_III_sign_check", "case III: the paper applies no sign check; u^T x_i < 0 is needed "
         "for every i", "36-51: classification",
         printed=Tex(r"\text{all } |w| = 1 \text{ are solutions}"),
         corrected=Tex(r"u^T x_i < 0,\ i = 1..n+1"),
         effect="half of the sphere (or more) gives negative depths; the family can be empty",
         derived_from=("case_III", "eq_40"), methods=("mpmath 60 digits",))
def check_erratum_III_sign():
    from ..verify import instances
    from .projective import projective_map
    with mp.workdps(D.WORK):
        for k in (3, 4, 5, 6):
            inst = instances.make(k, "case_III", 1)
            Lr = projective_map(inst.x, inst.y)
            assert _satisfies_1(inst.x, inst.y, *_family_member(inst.x, inst.y, Lr, inst.truth.u))
            assert not _satisfies_1(inst.x, inst.y, *_family_member(inst.x, inst.y, Lr, -inst.truth.u))
    return "u_truth is a solution, -u_truth (also |w| = 1) is not, n = 3..6"


def _sign_split(limit=60):
    """The first n = 3 generic seed whose candidates passing (40) for x_1 do
    not all pass it for every x_i, and the number of solutions per seed."""
    found, counts = None, {}
    with mp.workdps(D.WORK):
        for s in range(limit):
            d = D.instance_data(3, "generic", s)
            ch = run(d.X, d.Y)
            valid = [c for c in ch.candidates if c.alpha_signs_ok]
            for c in valid:
                assert _satisfies_1(d.X, d.Y, c.U, c.t, c.p)
            counts[s] = len(valid)
            if found is None and any(c.passes_x1 and not c.alpha_signs_ok for c in ch.candidates):
                found = s
    return found, counts


@erratum("erratum_40_all_points", "(40): the sign check must be applied to every x_i, not to x_1 alone",
         "36-51: classification", printed=Tex(r"p^T x_1 > 0"),
         corrected=Tex(r"p^T x_i > 0,\ i = 1..n+1"),
         effect="a candidate that passes p^T x_1 > 0 can have another alpha_i < 0 and is then no solution",
         derived_from=("eq_40", "case_VI"), methods=("mpmath 60 digits",))
def check_erratum_40():
    found, _ = _sign_split()
    assert found is not None
    return f"n = 3 generic seed {found}: a candidate with p^T x_1 > 0 has some p^T x_j < 0"


@erratum("erratum_count_two_solutions", "'two solutions to problem (1) in the general case': there are 1 or 2",
         "36-51: classification", printed=Tex(r"N = 2"),
         corrected=Tex(r"N \in \{1, 2\}\ \text{(consistent data)}"),
         effect="the count depends on where the points lie; callers must not assume two",
         derived_from=("erratum_40_all_points", "case_VI"), methods=("mpmath 60 digits",))
def check_erratum_count():
    _, counts = _sign_split()
    seen = sorted(set(counts.values()))
    assert seen == [1, 2], seen
    ones = sum(1 for v in counts.values() if v == 1)
    return f"n = 3, {len(counts)} generic instances: {ones} with exactly 1 solution, {len(counts) - ones} with 2"
