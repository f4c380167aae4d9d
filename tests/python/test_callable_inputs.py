"""Python callables where a formula of t is accepted: a formula reference's y (with or
without its derivative), a plan's harvest weight w(t) and demand d(t). Each gives the same
result as the same function written as a formula, to the tolerance stated per check."""

import math

import numpy as np
import pytest

import yieldtrack as yt

PERIOD = 2 * math.pi


def periodic(y, derivative=None):
    """y_ref(t) = 2 + 0.5 sin t (period 2 pi), in the validity class of the paper's model."""
    r = {"type": "formula", "y": y, "tail": "periodic", "tail_time": PERIOD}
    if derivative is not None:
        r["derivative"] = derivative
    return r


FORMULA = periodic("2 + 0.5 * sin(t)", "0.5 * cos(t)")
Y = lambda t: 2 + 0.5 * np.sin(t)
DY = lambda t: 0.5 * np.cos(t)


@pytest.mark.parametrize("derivative", [DY, None])
def test_reference_matches_the_closed_form(derivative):
    ref = yt.Reference.from_dict(periodic(Y, derivative))
    t = np.linspace(0, 3 * PERIOD, 2001)  # beyond the sampled period: wrapped
    np.testing.assert_allclose(ref.value(t), Y(t), rtol=1e-13)
    # the derivative of the interpolant (None) loses a few digits against a given one
    np.testing.assert_allclose(ref.derivative(t), DY(t), atol=1e-13 if derivative else 1e-10)
    assert ref.type == "formula"


def test_constant_after_tail_holds_the_end_value():
    ref = yt.Reference.from_dict({"type": "formula", "y": lambda t: 1 + t**2 / 8,
                                  "tail": "constant_after", "tail_time": 2})
    np.testing.assert_allclose(ref.value([1.0, 2.0, 5.0]), [1.125, 1.5, 1.5], rtol=1e-14)
    np.testing.assert_allclose(ref.derivative([1.0, 5.0]), [0.25, 0.0], atol=1e-11)


def scenario(reference):
    return {"model": "examples/paper/model.json",
            "initial_profile": {"formula": "exp(-1.3 * a)", "make_compatible": True},
            "reference": reference,
            "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5]},
            "simulation": {"horizon": 10, "output_step": 0.05}}


@pytest.mark.parametrize("derivative", [DY, None])
def test_callable_reference_gives_the_formula_closed_loop(workdir, derivative):
    f = yt.simulate(scenario(FORMULA))
    c = yt.simulate(scenario(periodic(Y, derivative)))
    np.testing.assert_array_equal(c.t, f.t)
    np.testing.assert_allclose(c.y_ref, f.y_ref, rtol=1e-13)
    np.testing.assert_allclose(c.y, f.y, rtol=1e-8)
    np.testing.assert_allclose(c.dilution, f.dilution, rtol=1e-8, atol=1e-9)
    assert c.validity.sup_ratio == pytest.approx(f.validity.sup_ratio, abs=1e-9)
    # the same supremum rate is computed, but only the formula's is certified
    assert c.certificate.rate_supremum == pytest.approx(f.certificate.rate_supremum, rel=1e-8)
    # The formula is proven in the class Y by interval branch and bound on its tree; the
    # callable has no enclosure, so it is only sampled: not proven, never VALID.
    assert f.validity.in_class and f.validity.proven and f.certificate.valid
    assert not c.validity.in_class and not c.validity.proven
    assert "no interval enclosure" in c.validity.reason
    assert not c.certificate.valid
    assert any(r.startswith("B2 not proven") for r in c.certificate.reasons)


# A bump 2e-6 wide between the 20000 samples of one period: y'/y reaches 3.3e5 there.
BUMP = "1 + 0.5*exp(-(10*sin(pi*(t-3.3)/10)/(pi*1e-6))^2)"


@pytest.mark.parametrize("tail", ["constant_after", "periodic"])
def test_a_bump_between_samples_is_not_in_class(workdir, tail):
    y = BUMP if tail == "periodic" else "1 + 0.5*exp(-((t-3.3)/1e-6)^2)"
    s = scenario({"type": "formula", "y": y, "tail": tail, "tail_time": 10})
    c = yt.certify(s)
    assert not c.certificate.valid
    assert not c.validity.in_class and c.validity.proven
    assert c.validity.sup_ratio > 3e5
    with pytest.raises(yt.InputError, match="not in the class Y"):
        yt.simulate(s)  # a proven violation stops the run (allow_invalid_reference runs it)


def test_unbounded_callable_reference_covers_the_horizon(workdir):
    ramp = {"type": "formula", "y": lambda t: 1 + 0.1 * t}  # tail unbounded, no tail_time
    c = yt.simulate(scenario(ramp))
    np.testing.assert_allclose(c.y_ref, 1 + 0.1 * c.t, rtol=1e-13)
    f = yt.simulate(scenario({"type": "ramp", "offset": 1, "slope": 0.1}))
    np.testing.assert_allclose(c.y, f.y, rtol=1e-8)


