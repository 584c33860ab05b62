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
# # The errata
#
# **What this notebook collects.** The structure of the argument of
# Svensson & Naeve holds up: every equation of it is checked in notebooks
# 01-05. But the printed text has misprints, leaves out conditions the
# argument needs, omits sign checks, and states some conclusions about the
# solutions too strongly. The project registers each such place as an
# *erratum* (`derive/errata.py`) with the printed form, the corrected form,
# what the correction changes, and a check. Here they are together, first
# grouped by what kind of mistake they are, then in full.
#
# **How an erratum is checked.** Each erratum has a function `prop(form)`
# that asserts the paper's statement, in the printed or in the corrected
# form, on data chosen to tell them apart. The registered check requires
# the corrected form to pass and the printed form to *fail*: the
# counterexample is re-run every time, not quoted. For example, the printed
# factor of (29), and the printed condition of case V:

# %%
from IPython.display import Markdown, display

from snmotion.derive import views
from snmotion.derive.registry import REGISTRY, Erratum, refute, run_check

for i in ("erratum_29_inverse", "erratum_case_V_condition"):
    e = REGISTRY[i]
    print(f"{i}\n  corrected: {e.prop('corrected')}\n  printed, refuted: {refute(e.prop)}")

# %% [markdown]
# ## The seventeen errata by kind
#
# *Misprints and notation; the conclusions stand.* $\lambda^2\delta_i = 1$
# for $\lambda^2\delta_i^2 = 1$ in (16) (`erratum_16_lambda_delta_squared`);
# $(I - vw^T)^{-1}$ for $(I + vw^T)^{-1}$ in (29) (`erratum_29_inverse`);
# $D$ for $\tilde D$ in (50) (`erratum_50_D_tilde`); and the names
# $\alpha_1^2, \alpha_2^2$ of (33), which are not the depths $\alpha_i$ of
# (1) (`erratum_33_alpha_two_meanings`; the project writes $\kappa$).
#
# *Conditions and choices the argument needs but does not state.* Which of
# $\pm L$: "$\lambda > 0$" names it, but $\lambda$ is unknown at (7); on the
# data it is the sign with $y_i^TLx_i > 0$ (`erratum_7_sign_of_L`).
# $\delta_i > 0$, not only $\ne 0$ (`erratum_15_delta_positive`). Which
# singular value is $\delta$ in (19)-(21): the middle one
# (`erratum_19_which_delta`). And $\delta_1 \le \delta_2$, without which the
# six cases do not cover all data (`erratum_cases_need_ordering`).
#
# *Sign checks that are missing.* The depths must be positive at every
# point, not only at $x_1$ (`erratum_40_all_points`); in case III too, where
# the paper checks nothing (`erratum_case_III_sign_check`); in the pure
# rotation, where the paper calls $p$ "completely undetermined" although
# positive depths confine it to a cone, possibly empty
# (`erratum_16_p_cone`); and the depths $\beta_i$ after the motion are never
# checked, which matters for the other sign of $L$
# (`erratum_beta_never_checked`).
#
# *Statements about the solutions that are too strong.* Case V is printed
# with the condition of case VI (`erratum_case_V_condition`); case I has at
# most one solution, not exactly one (`erratum_case_I_unique`); the case III
# family is a piece of the unit sphere of dimension $n-1$, not a circle
# (`erratum_43_case_III_family`); the generic count is one or two, not two
# (`erratum_count_two_solutions`); and the introduction's promise that
# points need not be in front of the cameras holds only for oriented rays,
# which a pinhole image does not give (`erratum_rays_oriented`).
#
# Besides the errata, the project registers as *claims* what the paper uses
# without proof or states in passing; each is proved like an equation:

# %%
display(Markdown("\n".join(f"* `{e.id}` ({e.section.split(':')[0]}): {e.label}"
                           for e in REGISTRY.values() if e.kind == "claim")))

# %% [markdown]
# ## The report's summary
#
# Entries by kind and by method, and the few that rest on numbers alone
# (definitions and the cited theorem (2)):

# %%
display(Markdown(views.summary_markdown()))

# %% [markdown]
# ## Every erratum in full
#
# Section by section of the paper: the printed form, the corrected form,
# what the correction changes (in italics), and the check's verdict with
# its evidence, the refutation of the printed form included.

# %%
errata = [e for section in ("1-3", "4-15", "16", "17-35", "36-51") for e in views.entries(section)
          if isinstance(e, Erratum)]
for e in errata:
    display(Markdown(views.entry_markdown(e, run_check(e))))
assert len(errata) == sum(isinstance(e, Erratum) for e in REGISTRY.values()) == 17, \
    "the grouping by kind above lists 17 errata: bring it up to date"

# %% [markdown]
# ## How many solutions?
#
# The paper says two in the general case. Counting on seeded scenes of real
# motions (for $n = 4$ these satisfy the condition (19) that generic data
# do not, notebook 04):

# %%
from collections import Counter

from snmotion.verify import instances, solve

for n in (3, 4):
    c = Counter(len(solve(*(lambda i: (i.x, i.y))(instances.make(n, "generic", s)), dps=30).solutions)
                for s in range(40))
    print(f"n = {n}: {dict(sorted(c.items()))} (number of solutions: instances)")

# %% [markdown]
# Notebook 05 shows what decides between one and two: how far the points
# spread over the plane, compared with its distance from the eye.
