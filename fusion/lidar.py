"""2D LIDAR emulation: scans of pedestrians, buildings and clutter, with noise and dropouts.

A scan is cast from the sensor's *true* pose (the world is where it is); the localized
(noisy) pose is used only afterwards, to put the returns into the map frame
(:func:`scan_points`), as on the vehicle.
"""

from __future__ import annotations

import numpy as np

from fusion.config import LidarConfig
from fusion.frames import mount_pose
from fusion.raycast import NO_HIT, cast_scans
from fusion.sensors import Measurement, PointFrames, SensorBuild, SensorFrames, WorldState
from fusion.static_map import OccupancyGrid
from fusion.world import StaticWorld

#: Beam label codes besides person row indices (>= 0).
LABEL_NONE = NO_HIT
LABEL_BUILDING = -2
LABEL_CLUTTER = -3

# Leg model of ``body = "legs"`` (our choice, typical adult gait): the legs stand
# LEG_SPACING_M / 2 either side of the walking line and swing along it in antiphase, each by
# up to LEG_SWING_M / 2, one full cycle per LEG_STRIDE_M walked; below STANDING_SPEED_MPS a
# person stands with both legs together.
LEG_STRIDE_M = 1.4
LEG_SWING_M = 0.3
LEG_SPACING_M = 0.2
STANDING_SPEED_MPS = 0.1
#: Gait phase offset between consecutive person rows (rad): the golden angle, so that no two
#: persons of a batch walk in step (``body = "legs"``).
GOLDEN_ANGLE_RAD = 2.399963


