"""The solve of problem (1) for n >= 4 on its common path, as IR statements.

The common path is what a generic problem takes: finite columns, each
scaled exactly by a power of 2 to a largest entry in [1/2, 1); general
position; consistent signs (5); the one-sided Jacobi SVD (15) from the
identity; distinct extreme singular values with the middle n - 2 equal
(19); case VI (49)-(51); two candidates kept by the sign of p^T x_0.  Every
other way out is a guard, and the problem is then solved again from the
start by the general code of the template (snm.c.j2, snm.py.j2), which
computes what these statements compute, operation by operation, and goes
on where they stop (statuses, families, cases I and II, depths that leave
double range).

Printed as solve_lanes, the lane-parallel batch snm_solve_batch_n<n>, and
as the numpy batch's common path (codegen.printers); the scalar
snm_solve_n<n> is the template's C, so the batch test (bitwise, lane against
scalar) compares two implementations of one arithmetic.  The expressions of (21)-(51) and
(37) are the SymPy blocks of codegen.sympy_blocks; the candidates' checks
are those of the n = 3 common path (codegen.solve_n3), for any n.
"""
from __future__ import annotations

from .candidates import candidate, keep
from .condition import statements as condition_statements
from .ir import Comment, Decl, Exit, Let, Out, Program, Repeat, Set, Skip, When
from .sympy_blocks import scalar_pairs, statements

#: the guards' labels: every problem off the common path is solved again from the start; in the
#: lane-parallel batch a lane that leaves in the front (up to the map) hands the other lanes back to
#: the batch loop ("leave"), one that drops out later lets them go on ("drop")
LABELS = {"leave": "leave", "drop": "drop"}

#: the least normal double and 2^1022: a column's largest entry in [DBL_MIN, 2^1022) is scaled by one
#: multiplication (scale_point's first branch)
NORMAL_LO, NORMAL_HI = "2.2250738585072014e-308", "4.49423283715579e+307"


def _sum(terms):
    return " + ".join(terms)


class _Names:
    """the input names of a problem with n coordinates and m = n + 1 points"""

    def __init__(self, n):
        self.n, self.m = n, n + 1

    def x(self, i, r, v="X"):
        return f"{v}{r * self.m + i}"


def _pick(prefix, values, body):
    """One-hot masks of the row a first-maximum (or first-minimum) scan
    picks, as the template's loops do: candidate k is taken when it beats
    the best so far strictly (values: (name, expression of its key),
    first the initial pick; (index, key, comparison)); returns the masks,
    chosen[0] the initial pick's (None where there is no other)."""
    taken = []
    body.append(Decl((f"{prefix}best",)))
    body.append(Set(f"{prefix}best", values[0][1]))
    for k, (_, key, _) in enumerate(values[1:], 1):
        body.append(Let(f"{prefix}t{k}", f"{key} {values[0][2]} {prefix}best"))
        body.append(Set(f"{prefix}best", f"sel({prefix}t{k}, {key}, {prefix}best)"))
        taken.append(f"{prefix}t{k}")
    chosen = []
    for k in range(len(values)):
        later = taken[k:]            # taken[k] is candidate k + 1's
        own = [] if k == 0 else [taken[k - 1]]
        terms = own + [f"~{t}" for t in later]
        if not terms:
            chosen.append(None)
            continue
        body.append(Let(f"{prefix}c{k}", " & ".join(terms)))
        chosen.append(f"{prefix}c{k}")
    return chosen


