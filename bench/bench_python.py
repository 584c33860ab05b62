"""Benchmark of the generated numpy backend: time per problem at batch 1e5
(1000 distinct generic instances tiled 100 times), median of 3 runs."""
import statistics
import time

import numpy as np

from snmotion.verify import instances, pybackend

for n in (3, 4, 5, 6):
    insts = [instances.make(n, "generic", s, digits=25) for s in range(1000)]
    x = np.array([[[float(i.x[r, c]) for c in range(n + 1)] for r in range(n)] for i in insts])
    y = np.array([[[float(i.y[r, c]) for c in range(n + 1)] for r in range(n)] for i in insts])
    X, Y = np.tile(x, (100, 1, 1)), np.tile(y, (100, 1, 1))
    mod = pybackend.module(n)
    ts = []
    for _ in range(3):
        t0 = time.perf_counter()
        mod.solve(X, Y)
        ts.append((time.perf_counter() - t0) / len(X) * 1e9)
    print(f"numpy backend n={n}: {statistics.median(ts):.0f} ns per problem at batch {len(X)}")
