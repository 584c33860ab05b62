"""``snmotion check-port -- CMD ...``: an external solver against the reference.

CMD is a program that reads problems as JSON lines on standard input, one
object ``{"x": [[...]], "y": [[...]]}`` per line (n rows, n+1 columns of
JSON numbers, doubles), and writes one result per line, in order, in the
JSON layout of ``snmotion solve`` (docs/json.md): at least ``status``,
``case``, ``reason``, ``solutions`` (each with ``U`` as n rows, ``t``,
``p``, ``alpha``, ``beta``) and ``family`` (an object with ``kind``, or
null).  ``snmotion solve --backend c --jsonl -`` is such a program, and so
is each generated port's command line (generated/go/cmd/snmcheck).

A line with ``"L"`` is a problem of the map entry point,
``{"L": [[...]], "x": [[...]], "y": [[...]] or null}`` (L n x n, x and y n
rows and m columns): the program answers it as decompose(L, x, y) does, in
the same layout.  With ``maps`` (the default) each instance whose reference
has a map L is sent once more as such a problem: L rounded to double and
scaled by 3e2 or -2.5 (both signs of the sign rule), with y (and some with
extreme lengths or a singular L: ``map_problems``; without y,
beta_i is the depth along L x_i, not along y_i: a port's own tests compare
that path with the path with y).  L is the instance's map rounded, so the
answer is compared with the reference's answer for the instance's points, as the vectors' map entries
are: a float64 program sees the rounding of L at its own tolerances, which
the reference at 30 digits would not (exact case II data, say, whose L
rounded to double has no longer n-2 equal singular values to 30 digits).

The problems: the test vectors' instances (every case and status) and
``count`` fresh seeded instances per n, every kind in turn.  Each answer is
compared with the reference's at 30 digits as ``snmotion check`` compares
a backend (verify.check.compare): the case (and for "none" the reason) and
the number of solutions exactly; for well-conditioned instances the worst
error against 1e-12, as the check's gate.  Returns whether all agree.
"""
from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys

from mpmath import mp

from . import instances
from .check import GATE, answer_of_json, compare
from .linalg import to_floats
from .reference import decompose as reference_decompose, solve as reference_solve
from .vectors import vector_instances

#: the map problems' scales, in turn (the sign rule sees both signs of L)
MAP_SCALES = (3e2, -2.5)

