"""``snmotion codegen``: C99 solvers of problem (1) for fixed n, generated
from the registered SymPy expressions of derive/.

What is generated from SymPy (with common subexpressions eliminated across
all outputs of a block, integer powers expanded by SymPy's C printer):

* block (21)/(31)/(33)/(49): from delta, delta_1, delta_2, eps to lambda,
  lambda^n eps, kappa_1, kappa_2, w_1^2, w_2^2, g_1, g_2
  (derive.translation.KAPPA1/KAPPA2/G1/G2, derive.classification.W1_SQ/W2_SQ,
  LAMBDA_OF_DELTA);
* block (37): U = lambda L (I - u p^T / (lambda^n eps)) and t = U u for
  symbolic L, u, p (derive.classification.U_FORMULA).

The linear-algebra kernels the method needs (solves by LU with partial pivoting, which also give
every minor's determinant by Cramer's rule, one-sided Jacobi SVD for (15)) are emitted from the
fixed-size templates below, with the loop bounds fixed by n.

The output is deterministic: no timestamps, no hash-ordered iteration; the
header names the SymPy version, because a different version may print a
different (equally correct) expression.
"""
from __future__ import annotations

import argparse
import os
import re
import sys

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter

from .codegen_v2 import pair_code
from . import classification as C
from . import translation as T
from .reformulation import L as Lsym, eps as eps_sym, lam as lam_sym, n as n_sym, p as p_sym, u as u_sym

DEFAULT_OUT = "generated"

TOLERANCES = {
    "SNM_TOL_GP": ("1e-8", "general position: every n x n minor of x and of y must have "
                           "|det| / prod |columns| (Hadamard ratio h, scale-free) above this; "
                           "closer to degenerate, float64 leaves fewer than about 7 digits"),
    "SNM_TOL_EQ": ("1e-10", "equal singular values (cases III, pure rotation, "
                            "the multiplicity (19)): relative difference at most "
                            "tol_eq = max(SNM_TOL_EQ, 64 DBL_EPSILON / h_min), widened by the "
                            "smallest Hadamard ratio h_min because L inherits the data's conditioning"),
    "SNM_TOL_KAPPA": ("64", "kappa = 1 (cases I, II): |kappa - 1| <= tol_kappa = SNM_TOL_KAPPA "
                             "DBL_EPSILON / h_min, with no floor: inside it the two case VI solutions "
                             "lie about sqrt(|kappa - 1|) apart and the one reported is that far from "
                             "each, so the band is kept at kappa's rounding level (case I/II data "
                             "rounded to float64 showed at most 9.3 DBL_EPSILON / h_min)"),
    "SNM_TOL_DEPTH": ("1e-12", "a depth counts as positive when p^T x_i > tol |p| |x_i|"),
    "SNM_TOL_RES": ("1e-8", "a candidate is rejected when a residual of (1) exceeds "
                             "max(SNM_TOL_RES, 100 tol_eq) (relative); it only guards against "
                             "non-solutions, the accuracy is measured by snmotion check"),
}


def _expanded_pow(printer, expr):
    """Small integer powers as products, x**-1 as a division; None otherwise."""
    b, e = expr.base, expr.exp
    if e.is_Integer and 1 < abs(int(e)) <= 8:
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


class _PyPrinter(PythonCodePrinter):
    """Python printer (for numpy arrays) that expands small integer powers."""

    def _print_Pow(self, expr, rational=False):
        return _expanded_pow(self, expr) or super()._print_Pow(expr, rational=rational)


def _py(expr) -> str:
    return _PyPrinter().doprint(expr)


def _to_py(code: str, n: int) -> str:
    """Statements of _cse_block -> numpy statements over a leading batch axis;
    matrix elements X[r, c] of the n x n L or the n x 1 u, p become flat
    (row-major) columns, as in C."""
    code = code.replace("const double ", "").replace(";", "")
    code = re.sub(r"\b(L|u|p)\[(\d+), (\d+)\]",
                  lambda m: f"{m.group(1)}[:, {int(m.group(2)) * (n if m.group(1) == 'L' else 1) + int(m.group(3))}]",
                  code)
    return re.sub(r"\b(L|u|p|U|t|out)\[(\d+)\]", r"\1[:, \2]", code)


def _ops(exprs) -> int:
    return int(sum(sp.count_ops(e) for e in exprs))


def _cse_block(outputs, names, indent="    ", lang="c", n=0):
    """C statements for the outputs (a list of SymPy expressions), with
    common subexpressions shared across all of them.  Returns (code, ops)."""
    syms = sp.numbered_symbols("x", start=0)
    repl, reduced = sp.cse(outputs, symbols=syms, optimizations="basic", order="canonical")
    lines = []
    pr = _c if lang == "c" else _py
    decl = "const double " if lang == "c" else ""
    for s, e in repl:
        lines.append(f"{indent}{decl}{s} = {pr(e)};")
    for name, e in zip(names, reduced):
        lines.append(f"{indent}{name} = {pr(e)};")
    code = "\n".join(lines)
    if lang == "python":
        code = _to_py(code, n)
    return code, _ops([e for _, e in repl] + list(reduced))


def scalar_block(n: int, lang: str = "c"):
    """(21), (31), (33), (49) for fixed n, from the registered expressions."""
    d, d1, d2 = sp.symbols("delta delta1 delta2", positive=True)
    e = sp.Symbol("eps", real=True, nonzero=True)
    sub = {T.delta: d, T.delta1: d1, T.delta2: d2, T.eps: e, T.n: n}
    k1 = T.KAPPA1.subs(sub)
    k2 = T.KAPPA2.subs(sub)
    w1sq = C.W1_SQ.subs({T.k1: T.KAPPA1, T.k2: T.KAPPA2}).subs(sub)
    w2sq = C.W2_SQ.subs({T.k1: T.KAPPA1, T.k2: T.KAPPA2}).subs(sub)
    g1 = T.G1.subs(sub)
    g2 = T.G2.subs(sub)
    lam = C.LAMBDA_OF_DELTA.subs(sub)
    lamn_eps = (lam_sym ** n_sym * eps_sym).subs({lam_sym: lam, n_sym: n, eps_sym: e})
    outs = [lam, lamn_eps, k1, k2, w1sq, w2sq, g1, g2]
    names = ["out[0]", "out[1]", "out[2]", "out[3]", "out[4]", "out[5]", "out[6]", "out[7]"]
    code, ops = _cse_block(outs, names, lang=lang, n=n)
    code = code.replace("delta1", "d1").replace("delta2", "d2")
    return code, ops


def motion_block(n: int, lang: str = "c"):
    """(37) for fixed n: U = lambda L (I - u p^T/(lambda^n eps)), t = U u."""
    Ls = sp.Matrix(n, n, lambda r, c: sp.Symbol(f"L[{r * n + c}]"))
    us = sp.Matrix(n, 1, lambda r, c: sp.Symbol(f"u[{r}]"))
    ps = sp.Matrix(n, 1, lambda r, c: sp.Symbol(f"p[{r}]"))
    lam, lne = sp.symbols("lam lamn_eps")
    expr = C.U_FORMULA.subs({n_sym: n})
    U = expr.subs({lam_sym ** n * eps_sym: lne}).subs({Lsym: Ls, u_sym: us, p_sym: ps, lam_sym: lam})
    U = sp.Matrix(sp.ImmutableMatrix(U.doit()).subs(lam ** n * eps_sym, lne))
    Ulist = [U[r, c] for r in range(n) for c in range(n)]
    tlist = [sum(U[r, c] * us[c] for c in range(n)) for r in range(n)]
    names = [f"U[{k}]" for k in range(n * n)] + [f"t[{k}]" for k in range(n)]
    code, ops = _cse_block(Ulist + tlist, names, lang=lang, n=n)
    return code, ops


def _sum(terms):
    return " + ".join(terms)


def _pt(r, m="m"):
    """Index of coordinate r of point i in an N x m row-major array (stride m)."""
    return f"{r} * {m} + i" if r > 1 else (f"{m} + i" if r == 1 else "i")


def _orth_exprs(n):
    """The entries of U^T U - I on and above the diagonal, as C expressions (abs not taken)."""
    return [_sum(f"U[{k * n + r}] * U[{k * n + c}]" for k in range(n)) + (" - 1.0" if r == c else "")
            for r in range(n) for c in range(r, n)]


def accept_code(n: int) -> str:
    """C for accept(): (40) and every condition of (1) for one candidate,
    unrolled over the coordinates (the loop over the m points stays)."""
    N = range(n)
    pt = _pt
    L = []
    w = L.append
    w("/* 2^e for -1022 <= e <= 1023 (from its bits: no libm call) */")
    w("static double pow2i(int e)")
    w("{")
    w("    const uint64_t b = (uint64_t)(e + 1023) << 52;")
    w("    double d;")
    w("    memcpy(&d, &b, sizeof d);")
    w("    return d;")
    w("}")
    w("")
    w("/* v 2^e, as ldexp (exact unless the result leaves the normal range) */")
    w("static double times_pow2(double v, int e)")
    w("{")
    w("    return e >= -1022 && e <= 1023 ? v * pow2i(e) : ldexp(v, e);")
    w("}")
    w("")
    w("/* w scaled exactly by 2^-e to a largest entry in [1/2, 1); returns e (0 for a")
    w(" * zero vector, which stays zero) */")
    w("static int scale_point(double w[N])")
    w("{")
    w("    double mx = 0.0;")
    w("    int r, e = 0;")
    w("    uint64_t b;")
    w("    for (r = 0; r < N; ++r) mx = fabs(w[r]) > mx ? fabs(w[r]) : mx;")
    w("    memcpy(&b, &mx, sizeof b);")
    w("    if ((b >> 52) >= 1 && (b >> 52) <= 2044) {   /* normal, 2^-e too: one multiplication */")
    w("        const double f = pow2i(1022 - (int)(b >> 52));")
    w("        e = (int)(b >> 52) - 1022;")
    w("        for (r = 0; r < N; ++r) w[r] *= f;")
    w("    } else if (mx > 0.0 && mx < HUGE_VAL) {   /* subnormal or near overflow; a zero vector stays zero */")
    w("        (void)frexp(mx, &e);")
    w("        for (r = 0; r < N; ++r) w[r] = ldexp(w[r], -e);")
    w("    }")
    w("    return e;")
    w("}")
    w("")
    w("/* Point i of v (N x m, stride m) into w, scaled exactly by 2^-e when |v_i|^2 is not")
    w(" * SNM_MODERATE (returns e, else 0): the tests below are scale-free, and a depth")
    w(" * computed from w is 2^e times that of v_i.  Lets snm_decompose take directions")
    w(" * of any finite length (snm_solve has rescaled its columns already). */")
    w("static int load_point(const double *v, int m, int i, double w[N])")
    w("{")
    w("    " + " ".join(f"w[{r}] = v[{pt(r)}];" for r in N))
    w(f"    {{ const double s = {_sum(f'w[{r}] * w[{r}]' for r in N)};")
    w("      return SNM_MODERATE(s) ? 0 : scale_point(w); }")
    w("}")
    w("")
    for careful in (False, True):
        sfx = "_careful" if careful else ""
        if careful:
            w("/* The same checks for points of any length: each x_i, y_i whose squared length")
            w(" * is not SNM_MODERATE is scaled exactly (scale_point) and its depths back. */")
        else:
            w("/* (40): p^T x_i > tol |p| |x_i| for every point (squared, no sqrt) */")
        w(f"static int depths_ok{sfx}(const double *x, int m, const double p[N])")
        w("{")
        w(f"    const double dt2 = SNM_TOL_DEPTH * SNM_TOL_DEPTH * ({_sum(f'p[{r}] * p[{r}]' for r in N)});")
        w("    int i;")
        w("    for (i = 0; i < m; ++i) {")
        w("        double xi[N], px, nx;")
        w("        " + " ".join(f"xi[{r}] = x[{pt(r)}];" for r in N))
        w(f"        nx = {_sum(f'xi[{r}] * xi[{r}]' for r in N)};")
        if careful:
            w("        if (!SNM_MODERATE(nx)) {")
            w("            (void)scale_point(xi);")
            w(f"            nx = {_sum(f'xi[{r}] * xi[{r}]' for r in N)};")
            w("        }")
        w(f"        px = {_sum(f'p[{r}] * xi[{r}]' for r in N)};")
        w("        if (!(px > 0.0 && px * px > dt2 * nx)) return 0;")
        w("    }")
        w("    return 1;")
        w("}")
        w("")
    for careful in (False, True):
        sfx = "_careful" if careful else ""
        if not careful:
            w("/* Every condition of (1) but (40), which the caller has checked (depths_ok);")
            w(" * 1 if (U, t, p) is a solution, with its depths and residual in *s.")
            w(" * x, y: N x m row-major (stride m).  y == NULL")
            w(" * (the map entry point without y): y_i is taken as Lm x_i.  from_map: the")
            w(" * candidate comes from a given map, so y_i only has to see a positive depth")
            w(" * b_i (no residual against y_i, which may be noisy); the depths of the first")
            w(" * min(m, M) points are stored.  Unrolled over the coordinates. */")
        else:
            w("/* accept() for points of any length (see depths_ok_careful) */")
        w(f"static int accept{sfx}(const double *x, const double *y, int m, const double *Lm, int from_map,")
        w(f"                  const double U[N * N], const double t[N], const double p[N], double tol_eq,")
        w(f"                  snm_solution_n{n} *s)")
        w("{")
        w("    const double tol = 100.0 * tol_eq > SNM_TOL_RES ? 100.0 * tol_eq : SNM_TOL_RES;")
        w("    double res2 = 0.0, worst = 0.0, g, fin = 0.0;   /* res2: the worst residual of (1), squared */")
        w("    int i;")
        w("    for (i = 0; i < m; ++i) {")
        if careful:
            w("        double xi[N], yv[N];")
            w("        const int ex = load_point(x, m, i, xi), ey = y ? load_point(y, m, i, yv) : ex;")
            w("        const double " + ", ".join(f"x{r} = xi[{r}]" for r in N) + ";")
        else:
            w("        const double " + ", ".join(f"x{r} = x[{pt(r)}]" for r in N) + ";")
        w(f"        const double px = {_sum(f'p[{r}] * x{r}' for r in N)};")
        w("        double a, b, yy, yi, " + ", ".join(f"q{r}, y{r}" for r in N) + ";")
        w("        a = 1.0 / px;")
        for r in N:
            w(f"        q{r} = t[{r}] + a * ({_sum(f'U[{r * n + c}] * x{c}' for c in N)});")
        w("        if (y) {")
        w("            " + " ".join((f"y{r} = yv[{r}];" if careful else f"y{r} = y[{pt(r)}];") for r in N))
        w("        } else {")
        for r in N:
            w(f"            y{r} = {_sum(f'Lm[{r * n + c}] * x{c}' for c in N)};")
        w("        }")
        w(f"        yy = {_sum(f'y{r} * y{r}' for r in N)};")
        w(f"        yi = {_sum(f'y{r} * q{r}' for r in N)};")
        w("        b = yi / yy;")
        w("        if (!(b > 0.0)) return 0;")
        w("        if (!from_map) {   /* |U a_i x_i + t - b_i y_i| / max(1, |U a_i x_i + t|) */")
        w("            const double " + ", ".join(f"e{r} = q{r} - b * y{r}" for r in N) + ";")
        w(f"            const double ee = {_sum(f'e{r} * e{r}' for r in N)}, sz = {_sum(f'q{r} * q{r}' for r in N)};")
        w("            const double rr = ee / (sz > 1.0 ? sz : 1.0);")
        w("            res2 = rr > res2 ? rr : res2;   /* no branch; a NaN is caught by fin */")
        w("            fin += rr * 0.0;")
        w("        }")
        if careful:
            w("        if (ex | ey) {   /* depths of the scaled point back to the given one */")
            w("            a = ldexp(a, -ex);")
            w("            b = ldexp(b, -ey);")
            w("            if (!(a > 0.0 && b > 0.0 && a < HUGE_VAL && b < HUGE_VAL)) return 0;   /* not representable */")
            w("        }")
        w("        if (i < M) {")
        w("            s->alpha[i] = a;")
        w("            s->beta[i] = b;")
        w("            fin += a * 0.0 + b * 0.0;")
        w("        }")
        w("    }")
        w("    for (i = m; i < M; ++i) s->alpha[i] = s->beta[i] = 0.0;")
        w("    /* U^T U = I */")
        for e in _orth_exprs(n):
            w(f"    g = fabs({e});")
            w("    if (!(g <= worst)) worst = g;")
        w("    res2 = sqrt(res2);")
        w("    worst = res2 > worst ? res2 : worst;")
        w("    if (!(worst <= tol)) return 0;   /* also rejects NaN */")
        w(f"    fin += {_sum(f'U[{k}] * 0.0' for k in range(n * n))};")
        w(f"    fin += {_sum(f't[{k}] * 0.0 + p[{k}] * 0.0' for k in N)};")
        w("    if (fin != 0.0) return 0;       /* NaN iff a value is not finite */")
        w("    s->residual = worst;")
        w("    memcpy(s->U, U, sizeof s->U);")
        w("    memcpy(s->t, t, sizeof s->t);")
        w("    memcpy(s->p, p, sizeof s->p);")
        w("    return 1;")
        w("}")
    pt_m = lambda r: _pt(r, "M")
    w("")
    w("typedef struct {")
    w("    double px[M], U[N * N], t[N];")
    w("} snm_cstate;")
    w("")
    w("/* solve_candidate's first phase: (40) with px[i] = p^T x_i, then (37) */")
    w("static int cand_depths(const double x[N * M], const double nx[M], const double L[N * N], double lam,")
    w("                       double lamn_eps, const double u[N], const double p[N], snm_cstate *cs)")
    w("{")
    w(f"    const double dt2 = SNM_TOL_DEPTH * SNM_TOL_DEPTH * ({_sum(f'p[{r}] * p[{r}]' for r in N)});")
    w("    double *px = cs->px;")
    w("    int i;")
    w(f"    for (i = 0; i < M; ++i) px[i] = {_sum(f'p[{r}] * x[{pt_m(r)}]' for r in N)};")
    w("    /* (40): p^T x_i > tol |p| |x_i| (> 0 follows: dt2 nx >= 0); false for NaN */")
    w("    for (i = 0; i < M; ++i) if (!(px[i] * fabs(px[i]) > dt2 * nx[i])) return 0;")
    w("    motion(L, lam, lamn_eps, u, p, cs->U, cs->t);")
    w("    return 1;")
    w("}")
    w("")
    w("/* the second phase: every condition of (1) for (U, t, p) of cand_depths */")
    w("static int cand_check(const double x[N * M], const double y[N * M], const double iyy[M], const double p[N],")
    w(f"                      double tol, const snm_cstate *cs, snm_solution_n{n} *s)")
    w("{")
    w("    const double tol2 = tol * tol, *px = cs->px, *U = cs->U, *t = cs->t;")
    w("    double a[M], b[M], ee[M], sz[M], res2 = 0.0, g, w;")
    w("    int i;")
    w("    for (i = 0; i < M; ++i) {   /* q = U a_i x_i + t, b_i = y_i^T q / |y_i|^2, e = q - b_i y_i */")
    w("        const double " + ", ".join(f"x{r} = x[{pt_m(r)}]" for r in N) + ";")
    w("        const double " + ", ".join(f"y{r} = y[{pt_m(r)}]" for r in N) + ";")
    w("        const double ai = 1.0 / px[i];")
    for r in N:
        w(f"        const double q{r} = t[{r}] + ai * ({_sum(f'U[{r * n + c}] * x{c}' for c in N)});")
    w(f"        const double bi = ({_sum(f'y{r} * q{r}' for r in N)}) * iyy[i];")
    w("        const double " + ", ".join(f"e{r} = q{r} - bi * y{r}" for r in N) + ";")
    w("        a[i] = ai;")
    w("        b[i] = bi;")
    w(f"        ee[i] = {_sum(f'e{r} * e{r}' for r in N)};")
    w(f"        sz[i] = {_sum(f'q{r} * q{r}' for r in N)};")
    w("    }")
    w("    for (i = 0; i < M; ++i) {   /* |e| / max(1, |q|); a non-finite a, b, t or q makes rr NaN or infinite */")
    w("        const double rr = ee[i] / (sz[i] > 1.0 ? sz[i] : 1.0);")
    w("        if (!(b[i] > 0.0) || !(rr <= tol2)) return 0;")
    w("        res2 = rr > res2 ? rr : res2;")
    w("    }")
    w("    /* U^T U = I (a non-finite entry of U makes its column's g NaN or infinite) */")
    w("    w = sqrt(res2);")
    for e in _orth_exprs(n):
        w(f"    g = fabs({e});")
        w("    if (!(g <= tol)) return 0;")
        w("    w = g > w ? g : w;")
    w("    memcpy(s->U, U, sizeof s->U);")
    w("    memcpy(s->t, t, sizeof s->t);")
    w("    memcpy(s->p, p, sizeof s->p);")
    w("    memcpy(s->alpha, a, sizeof a);")
    w("    memcpy(s->beta, b, sizeof b);")
    w("    s->residual = w;")
    w("    return 1;")
    w("}")
    w("")
    w("/* The solve path (m = M, y given, not from a map): (40), (37) and every")
    w(" * condition of (1) for the candidate (u, p), as depths_ok, motion and accept")
    w(" * do, with nx[i] = |x_i|^2 and iyy[i] = 1 / |y_i|^2 from the front; 1 and *s")
    w(" * filled if it is a solution.  The loops over the points run along the rows")
    w(" * of x and y; cand_check's main one has no branch (a compiler may vectorise it). */")
    w("static int solve_candidate(const double x[N * M], const double y[N * M], const double nx[M],")
    w("                           const double iyy[M], const double L[N * N], double lam, double lamn_eps,")
    w(f"                           const double u[N], const double p[N], double tol, snm_solution_n{n} *s)")
    w("{")
    w("    snm_cstate cs;")
    w("    return cand_depths(x, nx, L, lam, lamn_eps, u, p, &cs) && cand_check(x, y, iyy, p, tol, &cs, s);")
    w("}")
    return "\n".join(L) + "\n"


