/* snmotion._estimate: robust estimation (RANSAC) over the generated minimal
 * solvers generated/c/snm_n3.c .. snm_n6.c, written by hand.
 *
 * The loop (ransac):
 *   - seeded: a splitmix64 stream from the caller's 64-bit seed; the same
 *     seed and data give the same samples, the same model and the same
 *     iteration count on every run (no global state, no time, no threads);
 *   - minimal samples of n+1 distinct matches, drawn SNM_BATCH at a time and
 *     solved by one snm_solve_batch_n<n> call (for n = 3 two problems per
 *     vector instruction).  The solver is the early rejection: the sign test
 *     (5) refuses a sample before any SVD (SNM_INCONSISTENT_SIGNS), the depth
 *     checks (40) and beta > 0 refuse one whose every candidate puts a sample
 *     point behind a camera (SNM_NO_POSITIVE_DEPTHS), degenerate samples
 *     (duplicated or collinear points) are SNM_NOT_GENERAL_POSITION; the
 *     counts per status are reported.  For n >= 4 a noisy sample has no
 *     exact solution (its map lacks the n-2 equal singular values of (19):
 *     SNM_MULTIPLICITY_FAILS, or SNM_NO_REAL_INTERSECTION); its map is then
 *     scored as it is, without the plane's depth check, and the caller
 *     projects the final map on the consistent ones before decomposing it;
 *   - scoring: the up to two poses of a sample share one map H = U + t p^T
 *     (lemma (3)), so the image error of every match is computed once; a
 *     match is an inlier of pose j when its error is below the threshold,
 *     it is in front of camera 2 (y_i^T H x_i > 0, i.e. beta_i > 0) and in
 *     front of pose j's plane (p_j^T x_i > 0, i.e. alpha_i > 0; not checked
 *     for a pure rotation, whose plane is free).  MSAC score: the sum over
 *     all matches of min(e_i, thr^2), e_i the squared error (thr^2 for a
 *     match that fails a depth check); lower is better.  A model stops being
 *     scored once its partial score exceeds the best one (it cannot win);
 *   - errors: "pixel" (n = 3): the Sampson error in pixels, the first-order
 *     distance of the match (p1_i, p2_i), a point of R^4, to the set of
 *     matches the homography allows, with the pixel noise of both images
 *     (K1 and K2 map it to normalised coordinates); under Gaussian noise of
 *     sigma pixels on every coordinate its square is about sigma^2 chi^2(2),
 *     whatever the homography magnifies, so a threshold of 3 sigma keeps
 *     about 99% of the inliers (the transfer error into image 2, which
 *     OpenCV and PoseLib threshold, also carries image 1's noise magnified
 *     by H); "angle" (any n): the sine of the angle between y_i and H x_i,
 *     e_i = sin^2, thresholded at sin(threshold)^2;
 *   - adaptive stopping: after a new best pose with k inliers out of N, the
 *     loop needs log(1 - confidence) / log(1 - (k/N)^(n+1)) samples; it stops
 *     at the larger of that and min_iterations, and always at
 *     max_iterations (the hard cap: every iteration costs one solve and at
 *     most one pass over the matches, so the call ends).
 *
 * refine: Levenberg-Marquardt on the n^2 entries of the map minimising the
 * weighted sum of squared errors (weights from the caller, 0 for a match
 * left out), on the same error: pixel mode the Sampson error; angle mode the
 * rejection of unit y_i from the unit H x_i, whose length is the sine of
 * the angle.  H is kept at unit Frobenius norm (the
 * scale is the one direction the errors do not see; the damping fixes it).
 *
 * residuals: the squared error e_i of every match under a map (-1 for a
 * match behind camera 2).
 *
 * estimate: the whole robust estimate in one call (the caller only checks the input and wraps the result):
 * the loop; the chance test of its best model (a Poisson tail per number of extra inliers, union bound over
 * the models scored; see chance()); the local optimisation (refine with robust weights, the inliers
 * recomputed, repeated while the MSAC score improves); for n = 3 the decomposition of the refined map with
 * every inlier in the depth checks (snm_decompose_n3), the score of the first pose and every pose's depths of
 * the inliers.  Sums that decide or are reported (the MSAC scores, the weights' total) are taken in numpy's
 * pairwise order, so they are the values numpy's sum gives.
 *
 * Python interface (buffer protocol only, as snmotion._native):
 *   estimate(n, x, y, A_or_None, thr, confidence, max_iter, min_iter, seed, refine, mask_out, out)
 *       -> (code, iterations, loop_inliers, rejected, sample, scored, p, lam, rounds, npose, score, num_inliers)
 *   ransac(n, x, y, A_or_None, thr, confidence, max_iter, min_iter, seed, mask_out, H_out, P_out)
 *       -> (found, iterations, num_inliers, score, pose, nsol, family, rejected, sample)
 *   refine(n, x, y, A_or_None, w, H_inout, max_iter) -> (cost, iterations)   w: N float64 weights
 *   residuals(n, x, y, A_or_None, H, e_out) -> None
 * x, y: C-contiguous float64 n x N (row-major: x[r * N + i]); A: 6 float64,
 * (K[0][0], K[0][1], K[1][1]) of K1 then of K2, for the pixel error, None
 * for the angle; mask: N bytes.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "snm_n3.h"
#include "snm_n4.h"
#include "snm_n5.h"
#include "snm_n6.h"

#define NMAX 6
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define SNM_BATCH 8
#define NSTATUS 11      /* statuses 0 (solved) .. -10 */

typedef int (*batch_fn)(int, const double *, const double *, void *);

/* what the loop needs of one solver result */
typedef struct {
    int status, nsol, family;
    double U[2][NMAX * NMAX], t[2][NMAX], p[2][NMAX];
    double L[NMAX * NMAX];          /* the map (2), for the statuses that compute it */
} cand_t;

typedef void (*extract_fn)(const void *, cand_t *);

#define EXTRACT(N)                                                                    \
    static void extract_n##N(const void *res, cand_t *c)                              \
    {                                                                                 \
        const snm_result_n##N *r = (const snm_result_n##N *)res;                     \
        int j;                                                                        \
        c->status = r->status;                                                        \
        c->family = r->status > 0 && r->family;                                       \
        c->nsol = r->status > 0 ? (r->nsol < 2 ? r->nsol : 2) : 0;                   \
        if (r->status == SNM_MULTIPLICITY_FAILS || r->status == SNM_NO_REAL_INTERSECTION) \
            memcpy(c->L, r->L, sizeof r->L);                                          \
        for (j = 0; j < c->nsol; j++) {                                               \
            memcpy(c->U[j], r->sol[j].U, sizeof r->sol[j].U);                        \
            memcpy(c->t[j], r->sol[j].t, sizeof r->sol[j].t);                        \
            memcpy(c->p[j], r->sol[j].p, sizeof r->sol[j].p);                        \
        }                                                                             \
    }
EXTRACT(3)
EXTRACT(4)
EXTRACT(5)
EXTRACT(6)

typedef struct {
    batch_fn batch;
    extract_fn extract;
    size_t res_size;
} solver_t;

static const solver_t SOLVERS[4] = {
    {(batch_fn)snm_solve_batch_n3, extract_n3, sizeof(snm_result_n3)},
    {(batch_fn)snm_solve_batch_n4, extract_n4, sizeof(snm_result_n4)},
    {(batch_fn)snm_solve_batch_n5, extract_n5, sizeof(snm_result_n5)},
    {(batch_fn)snm_solve_batch_n6, extract_n6, sizeof(snm_result_n6)},
};

/* ------------------------------------------------------------------ random */

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* uniform in [0, m), m >= 1, without modulo bias */
static uint64_t below(uint64_t *s, uint64_t m)
{
    uint64_t lim = UINT64_MAX - UINT64_MAX % m, v;
    do v = splitmix64(s); while (v >= lim);
    return v % m;
}

/* ------------------------------------------------------------------ data */

