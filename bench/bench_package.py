"""What a user of the installed package pays: one snmotion.solve call (n = 3,
c backend), one batch call per problem at B = 1e5, snmotion.homography.decompose,
and, in the same run, PoseLib's motion_from_homography Python call (if
poselib is installed: the `bench` extra).  Medians of 15 rounds (7 for the
batch, on 1000 generic problems repeated to B = 1e5).

    python bench/bench_package.py [--update-doc docs/performance.md]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import snmotion  # noqa: E402
from snmotion import homography  # noqa: E402
from snmotion.verify import instances, scenes  # noqa: E402
from snmotion.verify.linalg import to_floats  # noqa: E402
from docpage import stamp, update_section  # noqa: E402


def per_call(fn, reps, rounds=15):
    out = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(reps):
            fn()
        out.append((time.perf_counter() - t0) / reps)
    return statistics.median(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--update-doc", metavar="PAGE", help="write the table into the page's bench-package section")
    args = ap.parse_args(argv)
    inst = instances.make(3, "generic", 0)
    x, y = np.array(to_floats(inst.x)), np.array(to_floats(inst.y))
    rows = [("snmotion.solve(x, y), n = 3, c", per_call(lambda: snmotion.solve(x, y), 20000))]
    rows.append(("  the same and reading its solutions", per_call(lambda: snmotion.solve(x, y).solutions, 5000)))
    B = 100_000                          # 1000 generic problems, each 100 times
    pairs = [instances.make(3, "generic", s, digits=20) for s in range(1000)]
    X = np.array([to_floats(p.x) for p in pairs] * (B // 1000))
    Y = np.array([to_floats(p.y) for p in pairs] * (B // 1000))
    rows.append((f"snmotion.solve(X, Y), B = {B}, per problem, one thread",
                 per_call(lambda: snmotion.solve(X, Y, threads=1), 1, 7) / B))
    rows.append((f"snmotion.solve(X, Y), B = {B}, per problem, default threads",
                 per_call(lambda: snmotion.solve(X, Y), 1, 7) / B))
    sc = scenes.make("front", 0)
    rows.append(("homography.decompose(H, K, points1=4 points)",
                 per_call(lambda: homography.decompose(sc.H, np.eye(3), None, sc.x[:2].T.copy()), 2000)))
    try:
        import poselib
        H = sc.H.copy()
        rows.append(("poselib.motion_from_homography(H)", per_call(lambda: poselib.motion_from_homography(H), 20000)))
    except ImportError:
        rows.append(("poselib.motion_from_homography(H)", float("nan")))
    lines = [f"Measured by `make bench` on {stamp()} (medians):", "", "| call | ns |", "|---|---|"]
    lines += [f"| {name.strip()} | {t * 1e9:.0f} |" for name, t in rows]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.update_doc:
        update_section(args.update_doc, "bench-package", text)


if __name__ == "__main__":
    main()
