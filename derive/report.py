"""``snmotion report``: run every registered check and print a table."""
from __future__ import annotations

import json
import sys
import time

from .registry import KINDS, METHODS, REGISTRY, Erratum, run_check, to_latex

BEGIN = "<!-- derive-report:begin -->"
END = "<!-- derive-report:end -->"


def entries():
    """In the order of registration: the modules follow the paper's sections."""
    return list(REGISTRY.values())


def run_all():
    return [(e, run_check(e)) for e in entries()]


def text_table(rows, out=None):
    out = out or sys.stdout
    w_id = max(len(e.id) for e, _ in rows)
    print(f"{'entry':<{w_id}}  {'kind':<8}  {'statement':<60}  {'derived from':<28}  {'method':<44}  "
          f"{'status':<6}  {'s':>5}", file=out)
    for e, r in rows:
        st = e.summary if len(e.summary) <= 60 else e.summary[:57] + "..."
        df = ", ".join(e.derived_from)
        df = df if len(df) <= 28 else df[:25] + "..."
        print(f"{e.id:<{w_id}}  {e.kind:<8}  {st:<60}  {df:<28}  {e.method:<44}  "
              f"{'pass' if r.ok else 'FAIL':<6}  {r.seconds:5.2f}", file=out)
        if not r.ok:
            print(f"    {r.evidence}", file=out)


def summary(entries_):
    """Counts by kind and by method, and the entries whose check rests on
    numbers alone (with why).  An entry counts once under each method it uses."""
    entries_ = list(entries_)
    by_kind = {k: sum(1 for e in entries_ if e.kind == k) for k in KINDS}
    by_method = {m: sum(1 for e in entries_ if m in e.methods) for m in METHODS}
    numeric = [(e.id, e.numeric_why) for e in entries_ if e.kind != "erratum" and e.numeric_only]
    errata_numeric = [e.id for e in entries_ if e.kind == "erratum" and set(e.methods) == {"mpmath 60 digits"}]
    return dict(total=len(entries_), by_kind=by_kind, by_method=by_method, numeric_only=numeric,
                errata_on_data=errata_numeric)


def summary_lines(sm, md=False):
    kinds = ", ".join(f"{v} {k}{'' if v == 1 else ('a' if k == 'erratum' else 's')}".replace("erratuma", "errata")
                      for k, v in sm["by_kind"].items())
    methods = ", ".join(f"{m}: {v}" for m, v in sm["by_method"].items())
    b = "* " if md else ""
    out = [f"{b}{sm['total']} entries: {kinds}.",
           f"{b}By method (an entry counts under each method it uses): {methods}.",
           f"{b}Entries that rest on numbers alone ({len(sm['numeric_only'])}; definitions and the cited theorem "
           f"(2), no derivation step):"]
    for i, why in sm["numeric_only"]:
        out.append(f"{'  * ' if md else '    '}{'`' + i + '`' if md else i}: {why}")
    out.append(f"{b}Errata whose counterexample is seeded 60-digit data ({len(sm['errata_on_data'])} of "
               f"{sm['by_kind']['erratum']}; the others' are exact or symbolic): "
               + ", ".join(f"`{i}`" if md else i for i in sm["errata_on_data"]) + ".")
    return out


def markdown(rows) -> str:
    lines = ["Summary:", ""] + summary_lines(summary(e for e, _ in rows), md=True) + [""]
    lines += ["| entry | kind | statement | derived from | method | status |",
              "|---|---|---|---|---|---|"]
    for e, r in rows:
        st = e.summary.replace("|", "\\|")
        lines.append(f"| `{e.id}` | {e.kind} | {st} | {', '.join(e.derived_from)} | {e.method} | "
                     f"{'pass' if r.ok else 'FAIL'} |")
    lines += ["", "Errata (printed -> corrected; what it changes):", ""]
    for e, r in rows:
        if isinstance(e, Erratum):
            lines.append(f"* `{e.id}`: {e.label}. Printed ${_tex(e.printed)}$, corrected ${_tex(e.corrected)}$. "
                         f"{e.effect[0].upper() + e.effect[1:]}.")
    return "\n".join(lines) + "\n"


def _tex(obj):
    return to_latex(obj)


def as_json(rows):
    out = []
    for e, r in rows:
        d = {"id": e.id, "kind": e.kind, "label": e.label, "section": e.section, "statement_latex": e.latex,
             "derived_from": list(e.derived_from), "method": e.method, "methods": list(e.methods),
             "status": "pass" if r.ok else "fail", "evidence": r.evidence, "seconds": round(r.seconds, 3)}
        if e.numeric_why:
            d["numeric_why"] = e.numeric_why
        if isinstance(e, Erratum):
            d.update(printed_latex=_tex(e.printed), corrected_latex=_tex(e.corrected), effect=e.effect)
        out.append(d)
    return out


def update_doc(path, md):
    text = open(path, encoding="utf-8").read()
    if BEGIN not in text or END not in text:
        raise SystemExit(f"error: {path} has no {BEGIN} ... {END} section")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = head + BEGIN + "\n" + md + END + tail
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(new)


def main(argv=None, prog: str = "snmotion report") -> int:
    import argparse
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", metavar="PATH", help="also write the results as JSON")
    ap.add_argument("--markdown", metavar="PATH", help="also write the markdown table")
    ap.add_argument("--update-doc", metavar="PAGE", help="replace the report section of a docs page (docs/paper.md)")
    ap.add_argument("--only", nargs="+", metavar="ID", help="run only these entries")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    if args.only:
        unknown = [i for i in args.only if i not in REGISTRY]
        if unknown:
            print(f"error: unknown entries: {', '.join(unknown)}", file=sys.stderr)
            return 2
        rows = [(REGISTRY[i], run_check(REGISTRY[i])) for i in args.only]
    else:
        rows = run_all()
    total = time.perf_counter() - t0
    text_table(rows)
    fails = [e.id for e, r in rows if not r.ok]
    kinds = {}
    for e, _ in rows:
        kinds[e.kind] = kinds.get(e.kind, 0) + 1
    print(f"{len(rows)} entries ({', '.join(f'{v} {k}' for k, v in kinds.items())}); "
          f"{len(rows) - len(fails)} pass, {len(fails)} fail; {total:.1f} s")
    for line in summary_lines(summary(e for e, _ in rows))[1:]:
        print(line)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(as_json(rows), fh, indent=1)
    md = markdown(rows)
    if args.markdown:
        with open(args.markdown, "w", encoding="utf-8") as fh:
            fh.write(md)
    if args.update_doc:
        update_doc(args.update_doc, md)
    return 1 if fails else 0
