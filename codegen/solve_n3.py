"""The n = 3 solve of problem (1) on its common path, as IR statements.

The common path is what a generic problem takes: finite columns of
moderate length, general position, consistent signs (5), the closed-form
start of the Jacobi iteration of (15) finished in one first-order step,
distinct singular values, case VI (49)-(51), two candidates kept by the
sign of p^T x_0.  Every other way out is a guard: in the front (statuses,
a rescaling) the problem is solved again by the general code from the
start ("leave"); after it, the general code goes on from the front's
values (L0 = L / scale, |x_i|^2, 1 / |y_i|^2: "resume"), exactly as the
scalar solve would.

The one program is printed as the scalar solve_core of snm_solve_n3, as
the lane-parallel solve_lanes of snm_solve_batch_n3 and as the numpy batch's
common path (codegen.printers), so the lanes compute what the scalar code
computes, operation by operation.  The expressions of (21)-(51) and (37)
are the SymPy blocks of codegen.sympy_blocks; the trigonometry of the
start is codegen.fits.
"""
from __future__ import annotations

import re

from . import fits
from .candidates import candidate, keep
from .condition import error_statements, statements as condition_statements
from .ir import Comment, Decl, Exit, Let, Out, Program, Set, When
from .sympy_blocks import scalar_pairs, statements

N, M = 3, 4

#: constants of the common path: name -> C literal (the n = 3 C file #defines them)
CONSTANTS = {"SNM_FAST_LO": "0x1p-60", "SNM_FAST_HI": "0x1p60", "SNM_ORTH": "1e-14", "SNM_H_REFINE": "0.01"}

#: the guards' labels: leave (solve again from the start) or resume (go on from the front's values)
LABELS = {"nonfinite": "leave", "rescale": "leave", "not_general_position": "leave",
          "inconsistent_signs": "leave", "resume": "resume"}


def X(i, r, v="X"):
    """coordinate r of point i of x (v = "X") or y ("Y"): input X{r M + i}"""
    return f"{v}{r * M + i}"


def _sum(terms):
    return " + ".join(terms)


def _estrin(prefix, coef, t):
    """Estrin's scheme (fits.ESTRIN) for the polynomial coef at t, inline;
    returns (statements, name of the value)."""
    def sub(e):
        e = re.sub(r"c\[(\d+)\]", lambda m: repr(coef[int(m.group(1))]), e)
        return re.sub(r"\b(t2|t4|t8|q[0-3]|hi|t)\b", lambda m: t if m.group(1) == "t" else prefix + m.group(1), e)
    body = [Let(prefix + name, sub(expr)) for name, expr in fits.ESTRIN]
    body.append(Let(prefix + "hi", sub(fits.ESTRIN_HI[len(coef)])))
    body.append(Let(prefix + "val", sub(fits.ESTRIN_OUT)))
    return body, prefix + "val"


def _eigvec3(prefix, lam):
    """fits.EIGVEC3 for eigenvalue lam of S = (s0 s1 s2 s3 s4 s5): the
    longest cross product of two rows of S - lam I, normalised; returns
    (statements, [v0, v1, v2], mask of failure)."""
    body = []
    for line in fits.EIGVEC3:
        for part in line.split(", "):
            name, expr = (x.strip() for x in part.split("="))
            expr = re.sub(r"s\[(\d)\]", r"s\1", expr)
            expr = re.sub(r"\b(lam|[abc][0-2]|[uvw][0-2]|n[uvw])\b",
                          lambda m: lam if m.group(1) == "lam" else prefix + m.group(1), expr)
            body.append(Let(prefix + name, expr))
    P = prefix
    body += [Let(P + "bu", f"({P}nu >= {P}nv) & ({P}nu >= {P}nw)"),
             Let(P + "bv", f"~{P}bu & ({P}nv >= {P}nw)"),
             Let(P + "f0", f"sel({P}bu, {P}nu, sel({P}bv, {P}nv, {P}nw))"),
             Let(P + "bad", f"~(({P}f0 > 0.0) & ({P}f0 < HUGE_VAL))"),
             Let(P + "f", f"1.0 / sqrt({P}f0)")]
    out = []
    for r in range(N):
        body.append(Let(f"{P}e{r}", f"{P}f * sel({P}bu, {P}u{r}, sel({P}bv, {P}v{r}, {P}w{r}))"))
        out.append(f"{P}e{r}")
    return body, out, P + "bad"


