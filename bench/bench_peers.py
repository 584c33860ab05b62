"""Peer benchmark: our n = 3 solvers against the homography
decompositions people use today, on the same instances.

    make bench-peers            (installs the optional extra `bench`)
    python bench/bench_peers.py [--count 2000] [--update-doc docs/peers.md]

Instance sets (verify/scenes.py, seeded; each --count instances): generic
pinhole scenes (both cameras on one side of the plane), the two sides of the
plane (epsilon = -1), small translations |t|/d = 1e-3, 1e-5, 1e-7, near
cases I and II (translation at 1e-10..1e-2 rad from the plane normal,
towards / away from the plane), and verify.instances' generic set (directions
anywhere in R^3).

Methods: ours takes the four point pairs (the C backend through verify.cfast,
the numpy backend as one batch).  Peers take a homography: the exact one,
H = U + t p^T rounded to float64, and separately the one their own estimator
computes from the four image points; identity intrinsics; each peer's own
filter where it has one:

* OpenCV: cv2.decomposeHomographyMat, then
  cv2.filterHomographyDecompByVisibleRefpoints with the image points
  (its float32 input; the estimator is cv2.findHomography(method=0));
* PoseLib: poselib.motion_from_homography (no filter: all its candidates are
  counted; the estimator is poselib.estimate_homography);
* COLMAP: pycolmap.pose_from_homography_matrix with the rays (it selects one
  pose by cheirality; the estimator is pycolmap.estimate_homography_matrix).

Conventions mapped to ours (|t| = 1, p = n / d scaled by |t|): OpenCV and
PoseLib return (R, t/d, n) with H = R + (t/d) n^T, COLMAP with
H = R - (t/d) n^T; a candidate is the truth when max(|U - U*|, |t - t*|,
|p - p*| / |p*|) <= 1e-6 (max norms).  Time per call: the median over 5
passes of the mean time of one call (decomposition plus filter, or our
solve from the points) over the generic set, in this one run.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import multiprocessing as mp_
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from docpage import machine, stamp, update_section  # noqa: E402
from snmotion.verify import cfast, pybackend, scenes  # noqa: E402

TOL = 1e-6
K = np.eye(3)
CACHE = ROOT / "build" / "bench-peers"
SETS = [
    ("generic", "front", {}),
    ("two sides (eps = -1)", "opposite", {}),
    ("t/d = 1e-3", "small_translation", {"t_rel": "1e-3"}),
    ("t/d = 1e-5", "small_translation", {"t_rel": "1e-5"}),
    ("t/d = 1e-7", "small_translation", {"t_rel": "1e-7"}),
    ("near case I", "near_I", {}),
    ("near case II", "near_II", {}),
    ("points anywhere", "anywhere", {}),
]


# ---------------------------------------------------------------- instances

def _make(args):
    kind, params, seed = args
    return scenes.make(kind, seed, **params)


def instance_set(kind, params, count, pool):
    src = (ROOT / "verify" / "scenes.py").read_bytes() + (ROOT / "verify" / "instances.py").read_bytes()
    key = hashlib.sha256(src + json.dumps([kind, params, count]).encode()).hexdigest()[:16]
    path = CACHE / f"{kind}-{params.get('t_rel', '')}-{count}-{key}.npz"
    if path.exists():
        z = np.load(path)
        return [scenes.Scene(kind, s, z["x"][s], z["y"][s], z["H"][s], z["U"][s], z["t"][s], z["p"][s],
                             int(z["eps"][s])) for s in range(count)]
    out = pool.map(_make, [(kind, params, s) for s in range(count)], chunksize=50)
    CACHE.mkdir(parents=True, exist_ok=True)
    np.savez(path, **{k: np.array([getattr(sc, k) for sc in out]) for k in ("x", "y", "H", "U", "t", "p", "eps")})
    return out


# ---------------------------------------------------------------- methods
# each returns a list of candidates (U, t, p) in our convention

def _float32_points(a):
    return np.ascontiguousarray(a, dtype=np.float32).reshape(-1, 1, 2)


def opencv_from_H(H, sc, with_filter=True):
    import cv2
    _, Rs, Ts, Ns = cv2.decomposeHomographyMat(H, K)
    idx = range(len(Rs))
    if with_filter:
        keep = cv2.filterHomographyDecompByVisibleRefpoints(Rs, Ns, _float32_points(sc.img1),
                                                            _float32_points(sc.img2))
        idx = [] if keep is None else [int(i) for i in np.asarray(keep).ravel()]
    return [scenes.from_peer(Rs[i], Ts[i], Ns[i]) for i in idx]


def poselib_from_H(H, sc):
    import poselib
    poses, normals = poselib.motion_from_homography(H)
    return [scenes.from_peer(P.R, P.t, nn) for P, nn in zip(poses, normals)]


def colmap_from_H(H, sc):
    import pycolmap
    r = pycolmap.pose_from_homography_matrix(H, K, K, sc.x.T.copy(), sc.y.T.copy())
    if r is None:
        return []
    T = r["cam2_from_cam1"]
    return [scenes.from_peer(T.rotation.matrix(), T.translation, -np.asarray(r["normal"]))]


# each peer's estimator from m >= 4 image point pairs (m x 2); thr: the
# RANSAC inlier threshold (None: PoseLib 1e-3, COLMAP its default)

def opencv_H(p1, p2, thr=None):
    import cv2
    H, _ = cv2.findHomography(p1, p2, 0)         # least squares on all points, no threshold
    return H


def poselib_H(p1, p2, thr=None):
    import poselib
    H, _ = poselib.estimate_homography(p1, p2, {"max_reproj_error": 1e-3 if thr is None else thr}, {})
    return H


def colmap_H(p1, p2, thr=None):
    import pycolmap
    if thr is None:
        r = pycolmap.estimate_homography_matrix(p1, p2)
    else:
        r = pycolmap.estimate_homography_matrix(p1, p2, pycolmap.RANSACOptions(max_error=thr))
    return None if r is None else r["H"]


PEERS = [("OpenCV", opencv_from_H, opencv_H), ("PoseLib", poselib_from_H, poselib_H),
         ("COLMAP", colmap_from_H, colmap_H)]


def ours_c(sc, solve):
    k, U, t, p = solve(sc.x, sc.y)
    return [(U[j], t[j], p[j]) for j in range(max(k, 0))]


# ---------------------------------------------------------------- scoring

class Score:
    def __init__(self):
        self.found = 0
        self.total = 0
        self.cands = []
        self.errs = []         # error of the best candidate where the truth is found
        self.failures = 0      # calls that raised or returned nothing usable

    def add(self, sc, cands):
        self.total += 1
        self.cands.append(len(cands))
        es = [scenes.truth_error(sc, *c) for c in cands]
        best = min(es, default=math.inf)
        if best <= TOL:
            self.found += 1
            self.errs.append(best)

    def row(self):
        med = statistics.median(self.errs) if self.errs else math.nan
        mx = max(self.errs) if self.errs else math.nan
        cnt = np.bincount(self.cands, minlength=5)
        solutions = "/".join(str(int(v)) for v in cnt[:5]) + (f" (+{int(cnt[5:].sum())})" if cnt[5:].sum() else "")
        return dict(found=self.found, total=self.total, frac=self.found / max(self.total, 1), med=med, max=mx,
                    counts=solutions, failures=self.failures)


def run_method(name, fn, sets_data):
    out = {}
    for label, data in sets_data:
        s = Score()
        for sc in data:
            try:
                cands = fn(sc)
            except Exception:          # a peer that raises on this input
                s.failures += 1
                cands = []
            s.add(sc, cands)
        out[label] = s.row()
    return out


def time_per_call(fn, data, passes=5):
    ts = []
    for _ in range(passes):
        t0 = time.perf_counter()
        for sc in data:
            fn(sc)
        ts.append((time.perf_counter() - t0) / len(data) * 1e9)
    return statistics.median(ts)


# ---------------------------------------------------------------- report

def versions():
    import cv2
    import poselib
    import pycolmap
    import cffi
    return {"opencv-python-headless": cv2.__version__, "poselib": poselib.__version__,
            "pycolmap": pycolmap.__version__, "numpy": np.__version__, "cffi": cffi.__version__,
            "python": platform.python_version()}


def markdown(results, timing, count, meta):
    lines = [f"Measured by `make bench-peers` on {stamp()} ({count} instances per set; "
             + ", ".join(f"{k} {v}" for k, v in meta["versions"].items()) + ").",
             "",
             "Ground truth found (max error <= 1e-6), out of each set:",
             ""]
    labels = [s[0] for s in SETS]
    methods = list(results)
    lines.append("| method | " + " | ".join(labels) + " |")
    lines.append("|---|" + "---|" * len(labels))
    for m in methods:
        cells = []
        for lab in labels:
            r = results[m][lab]
            cells.append(f"{100 * r['frac']:.1f}%")
        lines.append(f"| {m} | " + " | ".join(cells) + " |")
    lines += ["", "Solutions returned per call (instances with 0/1/2/3/4 candidates), generic set and "
              "points anywhere; median / max error where the truth is found, generic set:", "",
              "| method | returned (generic) | returned (anywhere) | median error | max error |",
              "|---|---|---|---|---|"]
    for m in methods:
        g, a = results[m]["generic"], results[m]["points anywhere"]
        lines.append(f"| {m} | {g['counts']} | {a['counts']} | {g['med']:.1e} | {g['max']:.1e} |")
    lines += ["", "Time per call from Python (generic set, median of 5 passes, one run):", "",
              "| method | ns per call | ratio to the fastest peer |", "|---|---|---|"]
    fastest = min(v for k, v in timing.items() if k.startswith("peer:"))
    for k, v in timing.items():
        lines.append(f"| {k.split(':', 1)[1]} | {v:.0f} | {v / fastest:.2f} |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=2000)
    ap.add_argument("--update-doc", metavar="PAGE")
    ap.add_argument("--json", metavar="FILE", default=str(CACHE / "results.json"))
    args = ap.parse_args(argv)
    try:
        meta = {"versions": versions(), "machine": machine()}
    except ImportError as e:
        raise SystemExit(f"the peers are not installed ({e}); run  make bench-peers  "
                         "(pip install -e '.[bench]')")
    t0 = time.time()
    with mp_.get_context("fork").Pool(os.cpu_count() or 1) as pool:
        sets_data = [(label, instance_set(kind, params, args.count, pool)) for label, kind, params in SETS]
    print(f"instances: {len(SETS)} sets x {args.count} ({time.time() - t0:.0f} s)", file=sys.stderr)

    solve = cfast.solver(3)
    results = {}
    results["ours, C (points)"] = run_method("c", lambda sc: ours_c(sc, solve), sets_data)
    # numpy backend, one batch per set
    res_py = {}
    for label, data in sets_data:
        r = pybackend.solve_batch(np.array([sc.x for sc in data]), np.array([sc.y for sc in data]))
        s = Score()
        for k, sc in enumerate(data):
            ns = int(r["nsol"][k]) if int(r["status"][k]) > 0 else 0
            s.add(sc, [(r["U"][k, j], r["t"][k, j], r["p"][k, j]) for j in range(ns)])
        res_py[label] = s.row()
    results["ours, numpy (points)"] = res_py
    for name, from_H, est in PEERS:
        results[f"{name}, exact H"] = run_method(name, lambda sc, f=from_H: f(sc.H, sc), sets_data)
        if name == "OpenCV":
            results["OpenCV, exact H, no filter"] = run_method(
                name, lambda sc: opencv_from_H(sc.H, sc, with_filter=False), sets_data)

        def via_estimator(sc, f=from_H, e=est):
            H = e(sc.img1, sc.img2)
            if H is None or not np.all(np.isfinite(H)):
                return []
            return f(np.asarray(H, dtype=float), sc)
        results[f"{name}, own estimator's H"] = run_method(name, via_estimator, sets_data)
    print(f"accuracy pass done ({time.time() - t0:.0f} s)", file=sys.stderr)

    # time per call: only the library calls (inputs prepared beforehand in the
    # form each library takes; no conversion to our convention)
    import cv2
    import poselib
    import pycolmap
    generic = sets_data[0][1]
    prepared = [(sc.x, sc.y, sc.H, _float32_points(sc.img1), _float32_points(sc.img2),
                 sc.x.T.copy(), sc.y.T.copy()) for sc in generic]
    full = cfast.solver(3, full=True)
    from snmotion.verify import fastcall
    solve_into, width = fastcall.solver(3)
    outbuf = np.empty((2, width))

    def t_opencv(a):
        _, Rs, Ts, Ns = cv2.decomposeHomographyMat(a[2], K)
        return cv2.filterHomographyDecompByVisibleRefpoints(Rs, Ns, a[3], a[4])

    timing = {
        "ours:ours, C via cffi (points -> U, t, p arrays)": time_per_call(lambda a: solve(a[0], a[1]), prepared),
        "ours:ours, C via cffi (points -> result struct)": time_per_call(lambda a: full(a[0], a[1]), prepared),
        "ours:ours, C via verify.fastcall (points -> caller's buffer)": time_per_call(
            lambda a: solve_into(a[0], a[1], outbuf), prepared),
        "peer:OpenCV (exact H -> decompose + filter)": time_per_call(t_opencv, prepared),
        "peer:PoseLib (exact H -> motion_from_homography)": time_per_call(
            lambda a: poselib.motion_from_homography(a[2]), prepared),
        "peer:COLMAP (exact H + rays -> pose_from_homography_matrix)": time_per_call(
            lambda a: pycolmap.pose_from_homography_matrix(a[2], K, K, a[5], a[6]), prepared),
    }
    # ours, batch figures: numpy batch of the whole set, repeated to 1e5, and the C loop
    xs = np.array([sc.x for sc in generic])
    ys = np.array([sc.y for sc in generic])
    reps = max(1, 100000 // len(generic))
    xb, yb = np.tile(xs, (reps, 1, 1)), np.tile(ys, (reps, 1, 1))
    tb = []
    for _ in range(3):
        t1 = time.perf_counter()
        pybackend.solve_batch(xb, yb)
        tb.append((time.perf_counter() - t1) / len(xb) * 1e9)
    timing["batch:ours, numpy batch of %d (per problem)" % len(xb)] = statistics.median(tb)
    try:
        import bench_c
        timing["batch:ours, C loop -O2 (per solve, no Python)"] = bench_c.c_loop_ns(3, xs, ys, ["-O2"])
    except Exception as e:  # pragma: no cover - no compiler
        print(f"C loop skipped: {e}", file=sys.stderr)

    # the per-method table
    labels = [s[0] for s in SETS]
    w = max(len(m) for m in results)
    print(f"\n{'method':<{w}}  " + "  ".join(f"{lab[:14]:>14}" for lab in labels))
    for m, rs in results.items():
        print(f"{m:<{w}}  " + "  ".join(f"{100 * rs[lab]['frac']:>13.1f}%" for lab in labels))
    print("\nsolutions returned (0/1/2/3/4), median/max error where found, calls that raised:")
    for m, rs in results.items():
        for lab in labels:
            r = rs[lab]
            print(f"  {m:<{w}}  {lab:<22} {r['counts']:<22} {r['med']:.1e} / {r['max']:.1e}  raised {r['failures']}")
    print("\ntime per call (ns):")
    fastest = min(v for k, v in timing.items() if k.startswith("peer:"))
    for k, v in timing.items():
        print(f"  {k.split(':', 1)[1]:<55} {v:>10.0f}   x{v / fastest:.2f} of the fastest peer")
    md = markdown(results, timing, args.count, meta)
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps({"meta": meta, "results": results, "timing": timing}, indent=1))
    if args.update_doc:
        update_section(args.update_doc, "bench-peers", md)
        print(f"\nwrote the table into {args.update_doc}", file=sys.stderr)
    print(f"total {time.time() - t0:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
