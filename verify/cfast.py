"""A cffi binding of the generated C solvers, compiled at run time: a
development convenience of a source checkout (the installed package calls
the solvers through its compiled ``snmotion._native``; see snmotion/api.py).

``verify.cbackend`` (ctypes) is the simple, dependency-free binding the checks
use; this one exists because per-call overhead, not the solver, dominates a
Python caller's time (ctypes: ~15 us per call, most of it argument
marshalling).  Both load the same committed sources in generated/c.

    from snmotion.verify import cfast
    solve = cfast.solver(3)
    status, sols = solve(x, y)      # x, y: float64 arrays of shape (3, 4)

``status`` is the C return value (number of solutions, or a negative SNM_*
status, see ``verify.backend_json.STATUS``); ``sols`` is a list of
``(U, t, p)`` numpy arrays, one per solution (empty on failure).  For the full
result (case, family, depths) use ``solver(n, full=True)``, which returns the
cffi struct itself.  Many problems in one call (snm_solve_batch_n, for
n = 3 two at a time in the lanes of a vector):

    status, U, t, p = cfast.batch_solver(3)(X, Y)   # X, Y: shape (B, 3, 4)

The extension is compiled on first use into ``build/cffi-cache/<sha256>/``,
keyed by the C sources and the flags, like ``verify.cbackend``.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import spec

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "generated" / "c"
CACHE = ROOT / "build" / "cffi-cache"


class CFastError(RuntimeError):
    pass


def _cdef(n: int) -> str:
    """The declarations cffi needs: the codes and structs of snmotion.spec
    (which cffi checks against the generated header when it compiles) and
    the entry points."""
    m = n + 1
    return spec.cffi_cdef(n) + f"""
