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
# b = 0 forces L^T L = I and det L = 1, and conversely.  The paper says p is
# then completely undetermined; it is not (erratum_16_p_cone): p ranges over
# the cone p^T x_i > 0, which may be empty.

# %%
from IPython.display import Markdown, display

from snmotion.derive import views

for e, r in views.checked("16"):
    display(Markdown(views.entry_markdown(e, r)))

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
