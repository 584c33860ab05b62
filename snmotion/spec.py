"""The result of the generated solvers as one table: the status codes, the
case codes, and the layout of the C structs snm_solution_n<n> and
snm_result_n<n> (generated/c/snm_n<n>.h).

What writes or reads a result is printed from here or checked against it:

    c_declarations(n)   the header's codes, SNM_N<n>_MAXSOL and the two typedefs
    cffi_cdef(n)        the same for cffi (verify.cfast)
    ctypes_structs(n)   the ctypes structures (verify.cbackend)
    layout(n)           sizes and offsets as snmotion._native.layout(n) reports them
    solution_width(n)   doubles per solution (verify.fastcall)
    array_fields(), array_shape(), numpy_zeros(), numpy_names()
                        the arrays of the numpy backend (generated/python)

and snmotion.codes builds its enums from STATUSES and CASES.  Offsets are
C's natural alignment (int 4 bytes, double 8, a struct that of its largest
member); the tests compare them with what the compiler reports.  This module
imports only the standard library.
"""
from __future__ import annotations

import ctypes
from dataclasses import dataclass

__all__ = ["StatusCode", "CaseCode", "Field", "STATUSES", "CASES", "SOLUTION", "RESULT", "MAXSOL",
           "c_declarations", "cffi_cdef", "ctypes_structs", "layout", "offsets", "solution_width",
           "solution_spans", "struct_format", "extent", "array_fields", "array_shape", "numpy_zeros",
           "numpy_names"]


@dataclass(frozen=True)
class StatusCode:
    """An outcome of a solve: SNM_<name> = value, a negative C return value
    (SOLVED, 0, stands for every positive one, the number of solutions, and
    has no define).  ``reason`` is the JSON "reason" (None for SOLVED),
    ``comment`` the header's comment after the define ("" for none),
    ``has_map`` whether the result's L and sigma hold the map (2)."""

    name: str
    value: int
    reason: str | None
    comment: str = ""
    has_map: bool = False


@dataclass(frozen=True)
class CaseCode:
    """A case of the paper's classification: SNM_CASE_<name> = value in the
    result's kase; ``label`` is the JSON "case"."""

    name: str
    value: int
    label: str


@dataclass(frozen=True)
class Field:
    """A member of a result struct.  ``ctype``: "int", "double" or
    "solution" (snm_solution_n<n>); ``extent``: "" for a scalar, else the
    number of elements, "n", "nn" (n * n, an n x n matrix row-major), "m"
    (n + 1, one per point) or "MAXSOL"; ``comment``: the header's comment
    ("\\n" breaks its line); ``key``: the name in the dicts of arrays ("" for
    ``name``); ``c_only``: not among the numpy backend's arrays."""

    name: str
    ctype: str
    extent: str = ""
    comment: str = ""
    key: str = ""
    c_only: bool = False

    @property
    def array_key(self) -> str:
        """The field's name in the dicts of arrays (the numpy backend, BatchResult)."""
        return self.key or self.name


#: Solutions a result holds at most (SNM_N<n>_MAXSOL): the two of case VI.
MAXSOL = 2

#: The outcomes, SOLVED first and then the negative C return values in order.
STATUSES: tuple[StatusCode, ...] = (
    StatusCode("SOLVED", 0, None, has_map=True),
    StatusCode("NULL_ARGUMENT", -1, "null_argument"),
    StatusCode("NONFINITE_INPUT", -2, "non_finite_input"),
    StatusCode("NOT_GENERAL_POSITION", -3, "not_in_general_position"),
    StatusCode("INCONSISTENT_SIGNS", -4, "inconsistent_signs"),
    StatusCode("MULTIPLICITY_FAILS", -5, "multiplicity_fails", has_map=True),
    StatusCode("NO_REAL_INTERSECTION", -6, "no_real_intersection", has_map=True),
    StatusCode("NO_POSITIVE_DEPTHS", -7, "no_positive_depths", has_map=True),
    StatusCode("SINGULAR_MAP", -8, "singular_map",
               "snm_decompose: L not finite-invertible (Hadamard ratio <= SNM_TOL_GP)"),
    StatusCode("BAD_COUNT", -9, "bad_count", "snm_decompose: m < 1"),
    StatusCode("FAMILY_MEMBER_NOT_FOUND", -10, "family_member_not_found",
               "a family (kase, family = 1) whose member search failed: pass your own"),
)

