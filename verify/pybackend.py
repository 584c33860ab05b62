"""The generated numpy solvers (generated/python/snm_n<n>.py), loaded from
their files so that what is tested is exactly what is committed."""
from __future__ import annotations

import importlib.util
from functools import lru_cache
from pathlib import Path

import numpy as np

from .cbackend import CASES, STATUS

SRC = Path(__file__).resolve().parent.parent / "generated" / "python"


class PyBackendError(RuntimeError):
    pass


@lru_cache(maxsize=None)
def module(n: int):
    path = SRC / f"snm_n{n}.py"
    if not path.exists():
        raise PyBackendError(f"no generated Python solver for n = {n} ({path}); run  python -m derive codegen --n {n}")
    spec = importlib.util.spec_from_file_location(f"snmotion_generated_n{n}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def solve_batch(x, y):
    x = np.asarray(x, dtype=float)
    return module(x.shape[-2]).solve(x, y)


def _num(v) -> str:
    return repr(float(v))


def result_json(r, k: int, n: int) -> dict:
    """Batch entry k in the JSON layout of ``python -m verify solve``."""
    rv = int(r["status"][k])

    def mat(a):
        return [[_num(a[i, j]) for j in range(n)] for i in range(n)]

    sols = [{"U": mat(r["U"][k, j]), "t": [_num(v) for v in r["t"][k, j]], "p": [_num(v) for v in r["p"][k, j]],
             "alpha": [_num(v) for v in r["alpha"][k, j]], "beta": [_num(v) for v in r["beta"][k, j]]}
            for j in range(int(r["nsol"][k]))] if rv > 0 else []
    case = CASES.get(int(r["case"][k]), "none") if rv > 0 else "none"
    family = None
    if rv > 0 and r["family"][k]:
        family = {"kind": case, "parameter": "p" if case == "pure_rotation" else "u",
                  "U": mat(r["L"][k]) if case == "pure_rotation" else None, "member": sols[0]}
        sols = []
    has_L = rv > 0 or rv in (-5, -6, -7)
    return {"n": n, "case": case, "reason": STATUS.get(rv) if rv <= 0 else None,
            "candidate_case": CASES.get(int(r["case"][k])) if rv == -7 and r["case"][k] else None,
            "solutions": sols, "family": family, "eps": int(r["eps"][k]) or None,
            "L": mat(r["L"][k]) if has_L else None,
            "sigma": [_num(v) for v in r["sigma"][k]] if has_L else None, "status": rv}
