"""Issue 13: every bad input a clear one-line error, no corrupt result served, no orphan workers,
one pinning path for ``drop`` and ``sweep``."""
import copy
import dataclasses
import json
import math
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
import tomllib
import warnings

import numpy as np
import pytest

from rotordrop import __main__ as cli_main
from rotordrop.cache import cached_simulate, case_key, file_digest, result_path, row_path
from rotordrop.drop import DropCase, DropResult, SimulationError, load_case
from rotordrop.params import (DATA_DIR, load_machine, load_supports, load_tolerance_rings, machine_from_dict,
                              rigid_body_properties)
from rotordrop.sweep import load_grid, run_sweep

RAW = tomllib.loads((DATA_DIR / "machine.toml").read_text())
MACHINE = load_machine()
SUPPORTS, RINGS = load_supports(), load_tolerance_rings()
T = 0.006                                      # past the first impact (~4.5 ms), a fraction of a second


def _machine(mutate):
    raw = copy.deepcopy(RAW)
    mutate(raw)
    return machine_from_dict(raw, "machine.toml", supports=SUPPORTS, rings=RINGS)


def _cli(argv, capsys):
    rc = cli_main.main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    return rc, [ln for ln in err if ln.startswith("error:")], err


# ---------------------------------------------------------------- one sentence on every path

def test_same_sentence_through_api_case_file_grid_and_cli(tmp_path, capsys):
    sentence = "DropCase.mu_kinetic = '0.1' must be a real number"
    with pytest.raises(ValueError) as api:
        DropCase(mu_kinetic="0.1")
    assert str(api.value) == sentence
    case = tmp_path / "case.toml"
    case.write_text('[case]\nmu_kinetic = "0.1"\n')
    with pytest.raises(ValueError, match=f"^{case}: \\[case\\]: {sentence}$"):
        load_case(case)
    grid = tmp_path / "grid.toml"
    grid.write_text('[base]\nt_end_s = 0.01\n[grid]\nmu_kinetic = ["0.1"]\n')
    with pytest.raises(ValueError, match=f"^{grid}: {sentence}$"):
        load_grid(grid)
    for argv in (["drop", "--case", str(case), "--out", str(tmp_path / "o")], ["sweep", str(grid)]):
        rc, errors, err = _cli(argv, capsys)
        assert rc == 2 and len(err) == 1 and errors[0].endswith(sentence)


def test_simulation_error_exits_2_with_reason_and_time(tmp_path, capsys, monkeypatch):
    import rotordrop.drop

    def fail(case, **_):
        raise SimulationError(0.0123, "inner-race equilibrium did not converge (step 1e-12 s)")
    monkeypatch.setattr(rotordrop.drop, "simulate", fail)
    rc, errors, err = _cli(["drop", "--t-end", "0.02", "--out", str(tmp_path)], capsys)
    assert rc == 2 and len(err) == 1
    assert "failed at t = 0.0123 s: inner-race equilibrium did not converge" in errors[0]


def test_bench_before_first_impact_is_a_clear_error(capsys):
    rc, errors, err = _cli(["bench", "--t-end", "0.002", "--repeats", "1"], capsys)
    assert rc == 2 and len(err) == 1 and "bench.t_end = 0.002" in errors[0] and "accepted" in errors[0]


@pytest.mark.parametrize("mutate, expected", [
    (lambda r: r["bearing"].update(colour=1), r"\[bearing\]: unknown key\(s\) \['colour'\]"),
    (lambda r: r["bearing"].update(n_ball=r["bearing"].pop("n_balls")), r"\[bearing\]: unknown key\(s\) \['n_ball'\]"),
    (lambda r: r["rotor"].update(tdb_nodes=12), r"\[rotor\]: RotorParams.tdb_nodes = 12 must be a list"),
    (lambda r: r.update(material=5), r"\[material\]: material = 5 must be a table"),
    (lambda r: r["rotor"].update(disks={"a": 1, "e": 2, "m": 3, "n": 4}), r"\[\[rotor.disks\]\] \(double brackets\)"),
    (lambda r: r["material"].update(rho_kg_m3=-1.0), r"\[material\]: Material.rho \(rho_kg_m3\) = -1.0"),
    (lambda r: r["contact"]["source"].update(mu_kinetic=3), r"\[contact.source\]: mu_kinetic = 3 must be a string"),
])
def test_unclear_errors_now_name_the_table_and_key(mutate, expected):
    with pytest.raises(ValueError, match=f"^machine.toml: .*{expected}"):
        _machine(mutate)


