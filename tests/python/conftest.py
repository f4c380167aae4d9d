"""Shared helpers of the Python tests: the built program, the repository, a CLI runner.

ctest sets PYTHONPATH (the built package), YIELDTRACK_CLI and YIELDTRACK_SOURCE_DIR."""

import json
import os
import pathlib
import shutil
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("YIELDTRACK_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("YIELDTRACK_CLI", str(SOURCE_DIR / "build" / "yieldtrack"))


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A fresh folder holding a copy of examples/, made the current folder."""
    shutil.copytree(SOURCE_DIR / "examples", tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def run_cli(*args):
    """Runs the program; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args, output):
    """Runs the program, which must succeed, and loads the JSON it wrote to `output`."""
    code, out, err = run_cli(*args)
    assert code == 0, out + err
    with open(output) as f:
        return json.load(f)


def without_timing(document):
    """The document without wall-clock times ("seconds"), the one thing two runs may differ in."""
    if isinstance(document, dict):
        return {k: without_timing(v) for k, v in document.items() if k != "seconds"}
    if isinstance(document, list):
        return [without_timing(v) for v in document]
    return document
