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
# The C and numpy code generated from the registered expressions
# (`snmotion codegen`), against the mpmath reference: the error of
# each on random generic instances for n = 3..6 (the full comparison is
# `snmotion check`).

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np

from snmotion.derive import views

fig, axes = plt.subplots(1, 4, figsize=(13, 3), sharey=True)
for ax, n in zip(axes, (3, 4, 5, 6)):
    errs = views.backend_errors(n, trials=25)
    bins = np.logspace(-17, -10, 29)
    for b, e in errs.items():
        ax.hist(np.maximum(e, 1e-17), bins=bins, alpha=0.6, label=b)
    ax.set_xscale("log")
    ax.set_title(f"n = {n}: worst error per instance", fontsize=9)
axes[0].legend()
plt.tight_layout()
plt.show()
