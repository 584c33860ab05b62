"""The two-lane form of the n = 3 solve, for snm_solve_batch_n3.

`pair_code` emits `solve_pair_v`: two problems in the two lanes of a GCC/Clang
vector of doubles (`vector_size(16)`), every operation the scalar one of
`snm_solve_n3`, in the same order, applied lane by lane.  IEEE arithmetic is
exact per lane, so the results are bitwise those of the scalar solve (tested,
and checked by the fuzz target on every input), while one instruction stream
carries both problems' dependency chains: for n = 3 the solve is a long chain
of square roots and divisions, which a second problem in the other lane fills.

It follows the common path of the solve only (a generic problem: case VI, two
kept candidates, the one-shot Jacobi cleanup, no rescaling).  At each point
where the scalar solve could branch off the lanes are tested.  In the front
(a status such as inconsistent signs, a rescaling) a lane that leaves is
solved alone by `snm_solve_n3` and its partner is handed back to the batch
loop, which pairs it with the next problem (`SNM_LEAVE`); after the front (the
identity start, Jacobi sweeps, a sort, a family, case I or II, p^T x_0 = 0)
the other lane goes on alone and the one that left is finished by `from_L`
from its own front values (`SNM_DROP`, `resume_lane`), as `snm_solve_n3`
would go on.  Branches inside the path (which cross product makes an
eigenvector, the small-d series, the kept candidates, the depth and residual
checks) become lane selects; a candidate is computed in full and its
acceptance is a lane mask, as the scalar checks would decide it.

Everything is unrolled here, in Python, so that the C is straight-line code
on local vectors; the expressions of (21)-(51) and (37) are the SymPy blocks
of `codegen` (`scalar_block`, `motion_block`) with the type changed, and the
trigonometric polynomial is `codegen._ESTRIN`.
"""
from __future__ import annotations

N, M = 3, 4


def _x(i, r, v="X"):
    """coordinate r of point i (the rows of x, y run over the points)"""
    return f"{v}{r * M + i}"


def _vec_block(code: str) -> str:
    return code.replace("const double ", "const snm_v2 ")