typedef struct {
    int n, N, pixel;
    double s1[3], s2[3];        /* pixel: covariances (xx, xy, yy) of the normalised coordinates of views 1, 2
                                   for unit pixel noise, A^-1 A^-T of each view's A (the Sampson error) */
    const double *x, *y;        /* caller's n x N row-major */
    double *xp;                 /* point-major rays x_i: xp[i * n + r] */
    double *yp;                 /* point-major: unit y_i (angle) or (u, v) = pi(y_i) (pixel, 2 per point) */
    int *order;                 /* stored point k is the caller's match order[k] (NULL: the same order) */
    double A[6];                /* pixel: the caller's (f, s, g) of K1 then K2 */
} data_t;

/* shuffle: nonzero to store the points in a seeded random order (the loop scores them in that order, so
 * that its early exits see a fair prefix of the matches whatever their order in the caller's arrays) */
static int data_init(data_t *d, int n, int N, const double *x, const double *y, const double *A, int shuffle,
                     uint64_t seed)
{
    int i, r;
    d->order = NULL;
    d->n = n;
    d->N = N;
    d->x = x;
    d->y = y;
    d->pixel = A != NULL;
    if (A) {
        int v;
        memcpy(d->A, A, sizeof d->A);
        for (v = 0; v < 2; v++) {
            /* A = [[f, s], [0, g]]: A^-1 = [[1/f, -s/(f g)], [0, 1/g]], covariance A^-1 A^-T */
            double f = A[3 * v], sk = A[3 * v + 1], g = A[3 * v + 2], i00 = 1 / f, i01 = -sk / (f * g), i11 = 1 / g;
            double *S = v ? d->s2 : d->s1;
            S[0] = i00 * i00 + i01 * i01;
            S[1] = i01 * i11;
            S[2] = i11 * i11;
        }
    }
    d->xp = PyMem_RawMalloc(sizeof(double) * (size_t)N * (size_t)n);
    d->yp = PyMem_RawMalloc(sizeof(double) * (size_t)N * (size_t)n);
    if (shuffle) d->order = PyMem_RawMalloc(sizeof(int) * (size_t)N);
    if (!d->xp || !d->yp || (shuffle && !d->order)) {
        PyMem_RawFree(d->xp);
        PyMem_RawFree(d->yp);
        PyMem_RawFree(d->order);
        return -1;
    }
    if (shuffle) {                      /* Fisher-Yates from the seed's own stream */
        uint64_t st = seed ^ 0x6A09E667F3BCC909ULL;
        for (i = 0; i < N; i++) d->order[i] = i;
        for (i = N - 1; i > 0; i--) {
            int j = (int)below(&st, (uint64_t)i + 1), t = d->order[i];
            d->order[i] = d->order[j];
            d->order[j] = t;
        }
    }
    for (i = 0; i < N; i++) {
        size_t o = (size_t)(shuffle ? d->order[i] : i);
        for (r = 0; r < n; r++) d->xp[i * n + r] = x[(size_t)r * N + o];
        if (d->pixel) {
            double z = d->xp[i * n + 2];
            if (z > 0)                  /* pixel rays (u, v, 1): the homogeneous point of image 1 */
                for (r = 0; r < 3; r++) d->xp[i * n + r] /= z;
            d->yp[i * n] = y[o] / y[2 * (size_t)N + o];
            d->yp[i * n + 1] = y[(size_t)N + o] / y[2 * (size_t)N + o];
        } else {
            double s = 0;
            for (r = 0; r < n; r++) s += y[(size_t)r * N + o] * y[(size_t)r * N + o];
            s = s > 0 ? 1.0 / sqrt(s) : 0.0;
            for (r = 0; r < n; r++) d->yp[i * n + r] = y[(size_t)r * N + o] * s;
        }
    }
    return 0;
}

static void data_free(data_t *d)
{
    PyMem_RawFree(d->xp);
    PyMem_RawFree(d->yp);
    PyMem_RawFree(d->order);
}

static int resid_jac(const data_t *d, const double *H, int i, double *rv, double *J);

/* squared error of the match (xi, yi) (stored points, see data_t) under H (n x n row-major); -1 when behind
 * camera 2 */
static double err2_of(const data_t *d, const double *H, const double *xi, const double *yi)
{
    int n = d->n, r, c;
    double h[NMAX];
    if (d->pixel) {
        /* the Sampson error of resid_jac, e^T S^-1 e, without its square roots */
        double b0 = yi[0], b1 = yi[1], e1, e2, j00, j01, j10, j11, S0, S1, S2, det;
        const double *C = d->s1, *D = d->s2;
        for (r = 0; r < 3; r++) h[r] = H[r * 3] * xi[0] + H[r * 3 + 1] * xi[1] + H[r * 3 + 2] * xi[2];
        if (!(h[2] > 0)) return -1.0;
        if (xi[2] != 1.0) {            /* pixel rays are stored with z = 1 (a division by 1 changes nothing) */
            h[0] /= xi[2];
            h[1] /= xi[2];
            h[2] /= xi[2];
        }
        e1 = b1 * h[2] - h[1];
        e2 = h[0] - b0 * h[2];
        j00 = b1 * H[6] - H[3];
        j01 = b1 * H[7] - H[4];
        j10 = H[0] - b0 * H[6];
        j11 = H[1] - b0 * H[7];
        S0 = (j00 * C[0] + j01 * C[1]) * j00 + (j00 * C[1] + j01 * C[2]) * j01 + h[2] * h[2] * D[2];
        S1 = (j00 * C[0] + j01 * C[1]) * j10 + (j00 * C[1] + j01 * C[2]) * j11 - h[2] * h[2] * D[1];
        S2 = (j10 * C[0] + j11 * C[1]) * j10 + (j10 * C[1] + j11 * C[2]) * j11 + h[2] * h[2] * D[0];
        det = S0 * S2 - S1 * S1;
        if (!(det > 0)) return -1.0;
        return (S2 * e1 * e1 - 2 * S1 * e1 * e2 + S0 * e2 * e2) / det;
    }
    for (r = 0; r < n; r++) {
        double s = 0;
        for (c = 0; c < n; c++) s += H[r * n + c] * xi[c];
        h[r] = s;
    }
    {
        double cy = 0, hh = 0, e = 0;
        for (r = 0; r < n; r++) {
            cy += h[r] * yi[r];
            hh += h[r] * h[r];
        }
        if (!(cy > 0) || !(hh > 0)) return -1.0;
        for (r = 0; r < n; r++) {
            double q = h[r] - cy * yi[r];
            e += q * q;
        }
        return e / hh;              /* sin^2 of the angle, without the cancellation of 1 - cos^2 */
    }
}

/* squared error of stored match i under H; -1 when behind camera 2 */
static double err2(const data_t *d, const double *H, int i)
{
    return err2_of(d, H, d->xp + (size_t)i * d->n, d->yp + (size_t)i * d->n);
}

static double dotn(const double *a, const double *b, int n)
{
    double s = 0;
    int r;
    for (r = 0; r < n; r++) s += a[r] * b[r];
    return s;
}

/* MSAC scores of the np poses sharing H; returns 0 when stopped early
 * because every partial score exceeded `best` */
static int score_poses(const data_t *d, const double *H, int np, const double (*P)[NMAX], int check_p, double thr2,
                       double best, int best_count, double *score, int *count)
{
    int i, j, n = d->n;
    for (j = 0; j < np; j++) {
        score[j] = 0;
        count[j] = 0;
    }
    for (i = 0; i < d->N; i++) {
        double e = err2(d, H, i);
        int geo = e >= 0 && e < thr2;
        for (j = 0; j < np; j++) {
            int ok = geo && (!check_p || dotn(P[j], d->xp + (size_t)i * n, n) > 0);
            score[j] += ok ? e : thr2;
            count[j] += ok;
        }
        if ((i & 63) == 63) {
            /* stop when no pose can beat the best score any more, or when every pose has so far found
             * fewer than half the inliers the best one has per match (in the shuffled order, a model as
             * good as the best falls that far behind after 64 matches with a probability of about 1%
             * at an inlier ratio of 0.25, less at higher ratios and later checks) */
            double lo = score[0];
            int hi = count[0];
            for (j = 1; j < np; j++) {
                lo = score[j] < lo ? score[j] : lo;
                hi = count[j] > hi ? count[j] : hi;
            }
            if (lo > best) return 0;
            if (best_count > 0 && 2.0 * hi * d->N < (double)best_count * (i + 1)) return 0;
        }
    }
    return 1;
}

