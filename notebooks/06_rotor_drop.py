# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # 06 · The rotor drop (paper Eq. 1 with §2.1; Figs. 9–11)
#
# The heart of the book: the 32 kg rotor, spinning at 18 000 rpm, loses its magnetic bearings and
# falls across the 0.1 mm air gap onto its two touchdown ball bearings (TDBs). Everything below is
# computed by `rotordrop.drop` (`DropCase` → `simulate` → `DropResult`) and drawn with
# `rotordrop.plots`; this notebook only calls, plots and checks.
#
# 1. what happens at $t = 0$ and which equations are integrated, with every modelling choice;
# 2. the reference drop ("without support": rigid housing) — the paper's Figs. 9, 10, 11, the
#    speeds and the energy budget;
# 3. the paper's numbers beside ours, and a hand estimate of what a 0.1 mm drop can produce;
# 4. convergence in tolerance, mode count and friction regularisation;
# 5. the whirl behaviour, and how we tell.

# %%
import dataclasses
import math

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from rotordrop import contact, load_paper_results, plots
from rotordrop.book import figure_path, markdown_table
from rotordrop.drop import DropCase, classify, simulate, simulate_timed
from rotordrop.drop.diagnostics import first_impact, impact_peak, rolling_time, whirl_history
from rotordrop.drop.estimates import force_requirement, impact_force_estimate, method_scales, series_spring
from rotordrop.drop.lagged import simulate_lagged
from rotordrop.fe import Rotor, n_modes_for_cutoff
from rotordrop.life import dynamic_load_rating
from rotordrop.params import GRAVITY_M_S2, load_machine
from rotordrop.units import rad_s_to_rpm, rpm_to_rad_s


m = load_machine()
paper = load_paper_results()
rotor = Rotor.from_machine(m)
b = m.bearing
gap = m.operation.air_gap_m
R_s = m.rotor.shaft_radius_at_tdb_m
R_i = R_s + gap
omega0 = rpm_to_rad_s(m.operation.speed_rpm)
J_p = rotor.polar_inertia_kg_m2
J_i = b.inner_race_inertia_kg_m2
n_default = DropCase(t_end_s=0.1).n_modes or n_modes_for_cutoff(rotor)

# the first simulate() in a process loads the compiled kernel from numba's cache: not timed below
simulate(DropCase(t_end_s=1e-3))


# %% [markdown]
# ## 1 · What happens at $t = 0$, and what is solved
#
# At $t = 0$ the AMB force vanishes. The rotor is levitated with both journal centres at the
# bearing centres, so the air gap $c = R_i - R_s = 0.1$ mm (Table 2) is open all round; it is
# undeformed and spins at $\Omega_0 = 18\,000$ rpm $= 1885$ rad/s (Table 2); the inner races are
# at rest. Gravity ($-y$) and the rotating unbalance are the only loads until the journals reach
# the races. We take the geometric centre at rest at release, as the AMBs held it, so the mass
# centre was circling it at radius $e$ with speed $e\Omega_0$ = 2.4 mm/s, and after release it
# keeps that velocity. With the unbalance along $+x$ at $t = 0$ (`drop_phase_rad = 0`) that
# velocity points up. The geometric centre then follows $y = e\Omega_0 t - e\sin\Omega_0 t - g t^2/2$,
# so touchdown comes at 4.750 ms instead of $\sqrt{2c/g}$ = 4.52 ms (dropping the $e\sin\Omega_0 t$
# term, $t = (e\Omega_0 + \sqrt{(e\Omega_0)^2 + 2gc})/g$ = 4.763 ms; the first recorded contact is
# the first ~40 µm step after it).
#
# **Rotor, Eq. 1 in modal coordinates.** The 73-node Timoshenko model of notebook 01
# (292 DOF, 4 per node) is reduced to $n$ mass-normalised planar free-free modes per bending
# plane, rigid translation and tilt included: $q \approx \Phi\,\eta$, $\Phi^T M \Phi = I$,
# $\Phi^T K \Phi = \Lambda = \operatorname{diag}(\omega_k^2)$. With the spin angle $\varphi$ and
# speed $\omega = \dot\varphi$,
#
# $$\ddot\eta + \big(D + \omega\,\Phi^T G\,\Phi\big)\dot\eta + \Lambda\,\eta
#   = \Phi^T\big(F_g + F_u + F_c\big),$$
#
# $D = \operatorname{diag}(2\zeta\omega_k)$ on the flexible modes ($\zeta = 0.005$, an
# assumption; the rigid modes are undamped), $G$ the gyroscopic matrix taken at the **current**
# spin (the paper dropped $G$ and $C$ at the end of §2.2.2; we keep them), $F_g = -g\,M t_y$ and
# the static unbalance — every section's mass centre offset by $e = 1.25\ \mu$m (Table 2),
# rotating with $\varphi$:
#
# $$F_u = e\,M\Big[t_x\big(\omega^2\cos\varphi + \dot\omega\sin\varphi\big)
#        + t_y\big(\omega^2\sin\varphi - \dot\omega\cos\varphi\big)\Big],
#   \qquad |F_u| = m\,e\,\omega^2 = 142\ \text{N},$$
#
# with $t_x, t_y$ the unit rigid translations. $F_c$ acts at the TDB nodes (paper's 13 and 70,
# ours 12 and 69).
#
# **Shaft / inner-race contact, Eqs. 2–13** (notebook 02). With $u$ the shaft centre and $d$ the
# inner-race centre, both relative to the outer race: penetration
# $\delta = |u - d| - c$ (Eq. 6), normal $\mathbf n = (u-d)/|u-d|$ (Eqs. 4, 7), tangent
# $\mathbf t = \mathbf e_z\times\mathbf n$,
#
# $$F_n = \frac{\pi}{2}\,\delta\,E L\sqrt{\frac{\delta}{2(c+\delta)}}\ \ (\delta>0),\qquad
#   v_s = \dot u\cdot\mathbf t + \omega R_s - \omega_i R_i,\qquad
#   F_t = \mu(v_s)\,F_n ,$$
#
# and the force on the shaft is $-F_n\mathbf n - F_t\mathbf t$ (Eqs. 2–3, 8, 12). The surface
# speeds of Eqs. 10–11 include the translation of the contact point; of the race's translation
# only the outer race's is kept ($\dot d$ is dropped, see the table below). Eq. 9's
# three-state law is regularised into a continuous odd law with a stick band $v_\text{reg}$:
#
# $$\mu(v) = \begin{cases}\mu_s\,v/v_\text{reg}, & |v| \le v_\text{reg}\\
#   \operatorname{sign}(v)\big[\mu_k + (\mu_s-\mu_k)\,e^{-(|v|-v_\text{reg})/v_\text{reg}}\big], & |v| > v_\text{reg}.\end{cases}$$
#
# **Ball set, Eqs. 14–20** (notebook 03). Ball $j$ at $\theta_j = \theta_\text{cage} + 2\pi j/Z$
# is squeezed by $\delta_j = d\cdot\mathbf e_j - P_d/2$; $Q_j = k_{rb}\,\delta_j^{3/2}$ and the
# balls push the inner race with $F_b(d) = -\sum_j Q_j\,\mathbf e_j$; the cage turns at the
# kinematic cage speed.
#
# **The inner race is quasi-static:** massless in translation, its offset solves
# $F_c(u - d) + F_b(d) = 0$ — the contact and the ball set act in series — by Newton's method in
# every right-hand-side call.
#
# **Support, Eqs. 21–22.** With a tolerance ring the outer race (mass $m_o$) moves:
# $m_o\ddot x_o = F_{c\to\text{race}} - K_s x_o - C_s\dot x_o - m_o g\,\mathbf e_y$ (notebook 07).
# Here, "without support", it is fixed to a rigid housing.
#
# **Spin-down.** Friction turns the races up and the rotor down,
# $J_p\dot\omega = -R_s\sum_b F_{t,b}$, $J_i\dot\omega_{i,b} = R_i F_{t,b}$; $\omega$ feeds back
# into $F_u$ and $\omega G$.
#
# **Axial.** A rigid axial DOF carries the impeller thrust against the bearing face
# (Eqs. 23–34, notebook 05); it does not couple into the radial motion.