def person_circles(
    config: LidarConfig,
    xy: np.ndarray,
    vxy: np.ndarray,
    t_s: np.ndarray,
    phase_rad: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Circles the beam plane cuts through each person.

    Parameters
    ----------
    config : LidarConfig
        ``body`` and radii.
    xy, vxy : (n, 2) float arrays
        Person positions (m) and velocities (m/s).
    t_s : (n,) float array
        Time of each row (s), drives the gait phase of ``"legs"``.
    phase_rad : (n,) float array
        Per-person gait phase offset (rad).

    Returns
    -------
    circles : (k, 3) float array
        ``cx, cy, r`` (m); k = n (circle) or 2n (legs).
    row : (k,) int array
        Input row of each circle.
    """
    xy = np.asarray(xy, float).reshape(-1, 2)
    n = len(xy)
    if config.body == "circle":
        return np.column_stack([xy, np.full(n, config.body_radius_m)]), np.arange(n)
    v = np.asarray(vxy, float).reshape(-1, 2)
    sp = np.hypot(v[:, 0], v[:, 1])
    # Walking direction (+x for a person at rest, whose legs do not swing anyway).
    u = np.where(sp[:, None] > 1e-6, v / np.maximum(sp, 1e-6)[:, None], np.array([1.0, 0.0]))
    nrm = np.c_[-u[:, 1], u[:, 0]]
    swing = LEG_SWING_M * np.sin(2 * np.pi * sp * np.asarray(t_s) / LEG_STRIDE_M + phase_rad)
    swing = np.where(sp > STANDING_SPEED_MPS, swing, 0.0)
    left = xy + (LEG_SPACING_M / 2) * nrm + 0.5 * swing[:, None] * u
    right = xy - (LEG_SPACING_M / 2) * nrm - 0.5 * swing[:, None] * u
    circles = np.r_[np.c_[left, np.full(n, config.leg_radius_m)],
                    np.c_[right, np.full(n, config.leg_radius_m)]]
    return circles, np.r_[np.arange(n), np.arange(n)]


class Lidar:
    """A 2D LIDAR: scans many frames at once.

    Parameters
    ----------
    config : LidarConfig
        Sensor parameters.
    rng : numpy.random.Generator, optional
        Source of the range noise and dropouts, used when :meth:`measure` is not given one.
    compiled : bool
        Cast with the compiled kernel (:func:`fusion.kernels.raycast.cast_scans`) instead of
        the numpy reference :func:`fusion.raycast.cast_scans`; the scans are the same.
    """

    def __init__(self, config: LidarConfig, rng: np.random.Generator | None = None,
                 compiled: bool = False) -> None:
        self.config = config
        self.rng = rng
        self.compiled = compiled

    @property
    def beam_angles_rad(self) -> np.ndarray:
        """Beam angles relative to the sensor heading, (n_beams,) (rad)."""
        c = self.config
        return -np.radians(c.fov_deg) / 2 + np.radians(c.resolution_deg) * np.arange(c.n_beams)

    def measure(
        self,
        sensor_xy: np.ndarray,
        sensor_yaw: np.ndarray,
        world: StaticWorld,
        person_frame: np.ndarray,
        person_xy: np.ndarray,
        person_vxy: np.ndarray,
        t_s: np.ndarray,
        rng: np.random.Generator | None = None,
        noise: bool = True,
        person_phase_rad: np.ndarray | None = None,
        max_range_m: float | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Scans of ``f`` frames.

        Parameters
        ----------
        sensor_xy : (f, 2) float array
            True sensor positions (m).
        sensor_yaw : (f,) float array
            True sensor headings (rad).
        world : StaticWorld
            Buildings and clutter (cull it to the neighbourhood first for speed).
        person_frame : (n,) int array
            Frame of each person row.
        person_xy, person_vxy : (n, 2) float arrays
            Person positions (m) and velocities (m/s) in their frame.
        t_s : (f,) float array
            Frame times (s).
        rng : numpy.random.Generator, optional
            Needed when ``noise`` (default: the sensor's own).
        noise : bool
            Range noise and dropouts on (True) or an exact scan (False).
        person_phase_rad : (n,) float array, optional
            Gait phase offsets for ``body = "legs"``.
        max_range_m : float, optional
            Cast only this far (m) when the caller discards farther returns anyway (default:
            the sensor's range).

        Returns
        -------
        range_m : (f, n_beams) float array
            Measured range, ``inf`` for no return (m).
        label : (f, n_beams) int array
            Person row index (>= 0), :data:`LABEL_BUILDING`, :data:`LABEL_CLUTTER` or
            :data:`LABEL_NONE`: what the beam truly hit (for evaluation only).
        """
        c = self.config
        pf = np.asarray(person_frame, np.int64).reshape(-1)
        nw = len(world.circles)
        if c.body == "circle":
            # person_circles stacked under the world's circles, filled in place
            xy = np.asarray(person_xy, float).reshape(-1, 2)
            circles = np.empty((nw + len(xy), 3))
            circles[:nw] = world.circles
            circles[nw:, :2] = xy
            circles[nw:, 2] = c.body_radius_m
            circle_frame = np.empty(nw + len(xy), np.int64)
            circle_frame[:nw] = -1
            circle_frame[nw:] = pf
            prow = np.arange(len(xy))
        else:
            t_s = np.asarray(t_s, float).reshape(-1)
            phase = (np.zeros(len(pf)) if person_phase_rad is None
                     else np.asarray(person_phase_rad, float))
            pc, prow = person_circles(c, person_xy, person_vxy, t_s[pf] if len(pf) else pf,
                                      phase)
            circles = np.vstack([world.circles, pc])
            circle_frame = np.concatenate([np.full(nw, -1, np.int64), pf[prow]])
        step = np.radians(c.resolution_deg)
        reach = c.max_range_m if max_range_m is None else min(max_range_m, c.max_range_m)
        if self.compiled:
            from fusion.kernels.raycast import cast_scans as cast
        else:
            cast = cast_scans
        rng_m, lab = cast(
            sensor_xy, sensor_yaw, -np.radians(c.fov_deg) / 2, step, c.n_beams,
            reach, world.segments, circles, circle_frame, world.one_sided,
        )
        ns, nc = len(world.segments), len(world.circles)
        noisy = noise and c.range_sigma_m + c.dropout_prob > 0
        if noisy:
            rng = self.rng if rng is None else rng
            if rng is None:
                raise ValueError("Lidar.measure: rng is required when noise=True")
        if self.compiled:
            from fusion.kernels.lidar import label_returns, noisy_returns

            prow = np.ascontiguousarray(prow, np.int64)
            if noisy:
                # Generator.normal(0, s) is 0 + s * standard_normal(), draw for draw.
                return noisy_returns(rng, rng_m, lab, world.n_building_segments, ns, nc, prow,
                                     float(c.range_sigma_m), float(c.dropout_prob),
                                     float(reach), LABEL_NONE, LABEL_BUILDING, LABEL_CLUTTER)
            return rng_m, label_returns(lab, world.n_building_segments, ns, nc, prow,
                                        LABEL_NONE, LABEL_BUILDING, LABEL_CLUTTER)
        code = np.full(lab.shape, LABEL_NONE, np.int64)
        hit = lab >= 0
        is_bld = hit & (lab < world.n_building_segments)
        code[is_bld] = LABEL_BUILDING
        code[hit & (lab >= world.n_building_segments) & (lab < ns + nc)] = LABEL_CLUTTER
        is_p = hit & (lab >= ns + nc)
        code[is_p] = prow[lab[is_p] - ns - nc]
        if noisy:
            rng_m = rng_m + rng.normal(0.0, c.range_sigma_m, rng_m.shape)
            drop = rng.random(rng_m.shape) < c.dropout_prob
            drop |= rng_m > reach
            rng_m[drop] = np.inf
            code[drop] = LABEL_NONE
        return rng_m, code


def scan_points(
    range_m: np.ndarray,
    beam_angles_rad: np.ndarray,
    sensor_xy: np.ndarray,
    sensor_yaw: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Returns of ``f`` scans as map-frame points, in scan order.

    Parameters
    ----------
    range_m : (f, b) float array
        Ranges, ``inf`` for no return (m).
    beam_angles_rad : (b,) float array
        Beam angles relative to the sensor heading (rad).
    sensor_xy : (f, 2) float array
        Sensor position used for the transform, the *localized* one on a vehicle (m).
    sensor_yaw : (f,) float array
        Sensor heading used for the transform (rad).

    Returns
    -------
    xy : (p, 2) float array
        Points (m), frame-major, beam order within a frame.
    frame : (p,) int array
        Frame of each point.
    beam : (p,) int array
        Beam of each point.
    """
    f, b = np.nonzero(np.isfinite(range_m))
    r = range_m[f, b]
    a = np.asarray(sensor_yaw, float)[f] + np.asarray(beam_angles_rad, float)[b]
    xy = np.c_[sensor_xy[f, 0] + r * np.cos(a), sensor_xy[f, 1] + r * np.sin(a)]
    return xy, f, b


def free_points(
    range_m: np.ndarray,
    beam_angles_rad: np.ndarray,
    sensor_xy: np.ndarray,
    sensor_yaw: np.ndarray,
    static_map: OccupancyGrid,
    compiled: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`scan_points` without the points in occupied cells of the static map.

    Parameters
    ----------
    range_m, beam_angles_rad, sensor_xy, sensor_yaw
        As in :func:`scan_points` (the localized sensor pose).
    static_map : OccupancyGrid
        The static-map filter.
    compiled : bool
        One compiled loop (:func:`fusion.kernels.lidar.free_points`) instead of numpy; same
        points.

    Returns
    -------
    xy, frame, beam
        As in :func:`scan_points`, free points only.
    """
    if compiled:
        from fusion.kernels.lidar import free_points as kernel

        g = static_map
        return kernel(np.ascontiguousarray(range_m, np.float64),
                      np.ascontiguousarray(beam_angles_rad, np.float64),
                      np.ascontiguousarray(sensor_xy, np.float64).reshape(-1, 2),
                      np.ascontiguousarray(sensor_yaw, np.float64),
                      np.ascontiguousarray(g.origin_xy, np.float64), float(g.resolution_m),
                      np.ascontiguousarray(g.occupied, np.bool_))
    pts, fr, bm = scan_points(range_m, beam_angles_rad, sensor_xy, sensor_yaw)
    keep = ~static_map.is_occupied(pts)
    return pts[keep], fr[keep], bm[keep]


class LidarSensor:
    """The :class:`Lidar` as a sensor of the pipeline (:class:`fusion.sensors.Sensor`).

    Scans are cast from the true pose; the returns go into the map frame with the believed
    pose and lose the points in occupied cells of the static map (one pass,
    :func:`free_points`).

    Parameters
    ----------
    lidar : Lidar
        The LIDAR (with its own noise generator).
    clip_range_m : float, optional
        Returns farther than this are of no use to the pipeline (the clustering range,
        ``dynamic_means.max_range_m``): scans are cast only this far; the output is the same.
    """

    def __init__(self, lidar: Lidar, clip_range_m: float | None = None) -> None:
        self.lidar = lidar
        c = lidar.config
        self.rate_hz = float(c.rate_hz)
        self.reach_m = (float(c.max_range_m) if clip_range_m is None
                        else min(float(clip_range_m), float(c.max_range_m)))
        self.mount_xy_m = (float(c.mount_x_m), float(c.mount_y_m))

    @classmethod
    def build(cls, build: SensorBuild) -> LidarSensor:
        """The registry's ``"lidar"``: ``[perception.fusion.lidar]``, clipped at the
        clustering range."""
        return cls(Lidar(build.config.lidar, build.rng, compiled=build.compiled),
                   build.config.dynamic_means.max_range_m)

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        """Scans of ``frames``: the free returns and, per agent and output step, the returns
        that truly hit it."""
        lidar = self.lidar
        lc = lidar.config
        compiled = lidar.compiled
        true = mount_pose(frames.pose, lc.mount_x_m, lc.mount_y_m, compiled)
        phase = (frames.person_row * GOLDEN_ANGLE_RAD) % (2 * np.pi)
        rng_m, lab = lidar.measure(true[:, :2], true[:, 2], state.world, frames.person_frame,
                                   frames.person_xy, frames.person_vxy, frames.t_s, None,
                                   state.noise, phase, self.reach_m)
        believed = mount_pose(frames.pose + frames.pose_error, lc.mount_x_m, lc.mount_y_m,
                              compiled)
        pts, fr, bm = free_points(rng_m, lidar.beam_angles_rad, believed[:, :2],
                                  believed[:, 2], state.static_map, compiled)
        return Measurement(points=PointFrames(
            frames.t_s, pts, fr, bm, believed[:, :2], float(np.radians(lc.resolution_deg)),
            self._returns(state, frames, lab)))

    def _returns(self, state: WorldState, frames: SensorFrames, label: np.ndarray) -> np.ndarray:
        """Beams per (agent, output step) that truly hit the agent, (n, n_out) ints."""
        npers, n_out = len(state.person_id), state.n_out
        step = state.output_step(frames.t_s)
        if self.lidar.compiled:
            from fusion.kernels.lidar import count_returns

            return count_returns(label, np.ascontiguousarray(frames.person_row, np.int64),
                                 step, npers, n_out)
        hitp = label >= 0
        if hitp.any():
            fi, _ = np.nonzero(hitp)
            pr = frames.person_row[label[hitp]]
            ret = np.bincount(pr * n_out + step[fi], minlength=npers * n_out)
        else:
            ret = np.zeros(npers * n_out, np.int64)
        return ret.reshape(npers, n_out)