def test_support_file_errors_name_the_support_file(tmp_path):
    base = (DATA_DIR / "supports.toml").read_text()
    for text, expected in (("foo = 1\n" + base, r"\[foo\]: foo = 1 must be a table"),
                           ('Cs9 = "x"\n' + base, r"\[Cs9\]: Cs9 = 'x' must be a table"),
                           (base.replace('kind = "rigid"', 'kind = "rigid"\nstiffness_N_m = -5'),
                            r"\[rigid\]: SupportConfig\[rigid\]: kind = 'rigid' takes no stiffness_N_m"),
                           (base.replace('kind = "rigid"', 'kind = "rigid"\ndamping_ratio = nan'),
                            r"\[rigid\]: .*kind = 'rigid' takes no damping_ratio")):
        p = tmp_path / "supports.toml"
        p.write_text(text)
        with pytest.raises(ValueError, match=f"^{p}: {expected}"):
            load_supports(p)


def test_non_utf8_file_is_named(tmp_path):
    p = tmp_path / "machine.toml"
    p.write_bytes((DATA_DIR / "machine.toml").read_bytes().replace(b"shaft steel", b"shaft st\xe9el"))
    with pytest.raises(ValueError, match=f"^{p}: not UTF-8 text"):
        load_machine(p)


# ---------------------------------------------------------------- declared versus derived

def test_rigid_body_properties_match_the_fe_rotor_and_hollow_cylinder_formulas():
    from rotordrop.fe import Rotor
    rotor = Rotor.from_machine(MACHINE)
    m, i = rigid_body_properties(MACHINE.rotor, MACHINE.material.rho)
    assert m == pytest.approx(rotor.mass_kg, rel=1e-12)
    assert i == pytest.approx(rotor.transverse_inertia_kg_m2, rel=1e-12)
    # a single uniform tube without disks: m = rho pi (D^2 - d^2) L / 4, I = m (3 (R^2 + r^2) + L^2) / 12
    tube = dataclasses.replace(MACHINE.rotor, n_elements=10, sections_m=((10, 0.06, 0.03),), disks=(),
                               tdb_nodes=(2, 8), amb_nodes=(3, 7), shaft_radius_at_tdb_m=0.03)
    m, i = rigid_body_properties(tube, 7850.0)
    L, R, r = tube.length_m, 0.03, 0.015
    m_exact = 7850.0 * math.pi * (R**2 - r**2) * L
    assert m == pytest.approx(m_exact, rel=1e-12)
    assert i == pytest.approx(m_exact * (3 * (R**2 + r**2) + L**2) / 12, rel=1e-12)


@pytest.mark.parametrize("key, value, expected", [
    ("mass_kg", 16.0, r"mass_kg = 16 disagrees with 31.98 kg .*within 0.5%"),
    ("mass_kg", 32000.0, r"\(grams typed as kg\?\)"),
    ("transverse_inertia_kg_m2", 79.5, r"transverse_inertia_kg_m2 = 79.5 disagrees with 0.797.*within 1.0%"),
    ("tdb_nodes", [12, 12], r"tdb_nodes = \[12, 12\] must be distinct nodes in increasing order"),
    ("tdb_nodes", [69, 12], r"must be distinct nodes in increasing order"),
])
def test_declared_rotor_data_must_match_the_geometry(key, value, expected):
    with pytest.raises(ValueError, match=r"^machine.toml: \[rotor\]: .*" + expected):
        _machine(lambda r: r["rotor"].update({key: value}))


@pytest.mark.parametrize("change, hint", [({"moving_mass_kg": 870.0}, "moving mass 870 kg"),
                                          ({"stiffness_N_m": 5e4}, "Ks = 5e+04 N/m")])
def test_support_whose_static_sag_fills_the_gap_is_refused(change, hint):
    cfg = dataclasses.replace(MACHINE.supports["Cs1"], **change)
    machine = dataclasses.replace(MACHINE, supports={**MACHINE.supports, "Cs1": cfg})
    with pytest.raises(ValueError, match=rf"DropCase.support = 'Cs1': the resting rotor would sag .*{re.escape(hint)}"
                                         r".*moving_mass_kg in grams"):
        DropCase(machine=machine, support="Cs1")
    # the same ring with the paper's values sags by lever-rule share of the weight over Ks
    from rotordrop.support import static_sag_m
    sag = static_sag_m(MACHINE, "Cs1")
    assert sum(sag) * 2.52e7 / 9.80665 == pytest.approx(MACHINE.rotor.mass_kg * 0.9993 + 2 * 0.87, rel=2e-3)


# ---------------------------------------------------------------- a store that verifies what it serves

@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    out = tmp_path_factory.mktemp("store")
    cases = [DropCase(t_end_s=T, drop_phase_rad=p) for p in (0.0, 1.0)]
    rep = run_sweep(cases, out, workers=1, progress=False)
    assert rep.computed == 2
    pristine = {k: (result_path(out, k).read_bytes(), row_path(out, k).read_bytes()) for k in rep.keys}
    return out, cases, rep, pristine


def _restore(out, pristine):
    for k, (npz, row) in pristine.items():
        result_path(out, k).write_bytes(npz)
        row_path(out, k).write_bytes(row)