# %% [markdown]
# ### The method choices of `rotordrop.drop.kernel`, and why
#
# The numbers in the next cell size each choice for this machine.

# %%
# series stiffness contact + ball set at the static load and at ~2 kN (the peaks found below)
sc = method_scales(m, n_default, rotor)
ff, W_b, m_b, k_series, f_race = sc["free_free_hz"], sc["static_load_N"], sc["mass_share_kg"], sc["k_series"], sc["race_ring_hz"]
f_bounce, v_surf, lam, h_stable = sc["bounce_hz"], sc["surface_speed_m_s"], sc["stick_rate_1_s"], sc["stable_step_s"]
display(Markdown(f"""
| choice | why | size for this machine |
|---|---|---|
| **modal reduction**, {n_default} planar modes per plane (all below 5 kHz) | 292 FE DOF are far more than the contact can excite; the cut-off is ~10× the rotor's bounce on its TDBs | free-free modes {', '.join(f'{v:.0f}' for v in ff[2:n_default])} Hz (first bending {ff[2]:.0f} Hz vs 300 Hz spin); bounce on the TDBs ≈ {f_bounce:.0f} Hz; convergence in §4 |
| **gyroscopics at the current speed** | Eq. 1 has $\\omega G$; the paper dropped it, we keep it (one matrix-vector product per call) | $J_p$ = {J_p:.4f} kg m² from the FE geometry |
| **quasi-static (massless) inner race**, Newton each call | a {b.inner_race_mass_kg * 1e3:.0f} g ring between contact and ball set rings at {f_race[W_b[0]] / 1e3:.0f}–{f_race[2000.0] / 1e3:.0f} kHz; resolving it explicitly needs $h\\omega \\lesssim 1$, i.e. steps of {1e6 / (2 * math.pi * f_race[2000.0]):.0f} µs or less (against the ~40 µs used), while its inertia force at the {f_bounce:.0f} Hz bounce is $(f_b/f_r)^2$ ≈ {100 * (f_bounce / f_race[W_b[0]]) ** 2:.2f} % of the spring force | series stiffness {k_series[W_b[0]][2]:.2e} N/m at {W_b[0]:.0f} N, {k_series[2000.0][2]:.2e} N/m at 2 kN |
| **race spin a state, regularised Coulomb friction** | Eq. 9 jumps from $+\\mu_k$ to $-\\mu_k$ at $v_s = 0$: as an ODE it is ill-posed while the race rolls with the shaft; the stick band makes it continuous | $v_\\text{{reg}}$ = {m.contact.slip_velocity_reg_m_s} m/s = {100 * m.contact.slip_velocity_reg_m_s / v_surf:.2f} % of the {v_surf:.1f} m/s surface speed; stick-band rate $R_i^2\\mu_s F_n/(J_i v_\\text{{reg}})$ = {lam[0.05]:.2e} 1/s at the static load ({lam[0.05] * h_stable:.2f} per stable step; {lam[0.003] * h_stable:.1f} for $v_\\text{{reg}}$ = 0.003 m/s, which then sets the step) |
| **race translational velocity = outer race's** | the quasi-static offset $d$ moves by micrometres; its rate is dropped from $v_s$ | measured in §2: tens of mm/s during impacts (while the slip is tens of m/s), a few mm/s while rolling |
| **DOPRI5, adaptive**, steps capped at $1/\\omega_\\text{{max}}$ | error control on every state; the cap keeps undamped stiff modes inside the explicit stability region | cap ≈ {h_stable * 1e6:.0f} µs for {n_default} modes |
"""))
assert 10e3 < f_race[W_b[0]] < f_race[2000.0] < 25e3     # the 10-20 kHz ring mode of a 0.1 kg race
assert ff[2] > 300.0                                        # first bending above the spin frequency

# %% [markdown]
# ### The assumptions that matter (all in `data/machine.toml`, with their sources)
#
# The paper gives neither friction coefficients, nor the contact length $L$ of Eq. 5, nor where
# the unbalance sits, nor the bearing's internal geometry. Our choices:

# %%
keys = [("contact", "mu_kinetic"), ("contact", "mu_static"), ("contact", "contact_length_m"),
        ("contact", "slip_velocity_reg_m_s"), ("operation", "eccentricity_m"), ("rotor", "modal_damping_ratio"),
        ("rotor", "sections_m"), ("bearing", "radial_clearance_m"), ("bearing", "pitch_diameter_m"),
        ("bearing", "inner_race_mass_kg"), ("bearing", "inner_race_inertia_kg_m2")]
display(Markdown(markdown_table(["key", "value", "source"], [
    (f"`[{sec}] {key}`", "stepped geometry" if key == "sections_m" else f"{getattr(getattr(m, sec), key):g}",
     m.sources[sec][key]) for sec, key in keys])))

# %% [markdown]
# ## 2 · The reference drop
#
# `DropCase(t_end_s=1.0)`: the paper machine, rigid housing (the paper's "without support"),
# default integrator and tolerance (explicit Dormand–Prince, `rtol = 1e-5`, `atol_m = 1e-10`; section 4).

# %%
ref, wall_ref = simulate_timed(DropCase(t_end_s=1.0))
pk = ref.peaks()
st = ref.stats
display(Markdown(
    f"1 s of drop: **{st['steps']} steps** ({st['rejected']} rejected, {st['rhs_calls']} right-hand sides, "
    f"{st['newton_iterations']} Newton iterations), **{wall_ref:.2f} s wall** "
    f"({st['wall_s']:.2f} s in the integrator), median step {np.median(np.diff(ref.t)) * 1e6:.0f} µs."))
t, X = ref.t, ref.displacement_m
Fc = ref.contact_force_N
first = [e.peak_N for e in first_impact(ref)]
t_touch = float(t[np.argmax(Fc[:, 0] > 0)])
# free fall across the gap, the mass centre starting with e*Omega upwards (drop phase 0): see section 1
v_e = m.operation.eccentricity_m * omega0
assert abs(t_touch - (v_e + math.sqrt(v_e ** 2 + 2 * GRAVITY_M_S2 * gap)) / GRAVITY_M_S2) < 5e-5
assert st["steps"] / ref.t[-1] < 1e5                           # far fewer than the ~3e5/s of explicit contact steps

# %%
fig = plots.drop_histories(ref, "displacement_m", gap_m=gap, paper_lines=[
    (paper[f"max_y_TDB{k + 1}"]["value"], f"paper max |y| {paper[f'max_y_TDB{k + 1}']['value'] * 1e3:.3f} mm") for k in range(2)])
fig.suptitle("Fig. 9 reproduced: shaft displacement at the touchdown bearings (18 000 rpm, rigid housing)")
fig.tight_layout()
fig.savefig(figure_path("fig06_fig9_displacement.png"), dpi=120)

# %%
fig = plots.drop_histories(ref, "contact_force_N", friction=True, static_N=W_b, notes=[
    f"our peak {pk[f'peak_Fc_TDB{k + 1}_N'] / 1e3:.2f} kN\n"
    f"paper: {paper[f'peak_Fc_TDB{k + 1}']['value'] / 1e3:.0f} kN (Fig. 10 text), "
    f"{paper[f'peak_Fc_TDB{k + 1}_nosupport_fig12']['value'] / 1e3:.2f} kN (Fig. 12 text)" for k in range(2)])
fig.suptitle("Fig. 10 reproduced: shaft / inner-race contact force (the paper's values are off this scale)")
fig.tight_layout()
fig.savefig(figure_path("fig06_fig10_contact_force.png"), dpi=120)

