"""snmotion.verify: the mpmath reference solver of problem (1), seeded instance
generators, the checks of the generated backends and the JSON command line.

The names below are imported on first use, so that ``import snmotion`` does
not load mpmath unless the reference is asked for."""
from importlib import import_module

_EXPORTS = {"solve": "reference", "decompose": "reference", "Problem": "problem", "ProblemError": "problem",
            "parse_problem": "problem", "Result": "result", "Solution": "result", "Family": "result",
            "FamilyError": "result", "Candidate": "result", "check_solution": "result", "CASES": "result",
            "REASONS": "result"}

__all__ = list(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        value = getattr(import_module(f".{_EXPORTS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
