"""Configuration of the moving-observer estimator."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, ClassVar, Literal

import numpy as np

from observer.detection import Detection
from observer.errors import ObserverInputError

SpeedAverage = Literal["link", "pooled", "paper"]
IntervalMethod = Literal["garwood", "jeffreys", "midp", "score"]
HalfwidthSource = Literal["link", "network"]
ProfileTime = Literal["arrival", "observation"]
DispersionScope = Literal["shrunk", "network", "link"]

SPEED_AVERAGES: tuple[str, ...] = ("link", "pooled", "paper")
INTERVAL_METHODS: tuple[str, ...] = ("garwood", "jeffreys", "midp", "score")
#: Band and lateral tolerance used when a link does not know its walk half-width (m).
UNKNOWN_BAND_M = 3.0
UNKNOWN_TOLERANCE_M = 5.0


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
        None (default): per link, its walk half-width + 1 m (6.2 m on the campus, whose
        sidewalks reach 5.2 m from a path's centre line), or 5 m when the link does not know
        its lane widths (synthetic networks); see ``halfwidth_source``.
    heading_tolerance_deg : float
        A track point matches a link when its velocity is within this angle of the link's
        direction (deg).
    min_speed_mps : float
        Stop threshold (m/s): a point slower than this along its link is a person standing
        still. It is not matched, so it enters neither the counts nor the snapshot speeds;
        :mod:`observer.matching` derives why that keeps the estimate unbiased. Assumption:
        0.2 m/s, below any walking pace and above the speed noise of exact-velocity tracks.
    max_speed_mps : float or None
        Speed gate (m/s): a point faster than this is not a walker (a cyclist the perception
        took for one, a vehicle) and is not matched. None (default): no gate. 3 m/s is above
        brisk walking (the walkers here are clipped at 2.5 m/s; Bohannon 1997, Age Ageing
        26(1):15-19: fast gait 1.8-2.5 m/s) and below urban cycling (4-6 m/s); joggers
        faster than it are dropped with the cyclists.
    visibility_halfwidth_m : float or None
        A stretch of a link counts as observed only where the centre line and both parallel
        lines at this lateral offset are inside the sensing region (m): walkers on either
        sidewalk there are certainly seen. 0 = the centre line only. None (default): per
        link, its own walk half-width (:attr:`sumo_net.network.Link.walk_halfwidth_m`, 3 m
        when unknown), capped at ``band_cap_m``. Smaller than where walkers really are, the
        count of a stretch at the edge of the sector misses walkers that its exposure
        includes (measured on the campus: 3 m gave estimates 6 % low, 5.2 m none).
    halfwidth_source : {"link", "network"}
        Whose walk half-width sets the default band and lateral tolerance: ``"link"``
        (default) each link's own; ``"network"`` the network's largest for every link (the
        rule before per-link bands; on OpenStreetMap imports it is 19-73 m and no window
        is ever accepted).
    band_cap_m : float or None
        Largest default band (m). None (default): the sensing range, since no sensor sees a
        walker farther than R from it. Links whose half-width exceeds it are named in a note.
    speed_average : {"link", "pooled", "paper"}
        Exposure rule (:mod:`observer.exposure`). ``"link"`` (default): tau = d_obs / the
        link's own snapshot mean speed over the whole log, shrunk toward the pooled speed by
        its credibility. ``"pooled"``: one arithmetic mean of all snapshot speeds.
        ``"paper"``: d_obs / harmonic mean of the window's own speeds (expected speed when
        n = 0). Measured on synthetic 1 h logs (``benchmarks/bench_estimate.py --study``):
        on the plain world ``"link"`` and ``"pooled"`` are both unbiased (+0.15 % and
        +0.17 %, SE 0.2 %); on links of different pace only ``"link"`` is (within 1.1 % in
        every class, against +23 % / -22 % for ``"pooled"``).
    speed_credibility_k : float or None
        Buhlmann credibility constant k = sigma^2 / tau^2 of the ``"link"`` rule, in
        effective walkers: a link with m effective walkers weighs its own mean m / (m + k).
        Default 0: no shrinkage, each seen link's own mean (the only choice unbiased link by
        link; :mod:`observer.exposure` shows the measured pace bias of shrinking). None:
        estimated from the log (Buhlmann-Straub moments; lower mean squared error, biased
        toward the campus mean); another number is an assumption that replaces it.
    ci_speed : bool
        Widen the interval of a ``"link"``-rule rate by its exposure speed's uncertainty
        (:attr:`observer.exposure.LinkSpeeds.log_var`, combined on the log scale). Default
        True; the ``"pooled"`` and ``"paper"`` rules never widen.
    prior_speed_mps : float
        Expected walking speed used before (or without) any observed speed (m/s); one
        pseudo-sample of the pooled mean. Assumption: 1.4 m/s, a typical free walking speed.
    interval : {"garwood", "jeffreys", "midp", "score"}
        Confidence interval of the Poisson rate (:func:`observer.poisson.poisson_rate_interval`).
        ``"garwood"`` is the paper's exact central interval (eqs. 5-6). Default
        ``"jeffreys"``: of the four the narrowest that holds 0.87-0.93 coverage at nominal
        0.90 in the synthetic study (plain world 1 h: 0.907, Garwood 0.922 and 3 % wider;
        realistic world 1 h: 0.909-0.914 in every speed class and on group-heavy links).
    ci_overdispersion : bool
        Widen the interval by the observed overdispersion of N_c (a walker counted in several
        accepted windows, walkers arriving in groups; :mod:`observer.dispersion`). Default
        True; False gives the paper's eqs. 5-6 as they stand.
    dispersion_scope : {"shrunk", "network", "link"}
        Whose walking units estimate phi (:func:`observer.dispersion.dispersion`): default
        ``"shrunk"``, each link's own units with ``dispersion_prior_hits`` pseudo-hits at the
        network's phi; ``"network"`` one phi from every link's units; ``"link"`` each link's
        own alone (the rule before). The whole log's phi also widens the time profile
        unless ``"link"``.
    dispersion_prior_hits : float
        Pseudo-hits kappa of the ``"shrunk"`` scope (hits, >= 0). Assumption: 10, chosen on
        synthetic logs (:func:`observer.dispersion.dispersion` gives the measurements).
    group_distance_m : float
        Two tracks of one link are one walking group when they are seen together at two or
        more instants and never farther apart along the link than this (m). 0 = no groups
        (every track its own unit, the rule before groups). Assumption: 2 m, the spread of
        a group walking abreast or in a V (Moussaid et al. 2010, PLoS ONE 5(4) e10047,
        report inter-member distances below 1 m).
    occlusion : bool
        Subtract what buildings hide from the sensing region. Default False, matching an
        oracle perception that sees every person inside the sector.
    velocity_window_s : float
        When tracks have no velocity, it is the central difference over this span (s),
        clipped to the track's contiguous stretch (no gap longer than ``max_track_gap_s``).
    max_pose_gap_s : float
        Pose samples further apart than this are a gap: no observations inside it (s).
    max_track_gap_s : float
        Track samples further apart than this are not interpolated between (s).
    profile_window_s : float
        Width of the sliding window of the time profile (s).
    profile_step_s : float
        Spacing of the time profile's points (s).
    profile_time : {"arrival", "observation"}
        Which time a window has in the profile: ``"arrival"`` (default) the middle of its
        projected arrival window (t1 + t2) / 2, the time the counted walkers entered the
        link; ``"observation"`` the observation time t (later by (x1 + x2) / (2 v)).
    detection : observer.detection.Detection or None
        Detection calibration HITS/TOTAL of the perception that made the tracks: rates are
        divided by p = HITS/TOTAL and the intervals widened for its uncertainty
        (:mod:`observer.detection`); estimates.csv then also carries the uncorrected rate and
        bounds. Given as a Detection, ``"HITS/TOTAL"``, ``[HITS, TOTAL]``, ``{hits, total}`` or
        a table binned by stretch length (:meth:`observer.detection.Detection.parse`). Default
        None: tracks are taken to miss no walker.
    """

    range_m: float = 20.0
    fov_deg: float = 160.0
    mount_offset_m: tuple[float, float] = (0.0, 0.0)
    confidence: float = 0.9
    obs_rate_hz: float = 2.0
    lateral_tolerance_m: float | None = None
    heading_tolerance_deg: float = 60.0
    min_speed_mps: float = 0.2
    max_speed_mps: float | None = None
    visibility_halfwidth_m: float | None = None
    halfwidth_source: HalfwidthSource = "link"
    band_cap_m: float | None = None
    speed_average: SpeedAverage = "link"
    speed_credibility_k: float | None = 0.0
    ci_speed: bool = True
    prior_speed_mps: float = 1.4
    interval: IntervalMethod = "jeffreys"
    ci_overdispersion: bool = True
    dispersion_scope: DispersionScope = "shrunk"
    dispersion_prior_hits: float = 10.0
    group_distance_m: float = 2.0
    occlusion: bool = False
    velocity_window_s: float = 1.0
    max_pose_gap_s: float = 1.0
    max_track_gap_s: float = 1.0
    profile_window_s: float = 600.0
    profile_step_s: float = 60.0
    profile_time: ProfileTime = "arrival"
    detection: Detection | None = None

    #: Merge observed pieces with the old arithmetic (offset per (pose, link) group), which
    #: loses ~1e-10 m of a piece's end; only :meth:`legacy` configs do.
    offset_merge: ClassVar[bool] = False

    @classmethod
    def legacy(cls, **changes: Any) -> ObserverConfig:
        """The estimator's rules before per-link speeds, groups and per-link bands.

        ``speed_average="pooled"``, ``interval="garwood"``, ``group_distance_m=0``,
        ``dispersion_scope="link"``,
        ``halfwidth_source="network"``, ``profile_time="observation"``, and the old
        floating-point arithmetic of merging observed pieces: the same estimates and
        observations, byte for byte, as before them on logs with velocities, whole-log
        (``changes`` override fields). The profile's interval now includes phi.
        """
        base = {"speed_average": "pooled", "interval": "garwood", "group_distance_m": 0.0,
                "dispersion_scope": "link",
                "halfwidth_source": "network", "profile_time": "observation"}
        base.update(changes)
        return LegacyObserverConfig(**base)

    def __post_init__(self) -> None:
        positive = ("range_m", "obs_rate_hz", "prior_speed_mps",
                    "velocity_window_s", "max_pose_gap_s", "max_track_gap_s",
                    "profile_window_s", "profile_step_s")
        for name in positive:
            v = getattr(self, name)
            if not (_number(v) and v > 0):
                raise ObserverInputError(f"observer config field {name!r}: expected a "
                                         f"positive number, got {v!r}")
        for name in ("lateral_tolerance_m", "band_cap_m", "max_speed_mps"):
            v = getattr(self, name)
            if v is not None and not (_number(v) and v > 0):
                raise ObserverInputError(f"observer config field {name!r}: expected a "
                                         f"positive number, got {v!r}")
        for name in ("min_speed_mps", "visibility_halfwidth_m", "speed_credibility_k",
                     "group_distance_m", "dispersion_prior_hits"):
            v = getattr(self, name)
            if v is None and name in ("visibility_halfwidth_m", "speed_credibility_k"):
                continue
            if not (_number(v) and v >= 0):
                raise ObserverInputError(f"observer config field {name!r}: expected a number "
                                         f">= 0, got {v!r}")
        if not (_number(self.fov_deg) and 0 < self.fov_deg <= 360):
            raise ObserverInputError("observer config field 'fov_deg': expected a number in "
                                     f"(0, 360], got {self.fov_deg!r}")
        if not (_number(self.heading_tolerance_deg) and 0 < self.heading_tolerance_deg < 90):
            raise ObserverInputError("observer config field 'heading_tolerance_deg': expected "
                                     f"a number in (0, 90), got {self.heading_tolerance_deg!r}")
        if not (_number(self.confidence) and 0 < self.confidence < 1):
            raise ObserverInputError("observer config field 'confidence': expected a number "
                                     f"in (0, 1), got {self.confidence!r}")
        for name, allowed in (("speed_average", SPEED_AVERAGES),
                              ("interval", INTERVAL_METHODS),
                              ("halfwidth_source", ("link", "network")),
                              ("profile_time", ("arrival", "observation")),
                              ("dispersion_scope", ("shrunk", "network", "link"))):
            if getattr(self, name) not in allowed:
                raise ObserverInputError(
                    f"observer config field {name!r}: expected one of "
                    f"{', '.join(repr(a) for a in allowed)}, got {getattr(self, name)!r}")
        off = self.mount_offset_m
        if not (isinstance(off, tuple | list) and len(off) == 2 and all(_number(c) for c in off)):
            raise ObserverInputError("observer config field 'mount_offset_m': expected "
                                     f"(forward, left) in m, got {off!r}")
        object.__setattr__(self, "mount_offset_m", (float(off[0]), float(off[1])))
        if self.detection is not None:
            object.__setattr__(self, "detection", Detection.parse(
                self.detection, "observer config field 'detection'"))
        for name in ("occlusion", "ci_overdispersion", "ci_speed"):
            if not isinstance(getattr(self, name), bool):
                raise ObserverInputError(f"observer config field {name!r}: expected true or "
                                         f"false, got {getattr(self, name)!r}")

    @property
    def band_cap(self) -> float:
        """Largest default band (m): ``band_cap_m`` or the sensing range."""
        return float(self.band_cap_m) if self.band_cap_m is not None else float(self.range_m)

    def link_halfwidths(self, network: Any) -> np.ndarray:
        """Walk half-width of every link of ``network`` in link order (m; 0 = unknown).

        With ``halfwidth_source="network"`` every link gets the network's largest.
        """
        links = list(getattr(network, "links", {}).values())
        hw = np.array([float(getattr(lk, "walk_halfwidth_m", 0.0) or 0.0) for lk in links])
        if self.halfwidth_source == "network" and len(hw):
            hw = np.full(len(hw), hw.max())
        return hw

    def bands(self, network: Any) -> np.ndarray:
        """Observed-stretch band of every link (m): ``visibility_halfwidth_m`` when set, else
        the link's walk half-width (3 m when unknown) capped at :attr:`band_cap`."""
        hw = self.link_halfwidths(network)
        if self.visibility_halfwidth_m is not None:
            return np.full(len(hw), float(self.visibility_halfwidth_m))
        band = np.where(hw > 0, hw, UNKNOWN_BAND_M)
        return np.minimum(band, self.band_cap)

    def tolerances(self, network: Any) -> np.ndarray:
        """Lateral matching tolerance of every link (m): ``lateral_tolerance_m`` when set,
        else the link's walk half-width + 1 m (5 m when unknown)."""
        hw = self.link_halfwidths(network)
        if self.lateral_tolerance_m is not None:
            return np.full(len(hw), float(self.lateral_tolerance_m))
        return np.where(hw > 0, hw + 1.0, UNKNOWN_TOLERANCE_M)

    def wide_links(self, network: Any) -> list[str]:
        """Ids of links whose walk half-width exceeds the band cap (their band is capped)."""
        if self.visibility_halfwidth_m is not None:
            return []
        hw = self.link_halfwidths(network)
        ids = list(getattr(network, "links", {}))
        return [lid for lid, h in zip(ids, hw, strict=True) if h > self.band_cap]

    def for_network(self, network: Any) -> ObserverConfig:
        """This config with ``None`` band and tolerance resolved to one number each.

        For functions that take one band for all links (geometry tests); the estimator uses
        the per-link :meth:`bands` and :meth:`tolerances`.
        """
        vis = self.visibility_halfwidth_m
        lat = self.lateral_tolerance_m
        hw = self.link_halfwidths(network) if network is not None else np.zeros(0)
        big = float(hw.max()) if len(hw) else 0.0
        if vis is None:
            vis = min(big, self.band_cap) if big > 0 else UNKNOWN_BAND_M
        if lat is None:
            lat = big + 1.0 if big > 0 else UNKNOWN_TOLERANCE_M
        return replace(self, visibility_halfwidth_m=vis, lateral_tolerance_m=lat)


def _number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


@dataclass(frozen=True)
class LegacyObserverConfig(ObserverConfig):
    """An :class:`ObserverConfig` that also keeps the old piece-merging arithmetic
    (:meth:`ObserverConfig.legacy`)."""

    offset_merge: ClassVar[bool] = True
