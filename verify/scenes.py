"""Seeded pinhole-camera scenes for n = 3, the configurations in which people
decompose homographies today (the peer benchmark, bench/bench_peers.py).

Camera 1 sits at the origin looking along +z with a 90 degree field of view;
camera 2 has centre C2 (in camera 1's frame) and rotation R, so a point X of
frame 1 is Y = R (X - C2) in frame 2: in the paper's notation U = R and
t = -R C2 (and u = U^T t = -C2).  Four points lie on a plane n^T X = d
(d > 0, |n| = 1, so p = n / d) inside both images (|X_x|, |X_y| < z).  The
inputs are the image points x_i = X_i / X_i,z and y_i = Y_i / Y_i,z rounded to
float64, exactly as a homography estimator sees them; the exact homography is
H = U + t p^T (middle singular value 1), rounded to float64.

Kinds (every point at positive depth in both views):

* ``front``: a generic motion, both cameras on the same side of the plane
  (epsilon = +1);
* ``opposite``: camera 2 beyond the plane, looking back at it (epsilon = -1;
  the plane is seen from its other side, e.g. a window or a transparent
  marker board);
* ``small_translation``: |t| = t_rel * d (t_rel = 1e-3, 1e-5, 1e-7), a
  rotation of up to 0.3 rad;
* ``near_I`` / ``near_II``: camera 2 moves towards / away from the plane at an
  angle theta from its normal, theta log-uniform in [1e-10, 1e-2] (cases I
  and II of the paper are theta = 0);
* ``anywhere``: ``verify.instances`` generic instances (directions anywhere
  in R^3, not only in front of a camera), rounded to float64; their image
  points divide by a z that may be negative.

The truth is normalised as our solvers answer: |t| = 1, p scaled by |t|.  All
arithmetic is at 40 digits from ``random.Random("snmotion:scene:<kind>:<seed>")``.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

import mpmath
import numpy as np
from mpmath import mp

from . import instances
from . import linalg as la

KINDS = ("front", "opposite", "small_translation", "near_I", "near_II", "anywhere")


@dataclass
class Scene:
    kind: str
    seed: int
    x: np.ndarray            # 3 x 4 directions (image points (u, v, 1) except for 'anywhere')
    y: np.ndarray
    H: np.ndarray            # exact U + t p^T, rounded
    U: np.ndarray            # truth, |t| = 1
    t: np.ndarray
    p: np.ndarray
    eps: int
    params: dict = field(default_factory=dict)

    @property
    def img1(self) -> np.ndarray:
        """4 x 2 image points of view 1 (x_i divided by its z)."""
        return image_points(self.x)

    @property
    def img2(self) -> np.ndarray:
        return image_points(self.y)


def image_points(a) -> np.ndarray:
    """m x 2 C-contiguous image points of the directions a (3 x m): each
    divided by its z, as a pinhole camera (and a homography estimator) sees it."""
    return np.ascontiguousarray((a[:2] / a[2]).T)


def _f(m) -> np.ndarray:
    return np.array(la.to_floats(m))


def _v(m) -> np.ndarray:
    return _f(m).ravel()


class _R:
    def __init__(self, kind, seed):
        self.r = random.Random(f"snmotion:scene:{kind}:{seed}")

    def u(self, a, b):
        return mp.mpf(self.r.uniform(a, b))

    def g(self):
        return mp.mpf(self.r.gauss(0.0, 1.0))

    def unit(self):
        v = la.vec([self.g() for _ in range(3)])
        return v / la.norm(v)


def _axis_angle(axis, angle):
    """Rodrigues: the rotation by angle about the unit axis."""
    K = mp.matrix([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return la.eye(3) + K * mp.sin(angle) + K * K * (1 - mp.cos(angle))


def _look_at(rng, C2, target, jitter="0.1"):
    """A rotation whose camera at C2 looks at target (rows: the camera's axes in
    frame 1), with a random roll and a small random tilt."""
    f = target - C2
    f = f / la.norm(f)
    f = f + la.vec([rng.g() * mp.mpf(jitter) for _ in range(3)])
    f = f / la.norm(f)
    a = rng.unit()
    r = a - f * la.dot(a, f)
    r = r / la.norm(r)
    d = la.vec([f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0]])
    return mp.matrix([[r[0], r[1], r[2]], [d[0], d[1], d[2]], [f[0], f[1], f[2]]])


def _in_view(P, fov="1"):
    """In front of the camera and inside its field of view (|x|, |y| < fov z)."""
    return P[2] > 0 and abs(P[0]) < mp.mpf(fov) * P[2] and abs(P[1]) < mp.mpf(fov) * P[2]


def _plane_points(rng):
    """A plane n^T X = d seen by camera 1 and four points on it in view, in
    general position (every 3 x 3 Hadamard ratio above 0.05)."""
    while True:
        depth = rng.u(2.0, 10.0)
        C = la.vec([rng.u(-0.3, 0.3), rng.u(-0.3, 0.3), 1]) * depth
        nrm = -C / la.norm(C) + la.vec([rng.g() * mp.mpf("0.5") for _ in range(3)])
        nrm = nrm / la.norm(nrm)
        if la.dot(nrm, C) < 0:
            nrm = -nrm
        d = la.dot(nrm, C)
        if d < mp.mpf("0.3") * la.norm(C):         # not seen edge-on
            continue
        e1 = la.vec([1, 0, 0]) - nrm * nrm[0]
        e1 = e1 / la.norm(e1)
        e2 = la.vec([nrm[1] * e1[2] - nrm[2] * e1[1], nrm[2] * e1[0] - nrm[0] * e1[2],
                     nrm[0] * e1[1] - nrm[1] * e1[0]])
        for _ in range(100):
            pts = [C + (e1 * rng.g() + e2 * rng.g()) * (mp.mpf("0.25") * depth) for _ in range(4)]
            if all(_in_view(P) for P in pts) and instances._min_hadamard(pts) > mp.mpf("0.05"):
                return nrm, d, C, pts


def _pose(rng, kind, nrm, d, C, params):
    if kind == "front":
        while True:
            C2 = rng.unit() * (rng.u(0.1, 1.0) * d)
            if la.dot(nrm, C2) < mp.mpf("0.8") * d:
                return C2, _look_at(rng, C2, C)
    if kind == "opposite":
        g = rng.unit()
        g = g - nrm * la.dot(g, nrm)
        C2 = C + nrm * (rng.u(0.3, 1.5) * d) + g * (rng.u(0.0, 0.5) * d)
        return C2, _look_at(rng, C2, C)
    if kind == "small_translation":
        C2 = rng.unit() * (mp.mpf(params["t_rel"]) * d)
        return C2, _axis_angle(rng.unit(), rng.u(0.0, 0.3))
    if kind in ("near_I", "near_II"):
        theta = mp.mpf(10) ** rng.u(-10, -2)
        params["theta"] = theta
        g = rng.unit()
        g = g - nrm * la.dot(g, nrm)
        g = g / la.norm(g)
        s = rng.u(0.2, 0.8) * d
        along = nrm if kind == "near_I" else -nrm
        C2 = (along * mp.cos(theta) + g * mp.sin(theta)) * s
        return C2, _look_at(rng, C2, C, jitter="0.05")
    raise ValueError(kind)


def make(kind: str, seed: int, **params) -> Scene:
    """One scene; small_translation takes t_rel (default 1e-3)."""
    if kind not in KINDS:
        raise ValueError(f"unknown scene kind {kind!r}; known: {', '.join(KINDS)}")
    with mp.workdps(40):
        if kind == "anywhere":
            inst = instances.make(3, "generic", seed, digits=30)
            tr = inst.truth
            x, y = _f(inst.x), _f(inst.y)
            H = tr.U + tr.t * tr.p.T
            return Scene(kind, seed, x, y, _f(H), _f(tr.U), _v(tr.t), _v(tr.p), inst.eps, {})
        if kind == "small_translation":
            params.setdefault("t_rel", "1e-3")
        rng = _R(f"{kind}:{params.get('t_rel', '')}", seed)
        while True:
            nrm, d, C, pts = _plane_points(rng)
            C2, R = _pose(rng, kind, nrm, d, C, params)
            Ys = [R * (P - C2) for P in pts]
            if not all(_in_view(Y, "1.5") for Y in Ys):
                continue
            if min(la.norm(Y) for Y in Ys) < mp.mpf("0.05") * d:
                continue
            break
        t = -(R * C2)
        tau = la.norm(t)
        p = nrm / d
        eps = 1 if 1 - la.dot(p, C2) > 0 else -1
        x = la.cols([P / P[2] for P in pts])
        y = la.cols([Y / Y[2] for Y in Ys])
        H = R + t * p.T
        out = {k: (float(v) if isinstance(v, mpmath.mpf) else v) for k, v in params.items()}
        return Scene(kind, seed, _f(x), _f(y), _f(H), _f(R), _v(t / tau), _v(p * tau), eps, out)


def scene_set(kind: str, count: int, **params) -> list[Scene]:
    return [make(kind, s, **params) for s in range(count)]


def truth_error(sc: Scene, U, t, p) -> float:
    """max(|U - U*|, |t - t*|, |p - p*| / |p*|) (max norms) for one candidate
    in our convention (|t| = 1)."""
    U, t, p = np.asarray(U, float), np.asarray(t, float), np.asarray(p, float)
    if not (np.isfinite(U).all() and np.isfinite(t).all() and np.isfinite(p).all()):
        return math.inf                 # (Python's max would drop a NaN silently)
    e = max(float(np.max(np.abs(U - sc.U))), float(np.max(np.abs(t - sc.t))),
            float(np.max(np.abs(p - sc.p)) / np.linalg.norm(sc.p)))
    return e if math.isfinite(e) else math.inf


def from_peer(R, tn, normal):
    """A peer's (R, t, n) with H = R + t n^T (t scaled by the plane distance,
    n a unit normal) in our convention: (U, t/|t|, n |t|)."""
    R = np.asarray(R, float).reshape(3, 3)
    tn = np.asarray(tn, float).reshape(3)
    normal = np.asarray(normal, float).reshape(3)
    s = float(np.linalg.norm(tn))
    if not s > 0:
        return R, tn * np.nan, normal * np.nan
    return R, tn / s, normal * s
