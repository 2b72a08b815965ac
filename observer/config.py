"""Configuration of the moving-observer estimator."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, ClassVar

import numpy as np

from campus_core.fields import NON_NEGATIVE, OPEN_UNIT, POSITIVE, Interval, check_fields, param
from observer.detection import Detection
from observer.dispersion_rules import DISPERSION_RULES
from observer.errors import ObserverInputError
from observer.interval_rules import INTERVAL_RULES
from observer.speed_rules import SPEED_RULES

#: Band and lateral tolerance used when a link does not know its walk half-width (m).
UNKNOWN_BAND_M = 3.0
UNKNOWN_TOLERANCE_M = 5.0


@dataclass(frozen=True)
class ObserverConfig:
    """Parameters of the sensing region, map matching and the moving observer.

    Every field declares its unit, range or choices and source (:func:`campus_core.fields.param`)
    and is checked by :func:`campus_core.fields.check_fields`; the rule fields' choices are
    the names registered at the time of the check.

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
    speed_average : str
        Exposure rule, a name of :data:`observer.speed_rules.SPEED_RULES`; the built-ins
        are derived in :mod:`observer.exposure`. ``"link"`` (default): tau = d_obs / the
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
    interval : str
        Confidence interval of the Poisson rate, a name of
        :data:`observer.interval_rules.INTERVAL_RULES` (built-ins in :mod:`observer.poisson`).
        ``"garwood"`` is the paper's exact central interval (eqs. 5-6). Default
        ``"jeffreys"``: of the four the narrowest that holds 0.87-0.93 coverage at nominal
        0.90 in the synthetic study (plain world 1 h: 0.907, Garwood 0.922 and 3 % wider;
        realistic world 1 h: 0.909-0.914 in every speed class and on group-heavy links).
    ci_overdispersion : bool
        Widen the interval by the observed overdispersion of N_c (a walker counted in several
        accepted windows, walkers arriving in groups; :mod:`observer.dispersion`). Default
        True; False gives the paper's eqs. 5-6 as they stand.
    dispersion_scope : str
        Whose walking units estimate phi, a name of
        :data:`observer.dispersion_rules.DISPERSION_RULES`
        (:func:`observer.dispersion.dispersion`): default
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

    range_m: float = param(
        20.0, unit="m", range=POSITIVE, doc="Sensing radius R.",
        source="paper: sec. V-B, 20 m radius, as determined from testing of the MOD sensors")
    fov_deg: float = param(
        160.0, unit="deg", range=Interval(0, 360, "right"),
        doc="Sensing field of view F, centred on the heading.",
        source="paper: sec. V-B, 160 deg field of view of the MOD sensors")
    mount_offset_m: tuple[float, float] = param(
        (0.0, 0.0), unit="m", doc="Sensor position (forward, left) in the vehicle frame.",
        source="setting: the vehicle's sensor mount; default at the pose")
    confidence: float = param(
        0.9, unit="", range=OPEN_UNIT, doc="Two-sided confidence level of the intervals.",
        source="paper: sec. V-B, 90 % confidence intervals (Figs. 5-7)")
    obs_rate_hz: float = param(
        2.0, unit="Hz", range=POSITIVE, doc="Observation instants per second.",
        source="assumption: 2 instants per second; not derived here")
    lateral_tolerance_m: float | None = param(
        None, unit="m", range=POSITIVE,
        doc="Map-matching distance to a link's centre line; none: per link.",
        source="assumption: none = the link's walk half-width + 1 m (6.2 m on the campus), "
        "5 m when unknown")
    heading_tolerance_deg: float = param(
        60.0, unit="deg", range=Interval(0, 90, "neither"),
        doc="Map-matching angle between a point's velocity and the link.",
        source="assumption: 60 deg; not derived here")
    min_speed_mps: float = param(
        0.2, unit="m/s", range=NON_NEGATIVE, doc="Stop threshold along the link.",
        source="assumption: 0.2 m/s, below any walking pace and above the speed noise of "
        "exact-velocity tracks")
    max_speed_mps: float | None = param(
        None, unit="m/s", range=POSITIVE, doc="Speed gate; none: no gate.",
        source="setting: no gate by default; a gate of 3 m/s lies above fast gait "
        "(Bohannon 1997, Age Ageing 26(1):15-19, 1.8-2.5 m/s) and below urban cycling")
    visibility_halfwidth_m: float | None = param(
        None, unit="m", range=NON_NEGATIVE,
        doc="Half-width of the band that must be inside the sector; none: per link.",
        source="measured: on the campus a 3 m band gave estimates 6 % low, the walk "
        "half-width (5.2 m) none; none = each link's walk half-width, capped")
    halfwidth_source: str = param(
        "link", unit="", choices=("link", "network"),
        doc="Whose walk half-width sets the default band and tolerance.",
        source="measured: the network's largest half-width is 19-73 m on OpenStreetMap "
        "imports, where no window is then accepted; hence each link's own")
    band_cap_m: float | None = param(
        None, unit="m", range=POSITIVE, doc="Largest default band; none: the sensing range.",
        source="assumption: no sensor sees a walker farther than R from it")
    speed_average: str = param(
        "link", unit="", choices=SPEED_RULES, doc="Exposure speed rule.",
        source="measured: benchmarks/bench_estimate.py --study, synthetic 1 h logs: link "
        "within 1.1 % in every pace class, pooled +23 % / -22 %")
    speed_credibility_k: float | None = param(
        0.0, unit="", range=NON_NEGATIVE,
        doc="Buhlmann credibility constant of the link rule (effective walkers); none: "
        "estimated.",
        source="measured: shrinking biased the realistic campus's rates by pace (1.07 / "
        "1.01 / 0.87 of the truth); 0 = each seen link's own mean")
    ci_speed: bool = param(
        True, unit="", doc="Widen a link-rule interval by its speed's uncertainty.",
        source="assumption: a link's exposure speed is nearly independent of its count "
        "(delta method on the log scale)")
    prior_speed_mps: float = param(
        1.4, unit="m/s", range=POSITIVE, doc="Walking speed before any observed speed.",
        source="assumption: 1.4 m/s, a typical free walking speed")
    interval: str = param(
        "jeffreys", unit="", choices=INTERVAL_RULES, doc="Interval of the Poisson rate.",
        source="measured: synthetic study at nominal 0.90: jeffreys 0.907 (plain world 1 h) "
        "and 0.909-0.914 (realistic), garwood 0.922 and 3 % wider")
    ci_overdispersion: bool = param(
        True, unit="", doc="Widen the interval by the counts' over-dispersion.",
        source="assumption: walking groups and walkers counted in several windows "
        "over-disperse the counts; false gives the paper's eqs. 5-6")
    dispersion_scope: str = param(
        "shrunk", unit="", choices=DISPERSION_RULES, doc="Whose walking units estimate phi.",
        source="measured: coverage 0.917 / 0.917 with shrunk on synthetic logs with "
        "group-heavy paths (network 0.879 / 0.944), 0.854 with link on the SUMO campus")
    dispersion_prior_hits: float = param(
        10.0, unit="", range=NON_NEGATIVE, doc="Pseudo-hits kappa of the shrunk scope.",
        source="assumption: 10, chosen on synthetic logs (kappa 5: 0.920 / 0.907, 15: "
        "0.917 / 0.917)")
    group_distance_m: float = param(
        2.0, unit="m", range=NON_NEGATIVE,
        doc="Largest along-link distance of two tracks of one walking group; 0: no groups.",
        source="assumption: 2 m, above the inter-member distances below 1 m that Moussaid "
        "et al. 2010 (PLoS ONE 5(4) e10047) report")
    occlusion: bool = param(
        False, unit="", doc="Subtract what buildings hide from the sensing region.",
        source="setting: off, matching an oracle perception that sees every person inside "
        "the sector")
    velocity_window_s: float = param(
        1.0, unit="s", range=POSITIVE,
        doc="Central-difference span of velocities for tracks without them.",
        source="assumption: 1 s; not derived here")
    max_pose_gap_s: float = param(
        1.0, unit="s", range=POSITIVE, doc="Pose samples further apart are a gap.",
        source="assumption: 1 s; not derived here")
    max_track_gap_s: float = param(
        1.0, unit="s", range=POSITIVE, doc="Track samples further apart are not interpolated.",
        source="assumption: 1 s; not derived here")
    profile_window_s: float = param(
        600.0, unit="s", range=POSITIVE, doc="Width of the time profile's sliding window.",
        source="paper: sec. V-B, Fig. 5, rates from data within a 10 minute interval")
    profile_step_s: float = param(
        60.0, unit="s", range=POSITIVE, doc="Spacing of the time profile's points.",
        source="setting: one point a minute")
    profile_time: str = param(
        "arrival", unit="", choices=("arrival", "observation"),
        doc="Which time a window has in the profile.",
        source="assumption: the counted walkers entered the link in the middle of the "
        "window's projected arrival window")
    detection: Detection | None = param(
        None, unit="", doc="Detection calibration HITS/TOTAL of the tracks' perception.",
        source="setting: the calibration of the perception that made the tracks; none: "
        "tracks miss no walker")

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
        check_fields(self, "observer", ObserverInputError)
        off = self.mount_offset_m
        object.__setattr__(self, "mount_offset_m", (float(off[0]), float(off[1])))
        if self.detection is not None:
            object.__setattr__(self, "detection", Detection.parse(
                self.detection, "observer.detection"))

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


@dataclass(frozen=True)
class LegacyObserverConfig(ObserverConfig):
    """An :class:`ObserverConfig` that also keeps the old piece-merging arithmetic
    (:meth:`ObserverConfig.legacy`)."""

    offset_merge: ClassVar[bool] = True
