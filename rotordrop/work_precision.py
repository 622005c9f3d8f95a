"""Accuracy against cost of the three integrators on the reference drop (docs/speed.md, chapter 06).

The bench times each integrator at its own default tolerance (every default is a row here). This study asks the other question:
what does each one cost *at a given accuracy*? For every integrator and relative tolerance
(``atol`` = ``rtol`` x ``ATOL_PER_RTOL_M``, the ratio of all three defaults) it measures

* ``state_error_um``: the largest error of the shaft position at the two TDBs at the times
  ``ERROR_TIMES_S`` (12-20 ms: after the first impact and through two rebounds), against a Lawson
  run at rtol 1e-9; before ~30 ms the bouncing has not yet amplified the error much, so this is the
  method's own. (At a single instant the error can be small by chance: the largest of five is not.)
* ``window_peak_err``: the bench's ``peak_force_rel_err_vs_tight`` (the largest contact force of
  the first 50 ms) against that tight run, the worst of rtol and rtol x (1 -+ 1e-3): that window
  ends in rebounds that part between runs, so a single run can pass by luck;
* ``first_impact_err``: the first contact event's peak, the converged impact number;
* ``steps`` and ``wall_s`` (median of ``repeats``) of the 1 s reference drop, and ``rtf``;
  ``ended_s``: when that run ended (1 s, or earlier where a loose tolerance let the shaft reach a
  physical limit, ``DropResult.stopped``: then its steps and ``rtf`` are not those of a 1 s drop).

Errors and steps do not depend on the machine; wall times do (``rtf`` is one run's).

The tolerances reach far beyond the defaults (to rtol 1e-3), so that the table also answers "what
would a given speed-up cost?": ``fastest_within`` finds the cheapest row that keeps the impact
peaks within a bound, ``step_exponent`` how the step count scales with the tolerance (1/5 for
DOPRI5's error estimate where accuracy sets the step, 0 where stability holds it).

Regenerate the committed table ``data/tables/work_precision.csv`` (~30 s on 2 cores)::

    python -m rotordrop.work_precision --out data/tables/work_precision.csv
"""
from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from . import csv_table
from .params import DATA_DIR

__all__ = ["METHODS", "RTOLS", "ATOL_PER_RTOL_M", "ERROR_TIMES_S", "work_precision", "TABLE", "COLUMNS",
           "write_table", "read_table", "rtol_for", "atol_for", "ran_to_end", "fastest_within", "step_exponent", "main"]

METHODS = ("dopri5", "lawson", "imex")
RTOLS = (1e-3, 1e-4, 3e-5, 1e-5, 5e-6, 3e-6, 1e-6, 3e-7, 1e-7)
#: atol [m] per unit rtol: the ratio of every integrator's default (e.g. rtol 1e-5, atol 1e-10 m)
ATOL_PER_RTOL_M = 1e-5
ERROR_TIMES_S = (0.012, 0.014, 0.016, 0.018, 0.020)
#: the reference of every error: Lawson at this rtol (the modes exact, the step set by accuracy alone)
TIGHT_RTOL = 1e-9
#: relative changes of rtol for ``window_peak_err`` (and the bench's nudged error)
RTOL_NUDGES = (-1e-3, 1e-3)
TABLE = DATA_DIR / "tables" / "work_precision.csv"
COLUMNS = ("integrator", "rtol", "atol_m", "state_error_um", "window_peak_err", "first_impact_err", "steps",
           "wall_s", "rtf", "ended_s")
REGENERATE = "python -m rotordrop.work_precision --out data/tables/work_precision.csv"


def atol_for(rtol: float) -> float:
    """``rtol`` x ``ATOL_PER_RTOL_M``, rounded so that the defaults come out exactly (1e-6 x 1e-5 is
    1.0000000000000001e-11 in floating point, not the 1e-11 of ``DropCase``'s default).

    >>> atol_for(1e-6), atol_for(5e-6)
    (1e-11, 5e-11)
    """
    return float(f"{rtol * ATOL_PER_RTOL_M:.6g}")


