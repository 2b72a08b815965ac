"""The perception pipeline on recorded laser scans: a replaying sensor and a scan person
detector, composed with the project's own static filter, Dynamic Means, DF and tracker.

:class:`RecordedLidar` is a :class:`fusion.sensors.Sensor` that, instead of ray casting,
hands the pipeline the recorded scans whose header stamps fall in each batch: their valid
returns in the output frame (the pose topic's frame, or the sensor's own frame for a
stationary sensor), without the points the static filter explains (the learned background
grid, :mod:`fusion.background_grid`, or a map's grid), and, as its "boxes", the persons a
scan-shape detector sees: segments of consecutive returns that are leg-sized, two of them
less than ``pair_gap_m`` apart being one person's legs (the shape cue of 2D-laser leg
detectors, e.g. Arras, Martinez Mozos and Burgard 2007, "Using boosted features for the
detection of people in 2D range data", ICRA; and the leg_tracker package, Leigh et al. 2015,
"Person tracking and following with 2D laser scanners", ICRA). A detection becomes a bearing
box centred on the person, exactly as a camera detection would, so the pipeline's
distributed fusion gives the Dynamic Means clusters their hits and the tracker confirms the
clusters that accumulate ``hit_threshold`` of them. Nothing of the pipeline is rewritten
here: :func:`perceive_scans` builds a :class:`fusion.perception.FusionPerception` around the
sensor and runs it with one output step per scan (the scans' header stamps).

Real laser characteristics: invalid returns (NaN, inf, outside the scanner's range limits)
are dropped when read (:func:`fusion.bag_reader.read_scans`); every scan keeps its own angles,
so any resolution and field of view work; the scan rate is whatever the stamps say (the
Dynamic Means death time is counted in scans); scans are ordered by stamp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
import pandas as pd

from campus_core.fields import POSITIVE, Interval, check_fields, param
from fusion.background_grid import BackgroundConfig, background_grids
from fusion.bag_reader import ScanLog
from fusion.config import DynamicMeansConfig, FusionPerceptionConfig, LocalizationConfig
from fusion.errors import FusionConfigError
from fusion.sensors import BearingBoxes, Measurement, PointFrames, SensorFrames, WorldState
from fusion.static_map import OccupancyGrid

#: Stamps this close (s) are one instant.
_TIME_TOL_S = 1e-9


def _error(message: str) -> FusionConfigError:
    return FusionConfigError(message, field=message.split(": ", 1)[0])


def _default_dm() -> DynamicMeansConfig:
    # tuned on leg_tracker positive_1..4 and the first half of negative_2
    # (benchmarks/leg_tracker_scores.py): 8 scans (about 1 s at 7.5 Hz), lambda 0.3 m^2
    return DynamicMeansConfig(lambda_m2=0.3, t_q_frames=8.0, max_range_m=30.0)


@dataclass(frozen=True)
class ScanDetectorConfig:
    """Leg and person shapes in a scan."""

    segment_gap_m: float = param(0.13, unit="m", range=POSITIVE,
                                 source="cited: leg_tracker's cluster_dist_euclid default "
                                        "(Leigh et al. 2015)",
                                 doc="Consecutive returns closer than this are one segment.")
    """Consecutive returns closer than this are one segment (m)."""
    min_points: int = param(3, unit="", range=Interval(1, None),
                            source="cited: leg_tracker's min_points_per_cluster default",
                            doc="Fewest returns of a leg segment.")
    """Fewest returns of a leg segment."""
    min_width_m: float = param(0.0, unit="m", range=Interval(0.0, None),
                               source="assumption: any width",
                               doc="Narrowest leg segment (first to last return).")
    """Narrowest leg segment, first to last return (m)."""
    max_width_m: float = param(0.35, unit="m", range=POSITIVE,
                               source="assumption: our choice, wider than one leg, "
                                      "narrower than a torso or a wall stub",
                               doc="Widest leg segment (first to last return).")
    """Widest leg segment, first to last return (m)."""
    pair_gap_m: float = param(0.6, unit="m", range=POSITIVE,
                              source="assumption: the labelled scans' scoring rule, a "
                                     "person is two legs within 0.6 m",
                              doc="Two leg segments whose centres are closer are one person.")
    """Two leg segments whose centres are closer than this are one person (m)."""
    require_pair: bool = param(False, unit="",
                               source="measured: tuned on leg_tracker positive_1..4 and the "
                                      "first half of negative_2",
                               doc="Only a pair of legs is a person (else one leg is too).")
    """Only a pair of legs is a person (False: a single leg segment, the other occluded, is
    one too)."""

    def __post_init__(self) -> None:
        check_fields(self, "detector", _error)


@dataclass(frozen=True)
class RecordedPerceptionConfig:
    """The pipeline on recorded scans: background, detector, clustering, confirmation."""

    background: BackgroundConfig = field(default_factory=BackgroundConfig)
    """Background grid learned from the scans."""
    detector: ScanDetectorConfig = field(default_factory=ScanDetectorConfig)
    """Leg and person shapes."""
    dynamic_means: DynamicMeansConfig = field(default_factory=_default_dm)
    """Clustering (``t_q_frames`` counts scans)."""
    hit_threshold: float = param(40.0, unit="", range=Interval(0.0, None),
                                 source="measured: tuned on leg_tracker positive_1..4 and "
                                        "the first half of negative_2",
                                 doc="Accumulated detection hits that confirm a track.")
    """Accumulated detection hits that confirm a track (DF hits, at most about one per scan
    per person)."""
    df_sigma_rad2: float = param(0.01, unit="rad^2", range=POSITIVE,
                                 source="measured: tuned on leg_tracker positive_1..4 and "
                                        "the first half of negative_2",
                                 doc="sigma of DF's hit h = exp(-d^2 / (2 sigma)).")
    """sigma of DF's hit h = exp(-d^2 / (2 sigma)) (rad^2; the campus default 0.01)."""
    scan_boxes: bool = param(True, unit="",
                             source="setting: off with a camera gives the paper's "
                                    "camera-confirmed tracks",
                             doc="The scan detector's persons give DF hits (else only "
                                 "camera boxes do).")
    """The scan detector's persons give DF hits; False: only a camera's boxes do (the paper's
    LIDAR + camera fusion; without a camera nothing is then confirmed)."""
    tuned_rate_hz: float | None = param(7.5, unit="Hz", range=POSITIVE,
                                        source="measured: the scan rate of the leg_tracker "
                                               "bags the counts were tuned on",
                                        doc="hit_threshold and t_q_frames count scans at this "
                                            "rate; scaled to a log's own rate (None: as "
                                            "given).")
    """``hit_threshold`` and ``dynamic_means.t_q_frames`` count scans at this rate; a log at
    another rate (a 40 Hz scanner) has them scaled by its rate over this one, so that they
    keep meaning the same time (about 5.3 s of detections, 1.1 s unobserved). None: use them
    as given."""
    max_range_m: float = param(30.0, unit="m", range=POSITIVE,
                               source="setting: the campus pipeline's clustering range",
                               doc="Returns farther than this from the sensor are ignored.")
    """Returns farther than this from the sensor are ignored (m)."""
    batch_s: float = param(1.0, unit="s", range=POSITIVE,
                           source="setting: speed only", doc="Scans per vectorised batch.")
    """Longest stretch of scans processed in one batch (s)."""
    person_halfwidth_m: float = param(0.25, unit="m", range=POSITIVE,
                                      source="setting: the camera's person_halfwidth_m, so "
                                             "that DF scores the same alignment",
                                      doc="Half-width of a detection's bearing box.")
    """Half-width of a detection's bearing box and of a cluster in DF's alignment (m)."""

    def __post_init__(self) -> None:
        check_fields(self, "", _error)

    def fusion_config(self, rate_hz: float | None = None) -> FusionPerceptionConfig:
        """The campus pipeline's config with this clustering and confirmation (DF), exact
        (no emulated noise: the scans carry their own); ``rate_hz``: the log's scan rate
        (see ``tuned_rate_hz``)."""
        k = 1.0
        if self.tuned_rate_hz is not None and rate_hz is not None and math.isfinite(rate_hz):
            k = rate_hz / self.tuned_rate_hz
        dm = replace(self.dynamic_means,
                     t_q_frames=max(self.dynamic_means.t_q_frames * k, 2.0))
        base = FusionPerceptionConfig(sensors=("lidar",), noise=False, batch_s=self.batch_s)
        return replace(base, dynamic_means=dm,
                       association=replace(base.association, method="df",
                                           hit_threshold=self.hit_threshold * k,
                                           df_sigma_rad2=self.df_sigma_rad2),
                       localization=LocalizationConfig(0.0, 0.0))


