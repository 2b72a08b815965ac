"""Perception inside the co-simulation: from what SUMO knows to the tracks the observer reads.

A perception is anything with ``step(t_s, vehicle, pose, ids, xy, vxy) -> (track_ids, xy, vxy)``
given the persons near one shuttle (from a SUMO context subscription). ``OraclePerception``
returns the true persons inside the sensing sector; ``fusion`` (LIDAR + cameras, see the
``fusion`` package) plugs into the same place.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
import pandas as pd

from observer.config import ObserverConfig

TRACK_COLUMNS = ("time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps")


def tracks_table(time_s: np.ndarray, track_id: np.ndarray, xy: np.ndarray,
                 vxy: np.ndarray) -> pd.DataFrame:
    """Track rows (time order, then id) as ``tracks.csv`` holds them.

    Parameters
    ----------
    time_s : ndarray, shape (n,)
    track_id : ndarray of int, shape (n,)
    xy, vxy : ndarray, shape (n, 2)
        Positions (m) and velocities (m/s).

    A person seen by two shuttles at the same instant is one row.
    """
    if len(time_s) == 0:
        return pd.DataFrame({c: [] for c in TRACK_COLUMNS})
    df = pd.DataFrame({"time_s": time_s, "track_id": track_id, "x_m": xy[:, 0],
                       "y_m": xy[:, 1], "vx_mps": vxy[:, 0], "vy_mps": vxy[:, 1]})
    df = df.drop_duplicates(["time_s", "track_id"]).sort_values(["time_s", "track_id"],
                                                                kind="stable")
    return df.reset_index(drop=True)


class Perception(Protocol):
    """Per-step pedestrian tracks seen from one shuttle."""

    def step(self, t_s: float, vehicle: str, pose: np.ndarray, ids: np.ndarray,
             xy: np.ndarray, vxy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Tracks at ``t_s``: ids (m,) int, xy (m, 2) m, vxy (m, 2) m/s."""


def in_sector(pose: np.ndarray, xy: np.ndarray, cfg: ObserverConfig) -> np.ndarray:
    """Mask of points inside the sensing sector of a pose.

    Parameters
    ----------
    pose : ndarray, shape (3,) or (n, 3)
        x, y (m), yaw (rad) of the vehicle reference point (SUMO's front bumper): one pose
        for all points, or one per point.
    xy : ndarray, shape (n, 2)
    cfg : ObserverConfig
        ``range_m``, ``fov_deg`` and ``mount_offset_m`` (forward, left) of the sensor.
    """
    pose = np.asarray(pose, dtype=float)
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    fwd, left = cfg.mount_offset_m
    dx = xy[:, 0] - (pose[..., 0] + c * fwd - s * left)
    dy = xy[:, 1] - (pose[..., 1] + s * fwd + c * left)
    r2 = dx * dx + dy * dy
    half = np.radians(cfg.fov_deg) / 2.0
    if half >= np.pi:
        ang_ok = np.ones(len(xy), dtype=bool)
    else:  # angle to the heading <= F/2, via the dot product
        ang_ok = dx * c + dy * s >= np.cos(half) * np.sqrt(r2)
    return (r2 <= cfg.range_m**2) & ang_ok


class OraclePerception:
    """Every true person inside the sensing sector, with its true velocity.

    Track ids are integers given to persons in the order they are first seen (deterministic),
    shared by all shuttles (a fleet sees the same person under one id). In the loop it runs
    as a batch (:meth:`step_raw` per step, :meth:`finish` once): oracle tracks do not feed
    back into SUMO, and one vectorised sector test over the whole run costs far less than
    small numpy calls every step. :meth:`step` is the same rule for one step.
    """

    def __init__(self, cfg: ObserverConfig) -> None:
        self.cfg = cfg
        self._ids: dict[str, int] = {}
        self._rows: list[tuple] = []  # (t, x, y, yaw, pid, px, py, speed, angle)

    def step(self, t_s: float, vehicle: str, pose: np.ndarray, ids: np.ndarray,
             xy: np.ndarray, vxy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if len(ids) == 0:
            return np.empty(0, dtype=np.int64), np.empty((0, 2)), np.empty((0, 2))
        m = in_sector(pose, xy, self.cfg)
        tid = np.array([self._ids.setdefault(p, len(self._ids)) for p in ids[m]],
                       dtype=np.int64)
        return tid, xy[m], vxy[m]

    def step_raw(self, t_s: float, vehicle: str, pose: tuple[float, float, float],
                 results: dict) -> None:
        """Buffer one shuttle's context-subscription result (person -> {var: value})."""
        if not results:
            return
        from sumo_net.session import CONTEXT_VARS

        kp, ks, ka = CONTEXT_VARS
        x, y, yaw = pose
        for pid in sorted(results):
            r = results[pid]
            px, py = r[kp]
            self._rows.append((t_s, x, y, yaw, pid, px, py, r[ks], r[ka]))

    def finish(self) -> pd.DataFrame:
        """Tracks of the whole run: time_s, track_id, x_m, y_m, vx_mps, vy_mps."""
        if not self._rows:
            return tracks_table(np.empty(0), np.empty(0, np.int64), np.empty((0, 2)),
                                np.empty((0, 2)))
        t, x, y, yaw, pid, px, py, sp, ang = zip(*self._rows, strict=True)
        self._rows = []
        pose = np.column_stack([x, y, yaw])
        xy = np.column_stack([px, py])
        m = in_sector(pose, xy, self.cfg)
        seen = np.asarray(pid, dtype=object)[m]
        for p in seen:  # first-seen order, as step() gives
            self._ids.setdefault(p, len(self._ids))
        heading = np.radians(90.0 - np.asarray(ang, dtype=float)[m])
        speed = np.asarray(sp, dtype=float)[m]
        return tracks_table(np.asarray(t, dtype=float)[m],
                            np.array([self._ids[p] for p in seen], dtype=np.int64), xy[m],
                            np.column_stack([speed * np.cos(heading),
                                             speed * np.sin(heading)]))

    @property
    def person_of_track(self) -> dict[int, str]:
        """Track id -> SUMO person id."""
        return {v: k for k, v in self._ids.items()}