def _lu(p, n, A, B, body):
    """lu_solve of the template: A z = b by Gaussian elimination with partial
    pivoting (the first row of largest |entry| in the column; rows swapped
    only when another row is larger), for the right-hand sides B (n lists);
    A, B: names or expressions, row-major lists.  Returns (z as n lists of
    names, the name of det A, the mask of a zero pivot)."""
    a = [list(row) for row in A]
    b = [list(row) for row in B]
    nrhs = len(b[0])
    zero, dd = [], None
    for k in range(n):
        q = f"{p}k{k}_"
        for r in range(k, n):
            body.append(Let(f"{q}f{r}", f"fabs({a[r][k]})"))
        vals = [(r, f"{q}f{r}", ">") for r in range(k, n)]
        chosen = _pick(q, vals, body)
        zero.append(f"({q}best == 0.0)")
        # the pivot row into row k, row k into the pivot's place
        na, nb = [row[:] for row in a], [row[:] for row in b]
        for c in range(k, n):
            e = a[k][c]
            for idx in range(n - 1, k, -1):
                e = f"sel({chosen[idx - k]}, {a[idx][c]}, {e})"
            body.append(Let(f"{q}a{k}_{c}", e))
            na[k][c] = f"{q}a{k}_{c}"
            for r in range(k + 1, n):
                body.append(Let(f"{q}a{r}_{c}", f"sel({chosen[r - k]}, {a[k][c]}, {a[r][c]})"))
                na[r][c] = f"{q}a{r}_{c}"
        for j in range(nrhs):
            e = b[k][j]
            for idx in range(n - 1, k, -1):
                e = e if b[idx][j] == e else f"sel({chosen[idx - k]}, {b[idx][j]}, {e})"
            body.append(Let(f"{q}b{k}_{j}", e))
            nb[k][j] = f"{q}b{k}_{j}"
            for r in range(k + 1, n):
                if b[k][j] == b[r][j]:     # the same constant: no swap to make
                    continue
                body.append(Let(f"{q}b{r}_{j}", f"sel({chosen[r - k]}, {b[k][j]}, {b[r][j]})"))
                nb[r][j] = f"{q}b{r}_{j}"
        a, b = na, nb
        # elimination below the pivot
        for r in range(k + 1, n):
            body.append(Let(f"{q}m{r}", f"{a[r][k]} / {a[k][k]}"))
            for c in range(k + 1, n):
                body.append(Let(f"{q}e{r}_{c}", f"{a[r][c]} - {q}m{r} * {a[k][c]}"))
                a[r][c] = f"{q}e{r}_{c}"
            for j in range(nrhs):
                if b[k][j] == "0.0":      # b - m 0 is b exactly (m is finite: |m| <= 1)
                    continue
                body.append(Let(f"{q}g{r}_{j}", f"{b[r][j]} - {q}m{r} * {b[k][j]}"))
                b[r][j] = f"{q}g{r}_{j}"
        if chosen[0] is None:     # the last row: no choice
            body.append(Let(f"{p}dd{k}", f"{dd} * {a[k][k]}"))
        elif dd is None:
            body.append(Let(f"{p}dd{k}", f"sel({chosen[0]}, 1.0, -1.0) * {a[k][k]}"))
        else:
            body.append(Let(f"{p}dd{k}", f"sel({chosen[0]}, {dd}, -{dd}) * {a[k][k]}"))
        dd = f"{p}dd{k}"
    z = [[None] * nrhs for _ in range(n)]
    for k in range(n - 1, -1, -1):
        for j in range(nrhs):
            s = b[k][j]
            for c in range(k + 1, n):
                body.append(Let(f"{p}s{k}_{j}_{c}", f"{s} - {a[k][c]} * {z[c][j]}"))
                s = f"{p}s{k}_{j}_{c}"
            body.append(Let(f"{p}z{k}_{j}", f"{s} / {a[k][k]}"))
            z[k][j] = f"{p}z{k}_{j}"
    return z, dd, " | ".join(zero)


