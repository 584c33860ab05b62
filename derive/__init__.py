"""snmotion.derive: Svensson & Naeve (1987) reproduced equation by equation in SymPy.

One module per section of the paper; importing a section module registers
its entries (equation, lemma, case, claim, erratum) in
``derive.registry.REGISTRY``, and the first read of ``REGISTRY`` imports
every section, so it always holds them all.  ``snmotion report`` runs every
check.

    closed_form      the exported symbols and closed-form expressions, defined once (SymPy only)
    projective       (1)-(3)   problem, projective map, lemma (3) with its proof
    reformulation    (4)-(15)
    pure_rotation    (16)
    translation      (17)-(35) down to the circle-ellipse system
    classification   (36)-(51) and the cases I-VI
    errata           what the printed text gets wrong, with counterexamples
    chain            the closed form assembled from the registered expressions

Importing this package imports none of them: ``REGISTRY``, ``run_check`` and
the modules above are attributes loaded on first use (``derive.REGISTRY``,
``derive.translation``, ``from snmotion.derive import REGISTRY``), so that
the code generator, which reads ``derive.closed_form`` only, does not load
the registry, its checks or the instances they run on.
"""
from importlib import import_module
from importlib.util import find_spec

_FROM_REGISTRY = ("REGISTRY", "run_check")


def __getattr__(name):
    if name in _FROM_REGISTRY:
        value = getattr(import_module(".registry", __name__), name)
    elif not name.startswith("_") and find_spec(f"{__name__}.{name}") is not None:
        value = import_module(f".{name}", __name__)
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    from pkgutil import iter_modules
    return sorted({*globals(), *_FROM_REGISTRY, *(m.name for m in iter_modules(__path__))})
