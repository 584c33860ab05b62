"""Robust estimation (snmotion.estimate, snmotion.homography.estimate): the
truth of seeded scenes with outliers and noise, both sides of the plane, the
two-fold ambiguity, determinism and bad input.  Expected values come from the
scenes' construction (verify/robust_scenes.py, or the generator below) and
the mpmath reference, never from the estimator."""
from __future__ import annotations

import math

import numpy as np
import pytest

import snmotion
from snmotion import InputError, homography
from snmotion.verify import reference
from snmotion.verify import robust_scenes as rs


def _pose_errors(sc, poses):
    return [(rs.rotation_error(sc, q.R), rs.translation_error(sc, q.t)) for q in poses]


def _found(sc, poses, tol):
    return any(max(e) <= tol for e in _pose_errors(sc, poses))


# ---------------------------------------------------------------- homographies


@pytest.mark.parametrize("kind", rs.KINDS)
def test_exact_matches_with_outliers_give_the_truth_and_the_true_inliers(kind):
    for seed in range(4):
        sc = rs.make(kind, seed, n_matches=60, outlier_ratio=0.5)
        est = homography.estimate(sc.points1, sc.points2, sc.K1, sc.K2, threshold=1.0, seed=seed)
        assert est and est.reason == ""
        assert (est.inliers == sc.inlier).all()                 # outliers are >= 10 px off by construction
        assert est.num_inliers == int(sc.inlier.sum()) and est.inlier_ratio == est.num_inliers / 60
        assert _found(sc, est.poses, 1e-8)
        best = min(est.poses, key=lambda q: max(rs.rotation_error(sc, q.R), rs.translation_error(sc, q.t)))
        assert np.allclose(best.normal, sc.normal, atol=1e-8)
        assert np.allclose(best.t_over_d, sc.t_over_d, atol=1e-8 * np.linalg.norm(sc.t_over_d))
        # MSAC: the inliers' squared errors (rounding level here) plus threshold^2 for each outlier
        assert abs(est.score - 1.0 * int((~sc.inlier).sum())) < 1e-9 and est.iterations >= 1
        assert 1 <= len(est.poses) <= 2 and est.ambiguous == (len(est.poses) == 2)
        # the pixel homography maps the inliers' points1 onto their points2
        h = est.H @ np.vstack([sc.points1[sc.inlier].T, np.ones(int(sc.inlier.sum()))])
        assert np.abs(h[:2] / h[2] - sc.points2[sc.inlier].T).max() < 1e-6


@pytest.mark.parametrize("kind", rs.KINDS)
def test_noisy_matches_with_outliers_are_near_the_truth(kind):
    for seed in range(4):
        sc = rs.make(kind, seed, n_matches=100, outlier_ratio=0.4, noise=1.0)
        est = homography.estimate(sc.points1, sc.points2, sc.K1, threshold=3.0, seed=seed)
        assert est
        assert not est.inliers[~sc.inlier].any()                # no outlier accepted (10 sigma margin)
        assert est.inliers[sc.inlier].mean() > 0.9              # 3 sigma keeps about 99% of them
        assert _found(sc, est.poses, math.radians(2.0))         # the scenes' errors are ~0.1-0.5 degrees
        for q in est.poses:                                     # every pose has every inlier in front
            x = np.linalg.inv(sc.K1) @ np.vstack([sc.points1[est.inliers].T, np.ones(est.num_inliers)])
            assert (q.p @ x > 0).all() and (q.solution.alpha > 0).all() and (q.solution.beta > 0).all()


def test_refinement_reduces_the_error_under_noise():
    gain = []
    for seed in range(6):
        sc = rs.make("front", seed, n_matches=100, outlier_ratio=0.25, noise=1.0)
        e = [min(max(v) for v in _pose_errors(sc, homography.estimate(sc.points1, sc.points2, sc.K1, threshold=3.0,
                                                                      seed=seed, refine=r).poses))
             for r in (False, True)]
        gain.append(e[1] < e[0])
    assert sum(gain) >= 5


