"""The registry: every equation, the lemma, each case, each claim the argument
leans on, and each erratum of the paper is one registered :class:`Entry`.

An entry has an id (``eq_12``, ``lemma_3``, ``case_VI``, ``claim_...``,
``erratum_...``), its statement as a SymPy object (rendered to LaTeX), the
entries it is derived from, how its check proves it (``METHODS``), and the
check itself: a function that returns a line of evidence or raises
AssertionError with what failed.  Checks prove: symbolic identities wherever
SymPy carries them, otherwise exact rationals or mpmath at 60 digits on
consistent instances from ``verify.instances``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable

import sympy as sp

__all__ = ["Tex", "Entry", "Erratum", "register", "erratum", "REGISTRY", "METHODS", "KINDS", "run_check",
           "CheckResult"]

METHODS = {
    "symbolic general n": "a SymPy identity valid for every n (matrix symbols or the rank-one algebra)",
    "symbolic n = 2..6": "a SymPy identity with fully symbolic entries for each n = 2..6",
    "symbolic": "a SymPy identity in the scalar symbols of the step (dimension-free)",
    "exact rational": "exact rational arithmetic on seeded instances",
    "mpmath 60 digits": "mpmath at 60 digits on seeded consistent instances for n = 3..6",
}
KINDS = ("equation", "lemma", "case", "claim", "erratum")

REGISTRY: dict[str, "Entry"] = {}


class Tex(str):
    """A statement given directly as LaTeX, for steps that are not a single
    SymPy expression (rendered as is)."""


def to_latex(obj) -> str:
    if isinstance(obj, (tuple, list)):
        return r",\quad ".join(to_latex(s) for s in obj)
    return str(obj) if isinstance(obj, str) else sp.latex(obj)


@dataclass
class Entry:
    id: str
    kind: str
    label: str
    section: str
    statement: object                 # a SymPy object (or a tuple of them)
    derived_from: tuple
    methods: tuple                    # the METHODS the check uses
    check: Callable[[], str] = field(repr=False)
    summary: str = ""

    @property
    def latex(self) -> str:
        return to_latex(self.statement)

    @property
    def method(self) -> str:
        return " + ".join(self.methods)


@dataclass
class Erratum(Entry):
    printed: object = None
    corrected: object = None
    effect: str = ""


def _add(e: Entry):
    if e.id in REGISTRY:
        raise ValueError(f"duplicate entry {e.id}")
    for m in e.methods:
        if m not in METHODS:
            raise ValueError(f"{e.id}: unknown method {m!r}")
    if e.kind not in KINDS:
        raise ValueError(f"{e.id}: unknown kind {e.kind!r}")
    REGISTRY[e.id] = e
    return e


def register(id, kind, label, section, statement, derived_from=(), methods=("symbolic",), summary=""):
    """Decorator: register the decorated check function as entry ``id``."""
    def deco(fn):
        _add(Entry(id, kind, label, section, statement, tuple(derived_from), tuple(methods), fn,
                   summary or label))
        return fn
    return deco


def erratum(id, label, section, printed, corrected, effect, derived_from=(), methods=("symbolic",)):
    """Decorator for an erratum: the check must show the printed form false (a
    counterexample) and the corrected form true."""
    def deco(fn):
        _add(Erratum(id, "erratum", label, section, corrected, tuple(derived_from), tuple(methods), fn,
                     label, printed=printed, corrected=corrected, effect=effect))
        return fn
    return deco


@dataclass
class CheckResult:
    id: str
    ok: bool
    evidence: str
    seconds: float


def run_check(e: Entry) -> CheckResult:
    t0 = time.perf_counter()
    try:
        ev = e.check()
        ok = True
    except AssertionError as ex:
        ok, ev = False, f"FAILED: {ex}"
    except Exception as ex:  # a check that crashes has not proved anything
        ok, ev = False, f"ERROR: {type(ex).__name__}: {ex}"
    return CheckResult(e.id, ok, ev or "", time.perf_counter() - t0)
