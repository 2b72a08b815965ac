"""Typed scenario configuration: frozen dataclasses loaded from TOML.

One loader (:func:`from_mapping`) turns nested TOML tables into nested frozen dataclasses;
an unknown key is an error that names the key and the allowed ones. Each field declares its
unit, range or choices, source and one-line doc (:func:`campus_core.param`); each dataclass
checks its declared fields with :func:`campus_core.check_fields` in ``__post_init__`` and then
its cross-field rules, with messages of the same form (``"walkers.stop_prob: expected a
number in [0, 1], got 1.5"``). The choices of ``shuttle.policy`` and ``perception.mode`` are
the names registered in :data:`campus_scenario.policies.POLICIES` and
:data:`campus_scenario.perceptions.PERCEPTIONS`, read when a value is checked. The file
reference ``docs/config-reference.md`` is generated from the same declarations
(:mod:`campus_scenario.config_reference`). Units are in the field names; rates are per minute
in the file (as operators think of them) and per second inside the code.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Literal

from campus_core.fields import NON_NEGATIVE, POSITIVE, PROBABILITY, Interval, check_fields, param
from campus_scenario.perceptions import PERCEPTIONS
from campus_scenario.policies import POLICIES
from campus_scenario.writers import DEFAULT_WRITERS, WRITERS
from fusion.config import FusionPerceptionConfig
from fusion.errors import FusionConfigError
from observer.config import ObserverConfig
from observer.detection import Detection
from observer.errors import ObserverInputError
from sumo_net.errors import InputError
from sumo_net.net_reader import NODE_RULES
from sumo_net.network import SHUTTLE_VCLASSES
from sumo_net.shared_paths import MIN_PATH_WIDTH_M, SHUTTLE_DRIVES

#: Longest simulated time a scenario may ask for (s): a week. Longer runs are better split into
#: several seeds; the bound also keeps ``duration_s / step_s`` a sane number of steps.
MAX_DURATION_S = 7 * 24 * 3600.0
#: Seeds are non-negative integers below 2**63 (numpy's SeedSequence takes any non-negative
#: integer; the bound keeps them exact in JSON and in every language that reads summary.json).
MAX_SEED = 2**63 - 1
#: Largest walking group a scenario may configure (persons).
MAX_GROUP_SIZE = 6
MAPS_DIR = Path(str(resources.files("sumo_net") / "maps"))
DEFAULT_SCENARIO = Path(str(resources.files("campus_scenario") / "scenarios" / "default.toml"))


def _fail(where: str, msg: str) -> typing.NoReturn:
    raise InputError(f"{where}: {msg}")


def _expect(key: str, expected: str, got: Any) -> typing.NoReturn:
    """A cross-field rule's failure, worded like :func:`campus_core.check_fields`'s:
    ``"<key>: expected <what>, got <value>"``."""
    raise InputError(f"{key}: expected {expected}, got {got!r}")


#: The paper's simulation section (its parameters are "chosen to match collected real world
#: data": 20 days of an MOD vehicle on the campus, 16,632 pedestrian trajectories).
_SIM = "paper: Sec. V-B, simulation experiments"


@dataclass(frozen=True)
class RouteDemand:
    """Pedestrians on one route: an explicit list of links, or an origin-destination pair.

    Attributes
    ----------
    rate_per_min : float
        Poisson arrival rate of the route (pedestrians per minute).
    links : tuple of str
        Consecutive links ``"A->B"``; empty when ``origin``/``destination`` are given.
    origin, destination : str
        Junction ids; the route is then the minimum-length path (networkx, by length).
    """

    rate_per_min: float = param(unit="1/min", range=POSITIVE,
                                source="setting: the demand the scenario simulates",
                                doc="Poisson arrival rate of the route (persons per minute).")
    links: tuple[str, ...] = param((), unit="", source="setting: the route's links",
                                   doc="Consecutive links 'A->B' (or give origin and "
                                   "destination).")
    origin: str = param("", unit="", source="setting: the route's origin junction",
                        doc="Origin junction id; the route is the minimum-length path.")
    destination: str = param("", unit="", source="setting: the route's destination junction",
                             doc="Destination junction id.")

    def __post_init__(self) -> None:
        check_fields(self, "demand.routes", InputError)
        if bool(self.links) == bool(self.origin or self.destination):
            _expect("demand.routes", "either links = [...] or origin and destination",
                    {"links": list(self.links), "origin": self.origin,
                     "destination": self.destination})
        if not self.links and not (self.origin and self.destination):
            _expect("demand.routes", "origin and destination both given",
                    {"origin": self.origin, "destination": self.destination})


@dataclass(frozen=True)
class ProfilePiece:
    """From ``start_s`` on, every rate is multiplied by ``factor`` (piecewise constant)."""

    start_s: float = param(unit="s", range=NON_NEGATIVE,
                           source="setting: the demand profile the scenario simulates",
                           doc="Start of the piece, from the measurement start.")
    factor: float = param(unit="", range=POSITIVE,
                          source="setting: the demand profile the scenario simulates",
                          doc="Every rate is multiplied by this from start_s on.")

    def __post_init__(self) -> None:
        check_fields(self, "demand.profile", InputError)


@dataclass(frozen=True)
class DemandConfig:
    """Pedestrian demand.

    Attributes
    ----------
    rate_per_min : float
        Uniform rate on every link (each link its own one-link route), used when
        ``routes`` is empty.
    links : tuple of str
        Restrict the uniform demand to these links (empty: all links).
    routes : tuple of RouteDemand
        Route rates; link rates then follow by superposition (paper eq. 2).
    profile : tuple of ProfilePiece
        Time profile multiplying all rates (empty: constant).
    count_table : str
        A table of hourly pedestrian counts that sets the profile instead: a shipped name
        (``"auckland-weekday"``, see :data:`COUNT_TABLES`) or a CSV path (relative to the
        scenario file) with columns ``hour`` and ``count``. Empty: ``profile`` applies.
    count_start_hour : int
        The table hour the measurement starts at (0-23).
    count_hour_s : float
        Simulated seconds per table hour (3600: real time; less compresses the day).
    """

    rate_per_min: float = param(1.62, unit="1/min", range=POSITIVE,
                                source=f"{_SIM}: the nominal 1.62 ped/min, from the 20-day "
                                "averaged rates of the campus links",
                                doc="Uniform rate on every link, used when routes is empty.")
    links: tuple[str, ...] = param((), unit="", source="setting: all links",
                                   doc="Restrict the uniform demand to these links (empty: "
                                   "all).")
    routes: tuple[RouteDemand, ...] = param(
        (), unit="", source="setting: uniform demand (no routes)",
        doc="Route rates [[demand.routes]]; link rates follow by superposition (eq. 2).")
    profile: tuple[ProfilePiece, ...] = param(
        (), unit="", source="setting: constant demand (no profile)",
        doc="Piecewise-constant factors {start_s, factor} on all rates, from start_s = 0.")
    count_table: str = param("", unit="",
                             source="setting: no count table (profile applies)",
                             doc="Hourly counts that set the profile: a shipped name or a "
                             "CSV path (hour, count).")
    count_start_hour: int = param(0, unit="h", range=Interval(0, 23),
                                  source="setting: the table's first hour",
                                  doc="The table hour the measurement starts at.")
    count_hour_s: float = param(3600.0, unit="s", range=POSITIVE,
                                source="setting: real time (3600 s per table hour)",
                                doc="Simulated seconds per table hour (less compresses the "
                                "day).")

    def __post_init__(self) -> None:
        check_fields(self, "demand", InputError)
        starts = [p.start_s for p in self.profile]
        if starts and (starts != sorted(starts) or starts[0] != 0):
            _expect("demand.profile", "pieces in time order that start at start_s = 0 "
                    "(start_s of each piece)", starts)


#: Where the plain world's "nobody ..." defaults come from.
_PLAIN = "assumption: the plain world"


@dataclass(frozen=True)
class WalkerConfig:
    """The walkers: speeds, groups, paths of different pace, stops.

    The defaults give the plain world (everyone alone, one speed distribution everywhere,
    nobody stops); each other field makes it more like a real campus.

    Attributes
    ----------
    speed_mean_mps, speed_sd_mps, speed_min_mps, speed_max_mps : float
        Each walker's speed: a normal distribution truncated to [min, max] (m/s). With paths
        of different pace it is the walker's speed on a path of mean pace; on a path of mean
        pace ``m`` it walks ``m / speed_mean_mps`` times that (clipped to [min, max]).
    group_size_probs : tuple of float
        P(group of 1), P(group of 2), ...: persons arrive in groups whose members depart
        together on one route, side by side, at one pace. The arrival rates still count
        persons (groups arrive at rate / mean group size). Default: everyone alone.
        Field studies report up to 70 % of walkers in groups on commercial streets
        (Moussaid et al. 2010, PLoS ONE 5(4) e10047).
    group_spacing_m : float
        Lateral distance between neighbouring members of a group (m); an assumption (about
        the 0.7-0.8 m between walkers abreast in Moussaid et al. 2010, Fig. 2).
    link_pace_sd_mps : float
        Paths of different pace: each link's mean pace is drawn from N(speed_mean_mps,
        link_pace_sd_mps) truncated to [min, max] (0: every link has the mean pace).
    link_pace_classes_mps : tuple of float
        Paths of different pace by class: each link's mean pace is one of these, drawn
        uniformly (e.g. slow, ordinary and fast paths); over ``link_pace_sd_mps``.
    link_pace_mps : dict of str -> float
        Explicit mean pace of some links (m/s), over the drawn ones.
    stop_prob : float
        Probability that a group (or lone walker) stops once on its route: on a link drawn
        uniformly from its route, at a point drawn uniformly from the middle 60 % of it
        (but not within 5 % of its centre, where the stationary counter stands).
    stop_mean_s : float
        Mean duration of a stop (s); durations are exponential (an assumption: talk, read a
        map, wait for someone).
    cyclist_share : float
        Cyclists on the paths, per walker: on every route cyclists arrive as a Poisson process
        of ``cyclist_share`` times the route's mean walker rate (over the whole run; they do
        not follow a count table's profile), alone, without stops. They are not pedestrians:
        ground truth, the stationary counters (SUMO's E1 loops filtered to the walkers'
        vType) and the oracle leave them out; the fusion perception senses them with LIDAR
        and its cameras mostly reject them (:mod:`fusion.config`). SUMO moves them as fast
        persons on the footpaths (its pedestrian model on shared paths; an assumption).
        Default 0: no cyclists.
    cyclist_speed_mps : (float, float)
        Range of cyclist speeds (m/s): a normal distribution of mean the middle and sd a
        quarter of the range, truncated to it (15-22 km/h by default, urban cycling; an
        assumption, as the tracking scenes use).
    """

    speed_mean_mps: float = param(1.5, unit="m/s", range=POSITIVE,
                                  source=f"{_SIM}: normal fit to 16,632 measured walking "
                                  "speeds",
                                  doc="Mean of the walkers' speed distribution.")
    speed_sd_mps: float = param(0.4, unit="m/s", range=NON_NEGATIVE,
                                source=f"{_SIM}: normal fit to 16,632 measured walking "
                                "speeds",
                                doc="Standard deviation of the walkers' speed distribution.")
    speed_min_mps: float = param(0.75, unit="m/s", range=POSITIVE,
                                 source="assumption: truncation of the paper's normal "
                                 "(mean - 1.875 sd)",
                                 doc="Slowest walker (the normal is truncated here).")
    speed_max_mps: float = param(2.5, unit="m/s", range=POSITIVE,
                                 source="assumption: truncation of the paper's normal "
                                 "(mean + 2.5 sd)",
                                 doc="Fastest walker (the normal is truncated here).")
    group_size_probs: tuple[float, ...] = param(
        (1.0,), unit="", range=PROBABILITY,
        source=f"{_PLAIN}: everyone alone (field studies report up to 70 % of walkers in "
        "groups: Moussaid et al. 2010, PLoS ONE 5(4) e10047)",
        doc=f"P(group of 1), P(group of 2), ... (1 to {MAX_GROUP_SIZE} values summing to 1).")
    group_spacing_m: float = param(0.75, unit="m", range=Interval(0, 2),
                                   source="assumption: about the 0.7-0.8 m between walkers "
                                   "abreast in Moussaid et al. 2010, Fig. 2",
                                   doc="Lateral distance between neighbouring group members.")
    link_pace_sd_mps: float = param(0.0, unit="m/s", range=NON_NEGATIVE,
                                    source=f"{_PLAIN}: every link has the mean pace",
                                    doc="Sd of each link's mean pace, drawn around "
                                    "speed_mean_mps.")
    link_pace_classes_mps: tuple[float, ...] = param(
        (), unit="m/s", range=POSITIVE, source=f"{_PLAIN}: no pace classes",
        doc="Each link's mean pace drawn uniformly from these (within the speed bounds).")
    link_pace_mps: dict[str, float] = param(
        unit="m/s", range=POSITIVE, source=f"{_PLAIN}: no link has its own pace",
        default_factory=dict,
        doc="Explicit mean pace of some links (link -> pace, within the speed bounds).")
    stop_prob: float = param(0.0, unit="", range=PROBABILITY,
                             source=f"{_PLAIN}: nobody stops",
                             doc="Probability that a group stops once on its route.")
    stop_mean_s: float = param(30.0, unit="s", range=NON_NEGATIVE,
                               source="assumption: exponential stops (talk, read a map, wait "
                               "for someone)",
                               doc="Mean duration of a stop.")
    cyclist_share: float = param(0.0, unit="1/walker", range=PROBABILITY,
                                 source=f"{_PLAIN}: no cyclists",
                                 doc="Cyclists per walker on every route (Poisson, alone, "
                                 "no stops).")
    cyclist_speed_mps: tuple[float, float] = param(
        (4.0, 6.0), unit="m/s", range=POSITIVE,
        source="assumption: 15-22 km/h urban cycling, as the tracking scenes use",
        doc="[lo, hi] of the cyclists' truncated-normal speeds.")

    def __post_init__(self) -> None:
        check_fields(self, "walkers", InputError)
        cs = self.cyclist_speed_mps
        if not cs[0] < cs[1]:
            _expect("walkers.cyclist_speed_mps", "[lo, hi] m/s with 0 < lo < hi", cs)
        object.__setattr__(self, "cyclist_speed_mps", (float(cs[0]), float(cs[1])))
        if not self.speed_min_mps < self.speed_mean_mps < self.speed_max_mps:
            _expect("walkers.speed_mean_mps",
                    "speed_min_mps < speed_mean_mps < speed_max_mps (m/s)",
                    (self.speed_min_mps, self.speed_mean_mps, self.speed_max_mps))
        p = self.group_size_probs
        if not 1 <= len(p) <= MAX_GROUP_SIZE:
            _expect("walkers.group_size_probs", f"1 to {MAX_GROUP_SIZE} probabilities",
                    list(p))
        if abs(sum(p) - 1.0) > 1e-6:
            _fail("walkers.group_size_probs", f"expected probabilities that sum to 1, got "
                  f"{list(p)} (sum {sum(p):.6g})")
        for v in self.link_pace_classes_mps:
            if not self.speed_min_mps <= v <= self.speed_max_mps:
                _fail("walkers.link_pace_classes_mps", f"expected paces in "
                      f"[{self.speed_min_mps}, {self.speed_max_mps}] m/s, got {v}")
        for k, v in self.link_pace_mps.items():
            if not self.speed_min_mps <= v <= self.speed_max_mps:
                _fail("walkers.link_pace_mps", f"{k!r}: expected a pace in "
                      f"[{self.speed_min_mps}, {self.speed_max_mps}] m/s, got {v!r}")

    @property
    def mean_group_size(self) -> float:
        """Expected persons per group."""
        return sum((k + 1) * p for k, p in enumerate(self.group_size_probs))

    @property
    def realistic(self) -> bool:
        """Whether any field departs from the plain world (then walkers are drawn one by one
        in Python rather than by SUMO's personFlows)."""
        return (len(self.group_size_probs) > 1 or self.link_pace_sd_mps > 0
                or bool(self.link_pace_classes_mps) or bool(self.link_pace_mps)
                or self.stop_prob > 0)


@dataclass(frozen=True)
class ShuttleConfig:
    """The GEM shuttles.

    Attributes
    ----------
    count : int
        Number of shuttles.
    speed_mps : float
        Constant driving speed (SUMO keeps it safe around persons on crossings).
    policy : str
        Which drivable link to take at the end of each link: a name registered in
        :data:`campus_scenario.policies.POLICIES`; built-ins: the paper's ``least_visited``,
        or ``width_gain``, active sensing (:mod:`campus_scenario.active_sensing`: the largest
        expected reduction of interval width per second of driving, from exposure only).
    lookahead_links : int
        ``width_gain``: how many links ahead it plans (>= 1).
    start_links : tuple of str
        Drive link each shuttle starts on (default: drawn from the drive links).
    length_m : float
        Vehicle length (m).
    vclass : str
        SUMO vehicle class it drives as: ``"auto"`` (the class of
        :data:`sumo_net.network.SHUTTLE_VCLASSES` that drives the largest strongly connected
        part of the map, recorded in summary.json) or one of them.
    drive : {"roads", "paths"}
        ``"roads"``: the lanes the map opens to ``vclass``; ``"paths"``: also the walkable paths
        at least ``min_path_width_m`` wide, shared with the walkers (the map is rebuilt with
        those permissions when the run loads it; the user's file is not changed).
    min_path_width_m : float
        ``drive = "paths"``: narrowest pedestrian lane the shuttle may drive (m).
    """

    count: int = param(1, unit="", range=Interval(1, None),
                       source=f"{_SIM}: one vehicle",
                       doc="Number of shuttles.")
    speed_mps: float = param(3.5, unit="m/s", range=Interval(0, 15, "right"),
                             source=f"{_SIM}: a constant 3.5 m/s, as driven on the campus",
                             doc="Constant driving speed.")
    policy: str = param("least_visited", unit="", choices=POLICIES,
                        source=f"{_SIM}: the connecting link visited least so far",
                        doc="Which drivable link to take at the end of each link.")
    start_links: tuple[str, ...] = param((), unit="",
                                         source="setting: drawn from the drive links",
                                         doc="Drive link each shuttle starts on (one per "
                                         "shuttle).")
    length_m: float = param(3.0, unit="m", range=POSITIVE,
                            source="assumption: about a GEM shuttle's length",
                            doc="Vehicle length.")
    lookahead_links: int = param(3, unit="", range=Interval(1, 8),
                                 source="assumption: three links ahead",
                                 doc="width_gain: how many links ahead it plans.")
    vclass: str = param("auto", unit="", choices=("auto", *SHUTTLE_VCLASSES),
                        source="setting: the class that drives the largest strongly connected "
                        "part of the map",
                        doc="SUMO vehicle class of the shuttle (auto: chosen per map).")
    drive: str = param("roads", unit="", choices=SHUTTLE_DRIVES,
                       source="setting: the roads the map opens to the shuttle",
                       doc="roads: lanes open to the shuttle; paths: also walkable paths "
                       "shared with walkers.")
    min_path_width_m: float = param(
        MIN_PATH_WIDTH_M, unit="m", range=POSITIVE,
        source="assumption: a GEM's 1.40 m width plus 0.25 m clearance each side",
        doc="drive = paths: narrowest pedestrian lane the shuttle drives.")

    def __post_init__(self) -> None:
        check_fields(self, "shuttle", InputError)
        if self.start_links and len(self.start_links) != self.count:
            _fail("shuttle.start_links", f"expected one link per shuttle (count = "
                  f"{self.count}), got {len(self.start_links)}")


@dataclass(frozen=True)
class PerceptionConfig:
    """How tracks are made: a perception model registered in
    :data:`campus_scenario.perceptions.PERCEPTIONS`; built-ins ``oracle`` (true persons in the
    sensing region) and ``fusion`` (LIDAR + cameras).

    Attributes
    ----------
    mode : str
        The perception model's name.
    candidate_margin_m : float
        The oracle's context subscription reaches this far beyond the sensing range (m).
    oracle_identity : {"person", "tracker"}
        The oracle's track ids: ``person`` (one per walker for the whole run, shared by the
        fleet: what SUMO knows) or ``tracker`` (per shuttle, and new after the walker was out
        of view for more than ``oracle_track_gap_s``: what a tracker could know).
    oracle_track_gap_s : float
        ``tracker``: the longest gap (s) a walker keeps its id across; an assumption of a
        tracker that re-identifies a walker across short occlusions only.
    clutter_per_100m : float
        Fusion: unmapped objects (trees, poles, benches, bicycles) per 100 m of path.
    clutter_offset_m : (float, float)
        Fusion: their lateral distance from the path centre line (m): beyond the sidewalks.
    fusion : fusion.config.FusionPerceptionConfig
        Fusion: the LIDAR + camera pipeline's sections (``[perception.fusion.lidar]``,
        ``.camera``, ``.localization``, ``.static_map``, ``.dynamic_means``,
        ``.association``) and ``noise``, ``batch_s``.
    detection : observer.detection.Detection or None
        Fusion: detection calibration of this perception, ``"HITS/TOTAL"`` (e.g. ``"196/217"``,
        what a fusion run writes to ``detection.txt``), ``[HITS, TOTAL]``,
        ``{hits = .., total = ..}``, or binned by stretch length as the inline table
        ``{min_length_m = [..], hits = [..], total = [..]}`` (the columns of a fusion run's
        ``detection.csv``). The moving observer's rates are divided by the detection
        probability and their intervals widened for its uncertainty (:mod:`observer.detection`);
        estimates.csv keeps the uncorrected ones beside them. Not applied under oracle
        perception. Default None: no correction.
    """

    mode: str = param("oracle", unit="", choices=PERCEPTIONS,
                      source="setting: the oracle (true persons in the sensing region)",
                      doc="The perception model that makes the tracks.")
    candidate_margin_m: float = param(5.0, unit="m", range=NON_NEGATIVE,
                                      source="setting: cost only (any margin >= 0 gives the "
                                      "same oracle tracks)",
                                      doc="How far beyond the sensing range the persons-near "
                                      "subscription reaches.")
    oracle_identity: str = param("person", unit="", choices=("person", "tracker"),
                                 source="setting: one id per walker (what SUMO knows)",
                                 doc="The oracle's track ids: per walker, or per shuttle "
                                 "with gaps (a tracker).")
    oracle_track_gap_s: float = param(1.0, unit="s", range=POSITIVE,
                                      source="assumption: a tracker that re-identifies a "
                                      "walker across short occlusions only",
                                      doc="tracker: the longest gap a walker keeps its id "
                                      "across.")
    clutter_per_100m: float = param(4.0, unit="1/(100 m)", range=NON_NEGATIVE,
                                    source="assumption: trees, poles, benches and bicycles "
                                    "beside campus paths",
                                    doc="Fusion: unmapped objects per 100 m of path.")
    clutter_offset_m: tuple[float, float] = param(
        (5.8, 9.0), unit="m", range=NON_NEGATIVE,
        source="assumption: beyond the sidewalks",
        doc="Fusion: [near, far] lateral distance of the clutter from the path centre line.")
    fusion: FusionPerceptionConfig = field(default_factory=FusionPerceptionConfig)
    detection: Detection | None = param(
        None, unit="", source="setting: no correction (a fusion run's detection.txt or "
        "detection.csv gives one)",
        doc="Fusion: detection calibration, 'HITS/TOTAL' or binned by stretch length.")

    def __post_init__(self) -> None:
        if self.detection is not None:
            try:
                det = Detection.parse(self.detection, "perception.detection", files=False)
            except ObserverInputError as exc:
                raise InputError(str(exc)) from None
            object.__setattr__(self, "detection", det)
        check_fields(self, "perception", InputError)


@dataclass(frozen=True)
class OutputConfig:
    """What a run writes: its output writers (:mod:`campus_scenario.writers`)."""

    figures: bool = param(True, unit="", source="setting: figures are drawn by default",
                          doc="Draw rates.png and map.png (false: the figures writer is left "
                          "out).")
    sumo_config: bool = param(True, unit="", source="setting: the replay is written by default",
                              doc="Add the shuttles as they drove to sumo/ so that its "
                              "scenario.sumocfg replays the run (false: the sumo writer is "
                              "left out).")
    writers: tuple[str, ...] = param(DEFAULT_WRITERS, unit="", choices=WRITERS,
                                     source="setting: every file campus-mod run writes",
                                     doc="Output writers, in the order they write (names of "
                                     "campus_scenario.writers.WRITERS, 'summary' last; add "
                                     "'parquet' for the tables as Parquet).")

    def __post_init__(self) -> None:
        if isinstance(self.writers, list):  # frozen: the TOML array as a tuple
            object.__setattr__(self, "writers", tuple(self.writers))
        check_fields(self, "output", InputError)
        twice = sorted({w for w in self.writers if self.writers.count(w) > 1})
        if twice:
            _fail("output", f"writers: each writer at most once, got {', '.join(twice)} twice")

    def selected(self) -> tuple[str, ...]:
        """The writers a run uses: :attr:`writers` without those that :attr:`figures` and
        :attr:`sumo_config` turn off."""
        off = {"figures"} if not self.figures else set()
        if not self.sumo_config:
            off.add("sumo")
        return tuple(w for w in self.writers if w not in off)


#: SUMO's pedestrian models a scenario may use (``--pedestrian.model``).
PEDESTRIAN_MODELS = ("striping", "nonInteracting")


@dataclass(frozen=True)
class SumoConfig:
    """How SUMO simulates the walkers.

    Attributes
    ----------
    pedestrian_model : {"striping", "nonInteracting"}
        SUMO's pedestrian model. ``striping`` (the default) walks persons in lateral stripes
        of a lane: they keep their lateral position, overtake, queue, and wait for the
        shuttle at crossings; SUMO's E1 loops count them. ``nonInteracting`` moves every
        walker along its route at its own speed, through everyone else and along the lane's
        centre, at about a tenth of SUMO's cost (measured, ``docs/pedestrian-models.md``);
        its E1 loops count no persons, so the stationary counters come from the counting
        rule on the walkers' positions (:mod:`campus_scenario.counters`). What changes is
        listed in ``docs/pedestrian-models.md``.
    """

    pedestrian_model: str = param(
        "striping", unit="", choices=PEDESTRIAN_MODELS,
        source="measured: striping is what SUMO's E1 loops count persons under; "
        "nonInteracting is ~10x cheaper (docs/pedestrian-models.md)",
        doc="SUMO's pedestrian model: striping (interacting walkers, E1 counters) or "
        "nonInteracting (walkers pass through each other; counters from the truth rule).")

    def __post_init__(self) -> None:
        check_fields(self, "sumo", InputError)

    @property
    def interacting(self) -> bool:
        """Walkers interact (queue, overtake, keep lateral positions, yield at crossings)."""
        return self.pedestrian_model == "striping"


@dataclass(frozen=True)
class ScenarioConfig:
    """A whole scenario.

    Attributes
    ----------
    name : str
    map : str
        A shipped map name (``"campus"``) or a path to a ``.net.xml`` or ``.net.xml.gz``
        (relative paths are relative to the TOML file). In the TOML either ``map = "..."`` or
        a ``[map]`` table with ``source`` and ``node_rule``.
    node_rule : {"auto", "junctions", "decisions"}
        Which junctions are the network's nodes (:mod:`sumo_net.net_reader`); TOML
        ``map.node_rule`` (or ``node_rule``). ``"auto"``: ``"decisions"`` on OpenStreetMap
        imports and on maps with pedestrian lanes shorter than 1 m (too short for a counter
        to count every walker), ``"junctions"`` otherwise.
    duration_s, step_s : float
        Measured time and SUMO step (s).
    warmup_s : float
        Simulated time before the measurement starts (s): walkers fill the links to their
        steady state, then the shuttles start and counters and ground truth count. A multiple
        of 60 s (the counters' period).
    seed : int
        Root seed of the run's numpy Generator (SUMO's seed is drawn from it).
    """

    name: str = param("campus", unit="", source="setting: the shipped campus",
                      doc="The scenario's name (summary.json, reports).")
    map: str = param("campus", unit="", source="setting: the shipped campus map",
                     doc="A shipped map name or a .net.xml[.gz] path (relative to the TOML "
                     "file); TOML map = \"...\" or map.source.")
    duration_s: float = param(3600.0, unit="s", range=Interval(0, MAX_DURATION_S, "right"),
                              source=f"{_SIM}: 1 hour of driving",
                              doc="Measured (simulated) time, at most a week.")
    step_s: float = param(0.1, unit="s", range=Interval(0, 1, "right"),
                          source="setting: SUMO's step (a walker moves about 0.15 m in 0.1 s)",
                          doc="SUMO's simulation step.")
    seed: int = param(1, unit="", range=Interval(0, MAX_SEED),
                      source="setting: the run's root seed",
                      doc="Root seed of the run's numpy Generator (SUMO's seed is drawn from "
                      "it).")
    warmup_s: float = param(300.0, unit="s", range=NON_NEGATIVE,
                            source="assumption: 5 min fill the links to their steady state",
                            doc="Simulated time before the measurement starts (a multiple of "
                            "60 s).")
    node_rule: str = param("auto", unit="", choices=("auto", *NODE_RULES),
                           source="setting: decisions on OSM imports and maps with lanes "
                           "under 1 m, else junctions",
                           doc="Which junctions are nodes (TOML map.node_rule).")
    demand: DemandConfig = field(default_factory=DemandConfig)
    walkers: WalkerConfig = field(default_factory=WalkerConfig)
    shuttle: ShuttleConfig = field(default_factory=ShuttleConfig)
    observer: ObserverConfig = field(default_factory=ObserverConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    output: OutputConfig = field(default_factory=OutputConfig)
    sumo: SumoConfig = field(default_factory=SumoConfig)

    def __post_init__(self) -> None:
        check_fields(self, "scenario", InputError)
        if self.warmup_s % 60 != 0:
            _fail("scenario.warmup_s", f"expected a multiple of 60 s (the counters' period), "
                  f"got {self.warmup_s!r}")
        if (self.perception.mode == "fusion" and not self.sumo.interacting
                and any(p > 0 for p in self.walkers.group_size_probs[1:])):
            # every group would be one point (the model puts walkers on the lane's centre
            # line): the LIDAR would see one walker per group, by construction
            _fail("sumo.pedestrian_model", "expected 'striping' with fusion perception of "
                  "walking groups (under 'nonInteracting' the members of a group walk on one "
                  "point, so the LIDAR sees one walker per group); use oracle perception or "
                  "the striping model")

    def map_path(self, base: Path | None = None) -> Path:
        """Path of the network file this scenario uses."""
        if self.map.endswith((".xml", ".xml.gz")):
            p = Path(self.map)
            return p if p.is_absolute() or base is None else base / p
        return MAPS_DIR / self.map / f"{self.map}.net.xml"

    def to_dict(self) -> dict[str, Any]:
        """Plain-data form (for summary.json)."""
        return dataclasses.asdict(self)


# -- generic loader ---------------------------------------------------------------------------
def _convert(tp: Any, value: Any, where: str) -> Any:
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            _fail(where, f"expected a table, got {type(value).__name__}")
        return from_mapping(tp, value, where)
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(value, list | tuple):
            _fail(where, f"expected an array, got {type(value).__name__}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(args[0], v, f"{where}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            _fail(where, f"expected {len(args)} values, got {len(value)}")
        return tuple(_convert(a, v, where) for a, v in zip(args, value, strict=True))
    if origin is Literal:
        allowed = typing.get_args(tp)
        if value not in allowed:
            _fail(where, f"expected one of {list(allowed)}, got {value!r}")
        return value
    if origin in (typing.Union, types.UnionType):
        return value
    if origin is dict:
        kt, vt = typing.get_args(tp)
        if not isinstance(value, dict):
            _fail(where, f"expected a table, got {type(value).__name__}")
        return {_convert(kt, k, where): _convert(vt, v, f"{where}.{k}") for k, v in value.items()}
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            _fail(where, f"expected a number, got {value!r}")
        if not math.isfinite(value):
            _fail(where, f"expected a finite number, got {value!r}")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            _fail(where, f"expected an integer, got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            _fail(where, f"expected true or false, got {value!r}")
        return value
    if tp is str:
        if not isinstance(value, str):
            _fail(where, f"expected a string, got {value!r}")
        return value
    return value


def from_mapping(cls: type, data: dict[str, Any], where: str = "") -> Any:
    """Build a (nested) frozen dataclass from a mapping, rejecting unknown keys.

    Parameters
    ----------
    cls : dataclass type
    data : dict
        TOML table.
    where : str
        Location for messages, e.g. ``"scenario.toml [demand]"``.
    """
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    for key in data:
        if key not in names:
            _fail(f"[{where}]" if where else "top level",
                  f"unknown key {key!r}; allowed: {', '.join(names)}")
    kwargs = {k: _convert(hints[k], v, f"{where}.{k}" if where else k) for k, v in data.items()}
    return cls(**kwargs)


#: Keys of the TOML ``[map]`` table.
MAP_TABLE_KEYS = ("source", "node_rule")


def _map_table(flat: dict[str, Any]) -> dict[str, Any]:
    """``[map] source = ..., node_rule = ...`` -> the scenario's ``map`` and ``node_rule``."""
    table = flat.get("map")
    if not isinstance(table, dict):
        return flat
    for key in table:
        if key not in MAP_TABLE_KEYS:
            _fail("[map]", f"unknown key {key!r}; allowed: {', '.join(MAP_TABLE_KEYS)}")
    if "node_rule" in table and "node_rule" in flat:
        _fail("map.node_rule", "given twice (also as node_rule); keep one")
    out = {k: v for k, v in flat.items() if k != "map"}
    if "source" in table:
        out["map"] = table["source"]
    if "node_rule" in table:
        out["node_rule"] = table["node_rule"]
    return out


def load_scenario(path: str | Path | None = None) -> tuple[ScenarioConfig, Path]:
    """Read a scenario TOML (default: the shipped campus study).

    Returns
    -------
    config : ScenarioConfig
    base : Path
        Directory that relative paths in the file refer to.
    """
    p = Path(path) if path is not None else DEFAULT_SCENARIO
    if not p.is_file():
        raise InputError(f"{p}: no such file (expected a scenario .toml)")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise InputError(f"{p}: not a text file (expected UTF-8 TOML; byte {exc.start} "
                         "cannot be decoded)") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{p}: not valid TOML ({exc})") from None
    except OSError as exc:
        raise InputError(f"{p}: cannot be read ({exc.strerror})") from None
    flat = dict(data.pop("scenario", {}))
    for k, v in data.items():
        flat[k] = v
    try:
        flat = _map_table(flat)
        cfg = from_mapping(ScenarioConfig, flat)
    except (InputError, ObserverInputError, FusionConfigError) as exc:
        raise InputError(f"{p}: {exc}") from None
    table = cfg.demand.count_table
    if table.endswith(".csv") and not Path(table).is_absolute():
        # a count table's path is relative to the scenario file, like the map's
        cfg = replace(cfg, demand=replace(cfg.demand, count_table=str(p.parent / table)))
    return cfg, p.parent


def replace(cfg: Any, **changes: Any) -> Any:
    """``dataclasses.replace`` that re-runs validation and keeps InputError messages."""
    return dataclasses.replace(cfg, **changes)