/* ------------------------------------------------------------------ the loop */

typedef struct {
    int found, iterations, num_inliers, pose, nsol, family;
    double score;
    long rejected[NSTATUS];
    int sample[NMAX + 1];
} ransac_out;

static double needed_iterations(int k, int N, int n, double confidence)
{
    double w = (double)k / N, q;
    if (k >= N) return 0;
    q = pow(w, n + 1);
    if (!(q > 0)) return INFINITY;
    if (q >= 1) return 0;
    return log(1 - confidence) / log1p(-q);
}

static int run_ransac(int n, const data_t *d, double thr2, double confidence, long max_iter, long min_iter,
                      uint64_t seed, unsigned char *mask, double *H_out, double *P_out, ransac_out *o)
{
    const solver_t *sv = &SOLVERS[n - 3];
    int N = d->N, m = n + 1, nn = n * (n + 1), b, k, r, i, j;
    double *xs, *ys, best = INFINITY, need = INFINITY;
    double bestH[NMAX * NMAX], bestP[2][NMAX];
    int best_sample[NMAX + 1], idx[SNM_BATCH][NMAX + 1], check_p, best_check_p = 1;
    unsigned char *res;
    cand_t c;
    uint64_t st = seed;
    long it = 0;

    memset(o, 0, sizeof *o);
    o->pose = -1;
    if (N == m && max_iter > 1) max_iter = 1;        /* one sample is all there is */
    xs = PyMem_RawMalloc(sizeof(double) * SNM_BATCH * nn);
    ys = PyMem_RawMalloc(sizeof(double) * SNM_BATCH * nn);
    res = PyMem_RawMalloc(sv->res_size * SNM_BATCH);
    if (!xs || !ys || !res) {
        PyMem_RawFree(xs);
        PyMem_RawFree(ys);
        PyMem_RawFree(res);
        return -1;
    }
    while (it < max_iter && !(it >= min_iter && it >= need)) {
        int cnt = (int)((max_iter - it) < SNM_BATCH ? (max_iter - it) : SNM_BATCH);
        for (b = 0; b < cnt; b++) {
            for (k = 0; k < m; k++) {             /* n+1 distinct indices */
                int v, dup;
                do {
                    v = (int)below(&st, (uint64_t)N);
                    dup = 0;
                    for (j = 0; j < k; j++) dup |= idx[b][j] == v;
                } while (dup);
                idx[b][k] = v;
                for (r = 0; r < n; r++) {
                    xs[b * nn + r * m + k] = d->x[(size_t)r * N + v];
                    ys[b * nn + r * m + k] = d->y[(size_t)r * N + v];
                }
            }
        }
        sv->batch(cnt, xs, ys, res);
        for (b = 0; b < cnt && !(it >= min_iter && it >= need); b++) {
            double H[NMAX * NMAX], sc[2];
            int ct[2];
            it++;
            sv->extract(res + sv->res_size * b, &c);
            if (c.status == SNM_MULTIPLICITY_FAILS || c.status == SNM_NO_REAL_INTERSECTION) {
                /* n >= 4: noise breaks the n-2 equal singular values (19) that an exact sample has;
                 * the sample's map is still scored (the image error needs only the map), with the
                 * second camera's depth check and without the plane's; the caller projects the
                 * refined map on the consistent ones and decomposes it */
                o->rejected[-c.status]++;
                memcpy(H, c.L, sizeof(double) * n * n);
                c.nsol = 1;
                c.family = 0;
                check_p = 0;
            } else if (c.status <= 0) {
                int s = -c.status;
                o->rejected[s < NSTATUS ? s : NSTATUS - 1]++;
                continue;
            } else {
                o->rejected[0]++;
                for (r = 0; r < n; r++)
                    for (k = 0; k < n; k++) H[r * n + k] = c.U[0][r * n + k] + c.t[0][r] * c.p[0][k];
                check_p = 1;                  /* a pure rotation (t = 0) leaves the plane free */
                if (c.family) {
                    check_p = 0;
                    for (r = 0; r < n; r++) check_p |= c.t[0][r] != 0;
                }
            }
            if (!score_poses(d, H, c.nsol, (const double (*)[NMAX])c.p, check_p, thr2, best, o->num_inliers, sc,
                             ct))
                continue;
            for (j = 0; j < c.nsol; j++) {
                /* a better score, or the same score with more inliers; the first found wins ties */
                if (sc[j] < best || (sc[j] == best && ct[j] > o->num_inliers)) {
                    best = sc[j];
                    o->found = 1;
                    o->num_inliers = ct[j];
                    o->nsol = c.nsol;
                    o->pose = j;
                    o->family = c.family;
                    memcpy(bestH, H, sizeof(double) * n * n);
                    memcpy(bestP, c.p, sizeof bestP);
                    memcpy(best_sample, idx[b], sizeof(int) * m);
                    best_check_p = check_p;
                    need = needed_iterations(ct[j], N, n, confidence);
                }
            }
        }
    }
    o->iterations = (int)it;
    o->score = best;
    if (o->found) {
        memcpy(H_out, bestH, sizeof(double) * n * n);
        memcpy(P_out, bestP, sizeof(double) * 2 * NMAX);
        memcpy(o->sample, best_sample, sizeof(int) * m);
        for (i = 0; i < N; i++) {
            double e = err2(d, bestH, i);
            mask[d->order ? d->order[i] : i] =
                e >= 0 && e < thr2 && (!best_check_p || dotn(bestP[o->pose], d->xp + (size_t)i * n, n) > 0);
        }
    } else {
        memset(mask, 0, (size_t)N);
    }
    PyMem_RawFree(xs);
    PyMem_RawFree(ys);
    PyMem_RawFree(res);
    return 0;
}

/* ------------------------------------------------------------------ refinement */

/* residual vector of match i (2 for pixel, n for angle) and its Jacobian
 * with respect to vec(H) (row-major, rdim x n^2); returns 0 when behind */
