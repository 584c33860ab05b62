"""``snmotion check-port -- CMD ...``: an external solver against the reference.

CMD is a program that reads problems as JSON lines on standard input, one
object ``{"x": [[...]], "y": [[...]]}`` per line (n rows, n+1 columns of
JSON numbers, doubles), and writes one result per line, in order, in the
JSON layout of ``snmotion solve`` (docs/json.md): at least ``status``,
``case``, ``reason``, ``solutions`` (each with ``U`` as n rows, ``t``,
``p``, ``alpha``, ``beta``) and ``family`` (an object with ``kind``, or
null).  ``snmotion solve --backend c --jsonl -`` is such a program, and so
is each generated port's command line (generated/go/cmd/snmcheck).

The problems: the test vectors' instances (every case and status) and
``count`` fresh seeded instances per n, every kind in turn.  Each answer is
compared with the reference's at 30 digits as ``snmotion check`` compares
a backend (verify.check.compare): the case (and for "none" the reason) and
the number of solutions exactly; for well-conditioned instances the worst
error against 1e-12, as the check's gate.  Returns whether all agree.
"""
from __future__ import annotations

import json
import subprocess
import sys

from . import instances
from .check import GATE, answer_of_json, compare
from .linalg import to_floats
from .vectors import vector_instances

def problems(n: int, count: int, seed: int = 0):
    """the vectors' instances, then count seeded instances of every kind in turn"""
    kinds = instances.kinds_for(n)
    extra = [instances.make(n, kinds[k % len(kinds)], seed + k // len(kinds)) for k in range(count)]
    return vector_instances(n) + extra


def run_port(cmd, insts, timeout=1800):
    """CMD's answers (JSON dicts) for the instances, one line each."""
    lines = "".join(json.dumps({"x": [[float(v) for v in row] for row in to_floats(i.x)],
                                "y": [[float(v) for v in row] for row in to_floats(i.y)]}) + "\n"
                    for i in insts)
    r = subprocess.run(cmd, input=lines, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited with {r.returncode}: {r.stderr.strip()[-500:]}")
    out = [json.loads(line) for line in r.stdout.splitlines() if line.strip()]
    if len(out) != len(insts):
        raise RuntimeError(f"{' '.join(cmd)} wrote {len(out)} results for {len(insts)} problems")
    return out


def check(cmd, ns=(3, 4, 5, 6), count=1000, seed=0, out=sys.stdout) -> bool:
    ok = True
    print(f"{'n':>2} {'problems':>9} {'agree':>7} {'well-cond.':>10} {'worst error':>12}", file=out)
    for n in ns:
        insts = problems(n, count, seed)
        answers = run_port(cmd, insts)
        agree, wc, worst, fails = 0, 0, 0.0, []
        for inst, a in zip(insts, answers):
            c = compare(inst, answer=answer_of_json(a))
            good = c.case_agrees and c.count_agrees
            if good and c.well_conditioned:
                wc += 1
                e = max(c.errors.values())
                worst = max(worst, e)
                good = e <= GATE
            agree += good
            if not good:
                fails.append(f"  {inst.kind}/seed={inst.seed}: {c.detail or 'case ' + str(a.get('case'))}")
        print(f"{n:>2} {len(insts):>9} {agree:>7} {wc:>10} {worst:>12.2e}", file=out)
        for f in fails[:10]:
            print(f, file=out)
        ok &= agree == len(insts)
    print("all agree" if ok else "DISAGREEMENT", file=out)
    return ok
