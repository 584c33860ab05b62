"""``snmotion vectors --out DIR``: test vectors for ports.

One JSON file per n (``snm_n<n>.json``) with this layout::

    {"format": "snmotion-vectors-1", "n": 3,
     "conventions": {...}, "tolerances": {...},
     "vectors": [{"id": "case_I/seed=0", "kind": "case_I", "seed": 0,
                  "x": [[...]], "y": [[...]],          # 40 significant digits
                  "expected": {...},                   # the reference result, 40 digits
                  "value_tol": 1e-10}, ...]}

``expected`` is the output of ``snmotion solve --dps 40`` for the
40-digit data (see docs/json.md).  Vectors whose data defines a
map (every case except not_in_general_position and inconsistent_signs) also
carry ``"map": {"L": [[...]], "scale": s}``: the reference's L (|det L| = 1)
times s (alternately 3e2 and -2.5, so both signs and a non-unit scale), for
the map entry point (snm_decompose with the same x and y): its expected
answer is the same ``expected`` (checked when the file is built).  A float64 port rounds x, y to
double, solves, and must match: the case (and for "none" the reason)
exactly, the number of solutions exactly, and each expected solution by one
of its own within ``value_tol`` in every entry of U, t (absolute), p
(relative to |p|), alpha, beta (relative).  ``value_tol`` is 1e-10, widened
by the instance's conditioning: times max(1, 0.01 / spread) where spread =
(sigma_n - sigma_1)/sigma_n of the expected sigma (small translations), and
times max(1, depth_cond / 100) with depth_cond the largest |p||x_i|/p^T x_i
(points near a candidate plane's horizon).  Families: the family kind and a
member that satisfies (1) (the canonical member may differ between
implementations).
"""
from __future__ import annotations

import json
import os

from mpmath import mp

from . import instances
from .jsonio import instance_to_json, result_to_json
from .jsonio import mat
from .reference import decompose, solve

DIGITS = 40
FORMAT = "snmotion-vectors-1"


def vector_instances(n: int):
    out = [instances.make(n, "generic", s) for s in range(12)]
    for kind in instances.kinds_for(n):
        if kind == "generic":
            continue
        if kind == "small_translation":
            out += [instances.make(n, kind, s, t_rel=r) for s, r in enumerate(("1e-2", "1e-5", "1e-8"))]
        else:
            out += [instances.make(n, kind, s) for s in range(3)]
    return out


def value_tol(inst, res) -> float:
    tol = 1e-10
    if res.sigma is not None and res.solutions:
        with mp.workdps(DIGITS):
            spread = float((res.sigma[-1] - res.sigma[0]) / res.sigma[-1])
            dcond = max(float(mp.norm(s.p) * mp.norm(inst.x[:, i]) * s.alpha[i])
                        for s in res.solutions for i in range(inst.n + 1))
        tol *= max(1.0, 0.01 / spread) * max(1.0, dcond / 100)
    return float(f"{tol:.1e}")


