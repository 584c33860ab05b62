"""Benchmark: the mpmath reference solver, median time per solve for n = 3..6
on generic instances at the default 60 digits."""
import statistics
import time

from snmotion.verify import instances, solve

for n in (3, 4, 5, 6):
    insts = [instances.make(n, "generic", s) for s in range(20)]
    ts = []
    for inst in insts:
        t0 = time.perf_counter()
        solve(inst.x, inst.y)
        ts.append(time.perf_counter() - t0)
    print(f"reference solver n={n}: median {1e3 * statistics.median(ts):.1f} ms per solve (20 instances, dps 60)")
