"""At least 200 random instances for each n = 3..6: the ground truth is
among the returned solutions to within 10^(-dps/2), and every returned
solution satisfies (1)."""
import pytest
from mpmath import mp

from conftest import DPS, GATE, assert_all_satisfy_1
from snmotion.verify import instances, solve
from snmotion.verify.compare import truth_error

N_RANDOM = 200


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_random_instances_truth_found_and_every_solution_satisfies_1(n):
    counts = {}
    worst = mp.zero
    for seed in range(N_RANDOM):
        inst = instances.make(n, "generic", seed)
        r = solve(inst.x, inst.y, dps=DPS)
        assert r.case == "VI", (seed, r.case, r.reason, r.detail)
        assert r.eps == inst.eps
        assert_all_satisfy_1(inst, r)
        e, _ = truth_error(r, inst.truth)
        assert e <= GATE, f"n={n} seed={seed}: ground truth missed by {mp.nstr(e, 3)}"
        worst = max(worst, e)
        counts[len(r.solutions)] = counts.get(len(r.solutions), 0) + 1
    # the closed form leaves 1 or 2 solutions after the sign check (40) on all points
    assert set(counts) <= {1, 2}, counts
    # both sides of the plane occur among the generic instances
    print(f"n={n}: solution counts {counts}, worst truth error {mp.nstr(worst, 3)}")


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_generic_instances_include_both_epsilons(n):
    eps = {instances.make(n, "generic", s).eps for s in range(40)}
    assert eps == {1, -1}
