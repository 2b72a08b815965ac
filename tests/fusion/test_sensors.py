"""Sensors behind one interface: the registry, the config's choice of sensors, and sensors
the pipeline composes (a second LIDAR, a user's own sensor) without an edit of it."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from fusion.config import AssociationConfig, FusionPerceptionConfig
from fusion.errors import FusionConfigError
from fusion.perception import FusionPerception
from fusion.sensors import (
    SENSORS,
    Measurement,
    PointFrames,
    SensorBuild,
    SensorFrames,
    WorldState,
)
from tests.fusion.test_perception import exact_config, straight_scene

#: What the toy sensor sees (m).
TOY_REACH_M = 5.0


class Within5m:
    """Sees every agent within 5 m of the front bumper exactly: one point each, 10 Hz."""

    rate_hz = 10.0
    reach_m = TOY_REACH_M
    mount_xy_m = (0.0, 0.0)

    def __init__(self, build: SensorBuild) -> None:
        self.frames = 0

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        self.frames += len(frames.t_s)
        d = frames.person_xy - frames.pose[frames.person_frame, :2]
        near = np.hypot(d[:, 0], d[:, 1]) <= self.reach_m
        return Measurement(points=PointFrames(frames.t_s, frames.person_xy[near],
                                              frames.person_frame[near]))


@pytest.fixture
def toy_sensor():
    """``"within5m"`` registered for the test only."""
    SENSORS.register("within5m", Within5m)
    yield "within5m"
    SENSORS.unregister("within5m")


def test_the_registry_names_the_built_in_sensors_and_the_config_chooses_from_it():
    assert SENSORS.names()[:2] == ("lidar", "camera")
    assert FusionPerceptionConfig().sensors == ("lidar", "camera")
    assert FusionPerceptionConfig(sensors=["camera", "lidar"]).sensors == ("camera", "lidar")
    with pytest.raises(FusionConfigError) as exc:
        FusionPerceptionConfig(sensors=("sonar",))
    assert exc.value.field == "sensors" and "'lidar', 'camera'" in str(exc.value)
    assert "\n" not in str(exc.value)
    with pytest.raises(FusionConfigError, match="at least one sensor"):
        FusionPerceptionConfig(sensors=())


def test_naming_the_default_sensors_is_the_default_pipeline():
    times, poses, ids, xy, vxy, bld, clu = straight_scene(duration_s=5.0)
    out = []
    for cfg in (FusionPerceptionConfig(), FusionPerceptionConfig(sensors=("lidar", "camera"))):
        p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(4))
        p.process(times, poses, ids, xy, vxy)
        out.append(p.history())
    pd.testing.assert_frame_equal(*out)


def test_a_second_lidar_is_a_second_name():
    """Two exact LIDARs on one mount: their frames coincide and are clustered as one, so every
    person gets twice the returns."""
    times, poses, ids, xy, vxy, bld, clu = straight_scene(duration_s=5.0)
    one = exact_config()
    two = replace(one, sensors=("lidar", "lidar", "camera"))
    tables = []
    for cfg in (one, two):
        p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(0))
        p.process(times, poses, ids, xy, vxy)
        assert p.n_lidar_frames == 5 * 50
        tables.append(p.truth_table())
    a, b = tables
    assert a.lidar_returns.sum() > 0
    np.testing.assert_array_equal(b.lidar_returns, 2 * a.lidar_returns)
    pd.testing.assert_frame_equal(a.drop(columns="lidar_returns"),
                                  b.drop(columns="lidar_returns"))


def test_a_registered_sensor_alone_makes_the_tracks(toy_sensor):
    """A sensor the pipeline has never heard of: registered, named in the config, built and
    measured; with it alone (no boxes, so every cluster counts) every track is within its
    reach."""
    times, poses, ids, xy, vxy, bld, clu = straight_scene(duration_s=20.0)
    cfg = FusionPerceptionConfig(sensors=(toy_sensor,),
                                 association=AssociationConfig(hit_threshold=0.0))
    p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(0))
    p.process(times, poses, ids, xy, vxy)
    (toy,) = p.sensors
    assert isinstance(toy, Within5m) and toy.frames == 20 * 10
    rows = p.tracks_table()
    assert len(rows) and rows.track_id.nunique() >= 2
    at = np.searchsorted(times, rows.time_s.to_numpy() - 1e-9)
    d = np.hypot(rows.x_m - poses[at, 0], rows.y_m - poses[at, 1])
    # the cluster centres lag the walkers a little (Dynamic Means prior, alpha-beta filter)
    assert d.max() <= TOY_REACH_M + 1.0, d.max()
    # the truth table measures from the reference sensor: the toy's mount, the front bumper
    assert (p.sensor_table()[["x_m", "y_m"]].to_numpy() == poses[1:, :2]).all()
