"""Near kappa = 1 on both sides (translation towards the plane: the case I
side; away from it: case II), judged like tests/test_accuracy_scale.py
against the reference on the float64 data (verify.accuracy, family
near_kappa).  Outside the band |kappa - 1| <= tol_kappa both case VI
solutions are returned to rounding; inside it one solution (case I or II),
within about the angle of each of the two."""
import pytest

from snmotion.verify import accuracy as acc

NS = [3, 4, 5, 6]
COUNT = 2 * len(acc.KAPPA_ANGLES) * 2     # every angle, both sides, twice


def _outcomes(n, angles):
    probs = [p for p in acc.problems("near_kappa", n, COUNT) if float(p.label.split()[1]) in angles]
    assert {p.label.split()[-1] for p in probs} == {"I", "II"}
    outs = []
    for p in probs:
        ref = acc.reference_for(p)
        for b in acc.BACKENDS:
            outs.append((p, ref, acc.evaluate(p, ref, b)))
    return outs


@pytest.mark.parametrize("n", NS)
def test_outside_the_band_both_solutions_to_rounding(n):
    for p, ref, o in _outcomes(n, (1e-3, 1e-4, 1e-5)):
        what = f"n={n} {o.backend} seed {p.seed} ({p.label})"
        assert len(ref.sols) == 2 and not ref.ambiguous, what
        assert o.status == 2, f"{what}: status {o.status}"
        assert o.multiple <= 20, f"{what}: {o.multiple:.1f} x rounding {o.rounding:.2e}"


def test_inside_the_band_one_solution_near_both():
    """n = 3, angle 1e-7: the data have two case VI solutions about 1e-7 apart;
    the backends report the case I / II one, within 1e-6 of each."""
    for p, ref, o in _outcomes(3, (1e-7,)):
        what = f"{o.backend} seed {p.seed} ({p.label})"
        assert len(ref.sols) == 2, what
        assert o.status == 1, f"{what}: status {o.status}"
        got = acc.backend_answer(o.backend, p)[1]
        assert acc.answer_distance(ref.sols, got) <= 1e-6, what