# ------------------------------------------------------------------ the detector
@dataclass(frozen=True)
class Detections:
    """Persons a scan detector found: ``frame`` (m,), ``xy`` (m, 2) in the output frame and
    ``n_legs`` (m,) (1 or 2)."""

    frame: np.ndarray
    xy: np.ndarray
    n_legs: np.ndarray


def segments(xy: np.ndarray, frame: np.ndarray, gap_m: float) -> np.ndarray:
    """Segment number of each point: consecutive points (scan order) of one frame closer than
    ``gap_m`` share one."""
    if not len(xy):
        return np.zeros(0, np.int64)
    jump = np.hypot(*np.diff(xy, axis=0).T) > gap_m
    brk = np.r_[True, jump | (np.diff(frame) != 0)]
    return np.cumsum(brk) - 1


def detect_persons(xy: np.ndarray, frame: np.ndarray, config: ScanDetectorConfig
                   ) -> Detections:
    """Leg segments and persons of scans (points in scan order, frame-major).

    Parameters
    ----------
    xy : (p, 2) float array
        Returns (m), in scan order within each frame.
    frame : (p,) int array
        Frame of each return, non-decreasing.
    config : ScanDetectorConfig

    Returns
    -------
    Detections
    """
    xy = np.asarray(xy, float).reshape(-1, 2)
    seg = segments(xy, frame, config.segment_gap_m)
    if not len(seg):
        return Detections(np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros(0, np.int64))
    ns = int(seg[-1]) + 1
    n = np.bincount(seg, minlength=ns)
    start = np.searchsorted(seg, np.arange(ns))
    end = start + n - 1
    width = np.hypot(*(xy[end] - xy[start]).T)
    cen = np.c_[np.bincount(seg, xy[:, 0], ns), np.bincount(seg, xy[:, 1], ns)] / n[:, None]
    sf = frame[start]
    legs = (n >= config.min_points) & (width >= config.min_width_m) & (width <= config.max_width_m)
    li = np.nonzero(legs)[0]
    lf, lc = sf[li], cen[li]
    # greedy pairing of scan-order neighbours: legs i and i+1 of one frame, close enough
    out_f, out_xy, out_n = [], [], []
    i = 0
    while i < len(li):
        if (i + 1 < len(li) and lf[i + 1] == lf[i]
                and np.hypot(*(lc[i + 1] - lc[i])) < config.pair_gap_m):
            out_f.append(lf[i])
            out_xy.append(0.5 * (lc[i] + lc[i + 1]))
            out_n.append(2)
            i += 2
            continue
        if not config.require_pair:
            out_f.append(lf[i])
            out_xy.append(lc[i])
            out_n.append(1)
        i += 1
    return Detections(np.asarray(out_f, np.int64), np.asarray(out_xy, float).reshape(-1, 2),
                      np.asarray(out_n, np.int64))


