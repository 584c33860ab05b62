"""The generators: deterministic, consistent ground truth, the spread of
configurations the issue asks for."""
import hashlib
import json
import os
import subprocess
import sys

import pytest
from mpmath import mp

from independent import violations
from snmotion.verify import instances
from snmotion.verify import linalg as la
from snmotion.verify.jsonio import instance_to_json
from snmotion.verify.reference import solve


@pytest.mark.parametrize("n", [3, 4, 5, 6])
@pytest.mark.parametrize("kind", instances.SOLVABLE_KINDS)
def test_ground_truth_satisfies_1(kind, n):
    """The truth is built from a scene; check it against (1) directly."""
    for seed in range(3):
        inst = instances.make(n, kind, seed)
        t = inst.truth
        with mp.workdps(90):
            bad = violations(inst.x, inst.y, t.U, t.t, t.p, t.alpha, t.beta, mp.mpf(10) ** -70)
            assert not bad, bad
            if kind != "pure_rotation":
                assert abs(la.norm(t.t) - 1) < mp.mpf(10) ** -70


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_points_anywhere_and_both_sides_of_the_plane(n):
    neg_last, eps = 0, set()
    for seed in range(30):
        inst = instances.make(n, "generic", seed)
        neg_last += any(inst.x[n - 1, i] < 0 for i in range(n + 1))
        eps.add(inst.eps)
        assert instances._min_hadamard([inst.x[:, i] for i in range(n + 1)]) > instances.GP_MARGIN
    assert neg_last > 10 and eps == {1, -1}
    assert all(instances.make(n, "eps_minus", s).eps == -1 for s in range(5))
    assert all(instances.make(n, "eps_plus", s).eps == 1 for s in range(5))


def test_same_seed_same_instance_and_different_seed_different():
    a = instance_to_json(instances.make(4, "case_III", 7))
    b = instance_to_json(instances.make(4, "case_III", 7))
    c = instance_to_json(instances.make(4, "case_III", 8))
    assert a == b and a != c


def test_instances_are_byte_identical_across_hash_seeds():
    outs = set()
    for h in ("0", "1", "12345"):
        env = dict(os.environ, PYTHONHASHSEED=h)
        r = subprocess.run([sys.executable, "-m", "snmotion", "instances", "--n", "4", "--kind",
                            "generic", "--seed", "3", "--count", "2"],
                           capture_output=True, text=True, env=env, check=True)
        outs.add(r.stdout)
    assert len(outs) == 1
    inproc = [instance_to_json(instances.make(4, "generic", s)) for s in (3, 4)]
    assert json.loads(outs.pop()) == inproc


def test_unknown_kind_and_bad_n():
    with pytest.raises(ValueError, match="unknown kind"):
        instances.make(3, "case_VII")
    with pytest.raises(ValueError, match="n must be an integer >= 3"):
        instances.make(2)


def test_small_translation_goes_down_to_1e_8():
    inst = instances.make(3, "small_translation", 0, t_rel="1e-8")
    assert abs(inst.params["t_norm"] / inst.params["distance"] - mp.mpf("1e-8")) < mp.mpf(10) ** -60


def test_generic_spread_parameter_scales_the_points():
    from snmotion.verify import instances as I
    tight = I.make(3, "generic", 0, spread="0.1")
    wide = I.make(3, "generic", 0, spread="3")
    with mp.workdps(60):
        assert abs(tight.params["spread"] - mp.mpf("0.1")) < mp.mpf(10) ** -50
    assert "spread" not in I.make(3, "generic", 0).params

    def extent(inst):
        with mp.workdps(40):
            pts = [inst.x[:, i] * inst.truth.alpha[i] for i in range(4)]
            return max(la.norm(a - b) for a in pts for b in pts) / (1 / la.norm(inst.truth.p))
    assert extent(tight) < 1 < extent(wide)
    with mp.workdps(90):
        t = wide.truth
        assert not violations(wide.x, wide.y, t.U, t.t, t.p, t.alpha, t.beta, mp.mpf(10) ** -70)


# sha256 of the JSON of near_normal instances on the default side (n = 3..6,
# seeds 0 and 1, the default angle and 1e-8), as they were before the kind had
# a side: the boundary tests and the notebooks were written against them
NEAR_NORMAL_SIDE_I = "78ecf74f0486d753657b5da1110432175ed7fa49d4a03242f0811fba6a1ee3aa"


def test_near_normal_default_side_is_side_I_and_unchanged():
    kws = ({}, {"angle": "1e-8"})
    default = [instances.make(n, "near_normal", s, **kw) for n in (3, 4, 5, 6) for s in range(2) for kw in kws]
    side_i = [instances.make(n, "near_normal", s, side="I", **kw) for n in (3, 4, 5, 6) for s in range(2) for kw in kws]
    assert [instance_to_json(i) for i in default] == [instance_to_json(i) for i in side_i]
    assert all("side" not in i.params for i in default)
    h = hashlib.sha256()
    for inst in default:
        h.update(json.dumps(instance_to_json(inst), sort_keys=True).encode())
    assert h.hexdigest() == NEAR_NORMAL_SIDE_I
    with pytest.raises(ValueError, match="side must be"):
        instances.make(3, "near_normal", 0, side="III")


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_near_normal_sides_of_the_case_I_II_boundary(n):
    """side I: |1 + p^T u| < 1 and kappa_1 just below 1; side II:
    |1 + p^T u| > 1 (both signs, so both eps) and kappa_2 just above 1; the
    gap to 1 as the docstring's (|p| |u| sin angle)^2 / |1 - (1 + p^T u)^2|."""
    angle = mp.mpf("1e-3")
    for side in ("I", "II"):
        eps = set()
        for seed in range(8):
            inst = instances.make(n, "near_normal", seed, angle="1e-3", side=side)
            assert inst.params.get("side", "I") == side
            eps.add(inst.eps)
            t = inst.truth
            ref = solve(inst.x, inst.y, dps=40)
            assert ref.case == "VI" and len(ref.solutions) == 2
            k1, k2 = ref.kappa
            with mp.workdps(90):
                assert not violations(inst.x, inst.y, t.U, t.t, t.p, t.alpha, t.beta, mp.mpf(10) ** -70)
                q = 1 + la.dot(t.p, t.u)
                pred = (la.norm(t.p) * la.norm(t.u) * mp.sin(angle)) ** 2 / abs(1 - q ** 2)
                if side == "I":
                    assert 0 < q < 1 and k2 > mp.mpf("1.1")
                    gap = 1 - k1
                else:
                    assert abs(q) > 1 and k1 < mp.mpf("0.9")
                    gap = k2 - 1
                assert gap > 0 and abs(gap / pred - 1) < mp.mpf("1e-2"), (side, seed, gap, pred)
        assert eps == ({1} if side == "I" else {1, -1})
