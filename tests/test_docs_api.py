"""docs/api.md's examples, run as printed, in order, in one namespace (from the repository
root, as a reader would): the first blocks need no SUMO, the scenario one runs SUMO."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
API = ROOT / "docs" / "api.md"


def blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", API.read_text(), flags=re.S)


def _run(code: list[str], ns: dict) -> None:
    old = os.getcwd()
    os.chdir(ROOT)
    try:
        for block in code:
            exec(compile(block, str(API), "exec"), ns)
    finally:
        os.chdir(old)


def test_the_page_has_the_examples_it_promises():
    assert len(blocks()) == 6
    assert "run_scenario" in blocks()[-1]
    assert not any("run_scenario" in b for b in blocks()[:-1])


def test_the_examples_without_sumo_run_as_printed(capsys):
    _run(blocks()[:-1], {"__name__": "docs_api"})
    out = capsys.readouterr().out
    assert "27 nodes, 74 directed links" in out and "reliable links" in out


@pytest.mark.sumo
def test_the_scenario_example_runs_as_printed(capsys):
    _run(blocks(), {"__name__": "docs_api"})
    assert "estimates.csv" in capsys.readouterr().out