def front():
    """(1), (4), (5), (2): from the columns to L0 = L / scale (front_n3)."""
    b = [Comment("the squared lengths, moderate (else a rescaling)")]
    for i in range(M):
        b.append(Let(f"na{i}", _sum(f"{X(i, r)} * {X(i, r)}" for r in range(N))))
        b.append(Let(f"nb{i}", _sum(f"{X(i, r, 'Y')} * {X(i, r, 'Y')}" for r in range(N))))
    b.append(Let("sum", _sum(f"(na{i} + nb{i})" for i in range(M))))
    b.append(Exit("~(sum < HUGE_VAL)", "nonfinite"))
    b.append(Decl(("lo", "hi")))
    b += [Set("lo", "na0"), Set("hi", "na0")]
    for i in range(M):
        for v in ("na", "nb"):
            b += [Set("lo", f"sel({v}{i} < lo, {v}{i}, lo)"), Set("hi", f"sel({v}{i} > hi, {v}{i}, hi)")]
    b.append(Exit("~((lo > SNM_FAST_LO) & (lo < SNM_FAST_HI) & (hi > SNM_FAST_LO) & (hi < SNM_FAST_HI))", "rescale"))
    b.append(Comment("(4): the rows of adj X are x_1 x x_2, x_2 x x_0, x_0 x x_1; the minors det X_j^ "
                     "are c_0, -c_1, c_2 and det X"))
    for v, c in (("X", "cx"), ("Y", "cy")):
        for j, (p, q) in enumerate(((1, 2), (2, 0), (0, 1))):
            A = lambda i, r: X(i, r, v)
            b += [Let(f"{c}{j}_0", f"{A(p, 1)} * {A(q, 2)} - {A(p, 2)} * {A(q, 1)}"),
                  Let(f"{c}{j}_1", f"{A(p, 2)} * {A(q, 0)} - {A(p, 0)} * {A(q, 2)}"),
                  Let(f"{c}{j}_2", f"{A(p, 0)} * {A(q, 1)} - {A(p, 1)} * {A(q, 0)}")]
    for v, c, d in (("X", "cx", "dx"), ("Y", "cy", "dy")):
        dot = lambda j, i: _sum(f"{c}{j}_{r} * {X(i, r, v)}" for r in range(N))
        b.append(Decl(tuple(f"{d}{i}" for i in range(M))))
        b += [Set(f"{d}0", dot(0, 3)), Set(f"{d}1", f"-({dot(1, 3)})"), Set(f"{d}2", dot(2, 3)),
              Set(f"{d}3", dot(0, 0))]
    b.append(Comment("the squared Hadamard ratios h_i^2 = minor_i^2 |x_i|^2 / prod_j |x_j|^2"))
    b += [Let("ia", "1.0 / (na0 * na1 * na2 * na3)"), Let("ib", "1.0 / (nb0 * nb1 * nb2 * nb3)")]
    for i in range(M):
        b += [Let(f"hx{i}", f"dx{i} * dx{i} * na{i} * ia"), Let(f"hy{i}", f"dy{i} * dy{i} * nb{i} * ib")]
    for i in range(M):
        b.append(Let(f"pos{i}", f"dx{i} * dy{i} > 0.0"))
    b += [Decl(("h2",)), Set("h2", "hx0")]
    for i in range(M):
        b += [Set("h2", f"sel(hx{i} < h2, hx{i}, h2)"), Set("h2", f"sel(hy{i} < h2, hy{i}, h2)")]
    b += [Let("allpos", " & ".join(f"pos{i}" for i in range(M))),
          Let("allneg", " & ".join(f"~pos{i}" for i in range(M))),
          Exit("~(h2 > SNM_TOL_GP * SNM_TOL_GP)", "not_general_position"),
          Comment("(5): every minor pair of one sign (tested after the condition estimate)"),
          Let("ev", "sel(allpos, 1.0, -1.0)"),
          Out("eps", "sel(allpos, 1, -1)"),
          Comment("below h = SNM_H_REFINE one step of iterative refinement of the minors"),
          Let("rf", "h2 < SNM_H_REFINE * SNM_H_REFINE")]
    ref = []
    for d, c, v in (("dx", "cx", "X"), ("dy", "cy", "Y")):
        ref.append(Let(f"i{d}", f"1.0 / {d}3"))
        for r in range(N):
            ref.append(Let(f"R{d}{r}", f"{d}3 * {X(3, r, v)} - ({X(0, r, v)} * {d}0 - {X(1, r, v)} * {d}1 + "
                                       f"{X(2, r, v)} * {d}2)"))
        for j in range(N):
            ref.append(Let(f"e{d}{j}", _sum(f"{c}{j}_{r} * R{d}{r}" for r in range(N))))
        ref += [Set(f"{d}0", f"{d}0 + e{d}0 * i{d}"), Set(f"{d}1", f"{d}1 - e{d}1 * i{d}"),
                Set(f"{d}2", f"{d}2 + e{d}2 * i{d}")]
    b.append(When("rf", tuple(ref)))
    b.append(Comment("(2) with the sign rule: L = sum_j (c^y_j / c^x_j) y_j (adj X)_j / det Y, scaled to "
                     "|det L| = 1; L0 = L / scale exactly (|det L0| in [1, 8))"))
    b.append(Decl(("kk0", "kk1", "kk2")))
    b += [Set(f"kk{j}", f"dy{j} / dx{j}") for j in range(N)]
    b += [Let("det", "dy3 * dx3 * dx3 * kk0 * kk1 * kk2"),
          Exit("~(det != 0.0) | ~(fabs(det) < HUGE_VAL)", "not_general_position"),
          Let("adet", "fabs(det)"),
          Let("pk", "pow2_third(adet)"),
          Let("sg", "sel(dy3 < 0.0, -pk, pk)")]
    b += [Set(f"kk{j}", f"kk{j} * sg") for j in range(N)]
    b += [Let("ip", "pow2_third_inv(adet)"), Let("scale", "rcbrt(adet) * ip")]
    for i in range(N):
        b += [Let(f"k{i}_{j}", f"kk{j} * {X(j, i, 'Y')}") for j in range(N)]
        for c in range(N):
            b.append(Let(f"L0_{i * N + c}", _sum(f"k{i}_{j} * cx{j}_{c}" for j in range(N))))
    b += condition()
    b.append(Exit("~(allpos | allneg)", "inconsistent_signs"))
    b += [Let(f"inb{i}", f"1.0 / nb{i}") for i in range(M)]
    return b


