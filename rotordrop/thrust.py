"""Impeller thrust and the axial contact with the auxiliary bearing (paper 2.1.4, Eqs. 23-34).

Sign convention. ``+z`` is the direction of the inlet flow through the impeller eye: from the
overhung impeller at the front end of the rotor towards the rear (motor) end. A positive thrust
pushes the rotor rearwards onto the ``+z`` stop, a negative one forwards (towards the suction) onto
the ``-z`` stop; both stops are side faces of the inner ring of the TDB that carries the axial load.

Thrust (Eq. 23), every term an axial force along ``+z``::

    F_ax = F_st,in + F_sh,z + F_mom - F_h,z - F_pis

* Eq. 27 ``F_st,in = pi (r_seal,sh^2 - r_s^2) p_s``: suction pressure on the eye, hub to eye seal.
* Eqs. 24-25: radial equilibrium of the fluid in the side cavities, rotating at ``C_fc omega``,
  ``dp/dr = rho r C_fc^2 omega^2``, integrated inwards from the tip where ``p = p_d``::

      p(r) = p_d - rho omega^2 r_d^2 C_fc^2 / 2 * (1 - (r / r_d)^2)

* Eq. 26 ``F = sum p(r_i) A_i`` over ``n`` annuli of the face: the shroud face from the eye seal
  to the tip, the hub (back) face from the hub seal to the tip. ``A_i`` is the true face area,
  ``pi (r_(i+1)^2 - r_i^2) / cos(theta)`` for a face whose normal makes ``theta`` with the axis,
  ``p`` is taken at the mid radius (midpoint rule, error ``O(n^-2)``).
* Eqs. 30-31: axial and radial parts ``F cos(theta)`` and ``F sin(theta)``. The axial part is the
  projected-area integral whatever ``theta`` is; the radial part is the magnitude of the local
  resultant, which cancels around the circumference (the paper sets it to 0).
* Eq. 28 ``F_mom = m_dot (v_ax,s - v_ax,d)``: axial momentum lost by the flow, with the eye velocity
  ``v_ax,s = m_dot / (rho pi (r_eye^2 - r_s^2))``.
* Eq. 29 ``F_pis = pi/4 (D_pis^2 - D_seal,h^2) p_s``, only when ``balance_piston`` is true (the
  paper neglects it).

Pressure model. The paper evaluates Eq. 25 with Table 1's constant ``p_d``, ``p_s`` at every speed
(``pressure_model = "fixed"``). With ``"affinity"`` the pressure rise ``p_d - p_s`` scales with
``(omega / omega_ref)^2`` and the mass flow with ``|omega| / omega_ref`` (pump affinity laws), so
that a machine at rest has no rise and no thrust. Either way every term is linear in ``omega^2``
and the total is exactly ``F(omega) = F0 + F2 omega^2`` (``thrust_coefficients``).

Axial contact (Eqs. 32-34). Eq. 32 as printed, ``M_r z'' = -F_cz + K_c Delta + C z'``, repeats the
contact force (``F_cz = K_c Delta`` by Eq. 33, so the two cancel) and has no thrust; we read it as
a sign slip and use, with the rotor rigid axially::

    M_r z'' = F_ax(omega) - F_cz
    F_cz = K_c (z - g) + C z'   if z > g   (clamped at >= 0: a contact cannot pull)
    F_cz = K_c (z + g) + C z'   if z < -g  (clamped at <= 0)
    F_cz = 0                    otherwise

``g`` is the axial free play to each face. Eq. 34 is read as
``K_c = E sqrt(pi (r_2^2 - r_1^2)) / (0.96 (1 - nu^2))``: Timoshenko's mean deflection
``w = m F (1 - nu^2) / (E sqrt(A))`` of a uniformly loaded area ``A`` on an elastic half-space,
with ``m = 16 / (3 pi^1.5) = 0.96`` for a circle, applied to the annular ring face.

``axial_contact_force`` is plain scalar Python on floats (numba-compilable, never raises); every
other public function validates its input.

>>> from rotordrop.params import load_machine
>>> th = load_machine().thrust
>>> f = impeller_thrust(18000 * 2 * math.pi / 60, th)
>>> round(f.total_N, 1), round(f.momentum_N, 2)
(-248.4, 4.69)
>>> F0, F2 = thrust_coefficients(th)
>>> round(F0 + F2 * (18000 * 2 * math.pi / 60) ** 2, 1)
-248.4
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .units import RAD_S_PER_RPM
from .validation import check_int, check_real

__all__ = [
    "ThrustBreakdown", "cavity_pressure", "annulus_pressure_force", "inlet_axial_velocity",
    "impeller_thrust", "thrust_coefficients", "thrust_N", "axial_contact_stiffness",
    "axial_contact_force", "steady_axial_position", "first_impact_peak_force", "seal_radius_sensitivity",
]

RPM = RAD_S_PER_RPM               # rad/s per rpm (``rotordrop.units``)
MAX_SPEED_RAD_S = 2e5 * RPM        # the range OperationParams accepts
DEFAULT_N = 1000                   # annuli per face: midpoint error ~5e-8 of the face force


def _speed(speed_rad_s, name="speed_rad_s"):
    return check_real("thrust", name, speed_rad_s, -MAX_SPEED_RAD_S, MAX_SPEED_RAD_S,
                      hint="rotor speed in rad/s")


def _operating_point(speed_rad_s, p):
    """``(p_d, m_dot)`` at this speed under the parameter set's pressure model."""
    if p.pressure_model == "fixed":
        return p.discharge_pressure_Pa, p.mass_flow_kg_s
    s = speed_rad_s / (p.reference_speed_rpm * RPM)
    return (p.suction_pressure_Pa + (p.discharge_pressure_Pa - p.suction_pressure_Pa) * s * s,
            p.mass_flow_kg_s * abs(s))


