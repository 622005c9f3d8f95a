"""The ipywidgets drop explorer (kept as the short import path): see ``rotordrop.explorer``.

>>> from rotordrop.widgets import case_from_values
>>> case_from_values({"support": "design1"}).support
'design1'
"""
from .explorer import (PRESETS, SLIDERS, SUPPORTS, TOGGLES, Explorer, case_from_values, case_toml,  # noqa: F401
                       default_values, explorer_figure, numbers, preset_values, run)

__all__ = ["SLIDERS", "TOGGLES", "SUPPORTS", "PRESETS", "default_values", "preset_values", "case_from_values",
           "case_toml", "numbers", "run", "explorer_figure", "Explorer"]
