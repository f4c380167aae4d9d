"""Every function that takes a model accepts it written as numpy callables and gives the
result of the same model written as formulas (the callables are sampled into Chebyshev
interpolants, the formulas are parsed: two ways to the same functions). Where a proof
needs an enclosure (A1, A3), a callable's result says what is not proven instead.
A planned reference may stand inline in a scenario, as the dict plan() returns."""

import json

import numpy as np
import pytest

import yieldtrack as yt

K0 = 2.000380943667296  # the paper's calibrated k0 (D* = 1 with mu = 0.1)
FORMULAS = {"age_max": 2.0, "mortality": "0.1 + 0.05 * a^2", "birth_kernel": f"{K0} * a * (2 - a)",
            "output_weight": "1 + 0.5 * sin(a)", "dilution_bounds": [0.5, 1.5]}


def callables():
    return dict(FORMULAS, mortality=lambda a: 0.1 + 0.05 * a**2,
                birth_kernel=lambda a: K0 * a * (2 - a), output_weight=lambda a: 1 + 0.5 * np.sin(a))


def transition(model, x0="exp(-1.3 * a)"):
    return {"model": model, "initial_profile": {"formula": x0, "make_compatible": True},
            "reference": {"type": "polynomial_transition", "from": 1, "to": 2, "duration": 4},
            "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5]},
            "simulation": {"horizon": 8, "output_step": 0.05}}


def test_certify_computes_the_formula_terms_and_says_a1_is_not_proven():
    f = yt.certify(transition(FORMULAS)).to_dict()["certificate"]
    c = yt.certify(transition(callables(), lambda a: np.exp(-1.3 * a))).to_dict()["certificate"]
    for term in ("internal", "observer", "reference"):
        assert c["terms"][term] == pytest.approx(f["terms"][term], rel=1e-8), term
    assert c["rate_supremum"] == pytest.approx(f["rate_supremum"], rel=1e-8)
    assert c["model"]["equilibrium_dilution"] == pytest.approx(
        f["model"]["equilibrium_dilution"], rel=1e-12)
    assert f["valid"] and f["rate"] > 0
    assert not c["valid"] and c["rate"] == 0
    assert any(r.startswith("A1 not proven") for r in c["reasons"])
    assert any(r.startswith("A3 not proven") for r in c["reasons"])  # x0 is a callable too


def test_a_callable_initial_profile_alone_is_not_proven_positive():
    c = yt.certify(transition(FORMULAS, lambda a: np.exp(-1.3 * a))).to_dict()["certificate"]
    assert not c["valid"]
    assert [r.split(":")[0] for r in c["reasons"]] == ["A3 not proven"]


@pytest.mark.parametrize("objective", ["guaranteed", "simulated"])
def test_tune_evaluates_the_formula_terms_and_finds_no_proven_gains(objective):
    f = yt.tune(transition(FORMULAS), objective=objective, max_evaluations=8).to_dict()["tuning"]
    c = yt.tune(transition(callables()), objective=objective, max_evaluations=8).to_dict()["tuning"]
    assert c["initial"]["rate_supremum"] == pytest.approx(f["initial"]["rate_supremum"], rel=1e-8)
    assert f["initial"]["valid"] and f["tuned"]["valid"]
    # every candidate's certificate rests on A1, unproven for callables: none is valid
    assert not c["initial"]["valid"] and not c["tuned"]["valid"]
    assert c["tuned"]["rate"] == 0


def plan_request(model):
    return {"model": model, "kind": "transition", "horizon": 5.0, "from": 1.0, "to": 3.0,
            "knots": 16, "objective": {"type": "margin"}}


def test_plan_with_a_callable_model_is_the_formula_plan():
    f = yt.plan(plan_request(FORMULAS)).to_dict()
    c = yt.plan(plan_request(callables())).to_dict()
    assert c["report"]["margin"] == pytest.approx(f["report"]["margin"], rel=1e-8)
    np.testing.assert_allclose(c["samples"]["y"], f["samples"]["y"], rtol=1e-7)
    np.testing.assert_allclose(c["samples"]["dilution"], f["samples"]["dilution"], rtol=1e-7)


