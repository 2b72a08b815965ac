"""Fusion runs corrected for detection: perception.detection, detection.txt, the ROC's file."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.config import PerceptionConfig
from campus_scenario.experiments.roc import write_detection

DEFAULT_TOML = Path(__file__).resolve().parents[2] / "campus_scenario" / "scenarios" / \
    "default.toml"


def test_default_is_no_correction() -> None:
    assert PerceptionConfig().detection is None
    assert PerceptionConfig(detection=[214, 237]).detection.p == 214 / 237
    binned = PerceptionConfig(detection={"min_length_m": [0.0, 5.0], "hits": [3, 200],
                                         "total": [10, 210]}).detection
    assert binned.binned and (binned.hits, binned.total) == (203, 220)


def test_shipped_fusion_calibration_is_binned() -> None:
    """realistic_fusion.toml carries the binned calibration its comment derives."""
    from campus_scenario.config import load_scenario

    toml = DEFAULT_TOML.with_name("realistic_fusion.toml")
    det = load_scenario(toml)[0].perception.detection
    assert det.binned and det.text == "1639/1729" and len(det.edges_m) == 5


@pytest.mark.sumo
def test_fusion_run_with_detection(tmp_path: Path) -> None:
    """perception.detection: the moving observer's rates are the uncorrected ones / p; the
    uncorrected columns equal a run without it; the run measures its own HITS/TOTAL."""
    text = DEFAULT_TOML.read_text(encoding="utf-8")
    plain = tmp_path / "plain.toml"
    plain.write_text(text.replace('mode = "oracle"', 'mode = "fusion"'), encoding="utf-8")
    det = tmp_path / "det.toml"
    det.write_text(text.replace('mode = "oracle"', 'mode = "fusion"\ndetection = "9/10"'),
                   encoding="utf-8")
    outs = {}
    for name, toml in (("plain", plain), ("det", det)):
        outs[name] = tmp_path / name
        assert main(["run", str(toml), "--duration", "120", "--seed", "3", "--out",
                     str(outs[name]), "--quiet"]) == 0
    a = pd.read_csv(outs["plain"] / "estimates.csv")
    b = pd.read_csv(outs["det"] / "estimates.csv")
    assert "uncorrected_rate_per_min" not in a.columns
    mo = b["method"] == "moving_observer"
    for col in ("rate_per_min", "lower_per_min", "upper_per_min"):
        pd.testing.assert_series_equal(b.loc[mo, f"uncorrected_{col}"], a.loc[mo, col],
                                       check_names=False)
        pd.testing.assert_series_equal(b.loc[~mo, col], a.loc[~mo, col])
    seen = mo & (b["exposure_s"] > 0)
    assert seen.any()
    np.testing.assert_allclose(b.loc[seen, "rate_per_min"], a.loc[seen, "rate_per_min"] / 0.9,
                               rtol=2e-8)
    sa = json.loads((outs["plain"] / "summary.json").read_text())
    sb = json.loads((outs["det"] / "summary.json").read_text())
    assert sa["detection"]["applied"] is None
    applied = sb["detection"]["applied"]
    assert (applied["hits"], applied["total"]) == (9, 10)
    assert applied["uncorrected_metrics"] == sa["metrics"]["moving_observer"]
    ra = sa["metrics"]["moving_observer"]["pooled_ratio_to_truth"]
    assert sb["metrics"]["moving_observer"]["pooled_ratio_to_truth"] == pytest.approx(ra / 0.9)
    for s, out in ((sa, outs["plain"]), (sb, outs["det"])):
        m = s["detection"]["measured"]
        assert (out / "detection.txt").read_text() == f"{m['hits']}/{m['total']}\n"
        assert 0 < m["hits"] <= m["total"]
        table = pd.read_csv(out / "detection.csv")  # every bin, summing to detection.txt
        assert list(table.columns) == ["min_length_m", "hits", "total"]
        assert table["min_length_m"].tolist() == [0.0, 2.5, 5.0, 7.5, 10.0]
        assert (table["hits"].sum(), table["total"].sum()) == (m["hits"], m["total"])
        assert [b["hits"] for b in m["bins"]] == table["hits"].tolist()
    assert sa["detection"]["measured"] == sb["detection"]["measured"]


@pytest.mark.sumo
def test_oracle_run_has_no_detection_file(tmp_path: Path) -> None:
    """No calibration under the oracle: no detection.txt, no summary key (its bytes as before)."""
    out = tmp_path / "o"
    assert main(["run", "--duration", "60", "--seed", "2", "--out", str(out), "--quiet"]) == 0
    assert not (out / "detection.txt").exists()
    assert "detection" not in json.loads((out / "summary.json").read_text())


def test_roc_detection_file(tmp_path: Path) -> None:
    """Pooled over runs: HITS = sum of hit rate x GT set size, TOTAL = sum of GT set sizes."""
    rows = []
    for run, (hr, n, th) in enumerate([(0.9, 240, 20.0), (0.8, 250, 30.0)]):
        for method, f in (("df", 1.0), ("mlf", 0.5)):
            rows.append({"setting": "yaw2deg", "method": method, "run": f"r{run}",
                         "hit_rate_at_1_5": round(hr * f * n) / n, "n_truth": n,
                         "threshold_at_1_5": th, "threshold": 1.0})
    df = pd.DataFrame(rows + rows)  # every run has several ROC rows
    got = write_detection(df, tmp_path / "detection.txt")
    assert got == {"yaw2deg df": "416/490", "yaw2deg mlf": "208/490"}
    lines = (tmp_path / "detection.txt").read_text().splitlines()
    assert lines[-2:] == ["yaw2deg df 416/490 25.0", "yaw2deg mlf 208/490 25.0"]
