"""Where the lines of the generated solvers come from: printed from IR
statements by a printer of codegen/printers.py, or a template file's own text.

    python bench/codegen_share.py

Every file of `snmotion codegen` is generated once more with each printer's
`block` (the one walk that prints statements, for every backend and port)
marking the lines it returns; a file's lines are then counted as printed
(marked) or template (the rest: the framing, the runtime that is not
straight-line, comments).  Blank lines are not counted.  Nothing is written.
"""
from __future__ import annotations

import inspect

from snmotion.codegen import files, printers

MARK = "\x00"


def _marking(block):
    def wrapped(self, *args, **kw):
        return [MARK + line for line in block(self, *args, **kw)]
    return wrapped


def main() -> None:
    classes = [c for _, c in inspect.getmembers(printers, inspect.isclass)
               if c.__module__ == printers.__name__ and "block" in c.__dict__]
    saved = {c: c.__dict__["block"] for c in classes}
    for c in classes:
        c.block = _marking(saved[c])
    for f in (files.common_n3_context, files.common_general_context, files.block_context, files.complete_program,
              files.map_program):
        f.cache_clear()
    try:
        outputs = {}
        for n in files.PORT_NS:
            for name, text in files.generate(n).items():
                if name.endswith(".c"):
                    outputs[f"c/{name}"] = text
            outputs[f"python/snm_n{n}.py"] = files.generate_python(n)
        for port, gen in files.PORTS.items():
            for name, text in gen().items():
                outputs[f"{port}/{name}"] = text
    finally:
        for c in classes:
            c.block = saved[c]
        for f in (files.common_n3_context, files.common_general_context, files.block_context,
                  files.complete_program, files.map_program):
            f.cache_clear()
    print("| files | lines | printed from IR | template |")
    print("|---|---|---|---|")
    groups = {}
    for path, text in outputs.items():
        lines = [ln for ln in text.splitlines() if ln.strip(MARK + " \t")]
        printed = sum(MARK in ln for ln in lines)
        key = path.split("/")[0] + ("/" + path.split("/")[-1] if path.startswith(("c/", "python/")) else "")
        g = groups.setdefault(key, [0, 0])
        g[0] += len(lines)
        g[1] += printed
    for key, (total, printed) in groups.items():
        print(f"| {key} | {total} | {printed} ({100 * printed / total:.0f}%) | {total - printed} "
              f"({100 * (total - printed) / total:.0f}%) |")


if __name__ == "__main__":
    main()
