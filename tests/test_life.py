"""Bearing life (Eqs. 40-41), ISO 281 rating and X/Y, Palmgren-Miner damage of a drop."""
import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest

from rotordrop import life as L
from rotordrop.params import load_machine


def test_iso281_rating_by_hand_at_table_grid_points():
    # Dw = 10 mm on Dpw = 50 mm: Dw/Dpw = 0.20, ISO 281 Table 2 gives fc = 59.9
    hand = 1.3 * 59.9 * 1.0 ** 0.7 * 10 ** (2 / 3) * 10.0 ** 1.8
    assert L.dynamic_load_rating(10, 0.010, 0.050) == pytest.approx(hand, rel=1e-12)
    # angular contact, two rows, 25 deg, Dw cos(a)/Dpw = 0.10 -> fc = 55.5
    a = math.radians(25.0)
    dpw = 0.010 * math.cos(a) / 0.10
    hand = 1.3 * 55.5 * (2 * math.cos(a)) ** 0.7 * 14 ** (2 / 3) * 10.0 ** 1.8
    assert L.dynamic_load_rating(14, 0.010, dpw, a, rows=2) == pytest.approx(hand, rel=1e-12)
    # ball above 25.4 mm: 3.647 Dw^1.4 form, Dw = 30 mm on 150 mm, fc = 59.9
    hand = 3.647 * 1.3 * 59.9 * 12 ** (2 / 3) * 30.0 ** 1.4
    assert L.dynamic_load_rating(12, 0.030, 0.150) == pytest.approx(hand, rel=1e-12)


def test_iso281_rating_between_grid_points_and_the_two_ball_size_forms():
    # linear interpolation of fc between 0.10 (55.5) and 0.11 (56.6)
    assert L.fc_factor(0.1025) == pytest.approx(55.5 + 0.25 * 1.1, rel=1e-12)
    # the two forms meet at 25.4 mm: 3.647 = 25.4^0.4
    assert 25.4 ** 0.4 == pytest.approx(3.647, rel=1e-3)
    lo = L.dynamic_load_rating(10, 0.0254 * (1 - 1e-9), 0.127)
    hi = L.dynamic_load_rating(10, 0.0254 * (1 + 1e-9), 0.127)
    assert hi == pytest.approx(lo, rel=1e-3)
    # Z^(2/3) and b_m scale linearly with x fixed
    assert L.dynamic_load_rating(24, 0.008, 0.08) / L.dynamic_load_rating(3, 0.008, 0.08) == pytest.approx(4.0)
    assert L.dynamic_load_rating(16, 0.008, 0.08, b_m=1.1) / L.dynamic_load_rating(16, 0.008, 0.08) \
        == pytest.approx(1.1 / 1.3)


def test_machine_rating_uses_the_catalogue_value_when_given():
    m = load_machine()
    iso = L.bearing_load_rating(m.bearing, m.life)
    brg = m.bearing
    x = brg.ball_diameter_m / brg.pitch_diameter_m
    assert iso == pytest.approx(1.3 * L.fc_factor(x) * brg.n_balls ** (2 / 3) * (brg.ball_diameter_m * 1e3) ** 1.8)
    cat = dataclasses.replace(m.life, load_rating_N=5.0e4)
    assert L.bearing_load_rating(m.bearing, cat) == 5.0e4


def test_xy_selection_at_the_e_boundary():
    rel = 0.689                                      # a table row: e = 0.26, Y = 1.71
    at = L.load_factors(1000.0, 260.0, rel)
    assert (at.X, at.Y, at.e) == (1.0, 0.0, 0.26)      # F_a/F_r = e: still radial only
    above = L.load_factors(1000.0, 260.0 * (1 + 1e-9), rel)
    assert (above.X, above.Y) == (0.56, 1.71)
    assert L.load_factors(0.0, 10.0, rel).X == 0.56    # pure axial load
    assert L.load_factors(0.0, 0.0, rel).Y == 0.0


def test_xy_interpolation_and_clamping():
    mid = L.load_factors(100.0, 100.0, 0.5 * (1.03 + 1.38))
    assert mid.e == pytest.approx(0.29) and mid.Y == pytest.approx(1.50)
    assert L.load_factors(100.0, 100.0, 0.01).e == 0.19           # below the table: first row
    assert L.load_factors(100.0, 100.0, 50.0).Y == 1.00            # above: last row


def test_relative_axial_load_is_f0_Fa_over_C0():
    Z, Dw, Fa = 9, 0.00635, 500.0
    for f0 in (12.0, 14.7, 16.5):               # any ISO 76 f0: it cancels
        C0 = f0 * Z * (Dw * 1e3) ** 2
        assert L.relative_axial_load_MPa(Fa, Z, Dw) == pytest.approx(f0 * Fa / C0, rel=1e-12)