#: The cases: pure rotation (16), I, II, III, VI; NONE where there is no solution.
CASES: tuple[CaseCode, ...] = (
    CaseCode("NONE", 0, "none"),
    CaseCode("PURE_ROTATION", 1, "pure_rotation"),
    CaseCode("I", 2, "I"),
    CaseCode("II", 3, "II"),
    CaseCode("III", 4, "III"),
    CaseCode("VI", 6, "VI"),
)

#: snm_solution_n<n>, in order.
SOLUTION: tuple[Field, ...] = (
    Field("U", "double", "nn"),
    Field("t", "double", "n"),
    Field("p", "double", "n"),
    Field("alpha", "double", "m"),
    Field("beta", "double", "m"),
    Field("residual", "double", "",
          "the largest residual of (1) and of U^T U = I (relative), at most\n"
          "max(SNM_TOL_RES, 100 tol_eq): an accuracy indicator"),
    Field("error", "double", "",
          "estimated error of U, t, p and the depths (relative) from\n"
          "rounding the input to double: cond DBL_EPSILON carried through\n"
          "(15)-(51) to first order; mostly 10x to 100x the error measured"),
)

#: snm_result_n<n>, in order.
RESULT: tuple[Field, ...] = (
    Field("status", "int", "", "the return value"),
    Field("kase", "int", "", "SNM_CASE_*; for SNM_NO_POSITIVE_DEPTHS the case whose candidates failed", key="case"),
    Field("eps", "int", "", "epsilon of (4)-(5), or 0"),
    Field("family", "int", "", "1: kase is PURE_ROTATION or III and sol[0] is one member"),
    Field("nsol", "int"),
    Field("from_map", "int", "", "1: from snm_decompose (depth checks only against y)", c_only=True),
    Field("L", "double", "nn", "the map of (2) with the sign rule, |det L| = 1"),
    Field("sigma", "double", "n", "singular values of L, ascending"),
    Field("tol_eq", "double", "", "the equality tolerance used (see SNM_TOL_EQ)"),
    Field("tol_kappa", "double", "", "the kappa = 1 tolerance used (see SNM_TOL_KAPPA)"),
    Field("cond", "double", "", "condition estimate: L is determined by the data to\n"
          "about cond DBL_EPSILON (relative; see SNM_TOL_COND)"),
    Field("sol", "solution", "MAXSOL"),
)


def extent(f: Field, n: int) -> int:
    """The number of elements of f for n (1 for a scalar)."""
    return {"": 1, "n": n, "nn": n * n, "m": n + 1, "MAXSOL": MAXSOL}[f.extent]


# ---------------------------------------------------------------------------
# the C header

#: The header's columns (counted from 0): status names padded to 24
#: characters, their comments from column 40 (at least one space after the
#: value); case names padded to the longest.
_STATUS_NAME_WIDTH = 24
_STATUS_COMMENT_COLUMN = 40
#: A member's comment starts at this column of the line as the header
#: template spells it (an extent as its symbol in braces, ``L[{nn}]``), one
#: column further for an array: the committed headers' spacing.
_MEMBER_COMMENT_COLUMN = 29


def _c_type(f: Field, n: int) -> str:
    return f"snm_solution_n{n}" if f.ctype == "solution" else f.ctype


