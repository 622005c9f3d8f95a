"""Field checks shared by every parameter dataclass.

Each check raises ``ValueError`` naming the owner, the field, the value and the accepted range, so
that ``dataclasses.replace(obj, field=bad)`` and a bad data file both explain themselves.
"""
from __future__ import annotations

import math
from numbers import Integral, Real

__all__ = ["check_real", "check_int", "check_choice", "check_keys"]


def _fmt_range(lo, hi, lo_open, hi_open):
    left = "(" if lo_open else "["
    right = ")" if hi_open else "]"
    return f"{left}{lo:g}, {hi:g}{right}"


def check_real(owner: str, field: str, value, lo=-math.inf, hi=math.inf, *,
               lo_open=False, hi_open=False, hint: str = "") -> float:
    """Return ``value`` as a float or raise ``ValueError`` if it is not finite or out of range.

    >>> check_real("Material", "nu", 0.3, 0.0, 0.5, lo_open=True, hi_open=True)
    0.3
    >>> check_real("Material", "nu", 0.7, 0.0, 0.5, lo_open=True, hi_open=True)
    Traceback (most recent call last):
    ...
    ValueError: Material.nu = 0.7 is outside the accepted range (0, 0.5)
    """
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{owner}.{field} = {value!r} must be a real number")
    v = float(value)
    rng = _fmt_range(lo, hi, lo_open, hi_open)
    if not math.isfinite(v):
        raise ValueError(f"{owner}.{field} = {value!r} must be finite, accepted range {rng}")
    bad = (v < lo or v > hi or (lo_open and v == lo) or (hi_open and v == hi))
    if bad:
        extra = f" ({hint})" if hint else ""
        raise ValueError(f"{owner}.{field} = {value!r} is outside the accepted range {rng}{extra}")
    return v


def check_int(owner: str, field: str, value, lo: int, hi: int) -> int:
    """Return ``value`` as an int in ``[lo, hi]`` or raise ``ValueError``.

    >>> check_int("Rotor", "node", 80, 0, 72)
    Traceback (most recent call last):
    ...
    ValueError: Rotor.node = 80 is outside the accepted range [0, 72]
    """
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise ValueError(f"{owner}.{field} = {value!r} must be an integer in [{lo}, {hi}]")
    if not lo <= value <= hi:
        raise ValueError(f"{owner}.{field} = {value!r} is outside the accepted range [{lo}, {hi}]")
    return int(value)


def check_choice(owner: str, field: str, value, choices) -> str:
    """Return ``value`` if it is one of ``choices`` or raise ``ValueError`` listing them."""
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{owner}.{field} = {value!r} is not one of {sorted(choices)}")
    return value


def check_keys(where: str, given, accepted, required=None) -> None:
    """Raise ``ValueError`` on keys not in ``accepted`` or missing from ``required``.

    >>> check_keys("[bearing]", {"n_balls", "colour"}, {"n_balls"})
    Traceback (most recent call last):
    ...
    ValueError: [bearing]: unknown key(s) ['colour']; accepted: ['n_balls']
    """
    unknown = sorted(set(given) - set(accepted))
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown}; accepted: {sorted(accepted)}")
    missing = sorted(set(accepted if required is None else required) - set(given))
    if missing:
        raise ValueError(f"{where}: missing key(s) {missing}")
