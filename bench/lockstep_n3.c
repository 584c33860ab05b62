/* Experiment, not part of the library (session 4, issue 4): does solving two
 * n = 3 problems in lockstep shorten the time per problem of the latency-bound
 * part of the solve, the start and one-shot cleanup of (15)?  svd_pair runs the
 * same arithmetic as the generated start_n3 and svd_jacobi (one-shot path),
 * block by block for two problems; main checks it gives bitwise the same
 * sigma and V as svd_jacobi, then times both on 1000 random matrices.
 *   cc -std=c99 -O2 -I generated/c bench/lockstep_n3.c -lm -o /tmp/lockstep && /tmp/lockstep
 * Measured (gcc 12 -O2, this machine, two runs): single 125 ns, pair 85 ns per
 * problem (0.68x), bitwise the same results. */
#define _POSIX_C_SOURCE 199309L
#include "snm_n3.c"

/* lockstep experiment: two problems' start + one-shot cleanup, block by block */
static void svd_pair(const double L[2][9], double sigma[2][3], double V[2][9], int ok[2])
{
    double s[2][6], q[2], pp[2], r[2], c[2], sn[2], v1[2][3], v3[2][3], A[2][9];
    int l;
    for (l = 0; l < 2; ++l) {
        const double *Ll = L[l];
        double *sl = s[l], p2;
        sl[0] = Ll[0] * Ll[0] + Ll[3] * Ll[3] + Ll[6] * Ll[6];
        sl[1] = Ll[0] * Ll[1] + Ll[3] * Ll[4] + Ll[6] * Ll[7];
        sl[2] = Ll[0] * Ll[2] + Ll[3] * Ll[5] + Ll[6] * Ll[8];
        sl[3] = Ll[1] * Ll[1] + Ll[4] * Ll[4] + Ll[7] * Ll[7];
        sl[4] = Ll[1] * Ll[2] + Ll[4] * Ll[5] + Ll[7] * Ll[8];
        sl[5] = Ll[2] * Ll[2] + Ll[5] * Ll[5] + Ll[8] * Ll[8];
        q[l] = (sl[0] + sl[3] + sl[5]) * (1.0 / 3.0);
        {
            const double b00 = sl[0] - q[l], b11 = sl[3] - q[l], b22 = sl[5] - q[l], b01 = sl[1], b02 = sl[2], b12 = sl[4];
            p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (b01 * b01 + b02 * b02 + b12 * b12);
            ok[l] = p2 > 0.0 && p2 < HUGE_VAL;
            pp[l] = sqrt(p2 * (1.0 / 6.0));
            r[l] = (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02)) /
                (2.0 * pp[l] * pp[l] * pp[l]);
        }
        r[l] = r[l] < -1.0 ? -1.0 : (r[l] > 1.0 ? 1.0 : r[l]);
    }
    for (l = 0; l < 2; ++l) {
        const double z = sqrt(0.5 + 0.5 * r[l]);
        c[l] = estrin(SNM_F, 17, 2.0 * z - 1.0);
        sn[l] = estrin(SNM_G, 19, 2.0 * z - 1.0) * sqrt(0.5 - 0.5 * r[l]);
    }
    for (l = 0; l < 2; ++l)
        ok[l] &= eigvec3(s[l], q[l] + 2.0 * pp[l] * c[l], v3[l]) & eigvec3(s[l], q[l] - pp[l] * (c[l] + 1.7320508075688772 * sn[l]), v1[l]);
    for (l = 0; l < 2; ++l) {
        double *Vl = V[l], d = v1[l][0] * v3[l][0] + v1[l][1] * v3[l][1] + v1[l][2] * v3[l][2], f;
        ok[l] &= fabs(d) < 1e-5;
        v1[l][0] -= d * v3[l][0]; v1[l][1] -= d * v3[l][1]; v1[l][2] -= d * v3[l][2];
        f = 1.0 + 0.5 * d * d;
        Vl[0] = v1[l][0] * f; Vl[3] = v1[l][1] * f; Vl[6] = v1[l][2] * f;
        Vl[2] = v3[l][0]; Vl[5] = v3[l][1]; Vl[8] = v3[l][2];
        Vl[1] = Vl[5] * Vl[6] - Vl[8] * Vl[3];
        Vl[4] = Vl[8] * Vl[0] - Vl[2] * Vl[6];
        Vl[7] = Vl[2] * Vl[3] - Vl[5] * Vl[0];
    }
    for (l = 0; l < 2; ++l) {
        const double *Ll = L[l];
        double *Al = A[l], *Vl = V[l];
        int rr;
        for (rr = 0; rr < 3; ++rr) {
            Al[rr * 3 + 0] = Ll[rr * 3 + 0] * Vl[0] + Ll[rr * 3 + 1] * Vl[3] + Ll[rr * 3 + 2] * Vl[6];
            Al[rr * 3 + 1] = Ll[rr * 3 + 0] * Vl[1] + Ll[rr * 3 + 1] * Vl[4] + Ll[rr * 3 + 2] * Vl[7];
            Al[rr * 3 + 2] = Ll[rr * 3 + 0] * Vl[2] + Ll[rr * 3 + 1] * Vl[5] + Ll[rr * 3 + 2] * Vl[8];
        }
        {
            const double g01 = Al[0] * Al[1] + Al[3] * Al[4] + Al[6] * Al[7];
            const double g02 = Al[0] * Al[2] + Al[3] * Al[5] + Al[6] * Al[8];
            const double g12 = Al[1] * Al[2] + Al[4] * Al[5] + Al[7] * Al[8];
            const double a0 = Al[0] * Al[0] + Al[3] * Al[3] + Al[6] * Al[6];
            const double a1 = Al[1] * Al[1] + Al[4] * Al[4] + Al[7] * Al[7];
            const double a2 = Al[2] * Al[2] + Al[5] * Al[5] + Al[8] * Al[8];
            const double t01 = g01 / (a1 - a0), t02 = g02 / (a2 - a0), t12 = g12 / (a2 - a1);
            ok[l] &= fabs(g01) < 1e-9 * fabs(a1 - a0) && fabs(g02) < 1e-9 * fabs(a2 - a0) && fabs(g12) < 1e-9 * fabs(a2 - a1);
            { const double s0 = Vl[0], s1 = Vl[1], s2 = Vl[2];
              Vl[0] = s0 - t01 * s1 - t02 * s2; Vl[1] = s1 + t01 * s0 - t12 * s2; Vl[2] = s2 + t02 * s0 + t12 * s1; }
            { const double s0 = Vl[3], s1 = Vl[4], s2 = Vl[5];
              Vl[3] = s0 - t01 * s1 - t02 * s2; Vl[4] = s1 + t01 * s0 - t12 * s2; Vl[5] = s2 + t02 * s0 + t12 * s1; }
            { const double s0 = Vl[6], s1 = Vl[7], s2 = Vl[8];
              Vl[6] = s0 - t01 * s1 - t02 * s2; Vl[7] = s1 + t01 * s0 - t12 * s2; Vl[8] = s2 + t02 * s0 + t12 * s1; }
            sigma[l][0] = sqrt(a0 - t01 * g01 - t02 * g02);
            sigma[l][1] = sqrt(a1 + t01 * g01 - t12 * g12);
            sigma[l][2] = sqrt(a2 + t02 * g02 + t12 * g12);
            ok[l] &= sigma[l][0] <= sigma[l][1] && sigma[l][1] <= sigma[l][2];
        }
    }
}