ORTH_N3 = 'fabs(V[0] * V[2] + V[3] * V[5] + V[6] * V[8]) + fabs(V[0] * V[0] + V[3] * V[3] + V[6] * V[6] - 1.0) + fabs(V[2] * V[2] + V[5] * V[5] + V[8] * V[8] - 1.0)'


def jacobi_code(n: int) -> str:
    """C for svd_jacobi() (15): the one-sided Jacobi iteration with its inner
    loops over the n coordinates unrolled (the loops over sweeps and column
    pairs stay).  n = 3 starts from start_n3(), n >= 4 from the identity."""
    R = range(n)
    L = []
    w = L.append
    if n == 3:
        w("/* After start_n3, the rotations of a sweep are as a rule all tiny (|tan| < 1e-9):")
        w(" * then they are applied at once to first order, V (I + T) with T skew of the")
        w(" * tangents g / (b - a) (dropped: O(tan^2) < 1e-18, below rounding), which ends")
        w(" * the iteration as the stopping rule of the sweeps in svd_jacobi would.  1 if so")
        w(" * (V, sigma set), else 0 with A = L V for the sweeps.  The start must be")
        w(" * orthonormal to rounding (columns 0 and 2; column 1 is their cross product):")
        w(" * the sweeps keep V's departure from orthonormality, so else V = I. */")
        w("SNM_INLINE int oneshot_n3(const double L[N * N], double V[N * N], double A[N * N], double sigma[N])")
        w("{")
        w("    int r;")
        w(f"    if (!({ORTH_N3} < SNM_ORTH)) {{")
        w("        V[0] = V[4] = V[8] = 1.0;")
        w("        V[1] = V[2] = V[3] = V[5] = V[6] = V[7] = 0.0;")
        w("    }")
        w("    for (r = 0; r < N; ++r) {   /* A = L V */")
        for k in R:
            w(f"        A[r * N + {k}] = {_sum(f'L[r * N + {c}] * V[{c * n + k}]' for c in R)};")
        w("    }")
        w("    {")
        for i, j in ((0, 1), (0, 2), (1, 2)):
            w(f"        const double g{i}{j} = {_sum(f'A[{r * n + i}] * A[{r * n + j}]' for r in R)};")
        for i in R:
            w(f"        const double a{i} = {_sum(f'A[{r * n + i}] * A[{r * n + i}]' for r in R)};")
        w("        if (fabs(g01) < 1e-9 * fabs(a1 - a0) && fabs(g02) < 1e-9 * fabs(a2 - a0) &&")
        w("            fabs(g12) < 1e-9 * fabs(a2 - a1)) {")
        w("            const double t01 = g01 / (a1 - a0), t02 = g02 / (a2 - a0), t12 = g12 / (a2 - a1);")
        for r in R:
            b0, b1, b2 = (f"V[{r * n + c}]" for c in R)
            w(f"            {{ const double s0 = {b0}, s1 = {b1}, s2 = {b2};")
            w(f"              {b0} = s0 - t01 * s1 - t02 * s2; {b1} = s1 + t01 * s0 - t12 * s2; "
              f"{b2} = s2 + t02 * s0 + t12 * s1; }}")
        w("            /* sigma^2 = |column of A (I + T)|^2 without forming it: the rotation of")
        w("             * columns i < j by tan = g / (b - a) moves g tan = g^2 / (b - a) from")
        w("             * column i to column j (error O(tan^2) of that, below rounding) */")
        w("            sigma[0] = sqrt(a0 - t01 * g01 - t02 * g02);")
        w("            sigma[1] = sqrt(a1 + t01 * g01 - t12 * g12);")
        w("            sigma[2] = sqrt(a2 + t02 * g02 + t12 * g12);")
        w("            return 1;")
        w("        }")
        w("    }")
        w("    return 0;")
        w("}")
        w("")
        w("/* sort by sigma, ascending, moving V's columns along: compare-swap (0, 1), (1, 2), (0, 1) */")
        w("SNM_INLINE void sort3(double sigma[N], double V[N * N])")
        w("{")
        for i, j in ((0, 1), (1, 2), (0, 1)):
            w(f"    if (sigma[{j}] < sigma[{i}]) {{")
            w(f"        double s = sigma[{i}]; sigma[{i}] = sigma[{j}]; sigma[{j}] = s;")
            for r in R:
                w(f"        s = V[{r * n + i}]; V[{r * n + i}] = V[{r * n + j}]; V[{r * n + j}] = s;")
            w("    }")
        w("}")
        w("")
    w("/* the sweeps on A = L V (V the start), then sigma = the column norms of A */")
    w("static void jacobi_sweeps(double A[N * N], double V[N * N], double sigma[N])")
    w("{")
    w("    int sweep, i, j;")
    w("    for (sweep = 0; sweep < 60; ++sweep) {")
    w("        int rotated = 0;")
    w("        double maxtt = 0.0;")
    w("        for (i = 0; i < N - 1; ++i)")
    w("            for (j = i + 1; j < N; ++j) {")
    w(f"                const double a = {_sum(f'A[{r * n} + i] * A[{r * n} + i]' for r in R)};")
    w(f"                const double b = {_sum(f'A[{r * n} + j] * A[{r * n} + j]' for r in R)};")
    w(f"                const double g = {_sum(f'A[{r * n} + i] * A[{r * n} + j]' for r in R)};")
    w("                double zeta, tt, cs, sn, s0, s1;")
    w("                if (g * g <= 1.6e-31 * a * b) continue;      /* |g| <= 4e-16 sqrt(a b) */")
    w("                rotated = 1;")
    w("                if (fabs(g) < 1e-9 * fabs(b - a)) {   /* |tan| < 1e-9: tan = g / (b - a) (1 + O(tan^2)), cos = 1 */")
    w("                    tt = g / (b - a);")
    w("                    cs = 1.0;")
    w("                    sn = tt;")
    w("                } else {")
    w("                    zeta = (b - a) / (2.0 * g);")
    w("                    tt = (zeta >= 0.0 ? 1.0 : -1.0) / (fabs(zeta) + sqrt(1.0 + zeta * zeta));")
    w("                    cs = 1.0 / sqrt(1.0 + tt * tt);")
    w("                    sn = cs * tt;")
    w("                }")
    w("                if (fabs(tt) > maxtt) maxtt = fabs(tt);")
    for M_ in ("A", "V"):
        for r in R:
            w(f"                s0 = {M_}[{r * n} + i]; s1 = {M_}[{r * n} + j]; "
              f"{M_}[{r * n} + i] = cs * s0 - sn * s1; {M_}[{r * n} + j] = sn * s0 + cs * s1;")
    w("            }")
    w("        /* convergence is quadratic: after a sweep whose rotations all had")
    w("         * |tan| < 1e-8 the next one would rotate by about 1e-16 */")
    w("        if (!rotated || maxtt < 1e-8) break;")
    w("    }")
    for k in R:
        w(f"    sigma[{k}] = sqrt({_sum(f'A[{r * n + k}] * A[{r * n + k}]' for r in R)});")
    w("}")
    w("")
    w("static void svd_jacobi(const double L[N * N], double sigma[N], double V[N * N])")
    w("{")
    w("    double A[N * N];")
    if n == 3:
        w("    start_n3(L, V);")
        w("    if (!oneshot_n3(L, V, A, sigma)) jacobi_sweeps(A, V, sigma);")
        w("    sort3(sigma, V);")
        w("}")
        return "\n".join(L) + "\n"
    w("    int i, j, r;")
    w("    memcpy(A, L, sizeof A);")
    w("    for (r = 0; r < N * N; ++r) V[r] = 0.0;")
    w("    for (r = 0; r < N; ++r) V[r * N + r] = 1.0;")
    w("    jacobi_sweeps(A, V, sigma);")
    w("    /* selection sort by sigma, ascending, moving V's columns along */")
    w("    for (i = 0; i < N - 1; ++i) {")
    w("        int best = i;")
    w("        for (j = i + 1; j < N; ++j) if (sigma[j] < sigma[best]) best = j;")
    w("        if (best != i) {")
    w("            double s = sigma[i]; sigma[i] = sigma[best]; sigma[best] = s;")
    w("            for (r = 0; r < N; ++r) { s = V[r * N + i]; V[r * N + i] = V[r * N + best]; V[r * N + best] = s; }")
    w("        }")
    w("    }")
    w("}")
    return "\n".join(L) + "\n"


