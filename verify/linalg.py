"""Small mpmath linear-algebra helpers used by the reference solver.

Everything works at the *current* mpmath precision; callers set it with
``mpmath.workdps``.  Vectors are n x 1 mpmath matrices.
"""
from __future__ import annotations

import mpmath
from mpmath import mp

__all__ = [
    "col", "cols", "drop_col", "dot", "norm", "outer", "eye", "hadamard_ratio",
    "sorted_eigsy", "max_abs", "vec", "sign", "det", "to_floats",
]


def to_floats(m: mpmath.matrix) -> list[list[float]]:
    """The matrix rounded to float64, as nested lists (rows)."""
    return [[float(m[r, c]) for c in range(m.cols)] for r in range(m.rows)]


def col(m: mpmath.matrix, j: int) -> mpmath.matrix:
    return m[:, j]


def cols(vs: list[mpmath.matrix]) -> mpmath.matrix:
    """The matrix whose columns are the given vectors."""
    n = vs[0].rows
    out = mp.matrix(n, len(vs))
    for j, v in enumerate(vs):
        for r in range(n):
            out[r, j] = v[r]
    return out


def drop_col(m: mpmath.matrix, i: int) -> mpmath.matrix:
    """(x_1 ... x^_i ... x_{n+1}): the n x n matrix without column i (0-based)."""
    return cols([m[:, j] for j in range(m.cols) if j != i])


def vec(values) -> mpmath.matrix:
    return mp.matrix([[mp.mpf(v)] for v in values])


def dot(a: mpmath.matrix, b: mpmath.matrix):
    return mp.fsum(a[k] * b[k] for k in range(a.rows))


def norm(a: mpmath.matrix):
    return mp.sqrt(mp.fsum(a[k] ** 2 for k in range(a.rows)))


def outer(a: mpmath.matrix, b: mpmath.matrix) -> mpmath.matrix:
    return a * b.T


def eye(n: int) -> mpmath.matrix:
    return mp.eye(n)


def det(m: mpmath.matrix):
    """Determinant by Gaussian elimination with partial pivoting; exactly 0 for
    an exactly singular matrix (mpmath's det fails inside LU_decomp there)."""
    n = m.rows
    a = [[m[r, c] for c in range(n)] for r in range(n)]
    d = mp.one
    for k in range(n):
        piv = max(range(k, n), key=lambda r: abs(a[r][k]))
        if a[piv][k] == 0:
            return mp.zero
        if piv != k:
            a[k], a[piv] = a[piv], a[k]
            d = -d
        d *= a[k][k]
        for r in range(k + 1, n):
            f = a[r][k] / a[k][k]
            if f:
                for c in range(k + 1, n):
                    a[r][c] -= f * a[k][c]
    return d


def max_abs(m: mpmath.matrix):
    return max(abs(m[r, c]) for r in range(m.rows) for c in range(m.cols))


def sign(v) -> int:
    return 1 if v > 0 else (-1 if v < 0 else 0)


def hadamard_ratio(m: mpmath.matrix):
    """|det M| / prod_j |m_j| for a square M with columns m_j: in [0, 1], and 0
    exactly when the columns are linearly dependent.  Scale-free: unchanged by
    scaling any column, so it measures general position independently of how
    long the direction vectors happen to be."""
    lengths = [norm(m[:, j]) for j in range(m.cols)]
    if any(l == 0 for l in lengths):
        return mp.zero
    d = abs(det(m))
    for l in lengths:
        d /= l
    return d


def sorted_eigsy(a: mpmath.matrix):
    """Eigen-decomposition of a symmetric matrix, eigenvalues ascending.

    Returns (evals, vecs) with a = vecs * diag(evals) * vecs.T, the columns of
    vecs orthonormal eigenvectors."""
    e, q = mp.eigsy(a)
    order = sorted(range(len(e)), key=lambda k: e[k])
    evals = [e[k] for k in order]
    vecs = cols([q[:, k] for k in order])
    return evals, vecs
