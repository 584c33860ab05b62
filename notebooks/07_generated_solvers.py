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
# # The generated solvers on random instances
#
# **What this notebook shows.** The paper ends by choosing "a more
# algorithmic approach in order to facilitate [the formulae's] translation
# into computer programs". The project takes that literally. The closed
# form of notebooks 01-05, with its corrections, is a short chain: the
# signs $\varepsilon_i$ (4)-(5), the map $L$ (2) with the sign rule, the
# singular values of $L$ with $\delta$ the middle one (19)-(22),
# $\kappa_1, \kappa_2$ (33), $w$ (49) or (38), $v$ (31), the sign matrices
# (50), the motion (37), and the sign check on every point (40). The scalar
# formulas of that chain, and (37), are the *same SymPy objects* that the
# registered checks prove. `snmotion codegen` prints them as C99 and as
# numpy code, one solver per $n = 3..6$, with fixed-size linear-algebra
# kernels (LU solves, a one-sided Jacobi SVD) around them; the files are
# committed in `generated/`. So what is computed in double precision is
# what was proved, not a hand transcription of it.
#
# What remains to measure is floating point. Here each generated solver is
# run on seeded random generic scenes, for $n = 3..6$, and compared with
# the mpmath reference solver (`snmotion.verify.solve`, here at 30 digits):
# for every solution the worst of the errors in $U$ and $t$ (absolute), $p$
# (relative to $|p|$) and the depths $\alpha_i, \beta_i$ (relative). The full
# comparison, on many more instances and the special cases, is
# `snmotion check`.
#
# Near-equalities in the chain (equal singular values, $\kappa = 1$, a
# positive depth) need tolerances in floating point; the generated code
# states them, from one table:

# %%
from IPython.display import Markdown, display

from snmotion.codegen.tolerances import TOLERANCES

display(Markdown("\n".join(f"* `{k}` = {v}: {why}" for k, (v, why) in TOLERANCES.items())))

# %% [markdown]
# ## Errors against the reference, n = 3..6
#
# One histogram per $n$: the worst error of each instance, for the C
# backend and the numpy backend (errors below $10^{-17}$ are drawn at
# $10^{-17}$).

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np

from snmotion.verify import check

fig, axes = plt.subplots(1, 4, figsize=(13, 3), sharey=True)
summary = []
for ax, n in zip(axes, (3, 4, 5, 6)):
    errs = check.backend_errors(n, trials=25)
    bins = np.logspace(-17, -10, 29)
    for b, e in errs.items():
        ax.hist(np.maximum(e, 1e-17), bins=bins, alpha=0.6, label=b)
        summary.append((n, b, len(e), float(np.median(e)), float(np.max(e))))
    ax.set_xscale("log")
    ax.set_title(f"n = {n}: worst error per instance", fontsize=9)
axes[0].legend()
plt.tight_layout()
plt.show()

# %%
print(f"{'n':>2} {'backend':>8} {'instances':>9} {'median':>10} {'max':>10}")
for n, b, k, med, mx in summary:
    print(f"{n:>2} {b:>8} {k:>9} {med:>10.2e} {mx:>10.2e}")

# %% [markdown]
# The medians are a few tens of units of double-precision roundoff
# ($1.1 \times 10^{-16}$) and the worst instances stay below $10^{-12}$, for
# both backends and every $n$ (the table gives the figures). How the code is
# generated, and its accuracy and speed on more data, are described on the
# pages "C API and generated code", "Performance" and "Against OpenCV,
# PoseLib, COLMAP" of this site.
