"""Typed scenario configuration: frozen dataclasses loaded from TOML.

One loader (:func:`from_mapping`) turns nested TOML tables into nested frozen dataclasses;
an unknown key is an error that names the key and the allowed ones, and each dataclass checks
its own values in ``__post_init__``. Units are in the field names; rates are per minute in the
file (as operators think of them) and per second inside the code.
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

from campus_core.fields import check_fields, param
from campus_scenario.writers import DEFAULT_WRITERS, WRITERS
from fusion.config import FusionPerceptionConfig
from fusion.errors import FusionConfigError
from observer.config import ObserverConfig
from observer.detection import Detection
from observer.errors import ObserverInputError
from sumo_net.errors import InputError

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

    rate_per_min: float
    links: tuple[str, ...] = ()
    origin: str = ""
    destination: str = ""

    def __post_init__(self) -> None:
        if not self.rate_per_min > 0:
            _fail("demand.routes", f"rate_per_min must be > 0, got {self.rate_per_min}")
        if bool(self.links) == bool(self.origin or self.destination):
            _fail("demand.routes", "give either links = [...] or origin and destination")
        if not self.links and not (self.origin and self.destination):
            _fail("demand.routes", "origin and destination must both be given")


@dataclass(frozen=True)
class ProfilePiece:
    """From ``start_s`` on, every rate is multiplied by ``factor`` (piecewise constant)."""

    start_s: float
    factor: float

    def __post_init__(self) -> None:
        if self.start_s < 0:
            _fail("demand.profile", f"start_s must be >= 0, got {self.start_s}")
        if not self.factor > 0:
            _fail("demand.profile", f"factor must be > 0, got {self.factor}")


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

    rate_per_min: float = 1.62
    links: tuple[str, ...] = ()
    routes: tuple[RouteDemand, ...] = ()
    profile: tuple[ProfilePiece, ...] = ()
    count_table: str = ""
    count_start_hour: int = 0
    count_hour_s: float = 3600.0

    def __post_init__(self) -> None:
        if not self.rate_per_min > 0:
            _fail("demand", f"rate_per_min must be > 0, got {self.rate_per_min}")
        if not 0 <= self.count_start_hour <= 23:
            _fail("demand", f"count_start_hour must be in 0..23, got {self.count_start_hour}")
        if not self.count_hour_s > 0:
            _fail("demand", f"count_hour_s must be > 0, got {self.count_hour_s}")
        starts = [p.start_s for p in self.profile]
        if starts and (starts != sorted(starts) or starts[0] != 0):
            _fail("demand.profile", "pieces must start at start_s = 0 and be in time order")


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

    speed_mean_mps: float = 1.5
    speed_sd_mps: float = 0.4
    speed_min_mps: float = 0.75
    speed_max_mps: float = 2.5
    group_size_probs: tuple[float, ...] = (1.0,)
    group_spacing_m: float = 0.75
    link_pace_sd_mps: float = 0.0
    link_pace_classes_mps: tuple[float, ...] = ()
    link_pace_mps: dict[str, float] = field(default_factory=dict)
    stop_prob: float = 0.0
    stop_mean_s: float = 30.0
    cyclist_share: float = 0.0
    cyclist_speed_mps: tuple[float, float] = (4.0, 6.0)

    def __post_init__(self) -> None:
        if isinstance(self.cyclist_share, bool) or not isinstance(
                self.cyclist_share, int | float) or not 0 <= self.cyclist_share <= 1:
            _fail("walkers", f"cyclist_share must be in [0, 1] cyclists per walker, got "
                  f"{self.cyclist_share!r}")
        cs = self.cyclist_speed_mps
        if not (isinstance(cs, tuple | list) and len(cs) == 2
                and all(isinstance(v, int | float) and not isinstance(v, bool) for v in cs)
                and 0 < cs[0] < cs[1]):
            _fail("walkers", f"cyclist_speed_mps must be [lo, hi] m/s with 0 < lo < hi, got "
                  f"{cs!r}")
        object.__setattr__(self, "cyclist_speed_mps", (float(cs[0]), float(cs[1])))
        if not 0 < self.speed_min_mps < self.speed_mean_mps < self.speed_max_mps:
            _fail("walkers", "need 0 < speed_min_mps < speed_mean_mps < speed_max_mps")
        if not self.speed_sd_mps >= 0:
            _fail("walkers", f"speed_sd_mps must be >= 0, got {self.speed_sd_mps}")
        p = self.group_size_probs
        if not 1 <= len(p) <= MAX_GROUP_SIZE or any(not 0 <= x <= 1 for x in p):
            _fail("walkers", f"group_size_probs must be 1 to {MAX_GROUP_SIZE} probabilities "
                  f"in [0, 1], got {list(p)}")
        if abs(sum(p) - 1.0) > 1e-6:
            _fail("walkers", f"group_size_probs must sum to 1, got {list(p)} "
                  f"(sum {sum(p):.6g})")
        if not 0 <= self.group_spacing_m <= 2:
            _fail("walkers", f"group_spacing_m must be in [0, 2] m, got {self.group_spacing_m}")
        if not self.link_pace_sd_mps >= 0:
            _fail("walkers", f"link_pace_sd_mps must be >= 0, got {self.link_pace_sd_mps}")
        for v in self.link_pace_classes_mps:
            if not self.speed_min_mps <= v <= self.speed_max_mps:
                _fail("walkers", f"link_pace_classes_mps: expected paces in "
                      f"[{self.speed_min_mps}, {self.speed_max_mps}] m/s, got {v}")
        for k, v in self.link_pace_mps.items():
            if isinstance(v, bool) or not isinstance(v, int | float) or not (
                    self.speed_min_mps <= v <= self.speed_max_mps):
                _fail("walkers.link_pace_mps", f"{k!r}: expected a pace in "
                      f"[{self.speed_min_mps}, {self.speed_max_mps}] m/s, got {v!r}")
        if not 0 <= self.stop_prob <= 1:
            _fail("walkers", f"stop_prob must be in [0, 1], got {self.stop_prob}")
        if not self.stop_mean_s >= 0:
            _fail("walkers", f"stop_mean_s must be >= 0 s, got {self.stop_mean_s}")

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
    policy : {"least_visited", "width_gain"}
        Which drivable link to take at the end of each link: the paper's least-visited, or
        active sensing (:mod:`campus_scenario.active_sensing`: the largest expected
        reduction of interval width per second of driving, from exposure only).
    lookahead_links : int
        ``width_gain``: how many links ahead it plans (>= 1).
    start_links : tuple of str
        Drive link each shuttle starts on (default: drawn from the drive links).
    length_m : float
        Vehicle length (m).
    """

    count: int = 1
    speed_mps: float = 3.5
    policy: Literal["least_visited", "width_gain"] = "least_visited"
    start_links: tuple[str, ...] = ()
    length_m: float = 3.0
    lookahead_links: int = 3

    def __post_init__(self) -> None:
        if self.count < 1:
            _fail("shuttle", f"count must be >= 1, got {self.count}")
        if not 0 < self.speed_mps <= 15:
            _fail("shuttle", f"speed_mps must be in (0, 15], got {self.speed_mps}")
        if self.policy not in ("least_visited", "width_gain"):
            _fail("shuttle", "policy must be one of ['least_visited', 'width_gain'], got "
                  f"{self.policy!r}")
        if isinstance(self.lookahead_links, bool) or not isinstance(self.lookahead_links, int) \
                or not 1 <= self.lookahead_links <= 8:
            _fail("shuttle", f"lookahead_links must be an integer in 1..8, got "
                  f"{self.lookahead_links!r}")
        if self.start_links and len(self.start_links) != self.count:
            _fail("shuttle", f"start_links has {len(self.start_links)} entries for "
                  f"count = {self.count}")


