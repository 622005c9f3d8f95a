"""Reporting on a parameter sweep's store: its rows (``load_summary``), as CSV (``write_csv``)
and as a plain-text table (``format_table``). All importable from ``rotordrop.sweep``.
"""
from __future__ import annotations

import csv
import json
import os
from pathlib import Path

from .cache import case_key, read_row
from .sweep_grid import CASE_FIELDS

__all__ = ["load_summary", "write_csv", "varied_fields", "format_table"]


def load_summary(out_dir, cases=None) -> list:
    """Rows stored in ``out_dir``: for ``cases`` (in their order, missing ones left out), else all.

    All rows come in the order they were finished.
    """
    store = Path(out_dir)
    if cases is not None:
        rows = (read_row(store, case_key(c)) for c in cases)
        return [r for r in rows if r is not None]
    paths = sorted(store.glob("*.json"), key=lambda p: p.stat().st_mtime)
    rows = []
    for p in paths:
        try:
            row = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError):
            continue
        if isinstance(row, dict) and row.get("key") == p.stem and row.get("status") is not None:
            rows.append(row)
    return rows


def write_csv(rows, path) -> Path:
    """Write rows (dicts) as CSV: columns are every key, in first-seen order; None -> empty."""
    cols = list(dict.fromkeys(k for r in rows for k in r))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, restval="")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    os.replace(tmp, path)
    return path


def varied_fields(rows) -> list:
    """Case fields whose value differs between rows (the sweep's axes)."""
    return [f for f in CASE_FIELDS if len({json.dumps(r.get(f)) for r in rows}) > 1]


_TABLE_PEAKS = ("peak_Fc_TDB1_N", "peak_Fc_TDB2_N", "max_y_TDB1_m", "max_y_TDB2_m", "wall_s")


def format_table(rows) -> str:
    """A plain-text table of the rows: the varied fields, status and the main peaks."""
    cols = varied_fields(rows) + ["status"] + list(_TABLE_PEAKS)

    def cell(r, c):
        v = r.get(c)
        if v is None:
            return "-"
        return f"{v:.4g}" if isinstance(v, float) else str(v)
    body = [[cell(r, c) for c in cols] for r in rows]
    width = [max(len(c), *(len(row[i]) for row in body)) if body else len(c) for i, c in enumerate(cols)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(cols, width))]
    lines += ["  ".join(x.ljust(w) for x, w in zip(row, width)) for row in body]
    lines += [f"  {r['key']}: {r['error']}" for r in rows if r.get("error")]
    return "\n".join(lines)