def candidates_code(n: int) -> str:
    """C for the candidates of (49)-(51) in from_L(), unrolled over the n
    coordinates: wv[k] = (w_1, w_2) of candidate k; candidate ncand-1-k is
    candidate k negated, i.e. (-u, -p) with the same U, so the sign of
    p^T x_0 picks the one of each pair that can pass (40)."""
    R = range(n)
    pt = lambda r: "x[0]" if r == 0 else ("x[m]" if r == 1 else f"x[{r} * m]")
    L = []
    w = L.append
    w("    /* candidate ncand-1-k is candidate k negated in (w_1, w_2), hence (-u, -p)")
    w("     * with the same U: the sign of p^T x_0 decides which of the two can pass (40) */")
    w("    {")
    w("        int keep[2], nkeep = 0, j;")
    w("        for (k = 0; k < ncand / 2; ++k) {")
    w("            const double pa = sc[6] * wv[k][0], pb = sc[7] * wv[k][1];")
    w(f"            const double v = {_sum(f'(V[{r * n}] * pa + V[{r * n + n - 1}] * pb) * {pt(r)}' for r in R)};")
    w("            keep[nkeep] = v > 0.0 ? k : ncand - 1 - k;   /* (no branches: the sign is random) */")
    w("            nkeep += v != 0.0;")
    w("        }")
    w("        if (nkeep == 2) {   /* candidate order */")
    w("            const int k0 = keep[0], k1 = keep[1];")
    w("            keep[0] = k0 < k1 ? k0 : k1;")
    w("            keep[1] = k0 < k1 ? k1 : k0;")
    w("        }")
    w("        cd->n = nkeep;")
    w("        for (j = 0; j < nkeep; ++j) {")
    w("            const double ua = wv[keep[j]][0], ub = wv[keep[j]][1], pa = sc[6] * ua, pb = sc[7] * ub;")
    w("            /* (31), (51), (37): a = (g1 w1, g2 w2, 0..), b = (w1, w2, 0..), p = V^T a, u = V^T b */")
    for r in R:
        w(f"            cd->u[j][{r}] = V[{r * n}] * ua + V[{r * n + n - 1}] * ub; cd->p[j][{r}] = V[{r * n}] * pa + V[{r * n + n - 1}] * pb;")
    w("        }")
    w("    }")
    return "\n".join(L) + "\n"


HEADER = """/* GENERATED FILE - DO NOT EDIT.
 * {what}
 * Generated by `snmotion codegen` from derive/classification.py and
 * derive/translation.py (Svensson & Naeve 1987, equations cited below) with
 * SymPy {sympy}.  Operation counts (SymPy count_ops after CSE): {ops}.
 * Tolerances (scale-free):
{tols}
 */
"""


def _tol_comment():
    return "\n".join(f" *   {k} = {v}: {doc}" for k, (v, doc) in TOLERANCES.items())


H_TEMPLATE = """#ifndef SNM_N{n}_H
#define SNM_N{n}_H

#ifdef __cplusplus
extern "C" {{
#endif

/* Problem (1) for n = {n}: directions x, y are {n} x {m} row-major arrays
 * (x[r * {m} + i] is coordinate r of point i).  Matrices in the result are
 * {n} x {n} row-major. */

#define SNM_N{n}_MAXSOL 2

/* negative return values */
#define SNM_NULL_ARGUMENT        (-1)
#define SNM_NONFINITE_INPUT      (-2)
#define SNM_NOT_GENERAL_POSITION (-3)
#define SNM_INCONSISTENT_SIGNS   (-4)
#define SNM_MULTIPLICITY_FAILS   (-5)
#define SNM_NO_REAL_INTERSECTION (-6)
#define SNM_NO_POSITIVE_DEPTHS   (-7)
#define SNM_SINGULAR_MAP         (-8)   /* snm_decompose: L not finite-invertible (Hadamard ratio <= SNM_TOL_GP) */
#define SNM_BAD_COUNT            (-9)   /* snm_decompose: m < 1 */
#define SNM_FAMILY_MEMBER_NOT_FOUND (-10) /* a family (kase, family = 1) whose member search failed: pass your own */

/* cases */
#define SNM_CASE_NONE          0
#define SNM_CASE_PURE_ROTATION 1
#define SNM_CASE_I             2
#define SNM_CASE_II            3
#define SNM_CASE_III           4
#define SNM_CASE_VI            6

typedef struct {{
    double U[{nn}];
    double t[{n}];
    double p[{n}];
    double alpha[{m}];
    double beta[{m}];
    double residual;         /* the largest residual of (1) and of U^T U = I (relative), at most
                                max(SNM_TOL_RES, 100 tol_eq): an accuracy indicator */
}} snm_solution_n{n};

typedef struct {{
    int status;              /* the return value */
    int kase;                /* SNM_CASE_*; for SNM_NO_POSITIVE_DEPTHS the case whose candidates failed */
    int eps;                 /* epsilon of (4)-(5), or 0 */
    int family;              /* 1: kase is PURE_ROTATION or III and sol[0] is one member */
    int nsol;
    int from_map;            /* 1: from snm_decompose (depth checks only against y) */
    double L[{nn}];           /* the map of (2) with the sign rule, |det L| = 1 */
    double sigma[{n}];        /* singular values of L, ascending */
    double tol_eq;           /* the equality tolerance used (see SNM_TOL_EQ) */
    double tol_kappa;        /* the kappa = 1 tolerance used (see SNM_TOL_KAPPA) */
    snm_solution_n{n} sol[SNM_N{n}_MAXSOL];
}} snm_result_n{n};

/* Returns the number of solutions (1 or 2; 1 for a family, whose member is
 * sol[0] and family = 1), or a negative SNM_* status.  Never writes NaN or
 * infinity into a solution it returns.  Columns of any finite, non-zero
 * length are accepted (lengths far from 1 are handled by exact power-of-2
 * rescaling; a solution whose depths overflow double is dropped). */
int snm_solve_n{n}(const double x[{nm}], const double y[{nm}], snm_result_n{n} *out);

/* count problems in one call: problem k is x + k * {nm}, y + k * {nm} (the
 * layout above), its result out[k], which is bitwise what snm_solve_n{n}
 * writes for it (out[k].status is its return value).  Returns 0, or
 * SNM_NULL_ARGUMENT (a NULL pointer with count > 0), SNM_BAD_COUNT
 * (count < 0) before touching out.  {batch_note} */
int snm_solve_batch_n{n}(int count, const double *x, const double *y, snm_result_n{n} *out);

/* A member of a family result: pure rotation takes param = p (any vector with
 * p^T x_i > 0), case III param = u (non-zero, u^T x_i < 0 after
 * normalising).  Returns 1 and fills *sol, or SNM_NO_POSITIVE_DEPTHS. */
int snm_family_member_n{n}(const snm_result_n{n} *res, const double x[{nm}], const double y[{nm}],
                          const double param[{n}], snm_solution_n{n} *sol);

/* Decompose a given map: L ({n} x {n} row-major, any non-zero scale, either
 * sign), directions x ({n} x m row-major, x[r * m + i]), m >= 1, and their
 * matches y (same layout) or NULL.  y fixes the sign of L (every y_i^T L x_i
 * of one sign, else SNM_INCONSISTENT_SIGNS); without y, L is taken to map
 * x_i to positive multiples of y_i.  The result is what snm_solve_n{n} gives
 * for points with that map: the case, the solutions with every depth
 * positive on all m points (alpha, beta hold the first min(m, {m})), or a
 * negative status (also SNM_SINGULAR_MAP, SNM_BAD_COUNT,
 * SNM_FAMILY_MEMBER_NOT_FOUND).  Directions of any finite, non-zero length
 * (points far from unit length are scaled exactly by powers of 2 in the checks). */
int snm_decompose_n{n}(const double L[{nn}], const double *x, const double *y, int m, snm_result_n{n} *out);

/* A member of a family result of snm_decompose_n{n} for its m points. */
int snm_map_family_member_n{n}(const snm_result_n{n} *res, const double *x, const double *y, int m,
                              const double param[{n}], snm_solution_n{n} *sol);

#ifdef __cplusplus
}}
#endif

#endif
"""

FAST_N3 = "/* n = 3: the solve's squared lengths in (2^-60, 2^60) (else snm_solve_n3 scales the\n * columns exactly first): then every minor lies in [h 2^-90, 2^90] for a Hadamard\n * ratio h > SNM_TOL_GP, every ratio of minors in 2^(+-207), det L in [2^-970, 2^890]\n * and every partial product of it in double's normal range */\n#define SNM_FAST_LO 0x1p-60\n#define SNM_FAST_HI 0x1p60\n#define SNM_FAST(s) ((s) > SNM_FAST_LO && (s) < SNM_FAST_HI)\n/* the Jacobi start counts as orthonormal when |v_0^T v_2| + |v_0^T v_0 - 1| +\n * |v_2^T v_2 - 1| < SNM_ORTH (about 45 ulp) */\n#define SNM_ORTH 1e-14\n/* n = 3: below this smallest Hadamard ratio h the minors are refined before the\n * ratios of (2) (measured against LU solves of the same data: the triple products'\n * L is up to 18x less accurate at h ~ 0.1, 650x at h ~ 1e-5; refined, about the\n * same; above it the refinement would cost more than it gains) */\n#define SNM_H_REFINE 0.01\n"
SCALE_LU_C = '    /* L scaled exactly by 2^-k, |det| = f 2^(n k + j) (f in [1, 2), 0 <= j < n), so that\n     * |det L| is in [1, 2^n) (what the SVD sees is scale-free); det is normal here\n     * (the columns were scaled to a largest entry in [1/2, 1)) */\n    {\n        uint64_t b;\n        int kq;\n        double f;\n        memcpy(&b, &det, sizeof b);\n        kq = ((int)((b >> 52) & 0x7ff) - 1023 + N * 1100) / N - 1100;          /* floor(log2 |det| / n) */\n        f = pow2i(-kq);\n        for (k = 0; k < N * N; ++k) Z[k] *= f;\n        scale = pow(times_pow2(fabs(det), -N * kq), -1.0 / N);\n    }'
SOLVE_DOC3 = '/* Any finite data: columns whose squared lengths are not SNM_FAST (where\n * products of minors could overflow or underflow) are solved as the exactly\n * rescaled columns x_i 2^-e_i, y_i 2^-f_i, whose solutions are the same U, t,\n * p with alpha_i 2^-e_i, beta_i 2^-f_i (a solution whose depths overflow\n * double is dropped). */'
SOLVE_DOC4 = "/* Any finite data: every column is scaled exactly by a power of 2 first\n * (x_i 2^-e_i, y_i 2^-f_i, largest entry in [1/2, 1)), so that no product of\n * minors, no map and no singular value depends on the data's scales; the\n * solutions are the same U, t, p with alpha_i 2^-e_i, beta_i 2^-f_i (a\n * solution whose depths overflow double is dropped). */"
FIRST3 = '    rv = solve_core(x, y, out);\n    if (rv != SNM_RESCALE) return rv;\n'
FIRST4 = ''

