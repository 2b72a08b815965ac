"""Frozen dataclass configs of the perception pipeline.

Every field is declared with :func:`campus_core.fields.param`: its unit, its range or
choices, where its value comes from and a one-line doc beside its default.
``__post_init__`` checks the declarations with :func:`campus_core.fields.check_fields` and
then the rules between fields; both raise :class:`fusion.errors.FusionConfigError` with one
line naming the field and what was expected (``"lidar.rate_hz: expected a number > 0 (Hz),
got -1"``) and the field's dotted path in ``field``. The scenario loader
(``campus_scenario.config``) builds the tree from the ``[perception.fusion]`` TOML table
like every other section: unknown keys and wrong types are refused there, naming the key and
the allowed ones.

Defaults follow the paper (section III-A: SICK LMS151 at 50 Hz, 270 deg, 0.5 deg, 50 m;
three 640x360 cameras at 30 fps covering about 160 deg); values the paper does not give
(noise levels, detector model, Dynamic Means parameters, DF sigma) are our choices and are
marked as such (source ``"assumption: ..."``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from campus_core.fields import (
    NON_NEGATIVE,
    POSITIVE,
    PROBABILITY,
    Interval,
    check_fields,
    param,
)
from fusion.association_rules import ASSOCIATIONS
from fusion.errors import FusionConfigError
from fusion.sensors import SENSORS

#: Any finite number (mount offsets may have either sign).
ANY = Interval()
#: A yaw angle (deg).
YAW_DEG = Interval(-180.0, 180.0)


def _error(message: str) -> FusionConfigError:
    """The error of :func:`campus_core.fields.check_fields`'s message ``"<field>: expected
    ..."``, with ``field`` set to the dotted path before the colon."""
    return FusionConfigError(message, field=message.split(": ", 1)[0])


def _bad(name: str, expected: str) -> FusionConfigError:
    """The error for a rule between fields of ``name`` (dotted path), worded like the
    declared checks: ``"<name>: expected <expected>"``."""
    return FusionConfigError(f"{name}: expected {expected}", field=name)


@dataclass(frozen=True)
class LidarConfig:
    """Hood-mounted 2D LIDAR (SICK LMS151-like)."""

    rate_hz: float = param(50.0, unit="Hz", range=POSITIVE,
                           source="paper: section III-A, SICK LMS151 at 50 Hz",
                           doc="Scan rate.")
    """Scan rate (Hz)."""
    fov_deg: float = param(270.0, unit="deg", range=Interval(0.0, 360.0, "right"),
                           source="paper: section III-A, 270 deg field of view",
                           doc="Field of view, centred on the vehicle heading.")
    """Field of view, centred on the vehicle heading (deg)."""
    resolution_deg: float = param(0.5, unit="deg", range=POSITIVE,
                                  source="paper: section III-A, 0.5 deg resolution",
                                  doc="Beam spacing.")
    """Beam spacing (deg)."""
    max_range_m: float = param(50.0, unit="m", range=POSITIVE,
                               source="paper: section III-A, 50 m range",
                               doc="Maximum range.")
    """Maximum range (m)."""
    range_sigma_m: float = param(0.02, unit="m", range=NON_NEGATIVE,
                                 source="assumption: our choice (LMS151 datasheet: 12 mm "
                                        "typical)",
                                 doc="Range noise standard deviation.")
    """Range noise standard deviation (m); our choice (LMS151 datasheet: 12 mm typical)."""
    dropout_prob: float = param(0.01, unit="", range=PROBABILITY,
                                source="assumption: our choice",
                                doc="Probability that a beam returns nothing.")
    """Probability that a beam returns nothing (our choice)."""
    mount_x_m: float = param(-0.2, unit="m", range=ANY,
                             source="assumption: on the hood, just behind the front bumper",
                             doc="Mount position along the vehicle axis from the front "
                                 "bumper (+ forward).")
    """Mount position along the vehicle axis relative to the front bumper (m, + forward)."""
    mount_y_m: float = param(0.0, unit="m", range=ANY,
                             source="assumption: on the vehicle axis",
                             doc="Mount position to the left of the vehicle axis.")
    """Mount position to the left of the vehicle axis (m)."""
    body: str = param("circle", unit="", choices=("circle", "legs"),
                      source="assumption: the beam plane cuts a pedestrian at torso/hip "
                             "height",
                      doc="Pedestrian shape seen by the beam plane.")
    """Pedestrian shape seen by the beam plane: ``"circle"`` (torso/hips) or ``"legs"``."""
    body_radius_m: float = param(0.22, unit="m", range=POSITIVE,
                                 source="assumption: our choice, adult torso/hips",
                                 doc="Radius of the pedestrian body circle.")
    """Radius of the pedestrian body circle (m)."""
    leg_radius_m: float = param(0.07, unit="m", range=POSITIVE,
                                source="assumption: our choice, adult leg",
                                doc="Radius of one leg (body = \"legs\").")
    """Radius of one leg (m), ``body = "legs"``."""

    def __post_init__(self) -> None:
        check_fields(self, "lidar", _error)

    @property
    def n_beams(self) -> int:
        """Beams per scan (541 for 270 deg at 0.5 deg, both ends included)."""
        return round(self.fov_deg / self.resolution_deg) + 1


