"""Assemble the numeric drop model of a ``DropCase``: modal matrices, force vectors, constants.

Everything the kernel needs is computed here once per case (FE assembly, modal reduction, the
ball-set constant of Eqs. 15-18, the support of Eqs. 21-22, the thrust law of Eqs. 23-31) and
handed to the kernel as plain arrays.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import bearing, fe, support, thrust
from ..params import GRAVITY_M_S2  # re-exported: the tests import it from here
from .layout import (N_PARAMS, P_CAGE, P_CLR, P_CS, P_CZ, P_E, P_ECC, P_F0, P_F2, P_GRAV, P_JI,
                     P_JP, P_KRB, P_KS, P_KZ, P_L, P_MAXPEN, P_MO, P_MTOT, P_MUK, P_MUS, P_NB,
                     P_RI, P_RIGID, P_RS, P_VREG, P_ZGAP, P_AXIAL, P_K0, P_AMB_GAP, P_RACE_MASS, P_MI,
                     n_states, offsets)


@dataclass(frozen=True)
class DropModel:
    """Arrays of one case. ``phi`` rows: x1, y1, x2, y2 at the TDB nodes (modal -> physical);
    ``phi_amb`` the same at the AMB nodes."""
    P: np.ndarray
    phi: np.ndarray
    phi_amb: np.ndarray
    kd: np.ndarray
    dd: np.ndarray
    G: np.ndarray
    grav: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    atol: np.ndarray
    y0: np.ndarray
    basis: object
    rotor: object
    support: object

    @property
    def n_modal(self) -> int:
        return self.kd.shape[0]


def _translation_field(rotor, direction: str) -> np.ndarray:
    """Unit rigid translation of every node in ``direction`` ("x" or "y")."""
    t = np.zeros(rotor.n_dof)
    for node in range(rotor.n_nodes):
        t[rotor.dof(node, direction)] = 1.0
    return t


def build_model(case) -> DropModel:
    m = case.machine
    rotor = fe.Rotor.from_machine(m)
    residual = m.rotor.tdb_nodes if case.residual_flexibility else ()
    basis = fe.modal_reduction(rotor, case.n_modes, residual_nodes=residual)   # None: the 5 kHz rule
    N = basis.phi.shape[1]
    phi = np.vstack([basis.phi[rotor.dof(node, d)] for node in m.rotor.tdb_nodes for d in ("x", "y")])
    phi_amb = np.vstack([basis.phi[rotor.dof(node, d)] for node in m.rotor.amb_nodes for d in ("x", "y")])
    kd = np.ascontiguousarray(np.diag(basis.K)).copy()
    dd = np.ascontiguousarray(np.diag(fe.modal_damping(basis, case.modal_damping_ratio))).copy()
    G = np.ascontiguousarray(basis.G) if case.gyroscopic else np.zeros((N, N))
    Mtx = rotor.M @ _translation_field(rotor, "x")
    Mty = rotor.M @ _translation_field(rotor, "y")
    ux = basis.phi.T @ Mtx        # modal unbalance per unit e * acceleration
    uy = basis.phi.T @ Mty
    grav = -GRAVITY_M_S2 * uy
    b = m.bearing
    sup = support.resolve_support(m, case.support)
    alpha = math.radians(b.contact_angle_deg)
    P = np.zeros(N_PARAMS)
    P[P_RS] = m.rotor.shaft_radius_at_tdb_m
    P[P_RI] = P[P_RS] + case.air_gap_m
    P[P_E] = m.contact.E_Pa
    P[P_L] = m.contact.contact_length_m
    P[P_MUK] = case.mu_kinetic
    P[P_MUS] = case.mu_static
    P[P_VREG] = case.slip_velocity_reg_m_s
    P[P_KRB] = bearing.ball_set_stiffness_constant(b)
    P[P_CLR] = case.radial_clearance_m
    P[P_NB] = b.n_balls
    P[P_JP] = rotor.polar_inertia_kg_m2
    P[P_JI] = b.inner_race_inertia_kg_m2
    P[P_ECC] = case.eccentricity_m
    P[P_RIGID] = 1.0 if sup.rigid else 0.0
    P[P_MO] = 1.0 if sup.rigid else sup.moving_mass_kg
    P[P_KS] = 0.0 if sup.rigid else sup.stiffness_N_m
    P[P_CS] = 0.0 if sup.rigid else sup.damping_N_s_m
    P[P_GRAV] = GRAVITY_M_S2
    th = m.thrust
    P[P_F0], P[P_F2] = thrust.thrust_coefficients(th)
    P[P_ZGAP] = th.axial_gap_m
    P[P_KZ] = thrust.axial_contact_stiffness(m.material.E, m.material.nu,
                                             th.axial_contact_inner_radius_m, th.axial_contact_outer_radius_m)
    P[P_CZ] = th.axial_damping_N_s_m
    P[P_MTOT] = rotor.mass_kg
    P[P_AXIAL] = 1.0 if case.axial else 0.0
    P[P_CAGE] = bearing.cage_speed(1.0, 0.0, b.ball_diameter_m, b.pitch_diameter_m, alpha)  # per unit race speed
    P[P_MAXPEN] = math.inf if case.max_penetration_m is None else case.max_penetration_m
    P[P_K0] = b.race_centering_stiffness_N_m
    P[P_AMB_GAP] = case.amb_air_gap_m
    P[P_RACE_MASS] = 1.0 if case.race_mass else 0.0
    P[P_MI] = b.inner_race_mass_kg
    y0, atol = initial_state(case, N, P, rotor)
    return DropModel(P=P, phi=np.ascontiguousarray(phi), phi_amb=np.ascontiguousarray(phi_amb), kd=kd, dd=dd, G=G, grav=grav, ux=ux, uy=uy,
                     atol=atol, y0=y0, basis=basis, rotor=rotor, support=sup)


def initial_state(case, N, P, rotor):
    """Levitated at the bearing centres, undeformed, spinning; races at rest; outer races static.

    Tolerances: displacements ``atol_m`` scaled to modal units; velocities ``atol_m`` times a
    characteristic rate (1e4 1/s, the contact frequency band); angles and speeds relative.
    """
    off = offsets(N)
    y = np.zeros(n_states(N))
    y[off["phi"]] = case.drop_phase_rad
    y[off["w"]] = case.omega0_rad_s
    if P[P_RIGID] < 0.5:
        for b in range(2):
            y[off["outer"] + 4 * b + 1] = -(P[P_MO] + P[P_MI] * P[P_RACE_MASS]) * P[P_GRAV] / P[P_KS]
    if case.race_mass:
        # each inner race rests on its balls under its own weight
        sag = bearing.static_deflection(case.machine.bearing, P[P_MI] * P[P_GRAV], k_rb=P[P_KRB])[1]
        for b in range(2):
            y[off["race"] + 4 * b + 1] = sag
    atol = np.empty_like(y)
    scale = math.sqrt(rotor.mass_kg)          # modal coordinate of a rigid translation of 1 m
    rate = 1e4
    atol[off["a"]:off["a"] + N] = case.atol_m * scale
    atol[off["v"]:off["v"] + N] = case.atol_m * scale * rate
    atol[off["phi"]] = 1e-6
    atol[off["w"]] = 1e-6
    atol[off["wi"]:off["wi"] + 2] = 1e-4
    atol[off["cage"]:off["cage"] + 2] = 1e-3
    for b in range(2):
        o = off["outer"] + 4 * b
        atol[o:o + 2] = case.atol_m
        atol[o + 2:o + 4] = case.atol_m * rate
    atol[off["z"]] = case.atol_m
    atol[off["vz"]] = case.atol_m * rate
    atol[off["wfric"]:off["wfric"] + 4] = 1e30      # work bookkeeping only: not error-controlled
    for b in range(2):
        o = off["race"] + 4 * b
        atol[o:o + 2] = case.atol_m
        atol[o + 2:o + 4] = case.atol_m * rate
    return y, atol
