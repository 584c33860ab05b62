"""Numerical constants of the generated solvers, fitted at 50 digits by
mpmath: the trigonometry of the n = 3 Jacobi start and the start of rcbrt;
and the arithmetic shared by the scalar and the lane code (Estrin's scheme,
eigvec3)."""
from __future__ import annotations

from functools import lru_cache


@lru_cache(maxsize=1)
def trig_fits():
    """The start's cos(phi), sin(phi), phi = acos(r) / 3, as polynomials: with
    z = sqrt((1 + r) / 2) = cos(3 phi / 2) in [0, 1] and t = 2 z - 1,
    cos(phi) = F(t) and sin(phi) = G(t) sqrt((1 - r) / 2), where
    F(z) = cos(2/3 acos z) and G(z) = sin(2/3 acos z) / sqrt(1 - z^2) are
    analytic on [0, 1] (their nearest singularity is the branch point z = -1),
    so Chebyshev fits converge geometrically.  Fitted by mpmath at 50 digits,
    degrees 16 and 18; returns (F, max error of F, G, max error of G), the
    coefficients as float64 from t^0 up."""
    import mpmath as mp

    with mp.workdps(50):
        third2 = mp.mpf(2) / 3

        def f(t):
            return mp.cos(third2 * mp.acos((t + 1) / 2))

        def g(t):
            z = (t + 1) / 2
            return third2 if z == 1 else mp.sin(third2 * mp.acos(z)) / mp.sqrt(1 - z * z)

        pf, ef = mp.chebyfit(f, [-1, 1], 17, error=True)
        pg, eg = mp.chebyfit(g, [-1, 1], 19, error=True)
        return ([float(c) for c in reversed(pf)], float(ef), [float(c) for c in reversed(pg)], float(eg))


# Estrin's scheme for c[0] + c[1] t + ... of degree 16 (17 coefficients) or 18
# (19): (name, expression) in evaluation order, the expressions valid C and
# Python alike; "hi" has one form per degree.  The n = 3 start (codegen.solve_n3)
# is printed from these, and estrin_eval runs the same statements.
ESTRIN = [("t2", "t * t"), ("t4", "t2 * t2"), ("t8", "t4 * t4"),
           ("q0", "(c[0] + c[1] * t) + (c[2] + c[3] * t) * t2"), ("q1", "(c[4] + c[5] * t) + (c[6] + c[7] * t) * t2"),
           ("q2", "(c[8] + c[9] * t) + (c[10] + c[11] * t) * t2"), ("q3", "(c[12] + c[13] * t) + (c[14] + c[15] * t) * t2")]
ESTRIN_HI = {17: "c[16]", 19: "c[16] + c[17] * t + c[18] * t2"}
ESTRIN_OUT = "(q0 + q1 * t4) + (q2 + q3 * t4) * t8 + hi * (t8 * t8)"


def estrin_eval(c, t):
    """The statements ESTRIN on Python floats, for the tests."""
    env = {"c": list(c), "t": t}
    for name, expr in ESTRIN + [("hi", ESTRIN_HI[len(c)])]:
        env[name] = eval(expr, {}, env)
    return eval(ESTRIN_OUT, {}, env)


# eigvec3's arithmetic, once: printed into the general code's eigvec3 and, as
# IR statements, into the common path (codegen.solve_n3)
EIGVEC3 = ["a0 = s[0] - lam, a1 = s[1], a2 = s[2], b1 = s[3] - lam, b2 = s[4], c2 = s[5] - lam",
            "u0 = a1 * b2 - a2 * b1, u1 = a2 * a1 - a0 * b2, u2 = a0 * b1 - a1 * a1",
            "v0 = a1 * c2 - a2 * b2, v1 = a2 * a2 - a0 * c2, v2 = a0 * b2 - a1 * a2",
            "w0 = b1 * c2 - b2 * b2, w1 = b2 * a2 - a1 * c2, w2 = a1 * b2 - b1 * a2",
            "nu = u0 * u0 + u1 * u1 + u2 * u2, nv = v0 * v0 + v1 * v1 + v2 * v2, nw = w0 * w0 + w1 * w1 + w2 * w2"]


def start_context() -> dict:
    """What start_n3.c.j2 fills in besides the printed start: the fits' errors."""
    _, ef, _, eg = trig_fits()
    return {"ef": f"{ef:.1e}", "eg": f"{eg:.1e}"}


def rcbrt_fit():
    """The start of rcbrt: f^(-1/3) on [1, 2] as a polynomial of degree 4
    (mpmath Chebyshev fit at 50 digits, coefficients rounded to double), and
    its max relative error; two Newton steps take it to rounding level."""
    import mpmath
    with mpmath.workdps(50):
        poly, err = mpmath.chebyfit(lambda f: f ** (mpmath.mpf(-1) / 3), [1, 2], 5, error=True)
        coef = [float(c) for c in reversed(poly)]          # c0 + c1 f + ...
        worst = max(abs(sum(mpmath.mpf(c) * f ** k for k, c in enumerate(coef)) * mpmath.cbrt(f) - 1)
                    for f in mpmath.linspace(1, 2, 401))
    return coef, float(worst)


def rcbrt_context() -> dict:
    """What rcbrt.c.j2 fills in: the fit, its error, 2^(-j/3) for j = 0, 1, 2."""
    import mpmath
    coef, err = rcbrt_fit()
    with mpmath.workdps(50):   # not Python's pow: the artifact must not depend on the machine's libm
        thirds = [repr(float(mpmath.mpf(2) ** (-mpmath.mpf(j) / 3))) for j in range(3)]
    return {"coef": [repr(c) for c in coef], "err": f"{err:.1e}", "thirds": thirds}
