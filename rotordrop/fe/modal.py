"""Convergence of the planar modal basis (``fe.reduction``) against the full FE model.

``modal_convergence`` is the check behind the 5 kHz rule (notebook 01,
``fig01_modal_convergence.png``). The reduction itself lives in ``rotordrop.fe.reduction`` and
is re-exported here for scripts that import it from ``rotordrop.fe.modal``.

>>> from rotordrop.fe import textbook_rotor
>>> basis = modal_reduction(textbook_rotor(), 3)
>>> basis.phi.shape
(28, 6)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..validation import check_real
from .reduction import (DEFAULT_CUTOFF_HZ, ModalBasis, modal_damping, modal_reduction,
                        n_modes_for_cutoff, planar_frequencies)
from .rotor import LinearBearing, Rotor

__all__ = ["ModalBasis", "modal_reduction", "modal_damping", "planar_frequencies",
           "n_modes_for_cutoff", "ModalConvergence", "modal_convergence", "DEFAULT_CUTOFF_HZ"]


@dataclass(frozen=True)
class ModalConvergence:
    """Reduced versus full model on linear supports, for each ``n`` in ``n_values``.

    ``frequencies_hz[i]``: lowest planar frequencies of the supported rotor built from the first
    ``n_values[i]`` free modes plus the support springs; ``receptance_m_N[i]``: harmonic
    deflection at ``nodes`` of the rotor without the springs, under a unit force at ``probe_hz``
    at each of ``nodes`` in turn (what the drop's contact forces see); ``reference_*``: the
    full finite-element model.
    """
    n_values: np.ndarray
    nodes: tuple
    frequencies_hz: np.ndarray
    reference_frequencies_hz: np.ndarray
    probe_hz: float
    receptance_m_N: np.ndarray
    reference_receptance_m_N: np.ndarray

    @property
    def frequency_error(self) -> np.ndarray:
        """Relative error of each frequency, (len(n_values), n_frequencies)."""
        return np.abs(self.frequencies_hz / self.reference_frequencies_hz - 1.0)

    @property
    def receptance_error(self) -> np.ndarray:
        """Largest error of the node receptances relative to the largest one, (len(n_values),)."""
        ref = self.reference_receptance_m_N
        return np.abs(self.receptance_m_N - ref).max(axis=(1, 2)) / np.abs(ref).max()


def modal_convergence(rotor: Rotor, n_values, nodes, support_stiffness_N_m: float,
                      n_frequencies: int = 4, probe_hz: float = 1000.0,
                      residual_nodes=()) -> ModalConvergence:
    """How well ``n`` free planar modes represent ``rotor`` held by springs at ``nodes``.

    This is the drop engine's situation: a modal basis of the unsupported rotor with the
    support (contact, ball set) forces applied at the touchdown-bearing nodes.
    ``residual_nodes`` is passed to ``modal_reduction``.

    >>> from rotordrop.fe import textbook_rotor
    >>> c = modal_convergence(textbook_rotor(), [2, 6], nodes=(1, 5), support_stiffness_N_m=1e7)
    >>> bool(c.receptance_error[-1] < c.receptance_error[0])
    True
    """
    k = check_real("modal_convergence", "support_stiffness_N_m", support_stiffness_N_m, 0.0, 1e13,
                   lo_open=True)
    w2 = (2 * np.pi * check_real("modal_convergence", "probe_hz", probe_hz, 0.0, 1e6, lo_open=True)) ** 2
    nodes = tuple(nodes)
    supported = rotor.with_bearings(list(rotor.bearings) + [LinearBearing(n, k, k) for n in nodes])
    rows = [supported.dof(n, "y") for n in nodes]
    F = np.zeros((rotor.n_dof, len(nodes)))
    F[rows, np.arange(len(nodes))] = 1.0
    ref_c = np.linalg.solve(rotor.K - w2 * rotor.M, F)[rows]
    ref_f = planar_frequencies(supported)[:n_frequencies] / (2 * np.pi)
    freqs, comps = [], []
    for n in n_values:
        basis = modal_reduction(rotor, int(n), residual_nodes=residual_nodes)
        comps.append((basis.phi @ np.linalg.solve(basis.K - w2 * basis.M, basis.phi.T @ F))[rows])
        Kr = basis.K.copy()
        for node in nodes:
            rx, ry = basis.translation_rows(node)
            Kr += k * (np.outer(rx, rx) + np.outer(ry, ry))
        m = basis.n_modes_per_plane                        # y-plane block holds one plane's modes
        w = np.sqrt(np.clip(sla.eigh(Kr[m:, m:], eigvals_only=True), 0.0, None)) / (2 * np.pi)
        freqs.append(np.pad(w[:n_frequencies], (0, max(0, n_frequencies - len(w))),
                            constant_values=np.nan))
    return ModalConvergence(np.asarray(n_values), nodes, np.array(freqs), ref_f, float(probe_hz),
                            np.array(comps), ref_c)
