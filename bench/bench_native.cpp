// The n = 3 solver against OpenCV's homography decomposition, natively, in
// one process (bench/bench_native.py builds and runs it; not generated).
//
// stdin: int count, then per scene x[12], y[12] (3 x 4 row-major, image
// points (u, v, 1) of the two views, K = I), H[9] (x_i -> y_i), and the truth
// U[9], t[3] (unit), p[3] in the paper's convention.  Each method is first
// checked for finding the truth in every scene (one returned pose within
// tol of it), then timed in interleaved rounds over all scenes; prints per
// method: name, found, count, then the ns per call of every round.
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "snm_n3.h"

namespace {

struct Scene {
    double x[12], y[12], H[9], U[9], t[3], p[3];
};

// max(|U - U*|, |t - t*|, |p - p*| / |p*|), as verify.scenes.truth_error
double truth_error(const Scene &s, const double *U, const double *t, const double *p)
{
    double e = 0.0, np = std::sqrt(s.p[0] * s.p[0] + s.p[1] * s.p[1] + s.p[2] * s.p[2]);
    for (int k = 0; k < 9; ++k) e = std::max(e, std::fabs(U[k] - s.U[k]));
    for (int k = 0; k < 3; ++k) e = std::max(e, std::max(std::fabs(t[k] - s.t[k]), std::fabs(p[k] - s.p[k]) / np));
    return std::isfinite(e) ? e : INFINITY;
}

// a peer's (R, t/d, n) in the paper's convention (verify.scenes.from_peer) against the truth
double peer_error(const Scene &s, const cv::Mat &R, const cv::Mat &T, const cv::Mat &N)
{
    double U[9], t[3], p[3], tn = cv::norm(T);
    for (int k = 0; k < 9; ++k) U[k] = R.at<double>(k / 3, k % 3);
    for (int k = 0; k < 3; ++k) {
        t[k] = T.at<double>(k) / tn;
        p[k] = N.at<double>(k) * tn;
    }
    return tn > 0 ? truth_error(s, U, t, p) : INFINITY;
}

double ours_error(const Scene &s, const snm_result_n3 &r)
{
    double best = INFINITY;
    for (int j = 0; j < (r.status > 0 ? r.nsol : 0); ++j)
        best = std::min(best, truth_error(s, r.sol[j].U, r.sol[j].t, r.sol[j].p));
    return best;
}

std::vector<cv::Point2f> image(const double *v)
{
    std::vector<cv::Point2f> out(4);
    for (int i = 0; i < 4; ++i) out[i] = cv::Point2f(float(v[i] / v[8 + i]), float(v[4 + i] / v[8 + i]));
    return out;
}

// OpenCV from a given H: decomposeHomographyMat, then its visibility filter with the image points
double opencv_from_H(const Scene &s, const cv::Mat &H, const std::vector<cv::Point2f> &a,
                     const std::vector<cv::Point2f> &b, int *kept)
{
    static const cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
    std::vector<cv::Mat> Rs, Ts, Ns;
    std::vector<int> keep;
    cv::decomposeHomographyMat(H, K, Rs, Ts, Ns);
    cv::filterHomographyDecompByVisibleRefpoints(Rs, Ns, a, b, keep);
    double best = INFINITY;
    for (int i : keep) best = std::min(best, peer_error(s, Rs[i], Ts[i], Ns[i]));
    if (kept) *kept = int(keep.size());
    return best;
}

}  // namespace

int main()
{
    int count;
    if (std::fread(&count, sizeof count, 1, stdin) != 1 || count < 1) return 2;
    std::vector<Scene> sc(count);
    for (auto &s : sc)
        if (std::fread(&s, sizeof s, 1, stdin) != 1) return 2;
    std::vector<double> X(12 * count), Y(12 * count);
    std::vector<std::vector<cv::Point2f>> img1(count), img2(count);
    std::vector<cv::Mat> Hs(count);
    for (int k = 0; k < count; ++k) {
        std::memcpy(&X[12 * k], sc[k].x, sizeof sc[k].x);
        std::memcpy(&Y[12 * k], sc[k].y, sizeof sc[k].y);
        img1[k] = image(sc[k].x);
        img2[k] = image(sc[k].y);
        Hs[k] = cv::Mat(3, 3, CV_64F, sc[k].H).clone();
    }
    std::vector<snm_result_n3> all(count);
    volatile double sink = 0;
    snm_result_n3 r;

    struct Method {
        std::string name;
        double tol;
        std::function<double(int)> error;   // the truth error of scene k (for the check)
        std::function<void()> run;          // every scene once
    };
    std::vector<Method> methods = {
        {"ours: snm_solve_n3 (4 points -> motion)", 1e-6,
         [&](int k) { snm_solve_n3(sc[k].x, sc[k].y, &r); return ours_error(sc[k], r); },
         [&] { for (int k = 0; k < count; ++k) sink = sink + snm_solve_n3(&X[12 * k], &Y[12 * k], &r); }},
        {"ours: snm_solve_batch_n3 (4 points -> motion), per problem", 1e-6,
         [&](int k) {
             if (k == 0) snm_solve_batch_n3(count, X.data(), Y.data(), all.data());
             return ours_error(sc[k], all[k]);
         },
         [&] { sink = sink + snm_solve_batch_n3(count, X.data(), Y.data(), all.data()); }},
        {"ours: snm_decompose_n3 (H and 4 points -> motion)", 1e-6,
         [&](int k) { snm_decompose_n3(sc[k].H, sc[k].x, sc[k].y, 4, &r); return ours_error(sc[k], r); },
         [&] { for (int k = 0; k < count; ++k) sink = sink + snm_decompose_n3(sc[k].H, &X[12 * k], &Y[12 * k], 4, &r); }},
        {"OpenCV: getPerspectiveTransform + decomposeHomographyMat + filter (4 points -> motion)", 1e-4,
         [&](int k) {
             return opencv_from_H(sc[k], cv::getPerspectiveTransform(img1[k].data(), img2[k].data()), img1[k], img2[k],
                                  nullptr);
         },
         [&] {
             for (int k = 0; k < count; ++k) {
                 int kept;
                 sink = sink + opencv_from_H(sc[k], cv::getPerspectiveTransform(img1[k].data(), img2[k].data()),
                                             img1[k], img2[k], &kept);
             }
         }},
        {"OpenCV: decomposeHomographyMat + filter (H -> motion)", 1e-6,
         [&](int k) { return opencv_from_H(sc[k], Hs[k], img1[k], img2[k], nullptr); },
         [&] {
             for (int k = 0; k < count; ++k) {
                 int kept;
                 sink = sink + opencv_from_H(sc[k], Hs[k], img1[k], img2[k], &kept);
             }
         }},
    };
    const int rounds = 31;
    std::vector<std::vector<double>> ns(methods.size());
    for (int round = 0; round < rounds; ++round)
        for (size_t m = 0; m < methods.size(); ++m) {
            const auto t0 = std::chrono::steady_clock::now();
            methods[m].run();
            const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
            ns[m].push_back(dt.count() / count * 1e9);
        }
    for (size_t m = 0; m < methods.size(); ++m) {
        int found = 0;
        for (int k = 0; k < count; ++k) found += methods[m].error(k) <= methods[m].tol;
        std::printf("%s\t%d\t%d\t%g", methods[m].name.c_str(), found, count, methods[m].tol);
        for (double v : ns[m]) std::printf("\t%.2f", v);
        std::printf("\n");
    }
    return sink == 12345.678;
}
