"""Camera calibration errors beyond a constant yaw: drift, jitter, a position error, a clock.

The camera rig (:class:`fusion.camera.CameraRig`) makes boxes with a calibration error drawn
once per run (a constant yaw, position and focal error per camera) and turns them into
bearings with the nominal calibration. :class:`MiscalibratedCamera` wraps a
:class:`fusion.camera.CameraSensor` and adds the errors of a :class:`MiscalibrationConfig`:

- a yaw that drifts over the run: camera ``j``'s true yaw moves away from its nominal one at
  ``(-1)^j * yaw_drift_deg_per_min`` (a mount that loosens or warms up);
- per-frame yaw jitter: ``N(0, yaw_jitter_deg)`` per camera and frame, independent (roof
  vibration on a moving shuttle);
- a position error: every camera's true position is ``position_offset_m`` (vehicle frame) away
  from the nominal one (a lever arm measured wrong);
- a time offset: each image is taken ``time_offset_s`` before its time stamp (unsynchronised
  camera and LIDAR clocks, capture latency), so it is fused with the LIDAR clusters and pose
  of the stamp time while showing the world of the capture time.

A yaw error ``e`` of a camera turns every bearing the vehicle computes from it by ``-e``
(true yaw = nominal + e; the object at map bearing ``b`` appears at image angle
``b - yaw - nominal - e`` and is projected back with the nominal yaw). Drift and jitter are
applied that way to the back-projected boxes (which targets fall inside an image near its
edges is decided with the constant calibration only: a small-angle approximation). The
position error goes into the rig's calibration, where the boxes are made. The time offset
moves the agents back along their velocities and the true pose back along its frame-to-frame
motion before the boxes are made, and keeps the believed pose of the stamp time.

Every value here is an assumption named as such in its field (no source gives these errors
for the paper's rig); the studies set them (:mod:`fusion.comparison`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from campus_core.fields import NON_NEGATIVE, Interval, check_fields, param
from fusion.camera import CameraSensor
from fusion.errors import FusionConfigError
from fusion.frames import wrap_angle
from fusion.sensors import Measurement, SensorFrames, WorldState

#: Any finite number.
ANY_NUMBER = Interval()


def _error(message: str) -> FusionConfigError:
    return FusionConfigError(message, field=message.split(": ", 1)[0])


@dataclass(frozen=True)
class MiscalibrationConfig:
    """Calibration errors of the camera rig on top of its drawn constant ones."""

    yaw_drift_deg_per_min: float = param(
        0.0, unit="deg/min", range=ANY_NUMBER,
        source="assumption: a loosening or warming mount; the study's value is our choice",
        doc="Rate at which camera j's yaw error grows, with sign (-1)^j.")
    """Rate at which camera ``j``'s yaw error grows from 0 at t = 0, with sign ``(-1)^j``
    (deg/min)."""
    yaw_jitter_deg: float = param(
        0.0, unit="deg", range=NON_NEGATIVE,
        source="assumption: roof vibration on a moving shuttle; the study's value is our "
               "choice",
        doc="Standard deviation of an independent per-frame yaw error of each camera.")
    """Standard deviation of an independent per-frame, per-camera yaw error (deg)."""
    position_offset_m: tuple[float, ...] = param(
        (0.0, 0.0), unit="m", range=ANY_NUMBER,
        source="assumption: a lever arm measured wrong; the study's value is our choice",
        doc="True minus nominal position of every camera, vehicle frame (forward, left).")
    """True minus nominal position of every camera in the vehicle frame (m, forward, left)."""
    time_offset_s: float = param(
        0.0, unit="s", range=ANY_NUMBER,
        source="assumption: unsynchronised clocks or capture latency; the study's value is "
               "our choice",
        doc="Each image is taken this long before its time stamp.")
    """Each image is taken this long before its time stamp (s; negative: after)."""

    def __post_init__(self) -> None:
        check_fields(self, "miscalibration", _error)
        if len(self.position_offset_m) != 2:
            raise FusionConfigError("miscalibration.position_offset_m: expected (forward, "
                                    f"left) in m, got {self.position_offset_m!r}",
                                    field="miscalibration.position_offset_m")
        object.__setattr__(self, "position_offset_m",
                           tuple(float(v) for v in self.position_offset_m))

    @property
    def any(self) -> bool:
        """Whether any error is set."""
        return bool(self.yaw_drift_deg_per_min or self.yaw_jitter_deg
                    or any(self.position_offset_m) or self.time_offset_s)


class _OffsetRig:
    """A camera rig whose boxes' bearings are turned by a per-(frame, camera) yaw error."""

    def __init__(self, rig: Any, owner: MiscalibratedCamera) -> None:
        self._rig = rig
        self._owner = owner

    def __getattr__(self, name: str) -> Any:
        return getattr(self._rig, name)

    def detect(self, *args: Any, **kwargs: Any) -> Any:
        b = self._rig.detect(*args, **kwargs)
        off = self._owner.yaw_error_rad(b.frame, b.camera)
        if off is None:
            return b
        return replace(b, bearing_rad=wrap_angle(b.bearing_rad - off[:, None]))