C_TEMPLATE = r"""#include "snm_n{n}.h"
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>
{extra_includes}
/* The solver tests its input and its intermediates for NaN and infinity
 * (isfinite, and comparisons written to be false for NaN); -ffast-math
 * (-ffinite-math-only) lets the compiler assume neither occurs and delete
 * those tests, so that build is refused.  Code that only includes the header
 * may use any flags. */
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "snm_n{n}.c must not be compiled with -ffast-math or -ffinite-math-only: they remove its NaN and infinity checks"
#endif

#define N {n}
#define M {m}
#define SNM_TOL_GP {tol_gp}
#define SNM_TOL_EQ {tol_eq}
#define SNM_TOL_KAPPA {tol_kappa}
#define SNM_TOL_DEPTH {tol_depth}
#define SNM_TOL_RES {tol_res}
#define SNM_RESCALE (-100)   /* internal: solve_core asks snm_solve_n{n} to rescale */
/* a squared length for which products of minors and depths can neither overflow
 * nor underflow; outside, a vector is scaled exactly by a power of 2 first */
#define SNM_MODERATE(s) ((s) > 1e-75 && (s) < 1e75)
{fast_code}
/* solve A z = b for NRHS right-hand sides (b is N x NRHS row-major, overwritten by z);
 * *det (if not NULL) receives det A */
static int lu_solve(double a[N * N], double *b, int nrhs, double *det)
{{
    int k, r, c, j;
    double dd = 1.0;
    for (k = 0; k < N; ++k) {{
        int piv = k;
        double best = fabs(a[k * N + k]);
        for (r = k + 1; r < N; ++r)
            if (fabs(a[r * N + k]) > best) {{ best = fabs(a[r * N + k]); piv = r; }}
        if (best == 0.0) return 0;
        if (piv != k) {{
            dd = -dd;
            for (c = 0; c < N; ++c) {{ double s = a[k * N + c]; a[k * N + c] = a[piv * N + c]; a[piv * N + c] = s; }}
            for (j = 0; j < nrhs; ++j) {{ double s = b[k * nrhs + j]; b[k * nrhs + j] = b[piv * nrhs + j]; b[piv * nrhs + j] = s; }}
        }}
        for (r = k + 1; r < N; ++r) {{
            double f = a[r * N + k] / a[k * N + k];
            for (c = k + 1; c < N; ++c) a[r * N + c] -= f * a[k * N + c];
            for (j = 0; j < nrhs; ++j) b[r * nrhs + j] -= f * b[k * nrhs + j];
        }}
        dd *= a[k * N + k];
    }}
    if (det) *det = dd;
    for (k = N - 1; k >= 0; --k)
        for (j = 0; j < nrhs; ++j) {{
            double s = b[k * nrhs + j];
            for (c = k + 1; c < N; ++c) s -= a[k * N + c] * b[c * nrhs + j];
            b[k * nrhs + j] = s / a[k * N + k];
        }}
    return 1;
}}

{col_norm_code}{start_code}/* (15): one-sided Jacobi SVD of L: L V = W diag(sigma); V's columns are the
 * eigenvectors of L^T L = V diag(sigma^2) V^T, sorted so that sigma ascends.
 * At most 60 sweeps (each a full cycle of plane rotations); stops after a sweep
 * with no rotation or only rotations with |tan| < 1e-8. */
{jacobi_code}
/* (21), (31), (33), (49): out = lambda, lambda^n eps, kappa_1, kappa_2, w_1^2, w_2^2, g_1, g_2 */
static void closed_form_scalars(double delta, double d1, double d2, double eps, double out[8])
{{
{scalar_code}
}}

/* (37): U = lambda L (I - u p^T / (lambda^n eps)), t = U u */
static void motion(const double L[N * N], double lam, double lamn_eps, const double u[N], const double p[N],
                   double U[N * N], double t[N])
{{
{motion_code}
}}

{accept_code}
/* zero the solution slots k.. (the result never holds stale or partial solutions) */
static void clear_from(snm_result_n{n} *out, int k)
{{
    if (k <= 0) memset(out->sol, 0, sizeof out->sol);   /* constant sizes: inlined stores */
    else if (k == 1) memset(&out->sol[1], 0, sizeof out->sol[1]);
}}

static int fail(snm_result_n{n} *out, int status)
{{
    out->status = status;
    out->nsol = 0;
    clear_from(out, 0);
    return status;
}}

static int in_cone(const double *x, int m, const double q[N])
{{
    int i, r;
    double nq = 0.0;
    for (r = 0; r < N; ++r) nq += q[r] * q[r];
    if (!(nq > 0.0) || !isfinite(nq)) return 0;
    for (i = 0; i < m; ++i) {{
        double w[N], v = 0.0, nx = 0.0;
        (void)load_point(x, m, i, w);
        for (r = 0; r < N; ++r) {{ v += q[r] * w[r]; nx += w[r] * w[r]; }}
        if (!(v > 0.0 && v * v > SNM_TOL_DEPTH * SNM_TOL_DEPTH * nq * nx)) return 0;
    }}
    return 1;
}}

/* A q with q^T x_i > 0 for every i (the cone of (16)): returns 1 with such
 * a q (verified), 0 when the cone is proved empty (the first n+1 points, in
 * general position, already positively span R^n), -1 when the bounded search
 * found none (possible only for m != n+1 or points not in general position:
 * the first n+1 points' cone point, then perceptron steps from the sum of
 * the unit x_i, at most 64 (m + n) of them). */
static int cone_point(const double *x, int m, double q[N])
{{
    double X[N * N], c[N], w[N], s = 0.0;
    int i, j, r, k = 0, it;
    if (m >= M) {{
        for (r = 0; r < N; ++r) for (j = 0; j < N; ++j) X[r * N + j] = x[r * m + j];
        for (r = 0; r < N; ++r) c[r] = x[r * m + N];
        if (lu_solve(X, c, 1, NULL)) {{
            for (j = 1; j < N; ++j) if (c[j] > c[k]) k = j;
            if (!(c[k] > 0.0)) return 0;
            for (j = 0; j < N; ++j) if (j != k) s += fabs(c[j]);
            for (j = 0; j < N; ++j) w[j] = (j == k) ? (1.0 + s) / c[k] : 1.0;
            for (r = 0; r < N; ++r) for (j = 0; j < N; ++j) X[j * N + r] = x[r * m + j];
            memcpy(q, w, sizeof w);
            if (lu_solve(X, q, 1, NULL) && in_cone(x, m, q)) return 1;
            if (m == M) return -1;          /* rounding at the cone's edge */
        }}
    }}
    for (r = 0; r < N; ++r) q[r] = 0.0;
    for (i = 0; i < m; ++i) {{
        double w[N], nx = 0.0;
        (void)load_point(x, m, i, w);
        for (r = 0; r < N; ++r) nx += w[r] * w[r];
        if (!(nx > 0.0)) return -1;
        nx = sqrt(nx);
        for (r = 0; r < N; ++r) q[r] += w[r] / nx;
    }}
    for (it = 0; it < 64 * (m + N); ++it) {{
        int bad = -1;
        double nq = 0.0, nb = 0.0;
        for (r = 0; r < N; ++r) nq += q[r] * q[r];
        nq = sqrt(nq);
        double w[N];
        for (i = 0; i < m && bad < 0; ++i) {{
            double v = 0.0, nx = 0.0;
            (void)load_point(x, m, i, w);
            for (r = 0; r < N; ++r) {{ v += q[r] * w[r]; nx += w[r] * w[r]; }}
            if (!(v > 0.0 && v * v > SNM_TOL_DEPTH * SNM_TOL_DEPTH * nq * nq * nx)) bad = i;
        }}
        if (bad < 0) return nq > 0.0 ? 1 : -1;
        (void)load_point(x, m, bad, w);
        for (r = 0; r < N; ++r) nb += w[r] * w[r];
        nb = sqrt(nb);
        for (r = 0; r < N; ++r) q[r] = q[r] / (nq > 0.0 ? nq : 1.0) + w[r] / nb;
    }}
    return -1;
}}

static int member(const snm_result_n{n} *res, const double *x, const double *y, int m, const double param[N],
                  snm_solution_n{n} *sol)
{{
    double U[N * N], t[N], p[N], u[N], nu = 0.0;
    int r, c;
    if (res->kase == SNM_CASE_PURE_ROTATION) {{
        memcpy(U, res->L, sizeof U);
        for (r = 0; r < N; ++r) {{ t[r] = 0.0; p[r] = param[r]; }}
    }} else {{
        for (r = 0; r < N; ++r) nu += param[r] * param[r];
        nu = sqrt(nu);
        if (!(nu > 0.0) || !isfinite(nu)) return SNM_NO_POSITIVE_DEPTHS;
        for (r = 0; r < N; ++r) u[r] = param[r] / nu;
        for (r = 0; r < N; ++r)          /* (47): U = L (I - 2 u u^T), t = U u = -L u, p = -2u */
            for (c = 0; c < N; ++c) {{
                double s = 0.0;
                int k;
                for (k = 0; k < N; ++k) s += res->L[r * N + k] * ((k == c ? 1.0 : 0.0) - 2.0 * u[k] * u[c]);
                U[r * N + c] = s;
            }}
        for (r = 0; r < N; ++r) {{
            double s = 0.0;
            for (c = 0; c < N; ++c) s += U[r * N + c] * u[c];
            t[r] = s;
            p[r] = -2.0 * u[r];
        }}
    }}
    return depths_ok_careful(x, m, p) && accept_careful(x, y, m, res->L, res->from_map, U, t, p, res->tol_eq, sol)
           ? 1 : SNM_NO_POSITIVE_DEPTHS;
}}

int snm_family_member_n{n}(const snm_result_n{n} *res, const double x[{nm}], const double y[{nm}],
                          const double param[N], snm_solution_n{n} *sol)
{{
    if (!res || !x || !y || !param || !sol || !res->family) return SNM_NULL_ARGUMENT;
    return member(res, x, y, M, param, sol);
}}

int snm_map_family_member_n{n}(const snm_result_n{n} *res, const double *x, const double *y, int m,
                              const double param[N], snm_solution_n{n} *sol)
{{
    if (!res || !x || !param || !sol || !res->family) return SNM_NULL_ARGUMENT;
    if (m < 1) return SNM_BAD_COUNT;
    return member(res, x, y, m, param, sol);
}}

/* the candidates of (49)-(51) left for the checks: at most two, (u, p) each */
typedef struct {{
    int n;
    double u[2][N], p[2][N], lam, lamn_eps, tol_res;
}} snm_cands_n{n};

/* From the SVD of L0 = L / scale (sigma in out->sigma, V) to the candidates:
 * (16)-(51) but the candidates' checks.  0 with *cd filled, or the final
 * return value (a family, a status). */
static int decide(const double *x, const double *y, int m, snm_result_n{n} *out,
                  const double L0[N * N], double scale, const double V[N * N], snm_cands_n{n} *cd)
{{
    double sc[8], delta, d1, d2, q[N], wv[4][2];
    int k, r, ncand = 0, eps = out->eps;
    double tol_eq = out->tol_eq, tol_kappa = out->tol_kappa;
    for (k = 0; k < N; ++k) out->sigma[k] *= scale;
{scale_L_code}
    /* (16), (48): all singular values equal */
    if (out->sigma[N - 1] - out->sigma[0] <= tol_eq * out->sigma[N - 1]) {{
        out->kase = eps == 1 ? SNM_CASE_PURE_ROTATION : SNM_CASE_III;
        out->family = 1;
        k = cone_point(x, m, q);
        if (k != 1) return fail(out, k == 0 ? SNM_NO_POSITIVE_DEPTHS : SNM_FAMILY_MEMBER_NOT_FOUND);
        if (eps == -1) for (r = 0; r < N; ++r) q[r] = -q[r];
        if (member(out, x, y, m, q, &out->sol[0]) != 1) return fail(out, SNM_NO_POSITIVE_DEPTHS);
        out->nsol = 1;
        out->status = 1;
        clear_from(out, 1);
        return 1;
    }}
    /* (19): the n-2 middle singular values equal (erratum_19_which_delta) */
    if (out->sigma[N - 2] - out->sigma[1] > tol_eq * out->sigma[N - 2]) {{
        if (out->sigma[N - 3] - out->sigma[0] <= tol_eq * out->sigma[N - 3] ||
            out->sigma[N - 1] - out->sigma[2] <= tol_eq * out->sigma[N - 1])
            return fail(out, SNM_NO_REAL_INTERSECTION);
        return fail(out, SNM_MULTIPLICITY_FAILS);
    }}
{delta_code}
    d1 = out->sigma[0];
    d2 = out->sigma[N - 1];
    closed_form_scalars(delta, d1, d2, (double)eps, sc);
    cd->lam = sc[0];
    cd->lamn_eps = sc[1];
    cd->tol_res = 100.0 * tol_eq > SNM_TOL_RES ? 100.0 * tol_eq : SNM_TOL_RES;
    if (fabs(sc[2] - 1.0) <= tol_kappa) {{              /* case I (38) */
        out->kase = SNM_CASE_I;
        wv[0][0] = 1.0; wv[0][1] = 0.0; wv[1][0] = -1.0; wv[1][1] = 0.0; ncand = 2;
    }} else if (fabs(sc[3] - 1.0) <= tol_kappa) {{       /* case II */
        out->kase = SNM_CASE_II;
        wv[0][0] = 0.0; wv[0][1] = 1.0; wv[1][0] = 0.0; wv[1][1] = -1.0; ncand = 2;
    }} else {{                                               /* case VI (49), (50) */
        double w1 = sqrt(sc[4] > 0.0 ? sc[4] : 0.0), w2 = sqrt(sc[5] > 0.0 ? sc[5] : 0.0);
        out->kase = SNM_CASE_VI;
        wv[0][0] = w1; wv[0][1] = w2; wv[1][0] = w1; wv[1][1] = -w2;
        wv[2][0] = -w1; wv[2][1] = w2; wv[3][0] = -w1; wv[3][1] = -w2; ncand = 4;
    }}
{candidates_code}    return 0;
}}

/* After the candidates' checks: the solve path (pts) has checked candidate j
 * into slot j (acc[j] = 1 if it is a solution); decompose's candidates are
 * checked here, on all m points, into the next free slot.  The final status. */
static int finish(const double *x, const double *y, int m, snm_result_n{n} *out, int careful,
                  const snm_cands_n{n} *cd, const int acc[2], const double *pts)
{{
    int j;
    if (pts) {{
        if (!acc[0] && acc[1]) out->sol[0] = out->sol[1];
        out->nsol = acc[0] + acc[1];
    }} else
        for (j = 0; j < cd->n && out->nsol < SNM_N{n}_MAXSOL; ++j) {{
            double U[N * N], t[N];
            /* (40) first: p alone, before U and t */
            if (!(careful ? depths_ok_careful(x, m, cd->p[j]) : depths_ok(x, m, cd->p[j]))) continue;
            motion(out->L, cd->lam, cd->lamn_eps, cd->u[j], cd->p[j], U, t);
            if ((careful ? accept_careful : accept)(x, y, m, out->L, out->from_map, U, t, cd->p[j], out->tol_eq,
                                                    &out->sol[out->nsol]))
                out->nsol++;
        }}
    if (out->nsol == 0) return fail(out, SNM_NO_POSITIVE_DEPTHS);
    out->status = out->nsol;
    clear_from(out, out->nsol);
    return out->nsol;
}}

/* From the map L = L0 scale (|det L| = 1, L x_i a positive multiple of y_i) on:
 * (15) to (51).  out->eps, tol_eq, tol_kappa, from_map are set.  careful: some
 * x_i or y_i has a squared length that is not SNM_MODERATE (decompose only;
 * solve rescales its columns), so the depth checks scale such points exactly.
 * pts (solve only, m = M): |x_i|^2 in pts[0..M-1], 1 / |y_i|^2 in pts[M..2M-1]. */
static int from_L(const double *x, const double *y, int m, snm_result_n{n} *out,
                  const double L0[N * N], double scale, int careful, const double *pts)
{{
    double V[N * N];
    snm_cands_n{n} cd;
    int j, rv, acc[2] = {{0, 0}};
    /* (15) on L0 = L / scale, scale = |det L0|^(-1/n) > 0 (the SVD need not wait for it) */
    svd_jacobi(L0, out->sigma, V);
    rv = decide(x, y, m, out, L0, scale, V, &cd);
    if (rv != 0) return rv;
    if (pts)   /* the solve path: candidate j into slot j (no store waits for the other) */
        for (j = 0; j < cd.n; ++j)
            acc[j] = solve_candidate(x, y, pts, pts + M, out->L, cd.lam, cd.lamn_eps, cd.u[j], cd.p[j], cd.tol_res,
                                     &out->sol[j]);
    return finish(x, y, m, out, careful, &cd, acc, pts);
}}

{solve_code}/* Scale each column of v (N x M) by a power of 2 (exact: directions and all
 * digits are kept) to a largest entry in [1/2, 1): vs = v 2^-e_i.  0 if a
 * column is zero. */
static int rescale(const double *v, double *vs, int e[M])
{{
    int i, r;
    for (i = 0; i < M; ++i) {{
        double w[N], s = 0.0;
        for (r = 0; r < N; ++r) w[r] = v[r * M + i];
        e[i] = scale_point(w);
        for (r = 0; r < N; ++r) {{ vs[r * M + i] = w[r]; s += w[r] * w[r]; }}
        if (s == 0.0) return 0;   /* (NaN and inf stay, solve_core reports them) */
    }}
    return 1;
}}

{solve_doc}
int snm_solve_n{n}(const double x[{nm}], const double y[{nm}], snm_result_n{n} *out)
{{
    double xs[N * M], ys[N * M];
    int ex[M], ey[M], k, i, rv;
    if (!x || !y || !out) return SNM_NULL_ARGUMENT;
{solve_first}    if (!rescale(x, xs, ex) || !rescale(y, ys, ey)) {{   /* a zero column */
        memset(out, 0, sizeof *out);
        return fail(out, SNM_NOT_GENERAL_POSITION);
    }}
    rv = solve_core(xs, ys, out);
    if (rv <= 0) return rv == SNM_RESCALE ? fail(out, SNM_NOT_GENERAL_POSITION) : rv;
    for (k = 0; k < out->nsol; ++k) {{
        snm_solution_n{n} *s = &out->sol[k];
        int finite = 1;
        for (i = 0; i < M; ++i) {{
            s->alpha[i] = times_pow2(s->alpha[i], -ex[i]);
            s->beta[i] = times_pow2(s->beta[i], -ey[i]);
            finite &= isfinite(s->alpha[i]) && isfinite(s->beta[i]) && s->alpha[i] > 0.0 && s->beta[i] > 0.0;
        }}
        if (!finite) {{
            for (i = k + 1; i < out->nsol; ++i) out->sol[i - 1] = out->sol[i];
            --out->nsol;
            clear_from(out, out->nsol);
            --k;
        }}
    }}
    if (out->nsol == 0) return fail(out, SNM_NO_POSITIVE_DEPTHS);
    out->status = out->nsol;
    return out->nsol;
}}

{batch_code}
/* The map entry point: L given (any non-zero scale, either sign), the
 * directions x_i (N x m, row-major with stride m, m >= 1) and optionally
 * their matches y_i (same layout; NULL: y_i is L x_i).  The sign of L is
 * fixed by y (every y_i^T L x_i of one sign), L is scaled to |det L| = 1,
 * eps = sgn det of the result, and (15)-(51) run as for points, with the
 * depth checks of (40) and b_i > 0 on all m points; y_i is not required to
 * be parallel to L x_i (a noisy match), only on the positive side. */
int snm_decompose_n{n}(const double Lin[N * N], const double *x, const double *y, int m, snm_result_n{n} *out)
{{
    double A[N * N], L0[N * N], det, h, prod = 1.0, s = 0.0, scale, mx = 0.0;
    int i, r, c, careful = 0;
    if (!Lin || !out) return SNM_NULL_ARGUMENT;
    memset(out, 0, sizeof *out);
    out->from_map = 1;
    if (m < 1) return fail(out, SNM_BAD_COUNT);
    if (!x) return fail(out, SNM_NULL_ARGUMENT);
    for (i = 0; i < N * N; ++i) if (!isfinite(Lin[i])) return fail(out, SNM_NONFINITE_INPUT);
    for (i = 0; i < N * m; ++i)
        if (!isfinite(x[i]) || (y && !isfinite(y[i]))) return fail(out, SNM_NONFINITE_INPUT);
    /* L0 = L 2^-e exactly, its largest entry in [1/2, 1): nothing below depends on
     * L's scale (a zero L stays zero and is singular) */
    for (i = 0; i < N * N; ++i) mx = fabs(Lin[i]) > mx ? fabs(Lin[i]) : mx;
    {{
        int e = 0;
        if (mx > 0.0) (void)frexp(mx, &e);
        for (i = 0; i < N * N; ++i) L0[i] = ldexp(Lin[i], -e);
    }}
    /* L non-singular by a scale-free margin: Hadamard ratio of its columns */
    memcpy(A, L0, sizeof A);
    for (c = 0; c < N; ++c) {{
        double nc = 0.0;
        for (r = 0; r < N; ++r) nc += L0[r * N + c] * L0[r * N + c];
        prod *= sqrt(nc);
    }}
    {{
        double z[N] = {{0}};
        if (!(prod > 0.0) || !isfinite(prod) || !lu_solve(A, z, 1, &det)) return fail(out, SNM_SINGULAR_MAP);
    }}
    h = fabs(det) / prod;
    if (!(h > SNM_TOL_GP) || !isfinite(det)) return fail(out, SNM_SINGULAR_MAP);
    /* every x_i (and y_i) non-zero; the sign of L from y */
    for (i = 0; i < m; ++i) {{
        double xi[N], yi[N], nx = 0.0, ny = 0.0, v = 0.0, nl = 0.0;
        careful |= load_point(x, m, i, xi) != 0;          /* the tests are scale-free */
        if (y) careful |= load_point(y, m, i, yi) != 0;
        for (r = 0; r < N; ++r) {{
            double w = 0.0;
            for (c = 0; c < N; ++c) w += L0[r * N + c] * xi[c];
            nx += xi[r] * xi[r];
            nl += w * w;
            if (y) {{ ny += yi[r] * yi[r]; v += yi[r] * w; }}
        }}
        if (!(nx > 0.0) || (y && !(ny > 0.0))) return fail(out, SNM_NOT_GENERAL_POSITION);
        if (y) {{
            double e = v > SNM_TOL_DEPTH * sqrt(nl * ny) ? 1.0 : (v < -SNM_TOL_DEPTH * sqrt(nl * ny) ? -1.0 : 0.0);
            if (e == 0.0 || (i > 0 && e != s)) return fail(out, SNM_INCONSISTENT_SIGNS);
            s = e;
        }}
    }}
    if (!y) s = 1.0;
    for (i = 0; i < N * N; ++i) A[i] = L0[i] * s;
    scale = pow(fabs(det), -1.0 / N);
    /* det(s L / |det L|^(1/n)) = s^n sgn det L */
    out->eps = ((N % 2 == 1 && s < 0) != (det < 0)) ? -1 : 1;
    out->tol_eq = fmax(SNM_TOL_EQ, 64.0 * DBL_EPSILON / h);
    out->tol_kappa = SNM_TOL_KAPPA * DBL_EPSILON / h;
    return from_L(x, y, m, out, A, scale, careful, NULL);
}}
"""


