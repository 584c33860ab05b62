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
# # (36)-(51): classifying the solutions
#
# **What this part of the paper does.** Notebook 04 reduced a motion with
# translation to the points $w$ of the circle and the ellipse (35),
#
# $$\kappa_1 w_1^2 + \kappa_2 w_2^2 = 1, \qquad w_1^2 + w_2^2 = 1,$$
#
# with $\kappa_1, \kappa_2$ of (33) known from the singular values of $L$.
# This last part goes back: it turns each point into a candidate motion
# $(U, t)$ and plane $p$ (36)-(37), sorts the data into six cases by where
# $\kappa_1$ and $\kappa_2$ lie relative to 1, solves each case, and uses
# the positivity of the depths to discard candidates (40). Its conclusion
# is "two solutions in the general case"; the project finds one or two.
#
# This section of the paper has the most errata; each is registered (in
# `derive/errata.py`, next to the entries of `derive/classification.py`)
# and shown below where it arises, with a check that refutes the printed
# form and confirms the corrected one.

# %%
from snmotion.derive import views

section = views.Section("36-51")
show = section.show


# %% [markdown]
# ## (36)-(37): from $(a, b)$ back to the motion
#
# Undo the substitutions (15): $p = V^Ta$, $u = V^Tb$, and from (8)
# $U = \lambda L(I + up^T)^{-1}$. Sherman-Morrison and (13),
# $1 + p^Tu = 1 + a^Tb = \lambda^n\varepsilon$, make the inverse explicit:
#
# $$p = V^Ta, \quad u = V^Tb, \quad U = \lambda L\left(I - \frac{up^T}{\lambda^n\varepsilon}\right), \quad t = Uu. \tag{37}$$
#
# **Which of these solve (1)?** The paper decides it case by case. The
# project proves once, for every $n$, the exact criterion the solver uses
# (`claim_37_converse`): a solution $(a, b)$ of (14) gives through (37) a
# solution of (1) if and only if $p^Tx_i > 0$ for every $i$. Everything else
# is then automatic: $U^TU = I$ follows from (14)(i), $\det U = 1$ from
# (14)(ii), $\alpha_i = 1/p^Tx_i$ satisfies (1)(ii), and (1)(i) holds with
# $\beta_i = \lambda\alpha_i\mu_i$, positive because $Lx_i = \mu_i y_i$ with
# $\mu_i > 0$ (the sign rule of notebook 02).

# %%
show("eq_36", "eq_37", "claim_37_converse")

# %% [markdown]
# ## The six cases, and the order they need
#
# The paper names $\kappa_1, \kappa_2$ "$\alpha_1^2, \alpha_2^2$", though
# $\alpha_i$ are the depths of (1) and the sign check (40) of this very
# section is about the depths; read as depths, the case conditions are
# wrong. The project writes $\kappa$.
#
# The cases are: I $\kappa_1 = 1 \ne \kappa_2$; II $\kappa_1 \ne 1 = \kappa_2$;
# III $\kappa_1 = \kappa_2 = 1$; IV both $> 1$; V both $< 1$; VI
# $\kappa_1 < 1 < \kappa_2$. Two corrections make this a classification.
# Case V is printed with the condition of case VI ($\kappa_1 < 1$,
# $\kappa_2 > 1$), so that as printed V ("no solution") and VI (four
# candidates) claim the same data. And the list is complete only if
# $\delta_1 \le \delta_2$, i.e. $\kappa_1 \le \kappa_2$, which the paper does
# not say: $\kappa_1 > 1 > \kappa_2$ fits no case, yet (35) has four real
# points there. Sorting the singular values ascending gives the order.

# %%
show("erratum_33_alpha_two_meanings", "erratum_case_V_condition", "erratum_cases_need_ordering",
     "claim_cases_disjoint_complete")

# %% [markdown]
# ## Cases I and II: the ellipse touches the circle
#
# $\kappa_1 = 1 \ne \kappa_2$ leaves only $w = \psi(1, 0)$, $\psi = \pm 1$,
# and (31) gives $v = \psi(\varepsilon\delta^{-n} - 1)(1, 0)$, so
#
# $$a = \psi(\varepsilon\delta^{-n} - 1)e_1, \qquad b = \psi e_1. \tag{38}$$
#
# The two signs give $p = V^Ta$ and $-p$ (39), and a solution needs
# $p^Tx_i = 1/\alpha_i > 0$. The paper tests this on $x_1$ alone (40) and
# concludes that (38) in (37) is "the unique solution". Both need
# correcting: the test must hold for every $x_i$ (a candidate can pass on
# $x_1$ and fail on another point), and so case I has *at most* one
# solution, none when the $\psi$ chosen by $x_1$ fails elsewhere. The check
# of `erratum_case_I_unique` builds such data from a case-I scene by
# negating one pair $(x_2, y_2)$: the same pinhole images, the same $L$ and
# case, no solution. Case II is case I with the indices exchanged.