static int resid_jac(const data_t *d, const double *H, int i, double *rv, double *J)
{
    int n = d->n, r, c, q;
    const double *xi = d->xp + (size_t)i * n, *yi = d->yp + (size_t)i * n;
    double h[NMAX];
    for (r = 0; r < n; r++) {
        double s = 0;
        for (c = 0; c < n; c++) s += H[r * n + c] * xi[c];
        h[r] = s;
    }
    if (d->pixel) {
        /* Sampson: e = the first two rows of pi(y) x H x (algebraic), whitened by S = J Sigma J^T with J its
         * derivative in the four image coordinates; r = W e, W^T W = S^-1, so |r|^2 is the Sampson error in
         * pixels^2.  The Jacobian holds W fixed (Gauss-Newton on the whitened residual); the cost is exact. */
        double a0 = xi[0], a1 = xi[1], b0 = yi[0], b1 = yi[1], e1, e2, j[2][2], S0, S1, S2;
        double l11, l21, l22, w00, w10, w11, h0 = h[0], h1 = h[1], h2 = h[2];
        if (xi[2] != 1.0) {            /* pixel rays are stored with z = 1 (a division by 1 changes nothing) */
            a0 /= xi[2];
            a1 /= xi[2];
            h0 /= xi[2];
            h1 /= xi[2];
            h2 /= xi[2];
        }
        if (!(h[2] > 0)) return 0;
        e1 = b1 * h2 - h1;
        e2 = h0 - b0 * h2;
        for (c = 0; c < 2; c++) {
            j[0][c] = b1 * H[6 + c] - H[3 + c];
            j[1][c] = H[c] - b0 * H[6 + c];
        }
        /* S = Ja S1 Ja^T + Jb S2 Jb^T, Jb = [[0, h2], [-h2, 0]] */
        {
            const double *C = d->s1, *D = d->s2;
            double q00 = j[0][0] * C[0] + j[0][1] * C[1], q01 = j[0][0] * C[1] + j[0][1] * C[2];
            double q10 = j[1][0] * C[0] + j[1][1] * C[1], q11 = j[1][0] * C[1] + j[1][1] * C[2];
            S0 = q00 * j[0][0] + q01 * j[0][1] + h2 * h2 * D[2];
            S1 = q00 * j[1][0] + q01 * j[1][1] - h2 * h2 * D[1];
            S2 = q10 * j[1][0] + q11 * j[1][1] + h2 * h2 * D[0];
        }
        if (!(S0 > 0)) return 0;
        l11 = sqrt(S0);
        l21 = S1 / l11;
        l22 = S2 - l21 * l21;
        if (!(l22 > 0)) return 0;
        l22 = sqrt(l22);
        w00 = 1 / l11;
        w10 = -l21 / (l11 * l22);
        w11 = 1 / l22;
        rv[0] = w00 * e1;
        rv[1] = w10 * e1 + w11 * e2;
        if (J) {
            /* de1/dH[2,c] = b1 a_c, de1/dH[1,c] = -a_c; de2/dH[0,c] = a_c, de2/dH[2,c] = -b0 a_c */
            double av[3];
            av[0] = a0;
            av[1] = a1;
            av[2] = 1;
            memset(J, 0, sizeof(double) * 2 * 9);
            for (c = 0; c < 3; c++) {
                double d1_1 = -av[c], d1_2 = b1 * av[c], d2_0 = av[c], d2_2 = -b0 * av[c];
                J[0 * 9 + 3 + c] = w00 * d1_1;
                J[0 * 9 + 6 + c] = w00 * d1_2;
                J[1 * 9 + 0 + c] = w11 * d2_0;
                J[1 * 9 + 3 + c] = w10 * d1_1;
                J[1 * 9 + 6 + c] = w10 * d1_2 + w11 * d2_2;
            }
        }
        return 1;
    } else {
        double hh = 0, cu = 0, u[NMAX], nh, P[NMAX * NMAX];
        for (r = 0; r < n; r++) hh += h[r] * h[r];
        if (!(hh > 0)) return 0;
        nh = sqrt(hh);
        for (r = 0; r < n; r++) {
            u[r] = h[r] / nh;
            cu += u[r] * yi[r];
        }
        if (!(cu > 0)) return 0;
        for (r = 0; r < n; r++) rv[r] = u[r] - cu * yi[r];
        if (J) {
            /* r = (I - y y^T) u, u = h / |h|: dr/dh = (I - y y^T)(I - u u^T) / |h| = P; dh/dH[q,c] = e_q x_c */
            for (r = 0; r < n; r++)
                for (q = 0; q < n; q++) {
                    double s = 0;
                    int k;
                    for (k = 0; k < n; k++) {
                        double m1 = (r == k) - yi[r] * yi[k], m2 = (k == q) - u[k] * u[q];
                        s += m1 * m2;
                    }
                    P[r * n + q] = s / nh;
                }
            for (r = 0; r < n; r++)
                for (q = 0; q < n; q++)
                    for (c = 0; c < n; c++) J[r * n * n + q * n + c] = P[r * n + q] * xi[c];
        }
        return 1;
    }
}

static double cost_of(const data_t *d, const double *H, const double *w)
{
    int i, r, rd = d->pixel ? 2 : d->n;
    double s = 0, rv[NMAX];
    for (i = 0; i < d->N; i++) {
        if (!(w[i] > 0)) continue;
        if (!resid_jac(d, H, i, rv, NULL)) return INFINITY;
        for (r = 0; r < rd; r++) s += w[i] * rv[r] * rv[r];
    }
    return s;
}

static void normalise(double *H, int m)
{
    double s = 0;
    int k;
    for (k = 0; k < m; k++) s += H[k] * H[k];
    s = 1.0 / sqrt(s);
    for (k = 0; k < m; k++) H[k] *= s;
}

/* solve the SPD system A z = g (m x m) by Cholesky; 0 if not positive definite */
static int cholesky_solve(double *A, double *g, int m)
{
    int i, j, k;
    for (j = 0; j < m; j++) {
        double s = A[j * m + j];
        for (k = 0; k < j; k++) s -= A[j * m + k] * A[j * m + k];
        if (!(s > 0)) return 0;
        A[j * m + j] = sqrt(s);
        for (i = j + 1; i < m; i++) {
            double t = A[i * m + j];
            for (k = 0; k < j; k++) t -= A[i * m + k] * A[j * m + k];
            A[i * m + j] = t / A[j * m + j];
        }
    }
    for (i = 0; i < m; i++) {
        double s = g[i];
        for (k = 0; k < i; k++) s -= A[i * m + k] * g[k];
        g[i] = s / A[i * m + i];
    }
    for (i = m - 1; i >= 0; i--) {
        double s = g[i];
        for (k = i + 1; k < m; k++) s -= A[k * m + i] * g[k];
        g[i] = s / A[i * m + i];
    }
    return 1;
}

/* the normal equations of the weighted errors at H: A = J^T W J (m x m, symmetric) and g = J^T W r; returns
 * the cost sum w_i |r_i|^2, the value cost_of gives (INFINITY when a weighted match is behind) */
static double normal_equations(const data_t *d, const double *H, const double *w, double *A, double *g)
{
    int n = d->n, m = n * n, rd = d->pixel ? 2 : n, i, a, b, r, behind = 0;
    double J[NMAX * 36], rv[NMAX], s = 0;
    memset(A, 0, sizeof(double) * m * m);
    memset(g, 0, sizeof(double) * m);
    for (i = 0; i < d->N; i++) {
        if (!(w[i] > 0)) continue;
        if (!resid_jac(d, H, i, rv, J)) {
            behind = 1;
            continue;
        }
        for (r = 0; r < rd; r++) s += w[i] * rv[r] * rv[r];
        for (r = 0; r < rd; r++) {
            const double *Jr = J + r * m;
            for (a = 0; a < m; a++) {
                double wa = w[i] * Jr[a];
                if (wa == 0) continue;
                g[a] += wa * rv[r];
                for (b = a; b < m; b++) A[a * m + b] += wa * Jr[b];
            }
        }
    }
    for (a = 0; a < m; a++)
        for (b = 0; b < a; b++) A[a * m + b] = A[b * m + a];
    return behind ? INFINITY : s;
}

static int run_refine(const data_t *d, const double *w, double *H, int max_iter, double *cost_out)
{
    int n = d->n, m = n * n, it, a;
    double Abuf[2][36 * 36], gbuf[2][36], *A = Abuf[0], *g = gbuf[0], *An = Abuf[1], *gn = gbuf[1];
    double Ad[36 * 36], z[36], Hn[36], lam = 1e-3, cost;
    normalise(H, m);
    cost = normal_equations(d, H, w, A, g);
    for (it = 0; it < max_iter && cost > 0 && isfinite(cost); it++) {
        int improved = 0, tries, ready = 0;
        for (tries = 0; tries < 10; tries++) {
            double c2, dmax = 0;
            memcpy(Ad, A, sizeof(double) * m * m);
            for (a = 0; a < m; a++) dmax = A[a * m + a] > dmax ? A[a * m + a] : dmax;
            for (a = 0; a < m; a++) {
                Ad[a * m + a] += lam * (A[a * m + a] + 1e-12 * dmax) + 1e-300;
                z[a] = -g[a];
            }
            if (!cholesky_solve(Ad, z, m)) {
                lam *= 10;
                continue;
            }
            for (a = 0; a < m; a++) Hn[a] = H[a] + z[a];
            normalise(Hn, m);
            /* the first try, usually taken: its cost with the next iteration's normal equations in one pass */
            c2 = tries == 0 ? normal_equations(d, Hn, w, An, gn) : cost_of(d, Hn, w);
            if (c2 < cost) {
                double step = 0;
                for (a = 0; a < m; a++) step += (Hn[a] - H[a]) * (Hn[a] - H[a]);
                memcpy(H, Hn, sizeof(double) * m);
                improved = (cost - c2) > 1e-10 * cost && step > 1e-30;   /* stop below a relative gain of 1e-10 */
                cost = c2;
                lam = lam / 10 > 1e-12 ? lam / 10 : 1e-12;
                if (tries == 0) {
                    double *t = A;
                    A = An;
                    An = t;
                    t = g;
                    g = gn;
                    gn = t;
                    ready = 1;
                }
                break;
            }
            /* a step that changes the cost by less than the gain that counts (either way) is the minimum to that
             * precision: the more damped steps that would follow cannot gain what counts (the Jacobian holds W
             * fixed, so near the minimum its steps tend to fail by rounding-level amounts) */
            if (c2 - cost <= 1e-10 * cost) break;
            lam *= 10;
        }
        if (!improved) {
            it++;
            break;
        }
        if (!ready) normal_equations(d, H, w, A, g);
    }
    *cost_out = cost;
    return it;
}

