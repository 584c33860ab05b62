"""snmotion: Svensson & Naeve (1987), the motion of a hyperplane in R^n from
two views of n+1 of its points, machine-checked.

    import snmotion
    r = snmotion.solve(x, y)                  # x, y: (n, n+1), columns the points; n = 3..6
    r.status, r.case, r.solutions             # Status.SOLVED, Case.VI, (Solution(U, t, p, alpha, beta, residual, error), ...)
    snmotion.solve(X, Y)                      # (B, n, n+1): one C call, a BatchResult of arrays
    snmotion.decompose(L, x, y)               # a given map (2) and m >= 1 points
    snmotion.homography.decompose(H, K1, K2, points1, points2)   # OpenCV / PoseLib conventions
    snmotion.estimate(x, y, threshold=1e-3)  # (n, N) matches with outliers: RANSAC on the minimal solver
    snmotion.homography.estimate(points1, points2, K1, K2, threshold=2.0)   # pixels, threshold in px

Subpackages: ``snmotion.derive`` (the SymPy derivation of every equation,
needs the ``derive`` extra), ``snmotion.verify`` (the mpmath reference solver,
instances, checks), ``snmotion.homography`` (pinhole cameras, pixels and
intrinsics).  The command line is ``snmotion`` (``python -m snmotion``).
"""
from ._version import __version__
from .api import BACKENDS, BatchResult, Case, InputError, Result, Solution, Status, decompose, solve
from .robust import Estimate, estimate
from . import homography

__all__ = ["__version__", "solve", "decompose", "Result", "BatchResult", "Solution", "Status", "Case",
           "InputError", "BACKENDS", "homography", "estimate", "Estimate"]