def test_callable_weight_gives_the_formula_plan(workdir):
    plan = yt.Plan.load("examples/planner/periodic_harvest.json").to_dict()
    f = yt.plan("examples/planner/periodic_harvest.json").to_dict()
    plan["objective"]["weight"] = lambda t: 1 + 0.8 * np.sin(2 * np.pi * t / 2)
    c = yt.plan(yt.Plan.from_dict(plan, base_dir="examples/planner")).to_dict()
    assert c["report"]["objective"] == pytest.approx(f["report"]["objective"], rel=1e-8)
    np.testing.assert_allclose(c["samples"]["y"], f["samples"]["y"], rtol=1e-7)


class Counted:
    """A vectorised function that counts its calls and the times it was given."""

    def __init__(self, f):
        self.f, self.calls, self.points = f, 0, 0

    def __call__(self, t):
        assert isinstance(t, np.ndarray)
        self.calls += 1
        self.points += t.size
        return self.f(t)


def test_callable_demand_gives_the_formula_plan(workdir):
    plan = yt.Plan.load("examples/planner/seasonal_demand.json").to_dict()
    f = yt.plan("examples/planner/seasonal_demand.json").to_dict()
    demand = Counted(lambda t: 2 + 0.6 * np.sin(2 * np.pi * t / 12) + 0.2 * np.cos(2 * np.pi * t / 4))
    plan["objective"]["demand"] = demand
    c = yt.plan(yt.Plan.from_dict(plan, base_dir="examples/planner")).to_dict()
    # sampled once when the plan was built (the callable given is the one called), not
    # once per quadrature point of the planner
    assert 1 <= demand.calls <= 4 and demand.points <= 300
    assert c["report"]["objective"] == pytest.approx(f["report"]["objective"], rel=1e-8)
    np.testing.assert_allclose(c["samples"]["y"], f["samples"]["y"], rtol=1e-7)


def test_bad_callable_time_functions(workdir):
    with pytest.raises(yt.InputError) as e:
        yt.Reference.from_dict({"type": "formula", "y": Y})  # unbounded, nothing to cover
    assert e.value.field == "reference.tail_time"
    with pytest.raises(yt.InputError) as e:
        yt.Reference.from_dict(periodic(Y, "0.5 * cos(t)"))  # a formula beside a callable
    assert e.value.field == "reference.derivative"
    with pytest.raises(yt.InputError) as e:
        yt.Reference.from_dict(periodic("2", DY))
    assert e.value.field == "reference.derivative"
    with pytest.raises(yt.InputError) as e:
        yt.Reference.from_dict(periodic(lambda t: np.sin(t)))  # y_ref must be > 0
    assert e.value.field == "reference.y"
    with pytest.raises(yt.InputError) as e:
        yt.Reference.from_dict(periodic(lambda t: 2 + t[:3]))  # not one value per time
    assert e.value.field == "reference.y"
    with pytest.raises(yt.InputError) as e:
        yt.simulate(scenario({"type": "constant", "value": lambda t: 1}))
    assert e.value.field == "reference.value"
    plan = yt.Plan.load("examples/planner/seasonal_demand.json").to_dict()
    plan["objective"]["demand"] = lambda t: np.sin(t)  # negative somewhere
    with pytest.raises(yt.InputError) as e:
        yt.Plan.from_dict(plan, base_dir="examples/planner")
    assert e.value.field == "objective.demand"
    plan = yt.Plan.load("examples/planner/periodic_harvest.json").to_dict()
    plan["objective"]["weight"] = lambda t: np.full_like(t, np.nan)
    with pytest.raises(yt.InputError) as e:
        yt.Plan.from_dict(plan, base_dir="examples/planner")
    assert e.value.field == "objective.weight"


def test_callable_weight_prices_a_periodic_pipelines_production(workdir):
    # The price w(t) of a periodic plan repeats with the period, so the revenue over the
    # simulation horizon (20, ten periods) is the formula's.
    plan = yt.Plan.load("examples/planner/periodic_harvest.json").to_dict()
    plan["objective"]["weight"] = lambda t: 1 + 0.8 * np.sin(np.pi * t)
    pipeline = yt.Pipeline.load("examples/pipeline/harvest_production.json").to_dict()
    pipeline["plan"] = yt.Plan.from_dict(plan, base_dir="examples/planner")
    c = yt.pipeline(yt.Pipeline.from_dict(pipeline, base_dir="examples/pipeline"), "c")
    f = yt.pipeline("examples/pipeline/harvest_production.json", "f")
    for key in ("planned", "achieved"):
        for value in ("revenue", "harvest"):
            assert c.production[0][key][value] == pytest.approx(
                f.production[0][key][value], rel=1e-8), (key, value)
    assert c.certificate.rate == pytest.approx(f.certificate.rate, rel=1e-9)
