"""Benchmark: wall time of the full derivation report (`snmotion report`).

Runs it R times in fresh processes (so SymPy and the instance caches start
cold, as in CI) and prints every time and the median.  The issue's limit is
60 s on a 2-core machine.
"""
import statistics
import subprocess
import sys
import time

R = int(sys.argv[1]) if len(sys.argv) > 1 else 3
times = []
for _ in range(R):
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "snmotion", "report"], capture_output=True, text=True)
    times.append(time.perf_counter() - t0)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
        sys.exit("derive report failed")
print("derive report, fresh process: " + ", ".join(f"{t:.1f} s" for t in times)
      + f"; median {statistics.median(times):.1f} s (limit 60 s)")
