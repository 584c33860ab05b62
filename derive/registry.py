"""The registry: every equation, the lemma, each case, each claim the argument
leans on, and each erratum of the paper is one registered :class:`Entry`.

An entry has an id (``eq_12``, ``lemma_3``, ``case_VI``, ``claim_...``,
``erratum_...``), its statement as a SymPy object (rendered to LaTeX), the
entries it is derived from, how its check proves it (``METHODS``), and the
check itself: a function that returns a line of evidence or raises
AssertionError with what failed.  Checks prove: every derivation step by a
symbolic identity or implication (matrix symbols, the rank-one algebra,
scalar symbols, or fully symbolic entries for n = 2..6), with exact
rationals or mpmath at 60 digits on consistent instances from
``verify.instances`` as a second witness; only definitions and the cited
theorem (2) rest on data alone.

A statement is a relation, never a truth value: an ``Eq`` that SymPy would
evaluate to ``True``/``False`` must be built with ``evaluate=False`` (or given
as :class:`Tex`); registering a bare boolean is an error.  An entry whose
check rests on numbers alone (``NUMERIC_METHODS``) says why in ``numeric_why``.

An erratum's check is built from a function ``prop(form)`` that asserts the
paper's statement in the given form (``"corrected"`` or ``"printed"``) on the
counterexample data: the registered check requires the corrected form to pass
and the printed form to fail (``Erratum.prop`` is kept, so tests can feed the
printed form directly).

The entries are registered when their section module is imported.
``REGISTRY`` completes itself: the first read of it (``REGISTRY[id]``,
``in``, iteration, ``len``) imports every module of ``SECTIONS`` and puts
the entries in the order of the paper's sections, whichever modules were
imported before; so ``snmotion report`` and every reader see all of them,
while importing one section (or ``derive.closed_form``, as the code
generator does) loads only what that needs.
"""
from __future__ import annotations

import time
from collections.abc import MutableMapping
from dataclasses import dataclass, field
from importlib import import_module
from typing import Callable

import sympy as sp

__all__ = ["Tex", "Entry", "Erratum", "register", "erratum", "REGISTRY", "METHODS", "KINDS", "run_check",
           "CheckResult", "NUMERIC_METHODS", "is_bare_boolean", "refute", "SECTIONS", "load_sections"]

METHODS = {
    "symbolic general n": "a SymPy identity valid for every n (matrix symbols or the rank-one algebra)",
    "symbolic n = 2..6": "a SymPy identity with fully symbolic entries for each n = 2..6",
    "symbolic": "a SymPy identity in the scalar symbols of the step (dimension-free)",
    "exact rational": "exact rational arithmetic on seeded instances",
    "mpmath 60 digits": "mpmath at 60 digits on seeded consistent instances for n = 3..6",
}
NUMERIC_METHODS = ("exact rational", "mpmath 60 digits")
KINDS = ("equation", "lemma", "case", "claim", "erratum")

#: the modules of snmotion.derive whose import registers the entries, in the order of the paper
SECTIONS = ("projective", "reformulation", "pure_rotation", "translation", "classification", "errata")

_ENTRIES: dict[str, "Entry"] = {}      # in the order of registration
_MODULE: dict[str, str] = {}           # entry id -> the module that registered it
_STATE = {"loaded": False, "loading": False}


def load_sections() -> None:
    """Import every module of SECTIONS (once), then order the entries by
    section, each section's in the order of its file, and any others (a
    test's probes) after them in the order they came."""
    if _STATE["loaded"] or _STATE["loading"]:
        return
    _STATE["loading"] = True
    try:
        for name in SECTIONS:
            import_module(f"{__package__}.{name}")
    finally:
        _STATE["loading"] = False
    rank = {f"{__package__}.{name}": k for k, name in enumerate(SECTIONS)}
    ordered = sorted(_ENTRIES.items(), key=lambda kv: rank.get(_MODULE[kv[0]], len(SECTIONS)))
    _ENTRIES.clear()
    _ENTRIES.update(ordered)
    _STATE["loaded"] = True


