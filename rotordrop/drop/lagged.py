"""The paper's integration reading: a fixed step with the contact force lagged by one step.

Section 3 of the paper: "If the displacement exceeds the air gap of the touchdown bearing, then the
contact force is calculated and included in the calculation for the next iteration." Read
literally, every force of step ``n`` (contact, friction, ball set) acts over step ``n -> n + 1``: a
fixed-step explicit scheme. ``simulate_lagged`` integrates the same right-hand side as the
adaptive engine (``kernel.rhs``) that way, with semi-implicit (symplectic) Euler: velocities from
the forces at step ``n``, then positions from the new velocities. Used to test whether the paper's
100 kN-class forces can come from its integration rather than its physics: a lagged stiff contact
pumps energy in at every impact when ``omega_contact dt`` is not small.

>>> from rotordrop.drop import DropCase
>>> r = simulate_lagged(DropCase(t_end_s=0.01), dt_s=1e-6)
>>> r.stopped is None, bool(1400 < r.contact_force_N.max() < 2000)   # first impact ~1.6 kN, as adaptive
(True, True)
"""
from __future__ import annotations

import math
import time

import numba as nb
import numpy as np

from ..validation import check_int, check_real
from .kernel import physical_stop, rhs
from .layout import AUX_PER_BEARING, DONE, FAIL_NONFINITE, N_AUX, STOP_AMB, STOP_PENETRATION, state_offsets
from .model import build_model

__all__ = ["simulate_lagged"]

#: recorded rows per run at most: every k-th step is kept (peaks are tracked at every step)
MAX_RECORDED_ROWS = 20000


@nb.njit(cache=True)
def _lagged_loop(y, dt, n_steps, stride, p, m, race_guess, phi_amb, off, rec_t, rec_y, rec_aux, peak):
    """Symplectic-Euler steps of ``kernel.rhs``; returns ``(code, steps done, rows recorded)``.

    code ``DONE``, ``FAIL_NONFINITE``, ``STOP_PENETRATION`` (the stated limit) or ``STOP_AMB``
    (the AMB air gap reached); ``off``: ``layout.StateOffsets``.
    """
    n = y.shape[0]
    N = m.stiffness.shape[0]
    off_v, off_w, off_wi, off_cage, off_outer = off.v, off.w, off.wi, off.cage, off.outer
    off_z, off_work, off_race = off.z, off.wfric, off.race
    out = np.zeros(n)
    aux = np.zeros(rec_aux.shape[1])
    nrec = 0
    for step in range(n_steps):
        t = step * dt
        rhs(t, y, p, m, race_guess, out, aux)   # forces of step n
        for b in range(2):
            if aux[AUX_PER_BEARING * b] > peak[b]:
                peak[b] = aux[AUX_PER_BEARING * b]
        # velocities first (modal, spin, races, outer races, axial, race translation) ...
        for k in range(N):
            y[off_v + k] += dt * out[off_v + k]
        y[off_w] += dt * out[off_w]
        for b in range(2):
            y[off_wi + b] += dt * out[off_wi + b]
            o = off_outer + 4 * b
            y[o + 2] += dt * out[o + 2]
            y[o + 3] += dt * out[o + 3]
            r = off_race + 4 * b
            y[r + 2] += dt * out[r + 2]
            y[r + 3] += dt * out[r + 3]
        y[off_z + 1] += dt * out[off_z + 1]
        # ... then positions from the new velocities
        for k in range(N):
            y[k] += dt * y[off_v + k]
        y[off_w - 1] += dt * y[off_w]                       # spin angle
        for b in range(2):
            y[off_cage + b] += dt * p.cage_speed_ratio * y[off_wi + b]
            o = off_outer + 4 * b
            y[o] += dt * y[o + 2]
            y[o + 1] += dt * y[o + 3]
            r = off_race + 4 * b
            y[r] += dt * y[r + 2]
            y[r + 1] += dt * y[r + 3]
        y[off_z] += dt * y[off_z + 1]
        for k in range(4):
            y[off_work + k] += dt * out[off_work + k]
        finite = True
        for i in range(n):
            if not math.isfinite(y[i]):
                finite = False
        code = FAIL_NONFINITE if not finite else physical_stop(y, aux, p, phi_amb)
        if (step + 1) % stride == 0 or code != DONE or step == n_steps - 1:
            if nrec < rec_t.shape[0]:
                rec_t[nrec] = t + dt
                rec_y[nrec, :] = y
                rec_aux[nrec, :] = aux
                nrec += 1
        if code != DONE:
            return code, step + 1, nrec
    return DONE, n_steps, nrec


def simulate_lagged(case, dt_s: float, max_steps: int = 50_000_000):
    """Integrate ``case`` with the paper's fixed step ``dt_s`` and one-step-lagged forces.

    Returns a ``DropResult`` like ``simulate`` (every k-th step recorded, at most
    ``MAX_RECORDED_ROWS`` rows; ``stats["peak_contact_force_N"]`` holds the exact peak per TDB over
    every step). A non-finite state -- the explicit scheme blowing up -- ends the run with
    ``stopped`` saying so: here that is the answer being measured, not a failure of the engine.
    """
    from .simulate import _assemble, _stop_sentence
    dt = check_real("simulate_lagged", "dt_s", dt_s, 0.0, 1e-3, lo_open=True, hint="a fixed time step in seconds")
    n_steps = int(round(case.t_end_s / dt))
    check_int("simulate_lagged", "steps (t_end_s / dt_s)", n_steps, 1, max_steps)
    model = build_model(case)
    y = model.y0.copy()
    stride = max(1, n_steps // MAX_RECORDED_ROWS)
    rows = n_steps // stride + 2
    rec_t, rec_y, rec_aux = np.empty(rows), np.empty((rows, y.size)), np.empty((rows, N_AUX))
    peak = np.zeros(2)
    wall = time.perf_counter()
    code, done, nrec = _lagged_loop(
        y, dt, n_steps, stride, model.params, model.modal, np.zeros((2, 2)), model.phi_amb,
        state_offsets(model.n_modal), rec_t, rec_y, rec_aux, peak)
    t = np.concatenate([[0.0], rec_t[:nrec]])
    ys = np.concatenate([model.y0[None, :], rec_y[:nrec]])
    aux = np.concatenate([np.zeros((1, N_AUX)), rec_aux[:nrec]])
    stats = np.array([done, 0, done, 0])
    if code == FAIL_NONFINITE:
        stopped = f"the fixed-step lagged scheme blew up (non-finite state) at t = {t[-1] * 1e3:.3f} ms with dt = {dt:g} s"
    elif code in (STOP_AMB, STOP_PENETRATION):
        stopped = _stop_sentence(code, case, model, ys[-1], aux[-1], t[-1])
    else:
        stopped = None
    if code == FAIL_NONFINITE:          # keep the finite part of the history
        keep = np.all(np.isfinite(ys), axis=1) & np.all(np.isfinite(aux), axis=1)
        t, ys, aux = t[keep], ys[keep], aux[keep]
    res = _assemble(case, model, t, ys, aux, stats, time.perf_counter() - wall, stopped=stopped)
    res.stats["peak_contact_force_N"] = [float(p) for p in peak]
    res.stats["dt_s"] = dt
    res.meta["integrator"] = "fixed-step symplectic Euler, forces lagged one step (paper section 3)"
    return res
