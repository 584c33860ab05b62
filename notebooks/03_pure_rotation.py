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
# # (16): the case of pure rotation
#
# **What this part of the paper does.** Notebook 02 ended with the system
# (14) for $a = Vp$ and $b = Vu$, where $|b| = |t|$. Its one trivial
# solution is $b = 0$: no translation. The paper treats it first and shows
# that it is recognisable from the data alone: the motion is a pure
# rotation exactly when the map $L$ of (2) is itself a rotation,
#
# $$L^TL = I, \qquad \det L = 1, \tag{16}$$
#
# and then $U = L$ and $t = 0$. Without translation the two views carry no
# depth information, so the plane is left open; the paper says it is
# "completely undetermined", which is not quite right (below).
#
# Each entry below is registered in `derive/pure_rotation.py` or
# `derive/errata.py` and checked as the notebook executes.

# %%
from snmotion.derive import views

section = views.Section("16")
show = section.show


# %% [markdown]
# ## From $b = 0$ to (16)
#
# With $b = 0$, (14) reads $\lambda^2 D = I$ and $1 = \lambda^n\varepsilon$.
# Since $\lambda > 0$ (7), $\lambda^n > 0$, so $\varepsilon = -1$ is impossible:
# $\varepsilon = 1$ and $\lambda = 1$. Then $D = I$, i.e. every singular
# value of $L$ is 1 and $L^TL = V^TDV = I$; $\det L = \varepsilon = 1$;
# $t = Uu = UV^Tb = 0$; and $U = \lambda L(I + up^T)^{-1} = L$.
#
# A misprint: the paper writes the diagonal of $\lambda^2D = I$ as
# $\lambda^2\delta_i = 1$; since $D = \operatorname{diag}(\delta_i^2)$ it is
# $\lambda^2\delta_i^2 = 1$. The conclusion $D = I$ is unchanged.

# %%
show("eq_16", "erratum_16_lambda_delta_squared")

# %% [markdown]
# ## The converse, which the paper asserts
#
# The paper says that conversely $L^TL = I$, $\det L = 1$ "follows from
# (15)" to give $t = 0$. That needs an argument: (14) might have other
# solutions with $b \ne 0$. The project proves it, for every $n \ge 3$, in
# the rank-one algebra: with $D = I$, take $c \perp a, b$ (possible since
# $n \ge 3$); by (18) (notebook 04) $\lambda^2 c = c$, so $\lambda = 1$. If
# $a, b$ were independent, a vector $z$ with $b^Tz = 0$, $a^Tz = 1$ gives
# $(I + ab^T)(I + ba^T)z - z = b + |b|^2a \ne 0$, against (14). So $a = kb$,
# and $(I + kbb^T)^2 = I$ forces $k|b|^2 = -2$, whence
# $1 + a^Tb = -1 \ne 1 = \lambda^n\varepsilon$. (The excluded configuration,
# $a = kb$ with $k|b|^2 = -2$, is the one of case III, $a = -2b$ with
# $|b| = 1$, which has $\varepsilon = -1$ and $\det L = -1$; notebook 05.)

# %%
show("claim_16_converse")

# %% [markdown]
# ## The plane: not free, a cone
#
# With $t = 0$, (1)(i) is $U\alpha_i x_i = \beta_i y_i$, satisfied by
# $U = L$ with $\beta_i = \alpha_i\mu_i$ whatever the depths; the plane
# enters only through (1)(ii), $\alpha_i = 1/p^Tx_i$. The paper concludes
# that $p$ "is completely undetermined" and the plane "could be anywhere".
# But the depths must be positive: $p$ ranges over the open cone
#
# $$\{p : p^Tx_i > 0,\ i = 1, \dots, n+1\},$$
#
# so $-p$ is never a solution when $p$ is, and the cone is *empty* when the
# $x_i$ positively span $\mathbb{R}^n$ (the origin inside the convex hull of
# the directions): then no plane cuts all $n+1$ rays in front of the eye,
# and the data, although they pass (16), have no solution at all. The
# erratum's check tries both $p$ and $-p$ on pure-rotation scenes, and
# positively spanning directions, for $n = 3..6$.

# %%
show("erratum_16_p_cone")

# %% [markdown]
# ## The reference solver on such data
#
# The reference solver reports a pure rotation as a *family* of solutions,
# parametrised by $p$ in the cone. On a seeded scene: a member for a
# rescaled true $p$ (the depths scale with it), the refusal of $-p$, and
# data with positively spanning directions, which pass (16) but leave the
# family empty.

# %%
from snmotion.verify import FamilyError, instances, solve

inst = instances.make(3, "pure_rotation", 0)
fam = solve(inst.x, inst.y).family
print(fam.description)
m = fam.member(inst.truth.p * 3)
print("member with p = 3 p_truth: alpha =", [float(a) for a in m.alpha])
try:
    fam.member(-inst.truth.p)
except FamilyError as e:
    print("p = -p_truth:", e)
empty = instances.make(3, "no_positive_depths_pure_rotation", 0)
r = solve(empty.x, empty.y)
print("positively spanning x_i:", r.case, r.reason, "-", r.detail)

# %%
section.rest()
