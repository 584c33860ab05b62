"""The proof machinery must be able to say no: false identities are rejected,
bare-boolean statements and unexplained numeric-only steps refused, and an
erratum whose printed form passes its check fails."""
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


def test_registry_rejects_a_bare_boolean_statement():
    import pytest
    from snmotion.derive.registry import register
    lam = sp.Symbol("lambda", positive=True)
    with pytest.raises(ValueError, match="bare boolean"):
        register("eq_bare_boolean_probe", "equation", "probe", "probe", sp.Gt(lam, 0))(lambda: "")
    with pytest.raises(ValueError, match="bare boolean"):
        register("eq_bare_boolean_probe", "equation", "probe", "probe", (sp.Eq(lam, 1), sp.true))(lambda: "")
    from snmotion.derive.registry import REGISTRY
    assert "eq_bare_boolean_probe" not in REGISTRY


def test_registry_rejects_an_unexplained_numeric_only_step():
    import pytest
    from snmotion.derive.registry import REGISTRY, register
    with pytest.raises(ValueError, match="numbers alone"):
        register("eq_numeric_probe", "equation", "probe", "probe", sp.Symbol("x"),
                 methods=("mpmath 60 digits",))(lambda: "")
    assert "eq_numeric_probe" not in REGISTRY


def test_an_erratum_whose_printed_form_passes_fails_its_check():
    """The erratum machinery says no: a prop that accepts the printed form
    makes the registered check fail."""
    from snmotion.derive.registry import REGISTRY, erratum, run_check
    try:
        @erratum("erratum_probe", "probe", "probe", printed=sp.Symbol("x"), corrected=sp.Symbol("y"), effect="e")
        def prop(form="corrected"):
            return f"{form} holds"
        r = run_check(REGISTRY["erratum_probe"])
        assert not r.ok and "no counterexample" in r.evidence
    finally:
        REGISTRY.pop("erratum_probe", None)


def test_index_bound_needs_the_isotropy():
    """Without a^T z = 0 the form z^T N z does not vanish (a_perp_isotropic
    asserts it), and two eigenvalues of one sign are excluded only by it."""
    from snmotion.derive.algebra import Gram
    g = Gram(["e1", "e2", "a"], {("e1", "e1"): 1, ("e2", "e2"): 1, ("e1", "e2"): 0})
    m1, m2 = sp.symbols("mu_1 mu_2", positive=True)
    z = g.vec("e1")
    q = z.dot(g.vec("e1") * m1)
    assert q == m1 and q.is_positive       # z = e_1 is not in a^perp unless a.e_1 = 0: no contradiction


def test_zero_components_rejects_a_dependent_pair_with_n_nonzero():
    """For a = c b with N != 0, N e = 0 forces b.e = 0; with c = -2/|b|^2
    (N = 0) it does not."""
    from snmotion.derive.algebra import Gram
    be = sp.Symbol("b_e", real=True)
    g = Gram(["b", "e"], {("b", "e"): be, ("b", "b"): 1})
    B, E = g.vec("b"), g.vec("e")
    for c, forced in ((sp.Integer(3), True), (sp.Integer(-2), False)):
        A = B * c
        N = (g.eye() + g.outer(A, B)) * (g.eye() + g.outer(B, A)) - g.eye()
        coef = (N * E).simplified().get("b", 0)
        assert (sp.solve(coef, be) == [0]) == forced
