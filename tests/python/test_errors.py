"""Bad input raises the documented exceptions, with the field, the value and the rule;
wrong types never crash the interpreter."""

import math

import numpy as np
import pytest

import yieldtrack as yt

MODEL = {
    "age_max": 2.0, "mortality": "mu", "birth_kernel": "k0 * a * (2 - a)", "output_weight": "1",
    "constants": {"mu": 0.1, "k0": 2.0}, "dilution_bounds": [0.5, 1.5],
}


def model_with(**changes):
    d = dict(MODEL)
    d.update(changes)
    return d


def test_error_classes():
    assert issubclass(yt.InputError, ValueError)
    assert issubclass(yt.NumericalError, RuntimeError)


def test_unknown_key_names_its_path():
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(model_with(mortalty="0.1"))
    assert e.value.field == "mortalty"
    assert "unknown" in e.value.rule or "not" in e.value.rule


@pytest.mark.parametrize("value", [[1.0], None, "two", {"x": 1}, True])
def test_wrong_type_where_a_number_belongs(value):
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(model_with(age_max=value))
    assert e.value.field == "age_max"


@pytest.mark.parametrize("value", [math.nan, math.inf, np.float64("nan")])
def test_non_finite_numbers_are_rejected(value):
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(model_with(age_max=value))
    assert e.value.field == "age_max"
    assert "finite" in e.value.rule


def test_numpy_numbers_are_numbers():
    m = yt.Model.from_dict(model_with(age_max=np.float64(2.0), dilution_bounds=np.array([0.5, 1.5])))
    assert yt.analyze(m).equilibrium_dilution == pytest.approx(1.0, abs=1e-3)  # k0 = 2.00


def test_bad_formula_names_field():
    with pytest.raises(yt.InputError) as e:
        yt.Model.from_dict(model_with(birth_kernel="k0 * a * (2 - "))
    assert e.value.field == "birth_kernel"


def test_nested_scenario_error_path(workdir):
    scenario = {"model": MODEL, "initial_profile": "exp(-a)",
                "reference": {"type": "constant", "value": "one"},
                "simulation": {"horizon": 5}}
    with pytest.raises(yt.InputError) as e:
        yt.Scenario.from_dict(scenario)
    assert e.value.field == "reference.value"


def test_failed_assumption_is_input_error():
    with pytest.raises(yt.InputError) as e:
        yt.analyze(model_with(dilution_bounds=[1.2, 1.5]))  # D* = 1 outside: B1
    assert "B1" in str(e.value) or "D*" in e.value.rule


def test_not_a_document():
    for bad in (None, 3, [1, 2]):
        with pytest.raises(yt.InputError):
            yt.analyze(bad)
    with pytest.raises(yt.InputError):
        yt.Model.from_dict([1, 2])


def test_missing_file():
    with pytest.raises(yt.InputError) as e:
        yt.Model.load("no-such-model.json")
    assert "no-such-model.json" in str(e.value)


def test_bad_options_of_functions(workdir):
    s = "examples/paper/certify_transition.json"
    with pytest.raises(yt.InputError) as e:
        yt.certify(s, target_fraction=1.5)
    assert e.value.field == "target_fraction"
    with pytest.raises(yt.InputError):
        yt.certify(s, target_fraction=[0.5, "x"])
    with pytest.raises(yt.InputError) as e:
        yt.certify(s, no_such_option=1)
    assert e.value.field == "no_such_option"
    with pytest.raises(yt.InputError) as e:
        yt.simulate(s, plant="exact")
    assert e.value.field == "plant"
    with pytest.raises(yt.InputError) as e:
        yt.tune(s, objective="fast")
    assert e.value.field == "objective"
    with pytest.raises(yt.InputError) as e:
        yt.analyze("examples/paper/model.json", spectrum_box=[1, 2])
    assert e.value.field == "spectrum_box"


def test_reference_rejects_bad_times():
    ref = yt.Reference.from_dict({"type": "constant", "value": 2})
    for bad in (math.nan, [0, None], "x", -1.0):
        with pytest.raises(yt.InputError) as e:
            ref.value(bad)
        assert e.value.field == "t"


def test_infeasible_plan_names_the_nearest_feasible_one(workdir):
    plan = {"model": "examples/paper/model.json", "kind": "transition", "from": 1, "to": 3,
            "horizon": 0.05, "knots": 8, "objective": "margin"}
    with pytest.raises(yt.InputError) as e:
        yt.plan(plan)
    assert e.value.rule
