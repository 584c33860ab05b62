"""Robust estimation benchmark: snmotion.homography.estimate against OpenCV,
PoseLib and COLMAP on the same seeded scenes with outliers and pixel noise.

    python bench/bench_robust.py [--count 50] [--matches 8 20 100 1000] [--outliers 0 0.25 0.5 0.75]
                                 [--noise 0 0.1 1 3] [--kinds front opposite] [--markdown PATH]

Scenes: verify/robust_scenes.py (seeded pinhole scenes, focal length 1000 px,
N matches, a fraction of outliers, Gaussian pixel noise on both images);
``front``: both cameras on one side of the plane, ``opposite``: camera 2
beyond the plane.  Every method gets the same pixels, the same intrinsics and
the same inlier threshold, max(1, 3 noise) pixels, confidence 0.9999 and at
most 10000 iterations:

* ours: snmotion.homography.estimate (seed = the scene's seed);
* OpenCV RANSAC and USAC_MAGSAC: cv2.findHomography, then
  cv2.decomposeHomographyMat and cv2.filterHomographyDecompByVisibleRefpoints
  with the inliers' normalised points;
* PoseLib: poselib.estimate_homography (its LO-RANSAC with its refinement;
  its defaults otherwise, including min_iterations = 1000), then
  poselib.motion_from_homography on K^-1 H K (four candidates, no filter);
  "PoseLib, min 0" is the same with min_iterations = 0, as ours runs;
* COLMAP: pycolmap.estimate_homography_matrix (LO-RANSAC, its defaults
  otherwise, including min_num_trials = 1000), then
  pycolmap.pose_from_homography_matrix with the inliers' rays (one pose).

Per cell: success (some returned pose with rotation and translation-direction
errors both below the tolerance max(1e-6, 0.05 noise) radians; for ours also
"first": the first pose alone), median and 90th percentile over the scenes of
the rotation and translation-direction errors in degrees of the best returned
pose (a failed call counts as 180 degrees), the mean number of poses and the
median time per estimate (the call and the decomposition, wall clock, one
process, one run).
"""
from __future__ import annotations

import argparse
import math
import platform
import statistics
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

sys.path.insert(0, str(ROOT / "bench"))
from docpage import machine  # noqa: E402
from snmotion import homography  # noqa: E402
from snmotion.verify import robust_scenes as rs  # noqa: E402

MAX_IT = 10000
CONF = 0.9999


def _inv(K):
    return np.linalg.inv(K)


def _norm_pts(K, pts):
    q = (_inv(K) @ np.vstack([pts.T, np.ones(len(pts))]))
    return q[:2] / q[2]


def ours(sc, thr):
    est = homography.estimate(sc.points1, sc.points2, sc.K1, sc.K2, threshold=thr, confidence=CONF,
                              max_iterations=MAX_IT, seed=sc.seed)
    return [(q.R, q.t) for q in est.poses]


def _opencv(sc, thr, method):
    import cv2
    H, mask = cv2.findHomography(sc.points1, sc.points2, method, thr, maxIters=MAX_IT, confidence=CONF)
    if H is None:
        return []
    _, Rs, Ts, Ns = cv2.decomposeHomographyMat(H, sc.K1)
    m = mask.ravel().astype(bool)
    a = _norm_pts(sc.K1, sc.points1[m]).T.astype(np.float32).reshape(-1, 1, 2)
    b = _norm_pts(sc.K2, sc.points2[m]).T.astype(np.float32).reshape(-1, 1, 2)
    keep = cv2.filterHomographyDecompByVisibleRefpoints(Rs, Ns, a, b)
    idx = [] if keep is None else [int(i) for i in np.asarray(keep).ravel()]
    return [(Rs[i], Ts[i].ravel()) for i in idx]


def opencv_ransac(sc, thr):
    import cv2
    return _opencv(sc, thr, cv2.RANSAC)


def opencv_magsac(sc, thr):
    import cv2
    return _opencv(sc, thr, cv2.USAC_MAGSAC)


def _poselib(sc, thr, min_it):
    import poselib
    opt = {"max_reproj_error": thr, "success_prob": CONF, "max_iterations": MAX_IT}
    if min_it is not None:
        opt["min_iterations"] = min_it
    H, info = poselib.estimate_homography(sc.points1, sc.points2, opt, {})
    if H is None or not np.isfinite(H).all() or not np.any(H):
        return []
    Hn = _inv(sc.K2) @ H @ sc.K1
    poses, normals = poselib.motion_from_homography(Hn)
    return [(P.R, P.t) for P in poses]


