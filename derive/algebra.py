"""Rank-one algebra for proofs in every dimension n at once.

Identities like Sherman-Morrison (27), (18) or (29) involve only the identity,
a few vectors and their outer products.  Such an expression is exactly
``s I + sum_k c_k u_k v_k^T`` with u_k, v_k among named vectors, and products
reduce by ``(u v^T)(x y^T) = (v . x) u y^T``, ``(u v^T) w = (v . w) u``.  The
dot products are SymPy symbols (or expressions, after substituting the
hypotheses), so a computation here is a proof for *every* n and every vector
values: if the difference of two sides reduces to zero coefficients in this
free representation, the two sides are equal as matrices (the converse need
not hold when the vectors are dependent, so this is sufficient, never
misleading).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

__all__ = ["Gram", "Vec", "Mat"]


class Gram:
    """Named vectors with symbolic dot products.  ``dots`` may fix some of
    them (e.g. {("w", "w"): 1}); the rest are fresh real symbols."""

    def __init__(self, names, dots=None):
        self.names = tuple(names)
        self._dot = {}
        dots = dots or {}
        for i, u in enumerate(self.names):
            for v in self.names[i:]:
                key = (u, v)
                val = dots.get(key, dots.get((v, u)))
                self._dot[key] = self._dot[(v, u)] = (
                    sp.sympify(val) if val is not None else sp.Symbol(f"{u}{v}" if u != v else f"{u}{u}", real=True))

    def dot(self, u: str, v: str):
        return self._dot[(u, v)]

    def vec(self, name: str) -> "Vec":
        return Vec(self, {name: sp.Integer(1)})

    def eye(self, s=1) -> "Mat":
        return Mat(self, sp.sympify(s), {})

    def outer(self, u: "Vec", v: "Vec") -> "Mat":
        terms = {}
        for a, ca in u.c.items():
            for b, cb in v.c.items():
                terms[(a, b)] = terms.get((a, b), 0) + ca * cb
        return Mat(self, sp.Integer(0), terms)


@dataclass
class Vec:
    g: Gram
    c: dict

    def __add__(self, o):
        d = dict(self.c)
        for k, v in o.c.items():
            d[k] = d.get(k, 0) + v
        return Vec(self.g, d)

    def __neg__(self):
        return Vec(self.g, {k: -v for k, v in self.c.items()})

    def __sub__(self, o):
        return self + (-o)

    def __mul__(self, s):
        s = sp.sympify(s)
        return Vec(self.g, {k: v * s for k, v in self.c.items()})

    __rmul__ = __mul__

    def dot(self, o: "Vec"):
        return sp.Add(*[ca * cb * self.g.dot(a, b) for a, ca in self.c.items() for b, cb in o.c.items()])

    def simplified(self, rules=None, assume=None):
        return {k: _simp(v, rules, assume) for k, v in self.c.items() if _simp(v, rules, assume) != 0}

    def is_zero(self, rules=None, assume=None) -> bool:
        return not self.simplified(rules, assume)


@dataclass
class Mat:
    g: Gram
    s: object                    # coefficient of I
    t: dict = field(default_factory=dict)   # (u, v) -> coefficient of u v^T

    def __add__(self, o):
        d = dict(self.t)
        for k, v in o.t.items():
            d[k] = d.get(k, 0) + v
        return Mat(self.g, self.s + o.s, d)

    def __neg__(self):
        return Mat(self.g, -self.s, {k: -v for k, v in self.t.items()})

    def __sub__(self, o):
        return self + (-o)

    def scale(self, k):
        k = sp.sympify(k)
        return Mat(self.g, self.s * k, {kk: v * k for kk, v in self.t.items()})

    def __mul__(self, o):
        if isinstance(o, Vec):
            out = o * self.s
            for (u, v), c in self.t.items():
                out = out + self.g.vec(u) * (c * self.g.vec(v).dot(o))
            return out
        if not isinstance(o, Mat):
            return self.scale(o)
        d = {}

        def add(k, v):
            d[k] = d.get(k, 0) + v
        for k, v in self.t.items():
            add(k, v * o.s)
        for k, v in o.t.items():
            add(k, v * self.s)
        for (u, v), c in self.t.items():
            for (x, y), e in o.t.items():
                add((u, y), c * e * self.g.dot(v, x))
        return Mat(self.g, self.s * o.s, d)

    def rmul_row(self, w: Vec) -> Vec:
        """The row vector w^T M, returned as the vector M^T w."""
        return self.T * w

    @property
    def T(self) -> "Mat":
        return Mat(self.g, self.s, {(v, u): c for (u, v), c in self.t.items()})

    def simplified(self, rules=None, assume=None):
        s = _simp(self.s, rules, assume)
        t = {k: _simp(v, rules, assume) for k, v in self.t.items()}
        return s, {k: v for k, v in t.items() if v != 0}

    def is_zero(self, rules=None, assume=None) -> bool:
        s, t = self.simplified(rules, assume)
        return s == 0 and not t


def _simp(e, rules=None, assume=None):
    e = sp.sympify(e)
    if rules:
        e = e.subs(rules)
    if assume is not None:
        e = assume(e)
    return sp.simplify(sp.expand(e))
