"""Touchdown ball bearing (Eqs. 14-20): delta*, curvatures, ball-set force and stiffness, K_b."""
import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from rotordrop import bearing as b
from rotordrop.params import load_machine

D, DM, F_CONF = 0.007938, 0.0725, 0.52


@pytest.fixture(scope="module")
def brg():
    return load_machine().bearing


# ---------------------------------------------------------------- delta*

def _delta_star_by_quadrature(F):
    """Independent: K, E by numerical integration, k from Harris' textbook F(rho) by bisection."""
    def KE(k):
        m = 1.0 - 1.0 / k ** 2
        K = quad(lambda p: 1.0 / math.sqrt(1.0 - m * math.sin(p) ** 2), 0.0, math.pi / 2, epsabs=1e-14)[0]
        E = quad(lambda p: math.sqrt(1.0 - m * math.sin(p) ** 2), 0.0, math.pi / 2, epsabs=1e-14)[0]
        return K, E

    def resid(k):
        K, E = KE(k)
        return ((k * k + 1) * E - 2 * K) / ((k * k - 1) * E) - F
    k = brentq(resid, 1.01, 200.0, xtol=1e-13)
    K, E = KE(k)
    return (2 * K / math.pi) * (math.pi / (2 * k * k * E)) ** (1 / 3)


@pytest.mark.parametrize("F", [0.2, 0.6, 0.9, 0.9337, 0.96])
def test_delta_star_against_numerical_integration(F):
    assert b.delta_star(F) == pytest.approx(_delta_star_by_quadrature(F), rel=1e-8)


def test_delta_star_tends_to_one_and_decreases():
    assert b.delta_star(0.0) == 1.0
    assert b.delta_star(1e-9) == pytest.approx(1.0, abs=1e-8)
    Fs = np.linspace(0.0, 0.995, 200)
    ds = np.array([b.delta_star(F) for F in Fs])
    assert np.all(np.diff(ds) < 0.0)
    assert 0.0 < ds[-1] < 1.0


@pytest.mark.parametrize("F", [0.5, 0.8, 0.9, 0.93])
def test_delta_star_close_to_hamrock_brewe(F):
    # Hamrock & Brewe (1983) curve fits, quoted to ~2 % over 1 <= Ry/Rx <= 100
    a = (1 + F) / (1 - F)
    k, E, K = 1.0339 * a ** 0.636, 1.0003 + 0.5968 / a, 1.5277 + 0.6023 * math.log(a)
    hb = (2 * K / math.pi) * (math.pi / (2 * k * k * E)) ** (1 / 3)
    assert b.delta_star(F) == pytest.approx(hb, rel=0.01)
    assert b.ellipticity(F) == pytest.approx(k, rel=0.015)
    assert b.delta_star_hamrock_brewe(F) == pytest.approx((hb, k), rel=1e-12)


@pytest.mark.parametrize("bad", [1.0, 1.2, -0.01, float("nan")])
def test_delta_star_rejects_out_of_range(bad):
    with pytest.raises(ValueError, match="curvature_difference"):
        b.delta_star(bad)


# ---------------------------------------------------------------- curvature (Eqs. 17-18)

def test_curvatures_from_first_principles():
    # alpha = 0: ball 2/D in both planes; inner race 2/(d_m - D) rolling, -1/(f D) groove;
    # outer race -2/(d_m + D) rolling (concave), -1/(f D) groove.
    ball = 4.0 / D
    groove = -1.0 / (F_CONF * D)
    inner = (ball + 2.0 / (DM - D) + groove,
             ((2 / D - 2 / D) + (2.0 / (DM - D) - groove)))
    outer = (ball - 2.0 / (DM + D) + groove,
             ((2 / D - 2 / D) + (-2.0 / (DM + D) - groove)))
    for is_inner, (srho, num) in ((True, inner), (False, outer)):
        assert b.curvature_sum(D, DM, F_CONF, 0.0, is_inner) == pytest.approx(srho, rel=1e-12)
        # Harris: F(rho) = [(rho_I1 - rho_I2) + (rho_II1 - rho_II2)] / sum rho, as a magnitude
        assert b.curvature_difference(D, DM, F_CONF, 0.0, is_inner) == pytest.approx(abs(num) / srho, rel=1e-12)


