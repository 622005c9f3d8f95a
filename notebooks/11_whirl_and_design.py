# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # 11 · Whirl, and the design question (paper §1 aim, §3–4)
#
# The paper's stated aim is "to find the best design for the auxiliary bearing to decrease the erratic
# and whirling motion of the rotor after contact". Its headline forces — 18 kN in the support study
# (Fig. 12) and 121 kN quoted for the drop — are whirl forces: a shaft that rolls *backwards* round the
# inside of its touchdown bearing (TDB), driven by dry friction, presses on it with a force that grows
# with the whirl speed, $F_c \approx m_{\mathrm{eff}}\,\Omega_w^2\, c$ plus the rotor's own weight and
# unbalance, instead of the ~2 kN of a bounce.
#
# Whether a given drop whirls is **not** a property of the design alone: the same machine whirls or
# not depending on where the unbalance points when the magnetic bearings let go (the drop phase), and a
# single run cannot tell a robust regime from a lucky one. So this chapter treats whirl as a
# **probability over an ensemble** of drops and answers the design question from maps of that
# probability:
#
# $$ \hat p = \frac{k}{n},\qquad \text{Wilson 95 \% interval}\quad
#    \frac{\hat p + \frac{z^2}{2n} \pm z\sqrt{\frac{\hat p(1-\hat p)}{n} + \frac{z^2}{4n^2}}}{1 + \frac{z^2}{n}},
#    \quad z = 1.96, $$
#
# with $k$ of $n$ drops of a cell (everything fixed but the drop phase) classified as backward whirl
# by `rotordrop.drop.classify` (mean whirl speed over spin speed, last half of the run, negative).
#
# **What ran.** Four regime maps — $\mu_k \in \{0.05, 0.1, 0.2, 0.3, 0.4, 0.5\}$ × ten supports (none,
# the paper's five tolerance rings `design1`–`design5`, Table 3's ring with $C_{s1}$, $C_{s2}$, and —
# *beyond the paper* — the Design_4 ring with damping ratio 0.05 and 0.2, `design4_z05`, `design4_z20`
# in `data/supports.toml`) × eight drop phases ($k\pi/4$), for the flexible rotor (every free-free mode
# below 5 kHz) and the rigid rotor (`n_modes = 2`), each with a free inner race and a seized one
# (race spin inertia 1 kg m², `data/sweeps/cases/seized_race.toml`); plus two onset studies of 16
# phases each. Drops are 0.5 s long ($\mu_s = 1.5\,\mu_k$, 18000 rpm, 0.1 mm TDB gap). A drop ends early
# only for a physical reason: here always the shaft reaching the magnetic bearings' 0.2 mm air gap at
# an AMB node (`DropResult.stopped`), after which the real machine is in a different contact problem.
#
# This notebook **reads the committed table** `data/tables/whirl_regime_map.csv` (one row per cell);
# it does not rerun the ensemble. The table's header gives the commands that regenerate it (about
# a quarter of an hour on 2 cores), and `tests/test_whirl_study.py` reruns a sample of its drops and
# checks them against it.

# %%
import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from rotordrop import plots
from rotordrop import whirl_study as ws
from rotordrop.cache import cached_simulate
from rotordrop.drop import DropCase, classify
from rotordrop.params import load_machine
from rotordrop.support import resolve_support

ROOT = Path.cwd().parent
FIG = ROOT / "figures"
FIG.mkdir(exist_ok=True)
TABLE = ROOT / "data" / "tables" / "whirl_regime_map.csv"
cells = ws.read_table(TABLE)
m = load_machine()

MAPS = {("flexible", "free"): "whirl_map_flexible_free", ("flexible", "seized"): "whirl_map_flexible_seized",
        ("rigid", "free"): "whirl_map_rigid_free", ("rigid", "seized"): "whirl_map_rigid_seized"}
SUPPORTS = ["rigid", "design1", "design2", "design3", "design4", "design5", "Cs1", "Cs2",
            "design4_z05", "design4_z20"]
n_total = sum(c["n_drops"] + c["n_failed"] for c in cells)
n_failed = sum(c["n_failed"] for c in cells)
worker_h = sum(c["wall_s_total"] for c in cells) / 3600
header = [ln[2:] for ln in TABLE.read_text().splitlines() if ln.startswith("# ")]
print("\n".join(header))
print(f"\n{len(cells)} cells, {n_total} drops, {n_failed} numerical failures, {worker_h:.2f} worker-hours")
assert n_total >= 1000 and n_failed == 0
for g in MAPS.values():
    mine = [c for c in cells if c["grid"] == g]
    assert len(mine) == 60 and all(c["n_drops"] == 8 for c in mine), g

# %% [markdown]
# The supports, for reading the maps: ring stiffness $K_s$ (Eq. 21) and damping $C_s$ (Eq. 22), and
# the ring's static sag under the rotor's weight, which eats into the distance between the TDB gap
# (0.1 mm) and the AMB gap (0.2 mm).

