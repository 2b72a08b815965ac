"""Camera emulation: pedestrian bounding boxes and their bearing vectors in the map frame.

Each camera is a pinhole (``fx = (W/2) / tan(hfov/2)``, principal point at the image centre)
mounted at a yaw on the vehicle. A box is made with the *true* extrinsics and intrinsics
(which differ from the nominal ones by a calibration error drawn once per run) and turned
back into bearings with the *nominal* calibration and the *localized* pose, as on the vehicle:
that difference is the calibration error DF is robust to (paper III-C).

Box edges: the tangents from the camera to a circle of ``person_halfwidth_m`` around the
person, ``u = cx - fx tan(bearing)`` (u grows to the right, bearings CCW). A box is detected
with probability ``p_near / (1 + exp((r - r50) / scale))`` if at least two of the three rays
(left edge, middle, right edge) reach the person unobstructed by buildings and other persons.
False boxes: Poisson per frame at random columns, and on pedestrian-like clutter.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fusion.camera_constants import (
    AGENT_NONPEDESTRIAN,
    AGENT_PEDESTRIAN,
    BOX_FALSE,
    BOX_LOOKALIKE,
    FALSE_BOX_RANGE_M,
    MAX_EDGE_ANGLE_RAD,
    MIN_TARGET_RANGE_M,
    MIN_VISIBLE_RAYS,
    TARGET_CLEARANCE_M,
    VISIBILITY_RAY_FRACTIONS,
)
from fusion.config import CameraConfig
from fusion.frames import mount_xy, wrap_angle
from fusion.raycast import _circle_t, _segment_t
from fusion.sensors import BearingBoxes, Measurement, SensorBuild, SensorFrames, WorldState

__all__ = [
    "AGENT_NONPEDESTRIAN", "AGENT_PEDESTRIAN", "BOX_FALSE", "BOX_LOOKALIKE", "FALSE_BOX_RANGE_M",
    "MAX_EDGE_ANGLE_RAD", "MIN_TARGET_RANGE_M", "MIN_VISIBLE_RAYS", "TARGET_CLEARANCE_M",
    "VISIBILITY_RAY_FRACTIONS", "Boxes", "Calibration", "CameraRig", "CameraSensor",
    "DetectorStreaks", "markov_states",
]

@dataclass(frozen=True)
class Calibration:
    """True camera parameters relative to the nominal ones (the calibration error).

    Attributes
    ----------
    yaw_err_rad : (c,) float array
        True yaw minus nominal yaw per camera (rad).
    xy_err_m : (c, 2) float array
        True minus nominal mount position per camera, vehicle frame (m).
    focal_scale : (c,) float array
        True focal length / nominal focal length.
    """

    yaw_err_rad: np.ndarray
    xy_err_m: np.ndarray
    focal_scale: np.ndarray

    @staticmethod
    def exact(n_cameras: int) -> Calibration:
        """No calibration error."""
        return Calibration(np.zeros(n_cameras), np.zeros((n_cameras, 2)), np.ones(n_cameras))

    @staticmethod
    def draw(config: CameraConfig, rng: np.random.Generator) -> Calibration:
        """Draw each camera's calibration error once (normal, the config's sigmas)."""
        c = len(config.yaws_deg)
        off = np.radians(np.asarray(config.calib_yaw_offset_deg or np.zeros(c), float))
        return Calibration(
            rng.normal(0.0, np.radians(config.calib_yaw_sigma_deg), c) + off,
            rng.normal(0.0, config.calib_xy_sigma_m, (c, 2)),
            1.0 + rng.normal(0.0, config.calib_focal_rel_sigma, c),
        )


@dataclass(frozen=True)
class Boxes:
    """Bounding boxes of a batch of camera frames, with their map-frame bearing vectors.

    Attributes
    ----------
    frame : (m,) int array
        Camera frame (index into the batch's camera times).
    camera : (m,) int array
        Camera index.
    u_px : (m, 3) float array
        Left, middle, right edge columns (px).
    origin_xy : (m, 2) float array
        Camera position believed from nominal calibration and localized pose (m).
    bearing_rad : (m, 3) float array
        Map-frame bearings of the left, middle and right edge vectors (rad).
    truth : (m,) int array
        Person row (>= 0), :data:`BOX_FALSE` or :data:`BOX_LOOKALIKE` (evaluation only).
    """

    frame: np.ndarray
    camera: np.ndarray
    u_px: np.ndarray
    origin_xy: np.ndarray
    bearing_rad: np.ndarray
    truth: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)


def _occluded(
    origin: np.ndarray,
    target: np.ndarray,
    ray_frame: np.ndarray,
    skip_circle: np.ndarray,
    segments: np.ndarray,
    circles: np.ndarray,
    circle_frame: np.ndarray,
    target_clearance_m: np.ndarray,
) -> np.ndarray:
    """Whether each ray origin -> target hits an obstacle before the target."""
    n = len(origin)
    if n == 0:
        return np.zeros(0, bool)
    vec = target - origin
    dist = np.hypot(vec[:, 0], vec[:, 1])
    d = vec / np.maximum(dist, 1e-9)[:, None]
    lim = dist - target_clearance_m
    occ = np.zeros(n, bool)
    if len(segments):
        t = _segment_t(origin[:, 0:1], origin[:, 1:2], d[:, 0:1], d[:, 1:2],
                       segments[:, 0], segments[:, 1], segments[:, 2], segments[:, 3])
        occ |= np.min(t, axis=1) < lim
    if len(circles):
        # Pair every ray with the circles of its own frame.
        order = np.argsort(circle_frame, kind="stable")
        cf = circle_frame[order]
        lo = np.searchsorted(cf, ray_frame, "left")
        hi = np.searchsorted(cf, ray_frame, "right")
        cnt = hi - lo
        tot = int(cnt.sum())
        if tot:
            ri = np.repeat(np.arange(n), cnt)
            ci = order[np.repeat(lo, cnt) + np.arange(tot) - np.repeat(np.cumsum(cnt) - cnt, cnt)]
            ok = ci != skip_circle[ri]
            ri, ci = ri[ok], ci[ok]
            t = _circle_t(origin[ri, 0], origin[ri, 1], d[ri, 0], d[ri, 1],
                          circles[ci, 0], circles[ci, 1], circles[ci, 2])
            hit = t < lim[ri]
            occ[ri[hit]] = True
    return occ


def markov_states(prev: np.ndarray, u: np.ndarray, stay_prob: float,
                  enter_prob: float) -> np.ndarray:
    """States of two-state Markov chains over frames.

    Parameters
    ----------
    prev : (n,) bool array
        State of each chain before the first frame (True: the "on" state).
    u : (n, f) float array
        Uniform draws in [0, 1), one per chain and frame.
    stay_prob : float
        P(on -> on).
    enter_prob : float
        P(off -> on).

    Returns
    -------
    (n, f) bool array
        State in each frame: ``s_j = u_j < stay_prob`` if ``s_{j-1}`` else ``u_j < enter_prob``.
    """
    out = np.empty(u.shape, bool)
    s = np.asarray(prev, bool)
    for j in range(u.shape[1]):
        s = np.where(s, u[:, j] < stay_prob, u[:, j] < enter_prob)
        out[:, j] = s
    return out


class DetectorStreaks:
    """The detector's memory: per-agent miss streaks and per-lookalike firing streaks.

    Two-state Markov chains stepped at the camera frame rate (``CameraConfig.miss_enter_prob``,
    ``miss_stay_prob``, ``lookalike_streak_frames``). A chain seen for the first time starts
    in its stationary distribution. States persist between batches, keyed by agent id and by
    the lookalike's index in the whole static world.

    Parameters
    ----------
    config : CameraConfig
    rng : numpy.random.Generator
        Source of the chains' draws (its own stream: switching streaks on does not change the
        other sensors' draws).
    """

    def __init__(self, config: CameraConfig, rng: np.random.Generator | None) -> None:
        self.config = config
        self.rng = rng
        self._miss: dict[str, bool] = {}
        self._fire: dict[int, bool] = {}

    @property
    def misses(self) -> bool:
        """Whether agents have miss streaks."""
        return self.config.miss_enter_prob > 0

    @property
    def fires(self) -> bool:
        """Whether lookalikes fire in streaks."""
        return self.config.lookalike_streak_frames > 0

    def _step(self, memory: dict, keys: list, n_frames: int, stay: float,
              enter: float) -> np.ndarray:
        pi = enter / (enter + 1.0 - stay) if enter + 1.0 - stay > 0 else 1.0
        new = [k for k in keys if k not in memory]
        if new:
            start = self.rng.random(len(new)) < pi
            memory.update(zip(new, start.tolist(), strict=True))
        prev = np.array([memory[k] for k in keys], bool)
        st = markov_states(prev, self.rng.random((len(keys), n_frames)), stay, enter)
        if n_frames:
            memory.update(zip(keys, st[:, -1].tolist(), strict=True))
        return st

    def miss(self, agent_ids: np.ndarray, n_frames: int) -> np.ndarray:
        """Miss state of each agent in each of the next ``n_frames`` camera frames: (n, f)
        bool (all False without miss streaks, and no draws)."""
        if not self.misses or not len(agent_ids):
            return np.zeros((len(agent_ids), n_frames), bool)
        c = self.config
        return self._step(self._miss, list(np.asarray(agent_ids).tolist()), n_frames,
                          c.miss_stay_prob, c.miss_enter_prob)

    def fire_prob(self, lookalike_ids: np.ndarray, n_frames: int) -> np.ndarray | None:
        """Probability that each lookalike gives a box in each of the next frames: (f, k),
        1 or 0 from its chain; None without streaks (then ``lookalike_prob`` applies)."""
        if not self.fires:
            return None
        c = self.config
        keys = [int(k) for k in np.asarray(lookalike_ids).tolist()]
        st = self._step(self._fire, keys, n_frames, 1.0 - 1.0 / c.lookalike_streak_frames,
                        c.lookalike_quiet_to_fire_prob)
        return st.T.astype(np.float64)


class CameraRig:
    """The vehicle's cameras and pedestrian detector.

    Parameters
    ----------
    config : CameraConfig
        Geometry, detector and calibration-error model.
    calibration : Calibration
        The true-minus-nominal calibration of this vehicle's rig (draw it once per run).
    rng : numpy.random.Generator, optional
        Source of the detector's randomness (misses, false boxes, pixel noise), used when
        :meth:`detect` is not given one.
    compiled : bool
        Detect with compiled loops (:func:`fusion.kernels.camera.detect`) instead of this
        module's numpy reference; the boxes are the same.
    """

    def __init__(self, config: CameraConfig, calibration: Calibration,
                 rng: np.random.Generator | None = None, compiled: bool = False) -> None:
        self.config = config
        self.calibration = calibration
        self.rng = rng
        self.compiled = compiled
        self._yaw = np.radians(np.asarray(config.yaws_deg))

    def detect(
        self,
        true_pose: np.ndarray,
        believed_pose: np.ndarray,
        person_frame: np.ndarray,
        person_xy: np.ndarray,
        segments: np.ndarray,
        lookalike_xy: np.ndarray,
        rng: np.random.Generator | None = None,
        noise: bool = True,
        body_radius_m: float = 0.22,
        person_scale: np.ndarray | None = None,
        lookalike_p: np.ndarray | None = None,
    ) -> Boxes:
        """Boxes of ``f`` camera frames (every camera of the rig per frame).

        Parameters
        ----------
        true_pose : (f, 3) float array
            True vehicle (front-bumper) pose per frame: x, y (m), yaw (rad).
        believed_pose : (f, 3) float array
            Localized pose per frame, used to project the boxes into the map frame.
        person_frame : (n,) int array
            Frame of each person row.
        person_xy : (n, 2) float array
            Person positions (m).
        segments : (s, 4) float array
            Occluding building edges (m).
        lookalike_xy : (k, 2) float array
            Pedestrian-like clutter positions (m).
        rng : numpy.random.Generator, optional
            Needed when ``noise`` (default: the rig's own).
        noise : bool
            False: every visible person in range is detected exactly, no false boxes.
        body_radius_m : float
            Radius persons occlude with (m).
        person_scale : (n,) float array, optional
            Factor on each person row's detection probability (0 in a miss streak, the
            acceptance probability for a non-pedestrian; see :class:`DetectorStreaks`).
            Default 1. Every row still occludes the others.
        lookalike_p : (f, k) float array, optional
            Probability that each lookalike gives a box in each frame (in every camera that
            sees it). Default ``config.lookalike_prob`` everywhere.

        Returns
        -------
        Boxes
        """
        rng = self.rng if rng is None else rng
        c = self.config
        n_rows = len(np.asarray(person_frame).reshape(-1))
        n_look = len(np.asarray(lookalike_xy).reshape(-1, 2))
        n_fr = len(np.asarray(true_pose).reshape(-1, 3))
        person_scale = (np.ones(n_rows) if person_scale is None
                        else np.ascontiguousarray(person_scale, np.float64).reshape(-1))
        lookalike_p = (np.full((n_fr, n_look), float(c.lookalike_prob)) if lookalike_p is None
                       else np.ascontiguousarray(lookalike_p, np.float64).reshape(n_fr, n_look))
        if self.compiled:
            from fusion.kernels.camera import detect

            return Boxes(*detect(self, true_pose, believed_pose, person_frame, person_xy,
                                 segments, lookalike_xy, rng, noise, body_radius_m,
                                 person_scale, lookalike_p))
        cal = self.calibration
        true_pose = np.asarray(true_pose, float).reshape(-1, 3)
        believed_pose = np.asarray(believed_pose, float).reshape(-1, 3)
        nf, nc = len(true_pose), len(self._yaw)
        pf = np.asarray(person_frame, np.int64).reshape(-1)
        pxy = np.asarray(person_xy, float).reshape(-1, 2)
        look = np.asarray(lookalike_xy, float).reshape(-1, 2)
        # Camera centre is shared by the cameras up to the small calibration offsets: test
        # occlusion once per (frame, target) from the nominal centre.
        cam0 = mount_xy(true_pose, c.mount_x_m, c.mount_y_m)
        nl = len(look)
        tgt_frame = np.r_[pf, np.repeat(np.arange(nf), nl)]
        tgt_xy = np.r_[pxy, np.tile(look, (nf, 1))] if nl else pxy
        tgt_kind = np.r_[np.arange(len(pf)), np.full(nf * nl, BOX_LOOKALIKE)]
        # Source of each target: its person row, or its lookalike index.
        tgt_src = np.r_[np.arange(len(pf)), np.tile(np.arange(nl), nf)].astype(np.int64)
        o = cam0[tgt_frame]
        v = tgt_xy - o
        rng_m = np.hypot(v[:, 0], v[:, 1])
        near = (rng_m <= c.max_range_m) & (rng_m > MIN_TARGET_RANGE_M)
        tgt_frame, tgt_xy, tgt_kind, tgt_src, o, v, rng_m = (
            a[near] for a in (tgt_frame, tgt_xy, tgt_kind, tgt_src, o, v, rng_m))
        tgt_circle = np.where(tgt_kind >= 0, tgt_kind, -1)
        # Three rays per target: tangents of the silhouette and the centre.
        half = np.arcsin(np.minimum(1.0, c.person_halfwidth_m / rng_m))
        brg = np.arctan2(v[:, 1], v[:, 0])
        vis = np.zeros(len(rng_m), np.int64)
        circles = np.c_[pxy, np.full(len(pxy), body_radius_m)]
        for k in VISIBILITY_RAY_FRACTIONS:
            a = brg + k * half
            tx = o + (rng_m * np.cos(k * half))[:, None] * np.c_[np.cos(a), np.sin(a)]
            occ = _occluded(o, tx, tgt_frame, tgt_circle, segments, circles, pf,
                            np.full(len(o), TARGET_CLEARANCE_M))
            vis += ~occ
        visible = vis >= MIN_VISIBLE_RAYS
        tgt_frame, tgt_xy, tgt_kind, tgt_src, rng_m = (
            a[visible] for a in (tgt_frame, tgt_xy, tgt_kind, tgt_src, rng_m))
        is_p = tgt_kind >= 0
        scale_t = (person_scale[np.where(is_p, tgt_src, 0)] if len(person_scale)
                   else np.ones(len(tgt_src)))
        look_t = (lookalike_p[tgt_frame, np.where(is_p, 0, tgt_src)] if lookalike_p.size
                  else np.zeros(len(tgt_src)))
        # Each visible target in each camera's image.
        fx0 = c.fx_px
        cx = c.width_px / 2.0
        rows_f, rows_c, rows_u, rows_truth = [], [], [], []
        for j in range(nc):
            yaw_t = true_pose[tgt_frame, 2] + self._yaw[j] + cal.yaw_err_rad[j]
            nt = len(yaw_t)
            cam = mount_xy(true_pose[tgt_frame], np.full(nt, c.mount_x_m + cal.xy_err_m[j, 0]),
                           np.full(nt, c.mount_y_m + cal.xy_err_m[j, 1]))
            v = tgt_xy - cam
            r = np.hypot(v[:, 0], v[:, 1])
            b = wrap_angle(np.arctan2(v[:, 1], v[:, 0]) - yaw_t)
            h = np.arcsin(np.minimum(1.0, c.person_halfwidth_m / np.maximum(r, 1e-9)))
            fx = fx0 * cal.focal_scale[j]
            ang = np.c_[b + h, b, b - h]
            ok = ((np.abs(b) < np.radians(c.hfov_deg) / 2)
                  & (np.abs(ang).max(axis=1) < MAX_EDGE_ANGLE_RAD))
            u = cx - fx * np.tan(ang)
            ok &= (u[:, 1] >= 0) & (u[:, 1] <= c.width_px)
            if noise:
                if rng is None:
                    raise ValueError("CameraRig.detect: rng is required when noise=True")
                pdet = np.where(is_p,
                                c.detect_prob_near / (1 + np.exp((r - c.detect_range50_m)
                                                                 / c.detect_range_scale_m))
                                * scale_t,
                                look_t)
                ok &= rng.random(len(r)) < pdet
            else:
                ok &= tgt_kind >= 0
            u = np.clip(u[ok], 0.0, c.width_px)
            rows_f.append(tgt_frame[ok])
            rows_c.append(np.full(int(ok.sum()), j))
            rows_u.append(u)
            rows_truth.append(tgt_kind[ok])
            if noise and c.false_boxes_per_frame > 0:
                nfp = rng.poisson(c.false_boxes_per_frame, nf)
                tot = int(nfp.sum())
                if tot:
                    um = rng.uniform(0, c.width_px, tot)
                    w = 2 * fx0 * c.person_halfwidth_m / rng.uniform(*FALSE_BOX_RANGE_M, tot)
                    rows_f.append(np.repeat(np.arange(nf), nfp))
                    rows_c.append(np.full(tot, j))
                    rows_u.append(np.clip(np.c_[um - w / 2, um, um + w / 2], 0.0, c.width_px))
                    rows_truth.append(np.full(tot, BOX_FALSE))
        fr = np.concatenate(rows_f) if rows_f else np.zeros(0, np.int64)
        cm = np.concatenate(rows_c) if rows_c else np.zeros(0, np.int64)
        u = np.concatenate(rows_u) if rows_u else np.zeros((0, 3))
        tr = np.concatenate(rows_truth) if rows_truth else np.zeros(0, np.int64)
        if noise and len(u) and c.pixel_sigma_px > 0:
            u = np.sort(u + rng.normal(0.0, c.pixel_sigma_px, u.shape), axis=1)
        origin, bearing = self.back_project(u, fr, cm, believed_pose)
        return Boxes(fr.astype(np.int64), cm.astype(np.int64), u, origin, bearing,
                     tr.astype(np.int64))

    def back_project(
        self, u_px: np.ndarray, frame: np.ndarray, camera: np.ndarray, believed_pose: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Map-frame origin and bearings of box edges with the nominal calibration.

        Parameters
        ----------
        u_px : (m, 3) float array
            Left, middle, right columns (px).
        frame, camera : (m,) int arrays
            Frame (row of ``believed_pose``) and camera of each box.
        believed_pose : (f, 3) float array
            Localized vehicle pose (m, m, rad).

        Returns
        -------
        origin_xy : (m, 2) float array
        bearing_rad : (m, 3) float array
            Left, middle, right (left is the largest CCW angle).
        """
        c = self.config
        p = believed_pose[frame]
        n = len(frame)
        origin = mount_xy(p, np.full(n, c.mount_x_m), np.full(n, c.mount_y_m))
        b = np.arctan((c.width_px / 2.0 - u_px) / c.fx_px)
        bearing = wrap_angle(p[:, 2:3] + self._yaw[camera][:, None] + b)
        return origin, bearing


class CameraSensor:
    """The :class:`CameraRig` and its detector as a sensor of the pipeline
    (:class:`fusion.sensors.Sensor`).

    Boxes are made with the true pose and calibration and turned into bearings with the
    believed pose and the nominal calibration; lookalike clutter fires, moving
    non-pedestrians are mostly rejected, and agents may be missed in streaks
    (:class:`DetectorStreaks`).

    Parameters
    ----------
    rig : CameraRig
        The cameras and detector (with their calibration and noise generator).
    streaks : DetectorStreaks, optional
        The detector's miss and false-positive streaks (default: none, whatever the camera
        config says).
    body_radius_m : float
        Radius persons occlude with (m): the LIDAR's body circle.
    """

    def __init__(self, rig: CameraRig, streaks: DetectorStreaks | None = None,
                 body_radius_m: float = 0.22) -> None:
        self.rig = rig
        self.streaks = streaks
        self.body_radius_m = body_radius_m
        c = rig.config
        self.rate_hz = float(c.rate_hz)
        self.reach_m = float(c.max_range_m)
        self.mount_xy_m = (float(c.mount_x_m), float(c.mount_y_m))

    @classmethod
    def build(cls, build: SensorBuild) -> CameraSensor:
        """The registry's ``"camera"``: ``[perception.fusion.camera]``; its calibration error
        and streaks draw from two further children of the perception's root, in that order."""
        config = build.config
        r_cal, r_streak = build.spawn(2)
        calibration = (Calibration.draw(config.camera, r_cal) if config.noise
                       else Calibration.exact(len(config.camera.yaws_deg)))
        return cls(CameraRig(config.camera, calibration, build.rng, compiled=build.compiled),
                   DetectorStreaks(config.camera, r_streak) if config.noise else None,
                   config.lidar.body_radius_m)

    @property
    def calibration(self) -> Calibration:
        """The rig's true-minus-nominal calibration."""
        return self.rig.calibration

    def measure(self, state: WorldState, frames: SensorFrames) -> Measurement:
        """Boxes of ``frames`` (none, and no draws, without frames)."""
        if not len(frames.t_s):
            return Measurement()
        cc = self.rig.config
        world = state.world
        look = world.circles[world.lookalike, :2]
        bld = world.segments[: world.n_building_segments]
        scale, look_p = None, None
        if state.noise:
            nonped = state.person_kind != AGENT_PEDESTRIAN
            if nonped.any():
                scale = np.where(nonped[frames.person_row], cc.nonpedestrian_accept_prob, 1.0)
            if self.streaks is not None:
                if self.streaks.misses:
                    miss = self.streaks.miss(state.person_id,
                                             len(frames.t_s))[frames.person_row,
                                                              frames.person_frame]
                    scale = np.where(miss, 0.0, 1.0 if scale is None else scale)
                look_p = self.streaks.fire_prob(world.circle_id[world.lookalike],
                                                len(frames.t_s))
        boxes = self.rig.detect(frames.pose, frames.pose + frames.pose_error,
                                frames.person_frame, frames.person_xy, bld, look, None,
                                state.noise, self.body_radius_m, scale, look_p)
        return Measurement(boxes=BearingBoxes(frames.t_s, boxes.frame, boxes.origin_xy,
                                              boxes.bearing_rad))
