"""The map entry point (decompose a given L) as IR statements, for the ports.

snm_decompose_n<n> takes a map L and m >= 1 points.  Its loops over the m
points (finiteness, the sign of L from the y_i, the depth checks (40) and
(1) of each candidate, the cone of (16) for a family) are runtime in each
port's template; the straight-line part between them is this program, for
each n:

* inputs: A = s L 2^-e (row-major, largest entry in [1/2, 1), the sign s
  from the y_i, which the runtime has found) and x_0 (scaled exactly, as the
  runtime loads a point), whose side of the plane keeps one candidate of
  each pair (40);
* A non-singular by a scale-free margin: its Hadamard ratio
  h = |det A| / prod_c |a_c| above SNM_TOL_GP, else the status singular_map;
  cond = 8 / h and the tolerances from it (as snm_decompose_n<n>);
* eps = sgn det A; L0 = A 2^-k exactly with |det L0| in [1, 2^n), scale =
  |det A|^(-1/n) 2^k; (15) the SVD of L0 (n = 3: codegen.complete's start,
  one-shot sweep and Jacobi sweeps; n >= 4: codegen.solve_general's sweeps);
* decide (codegen.complete.decide): (16), (48) the family mask, (19) (n >= 4:
  its statuses), (21)-(51) the case and the two kept candidates (u_j, p_j)
  where cv<j> holds;
* (37) the motion (U_j, t_j) of each candidate; the error base of
  codegen.condition (cond DBL_EPSILON for a family), which the runtime
  multiplies by the depth factor of each accepted solution.

The C's snm_decompose_n<n> goes on where |det A| is subnormal (possible only
for maps whose singular values differ by some 300 orders of magnitude); the
ports refuse such a map as singular_map.  The side of x_0 is read from x_0
scaled exactly (the C reads x_0 as given: the same sign but where its
products overflow or underflow).  Results read by the runtime:
``results(n)`` (and the result fields L, sigma, eps, kase, family, cond,
tol_eq, tol_kappa, written as Outs).
"""
from __future__ import annotations

from . import complete, solve_general as sg, solve_n3 as s3
from .candidates import motion
from .condition import error_statements
from .ir import Comment, Exit, Let, Out, Program


def _sum(terms):
    return " + ".join(terms)


#: the statuses the program ends in (the label is the status's name)
LABELS = {"singular_map": "leave"}
LABELS_GENERAL = dict(LABELS, no_real_intersection="leave", multiplicity_fails="leave")


def results(n: int) -> list:
    """the names the runtime reads after the program: fam (a family: the
    runtime finds the member), cv0, cv1 (candidate j exists), tol_res, eb
    (the error base), U<j>_k, t<j>_r, p<j>_r of each candidate"""
    out = ["fam", "cv0", "cv1", "tol_res", "eb"]
    for j in range(2):
        out += [f"U{j}_{k}" for k in range(n * n)] + [f"t{j}_{r}" for r in range(n)] + \
            [f"p{j}_{r}" for r in range(n)]
    return out


def _front(n):
    """h, det, cond and the tolerances; L0 = A 2^-k and scale.  The test of
    A and its tolerances are solve_n3.map_front's (the C's n = 3 map entry):
    for n = 3 all of it, for n >= 4 what follows its det, with det from the
    LU of the template's lu_solve."""
    front = [Exit(st.cond, "singular_map") if isinstance(st, Exit) else st for st in s3.map_front().body]
    after_det = next(k for k, st in enumerate(front) if isinstance(st, Let) and st.name == "det") + 1
    if n == 3:
        b = front
    else:
        A = lambda r, c: f"Am{r * n + c}"
        b = [Comment("the columns' lengths; the map non-singular by a scale-free margin (Hadamard ratio h)")]
        b += [Let(f"nc{c}", _sum(f"{A(r, c)} * {A(r, c)}" for r in range(n))) for c in range(n)]
        b += [Let("prod", " * ".join(f"sqrt(nc{c})" for c in range(n))),
              Exit("~(prod > 0.0) | ~(prod < HUGE_VAL)", "singular_map"),
              Comment("det A by the LU of the template's lu_solve (partial pivoting)")]
        _, det, zero = sg._lu("lm", n, [[A(r, c) for c in range(n)] for r in range(n)], [[] for _ in range(n)], b)
        b += [Exit(zero, "singular_map"), Let("det", det)] + front[after_det:]
    b += [Comment("|det A| subnormal: refused (the C goes on with pow)"),
          Exit(f"~(fabs(det) >= {sg.NORMAL_LO})", "singular_map"),
          Out("cond", "cond"), Out("tol_eq", "tol_eq"), Out("tol_kappa", "tol_kappa"),
          Comment("eps = sgn det(s L) (the sign rule is in A)"),
          Let("ev", "sel(det > 0.0, 1.0, -1.0)"), Out("eps", "sel(det > 0.0, 1, -1)")]
    if n == 3:
        b += [Comment("L0 = A 2^-k exactly with |det L0| in [1, 8); scale = |det A|^(-1/3) 2^k"),
              Let("adet", "fabs(det)"), Let("pk", "pow2_third(adet)"),
              Let("ip", "pow2_third_inv(adet)"), Let("scale", "rcbrt(adet) * ip")]
        b += [Let(f"L0_{k}", f"Am{k} * pk") for k in range(n * n)]
    else:
        b += [Comment("L0 = A 2^-k exactly with |det L0| in [1, 2^n); scale = |det L0|^(-1/n)"),
              Let("zf", "det_shift(det)"), Let("scale", "det_scale(det)")]
        b += [Let(f"L0_{k}", f"Am{k} * zf") for k in range(n * n)]
    return b


def program(n: int) -> Program:
    """The map entry's straight-line part for n (see the module's docstring)."""
    x0 = (lambda r: s3.X(0, r)) if n == 3 else (lambda r: complete._xs(n)(0, r))
    inputs = {f"Am{k}": ("A", k) for k in range(n * n)}
    inputs.update({x0(r): ("x0", r) for r in range(n)})
    body = _front(n) + (complete.svd() if n == 3 else sg.svd(n)) + complete.decide(n)
    for j in range(2):
        body.append(Comment(f"(37): the motion of candidate {j}"))
        body += motion(j, n)
    body += [Let("w1c", "sel(c1, 1.0, sel(c2, 0.0, w1))"), Let("w2c", "sel(c1, 0.0, sel(c2, 1.0, w2))")]
    err, _ = error_statements(n, [f"sigma{k}" for k in range(n)], "w1c", "w2c", "sc6", "sc7",
                              "sigma1" if n == 3 else "delta", [])
    body += err
    body += [Let("eb", "sel(fam, er_rho, er_E)"),
             Out("kase", "sel(fam, sel(ev > 0.0, SNM_CASE_PURE_ROTATION, SNM_CASE_III), "
                         "sel(c1, SNM_CASE_I, sel(c2, SNM_CASE_II, SNM_CASE_VI)))"),
             Out("family", "sel(fam, 1, 0)")]
    return Program(f"map_n{n}", inputs, body, LABELS if n == 3 else LABELS_GENERAL, resume=results(n))
