"""sweep(): the same cases.csv and summary.json as `yieldtrack sweep` on the same spec,
every case seen by the callback (with the values and metrics of its row), a callback's
exception stopping the sweep cleanly, and bad options as InputErrors."""

import _thread
import csv
import json
import pathlib
import threading
import time

import pytest

import yieldtrack as yt

from conftest import run_cli

SPEC = {"base": "../paper/transition.json",
        "vary": [{"path": "controller.gamma", "values": [1, 2]},
                 {"path": "controller.observer_gains[0]", "values": [2, 4]}],
        "design": "grid", "certify": True}
GRID = [(g, l1) for g in (1, 2) for l1 in (2, 4)]  # the last parameter varies fastest


@pytest.fixture
def cli_sweep(workdir):
    """The spec written beside the examples and run by the command (1 thread)."""
    pathlib.Path("examples/sweep/small.json").write_text(json.dumps(SPEC))
    code, out, err = run_cli("sweep", "examples/sweep/small.json", "--out-dir", "cli",
                             "--quiet", "--no-figures")
    assert code == 0, out + err
    return pathlib.Path("cli")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_same_files_as_the_command_and_every_case_seen(cli_sweep):
    seen = []
    result = yt.sweep("examples/sweep/small.json", "py", threads=2, on_case=seen.append,
                      figures=False)
    assert pathlib.Path("py/cases.csv").read_bytes() == (cli_sweep / "cases.csv").read_bytes()
    assert result.to_dict() == json.loads((cli_sweep / "summary.json").read_text())
    assert result.cases == 4 and result.run == 4 and result.resumed == 0
    assert result.by_status.ok == 4
    assert sorted(pathlib.Path(f).name for f in result.files) == [
        "cases.csv", "summary.json", "summary.md"]
    assert sorted(c["case"] for c in seen) == [0, 1, 2, 3]
    table = {int(r["case"]): r for r in rows("py/cases.csv")}
    for c in seen:  # what the callback saw is what the file says
        gamma, l1 = GRID[c["case"]]
        assert c["values"] == {"controller.gamma": gamma, "controller.observer_gains[0]": l1}
        row = table[c["case"]]
        assert c["status"] == row["status"] == "ok"
        for name in ("settling_time_1_percent", "max_abs_log_error", "certificate.rate"):
            assert c["metrics"][name] == float(row[name])  # shortest text that reads back
        assert c["metrics"]["certificate.valid"] is True


def test_a_dict_spec_gives_the_same_cases(cli_sweep):
    spec = yt.Sweep.from_dict(SPEC, base_dir="examples/sweep")
    assert spec.to_dict() == SPEC
    progress = []
    yt.sweep(spec, "py", progress=progress.append, figures=False)
    assert pathlib.Path("py/cases.csv").read_bytes() == (cli_sweep / "cases.csv").read_bytes()
    assert progress[-1]["done"] == progress[-1]["total"] == 4


class Stop(Exception):
    pass


def test_an_exception_in_the_callback_stops_the_sweep_and_resume_completes_it(cli_sweep):
    seen = []

    def on_case(case):
        seen.append(case["case"])
        if len(seen) == 2:
            raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        yt.sweep("examples/sweep/small.json", "py", on_case=on_case, figures=False)
    assert not pathlib.Path("py/cases.csv").exists()  # nothing but the journal written
    result = yt.sweep("examples/sweep/small.json", "py", resume=True, figures=False)
    assert result.resumed >= 2 and result.resumed + result.run == 4
    assert pathlib.Path("py/cases.csv").read_bytes() == (cli_sweep / "cases.csv").read_bytes()


def test_ctrl_c_stops_a_sweep(workdir):
    # KeyboardInterrupt reaches a sweep that runs without Python callbacks: Ctrl-C is
    # sent once the sweep has opened its journal (it is running its 25 cases then)
    journal = pathlib.Path("out/journal.sqlite")

    def interrupt_when_running():
        while not journal.exists():
            time.sleep(0.001)
        _thread.interrupt_main()

    thread = threading.Thread(target=interrupt_when_running)
    thread.start()
    with pytest.raises(KeyboardInterrupt):
        yt.sweep("examples/sweep/gains.json", "out", figures=False)
    thread.join()
    assert not pathlib.Path("out/cases.csv").exists()  # stopped before the end


def test_bad_sweep_inputs(workdir):
    spec = dict(SPEC, base="examples/paper/transition.json")
    for kwargs, field in [({"threads": 0}, "threads"), ({"on_case": 3}, "on_case"),
                          ({"progress": "x"}, "progress")]:
        with pytest.raises(yt.InputError) as e:
            yt.sweep(spec, "out", **kwargs)
        assert e.value.field == field
    with pytest.raises(yt.InputError) as e:
        yt.sweep(dict(spec, samples="many"), "out")
    assert e.value.field == "samples"
    with pytest.raises(yt.InputError) as e:
        yt.sweep(dict(spec, vary=[{"path": "controller.nothing", "values": [1]}]), "out")
    assert e.value.field.startswith("vary[0]")
    with pytest.raises(yt.InputError) as e:
        yt.sweep(spec, ".")  # the inputs' folder
    assert e.value.field == "out_dir"
    base = json.loads(pathlib.Path("examples/paper/transition.json").read_text())
    base["model"] = json.loads(pathlib.Path("examples/paper/model.json").read_text())
    base["model"]["mortality"] = lambda a: 0 * a + 0.1
    del base["model"]["calibrate"]
    with pytest.raises(yt.InputError) as e:
        yt.Sweep.from_dict(dict(spec, base=base))
    assert e.value.field == "base.model.mortality"
    big = dict(spec, vary=[{"path": "controller.gamma", "range": [1, 2], "count": 400},
                           {"path": "controller.observer_gains[0]", "range": [2, 4], "count": 400}])
    with pytest.raises(yt.InputError) as e:
        yt.sweep(big, "out")
    assert e.value.field == "vary"
    assert not pathlib.Path("out").exists()
