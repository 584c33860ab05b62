"""A minimal CPython extension of one generated C solver (verify/ext/
snm_fastcall.c.in, METH_FASTCALL and the buffer protocol, no numpy C API),
compiled on first use into build/ext-cache/ by the system compiler against
the committed generated/c sources: a development convenience of a source
checkout, which the peer benchmark times against the other bindings (the
installed package has snmotion._native, built with the wheel).

    from snmotion.verify import fastcall
    solve_into, width = fastcall.solver(3)
    out = numpy.empty((2, width))   # snmotion.spec.MAXSOL rows
    k = solve_into(x, y, out)       # x, y: C-contiguous float64 (3, 4)
    # rows 0..k-1 of out: snm_solution_n3, U (row-major), t, p, alpha, beta, residual, error

It writes into a buffer the caller owns (no allocation per call), the
pattern of numpy's ``out=``; ``verify.cfast`` returns fresh arrays instead.
"""
from __future__ import annotations

import hashlib
import importlib.util
import sys
import sysconfig
from functools import lru_cache
from pathlib import Path

from .. import spec

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
CACHE = ROOT / "build" / "ext-cache"


class FastCallError(RuntimeError):
    pass


@lru_cache(maxsize=None)
def solver(n: int, flags: tuple = ("-O2",)):
    """(solve_into, width) for n; width = doubles per solution row
    (snmotion.spec.solution_width, which the extension checks on import)."""
    from .cbackend import CBackendError, compile_shared, generated_source
    m = n + 1
    width = spec.solution_width(n)
    try:
        src = generated_source(n)
    except CBackendError as e:
        raise FastCallError(str(e)) from None
    text = (ROOT / "verify" / "ext" / "snm_fastcall.c.in").read_text()
    text = (text.replace("@NM@", str(n * m)).replace("@N@", str(n)).replace("@M@", str(m)).replace("@W@", str(width))
            .replace("@MAXSOL@", str(spec.MAXSOL)).replace("@ROW@", ", ".join(f.name for f in spec.SOLUTION)))
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    digest = hashlib.sha256(text.encode() + src.read_bytes() + (GEN / f"snm_n{n}.h").read_bytes()
                            + " ".join(flags).encode() + sys.version.encode()).hexdigest()[:16]
    name = f"_snm_fast_n{n}"
    so = CACHE / digest / f"{name}{suffix}"
    if not so.exists():
        c = so.parent / f"{name}.c"
        c.parent.mkdir(parents=True, exist_ok=True)
        c.write_text(text)
        try:
            compile_shared(so, [c, src], include_dirs=(sysconfig.get_paths()["include"], GEN), flags=flags)
        except CBackendError as e:
            raise FastCallError(f"building the extension for n = {n} failed: {e}") from None
    found = importlib.util.spec_from_file_location(name, so)
    mod = importlib.util.module_from_spec(found)
    found.loader.exec_module(mod)
    return mod.solve_into, width
