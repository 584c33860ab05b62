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
# # (17)-(35): non-zero translation, down to the circle and the ellipse
#
# **What this part of the paper does.** It solves the system (14) of
# notebook 02,
#
# $$(I + ab^T)(I + ba^T) = \lambda^2 D, \qquad 1 + a^Tb = \lambda^n\varepsilon,$$
#
# when the translation is not zero ($b \ne 0$). The key observation is
# that the problem is really two-dimensional: on the vectors orthogonal to
# both $a$ and $b$ the left side is the identity, so at least $n-2$ of the
# eigenvalues of $\lambda^2D$ must be 1. That fixes the unknown scale
# $\lambda$ from the singular values of $L$, and confines $a$ and $b$ to a
# plane, where (14) becomes a $2 \times 2$ system (26). The Sherman-Morrison
# formula then makes one unknown a linear function of the other (31), and
# what remains is the intersection of a circle and an ellipse (35), which
# has (generically) four points. Notebook 05 decodes them into motions.
#
# Each entry below is registered in `derive/translation.py` or
# `derive/errata.py` and checked as the notebook executes. Most checks are
# symbolic in the scalar symbols $\delta, \delta_1, \delta_2$ and a symbolic
# $n$, or in the rank-one algebra, so they hold for every $n$; a few
# confirm the same on 60-digit data.

# %%
from snmotion.derive import views

section = views.Section("17-35")
show = section.show


# %% [markdown]
# ## (17): fixing the scale
#
# Two views never give the size of the scene: if
# $(\alpha_i, \beta_i, U, t, p)$ solves (1), so does
# $(k\alpha_i, k\beta_i, U, kt, p/k)$ for every $k > 0$. So with $t \ne 0$
# one may take $|t| = 1$, and since $b = VU^Tt$ with $V$, $U$ orthogonal,
# that is $|b| = 1$ (17).

# %%
show("claim_scale_invariance", "eq_17")

# %% [markdown]
# ## (18)-(22): the eigenvalue 1, and what $\lambda$ is
#
# For any $c$ orthogonal to both $a$ and $b$,
# $(I + ab^T)(I + ba^T)c = c$, so by (14)
#
# $$\lambda^2 Dc = c. \tag{18}$$
#
# These $c$ form a space of dimension at least $n-2$, so at least $n-2$ of
# the eigenvalues $\lambda^2\delta_k^2$ equal 1. Renumbering,
# $\lambda^2D = \operatorname{diag}(\lambda^2\delta_1^2, \lambda^2\delta_2^2, 1, \dots, 1)$
# (19), i.e. $\delta_3 = \dots = \delta_n = \delta = 1/\lambda$ (21) with
# $\delta > 0$; and $\det D = (\det L)^2 = 1$ (20) gives
# $\delta_1\delta_2 = \delta^{2-n}$ (22).
#
# **Where the paper is silent.** It never says *which* $n-2$ singular
# values are the equal ones, and for $n = 3$ (one of three) the choice
# matters. The project proves it must be the middle ones: for $z \perp a$,
# $z^T\big((I + ab^T)(I + ba^T) - I\big)z = 2(a^Tz)(b^Tz) + |b|^2(a^Tz)^2 = 0$, so
# the symmetric form $\lambda^2D - I$ vanishes on a hyperplane, and such a
# form has at most one positive and at most one negative eigenvalue. Hence
#
# $$\delta = \sigma_2 = \dots = \sigma_{n-1}, \qquad \delta_1 = \sigma_1 \le \delta \le \delta_2 = \sigma_n,$$
#
# with $\sigma_1 \le \dots \le \sigma_n$ the singular values of $L$. The
# erratum's check shows that for $n = 3$ taking the smallest or the largest
# singular value as $\delta$ loses a solution that exists.
#
# This also settles the scale the paper called "known" at (11): before
# (14) is solved nothing fixes $\lambda$, and now $\lambda = 1/\delta$, read
# off the data.

# %%
show("eq_18", "claim_p_perp_isotropic", "eq_19", "erratum_19_which_delta", "eq_20", "eq_21", "eq_22",
     "claim_11_lambda_unknown")

# %% [markdown]
# **A consequence for $n > 3$.** (19) asks $n-2$ singular values of $L$ to
# be equal. For $n = 3$ that is one value equal to itself, always true; for
# $n > 3$ it is a condition on the data (the data of a real motion satisfy
# it; data in general do not). So, as the paper remarks, for $n > 3$ problem
# (1) has no solution in the generic case. The check: a repeated eigenvalue
# means a zero discriminant of the characteristic polynomial of $L^TL$,
# which is not identically zero (exact rational witness), so solvable data
# have measure zero.