def pair_code(scalar_code: str, motion_code: str, estrin: list, estrin_hi: dict, estrin_out: str,
              eigvec3: list, orth: str) -> str:
    """The C from the vector type to snm_solve_batch_n3 (the end of the n = 3
    file): scalar_code, motion_code are codegen's SymPy blocks, estrin* its
    polynomial statements, eigvec3 the arithmetic of its eigvec3, orth its
    test of the Jacobi start's orthonormality; with a plain loop for compilers
    without vectors."""
    L = []
    w = L.append
    w("#if defined(__GNUC__) && !defined(SNM_NO_VECTOR)")
    w("/* snm_solve_batch_n3 with GCC/Clang vectors (derive/codegen_v2.py): solve_pair_v")
    w(" * runs two problems in the two lanes of a vector of doubles, every operation")
    w(" * the scalar one of snm_solve_n3 in the same order, lane by lane (IEEE")
    w(" * arithmetic is exact per lane: bitwise the same results), so one instruction")
    w(" * stream carries both dependency chains.  It follows the common path only: a")
    w(" * lane leaving it in the front (a status, a rescaling) is solved alone and its")
    w(" * partner paired with the next problem; one leaving it later (the identity")
    w(" * start, Jacobi sweeps, a sort, a family, case I or II, p^T x_0 = 0) is")
    w(" * finished alone from its front values while the other lane goes on.  Define")
    w(" * SNM_NO_VECTOR (or use another compiler) for a plain loop over snm_solve_n3. */")
    w("typedef double snm_v2 __attribute__((vector_size(16)));")
    w("typedef long long snm_m2 __attribute__((vector_size(16)));   /* lane masks: 0 or -1 */")
    w("#define SNM_V2C(c) ((snm_v2){(c), (c)})")
    w("#if defined(__SSE2__) && !defined(SNM_GENERIC_VECTOR)   /* SNM_GENERIC_VECTOR: the portable forms (tested) */")
    w("#include <emmintrin.h>")
    w("#define SNM_V2_SQRT(a) ((snm_v2)_mm_sqrt_pd((__m128d)(a)))   /* IEEE sqrt of each lane */")
    w("#else")
    w("#define SNM_V2_SQRT(a) ((snm_v2){sqrt((a)[0]), sqrt((a)[1])})")
    w("#endif")
    w("SNM_INLINE snm_v2 v_sel(snm_m2 m, snm_v2 a, snm_v2 b) { return (snm_v2)(((snm_m2)a & m) | ((snm_m2)b & ~m)); }")
    w("SNM_INLINE snm_v2 v_sqrt(snm_v2 a) { return SNM_V2_SQRT(a); }")
    w("SNM_INLINE snm_v2 v_fabs(snm_v2 a)")
    w("{")
    w("    const snm_m2 k = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};")
    w("    return (snm_v2)((snm_m2)a & k);")
    w("}")
    w("#if defined(__SSE2__) && !defined(SNM_GENERIC_VECTOR)")
    w("SNM_INLINE int v_any(snm_m2 m) { return _mm_movemask_pd((__m128d)m) != 0; }   /* some lane set */")
    w("#else")
    w("SNM_INLINE int v_any(snm_m2 m) { return (m[0] | m[1]) != 0; }")
    w("#endif")
    w("#ifdef SNM_TEST_HOOKS   /* test builds only (tests/test_codegen.py): times a lane left the vector path */")
    w("long snm_test_pair_fallbacks_n3;")
    w("#define SNM_PAIR_FALLBACK() (++snm_test_pair_fallbacks_n3)")
    w("#else")
    w("#define SNM_PAIR_FALLBACK() ((void)0)")
    w("#endif")
    w("")
    # estrin on vectors, from the same statements as the scalar one
    w("/* estrin on both lanes (the statements of codegen._ESTRIN) */")
    w("SNM_INLINE snm_v2 v_estrin(const double *c, int ncoef, snm_v2 t)")
    w("{")
    for name, expr in estrin:
        w(f"    const snm_v2 {name} = {expr};")
    w(f"    const snm_v2 hi = ncoef == 17 ? SNM_V2C({estrin_hi[17]}) : {estrin_hi[19]};")
    w(f"    return {estrin_out};")
    w("}")
    w("")
    w("/* eigvec3 on both lanes; *bad gets the lanes where eigvec3 returns 0 */")
    w("SNM_INLINE void v_eigvec3(const snm_v2 s[6], snm_v2 lam, snm_v2 v[3], snm_m2 *bad)")
    w("{")
    for line in eigvec3:
        w(f"    const snm_v2 {line};")
    w("    const snm_m2 bu = (nu >= nv) & (nu >= nw), bv = ~bu & (nv >= nw);")
    w("    snm_v2 f = v_sel(bu, nu, v_sel(bv, nv, nw));")
    w("    *bad |= ~((f > 0.0) & (f < HUGE_VAL));")
    w("    f = 1.0 / v_sqrt(f);")
    for r in range(3):
        w(f"    v[{r}] = f * v_sel(bu, u{r}, v_sel(bv, v{r}, w{r}));")
    w("}")
    w("")
    w("/* lane l of solve_pair_v dropped after the front: the rest of snm_solve_n3")
    w(" * (from_L) from the lane's front values, as solve_core would go on */")
    w("static void resume_lane(const double *x, const double *y, snm_result_n3 *out, const snm_v2 L0[N * N],")
    w("                        const snm_v2 na[M], const snm_v2 inb[M], snm_v2 scale, snm_v2 tol_eq, snm_v2 tol_kappa,")
    w("                        int eps, int l)")
    w("{")
    w("    double L0s[N * N], pts[2 * M];")
    w("    int k;")
    w("    memset(out, 0, offsetof(snm_result_n3, sol));")
    w("    out->tol_eq = tol_eq[l];")
    w("    out->tol_kappa = tol_kappa[l];")
    w("    out->eps = eps;")
    w("    for (k = 0; k < N * N; ++k) L0s[k] = L0[k][l];")
    w("    for (k = 0; k < M; ++k) { pts[k] = na[k][l]; pts[M + k] = inb[k][l]; }")
    w("    (void)from_L(x, y, M, out, L0s, scale[l], 0, pts);")
    w("}")
    w("")
    w("/* 0 when both problems are solved; else bit l set for lane l, handed back unsolved")
    w(" * because the other lane left the common path (that one is solved by snm_solve_n3) */")
    w("static int solve_pair_v(const double *x0, const double *y0, snm_result_n3 *out0,")
    w("                         const double *x1, const double *y1, snm_result_n3 *out1)")
    w("{")
    xs = ", ".join(f"X{k}" for k in range(N * M))
    ys = ", ".join(f"Y{k}" for k in range(N * M))
    w(f"    snm_v2 {xs};")
    w(f"    snm_v2 {ys};")
    w("    snm_v2 na[M], nb[M], cx[N][N], cy[N][N], dx[M], dy[M], kk[N], h2, inv_hmin, tol_eq, tol_kappa, det, sg;")
    w("    snm_v2 L0[N * N], inb[M], scale, ev, s[6], q, pp, r, c, sn, v1[3], v3[3], d, V[N * N], A[N * N], sigma[N];")
    w("    snm_v2 L[N * N], sc[8], tol_res, w1, w2, kv[2], uj[2][N], pj[2][N], Uj[2][N * N], tj[2][N], aj[2][M], bj[2][M], wj[2];")
    w("    snm_m2 bad = {0, 0}, allpos, allneg, acc[2], left, live = {-1, -1};")
    w("    int nsol;")
    w("    /* in the front a lane leaving the path is solved alone and its partner handed back")
    w("     * (SNM_LEAVE); after it, the other lane goes on by itself (SNM_DROP: live) */")
    w("#define SNM_LEAVE(lanes) do { left = (lanes); if (v_any(left)) goto scalar; } while (0)")
    w("#define SNM_DROP(lanes) do { live &= ~(lanes); if (!v_any(live)) goto alone; } while (0)")
    for k in range(N * M):
        w(f"    X{k} = (snm_v2){{x0[{k}], x1[{k}]}}; Y{k} = (snm_v2){{y0[{k}], y1[{k}]}};")
    w("    /* front_n3: the squared lengths, moderate (else a rescaling), (4), the Hadamard ratios, (5), (2) */")
    for i in range(M):
        w(f"    na[{i}] = {_x(i, 0)} * {_x(i, 0)} + {_x(i, 1)} * {_x(i, 1)} + {_x(i, 2)} * {_x(i, 2)};")
        w(f"    nb[{i}] = {_x(i, 0, 'Y')} * {_x(i, 0, 'Y')} + {_x(i, 1, 'Y')} * {_x(i, 1, 'Y')} + "
          f"{_x(i, 2, 'Y')} * {_x(i, 2, 'Y')};")
    w("    {")
    w("        const snm_v2 sum = " + " + ".join(f"(na[{i}] + nb[{i}])" for i in range(M)) + ";")
    w("        snm_v2 lo = na[0], hi = na[0];")
    w("        SNM_LEAVE(~(sum < HUGE_VAL));")
    for i in range(M):
        for v in ("na", "nb"):
            w(f"        lo = v_sel({v}[{i}] < lo, {v}[{i}], lo); hi = v_sel({v}[{i}] > hi, {v}[{i}], hi);")
    w("        SNM_LEAVE(~((lo > SNM_FAST_LO) & (lo < SNM_FAST_HI) & (hi > SNM_FAST_LO) & (hi < SNM_FAST_HI)));")
    w("    }")

    def cross(o, v, a, b):
        A = lambda i, r: _x(i, r, v)
        return (f"    {o}[0] = {A(a, 1)} * {A(b, 2)} - {A(a, 2)} * {A(b, 1)}; "
                f"{o}[1] = {A(a, 2)} * {A(b, 0)} - {A(a, 0)} * {A(b, 2)}; "
                f"{o}[2] = {A(a, 0)} * {A(b, 1)} - {A(a, 1)} * {A(b, 0)};")

    def dot(o, v, b):
        return f"({o}[0] * {_x(b, 0, v)} + {o}[1] * {_x(b, 1, v)} + {o}[2] * {_x(b, 2, v)})"

    for v, cc in (("X", "cx"), ("Y", "cy")):
        for j, (a, b) in enumerate(((1, 2), (2, 0), (0, 1))):
            w(cross(f"{cc}[{j}]", v, a, b))
    for v, cc, dd in (("X", "cx", "dx"), ("Y", "cy", "dy")):
        w(f"    {dd}[0] = {dot(cc + '[0]', v, 3)}; {dd}[1] = -{dot(cc + '[1]', v, 3)};")
        w(f"    {dd}[2] = {dot(cc + '[2]', v, 3)}; {dd}[3] = {dot(cc + '[0]', v, 0)};")
    w("    {")
    w("        const snm_v2 ia = 1.0 / (na[0] * na[1] * na[2] * na[3]), ib = 1.0 / (nb[0] * nb[1] * nb[2] * nb[3]);")
    for i in range(M):
        w(f"        const snm_v2 hx{i} = dx[{i}] * dx[{i}] * na[{i}] * ia, hy{i} = dy[{i}] * dy[{i}] * nb[{i}] * ib;")
    for i in range(M):
        w(f"        const snm_m2 pos{i} = dx[{i}] * dy[{i}] > 0.0;")
    w("        h2 = hx0;")
    for i in range(M):
        w(f"        h2 = v_sel(hx{i} < h2, hx{i}, h2); h2 = v_sel(hy{i} < h2, hy{i}, h2);")
    w("        allpos = " + " & ".join(f"pos{i}" for i in range(M)) + ";")
    w("        allneg = " + " & ".join(f"~pos{i}" for i in range(M)) + ";")
    w("    }")
    w("    SNM_LEAVE(~(h2 > SNM_TOL_GP * SNM_TOL_GP) | ~(allpos | allneg));")
    w("    inv_hmin = 1.0 / v_sqrt(v_sel(h2 < 1.0, h2, SNM_V2C(1.0)));")
    w("    tol_eq = 64.0 * DBL_EPSILON * inv_hmin;")
    w("    tol_eq = v_sel(tol_eq > SNM_TOL_EQ, tol_eq, SNM_V2C(SNM_TOL_EQ));")
    w("    tol_kappa = SNM_TOL_KAPPA * DBL_EPSILON * inv_hmin;")
    w("    ev = v_sel(allpos, SNM_V2C(1.0), SNM_V2C(-1.0));")
    w("    /* front_n3's SNM_REFINE of the minors, in the lanes below SNM_H_REFINE */")
    w("    if (v_any(h2 < SNM_H_REFINE * SNM_H_REFINE)) {")
    w("        const snm_m2 rf = h2 < SNM_H_REFINE * SNM_H_REFINE;")
    for d, c, v in (("dx", "cx", "X"), ("dy", "cy", "Y")):
        w("        {")
        w(f"            const snm_v2 id = 1.0 / {d}[3];")
        for r in range(N):
            w(f"            const snm_v2 R{r} = {d}[3] * {_x(3, r, v)} - ({_x(0, r, v)} * {d}[0] - {_x(1, r, v)} * {d}[1] + "
              f"{_x(2, r, v)} * {d}[2]);")
        for j in range(N):
            w(f"            const snm_v2 e{j} = {c}[{j}][0] * R0 + {c}[{j}][1] * R1 + {c}[{j}][2] * R2;")
        w(f"            {d}[0] = v_sel(rf, {d}[0] + e0 * id, {d}[0]); {d}[1] = v_sel(rf, {d}[1] - e1 * id, {d}[1]);")
        w(f"            {d}[2] = v_sel(rf, {d}[2] + e2 * id, {d}[2]);")
        w("        }")
    w("    }")
    for j in range(N):
        w(f"    kk[{j}] = dy[{j}] / dx[{j}];")
    w("    det = dy[3] * dx[3] * dx[3] * kk[0] * kk[1] * kk[2];")
    w("    SNM_LEAVE(~(det != 0.0) | ~(v_fabs(det) < HUGE_VAL));")
    w("    {   /* L0 times 2^-k, scale = |det|^(-1/3) 2^k (front_n3) */")
    w("        double ip0, ip1;")
    w("        const snm_v2 pk = (snm_v2){pow2_third(fabs(det[0]), &ip0), pow2_third(fabs(det[1]), &ip1)};")
    w("        sg = v_sel(dy[3] < 0.0, -pk, pk);")
    w("        kk[0] *= sg; kk[1] *= sg; kk[2] *= sg;")
    w("        scale = (snm_v2){rcbrt(fabs(det[0])) * ip0, rcbrt(fabs(det[1])) * ip1};")
    w("    }")
    for i in range(N):
        w("    {")
        w(f"        const snm_v2 k0 = kk[0] * {_x(0, i, 'Y')}, k1 = kk[1] * {_x(1, i, 'Y')}, k2 = kk[2] * {_x(2, i, 'Y')};")
        for cidx in range(N):
            w(f"        L0[{i * N + cidx}] = k0 * cx[0][{cidx}] + k1 * cx[1][{cidx}] + k2 * cx[2][{cidx}];")
        w("    }")
    for i in range(M):
        w(f"    inb[{i}] = 1.0 / nb[{i}];")
    w("    /* start_cubic */")
    for k, (a, b) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
        w(f"    s[{k}] = " + " + ".join(f"L0[{r * N + a}] * L0[{r * N + b}]" for r in range(N)) + ";")
    w("    q = (s[0] + s[3] + s[5]) * (1.0 / 3.0);")
    w("    {")
    w("        const snm_v2 b00 = s[0] - q, b11 = s[3] - q, b22 = s[5] - q, b01 = s[1], b02 = s[2], b12 = s[4];")
    w("        const snm_v2 p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (b01 * b01 + b02 * b02 + b12 * b12);")
    w("        SNM_DROP(~((p2 > 0.0) & (p2 < HUGE_VAL)));")
    w("        pp = v_sqrt(p2 * (1.0 / 6.0));")
    w("        r = (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02)) /")
    w("            (2.0 * pp * pp * pp);")
    w("        r = v_sel(r < -1.0, SNM_V2C(-1.0), v_sel(r > 1.0, SNM_V2C(1.0), r));")
    w("    }")
    w("    /* start_trig, start_vecs */")
    w("    {")
    w("        const snm_v2 z = v_sqrt(0.5 + 0.5 * r);")
    w("        c = v_estrin(SNM_F, 17, 2.0 * z - 1.0);")
    w("        sn = v_estrin(SNM_G, 19, 2.0 * z - 1.0) * v_sqrt(0.5 - 0.5 * r);")
    w("    }")
    w("    v_eigvec3(s, q + 2.0 * pp * c, v3, &bad);")
    w("    v_eigvec3(s, q - pp * (c + 1.7320508075688772 * sn), v1, &bad);")
    w("    SNM_DROP(bad);")
    w("    /* start_orth */")
    w("    d = v1[0] * v3[0] + v1[1] * v3[1] + v1[2] * v3[2];")
    w("    v1[0] -= d * v3[0]; v1[1] -= d * v3[1]; v1[2] -= d * v3[2];")
    w("    {")
    w("        const snm_m2 small = v_fabs(d) < 1e-5;")
    w("        const snm_v2 n1 = v1[0] * v1[0] + v1[1] * v1[1] + v1[2] * v1[2];")
    w("        SNM_DROP(~small & ~(n1 > 0.25));")
    w("        d = v_sel(small, 1.0 + 0.5 * d * d, 1.0 / v_sqrt(n1));")
    w("    }")
    w("    V[0] = v1[0] * d; V[3] = v1[1] * d; V[6] = v1[2] * d;")
    w("    V[2] = v3[0]; V[5] = v3[1]; V[8] = v3[2];")
    w("    V[1] = V[5] * V[6] - V[8] * V[3];")
    w("    V[4] = V[8] * V[0] - V[2] * V[6];")
    w("    V[7] = V[2] * V[3] - V[5] * V[0];")
    w("    /* oneshot_n3's orthonormality of the start (else the identity and the sweeps) */")
    w(f"    SNM_DROP(~({orth.replace('fabs', 'v_fabs')} < SNM_ORTH));")
    w("    /* oneshot_n3 (else the sweeps), sort3 (else a swap) */")
    for rr in range(N):
        for cidx in range(N):
            w(f"    A[{rr * N + cidx}] = " + " + ".join(f"L0[{rr * N + k}] * V[{k * N + cidx}]" for k in range(N)) + ";")
    w("    {")

    def col(a, b):
        return " + ".join(f"A[{rr * N + a}] * A[{rr * N + b}]" for rr in range(N))

    w(f"        const snm_v2 g01 = {col(0, 1)};")
    w(f"        const snm_v2 g02 = {col(0, 2)};")
    w(f"        const snm_v2 g12 = {col(1, 2)};")
    w(f"        const snm_v2 a0 = {col(0, 0)};")
    w(f"        const snm_v2 a1 = {col(1, 1)};")
    w(f"        const snm_v2 a2 = {col(2, 2)};")
    w("        snm_v2 t01, t02, t12;")
    w("        SNM_DROP(~((v_fabs(g01) < 1e-9 * v_fabs(a1 - a0)) & (v_fabs(g02) < 1e-9 * v_fabs(a2 - a0)) &")
    w("                    (v_fabs(g12) < 1e-9 * v_fabs(a2 - a1))));")
    w("        t01 = g01 / (a1 - a0); t02 = g02 / (a2 - a0); t12 = g12 / (a2 - a1);")
    for k in range(0, N * N, N):
        w("        {")
        w(f"            const snm_v2 s0 = V[{k}], s1 = V[{k + 1}], s2 = V[{k + 2}];")
        w(f"            V[{k}] = s0 - t01 * s1 - t02 * s2; V[{k + 1}] = s1 + t01 * s0 - t12 * s2; "
          f"V[{k + 2}] = s2 + t02 * s0 + t12 * s1;")
        w("        }")
    w("        sigma[0] = v_sqrt(a0 - t01 * g01 - t02 * g02);")
    w("        sigma[1] = v_sqrt(a1 + t01 * g01 - t12 * g12);")
    w("        sigma[2] = v_sqrt(a2 + t02 * g02 + t12 * g12);")
    w("    }")
    w("    SNM_DROP((sigma[1] < sigma[0]) | (sigma[2] < sigma[1]));")
    w("    /* decide: (16), (48), (19), (21), (31), (33), (49), (50), (51) */")
    for k in range(N):
        w(f"    sigma[{k}] *= scale;")
    for k in range(N * N):
        w(f"    L[{k}] = L0[{k}] * scale;")
    w("    SNM_DROP((sigma[2] - sigma[0] <= tol_eq * sigma[2]) | (sigma[1] - sigma[1] > tol_eq * sigma[1]));")
    w("    {")
    w("        const snm_v2 delta = sigma[1], d1 = sigma[0], d2 = sigma[2], eps = ev;")
    w("        snm_v2 *const out = sc;")
    for line in _vec_block(scalar_code).split("\n"):
        w("    " + line)
    w("    }")
    w("    tol_res = v_sel(100.0 * tol_eq > SNM_TOL_RES, 100.0 * tol_eq, SNM_V2C(SNM_TOL_RES));")
    w("    SNM_DROP((v_fabs(sc[2] - 1.0) <= tol_kappa) | (v_fabs(sc[3] - 1.0) <= tol_kappa));")
    w("    w1 = v_sqrt(v_sel(sc[4] > 0.0, sc[4], SNM_V2C(0.0)));")
    w("    w2 = v_sqrt(v_sel(sc[5] > 0.0, sc[5], SNM_V2C(0.0)));")
    w("    {   /* candidates 0 = (w1, w2) and 1 = (w1, -w2); 3, 2 their negatives: the sign of p^T x_0 */")
    for k, wb in ((0, "w2"), (1, "-w2")):
        w(f"        const snm_v2 pa{k} = sc[6] * w1, pb{k} = sc[7] * ({wb});")
        w(f"        kv[{k}] = (V[0] * pa{k} + V[2] * pb{k}) * X0 + (V[3] * pa{k} + V[5] * pb{k}) * X4 + "
          f"(V[6] * pa{k} + V[8] * pb{k}) * X8;")
    w("    }")
    w("    SNM_DROP((kv[0] == 0.0) | (kv[1] == 0.0));")
    w("    {   /* kept, in order: kv0 > 0: 0 and (kv1 > 0 ? 1 : 2); else (kv1 > 0 ? 1 : 2) and 3 */")
    w("        const snm_m2 m0 = kv[0] > 0.0, m1 = kv[1] > 0.0;")
    w("        const snm_v2 ua0 = v_sel(m0 | m1, w1, -w1), ub0 = v_sel(m0 | ~m1, w2, -w2);")
    w("        const snm_v2 ua1 = v_sel(m0 & m1, w1, -w1), ub1 = v_sel(m0 & ~m1, w2, -w2);")
    for j in range(2):
        w(f"        const snm_v2 pa{j} = sc[6] * ua{j}, pb{j} = sc[7] * ub{j};")
        for rr in range(N):
            w(f"        uj[{j}][{rr}] = V[{rr * N}] * ua{j} + V[{rr * N + 2}] * ub{j}; "
              f"pj[{j}][{rr}] = V[{rr * N}] * pa{j} + V[{rr * N + 2}] * pb{j};")
    w("    }")
    for j in range(2):
        w(f"    {{   /* solve_candidate {j}: (40), (37), every condition of (1) */")
        w(f"        const snm_v2 *const p = pj[{j}], *const u = uj[{j}], lam = sc[0], lamn_eps = sc[1];")
        w(f"        snm_v2 *const U = Uj[{j}], *const t = tj[{j}];")
        w("        const snm_v2 dt2 = SNM_TOL_DEPTH * SNM_TOL_DEPTH * (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);")
        w("        const snm_v2 tol = tol_res, tol2 = tol * tol;")
        w("        snm_v2 res2 = SNM_V2C(0.0), g, ww;")
        w("        snm_m2 ok;")
        for i in range(M):
            w(f"        const snm_v2 px{i} = p[0] * {_x(i, 0)} + p[1] * {_x(i, 1)} + p[2] * {_x(i, 2)};")
        w("        ok = " + " & ".join(f"(px{i} * v_fabs(px{i}) > dt2 * na[{i}])" for i in range(M)) + ";")
        w("        {")
        for line in _vec_block(motion_code).split("\n"):
            w("    " + line)
        w("        }")
        for i in range(M):
            xa, xb, xc = (_x(i, r) for r in range(3))
            ya, yb, yc = (_x(i, r, "Y") for r in range(3))
            w("        {")
            w(f"            const snm_v2 ai = 1.0 / px{i};")
            w(f"            const snm_v2 q0 = t[0] + ai * (U[0] * {xa} + U[1] * {xb} + U[2] * {xc});")
            w(f"            const snm_v2 q1 = t[1] + ai * (U[3] * {xa} + U[4] * {xb} + U[5] * {xc});")
            w(f"            const snm_v2 q2 = t[2] + ai * (U[6] * {xa} + U[7] * {xb} + U[8] * {xc});")
            w(f"            const snm_v2 bi = ({ya} * q0 + {yb} * q1 + {yc} * q2) * inb[{i}];")
            w(f"            const snm_v2 e0 = q0 - bi * {ya}, e1 = q1 - bi * {yb}, e2 = q2 - bi * {yc};")
            w("            const snm_v2 ee = e0 * e0 + e1 * e1 + e2 * e2, sz = q0 * q0 + q1 * q1 + q2 * q2;")
            w("            const snm_v2 rr = ee / v_sel(sz > 1.0, sz, SNM_V2C(1.0));")
            w(f"            aj[{j}][{i}] = ai;")
            w(f"            bj[{j}][{i}] = bi;")
            w("            ok &= (bi > 0.0) & (rr <= tol2);")
            w("            res2 = v_sel(rr > res2, rr, res2);")
            w("        }")
        w("        ww = v_sqrt(res2);")
        for a, b in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)):
            e = " + ".join(f"U[{rr * N + a}] * U[{rr * N + b}]" for rr in range(N)) + (" - 1.0" if a == b else "")
            w(f"        g = v_fabs({e}); ok &= g <= tol; ww = v_sel(g > ww, g, ww);")
        w(f"        wj[{j}] = ww;")
        w(f"        acc[{j}] = ok;")
        w("    }")
    w("    /* the results as front_n3, decide, cand_check and finish leave them; a lane")
    w("     * dropped on the way is solved alone */")
    fields = ([("L[%d]" % k, "L[%d]" % k) for k in range(N * N)] + [("sigma[%d]" % k, "sigma[%d]" % k) for k in range(N)]
              + [("tol_eq", "tol_eq"), ("tol_kappa", "tol_kappa")])
    sol = ([("U[%d]" % k, "Uj[%%d][%d]" % k) for k in range(N * N)] + [("t[%d]" % k, "tj[%%d][%d]" % k) for k in range(N)]
           + [("p[%d]" % k, "pj[%%d][%d]" % k) for k in range(N)] + [("alpha[%d]" % k, "aj[%%d][%d]" % k) for k in range(M)]
           + [("beta[%d]" % k, "bj[%%d][%d]" % k) for k in range(M)] + [("residual", "wj[%d]")])
    for l in range(2):
        w(f"    if (live[{l}]) {{")
        w(f"        snm_result_n3 *const o = out{l};")
        w(f"        nsol = (int)(acc[0][{l}] & 1) + (int)(acc[1][{l}] & 1);")
        w("        o->status = nsol > 0 ? nsol : SNM_NO_POSITIVE_DEPTHS;")
        w("        o->kase = SNM_CASE_VI;")
        w(f"        o->eps = allpos[{l}] ? 1 : -1;")
        w("        o->family = 0;")
        w("        o->nsol = nsol;")
        w("        o->from_map = 0;")
        for dst, src in fields:
            w(f"        o->{dst} = {src}[{l}];")
        w("        nsol = 0;")
        for j in range(2):
            w(f"        if (acc[{j}][{l}]) {{")
            w("            snm_solution_n3 *const so = &o->sol[nsol++];")
            for dst, src in sol:
                w(f"            so->{dst} = {src % j}[{l}];")
            w("        }")
        w("        clear_from(o, nsol);")
        w("    } else {")
        w("        SNM_PAIR_FALLBACK();")
        w(f"        resume_lane(x{l}, y{l}, out{l}, L0, na, inb, scale, tol_eq, tol_kappa, allpos[{l}] ? 1 : -1, {l});")
        w("    }")
    w("    return 0;")
    w("alone:   /* both lanes dropped */")
    w("    SNM_PAIR_FALLBACK();")
    w("    resume_lane(x0, y0, out0, L0, na, inb, scale, tol_eq, tol_kappa, allpos[0] ? 1 : -1, 0);")
    w("    resume_lane(x1, y1, out1, L0, na, inb, scale, tol_eq, tol_kappa, allpos[1] ? 1 : -1, 1);")
    w("    return 0;")
    w("scalar:   /* in the front: the lanes in `left` are solved alone, the others handed back */")
    w("    SNM_PAIR_FALLBACK();")
    w("    if (left[0]) (void)snm_solve_n3(x0, y0, out0);")
    w("    if (left[1]) (void)snm_solve_n3(x1, y1, out1);")
    w("    return (left[0] ? 0 : 1) | (left[1] ? 0 : 2);")
    w("#undef SNM_DROP")
    w("#undef SNM_LEAVE")
    w("}")
    w("")
    w("/* the batch entry point: two problems at a time (solve_pair_v); a problem handed")
    w(" * back (its partner left the common path, say a sign failure) waits for the next */")
    w("int snm_solve_batch_n3(int count, const double *x, const double *y, snm_result_n3 *out)")
    w("{")
    w("    int k, wait = -1;")
    w("    if (count < 0) return SNM_BAD_COUNT;")
    w("    if (count > 0 && (!x || !y || !out)) return SNM_NULL_ARGUMENT;")
    w("    for (k = 0; k < count; ++k) {")
    w("        int back;")
    w("        if (wait < 0) { wait = k; continue; }")
    w("        back = solve_pair_v(x + (size_t)wait * N * M, y + (size_t)wait * N * M, out + wait,")
    w("                            x + (size_t)k * N * M, y + (size_t)k * N * M, out + k);")
    w("        wait = back & 1 ? wait : (back & 2 ? k : -1);")
    w("    }")
    w("    if (wait >= 0) (void)snm_solve_n3(x + (size_t)wait * N * M, y + (size_t)wait * N * M, out + wait);")
    w("    return 0;")
    w("}")
    w("#else")
    w("/* the batch entry point without GCC/Clang vectors: one problem after the other */")
    w("int snm_solve_batch_n3(int count, const double *x, const double *y, snm_result_n3 *out)")
    w("{")
    w("    int k;")
    w("    if (count < 0) return SNM_BAD_COUNT;")
    w("    if (count > 0 && (!x || !y || !out)) return SNM_NULL_ARGUMENT;")
    w("    for (k = 0; k < count; ++k) (void)snm_solve_n3(x + (size_t)k * N * M, y + (size_t)k * N * M, out + k);")
    w("    return 0;")
    w("}")
    w("#endif")
    return "\n".join(L) + "\n"