/* ------------------------------------------------------------------ after the loop */

#define REFINE_ROUNDS 4
#define LM_ITERATIONS 20
#define ALPHA 0.01              /* the level of the chance test */
#define CHANCE_PAIRS 300        /* the least number of shifted pairs that measure the chance rate, where N allows */
#define CHANCE_SHIFTS 3         /* at most this many cyclic shifts */
#define CHANCE_TERMS 64         /* the smallest errors of the extra inliers that the test looks at */

/* a[0] + ... + a[n-1] in numpy's pairwise order (what np.sum gives for a float64 array) */
static double pairwise_sum(const double *a, long n)
{
    long i;
    if (n < 8) {
        double s = -0.0;
        for (i = 0; i < n; i++) s += a[i];
        return s;
    }
    if (n <= 128) {
        double r[8], s;
        int j;
        for (j = 0; j < 8; j++) r[j] = a[j];
        for (i = 8; i < n - n % 8; i += 8)
            for (j = 0; j < 8; j++) r[j] += a[i + j];
        s = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; i++) s += a[i];
        return s;
    } else {
        long n2 = n / 2;
        n2 -= n2 % 8;
        return pairwise_sum(a, n2) + pairwise_sum(a + n2, n - n2);
    }
}

/* P(Poisson(lam) >= c) */
static double poisson_tail(double lam, int c)
{
    double term, cdf = 0, s, t;
    long k;
    if (c <= 0) return 1.0;
    if (lam <= 0) return 0.0;
    term = exp(-lam);
    for (k = 0; k < c; k++) {
        cdf += term;
        term *= lam / (double)(k + 1);
    }
    if (cdf < 0.5) return 1.0 - cdf > 0 ? 1.0 - cdf : 0.0;
    /* P(X >= c) = P(X = c) (1 + lam/(c+1) + lam^2/((c+1)(c+2)) + ...), accurate where 1 - cdf cancels */
    s = 1.0;
    t = 1.0;
    k = c;
    while (t > 1e-17 * s && k < (long)c + 10000) {
        k++;
        t *= lam / (double)k;
        s += t;
    }
    return term * s;
}

static int cmp_double(const void *a, const void *b)
{
    double u = *(const double *)a, v = *(const double *)b;
    return (u > v) - (u < v);
}

static double dot_col(const double *p, const double *x, int n, int N, int i)
{
    double s = 0;
    int r;
    for (r = 0; r < n; r++) s += p[r] * x[(size_t)r * N + i];
    return s;
}

/* The chance test of the loop's model H with inliers inl (caller order) and sample: the probability that
 * chance gives some model of the run (scored models) the support this one has beyond its sample; *lam_out the
 * expected number of chance inliers among the other matches.  Under chance a match other than the sample's
 * falls within a squared error e of the model's prediction with probability about q e / thr^2 (q: the chance
 * rate within the threshold, measured on the model with each match paired with another match's second point
 * (i with i + s, up to CHANCE_SHIFTS cyclic shifts s, at least CHANCE_PAIRS pairs where N allows); for pixels
 * at least twice the share of image 2's bounding box that a disc of the threshold covers), so j of them within
 * e_(j) (the j-th smallest error of the extra inliers) has probability PoissonTail(lam e_(j) / thr^2, j); the
 * least of these over j, times the number of models scored (a union bound over the run).  e, es: N doubles of
 * scratch. */
static double chance(const data_t *du, const double *H, double thr2, const unsigned char *inl, const int *sample,
                     long scored, double *e, double *es, double *lam_out)
{
    int n = du->n, N = du->N, k, j, i, r, cnt = 0, step;
    long hits = 0, pairs = 0;
    double q, lam, S, p = 1.0;
    k = (CHANCE_PAIRS + N - 1) / N;
    k = k < CHANCE_SHIFTS ? k : CHANCE_SHIFTS;
    k = k < N - 1 ? k : N - 1;
    step = (N - 1) / k;
    for (j = 0; j < k; j++) {
        int s = 1 + j * step;
        for (i = 0; i < N; i++) {
            double v = err2_of(du, H, du->xp + (size_t)i * n, du->yp + (size_t)((i + s) % N) * n);
            hits += v >= 0 && v < thr2;
        }
        pairs += N;
    }
    q = (double)hits / (double)(pairs > 1 ? pairs : 1);
    if (du->pixel) {
        double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY, area;
        for (i = 0; i < N; i++) {
            double u = du->yp[(size_t)i * n], v = du->yp[(size_t)i * n + 1];
            u0 = u < u0 ? u : u0;
            u1 = u > u1 ? u : u1;
            v0 = v < v0 ? v : v0;
            v1 = v > v1 ? v : v1;
        }
        area = ((u1 - u0) * (v1 - v0)) * fabs(du->A[3] * du->A[5]);
        if (area > 0) {
            double f = 2 * M_PI * thr2 / area;
            f = f < 1.0 ? f : 1.0;
            q = f > q ? f : q;
        }
    }
    lam = (double)(N - n - 1) * q;
    *lam_out = lam;
    for (i = 0; i < N; i++) e[i] = err2(du, H, i);
    for (i = 0; i < N; i++) {
        int copy = 0;
        if (!inl[i]) continue;
        for (j = 0; j <= n && !copy; j++) {     /* the sample's points, and exact copies of them, are no evidence */
            int same = 1;
            for (r = 0; r < n && same; r++)
                same = du->x[(size_t)r * N + i] == du->x[(size_t)r * N + sample[j]] &&
                       du->y[(size_t)r * N + i] == du->y[(size_t)r * N + sample[j]];
            copy = same;
        }
        if (!copy) es[cnt++] = e[i];
    }
    if (!cnt) return 1.0;
    qsort(es, (size_t)cnt, sizeof(double), cmp_double);
    cnt = cnt < CHANCE_TERMS ? cnt : CHANCE_TERMS;
    S = (double)(scored > 1 ? scored : 1);
    for (j = 0; j < cnt; j++) {
        double v = es[j] / thr2, t = poisson_tail(lam * (v > 0 ? v : 0.0), j + 1);
        p = t < p ? t : p;
        if (S * p < 1e-3 * ALPHA) break;      /* decided: the least over the rest cannot matter */
    }
    return S * p < 1.0 ? S * p : 1.0;
}

/* MSAC score of the squared errors e (min(e_i, thr^2); a match that fails front, where given, counts thr^2);
 * *count the number of inliers; tmp: N doubles */
static double msac(const double *e, int N, double thr2, const unsigned char *front, double *tmp, int *count)
{
    int i, c = 0;
    for (i = 0; i < N; i++) {
        int ok = e[i] >= 0 && e[i] < thr2 && (!front || front[i]);
        tmp[i] = ok ? e[i] : thr2;
        c += ok;
    }
    *count = c;
    return pairwise_sum(tmp, N);
}

/* local optimisation of the map L (n x n) on the unshuffled data du: Levenberg-Marquardt with robust weights (1
 * within the threshold, Huber's thr / err up to twice it, 0 beyond or behind), the inliers recomputed, repeated
 * while the MSAC score improves (at most REFINE_ROUNDS; stops once a round gains less than 1e-4).  e: N doubles,
 * the errors under the final L on return; work: 3 N doubles.  Returns the rounds accepted. */
