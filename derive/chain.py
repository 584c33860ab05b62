"""The closed-form solution chain, assembled from the registered expressions.

From the data (x, y) to the candidates of (1), in the order of the paper:

    eps      (4)-(5)    derive.projective.epsilon_i
    L        (2), (7)   derive.projective.projective_map
    D, V     (15)       eigen-decomposition of L^T L, ascending
    delta    (19)-(22)  the middle singular value(s); delta_1, delta_2 the outer ones
    kappa    (33)       derive.translation.KAPPA1, KAPPA2
    w        (49)       derive.classification.W1_SQ, W2_SQ; (38) in cases I, II
    v        (31)       derive.translation.G1, G2 (v_k = g_k w_k)
    S        (50)-(51)  the four sign matrices
    U, t, p  (37)       derive.classification.U_FORMULA
    check    (40)       p^T x_i > 0 for every i (erratum_40_all_points)

``EXPRESSIONS`` names every SymPy expression used; the numeric functions below
are ``sympy.lambdify`` of exactly those expressions (mpmath here; code
generation compiles the same objects to C and numpy).  Families (pure
rotation, case III) are reported, not enumerated.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from mpmath import mp

from . import classification as C
from . import translation as T
from .projective import epsilon_i, projective_map

EXPRESSIONS = {
    "kappa_1 (33)": T.KAPPA1,
    "kappa_2 (33)": T.KAPPA2,
    "w_1^2 (49)": C.W1_SQ,
    "w_2^2 (49)": C.W2_SQ,
    "g_1 (31)": T.G1,
    "g_2 (31)": T.G2,
    "lambda (21)": C.LAMBDA_OF_DELTA,
}
_ARGS = (T.delta, T.delta1, T.delta2, T.eps, T.n)


@lru_cache(maxsize=None)
def _f(name):
    expr = EXPRESSIONS[name]
    if name.startswith("w_"):
        expr = expr.subs({T.k1: T.KAPPA1, T.k2: T.KAPPA2})
    return sp.lambdify(_ARGS, expr, "mpmath")


@dataclass
class Candidate:
    label: str
    U: object
    t: object
    p: object
    alpha_signs_ok: bool
    passes_x1: bool


@dataclass
class Chain:
    case: str
    eps: int
    L: object
    sigma: list
    candidates: list


def run(X, Y, tol=mp.mpf(10) ** -30) -> Chain:
    """The chain on mpmath data at the current precision (the data must be
    sign-consistent and in general position; the checks only feed it such)."""
    e = epsilon_i(X, Y)
    assert len(set(e)) == 1, "inconsistent signs"
    return run_from_L(X, Y, projective_map(X, Y), e[0], tol)


def run_from_L(X, Y, L, eps, tol=mp.mpf(10) ** -30) -> Chain:
    """The chain from a given map L with |det L| = 1 and det L of sign eps
    (run passes the L of (2) with the sign rule; a check may pass -L)."""
    k = X.rows
    E, Q = mp.eigsy(L.T * L)
    order = sorted(range(k), key=lambda j: E[j])
    sigma = [mp.sqrt(E[j]) for j in order]
    e1, e2 = Q[:, order[0]], Q[:, order[-1]]
    if abs(sigma[0] - sigma[-1]) <= tol:
        return Chain("pure_rotation" if eps == 1 else "III", eps, L, sigma, [])
    middle = sigma[1:k - 1]
    delta = mp.exp(mp.fsum(mp.log(s) for s in middle) / len(middle))
    args = (delta, sigma[0], sigma[-1], eps, k)
    k1, k2 = _f("kappa_1 (33)")(*args), _f("kappa_2 (33)")(*args)
    g1, g2 = _f("g_1 (31)")(*args), _f("g_2 (31)")(*args)
    lam = _f("lambda (21)")(*args)
    if abs(k1 - 1) <= tol:
        case, ws = "I", [(psi, 0) for psi in (1, -1)]
    elif abs(k2 - 1) <= tol:
        case, ws = "II", [(0, psi) for psi in (1, -1)]
    else:
        case = "VI"
        w1, w2 = mp.sqrt(_f("w_1^2 (49)")(*args)), mp.sqrt(_f("w_2^2 (49)")(*args))
        ws = [(s1 * w1, s2 * w2) for s1, s2 in C.SIGNS]
    cands = []
    for w in ws:
        a = (g1 * w[0], g2 * w[1])
        p = e1 * a[0] + e2 * a[1]
        u = e1 * w[0] + e2 * w[1]
        U = lam * L * (mp.eye(k) - u * p.T / (lam ** k * eps))        # (37)
        t = U * u
        s = [(p.T * X[:, i])[0] for i in range(k + 1)]
        cands.append(Candidate(f"w = ({mp.nstr(w[0], 4)}, {mp.nstr(w[1], 4)})", U, t, p,
                               all(si > 0 for si in s), s[0] > 0))
        cands[-1].u = u
    return Chain(case, eps, L, sigma, cands)


def depths(X, Y, U, t, p):
    """alpha_i from (1)(ii) and beta_i from (1)(i) for a candidate."""
    k = X.rows
    al, be = [], []
    for i in range(k + 1):
        a_i = 1 / (p.T * X[:, i])[0]
        img = U * X[:, i] * a_i + t
        yi = Y[:, i]
        al.append(a_i)
        be.append((yi.T * img)[0] / (yi.T * yi)[0])
    return al, be
