"""The explorer, driven from code as a user would: values -> DropCase (Eqs. 21-22 for a custom ring),
presets, honest numbers, failures, AMB limit, pin/compare, phase band, time cursor, export."""
import math
import subprocess
import sys

import numpy as np
import pytest

from rotordrop.drop import SimulationError, load_case
from rotordrop.explorer import PRESETS, SLIDERS, case_from_values, case_toml, preset_values
from rotordrop.params import load_machine
from rotordrop.support import resolve_support

SHORT = 0.01          # s: a drop long enough for the first contact (4.8 ms) and cheap


@pytest.fixture(autouse=True)
def _private_store(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORDROP_CACHE_DIR", str(tmp_path / "cache"))   # keep test drops out of the repo's cache


@pytest.fixture
def ex(tmp_path):
    pytest.importorskip("ipywidgets")
    from rotordrop.explorer import Explorer
    e = Explorer(values={"t_end_s": SHORT}, workers=1, band_size=4, out_dir=tmp_path / "export")
    yield e
    e.close()


def test_default_values_are_the_paper_drop():
    m = load_machine()
    c = case_from_values({}, m)
    assert c.support == "rigid" and c.speed_rpm == m.operation.speed_rpm
    assert c.air_gap_m == m.operation.air_gap_m and c.eccentricity_m == m.operation.eccentricity_m   # exact
    assert c.gyroscopic and c.n_modes is None and c.modal_damping_ratio == m.rotor.modal_damping_ratio
    assert 0.05 <= c.t_end_s <= 0.3


def test_custom_ring_follows_eq21_and_eq22():
    m = load_machine()
    ring = m.rings["Design_1"]
    c = case_from_values({"support": "custom", "ring_thickness_mm": 0.42, "damping_ratio": 0.05}, m)
    s = resolve_support(c.machine, c.support)
    ks = 4.8 * ring.E_spring_Pa * ring.width_m * (0.42e-3 / ring.pitch_m) ** 3
    assert s.stiffness_N_m == pytest.approx(ks, rel=1e-12)
    assert s.damping_N_s_m == pytest.approx(2 * 0.05 * math.sqrt(ks * ring.mass_kg), rel=1e-12)
    assert "explorer" not in m.supports


def test_air_gap_slider_stays_below_the_amb_gap():
    m = load_machine()
    assert SLIDERS["air_gap_um"][2] * 1e-6 < m.operation.amb_air_gap_m


def test_presets_set_the_paper_and_whirl_cases():
    m = load_machine()
    for name, support in (("paper: no support", "rigid"), ("paper: Design_3", "design3"), ("paper: Cs2", "Cs2")):
        assert case_from_values(preset_values(name, m), m).support == support
    seized = case_from_values(preset_values("whirl: seized race, μ_k 0.3", m), m)
    assert seized.machine.bearing.inner_race_inertia_kg_m2 == 1.0 and seized.mu_kinetic == 0.3
    free = case_from_values(preset_values("whirl: free race, μ_k 0.3", m), m)
    assert free.machine.bearing.inner_race_inertia_kg_m2 == m.bearing.inner_race_inertia_kg_m2
    # the whirl presets run the Lawson-IMEX integrator (same whirl statistics, ~3x faster); the rest the study's
    assert free.integrator == seized.integrator == "imex"
    assert case_from_values(preset_values("paper: no support", m), m).integrator == "dopri5"
    rigid = case_from_values(preset_values("paper-like: rigid rotor, no gyroscopics, no damping", m), m)
    assert (rigid.gyroscopic, rigid.modal_damping_ratio, rigid.n_modes) == (False, 0.0, 2)
    assert len([p for p in PRESETS if p.startswith("paper:")]) == 8


@pytest.mark.parametrize("values, word", [
    ({"support": "custom", "ring_thickness_mm": 0.0}, "ring_thickness_mm"),
    ({"air_gap_um": -5.0}, "air_gap_um"),
    ({"speed_rpm": 1e9}, "speed_rpm"),
    ({"support": "glue"}, "support"),
    ({"colour": 1}, "colour"),
    ({"integrator": "rk4"}, "integrator"),
])
def test_bad_values(values, word):
    with pytest.raises(ValueError, match=word):
        case_from_values(values)


def test_screen_shows_honest_numbers_and_sliders_follow_the_support(ex):
    assert all(ex.controls[k].continuous_update is False for k in SLIDERS)
    shown = ex.numbers_html.value
    for words in ("first-impact peak force (converged)", "run maximum force", "not converged", "regime",
                  "whirl speed / spin speed", "races roll", "Miner damage", "rotor speed loss"):
        assert words in shown
    fi = ex.numbers["first_impact_N"]
    assert f"{fi[0]:.0f} N" in shown and "first-impact peak" in ex.figure._suptitle.get_text()
    assert "run max" not in ex.figure._suptitle.get_text()          # the title carries the converged number
    assert ex.image.value[:8] == b"\x89PNG\r\n\x1a\n"                 # the figure is on screen
    assert ex.controls["ring_thickness_mm"].disabled and ex.controls["damping_ratio"].disabled
    first = ex.result
    ex.controls["support"].value = "custom"                         # as if the user chose it
    assert not ex.controls["ring_thickness_mm"].disabled and ex.case.support == "explorer"
    assert ex.result is not first and ex.result.outer_race_m.any() and not first.outer_race_m.any()


def test_choosing_a_preset_sets_every_control(ex):
    ex.controls["speed_rpm"].value = 9000.0
    ex.preset.value = "paper-like: rigid rotor, no gyroscopics, no damping"
    assert ex.values == preset_values("paper-like: rigid rotor, no gyroscopics, no damping")
    assert ex.case.n_modes == 2 and ex.case.speed_rpm == 18000.0
    ex.controls["t_end_s"].value = SHORT                            # a hand-made change leaves the preset
    assert ex.preset.value.startswith("(")
    ex.set_values({"support": "Cs1"})                               # so does a change from code
    ex.preset.value = "paper: no support"
    assert ex.case.support == "rigid" and ex.values["t_end_s"] == preset_values("paper: no support")["t_end_s"]


def test_failed_drop_clears_the_figure_and_shows_the_partial_history(ex, monkeypatch):
    import rotordrop.explorer.app as app
    partial = ex.result
    def fail(*a):
        raise SimulationError(0.0042, "step size underflow", partial=partial)
    monkeypatch.setattr(app, "run", fail)
    ex.controls["mu_kinetic"].value = 0.5
    assert ex.result is None and ex.numbers is None and ex.numbers_html.value == ""
    assert "step size underflow" in ex.message.value and "partial history" in ex.message.value
    assert "PARTIAL HISTORY" in ex.figure._suptitle.get_text()
    assert ex.buttons["export"].disabled and ex.buttons["pin"].disabled
    monkeypatch.setattr(app, "run", lambda *a: (_ for _ in ()).throw(SimulationError(0.001, "diverged")))
    ex.controls["mu_kinetic"].value = 0.4                           # no partial history: the figure is gone
    assert ex.figure is None and "diverged" in ex.message.value and ex.image.value == b""


def test_bad_value_shows_its_message(ex, monkeypatch):
    import rotordrop.explorer.app as app
    monkeypatch.setattr(app, "run", lambda *a: (_ for _ in ()).throw(ValueError("DropCase.x = 1 is bad")))
    ex.controls["speed_rpm"].value = 9000.0
    assert ex.result is None and ex.figure is None
    assert "Not run" in ex.message.value and "DropCase.x = 1 is bad" in ex.message.value


def test_amb_limit_is_said_in_red(ex):
    ex.preset.value = "paper: Design_1"                             # the thinnest ring lets the shaft sink to the AMBs
    ex.controls["t_end_s"].value = 0.05
    assert ex.result.stopped and "air gap" in ex.result.stopped
    assert "#c00000" in ex.message.value and "ended early" in ex.message.value
    assert "magnetic bearing" in ex.message.value and ex.image.value  # the history up to the limit is drawn


def test_a_ring_too_soft_to_carry_the_rotor_is_refused_clearly(ex):
    ex.set_values({"support": "custom", "ring_thickness_mm": 0.3, "damping_ratio": 0.0, "t_end_s": 0.05})
    assert ex.result is None and ex.figure is None
    assert "Not run" in ex.message.value and "sag" in ex.message.value and "#c00000" in ex.message.value


def test_pin_and_compare(ex):
    ex.buttons["pin"].click()
    pinned = ex.result
    ex.controls["support"].value = "Cs2"
    assert ex.pinned["result"] is pinned and ex.result is not pinned
    table = ex.compare_html.value
    assert "support: rigid -&gt; Cs2" in table and "first-impact peak TDB1" in table and "difference" in table
    a, c = pinned and ex.pinned["numbers"]["first_impact_N"][0], ex.numbers["first_impact_N"][0]
    assert f"{c - a:+.4g} N" in table
    labels = [ln.get_label() for ln in ex.figure.axes[0].lines]
    assert "pinned" in labels                                      # the pinned orbit is overlaid
    ex.buttons["unpin"].click()
    assert ex.pinned is None and ex.compare_html.value == ""


def test_phase_band_shows_the_spread(ex):
    ex.buttons["band"].click()
    assert len(ex.band) == 4
    phases = sorted(r.meta["case"]["drop_phase_rad"] for r in ex.band)
    assert phases == pytest.approx([0, math.pi / 2, math.pi, 1.5 * math.pi])
    from rotordrop.explorer import numbers
    fi = [numbers(ex.case, r)["first_impact_N"][0] for r in ex.band]
    assert "4 of 4 ran" in ex.band_html.value and f"{min(fi):.0f} - {max(fi):.0f} N" in ex.band_html.value


def test_time_slider_marks_the_instant(ex):
    from rotordrop.explorer.readout import instant
    assert ex.time_ms.disabled
    ex.time_on.value = True
    ex.time_ms.value = 6.0                                         # during the first impact
    s = instant(ex.result, 6e-3)
    assert not ex.time_ms.disabled and abs(s["t_s"] - 6e-3) < 1e-4
    ax = ex.figure.axes[0]
    dot = next(ln for ln in ax.lines if ln.get_label() == "shaft centre at t")
    assert np.allclose(dot.get_xydata()[0], s["shaft_m"][0] * 1e3)
    if s["in_contact"][0]:
        assert any(ln.get_label().startswith("contact,") for ln in ax.lines)
    assert any(ln.get_label().startswith("race mark") for ln in ax.lines)
    ex.time_on.value = False
    from rotordrop.explorer.app import PLAY_FRAMES
    ex.play.value = PLAY_FRAMES // 2                               # the play button walks the slider
    assert ex.time_on.value and ex.time_ms.value == pytest.approx(ex.time_ms.max / 2)
    s = instant(ex.result, ex.time_ms.value / 1e3)
    dot = next(ln for ln in ex.figure.axes[0].lines if ln.get_label() == "shaft centre at t")
    assert np.allclose(dot.get_xydata()[0], s["shaft_m"][0] * 1e3)


def test_export_round_trips_through_drop_case(ex, tmp_path):
    ex.set_values({"support": "custom", "ring_thickness_mm": 0.5, "damping_ratio": 0.01, "seized_race": True,
                   "drop_phase_deg": 90.0, "t_end_s": SHORT, "integrator": "imex"})
    ex.buttons["export"].click()
    d = ex.exported
    assert {p.name for p in d.iterdir()} == {"case.toml", "figure.png", "result.npz"}
    assert "download" in ex.export_html.value
    loaded = load_case(d / "case.toml")
    s0, s1 = resolve_support(ex.case.machine, ex.case.support), resolve_support(loaded.machine, loaded.support)
    assert (s1.stiffness_N_m, s1.damping_N_s_m) == (s0.stiffness_N_m, s0.damping_N_s_m)
    assert loaded.machine.bearing.inner_race_inertia_kg_m2 == 1.0 and loaded.integrator == "imex"
    assert {k: v for k, v in loaded.as_dict().items() if k != "machine_path"} == \
        {k: v for k, v in ex.case.as_dict().items() if k != "machine_path"}
    out = tmp_path / "cli"
    p = subprocess.run([sys.executable, "-m", "rotordrop", "drop", "--case", str(d / "case.toml"), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    from rotordrop.drop import DropResult
    again = DropResult.load(out / "drop.npz")
    assert np.allclose(again.contact_force_N.max(axis=0), ex.result.contact_force_N.max(axis=0), rtol=1e-6)


def test_case_toml_of_a_bundled_support_is_plain():
    text = case_toml({"support": "design2"})
    assert 'support = "design2"' in text and "[supports." not in text and "[bearing]" not in text


def test_band_runs_through_an_executor():
    from concurrent.futures import ThreadPoolExecutor

    from rotordrop.explorer.readout import band_cases, run_band
    cases = band_cases(case_from_values({"t_end_s": SHORT}), 4)
    done = []
    with ThreadPoolExecutor(2) as pool:
        members = run_band(cases, pool, on_done=done.append)
    assert done == [0, 1, 2, 3] and all(err is None for _, err in members)
    assert [r.meta["case"]["drop_phase_rad"] for r, _ in members] == [c.drop_phase_rad for c in cases]


@pytest.mark.parametrize("table, word", [
    ('[supports.x]\nkind = "ring"\nring = "Design_9"\nthickness_m = 5e-4\ndamping_ratio = 0.01\n', "Design_9"),
    ('[supports.x]\nkind = "ring"\nring = "Design_1"\nthickness_m = 0.5\ndamping_ratio = 0.01\n', "thickness_m"),
    ('[supports.x]\nkind = "ring"\nglue = 1\n', "glue"),
])
def test_case_file_supports_are_checked(tmp_path, table, word):
    f = tmp_path / "bad.toml"
    f.write_text('[case]\nsupport = "x"\n' + table)
    with pytest.raises(ValueError, match=word) as e:
        load_case(f)
    assert "bad.toml" in str(e.value)