@dataclass(frozen=True)
class CameraConfig:
    """The camera rig: identical pinhole cameras at different yaws (Logitech C920-like)."""

    rate_hz: float = param(30.0, unit="Hz", range=POSITIVE,
                           source="paper: section III-A, cameras at 30 fps",
                           doc="Frame rate.")
    """Frame rate (Hz)."""
    width_px: int = param(640, unit="px", range=POSITIVE,
                          source="paper: section III-A, 640x360 images", doc="Image width.")
    """Image width (px)."""
    height_px: int = param(360, unit="px", range=POSITIVE,
                           source="paper: section III-A, 640x360 images", doc="Image height.")
    """Image height (px)."""
    hfov_deg: float = param(70.0, unit="deg", range=Interval(0.0, 180.0, "neither"),
                            source="assumption: a Logitech C920-like lens",
                            doc="Horizontal field of view of one camera.")
    """Horizontal field of view of one camera (deg); fx = (width/2) / tan(hfov/2)."""
    yaws_deg: tuple[float, ...] = param((55.0, 0.0, -55.0), unit="deg", range=YAW_DEG,
                                        source="assumption: three cameras covering about "
                                               "180 deg at the front and sides (the paper: "
                                               "160 deg)",
                                        doc="Mount yaw of each camera relative to the "
                                            "vehicle heading (CCW).")
    """Mount yaw of each camera relative to the vehicle heading (deg, CCW); default covers
    about 180 deg at the front and sides (the paper: 160 deg)."""
    mount_x_m: float = param(-1.0, unit="m", range=ANY,
                             source="assumption: on the roof front edge",
                             doc="Camera position along the axis from the front bumper "
                                 "(+ forward).")
    """Camera position along the axis relative to the front bumper (m, + forward)."""
    mount_y_m: float = param(0.0, unit="m", range=ANY,
                             source="assumption: on the vehicle axis",
                             doc="Camera position to the left of the axis.")
    """Camera position to the left of the axis (m)."""
    person_height_m: float = param(1.7, unit="m", range=POSITIVE,
                                   source="assumption: our choice, adult height",
                                   doc="Pedestrian height used for the box height.")
    """Pedestrian height used for the box height (m)."""
    person_halfwidth_m: float = param(0.25, unit="m", range=POSITIVE,
                                      source="assumption: our choice, adult shoulder "
                                             "half-width",
                                      doc="Half-width of a pedestrian silhouette; also the "
                                          "cluster half-width in eq. 1.")
    """Half-width of a pedestrian silhouette (m); also the cluster half-width in eq. 1."""
    max_range_m: float = param(30.0, unit="m", range=POSITIVE,
                               source="assumption: our choice, the detector's working range",
                               doc="Detections beyond this range never happen.")
    """Detections beyond this range never happen (m)."""
    detect_prob_near: float = param(0.9, unit="", range=PROBABILITY,
                                    source="assumption: our choice",
                                    doc="Detection probability of a visible pedestrian at "
                                        "short range.")
    """Detection probability of a visible pedestrian at short range (our choice)."""
    detect_range50_m: float = param(18.0, unit="m", range=POSITIVE,
                                    source="assumption: our choice",
                                    doc="Range where the detection probability has fallen to "
                                        "half of detect_prob_near.")
    """Range where the detection probability has fallen to half of ``detect_prob_near`` (m)."""
    detect_range_scale_m: float = param(3.0, unit="m", range=POSITIVE,
                                        source="assumption: our choice",
                                        doc="Width of the logistic fall-off of detection "
                                            "probability with range.")
    """Width of the logistic fall-off of detection probability with range (m)."""
    pixel_sigma_px: float = param(3.0, unit="px", range=NON_NEGATIVE,
                                  source="assumption: our choice",
                                  doc="Noise on each box edge.")
    """Noise on each box edge (px)."""
    false_boxes_per_frame: float = param(0.1, unit="1/frame", range=NON_NEGATIVE,
                                         source="assumption: our choice",
                                         doc="Mean number of false-positive boxes per camera "
                                             "frame at random columns.")
    """Mean number of false-positive boxes per camera frame at random columns."""
    lookalike_prob: float = param(0.03, unit="", range=PROBABILITY,
                                  source="assumption: our choice, VeryFast-style detectors "
                                         "fire on pedestrian-like shapes",
                                  doc="Fraction of camera frames in which a visible "
                                      "pedestrian-like clutter object gives a false box.")
    """Fraction of camera frames in which a visible pedestrian-like clutter object (tree,
    pole) gives a false box (our choice: VeryFast-style detectors fire on such shapes)."""
    lookalike_streak_frames: float = param(0.0, unit="frames", range=NON_NEGATIVE,
                                           source="assumption: a detector's response to a "
                                                  "fixed object changes only as the view "
                                                  "changes",
                                           doc="Mean length of a lookalike's firing streak "
                                               "(0: independent frames; else >= 1).")
    """Mean length of a lookalike's firing streak (camera frames). 0: it fires independently
    in each frame with ``lookalike_prob``; >= 1: each lookalike is a two-state Markov chain
    (quiet/firing) with P(firing -> firing) = 1 - 1/L and P(quiet -> firing) chosen so that it
    fires in a fraction ``lookalike_prob`` of frames, the same in every camera that sees it
    (our assumption: a detector's response to a fixed object changes only as the view
    changes, so its false boxes come in runs)."""
    miss_enter_prob: float = param(0.0, unit="", range=PROBABILITY,
                                   source="assumption: off by default (misses independent "
                                          "frame to frame)",
                                   doc="P(hit -> miss) per camera frame of an agent's "
                                       "detector chain.")
    """P(hit -> miss) per camera frame of a per-agent two-state Markov chain: in the miss
    state the detector does not see the agent at all (pose, clothing, contrast); in the hit
    state the range model applies. 0: no miss streaks (misses independent frame to frame)."""
    miss_stay_prob: float = param(0.0, unit="", range=PROBABILITY,
                                  source="assumption: off by default",
                                  doc="P(miss -> miss) per camera frame.")
    """P(miss -> miss) per camera frame; mean miss streak 1 / (1 - p) frames."""
    nonpedestrian_accept_prob: float = param(0.2, unit="", range=PROBABILITY,
                                             source="assumption: a rider is a person half "
                                                    "hidden by the bicycle; detectors "
                                                    "trained on walkers fire on some riders",
                                             doc="Factor on the detection probability of a "
                                                 "moving non-pedestrian (a cyclist).")
    """Factor on the detection probability of a moving non-pedestrian (a cyclist): the person
    detector rejects it in the other 1 - p of the frames (our assumption: a rider is a person
    half hidden by the bicycle; detectors trained on walkers fire on some riders)."""
    calib_yaw_sigma_deg: float = param(1.5, unit="deg", range=NON_NEGATIVE,
                                       source="assumption: our choice",
                                       doc="Standard deviation of each camera's extrinsic "
                                           "yaw error, drawn once per run.")
    """Standard deviation of each camera's extrinsic yaw error, drawn once per run (deg)."""
    calib_yaw_offset_deg: tuple[float, ...] = param((), unit="deg", range=YAW_DEG,
                                                    source="setting: a fixed calibration "
                                                           "error to study (none by "
                                                           "default)",
                                                    doc="Fixed extrinsic yaw error per camera "
                                                        "added to the random one; empty: "
                                                        "none.")
    """Fixed extrinsic yaw error per camera added to the random one (deg); empty: none."""
    calib_xy_sigma_m: float = param(0.05, unit="m", range=NON_NEGATIVE,
                                    source="assumption: our choice",
                                    doc="Standard deviation of each camera's extrinsic "
                                        "position error, once per run.")
    """Standard deviation of each camera's extrinsic position error, once per run (m)."""
    calib_focal_rel_sigma: float = param(0.02, unit="", range=NON_NEGATIVE,
                                         source="assumption: our choice",
                                         doc="Relative standard deviation of the intrinsic "
                                             "focal-length error, once per run.")
    """Relative standard deviation of the intrinsic focal-length error, once per run."""

    def __post_init__(self) -> None:
        check_fields(self, "camera", _error)
        L = self.lookalike_streak_frames
        if 0 < L < 1:
            raise _bad("camera.lookalike_streak_frames", f"0 or a number >= 1, got {L!r}")
        if L and self.lookalike_quiet_to_fire_prob > 1:
            raise _bad("camera.lookalike_streak_frames",
                       f"streaks of at least "
                       f"{self.lookalike_prob / (1 - self.lookalike_prob):.3g} frames for "
                       f"lookalike_prob {self.lookalike_prob} (too short for a chain firing "
                       f"that often), got {L!r}")
        if not self.yaws_deg:
            raise _bad("camera.yaws_deg", "at least one yaw (deg), got []")
        object.__setattr__(self, "yaws_deg", tuple(float(y) for y in self.yaws_deg))
        off = tuple(float(y) for y in self.calib_yaw_offset_deg)
        if off and len(off) != len(self.yaws_deg):
            raise _bad("camera.calib_yaw_offset_deg",
                       f"one value per camera ({len(self.yaws_deg)}), got {len(off)}")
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

    sigma_xy_m: float = param(0.05, unit="m", range=NON_NEGATIVE,
                              source="assumption: AMCL-like (our choice)",
                              doc="Stationary standard deviation of the x and y error.")
    """Stationary standard deviation of the x and y error (m); AMCL-like (our choice)."""
    sigma_yaw_deg: float = param(0.3, unit="deg", range=NON_NEGATIVE,
                                 source="assumption: AMCL-like (our choice)",
                                 doc="Stationary standard deviation of the yaw error.")
    """Stationary standard deviation of the yaw error (deg)."""
    correlation_s: float = param(2.0, unit="s", range=POSITIVE,
                                 source="assumption: our choice",
                                 doc="Correlation time of the error.")
    """Correlation time of the error (s)."""

    def __post_init__(self) -> None:
        check_fields(self, "localization", _error)


