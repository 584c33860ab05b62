"""The whole n = 3 solve of problem (1) as IR statements.

codegen.solve_n3's program is the common path: where a problem leaves it,
the template's general code (templates/snm.c.j2) goes on.  This program is
every path of snm_solve_n3 for columns of moderate length (the front's
SNM_FAST range; other columns are scaled exactly by a power of 2 first, by
the caller, as snm_solve_n3 does):

* the front of the common path (statuses: nonfinite, not in general
  position, inconsistent signs; the label rescale for the caller);
* (15): the closed-form start, the identity where it fails, the one-shot
  first-order sweep where every rotation is tiny, else the Jacobi sweeps,
  then the sort (the template's start_n3, oneshot_n3, jacobi_sweeps, sort3);
* (16), (48): the families, pure rotation and case III, with a point of the
  cone of (16) and the member (47) through it (the template's cone_point and
  member);
* (21)-(51): cases I and II (kappa = 1, one candidate) and VI (two), a pair of
  candidates left undecided by x_0 (p^T x_0 = 0), the checks (40), (37), (1);
* the statuses of every way out, and the error estimate of each solution.

Guards that end the problem are Exits; the paths that the general code
takes in branches are here masks and selects, with the family's statements
in a Skip.  Printed as scalar code: tests/test_complete.py prints it as C
beside the generated solver and checks it against snm_solve_n3 (statuses,
cases and counts the same; solutions within their error estimates).  Where
the template's arithmetic differs (the cone point from X^-1 where the
template solves by LU, the error estimate of codegen.condition's
statements for every case) the results differ in their last bits.
"""
from __future__ import annotations

from . import solve_general as sg, solve_n3 as s3
from .candidates import candidate
from .condition import error_statements
from .ir import Comment, Decl, Exit, Let, Out, Program, Set, Skip
from .solve_general import _pick, sweeps
from .sympy_blocks import scalar_pairs, statements

N, M = s3.N, s3.M
X = s3.X

#: the statuses the program ends in by a guard (the label is the status's name), and rescale: the caller
#: scales the columns exactly and solves again (n = 3: columns outside the front's range; n >= 4: a column
#: whose largest entry is zero, subnormal or not below 2^1022)
LABELS = {"nonfinite": "leave", "rescale": "leave", "not_general_position": "leave", "inconsistent_signs": "leave"}
#: n >= 4 also ends in the statuses of (19)
LABELS_GENERAL = dict(LABELS, no_real_intersection="leave", multiplicity_fails="leave")


def _xs(n):
    """the names of the columns the n >= 4 program works on (scaled by powers of 2)"""
    m = n + 1
    return lambda i, r, v="X": f"{'xs' if v == 'X' else 'ys'}{r * m + i}"


def front_general(n):
    """solve_general.front for every problem: its guards in the template's
    order (a column out of range, non-finite data, the LU solves and the
    condition estimate, then the signs (5), then det L), the result's
    fields written where the template writes them."""
    body, conds, outs = [], [], []
    for st in sg.front(n):
        if isinstance(st, Exit):
            conds.append(f"gx{len(conds)}")
            body.append(Let(conds[-1], st.cond))
        elif isinstance(st, Out):
            outs.append(st)
        else:
            body.append(st)
    # the front's guards, in the order it meets them: finiteness, one per column, the LU solves of X and Y,
    # the signs, the LU solve of X^T, the condition estimate, det
    m = n + 1
    fin, cols, lu, signs, luz, cnd, det = conds[0], conds[1:1 + 2 * m], *conds[1 + 2 * m:]
    eps = [o for o in outs if o.field == "eps"]
    rest = [o for o in outs if o.field != "eps"]
    return body + [Exit(" | ".join(cols), "rescale"), Exit(fin, "nonfinite"),
                   Exit(f"{lu} | {luz} | {cnd}", "not_general_position")] + rest + \
        [Exit(signs, "inconsistent_signs")] + eps + [Exit(det, "not_general_position")]


def _sum(terms):
    return " + ".join(terms)


def soft(body, flag):
    """body with its guards turned into the mask flag (where some guard would
    have left): the statements go on everywhere, flag says where they may not
    be used."""
    out, conds = [], []
    for st in body:
        if isinstance(st, Exit):
            conds.append(f"{flag}_{len(conds)}")
            out.append(Let(conds[-1], st.cond))
        else:
            out.append(st)
    return out + [Let(flag, " | ".join(conds))]


