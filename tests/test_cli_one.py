"""The one command line, ``snmotion``: every subcommand's help, the JSON
lines mode, and the rejection of entries that overflow double precision
for the float backends."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from snmotion.verify import instances
from snmotion.verify.linalg import to_floats

COMMANDS = ("solve", "decompose", "instances", "run", "vectors", "check", "report", "codegen")


def _snm(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "snmotion", *args], input=stdin, capture_output=True, text=True)


def test_top_level_help_lists_every_command_and_the_console_script_runs():
    r = _snm("--help")
    assert r.returncode == 0
    for c in COMMANDS:
        assert f"  {c} " in r.stdout, c
    exe = shutil.which("snmotion", path=str(Path(sys.executable).parent))
    assert exe is not None
    v = subprocess.run([exe, "--version"], capture_output=True, text=True)
    assert v.returncode == 0 and v.stdout.startswith("snmotion ")
    assert _snm().returncode == 2 and _snm("frobnicate").returncode == 2


@pytest.mark.parametrize("cmd", COMMANDS)
def test_every_subcommand_has_help_saying_what_it_does(cmd):
    r = _snm(cmd, "--help")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(f"usage: snmotion {cmd}")
    desc = r.stdout.split("\n\n")[1].strip()          # the paragraph after the usage
    assert len(desc.split()) >= 4, r.stdout        # a sentence, not only the usage line


def _problems(k):
    out = []
    for s in range(k):
        inst = instances.make(3, "generic", s)
        out.append({"x": to_floats(inst.x), "y": to_floats(inst.y)})
    return out


@pytest.mark.parametrize("backend", ["c", "numpy", "reference"])
def test_jsonl_streams_the_same_results_as_the_list(backend):
    probs = _problems(3)
    whole = _snm("solve", "--backend", backend, "-", stdin=json.dumps(probs))
    lines = _snm("solve", "--jsonl", "--backend", backend, "-", stdin="".join(json.dumps(p) + "\n" for p in probs))
    assert whole.returncode == 0 and lines.returncode == 0, whole.stderr + lines.stderr
    assert whole.stdout == lines.stdout and len(lines.stdout.splitlines()) == 3


@pytest.mark.parametrize("backend", ["c", "numpy"])
def test_float_backends_reject_an_entry_that_overflows_double(backend):
    p = _problems(2)
    p[1]["y"][2][3] = "1e400"
    for args, stdin in ((("-",), json.dumps(p)), (("--jsonl", "-"), "".join(json.dumps(q) + "\n" for q in p))):
        r = _snm("solve", "--backend", backend, *args, stdin=stdin)
        assert r.returncode == 2, r.stdout
        assert "problem 1" in r.stderr and "overflows double precision" in r.stderr, r.stderr
    assert _snm("solve", "--backend", "reference", "-", stdin=json.dumps(p)).returncode == 0


def _solve_json(backend, probs):
    r = _snm("solve", "--backend", backend, "-", stdin=json.dumps(probs))
    assert r.returncode == 0, r.stderr
    return [json.loads(line) for line in r.stdout.splitlines()]


def test_every_backend_writes_the_same_keys_in_the_same_order_and_solutions_alike():
    from snmotion.verify.backend_json import RESULT_KEYS, SOLUTION_KEYS
    probs = _problems(3)
    inst = instances.make(3, "pure_rotation", 0)
    probs.append({"x": to_floats(inst.x), "y": to_floats(inst.y)})
    out = {b: _solve_json(b, probs) for b in ("c", "numpy", "reference")}
    for k in range(len(probs)):
        for b, res in out.items():
            assert tuple(res[k]) == RESULT_KEYS, b
            for s in res[k]["solutions"]:
                assert tuple(s) == SOLUTION_KEYS
        c, ref = out["c"][k], out["reference"][k]
        assert len(c["solutions"]) == len(ref["solutions"])
        for sc, sr in zip(c["solutions"], ref["solutions"]):       # the same solution in the same place
            assert max(abs(float(a) - float(b)) for a, b in zip(sc["t"] + sc["p"], sr["t"] + sr["p"])) < 1e-9


def test_reference_prints_float_input_answers_correctly_rounded_to_double():
    probs = _problems(2)                          # JSON numbers: float64 input
    from decimal import Decimal                   # the same doubles as exact decimal strings
    as_text = [{k: [[str(Decimal(v)) for v in row] for row in p[k]] for k in p} for p in probs]
    floats, exact = _solve_json("reference", probs), _solve_json("reference", as_text)
    for f, e in zip(floats, exact):
        for sf, se in zip(f["solutions"], e["solutions"]):
            for q in ("U", "t", "p", "alpha", "beta"):
                vf = [v for row in sf[q] for v in (row if isinstance(row, list) else [row])]
                ve = [v for row in se[q] for v in (row if isinstance(row, list) else [row])]
                assert all(repr(float(a)) == a for a in vf)          # shortest round-trip strings
                assert [float(a) for a in vf] == [float(b) for b in ve]   # the double nearest the exact answer
                assert max(len(b.replace("-", "").replace(".", "")) for b in ve) > 40
