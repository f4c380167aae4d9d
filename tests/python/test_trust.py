"""What every Python entry point promises, against the program and the formulas: the
standing assumptions are checked (a broken one raises InputError naming the field, never a
VALID certificate), a model with callables plans as the same model with formulas, and
documents given by a bare file name resolve against the current folder."""

import json

import numpy as np
import pytest

import yieldtrack as yt

# The paper's model (calibrated: k0 = 2.000380943667296 gives D* = 1), written out.
PAPER = {"age_max": 2.0, "mortality": "0.1", "birth_kernel": "2.000380943667296 * a * (2 - a)",
         "output_weight": "1", "dilution_bounds": [0.5, 1.5]}


def test_a_negative_dilution_min_is_refused_by_every_function(workdir):
    model = json.load(open("examples/paper/model.json"))
    model["dilution_bounds"] = [-0.5, 1.5]
    json.dump(model, open("examples/paper/model.json", "w"))
    scenario = "examples/paper/transition.json"
    calls = [lambda: yt.analyze("examples/paper/model.json"),
             lambda: yt.simulate(scenario),
             lambda: yt.certify(scenario),
             lambda: yt.plan("examples/planner/startup_margin.json")]
    for call in calls:
        with pytest.raises(yt.InputError, match="A2 fails"):
            call()


@pytest.mark.parametrize("profile", ["-0.054*a + exp(-1.30*a)", "exp(-a)"])
def test_certify_refuses_an_initial_profile_that_breaks_a3(workdir, profile):
    s = yt.Scenario.load("examples/paper/transition.json").to_dict()
    s["initial_profile"] = profile
    document = yt.Scenario.from_dict(s, base_dir="examples/paper")
    with pytest.raises(yt.InputError, match="A3 fails"):
        yt.certify(document)
    with pytest.raises(yt.InputError, match="A3 fails"):
        yt.simulate(document)


def test_a_callable_mortality_plans_as_its_formula(workdir):
    formula = {"model": PAPER, "kind": "transition", "horizon": 5.0, "from": 1.0, "to": 3.0,
               "knots": 16, "objective": {"type": "margin"}}
    callable_plan = json.loads(json.dumps(formula))
    callable_plan["model"]["mortality"] = lambda a: 0.1 + 0 * a
    f = yt.plan(formula).to_dict()
    c = yt.plan(callable_plan).to_dict()
    assert c["report"]["margin"] == pytest.approx(f["report"]["margin"], rel=1e-8)
    np.testing.assert_allclose(c["samples"]["y"], f["samples"]["y"], rtol=1e-7)


def test_a_bare_file_name_is_read_from_the_current_folder(workdir, monkeypatch):
    monkeypatch.chdir("examples/sweep")
    small = {"base": "../paper/transition.json",
             "vary": [{"path": "controller.gamma", "values": [1, 2]}]}
    json.dump(small, open("small.json", "w"))
    result = yt.sweep("small.json", workdir / "out")
    assert result.to_dict()["cases"] == 2
    assert yt.Scenario.load("../paper/transition.json").source == "../paper/transition.json"


def test_a_varied_constant_that_calibrate_solves_for_is_refused(workdir):
    sweep = {"base": "examples/paper/transition.json",
             "vary": [{"path": "model.constants.k0", "values": [1.9, 2.1]}]}
    with pytest.raises(yt.InputError, match="calibrate"):
        yt.sweep(sweep, workdir / "out")
