"""Cyclists on the paths: SUMO rides them, truth, counters and the oracle leave them out, the
fusion perception gets their kind, and the observer's speed gate drops the ones it tracks."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.config import WalkerConfig
from observer.config import ObserverConfig
from sumo_net.errors import InputError

SCENARIOS = Path(__file__).resolve().parents[2] / "campus_scenario" / "scenarios"


@pytest.fixture(scope="module")
def cyclist_run(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("cyc")
    toml = d / "cyc.toml"
    text = (SCENARIOS / "default.toml").read_text(encoding="utf-8")
    toml.write_text(text.replace("[walkers]", "[walkers]\ncyclist_share = 0.5"),
                    encoding="utf-8")
    out = d / "out"
    assert main(["run", str(toml), "--duration", "300", "--seed", "1", "--out", str(out),
                 "--quiet"]) == 0
    return out


@pytest.mark.sumo
def test_sumo_rides_the_cyclists_at_their_speed(cyclist_run: Path) -> None:
    root = ET.parse(cyclist_run / "sumo" / "tripinfo.out.xml").getroot()
    speed = {True: [], False: []}
    for p in root.iter("personinfo"):
        for w in p.iter("walk"):
            if float(w.get("duration")) > 10:
                speed[p.get("id").startswith("cyc_")].append(
                    float(w.get("routeLength")) / float(w.get("duration")))
    assert len(speed[True]) > 50
    assert 4.0 <= np.median(speed[True]) <= 6.0
    assert np.median(speed[False]) < 2.0


@pytest.mark.sumo
def test_truth_counters_and_oracle_leave_cyclists_out(cyclist_run: Path) -> None:
    """Truth has no cyclist; each counter counts exactly the walkers of the truth that passed
    it (SUMO's E1 vTypes filter; without it the loops count the cyclists too); the oracle's
    track points are all at walking speed (the walkers' vType caps them at 2.525 m/s)."""
    truth = pd.read_csv(cyclist_run / "truth.csv")
    assert not truth["person"].str.startswith("cyc_").any()
    est = pd.read_csv(cyclist_run / "estimates.csv")
    counter = est[est["method"] == "stationary_counter"].set_index("link")["count"]
    passed = truth[truth["passed_counter"]].groupby("link").size()
    assert (passed.reindex(counter.index, fill_value=0) == counter).all()
    tracks = pd.read_csv(cyclist_run / "tracks.csv")
    assert len(tracks) > 100
    assert np.hypot(tracks["vx_mps"], tracks["vy_mps"]).max() < 2.6


def test_fusion_bridge_tells_the_perception_who_cycles() -> None:
    from campus_scenario.config import load_scenario
    from campus_scenario.fusion_bridge import FusionBridge
    from fusion.camera import AGENT_NONPEDESTRIAN, AGENT_PEDESTRIAN
    from sumo_net.net_reader import load_network
    from sumo_net.session import NearbyPersons

    cfg, base = load_scenario(SCENARIOS / "realistic_fusion.toml")
    cfg = replace(cfg, walkers=replace(cfg.walkers, cyclist_share=0.1))
    net = load_network(cfg.map_path(base))
    bridge = FusionBridge(cfg, net, np.random.default_rng(0))
    seen = []

    class Capture:
        def process_rows(self, t, pose, counts, ids, xy, vxy, online=True, person_kind=None):
            seen.append((list(ids), person_kind))

    bridge.perceptions["gem0"] = Capture()
    bridge._buf["gem0"] = []
    persons = NearbyPersons(("cyc_r3.0", "r1p0.2"), np.zeros((2, 2)), np.ones(2), np.zeros(2))
    bridge.observe(1.0, "gem0", (0.0, 0.0, 0.0), persons)
    bridge._flush("gem0")
    (ids, kinds), = seen
    assert ids == ["cyc_r3.0", "r1p0.2"]
    assert kinds.tolist() == [AGENT_NONPEDESTRIAN, AGENT_PEDESTRIAN]


def test_speed_gate_drops_fast_tracks(mini_net) -> None:
    """A walker's track copied at 5x its velocity (a cyclist on the walker's path, by its
    velocities) raises the rates without the gate (its count and its speed); with a 3 m/s
    gate the estimate is the one without that track, exactly."""
    from observer.estimate import estimate_from_logs
    from observer.synthetic import network_logs

    logs = network_logs(np.random.default_rng(8), mini_net, duration_s=900.0,
                        rate_per_s=3.0 / 60.0)
    t = logs.tracks
    tid = t["track_id"].value_counts().index[0]
    fast = t[t["track_id"] == tid].assign(track_id=t["track_id"].max() + 1,
                                          vx_mps=lambda d: d["vx_mps"] * 5.0,
                                          vy_mps=lambda d: d["vy_mps"] * 5.0)
    with_fast = pd.concat([t, fast]).sort_values(["time_s", "track_id"], kind="stable")
    gated = ObserverConfig(max_speed_mps=3.0)
    plain = estimate_from_logs(mini_net, t, logs.poses, gated).estimates
    assert (np.hypot(t["vx_mps"], t["vy_mps"]) <= 3.0).all()
    got = estimate_from_logs(mini_net, with_fast, logs.poses, gated).estimates
    pd.testing.assert_frame_equal(got, plain)
    ungated = estimate_from_logs(mini_net, with_fast, logs.poses).estimates
    assert ungated["rate_per_min"].sum() > 1.05 * plain["rate_per_min"].sum()


@pytest.mark.parametrize("field,value", [("cyclist_share", -0.1), ("cyclist_share", 2.0),
                                         ("cyclist_speed_mps", (6.0, 4.0))])
def test_bad_cyclist_fields(field: str, value) -> None:
    with pytest.raises(InputError, match=f"walkers.{field}: expected "):
        WalkerConfig(**{field: value})


@pytest.mark.sumo
def test_study_rows_of_the_cyclist_world() -> None:
    """One 120 s run of realistic_fusion_cyclists.toml through the network study's runner:
    the binned calibration's rule, its pooled-p rule (uncorrected / (HITS/TOTAL) exactly)
    and the rule without the speed gate are all there."""
    from campus_scenario.config import load_scenario
    from campus_scenario.experiments.base import (
        NO_SPEED_GATE,
        POOLED_DETECTION,
        simulate_and_estimate,
    )

    cfg, _ = load_scenario(SCENARIOS / "realistic_fusion_cyclists.toml")
    cfg = replace(cfg, duration_s=120.0, warmup_s=0.0, seed=5)
    df = simulate_and_estimate(cfg)
    mo = df[df["method"] == "moving_observer"]
    rules = set(mo["speed_average"])
    assert {"link", "link, uncorrected", POOLED_DETECTION, NO_SPEED_GATE} <= rules
    det = cfg.perception.detection
    pooled = mo[mo["speed_average"] == POOLED_DETECTION].set_index("link")
    raw = mo[mo["speed_average"] == "link, uncorrected"].set_index("link")
    seen = raw["exposure_s"] > 0
    assert seen.any()
    np.testing.assert_allclose(pooled.loc[seen, "rate_per_min"],
                               raw.loc[seen, "rate_per_min"] / det.p, rtol=1e-9)
