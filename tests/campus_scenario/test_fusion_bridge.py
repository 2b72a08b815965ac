"""``--perception fusion`` end to end with a sensor the project does not ship: registered by the
test, named in the scenario file, built and measured inside `campus-mod run`."""

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from fusion.sensors import SENSORS, Measurement, PointFrames, SensorFrames, WorldState

#: What the toy sensor sees (m).
REACH_M = 5.0


class Within5m:
    """Sees every agent within 5 m of the front bumper exactly: one point each, 10 Hz."""

    rate_hz = 10.0
    reach_m = REACH_M
    mount_xy_m = (0.0, 0.0)
    #: frames measured by every instance (one per shuttle)
    frames = 0

    def __init__(self, build) -> None:
        pass

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        Within5m.frames += len(frames.t_s)
        d = frames.person_xy - frames.pose[frames.person_frame, :2]
        near = np.hypot(d[:, 0], d[:, 1]) <= self.reach_m
        return Measurement(points=PointFrames(frames.t_s, frames.person_xy[near],
                                              frames.person_frame[near]))


@pytest.fixture
def within5m():
    SENSORS.register("within5m", Within5m)
    Within5m.frames = 0
    yield "within5m"
    SENSORS.unregister("within5m")


@pytest.mark.sumo
@pytest.mark.slow
def test_run_with_a_registered_sensor_tracks_only_what_it_sees(tmp_path, within5m, capsys):
    scenario = tmp_path / "toy.toml"
    # no boxes come from this sensor, so every cluster is a track (hit threshold 0)
    scenario.write_text(f'[scenario]\nseed = 2\n[perception]\nmode = "fusion"\n'
                        f'[perception.fusion]\nsensors = ["{within5m}"]\n'
                        f'[perception.fusion.association]\nhit_threshold = 0.0\n')
    out = tmp_path / "out"
    code = main(["run", str(scenario), "--perception", "fusion", "--duration", "120",
                 "--quiet", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    # 120 s at 10 Hz, after the first step
    assert Within5m.frames >= 119 * 10
    tracks = pd.read_csv(out / "tracks.csv")
    poses = pd.read_csv(out / "poses.csv")
    assert len(tracks) and tracks.track_id.nunique() >= 2
    both = tracks.merge(poses, on=["time_s", "vehicle_id"], suffixes=("", "_shuttle"))
    assert len(both) == len(tracks)
    d = np.hypot(both.x_m - both.x_m_shuttle, both.y_m - both.y_m_shuttle)
    # every track point within the sensor's reach of its shuttle (plus the lag of the cluster
    # centres behind the walkers)
    assert d.max() <= REACH_M + 1.0, d.max()