def condition():
    """The condition estimate cond of the map (codegen.condition) from the
    front's values: X^-1 = adj X / det X has rows c^x_k / det X, and
    c = X^-1 x_3 = (d_0, -d_1, d_2) / det X; L0 = sum_k kk_k y_k (c^x_k)^T.
    The data are refused above SNM_TOL_COND; the tolerances follow cond."""
    b = [Let("ix3", "1.0 / dx3"), Let("iy3", "1.0 / dy3")]
    inv = {}
    for v, c in (("x", "cx"), ("y", "cy")):
        b += [Let(f"{v}i{k}_{r}", f"{c}{k}_{r} * i{v}3") for k in range(N) for r in range(N)]
        inv[v] = [[f"{v}i{k}_{r}" for r in range(N)] for k in range(N)]
        b += [Let(f"{v}c0", f"d{v}0 * i{v}3"), Let(f"{v}c1", f"-d{v}1 * i{v}3"), Let(f"{v}c2", f"d{v}2 * i{v}3")]
    b += [Let(f"qcx{k}", _sum(f"cx{k}_{r} * cx{k}_{r}" for r in range(N))) for k in range(N)]
    return b + condition_statements(N, inv["x"], inv["y"], [f"xc{k}" for k in range(N)], [f"yc{k}" for k in range(N)],
                                    lambda i: f"na{i}", lambda i: f"nb{i}",
                                    [f"kk{k} * kk{k} * nb{k} * qcx{k}" for k in range(N)],
                                    [f"L0_{k}" for k in range(N * N)], "not_general_position")