@pytest.mark.parametrize("bad", [0.5, 0.49, 0.0])
def test_conformity_at_or_below_half_is_rejected(bad, brg):
    with pytest.raises(ValueError, match=r"conformity = .* \(0.5, 1\]"):
        b.curvature_sum(D, DM, bad, 0.0, True)
    with pytest.raises(ValueError, match=r"BearingParams.inner_conformity"):
        dataclasses.replace(brg, inner_conformity=bad)
    with pytest.raises(ValueError, match=r"BearingParams.outer_conformity"):
        dataclasses.replace(brg, outer_conformity=bad)


def test_balls_that_do_not_fit_are_rejected(brg):
    with pytest.raises(ValueError, match=r"n_balls = 30: 30 balls .* do not fit"):
        dataclasses.replace(brg, n_balls=30)
    with pytest.raises(ValueError, match=r"pitch_diameter_m"):
        dataclasses.replace(brg, pitch_diameter_m=0.065)   # ball would cut into the bore
    with pytest.raises(ValueError, match=r"ball_diameter_m"):
        dataclasses.replace(brg, ball_diameter_m=-0.001)


# ---------------------------------------------------------------- stiffness (Eqs. 14-16)

def test_series_combination_is_eq15():
    ki, ko, Q = 3.1e10, 3.2e10, 150.0
    total = (Q / ki) ** (2 / 3) + (Q / ko) ** (2 / 3)        # approaches add in series
    assert b.combined_stiffness(ki, ko) * total ** 1.5 == pytest.approx(Q, rel=1e-12)


def test_raceway_stiffness_is_hertz_for_spheres():
    # two equal steel spheres radius R: Q = (4/3) E* sqrt(R/2) delta^1.5, E* = E / (2 (1 - nu^2))
    R, Ey, nu = 0.005, 208e9, 0.3
    srho = 4.0 / R
    Es = Ey / (2 * (1 - nu ** 2))
    assert b.raceway_stiffness(Ey, nu, Ey, nu, 1.0, srho) == pytest.approx(4 / 3 * Es * math.sqrt(R / 2), rel=1e-12)


def test_raceway_constants_of_the_paper_bearing(brg):
    c = b.raceway_constants(brg)
    assert c["F_rho_i"] > c["F_rho_o"]           # the inner groove conforms more in the rolling plane
    assert c["delta_star_i"] == pytest.approx(b.delta_star(c["F_rho_i"]))
    assert min(c["k_i"], c["k_o"]) / 2 ** 1.5 < c["k_rb"] < min(c["k_i"], c["k_o"])


# ---------------------------------------------------------------- ball-set force (Eqs. 19-20)

K_RB = 1.1e10


@pytest.mark.parametrize("phase", [-math.pi / 2, -math.pi / 2 + math.pi / 27])
def test_vertical_displacement_symmetric_phase_gives_vertical_force(phase):
    fx, fy, q = b.ball_set_force(0.0, -2e-6, phase, 27, K_RB, 0.0)
    assert fy > 0.0
    assert abs(fx) < 1e-12 * fy


def test_vertical_displacement_any_phase_nearly_vertical():
    for phase in np.linspace(0.0, 2 * np.pi / 27, 7):
        fx, fy, q = b.ball_set_force(0.0, -2e-6, float(phase), 27, K_RB, 0.0)
        assert fy > 0.0 and abs(fx) < 0.02 * fy


def test_zero_clearance_force_grows_like_delta_1p5():
    f1 = b.ball_set_force(0.3e-6, -1e-6, 0.37, 27, K_RB, 0.0)
    f2 = b.ball_set_force(0.3e-6 * 4, -4e-6, 0.37, 27, K_RB, 0.0)
    for a1, a2 in zip(f1, f2):
        assert a2 == pytest.approx(8.0 * a1, rel=1e-12)