# %%
show("claim_n_gt_3_not_generic")

# %% [markdown]
# ## (23)-(26): the problem is two-dimensional
#
# In the eigenbasis renumbered as in (19), $a$ and $b$ have no component
# along the eigenvectors of the eigenvalue 1 (when $a, b$ are independent
# they span exactly the plane of the other two; in the special cases they
# lie on a line in it, or, in case III, every basis will do). So
#
# $$a = (a_1, a_2, 0, \dots, 0)^T, \quad b = (b_1, b_2, 0, \dots, 0)^T \tag{23}$$
#
# and with $v = (a_1, a_2)^T$, $w = (b_1, b_2)^T$,
# $\tilde D = \operatorname{diag}(\delta_1^2, \delta_2^2)/\delta^2$ (24) and
# $\lambda = 1/\delta$, the system (14) with (17) is exactly
#
# $$(I + vw^T)(I + wv^T) = \tilde D, \qquad 1 + v^Tw = \varepsilon\delta^{-n}, \qquad |w| = 1. \tag{26}$$

# %%
show("claim_19_two_dimensional", "eq_23", "eq_24", "eq_25", "eq_26")

# %% [markdown]
# ## (27)-(31): $v$ as a linear function of $w$
#
# The Sherman-Morrison formula inverts a rank-one perturbation of $I$:
#
# $$(I + vw^T)^{-1} = I - \frac{vw^T}{1 + v^Tw} = I - \varepsilon\delta^n vw^T, \tag{27, 28}$$
#
# the second form by (26)(ii) (and $1/\varepsilon = \varepsilon$); the inverse
# always exists because $1 + v^Tw = \varepsilon\delta^{-n} \ne 0$. Multiply
# (26)(i) on the left by $w^T(I + vw^T)^{-1}$. The left side becomes
# $w^T(I + wv^T) = w^T + v^T$ (as $w^Tw = 1$); the right side is
# $(w^T - \varepsilon\delta^n (w^Tv)w^T)\tilde D = \varepsilon\delta^n w^T\tilde D$,
# because $1 - \varepsilon\delta^n(\varepsilon\delta^{-n} - 1) = \varepsilon\delta^n$.
# Transposing (29), (30):
#
# $$v = (\varepsilon\delta^n\tilde D - I)\,w. \tag{31}$$
#
# A misprint: the paper says to multiply by $w^T(I - vw^T)^{-1}$; the factor
# that gives (29) is $w^T(I + vw^T)^{-1}$, as the exact-rational check shows.

# %%
show("eq_27", "eq_28", "eq_29", "erratum_29_inverse", "eq_30", "eq_31")

# %% [markdown]
# ## (32)-(35): a circle and an ellipse
#
# Put (31) into (26)(ii): $1 + v^Tw = \varepsilon\delta^n\,w^T\tilde Dw$ must equal
# $\varepsilon\delta^{-n}$, that is $\delta^{2n}w^T\tilde Dw = 1$ (32). With
#
# $$\kappa_1 = \delta^{2n-2}\delta_1^2 = \frac{\delta^2}{\delta_2^2}, \qquad
#   \kappa_2 = \delta^{2n-2}\delta_2^2 = \frac{\delta^2}{\delta_1^2} \tag{33}$$
#
# (the second forms by (22)), and $|w| = 1$, the unknown $w$ must lie on
#
# $$\kappa_1 w_1^2 + \kappa_2 w_2^2 = 1, \qquad w_1^2 + w_2^2 = 1. \tag{35}$$
#
# The paper calls $\kappa_1, \kappa_2$ "$\alpha_1^2, \alpha_2^2$", reusing the
# letter of the depths of (1) (`erratum_33_alpha_two_meanings`, notebook
# 05); the project writes $\kappa$. Since $\delta_1 \le \delta \le \delta_2$,
# $\kappa_1 \le 1 \le \kappa_2$: the ellipse has semi-axis
# $1/\sqrt{\kappa_1} \ge 1$ along $w_1$ and $1/\sqrt{\kappa_2} \le 1$ along
# $w_2$, so it crosses the unit circle, in four points symmetric under
# $w_k \to -w_k$ when both inequalities are strict.
#
# The paper then works with the points of (35) as if each gave a solution
# of (26). That converse is true but needs proof, and (22): it is
# registered as `claim_35_converse` and checked symbolically for every $n$
# and both $\varepsilon$.

