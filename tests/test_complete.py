"""The whole n = 3 solve as IR statements (codegen/complete.py) against the
generated solver: printed as scalar C (codegen.files.complete_n3_c) beside
snm_n3.c, it gives every problem the status, case, family and count of
snm_solve_n3, and solutions within their error estimates, on every kind of
instance (with noise), random and degenerate data, under ASan and UBSan.
snm_solve_n3 runs the common path and, off it, the template's general code:
two implementations of the paths the IR now writes once."""
from __future__ import annotations

import random
import shutil
import struct
import subprocess
from pathlib import Path

import pytest

from snmotion.codegen import complete, files, ir
from snmotion.verify import instances

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
CC = shutil.which("cc")


def test_the_program_is_well_formed_and_uses_every_label():
    prog = ir.prune(complete.program())
    ir.check(prog)
    used = {s.label for s in prog.statements() if isinstance(s, ir.Exit)}
    assert used == set(complete.LABELS)
    # every status the solve can end in is written by the program or its framing
    text = files.complete_n3_c()
    for code in ("SNM_NO_POSITIVE_DEPTHS", "SNM_FAMILY_MEMBER_NOT_FOUND", "SNM_CASE_PURE_ROTATION", "SNM_CASE_III",
                 "SNM_CASE_I", "SNM_CASE_II", "SNM_CASE_VI", "SNM_NOT_GENERAL_POSITION", "SNM_INCONSISTENT_SIGNS",
                 "SNM_NONFINITE_INPUT"):
        assert code in text, code


def _problems():
    rng = random.Random("complete")
    out = []
    for kind in instances.kinds_for(3, boundary=True):
        for s in range(25):
            inst = instances.make(3, kind, s, digits=30)
            p = [float(inst.x[r, c]) for r in range(3) for c in range(4)] + \
                [float(inst.y[r, c]) for r in range(3) for c in range(4)]
            out.append(p)
            for noise in (1e-12, 1e-9, 1e-6, 1e-3):      # off the exact cases, across their tolerances
                out.append([v * (1 + rng.gauss(0, noise)) for v in p])
    for _ in range(1500):
        out.append([rng.gauss(0, 1) for _ in range(24)])
    specials = [0.0, 1.0, -1.0, 1e-200, 1e200, float("nan"), float("inf")]
    for _ in range(500):
        out.append([rng.choice(specials + [rng.gauss(0, 1)] * 3) for _ in range(24)])
    return out


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_the_whole_solve_printed_from_statements_is_snm_solve_n3(tmp_path):
    src = tmp_path / "complete_n3.c"
    src.write_text(files.complete_n3_c())
    exe = tmp_path / "complete"
    r = subprocess.run([CC, "-std=c99", "-g", "-O1", "-fsanitize=address,undefined",
                        "-fno-sanitize-recover=all", "-I", str(GEN), str(ROOT / "tests" / "c" / "complete.c"),
                        str(src), "-o", str(exe), "-lm"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    problems = _problems()
    blob = struct.pack("<i", len(problems)) + b"".join(struct.pack("<24d", *p) for p in problems)
    r = subprocess.run([str(exe)], input=blob, capture_output=True)
    out, err = r.stdout.decode(), r.stderr.decode(errors="replace")
    assert r.returncode == 0, out + err[-3000:]
    assert "runtime error" not in err and "AddressSanitizer" not in err
    head, *rest = out.strip().splitlines()
    assert head.startswith(f"complete ok {len(problems)} ")
    counts = dict(line.rsplit(": ", 1) for line in rest)
    # every path was taken: each case solved, the family statuses and the others
    for kase in ("kase 1", "kase 2", "kase 3", "kase 4", "kase 6"):
        assert int(counts.get(kase, 0)) > 0, (kase, counts)
    for status in ("status -2", "status -3", "status -4", "status -7"):
        assert int(counts.get(status, 0)) > 0, (status, counts)
    identical = int(head.split()[4])
    assert 0 < identical < len(problems)        # the common path is shared; the rest differs in last bits
