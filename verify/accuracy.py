"""The float backends judged by the rounding of their input (``python -m snmotion.verify.accuracy``).

For every instance the float64 data is the input: the reference solves it
(the exact values of the doubles), and solves K copies with every entry moved
by one ulp in a random direction.  The rounding error R of the instance is
the largest distance between the reference's answer on a copy and on the
data (what rounding the input alone can do to the answer; floored at
DBL_EPSILON, the rounding of the answer itself).  A backend's error E is its
distance from the reference's answer on the data; its multiple is E / R.
Distance between two solutions: the largest of |U - U'|_max, |t - t'|_max
(both unit-sized), |p - p'|_max / |p| and the depths' relative errors
(alpha_i, beta_i, for the point entry's C single solve and numpy; the C batch
returns U, t, p only, and is bitwise the single solve); between two answers:
each reference solution against the nearest backend solution.

A backend *refuses* an instance when it returns a status where the reference
has solutions, and *misses* one when it returns fewer solutions.  Where the
reference's count differs between the data and a perturbed copy the answer is
not determined by the data to rounding (two solutions closer than rounding
can separate, near kappa = 1); such instances are counted as ``ambiguous``
and judged against the nearest reference solution only.

Families (``FAMILIES``), all from random generic scenes (seeded):

    view_scale    x or y times one factor from 1e-300 to 1e300 and the
                  extremes 2^-1021, 2^1021 relative to the largest entry
    view_ratio    x times 10^-a and y times 10^a, a from 5 to 36 (the views'
                  ratio up to 1e72 with every column of moderate length), or
                  only the last column of each so
    column_scale  every column of x and y times its own 10^u, u in [-300, 300]
    clustered     the n+1 points spread over 1% of the plane's distance
    map_scale     the map entry point on c L (L the reference's map rounded
                  to double), |c| from 1e-300 to 1e300, either sign, with y
                  and without
    near_kappa    translations at angles 1e-3 .. 1e-7 from the plane normal,
                  towards the plane (case I side) and away (case II side)

For n >= 4 float data is consistent only to rounding, so the reference runs
with a looser tol on it (1e-14, else 1e-12, else 1e-9; see _ref_answer).  An
instance none of whose one-ulp copies the reference solves so (clustered
points of n = 5: at 1e-9 it finds them not in general position) has no
measured rounding error R and is not judged by it.
"""
from __future__ import annotations

import math
import statistics
import sys
from dataclasses import dataclass, field

import mpmath
import numpy as np

from . import reference

FAMILIES = ("view_scale", "view_ratio", "column_scale", "clustered", "map_scale", "near_kappa")
FAMILY_SEED = {"view_scale": 0, "column_scale": 1, "clustered": 2, "map_scale": 3, "near_kappa": 4, "view_ratio": 5}
BACKENDS = ("c", "c_batch", "python")
DPS = 40
K = 3
EPS = 2.0 ** -52


# --------------------------------------------------------------------------
# scenes (float64, seeded)
# --------------------------------------------------------------------------

# The scenes are computed without BLAS or LAPACK: their kernels differ between
# CPUs (AVX2, AVX-512, FMA) in the last bits, and a seeded instance must be
# the same on every machine.  Products are numpy's (IEEE, one rounding each),
# sums math.fsum's (correctly rounded), determinants mpmath's.

def _dot(a, b) -> float:
    return math.fsum((np.asarray(a, dtype=float) * np.asarray(b, dtype=float)).tolist())


def _norm(v) -> float:
    return math.sqrt(_dot(v, v))


def _matvec(A, v):
    return np.array([_dot(row, v) for row in np.asarray(A, dtype=float)])


def _matmul(A, B):
    B = np.asarray(B, dtype=float)
    return np.array([_matvec(A, B[:, j]) for j in range(B.shape[1])]).T


def _det(A) -> float:
    with mpmath.workdps(30):
        return float(mpmath.det(mpmath.matrix(np.asarray(A, dtype=float).tolist())))


def _orthonormal(cols, k):
    """The first k vectors of Gram-Schmidt (twice, so orthonormal to rounding)
    on the vectors cols, skipping those dependent on the ones before."""
    out = []
    for v in cols:
        w = np.array(v, dtype=float)
        for _ in range(2):
            for q in out:
                w = w - _dot(q, w) * q
        nw = _norm(w)
        if nw > 1e-6 * _norm(v):
            out.append(w / nw)
        if len(out) == k:
            break
    return out