def front(n):
    """(1), (4), (5), (2): from the columns to L0 = L / scale, as the
    template's rescale and solve_core compute it."""
    nm = _Names(n)
    m = nm.m
    b = [Comment("every entry finite (x * 0 is 0 exactly then)"),
         Let("fin", _sum(f"{nm.x(i, r, v)} * 0.0" for v in "XY" for r in range(n) for i in range(m))),
         Exit("~(fin == 0.0)", "leave"),
         Comment("each column scaled exactly by 2^-e to a largest entry in [1/2, 1) (scale_point)")]
    for v, lo in (("X", "x"), ("Y", "y")):
        for i in range(m):
            prev = "0.0"
            for r in range(n):
                b.append(Let(f"mx{lo}{i}_{r}", f"sel(fabs({nm.x(i, r, v)}) > {prev}, fabs({nm.x(i, r, v)}), {prev})"))
                prev = f"mx{lo}{i}_{r}"
            b.append(Exit(f"~({prev} >= {NORMAL_LO}) | ~({prev} < {NORMAL_HI})", "leave"))
            b.append(Let(f"f{lo}{i}", f"pow2_scale({prev})"))
            for r in range(n):
                b.append(Let(f"{lo}s{r * m + i}", f"{nm.x(i, r, v)} * f{lo}{i}"))
    xs = lambda i, r: f"xs{r * m + i}"
    ys = lambda i, r: f"ys{r * m + i}"
    b.append(Comment("|x_i|^2, |y_i|^2 (in [1/4, n)), 1 / |y_i|^2"))
    for i in range(m):
        b += [Let(f"na{i}", _sum(f"{xs(i, r)} * {xs(i, r)}" for r in range(n))),
              Let(f"nb{i}", _sum(f"{ys(i, r)} * {ys(i, r)}" for r in range(n)))]
    for i in range(m):
        b.append(Let(f"inb{i}", f"1.0 / nb{i}"))
    b.append(Comment("(1), (4): the minors from x_{n+1} = X c, y_{n+1} = Y d (Cramer: det X_j^ = "
                     "(-1)^(n-1-j) c_j det X for j < n, det X_(n+1)^ = det X)"))
    eye = lambda r: ["1.0" if r == j else "0.0" for j in range(n)]
    b.append(Comment("with X^-1 and Y^-1 for the condition estimate: the right-hand sides (x_{n+1} | I)"))
    c, detx, zx = _lu("lx", n, [[xs(k, r) for k in range(n)] for r in range(n)], [[xs(n, r)] + eye(r) for r in range(n)], b)
    d, dety, zy = _lu("ly", n, [[ys(k, r) for k in range(n)] for r in range(n)], [[ys(n, r)] + eye(r) for r in range(n)], b)
    b.append(Exit(f"{zx} | {zy}", "leave"))
    xinv = [c[k][1:] for k in range(n)]
    yinv = [d[k][1:] for k in range(n)]
    c = [c[k][0] for k in range(n)]
    d = [d[k][0] for k in range(n)]
    for v, cc, det in (("x", c, detx), ("y", d, dety)):
        for i in range(m):
            if i < n:
                e = f"{cc[i]} * {det}" if (n - 1 - i) % 2 == 0 else f"-{cc[i]} * {det}"
            else:
                e = det
            b.append(Let(f"d{v}{i}", e))
    b += [Comment("(5): every minor pair of one sign")]
    for i in range(m):
        b.append(Let(f"ag{i}", f"(dx{i} > 0.0) & (dy{i} > 0.0) | ~(dx{i} > 0.0) & ~(dy{i} > 0.0)"))
    b += [Let("allpos", " & ".join(f"ag{i}" for i in range(m))),
          Let("allneg", " & ".join(f"~ag{i}" for i in range(m))),
          Exit("~(allpos | allneg)", "leave"),
          Let("ev", "sel(allpos, 1.0, -1.0)"),
          Out("eps", "sel(allpos, 1, -1)"),
          Comment("(2) with the sign rule: L = Y diag(d/c) X^{-1}; L^T = X^{-T} (Y diag(d/c))^T, "
                  "det L = det Y prod(d/c) / det X")]
    prev = f"{dety} / {detx}"
    for k in range(n):
        b.append(Let(f"dt{k}", f"({prev}) * ({d[k]} / {c[k]})" if k else f"{prev} * ({d[k]} / {c[k]})"))
        prev = f"dt{k}"
    b.append(Let("det", prev))
    rhs = [[f"{ys(k, r)} * {d[k]} / {c[k]}" for r in range(n)] for k in range(n)]
    Z, _, zz = _lu("lz", n, [[xs(r, k) for k in range(n)] for r in range(n)], rhs, b)
    b += [Exit(f"{zz}", "leave")]
    b += [Let(f"D{k}", f"{d[k]} / {c[k]}") for k in range(n)]
    b += condition_statements(n, xinv, yinv, c, d, lambda i: f"na{i}", lambda i: f"nb{i}",
                              [f"D{k} * D{k} * nb{k} * Rx{k}" for k in range(n)],
                              [Z[k][r] for r in range(n) for k in range(n)], "leave")
    b += [Exit(f"~(det != 0.0) | ~(fabs(det) < HUGE_VAL) | ~(fabs(det) >= {NORMAL_LO})", "leave"),
          Comment("L0 = L 2^-k exactly with |det L0| in [1, 2^n); scale = |det L0|^(-1/n)"),
          Let("zf", "det_shift(det)"), Let("scale", "det_scale(det)")]
    for r in range(n):
        for k in range(n):
            b.append(Let(f"L0_{r * n + k}", f"{Z[k][r]} * zf"))
    return b