def _corruptions(npz, other):
    flipped = bytearray(npz)
    flipped[len(npz) // 2] ^= 0x01
    return {"truncated": npz[: len(npz) // 2], "emptied": b"", "flipped byte": bytes(flipped),
            "overwritten by another case": other}


@pytest.mark.parametrize("what", ["truncated", "emptied", "flipped byte", "overwritten by another case"])
def test_corrupt_result_is_recomputed_and_said_so(finished, what):
    out, cases, rep, pristine = finished
    _restore(out, pristine)
    k0, k1 = rep.keys
    result_path(out, k0).write_bytes(_corruptions(pristine[k0][0], pristine[k1][0])[what])
    with pytest.warns(UserWarning, match="failed verification"):
        again = run_sweep(cases, out, workers=1, progress=False)
    assert (again.computed, again.reused) == (1, 1)
    assert len(again.discarded) == 1 and k0 in again.discarded[0]
    np.testing.assert_array_equal(again.result(0).contact_force_N, rep.result(0).contact_force_N)
    # the same damage after the sweep: result(i) recomputes instead of serving it
    result_path(out, k0).write_bytes(_corruptions(pristine[k0][0], pristine[k1][0])[what])
    with pytest.warns(UserWarning, match="recomputing"):
        res = again.result(0)
    assert np.all(np.isfinite(res.contact_force_N)) and res.t[-1] == pytest.approx(T)
    np.testing.assert_array_equal(res.displacement_m, rep.result(0).displacement_m)


@pytest.mark.parametrize("row", [[1, 2], {}, {"key": "../outside/planted", "status": "ok"}, "not json"])
def test_row_that_is_not_a_row_of_its_key_is_recomputed(finished, row):
    out, cases, rep, pristine = finished
    _restore(out, pristine)
    k0 = rep.keys[0]
    row_path(out, k0).write_text(row if isinstance(row, str) else json.dumps(row))
    with pytest.warns(UserWarning, match="failed verification"):
        again = run_sweep(cases, out, workers=1, progress=False)
    assert (again.computed, again.reused) == (1, 1)
    assert again.rows[0]["key"] == k0 and json.loads(row_path(out, k0).read_text())["key"] == k0


def test_result_uses_the_computed_key_not_the_rows(finished, tmp_path):
    out, cases, rep, pristine = finished
    _restore(out, pristine)
    again = run_sweep(cases, out, workers=1, progress=False)
    again.rows[0] = {**again.rows[0], "key": "../outside/planted"}
    np.testing.assert_array_equal(again.result(0).t, rep.result(0).t)


def test_cached_simulate_never_serves_a_planted_nan_result(tmp_path):
    case = DropCase(t_end_s=T)
    good = cached_simulate(case, tmp_path)
    key = case_key(case)
    nan = dataclasses.replace(good, contact_force_N=np.full_like(good.contact_force_N, np.nan))
    nan.save(result_path(tmp_path, key))
    row = json.loads(row_path(tmp_path, key).read_text())
    row.update(file_digest(result_path(tmp_path, key).read_bytes()))  # a row that vouches for it
    row_path(tmp_path, key).write_text(json.dumps(row))
    with pytest.warns(UserWarning, match=r"non-finite values in \['contact_force_N'\]"):
        again = cached_simulate(case, tmp_path)
    np.testing.assert_array_equal(again.contact_force_N, good.contact_force_N)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                   # the recomputed entry is served silently
        np.testing.assert_array_equal(cached_simulate(case, tmp_path).t, good.t)


# ---------------------------------------------------------------- one pinning path

def test_drop_command_and_sweep_give_the_same_bits(tmp_path, capsys):
    assert cli_main.main(["drop", "--t-end", str(T), "--out", str(tmp_path / "drop")]) == 0
    capsys.readouterr()
    rep = run_sweep([DropCase(t_end_s=T)], tmp_path / "sweep", workers=1, progress=False)
    a, b = DropResult.load(tmp_path / "drop" / "drop.npz"), rep.result(0)
    for name in DropResult._ARRAYS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


# ---------------------------------------------------------------- no orphan workers

def _children(pid):
    import psutil
    try:
        return psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []


def test_killed_sweep_leaves_no_process_behind(tmp_path):
    import psutil
    script = tmp_path / "run.py"
    script.write_text(textwrap.dedent(f"""
        from rotordrop.drop import DropCase
        from rotordrop.sweep import run_sweep
        if __name__ == "__main__":
            cases = [DropCase(t_end_s=0.3, drop_phase_rad=0.1 * i) for i in range(8)]
            run_sweep(cases, {str(tmp_path / "out")!r}, workers=2, progress=False)
    """))
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kids = []
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and len(kids) < 2:
            time.sleep(0.2)
            kids = _children(proc.pid)
        assert len(kids) >= 2, "the sweep never started its workers"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        gone, alive = psutil.wait_procs(kids, timeout=10)
        assert not alive, f"workers still running after the sweep was killed: {[p.pid for p in alive]}"
    finally:
        for p in kids:                 # by pid: after the kill they are no longer proc's children
            try:
                p.kill()
            except psutil.NoSuchProcess:
                pass
        if proc.poll() is None:
            proc.kill()
