"""The candidates of (49)-(51) and their checks (40), (37), (1), as IR
statements shared by the common paths of n = 3 (codegen.solve_n3) and of
n >= 4 (codegen.solve_general)."""
from __future__ import annotations

from .ir import Comment, Decl, Let, Set, Skip, Exit
from .sympy_blocks import motion_pairs, statements


def _sum(terms):
    return " + ".join(terms)


def keep(n, W, x, label):
    """The candidates 0 = (w1, w2) and 1 = (w1, -w2), 3 and 2 their
    negatives (-u, -p, the same U): the sign of p^T x_0 keeps one of each
    pair, in candidate order; p = V^T (g1 w1, 0.., g2 w2), u = V^T (w1, 0.., w2)
    from V's first and last columns W(r, 0), W(r, n - 1)."""
    last = n - 1
    b = [Comment("candidates 0 = (w1, w2) and 1 = (w1, -w2); 3, 2 their negatives (-u, -p, the same U): "
                 "the sign of p^T x_0 keeps one of each pair")]
    for k, wb in ((0, "w2"), (1, "-w2")):
        b += [Let(f"pa{k}", "sc6 * w1"), Let(f"pb{k}", f"sc7 * {wb}"),
              Let(f"kv{k}", _sum(f"({W(r, 0)} * pa{k} + {W(r, last)} * pb{k}) * {x(0, r)}" for r in range(n)))]
    b += [Exit("(kv0 == 0.0) | (kv1 == 0.0)", label),
          Comment("kept, in order: kv0 > 0: 0 and (kv1 > 0 ? 1 : 2); else (kv1 > 0 ? 1 : 2) and 3"),
          Let("m0", "kv0 > 0.0"), Let("m1", "kv1 > 0.0"),
          Let("ua0", "sel(m0 | m1, w1, -w1)"), Let("ub0", "sel(m0 | ~m1, w2, -w2)"),
          Let("ua1", "sel(m0 & m1, w1, -w1)"), Let("ub1", "sel(m0 & ~m1, w2, -w2)")]
    for j in range(2):
        b += [Let(f"qa{j}", f"sc6 * ua{j}"), Let(f"qb{j}", f"sc7 * ub{j}")]
        b.append(Comment(f"(31), (51), (37): candidate {j}: p = V^T (g1 w1, 0, g2 w2), u = V^T (w1, 0, w2)"))
        for r in range(n):
            b += [Let(f"u{j}_{r}", f"{W(r, 0)} * ua{j} + {W(r, last)} * ub{j}"),
                  Let(f"p{j}_{r}", f"{W(r, 0)} * qa{j} + {W(r, last)} * qb{j}")]
    return b


def motion(j, n):
    """(37) for candidate j: U{j}_k, t{j}_r from L_k, u{j}_r, p{j}_r and
    lambda, lambda^n eps (sc0, sc1), the SymPy block of sympy_blocks."""
    names = {f"L[{k}]": f"L_{k}" for k in range(n * n)}
    names.update({f"u[{r}]": f"u{j}_{r}" for r in range(n)})
    names.update({f"p[{r}]": f"p{j}_{r}" for r in range(n)})
    names.update({"lam": "sc0", "lamn_eps": "sc1"})
    names.update({f"U[{k}]": f"U{j}_{k}" for k in range(n * n)})
    names.update({f"t[{r}]": f"t{j}_{r}" for r in range(n)})
    return statements(motion_pairs(n), names, f"mo{j}_")


def candidate(j, n, X, valid=None):
    """solve_candidate j: (40), (37) and every condition of (1); ok{j} its
    mask.  n: the dimension (the n >= 4 common path, codegen.solve_general,
    shares these statements); X(i, r, v): the names of coordinate r of
    point i of x (v = "X") or y ("Y"); valid: a mask of where candidate j
    exists (None: everywhere)."""
    N, M = n, n + 1
    p = lambda r: f"p{j}_{r}"
    b = [Comment(f"candidate {j}: (40) p^T x_i > tol |p| |x_i|, (37), every condition of (1)"),
         Let(f"pp{j}", _sum(f"{p(r)} * {p(r)}" for r in range(N))),
         Let(f"dt2_{j}", f"SNM_TOL_DEPTH * SNM_TOL_DEPTH * pp{j}")]
    for i in range(M):
        b.append(Let(f"px{j}_{i}", _sum(f"{p(r)} * {X(i, r)}" for r in range(N))))
    b += [Decl((f"ok{j}", ), "mask"),
          Set(f"ok{j}", " & ".join(([valid] if valid else []) +
                                   [f"(px{j}_{i} * fabs(px{j}_{i}) > dt2_{j} * na{i})" for i in range(M)])),
          Decl((f"ww{j}",))]
    head, b = b, []
    b += motion(j, N)
    U = lambda r, c: f"U{j}_{r * N + c}"
    t = lambda r: f"t{j}_{r}"
    b += [Decl((f"res2_{j}",)), Set(f"res2_{j}", "0.0")]
    for i in range(M):
        x = [X(i, r) for r in range(N)]
        y = [X(i, r, "Y") for r in range(N)]
        pre = f"c{j}_{i}_"
        body = [Let(f"a{j}_{i}", f"1.0 / px{j}_{i}")]
        body += [Let(f"{pre}q{r}", f"{t(r)} + a{j}_{i} * ({_sum(f'{U(r, c)} * {x[c]}' for c in range(N))})")
                 for r in range(N)]
        body.append(Let(f"b{j}_{i}", f"({_sum(f'{y[r]} * {pre}q{r}' for r in range(N))}) * inb{i}"))
        body += [Let(f"{pre}e{r}", f"{pre}q{r} - b{j}_{i} * {y[r]}") for r in range(N)]
        body += [Let(f"{pre}ee", _sum(f"{pre}e{r} * {pre}e{r}" for r in range(N))),
                 Let(f"{pre}sz", _sum(f"{pre}q{r} * {pre}q{r}" for r in range(N))),
                 Let(f"{pre}rr", f"{pre}ee / sel({pre}sz > 1.0, {pre}sz, 1.0)"),
                 Set(f"ok{j}", f"ok{j} & (b{j}_{i} > 0.0) & ({pre}rr <= tol_res * tol_res)"),
                 Set(f"res2_{j}", f"sel({pre}rr > res2_{j}, {pre}rr, res2_{j})")]
        b += body
    b.append(Comment("U^T U = I"))
    b.append(Set(f"ww{j}", f"sqrt(res2_{j})"))
    for k, (r, c) in enumerate((r, c) for r in range(N) for c in range(r, N)):
        e = _sum(f"{U(q, r)} * {U(q, c)}" for q in range(N)) + (" - 1.0" if r == c else "")
        b += [Let(f"g{j}_{k}", f"fabs({e})"),
              Set(f"ok{j}", f"ok{j} & (g{j}_{k} <= tol_res)"),
              Set(f"ww{j}", f"sel(g{j}_{k} > ww{j}, g{j}_{k}, ww{j})")]
    keep = [f"U{j}_{k}" for k in range(N * N)] + [f"t{j}_{r}" for r in range(N)] + \
        [f"a{j}_{i}" for i in range(M)] + [f"b{j}_{i}" for i in range(M)]
    return head + [Comment("(37) and (1) only for a candidate that passed (40)"), Skip(f"ok{j}", tuple(b), tuple(keep))]