def test_the_two_fold_ambiguity_is_returned_exactly_where_the_inliers_cannot_decide():
    # the other solution from the reference (60 digits) on four true inliers; the data can decide
    # exactly when some true inlier lies behind its plane
    seen = set()
    for seed in range(10):
        sc = rs.make("front", seed, n_matches=30, outlier_ratio=0.25)
        K1inv = np.linalg.inv(sc.K1)
        x = K1inv @ np.vstack([sc.points1[sc.inlier].T, np.ones(int(sc.inlier.sum()))])
        y = K1inv @ np.vstack([sc.points2[sc.inlier].T, np.ones(int(sc.inlier.sum()))])
        r = reference.solve(x[:, :4], y[:, :4])
        others = [s for s in r.solutions if float(max(abs(float(a) - b) for a, b in zip(s.t, sc.t))) > 1e-6]
        decides = not others or any(not (np.array([float(v) for v in s.p]) @ x > 0).all() for s in others)
        est = homography.estimate(sc.points1, sc.points2, sc.K1, threshold=1.0, seed=seed)
        assert est.ambiguous == (not decides), seed
        assert len(est.poses) == (1 if decides else 2)
        assert _found(sc, est.poses, 1e-8)
        seen.add(decides)
    assert seen == {True, False}        # both situations occur in these scenes


def test_same_seed_same_answer_and_seeds_differ_in_their_samples():
    sc = rs.make("opposite", 3, n_matches=200, outlier_ratio=0.6, noise=0.5)
    runs = [homography.estimate(sc.points1, sc.points2, sc.K1, threshold=1.5, seed=s) for s in (7, 7, 8)]
    a, b, c = runs
    assert a.iterations == b.iterations and a.score == b.score and a.rejected == b.rejected
    assert (a.inliers == b.inliers).all() and (a.H == b.H).all()
    assert all((p.R == q.R).all() and (p.t == q.t).all() for p, q in zip(a.poses, b.poses))
    assert (a.iterations, a.rejected) != (c.iterations, c.rejected)    # another stream, another run
    assert _found(sc, c.poses, math.radians(2.0))


def test_the_iteration_cap_holds_and_the_solver_rejects_samples():
    sc = rs.make("front", 1, n_matches=200, outlier_ratio=0.75, noise=0.0)
    for cap in (1, 5, 37):
        est = homography.estimate(sc.points1, sc.points2, sc.K1, threshold=1.0, max_iterations=cap, seed=0)
        assert est.iterations <= cap
    est = homography.estimate(sc.points1, sc.points2, sc.K1, threshold=1.0, seed=0)
    assert est.iterations < 10000 and _found(sc, est.poses, 1e-8)
    # with 75% outliers most samples are refused by the solver before scoring: the sign test (5) or depths
    assert est.rejected.get("inconsistent_signs", 0) + est.rejected.get("no_positive_depths", 0) > \
        est.rejected.get("solved", 0)
    assert sum(est.rejected.values()) == est.iterations
    lo = homography.estimate(sc.points1, sc.points2, sc.K1, threshold=1.0, seed=0, min_iterations=3000)
    assert lo.iterations >= 3000


# ---------------------------------------------------------------- directions, n = 3..6


