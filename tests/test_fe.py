"""Finite-element rotor (rotordrop.fe): element closed forms, analytic beams, totals, gyroscopics,
published textbook frequencies, bad input, the paper's rotor and the modal reduction."""

import numpy as np
import pytest
import scipy.linalg as sla

from rotordrop.fe import (Disk, LinearBearing, Rotor, amb_bearings, modal_convergence,
                          modal_damping, modal_reduction, n_modes_for_cutoff, planar_frequencies,
                          shaft_element, shear_coefficient, textbook_rotor, timoshenko_matrices)
from rotordrop.params import Material, load_machine

STEEL = Material(E=208e9, nu=0.3, rho=7850.0)
XPLANE = [0, 3, 4, 7]          # x1, ty1, x2, ty2: the x-z plane, ty = +dx/dz
YPLANE = [1, 2, 5, 6]          # y1, tx1, y2, tx2: the y-z plane, tx = -dy/dz
FLIP = np.diag([1.0, -1.0, 1.0, -1.0])


def classical_beam(L, E, I, rho, A):
    """Euler-Bernoulli beam (w, dw/dz) per node: stiffness, consistent and rotary mass (textbooks)."""
    k = E * I / L**3 * np.array([[12, 6 * L, -12, 6 * L],
                                 [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                                 [-12, -6 * L, 12, -6 * L],
                                 [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    m = rho * A * L / 420 * np.array([[156, 22 * L, 54, -13 * L],
                                      [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                                      [54, 13 * L, 156, -22 * L],
                                      [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    mr = rho * I / (30 * L) * np.array([[36, 3 * L, -36, 3 * L],
                                        [3 * L, 4 * L**2, -3 * L, -L**2],
                                        [-36, -3 * L, 36, -3 * L],
                                        [3 * L, -L**2, -3 * L, 4 * L**2]])
    return k, m + mr


def section(do, di):
    return np.pi / 4 * (do**2 - di**2), np.pi / 64 * (do**4 - di**4)


# -- element ----------------------------------------------------------------------------------
def test_phi_zero_is_the_classical_beam_in_both_planes():
    L, do, di = 0.2, 0.05, 0.02
    A, I = section(do, di)
    M, K, G = timoshenko_matrices(L, A, I, 0.0, STEEL.E, STEEL.rho)
    k, m = classical_beam(L, STEEL.E, I, STEEL.rho, A)
    np.testing.assert_allclose(K[np.ix_(XPLANE, XPLANE)], k, rtol=1e-12)
    np.testing.assert_allclose(M[np.ix_(XPLANE, XPLANE)], m, rtol=1e-12)
    np.testing.assert_allclose(K[np.ix_(YPLANE, YPLANE)], FLIP @ k @ FLIP, rtol=1e-12)
    np.testing.assert_allclose(M[np.ix_(YPLANE, YPLANE)], FLIP @ m @ FLIP, rtol=1e-12)
    assert np.all(K[np.ix_(XPLANE, YPLANE)] == 0) and np.all(M[np.ix_(XPLANE, YPLANE)] == 0)


@pytest.mark.parametrize("L", [0.5, 2.0])
def test_slender_element_tends_to_euler_bernoulli_linearly_in_phi(L):
    do, di = 0.02, 0.01
    A, I = section(do, di)
    kappa = shear_coefficient(do, di, STEEL.nu)
    phi = 12 * STEEL.E * I / (kappa * STEEL.G * A * L**2)
    M, K, _ = shaft_element(L, do, di, STEEL)
    k, m = classical_beam(L, STEEL.E, I, STEEL.rho, A)
    errK = np.abs(K[np.ix_(XPLANE, XPLANE)] - k).max() / np.abs(k).max()
    errM = np.abs(M[np.ix_(XPLANE, XPLANE)] - m).max() / np.abs(m).max()
    assert phi < 1e-2
    assert errK < 3 * phi and errM < 3 * phi


def test_shear_coefficient_limits():
    nu = 0.3
    assert shear_coefficient(0.1, 0.0, nu) == pytest.approx(6 * (1 + nu) / (7 + 6 * nu))
    assert shear_coefficient(0.1, 0.1 * (1 - 1e-6), nu) == pytest.approx(2 * (1 + nu) / (4 + 3 * nu), rel=1e-5)


def test_element_symmetry_skew_and_definiteness():
    M, K, G = shaft_element(0.05, 0.06, 0.03, STEEL)
    np.testing.assert_allclose(M, M.T, atol=0)
    np.testing.assert_allclose(K, K.T, atol=0)
    np.testing.assert_allclose(G, -G.T, atol=0)
    assert np.linalg.eigvalsh(M).min() > 0
    ev = np.linalg.eigvalsh(K)
    assert ev.min() > -1e-9 * ev.max()
    assert np.sum(ev > 1e-9 * ev.max()) == 4          # 8 DOF - 4 rigid-body motions


def test_element_rigid_body_motions_store_no_strain_energy():
    L = 0.07
    M, K, _ = shaft_element(L, 0.06, 0.03, STEEL)
    tx = np.array([1, 0, 0, 0, 1, 0, 0, 0.0])
    ty = np.array([0, 1, 0, 0, 0, 1, 0, 0.0])
    rot_xz = np.array([0, 0, 0, 1, L, 0, 0, 1.0])     # x = z, ty = dx/dz = 1
    rot_yz = np.array([0, 0, -1, 0, 0, L, -1, 0.0])   # y = z, tx = -dy/dz = -1
    for r in (tx, ty, rot_xz, rot_yz):
        assert np.abs(K @ r).max() < 1e-9 * np.abs(K).max()
    assert tx @ M @ tx == pytest.approx(STEEL.rho * np.pi / 4 * (0.06**2 - 0.03**2) * L)


def test_gyroscopic_matrix_is_polar_rotary_inertia():
    # a spinning element's G couples the planes: G[x-plane, y-plane] built from the rotary mass,
    # with polar = 2 x diametral second moment; its skew form is G_xy = 2 * M_rot(x) @ FLIP
    L, do, di = 0.1, 0.05, 0.0
    A, I = section(do, di)
    _, _, G = timoshenko_matrices(L, A, I, 0.0, STEEL.E, STEEL.rho)
    mr = STEEL.rho * I / (30 * L) * np.array([[36, 3 * L, -36, 3 * L],
                                              [3 * L, 4 * L**2, -3 * L, -L**2],
                                              [-36, -3 * L, 36, -3 * L],
                                              [3 * L, -L**2, -3 * L, 4 * L**2]])
    Gxy = G[np.ix_(XPLANE, YPLANE)]
    # x-plane rows (x, ty) against y-plane columns (y, tx): |entries| = 2 * rotary mass
    np.testing.assert_allclose(np.abs(Gxy), 2 * np.abs(mr @ FLIP), rtol=1e-12)
    assert np.all(G[np.ix_(XPLANE, XPLANE)] == 0)


# -- analytic beams ---------------------------------------------------------------------------
def timoshenko_ss_frequencies(L, do, di, mat, n_modes):
    """Lower roots of the simply supported Timoshenko frequency equation (shear + rotary inertia)."""
    A, I = section(do, di)
    kG = shear_coefficient(do, di, mat.nu) * mat.G
    out = []
    for n in range(1, n_modes + 1):
        k = n * np.pi / L
        a = mat.rho**2 * I / kG
        b = -(mat.rho * A + mat.rho * I * k**2 * (1 + mat.E / kG))
        c = mat.E * I * k**4
        out.append(np.sqrt((-b - np.sqrt(b * b - 4 * a * c)) / (2 * a)))
    return np.array(out)


def _ss_frequencies(L, do, di, n_el, n_modes=4):
    r = Rotor([(L / n_el, do, di)] * n_el, STEEL)
    keep = sorted([4 * i for i in range(1, r.n_nodes - 1)] + [4 * i + 3 for i in range(r.n_nodes)])
    lam = sla.eigh(r.K[np.ix_(keep, keep)], r.M[np.ix_(keep, keep)], eigvals_only=True)
    return np.sqrt(lam[:n_modes])                      # x-plane, x = 0 at both ends


def test_simply_supported_shaft_matches_analytic_timoshenko():
    L, do, di = 0.5, 0.1, 0.05                         # stubby: shear and rotary inertia matter
    exact = timoshenko_ss_frequencies(L, do, di, STEEL, 4)
    e60 = _ss_frequencies(L, do, di, 60) / exact - 1
    e120 = _ss_frequencies(L, do, di, 120) / exact - 1
    assert np.abs(e120).max() < 5e-4
    np.testing.assert_allclose(e60 / e120, 4.0, rtol=0.05)   # converges as h^2 to the analytic roots
    A, I = section(do, di)
    euler = (np.arange(1, 5) * np.pi / L) ** 2 * np.sqrt(STEEL.E * I / (STEEL.rho * A))
    assert np.all(euler / exact - 1 > 0.02)           # the test can tell Timoshenko from Euler


# -- totals -----------------------------------------------------------------------------------
def test_mass_and_inertia_of_a_hollow_cylinder_and_a_disk():
    L, do, di, n = 0.8, 0.08, 0.03, 16
    disk = Disk(node=4, mass=5.0, Id=0.02, Ip=0.03)
    r = Rotor([(L / n, do, di)] * n, STEEL, disks=[disk])
    m_cyl = STEEL.rho * np.pi / 4 * (do**2 - di**2) * L
    ro2ri2 = (do**2 + di**2) / 4
    z_disk = 4 * L / n
    m = m_cyl + disk.mass
    zc = (m_cyl * L / 2 + disk.mass * z_disk) / m
    It = (m_cyl * (L**2 / 12 + ro2ri2 / 4) + m_cyl * (L / 2 - zc) ** 2
          + disk.Id + disk.mass * (z_disk - zc) ** 2)
    assert r.mass_kg == pytest.approx(m, rel=1e-12)
    assert r.center_of_mass_m == pytest.approx(zc, rel=1e-12)
    assert r.transverse_inertia_kg_m2 == pytest.approx(It, rel=1e-12)
    assert r.polar_inertia_kg_m2 == pytest.approx(m_cyl * ro2ri2 / 2 + disk.Ip, rel=1e-12)
    # the assembled mass matrix carries the same rigid-body kinetic energy
    t = np.zeros(r.n_dof); t[0::4] = 1.0
    rot = np.zeros(r.n_dof); rot[0::4] = r.node_z_m - zc; rot[3::4] = 1.0
    assert t @ r.M @ t == pytest.approx(m, rel=1e-12)
    assert rot @ r.M @ rot == pytest.approx(It, rel=1e-10)
    assert abs(t @ r.M @ rot) < 1e-10 * m * L
    assert np.abs(r.K @ t).max() < 1e-6 and np.abs(r.K @ rot).max() < 1e-6 * np.abs(r.K).max()


# -- gyroscopics and whirl --------------------------------------------------------------------
def test_rotor_gyroscopic_matrix_is_skew():
    r = textbook_rotor()
    np.testing.assert_allclose(r.G, -r.G.T, atol=0)
    assert np.abs(r.G).max() > 0


def test_forward_whirl_rises_and_backward_falls_with_speed():
    r = textbook_rotor()
    lo, hi = r.modes(100.0, n_modes=6), r.modes(4000 * np.pi / 30, n_modes=6)
    for j in (0, 2, 4):                                   # each pair: backward below forward
        assert lo.whirl[j:j + 2] == ("backward", "forward") == hi.whirl[j:j + 2]
        assert hi.frequencies_rad_s[j] < lo.frequencies_rad_s[j]
        assert hi.frequencies_rad_s[j + 1] > lo.frequencies_rad_s[j + 1]
    zero = r.natural_frequencies(4000 * np.pi / 30, gyroscopic=False)
    np.testing.assert_allclose(zero, r.natural_frequencies(0.0), rtol=1e-9)


def test_conical_mode_of_a_rigid_rotor_matches_the_gyroscopic_closed_form():
    # stiff short shaft on soft bearings: a rigid body; tilt: It w^2 -/+ Ip W w - k_theta = 0
    n, L = 8, 0.4
    k = 2e5
    light_stiff = Material(E=2e12, nu=0.3, rho=100.0)   # the shaft barely bends or weighs
    disk = Disk(node=4, mass=20.0, Id=0.15, Ip=0.3)
    r = Rotor([(L / n, 0.1, 0.0)] * n, light_stiff, disks=[disk],
              bearings=[LinearBearing(0, k, k), LinearBearing(n, k, k)])
    a = L / 2
    spin = 3000.0
    It, Ip, kt = r.transverse_inertia_kg_m2, r.polar_inertia_kg_m2, 2 * k * a**2
    fwd = (Ip * spin + np.sqrt((Ip * spin) ** 2 + 4 * It * kt)) / (2 * It)
    bwd = (-Ip * spin + np.sqrt((Ip * spin) ** 2 + 4 * It * kt)) / (2 * It)
    m = r.modes(spin, n_modes=4)
    tilt = [j for j in range(4) if abs(m.shapes[r.dof(0, "x"), j] + m.shapes[r.dof(n, "x"), j])
            < 0.1 * abs(m.shapes[r.dof(0, "x"), j])]   # ends move in anti-phase
    got = dict(zip([m.whirl[j] for j in tilt], m.frequencies_rad_s[tilt]))
    assert got["forward"] == pytest.approx(fwd, rel=1e-3)
    assert got["backward"] == pytest.approx(bwd, rel=1e-3)
    assert fwd > bwd * 1.5                             # the split is large, so the sign is tested


# -- a textbook rotor: Friswell et al. (2010) Example 5.9.1 ----------------------------------
def test_friswell_example_5_9_1_published_frequencies():
    # published in Friswell et al. (2010) Example 5.9.1 and reproduced by ROSS' test suite
    # (tests/test_rotor_assembly.py, petrobras/ross), 6 Timoshenko elements, rad/s
    r = textbook_rotor(6)
    np.testing.assert_allclose(r.natural_frequencies(0.0)[:6],
                               [86.66, 86.66, 274.31, 274.31, 716.78, 716.78], rtol=1e-3)
    m = r.modes(4000 * np.pi / 30, n_modes=6)
    np.testing.assert_allclose(m.frequencies_rad_s, [85.39, 87.80, 251.78, 294.71, 600.18, 827.08],
                               rtol=1e-3)
    assert m.whirl == ("backward", "forward") * 3


def test_textbook_rotor_converges_with_mesh():
    coarse = textbook_rotor(6).natural_frequencies(400.0)[:6]
    fine = textbook_rotor(48).natural_frequencies(400.0)[:6]
    finer = textbook_rotor(96).natural_frequencies(400.0)[:6]
    assert np.abs(fine / finer - 1).max() < 1e-4
    assert np.abs(coarse / finer - 1).max() < 5e-3


def test_campbell_shape_and_reduced_solver_agrees():
    r = textbook_rotor(24)
    speeds = [0.0, 500.0, 1500.0]
    full = r.campbell(speeds, n_modes=6)
    red = r.campbell(speeds, n_modes=6, n_basis=20)
    assert full.frequencies_rad_s.shape == (3, 6)
    np.testing.assert_allclose(red.frequencies_rad_s, full.frequencies_rad_s, rtol=1e-4)
    assert (red.whirl[1:] == full.whirl[1:]).all()


# -- bad input --------------------------------------------------------------------------------
@pytest.mark.parametrize("call, field", [
    (lambda: shaft_element(-0.1, 0.05, 0.0, STEEL), "length"),
    (lambda: shaft_element(0.1, 0.05, 0.05, STEEL), "inner_diameter"),
    (lambda: shaft_element(0.1, float("nan"), 0.0, STEEL), "outer_diameter"),
    (lambda: Rotor([(0.1, 0.05, 0.0), (-0.1, 0.05, 0.0)], STEEL), r"elements\[1\].length"),
    (lambda: Rotor([(0.1, 0.05, 0.06)], STEEL), r"elements\[0\].inner_diameter"),
    (lambda: Rotor([(0.1, float("nan"), 0.0)], STEEL), r"elements\[0\].outer_diameter"),
    (lambda: Rotor([(0.1, 0.05)], STEEL), r"elements\[0\]"),
    (lambda: Rotor([], STEEL), "elements"),
    (lambda: Rotor([(0.1, 0.05, 0.0)], STEEL, disks=[Disk(2, 1.0, 0.1, 0.1)]), r"disks\[0\].node"),
    (lambda: Rotor([(0.1, 0.05, 0.0)], STEEL, bearings=[LinearBearing(5, 1e6, 1e6)]), r"bearings\[0\].node"),
    (lambda: Rotor([(0.1, 0.05, 0.0)], "steel"), "material"),
    (lambda: Disk(0, -1.0, 0.1, 0.1), "mass"),
    (lambda: Disk(0, 1.0, float("nan"), 0.1), "Id"),
    (lambda: LinearBearing(0, 1e6, float("inf")), "kyy"),
    (lambda: LinearBearing(-1, 1e6, 1e6), "node"),
    (lambda: textbook_rotor().dof(3, "z"), "direction"),
    (lambda: textbook_rotor().dof(7, "x"), "node"),
    (lambda: textbook_rotor().natural_frequencies(float("nan")), "speed_rad_s"),
    (lambda: modal_reduction(textbook_rotor(), 0), "n_modes_per_plane"),
    (lambda: modal_damping(modal_reduction(textbook_rotor(), 2), -0.1), "zeta"),
])
def test_bad_input_names_the_field(call, field):
    with pytest.raises(ValueError, match=field):
        call()


def test_anisotropic_bearings_refuse_the_planar_basis():
    r = Rotor([(0.1, 0.05, 0.0)] * 4, STEEL, bearings=[LinearBearing(0, 1e6, 2e6), LinearBearing(4, 1e6, 2e6)])
    with pytest.raises(ValueError, match="anisotropic"):
        modal_reduction(r, 2)


# -- the paper's rotor ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def machine():
    return load_machine()


@pytest.fixture(scope="module")
def paper_rotor(machine):
    return Rotor.from_machine(machine)


def test_paper_rotor_mass_inertia_and_mesh(machine, paper_rotor):
    r = paper_rotor
    assert (r.n_nodes, r.n_dof) == (73, 292)
    assert r.node_z_m[-1] == pytest.approx(0.77287, rel=1e-12)
    assert r.mass_kg == pytest.approx(32.0, rel=5e-3)
    assert r.transverse_inertia_kg_m2 == pytest.approx(0.795, rel=1e-2)
    assert r.natural_frequencies(0.0)[:4].max() < 1e-3 * r.natural_frequencies(0.0)[4]  # free-free
    for node in machine.rotor.tdb_nodes:
        radii = {r.elements[e][1] / 2 for e in (node - 1, node)}
        assert 0.0299 in radii


def test_amb_bearings_give_the_stated_supports(machine, paper_rotor):
    bs = amb_bearings(machine)
    assert [b.node for b in bs] == [21, 60]
    ra = paper_rotor.with_bearings(bs)
    d = ra.K - paper_rotor.K
    assert d[ra.dof(21, "x"), ra.dof(21, "x")] == pytest.approx(machine.rotor.amb_stiffness_N_m)
    assert ra.C[ra.dof(60, "y"), ra.dof(60, "y")] == pytest.approx(machine.rotor.amb_damping_N_s_m)


# -- modal reduction --------------------------------------------------------------------------
def test_modal_basis_is_mass_orthonormal_and_diagonalises_k(paper_rotor):
    r = paper_rotor
    b = modal_reduction(r, 8)
    n = 8
    np.testing.assert_allclose(b.phi.T @ r.M @ b.phi, np.eye(2 * n), atol=1e-10)
    Kr = b.phi.T @ r.K @ b.phi
    assert np.abs(Kr - b.K).max() < 1e-9 * b.K.max()
    np.testing.assert_allclose(b.G, -b.G.T, atol=0)
    assert np.all(b.G[:n, :n] == 0) and np.all(b.G[n:, n:] == 0)
    assert np.abs(b.G[:n, n:]).max() > 0
    # y-plane columns are the x-plane modes with rotations negated (tx = -dy/dz)
    np.testing.assert_allclose(b.phi[1::4, n:], b.phi[0::4, :n], atol=0)
    np.testing.assert_allclose(b.phi[2::4, n:], -b.phi[3::4, :n], atol=0)
    assert np.all(b.phi[0::4, n:] == 0) and np.all(b.phi[1::4, :n] == 0)
    # rigid modes: exact translation, then rotation about the centre of mass
    assert b.n_rigid == 2 and np.all(b.omega_rad_s[:2] == 0)
    x, ty = b.phi[0::4, 0], b.phi[3::4, 0]
    assert np.ptp(x) < 1e-12 and np.all(ty == 0)
    x, ty = b.phi[0::4, 1], b.phi[3::4, 1]
    np.testing.assert_allclose(x, ty[0] * (r.node_z_m - r.center_of_mass_m), atol=1e-12)
    assert 1 / ty[0] ** 2 == pytest.approx(r.transverse_inertia_kg_m2, rel=1e-9)   # unit modal mass


def test_planar_frequencies_agree_with_the_state_space_solution(paper_rotor):
    planar = planar_frequencies(paper_rotor)[2:8]
    pairs = paper_rotor.natural_frequencies(0.0)[4:16:2]
    np.testing.assert_allclose(planar, pairs, rtol=1e-8)


def test_translation_rows_and_modal_damping(paper_rotor):
    b = modal_reduction(paper_rotor, 6)
    rx, ry = b.translation_rows(12)
    np.testing.assert_array_equal(rx, b.phi[paper_rotor.dof(12, "x")])
    np.testing.assert_array_equal(ry, b.phi[paper_rotor.dof(12, "y")])
    C = modal_damping(b, 0.005)
    c = np.diag(C)
    assert np.all(C == np.diag(c)) and np.all(c[[0, 1, 6, 7]] == 0)
    np.testing.assert_allclose(c[2:6], 2 * 0.005 * b.omega_rad_s[2:], rtol=1e-14)


def test_reduced_frequencies_are_upper_bounds_that_fall_with_n(machine, paper_rotor):
    # Rayleigh-Ritz on nested subspaces: never below the exact values, never rising with n
    ns = [3, 4, 6, 8, 12, 20]
    c = modal_convergence(paper_rotor, ns, machine.rotor.tdb_nodes, machine.bearing.stiffness_N_m,
                          n_frequencies=2)
    assert np.all(c.frequencies_hz >= c.reference_frequencies_hz * (1 - 1e-10))
    assert np.all(np.diff(c.frequencies_hz, axis=0) <= 1e-9 * c.frequencies_hz[0])
    assert c.frequency_error[-1].max() < 5e-3


def test_residual_vectors_make_point_loads_at_their_nodes_exact(machine, paper_rotor):
    nodes = machine.rotor.tdb_nodes
    b = modal_reduction(paper_rotor, 4, residual_nodes=nodes)
    assert b.n_modes_per_plane == 6
    np.testing.assert_allclose(b.phi.T @ paper_rotor.M @ b.phi, np.eye(12), atol=1e-10)
    assert np.abs(b.phi.T @ paper_rotor.K @ b.phi - b.K).max() < 1e-9 * b.K.max()
    assert np.all(np.diff(b.omega_rad_s) >= 0)
    # the elastic (non-rigid) static response to a force at a TDB node is exact
    k = machine.bearing.stiffness_N_m
    sup = paper_rotor.with_bearings([LinearBearing(n, k, k) for n in nodes])
    f = np.zeros(paper_rotor.n_dof); f[paper_rotor.dof(nodes[0], "y")] = 1.0
    full = np.linalg.solve(sup.K, f)
    Kr = b.K + sum(k * (np.outer(rx, rx) + np.outer(ry, ry)) for rx, ry in map(b.translation_rows, nodes))
    red = b.phi @ np.linalg.solve(Kr, b.phi.T @ f)
    np.testing.assert_allclose(red, full, atol=1e-9 * np.abs(full).max())
    c = modal_convergence(paper_rotor, [6], nodes, k, residual_nodes=nodes)
    c0 = modal_convergence(paper_rotor, [6], nodes, k)
    assert c.frequency_error.max() < 0.1 * c0.frequency_error.max()


def test_cutoff_rule_counts_modes(paper_rotor):
    f = planar_frequencies(paper_rotor) / (2 * np.pi)
    for cut in (100.0, 1000.0, 5000.0):
        assert n_modes_for_cutoff(paper_rotor, cut) == np.sum(f < cut)
    b = modal_reduction(paper_rotor)
    assert b.omega_rad_s[-1] / (2 * np.pi) < 5000.0 < f[b.n_modes_per_plane]
