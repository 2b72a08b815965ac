"""docs/outputs.md lists every column a run writes (and every key of summary.json)."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from campus_scenario.crowd import WALKER_COLUMNS
from observer.detection import TABLE_COLUMNS
from observer.rows import ESTIMATE_COLUMNS, UNCORRECTED_COLUMNS

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "outputs.md"


def _section(title: str) -> str:
    text = DOC.read_text()
    start = text.index(f"### `{title}`")
    end = text.find("\n### ", start + 1)
    return text[start:end if end > 0 else None]


def _documented(section: str) -> set[str]:
    return set(re.findall(r"`([a-z0-9_]+)`", section))


def test_the_declared_columns_are_documented():
    est = _documented(_section("estimates.csv"))
    assert set(ESTIMATE_COLUMNS) | set(UNCORRECTED_COLUMNS) <= est
    assert set(WALKER_COLUMNS) | {"pace_mps"} <= _documented(_section("walkers.csv"))
    assert set(TABLE_COLUMNS) <= _documented(_section("detection.txt"))


@pytest.mark.sumo
def test_every_column_of_a_run_and_every_summary_key_is_documented(tmp_path):
    out = tmp_path / "out"
    subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--duration", "120",
                    "--seed", "2", "--quiet", "--out", str(out)], check=True, cwd=ROOT)
    sections = {"estimates": "estimates.csv", "truth": "truth.csv", "tracks": "tracks.csv",
                "poses": "tracks.csv", "observations": "observations.csv",
                "profile": "profile.csv"}
    for name, title in sections.items():
        cols = pd.read_csv(out / f"{name}.csv", nrows=0).columns
        missing = set(cols) - _documented(_section(title))
        assert not missing, (name, missing)
    counters = pd.read_csv(out / "counters.csv", nrows=0).columns
    assert counters[0] == "link" and all(c.isdigit() for c in counters[1:])
    summary = json.loads((out / "summary.json").read_text())
    doc = _documented(_section("summary.json"))
    assert set(summary) - doc == set()
    assert set(summary["metrics"]["moving_observer"]) - doc == set()
