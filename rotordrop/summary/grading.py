"""Grading the paper-versus-ours table (notebook 09): one verdict per row, rows grouped by paper part.

* **within 5 %**: ``|ours/paper - 1| <= 0.05``; **same order**: within a factor of 3 either way;
  **differs**: further apart; **no paper value** where the paper gives none.

>>> grade({"paper": 2.0, "ours": 2.05}), grade({"paper": 2.0, "ours": 5.0})[1], grade({"paper": None, "ours": 1.0})
((1.025, 'within 5 %'), 'same order', (None, 'no paper value'))
>>> section({"id": "peak_Fc_TDB1_Cs2"}), section({"id": "peak_Fc_TDB1"}), section({"id": "zzz"})
('Damping supports (Fig. 12)', 'Reference drop without support (Figs. 9–10)', 'Other')
>>> value_text({"Kb": {"ours": 1.351e8}}, "Kb", 1e-8, " x1e8 N/m"), value_text({}, "Kb")
('1.35 x1e8 N/m', '—')
"""
from __future__ import annotations

__all__ = ["VERDICTS", "SECTIONS", "grade", "section", "value_text"]

VERDICTS = ("within 5 %", "same order", "differs", "no paper value")
#: (title, id prefixes): a row goes to the section of its longest matching prefix
SECTIONS = [("Support stiffness and damping (Eqs. 21–22, Tables 3, 5, 6)", ("Ks_", "Cs1", "Cs2")),
            ("Touchdown bearing (Eqs. 14–20, Table 3)", ("Kb",)),
            ("Reference drop without support (Figs. 9–10)", ("max_y_", "peak_Fc_TDB1", "peak_Fc_TDB2")),
            ("Damping supports (Fig. 12)", ("peak_Fc_TDB1_Cs", "peak_Fc_TDB2_Cs")),
            ("Tolerance-ring designs, max displacement (Table 6)", ("table6_",)),
            ("Axial contact (Figs. 13–14)", ("axial",)),
            ("Bearing life (Eqs. 40–41)", ("L10", "life"))]


def grade(row) -> tuple:
    """``(ours/paper, verdict)`` of one summary row."""
    if not row["paper"]:
        return None, "no paper value"
    q = row["ours"] / row["paper"]
    if abs(q - 1) <= 0.05:
        return q, "within 5 %"
    if 1 / 3 <= q <= 3:
        return q, "same order"
    return q, "differs"


def section(row) -> str:
    """Title of the paper part a row belongs to (the longest matching id prefix), else "Other"."""
    best = None
    for k, (_title, prefixes) in enumerate(SECTIONS):
        for p in prefixes:
            if (row["id"] == p or row["id"].startswith(p)) and (best is None or len(p) > best[1]):
                best = (k, len(p))
    return SECTIONS[best[0]][0] if best else "Other"


def value_text(rows_by_id, row_id, scale=1.0, unit="") -> str:
    """Our value of ``row_id``, scaled, to 3 digits with ``unit``; "—" if the table has no such row."""
    r = rows_by_id.get(row_id)
    return "—" if r is None else f"{r['ours'] * scale:.3g}{unit}"
