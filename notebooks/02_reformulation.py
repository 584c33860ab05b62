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
# From the lemma to the system (14): epsilon, the sign of L (see
# erratum_7_sign_of_L), the rank-one factorisation (8), the determinant lemma
# (12) proved for every n.  Each entry of `derive/reformulation.py`, checked.

# %%
from IPython.display import Markdown, display

from snmotion.derive import views

for e, r in views.checked("4-15"):
    display(Markdown(views.entry_markdown(e, r)))