def start(label="resume"):
    """(15): the closed-form start V0..V8 of the Jacobi iteration (the
    eigenvectors of S = L0^T L0 for its largest and smallest eigenvalues, by
    the trigonometric roots of the cubic, orthonormalised); a failure exits
    at label (the general code's start_n3 prints these statements with the
    identity there)."""
    L = lambda r, c: f"L0_{r * N + c}"
    b = [Comment("start_cubic: S, its mean eigenvalue q, pp = sqrt(|S - q I|_F^2 / 6), r = det((S - q I) / pp) / 2")]
    for k, (p, q) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
        b.append(Let(f"s{k}", _sum(f"{L(r, p)} * {L(r, q)}" for r in range(N))))
    b += [Let("q", "(s0 + s3 + s5) * (1.0 / 3.0)"),
          Let("b00", "s0 - q"), Let("b11", "s3 - q"), Let("b22", "s5 - q"),
          Let("p2", "b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (s1 * s1 + s2 * s2 + s4 * s4)"),
          Exit("~((p2 > 0.0) & (p2 < HUGE_VAL))", label),
          Let("pp", "sqrt(p2 * (1.0 / 6.0))"),
          Let("r0", "(b00 * (b11 * b22 - s4 * s4) - s1 * (s1 * b22 - s4 * s2) + s2 * (s1 * s4 - b11 * s2)) / "
                    "(2.0 * pp * pp * pp)"),
          Let("r", "sel(r0 < -1.0, -1.0, sel(r0 > 1.0, 1.0, r0))"),
          Comment("start_trig: cos(phi), sin(phi) for phi = acos(r) / 3 (fits.trig_fits)"),
          Let("z", "sqrt(0.5 + 0.5 * r)"),
          Let("tz", "2.0 * z - 1.0")]
    F, _, G, _ = fits.trig_fits()
    s, cf = _estrin("cf_", F, "tz")
    b += s
    s, sf = _estrin("sf_", G, "tz")
    b += s
    b += [Let("c", cf), Let("sn", f"{sf} * sqrt(0.5 - 0.5 * r)"),
          Comment("start_vecs: eigenvectors for q + 2 pp cos(phi) and q + 2 pp cos(phi + 2 pi / 3)"),
          Let("lam3", "q + 2.0 * pp * c"), Let("lam1", "q - pp * (c + 1.7320508075688772 * sn)")]
    s3, v3, bad3 = _eigvec3("e3_", "lam3")
    s1, v1, bad1 = _eigvec3("e1_", "lam1")
    b += s3 + s1 + [Exit(f"{bad3} | {bad1}", label)]
    b += [Comment("start_orth: v1 orthogonalised against v3, V = (v1, v3 x v1, v3)"),
          Let("d0", _sum(f"{v1[r]} * {v3[r]}" for r in range(N)))]
    b += [Let(f"o{r}", f"{v1[r]} - d0 * {v3[r]}") for r in range(N)]
    b += [Let("small", "fabs(d0) < 1e-5"),
          Let("n1", _sum(f"o{r} * o{r}" for r in range(N))),
          Exit("~small & ~(n1 > 0.25)", label),
          Comment("|v1 - d v3|^2 = 1 - d^2 for unit v1, v3: 1 / sqrt(1 - d^2) = 1 + d^2 / 2 + O(d^4)"),
          Let("dd", "sel(small, 1.0 + 0.5 * d0 * d0, 1.0 / sqrt(n1))"),
          Let("V0", "o0 * dd"), Let("V3", "o1 * dd"), Let("V6", "o2 * dd"),
          Let("V2", v3[0]), Let("V5", v3[1]), Let("V8", v3[2]),
          Let("V1", "V5 * V6 - V8 * V3"), Let("V4", "V8 * V0 - V2 * V6"), Let("V7", "V2 * V3 - V5 * V0")]
    return b


