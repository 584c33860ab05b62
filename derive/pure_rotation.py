"""Section "The case of pure rotation": (16)."""
from __future__ import annotations

import sympy as sp
from mpmath import mp

from . import data as D
from .algebra import Gram
from .reformulation import Dm, I, L, eps, lam, n
from .registry import Tex, register

SECTION = "16: pure rotation"


def _converse_16():
    """With D = I and det L = 1 no solution of (14) has b != 0 (every n >= 3):
    by (18) lambda = 1 (n >= 3 leaves some c in [a, b]^perp, and lambda^2 D c
    = c with D = I); if a, b were independent some z has b.z = 0, a.z = 1 and
    (I + a b^T)(I + b a^T) z - z = b + |b|^2 a != 0; so a = k b and
    (I + k b b^T)^2 = I forces k |b|^2 = -2, whence 1 + a^T b = -1 != 1 =
    lambda^n eps."""
    g = Gram(["a", "b", "z"], {("b", "z"): 0, ("a", "z"): 1})
    A, B, Z = g.vec("a"), g.vec("b"), g.vec("z")
    M = (g.eye() + g.outer(A, B)) * (g.eye() + g.outer(B, A))
    r = (M * Z - Z).simplified()
    assert r == {"b": 1, "a": g.dot("b", "b")}, r                 # b + |b|^2 a, non-zero
    kk = sp.Symbol("k", nonzero=True)
    g2 = Gram(["b"])
    B = g2.vec("b")
    K = g2.eye() + g2.outer(B, B).scale(kk)
    s, terms = (K * K - g2.eye()).simplified()
    coef = terms[("b", "b")]
    assert sp.factor(coef) == sp.factor(kk * (kk * g2.dot("b", "b") + 2))
    sol = sp.solve(coef, g2.dot("b", "b"))
    assert sol == [-2 / kk] and sp.simplify(1 + kk * sol[0]) == -1
    lr = sp.Symbol("lambda", positive=True)
    assert sp.solve(sp.Eq(lr ** 2, 1), lr) == [1]                  # lambda^2 D c = c with D = I, c != 0
    return ("independent a, b impossible (M z - z = b + |b|^2 a); a = k b forces 1 + a^T b = -1 != 1 "
            "[rank-one algebra, every n]")


@register("eq_16", "equation", "pure rotation (b = 0) corresponds exactly to L^T L = I, det L = 1; then U = L, t = 0",
          SECTION, (sp.Eq(L.T * L, I), sp.Eq(sp.Determinant(L), 1)),
          derived_from=("eq_14", "claim_only_trivial_solution_b0", "claim_16_converse"),
          methods=("symbolic general n", "mpmath 60 digits"))
def check_eq_16():
    """Forward: b = 0 in (14) gives lambda^2 D = I and lambda^n eps = 1; for
    lambda > 0, lambda^n > 0, so eps = -1 is impossible, eps = 1 and lambda = 1;
    then L^T L = D = I, det L = eps = 1, U = lambda L (I + u p^T)^{-1} = L.
    The converse is claim_16_converse.  Second witness: on pure-rotation
    instances L = U is orthogonal with det 1."""
    assert (lam ** n).is_positive and sp.solve(sp.Eq(lam ** n * -1, 1), lam) == []
    lr = sp.Symbol("lambda", positive=True)
    assert sp.solve(sp.Eq(lr ** 2, 1), lr) == [1]                  # lambda^2 delta_i^2 = 1 with lambda^n = 1
    assert sp.simplify((lam ** n).subs(lam, 1) - 1) == 0
    g = Gram(["u", "p"], {})
    Uu, Pp = g.vec("u"), g.vec("p")
    assert (g.eye() + g.outer(Uu * 0, Pp) - g.eye()).is_zero()      # u = 0: I + u p^T = I, so U = lambda L = L
    with mp.workdps(D.WORK):
        from ..verify import instances
        from .projective import projective_map
        for k in (3, 4, 5, 6):
            for seed in (0, 1):
                inst = instances.make(k, "pure_rotation", seed)
                Lr = projective_map(inst.x, inst.y)
                assert D.small(D.maxabs(Lr.T * Lr - mp.eye(k))) and D.small(mp.det(Lr) - 1)
                assert D.small(D.maxabs(Lr - inst.truth.U))
    return ("forward: lambda^n eps = 1 with lambda > 0 gives eps = lambda = 1, U = L [symbolic]; "
            "L = U orthogonal with det 1 on 8 pure-rotation instances")


@register("claim_16_converse", "claim",
          "the converse at (16): if L^T L = I and det L = 1, no solution has t != 0 (the paper says it "
          "'follows from (15)'; the proof uses (18), which needs n >= 3)", SECTION,
          Tex(r"L^T L = I,\ \det L = 1 \implies b = 0"), derived_from=("eq_14", "eq_18"),
          methods=("symbolic general n",))
def check_claim_16_converse():
    return _converse_16()
