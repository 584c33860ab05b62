"""The public solver API: `solve` and `decompose` with one result
type for every backend.

Backends:

* ``"c"`` (default): the generated C solvers, compiled into
  ``snmotion._native`` when the package is built (n = 3..6);
* ``"numpy"``: the generated numpy solvers (generated/python, n = 3..6),
  batch-vectorised;
* ``"reference"``: the mpmath reference solver at 60 digits (any n >= 3), an
  independent implementation of the paper; exact for exact input and slow.

Conventions are the paper's: x, y of shape (n, n+1), column i the direction
x_i (resp. y_i) of point i; the solution satisfies U alpha_i x_i + t =
beta_i y_i and p^T alpha_i x_i = 1 with alpha_i, beta_i > 0, |t| = 1 unless
the motion is a pure rotation (t = 0).
"""
from __future__ import annotations

import os
import struct
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np

from . import native, spec
from .codes import CASES, STATUS, Case, Status

__all__ = ["solve", "decompose", "Result", "BatchResult", "Solution", "Status", "Case", "InputError",
           "BACKENDS", "FLOAT_NS"]

#: Backends of `solve` and `decompose`.
BACKENDS = ("c", "numpy", "reference")
#: The n the float backends (c, numpy) are generated for.
FLOAT_NS = (3, 4, 5, 6)
_F64 = np.dtype(np.float64)


class InputError(ValueError):
    """Input that is not a problem the solver can be asked: the message names
    the argument and what is wrong with it."""


_STATUS_OF = {code: Status(code) for code in STATUS}
_CASE_OF = {code: Case(code) for code in CASES}
_REASON_STATUS = {name: Status(code) for code, name in STATUS.items()}
_CASE_NAME = {name: Case(code) for code, name in CASES.items()}


class Solution(NamedTuple):
    """One solution of (1): rotation U (n x n), translation t (|t| = 1, or 0
    for a pure rotation), plane p (p^T alpha_i x_i = 1), the depths alpha,
    beta (one per point), the largest relative residual of (1) and of
    U^T U = I in float64 (0 for the reference, which checks at 60 digits),
    and ``error``: the estimated error of U, t, p and the depths (relative)
    that rounding the input to float64 causes (the result's ``cond``
    carried through the solve to first order; docs/accuracy.md says how it
    compares with the error measured; None where it is not estimated: the
    reference, and fits to noisy matches, whose error is the noise's)."""

    U: np.ndarray
    t: np.ndarray
    p: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    residual: float
    error: float | None = None


# ---------------------------------------------------------------------------
# input validation


def _array(a: Any, name: str) -> np.ndarray:
    """a as a float64 array (a copy if it is not one), or InputError."""
    if isinstance(a, np.ndarray) and a.dtype == _F64:
        arr = a
    else:
        try:
            arr = np.asarray(a)
        except Exception as e:          # ragged nested sequences and the like
            raise InputError(f"{name} is not a numeric array: {e}") from None
        if arr.dtype.kind not in "biuf":
            raise InputError(f"{name} must be a real numeric array, got dtype {arr.dtype}")
        arr = arr.astype(np.float64)
    return arr


def _finite(arr: np.ndarray, name: str) -> None:
    if not np.isfinite(arr).all():
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        raise InputError(f"{name} has a non-finite entry {float(arr[bad])} at index {bad}")


def _backend(backend: str, n: int | None) -> str:
    if backend == "python":
        backend = "numpy"
    if backend not in BACKENDS:
        raise InputError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if n is not None and backend != "reference" and n not in FLOAT_NS:
        raise InputError(f"n = {n}: the {backend} backend is generated for n = 3..6; use backend='reference' "
                         f"for other n")
    return backend


def _points(x: Any, y: Any) -> tuple[np.ndarray, np.ndarray, bool]:
    """(x, y, batched) for solve: shapes (n, n+1) or (B, n, n+1)."""
    x, y = _array(x, "x"), _array(y, "y")
    if x.ndim not in (2, 3) or x.shape[-1] != x.shape[-2] + 1:
        raise InputError(f"x must have shape (n, n+1) or (B, n, n+1) (columns are the n+1 points), got {x.shape}")
    if x.shape[-2] < 3:
        raise InputError(f"n must be at least 3 (x has shape {x.shape})")
    if y.shape != x.shape:
        raise InputError(f"y must have the shape of x {x.shape}, got {y.shape}")
    _finite(x, "x")
    _finite(y, "y")
    return np.ascontiguousarray(x), np.ascontiguousarray(y), x.ndim == 3