def oneshot():
    """oneshot_n3: the sweep after the start, applied at once to first order
    when every rotation is tiny; V (W0..W8) and sigma (sg0..sg2) of L0."""
    b = [Comment("oneshot_n3: the start orthonormal to rounding, else the sweeps"),
         Exit("~(" + re.sub(r"V\[(\d)\]", r"V\1", ORTH_TEST) + " < SNM_ORTH)", "resume")]
    gram, tiny, step = first_order(lambda k: f"V{k}", lambda k: f"W{k}", lambda k: f"sg{k}")
    b += gram + [Exit(f"~({tiny})", "resume")] + step
    b += [Comment("sorted already (else sort3)"),
          Exit("(sg1 < sg0) | (sg2 < sg1)", "resume")]
    return b


def first_order(V, W, sg):
    """The sweep of oneshot_n3 from the start V(k) (V0..V8, row-major):
    (A = L0 V and the Gram entries of its columns; the mask of every
    rotation tiny, |tan| < 1e-9; the rotations applied at once to first
    order, W(k) of V (I + T) and sigma sg(k), unsorted)."""
    L = lambda r, c: f"L0_{r * N + c}"
    gram = []
    for r in range(N):
        for c in range(N):
            gram.append(Let(f"A{r * N + c}", _sum(f"{L(r, k)} * {V(k * N + c)}" for k in range(N))))
    col = lambda p, q: _sum(f"A{r * N + p} * A{r * N + q}" for r in range(N))
    gram += [Let("g01", col(0, 1)), Let("g02", col(0, 2)), Let("g12", col(1, 2)),
             Let("a0", col(0, 0)), Let("a1", col(1, 1)), Let("a2", col(2, 2)),
             Comment("every rotation of the sweep tiny (|tan| < 1e-9): applied at once to first order, V (I + T)")]
    tiny = "(fabs(g01) < 1e-9 * fabs(a1 - a0)) & (fabs(g02) < 1e-9 * fabs(a2 - a0)) & (fabs(g12) < 1e-9 * fabs(a2 - a1))"
    step = [Let("t01", "g01 / (a1 - a0)"), Let("t02", "g02 / (a2 - a0)"), Let("t12", "g12 / (a2 - a1)")]
    for k in range(0, N * N, N):
        step += [Let(W(k), f"{V(k)} - t01 * {V(k + 1)} - t02 * {V(k + 2)}"),
                 Let(W(k + 1), f"{V(k + 1)} + t01 * {V(k)} - t12 * {V(k + 2)}"),
                 Let(W(k + 2), f"{V(k + 2)} + t02 * {V(k)} + t12 * {V(k + 1)}")]
    step += [Comment("sigma^2 = |column of A (I + T)|^2: the rotation of columns i < j by tan = g / (b - a) "
                     "moves g tan from column i to column j"),
             Let(sg(0), "sqrt(a0 - t01 * g01 - t02 * g02)"),
             Let(sg(1), "sqrt(a1 + t01 * g01 - t12 * g12)"),
             Let(sg(2), "sqrt(a2 + t02 * g02 + t12 * g12)")]
    return gram, tiny, step


#: the test of the start's orthonormality (also the general code's oneshot_n3, templates/jacobi.c.j2)
ORTH_TEST = ("fabs(V[0] * V[2] + V[3] * V[5] + V[6] * V[8]) + fabs(V[0] * V[0] + V[3] * V[3] + V[6] * V[6] - 1.0) + "
         "fabs(V[2] * V[2] + V[5] * V[5] + V[8] * V[8] - 1.0)")


