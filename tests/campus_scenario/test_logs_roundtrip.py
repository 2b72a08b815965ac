"""The run's tracks and poses in memory are what its tracks.csv and poses.csv hold, so the
run estimates from memory what ``campus-mod estimate`` estimates from the files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario.config import load_scenario, replace
from campus_scenario.scenario_pipeline import estimator_config, run_pipeline
from observer.estimate import estimate_from_logs
from observer.io import reads_back_unchanged, write_csv
from observer.logs import read_table


def read_back(df: pd.DataFrame, tmp_path: Path) -> pd.DataFrame:
    return read_table(write_csv(df, tmp_path / "t.csv", float_format=None))


def strings(*values: str) -> pd.Series:
    return pd.Series(list(values), dtype="str")


#: frames whose file reads back as a different frame, and the guard says so
CHANGED = {
    "leading-zero id": pd.DataFrame({"t": [1.0, 2.0], "id": strings("007", "010")}),
    "numeric id": pd.DataFrame({"t": [1.0, 2.0], "id": strings("1", "2")}),
    "boolean id": pd.DataFrame({"t": [1.0], "id": strings("True")}),
    "missing-value id": pd.DataFrame({"t": [1.0, 2.0], "id": strings("NA", "b")}),
    "empty id": pd.DataFrame({"t": [1.0, 2.0], "id": strings("", "b")}),
    "object strings": pd.DataFrame({"t": [1.0], "id": pd.Series(["a"], dtype=object)}),
    "float32": pd.DataFrame({"t": np.array([0.1], dtype=np.float32)}),
    "int32": pd.DataFrame({"t": np.array([1], dtype=np.int32)}),
    "no rows": pd.DataFrame({"t": np.array([], dtype=float)}),
    "index": pd.DataFrame({"t": [1.0, 2.0]}, index=[5, 6]),
    "duplicate labels": pd.DataFrame([[1.0, 2.0]], columns=["t", "t"]),
}


#: frames that happen to read back unchanged, but the guard does not vouch for: "007" beside
#: "a" stays a string only while a chunk of rows the parser reads holds both
UNVOUCHED = {
    "leading zero beside a name": pd.DataFrame({"t": [1.0, 2.0], "id": strings("007", "a")}),
    "missing string": pd.DataFrame({"t": [1.0, 2.0],
                                    "id": strings("a", "b").where([True, False])}),
    "bool": pd.DataFrame({"t": [True, False]}),
}


def test_guard_is_false_where_the_file_changes_the_frame(tmp_path):
    for name, df in CHANGED.items():
        assert not reads_back_unchanged(df), name
        back = read_back(df, tmp_path)
        with pytest.raises(AssertionError):
            pd.testing.assert_frame_equal(back, df, check_exact=True, obj=name)
    for name, df in UNVOUCHED.items():
        assert not reads_back_unchanged(df), name


def test_frames_the_guard_accepts_read_back_bit_for_bit(tmp_path):
    """Random float64 bit patterns (every exponent, subnormals; NaN and inf included) and
    string ids that need quoting read back exactly."""
    rng = np.random.default_rng(4)
    n = 50_000
    df = pd.DataFrame({
        "time_s": rng.integers(0, 2**64, n, dtype=np.uint64).view(np.float64),
        "track_id": rng.integers(-(2**63), 2**63 - 1, n, dtype=np.int64),
        "x_m": rng.uniform(0.0, 1000.0, n),
        "vehicle_id": pd.Series(rng.choice(["gem0", "gem 1", "a,b", 'q"x', "x\ny", "e1"], n),
                                dtype="str"),
    })
    df.loc[[3, 7, 11], "time_s"] = [np.nan, np.inf, -np.inf]
    assert reads_back_unchanged(df)
    back = read_back(df, tmp_path)
    pd.testing.assert_frame_equal(back, df, check_exact=True)
    same = (back["time_s"].to_numpy().view(np.uint64) == df["time_s"].to_numpy().view(np.uint64))
    nan = np.isnan(df["time_s"].to_numpy())
    assert same[~nan].all()


@pytest.mark.sumo
def test_run_estimate_from_memory_is_the_estimate_from_its_files(tmp_path):
    """Frame equality of the logs in memory and read from their files, and of the moving
    observer's result from either."""
    cfg, base = load_scenario(None)
    cfg = replace(cfg, duration_s=300.0, seed=5)
    run = run_pipeline(cfg, tmp_path / "sumo", base=base, logs_dir=tmp_path, defer_logs=True)
    sim = run.sim
    # the caller writes them (what the estimate used is what they will hold)
    assert not (tmp_path / "tracks.csv").exists() and len(run.pending_logs) == 2
    run.write_logs()
    assert run.pending_logs == {}
    tracks, poses = read_table(tmp_path / "tracks.csv"), read_table(tmp_path / "poses.csv")
    assert len(tracks) > 1000 and len(poses) > 1000
    assert reads_back_unchanged(sim.tracks) and reads_back_unchanged(poses)
    pd.testing.assert_frame_equal(sim.tracks, tracks, check_exact=True)
    pd.testing.assert_frame_equal(sim.poses, poses, check_exact=True)
    names = {"tracks_name": str(tmp_path / "tracks.csv"),
             "poses_name": str(tmp_path / "poses.csv")}
    files = estimate_from_logs(sim.net, tracks, poses, estimator_config(cfg), **names)
    mem = run.observers[""]
    assert mem.estimates["count"].sum() > 0
    for part in ("estimates", "observations", "profile"):
        pd.testing.assert_frame_equal(getattr(mem, part), getattr(files, part),
                                      check_exact=True, obj=part)
    assert mem.notes == files.notes