def problems(n: int, count: int, seed: int = 0):
    """the vectors' instances, then count seeded instances of every kind in turn"""
    kinds = instances.kinds_for(n)
    extra = [instances.make(n, kinds[k % len(kinds)], seed + k // len(kinds)) for k in range(count)]
    return vector_instances(n) + extra


def _floats(m):
    return [[float(v) for v in row] for row in to_floats(m)]


def map_problems(insts, refs, dps=30):
    """For each instance whose reference (refs: the reference's results at
    dps digits) has a map: (the instance, the map problem, the reference's
    result).  Every fourth such instance also with its points at extreme
    lengths (x_0 times 2^600, y_1 times 2^-600, exactly: the instance so
    scaled, and its reference's depths alpha_0, beta_1 with it); the first generic one also with a
    singular L (two rows equal, exactly: the reference's decompose says so)."""
    out, singular, k = [], False, -1
    for inst, ref in zip(insts, refs):
        if ref.L is None:
            continue
        k += 1
        with mp.workdps(dps + 10):
            L = _floats(ref.L * mp.mpf(MAP_SCALES[k % 2]))
        x, y = _floats(inst.x), _floats(inst.y)
        out.append((inst, {"L": L, "x": x, "y": y}, ref))
        if k % 4 == 0:
            xs, ys = [r[:] for r in x], [r[:] for r in y]
            for r in range(inst.n):
                xs[r][0], ys[r][1] = math.ldexp(xs[r][0], 600), math.ldexp(ys[r][1], -600)
            sc = dataclasses.replace(inst, x=mp.matrix(xs), y=mp.matrix(ys), kind=inst.kind + "/scaled")
            # the same motions; alpha_0 times 2^-600, beta_1 times 2^600 (mpmath's LU would refuse the columns)
            with mp.workdps(dps + 10):
                sols = [dataclasses.replace(so, alpha=[a * (mp.mpf(2) ** -600 if i == 0 else 1) for i, a in
                                                       enumerate(so.alpha)],
                                            beta=[b * (mp.mpf(2) ** 600 if i == 1 else 1) for i, b in
                                                  enumerate(so.beta)]) for so in ref.solutions]
            out.append((sc, {"L": L, "x": xs, "y": ys}, dataclasses.replace(ref, solutions=sols)))
        if inst.kind != "generic":
            continue
        # without y and with one more direction, x_0 + x_1 (L maps it as any other): the
        # reference's decompose of exactly that problem (beta_i along L x_i, as the ports')
        xe = [row + [row[0] + row[1]] for row in x]
        ge = dataclasses.replace(inst, kind=inst.kind + "/no_y_m+1")
        out.append((ge, {"L": L, "x": xe, "y": None}, reference_decompose(L, xe, None, dps=dps)))
        if not singular:
            singular = True
            Ls = [r[:] for r in L]
            Ls[1] = Ls[0][:]
            si = dataclasses.replace(inst, kind=inst.kind + "/singular_L")
            out.append((si, {"L": Ls, "x": x, "y": y}, reference_decompose(Ls, x, y, dps=dps)))
    return out


def run_port(cmd, problems, timeout=1800):
    """CMD's answers (JSON dicts) for the problems (instances, or problem
    dicts as map_problems makes them), one line each."""
    lines = "".join(json.dumps(p if isinstance(p, dict) else {"x": _floats(p.x), "y": _floats(p.y)}) + "\n"
                    for p in problems)
    r = subprocess.run(cmd, input=lines, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited with {r.returncode}: {r.stderr.strip()[-500:]}")
    out = [json.loads(line) for line in r.stdout.splitlines() if line.strip()]
    if len(out) != len(problems):
        raise RuntimeError(f"{' '.join(cmd)} wrote {len(out)} results for {len(problems)} problems")
    return out


def _tally(pairs):
    """(agree, well-conditioned, worst error, failures) of (instance, answer, reference) triples"""
    agree, wc, worst, fails = 0, 0, 0.0, []
    for inst, a, ref in pairs:
        c = compare(inst, answer=answer_of_json(a), ref=ref)
        good = c.case_agrees and c.count_agrees
        if good and c.well_conditioned:
            wc += 1
            e = max(c.errors.values())
            worst = max(worst, e)
            good = e <= GATE
        agree += good
        if not good:
            fails.append(f"  {inst.kind}/seed={inst.seed}: {c.detail or 'case ' + str(a.get('case'))}")
    return agree, wc, worst, fails


def check(cmd, ns=(3, 4, 5, 6), count=1000, seed=0, out=sys.stdout, maps=True) -> bool:
    ok = True
    print(f"{'n':>2} {'entry':>6} {'problems':>9} {'agree':>7} {'well-cond.':>10} {'worst error':>12}", file=out)
    for n in ns:
        insts = problems(n, count, seed)
        refs = [reference_solve(i.x, i.y, dps=30) for i in insts]
        mps = map_problems(insts, refs) if maps else []
        answers = run_port(cmd, list(insts) + [pr for _, pr, _ in mps])
        rows = [("solve", list(zip(insts, answers, refs)))]
        if maps:
            rows.append(("map", [(i, a, ref) for (i, _, ref), a in zip(mps, answers[len(insts):])]))
        for entry, pairs in rows:
            agree, wc, worst, fails = _tally(pairs)
            print(f"{n:>2} {entry:>6} {len(pairs):>9} {agree:>7} {wc:>10} {worst:>12.2e}", file=out)
            for f in fails[:10]:
                print(f, file=out)
            ok &= agree == len(pairs)
    print("all agree" if ok else "DISAGREEMENT", file=out)
    return ok
