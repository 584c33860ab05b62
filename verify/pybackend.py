"""The generated numpy solvers (generated/python/snm_n<n>.py), loaded from
their files so that what is tested is exactly what is committed."""
from __future__ import annotations

import importlib.util
from functools import lru_cache
from pathlib import Path

import numpy as np

from .backend_json import to_json

SRC = Path(__file__).resolve().parent.parent / "generated" / "python"


class PyBackendError(RuntimeError):
    pass


@lru_cache(maxsize=None)
def module(n: int):
    path = SRC / f"snm_n{n}.py"
    if not path.exists():
        raise PyBackendError(f"no generated Python solver for n = {n} ({path}); run  snmotion codegen --n {n}")
    spec = importlib.util.spec_from_file_location(f"snmotion_generated_n{n}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def solve_batch(x, y):
    x = np.asarray(x, dtype=float)
    return module(x.shape[-2]).solve(x, y)


def decompose_batch(L, x, y=None):
    L = np.asarray(L, dtype=float)
    return module(L.shape[-1]).decompose(L, x, y)


def raw_result(r, k: int, n: int) -> dict:
    """Batch entry k as plain Python numbers (see verify.backend_json)."""
    ns = int(r["nsol"][k]) if int(r["status"][k]) > 0 else 0
    return {"status": int(r["status"][k]), "case": int(r["case"][k]), "family": int(r["family"][k]),
            "eps": int(r["eps"][k]), "L": [float(v) for v in r["L"][k].reshape(-1)],
            "sigma": [float(v) for v in r["sigma"][k]], "cond": float(r["cond"][k]),
            "solutions": [{"U": [float(v) for v in r["U"][k, j].reshape(-1)],
                           **{q: [float(v) for v in r[q][k, j]] for q in ("t", "p", "alpha", "beta")},
                           "residual": float(r["residual"][k, j]), "error": float(r["error"][k, j])}
                          for j in range(ns)]}


def result_json(r, k: int, n: int) -> dict:
    """Batch entry k in the JSON layout of ``snmotion solve``."""
    return to_json(n, raw_result(r, k, n))