def detection_boxes(det: Detections, origin_xy: np.ndarray, t_s: np.ndarray,
                    halfwidth_m: float) -> BearingBoxes:
    """Detections as bearing boxes seen from the sensor: centred on the person, as wide as
    ``2 halfwidth_m`` (what DF's alignment distance compares a cluster with)."""
    o = np.asarray(origin_xy, float).reshape(-1, 2)[det.frame]
    d = det.xy - o
    r = np.maximum(np.hypot(d[:, 0], d[:, 1]), halfwidth_m)
    mid = np.arctan2(d[:, 1], d[:, 0])
    half = np.arcsin(np.minimum(halfwidth_m / r, 1.0))
    return BearingBoxes(np.asarray(t_s, float), det.frame, o,
                        np.c_[mid + half, mid, mid - half])


# ------------------------------------------------------------------ the sensor
class RecordedLidar:
    """Recorded scans as a sensor of the pipeline (:class:`fusion.sensors.Sensor`).

    Parameters
    ----------
    scans : ScanLog
        The scans (stamp order).
    sensor_pose : (f, 3) float array
        The sensor's pose per scan in the output frame (zeros: the sensor frame).
    grids : list of OccupancyGrid
        Static filters; ``grid_of_scan`` picks each scan's.
    grid_of_scan : (f,) int array
    config : RecordedPerceptionConfig
    """

    mount_xy_m = (0.0, 0.0)

    def __init__(self, scans: ScanLog, sensor_pose: np.ndarray, grids: list[OccupancyGrid],
                 grid_of_scan: np.ndarray, config: RecordedPerceptionConfig) -> None:
        self.scans = scans
        self.sensor_pose = np.asarray(sensor_pose, float).reshape(-1, 3)
        self.grids = grids
        self.grid_of_scan = np.asarray(grid_of_scan, np.int64)
        self.config = config
        dt = np.diff(scans.t_s)
        self.rate_hz = float(1.0 / np.median(dt)) if len(dt) else 10.0
        self.reach_m = float(config.max_range_m)
        self.n_detections = 0
        self.n_free_points = 0

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        """The recorded scans stamped in the batch ``(t_0, t_last]``: free returns and person
        detections as boxes."""
        t = self.scans.t_s
        a = int(np.searchsorted(t, state.step_t_s[0] + _TIME_TOL_S, "left"))
        b = int(np.searchsorted(t, state.step_t_s[-1] + _TIME_TOL_S, "left"))
        sub = self.scans.select(slice(a, b))
        pose = self.sensor_pose[a:b]
        local, fr, bm = sub.points()
        r = np.hypot(local[:, 0], local[:, 1])
        near = r <= self.config.max_range_m
        local, fr, bm = local[near], fr[near], bm[near]
        c, s = np.cos(pose[fr, 2]), np.sin(pose[fr, 2])
        xy = np.c_[pose[fr, 0] + c * local[:, 0] - s * local[:, 1],
                   pose[fr, 1] + s * local[:, 0] + c * local[:, 1]]
        free = np.ones(len(xy), bool)
        gi = self.grid_of_scan[a:b][fr] if len(fr) else np.zeros(0, np.int64)
        for g in np.unique(gi):
            m = gi == g
            free[m] = ~self.grids[int(g)].is_occupied(xy[m])
        xy, fr, bm = xy[free], fr[free], bm[free]
        self.n_free_points += len(xy)
        det = detect_persons(xy, fr, self.config.detector)
        self.n_detections += len(det.frame)
        step = float(np.median(sub.angle_step_rad)) if len(sub) else None
        points = PointFrames(sub.t_s, xy, fr, bm, pose[:, :2], step)
        if not self.config.scan_boxes:
            return Measurement(points=points)
        return Measurement(points=points,
                           boxes=detection_boxes(det, pose[:, :2], sub.t_s,
                                                 self.config.person_halfwidth_m))


