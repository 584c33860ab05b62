"""Distances between solutions, and whether a ground truth was found.

Used by the tests and by ``snmotion run``; it compares two answers,
it never produces one.
"""
from __future__ import annotations

from mpmath import mp

from . import linalg as la
from .reference import GUARD_DIGITS
from .result import FamilyError, Result, Solution

__all__ = ["solution_error", "truth_error"]


def _rel(a, b):
    s = max(abs(b), mp.mpf(10) ** (-mp.dps))
    return abs(a - b) / s


def solution_error(s: Solution, truth) -> dict:
    """Per-quantity errors of s against truth: U and t absolute (both are
    unit-sized), p relative to |p_truth|, alpha and beta relative per entry."""
    n = s.U.rows
    pn = la.norm(truth.p)
    return {
        "U": la.max_abs(s.U - truth.U),
        "t": la.norm(s.t - truth.t),
        "p": la.norm(s.p - truth.p) / pn,
        "alpha": max(_rel(a, b) for a, b in zip(s.alpha, truth.alpha)),
        "beta": max(_rel(a, b) for a, b in zip(s.beta, truth.beta)),
        "n": n,
    }


def _worst(err: dict):
    return max(v for k, v in err.items() if k != "n")


def truth_error(result: Result, truth):
    """The smallest worst-quantity error between the truth and the answer.

    For a finite list: the best-matching solution.  For a family: the member
    with the truth's parameter (p for pure rotation, u for case III), which
    must exist (a FamilyError means the truth is not in the family: +inf).
    Returns (error, details or None).  Works at the result's precision."""
    with mp.workdps(result.dps + GUARD_DIGITS):
        return _truth_error(result, truth)


def _truth_error(result: Result, truth):
    if result.family is not None:
        param = truth.p if result.family.parameter == "p" else truth.u
        try:
            m = result.family.member(param)
        except FamilyError:
            return mp.inf, None
        e = solution_error(m, truth)
        return _worst(e), e
    best, best_e = mp.inf, None
    for s in result.solutions:
        e = solution_error(s, truth)
        if _worst(e) < best:
            best, best_e = _worst(e), e
    return best, best_e
