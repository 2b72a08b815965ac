"""Logs with huge gaps or epoch times: work and memory grow with rows, not with time span."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from observer.estimate import estimate_from_logs
from observer.synthetic import network_logs

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def logs(mini_net):
    return network_logs(np.random.default_rng(3), mini_net, duration_s=600.0,
                        rate_per_s=3.0 / 60.0)


def _gap(logs, gap_s, at_s=300.0):
    t, p = logs.tracks.copy(), logs.poses.copy()
    t.loc[t["time_s"] >= at_s, "time_s"] += gap_s
    p.loc[p["time_s"] >= at_s, "time_s"] += gap_s
    return t, p


def test_a_1e9_s_gap_gives_the_estimate_of_a_short_gap(mini_net, logs):
    short = estimate_from_logs(mini_net, *_gap(logs, 1e4))
    huge = estimate_from_logs(mini_net, *_gap(logs, 1e9))
    for col in ("count", "observations"):
        np.testing.assert_array_equal(huge.estimates[col], short.estimates[col])
    np.testing.assert_allclose(huge.estimates["exposure_s"], short.estimates["exposure_s"],
                               rtol=1e-6)
    assert any("gap(s)" in n for n in huge.notes)
    # the profile covers the two observed stretches only
    assert huge.profile["time_s"].nunique() == short.profile["time_s"].nunique()


@pytest.mark.parametrize(("scale", "offset"), [(1.0, 1.7e9), (1000.0, 1.7e12)])
def test_epoch_times_in_s_or_ms(mini_net, logs, scale, offset):
    t, p = logs.tracks.copy(), logs.poses.copy()
    for df in (t, p):
        df["time_s"] = df["time_s"] * scale + offset
    res = estimate_from_logs(mini_net, t, p)
    base = estimate_from_logs(mini_net, logs.tracks, logs.poses)
    if scale == 1.0:  # epoch seconds: the same estimate
        np.testing.assert_array_equal(res.estimates["count"], base.estimates["count"])
    else:  # milliseconds read as seconds: rows 100 "s" apart, all gaps; nothing blows up
        assert len(res.profile) <= len(base.profile) * 2000


@pytest.mark.skipif(shutil.which("/usr/bin/time") is None, reason="needs GNU time")
def test_peak_memory_of_estimate_with_a_1e9_s_gap(tmp_path, mini_net_path, logs):
    t, p = _gap(logs, 1e9)
    tp, pp = tmp_path / "tracks.csv", tmp_path / "poses.csv"
    t.to_csv(tp, index=False)
    p.to_csv(pp, index=False)
    out = tmp_path / "out"
    r = subprocess.run(["/usr/bin/time", "-v", sys.executable, "-m", "campus_scenario.cli",
                        "estimate", "--net", str(mini_net_path), "--tracks", str(tp), "--poses",
                        str(pp), "--out", str(out), "--quiet"],
                       capture_output=True, text=True, cwd=ROOT, check=False)
    assert r.returncode == 0, r.stderr
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1))
    assert rss_kb < 300 * 1024, rss_kb
    assert (out / "estimates.csv").is_file()
