import sys

USAGE = "usage: python -m derive report [--json PATH] [--markdown PATH] [--update-readme README] [--only ID ...]"


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if argv else 2
    if argv[0] != "report":
        print(f"error: unknown command {argv[0]!r}\n{USAGE}", file=sys.stderr)
        return 2
    from .report import main as report_main
    return report_main(argv[1:])


sys.exit(main(sys.argv[1:]))
