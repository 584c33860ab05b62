"""The JSON interface end to end: instances written by the CLI, solved by the CLI."""
import json
import subprocess
import sys

import pytest
from mpmath import mp


def _cli(*args, stdin=None):
    r = subprocess.run([sys.executable, "-m", "snmotion", *args], input=stdin, capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.mark.parametrize("n,kind", [(3, "generic"), (4, "case_III"), (5, "case_I"), (6, "pure_rotation"),
                                    (4, "case_V"), (3, "inconsistent_signs")])
def test_instances_then_solve_round_trip(tmp_path, n, kind):
    probs = _cli("instances", "--n", str(n), "--kind", kind, "--seed", "1", "--count", "2")
    f = tmp_path / "p.json"
    f.write_text(probs)
    lines = _cli("solve", "--dps", "40", str(f)).splitlines()
    probs = json.loads(probs)
    assert len(lines) == len(probs) == 2
    for line, pr in zip(lines, probs):
        res = json.loads(line)
        assert res["case"] == pr["expected"]["case"]
        assert res["reason"] == pr["expected"]["reason"]
        assert res["dps"] == 40
        if "truth" not in pr:
            assert res["solutions"] == [] and res["reason_text"]
            continue
        with mp.workdps(60):
            truth_t = [mp.mpf(v) for v in pr["truth"]["t"]]
            cands = [s["t"] for s in res["solutions"]]
            if res["family"]:
                cands.append(res["family"]["member"]["t"])
                if res["family"]["kind"] == "III":
                    # the canonical member need not be the truth; the truth's u is in the family
                    assert all(mp.mpf(res["family"]["constraint"]["sign"]) * sum(
                        mp.mpf(a) * mp.mpf(b) for a, b in zip(pr["truth"]["u"], xi)) > 0
                        for xi in res["family"]["constraint"]["normals"])
                    continue
            best = min(max(abs(mp.mpf(a) - b) for a, b in zip(c, truth_t)) for c in cands)
            assert best < mp.mpf(10) ** -20
        # decimal strings at the requested precision
        s = res["solutions"][0]["U"][0][0] if res["solutions"] else res["family"]["U"][0][0]
        assert len(s.lstrip("-").split("e")[0].replace(".", "").lstrip("0")) == 40


def test_solve_reads_standard_input():
    probs = _cli("instances", "--n", "3", "--seed", "5")
    out = _cli("solve", "-", stdin=probs)
    assert json.loads(out)["case"] == "VI"


def test_run_table_prints_every_kind():
    out = _cli("run", "--n", "3", "--random", "2", "--dps", "30")
    assert "all agree" in out
    for kind in ("generic", "pure_rotation", "case_III", "no_positive_depths"):
        assert kind in out


def test_output_is_the_same_with_and_without_gmpy(tmp_path):
    """mpmath's gmpy2 backend only makes it faster: the digits are identical."""
    import os
    probs = _cli("instances", "--n", "4", "--kind", "eps_minus", "--count", "2")
    f = tmp_path / "p.json"
    f.write_text(probs)
    outs = []
    for env in ({}, {"MPMATH_NOGMPY": "1"}):
        r = subprocess.run([sys.executable, "-m", "snmotion", "solve", str(f)], capture_output=True,
                           text=True, env=dict(os.environ, **env), check=True)
        outs.append(r.stdout)
    assert outs[0] == outs[1]


def test_solve_takes_map_problems_in_every_backend(tmp_path):
    """A problem with "L" goes to the map entry point (decompose); every
    backend gives the answer the points give."""
    import json as _json

    from snmotion.verify import instances as _inst
    from snmotion.verify import solve as _solve
    from snmotion.verify.jsonio import instance_to_json, mat
    probs, expect = [], []
    for kind, seed in (("generic", 0), ("eps_minus", 1), ("case_II", 0)):
        inst = _inst.make(3, kind, seed, digits=30)
        ref = _solve(inst.x, inst.y, dps=30)
        pj = instance_to_json(inst, 30)
        with mp.workdps(50):
            probs.append({"L": mat(ref.L * -4, 30), "x": pj["x"], "y": pj["y"]})
        expect.append((ref.case, len(ref.solutions)))
    def _run(*args):
        return subprocess.run([sys.executable, "-m", "snmotion", *args], capture_output=True, text=True)

    path = tmp_path / "maps.json"
    path.write_text(_json.dumps(probs))
    for backend in ("reference", "c", "python"):
        r = _run("solve", "--backend", backend, "--dps", "30", str(path))
        assert r.returncode == 0, r.stderr
        got = [_json.loads(line) for line in r.stdout.splitlines()]
        assert [(g["case"], len(g["solutions"])) for g in got] == expect, backend
    path.write_text(_json.dumps([probs[0], {"L": [[1, 2], [3, 4]], "x": [[1], [2]]}]))
    r = _run("solve", str(path))
    assert r.returncode == 2 and "problem 1: L is 2 x 2" in r.stderr and "Traceback" not in r.stderr
    path.write_text(_json.dumps([{"L": probs[0]["L"], "y": probs[0]["y"]}]))
    r = _run("solve", str(path))
    assert r.returncode == 2 and "problem 0: missing key 'x'" in r.stderr
