"""The committed work-precision table (``data/tables/work_precision.csv``) against a rerun of two of
its rows, and the convergence of the reference its errors are measured against."""
import numpy as np
import pytest

from rotordrop import work_precision as wp
from rotordrop.drop import DropCase, simulate


@pytest.fixture(scope="module")
def table():
    return {(r["integrator"], r["rtol"]): r for r in wp.read_table()}


def test_table_covers_every_integrator_and_tolerance(table):
    assert set(table) == {(m, r) for m in wp.METHODS for r in wp.RTOLS}
    for r in table.values():
        assert r["atol_m"] == wp.atol_for(r["rtol"]) == pytest.approx(r["rtol"] * wp.ATOL_PER_RTOL_M)
        assert r["state_error_um"] > 0 and r["steps"] > 0 and r["rtf"] > 0 and 0 < r["ended_s"] <= 1.0


@pytest.mark.parametrize("integrator, rtol", [("dopri5", 1e-5), ("lawson", 3e-7)])
def test_a_rerun_reproduces_the_committed_errors(table, integrator, rtol):
    """Errors are the method's, not the machine's: a rerun agrees with the table (its wall times are
    not compared)."""
    row = wp.work_precision(methods=(integrator,), rtols=(rtol,), timing=False)[0]
    ref = table[(integrator, rtol)]
    # a nudge of rtol by 1e-3 moves the 20 ms error by up to ~20 %: a changed engine or another
    # machine's last bits may too, while the error of another method would not land inside 30 %
    assert row["state_error_um"] == pytest.approx(ref["state_error_um"], rel=0.3)
    assert row["first_impact_err"] == pytest.approx(ref["first_impact_err"], rel=0.3, abs=5e-5)
    assert row["window_peak_err"] < 0.01 and ref["window_peak_err"] < 0.01


def test_four_times_fewer_steps_misses_the_impact_peaks(table):
    """The loose end of the table, rerun: Lawson at rtol 1e-4 takes over 4x fewer steps than DOPRI5's
    default, with its 50 ms window peak off by more than 1 % (the step count of a 1 s run does not
    depend on the machine; the chaos of the later bouncing moves it by a few per cent)."""
    row = wp.work_precision(methods=("lawson",), rtols=(1e-4,), timing=False)[0]
    ref = table[("lawson", 1e-4)]
    assert row["state_error_um"] == pytest.approx(ref["state_error_um"], rel=0.3)
    assert row["window_peak_err"] > 0.01 and ref["window_peak_err"] > 0.01
    steps = simulate(DropCase(integrator="lawson", rtol=1e-4, atol_m=wp.atol_for(1e-4))).stats["steps"]
    assert steps == pytest.approx(ref["steps"], rel=0.05)
    assert 4 * steps < table[("dopri5", 1e-5)]["steps"]
    best = wp.fastest_within(list(table.values()), 0.01, 0.01)
    assert 2 * best["steps"] < table[("dopri5", 1e-5)]["steps"] < 4 * best["steps"]   # 2.9x


def test_the_reference_is_converged():
    """An independent integrator at the same tight tolerance lands on the same 20 ms state, far inside
    the smallest error the table reports: the errors are the integrators', not the reference's."""
    case = DropCase(t_end_s=wp.ERROR_TIMES_S[-1])
    tight = dict(rtol=wp.TIGHT_RTOL, atol_m=wp.atol_for(wp.TIGHT_RTOL))
    a, b = (simulate(case.replace(integrator=m, **tight)).displacement_m[-1] for m in ("lawson", "dopri5"))
    smallest = min(r["state_error_um"] for r in wp.read_table())
    assert 1e6 * np.abs(a - b).max() < 0.05 * smallest


def test_rtol_for_an_integrator_not_in_the_table_is_none(table):
    assert wp.rtol_for(list(table.values()), "dopri5", 1e3) == max(wp.RTOLS)
    assert wp.rtol_for(list(table.values()), "nonexistent", 1e3) is None
