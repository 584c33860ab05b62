"""``snmotion check``: the generated backends against the mpmath reference.

For each n: N random generic instances plus every special case and every
no-solution kind (three seeds each, small translations at 1e-2, 1e-5, 1e-8).
Per backend and n it prints how many cases and solution counts agree and the
max and median error of U, t, p, alpha, beta relative to the reference
(U, t absolute, both unit-sized; p relative to |p|; alpha, beta relative per
entry), over all instances and over the well-conditioned ones, which the
1e-12 gate applies to: cond L < 1e3, every depth's condition
|p| |x_i| / p^T x_i < 1e2, and a spread (sigma_n - sigma_1)/sigma_n > 5e-2 of
the singular values.  The last excludes translations small against the
scene (the boundary with pure rotation): there the direction of t is fixed by
singular-value gaps of the order of |t|, and the error grows like
1e-14 * d/|t| (measured and printed, not hidden; the same growth appears when
the reference solves the float-rounded data, so it is the float64 method's,
not a defect of one implementation).
"""
from __future__ import annotations

import statistics
import sys
from dataclasses import dataclass, field

from mpmath import mp

from . import instances
from .backend_json import to_json
from .linalg import to_floats
from .reference import solve as reference_solve

GATE = 1e-12
QUANTITIES = ("U", "t", "p", "alpha", "beta")


@dataclass
class Comparison:
    kind: str
    seed: int
    case_agrees: bool
    count_agrees: bool
    errors: dict = field(default_factory=dict)     # quantity -> worst error over the solutions
    well_conditioned: bool = False
    cond: float = 0.0
    detail: str = ""
    t_rel: str | None = None
    spread: float = 0.0


def well_conditioned(cond_L: float, depth_cond: float, spread: float) -> bool:
    """The instances the 1e-12 gate applies to (see the module docstring)."""
    return cond_L < 1e3 and depth_cond < 1e2 and spread > 5e-2


def backend_result(backend: str, inst):
    """(case, reason, family flag, list of solutions as dicts of float lists)."""
    n = inst.n
    if backend == "c":
        from . import cbackend
        raw = cbackend.raw_result(*cbackend.solve_floats(to_floats(inst.x), to_floats(inst.y)), n)
    elif backend == "python":
        from . import pybackend
        raw = pybackend.raw_result(pybackend.solve_batch([to_floats(inst.x)], [to_floats(inst.y)]), 0, n)
    else:
        raise ValueError(f"unknown backend {backend!r}")
    j = to_json(n, raw)
    fam = bool(raw["family"] and raw["status"] > 0)
    return j["case"], j["reason"], fam, [] if fam else raw["solutions"]


def answer_of_json(j: dict):
    """(case, reason, family flag, solutions as dicts of flat float lists) of
    a result in the JSON layout (docs/json.md): what compare() compares."""
    fam = bool(j.get("family")) and j.get("case") != "none"
    sols = [] if fam else [{"U": [float(v) for row in s["U"] for v in row],
                            **{q: [float(v) for v in s[q]] for q in ("t", "p", "alpha", "beta")}}
                           for s in j.get("solutions") or []]
    return j.get("case"), j.get("reason"), fam, sols


def compare(inst, backend: str = "c", dps: int = 30, answer=None, ref=None) -> Comparison:
    """The backend's answer for inst (or the answer given: (case, reason,
    family flag, solutions), as answer_of_json makes it) against the
    reference's at dps digits (ref: the reference's result for inst at dps
    digits, where the caller has it already)."""
    n = inst.n
    ref = reference_solve(inst.x, inst.y, dps=dps) if ref is None else ref
    case, reason, fam, sols = answer if answer is not None else backend_result(backend, inst)
    cmp = Comparison(inst.kind, inst.seed, case == ref.case and (ref.case != "none" or reason == ref.reason),
                     False, t_rel=mp.nstr(inst.params["t_rel"], 1) if "t_rel" in inst.params else None)
    if ref.family is not None and ref.case != "none":
        cmp.count_agrees = fam
        return cmp
    cmp.count_agrees = len(sols) == len(ref.solutions)
    if not ref.solutions or not cmp.count_agrees:
        cmp.detail = f"reference {ref.case}/{ref.reason}/{len(ref.solutions)}, {backend} {case}/{reason}/{len(sols)}"
        return cmp
    with mp.workdps(dps):
        sv = mp.svd_r(ref.L, compute_uv=False)
        cmp.cond = float(max(sv) / min(sv))
        dcond = 0.0
        worst = {q: 0.0 for q in QUANTITIES}
        for sr in ref.solutions:
            pn = mp.norm(sr.p)
            for i in range(n + 1):
                dcond = max(dcond, float(pn * mp.norm(inst.x[:, i]) * sr.alpha[i]))
            best = None
            for sc in sols:
                e = {"U": max(abs(float(sr.U[r, c]) - sc["U"][r * n + c]) for r in range(n) for c in range(n)),
                     "t": max(abs(float(sr.t[r]) - sc["t"][r]) for r in range(n)),
                     "p": max(abs(float(sr.p[r] - sc["p"][r])) for r in range(n)) / float(pn),
                     "alpha": max(abs(float((sr.alpha[i] - sc["alpha"][i]) / sr.alpha[i])) for i in range(n + 1)),
                     "beta": max(abs(float((sr.beta[i] - sc["beta"][i]) / sr.beta[i])) for i in range(n + 1))}
                if best is None or max(e.values()) < max(best.values()):
                    best = e
            for q in QUANTITIES:
                worst[q] = max(worst[q], best[q])
        spread = float((ref.sigma[-1] - ref.sigma[0]) / ref.sigma[-1])
    cmp.errors = worst
    cmp.spread = spread
    cmp.well_conditioned = well_conditioned(cmp.cond, dcond, spread)
    return cmp