def _swirl_coefficient(p):
    """``a`` with ``p(r) = p_d - a omega^2 (1 - (r/r_d)^2)`` (Eq. 25)."""
    return 0.5 * p.density_kg_m3 * p.tip_radius_m ** 2 * p.core_rotation_factor ** 2


def cavity_pressure(r_m, speed_rad_s, p):
    """Side-cavity pressure at radius ``r_m`` [Pa], Eq. 25 (same law on shroud and hub).

    ``r_m`` may be an array; every radius must lie in ``[0, tip_radius_m]``.

    >>> from rotordrop.params import load_machine
    >>> th = load_machine().thrust
    >>> float(cavity_pressure(th.tip_radius_m, 1000.0, th)) == th.discharge_pressure_Pa
    True
    >>> cavity_pressure(0.06, 1000.0, th)
    Traceback (most recent call last):
    ...
    ValueError: cavity_pressure.r_m = 0.06 is outside the accepted range [0, 0.05] (radius beyond the impeller tip_radius_m)
    """
    w = _speed(speed_rad_s)
    r = np.asarray(r_m, dtype=float)
    bad = ~np.isfinite(r) | (r < 0.0) | (r > p.tip_radius_m)
    if np.any(bad):
        v = r[bad].flat[0] if r.ndim else float(r)
        check_real("cavity_pressure", "r_m", float(v), 0.0, p.tip_radius_m,
                   hint="radius beyond the impeller tip_radius_m")
    pd, _ = _operating_point(w, p)
    a = _swirl_coefficient(p)
    out = pd - a * w * w * (1.0 - (r / p.tip_radius_m) ** 2)
    return out if r.ndim else float(out)


def annulus_pressure_force(r_inner_m, r_outer_m, speed_rad_s, p, n=DEFAULT_N):
    """Axial force [N] of the Eq. 25 pressure on the face ``r_inner_m <= r <= r_outer_m``.

    Eq. 26 with ``n`` annuli: ``sum p(r_mid,i) pi (r_(i+1)^2 - r_i^2)`` (the projected area; the
    face inclination cancels between Eq. 26 and Eq. 30). The midpoint rule in ``r`` is used as
    Eq. 26 is written; its error is exactly ``-a omega^2 pi (r_o^2 - r_i^2) h^2 / (4 r_d^2)`` with
    ``h = (r_o - r_i)/n``, so it converges as ``n^-2``.

    >>> from rotordrop.params import load_machine
    >>> th = load_machine().thrust
    >>> f = annulus_pressure_force(0.0, th.tip_radius_m, 0.0, th)   # at rest: p_d on the disk
    >>> round(f / (math.pi * th.tip_radius_m ** 2 * th.discharge_pressure_Pa), 12)
    1.0
    """
    o = "annulus_pressure_force"
    ri = check_real(o, "r_inner_m", r_inner_m, 0.0, p.tip_radius_m, hint="negative or beyond tip_radius_m")
    ro = check_real(o, "r_outer_m", r_outer_m, ri, p.tip_radius_m,
                    hint="must lie between r_inner_m and tip_radius_m")
    n = check_int(o, "n", n, 1, 10_000_000)
    w = _speed(speed_rad_s)
    edges = np.linspace(ri, ro, n + 1)
    mid = 0.5 * (edges[1:] + edges[:-1])
    areas = math.pi * np.diff(edges ** 2)
    return float(np.dot(cavity_pressure(mid, w, p), areas))


