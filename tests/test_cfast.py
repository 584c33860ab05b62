"""verify/cfast.py, the cffi per-call binding of the generated C: its answers
match the mpmath reference (not the C itself through another binding), its
status codes name bad input, and bad shapes raise ValueError."""
import numpy as np
import pytest

from snmotion.verify import cfast, instances, solve
from snmotion.verify.backend_json import STATUS
from snmotion.verify.linalg import to_floats


def _f(m):
    return np.array(to_floats(m))


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_cfast_matches_the_reference(n):
    f = cfast.solver(n)
    for kind in ("generic", "eps_minus", "case_I", "case_II"):
        for seed in range(3):
            inst = instances.make(n, kind, seed, digits=30)
            ref = solve(inst.x, inst.y, dps=30)
            k, U, t, p = f(_f(inst.x), _f(inst.y))
            assert k == len(ref.solutions) and U.shape == (k, n, n) and t.shape == p.shape == (k, n)
            for s in ref.solutions:
                Ur = np.array(s.U.tolist(), float)
                tr = np.array(s.t.tolist(), float).ravel()
                pr = np.array(s.p.tolist(), float).ravel()
                err = min(max(np.abs(U[j] - Ur).max(), np.abs(t[j] - tr).max(),
                              np.abs(p[j] - pr).max() / max(1.0, np.abs(pr).max())) for j in range(k))
                assert err < 1e-10, (kind, seed, err)


def test_cfast_full_result_has_the_case_and_depths():
    inst = instances.make(3, "case_II", 0, digits=30)
    k, res = cfast.solver(3, full=True)(_f(inst.x), _f(inst.y))
    assert k == 1 and res.kase == 3 and res.nsol == 1 and res.eps == 1
    assert all(res.sol[0].alpha[i] > 0 and res.sol[0].beta[i] > 0 for i in range(4))


CODE = {name: code for code, name in STATUS.items()}


def test_cfast_bad_input_gets_a_status_not_a_value():
    f = cfast.solver(3)
    inst = instances.make(3, "generic", 0, digits=30)
    x, y = _f(inst.x), _f(inst.y)
    bad = x.copy()
    bad[1, 2] = np.nan
    assert f(bad, y)[0] == CODE["non_finite_input"]
    bad = x.copy()
    bad[:, 3] = bad[:, 0] + bad[:, 1]
    assert f(bad, y)[0] == CODE["not_in_general_position"]
    bad = y.copy()
    bad[:, 0] = -bad[:, 0]
    k, U, t, p = f(x, bad)
    assert k == CODE["inconsistent_signs"] and U.shape == (0, 3, 3) and t.shape == p.shape == (0, 3)


def test_cfast_shapes_and_types():
    f = cfast.solver(3)
    with pytest.raises(ValueError, match=r"x must have shape \(3, 4\), got \(4, 3\)"):
        f(np.zeros((4, 3)), np.zeros((3, 4)))
    with pytest.raises(ValueError, match="y must have shape"):
        f(np.zeros((3, 4)), np.zeros(12))
    inst = instances.make(3, "generic", 1, digits=30)
    x, y = _f(inst.x), _f(inst.y)
    # lists, float32 and non-contiguous views are converted, with the same answer
    k, U, _, _ = f(x, y)
    k2, U2, _, _ = f(x.tolist(), np.asfortranarray(y))
    assert k == k2 and np.array_equal(U, U2)


def test_cfast_missing_n_is_named():
    with pytest.raises(cfast.CFastError, match="no generated C solver for n = 9"):
        cfast.module(9)


@pytest.mark.parametrize("n", [3, 6])
def test_fastcall_extension_matches_the_reference(n):
    """verify.fastcall (a CPython extension writing into a caller's buffer):
    the same answers as the reference, and its errors named."""
    from snmotion.verify import fastcall
    solve_into, width = fastcall.solver(n)
    out = np.empty((2, width))
    for kind in ("generic", "eps_minus", "case_II"):
        for seed in range(3):
            inst = instances.make(n, kind, seed, digits=30)
            ref = solve(inst.x, inst.y, dps=30)
            k = solve_into(_f(inst.x), _f(inst.y), out)
            assert k == len(ref.solutions)
            for s in ref.solutions:
                tr = np.array(s.t.tolist(), float).ravel()
                assert min(np.abs(out[j, n * n:n * n + n] - tr).max() for j in range(k)) < 1e-10
    x = _f(instances.make(n, "generic", 0, digits=30).x)
    bad = x.copy()
    bad[0, 0] = np.inf
    assert solve_into(bad, x, out) == CODE["non_finite_input"]
    with pytest.raises(ValueError, match="x must be a C-contiguous float64 buffer"):
        solve_into(x.astype(np.float32), x, out)
    with pytest.raises(ValueError, match="out must be a C-contiguous float64 buffer of at least"):
        solve_into(x, x, np.empty(3))
    with pytest.raises(TypeError, match="exactly 3 arguments"):
        solve_into(x, x)


@pytest.mark.parametrize("n", [3, 4])
def test_cfast_batch_matches_the_reference_and_names_bad_rows(n):
    """batch_solver: one C call for B problems; every row's status and
    solutions match the mpmath reference (the generic and special kinds), a
    garbage row gets its status without touching its neighbours, zero rows are
    fine, and bad shapes raise ValueError."""
    f = cfast.batch_solver(n)
    insts = [instances.make(n, kind, seed, digits=30)
             for kind in ("generic", "eps_minus", "case_I", "not_in_general_position") for seed in range(3)]
    X = np.array([_f(i.x) for i in insts])
    Y = np.array([_f(i.y) for i in insts])
    X[5, 0, 1] = np.inf                       # one garbage row in the middle
    status, U, t, p = f(X, Y)
    assert status.shape == (len(insts),) and U.shape == (len(insts), 2, n, n) and t.shape == p.shape == (len(insts), 2, n)
    assert status[5] == CODE["non_finite_input"]
    for b, inst in enumerate(insts):
        if b == 5:
            continue
        ref = solve(inst.x, inst.y, dps=30)
        if not ref.solutions:
            assert status[b] == CODE[ref.reason], (inst.kind, inst.seed, status[b], ref.reason)
            continue
        assert status[b] == len(ref.solutions), (inst.kind, inst.seed)
        for s in ref.solutions:
            Ur = np.array(s.U.tolist(), float)
            tr = np.array(s.t.tolist(), float).ravel()
            err = min(max(np.abs(U[b, j] - Ur).max(), np.abs(t[b, j] - tr).max()) for j in range(status[b]))
            assert err < 1e-10, (inst.kind, inst.seed, err)
        assert not U[b, status[b]:].any()     # the unused slot is zero
    assert f(np.zeros((0, n, n + 1)), np.zeros((0, n, n + 1)))[0].shape == (0,)
    with pytest.raises(ValueError, match=rf"x must have shape \(B, {n}, {n + 1}\)"):
        f(np.zeros((n, n + 1)), np.zeros((n, n + 1)))
    with pytest.raises(ValueError, match="y must have the shape of x"):
        f(X, Y[:-1])
