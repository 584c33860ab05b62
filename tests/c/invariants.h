/* Invariants of a result of the generated solver (not generated), shared by
 * the sanitizer driver (driver.c.in) and the fuzz target (fuzz.c.in).  The
 * including file defines N, M, SNM_RES, SNM_SOL before including it.
 * check_result returns NULL or a message naming the violation. */
#include <math.h>

static const char *check_result(const SNM_RES *res, int rv, int m)
{
    int i, j, k;
    if (rv != res->status) return "return value differs from status";
    if (rv <= 0) {
        if (rv < -10 || rv == 0) return "unknown status";
        if (res->nsol != 0) return "a failure with solutions";
        return 0;
    }
    if (rv > 2 || res->nsol != rv) return "nsol differs from the return value";
    if (res->family && rv != 1) return "a family with more than one member";
    if (!(res->cond >= 1.0 - 1e-12) || !(res->cond * 2.220446049250313e-16 <= 1e-6))
        return "the condition estimate of a solved result not in [1, SNM_TOL_COND / DBL_EPSILON]";
    for (j = 0; j < res->nsol; ++j) {
        const SNM_SOL *s = &res->sol[j];
        double tn = 0.0, lim;
        for (i = 0; i < N * N; ++i) if (!isfinite(s->U[i])) return "U not finite";
        for (i = 0; i < N; ++i) if (!isfinite(s->t[i]) || !isfinite(s->p[i])) return "t or p not finite";
        for (i = 0; i < M && i < m; ++i)
            if (!(s->alpha[i] > 0.0) || !(s->beta[i] > 0.0) || !isfinite(s->alpha[i]) || !isfinite(s->beta[i]))
                return "a depth not positive and finite";
        /* the documented guard: every residual of (1) and of U^T U = I at most
         * max(1e-8, 100 tol_eq), and reported in s->residual */
        lim = fmax(1e-8, 100.0 * res->tol_eq) * (1.0 + 1e-12) + 1e-15;
        if (!(s->residual <= lim) || !(s->residual >= 0.0)) return "residual above the documented guard";
        /* the error estimate: at least the rounding of the map, never NaN */
        if (!(s->error >= res->cond * 2.220446049250313e-16 * (1.0 - 1e-12)) || !(s->error <= HUGE_VAL))
            return "the error estimate below cond DBL_EPSILON or NaN";
        for (i = 0; i < N; ++i) tn += s->t[i] * s->t[i];
        if (!(res->family && res->kase == 1) && fabs(sqrt(tn) - 1.0) > 4.0 * lim) return "|t| is not 1";
        for (i = 0; i < N; ++i)
            for (k = 0; k < N; ++k) {
                double g = 0.0;
                int r;
                for (r = 0; r < N; ++r) g += s->U[r * N + i] * s->U[r * N + k];
                if (fabs(g - (i == k)) > lim) return "U is not orthogonal beyond the guard";
            }
    }
    return 0;
}
