"""The generated C solvers (generated/c/snm_n<n>.c), compiled on first use and
called through ctypes.

The shared library is built with the system C compiler (``$CC``, default
``cc``) into ``build/c-cache/`` next to the sources, named by the SHA-256 of
the source, so an edited or regenerated source is rebuilt and a stale one is
never loaded.
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import subprocess
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "generated" / "c"
CACHE = ROOT / "build" / "c-cache"

from .backend_json import CASES, STATUS, to_json  # noqa: F401  (re-exported)


class CBackendError(RuntimeError):
    pass


def _structs(n):
    m = n + 1

    class Sol(ctypes.Structure):
        _fields_ = [("U", ctypes.c_double * (n * n)), ("t", ctypes.c_double * n), ("p", ctypes.c_double * n),
                    ("alpha", ctypes.c_double * m), ("beta", ctypes.c_double * m), ("residual", ctypes.c_double)]

    class Res(ctypes.Structure):
        _fields_ = [("status", ctypes.c_int), ("kase", ctypes.c_int), ("eps", ctypes.c_int),
                    ("family", ctypes.c_int), ("nsol", ctypes.c_int), ("from_map", ctypes.c_int), ("L", ctypes.c_double * (n * n)),
                    ("sigma", ctypes.c_double * n), ("tol_eq", ctypes.c_double),
                    ("tol_kappa", ctypes.c_double), ("sol", Sol * 2)]
    return Sol, Res


def generated_source(n: int) -> Path:
    """generated/c/snm_n<n>.c, or CBackendError saying how to make it."""
    src = SRC / f"snm_n{n}.c"
    if not src.exists():
        raise CBackendError(f"no generated C solver for n = {n} ({src}); run  python -m derive codegen --n {n}")
    return src


def compile_shared(so: Path, sources, include_dirs=(), flags=("-O2",)) -> Path:
    """Compile C99 sources into the shared object so (unless it exists),
    atomically, with $CC (default cc); the caller names so by a digest of
    everything that goes into it.  CBackendError carries the compiler's
    message."""
    if not so.exists():
        so.parent.mkdir(parents=True, exist_ok=True)
        cc = os.environ.get("CC", "cc")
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
    Sol, Res = _structs(n)
    f = getattr(lib, f"snm_solve_n{n}")
    f.restype = ctypes.c_int
    f.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double), ctypes.POINTER(Res)]
    g = getattr(lib, f"snm_decompose_n{n}")
    g.restype = ctypes.c_int
    g.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double),
                  ctypes.POINTER(ctypes.c_double), ctypes.c_int, ctypes.POINTER(Res)]
    return lib, f, Sol, Res


def decompose_floats(L, x, y=None):
    """The map entry point snm_decompose_n: L n x n, x (and y) n x m nested
    lists (or arrays) of floats.  Returns (return value, Res)."""
    n = len(L)
    lib, _, _, Res = library(n)
    g = getattr(lib, f"snm_decompose_n{n}")
    m = len(x[0]) if len(x) else 0
    if len(x) != n or any(len(row) != m for row in x) or any(len(row) != n for row in L):
        raise ValueError(f"L must be {n} x {n} and x {n} x m")
    if y is not None and (len(y) != n or any(len(row) != m for row in y)):
        raise ValueError(f"y must have the shape of x ({n} x {m})")
    A = (ctypes.c_double * (n * n))(*[float(L[r][c]) for r in range(n) for c in range(n)])
    X = (ctypes.c_double * max(n * m, 1))(*[float(x[r][c]) for r in range(n) for c in range(m)])
    Y = None if y is None else (ctypes.c_double * max(n * m, 1))(
        *[float(y[r][c]) for r in range(n) for c in range(m)])
    res = Res()
    rv = g(A, X, Y, m, ctypes.byref(res))
    return rv, res


def decompose_json(L, x, y=None) -> dict:
    n = len(L)
    rv, res = decompose_floats(L, x, y)
    return result_json(rv, res, n)


def solve_floats(x, y):
    """x, y: n x (n+1) nested lists of floats.  Returns (return value, Res)."""
    n = len(x)
    _, f, _, Res = library(n)
    m = n + 1
    X = (ctypes.c_double * (n * m))(*[float(x[r][c]) for r in range(n) for c in range(m)])
    Y = (ctypes.c_double * (n * m))(*[float(y[r][c]) for r in range(n) for c in range(m)])
    res = Res()
    rv = f(X, Y, ctypes.byref(res))
    return rv, res


def raw_result(rv, res, n) -> dict:
    """The C result as plain Python numbers (see verify.backend_json)."""
    k = res.nsol if rv > 0 else 0
    return {"status": rv, "case": res.kase, "family": res.family, "eps": res.eps, "L": list(res.L),
            "sigma": list(res.sigma),
            "solutions": [{"U": list(res.sol[j].U), "t": list(res.sol[j].t), "p": list(res.sol[j].p),
                           "alpha": list(res.sol[j].alpha), "beta": list(res.sol[j].beta)} for j in range(k)]}


def result_json(rv, res, n) -> dict:
    """The C result in the JSON layout of ``python -m verify solve``."""
    return to_json(n, raw_result(rv, res, n))


def solve_json(x, y) -> dict:
    n = len(x)
    rv, res = solve_floats(x, y)
    return result_json(rv, res, n)