def backend_errors(n, trials=30, backends=("c", "python")):
    """Worst error (over U, t, p, alpha, beta) of each generated backend
    against the reference on `trials` generic instances: {backend: [errors]}."""
    out = {}
    for b in backends:
        errs = []
        for s in range(trials):
            c = compare(instances.make(n, "generic", s), b)
            if c.errors:
                errs.append(max(c.errors.values()))
        out[b] = errs
    return out


def instance_set(n: int, trials: int):
    out = [instances.make(n, "generic", s) for s in range(trials)]
    for kind in instances.kinds_for(n):
        if kind == "generic":
            continue
        if kind == "small_translation":
            out += [instances.make(n, kind, s, t_rel=r) for r in ("1e-2", "1e-5", "1e-8") for s in range(3)]
        else:
            out += [instances.make(n, kind, s) for s in range(3)]
    return out


def run(ns=(3, 4, 5, 6), trials=100, backends=("c",), out=None, progress=True) -> bool:
    out = out or sys.stdout
    ok = True
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dev dependency
        tqdm = None
    rows = []
    for backend in backends:
        for n in ns:
            insts = instance_set(n, trials)
            it = tqdm(insts, desc=f"{backend} n={n}", file=sys.stderr, disable=not progress) if tqdm else insts
            comps = [compare(i, backend) for i in it]
            rows.append((backend, n, comps))
    print(f"{'backend':<8}{'n':>2} {'inst':>5} {'cases':>7} {'counts':>7}  " + "  ".join(
        f"{q + ' max/med':>19}" for q in QUANTITIES) + "   well-conditioned max", file=out)
    for backend, n, comps in rows:
        ca = sum(c.case_agrees for c in comps)
        co = sum(c.count_agrees for c in comps)
        cells = []
        for q in QUANTITIES:
            vals = [c.errors[q] for c in comps if c.errors]
            cells.append(f"{max(vals):9.1e}/{statistics.median(vals):8.1e}" if vals else f"{'-':>19}")
        wc = [max(c.errors.values()) for c in comps if c.errors and c.well_conditioned]
        wmax = max(wc) if wc else 0.0
        row_ok = ca == co == len(comps) and wmax <= GATE
        ok &= row_ok
        print(f"{backend:<8}{n:>2} {len(comps):>5} {ca:>3}/{len(comps):<3} {co:>3}/{len(comps):<3}  "
              + "  ".join(cells) + f"   {wmax:.1e} ({len(wc)} inst){'' if row_ok else '  <-- FAIL'}", file=out)
        for c in comps:
            if not (c.case_agrees and c.count_agrees):
                print(f"    disagreement: {c.kind} seed {c.seed}: {c.detail}", file=out)
    # error growth near the boundaries
    print("error growth (max over U, t, p, alpha, beta):", file=out)
    for backend, n, comps in rows:
        small = {}
        for c in comps:
            if c.t_rel and c.errors:
                small.setdefault(c.t_rel, []).append(max(c.errors.values()))
        gen = [c for c in comps if c.errors and not c.t_rel]
        hi = [max(c.errors.values()) for c in gen if c.cond >= 10]
        lo = [max(c.errors.values()) for c in gen if c.cond < 10]
        print(f"  {backend} n={n}: cond(L) < 10: max {max(lo) if lo else 0:.1e}; cond(L) >= 10: "
              f"max {max(hi) if hi else 0:.1e} ({len(hi)} inst); |t|/d = "
              + ", ".join(f"{k}: {max(v):.1e}" for k, v in sorted(small.items(), key=lambda kv: -float(kv[0]))),
              file=out)
    print("all agree" if ok else "DISAGREEMENT", file=out)
    return ok