# %%
show("case_I", "eq_38", "eq_39", "eq_40", "erratum_case_I_unique", "case_II")

# %% [markdown]
# ## Case III: a family of mirror motions
#
# $\kappa_1 = \kappa_2 = 1$ makes the ellipse the circle: every unit $w$
# solves (35). Then $\delta_1 = \delta_2 = \delta$ (41), (31) reads
# $v = (\varepsilon\delta^n - 1)w$, and $1 + v^Tw = \varepsilon\delta^n$ must equal
# $\varepsilon\delta^{-n}$, so $\delta = 1$ (42). Hence $a = (\varepsilon - 1)b$
# (43), $p = (\varepsilon - 1)V^Tb$ (44), and $p \ne 0$ forces
# $\varepsilon = -1$ (45): $p = -2u$ with $|u| = 1$. Then
# $\lambda L = UV^T(I - 2bb^T)V$ (46), a rotation times a reflection, so
# $U = \lambda LV^T(I - 2bb^T)V$ (47), and $\lambda = 1$ with $L$ orthogonal,
# $\det L = -1$ (48): an a-priori test on the data. Geometrically, $p = -2u$
# puts the second eye, at $-u$ in the first frame, at the mirror image of
# the first in the plane.
#
# **Two errata.** The paper describes the solutions as a circle,
# $b = (w_1, w_2, 0, \dots, 0)$ with $|w| = 1$. But here $L^TL = I$, so every
# orthogonal $V$ diagonalises it and $b$ can be *any* unit vector: the
# family is the unit sphere of $\mathbb{R}^n$, of dimension $n-1$. And no
# sign check is applied: $p^Tx_i > 0$ means $u^Tx_i < 0$ for every $i$, which
# removes at least half of the sphere and can leave nothing.

# %%
show("eq_41", "eq_42", "eq_43", "eq_44", "eq_45", "eq_46", "eq_47", "eq_48", "case_III",
     "erratum_43_case_III_family", "erratum_case_III_sign_check")

# %% [markdown]
# ## Cases IV and V: no intersection
#
# With both $\kappa_k > 1$ the ellipse lies inside the unit circle, with
# both $< 1$ outside it; (35) has no real point. Solving (35) as linear
# equations in $w_1^2, w_2^2$ gives (49) below, and the checks show that
# $w_1^2w_2^2 < 0$ in both cases. When $\delta$ is the middle singular value
# (notebook 04) $\kappa_1 \le 1 \le \kappa_2$, so these cases never occur for
# $n = 3$; for $n > 3$ they describe data whose $n-2$ equal singular values
# are the largest or the smallest ones, which have no solution.

# %%
show("case_IV", "case_V")

# %% [markdown]
# ## Case VI: four candidates, two pairs
#
# For $\kappa_1 < 1 < \kappa_2$, (35) is linear in $w_1^2, w_2^2$ with the
# solution
#
# $$w_1^2 = \frac{\kappa_2 - 1}{\kappa_2 - \kappa_1}, \qquad w_2^2 = \frac{1 - \kappa_1}{\kappa_2 - \kappa_1}, \tag{49}$$
#
# both in $(0, 1)$: four real points $(\pm w_1, \pm w_2)$, each with its $v$
# from (31). They are the images of one of them under the sign matrices
# $S = \operatorname{diag}(\pm 1, \pm 1)$ (50), which preserve (26) because
# $S\tilde DS = \tilde D$, and, extended by the identity, (14) (51). (The
# paper writes $SDS = D$, with the $n \times n$ matrix $D$ where the
# $2 \times 2$ matrix $\tilde D$ is meant, and reuses for the sign matrices the
# letter $S$ of the motion.)
#
# The four candidates pair up: $S$ and $-S$ give $(p, u)$ and $(-p, -u)$,
# with the same $U$ and opposite $t$. Since $p$ and $-p$ cannot both have
# $p^Tx_1 > 0$, the sign check removes at least one of each pair, and the paper
# concludes: two solutions. But the check must hold on *every* point
# (`erratum_40_all_points`), and the survivor of a pair can fail it
# elsewhere: the count is 1 or 2, depending on where the points lie. The
# choice of the eigenbasis $V$ does not matter here (its sign changes are
# the $S$), only in case III and in the pure rotation.

