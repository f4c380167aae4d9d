"""fit() and design_experiment(): the documents the command-line program writes for the same
input, numpy arrays for the data, residuals and bands, a fitted Model that plans, inline data
with NaN where nothing was measured, errors naming the row and column."""

import math

import numpy as np
import pytest

import yieldtrack as yt

from conftest import cli_json


def test_fit_equals_the_cli_and_gives_arrays_and_a_model(workdir):
    cli = cli_json("fit", "examples/fit/fit.json", "--output", "r.json", output="r.json")
    result = yt.fit("examples/fit/fit.json")
    assert result.to_dict() == cli
    log = result.experiments[0]
    assert isinstance(log["residuals"], np.ndarray) and log["residuals"].shape == (51,)
    assert math.isnan(log["residuals"][0])  # nothing measured at the first row
    assert list(log["band_low"]) == cli["experiments"][0]["curve"]["low"]
    assert np.all(log["band_low"] <= log["curve_y"]) and np.all(log["curve_y"] <= log["band_high"])
    assert isinstance(result.fitted_model, yt.Model)
    assert result.fitted_model.to_dict()["constants"]["k0"] == result.estimates.k0.value
    planned = yt.plan({"model": result.fitted_model.to_dict(), "kind": "transition", "from": 0.4,
                       "to": 1.0, "knots": 16, "degree": 5, "objective": {"type": "min_time"},
                       "margin": 0.05})
    assert planned.to_dict()["report"]["margin"] == pytest.approx(0.05, rel=1e-4)  # usable


def test_fit_takes_numpy_data_with_nan_as_missing(workdir):
    first = yt.fit("examples/fit/fit.json")
    log = first.experiments[0]
    spec = {"model": "examples/fit/model.json", "initial_profile": "c * exp(-3*a)",
            "data": {"t": log["t"], "D": log["D"], "y": np.array(log["y"])},
            "estimate": {"k0": {"initial": 5.0, "bounds": [1.0, 20.0]},
                         "m1": {"initial": 0.5, "bounds": [0.0, 1.0]},
                         "c": {"initial": 1.0, "bounds": [0.1, 10.0]}},
            "profiles": False}
    again = yt.fit(spec)
    assert again.samples == 50
    assert again.estimates.k0.value == pytest.approx(first.estimates.k0.value, rel=1e-9)


def test_fit_errors_name_the_entry(workdir):
    spec = {"model": "examples/fit/model.json", "initial_profile": "c",
            "data": {"t": [0, 1, 0.5], "D": [1, 1, 1], "y": [1, 1.1, 1.2]},
            "estimate": {"c": {"initial": 1, "bounds": [0.1, 10]}}}
    with pytest.raises(yt.InputError) as error:
        yt.fit(spec)
    assert error.value.field == "data.t[2]"


def test_design_equals_the_cli(workdir):
    cli = cli_json("design-experiment", "examples/fit/design.json", "--output", "plan.csv",
                   "--json", "d.json", output="d.json")
    design = yt.design_experiment("examples/fit/design.json")
    assert design.to_dict() == cli
    assert list(design.times) == cli["times"]
    assert design.plan_measure.sum() == 12
    with open("plan.csv") as f:
        assert f.read() == design.plan_csv