# %%
fig = plots.orbits_split(ref, 0.3)
fig.suptitle("Fig. 11 reproduced: shaft-centre orbits with the clearance circle")
fig.tight_layout()
fig.savefig(figure_path("fig06_fig11_orbits.png"), dpi=120)

# %% [markdown]
# **What the figures show.** Both journals touch down together after 4.8 ms. The first impact
# carries 1.5–1.6 kN, and the rotor bounces for the next ~0.2 s with peaks of 1–2 kN while
# friction spins the inner races up from rest. Once the races roll with the shaft, the journals
# stay in contact at the bottom of the races. The contact force then swings about the static
# share of the weight (171 N front, 143 N rear), driven by the unbalance (300 Hz) and by the
# rocking of the journals in the races (§5). The shaft never goes
# more than about 11 µm past the 0.1 mm gap: that is the Eq. 5 penetration plus the ball-set
# deflection at the peak force.

# %%
fig = plots.spin_histories(ref, R_s, R_i)
fig.tight_layout()
fig.savefig(figure_path("fig06_speeds.png"), dpi=120)

t_rolls = rolling_time(ref)
d_rate = np.gradient(ref.race_offset_m, t, axis=0)
display(Markdown(
    f"Races roll (|v_s| < v_reg from then on) from **{t_rolls[0]:.3f} s** (TDB1) and **{t_rolls[1]:.3f} s** "
    f"(TDB2). The rotor loses only {rad_s_to_rpm(omega0 - ref.rotor_speed_rad_s[-1]):.1f} rpm: friction decelerates it only "
    f"while the races slip, and the paper's equations carry no drag that would keep slowing it. "
    f"Largest race-offset rate neglected in $v_s$: {np.abs(d_rate).max() * 1e3:.1f} mm/s, during impacts, while "
    f"the slip is tens of m/s (so μ = μ_k regardless); after 0.5 s it is {np.abs(d_rate[t > 0.5]).max() * 1e3:.2f} mm/s, "
    f"{100 * np.abs(d_rate[t > 0.5]).max() / ref.meta['case']['slip_velocity_reg_m_s']:.0f} % of the stick band, "
    f"so the rolling-phase friction may be off by up to that fraction of μ_s F_n — a small force that the "
    f"stuck race absorbs either way."))
late = t > 0.5
assert all(tr < 0.35 for tr in t_rolls)
assert np.all(np.abs(ref.slip_velocity_m_s[late]) < ref.meta["case"]["slip_velocity_reg_m_s"])
assert np.allclose(ref.race_speed_rad_s[-1] * R_i, ref.rotor_speed_rad_s[-1] * R_s, rtol=1e-3)  # rolling
# the mean contact force while rolling is the beam-statics share of the weight, plus the centripetal
# load of the rocking (a pendulum of amplitude theta_0 adds ~theta_0^2/4: 3-4 % at the ~20 deg of section 5)
assert np.all(Fc[late].mean(axis=0) > W_b) and np.allclose(Fc[late].mean(axis=0), W_b, rtol=0.05)

# %% [markdown]
# ### Energy budget
#
# A race spun up by friction from a driver of nearly constant speed dissipates exactly as much
# energy as it stores: $\int F_t v_s\,dt = \tfrac12 J_i\omega_i^2$. The rotor's spin energy
# therefore drops by twice what the races gain. The same friction impulse passes angular momentum
# over: $J_p\,\Delta\omega/R_s = \sum_b J_i\,\omega_{i,b}/R_i$.

# %%
E = ref.energy
E_rot_lost = 0.5 * J_p * (omega0 ** 2 - ref.rotor_speed_rad_s ** 2)
E_races = 0.5 * J_i * np.sum(ref.race_speed_rad_s ** 2, axis=1)
sources = {"gravity potential released": -E["gravity_potential"],
           "axial thrust work (rotor pushed onto the face)": E["work_thrust"],
           "unbalance work": E["work_unbalance"]}
sinks = {"kinetic (lateral + axial)": E["kinetic"],
         "rotor strain": E["rotor_strain"], "contact + ball-set strain": E["contact_strain"] + E["ball_strain"],
         "dissipated by damping (modal + axial face)": E["dissipated_damping"],
         "friction on the quasi-static race's translation": E["friction_on_race_translation"],
         "budget residual (integration error)": E["total"] - E["total"][0]}
fig = plots.energy_panels(t, {"rotor spin energy lost": E_rot_lost, "spin energy of both races": E_races,
                              "dissipated by friction": E["dissipated_friction"]},
                          sources, sinks, m.rotor.mass_kg * GRAVITY_M_S2 * gap * 1e3)
fig.tight_layout()
fig.savefig(figure_path("fig06_energy.png"), dpi=120)
residual = np.max(np.abs(E["total"] - E["total"][0]))
E_fall_total = m.rotor.mass_kg * GRAVITY_M_S2 * gap
display(Markdown(
    f"At 1 s: rotor spin energy lost {E_rot_lost[-1]:.1f} J, races hold {E_races[-1]:.1f} J, friction dissipated "
    f"{E['dissipated_friction'][-1]:.1f} J; gravity released {-E['gravity_potential'][-1] * 1e3:.1f} mJ, the axial "
    f"thrust did {E['work_thrust'][-1] * 1e3:.1f} mJ and the unbalance {E['work_unbalance'][-1] * 1e3:.1f} mJ of work; "
    f"damping dissipated {E['dissipated_damping'][-1] * 1e3:.1f} mJ. The friction force on the race's own "
    f"(quasi-static, micrometre) translation, which the slip speed leaves out by assumption, is "
    f"{E['friction_on_race_translation'][-1] * 1e3:.2f} mJ: the price of the massless race in energy. "
    f"With it the budget closes: the largest residual is {residual * 1e3:.2f} mJ, "
    f"{residual / E_fall_total:.1%} of the {E_fall_total * 1e3:.1f} mJ the 0.1 mm fall releases "
    f"(integration error; it shrinks with the tolerance, see tests/test_drop.py)."))
assert abs(E["dissipated_friction"][-1] / E_races[-1] - 1) < 0.01
L_rotor = J_p * (omega0 - ref.rotor_speed_rad_s[-1]) / R_s
L_races = J_i * np.sum(ref.race_speed_rad_s[-1]) / R_i
assert abs(L_races / L_rotor - 1) < 1e-3
assert residual < 0.02 * E_fall_total
assert abs(E["friction_on_race_translation"][-1]) < 0.05 * E_fall_total

# %% [markdown]
# ## 3 · The paper's numbers beside ours
#
# ### What a 0.1 mm drop can produce: an estimate by hand
#
# Each journal hits its race at the free-fall speed $v = \sqrt{2 g c}$ and carries roughly its
# static share $m_b$ of the rotor mass, the share that beam statics gives from the centre of
# mass. All of $\tfrac12 m_b v^2$ must go into the Hertzian springs in series: the contact of
# Eq. 5 ($F_n \propto \delta^{3/2}$ at small $\delta$) and the ball set of Eqs. 14–20
# ($Q_j \propto \delta_j^{3/2}$). Gravity keeps working while the springs compress, by
# $m_b g\,(\delta_c + d)$, so the peak force is where the stored energy
# $V(F) = V_c(\delta_c(F)) + V_b(d(F))$ equals $\tfrac12 m_b v^2 + m_b g\,(\delta_c(F) + d(F))$. Both strain energies come in
# closed form from `rotordrop.drop.energy`, and the ball-set deflection from
# `bearing.static_deflection`. The loads that stay on are small beside this: the weight
# $m g$ = 314 N and the unbalance $m e\omega^2$ = 142 N.

# %%
m_paper = m.rotor.mass_kg                                   # Table 2: 32 kg
v_imp = math.sqrt(2 * GRAVITY_M_S2 * gap)
E_fall = 0.5 * m_b * v_imp ** 2
F_u = m_paper * m.operation.eccentricity_m * omega0 ** 2
spring = series_spring(m)                                   # contact and ball set in series, tabulated
F_tab, V_tab = spring.force_N, spring.energy_J
F_est = impact_force_estimate(m, rotor=rotor, spring=spring)
F_est_no_gravity = impact_force_estimate(m, gravity_work=False, rotor=rotor, spring=spring)
assert abs(F_u - 142.0) < 0.5 and abs(m_paper * GRAVITY_M_S2 - 314.0) < 0.5

