"""``--perception fusion``: the fusion package's LIDAR + camera pipeline inside the loop.

One :class:`fusion.FusionPerception` per shuttle (its own calibration error and noise).
Perception does not feed back into SUMO, so the bridge buffers each shuttle's snapshots and
hands them over about once per simulated second (``process`` is ~2.5x faster than stepping
every 0.1 s). Tracks are the paper's: a cluster whose accumulated hits reach the threshold is
labelled a pedestrian and its whole trajectory is recorded (``retroactive``), so the track
table is produced when the run ends (:meth:`FusionBridge.finish`). Track ids are unique per
shuttle and the table carries ``vehicle_id``, so the observer counts a track only in its own
shuttle's windows.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from campus_scenario.config import ScenarioConfig
from campus_scenario.demand import cyclist_mask
from campus_scenario.sensing import Pose
from fusion import FusionPerception, place_clutter
from fusion.camera_constants import AGENT_NONPEDESTRIAN, AGENT_PEDESTRIAN
from fusion.perception import sensor_reach_m
from sumo_net.network import PedestrianNetwork
from sumo_net.session import NOBODY, NearbyPersons, stack_nearby

#: Track ids of shuttle k are k * TRACK_ID_STRIDE + the cluster id.
TRACK_ID_STRIDE = 1_000_000
#: Persons this far (m) beyond the pipeline's reach are still subscribed: the sensors sit up to
#: about 1 m from the front bumper and a walker moves about 0.2 m in a step.
REACH_MARGIN_M = 3.0


class FusionBridge:
    """The :class:`campus_scenario.sensing.Perception` of ``--perception fusion``.

    Parameters
    ----------
    cfg : ScenarioConfig
        ``perception.fusion`` is the fusion package's config table; ``perception.clutter``
        the unmapped objects per 100 m of path.
    net : PedestrianNetwork
        Buildings (static map) and paths (where clutter stands).
    rng : numpy.random.Generator
        Clutter and each shuttle's perception draw from children of it.
    """

    def __init__(self, cfg: ScenarioConfig, net: PedestrianNetwork, rng: np.random.Generator):
        self.config = cfg.perception.fusion
        clutter_rng, self._rng = rng.spawn(2)
        lo, hi = cfg.perception.clutter_offset_m
        self.clutter = place_clutter(net, net.buildings, clutter_rng,
                                     density_per_100m=cfg.perception.clutter_per_100m,
                                     offset_m=(lo, hi))
        self.buildings = net.buildings
        self.perceptions: dict[str, FusionPerception] = {}
        self._buf: dict[str, list[tuple]] = {}
        #: cyclists on the paths: their snapshots carry the non-pedestrian kind
        self._cyclists = cfg.walkers.cyclist_share > 0
        self.batch_s = float(self.config.batch_s)
        #: persons farther than this from the shuttle cannot matter: the farthest any sensor
        #: senses (the LIDAR's returns are clustered, and its scans cast, only to
        #: dynamic_means.max_range_m; cameras detect only to camera.max_range_m), plus
        #: REACH_MARGIN_M
        self.candidate_radius_m = float(sensor_reach_m(self.config)) + REACH_MARGIN_M

    def _perception(self, vid: str) -> FusionPerception:
        if vid not in self.perceptions:
            (child,) = self._rng.spawn(1)
            self.perceptions[vid] = FusionPerception.from_config(self.config, self.buildings,
                                                                 self.clutter, child)
            self._buf[vid] = []
        return self.perceptions[vid]

    @property
    def person_of_track(self) -> dict[int, str]:
        """Fusion tracks are not labelled with persons (evaluation matches them by position)."""
        return {}

    def observe(self, t_s: float, vehicle: str, pose: Pose, persons: NearbyPersons) -> None:
        """Buffer one snapshot as SUMO gave it; tracks come from :meth:`finish`."""
        buf = self._buf.get(vehicle)
        if buf is None:
            self._perception(vehicle)
            buf = self._buf[vehicle]
        buf.append((t_s, pose, persons))
        if t_s - buf[0][0] >= self.batch_s:
            self._flush(vehicle)

    def observe_many(self, t_s: np.ndarray, vehicles: np.ndarray, poses: np.ndarray,
                     counts: np.ndarray, ids: Sequence[str], xy: np.ndarray, speed: np.ndarray,
                     yaw: np.ndarray) -> None:
        """:meth:`observe` of many snapshots at once, in step order (the arrays of
        :meth:`campus_scenario.oracle.OraclePerception.observe_many`, a row for every step
        of every shuttle, also with nobody near): the same buffers and hand-overs."""
        end = np.cumsum(counts)
        ids = list(ids)
        for k, (t, vid) in enumerate(zip(t_s.tolist(), vehicles.tolist(), strict=True)):
            b, e = int(end[k]) - int(counts[k]), int(end[k])
            self.observe(t, vid, tuple(poses[k].tolist()),
                         NearbyPersons(ids[b:e], xy[b:e], speed[b:e], yaw[b:e]) if e > b
                         else NOBODY)

    def _flush(self, vid: str) -> None:
        """Hand the buffered snapshots over, their persons converted in one go (the same
        values as converting each step's on its own)."""
        buf = self._buf[vid]
        if buf:
            ids, xy, speed, yaw = stack_nearby([b[2] for b in buf])
            vxy = np.column_stack([speed * np.cos(yaw), speed * np.sin(yaw)])
            kind = None
            if self._cyclists:  # cyclists: sensed by the LIDAR, mostly rejected by cameras
                kind = np.where(cyclist_mask(ids), AGENT_NONPEDESTRIAN,
                                AGENT_PEDESTRIAN).astype(np.int8)
            self.perceptions[vid].process_rows([b[0] for b in buf], [b[1] for b in buf],
                                               [len(b[2]) for b in buf], ids, xy, vxy,
                                               online=False, person_kind=kind)
            buf.clear()

    def finish(self) -> pd.DataFrame:
        """Confirmed tracks of every shuttle: time_s, track_id, x_m, y_m, vx_mps, vy_mps,
        vehicle_id."""
        frames = []
        for k, (vid, p) in enumerate(self.perceptions.items()):
            self._flush(vid)
            rows = p.tracks_table(retroactive=True)
            rows["track_id"] = rows["track_id"].astype(np.int64) + k * TRACK_ID_STRIDE
            rows["vehicle_id"] = vid
            frames.append(rows)
        cols = ["time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps", "vehicle_id"]
        if not frames:
            return pd.DataFrame({c: [] for c in cols})
        df = pd.concat(frames, ignore_index=True)[cols]
        return df.sort_values(["time_s", "track_id"], kind="stable").reset_index(drop=True)


def make_fusion_perception(cfg: ScenarioConfig, net: PedestrianNetwork,
                           rng: np.random.Generator) -> Any:
    """The fusion perception of a run (see :class:`FusionBridge`)."""
    return FusionBridge(cfg, net, rng)
