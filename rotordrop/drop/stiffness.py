"""What holds the integrator's step: the stiffness of the drop equations at a recorded state.

The Lawson integrator (``drop.lawson``) carries the rotor's linear modal part exactly, so its
step is bounded by the *remainder* ``N(t, y) = f(t, y) - L y`` (``kernel.rhs_split(...,
False)``): an explicit Dormand-Prince stage loses stability once ``h |lambda|`` leaves its
stability region (about 3.3 along the negative real axis and the imaginary axis), for the
eigenvalues ``lambda`` of ``dN/dy``. This module builds that Jacobian by finite differences of the
compiled right-hand side and reads off the largest eigenvalues, with and without the two
inner-race spin states, and sets them beside the closed form of the friction law's stick band:

    d(omega_i')/d(omega_i) = -R_i^2 F_n mu'(v_slip) / J_i,      mu' = mu_s / v_reg in the band

(race spin ``J_i omega_i' = R_i mu(v) F_n``, slip speed ``v = ... - R_i omega_i``, Eqs. 9-13).
In a rolling drop that rate is ~6e3-1.5e4 1/s; in dry-friction whirl, at 1.2-4 kN contact forces, 1.4e5-4.6e5
1/s, and it holds the Lawson step at its explicit limit, 7-24 us, while the remainder without
the two race-spin states would be stable to ~250 us. A Lawson factor ``exp(-lambda h)`` on the
race spin does not lift that limit (the integrating factor is not stiffly accurate: for
``lambda h >> 1`` it weights the large, balanced remainder ``lambda omega_eq`` by the tableau's
``b_6`` instead of returning the quasi-static spin); an implicit treatment does (``drop.imex``:
~46 us steps in the bench's whirl case at rtol 5e-6, where accuracy then sets the step).

What these eigenvalues do not show: ``dN/dy`` has zero modal-displacement rows, so the contact
stiffness acting on the carried modes is invisible here; with the modes exact it bounds the
Lawson step only through accuracy (the reference drop's ~80 us steps are set by the error
estimate of the modal velocities, not by stability).
"""
from __future__ import annotations

import numpy as np

from . import imex, kernel
from .layout import A_FN, A_VSLIP, AUX_PER_BEARING, N_AUX, offsets

__all__ = ["DOPRI5_STABILITY_RADIUS", "remainder_jacobian", "stick_band_rate", "step_limits"]

#: |h lambda| that DOPRI5's stability region reaches along the negative real axis (~3.3)
DOPRI5_STABILITY_RADIUS = 3.3


def _remainder(model, t, y):
    out = np.zeros(y.size)
    aux = np.zeros(N_AUX)
    guess = np.zeros((2, 2))               # plain warm start, converged by a second call
    for _ in range(2):
        kernel.rhs_split(t, y, model.params, model.modal, guess, out, aux, False)
    return out, aux


def remainder_jacobian(model, t: float, y: np.ndarray) -> tuple:
    """``(J, aux)``: ``J = dN/dy`` of the Lawson remainder at ``(t, y)`` by forward differences.

    Steps ``max(1e-9, 1e-7 |y_j|)``; ``aux`` holds the kernel outputs at ``y`` (contact forces,
    slip speeds: ``layout.A_*``).
    """
    y = np.asarray(y, dtype=float)
    base, aux = _remainder(model, t, y)
    J = np.empty((y.size, y.size))
    for j in range(y.size):
        d = max(1e-9, 1e-7 * abs(y[j]))
        yp = y.copy()
        yp[j] += d
        J[:, j] = (_remainder(model, t, yp)[0] - base) / d
    return J, aux


def stick_band_rate(params, fn_N: float, v_slip_m_s: float) -> float:
    """Relaxation rate [1/s] of an inner race's spin by the friction law at ``(F_n, v_slip)``.

    ``R_i^2 F_n mu'(v) / J_i``: in the stick band ``mu' = mu_s / v_reg`` (the race spin relaxes
    onto the shaft's surface speed); outside it, the negative slope of the law's decay to mu_k.

    >>> from rotordrop.drop import DropCase
    >>> from rotordrop.drop.model import build_model
    >>> p = build_model(DropCase(t_end_s=1e-3)).params
    >>> (p.race_bore_radius_m, p.mu_static, p.slip_velocity_reg_m_s)
    (0.03, 0.15, 0.05)
    >>> r = stick_band_rate(p, 157.0, 0.0)       # half the rotor's weight, sticking
    >>> abs(r - 0.03 ** 2 * 157.0 * (0.15 / 0.05) / p.race_inertia_kg_m2) < 1e-6 * r, f"{r:.2g}"
    (True, '6e+03')
    >>> stick_band_rate(p, 3000.0, 0.0) / stick_band_rate(p, 1000.0, 0.0)   # linear in F_n
    3.0
    """
    return float(imex.race_spin_rate(params, float(fn_N), float(v_slip_m_s)))


def step_limits(model, t: float, y: np.ndarray) -> dict:
    """Explicit stability limits of the Lawson remainder at ``(t, y)``.

    Returns a dict: ``largest_eigenvalue`` of ``dN/dy`` (complex, the largest modulus),
    ``step_limit_s`` = ``DOPRI5_STABILITY_RADIUS / |lambda|max``, the same without the two race-spin
    states (``step_limit_without_race_spin_s``), and per TDB the Jacobian's race-spin diagonal
    ``race_spin_rate_fd`` beside the closed form ``stick_band_rate`` (``race_spin_rate_closed_form``).
    """
    J, aux = remainder_jacobian(model, t, y)
    off = offsets(model.n_modal)
    spin = [off["wi"], off["wi"] + 1]
    keep = [k for k in range(y.size) if k not in spin]
    ev = np.linalg.eigvals(J)
    ev_rest = np.linalg.eigvals(J[np.ix_(keep, keep)])
    big = ev[np.argmax(np.abs(ev))]
    rates = [stick_band_rate(model.params, aux[AUX_PER_BEARING * b + A_FN], aux[AUX_PER_BEARING * b + A_VSLIP])
             for b in range(2)]
    return {"largest_eigenvalue": complex(big),
            "step_limit_s": DOPRI5_STABILITY_RADIUS / float(np.abs(big)),
            "step_limit_without_race_spin_s": DOPRI5_STABILITY_RADIUS / float(np.abs(ev_rest).max()),
            "race_spin_rate_fd": [float(-J[i, i]) for i in spin],
            "race_spin_rate_closed_form": [float(r) for r in rates],
            "contact_force_N": [float(aux[AUX_PER_BEARING * b + A_FN]) for b in range(2)]}