#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
int main(void)
{
    enum { K = 1000 };
    static double L[K][9], sg[3], V[9], S2[2][3], V2[2][9];
    double acc = 0, best1 = 1e9, best2 = 1e9, md = 0;
    int k, i, rep, ok[2], nf = 0;
    srand(7);
    for (k = 0; k < K; ++k) for (i = 0; i < 9; ++i) L[k][i] = (double)rand() / RAND_MAX - 0.5 + (i % 4 == 0);
    for (k = 0; k < K; k += 2) {   /* agreement */
        svd_pair((const double (*)[9])L[k], S2, V2, ok);
        for (i = 0; i < 2; ++i) {
            if (!ok[i]) { nf++; continue; }
            svd_jacobi(L[k + i], sg, V);
            for (int j = 0; j < 3; ++j) md = fmax(md, fabs(sg[j] - S2[i][j]));
            for (int j = 0; j < 9; ++j) md = fmax(md, fabs(V[j] - V2[i][j]));
        }
    }
    printf("pair vs single: max diff %.2e, %d lanes not on the one-shot path\n", md, nf);
    for (rep = 0; rep < 30; ++rep) {
        double t0 = now(), t;
        for (k = 0; k < K; ++k) { svd_jacobi(L[k], sg, V); acc += sg[0] + V[4]; }
        t = (now() - t0) / K * 1e9; if (t < best1) best1 = t;
        t0 = now();
        for (k = 0; k < K; k += 2) { svd_pair((const double (*)[9])L[k], S2, V2, ok); acc += S2[0][0] + V2[1][4] + ok[0]; }
        t = (now() - t0) / K * 1e9; if (t < best2) best2 = t;
    }
    printf("single %.1f ns, pair %.1f ns per problem (%g)\n", best1, best2, acc * 0);
    return 0;
}
