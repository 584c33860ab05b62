"""The SymPy blocks of the generated solvers: the expressions of (21), (31),
(33), (49) and of (37), read from derive's exported modules, with common
subexpressions eliminated across all outputs of a block, as IR statements
(codegen.ir) that every printer prints.  Small integer powers become
products (SymPy's C printer writes the expressions; its syntax is the IR's
expression language)."""
from __future__ import annotations

import re
from functools import lru_cache

import sympy as sp
from sympy.printing.c import C99CodePrinter

from .ir import Let
from ..derive import closed_form as F
from ..derive.closed_form import L as Lsym, eps as eps_sym, lam as lam_sym, n as n_sym, p as p_sym, u as u_sym


def _expanded_pow(printer, expr):
    """Integer powers as products, x**-1 as a division (the IR has no pow); None otherwise."""
    b, e = expr.base, expr.exp
    if e.is_Integer and abs(int(e)) > 1:
        prod = "*".join([printer.parenthesize(b, 100)] * abs(int(e)))
        return f"({prod})" if e > 0 else f"(1.0/({prod}))"
    if e == -1:
        return f"(1.0/{printer.parenthesize(b, 100)})"
    return None


class _Printer(C99CodePrinter):
    """C99 printer that expands small integer powers into products."""

    def _print_Pow(self, expr):
        return _expanded_pow(self, expr) or super()._print_Pow(expr)


def _c(expr) -> str:
    return _Printer().doprint(expr)


def _ops(exprs) -> int:
    return int(sum(sp.count_ops(e) for e in exprs))


def cse_pairs(outputs, names):
    """(temporaries, outputs, ops) for the SymPy expressions in outputs:
    temporaries [(x_k, expression)] shared across all of them, then
    [(name, expression)], every expression printed in C syntax (which is
    also the syntax of codegen.ir's expression language)."""
    syms = sp.numbered_symbols("x", start=0)
    repl, reduced = sp.cse(outputs, symbols=syms, optimizations="basic", order="canonical")
    temps = [(str(s), _c(e)) for s, e in repl]
    outs = [(name, _c(e)) for name, e in zip(names, reduced)]
    return temps, outs, _ops([e for _, e in repl] + list(reduced))


@lru_cache(maxsize=None)
def scalar_pairs(n: int):
    """(21), (31), (33), (49) for fixed n as (temporaries, outputs, ops): the inputs are named delta,
    d1, d2, eps, the outputs out[0]..out[7] (lambda, lambda^n eps, kappa_1,
    kappa_2, w_1^2, w_2^2, g_1, g_2), in C syntax."""
    d, d1, d2 = sp.symbols("delta delta1 delta2", positive=True)
    e = sp.Symbol("eps", real=True, nonzero=True)
    sub = {F.delta: d, F.delta1: d1, F.delta2: d2, F.eps: e, F.n: n}
    w1sq = F.W1_SQ.subs({F.k1: F.KAPPA1, F.k2: F.KAPPA2}).subs(sub)
    w2sq = F.W2_SQ.subs({F.k1: F.KAPPA1, F.k2: F.KAPPA2}).subs(sub)
    lam = F.LAMBDA_OF_DELTA.subs(sub)
    lamn_eps = (lam_sym ** n_sym * eps_sym).subs({lam_sym: lam, n_sym: n, eps_sym: e})
    outs = [lam, lamn_eps, F.KAPPA1.subs(sub), F.KAPPA2.subs(sub), w1sq, w2sq, F.G1.subs(sub), F.G2.subs(sub)]
    temps, res, ops = cse_pairs(outs, [f"out[{k}]" for k in range(8)])
    fix = lambda t: t.replace("delta1", "d1").replace("delta2", "d2")
    return [(a, fix(b)) for a, b in temps], [(a, fix(b)) for a, b in res], ops


@lru_cache(maxsize=None)
def motion_pairs(n: int):
    """(37) for fixed n, U = lambda L (I - u p^T/(lambda^n eps)), t = U u, as
    (temporaries, outputs, ops): inputs L[k], u[k], p[k], lam,
    lamn_eps, outputs U[k] then t[k], in C syntax."""
    Ls = sp.Matrix(n, n, lambda r, c: sp.Symbol(f"L[{r * n + c}]"))
    us = sp.Matrix(n, 1, lambda r, c: sp.Symbol(f"u[{r}]"))
    ps = sp.Matrix(n, 1, lambda r, c: sp.Symbol(f"p[{r}]"))
    lam, lne = sp.symbols("lam lamn_eps")
    expr = F.U_FORMULA.subs({n_sym: n})
    U = expr.subs({lam_sym ** n * eps_sym: lne}).subs({Lsym: Ls, u_sym: us, p_sym: ps, lam_sym: lam})
    U = sp.Matrix(sp.ImmutableMatrix(U.doit()).subs(lam ** n * eps_sym, lne))
    Ulist = [U[r, c] for r in range(n) for c in range(n)]
    tlist = [sum(U[r, c] * us[c] for c in range(n)) for r in range(n)]
    names = [f"U[{k}]" for k in range(n * n)] + [f"t[{k}]" for k in range(n)]
    return cse_pairs(Ulist + tlist, names)


def rename(expr: str, names: dict) -> str:
    """expr with the names (and subscripted names such as L[3]) of the
    mapping replaced, as whole words; the operations are untouched."""
    return re.sub(r"\b[A-Za-z_][A-Za-z_0-9]*(\[\d+\])?", lambda m: names.get(m.group(0), m.group(0)), expr)


def statements(pairs, names: dict, prefix: str) -> list:
    """IR Lets of (temporaries, outputs, ops) of scalar_pairs or motion_pairs:
    the block's inputs and outputs renamed by names (e.g. "L[3]" -> "L_3",
    "out[0]" -> "sc0"), its temporaries prefixed."""
    temps, outs, _ = pairs
    names = dict(names, **{t: prefix + t for t, _ in temps})
    return [Let(names[t], rename(e, names)) for t, e in temps] + [Let(names[o], rename(e, names)) for o, e in outs]


def ops(n: int) -> str:
    """The operation counts of the two blocks (SymPy count_ops after CSE), for the headers."""
    return f"block (21)(31)(33)(49) {scalar_pairs(n)[2]}, block (37) {motion_pairs(n)[2]}"