@dataclass(frozen=True)
class StaticMapConfig:
    """Occupancy grid of the static map (buildings) used to filter LIDAR points."""

    resolution_m: float = param(0.2, unit="m", range=POSITIVE,
                                source="assumption: our choice", doc="Cell size.")
    """Cell size (m)."""
    dilation_m: float = param(0.35, unit="m", range=NON_NEGATIVE,
                              source="assumption: our choice, covers range noise and "
                                     "localization error at a wall",
                              doc="Cells within this distance of a building are occupied.")
    """Cells within this distance of a building are occupied (m)."""

    def __post_init__(self) -> None:
        check_fields(self, "static_map", _error)


@dataclass(frozen=True)
class DynamicMeansConfig:
    """Dynamic Means parameters (Campbell et al. 2013) and the cluster velocity filter."""

    lambda_m2: float = param(0.6, unit="m^2", range=POSITIVE,
                             source="assumption: our choice",
                             doc="New-cluster cost: a point farther than sqrt(lambda) from "
                                 "every cluster starts one.")
    """New-cluster cost (m^2): a point farther than sqrt(lambda) from every cluster starts one."""
    t_q_frames: float = param(25.0, unit="frames", range=Interval(1.0, None, "neither"),
                              source="assumption: our choice, 0.5 s at 50 Hz",
                              doc="Frames a cluster may stay unobserved before it dies.")
    """Frames a cluster may stay unobserved before it dies (25 frames = 0.5 s at 50 Hz)."""
    k_tau: float = param(1.05, unit="", range=Interval(1.0, None),
                         source="assumption: our choice",
                         doc="Old-cluster weight decay parameter.")
    """Old-cluster weight decay parameter (>= 1)."""
    max_iterations: int = param(5, unit="", range=Interval(1, None),
                                source="assumption: our choice, labels settle in a few",
                                doc="Assignment/update iterations per frame.")
    """Assignment/update iterations per frame (the loop stops earlier when labels settle)."""
    max_range_m: float = param(30.0, unit="m", range=POSITIVE,
                               source="assumption: camera detections end at "
                                      "camera.max_range_m, so no cluster farther can be "
                                      "confirmed",
                               doc="LIDAR returns farther than this from the sensor are not "
                                   "clustered.")
    """LIDAR returns farther than this from the sensor are not clustered (m): a cluster there
    can never be confirmed, since camera detections end at ``camera.max_range_m``. The
    pipeline then casts its scans only this far; :class:`fusion.lidar.Lidar` itself emulates
    the full ``lidar.max_range_m``."""
    use_blobs: bool = param(False, unit="",
                            source="setting: off gives the published algorithm",
                            doc="Cluster blobs of consecutive scan points as weighted "
                                "points instead of single points.")
    """Cluster blobs of consecutive scan points as weighted points instead of single points:
    fewer items per frame, but extended objects (benches, wall residue) split differently from
    the published algorithm (see :mod:`fusion.dynamic_means`)."""
    blob_gap_m: float = param(0.15, unit="m", range=NON_NEGATIVE,
                              source="assumption: our choice",
                              doc="Consecutive scan points closer than this are one blob.")
    """Consecutive scan points closer than this are one blob (``use_blobs``) (m)."""
    alpha: float = param(0.5, unit="", range=Interval(0.0, 1.0, "right"),
                         source="assumption: our choice",
                         doc="Alpha of the alpha-beta filter on cluster centres.")
    """Alpha of the alpha-beta filter on cluster centres."""
    beta: float = param(0.05, unit="", range=Interval(0.0, 1.0, "right"),
                        source="assumption: our choice",
                        doc="Beta of the alpha-beta filter on cluster centres.")
    """Beta of the alpha-beta filter on cluster centres."""

    def __post_init__(self) -> None:
        check_fields(self, "dynamic_means", _error)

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

    method: str = param("df_shared", unit="", choices=ASSOCIATIONS,
                        source="measured: the best reading on held-out seeds of "
                               "fusion.comparison, one setting for all calibration "
                               "conditions (docs/results.md, comparison)",
                        doc="Associator whose hits confirm the online tracks, by name in "
                            "fusion.association_rules.ASSOCIATIONS.")
    """Associator whose hits confirm the online tracks, by its name in
    :data:`fusion.association_rules.ASSOCIATIONS` (``"df"``, ``"mlf"``, ``"mlf_nogate"``,
    ``"df_shared"``, ``"df_centre"``, ``"df_centre_shared"``)."""
    df_sigma_rad2: float = param(0.01, unit="rad^2", range=POSITIVE,
                                 source="measured: tuned for df_shared with a 4 s decay on "
                                        "the training seeds of fusion.comparison, all "
                                        "conditions at once",
                                 doc="sigma of eq. 1, h = exp(-d^2 / (2 sigma)).")
    """sigma of eq. 1, h = exp(-d^2 / (2 sigma)) (rad^2; tuned for ``df_shared`` with a 4 s
    decay by :mod:`fusion.comparison`)."""
    df_gate_rad: float = param(0.5, unit="rad", range=POSITIVE,
                               source="assumption: our choice",
                               doc="DF gives no hit beyond this summed angular distance.")
    """DF gives no hit beyond this summed angular distance (rad)."""
    mlf_gate_rad: float = param(0.06, unit="rad", range=POSITIVE,
                                source="assumption: our choice",
                                doc="MLF: the best-aligned cluster gets a hit only if its "
                                    "summed angular distance is below this.")
    """MLF: the best-aligned cluster gets a hit only if its summed angular distance is below
    this (rad)."""
    hit_threshold: float = param(24.0, unit="", range=NON_NEGATIVE,
                                 source="measured: df_shared's operating point (4 s decay) "
                                        "at 1.5 false tracks per minute on the synthetic "
                                        "ROC scene (fusion.synthetic_roc, seed 0: 23.65)",
                                 doc="Accumulated hits that make a cluster a pedestrian "
                                     "track.")
    """Accumulated hits that make a cluster a pedestrian track (default: the operating point
    of ``df_shared`` with a 4 s decay at 1.5 false tracks per minute on the synthetic ROC
    scene, :mod:`fusion.synthetic_roc`, seed 0: 23.65)."""
    hit_decay_s: float = param(4.0, unit="s", range=POSITIVE, finite=False,
                               source="measured: tuned for df_shared on the training seeds "
                                      "of fusion.comparison, all conditions at once (the "
                                      "reading in which non-pedestrians 'become less likely "
                                      "over time to have a high hit count'; inf: the raw "
                                      "sum)",
                               doc="Time constant of the exponential decay of accumulated "
                                   "hits; a cluster's score is the peak of the decayed sum "
                                   "(inf: the raw sum).")
    """Time constant of the exponential decay of accumulated hits (s). A cluster's score is
    the running peak of ``sum_i h_i exp(-(t - t_i) / hit_decay_s)`` (so confirmation never
    expires); ``inf`` gives the raw sum over the track's life. The decayed sum divided by the
    time constant is the cluster's recent hit rate, so this is also the "hit rate" reading."""

    def __post_init__(self) -> None:
        check_fields(self, "association", _error)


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
    noise: bool = param(True, unit="",
                        source="setting: off only for exact tests",
                        doc="False turns off every random error of the sensors and the "
                            "localization.")
    """False turns off every random error (range noise, dropouts, pixel noise, misses, false
    boxes, calibration and localization error) for exact tests."""
    batch_s: float = param(1.0, unit="s", range=POSITIVE,
                           source="setting: speed; with noise, the random streams are "
                                  "consumed per batch",
                           doc="Longest stretch of sensor time processed in one vectorised "
                               "batch.")
    """Longest stretch of sensor time processed in one vectorised batch (s)."""
    sensors: tuple[str, ...] = param(("lidar", "camera"), unit="", choices=SENSORS,
                                     source="paper: section III-A, a 2D LIDAR and a camera "
                                            "rig",
                                     doc="The sensors, by name in the sensor registry "
                                         "(fusion.sensors.SENSORS); the first is the "
                                         "reference sensor.")
    """The sensors on the vehicle, by their names in :data:`fusion.sensors.SENSORS`, each
    built from this config (``"lidar"`` from ``lidar``, ``"camera"`` from ``camera``). The
    first is the reference sensor: its clock is the localization error's grid, the truth
    table's ranges and :meth:`~fusion.perception.FusionPerception.sensor_table` are measured
    from its mount and the static world is culled around it. A name may be given twice (two
    sensors alike, each its own noise)."""

    def __post_init__(self) -> None:
        check_fields(self, "", _error)
        if not self.sensors:
            raise _bad("sensors", "at least one sensor name, got []")
        object.__setattr__(self, "sensors", tuple(self.sensors))
