r"""Planar modal reduction of the non-rotating rotor, for the drop engine (paper Eq. 1 in modes).

The rotor is axisymmetric, so its non-rotating x-z plane (DOFs ``x, ty``) and y-z plane
(``y, tx``) have identical modes; with ``ty = +dx/dz`` and ``tx = -dy/dz`` a y-plane mode is the
x-plane mode with its rotations negated. ``modal_reduction`` returns ``n`` mass-normalised planar
modes placed in x (columns ``0..n-1``) and the same modes placed in y (``n..2n-1``), so that
:math:`q \approx \Phi \eta`, :math:`\Phi^T M \Phi = I`, :math:`\Phi^T K \Phi = \mathrm{diag}(\omega^2, \omega^2)`,
and :math:`\Phi^T G \Phi` couples the planes (it is skew; :math:`\Phi_x^T G \Phi_x = 0`).

Rule for ``n`` (``n_modes_for_cutoff``): keep every planar mode below
``f_cut = DEFAULT_CUTOFF_HZ`` = 5 kHz (the rigid-body modes always count), about ten times the
~0.45 kHz bounce of the rotor on its touchdown bearings; for the paper rotor that is 7 per
plane (2 rigid + 5 bending). Recommended with it: ``residual_nodes=tdb_nodes``, one
residual-flexibility Ritz vector per TDB node and plane, which makes a static force at those
nodes exact and brings the supported frequencies and TDB receptances to < 1e-4 (without it,
0.7-4 %). ``modal_convergence`` is the check (notebook 01, ``fig01_modal_convergence.png``).

>>> from rotordrop.fe import textbook_rotor
>>> basis = modal_reduction(textbook_rotor(), 3)
>>> basis.phi.shape, bool(np.allclose(basis.G, -basis.G.T))
((28, 6), True)

``rotor`` is anything with the ``Rotor`` attributes (``M``, ``K``, ``G``, ``n_nodes``, ``n_dof``,
``node_z_m``): this module imports nothing from ``rotor``, so ``Rotor`` builds on it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..validation import check_int, check_real

__all__ = ["ModalBasis", "modal_reduction", "modal_damping", "planar_frequencies",
           "n_modes_for_cutoff", "DEFAULT_CUTOFF_HZ"]

#: default cut-off of the planar modes kept by the drop engine [Hz]
DEFAULT_CUTOFF_HZ = 5000.0


@dataclass(frozen=True)
class ModalBasis:
    """Real, mass-normalised planar modes of the non-rotating rotor, placed in x then y.

    Attributes
    ----------
    phi : ndarray (n_dof, 2n)
        Columns ``0..n-1``: planar modes in the x-z plane (only ``x, ty`` nonzero); columns
        ``n..2n-1``: the same modes in the y-z plane (only ``y, tx`` nonzero).
    omega_rad_s : ndarray (n,)
        Planar natural frequencies, ascending; exactly 0 for the rigid-body modes.
    M, K, G : ndarray (2n, 2n)
        Identity, ``diag(omega^2, omega^2)`` and ``phi.T @ rotor.G @ phi`` (skew, per unit spin).
    n_rigid : int
        Number of rigid-body modes per plane (2 for a free-free rotor: translation, then
        rotation about the centre of mass).
    """
    phi: np.ndarray
    omega_rad_s: np.ndarray
    M: np.ndarray
    K: np.ndarray
    G: np.ndarray
    n_rigid: int
    node_z_m: np.ndarray

    @property
    def n_modes_per_plane(self) -> int:
        return len(self.omega_rad_s)

    def translation_rows(self, node: int) -> tuple:
        """``(phi[x of node], phi[y of node])``: physical translations = row @ eta.

        >>> from rotordrop.fe import textbook_rotor
        >>> rx, ry = modal_reduction(textbook_rotor(), 2).translation_rows(3)
        >>> rx.shape, bool(np.all(ry[:2] == 0)), bool(np.all(rx[2:] == 0))
        ((4,), True, True)
        """
        check_int("ModalBasis.translation_rows", "node", node, 0, len(self.node_z_m) - 1)
        return self.phi[4 * node].copy(), self.phi[4 * node + 1].copy()


def _planes(rotor):
    """x-plane (x, ty) matrices and the check that the y plane (y, tx) is its mirror image."""
    n = rotor.n_nodes
    ix = np.ravel(np.column_stack([4 * np.arange(n), 4 * np.arange(n) + 3]))
    iy = np.ravel(np.column_stack([4 * np.arange(n) + 1, 4 * np.arange(n) + 2]))
    T = np.tile([1.0, -1.0], n)                      # y-plane vector = T * x-plane vector
    Mx, Kx = rotor.M[np.ix_(ix, ix)], rotor.K[np.ix_(ix, ix)]
    My, Ky = rotor.M[np.ix_(iy, iy)], rotor.K[np.ix_(iy, iy)]
    for name, A, B in (("M", Mx, My), ("K", Kx, Ky)):
        scale = np.abs(A).max()
        if not np.allclose(T[:, None] * A * T[None, :], B, rtol=1e-12, atol=1e-12 * scale):
            raise ValueError(f"modal_reduction: the rotor's y-plane {name} is not the mirror of its "
                             "x-plane (anisotropic bearings?); the x/y planar basis needs an "
                             "axisymmetric rotor with kxx == kyy")
        if np.abs(rotor.M[np.ix_(ix, iy)]).max() > 0 or np.abs(rotor.K[np.ix_(ix, iy)]).max() > 0:
            raise ValueError("modal_reduction: the rotor's x and y planes are coupled when not spinning")
    return ix, iy, T, Mx, Kx


def _rigid_modes(rotor, Mx, Kx):
    """Exact rigid-body modes in the nullspace of Kx: translation, then rotation about the CG."""
    z = rotor.node_z_m
    R = np.zeros((2 * rotor.n_nodes, 2))
    R[0::2, 0] = 1.0                                  # translation x = 1
    R[0::2, 1] = z                                    # rotation: x = z, ty = dx/dz = 1
    R[1::2, 1] = 1.0
    KR = Kx @ R
    scale = (np.abs(Kx) @ np.abs(R)).max(axis=0)
    _, s, Vt = np.linalg.svd(KR / scale)
    null = Vt[np.flatnonzero(np.concatenate([s, np.zeros(2 - len(s))]) < 1e-9)]
    out = []
    for c in null if len(null) < 2 else np.eye(2):
        v = R @ c
        for u in out:                                 # Gram-Schmidt in the mass inner product
            v = v - u * (u @ Mx @ v)
        out.append(v / np.sqrt(v @ Mx @ v))
    return np.array(out).T.reshape(2 * rotor.n_nodes, len(out))


def _planar_modes(rotor):
    ix, iy, T, Mx, Kx = _planes(rotor)
    lam, U = sla.eigh(Kx, Mx)
    Rg = _rigid_modes(rotor, Mx, Kx)
    nr = Rg.shape[1]
    F = U[:, nr:] - Rg @ (Rg.T @ Mx @ U[:, nr:])      # make the flexible modes exactly M-orthogonal
    F /= np.sqrt(np.einsum("ij,ij->j", F, Mx @ F))
    U = np.column_stack([Rg, F])
    omega = np.sqrt(np.clip(np.concatenate([np.zeros(nr), lam[nr:]]), 0.0, None))
    big = np.argmax(np.abs(U[0::2]), axis=0)           # sign: largest translation positive
    U *= np.sign(U[2 * big, np.arange(U.shape[1])])
    return ix, iy, T, omega, U, nr


def planar_frequencies(rotor) -> np.ndarray:
    """All planar natural frequencies [rad/s] of the non-rotating rotor (rigid modes exactly 0).

    >>> from rotordrop.fe import textbook_rotor
    >>> np.round(planar_frequencies(textbook_rotor())[:3], 2)
    array([ 86.66, 274.31, 716.79])
    """
    return _planar_modes(rotor)[3]


def n_modes_for_cutoff(rotor, f_cut_hz: float = DEFAULT_CUTOFF_HZ) -> int:
    """The rule for ``n``: the number of planar modes (rigid ones included) below ``f_cut_hz``.

    >>> from rotordrop.fe import textbook_rotor
    >>> n_modes_for_cutoff(textbook_rotor(), 100.0)    # 13.8, 43.7 Hz; the next is 114 Hz
    2
    """
    check_real("n_modes_for_cutoff", "f_cut_hz", f_cut_hz, 0.0, 1e7, lo_open=True)
    return max(1, int(np.sum(planar_frequencies(rotor) < 2 * np.pi * f_cut_hz)))


def _residual_ritz(U, omega, nr, n, cols):
    """Ritz vectors of the residual flexibility of the modes beyond ``n`` at the given x DOFs.

    For a unit force at x DOF ``c`` the static response of the dropped modes is
    ``sum_{i>=n} u_i u_i[c] / omega_i^2``; it is M-orthogonal to the kept modes, so a small
    Ritz problem within these vectors gives extra columns with K still diagonal.
    """
    hi = slice(max(n, nr), None)
    A = U[cols, hi] / omega[hi] ** 2                  # (len(cols), dropped modes)
    Ures = U[:, hi] @ A.T                             # residual static shapes
    Mr = A @ A.T                                      # U is M-orthonormal, U^T K U = diag(omega^2)
    Kr = A @ (omega[hi] ** 2 * A).T
    lam, C = sla.eigh(Kr, Mr)
    return Ures @ C, np.sqrt(np.clip(lam, 0.0, None))


def modal_reduction(rotor, n_modes_per_plane: int | None = None,
                    f_cut_hz: float = DEFAULT_CUTOFF_HZ, residual_nodes=()) -> ModalBasis:
    """Reduce ``rotor`` to ``n_modes_per_plane`` planar modes in each of x and y.

    ``n_modes_per_plane=None`` applies the rule ``n_modes_for_cutoff(rotor, f_cut_hz)``.
    The modes are those of the rotor's ``M`` and ``K`` as built (bearings included, no spin).
    ``residual_nodes`` (optional, e.g. the TDB nodes) appends one Ritz vector per node and plane
    that carries the static residual flexibility of the dropped modes at that node, so that a
    static force there is represented exactly; ``K`` stays diagonal (Ritz frequencies, above
    the kept modes), ``M`` the identity.

    >>> from rotordrop.params import load_machine
    >>> from rotordrop.fe import Rotor
    >>> basis = modal_reduction(Rotor.from_machine(load_machine()), 4)
    >>> basis.n_rigid, basis.omega_rad_s[:2].tolist(), bool(np.allclose(basis.M, np.eye(8)))
    (2, [0.0, 0.0], True)
    """
    ix, iy, T, omega, U, nr = _planar_modes(rotor)
    if n_modes_per_plane is None:
        n_modes_per_plane = n_modes_for_cutoff(rotor, f_cut_hz)
    n = check_int("modal_reduction", "n_modes_per_plane", n_modes_per_plane, 1, len(omega))
    Ux, w = U[:, :n], omega[:n]
    residual_nodes = tuple(residual_nodes)
    if residual_nodes:
        for k, node in enumerate(residual_nodes):
            check_int("modal_reduction", f"residual_nodes[{k}]", node, 0, rotor.n_nodes - 1)
        if n + len(residual_nodes) > len(omega):
            raise ValueError(f"modal_reduction: n_modes_per_plane + len(residual_nodes) = "
                             f"{n + len(residual_nodes)} exceeds the {len(omega)} planar DOFs")
        R, wr = _residual_ritz(U, omega, nr, n, [2 * node for node in residual_nodes])
        Ux, w = np.column_stack([Ux, R]), np.concatenate([w, wr])
    m = Ux.shape[1]
    phi = np.zeros((rotor.n_dof, 2 * m))
    phi[ix, :m] = Ux
    phi[iy, m:] = T[:, None] * Ux
    G = phi.T @ rotor.G @ phi
    K = np.diag(np.concatenate([w, w]) ** 2)
    return ModalBasis(phi=phi, omega_rad_s=w.copy(), M=np.eye(2 * m), K=K,
                      G=0.5 * (G - G.T), n_rigid=min(nr, n), node_z_m=rotor.node_z_m.copy())


def modal_damping(basis: ModalBasis, zeta: float) -> np.ndarray:
    """Modal damping matrix ``diag(2 zeta omega)`` (2n, 2n); the rigid-body modes stay undamped.

    >>> from rotordrop.fe import textbook_rotor
    >>> basis = modal_reduction(textbook_rotor(), 2)
    >>> bool(np.allclose(np.diag(modal_damping(basis, 0.01))[:2], 0.02 * basis.omega_rad_s))
    True
    """
    z = check_real("modal_damping", "zeta", zeta, 0.0, 1.0, hi_open=True)
    c = 2.0 * z * basis.omega_rad_s
    c[: basis.n_rigid] = 0.0
    return np.diag(np.concatenate([c, c]))
