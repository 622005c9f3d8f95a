"""Finite-element rotor (paper 2.2, Eqs. 35-39): Timoshenko elements, assembly, modes, reduction.

``element`` holds the 8x8 element matrices, ``rotor`` the assembled ``Rotor`` with its
eigenproblems, ``reduction`` the planar modal basis the drop engine integrates in, ``modal`` its
convergence check. Imports run one way: element <- reduction <- rotor <- modal.
"""
from .element import section_properties, shaft_element, shear_coefficient, timoshenko_matrices
from .rotor import (DOF_NAMES, CampbellResult, Disk, LinearBearing, Modes, Rotor, amb_bearings,
                    textbook_rotor)
from .reduction import (DEFAULT_CUTOFF_HZ, ModalBasis, modal_damping, modal_reduction,
                        n_modes_for_cutoff, planar_frequencies)
from .modal import ModalConvergence, modal_convergence

__all__ = ["shaft_element", "shear_coefficient", "section_properties", "timoshenko_matrices",
           "Disk", "LinearBearing", "Rotor", "Modes", "CampbellResult", "amb_bearings",
           "textbook_rotor", "DOF_NAMES", "ModalBasis", "modal_reduction", "modal_damping",
           "planar_frequencies", "n_modes_for_cutoff", "ModalConvergence", "modal_convergence",
           "DEFAULT_CUTOFF_HZ"]