def test_single_ball_is_eq14():
    # one ball straight below, load along it: F = k_rb delta^1.5 with delta = |d| - P_d / 2
    fx, fy, q = b.ball_set_force(0.0, -5e-6, -math.pi / 2, 3, K_RB, 4e-6)
    assert fy == pytest.approx(K_RB * 3e-6 ** 1.5, rel=1e-12) and q == pytest.approx(fy)
    assert b.ball_set_force(0.0, -1.9e-6, -math.pi / 2, 27, K_RB, 4e-6) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("d, clearance", [((0.4e-6, -1.3e-6), 0.0), ((-2.1e-6, 3.4e-6), 1e-6), ((1e-7, 1e-8), 0.0)])
def test_jacobian_matches_finite_differences(d, clearance):
    phase = 0.123
    fx, fy, kxx, kxy, kyy, q = b.ball_set_force_stiffness(d[0], d[1], phase, 27, K_RB, clearance)
    assert (fx, fy, q) == b.ball_set_force(d[0], d[1], phase, 27, K_RB, clearance)
    h = 1e-12
    num = np.zeros((2, 2))
    for j in range(2):
        e = np.zeros(2)
        e[j] = h
        fp = np.array(b.ball_set_force(d[0] + e[0], d[1] + e[1], phase, 27, K_RB, clearance)[:2])
        fm = np.array(b.ball_set_force(d[0] - e[0], d[1] - e[1], phase, 27, K_RB, clearance)[:2])
        num[:, j] = -(fp - fm) / (2 * h)
    K = np.array([[kxx, kxy], [kxy, kyy]])
    assert np.allclose(K, num, rtol=1e-5, atol=1e-6 * np.abs(K).max())


def test_cage_speed_kinematics():
    g = D / DM
    assert b.cage_speed(100.0, 0.0, D, DM, 0.0) == pytest.approx(50.0 * (1 - g))
    assert b.cage_speed(100.0, 100.0, D, DM, 0.0) == pytest.approx(100.0)     # rigid-body rotation


# ---------------------------------------------------------------- static load and K_b (Table 3)

def test_static_equilibrium_and_euler_relation(brg):
    W = 157.0
    k = b.ball_set_stiffness_constant(brg)
    for phase in (b.SYMMETRIC_CAGE_ANGLE, 0.05):
        dx, dy = b.static_deflection(brg, W, phase)
        fx, fy, kxx, kxy, kyy, q = b.ball_set_force_stiffness(dx, dy, phase, 27, k, 0.0)
        assert fx == pytest.approx(0.0, abs=1e-9 * W) and fy == pytest.approx(W, rel=1e-10)
        # F is homogeneous of degree 1.5 in d at zero clearance: K d = -1.5 F (Euler)
        assert kxy * dx + kyy * dy == pytest.approx(-1.5 * fy, rel=1e-9)
    # Stribeck: Q_max ~ 4.37 W / Z for zero clearance
    dx, dy = b.static_deflection(brg, W)
    q = b.ball_set_force(dx, dy, b.SYMMETRIC_CAGE_ANGLE, 27, k, 0.0)[2]
    assert q == pytest.approx(4.37 * W / 27, rel=0.03)


def test_kb_reproduces_table3_within_3_percent(brg):
    m = load_machine()
    W = 0.5 * m.rotor.mass_kg * 9.81
    kb = b.linearised_radial_stiffness(brg, W)
    assert kb == pytest.approx(1.32e8, rel=0.03)


def test_static_deflection_rejects_bad_load(brg):
    with pytest.raises(ValueError, match="load_N"):
        b.static_deflection(brg, -1.0)


def test_bearing_kernels_compile_with_numba_and_agree():
    numba = pytest.importorskip("numba")
    args = (1e-7, -1e-6, 0.3, 27, K_RB, 1e-6)
    py = b.ball_set_state          # the one the kernel compiles; ball_set_force(_stiffness) are its parts
    assert numba.njit(py)(*args) == pytest.approx(py(*args), rel=1e-13)
    fx, fy, kxx, kxy, kyy, qmax, _, _ = py(*args)
    assert b.ball_set_force_stiffness(*args) == (fx, fy, kxx, kxy, kyy, qmax)
    assert b.ball_set_force(*args) == (fx, fy, qmax)