class _Registry(MutableMapping):
    """The entries by id; reading it first imports the section modules
    (``load_sections``)."""

    def __getitem__(self, key):
        load_sections()
        return _ENTRIES[key]

    def __setitem__(self, key, value):
        _ENTRIES[key] = value

    def __delitem__(self, key):
        del _ENTRIES[key]
        _MODULE.pop(key, None)

    def __iter__(self):
        load_sections()
        return iter(_ENTRIES)

    def __len__(self):
        load_sections()
        return len(_ENTRIES)

    def __contains__(self, key):
        load_sections()
        return key in _ENTRIES

    def __repr__(self):
        load_sections()
        return f"REGISTRY({_ENTRIES!r})"


REGISTRY: MutableMapping[str, "Entry"] = _Registry()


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
    numeric_why: str = ""             # why the check rests on numbers alone, if it does

    @property
    def latex(self) -> str:
        return to_latex(self.statement)

    @property
    def method(self) -> str:
        return " + ".join(self.methods)

    @property
    def numeric_only(self) -> bool:
        return all(m in NUMERIC_METHODS for m in self.methods)


@dataclass
class Erratum(Entry):
    printed: object = None
    corrected: object = None
    effect: str = ""
    prop: Callable[[str], str] = field(default=None, repr=False)


def is_bare_boolean(obj) -> bool:
    """True for a statement SymPy has evaluated to a truth value."""
    if isinstance(obj, (tuple, list)):
        return any(is_bare_boolean(s) for s in obj)
    return isinstance(obj, (bool, sp.logic.boolalg.BooleanAtom))


def _add(e: Entry, module: str):
    if is_bare_boolean(e.statement) or (isinstance(e, Erratum) and
                                        (is_bare_boolean(e.printed) or is_bare_boolean(e.corrected))):
        raise ValueError(f"{e.id}: a statement evaluated to a bare boolean; build it unevaluated")
    if e.kind != "erratum" and e.numeric_only and not e.numeric_why:
        raise ValueError(f"{e.id}: rests on numbers alone and does not say why")
    if e.id in _ENTRIES:                  # not REGISTRY: registering must not import the other sections
        raise ValueError(f"duplicate entry {e.id}")
    for m in e.methods:
        if m not in METHODS:
            raise ValueError(f"{e.id}: unknown method {m!r}")
    if e.kind not in KINDS:
        raise ValueError(f"{e.id}: unknown kind {e.kind!r}")
    _ENTRIES[e.id] = e
    _MODULE[e.id] = module
    return e


def register(id, kind, label, section, statement, derived_from=(), methods=("symbolic",), summary="",
             numeric_why=""):
    """Decorator: register the decorated check function as entry ``id``."""
    def deco(fn):
        _add(Entry(id, kind, label, section, statement, tuple(derived_from), tuple(methods), fn,
                   summary or label, numeric_why), fn.__module__)
        return fn
    return deco


def refute(prop, form="printed") -> str:
    """Run ``prop(form)`` and return its failure message; raise AssertionError
    if it passes (the form was not refuted)."""
    try:
        prop(form)
    except AssertionError as ex:
        return str(ex) or "assertion failed"
    raise AssertionError(f"the {form} form passes the check: no counterexample")


def erratum(id, label, section, printed, corrected, effect, derived_from=(), methods=("symbolic",),
            numeric_why=""):
    """Decorator for an erratum: the decorated ``prop(form)`` asserts the
    statement in the given form on the erratum's data and returns evidence.
    The registered check requires ``prop("corrected")`` to pass and
    ``prop("printed")`` to fail (the counterexample)."""
    def deco(prop):
        def check():
            ev = prop("corrected")
            return f"{ev}; printed form refuted: {refute(prop)}"
        check.__doc__ = prop.__doc__
        check.__name__ = prop.__name__
        _add(Erratum(id, "erratum", label, section, corrected, tuple(derived_from), tuple(methods), check,
                     label, numeric_why, printed=printed, corrected=corrected, effect=effect, prop=prop),
             prop.__module__)
        return prop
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
