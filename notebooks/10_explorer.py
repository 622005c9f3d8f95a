# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # 10 · Explorer: rerun the drop yourself
#
# The sliders below set the inputs the study varies one at a time — running speed, friction, the
# outer-race support (a tolerance ring of any thickness, $K_s$ by Eq. 21, and any damping ratio, $C_s$ by
# Eq. 22), the air gap, the unbalance and the duration — and rerun the drop of Eq. 1 when a slider is
# released (`continuous_update=False`). The default is the paper's drop without support, cut to 0.2 s
# so that an update takes about a second; the first impacts, where the converged peak forces are
# (notebooks 06 and 07), happen in the first 50 ms.
#
# Everything here is `rotordrop.widgets`: `case_from_values` builds the `DropCase` (a custom ring is
# added to a copy of the machine with `rotordrop.sweep.with_support`; the static friction keeps the
# machine's ratio $\mu_s/\mu_k$), `explorer_figure` draws orbit, contact force and speeds, and drops are
# cached by content so a setting you return to is shown at once.
#
# In a static view (or when the book is executed headlessly) the sliders do nothing; the figure just
# below is the default state, saved as `figures/fig10_explorer_default.png`.

# %%
import time
from pathlib import Path

import matplotlib.pyplot as plt
from IPython.display import display

from rotordrop.params import load_machine
from rotordrop.widgets import Explorer, case_from_values, default_values, explorer_figure, run

ROOT = Path.cwd().parent
FIG = ROOT / "figures"
FIG.mkdir(exist_ok=True)
m = load_machine()

# %%
values = default_values(m)
t0 = time.perf_counter()
case, result, wall = run(values, m)
fig = explorer_figure(case, result)
fig.savefig(FIG / "fig10_explorer_default.png", dpi=110)
print(f"default drop: {case.t_end_s} s simulated, {result.stats['steps']} steps, {wall:.2f} s wall "
      f"({time.perf_counter() - t0:.2f} s with the figure)")
p = result.peaks()
# the default state is the paper's drop: 18000 rpm, no support, 0.1 mm gap, and it lands on the races
assert case.speed_rpm == 18000.0 and case.support == "rigid" and case.air_gap_m == 1e-4
assert min(p["max_r_TDB1_m"], p["max_r_TDB2_m"]) > case.air_gap_m
plt.show()

# %% [markdown]
# ## The live explorer
#
# Tick *tolerance-ring support* to put both outer races on a ring; its stiffness and damping are shown
# beside the sliders. Try a thin ring (0.37 mm is Table 5's Design_1), then raise $\zeta$ from Table 5's
# 0.002 to 0.2 and watch the rebounds; or lower the speed and see the unbalance whirl fade.

# %%
ex = Explorer(m)
display(ex.widget)

# %%
# what a slider move does, done in code: Table 5's 0.76 mm ring (Design_4) at zeta = 0.002, then at zeta = 0.2
for z in (0.002, 0.2):
    ex.controls["ring_support"].value = True
    ex.controls["damping_ratio"].value = z
    print(f"zeta = {z}: {ex.status.value.split('<br>')[0]}; peak Fc TDB1 {ex.result.peaks()['peak_Fc_TDB1_N']:.0f} N")
assert ex.case.support == "explorer" and case_from_values(ex.values, m).support == "explorer"
