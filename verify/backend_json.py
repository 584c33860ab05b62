"""The one conversion from a generated backend's raw result to the JSON
layout of ``snmotion solve``, shared by the C and numpy backends.

A raw result is a dict of Python floats and ints: status (the return value),
case (the SNM_CASE_* code), family (0/1), eps, L (n*n, row-major), sigma, and
solutions: a list of {"U" (n*n, row-major), "t", "p", "alpha", "beta"}.
"""
from __future__ import annotations

import enum

class Status(enum.IntEnum):
    """Outcome of a solve: SOLVED, or why there is no solution.  The values
    are the C solvers' return values SNM_<NAME> (a positive C return value,
    the number of solutions, is SOLVED); ``reason`` is the name the JSON
    layout and the reference solver use."""

    SOLVED = 0
    NULL_ARGUMENT = -1
    NONFINITE_INPUT = -2
    NOT_GENERAL_POSITION = -3
    INCONSISTENT_SIGNS = -4
    MULTIPLICITY_FAILS = -5
    NO_REAL_INTERSECTION = -6
    NO_POSITIVE_DEPTHS = -7
    SINGULAR_MAP = -8
    BAD_COUNT = -9
    FAMILY_MEMBER_NOT_FOUND = -10

    @property
    def reason(self) -> str | None:
        """The JSON "reason" (None for SOLVED)."""
        return None if self == 0 else _JSON_NAMES.get(self.name, self.name.lower())


#: the two reasons whose JSON name is not the C name in lower case
_JSON_NAMES = {"NONFINITE_INPUT": "non_finite_input", "NOT_GENERAL_POSITION": "not_in_general_position"}


class Case(enum.IntEnum):
    """The case of the paper's classification: pure rotation (16), I, II,
    III, VI; NONE where there is no solution.  The values are the C solvers'
    SNM_CASE_<NAME>; ``label`` is the name in the JSON layout."""

    NONE = 0
    PURE_ROTATION = 1
    I = 2  # noqa: E741
    II = 3
    III = 4
    VI = 6

    @property
    def label(self) -> str:
        return self.name.lower() if self.name in ("NONE", "PURE_ROTATION") else self.name


#: JSON reason of each negative return value, and JSON case of each case code.
STATUS = {s.value: s.reason for s in Status if s < 0}
CASES = {c.value: c.label for c in Case}


#: The keys of every backend's JSON result (``snmotion solve``), in this order;
#: a backend that does not compute one writes null.
RESULT_KEYS = ("n", "status", "case", "reason", "reason_text", "candidate_case", "detail", "solutions", "family",
               "eps", "L", "sigma", "lambda", "kappa", "dps", "tol")
SOLUTION_KEYS = ("U", "t", "p", "alpha", "beta", "residual")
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
             "residual": _num(s["residual"]) if "residual" in s else None}
            for s in raw["solutions"]] if rv > 0 else []
    case = CASES.get(raw["case"], "none") if rv > 0 else "none"
    family = None
    if rv > 0 and raw["family"]:
        family = {"kind": case, "parameter": "p" if case == "pure_rotation" else "u",
                  "U": mat(raw["L"]) if case == "pure_rotation" else None, "empty": False, "member": sols[0]}
        sols = []
    has_L = rv > 0 or rv in (-5, -6, -7)
    from .result import REASONS
    return ordered({
        "n": n,
        "case": case,
        "reason": STATUS.get(rv) if rv <= 0 else None,
        "reason_text": REASONS.get(STATUS.get(rv)) if rv <= 0 else None,
        "candidate_case": CASES.get(raw["case"]) if rv == -7 and raw["case"] else None,
        "solutions": sols,
        "family": family,
        "eps": raw["eps"] or None,
        "L": mat(raw["L"]) if has_L else None,
        "sigma": [_num(v) for v in raw["sigma"]] if has_L else None,
        "status": rv,
    })
