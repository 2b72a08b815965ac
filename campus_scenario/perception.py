"""Perception inside the co-simulation: from what SUMO knows to the tracks the observer reads.

A perception is anything with ``step(t_s, vehicle, pose, ids, xy, vxy) -> (track_ids, xy, vxy)``
given the persons near one shuttle (from a SUMO context subscription). ``OraclePerception``
returns the true persons inside the sensing sector; ``fusion`` (LIDAR + cameras, see the
``fusion`` package) plugs into the same place.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from observer.config import ObserverConfig


class Perception(Protocol):
    """Per-step pedestrian tracks seen from one shuttle."""

    def step(self, t_s: float, vehicle: str, pose: np.ndarray, ids: np.ndarray,
             xy: np.ndarray, vxy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Tracks at ``t_s``: ids (m,) int, xy (m, 2) m, vxy (m, 2) m/s."""


def in_sector(pose: np.ndarray, xy: np.ndarray, cfg: ObserverConfig) -> np.ndarray:
    """Mask of points inside the sensing sector of a pose.

    Parameters
    ----------
    pose : ndarray, shape (3,)
        x, y (m), yaw (rad) of the vehicle reference point (SUMO's front bumper).
    xy : ndarray, shape (n, 2)
    cfg : ObserverConfig
        ``range_m``, ``fov_deg`` and ``mount_offset_m`` (forward, left) of the sensor.
    """
    c, s = np.cos(pose[2]), np.sin(pose[2])
    fwd, left = cfg.mount_offset_m
    sensor = pose[:2] + np.array([c * fwd - s * left, s * fwd + c * left])
    d = xy - sensor
    r2 = np.einsum("ij,ij->i", d, d)
    # angle between heading and the point: cos >= cos(F/2) via the dot product
    along = d[:, 0] * c + d[:, 1] * s
    half = np.radians(cfg.fov_deg) / 2.0
    if half >= np.pi:
        ang_ok = np.ones(len(xy), dtype=bool)
    else:
        ang_ok = along >= np.cos(half) * np.sqrt(r2)
    return (r2 <= cfg.range_m**2) & ang_ok


class OraclePerception:
    """Every true person inside the sensing sector, with its true velocity.

    Track ids are integers given to persons in the order they are first seen (deterministic),
    shared by all shuttles (a fleet sees the same person under one id).
    """

    def __init__(self, cfg: ObserverConfig) -> None:
        self.cfg = cfg
        self._ids: dict[str, int] = {}

    def step(self, t_s: float, vehicle: str, pose: np.ndarray, ids: np.ndarray,
             xy: np.ndarray, vxy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if len(ids) == 0:
            return np.empty(0, dtype=np.int64), np.empty((0, 2)), np.empty((0, 2))
        m = in_sector(pose, xy, self.cfg)
        tid = np.array([self._ids.setdefault(p, len(self._ids)) for p in ids[m]],
                       dtype=np.int64)
        return tid, xy[m], vxy[m]

    @property
    def person_of_track(self) -> dict[int, str]:
        """Track id -> SUMO person id."""
        return {v: k for k, v in self._ids.items()}
