"""Peaks of a recorded drop: the one definition of "impact peak" and the refined sample peak.

A module below both ``result`` (``DropResult.impact_peaks``) and ``diagnostics``, so that
neither imports the other in a circle. Functions read any object with ``DropResult``'s arrays.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["IMPACT_WINDOW_S", "refined_peak", "impact_peak"]

#: the impact phase of a drop: the fall, the first impact and the rebounds before the bouncing
#: turns chaotic (two runs of any tolerance part after ~40 ms, notebook 06)
IMPACT_WINDOW_S = 0.05


def refined_peak(t: np.ndarray, f: np.ndarray) -> tuple:
    """Largest value of a sampled smooth signal, refined by a parabola through the top 3 samples.

    The recorded steps straddle a contact-force peak; the vertex of the interpolating parabola
    recovers the peak to third order in the step size instead of second.

    >>> t = np.linspace(0, 1, 12); f = np.sin(np.pi * t)
    >>> round(float(f.max()), 4), round(refined_peak(t, f)[1], 4)
    (0.9898, 1.0)
    """
    k = int(np.argmax(f))
    if k == 0 or k == len(f) - 1 or f[k] <= 0:
        return float(t[k]), float(f[k])
    t0, t1, t2 = t[k - 1], t[k], t[k + 1]
    f0, f1, f2 = f[k - 1], f[k], f[k + 1]
    d1 = (f1 - f0) / (t1 - t0)
    d2 = (f2 - f1) / (t2 - t1)
    c = (d2 - d1) / (t2 - t0)
    if c >= 0:
        return float(t1), float(f1)
    b = d1 - c * (t0 + t1)
    tv = -b / (2 * c)
    if not t0 <= tv <= t2:
        return float(t1), float(f1)
    fv = f0 + d1 * (tv - t0) + c * (tv - t0) * (tv - t1)
    return float(tv), float(max(fv, f1))


def _check_result(result) -> int:
    """Number of samples of ``result``, after checking it is a history the diagnostics can read."""
    t = np.asarray(result.t)
    n = t.shape[0] if t.ndim == 1 else -1
    if n < 2:
        raise ValueError(f"result.t has shape {t.shape}; diagnostics need a history of shape (n,) "
                         "with n >= 2 samples")
    if not np.all(np.diff(t) > 0):
        raise ValueError("result.t must be strictly increasing (one row per accepted step)")
    for name, shape in (("contact_force_N", (n, 2)), ("displacement_m", (n, 2, 2)),
                        ("outer_race_m", (n, 2, 2)), ("rotor_speed_rad_s", (n,))):
        got = np.shape(getattr(result, name))
        if got != shape:
            raise ValueError(f"result.{name} has shape {got}; expected {shape} for {n} samples")
    return n


def _check_tdb(b) -> int:
    if isinstance(b, bool) or not isinstance(b, (int, np.integer)) or b not in (0, 1):
        raise ValueError(f"b = {b!r} is not a TDB index; accepted: 0 (TDB1) or 1 (TDB2)")
    return int(b)


def _check_positive(name: str, value) -> float:
    if not isinstance(value, (int, float, np.integer, np.floating)) or not math.isfinite(value) \
            or value <= 0:
        raise ValueError(f"{name} = {value!r} must be a finite number > 0")
    return float(value)


def impact_peak(result, window_s: float = IMPACT_WINDOW_S) -> np.ndarray:
    """Peak contact force per TDB over ``[t[0], window_s]``, refined between steps [N].

    The one definition of "impact peak" (``DropResult.impact_peaks`` and
    ``drop.diagnostics`` use it).

    Parameters
    ----------
    result : DropResult
    window_s : float
        End of the impact window [s], > 0; default ``IMPACT_WINDOW_S``.

    Returns
    -------
    ndarray, shape (2,)
        Per-TDB peak force [N] (0 where the TDB had no contact in the window).

    Examples
    --------
    A 1 kN half-sine impact sampled every 0.5 ms over its 2.7 ms (the samples miss the top by
    1.5 %, the refined peak by 0.1 %), and a 2 kN one after the window:

    >>> t = np.linspace(0.0, 0.1, 201)
    >>> f = np.where(t <= 2.7e-3, 1e3 * np.sin(np.pi * t / 2.7e-3), 0.0)
    >>> f = np.where((t > 0.06) & (t < 0.07), 2e3, f)
    >>> from rotordrop.drop.diagnostics import synthetic_result
    >>> r = synthetic_result(t, np.zeros((t.size, 2)), f, 1885.0)
    >>> f[t <= 0.05].max().round(1), impact_peak(r).round(1)
    (np.float64(984.8), array([998.9, 998.9]))
    """
    _check_result(result)
    window_s = _check_positive("window_s", window_s)
    t = np.asarray(result.t, dtype=float)
    sel = t <= window_s
    force = np.asarray(result.contact_force_N, dtype=float)
    return np.array([refined_peak(t[sel], force[sel, b])[1] for b in range(2)])
