"""Configuration of the moving-observer estimator."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Literal

from sumo_net.errors import InputError

SpeedAverage = Literal["paper", "pooled"]


@dataclass(frozen=True)
class ObserverConfig:
    """Parameters of the sensing region, map matching and the moving observer.

    Attributes
    ----------
    range_m : float
        Sensing radius R (m).
    fov_deg : float
        Sensing field of view F (deg, in (0, 360]), centred on the vehicle's heading.
    mount_offset_m : (float, float)
        Sensor position relative to the pose, (forward, left) in the vehicle frame (m).
    confidence : float
        Two-sided confidence level of the intervals, in (0, 1).
    obs_rate_hz : float
        Observation instants per second (Hz); instants are ``k / obs_rate_hz`` for integer k.
    lateral_tolerance_m : float or None
        A track point matches a link whose centre line is within this distance (m).
        None (default): the network's walk half-width + 1 m (6.2 m on the campus, whose
        sidewalks reach 5.2 m from a path's centre line), or 5 m when the network does not
        know its lane widths (synthetic networks).
    heading_tolerance_deg : float
        A track point matches a link when its velocity is within this angle of the link's
        direction (deg).
    min_speed_mps : float
        Points slower than this along the link are not matched (m/s; heading undefined).
    visibility_halfwidth_m : float or None
        A stretch of a link counts as observed only where the centre line and both parallel
        lines at this lateral offset are inside the sensing region (m): walkers on either
        sidewalk there are certainly seen. 0 = the centre line only. None (default): the
        network's walk half-width (:attr:`sumo_net.network.Link.walk_halfwidth_m`), or 3 m
        when unknown. Smaller than where walkers really are, the count of a stretch at the
        edge of the sector misses walkers that its exposure includes (measured on the campus:
        3 m gave estimates 6 % low, the walk half-width 5.2 m none).
    speed_average : {"pooled", "paper"}
        Exposure rule. ``"paper"``: tau = d_obs / harmonic mean of the window's own speeds
        (expected speed when n = 0). ``"pooled"`` (default, unbiased; see
        :mod:`observer.windows`): tau = d_obs / arithmetic mean of all snapshot speeds.
    prior_speed_mps : float
        Expected walking speed used before (or without) any observed speed (m/s).
    ci_overdispersion : bool
        Widen the interval by the observed overdispersion of N_c (a walker counted in
        several accepted windows; :func:`observer.windows.dispersion`). Default True;
        False gives the paper's eqs. 5-6 as they stand.
    occlusion : bool
        Subtract what buildings hide from the sensing region. Default False, matching an
        oracle perception that sees every person inside the sector.
    velocity_window_s : float
        When tracks have no velocity, it is the central difference over this span (s).
    max_pose_gap_s : float
        Pose samples further apart than this are a gap: no observations inside it (s).
    max_track_gap_s : float
        Track samples further apart than this are not interpolated between (s).
    profile_window_s : float
        Width of the sliding window of the time profile (s).
    profile_step_s : float
        Spacing of the time profile's points (s).
    """

    range_m: float = 20.0
    fov_deg: float = 160.0
    mount_offset_m: tuple[float, float] = (0.0, 0.0)
    confidence: float = 0.9
    obs_rate_hz: float = 2.0
    lateral_tolerance_m: float | None = None
    heading_tolerance_deg: float = 60.0
    min_speed_mps: float = 0.2
    visibility_halfwidth_m: float | None = None
    speed_average: SpeedAverage = "pooled"
    prior_speed_mps: float = 1.4
    ci_overdispersion: bool = True
    occlusion: bool = False
    velocity_window_s: float = 1.0
    max_pose_gap_s: float = 1.0
    max_track_gap_s: float = 1.0
    profile_window_s: float = 600.0
    profile_step_s: float = 60.0

    def __post_init__(self) -> None:
        positive = ("range_m", "obs_rate_hz", "prior_speed_mps",
                    "velocity_window_s", "max_pose_gap_s", "max_track_gap_s",
                    "profile_window_s", "profile_step_s")
        for name in positive:
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise InputError(f"observer config field {name!r}: expected a positive "
                                 f"number, got {v!r}")
        if self.lateral_tolerance_m is not None:
            v = self.lateral_tolerance_m
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise InputError("observer config field 'lateral_tolerance_m': expected a "
                                 f"positive number, got {v!r}")
        for name in ("min_speed_mps", "visibility_halfwidth_m"):
            v = getattr(self, name)
            if v is None:
                continue
            if not (isinstance(v, int | float) and math.isfinite(v) and v >= 0):
                raise InputError(f"observer config field {name!r}: expected a number >= 0, "
                                 f"got {v!r}")
        if not (isinstance(self.fov_deg, int | float) and 0 < self.fov_deg <= 360):
            raise InputError(f"observer config field 'fov_deg': expected a number in (0, 360],"
                             f" got {self.fov_deg!r}")
        if not (isinstance(self.heading_tolerance_deg, int | float)
                and 0 < self.heading_tolerance_deg < 90):
            raise InputError("observer config field 'heading_tolerance_deg': expected a number "
                             f"in (0, 90), got {self.heading_tolerance_deg!r}")
        if not (isinstance(self.confidence, float | int) and 0 < self.confidence < 1):
            raise InputError(f"observer config field 'confidence': expected a number in (0, 1),"
                             f" got {self.confidence!r}")
        if self.speed_average not in ("pooled", "paper"):
            raise InputError("observer config field 'speed_average': expected 'pooled' or "
                             f"'paper', got {self.speed_average!r}")
        off = self.mount_offset_m
        if not (isinstance(off, tuple | list) and len(off) == 2
                and all(isinstance(c, int | float) and math.isfinite(c) for c in off)):
            raise InputError("observer config field 'mount_offset_m': expected "
                             f"(forward, left) in m, got {off!r}")
        object.__setattr__(self, "mount_offset_m", (float(off[0]), float(off[1])))
        for name in ("occlusion", "ci_overdispersion"):
            if not isinstance(getattr(self, name), bool):
                raise InputError(f"observer config field {name!r}: expected true or false, "
                                 f"got {getattr(self, name)!r}")

    def for_network(self, network: Any) -> ObserverConfig:
        """This config with ``None`` fields resolved from ``network``'s walk half-width."""
        hw = float(getattr(network, "walk_halfwidth_m", 0.0) or 0.0)
        vis = self.visibility_halfwidth_m
        lat = self.lateral_tolerance_m
        if vis is None:
            vis = hw if hw > 0 else 3.0
        if lat is None:
            lat = hw + 1.0 if hw > 0 else 5.0
        return replace(self, visibility_halfwidth_m=vis, lateral_tolerance_m=lat)