def _position(result) -> np.ndarray:
    return np.asarray(result.displacement_m[-1], dtype=float).ravel()


def work_precision(case=None, methods=METHODS, rtols=RTOLS, timing=True, repeats=3, progress=None) -> list:
    """One row per integrator and rtol (module docstring); ``case``: the 1 s reference drop by default.

    ``timing=False`` leaves out the 1 s runs (``steps``, ``wall_s``, ``rtf``, ``ended_s`` are then None).
    """
    from .drop import DropCase, simulate
    from .drop.simulate import simulate_interleaved
    from .drop.diagnostics import first_impact_error, impact_peak_error
    from .drop.peaks import IMPACT_WINDOW_S
    case = DropCase(t_end_s=1.0) if case is None else case
    tight = case.replace(integrator="lawson", rtol=TIGHT_RTOL, atol_m=atol_for(TIGHT_RTOL))
    ref_positions = [_position(simulate(tight.replace(t_end_s=te))) for te in ERROR_TIMES_S]
    ref_window = simulate(tight.replace(t_end_s=IMPACT_WINDOW_S))
    rows = []
    for method in methods:
        for rtol in rtols:
            c = case.replace(integrator=method, rtol=rtol, atol_m=atol_for(rtol))
            err = max(float(np.max(np.abs(_position(simulate(c.replace(t_end_s=te))) - ref)))
                      for te, ref in zip(ERROR_TIMES_S, ref_positions))
            window = simulate(c.replace(t_end_s=IMPACT_WINDOW_S))
            nudged = [simulate(c.replace(t_end_s=IMPACT_WINDOW_S, rtol=rtol * (1 + e))) for e in RTOL_NUDGES]
            peak_err = [impact_peak_error(w, ref_window) for w in [window, *nudged]]
            row = {"integrator": method, "rtol": rtol, "atol_m": c.atol_m,
                   "state_error_um": err * 1e6, "window_peak_err": max(peak_err),
                   "first_impact_err": first_impact_error(window, ref_window),
                   "steps": None, "wall_s": None, "rtf": None, "ended_s": None}
            if timing:
                simulate(c.replace(t_end_s=1e-3))          # compile / load the numba cache
                walls, results = simulate_interleaved({"run": c}, repeats)
                run = results["run"]
                ended = float(run.t[-1])
                row.update(steps=int(run.stats["steps"]), wall_s=walls["run"], rtf=ended / walls["run"], ended_s=ended)
            rows.append(row)
            if progress:
                progress(row)
    return rows


def write_table(rows, path=TABLE):
    """The rows as the committed CSV, with what they are and how to regenerate them."""
    comments = ["Work-precision of the integrators on the reference drop (rotordrop.work_precision, docs/speed.md):",
                "state_error_um: largest error of the TDB shaft positions at "
                + ", ".join(f"{te * 1e3:.0f}" for te in ERROR_TIMES_S) + f" ms vs Lawson at rtol {TIGHT_RTOL:g};"
                " window_peak_err: 50 ms peak force, worst of rtol and rtol x (1 -+ 1e-3); steps, wall_s, rtf: 1 s drop,"
                " ended_s: when it ended (earlier than 1 s: it reached a physical limit).",
                "Errors and steps do not depend on the machine; wall_s and rtf are one run's (median of 3).",
                "Regenerate (from the repository root, ~30 s on 2 cores):", REGENERATE]
    return csv_table.write(path, rows, COLUMNS, comments)


def read_table(path=TABLE) -> list:
    """The committed table (``write_table``) as a list of dicts."""
    return csv_table.read(path, text={"integrator"}, integers=lambda k: k == "steps")


