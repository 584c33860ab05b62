"""What a solver returns, and the check of a candidate against problem (1).

:func:`check_solution` is the single place where a candidate (U, t, p, alpha,
beta) is tested against every condition of (1):

* (i)   U alpha_i x_i + t = beta_i y_i          for all i = 1..n+1
* (ii)  p^T (alpha_i x_i) = 1                     for all i
* alpha_i > 0, beta_i > 0                         for all i
* U^T U = I and det U = 1

It takes all five quantities as given (so it can judge a solution produced by
any backend), and returns the residuals together with the list of conditions
that fail.  A candidate that fails any condition is not a solution.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import mpmath
from mpmath import mp

from . import linalg as la
from .problem import Problem

__all__ = ["Solution", "Candidate", "Family", "Result", "check_solution",
           "CASES", "REASONS", "FamilyError"]

#: Cases the reference reports (section "Classifying solutions" of the paper).
CASES = ("pure_rotation", "I", "II", "III", "VI", "none")

#: Machine-readable reasons for case "none", in the order they are tested.
REASONS = {
    "not_in_general_position":
        "some n of the n+1 directions x_i (or y_i) are linearly dependent, violating (1)",
    "inconsistent_signs":
        "epsilon_i of (4) is not the same for all i, so (5) fails and (1) has no solution",
    "multiplicity_fails":
        "n > 3 and the n-2 middle singular values of L are not equal, so (19) cannot hold",
    "no_real_intersection":
        "the circle and ellipse of (35) do not meet (cases IV and V)",
    "no_positive_depths":
        "no candidate (or no member of the family) has alpha_i > 0 and beta_i > 0 for all i",
    "singular_map":
        "decompose: the given map L is singular (Hadamard ratio of its columns <= tol)",
    "bad_count":
        "decompose: at least one direction x_i is needed",
    "family_member_not_found":
        "float backends only: a family whose bounded search for a member failed; pass a parameter",
}


class FamilyError(ValueError):
    """A parameter that does not give a member of a solution family."""


@dataclass
class Solution:
    """One solution of (1).  For non-zero translation |t| = 1."""

    U: mpmath.matrix
    t: mpmath.matrix
    p: mpmath.matrix
    alpha: list
    beta: list
    residuals: dict = field(default_factory=dict)
    label: str = ""


@dataclass
class Candidate:
    """A candidate produced by the closed form, with the verdict of check_solution."""

    label: str
    solution: Solution | None
    accepted: bool
    why: list[str]


@dataclass
class Family:
    """A solution set that is not a finite list (pure rotation (16), case III).

    ``member(param)`` returns a verified Solution for a parameter in the family
    and raises FamilyError for one that is not; ``member()`` with no argument
    returns a canonical member.  ``description`` says in words what the
    parameter is and which constraints cut the family out of it.
    """

    kind: str
    description: str
    parameter: str
    U: mpmath.matrix | None
    constraint_normals: list          # the x_i, each giving one strict inequality
    constraint_sign: int              # +1: param^T x_i > 0;  -1: param^T x_i < 0
    empty: bool
    _member: Callable = field(repr=False, default=None)
    canonical: "Solution | None" = None

    prec: int = 0                     # binary precision the family was solved at

    def member(self, param=None) -> Solution:
        with mp.workprec(self.prec):
            return self._member(param)


@dataclass
class Result:
    """The reference solver's answer for one problem."""

    n: int
    case: str
    reason: str | None
    detail: str
    solutions: list[Solution]
    family: Family | None = None
    candidate_case: str | None = None
    candidates: list[Candidate] = field(default_factory=list)
    eps: int | None = None
    L: mpmath.matrix | None = None
    sigma: list | None = None
    lam: object = None
    kappa: tuple | None = None        # the paper's (alpha_1^2, alpha_2^2) of (33)
    dps: int = 60
    tol: object = None


def check_solution(problem: Problem, U, t, p, alpha, beta, tol) -> tuple[dict, list[str]]:
    """Residuals of every condition of (1) and the list of conditions that fail.

    Residuals are scale-free: (i) relative to the size of the two sides, (ii)
    absolute (it is a normalised equation), orthogonality and det absolute.
    Positivity is strict: alpha_i and beta_i must exceed tol times their own
    scale, so a depth that is zero to working precision is not called positive.
    """
    n = problem.n
    fails = []
    res_i = mp.zero
    res_ii = mp.zero
    for i in range(problem.x.cols):
        xi, yi = problem.x[:, i], problem.y[:, i]
        a_i, b_i = alpha[i], beta[i]
        lhs = U * (xi * a_i) + t
        rhs = yi * b_i
        scale = max(la.norm(lhs), la.norm(rhs), mp.mpf(1) if la.norm(t) > 0 else mp.zero)
        r = la.norm(lhs - rhs) / scale if scale > 0 else la.norm(lhs - rhs)
        res_i = max(res_i, r)
        res_ii = max(res_ii, abs(la.dot(p, xi) * a_i - 1))
        if not a_i > 0:
            fails.append(f"alpha_{i + 1} = {mp.nstr(a_i, 8)} is not positive")
        if not b_i > 0:
            fails.append(f"beta_{i + 1} = {mp.nstr(b_i, 8)} is not positive")
    orth = la.max_abs(U.T * U - la.eye(n))
    det_err = abs(la.det(U) - 1)
    residuals = {"i": res_i, "ii": res_ii, "orthogonality": orth, "det": det_err}
    if res_i > tol:
        fails.append(f"(1)(i) residual {mp.nstr(res_i, 5)} exceeds tol {mp.nstr(tol, 3)}")
    if res_ii > tol:
        fails.append(f"(1)(ii) residual {mp.nstr(res_ii, 5)} exceeds tol {mp.nstr(tol, 3)}")
    if orth > tol:
        fails.append(f"U is not orthogonal: max|U^T U - I| = {mp.nstr(orth, 5)}")
    if det_err > tol:
        fails.append(f"det U = {mp.nstr(la.det(U), 8)} is not 1")
    return residuals, fails
