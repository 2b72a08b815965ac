"""Typed scenario configuration: frozen dataclasses loaded from TOML.

One loader (:func:`from_mapping`) turns nested TOML tables into nested frozen dataclasses;
an unknown key is an error that names the key and the allowed ones, and each dataclass checks
its own values in ``__post_init__``. Units are in the field names; rates are per minute in the
file (as operators think of them) and per second inside the code.
"""

from __future__ import annotations

import dataclasses
import tomllib
import types
import typing
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Literal

from observer.config import ObserverConfig
from sumo_net.errors import InputError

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
    """

    rate_per_min: float = 1.62
    links: tuple[str, ...] = ()
    routes: tuple[RouteDemand, ...] = ()
    profile: tuple[ProfilePiece, ...] = ()

    def __post_init__(self) -> None:
        if not self.rate_per_min > 0:
            _fail("demand", f"rate_per_min must be > 0, got {self.rate_per_min}")
        starts = [p.start_s for p in self.profile]
        if starts and (starts != sorted(starts) or starts[0] != 0):
            _fail("demand.profile", "pieces must start at start_s = 0 and be in time order")


@dataclass(frozen=True)
class WalkerConfig:
    """Walking speeds: a normal distribution truncated to [min, max] (m/s)."""

    speed_mean_mps: float = 1.5
    speed_sd_mps: float = 0.4
    speed_min_mps: float = 0.75
    speed_max_mps: float = 2.5

    def __post_init__(self) -> None:
        if not 0 < self.speed_min_mps < self.speed_mean_mps < self.speed_max_mps:
            _fail("walkers", "need 0 < speed_min_mps < speed_mean_mps < speed_max_mps")
        if not self.speed_sd_mps >= 0:
            _fail("walkers", f"speed_sd_mps must be >= 0, got {self.speed_sd_mps}")


@dataclass(frozen=True)
class ShuttleConfig:
    """The GEM shuttles.

    Attributes
    ----------
    count : int
        Number of shuttles.
    speed_mps : float
        Constant driving speed (SUMO keeps it safe around persons on crossings).
    policy : {"least_visited"}
        Which drivable link to take at the end of each link.
    start_links : tuple of str
        Link each shuttle starts on (default: spread over the drivable links).
    length_m : float
        Vehicle length (m).
    """

    count: int = 1
    speed_mps: float = 3.5
    policy: Literal["least_visited"] = "least_visited"
    start_links: tuple[str, ...] = ()
    length_m: float = 3.0

    def __post_init__(self) -> None:
        if self.count < 1:
            _fail("shuttle", f"count must be >= 1, got {self.count}")
        if not 0 < self.speed_mps <= 15:
            _fail("shuttle", f"speed_mps must be in (0, 15], got {self.speed_mps}")
        if self.policy not in ("least_visited",):
            _fail("shuttle", f"policy must be one of ['least_visited'], got {self.policy!r}")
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
    clutter_per_100m : float
        Fusion: unmapped objects (trees, poles, benches, bicycles) per 100 m of path.
    clutter_offset_m : (float, float)
        Fusion: their lateral distance from the path centre line (m): beyond the sidewalks.
    fusion : dict
        Fusion: the ``fusion`` package's config table (lidar, camera, localization,
        static_map, dynamic_means, fusion, noise, batch_s); checked by that package.
    """

    mode: Literal["oracle", "fusion"] = "oracle"
    candidate_margin_m: float = 5.0
    clutter_per_100m: float = 4.0
    clutter_offset_m: tuple[float, float] = (5.8, 9.0)
    fusion: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.mode not in ("oracle", "fusion"):
            _fail("perception", f"mode must be 'oracle' or 'fusion', got {self.mode!r}")
        if self.clutter_per_100m < 0:
            _fail("perception", f"clutter_per_100m must be >= 0, got {self.clutter_per_100m}")
        if self.mode == "fusion":
            from fusion.config import fusion_config_from_mapping
            from fusion.errors import FusionConfigError

            try:
                fusion_config_from_mapping(dict(self.fusion))
            except FusionConfigError as exc:
                _fail("perception.fusion", str(exc))


@dataclass(frozen=True)
class OutputConfig:
    """What a run writes besides estimates.csv."""

    figures: bool = True
    sumo_config: bool = True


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
        if not self.duration_s > 0:
            _fail("scenario", f"duration_s must be > 0, got {self.duration_s}")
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
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            _fail(where, f"expected a number, got {value!r}")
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
        data = tomllib.loads(p.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{p}: not valid TOML ({exc})") from None
    flat = dict(data.pop("scenario", {}))
    for k, v in data.items():
        flat[k] = v
    try:
        cfg = from_mapping(ScenarioConfig, flat)
    except InputError as exc:
        raise InputError(f"{p}: {exc}") from None
    return cfg, p.parent


def replace(cfg: Any, **changes: Any) -> Any:
    """``dataclasses.replace`` that re-runs validation and keeps InputError messages."""
    return dataclasses.replace(cfg, **changes)
