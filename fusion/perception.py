"""Fusion perception: LIDAR + cameras -> static filter -> Dynamic Means -> MLF/DF -> tracks.

Contract with the co-simulation loop
------------------------------------
One :class:`FusionPerception` per shuttle (each has its own calibration error and noise).
Per SUMO step the loop passes the shuttle's *true front-bumper pose* and the persons near it::

    perception = FusionPerception(config, buildings, clutter, rng)
    for each SUMO step:
        tracks = perception.step(t_s, pose, person_ids, person_xy, person_vxy)
    rows = perception.tracks_table()          # retroactive confirmed tracks, for tracks.csv

- ``t_s``: simulation time (s), strictly increasing; ``pose``: ``(x_m, y_m, yaw_rad)`` of the
  front bumper in the map frame (yaw CCW from +x); ``person_ids``: (n,) str array;
  ``person_xy``, ``person_vxy``: (n, 2) positions (m) and velocities (m/s) of the persons that
  could be in range (the ~55 m context subscription; anyone farther than the 50 m LIDAR range
  is ignored anyway).
- Sensors run on their own clocks: LIDAR frames at ``k / lidar.rate_hz``, camera frames at
  ``k / camera.rate_hz`` (integer k). A call for ``t_s`` processes every sensor frame in
  ``(t_prev, t_s]``, with shuttle pose (yaw unwrapped) and persons linearly interpolated
  between the two snapshots; a person present in only one snapshot is extrapolated from it
  with its velocity. The first call only records its snapshot.
- ``step`` returns the *online* :class:`Tracks` at ``t_s``: clusters observed in a LIDAR frame
  in ``(t_prev, t_s]`` whose accumulated hits (of ``fusion.method``) have reached
  ``fusion.hit_threshold``. Track ids are Dynamic Means cluster ids (ints, unique per
  perception object).
- :meth:`FusionPerception.process` takes many snapshots at once and is the same computation
  in larger vectorised batches (up to ``batch_s`` of sensor time each): perception does not
  feed back into SUMO, so the loop should collect snapshots and call it every simulated
  second or so (about 80x faster than real time on one core, against ~30x for ``step`` every
  0.1 s; ``benchmarks/bench_fusion.py``). Without noise both give identical output; with noise
  the random streams are consumed per batch, so the same seed and the same calling pattern
  give the same output, byte for byte.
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
  (children spawned in ``__init__``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from shapely.geometry import Polygon

from fusion.association import (
    Associator,
    DistributedFusion,
    MaximumLikelihoodFusion,
    alignment_distance,
    pair_boxes_with_clusters,
)
from fusion.camera import Calibration, CameraRig
from fusion.config import PerceptionConfig
from fusion.dynamic_means import DynamicMeans, scan_blobs
from fusion.lidar import Lidar, scan_points
from fusion.localization import LocalizationError
from fusion.static_map import OccupancyGrid, rasterize
from fusion.world import Clutter, StaticWorld
from sumo_net.errors import InputError


@dataclass(frozen=True)
class Tracks:
    """Confirmed pedestrian tracks at one instant.

    Attributes
    ----------
    t_s : float
        Time (s).
    track_id : (m,) int array
    xy : (m, 2) float array
        Map-frame positions (m).
    vxy : (m, 2) float array
        Velocities (m/s).
    """

    t_s: float
    track_id: np.ndarray
    xy: np.ndarray
    vxy: np.ndarray

    def __len__(self) -> int:
        return len(self.track_id)


def default_associators(config: PerceptionConfig) -> dict[str, Associator]:
    """MLF and DF built from ``config.fusion``."""
    f = config.fusion
    return {"df": DistributedFusion(f.df_sigma_rad2, f.df_gate_rad),
            "mlf": MaximumLikelihoodFusion(f.mlf_gate_rad)}


def _compose(pose: np.ndarray, mx: float, my: float) -> np.ndarray:
    c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    return np.c_[pose[:, 0] + c * mx - s * my, pose[:, 1] + s * mx + c * my, pose[:, 2]]


def _frame_times(t0: float, t1: float, rate: float) -> tuple[np.ndarray, np.ndarray]:
    k0 = int(np.floor(t0 * rate + 1e-9)) + 1
    k1 = int(np.floor(t1 * rate + 1e-9))
    k = np.arange(k0, k1 + 1, dtype=np.int64)
    return k, k / rate


class FusionPerception:
    """The paper's pedestrian tracker on one shuttle (see the module docstring for the loop).

    Parameters
    ----------
    config : PerceptionConfig
        Sensors, filters and fusion parameters.
    buildings : sequence of shapely.Polygon
        Mapped static obstacles: seen by the sensors and in the static map.
    clutter : Clutter, optional
        Unmapped static objects: seen by the sensors, not in the static map.
    rng : numpy.random.Generator
        Root generator of this perception (children are spawned for each noise source).
    associators : mapping of str to Associator, optional
        Fusion methods whose hits are accumulated side by side (default MLF and DF);
        ``config.fusion.method`` names the one that confirms online tracks.
    """

    def __init__(
        self,
        config: PerceptionConfig,
        buildings: Sequence[Polygon],
        clutter: Clutter | None = None,
        rng: np.random.Generator | None = None,
        associators: Mapping[str, Associator] | None = None,
    ) -> None:
        if rng is None:
            raise InputError("FusionPerception: rng (a numpy Generator) is required")
        self.config = config
        self.buildings = tuple(buildings)
        self.clutter = clutter if clutter is not None else Clutter.empty()
        self.associators = dict(associators or default_associators(config))
        if config.fusion.method not in self.associators:
            raise InputError(f"perception config: fusion.method {config.fusion.method!r} is not "
                             f"one of the associators {sorted(self.associators)}")
        r_lidar, r_cam, r_loc, r_cal = rng.spawn(4)
        self._rng_lidar, self._rng_cam = r_lidar, r_cam
        noise = config.noise
        self.calibration = (Calibration.draw(config.camera, r_cal) if noise
                            else Calibration.exact(len(config.camera.yaws_deg)))
        self.localization = LocalizationError(config.localization, r_loc, noise)
        self.lidar = Lidar(config.lidar)
        self.cameras = CameraRig(config.camera, self.calibration)
        self.clusterer = DynamicMeans(config.dynamic_means)
        self._world: StaticWorld | None = None
        self._grid: OccupancyGrid | None = None
        self._prev: tuple | None = None
        self._hits = {k: np.zeros(0) for k in self.associators}
        self._carry = (np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros((0, 2)))
        self._hist: list[dict[str, np.ndarray]] = []
        self._truth: list[tuple[np.ndarray, ...]] = []
        self._sensor: list[np.ndarray] = []
        self.n_lidar_frames = 0
        self.n_camera_frames = 0

    # ----------------------------------------------------------------- lazy static parts
    @property
    def world(self) -> StaticWorld:
        """Primitive arrays of buildings and clutter (built on first use)."""
        if self._world is None:
            self._world = StaticWorld.build(self.buildings, self.clutter)
        return self._world

    @property
    def grid(self) -> OccupancyGrid:
        """The static-map occupancy grid (rasterised on first use)."""
        if self._grid is None:
            self._grid = rasterize(self.buildings, self.config.static_map)
        return self._grid

    # ----------------------------------------------------------------- public API
    def step(
        self,
        t_s: float,
        pose: Sequence[float],
        person_ids: np.ndarray,
        person_xy: np.ndarray,
        person_vxy: np.ndarray,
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

        Returns
        -------
        Tracks
            Confirmed tracks observed since the previous call.
        """
        out = self.process([t_s], [pose], [person_ids], [person_xy], [person_vxy])
        return out[-1]

    def process(
        self,
        times_s: Sequence[float],
        poses: Sequence[Sequence[float]],
        person_ids: Sequence[np.ndarray],
        person_xy: Sequence[np.ndarray],
        person_vxy: Sequence[np.ndarray],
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

        Returns
        -------
        list of Tracks
            Online tracks at every step time.
        """
        times = np.asarray(times_s, float).reshape(-1)
        poses_a = np.asarray(poses, float).reshape(-1, 3)
        snaps = [
            (float(times[i]), poses_a[i], np.asarray(person_ids[i]).astype(str).reshape(-1),
             np.asarray(person_xy[i], float).reshape(-1, 2),
             np.asarray(person_vxy[i], float).reshape(-1, 2))
            for i in range(len(times))
        ]
        results: list[Tracks] = []
        i = 0
        if self._prev is None and snaps:
            self._prev = snaps[0]
            empty = np.zeros((0, 2))
            results.append(Tracks(snaps[0][0], np.zeros(0, np.int64), empty, empty))
            i = 1
        while i < len(snaps):
            t0 = self._prev[0]
            j = i
            while j + 1 < len(snaps) and snaps[j + 1][0] - t0 <= self.config.batch_s + 1e-9:
                j += 1
            if snaps[i][0] <= t0:
                raise InputError(f"FusionPerception: times must increase, got {snaps[i][0]} "
                                 f"after {t0}")
            results.extend(self._chunk([self._prev, *snaps[i:j + 1]]))
            self._prev = snaps[j]
            i = j + 1
        return results

    def history(self) -> pd.DataFrame:
        """Every cluster observed at every step time, with cumulative hits per method.

        Columns ``time_s, track_id, x_m, y_m, vx_mps, vy_mps, n_points`` and ``hits_<name>``
        for each associator (cumulative up to that step).
        """
        cols = ["time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps", "n_points",
                *[f"hits_{k}" for k in self.associators]]
        if not self._hist:
            return pd.DataFrame({c: [] for c in cols})
        data = {c: np.concatenate([h[c] for h in self._hist]) for c in cols}
        return pd.DataFrame(data)

    def final_hits(self, method: str | None = None) -> np.ndarray:
        """Total hits per cluster id so far (index = track id) for one associator."""
        return self._hits[method or self.config.fusion.method].copy()

    def tracks_table(
        self,
        threshold: float | None = None,
        method: str | None = None,
        retroactive: bool = True,
    ) -> pd.DataFrame:
        """Confirmed tracks as rows ``time_s, track_id, x_m, y_m, vx_mps, vy_mps``.

        Parameters
        ----------
        threshold : float, optional
            Hits that confirm a cluster (default ``fusion.hit_threshold``).
        method : str, optional
            Associator (default ``fusion.method``).
        retroactive : bool
            True: a cluster confirmed at any time is output over its whole life; False: only
            from the step its hits reached the threshold (what :meth:`step` returned).
        """
        h = self.history()
        return confirmed_rows(h, self.final_hits(method), threshold
                              if threshold is not None else self.config.fusion.hit_threshold,
                              method or self.config.fusion.method, retroactive)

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
    def _chunk(self, snaps: list[tuple]) -> list[Tracks]:
        cfg = self.config
        lc, cc = cfg.lidar, cfg.camera
        noise = cfg.noise
        T = np.array([s[0] for s in snaps])
        P = np.array([s[1] for s in snaps])
        P[:, 2] = P[0, 2] + np.unwrap(P[:, 2] - P[0, 2])
        n_out = len(T) - 1
        # Union of persons over the chunk's snapshots.
        all_ids = np.concatenate([s[2] for s in snaps]) if snaps else np.zeros(0, str)
        uid, inv = np.unique(all_ids, return_inverse=True)
        npers, ns = len(uid), len(T)
        X = np.zeros((npers, ns, 2))
        V = np.zeros((npers, ns, 2))
        present = np.zeros((npers, ns), bool)
        off = 0
        for j, s in enumerate(snaps):
            k = len(s[2])
            rows = inv[off:off + k]
            X[rows, j] = s[3]
            V[rows, j] = s[4]
            present[rows, j] = True
            off += k

        def interp(times: np.ndarray):
            j = np.clip(np.searchsorted(T, times, "left") - 1, 0, ns - 2)
            w = (times - T[j]) / (T[j + 1] - T[j])
            pose = P[j] * (1 - w)[:, None] + P[j + 1] * w[:, None]
            a = present[:, j]
            b = present[:, j + 1]
            dt0 = (times - T[j])[None, :, None]
            dt1 = (T[j + 1] - times)[None, :, None]
            wx = w[None, :, None]
            xy = np.where((a & b)[..., None], X[:, j] * (1 - wx) + X[:, j + 1] * wx,
                          np.where(b[..., None], X[:, j + 1] - V[:, j + 1] * dt1,
                                   X[:, j] + V[:, j] * dt0))
            vxy = np.where(b[..., None], V[:, j + 1], V[:, j])
            ex = a | b
            p_i, f_i = np.nonzero(ex)
            return pose, f_i, p_i, xy[p_i, f_i], vxy[p_i, f_i], j

        kl, tl = _frame_times(T[0], T[-1], lc.rate_hz)
        _, tc = _frame_times(T[0], T[-1], cc.rate_hz)
        self.n_lidar_frames += len(tl)
        self.n_camera_frames += len(tc)
        err_l, err_c = self.localization.sample(tl, tc)

        # ---------------- LIDAR
        pose_l, pf, prow, pxy, pvxy, _ = interp(tl)
        sensor_true = _compose(pose_l, lc.mount_x_m, lc.mount_y_m)
        dmc = cfg.dynamic_means
        # Returns beyond the clustering range are dropped below, so cast only that far (the
        # output is the same); the camera's occluders and lookalikes need its range too.
        reach = min(dmc.max_range_m, lc.max_range_m)
        world = (self.world.near(sensor_true[:, :2], max(reach, cc.max_range_m) + 1.0)
                 if len(tl) else self.world)
        phase = (prow * 2.399963) % (2 * np.pi)
        rng_m, lab = self.lidar.measure(sensor_true[:, :2], sensor_true[:, 2], world, pf, pxy,
                                        pvxy, tl, self._rng_lidar, noise, phase, reach)
        sensor_bel = _compose(pose_l + err_l, lc.mount_x_m, lc.mount_y_m)
        pts, fr, bm = scan_points(rng_m, self.lidar.beam_angles_rad, sensor_bel[:, :2],
                                  sensor_bel[:, 2])
        keep = ~self.grid.is_occupied(pts)
        pts, fr, bm = pts[keep], fr[keep], bm[keep]
        if dmc.use_blobs:
            bf, sums, cnts, sse, _ = scan_blobs(pts, fr, bm, dmc.blob_gap_m,
                                                0.5 * np.sqrt(dmc.lambda_m2), sensor_bel[:, :2],
                                                np.radians(lc.resolution_deg))
        else:
            bf, sums, cnts, sse = fr, pts, np.ones(len(pts)), np.zeros(len(pts))
        bounds = np.searchsorted(bf, np.arange(len(tl) + 1))
        c_frame, c_id, c_xy, c_v, c_n = [], [], [], [], []
        for f in range(len(tl)):
            a, b = bounds[f], bounds[f + 1]
            _, ids, xy, vxy, n = self.clusterer.step(float(tl[f]), sums[a:b], cnts[a:b], sse[a:b])
            c_frame.append(np.full(len(ids), kl[f], np.int64))
            c_id.append(ids)
            c_xy.append(xy)
            c_v.append(vxy)
            c_n.append(n)
        cl_k = np.concatenate(c_frame) if c_frame else np.zeros(0, np.int64)
        cl_id = np.concatenate(c_id) if c_id else np.zeros(0, np.int64)
        cl_xy = np.concatenate(c_xy) if c_xy else np.zeros((0, 2))
        cl_v = np.concatenate(c_v) if c_v else np.zeros((0, 2))
        cl_n = np.concatenate(c_n) if c_n else np.zeros(0)
        max_id = self.clusterer.n_ids
        for k in self._hits:
            if len(self._hits[k]) < max_id:
                self._hits[k] = np.r_[self._hits[k], np.zeros(max_id - len(self._hits[k]))]

        # Truth: LIDAR returns per person per output step.
        lf_out = np.searchsorted(T, tl, "left") - 1  # output index (0..n_out-1) per frame
        hitp = lab >= 0
        if hitp.any():
            fi, _bi = np.nonzero(hitp)
            pr = prow[lab[hitp]]
            ret = np.bincount(pr * n_out + lf_out[fi], minlength=npers * n_out)
        else:
            ret = np.zeros(npers * n_out, np.int64)
        ret = ret.reshape(npers, n_out)
        lid = _compose(P, lc.mount_x_m, lc.mount_y_m)
        self._sensor.append(np.c_[T[1:], lid[1:]])
        for j in range(1, ns):
            rows = np.nonzero(present[:, j])[0]
            rr = np.hypot(*(X[rows, j] - lid[j, :2]).T)
            self._truth.append((np.full(len(rows), T[j]), uid[rows], X[rows, j],
                                ret[rows, j - 1], rr))

        # ---------------- cameras
        events: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        if len(tc):
            pose_c, cpf, _cprow, cpxy, _cv, _ = interp(tc)
            look = world.circles[world.lookalike, :2]
            bld = world.segments[: world.n_building_segments]
            boxes = self.cameras.detect(pose_c, pose_c + err_c, cpf, cpxy, bld, look,
                                        self._rng_cam, noise, lc.body_radius_m)
            # Fuse each box with the clusters of the latest LIDAR frame at or before it.
            box_k = np.floor(tc[boxes.frame] * lc.rate_hz + 1e-9).astype(np.int64)
            ck = np.r_[self._carry[0], cl_k]
            cid = np.r_[self._carry[1], cl_id]
            cxy = np.r_[self._carry[2], cl_xy]
            bi, ci = pair_boxes_with_clusters(box_k, ck)
            d, r = alignment_distance(boxes.origin_xy[bi], boxes.bearing_rad[bi], cxy[ci],
                                      cc.person_halfwidth_m)
            inr = r <= cc.max_range_m
            bi, ci, d = bi[inr], ci[inr], d[inr]
            ev_out = np.searchsorted(T, tc[boxes.frame[bi]], "left") - 1
            for name, assoc in self.associators.items():
                h = assoc.hits(d, bi, len(boxes))
                nz = h > 0
                events[name] = (cid[ci[nz]], ev_out[nz], h[nz])
        if len(cl_k):
            last = cl_k == cl_k[-1]
            self._carry = (cl_k[last], cl_id[last], cl_xy[last])

        # ---------------- output per step: clusters observed in (T[j-1], T[j]]
        row_out = np.searchsorted(T, kl / lc.rate_hz, "left") - 1
        ro = row_out[np.searchsorted(kl, cl_k)] if len(cl_k) else np.zeros(0, np.int64)
        # last row per (output, id)
        key = ro * (max_id + 1) + cl_id
        order = np.lexsort((np.arange(len(key)), key))
        ks = key[order]
        lastm = np.r_[ks[1:] != ks[:-1], True] if len(ks) else np.zeros(0, bool)
        sel = order[lastm]
        o_out, o_id = ro[sel], cl_id[sel]
        cum = {}
        for name in self.associators:
            base = self._hits[name][o_id] if len(o_id) else np.zeros(0)
            if name in events and len(events[name][0]):
                eid, eo, ev = events[name]
                cum[name] = base + _cumulative_at(eid, eo, ev, o_id, o_out, n_out)
                np.add.at(self._hits[name], eid, ev)
            else:
                cum[name] = base
        rec = {"time_s": T[1:][o_out], "track_id": o_id, "x_m": cl_xy[sel, 0],
               "y_m": cl_xy[sel, 1], "vx_mps": cl_v[sel, 0], "vy_mps": cl_v[sel, 1],
               "n_points": cl_n[sel]}
        for name in self.associators:
            rec[f"hits_{name}"] = cum[name]
        self._hist.append(rec)
        prim = cum[cfg.fusion.method]
        conf = prim >= cfg.fusion.hit_threshold
        out = []
        bnd = np.searchsorted(o_out, np.arange(n_out + 1))
        # rows are sorted by (output, id) via the key sort
        for j in range(n_out):
            a, b = bnd[j], bnd[j + 1]
            m = conf[a:b]
            s = sel[a:b][m]
            out.append(Tracks(float(T[j + 1]), cl_id[s], cl_xy[s], cl_v[s]))
        return out


def _cumulative_at(eid, eo, ev, qid, qo, n_out):
    """Sum of event values with the same id and output index <= the query's, per query."""
    key_e = eid * (n_out + 1) + eo
    order = np.argsort(key_e, kind="stable")
    ke = key_e[order]
    cs = np.cumsum(ev[order])
    key_q = qid * (n_out + 1) + qo
    pos = np.searchsorted(ke, key_q, "right") - 1
    start = np.searchsorted(ke, qid * (n_out + 1), "left") - 1
    hi = np.where(pos >= 0, cs[np.maximum(pos, 0)], 0.0)
    lo = np.where(start >= 0, cs[np.maximum(start, 0)], 0.0)
    return np.where(pos > start, hi - lo, 0.0)


def confirmed_rows(
    history: pd.DataFrame,
    final_hits: np.ndarray,
    threshold: float,
    method: str,
    retroactive: bool = True,
) -> pd.DataFrame:
    """Rows of confirmed clusters from a :meth:`FusionPerception.history` table.

    Parameters
    ----------
    history : DataFrame
        From :meth:`FusionPerception.history`.
    final_hits : (n_ids,) float array
        Total hits per cluster id (``FusionPerception.final_hits``).
    threshold : float
        Hits that confirm a cluster.
    method : str
        Associator name (column ``hits_<method>``).
    retroactive : bool
        Whole life of confirmed clusters (True) or from confirmation on (False).

    Returns
    -------
    DataFrame
        ``time_s, track_id, x_m, y_m, vx_mps, vy_mps``.
    """
    cols = ["time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps"]
    if len(history) == 0:
        return pd.DataFrame({c: [] for c in cols})
    tid = history["track_id"].to_numpy().astype(np.int64)
    if retroactive:
        fh = np.asarray(final_hits)
        m = fh[np.minimum(tid, len(fh) - 1)] >= threshold if len(fh) else np.zeros(len(tid), bool)
    else:
        m = history[f"hits_{method}"].to_numpy() >= threshold
    out = history.loc[m, cols].reset_index(drop=True)
    out["track_id"] = out["track_id"].astype(np.int64)
    return out
