"""Benchmark of the generated numpy backend: time per problem at batch 1e5
(1000 distinct generic instances tiled 100 times), median of 3 runs, with
the C batch (snmotion.solve, one thread) on the same arrays in the same run."""
import statistics
import time

import numpy as np

import snmotion
from snmotion.verify import instances, pybackend


def median_ns(f, X, Y, runs=3):
    ts = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f(X, Y)
        ts.append((time.perf_counter() - t0) / len(X) * 1e9)
    return statistics.median(ts)


for n in (3, 4, 5, 6):
    insts = [instances.make(n, "generic", s, digits=25) for s in range(1000)]
    x = np.array([[[float(i.x[r, c]) for c in range(n + 1)] for r in range(n)] for i in insts])
    y = np.array([[[float(i.y[r, c]) for c in range(n + 1)] for r in range(n)] for i in insts])
    X, Y = np.tile(x, (100, 1, 1)), np.tile(y, (100, 1, 1))
    mod = pybackend.module(n)
    t_np = median_ns(mod.solve, X, Y)
    t_c = median_ns(lambda a, b: snmotion.solve(a, b, threads=1), X, Y)
    print(f"n={n}: numpy backend {t_np:.0f} ns per problem at batch {len(X)}, "
          f"C batch {t_c:.0f} ns ({t_np / t_c:.0f}x)")