static int local_optimisation(const data_t *du, double *L, double thr2, double *e, double *work)
{
    int n = du->n, N = du->N, m = n * n, rounds = 0, it, i, count;
    double *w = work, *e2 = work + N, *tmp = work + 2 * N, best, Lr[NMAX * NMAX], cost;
    for (i = 0; i < N; i++) e[i] = err2(du, L, i);
    best = msac(e, N, thr2, NULL, tmp, &count);
    for (it = 0; it < REFINE_ROUNDS; it++) {
        double s;
        int finite = 1, converged, k;
        for (i = 0; i < N; i++) {
            double v = e[i];
            w[i] = v >= 0 && v < 4 * thr2 ? sqrt(thr2 / (v > 1e-300 ? v : 1e-300)) : 0.0;
            w[i] = w[i] < 1.0 ? w[i] : 1.0;
        }
        if (pairwise_sum(w, N) < n + 1) break;
        memcpy(Lr, L, sizeof(double) * m);
        run_refine(du, w, Lr, LM_ITERATIONS, &cost);
        for (k = 0; k < m; k++) finite &= isfinite(Lr[k]) != 0;
        if (!finite) break;
        for (i = 0; i < N; i++) e2[i] = err2(du, Lr, i);
        s = msac(e2, N, thr2, NULL, tmp, &count);
        if (!(s < best) || count < n + 1) break;
        converged = s > best * (1 - 1e-4);         /* another round would change little */
        memcpy(L, Lr, sizeof(double) * m);
        memcpy(e, e2, sizeof(double) * N);
        best = s;
        rounds++;
        if (converged) break;
    }
    return rounds;
}

/* snm_decompose_n3 of L with the matches in mask (caller order) in the depth checks; gx, gy: 3 N doubles of
 * scratch; returns the number of solutions in *res (0: none) */
static int decompose_masked(const data_t *du, const double *L, const unsigned char *mask, double *gx, double *gy,
                            snm_result_n3 *res)
{
    int N = du->N, m = 0, i, r, rv;
    for (i = 0; i < N; i++) m += mask[i] != 0;
    if (m < 1) return 0;
    for (i = 0, m = 0; i < N; i++) {
        if (!mask[i]) continue;
        for (r = 0; r < 3; r++) {
            gx[(size_t)r * N + m] = du->x[(size_t)r * N + i];
            gy[(size_t)r * N + m] = du->y[(size_t)r * N + i];
        }
        m++;
    }
    /* compact the rows to the 3 x m layout */
    for (r = 1; r < 3; r++) {
        memmove(gx + (size_t)r * m, gx + (size_t)r * N, sizeof(double) * m);
        memmove(gy + (size_t)r * m, gy + (size_t)r * N, sizeof(double) * m);
    }
    rv = snm_decompose_n3(L, gx, gy, m, res);
    return rv > 0 ? res->nsol : 0;
}

static int nonzero(const double *v, int n)
{
    int r;
    for (r = 0; r < n; r++)
        if (v[r] != 0) return 1;
    return 0;
}

/* the doubles of one pose in the output of estimate: U (n x n), t, p, residual; n = 3 also 1 where t != 0 (else
 * 0), the unit normal and t / d (so n * n + 4 n + 2 for n = 3, the size for every n) */
#define POSE_SIZE(n) ((n) * (n) + 4 * (n) + 2)
#define OUT_POSES (NMAX * NMAX)
#define OUT_DEPTHS(n) (OUT_POSES + 2 * POSE_SIZE(n))

enum { EST_MODEL = 0, EST_MAP = 1, EST_NOT_FOUND = -1, EST_CHANCE = -2, EST_NO_POSE = -3 };

typedef struct {
    ransac_out o;
    long scored;
    double pv, lam, score;
    int rounds, npose, num_inliers;
} estimate_out;

/* n = 3: the map decomposed with every inlier in the depth checks (the pose of the sample's candidates with the
 * most inliers in front where no pose keeps them all), the MSAC score of the first pose and the inliers' depths
 * of every pose: EST_MODEL or EST_NO_POSE.  mask: the inliers (caller order), reduced where a pose drops some;
 * out: see py_estimate. */
static int poses_n3(const data_t *du, const double *L, double thr2, const int *sample, unsigned char *mask,
                    double *out, double *e, double *work, estimate_out *eo)
{
    int N = du->N, n = 3, i, j, r, c, k, nsol, m;
    double *gx = work, *gy = work + 3 * (size_t)N, *tmp = work, H[9], det, scale;
    unsigned char *front = (unsigned char *)(work + 6 * (size_t)N);
    snm_result_n3 res;
    nsol = decompose_masked(du, L, mask, gx, gy, &res);
    if (!nsol) {
        /* an inlier behind every pose's plane: keep the pose of the sample's candidates with the most inliers */
        snm_result_n3 rs;
        int best = -1, best_count = -1, ns;
        for (k = 0; k <= n; k++)
            for (r = 0; r < n; r++) {
                gx[r * (n + 1) + k] = du->x[(size_t)r * N + sample[k]];
                gy[r * (n + 1) + k] = du->y[(size_t)r * N + sample[k]];
            }
        ns = snm_decompose_n3(L, gx, gy, n + 1, &rs) > 0 ? rs.nsol : 0;
        for (j = 0; j < ns; j++) {
            int cnt = 0, tz = nonzero(rs.sol[j].t, n);
            for (i = 0; i < N; i++) cnt += mask[i] && (!tz || dot_col(rs.sol[j].p, du->x, n, N, i) > 0);
            if (best < 0 || cnt > best_count) {
                best = j;
                best_count = cnt;
            }
        }
        if (best < 0) return EST_NO_POSE;
        if (nonzero(rs.sol[best].t, n))
            for (i = 0; i < N; i++) mask[i] = mask[i] && dot_col(rs.sol[best].p, du->x, n, N, i) > 0;
        nsol = decompose_masked(du, L, mask, gx, gy, &res);
        if (!nsol) return EST_NO_POSE;
    }
    eo->npose = nsol;
    for (j = 0; j < nsol; j++) {
        double *P = out + OUT_POSES + j * POSE_SIZE(n);
        memcpy(P, res.sol[j].U, sizeof(double) * 9);
        memcpy(P + 9, res.sol[j].t, sizeof(double) * 3);
        memcpy(P + 12, res.sol[j].p, sizeof(double) * 3);
        P[15] = res.sol[j].residual;
        /* OpenCV's convention (homography.Pose): the unit normal p / |p| and t / d = t |p|; 0 for a pure rotation */
        P[16] = nonzero(res.sol[j].t, n);
        {
            const double *pj = res.sol[j].p, *tj = res.sol[j].t;
            double pn = sqrt(pj[0] * pj[0] + pj[1] * pj[1] + pj[2] * pj[2]);
            for (r = 0; r < 3; r++) {
                P[17 + r] = P[16] != 0 ? pj[r] / pn : 0.0;
                P[20 + r] = P[16] != 0 ? tj[r] * pn : 0.0;
            }
        }
    }
    /* the score of the first pose: its map, its plane's depth check */
    {
        const snm_solution_n3 *s = &res.sol[0];
        int tz = nonzero(s->t, n), cnt;
        for (r = 0; r < 3; r++)
            for (c = 0; c < 3; c++) H[r * 3 + c] = s->U[r * 3 + c] + s->t[r] * s->p[c];
        for (i = 0; i < N; i++) {
            e[i] = err2(du, H, i);
            front[i] = !tz || dot_col(s->p, du->x, n, N, i) > 0;
        }
        eo->score = msac(e, N, thr2, front, tmp, &cnt);
    }
    /* the inliers' depths for every pose: alpha = 1 / p^T x (1 for a pure rotation), beta = y^T (U alpha x + t)
     * / y^T y */
    for (j = 0; j < nsol; j++) {
        const snm_solution_n3 *s = &res.sol[j];
        double *alpha = out + OUT_DEPTHS(n) + (size_t)(2 * j) * N, *beta = alpha + N;
        int tz = nonzero(s->t, n);
        for (i = 0, m = 0; i < N; i++) {
            double a, num = 0, den = 0;
            if (!mask[i]) continue;
            a = tz ? 1.0 / dot_col(s->p, du->x, n, N, i) : 1.0;
            for (r = 0; r < 3; r++) {
                double h = s->t[r], yr = du->y[(size_t)r * N + i];
                for (c = 0; c < 3; c++) h += s->U[r * 3 + c] * (du->x[(size_t)c * N + i] * a);
                num += h * yr;
                den += yr * yr;
            }
            alpha[m] = a;
            beta[m] = num / den;
            m++;
        }
        eo->num_inliers = m;
    }
    /* the map of the first pose with |det| = 1 */
    det = H[0] * (H[4] * H[8] - H[5] * H[7]) - H[1] * (H[3] * H[8] - H[5] * H[6]) + H[2] * (H[3] * H[7] - H[4] * H[6]);
    scale = pow(fabs(det), 1.0 / 3.0);
    for (k = 0; k < 9; k++) out[k] = H[k] / scale;
    return EST_MODEL;
}