# ---------------------------------------------------------------------------
# the result types


class Result:
    """The answer for one problem.

    ``status`` (`Status`) and ``case`` (`Case`); ``solutions``,
    a tuple of `Solution` (two in the generic case VI, one in cases
    I, II; for a family one member); ``family``: True for the pure-rotation
    (16) and case III families, whose members `member()` draws; ``eps``
    (epsilon of (4)-(5), 0 where not computed), ``L`` (the map (2) with the
    sign rule, |det L| = 1) and ``sigma`` (its singular values, ascending),
    None where the solver stopped before them; ``cond`` (float backends): the
    condition estimate, L is determined by the data to about cond times
    DBL_EPSILON (None for the reference and before it is computed).
    ``bool(result)`` is True when solved."""

    __slots__ = ("n", "status", "case", "family", "eps", "backend", "_src", "_member", "_solutions", "_L",
                 "_sigma", "_views")

    def __init__(self, n, status, case, family, eps, backend, src, member=None):
        # src: a C result buffer, or (arrays, k) of a batch, or (solutions, L, sigma) as they are
        self.n, self.status, self.case, self.family, self.eps, self.backend = n, status, case, family, eps, backend
        self._src, self._member, self._solutions, self._L, self._sigma = src, member, None, None, None
        self._views = None

    def _field(self, name):
        src = self._src
        if isinstance(src, tuple):       # (arrays, k) of a batch
            return src[0][name][src[1]]
        if self._views is None:          # a C result buffer, viewed on first use
            self._views = _c_arrays(np.frombuffer(src, dtype=_c_layout(self.n)[1]))
        return self._views[name][0]

    @property
    def solutions(self) -> tuple[Solution, ...]:
        if self._solutions is not None:
            return self._solutions
        if isinstance(self._src, tuple) and len(self._src) == 3:
            sols = self._src[0]
        elif self.status != Status.SOLVED:
            sols = ()
        elif not isinstance(self._src, tuple):
            sols = _c_solutions(self.n, self._src)
        else:
            sols = tuple(Solution(*(np.array(self._field(q)[j]) for q in ("U", "t", "p", "alpha", "beta")),
                                  float(self._field("residual")[j]), float(self._field("error")[j]))
                         for j in range(int(self._field("nsol"))))
        self._solutions = sols
        return sols

    def _map_field(self, name, shape):
        if isinstance(self._src, tuple) and len(self._src) == 3:
            return self._src[1 if name == "L" else 2]
        if self.status not in _HAS_L:
            return None
        return np.array(self._field(name)).reshape(shape)

    @property
    def L(self) -> np.ndarray | None:
        if self._L is None:
            self._L = self._map_field("L", (self.n, self.n))
        return self._L

    @property
    def cond(self) -> float | None:
        if isinstance(self._src, tuple) and len(self._src) == 3:
            return None
        c = float(self._field("cond"))
        return c if c > 0.0 else None

    @property
    def sigma(self) -> np.ndarray | None:
        if self._sigma is None:
            self._sigma = self._map_field("sigma", (self.n,))
        return self._sigma

    def member(self, param: Any) -> Solution:
        """The member of a family for a parameter: for a pure rotation p (any
        plane with p^T x_i > 0 for every point), for case III u (non-zero,
        u^T x_i < 0 for every point after normalising).  InputError if this
        result is not a family or the parameter gives no member."""
        if not self.family or self._member is None:
            raise InputError(f"member(): this result is not a family (case {self.case.name}, "
                             f"status {self.status.name})")
        q = _array(param, "param").reshape(-1)
        if q.shape != (self.n,):
            raise InputError(f"param must have {self.n} entries, got shape {np.shape(param)}")
        _finite(q, "param")
        return self._member(np.ascontiguousarray(q))

    def __bool__(self) -> bool:
        return self.status == Status.SOLVED

    def __repr__(self) -> str:
        what = f"{len(self.solutions)} solution(s)" if self.status == Status.SOLVED else self.status.name
        fam = ", family" if self.family else ""
        return f"<snmotion.Result n={self.n} case={self.case.name} {what}{fam} backend={self.backend}>"


_HAS_L = tuple(s for s in Status if s.has_map)


