"""Input of problem (1): the matched directions x_i, y_i, i = 1..n+1.

A problem is given as two n x (n+1) arrays, column i being point i.  Entries may
be mpmath numbers, Python ints/floats, or decimal strings.  Everything that is
wrong with an input is reported here, once, as a :class:`ProblemError` whose
message names the problem (by index, when one is known), the array, and the
entry.  Nothing past this module ever sees a malformed input.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from numbers import Integral, Real

import mpmath

__all__ = ["ProblemError", "Problem", "parse_problem"]


class ProblemError(ValueError):
    """Raised for an input that is not a well-formed instance of problem (1)."""

    def __init__(self, message: str, index: int | None = None):
        self.index = index
        self.bare = message
        super().__init__(message if index is None else f"problem {index}: {message}")

    def at(self, index: int) -> "ProblemError":
        """The same error, labelled with the index of the problem in a list."""
        return ProblemError(self.bare, index)


def _entry(value, name: str, r: int, c: int) -> mpmath.mpf:
    """One entry as an exact mpf at the current precision (strings are parsed
    with the current working precision)."""
    where = f"{name}[{r}][{c}]"
    if isinstance(value, bool):
        raise ProblemError(f"{where} is a boolean ({value!r}), expected a number")
    if isinstance(value, mpmath.mpf):
        v = value
    elif isinstance(value, Integral):
        v = mpmath.mpf(int(value))
    elif isinstance(value, (Fraction,)):
        v = mpmath.mpf(value.numerator) / value.denominator
    elif isinstance(value, Decimal):
        if not value.is_finite():
            raise ProblemError(f"{where} is not finite ({value})")
        v = mpmath.mpf(str(value))
    elif isinstance(value, Real):
        f = float(value)
        if not math.isfinite(f):
            raise ProblemError(f"{where} is not finite ({f!r})")
        v = mpmath.mpf(f)
    elif isinstance(value, str):
        s = value.strip()
        try:
            d = Decimal(s)
        except InvalidOperation:
            raise ProblemError(f"{where} is not a decimal number: {value!r}") from None
        if not d.is_finite():
            raise ProblemError(f"{where} is not finite ({value!r})")
        v = mpmath.mpf(s)
    elif isinstance(value, mpmath.mpc):
        raise ProblemError(f"{where} is complex ({value}), expected a real number")
    else:
        raise ProblemError(
            f"{where} has type {type(value).__name__}, expected a number or decimal string")
    if not mpmath.isfinite(v):
        raise ProblemError(f"{where} is not finite ({v})")
    return v


def _rows(a, name: str) -> list[list]:
    """The array as a list of rows, without assuming numpy or mpmath types."""
    if isinstance(a, mpmath.matrix):
        return [[a[r, c] for c in range(a.cols)] for r in range(a.rows)]
    if hasattr(a, "tolist") and not isinstance(a, (str, bytes)):
        a = a.tolist()
    if isinstance(a, (str, bytes)) or not hasattr(a, "__len__"):
        raise ProblemError(f"{name} must be a list of rows (n rows, n+1 columns), got {type(a).__name__}")
    rows = []
    for r, row in enumerate(a):
        if isinstance(row, (str, bytes)) or not hasattr(row, "__len__"):
            raise ProblemError(f"{name}[{r}] must be a row of numbers, got {type(row).__name__}")
        rows.append(list(row))
    return rows


@dataclass(frozen=True)
class Problem:
    """A validated instance: x and y are n x (n+1) mpmath matrices."""

    x: mpmath.matrix
    y: mpmath.matrix

    @property
    def n(self) -> int:
        return self.x.rows

    def col(self, which: str, i: int) -> mpmath.matrix:
        m = self.x if which == "x" else self.y
        return m[:, i]


def _shape(a, name: str, empty: str = ""):
    """(rows, number of rows, number of columns) of a rectangular array, or
    ProblemError for an empty or ragged one."""
    rs = _rows(a, name)
    if len(rs) == 0:
        raise ProblemError(f"{name} is empty{empty}")
    widths = {len(r) for r in rs}
    if len(widths) != 1:
        raise ProblemError(f"{name} is ragged: its rows have lengths {sorted(widths)}")
    return rs, len(rs), widths.pop()


def _fill(rs, name: str, nr: int, nc: int) -> mpmath.matrix:
    m = mpmath.matrix(nr, nc)
    for r in range(nr):
        for c in range(nc):
            m[r, c] = _entry(rs[r][c], name, r, c)
    return m


def parse_matrix(a, name: str, rows: int | None = None, cols: int | None = None) -> mpmath.matrix:
    """A rectangular array (at least one column) as an mpmath matrix at the
    current precision, or ProblemError naming what is wrong (empty, ragged, a
    row or column count other than ``rows``/``cols`` when given, a bad entry)."""
    rs, nr, nc = _shape(a, name)
    if rows is not None and nr != rows:
        raise ProblemError(f"{name} has {nr} rows; expected {rows}")
    if cols is not None and nc != cols:
        raise ProblemError(f"{name} has {nc} columns; expected {cols}")
    if nc == 0:
        raise ProblemError(f"{name} has no columns")
    return _fill(rs, name, nr, nc)


def parse_problem(x, y) -> Problem:
    """Validate shapes and entries and convert to mpmath at the current precision.

    Raises ProblemError naming the first thing wrong: a shape other than
    n x (n+1) with n >= 3, the two arrays of different shapes, ragged rows, and
    entries that are non-numeric, complex, NaN or infinite.
    """
    mats = {}
    for name, a in (("x", x), ("y", y)):
        if a is None:
            raise ProblemError(f"{name} is missing")
        rows, nr, nc = _shape(a, name, "; expected n rows and n+1 columns with n >= 3")
        if nc != nr + 1:
            raise ProblemError(
                f"{name} has {nr} rows and {nc} columns; expected n rows and n+1 columns "
                "(column i is the direction of point i)")
        if nr < 3:
            raise ProblemError(f"{name} is {nr} x {nc}: n = {nr}, but problem (1) needs n >= 3")
        m = _fill(rows, name, nr, nc)
        mats[name] = m
    if mats["x"].rows != mats["y"].rows:
        raise ProblemError(
            f"x is {mats['x'].rows} x {mats['x'].cols} but y is {mats['y'].rows} x {mats['y'].cols}; "
            "both must be n x (n+1) for the same n")
    return Problem(mats["x"], mats["y"])
