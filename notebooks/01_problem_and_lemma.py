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
# # (1)-(3): the problem, the projective map and the lemma
#
# Svensson & Naeve state problem (1), observe the unique projective map (2),
# and prove the lemma (3) in an appendix that is not part of the text.  Each
# item below is a registered entry of `derive/projective.py`; its check runs
# as you read.  The lemma's proof is given in four checked steps.

# %%
from IPython.display import Markdown, display

from snmotion.derive import views
from snmotion.derive.projective import LEMMA_STEPS

for e, r in views.checked("1-3"):
    display(Markdown(views.entry_markdown(e, r)))

# %% [markdown]
# ## The lemma's proof, step by step

# %%
for step in LEMMA_STEPS:
    display(Markdown(f"* {step.__doc__.strip()}\n\n  -> {step()}"))

# %% [markdown]
# ## A real instance
# A seeded scene with the eye on the other side of the plane after the motion
# (epsilon = -1), solved by the reference; the lemma's lambda is 1/delta.

# %%
from snmotion.verify import instances, solve

inst = instances.make(3, "eps_minus", 0)
res = solve(inst.x, inst.y)
print("case", res.case, "eps", res.eps, "lambda", res.lam, "solutions", len(res.solutions))
