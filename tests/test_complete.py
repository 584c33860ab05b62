"""The whole solve as IR statements (codegen/complete.py) against the
generated solver, for n = 3..6: printed as scalar C
(codegen.files.complete_c) beside snm_n<n>.c, it gives every problem the
status, case, family and count of snm_solve_n<n>, and solutions within
their error estimates, on every kind of instance (with noise), random and
degenerate data, under ASan and UBSan.  snm_solve_n<n> runs the common
path and, off it, the template's general code: two implementations of the
paths the IR writes once."""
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


NS = (3, 4, 5, 6)


@pytest.mark.parametrize("n", NS)
def test_the_program_is_well_formed_and_uses_every_label(n):
    prog = files.complete_program(n)
    used = {s.label for s in prog.statements() if isinstance(s, ir.Exit)}
    assert used == set(complete.LABELS if n == 3 else complete.LABELS_GENERAL)
    # every status the solve can end in is written by the program or its framing
    text = files.complete_c(n)
    for code in ("SNM_NO_POSITIVE_DEPTHS", "SNM_FAMILY_MEMBER_NOT_FOUND", "SNM_CASE_PURE_ROTATION", "SNM_CASE_III",
                 "SNM_CASE_I", "SNM_CASE_II", "SNM_CASE_VI", "SNM_NOT_GENERAL_POSITION", "SNM_INCONSISTENT_SIGNS",
                 "SNM_NONFINITE_INPUT"):
        assert code in text, code


def _problems(n, seeds):
    rng = random.Random(f"complete:{n}")
    out = []
    size = 2 * n * (n + 1)
    for kind in instances.kinds_for(n, boundary=True):
        for s in range(seeds):
            inst = instances.make(n, kind, s, digits=30)
            p = [float(inst.x[r, c]) for r in range(n) for c in range(n + 1)] + \
                [float(inst.y[r, c]) for r in range(n) for c in range(n + 1)]
            out.append(p)
            for noise in (1e-12, 1e-9, 1e-6, 1e-3):      # off the exact cases, across their tolerances
                out.append([v * (1 + rng.gauss(0, noise)) for v in p])
    for _ in range(1000):
        out.append([rng.gauss(0, 1) for _ in range(size)])
    specials = [0.0, 1.0, -1.0, 1e-200, 1e200, float("nan"), float("inf")]
    for _ in range(300):
        out.append([rng.choice(specials + [rng.gauss(0, 1)] * 3) for _ in range(size)])
    return out


#: the cases solved and the statuses met on each n's problems (n >= 4 also ends in the statuses of (19))
CASES = ("kase 1", "kase 2", "kase 3", "kase 4", "kase 6")
STATUSES = {3: ("status -2", "status -3", "status -4", "status -7"),
            4: ("status -2", "status -3", "status -4", "status -5", "status -6", "status -7")}


@pytest.mark.skipif(CC is None, reason="no C compiler")
@pytest.mark.parametrize("n", NS)
def test_the_whole_solve_printed_from_statements_is_snm_solve(n, tmp_path):
    src = tmp_path / f"complete_n{n}.c"
    src.write_text(files.complete_c(n))
    drv = tmp_path / "driver.c"
    drv.write_text((ROOT / "tests" / "c" / "complete.c.in").read_text().replace("@N@", str(n)))
    exe = tmp_path / "complete"
    r = subprocess.run([CC, "-std=c99", "-g", "-O0", "-fsanitize=address,undefined",
                        "-fno-sanitize-recover=all", "-I", str(GEN), str(drv), str(src), "-o", str(exe), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    problems = _problems(n, 25 if n == 3 else 12)
    blob = struct.pack("<i", len(problems)) + b"".join(struct.pack(f"<{len(p)}d", *p) for p in problems)
    r = subprocess.run([str(exe)], input=blob, capture_output=True)
    out, err = r.stdout.decode(), r.stderr.decode(errors="replace")
    assert r.returncode == 0, out + err[-3000:]
    assert "runtime error" not in err and "AddressSanitizer" not in err
    head, *rest = out.strip().splitlines()
    assert head.startswith(f"complete ok {len(problems)} ")
    counts = dict(line.rsplit(": ", 1) for line in rest)
    # every path was taken: each case solved, the family statuses and the others
    for key in CASES + STATUSES[min(n, 4)]:
        assert int(counts.get(key, 0)) > 0, (key, counts)
    identical = int(head.split()[4])
    assert 0 < identical < len(problems)        # the common path is shared; the rest differs in last bits
