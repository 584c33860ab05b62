/* snmotion._native: the generated C solvers (generated/c/snm_n3.c .. snm_n6.c)
 * called from Python, compiled once when the package is built.
 *
 * Every function takes the problem as C-contiguous float64 buffers (numpy
 * arrays) and writes the solver's result struct into a writable buffer the
 * caller owns (the pattern of numpy's ``out=``); it returns the C return
 * value.  No numpy C API: the buffer protocol only, so the module does not
 * depend on the numpy version it was built against.  Argument errors that
 * the Python layer (snmotion/api.py) already rules out raise ValueError or
 * TypeError here too, so a direct caller cannot corrupt memory.
 *
 *   solve(n, x, y, out) -> rv                  snm_solve_n<n> (x, y of shape (n, n+1) if shaped)
 *   solve_batch(n, count, x, y, out) -> rv     snm_solve_batch_n<n>
 *   decompose(n, L, x, y_or_None, m, out) -> rv
 *   family_member(n, res, x, y, param, sol) -> rv
 *   map_family_member(n, res, x, y_or_None, m, param, sol) -> rv
 *   homography(H, K1, K2, points1, points2, count, out, poses) -> rv
 *       snmotion.homography.decompose's fast path (see py_homography)
 *   lanes([width]) -> the vector width of the batches (2, 4 or 8); with
 *       an argument, that width is used from then on (ValueError if this
 *       build or CPU lacks it).  At import the widest the CPU has is chosen:
 *       8 (AVX-512F) or 4 (AVX2) from _lanes8_n<N>.c / _lanes4_n<N>.c, else
 *       the portable 2 of snm_solve_batch_n<N>; every width writes bitwise
 *       the same results (tests/test_api.py).
 *   layout(n) -> (result size, solution size, result fields, solution fields)
 *       each field (name, offset in bytes, 'i', 'd' or 's', count): the
 *       struct layout as this compiler laid it out, which snmotion/native.py
 *       requires to be the layout of snmotion/spec.py (whose
 *       c_declarations(n) is the header's structs and codes, byte for byte).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "snm_n3.h"
#include "snm_n4.h"
#include "snm_n5.h"
#include "snm_n6.h"

typedef int (*solve_fn)(const double *, const double *, void *);
typedef int (*batch_fn)(int, const double *, const double *, void *);
typedef int (*decompose_fn)(const double *, const double *, const double *, int, void *);
typedef int (*member_fn)(const void *, const double *, const double *, const double *, void *);
typedef int (*map_member_fn)(const void *, const double *, const double *, int, const double *, void *);

typedef struct {
    solve_fn solve;
    batch_fn batch;
    decompose_fn decompose;
    member_fn member;
    map_member_fn map_member;
    Py_ssize_t res_size, sol_size;
} solver;

#define SOLVER(N)                                                                       \
    {(solve_fn)snm_solve_n##N, (batch_fn)snm_solve_batch_n##N,                          \
     (decompose_fn)snm_decompose_n##N, (member_fn)snm_family_member_n##N,               \
     (map_member_fn)snm_map_family_member_n##N, sizeof(snm_result_n##N), sizeof(snm_solution_n##N)}

static solver SOLVERS[4] = {SOLVER(3), SOLVER(4), SOLVER(5), SOLVER(6)};

/* the batches at each width this build has (_lanes4_n<N>.c, _lanes8_n<N>.c: GCC on x86-64) */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(SNM_NO_WIDE_LANES)
#define SNM_WIDE_LANES 1
#define WIDE(W, N) int snm_l##W##_solve_batch_n##N(int count, const double *x, const double *y, snm_result_n##N *out);
WIDE(4, 3) WIDE(4, 4) WIDE(4, 5) WIDE(4, 6) WIDE(8, 3) WIDE(8, 4) WIDE(8, 5) WIDE(8, 6)
#undef WIDE
static const batch_fn WIDE4[4] = {(batch_fn)snm_l4_solve_batch_n3, (batch_fn)snm_l4_solve_batch_n4,
                                  (batch_fn)snm_l4_solve_batch_n5, (batch_fn)snm_l4_solve_batch_n6};
static const batch_fn WIDE8[4] = {(batch_fn)snm_l8_solve_batch_n3, (batch_fn)snm_l8_solve_batch_n4,
                                  (batch_fn)snm_l8_solve_batch_n5, (batch_fn)snm_l8_solve_batch_n6};
