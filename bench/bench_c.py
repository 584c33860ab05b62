"""Benchmark of the generated C backend for n = 3..6 (one run, medians):

* ns per solve in a C batch loop over 1000 generic instances (cc -O2, the
  flags the ctypes backend uses; -O3, which unrolls the fixed-size loops; and
  -O3 -march=native, which on this machine's AVX-512 CPU is the slowest), and
  ns per problem of one snm_solve_batch_n call on the same 1000 (-O2 and -O3;
  for n = 3 two problems in the lanes of a vector), timed in rounds
  alternating with the loop;
* for n = 3, the loop against the batch call on three sets: the generic 1000,
  a RANSAC-like set (the same with one y_i of every second problem replaced by
  a random direction: many inconsistent signs, some no-positive-depth
  failures) and every instance kind (13 kinds x 40 seeds, about half exact
  degenerate cases that leave the batch's vector path);
* ns per call through Python: verify.cbackend (the checks' path: lists in,
  the compiled extension, a record of Python numbers out) and verify.cfast
  (cffi extension, float64 arrays in, (status, U, t, p) out),
  and ns per problem of verify.cfast.batch_solver on a (1e5, n, n+1) batch
  (one C call).
"""
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from snmotion.verify import cbackend, instances

sys.path.insert(0, str(Path(__file__).resolve().parent))
from docpage import stamp, update_section  # noqa: E402
from snmotion.verify.linalg import to_floats

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
CC = os.environ.get("CC", "cc")


floats = to_floats


def problem_blob(n, xs, ys):
    """The problems as the C drivers read them: an int count, then per problem
    x then y, n x (n+1) doubles each, row-major."""
    return struct.pack("<i", len(xs)) + b"".join(
        struct.pack(f"<{2 * n * (n + 1)}d", *[float(v) for row in x for v in row], *[float(v) for row in y for v in row])
        for x, y in zip(xs, ys))


def c_loop_ns(n, xs, ys, flags=("-O2",), reps=20, both=False):
    """ns per solve of the C batch loop (bench_c.c.in) over the problems xs, ys
    (sequences of n x (n+1) float arrays or nested lists); both: (loop, one
    snm_solve_batch call), timed in alternating rounds."""
    blob = problem_blob(n, xs, ys)
    with tempfile.TemporaryDirectory() as td:
        src = Path(td) / "bench.c"
        src.write_text((ROOT / "bench" / "bench_c.c.in").read_text().replace("@N@", str(n)))
        exe = Path(td) / "bench"
        subprocess.run([CC, "-std=c99", *flags, "-I", str(GEN), str(src), str(GEN / f"snm_n{n}.c"),
                        "-o", str(exe), "-lm"], check=True)
        r = subprocess.run([str(exe), str(reps)], input=blob, capture_output=True, check=True)
        loop, batch = (float(v) for v in r.stdout.split())
        return (loop, batch) if both else loop


HEAD = ("n", "C loop -O2", "C batch -O2", "C loop -O3", "C batch -O3", "C loop -O3 -march=native",
        "verify.cbackend call", "cffi call", "cffi batch (1e5)")


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--update-doc", metavar="PAGE", help="write the tables into the page's bench-c section")
    args = ap.parse_args(argv)
    count = 1000
    import numpy as np
    from snmotion.verify import cfast
    rows = []
    print("  ".join(HEAD))
    for n in (3, 4, 5, 6):
        probs = [instances.make(n, "generic", s, digits=25) for s in range(count)]
        flat = [(floats(p.x), floats(p.y)) for p in probs]
        xs, ys = [x for x, _ in flat], [y for _, y in flat]
        loop2, batch2 = c_loop_ns(n, xs, ys, ["-O2"], both=True)
        loop3, batch3 = c_loop_ns(n, xs, ys, ["-O3"], both=True)
        out = [loop2, loop3, c_loop_ns(n, xs, ys, ["-O3", "-march=native"])]
        cbackend.library(n)
        ts = []
        for _ in range(5):
            t0 = time.perf_counter()
            for x, y in flat:
                cbackend.solve_floats(x, y)
            ts.append((time.perf_counter() - t0) / count * 1e9)
        solve = cfast.solver(n)
        arrs = [(np.array(x), np.array(y)) for x, y in flat]
        tf = []
        for _ in range(5):
            t0 = time.perf_counter()
            for x, y in arrs:
                solve(x, y)
            tf.append((time.perf_counter() - t0) / count * 1e9)
        X = np.tile(np.array([a for a, _ in arrs]), (100, 1, 1))
        Y = np.tile(np.array([b for _, b in arrs]), (100, 1, 1))
        fb = cfast.batch_solver(n)
        tb = []
        for _ in range(5):
            t0 = time.perf_counter()
            fb(X, Y)
            tb.append((time.perf_counter() - t0) / len(X) * 1e9)
        rows.append((n, out[0], batch2, out[1], batch3, out[2], statistics.median(ts), statistics.median(tf),
                     statistics.median(tb)))
        print("  ".join(f"{v:.0f}" for v in rows[-1]))
    sets = mixed_sets()
    lines = [f"Measured by `make bench` on {stamp()}, `cc` = {CC}; ns per solve (medians):", "",
             "| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
    lines += ["| " + " | ".join(f"{v:.0f}" for v in r) + " |" for r in rows]
    lines += ["", "n = 3, -O2, loop against one batch call (alternating rounds):", "",
              "| set | problems | loop ns | batch ns | batch / loop |", "|---|---|---|---|---|"]
    lines += [f"| {name} | {k} | {loop:.0f} | {batch:.0f} | {batch / loop:.2f} |" for name, k, loop, batch in sets]
    text = "\n".join(lines) + "\n"
    if args.update_doc:
        update_section(args.update_doc, "bench-c", text)


def mixed_sets(count=1000):
    """n = 3: loop and batch (-O2, alternating rounds) on the generic set, a
    RANSAC-like set and every instance kind; the set's statuses counted."""
    import random
    n = 3
    gen = [instances.make(n, "generic", s, digits=25) for s in range(count)]
    generic = [(floats(p.x), floats(p.y)) for p in gen]
    rng = random.Random("bench:ransac")
    ransac = []
    for x, y in generic:
        y = [list(row) for row in y]
        if rng.random() < 0.5:
            i = rng.randrange(n + 1)
            for r in range(n):
                y[r][i] = rng.uniform(-1, 1) if r < n - 1 else rng.uniform(0.5, 1.5)
        ransac.append((x, y))
    kinds = [(floats(p.x), floats(p.y)) for kind in instances.kinds_for(n)
             for p in (instances.make(n, kind, s, digits=25) for s in range(40))]
    random.Random("bench:kinds").shuffle(kinds)
    print(f"\nn = 3, cc -O2: {'set':<28} {'problems':>8} {'loop ns':>8} {'batch ns':>9} {'batch / loop':>13}")
    out = []
    for name, probs in (("generic", generic), ("RANSAC-like (1 outlier in 1/2)", ransac), ("every instance kind", kinds)):
        loop, batch = c_loop_ns(n, [x for x, _ in probs], [y for _, y in probs], ["-O2"], both=True)
        print(f"{'':15}{name:<28} {len(probs):>8} {loop:>8.0f} {batch:>9.0f} {batch / loop:>13.2f}")
        out.append((name, len(probs), loop, batch))
    return out


if __name__ == "__main__":
    sys.exit(main())
