"""Seeded generators of instances of problem (1), with ground truth.

Every instance is built from an explicit scene, never from a solver:

* a rotation U uniform on SO(n) (Gaussian matrix, Gram-Schmidt with the sign
  of R's diagonal fixed, one column negated when det = -1);
* a hyperplane p^T X = 1 at distance d from the eye, unit normal uniform on
  the sphere;
* n+1 points P_i on it in general position (Gaussian coordinates on the
  plane; any n of them linearly independent by a margin), anywhere in R^n;
* a translation t = U u; the eye sees the two sides of the plane before and
  after the motion exactly when p^T u < -1 (then epsilon = -1), and both
  happen among the generic instances;
* directions x_i = s_i P_i, y_i = r_i (U P_i + t) with random s_i, r_i > 0, so
  the depths alpha_i = 1/s_i and beta_i = 1/r_i are positive by construction.

The special cases of the paper are made by choosing u: u = 0 (pure
rotation), u parallel to the normal (cases I, II; which one is decided by
|1 + p^T u| < 1 or > 1), u = -2 p/|p|^2 (case III: the eye moved to its mirror
image in the plane).  Inputs without a solution are made by a construction
that proves there is none (see each kind's docstring).

All arithmetic is at ``digits + 10`` significant digits; the random stream is
``random.Random("snmotion:<kind>:<n>:<seed>")`` (string seeds are hashed with
SHA-512, independent of PYTHONHASHSEED), so an instance is the same on every
machine.  The ground truth is normalised as the solver's answer is: |t| = 1
(t = 0 for pure rotation), p and the depths scaled to match.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

import mpmath
from mpmath import mp

from . import linalg as la

__all__ = ["Instance", "Truth", "KINDS", "make", "builtin_set", "SOLVABLE_KINDS", "UNSOLVABLE_KINDS"]


@dataclass
class Truth:
    U: mpmath.matrix
    t: mpmath.matrix
    p: mpmath.matrix
    alpha: list
    beta: list
    u: mpmath.matrix | None = None       # U^T t, the parameter of case III


@dataclass
class Instance:
    n: int
    kind: str
    seed: int
    x: mpmath.matrix
    y: mpmath.matrix
    expected_case: str
    expected_reason: str | None = None
    expected_candidate_case: str | None = None
    truth: Truth | None = None
    eps: int | None = None
    params: dict = field(default_factory=dict)
    digits: int = 80


# --------------------------------------------------------------------------
# Random building blocks
# --------------------------------------------------------------------------

class _Rng:
    def __init__(self, kind: str, n: int, seed: int):
        self.r = random.Random(f"snmotion:{kind}:{n}:{seed}")

    def gauss(self):
        return mp.mpf(self.r.gauss(0.0, 1.0))

    def uniform(self, a, b):
        return mp.mpf(self.r.uniform(a, b))

    def coin(self) -> bool:
        return self.r.random() < 0.5

    def gvec(self, n):
        return la.vec([self.gauss() for _ in range(n)])

    def unit(self, n):
        v = self.gvec(n)
        return v / la.norm(v)


def _gram_schmidt(vs):
    out = []
    for v in vs:
        w = v
        for q in out:
            w = w - q * la.dot(q, w)
        nw = la.norm(w)
        if nw > mp.mpf(10) ** (-mp.dps // 2):
            out.append(w / nw)
    return out


def _rotation(rng: _Rng, n: int) -> mpmath.matrix:
    """Haar-uniform on SO(n): Gram-Schmidt of a Gaussian matrix (which is the
    Q of a QR factorisation with R's diagonal positive, hence Haar on O(n)),
    then the first column negated when det = -1."""
    qs = _gram_schmidt([rng.gvec(n) for _ in range(n)])
    Q = la.cols(qs)
    if la.det(Q) < 0:
        Q[:, 0] = -Q[:, 0]
    return Q


def _complement(nhat) -> list:
    """An orthonormal basis of nhat^perp."""
    n = nhat.rows
    basis = [nhat] + [la.vec([1 if k == j else 0 for k in range(n)]) for j in range(n)]
    return _gram_schmidt(basis)[1:n]


def _min_hadamard(vs) -> mpmath.mpf:
    m = la.cols(vs)
    return min(la.hadamard_ratio(la.drop_col(m, i)) for i in range(m.cols))


GP_MARGIN = mp.mpf("0.02")   # generated points: every n x n Hadamard ratio above this


def _plane_and_points(rng: _Rng, n: int, spread=1):
    """A plane p^T X = 1 (unit normal nhat, distance d) and n+1 points on it in
    general position by the margin GP_MARGIN."""
    nhat = rng.unit(n)
    d = rng.uniform(0.5, 2.0)
    f = _complement(nhat)
    for _ in range(1000):
        pts = [nhat * d + sum((fk * (rng.gauss() * spread * d) for fk in f), mp.matrix(n, 1))
               for _ in range(n + 1)]
        if _min_hadamard(pts) > GP_MARGIN:
            return nhat, d, pts
    raise RuntimeError("could not place points in general position")  # pragma: no cover


def _views(rng: _Rng, U, t, pts):
    """Directions and depths: x_i = s_i P_i, y_i = r_i (U P_i + t)."""
    xs, ys, alpha, beta = [], [], [], []
    for P in pts:
        s = rng.uniform(0.5, 2.0)
        r = rng.uniform(0.5, 2.0)
        xs.append(P * s)
        ys.append((U * P + t) * r)
        alpha.append(1 / s)
        beta.append(1 / r)
    return la.cols(xs), la.cols(ys), alpha, beta


def _scene(rng: _Rng, n: int, choose_u, expected_case: str, kind: str, seed: int,
           digits: int, params: dict, spread=1) -> Instance:
    """An instance from a random rotation, plane, points, and u = choose_u(...)."""
    U = _rotation(rng, n)
    for _ in range(1000):
        nhat, d, pts = _plane_and_points(rng, n, spread)
        p = nhat / d
        u = choose_u(nhat, d)
        t = U * u
        q = 1 + la.dot(p, u)           # det(I + u p^T): the new eye is off the plane
        if abs(q) < mp.mpf("0.05"):
            continue
        # each point well away from both eyes
        if min(min(la.norm(P), la.norm(U * P + t)) for P in pts) < mp.mpf("1e-3") * d:
            continue
        break
    else:  # pragma: no cover
        raise RuntimeError("could not build a scene")
    x, y, alpha, beta = _views(rng, U, t, pts)
    tau = la.norm(t)
    eps = 1 if q > 0 else -1
    if tau == 0:
        truth = Truth(U, t, p, alpha, beta)
    else:
        truth = Truth(U, t / tau, p * tau, [a / tau for a in alpha], [b / tau for b in beta], u / tau)
    params = dict(params, distance=d, t_norm=tau)
    return Instance(n, kind, seed, x, y, expected_case, truth=truth, eps=eps, params=params,
                    digits=digits)


def _direction_off_normal(rng: _Rng, nhat, min_sin="0.1"):
    """A unit vector at an angle to nhat with |sin| >= min_sin (well away from cases I/II)."""
    n = nhat.rows
    while True:
        g = rng.unit(n)
        c = la.dot(g, nhat)
        if 1 - c * c >= mp.mpf(min_sin) ** 2:
            return g


# --------------------------------------------------------------------------
# Kinds with a solution
# --------------------------------------------------------------------------

def _generic(n, seed, digits, rng, kind="generic", eps=None, t_rel=None, spread=1):
    """Generic motion (case VI).  eps = +1/-1 forces the side of the plane the
    moved eye is on (p^T u > -1 or < -1); t_rel = |t|/d forces a small
    translation; spread scales the points' spread on the plane (relative to d)."""
    def choose_u(nhat, d):
        if t_rel is not None:
            return _direction_off_normal(rng, nhat) * (mp.mpf(t_rel) * d)
        if eps is None:
            return _direction_off_normal(rng, nhat) * (rng.uniform(0.1, 3.0) * d)
        # u = d (-kappa nhat + r g), g perp nhat: p^T u = -kappa
        g = _direction_off_normal(rng, nhat, "0.999")
        g = g - nhat * la.dot(g, nhat)
        g = g / la.norm(g)
        kappa = rng.uniform(1.1, 3.0) if eps == -1 else rng.uniform(-2.0, 0.9)
        return (nhat * (-kappa) + g * rng.uniform(0.2, 2.0)) * d
    params = {} if t_rel is None else {"t_rel": mp.mpf(t_rel)}
    if eps is not None:
        params["eps"] = eps
    if spread != 1:
        params["spread"] = mp.mpf(spread)
    return _scene(rng, n, choose_u, "VI", kind, seed, digits, params, spread=mp.mpf(spread))


def _pure_rotation(n, seed, digits, rng):
    """t = 0: the paper's (16)."""
    return _scene(rng, n, lambda nhat, d: mp.matrix(n, 1), "pure_rotation",
                  "pure_rotation", seed, digits, {})


def _along_normal(n, seed, digits, rng, case):
    """u = tau nhat (translation along the plane normal).  L^T L then has the
    simple eigenvalue (1 + tau/d)^2 (times the normalisation) and n-1 equal
    ones: |1 + tau/d| < 1 puts the simple singular value at the bottom
    (kappa_1 = 1: case I), > 1 at the top (kappa_2 = 1: case II)."""
    minus = rng.coin()
    if case == "I":
        rel = -rng.uniform(1.1, 1.9) if minus else -rng.uniform(0.1, 0.9)
    else:
        rel = -rng.uniform(2.1, 5.0) if minus else rng.uniform(0.1, 3.0)
    return _scene(rng, n, lambda nhat, d: nhat * (rel * d), case, f"case_{case}", seed, digits,
                  {"tau_over_d": rel})


def _near_normal(n, seed, digits, rng, angle="1e-6", side="I"):
    """The boundary of case I or II: u = rel d (cos(angle) nhat + sin(angle) g)
    with g a unit vector perpendicular to the normal nhat, so p^T u =
    rel cos(angle); exactly case VI (kappa_1 < 1 < kappa_2), and for a small
    angle the kappa nearer 1 is about (|p| |u| sin angle)^2 / |1 - (1 + p^T u)^2|
    from it.

    side "I" (the default): rel in (-0.9, -0.1), so |1 + p^T u| < 1 (for a
    small angle 1 + p^T u is in (0.1, 0.9)): kappa_1 just below 1 and kappa_2
    well above it, case I's side.  side "II": rel in (0.1, 3) or, eps = -1, in
    (-5, -2.1), so for a small angle |1 + p^T u| > 1 (1 + p^T u in (1.1, 4)
    or (-4, -1.1)): kappa_2 just above 1 and kappa_1 well below it, case II's
    side."""
    if side not in ("I", "II"):
        raise ValueError(f"near_normal: side must be 'I' or 'II', got {side!r}")
    ang = mp.mpf(angle)
    if side == "I":
        rel = -rng.uniform(0.1, 0.9)
    else:
        rel = -rng.uniform(2.1, 5.0) if rng.coin() else rng.uniform(0.1, 3.0)

    def choose_u(nhat, d):
        g = _direction_off_normal(rng, nhat, "0.999")
        g = g - nhat * la.dot(g, nhat)
        g = g / la.norm(g)
        return (nhat * mp.cos(ang) + g * mp.sin(ang)) * (rel * d)
    params = {"angle": ang} if side == "I" else {"angle": ang, "side": side}
    return _scene(rng, n, choose_u, "VI", "near_normal", seed, digits, params)


def _near_degenerate(n, seed, digits, rng, eta="1e-8"):
    """General position's boundary: P_n moved to eta (times the scene size)
    from the midpoint of P_1 P_2, within the plane; exactly in general position."""
    inst = _generic(n, seed, digits, rng, kind="near_degenerate")
    t = inst.truth
    P = [inst.x[:, i] * t.alpha[i] for i in range(n + 1)]          # the points (|t| = 1 units)
    Q = [inst.y[:, i] * t.beta[i] for i in range(n + 1)]
    nrm = t.p / la.norm(t.p)
    e = rng.gvec(n)
    e = e - nrm * la.dot(e, nrm)                                    # a random direction in the plane
    scale = la.norm(P[1] - P[0])
    newP = (P[0] + P[1]) / 2 + e / la.norm(e) * (mp.mpf(eta) * scale)
    newQ = t.U * newP + t.t
    x, y = inst.x.copy(), inst.y.copy()
    x[:, n - 1] = newP
    y[:, n - 1] = newQ
    alpha = list(t.alpha)
    beta = list(t.beta)
    alpha[n - 1] = mp.one
    beta[n - 1] = mp.one
    truth = Truth(t.U, t.t, t.p, alpha, beta, t.u)
    return Instance(n, "near_degenerate", seed, x, y, "VI", truth=truth, eps=inst.eps,
                    params=dict(inst.params, eta=mp.mpf(eta)), digits=digits)


def _case_III(n, seed, digits, rng):
    """u = -2 d nhat: the eye moves to its mirror image in the plane; L is
    orthogonal with det L = -1 (48)."""
    return _scene(rng, n, lambda nhat, d: nhat * (-2 * d), "III", "case_III", seed, digits, {})


# --------------------------------------------------------------------------
# Kinds without a solution
# --------------------------------------------------------------------------

def _not_general_position(n, seed, digits, rng):
    """A generic scene with P_n moved to the midpoint of P_1 and P_2: the
    n points other than P_{n+1} span only an (n-1)-space, so (1) fails for i = n+1."""
    inst = _generic(n, seed, digits, rng, kind="not_in_general_position")
    x, y = inst.x.copy(), inst.y.copy()
    # rebuild column n-1 (0-based) from columns 0 and 1 in both views; the
    # depths do not matter as x, y only carry directions
    x[:, n - 1] = (x[:, 0] * inst.truth.alpha[0] + x[:, 1] * inst.truth.alpha[1]) / 2
    y[:, n - 1] = (y[:, 0] * inst.truth.beta[0] + y[:, 1] * inst.truth.beta[1]) / 2
    return Instance(n, inst.kind, seed, x, y, "none", "not_in_general_position", digits=digits)


def _inconsistent_signs(n, seed, digits, rng):
    """A generic scene with y_1 negated: eps_1 keeps its sign and all other
    eps_i flip, so (5) fails."""
    inst = _generic(n, seed, digits, rng, kind="inconsistent_signs")
    y = inst.y.copy()
    y[:, 0] = -y[:, 0]
    return Instance(n, inst.kind, seed, inst.x, y, "none", "inconsistent_signs", digits=digits)


def _random_L(rng, n, sigma):
    """Q1 diag(sigma) Q2 with Haar rotations, scaled to |det| = 1."""
    Q1, Q2 = _rotation(rng, n), _rotation(rng, n)
    g = mp.exp(mp.fsum(mp.log(s) for s in sigma) / n)
    return Q1 * mp.diag([s / g for s in sigma]) * Q2


def _from_map(n, seed, digits, rng, L, xs, kind, reason, candidate_case=None):
    """Directions y_i = r_i L x_i: (5) holds and L is the map of (2)."""
    ys = [L * xs[:, i] * rng.uniform(0.5, 2.0) for i in range(n + 1)]
    return Instance(n, kind, seed, xs, la.cols(ys), "none", reason,
                    expected_candidate_case=candidate_case, digits=digits)


def _random_directions(rng, n):
    while True:
        vs = [rng.gvec(n) for _ in range(n + 1)]
        if _min_hadamard(vs) > GP_MARGIN:
            return la.cols(vs)


def _spread_sigma(rng, n):
    """n singular values with relative gaps of at least 20%."""
    s = [mp.one]
    for _ in range(n - 1):
        s.append(s[-1] * rng.uniform(1.2, 2.0))
    return s


def _multiplicity_fails(n, seed, digits, rng):
    """n >= 4: y_i = r_i L x_i for L with well-separated singular values, so
    no n-2 of them are equal and (19) fails."""
    if n < 4:
        raise ValueError("multiplicity_fails needs n >= 4: for n = 3, (19) asks for one "
                         "singular value equal to itself and always holds")
    return _from_map(n, seed, digits, rng, _random_L(rng, n, _spread_sigma(rng, n)),
                     _random_directions(rng, n), "multiplicity_fails", "multiplicity_fails")


def _case_IV_V(n, seed, digits, rng, which):
    """n >= 4: the n-2 equal singular values at the top (IV: kappa_1, kappa_2 > 1)
    or the bottom (V: both < 1) of the spectrum; the circle and ellipse of (35)
    do not meet.  (For n = 3 delta is the middle singular value, so IV and V
    cannot occur.)"""
    if n < 4:
        raise ValueError(f"case_{which} needs n >= 4: for n = 3 cases IV and V cannot occur")
    a = rng.uniform(1.2, 2.0)
    b = a * rng.uniform(1.2, 2.0)
    sigma = ([1 / b, 1 / a] + [mp.one] * (n - 2)) if which == "IV" else ([mp.one] * (n - 2) + [a, b])
    return _from_map(n, seed, digits, rng, _random_L(rng, n, sigma), _random_directions(rng, n),
                     f"case_{which}", "no_real_intersection")


def _positively_spanning(rng, n):
    """x_1..x_n random and x_{n+1} = -sum c_j x_j with c_j > 0: then 0 is in the
    interior of the convex hull of the x_i and no p has p^T x_i > 0 for all i,
    so no candidate of any case can have all alpha_i > 0."""
    while True:
        vs = [rng.gvec(n) for _ in range(n)]
        cs = [rng.uniform(0.3, 1.0) for _ in range(n)]
        vs.append(-sum((v * c for v, c in zip(vs, cs)), mp.matrix(n, 1)))
        if _min_hadamard(vs) > GP_MARGIN:
            return la.cols(vs)


def _no_positive_depths(n, seed, digits, rng, which):
    """The map L of a real motion (generic: case VI; U: pure rotation;
    U (I - 2 nhat nhat^T): case III) applied to positively spanning x_i."""
    U = _rotation(rng, n)
    nhat = rng.unit(n)
    if which == "VI":
        d = rng.uniform(0.5, 2.0)
        u = _direction_off_normal(rng, nhat) * (rng.uniform(0.1, 0.8) * d)
        M = U * (la.eye(n) + la.outer(u, nhat / d))
        M = M / abs(la.det(M)) ** (mp.one / n)
        kind = "no_positive_depths"
    elif which == "pure_rotation":
        M = U
        kind = "no_positive_depths_pure_rotation"
    else:
        M = U * (la.eye(n) - 2 * la.outer(nhat, nhat))
        kind = "no_positive_depths_case_III"
    return _from_map(n, seed, digits, rng, M, _positively_spanning(rng, n), kind,
                     "no_positive_depths", which)


# --------------------------------------------------------------------------
# Registry
# --------------------------------------------------------------------------

KINDS = {
    "generic": lambda n, s, d, r, spread=1: _generic(n, s, d, r, spread=spread),
    "eps_plus": lambda n, s, d, r: _generic(n, s, d, r, kind="eps_plus", eps=1),
    "eps_minus": lambda n, s, d, r: _generic(n, s, d, r, kind="eps_minus", eps=-1),
    "small_translation": lambda n, s, d, r, t_rel="1e-8": _generic(
        n, s, d, r, kind="small_translation", t_rel=t_rel),
    "pure_rotation": _pure_rotation,
    "case_I": lambda n, s, d, r: _along_normal(n, s, d, r, "I"),
    "case_II": lambda n, s, d, r: _along_normal(n, s, d, r, "II"),
    "case_III": _case_III,
    "near_normal": _near_normal,
    "near_degenerate": _near_degenerate,
    "not_in_general_position": _not_general_position,
    "inconsistent_signs": _inconsistent_signs,
    "multiplicity_fails": _multiplicity_fails,
    "case_IV": lambda n, s, d, r: _case_IV_V(n, s, d, r, "IV"),
    "case_V": lambda n, s, d, r: _case_IV_V(n, s, d, r, "V"),
    "no_positive_depths": lambda n, s, d, r: _no_positive_depths(n, s, d, r, "VI"),
    "no_positive_depths_pure_rotation": lambda n, s, d, r: _no_positive_depths(n, s, d, r, "pure_rotation"),
    "no_positive_depths_case_III": lambda n, s, d, r: _no_positive_depths(n, s, d, r, "III"),
}

SOLVABLE_KINDS = ("generic", "eps_plus", "eps_minus", "small_translation", "pure_rotation",
                  "case_I", "case_II", "case_III", "near_normal", "near_degenerate")
BOUNDARY_KINDS = ("near_normal", "near_degenerate")
UNSOLVABLE_KINDS = tuple(k for k in KINDS if k not in SOLVABLE_KINDS)
N_ONLY_ABOVE_3 = ("multiplicity_fails", "case_IV", "case_V")


def make(n: int, kind: str = "generic", seed: int = 0, digits: int = 80, **params) -> Instance:
    """One instance of the given kind; ``params`` go to the kind:
    small_translation takes ``t_rel`` (|t| relative to the plane's distance),
    near_normal ``angle`` (radians from the normal) and ``side`` ("I" or
    "II": the side of the case I/II boundary, see _near_normal), near_degenerate ``eta``
    (distance from collinearity relative to the scene), generic ``spread``
    (the points' spread on the plane relative to its distance, default 1)."""
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; known kinds: {', '.join(KINDS)}")
    if not isinstance(n, int) or n < 3:
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    if not isinstance(digits, int) or digits < 20:
        raise ValueError(f"digits must be an integer >= 20, got {digits!r}")
    with mp.workdps(digits + 10):
        return KINDS[kind](n, seed, digits, _Rng(kind, n, seed), **params)


def with_more_points(inst: Instance, extra: int, seed: int = 0, noise=0, convex: bool = False):
    """The instance's directions plus ``extra`` more points on the same plane
    seen by the same motion (x = P, y = U P + t for affine combinations P of
    the plane points, so every depth is 1 > 0; with convex=True convex
    combinations only, which stay in every candidate's cone), and, if noise > 0, Gaussian
    noise of that relative size added to every direction.  Returns (x, y) as
    mpmath matrices n x (n + 1 + extra)."""
    if inst.truth is None:
        raise ValueError(f"instance kind {inst.kind!r} has no ground truth to extend")
    n = inst.n
    rng = random.Random(f"snmotion:more:{inst.kind}:{n}:{inst.seed}:{seed}")
    with mp.workdps(inst.digits + 10):
        tr = inst.truth
        P = [inst.x[:, i] * tr.alpha[i] for i in range(n + 1)]
        xs = [inst.x[:, i] for i in range(n + 1)]
        ys = [inst.y[:, i] for i in range(n + 1)]
        for _ in range(extra):
            w = [mp.mpf(rng.expovariate(1.0) if convex else rng.gauss(0, 1)) for _ in range(n + 1)]
            tot = sum(w)
            if abs(tot) < mp.mpf("0.1"):
                w[0] += 1
                tot += 1
            Q = sum((P[i] * (w[i] / tot) for i in range(1, n + 1)), P[0] * (w[0] / tot))
            xs.append(Q)
            ys.append(tr.U * Q + tr.t)
        if noise:
            nz = mp.mpf(noise)
            xs = [v + la.vec([mp.mpf(rng.gauss(0, 1)) for _ in range(n)]) * (nz * la.norm(v)) for v in xs]
            ys = [v + la.vec([mp.mpf(rng.gauss(0, 1)) for _ in range(n)]) * (nz * la.norm(v)) for v in ys]
        return la.cols(xs), la.cols(ys)


def kinds_for(n: int, boundary: bool = False):
    """The kinds that exist for n; the boundary kinds only when asked for."""
    return [k for k in KINDS if (n > 3 or k not in N_ONLY_ABOVE_3) and (boundary or k not in BOUNDARY_KINDS)]


def builtin_set(ns=(3, 4, 5, 6), random_per_n=25, digits=80):
    """The set `make run` solves: random generic instances for each n, then one
    instance of every kind (small translations at 1e-2, 1e-5, 1e-8)."""
    out = []
    for n in ns:
        out += [make(n, "generic", s, digits) for s in range(random_per_n)]
        for k in kinds_for(n):
            if k == "generic":
                continue
            if k == "small_translation":
                out += [make(n, k, 0, digits, t_rel=r) for r in ("1e-2", "1e-5", "1e-8")]
            else:
                out.append(make(n, k, 0, digits))
    return out
