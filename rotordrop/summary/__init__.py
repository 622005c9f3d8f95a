"""The paper-versus-ours table written by ``python -m rotordrop reproduce``.

Each provider module here contributes rows ``{"id", "quantity", "unit", "paper", "ours", "note"}``
for one part of the study; ``collect`` runs them in order and ``write`` saves
``figures/reproduction_summary.json`` and its markdown twin ``reproduction_summary.md``.
"""
from __future__ import annotations

import importlib
import json
import math
from pathlib import Path

from ..book import markdown_table
from ..params import load_paper_results

# Provider modules in the order of the paper; a provider not written yet is skipped by name.
PROVIDERS = ("support", "bearing", "drop", "support_study", "thrust", "life")


def row(row_id: str, quantity: str, unit: str, ours: float, note: str = "", paper=None) -> dict:
    """One table row; the paper's value is looked up in ``data/paper_results.toml`` by id."""
    if paper is None:
        paper = load_paper_results().get(row_id, {}).get("value")
    ours = float(ours)
    if not math.isfinite(ours):
        raise ValueError(f"summary row {row_id}: our value {ours!r} is not finite")
    return {"id": row_id, "quantity": quantity, "unit": unit,
            "paper": None if paper is None else float(paper), "ours": ours, "note": note}


def available_providers() -> list:
    out = []
    for name in PROVIDERS:
        try:
            out.append(importlib.import_module(f"{__name__}.{name}"))
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
    return out


def collect(machine, progress=None) -> list:
    """Rows from every provider, in order."""
    rows = []
    for mod in available_providers():
        if progress:
            progress(mod.__name__.rsplit(".", 1)[-1])
        rows.extend(mod.rows(machine))
    return rows


def to_markdown(rows) -> str:
    """The rows as a markdown table (``book.markdown_table``: ``|`` in a cell is escaped).

    >>> print(to_markdown([row("x", "max |y|", "m", 2.0, paper=1.0)]), end="")
    | id | quantity | unit | paper | ours | ours/paper | note |
    |---|---|---|---|---|---|---|
    | x | max \\|y\\| | m | 1 | 2 | 2 |  |
    """
    def fmt(v):
        return None if v is None else f"{v:.4g}"
    return markdown_table(["id", "quantity", "unit", "paper", "ours", "ours/paper", "note"],
                          [[r["id"], r["quantity"], r["unit"], fmt(r["paper"]), fmt(r["ours"]),
                            None if not r["paper"] else f"{r['ours'] / r['paper']:.3g}", r["note"]]
                           for r in rows])


def write(rows, out_dir) -> tuple:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    jpath = out_dir / "reproduction_summary.json"
    mpath = out_dir / "reproduction_summary.md"
    jpath.write_text(json.dumps(rows, indent=2) + "\n")
    mpath.write_text(to_markdown(rows))
    return jpath, mpath


def load(path) -> list:
    return json.loads(Path(path).read_text())