class RecordedCamera:
    """Recorded camera detections as a box sensor of the pipeline.

    Parameters
    ----------
    detections : CameraDetections
        Boxes with their image stamps and the pinhole model.
    scan_t_s : (f,) float array
        Stamps of the scanner's poses.
    scan_pose : (f, 3) float array
        The scanner's pose per scan (output frame); interpolated at the boxes' stamps.
    mount : (3,) floats
        The camera in the scanner's frame: x, y (m), yaw of the optical axis (rad).
    reach_m : float
        Farthest box-cluster pair that gives hits (m).
    """

    mount_xy_m = (0.0, 0.0)

    def __init__(self, detections, scan_t_s: np.ndarray, scan_pose: np.ndarray,
                 mount=(0.0, 0.0, 0.0), reach_m: float = 30.0) -> None:
        self.detections = detections
        self.scan_t_s = np.asarray(scan_t_s, float)
        self.scan_pose = np.asarray(scan_pose, float).reshape(-1, 3)
        self.mount = tuple(float(v) for v in mount)
        t = np.unique(detections.t_s)
        self.rate_hz = float(1.0 / np.median(np.diff(t))) if len(t) > 1 else 10.0
        self.reach_m = float(reach_m)

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        """The boxes stamped in the batch ``(t_0, t_last]``, as map-frame bearings."""
        d = self.detections
        a = int(np.searchsorted(d.t_s, state.step_t_s[0] + _TIME_TOL_S, "left"))
        b = int(np.searchsorted(d.t_s, state.step_t_s[-1] + _TIME_TOL_S, "left"))
        bt = d.t_s[a:b]
        times, frame = np.unique(bt, return_inverse=True)
        pose = np.column_stack([np.interp(bt, self.scan_t_s, self.scan_pose[:, i])
                                for i in range(3)]).reshape(-1, 3)
        mx, my, myaw = self.mount
        c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
        origin = np.c_[pose[:, 0] + c * mx - s * my, pose[:, 1] + s * mx + c * my]
        bearing = d.bearings_rad()[a:b] + (pose[:, 2] + myaw)[:, None]
        return Measurement(boxes=BearingBoxes(times, frame.astype(np.int64), origin, bearing))


