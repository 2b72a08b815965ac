"""Frozen dataclass configs of the perception pipeline.

Every field carries its unit in its name and a one-line doc; ``__post_init__`` validates and
raises :class:`fusion.errors.FusionConfigError` with one line naming the field and what was
expected. The scenario loader (``campus_scenario.config``) builds the tree from the
``[perception.fusion]`` TOML table like every other section: unknown keys and wrong types
are refused there, naming the key and the allowed ones.

Defaults follow the paper (section III-A: SICK LMS151 at 50 Hz, 270 deg, 0.5 deg, 50 m;
three 640x360 cameras at 30 fps covering about 160 deg); values the paper does not give
(noise levels, detector model, Dynamic Means parameters, DF sigma) are our choices and are
marked as such.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from fusion.errors import FusionConfigError


def _bad(name: str, expected: str) -> FusionConfigError:
    """The error for field ``name`` (dotted path): ``"<name> <expected>"``."""
    return FusionConfigError(f"{name} {expected}", field=name)


def _pos(name: str, value: float, allow_zero: bool = False) -> None:
    ok = value >= 0 if allow_zero else value > 0
    if not (ok and math.isfinite(value)):
        want = ">= 0" if allow_zero else "> 0"
        raise _bad(name, f"must be a finite number {want}, got {value!r}")


def _prob(name: str, value: float) -> None:
    if not (0.0 <= value <= 1.0):
        raise _bad(name, f"must be a probability in [0, 1], got {value!r}")


@dataclass(frozen=True)
class LidarConfig:
    """Hood-mounted 2D LIDAR (SICK LMS151-like)."""

    rate_hz: float = 50.0
    """Scan rate (Hz)."""
    fov_deg: float = 270.0
    """Field of view, centred on the vehicle heading (deg)."""
    resolution_deg: float = 0.5
    """Beam spacing (deg)."""
    max_range_m: float = 50.0
    """Maximum range (m)."""
    range_sigma_m: float = 0.02
    """Range noise standard deviation (m); our choice (LMS151 datasheet: 12 mm typical)."""
    dropout_prob: float = 0.01
    """Probability that a beam returns nothing (our choice)."""
    mount_x_m: float = -0.2
    """Mount position along the vehicle axis relative to the front bumper (m, + forward)."""
    mount_y_m: float = 0.0
    """Mount position to the left of the vehicle axis (m)."""
    body: str = "circle"
    """Pedestrian shape seen by the beam plane: ``"circle"`` (torso/hips) or ``"legs"``."""
    body_radius_m: float = 0.22
    """Radius of the pedestrian body circle (m)."""
    leg_radius_m: float = 0.07
    """Radius of one leg (m), ``body = "legs"``."""

    def __post_init__(self) -> None:
        for n in ("rate_hz", "fov_deg", "resolution_deg", "max_range_m", "body_radius_m",
                  "leg_radius_m"):
            _pos(f"lidar.{n}", getattr(self, n))
        _pos("lidar.range_sigma_m", self.range_sigma_m, allow_zero=True)
        _prob("lidar.dropout_prob", self.dropout_prob)
        if self.fov_deg > 360:
            raise _bad("lidar.fov_deg", f"must be <= 360, got {self.fov_deg}")
        if self.body not in ("circle", "legs"):
            raise _bad("lidar.body", f"must be 'circle' or 'legs', got {self.body!r}")

    @property
    def n_beams(self) -> int:
        """Beams per scan (541 for 270 deg at 0.5 deg, both ends included)."""
        return round(self.fov_deg / self.resolution_deg) + 1


@dataclass(frozen=True)
class CameraConfig:
    """The camera rig: identical pinhole cameras at different yaws (Logitech C920-like)."""

    rate_hz: float = 30.0
    """Frame rate (Hz)."""
    width_px: int = 640
    """Image width (px)."""
    height_px: int = 360
    """Image height (px)."""
    hfov_deg: float = 70.0
    """Horizontal field of view of one camera (deg); fx = (width/2) / tan(hfov/2)."""
    yaws_deg: tuple[float, ...] = (55.0, 0.0, -55.0)
    """Mount yaw of each camera relative to the vehicle heading (deg, CCW); default covers
    about 180 deg at the front and sides (the paper: 160 deg)."""
    mount_x_m: float = -1.0
    """Camera position along the axis relative to the front bumper (m, + forward)."""
    mount_y_m: float = 0.0
    """Camera position to the left of the axis (m)."""
    person_height_m: float = 1.7
    """Pedestrian height used for the box height (m)."""
    person_halfwidth_m: float = 0.25
    """Half-width of a pedestrian silhouette (m); also the cluster half-width in eq. 1."""
    max_range_m: float = 30.0
    """Detections beyond this range never happen (m)."""
    detect_prob_near: float = 0.9
    """Detection probability of a visible pedestrian at short range (our choice)."""
    detect_range50_m: float = 18.0
    """Range where the detection probability has fallen to half of ``detect_prob_near`` (m)."""
    detect_range_scale_m: float = 3.0
    """Width of the logistic fall-off of detection probability with range (m)."""
    pixel_sigma_px: float = 3.0
    """Noise on each box edge (px)."""
    false_boxes_per_frame: float = 0.1
    """Mean number of false-positive boxes per camera frame at random columns."""
    lookalike_prob: float = 0.03
    """Fraction of camera frames in which a visible pedestrian-like clutter object (tree,
    pole) gives a false box (our choice: VeryFast-style detectors fire on such shapes)."""
    lookalike_streak_frames: float = 0.0
    """Mean length of a lookalike's firing streak (camera frames). 0: it fires independently
    in each frame with ``lookalike_prob``; >= 1: each lookalike is a two-state Markov chain
    (quiet/firing) with P(firing -> firing) = 1 - 1/L and P(quiet -> firing) chosen so that it
    fires in a fraction ``lookalike_prob`` of frames, the same in every camera that sees it
    (our assumption: a detector's response to a fixed object changes only as the view
    changes, so its false boxes come in runs)."""
    miss_enter_prob: float = 0.0
    """P(hit -> miss) per camera frame of a per-agent two-state Markov chain: in the miss
    state the detector does not see the agent at all (pose, clothing, contrast); in the hit
    state the range model applies. 0: no miss streaks (misses independent frame to frame)."""
    miss_stay_prob: float = 0.0
    """P(miss -> miss) per camera frame; mean miss streak 1 / (1 - p) frames."""
    nonpedestrian_accept_prob: float = 0.2
    """Factor on the detection probability of a moving non-pedestrian (a cyclist): the person
    detector rejects it in the other 1 - p of the frames (our assumption: a rider is a person
    half hidden by the bicycle; detectors trained on walkers fire on some riders)."""
    calib_yaw_sigma_deg: float = 1.5
    """Standard deviation of each camera's extrinsic yaw error, drawn once per run (deg)."""
    calib_yaw_offset_deg: tuple[float, ...] = ()
    """Fixed extrinsic yaw error per camera added to the random one (deg); empty: none."""
    calib_xy_sigma_m: float = 0.05
    """Standard deviation of each camera's extrinsic position error, once per run (m)."""
    calib_focal_rel_sigma: float = 0.02
    """Relative standard deviation of the intrinsic focal-length error, once per run."""

    def __post_init__(self) -> None:
        for n in ("rate_hz", "hfov_deg", "person_height_m", "person_halfwidth_m",
                  "max_range_m", "detect_range50_m", "detect_range_scale_m"):
            _pos(f"camera.{n}", getattr(self, n))
        for n in ("pixel_sigma_px", "false_boxes_per_frame", "calib_yaw_sigma_deg",
                  "calib_xy_sigma_m", "calib_focal_rel_sigma"):
            _pos(f"camera.{n}", getattr(self, n), allow_zero=True)
        for n in ("detect_prob_near", "lookalike_prob", "miss_enter_prob", "miss_stay_prob",
                  "nonpedestrian_accept_prob"):
            _prob(f"camera.{n}", getattr(self, n))
        L = self.lookalike_streak_frames
        if not (L == 0 or (L >= 1 and math.isfinite(L))):
            raise _bad("camera.lookalike_streak_frames", f"must be 0 or a number >= 1, got {L!r}")
        if L and self.lookalike_quiet_to_fire_prob > 1:
            raise _bad("camera.lookalike_streak_frames",
                       f"too short for lookalike_prob {self.lookalike_prob}: a chain firing that "
                       f"often needs streaks of at least "
                       f"{self.lookalike_prob / (1 - self.lookalike_prob):.3g} frames")
        for n in ("width_px", "height_px"):
            if getattr(self, n) <= 0:
                raise _bad(f"camera.{n}", f"must be a positive integer, got {getattr(self, n)!r}")
        if not self.yaws_deg:
            raise _bad("camera.yaws_deg", "must list at least one yaw (deg)")
        if self.hfov_deg >= 180:
            raise _bad("camera.hfov_deg", f"must be < 180, got {self.hfov_deg}")
        object.__setattr__(self, "yaws_deg", tuple(float(y) for y in self.yaws_deg))
        off = tuple(float(y) for y in self.calib_yaw_offset_deg)
        if off and len(off) != len(self.yaws_deg):
            raise _bad("camera.calib_yaw_offset_deg",
                       f"must list one value per camera ({len(self.yaws_deg)}), got {len(off)}")
        object.__setattr__(self, "calib_yaw_offset_deg", off)

    @property
    def lookalike_quiet_to_fire_prob(self) -> float:
        """P(quiet -> firing) of the lookalike chain: pi (1 - b) / (1 - pi) with the firing
        fraction pi = ``lookalike_prob`` and b = 1 - 1 / ``lookalike_streak_frames``."""
        pi = self.lookalike_prob
        if self.lookalike_streak_frames == 0 or pi == 0:
            return pi
        return math.inf if pi >= 1 else pi / (self.lookalike_streak_frames * (1 - pi))

    @property
    def fx_px(self) -> float:
        """Focal length (px)."""
        return (self.width_px / 2.0) / math.tan(math.radians(self.hfov_deg) / 2.0)


