"""The one conversion from a generated backend's raw result to the JSON
layout of ``snmotion solve``, shared by the C and numpy backends.

A raw result is a dict of Python floats and ints: status (the return value),
case (the SNM_CASE_* code), family (0/1), eps, L (n*n, row-major), sigma, and
solutions: a list of {"U" (n*n, row-major), "t", "p", "alpha", "beta"}.
"""
from __future__ import annotations


# The status and case codes are defined once, in snmotion/codes.py.
from ..codes import CASES, STATUS, Case, Status  # noqa: E402,F401


#: The keys of every backend's JSON result (``snmotion solve``), in this order;
#: a backend that does not compute one writes null.
RESULT_KEYS = ("n", "status", "case", "reason", "reason_text", "candidate_case", "detail", "solutions", "family",
               "eps", "L", "sigma", "cond", "lambda", "kappa", "dps", "tol")
SOLUTION_KEYS = ("U", "t", "p", "alpha", "beta", "residual", "error")
FAMILY_KEYS = ("kind", "parameter", "description", "U", "constraint", "empty", "member")


def _solution_order(a: dict, b: dict) -> int:
    """The documented order of solutions: by t, then p, compared component by
    component; components that differ by at most 1e-9 of the vector's largest
    entry count as equal, so that rounding does not reorder them."""
    for q in ("t", "p"):
        u, v = [float(e) for e in a[q]], [float(e) for e in b[q]]
        tol = 1e-9 * max(max(map(abs, u)), max(map(abs, v)), 1e-300)
        for e, f in zip(u, v):
            if abs(e - f) > tol:
                return -1 if e < f else 1
    return 0


def ordered(result: dict) -> dict:
    """A JSON result with RESULT_KEYS in order (null where missing), each
    solution and family member with SOLUTION_KEYS, the family with
    FAMILY_KEYS, and the solutions in the documented order."""
    import functools

    def sol(d):
        return None if d is None else {k: d.get(k) for k in SOLUTION_KEYS}
    out = {k: result.get(k) for k in RESULT_KEYS}
    out["solutions"] = sorted((sol(d) for d in result.get("solutions") or []),
                              key=functools.cmp_to_key(_solution_order))
    if out["family"] is not None:
        fam = {k: out["family"].get(k) for k in FAMILY_KEYS}
        fam["member"] = sol(fam["member"])
        out["family"] = fam
    return out


def _num(v) -> str:
    return repr(float(v))


def to_json(n: int, raw: dict) -> dict:
    rv = raw["status"]

    def mat(a):
        return [[_num(a[r * n + c]) for c in range(n)] for r in range(n)]

    sols = [{"U": mat(s["U"]), "t": [_num(v) for v in s["t"]], "p": [_num(v) for v in s["p"]],
             "alpha": [_num(v) for v in s["alpha"]], "beta": [_num(v) for v in s["beta"]],
             "residual": _num(s["residual"]) if "residual" in s else None,
             "error": _num(s["error"]) if "error" in s else None}
            for s in raw["solutions"]] if rv > 0 else []
    case = CASES.get(raw["case"], "none") if rv > 0 else "none"
    family = None
    if rv > 0 and raw["family"]:
        family = {"kind": case, "parameter": "p" if case == "pure_rotation" else "u",
                  "U": mat(raw["L"]) if case == "pure_rotation" else None, "empty": False, "member": sols[0]}
        sols = []
    has_L = rv > 0 or (rv < 0 and Status(rv).has_map)
    from .result import REASONS
    return ordered({
        "n": n,
        "case": case,
        "reason": STATUS.get(rv) if rv <= 0 else None,
        "reason_text": REASONS.get(STATUS.get(rv)) if rv <= 0 else None,
        "candidate_case": CASES.get(raw["case"]) if rv == Status.NO_POSITIVE_DEPTHS and raw["case"] else None,
        "solutions": sols,
        "family": family,
        "eps": raw["eps"] or None,
        "L": mat(raw["L"]) if has_L else None,
        "sigma": [_num(v) for v in raw["sigma"]] if has_L else None,
        "cond": _num(raw["cond"]) if raw.get("cond") else None,
        "status": rv,
    })
