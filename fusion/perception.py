"""Fusion perception: LIDAR + cameras -> static filter -> Dynamic Means -> MLF/DF -> tracks.

Contract with the co-simulation loop
------------------------------------
One :class:`FusionPerception` per shuttle (each has its own calibration error and noise).
Per SUMO step the loop passes the shuttle's *true front-bumper pose* and the persons near it::

    perception = FusionPerception.from_config(config, buildings, clutter, rng)
    for each SUMO step:
        tracks = perception.step(t_s, pose, person_ids, person_xy, person_vxy)
    rows = perception.tracks_table()          # retroactive confirmed tracks, for tracks.csv

- ``t_s``: simulation time (s), strictly increasing; ``pose``: ``(x_m, y_m, yaw_rad)`` of the
  front bumper in the map frame (yaw CCW from +x); ``person_ids``: (n,) str array;
  ``person_xy``, ``person_vxy``: (n, 2) positions (m) and velocities (m/s) of the persons that
  could be in range (the ~55 m context subscription; anyone farther than the 50 m LIDAR range
  is ignored anyway).
- Sensors run on their own clocks: frames at ``k / rate_hz`` (integer k) of each sensor
  (LIDAR ``lidar.rate_hz``, cameras ``camera.rate_hz``). A call for ``t_s`` processes every
  sensor frame in ``(t_prev, t_s]``, with shuttle pose (yaw unwrapped) and persons linearly
  interpolated between the two snapshots; a person present in only one snapshot is
  extrapolated from it with its velocity. The first call only records its snapshot.
- ``step`` returns the *online* :class:`~fusion.tracker.Tracks` at ``t_s``: clusters observed
  in a point (LIDAR) frame in ``(t_prev, t_s]`` whose accumulated hits (of ``fusion.method``) have
  reached ``fusion.hit_threshold``. Track ids are Dynamic Means cluster ids (ints, unique per
  perception object).
- :meth:`FusionPerception.process` takes many snapshots at once and is the same computation
  in larger vectorised batches (up to ``batch_s`` of sensor time each): perception does not
  feed back into SUMO, so the loop should collect snapshots and call it every simulated
  second or so (each call has a fixed cost). Without noise both give
  identical output; with noise the random streams are consumed per batch, so the same seed
  and the same calling pattern give the same output, byte for byte.
- Several shuttles: one perception per shuttle, each with its own ``rng`` child; track ids are
  unique per perception only (offset or prefix them per vehicle).
- :meth:`FusionPerception.tracks_table` gives rows ``time_s, track_id, x_m, y_m, vx_mps,
  vy_mps`` at the SUMO step times. With ``retroactive=True`` (the paper: "clusters that have
  accumulated high enough hit counts are labeled as pedestrians and the cluster trajectories
  are recorded") a confirmed cluster's whole trajectory is output, else only from the moment
  it is confirmed. :meth:`history` has every cluster (confirmed or not) with cumulative hits
  of both MLF and DF, which is what the ROC sweep needs; :meth:`truth_table` has, per step,
  each person's position and how many LIDAR returns it produced (who was sensed).
- Localization is emulated as pose error (:mod:`fusion.localization`), used for the LIDAR
  transform, the static filter and the camera projection. Randomness only from ``rng``
  (children spawned in :meth:`FusionPerception.from_config`).

Composition
-----------
The pipeline is assembled from its parts, each usable alone: a sequence of sensors (anything
with the :class:`fusion.sensors.Sensor` interface: the
:class:`~fusion.lidar.LidarSensor` around a :class:`~fusion.lidar.Lidar`, the
:class:`~fusion.camera.CameraSensor` around a :class:`~fusion.camera.CameraRig`, or a user's
own), the static filter (an :class:`~fusion.static_map.OccupancyGrid`), the clusterer
(:class:`~fusion.dynamic_means.DynamicMeans`), the associators (MLF, DF), the
:class:`~fusion.tracker.HitTracker`, the :class:`~fusion.localization.LocalizationError` and
the :class:`~fusion.world.StaticWorld`. :meth:`FusionPerception.from_config` builds them all
from a :class:`~fusion.config.FusionPerceptionConfig`, the sensors by their names in
``config.sensors`` (:data:`fusion.sensors.SENSORS`). Per batch every sensor measures the
world's state at its frame times; the points of all point sensors are clustered frame by
frame (frames of several sensors at one time are one frame), and every box is fused with the
clusters of the latest point frame at or before it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from shapely.geometry import Polygon

from fusion.association import (
    Associator,
    alignment_distance,
    centre_distance,
    pair_boxes_with_clusters,
)
from fusion.association_rules import build_associators
from fusion.camera import Calibration
from fusion.camera_constants import AGENT_PEDESTRIAN
from fusion.config import CameraConfig, FusionPerceptionConfig, StaticMapConfig
from fusion.dynamic_means import CompiledDynamicMeans, DynamicMeans, scan_blobs
from fusion.frames import mount_pose
from fusion.localization import LocalizationError
from fusion.sensors import (
    SENSORS,
    BearingBoxes,
    PointFrames,
    Sensor,
    SensorBuild,
    SensorFrames,
    WorldState,
)
from fusion.static_map import OccupancyGrid, rasterize
from fusion.tracker import HitEvents, HitTracker, Tracks
from fusion.world import Clutter, StaticWorld

#: Tolerance (in frames) when turning times into sensor frame indices: ``k / rate * rate`` can
#: land a rounding error below the integer ``k``.
_FRAME_TOL = 1e-9
#: Two snapshots this close in time (s) still count as one batch of ``batch_s``.
_TIME_TOL_S = 1e-9
#: Extra radius (m) of the static world kept around the reference sensor for a batch: the
#: other sensors range from their own mounts (the default cameras sit 0.8 m behind the LIDAR).
_CULL_MARGIN_M = 1.0


#: Static maps already rasterised in this process, by (buildings, static-map config): a study
#: runs many perceptions on one map, and rasterising it costs a fifth of a second.
_STATIC_MAPS: dict[tuple, OccupancyGrid] = {}
#: At most this many maps are kept.
_STATIC_MAPS_KEPT = 4


def _static_map(buildings: tuple[Polygon, ...], config: StaticMapConfig) -> OccupancyGrid:
    """:func:`fusion.static_map.rasterize` of ``buildings``, once per process (the same grid:
    the perception only reads it)."""
    key = (buildings, config)
    grid = _STATIC_MAPS.get(key)
    if grid is None:
        grid = rasterize(buildings, config)
        if len(_STATIC_MAPS) >= _STATIC_MAPS_KEPT:
            _STATIC_MAPS.pop(next(iter(_STATIC_MAPS)))
        _STATIC_MAPS[key] = grid
    return grid


def default_associators(config: FusionPerceptionConfig) -> dict[str, Associator]:
    """DF and MLF built from ``config.association``, in that order, and the confirming
    ``association.method`` after them when it is another rule
    (:func:`fusion.association_rules.build_associators`)."""
    return build_associators(config)


def build_sensors(config: FusionPerceptionConfig, rng: np.random.Generator,
                  compiled: bool = True) -> tuple[list[Sensor], np.random.Generator]:
    """The sensors of ``config.sensors``, built by their :data:`fusion.sensors.SENSORS`
    factories from children of ``rng``.

    Parameters
    ----------
    config : FusionPerceptionConfig
    rng : numpy.random.Generator
        The perception's root: one child per sensor in order and one for the localization
        error are spawned first; the factories spawn any further ones, in order.
    compiled : bool

    Returns
    -------
    sensors : list of Sensor
    localization_rng : numpy.random.Generator
        The localization error's child.
    """
    factories = [SENSORS.get(name) for name in config.sensors]
    *own, r_loc = rng.spawn(len(factories) + 1)
    return [make(SensorBuild(config, r, rng.spawn, compiled))
            for make, r in zip(factories, own, strict=True)], r_loc


def sensor_reach_m(config: FusionPerceptionConfig) -> float:
    """Farthest distance any sensor of ``config`` senses (m): what a loop that hands the
    perception only the persons near the vehicle must reach (the sensors are built with a
    throwaway generator to ask them)."""
    sensors, _ = build_sensors(config, np.random.default_rng(0), compiled=False)
    return max(s.reach_m for s in sensors)


def _as_str(ids) -> np.ndarray:
    """Person ids as a 1-D str array (no copy when they already are one)."""
    a = np.asarray(ids)
    return (a if a.dtype.kind == "U" else a.astype(str)).reshape(-1)


def _frame_times(t0: float, t1: float, rate: float) -> tuple[np.ndarray, np.ndarray]:
    """Indices ``k`` and times ``k / rate`` of the sensor frames in ``(t0, t1]``."""
    k0 = int(np.floor(t0 * rate + _FRAME_TOL)) + 1
    k1 = int(np.floor(t1 * rate + _FRAME_TOL))
    k = np.arange(k0, k1 + 1, dtype=np.int64)
    return k, k / rate


@dataclass(frozen=True)
class _SnapshotBatch:
    """Consecutive snapshots as arrays over the union of their persons.

    ``t`` (s,) step times; ``pose`` (s, 3) with yaw unwrapped; ``person_id`` (n,) sorted ids;
    ``xy``, ``vxy`` (n, s, 2); ``present`` (n, s) bool; ``kind`` (n,) agent kind
    (:data:`fusion.camera_constants.AGENT_PEDESTRIAN` unless the snapshots say otherwise).
    """

    t: np.ndarray
    pose: np.ndarray
    person_id: np.ndarray
    xy: np.ndarray
    vxy: np.ndarray
    present: np.ndarray
    kind: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.kind is None:
            object.__setattr__(self, "kind", np.zeros(len(self.person_id), np.int8))

    @staticmethod
    def of(snaps: list[tuple], compiled: bool = False) -> _SnapshotBatch:
        """The batch of ``snaps`` (``compiled``: unwrap and fill in compiled loops); a
        snapshot ``(t, pose, ids, xy, vxy)`` may carry a sixth item, its agents' kinds."""
        t = np.array([s[0] for s in snaps])
        pose = np.array([s[1] for s in snaps])
        if compiled:
            from fusion.kernels.snapshots import fill, unwrap

            pose[:, 2] = pose[0, 2] + unwrap(pose[:, 2] - pose[0, 2])
        else:
            pose[:, 2] = pose[0, 2] + np.unwrap(pose[:, 2] - pose[0, 2])
        # np.unique over the snapshots' ids with return_inverse, by a set and a dict (the
        # same order: str and numpy unicode arrays both compare by code point). Ids come as
        # str arrays (:meth:`FusionPerception.process`) or lists of str (``process_rows``,
        # whose ids array then is as wide as its longest id, as a concatenation would be).
        if any(isinstance(s[2], list) for s in snaps):
            ids = [p for s in snaps for p in (s[2] if isinstance(s[2], list) else s[2].tolist())]
            widths = [s[2].dtype for s in snaps if not isinstance(s[2], list)]
        else:
            all_ids = np.concatenate([s[2] for s in snaps]) if snaps else np.zeros(0, str)
            ids, widths = all_ids.tolist(), [all_ids.dtype]
        order = sorted(set(ids))
        row = {p: i for i, p in enumerate(order)}
        uid = np.array(order, dtype=str)
        if widths:
            uid = uid.astype(np.result_type(uid, *widths), copy=False)
        inv = np.array([row[p] for p in ids], dtype=np.int64)
        npers, ns = len(uid), len(t)
        kind = np.zeros(npers, np.int8)
        if any(len(s) > 5 and s[5] is not None for s in snaps):
            kind[inv] = np.concatenate([
                np.zeros(len(s[2]), np.int8) if len(s) < 6 or s[5] is None
                else np.asarray(s[5], np.int8).reshape(-1) for s in snaps])
        if compiled:
            xy, vxy, present = fill(npers, np.array([len(s[2]) for s in snaps], np.int64), inv,
                                    np.concatenate([s[3] for s in snaps]),
                                    np.concatenate([s[4] for s in snaps]))
            return _SnapshotBatch(t, pose, uid, xy, vxy, present, kind)
        col = np.repeat(np.arange(ns), [len(s[2]) for s in snaps])
        xy = np.zeros((npers, ns, 2))
        vxy = np.zeros((npers, ns, 2))
        present = np.zeros((npers, ns), bool)
        xy[inv, col] = np.concatenate([s[3] for s in snaps])
        vxy[inv, col] = np.concatenate([s[4] for s in snaps])
        present[inv, col] = True
        return _SnapshotBatch(t, pose, uid, xy, vxy, present, kind)

    @property
    def n_out(self) -> int:
        """Output steps of the batch (every snapshot but the first, which is the previous
        batch's last)."""
        return len(self.t) - 1

    def output_step(self, times: np.ndarray) -> np.ndarray:
        """Output step (0..n_out-1) whose interval ``(t[j], t[j+1]]`` holds each time."""
        return np.searchsorted(self.t, times, "left") - 1

    def at(self, times: np.ndarray, compiled: bool = False) -> tuple[
            np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Vehicle pose and persons interpolated at sensor frame times (``compiled``: one
        compiled loop, :func:`fusion.kernels.snapshots.interpolate`, same values).

        Returns
        -------
        pose : (f, 3) float array
            Vehicle pose per frame.
        frame, person : (r,) int arrays
            Frame and person row (into ``person_id``) of every person present at either end
            of the frame's snapshot interval.
        xy, vxy : (r, 2) float arrays
            Their positions (m) and velocities (m/s).
        """
        if compiled:
            from fusion.kernels.snapshots import interpolate

            return interpolate(self.t, self.pose, self.xy, self.vxy, self.present,
                               np.ascontiguousarray(times, np.float64))
        t, x, v = self.t, self.xy, self.vxy
        j = np.clip(np.searchsorted(t, times, "left") - 1, 0, len(t) - 2)
        w = (times - t[j]) / (t[j + 1] - t[j])
        pose = self.pose[j] * (1 - w)[:, None] + self.pose[j + 1] * w[:, None]
        a = self.present[:, j]
        b = self.present[:, j + 1]
        dt0 = (times - t[j])[None, :, None]
        dt1 = (t[j + 1] - times)[None, :, None]
        wx = w[None, :, None]
        xy = np.where((a & b)[..., None], x[:, j] * (1 - wx) + x[:, j + 1] * wx,
                      np.where(b[..., None], x[:, j + 1] - v[:, j + 1] * dt1,
                               x[:, j] + v[:, j] * dt0))
        vxy = np.where(b[..., None], v[:, j + 1], v[:, j])
        p_i, f_i = np.nonzero(a | b)
        return pose, f_i, p_i, xy[p_i, f_i], vxy[p_i, f_i]


@dataclass(frozen=True)
class _ClusterRows:
    """Clusters observed in a run of point frames: the frame's number ``k`` (point frames
    counted over the perception's life), ``id``, ``xy``, ``vxy`` and point count ``n``, one
    row per (frame, cluster), frames in order."""

    k: np.ndarray
    id: np.ndarray
    xy: np.ndarray
    vxy: np.ndarray
    n: np.ndarray

    @staticmethod
    def empty() -> _ClusterRows:
        """No rows."""
        z = np.zeros(0, np.int64)
        return _ClusterRows(z, z, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0))

    def last_frame(self) -> _ClusterRows:
        """The rows of the last frame (all rows if empty)."""
        if not len(self.k):
            return self
        m = self.k == self.k[-1]
        return _ClusterRows(self.k[m], self.id[m], self.xy[m], self.vxy[m], self.n[m])


class FusionPerception:
    """The paper's pedestrian tracker on one shuttle (see the module docstring for the loop).

    Parameters
    ----------
    sensors : sequence of Sensor
        The vehicle's sensors (:class:`fusion.sensors.Sensor`, each with its own noise
        generator), measured in this order; their points are clustered, their boxes fused
        with the clusters. The first is the reference sensor: its frames are the
        localization error's grid, the static world is culled around its mount, and the
        truth and sensor tables measure from it.
    static_filter : OccupancyGrid
        Static map: point sensors drop their points in occupied cells before clustering.
    clusterer : DynamicMeans
        Clusters the points frame by frame.
    associators : mapping of str to Associator
        Fusion methods whose hits are accumulated side by side (the tracker's ``methods``).
    tracker : HitTracker
        Accumulates hits, confirms tracks, keeps the history.
    localization : LocalizationError
        The believed-minus-true pose error.
    world : StaticWorld
        Everything static the sensors see (buildings and clutter).
    noise : bool
        False turns off the sensors' random errors (see ``FusionPerceptionConfig.noise``).
    batch_s : float
        Longest stretch of sensor time processed in one vectorised batch (s).
    compiled : bool
        Compiled kernels (:mod:`fusion.kernels`) for the pipeline's own hot paths (snapshot
        interpolation, pairing, truth rows), or numpy; the same output.
    box_halfwidth_m : float
        Half-width of a cluster's silhouette in the alignment distance of eq. 1 (m)
        (``camera.person_halfwidth_m``).
    box_range_m : float
        Box-cluster pairs farther apart than this give no hits (m) (``camera.max_range_m``).
    """

    def __init__(
        self,
        sensors: Sequence[Sensor],
        static_filter: OccupancyGrid,
        clusterer: DynamicMeans,
        associators: Mapping[str, Associator],
        tracker: HitTracker,
        localization: LocalizationError,
        world: StaticWorld,
        *,
        noise: bool = True,
        batch_s: float = 1.0,
        compiled: bool = False,
        box_halfwidth_m: float = CameraConfig.person_halfwidth_m,
        box_range_m: float = CameraConfig.max_range_m,
    ) -> None:
        if not sensors:
            raise ValueError("FusionPerception: at least one sensor is needed")
        self.sensors = tuple(sensors)
        self.static_filter = static_filter
        self.clusterer = clusterer
        self.associators = dict(associators)
        self.tracker = tracker
        self.localization = localization
        self.world = world
        self.noise = noise
        self.batch_s = batch_s
        self.compiled = compiled
        self.box_halfwidth_m = box_halfwidth_m
        self.box_range_m = box_range_m
        self._prev: tuple | None = None
        # Clusters of the last point frame of the previous batch: boxes taken before the next
        # point frame are fused with them.
        self._carry = _ClusterRows.empty()
        self._n_point_frames = 0
        self._truth: list[tuple[np.ndarray, ...]] = []
        self._sensor: list[np.ndarray] = []
        self.n_lidar_frames = 0
        self.n_camera_frames = 0

    @classmethod
    def from_config(
        cls,
        config: FusionPerceptionConfig,
        buildings: Sequence[Polygon],
        clutter: Clutter | None = None,
        rng: np.random.Generator | None = None,
        associators: Mapping[str, Associator] | None = None,
        compiled: bool = True,
    ) -> FusionPerception:
        """The pipeline of ``config`` on a map.

        Parameters
        ----------
        config : FusionPerceptionConfig
            Sensors (``config.sensors``, built by their :data:`fusion.sensors.SENSORS`
            factories), filters and fusion parameters.
        buildings : sequence of shapely.Polygon
            Mapped static obstacles: seen by the sensors and in the static map.
        clutter : Clutter, optional
            Unmapped static objects: seen by the sensors, not in the static map.
        rng : numpy.random.Generator
            Root generator of this perception: one child per sensor in order, then one for
            the localization error; further children go to the sensors that ask for them
            (the camera: its calibration error, then its detector's streaks), in order.
        associators : mapping of str to Associator, optional
            Default :func:`default_associators`; ``config.association.method`` names the one that
            confirms online tracks.
        compiled : bool
            Compiled kernels (:mod:`fusion.kernels`) for the hot paths, or the numpy
            reference implementations; both give the same output, bit for bit.

        Raises
        ------
        FusionConfigError
            ``config.association.method`` is not one of the associators.
        """
        if rng is None:
            raise ValueError("FusionPerception.from_config: rng (a numpy Generator) is required")
        assoc = dict(associators or default_associators(config))
        dm = (CompiledDynamicMeans if compiled else DynamicMeans)(config.dynamic_means)
        a = config.association
        tracker = HitTracker(list(assoc), a.method, a.hit_threshold, compiled=compiled,
                             decay_s=a.hit_decay_s)
        sensors, r_loc = build_sensors(config, rng, compiled)
        return cls(
            sensors,
            _static_map(tuple(buildings), config.static_map),
            dm,
            assoc,
            tracker,
            LocalizationError(config.localization, r_loc, config.noise, compiled=compiled),
            StaticWorld.build(tuple(buildings), clutter),
            noise=config.noise,
            batch_s=config.batch_s,
            compiled=compiled,
            box_halfwidth_m=config.camera.person_halfwidth_m,
            box_range_m=config.camera.max_range_m,
        )

    @property
    def calibration(self) -> Calibration:
        """The true-minus-nominal calibration of the first sensor that has one (the camera
        rig's)."""
        for s in self.sensors:
            cal = getattr(s, "calibration", None)
            if cal is not None:
                return cal
        raise AttributeError("FusionPerception.calibration: no sensor has a calibration")

    # ----------------------------------------------------------------- public API
    def step(
        self,
        t_s: float,
        pose: Sequence[float],
        person_ids: np.ndarray,
        person_xy: np.ndarray,
        person_vxy: np.ndarray,
        person_kind: np.ndarray | None = None,
    ) -> Tracks:
        """Process the sensor frames since the previous call; return the online tracks.

        Parameters
        ----------
        t_s : float
            Simulation time (s).
        pose : (3,) floats
            True front-bumper pose x (m), y (m), yaw (rad, CCW from +x).
        person_ids : (n,) str array
        person_xy : (n, 2) float array
            True positions (m).
        person_vxy : (n, 2) float array
            True velocities (m/s).
        person_kind : (n,) int array, optional
            :data:`~fusion.camera_constants.AGENT_PEDESTRIAN` (default) or
            :data:`~fusion.camera_constants.AGENT_NONPEDESTRIAN` (a cyclist: sensed and
            occluding like a walker, mostly rejected by the person detector, never in the
            truth table).

        Returns
        -------
        Tracks
            Confirmed tracks observed since the previous call.
        """
        out = self.process([t_s], [pose], [person_ids], [person_xy], [person_vxy],
                           None if person_kind is None else [person_kind])
        return out[-1]

    def process(
        self,
        times_s: Sequence[float],
        poses: Sequence[Sequence[float]],
        person_ids: Sequence[np.ndarray],
        person_xy: Sequence[np.ndarray],
        person_vxy: Sequence[np.ndarray],
        person_kind: Sequence[np.ndarray] | None = None,
    ) -> list[Tracks]:
        """Process many SUMO steps at once (same result as calling :meth:`step` for each).

        Parameters
        ----------
        times_s : (s,) floats
            Step times (s), increasing, after any earlier call's.
        poses : (s, 3) floats
            True front-bumper poses.
        person_ids, person_xy, person_vxy : sequences of length s
            Per step, as in :meth:`step`.
        person_kind : sequence of length s, optional
            Per step, as in :meth:`step` (an agent keeps its kind).

        Returns
        -------
        list of Tracks
            Online tracks at every step time.

        Raises
        ------
        ValueError
            A time is not after the previous one.
        """
        times = np.asarray(times_s, float).reshape(-1)
        poses_a = np.asarray(poses, float).reshape(-1, 3)
        snaps = [
            (float(times[i]), poses_a[i], _as_str(person_ids[i]),
             np.asarray(person_xy[i], float).reshape(-1, 2),
             np.asarray(person_vxy[i], float).reshape(-1, 2),
             None if person_kind is None else np.asarray(person_kind[i], np.int8))
            for i in range(len(times))
        ]
        return self._process(snaps)

    def process_rows(
        self,
        times_s: Sequence[float],
        poses: Sequence[Sequence[float]],
        counts: Sequence[int],
        person_ids: Sequence[str],
        person_xy: np.ndarray,
        person_vxy: np.ndarray,
        online: bool = True,
        person_kind: np.ndarray | None = None,
    ) -> list[Tracks]:
        """:meth:`process` with the steps' persons stacked: the same result, with one array
        per quantity instead of small arrays per step (what a loop that buffers SUMO's
        results hands over most cheaply).

        Parameters
        ----------
        times_s : (s,) floats
            Step times (s), increasing, after any earlier call's.
        poses : (s, 3) floats
            True front-bumper poses.
        counts : (s,) ints
            Persons of each step: step ``i`` has the next ``counts[i]`` rows.
        person_ids : sequence of str, length sum(counts)
            Person ids, step by step.
        person_xy, person_vxy : (sum(counts), 2) float arrays
            True positions (m) and velocities (m/s), step by step.
        online : bool
            False: make no online tracks and return an empty list (the history and the
            tables are the same), for a caller that reads only :meth:`tracks_table`.
        person_kind : (sum(counts),) int array, optional
            Each row's agent kind, as in :meth:`step` (default: all pedestrians).

        Returns
        -------
        list of Tracks
            Online tracks at every step time (none when not ``online``).
        """
        times = np.asarray(times_s, float).reshape(-1)
        poses_a = np.asarray(poses, float).reshape(-1, 3)
        ids = list(person_ids)
        xy = np.asarray(person_xy, float).reshape(-1, 2)
        vxy = np.asarray(person_vxy, float).reshape(-1, 2)
        ends = np.cumsum(np.asarray(counts, np.int64)).tolist()
        if len(ends) != len(times) or (ends and ends[-1] != len(ids)):
            raise ValueError(f"FusionPerception.process_rows: {len(times)} steps with "
                             f"{ends[-1] if ends else 0} rows in counts, got {len(ids)} ids")
        kind = None if person_kind is None else np.asarray(person_kind, np.int8).reshape(-1)
        if kind is not None and len(kind) != len(ids):
            raise ValueError(f"FusionPerception.process_rows: {len(kind)} kinds for "
                             f"{len(ids)} ids")
        snaps, a = [], 0
        for i, b in enumerate(ends):
            snaps.append((float(times[i]), poses_a[i], ids[a:b], xy[a:b], vxy[a:b],
                          None if kind is None else kind[a:b]))
            a = b
        return self._process(snaps, online)

    def _process(self, snaps: list[tuple], online: bool = True) -> list[Tracks]:
        """The batches of ``snaps`` (``(t, pose, ids, xy, vxy, kind)`` per step)."""
        results: list[Tracks] = []
        i = 0
        if self._prev is None and snaps:
            self._prev = snaps[0]
            if online:
                results.append(Tracks.empty(snaps[0][0]))
            i = 1
        while i < len(snaps):
            t0 = self._prev[0]
            j = i
            while j + 1 < len(snaps) and snaps[j + 1][0] - t0 <= self.batch_s + _TIME_TOL_S:
                j += 1
            if snaps[i][0] <= t0:
                raise ValueError(f"FusionPerception: times must increase, got {snaps[i][0]} "
                                 f"after {t0}")
            batch = _SnapshotBatch.of([self._prev, *snaps[i:j + 1]], self.compiled)
            results.extend(self._batch(batch, online))
            self._prev = snaps[j]
            i = j + 1
        return results

    def history(self) -> pd.DataFrame:
        """Every cluster observed at every step time, with cumulative hits per method.

        Columns ``time_s, track_id, x_m, y_m, vx_mps, vy_mps, n_points`` and ``hits_<name>``
        for each associator (cumulative up to that step).
        """
        return self.tracker.history()

    def final_hits(self, method: str | None = None) -> np.ndarray:
        """Total hits per cluster id so far (index = track id) for one associator."""
        return self.tracker.final_hits(method)

    def tracks_table(
        self,
        threshold: float | None = None,
        method: str | None = None,
        retroactive: bool = True,
    ) -> pd.DataFrame:
        """Confirmed tracks as rows ``time_s, track_id, x_m, y_m, vx_mps, vy_mps``
        (see :meth:`fusion.tracker.HitTracker.tracks_table`)."""
        return self.tracker.tracks_table(threshold, method, retroactive)

    def truth_table(self) -> pd.DataFrame:
        """Per step time, each candidate person: ``time_s, person_id, x_m, y_m, lidar_returns,
        range_m``.

        ``lidar_returns`` counts the beams that truly hit the person in the step's LIDAR frames;
        ``range_m`` is the distance from the LIDAR at the step time (m).
        """
        if not self._truth:
            return pd.DataFrame({"time_s": [], "person_id": [], "x_m": [], "y_m": [],
                                 "lidar_returns": [], "range_m": []})
        t = np.concatenate([a[0] for a in self._truth])
        pid = np.concatenate([a[1] for a in self._truth])
        xy = np.concatenate([a[2] for a in self._truth])
        nr = np.concatenate([a[3] for a in self._truth])
        rr = np.concatenate([a[4] for a in self._truth])
        return pd.DataFrame({"time_s": t, "person_id": pid, "x_m": xy[:, 0], "y_m": xy[:, 1],
                             "lidar_returns": nr, "range_m": rr})

    def sensor_table(self) -> pd.DataFrame:
        """True LIDAR pose per step time: ``time_s, x_m, y_m, yaw_rad``."""
        a = np.vstack(self._sensor) if self._sensor else np.zeros((0, 4))
        return pd.DataFrame({"time_s": a[:, 0], "x_m": a[:, 1], "y_m": a[:, 2],
                             "yaw_rad": a[:, 3]})

    # ----------------------------------------------------------------- one batch
    def _batch(self, batch: _SnapshotBatch, online: bool = True) -> list[Tracks]:
        """Every sensor frame between a batch's first and last snapshot, in named steps."""
        times = [_frame_times(batch.t[0], batch.t[-1], s.rate_hz)[1] for s in self.sensors]
        errors = self._pose_errors(times)
        states = [batch.at(t, self.compiled) for t in times]
        state = WorldState(batch.t, batch.person_id, batch.kind,
                           self._world_near(states[0][0], times[0]), self.static_filter,
                           self.noise, self.compiled)
        measured = [
            sensor.measure(state, SensorFrames(t, pose, err, pf, prow, pxy, pvxy))
            for sensor, t, err, (pose, pf, prow, pxy, pvxy)
            in zip(self.sensors, times, errors, states, strict=True)
        ]
        points = [m.points for m in measured if m.points is not None]
        boxes = [m.boxes for m in measured if m.boxes is not None and len(m.boxes.t_s)]
        frame_t, clusters = self._cluster(points)
        self.n_lidar_frames += len(frame_t)
        self.n_camera_frames += sum(len(b.t_s) for b in boxes)
        self._record_truth(batch, points)
        events = self._hits(batch, boxes, frame_t, clusters)
        base = self._n_point_frames
        self._n_point_frames += len(frame_t)
        if len(clusters.k):
            self._carry = clusters.last_frame()
        obs_step = (batch.output_step(frame_t)[clusters.k - base] if len(clusters.k)
                    else np.zeros(0, np.int64))
        return self.tracker.update(batch.t[1:], obs_step, clusters.id, clusters.xy,
                                   clusters.vxy, clusters.n, self.clusterer.n_ids, events,
                                   online)

    def _pose_errors(self, times: list[np.ndarray]) -> list[np.ndarray]:
        """Localization error at every sensor's frame times: the reference sensor's frames
        are the error's grid, the others' are interpolated in it."""
        rest = times[1:]
        if not rest:
            return [self.localization.sample(times[0], np.zeros(0))[0]]
        if len(rest) == 1:
            return list(self.localization.sample(times[0], rest[0]))
        grid_err, query_err = self.localization.sample(times[0], np.concatenate(rest))
        return [grid_err, *np.split(query_err, np.cumsum([len(t) for t in rest])[:-1])]

    def _world_near(self, pose: np.ndarray, t: np.ndarray) -> StaticWorld:
        """The static world within every sensor's reach of the reference sensor's true mount
        positions at its frames (the whole world if it has none)."""
        if not len(t):
            return self.world
        mx, my = self.sensors[0].mount_xy_m
        true = mount_pose(pose, mx, my, self.compiled)
        reach = max(s.reach_m for s in self.sensors)
        return self.world.near(true[:, :2], reach + _CULL_MARGIN_M, self.compiled)

    def _cluster(self, points: list[PointFrames]) -> tuple[np.ndarray, _ClusterRows]:
        """Dynamic Means frame by frame over the batch's points: the frames (every point
        sensor's, merged by time) and the clusters observed in them, keyed by point frame
        number (counted over the perception's life)."""
        dmc = self.clusterer.config
        items = []
        for m in points:
            if dmc.use_blobs and m.beam is not None:
                bf, sums, cnts, sse, _ = scan_blobs(m.xy, m.frame, m.beam, dmc.blob_gap_m,
                                                    0.5 * np.sqrt(dmc.lambda_m2), m.origin_xy,
                                                    m.beam_step_rad)
            else:
                bf, sums, cnts, sse = m.frame, m.xy, np.ones(len(m.xy)), np.zeros(len(m.xy))
            if len(bf) > 1 and (np.diff(bf) < 0).any():
                # a sensor that lists its points agent by agent: frame by frame instead
                order = np.argsort(bf, kind="stable")
                bf, sums, cnts, sse = bf[order], sums[order], cnts[order], sse[order]
            items.append((m.t_s, bf, sums, cnts, sse))
        if len(items) == 1:
            frame_t, bf, sums, cnts, sse = items[0]
        elif items:
            # Frames of several point sensors at the same time are one frame; within a frame
            # the sensors' items keep the sensors' order.
            frame_t, inv = np.unique(np.concatenate([i[0] for i in items]),
                                     return_inverse=True)
            starts = np.cumsum([0] + [len(i[0]) for i in items])
            bf = np.concatenate([inv[s + i[1]] for s, i in zip(starts, items, strict=False)])
            order = np.argsort(bf, kind="stable")
            bf = bf[order]
            sums = np.concatenate([i[2] for i in items])[order]
            cnts = np.concatenate([i[3] for i in items])[order]
            sse = np.concatenate([i[4] for i in items])[order]
        else:
            frame_t, bf = np.zeros(0), np.zeros(0, np.int64)
            sums, cnts, sse = np.zeros((0, 2)), np.zeros(0), np.zeros(0)
        bounds = np.searchsorted(bf, np.arange(len(frame_t) + 1))
        f, ids, xy, vxy, n = self.clusterer.cluster_frames(frame_t, bounds, sums, cnts, sse)
        return frame_t, _ClusterRows(self._n_point_frames + f, ids, xy, vxy, n)

    def _record_truth(self, batch: _SnapshotBatch, points: list[PointFrames]) -> None:
        """Per output step: each person's position, returns and range from the reference
        sensor (evaluation)."""
        n_out, npers = batch.n_out, len(batch.person_id)
        ret = None
        for m in points:
            if m.person_returns is not None:
                ret = m.person_returns if ret is None else ret + m.person_returns
        if ret is None:
            ret = np.zeros((npers, n_out), np.int64)
        mx, my = self.sensors[0].mount_xy_m
        lid = mount_pose(batch.pose, mx, my, self.compiled)
        sensor = np.empty((n_out, 4))
        sensor[:, 0] = batch.t[1:]
        sensor[:, 1:] = lid[1:]
        self._sensor.append(sensor)
        if self.compiled:
            from fusion.kernels.lidar import truth_rows

            tt, rows, xy, ret_r, rr = truth_rows(batch.present, batch.kind, AGENT_PEDESTRIAN,
                                                 batch.xy, lid, batch.t, ret)
            self._truth.append((tt, batch.person_id[rows], xy, ret_r, rr))
            return
        # Step by step, the pedestrians present at each step (ascending rows).
        step, rows = np.nonzero(batch.present[:, 1:].T)
        if (batch.kind != AGENT_PEDESTRIAN).any():
            ped = batch.kind[rows] == AGENT_PEDESTRIAN
            step, rows = step[ped], rows[ped]
        xy = batch.xy[rows, step + 1]
        rr = np.hypot(xy[:, 0] - lid[step + 1, 0], xy[:, 1] - lid[step + 1, 1])
        self._truth.append((batch.t[1:][step], batch.person_id[rows], xy, ret[rows, step], rr))

    def _hits(self, batch: _SnapshotBatch, boxes: list[BearingBoxes], frame_t: np.ndarray,
              clusters: _ClusterRows) -> dict[str, HitEvents]:
        """The batch's boxes (of every box sensor with frames) fused with the clusters: hits
        per associator."""
        if not boxes:
            return {}
        if len(boxes) == 1:
            b = boxes[0]
            box_t, origin, bearing = b.t_s[b.frame], b.origin_xy, b.bearing_rad
        else:
            box_t = np.concatenate([b.t_s[b.frame] for b in boxes])
            order = np.argsort(box_t, kind="stable")
            box_t = box_t[order]
            origin = np.concatenate([b.origin_xy for b in boxes])[order]
            bearing = np.concatenate([b.bearing_rad for b in boxes])[order]
        # Fuse each box with the clusters of the latest point frame at or before it (the
        # previous batch's last frame, carried over, for boxes before this batch's first).
        box_k = (self._n_point_frames - 1
                 + np.searchsorted(frame_t, box_t + _TIME_TOL_S, "right")).astype(np.int64)
        ck = np.concatenate([self._carry.k, clusters.k])
        cid = np.concatenate([self._carry.id, clusters.id])
        cxy = np.concatenate([self._carry.xy, clusters.xy])
        centre = any(getattr(a, "distance", "width") == "centre"
                     for a in self.associators.values())
        if self.compiled:
            from fusion.kernels.association import (
                pair_centre_distance,
                pair_distance,
                pair_vectors,
            )

            bi0, ci0, vx, vy, r, ratio = pair_vectors(box_k, ck, origin, cxy,
                                                       float(self.box_halfwidth_m))
            atan = np.arctan2(vy, vx)
            bi, ci, d, ev_out = pair_distance(bi0, ci0, bearing, atan, np.arcsin(ratio), r,
                                              float(self.box_range_m),
                                              batch.output_step(box_t))
            if centre:
                dist = {"width": d, "centre": pair_centre_distance(
                    bi0, ci0, bearing, atan, r, float(self.box_range_m))}
        else:
            bi, ci = pair_boxes_with_clusters(box_k, ck)
            d, r = alignment_distance(origin[bi], bearing[bi], cxy[ci], self.box_halfwidth_m)
            inr = r <= self.box_range_m
            bi, ci, d = bi[inr], ci[inr], d[inr]
            ev_out = batch.output_step(box_t[bi])
            if centre:
                dist = {"width": d, "centre": centre_distance(origin[bi], bearing[bi], cxy[ci])}
        if not centre:
            dist = {"width": d}
        events = {}
        for name, assoc in self.associators.items():
            h = assoc.hits(dist[getattr(assoc, "distance", "width")], bi, len(box_t))
            nz = h > 0
            events[name] = HitEvents(cid[ci[nz]], ev_out[nz], h[nz])
        return events