@dataclass(frozen=True)
class LocalizationConfig:
    """Localization error as a slowly varying pose error (AR(1) per component)."""

    sigma_xy_m: float = 0.05
    """Stationary standard deviation of the x and y error (m); AMCL-like (our choice)."""
    sigma_yaw_deg: float = 0.3
    """Stationary standard deviation of the yaw error (deg)."""
    correlation_s: float = 2.0
    """Correlation time of the error (s)."""

    def __post_init__(self) -> None:
        _pos("localization.sigma_xy_m", self.sigma_xy_m, allow_zero=True)
        _pos("localization.sigma_yaw_deg", self.sigma_yaw_deg, allow_zero=True)
        _pos("localization.correlation_s", self.correlation_s)


@dataclass(frozen=True)
class StaticMapConfig:
    """Occupancy grid of the static map (buildings) used to filter LIDAR points."""

    resolution_m: float = 0.2
    """Cell size (m)."""
    dilation_m: float = 0.35
    """Cells within this distance of a building are occupied (m)."""

    def __post_init__(self) -> None:
        _pos("static_map.resolution_m", self.resolution_m)
        _pos("static_map.dilation_m", self.dilation_m, allow_zero=True)


@dataclass(frozen=True)
class DynamicMeansConfig:
    """Dynamic Means parameters (Campbell et al. 2013) and the cluster velocity filter."""

    lambda_m2: float = 0.6
    """New-cluster cost (m^2): a point farther than sqrt(lambda) from every cluster starts one."""
    t_q_frames: float = 25.0
    """Frames a cluster may stay unobserved before it dies (25 frames = 0.5 s at 50 Hz)."""
    k_tau: float = 1.05
    """Old-cluster weight decay parameter (>= 1)."""
    max_iterations: int = 5
    """Assignment/update iterations per frame (the loop stops earlier when labels settle)."""
    max_range_m: float = 30.0
    """LIDAR returns farther than this from the sensor are not clustered (m): a cluster there
    can never be confirmed, since camera detections end at ``camera.max_range_m``. The
    pipeline then casts its scans only this far; :class:`fusion.lidar.Lidar` itself emulates
    the full ``lidar.max_range_m``."""
    use_blobs: bool = False
    """Cluster blobs of consecutive scan points as weighted points instead of single points:
    fewer items per frame, but extended objects (benches, wall residue) split differently from
    the published algorithm (see :mod:`fusion.dynamic_means`)."""
    blob_gap_m: float = 0.15
    """Consecutive scan points closer than this are one blob (``use_blobs``) (m)."""
    alpha: float = 0.5
    """Alpha of the alpha-beta filter on cluster centres."""
    beta: float = 0.05
    """Beta of the alpha-beta filter on cluster centres."""

    def __post_init__(self) -> None:
        _pos("dynamic_means.lambda_m2", self.lambda_m2)
        if not self.t_q_frames > 1:
            raise _bad("dynamic_means.t_q_frames", f"must be > 1, got {self.t_q_frames}")
        if not self.k_tau >= 1:
            raise _bad("dynamic_means.k_tau", f"must be >= 1, got {self.k_tau}")
        if self.max_iterations < 1:
            raise _bad("dynamic_means.max_iterations", f"must be >= 1, got {self.max_iterations}")
        _pos("dynamic_means.blob_gap_m", self.blob_gap_m, allow_zero=True)
        _pos("dynamic_means.max_range_m", self.max_range_m)
        for n in ("alpha", "beta"):
            v = getattr(self, n)
            if not 0 < v <= 1:
                raise _bad(f"dynamic_means.{n}", f"must be in (0, 1], got {v}")

    @property
    def q(self) -> float:
        """Q = lambda / T_Q (m^2 per frame)."""
        return self.lambda_m2 / self.t_q_frames

    @property
    def tau(self) -> float:
        """tau = (T_Q (k_tau - 1) + 1) / (T_Q - 1)."""
        return (self.t_q_frames * (self.k_tau - 1.0) + 1.0) / (self.t_q_frames - 1.0)