# %%
show("eq_49", "case_VI", "eq_50", "erratum_50_D_tilde", "eq_51", "claim_pairwise_negations",
     "claim_eigenbasis_choice", "erratum_40_all_points", "erratum_count_two_solutions")

# %% [markdown]
# **The check the paper never makes.** Its chain tests $\alpha_i > 0$ but
# never $\beta_i > 0$. With the sign of $L$ chosen as in notebook 02 that is
# automatic (`claim_37_converse`). With the other sign, which the paper's
# own data rule $\det L = \varepsilon$ also admits for even $n$, the chain
# returns $(-U, -t, p)$: a rotation, every $\alpha_i > 0$, and every point
# behind the second camera.

# %%
show("erratum_beta_never_checked")

# %% [markdown]
# ## The worked example, concluded
#
# The scene of notebooks 01, 02 and 04 ($n = 3$, generic, seed 0), solved by
# the reference solver: its case and $\kappa$, the $w$ of (49), and the
# four candidates of (50) with the verdict of the sign check on every point.
# Two survive; one of them is the ground truth. Then the next seed, where
# one candidate passes the paper's test on $x_1$ alone but has negative
# depths at the other three points: one solution.

# %%
import sympy as sp
from mpmath import mp

from snmotion.derive import classification as C
from snmotion.verify import instances, solve

w_sq = sp.lambdify((C.k1, C.k2), (C.W1_SQ, C.W2_SQ), "mpmath")    # the registered (49)
for seed in (0, 1):
    ex = instances.make(3, "generic", seed)
    r = solve(ex.x, ex.y)
    w1, w2 = (mp.sqrt(v) for v in w_sq(*r.kappa))
    print(f"seed {seed}: case {r.case}, eps = {r.eps}, kappa = ({mp.nstr(r.kappa[0], 6)}, {mp.nstr(r.kappa[1], 6)}), "
          f"w of (49) = (+-{mp.nstr(w1, 6)}, +-{mp.nstr(w2, 6)})")
    for c in r.candidates:
        s = c.solution
        signs = "".join("+" if (s.p.T * ex.x[:, i])[0] > 0 else "-" for i in range(4))
        verdict = "solution" if c.accepted else "rejected"
        truth = ""
        if c.accepted:
            err = max(abs(v) for v in (s.U - ex.truth.U)) + max(abs(v) for v in (s.t - ex.truth.t))
            truth = "  (the ground truth)" if err < 1e-12 else "  (not the ground truth)"
        print(f"  {c.label}: signs of p^T x_1..x_4: {signs}  -> {verdict}{truth}")
    print(f"  {len(r.solutions)} solution(s)")

# %% [markdown]
# ## Both solutions of a generic scene
#
# A scene with two solutions, drawn in the first frame: the four points,
# the first eye, and for each solution its plane and the second eye's
# position $-U^Tt$. The two explanations of the same two images differ in
# the plane's orientation and in where the second view was taken.

# %%
# %matplotlib inline
import matplotlib.pyplot as plt

inst, res = views.two_solution_instance()
fig = plt.figure(figsize=(6, 5))
ax = fig.add_subplot(projection="3d")
views.plot_solutions_3d(ax, inst, res)
ax.set_title(f"generic instance (seed {inst.seed}): both solutions of (1)", fontsize=9)
plt.show()

# %% [markdown]
# ## How many solutions survive the sign check?
#
# Counting on seeded generic scenes whose points spread over more or less
# of the plane (the spread relative to the plane's distance from the eye):

# %%
table = views.count_vs_spread()
for spread, c in table.items():
    print(f"points spread {spread:>4} x plane distance: {c}  (solutions: instances)")
fig, ax = plt.subplots(figsize=(5, 3))
views.plot_count_vs_spread(ax, table)
plt.show()

# %% [markdown]
# Points close together on the plane (a small patch seen from afar) leave
# both candidates valid; widely spread points rule one out. The paper's
# "two solutions in the general case" is the small-patch limit.

# %%
section.rest()