def _scene_n(n, seed, N, outliers):
    """U, t (|t| = 1), p and N matched directions (x_i on p^T x = 1), the first `outliers` of y random."""
    rng = np.random.default_rng([n, seed, N, outliers])
    Q, R = np.linalg.qr(rng.normal(size=(n, n)))
    U = Q * np.sign(np.diag(R))
    if np.linalg.det(U) < 0:
        U[:, 0] = -U[:, 0]
    t = rng.normal(size=n)
    t /= np.linalg.norm(t)
    p = rng.normal(size=n)
    p *= rng.uniform(0.3, 1.0) / np.linalg.norm(p)
    B = np.linalg.svd(p[None])[2][1:]                       # an orthonormal basis of p's orthogonal complement
    X = p[:, None] / (p @ p) + B.T @ rng.normal(scale=2.0, size=(n - 1, N))    # p^T X = 1
    Y = U @ X + t[:, None]
    keep = (Y * (U @ X + t[:, None])).sum(axis=0) > 0
    assert keep.all()
    x = X * rng.uniform(0.5, 2.0, N)                        # directions: any positive scale
    y = Y / np.linalg.norm(Y, axis=0)
    y[:, :outliers] = rng.normal(size=(n, outliers))
    return U, t, p, x, y


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_directions_with_outliers_give_the_truth_for_every_n(n):
    U, t, p, x, y = _scene_n(n, 0, 40, 12)
    est = snmotion.estimate(x, y, threshold=1e-7, seed=1)
    assert est and (est.inliers == (np.arange(40) >= 12)).all()
    assert any(np.abs(s.U - U).max() < 1e-7 and np.abs(s.t - t).max() < 1e-7
               and np.abs(s.p - p).max() < 1e-7 * np.linalg.norm(p) for s in est.poses)
    for s in est.poses:
        assert s.alpha.shape == (28,) and (s.alpha > 0).all() and (s.beta > 0).all()
    assert np.isclose(abs(np.linalg.det(est.L)), 1.0)


def test_directions_with_noise_for_n_4():
    U, t, p, x, y = _scene_n(4, 2, 60, 15)
    rng = np.random.default_rng(5)
    y = y + rng.normal(scale=1e-4, size=y.shape) * np.linalg.norm(y, axis=0)
    est = snmotion.estimate(x, y, threshold=5e-4, seed=0)
    assert est and not est.inliers[:15].any() and est.inliers[15:].mean() > 0.9
    assert any(np.abs(s.U - U).max() < 0.02 and np.abs(s.t - t).max() < 0.05 for s in est.poses)


# ---------------------------------------------------------------- bad input


def _good():
    sc = rs.make("front", 0, n_matches=20, outlier_ratio=0.25)
    return sc.points1, sc.points2, sc.K1


def test_too_few_matches():
    p1, p2, K = _good()
    with pytest.raises(InputError, match="at least 4 matches"):
        homography.estimate(p1[:3], p2[:3], K, threshold=1.0)
    x = np.eye(4)[:, :4]
    with pytest.raises(InputError, match="at least n \\+ 1 = 5"):
        snmotion.estimate(x, x, threshold=1e-3)


def test_mismatched_lengths_and_shapes():
    p1, p2, K = _good()
    with pytest.raises(InputError, match="same length"):
        homography.estimate(p1, p2[:-1], K, threshold=1.0)
    with pytest.raises(InputError, match=r"\(N, 2\)"):
        homography.estimate(p1[:, :1], p2[:, :1], K, threshold=1.0)
    x = np.ones((3, 6))
    with pytest.raises(InputError, match="same number of matches"):
        snmotion.estimate(x, x[:, :5], threshold=1e-3)
    with pytest.raises(InputError, match="n = 2"):
        snmotion.estimate(np.ones((2, 6)), np.ones((2, 6)), threshold=1e-3)
    with pytest.raises(InputError, match=r"y must have shape \(3, N\)"):
        snmotion.estimate(x, np.ones((4, 6)), threshold=1e-3)


def test_nan_and_zero_directions():
    p1, p2, K = _good()
    bad = p2.copy()
    bad[3, 1] = np.nan
    with pytest.raises(InputError, match="points2 has a non-finite entry"):
        homography.estimate(p1, bad, K, threshold=1.0)
    x = np.random.default_rng(0).normal(size=(3, 8))
    y = x.copy()
    y[2, 5] = np.inf
    with pytest.raises(InputError, match="y has a non-finite entry"):
        snmotion.estimate(x, y, threshold=1e-3)
    y = x.copy()
    y[:, 2] = 0
    with pytest.raises(InputError, match=r"y\[:, 2\] is the zero vector"):
        snmotion.estimate(x, y, threshold=1e-3)


@pytest.mark.parametrize("thr", [0.0, -1.0, float("nan"), float("inf"), "one"])
def test_threshold_must_be_positive(thr):
    p1, p2, K = _good()
    with pytest.raises(InputError, match="threshold"):
        homography.estimate(p1, p2, K, threshold=thr)


