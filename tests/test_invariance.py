"""Scaling any x_i or y_i by a positive factor, or relabelling the
points, does not change the solutions (U, t, p); the depths change exactly by
the inverse factor / the permutation."""
import random

import pytest
from mpmath import mp

from snmotion.verify import instances, solve

KINDS = ["generic", "eps_minus", "case_I", "case_II"]


def _sorted_solutions(r):
    return sorted(r.solutions, key=lambda s: [float(s.t[k]) for k in range(s.t.rows)])


def _close(a, b, tol):
    return all(abs(a[k] - b[k]) < tol for k in range(len(a)))


def _flat(m):
    return [m[r, c] for r in range(m.rows) for c in range(m.cols)]


@pytest.mark.parametrize("n", [3, 4, 5, 6])
@pytest.mark.parametrize("kind", KINDS)
def test_positive_scaling_and_relabelling_leave_solutions_unchanged(kind, n):
    tol = mp.mpf(10) ** -25
    for seed in range(3):
        inst = instances.make(n, kind, seed)
        base = _sorted_solutions(solve(inst.x, inst.y, dps=40))
        rng = random.Random(seed)
        with mp.workdps(100):
            sx = [mp.mpf(rng.uniform(0.01, 100)) for _ in range(n + 1)]
            sy = [mp.mpf(rng.uniform(0.01, 100)) for _ in range(n + 1)]
            perm = list(range(n + 1))
            rng.shuffle(perm)
            x2, y2 = inst.x.copy(), inst.y.copy()
            for i in range(n + 1):
                x2[:, i] = inst.x[:, perm[i]] * sx[i]
                y2[:, i] = inst.y[:, perm[i]] * sy[i]
        other = _sorted_solutions(solve(x2, y2, dps=40))
        assert len(other) == len(base)
        with mp.workdps(60):
            _compare(base, other, sx, sy, perm, tol, n)


def _compare(base, other, sx, sy, perm, tol, n):
        for a, b in zip(base, other):
            assert _close(_flat(a.U), _flat(b.U), tol)
            assert _close(_flat(a.t), _flat(b.t), tol)
            assert _close(_flat(a.p), _flat(b.p), tol)
            for i in range(n + 1):
                assert abs(b.alpha[i] * sx[i] - a.alpha[perm[i]]) < tol * a.alpha[perm[i]]
                assert abs(b.beta[i] * sy[i] - a.beta[perm[i]]) < tol * a.beta[perm[i]]


@pytest.mark.parametrize("n", [3, 4])
def test_negating_one_direction_breaks_sign_consistency(n):
    """A negative factor is not a change of depth: it makes (5) fail."""
    inst = instances.make(n, "generic", 0)
    for i in range(n + 1):
        for which in ("x", "y"):
            x2, y2 = inst.x.copy(), inst.y.copy()
            m = x2 if which == "x" else y2
            m[:, i] = -m[:, i]
            assert solve(x2, y2).reason == "inconsistent_signs"