class _CResult(Result):
    """A Result over one C result buffer, its fields decoded on first use (a
    single call stays cheap; the buffer is the result's own)."""

    __slots__ = ("_rv", "_head", "_args")
    backend = "c"

    def __init__(self, n, rv, buf, args):
        # args: (x, y) or (x, y, m) of the call, kept (copied) only for a family's member()
        self.n, self._rv, self._src, self._args, self._head = n, rv, buf, args, None
        self._solutions = self._L = self._sigma = self._views = None

    def _decode(self):
        if self._head is not None:
            return self._head
        rv = self._rv
        _, kase, eps, family = _HEAD4.unpack_from(self._src)
        if rv > 0:
            status, case = _SOLVED_CASE.get(kase, (Status.SOLVED, Case.NONE))
        else:
            (status, case), family = _FAILED[rv], 0
        self._head = (status, case, family != 0, eps)
        return self._head

    status = property(lambda self: self._decode()[0])
    case = property(lambda self: self._decode()[1])
    family = property(lambda self: self._decode()[2])
    eps = property(lambda self: self._decode()[3])

    @property
    def _member(self):
        return _c_member(self.n, bytes(self._src), *self._args) if self.family and self._args else None


class BatchResult:
    """The answers for B problems as arrays: ``status`` (B,) of Status codes
    (0 = SOLVED), ``case`` (B,) of Case codes, ``nsol`` (B,), ``family`` (B,)
    bool, ``eps``, ``cond`` (B,), and ``U`` (B, 2, n, n), ``t``, ``p`` (B, 2, n),
    ``alpha``, ``beta`` (B, 2, n+1), ``residual``, ``error`` (B, 2), of which problem b holds
    ``nsol[b]`` solutions (the other slots are zero).  ``result[b]`` is the
    `Result` of problem b; ``len(result)`` is B."""

    def __init__(self, n: int, arrays: dict, backend: str, member_of=None):
        self.n, self.backend, self._arrays, self._member_of = n, backend, arrays, member_of
        rv = arrays["status"]
        self.status = np.where(rv > 0, 0, rv).astype(np.int32)
        self.nsol = np.where(rv > 0, arrays["nsol"], 0).astype(np.int32)
        self.case = np.where(rv > 0, arrays["case"], 0).astype(np.int32)
        self.family = (rv > 0) & (arrays["family"] != 0)
        self.eps = np.asarray(arrays["eps"], dtype=np.int32)
        self.cond = np.where(rv > 0, arrays["cond"], 0.0)
        for q in _SOL_FIELDS:
            setattr(self, q, arrays[q])

    def __len__(self) -> int:
        return len(self.status)

    def __getitem__(self, b: int) -> Result:
        B = len(self)
        if not isinstance(b, (int, np.integer)) or not -B <= b < B:
            raise IndexError(f"problem index {b!r} out of range for a batch of {B}")
        b = int(b) % B
        return _result_from_arrays(self.n, self._arrays, b, self.backend,
                                   None if self._member_of is None else self._member_of(b))


def _result_from_arrays(n, arrays, k, backend, member=None) -> Result:
    rv = int(arrays["status"][k])
    status = Status.SOLVED if rv > 0 else _STATUS_OF[rv]
    case = _CASE_OF.get(int(arrays["case"][k]), Case.NONE) if rv > 0 else Case.NONE
    family = bool(rv > 0 and arrays["family"][k])
    return Result(n, status, case, family, int(arrays["eps"][k]), backend, (arrays, k), member if family else None)


# ---------------------------------------------------------------------------
# the C backend (snmotion._native)


_NAT = None


def _native():
    """The compiled extension (loaded once, by snmotion.native), or InputError saying how to build it."""
    global _NAT
    if _NAT is None:
        try:
            _NAT = native.load()
        except native.NotBuilt as e:
            raise InputError(str(e)) from None
    return _NAT


#: (result size, result dtype, solution dtype) of the C structs for n (snmotion.native.layout)
_c_layout = native.layout


# the leading int fields, read without a numpy view; their offsets are the same for every n
_HEAD4 = struct.Struct(spec.struct_format(("status", "kase", "eps", "family"), 3))
_HEADN = struct.Struct(spec.struct_format(("nsol",), 3))
_FAMILY = struct.Struct(spec.struct_format(("family",), 3))
_SOL_FIELDS = native.SOL_FIELDS
#: field views of C result records, the dict layout of the numpy backend (snmotion.native.arrays)
_c_arrays = native.arrays


@lru_cache(maxsize=None)
def _c_sol_fields(n: int):
    """(offset of sol[0], doubles per solution, [(start, stop)] of U, t, p, alpha, beta, residual, error) in doubles."""
    spans = spec.solution_spans(n)
    return spec.offsets(n)["sol"] // 8, spec.solution_width(n), [spans[q] for q in _SOL_FIELDS]


