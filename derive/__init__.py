"""snmotion.derive: Svensson & Naeve (1987) reproduced equation by equation in SymPy.

One module per section of the paper; importing this package registers every
entry (equation, lemma, case, claim, erratum) in ``derive.registry.REGISTRY``.
``snmotion report`` runs every check.

    projective       (1)-(3)   problem, projective map, lemma (3) with its proof
    reformulation    (4)-(15)
    pure_rotation    (16)
    translation      (17)-(35) down to the circle-ellipse system
    classification   (36)-(51) and the cases I-VI
    errata           what the printed text gets wrong, with counterexamples
    chain            the closed form assembled from the registered expressions
"""
from . import projective, reformulation, pure_rotation, translation, classification, errata  # noqa: F401
from .registry import REGISTRY, run_check  # noqa: F401
