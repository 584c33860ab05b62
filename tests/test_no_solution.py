"""Inputs without a solution get case "none" with the right reason."""
import pytest

from snmotion.verify import instances, solve
from snmotion.verify.result import REASONS


@pytest.mark.parametrize("n", [3, 4, 5, 6])
@pytest.mark.parametrize("kind", instances.UNSOLVABLE_KINDS)
def test_no_solution_reason(kind, n):
    if n == 3 and kind in instances.N_ONLY_ABOVE_3:
        with pytest.raises(ValueError, match="n >= 4"):
            instances.make(n, kind, 0)
        return
    for seed in range(5):
        inst = instances.make(n, kind, seed)
        r = solve(inst.x, inst.y)
        assert r.case == "none"
        assert r.reason == inst.expected_reason, (seed, r.reason, r.detail)
        assert r.reason in REASONS
        assert r.candidate_case == inst.expected_candidate_case
        assert r.solutions == []


def test_cases_IV_and_V_are_told_apart():
    assert "case IV" in solve(*_xy(instances.make(5, "case_IV", 1))).detail
    assert "case V" in solve(*_xy(instances.make(5, "case_V", 1))).detail


def _xy(inst):
    return inst.x, inst.y