@dataclass(frozen=True)
class AssociationConfig:
    """Association of camera boxes with LIDAR clusters (eq. 1) and track confirmation."""

    method: str = "df"
    """Associator whose hits confirm the online tracks: ``"df"`` or ``"mlf"``."""
    df_sigma_rad2: float = 0.01
    """sigma of eq. 1, h = exp(-d^2 / (2 sigma)) (rad^2; our choice)."""
    df_gate_rad: float = 0.5
    """DF gives no hit beyond this summed angular distance (rad)."""
    mlf_gate_rad: float = 0.06
    """MLF: the best-aligned cluster gets a hit only if its summed angular distance is below
    this (rad)."""
    hit_threshold: float = 45.0
    """Accumulated hits that make a cluster a pedestrian track (default: DF's operating point
    at about 1.5 false tracks per minute on the synthetic ROC scene,
    :mod:`fusion.synthetic_roc`)."""

    def __post_init__(self) -> None:
        if self.method not in ("df", "mlf"):
            raise _bad("association.method", f"must be 'df' or 'mlf', got {self.method!r}")
        for n in ("df_sigma_rad2", "df_gate_rad", "mlf_gate_rad"):
            _pos(f"fusion.{n}", getattr(self, n))
        _pos("fusion.hit_threshold", self.hit_threshold, allow_zero=True)


@dataclass(frozen=True)
class FusionPerceptionConfig:
    """The whole fusion perception pipeline."""

    lidar: LidarConfig = field(default_factory=LidarConfig)
    """Tracking LIDAR."""
    camera: CameraConfig = field(default_factory=CameraConfig)
    """Camera rig and detector model."""
    localization: LocalizationConfig = field(default_factory=LocalizationConfig)
    """Pose error."""
    static_map: StaticMapConfig = field(default_factory=StaticMapConfig)
    """Static-map filter."""
    dynamic_means: DynamicMeansConfig = field(default_factory=DynamicMeansConfig)
    """LIDAR clustering."""
    association: AssociationConfig = field(default_factory=AssociationConfig)
    """Association and confirmation."""
    noise: bool = True
    """False turns off every random error (range noise, dropouts, pixel noise, misses, false
    boxes, calibration and localization error) for exact tests."""
    batch_s: float = 1.0
    """Longest stretch of sensor time processed in one vectorised batch (s)."""

    def __post_init__(self) -> None:
        _pos("batch_s", self.batch_s)
