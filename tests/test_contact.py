"""Shaft / inner-race contact (Eqs. 2-13): closed forms, continuity, friction direction, bad input."""
import dataclasses
import math

import pytest

from rotordrop import contact as c
from rotordrop.params import load_machine

E, L, RS, RI = 208e9, 0.013, 0.0299, 0.03
GAP = RI - RS
MUK, MUS, VREG = 0.1, 0.15, 0.05


def test_penetration_is_eq6():
    assert c.penetration(3e-5, -4e-5, 1e-4) == pytest.approx(5e-5 - 1e-4)
    assert c.penetration(0.0, -1.1e-4, 1e-4) == pytest.approx(1e-5, rel=1e-12)


def test_normal_force_zero_below_gap_and_continuous():
    for d in (-1e-4, -1e-9, 0.0):
        assert c.normal_force(d, E, L, GAP) == 0.0
    # near first touch Eq. 5 behaves as (pi/2) E L delta^1.5 / sqrt(2 g): continuous, no jump
    asym = 0.5 * math.pi * E * L / math.sqrt(2.0 * GAP)
    for d in (1e-12, 1e-10):
        assert c.normal_force(d, E, L, GAP) / d ** 1.5 == pytest.approx(asym, rel=1e-6)
    assert c.normal_force(1e-15, E, L, GAP) < 1e-9


def test_normal_force_large_penetration_limit():
    # delta >> g: sqrt(delta / (2 (g + delta))) -> 1/sqrt(2), a linear spring (pi / 2^1.5) E L delta
    d = 1e-2
    lin = math.pi / 2 ** 1.5 * E * L * d
    assert c.normal_force(d, E, L, 1e-9) == pytest.approx(lin, rel=1e-6)


@pytest.mark.parametrize("d", [1e-9, 3e-7, 2e-6, 5e-5])
def test_normal_force_derivative_matches_finite_difference(d):
    h = d * 1e-5
    fd = (c.normal_force(d + h, E, L, GAP) - c.normal_force(d - h, E, L, GAP)) / (2 * h)
    assert c.normal_force_derivative(d, E, L, GAP) == pytest.approx(fd, rel=1e-7)
    assert c.normal_force_derivative(-1e-6, E, L, GAP) == 0.0


def test_friction_law_states_and_regularisation():
    mu = lambda v: c.friction_coefficient(v, MUK, MUS, VREG)
    # odd
    for v in (1e-4, 0.03, 0.05, 0.2, 40.0):
        assert mu(-v) == -mu(v)
    assert mu(0.0) == 0.0
    # stick band: linear up to mu_s, reached at v_reg from both sides (continuity)
    assert mu(0.5 * VREG) == pytest.approx(0.5 * MUS)
    assert mu(VREG) == pytest.approx(MUS)
    assert mu(VREG * (1 + 1e-12)) == pytest.approx(MUS, rel=1e-9)
    # kinetic states: -> +-mu_k with the sign of the slip, never above mu_s
    assert mu(60.0) == pytest.approx(MUK, rel=1e-12)
    assert mu(-60.0) == pytest.approx(-MUK, rel=1e-12)
    assert max(abs(mu(v / 100.0)) for v in range(-1000, 1001)) <= MUS + 1e-15


def test_slip_velocity_includes_translation_and_rolling():
    # race rolling without slip on the shaft: equal surface speeds
    assert c.slip_velocity(0.0, -1.0, 0.0, 0.0, 1000.0, 1000.0 * RS / RI, RS, RI) == pytest.approx(0.0, abs=1e-12)
    # contact at the bottom (n = -y): t = (1, 0); shaft sliding along +x relative to the race
    assert c.slip_velocity(0.0, -1.0, 0.7, 0.3, 0.0, 0.0, RS, RI) == pytest.approx(0.7)
    # normal velocity does not slip
    assert c.slip_velocity(0.0, -1.0, 0.0, 5.0, 0.0, 0.0, RS, RI) == 0.0


QUADRANTS = [math.radians(a) for a in (20.0, 110.0, 200.0, 290.0, 0.0, 90.0, 180.0, 270.0)]


@pytest.mark.parametrize("psi", QUADRANTS)
@pytest.mark.parametrize("omega_s, omega_r, vt", [(1885.0, 0.0, 0.0), (0.0, 500.0, 0.0), (0.0, 0.0, -0.3),
                                                   (10.0, 10.0 * RS / RI, 0.01)])
