"""The closed-form expressions the derivation exports, without its proofs.

Each symbol and expression here is defined once; the section modules
(``projective``, ``reformulation``, ``translation``, ``classification``)
import them from here, state them in their registered entries and prove
them there.  The code generator (``snmotion.codegen``) reads them from here
only, so printing the solvers loads SymPy and this module, not the registry
of checks, its instances or the reference solver.

    n, L, p, lam       (1)-(2)   dimension, the map L, the plane p, the scale lambda
    u, eps, I          (8), (4)  u = U^T t, the sign epsilon, the identity
    delta, delta1, delta2        the middle and the outer singular values of L (19)-(22)
    KAPPA1, KAPPA2     (33)      the paper's alpha_1^2, alpha_2^2 (kappa: alpha_i are depths)
    G1, G2             (31)      v_k = g_k w_k
    k1, k2                       kappa_1, kappa_2 as symbols, the variables of (35) and (49)
    W1_SQ, W2_SQ       (49)      w_1^2, w_2^2 in kappa_1, kappa_2
    LAMBDA_OF_DELTA    (21)      lambda = 1/delta
    U_FORMULA          (36)-(37) U = lambda L (I - u p^T / (lambda^n eps))
"""
from __future__ import annotations

import sympy as sp

__all__ = ["n", "L", "p", "lam", "u", "eps", "I", "delta", "delta1", "delta2", "k1", "k2", "KAPPA1", "KAPPA2",
           "G1", "G2", "W1_SQ", "W2_SQ", "LAMBDA_OF_DELTA", "U_FORMULA"]

# -- (1)-(2): the problem's symbols (derive.projective) --
n = sp.Symbol("n", integer=True, positive=True)
L = sp.MatrixSymbol("L", n, n)
p = sp.MatrixSymbol("p", n, 1)
lam = sp.Symbol("lambda", positive=True)

# -- (4)-(15): the reformulation's (derive.reformulation) --
I = sp.Identity(n)
u = sp.MatrixSymbol("u", n, 1)
eps = sp.Symbol("epsilon", nonzero=True)

# -- (17)-(35): non-zero translation (derive.translation) --
delta, delta1, delta2 = sp.symbols("delta delta_1 delta_2", positive=True)
#: (31) v = (eps delta^n Dtilde - I) w: the factors on w_1, w_2
G1 = eps * delta ** (n - 2) * delta1 ** 2 - 1
G2 = eps * delta ** (n - 2) * delta2 ** 2 - 1
#: (33) the paper's alpha_1^2, alpha_2^2 (kappa here: alpha_i are depths)
KAPPA1 = delta ** 2 / delta2 ** 2
KAPPA2 = delta ** 2 / delta1 ** 2
k1, k2 = sp.symbols("kappa_1 kappa_2", positive=True)

# -- (36)-(51): classification (derive.classification) --
#: (49)
W1_SQ = (k2 - 1) / (k2 - k1)
W2_SQ = (1 - k1) / (k2 - k1)
#: (21)
LAMBDA_OF_DELTA = 1 / delta
#: (37)
U_FORMULA = lam * L * (I - u * p.T / (lam ** n * eps))
