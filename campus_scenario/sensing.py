"""What the co-simulation loop hands to perception, and what it takes back.

A perception sees, at every SUMO step after the warm-up, each shuttle's pose and the persons
of that shuttle's context subscription (everyone within :attr:`Perception.candidate_radius_m`
of it), and returns the whole run's tracks once, at the end. Perception does not feed back
into SUMO, so implementations may buffer and process in batches. Two implement it: the oracle
(:mod:`campus_scenario.oracle`, true persons in the sensing sector) and the LIDAR + camera
pipeline (:mod:`campus_scenario.fusion_bridge`). Both also take many steps at once
(``observe_many``, the arrays of :meth:`OraclePerception.observe_many
<campus_scenario.oracle.OraclePerception.observe_many>`), which lets the loop step through the
compiled stepper (:mod:`sumo_net.stepper`); a perception without it gets every step through
:meth:`Perception.observe`.
"""

from __future__ import annotations

from typing import Protocol

import pandas as pd

from sumo_net.session import NearbyPersons

#: A shuttle pose: x (m), y (m), yaw (rad, counter-clockwise from +x) of its front bumper.
Pose = tuple[float, float, float]


class Perception(Protocol):
    """Pedestrian tracks from what one or more shuttles see."""

    @property
    def candidate_radius_m(self) -> float:
        """How far around a shuttle (m) persons can matter: the loop's context-subscription
        radius."""

    @property
    def person_of_track(self) -> dict[int, str]:
        """Track id -> SUMO person id where perception knows it (the oracle); else empty."""

    def observe(self, t_s: float, vehicle: str, pose: Pose, persons: NearbyPersons) -> None:
        """One step of one shuttle: its pose and the persons near it."""

    def finish(self) -> pd.DataFrame:
        """Tracks of the whole run, in the log format of :mod:`observer.logs`
        (time_s, track_id, x_m, y_m, vx_mps, vy_mps [, vehicle_id])."""
