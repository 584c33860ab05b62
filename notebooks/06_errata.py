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
# Where the printed paper is wrong or leaves a gap: the printed form, the
# corrected form, what it changes, and the check that shows a counterexample
# to the printed form and confirms the correction (`derive/errata.py`).
# First the report's summary: entries by kind and by method, and the few
# that rest on numbers alone.

# %%
from IPython.display import Markdown, display

from snmotion.derive import views
from snmotion.derive.registry import REGISTRY, Erratum, run_check

display(Markdown(views.summary_markdown()))

for e in REGISTRY.values():
    if isinstance(e, Erratum):
        display(Markdown(views.entry_markdown(e, run_check(e))))

# %% [markdown]
# ## How many solutions?
# The paper says two in the general case.  Counting on seeded scenes:

# %%
from collections import Counter

from snmotion.verify import instances, solve

for n in (3, 4):
    c = Counter(len(solve(*(lambda i: (i.x, i.y))(instances.make(n, "generic", s)), dps=30).solutions)
                for s in range(40))
    print(f"n = {n}: {dict(sorted(c.items()))} (number of solutions: instances)")
