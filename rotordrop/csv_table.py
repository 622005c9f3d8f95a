"""Small committed tables: CSV with ``#`` comment lines first (what the table is, how to regenerate it).

>>> import tempfile, os
>>> p = write(os.path.join(tempfile.mkdtemp(), "t.csv"), [{"name": "a", "x": 0.5, "n": 3, "y": None}],
...           ("name", "x", "n", "y"), ["a test table"])
>>> open(p).read().splitlines()[:2]
['# a test table', 'name,x,n,y']
>>> read(p, text={"name"})
[{'name': 'a', 'x': 0.5, 'n': 3.0, 'y': None}]
"""
from __future__ import annotations

import csv
from pathlib import Path

__all__ = ["write", "read"]


def write(path, rows, columns, comments=()) -> Path:
    """Write ``rows`` (dicts) as CSV under the ``# comment`` lines; floats to 6 significant digits,
    None as an empty cell. Returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as fh:
        for line in comments:
            fh.write(f"# {line}\n")
        w = csv.DictWriter(fh, fieldnames=list(columns))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]))
                        for k in columns})
    return path


def read(path, text=frozenset(), integers=lambda column: False) -> list:
    """The rows of a table written by :func:`write`: columns in ``text`` as strings, empty cells as
    None, the others as float (int where ``integers(column)``)."""
    with open(path, newline="") as fh:
        lines = [ln for ln in fh if not ln.startswith("#")]
    out = []
    for r in csv.DictReader(lines):
        row = {}
        for k, v in r.items():
            if k in text:
                row[k] = v
            elif v == "":
                row[k] = None
            elif integers(k):
                row[k] = int(float(v))
            else:
                row[k] = float(v)
        out.append(row)
    return out