def _c_sol_at(n: int, d: np.ndarray, o: int) -> Solution:
    """The solution struct whose doubles start at d[o] (views into d)."""
    (u0, u1), (t0, t1), (p0, p1), (a0, a1), (b0, b1), (r0, _), (e0, _) = _c_sol_fields(n)[2]
    return Solution(d[o + u0:o + u1].reshape(n, n), d[o + t0:o + t1], d[o + p0:o + p1], d[o + a0:o + a1],
                    d[o + b0:o + b1], float(d[o + r0]), float(d[o + e0]))


def _c_solutions(n: int, buf) -> tuple[Solution, ...]:
    """The solutions of one C result buffer (views into a copy of it)."""
    k = _HEADN.unpack_from(buf)[0]
    off, width, _ = _c_sol_fields(n)
    d = np.frombuffer(bytes(buf), dtype=np.float64)
    return tuple(_c_sol_at(n, d, off + j * width) for j in range(k))


def _c_solution(n: int, buf) -> Solution:
    """One solution struct written by a family member call."""
    return _c_sol_at(n, np.frombuffer(bytes(buf), dtype=np.float64), 0)


def _c_member(n, res_buf, x, y, m=None):
    """member(param) of a C family result: snm_family_member (solve) or
    snm_map_family_member (decompose, m points)."""
    nat = _native()

    def member(param):
        out = bytearray(_c_layout(n)[2].itemsize)
        if m is None:
            rv = nat.family_member(n, res_buf, x, y, param, out)
        else:
            rv = nat.map_family_member(n, res_buf, x, y, m, param, out)
        if rv < 0:
            raise InputError(f"param {param.tolist()} gives no member of the family ({_STATUS_OF[rv].name})")
        return _c_solution(n, out)
    return member


_SOLVED_CASE = {code: (Status.SOLVED, case) for code, case in _CASE_OF.items()}
_FAILED = {code: (status, Case.NONE) for code, status in _STATUS_OF.items()}


def _c_single(n, rv, buf, args) -> Result:
    """The Result of one C call (solve or decompose); args (x, y[, m]) are
    copied for a family, whose member() calls the C again."""
    if rv > 0 and _FAMILY.unpack_from(buf)[0]:
        args = tuple(a if a is None or isinstance(a, int) else a.copy() for a in args)
    else:
        args = None
    return _CResult(n, rv, buf, args)


_SIZES: dict = {}


def _c_solve(x, y, n):
    nat = _NAT or _native()
    try:
        buf = bytearray(_SIZES[n])
    except KeyError:
        buf = bytearray(_SIZES.setdefault(n, _c_layout(n)[0]))
    rv = nat.solve(n, x, y, buf)
    # non-finite input: name it (for n >= 4 the C reports a zero column first, so look there too)
    if rv in (Status.NONFINITE_INPUT, Status.NOT_GENERAL_POSITION):
        _finite(x, "x")
        _finite(y, "y")
    return _c_single(n, rv, buf, (x, y))


#: below this many problems a batch runs on one thread (a thread's start costs more than it saves)
_THREAD_MIN = 16384
_POOL = None