/* The whole estimate: the loop, the chance test, the local optimisation and (n = 3) the poses.  x, y: the
 * caller's n x N arrays; mask: N bytes, the inliers on return.  out: for EST_MODEL (n = 3) the map of the first
 * pose (|det| = 1) in out[0..n*n), the npose poses (U, t, p, residual) from out[OUT_POSES], and the inliers'
 * depths alpha, beta of pose j in out[OUT_DEPTHS + 2 j N] and the N after it; for EST_MAP (n >= 4) the refined
 * map in out[0..n*n), for the caller to project and decompose. */
static int run_estimate(int n, int N, const double *x, const double *y, const double *A, double thr2,
                        double confidence, long max_iter, long min_iter, uint64_t seed, int refine,
                        unsigned char *mask, double *out, estimate_out *eo)
{
    data_t d;
    double L[NMAX * NMAX], P[2 * NMAX], *e = NULL, *work = NULL;
    int rc, k;
    memset(eo, 0, sizeof *eo);
    if (data_init(&d, n, N, x, y, A, 1, seed) < 0) return -100;
    rc = run_ransac(n, &d, thr2, confidence, max_iter, min_iter, seed, mask, L, P, &eo->o);
    data_free(&d);
    if (rc < 0) return -100;
    eo->score = eo->o.score;
    eo->num_inliers = eo->o.num_inliers;
    for (k = 0; k < NSTATUS; k++)
        if (k == 0 || k == -SNM_MULTIPLICITY_FAILS || k == -SNM_NO_REAL_INTERSECTION) eo->scored += eo->o.rejected[k];
    if (!eo->o.found) return EST_NOT_FOUND;
    if (data_init(&d, n, N, x, y, A, 0, 0) < 0) return -100;
    e = PyMem_RawMalloc(sizeof(double) * (size_t)N);
    work = PyMem_RawMalloc(sizeof(double) * (size_t)N * 7);
    if (!e || !work) {
        rc = -100;
        goto done;
    }
    eo->pv = 1.0;
    if (N > n + 1) {
        eo->pv = chance(&d, L, thr2, mask, eo->o.sample, eo->scored, e, work, &eo->lam);
        if (eo->pv > ALPHA) {
            rc = EST_CHANCE;
            goto done;
        }
    }
    if (refine) {
        eo->rounds = local_optimisation(&d, L, thr2, e, work);
        if (eo->rounds)
            for (k = 0; k < N; k++) mask[k] = e[k] >= 0 && e[k] < thr2;
    }
    if (n == 3) {
        rc = poses_n3(&d, L, thr2, eo->o.sample, mask, out, e, work, eo);
    } else {
        memcpy(out, L, sizeof(double) * n * n);
        rc = EST_MAP;
    }
done:
    PyMem_RawFree(e);
    PyMem_RawFree(work);
    data_free(&d);
    return rc;
}

/* ------------------------------------------------------------------ Python glue */

static int get_n(PyObject *o, int *n)
{
    long v = PyLong_AsLong(o);
    if (v == -1 && PyErr_Occurred()) return -1;
    if (v < 3 || v > 6) {
        PyErr_Format(PyExc_ValueError, "n must be 3, 4, 5 or 6, got %ld", v);
        return -1;
    }
    *n = (int)v;
    return 0;
}

static int get_doubles(PyObject *o, Py_buffer *b, const char *name, int writable)
{
    if (PyObject_GetBuffer(o, b, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    if (b->itemsize != 8 || !b->format || strcmp(b->format, "d") != 0) {
        PyErr_Format(PyExc_ValueError, "%s must be a C-contiguous float64 buffer", name);
        PyBuffer_Release(b);
        return -1;
    }
    return 0;
}

/* x, y (n x N), optional A (6 values, copied to A; *have_A 0 for None): the buffers of x and y, held on success;
 * N from the length of x */
static int get_arrays(int n, PyObject *ox, PyObject *oy, PyObject *oA, Py_buffer *bx, Py_buffer *by, double *A,
                      int *have_A, int *N_out)
{
    Py_buffer bA;
    Py_ssize_t N;
    *have_A = oA != Py_None;
    if (get_doubles(ox, bx, "x", 0) < 0) return -1;
    if (get_doubles(oy, by, "y", 0) < 0) goto fail_x;
    N = bx->len / 8 / n;
    if (bx->len != (Py_ssize_t)8 * n * N || by->len != bx->len || N < n + 1 || N > INT32_MAX / 8) {
        PyErr_Format(PyExc_ValueError, "x and y must both hold n x N values with n+1 <= N < 2**28");
        goto fail_y;
    }
    if (*have_A) {
        if (n != 3) {
            PyErr_SetString(PyExc_ValueError, "the pixel error is for n = 3");
            goto fail_y;
        }
        if (get_doubles(oA, &bA, "A", 0) < 0) goto fail_y;
        if (bA.len != 48) {
            PyErr_SetString(PyExc_ValueError, "A must hold 6 values (K1's and K2's f, s, g)");
            PyBuffer_Release(&bA);
            goto fail_y;
        }
        memcpy(A, bA.buf, sizeof(double) * 6);
        PyBuffer_Release(&bA);
    }
    *N_out = (int)N;
    return 0;
fail_y:
    PyBuffer_Release(by);
fail_x:
    PyBuffer_Release(bx);
    return -1;
}

/* x, y (n x N), optional A (6 values): fills d; N from the length of x */
static int get_data(int n, PyObject *ox, PyObject *oy, PyObject *oA, Py_buffer *bx, Py_buffer *by, data_t *d,
                    int shuffle, uint64_t seed)
{
    double A[6];
    int have_A, N;
    if (get_arrays(n, ox, oy, oA, bx, by, A, &have_A, &N) < 0) return -1;
    if (data_init(d, n, N, bx->buf, by->buf, have_A ? A : NULL, shuffle, seed) < 0) {
        PyErr_NoMemory();
        PyBuffer_Release(by);
        PyBuffer_Release(bx);
        return -1;
    }
    return 0;
}

static PyObject *py_ransac(PyObject *self, PyObject *args)
{
    PyObject *on, *ox, *oy, *oA, *omask, *oH, *oP, *rej, *smp;
    double thr2, conf;
    long max_iter, min_iter;
    unsigned long long seed;
    Py_buffer bx, by, bm, bH, bP;
    data_t d;
    ransac_out o;
    int n, rc, k;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOddllKOOO", &on, &ox, &oy, &oA, &thr2, &conf, &max_iter, &min_iter, &seed,
                          &omask, &oH, &oP))
        return NULL;
    if (get_n(on, &n) < 0) return NULL;
    if (!(thr2 > 0) || !(conf > 0 && conf < 1) || max_iter < 1 || min_iter < 0) {
        PyErr_SetString(PyExc_ValueError, "need thr2 > 0, 0 < confidence < 1, max_iter >= 1, min_iter >= 0");
        return NULL;
    }
    if (get_data(n, ox, oy, oA, &bx, &by, &d, 1, (uint64_t)seed) < 0) return NULL;
    if (PyObject_GetBuffer(omask, &bm, PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) < 0) goto fail;
    if (bm.len != d.N) {
        PyErr_SetString(PyExc_ValueError, "mask must be a writable buffer of N bytes");
        goto fail_m;
    }
    if (get_doubles(oH, &bH, "H", 1) < 0) goto fail_m;
    if (bH.len != 8 * n * n) {
        PyErr_SetString(PyExc_ValueError, "H must hold n * n float64");
        goto fail_H;
    }
    if (get_doubles(oP, &bP, "P", 1) < 0) goto fail_H;
    if (bP.len != 8 * 2 * NMAX) {
        PyErr_SetString(PyExc_ValueError, "P must hold 12 float64");
        goto fail_P;
    }
    Py_BEGIN_ALLOW_THREADS
    rc = run_ransac(n, &d, thr2, conf, max_iter, min_iter, (uint64_t)seed, bm.buf, bH.buf, bP.buf, &o);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&bP);
    PyBuffer_Release(&bH);
    PyBuffer_Release(&bm);
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    data_free(&d);
    if (rc < 0) return PyErr_NoMemory();
    rej = PyTuple_New(NSTATUS);
    smp = PyTuple_New(o.found ? n + 1 : 0);
    if (!rej || !smp) {
        Py_XDECREF(rej);
        Py_XDECREF(smp);
        return NULL;
    }
    for (k = 0; k < NSTATUS; k++) PyTuple_SET_ITEM(rej, k, PyLong_FromLong(o.rejected[k]));
    for (k = 0; o.found && k <= n; k++) PyTuple_SET_ITEM(smp, k, PyLong_FromLong(o.sample[k]));
    return Py_BuildValue("(iiidiiiNN)", o.found, o.iterations, o.num_inliers, o.score, o.pose, o.nsol, o.family,
                         rej, smp);
