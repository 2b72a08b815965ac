"""Incremental candidate windows: chunks of tracks and poses in time order -> windows.

:class:`WindowStream` turns logged rows into the moving observer's candidate windows (one
per observation instant, vehicle, link and observed piece, with its count and speeds),
their (window, track) hits and the pairs of tracks seen together. It is the one pipeline
behind both the batch estimate (all rows in one chunk) and the online one (chunk after
chunk), and gives the same windows either way, bit for bit.

What is final when
------------------
Rows of a later chunk are never earlier than the latest row of the same table so far (the
*horizon* of that table). An instant k is *committed* (computed once, never again) when no
future row can change it:

- a vehicle's pose at k is fixed once a pose row at or after t_k exists, or once the
  vehicle's stream has a gap longer than ``max_pose_gap_s`` before the horizon (instants
  within 1 us of a row take that row's values, so the last row's instant never changes);
- a track's point at k is fixed once a row after t_k (after t_k + velocity_window_s / 2
  for tracks without velocities) exists or its stretch is closed by a gap; new tracks can
  only add instants at or after the tracks' horizon.

Instants after the earliest not-yet-fixed one are *provisional*: recomputed from the
buffered rows at every chunk, so that :meth:`WindowStream.snapshot` always describes
exactly the rows received so far. Buffers keep only the rows that provisional instants
need, so the cost of a chunk is proportional to the chunk and to the few seconds of
provisional instants, not to the history.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from observer.config import ObserverConfig
from observer.dispersion import PairStats, window_pairs
from observer.errors import ObserverInputError
from observer.geometry import LinkGeometry, observed_pieces, sensor_poses
from observer.logs import (
    TIME_EPS_S,
    check_poses,
    check_tracks,
    check_vehicle_ids,
    interpolate,
    interpolate_at,
    row_instants,
    unwrap_continue,
)
from observer.matching import match_points
from observer.windows import Windows, count_in_pieces

#: Error when more than this fraction of sampled track points is far from every link: logs in
#: another frame than the map's put (nearly) all points off the paths. A real perception's
#: tracks include objects off the paths (confirmed clutter, people on lawns), and where few
#: walkers pass they can be most of the points (fusion tracks on a 100 m loop at 0.5 ped/min:
#: 67 of 123 points), so the bar is well above one half.
MAX_FAR_FRACTION = 0.9

_INT = np.int64


def _cat(parts: list[np.ndarray], dtype=float) -> np.ndarray:
    return np.concatenate(parts) if parts else np.zeros(0, dtype)


@dataclass
class _Block:
    """Windows of some instants with their hits (window index local to the block)."""

    k: np.ndarray
    vehicle: np.ndarray  # internal vehicle index
    link: np.ndarray
    x2: np.ndarray
    x1: np.ndarray
    n: np.ndarray
    sv: np.ndarray
    siv: np.ndarray
    hit_window: np.ndarray
    hit_track: np.ndarray
    hit_s: np.ndarray
    hit_speed: np.ndarray
    pairs: PairStats = field(default_factory=PairStats.empty)
    n_points: int = 0
    n_far: int = 0

    @staticmethod
    def empty() -> _Block:
        e = np.zeros(0, _INT)
        f = np.zeros(0)
        return _Block(e, e, e, f, f, e, f, f, e, e, f, f)

    def __len__(self) -> int:
        return len(self.k)


def _concat_blocks(blocks: list[_Block]) -> _Block:
    blocks = [b for b in blocks if len(b) or b.n_points]
    if not blocks:
        return _Block.empty()
    if len(blocks) == 1:
        return blocks[0]
    offs = np.cumsum([0] + [len(b) for b in blocks[:-1]])
    pairs = PairStats.empty()
    for b in blocks:
        pairs = pairs.merge(b.pairs)
    return _Block(
        _cat([b.k for b in blocks], _INT), _cat([b.vehicle for b in blocks], _INT),
        _cat([b.link for b in blocks], _INT), _cat([b.x2 for b in blocks]),
        _cat([b.x1 for b in blocks]), _cat([b.n for b in blocks], _INT),
        _cat([b.sv for b in blocks]), _cat([b.siv for b in blocks]),
        _cat([b.hit_window + o for b, o in zip(blocks, offs, strict=True)], _INT),
        _cat([b.hit_track for b in blocks], _INT), _cat([b.hit_s for b in blocks]),
        _cat([b.hit_speed for b in blocks]), pairs,
        sum(b.n_points for b in blocks), sum(b.n_far for b in blocks))


@dataclass(frozen=True)
class Candidates:
    """Every candidate window of the rows received so far, in canonical order.

    Windows are sorted by (instant, link, vehicle, x2) with vehicles numbered by their
    sorted ids; hits by (window, point) with points of an instant ordered by track id.

    Attributes
    ----------
    windows : Windows
    hit_window, hit_track : ndarray of int, shape (H,)
        (window, track) pairs counted; tracks by an internal index.
    hit_s, hit_speed : ndarray, shape (H,)
        Arclength (m) and along-link speed (m/s) of each hit.
    pairs : PairStats
        Tracks counted in the same window (for walking groups).
    vehicle_ids : tuple of str
        Sorted; index = ``windows.vehicle``.
    instants_s : ndarray
        Every observation instant with a pose (s), sorted.
    n_points, n_far : int
        Sampled track points, and those far from every link.
    """

    windows: Windows
    hit_window: np.ndarray
    hit_track: np.ndarray
    hit_s: np.ndarray
    hit_speed: np.ndarray
    pairs: PairStats
    vehicle_ids: tuple[str, ...]
    instants_s: np.ndarray
    n_points: int
    n_far: int


class WindowStream:
    """Candidate windows of a log fed in time-ordered chunks (module docstring).

    Parameters
    ----------
    geom : LinkGeometry
    band_m, tolerance_m : ndarray, shape (L,)
        Observed-stretch band and lateral matching tolerance of every link (m).
    cfg : ObserverConfig
    """

    def __init__(self, geom: LinkGeometry, band_m: np.ndarray, tolerance_m: np.ndarray,
                 cfg: ObserverConfig) -> None:
        self.geom = geom
        self.band_m = np.asarray(band_m, float)
        self.tolerance_m = np.asarray(tolerance_m, float)
        self.cfg = cfg
        self.rate = float(cfg.obs_rate_hz)
        # vehicles (internal index = order of appearance)
        self.vehicle_ids: list[str] = []
        self._vidx: dict[str, int] = {}
        self._pose_last: list[tuple[float, float, float, float, float] | None] = []
        self._pose_corr: list[float] = []
        self._pose_kdone: list[int] = []
        self._pose_horizon = -np.inf
        self._pending = _Pending.empty()
        self._instants: list[np.ndarray] = []
        self._instants_cache: np.ndarray | None = None
        # tracks (internal code = order of appearance)
        self._tkey: dict[str, int] = {}
        self._tkeys: list[str] = []
        self._track_horizon = -np.inf
        self._buf = _TrackRows.empty()
        self._last_t = np.zeros(0)
        self._has_v: bool | None = None
        self._per_vehicle: bool | None = None
        self._seen_track_rows = 0
        # committed windows and the provisional tail
        self._k_commit: int | None = None
        self._committed: list[_Block] = []
        self._committed_cat: _Block | None = None
        self._committed_ranks: tuple[str, ...] = ()
        self._provisional = _Block.empty()
        # repair notes, accumulated over the chunks
        self._counts: dict[str, int] = {}
        self._pose_gaps = 0
        self._pose_gap_len = 0.0
        self.notes_other: list[str] = []

    # -- feeding --------------------------------------------------------------------------
    def feed(self, tracks: pd.DataFrame, poses: pd.DataFrame, tracks_name: str = "tracks",
             poses_name: str = "poses", horizon_s: float | None = None,
             require_poses: bool = False) -> None:
        """Add the next chunk of rows (tracks and poses in the formats of
        :func:`observer.estimate.estimate_from_logs`).

        ``horizon_s`` declares that no later chunk has rows earlier than it (default: each
        table's own latest time), so that an idle table does not hold instants back.
        ``require_poses``: an empty pose table is an error (a whole log).
        """
        tr, tnotes = check_tracks(tracks, tracks_name)
        po, pnotes = check_poses(poses, poses_name, allow_empty=not require_poses)
        for note in tnotes + pnotes:
            self._note(note)
        has_v = "vx_mps" in tr.columns
        per_vehicle = "vehicle_id" in tr.columns
        if self._has_v is None or self._seen_track_rows == 0:
            self._has_v, self._per_vehicle = has_v, per_vehicle
        elif len(tr) and (has_v != self._has_v or per_vehicle != self._per_vehicle):
            raise ObserverInputError(f"{tracks_name}: columns differ from the earlier chunks "
                                     "(expected the same optional columns in every chunk)")
        self._check_order(tr, self._track_horizon, tracks_name)
        self._check_order(po, self._pose_horizon, poses_name)
        known = set(self.vehicle_ids) | set(po["vehicle_id"].unique())
        check_vehicle_ids(tr, known, tracks_name, poses_name)
        if len(po):
            self._pose_horizon = max(self._pose_horizon, float(po["time_s"].max()))
        if len(tr):
            self._track_horizon = max(self._track_horizon, float(tr["time_s"].max()))
        self._seen_track_rows += len(tr)
        if horizon_s is not None:
            self._pose_horizon = max(self._pose_horizon, float(horizon_s))
            self._track_horizon = max(self._track_horizon, float(horizon_s))
        self._feed_poses(po)
        self._feed_tracks(tr)
        self._advance(tracks_name)

    @staticmethod
    def _check_order(df: pd.DataFrame, horizon: float, name: str) -> None:
        if len(df) and float(df["time_s"].min()) < horizon:
            n = int((df["time_s"] < horizon).sum())
            raise ObserverInputError(f"{name}: {n} row(s) earlier than {horizon:g} s, the "
                                     "latest time of an earlier chunk (expected chunks in "
                                     "time order)")

    def _note(self, note: str) -> None:
        self.notes_other.append(note)

    # -- poses ----------------------------------------------------------------------------
    def _feed_poses(self, po: pd.DataFrame) -> None:
        if len(po) == 0:
            return
        cfg, r = self.cfg, self.rate
        ids = po["vehicle_id"].to_numpy()
        t_all = po["time_s"].to_numpy(float)
        x_all, y_all = po["x_m"].to_numpy(float), po["y_m"].to_numpy(float)
        yaw_all = po["yaw_rad"].to_numpy(float)
        bounds = np.flatnonzero(np.concatenate([[True], ids[1:] != ids[:-1], [True]]))
        new_vehicle = False
        ks, vs, pxy, pyaws = [], [], [], []
        for a, b in itertools.pairwise(bounds):
            vid = str(ids[a])
            if vid not in self._vidx:
                self._vidx[vid] = len(self.vehicle_ids)
                self.vehicle_ids.append(vid)
                self._pose_last.append(None)
                self._pose_corr.append(0.0)
                self._pose_kdone.append(np.iinfo(_INT).min)
                new_vehicle = True
            vi = self._vidx[vid]
            t, x, y, yaw = t_all[a:b], x_all[a:b], y_all[a:b], yaw_all[a:b]
            last = self._pose_last[vi]
            if last is not None and t[0] == last[0]:
                self._counts["pose_dup"] = self._counts.get("pose_dup", 0) + 1
                t, x, y, yaw = t[1:], x[1:], y[1:], yaw[1:]
                if len(t) == 0:
                    continue
            yaw_u, corr = unwrap_continue(yaw, None if last is None else last[3],
                                          self._pose_corr[vi])
            self._pose_corr[vi] = corr
            if last is None:
                tt, xx, yy, uu = t, x, y, yaw_u
                first = np.zeros(len(tt), bool)
                first[0] = True
            else:
                tt = np.concatenate([[last[0]], t])
                xx = np.concatenate([[last[1]], x])
                yy = np.concatenate([[last[2]], y])
                uu = np.concatenate([[last[4]], yaw_u])
                first = np.zeros(len(tt), bool)
            dt = np.diff(tt)
            big = dt > cfg.max_pose_gap_s
            self._pose_gaps += int(big.sum())
            self._pose_gap_len += float(dt[big].sum())
            kd = self._pose_kdone[vi]
            ri = row_instants(np.zeros(len(tt), _INT), tt, r, cfg.max_pose_gap_s, first,
                              k_min=None if kd == np.iinfo(_INT).min else kd + 1)
            self._pose_last[vi] = (float(t[-1]), float(x[-1]), float(y[-1]), float(yaw[-1]),
                                   float(yaw_u[-1]))
            if len(ri.k) == 0:
                continue
            px, py, pyaw = interpolate([xx, yy, uu], ri)
            self._pose_kdone[vi] = int(ri.k[-1])
            ks.append(ri.k)
            vs.append(np.full(len(ri.k), vi, _INT))
            pxy.append(np.column_stack([px, py]))
            pyaws.append(pyaw)
            self._instants.append(ri.k)
            self._instants_cache = None
        if ks:
            # one call for every vehicle of the chunk, vehicle-major (as the old arithmetic)
            k, v, yaw = _cat(ks, _INT), _cat(vs, _INT), _cat(pyaws)
            sxy = sensor_poses(np.concatenate(pxy), yaw, cfg)
            pieces = observed_pieces(self.geom, sxy, yaw, cfg, band_m=self.band_m)
            self._pending = self._pending.add(_Pending(k[pieces.pose], v[pieces.pose],
                                                       pieces.link, pieces.x2_m, pieces.x1_m))
        if new_vehicle:
            self._committed_cat = None

    # -- tracks ---------------------------------------------------------------------------
    def _feed_tracks(self, tr: pd.DataFrame) -> None:
        if len(tr) == 0:
            return
        cfg = self.cfg
        if self._per_vehicle:
            keys = (tr["vehicle_id"] + "\x1f" + tr["track_id"]).to_numpy()
        else:
            keys = tr["track_id"].to_numpy()
        uniq, inv = np.unique(keys, return_inverse=True)
        code_of = np.empty(len(uniq), _INT)
        for q, key in enumerate(uniq.tolist()):
            c = self._tkey.get(key)
            if c is None:
                c = len(self._tkeys)
                self._tkey[key] = c
                self._tkeys.append(key)
            code_of[q] = c
        code = code_of[inv.reshape(-1)]
        t = tr["time_s"].to_numpy(float)
        order = np.lexsort((t, code))
        code, t = code[order], t[order]
        cols = [tr["x_m"].to_numpy(float)[order], tr["y_m"].to_numpy(float)[order]]
        if self._has_v:
            cols += [tr["vx_mps"].to_numpy(float)[order], tr["vy_mps"].to_numpy(float)[order]]
        n_codes = len(self._tkeys)
        if len(self._last_t) < n_codes:
            self._last_t = np.concatenate([self._last_t,
                                           np.full(n_codes - len(self._last_t), np.nan)])
        head = np.concatenate([[True], code[1:] != code[:-1]])
        prev_t = np.where(head, self._last_t[code], np.concatenate([[np.nan], t[:-1]]))
        dup = head & (t == prev_t)
        if dup.any():
            self._counts["track_dup"] = self._counts.get("track_dup", 0) + int(dup.sum())
            keep = ~dup
            code, t, cols = code[keep], t[keep], [c[keep] for c in cols]
            head = np.concatenate([[True], code[1:] != code[:-1]])
            prev_t = np.where(head, self._last_t[code], np.concatenate([[np.nan], t[:-1]]))
        if len(t) == 0:
            return
        first = head & np.isnan(prev_t)
        starts_run = first | ((t - prev_t) > cfg.max_track_gap_s)
        # a row's run start: its own time where a run starts, else the previous row's
        prev_run = self._buf.run_start_of_last(code, n_codes)
        run_start = np.where(starts_run, t, np.nan)
        cont = head & ~starts_run
        run_start[cont] = prev_run[code[cont]]
        run_start = pd.Series(run_start).ffill().to_numpy()
        np.fmax.at(self._last_t, code, t)
        self._buf = self._buf.add(_TrackRows(code, t, cols, run_start, first))

    # -- committing -----------------------------------------------------------------------
    def _commit_boundary(self) -> int:
        cfg, r, eps = self.cfg, self.rate, TIME_EPS_S
        if not (np.isfinite(self._pose_horizon) and np.isfinite(self._track_horizon)):
            # a table with no horizon yet may still bring rows of any time
            return self._k_commit if self._k_commit is not None else np.iinfo(_INT).min
        bounds = [int(np.ceil(self._pose_horizon * r - eps * r))]
        for vi in range(len(self.vehicle_ids)):
            last = self._pose_last[vi]
            if last is not None and self._pose_horizon - last[0] <= cfg.max_pose_gap_s:
                bounds.append(int(np.floor(last[0] * r + eps * r)) + 1)
        bounds.append(int(np.ceil(self._track_horizon * r - eps * r)))
        lt = self._last_t
        alive = np.isfinite(lt) & (self._track_horizon - lt <= cfg.max_track_gap_s)
        if alive.any():
            la = lt[alive]
            kend = np.floor(la * r + eps * r).astype(_INT) + 1
            if not self._has_v:
                h = cfg.velocity_window_s / 2.0
                # first instant whose velocity window reaches past the last row
                kv = np.floor((la - h) * r).astype(_INT) - 1
                for _ in range(4):
                    kv = np.where(kv / r + h <= la, kv + 1, kv)
                kend = np.minimum(kend, kv)
            bounds.append(int(kend.min()))
        k = min(bounds)
        if self._k_commit is not None:
            k = max(k, self._k_commit)
        return k

    def _advance(self, tracks_name: str) -> None:
        cfg = self.cfg
        k_new = self._commit_boundary()
        k_old = self._k_commit
        pts = self._sample_points(k_old)
        pend = self._pending
        is_c_piece = pend.k < k_new
        is_c_point = pts.k < k_new
        committed = self._count(pend.take(is_c_piece), pts.take(is_c_point))
        provisional = self._count(pend.take(~is_c_piece), pts.take(~is_c_point))
        self._pending = pend.take(~is_c_piece)
        if len(committed) or committed.n_points:
            self._committed.append(committed)
            self._committed_cat = None
        self._provisional = provisional
        self._k_commit = k_new
        self._trim(k_new)
        n_points = self.n_points
        n_far = self.n_far
        if n_points >= 10 and n_far > MAX_FAR_FRACTION * n_points:
            tol = float(self.tolerance_m.max(initial=0.0))
            raise ObserverInputError(f"{tracks_name}: {n_far} of {n_points} track points are "
                                     f"farther than {tol:g} m from every link (expected "
                                     "tracks on the network's paths, in its map frame)")
        del cfg

    def _sample_points(self, k_min: int | None) -> _Points:
        """Track points at every instant >= k_min that the buffered rows define."""
        cfg, r = self.cfg, self.rate
        b = self._buf
        if len(b.t) == 0:
            return _Points.empty()
        ri = row_instants(b.code, b.t, r, cfg.max_track_gap_s, b.first, k_min=k_min)
        if len(ri.k) == 0:
            return _Points.empty()
        code = b.code[ri.i]
        x, y = interpolate(b.cols[:2], ri)
        if self._has_v:
            vx, vy = interpolate(b.cols[2:4], ri)
            vel = np.column_stack([vx, vy])
        else:
            tq = ri.k / r
            h = cfg.velocity_window_s / 2.0
            run_id = np.cumsum((np.concatenate([[True], b.code[1:] != b.code[:-1]]))
                               | (b.run_start == b.t)) - 1
            run_end = np.zeros(run_id[-1] + 1)
            np.maximum.at(run_end, run_id, b.t)
            gstart = np.searchsorted(b.code, code, side="left")
            gend = np.searchsorted(b.code, code, side="right")
            ta = np.maximum(tq - h, b.run_start[ri.i])
            tb = np.minimum(tq + h, run_end[run_id[ri.i]])
            xa, ya = interpolate_at(b.code, b.t, gstart, gend, code, ta, b.cols[:2])
            xb, yb = interpolate_at(b.code, b.t, gstart, gend, code, tb, b.cols[:2])
            dt = tb - ta
            with np.errstate(invalid="ignore", divide="ignore"):
                vel = np.column_stack([(xb - xa) / dt, (yb - ya) / dt])
            vel[dt <= TIME_EPS_S] = np.nan
        # canonical order: by instant, then by track id
        present = np.unique(code)
        key_rank = np.empty(int(present.max()) + 1, _INT)
        names = np.array([self._tkeys[c] for c in present.tolist()], dtype=object)
        key_rank[present[np.argsort(names, kind="stable")]] = np.arange(len(present))
        order = np.lexsort((key_rank[code], ri.k))
        veh = np.full(len(code), -1, _INT)
        if self._per_vehicle:
            vnames = [self._tkeys[c].split("\x1f", 1)[0] for c in present.tolist()]
            vmap = np.empty(int(present.max()) + 1, _INT)
            vmap[present] = [self._vidx[v] for v in vnames]
            veh = vmap[code]
        return _Points(ri.k[order], code[order], np.column_stack([x, y])[order], vel[order],
                       veh[order])

    def _count(self, pend: _Pending, pts: _Points) -> _Block:
        """Windows of ``pend``'s pieces with the points of the same instants."""
        cfg = self.cfg
        m = match_points(self.geom, pts.xy, pts.vel, cfg, tolerance_m=self.tolerance_m)
        n_far = int((~m.near).sum())
        n_links = len(self.geom.link_ids)
        n_veh = max(len(self.vehicle_ids), 1)
        if len(pend.k) == 0:
            blk = _Block.empty()
            blk.n_points, blk.n_far = len(pts.k), n_far
            return blk
        rank = self._vehicle_rank()
        kmin = int(pend.k.min())
        per_vehicle = bool(self._per_vehicle)
        vr = rank[pend.vehicle]
        piece_key = ((pend.k - kmin) * n_links + pend.link) * n_veh + (vr if per_vehicle else 0)
        order = np.lexsort((pend.x2, vr, pend.link, pend.k))
        matched = m.link >= 0
        pk = pts.k[matched]
        ok = pk >= kmin
        mk = np.flatnonzero(matched)[ok]
        point_key = ((pts.k[mk] - kmin) * n_links + m.link[mk]) * n_veh + (
            rank[pts.vehicle[mk]] if per_vehicle else 0)
        n, sv, siv, hit_w, hit_p = count_in_pieces(
            piece_key[order], pend.x2[order], pend.x1[order], point_key, m.s_m[mk],
            m.speed_mps[mk])
        link = pend.link[order]
        blk = _Block(pend.k[order], pend.vehicle[order], link, pend.x2[order], pend.x1[order],
                     n, sv, siv, hit_w, pts.code[mk][hit_p], m.s_m[mk][hit_p],
                     m.speed_mps[mk][hit_p], n_points=len(pts.k), n_far=n_far)
        if cfg.group_distance_m > 0:
            blk.pairs = window_pairs(link, hit_w, blk.hit_track, blk.hit_s,
                                     cfg.group_distance_m)
        return blk

    def _vehicle_rank(self) -> np.ndarray:
        """Rank of every internal vehicle index among the sorted vehicle ids."""
        names = np.array(self.vehicle_ids, dtype=object)
        rank = np.empty(len(names), _INT)
        rank[np.argsort(names, kind="stable")] = np.arange(len(names))
        return rank

    def _trim(self, k_commit: int) -> None:
        """Drop buffered track rows that no instant >= k_commit needs."""
        b = self._buf
        if len(b.t) == 0:
            return
        h = 0.0 if self._has_v else self.cfg.velocity_window_s / 2.0
        cutoff = k_commit / self.rate - h - 2 * self.cfg.max_track_gap_s - 1.0
        # per code: keep the last row before the cutoff and everything after it
        after = b.t >= cutoff
        nxt_same = np.concatenate([b.code[1:] == b.code[:-1], [False]])
        nxt_after = np.concatenate([after[1:], [False]])
        keep = after | (nxt_same & nxt_after)
        lt = self._last_t[b.code]
        closed = (self._track_horizon - lt) > self.cfg.max_track_gap_s
        last_of_code = ~nxt_same
        # a closed track's last row, before the cutoff: nothing after it can need it
        keep |= last_of_code & ~closed
        if keep.all():
            return
        self._buf = b.take(keep)

    # -- results --------------------------------------------------------------------------
    @property
    def n_points(self) -> int:
        return sum(b.n_points for b in self._committed) + self._provisional.n_points

    @property
    def n_far(self) -> int:
        return sum(b.n_far for b in self._committed) + self._provisional.n_far

    def _committed_block(self) -> _Block:
        names = tuple(sorted(self.vehicle_ids))
        if self._committed_cat is None or names != self._committed_ranks:
            blk = _concat_blocks(self._committed)
            if len(blk) and names != self._committed_ranks:
                blk = _resort(blk, self._vehicle_rank())
            self._committed = [blk] if (len(blk) or blk.n_points) else []
            self._committed_cat = blk
            self._committed_ranks = names
        return self._committed_cat

    def snapshot(self) -> Candidates:
        """Candidate windows of every row received so far (committed + provisional)."""
        blk = _concat_blocks([self._committed_block(), self._provisional])
        rank = self._vehicle_rank()
        w = Windows(t_s=blk.k / self.rate, vehicle=rank[blk.vehicle] if len(blk) else blk.k,
                    link=blk.link, x2_m=blk.x2, x1_m=blk.x1, n=blk.n, sum_speed=blk.sv,
                    sum_inv_speed=blk.siv)
        if self._instants_cache is None:
            self._instants_cache = np.unique(_cat(self._instants, _INT))
            self._instants = [self._instants_cache]
        return Candidates(w, blk.hit_window, blk.hit_track, blk.hit_s, blk.hit_speed,
                          blk.pairs, tuple(sorted(self.vehicle_ids)),
                          self._instants_cache / self.rate, blk.n_points, blk.n_far)

    def notes(self, tracks_name: str = "tracks", poses_name: str = "poses") -> list[str]:
        """Repair notes of everything fed so far."""
        out = list(self.notes_other)
        if self._counts.get("track_dup"):
            out.append(f"{tracks_name}: dropped {self._counts['track_dup']} row(s) repeating "
                       "a (track_id, time_s) of an earlier chunk")
        if self._counts.get("pose_dup"):
            out.append(f"{poses_name}: dropped {self._counts['pose_dup']} row(s) repeating "
                       "a (vehicle_id, time_s) of an earlier chunk")
        if self._pose_gaps:
            out.append(f"{poses_name}: {self._pose_gaps} gap(s) longer than "
                       f"{self.cfg.max_pose_gap_s:g} s ({self._pose_gap_len:.1f} s in all); no "
                       "observations inside them")
        if self._seen_track_rows == 0:
            out.append(f"{tracks_name}: no track rows; every window counts 0 walkers")
        n_far = self.n_far
        if n_far:
            tol = float(self.tolerance_m.max(initial=0.0))
            out.append(f"{tracks_name}: {n_far} of {self.n_points} sampled track points are "
                       f"farther than {tol:g} m from every link; not counted")
        return out


def _resort(blk: _Block, rank: np.ndarray) -> _Block:
    """Re-sort windows to (instant, link, vehicle rank, x2) after the ranks changed."""
    order = np.lexsort((blk.x2, rank[blk.vehicle], blk.link, blk.k))
    inv = np.empty(len(order), _INT)
    inv[order] = np.arange(len(order))
    hw = inv[blk.hit_window]
    ho = np.lexsort((np.arange(len(hw)), hw))
    return _Block(blk.k[order], blk.vehicle[order], blk.link[order], blk.x2[order],
                  blk.x1[order], blk.n[order], blk.sv[order], blk.siv[order], hw[ho],
                  blk.hit_track[ho], blk.hit_s[ho], blk.hit_speed[ho], blk.pairs,
                  blk.n_points, blk.n_far)


@dataclass(frozen=True)
class _Pending:
    """Observed pieces of pose instants whose windows are not committed yet."""

    k: np.ndarray
    vehicle: np.ndarray
    link: np.ndarray
    x2: np.ndarray
    x1: np.ndarray

    @staticmethod
    def empty() -> _Pending:
        e = np.zeros(0, _INT)
        return _Pending(e, e, e, np.zeros(0), np.zeros(0))

    def add(self, other: _Pending) -> _Pending:
        return _Pending(*(np.concatenate([getattr(self, f), getattr(other, f)])
                          for f in ("k", "vehicle", "link", "x2", "x1")))

    def take(self, mask: np.ndarray) -> _Pending:
        return _Pending(self.k[mask], self.vehicle[mask], self.link[mask], self.x2[mask],
                        self.x1[mask])


@dataclass(frozen=True)
class _Points:
    k: np.ndarray
    code: np.ndarray
    xy: np.ndarray
    vel: np.ndarray
    vehicle: np.ndarray

    @staticmethod
    def empty() -> _Points:
        e = np.zeros(0, _INT)
        return _Points(e, e, np.zeros((0, 2)), np.zeros((0, 2)), e)

    def take(self, mask: np.ndarray) -> _Points:
        return _Points(self.k[mask], self.code[mask], self.xy[mask], self.vel[mask],
                       self.vehicle[mask])


@dataclass(frozen=True)
class _TrackRows:
    """Buffered track rows sorted by (code, t)."""

    code: np.ndarray
    t: np.ndarray
    cols: list
    run_start: np.ndarray
    first: np.ndarray

    @staticmethod
    def empty() -> _TrackRows:
        return _TrackRows(np.zeros(0, _INT), np.zeros(0), [], np.zeros(0), np.zeros(0, bool))

    def add(self, other: _TrackRows) -> _TrackRows:
        if len(self.t) == 0:
            return other
        code = np.concatenate([self.code, other.code])
        t = np.concatenate([self.t, other.t])
        order = np.lexsort((t, code))
        return _TrackRows(code[order], t[order],
                          [np.concatenate([a, b])[order]
                           for a, b in zip(self.cols, other.cols, strict=True)],
                          np.concatenate([self.run_start, other.run_start])[order],
                          np.concatenate([self.first, other.first])[order])

    def take(self, mask: np.ndarray) -> _TrackRows:
        return _TrackRows(self.code[mask], self.t[mask], [c[mask] for c in self.cols],
                          self.run_start[mask], self.first[mask])

    def run_start_of_last(self, code: np.ndarray, n_codes: int) -> np.ndarray:
        """Run start of the last buffered row of every code (NaN without rows)."""
        out = np.full(n_codes, np.nan)
        if len(self.t):
            last = np.concatenate([self.code[1:] != self.code[:-1], [True]])
            out[self.code[last]] = self.run_start[last]
        return out
