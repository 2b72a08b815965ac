"""`campus-mod estimate` end to end on the mini map with synthetic logs (no SUMO run)."""

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from observer.synthetic import network_logs


@pytest.fixture(scope="module")
def logs(mini_net):
    return network_logs(np.random.default_rng(3), mini_net, duration_s=600.0,
                        rate_per_s=3.0 / 60.0)


def _run(tmp_path, mini_net_path, tracks, poses, ext="csv", extra=()):
    tmp_path.mkdir(parents=True, exist_ok=True)
    tp, pp = tmp_path / f"tracks.{ext}", tmp_path / f"poses.{ext}"
    if ext == "csv":
        tracks.to_csv(tp, index=False)
        poses.to_csv(pp, index=False)
    else:
        tracks.to_parquet(tp)
        poses.to_parquet(pp)
    out = tmp_path / "out"
    rc = main(["estimate", "--net", str(mini_net_path), "--tracks", str(tp), "--poses",
               str(pp), "--out", str(out), "--quiet", *extra])
    return rc, out


def test_writes_outputs_and_is_reproducible(tmp_path, mini_net_path, logs, capsys):
    rc, out = _run(tmp_path, mini_net_path, logs.tracks, logs.poses)
    assert rc == 0
    est = pd.read_csv(out / "estimates.csv")
    assert list(est.columns) == ["link", "from_node", "to_node", "length_m", "method",
                                 "rate_per_min", "lower_per_min", "upper_per_min", "count",
                                 "exposure_s", "observations", "reliable"]
    # the headline's exposure rule, one flag per row
    assert est["reliable"].dtype == bool
    assert (est["reliable"] == (est["exposure_s"] >= 60.0)).all()
    assert len(est) == 12 and (est["method"] == "moving_observer").all()
    unseen = est["exposure_s"] == 0
    assert est.loc[unseen, "rate_per_min"].isna().all()
    assert (est.loc[~unseen, "lower_per_min"] <= est.loc[~unseen, "upper_per_min"]).all()
    obs = pd.read_csv(out / "observations.csv")
    assert obs["n"].sum() == est["count"].sum()
    assert (out / "profile.csv").is_file() and (out / "profile.png").is_file()
    first = (out / "estimates.csv").read_bytes()
    # re-estimating from the written files, and from Parquet, gives the same bytes
    rc, out2 = _run(tmp_path / "again", mini_net_path, logs.tracks, logs.poses, "parquet")
    assert rc == 0 and (out2 / "estimates.csv").read_bytes() == first
    assert not list(out.glob(".*tmp"))


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda t, p: (t.drop(columns=["x_m"]), p), "missing column(s) x_m"),
        (lambda t, p: (t, p.drop(columns=["yaw_rad"])), "missing column(s) yaw_rad"),
        (lambda t, p: (t.assign(x_m=t["x_m"] + 5000.0), p), "farther than 6.2 m"),  # 5.2 + 1 m
        (lambda t, p: (t.assign(vehicle_id="v9"), p), "no poses"),
        (lambda t, p: (t.assign(time_s="soon"), p), "expected a number"),
        (lambda t, p: (t, p.iloc[:0]), "no rows"),
    ],
)
def test_bad_input_is_one_line_exit_2(tmp_path, mini_net_path, logs, capsys, mutate,
                                      message):
    t, p = mutate(logs.tracks.copy(), logs.poses.copy())
    rc, out = _run(tmp_path, mini_net_path, t, p)
    err = capsys.readouterr().err
    assert rc == 2
    assert message in err and err.count("\n") == 1 and err.startswith("campus-mod: error:")
    assert not out.exists()


@pytest.mark.parametrize(
    ("mutate", "note"),
    [
        (lambda t, p: (t.assign(x_m=t["x_m"].where(t.index % 50 != 0)), p),
         "row(s) with an empty or NaN field"),
        (lambda t, p: (t.iloc[::-1], p.iloc[::-1]), "sorted by"),
        (lambda t, p: (t, p.loc[(p["time_s"] < 100) | (p["time_s"] > 130)]),
         "gap(s) longer than 1 s"),
        (lambda t, p: (pd.concat([t, t.iloc[:7]]), p), "dropped 7 row(s) repeating"),
    ],
)
def test_repairs_are_reported(tmp_path, mini_net_path, logs, capsys, mutate, note):
    t, p = mutate(logs.tracks.copy(), logs.poses.copy())
    rc, out = _run(tmp_path, mini_net_path, t, p)
    err = capsys.readouterr().err
    assert rc == 0, err
    assert note in err
    assert (out / "estimates.csv").is_file()


def test_sorting_repair_does_not_change_the_result(tmp_path, mini_net_path, logs):
    rc, out = _run(tmp_path / "a", mini_net_path, logs.tracks, logs.poses)
    rc2, out2 = _run(tmp_path / "b", mini_net_path, logs.tracks.sample(frac=1.0, random_state=1),
                     logs.poses.iloc[::-1])
    assert rc == rc2 == 0
    assert (out / "estimates.csv").read_bytes() == (out2 / "estimates.csv").read_bytes()