def inlet_axial_velocity(p, speed_rad_s=None):
    """Axial velocity in the eye annulus [m/s]: ``m_dot / (rho pi (r_eye^2 - r_s^2))`` (Eq. 28).

    ``speed_rad_s`` matters only for ``pressure_model = "affinity"`` (flow proportional to speed).

    >>> from rotordrop.params import load_machine
    >>> round(inlet_axial_velocity(load_machine().thrust), 3)
    2.171
    """
    w = p.reference_speed_rpm * RPM if speed_rad_s is None else _speed(speed_rad_s)
    _, mdot = _operating_point(w, p)
    return mdot / (p.density_kg_m3 * math.pi * (p.eye_radius_m ** 2 - p.shaft_radius_m ** 2))


def _discharge_velocity(p, speed_rad_s):
    if p.pressure_model == "fixed":
        return p.discharge_axial_velocity_m_s
    return p.discharge_axial_velocity_m_s * abs(speed_rad_s) / (p.reference_speed_rpm * RPM)


@dataclass(frozen=True)
class ThrustBreakdown:
    """The terms of Eq. 23 at one speed [N], axial ones positive along ``+z``.

    ``shroud_N``/``hub_N`` are the face-normal forces of Eq. 26 (true face area);
    ``shroud_axial_N``/``hub_axial_N`` their axial parts (Eq. 30); ``shroud_radial_N``/
    ``hub_radial_N`` the local radial parts of Eq. 31, which cancel around the circumference, so the
    net lateral force is zero.
    """
    speed_rad_s: float
    static_inlet_N: float
    shroud_N: float
    hub_N: float
    shroud_axial_N: float
    hub_axial_N: float
    shroud_radial_N: float
    hub_radial_N: float
    momentum_N: float
    piston_N: float

    @property
    def total_N(self) -> float:
        """Eq. 23: ``F_st,in + F_sh,z + F_mom - F_h,z - F_pis``."""
        return (self.static_inlet_N + self.shroud_axial_N + self.momentum_N
                - self.hub_axial_N - self.piston_N)


def impeller_thrust(speed_rad_s, p, n=DEFAULT_N) -> ThrustBreakdown:
    """Every term of Eq. 23 at ``speed_rad_s``, faces integrated numerically with ``n`` annuli.

    >>> from rotordrop.params import load_machine
    >>> import dataclasses
    >>> th = dataclasses.replace(load_machine().thrust, suction_pressure_Pa=18.29e5, mass_flow_kg_s=0.0)
    >>> abs(impeller_thrust(0.0, th).total_N) < 1e-9    # equal pressures at rest: no thrust
    True
    """
    w = _speed(speed_rad_s)
    ps = p.suction_pressure_Pa
    c = math.cos(math.radians(p.shroud_angle_deg))
    s = math.sin(math.radians(p.shroud_angle_deg))
    f_st = math.pi * (p.shroud_seal_radius_m ** 2 - p.shaft_radius_m ** 2) * ps          # Eq. 27
    sh_ax = annulus_pressure_force(p.shroud_seal_radius_m, p.tip_radius_m, w, p, n)
    h_ax = annulus_pressure_force(p.hub_seal_radius_m, p.tip_radius_m, w, p, n)
    sh, h = sh_ax / c, h_ax / c                                                          # Eq. 26
    _, mdot = _operating_point(w, p)
    f_mom = mdot * (inlet_axial_velocity(p, w) - _discharge_velocity(p, w))              # Eq. 28
    f_pis = (0.25 * math.pi * (p.balance_piston_diameter_m ** 2 - (2 * p.hub_seal_radius_m) ** 2) * ps
             if p.balance_piston else 0.0)                                               # Eq. 29
    return ThrustBreakdown(speed_rad_s=w, static_inlet_N=f_st, shroud_N=sh, hub_N=h,
                           shroud_axial_N=sh * c, hub_axial_N=h * c,                     # Eq. 30
                           shroud_radial_N=sh * s, hub_radial_N=h * s,                   # Eq. 31
                           momentum_N=f_mom, piston_N=f_pis)


