"""Every function gives the document the command-line program writes for the same input:
the same keys and the same numbers to the last digit written."""

import json

import yieldtrack as yt

from conftest import cli_json, without_timing


def test_analyze_equals_analyze_model(workdir):
    model = "examples/paper/model.json"
    cli = cli_json("analyze-model", model, "--initial-profile", "exp(-a)", "--make-compatible",
                   "--output", "analysis.json", output="analysis.json")
    result = yt.analyze(model, "exp(-a)", make_compatible=True)
    assert result.to_dict() == cli
    assert result.equilibrium_dilution == cli["equilibrium_dilution"]
    assert result.assumptions.A3.ok


def test_simulate_equals_verify_tracking(workdir):
    scenario = "examples/paper/transition.json"
    cli = cli_json("verify-tracking", scenario, "--output", "r.json", output="r.json")
    result = yt.simulate(scenario)
    assert result.to_dict() == cli
    assert list(result.y) == cli["series"]["y"]  # the numpy view holds the same numbers
    assert result.metrics.settling_time_1_percent == cli["metrics"]["settling_time_1_percent"]


def test_simulate_galerkin_compare_equals_cli(workdir):
    scenario = "examples/paper/transition.json"
    cli = cli_json("verify-tracking", scenario, "--plant", "galerkin", "--compare", "--output",
                   "g.json", output="g.json")
    result = yt.simulate(scenario, plant="galerkin", compare=True)
    assert result.to_dict() == cli
    assert list(result.residual) == cli["galerkin"]["residual"]


def test_a_scenario_carries_its_analysis_and_every_call_equals_cli(workdir):
    # The first call analyses the scenario (per plant); the later ones reuse it and must
    # still give, to the last digit, what the program computes from scratch.
    path = "examples/paper/transition.json"
    exact = cli_json("verify-tracking", path, "--output", "e.json", output="e.json")
    galerkin = cli_json("verify-tracking", path, "--plant", "galerkin", "--output", "g.json",
                        output="g.json")
    scenario = yt.Scenario.load(path)
    for expected, plant in ((exact, None), (galerkin, "galerkin"), (exact, None),
                            (galerkin, "galerkin"), (exact, "characteristics")):
        assert yt.simulate(scenario, plant=plant).to_dict() == expected
    assert exact["series"]["y"] != galerkin["series"]["y"]


def test_simulate_upwind_equals_cli(workdir):
    scenario = yt.Scenario.load("examples/paper/transition.json")
    cli = cli_json("verify-tracking", "examples/paper/transition.json", "--plant", "upwind",
                   "--output", "u.json", output="u.json")
    assert yt.simulate(scenario, plant="upwind").to_dict() == cli


def test_certify_equals_cli(workdir):
    scenario = "examples/paper/certify_transition.json"
    cli = cli_json("certify", scenario, "--target-fraction", "0.75", "--output", "c.json",
                   output="c.json")
    result = yt.certify(scenario, target_fraction=0.75)
    assert result.to_dict() == cli
    assert result.certificate.rate == cli["certificate"]["rate"]


def test_certify_over_a_box_equals_cli(workdir):
    scenario = json.load(open("examples/paper/certify_transition.json"))
    scenario["uncertainty"] = {"constants": {"mu": [0.09, 0.11]}}
    with open("examples/paper/certify_box.json", "w") as f:
        json.dump(scenario, f)
    cli = cli_json("certify", "examples/paper/certify_box.json", "--samples", "3", "--output",
                   "c.json", output="c.json")
    result = yt.certify("examples/paper/certify_box.json", samples=3)
    assert result.to_dict() == cli
    robust = cli["robust"]
    assert robust["plants"] == 5 and robust["proven"]  # the rate proven for the whole box
    assert 0 < robust["proof"]["rate"] <= robust["worst_rate"]
    # Without the proof, as --proof-boxes 0: the same sample, nothing proven.
    cli = cli_json("certify", "examples/paper/certify_box.json", "--samples", "3",
                   "--proof-boxes", "0", "--output", "c0.json", output="c0.json")
    sampled = yt.certify("examples/paper/certify_box.json", samples=3, proof_boxes=0)
    assert sampled.to_dict() == cli
    assert not cli["robust"]["proven"] and "proof" not in cli["robust"]
    assert cli["robust"]["each"] == robust["each"]
    assert robust["worst_rate"] == min(p["rate"] for p in robust["each"])


def test_tune_equals_cli(workdir):
    scenario = "examples/paper/certify_transition.json"
    cli = cli_json("tune", scenario, "--max-evaluations", "21", "--quiet", "--output", "t.json",
                   output="t.json")
    lines = []
    result = yt.tune(scenario, max_evaluations=21, progress=lines.append)
    assert result.to_dict() == cli
    assert lines, "the progress callback was called"


def test_plan_equals_plan_reference(workdir):
    plan = "examples/planner/startup_min_time.json"
    cli = cli_json("plan-reference", plan, "--samples", "51", "--output", "ref.json",
                   output="ref.json")
    result = yt.plan(plan, samples=51)
    assert without_timing(result.to_dict()) == without_timing(cli)
    t = result.samples.t
    assert list(result.reference.value(t)) == result.samples.y


def test_robust_plan_equals_plan_reference(workdir):
    plan = "examples/planner/startup_robust.json"
    cli = cli_json("plan-reference", plan, "--samples", "51", "--output", "ref.json",
                   output="ref.json")
    result = yt.plan(plan, samples=51)
    assert without_timing(result.to_dict()) == without_timing(cli)
    report = result.to_dict()["report"]
    assert report["uncertainty"]["constants"] == {"k0": [2.9, 3.1], "m1": [0.45, 0.55]}
    lo, hi = report["equilibrium_interval"]
    assert lo < hi
    assert report["robust"].startswith("robust class Y proven for the box k0")


def test_pipeline_equals_cli(workdir):
    spec = "examples/pipeline/paper_startup.json"
    cli = cli_json("pipeline", spec, "--quiet", "--out-dir", "cli", output="cli/summary.json")
    result = yt.pipeline(spec, "py")
    assert without_timing(result.to_dict()) == without_timing(cli)
    assert set(result.runs) == {"galerkin", "characteristics"}
    for name in ("result.json", "certificate.json"):
        assert (workdir / "py" / name).read_text() == (workdir / "cli" / name).read_text()
