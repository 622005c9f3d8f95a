"""The thinned record of a drop: every k-th accepted step, and every event with its neighbours.

Shared by the integrators that offer ``DropCase.record_every`` (``drop.lawson``, ``drop.imex``).
A step is recorded when a contact opens or closes or a contact force passes its running maximum
(an *event*), together with the accepted steps just before and after it, so that contact events
and the refined peaks (``peaks.refined_peak``, a parabola through the top sample and its two
neighbours) are those of the full record; otherwise every ``record_every``-th step, and the last.

The recorder's state lives in small arrays so that the compiled loops can pass it around, and
``simulate`` keeps it from one call of the loop to the next (a call that returns with a full buffer
right after an event still records the step after it in the next call):
``prev_t`` (1,), ``prev_y``, ``prev_aux`` (the last accepted step, in case an event follows) and
``flags`` = [rows recorded, steps since the last record, last step recorded (0/1), record the next
step (0/1)].
"""
from __future__ import annotations

import numba as nb
import numpy as np

from .kernel import physical_stop
from .numba_cache import inlined_jit
from .layout import AUX_PER_BEARING

N_FLAGS = 4
ROWS, SINCE, PREV_RECORDED, RECORD_NEXT = 0, 1, 2, 3


@nb.njit(cache=True)
def new_recorder(t, y, aux):
    """``(prev_t, prev_y, prev_aux, flags)`` for a run whose current state ``(t, y, aux)`` is recorded."""
    prev_t = np.full(1, t)
    flags = np.zeros(N_FLAGS, dtype=np.int64)
    flags[PREV_RECORDED] = 1
    return prev_t, y.copy(), aux.copy(), flags


@inlined_jit
def contact_event(aux_new, aux_old, peak):
    """True if a contact opened or closed, or a contact force passed ``peak`` (2,), updated in place."""
    event = False
    for b in range(2):
        fn_new = aux_new[AUX_PER_BEARING * b]
        fn_old = aux_old[AUX_PER_BEARING * b]
        if (fn_new > 0.0) != (fn_old > 0.0):
            event = True
        if fn_new > peak[b]:
            peak[b] = fn_new
            event = True
    return event


@inlined_jit
def record_step(t, y, aux, event, force, record_every, rec_t, rec_y, rec_aux, prev_t, prev_y, prev_aux, flags):
    """Record the accepted step ``(t, y, aux)`` if due (``force``: always), with the step before an event."""
    flags[SINCE] += 1
    if event and flags[PREV_RECORDED] == 0:      # the sample before the event
        r = flags[ROWS]
        rec_t[r] = prev_t[0]
        rec_y[r, :] = prev_y
        rec_aux[r, :] = prev_aux
        flags[ROWS] += 1
    if event or force or flags[RECORD_NEXT] == 1 or flags[SINCE] >= record_every:
        r = flags[ROWS]
        rec_t[r] = t
        rec_y[r, :] = y
        rec_aux[r, :] = aux
        flags[ROWS] += 1
        flags[SINCE] = 0
        flags[PREV_RECORDED] = 1
    else:
        flags[PREV_RECORDED] = 0
    flags[RECORD_NEXT] = 1 if event else 0       # and the sample after it
    if record_every > 1:
        prev_t[0] = t
        prev_y[:] = y
        prev_aux[:] = aux


@inlined_jit
def accept_step(t, y, aux_new, aux1, peak, last, p, phi_amb, record_every, rec_t, rec_y, rec_aux,
                prev_t, prev_y, prev_aux, flags, stats):
    """Take the outputs ``aux_new`` of the accepted step to ``(t, y)`` into ``aux1``, count it in
    ``stats[0]``, record it, and return 0, or the code of a physical end (``STOP_PENETRATION``,
    ``STOP_AMB``) the state reached."""
    stats[0] += 1
    event = contact_event(aux_new, aux1, peak)
    aux1[:] = aux_new
    stop = physical_stop(y, aux1, p, phi_amb)
    record_step(t, y, aux1, event, last or stop != 0, record_every, rec_t, rec_y, rec_aux,
                prev_t, prev_y, prev_aux, flags)
    return stop