#endif
static const batch_fn WIDE2[4] = {(batch_fn)snm_solve_batch_n3, (batch_fn)snm_solve_batch_n4,
                                  (batch_fn)snm_solve_batch_n5, (batch_fn)snm_solve_batch_n6};

static int lanes_now = 2;

/* 1 if the batches can run on `width` lanes here (and then they do) */
static int set_lanes(int width)
{
    const batch_fn *f = NULL;
    int k;
    if (width == 2) f = WIDE2;
#ifdef SNM_WIDE_LANES
    __builtin_cpu_init();
    if (width == 4 && __builtin_cpu_supports("avx2")) f = WIDE4;
    if (width == 8 && __builtin_cpu_supports("avx512f")) f = WIDE8;
#endif
    if (!f) return 0;
    for (k = 0; k < 4; ++k) SOLVERS[k].batch = f[k];
    lanes_now = width;
    return 1;
}

static const solver *get_solver(PyObject *o, int *n)
{
    long v = PyLong_AsLong(o);
    if (v == -1 && PyErr_Occurred()) return NULL;
    if (v < 3 || v > 6) {
        PyErr_Format(PyExc_ValueError, "n must be 3, 4, 5 or 6, got %ld", v);
        return NULL;
    }
    *n = (int)v;
    return &SOLVERS[v - 3];
}

/* The buffers one call holds: each getter below adds its buffer on success,
 * release() gives them all back (on success and on every error path). */
typedef struct {
    Py_buffer b[8];
    int k;
} held;

static void release(held *h)
{
    while (h->k > 0) PyBuffer_Release(&h->b[--h->k]);
}

/* A C-contiguous buffer of exactly `doubles` float64 values; with a shape
 * given (rows >= 0), exactly (rows, cols) if the buffer has a shape. */
