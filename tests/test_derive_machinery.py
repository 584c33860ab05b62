"""The proof machinery must be able to say no: false identities are rejected."""
import sympy as sp

from snmotion.derive.algebra import Gram
from snmotion.derive.reformulation import I, _zero, n, p, t, U
from snmotion.derive import translation as T


def test_rank_one_algebra_rejects_a_wrong_sherman_morrison():
    g = Gram(["v", "w"])
    v, w = g.vec("v"), g.vec("w")
    s = 1 + g.dot("v", "w")
    right = (g.eye() + g.outer(v, w)) * (g.eye() - g.outer(v, w).scale(1 / s))
    wrong = (g.eye() + g.outer(v, w)) * (g.eye() + g.outer(v, w).scale(1 / s))
    assert (right - g.eye()).is_zero()
    assert not (wrong - g.eye()).is_zero()


def test_matrix_symbol_check_rejects_a_wrong_factorisation():
    assert _zero(U * (I + U.T * t * p.T) - (U + t * p.T), (U * U.T, I))
    assert not _zero(U * (I + U.T * t * p.T) - (U - t * p.T), (U * U.T, I))
    assert not _zero(U * (I + U.T * t * p.T) - (U + t * p.T))   # needs U U^T = I


def test_explicit_determinant_check_rejects_a_wrong_lemma():
    A = sp.Matrix(sp.symbols("a1:4"))
    B = sp.Matrix(sp.symbols("b1:4"))
    d = (sp.eye(3) + A * B.T).det(method="berkowitz")
    assert sp.expand(d - 1 - (A.T * B)[0]) == 0
    assert sp.expand(d - 1 + (A.T * B)[0]) != 0


def test_backward_reduction_of_35_rejects_a_wrong_31():
    wrong_v = ((T.eps * T.delta ** n * T.DTILDE + sp.eye(2)) * sp.Matrix([T.w1, T.w2])).subs(T.eps, 1)
    ww = sp.Matrix([T.w1, T.w2])
    E = (sp.eye(2) + wrong_v * ww.T) * (sp.eye(2) + ww * wrong_v.T) - T.DTILDE
    assert any(T._reduce_on_35(E[r, c], 1) != 0 for r in range(2) for c in range(2))
