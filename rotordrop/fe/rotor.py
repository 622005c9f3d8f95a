r"""Assembled rotor: shaft elements, rigid disks, linear bearings (paper 2.2, Eq. 1 matrices).

``Rotor`` assembles the global ``M, K, G, C`` (4 DOF per node, ``[x, y, tx, ty]``; sign convention
in ``rotordrop.fe.element``) of :math:`M\ddot q + (C + \Omega G)\dot q + K q = f` and solves its
state-space eigenproblem for damped natural frequencies, mode shapes with forward/backward whirl
and the Campbell diagram. ``C`` holds only the bearing damping; modal damping of the flexible
modes is added in modal coordinates (``rotordrop.fe.reduction.modal_damping``).

>>> from rotordrop.fe import textbook_rotor
>>> r = textbook_rotor()
>>> r.n_nodes, r.n_dof, round(r.mass_kg, 2)
(7, 28, 107.12)
>>> bool(r.natural_frequencies(0.0)[0] > 0)      # on two bearings: no rigid-body mode
True
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..params import GRAVITY_M_S2, Material
from ..validation import check_choice, check_int, check_real
from .element import section_properties, shaft_element
from .reduction import modal_reduction

__all__ = ["Disk", "LinearBearing", "Rotor", "Modes", "CampbellResult", "amb_bearings",
           "textbook_rotor", "DOF_NAMES"]

DOF_NAMES = ("x", "y", "tx", "ty")


@dataclass(frozen=True)
class Disk:
    """Rigid disk at ``node``: mass [kg], diametral ``Id`` and polar ``Ip`` inertia [kg m^2].

    >>> Disk(node=2, mass=0.8, Id=5e-4, Ip=1e-3).Ip
    0.001
    >>> Disk(node=2, mass=float("nan"), Id=5e-4, Ip=1e-3)
    Traceback (most recent call last):
    ...
    ValueError: Disk.mass = nan must be finite, accepted range (0, 1e+06]
    """
    node: int
    mass: float
    Id: float
    Ip: float

    def __post_init__(self):
        check_int("Disk", "node", self.node, 0, 100_000)
        check_real("Disk", "mass", self.mass, 0.0, 1e6, lo_open=True)
        check_real("Disk", "Id", self.Id, 0.0, 1e6)
        check_real("Disk", "Ip", self.Ip, 0.0, 1e6)


@dataclass(frozen=True)
class LinearBearing:
    """Linear bearing at ``node``: direct stiffness [N/m] and damping [N s/m] in x and y.

    >>> LinearBearing(node=0, kxx=1e7, kyy=-1.0)
    Traceback (most recent call last):
    ...
    ValueError: LinearBearing.kyy = -1.0 is outside the accepted range [0, 1e+13]
    """
    node: int
    kxx: float
    kyy: float
    cxx: float = 0.0
    cyy: float = 0.0

    def __post_init__(self):
        check_int("LinearBearing", "node", self.node, 0, 100_000)
        for name in ("kxx", "kyy"):
            check_real("LinearBearing", name, getattr(self, name), 0.0, 1e13)
        for name in ("cxx", "cyy"):
            check_real("LinearBearing", name, getattr(self, name), 0.0, 1e10)


@dataclass(frozen=True)
class Modes:
    """Damped modes at one speed, ascending in frequency.

    ``shapes[:, j]`` is the complex displacement part of eigenvector ``j`` scaled so that its
    largest translation is 1 (real). ``whirl[j]`` is ``"forward"`` (orbits turn from +x to +y,
    with the spin), ``"backward"``, or ``"none"`` for a zero-frequency (real-eigenvalue) mode.
    At zero speed a degenerate x/y pair has no definite whirl: its labels are arbitrary.
    """
    speed_rad_s: float
    frequencies_rad_s: np.ndarray
    eigenvalues: np.ndarray
    damping_ratio: np.ndarray
    shapes: np.ndarray
    whirl: tuple


@dataclass(frozen=True)
class CampbellResult:
    """Campbell diagram: ``frequencies_rad_s[i, j]`` and ``whirl[i, j]`` of mode ``j`` at speed ``i``."""
    speeds_rad_s: np.ndarray
    frequencies_rad_s: np.ndarray
    whirl: np.ndarray

    def critical_speeds(self, order: float = 1.0) -> list:
        """Crossings of each branch with the line ``frequency = order x speed``: critical speeds.

        Linear interpolation between the two speeds that bracket a sign change of
        ``frequency - order * speed`` along each sorted branch; the whirl direction is the one
        at the upper bracketing speed.

        Returns
        -------
        list of (speed_rad_s, whirl)
            In branch order, then speed order.

        >>> c = CampbellResult(np.array([0.0, 10.0]), np.array([[5.0], [7.0]]),
        ...                    np.array([["forward"], ["forward"]]))
        >>> [(round(s, 4), w) for s, w in c.critical_speeds()]
        [(6.25, 'forward')]
        """
        speeds = np.asarray(self.speeds_rad_s, dtype=float)
        out = []
        for j in range(self.frequencies_rad_s.shape[1]):
            d = self.frequencies_rad_s[:, j] - order * speeds
            for i in np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:])):
                s = speeds[i] - d[i] * (speeds[i + 1] - speeds[i]) / (d[i + 1] - d[i])
                out.append((float(s), str(self.whirl[i + 1, j])))
        return out


def _element_list(elements):
    out = []
    try:
        items = list(elements)
    except TypeError:
        raise ValueError(f"Rotor.elements = {elements!r} must be a sequence of "
                         "(length, outer_diameter, inner_diameter)") from None
    if not items:
        raise ValueError("Rotor.elements is empty: give at least one (length, outer_diameter, inner_diameter)")
    for i, e in enumerate(items):
        if len(e) != 3:
            raise ValueError(f"Rotor.elements[{i}] = {e!r} must be (length, outer_diameter, inner_diameter)")
        L = check_real("Rotor", f"elements[{i}].length", e[0], 0.0, 100.0, lo_open=True, hint="is it in mm?")
        do = check_real("Rotor", f"elements[{i}].outer_diameter", e[1], 0.0, 10.0, lo_open=True,
                        hint="is it in mm?")
        di = check_real("Rotor", f"elements[{i}].inner_diameter", e[2], 0.0, do, hi_open=True,
                        hint="inner diameter must be below the outer diameter")
        out.append((L, do, di))
    return tuple(out)


class Rotor:
    """Finite-element rotor: ``elements`` in order along +z, rigid ``disks``, linear ``bearings``.

    Parameters
    ----------
    elements : sequence of (length, outer_diameter, inner_diameter)
        Shaft elements [m]; element ``i`` joins nodes ``i`` and ``i + 1``.
    material : rotordrop.params.Material
    disks : sequence of Disk
    bearings : sequence of LinearBearing

    Attributes
    ----------
    M, K, G, C : ndarray (n_dof, n_dof)
        Mass, stiffness (shaft + bearings), gyroscopic per unit spin, damping (bearings only).
    n_nodes, n_dof, node_z_m
        Node count, ``4 * n_nodes``, node positions [m] from the first node.
    mass_kg, center_of_mass_m, polar_inertia_kg_m2, transverse_inertia_kg_m2
        Rigid-body properties; the transverse inertia is about the centre of mass.
    """

    def __init__(self, elements, material, disks=(), bearings=()):
        if not isinstance(material, Material):
            raise ValueError(f"Rotor.material = {material!r} must be a rotordrop.params.Material")
        self.elements = _element_list(elements)
        self.material = material
        self.n_nodes = len(self.elements) + 1
        self.n_dof = 4 * self.n_nodes
        self.node_z_m = np.concatenate([[0.0], np.cumsum([e[0] for e in self.elements])])
        self.disks = tuple(disks)
        self.bearings = tuple(bearings)
        for name, items, cls in (("disks", self.disks, Disk), ("bearings", self.bearings, LinearBearing)):
            for k, item in enumerate(items):
                if not isinstance(item, cls):
                    raise ValueError(f"Rotor.{name}[{k}] = {item!r} must be a {cls.__name__}")
                check_int("Rotor", f"{name}[{k}].node", item.node, 0, self.n_nodes - 1)
        self._assemble()
        self._mass_properties()
        self._state_cache = None

    # -- assembly -----------------------------------------------------------------------------
    def _assemble(self):
        n = self.n_dof
        M, K, G, C = (np.zeros((n, n)) for _ in range(4))
        for i, (L, do, di) in enumerate(self.elements):
            Me, Ke, Ge = shaft_element(L, do, di, self.material)
            s = slice(4 * i, 4 * i + 8)
            M[s, s] += Me
            K[s, s] += Ke
            G[s, s] += Ge
        for d in self.disks:
            x, y, tx, ty = (self.dof(d.node, c) for c in DOF_NAMES)
            M[x, x] += d.mass
            M[y, y] += d.mass
            M[tx, tx] += d.Id
            M[ty, ty] += d.Id
            G[tx, ty] += d.Ip          # same sign as the shaft's G[tx, ty] (module docstring)
            G[ty, tx] -= d.Ip
        for amb in self.bearings:
            x, y = self.dof(amb.node, "x"), self.dof(amb.node, "y")
            K[x, x] += amb.kxx
            K[y, y] += amb.kyy
            C[x, x] += amb.cxx
            C[y, y] += amb.cyy
        self.M, self.K, self.G, self.C = M, K, G, C

    def _mass_properties(self):
        rho = self.material.rho
        m, zc, Id, Ip = [], [], [], []
        for (L, do, di), z0 in zip(self.elements, self.node_z_m[:-1]):
            A, _ = section_properties(do, di)
            me = rho * A * L
            r2 = (do**2 + di**2) / 4.0                       # ro^2 + ri^2
            m.append(me)
            zc.append(z0 + L / 2)
            Id.append(me * (r2 / 4.0 + L**2 / 12.0))         # hollow cylinder about its centre
            Ip.append(me * r2 / 2.0)
        for d in self.disks:
            m.append(d.mass)
            zc.append(self.node_z_m[d.node])
            Id.append(d.Id)
            Ip.append(d.Ip)
        m, zc = np.array(m), np.array(zc)
        self.mass_kg = float(m.sum())
        self.center_of_mass_m = float((m * zc).sum() / self.mass_kg)
        self.transverse_inertia_kg_m2 = float(np.sum(Id) + (m * (zc - self.center_of_mass_m) ** 2).sum())
        self.polar_inertia_kg_m2 = float(np.sum(Ip))

    @classmethod
    def from_machine(cls, machine, bearings=()):
        """The paper's rotor from ``machine.rotor`` and ``machine.material``; free-free by default.

        >>> from rotordrop.params import load_machine
        >>> r = Rotor.from_machine(load_machine())
        >>> r.n_nodes, r.n_dof
        (73, 292)
        """
        disks = [Disk(node=d.node, mass=d.mass_kg, Id=d.Id_kg_m2, Ip=d.Ip_kg_m2)
                 for d in machine.rotor.disks]
        return cls(machine.rotor.elements, machine.material, disks=disks, bearings=bearings)

    def static_reactions(self, nodes, gravity_m_s2: float = GRAVITY_M_S2) -> np.ndarray:
        """Static support forces [N] (upwards) at two ``nodes`` holding the rigid rotor's weight.

        Beam statics (lever rule about the centre of mass): ``W (z2 - zc) / (z2 - z1)`` at
        ``nodes[0]`` and ``W (zc - z1) / (z2 - z1)`` at ``nodes[1]``, ``W = m g``; they sum to the
        weight. Divide by ``gravity_m_s2`` for each support's static mass share.

        Returns
        -------
        ndarray, shape (2,)

        >>> from rotordrop.params import load_machine
        >>> m = load_machine()
        >>> r = Rotor.from_machine(m)
        >>> W = r.static_reactions(m.rotor.tdb_nodes)
        >>> W.round(1), bool(np.isclose(W.sum(), r.mass_kg * GRAVITY_M_S2))
        (array([171. , 142.6]), True)
        """
        nodes = tuple(nodes)
        if len(nodes) != 2:
            raise ValueError(f"Rotor.static_reactions: nodes = {nodes!r}; accepted: two node indices")
        for k, n in enumerate(nodes):
            check_int("Rotor.static_reactions", f"nodes[{k}]", n, 0, self.n_nodes - 1)
        z1, z2 = (self.node_z_m[n] for n in nodes)
        if z1 == z2:
            raise ValueError(f"Rotor.static_reactions: nodes = {nodes!r} are at the same axial position")
        share2 = (self.center_of_mass_m - z1) / (z2 - z1)
        weight = self.mass_kg * float(gravity_m_s2)
        return weight * np.array([1.0 - share2, share2])

    def with_bearings(self, bearings):
        """The same shaft and disks on other bearings (a new ``Rotor``)."""
        return Rotor(self.elements, self.material, self.disks, bearings)

    def dof(self, node: int, direction: str) -> int:
        """Global index of DOF ``direction`` (``"x"``, ``"y"``, ``"tx"``, ``"ty"``) at ``node``.

        >>> textbook_rotor().dof(2, "ty")
        11
        """
        check_int("Rotor.dof", "node", node, 0, self.n_nodes - 1)
        check_choice("Rotor.dof", "direction", direction, DOF_NAMES)
        return 4 * node + DOF_NAMES.index(direction)

    # -- eigenproblems ------------------------------------------------------------------------
    def _state_matrices(self, n_basis):
        """``(M^-1 K, M^-1 C, M^-1 G, Phi)`` of the full model or of ``n_basis`` planar modes/plane."""
        key = n_basis
        if self._state_cache is None:
            self._state_cache = {}
        if key not in self._state_cache:
            if n_basis is None:
                cho = sla.cho_factor(self.M)
                mats = tuple(sla.cho_solve(cho, X) for X in (self.K, self.C, self.G)) + (None,)
            else:
                basis = modal_reduction(self, n_basis)
                mats = (basis.K, basis.phi.T @ self.C @ basis.phi, basis.G, basis.phi)
            self._state_cache[key] = mats
        return self._state_cache[key]

    def _eig(self, speed_rad_s, gyroscopic, vectors, n_basis=None):
        check_real("Rotor", "speed_rad_s", speed_rad_s, -1e7, 1e7)
        MiK, MiC, MiG, phi = self._state_matrices(n_basis)
        n = MiK.shape[0]
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -MiK
        A[n:, n:] = -(MiC + float(speed_rad_s) * MiG) if gyroscopic else -MiC
        if vectors:
            lam, V = sla.eig(A, check_finite=False)
        else:
            lam, V = sla.eigvals(A, check_finite=False), None
        # One entry per pair: complex eigenvalues come in exact conjugate pairs (keep Im > 0);
        # real ones (rigid-body, overdamped) are paired in ascending |lambda| order.
        cplx = np.flatnonzero(lam.imag > 0)
        real = np.flatnonzero(lam.imag == 0)
        real = real[np.argsort(np.abs(lam[real]))][::2]
        keep = np.concatenate([cplx, real])
        keep = keep[np.lexsort((np.abs(lam[keep]), lam[keep].imag))]
        if V is None:
            return lam[keep], None
        V = V[:n, keep]
        return lam[keep], (V if phi is None else phi @ V)

    def natural_frequencies(self, speed_rad_s: float = 0.0, gyroscopic: bool = True) -> np.ndarray:
        """Damped natural frequencies [rad/s] at spin ``speed_rad_s``, ascending, one per pair.

        ``gyroscopic=False`` drops ``speed * G`` (the paper's model neglected it).

        >>> r = textbook_rotor()
        >>> f = r.natural_frequencies(0.0) / (2 * np.pi)
        >>> len(f) == r.n_dof, bool(np.all(np.diff(f) >= 0))
        (True, True)
        """
        lam, _ = self._eig(speed_rad_s, gyroscopic, vectors=False)
        return lam.imag.copy()

    def modes(self, speed_rad_s: float = 0.0, n_modes: int | None = None, gyroscopic: bool = True,
              n_basis: int | None = None) -> Modes:
        """Damped modes at ``speed_rad_s``: frequencies, complex shapes, whirl direction.

        ``n_basis`` solves in the first ``n_basis`` planar modes per plane of the non-rotating
        rotor (``modal_reduction``) instead of all DOFs: much faster, accurate for the low modes.
        The whirl of a mode is the sign of :math:`\\sum_n \\mathrm{Im}(X_n \\bar Y_n)`, the summed
        signed orbit area of the node translations: positive for orbits turning +x -> +y.

        >>> r = textbook_rotor()
        >>> m = r.modes(2000.0, n_modes=2)
        >>> m.whirl
        ('backward', 'forward')
        """
        lam, V = self._eig(speed_rad_s, gyroscopic, vectors=True, n_basis=n_basis)
        if n_modes is not None:
            check_int("Rotor.modes", "n_modes", n_modes, 1, len(lam))
            lam, V = lam[:n_modes], V[:, :n_modes]
        X, Y = V[0::4], V[1::4]
        area = np.sum(np.imag(X * np.conj(Y)), axis=0)
        whirl = tuple("none" if w == 0 else ("forward" if a > 0 else "backward")
                      for w, a in zip(lam.imag, area))
        trans = np.concatenate([X, Y])
        big = trans[np.argmax(np.abs(trans), axis=0), np.arange(V.shape[1])]
        pure = np.abs(big) == 0                       # no translation at all: scale by the largest DOF
        big[pure] = V[np.argmax(np.abs(V[:, pure]), axis=0), np.flatnonzero(pure)]
        shapes = V / big
        mag = np.abs(lam)
        zeta = np.where(mag > 0, -lam.real / np.where(mag > 0, mag, 1.0), 0.0)
        return Modes(float(speed_rad_s), lam.imag.copy(), lam, zeta, shapes, whirl)

    def campbell(self, speeds_rad_s, n_modes: int = 10, gyroscopic: bool = True,
                 n_basis: int | None = None) -> CampbellResult:
        """Natural frequencies and whirl of the lowest ``n_modes`` modes at each speed.

        ``n_basis`` as in ``modes`` (e.g. 30 for a fast, accurate diagram of the lowest modes).

        >>> c = textbook_rotor().campbell([0.0, 1000.0, 2000.0], n_modes=4)
        >>> c.frequencies_rad_s.shape
        (3, 4)
        >>> c2 = textbook_rotor(24).campbell([0.0, 1000.0, 2000.0], n_modes=4, n_basis=12)
        >>> c3 = textbook_rotor(24).campbell([0.0, 1000.0, 2000.0], n_modes=4)
        >>> bool(np.allclose(c2.frequencies_rad_s, c3.frequencies_rad_s, rtol=1e-4))
        True
        """
        speeds = np.atleast_1d(np.asarray(speeds_rad_s, dtype=float))
        freqs = np.zeros((len(speeds), n_modes))
        whirl = np.empty((len(speeds), n_modes), dtype=object)
        for i, s in enumerate(speeds):
            m = self.modes(s, n_modes=n_modes, gyroscopic=gyroscopic, n_basis=n_basis)
            freqs[i] = m.frequencies_rad_s
            whirl[i] = m.whirl
        return CampbellResult(speeds, freqs, whirl)


def amb_bearings(machine) -> tuple:
    """The magnetic bearings as linear supports (``amb_nodes``, ``amb_stiffness_N_m``, ``amb_damping_N_s_m``).

    >>> from rotordrop.params import load_machine
    >>> [amb.node for amb in amb_bearings(load_machine())]
    [21, 60]
    """
    r = machine.rotor
    return tuple(LinearBearing(node=n, kxx=r.amb_stiffness_N_m, kyy=r.amb_stiffness_N_m,
                               cxx=r.amb_damping_N_s_m, cyy=r.amb_damping_N_s_m) for n in r.amb_nodes)


def textbook_rotor(n_elements: int = 6, bearing_stiffness_N_m: float = 1e6) -> Rotor:
    """Friswell et al. (2010) Example 5.9.1-type rotor: 1.5 m, 50 mm steel shaft, two disks, two bearings.

    Steel disks 70 mm thick, 280 mm and 350 mm outside diameter on the 50 mm shaft, at 1/3 and
    2/3 of the length
    (requires ``n_elements`` divisible by 6), isotropic bearings of ``bearing_stiffness_N_m``
    at both ends. Shared by doctests, tests and notebooks.
    """
    check_int("textbook_rotor", "n_elements", n_elements, 6, 6000)
    if n_elements % 6:
        raise ValueError(f"textbook_rotor.n_elements = {n_elements} must be a multiple of 6")
    steel = Material(E=211e9, nu=211.0 / 162.4 - 1.0, rho=7810.0)   # G = 81.2 GPa
    L = 1.5 / n_elements
    disks = []
    for node, D in ((n_elements // 3, 0.28), (2 * n_elements // 3, 0.35)):
        d, w = 0.05, 0.07                          # disk bore = shaft diameter, width
        m = steel.rho * np.pi / 4 * (D**2 - d**2) * w
        Ip = m * (D**2 + d**2) / 8
        disks.append(Disk(node=node, mass=float(m), Id=float(Ip / 2 + m * w**2 / 12), Ip=float(Ip)))
    bearings = [LinearBearing(node=n, kxx=bearing_stiffness_N_m, kyy=bearing_stiffness_N_m)
                for n in (0, n_elements)]
    return Rotor([(L, 0.05, 0.0)] * n_elements, steel, disks, bearings)