int snm_solve_n{n}(const double x[{n * m}], const double y[{n * m}], snm_result_n{n} *out);
int snm_decompose_n{n}(const double L[{n * n}], const double *x, const double *y, int m, snm_result_n{n} *out);
int snm_solve_batch_n{n}(int count, const double *x, const double *y, snm_result_n{n} *out);
"""


@lru_cache(maxsize=None)
def module(n: int, flags: tuple = ("-O2",)):
    """The compiled cffi extension for n (its ``ffi`` and ``lib``)."""
    try:
        import cffi
    except ImportError as e:            # pragma: no cover - cffi is a dependency
        raise CFastError("verify.cfast needs cffi (pip install cffi)") from e
    src, hdr = SRC / f"snm_n{n}.c", SRC / f"snm_n{n}.h"
    if not src.exists():
        raise CFastError(f"no generated C solver for n = {n} ({src}); run  snmotion codegen --n {n}")
    digest = hashlib.sha256(src.read_bytes() + hdr.read_bytes() + _cdef(n).encode()
                            + " ".join(flags).encode() + cffi.__version__.encode()
                            + sys.version.encode()).hexdigest()[:16]
    name = f"_snm_n{n}_cffi"
    out = CACHE / digest
    so = next(out.glob(f"{name}*.so"), None) if out.exists() else None
    if so is None:
        from .cbackend import CBackendError, _in_clone
        try:
            _in_clone()
        except CBackendError as e:
            raise CFastError(str(e)) from None
        tmp = CACHE / f"{digest}.{os.getpid()}.tmp"
        tmp.mkdir(parents=True, exist_ok=True)
        ffib = cffi.FFI()
        ffib.cdef(_cdef(n))
        ffib.set_source(name, f'#include "snm_n{n}.h"', sources=[str(src)], include_dirs=[str(SRC)],
                        extra_compile_args=["-std=c99", *flags], libraries=["m"])
        try:
            built = ffib.compile(tmpdir=str(tmp), verbose=False)
        except Exception as e:          # a compiler error, reported with its text
            raise CFastError(f"building the cffi extension for n = {n} failed: {e}") from e
        try:
            os.replace(tmp, out)
        except OSError:                 # another process won the race
            pass
        so = next(out.glob(f"{name}*.so"))
        del built
    found = importlib.util.spec_from_file_location(name, so)
    mod = importlib.util.module_from_spec(found)
    found.loader.exec_module(mod)
    return mod


def _layout(mod, n: int):
    """(result pointer type, result size and offset of sol[] in doubles,
    doubles per solution) of the result struct, as snmotion.spec lays it out
    and the compiled module confirms."""
    ffi = mod.ffi
    res, sol = f"snm_result_n{n}", f"snm_solution_n{n}"
    size, sol_size = spec.layout(n)[:2]
    off = spec.offsets(n)["sol"]
    if (ffi.sizeof(res), ffi.offsetof(res, "sol"), ffi.sizeof(sol)) != (size, off, sol_size):  # pragma: no cover
        raise CFastError(f"the cffi module's result struct for n = {n} is not the layout of snmotion.spec")
    return f"{res} *", size // 8, off // 8, spec.solution_width(n)


def _f64(a):
    """a as a C-contiguous float64 array, without a copy when it is one."""
    if type(a) is not np.ndarray or a.dtype != np.float64 or not a.flags.c_contiguous:
        a = np.ascontiguousarray(a, dtype=np.float64)
    return a


def _unpacker(mod, n: int):
    """(new raw result buffer, raw -> (status, U, t, p) views) for n."""
    rtype, size, off, width = _layout(mod, n)
    (u0, u1), (t0, t1), (p0, p1) = (spec.solution_spans(n)[q] for q in ("U", "t", "p"))
    buf = mod.ffi.from_buffer

    def new():
        raw = np.empty(size)
        return raw, buf(rtype, raw)

    def views(raw, k):
        sol = raw[off:off + spec.MAXSOL * width].reshape(spec.MAXSOL, width)[:k if k > 0 else 0]
        return k, sol[:, u0:u1].reshape(-1, n, n), sol[:, t0:t1], sol[:, p0:p1]
    return new, views


def solver(n: int, full: bool = False):
    """A function (x, y) -> (status, U, t, p) for n x (n+1) float64 arrays,
    where U, t, p are arrays of shape (k, n, n), (k, n), (k, n) holding the
    k = max(status, 0) solutions (views into one fresh buffer per call).  With
    ``full=True`` (x, y) -> (status, result struct) (the cffi struct, with the
    case, family flag, depths, L and singular values)."""
    mod = module(n)
    ffi, lib = mod.ffi, mod.lib
    f = getattr(lib, f"snm_solve_n{n}")
    shape = (n, n + 1)
    rtype = _layout(mod, n)[0]
    new, views = _unpacker(mod, n)
    buf = ffi.from_buffer

    def _arg(a, what):
        a = _f64(a)
        if a.shape != shape:
            raise ValueError(f"{what} must have shape {shape}, got {a.shape}")
        return buf("double[]", a)

    if full:
        def solve_full(x, y):
            res = ffi.new(rtype)
            return f(_arg(x, "x"), _arg(y, "y"), res), res
        return solve_full

    def solve(x, y):
        raw, out = new()
        return views(raw, f(_arg(x, "x"), _arg(y, "y"), out))
    return solve


def decomposer(n: int):
    """A function (L, x, y=None) -> (status, U, t, p) for the map entry point
    (snm_decompose): L n x n, x and y n x m float64 arrays."""
    mod = module(n)
    ffi, lib = mod.ffi, mod.lib
    g = getattr(lib, f"snm_decompose_n{n}")
    new, views = _unpacker(mod, n)
    buf, NULL = ffi.from_buffer, ffi.NULL

    def decompose(L, x, y=None):
        L, x = _f64(L), _f64(x)
        if L.shape != (n, n):
            raise ValueError(f"L must have shape {(n, n)}, got {L.shape}")
        if x.ndim != 2 or x.shape[0] != n:
            raise ValueError(f"x must have shape ({n}, m), got {x.shape}")
        if y is not None:
            y = _f64(y)
            if y.shape != x.shape:
                raise ValueError(f"y must have the shape of x {x.shape}, got {y.shape}")
        raw, out = new()
        k = g(buf("double[]", L), buf("double[]", x) if x.size else NULL,
              NULL if y is None else (buf("double[]", y) if y.size else NULL), x.shape[1], out)
        return views(raw, k)
    return decompose


def batch_solver(n: int):
    """A function (x, y) -> (status, U, t, p) for float64 arrays of shape
    (B, n, n+1), solved by one snm_solve_batch_n call: status (B,) int32, the
    return value snm_solve_n gives for each problem; U (B, 2, n, n), t and p
    (B, 2, n), of which row b holds max(status[b], 0) solutions (the other
    slots are zero).  The arrays are views into one buffer of the C results."""
    mod = module(n)
    ffi, lib = mod.ffi, mod.lib
    f = getattr(lib, f"snm_solve_batch_n{n}")
    rtype, size, off, width = _layout(mod, n)
    (u0, u1), (t0, t1), (p0, p1) = (spec.solution_spans(n)[q] for q in ("U", "t", "p"))
    S = spec.MAXSOL
    shape = (n, n + 1)
    buf = ffi.from_buffer

    def solve_batch(x, y):
        x, y = _f64(x), _f64(y)
        if x.ndim != 3 or x.shape[1:] != shape:
            raise ValueError(f"x must have shape (B, {n}, {n + 1}), got {x.shape}")
        if y.shape != x.shape:
            raise ValueError(f"y must have the shape of x {x.shape}, got {y.shape}")
        count = x.shape[0]
        if count >= 2 ** 31:
            raise ValueError(f"at most 2**31 - 1 problems per call, got {count}")
        raw = np.empty((count, size))
        if count:
            rv = f(count, buf("double[]", x), buf("double[]", y), buf(rtype, raw))
            if rv != 0:                 # pragma: no cover - the arguments are checked above
                raise CFastError(f"snm_solve_batch_n{n} returned {rv}")
        status = raw.view(np.int32)[:, spec.offsets(n)["status"] // 4]
        sol = raw[:, off:off + S * width].reshape(count, S, width)
        return status, sol[:, :, u0:u1].reshape(count, S, n, n), sol[:, :, t0:t1], sol[:, :, p0:p1]
    return solve_batch
