"""The generated C solvers (generated/c/snm_n<n>.c) as the checks call them.

:func:`solve_floats`, :func:`decompose_floats` and the JSON forms call the
solvers compiled into the package (``snmotion._native``, built with the
wheel), so nothing here needs a compiler at run time.

:func:`library` is a development convenience of a clone: it compiles a
generated source with the system C compiler (``$CC``, default ``cc``) and
given flags into ``build/c-cache/`` and loads it through ctypes (the speed
benchmarks use it to compare compilers and flags).  The shared library is
named by the SHA-256 of the source, so an edited or regenerated source is
rebuilt and a stale one is never loaded.
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
from types import SimpleNamespace
from functools import lru_cache
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "generated" / "c"
CACHE = ROOT / "build" / "c-cache"

from .. import native, spec
from .backend_json import CASES, STATUS, to_json  # noqa: F401  (re-exported)


class CBackendError(RuntimeError):
    pass


def _in_clone() -> None:
    if not (ROOT / "pyproject.toml").exists():
        raise CBackendError("compiling the generated C at run time is a development convenience of a source "
                            "checkout; an installed snmotion uses its compiled snmotion._native")


def generated_source(n: int) -> Path:
    """generated/c/snm_n<n>.c, or CBackendError saying how to make it."""
    src = SRC / f"snm_n{n}.c"
    if not src.exists():
        raise CBackendError(f"no generated C solver for n = {n} ({src}); run  snmotion codegen --n {n}")
    return src


def compile_shared(so: Path, sources, include_dirs=(), flags=("-O2",)) -> Path:
    """Compile C99 sources into the shared object so (unless it exists),
    atomically, with $CC (default cc); the caller names so by a digest of
    everything that goes into it.  CBackendError carries the compiler's
    message."""
    if not so.exists():
        _in_clone()
        so.parent.mkdir(parents=True, exist_ok=True)
        cc = os.environ.get("CC", "cc")
        if shutil.which(cc) is None:
            raise CBackendError(f"no C compiler {cc!r} on PATH (set $CC)")
        tmp = so.with_suffix(f".{os.getpid()}.tmp")
        cmd = [cc, "-std=c99", *flags, "-shared", "-fPIC", *[f"-I{d}" for d in include_dirs],
               *map(str, sources), "-o", str(tmp), "-lm"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise CBackendError(f"compiling {', '.join(Path(s).name for s in sources)} failed:\n{r.stderr}")
        os.replace(tmp, so)
    return so


@lru_cache(maxsize=None)
def library(n: int, flags: tuple = ("-O2",)):
    src = generated_source(n)
    text = src.read_bytes() + (SRC / f"snm_n{n}.h").read_bytes() + " ".join(flags).encode()
    digest = hashlib.sha256(text).hexdigest()[:16]
    so = compile_shared(CACHE / f"libsnm_n{n}_{digest}.so", [src], flags=flags)
    lib = ctypes.CDLL(str(so))
    Sol, Res = spec.ctypes_structs(n)
    f = getattr(lib, f"snm_solve_n{n}")
    f.restype = ctypes.c_int
    f.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double), ctypes.POINTER(Res)]
    g = getattr(lib, f"snm_decompose_n{n}")
    g.restype = ctypes.c_int
    g.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double),
                  ctypes.POINTER(ctypes.c_double), ctypes.c_int, ctypes.POINTER(Res)]
    return lib, f, Sol, Res


def _record(n: int, buf) -> SimpleNamespace:
    """A C result buffer as attributes (res.kase, res.sol[j].U, ...), the
    fields of snmotion.spec that the numpy backend's arrays have too."""
    a = native.arrays(np.frombuffer(buf, dtype=native.layout(n)[1]))

    def value(v):
        return v.reshape(-1).tolist() if v.ndim else (int(v) if v.dtype.kind == "i" else float(v))
    sol = set(spec.SOLUTION)
    head = {f.name: value(a[f.array_key][0]) for f in spec.array_fields() if f not in sol}
    sols = [SimpleNamespace(**{f.name: value(a[f.name][0, j]) for f in spec.SOLUTION}) for j in range(spec.MAXSOL)]
    return SimpleNamespace(**head, sol=sols)


def _native(n: int):
    if n not in (3, 4, 5, 6):
        raise CBackendError(f"no generated C solver for n = {n}: the C backend covers n = 3..6; "
                            f"run  snmotion codegen --n {n}  for the source")
    try:
        return native.load(), bytearray(native.layout(n)[0])
    except native.NotBuilt as e:
        raise CBackendError(str(e)) from None


def decompose_floats(L, x, y=None):
    """The map entry point snm_decompose_n: L n x n, x (and y) n x m nested
    lists (or arrays) of floats.  Returns (return value, result)."""
    n = len(L)
    L = np.ascontiguousarray(L, dtype=float)
    x = np.ascontiguousarray(x, dtype=float)
    if L.shape != (n, n) or x.ndim != 2 or x.shape[0] != n:
        raise ValueError(f"L must be {n} x {n} and x {n} x m")
    if y is not None:
        y = np.ascontiguousarray(y, dtype=float)
        if y.shape != x.shape:
            raise ValueError(f"y must have the shape of x ({n} x {x.shape[1]})")
    nat, buf = _native(n)
    rv = nat.decompose(n, L, x, y, x.shape[1], buf)
    return rv, _record(n, buf)


def decompose_json(L, x, y=None) -> dict:
    n = len(L)
    rv, res = decompose_floats(L, x, y)
    return result_json(rv, res, n)


def solve_floats(x, y):
    """x, y: n x (n+1) nested lists (or arrays) of floats.  Returns (return value, result)."""
    x = np.ascontiguousarray(x, dtype=float)
    y = np.ascontiguousarray(y, dtype=float)
    n = x.shape[0]
    nat, buf = _native(n)
    rv = nat.solve(n, x, y, buf)
    return rv, _record(n, buf)


def raw_result(rv, res, n) -> dict:
    """The C result as plain Python numbers (see verify.backend_json)."""
    k = res.nsol if rv > 0 else 0
    return {"status": rv, "case": res.kase, "family": res.family, "eps": res.eps, "L": list(res.L),
            "sigma": list(res.sigma), "cond": res.cond,
            "solutions": [{"U": list(res.sol[j].U), "t": list(res.sol[j].t), "p": list(res.sol[j].p),
                           "alpha": list(res.sol[j].alpha), "beta": list(res.sol[j].beta),
                           "residual": res.sol[j].residual, "error": res.sol[j].error} for j in range(k)]}


def result_json(rv, res, n) -> dict:
    """The C result in the JSON layout of ``snmotion solve``."""
    return to_json(n, raw_result(rv, res, n))


def solve_json(x, y) -> dict:
    n = len(x)
    rv, res = solve_floats(x, y)
    return result_json(rv, res, n)