# Pieces of C_TEMPLATE that differ with n (substituted as they are, not
# through str.format).  n >= 4: the minors from LU solves, the Jacobi
# iteration from the identity.  n = 3: the minors as triple products of unit
# columns, the Jacobi iteration from a closed-form start.
COL_NORM_C = r"""/* |v_i|^2 of column i of v (N x M) */
static double col_norm2(const double *v, int i)
{
    double s = 0.0;
    int r;
    for (r = 0; r < N; ++r) s += v[r * M + i] * v[r * M + i];
    return s;
}

"""

SOLVE_LU_C = r"""static int solve_core(const double x[{nm}], const double y[{nm}], snm_result_n{n} *out)
{{
    double mnr[N * N], dx[M], dy[M], nx[M], ny[M], L[N * N], pts[2 * M];
    double c[N], d[N], Z[N * N], det, detx, dety, scale, tol_eq;
    int i, r, k, eps = 0;
    memset(out, 0, sizeof *out);
    for (i = 0; i < N * M; ++i)
        if (!isfinite(x[i]) || !isfinite(y[i])) return fail(out, SNM_NONFINITE_INPUT);
    /* (1), (4): all 2(n+1) minors from the two LU solves x_{{n+1}} = X c, y_{{n+1}} = Y d
     * (Cramer: det X_j^ = (-1)^(n-1-j) c_j det X for j < n, and det X_(n+1)^ = det X;
     * derive eq_4), tested by the scale-free Hadamard ratio |det| / prod |columns| */
    for (i = 0; i < M; ++i) {{
        const double sx = col_norm2(x, i), sy = col_norm2(y, i);
        /* also a zero column: the rescaling finds it */
        if (!SNM_MODERATE(sx) || !SNM_MODERATE(sy)) return SNM_RESCALE;
        nx[i] = sqrt(sx);
        ny[i] = sqrt(sy);
        pts[i] = sx;             /* for solve_candidate */
        pts[M + i] = 1.0 / sy;
    }}
    for (r = 0; r < N; ++r) for (k = 0; k < N; ++k) mnr[r * N + k] = x[r * M + k];
    for (r = 0; r < N; ++r) c[r] = x[r * M + N];
    if (!lu_solve(mnr, c, 1, &detx)) return fail(out, SNM_NOT_GENERAL_POSITION);
    for (r = 0; r < N; ++r) for (k = 0; k < N; ++k) mnr[r * N + k] = y[r * M + k];
    for (r = 0; r < N; ++r) d[r] = y[r * M + N];
    if (!lu_solve(mnr, d, 1, &dety)) return fail(out, SNM_NOT_GENERAL_POSITION);
    {{
        double px = 1.0, py = 1.0, hmin = 1.0;
        for (i = 0; i < M; ++i) {{ px *= nx[i]; py *= ny[i]; }}
        for (i = 0; i < M; ++i) {{
            double sg = (i < N && (N - 1 - i) % 2) ? -1.0 : 1.0, hx, hy;
            dx[i] = i < N ? sg * c[i] * detx : detx;
            dy[i] = i < N ? sg * d[i] * dety : dety;
            hx = fabs(dx[i]) / (px / nx[i]);
            hy = fabs(dy[i]) / (py / ny[i]);
            if (!(hx > SNM_TOL_GP) || !(hy > SNM_TOL_GP)) return fail(out, SNM_NOT_GENERAL_POSITION);
            hmin = fmin(hmin, fmin(hx, hy));
        }}
        tol_eq = fmax(SNM_TOL_EQ, 64.0 * DBL_EPSILON / hmin);
        out->tol_eq = tol_eq;
        out->tol_kappa = SNM_TOL_KAPPA * DBL_EPSILON / hmin;
    }}
    /* (5) */
    for (i = 0; i < M; ++i) {{
        int e = (dx[i] > 0.0) == (dy[i] > 0.0) ? 1 : -1;
        if (i == 0) eps = e;
        else if (e != eps) return fail(out, SNM_INCONSISTENT_SIGNS);
    }}
    out->eps = eps;
    /* (2) with the sign rule: L = Y diag(d/c) X^{{-1}}, scaled by |det|^(-1/n) > 0,
     * det(Y diag(d/c) X^{{-1}}) = det Y prod(d/c) / det X */
    det = dety / detx;
    for (k = 0; k < N; ++k) det *= d[k] / c[k];
    /* L^T = X^{{-T}} (Y diag(d/c))^T: solve X^T Z = (Y diag(d/c))^T */
    for (r = 0; r < N; ++r) for (k = 0; k < N; ++k) mnr[r * N + k] = x[k * M + r];
    for (k = 0; k < N; ++k) for (r = 0; r < N; ++r) Z[k * N + r] = y[r * M + k] * d[k] / c[k];
    if (!lu_solve(mnr, Z, N, NULL)) return fail(out, SNM_NOT_GENERAL_POSITION);
    if (!(det != 0.0) || !isfinite(det)) return fail(out, SNM_NOT_GENERAL_POSITION);
{scale_code}
    for (r = 0; r < N; ++r) for (k = 0; k < N; ++k) L[r * N + k] = Z[k * N + r];
    return from_L(x, y, M, out, L, scale, 0, pts);
}}

"""

BATCH_LOOP_C = r"""/* the batch entry point: one problem after the other */
int snm_solve_batch_n{n}(int count, const double *x, const double *y, snm_result_n{n} *out)
{{
    int k;
    if (count < 0) return SNM_BAD_COUNT;
    if (count > 0 && (!x || !y || !out)) return SNM_NULL_ARGUMENT;
    for (k = 0; k < count; ++k) (void)snm_solve_n{n}(x + (size_t)k * N * M, y + (size_t)k * N * M, out + k);
    return 0;
}}
"""


def trig_fits():
    """The start's cos(phi), sin(phi), phi = acos(r) / 3, as polynomials: with
    z = sqrt((1 + r) / 2) = cos(3 phi / 2) in [0, 1] and t = 2 z - 1,
    cos(phi) = F(t) and sin(phi) = G(t) sqrt((1 - r) / 2), where
    F(z) = cos(2/3 acos z) and G(z) = sin(2/3 acos z) / sqrt(1 - z^2) are
    analytic on [0, 1] (their nearest singularity is the branch point z = -1),
    so Chebyshev fits converge geometrically.  Fitted by mpmath at 50 digits,
    degrees 16 and 18; returns (F, max error of F, G, max error of G), the
    coefficients as float64 from t^0 up."""
    import mpmath as mp

    with mp.workdps(50):
        third2 = mp.mpf(2) / 3

        def f(t):
            return mp.cos(third2 * mp.acos((t + 1) / 2))

        def g(t):
            z = (t + 1) / 2
            return third2 if z == 1 else mp.sin(third2 * mp.acos(z)) / mp.sqrt(1 - z * z)

        pf, ef = mp.chebyfit(f, [-1, 1], 17, error=True)
        pg, eg = mp.chebyfit(g, [-1, 1], 19, error=True)
        return ([float(c) for c in reversed(pf)], float(ef), [float(c) for c in reversed(pg)], float(eg))


# Estrin's scheme for c[0] + c[1] t + ... of degree 16 (17 coefficients) or 18
# (19): (name, expression) in evaluation order, the expressions valid C and
# Python alike; "hi" has one form per degree.  The C estrin() is emitted from
# these, and estrin_eval runs the same statements.
_ESTRIN = [("t2", "t * t"), ("t4", "t2 * t2"), ("t8", "t4 * t4"),
           ("q0", "(c[0] + c[1] * t) + (c[2] + c[3] * t) * t2"), ("q1", "(c[4] + c[5] * t) + (c[6] + c[7] * t) * t2"),
           ("q2", "(c[8] + c[9] * t) + (c[10] + c[11] * t) * t2"), ("q3", "(c[12] + c[13] * t) + (c[14] + c[15] * t) * t2")]
_ESTRIN_HI = {17: "c[16]", 19: "c[16] + c[17] * t + c[18] * t2"}
_ESTRIN_OUT = "(q0 + q1 * t4) + (q2 + q3 * t4) * t8 + hi * (t8 * t8)"


def estrin_eval(c, t):
    """Python float twin of the C estrin() (the same statements, _ESTRIN), for the tests."""
    env = {"c": list(c), "t": t}
    for name, expr in _ESTRIN + [("hi", _ESTRIN_HI[len(c)])]:
        env[name] = eval(expr, {}, env)
    return eval(_ESTRIN_OUT, {}, env)


def _estrin_c() -> str:
    body = "".join(f"    const double {name} = {expr};\n" for name, expr in _ESTRIN)
    return ("/* the polynomial c[0] + c[1] t + ... of degree 16 (17 coefficients) or 18 (19), by\n"
            " * Estrin's scheme (a short dependency chain; codegen._ESTRIN) */\n"
            "static double estrin(const double *c, int ncoef, double t)\n{\n" + body +
            f"    const double hi = ncoef == 17 ? {_ESTRIN_HI[17]} : {_ESTRIN_HI[19]};\n"
            f"    return {_ESTRIN_OUT};\n}}\n")


# eigvec3's arithmetic, once: emitted into the scalar eigvec3 and (as vectors)
# into solve_pair_v's v_eigvec3, whose results must be bitwise the same
_EIGVEC3 = ["a0 = s[0] - lam, a1 = s[1], a2 = s[2], b1 = s[3] - lam, b2 = s[4], c2 = s[5] - lam",
            "u0 = a1 * b2 - a2 * b1, u1 = a2 * a1 - a0 * b2, u2 = a0 * b1 - a1 * a1",
            "v0 = a1 * c2 - a2 * b2, v1 = a2 * a2 - a0 * c2, v2 = a0 * b2 - a1 * a2",
            "w0 = b1 * c2 - b2 * b2, w1 = b2 * a2 - a1 * c2, w2 = a1 * b2 - b1 * a2",
            "nu = u0 * u0 + u1 * u1 + u2 * u2, nv = v0 * v0 + v1 * v1 + v2 * v2, nw = w0 * w0 + w1 * w1 + w2 * w2"]


def start_n3_code() -> str:
    F, ef, G, eg = trig_fits()
    tables = (f"/* cos(phi) = F(t), sin(phi) = G(t) sqrt((1 - r) / 2) for phi = acos(r) / 3,\n"
              f" * t = 2 sqrt((1 + r) / 2) - 1 (derive.codegen.trig_fits: Chebyshev fits of\n"
              f" * cos(2/3 acos z) and sin(2/3 acos z) / sqrt(1 - z^2) on z in [0, 1], mpmath,\n"
              f" * 50 digits; max error {ef:.1e} and {eg:.1e}): the start needs about 1e-13, and\n"
              f" * these take no branch, unlike libm's acos, cos and sin */\n"
              f"static const double SNM_F[{len(F)}] = {{\n    " + _wrap([repr(c) for c in F]) + "};\n"
              f"static const double SNM_G[{len(G)}] = {{\n    " + _wrap([repr(c) for c in G]) + "};\n")
    eig = "".join(f"    const double {line};\n" for line in _EIGVEC3)
    return START_N3_C.replace("@TABLES@", tables).replace("@ESTRIN@\n", _estrin_c()).replace("@EIGVEC3@\n", eig)


def rcbrt_fit():
    """The start of rcbrt: f^(-1/3) on [1, 2] as a polynomial of degree 4
    (mpmath Chebyshev fit at 50 digits, coefficients rounded to double), and
    its max relative error; two Newton steps take it to rounding level."""
    import mpmath
    with mpmath.workdps(50):
        poly, err = mpmath.chebyfit(lambda f: f ** (mpmath.mpf(-1) / 3), [1, 2], 5, error=True)
        coef = [float(c) for c in reversed(poly)]          # c0 + c1 f + ...
        worst = max(abs(sum(mpmath.mpf(c) * f ** k for k, c in enumerate(coef)) * mpmath.cbrt(f) - 1)
                    for f in mpmath.linspace(1, 2, 401))
    return coef, float(worst)


def rcbrt_code() -> str:
    coef, err = rcbrt_fit()
    poly = " + f * (".join(f"c[{k}]" for k in range(len(coef))) + ")" * (len(coef) - 1)
    import mpmath
    with mpmath.workdps(50):   # not Python's pow: the artifact must not depend on the machine's libm
        thirds = [repr(float(mpmath.mpf(2) ** (-mpmath.mpf(j) / 3))) for j in range(3)]
    return (RCBRT_C.replace("@COEF@", ", ".join(repr(c) for c in coef)).replace("@ERR@", f"{err:.1e}")
            .replace("@POLY@", poly).replace("@THIRDS@", ", ".join(thirds)).replace("@NC@", str(len(coef))))