rig, w_rig = simulate_timed(DropCase(t_end_s=0.012, n_modes=2, mu_kinetic=0.0, mu_static=0.0, eccentricity_m=0.0))
flx, w_flx = simulate_timed(DropCase(t_end_s=0.012, mu_kinetic=0.0, mu_static=0.0, eccentricity_m=0.0))
first_rig = [first_impact(rig)[k].peak_N for k in range(2)]
first_flx = [first_impact(flx)[k].peak_N for k in range(2)]

phases = np.arange(8) * np.pi / 4
ph_runs = [simulate_timed(DropCase(t_end_s=0.25, drop_phase_rad=float(p))) for p in phases]
ph_peak = np.array([[r.peaks()[f"peak_Fc_TDB{k + 1}_N"] for k in range(2)] for r, _ in ph_runs])
ph_maxy = np.array([[r.peaks()[f"max_y_TDB{k + 1}_m"] for k in range(2)] for r, _ in ph_runs])
w_ph = sum(w for _, w in ph_runs)

per_tdb = [  # (quantity, TDB1, TDB2)
    ("static mass share $m_b$ [kg] (beam statics)", *(f"{v:.2f}" for v in m_b)),
    ("static load $m_b g$ [N]", *(f"{v:.0f}" for v in W_b)),
    ("unbalance share $m_b e\\omega^2$ [N]", *(f"{v:.0f}" for v in m_b * m.operation.eccentricity_m * omega0 ** 2)),
    ("impact speed $\\sqrt{2gc}$ [mm/s]", f"{v_imp * 1e3:.1f}", f"{v_imp * 1e3:.1f}"),
    ("impact energy $\\tfrac12 m_b v^2$ [mJ]", *(f"{v * 1e3:.1f}" for v in E_fall)),
    ("**estimate**: series-spring force storing that energy and gravity's work during the compression [N]",
     *(f"{v:.0f}" for v in F_est)),
    ("the same without gravity's work [N]", *(f"{v:.0f}" for v in F_est_no_gravity)),
    ("sim: rigid rotor ($n$ = 2), no friction, no unbalance, first impact [N]", *(f"{v:.0f}" for v in first_rig)),
    ("sim: flexible rotor, no friction, no unbalance, first impact [N]", *(f"{v:.0f}" for v in first_flx)),
    ("sim: reference drop, first impact [N]", *(f"{v:.0f}" for v in first)),
    ("sim: reference drop, peak over 1 s [N]", f"{pk['peak_Fc_TDB1_N']:.0f}", f"{pk['peak_Fc_TDB2_N']:.0f}"),
    ("sim: peak over 0.25 s, 8 unbalance phases, min–max [N]",
     *(f"{ph_peak[:, k].min():.0f}–{ph_peak[:, k].max():.0f}" for k in range(2))),
    ("synchronous whirl around the whole clearance, $m_b c\\,\\omega^2$ [N]", *(f"{v:.0f}" for v in m_b * gap * omega0 ** 2)),
]
display(Markdown(markdown_table(["", "TDB1 (front)", "TDB2 (rear)"], per_tdb)))
print("rigid-rotor first impact / estimate: " + " / ".join(f"{q:.3f}" for q in np.array(first_rig) / F_est)
      + "   (without gravity's work: " + " / ".join(f"{q:.3f}" for q in np.array(first_rig) / F_est_no_gravity) + ")")
# the rigid rotor lands where the estimate says (within the pitch coupling of two simultaneous impacts)
assert np.all(np.abs(np.array(first_rig) / F_est - 1) < 0.25)
# rotor flexibility softens the first impact: the journal decelerates before the rest of the rotor does
assert np.all(np.array(first_flx) < 0.75 * np.array(first_rig))
# every peak we see is of the order of the estimate, never tens of kN
assert np.all(ph_peak > 0.5 * F_est) and np.all(ph_peak < 1.2 * F_est) and ph_peak.max() < 3e3

# %% [markdown]
# The rigid rotor's first impact agrees with the hand estimate to the difference the next line
# prints: gravity's work during the compression adds a good part of it (compare the two estimate
# rows), and the rest is two simultaneous impacts on a rotor that can also pitch, which do not
# split the mass exactly by statics. The **flexible** rotor hits only half to two thirds as hard. Its
# first bending mode (531 Hz free-free) is slower than the ~1 ms impact, so the journal stops
# before the rest of the rotor feels it, and part of the energy goes into bending. Friction and
# unbalance hardly change the first impact. Later bounces reach up to ~2.4 kN, depending on the
# unbalance phase at touchdown. The bouncing is chaotic (§4), so a single peak is a sample, not
# a converged number.
#
# ### What the paper's numbers would need

# %%
paper_F = [("peak_Fc_TDB1", "Fig. 10 text, front"), ("peak_Fc_TDB2", "Fig. 10 text, rear"),
           ("peak_Fc_TDB1_nosupport_fig12", "Fig. 12 text, TDB1"), ("peak_Fc_TDB2_nosupport_fig12", "Fig. 12 text, TDB2"),
           ("peak_Fc_conclusions_nosupport", "Conclusions")]
C_dyn = dynamic_load_rating(b.n_balls, b.ball_diameter_m, b.pitch_diameter_m)
need = {key: force_requirement(m, paper[key]["value"], spring) for key, _ in paper_F}
display(Markdown(markdown_table(
    ["paper value", "F [N]", "Eq. 5 penetration [µm]", "ball-set deflection [µm]", "shaft y, series [mm]",
     "shaft y, Eq. 5 alone [mm]", "largest ball load [kN]", "energy stored [J]", "× the front impact energy",
     "impact speed needed [m/s]"],
    [(where, f"{paper[key]['value']:.4g}", f"{q['penetration_m'] * 1e6:.1f}", f"{q['ball_deflection_m'] * 1e6:.0f}",
      f"{(gap + q['penetration_m'] + q['ball_deflection_m']) * 1e3:.3f}", f"{(gap + q['penetration_m']) * 1e3:.3f}",
      f"{q['largest_ball_load_N'] / 1e3:.3g}", f"{q['energy_J']:.3g}", f"{q['energy_J'] / E_fall[0]:.3g}",
      f"{math.sqrt(2 * q['energy_J'] / m_b[0]):.3g}") for (key, where), q in zip(paper_F, need.values())])))
rows = []
for k in range(2):
    y_p = paper[f"max_y_TDB{k + 1}"]["value"]
    F_ser = float(np.interp(y_p - gap, spring.compression_m, F_tab))
    F_eq5 = contact.normal_force(y_p - gap, m.contact.E_Pa, m.contact.contact_length_m, gap)
    rows.append((f"TDB{k + 1}", f"{y_p * 1e3:.3f}", f"{pk[f'max_y_TDB{k + 1}_m'] * 1e3:.4f}", f"{F_ser / 1e3:.2f}",
                 f"{F_eq5 / 1e3:.1f}", f"{float(np.interp(F_ser, F_tab, V_tab)) / E_fall[k]:.3g}"))
display(Markdown(markdown_table(
    ["TDB", "paper max y [mm]", "ours [mm]", "force for the paper's y, series [kN]",
     "force for the paper's y, Eq. 5 alone [kN]", "energy for it / impact energy"], rows)))
display(Markdown(
    f"Spin energy of the rotor $\\tfrac12 J_p\\Omega_0^2$ = {0.5 * J_p * omega0 ** 2 / 1e3:.1f} kJ "
    f"(with Table 2's $I_r$ = 0.795 kg m² read as polar: {0.5 * 0.795 * omega0 ** 2 / 1e6:.2f} MJ); "
    f"ISO 281 dynamic load rating of the bearing C = {C_dyn / 1e3:.1f} kN."))
