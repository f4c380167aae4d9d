"""References and plants used directly, vectorised; checked against closed forms."""

import numpy as np
import pytest

import yieldtrack as yt


def test_ramp_log_derivative_closed_form():
    ref = yt.Reference.from_dict({"type": "ramp", "offset": 1.0, "slope": 0.5})
    t = np.linspace(0, 10, 101)
    np.testing.assert_allclose(ref.value(t), 1 + 0.5 * t, rtol=1e-15)
    np.testing.assert_allclose(ref.log_derivative(t), 0.5 / (1 + 0.5 * t), rtol=1e-14)
    assert isinstance(ref.value(2.0), float)
    assert ref.value(np.ones((2, 3))).shape == (2, 3)


def test_polynomial_transition_ends():
    ref = yt.Reference.from_dict({"type": "polynomial_transition", "from": 1, "to": 3,
                                  "duration": 5})
    assert ref.value(0.0) == pytest.approx(1.0, abs=1e-14)
    assert ref.value(5.0) == pytest.approx(3.0, abs=1e-14)
    assert ref.value(50.0) == pytest.approx(3.0, abs=1e-14)
    assert ref.derivative(np.array([0.0, 5.0])) == pytest.approx([0, 0], abs=1e-14)


@pytest.mark.parametrize("plant", ["characteristics", "galerkin"])
def test_equilibrium_profile_is_stationary(workdir, plant):
    # x0 = y0 x*: under D = D* nothing moves, so h(t) = e^{-D* t} <p, u[t]> = y0 for all t.
    s = yt.Scenario.from_dict({
        "model": "examples/paper/model.json", "initial_profile": {"equilibrium": 1.7},
        "reference": {"type": "constant", "value": 1.7},
        "simulation": {"horizon": 6, "pairs": 2, "basis": "modal"}})
    p = yt.Plant.from_scenario(s, plant)
    assert p.name == plant
    assert p.scaling_dilution == pytest.approx(1.0, abs=1e-9)  # calibrated D* = 1
    t = np.linspace(0, 6, 61)
    np.testing.assert_allclose(p.free_output(t), 1.7, rtol=1e-7)
    with pytest.raises(yt.InputError):
        p.free_output(7.0)


def test_simulation_series_are_read_only_views(workdir):
    r = yt.simulate("examples/paper/transition.json")
    assert not r.y.flags.writeable and not r.y.flags.owndata
    # (OE) with D factored out: y = exp(-(theta - D* t)) h(t); at t = 0, theta = 0.
    assert r.theta[0] == 0.0
    # the output follows the reference at the end of the transition
    assert abs(r.log_error[-1]) < 1e-3
