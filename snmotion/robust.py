"""Robust estimation from matches with outliers: RANSAC on the paper's
minimal (n+1)-point solver.

    import snmotion
    est = snmotion.estimate(x, y, threshold=1e-3, seed=0)      # x, y: (n, N) directions, n = 3..6
    est.poses, est.inliers, est.score, est.iterations          # best pose first, a boolean mask, ...
    snmotion.homography.estimate(points1, points2, K1, K2, threshold=2.0)   # (N, 2) pixels, threshold in px

The loop runs in C (``snmotion._estimate``, snmotion/_estimate.c): seeded
samples of n+1 distinct matches, solved SNM_BATCH at a time by the generated
batch solver, whose sign test (5) and depth checks (40) reject a bad sample
before it is scored; MSAC scoring of every pose of the sample (the two poses
share the map H = U + t p^T, a match is an inlier of a pose when its image
error is below the threshold and it is in front of both cameras for that
pose); adaptive stopping from the inlier ratio and the confidence; a hard cap
of ``max_iterations`` samples.  The same data and seed give the same answer
on every run.

After the loop, in the same C call (``snmotion._estimate.estimate``): the
chance test below; local optimisation on the inliers: the map is refined by
Levenberg-Marquardt on the image error with robust weights (1 for a match
within the threshold, Huber's threshold / error up to twice the threshold, 0
beyond: a true inlier that the minimal model put just outside is pulled back
in rather than lost), the inliers are recomputed under the refined map and
the refinement is repeated while the MSAC score improves; for n = 3 the map
is then decomposed (the generated ``snm_decompose_n3``, what
:func:`snmotion.decompose` calls) with every inlier in the depth checks and
the inliers' depths computed, so that Python only wraps the result.  For
n >= 4 the C returns the refined map and Python projects it on the
consistent maps ((19), :func:`snmotion.verify.fit.make_consistent`),
decomposes it with every inlier in the depth checks and refines each pose on
the motion and the plane themselves (:func:`snmotion.verify.fit.refine`).

The image error (the ``threshold`` is in its unit):

* ``homography.estimate`` (n = 3, pixels): the Sampson error, the
  first-order distance in pixels of the match (a point of R^4, both images'
  pixels) to the matches the homography allows, with the noise of both
  images.  Under Gaussian noise of sigma pixels per coordinate its square
  is about sigma^2 chi^2(2) whatever H magnifies, so 3 sigma keeps about
  99% of the inliers.  (OpenCV's findHomography and PoseLib threshold the
  transfer error in image 2, which also carries image 1's noise magnified
  by H: for the same number the Sampson threshold is the more permissive
  one, by sqrt(2) for H near the identity.);
* ``snmotion.estimate`` (any n, directions): the angle in radians between
  y_i and L x_i (below pi/2; a match with y_i^T L x_i <= 0 is behind the
  second view and never an inlier).

The two-fold ambiguity: the two solutions of a generic minimal problem have
the same map, so no image error can tell them apart; only the depths can (a
point in front of one pose's plane and behind the other's).  After the
refinement every inlier takes part in the depth checks: a pose that puts an
inlier behind a camera is dropped.  Where both poses keep every inlier in
front (the inliers lie where both planes are in front of the camera, e.g. a
small patch seen from afar), the data cannot decide: both are returned,
``ambiguous`` is True, and their order (the decomposition's) carries no
preference.

No model: ``bool(result)`` is False and ``reason`` says why, when no sample
gave a pose (every sample degenerate or rejected), when fewer than n+1
distinct matches exist, or when the best model's support is what chance
gives: the probability that random matches give some model of the run its
support beyond its own n+1 sample points, j matches within the j-th
smallest of their errors, is above 1% (a Poisson tail for each j, the least
over j, times the number of models scored).  The chance rate within the
threshold is measured on the model itself with every match's first point
paired with other matches' second points (up to three cyclic shifts, at
least 300 pairs where N allows), and for pixels it is at least twice
the share of image 2 (the bounding box of the matches there) that a disc of
the threshold's radius covers, since a few hundred pairs cannot resolve a
rate of 1e-6.  So one extra match within a small fraction of the threshold
is evidence enough (exact data), while noisy data need a few.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .api import FLOAT_NS, InputError, Solution, _array, _finite, decompose
from .codes import Status

__all__ = ["Estimate", "estimate", "DEFAULT_MAX_ITERATIONS"]

#: The default hard cap on the number of minimal samples.
DEFAULT_MAX_ITERATIONS = 10000
#: the codes of snmotion._estimate.estimate
_MODEL, _MAP, _NOT_FOUND, _CHANCE, _NO_POSE = 0, 1, -1, -2, -3
#: where the output buffer of estimate holds the poses (U, t, p, residual, t != 0, normal, t / d each, n = 3:
#: _POSE doubles) and the inliers' depths, per n
_OUT_POSES = 36
_POSE = 23
_OUT_DEPTHS = {n: _OUT_POSES + 2 * (n * n + 4 * n + 2) for n in FLOAT_NS}
#: the names of the counts ransac returns, status 0 (solved), -1, -2, ... in turn
_STATUS_NAMES = [Status(-k).reason or "solved" for k in range(len(Status))]


@dataclass(frozen=True)
class Estimate:
    """The result of a robust estimate.

    ``poses``: best first (:class:`snmotion.Solution` for
    :func:`snmotion.estimate`, :class:`snmotion.homography.Pose` for
    :func:`snmotion.homography.estimate`; alpha and beta hold the depths of
    the inliers, in order); two where the data cannot decide between the two
    solutions (``ambiguous``).  ``inliers``: boolean mask over the N matches
    (of the first pose).  ``num_inliers``, ``inlier_ratio``.  ``score``: the
    MSAC score of the first pose, the sum over all matches of
    min(e_i, threshold^2) with e_i the squared error (squared pixels, or
    squared sines of the angles), lower is better.  ``iterations``: minimal
    samples drawn.  ``refinements``: rounds of refinement accepted.
    ``rejected``: how many samples each status of the minimal solver
    refused ("solved" counts the ones scored).  ``L``: the refined map
    (|det L| = 1; for homographies the Euclidean one, K2^-1 H K1); ``H``:
    the pixel homography (homography.estimate only).  ``bool(est)`` is True
    when a model was found; otherwise ``reason`` says why and ``poses`` is
    empty."""

    poses: tuple
    inliers: np.ndarray
    score: float
    iterations: int
    num_inliers: int
    inlier_ratio: float
    ambiguous: bool
    reason: str
    refinements: int = 0
    rejected: dict = field(default_factory=dict)
    L: np.ndarray | None = None
    H: np.ndarray | None = None

    def __bool__(self) -> bool:
        return len(self.poses) > 0


_EXT = None


def _ext():
    global _EXT
    try:
        from . import _estimate
    except ImportError as e:             # a source checkout that was never built
        raise InputError("the compiled estimator (snmotion._estimate) is not built: install the package "
                         f"(pip install -e . in a clone) ({e})") from None
    _EXT = _estimate
    return _estimate


def _check_options(threshold, confidence, max_iterations, min_iterations, seed, angle):
    try:
        thr = float(threshold)
    except (TypeError, ValueError):
        raise InputError(f"threshold must be a positive number, got {threshold!r}") from None
    if not (math.isfinite(thr) and thr > 0):
        raise InputError(f"threshold must be positive and finite, got {threshold!r}")
    if angle and not thr < math.pi / 2:
        raise InputError(f"threshold is an angle in radians and must be below pi/2, got {threshold!r}")
    try:
        conf = float(confidence)
    except (TypeError, ValueError):
        raise InputError(f"confidence must be a number in (0, 1), got {confidence!r}") from None
    if not 0 < conf < 1:
        raise InputError(f"confidence must be in (0, 1), got {confidence!r}")
    for name, v, lo in (("max_iterations", max_iterations, 1), ("min_iterations", min_iterations, 0)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v < 2 ** 31:
            raise InputError(f"{name} must be an integer in [{lo}, 2**31), got {v!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2 ** 64:
        raise InputError(f"seed must be an integer in [0, 2**64), got {seed!r}")
    return thr, conf, int(max_iterations), int(min_iterations), int(seed)


def _directions(x, y):
    x, y = _array(x, "x"), _array(y, "y")
    if x.ndim != 2:
        raise InputError(f"x must have shape (n, N), one column per match, got {x.shape}")
    n = x.shape[0]
    if n not in FLOAT_NS:
        raise InputError(f"n = {n}: the estimator is built for n = 3..6 (x has shape {x.shape})")
    if y.ndim != 2 or y.shape[0] != n:
        raise InputError(f"y must have shape ({n}, N) like x, got {y.shape}")
    if y.shape[1] != x.shape[1]:
        raise InputError(f"x and y must hold the same number of matches, got {x.shape[1]} and {y.shape[1]}")
    if x.shape[1] < n + 1:
        raise InputError(f"at least n + 1 = {n + 1} matches are needed, got {x.shape[1]}")
    _finite(x, "x")
    _finite(y, "y")
    for name, a in (("x", x), ("y", y)):
        z = np.nonzero(~(np.einsum("ij,ij->j", a, a) > 0))[0]
        if len(z):
            raise InputError(f"{name}[:, {z[0]}] is the zero vector: not a direction")
    return np.ascontiguousarray(x), np.ascontiguousarray(y)


def _msac(e, thr2, front=None):
    ok = (e >= 0) & (e < thr2)
    if front is not None:
        ok &= front
    return float(np.where(ok, e, thr2).sum()), ok


def _no_model(N, iterations, reason, rejected=None) -> Estimate:
    return Estimate((), np.zeros(N, dtype=bool), math.inf, iterations, 0, 0.0, False, reason, 0,
                    rejected or {}, None, None)


def _no_model_reason(n, x, y, code, iterations, k, rejected, scored, pv, lam) -> str:
    if code == _NOT_FOUND:
        distinct = len(np.unique(np.vstack([x / np.linalg.norm(x, axis=0), y / np.linalg.norm(y, axis=0)]).T,
                                 axis=0))
        if distinct < n + 1:
            return f"fewer than n + 1 = {n + 1} distinct matches ({distinct} of {x.shape[1]})"
        return (f"no sample of {n + 1} matches gave a pose with any support in {iterations} iterations "
                f"(solver statuses: {rejected})")
    if code == _CHANCE:
        return (f"the best model has {k} inliers, {k - n - 1} beyond its sample: no more than chance gives "
                f"(expected {lam:.2g} random inliers; probability {pv:.2g} over {scored} models scored)")
    return "the refined map has no pose with the inliers in front of both cameras"


def _run(x, y, A, thr, thr2, conf, max_iterations, min_iterations, seed, refine=True, pose=None, pixel_map=None):
    """The estimate for checked rays (x, y: float64 (n, N)): an Estimate whose poses are Solutions, or where
    pose is given pose(R, t, normal, t_over_d, U, p, solution) for each (homography.Pose), and whose H is
    pixel_map(L) where that is given."""
    x, y = np.ascontiguousarray(x), np.ascontiguousarray(y)
    n, N = x.shape
    ext = _EXT or _ext()
    mask = np.zeros(N, dtype=bool)
    out = np.empty(_OUT_DEPTHS[n] + 4 * N)
    code, iterations, k, rej, sample, scored, pv, lam, rounds, npose, score, num = ext.estimate(
        n, x, y, A, thr2, conf, max_iterations, min_iterations, seed, bool(refine), mask, out)
    rejected = {name: v for name, v in zip(_STATUS_NAMES, rej) if v}
    if code < 0:
        return Estimate((), np.zeros(N, dtype=bool), math.inf, iterations, 0, 0.0, False,
                        _no_model_reason(n, x, y, code, iterations, k, rejected, scored, pv, lam), 0, rejected)
    if code == _MAP:                     # n >= 4: the projection, the decomposition and the refinement here
        return _finish(n, out[:n * n].reshape(n, n).copy(), x, y, A, thr2, mask, sample, refine, iterations,
                       rounds, rejected, pose, pixel_map)
    sols = []
    for j in range(npose):
        o = _OUT_POSES + _POSE * j
        d = _OUT_DEPTHS[3] + 2 * j * N
        U = out[o:o + 9].reshape(3, 3)
        s = Solution(U, out[o + 9:o + 12], out[o + 12:o + 15], out[d:d + num], out[d + N:d + N + num],
                     float(out[o + 15]))
        if pose is not None:        # homography.Pose(R, t, normal, t_over_d, U, p, solution); no plane for t = 0
            s = (pose(U, s.t, out[o + 17:o + 20], out[o + 20:o + 23], U, s.p, s) if out[o + 16] else
                 pose(U, s.t, None, out[o + 20:o + 23], U, None, s))
        sols.append(s)
    L = out[:9].reshape(3, 3)
    return Estimate(tuple(sols), mask, score, iterations, num, num / N, npose > 1, "", rounds, rejected, L,
                    None if pixel_map is None else pixel_map(L))


def _pose_fields(s):
    """(R, t, normal, t_over_d, U, p) of homography.Pose for a Solution; t = 0 (a pure rotation) has no plane."""
    if not np.any(s.t):
        return s.U, s.t, None, np.zeros(len(s.t)), s.U, None
    d = math.sqrt(s.p @ s.p)
    return s.U, s.t, s.p / d, s.t * d, s.U, s.p


def _finish(n, L, x, y, A, thr2, inl, sample, refine, iterations, rounds, rejected, pose, pixel_map):
    """n >= 4: the refined map projected on the consistent maps, decomposed with every inlier in the depth
    checks, each pose refined on the motion and the plane (verify.fit), scored."""
    ext = _EXT or _ext()
    N = x.shape[1]
    poses, inl, ambiguous = _poses(n, L, x, y, inl, sample, refine)
    if not poses:
        return _no_model(N, iterations, "the refined map has no pose with the inliers in front of both cameras",
                         rejected)
    U, t, p = poses[0][:3]
    H = U + np.outer(t, p)
    e = np.empty(N)
    ext.residuals(n, x, y, A, np.ascontiguousarray(H), e)
    front = (p @ x > 0) if np.any(t) else None
    score, _ = _msac(e, thr2, front)
    sols = []
    for U, t, p, res in poses:
        xi, yi = x[:, inl], y[:, inl]
        a = 1.0 / (p @ xi) if np.any(t) else np.ones(xi.shape[1])
        b = np.einsum("ij,ij->j", U @ (xi * a) + t[:, None], yi) / np.einsum("ij,ij->j", yi, yi)
        s = Solution(U, t, p, a, b, float(res))
        sols.append(s if pose is None else pose(*_pose_fields(s), s))
    Lout = H / abs(np.linalg.det(H)) ** (1.0 / n)
    num = int(inl.sum())
    return Estimate(tuple(sols), inl, score, iterations, num, num / N, ambiguous, "", rounds, rejected, Lout,
                    None if pixel_map is None else pixel_map(Lout))


def _poses(n, L, x, y, inl, sample, refine):
    """[(U, t, p, residual)] for the map L with every inlier in the depth checks,
    the (possibly reduced) inlier mask and whether the data leave two poses."""
    from .verify import fit
    Lc = fit.make_consistent(L)[0] if n >= 4 else L
    r = decompose(Lc, x[:, inl], y[:, inl])
    if not r.solutions:
        # an inlier behind every pose's plane: keep the pose of the sample's candidates with the most inliers
        rs = decompose(Lc, x[:, list(sample)], y[:, list(sample)])
        best = None
        for s in rs.solutions:
            m = inl & (s.p @ x > 0) if np.any(s.t) else inl
            if best is None or m.sum() > best.sum():
                best = m
        if best is None:
            return [], inl, False
        inl = best
        r = decompose(Lc, x[:, inl], y[:, inl])
    out = []
    for s in r.solutions:
        U, t, p, res = s.U, s.t, s.p, s.residual
        if refine and n >= 4 and np.any(t):
            U2, t2, p2, rms = fit.refine(x[:, inl], y[:, inl], U, t, p)
            if np.isfinite(U2).all() and (p2 @ x[:, inl] > 0).all():
                U, t, p = U2, t2, p2
        out.append((U, t, p, res))
    return out, inl, len(out) > 1


def estimate(x: Any, y: Any, *, threshold: float, confidence: float = 0.9999,
             max_iterations: int = DEFAULT_MAX_ITERATIONS, min_iterations: int = 0, seed: int = 0,
             refine: bool = True) -> Estimate:
    """The motion and plane from N >= n+1 matched directions with outliers (RANSAC).

    x, y: arrays of shape (n, N), n = 3..6, column i the directions of match
    i in the two views.  ``threshold``: the largest angle (radians, below
    pi/2) between y_i and L x_i for an inlier.  ``confidence``: the
    probability of drawing one all-inlier sample that adaptive stopping aims
    for; ``max_iterations``: the hard cap on samples; ``min_iterations``: the
    least; ``seed``: the random stream (same seed, same answer).
    ``refine=False`` returns the best minimal model as the loop found it.
    Returns an :class:`Estimate` whose poses are :class:`snmotion.Solution`
    (U, t with |t| = 1, p, the inliers' depths alpha and beta).  Raises
    :class:`snmotion.InputError` for input that is not a problem (shapes,
    fewer than n+1 matches, NaN, a zero direction, a bad option).

    >>> import numpy as np, snmotion
    >>> rng = np.random.default_rng(1)
    >>> X = np.vstack([rng.uniform(-1, 1, (2, 60)), np.ones((1, 60))])   # 60 points on the plane z = 1
    >>> R = np.array([[0.8, -0.6, 0], [0.6, 0.8, 0], [0, 0, 1]]); t = np.array([0.1, 0.2, 0.5])
    >>> Y = R @ X + t[:, None]
    >>> Y[:, :15] = rng.uniform(-1, 1, (3, 15)) + [[0], [0], [3]]           # 15 outliers
    >>> est = snmotion.estimate(X, Y, threshold=1e-6, seed=0)
    >>> est.num_inliers, bool(est.inliers[:15].any())
    (45, False)
    >>> any(np.allclose(s.U, R) and np.allclose(s.t, t / np.linalg.norm(t)) for s in est.poses)
    True
    """
    thr, conf, max_it, min_it, seed = _check_options(threshold, confidence, max_iterations, min_iterations, seed,
                                                     angle=True)
    x, y = _directions(x, y)
    return _run(x, y, None, thr, math.sin(thr) ** 2, conf, max_it, min_it, seed, refine)