# %%
W_tdb = 0.5 * m.rotor.mass_kg * 9.80665
lines = ["| support | $K_s$ [MN/m] | $C_s$ [N s/m] | damping ratio | sag under half the rotor [µm] |",
         "|---|---|---|---|---|"]
for s in SUPPORTS[1:]:
    sup = resolve_support(m, s)
    zeta = sup.damping_N_s_m / (2 * math.sqrt(sup.stiffness_N_m * sup.moving_mass_kg))
    lines.append(f"| {s} | {sup.stiffness_N_m / 1e6:.3g} | {sup.damping_N_s_m:.3g} | {zeta:.3g} | "
                 f"{W_tdb / sup.stiffness_N_m * 1e6:.0f} |")
display(Markdown("\n".join(lines)))

# %% [markdown]
# ## The regime maps
#
# Colour and first number: the probability of backward whirl over the eight drop phases. In brackets:
# the fraction of drops that ended at the AMB air gap (a drop that stopped is classified over the last
# half of what it ran — how it was moving when it got there).

# %%
fig, axes = plt.subplots(2, 2, figsize=(11, 9), constrained_layout=True)
for ax, ((rotor, race), g) in zip(axes.flat, MAPS.items()):
    plots.regime_map(cells, g, "p_backward_whirl", ax=ax, supports=SUPPORTS,
                     title=f"{rotor} rotor, {race} race: P(backward whirl) (P(stopped at AMB gap))")
fig.savefig(FIG / "fig11_regime_maps.png", dpi=120)

# %% [markdown]
# The design-relevant outcome is the complement of both failure modes: a drop that ran the full
# 0.5 s **without** backward whirl ("clean").

# %%
fig, axes = plt.subplots(2, 2, figsize=(11, 9), constrained_layout=True)
for ax, ((rotor, race), g) in zip(axes.flat, MAPS.items()):
    plots.regime_map(cells, g, "p_clean", ax=ax, supports=SUPPORTS, annotate=None, cmap="viridis",
                     title=f"{rotor} rotor, {race} race: P(full run, no backward whirl)")
fig.savefig(FIG / "fig11_clean_maps.png", dpi=120)


def cell(grid, support, mu):
    (c,) = [c for c in cells if c["grid"] == grid and c["support"] == support and c["mu_kinetic"] == mu]
    return c


# %% [markdown]
# READING_PLACEHOLDER

# %% [markdown]
# ## Onset is a probability, not a threshold
#
# Two sensitive cells, 16 drop phases each, with every numerical choice varied one at a time: the
# integrator tolerance (rtol $10^{-5}$ → $10^{-7}$), the mode count (2 = rigid, 7 = every mode below
# 5 kHz, 10) and the width of the friction law's stick band ($v_{\mathrm{reg}}$ = 0.02, 0.05, 0.1 m/s).
# If the *probability* of whirl is a property of the physics, it should not move beyond sampling error
# when the numerics change, even though single drops flip.

# %%
fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), constrained_layout=True)
onset = {}
for ax, (g, title) in zip(axes, [("whirl_onset_flexible", r"flexible rotor, free race, $\mu_k$ = 0.3, no support"),
                                 ("whirl_onset_rigid", r"rigid rotor, free race, $\mu_k$ = 0.1, no support")]):
    onset[g] = ws.onset_curve(cells, g)
    plots.onset_probabilities(onset[g], ax=ax)
    ax.set_title(title, fontsize=9)
fig.savefig(FIG / "fig11_onset.png", dpi=120)
lines = ["| cell | variant | n | backward whirl | P [Wilson 95 %] | Fisher p vs reference | stopped | run-max median / max [kN] |",
         "|---|---|---|---|---|---|---|---|"]
fisher = {}
for g, curve in onset.items():
    ref = dict(curve)["reference"]
    for lab, c in curve:
        fisher[g, lab] = ws.fisher_p(c["n_backward_whirl"], c["n_drops"], ref["n_backward_whirl"], ref["n_drops"])
        lines.append(f"| {g} | {lab} | {c['n_drops']} | {c['n_backward_whirl']} | {c['p_backward_whirl']:.2f} "
                     f"[{c['p_backward_whirl_lo']:.2f}, {c['p_backward_whirl_hi']:.2f}] | {fisher[g, lab]:.2f} | "
                     f"{c['p_stopped']:.2f} | {c['run_max_median_N'] / 1e3:.1f} / {c['run_max_max_N'] / 1e3:.1f} |")
display(Markdown("\n".join(lines)))

# %% [markdown]
# ONSET_PLACEHOLDER

# %% [markdown]
# ## Forces: first impact and run maximum
#
# Median (marker) and range over the eight phases; dashed: the paper's 18 kN (Fig. 12) and 121 kN.

