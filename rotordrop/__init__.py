"""rotordrop: an AMB rotor dropping onto its touchdown ball bearings, after the paper
"Modeling, Analysis, and Simulation of Auxiliary Bearing for High-speed Rotating Machinery".

The public API is small and re-exported here. The drop engine (numba kernel) loads lazily on
first use of ``DropCase``/``simulate`` so that ``import rotordrop`` stays fast.

>>> import rotordrop
>>> rotordrop.load_machine().rotor.n_nodes
73
"""
from ._version import __version__
from .params import Material, load_machine, load_paper_results

__all__ = ["Material", "load_machine", "load_paper_results", "DropCase", "DropResult",
           "SimulationError", "simulate", "load_case", "__version__"]

_LAZY = {"DropCase", "DropResult", "SimulationError", "simulate", "load_case"}


def __getattr__(name):
    if name in _LAZY:
        from . import drop
        return getattr(drop, name)
    raise AttributeError(f"module 'rotordrop' has no attribute {name!r}")
