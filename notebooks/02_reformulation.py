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
# # (4)-(15): reformulating the problem
#
# **What this part of the paper does.** The lemma (3) gave
# $\lambda L = U + tp^T$: the known map $L$ of (2), up to an unknown factor,
# equals a rotation plus a rank-one matrix built from the unknown
# translation and plane. This section removes the rotation and reduces
# everything else to a diagonal form, ending with the system (14) for two
# unknown vectors $a, b \in \mathbb{R}^n$:
#
# $$(I + ab^T)(I + ba^T) = \lambda^2 D, \qquad 1 + a^Tb = \lambda^n\varepsilon,$$
#
# where $D$ (the squared singular values of $L$) and $\varepsilon = \pm 1$
# come from the data. On the way it gets a test the data must pass before
# any solution can exist (5), and it fixes the sign of $L$ (7). Every
# solution of (1) gives a solution of (14); which solutions of (14) come
# back to solutions of (1) is settled later, case by case (notebook 05).
#
# Each entry below is a registered entry of `derive/reformulation.py` or
# `derive/errata.py`; its check runs as the notebook executes (the methods
# are listed in notebook 01).

# %%
from snmotion.derive import views

section = views.Section("4-15")
show = section.show


# %% [markdown]
# ## (4)-(6): a sign the data must show
#
# Write $X_{\hat i}$ for the $n \times n$ matrix of the directions
# $x_1, \dots, x_{n+1}$ without $x_i$, and likewise $Y_{\hat i}$, and let
#
# $$\varepsilon_i = \operatorname{sgn}\left(\det X_{\hat i}\,\det Y_{\hat i}\right).$$
#
# If (1) has a solution, the lemma gives $\beta_j y_j = \lambda L\,\alpha_j x_j$
# for every $j$; taking the $n$ columns $j \ne i$ together,
# $\det Y_{\hat i}\prod_{j\ne i}\beta_j = \det(\lambda L)\,\det X_{\hat i}\prod_{j\ne i}\alpha_j$.
# The depths are positive, so $\varepsilon_i = \operatorname{sgn}\det(\lambda L)$
# for every $i$: the $n+1$ signs must agree (5), a test on the data alone,
# and their common value $\varepsilon$ is the sign of $\det(\lambda L)$ (6).
# A data set whose signs disagree has no solution. ($\varepsilon = -1$
# happens in real scenes: the eye then sees the plane from opposite sides
# before and after the motion.)
#
# The definition (4) needs no proof; its check is a witness (exact
# rationals) of what makes it useful: with $x_{n+1} = Xc$ and
# $y_{n+1} = Yd$ as in (2), Cramer's rule gives
# $\operatorname{sgn}(d_j/c_j) = \varepsilon_j\varepsilon_{n+1}$, the signs of the
# ratios in the formula for $L$. The checks of (5) and (6) prove the
# determinant identity above for every $n$ with matrix symbols.

# %%
show("eq_4", "eq_5", "eq_6")

# %% [markdown]
# ## (7): which of $\pm L$
#
# (2) fixes $L$ only up to sign, and replacing $L$ by $-L$ replaces the
# lemma's $\lambda$ by $-\lambda$. Since $\lambda \ne 0$, exactly one sign
# has $\lambda > 0$; take it. Then $\lambda^n > 0$, so (6) says
# $\operatorname{sgn}\det L = \varepsilon$, and with $|\det L| = 1$,
# $\det L = \varepsilon$.
#
# **Where the paper is incomplete.** Its rule is: for odd $n$ choose
# $\det L = \varepsilon$ (this does select one sign, since
# $\det(-L) = -\det L$), for even $n$ "choose $\lambda > 0$". But $\lambda$
# is not known at this point, and for even $n$ both $L$ and $-L$ have
# determinant $\varepsilon$. What the rule means on the data follows from
# the lemma: $\lambda L x_i = (\beta_i/\alpha_i) y_i$ with everything
# positive, so the right sign is the one with $L x_i$ a *positive* multiple
# of $y_i$, i.e. $y_i^T L x_i > 0$ for every $i$. That test works for every
# $n$; the project's `projective_map` applies it. (Notebook 05 shows what
# goes wrong with the other sign: `erratum_beta_never_checked`.)

# %%
show("eq_7", "erratum_7_sign_of_L")