RCBRT_C = r"""/* a^(-1/3) for finite a > 0, the scale |det L0|^(-1/3) of (2) (n = 3: no libm
 * cbrt, whose frexp and ldexp calls cost more than this): a = f 2^j 2^(3k) with
 * f in [1, 2), j in {0, 1, 2}; y = P(f) 2^(-j/3) (P: derive.codegen.rcbrt_fit,
 * relative error @ERR@), then two Newton steps y <- y (4 - m y^3) / 3 on
 * m = f 2^j (the error e becomes -2 e^2), times 2^-k.  Within 3 ulp of the
 * exact value (2.2 seen over all binades; tests/test_codegen.py, mpmath). */
static double rcbrt(double a)
{
    static const double c[@NC@] = {@COEF@};
    static const double third[3] = {@THIRDS@};
    uint64_t b;
    int e, k, j, sub = 0;
    double f, m, y, s;
    memcpy(&b, &a, sizeof b);
    if ((b >> 52) == 0) {   /* subnormal: times 2^54 exactly, the result times 2^18 */
        a *= 18014398509481984.0;
        memcpy(&b, &a, sizeof b);
        sub = 18;
    }
    e = (int)(b >> 52) - 1023;
    k = (e + 3 * 1024) / 3 - 1024;          /* floor(e / 3) */
    j = e - 3 * k;
    b = (b & 0x000fffffffffffffULL) | ((uint64_t)1023 << 52);
    memcpy(&f, &b, sizeof f);
    m = f * (double)(1 << j);
    y = (@POLY@) * third[j];
    y = y * (4.0 - m * (y * y * y)) * (1.0 / 3.0);
    y = y * (4.0 - m * (y * y * y)) * (1.0 / 3.0);
    b = (uint64_t)(1023 - k + sub) << 52;
    memcpy(&s, &b, sizeof s);
    return y * s;
}

/* 2^-k and (in *ip) 2^k for k = floor(e / 3), a = f 2^e normal (f in [1, 2));
 * the front's det is normal (SNM_FAST) */
static double pow2_third(double a, double *ip)
{
    uint64_t b;
    int e, k;
    double s;
    memcpy(&b, &a, sizeof b);
    e = (int)(b >> 52) - 1023;
    k = (e + 3 * 1024) / 3 - 1024;          /* floor(e / 3) */
    b = (uint64_t)(1023 - k) << 52;
    memcpy(&s, &b, sizeof s);
    b = (uint64_t)(1023 + k) << 52;
    memcpy(ip, &b, sizeof b);
    return s;
}

"""


def _wrap(items, width=96):
    lines, cur = [], ""
    for it in items:
        piece = it + ", "
        if cur and len(cur) + len(piece) > width:
            lines.append(cur.rstrip())
            cur = ""
        cur += piece
    lines.append(cur.rstrip().rstrip(","))
    return "\n    ".join(lines) + "\n"


START_N3_C = r"""/* eigvec3 is inlined: with two calls (the caller's registers saved and
 * restored around them, on the critical path) the n = 3 solve took 6% longer */
#if defined(__GNUC__) || defined(__clang__)
#define SNM_INLINE static inline __attribute__((always_inline))
#else
#define SNM_INLINE static inline
#endif

@TABLES@
@ESTRIN@

/* eigenvector of the symmetric S (s00 s01 s02 s11 s12 s22) for lam: the
 * longest cross product of two rows of S - lam I; 0 if all vanish */
SNM_INLINE int eigvec3(const double s[6], double lam, double v[3])
{
    /* rows (a0 a1 a2), (a1 b1 b2), (a2 b2 c2); their cross products u, v, w (codegen._EIGVEC3) */
@EIGVEC3@
    const int bu = (nu >= nv) & (nu >= nw), bv = !bu & (nv >= nw);
    double f = bu ? nu : (bv ? nv : nw);
    if (!(f > 0.0) || !(f < HUGE_VAL)) return 0;
    f = 1.0 / sqrt(f);
    v[0] = f * (bu ? u0 : (bv ? v0 : w0));
    v[1] = f * (bu ? u1 : (bv ? v1 : w1));
    v[2] = f * (bu ? u2 : (bv ? v2 : w2));
    return 1;
}

/* A start for the Jacobi iteration of (15) (n = 3 only; any orthogonal start
 * gives the same result, a good one saves sweeps): the eigenvectors of
 * S = L^T L for its largest and smallest eigenvalues in closed form
 * (trigonometric roots of the characteristic cubic, the trigonometry by
 * SNM_F, SNM_G), orthonormalised, as the columns 2 and 0 of V; the identity
 * when that fails.  In four steps on a state (start_n3 is the four in a row;
 * solve_pair_v of snm_solve_batch_n3 repeats them on vectors). */
typedef struct {
    double s[6], q, pp, r, c, sn, v1[3], v3[3];
    int ok;
} snm_start3;

/* S, its mean eigenvalue q, pp = sqrt(|S - q I|_F^2 / 6), r = det((S - q I) / pp) / 2 */
SNM_INLINE void start_cubic(const double L[9], snm_start3 *st)
{
    double *s = st->s, p2;
    s[0] = L[0] * L[0] + L[3] * L[3] + L[6] * L[6];
    s[1] = L[0] * L[1] + L[3] * L[4] + L[6] * L[7];
    s[2] = L[0] * L[2] + L[3] * L[5] + L[6] * L[8];
    s[3] = L[1] * L[1] + L[4] * L[4] + L[7] * L[7];
    s[4] = L[1] * L[2] + L[4] * L[5] + L[7] * L[8];
    s[5] = L[2] * L[2] + L[5] * L[5] + L[8] * L[8];
    st->q = (s[0] + s[3] + s[5]) * (1.0 / 3.0);
    {
        const double q = st->q, b00 = s[0] - q, b11 = s[3] - q, b22 = s[5] - q, b01 = s[1], b02 = s[2], b12 = s[4];
        double pp, r;
        p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (b01 * b01 + b02 * b02 + b12 * b12);
        st->ok = p2 > 0.0 && p2 < HUGE_VAL;
        if (!st->ok) return;
        pp = sqrt(p2 * (1.0 / 6.0));
        r = (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02)) /
            (2.0 * pp * pp * pp);
        st->pp = pp;
        st->r = r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r);
    }
}

/* c = cos(phi), sn = sin(phi), phi = acos(r) / 3 */
SNM_INLINE void start_trig(snm_start3 *st)
{
    const double z = sqrt(0.5 + 0.5 * st->r);
    st->c = estrin(SNM_F, 17, 2.0 * z - 1.0);
    st->sn = estrin(SNM_G, 19, 2.0 * z - 1.0) * sqrt(0.5 - 0.5 * st->r);
}

/* the eigenvectors for the largest eigenvalue q + 2 pp cos(phi) and the smallest q + 2 pp cos(phi + 2 pi / 3) */
SNM_INLINE void start_vecs(snm_start3 *st)
{
    st->ok = eigvec3(st->s, st->q + 2.0 * st->pp * st->c, st->v3) &&
             eigvec3(st->s, st->q - st->pp * (st->c + 1.7320508075688772 * st->sn), st->v1);
}

/* V from v1, v3 (orthonormalised; column 1 = column 2 x column 0), or the identity */
SNM_INLINE void start_orth(snm_start3 *st, double V[9])
{
    double *v1 = st->v1, *v3 = st->v3, d;
    if (!st->ok) goto identity;
    d = v1[0] * v3[0] + v1[1] * v3[1] + v1[2] * v3[2];
    v1[0] -= d * v3[0]; v1[1] -= d * v3[1]; v1[2] -= d * v3[2];
    /* |v1 - d v3|^2 = 1 - d^2 for unit v1, v3: 1 / sqrt(1 - d^2) = 1 + d^2 / 2 + O(d^4) */
    if (fabs(d) < 1e-5) d = 1.0 + 0.5 * d * d;
    else {
        d = v1[0] * v1[0] + v1[1] * v1[1] + v1[2] * v1[2];
        if (!(d > 0.25)) goto identity;
        d = 1.0 / sqrt(d);
    }
    V[0] = v1[0] * d; V[3] = v1[1] * d; V[6] = v1[2] * d;
    V[2] = v3[0]; V[5] = v3[1]; V[8] = v3[2];
    V[1] = V[5] * V[6] - V[8] * V[3];
    V[4] = V[8] * V[0] - V[2] * V[6];
    V[7] = V[2] * V[3] - V[5] * V[0];
    return;
identity:
    V[0] = V[4] = V[8] = 1.0;
    V[1] = V[2] = V[3] = V[5] = V[6] = V[7] = 0.0;
}

static void start_n3(const double L[9], double V[9])
{
    snm_start3 st;
    start_cubic(L, &st);
    if (st.ok) {
        start_trig(&st);
        start_vecs(&st);
    }
    start_orth(&st, V);
}

"""

SOLVE_N3_C = r"""#define SNM_CROSS(o, a, b) ((o)[0] = (a)[1] * (b)[2] - (a)[2] * (b)[1], \
                            (o)[1] = (a)[2] * (b)[0] - (a)[0] * (b)[2], \
                            (o)[2] = (a)[0] * (b)[1] - (a)[1] * (b)[0])
#define SNM_DOT(a, b) ((a)[0] * (b)[0] + (a)[1] * (b)[1] + (a)[2] * (b)[2])
#define SNM_REFINE(d, c, v) do { \
        const double id = 1.0 / (d)[3]; \
        double R[N], e0, e1, e2; \
        int r_; \
        for (r_ = 0; r_ < N; ++r_) \
            R[r_] = (d)[3] * (v)[3][r_] - ((v)[0][r_] * (d)[0] - (v)[1][r_] * (d)[1] + (v)[2][r_] * (d)[2]); \
        e0 = SNM_DOT((c)[0], R); e1 = SNM_DOT((c)[1], R); e2 = SNM_DOT((c)[2], R); \
        (d)[0] += e0 * id; (d)[1] -= e1 * id; (d)[2] += e2 * id; \
    } while (0)
/* (1)-(5), (2): from the points to L0 = L / scale, with pts (|x_i|^2, then
 * 1 / |y_i|^2) for solve_candidate; 0 to go on, else the final return value
 * (or SNM_RESCALE) */
static int front_n3(const double x[12], const double y[12], snm_result_n3 *out, double L0[N * N],
                    double pts[2 * M], double *scale)
{
    double xv[M][N], yv[M][N], na[M], nb[M], hx[M], hy[M], cx[N][N], cy[N][N], dx[M], dy[M], kk[N];
    double h2, inv_hmin, det, lo, hi, sum = 0.0;
    int i, npos = 0;
    memset(out, 0, offsetof(snm_result_n3, sol));   /* the slots: from_L or fail */
    for (i = 0; i < M; ++i) {   /* squared lengths (the rows of x, y run over the points) */
        na[i] = x[i] * x[i] + x[M + i] * x[M + i] + x[2 * M + i] * x[2 * M + i];
        nb[i] = y[i] * y[i] + y[M + i] * y[M + i] + y[2 * M + i] * y[2 * M + i];
    }
    for (i = 0; i < M; ++i) sum += na[i] + nb[i];
    if (!(sum < HUGE_VAL)) {   /* inf or NaN somewhere, or an overflow */
        for (i = 0; i < N * M; ++i)
            if (!isfinite(x[i]) || !isfinite(y[i])) return fail(out, SNM_NONFINITE_INPUT);
        return SNM_RESCALE;
    }
    lo = hi = na[0];
    for (i = 0; i < M; ++i) {
        lo = na[i] < lo ? na[i] : lo; hi = na[i] > hi ? na[i] : hi;
        lo = nb[i] < lo ? nb[i] : lo; hi = nb[i] > hi ? nb[i] : hi;
    }
    if (!SNM_FAST(lo) || !SNM_FAST(hi)) return SNM_RESCALE;   /* see snm_solve_n3 */
    for (i = 0; i < M; ++i) {
        xv[i][0] = x[i]; xv[i][1] = x[M + i]; xv[i][2] = x[2 * M + i];
        yv[i][0] = y[i]; yv[i][1] = y[M + i]; yv[i][2] = y[2 * M + i];
    }
    /* (4): the rows of adj X are x_1 x x_2, x_2 x x_0, x_0 x x_1, so the
     * minors det X_j^ (column j left out, derive eq_4) are c_0, -c_1, c_2 and
     * det X, with c_j = (adj X)_j x_3 = det X (X^-1 x_3)_j; the Hadamard ratio
     * of a minor is |minor| / prod |columns| (from the data as given: scaling
     * the columns to unit length would round their directions once more) */
    SNM_CROSS(cx[0], xv[1], xv[2]); SNM_CROSS(cx[1], xv[2], xv[0]); SNM_CROSS(cx[2], xv[0], xv[1]);
    SNM_CROSS(cy[0], yv[1], yv[2]); SNM_CROSS(cy[1], yv[2], yv[0]); SNM_CROSS(cy[2], yv[0], yv[1]);
    dx[0] = SNM_DOT(cx[0], xv[3]); dx[1] = -SNM_DOT(cx[1], xv[3]); dx[2] = SNM_DOT(cx[2], xv[3]);
    dx[3] = SNM_DOT(cx[0], xv[0]);
    dy[0] = SNM_DOT(cy[0], yv[3]); dy[1] = -SNM_DOT(cy[1], yv[3]); dy[2] = SNM_DOT(cy[2], yv[3]);
    dy[3] = SNM_DOT(cy[0], yv[0]);
    /* the squared Hadamard ratios h_i^2 = minor_i^2 |x_i|^2 / prod_j |x_j|^2: two
     * divisions, no square roots (every |x_j|^2 SNM_FAST: no overflow) */
    {
        const double ia = 1.0 / (na[0] * na[1] * na[2] * na[3]), ib = 1.0 / (nb[0] * nb[1] * nb[2] * nb[3]);
        for (i = 0; i < M; ++i) {
            hx[i] = dx[i] * dx[i] * na[i] * ia;
            hy[i] = dy[i] * dy[i] * nb[i] * ib;
        }
    }
    h2 = hx[0];
    for (i = 0; i < M; ++i) {
        h2 = hx[i] < h2 ? hx[i] : h2;
        h2 = hy[i] < h2 ? hy[i] : h2;
        npos += dx[i] * dy[i] > 0.0;
    }
    if (!(h2 > SNM_TOL_GP * SNM_TOL_GP)) return fail(out, SNM_NOT_GENERAL_POSITION);
    inv_hmin = 1.0 / sqrt(h2 < 1.0 ? h2 : 1.0);
    out->tol_eq = 64.0 * DBL_EPSILON * inv_hmin > SNM_TOL_EQ ? 64.0 * DBL_EPSILON * inv_hmin : SNM_TOL_EQ;
    out->tol_kappa = SNM_TOL_KAPPA * DBL_EPSILON * inv_hmin;
    /* (5): every minor pair of one sign (no minor is zero here) */
    if (npos != 0 && npos != M) return fail(out, SNM_INCONSISTENT_SIGNS);
    out->eps = npos == M ? 1 : -1;
    /* (2) with the sign rule: L = Y diag(d/c) X^-1 = sum_j (c^y_j / c^x_j) y_j (adj X)_j / det Y,
     * and det of the sum = det Y det X^2 prod_j (c^y_j / c^x_j); scaled to |det L| = 1.
     * L0 is the sum times 2^-k, |det| = f 2^(3k + j) (f in [1, 2), j in {0, 1, 2}), so
     * that |det L0| is in [1, 8) whatever the data's scales (exact; what the SVD sees
     * is scale-free), and scale = |det|^(-1/3) 2^k */
    /* below h = SNM_H_REFINE one step of iterative refinement of the minors (the
     * triple products lose digits in proportion to 1 / h; refined, L is as accurate
     * as from LU solves): with s = (dx_0, -dx_1, dx_2), R = det X x_3 - X s is det X
     * times the residual of Cramer's X^-1 x_3, and dx_j += +-(adj X)_j R / det X */
    if (h2 < SNM_H_REFINE * SNM_H_REFINE) {
        SNM_REFINE(dx, cx, xv);
        SNM_REFINE(dy, cy, yv);
    }
    kk[0] = dy[0] / dx[0];
    kk[1] = dy[1] / dx[1];
    kk[2] = dy[2] / dx[2];
    det = dy[3] * dx[3] * dx[3] * kk[0] * kk[1] * kk[2];
    if (!(det != 0.0) || !(fabs(det) < HUGE_VAL)) return fail(out, SNM_NOT_GENERAL_POSITION);
    {
        double ip;
        const double pk = pow2_third(fabs(det), &ip), sg = dy[3] < 0.0 ? -pk : pk;
        kk[0] *= sg; kk[1] *= sg; kk[2] *= sg;
        *scale = rcbrt(fabs(det)) * ip;
    }
    for (i = 0; i < N; ++i) {   /* row i of L / scale: sum_j (kk_j y_j[i]) (adj X)_j */
        const double k0 = kk[0] * yv[0][i], k1 = kk[1] * yv[1][i], k2 = kk[2] * yv[2][i];
        L0[i * N + 0] = k0 * cx[0][0] + k1 * cx[1][0] + k2 * cx[2][0];
        L0[i * N + 1] = k0 * cx[0][1] + k1 * cx[1][1] + k2 * cx[2][1];
        L0[i * N + 2] = k0 * cx[0][2] + k1 * cx[1][2] + k2 * cx[2][2];
    }
    for (i = 0; i < M; ++i) { pts[i] = na[i]; pts[M + i] = 1.0 / nb[i]; }
    return 0;
}

static int solve_core(const double x[12], const double y[12], snm_result_n3 *out)
{
    double L0[N * N], pts[2 * M], scale;
    const int rv = front_n3(x, y, out, L0, pts, &scale);
    return rv != 0 ? rv : from_L(x, y, M, out, L0, scale, 0, pts);
}
#undef SNM_CROSS
#undef SNM_DOT
#undef SNM_REFINE

"""


