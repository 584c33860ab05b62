/* Driver of tests/test_complete.py (not generated): every problem on stdin
 * (an int count, then per problem x[12], y[12]) solved by snm_solve_n3 (the
 * generated solver: the common path and the template's general code) and by
 * snm_complete_n3 (the whole solve printed from codegen/complete.py).  The
 * statuses, cases, families, eps and solution counts must be the same, and
 * each solution's U, t, p and depths the same within twice the larger of
 * the two error estimates (relative; 1e-15 at least).  Prints
 *   complete ok COUNT identical K worst W
 *   kase K: C ...   (the solved problems of each case)   status S: C ...
 * or the first differences and exits 1. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "snm_n3.h"

int snm_complete_n3(const double x[12], const double y[12], snm_result_n3 *out);

static double rel(double a, double b, double s) { return fabs(a - b) / (s > 0 ? s : 1.0); }

int main(void)
{
    int count, k, bad = 0, ident = 0, kase[8] = {0}, status[32] = {0};
    double worst = 0.0;
    if (fread(&count, sizeof count, 1, stdin) != 1 || count < 1) return 2;
    for (k = 0; k < count; ++k) {
        double x[12], y[12];
        snm_result_n3 a, b;
        int ra, rb, j, i;
        if (fread(x, sizeof x, 1, stdin) != 1 || fread(y, sizeof y, 1, stdin) != 1) return 2;
        ra = snm_solve_n3(x, y, &a);
        rb = snm_complete_n3(x, y, &b);
        if (ra > 0) kase[a.kase & 7]++;
        else status[(-ra) & 31]++;
        if (ra != rb || a.status != b.status || a.nsol != b.nsol || a.kase != b.kase || a.family != b.family ||
            a.eps != b.eps) {
            if (bad++ < 10)
                printf("problem %d: rv %d / %d, kase %d / %d, family %d / %d, eps %d / %d\n", k, ra, rb, a.kase, b.kase,
                       a.family, b.family, a.eps, b.eps);
            continue;
        }
        if (memcmp(&a, &b, sizeof a) == 0) {
            ident++;
            continue;
        }
        for (j = 0; j < (ra > 0 ? a.nsol : 0); ++j) {
            const snm_solution_n3 *p = &a.sol[j], *q = &b.sol[j];
            double w = 0.0, np = 0.0, tol = 2.0 * fmax(p->error, q->error);
            for (i = 0; i < 3; ++i) np = fmax(np, fabs(p->p[i]));
            for (i = 0; i < 9; ++i) w = fmax(w, rel(p->U[i], q->U[i], 1.0));
            for (i = 0; i < 3; ++i) w = fmax(w, fmax(rel(p->t[i], q->t[i], 1.0), rel(p->p[i], q->p[i], np)));
            for (i = 0; i < 4; ++i) w = fmax(w, fmax(rel(p->alpha[i], q->alpha[i], p->alpha[i]),
                                                     rel(p->beta[i], q->beta[i], p->beta[i])));
            if (!(w <= fmax(tol, 1e-15))) {
                if (bad++ < 10) printf("problem %d, solution %d: differs by %g, estimates %g / %g\n", k, j, w, p->error, q->error);
            }
            worst = fmax(worst, w);
        }
    }
    if (bad) {
        printf("%d differences\n", bad);
        return 1;
    }
    printf("complete ok %d identical %d worst %g\n", count, ident, worst);
    for (k = 0; k < 8; ++k) if (kase[k]) printf("kase %d: %d\n", k, kase[k]);
    for (k = 0; k < 32; ++k) if (status[k]) printf("status %d: %d\n", -k, status[k]);
    return 0;
}