def decide(x=X):
    """(16), (48), (19), (21), (31), (33), (49)-(51): the case and the two kept candidates
    (x(0, r): the names of coordinate r of x_0, whose side of the plane keeps them)."""
    b = [Comment("decide: (16) pure rotation, (48) case III, (21) delta = sigma_1 (n - 2 = 1)")]
    b += [Let(f"sigma{k}", f"sg{k} * scale") for k in range(N)]
    b += [Let(f"L_{k}", f"L0_{k} * scale") for k in range(N * N)]
    b += [Out(f"L[{k}]", f"L_{k}") for k in range(N * N)]
    b += [Out(f"sigma[{k}]", f"sigma{k}") for k in range(N)]
    b += [Comment("for n = 3 the multiplicity (19) of the middle singular value holds by itself"),
          Exit("sigma2 - sigma0 <= tol_eq * sigma2", "resume")]
    names = {"delta": "sigma1", "d1": "sigma0", "d2": "sigma2", "eps": "ev"}
    names.update({f"out[{k}]": f"sc{k}" for k in range(8)})
    b.append(Comment("(21), (31), (33), (49): lambda, lambda^n eps, kappa_1, kappa_2, w_1^2, w_2^2, g_1, g_2"))
    b += statements(scalar_pairs(N), names, "cs_")
    b += [Let("tol_res", "sel(100.0 * tol_eq > SNM_TOL_RES, 100.0 * tol_eq, SNM_TOL_RES)"),
          Comment("kappa = 1: cases I, II"),
          Exit("(fabs(sc2 - 1.0) <= tol_kappa) | (fabs(sc3 - 1.0) <= tol_kappa)", "resume"),
          Comment("case VI (49), (50)"),
          Let("w1", "sqrt(sel(sc4 > 0.0, sc4, 0.0))"),
          Let("w2", "sqrt(sel(sc5 > 0.0, sc5, 0.0))")]
    b += keep(N, lambda r, c: f"W{r * N + c}", x, "resume")
    return b


def program() -> Program:
    """The n = 3 common path (see the module's docstring)."""
    inputs = {f"X{k}": ("x", k) for k in range(N * M)}
    inputs.update({f"Y{k}": ("y", k) for k in range(N * M)})
    body = front() + start() + oneshot() + decide() + candidate(0, N, X) + candidate(1, N, X)
    err, ernames = error_statements(N, ["sigma0", "sigma1", "sigma2"], "w1", "w2", "sc6", "sc7", "sigma1",
                                    [(f"pp{j}", [(f"px{j}_{i}", f"na{i}") for i in range(M)]) for j in range(2)])
    body += err
    sols = [{"accept": f"ok{j}",
             "U": [f"U{j}_{k}" for k in range(N * N)], "t": [f"t{j}_{r}" for r in range(N)],
             "p": [f"p{j}_{r}" for r in range(N)], "alpha": [f"a{j}_{i}" for i in range(M)],
             "beta": [f"b{j}_{i}" for i in range(M)], "residual": f"ww{j}", "error": ernames[j]} for j in range(2)]
    resume = [f"L0_{k}" for k in range(N * N)] + [f"na{i}" for i in range(M)] + [f"inb{i}" for i in range(M)] + \
        ["scale", "tol_eq", "tol_kappa", "cond"]
    return Program("solve_n3", inputs, body, LABELS, resume=resume, solutions=sols)