def poselib_default(sc, thr):
    return _poselib(sc, thr, None)


def poselib_min0(sc, thr):
    return _poselib(sc, thr, 0)


def colmap(sc, thr):
    import pycolmap
    opt = pycolmap.RANSACOptions(max_error=thr, confidence=CONF, max_num_trials=MAX_IT)
    r = pycolmap.estimate_homography_matrix(sc.points1, sc.points2, opt)
    if r is None:
        return []
    H = r["H"]
    m = np.asarray(r["inlier_mask"]).ravel().astype(bool)
    r1 = (_inv(sc.K1) @ np.vstack([sc.points1[m].T, np.ones(m.sum())])).T.copy()
    r2 = (_inv(sc.K2) @ np.vstack([sc.points2[m].T, np.ones(m.sum())])).T.copy()
    p = pycolmap.pose_from_homography_matrix(H, sc.K1, sc.K2, r1, r2)
    if p is None:
        return []
    T = p["cam2_from_cam1"]
    return [(T.rotation.matrix(), np.asarray(T.translation))]


METHODS = [("ours", ours), ("OpenCV RANSAC", opencv_ransac), ("OpenCV USAC_MAGSAC", opencv_magsac),
           ("PoseLib", poselib_default), ("PoseLib, min 0", poselib_min0), ("COLMAP", colmap)]


def run_cell(kind, N, out, noise, count):
    thr = max(1.0, 3 * noise)
    tol = max(1e-6, 0.05 * noise)
    scs = [rs.make(kind, s, N, out, noise) for s in range(count)]
    res = {}
    for name, fn in METHODS:
        er, et, ok, ok_first, npos, ts = [], [], 0, 0, [], []
        for sc in scs:
            t0 = time.perf_counter()
            try:
                cands = fn(sc, thr)
            except Exception:
                cands = []
            ts.append(time.perf_counter() - t0)
            npos.append(len(cands))
            errs = [(rs.rotation_error(sc, R), rs.translation_error(sc, t)) for R, t in cands]
            if errs:
                b = min(errs, key=max)
                er.append(b[0])
                et.append(b[1])
                ok += max(b) <= tol
                ok_first += max(errs[0]) <= tol
            else:
                er.append(math.pi)
                et.append(math.pi)
        q = lambda v, p: float(np.quantile(np.degrees(v), p))  # noqa: E731
        res[name] = dict(success=ok / count, first=ok_first / count, r_med=q(er, .5), r_90=q(er, .9),
                         t_med=q(et, .5), t_90=q(et, .9), poses=float(np.mean(npos)),
                         time=statistics.median(ts))
    return res


def versions():
    import cv2
    import poselib
    import pycolmap
    return {"opencv-python-headless": cv2.__version__, "poselib": poselib.__version__,
            "pycolmap": pycolmap.__version__, "numpy": np.__version__, "python": platform.python_version()}


def fmt_t(s):
    return f"{s * 1e6:.0f} us" if s < 1e-3 else f"{s * 1e3:.2f} ms"


def _parse(lines):
    """{(kind, N, outliers, noise): {method: (success %, med, p90, time s)}} from the table's rows
    (med, p90: the larger of the rotation and translation errors, degrees)."""
    cells = {}
    for line in lines:
        if not line.startswith("| front") and not line.startswith("| opposite"):
            continue
        c = [v.strip() for v in line.strip().strip("|").split("|")]
        if len(c) != 10:            # a row of the comparison table
            continue
        rm, r9 = (float(v) for v in c[6].split("/"))
        tm, t9 = (float(v) for v in c[7].split("/"))
        t = c[9].split()
        tv = float(t[0]) * (1e-6 if t[1] == "us" else 1e-3)
        first = c[5].split("(")[1].rstrip("%)") if "(" in c[5] else None
        cells.setdefault(tuple(c[:4]), {})[c[4]] = (float(c[5].split("%")[0]), max(rm, tm), max(r9, t9), tv, first)
    return cells


