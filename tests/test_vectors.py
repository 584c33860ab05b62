"""Test vectors for ports: committed, current, covering every case
and every no-solution kind, and passed by every generated backend."""
import copy
import json
from pathlib import Path

import pytest

from snmotion.verify import cbackend, instances, pybackend, vectors

VEC = Path(__file__).resolve().parent.parent / "generated" / "vectors"
NS = [3, 4, 5, 6]


def _load(n):
    return json.loads((VEC / f"snm_n{n}.json").read_text())


@pytest.mark.parametrize("n", NS)
def test_vectors_are_current(n):
    assert _load(n) == json.loads(json.dumps(vectors.build(n))), \
        "vectors are stale; run  snmotion vectors"


@pytest.mark.parametrize("n", NS)
def test_vectors_cover_every_case_and_reason(n):
    d = _load(n)
    cases = {v["expected"]["case"] for v in d["vectors"]}
    reasons = {v["expected"]["reason"] for v in d["vectors"]} - {None}
    assert cases == {"pure_rotation", "I", "II", "III", "VI", "none"}
    want = {"not_in_general_position", "inconsistent_signs", "no_positive_depths"}
    if n > 3:
        want |= {"multiplicity_fails", "no_real_intersection"}
    assert reasons == want
    assert {k for k in instances.kinds_for(n)} <= {v["kind"] for v in d["vectors"]}
    for v in d["vectors"]:
        assert len(v["x"][0][0].lstrip("-").split("e")[0].replace(".", "").lstrip("0")) <= 40


def _py(n):
    return lambda x, y: pybackend.result_json(pybackend.solve_batch([x], [y]), 0, n)


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("backend", ["c", "python"])
def test_backend_passes_the_vectors(n, backend):
    solver = cbackend.solve_json if backend == "c" else _py(n)
    assert vectors.check_backend(solver, _load(n)) == []


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("backend", ["c", "python"])
def test_backend_map_entry_point_passes_the_vectors(n, backend):
    d = _load(n)
    assert sum("map" in v for v in d["vectors"]) >= 30
    if backend == "c":
        dec = cbackend.decompose_json
    else:
        import numpy as np
        dec = lambda L, x, y: pybackend.result_json(  # noqa: E731
            pybackend.decompose_batch(np.array([L]), np.array([x]), np.array([y])), 0, n)
    assert vectors.check_map_backend(dec, d) == []


def test_vector_check_catches_a_wrong_answer():
    d = copy.deepcopy(_load(3))
    v = next(v for v in d["vectors"] if v["expected"]["case"] == "VI")
    v["expected"]["solutions"][0]["t"][0] = str(float(v["expected"]["solutions"][0]["t"][0]) + 1e-6)
    w = next(v for v in d["vectors"] if v["expected"]["reason"] == "inconsistent_signs")
    w["expected"]["reason"] = "not_in_general_position"
    fails = vectors.check_backend(cbackend.solve_json, d)
    assert len(fails) == 2 and "off by" in fails[0] and "case" in fails[1]