def build(n: int) -> dict:
    vecs = []
    for inst in vector_instances(n):
        pj = instance_to_json(inst, DIGITS)
        res = solve(pj["x"], pj["y"], dps=DIGITS)      # the answer for exactly the data in the file
        label = inst.kind + (f"/t_rel={mp.nstr(inst.params['t_rel'], 1)}" if "t_rel" in inst.params else "")
        vec = {"id": f"{label}/seed={inst.seed}", "kind": inst.kind, "seed": inst.seed,
               "x": pj["x"], "y": pj["y"], "expected": result_to_json(res),
               "value_tol": value_tol(inst, res)}
        if res.L is not None:
            scale = "3e2" if len(vecs) % 2 == 0 else "-2.5"
            with mp.workdps(DIGITS + 10):
                Lj = mat(res.L * mp.mpf(scale), DIGITS)
            d = decompose(Lj, pj["x"], pj["y"], dps=DIGITS)
            if (d.case, d.reason, len(d.solutions)) != (res.case, res.reason, len(res.solutions)):
                raise RuntimeError(f"{vec['id']}: decompose gives {d.case}/{d.reason}/{len(d.solutions)}, "
                                   f"solve {res.case}/{res.reason}/{len(res.solutions)}")
            vec["map"] = {"L": Lj, "scale": scale}
        vecs.append(vec)
    return {
        "format": FORMAT,
        "n": n,
        "conventions": {
            "arrays": "x, y: n rows, n+1 columns, column i is the direction of point i; U row-major n x n",
            "solutions": "|t| = 1 for non-zero translation; alpha_i = 1/(p^T x_i), beta_i > 0",
            "cases": "pure_rotation, I, II, III, VI, none (cases IV and V are none/no_real_intersection)",
            "order": "solutions by t, then p, component by component (components within 1e-9 of the largest entry equal); a port may match each expected solution to any returned one",
        },
        "tolerances": {
            "case_and_count": "exact",
            "values": "value_tol per vector (see the module docstring of verify/vectors.py)",
        },
        "vectors": vecs,
    }


def write(out_dir: str, ns=(3, 4, 5, 6)) -> list[str]:
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for n in ns:
        path = os.path.join(out_dir, f"snm_n{n}.json")
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            json.dump(build(n), fh, indent=1)
            fh.write("\n")
        paths.append(path)
    return paths


def check_backend(backend_solve, data: dict) -> list[str]:
    """Compare a backend to one vectors file.  backend_solve(x, y) takes float
    lists and returns a dict in the JSON layout.  Returns the failures."""
    return _check(lambda v, x, y: backend_solve(x, y), data, lambda v: True)


def check_map_backend(backend_decompose, data: dict) -> list[str]:
    """The same for the map entry point: backend_decompose(L, x, y) on every
    vector with a "map" entry."""
    def run(v, x, y):
        L = [[float(a) for a in row] for row in v["map"]["L"]]
        return backend_decompose(L, x, y)
    return _check(run, data, lambda v: "map" in v)


def _check(run, data, use) -> list[str]:
    n = data["n"]
    fails = []
    for v in data["vectors"]:
        if not use(v):
            continue
        x = [[float(a) for a in row] for row in v["x"]]
        y = [[float(a) for a in row] for row in v["y"]]
        got = run(v, x, y)
        exp = v["expected"]
        if got["case"] != exp["case"] or (exp["case"] == "none" and got["reason"] != exp["reason"]):
            fails.append(f"{v['id']}: case {got['case']}/{got['reason']}, expected {exp['case']}/{exp['reason']}")
            continue
        if exp["family"]:
            if not got["family"] or got["family"]["kind"] != exp["family"]["kind"]:
                fails.append(f"{v['id']}: expected a {exp['family']['kind']} family")
            continue
        if len(got["solutions"]) != len(exp["solutions"]):
            fails.append(f"{v['id']}: {len(got['solutions'])} solutions, expected {len(exp['solutions'])}")
            continue
        tol = v["value_tol"]
        for es in exp["solutions"]:
            best = min((_sol_err(es, gs, n) for gs in got["solutions"]), default=float("inf"))
            if not best <= tol:
                fails.append(f"{v['id']}: solution off by {best:.2e} > {tol:.1e}")
    return fails


def _sol_err(e, g, n):
    f = float
    pn = max(abs(f(a)) for a in e["p"])
    return max(
        max(abs(f(e["U"][r][c]) - f(g["U"][r][c])) for r in range(n) for c in range(n)),
        max(abs(f(a) - f(b)) for a, b in zip(e["t"], g["t"])),
        max(abs(f(a) - f(b)) for a, b in zip(e["p"], g["p"])) / pn,
        max(abs(f(a) - f(b)) / abs(f(a)) for a, b in zip(e["alpha"], g["alpha"])),
        max(abs(f(a) - f(b)) / abs(f(a)) for a, b in zip(e["beta"], g["beta"])),
    )
