import os
import sys

import pytest
from mpmath import mp

sys.path.insert(0, os.path.dirname(__file__))

from independent import violations  # noqa: E402

DPS = 60
GATE = mp.mpf(10) ** (-(DPS // 2))      # ground truth within 10^(-dps/2)


def assert_all_satisfy_1(inst, result, tol=GATE):
    """Every returned solution (and the family's canonical member) satisfies (1),
    checked by tests/independent.py, not by the solver's own check."""
    sols = list(result.solutions)
    if result.family is not None and result.family.canonical is not None:
        sols.append(result.family.canonical)
    with mp.workdps(DPS + 20):
        for s in sols:
            bad = violations(inst.x, inst.y, s.U, s.t, s.p, s.alpha, s.beta, tol)
            assert not bad, f"{inst.kind} n={inst.n} seed={inst.seed} {s.label}: {bad}"
            if result.case != "pure_rotation":
                tn = mp.sqrt(mp.fsum(s.t[r] ** 2 for r in range(inst.n)))
                assert abs(tn - 1) < tol, f"|t| = {tn}, expected 1"
    return sols


@pytest.fixture
def gate():
    return GATE
