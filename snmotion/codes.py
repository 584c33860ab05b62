"""The status and case codes of every solver, defined once.

The values are the C solvers' return values and case codes (SNM_<NAME>,
SNM_CASE_<NAME> in generated/c/snm_n<n>.h, which the tests compare with
these); the JSON layout (``snmotion solve``) and the reference solver use
the lower-case names (``Status.reason``, ``Case.label``).  This module
imports nothing from the rest of the package.
"""
from __future__ import annotations

import enum

__all__ = ["Status", "Case", "STATUS", "CASES"]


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