fail_P:
    PyBuffer_Release(&bP);
fail_H:
    PyBuffer_Release(&bH);
fail_m:
    PyBuffer_Release(&bm);
fail:
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    data_free(&d);
    return NULL;
}

static PyObject *py_refine(PyObject *self, PyObject *args)
{
    PyObject *on, *ox, *oy, *oA, *ow, *oH;
    int n, max_iter, it = 0;
    Py_buffer bx, by, bw, bH;
    data_t d;
    double cost = 0;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOOOi", &on, &ox, &oy, &oA, &ow, &oH, &max_iter)) return NULL;
    if (get_n(on, &n) < 0) return NULL;
    if (get_data(n, ox, oy, oA, &bx, &by, &d, 0, 0) < 0) return NULL;
    if (get_doubles(ow, &bw, "w", 0) < 0) goto fail;
    if (bw.len != 8 * (Py_ssize_t)d.N) {
        PyErr_SetString(PyExc_ValueError, "w must hold N float64 weights");
        PyBuffer_Release(&bw);
        goto fail;
    }
    if (get_doubles(oH, &bH, "H", 1) < 0) {
        PyBuffer_Release(&bw);
        goto fail;
    }
    if (bH.len != 8 * n * n) {
        PyErr_SetString(PyExc_ValueError, "H must hold n * n float64");
        PyBuffer_Release(&bH);
        PyBuffer_Release(&bw);
        goto fail;
    }
    Py_BEGIN_ALLOW_THREADS
    it = run_refine(&d, bw.buf, bH.buf, max_iter, &cost);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&bH);
    PyBuffer_Release(&bw);
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    data_free(&d);
    return Py_BuildValue("(di)", cost, it);
fail:
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    data_free(&d);
    return NULL;
}

static PyObject *py_residuals(PyObject *self, PyObject *args)
{
    PyObject *on, *ox, *oy, *oA, *oH, *oe;
    int n, i;
    Py_buffer bx, by, bH, be;
    data_t d;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOOO", &on, &ox, &oy, &oA, &oH, &oe)) return NULL;
    if (get_n(on, &n) < 0) return NULL;
    if (get_data(n, ox, oy, oA, &bx, &by, &d, 0, 0) < 0) return NULL;
    if (get_doubles(oH, &bH, "H", 0) < 0) goto fail;
    if (get_doubles(oe, &be, "e", 1) < 0) {
        PyBuffer_Release(&bH);
        goto fail;
    }
    if (bH.len != 8 * n * n || be.len != 8 * (Py_ssize_t)d.N) {
        PyErr_SetString(PyExc_ValueError, "H must hold n * n and e N float64");
        PyBuffer_Release(&be);
        PyBuffer_Release(&bH);
        goto fail;
    }
    for (i = 0; i < d.N; i++) ((double *)be.buf)[i] = err2(&d, bH.buf, i);
    PyBuffer_Release(&be);
    PyBuffer_Release(&bH);
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    data_free(&d);
    Py_RETURN_NONE;
fail:
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    data_free(&d);
    return NULL;
}

/* estimate(n, x, y, A_or_None, thr2, confidence, max_iter, min_iter, seed, refine, mask_out, out)
 *   -> (code, iterations, loop_inliers, rejected, sample, scored, p, lam, rounds, npose, score, num_inliers)
 * code: 0 a model (n = 3: poses and depths in out), 1 the refined map only (n >= 4), -1 no sample gave a pose,
 * -2 the support is what chance gives, -3 no pose keeps the inliers in front (see run_estimate for out, which
 * must hold at least OUT_DEPTHS(n) + 4 N float64). */
static PyObject *py_estimate(PyObject *self, PyObject *args)
{
    PyObject *on, *ox, *oy, *oA, *omask, *oout, *rej, *smp;
    double thr2, conf, A[6];
    long max_iter, min_iter;
    unsigned long long seed;
    int refine, n, N, have_A, rc, k;
    Py_buffer bx, by, bm, bo;
    estimate_out eo;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOddllKpOO", &on, &ox, &oy, &oA, &thr2, &conf, &max_iter, &min_iter, &seed,
                          &refine, &omask, &oout))
        return NULL;
    if (get_n(on, &n) < 0) return NULL;
    if (!(thr2 > 0) || !(conf > 0 && conf < 1) || max_iter < 1 || min_iter < 0) {
        PyErr_SetString(PyExc_ValueError, "need thr2 > 0, 0 < confidence < 1, max_iter >= 1, min_iter >= 0");
        return NULL;
    }
    if (get_arrays(n, ox, oy, oA, &bx, &by, A, &have_A, &N) < 0) return NULL;
    if (PyObject_GetBuffer(omask, &bm, PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) < 0) goto fail;
    if (bm.len != N) {
        PyErr_SetString(PyExc_ValueError, "mask must be a writable buffer of N bytes");
        goto fail_m;
    }
    if (get_doubles(oout, &bo, "out", 1) < 0) goto fail_m;
    if (bo.len < (Py_ssize_t)8 * (OUT_DEPTHS(n) + 4 * (Py_ssize_t)N)) {
        PyErr_SetString(PyExc_ValueError, "out must hold at least 36 + 2 (n^2 + 4 n + 2) + 4 N float64");
        goto fail_o;
    }
    Py_BEGIN_ALLOW_THREADS
    rc = run_estimate(n, N, bx.buf, by.buf, have_A ? A : NULL, thr2, conf, max_iter, min_iter, (uint64_t)seed,
                      refine, bm.buf, bo.buf, &eo);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&bo);
    PyBuffer_Release(&bm);
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    if (rc == -100) return PyErr_NoMemory();
    rej = PyTuple_New(NSTATUS);
    smp = PyTuple_New(eo.o.found ? n + 1 : 0);
    if (!rej || !smp) {
        Py_XDECREF(rej);
        Py_XDECREF(smp);
        return NULL;
    }
    for (k = 0; k < NSTATUS; k++) PyTuple_SET_ITEM(rej, k, PyLong_FromLong(eo.o.rejected[k]));
    for (k = 0; eo.o.found && k <= n; k++) PyTuple_SET_ITEM(smp, k, PyLong_FromLong(eo.o.sample[k]));
    return Py_BuildValue("(iiiNNlddiidi)", rc, eo.o.iterations, eo.o.num_inliers, rej, smp, eo.scored, eo.pv,
                         eo.lam, eo.rounds, eo.npose, eo.score, eo.num_inliers);
fail_o:
    PyBuffer_Release(&bo);
fail_m:
    PyBuffer_Release(&bm);
fail:
    PyBuffer_Release(&by);
    PyBuffer_Release(&bx);
    return NULL;
}

static PyMethodDef methods[] = {
    {"estimate", py_estimate, METH_VARARGS, "The whole robust estimate: loop, chance test, refinement, poses."},
    {"ransac", py_ransac, METH_VARARGS, "RANSAC over the minimal solver (see the module source)."},
    {"refine", py_refine, METH_VARARGS, "Levenberg-Marquardt on the map over the inliers."},
    {"residuals", py_residuals, METH_VARARGS, "Squared image error of every match under a map."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "snmotion._estimate",
                                    "RANSAC over the generated minimal solvers (hand-written C).", -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__estimate(void) { return PyModule_Create(&module); }