def pipeline_document(model, x0="exp(-1.3*a)"):
    plan = {"model": model, "kind": "transition", "from": 1, "to": 3, "knots": 16,
            "objective": {"type": "min_time"}, "margin": 0.05}
    return {"plan": plan, "initial_profile": x0, "project_initial_profile": True,
            "controller": {"gamma": 2, "l1": 4, "l2": 8, "observer_initial": [0, 0.5]},
            "simulation": {"horizon": 12, "output_step": 0.02}, "plants": ["characteristics"]}


def test_pipeline_with_callables_plans_and_tracks_as_the_formulas(tmp_path):
    f = yt.pipeline(pipeline_document(FORMULAS), tmp_path / "f").to_dict()
    c = yt.pipeline(pipeline_document(callables(), lambda a: np.exp(-1.3 * a)),
                    tmp_path / "c").to_dict()
    assert c["plan"]["horizon"] == pytest.approx(f["plan"]["horizon"], rel=1e-6)
    fp, cp = f["plants"][0], c["plants"][0]
    assert cp["max_abs_log_error"] == pytest.approx(fp["max_abs_log_error"], rel=1e-6)
    assert cp["settling_time"] == pytest.approx(fp["settling_time"], abs=0.021)  # one step
    assert f["certificate"]["valid"] and not c["certificate"]["valid"]
    assert c["certificate"]["terms"]["reference"] == pytest.approx(
        f["certificate"]["terms"]["reference"], rel=1e-6)


def test_a_plant_from_a_callable_model_has_the_formula_free_output():
    t = np.linspace(0, 8, 33)
    f = yt.Plant.from_scenario(yt.Scenario.from_dict(transition(FORMULAS))).free_output(t)
    c = yt.Plant.from_scenario(yt.Scenario.from_dict(transition(callables()))).free_output(t)
    np.testing.assert_allclose(c, f, rtol=1e-9)


def test_a_sweep_refuses_callables_naming_the_field(workdir):
    sweep = {"base": transition(callables()),
             "vary": [{"path": "controller.gamma", "values": [1, 2]}]}
    with pytest.raises(yt.InputError) as e:
        yt.sweep(sweep, workdir / "out")
    assert "mortality" in e.value.field


def test_a_planned_reference_inline_is_the_file_reference(workdir):
    planned = yt.plan("examples/planner/startup_margin.json").to_dict()
    with open("planned.json", "w") as f:
        json.dump(planned, f)
    scenario = yt.Scenario.load("examples/paper/transition.json").to_dict()
    scenario["reference"] = {"type": "file", "path": "../../planned.json"}
    from_file = yt.simulate(yt.Scenario.from_dict(scenario, base_dir="examples/paper"))
    scenario["reference"] = planned
    inline = yt.simulate(yt.Scenario.from_dict(scenario, base_dir="examples/paper"))
    np.testing.assert_array_equal(inline.y, from_file.y)
    # and the reference is the planned one: its samples, written by plan()
    ref = yt.Reference.from_dict(planned)
    np.testing.assert_allclose(ref.value(np.array(planned["samples"]["t"])),
                               planned["samples"]["y"], rtol=1e-14)
    assert inline.certificate.valid == from_file.certificate.valid


def test_an_inline_planned_reference_with_a_bad_key_names_its_path(workdir):
    planned = yt.plan("examples/planner/startup_margin.json").to_dict()
    planned["degree"] = 1
    scenario = yt.Scenario.load("examples/paper/transition.json").to_dict()
    scenario["reference"] = planned
    with pytest.raises(yt.InputError) as e:
        yt.Scenario.from_dict(scenario, base_dir="examples/paper")
    assert e.value.field == "reference.degree"
