"""`campus-mod run` end to end on the default campus (real libsumo simulations)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from campus_scenario.cli import main
from campus_scenario.config import load_scenario, replace
from campus_scenario.cosim import simulate

pytestmark = pytest.mark.sumo

OUTPUTS = ("estimates.csv", "truth.csv", "observations.csv", "tracks.csv", "poses.csv",
           "profile.csv", "counters.csv", "summary.json", "rates.png", "map.png",
           "sumo/scenario.sumocfg", "sumo/demand.rou.xml", "sumo/counters.add.xml",
           "sumo/shuttles.rou.xml")


@pytest.fixture(scope="module")
def run600(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("run") / "seed1"
    assert main(["run", "--duration", "600", "--seed", "1", "--out", str(out), "--quiet"]) == 0
    return out


def test_run_writes_all_outputs(run600):
    for name in OUTPUTS:
        assert (run600 / name).is_file(), name
    est = pd.read_csv(run600 / "estimates.csv")
    assert len(est) == 74 * 3
    assert (est.groupby("method").size() == 74).all()
    assert set(est["method"]) == {"moving_observer", "stationary_counter", "ground_truth"}
    gt = est[est["method"] == "ground_truth"]
    assert np.allclose(gt["rate_per_min"], 1.62)
    assert gt["lower_per_min"].isna().all()
    import json

    s = json.loads((run600 / "summary.json").read_text())
    assert s["completed"] is True and s["seed"] == 1 and s["links"] == 74
    assert s["scenario"]["duration_s"] == 600


def test_counter_counts_equal_truth_entries_that_passed_it(run600):
    """Rule: a walker that entered link l is counted by l's E1 counter iff it passed the
    middle of its lane before the run ended."""
    est = pd.read_csv(run600 / "estimates.csv")
    truth = pd.read_csv(run600 / "truth.csv", dtype={"from_node": str, "to_node": str})
    counter = est[est["method"] == "stationary_counter"].set_index("link")["count"]
    passed = truth[truth["passed_counter"]].groupby("link").size()
    passed = passed.reindex(counter.index, fill_value=0)
    assert (passed == counter).all()
    # and the rule is not vacuous: walkers still before the middle at the end are not counted
    assert (~truth["passed_counter"]).sum() > 0
    assert counter.sum() > 500


def test_same_seed_same_bytes_different_seed_differs(run600, tmp_path):
    again = tmp_path / "again"
    assert main(["run", "--duration", "600", "--seed", "1", "--out", str(again),
                 "--quiet"]) == 0
    for name in ("estimates.csv", "truth.csv", "tracks.csv", "poses.csv", "observations.csv"):
        assert (again / name).read_bytes() == (run600 / name).read_bytes(), name
    other = tmp_path / "other"
    assert main(["run", "--duration", "600", "--seed", "2", "--out", str(other),
                 "--quiet"]) == 0
    assert (other / "estimates.csv").read_bytes() != (run600 / "estimates.csv").read_bytes()


def test_reestimating_the_logs_reproduces_the_run(run600, tmp_path, campus_net_path):
    """`campus-mod estimate` on a run's tracks.csv and poses.csv gives its moving_observer
    rows exactly (same bytes)."""
    out = tmp_path / "est"
    assert main(["estimate", "--net", str(campus_net_path), "--tracks",
                 str(run600 / "tracks.csv"), "--poses", str(run600 / "poses.csv"),
                 "--out", str(out), "--quiet", "--no-figures"]) == 0
    run_lines = (run600 / "estimates.csv").read_text().splitlines()
    est_lines = (out / "estimates.csv").read_text().splitlines()
    assert est_lines[0] == run_lines[0]
    mo = [ln for ln in run_lines[1:] if ",moving_observer," in ln]
    assert len(mo) == 74 and est_lines[1:] == mo
    assert (out / "observations.csv").read_bytes() == (run600 / "observations.csv").read_bytes()


def test_sumocfg_runs_in_plain_sumo(run600, tmp_path):
    import shutil
    import subprocess

    from sumo_net.build import sumo_binary, sumo_env

    work = tmp_path / "sumo"
    shutil.copytree(run600 / "sumo", work)
    r = subprocess.run([str(sumo_binary("sumo")), "-c", str(work / "scenario.sumocfg"),
                        "--end", "60", "--no-step-log"], capture_output=True, text=True,
                       env=sumo_env(), check=False)
    assert r.returncode == 0, r.stderr


def _replayed(out: Path, work: Path) -> tuple[pd.DataFrame, list[str], list[str]]:
    """``sumo -c`` of a run's exported scenario (copied to ``work``): the shuttles' positions
    (FCD output) merged with the run's poses, and the walkers' tripinfo lines of the run and of
    the replay."""
    import shutil
    import subprocess
    import xml.etree.ElementTree as ET

    from sumo_net.build import sumo_binary, sumo_env

    shutil.copytree(out / "sumo", work)
    poses = pd.read_csv(out / "poses.csv")
    vids = sorted(set(poses["vehicle_id"]))
    r = subprocess.run([str(sumo_binary("sumo")), "-c", "scenario.sumocfg", "--no-step-log",
                        "true", "--tripinfo-output", "replay.tripinfo.xml", "--fcd-output",
                        "fcd.xml", "--device.fcd.probability", "0", "--device.fcd.explicit",
                        ",".join(vids)], cwd=work, capture_output=True, text=True,
                       env=sumo_env(), check=False)
    assert r.returncode == 0, r.stderr
    # FCD labels a position with the time at which its step began; the run (libsumo) with the
    # time after that step
    step_s = load_scenario()[0].step_s
    fcd = pd.DataFrame([(round(float(ts.get("time")) + step_s, 1), v.get("id"),
                         float(v.get("x")), float(v.get("y")))
                        for ts in ET.parse(work / "fcd.xml").getroot() for v in ts],
                       columns=["time_s", "vehicle_id", "fx", "fy"])
    poses["time_s"] = poses["time_s"].round(1)

    def walks(path: Path) -> list[str]:
        return [ln.strip() for ln in path.read_text().splitlines()
                if "<personinfo" in ln or "<walk " in ln]

    return (poses.merge(fcd, on=["time_s", "vehicle_id"], how="left"),
            walks(out / "sumo" / "tripinfo.out.xml"), walks(work / "replay.tripinfo.xml"))


@pytest.mark.parametrize("fleet", [False, True], ids=["one shuttle", "two shuttles"])
def test_the_exported_scenario_replays_the_run(fleet, run600, tmp_path):
    """``sumo -c`` of ``sumo/`` (the walkers, the counters and the shuttles on the routes they
    drove) moves every shuttle and every walker as the run did: the shuttles to within the FCD
    output's two decimals (0.005 m per coordinate), every walker's tripinfo to the character."""
    out = run600
    if fleet:
        out = tmp_path / "fleet"
        assert main(["run", "--duration", "240", "--seed", "4", "--vehicles", "2", "--out",
                     str(out), "--quiet"]) == 0
    m, run_walks, replay_walks = _replayed(out, tmp_path / "replay")
    assert m["vehicle_id"].nunique() == (2 if fleet else 1)
    assert m["fx"].notna().all()  # every pose of the run has its replayed one
    d = np.hypot(m["x_m"] - m["fx"], m["y_m"] - m["fy"])
    assert d.max() <= 0.005 * np.sqrt(2) + 1e-9, d.max()
    assert len(run_walks) > 1000 and replay_walks == run_walks


@pytest.mark.slow
def test_hour_of_ground_truth_is_poisson_with_configured_speeds(tmp_path):
    cfg, base = load_scenario()
    from sumo_net.net_reader import load_network

    net = load_network(cfg.map_path(base))
    res = simulate(cfg, net, tmp_path / "sumo", np.random.default_rng(11))
    counts = res.truth_counts()
    assert res.measured_s == pytest.approx(3600.0)
    mu = 1.62 * 60.0  # expected entries per link in one hour
    # dispersion: sum (N - mu)^2 / mu ~ chi2(L) for independent Poisson(mu) counts
    d = float(np.sum((counts - mu) ** 2 / mu))
    p = stats.chi2.sf(d, df=len(counts))
    assert 0.001 < p < 0.999, (d, p)
    # the total: Poisson(74 mu), inside +-3.3 sd
    assert abs(counts.sum() - 74 * mu) < 3.3 * np.sqrt(74 * mu)
    # realised walking speeds (SUMO tripinfo: route length / duration) match the configured
    # truncated normal N(1.5, 0.4) on [0.75, 2.5]
    w = cfg.walkers
    a, b = ((w.speed_min_mps - w.speed_mean_mps) / w.speed_sd_mps,
            (w.speed_max_mps - w.speed_mean_mps) / w.speed_sd_mps)
    dist = stats.truncnorm(a, b, loc=w.speed_mean_mps, scale=w.speed_sd_mps)
    v = res.walk_speeds_mps
    assert len(v) > 6000
    assert abs(v.mean() - dist.mean()) < 0.05
    assert abs(v.mean() - w.speed_mean_mps) < 0.05
    assert abs(v.std() - dist.std()) < 0.03


def test_interrupt_keeps_what_exists(tmp_path):
    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=300.0)
    from sumo_net.net_reader import load_network

    net = load_network(cfg.map_path(base))

    def stop(t, total):
        if t >= cfg.warmup_s + 100:
            raise KeyboardInterrupt

    res = simulate(cfg, net, tmp_path / "sumo", np.random.default_rng(1), progress=stop)
    assert res.completed is False
    assert 100 <= res.measured_s < 120
    assert len(res.poses) > 0 and res.poses["time_s"].max() <= res.sim_time_s
    assert len(res.truth) > 0


def test_interrupted_run_writes_summary_marked_incomplete(tmp_path, monkeypatch):
    import json

    import campus_scenario.progress as outputs

    calls = {"n": 0}
    real_call = outputs.Progress.__call__

    def interrupting(self, done, total):
        calls["n"] += 1
        if done >= 360:
            raise KeyboardInterrupt
        return real_call(self, done, total)

    monkeypatch.setattr(outputs.Progress, "__call__", interrupting)
    out = tmp_path / "out"
    assert main(["run", "--duration", "300", "--out", str(out), "--quiet"]) == 130
    s = json.loads((out / "summary.json").read_text())
    assert s["completed"] is False and s["simulated_s"] < 300
    assert len(pd.read_csv(out / "estimates.csv")) == 74 * 3


def test_two_shuttles_share_the_least_visited_counts(tmp_path):
    out = tmp_path / "k2"
    assert main(["run", "--duration", "300", "--vehicles", "2", "--out", str(out),
                 "--quiet"]) == 0
    poses = pd.read_csv(out / "poses.csv")
    assert set(poses["vehicle_id"]) == {"gem0", "gem1"}
    assert (poses.groupby("vehicle_id").size() == 3000).all()
    obs = pd.read_csv(out / "observations.csv")
    assert set(obs["vehicle_id"]) == {"gem0", "gem1"}
    # the fleet never counts overlapping projected windows of a link twice
    for _, g in obs.groupby("link"):
        g = g.sort_values("t1_s")
        assert (g["t1_s"].to_numpy()[1:] >= g["t2_s"].to_numpy()[:-1] - 1e-9).all()


@pytest.mark.slow
def test_fusion_perception_run(tmp_path):
    """--perception fusion: LIDAR + cameras tracks feed the observer; same seed, same bytes."""
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        assert main(["run", "--duration", "120", "--perception", "fusion", "--seed", "3",
                     "--out", str(out), "--quiet"]) == 0
    tracks = pd.read_csv(a / "tracks.csv")
    assert {"time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps", "vehicle_id"} <= set(
        tracks.columns)
    assert len(tracks) > 0 and set(tracks["vehicle_id"]) == {"gem0"}
    assert len(pd.read_csv(a / "estimates.csv")) == 74 * 3
    assert (a / "tracks.csv").read_bytes() == (b / "tracks.csv").read_bytes()
    assert (a / "estimates.csv").read_bytes() == (b / "estimates.csv").read_bytes()




def test_bad_scenarios_exit_2(fails, capsys, tmp_path, mini_net_path):
    p = tmp_path / "bad.toml"
    p.write_text("[demand]\nrate_per_min = 1.0\nspeed = 3\n")
    fails(["run", str(p), "--out", str(tmp_path / "o")], "bad.toml", "'speed'",
           "allowed:")
    p.write_text("[scenario]\nduration_s = -5.0\n")
    fails(["run", str(p), "--out", str(tmp_path / "o")],
           "scenario.duration_s: expected a number in (0, 604800]")
    p.write_text("[[demand.routes]]\norigin = '5'\ndestination = '99'\nrate_per_min = 1.0\n")
    fails(["run", str(p), "--net", str(mini_net_path), "--out", str(tmp_path / "o")],
           "unknown junction '99'")
    fails(["run", str(tmp_path / "missing.toml")], "missing.toml", "no such file")
    assert not (tmp_path / "o" / "estimates.csv").exists()


def test_map_where_the_shuttle_drives_nowhere(fails, capsys, tmp_path):
    from sumo_net.build import build_network

    (tmp_path / "f.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/>'
        '<node id="c" x="100" y="100"/></nodes>')
    (tmp_path / "f.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" allow="pedestrian" width="3"/>'
        '<edge id="bc" from="b" to="c" allow="pedestrian" width="3"/></edges>')
    net = build_network([tmp_path], tmp_path / "net" / "f.net.xml")
    fails(["run", "--net", str(net), "--duration", "60", "--out",
                    str(tmp_path / "o")], "f.net.xml", "the shuttle can drive nowhere")


def test_summary_reports_the_shuttle_network_and_node_rule(run600):
    import json

    s = json.loads((run600 / "summary.json").read_text())
    assert s["node_rule"] == "junctions"
    sn = s["shuttle_network"]
    # on the campus every path is a road with sidewalks: every link is driven along
    assert (sn["drive_links"], sn["drivable_links"], sn["links_in_reach"], sn["links"]) == (
        74, 74, 74, 74)
    est = pd.read_csv(run600 / "estimates.csv")
    mo = est[est["method"] == "moving_observer"]
    assert sn["observed_links"] == sn["observed_drivable_links"] == int(
        (mo["exposure_s"] > 0).sum())
    assert sn["drive_links_driven"] == sum(v > 0 for v in s["link_visits"].values())
    assert s["figure_problems"] == []


def test_a_failing_figure_costs_no_other_output(tmp_path, monkeypatch, capsys):
    import json

    import campus_scenario.figures as figures

    def broken(*_a, **_k):
        raise ValueError("no map today")

    monkeypatch.setattr(figures, "plot_rate_map", broken)
    out = tmp_path / "o"
    assert main(["run", "--duration", "60", "--out", str(out), "--quiet"]) == 0
    err = capsys.readouterr().err
    assert "campus-mod: warning: map.png not written: ValueError: no map today" in err
    s = json.loads((out / "summary.json").read_text())
    assert s["figure_problems"] == ["map.png not written: ValueError: no map today"]
    assert (out / "rates.png").is_file() and not (out / "map.png").exists()
    for name in OUTPUTS:
        if name != "map.png":
            assert (out / name).is_file(), name
