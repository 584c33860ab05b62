"""Consistent instances at 60 digits, with the paper's quantities computed from
their ground truth, for the checks that only hold on data.

Nothing here calls the reference solver: L comes from the data by the formula
of (2) (derive.projective.projective_map), everything else from the scene the
instance was built from.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
from mpmath import mp

from ..verify import instances

DPS = 60
WORK = DPS + 20
TOL = mp.mpf(10) ** -50


@dataclass
class Data:
    inst: object
    n: int
    X: mpmath.matrix
    Y: mpmath.matrix
    U: mpmath.matrix
    t: mpmath.matrix
    p: mpmath.matrix
    u: mpmath.matrix
    alpha: list
    beta: list
    L: mpmath.matrix
    eps: int
    lam: object
    sigma: list          # singular values of L, ascending
    V: mpmath.matrix     # rows: eigenvectors of L^T L, in the order of sigma
    a: mpmath.matrix
    b: mpmath.matrix


def small(v, tol=TOL) -> bool:
    return abs(v) < tol


def maxabs(m) -> mpmath.mpf:
    return max(abs(m[r, c]) for r in range(m.rows) for c in range(m.cols))


@lru_cache(maxsize=None)
def instance_data(n: int, kind: str, seed: int) -> Data:
    from .projective import epsilon_i, projective_map
    with mp.workdps(WORK):
        inst = instances.make(n, kind, seed)
        tr = inst.truth
        X, Y = inst.x, inst.y
        L = projective_map(X, Y)
        eps_all = epsilon_i(X, Y)
        assert len(set(eps_all)) == 1
        M = tr.U + tr.t * tr.p.T
        lam = mp.fsum(M[r, c] * L[r, c] for r in range(n) for c in range(n)) / \
            mp.fsum(L[r, c] ** 2 for r in range(n) for c in range(n))
        E, Q = mp.eigsy(L.T * L)
        order = sorted(range(n), key=lambda k: E[k])
        sigma = [mp.sqrt(E[k]) for k in order]
        V = mp.matrix(n, n)
        for i, k in enumerate(order):
            for c in range(n):
                V[i, c] = Q[c, k]
        u = tr.U.T * tr.t
        return Data(inst, n, X, Y, tr.U, tr.t, tr.p, u, tr.alpha, tr.beta, L, eps_all[0], lam,
                    sigma, V, V * tr.p, V * u)


def consistent(ns=(3, 4, 5, 6), kinds=("generic", "eps_minus"), seeds=(0, 1)):
    """Data for every (n, kind, seed)."""
    return [instance_data(n, k, s) for n in ns for k in kinds for s in seeds]


def describe(ds) -> str:
    kinds = sorted({d.inst.kind for d in ds})
    ns = sorted({d.n for d in ds})
    return f"{len(ds)} instances ({', '.join(kinds)}; n = {','.join(map(str, ns))}) at {DPS} digits"