assert need["peak_Fc_TDB1_nosupport_fig12"]["energy_J"] > 20 * E_fall[0]
assert need["peak_Fc_TDB1"]["energy_J"] > 500 * E_fall[0]
assert need["peak_Fc_conclusions_nosupport"]["penetration_m"] > 50 * gap

# %% [markdown]
# ### Paper versus ours, and why they differ
#
# | quantity | paper | ours (reference drop) |
# |---|---|---|
# | max $y$, front / rear | 0.121 / 0.159 mm | see the table above: gap + ~11 µm at both |
# | peak contact force, Fig. 10 text | 121 / 103 kN | ~1.6–1.9 kN (1.6–2.4 kN over unbalance phases) |
# | peak contact force, Fig. 12 text, "without support" | 18.07 / 14.19 kN | same |
# | peak contact force, Conclusions | 1.807e7 N | same |
#
# * **The paper quotes three different forces for one drop.** 121/103 kN (Fig. 10), 18.07/14.19
#   kN (Fig. 12, "without support") and 1.807e7 N (Conclusions) are not the same number in other
#   units. 1.807e7 N is the Fig. 12 value times 1000 (most likely a kN/N slip). It would need a
#   6 mm penetration, more than 60 gaps, and 84 kJ: practically all of our rotor's spin energy.
#   It is not a contact force.
# * **None of them fits a 0.1 mm drop.** The fall across the gap releases $mgc$ = 31.4 mJ for the
#   whole rotor, 14–17 mJ per bearing by each bearing's share of the weight (the table above). Storing
#   18 kN in the series spring takes 0.42 J (24× as much), and 121 kN takes 10 J (600×), the
#   equivalent of an impact at 1.1 m/s, i.e. a drop of about 60 mm. The unbalance (142 N) and the weight
#   (314 N) are two orders of magnitude below these forces, and a synchronous whirl around the
#   whole clearance would give only 5–6 kN. Only the 89 kJ of spin energy is large enough, and
#   turning it into lateral energy takes a backward whirl, which the paper says did not happen
#   and which this drop does not show (§5). **So these forces cannot come from the paper's drop
#   as it bounces and rolls.** They can come from the same equations once the rotor whirls:
#   at higher friction or with a seized race the drop goes into dry-friction backward whirl and
#   reaches 12–27 kN, and with a seized race it passes 18 kN at ~29 ms (§5b; the regime maps
#   are in notebook 11).
# * **The paper's forces and displacements do fit each other, in part.** Through our series
#   spring, 18.07 kN puts the shaft at y = 0.157 mm, the paper's rear-TDB maximum (0.159 mm).
#   Eq. 5 alone (no ball-set compliance) gives 0.157–0.164 mm for 103–121 kN as well. The
#   paper's front maximum, 0.121 mm, needs about 4 kN and twice the impact energy: a harder
#   bounce than any we see (our peaks reach 2.4 kN), but of the same order. The rear 0.159 mm
#   needs 19 kN and 31 times the impact energy, which the drop does not supply.
#   §3 of the paper says the contact force enters "in the next iteration" once the displacement
#   exceeds the gap. We ran that reading too (`rotordrop.drop.lagged`, §5b): a fixed step with
#   every force lagged one step converges to our first impact at small steps and, at large steps,
#   either blows up (the flexible rotor, beyond its stability limit) or, for the rigid rotor,
#   gives forces of the Fig. 12 size — not 100 kN.
# * **Front versus rear.** The paper explains its larger rear displacement by an unbalance
#   "more tilted toward the rear TDB". Table 2 gives only one eccentricity, so we apply it
#   uniformly (a static unbalance; ASSUMPTION in `[operation]`), and the two TDBs then behave
#   alike. The paper's own Table 6 also lists the same maximum y (0.120 mm) for both TDBs in
#   every support design.
# * **What else is ours, not the paper's.** $L$ = 13 mm in Eq. 5 (the force scales with $L$),
#   $\mu_k = 0.1$ and $\mu_s = 0.15$, the stepped rotor geometry behind Table 2's mass and
#   inertia, $\zeta = 0.005$. None of them is tuned, and none of them changes the energy
#   argument above: that one needs only $m$, $g$, $c$ and Hertzian springs.

# %% [markdown]
# ## 4 · Convergence
#
# All convergence runs are 0.25 s long (0.4 s for the friction band, so that the rolling phase
# is included); the step counts and wall times are measured here.
#
# ### Tolerance
#
# `rtol` from 1e-4 to 1e-7, with `atol_m` scaled alike (1e-5 m × rtol; the default pair is
# 1e-5 / 1e-10 m; the optional `integrator="lawson"` defaults to 1e-6 / 1e-11 m).

# %%
T_CONV = 0.25
tol_runs = {rt: simulate_timed(DropCase(t_end_s=T_CONV, rtol=rt, atol_m=rt * 1e-5)) for rt in (1e-4, 1e-5, 1e-6, 1e-7)}
W_SHORT = 0.03                               # first impact and its rebounds
tight = tol_runs[1e-7][0]


rows = []
for rt, (r, w) in tol_runs.items():
    p = r.peaks()
    err = max(abs(impact_peak(r, W_SHORT)[k] / impact_peak(tight, W_SHORT)[k] - 1) for k in range(2))
    rows.append(f"| {rt:.0e} | {r.stats['steps']} | {r.stats['rejected']} | {w:.2f} ({r.stats['wall_s']:.2f}) | "
                f"{impact_peak(r, W_SHORT)[0]:.1f} / {impact_peak(r, W_SHORT)[1]:.1f} | {100 * err:.3f} % | "
                f"{p['peak_Fc_TDB1_N']:.0f} / {p['peak_Fc_TDB2_N']:.0f} | "
                f"{p['max_y_TDB1_m'] * 1e6:.2f} / {p['max_y_TDB2_m'] * 1e6:.2f} |")
display(Markdown(
    f"| rtol | steps | rejected | wall (integrator) [s] | peak $F_c$ in the first {W_SHORT * 1e3:.0f} ms, TDB1 / TDB2 [N] | "
    f"vs rtol 1e-7 | peak $F_c$ over {T_CONV} s [N] | max y over {T_CONV} s [µm] |\n"
    "|---|---|---|---|---|---|---|---|\n" + "\n".join(rows)))
err_default = max(abs(impact_peak(tol_runs[DropCase().rtol][0], W_SHORT)[k] / impact_peak(tight, W_SHORT)[k] - 1) for k in range(2))
assert err_default < 0.02                    # the accuracy target, on the short window

# %% [markdown]
# On the short window the default tolerance matches the 100× tighter run to a small fraction of
# a percent. The default explicit scheme is held by the stability cap of the stiffest mode at
# rtol ≥ 1e-5, so its steps barely change with the tolerance. The optional Lawson integrator
# (`integrator="lawson"`) carries the modes exactly, so its error estimate sets the steps and they
# grow as the tolerance tightens, which is why it needs the tighter default for the same accuracy
# (`tests/test_speed.py` checks the two against each other). Over 0.25 s the peak itself moves by tens of percent between tolerances, and the
# figure below shows why: tolerance-sized differences grow until, by ~0.04 s, two runs are
# different trajectories. The bouncing phase is chaotic. This is a property of the physics: an
# impact against a convex race turns a small difference in position into a larger difference
# in direction, at every bounce. What converges is the short-window peak, the bound on $y$
# (gap + ~11–14 µm) and the statistics (peaks of order 2 kN, rolling after ~0.2 s). A single
# "peak of the drop" does not converge.

# %% [markdown]
# ### Mode count