def svd():
    """(15) for every problem: the start (the identity where it fails or is not
    orthonormal to rounding), the first-order sweep where every rotation is
    tiny, else the sweeps; then sort3.  Results sg0..sg2, W0..W8."""
    b = [Comment("(15): the closed-form start, the identity where it fails")]
    b += soft(s3.start("identity"), "sbad")
    orth = s3.ORTH_TEST.replace("V[", "V").replace("]", "")
    b += [Let("orth", orth),
          Let("ident", "sbad | ~(orth < SNM_ORTH)")]
    b += [Let(f"Vo{k}", f"sel(ident, {1.0 if k in (0, 4, 8) else 0.0}, V{k})") for k in range(N * N)]
    gram, tiny, step = s3.first_order(lambda k: f"Vo{k}", lambda k: f"W1_{k}", lambda k: f"s1_{k}")
    b += gram + [Let("tiny", tiny)] + step
    # else the sweeps (jacobi_sweeps) on A = L0 Vo from Vo
    Aj = lambda r, c: f"jA{r * N + c}"
    Vj = lambda r, c: f"jV{r * N + c}"
    body = [Decl(tuple(Aj(r, c) for r in range(N) for c in range(N)) + tuple(Vj(r, c) for r in range(N)
                                                                         for c in range(N)))]
    for k in range(N * N):
        body += [Set(f"jA{k}", f"A{k}"), Set(f"jV{k}", f"Vo{k}")]
    body += sweeps(N, Aj, Vj, "j")
    body += [Let(f"s2_{k}", f"sqrt({_sum(f'{Aj(r, k)} * {Aj(r, k)}' for r in range(N))})") for k in range(N)]
    body += [Let(f"W2_{k}", f"jV{k}") for k in range(N * N)]
    keep = tuple([f"s2_{k}" for k in range(N)] + [f"W2_{k}" for k in range(N * N)])
    b += [Comment("else the Jacobi sweeps"), Skip("~tiny", tuple(body), keep)]
    s = [f"sel(tiny, s1_{k}, s2_{k})" for k in range(N)]
    b += [Let(f"su{k}", s[k]) for k in range(N)]
    b += [Let(f"Wu{k}", f"sel(tiny, W1_{k}, W2_{k})") for k in range(N * N)]
    b.append(Comment("sort3: compare-swap (0, 1), (1, 2), (0, 1), V's columns moved along"))
    sig = [f"su{k}" for k in range(N)]
    cols = [[f"Wu{r * N + k}" for r in range(N)] for k in range(N)]
    for step, (i, j) in enumerate(((0, 1), (1, 2), (0, 1))):
        q = f"st{step}_"
        b.append(Let(f"{q}sw", f"{sig[j]} < {sig[i]}"))
        b += [Let(f"{q}s{i}", f"sel({q}sw, {sig[j]}, {sig[i]})"), Let(f"{q}s{j}", f"sel({q}sw, {sig[i]}, {sig[j]})")]
        nc = [c[:] for c in cols]
        for r in range(N):
            b += [Let(f"{q}v{r}_{i}", f"sel({q}sw, {cols[j][r]}, {cols[i][r]})"),
                  Let(f"{q}v{r}_{j}", f"sel({q}sw, {cols[i][r]}, {cols[j][r]})")]
            nc[i][r], nc[j][r] = f"{q}v{r}_{i}", f"{q}v{r}_{j}"
        sig[i], sig[j] = f"{q}s{i}", f"{q}s{j}"
        cols = nc
    b += [Let(f"sg{k}", sig[k]) for k in range(N)]
    b += [Let(f"W{r * N + k}", cols[k][r]) for k in range(N) for r in range(N)]
    return b


