"""Oracle perception: every true person inside the sensing sector, with its true velocity.

The upper bound of what a tracker can give the observer, and the perception of the paper's
rate experiments. It runs in batches: :meth:`OraclePerception.observe` keeps each step's
persons as SUMO gave them and every few thousand steps (and at :meth:`OraclePerception.finish`)
one vectorised sector test runs over the batch, which costs far less than small numpy calls
every step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from campus_scenario.sensing import Pose
from observer.config import ObserverConfig
from observer.geometry import points_in_sector
from observer.logs import tracks_table
from sumo_net.session import NearbyPersons, stack_nearby

if TYPE_CHECKING:
    from campus_scenario.config import ScenarioConfig
    from sumo_net.network import PedestrianNetwork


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
    identity : {"person", "tracker"}
        ``person``: a walker keeps one id for the whole run, shared by the fleet (what SUMO
        knows). ``tracker``: what a tracker could know: each shuttle has its own ids (the
        table gains ``vehicle_id``, so the observer counts a track only in its shuttle's
        windows), and a walker out of that shuttle's view for more than ``track_gap_s``
        comes back under a new id.
    track_gap_s : float
        ``tracker``: the longest time out of view (s) across which a walker keeps its id.
    skip_prefix : str
        Persons whose SUMO id begins with this are not pedestrians (cyclists) and are never
        tracked; empty: every person is a walker.
    """

    def __init__(self, cfg: ObserverConfig, candidate_margin_m: float = 5.0,
                 identity: str = "person", track_gap_s: float = 1.0,
                 skip_prefix: str = "") -> None:
        if identity not in ("person", "tracker"):
            raise ValueError(f"identity must be 'person' or 'tracker', got {identity!r}")
        self.cfg = cfg
        self.skip_prefix = skip_prefix
        self.candidate_margin_m = float(candidate_margin_m)
        self.identity = identity
        self.track_gap_s = float(track_gap_s)
        self._last: dict[tuple[str, str], tuple[int, float]] = {}  # (vehicle, person)
        self._owner: dict[int, str] = {}  # track id -> person (tracker identity)
        self._ids: dict[str, int] = {}
        self._steps: list[tuple[float, Pose, NearbyPersons, str]] = []
        self._rows: list[tuple[np.ndarray, ...]] = []  # processed (t, id, xy, vxy) chunks
        self._flushed = 0  # chunks already returned by flush()

    @classmethod
    def from_config(cls, cfg: ScenarioConfig, net: PedestrianNetwork,
                    rng: np.random.Generator) -> OraclePerception:
        """The oracle a scenario configures (``perception``'s oracle fields; the network and
        the generator are unused: the oracle draws nothing)."""
        from campus_scenario.demand import CYCLIST_PREFIX

        p = cfg.perception
        return cls(cfg.observer, p.candidate_margin_m, p.oracle_identity, p.oracle_track_gap_s,
                   CYCLIST_PREFIX if cfg.walkers.cyclist_share > 0 else "")

    @property
    def candidate_radius_m(self) -> float:
        """Sensing range + the mount offset's distance from the reference point + the margin
        (m): SUMO's context subscription returns the persons within this distance of the
        shuttle's position (its front bumper), and the sector lies within it."""
        return (self.cfg.range_m + math.hypot(*self.cfg.mount_offset_m)
                + self.candidate_margin_m)

    #: Kept steps are processed in batches of this many (the same tracks as one batch over
    #: the whole run): what is held besides the tracks stays bounded however long the run.
    batch_steps: int = 4096

    def observe(self, t_s: float, vehicle: str, pose: Pose, persons: NearbyPersons) -> None:
        """Keep one shuttle's step (processed in batches of :attr:`batch_steps`)."""
        if persons.ids:
            self._steps.append((t_s, pose, persons, vehicle))
            if len(self._steps) >= self.batch_steps:
                chunk = self._process()
                assert chunk is not None
                self._rows.append(chunk)

    def flush(self) -> pd.DataFrame:
        """Tracks of the steps kept since the last flush (for a live view); :meth:`finish`
        still returns the whole run, the same as without flushing."""
        self._flush_steps()
        new, self._flushed = self._rows[self._flushed:], len(self._rows)
        if not new:
            return tracks_table(np.empty(0), np.empty(0, np.int64), np.empty((0, 2)),
                                np.empty((0, 2)))
        return self._table(*(np.concatenate(c) for c in zip(*new, strict=True)))

    def _table(self, t, tid, xy, vxy, veh) -> pd.DataFrame:
        df = tracks_table(t, tid, xy, vxy)
        if self.identity == "tracker":  # ids are per vehicle: say whose
            owner = dict(zip(tid.tolist(), veh.tolist(), strict=True))
            df["vehicle_id"] = df["track_id"].map(owner)
        return df

    def finish(self) -> pd.DataFrame:
        """Tracks of the whole run: time_s, track_id, x_m, y_m, vx_mps, vy_mps."""
        self._flush_steps()
        if not self._rows:
            return tracks_table(np.empty(0), np.empty(0, np.int64), np.empty((0, 2)),
                                np.empty((0, 2)))
        rows, self._rows, self._flushed = self._rows, [], 0
        return self._table(*(np.concatenate(c) for c in zip(*rows, strict=True)))

    def observe_many(self, t_s: np.ndarray, vehicles: np.ndarray, poses: np.ndarray,
                     counts: np.ndarray, ids: Sequence[str], xy: np.ndarray, speed: np.ndarray,
                     yaw: np.ndarray) -> None:
        """Keep many shuttle steps at once, in step order: what :meth:`observe` keeps, as
        arrays (e.g. from :mod:`sumo_net.stepper`), with the same tracks as a result.

        Parameters
        ----------
        t_s, vehicles, poses, counts : ndarray, shapes (k,), (k,), (k, 3), (k,)
            Per (shuttle, step): time (s), shuttle id, pose (x m, y m, yaw rad) and how many
            persons were near (0 allowed).
        ids, xy, speed, yaw : shapes (n,), (n, 2), (n,), (n,)
            Those persons, ``counts[0]`` of the first step first (ids sorted in each step):
            ids, positions (m), speeds (m/s), walking directions (rad).
        """
        seen = np.asarray(counts) > 0  # as observe(): steps with nobody near are not kept
        t_s, vehicles, poses, counts = t_s[seen], vehicles[seen], poses[seen], counts[seen]
        if len(t_s):
            self._flush_steps()
            self._rows.append(self._sector(
                np.repeat(t_s, counts), np.repeat(poses, counts, axis=0),
                np.repeat(vehicles, counts), np.array(ids, dtype=object), xy, speed, yaw))

    def _flush_steps(self) -> None:
        """Process the steps :meth:`observe` kept, before others are added in bulk."""
        chunk = self._process()
        if chunk is not None:
            self._rows.append(chunk)

    def _process(self) -> tuple[np.ndarray, ...] | None:
        """The kept steps as (t, track id, xy, vxy) of the persons in the sector, in step
        order; ids are given in first-seen order."""
        if not self._steps:
            return None
        n = np.array([len(s[2]) for s in self._steps])
        t = np.repeat([s[0] for s in self._steps], n)
        pose = np.repeat(np.array([s[1] for s in self._steps], dtype=float), n, axis=0)
        veh = np.repeat(np.array([s[3] for s in self._steps], dtype=object), n)
        ids, xy, speed, yaw = stack_nearby([s[2] for s in self._steps])
        self._steps = []
        return self._sector(t, pose, veh, np.array(ids, dtype=object), xy, speed, yaw)

    def _sector(self, t: np.ndarray, pose: np.ndarray, veh: np.ndarray, pid: np.ndarray,
                xy: np.ndarray, speed: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, ...]:
        """One row per (step, person near): the persons in the sector as (t, track id, xy,
        vxy, vehicle); ids are given in first-seen order."""
        m = points_in_sector(pose, xy, self.cfg)
        if self.skip_prefix:  # not pedestrians (cyclists): a perfect detector ignores them
            m &= ~np.char.startswith(pid.astype(str), self.skip_prefix)
        seen, tm, vm = pid[m], t[m], veh[m]
        if self.identity == "person":
            for p in seen:  # first-seen order
                self._ids.setdefault(p, len(self._ids))
            tid = np.array([self._ids[p] for p in seen], dtype=np.int64)
        else:
            tid = np.empty(len(seen), dtype=np.int64)
            for k, (p, v, tk) in enumerate(zip(seen, vm, tm, strict=True)):
                last = self._last.get((v, p))
                if last is None or tk - last[1] > self.track_gap_s + 1e-9:
                    last = (len(self._owner), tk)  # a new track of this shuttle
                    self._owner[last[0]] = p
                self._last[(v, p)] = (last[0], tk)
                tid[k] = last[0]
        heading, sp = yaw[m], speed[m]
        return (tm, tid, xy[m], np.column_stack([sp * np.cos(heading), sp * np.sin(heading)]),
                vm)

    @property
    def person_of_track(self) -> dict[int, str]:
        """Track id -> SUMO person id."""
        if self.identity == "tracker":
            return dict(self._owner)
        return {v: k for k, v in self._ids.items()}
