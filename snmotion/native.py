"""The compiled solvers, ``snmotion._native`` (the generated C, built with
the package), loaded once, and numpy views of the result structs they
write, laid out as ``snmotion.spec`` says.

This is the one loader of the extension: the public API (``snmotion.api``)
and the checks' C backend (``snmotion.verify.cbackend``) both call it, so
neither imports the other.  Each turns ``NotBuilt`` into its own error.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import spec

#: the fields of one solution struct, in the order of snmotion.spec
SOL_FIELDS = tuple(f.name for f in spec.SOLUTION)

_NAT = None


class NotBuilt(ImportError):
    """snmotion._native cannot be imported (a source checkout never built);
    the message says how to build it."""


def load():
    """The compiled extension (imported once), or NotBuilt."""
    global _NAT
    if _NAT is None:
        try:
            from . import _native as nat
        except ImportError as e:         # a source checkout that was never built
            raise NotBuilt("the compiled solvers (snmotion._native) are not built: install the package "
                           "(pip install snmotion, or pip install -e . in a clone), or use backend='numpy' "
                           f"or 'reference' ({e})") from None
        _NAT = nat
    return _NAT


@lru_cache(maxsize=None)
def layout(n: int):
    """(result size, result dtype, solution dtype): numpy views of the C
    structs as snmotion.spec lays them out, which must be the layout the
    compiled extension reports."""
    lay = spec.layout(n)
    if tuple(load().layout(n)) != lay:
        raise ImportError(f"snmotion._native: the result struct for n = {n} is not the layout of "
                          "snmotion.spec")       # pragma: no cover
    size, sol_size, rfields, sfields = lay
    base = {"i": np.int32, "d": np.float64}
    shapes = {"U": (n, n)}
    sdt = np.dtype({"names": [f[0] for f in sfields],
                    "formats": [(base[f[2]], shapes.get(f[0], (f[3],))) if f[3] > 1 else base[f[2]]
                                for f in sfields],
                    "offsets": [f[1] for f in sfields], "itemsize": sol_size})
    keys = {f.name: f.array_key for f in spec.RESULT}
    names, formats, offsets = [], [], []
    for name, off, kind, count in rfields:
        names.append(keys[name])
        offsets.append(off)
        if kind == "s":
            formats.append((sdt, (spec.MAXSOL,)))
        else:
            formats.append((base[kind], (count,)) if count > 1 else base[kind])
    return size, np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": size}), sdt


def arrays(rec: np.ndarray) -> dict:
    """Field views of C result records (a structured array of shape (B,)):
    the dict layout the numpy backend returns (snmotion.spec.array_fields)."""
    sol = rec["sol"]
    return {f.array_key: (sol if f.name in SOL_FIELDS else rec)[f.array_key] for f in spec.array_fields()}