def compare(lines):
    """Markdown: per cell, ours against the best peer (success, errors) and against PoseLib (time)."""
    out = ["| scene | N | outliers | noise px | success ours (first pose) / best peer | error deg med ours / best peer "
           "| error deg 90% ours / best peer | time ours / PoseLib | goals missed |",
           "|---|---|---|---|---|---|---|---|---|"]
    for key, r in _parse(lines).items():
        o = r["ours"]
        peers = {k: v for k, v in r.items() if k != "ours"}
        bs = max(v[0] for v in peers.values())
        bm = min(v[1] for v in peers.values())
        b9 = min(v[2] for v in peers.values())
        miss = [w for w, bad in (("success", o[0] < bs), ("median", o[1] > bm * 1.0000001 + 1e-12),
                                 ("90%", o[2] > b9 * 1.0000001 + 1e-12), ("time", o[3] > peers["PoseLib"][3])) if bad]
        out.append(f"| {' | '.join(key)} | {o[0]:.0f}% ({o[4]}%) / {bs:.0f}% | {o[1]:.2g} / {bm:.2g} | "
                   f"{o[2]:.2g} / {b9:.2g} | {fmt_t(o[3])} / {fmt_t(peers['PoseLib'][3])} | {', '.join(miss) or '-'} |")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--compare", metavar="TABLE", help="print the per-cell comparison of a table this script wrote")
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--matches", type=int, nargs="+", default=[8, 20, 100, 1000])
    ap.add_argument("--outliers", type=float, nargs="+", default=[0.0, 0.25, 0.5, 0.75])
    ap.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.1, 1.0, 3.0])
    ap.add_argument("--kinds", nargs="+", default=list(rs.KINDS))
    ap.add_argument("--markdown", metavar="PATH", help="write the tables there")
    args = ap.parse_args(argv)
    if args.compare:
        print("\n".join(compare(Path(args.compare).read_text().splitlines())))
        return 0
    head = (f"Measured by `bench/bench_robust.py --count {args.count}` on {datetime.now(timezone.utc):%Y-%m-%d %H:%M} "
            f"UTC ({machine()}; " + ", ".join(f"{k} {v}" for k, v in versions().items()) + ").")
    lines = [head, "", "| scene | N | outliers | noise px | method | success (first) | rot. error deg med / 90% | "
             "transl. error deg med / 90% | poses | time |", "|---|---|---|---|---|---|---|---|---|---|"]
    print("\n".join(lines), flush=True)
    summary = []
    for kind in args.kinds:
        for N in args.matches:
            for out in args.outliers:
                for noise in args.noise:
                    res = run_cell(kind, N, out, noise, args.count)
                    summary.append(((kind, N, out, noise), res))
                    for name, r in res.items():
                        first = f" ({r['first'] * 100:.0f}%)" if name == "ours" else ""
                        lines.append(f"| {kind} | {N} | {out:.0%} | {noise:g} | {name} | {r['success'] * 100:.0f}%"
                                     f"{first} | {r['r_med']:.2g} / {r['r_90']:.2g} | {r['t_med']:.2g} / "
                                     f"{r['t_90']:.2g} | {r['poses']:.2f} | {fmt_t(r['time'])} |")
                        print(lines[-1], flush=True)
    # the goals, cell by cell
    peers = [m for m, _ in METHODS if m != "ours"]
    goal = {"success": 0, "median": 0, "p90": 0, "time_vs_poselib": 0, "cells": len(summary)}
    for _, res in summary:
        o = res["ours"]
        best_s = max(res[p]["success"] for p in peers)
        goal["success"] += o["success"] >= best_s
        best_m = min(max(res[p]["r_med"], res[p]["t_med"]) for p in peers)
        best_9 = min(max(res[p]["r_90"], res[p]["t_90"]) for p in peers)
        goal["median"] += max(o["r_med"], o["t_med"]) <= best_m * 1.0000001 + 1e-12
        goal["p90"] += max(o["r_90"], o["t_90"]) <= best_9 * 1.0000001 + 1e-12
        goal["time_vs_poselib"] += o["time"] <= res["PoseLib"]["time"]
    tail = ["", f"Cells where ours meets each goal (of {goal['cells']}): success at least the best peer's "
            f"{goal['success']}; median error (the larger of rotation and translation) no worse than the best "
            f"peer's {goal['median']}; 90th percentile no worse {goal['p90']}; time no more than PoseLib's "
            f"(defaults) {goal['time_vs_poselib']}."]
    print("\n".join(tail))
    comp = compare(lines)
    print("\n".join(comp))
    if args.markdown:
        Path(args.markdown).write_text("\n".join(lines + tail + ["", "Per cell:", ""] + comp) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
