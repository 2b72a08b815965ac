"""The sensors of the fusion perception: one interface, and the registry users add theirs to.

A sensor measures the world's state at its own frame times and hands the pipeline what it
consumes (:class:`Measurement`): map-frame points (LIDAR-like returns, clustered by Dynamic
Means) and/or bearing boxes (camera-like detections, fused with the clusters by DF/MLF). The
pipeline (:class:`fusion.perception.FusionPerception`) takes a sequence of sensors, so a second
LIDAR or a new camera model is a new object, not an edit of the pipeline::

    from fusion.sensors import SENSORS, Measurement, PointFrames

    @SENSORS.register("ring5")
    class Ring5:  # sees every person within 5 m exactly, one point each
        rate_hz, reach_m, mount_xy_m = 10.0, 5.0, (0.0, 0.0)

        def __init__(self, build): ...
        def measure(self, state, frames): ...

and ``sensors = ["lidar", "camera", "ring5"]`` in ``[perception.fusion]``. A registry entry is
a factory: called with a :class:`SensorBuild` (the config, the sensor's own generator,
``compiled``), it returns the sensor. The built-ins are registered here by reference, so this
module imports none of them (the config reads the names for its choices without importing the
sensors' compiled kernels).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from campus_core.registry import Registry

if TYPE_CHECKING:
    from fusion.config import FusionPerceptionConfig
    from fusion.static_map import OccupancyGrid
    from fusion.world import StaticWorld


@dataclass(frozen=True)
class WorldState:
    """What every sensor of a batch sees: the snapshots' agents and the static world.

    Attributes
    ----------
    step_t_s : (s,) float array
        The batch's snapshot times (s); the first is the previous batch's last, the others
        are its output steps.
    person_id : (n,) str array
        The agents of the batch, sorted; rows of :class:`SensorFrames` index them.
    person_kind : (n,) int8 array
        :data:`fusion.camera_constants.AGENT_PEDESTRIAN` or ``AGENT_NONPEDESTRIAN`` per agent.
    world : StaticWorld
        Buildings and clutter near the batch (culled around the reference sensor).
    static_map : OccupancyGrid
        The mapped static obstacles, what the vehicle knows (the static-map filter).
    noise : bool
        False: sensors make no random errors (exact tests).
    compiled : bool
        Use compiled kernels where a sensor has them (same values as numpy).
    """

    step_t_s: np.ndarray
    person_id: np.ndarray
    person_kind: np.ndarray
    world: StaticWorld
    static_map: OccupancyGrid
    noise: bool
    compiled: bool

    @property
    def n_out(self) -> int:
        """Output steps of the batch (every snapshot but the first)."""
        return len(self.step_t_s) - 1

    def output_step(self, times_s: np.ndarray) -> np.ndarray:
        """Output step (0..n_out-1) whose interval ``(t[j], t[j+1]]`` holds each time."""
        return np.searchsorted(self.step_t_s, times_s, "left") - 1


@dataclass(frozen=True)
class SensorFrames:
    """The world's state at one sensor's frame times: the vehicle and the agents near it.

    Attributes
    ----------
    t_s : (f,) float array
        Frame times (s), ``k / rate_hz`` inside the batch.
    pose : (f, 3) float array
        True front-bumper pose per frame: x, y (m), yaw (rad, unwrapped).
    pose_error : (f, 3) float array
        Localization error (believed minus true pose) per frame.
    person_frame, person_row : (r,) int arrays
        Frame and agent (row of :attr:`WorldState.person_id`) of every agent present.
    person_xy, person_vxy : (r, 2) float arrays
        True positions (m) and velocities (m/s) at the frame times.
    """

    t_s: np.ndarray
    pose: np.ndarray
    pose_error: np.ndarray
    person_frame: np.ndarray
    person_row: np.ndarray
    person_xy: np.ndarray
    person_vxy: np.ndarray


@dataclass(frozen=True)
class PointFrames:
    """Map-frame points of a run of frames (LIDAR-like returns), without the points the
    static map explains.

    Attributes
    ----------
    t_s : (f,) float array
        Frame times (s).
    xy : (p, 2) float array
        Points in the map frame of the believed pose (m), frame by frame.
    frame : (p,) int array
        Frame of each point, non-decreasing.
    beam : (p,) int array, optional
        Beam of each point in a scan (blobs of consecutive beams, ``use_blobs``).
    origin_xy : (f, 2) float array, optional
        Believed sensor position per frame (m), with ``beam``.
    beam_step_rad : float, optional
        Angle between consecutive beams (rad), with ``beam``.
    person_returns : (n, n_out) int array, optional
        Returns that truly came from each agent, per output step (the truth table's
        ``lidar_returns``); None: none counted.
    """

    t_s: np.ndarray
    xy: np.ndarray
    frame: np.ndarray
    beam: np.ndarray | None = None
    origin_xy: np.ndarray | None = None
    beam_step_rad: float | None = None
    person_returns: np.ndarray | None = None


@dataclass(frozen=True)
class BearingBoxes:
    """Camera-like detections of a run of frames as bearing vectors in the map frame.

    Attributes
    ----------
    t_s : (f,) float array
        Frame times (s).
    frame : (m,) int array
        Frame of each box.
    origin_xy : (m, 2) float array
        Believed position of the camera that saw the box (m).
    bearing_rad : (m, 3) float array
        Map-frame bearings of the box's left, middle and right edges (rad, left largest).
    """

    t_s: np.ndarray
    frame: np.ndarray
    origin_xy: np.ndarray
    bearing_rad: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)


@dataclass(frozen=True)
class Measurement:
    """What one sensor measured in a batch: points, boxes, or both."""

    points: PointFrames | None = None
    boxes: BearingBoxes | None = None


class Sensor(Protocol):
    """A sensor on the vehicle: measures the world's state at its frame times.

    Attributes
    ----------
    rate_hz : float
        Frame rate: frames at ``k / rate_hz`` (integer k).
    reach_m : float
        Farthest distance it senses (m): the static world handed to the sensors reaches this
        far around the reference sensor, and the co-simulation hands over the persons this
        close to the vehicle (:func:`fusion.perception.sensor_reach_m`).
    mount_xy_m : (float, float)
        Mount position in the vehicle frame from the front bumper (m, + forward, + left).
    """

    rate_hz: float
    reach_m: float
    mount_xy_m: tuple[float, float]

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        """The measurements of ``frames`` (its own randomness from its own generator)."""
        ...


@dataclass(frozen=True)
class SensorBuild:
    """What a sensor factory is given.

    Attributes
    ----------
    config : FusionPerceptionConfig
        The whole fusion config (a sensor reads its own section).
    rng : numpy.random.Generator
        The sensor's own generator (the perception root's child for this sensor).
    spawn : callable
        ``spawn(n)``: n further children of the perception's root, spawned after those of
        every sensor and of the localization error.
    compiled : bool
        Use compiled kernels (same output as numpy).
    """

    config: FusionPerceptionConfig
    rng: np.random.Generator
    spawn: Callable[[int], list[np.random.Generator]]
    compiled: bool = True


#: A sensor factory: a :class:`SensorBuild` in, a :class:`Sensor` out.
SensorFactory = Callable[[SensorBuild], Sensor]

#: Sensor name -> factory; ``FusionPerceptionConfig.sensors`` chooses from these names.
SENSORS: Registry[SensorFactory] = Registry("sensor", group="sensors")
SENSORS.register("lidar", "fusion.lidar:LidarSensor.build",
                 summary="2D LIDAR of [perception.fusion.lidar] (paper: SICK LMS151)")
SENSORS.register("camera", "fusion.camera:CameraSensor.build",
                 summary="camera rig and person detector of [perception.fusion.camera]")
