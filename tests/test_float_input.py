"""Float input: the reference solves the data it is given, exactly."""
from mpmath import mp

from snmotion.verify import instances, solve
from snmotion.verify.compare import truth_error
from snmotion.verify.linalg import to_floats


_floats = to_floats


def test_n3_float_data_is_an_exact_instance_of_a_nearby_motion():
    """For n = 3 every sign-consistent input in general position has
    candidates, so float-rounded data still solves, near the truth."""
    for seed in range(10):
        inst = instances.make(3, "generic", seed)
        r = solve(_floats(inst.x), _floats(inst.y))
        assert r.case == "VI"
        e, _ = truth_error(r, inst.truth)
        assert e < 1e-9, e


def test_n4_float_data_fails_19_exactly_and_solves_with_a_tolerance():
    inst = instances.make(4, "generic", 0)
    x, y = _floats(inst.x), _floats(inst.y)
    assert solve(x, y).reason == "multiplicity_fails"     # exact arithmetic: not consistent
    r = solve(x, y, tol="1e-9")
    assert r.case == "VI"
    e, _ = truth_error(r, inst.truth)
    assert e < 1e-8, e


def test_decimal_strings_and_mpf_give_the_same_answer():
    inst = instances.make(3, "eps_minus", 2)
    with mp.workdps(90):
        xs = [[mp.nstr(inst.x[r, c], 85) for c in range(4)] for r in range(3)]
        ys = [[mp.nstr(inst.y[r, c], 85) for c in range(4)] for r in range(3)]
    a, b = solve(xs, ys), solve(inst.x, inst.y)
    assert len(a.solutions) == len(b.solutions)
    assert all(abs(sa.t[k] - sb.t[k]) < mp.mpf(10) ** -50
               for sa, sb in zip(a.solutions, b.solutions) for k in range(3))