def rtol_for(rows, integrator: str, max_state_error_um: float):
    """The loosest rtol of ``integrator`` in ``rows`` whose state error is within ``max_state_error_um``
    (None if none is).

    >>> rows = [{"integrator": "a", "rtol": 1e-5, "state_error_um": 0.3},
    ...         {"integrator": "a", "rtol": 1e-6, "state_error_um": 0.02}]
    >>> rtol_for(rows, "a", 0.05), rtol_for(rows, "a", 0.01)
    (1e-06, None)
    """
    ok = [r["rtol"] for r in rows if r["integrator"] == integrator and r["state_error_um"] <= max_state_error_um]
    return max(ok) if ok else None


def ran_to_end(row, t_end_s: float = 1.0) -> bool:
    """Whether the timed drop of ``row`` lasted its whole ``t_end_s`` (the table's: 1 s); False if it
    ended early at a physical limit, or was not timed (``ended_s`` None).

    >>> ran_to_end({"ended_s": 1.0}), ran_to_end({"ended_s": 0.0931}), ran_to_end({"ended_s": None})
    (True, False, False)
    """
    return row.get("ended_s") is not None and row["ended_s"] >= t_end_s * (1 - 1e-9)


def fastest_within(rows, max_window_peak_err: float, max_first_impact_err: float, t_end_s: float = 1.0):
    """The row of ``rows`` with the fewest steps whose drop ran to its end ``t_end_s`` (the table's:
    1 s) and whose 50 ms window peak (nudged) and first impact are within the given relative errors;
    None if no row is.

    Steps, not wall time: they do not depend on the machine (a Lawson or IMEX step costs 20-40 %
    more than a DOPRI5 one, docs/speed.md, so a ratio of steps overstates the ratio of wall times).

    >>> rows = [{"integrator": "a", "rtol": 1e-4, "window_peak_err": 0.08, "first_impact_err": 0.006, "steps": 5500, "ended_s": 1.0},
    ...         {"integrator": "a", "rtol": 1e-6, "window_peak_err": 0.001, "first_impact_err": 0.001, "steps": 12800, "ended_s": 1.0},
    ...         {"integrator": "b", "rtol": 1e-3, "window_peak_err": 0.001, "first_impact_err": 0.001, "steps": 480, "ended_s": 0.09}]
    >>> fastest_within(rows, 0.01, 0.01)["rtol"], fastest_within(rows, 0.1, 0.01)["rtol"], fastest_within(rows, 1e-4, 1e-4)
    (1e-06, 0.0001, None)
    """
    ok = [r for r in rows if ran_to_end(r, t_end_s)
          and r["window_peak_err"] <= max_window_peak_err and r["first_impact_err"] <= max_first_impact_err]
    return min(ok, key=lambda r: r["steps"]) if ok else None


def step_exponent(rows, integrator: str, rtols) -> float:
    """The exponent ``x`` of ``steps ~ rtol^-x`` for ``integrator`` over ``rtols`` (least squares in
    log-log): ``1/(q + 1)`` if the step is set by an error estimate of order ``q`` (1/5 for DOPRI5's
    4th-order estimate, 1/4 for the IMEX pair's 3rd-order one), ~0 where the step sits at a
    stability limit that the tolerance cannot move.

    >>> rows = [{"integrator": "a", "rtol": r, "steps": round(1000 * r ** -0.2)} for r in (1e-7, 1e-6, 1e-5)]
    >>> round(step_exponent(rows, "a", (1e-7, 1e-6, 1e-5)), 3)
    0.2
    """
    pts = [(math.log(r["rtol"]), math.log(r["steps"])) for r in rows
           if r["integrator"] == integrator and r["rtol"] in rtols]
    if len(pts) < 2:
        raise ValueError(f"step_exponent: rtols = {rtols} give {len(pts)} rows of {integrator!r}; need at least 2")
    x, y = np.array(pts).T
    return float(-np.polyfit(x, y, 1)[0])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m rotordrop.work_precision", description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=None, help="write the table here (CSV)")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    from .validation import check_int
    check_int("work_precision", "repeats", args.repeats, 1, 20)
    rows = work_precision(repeats=args.repeats, progress=lambda r: print({k: r[k] for k in COLUMNS}, flush=True))
    if args.out:
        print(f"wrote {write_table(rows, args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