# %%
fig, axes = plt.subplots(2, 2, figsize=(12, 8.5), constrained_layout=True, sharey=True)
for ax, ((rotor, race), g) in zip(axes.flat, MAPS.items()):
    plots.force_ranges(cells, g, "run_max", ax=ax, supports=SUPPORTS)
    ax.set_title(f"{rotor} rotor, {race} race: run maximum of the contact force", fontsize=9)
axes[0, 0].legend(fontsize=7, ncol=2)
fig.savefig(FIG / "fig11_run_max_force.png", dpi=120)

fig, ax = plt.subplots(figsize=(7, 4), constrained_layout=True)
plots.force_ranges(cells, MAPS["flexible", "free"], "first_impact", ax=ax, supports=SUPPORTS, lines=(), log=False)
ax.set_title("flexible rotor, free race: first-impact peak", fontsize=9)
ax.legend(fontsize=7, ncol=2)
fig.savefig(FIG / "fig11_first_impact.png", dpi=120)

# %% [markdown]
# FORCES_PLACEHOLDER

# %%
hits18 = ws.reachable(cells, 18e3, grids=set(MAPS.values()))
hits121 = ws.reachable(cells, 121e3)
lines = ["| grid | support | $\\mu_k$ | drops over 18 kN | largest run max [kN] | stopped at AMB gap |",
         "|---|---|---|---|---|---|"]
for c in hits18:
    lines.append(f"| {c['grid']} | {c['support']} | {c['mu_kinetic']:g} | {c['p_run_max_over_18kN'] * c['n_drops']:.0f}"
                 f" of {c['n_drops']} | {c['run_max_max_N'] / 1e3:.1f} | {c['p_stopped']:.2f} |")
display(Markdown("\n".join(lines)))

# %% [markdown]
# REACH_PLACEHOLDER

# %% [markdown]
# ## One whirl, live
#
# The flexible rotor on rigid supports at $\mu_k$ = 0.3, free race, drop phase 0 — a cell whose
# drops whirl in most phases — 0.5 s, as in the ensemble (about a second of computing).

# %%
r = cached_simulate(DropCase(t_end_s=0.5, mu_kinetic=0.3))
cls = classify(r)
fig, axes = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
late = r.t >= 0.25
for b in range(2):
    axes[b].plot(r.displacement_m[~late, b, 0] * 1e3, r.displacement_m[~late, b, 1] * 1e3, lw=0.3, color="0.7")
    plots.orbit(r, b, ax=axes[b])
    axes[b].set_title(f"{plots.TDB_LABEL[b]}\n{cls.label[b]}, whirl/spin = {cls.whirl_speed_ratio[b]:+.2f}", fontsize=9)
plots.contact_force(r, 0, ax=axes[2])
fig.savefig(FIG / "fig11_whirl_orbit.png", dpi=120)
print(cls.label, cls.whirl_speed_ratio, r.stopped)
assert "backward_whirl" in cls.label and min(cls.whirl_speed_ratio) < -0.2
c_ref = cell(MAPS["flexible", "free"], "rigid", 0.3)
assert c_ref["n_backward_whirl"] >= 1          # the live drop is one draw of this cell

# %% [markdown]
# ## Miner damage per drop
#
# `rotordrop.life.drop_damage_from_result` (ISO 281, contact load, race revolutions) on every drop,
# larger TDB: the fraction of the bearing's L10 life one drop uses.

# %%
lines = ["| grid | median damage per drop, all cells | largest cell median | largest single drop |", "|---|---|---|---|"]
for g in MAPS.values():
    mine = [c for c in cells if c["grid"] == g]
    med = np.median([c["miner_damage_median"] for c in mine])
    lines.append(f"| {g} | {med:.2g} | {max(c['miner_damage_median'] for c in mine):.2g} | "
                 f"{max(c['miner_damage_max'] for c in mine):.2g} |")
display(Markdown("\n".join(lines)))

# %% [markdown]
# DAMAGE_PLACEHOLDER

# %% [markdown]
# ## The design question
#
# RECOMMEND_PLACEHOLDER

# %%
MU_PLAUSIBLE = (0.1, 0.3)
for key in (("flexible", "free"), ("rigid", "free")):
    rank = ws.design_ranking(cells, MAPS[key], *MU_PLAUSIBLE)
    lines = [f"**{key[0]} rotor, {key[1]} race, $\\mu_k$ {MU_PLAUSIBLE[0]}–{MU_PLAUSIBLE[1]}**", "",
             "| support | drops | clean | P(clean) [Wilson 95 %] | worst cell P(backward whirl) | worst cell P(stopped) | largest run max [kN] |",
             "|---|---|---|---|---|---|---|"]
    for x in rank:
        lines.append(f"| {x['support']} | {x['n_drops']} | {x['n_clean']} | {x['p_clean']:.2f} "
                     f"[{x['p_clean_lo']:.2f}, {x['p_clean_hi']:.2f}] | {x['worst_p_backward_whirl']:.2f} | "
                     f"{x['worst_p_stopped']:.2f} | {x['max_run_max_N'] / 1e3:.1f} |")
    display(Markdown("\n".join(lines)))