def _rotation(rng, n):
    """A random rotation: Gram-Schmidt on a Gaussian matrix's columns (Q of
    its QR with R's diagonal positive), one column negated where det < 0."""
    a = rng.standard_normal((n, n))
    q = np.array(_orthonormal([a[:, j] for j in range(n)], n)).T
    if _det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def scene(n, rng, spread=1.0, u=None):
    """x, y (n x (n+1) float64) of a random motion of a plane; u, if given,
    a function (rng, nhat, d) -> translation."""
    nhat = rng.standard_normal(n)
    nhat /= _norm(nhat)
    d = rng.uniform(0.5, 2.0)
    # an orthonormal basis of the plane's directions: nhat's complement
    f = np.array(_orthonormal([nhat] + [np.eye(n)[k] for k in range(n)], n)[1:]).T
    for _ in range(100):
        P = np.array([nhat * d + _matvec(f, rng.standard_normal(n - 1) * spread * d) for _ in range(n + 1)]).T
        hmin = min(_hadamard(np.delete(P, i, axis=1)) for i in range(n + 1))
        if hmin > 1e-3 * spread ** (n - 1):
            break
    U = _rotation(rng, n)
    if u is None:
        t = rng.standard_normal(n)
        t *= rng.uniform(0.2, 1.0) * d / _norm(t)
    else:
        t = u(rng, nhat, d)
    t = _matvec(U, t)
    s = rng.uniform(0.5, 2.0, n + 1)
    r = rng.uniform(0.5, 2.0, n + 1)
    x = P * s
    y = (_matmul(U, P) + t[:, None]) * r
    return x, y


def _hadamard(A):
    return abs(_det(A)) / math.prod(_norm(A[:, j]) for j in range(A.shape[1]))


VIEW_FACTORS = [10.0 ** k for k in (-300, -200, -100, -40, -20, -10, 10, 20, 40, 100, 200, 300)] + ["tiny", "huge"]
RATIO_EXPONENTS = (5, 10, 15, 20, 25, 30, 33, 36)
MAP_FACTORS = [10.0 ** k for k in (-300, -200, -150, -100, -80, -40, 40, 80, 100, 150, 200, 300)]
KAPPA_ANGLES = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7)


def _scale_to(v, which):
    m = float(np.max(np.abs(v)))
    return v * (2.0 ** -1021 / m if which == "tiny" else 2.0 ** 1021 / m)


@dataclass
class Problem:
    family: str
    n: int
    seed: int
    x: np.ndarray
    y: np.ndarray
    L: np.ndarray | None = None        # the map entry point
    y_given: bool = True
    label: str = ""


def _near_normal_u(angle, side):
    def u(rng, nhat, d):
        w = rng.standard_normal(len(nhat))
        w -= _dot(w, nhat) * nhat
        w /= _norm(w)
        direction = math.cos(angle) * nhat + math.sin(angle) * w
        # towards the plane (the eye moves closer: case I side) or away (case II side)
        mag = d * rng.uniform(0.2, 0.6)
        return (mag if side == "I" else -mag) * direction
    return u