# %%
mode_list = sorted({2, 4, 6, n_default, 8, 10})
mode_runs = {n: simulate_timed(DropCase(t_end_s=T_CONV, n_modes=n)) for n in mode_list}
rows = []
for n, (r, w) in mode_runs.items():
    p = r.peaks()
    fi = [first_impact(r)[k].peak_N for k in range(2)]
    rows.append(f"| {n}{' (default)' if n == n_default else ''} | {ff[n - 1]:.0f} | {r.stats['steps']} | "
                f"{w:.2f} ({r.stats['wall_s']:.2f}) | "
                f"{fi[0]:.0f} / {fi[1]:.0f} | {p['peak_Fc_TDB1_N']:.0f} / {p['peak_Fc_TDB2_N']:.0f} | "
                f"{p['max_y_TDB1_m'] * 1e6:.2f} / {p['max_y_TDB2_m'] * 1e6:.2f} | {' / '.join(classify(r).label)} |")
display(Markdown(
    f"| modes per plane | highest kept [Hz] | steps | wall (integrator) [s] | first impact TDB1 / TDB2 [N] | "
    f"peak over {T_CONV} s [N] | max y [µm] | regime |\n|---|---|---|---|---|---|---|---|\n" + "\n".join(rows)))
assert classify(mode_runs[2][0]).label == ("backward_whirl", "backward_whirl")     # the rigid rotor whirls
assert set(classify(mode_runs[n_default][0]).label) <= {"bouncing", "rolling"}      # the flexible one does not
fi_def = np.array([first_impact(mode_runs[n_default][0])[k].peak_N for k in range(2)])
fi_10 = np.array([first_impact(mode_runs[10][0])[k].peak_N for k in range(2)])
assert np.all(np.abs(fi_def / fi_10 - 1) < 0.04)
for n in mode_list:
    if n >= 6:
        for k in range(2):
            assert abs(mode_runs[n][0].peaks()[f"max_y_TDB{k + 1}_m"] - mode_runs[10][0].peaks()[f"max_y_TDB{k + 1}_m"]) < 3e-6

# %% [markdown]
# The plain modal basis misses the local flexibility of the shaft at the TDB that the dropped
# modes carry. `DropCase(residual_flexibility=True)` adds one Ritz vector per TDB and plane with
# exactly that static flexibility (`fe.modal_reduction(residual_nodes=...)`, notebook 01):

# %%
res_runs = {n: simulate_timed(DropCase(t_end_s=0.012, n_modes=n, residual_flexibility=True)) for n in (5, n_default, 10)}
plain_runs = {n: simulate_timed(DropCase(t_end_s=0.012, n_modes=n)) for n in (5, n_default, 10, 14)}
# peak over 12 ms as recorded: only the first impact happens by then
plain12 = {n: r.contact_force_N.max(axis=0) for n, (r, w) in plain_runs.items()}
res12 = {n: r.contact_force_N.max(axis=0) for n, (r, w) in res_runs.items()}
rows = [f"| {n} | plain | {plain12[n][0]:.0f} / {plain12[n][1]:.0f} | {r.stats['steps']} |" for n, (r, w) in plain_runs.items()]
rows += [f"| {n} | + residual vectors | {res12[n][0]:.0f} / {res12[n][1]:.0f} | {r.stats['steps']} |"
         for n, (r, w) in res_runs.items()]
display(Markdown("| modes per plane | basis | first impact TDB1 / TDB2 [N] | steps to 12 ms |\n|---|---|---|---|\n"
                 + "\n".join(rows)))
conv = res12[10]
assert np.all(np.abs(res12[n_default] / conv - 1) < 0.005)   # converged with residual vectors
assert np.all(np.abs(plain12[14] / conv - 1) < 0.01)          # plain modes approach it ...
assert np.all(np.abs(plain12[n_default] / conv - 1) < 0.05)   # ... the default within 5 %

# %% [markdown]
# With the residual vectors the first impact is converged from five or seven modes on; the
# plain basis approaches the same value from above as modes are added, and the default (seven
# modes) is a few percent high. The residual vectors sit at ~12.6 kHz and cut the stable step
# by about three, so they are an option (`residual_flexibility=True`) for converged impact
# forces, not the default of the interactive drop.
#
# The rigid rotor ($n$ = 2) nearly doubles the first impact, and over the 0.25 s it does more:
# it goes into dry-friction backward whirl (column "regime", from `classify`), which is why its
# peak force and largest $y$ in the table are of the size the paper quotes for Fig. 12 (tens of
# kN, ~0.15 mm). A rigid rotor — the paper's choices of no gyroscopics and a coarse rotor go the
# same way — whirls where the flexible one bounces and rolls (notebook 11 maps it). Four modes
# still overestimate the first impact
# by about 30 % (TDB1): the bending that softens the impact needs more than the first two
# bending modes (531 and 948 Hz). From six
# modes on, the first impact settles to within a few percent and the largest $y$ to within a
# few µm. The default (every mode below 5 kHz) is within 3 % of ten modes. More modes cost
# steps, because the stability cap $h \le 1/\omega_\text{max}$ shrinks with the stiffest kept
# mode.
#
# ### Friction regularisation

# %%
T_FR = 0.4
vreg_runs = {v: simulate_timed(DropCase(t_end_s=T_FR, slip_velocity_reg_m_s=v)) for v in (0.2, 0.05, 0.01, 0.003)}
rows = []
for v, (r, w) in vreg_runs.items():
    p = r.peaks()
    fi = [first_impact(r)[k].peak_N for k in range(2)]
    roll = [float(r.t[np.argmax(r.race_speed_rad_s[:, k] * R_i >= 0.99 * r.rotor_speed_rad_s * R_s)]) for k in range(2)]
    ratio = r.race_speed_rad_s[-1] * R_i / (r.rotor_speed_rad_s[-1] * R_s)
    rows.append(f"| {v} | {r.stats['steps']} | {r.stats['rejected']} | {w:.2f} ({r.stats['wall_s']:.2f}) | "
                f"{fi[0]:.0f} / {fi[1]:.0f} | "
                f"{p['peak_Fc_TDB1_N']:.0f} / {p['peak_Fc_TDB2_N']:.0f} | {roll[0]:.3f} / {roll[1]:.3f} | "
                f"{ratio[0]:.5f} / {ratio[1]:.5f} | {rad_s_to_rpm(r.rotor_speed_rad_s[-1]):.1f} |")
