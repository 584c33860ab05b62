"""Every special case of the paper (pure rotation (16), I, II, III,
both signs of epsilon, small translations): the expected case, the ground
truth among the solutions or in the family, and every solution satisfying (1)."""
import pytest
from mpmath import mp

from conftest import DPS, GATE, assert_all_satisfy_1
from snmotion.verify import FamilyError, instances, solve
from snmotion.verify.compare import solution_error, truth_error

NS = [3, 4, 5, 6]
SEEDS = range(6)


def _solve_and_check(inst):
    r = solve(inst.x, inst.y, dps=DPS)
    assert (r.case, r.reason) == (inst.expected_case, inst.expected_reason), (r.case, r.reason, r.detail)
    assert_all_satisfy_1(inst, r)
    e, _ = truth_error(r, inst.truth)
    assert e <= GATE, f"{inst.kind} n={inst.n} seed={inst.seed}: truth missed by {mp.nstr(e, 3)}"
    return r


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("kind", ["pure_rotation", "case_I", "case_II", "case_III", "eps_plus", "eps_minus"])
def test_special_case(kind, n):
    for seed in SEEDS:
        inst = instances.make(n, kind, seed)
        r = _solve_and_check(inst)
        assert r.eps == inst.eps
        if kind in ("case_I", "case_II"):
            # "the unique solution to problem (1) in this case"
            assert len(r.solutions) == 1
        if kind == "case_III":
            assert r.eps == -1 and r.family.kind == "III"
        if kind == "pure_rotation":
            assert r.eps == 1 and r.family.kind == "pure_rotation"


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("t_rel", ["1e-2", "1e-5", "1e-8"])
def test_small_translation(n, t_rel):
    for seed in range(4):
        inst = instances.make(n, "small_translation", seed, t_rel=t_rel)
        assert abs(inst.params["t_norm"] / inst.params["distance"] - mp.mpf(t_rel)) < mp.mpf(t_rel) * 1e-20
        _solve_and_check(inst)


@pytest.mark.parametrize("n", NS)
def test_pure_rotation_family_is_the_open_cone(n):
    inst = instances.make(n, "pure_rotation", 3)
    fam = solve(inst.x, inst.y).family
    with mp.workdps(DPS + 20):
        p = inst.truth.p
        # any positive multiple of p and small perturbations of it stay in the cone
        for scale in ("0.01", "1", "100"):
            m = fam.member(p * mp.mpf(scale))
            assert solution_error(m, inst.truth)["U"] < GATE
            assert all(abs(m.alpha[i] * mp.mpf(scale) - inst.truth.alpha[i]) < GATE * inst.truth.alpha[i]
                       for i in range(n + 1))
        # a p with p^T x_1 < 0 is not in the family
        x1 = inst.x[:, 0]
        bad = p - x1 * (2 * sum(p[k] * x1[k] for k in range(n)) / sum(x1[k] ** 2 for k in range(n)))
        with pytest.raises(FamilyError, match="alpha_1"):
            fam.member(bad)


@pytest.mark.parametrize("n", NS)
def test_case_III_family_is_n_minus_1_dimensional(n):
    """ERRATUM (43): the family of case III is the unit sphere of R^n cut by
    u^T x_i < 0, not a circle: members exist in n-1 independent directions
    around the truth."""
    inst = instances.make(n, "case_III", 2)
    fam = solve(inst.x, inst.y).family
    with mp.workdps(DPS + 20):
        u0 = inst.truth.u
        tangents = []
        for k in range(n):
            e = mp.matrix(n, 1)
            e[k] = mp.mpf("1e-3")
            m = fam.member(u0 + e)
            tangents.append((m.t - inst.truth.t) / mp.mpf("1e-3"))
        # the tangent vectors of t = -L u span an (n-1)-dimensional space
        T = mp.matrix(n, n)
        for j, v in enumerate(tangents):
            T[:, j] = v
        sv = sorted(mp.svd_r(T, compute_uv=False))
        assert sv[0] < mp.mpf("1e-2") and sv[1] > mp.mpf("0.1"), sv
        with pytest.raises(FamilyError):
            fam.member(-u0)        # the opposite side: u^T x_i > 0
