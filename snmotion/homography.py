"""Planar homographies with pinhole cameras: the n = 3 problem in the
conventions of OpenCV, PoseLib and COLMAP.

A homography H maps pixels of view 1 to view 2, x2 ~ H x1 (homogeneous, up
to scale and sign); K1, K2 are the 3 x 3 upper-triangular intrinsics; pixel
points are (N, 2) arrays.  A point X1 in camera 1's frame is X2 = R X1 + t
in camera 2's frame, and the plane is normal^T X1 = d with d > 0 (the
orientation OpenCV's decomposeHomographyMat returns), so that the Euclidean
homography is K2^-1 H K1 ~ R + (t/d) normal^T.

The paper's unknowns are the same motion with another normalisation: U = R,
|t| = 1 and the plane p^T X1 = 1 in the reconstruction of that scale, so
p = normal / d' with d' the plane's distance in units of |t|; OpenCV's
translation is ``t_over_d`` = t |p|.  `to_paper` and `from_paper`
convert.

Image points are rays in front of their camera: x = K^-1 (u, v, 1) has
positive depth, which is what fixes the sign of H and gives the depth tests
of (1) their meaning.  Every pose returned has every given point in front of
both cameras; unlike the peers this includes the second camera on the other
side of the plane (det(K2^-1 H K1) < 0).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import api as _api
from .api import InputError, Result, Solution, Status, _array, _finite, decompose as _decompose, solve as _solve
from .robust import DEFAULT_MAX_ITERATIONS, Estimate, _check_options, _run

__all__ = ["Pose", "decompose", "from_points", "estimate", "to_paper", "from_paper"]


@dataclass(frozen=True)
class Pose:
    """One motion of the camera and the plane.

    ``R`` (3 x 3 rotation, X2 = R X1 + t), ``t`` (unit translation; zero for
    a pure rotation), ``normal`` (unit, normal^T X1 = d > 0 in camera 1; None
    for a pure rotation, where the plane is undetermined), ``t_over_d``
    (OpenCV's translation, t / d), and the paper's ``U`` (= R), ``p``
    (normal / d in units of |t|; None for a pure rotation), ``solution``
    (the `snmotion.Solution`, with the depths)."""

    R: np.ndarray
    t: np.ndarray
    normal: np.ndarray | None
    t_over_d: np.ndarray
    U: np.ndarray
    p: np.ndarray | None
    solution: Solution


def to_paper(R: Any, t_over_d: Any, normal: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(U, t, p) of the paper from OpenCV's (R, t/d, n) (H ~ R + (t/d) n^T):
    U = R, t = (t/d) / |t/d|, p = n |t/d|.  InputError for a zero
    translation (a pure rotation has no plane to convert)."""
    R = _mat(R, "R", (3, 3))
    tn = _mat(t_over_d, "t_over_d", (3,))
    nn = _mat(normal, "normal", (3,))
    s = float(np.linalg.norm(tn))
    if not s > 0:
        raise InputError("t_over_d is zero: a pure rotation leaves the plane undetermined")
    return R, tn / s, nn / float(np.linalg.norm(nn)) * s


def from_paper(U: Any, t: Any, p: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """OpenCV's (R, t/d, n) from the paper's (U, t, p): R = U, n = p / |p|,
    t/d = t |p| (so that U + t p^T = R + (t/d) n^T)."""
    U = _mat(U, "U", (3, 3))
    t = _mat(t, "t", (3,))
    p = _mat(p, "p", (3,))
    return _from_paper(U, t, p)


def _from_paper(U, t, p):
    s = math.sqrt(p @ p)
    if not s > 0:
        raise InputError("p is zero: not a plane")
    return U, t * s, p / s


def _mat(a, name, shape):
    a = _array(a, name)
    if a.size != math.prod(shape):
        raise InputError(f"{name} must have shape {shape}, got {a.shape}")
    a = a.reshape(shape)
    _finite(a, name)
    return a


def _intrinsics(K, name) -> tuple[np.ndarray, np.ndarray]:
    """(K normalised to K[2, 2] = 1, its inverse), or InputError."""
    K = _mat(K, name, (3, 3))
    (k00, k01, k02), (k10, k11, k12), (k20, k21, k22) = K.tolist()      # Python floats: cheaper than numpy here
    if k10 != 0 or k20 != 0 or k21 != 0:
        raise InputError(f"{name} must be upper triangular (a camera's intrinsics), got {K.tolist()}")
    if k22 == 0 or not abs(k00 * k11) > 0:
        raise InputError(f"{name} is singular: {K.tolist()}")
    fx, s, cx, fy, cy = k00 / k22, k01 / k22, k02 / k22, k11 / k22, k12 / k22
    K = np.array([[fx, s, cx], [k10 / k22, fy, cy], [k20 / k22, k21 / k22, 1.0]])
    Kinv = np.array([[1 / fx, -s / (fx * fy), (s * cy - cx * fy) / (fx * fy)], [0.0, 1 / fy, -cy / fy],
                     [0.0, 0.0, 1.0]])
    return K, Kinv


def _pixels(pts, name) -> np.ndarray:
    a = _array(pts, name)
    if a.ndim == 3 and a.shape[1] == 1 and a.shape[2] == 2:      # OpenCV's (N, 1, 2)
        a = a[:, 0, :]
    if a.ndim != 2 or a.shape[1] != 2:
        raise InputError(f"{name} must be an (N, 2) array of pixel coordinates, got shape {a.shape}")
    if a.shape[0] < 1:
        raise InputError(f"{name} is empty: at least one point is needed")
    _finite(a, name)
    return a


def _rays(Kinv, pts) -> np.ndarray:
    """K^-1 (u, v, 1) for each pixel, as the columns of a 3 x N array (positive depth)."""
    return Kinv[:, :2] @ pts.T + Kinv[:, 2:]


def _pose(s: Solution) -> Pose:
    """The Pose of one solution; t = 0 (a pure rotation) has no plane."""
    if not np.any(s.t):
        return Pose(s.U, np.zeros(3), None, np.zeros(3), s.U, None, s)
    _, tn, nn = _from_paper(s.U, s.t, s.p)
    return Pose(s.U, s.t, nn, tn, s.U, s.p, s)


def _poses(r: Result) -> list[Pose]:
    return [_pose(s) for s in r.solutions]


def _matches(points1, points2, at_least: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """points1, points2 as (N, 2) pixel arrays of one length N >= at_least, or InputError."""
    p1 = _pixels(points1, "points1")
    p2 = _pixels(points2, "points2")
    if len(p1) != len(p2):
        raise InputError(f"points1 and points2 must have the same length, got {len(p1)} and {len(p2)}")
    if len(p1) < at_least:
        raise InputError(f"at least {at_least} matches are needed, got {len(p1)}")
    return p1, p2


def decompose(H: Any, K1: Any, K2: Any = None, points1: Any = None, points2: Any = None,
              *, backend: str = "c") -> list[Pose]:
    """Every pose (R, t, plane) with x2 ~ H x1 and the points in front of both cameras.

    H: 3 x 3, pixels of view 1 to view 2 (any scale and sign); K1, K2: the
    intrinsics (K2 = K1 if not given).  points1, points2: (N, 2) pixel
    arrays of the same length, the matches whose depths must all be
    positive; with points1 only, points2 are H's images of points1; with no
    points, the one point checked is the principal point of view 1 (the
    optical axis must meet the plane in front of both cameras).  Returns 0,
    1 or 2 poses (2 where the points cannot tell the two solutions of the
    paper's generic case apart).  A pure rotation (H ~ K2 R K1^-1) gives one
    pose with t = 0 and normal None.

    ```pycon
    >>> import numpy as np
    >>> from snmotion import homography
    >>> K = np.array([[500., 0, 320], [0, 500, 240], [0, 0, 1]])
    >>> R = np.array([[0.8, -0.6, 0], [0.6, 0.8, 0], [0, 0, 1]])
    >>> t, normal, d = np.array([0.1, 0.2, 0.5]), np.array([0., 0, 1]), 2.0    # the plane z = 2
    >>> H = K @ (R + np.outer(t / d, normal)) @ np.linalg.inv(K)
    >>> pts = np.array([[100., 100], [500, 120], [300, 400], [50, 300]])
    >>> poses = homography.decompose(H, K, points1=pts)
    >>> len(poses), sum(np.allclose(q.R, R) and np.allclose(q.t_over_d, t / d) for q in poses)
    (2, 1)

    ```
    """
    if backend == "c":
        poses = _decompose_c(H, K1, K2, points1, points2)
        if poses is not None:
            return poses
    H = _mat(H, "H", (3, 3))
    if not np.linalg.det(H) != 0:
        raise InputError(f"H is singular: {H.tolist()}")
    K1, K1inv = _intrinsics(K1, "K1")
    K2, K2inv = (K1, K1inv) if K2 is None else _intrinsics(K2, "K2")
    if points1 is None:
        if points2 is not None:
            raise InputError("points2 given without points1")
        points1 = K1[:2, 2][None]                      # the principal point
    if points2 is None:
        p1 = _pixels(points1, "points1")
        h = H @ np.vstack([p1.T, np.ones(len(p1))])
        if not (np.abs(h[2]) > 1e-12 * np.abs(h).max(axis=0)).all():
            raise InputError("H maps a point of points1 to infinity in view 2: pass points2")
        p2 = (h[:2] / h[2]).T
    else:
        p1, p2 = _matches(points1, points2, at_least=1)
    x, y = _rays(K1inv, p1), _rays(K2inv, p2)
    r = _decompose(K2inv @ H @ K1, x, y, backend=backend)
    if r.status == Status.SINGULAR_MAP:
        raise InputError(f"H is singular (to working precision): {H.tolist()}")
    return _poses(r)


def _mat3(a) -> bool:
    """a is a float64 numpy array of shape (3, 3)."""
    return type(a) is np.ndarray and a.dtype == np.float64 and a.shape == (3, 3)


def _pix(a) -> bool:
    """a is a float64 numpy array of shape (N, 2) or OpenCV's (N, 1, 2)."""
    return type(a) is np.ndarray and a.dtype == np.float64 and (
        (a.ndim == 2 and a.shape[1] == 2) or (a.ndim == 3 and a.shape[1] == 1 and a.shape[2] == 2))


#: the C return values for which the general path looks itself: the input (_native.homography's
#: HOMOGRAPHY_ASK), a singular H (which it raises for, naming H)
_ASK, _SINGULAR = -1000, int(Status.SINGULAR_MAP)


def _decompose_c(H, K1, K2, points1, points2):
    """decompose() in one C call (snmotion._native.homography, the same
    arithmetic) for float64 arrays of the usual shapes; None where the
    general path must look: other input, or what it reports or raises for
    (a K not upper triangular or singular, non-finite values, a point sent
    to infinity, a singular H)."""
    if not (_mat3(H) and _mat3(K1) and (K2 is None or _mat3(K2)) and (points1 is None or _pix(points1))
            and (points2 is None or _pix(points2))):
        return None
    count = 1 if points1 is None else len(points1)
    if count < 1 or (points2 is not None and len(points2) != count):
        return None
    buf = bytearray(_api._c_layout(3)[0])
    extra = np.empty(7 * 2)
    rv = _api._native().homography(*(a if a is None or a.flags.c_contiguous else np.ascontiguousarray(a)
                                      for a in (H, K1, K2, points1, points2)), count, buf, extra)
    if rv == _ASK or rv == _SINGULAR:
        return None
    off, width, _ = _api._c_sol_fields(3)
    d = np.frombuffer(buf, dtype=np.float64)          # this call's own buffer: views, no copy
    poses = []
    for j in range(max(rv, 0)):                       # rv > 0: the number of solutions
        s = _api._c_sol_at(3, d, off + j * width)
        e = extra[7 * j:7 * j + 7]
        poses.append(Pose(s.U, s.t, e[3:6], e[0:3], s.U, s.p, s) if e[6] else
                     Pose(s.U, np.zeros(3), None, np.zeros(3), s.U, None, s))
    return poses


def from_points(points1: Any, points2: Any, K1: Any, K2: Any = None, *, backend: str = "c") -> list[Pose]:
    """The poses from N >= 4 pixel matches of points on a plane.

    Exactly 4 matches: the paper's minimal solve (every solution, up to 2).
    More: the map is fitted to all matches (the normalised DLT of
    `snmotion.verify.fit`), decomposed with every point in the depth
    checks and refined (Levenberg-Marquardt on the image angles); the
    refined poses are returned.  No outlier rejection: every match is taken
    to be correct.
    """
    p1, p2 = _matches(points1, points2)
    K1inv = _intrinsics(K1, "K1")[1]
    K2inv = K1inv if K2 is None else _intrinsics(K2, "K2")[1]
    x, y = _rays(K1inv, p1), _rays(K2inv, p2)
    if len(p1) == 4:
        return _poses(_solve(x, y, backend=backend))
    from .verify.fit import FitError, solve_many
    try:
        many = solve_many(x, y, backend="python" if backend == "numpy" else backend)
    except FitError as e:
        raise InputError(str(e)) from None
    found = many.refined or [(np.array(s["U"], float), np.array(s["t"], float), np.array(s["p"], float),
                              float(many.residual)) for s in many.result["solutions"]]
    out = []
    for U, t, p, rms in found:
        a = 1.0 / (p @ x)
        b = ((U @ (x * a) + t[:, None]) * y).sum(axis=0) / (y * y).sum(axis=0)
        out.append(_pose(Solution(U, t, p, a, b, float(rms))))
    return out



def estimate(points1: Any, points2: Any, K1: Any, K2: Any = None, *, threshold: float, confidence: float = 0.9999,
             max_iterations: int = DEFAULT_MAX_ITERATIONS, min_iterations: int = 0, seed: int = 0,
             refine: bool = True) -> Estimate:
    """The pose from N >= 4 pixel matches of points on a plane, with outliers (RANSAC).

    points1, points2: (N, 2) pixel arrays (or OpenCV's (N, 1, 2)), match i
    is points1[i] <-> points2[i]; K1, K2: the intrinsics (K2 = K1 if not
    given).  ``threshold``: the largest Sampson error in pixels for an
    inlier (the first-order distance of the match, both images' pixels, to
    the matches H allows; 3 sigma for pixel noise sigma keeps about 99% of
    the inliers; see :mod:`snmotion.robust`).  ``confidence``, ``max_iterations`` (the
    hard cap), ``min_iterations``, ``seed``: as :func:`snmotion.estimate`
    (same seed, same answer).  The loop is RANSAC on the paper's minimal
    four-point solver in C; the map is then refined on the inliers
    (Levenberg-Marquardt on the Sampson error with robust weights, inliers
    recomputed while the score improves) and decomposed with every inlier in front of
    both cameras; the second camera may be on the other side of the plane.

    Returns an :class:`snmotion.robust.Estimate`: ``poses`` (:class:`Pose`,
    best first; two when the inliers cannot tell the two solutions apart,
    ``ambiguous``), ``inliers`` (boolean mask), ``score`` (MSAC, squared
    pixels), ``iterations``, ``H`` (pixels, H[2, 2] = 1 where it is not 0),
    or no poses and a ``reason``.  Raises :class:`snmotion.InputError` for
    input that is not a problem (shapes, lengths, fewer than 4 matches, NaN,
    intrinsics, threshold <= 0).

    >>> import numpy as np
    >>> from snmotion import homography
    >>> rng = np.random.default_rng(0)
    >>> K = np.array([[1000., 0, 640], [0, 1000, 480], [0, 0, 1]])
    >>> R = np.array([[0.8, -0.6, 0], [0.6, 0.8, 0], [0, 0, 1]]); t = np.array([0.1, 0.2, 0.5])
    >>> X = np.vstack([rng.uniform(-1, 1, (2, 100)), np.full((1, 100), 2.0)])   # the plane z = 2
    >>> Y = R @ X + t[:, None]
    >>> p1 = (K @ (X / X[2]))[:2].T; p2 = (K @ (Y / Y[2]))[:2].T
    >>> p2[:30] = rng.uniform(0, 1000, (30, 2))                                   # 30 outliers
    >>> est = homography.estimate(p1, p2, K, threshold=1.0, seed=0)
    >>> est.num_inliers, bool(est.inliers[:30].any())
    (70, False)
    >>> any(np.allclose(q.R, R) and np.allclose(q.t_over_d, t / 2) for q in est.poses)
    True
    """
    p1, p2 = _matches(points1, points2)
    K1, K1inv = _intrinsics(K1, "K1")
    K2, K2inv = (K1, K1inv) if K2 is None else _intrinsics(K2, "K2")
    thr, conf, max_it, min_it, seed = _check_options(threshold, confidence, max_iterations, min_iterations, seed,
                                                     angle=False)
    x, y = _rays(K1inv, p1), _rays(K2inv, p2)
    A = np.array([K1[0, 0], K1[0, 1], K1[1, 1], K2[0, 0], K2[0, 1], K2[1, 1]])

    def pixel_map(L):
        H = K2 @ L @ K1inv
        return H / H[2, 2] if H[2, 2] != 0 else H

    return _run(x, y, A, thr, thr * thr, conf, max_it, min_it, seed, refine, pose=Pose, pixel_map=pixel_map)