# %% [markdown]
# ## (8)-(11): removing the rotation
#
# Write the lemma's matrix with the rotation factored out, with
# $u = U^Tt$ (the translation expressed before the rotation):
#
# $$\lambda L = U + tp^T = U(I + up^T). \tag{8}$$
#
# $U$ is unknown, but it disappears when the equation is multiplied by its
# own transpose, because $U^TU = I$:
#
# $$\lambda^2 L^TL = (I + pu^T)(I + up^T). \tag{9}$$
#
# The left side is known up to $\lambda^2$. Diagonalise it,
# $L^TL = V^TDV$ with $V$ orthogonal and $D = \operatorname{diag}(\delta_1^2, \dots, \delta_n^2)$
# (the $\delta_i$ are the singular values of $L$), and move to the
# eigenbasis, $a = Vp$, $b = Vu$. Then (9) becomes (10) and, after
# multiplying by $V$ and $V^T$,
#
# $$\lambda^2 D = (I + ab^T)(I + ba^T). \tag{11}$$
#
# **Where the paper is loose.** It writes $\delta_i \ne 0$, where the
# argument needs $\delta_i > 0$ (singular values; it uses $\delta > 0$ in
# case III and $\delta = 1/\lambda$ in (21)); with $\delta_i \ne 0$ alone,
# (20) would not give (22). And it calls $\lambda$ "known" at (11), which it
# is not: $\lambda$ is fixed only by solving (14), as $\lambda = 1/\delta$
# for the middle singular value $\delta$ (`claim_11_lambda_unknown`,
# notebook 04). The checks of (8)-(11) are identities in matrix symbols,
# valid for every $n$, using only $U^TU = UU^T = I$ and $V^TV = VV^T = I$.

# %%
show("eq_8", "eq_9", "eq_10", "eq_11", "erratum_15_delta_positive")

# %% [markdown]
# ## (12)-(13): one scalar equation more
#
# (11) is symmetric, so it gives $n(n+1)/2$ equations; the determinant adds
# one that (11) only gives up to sign. The determinant lemma
#
# $$\det(I + ab^T) = 1 + a^Tb \tag{12}$$
#
# is proved here for every $n$ by a block-matrix identity, and again with
# fully symbolic entries for $n = 2..6$. Since
# $\lambda L = U(I + up^T) = UV^T(I + ba^T)V$ and
# $\det(\lambda L) = \lambda^n\det L = \lambda^n\varepsilon$ by (7),
#
# $$\lambda^n\varepsilon = 1 + a^Tb. \tag{13}$$

# %%
show("eq_12", "eq_13")

# %% [markdown]
# ## (14)-(15): the system, and the way back
#
# Every solution of (1) gives, through the substitutions (15), vectors
# $a = Vp$ and $b = Vu$ solving (14), i.e. (11) and (13) together. The
# substitutions are invertible: $p = V^Ta$, $u = V^Tb$, and $U$ and $t$
# follow from (8) (this is (37), notebook 05). The check of (14) compares it
# with (11) and (13) symbolically and confirms it on the ground truth of
# seeded scenes; (15) collects definitions and is confirmed on data.
#
# One solution of (14) is special: $b = 0$. Since $|b| = |u| = |t|$
# ($U$ and $V$ are orthogonal), $b = 0$ exactly when $t = 0$, a pure
# rotation; and $a \ne 0$ always, since $p \ne 0$. Notebook 03 treats
# $b = 0$, notebooks 04 and 05 the rest.

# %%
show("eq_14", "eq_15", "claim_only_trivial_solution_b0")

# %% [markdown]
# ## The worked example, continued
#
# The scene of notebook 01 ($n = 3$, generic, seed 0). From the data:
# $\varepsilon$, the singular values $\delta_i$ of $L$ (ascending) and
# $V$. From the ground truth: $a = Vp$, $b = Vu$ and the lemma's $\lambda$.
# Both equations of (14) hold to the working precision. Note already that
# the middle components of $a$ and $b$ vanish and that $\lambda\delta_2 = 1$
# for the middle singular value: notebook 04 proves that this must be so.

# %%
from mpmath import mp

from snmotion.derive.data import instance_data

d = instance_data(3, "generic", 0)
with mp.workdps(60):
    I3 = mp.eye(3)
    lhs = (I3 + d.a * d.b.T) * (I3 + d.b * d.a.T)
    rhs = mp.diag([s ** 2 for s in d.sigma]) * d.lam ** 2
    r14i = max(abs(v) for v in (lhs - rhs))
    r14ii = abs(1 + (d.a.T * d.b)[0] - d.lam ** 3 * d.eps)
print("eps =", d.eps, "  singular values of L:", [mp.nstr(s, 8) for s in d.sigma])
print("lambda =", mp.nstr(d.lam, 10), "  lambda * delta_2 =", mp.nstr(d.lam * d.sigma[1], 10))
print("a = V p =", [mp.nstr(v, 6) for v in d.a])
print("b = V u =", [mp.nstr(v, 6) for v in d.b], "  |b| =", mp.nstr(mp.norm(d.b), 10))
print("(14)(i):  max |(I + a b^T)(I + b a^T) - lambda^2 D| =", mp.nstr(r14i, 3))
print("(14)(ii): |1 + a^T b - lambda^n eps| =", mp.nstr(r14ii, 3))

# %%
section.rest()