class MiscalibratedCamera:
    """A :class:`fusion.camera.CameraSensor` with the errors of a :class:`MiscalibrationConfig`.

    Parameters
    ----------
    camera : CameraSensor
        The camera sensor (its rig gets the position error; it is used, not copied).
    config : MiscalibrationConfig
    rng : numpy.random.Generator
        The jitter's generator (one normal per camera and frame, drawn batch by batch).
    """

    def __init__(self, camera: CameraSensor, config: MiscalibrationConfig,
                 rng: np.random.Generator) -> None:
        self.camera = camera
        self.config = config
        self.rng = rng
        self.rate_hz = camera.rate_hz
        self.reach_m = camera.reach_m
        self.mount_xy_m = camera.mount_xy_m
        rig = camera.rig
        if any(config.position_offset_m):
            cal = rig.calibration
            rig.calibration = replace(cal, xy_err_m=cal.xy_err_m
                                      + np.asarray(config.position_offset_m, float))
        self._n_cameras = len(rig.config.yaws_deg)
        self._sign = np.array([(-1.0) ** j for j in range(self._n_cameras)])
        self._frame_t = np.zeros(0)
        camera.rig = _OffsetRig(rig, self)

    @property
    def calibration(self) -> Any:
        """The rig's constant true-minus-nominal calibration (with the position error)."""
        return self.camera.calibration

    def yaw_error_rad(self, frame: np.ndarray, camera: np.ndarray) -> np.ndarray | None:
        """Drift plus jitter of each box's camera at its frame (rad); None: no such error.

        Parameters
        ----------
        frame, camera : (m,) int arrays
            Frame (of the batch being measured) and camera of each box.
        """
        c = self.config
        if not (c.yaw_drift_deg_per_min or c.yaw_jitter_deg):
            return None
        off = np.zeros((len(self._frame_t), self._n_cameras))
        if c.yaw_drift_deg_per_min:
            off += (math.radians(c.yaw_drift_deg_per_min) / 60.0
                    * self._frame_t[:, None] * self._sign[None, :])
        if c.yaw_jitter_deg:
            off += self.rng.normal(0.0, math.radians(c.yaw_jitter_deg), off.shape)
        return off[frame, camera]

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        """The camera's boxes of ``frames`` with the configured errors."""
        self._frame_t = frames.t_s
        dt = self.config.time_offset_s
        if dt and len(frames.t_s):
            frames = captured_before(frames, dt)
        return self.camera.measure(state, frames)


def captured_before(frames: SensorFrames, dt_s: float) -> SensorFrames:
    """``frames`` as captured ``dt_s`` before their time stamps: agents moved back along their
    velocities, the true pose back along its frame-to-frame motion, the believed pose (true
    pose plus error) kept at the stamp time.

    Parameters
    ----------
    frames : SensorFrames
    dt_s : float
        Capture time = stamp time - ``dt_s`` (s).

    Returns
    -------
    SensorFrames
    """
    pose = frames.pose
    if len(frames.t_s) > 1:
        vel = np.gradient(pose, frames.t_s, axis=0)
    else:
        vel = np.zeros_like(pose)
    shifted = pose - vel * dt_s
    return replace(frames, pose=shifted, pose_error=pose + frames.pose_error - shifted,
                   person_xy=frames.person_xy - frames.person_vxy * dt_s)