def sweeps(n, A, V, prefix=""):
    """The Jacobi sweeps of (15) on the declared values A(r, c) = L V and
    V(r, c) (the template's jacobi_sweeps: at most 60 sweeps, a rotation
    only where |g| > 4e-16 sqrt(a b), a first-order one where |tan| < 1e-9,
    ended after a sweep whose rotations all had |tan| < 1e-8); prefix: of
    the sweeps' own names."""
    mt = f"{prefix}maxtt"
    sweep = [Decl((mt,)), Set(mt, "0.0")]
    for i in range(n - 1):
        for j in range(i + 1, n):
            q = f"{prefix}j{i}{j}_"
            sweep += [Let(f"{q}a", _sum(f"{A(r, i)} * {A(r, i)}" for r in range(n))),
                      Let(f"{q}b", _sum(f"{A(r, j)} * {A(r, j)}" for r in range(n))),
                      Let(f"{q}g", _sum(f"{A(r, i)} * {A(r, j)}" for r in range(n))),
                      Let(f"{q}rot", f"~({q}g * {q}g <= 1.6e-31 * {q}a * {q}b)")]
            rot = [Let(f"{q}small", f"fabs({q}g) < 1e-9 * fabs({q}b - {q}a)"),
                   Let(f"{q}zeta", f"({q}b - {q}a) / (2.0 * {q}g)"),
                   Let(f"{q}tt", f"sel({q}small, {q}g / ({q}b - {q}a), sel({q}zeta >= 0.0, 1.0, -1.0) / "
                                 f"(fabs({q}zeta) + sqrt(1.0 + {q}zeta * {q}zeta)))"),
                   Let(f"{q}cs", f"sel({q}small, 1.0, 1.0 / sqrt(1.0 + {q}tt * {q}tt))"),
                   Let(f"{q}sn", f"sel({q}small, {q}tt, {q}cs * {q}tt)"),
                   Set(mt, f"sel(fabs({q}tt) > {mt}, fabs({q}tt), {mt})")]
            for X in (A, V):
                for r in range(n):
                    o = f"{q}o{X(r, i)}"
                    rot += [Let(o, X(r, i)),
                            Set(X(r, i), f"{q}cs * {o} - {q}sn * {X(r, j)}"),
                            Set(X(r, j), f"{q}sn * {o} + {q}cs * {X(r, j)}")]
            sweep.append(When(f"{q}rot", tuple(rot)))
    return [Comment("the sweeps; the iteration ends after a sweep whose rotations all had |tan| < 1e-8 "
                    "(or that had none)"),
            Repeat(60, tuple(sweep), f"{mt} < 1e-8")]


def svd(n):
    """(15): the one-sided Jacobi iteration on A = L0 from V = I (the
    template's jacobi_sweeps: at most 60 sweeps, a rotation only where
    |g| > 4e-16 sqrt(a b), a first-order one where |tan| < 1e-9, ended after
    a sweep whose rotations all had |tan| < 1e-8), sigma the column norms,
    then the selection sort by sigma, ascending, V's columns moved along."""
    A = lambda r, c: f"A{r * n + c}"
    V = lambda r, c: f"V{r * n + c}"
    b = [Decl(tuple(A(r, c) for r in range(n) for c in range(n)) + tuple(V(r, c) for r in range(n) for c in range(n)))]
    for r in range(n):
        for c in range(n):
            b += [Set(A(r, c), f"L0_{r * n + c}"), Set(V(r, c), "1.0" if r == c else "0.0")]
    b += sweeps(n, A, V)
    b += [Let(f"sv{k}", f"sqrt({_sum(f'{A(r, k)} * {A(r, k)}' for r in range(n))})") for k in range(n)]
    b.append(Comment("selection sort by sigma, ascending (the first least one), V's columns moved along"))
    s = [f"sv{k}" for k in range(n)]
    cols = [[V(r, k) for r in range(n)] for k in range(n)]
    for i in range(n - 1):
        q = f"so{i}_"
        chosen = _pick(q, [(k, s[k], "<") for k in range(i, n)], b)
        ns, nc = s[:], [c[:] for c in cols]
        e = s[i]
        for idx in range(n - 1, i, -1):
            e = f"sel({chosen[idx - i]}, {s[idx]}, {e})"
        b.append(Let(f"{q}s{i}", e))
        ns[i] = f"{q}s{i}"
        for k in range(i + 1, n):
            b.append(Let(f"{q}s{k}", f"sel({chosen[k - i]}, {s[i]}, {s[k]})"))
            ns[k] = f"{q}s{k}"
        for r in range(n):
            e = cols[i][r]
            for idx in range(n - 1, i, -1):
                e = f"sel({chosen[idx - i]}, {cols[idx][r]}, {e})"
            b.append(Let(f"{q}v{r}_{i}", e))
            nc[i][r] = f"{q}v{r}_{i}"
            for k in range(i + 1, n):
                b.append(Let(f"{q}v{r}_{k}", f"sel({chosen[k - i]}, {cols[i][r]}, {cols[k][r]})"))
                nc[k][r] = f"{q}v{r}_{k}"
        s, cols = ns, nc
    b += [Let(f"sg{k}", s[k]) for k in range(n)]
    b += [Let(f"W{r * n + k}", cols[k][r]) for k in range(n) for r in range(n)]
    return b


