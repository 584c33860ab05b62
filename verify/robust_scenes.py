"""Seeded pinhole scenes with N pixel matches, outliers and pixel noise, for
the robust estimator (snmotion.homography.estimate) and its benchmark
(bench/bench_robust.py).

The motion and the plane are those of :func:`verify.scenes.make` (kinds
``front``: both cameras on the same side of the plane; ``opposite``: camera
2 beyond the plane, looking back at it), computed at 40 digits; the truth is
in our convention (|t| = 1, p = n / d scaled by |t|).  The matches:

* inliers: points of image 1 drawn uniformly over camera 1's field of view
  (|x|, |y| < z), kept where the ray meets the plane in front of camera 1
  within 20 plane distances and the point is in camera 2's view
  (|x|, |y| < 1.5 z); pixels p = K (x/z, y/z, 1), then Gaussian noise of
  standard deviation ``noise`` pixels on each coordinate of both images;
* outliers (``round(outlier_ratio * N)`` of them, at random positions in the
  list): a point of image 1 drawn as the inliers' are, matched to a pixel
  drawn uniformly over the bounding box of the inliers' image 2, redrawn
  while it falls within max(10, 10 noise) pixels of the true transfer (so an
  outlier is one by a margin).

K1 = K2 = [[f, 0, f], [0, f, f], [0, 0, 1]] with f = ``focal`` (1000 by
default: image 1 spans about 2f pixels).  The random stream is numpy's
default_rng of (seed, N, outliers, noise, kind), so the scene is the same on
every machine.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import scenes

KINDS = ("front", "opposite")


@dataclass
class MatchScene:
    kind: str
    seed: int
    points1: np.ndarray       # (N, 2) pixels
    points2: np.ndarray
    inlier: np.ndarray        # (N,) bool: the true inliers
    K1: np.ndarray
    K2: np.ndarray
    U: np.ndarray             # truth: X2 = U X1 + t, |t| = 1, plane p^T X1 = 1
    t: np.ndarray
    p: np.ndarray
    eps: int
    noise: float
    outlier_ratio: float

    @property
    def t_over_d(self) -> np.ndarray:
        """OpenCV's translation t / d of the truth (= t |p|)."""
        return self.t * np.linalg.norm(self.p)

    @property
    def normal(self) -> np.ndarray:
        return self.p / np.linalg.norm(self.p)


def _inlier_points(rng, U, t, p, count):
    """count rays x of view 1 ((u, v, 1), in view) on the plane in front of both cameras, and their y."""
    xs, ys = [], []
    got = 0
    while got < count:
        m = max(64, 4 * (count - got))
        x = np.vstack([rng.uniform(-1, 1, (2, m)), np.ones((1, m))])
        px = p @ x
        ok = px > 0
        a = np.where(ok, 1.0 / np.where(ok, px, 1.0), 0.0)
        ok &= a * np.linalg.norm(x, axis=0) < 20.0 / np.linalg.norm(p)
        Y = U @ (x * a) + t[:, None]
        ok &= (Y[2] > 1e-3 / np.linalg.norm(p)) & (np.abs(Y[0]) < 1.5 * Y[2]) & (np.abs(Y[1]) < 1.5 * Y[2])
        xs.append(x[:, ok])
        ys.append(Y[:, ok] / Y[2, ok])
        got += int(ok.sum())
    return np.hstack(xs)[:, :count], np.hstack(ys)[:, :count]


def make(kind: str, seed: int, n_matches: int = 100, outlier_ratio: float = 0.0, noise: float = 0.0,
         focal: float = 1000.0) -> MatchScene:
    """One scene with n_matches matches (see the module docstring)."""
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; known: {', '.join(KINDS)}")
    if n_matches < 4 or not 0 <= outlier_ratio < 1 or noise < 0:
        raise ValueError("need n_matches >= 4, 0 <= outlier_ratio < 1, noise >= 0")
    sc = scenes.make(kind, seed)
    rng = np.random.default_rng([seed, n_matches, int(round(outlier_ratio * 1000)), int(round(noise * 1000)),
                                 KINDS.index(kind)])
    K = np.array([[focal, 0, focal], [0, focal, focal], [0, 0, 1.0]])
    n_out = int(round(outlier_ratio * n_matches))
    n_in = n_matches - n_out
    x, y = _inlier_points(rng, sc.U, sc.t, sc.p, n_in)
    p1 = (K @ x)[:2].T
    p2 = (K @ y)[:2].T
    if noise:
        p1 = p1 + rng.normal(scale=noise, size=p1.shape)
        p2 = p2 + rng.normal(scale=noise, size=p2.shape)
    lo, hi = p2.min(axis=0), p2.max(axis=0)
    if n_out:
        xo, yo = _inlier_points(rng, sc.U, sc.t, sc.p, n_out)       # true transfers, to keep outliers away
        q1 = (K @ xo)[:2].T
        q2t = (K @ yo)[:2].T
        q2 = rng.uniform(lo, hi, size=(n_out, 2))
        margin = max(10.0, 10.0 * noise)
        for i in range(n_out):
            while np.linalg.norm(q2[i] - q2t[i]) < margin:
                q2[i] = rng.uniform(lo, hi)
        order = rng.permutation(n_matches)
        P1 = np.empty((n_matches, 2))
        P2 = np.empty((n_matches, 2))
        inl = np.zeros(n_matches, dtype=bool)
        P1[order[:n_in]], P2[order[:n_in]], inl[order[:n_in]] = p1, p2, True
        P1[order[n_in:]], P2[order[n_in:]] = q1, q2
        p1, p2 = P1, P2
    else:
        inl = np.ones(n_matches, dtype=bool)
    return MatchScene(kind, seed, np.ascontiguousarray(p1), np.ascontiguousarray(p2), inl, K, K.copy(),
                      sc.U, sc.t, sc.p, sc.eps, float(noise), float(outlier_ratio))


def rotation_error(sc: MatchScene, R) -> float:
    """The angle (radians) of R^T U*, from |R - U*|_F = 2 sqrt(2) sin(angle / 2) (accurate near 0,
    where an arccos of the trace loses half the digits)."""
    d = float(np.linalg.norm(np.asarray(R, float) - sc.U))
    return float(2 * np.arcsin(min(1.0, d / (2 * np.sqrt(2)))))


def translation_error(sc: MatchScene, t) -> float:
    """The angle (radians) between the direction of t and the true one (pi for t = 0)."""
    t = np.asarray(t, float)
    s = float(np.linalg.norm(t))
    if not s > 0:
        return float(np.pi)
    return float(2 * np.arcsin(min(1.0, float(np.linalg.norm(t / s - sc.t)) / 2)))
