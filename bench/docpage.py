"""What the benchmarks share: the machine they ran on, and writing a
generated table into its section of a docs page (between
``<!-- NAME:begin -->`` and ``<!-- NAME:end -->``)."""
from __future__ import annotations

import datetime
import os
import platform
from pathlib import Path


def machine() -> str:
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model or platform.processor()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def stamp() -> str:
    """'<date>, <machine>' for a table's caption."""
    return f"{datetime.date.today().isoformat()}, {machine()}"


def update_section(path, name: str, text: str) -> None:
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    p = Path(path)
    s = p.read_text()
    if begin not in s or end not in s:
        raise SystemExit(f"{path} has no {begin} ... {end} section")
    a = s.index(begin) + len(begin)
    b = s.index(end)
    p.write_text(s[:a] + "\n" + text + s[b:])
