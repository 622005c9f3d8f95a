"""Index layout of the drop state vector, the scalar parameter vector and the recorded outputs.

State (N = 2 n_modes modal coordinates, both planes):
``[a (N), a_dot (N), spin angle, spin speed, race speed x2, cage angle x2,
outer race (x, y, vx, vy) x2, z, z_dot, friction work, damping work, unbalance work, thrust work,
inner race offset from the outer race (dx, dy, vx, vy) x2]``.
By default the inner races are quasi-static in translation (massless: contact force = ball-set
force) and their offsets are solved in every right-hand-side call (see ``kernel``); the last
eight states are then unused (zero). With ``DropCase(race_mass=True)`` they carry the races' own
translation.
"""
from __future__ import annotations

# scalar parameter vector P
(P_RS, P_RI, P_E, P_L, P_MUK, P_MUS, P_VREG, P_KRB, P_CLR, P_NB, P_JP, P_JI, P_ECC, P_MO, P_KS,
 P_CS, P_RIGID, P_GRAV, P_F0, P_F2, P_ZGAP, P_KZ, P_CZ, P_MTOT, P_AXIAL, P_CAGE, P_MAXPEN, P_K0,
 P_AMB_GAP, P_RACE_MASS, P_MI) = range(31)
N_PARAMS = 31

# auxiliary outputs per bearing (block of AUX_PER_BEARING), then globals
(A_FN, A_FT, A_VSLIP, A_QMAX, A_FX, A_FY, A_DX, A_DY, A_PEN, A_ITER) = range(10)
AUX_PER_BEARING = 10
A_FZ = 2 * AUX_PER_BEARING          # axial contact force
A_WDOT = A_FZ + 1                   # spin deceleration
A_THRUST = A_FZ + 2                 # impeller thrust
N_AUX = A_FZ + 3


def n_states(n_modal: int) -> int:
    return 2 * n_modal + 28


def offsets(n_modal: int) -> dict:
    """Named offsets into the state vector for ``n_modal`` = 2 * modes per plane."""
    N = n_modal
    return {"a": 0, "v": N, "phi": 2 * N, "w": 2 * N + 1, "wi": 2 * N + 2, "cage": 2 * N + 4,
            "outer": 2 * N + 6, "z": 2 * N + 14, "vz": 2 * N + 15, "wfric": 2 * N + 16,
            "wdamp": 2 * N + 17, "wunb": 2 * N + 18, "wthr": 2 * N + 19, "race": 2 * N + 20}
