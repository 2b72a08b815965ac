"""Oracle perception: every true person inside the sensing sector, with its true velocity.

The upper bound of what a tracker can give the observer, and the perception of the paper's
rate experiments. It runs as a batch: :meth:`OraclePerception.observe` keeps each step's
arrays and :meth:`OraclePerception.finish` runs one vectorised sector test over the whole run,
which costs far less than small numpy calls every step.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from campus_scenario.sensing import Pose
from observer.config import ObserverConfig
from observer.geometry import points_in_sector
from observer.logs import tracks_table
from sumo_net.session import NearbyPersons


class OraclePerception:
    """True persons in the sensing sector of :class:`observer.config.ObserverConfig`.

    Track ids are integers given to persons in the order they are first seen (deterministic),
    shared by all shuttles (a fleet sees the same person under one id).

    Parameters
    ----------
    cfg : ObserverConfig
        ``range_m``, ``fov_deg`` and ``mount_offset_m`` of the sensor.
    candidate_margin_m : float
        How far beyond the sensing range (and the mount offset) the loop's context
        subscription reaches (m); any margin >= 0 gives the same tracks, a larger one costs
        more per step.
    """

    def __init__(self, cfg: ObserverConfig, candidate_margin_m: float = 5.0) -> None:
        self.cfg = cfg
        self.candidate_margin_m = float(candidate_margin_m)
        self._ids: dict[str, int] = {}
        self._steps: list[tuple[float, Pose, NearbyPersons]] = []
        self._rows: list[tuple[np.ndarray, ...]] = []  # flushed (t, id, xy, vxy) chunks

    @property
    def candidate_radius_m(self) -> float:
        """Sensing range + the mount offset's largest component + the margin (m)."""
        return (self.cfg.range_m + max(abs(x) for x in self.cfg.mount_offset_m)
                + self.candidate_margin_m)

    def observe(self, t_s: float, vehicle: str, pose: Pose, persons: NearbyPersons) -> None:
        """Keep one shuttle's step (nothing is computed until :meth:`finish`)."""
        if len(persons):
            self._steps.append((t_s, pose, persons))

    def flush(self) -> pd.DataFrame:
        """Tracks of the steps kept since the last flush (for a live view); :meth:`finish`
        still returns the whole run, the same as without flushing."""
        chunk = self._process()
        if chunk is None:
            return tracks_table(np.empty(0), np.empty(0, np.int64), np.empty((0, 2)),
                                np.empty((0, 2)))
        self._rows.append(chunk)
        return tracks_table(*chunk)

    def finish(self) -> pd.DataFrame:
        """Tracks of the whole run: time_s, track_id, x_m, y_m, vx_mps, vy_mps."""
        chunk = self._process()
        if chunk is not None:
            self._rows.append(chunk)
        if not self._rows:
            return tracks_table(np.empty(0), np.empty(0, np.int64), np.empty((0, 2)),
                                np.empty((0, 2)))
        rows, self._rows = self._rows, []
        return tracks_table(*(np.concatenate(c) for c in zip(*rows, strict=True)))

    def _process(self) -> tuple[np.ndarray, ...] | None:
        """The kept steps as (t, track id, xy, vxy) of the persons in the sector, in step
        order; ids are given in first-seen order."""
        if not self._steps:
            return None
        n = np.array([len(p) for _, _, p in self._steps])
        t = np.repeat([t for t, _, _ in self._steps], n)
        pose = np.repeat(np.array([q for _, q, _ in self._steps], dtype=float), n, axis=0)
        pid = np.array([i for _, _, p in self._steps for i in p.ids], dtype=object)
        xy = np.concatenate([p.xy for _, _, p in self._steps])
        speed = np.concatenate([p.speed for _, _, p in self._steps])
        yaw = np.concatenate([p.yaw for _, _, p in self._steps])
        self._steps = []
        m = points_in_sector(pose, xy, self.cfg)
        seen = pid[m]
        for p in seen:  # first-seen order
            self._ids.setdefault(p, len(self._ids))
        heading, sp = yaw[m], speed[m]
        return (t[m], np.array([self._ids[p] for p in seen], dtype=np.int64), xy[m],
                np.column_stack([sp * np.cos(heading), sp * np.sin(heading)]))

    @property
    def person_of_track(self) -> dict[int, str]:
        """Track id -> SUMO person id."""
        return {v: k for k, v in self._ids.items()}
