# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # (1)-(3): the problem, the projective map and the lemma
#
# **What this part of the paper does.** Svensson & Naeve set out to recover
# the motion of a plane, and the plane itself, from two images of four of
# its points. They work in $\mathbb{R}^n$ throughout, because the argument
# is no harder there: a hyperplane (dimension $n-1$) not through the eye,
# $n+1$ of its points, two views. For $n = 3$ this is the decomposition of
# a calibrated planar homography. This first part states the problem as
# equations (1), recalls that $n+1$ matched directions fix a linear map up to
# scale (2), and proves the key lemma (3): the unknown motion and the
# unknown plane act on the observed points like a multiple of that known
# map. The lemma turns a nonlinear problem, with unknown depths at every
# point, into linear algebra on one matrix; the rest of the paper builds on
# it.
#
# **How to read the checks.** Every equation, claim, case and erratum of the
# paper is a registered entry of the project (`derive/`), with an id such as
# `eq_2` or `lemma_3`, its statement typeset from SymPy, the entries it is
# derived from, and a check that runs as the notebook executes and reports
# `pass` with its evidence. The method says what kind of proof the check
# is:

# %%
from IPython.display import Markdown, display

from snmotion.derive import views
from snmotion.derive.registry import METHODS

display(Markdown("\n".join(f"* **{m}**: {why}" for m, why in METHODS.items())))

section = views.Section("1-3")
show = section.show


# %% [markdown]
# A symbolic check is a proof (for every $n$ at once when it says
# "general n"); the numeric methods are second witnesses, or, for the few
# entries that are definitions or the cited theorem (2), the only check,
# and then the entry says why.
#
# ## Problem (1)
#
# The eye is at the origin. It sees $n+1$ points of a hyperplane $\pi_x$
# that does not contain the origin, but only their *directions*
# $x_i \in \mathbb{R}^n$: the point itself is $\alpha_i x_i$ for an unknown
# depth $\alpha_i > 0$. The hyperplane is then moved by a rigid motion to
# $\pi_y$, and the same points are seen in the directions $y_i$, at unknown
# depths $\beta_i > 0$. Every motion is a rotation $U$ about the origin
# followed by a translation $t$, and a hyperplane not through the origin
# has an equation $p^T z = 1$. So the paper asks, given the $x_i, y_i$
# with any $n$ of the $x_i$ (and any $n$ of the $y_i$) spanning
# $\mathbb{R}^n$ ("general position"), for all
# $\alpha_i, \beta_i > 0$, $U$ orthogonal with $\det U = 1$, $t$ and $p$ with
#
# $$\text{(i)}\quad U\alpha_i x_i + t = \beta_i y_i, \qquad
#   \text{(ii)}\quad p^T(\alpha_i x_i) = 1, \qquad i = 1, \dots, n+1.$$
#
# Nothing says the data come from a real motion: (1) may have no
# solution, and finding out when is part of the answer. The scale is never
# recoverable (multiplying the depths and $t$ by some $k > 0$ and dividing
# $p$ by it gives another solution; see `claim_scale_invariance` in
# notebook 04).
#
# The check of `eq_1` confirms that the seeded scenes every numeric check
# uses are instances of (1). Two statements the paper makes in passing are
# registered as claims: its "isometry" may be taken proper ($\det U = 1$)
# without losing any motion of the plane, because an improper isometry
# agrees on $\pi_x$ with a proper one (compose with the reflection in
# $\pi_x$); and the new points are in general position when the old ones
# are, because the determinant of any $n$ of the $\beta_j y_j$ is
# $\det(U + tp^T) = 1 + p^Tu$ times that of the $\alpha_j x_j$, and
# $1 + p^Tu \ne 0$ exactly because $\pi_y$ does not contain the eye.

# %%
show("eq_1", "claim_isometry_proper", "claim_general_position_preserved")

# %% [markdown]
# **Where the paper overstates.** Its introduction says the method removes
# the restriction of earlier work that every point be in front of the
# image plane. That holds only if the data are *oriented* rays: $x_i$ must
# point from the eye to the point. A pinhole camera gives an image point
# $(u, v, 1)$, which is the ray only up to sign; for a point behind the
# camera the representative must be negated. With the unoriented
# representatives the sign test (5) fails or the true motion is lost,
# although a rigid motion exists. The erratum's check runs scenes with one
# point behind a camera, written both ways.

# %%
show("erratum_rays_oriented")

# %% [markdown]
# ## (2): the projective map of the matched directions
#
# By the fundamental theorem of projective geometry, $n+1$ directions in
# general position and their $n+1$ images determine a linear map up to
# scale: there is a non-singular $L$ with $L x_i \in [y_i]$ (the line
# through $y_i$) for every $i$, unique up to a factor, and the paper fixes
# it as the pair $\pm L$ with $|\det L| = 1$. A count shows why $n+1$ is
# the right number: each match $L x_i \parallel y_i$ is $n-1$ equations,
# $(n+1)(n-1) = n^2 - 1$ in all, the number of entries of $L$ less one for
# the scale. Fewer points leave $L$ undetermined; more overdetermine it.
#
# The map is explicit. Write $X = (x_1 \dots x_n)$, $Y = (y_1 \dots y_n)$
# and expand the last direction in the others, $x_{n+1} = Xc$,
# $y_{n+1} = Yd$ (general position makes every $c_j, d_j \ne 0$). Then
#
# $$L = \mu\, Y \operatorname{diag}(d_j/c_j)\, X^{-1}$$
#
# sends $x_j$ to $\mu (d_j/c_j) y_j$ and $x_{n+1} = Xc$ to $\mu Yd = \mu
# y_{n+1}$. The paper cites the theorem rather than proving it; its check is
# exact: on random rational data for $n = 3..6$ the linear system
# $Lx_i = \mu_i y_i$ has a one-dimensional null space with $n+1$ points,
# spanned by the formula above, a larger one with $n$ points and none with
# $n+2$.