def _member(f: Field, n: int) -> str:
    """The header line(s) of one member, with its comment."""
    dim = {"": "", "MAXSOL": f"[SNM_N{n}_MAXSOL]"}.get(f.extent, f"[{extent(f, n)}]")
    line = f"    {_c_type(f, n)} {f.name}{dim};"
    if not f.comment:
        return line
    spelled = f"    {_c_type(f, n)} {f.name}" + (f"[{{{f.extent}}}];" if f.extent else ";")
    gap = max(1, _MEMBER_COMMENT_COLUMN + (1 if f.extent else 0) - len(spelled))
    first, *rest = f.comment.split("\n")
    line += " " * gap + "/* " + first
    indent = " " * (len(line) - len(first))
    return "\n".join([line, *(indent + r for r in rest)]) + " */"


def _typedef(fields: tuple[Field, ...], name: str, n: int) -> str:
    return "typedef struct {\n" + "".join(_member(f, n) + "\n" for f in fields) + f"}} {name};\n"


def c_declarations(n: int) -> str:
    """The part of generated/c/snm_n<n>.h from ``#define SNM_N<n>_MAXSOL``
    to the end of the snm_result_n<n> typedef: the codes and the structs."""
    out = [f"#define SNM_N{n}_MAXSOL {MAXSOL}\n", "\n/* negative return values */\n"]
    for s in STATUSES[1:]:
        line = f"#define {'SNM_' + s.name:<{_STATUS_NAME_WIDTH}} ({s.value})"
        if s.comment:
            line = f"{line:<{_STATUS_COMMENT_COLUMN - 1}} /* {s.comment} */"
        out.append(line + "\n")
    out.append("\n/* cases */\n")
    width = max(len("SNM_CASE_" + c.name) for c in CASES)
    out += [f"#define {'SNM_CASE_' + c.name:<{width}} {c.value}\n" for c in CASES]
    out += ["\n", _typedef(SOLUTION, f"snm_solution_n{n}", n), "\n", _typedef(RESULT, f"snm_result_n{n}", n)]
    return "".join(out)


def cffi_cdef(n: int) -> str:
    """The codes and the two typedefs as cffi declares them (integer
    defines, which cffi checks against the header's when it compiles, and
    the structs with numeric extents)."""
    defs = [f"#define SNM_N{n}_MAXSOL {MAXSOL}"]
    defs += [f"#define SNM_{s.name} {s.value}" for s in STATUSES[1:]]
    defs += [f"#define SNM_CASE_{c.name} {c.value}" for c in CASES]

    def struct(fields, name):
        body = " ".join(f"{_c_type(f, n)} {f.name}{f'[{extent(f, n)}]' if f.extent else ''};" for f in fields)
        return f"typedef struct {{ {body} }} {name};"
    return "\n".join([*defs, struct(SOLUTION, f"snm_solution_n{n}"), struct(RESULT, f"snm_result_n{n}")]) + "\n"


def ctypes_structs(n: int) -> tuple[type[ctypes.Structure], type[ctypes.Structure]]:
    """(snm_solution_n<n>, snm_result_n<n>) as ctypes structures."""
    base = {"int": ctypes.c_int, "double": ctypes.c_double}

    def fields(spec, sol=None):
        out = []
        for f in spec:
            t = sol if f.ctype == "solution" else base[f.ctype]
            out.append((f.name, t * extent(f, n) if f.extent else t))
        return out

    sol = type(f"snm_solution_n{n}", (ctypes.Structure,), {"_fields_": fields(SOLUTION)})
    res = type(f"snm_result_n{n}", (ctypes.Structure,), {"_fields_": fields(RESULT, sol)})
    return sol, res


# ---------------------------------------------------------------------------
# sizes and offsets (C's natural alignment)

_SIZE = {"int": 4, "double": 8}