def test_life_arithmetic_and_the_papers_numbers():
    assert L.rating_life_Mrev(3.0, 1.5) == pytest.approx(8.0)
    assert L.rating_life_Mrev(3.0, 1.5, exponent=10 / 3) == pytest.approx(2 ** (10 / 3))
    assert L.equivalent_load(1000.0, 200.0, 0.56, 1.71) == pytest.approx(560.0 + 342.0)
    # the paper: 0.07196 Mrev at 18000 rpm is 71960 / 18000 = 3.998 min (printed as 3.9)
    assert L.life_minutes(0.07196, 18000.0) == pytest.approx(71960 / 18000)
    ratio = L.load_ratio_for_life(0.07196)
    assert ratio ** 3 == pytest.approx(0.07196) and round(ratio, 3) == 0.416


def _history(n=401, T=0.2, seed=0):
    rng = np.random.default_rng(seed)
    t = np.sort(np.concatenate([[0.0, T], rng.uniform(0, T, n - 2)]))
    fr = np.abs(2e3 + 1.5e3 * np.sin(60 * t) + 500 * rng.standard_normal(n))
    fa = 200.0 + 100.0 * np.cos(30 * t)
    w = 1800.0 * np.exp(-t / 0.3)
    return t, fr, fa, w


def test_miner_constant_load_equals_revolutions_over_L10():
    t = np.linspace(0.0, 0.5, 101)
    C, P, w = 2.0e4, 4.0e3, 1500.0
    d = L.drop_damage(t, np.full_like(t, P), np.zeros_like(t), np.full_like(t, w), C)
    revs = w * 0.5 / (2 * math.pi)
    assert d.revolutions == pytest.approx(revs, rel=1e-12)
    assert d.damage == pytest.approx(revs / (1e6 * (C / P) ** 3), rel=1e-12)
    assert d.mean_load_N == pytest.approx(P, rel=1e-12)
    assert d.drops_to_failure == pytest.approx(1e6 * (C / P) ** 3 / revs, rel=1e-12)


def test_miner_damage_is_additive_over_split_histories():
    t, fr, fa, w = _history()
    kw = dict(n_balls=27, ball_diameter=7.938e-3)
    whole = L.drop_damage(t, fr, fa, w, 2.7e4, **kw)
    for k in (1, 57, 200, 399):
        a = L.drop_damage(t[:k + 1], fr[:k + 1], fa[:k + 1], w[:k + 1], 2.7e4, **kw)
        b = L.drop_damage(t[k:], fr[k:], fa[k:], w[k:], 2.7e4, **kw)
        assert a.damage + b.damage == pytest.approx(whole.damage, rel=1e-12)
        assert a.revolutions + b.revolutions == pytest.approx(whole.revolutions, rel=1e-12)


def test_miner_damage_is_monotonic_in_load_and_cubic_for_radial_load():
    t, fr, fa, w = _history(seed=1)
    z = np.zeros_like(t)
    base = L.drop_damage(t, fr, z, w, 2.7e4)
    assert L.drop_damage(t, 1.1 * fr, z, w, 2.7e4).damage == pytest.approx(1.1 ** 3 * base.damage, rel=1e-12)
    kw = dict(n_balls=27, ball_diameter=7.938e-3)
    prev = 0.0
    for s in (0.5, 1.0, 1.5, 2.0, 4.0):
        d = L.drop_damage(t, s * fr, s * 3 * fa, w, 2.7e4, **kw).damage
        assert d > prev
        prev = d
    bumped = fr.copy()
    bumped[200] *= 3.0
    assert L.drop_damage(t, bumped, z, w, 2.7e4).damage > base.damage


def test_miner_uses_iso_xy_per_sample_and_the_mean_load_definition():
    t = np.linspace(0.0, 0.1, 5)
    fr, fa, w = np.full(5, 1000.0), np.full(5, 600.0), np.full(5, 1000.0)
    d = L.drop_damage(t, fr, fa, w, 2.0e4, n_balls=27, ball_diameter=7.938e-3)
    xy = L.load_factors(1000.0, 600.0, L.relative_axial_load_MPa(600.0, 27, 7.938e-3))
    assert xy.Y > 0
    assert d.mean_load_N == pytest.approx(xy.X * 1000.0 + xy.Y * 600.0, rel=1e-12)
    # variable load: P_m = (sum P^3 dn / sum dn)^(1/3), here with trapezoids on a uniform grid
    t, fr, _, w = _history(seed=2)
    d = L.drop_damage(t, fr, np.zeros_like(t), w, 2.7e4)
    dn = np.diff(t) * 0.5 * (w[1:] + w[:-1]) / (2 * math.pi)
    g = w * fr ** 3 / (2 * math.pi)
    pm = (np.sum(np.diff(t) * 0.5 * (g[1:] + g[:-1])) / dn.sum()) ** (1 / 3)
    assert d.mean_load_N == pytest.approx(pm, rel=1e-12)
    assert d.damage == pytest.approx(dn.sum() / (1e6 * (2.7e4 / pm) ** 3), rel=1e-12)


