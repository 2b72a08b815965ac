"""Detection calibration: HITS/TOTAL of a perception measured against the true walkers.

The result, :class:`CalibrationCounts`, gives the :class:`observer.detection.Detection`
that ``--detection`` and the scenario's ``perception.detection`` take.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from observer.config import ObserverConfig
from observer.detection import (
    LENGTH_EDGES_M,
    Detection,
    bins_list,
    length_bins,
    table_csv,
)
from observer.errors import ObserverInputError
from observer.estimate import MovingObserver, Solution
from observer.geometry import LinkGeometry
from observer.stream import Candidates
from sumo_net.network import PedestrianNetwork


@dataclass(frozen=True)
class CalibrationCounts:
    """What a calibration against the truth found, window by accepted window.

    Attributes
    ----------
    hits : int
        Sum over the accepted windows of ``min(tracked, true)`` walkers: true walkers the
        tracks counted (HITS).
    total : int
        Sum over the accepted windows of the true walkers counted (TOTAL).
    surplus : int
        Sum of ``max(tracked - true, 0)``: counts the tracks made beyond the true walkers
        (false tracks, or a walker's track displaced into a neighbouring window).
    windows : int
        Accepted windows compared.
    edges_m : tuple of float
        Lower edges of the stretch-length bins counted (m; :data:`LENGTH_EDGES_M`).
    bin_hits, bin_total : tuple of int
        HITS and TOTAL per bin (they sum to ``hits`` and ``total``).
    """

    hits: int
    total: int
    surplus: int
    windows: int
    edges_m: tuple[float, ...] = ()
    bin_hits: tuple[int, ...] = ()
    bin_total: tuple[int, ...] = ()

    @property
    def detection(self) -> Detection:
        """The calibration as a pooled :class:`Detection` (error when no true walker was
        counted)."""
        if self.total < 1 or self.hits < 1:
            raise ObserverInputError(f"detection calibration: {self.hits} of {self.total} "
                                     "true walkers tracked; expected at least one of each")
        return Detection(self.hits, self.total)

    @property
    def table(self) -> Detection:
        """The calibration binned by stretch length (bins without a hit merged into their
        neighbour, :meth:`Detection.by_length`); pooled when no bins were counted."""
        pooled = self.detection
        if not self.edges_m:
            return pooled
        return Detection.by_length(self.edges_m, self.bin_hits, self.bin_total)

    def table_text(self) -> str:
        """The bins as counted, CSV of :data:`TABLE_COLUMNS` (``detection.csv``): every bin of
        ``edges_m``, so the tables of runs with the same edges add up bin by bin."""
        return table_csv(self.edges_m, self.bin_hits, self.bin_total)

    def as_dict(self) -> dict[str, Any]:
        """Plain data (summary.json): hits, total, p, surplus, windows, text and the bins."""
        p = self.hits / self.total if self.total else float("nan")
        out: dict[str, Any] = {"hits": self.hits, "total": self.total, "p": p,
                               "surplus": self.surplus, "windows": self.windows,
                               "text": f"{self.hits}/{self.total}"}
        if self.edges_m:
            out["bins"] = bins_list(self.edges_m, self.bin_hits, self.bin_total)
        return out


def calibrate_detection(network: PedestrianNetwork, tracks: pd.DataFrame,
                        truth_tracks: pd.DataFrame, poses: pd.DataFrame,
                        config: ObserverConfig | None = None,
                        geometry: LinkGeometry | None = None,
                        edges_m: Sequence[float] = LENGTH_EDGES_M) -> CalibrationCounts:
    """HITS/TOTAL of a perception measured against the true walkers, by the observer's rule.

    The moving observer counts walkers per window (a stretch of a link at an observation
    instant), so its detection probability is the fraction of the true walkers it would count
    there that the perception's tracks let it count. Both logs are put through the same
    windows of the same poses: TOTAL is the true walkers of the windows the truth accepts
    (its independence rule), HITS the part of them the tracks count (per window, at most the
    true number). Tracks carry no person ids, so a window's hits are counts, not identities.

    Parameters
    ----------
    network : PedestrianNetwork
    tracks : DataFrame
        The perception's tracks (the format of :func:`observer.estimate.estimate_from_logs`).
    truth_tracks : DataFrame
        The true walkers' positions in the same format (ids need not match the tracks').
    poses : DataFrame
    config : ObserverConfig, optional
        The estimator's (its ``detection`` is ignored).
    geometry : LinkGeometry, optional
    edges_m : sequence of float
        Lower edges of the stretch-length bins to count in (m).

    Returns
    -------
    CalibrationCounts
    """
    def solved(df: pd.DataFrame, name: str) -> tuple[Candidates, Solution]:
        obs = MovingObserver(network, config, geometry=geometry)
        obs.feed_log(df, poses, tracks_name=name)
        return obs.candidates(), obs.solution()

    cand_t, sol_t = solved(truth_tracks, "truth tracks")
    cand_f, _ = solved(tracks, "tracks")
    wt, wf = cand_t.windows, cand_f.windows
    vt = np.array(cand_t.vehicle_ids, dtype=object)
    vf = np.array(cand_f.vehicle_ids, dtype=object)
    acc = sol_t.accepted
    left = pd.DataFrame({"t": wt.t_s[acc], "v": vt[wt.vehicle[acc]], "link": wt.link[acc],
                         "x2": wt.x2_m[acc], "x1": wt.x1_m[acc], "n_true": wt.n[acc]})
    right = pd.DataFrame({"t": wf.t_s, "v": vf[wf.vehicle] if len(wf) else vf[:0],
                          "link": wf.link, "x2": wf.x2_m, "x1": wf.x1_m, "n_track": wf.n})
    m = left.merge(right, on=["t", "v", "link", "x2", "x1"], how="left")
    n_track = m["n_track"].fillna(0).to_numpy(np.int64)
    n_true = m["n_true"].to_numpy(np.int64)
    hit = np.minimum(n_track, n_true)
    edges = tuple(float(e) for e in edges_m)
    nb = len(edges)
    b = length_bins(edges, (m["x1"] - m["x2"]).to_numpy(float))
    bin_hits = np.bincount(b, weights=hit, minlength=nb).astype(np.int64)
    bin_total = np.bincount(b, weights=n_true, minlength=nb).astype(np.int64)
    return CalibrationCounts(int(hit.sum()), int(n_true.sum()),
                             int(np.maximum(n_track - n_true, 0).sum()), len(m), edges,
                             tuple(int(v) for v in bin_hits), tuple(int(v) for v in bin_total))