PY_TEMPLATE = '''# GENERATED FILE - DO NOT EDIT.
# The n = @N@ solver of problem (1), numpy only, vectorised over a batch.
# Generated by `snmotion codegen` from derive/classification.py and
# derive/translation.py (Svensson & Naeve 1987) with SymPy @SYMPY@.
# Operation counts (SymPy count_ops after CSE): @OPS@.
# Tolerances (scale-free), the same as the C backend:
@TOLS@
"""Problem (1) for n = @N@ on a batch: solve(x, y) with x, y of shape
(batch, @N@, @M@) (or one (@N@, @M@) problem); column i is point i.  Returns a
dict of arrays with a leading batch axis: status (number of solutions, or a
negative code as in C), case (0 none, 1 pure rotation, 2 I, 3 II, 4 III,
6 VI), eps, family, nsol, L, sigma (ascending), tol_eq, and U, t, p, alpha, beta for
up to two solutions (zeros where there is none)."""
import numpy as np

N = @N@
M = N + 1
TOL_GP = @TOL_GP@
TOL_EQ = @TOL_EQ@
TOL_KAPPA = @TOL_KAPPA@
TOL_DEPTH = @TOL_DEPTH@
TOL_RES = @TOL_RES@

NULL_ARGUMENT, NONFINITE_INPUT, NOT_GENERAL_POSITION, INCONSISTENT_SIGNS = -1, -2, -3, -4
MULTIPLICITY_FAILS, NO_REAL_INTERSECTION, NO_POSITIVE_DEPTHS = -5, -6, -7
SINGULAR_MAP, BAD_COUNT, FAMILY_MEMBER_NOT_FOUND = -8, -9, -10
CASE_NONE, CASE_PURE_ROTATION, CASE_I, CASE_II, CASE_III, CASE_VI = 0, 1, 2, 3, 4, 6
_MINORS = [[j for j in range(M) if j != i] for i in range(M)]
_DUMMY = np.hstack([np.eye(N), np.ones((N, 1))])


def _scalars(delta, d1, d2, eps):
    """(21), (31), (33), (49): lambda, lambda^n eps, kappa_1, kappa_2, w_1^2, w_2^2, g_1, g_2."""
    out = np.empty(delta.shape + (8,))
@SCALAR_CODE@
    return out


def _motion(L, lam, lamn_eps, u, p):
    """(37): U = lambda L (I - u p^T / (lambda^n eps)), t = U u; L flat row-major."""
    U = np.empty((L.shape[0], N * N))
    t = np.empty((L.shape[0], N))
@MOTION_CODE@
    return U.reshape(-1, N, N), t


def _accept(x, y, U, t, p, tol_eq, from_map=False):
    """(40) on every x_i, then every condition of (1): (ok, alpha, beta, residual).
    from_map: the candidate comes from a given map, so y_i only has to see a
    positive depth (no residual against a possibly noisy y_i)."""
    px = np.einsum("bn,bnm->bm", p, x)
    pn = np.linalg.norm(p, axis=1)
    ok = (px > TOL_DEPTH * pn[:, None] * np.linalg.norm(x, axis=1)).all(axis=1)
    a = 1.0 / px
    img = np.einsum("bij,bjm->bim", U, x) * a[:, None, :] + t[:, :, None]
    b = (y * img).sum(axis=1) / (y * y).sum(axis=1)
    ok &= (b > 0).all(axis=1)
    res = np.linalg.norm(img - b[:, None, :] * y, axis=1) / np.maximum(1.0, np.linalg.norm(img, axis=1))
    orth = np.abs(np.einsum("bki,bkj->bij", U, U) - np.eye(N)).max(axis=(1, 2))
    worst = orth if from_map else np.maximum(res.max(axis=1), orth)
    ok &= worst <= np.maximum(TOL_RES, 100.0 * tol_eq)
    ok &= np.isfinite(U).all(axis=(1, 2)) & np.isfinite(t).all(axis=1) & np.isfinite(p).all(axis=1)
    ok &= np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    return ok, a, b, worst


def family_member(L, case, x, y, param, tol_eq=TOL_EQ, from_map=False):
    """Members of family results: case 1 (pure rotation) takes p, case 4 (III)
    takes u (non-zero); returns (ok, U, t, p, alpha, beta)."""
    L = np.asarray(L, float)
    param = np.asarray(param, float)
    case = np.asarray(case)
    B = L.shape[0]
    nu = np.linalg.norm(param, axis=1)
    u = param / np.where(nu > 0, nu, 1.0)[:, None]
    refl = np.eye(N) - 2.0 * u[:, :, None] * u[:, None, :]
    iii = (case == CASE_III)
    U = np.where(iii[:, None, None], L @ refl, L)
    t = np.where(iii[:, None], np.einsum("bij,bj->bi", U, u), 0.0)
    p = np.where(iii[:, None], -2.0 * u, param)
    with np.errstate(all="ignore"):
        ok, a, b, res = _accept(np.asarray(x, float), np.asarray(y, float), U, t, p, tol_eq, from_map)
    ok &= ~iii | (nu > 0)
    return ok, U, t, p, a, b, res


class _State:
    """The per-row outputs of solve / decompose while rows settle."""

    def __init__(self, B, m):
        self.status = np.zeros(B, dtype=np.int64)
        self.kase = np.zeros(B, dtype=np.int64)
        self.eps = np.zeros(B, dtype=np.int64)
        self.family = np.zeros(B, dtype=np.int64)
        self.nsol = np.zeros(B, dtype=np.int64)
        self.sol = {"U": np.zeros((B, 2, N, N)), "t": np.zeros((B, 2, N)), "p": np.zeros((B, 2, N)),
                    "alpha": np.zeros((B, 2, m)), "beta": np.zeros((B, 2, m)), "residual": np.zeros((B, 2))}
        self.L = np.zeros((B, N, N))
        self.sigma = np.zeros((B, N))
        self.tol_eq = np.zeros(B)
        self.tol_kappa = np.zeros(B)
        self.pending = np.ones(B, dtype=bool)

    def settle(self, mask, code):
        self.status[mask & self.pending] = code
        self.pending[mask] = False

    def result(self):
        return dict(status=self.status, case=self.kase, eps=self.eps, family=self.family, nsol=self.nsol,
                    L=self.L, sigma=self.sigma, tol_eq=self.tol_eq, tol_kappa=self.tol_kappa, **self.sol)


def _cone_point_row(x):
    """One row of the C solver's cone_point: (1, q) with q^T x_i > 0 verified,
    (0, None) when the first n+1 points prove the cone empty, (-1, None) when
    the bounded search found none."""
    m = x.shape[1]
    nx = np.linalg.norm(x, axis=0)

    def inside(q):
        nq = np.linalg.norm(q)
        return nq > 0 and np.isfinite(nq) and bool(((q @ x) > TOL_DEPTH * nq * nx).all())

    if m >= M:
        X = x[:, :N]
        try:
            c = np.linalg.solve(X, x[:, N])
        except np.linalg.LinAlgError:
            c = None
        if c is not None:
            k = int(np.argmax(c))
            if not c[k] > 0:
                return 0, None
            w = np.ones(N)
            w[k] = (1.0 + np.abs(c).sum() - abs(c[k])) / c[k]
            q = np.linalg.solve(X.T, w)
            if inside(q):
                return 1, q
            if m == M:
                return -1, None
    if not (nx > 0).all():
        return -1, None
    q = (x / nx).sum(axis=1)
    for _ in range(64 * (m + N)):
        nq = np.linalg.norm(q)
        bad = np.nonzero(~((q @ x) > TOL_DEPTH * nq * nx))[0]
        if len(bad) == 0:
            return (1, q) if nq > 0 else (-1, None)
        i = bad[0]
        q = q / (nq if nq > 0 else 1.0) + x[:, i] / nx[i]
    return -1, None


def _from_L(st, L, eps, xs, ys, from_map):
    """(15)-(51) for the pending rows, from the map L (|det L| = 1, L x_i a
    positive multiple of y_i); xs, ys: (batch, N, m)."""
    B = L.shape[0]
    pending = st.pending
    st.eps[pending] = eps[pending]
    # (15): singular values ascending, V's columns the eigenvectors of L^T L
    _, s, Vh = np.linalg.svd(L)
    sigma = s[:, ::-1]
    V = np.swapaxes(Vh[:, ::-1, :], 1, 2)
    st.L[pending] = L[pending]
    st.sigma[pending] = sigma[pending]
    tol_eq, tol_kappa = st.tol_eq, st.tol_kappa
    # (16), (48): families
    fam = pending & (sigma[:, -1] - sigma[:, 0] <= tol_eq * sigma[:, -1])
    if fam.any():
        fcase = np.where(eps == 1, CASE_PURE_ROTATION, CASE_III)
        st.kase[fam] = fcase[fam]
        st.family[fam] = 1
        param = np.zeros((B, N))
        found = np.zeros(B, dtype=bool)
        for k in np.nonzero(fam)[0]:
            code, q = _cone_point_row(xs[k])
            if code == 1:
                param[k] = q if eps[k] == 1 else -q
                found[k] = True
            else:
                st.settle(np.arange(B) == k, NO_POSITIVE_DEPTHS if code == 0 else FAMILY_MEMBER_NOT_FOUND)
        ok, U, t, p, a, b, res = family_member(L, fcase, xs, ys, param, tol_eq, from_map)
        good = fam & found & ok
        for key, v in (("U", U), ("t", t), ("p", p), ("alpha", a), ("beta", b), ("residual", res)):
            st.sol[key][good, 0] = v[good]
        st.nsol[good] = 1
        st.status[good] = 1
        st.settle(fam & found & ~ok, NO_POSITIVE_DEPTHS)
        pending[fam] = False
    # (19): the n-2 middle singular values equal
    bad19 = pending & (sigma[:, N - 2] - sigma[:, 1] > tol_eq * sigma[:, N - 2])
    if N > 3:
        edge = (sigma[:, N - 3] - sigma[:, 0] <= tol_eq * sigma[:, N - 3]) | \\
               (sigma[:, N - 1] - sigma[:, 2] <= tol_eq * sigma[:, N - 1])
        st.settle(bad19 & edge, NO_REAL_INTERSECTION)
    st.settle(bad19, MULTIPLICITY_FAILS)
    # (21)-(22), (33), (49), (31)
    delta = np.exp(np.log(sigma[:, 1:N - 1]).mean(axis=1))
    sc = _scalars(delta, sigma[:, 0], sigma[:, -1], eps.astype(float))
    c1 = np.abs(sc[:, 2] - 1.0) <= tol_kappa
    c2 = ~c1 & (np.abs(sc[:, 3] - 1.0) <= tol_kappa)
    st.kase[pending] = np.where(c1, CASE_I, np.where(c2, CASE_II, CASE_VI))[pending]
    w1 = np.sqrt(np.maximum(sc[:, 4], 0.0))
    w2 = np.sqrt(np.maximum(sc[:, 5], 0.0))
    Lf = L.reshape(B, N * N)
    for k, (s1, s2) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
        # (38) in cases I, II (two candidates), (49)-(50) in case VI
        if k < 2:
            wa = np.where(c1, 1.0 - 2 * k, np.where(c2, 0.0, s1 * w1))
            wb = np.where(c1, 0.0, np.where(c2, 1.0 - 2 * k, s2 * w2))
            valid = pending
        else:
            wa, wb = s1 * w1, s2 * w2
            valid = pending & ~c1 & ~c2
        # (31), (51), (37): p = V^T a, u = V^T b
        u = V[:, :, 0] * wa[:, None] + V[:, :, N - 1] * wb[:, None]
        p = V[:, :, 0] * (sc[:, 6] * wa)[:, None] + V[:, :, N - 1] * (sc[:, 7] * wb)[:, None]
        U, t = _motion(Lf, sc[:, 0], sc[:, 1], u, p)
        ok, a, b, res = _accept(xs, ys, U, t, p, tol_eq, from_map)
        take = valid & ok & (st.nsol < 2)
        slot = st.nsol[take]
        for key, v in (("U", U), ("t", t), ("p", p), ("alpha", a), ("beta", b), ("residual", res)):
            st.sol[key][take, slot] = v[take]
        st.nsol[take] += 1
    st.status[pending] = np.where(st.nsol[pending] > 0, st.nsol[pending], NO_POSITIVE_DEPTHS)


def solve(x, y):
    """Problem (1) for a batch: x, y of shape (batch, N, M) (or (N, M))."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim == 2:
        x, y = x[None], y[None]
    if x.ndim != 3 or x.shape[1:] != (N, M) or y.shape != x.shape:
        raise ValueError(f"x and y must both have shape (batch, {N}, {M}); got {x.shape} and {y.shape}")
    B = x.shape[0]
    st = _State(B, M)
    st.settle(~(np.isfinite(x).all(axis=(1, 2)) & np.isfinite(y).all(axis=(1, 2))), NONFINITE_INPUT)
    finite = st.pending.copy()
    # any finite magnitude: each column scaled exactly by a power of 2 (largest
    # entry in [1/2, 1)), x_i 2^-e_i, y_i 2^-f_i; U, t, p are those of the data,
    # alpha_i, beta_i are scaled back at the end
    ex, ey = _exponents(x), _exponents(y)
    x, y = np.ldexp(x, -ex[:, None, :]), np.ldexp(y, -ey[:, None, :])

    def safe(a):
        return np.where(st.pending[:, None, None], a, _DUMMY)

    with np.errstate(all="ignore"):
        xs, ys = safe(x), safe(y)
        # (1): general position, scale-free
        dx = np.linalg.det(np.moveaxis(xs[:, :, _MINORS], 2, 1))
        dy = np.linalg.det(np.moveaxis(ys[:, :, _MINORS], 2, 1))
        nx = np.linalg.norm(xs, axis=1)
        ny = np.linalg.norm(ys, axis=1)
        hx = np.prod(nx[:, _MINORS], axis=2)
        hy = np.prod(ny[:, _MINORS], axis=2)
        hr = np.minimum(np.abs(dx) / hx, np.abs(dy) / hy)
        gp = (hr > TOL_GP).all(axis=1)
        hmin = np.where(gp, hr.min(axis=1), 1.0)
        st.tol_kappa[finite] = (TOL_KAPPA * np.finfo(float).eps / hmin)[finite]
        st.tol_eq[finite] = np.maximum(TOL_EQ, 64.0 * np.finfo(float).eps / hmin)[finite]
        gp &= (nx > 0).all(axis=1) & (ny > 0).all(axis=1)
        st.settle(~gp, NOT_GENERAL_POSITION)
        # (4)-(5)
        e_i = np.where((dx > 0) == (dy > 0), 1, -1)
        st.settle(~(e_i == e_i[:, :1]).all(axis=1), INCONSISTENT_SIGNS)
        eps = e_i[:, 0]
        st.eps[st.pending] = eps[st.pending]
        xs, ys = safe(x), safe(y)
        # (2) with the sign rule: L = Y diag(d/c) X^{-1}, scaled by |det L|^(-1/n) > 0
        X, Y = xs[:, :, :N], ys[:, :, :N]
        c = np.linalg.solve(X, xs[:, :, N:])[..., 0]
        d = np.linalg.solve(Y, ys[:, :, N:])[..., 0]
        YD = Y * (d / c)[:, None, :]
        L = np.swapaxes(np.linalg.solve(np.swapaxes(X, 1, 2), np.swapaxes(YD, 1, 2)), 1, 2)
        L = L * (np.abs(np.linalg.det(L)) ** (-1.0 / N))[:, None, None]
        _from_L(st, L, eps, xs, ys, False)
    return _unscale(st, ex, ey)


def _exponents(v):
    """e with max_r |v[:, r, i]| = f 2^e, f in [1/2, 1) (0 for a zero or non-finite column)."""
    with np.errstate(all="ignore"):
        mx = np.abs(np.where(np.isfinite(v), v, 0.0)).max(axis=1)
    return np.frexp(mx)[1]


def _unscale(st, ex, ey):
    """The depths of the data from those of the rescaled columns; a solution
    whose depths overflow double is dropped (as in C)."""
    sol = st.sol
    with np.errstate(all="ignore"):
        sol["alpha"] = np.ldexp(sol["alpha"], -ex[:, None, :])
        sol["beta"] = np.ldexp(sol["beta"], -ey[:, None, :])
    used = np.arange(2)[None, :] < st.nsol[:, None]
    bad = used & ~(np.isfinite(sol["alpha"]).all(axis=2) & np.isfinite(sol["beta"]).all(axis=2))
    for b in np.flatnonzero(bad.any(axis=1)):
        keep = [k for k in range(st.nsol[b]) if not bad[b, k]]
        for key, arr in sol.items():
            rows = arr[b, keep].copy()
            arr[b] = 0.0
            arr[b, :len(keep)] = rows
        st.nsol[b] = len(keep)
        st.status[b] = len(keep) if keep else NO_POSITIVE_DEPTHS
        if not keep:
            st.family[b] = 0
    return st.result()


def decompose(L, x, y=None):
    """Decompose given maps (the C solver's snm_decompose): L of shape
    (batch, N, N) (any non-zero scale, either sign), directions x of shape
    (batch, N, m) with m >= 1, and optionally their matches y (same shape);
    y fixes the sign of L, without y L is taken to map x_i to positive
    multiples of y_i.  Returns the arrays of solve(); alpha and beta hold all
    m depths."""
    L = np.asarray(L, dtype=float)
    x = np.asarray(x, dtype=float)
    if L.ndim == 2:
        L, x = L[None], x[None]
        y = None if y is None else np.asarray(y, dtype=float)[None]
    elif y is not None:
        y = np.asarray(y, dtype=float)
    if L.ndim != 3 or L.shape[1:] != (N, N):
        raise ValueError(f"L must have shape (batch, {N}, {N}); got {L.shape}")
    if x.ndim != 3 or x.shape[0] != L.shape[0] or x.shape[1] != N:
        raise ValueError(f"x must have shape (batch, {N}, m) with the batch of L; got {x.shape} for L {L.shape}")
    if y is not None and y.shape != x.shape:
        raise ValueError(f"y must have the shape of x {x.shape}; got {y.shape}")
    B, m = L.shape[0], x.shape[2]
    st = _State(B, max(m, 1))
    if m < 1:
        st.settle(np.ones(B, dtype=bool), BAD_COUNT)
        return st.result()
    fin = np.isfinite(L).all(axis=(1, 2)) & np.isfinite(x).all(axis=(1, 2))
    if y is not None:
        fin &= np.isfinite(y).all(axis=(1, 2))
    st.settle(~fin, NONFINITE_INPUT)
    # L 2^-e exactly, its largest entry in [1/2, 1): nothing below depends on L's scale
    with np.errstate(all="ignore"):
        mxl = np.abs(np.where(np.isfinite(L), L, 0.0)).max(axis=(1, 2))
    L = np.ldexp(L, -np.frexp(mxl)[1][:, None, None])
    # directions of any finite length: exact power-of-2 scaling, depths scaled back
    ex = _exponents(x)
    x = np.ldexp(x, -ex[:, None, :])
    if y is not None:
        ey = _exponents(y)
        y = np.ldexp(y, -ey[:, None, :])
    else:
        ey = ex
    with np.errstate(all="ignore"):
        Ls = np.where(st.pending[:, None, None], L, np.eye(N))
        xs = np.where(st.pending[:, None, None], x, 1.0)
        det = np.linalg.det(Ls)
        h = np.abs(det) / np.prod(np.linalg.norm(Ls, axis=1), axis=1)
        st.settle(~(h > TOL_GP) | ~np.isfinite(det), SINGULAR_MAP)
        hs = np.where(st.pending, h, 1.0)
        st.tol_eq[st.pending] = np.maximum(TOL_EQ, 64.0 * np.finfo(float).eps / hs)[st.pending]
        st.tol_kappa[st.pending] = (TOL_KAPPA * np.finfo(float).eps / hs)[st.pending]
        Lx = np.einsum("bij,bjm->bim", Ls, xs)
        zero = ~(np.linalg.norm(xs, axis=1) > 0).all(axis=1)
        if y is not None:
            ys0 = np.where(st.pending[:, None, None], y, 1.0)
            zero |= ~(np.linalg.norm(ys0, axis=1) > 0).all(axis=1)
        st.settle(zero, NOT_GENERAL_POSITION)
        if y is not None:
            v = (ys0 * Lx).sum(axis=1)
            lim = TOL_DEPTH * np.linalg.norm(ys0, axis=1) * np.linalg.norm(Lx, axis=1)
            e = np.where(v > lim, 1, np.where(v < -lim, -1, 0))
            st.settle(~((e == e[:, :1]).all(axis=1) & (e[:, 0] != 0)), INCONSISTENT_SIGNS)
            s = np.where(st.pending, e[:, 0], 1).astype(float)
        else:
            s = np.ones(B)
        Ln = Ls * (s * np.abs(np.where(st.pending, det, 1.0)) ** (-1.0 / N))[:, None, None]
        # det(s L / |det L|^(1/n)) = s^n sgn det L
        eps = np.where(((N % 2 == 1) & (s < 0)) != (det < 0), -1, 1)
        ys = np.where(st.pending[:, None, None], ys0, 1.0) if y is not None else np.einsum("bij,bjm->bim", Ln, xs)
        _from_L(st, Ln, eps, xs, ys, True)
    return _unscale(st, ex, ey)
'''