static const double *get_in(held *h, PyObject *o, Py_ssize_t doubles, int rows, int cols, const char *name)
{
    Py_buffer *b = &h->b[h->k];
    if (PyObject_GetBuffer(o, b, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return NULL;
    if (b->itemsize != 8 || !b->format || strcmp(b->format, "d") != 0 || b->len != doubles * 8) {
        PyErr_Format(PyExc_ValueError, "%s must be a C-contiguous float64 buffer of %zd values", name, doubles);
        PyBuffer_Release(b);
        return NULL;
    }
    if (rows >= 0 && b->shape && (b->ndim != 2 || b->shape[0] != rows || b->shape[1] != cols)) {
        PyErr_Format(PyExc_ValueError, "%s must have shape (%d, %d)", name, rows, cols);
        PyBuffer_Release(b);
        return NULL;
    }
    h->k++;
    return (const double *)b->buf;
}

/* A C-contiguous buffer of at least `bytes` bytes, writable or not. */
static void *get_bytes(held *h, PyObject *o, Py_ssize_t bytes, int writable, const char *name)
{
    Py_buffer *b = &h->b[h->k];
    if (PyObject_GetBuffer(o, b, (writable ? PyBUF_WRITABLE : 0) | PyBUF_C_CONTIGUOUS) < 0) return NULL;
    if (b->len < bytes) {
        PyErr_Format(PyExc_ValueError, "%s must be a%s buffer of at least %zd bytes", name,
                     writable ? " writable" : "", bytes);
        PyBuffer_Release(b);
        return NULL;
    }
    h->k++;
    return b->buf;
}

static int get_int(PyObject *o, long lo, long hi, const char *name, int *out)
{
    long v = PyLong_AsLong(o);
    if (v == -1 && PyErr_Occurred()) return -1;
    if (v < lo || v > hi) {
        PyErr_Format(PyExc_ValueError, "%s must be in [%ld, %ld], got %ld", name, lo, hi, v);
        return -1;
    }
    *out = (int)v;
    return 0;
}

static int check_nargs(Py_ssize_t nargs, Py_ssize_t want, const char *sig)
{
    if (nargs == want) return 0;
    PyErr_Format(PyExc_TypeError, "%s takes exactly %zd arguments (%zd given)", sig, want, nargs);
    return -1;
}

static PyObject *py_solve(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    held h = {.k = 0};
    const solver *s;
    const double *x, *y;
    void *out;
    int n, rv;
    (void)self;
    if (check_nargs(nargs, 4, "solve(n, x, y, out)") < 0 || !(s = get_solver(args[0], &n))) return NULL;
    if (!(x = get_in(&h, args[1], n * (n + 1), n, n + 1, "x")) || !(y = get_in(&h, args[2], n * (n + 1), n, n + 1, "y"))
        || !(out = get_bytes(&h, args[3], s->res_size, 1, "out"))) {
        release(&h);
        return NULL;
    }
    rv = s->solve(x, y, out);
    release(&h);
    return PyLong_FromLong(rv);
}

static PyObject *py_solve_batch(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    held h = {.k = 0};
    const solver *s;
    const double *x, *y;
    void *out;
    int n, count, rv;
    (void)self;
    if (check_nargs(nargs, 5, "solve_batch(n, count, x, y, out)") < 0 || !(s = get_solver(args[0], &n)))
        return NULL;
    if (get_int(args[1], 0, 0x7fffffffL, "count", &count) < 0) return NULL;
    if (!(x = get_in(&h, args[2], (Py_ssize_t)count * n * (n + 1), -1, 0, "x"))
        || !(y = get_in(&h, args[3], (Py_ssize_t)count * n * (n + 1), -1, 0, "y"))
        || !(out = get_bytes(&h, args[4], (Py_ssize_t)count * s->res_size, 1, "out"))) {
        release(&h);
        return NULL;
    }
    {
        const batch_fn f = s->batch;   /* read with the GIL held: lanes() may change it */
        Py_BEGIN_ALLOW_THREADS
        rv = f(count, x, y, out);
        Py_END_ALLOW_THREADS
    }
    release(&h);
    return PyLong_FromLong(rv);
}

static PyObject *py_decompose(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    held h = {.k = 0};
    const solver *s;
    const double *L, *x, *y = NULL;
    void *out;
    int n, m, rv;
    (void)self;
    if (check_nargs(nargs, 6, "decompose(n, L, x, y, m, out)") < 0 || !(s = get_solver(args[0], &n)))
        return NULL;
    if (get_int(args[4], 0, 0x7fffffffL / 6, "m", &m) < 0) return NULL;   /* m = 0: SNM_BAD_COUNT */
    if (!(L = get_in(&h, args[1], n * n, -1, 0, "L")) || !(x = get_in(&h, args[2], (Py_ssize_t)n * m, -1, 0, "x"))
        || (args[3] != Py_None && !(y = get_in(&h, args[3], (Py_ssize_t)n * m, -1, 0, "y")))
        || !(out = get_bytes(&h, args[5], s->res_size, 1, "out"))) {
        release(&h);
        return NULL;
    }
    rv = s->decompose(L, x, y, m, out);
    release(&h);
    return PyLong_FromLong(rv);
}

/* homography(H, K1, K2_or_None, points1_or_None, points2_or_None, count, out, poses) -> rv
 * snmotion.homography.decompose's arithmetic for C-contiguous float64 input
 * (H, K 3 x 3 row-major; points count x 2 pixels): K normalised to K[2][2] = 1
 * and inverted, the rays K^-1 (u, v, 1), points2 as H's images of points1
 * where not given (points1 absent: the principal point of view 1, count 1),
 * snm_decompose_n3 of K2^-1 H K1 on them into out, and per solution j the
 * plane in OpenCV's terms into poses[7 j ..]: t |p|, p / |p|, and 1 if t != 0
 * (0 for a pure rotation, which has no plane).
 * HOMOGRAPHY_ASK: what the Python layer must look at itself (a K not upper
 * triangular or singular, a value not finite, a point sent to infinity);
 * it then names the problem or solves the case as it always does. */
#define HOMOGRAPHY_ASK (-1000)

/* K (row-major) normalised to K[2][2] = 1 into Kn, its inverse into Ki; 0 if
 * K is not upper triangular or is singular (the formulas of homography._intrinsics) */
static int intrinsics(const double *K, double Kn[9], double Ki[9])
{
    const double k22 = K[8];
    double fx, sk, cx, fy, cy;
    if (K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || k22 == 0.0 || !(fabs(K[0] * K[4]) > 0.0)) return 0;
    fx = K[0] / k22; sk = K[1] / k22; cx = K[2] / k22; fy = K[4] / k22; cy = K[5] / k22;
    Kn[0] = fx; Kn[1] = sk; Kn[2] = cx; Kn[3] = 0.0; Kn[4] = fy; Kn[5] = cy; Kn[6] = 0.0; Kn[7] = 0.0; Kn[8] = 1.0;
    Ki[0] = 1 / fx; Ki[1] = -sk / (fx * fy); Ki[2] = (sk * cy - cx * fy) / (fx * fy);
    Ki[3] = 0.0; Ki[4] = 1 / fy; Ki[5] = -cy / fy; Ki[6] = 0.0; Ki[7] = 0.0; Ki[8] = 1.0;
    return isfinite(Ki[0]) && isfinite(Ki[1]) && isfinite(Ki[2]) && isfinite(Ki[4]) && isfinite(Ki[5]);
}

static void mul3(const double *A, const double *B, double *C)
{
    int r, c;
    for (r = 0; r < 3; ++r)
        for (c = 0; c < 3; ++c) C[r * 3 + c] = A[r * 3] * B[c] + A[r * 3 + 1] * B[3 + c] + A[r * 3 + 2] * B[6 + c];
}

static PyObject *py_homography(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    held h = {.k = 0};
    const double *H, *K1, *K2 = NULL, *p1 = NULL, *p2 = NULL;
    double K1n[9], K1i[9], K2n[9], K2i[9], T[9], L[9], fin = 0.0, pp[2], *xy = NULL;
    snm_result_n3 *out;
    double *poses;
    int count, i, j, rv;
    (void)self;
    if (check_nargs(nargs, 8, "homography(H, K1, K2, points1, points2, count, out, poses)") < 0) return NULL;
    if (get_int(args[5], 1, 0x7fffffffL / 12, "count", &count) < 0) return NULL;
    if (!(H = get_in(&h, args[0], 9, -1, 0, "H")) || !(K1 = get_in(&h, args[1], 9, -1, 0, "K1"))
        || (args[2] != Py_None && !(K2 = get_in(&h, args[2], 9, -1, 0, "K2")))
        || (args[3] != Py_None && !(p1 = get_in(&h, args[3], 2 * (Py_ssize_t)count, -1, 0, "points1")))
        || (args[4] != Py_None && !(p2 = get_in(&h, args[4], 2 * (Py_ssize_t)count, -1, 0, "points2")))
        || !(out = get_bytes(&h, args[6], sizeof(snm_result_n3), 1, "out"))
        || !(poses = get_bytes(&h, args[7], 7 * SNM_N3_MAXSOL * sizeof(double), 1, "poses"))) {
        release(&h);
        return NULL;
    }
    if ((!p1 && (p2 || count != 1)) || !intrinsics(K1, K1n, K1i) || (K2 && !intrinsics(K2, K2n, K2i))) {
        release(&h);
        return PyLong_FromLong(HOMOGRAPHY_ASK);
    }
    if (!K2) {
        memcpy(K2n, K1n, sizeof K2n);
        memcpy(K2i, K1i, sizeof K2i);
    }
    if (!p1) {   /* the principal point */
        pp[0] = K1n[2];
        pp[1] = K1n[5];
        p1 = pp;
    }
    for (i = 0; i < 9; ++i) fin += H[i] * 0.0 + K1[i] * 0.0 + (K2 ? K2[i] * 0.0 : 0.0);
    for (i = 0; i < 2 * count; ++i) fin += p1[i] * 0.0 + (p2 ? p2[i] * 0.0 : 0.0);
    if (fin != 0.0 || !(xy = PyMem_Malloc(sizeof(double) * 6 * (size_t)count))) {
        release(&h);
        if (fin == 0.0) return PyErr_NoMemory();
        return PyLong_FromLong(HOMOGRAPHY_ASK);
    }
    for (i = 0; i < count; ++i) {
        const double u = p1[2 * i], v = p1[2 * i + 1];
        double u2, v2;
        if (p2) {
            u2 = p2[2 * i];
            v2 = p2[2 * i + 1];
        } else {   /* H's image of (u, v) */
            const double h0 = H[0] * u + H[1] * v + H[2], h1 = H[3] * u + H[4] * v + H[5], h2 = H[6] * u + H[7] * v + H[8];
            const double mx = fmax(fabs(h0), fmax(fabs(h1), fabs(h2)));
            if (!(fabs(h2) > 1e-12 * mx)) {
                PyMem_Free(xy);
                release(&h);
                return PyLong_FromLong(HOMOGRAPHY_ASK);
            }
            u2 = h0 / h2;
            v2 = h1 / h2;
        }
        /* the rays K^-1 (u, v, 1): x (3 x count) then y */
        xy[i] = K1i[0] * u + K1i[1] * v + K1i[2];
        xy[count + i] = K1i[4] * v + K1i[5];
        xy[2 * count + i] = 1.0;
        xy[3 * count + i] = K2i[0] * u2 + K2i[1] * v2 + K2i[2];
        xy[4 * count + i] = K2i[4] * v2 + K2i[5];
        xy[5 * count + i] = 1.0;
    }
    mul3(K2i, H, T);
    mul3(T, K1n, L);
    rv = snm_decompose_n3(L, xy, xy + 3 * count, count, out);
    PyMem_Free(xy);
    for (j = 0; j < (rv > 0 ? out->nsol : 0); ++j) {
        const snm_solution_n3 *sj = &out->sol[j];
        const double s = sqrt(sj->p[0] * sj->p[0] + sj->p[1] * sj->p[1] + sj->p[2] * sj->p[2]);
        for (i = 0; i < 3; ++i) {
            poses[7 * j + i] = sj->t[i] * s;
            poses[7 * j + 3 + i] = s > 0.0 ? sj->p[i] / s : 0.0;
        }
        poses[7 * j + 6] = (sj->t[0] != 0.0 || sj->t[1] != 0.0 || sj->t[2] != 0.0) ? 1.0 : 0.0;
    }
    release(&h);
    return PyLong_FromLong(rv);
}

/* res: a result buffer written by solve or decompose. */
static PyObject *py_family_member(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    held h = {.k = 0};
    const solver *s;
    const void *res;
    const double *x, *y, *param;
    void *sol;
    int n, rv;
    (void)self;
    if (check_nargs(nargs, 6, "family_member(n, res, x, y, param, sol)") < 0 || !(s = get_solver(args[0], &n)))
        return NULL;
    if (!(res = get_bytes(&h, args[1], s->res_size, 0, "res"))
        || !(x = get_in(&h, args[2], n * (n + 1), n, n + 1, "x")) || !(y = get_in(&h, args[3], n * (n + 1), n, n + 1, "y"))
        || !(param = get_in(&h, args[4], n, -1, 0, "param")) || !(sol = get_bytes(&h, args[5], s->sol_size, 1, "sol"))) {
        release(&h);
        return NULL;
    }
    rv = s->member(res, x, y, param, sol);
    release(&h);
    return PyLong_FromLong(rv);
}

static PyObject *py_map_family_member(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    held h = {.k = 0};
    const solver *s;
    const void *res;
    const double *x, *y = NULL, *param;
    void *sol;
    int n, m, rv;
    (void)self;
    if (check_nargs(nargs, 7, "map_family_member(n, res, x, y, m, param, sol)") < 0
        || !(s = get_solver(args[0], &n)))
        return NULL;
    if (get_int(args[4], 1, 0x7fffffffL / 6, "m", &m) < 0) return NULL;
    if (!(res = get_bytes(&h, args[1], s->res_size, 0, "res")) || !(x = get_in(&h, args[2], (Py_ssize_t)n * m, -1, 0, "x"))
        || (args[3] != Py_None && !(y = get_in(&h, args[3], (Py_ssize_t)n * m, -1, 0, "y")))
        || !(param = get_in(&h, args[5], n, -1, 0, "param")) || !(sol = get_bytes(&h, args[6], s->sol_size, 1, "sol"))) {
        release(&h);
        return NULL;
    }
    rv = s->map_member(res, x, y, m, param, sol);
    release(&h);
    return PyLong_FromLong(rv);
}

/* The fields of the result and solution structs, by name, as the compiler laid them out. */
#define FIELD(T, f, kind) \
    Py_BuildValue("(snsn)", #f, (Py_ssize_t)offsetof(T, f), kind, (Py_ssize_t)(sizeof(((T *)0)->f) / (kind[0] == 'i' ? sizeof(int) : sizeof(double))))

#define LAYOUT(N)                                                                                           \
    Py_BuildValue("(nn[NNNNNNNNNNNN][NNNNNNN])", (Py_ssize_t)sizeof(snm_result_n##N),                          \
                  (Py_ssize_t)sizeof(snm_solution_n##N),                                                   \
                  FIELD(snm_result_n##N, status, "i"), FIELD(snm_result_n##N, kase, "i"),                   \
                  FIELD(snm_result_n##N, eps, "i"), FIELD(snm_result_n##N, family, "i"),                    \
                  FIELD(snm_result_n##N, nsol, "i"), FIELD(snm_result_n##N, from_map, "i"),                 \
                  FIELD(snm_result_n##N, L, "d"), FIELD(snm_result_n##N, sigma, "d"),                       \
                  FIELD(snm_result_n##N, tol_eq, "d"), FIELD(snm_result_n##N, tol_kappa, "d"),              \
                  FIELD(snm_result_n##N, cond, "d"),                                                        \
                  FIELD(snm_result_n##N, sol, "s"),                                                         \
                  FIELD(snm_solution_n##N, U, "d"), FIELD(snm_solution_n##N, t, "d"),                       \
                  FIELD(snm_solution_n##N, p, "d"), FIELD(snm_solution_n##N, alpha, "d"),                   \
                  FIELD(snm_solution_n##N, beta, "d"), FIELD(snm_solution_n##N, residual, "d"),  \
                  FIELD(snm_solution_n##N, error, "d"))

static PyObject *py_layout(PyObject *self, PyObject *arg)
{
    int n;
    (void)self;
    if (!get_solver(arg, &n)) return NULL;
    switch (n) {
    case 3: return LAYOUT(3);
    case 4: return LAYOUT(4);
    case 5: return LAYOUT(5);
    default: return LAYOUT(6);
    }
}

static PyObject *py_lanes(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs > 1) {
        PyErr_SetString(PyExc_TypeError, "lanes([width]) takes at most one argument");
        return NULL;
    }
    if (nargs == 1) {
        long w = PyLong_AsLong(args[0]);
        if (w == -1 && PyErr_Occurred()) return NULL;
        if ((w != 2 && w != 4 && w != 8) || !set_lanes((int)w)) {
            PyErr_Format(PyExc_ValueError, "%ld lanes are not available here (this build and CPU have: %s)", w,
#ifdef SNM_WIDE_LANES
                         __builtin_cpu_supports("avx512f") ? "2, 4, 8" : (__builtin_cpu_supports("avx2") ? "2, 4" : "2")
#else
                         "2"
#endif
            );
            return NULL;
        }
    }
    return PyLong_FromLong(lanes_now);
}

static PyMethodDef methods[] = {
    {"lanes", (PyCFunction)(void (*)(void))py_lanes, METH_FASTCALL,
     "lanes([width]) -> the vector width of the batches; with an argument, use that width"},
    {"solve", (PyCFunction)(void (*)(void))py_solve, METH_FASTCALL,
     "solve(n, x, y, out) -> C return value; the result struct written into out"},
    {"solve_batch", (PyCFunction)(void (*)(void))py_solve_batch, METH_FASTCALL,
     "solve_batch(n, count, x, y, out) -> 0 or a negative status; count result structs written into out"},
    {"decompose", (PyCFunction)(void (*)(void))py_decompose, METH_FASTCALL,
     "decompose(n, L, x, y_or_None, m, out) -> C return value"},
    {"family_member", (PyCFunction)(void (*)(void))py_family_member, METH_FASTCALL,
     "family_member(n, res, x, y, param, sol) -> C return value"},
    {"map_family_member", (PyCFunction)(void (*)(void))py_map_family_member, METH_FASTCALL,
     "map_family_member(n, res, x, y_or_None, m, param, sol) -> C return value"},
    {"homography", (PyCFunction)(void (*)(void))py_homography, METH_FASTCALL,
     "homography(H, K1, K2, points1, points2, count, out, poses) -> C return value (-1000: ask the Python layer)"},
    {"layout", py_layout, METH_O,
     "layout(n) -> (result size, solution size, result fields, solution fields); fields (name, offset, kind, count)"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "snmotion._native",
                                    "The generated C solvers for n = 3..6, compiled with the package.", -1,
                                    methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__native(void)
{
    if (!set_lanes(8) && !set_lanes(4)) (void)set_lanes(2);   /* the widest the CPU has */
    return PyModule_Create(&module);
}
