"""The status and case codes of every solver, as enums.

The names and values are those of snmotion.spec (``STATUSES``, ``CASES``),
which the C solvers' SNM_<NAME>, SNM_CASE_<NAME> in generated/c/snm_n<n>.h
reproduce (tests/test_spec.py); the JSON layout (``snmotion solve``) and
the reference solver use the lower-case names (``Status.reason``,
``Case.label``).  This module imports nothing from the rest of the package
but snmotion.spec.
"""
from __future__ import annotations

import enum

from . import spec

__all__ = ["Status", "Case", "STATUS", "CASES"]

_STATUS = {s.value: s for s in spec.STATUSES}
_CASE = {c.value: c for c in spec.CASES}


class Status(enum.IntEnum):
    """Outcome of a solve: SOLVED, or why there is no solution.  The values
    are the C solvers' return values SNM_<NAME> (a positive C return value,
    the number of solutions, is SOLVED); ``reason`` is the name the JSON
    layout and the reference solver use."""

    _ignore_ = ["code"]
    for code in spec.STATUSES:       # the members, from the spec (the enum HOWTO's vars() idiom)
        vars()[code.name] = code.value

    @property
    def reason(self) -> str | None:
        """The JSON "reason" (None for SOLVED)."""
        return _STATUS[self.value].reason

    @property
    def has_map(self) -> bool:
        """Whether a result with this status has L and sigma (the map (2))."""
        return _STATUS[self.value].has_map


class Case(enum.IntEnum):
    """The case of the paper's classification: pure rotation (16), I, II,
    III, VI; NONE where there is no solution.  The values are the C solvers'
    SNM_CASE_<NAME>; ``label`` is the name in the JSON layout."""

    _ignore_ = ["code"]
    for code in spec.CASES:
        vars()[code.name] = code.value

    @property
    def label(self) -> str:
        """The JSON "case"."""
        return _CASE[self.value].label


#: JSON reason of each negative return value, and JSON case of each case code.
STATUS = {s.value: s.reason for s in Status if s < 0}
CASES = {c.value: c.label for c in Case}
