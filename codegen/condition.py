"""The condition estimate of the map (2), as IR statements shared by the
common paths of n = 3 (codegen.solve_n3) and n >= 4 (codegen.solve_general).

The data are the columns x_0..x_n, y_0..y_n; X = (x_0..x_{n-1}), c = X^-1 x_n
(Cramer: c_k = det X_k / det X, X_k being X with column k replaced by x_n),
likewise Y, d, and L = Y diag(d / c) X^-1 = sum_k T_k, T_k = (d_k / c_k) y_k
X^-1_k (X^-1_k: row k of X^-1).  Rounding every entry by a relative
DBL_EPSILON moves L by about cond DBL_EPSILON |L|, to first order, with the
independent contributions added in quadrature:

    cond^2 = K1 + sum_k (kx_k + ky_k) |T_k|^2 / |L|_F^2
    K1     = sum_k |X^-1_k|^2 |x_k|^2                 (X^-1 itself)
    kx_k   = sum_{j != k} |x_j|^2 |X^-1_j - (c_j / c_k) X^-1_k|^2
             + |x_n|^2 |X^-1_k|^2 / c_k^2              (det X_k: the rows of X_k^-1
                                                        by Sherman-Morrison)

with |X^-1_j - f X^-1_k|^2 = R_j - 2 f G_jk + f^2 R_k from the Gram matrix G
of the rows of X^-1 (R_k = G_kk; where the difference is small against
its terms, the noise is small against the |x_n|^2 term of the same sum)

and ky_k the same for Y.  T_k's relative error is that of det Y_k / det X_k
(c_k and d_k share X^-1_k's and Y^-1_k's near-singularities, which cancel
in T_k), so a minor close to zero counts once, not squared.  Every term is
invariant under scaling any column, so cond is scale-free.

The solution's error estimate (the result's sol[].error) carries
rho = cond DBL_EPSILON through (15)-(51) to first order, from the result
alone (templates/errors.c.j2 error_base and error_of, and _errors in
templates/snm.py.j2, the same formula): with sigma_1 < delta < sigma_n the
singular values (delta their middle one, (21)), kappa_1 = delta^2 /
sigma_n^2, kappa_2 = delta^2 / sigma_1^2 (33), w of (49) (cases I, II:
(1, 0), (0, 1)) and g_1, g_2 of (31):

    each sigma moves by rho sigma_n, so kappa_i by dk_1 = 2 rho kappa_1 (sigma_n / delta + 1),
    dk_2 = 2 rho kappa_2 (sigma_n / sigma_1 + sigma_n / delta);
    w_i^2 by D = (dk_1 (kappa_2 - 1) + dk_2 (1 - kappa_1)) / (kappa_2 - kappa_1)^2, so
    w_i by dw_i = D / (w_i + sqrt(w_i^2 + D))   (D / 2 w_i away from w_i = 0, sqrt(D) at it);
    v_1, v_n by rho sigma_n / (delta - sigma_1), rho sigma_n / (sigma_n - delta), times w_i: e_1, e_n;
    E_u = |(rho, dw_1, dw_2, e_1, e_n)|,
    E_p = |(rho, g_1 |(dw_1, e_1)| / |p|, g_2 |(dw_2, e_n)| / |p|)|,  |p|^2 = g_1^2 w_1^2 + g_2^2 w_2^2;
    error = max(E_u, E_p) max_i (|p| |x_i| / p^T x_i)   (the depths 1 / p^T x_i),

(|(a, b, ..)| the root of the sum of squares; error_base is max(E_u, E_p),
the same for every solution of a result, depth_factor the last factor) and,
for a family member, rho times the depth factor.  The C
template's general code computes cond as these statements do, operation by
operation (cond_estimate in templates/solve_lu.c.j2, for the bitwise batch
test); the numpy general code as _cond in templates/snm.py.j2.
"""
from __future__ import annotations

from .ir import Comment, Decl, Exit, Let, Out, Set


def _sum(terms):
    return " + ".join(terms)


