"""The examples in examples/python run and print what docs/python.md quotes."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

import yieldtrack

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run_example(name, cwd):
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(yieldtrack.__file__).parents[1]))
    p = subprocess.run([sys.executable, str(EXAMPLES / name)], cwd=cwd, capture_output=True,
                       text=True, timeout=600, env=env)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def png(path):
    data = path.read_bytes()
    return data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000


def test_paper_startup(tmp_path):
    out = run_example("paper_startup.py", tmp_path)
    assert png(tmp_path / "paper_startup.png")
    assert "certificate: valid = True" in out
    # both plants settle on the planned reference (the exact plant to 1e-6 after t = 10)
    errors = [float(x) for x in re.findall(r"t >= 10 = (\S+),", out)]
    assert len(errors) == 2 and max(errors) < 1e-6


def test_design_study(tmp_path):
    out = run_example("design_study.py", tmp_path)
    assert png(tmp_path / "design_study.png")
    rows = [line.split() for line in out.splitlines() if re.match(r"\s*\d\.\d\d\s", line)]
    assert len(rows) == 4
    times = [float(r[2]) for r in rows]
    assert times == sorted(times, reverse=True)  # more births: a faster start-up is possible
    assert all(float(r[4]) < 1e-3 for r in rows)  # tracked on the plant with mu + 30 %


def test_numpy_model(tmp_path):
    out = run_example("numpy_model.py", tmp_path)
    d = dict(re.findall(r"(numpy|formula): D\* = (\S+),", out))
    assert float(d["numpy"]) == pytest.approx(float(d["formula"]), rel=1e-13)
    gap = float(re.search(r"max \|y_numpy / y_formula - 1\| = (\S+)", out).group(1))
    assert gap < 1e-9


def test_gain_sweep(tmp_path):
    out = run_example("gain_sweep.py", tmp_path)
    assert png(tmp_path / "gain_sweep.png")
    assert (tmp_path / "gain_sweep" / "cases.csv").exists()
    assert "by status {'ok': 25}" in out
    # the fitted decay of every case is the closed form min(|Re s1|, gamma, observer pole)
    # of the exactly linear loop, within 7 % (coincident poles add a factor t: slower fits)
    low, high = map(float, re.search(r"from (\S+) to (\S+),", out).groups())
    assert 0.93 < low <= high < 1.02