def _face_terms(r1, p):
    """Exact Eq. 25 integral over ``[r1, r_d]`` as ``S p_d - a omega^2 (S - Q)``: returns ``(S, S - Q)``."""
    rd = p.tip_radius_m
    S = math.pi * (rd ** 2 - r1 ** 2)
    Q = math.pi * (rd ** 4 - r1 ** 4) / (2.0 * rd ** 2)
    return S, S - Q


def thrust_coefficients(p) -> tuple:
    """``(F0_N, F2_N_s2)`` with Eq. 23 exactly ``F(omega) = F0 + F2 omega^2`` (closed-form faces).

    For the drop kernel: the thrust at the current rotor speed costs one multiply-add.

    >>> from rotordrop.params import load_machine
    >>> F0, F2 = thrust_coefficients(load_machine().thrust)
    >>> round(F0, 1), F2 > 0
    (-1490.7, True)
    """
    ps = p.suction_pressure_Pa
    a = _swirl_coefficient(p)
    S_sh, D_sh = _face_terms(p.shroud_seal_radius_m, p)
    S_h, D_h = _face_terms(p.hub_seal_radius_m, p)
    f_st = math.pi * (p.shroud_seal_radius_m ** 2 - p.shaft_radius_m ** 2) * ps
    f_pis = (0.25 * math.pi * (p.balance_piston_diameter_m ** 2 - (2 * p.hub_seal_radius_m) ** 2) * ps
             if p.balance_piston else 0.0)
    eye = p.density_kg_m3 * math.pi * (p.eye_radius_m ** 2 - p.shaft_radius_m ** 2)
    mom = p.mass_flow_kg_s * (p.mass_flow_kg_s / eye - p.discharge_axial_velocity_m_s)
    swirl = -a * (D_sh - D_h)                      # the omega^2 part of F_sh,z - F_h,z
    if p.pressure_model == "fixed":
        return (f_st + p.discharge_pressure_Pa * (S_sh - S_h) + mom - f_pis, swirl)
    wr2 = (p.reference_speed_rpm * RPM) ** 2
    rise = p.discharge_pressure_Pa - ps
    return (f_st + ps * (S_sh - S_h) - f_pis, swirl + (rise * (S_sh - S_h) + mom) / wr2)


def thrust_N(speed_rad_s, p):
    """Total thrust [N] at ``speed_rad_s`` (scalar or array) from ``thrust_coefficients``.

    >>> from rotordrop.params import load_machine
    >>> th = load_machine().thrust
    >>> abs(thrust_N(1500.0, th) - impeller_thrust(1500.0, th).total_N) < 1e-3
    True
    """
    w = np.asarray(speed_rad_s, dtype=float)
    if w.ndim == 0:
        _speed(float(w))
    elif not (np.all(np.isfinite(w)) and np.all(np.abs(w) <= MAX_SPEED_RAD_S)):
        bad = w[~(np.isfinite(w) & (np.abs(w) <= MAX_SPEED_RAD_S))][0]
        _speed(float(bad))
    F0, F2 = thrust_coefficients(p)
    out = F0 + F2 * w * w
    return float(out) if w.ndim == 0 else out


def seal_radius_sensitivity(speed_rad_s, p) -> tuple:
    """``(dF/dr_seal,sh, dF/dr_seal,h)`` [N/m] of Eq. 23 at ``speed_rad_s``, exact.

    Moving the eye seal out trades shroud-cavity pressure for suction pressure,
    ``2 pi r (p_s - p(r))``; moving the hub seal out removes back-face area, ``2 pi r p(r)`` (plus
    ``2 pi r p_s`` of piston area when the balance piston is on). The thrust is a small difference of
    large terms, so these say how much the assumed seal radii matter.

    >>> from rotordrop.params import load_machine
    >>> d_sh, d_h = seal_radius_sensitivity(18000 * RPM, load_machine().thrust)
    >>> round(d_sh * 1e-3, 1), round(d_h * 1e-3, 1)     # N per mm
    (-50.5, 117.0)
    """
    w = _speed(speed_rad_s)
    rsh, rh = p.shroud_seal_radius_m, p.hub_seal_radius_m
    ps = p.suction_pressure_Pa
    d_sh = 2.0 * math.pi * rsh * (ps - cavity_pressure(rsh, w, p))
    d_h = 2.0 * math.pi * rh * (cavity_pressure(rh, w, p) + (ps if p.balance_piston else 0.0))
    return d_sh, d_h


