"""The float backends at every scale and on clustered points, judged by the
rounding of their input: each answer against the reference's on the float64
data, as a multiple of the rounding error measured on one-ulp perturbed copies
(``verify.accuracy``; the families and the measurement are described there,
the figures in docs/accuracy.md)."""
import numpy as np
import pytest

from snmotion.verify import accuracy as acc
from snmotion.verify import cfast

NS = [3, 4, 5, 6]
# every factor of the family once (view_scale: 14 factors x 2 views; map_scale:
# 12 factors x 2 signs x with and without y)
COUNT = {"view_scale": 2 * len(acc.VIEW_FACTORS), "view_ratio": 2 * len(acc.RATIO_EXPONENTS),
         "column_scale": 16, "map_scale": 4 * len(acc.MAP_FACTORS), "clustered": 16}
# the largest error allowed, as a multiple of the rounding error (measured
# worst cases after the change: about 4 for the point families, 25 for the
# map entry; docs/accuracy.md)
WORST = {"view_scale": 20, "view_ratio": 20, "column_scale": 20, "map_scale": 60, "clustered": 10}


def _judge(outs, worst, median=None, pessimism=3e4):
    """no refusal, no missed solution, errors within worst x the rounding
    error (where it is measured: at least 5 in 6 instances); each solution's
    error estimate (where the entry point returns it) at least the error
    made and at most pessimism x the rounding error"""
    assert outs
    mult = []
    solvable = [o for o in outs if o.ref_count]
    seeds = {o.seed for o in solvable}
    unmeasured = {o.seed for o in solvable if o.rounding is None}
    # (measured: clustered n = 5, 2 of its 13 solvable instances; every other family and n none)
    assert len(unmeasured) <= len(seeds) // 6, f"{len(unmeasured)} of {len(seeds)} instances' rounding not measured"
    for o in solvable:
        what = f"{o.family} n={o.n} {o.backend} seed {o.seed} ({o.label})"
        assert o.status > 0, f"{what}: refused with status {o.status}, the reference solves it"
        assert o.ambiguous or o.status >= o.ref_count, f"{what}: {o.status} of {o.ref_count} solutions"
        if o.estimate is not None:
            assert o.error <= o.estimate, (what, o.error, o.estimate)
        if o.rounding is None:       # no one-ulp copy solved by the reference: the error is not judged by it
            continue
        assert o.multiple <= worst, f"{what}: error {o.error:.2e} = {o.multiple:.1f} x rounding {o.rounding:.2e}"
        if o.estimate is not None:
            assert o.estimate <= pessimism * o.rounding, (what, o.error, o.estimate, o.rounding)
        mult.append(o.multiple)
    if median is not None:
        assert float(np.median(mult)) <= median, f"median multiple {np.median(mult):.2f}"


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("family", ["view_scale", "view_ratio", "column_scale"])
def test_scaled_views_and_columns_are_solved_to_rounding(family, n):
    """Per view (1e-300 .. 1e300, the least normal and nearly the largest
    double as the largest entry), views in ratio up to 1e72 with columns of
    moderate length, every column at its own scale: no refusal, no missed
    solution, errors within a small multiple of the rounding error."""
    _judge(acc.run_family(family, n, COUNT[family]), WORST[family], median=2.0)


@pytest.mark.parametrize("n", NS)
def test_map_entry_at_any_scale(n):
    """decompose(c L, x, y) and decompose(c L, x) for |c| from 1e-300 to 1e300,
    either sign."""
    # the map entry's estimate includes the depth factor max_i |p| |x_i| / p^T x_i (the error of alpha), but
    # its measured error and R are of U, t, p alone (the harness compares no depths for a map): where the depth
    # factor is large the estimate is far above R (measured: 4.4e4 x, n = 6, a depth factor of 456)
    _judge(acc.run_family("map_scale", n, COUNT["map_scale"]), WORST["map_scale"], median=10.0, pessimism=1e5)


@pytest.mark.parametrize("n", NS)
def test_clustered_points(n):
    """The n+1 points spread over 1% of the plane's distance (for n = 3 the
    minors are refined below h = 0.01; for n = 5, 6 most Hadamard ratios are
    below 1e-8, and the condition estimate, not h, decides): every instance
    solved, to rounding."""
    _judge(acc.run_family("clustered", n, COUNT["clustered"]), WORST["clustered"], median=1.0)


def test_clustered_points_batch_is_bitwise_the_single_solve():
    """The refinement's lanes in snm_solve_batch_n3 are those of snm_solve_n3."""
    probs = acc.problems("clustered", 3, 16) + acc.problems("view_scale", 3, 28)
    X = np.array([p.x for p in probs])
    Y = np.array([p.y for p in probs])
    st, U, t, p = cfast.batch_solver(3)(X, Y)
    one = cfast.solver(3)
    for j, pr in enumerate(probs):
        k, U1, t1, p1 = one(pr.x, pr.y)
        assert k == st[j]
        assert np.array_equal(U1, U[j, :max(k, 0)]) and np.array_equal(t1, t[j, :max(k, 0)])
        assert np.array_equal(p1, p[j, :max(k, 0)])


def test_scaled_views_reproducer():
    """n = 3 data whose y are about 1e-10 (before the change: two solutions off
    by 6.9e-9, or no_positive_depths): now within a small multiple of rounding."""
    x = np.array([[-0.13668430258169878, 1.6225883660423956, 2.5545932769188724, -0.3258574861488219],
                  [0.9572375382002328, 2.058530604726153, 2.3089444074355483, 0.9750141368047079],
                  [-1.395493239819994, -0.13271641070243334, -1.1499126389328602, -0.7722943737940845]])
    y = np.array([[4.896130273110478e-10, 2.428315989035403e-10, 1.1698316984353799e-10, 4.209209309842386e-10],
                  [5.1731749028501355e-11, 1.1408368941264926e-10, 4.416305163358614e-11, 7.307741758600526e-11],
                  [-1.4954543975988617e-11, -2.3404271458208504e-12, 4.42645758610727e-11, -1.0944743231973498e-10]])
    prob = acc.Problem("view_scale", 3, 0, x, y)
    ref = acc.reference_for(prob)
    assert len(ref.sols) == 2
    for b in acc.BACKENDS:
        o = acc.evaluate(prob, ref, b)
        assert o.status == 2 and o.multiple <= 10, (b, o)
