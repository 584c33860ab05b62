"""The JSON interface: problems in, results out, as decimal strings.

Problem file: a JSON list of objects ``{"x": [[...]...], "y": [[...]...]}``,
n rows and n+1 columns each, entries numbers or decimal strings; or, for the
map entry point (decompose), ``{"L": [[...]...], "x": [[...]...]}`` with L
n x n, x n x m (m >= 1) and an optional "y" of x's shape.  Other keys
(``kind``, ``seed``, ``expected``, ``truth`` as written by ``snmotion
instances``) are carried along and ignored by the solvers.

Result: one JSON object per problem (see docs/json.md).
"""
from __future__ import annotations

import json

from mpmath import mp

from .problem import ProblemError
from .result import REASONS, Family, Result, Solution

__all__ = ["load_problems", "result_to_json", "instance_to_json", "num", "mat", "vecj"]


def num(v, dps: int) -> str:
    return mp.nstr(v, dps, strip_zeros=False) if v != 0 else "0"


def mat(m, dps: int) -> list:
    return [[num(m[r, c], dps) for c in range(m.cols)] for r in range(m.rows)]


def vecj(v, dps: int) -> list:
    if hasattr(v, "rows"):
        return [num(v[k], dps) for k in range(v.rows)]
    return [num(e, dps) for e in v]


def solution_to_json(s: Solution, dps: int) -> dict:
    return {"U": mat(s.U, dps), "t": vecj(s.t, dps), "p": vecj(s.p, dps),
            "alpha": vecj(s.alpha, dps), "beta": vecj(s.beta, dps),
            "residual": mp.nstr(max(s.residuals.values()), 3) if s.residuals else None}


def family_to_json(f: Family, dps: int) -> dict:
    return {
        "kind": f.kind,
        "parameter": f.parameter,
        "description": f.description,
        "U": mat(f.U, dps) if f.U is not None else None,
        "constraint": {"normals": [vecj(v, dps) for v in f.constraint_normals],
                       "sign": f.constraint_sign},
        "empty": f.empty,
        "member": solution_to_json(f.canonical, dps) if f.canonical is not None else None,
    }


def result_to_json(r: Result) -> dict:
    """The reference's result in the JSON layout every backend writes
    (verify.backend_json.RESULT_KEYS, solutions in the documented order)."""
    from .backend_json import Status, ordered
    dps = r.dps
    fam = r.family is not None and r.case != "none"
    status = (1 if fam else len(r.solutions)) if r.case != "none" else \
        next(s.value for s in Status if s.reason == r.reason)
    return ordered({
        "n": r.n,
        "status": status,
        "case": r.case,
        "reason": r.reason,
        "reason_text": REASONS.get(r.reason) if r.reason else None,
        "candidate_case": r.candidate_case,
        "detail": r.detail,
        "solutions": [solution_to_json(s, dps) for s in r.solutions],
        "family": family_to_json(r.family, dps) if r.family is not None and r.case != "none" else None,
        "eps": r.eps,
        "L": mat(r.L, dps) if r.L is not None else None,
        "sigma": vecj(r.sigma, dps) if r.sigma is not None else None,
        "lambda": num(r.lam, dps) if r.lam is not None else None,
        "kappa": vecj(r.kappa, dps) if r.kappa is not None else None,
        "dps": dps,
        "tol": mp.nstr(r.tol, 3),
    })


def instance_to_json(inst, digits: int | None = None) -> dict:
    d = digits or inst.digits
    out = {"x": mat(inst.x, d), "y": mat(inst.y, d), "n": inst.n, "kind": inst.kind,
           "seed": inst.seed,
           "expected": {"case": inst.expected_case, "reason": inst.expected_reason,
                        "candidate_case": inst.expected_candidate_case}}
    if inst.eps is not None:
        out["expected"]["eps"] = inst.eps
    if inst.params:
        out["params"] = {k: (num(v, 20) if not isinstance(v, (int, str)) else v)
                         for k, v in inst.params.items()}
    if inst.truth is not None:
        t = inst.truth
        out["truth"] = {"U": mat(t.U, d), "t": vecj(t.t, d), "p": vecj(t.p, d),
                        "alpha": vecj(t.alpha, d), "beta": vecj(t.beta, d)}
        if t.u is not None:
            out["truth"]["u"] = vecj(t.u, d)
    return out


def load_problems(text: str, source: str = "input") -> list[dict]:
    """Parse a problems file into a list of {"x":..., "y":...} dicts.

    Only the file's structure is checked here (JSON, a non-empty list of
    objects with x and y); the arrays themselves are checked by
    verify.problem.parse_problem, whose errors name the problem's index."""
    if not text.strip():
        raise ProblemError(f"{source} is empty; expected a JSON list of problems")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise ProblemError(f"{source} is not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    if isinstance(data, dict) and "x" in data:
        raise ProblemError(f"{source} holds a single problem object; expected a JSON list of problems "
                           "(wrap it in [ ])")
    if not isinstance(data, list):
        raise ProblemError(f"{source} holds a JSON {type(data).__name__}; expected a JSON list of problems")
    if not data:
        raise ProblemError(f"{source} is an empty list; expected at least one problem")
    for k, item in enumerate(data):
        if not isinstance(item, dict):
            raise ProblemError(f"expected an object with keys x and y, got a JSON {type(item).__name__}", k)
        for key in (("x",) if "L" in item else ("x", "y")):
            if key not in item:
                raise ProblemError(f"missing key {key!r}", k)
    return data
