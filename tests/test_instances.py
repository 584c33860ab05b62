"""The generators: deterministic, consistent ground truth, the spread of
configurations the issue asks for."""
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