def map_front() -> Program:
    """The test of a given map (snm_decompose_n3) as statements: A = L 2^-e
    (inputs Am0..Am8, row-major, largest entry in [1/2, 1)) non-singular by a
    scale-free margin, its Hadamard ratio h = |det A| / prod_c |a_c| above
    SNM_TOL_GP (else the label singular); its rounding, amplified at most
    1 / h by its columns' angles, with a margin of 8 for this path, gives
    cond = 8 / h and the tolerances (64 DBL_EPSILON / h).  Results: det,
    cond, tol_eq, tol_kappa."""
    A = lambda r, c: f"Am{r * N + c}"
    b = [Comment("the columns' lengths and det A = a_0 . (a_1 x a_2)")]
    b += [Let(f"nc{c}", _sum(f"{A(r, c)} * {A(r, c)}" for r in range(N))) for c in range(N)]
    b += [Let("prod", "sqrt(nc0) * sqrt(nc1) * sqrt(nc2)"),
          Exit("~(prod > 0.0) | ~(prod < HUGE_VAL)", "singular"),
          Let("cr0", f"{A(1, 1)} * {A(2, 2)} - {A(2, 1)} * {A(1, 2)}"),
          Let("cr1", f"{A(2, 1)} * {A(0, 2)} - {A(0, 1)} * {A(2, 2)}"),
          Let("cr2", f"{A(0, 1)} * {A(1, 2)} - {A(1, 1)} * {A(0, 2)}"),
          Let("det", f"{A(0, 0)} * cr0 + {A(1, 0)} * cr1 + {A(2, 0)} * cr2"),
          Let("h", "fabs(det) / prod"),
          Exit("~(h > SNM_TOL_GP) | ~(fabs(det) < HUGE_VAL)", "singular"),
          Let("cond", "8.0 / h"),
          Let("te", "64.0 * DBL_EPSILON / h"),
          Let("tol_eq", "sel(te > SNM_TOL_EQ, te, SNM_TOL_EQ)"),
          Let("tol_kappa", "SNM_TOL_KAPPA * DBL_EPSILON * cond")]
    inputs = {f"Am{k}": ("A", k) for k in range(N * N)}
    return Program("map_front_n3", inputs, b, {"singular": "leave"}, resume=["det", "cond", "tol_eq", "tol_kappa"])


#: map_core's inputs besides the map and x_0 (whose side of the plane keeps the candidates): |det A|,
#: eps (as a double) and the tolerances of map_front
MAP_INPUTS = ("adet", "ev", "tol_eq", "tol_kappa")


def map_core() -> Program:
    """snm_decompose_n3 on its common path from the map A = s L 2^-e on
    (the sign s from the y_i; inputs Am0..Am8, x_0 as X0, X4, X8 and
    MAP_INPUTS): A scaled exactly to L0 = A 2^-k with |det L0| in [1, 8),
    scale = |det A|^(-1/3) 2^k, then the start, the one-shot sweep and
    decide as for points, to the two kept candidates (u, p) of case VI;
    their checks on the m points are the general code's (finish).  Labels:
    general (|det A| subnormal: the general code from A) and resume (the
    general code from L0 and scale)."""
    b = [Comment("L0 = A 2^-k exactly with |det L0| in [1, 8); scale = |det A|^(-1/3) 2^k"),
         Exit("~(adet >= 2.2250738585072014e-308)", "general"),
         Let("pk", "pow2_third(adet)")]
    b += [Let(f"L0_{k}", f"Am{k} * pk") for k in range(N * N)]
    b += [Let("ip", "pow2_third_inv(adet)"), Let("scale", "rcbrt(adet) * ip")]
    b += start() + oneshot() + decide()
    inputs = {f"Am{k}": ("A", k) for k in range(N * N)}
    inputs.update({X(0, r): ("x", r) for r in range(N)})
    inputs.update({v: (v, 0) for v in MAP_INPUTS})
    resume = [f"L0_{k}" for k in range(N * N)] + ["scale", "sc0", "sc1", "tol_res"] + \
        [f"{v}{j}_{r}" for j in range(2) for v in "up" for r in range(N)]
    return Program("map_core_n3", inputs, b, {"general": "leave", "resume": "resume"}, resume=resume)


def start_program() -> Program:
    """start() alone, for the general code's start_n3(L, V): inputs L0_0..8,
    outputs V0..V8 (kept as the program's resume values), the label identity."""
    inputs = {f"L0_{k}": ("L", k) for k in range(N * N)}
    return Program("start_n3", inputs, start("identity"), {"identity": "leave"},
                   resume=[f"V{k}" for k in range(N * N)])
