"""The uncertainty box outside certify: simulate() runs and certifies the box's plants as
`verify-tracking` and `certify` do (the same numbers to the last digit written), and a
sweep whose base has a box certifies each case over it as `certify` does on that case."""

import csv
import json
import pathlib

import pytest

import yieldtrack as yt

from conftest import cli_json, run_cli

BOX = {"constants": {"mu": [0.09, 0.11]}}  # the paper's model has mu = 0.1


def boxed_transition(path, **changes):
    """The paper's start-up with the box over mu and x0 on each plant's equilibrium."""
    scenario = json.load(open("examples/paper/transition.json"))
    scenario["initial_profile"] = {"equilibrium": 1.0}
    scenario["simulation"]["horizon"] = 12
    scenario["uncertainty"] = BOX
    for key, value in changes.items():
        scenario[key] = value
    pathlib.Path(path).write_text(json.dumps(scenario))
    return path


def check_worst_figures(robust):
    """The summary figures are those of the plants listed (max, min, counts)."""
    each = robust["each"]
    assert robust["plants"] == len(each)
    assert robust["worst_final_error"] == max(p["final_error"] for p in each)
    assert robust["harvest"] == [min(p["harvest"] for p in each),
                                 max(p["harvest"] for p in each)]
    assert robust["in_class"] == sum(p["in_class"] for p in each)
    assert robust["never_settled"] == sum(p["settling_time"] is None for p in each)


def test_simulate_over_the_fit_box_of_the_design_loop_equals_the_cli(workdir):
    # The design loop's files (docs/design_loop.md): the fit's box, the robust start-up.
    loop = "examples/design_loop/"
    code, out, err = run_cli("fit", "examples/fit/fit.json", "--output", loop + "fit_result.json",
                             "--model-out", loop + "fitted_model.json")
    assert code == 0, out + err
    code, out, err = run_cli("plan-reference", loop + "plan_startup.json", "--output",
                             loop + "startup.json")
    assert code == 0, out + err
    scenario = loop + "certify_startup.json"
    cli = cli_json("verify-tracking", scenario, "--samples", "2", "--seed", "3", "--output",
                   "r.json", output="r.json")
    certified = cli_json("certify", scenario, "--samples", "2", "--seed", "3", "--output",
                         "c.json", output="c.json")
    result = yt.simulate(scenario, samples=2, seed=3)
    assert result.to_dict() == cli
    assert isinstance(result.robust, dict) and result.robust == cli["robust"]
    assert result.robust_certificate == certified["robust"]
    robust = cli["robust"]
    assert robust["plants"] == 4 + 2  # k0 and m1: 4 vertices, 2 interior plants
    check_worst_figures(robust)
    assert robust["in_class"] == 6  # the start-up was planned for the whole box
    # The nominal run is the file's without the box (the model as given).
    assert result.metrics.to_dict() == cli["metrics"]
    assert "robust" not in yt.simulate(yt.Scenario.load(loop + "verify_outside.json")).to_dict()


def test_simulate_runs_the_box_on_the_plant_chosen_as_the_cli_does(workdir):
    path = boxed_transition("examples/paper/boxed.json")
    cli = cli_json("verify-tracking", path, "--plant", "upwind", "--samples", "1", "--output",
                   "u.json", output="u.json")
    result = yt.simulate(path, plant="upwind", samples=1)
    assert result.to_dict() == cli
    check_worst_figures(result.robust)
    exact = yt.simulate(path, samples=1)
    # Another plant, other numbers: the box's plants ran on the upwind plant too.
    assert exact.robust["each"][0]["harvest"] != result.robust["each"][0]["harvest"]
    # The seed draws the interior plant (after the 2 vertices mu = 0.09, 0.11).
    other = yt.simulate(path, samples=1, seed=2).robust["each"]
    assert [p["at"]["mu"] for p in other[:2]] == [0.09, 0.11]
    assert other[2]["at"] != exact.robust["each"][2]["at"]
    with pytest.raises(yt.InputError) as error:
        yt.simulate(path, samples=-1)
    assert error.value.field == "samples"


def rows(path):
    with open(path, newline="") as f:
        return {int(r["case"]): r for r in csv.DictReader(f)}


def test_a_swept_case_is_certified_over_the_box_as_certify_does(workdir):
    base = boxed_transition("examples/paper/boxed.json")
    # The plants' analyses are shared by the cases of one reference, their validity is not
    # shared across references: every case must still be what certify gives.
    grid = [(gamma, duration) for gamma in (0.5, 4) for duration in (5, 8)]
    spec = {"base": "../paper/boxed.json",
            "vary": [{"path": "controller.gamma", "values": [0.5, 4]},
                     {"path": "reference.duration", "values": [5, 8]}],
            "box_sample": {"samples": 1}}
    pathlib.Path("examples/sweep/boxed.json").write_text(json.dumps(spec))
    code, out, err = run_cli("sweep", "examples/sweep/boxed.json", "--out-dir", "cli",
                             "--no-figures")
    assert code == 0, out + err
    seen = {}
    result = yt.sweep("examples/sweep/boxed.json", "py", threads=2, figures=False,
                      on_case=lambda c: seen.setdefault(c["case"], c["metrics"]))
    assert pathlib.Path("py/cases.csv").read_bytes() == pathlib.Path("cli/cases.csv").read_bytes()
    table = rows("cli/cases.csv")
    assert [table[case]["status"] for case in range(4)] == ["ok"] * 4
    certified = 0
    for case, (gamma, duration) in enumerate(grid):
        scenario = json.load(open(base))
        scenario["controller"]["gamma"] = gamma
        scenario["reference"]["duration"] = duration
        pathlib.Path(f"examples/paper/case{case}.json").write_text(json.dumps(scenario))
        robust = cli_json("certify", f"examples/paper/case{case}.json", "--samples", "1",
                          "--output", f"c{case}.json", output=f"c{case}.json")["robust"]
        metrics = seen[case]
        assert metrics["robust_certified"] == robust["certified"]
        assert metrics["robust_plants"] == robust["plants"] == 3
        assert metrics["robust_worst_rate"] == robust["worst_rate"]
        assert float(table[case]["robust_worst_rate"]) == robust["worst_rate"]
        certified += robust["certified"] == robust["plants"]
    # The case's values reached the certificates: the cases' rates differ.
    assert len({seen[case]["robust_worst_rate"] for case in range(4)}) > 2
    assert result.to_dict()["certified_over_box"] == certified
    assert f"certified on every sampled plant of the box in {certified} of 4 cases" in out
    summary = pathlib.Path("cli/summary.md").read_text()
    assert f"Certified on every sampled plant of the box in {certified} of 4 cases" in summary


def test_a_sweep_varying_a_constant_of_the_box_is_refused(workdir):
    boxed_transition("examples/paper/boxed.json")
    spec = {"base": "../paper/boxed.json",
            "vary": [{"path": "model.constants.mu", "values": [0.1, 0.105]}]}
    pathlib.Path("examples/sweep/boxed.json").write_text(json.dumps(spec))
    with pytest.raises(yt.InputError) as error:
        yt.sweep("examples/sweep/boxed.json", "py")
    assert error.value.field == "vary[0].path"
    assert "the constant mu of the base's uncertainty box" in str(error.value)
    code, out, err = run_cli("sweep", "examples/sweep/boxed.json", "--out-dir", "cli")
    assert code == 2 and "vary[0].path = model.constants.mu" in err
    assert not pathlib.Path("cli/summary.json").exists()
