"""Outer-race support: tolerance-ring stiffness and damping (paper 2.1.3, Eqs. 21-22; Eq. 42).

* Eq. 21 (Smith): ``K_s = 4.8 E_spring w (t/p)^3`` for a wave spring of width ``w``, thickness
  ``t`` and wave pitch ``p``. Eq. 42 prints the same formula without the cube; with Table 5's
  inputs it gives ~1e9 N/m, a hundredfold too stiff, while Eq. 21 reproduces Table 6 --
  ``tolerance_ring_stiffness_eq42`` exists only to show that.
* Eq. 22 (Rao): ``C_s = 2 zeta sqrt(K_s m)`` for a damping ratio ``zeta`` and moving mass ``m``.
* ``resolve_support(machine, name)`` turns a configuration of ``data/supports.toml`` into a
  ``Support`` (rigid, or Ks || Cs with a moving mass) for the drop engine.

>>> from rotordrop.params import load_machine
>>> s = resolve_support(load_machine(), "Cs2")
>>> s.rigid, s.stiffness_N_m, round(s.damping_N_s_m, 2), s.moving_mass_kg
(False, 25200000.0, 18.73, 0.87)
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from .validation import check_real

__all__ = ["tolerance_ring_stiffness", "tolerance_ring_stiffness_eq42", "support_damping",
           "ring_stiffness", "Support", "resolve_support", "static_sag_m", "check_static_sag", "with_support"]


def _ring_inputs(E_spring, width, thickness, pitch):
    o = "tolerance_ring"
    check_real(o, "E_spring", E_spring, 1e8, 2e12)
    check_real(o, "width", width, 0.0, 1.0, lo_open=True, hint="is it in mm?")
    check_real(o, "thickness", thickness, 0.0, 0.05, lo_open=True, hint="is it in mm?")
    check_real(o, "pitch", pitch, 0.0, 0.5, lo_open=True, hint="is it in mm?")


def tolerance_ring_stiffness(E_spring, width, thickness, pitch):
    """Eq. 21: ``K_s = 4.8 E w (t/p)^3`` [N/m].

    >>> round(tolerance_ring_stiffness(197e9, 0.026, 0.00037, 0.0075) / 1e6, 3)   # Table 6: 2.95
    2.952
    >>> tolerance_ring_stiffness(197e9, 0.026, 0.00037, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: tolerance_ring.pitch = 0.0 is outside the accepted range (0, 0.5] (is it in mm?)
    """
    _ring_inputs(E_spring, width, thickness, pitch)
    return 4.8 * E_spring * width * (thickness / pitch) ** 3


def tolerance_ring_stiffness_eq42(E_spring, width, thickness, pitch):
    """Eq. 42 as printed, ``4.8 E w (t/p)`` without the cube: a typesetting error (see module doc).

    >>> round(tolerance_ring_stiffness_eq42(197e9, 0.026, 0.00037, 0.0075) / 1e9, 3)
    1.213
    """
    _ring_inputs(E_spring, width, thickness, pitch)
    return 4.8 * E_spring * width * (thickness / pitch)


def support_damping(damping_ratio, stiffness, mass):
    """Eq. 22: ``C_s = 2 zeta sqrt(K_s m)`` [N s/m].

    >>> round(support_damping(0.001, 2.52e7, 0.87), 2), round(support_damping(0.002, 2.52e7, 0.87), 2)
    (9.36, 18.73)
    """
    o = "support_damping"
    z = check_real(o, "damping_ratio", damping_ratio, 0.0, 1.0)
    k = check_real(o, "stiffness", stiffness, 0.0, 1e12, lo_open=True)
    m = check_real(o, "mass", mass, 0.0, 1e3, lo_open=True)
    return 2.0 * z * math.sqrt(k * m)


def ring_stiffness(ring) -> float:
    """Eq. 21 for a ``rotordrop.params.ToleranceRing`` (a Table 5 design)."""
    return tolerance_ring_stiffness(ring.E_spring_Pa, ring.width_m, ring.thickness_m, ring.pitch_m)


@dataclass(frozen=True)
class Support:
    """How the outer race is held: rigid, or on ``stiffness_N_m`` || ``damping_N_s_m`` with a moving mass.

    >>> Support("rigid", True, 0.0, 0.0, 0.0).rigid
    True
    >>> Support("x", False, -1.0, 0.0, 0.87)
    Traceback (most recent call last):
    ...
    ValueError: Support[x].stiffness_N_m = -1.0 is outside the accepted range (0, 1e+12]
    """
    name: str
    rigid: bool
    stiffness_N_m: float
    damping_N_s_m: float
    moving_mass_kg: float

    def __post_init__(self):
        o = f"Support[{self.name}]"
        if not isinstance(self.rigid, bool):
            raise ValueError(f"{o}.rigid = {self.rigid!r} must be true or false")
        if self.rigid:
            return
        check_real(o, "stiffness_N_m", self.stiffness_N_m, 0.0, 1e12, lo_open=True)
        check_real(o, "damping_N_s_m", self.damping_N_s_m, 0.0, 1e9)
        check_real(o, "moving_mass_kg", self.moving_mass_kg, 0.0, 1e3, lo_open=True)


def resolve_support(machine, name) -> Support:
    """The ``Support`` of configuration ``name`` in ``machine.supports`` (``data/supports.toml``).

    ``rigid`` -> rigid outer race. A ring configuration takes Ks from its Table 5 design by Eq. 21
    (or its explicit ``stiffness_N_m``), the moving mass from ``moving_mass_kg`` (or the design's
    ``mass_kg``) and Cs by Eq. 22 with its ``damping_ratio``.

    >>> from rotordrop.params import load_machine
    >>> m = load_machine()
    >>> round(resolve_support(m, "design4").stiffness_N_m / 1e6, 2)
    25.58
    >>> resolve_support(m, "nope")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: support = 'nope' is not one of ['Cs1', 'Cs2', 'design1', ..., 'rigid']
    """
    if name not in machine.supports:
        raise ValueError(f"support = {name!r} is not one of {sorted(machine.supports)}")
    cfg = machine.supports[name]
    if cfg.kind == "rigid":
        return Support(name, True, 0.0, 0.0, 0.0)
    ring = machine.rings[cfg.ring] if cfg.ring is not None else None
    ks = cfg.stiffness_N_m if cfg.stiffness_N_m is not None else ring_stiffness(ring)
    mass = cfg.moving_mass_kg if cfg.moving_mass_kg is not None else ring.mass_kg
    return Support(name, False, float(ks), support_damping(cfg.damping_ratio, ks, mass), float(mass))


def static_sag_m(machine, name) -> tuple:
    """Static sag [m] of each TDB's outer race on support ``name`` under the resting rotor.

    Each support carries its share of the rotor weight by the lever rule between the two TDB
    nodes (the centre of mass from ``params.rigid_body_properties``) plus its own moving mass:
    sag = (m_share + m_moving) g / Ks. A rigid support does not sag.

    >>> from rotordrop.params import load_machine
    >>> [round(s * 1e6, 2) for s in static_sag_m(load_machine(), "Cs2")]
    [7.12, 6.0]
    """
    from .params import GRAVITY_M_S2, rigid_body_properties
    sup = resolve_support(machine, name)
    if sup.rigid:
        return (0.0, 0.0)
    rotor = machine.rotor
    mass, _, zc = rigid_body_properties(rotor, machine.material.rho, with_center=True)
    le = rotor.length_m / rotor.n_elements
    z1, z2 = (n * le for n in rotor.tdb_nodes)
    share2 = min(max((zc - z1) / (z2 - z1), 0.0), 1.0)     # lever rule, clipped for an overhung CoM
    shares = (1.0 - share2, share2)
    return tuple((sh * mass + sup.moving_mass_kg) * GRAVITY_M_S2 / sup.stiffness_N_m for sh in shares)


def check_static_sag(machine, name, air_gap_m) -> None:
    """``ValueError`` if support ``name`` lets the resting rotor sink by the air gap or more.

    A sag of the whole TDB gap would leave the shaft resting beyond the gap, on the magnetic
    bearing (whose gap is typically twice the TDB gap): the drop would be meaningless.

    >>> from rotordrop.params import load_machine
    >>> check_static_sag(load_machine(), "Cs2", 1e-4) is None
    True
    """
    sag = max(static_sag_m(machine, name))
    if sag >= air_gap_m:
        cfg = machine.supports[name]
        sup = resolve_support(machine, name)
        raise ValueError(
            f"DropCase.support = {name!r}: the resting rotor would sag {sag:.3g} m on it, not less than the air gap "
            f"air_gap_m = {air_gap_m:g} m (Ks = {sup.stiffness_N_m:.4g} N/m, moving mass "
            f"{sup.moving_mass_kg:g} kg; accepted: (share of rotor weight + moving mass) g / Ks < air_gap_m; "
            f"is [{cfg.name}] moving_mass_kg in grams or stiffness_N_m in N/mm?)")


def with_support(machine, name, *, damping_ratio, thickness_m=None, stiffness_N_m=None,
                 ring="Design_1", moving_mass_kg=None):
    """A copy of ``machine`` with one more support configuration ``name`` (for sweeps over
    ring thickness or damping that ``data/supports.toml`` does not list).

    Give ``thickness_m`` for a tolerance ring like Table 5's ``ring`` but of that thickness
    (Ks by Eq. 21), or ``stiffness_N_m`` directly; ``damping_ratio`` sets Cs by Eq. 22 with the
    ring's mass (or ``moving_mass_kg``).

    >>> from rotordrop.params import load_machine
    >>> from rotordrop.support import resolve_support
    >>> m = with_support(load_machine(), "thin", thickness_m=0.37e-3, damping_ratio=0.05)
    >>> s = resolve_support(m, "thin")
    >>> round(s.stiffness_N_m / 1e6, 3), round(s.damping_N_s_m, 1)        # Eq. 21 (Table 6: 2.95)
    (2.952, 160.3)
    >>> with_support(load_machine(), "x", damping_ratio=0.01)
    Traceback (most recent call last):
    ...
    ValueError: with_support(x): give exactly one of thickness_m or stiffness_N_m
    """
    from .params import SupportConfig      # params imports nothing from here; deferred for import speed
    if (thickness_m is None) == (stiffness_N_m is None):
        raise ValueError(f"with_support({name}): give exactly one of thickness_m or stiffness_N_m")
    if ring not in machine.rings:
        raise ValueError(f"with_support({name}): ring = {ring!r} is not one of {sorted(machine.rings)}")
    base = machine.rings[ring]
    rings = dict(machine.rings)
    if thickness_m is not None:
        ring_name = f"{name}_ring"
        rings[ring_name] = dataclasses.replace(base, design=ring_name, thickness_m=thickness_m)
        mass = {} if moving_mass_kg is None else {"moving_mass_kg": moving_mass_kg}
        cfg = SupportConfig(name=name, kind="ring", ring=ring_name, damping_ratio=damping_ratio,
                            source=f"custom: {ring} with t = {thickness_m * 1e3:.3g} mm", **mass)
    else:
        cfg = SupportConfig(name=name, kind="ring", stiffness_N_m=stiffness_N_m, damping_ratio=damping_ratio,
                            moving_mass_kg=base.mass_kg if moving_mass_kg is None else moving_mass_kg,
                            source=f"custom: Ks = {stiffness_N_m:.4g} N/m")
    return dataclasses.replace(machine, supports={**machine.supports, name: cfg}, rings=rings)
