"""A model written as numpy functions gives the same D*, spectrum and closed loop as the
same model written as formulas; each callable is sampled a few times, vectorised."""

import numpy as np
import pytest

import yieldtrack as yt

K0 = 2.0  # the paper's k0 (D* = 1 when mu = 0.1: the calibration of examples/paper/model.json)


def formula_model(age_mortality=False):
    mu = "0.1 + 0.2 * a^2" if age_mortality else "0.1"
    return {"age_max": 2.0, "mortality": mu, "birth_kernel": f"{K0} * a * (2 - a)",
            "output_weight": "1 + 0.5 * sin(a)", "dilution_bounds": [0.5, 1.8]}


class Counted:
    """A vectorised function that counts its calls and the ages it was given."""

    def __init__(self, f):
        self.f, self.calls, self.points = f, 0, 0

    def __call__(self, a):
        assert isinstance(a, np.ndarray)
        self.calls += 1
        self.points += a.size
        return self.f(a)


def callable_model(age_mortality=False):
    mu = (lambda a: 0.1 + 0.2 * a**2) if age_mortality else (lambda a: np.full_like(a, 0.1))
    return {"age_max": 2.0, "mortality": Counted(mu),
            "birth_kernel": Counted(lambda a: K0 * a * (2 - a)),
            "output_weight": Counted(lambda a: 1 + 0.5 * np.sin(a)),
            "dilution_bounds": [0.5, 1.8]}


@pytest.mark.parametrize("age_mortality", [False, True])
def test_same_equilibrium_and_spectrum(age_mortality):
    f = yt.analyze(formula_model(age_mortality))
    d = callable_model(age_mortality)
    c = yt.analyze(d)
    assert c.equilibrium_dilution == pytest.approx(f.equilibrium_dilution, rel=1e-12)
    assert len(c.spectrum) == len(f.spectrum)
    np.testing.assert_allclose(c.spectrum, f.spectrum, atol=1e-9)
    assert c.assumptions.B3.sigma_max == pytest.approx(f.assumptions.B3.sigma_max, rel=1e-8)
    for name in ("mortality", "birth_kernel", "output_weight"):
        assert d[name].calls <= 6, name      # sampled once per degree tried, not per point
        assert d[name].points <= 600, name


def scenario(model, x0):
    return {"model": model, "initial_profile": x0,
            "reference": {"type": "polynomial_transition", "from": 1, "to": 2, "duration": 4},
            "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5]},
            "simulation": {"horizon": 8, "output_step": 0.05}}


@pytest.mark.parametrize("plant", ["characteristics", "galerkin"])
def test_same_closed_loop(plant):
    x0 = {"formula": "exp(-1.3 * a)", "make_compatible": True}
    f = yt.simulate(scenario(formula_model(True), x0), plant=plant)
    c = yt.simulate(scenario(callable_model(True),
                             {"formula": lambda a: np.exp(-1.3 * a), "make_compatible": True}),
                    plant=plant)
    np.testing.assert_array_equal(c.t, f.t)
    np.testing.assert_allclose(c.y, f.y, rtol=1e-8)
    np.testing.assert_allclose(c.dilution, f.dilution, rtol=1e-8, atol=1e-10)
    # Formulas are proven to satisfy A1 by interval arithmetic; callables can
    # only be sampled, so their certificate is not valid and says why.
    assert f.certificate.valid
    assert not c.certificate.valid
    assert any(r.startswith("A1 not proven") and "callable" in r for r in c.certificate.reasons)


def test_callable_initial_profile_in_analyze():
    f = yt.analyze(formula_model(), "exp(-a)", make_compatible=True)
    c = yt.analyze(callable_model(), lambda a: np.exp(-a), make_compatible=True)
    assert c.projection == pytest.approx(f.projection, rel=1e-11)


def test_a_kink_is_resolved_by_panels():
    # k(a) = k0 * max(0, 1 - |a - 1|): a kink at a = 1 (panels split there).
    f = dict(formula_model(), birth_kernel=f"{2 * K0} * max(0, 1 - abs(a - 1))")
    c = dict(formula_model(), birth_kernel=lambda a: 2 * K0 * np.maximum(0, 1 - np.abs(a - 1)))
    assert yt.analyze(c).equilibrium_dilution == pytest.approx(
        yt.analyze(f).equilibrium_dilution, rel=1e-10)


def test_bad_callables_raise_input_error():
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(dict(formula_model(), mortality=lambda a: np.full_like(a, np.nan)))
    assert e.value.field == "mortality"
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(dict(formula_model(), output_weight=lambda a: "x"))
    assert e.value.field == "output_weight"
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(dict(formula_model(), output_weight=lambda a: a[:3]))
    assert e.value.field == "output_weight"
    with pytest.raises(ZeroDivisionError):  # the callable's own exception comes through
        yt.Model.from_dict(dict(formula_model(), mortality=lambda a: 1 / 0))
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(dict(formula_model(), birth_kernel=lambda a: a,
                                calibrate={"constant": "k0", "equilibrium_dilution": 1}))
    assert e.value.field == "calibrate"
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(dict(formula_model(), dilution_bounds=lambda a: a))
    assert e.value.field == "dilution_bounds"


def test_scalar_returning_callable_is_broadcast():
    c = dict(formula_model(), mortality=lambda a: 0.1)
    assert yt.analyze(c).equilibrium_dilution == pytest.approx(
        yt.analyze(formula_model()).equilibrium_dilution, rel=1e-12)
