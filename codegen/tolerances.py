"""The tolerances of every generated solver (names, values, what they mean),
defined once: printed into the C headers and sources and the numpy modules."""
from __future__ import annotations

TOLERANCES = {
    "SNM_TOL_GP": ("1e-8", "general position: every n x n minor of x and of y must have "
                           "|det| / prod |columns| (Hadamard ratio h, scale-free) above this; "
                           "closer to degenerate, float64 leaves fewer than about 7 digits"),
    "SNM_TOL_EQ": ("1e-10", "equal singular values (cases III, pure rotation, "
                            "the multiplicity (19)): relative difference at most "
                            "tol_eq = max(SNM_TOL_EQ, 64 DBL_EPSILON / h_min), widened by the "
                            "smallest Hadamard ratio h_min because L inherits the data's conditioning"),
    "SNM_TOL_KAPPA": ("64", "kappa = 1 (cases I, II): |kappa - 1| <= tol_kappa = SNM_TOL_KAPPA "
                             "DBL_EPSILON / h_min, with no floor: inside it the two case VI solutions "
                             "lie about sqrt(|kappa - 1|) apart and the one reported is that far from "
                             "each, so the band is kept at kappa's rounding level (case I/II data "
                             "rounded to float64 showed at most 9.3 DBL_EPSILON / h_min)"),
    "SNM_TOL_DEPTH": ("1e-12", "a depth counts as positive when p^T x_i > tol |p| |x_i|"),
    "SNM_TOL_RES": ("1e-8", "a candidate is rejected when a residual of (1) exceeds "
                             "max(SNM_TOL_RES, 100 tol_eq) (relative); it only guards against "
                             "non-solutions, the accuracy is measured by snmotion check"),
}


def comment(prefix: str = " *   ", strip: int = 0) -> str:
    """One line per tolerance: prefix NAME = value: meaning (NAME minus its first strip characters)."""
    return "\n".join(f"{prefix}{k[strip:]} = {v}: {doc}" for k, (v, doc) in TOLERANCES.items())
