"""The paper says two solutions remain in the generic case.  Establish the
count instead: an independent enumeration (tests/independent.py: a different
map L, every singular value tried as 1/lambda, a Lorentz-group factorisation
instead of the circle-ellipse system, both signs of L) must find exactly the
solutions the reference returns."""
import pytest
from mpmath import mp

from independent import enumerate_solutions
from snmotion.verify import instances, solve

CASES = [(3, 40), (4, 12), (5, 4), (6, 2)]
KINDS = ["generic", "eps_minus", "case_I", "case_II", "small_translation", "no_positive_depths"]


def _match(ref, ind):
    g = mp.mpf(10) ** -20
    n = ref.U.rows
    return (all(abs(ref.t[r] - ind["t"][r]) < g for r in range(n))
            and all(abs(ref.U[r, c] - ind["U"][r, c]) < g for r in range(n) for c in range(n))
            and all(abs(ref.p[r] - ind["p"][r]) < g * (1 + abs(ind["p"][r])) for r in range(n)))


@pytest.mark.parametrize("n,seeds", CASES)
@pytest.mark.parametrize("kind", KINDS)
def test_solution_count_agrees_with_independent_enumeration(kind, n, seeds):
    seen = {}
    for seed in range(seeds):
        inst = instances.make(n, kind, seed)
        r = solve(inst.x, inst.y, dps=40)
        with mp.workdps(60):
            ind = enumerate_solutions(inst.x, inst.y, mp.mpf(10) ** -25)
        assert len(ind) == len(r.solutions), (seed, len(ind), len(r.solutions))
        for s in r.solutions:
            assert sum(_match(s, o) for o in ind) == 1
        seen[len(ind)] = seen.get(len(ind), 0) + 1
    print(kind, n, "solution counts", seen)


def test_paper_count_of_two_is_not_always_right():
    """ERRATUM (final count): generic instances with exactly one solution exist
    (the second candidate left by (40) has some alpha_i < 0), as do instances
    with two."""
    counts = set()
    for seed in range(30):
        inst = instances.make(3, "generic", seed)
        counts.add(len(solve(inst.x, inst.y, dps=30).solutions))
    assert counts == {1, 2}
