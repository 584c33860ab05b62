import sys

USAGE = ("usage: python -m derive report [--json PATH] [--markdown PATH] [--update-readme README] [--only ID ...]\n"
         "       python -m derive codegen [--out DIR] [--n 3 4 5 6]")


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if argv else 2
    if argv[0] == "report":
        from .report import main as report_main
        return report_main(argv[1:])
    if argv[0] == "codegen":
        from .codegen import main as codegen_main
        return codegen_main(argv[1:])
    print(f"error: unknown command {argv[0]!r}\n{USAGE}", file=sys.stderr)
    return 2


sys.exit(main(sys.argv[1:]))
