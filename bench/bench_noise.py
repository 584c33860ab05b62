"""How the n = 3 solutions degrade with image noise, for our C
backend and the peers of bench_peers.py, on the same noisy data.

    python bench/bench_noise.py [--count 500] [--update-doc docs/many-points.md]

Scenes: verify.scenes "front" (generic pinhole scenes); m - 4 extra points
are convex combinations of the four plane points (so in view in both
images); Gaussian noise of standard deviation sigma is added to every image
coordinate (normalised coordinates: sigma = 1e-3 is about 1 px for a 1000 px
focal length).  Minimal (m = 4): ours solves the four noisy points directly
(the paper's problem); each peer estimates H from them with its own
estimator and decomposes it with its filter.  m = 20: ours fits L by the
normalised DLT, decomposes it with all 20 points in the depth checks and
refines each survivor by Levenberg-Marquardt on the image angles
(verify/fit.py); the peers estimate H from all 20 (OpenCV: findHomography
method 0; PoseLib and COLMAP: their RANSAC estimators with a threshold of
5 sigma, all points inliers) and decompose it.  Reported: the median and the
90th percentile over the scenes of the error of the candidate closest to the
truth (max-norm error of U, t, p as in bench_peers), and the mean number of
candidates returned.
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from docpage import stamp, update_section  # noqa: E402
from snmotion.verify import cfast, fit, scenes  # noqa: E402

import bench_peers as bp  # noqa: E402

LEVELS = [0.0, 1e-8, 1e-6, 1e-4, 1e-3, 1e-2]


def noisy(sc, m, sigma, rng):
    """x, y (3 x m, image points (u, v, 1)) with noise sigma on u and v."""
    a = 1.0 / (sc.p @ sc.x)
    X = sc.x * a
    P = X if m == 4 else np.hstack([X, X @ rng.dirichlet(np.ones(4), size=m - 4).T])
    Y = sc.U @ P + sc.t[:, None]
    x, y = P / P[2], Y / Y[2]
    if sigma:
        x[:2] += rng.normal(scale=sigma, size=(2, m))
        y[:2] += rng.normal(scale=sigma, size=(2, m))
    return x, y


class _Sc:
    """The view of a scene the peers' filters use: the (noisy) image points."""

    def __init__(self, x, y):
        self.x, self.y = x, y
        self.img1, self.img2 = scenes.image_points(x), scenes.image_points(y)


def run(count, m, sigma):
    rng = np.random.default_rng(int(1e6 * sigma) + m)
    solve = cfast.solver(3)
    errs = {k: [] for k in ("ours, C", "OpenCV", "PoseLib", "COLMAP")}
    cands = {k: [] for k in errs}
    for s in range(count):
        sc = scenes.make("front", s)
        x, y = noisy(sc, m, sigma, rng)
        if m == 4:
            k, U, t, p = solve(x, y)
            mine = [(U[j], t[j], p[j]) for j in range(max(k, 0))]
        else:
            try:
                out = fit.solve_many(x, y, "c")
                mine = [(U, t, p) for U, t, p, _ in out.refined]
            except fit.FitError:
                mine = []
        results = {"ours, C": mine}
        view = _Sc(x, y)
        for name, from_H, estimate in bp.PEERS:
            try:
                H = estimate(view.img1, view.img2, max(5 * sigma, 1e-9))
                H = None if H is None else np.asarray(H, float)
                results[name] = [] if H is None or not np.isfinite(H).all() else from_H(H, view)
            except Exception:
                results[name] = []
        for name, cs in results.items():
            cands[name].append(len(cs))
            errs[name].append(min((scenes.truth_error(sc, *c) for c in cs), default=math.inf))
    return errs, cands


def _q(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * len(v)))]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=500)
    ap.add_argument("--update-doc", metavar="PAGE")
    args = ap.parse_args(argv)
    lines = [f"Measured by `make bench-peers` on {stamp()}.", "",
             f"Error of the best candidate against image noise sigma (normalised coordinates), "
             f"{args.count} generic scenes per cell, median / 90th percentile (mean candidates returned):", ""]
    for m in (4, 20):
        head = f"| sigma (m = {m}) | ours, C | OpenCV | PoseLib | COLMAP |"
        lines += [head, "|---|---|---|---|---|"]
        for sigma in LEVELS:
            errs, cands = run(args.count, m, sigma)
            cells = [f"{statistics.median(errs[k]):.1e} / {_q(errs[k], 0.9):.1e} ({np.mean(cands[k]):.1f})"
                     for k in ("ours, C", "OpenCV", "PoseLib", "COLMAP")]
            lines.append(f"| {sigma:g} | " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
        lines.append("")
    text = "\n".join(lines)
    print(text)
    if args.update_doc:
        update_section(args.update_doc, "bench-noise", text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