def decide(n=N):
    """(16), (48), (19), (21), (31), (33), (49)-(51): the family mask, the
    statuses of (19) (n >= 4), the case and up to two kept candidates in the
    template's order (u{j}, p{j}, where cv{j} holds)."""
    W = lambda r, c: f"W{r * n + c}"
    x0 = (lambda r: X(0, r)) if n == 3 else (lambda r: _xs(n)(0, r))
    b = [Comment("decide: (16) pure rotation, (48) case III" + ("; for n = 3 (19) holds by itself" if n == 3 else ""))]
    b += [Let(f"sigma{k}", f"sg{k} * scale") for k in range(n)]
    b += [Let(f"L_{k}", f"L0_{k} * scale") for k in range(n * n)]
    b += [Out(f"L[{k}]", f"L_{k}") for k in range(n * n)]
    b += [Out(f"sigma[{k}]", f"sigma{k}") for k in range(n)]
    b.append(Let("fam", f"sigma{n - 1} - sigma0 <= tol_eq * sigma{n - 1}"))
    if n == 3:
        delta = "sigma1"
    else:
        b += [Comment("(19): the n-2 middle singular values equal (erratum_19_which_delta)"),
              Let("mult", f"sigma{n - 2} - sigma1 > tol_eq * sigma{n - 2}"),
              Let("nri", f"(sigma{n - 3} - sigma0 <= tol_eq * sigma{n - 3}) | "
                         f"(sigma{n - 1} - sigma2 <= tol_eq * sigma{n - 1})"),
              Exit("~fam & mult & nri", "no_real_intersection"),
              Exit("~fam & mult", "multiplicity_fails"),
              Comment("(21): delta, the geometric mean of the middle singular values"),
              Let("lg", _sum(f"log(sigma{k})" for k in range(1, n - 1))),
              Let("lgm", f"lg / {float(n - 2)!r}"), Let("delta", "exp(lgm)")]
        delta = "delta"
    names = {"delta": delta, "d1": "sigma0", "d2": f"sigma{n - 1}", "eps": "ev"}
    names.update({f"out[{k}]": f"sc{k}" for k in range(8)})
    b.append(Comment("(21), (31), (33), (49): lambda, lambda^n eps, kappa_1, kappa_2, w_1^2, w_2^2, g_1, g_2"))
    b += statements(scalar_pairs(n), names, "cs_")
    b += [Let("tol_res", "sel(100.0 * tol_eq > SNM_TOL_RES, 100.0 * tol_eq, SNM_TOL_RES)"),
          Comment("kappa = 1: case I (38), case II; else case VI (49), (50)"),
          Let("c1", "fabs(sc2 - 1.0) <= tol_kappa"),
          Let("c2", "~c1 & (fabs(sc3 - 1.0) <= tol_kappa)"),
          Let("c6", "~c1 & ~c2"),
          Let("w1", "sqrt(sel(sc4 > 0.0, sc4, 0.0))"),
          Let("w2", "sqrt(sel(sc5 > 0.0, sc5, 0.0))"),
          Comment("pair 0: (1, 0) / (-1, 0) in case I, (0, 1) / (0, -1) in case II, (w1, w2) / (-w1, -w2) in VI; "
                  "pair 1 (VI): (w1, -w2) / (-w1, w2); the sign of p^T x_0 keeps one of each"),
          Let("a0p", "sel(c1, 1.0, sel(c2, 0.0, w1))"), Let("b0p", "sel(c1, 0.0, sel(c2, 1.0, w2))"),
          Let("a0n", "sel(c1, -1.0, sel(c2, 0.0, -w1))"), Let("b0n", "sel(c1, 0.0, sel(c2, -1.0, -w2))"),
          Let("nw2", "-w2")]
    for k, (wa, wb) in enumerate((("a0p", "b0p"), ("w1", "nw2"))):
        b += [Let(f"pa{k}", f"sc6 * {wa}"), Let(f"pb{k}", f"sc7 * {wb}"),
              Let(f"kv{k}", _sum(f"({W(r, 0)} * pa{k} + {W(r, n - 1)} * pb{k}) * {x0(r)}" for r in range(n)))]
    b += [Let("m0", "kv0 > 0.0"), Let("m1", "kv1 > 0.0"),
          Let("vA", "kv0 != 0.0"), Let("vB", "c6 & (kv1 != 0.0)"),
          Let("Aa", "sel(m0, a0p, a0n)"), Let("Ab", "sel(m0, b0p, b0n)"),
          Let("Ba", "sel(m1, w1, -w1)"), Let("Bb", "sel(m1, nw2, w2)"),
          Comment("the kept candidates in the order of their numbers (0 = pair 0's first, 1, 2 pair 1's, "
                  "3 = pair 0's second)"),
          Let("first", "vA & (m0 | ~vB)"),
          Let("ua0", "sel(first, Aa, Ba)"), Let("ub0", "sel(first, Ab, Bb)"),
          Let("ua1", "sel(first, Ba, Aa)"), Let("ub1", "sel(first, Bb, Ab)"),
          Let("cv0", "(vA | vB) & ~fam"), Let("cv1", "vA & vB & ~fam")]
    for j in range(2):
        b += [Let(f"qa{j}", f"sc6 * ua{j}"), Let(f"qb{j}", f"sc7 * ub{j}")]
        for r in range(n):
            b += [Let(f"u{j}_{r}", f"{W(r, 0)} * ua{j} + {W(r, n - 1)} * ub{j}"),
                  Let(f"p{j}_{r}", f"{W(r, 0)} * qa{j} + {W(r, n - 1)} * qb{j}")]
    return b


