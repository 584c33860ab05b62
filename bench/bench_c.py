"""Benchmark of the generated C backend for n = 3..6 (one run, medians):

* ns per solve in a C batch loop over 1000 generic instances (cc -O2, the
  flags the ctypes backend uses; and -O3 -march=native for reference);
* ns per call through Python (ctypes, including the list -> double[] copies).
"""
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from verify import cbackend, instances

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
CC = os.environ.get("CC", "cc")


def floats(m):
    return [[float(m[r, c]) for c in range(m.cols)] for r in range(m.rows)]


def main():
    count = 1000
    print(f"{'n':>2} {'C loop -O2 ns':>14} {'C loop -O3 native ns':>21} {'ctypes call ns':>15}")
    for n in (3, 4, 5, 6):
        probs = [instances.make(n, "generic", s, digits=25) for s in range(count)]
        flat = [(floats(p.x), floats(p.y)) for p in probs]
        blob = struct.pack("<i", count) + b"".join(
            struct.pack(f"<{2 * n * (n + 1)}d", *[v for row in x for v in row], *[v for row in y for v in row])
            for x, y in flat)
        out = []
        with tempfile.TemporaryDirectory() as td:
            src = Path(td) / "bench.c"
            src.write_text((ROOT / "bench" / "bench_c.c.in").read_text().replace("@N@", str(n)))
            for flags in (["-O2"], ["-O3", "-march=native"]):
                exe = Path(td) / "bench"
                subprocess.run([CC, "-std=c99", *flags, "-I", str(GEN), str(src), str(GEN / f"snm_n{n}.c"),
                                "-o", str(exe), "-lm"], check=True)
                r = subprocess.run([str(exe), "20"], input=blob, capture_output=True, check=True)
                out.append(float(r.stdout))
        cbackend.library(n)
        ts = []
        for _ in range(5):
            t0 = time.perf_counter()
            for x, y in flat:
                cbackend.solve_floats(x, y)
            ts.append((time.perf_counter() - t0) / count * 1e9)
        print(f"{n:>2} {out[0]:>14.0f} {out[1]:>21.0f} {statistics.median(ts):>15.0f}")


if __name__ == "__main__":
    sys.exit(main())