def _threads(threads, B) -> int:
    if threads is None:
        try:
            cores = len(os.sched_getaffinity(0))
        except (AttributeError, OSError):     # pragma: no cover - not Linux
            cores = os.cpu_count() or 1
        return max(1, min(cores, 8, B // _THREAD_MIN))
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise InputError(f"threads must be a positive integer or None, got {threads!r}")
    return max(1, min(int(threads), B))


def _c_solve_batch(x, y, n, threads=None) -> BatchResult:
    global _POOL
    nat = _native()
    B = x.shape[0]
    if B >= 2 ** 31:
        raise InputError(f"at most 2**31 - 1 problems per call, got {B}")
    raw = np.empty(B, dtype=_c_layout(n)[1])     # the C writes every byte of each result
    T = _threads(threads, B)
    if T == 1:
        if B:
            nat.solve_batch(n, B, x, y, raw)
    else:
        # contiguous chunks, one per thread (the C releases the GIL); each problem's result is the
        # same bitwise whatever the chunking (the batch entry point equals the single solve)
        from concurrent.futures import ThreadPoolExecutor
        if _POOL is None or _POOL._max_workers < T:
            _POOL = ThreadPoolExecutor(max_workers=T, thread_name_prefix="snmotion")
        cuts = [B * k // T for k in range(T + 1)]
        list(_POOL.map(lambda k: nat.solve_batch(n, cuts[k + 1] - cuts[k], x[cuts[k]:cuts[k + 1]],
                                                 y[cuts[k]:cuts[k + 1]], raw[cuts[k]:cuts[k + 1]]), range(T)))
    return BatchResult(n, _c_arrays(raw), "c", member_of=lambda b: _c_member(n, raw[b:b + 1], x[b], y[b]))


# ---------------------------------------------------------------------------
# the numpy backend (generated/python)


def _np_module(n):
    from .verify import pybackend
    return pybackend.module(n)


def _np_member(n, arrays, k, x, y, from_map):
    mod = _np_module(n)

    def member(param):
        L = np.asarray(arrays["L"][k]).reshape(1, n, n)
        yy = L[0] @ x if y is None else y          # without y, L x_i are the matches (L has its sign)
        ok, U, t, p, a, b, res = mod.family_member(L, np.asarray(arrays["case"][k])[None], x[None],
                                                   yy[None], param[None],
                                                   float(arrays["tol_eq"][k]), from_map=from_map)
        if not ok[0]:
            raise InputError(f"param {param.tolist()} gives no member of the family")
        one = {key: np.asarray(arrays[key][k])[None] for key in ("status", "cond", "sigma", "case", "family", "eps")}
        one.update(p=np.stack([p[0], p[0]])[None], nsol=np.array([1]))
        err = float(mod._errors(one, x[None])["error"][0, 0])
        return Solution(U[0], t[0], p[0], a[0], b[0], float(res[0]), err)
    return member


# ---------------------------------------------------------------------------
# the reference backend (verify/reference.py, mpmath)


def _ref_solution(s) -> Solution:
    from mpmath import mp
    n = s.U.rows
    f = float
    return Solution(np.array([[f(s.U[r, c]) for c in range(n)] for r in range(n)]),
                    np.array([f(v) for v in s.t]), np.array([f(v) for v in s.p]),
                    np.array([f(v) for v in s.alpha]), np.array([f(v) for v in s.beta]),
                    f(max(s.residuals.values())) if s.residuals else 0.0, None) if isinstance(s.U, mp.matrix) else s


def _ref_result(r) -> Result:
    from .verify.result import FamilyError
    if r.case == "none":
        status, case = _REASON_STATUS[r.reason], Case.NONE
    else:
        status, case = Status.SOLVED, _CASE_NAME[r.case]
    fam = r.family is not None and status == Status.SOLVED
    sols = [r.family.canonical] if fam and r.family.canonical is not None else ([] if fam else r.solutions)
    member = None
    if fam:
        def member(param, _f=r.family):
            try:
                return _ref_solution(_f.member([float(v) for v in param]))
            except FamilyError as e:
                raise InputError(f"param {param.tolist()} gives no member of the family: {e}") from None
    n = r.n
    L = None if r.L is None else np.array([[float(r.L[i, j]) for j in range(n)] for i in range(n)])
    sigma = None if r.sigma is None else np.array([float(v) for v in r.sigma])
    return Result(n, status, case, fam, int(r.eps or 0), "reference",
                  (tuple(_ref_solution(s) for s in sols), L, sigma), member)


# ---------------------------------------------------------------------------
# public entry points


def solve(x: Any, y: Any, *, backend: str = "c", threads: int | None = None) -> Result | BatchResult:
    """Every solution of problem (1) for the n+1 matched directions.

    x, y: arrays of shape (n, n+1) (column i is point i), or (B, n, n+1) for
    B problems at once (one C call, no Python loop per problem), in which case
    a `BatchResult` of arrays comes back; ``threads`` (c backend) is the
    number of threads a batch runs on (default: one per available core, up
    to 8, for batches of at least 16384 problems; the results are the same
    bitwise on any number).  Integer, float32 and
    non-contiguous arrays are converted.  Raises `InputError` for
    input that is not a problem (shapes, NaN or infinity, non-numeric data);
    a problem with no solution is not an error, its ``status`` says why.

    ```pycon
    >>> import numpy as np, snmotion
    >>> x = np.array([[0., 1, 0, 1], [0, 0, 1, 1], [1, 1, 1, 1]])       # four points on z = 1
    >>> R = np.array([[0.8, -0.6, 0], [0.6, 0.8, 0], [0, 0, 1]])
    >>> X2 = R @ x + np.array([[0.1], [0.2], [0.5]])                   # moved: U = R, t = (0.1, 0.2, 0.5)
    >>> r = snmotion.solve(x, X2 / X2[2])                              # the second view's image points
    >>> r.status, r.case, len(r.solutions)
    (<Status.SOLVED: 0>, <Case.VI: 6>, 2)
    >>> any(np.allclose(s.U, R) for s in r.solutions)
    True

    ```
    """
    if threads is not None:
        _threads(threads, 1)                     # named if it is not a thread count
    if backend == "c" and type(x) is np.ndarray and type(y) is np.ndarray:
        n = len(x)
        if 3 <= n <= 6:
            try:                         # the common call: shapes, dtype, layout checked by the C module
                return _c_solve(x, y, n)
            except (ValueError, BufferError):
                pass                     # not C-contiguous float64 of shape (n, n+1): checked, converted below
    x, y, batched = _points(x, y)
    n = x.shape[-2]
    backend = _backend(backend, n)
    if backend == "c":
        return _c_solve_batch(x, y, n, threads) if batched else _c_solve(x, y, n)
    if backend == "numpy":
        arrays = _np_module(n).solve(x if batched else x[None], y if batched else y[None])
        def member_of(b):
            return _np_member(n, arrays, b, (x if batched else x[None])[b], (y if batched else y[None])[b], False)
        br = BatchResult(n, arrays, "numpy", member_of)
        return br if batched else br[0]
    from .verify.reference import solve as ref_solve
    if batched:
        raise InputError("the reference backend solves one problem per call: pass x, y of shape (n, n+1)")
    return _ref_result(ref_solve(x, y))


def decompose(L: Any, x: Any, y: Any = None, *, backend: str = "c") -> Result:
    """The solutions for a given map L (x_i -> y_i up to scale, the map (2)):
    L of shape (n, n) (any non-zero scale, either sign), the directions x of
    shape (n, m), m >= 1, whose depths must all be positive, and optionally
    their matches y (same shape), which fix the sign of L; without y, L is
    taken to map x_i to positive multiples of y_i.  Returns a `Result`
    whose solutions have every depth positive on all m points (alpha and beta
    hold the first min(m, n+1) of them for the C backend, all m otherwise).

    ```pycon
    >>> import numpy as np, snmotion
    >>> R = np.array([[0.8, -0.6, 0], [0.6, 0.8, 0], [0, 0, 1]])
    >>> t, p = np.array([0.1, 0.2, 0.5]), np.array([0., 0, 1])          # the plane z = 1
    >>> x = np.array([[0., 1, 0, 1, .5], [0, 0, 1, 1, .5], [1, 1, 1, 1, 1]])
    >>> r = snmotion.decompose(R + np.outer(t, p), x)
    >>> len(r.solutions), sum(np.allclose(s.U, R) for s in r.solutions)      # two planes fit these points
    (2, 1)

    ```
    """
    L = _array(L, "L")
    x = _array(x, "x")
    if L.ndim != 2 or L.shape[0] != L.shape[1]:
        raise InputError(f"L must be a square matrix (n, n), got shape {L.shape}")
    n = L.shape[0]
    if n < 3:
        raise InputError(f"n must be at least 3 (L has shape {L.shape})")
    if x.ndim == 1 and x.shape == (n,):
        x = x[:, None]
    if x.ndim != 2 or x.shape[0] != n:
        raise InputError(f"x must have shape ({n}, m): one column per point, got {x.shape}")
    if x.shape[1] < 1:
        raise InputError("x must hold at least one point (shape (n, m) with m >= 1)")
    if y is not None:
        y = _array(y, "y")
        if y.ndim == 1 and y.shape == (n,):
            y = y[:, None]
        if y.shape != x.shape:
            raise InputError(f"y must have the shape of x {x.shape}, got {y.shape}")
        _finite(y, "y")
        y = np.ascontiguousarray(y)
    _finite(L, "L")
    _finite(x, "x")
    L, x = np.ascontiguousarray(L), np.ascontiguousarray(x)
    backend = _backend(backend, n)
    m = x.shape[1]
    if backend == "c":
        nat = _native()
        buf = bytearray(_c_layout(n)[0])
        rv = nat.decompose(n, L, x, y, m, buf)
        return _c_single(n, rv, buf, (x, y, m))
    if backend == "numpy":
        arrays = _np_module(n).decompose(L[None], x[None], None if y is None else y[None])
        return _result_from_arrays(n, arrays, 0, "numpy", _np_member(n, arrays, 0, x, y, True))
    from .verify.reference import decompose as ref_decompose
    return _ref_result(ref_decompose(L, x, y))