# ------------------------------------------------------------------ the driver
@dataclass(frozen=True)
class PerceiveResult:
    """What :func:`perceive_scans` found.

    Attributes
    ----------
    tracks : DataFrame
        Confirmed tracks ``time_s, track_id, x_m, y_m, vx_mps, vy_mps`` at the scans'
        stamps, in the output frame (retroactive: a confirmed cluster's whole life).
    history : DataFrame
        Every cluster at every scan with its cumulative hits (the tracker's history).
    sensor_pose : (f, 3) float array
        The sensor's pose per scan in the output frame.
    n_detections, n_free_points : int
    grids : list of OccupancyGrid
        The static filters used.
    """

    tracks: pd.DataFrame
    history: pd.DataFrame
    sensor_pose: np.ndarray
    n_detections: int
    n_free_points: int
    grids: list[OccupancyGrid]


def perceive_scans(
    scans: ScanLog,
    config: RecordedPerceptionConfig | None = None,
    sensor_pose: np.ndarray | None = None,
    static_map: OccupancyGrid | None = None,
    compiled: bool = True,
    background: tuple[list[OccupancyGrid], np.ndarray] | None = None,
    camera=None,
    camera_mount=(0.0, 0.0, 0.0),
) -> PerceiveResult:
    """Run the campus pipeline (static filter, Dynamic Means, DF, hit tracker) on scans.

    Parameters
    ----------
    scans : ScanLog
    config : RecordedPerceptionConfig, optional
    sensor_pose : (f, 3) float array, optional
        The sensor's pose per scan (output frame); default: a stationary sensor, the sensor
        frame.
    static_map : OccupancyGrid, optional
        A mapped static filter (e.g. a map's buildings) used together with the learned
        background.
    compiled : bool
        The pipeline's compiled kernels (same output as numpy).
    background : (grids, grid_of_scan), optional
        Background grids already learned from these scans with ``config.background``
        (:func:`fusion.background_grid.background_grids`), to run many configs on one log.
    camera : fusion.bag_reader.CameraDetections, optional
        A camera's person boxes: a second sensor whose boxes DF fuses with the clusters
        (``config.scan_boxes = False``: the only source of hits, as in the paper).
    camera_mount : (3,) floats
        The camera in the scanner's frame: x, y (m), yaw (rad).
    """
    from fusion.dynamic_means import CompiledDynamicMeans, DynamicMeans
    from fusion.localization import LocalizationError
    from fusion.perception import FusionPerception, default_associators
    from fusion.tracker import HitTracker
    from fusion.world import StaticWorld

    config = config or RecordedPerceptionConfig()
    f = len(scans)
    pose = np.zeros((f, 3)) if sensor_pose is None else np.asarray(sensor_pose, float)
    bg = replace(config.background, max_range_m=min(config.background.max_range_m,
                                                    config.max_range_m))
    grids, gos = (background if background is not None else
                  background_grids(scans.t_s, scans.range_m, scans.angles_rad(), pose, bg))
    if static_map is not None:
        grids = [_union(g, static_map) for g in grids]
    sensor = RecordedLidar(scans, pose, grids, gos, config)
    fc = config.fusion_config(sensor.rate_hz if f > 1 else None)
    assoc = default_associators(fc)
    dm = (CompiledDynamicMeans if compiled else DynamicMeans)(fc.dynamic_means)
    tracker = HitTracker(list(assoc), "df", fc.association.hit_threshold, compiled=compiled)
    rng = np.random.default_rng(0)  # the localization error is off: nothing is drawn
    sensors = [sensor]
    if camera is not None:
        sensors.append(RecordedCamera(camera, scans.t_s, pose, camera_mount,
                                      config.max_range_m))
    perception = FusionPerception(
        sensors, grids[0], dm, assoc, tracker,
        LocalizationError(fc.localization, rng, noise=False, compiled=compiled),
        StaticWorld.build(()), noise=False, batch_s=config.batch_s, compiled=compiled,
        box_halfwidth_m=config.person_halfwidth_m, box_range_m=config.max_range_m)
    if f:
        # one output step per scan; a first snapshot just before the first scan
        times = np.r_[scans.t_s[0] - max(1.0 / sensor.rate_hz, 1e-3), scans.t_s]
        poses = np.r_[pose[:1], pose]
        perception.process_rows(times, poses, np.zeros(len(times), np.int64), [],
                                np.zeros((0, 2)), np.zeros((0, 2)), online=False)
    tracks = perception.tracks_table(retroactive=True)
    return PerceiveResult(tracks, perception.history(), pose, sensor.n_detections,
                          sensor.n_free_points, grids)


def _union(a: OccupancyGrid, b: OccupancyGrid) -> OccupancyGrid:
    """A grid occupied where ``a`` or ``b`` is (on ``a``'s cells; ``b`` sampled at their
    centres)."""
    ny, nx = a.occupied.shape
    cx = a.origin_xy[0] + (np.arange(nx) + 0.5) * a.resolution_m
    cy = a.origin_xy[1] + (np.arange(ny) + 0.5) * a.resolution_m
    gx, gy = np.meshgrid(cx, cy)
    occ = a.occupied | b.is_occupied(np.c_[gx.ravel(), gy.ravel()]).reshape(ny, nx)
    return OccupancyGrid(a.origin_xy, a.resolution_m, occ)


def scan_rate_hz(scans: ScanLog) -> float:
    """Median scan rate of a log (Hz; nan for fewer than two scans)."""
    dt = np.diff(scans.t_s)
    return float(1.0 / np.median(dt)) if len(dt) else math.nan