def axial_contact_stiffness(E, nu, r1, r2) -> float:
    """Eq. 34: ``K_c = E sqrt(pi (r2^2 - r1^2)) / (0.96 (1 - nu^2))`` [N/m] for the ring face r1..r2.

    >>> round(axial_contact_stiffness(208e9, 0.3, 0.030, 0.033) / 1e9, 3)
    5.802
    >>> axial_contact_stiffness(208e9, 0.3, -0.03, 0.033)
    Traceback (most recent call last):
    ...
    ValueError: axial_contact_stiffness.r1 = -0.03 is outside the accepted range [0, inf) (inner radius of the contact face)
    """
    o = "axial_contact_stiffness"
    E = check_real(o, "E", E, 0.0, math.inf, lo_open=True, hi_open=True)
    nu = check_real(o, "nu", nu, 0.0, 0.5, lo_open=True, hi_open=True)
    r1 = check_real(o, "r1", r1, 0.0, math.inf, hi_open=True, hint="inner radius of the contact face")
    r2 = check_real(o, "r2", r2, r1, math.inf, lo_open=True, hi_open=True, hint="must exceed r1")
    return E * math.sqrt(math.pi * (r2 * r2 - r1 * r1)) / (0.96 * (1.0 - nu * nu))


def axial_contact_force(z, vz, axial_gap, k_c, c_axial):
    """Force of the rotor on the axial stops along ``+z`` [N]: Eq. 33 plus damping, two-sided.

    ``z``, ``vz``: rotor axial displacement [m] and velocity [m/s]; ``axial_gap``: free play to
    each face [m]. Kelvin-Voigt ``K_c Delta + C z'`` while in contact, clamped so that a contact
    never pulls. Plain float arithmetic: numba-compilable, no checks (callers validate).

    >>> axial_contact_force(0.0, 1.0, 1e-4, 5.8e9, 4.3e4)          # inside the gap
    0.0
    >>> round(axial_contact_force(-1e-4 - 1e-8, 0.0, 1e-4, 5.8e9, 4.3e4), 6)   # on the -z stop
    -58.0
    """
    if z > axial_gap:
        f = k_c * (z - axial_gap) + c_axial * vz
        return f if f > 0.0 else 0.0
    if z < -axial_gap:
        f = k_c * (z + axial_gap) + c_axial * vz
        return f if f < 0.0 else 0.0
    return 0.0


def steady_axial_position(thrust, axial_gap, k_c) -> float:
    """Rest position [m] on the stop under a steady thrust: ``sign(F) (g + |F| / K_c)``.

    There ``F_cz = F`` (the paper: "the axial contact force is equal to the axial thrust force").

    >>> z = steady_axial_position(-248.0, 1e-4, 5.8e9)
    >>> round(axial_contact_force(z, 0.0, 1e-4, 5.8e9, 0.0), 9)
    -248.0
    """
    F = check_real("steady_axial_position", "thrust", thrust)
    g = check_real("steady_axial_position", "axial_gap", axial_gap, 0.0, math.inf)
    k = check_real("steady_axial_position", "k_c", k_c, 0.0, math.inf, lo_open=True)
    return math.copysign(g + abs(F) / k, F) if F != 0.0 else 0.0


def first_impact_peak_force(thrust, axial_gap, k_c) -> float:
    """Peak contact force [N] of the first undamped impact, released at rest from ``z = 0``.

    Energy: ``|F| (g + d) = K_c d^2 / 2`` gives ``K_c d = |F| + sqrt(F^2 + 2 K_c |F| g)``. A bound
    for the damped drop and a closed form to test the axial degree of freedom against.

    >>> round(first_impact_peak_force(200.0, 0.0, 1e9), 6)      # no gap: twice the static force
    400.0
    """
    F = abs(check_real("first_impact_peak_force", "thrust", thrust))
    g = check_real("first_impact_peak_force", "axial_gap", axial_gap, 0.0, math.inf)
    k = check_real("first_impact_peak_force", "k_c", k_c, 0.0, math.inf, lo_open=True)
    return F + math.sqrt(F * F + 2.0 * k * F * g)
