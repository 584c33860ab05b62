"""The float64 backends' tolerance decisions, tested near each
boundary (general position, kappa = 1 on both sides i.e. cases I and II, and
pure rotation, whose small-translation tests are in test_codegen.py).  Away
from the tolerance the backends agree with the reference; inside it they make
the documented decision, both the same one."""
import pytest
from mpmath import mp

from snmotion.verify import cbackend, instances, pybackend, solve
from snmotion.verify.check import compare
from snmotion.verify.linalg import to_floats

NS = [3, 4, 5, 6]
BACKENDS = ("c", "python")
SIDES = ("I", "II")
# Angles outside the kappa = 1 band.  |kappa - 1| is about
# (|p| |u| sin angle)^2 / |1 - (1 + p^T u)^2| (instances._near_normal): for
# these seeds 1e-11 to 7e-11 at angle 1e-5 on side I and 1e-12 to 8e-11 at
# 3e-6 on side II (up to 9e-10 at 1e-5), above tol_kappa = 8 eps cond but
# below SNM_TOL_EQ = 1e-10, where a band as wide as tol_eq would answer case
# I or II.
OUTSIDE = {"I": ("1e-2", "1e-3", "1e-5"), "II": ("1e-2", "1e-3", "1e-5", "3e-6")}


_floats = to_floats


def _both(inst, numpy_too=False):
    """The C result (and with numpy_too the numpy result and its tol_kappa),
    after checking that both backends give the same case, reason and count."""
    x, y = _floats(inst.x), _floats(inst.y)
    c = cbackend.solve_json(x, y)
    r = pybackend.solve_batch([x], [y])
    p = pybackend.result_json(r, 0, inst.n)
    assert (c["case"], c["reason"], len(c["solutions"])) == (p["case"], p["reason"], len(p["solutions"]))
    return (c, p, float(r["tol_kappa"][0])) if numpy_too else c


def _kappa_gap(inst, dps=60):
    """|kappa - 1| of the exact problem for the kappa near 1 on the
    instance's side: 1 - kappa_1 (side I) or kappa_2 - 1 (side II), > 0."""
    ref = solve(inst.x, inst.y, dps=dps)
    assert ref.case == "VI" and len(ref.solutions) == 2
    k1, k2 = ref.kappa
    with mp.workdps(dps):
        if inst.params.get("side", "I") == "I":
            assert k1 < 1 and k2 - 1 > mp.mpf("0.1")
            return ref, float(1 - k1)
        assert k2 > 1 and 1 - k1 > mp.mpf("0.1")
        return ref, float(k2 - 1)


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
    """Points 1e-10 from collinear: the condition estimate says fewer than 6
    digits (cond DBL_EPSILON > SNM_TOL_COND; n = 3: also h below SNM_TOL_GP):
    not in general position for float64 (the reference, exact, still solves it)."""
    for s in range(2):
        inst = instances.make(n, "near_degenerate", s, eta="1e-10")
        assert solve(inst.x, inst.y, dps=30).case == "VI"
        assert _both(inst)["reason"] == "not_in_general_position"


@pytest.mark.parametrize("side", SIDES)
@pytest.mark.parametrize("n", NS)
def test_near_kappa_1_outside_the_tolerance_agrees(n, side):
    """Both sides of the case I/II boundary (side I: |1 + p^T u| < 1, kappa_1
    just below 1; side II: |1 + p^T u| > 1, kappa_2 just above 1), |kappa - 1|
    from about 1e-12 (several times tol_kappa) up: case VI with both solutions,
    as exactly, from the C and the numpy backend; the error grows like
    eps / sqrt(|kappa - 1|) (the square root in w of (49)), about eps / angle."""
    for angle in OUTSIDE[side]:
        for s in range(3):
            inst = instances.make(n, "near_normal", s, angle=angle, side=side)
            _, gap = _kappa_gap(inst, dps=30)
            c, _, tol_kappa = _both(inst, numpy_too=True)
            assert gap > 2 * tol_kappa, (angle, s, gap, tol_kappa)
            assert c["case"] == "VI" and len(c["solutions"]) == 2, (angle, s)
            for backend in BACKENDS:
                cmp = compare(inst, backend)
                assert cmp.case_agrees and cmp.count_agrees, (backend, angle, s, cmp.detail)
                assert max(cmp.errors.values()) < 1e-13 / gap ** 0.5, (backend, angle, s, cmp.errors)


@pytest.mark.parametrize("side", SIDES)
@pytest.mark.parametrize("n", NS)
def test_near_kappa_1_inside_the_tolerance_is_case_I_or_II_close_to_every_exact_solution(n, side):
    """Angle 1e-8: |kappa - 1| below 1e-14 < tol_kappa on either side.
    Exactly it is case VI with two solutions about the angle apart; float64
    reports case I (side I) or II (side II) with one solution, from the C and
    the numpy backend alike, which lies within about the angle of each of them
    (the band is kept at kappa's rounding level, SNM_TOL_KAPPA, so that this
    distance stays near sqrt(8 eps cond), not sqrt(1e-10))."""
    for s in range(2):
        inst = instances.make(n, "near_normal", s, angle="1e-8", side=side)
        ref, gap = _kappa_gap(inst)
        c, p, tol_kappa = _both(inst, numpy_too=True)
        assert gap < tol_kappa / 4, (s, gap, tol_kappa)
        for got in (c, p):
            assert got["case"] == side and len(got["solutions"]) == 1
            g = got["solutions"][0]
            with mp.workdps(60):
                for sr in ref.solutions:
                    err = max(abs(float(sr.t[r]) - float(g["t"][r])) for r in range(n))
                    assert 1e-10 < err < 1e-7, (s, err)