def test_velocities_optional(tmp_path, mini_net_path, logs):
    rc, out = _run(tmp_path, mini_net_path, logs.tracks.drop(columns=["vx_mps", "vy_mps"]),
                   logs.poses)
    assert rc == 0
    est = pd.read_csv(out / "estimates.csv")
    assert est["count"].sum() > 0


def test_detection_corrects_the_rates_and_keeps_the_uncorrected(tmp_path, mini_net_path, logs):
    """--detection 214/237: rate = uncorrected / (214/237), bounds no lower than the
    uncorrected ones, and the uncorrected columns are the run without --detection, exactly."""
    rc, plain = _run(tmp_path / "plain", mini_net_path, logs.tracks, logs.poses)
    assert rc == 0
    rc, out = _run(tmp_path / "det", mini_net_path, logs.tracks, logs.poses,
                   extra=("--detection", "214/237"))
    assert rc == 0
    a, b = pd.read_csv(plain / "estimates.csv"), pd.read_csv(out / "estimates.csv")
    assert list(b.columns) == [*a.columns, "uncorrected_rate_per_min",
                               "uncorrected_lower_per_min", "uncorrected_upper_per_min"]
    for col in ("rate_per_min", "lower_per_min", "upper_per_min"):
        pd.testing.assert_series_equal(b[f"uncorrected_{col}"], a[col], check_names=False)
    seen = a["exposure_s"] > 0
    np.testing.assert_allclose(b.loc[seen, "rate_per_min"], a.loc[seen, "rate_per_min"]
                               / (214 / 237), rtol=1e-8)
    assert (b.loc[seen, "lower_per_min"] >= a.loc[seen, "lower_per_min"]).all()
    assert (b.loc[seen, "upper_per_min"] > a.loc[seen, "upper_per_min"]).all()
    pd.testing.assert_series_equal(b["count"], a["count"])


def test_detection_table_file(tmp_path, mini_net_path, logs):
    """--detection FILE.csv (a calibration binned by stretch length): each link's rate is the
    uncorrected one over the exposure-weighted p of its accepted windows (observations.csv);
    a bad table is one line naming the file, exit 2, nothing written."""
    table = tmp_path / "detection.csv"
    table.write_text("min_length_m,hits,total\n0,5,20\n5,180,200\n")
    rc, out = _run(tmp_path / "det", mini_net_path, logs.tracks, logs.poses,
                   extra=("--detection", str(table)))
    assert rc == 0
    est = pd.read_csv(out / "estimates.csv")
    ob = pd.read_csv(out / "observations.csv")
    short = (ob["x1_m"] - ob["x2_m"]) < 5.0
    tau = ob.assign(ts=ob["tau_s"].where(short, 0.0), tl=ob["tau_s"].where(~short, 0.0))
    per = tau.groupby("link")[["ts", "tl"]].sum()
    p = (per["ts"] * 5 / 20 + per["tl"] * 180 / 200) / (per["ts"] + per["tl"])
    seen = est[est["exposure_s"] > 0].set_index("link")
    np.testing.assert_allclose(seen["rate_per_min"],
                               seen["uncorrected_rate_per_min"] / p.reindex(seen.index),
                               rtol=1e-8)
    table.write_text("min_length_m,hits,total\n0,5,3\n")
    logs.tracks.to_csv(tmp_path / "t.csv", index=False)
    logs.poses.to_csv(tmp_path / "p.csv", index=False)
    rc = main(["estimate", "--net", str(mini_net_path), "--tracks", str(tmp_path / "t.csv"),
               "--poses", str(tmp_path / "p.csv"), "--out", str(tmp_path / "bad"), "--quiet",
               "--detection", str(table)])
    assert rc == 2 and not (tmp_path / "bad").exists()


@pytest.mark.parametrize("value", ["0/0", "5/3", "-1/4", "abc", "3/", "0/7", "1.5/3"])
def test_bad_detection_is_one_line_exit_2(fails, tmp_path, mini_net_path, logs, value):
    logs.tracks.to_csv(tmp_path / "t.csv", index=False)
    logs.poses.to_csv(tmp_path / "p.csv", index=False)
    fails(["estimate", "--net", str(mini_net_path), "--tracks", str(tmp_path / "t.csv"),
           "--poses", str(tmp_path / "p.csv"), "--out", str(tmp_path / "out"), "--quiet",
           f"--detection={value}"],
          "--detection: expected HITS/TOTAL, two integers with 1 <= HITS <= TOTAL", value)
    assert not (tmp_path / "out").exists()


def test_negative_detection_without_equals_sign(tmp_path, mini_net_path, capsys):
    """``--detection -1/4`` reads like an option to argparse: still one line, exit 2."""
    with pytest.raises(SystemExit) as e:
        main(["estimate", "--net", str(mini_net_path), "--tracks", "t.csv", "--poses", "p.csv",
              "--detection", "-1/4"])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--detection" in err and "Traceback" not in err