def generate_python(n: int, sympy_version: str | None = None) -> str:
    ver = sympy_version or sp.__version__
    scal, ops_s = scalar_block(n, "python")
    mot, ops_m = motion_block(n, "python")
    tols = "\n".join(f"#   {k[4:]} = {v}: {doc}" for k, (v, doc) in TOLERANCES.items())
    rep = {"@N@": str(n), "@M@": str(n + 1), "@SYMPY@": ver,
           "@OPS@": f"block (21)(31)(33)(49) {ops_s}, block (37) {ops_m}", "@TOLS@": tols,
           "@SCALAR_CODE@": scal, "@MOTION_CODE@": mot,
           "@TOL_GP@": TOLERANCES["SNM_TOL_GP"][0], "@TOL_EQ@": TOLERANCES["SNM_TOL_EQ"][0],
           "@TOL_KAPPA@": TOLERANCES["SNM_TOL_KAPPA"][0],
           "@TOL_DEPTH@": TOLERANCES["SNM_TOL_DEPTH"][0], "@TOL_RES@": TOLERANCES["SNM_TOL_RES"][0]}
    out = PY_TEMPLATE
    for k, v in rep.items():
        out = out.replace(k, v)
    return out


def generate(n: int, sympy_version: str | None = None) -> dict[str, str]:
    """The files for one n: {"snm_n3.h": ..., "snm_n3.c": ...}."""
    if not isinstance(n, int) or n < 3:
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    ver = sympy_version or sp.__version__
    scal, ops_s = scalar_block(n)
    mot, ops_m = motion_block(n)
    m = n + 1
    tol = {k: v for k, (v, _) in TOLERANCES.items()}
    ops = f"block (21)(31)(33)(49) {ops_s}, block (37) {ops_m}"
    h = HEADER.format(what=f"Header of the n = {n} solver.", sympy=ver, ops=ops, tols=_tol_comment()) + \
        H_TEMPLATE.format(n=n, m=m, nn=n * n, nm=n * m,
                          batch_note="With GCC or Clang, two problems at a time in the two lanes of a\n"
                                     " * vector, so faster per problem than a loop over snm_solve_n3; bitwise the same\n"
                                     " * results as that loop unless the compiler contracts a * b + c to FMA (GCC\n"
                                     " * -ffp-contract=fast, the default of -std=gnu*, on FMA hardware)." if n == 3
                                     else "A loop over snm_solve_n%d (n = 3 has a faster one)." % n)
    c = HEADER.format(what=f"The n = {n} solver of problem (1), C99, libm only, no allocation.", sympy=ver,
                      ops=ops, tols=_tol_comment()) + \
        C_TEMPLATE.format(n=n, m=m, nm=n * m, scalar_code=scal, motion_code=mot,
                          tol_gp=tol["SNM_TOL_GP"], tol_eq=tol["SNM_TOL_EQ"], tol_kappa=tol["SNM_TOL_KAPPA"],
                          tol_depth=tol["SNM_TOL_DEPTH"],
                          delta_code=("    delta = out->sigma[1];                      /* (21): n - 2 = 1 */"
                                      if n == 3 else
                                      "    {\n        double lg = 0.0;\n"
                                      "        for (k = 1; k < N - 1; ++k) lg += log(out->sigma[k]);\n"
                                      "        delta = exp(lg / (N - 2));            /* (21): geometric mean */\n    }"),
                          col_norm_code="" if n == 3 else COL_NORM_C,
                          accept_code=accept_code(n),
                          start_code=start_n3_code() if n == 3 else "",
                          extra_includes="#include <stdint.h>   /* rcbrt, pow2i */\n" if n == 3 else
                          "#include <stdint.h>   /* pow2i */\n",
                          scale_L_code="\n".join(f"    out->L[{k}] = L0[{k}] * scale;" for k in range(n * n)),
                          jacobi_code=jacobi_code(n),
                          candidates_code=candidates_code(n),
                          solve_code=rcbrt_code() + SOLVE_N3_C if n == 3 else
                          SOLVE_LU_C.format(n=n, nm=n * m, scale_code=SCALE_LU_C),
                          batch_code=pair_code(scal, mot, _ESTRIN, _ESTRIN_HI, _ESTRIN_OUT, _EIGVEC3, ORTH_N3) if n == 3 else BATCH_LOOP_C.format(n=n),
                          tol_res=tol["SNM_TOL_RES"],
                          solve_doc=SOLVE_DOC3 if n == 3 else SOLVE_DOC4,
                          fast_code=FAST_N3 if n == 3 else "",
                          solve_first=FIRST3 if n == 3 else FIRST4.replace("{{", "{").replace("}}", "}"))
    return {f"snm_n{n}.h": h, f"snm_n{n}.c": c}


MAKEFILE = """# GENERATED FILE - DO NOT EDIT (snmotion codegen).
# Build the generated solvers as they are: one static library per n.
#   make            -> libsnm_n3.a ... libsnm_n6.a
#   make CC=clang CFLAGS='-O3 -march=native'
# Each solver is one .c and one .h, C99, libm only; compile it into your own
# build instead if you prefer (cc -std=c99 -O2 -c snm_n3.c).
CC     ?= cc
CFLAGS ?= -O2
NS     := 3 4 5 6

all: $(foreach n,$(NS),libsnm_n$(n).a)

libsnm_n%.a: snm_n%.o
	$(AR) rcs $@ $<

snm_n%.o: snm_n%.c snm_n%.h
	$(CC) -std=c99 $(CFLAGS) -c $< -o $@

clean:
	rm -f *.o *.a

.PHONY: all clean
"""


BUILD_TEMPLATES = ("CMakeLists.txt", "snmotionConfig.cmake.in", "snmotion.pc.in")


def build_files() -> dict:
    """The CMake and pkg-config files beside the generated C, from
    derive/templates (the package version filled in)."""
    from .._version import __version__
    tdir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "templates")
    out = {}
    for name in BUILD_TEMPLATES:
        with open(os.path.join(tdir, name), encoding="utf-8") as fh:
            out[name] = fh.read().replace("@VERSION@", __version__)
    return out


def write(out_dir: str, ns=(3, 4, 5, 6)) -> list[str]:
    cdir = os.path.join(out_dir, "c")
    os.makedirs(cdir, exist_ok=True)
    written = []
    files = [("Makefile", MAKEFILE), *build_files().items()]
    for n in ns:
        files += list(generate(n).items())
    pdir = os.path.join(out_dir, "python")
    os.makedirs(pdir, exist_ok=True)
    for n in ns:
        path = os.path.join(pdir, f"snm_n{n}.py")
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(generate_python(n))
        written.append(path)
    for name, text in files:
        path = os.path.join(cdir, name)
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        written.append(path)
    return written


def main(argv=None, prog: str = "snmotion codegen") -> int:
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="output folder (default: generated)")
    ap.add_argument("--n", type=int, nargs="+", default=[3, 4, 5, 6])
    args = ap.parse_args(argv)
    bad = [k for k in args.n if k < 3]
    if bad:
        print(f"error: n must be >= 3, got {bad}", file=sys.stderr)
        return 2
    for path in write(args.out, args.n):
        print(path)
    return 0