def test_friction_opposes_slip_in_every_quadrant(psi, omega_s, omega_r, vt):
    r = GAP + 3e-6
    nx, ny = math.cos(psi), math.sin(psi)
    tx, ty = -ny, nx
    vx, vy = vt * tx + 0.2 * nx, vt * ty + 0.2 * ny        # a tangential and a normal part
    fx, fy, fn, ft, vs = c.contact_force(r * nx, r * ny, vx, vy, omega_s, omega_r, RS, RI,
                                         E, L, MUK, MUS, VREG)
    assert fn == pytest.approx(c.normal_force(3e-6, E, L, GAP), rel=1e-9)
    assert vs == pytest.approx(c.slip_velocity(nx, ny, vx, vy, omega_s, omega_r, RS, RI), rel=1e-12, abs=1e-15)
    # normal part pushes the shaft back to the race centre; tangential part opposes the slip
    assert fx * nx + fy * ny == pytest.approx(-fn, rel=1e-12)
    f_t = fx * tx + fy * ty
    assert f_t * vs < 0.0
    assert abs(f_t) == pytest.approx(abs(c.friction_coefficient(vs, MUK, MUS, VREG)) * fn, rel=1e-12)
    # the paper's Eqs. 2-3 with F_n = -fn, F_t = -ft and psi from Eq. 4 (four-quadrant)
    p = math.atan2(r * ny, r * nx)
    assert fx == pytest.approx(-fn * math.cos(p) + ft * math.sin(p), rel=1e-12, abs=1e-9)
    assert fy == pytest.approx(-fn * math.sin(p) - ft * math.cos(p), rel=1e-12, abs=1e-9)


def test_contact_force_zero_in_gap_and_continuous_across_it():
    args = (0.1, 0.0, 1000.0, 0.0, RS, RI, E, L, MUK, MUS, VREG)
    inside = c.contact_force(0.0, -(GAP - 1e-9), *args)
    assert inside[:4] == (0.0, 0.0, 0.0, 0.0)
    just = c.contact_force(0.0, -(GAP + 1e-12), *args)
    assert math.hypot(just[0], just[1]) < 1e-6
    assert c.contact_force(0.0, 0.0, *args) == (0.0, 0.0, 0.0, 0.0, 0.0)


def test_check_contact_and_params_reject_negative_friction():
    with pytest.raises(ValueError, match=r"mu_kinetic = -0.1 .*\[0, 2\]"):
        c.check_contact(E, L, GAP, -0.1, 0.15, VREG)
    with pytest.raises(ValueError, match=r"mu_static = 0.05"):
        c.check_contact(E, L, GAP, 0.1, 0.05, VREG)
    with pytest.raises(ValueError, match=r"v_reg = 0.0"):
        c.friction_curve([0.1], 0.1, 0.15, 0.0)
    cp = load_machine().contact
    with pytest.raises(ValueError, match=r"ContactParams.mu_kinetic = -0.2"):
        dataclasses.replace(cp, mu_kinetic=-0.2)
    with pytest.raises(ValueError, match=r"ContactParams.mu_static = -0.2"):
        dataclasses.replace(cp, mu_kinetic=0.0, mu_static=-0.2)


def test_kernels_compile_with_numba_and_agree():
    numba = pytest.importorskip("numba")
    cases = {
        "penetration": (1e-5, -1.02e-4, GAP),
        "normal_force": (2e-6, E, L, GAP),
        "normal_force_derivative": (2e-6, E, L, GAP),
        "friction_coefficient": (0.07, MUK, MUS, VREG),
        "slip_velocity": (0.6, -0.8, 0.1, 0.2, 1000.0, 10.0, RS, RI),
    }   # contact_force composes these in Python (one copy of each law); the kernel compiles the laws
    for name, args in cases.items():
        py = getattr(c, name)
        jit = numba.njit(py)
        assert jit(*args) == pytest.approx(py(*args), rel=1e-13), name


def test_hertz_line_comparison_round_trip():
    args = (E, 0.3, L, RS, RI)
    for f in (10.0, 1e3, 3e4):
        d, b = c.hertz_line_penetration(f, *args)
        assert b < RS and c.hertz_line_contact_force(d, *args) == pytest.approx(f, rel=1e-9)
    assert c.hertz_line_contact_force(-1e-6, *args) == 0.0
    with pytest.raises(ValueError, match="race_radius"):
        c.hertz_line_penetration(1.0, E, 0.3, L, RI, RS)
