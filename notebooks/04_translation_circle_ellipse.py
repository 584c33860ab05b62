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
# Every entry of `derive/translation.py`, checked as you read; then the
# circle-ellipse system (35) of real instances, and how its four
# intersections merge as the translation turns towards the plane normal
# (the boundary with case I).

# %%
from IPython.display import Markdown, display

from snmotion.derive import views

for e, r in views.checked("17-35"):
    display(Markdown(views.entry_markdown(e, r)))

# %%
# %matplotlib inline
import matplotlib.pyplot as plt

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
# (erratum_40_all_points).  As the angle shrinks, kappa_1 tends to 1: the
# ellipse touches the circle and the four points merge into the two of case I.
