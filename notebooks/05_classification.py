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
# The cases I-VI (case V corrected), their completeness once delta_1 <=
# delta_2, the family of case III, and the final count.  Then the two
# solutions of a generic instance in 3D, and how the number of valid
# solutions depends on how far the points spread over the plane.

# %%
from IPython.display import Markdown, display

from snmotion.derive import views

for e, r in views.checked("36-51"):
    display(Markdown(views.entry_markdown(e, r)))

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

# %%
table = views.count_vs_spread()
for sp, c in table.items():
    print(f"points spread {sp:>4} x plane distance: {c}  (solutions: instances)")
fig, ax = plt.subplots(figsize=(5, 3))
views.plot_count_vs_spread(ax, table)
plt.show()

# %% [markdown]
# Points close together on the plane (a small patch seen from afar) leave
# both candidates valid; widely spread points rule one out.  The paper's
# "two solutions in the general case" is the small-patch limit.
