"""The tracker: hit accumulation per cluster, track confirmation and retroactive tracks.

Every LIDAR cluster keeps its Dynamic Means id for its whole life. Each fusion method
(:mod:`fusion.association`) turns camera boxes into *hits* on clusters; the tracker sums them
per cluster id and method (a raw sum over the cluster's life, or, with a finite ``decay_s``, the
running peak of an exponentially decayed sum). A cluster whose accumulated hits of the
confirming method reach ``hit_threshold`` is a pedestrian track (the paper: "clusters that
have accumulated high enough hit counts are labeled as pedestrians and the cluster
trajectories are recorded").

The tracker works on the output steps of the perception (the SUMO step times): per step it
records every cluster observed since the previous step (its last LIDAR observation in that
interval) with the cumulative hits of every method up to that step. From that history:

- *online* tracks (:meth:`HitTracker.update` returns them per step): clusters whose hits have
  reached the threshold by that step;
- *retroactive* tracks (:meth:`HitTracker.tracks_table` with ``retroactive=True``): the whole
  life of every cluster confirmed at any time, which is what the paper records.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from fusion.errors import FusionConfigError

#: Columns of a track table (map frame, SI units).
TRACK_COLUMNS = ("time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps")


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

    @staticmethod
    def empty(t_s: float) -> Tracks:
        """No tracks at ``t_s``."""
        z = np.zeros((0, 2))
        return Tracks(t_s, np.zeros(0, np.int64), z, z)


@dataclass(frozen=True)
class HitEvents:
    """Hits one fusion method gave to clusters in a batch.

    Attributes
    ----------
    cluster_id : (e,) int array
        Cluster that got the hit.
    step : (e,) int array
        Output step of the batch (0-based) the hit belongs to.
    hits : (e,) float array
        Hit value (> 0).
    """

    cluster_id: np.ndarray
    step: np.ndarray
    hits: np.ndarray

    def __len__(self) -> int:
        return len(self.cluster_id)


class HitTracker:
    """Accumulates hits per cluster id and method, confirms tracks, records their history.

    Parameters
    ----------
    methods : sequence of str
        Fusion methods whose hits are accumulated side by side (e.g. ``("df", "mlf")``).
    confirm_method : str
        The method whose hits confirm online tracks (``fusion.method``).
    hit_threshold : float
        Accumulated hits that make a cluster a pedestrian track (``fusion.hit_threshold``).
    compiled : bool
        Do the per-batch bookkeeping in compiled loops (:mod:`fusion.kernels.tracker`); the
        same numbers. A finite decay is always accumulated in a compiled loop (a recurrence
        over each cluster's hits).
    decay_s : float or mapping of str to float
        Time constant of the decay of accumulated hits (s), for every method or per method
        (missing: ``inf``). ``inf``: the raw sum; finite: a cluster's accumulated hits at a
        step are the peak so far of ``sum_i h_i exp(-(t - t_i) / decay_s)`` over its hits
        ``h_i`` at step times ``t_i <= t`` (``association.hit_decay_s``).
    sources : mapping of str to str, optional
        The events (the associator's name in :meth:`update`'s ``events``) each method
        accumulates; default its own name. Several methods may accumulate one associator's
        hits, each with its own ``decay_s``.
    history_methods : sequence of str, optional
        Methods whose cumulative hits the history records (``hits_<name>`` columns; default
        all). A sweep over many methods that reads only :meth:`final_hits` records none.
    """

    def __init__(self, methods: Sequence[str], confirm_method: str, hit_threshold: float,
                 compiled: bool = False, decay_s: float | Mapping[str, float] = math.inf,
                 sources: Mapping[str, str] | None = None,
                 history_methods: Sequence[str] | None = None) -> None:
        self.methods = tuple(methods)
        self.sources = {k: (sources or {}).get(k, k) for k in self.methods}
        self.compiled = compiled
        dec = decay_s if isinstance(decay_s, Mapping) else dict.fromkeys(self.methods, decay_s)
        self.decay_s = {k: float(dec.get(k, math.inf)) for k in self.methods}
        for k, v in self.decay_s.items():
            if not v > 0:
                raise FusionConfigError(f"association.hit_decay_s: expected a number > 0 (s) "
                                        f"for {k!r}, got {v!r}", field="association.hit_decay_s")
        self.history_methods = (self.methods if history_methods is None
                                else tuple(history_methods))
        # Decayed methods: decayed sum at the last hit, its time, and the running peak (the
        # accumulated hits of the method, in self._hits).
        self._decay_state = {k: (np.zeros(0), np.zeros(0)) for k, v in self.decay_s.items()
                             if math.isfinite(v)}
        if confirm_method not in self.methods:
            raise FusionConfigError(f"fusion.method {confirm_method!r} is not one of the "
                                    f"associators {sorted(self.methods)}", field="fusion.method")
        self.confirm_method = confirm_method
        self.hit_threshold = hit_threshold
        self._hits = {k: np.zeros(0) for k in self.methods}
        self._hist: list[dict[str, np.ndarray]] = []

    def update(
        self,
        step_times_s: np.ndarray,
        obs_step: np.ndarray,
        obs_id: np.ndarray,
        obs_xy: np.ndarray,
        obs_vxy: np.ndarray,
        obs_n: np.ndarray,
        n_ids: int,
        events: Mapping[str, HitEvents],
        online: bool = True,
    ) -> list[Tracks]:
        """Take a batch of cluster observations and hits; return the online tracks per step.

        Parameters
        ----------
        step_times_s : (s,) float array
            The batch's output step times (s).
        obs_step : (r,) int array
            Output step (0..s-1) of each cluster observation, non-decreasing.
        obs_id : (r,) int array
            Cluster id of each observation (< ``n_ids``).
        obs_xy, obs_vxy : (r, 2) float arrays
            Filtered centre (m) and velocity (m/s).
        obs_n : (r,) float array
            LIDAR points of the cluster in that frame.
        n_ids : int
            Cluster ids handed out so far (ids are ``0..n_ids-1``).
        events : mapping of method name to HitEvents
            This batch's hits; a missing method got none.
        online : bool
            False: record the batch only and return no tracks (for a caller that reads the
            history afterwards).

        Returns
        -------
        list of Tracks
            Per output step, the clusters observed in it whose cumulative hits of
            ``confirm_method`` have reached ``hit_threshold``, sorted by id (empty when not
            ``online``).
        """
        self._grow(n_ids)
        n_out = len(step_times_s)
        if self._decay_state:
            sel = _last_per_step_and_id(obs_step, obs_id, n_ids)
            o_out, o_id = obs_step[sel], obs_id[sel]
            cum = self._cumulative(o_id, o_out, n_out, events, step_times_s)
        elif self.compiled:
            from fusion.kernels.tracker import accumulate, last_per_step_and_id

            sel = last_per_step_and_id(obs_step, obs_id, n_ids)
            o_out, o_id = obs_step[sel], obs_id[sel]
            none = HitEvents(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0))
            cum = {name: accumulate(self._hits[name], o_id, o_out,
                                    *_event_arrays(events.get(self.sources[name], none)),
                                    n_out)
                   for name in self.methods}
        else:
            sel = _last_per_step_and_id(obs_step, obs_id, n_ids)
            o_out, o_id = obs_step[sel], obs_id[sel]
            cum = self._cumulative(o_id, o_out, n_out, events)
        return self._record(step_times_s, sel, o_out, o_id, obs_xy, obs_vxy, obs_n, cum,
                            online)

    def _cumulative(self, o_id, o_out, n_out, events, step_times_s=None):
        cum = {}
        for name in self.methods:
            ev = events.get(self.sources[name])
            if name in self._decay_state:
                from fusion.kernels.tracker import accumulate_decayed

                none = HitEvents(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0))
                val, t_last = self._decay_state[name]
                cum[name] = accumulate_decayed(
                    val, t_last, self._hits[name], np.ascontiguousarray(o_id, np.int64),
                    np.ascontiguousarray(o_out, np.int64),
                    *_event_arrays(ev if ev is not None else none),
                    np.ascontiguousarray(step_times_s, np.float64), self.decay_s[name])
                continue
            base = self._hits[name][o_id] if len(o_id) else np.zeros(0)
            if ev is not None and len(ev):
                cum[name] = base + _cumulative_at(ev.cluster_id, ev.step, ev.hits, o_id, o_out,
                                                  n_out)
                np.add.at(self._hits[name], ev.cluster_id, ev.hits)
            else:
                cum[name] = base
        return cum

    def _record(self, step_times_s, sel, o_out, o_id, obs_xy, obs_vxy, obs_n, cum,
                online=True):
        n_out = len(step_times_s)
        rec = {"time_s": step_times_s[o_out], "track_id": o_id, "x_m": obs_xy[sel, 0],
               "y_m": obs_xy[sel, 1], "vx_mps": obs_vxy[sel, 0], "vy_mps": obs_vxy[sel, 1],
               "n_points": obs_n[sel]}
        for name in self.history_methods:
            rec[f"hits_{name}"] = cum[name]
        self._hist.append(rec)
        if not online:
            return []
        conf = cum[self.confirm_method] >= self.hit_threshold
        # The selected rows are sorted by (step, id): each step's confirmed tracks are a slice.
        s = sel[conf]
        c_id, c_xy, c_vxy = o_id[conf], obs_xy[s], obs_vxy[s]
        bnd = np.searchsorted(o_out[conf], np.arange(n_out + 1)).tolist()
        times = step_times_s.tolist()
        return [Tracks(times[j], c_id[bnd[j]:bnd[j + 1]], c_xy[bnd[j]:bnd[j + 1]],
                       c_vxy[bnd[j]:bnd[j + 1]]) for j in range(n_out)]

    def _grow(self, n_ids: int) -> None:
        for k, h in self._hits.items():
            if len(h) < n_ids:
                self._hits[k] = np.concatenate([h, np.zeros(n_ids - len(h))])
        for k, (val, t_last) in self._decay_state.items():
            if len(val) < n_ids:
                self._decay_state[k] = (np.concatenate([val, np.zeros(n_ids - len(val))]),
                                        np.concatenate([t_last,
                                                        np.full(n_ids - len(t_last), -np.inf)]))

    def history(self) -> pd.DataFrame:
        """Every cluster observed at every step time, with cumulative hits per method.

        Columns ``time_s, track_id, x_m, y_m, vx_mps, vy_mps, n_points`` and ``hits_<name>``
        for each of ``history_methods`` (cumulative up to that step).
        """
        cols = [*TRACK_COLUMNS, "n_points", *[f"hits_{k}" for k in self.history_methods]]
        if not self._hist:
            return pd.DataFrame({c: [] for c in cols})
        data = {c: np.concatenate([h[c] for h in self._hist]) for c in cols}
        return pd.DataFrame(data)

    def final_hits(self, method: str | None = None) -> np.ndarray:
        """Total hits per cluster id so far (index = track id) for one method."""
        return self._hits[method or self.confirm_method].copy()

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
            Hits that confirm a cluster (default ``hit_threshold``).
        method : str, optional
            Method (default ``confirm_method``).
        retroactive : bool
            True: a cluster confirmed at any time is output over its whole life; False: only
            from the step its hits reached the threshold (what :meth:`update` returned).
        """
        return confirmed_rows(self.history(), self.final_hits(method),
                              threshold if threshold is not None else self.hit_threshold,
                              method or self.confirm_method, retroactive)


def _event_arrays(ev: HitEvents) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return (np.ascontiguousarray(ev.cluster_id, np.int64), np.ascontiguousarray(ev.step, np.int64),
            np.ascontiguousarray(ev.hits, np.float64))


def _last_per_step_and_id(step: np.ndarray, cid: np.ndarray, n_ids: int) -> np.ndarray:
    """Indices of the last observation of each (step, id), sorted by (step, id)."""
    key = step * (n_ids + 1) + cid
    order = np.lexsort((np.arange(len(key)), key))
    ks = key[order]
    last = np.concatenate([ks[1:] != ks[:-1], [True]]) if len(ks) else np.zeros(0, bool)
    return order[last]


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
    """Rows of confirmed clusters from a :meth:`HitTracker.history` table.

    Parameters
    ----------
    history : DataFrame
        From :meth:`HitTracker.history`.
    final_hits : (n_ids,) float array
        Total hits per cluster id (:meth:`HitTracker.final_hits`).
    threshold : float
        Hits that confirm a cluster.
    method : str
        Method name (column ``hits_<method>``).
    retroactive : bool
        Whole life of confirmed clusters (True) or from confirmation on (False).

    Returns
    -------
    DataFrame
        ``time_s, track_id, x_m, y_m, vx_mps, vy_mps``.
    """
    cols = list(TRACK_COLUMNS)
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