def problems(family, n, count, seed0=0):
    out = []
    for s in range(seed0, seed0 + count):
        rng = np.random.default_rng([n, FAMILY_SEED[family], s])
        if family == "view_scale":
            x, y = scene(n, rng)
            fct = VIEW_FACTORS[s % len(VIEW_FACTORS)]
            view = "x" if (s // len(VIEW_FACTORS)) % 2 else "y"
            if view == "x":
                x = _scale_to(x, fct) if isinstance(fct, str) else x * fct
            else:
                y = _scale_to(y, fct) if isinstance(fct, str) else y * fct
            out.append(Problem(family, n, s, x, y, label=f"{view} * {fct if isinstance(fct, str) else f'{fct:.0e}'}"))
        elif family == "view_ratio":
            x, y = scene(n, rng)
            a = RATIO_EXPONENTS[s % len(RATIO_EXPONENTS)]
            if (s // len(RATIO_EXPONENTS)) % 2:
                x[:, n] *= 10.0 ** -a
                y[:, n] *= 10.0 ** a
                lab = f"x_{n} * 1e-{a}, y_{n} * 1e{a}"
            else:
                x, y = x * 10.0 ** -a, y * 10.0 ** a
                lab = f"x * 1e-{a}, y * 1e{a}"
            out.append(Problem(family, n, s, x, y, label=lab))
        elif family == "column_scale":
            x, y = scene(n, rng)
            x = x * 10.0 ** rng.uniform(-300, 300, n + 1)
            y = y * 10.0 ** rng.uniform(-300, 300, n + 1)
            out.append(Problem(family, n, s, x, y))
        elif family == "clustered":
            x, y = scene(n, rng, spread=0.01)
            out.append(Problem(family, n, s, x, y))
        elif family == "map_scale":
            x, y = scene(n, rng)
            c = MAP_FACTORS[s % len(MAP_FACTORS)] * (-1.0 if (s // len(MAP_FACTORS)) % 2 else 1.0)
            Lr = reference.solve(x, y, dps=DPS, tol=None if n == 3 else 1e-9).L
            L = np.array([[float(Lr[i, j]) for j in range(n)] for i in range(n)]) * c
            yg = (s // (2 * len(MAP_FACTORS))) % 2 == 0
            out.append(Problem(family, n, s, x, y, L=L, y_given=yg, label=f"c = {c:.0e}{'' if yg else ', no y'}"))
        elif family == "near_kappa":
            angle = KAPPA_ANGLES[s % len(KAPPA_ANGLES)]
            side = "I" if (s // len(KAPPA_ANGLES)) % 2 == 0 else "II"
            x, y = scene(n, rng, u=_near_normal_u(angle, side))
            out.append(Problem(family, n, s, x, y, label=f"angle {angle:.0e} side {side}"))
        else:
            raise ValueError(f"unknown family {family!r}")
    return out


# --------------------------------------------------------------------------
# answers: lists of (U, t, p) float arrays, or a negative status
# --------------------------------------------------------------------------

def _pow2_columns(a):
    """a with every column scaled exactly by a power of 2 to a largest entry in
    [1/2, 1) (U, t, p of (1) do not depend on the columns' positive scales,
    and mpmath's LU refuses columns of very different magnitudes)"""
    a = np.array(a, dtype=float)
    for i in range(a.shape[1]):
        m = float(np.max(np.abs(a[:, i])))
        if m > 0:
            a[:, i] = np.ldexp(a[:, i], -math.frexp(m)[1])
    return a


#: the reference's tolerances for n >= 4 on float data, tightest first
TOL_LADDER = (1e-14, 1e-12, 1e-9)


def _ref_answer(prob, x, y, L=None):
    """(case, solutions) of the reference on the float data; a solution whose
    depths (of the data as given) leave double range is left out (a float
    backend cannot return it).  n >= 4: float data has n-2 middle singular
    values equal only to rounding, so the reference's tol is the first of
    TOL_LADDER that does not report multiplicity_fails (the same tol
    decides kappa = 1: the tightest that works keeps that decision at the
    data's own precision)."""
    ex = [math.frexp(float(np.max(np.abs(x[:, i]))))[1] for i in range(x.shape[1])]
    ey = [math.frexp(float(np.max(np.abs(y[:, i]))))[1] for i in range(y.shape[1])]
    x, y = _pow2_columns(x), _pow2_columns(y)
    if L is not None:
        L = np.ldexp(L, -math.frexp(float(np.max(np.abs(L))))[1])
    for tol in ((None,) if prob.n == 3 else TOL_LADDER):
        if prob.L is None:
            r = reference.solve(x, y, dps=DPS, tol=tol)
        else:
            r = reference.decompose(L, x, y if prob.y_given else None, dps=DPS, tol=tol)
        if r.reason != "multiplicity_fails":
            break
    if r.family is not None and r.case != "none":
        return "family", []
    out = []
    for r_ in r.solutions:
        ok = True
        for d, e in [(a, ex[i]) for i, a in enumerate(r_.alpha)] + \
                    ([(b, ey[i]) for i, b in enumerate(r_.beta)] if prob.L is None or prob.y_given else []):
            lg = float(mpmath.log(d, 2)) - e
            ok &= -1070 < lg < 1023
        depths = None
        if ok and prob.L is None:   # the depths of the data as given
            depths = np.array([float(mpmath.ldexp(a, -ex[i])) for i, a in enumerate(r_.alpha)]
                              + [float(mpmath.ldexp(b, -ey[i])) for i, b in enumerate(r_.beta)])
        if ok:
            out.append((np.array([[float(r_.U[i, j]) for j in range(prob.n)] for i in range(prob.n)]),
                        np.array([float(v) for v in r_.t]), np.array([float(v) for v in r_.p]), depths))
    return r.case, out


def _perturb(a, rng):
    up = rng.integers(0, 2, a.shape).astype(bool)
    return np.where(up, np.nextafter(a, np.inf), np.nextafter(a, -np.inf))


def distance(s, t):
    """the largest of |U - U'|, |t - t'| (entries), |p - p'| / |p| and, where
    both have them, the depths' relative errors"""
    U, tt, p, d = s
    U2, t2, p2, d2 = t
    e = max(float(np.max(np.abs(U - U2))), float(np.max(np.abs(tt - t2))),
            float(np.max(np.abs(p - p2))) / _norm(p))
    if d is not None and d2 is not None:
        e = max(e, float(np.max(np.abs(d - d2) / np.abs(d))))
    return e


def answer_distance(ref, got):
    """each reference solution against the nearest in got (inf if got is empty)"""
    if not ref:
        return 0.0
    if not got:
        return math.inf
    return max(min(distance(r, g) for g in got) for r in ref)


@dataclass
class Reference:
    case: str
    sols: list
    rounding: float | None      # None: not measured (no one-ulp copy of the data solved)
    ambiguous: bool


def reference_for(prob) -> Reference:
    case, sols = _ref_answer(prob, prob.x, prob.y, prob.L)
    rng = np.random.default_rng([7, prob.n, FAMILY_SEED[prob.family], prob.seed])
    R, amb, measured = 0.0, False, not sols
    for _ in range(K):
        xp, yp = _perturb(prob.x, rng), _perturb(prob.y, rng)
        Lp = None if prob.L is None else _perturb(prob.L, rng)
        c2, s2 = _ref_answer(prob, xp, yp, Lp)
        if len(s2) != len(sols):
            amb = True
        if sols and s2:
            measured = True
            R = max(R, answer_distance(sols, s2), answer_distance(s2, sols) if len(s2) == len(sols) else 0.0)
    # no perturbed copy solved (at the tolerances of the ladder that see its n-2 middle singular values
    # equal, the reference finds its points not in general position): the rounding error is not measured
    return Reference(case, sols, max(R, EPS) if measured else None, amb)


def backend_answer(backend, prob):
    """(status, [(U, t, p, depths), ...], estimate) of a float backend on
    prob; estimate: the largest of its solutions' error estimates (None where
    the entry point does not return them here: the batch, the C map entry)"""
    n = prob.n
    if backend in ("c", "c_batch"):
        from . import cfast
        if prob.L is not None:
            if backend == "c_batch":
                return None
            k, U, t, p = cfast.decomposer(n)(prob.L, prob.x, prob.y if prob.y_given else None)
            return k, [(U[j], t[j], p[j], None) for j in range(max(k, 0))], None
        elif backend == "c":
            k, res = cfast.solver(n, full=True)(prob.x, prob.y)
            def arr(c, m):
                return np.array([c[i] for i in range(m)])
            return k, [(arr(res.sol[j].U, n * n).reshape(n, n), arr(res.sol[j].t, n), arr(res.sol[j].p, n),
                        np.concatenate([arr(res.sol[j].alpha, n + 1), arr(res.sol[j].beta, n + 1)]))
                       for j in range(max(k, 0))], max((res.sol[j].error for j in range(max(k, 0))), default=None)
        else:
            st, U, t, p = cfast.batch_solver(n)(prob.x[None], prob.y[None])
            k, U, t, p = int(st[0]), U[0], t[0], p[0]
        return k, [(U[j].copy(), t[j].copy(), p[j].copy(), None) for j in range(max(k, 0))], None
    from . import pybackend
    if prob.L is not None:
        r = pybackend.decompose_batch(prob.L[None], prob.x[None], prob.y[None] if prob.y_given else None)
    else:
        r = pybackend.solve_batch(prob.x[None], prob.y[None])
    k = int(r["status"][0])
    ns = int(r["nsol"][0]) if k > 0 else 0
    return k, [(r["U"][0, j], r["t"][0, j], r["p"][0, j],
                None if prob.L is not None else np.concatenate([r["alpha"][0, j], r["beta"][0, j]]))
               for j in range(ns)], max((float(r["error"][0, j]) for j in range(ns)), default=None)


@dataclass
class Outcome:
    family: str
    n: int
    seed: int
    backend: str
    ref_count: int
    status: int
    multiple: float | None      # E / R (None: refused, no reference solution, or R not measured)
    error: float | None
    rounding: float | None
    ambiguous: bool
    label: str = ""
    estimate: float | None = None   # the backend's error estimate (largest over its solutions)


def evaluate(prob, ref, backend) -> Outcome | None:
    got = backend_answer(backend, prob)
    if got is None:
        return None
    k, sols, est = got
    o = Outcome(prob.family, prob.n, prob.seed, backend, len(ref.sols), k, None, None, ref.rounding,
                ref.ambiguous, prob.label, est)
    if ref.sols and sols:
        o.error = answer_distance(ref.sols, sols)
        o.multiple = None if ref.rounding is None else o.error / ref.rounding
    return o


def run_family(family, n, count, backends=BACKENDS, seed0=0):
    outs = []
    for prob in problems(family, n, count, seed0):
        ref = reference_for(prob)
        for b in backends:
            o = evaluate(prob, ref, b)
            if o is not None:
                outs.append(o)
    return outs


@dataclass
class Summary:
    count: int = 0
    solvable: int = 0
    refused: int = 0
    missed: int = 0
    ambiguous: int = 0
    multiples: list = field(default_factory=list)
    estimates: list = field(default_factory=list)   # the error estimate over R
    under: int = 0                                   # estimates below the backend's own error

    def quantile(self, q):
        return _q(self.multiples, q)


def summarise(outs):
    """{(family, n, backend): Summary}"""
    table = {}
    for o in outs:
        s = table.setdefault((o.family, o.n, o.backend), Summary())
        s.count += 1
        s.ambiguous += o.ambiguous
        if o.ref_count:
            s.solvable += 1
            if o.status < 0:
                s.refused += 1
            elif o.status < o.ref_count and not o.ambiguous:
                s.missed += 1
            if o.multiple is not None:
                s.multiples.append(o.multiple)
                if o.estimate is not None:
                    s.estimates.append(o.estimate / o.rounding)
                    s.under += o.estimate < o.error
    return table


def _q(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(math.ceil(q * len(v))) - 1)] if v else math.nan


def format_table(table) -> str:
    lines = ["| family | n | backend | solvable | refused | missed | ambiguous | median | 90th pct | worst | "
             "estimate / R: least / median / largest | estimate < E |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (fam, n, b), s in sorted(table.items(), key=lambda kv: (FAMILIES.index(kv[0][0]), kv[0][1],
                                                                 BACKENDS.index(kv[0][2]))):
        med = s.quantile(0.5)
        lines.append(f"| {fam} | {n} | {b} | {s.solvable}/{s.count} | {s.refused} | {s.missed} | {s.ambiguous} | "
                     f"{_fmt(med)} | {_fmt(s.quantile(0.9))} | {_fmt(max(s.multiples) if s.multiples else math.nan)} | "
                     + (f"{_fmt(min(s.estimates))} / {_fmt(_q(s.estimates, 0.5))} / {_fmt(max(s.estimates))} | "
                        f"{s.under} |" if s.estimates else "- | - |"))
    return "\n".join(lines)


def _fmt(v):
    if v != v:
        return "-"
    if v == math.inf:
        return "inf"
    return f"{v:.3g}" if v < 1e4 else f"{v:.1e}"


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(prog="python -m snmotion.verify.accuracy", description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=[3, 4, 5, 6])
    ap.add_argument("--family", nargs="+", default=list(FAMILIES), choices=FAMILIES)
    ap.add_argument("--count", type=int, default=24)
    ap.add_argument("--backend", nargs="+", default=list(BACKENDS), choices=BACKENDS)
    ap.add_argument("--worst", type=int, default=0, help="print the worst N outcomes per row")
    a = ap.parse_args(argv)
    outs = []
    for fam in a.family:
        for n in a.n:
            outs += run_family(fam, n, a.count, a.backend)
            print(f"done {fam} n={n}", file=sys.stderr, flush=True)
    table = summarise(outs)
    print(format_table(table))
    if a.worst:
        for key in sorted(table, key=lambda k: (FAMILIES.index(k[0]), k[1], BACKENDS.index(k[2]))):
            rows = [o for o in outs if (o.family, o.n, o.backend) == key and o.ref_count
                    and (o.status < 0 or (o.multiple or 0) > 10)]
            rows.sort(key=lambda o: -(math.inf if o.multiple is None else o.multiple))
            for o in rows[:a.worst]:
                print(f"  {key}: seed {o.seed} {o.label}: status {o.status}, multiple "
                      f"{_fmt(o.multiple) if o.multiple is not None else '-'}, error "
                      f"{o.error if o.error is not None else '-'}, rounding "
                      f"{'not measured' if o.rounding is None else f'{o.rounding:.2e}'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
