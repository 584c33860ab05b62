"""The float64 backends' tolerance decisions, tested near each
boundary (general position, kappa = 1 i.e. case I, and pure rotation, whose
small-translation tests are in test_codegen.py).  Away from the tolerance
the backends agree with the reference; inside it they make the documented
decision, both the same one."""
import pytest
from mpmath import mp

from snmotion.verify import cbackend, instances, pybackend, solve
from snmotion.verify.check import compare
from snmotion.verify.linalg import to_floats

NS = [3, 4, 5, 6]


_floats = to_floats


def _both(inst):
    x, y = _floats(inst.x), _floats(inst.y)
    c = cbackend.solve_json(x, y)
    p = pybackend.result_json(pybackend.solve_batch([x], [y]), 0, inst.n)
    assert (c["case"], c["reason"], len(c["solutions"])) == (p["case"], p["reason"], len(p["solutions"]))
    return c


@pytest.mark.parametrize("n", NS)
def test_near_degenerate_points_above_the_threshold_agree(n):
    for eta in ("1e-3", "1e-5"):
        for s in range(2):
            inst = instances.make(n, "near_degenerate", s, eta=eta)
            _both(inst)
            for backend in ("c", "python"):
                cmp = compare(inst, backend)
                assert cmp.case_agrees and cmp.count_agrees, (eta, s, cmp.detail)
                assert max(cmp.errors.values()) < 1e-12 / float(eta), (eta, s, cmp.errors)


@pytest.mark.parametrize("n", NS)
def test_near_degenerate_points_below_the_threshold_are_refused(n):
    """Hadamard ratio below SNM_TOL_GP = 1e-8: not in general position for
    float64 (the reference, exact, still solves it)."""
    for s in range(2):
        inst = instances.make(n, "near_degenerate", s, eta="1e-10")
        assert solve(inst.x, inst.y, dps=30).case == "VI"
        assert _both(inst)["reason"] == "not_in_general_position"


@pytest.mark.parametrize("n", NS)
def test_near_case_I_outside_the_tolerance_agrees(n):
    """Angles down to 1e-5 (|kappa_1 - 1| ~ 1e-11, above tol_kappa =
    64 eps / h_min ~ 1e-13): case VI with both solutions, as exactly; the
    error grows like eps / angle (the square root in w_2 of (49))."""
    for angle in ("1e-2", "1e-3", "1e-5"):
        for s in range(2):
            inst = instances.make(n, "near_normal", s, angle=angle)
            _both(inst)
            cmp = compare(inst, "c")
            assert cmp.case_agrees and cmp.count_agrees, (angle, s, cmp.detail)
            assert max(cmp.errors.values()) < 1e-13 / float(angle), (angle, s, cmp.errors)


@pytest.mark.parametrize("n", NS)
def test_near_case_I_inside_the_tolerance_is_case_I_close_to_every_exact_solution(n):
    """Angle 1e-8: |kappa_1 - 1| ~ 1e-17 < tol_kappa.  Exactly it is case VI
    with two solutions about the angle apart; float64 reports case I with one
    solution, which lies within about the angle of each of them (the band is
    kept at kappa's rounding level, SNM_TOL_KAPPA, so that this distance stays
    near sqrt(64 eps / h_min), not sqrt(1e-10))."""
    for s in range(2):
        inst = instances.make(n, "near_normal", s, angle="1e-8")
        ref = solve(inst.x, inst.y, dps=60)
        assert ref.case == "VI" and len(ref.solutions) == 2
        got = _both(inst)
        assert got["case"] == "I" and len(got["solutions"]) == 1
        g = got["solutions"][0]
        with mp.workdps(60):
            for sr in ref.solutions:
                err = max(abs(float(sr.t[r]) - float(g["t"][r])) for r in range(n))
                assert 1e-10 < err < 1e-7, err
