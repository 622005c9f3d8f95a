"""What holds the step in whirl: the race spin's stick band, checked against its closed form."""
import numpy as np
import pytest

from rotordrop.drop import DropCase
from rotordrop.drop.model import build_model
from rotordrop.drop.simulate import integrate_history
from rotordrop.drop.stiffness import DOPRI5_STABILITY_RADIUS, step_limits, stick_band_rate


@pytest.fixture(scope="module")
def whirl_state():
    case = DropCase(integrator="lawson", mu_kinetic=0.3, t_end_s=0.12)
    model = build_model(case)
    t, y = integrate_history(case, model)[:2]
    i = int(np.searchsorted(t, 0.1))
    return model, t, y, i


def test_race_spin_rate_is_the_stick_band_of_the_friction_law(whirl_state):
    model, t, y, i = whirl_state
    lim = step_limits(model, t[i], y[i])
    # the Jacobian's diagonal (finite differences through the race equilibrium) is the closed form
    # R_i^2 F_n mu_s / (J_i v_reg) to a few per cent: the race offset's dependence on the spin is small
    for fd, closed, fn in zip(lim["race_spin_rate_fd"], lim["race_spin_rate_closed_form"], lim["contact_force_N"]):
        assert fn > 500.0 and closed > 5e4
        assert abs(fd / closed - 1.0) < 0.05


def test_in_whirl_the_race_spin_holds_the_lawson_step_at_its_stability_limit(whirl_state):
    model, t, y, i = whirl_state
    lim = step_limits(model, t[i], y[i])
    rate = max(lim["race_spin_rate_closed_form"])
    assert lim["step_limit_s"] == pytest.approx(DOPRI5_STABILITY_RADIUS / rate, rel=0.1)
    assert lim["step_limit_without_race_spin_s"] > 10 * lim["step_limit_s"]
    # and the adaptive steps sit at that limit (within a factor 2), not at the accuracy the rest needs
    h = np.median(np.diff(t[i - 50:i + 51]))
    assert 0.5 * lim["step_limit_s"] < h < 2.0 * lim["step_limit_s"]


def test_stick_band_rate_is_zero_without_contact_and_small_in_slip():
    p = build_model(DropCase(t_end_s=1e-3)).params
    assert stick_band_rate(p, 0.0, 0.0) == 0.0
    stick = stick_band_rate(p, 1e3, 0.0)
    slip = stick_band_rate(p, 1e3, 10 * p.slip_velocity_reg_m_s)    # past the band: the law's decay
    assert stick > 0 and abs(slip) < 1e-3 * stick