def _check(pre, U, t, p, body, n=N, X=X):
    """accept_careful and depths_ok of the template for (U, t, p) on the M
    points (moderate: the caller's columns are): masks {pre}ok, the depths
    {pre}a{i}, {pre}b{i}, the residual {pre}res, the squared depth factor
    {pre}df."""
    b = body
    b += [Let(f"{pre}pp", _sum(f"{p(r)} * {p(r)}" for r in range(n))),
          Let(f"{pre}dt2", f"SNM_TOL_DEPTH * SNM_TOL_DEPTH * {pre}pp")]
    dok, dfs, oks = [], [], []
    b += [Decl((f"{pre}res2",)), Set(f"{pre}res2", "0.0"), Decl((f"{pre}fin",)), Set(f"{pre}fin", "0.0")]
    for i in range(n + 1):
        q = f"{pre}{i}_"
        x = [X(i, r) for r in range(n)]
        y = [X(i, r, "Y") for r in range(n)]
        b += [Let(f"{q}px", _sum(f"{p(r)} * {x[r]}" for r in range(n))),
              Let(f"{q}dok", f"({q}px > 0.0) & ({q}px * {q}px > {pre}dt2 * na{i})"),
              Let(f"{q}df", f"{pre}pp * na{i} / ({q}px * {q}px)"),
              Let(f"{pre}a{i}", f"1.0 / {q}px")]
        b += [Let(f"{q}q{r}", f"{t(r)} + {pre}a{i} * ({_sum(f'{U(r, c)} * {x[c]}' for c in range(n))})")
              for r in range(n)]
        b += [Let(f"{q}yy", _sum(f"{y[r]} * {y[r]}" for r in range(n))),
              Let(f"{q}yi", _sum(f"{y[r]} * {q}q{r}" for r in range(n))),
              Let(f"{pre}b{i}", f"{q}yi / {q}yy")]
        b += [Let(f"{q}e{r}", f"{q}q{r} - {pre}b{i} * {y[r]}") for r in range(n)]
        b += [Let(f"{q}ee", _sum(f"{q}e{r} * {q}e{r}" for r in range(n))),
              Let(f"{q}sz", _sum(f"{q}q{r} * {q}q{r}" for r in range(n))),
              Let(f"{q}rr", f"{q}ee / sel({q}sz > 1.0, {q}sz, 1.0)"),
              Set(f"{pre}res2", f"sel({q}rr > {pre}res2, {q}rr, {pre}res2)"),
              Set(f"{pre}fin", f"{pre}fin + {q}rr * 0.0 + {pre}a{i} * 0.0 + {pre}b{i} * 0.0")]
        dok.append(f"{q}dok")
        oks.append(f"({pre}b{i} > 0.0)")
        dfs.append(f"{q}df")
    b += [Decl((f"{pre}dfm",)), Set(f"{pre}dfm", "1.0")]
    b += [Set(f"{pre}dfm", f"sel({d} > {pre}dfm, {d}, {pre}dfm)") for d in dfs]
    b += [Decl((f"{pre}worst",)), Set(f"{pre}worst", "0.0")]
    for r in range(n):
        for c in range(r, N):
            g = f"{pre}g{r}{c}"
            b += [Let(g, f"fabs({_sum(f'{U(k, r)} * {U(k, c)}' for k in range(n))}{' - 1.0' if r == c else ''})"),
                  Set(f"{pre}worst", f"sel({g} <= {pre}worst, {pre}worst, {g})")]   # (a NaN is kept)
    b += [Let(f"{pre}rs", f"sqrt({pre}res2)"),
          Let(f"{pre}res", f"sel({pre}rs > {pre}worst, {pre}rs, {pre}worst)"),
          Let(f"{pre}fin2", f"{pre}fin + " + _sum(f"{U(k // n, k % n)} * 0.0" for k in range(n * n)) + " + "
              + _sum(f"{t(r)} * 0.0 + {p(r)} * 0.0" for r in range(n))),
          Let(f"{pre}ok", " & ".join(dok + oks + [f"({pre}res <= tol_res)", f"({pre}fin2 == 0.0)"])),
          Let(f"{pre}df", f"{pre}dfm")]
    return b