def decide(n):
    """(16), (48), (19), (21), (31), (33), (49)-(51): the case (VI here) and
    the two kept candidates."""
    nm = _Names(n)
    b = [Comment("decide: (16) pure rotation, (48) case III, (19) the middle singular values equal")]
    b += [Let(f"sigma{k}", f"sg{k} * scale") for k in range(n)]
    b += [Let(f"L_{k}", f"L0_{k} * scale") for k in range(n * n)]
    b += [Out(f"L[{k}]", f"L_{k}") for k in range(n * n)]
    b += [Out(f"sigma[{k}]", f"sigma{k}") for k in range(n)]
    b += [Exit(f"sigma{n - 1} - sigma0 <= tol_eq * sigma{n - 1}", "drop"),
          Exit(f"sigma{n - 2} - sigma1 > tol_eq * sigma{n - 2}", "drop"),
          Comment("(21): delta, the geometric mean of the middle singular values")]
    b += [Let("lg", _sum(f"log(sigma{k})" for k in range(1, n - 1))),
          Let("lgm", f"lg / {float(n - 2)!r}"), Let("delta", "exp(lgm)")]
    names = {"delta": "delta", "d1": "sigma0", "d2": f"sigma{n - 1}", "eps": "ev"}
    names.update({f"out[{k}]": f"sc{k}" for k in range(8)})
    b.append(Comment("(21), (31), (33), (49): lambda, lambda^n eps, kappa_1, kappa_2, w_1^2, w_2^2, g_1, g_2"))
    b += statements(scalar_pairs(n), names, "cs_")
    b += [Let("tol_res", "sel(100.0 * tol_eq > SNM_TOL_RES, 100.0 * tol_eq, SNM_TOL_RES)"),
          Comment("kappa = 1: cases I, II"),
          Exit("(fabs(sc2 - 1.0) <= tol_kappa) | (fabs(sc3 - 1.0) <= tol_kappa)", "drop"),
          Comment("case VI (49), (50)"),
          Let("w1", "sqrt(sel(sc4 > 0.0, sc4, 0.0))"),
          Let("w2", "sqrt(sel(sc5 > 0.0, sc5, 0.0))")]
    b += keep(n, lambda r, c: f"W{r * n + c}", lambda i, r: f"xs{r * nm.m + i}", "drop")
    return b


def program(n: int) -> Program:
    """The common path for n >= 4 (see the module's docstring)."""
    if n < 4:
        raise ValueError("the n = 3 common path is codegen.solve_n3")
    nm = _Names(n)
    m = nm.m
    inputs = {f"X{k}": ("x", k) for k in range(n * m)}
    inputs.update({f"Y{k}": ("y", k) for k in range(n * m)})
    xs = lambda i, r, v="X": f"{'xs' if v == 'X' else 'ys'}{r * m + i}"   # the scaled columns
    body = front(n) + svd(n) + decide(n) + candidate(0, n, xs) + candidate(1, n, xs)
    body.append(Comment("the depths of the given columns: alpha_i 2^-e_i, beta_i 2^-f_i (else the general code)"))
    for j in range(2):
        depths = tuple(Let(f"{v}{j}_{i}", f"{w}{j}_{i} * f{z}{i}") for i in range(m) for v, w, z in (("A", "a", "x"),
                                                                                                    ("B", "b", "y")))
        body.append(Skip(f"ok{j}", depths, tuple(d.name for d in depths)))
        body.append(Exit(f"ok{j} & ~(" + " & ".join(
            f"(A{j}_{i} > 0.0) & (A{j}_{i} < HUGE_VAL) & (B{j}_{i} > 0.0) & (B{j}_{i} < HUGE_VAL)"
            for i in range(m)) + ")", "drop"))
    sols = [{"accept": f"ok{j}",
             "U": [f"U{j}_{k}" for k in range(n * n)], "t": [f"t{j}_{r}" for r in range(n)],
             "p": [f"p{j}_{r}" for r in range(n)], "alpha": [f"A{j}_{i}" for i in range(m)],
             "beta": [f"B{j}_{i}" for i in range(m)], "residual": f"ww{j}"} for j in range(2)]
    return Program(f"solve_n{n}", inputs, body, LABELS, solutions=sols)