def test_angle_threshold_below_a_right_angle_and_other_options():
    x = np.random.default_rng(0).normal(size=(3, 8))
    with pytest.raises(InputError, match="below pi/2"):
        snmotion.estimate(x, x, threshold=2.0)
    p1, p2, K = _good()
    for kw, what in (({"confidence": 1.0}, "confidence"), ({"confidence": 0}, "confidence"),
                     ({"max_iterations": 0}, "max_iterations"), ({"max_iterations": 2.5}, "max_iterations"),
                     ({"min_iterations": -1}, "min_iterations"), ({"seed": -1}, "seed"),
                     ({"seed": 2 ** 64}, "seed"), ({"seed": True}, "seed")):
        with pytest.raises(InputError, match=what):
            homography.estimate(p1, p2, K, threshold=1.0, **kw)


def test_all_matches_outliers_give_no_model():
    rng = np.random.default_rng(3)
    for N in (8, 50, 400):
        p1 = rng.uniform(0, 2000, (N, 2))
        p2 = rng.uniform(0, 2000, (N, 2))
        est = homography.estimate(p1, p2, np.array([[1000., 0, 1000], [0, 1000, 1000], [0, 0, 1]]),
                                  threshold=2.0, seed=0, max_iterations=2000)
        assert not est and est.poses == () and not est.inliers.any() and est.num_inliers == 0
        assert "chance" in est.reason or "no sample" in est.reason
        assert est.iterations <= 2000 and math.isinf(est.score)


def test_duplicated_points():
    p1, p2, K = _good()
    same1, same2 = np.repeat(p1[:1], 10, axis=0), np.repeat(p2[:1], 10, axis=0)
    est = homography.estimate(same1, same2, K, threshold=1.0, max_iterations=500)
    assert not est and "distinct" in est.reason and est.iterations <= 500
    assert est.rejected == {"not_in_general_position": est.iterations}
    # a few duplicated matches among good ones change nothing but the counts
    sc = rs.make("front", 0, n_matches=20, outlier_ratio=0.25)
    d1 = np.vstack([sc.points1, sc.points1[sc.inlier][:3]])
    d2 = np.vstack([sc.points2, sc.points2[sc.inlier][:3]])
    est = homography.estimate(d1, d2, sc.K1, threshold=1.0, seed=0)
    assert est.num_inliers == int(sc.inlier.sum()) + 3 and _found(sc, est.poses, 1e-8)


def test_no_nan_in_any_result():
    for kind in rs.KINDS:
        for out in (0.0, 0.5, 0.75):
            sc = rs.make(kind, 2, n_matches=16, outlier_ratio=out, noise=2.0)
            est = homography.estimate(sc.points1, sc.points2, sc.K1, threshold=6.0, seed=0)
            arrays = [est.inliers.astype(float)] + ([est.H, est.L] if est else [])
            for q in est.poses:
                arrays += [q.R, q.t, q.normal, q.t_over_d, q.solution.alpha, q.solution.beta]
            assert all(np.isfinite(a).all() for a in arrays)
            assert est.score >= 0


def test_random_pixels_give_at_most_the_chance_tests_level_of_false_models():
    # 40 seeded sets of random matches for each N, 2000 px images, 2 px: the chance test is at the 1% level, so
    # at most 1 false model in 160 runs (this draw gives one, at N = 400: 5 inliers, one beyond the sample)
    K = np.array([[1000., 0, 1000], [0, 1000, 1000], [0, 0, 1]])
    false = []
    for N in (10, 20, 100, 400):
        rng = np.random.default_rng([11, N])
        for seed in range(40):
            p1, p2 = rng.uniform(0, 2000, (N, 2)), rng.uniform(0, 2000, (N, 2))
            est = homography.estimate(p1, p2, K, threshold=2.0, seed=seed)
            if est:
                false.append((N, seed, est.num_inliers))
            else:
                assert est.poses == () and not est.inliers.any() and math.isinf(est.score)
                assert "chance" in est.reason or "no sample" in est.reason
    assert len(false) <= 1, false