def family(n=N, X=X, c=None, xinv=None):
    """(16), (48): the cone point q (q^T x_i > 0 for every i) of the template's
    cone_point from c = X^-1 x_n and X^-1 (the front's: c the names of c_k,
    xinv(k, r) those of row k of X^-1), -q for eps = -1, and the member (47)
    through it: U = L, t = 0, p = q (pure rotation) or U = L (I - 2 u u^T),
    t = U u, p = -2 u, u = q / |q| (case III), with every condition of (1).
    Masks fz (no cone: the first n+1 points positively span R^n), fcone,
    fok; the solution's values f*."""
    m = n + 1
    c = c or [f"xc{k}" for k in range(n)]
    xinv = xinv or (lambda k, r: f"xi{k}_{r}")
    b = [Comment("the cone point: c = X^-1 x_n, k its first largest entry; q = X^-T w, w_k = (1 + sum_{j != k} "
                 "|c_j|) / c_k, w_j = 1 (so q^T x_j = w_j > 0, q^T x_n = w^T c > 0)")]
    chosen = _pick("fk", [(k, c[k], ">") for k in range(n)], b)
    b.append(Let("fz", "~(fkbest > 0.0)"))
    s = _sum(f"fabs({c[j]})" for j in range(n) if j != n - 1)
    for k in range(n - 2, -1, -1):
        s = f"sel({chosen[k]}, {_sum(f'fabs({c[j]})' for j in range(n) if j != k)}, {s})"
    b += [Let("fs", s), Let("fwk", "(1.0 + fs) / fkbest")]
    b += [Let(f"fw{j}", f"sel({chosen[j]}, fwk, 1.0)") for j in range(n)]
    b += [Let(f"fq{r}", _sum(f"fw{j} * {xinv(j, r)}" for j in range(n))) for r in range(n)]
    b += [Let("fnq", _sum(f"fq{r} * fq{r}" for r in range(n)))]
    cone = ["(fnq > 0.0)", "(fnq < HUGE_VAL)"]
    for i in range(m):
        b.append(Let(f"fv{i}", _sum(f"fq{r} * {X(i, r)}" for r in range(n))))
        cone.append(f"(fv{i} > 0.0) & (fv{i} * fv{i} > SNM_TOL_DEPTH * SNM_TOL_DEPTH * fnq * na{i})")
    b += [Let("fcone", " & ".join(cone)),
          Comment("eps = -1: -q; the member (47)"),
          Let("fpure", "ev > 0.0")]
    b += [Let(f"fqs{r}", f"sel(fpure, fq{r}, -fq{r})") for r in range(n)]
    b += [Let("fnu", f"sqrt({_sum(f'fqs{r} * fqs{r}' for r in range(n))})"),
          Let("fnuok", "(fnu > 0.0) & (fnu < HUGE_VAL)")]
    b += [Let(f"fu{r}", f"fqs{r} / fnu") for r in range(n)]
    for r in range(n):
        for cc in range(n):
            terms = [f"L_{r * n + k} * ({'1.0' if k == cc else '0.0'} - 2.0 * fu{k} * fu{cc})" for k in range(n)]
            b.append(Let(f"fM{r * n + cc}", _sum(terms)))
    b += [Let(f"fU{k}", f"sel(fpure, L_{k}, fM{k})") for k in range(n * n)]
    b += [Let(f"ft{r}", f"sel(fpure, 0.0, {_sum(f'fU{r * n + cc} * fu{cc}' for cc in range(n))})") for r in range(n)]
    b += [Let(f"fp{r}", f"sel(fpure, fqs{r}, -2.0 * fu{r})") for r in range(n)]
    b = _check("fc", lambda r, cc: f"fU{r * n + cc}", lambda r: f"ft{r}", lambda r: f"fp{r}", b, n, X)
    b += [Let("fok", "fcone & ~fz & (fpure | fnuok) & fcok"),
          Let("fe", "cond * DBL_EPSILON * sqrt(fcdf)"),
          Let("ferr", "sel(fe < HUGE_VAL, fe, HUGE_VAL)")]
    return b