def _laid_out(fields: tuple[Field, ...], n: int) -> tuple[list[tuple[Field, int, int]], int, int]:
    """([(field, offset, size in bytes)], struct size, alignment)."""
    out, off, align = [], 0, 1
    for f in fields:
        if f.ctype == "solution":
            _, esize, ealign = _laid_out(SOLUTION, n)
        else:
            esize = ealign = _SIZE[f.ctype]
        off = -(-off // ealign) * ealign
        out.append((f, off, esize * extent(f, n)))
        off += esize * extent(f, n)
        align = max(align, ealign)
    return out, -(-off // align) * align, align


def layout(n: int) -> tuple[int, int, list[tuple[str, int, str, int]], list[tuple[str, int, str, int]]]:
    """(result size, solution size, result fields, solution fields) in bytes,
    each field (name, offset, kind, count) with kind "i", "d" or "s" (the
    solutions) and count its size in ints (kind "i") or doubles: the form
    of snmotion._native.layout(n)."""
    def rows(laid):
        return [(f.name, off, {"int": "i", "double": "d"}.get(f.ctype, "s"), size // (4 if f.ctype == "int" else 8))
                for f, off, size in laid]
    res, size, _ = _laid_out(RESULT, n)
    sol, sol_size, _ = _laid_out(SOLUTION, n)
    return size, sol_size, rows(res), rows(sol)


def offsets(n: int) -> dict[str, int]:
    """The byte offset of each field of snm_result_n<n>."""
    return {f.name: off for f, off, _ in _laid_out(RESULT, n)[0]}


def solution_width(n: int) -> int:
    """Doubles per solution: sizeof(snm_solution_n<n>) / sizeof(double)."""
    return _laid_out(SOLUTION, n)[1] // 8


def solution_spans(n: int) -> dict[str, tuple[int, int]]:
    """(start, stop) in doubles of each field within a solution."""
    return {f.name: (off // 8, (off + size) // 8) for f, off, size in _laid_out(SOLUTION, n)[0]}


def struct_format(names: tuple[str, ...], n: int) -> str:
    """A ``struct`` format that reads the scalar result fields ``names``
    (in order of their offsets) from a snm_result_n<n> buffer."""
    laid = sorted((off, f) for f, off, _ in _laid_out(RESULT, n)[0] if f.name in names)
    fmt, at = "=", 0
    for off, f in laid:
        if f.extent:
            raise ValueError(f"{f.name} is not a scalar field")
        fmt += (f"{off - at}x" if off > at else "") + {"int": "i", "double": "d"}[f.ctype]
        at = off + _SIZE[f.ctype]
    return fmt


# ---------------------------------------------------------------------------
# the numpy backend's arrays (generated/python, a leading batch axis)


def array_fields() -> tuple[Field, ...]:
    """The fields of the numpy backend's dict of arrays, in order: the result
    fields but the C-only ones and sol, then the solution fields."""
    return tuple(f for f in RESULT if not f.c_only and f.ctype != "solution") + SOLUTION


def array_shape(f: Field, n: int, m: int | None = None) -> tuple[int, ...]:
    """The shape of a field per problem in the numpy backend's arrays: an
    n x n matrix as (n, n), solution fields with a leading MAXSOL axis; m
    is the number of points (n + 1 for solve, any m for decompose)."""
    shape = {"": (), "n": (n,), "nn": (n, n), "m": (n + 1 if m is None else m,)}[f.extent]
    return ((MAXSOL,) if f in SOLUTION else ()) + shape


def numpy_zeros(f: Field) -> str:
    """The generated module's allocation of f for a batch of B problems of m
    points (``N`` its n): ``np.zeros((B, 2, N, N))``, integers int64."""
    dims = ["B"] + ([str(MAXSOL)] if f in SOLUTION else []) + {"": [], "n": ["N"], "nn": ["N", "N"],
                                                                  "m": ["m"]}[f.extent]
    shape = dims[0] if len(dims) == 1 else f"({', '.join(dims)})"
    return f"np.zeros({shape}{', dtype=np.int64' if f.ctype == 'int' else ''})"


def numpy_names() -> dict[str, int]:
    """The codes as constants of the generated numpy module: the negative
    statuses by name, the cases as CASE_<name>."""
    return {**{s.name: s.value for s in STATUSES[1:]}, **{f"CASE_{c.name}": c.value for c in CASES}}