display(Markdown(
    f"| $v_{{reg}}$ [m/s] | steps | rejected | wall (integrator) [s] | first impact [N] | peak over {T_FR} s [N] | "
    f"race at 99 % of rolling [s] | $\\omega_i R_i / \\omega R_s$ at {T_FR} s | rotor [rpm] |\n"
    "|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows)))
v_ref = vreg_runs[0.003][0]
for v, (r, _) in vreg_runs.items():
    for k in range(2):
        assert abs(first_impact(r)[k].peak_N / first_impact(v_ref)[k].peak_N - 1) < 0.01
    assert np.allclose(r.race_speed_rad_s[-1] * R_i, r.rotor_speed_rad_s[-1] * R_s, rtol=2e-3)
    assert abs(r.rotor_speed_rad_s[-1] / v_ref.rotor_speed_rad_s[-1] - 1) < 1e-4

# %% [markdown]
# While the surfaces slip at tens of m/s, any band of a few cm/s leaves $\mu = \mu_k$ exactly,
# so the impacts and the spin-up do not depend on $v_\text{reg}$. The peaks come out the same to
# the digit until the runs' chaotic paths part. The band matters only once the races roll. Then
# it sets how closely the race follows the shaft (residual slip ≈ needed $\mu/\mu_s$ ×
# $v_\text{reg}$, a small fraction of a mm/s), and what that costs. At 0.003 m/s the stick-band
# rate exceeds the stability cap, and the integrator needs more, rejected steps in the rolling
# phase. The default 0.05 m/s is converged for every quantity shown here.

# %%
fig, axs = plt.subplots(1, 3, figsize=(15, 4.2))
ax = plots.divergence_from(tight, {f"rtol {rt:.0e}": tol_runs[rt][0] for rt in (1e-4, 1e-5, 1e-6)}, T_CONV, ax=axs[0])
ax.axvline(W_SHORT, color="k", ls=":", lw=0.8)
ax.set_ylabel("|y − y(rtol 1e-7)| at TDB1 [m]")
ax.set_title("chaotic bouncing: runs part after ~0.04 s\n(floor ~1e-7 m: linear interpolation)")
ax.legend(fontsize=8)
ax = axs[1]
ns = np.array(mode_list)
for k in range(2):
    ax.plot(ns, [first_impact(mode_runs[n][0])[k].peak_N for n in ns], "o-", color=f"C{k}", label=f"first impact TDB{k + 1}")
    ax.plot(ns, [mode_runs[n][0].peaks()[f"peak_Fc_TDB{k + 1}_N"] for n in ns], "x--", color=f"C{k}",
            label=f"peak over {T_CONV} s TDB{k + 1}")
ax.axvline(n_default, color="k", ls=":", lw=0.8)
ax.set_xlabel("modes per plane")
ax.set_ylabel("contact force [N]")
ax.set_title("mode count")
ax.legend(fontsize=8)
ax = axs[2]
vs = np.array(list(vreg_runs))
ax.loglog(vs, [vreg_runs[v][0].stats["steps"] for v in vs], "o-", label="accepted steps")
ax.loglog(vs, [vreg_runs[v][0].stats["rejected"] + 1 for v in vs], "x--", label="rejected steps + 1")
ax.axvline(m.contact.slip_velocity_reg_m_s, color="k", ls=":", lw=0.8)
ax.set_xlabel("stick band $v_{reg}$ [m/s]")
ax.set_ylabel(f"steps for {T_FR} s")
ax.set_title("cost of the friction regularisation")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(figure_path("fig06_convergence.png"), dpi=120)

# %% [markdown]
# ## 5 · Whirl: bouncing, forward or backward?
#
# We use three indicators, all computed from the result arrays (the shaft velocity is
# `np.gradient` of the displacement):
#
# * the **whirl angle** $\psi = \operatorname{atan2}(y, x)$, unwrapped. A forward whirl turns it
#   with the spin (+z, counter-clockwise), a backward whirl against it, by many turns per second.
# * the **orbital angular momentum** $h = x\dot y - y\dot x$, normalised by $c^2\omega$. That ratio
#   is +1 for a synchronous forward whirl around the clearance circle and strongly negative for
#   dry-friction backward whirl, and about zero for bouncing.
# * the **contact fraction** of time per window, and the race surface speed against the shaft
#   surface speed (rolling without slip, §2).

# %%
wh = whirl_history(ref, gap)
turns, h_norm, frac, psi_late = wh["turns"], wh["h_norm"], wh["contact_fraction"], wh["psi_settled_deg"]
f_rock, f_pend, spin_turns = wh["rocking_hz"], wh["pendulum_hz"], wh["spin_turns"]
fig = plots.whirl_angle_and_contact(wh)
fig.tight_layout()
fig.savefig(figure_path("fig06_whirl.png"), dpi=120)
display(Markdown(
    f"From first contact to 1 s: net whirl {turns[0]:+.3f} / {turns[1]:+.3f} turns (the rotor turns "
    f"{spin_turns:.0f} times); normalised orbital angular momentum $\\langle h\\rangle/(c^2\\omega)$ = "
    f"{h_norm[0]:+.1e} / {h_norm[1]:+.1e}; contact fraction in the first 50 ms "
    f"{frac[:, :5].mean(axis=1).round(2)}, after 0.5 s {frac[:, 50:].mean(axis=1).round(3)}; after 0.5 s the "
    f"journals sit at mean ψ = {psi_late.mean(axis=0).round(1)} ° and rock by at most "
    f"±{np.abs(psi_late + 90).max(axis=0).round(1)} ° at {f_rock:.1f} Hz, against $\\sqrt{{g/c}}/2\\pi$ = "
    f"{f_pend:.1f} Hz for a pendulum of length c."))

# %% [markdown]
# **Verdict: bouncing, then rolling at the bottom of the races. No forward and no backward
# whirl.** This matches the paper's words ("did not undergo any forward or backward whirl …
# bounce erratically"). From first contact on, the contact point makes a small fraction of one
# turn in 1 s, while a whirl would make many turns per second: with the spin for a forward
# whirl, against it for a backward one. The orbital angular momentum is about 1e-3 of a
# synchronous whirl's. While the races slip, friction on a shaft spinning +z pushes it towards
# −x, up the left side of the race; the bounces scatter it over the lower half of the
# clearance. Once the races roll with the shaft, the friction that could drive a backward whirl
# is gone. The journals then rock about ψ = −90° like a ball in a bowl: a pendulum of length
# $c$. Nothing damps that motion (Eq. 5 has no damping and rolling has no resistance), so it
# keeps the energy the bounces leave behind. With $\mu$ = 0.1–0.15 and a rigid housing this drop
# never gets near the whirl regime.

# %%
assert np.all(np.abs(turns) < 0.25)                     # no whirl: a fraction of a turn in 1 s
assert np.all(np.abs(h_norm) < 0.01)                    # << 1 (synchronous forward whirl)
assert np.all(frac[:, :5].mean(axis=1) < 0.6)           # bouncing at first
assert np.all(np.mean(Fc[late] > 0, axis=0) > 0.98)     # (almost) permanent contact once rolling
assert np.all(np.abs(psi_late + 90).max(axis=0) < 45)   # at the bottom of the race (31-36 deg: trajectory detail) ...
assert np.all(np.abs(psi_late + 90).mean(axis=0) < 15)  # ... rocking about it
assert abs(f_rock / f_pend - 1) < 0.05                  # rocking like a pendulum of length c

# %% [markdown]
# ## 5b · When the same equations whirl
#
# The reference drop does not whirl, but its equations can. Raise the friction (a worn, dry race,
# $\mu_k$ = 0.3) or seize the race (its spin inertia set to 1 kg m², so friction cannot spin it up)
# and the contact point starts to run *against* the spin: dry-friction backward whirl, the shaft
# rolling or slipping around the inside of the race with the friction force feeding the orbit
# from the spin energy. The drop then ends only for a physical reason: here the shaft reaches the
# magnetic bearings' 0.2 mm air gap (twice the TDB gap, as §2.1.1 of the paper says is typical),
# where a real machine would rub its AMB stators. `classify` (in `rotordrop.drop.diagnostics`) gives
# the regime and the whirl speed over spin speed in the last half of each run.

# %%
seized_machine = dataclasses.replace(m, bearing=dataclasses.replace(b, inner_race_inertia_kg_m2=1.0))
whirl_free, w_wf = simulate_timed(DropCase(mu_kinetic=0.3, t_end_s=0.3))
whirl_seized, w_ws = simulate_timed(DropCase(machine=seized_machine, mu_kinetic=0.3, t_end_s=0.2))
# the paper's own model choices on the reference drop (mu_k 0.1, free race): no gyroscopics, no damping
paper_like, w_pl = simulate_timed(DropCase(t_end_s=0.3, gyroscopic=False, modal_damping_ratio=0.0))
rows = []
for name, r in (("free race, μ_k 0.3", whirl_free), ("seized race, μ_k 0.3", whirl_seized),
                ("reference μ_k 0.1, no gyroscopics, no damping", paper_like)):
    c = classify(r)
    over18 = r.t[np.argmax(r.contact_force_N.max(axis=1) > 18e3)] if r.contact_force_N.max() > 18e3 else None
    rows.append(f"| {name} | {' / '.join(c.label)} | {c.whirl_speed_ratio[0]:+.2f} / {c.whirl_speed_ratio[1]:+.2f} | "
                f"{r.contact_force_N[:, 0].max() / 1e3:.1f} / {r.contact_force_N[:, 1].max() / 1e3:.1f} | "
                f"{'—' if over18 is None else f'{over18 * 1e3:.1f} ms'} | {r.stopped or 'ran to the end'} |")
display(Markdown("| drop | regime TDB1 / TDB2 | whirl speed / spin | max force [kN] | past 18 kN at | end |\n"
                 "|---|---|---|---|---|---|\n" + "\n".join(rows)))
assert classify(whirl_free).label == ("backward_whirl", "backward_whirl")
assert all(-0.5 < w < -0.3 for w in classify(whirl_free).whirl_speed_ratio)
assert whirl_seized.stopped is not None and "air gap" in whirl_seized.stopped
assert whirl_seized.contact_force_N.max() > 18e3
# without gyroscopics and damping the flexible rotor at the paper's friction bounces harder, and its orbit
# drifts against the spin, but it is not yet a sustained whirl in contact (classify: bouncing)
assert set(classify(paper_like).label) <= {"bouncing", "rolling"}
assert paper_like.contact_force_N.max() > 1.2 * ref.contact_force_N.max()

# %% [markdown]
# **The paper's "next iteration" reading.** A fixed step with every force lagged by one step
# (`simulate_lagged`, semi-implicit Euler on the same right-hand side), over 0.1 s of the reference
# drop, for the flexible rotor and for the paper's own choices — no gyroscopics, no damping, and a
# rigid rotor:

# %%
lag_rows = []
lag = {}
for label, fields in (("flexible", {}), ("rigid, no gyroscopics, no damping",
                                         dict(n_modes=2, gyroscopic=False, modal_damping_ratio=0.0))):
    for dt in (1e-6, 1e-5, 5e-5, 1e-4):
        r = simulate_lagged(DropCase(t_end_s=0.1, **fields), dt_s=dt)
        lag[(label, dt)] = r
        pk_l = r.stats["peak_contact_force_N"]
        lag_rows.append(f"| {label} | {dt * 1e6:.0f} | {pk_l[0] / 1e3:.2f} / {pk_l[1] / 1e3:.2f} | "
                        f"{r.stopped or 'ran to the end'} |")
display(Markdown("| rotor | fixed step [µs] | peak force over 0.1 s [kN] | end |\n|---|---|---|---|\n"
                 + "\n".join(lag_rows)))
# small steps converge to the adaptive engine's first-impact size; no step gives 100 kN-class forces
assert max(lag[("flexible", 1e-6)].stats["peak_contact_force_N"]) < 2.5e3
assert all(max(r.stats["peak_contact_force_N"]) < 1e5 for r in lag.values())
assert lag[("flexible", 1e-4)].stopped is not None          # beyond the explicit stability limit

# %% [markdown]
# Dropping gyroscopics and damping, as the paper did, makes the reference drop bounce harder (third row)
# and its orbit drift backwards, short of a sustained whirl in contact.
#
# So: the paper's 18 kN is the force level of a whirling drop (free race at high friction, a
# seized race, or a rigid rotor), and of the rigid rotor integrated with a lagged contact at a
# coarse step; its 121 kN needs a whirl that grows past the AMB air gap, which ends a real drop
# first. Notebook 11 turns this into probabilities over drop phase, friction and support.
#
# ## 6 · The numbers this notebook claims

# %%
claims = [
    ("max y, TDB1 / TDB2 [mm]", f"{pk['max_y_TDB1_m'] * 1e3:.4f} / {pk['max_y_TDB2_m'] * 1e3:.4f}", "0.121 / 0.159"),
    ("peak contact force over 1 s, TDB1 / TDB2 [kN]", f"{pk['peak_Fc_TDB1_N'] / 1e3:.2f} / {pk['peak_Fc_TDB2_N'] / 1e3:.2f}",
     "121 / 103 (Fig. 10); 18.07 / 14.19 (Fig. 12); 18 070 = 1.807e7 N (Concl.)"),
    ("first impact, TDB1 / TDB2 [kN]", f"{first[0] / 1e3:.2f} / {first[1] / 1e3:.2f}", "—"),
    ("hand estimate ½ m_b v² into the series spring [kN]", f"{F_est[0] / 1e3:.2f} / {F_est[1] / 1e3:.2f}", "—"),
    ("races rolling after [s]", f"{t_rolls[0]:.3f} / {t_rolls[1]:.3f}", "—"),
    ("rotor speed after 1 s [rpm]", f"{rad_s_to_rpm(ref.rotor_speed_rad_s[-1]):.1f}", "—"),
    ("whirl, reference drop", "none: bouncing, then rolling at the bottom", "none: erratic bouncing"),
    ("whirl, μ_k 0.3 free race / seized race", "backward whirl (§5b)", "—"),
    ("peak error, rtol 1e-5 vs 1e-7, first 30 ms", f"{100 * err_default:.3f} %", "—"),
    ("wall time of the 1 s reference drop [s]", f"{wall_ref:.2f}", "—"),
]
display(Markdown("| quantity | ours | paper |\n|---|---|---|\n" + "\n".join(f"| {a} | {b_} | {c} |" for a, b_, c in claims)))
for k in range(2):
    y_max = pk[f"max_y_TDB{k + 1}_m"]
    assert gap < y_max < gap + 15e-6                     # gap + penetration + ball-set deflection
    assert y_max < gap + np.interp(2.5e3, F_tab, spring.compression_m)                       # consistent with the peak forces through the series spring
    assert 1.2e3 < pk[f"peak_Fc_TDB{k + 1}_N"] < 3.0e3
assert ref.rotor_speed_rad_s[-1] < omega0 and ref.rotor_speed_rad_s[-1] > 0.99 * omega0
total_wall = wall_ref + w_rig + w_flx + w_ph + sum(w for _, w in tol_runs.values()) + \
    sum(w for _, w in mode_runs.values()) + sum(w for _, w in vreg_runs.values())
print(f"simulation wall time in this notebook: {total_wall:.1f} s")

# %% [markdown]
# ## Exercises
#
# Try each before opening its solution (the folded cells below; they run with the tests).
#
# **1 (derive).** Per bearing, the journal's share of the weight $m_b g$ falls across the gap $c$.
# Model the contact and ball set in series as one linear spring $K_b$ and derive the first peak
# force including the work of gravity during the compression:
# $F = m_b g\,\bigl(1 + \sqrt{1 + 2K_b c/(m_b g)}\bigr)$. Evaluate it for half the rotor.
#
# **2 (predict).** The unbalance force $m e \Omega^2$ is 142 N at 18 000 rpm. What is it at 9000 rpm,
# and is it ever comparable with the impact forces of this chapter?

# %% tags=["hide-cell"]
# Solution 1. Same energy balance as the axial impact of chapter 05 with F = m_b g and g = c:
# m_b g (c + d) = K_b d^2 / 2. Half the rotor on the Table 3 stiffness gives ~1.2 kN, the order of the
# simulated first impacts; the paper's 18-121 kN would need gaps of metres.
from rotordrop.thrust import first_impact_peak_force as _peak
K_b = paper["Kb"]["value"]                                  # Table 3: 1.32e8 N/m
W = 0.5 * m.rotor.mass_kg * GRAVITY_M_S2
F1 = W * (1 + np.sqrt(1 + 2 * K_b * gap / W))
print(f"linear-spring first impact for half the rotor: {F1:.0f} N")
assert abs(F1 - _peak(W, gap, K_b)) < 1e-9 * F1
assert 500 < F1 < 3000

# %% tags=["hide-cell"]
# Solution 2. Omega^2 scaling: a quarter, 36 N at 9000 rpm, against kilonewton impacts and a 314 N weight:
# the unbalance steers where the journal lands, not how hard.
Fu = m.rotor.mass_kg * m.operation.eccentricity_m * rpm_to_rad_s(18000.0) ** 2
Fu_half = m.rotor.mass_kg * m.operation.eccentricity_m * rpm_to_rad_s(9000.0) ** 2
print(f"unbalance force {Fu:.0f} N at 18000 rpm, {Fu_half:.1f} N at 9000 rpm")
assert abs(Fu - 142) < 1 and abs(Fu_half / Fu - 0.25) < 1e-12
