"""The tolerances of every generated solver (names, values, what they mean),
defined once: printed into the C headers and sources and the numpy modules."""
from __future__ import annotations

TOLERANCES = {
    "SNM_TOL_GP": ("1e-8", "the n = 3 solve: every 3 x 3 minor of x and of y, and the map entry: L, "
                           "must have |det| / prod |columns| (Hadamard ratio h, scale-free) above this "
                           "(the n = 3 solve's range analysis rests on it; the map entry's cond is 8 / h)"),
    "SNM_TOL_COND": ("1e-6", "the data determine the map L to about cond DBL_EPSILON (cond: the "
                             "result's condition estimate); above this the answer has fewer than about 6 "
                             "digits and the data are refused as not in general position"),
    "SNM_TOL_EQ": ("1e-10", "equal singular values (cases III, pure rotation, "
                            "the multiplicity (19)): relative difference at most "
                            "tol_eq = max(SNM_TOL_EQ, 64 DBL_EPSILON cond) (the map entry: 64 "
                            "DBL_EPSILON / h), widened by the condition estimate because L inherits "
                            "the data's conditioning"),
    "SNM_TOL_KAPPA": ("8", "kappa = 1 (cases I, II): |kappa - 1| <= tol_kappa = SNM_TOL_KAPPA "
                           "DBL_EPSILON cond, with no floor: inside, the data do not tell the two case "
                           "VI solutions apart beyond their rounding (exact case I/II data rounded to "
                           "double showed |kappa - 1| up to 1.73 DBL_EPSILON cond) and the one case I "
                           "or II solution, between them, is reported; outside, both"),
    "SNM_TOL_DEPTH": ("1e-12", "a depth counts as positive when p^T x_i > tol |p| |x_i|"),
    "SNM_TOL_RES": ("1e-8", "a candidate is rejected when a residual of (1) exceeds "
                             "max(SNM_TOL_RES, 100 tol_eq) (relative); it only guards against "
                             "non-solutions, the accuracy is measured by snmotion check"),
}


def comment(prefix: str = " *   ", strip: int = 0) -> str:
    """One line per tolerance: prefix NAME = value: meaning (NAME minus its first strip characters)."""
    return "\n".join(f"{prefix}{k[strip:]} = {v}: {doc}" for k, (v, doc) in TOLERANCES.items())