def program(n: int = N) -> Program:
    """The whole solve for n (see the module's docstring)."""
    m = n + 1
    inputs = {f"X{k}": ("x", k) for k in range(n * m)}
    inputs.update({f"Y{k}": ("y", k) for k in range(n * m)})
    if n == 3:
        body, Xn, fam_args = s3.front() + svd() + decide(), X, {}
    else:
        Xn = _xs(n)
        body = front_general(n) + sg.svd(n) + decide(n)
        fam_args = {"c": [f"lxz{k}_0" for k in range(n)], "xinv": lambda k, r: f"lxz{k}_{r + 1}"}
    body += candidate(0, n, Xn, "cv0") + candidate(1, n, Xn, "cv1")
    fam = family(n, Xn, **fam_args)
    keep = tuple([f"fU{k}" for k in range(n * n)] + [f"ft{r}" for r in range(n)] + [f"fp{r}" for r in range(n)]
                 + [f"fca{i}" for i in range(m)] + [f"fcb{i}" for i in range(m)]
                 + ["fcres", "ferr", "fok", "fz", "fcone"])
    body.append(Comment("the families (16), (48): the cone point and the member (47)"))
    body.append(Skip("fam", tuple(fam), keep))
    body += [Let("w1c", "sel(c1, 1.0, sel(c2, 0.0, w1))"), Let("w2c", "sel(c1, 0.0, sel(c2, 1.0, w2))")]
    err, ernames = error_statements(n, [f"sigma{k}" for k in range(n)], "w1c", "w2c", "sc6", "sc7",
                                    "sigma1" if n == 3 else "delta",
                                    [(f"pp{j}", [(f"px{j}_{i}", f"na{i}") for i in range(m)]) for j in range(2)])
    body += err
    depth = {"f": ("fca", "fcb"), 0: ("a0_", "b0_"), 1: ("a1_", "b1_")}
    if n > 3:
        body.append(Comment("the depths of the given columns: alpha_i 2^-e_i, beta_i 2^-f_i (a solution whose "
                            "depths leave double's range is dropped)"))
        for j, (a, bb) in depth.items():
            pre = f"D{j}_"
            body += [Let(f"{pre}a{i}", f"{a}{i} * fx{i}") for i in range(m)]
            body += [Let(f"{pre}b{i}", f"{bb}{i} * fy{i}") for i in range(m)]
            body.append(Let(f"{pre}ok", " & ".join(f"({pre}{v}{i} > 0.0) & ({pre}{v}{i} < HUGE_VAL)"
                                                  for i in range(m) for v in "ab")))
        depth = {j: (f"D{j}_a", f"D{j}_b") for j in depth}
        okf, ok0, ok1 = "fok & Df_ok", "ok0 & D0_ok", "ok1 & D1_ok"
    else:
        okf, ok0, ok1 = "fok", "ok0", "ok1"
    body += [Out("kase", "sel(fam, sel(ev > 0.0, SNM_CASE_PURE_ROTATION, SNM_CASE_III), "
                         "sel(c1, SNM_CASE_I, sel(c2, SNM_CASE_II, SNM_CASE_VI)))"),
             Out("family", "sel(fam, 1, 0)"),
             Let("fam_ok", f"fam & {okf}"), Let("ok0c", f"{ok0} & ~fam"), Let("ok1c", f"{ok1} & ~fam"),
             Comment("the status where no solution is left: the family's reason, else no positive depths"),
             Let("fcode", "sel(fam & fz, SNM_NO_POSITIVE_DEPTHS, sel(fam & ~fcone, SNM_FAMILY_MEMBER_NOT_FOUND, "
                          "SNM_NO_POSITIVE_DEPTHS))")]
    sols = [{"accept": "fam_ok", "U": [f"fU{k}" for k in range(n * n)], "t": [f"ft{r}" for r in range(n)],
             "p": [f"fp{r}" for r in range(n)], "alpha": [f"{depth['f'][0]}{i}" for i in range(m)],
             "beta": [f"{depth['f'][1]}{i}" for i in range(m)], "residual": "fcres", "error": "ferr"}]
    sols += [{"accept": f"ok{j}c",
              "U": [f"U{j}_{k}" for k in range(n * n)], "t": [f"t{j}_{r}" for r in range(n)],
              "p": [f"p{j}_{r}" for r in range(n)], "alpha": [f"{depth[j][0]}{i}" for i in range(m)],
              "beta": [f"{depth[j][1]}{i}" for i in range(m)], "residual": f"ww{j}", "error": ernames[j]}
             for j in range(2)]
    return Program(f"complete_n{n}", inputs, body, LABELS if n == 3 else LABELS_GENERAL, resume=["fcode"],
                   solutions=sols)