# %%
show("eq_32", "eq_33", "eq_34", "eq_35", "claim_35_converse")

# %% [markdown]
# ## The worked example, continued
#
# The scene of notebooks 01 and 02 ($n = 3$, generic, seed 0). From the
# data alone: $\delta$ is the middle singular value, $\lambda = 1/\delta$,
# and $\kappa_1, \kappa_2$ of (33). The true $w = (b_1, b_2)$, taken from the
# ground truth in the renumbered eigenbasis, lies on both curves, and the
# true $v$ is $(\varepsilon\delta^n\tilde D - I)w$, with the registered
# expressions of (31) and (35) evaluated at 60 digits. (The figures label
# $\kappa_1, \kappa_2$ with the paper's names $\alpha_1^2, \alpha_2^2$.)

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import sympy as sp
from mpmath import mp

from snmotion.derive import translation as T
from snmotion.derive.data import instance_data

d = instance_data(3, "generic", 0)
args = (T.delta, T.delta1, T.delta2, T.eps, T.n)
with mp.workdps(60):
    dl, dl1, dl2 = d.sigma[1], d.sigma[0], d.sigma[2]          # middle, smallest, largest
    vals = (dl, dl1, dl2, d.eps, 3)
    k1, k2 = (sp.lambdify(args, e, "mpmath")(*vals) for e in (T.KAPPA1, T.KAPPA2))
    w = (d.b[0], d.b[2])                                           # b in the renumbered eigenbasis
    v = (d.a[0], d.a[2])
    circle = sp.lambdify((T.w1, T.w2), T.CIRCLE, "mpmath")(*w)
    ellipse = sp.lambdify((T.k1, T.k2, T.w1, T.w2), T.ELLIPSE, "mpmath")(k1, k2, *w)
    v31 = [sp.lambdify(args + (T.w1, T.w2), c, "mpmath")(*vals, *w) for c in T.V_OF_W]
print("delta =", mp.nstr(dl, 10), "  1/lambda =", mp.nstr(1 / d.lam, 10))
print("delta_1, delta_2 =", mp.nstr(dl1, 8), mp.nstr(dl2, 8), "  delta_1 delta_2 delta =", mp.nstr(dl1 * dl2 * dl, 10))
print("kappa_1, kappa_2 =", mp.nstr(k1, 8), mp.nstr(k2, 8))
print("true w =", [mp.nstr(c, 8) for c in w], "  circle:", mp.nstr(circle, 3), "  ellipse:", mp.nstr(ellipse, 3))
print("true v =", [mp.nstr(c, 8) for c in v], "  (31):", [mp.nstr(c, 8) for c in v31])

g = views.circle_ellipse(d.X, d.Y)
fig, ax = plt.subplots(figsize=(4.2, 3.6))
views.plot_circle_ellipse(ax, g)
ax.plot(float(w[0]), float(w[1]), "*", ms=14, mfc="none", mec="tab:red", label="the true $w$")
ax.legend(fontsize=7, loc="lower left")
plt.show()

# %% [markdown]
# The four intersections are the candidates for $w$; filled points are
# those whose motion passes the sign check on every point (notebook 05).
# Here two pass, and the true $w$ is one of them.
#
# ## Towards the boundary with case I
#
# The same picture on scenes whose translation turns towards the plane's
# normal. When $t$ is along the normal, $a$ and $b$ lie on one eigenvector
# and the ellipse only touches the circle: at $w = (\pm 1, 0)$ in case I
# ($\kappa_1 = 1$), at $(0, \pm 1)$ in case II ($\kappa_2 = 1$). These
# scenes approach case I.

# %%
from snmotion.verify import instances

fig, axes = plt.subplots(1, 4, figsize=(13, 3.4))
for ax, angle in zip(axes, ("0.8", "0.3", "0.1", "1e-40")):
    inst = instances.make(3, "near_normal", 0, angle=angle)
    g = views.circle_ellipse(inst.x, inst.y)
    views.plot_circle_ellipse(ax, g, f"angle to normal {angle}: case {g['case']}")
axes[0].legend(fontsize=7, loc="lower left")
plt.tight_layout()
plt.show()

# %% [markdown]
# Filled points are candidates that survive the sign check on every point
# (`erratum_40_all_points`). As the angle shrinks, $\kappa_1$ tends to 1:
# the ellipse touches the circle and the four points merge into the two of
# case I.

# %%
section.rest()
