"""``snmotion`` (also ``python -m snmotion``): the one command line.

    snmotion solve [--backend reference|c|numpy] [--jsonl] PROBLEMS.json   solve problems given as JSON
    snmotion decompose ...        the same for map problems {"L", "x", "y"?} (solve takes both)
    snmotion instances ...        write seeded instances
    snmotion run                  solve the built-in instance set with the reference, print the table
    snmotion check                check the generated backends against the reference
    snmotion check-port -- CMD    check an external solver (JSON lines in and out) against the reference
    snmotion vectors              write the test vectors for ports
    snmotion report               run every check of the derivation (needs the derive extra)
    snmotion codegen              print the C and numpy solvers (needs the derive extra)

``snmotion COMMAND --help`` says what each does and takes.
"""
from __future__ import annotations

import sys

_DERIVE = {"report": ("report", "run every check of the derivation and print the table"),
           "codegen": ("codegen", "generate the C and numpy solvers and their headers")}


def _usage() -> str:
    from .verify.cli import COMMANDS
    rows = [*COMMANDS.items(), *((k, v[1]) for k, v in _DERIVE.items())]
    return ("usage: snmotion COMMAND [options]   (snmotion COMMAND --help for each)\n\ncommands:\n"
            + "\n".join(f"  {k:<11} {v}" for k, v in rows)
            + "\n\n  --version   print the version")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(_usage(), file=sys.stdout if argv else sys.stderr)
        return 0 if argv else 2
    if argv[0] == "--version":
        from ._version import __version__
        print(f"snmotion {__version__}")
        return 0
    if argv[0] in _DERIVE:
        try:
            import sympy  # noqa: F401
        except ImportError:
            print(f"error: snmotion {argv[0]} needs SymPy: pip install 'snmotion[derive]'", file=sys.stderr)
            return 2
        if argv[0] == "report":
            from .derive.report import main as report_main
            return report_main(argv[1:], prog="snmotion report")
        from .codegen.files import main as codegen_main
        return codegen_main(argv[1:], prog="snmotion codegen")
    from .verify.cli import COMMANDS, main as verify_main
    if argv[0] not in COMMANDS:
        print(f"error: unknown command {argv[0]!r}\n{_usage()}", file=sys.stderr)
        return 2
    return verify_main(argv)
