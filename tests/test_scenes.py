"""verify/scenes.py: the pinhole scenes of the peer benchmark are what they
claim: every truth satisfies (1) for the rounded inputs, every
point is in front of both cameras and inside both images, the side of the
plane is as labelled, the homography is exact, and the reference solver (an
independent implementation) finds the truth from the float64 inputs."""
import mpmath
import numpy as np
import pytest

from snmotion.verify import scenes, solve

KINDS = [("front", {}), ("opposite", {}), ("small_translation", {"t_rel": "1e-3"}),
         ("small_translation", {"t_rel": "1e-7"}), ("near_I", {}), ("near_II", {}), ("anywhere", {})]


def _depths(sc):
    """alpha_i, beta_i solving U a x + t = b y in least squares, and the
    residual; p^T a x = 1 gives a = 1 / p^T x."""
    a = 1.0 / (sc.p @ sc.x)
    img = sc.U @ (sc.x * a) + sc.t[:, None]
    b = np.sum(img * sc.y, axis=0) / np.sum(sc.y * sc.y, axis=0)
    res = np.linalg.norm(img - sc.y * b, axis=0) / np.linalg.norm(img, axis=0)
    return a, b, res


@pytest.mark.parametrize("kind,params", KINDS, ids=[k + str(p.get("t_rel", "")) for k, p in KINDS])
def test_scene_truth_satisfies_problem_1(kind, params):
    for seed in range(5):
        sc = scenes.make(kind, seed, **params)
        assert sc.x.shape == sc.y.shape == (3, 4) and sc.x.dtype == np.float64
        assert abs(np.linalg.det(sc.U) - 1) < 1e-14 and np.allclose(sc.U.T @ sc.U, np.eye(3), atol=1e-14)
        assert abs(np.linalg.norm(sc.t) - 1) < 1e-14
        a, b, res = _depths(sc)
        assert (a > 0).all() and (b > 0).all(), (kind, seed, a, b)
        assert res.max() < 1e-12 * max(1.0, 1e-3 / float(params.get("t_rel", 1e-3))), (kind, seed, res)
        # H = U + t p^T maps x_i to a positive multiple of y_i
        Hx = sc.H @ sc.x
        cos = np.sum(Hx * sc.y, axis=0) / np.linalg.norm(Hx, axis=0) / np.linalg.norm(sc.y, axis=0)
        assert (cos > 1 - 1e-12).all()
        # the side of the plane: eps = sign det(I + u p^T) = sign det H
        assert np.sign(np.linalg.det(sc.H)) == sc.eps


@pytest.mark.parametrize("kind", ["front", "opposite", "small_translation", "near_I", "near_II"])
def test_pinhole_scenes_are_in_front_of_both_cameras_and_in_view(kind):
    for seed in range(5):
        sc = scenes.make(kind, seed)
        a, b, _ = _depths(sc)
        X = sc.x * a                 # the points in camera 1, up to the common scale |t|
        Y = sc.y * b
        assert (X[2] > 0).all() and (Y[2] > 0).all()
        assert np.allclose(sc.x[2], 1.0) and np.allclose(sc.y[2], 1.0)
        assert (np.abs(sc.img1) < 1).all() and (np.abs(sc.img2) < 1.5).all()


def test_scene_sides_and_angles_are_as_labelled():
    assert {scenes.make("front", s).eps for s in range(10)} == {1}
    assert {scenes.make("opposite", s).eps for s in range(10)} == {-1}
    for kind in ("near_I", "near_II"):
        for s in range(5):
            sc = scenes.make(kind, s)
            th = sc.params["theta"]
            assert 1e-10 <= th <= 1e-2
            # camera 2's centre -U^T t is at angle theta from the normal p (sign: I towards the plane)
            c2 = -sc.U.T @ sc.t
            sinang = np.linalg.norm(np.cross(c2, sc.p)) / np.linalg.norm(c2) / np.linalg.norm(sc.p)
            assert abs(sinang - np.sin(th)) < 1e-14 + 1e-6 * th
            assert (c2 @ sc.p > 0) == (kind == "near_I")


def test_scene_small_translation_size():
    for t_rel in ("1e-3", "1e-7"):
        sc = scenes.make("small_translation", 0, t_rel=t_rel)
        # |t| / d = |t| |p| before normalising; after it |t| = 1 and |p| = d^-1 |t|_orig
        assert np.linalg.norm(sc.p) == pytest.approx(float(t_rel), rel=1e-12)


def test_scenes_are_deterministic():
    for kind in ("front", "near_I", "anywhere"):
        a, b = scenes.make(kind, 3), scenes.make(kind, 3)
        assert (a.x == b.x).all() and (a.y == b.y).all() and (a.U == b.U).all()
    assert not (scenes.make("front", 1).x == scenes.make("front", 2).x).all()


@pytest.mark.parametrize("kind", ["front", "opposite", "near_II", "anywhere"])
def test_reference_solver_finds_the_scene_truth_from_the_float_inputs(kind):
    for seed in range(3):
        sc = scenes.make(kind, seed)
        ref = solve(mpmath.matrix(sc.x.tolist()), mpmath.matrix(sc.y.tolist()), dps=40)
        errs = [scenes.truth_error(sc, np.array(s.U.tolist(), float), np.array(s.t.tolist(), float).ravel(),
                                   np.array(s.p.tolist(), float).ravel()) for s in ref.solutions]
        # near the normal the solution's sensitivity to rounding grows like 1/theta
        bound = 1e-9 + 1e-15 / sc.params.get("theta", 1.0)
        assert min(errs) < bound, (kind, seed, errs)


def test_from_peer_maps_the_homography_convention():
    """A peer's (R, t/d, n) with H = R + (t/d) n^T, built from a scene's
    geometry, maps back to the truth; a zero translation maps to NaN (never
    to the truth)."""
    sc = scenes.make("front", 0)
    d_over_t = 1.0 / np.linalg.norm(sc.p)        # the plane's distance in units of |t|
    n = sc.p / np.linalg.norm(sc.p)
    for scale in (1.0, 0.37):                      # any overall length unit
        t_over_d = sc.t * scale / (d_over_t * scale)
        U, t, p = scenes.from_peer(sc.U, t_over_d, n)
        assert np.allclose(sc.U + np.outer(t_over_d, n), sc.H, atol=1e-14)
        assert scenes.truth_error(sc, U, t, p) < 1e-14
    U, t, p = scenes.from_peer(sc.U, np.zeros(3), n)
    assert not np.isfinite(scenes.truth_error(sc, U, t, p))


def test_unknown_scene_kind_is_named():
    with pytest.raises(ValueError, match="unknown scene kind 'sideways'"):
        scenes.make("sideways", 0)
