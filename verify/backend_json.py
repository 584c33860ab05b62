"""The one conversion from a generated backend's raw result to the JSON
layout of ``snmotion solve``, shared by the C and numpy backends.

A raw result is a dict of Python floats and ints: status (the return value),
case (the SNM_CASE_* code), family (0/1), eps, L (n*n, row-major), sigma, and
solutions: a list of {"U" (n*n, row-major), "t", "p", "alpha", "beta"}.
"""
from __future__ import annotations

STATUS = {
    -1: "null_argument",
    -2: "non_finite_input",
    -3: "not_in_general_position",
    -4: "inconsistent_signs",
    -5: "multiplicity_fails",
    -6: "no_real_intersection",
    -7: "no_positive_depths",
    -8: "singular_map",
    -9: "bad_count",
    -10: "family_member_not_found",
}
CASES = {0: "none", 1: "pure_rotation", 2: "I", 3: "II", 4: "III", 6: "VI"}


def _num(v) -> str:
    return repr(float(v))


def to_json(n: int, raw: dict) -> dict:
    rv = raw["status"]

    def mat(a):
        return [[_num(a[r * n + c]) for c in range(n)] for r in range(n)]

    sols = [{"U": mat(s["U"]), "t": [_num(v) for v in s["t"]], "p": [_num(v) for v in s["p"]],
             "alpha": [_num(v) for v in s["alpha"]], "beta": [_num(v) for v in s["beta"]]}
            for s in raw["solutions"]] if rv > 0 else []
    case = CASES.get(raw["case"], "none") if rv > 0 else "none"
    family = None
    if rv > 0 and raw["family"]:
        family = {"kind": case, "parameter": "p" if case == "pure_rotation" else "u",
                  "U": mat(raw["L"]) if case == "pure_rotation" else None, "member": sols[0]}
        sols = []
    has_L = rv > 0 or rv in (-5, -6, -7)
    return {
        "n": n,
        "case": case,
        "reason": STATUS.get(rv) if rv <= 0 else None,
        "candidate_case": CASES.get(raw["case"]) if rv == -7 and raw["case"] else None,
        "solutions": sols,
        "family": family,
        "eps": raw["eps"] or None,
        "L": mat(raw["L"]) if has_L else None,
        "sigma": [_num(v) for v in raw["sigma"]] if has_L else None,
        "status": rv,
    }