# %%
show("eq_2")

# %% [markdown]
# ## The lemma (3)
#
# The lemma links the unknowns to the known $L$: if
# $\alpha_i, \beta_i, U, t, p$ solve (1), there is a unique $\lambda$ with
#
# $$\lambda L \alpha_i x_i = \beta_i y_i, \qquad i = 1, \dots, n+1.$$
#
# The idea fits in one line. Because every point lies on $\pi_x$,
# $p^T\alpha_i x_i = 1$, so the translation can be written
# $t = t\,p^T\alpha_i x_i$, and (1)(i) becomes *linear* in the point:
#
# $$\beta_i y_i = U\alpha_i x_i + t\,p^T \alpha_i x_i = (U + tp^T)\,\alpha_i x_i .$$
#
# The matrix $M = U + tp^T$ (for $n = 3$, the Euclidean homography of the
# plane) maps every $x_i$ into $[y_i]$; by the uniqueness in (2) it is a
# multiple of $L$. The paper defers the proof to an appendix that is not
# part of its text, so the project gives one, in four checked steps:
#
# 1. $(U + tp^T)\alpha_i x_i = \beta_i y_i$, the computation above;
# 2. $\det(U + tp^T) = \det U \det(I + up^T) = 1 + p^Tu$ with $u = U^Tt$
#    (the determinant lemma (12), proved in notebook 02);
# 3. $M$ is non-singular: if $\det M = 0$, every $n$ of the $y_i$ would be
#    dependent, against the general position in (1);
# 4. so $M = \lambda L$ by (2), with $\lambda$ unique because $Lx_1 \ne 0$;
#    writing $Lx_i = \mu_i y_i$, $\lambda \mu_i \alpha_i = \beta_i$, so
#    $\lambda > 0$ when the sign of $L$ is the one with every $\mu_i > 0$
#    (the sign rule of `erratum_7_sign_of_L`, notebook 02).

# %%
show("lemma_3")

# %% [markdown]
# The four steps on their own, each with its method:

# %%
from snmotion.derive.projective import LEMMA_STEPS

for step in LEMMA_STEPS:
    display(Markdown(f"* {step.__doc__.strip()}\n\n  -> {step()}"))

# %% [markdown]
# ## A worked example, n = 3
#
# A seeded generic scene (the same one notebooks 02, 04 and 05 follow):
# four points of a plane seen from two positions of the eye. The library
# computes the signs $\varepsilon_i$ of (4) and the map $L$ of (2) from the
# directions alone; the ground truth of the scene then shows the lemma at
# work: $U + tp^T$ is a positive multiple $\lambda$ of $L$, and
# $\lambda L\alpha_i x_i = \beta_i y_i$.

# %%
from mpmath import mp

from snmotion.derive.projective import epsilon_i, projective_map
from snmotion.verify import instances

ex = instances.make(3, "generic", 0)
X, Y, truth = ex.x, ex.y, ex.truth
with mp.workdps(60):
    L = projective_map(X, Y)
    M = truth.U + truth.t * truth.p.T
    lam = M[0, 0] / L[0, 0]
    Lx = [L * X[:, i] for i in range(4)]
    res_M = max(abs(v) for v in (M - lam * L))
    res_3 = [max(abs(v) for v in (lam * Lx[i] * truth.alpha[i] - Y[:, i] * truth.beta[i])) for i in range(4)]
print("directions x_i (columns):\n", mp.nstr(X, 5))
print("directions y_i (columns):\n", mp.nstr(Y, 5))
print("eps_i of (4):", epsilon_i(X, Y))
print("L of (2):\n", mp.nstr(L, 6), "\ndet L =", mp.nstr(mp.det(L), 6))
print("L x_i / y_i, componentwise (each row one i: a constant ratio mu_i > 0):")
for i in range(4):
    print("  ", [mp.nstr(Lx[i][r] / Y[r, i], 8) for r in range(3)])

# %%
print("lambda = (U + t p^T) / L =", mp.nstr(lam, 10))
print("max |U + t p^T - lambda L| =", mp.nstr(res_M, 3), "(at 60 digits)")
for i in range(4):
    print(f"point {i + 1}: alpha = {mp.nstr(truth.alpha[i], 6)}, beta = {mp.nstr(truth.beta[i], 6)}, "
          f"|lambda L alpha x - beta y| = {mp.nstr(res_3[i], 3)}")

# %% [markdown]
# The reference solver (`snmotion.verify.solve`) starts from the same two
# quantities. Here on a scene where the plane is seen from opposite sides
# before and after the motion ($\varepsilon = -1$); its $\lambda$ is the
# lemma's, which the later sections determine from the data as
# $1/\delta$ (notebook 04).

# %%
from snmotion.verify import solve

inst = instances.make(3, "eps_minus", 0)
res = solve(inst.x, inst.y)
print("case", res.case, "eps", res.eps, "lambda", res.lam, "solutions", len(res.solutions))

# %%
section.rest()