def statements(n, xinv, yinv, c, d, na, nb, term2, lsq, label):
    """cond and the tolerances from it: xinv, yinv the rows of X^-1, Y^-1
    (n lists of n names or expressions), c, d, na(i), nb(i) the names of c_k,
    d_k, |x_i|^2, |y_i|^2; term2 the expressions of |T_k|^2 (in the scaling
    of L whose entries lsq lists; they may read Rx<k> = |X^-1_k|^2); data
    with cond DBL_EPSILON above SNM_TOL_COND exit at label."""
    b = [Comment("the condition estimate (codegen/condition.py): cond^2 = K1 + sum_k (kx_k + ky_k) "
                 "|T_k|^2 / |L|^2")]
    for v, inv in (("x", xinv), ("y", yinv)):
        b += [Let(f"G{v}{j}_{k}", _sum(f"{inv[j][r]} * {inv[k][r]}" for r in range(n)))
              for j in range(n) for k in range(j, n)]
        b += [Let(f"R{v}{k}", f"G{v}{k}_{k}") for k in range(n)]
    b.append(Let("K1x", _sum(f"Rx{k} * {na(k)}" for k in range(n))))
    for v, cc, nn in (("x", c, na), ("y", d, nb)):
        b += [Let(f"ic{v}{k}", f"1.0 / {cc[k]}") for k in range(n)]
        for k in range(n):
            parts = [f"{nn(n)} * R{v}{k} * (ic{v}{k} * ic{v}{k})"]
            for j in range(n):
                if j == k:
                    continue
                f, g = f"k{v}{k}_{j}", f"G{v}{min(j, k)}_{max(j, k)}"
                b.append(Let(f, f"{cc[j]} * ic{v}{k}"))
                parts.append(f"{nn(j)} * (R{v}{j} - 2.0 * {f} * {g} + {f} * {f} * R{v}{k})")
            b.append(Let(f"k{v}{k}", _sum(parts)))
    b += [Let(f"tt{k}", term2[k]) for k in range(n)]
    b += [Let("tsum", _sum(f"(kx{k} + ky{k}) * tt{k}" for k in range(n))),
          Let("lf", _sum(f"{e} * {e}" for e in lsq)),
          Let("cond", "sqrt(K1x + tsum / lf)"),
          Exit("~(cond * DBL_EPSILON <= SNM_TOL_COND)", label),
          Out("cond", "cond"),
          Let("te", "64.0 * DBL_EPSILON * cond"),
          Let("tol_eq", "sel(te > SNM_TOL_EQ, te, SNM_TOL_EQ)"),
          Let("tol_kappa", "SNM_TOL_KAPPA * DBL_EPSILON * cond"),
          Out("tol_eq", "tol_eq"), Out("tol_kappa", "tol_kappa")]
    return b


def error_statements(n, sigma, w1, w2, g1, g2, delta, solutions):
    """The error estimate of the common path's case VI solutions as IR
    statements (the formula above; templates/errors.c.j2 computes it for the
    general code): sigma the names of sigma_1..sigma_n, w1, w2, g1, g2 those
    of (49) and (31), delta that of (21); solutions: for each candidate j
    (pp, [(px_i, |x_i|^2)]) with pp = |p|^2 and px_i = p^T x_i (both from
    codegen.candidates.candidate).  Returns
    (statements, the names of the estimates)."""
    s1, s2 = sigma[0], sigma[-1]
    b = [Comment("the error estimate (codegen/condition.py): rho through (15), (49), (51), the depths"),
         Let("er_rho", "cond * DBL_EPSILON"),
         Let("er_a", f"{s2} / {delta}"), Let("er_b", f"{s2} / {s1}"),
         Let("er_k1", "1.0 / (er_a * er_a)"), Let("er_k2", "er_b * er_b * er_k1"),
         Let("er_iq", "1.0 / (er_k2 - er_k1)"),
         Let("er_D", "2.0 * er_rho * (er_k1 * (er_a + 1.0) * (er_k2 - 1.0) + er_k2 * (er_b + er_a) * (1.0 - er_k1))"
                     " * er_iq * er_iq"),
         Let("er_dw1", f"er_D / ({w1} + sqrt({w1} * {w1} + er_D))"),
         Let("er_dw2", f"er_D / ({w2} + sqrt({w2} * {w2} + er_D))"),
         Comment("v_1, v_n move by rho sigma_n / gap, where w_1, w_2 is not 0 (cases I, II: a gap may be 0)"),
         Let("er_v1", f"sel({w1} > 0.0, er_rho * {s2} * {w1} / ({delta} - {s1}), 0.0)"),
         Let("er_vn", f"sel({w2} > 0.0, er_rho * {s2} * {w2} / ({s2} - {delta}), 0.0)"),
         Let("er_Eu", "sqrt(er_rho * er_rho + er_dw1 * er_dw1 + er_dw2 * er_dw2 + er_v1 * er_v1 + er_vn * er_vn)"),
         Let("er_Ep", f"sqrt(er_rho * er_rho + ({g1} * {g1} * (er_dw1 * er_dw1 + er_v1 * er_v1) + "
                      f"{g2} * {g2} * (er_dw2 * er_dw2 + er_vn * er_vn)) / "
                      f"({g1} * {g1} * {w1} * {w1} + {g2} * {g2} * {w2} * {w2}))"),
         Let("er_E", "sel(er_Eu > er_Ep, er_Eu, er_Ep)")]
    names = []
    for j, (pp, pts) in enumerate(solutions):
        b += [Decl((f"er_df{j}",)), Set(f"er_df{j}", "1.0")]
        for i, (px, nx) in enumerate(pts):
            b += [Let(f"er_f{j}_{i}", f"{pp} * {nx} / ({px} * {px})"),
                  Set(f"er_df{j}", f"sel(er_f{j}_{i} > er_df{j}, er_f{j}_{i}, er_df{j})")]
        b += [Let(f"er_e{j}", f"er_E * sqrt(er_df{j})"),
              Let(f"er{j}", f"sel(er_e{j} < HUGE_VAL, er_e{j}, HUGE_VAL)")]
        names.append(f"er{j}")
    return b, names