@dataclass(frozen=True)
class PerceptionConfig:
    """How tracks are made: ``oracle`` (true persons in the sensing region) or ``fusion``.

    Attributes
    ----------
    mode : {"oracle", "fusion"}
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

    mode: Literal["oracle", "fusion"] = "oracle"
    candidate_margin_m: float = 5.0
    oracle_identity: Literal["person", "tracker"] = "person"
    oracle_track_gap_s: float = 1.0
    clutter_per_100m: float = 4.0
    clutter_offset_m: tuple[float, float] = (5.8, 9.0)
    fusion: FusionPerceptionConfig = field(default_factory=FusionPerceptionConfig)
    detection: Detection | None = None

    def __post_init__(self) -> None:
        if self.detection is not None:
            try:
                det = Detection.parse(self.detection, "perception.detection", files=False)
            except ObserverInputError as exc:
                raise InputError(str(exc)) from None
            object.__setattr__(self, "detection", det)
        if self.mode not in ("oracle", "fusion"):
            _fail("perception", f"mode must be 'oracle' or 'fusion', got {self.mode!r}")
        if not self.oracle_track_gap_s > 0:
            _fail("perception", f"oracle_track_gap_s must be > 0 s, got "
                  f"{self.oracle_track_gap_s}")
        if self.clutter_per_100m < 0:
            _fail("perception", f"clutter_per_100m must be >= 0, got {self.clutter_per_100m}")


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


@dataclass(frozen=True)
class ScenarioConfig:
    """A whole scenario.

    Attributes
    ----------
    name : str
    map : str
        A shipped map name (``"campus"``) or a path to a ``.net.xml`` (relative paths are
        relative to the TOML file).
    duration_s, step_s : float
        Measured time and SUMO step (s).
    warmup_s : float
        Simulated time before the measurement starts (s): walkers fill the links to their
        steady state, then the shuttles start and counters and ground truth count. A multiple
        of 60 s (the counters' period).
    seed : int
        Root seed of the run's numpy Generator (SUMO's seed is drawn from it).
    """

    name: str = "campus"
    map: str = "campus"
    duration_s: float = 3600.0
    step_s: float = 0.1
    seed: int = 1
    warmup_s: float = 300.0
    demand: DemandConfig = field(default_factory=DemandConfig)
    walkers: WalkerConfig = field(default_factory=WalkerConfig)
    shuttle: ShuttleConfig = field(default_factory=ShuttleConfig)
    observer: ObserverConfig = field(default_factory=ObserverConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    output: OutputConfig = field(default_factory=OutputConfig)

    def __post_init__(self) -> None:
        if not 0 < self.duration_s <= MAX_DURATION_S:
            _fail("scenario", f"duration_s must be in (0, {MAX_DURATION_S:.0f}] s (a week), "
                  f"got {self.duration_s}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) \
                or not 0 <= self.seed <= MAX_SEED:
            _fail("scenario", f"seed must be an integer in [0, 2**63 - 1], got {self.seed!r}")
        if not 0 < self.step_s <= 1:
            _fail("scenario", f"step_s must be in (0, 1], got {self.step_s}")
        if self.warmup_s < 0 or self.warmup_s % 60 != 0:
            _fail("scenario", f"warmup_s must be a multiple of 60 s, >= 0, got {self.warmup_s}")

    def map_path(self, base: Path | None = None) -> Path:
        """Path of the network file this scenario uses."""
        if self.map.endswith(".xml"):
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
