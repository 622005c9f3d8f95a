"""The paper's data load and validate (issue 2 §3): every bad value names the field, the value and
the accepted range; loading a file names the file; unknown keys and missing keys are errors."""
import dataclasses
import math
import tomllib

import pytest

from rotordrop.params import DATA_DIR, Material, load_machine, load_paper_results, machine_from_dict

MACHINE = load_machine()
RAW = tomllib.loads((DATA_DIR / "machine.toml").read_text())


def test_bundled_machine_carries_the_paper_tables():
    m = MACHINE
    assert (m.rotor.n_elements, m.rotor.n_nodes, m.rotor.length_m) == (72, 73, 0.77287)
    assert m.rotor.tdb_nodes == (12, 69) and m.rotor.amb_nodes == (21, 60)
    assert sum(e[0] for e in m.rotor.elements) == pytest.approx(0.77287)
    assert (m.operation.speed_rpm, m.operation.eccentricity_m, m.operation.air_gap_m) == (18000.0, 1.25e-6, 1e-4)
    assert (m.bearing.n_balls, m.bearing.ball_diameter_m, m.bearing.stiffness_N_m) == (27, 7.938e-3, 1.32e8)
    assert m.thrust.discharge_pressure_Pa == 18.29e5 and m.thrust.core_rotation_factor == 0.5
    assert len(m.rings) == 5 and [r.thickness_m for r in m.rings.values()] == [3.7e-4, 5e-4, 6.3e-4, 7.6e-4, 8.8e-4]
    # every value the paper does not give is marked, every value has a source
    for sec, src in m.sources.items():
        assert all(isinstance(v, str) and v for v in src.values()), sec
    assumed = {(s, k) for s, k, _ in m.assumptions()}
    for key in ("pitch_diameter_m", "inner_conformity", "radial_clearance_m", "inner_race_mass_kg"):
        assert ("bearing", key) in assumed
    assert ("contact", "mu_kinetic") in assumed and ("contact", "contact_length_m") in assumed


def test_paper_results_hold_every_quoted_number():
    p = load_paper_results()
    for key, v in {"max_y_TDB1": 1.21e-4, "max_y_TDB2": 1.59e-4, "peak_Fc_TDB1": 1.21e5,
                   "peak_Fc_conclusions_nosupport": 1.807e7, "axial_Fc": 200.0, "L10_Mrev": 0.07196,
                   "life_min": 3.9, "Cs2": 18.72, "Ks_design4": 25.2e6}.items():
        assert p[key]["value"] == v and p[key]["where"]


@pytest.mark.parametrize("section, field, value", [
    ("operation", "air_gap_m", 0.0), ("operation", "air_gap_m", 0.1), ("operation", "speed_rpm", -1.0),
    ("operation", "eccentricity_m", math.nan), ("contact", "contact_length_m", -0.013),
    ("contact", "mu_kinetic", -0.1), ("contact", "E_Pa", math.inf), ("bearing", "n_balls", 0),
    ("bearing", "ball_diameter_m", 7.938), ("bearing", "inner_conformity", 0.5),
    ("bearing", "stiffness_N_m", 0.0), ("bearing", "inner_race_mass_kg", -0.06),
    ("rotor", "length_m", 772.87), ("rotor", "mass_kg", 0.0), ("rotor", "modal_damping_ratio", 1.5),
    ("thrust", "tip_radius_m", -0.05), ("life", "life_exponent", 0.0),
])
def test_bad_field_names_field_value_and_range(section, field, value):
    obj = getattr(MACHINE, section)
    with pytest.raises(ValueError, match=rf"{field} = .*(accepted range|must be)"):
        dataclasses.replace(obj, **{field: value})


def test_material_rejects_bad_values():
    for kw in ({"E": -1.0}, {"nu": 0.5}, {"rho": 7.85}):
        with pytest.raises(ValueError, match=list(kw)[0]):
            Material(**{"E": 208e9, "nu": 0.3, "rho": 7850.0, **kw})


def test_node_outside_the_mesh_and_inconsistent_geometry_are_refused():
    with pytest.raises(ValueError, match=r"tdb_nodes\[1\] = 73 is outside the accepted range \[0, 72\]"):
        dataclasses.replace(MACHINE.rotor, tdb_nodes=(12, 73))
    with pytest.raises(ValueError, match="element counts add up to 71"):
        dataclasses.replace(MACHINE.rotor, sections_m=MACHINE.rotor.sections_m[:-1] + ((4, 0.0598, 0.031),))
    with pytest.raises(ValueError, match="inner diameter must be below the outer"):
        dataclasses.replace(MACHINE.rotor, sections_m=((72, 0.0598, 0.07),))
    with pytest.raises(ValueError, match="shaft radius there"):
        dataclasses.replace(MACHINE.rotor, shaft_radius_at_tdb_m=0.03)


def test_gap_must_be_positive_and_consistent():
    brg = dataclasses.replace(MACHINE.bearing, inner_race_radius_m=0.0299)
    with pytest.raises(ValueError, match="air gap"):
        dataclasses.replace(MACHINE, bearing=brg)
    with pytest.raises(ValueError, match="air_gap_m"):
        dataclasses.replace(MACHINE, operation=dataclasses.replace(MACHINE.operation, air_gap_m=2e-4))


def test_balls_that_do_not_fit_are_refused():
    with pytest.raises(ValueError, match="do not fit"):
        dataclasses.replace(MACHINE.bearing, n_balls=30)


def _raw_with(section, key, value):
    raw = tomllib.loads((DATA_DIR / "machine.toml").read_text())
    raw[section][key] = value
    return raw


def test_unknown_and_missing_keys_are_errors_naming_the_file():
    raw = _raw_with("bearing", "colour", "blue")
    raw["bearing"]["source"]["colour"] = "ASSUMPTION: test"
    with pytest.raises(ValueError, match=r"mine\.toml: \[bearing\]: unknown key\(s\) \['colour'\]"):
        machine_from_dict(raw, "mine.toml")
    raw = tomllib.loads((DATA_DIR / "machine.toml").read_text())
    del raw["contact"]["mu_static"]
    del raw["contact"]["source"]["mu_static"]
    with pytest.raises(ValueError, match=r"\[contact\]: missing key\(s\) \['mu_static'\]"):
        machine_from_dict(raw, "mine.toml")
    raw = tomllib.loads((DATA_DIR / "machine.toml").read_text())
    del raw["contact"]["source"]["mu_static"]
    with pytest.raises(ValueError, match=r"\[contact.source\]: missing key"):
        machine_from_dict(raw, "mine.toml")


def test_a_value_in_millimetres_is_caught_when_loading(tmp_path):
    text = (DATA_DIR / "machine.toml").read_text().replace("air_gap_m = 1.0e-4", "air_gap_m = 0.1")
    f = tmp_path / "machine_mm.toml"
    f.write_text(text)
    with pytest.raises(ValueError, match=r"machine_mm\.toml: .*air_gap_m = 0\.1 .*is it in mm"):
        load_machine(f)


def test_missing_and_malformed_files_are_named(tmp_path):
    with pytest.raises(ValueError, match="nothere.toml: file not found"):
        load_machine(tmp_path / "nothere.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[rotor\n")
    with pytest.raises(ValueError, match="bad.toml: not valid TOML"):
        load_machine(bad)