def test_no_rotation_no_damage():
    t = np.linspace(0, 1, 11)
    d = L.drop_damage(t, np.full(11, 1e4), np.zeros(11), np.zeros(11), 2e4)
    assert d.damage == 0.0 and d.drops_to_failure == math.inf and d.mean_load_N == 0.0


def _result(t, fc, fa, w, qmax=None):
    return SimpleNamespace(t=t, contact_force_N=fc, max_ball_load_N=qmax if qmax is not None else 0 * fc,
                           race_speed_rad_s=w, axial_force_N=fa)


def test_drop_damage_from_result_per_tdb_and_load_source():
    m = load_machine()
    t, fr, fa, w = _history()
    fc = np.stack([fr, 0.7 * fr], axis=1)
    ws = np.stack([w, -0.9 * w], axis=1)            # sign of the race speed does not matter
    Z = m.bearing.n_balls
    res = _result(t, fc, -fa, ws, qmax=4.37 * fc / Z)
    d1, d2 = L.drop_damage_from_result(res, m.bearing, m.life)
    C = L.bearing_load_rating(m.bearing, m.life)
    kw = dict(n_balls=Z, ball_diameter=m.bearing.ball_diameter_m)
    assert d1.damage == pytest.approx(L.drop_damage(t, fr, fa, w, C, **kw).damage, rel=1e-12)
    assert d2.damage == pytest.approx(L.drop_damage(t, 0.7 * fr, 0 * fa, 0.9 * w, C).damage, rel=1e-12)
    # Stribeck ball-set load gives the same radial load when Q_max = 4.37 F_r / Z
    balls = dataclasses.replace(m.life, radial_load_source="ball_set")
    b1, b2 = L.drop_damage_from_result(res, m.bearing, balls)
    assert b1.damage == pytest.approx(d1.damage, rel=1e-12) and b2.damage == pytest.approx(d2.damage, rel=1e-12)
    # the axial load moves to TDB2 when the data say so
    rear = dataclasses.replace(m.life, axial_load_tdb=1)
    r1, r2 = L.drop_damage_from_result(res, m.bearing, rear)
    assert r1.damage == pytest.approx(L.drop_damage(t, fr, 0 * fa, w, C).damage, rel=1e-12)
    assert r2.damage >= d2.damage


@pytest.mark.parametrize("call, words", [
    (lambda: L.rating_life_Mrev(0.0, 1e3), "rating_life_Mrev.C = 0.0"),
    (lambda: L.rating_life_Mrev(1e4, 0.0), "rating_life_Mrev.P = 0.0"),
    (lambda: L.drop_damage(np.arange(3.0), np.ones(3), np.zeros(3), np.ones(3), 0.0), "drop_damage.C = 0.0"),
    (lambda: L.dynamic_load_rating(27, -0.008, 0.0725), "ball_diameter = -0.008"),
    (lambda: L.dynamic_load_rating(27, 7.938, 72.5), "ball_diameter = 7.938 .*mm"),
    (lambda: L.dynamic_load_rating(40, 0.008, 0.0725), "n_balls = 40: .*do not fit"),
    (lambda: L.dynamic_load_rating(27, 0.0005, 0.0725), "fc_factor.x"),
    (lambda: L.dynamic_load_rating(20, 0.008, 0.0725, rows=2), "rows = 2"),
    (lambda: L.drop_damage(np.array([0.0, 1.0, 1.0]), np.ones(3), np.zeros(3), np.ones(3), 1e4), "increasing"),
    (lambda: L.drop_damage(np.arange(3.0), np.ones(4), np.zeros(3), np.ones(3), 1e4), "radial_load_N: shape"),
    (lambda: L.drop_damage(np.arange(3.0), np.ones(3), np.ones(3), np.ones(3), 1e4), "n_balls and ball_diameter"),
    (lambda: L.drop_damage(np.arange(3.0), np.array([1, np.nan, 1]), np.zeros(3), np.ones(3), 1e4), "non-finite"),
    (lambda: L.load_factors(-1.0, 1.0, 0.2), "Fr = -1.0"),
    (lambda: L.life_minutes(1.0, 0.0), "speed_rpm = 0.0"),
])
def test_bad_life_inputs_give_clear_errors(call, words):
    with pytest.raises(ValueError, match=words):
        call()


@pytest.mark.parametrize("field, value", [("radial_load_source", "shaft"), ("axial_load_tdb", 2),
                                          ("rating_factor_bm", 0.0), ("load_rating_N", -1.0)])
def test_bad_life_params_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"LifeParams.{field}"):
        dataclasses.replace(load_machine().life, **{field: value})
