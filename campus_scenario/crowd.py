"""Walkers as they are: groups, paths of different pace, stops, and demand from real counts.

The plain world (the defaults of :class:`campus_scenario.config.WalkerConfig`) is left to
SUMO's ``personFlow``s. Any realistic feature makes the walkers drawn here instead, one by one
from the run's generator, and written as explicit ``<person>`` plans:

- arrivals: per route, groups arrive as a Poisson process at ``rate / E[group size]`` (per
  profile piece), so persons still arrive at ``rate`` (a compound Poisson process);
- groups: all members depart together on one route at one pace, side by side
  (``departPosLat`` offsets ``group_spacing_m`` apart, centred on the sidewalk);
- pace: each walker draws one factor ``f`` from the configured truncated normal (divided by
  its mean); on a link of mean pace ``m`` it walks ``clip(f m, min, max)``. The first link's
  speed is the person's ``speedFactor``; later links' speeds are set when the walker enters
  them (:class:`campus_scenario.groundtruth.TruthRecorder` sees every entry);
- stops: with ``stop_prob`` a group stops once, on a link drawn from its route, at a point of
  the middle 60 % of the lane (not on the stationary counter), for an exponential time of
  mean ``stop_mean_s`` (a SUMO ``<stop>`` stage between two walks).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.config import DemandConfig, ProfilePiece, WalkerConfig
from campus_scenario.time_profile import profile_pieces
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork

#: Shipped hourly count tables (see ``campus_scenario/profiles/README.md``).
COUNT_TABLES = {"auckland-weekday": "auckland_te_ara_tahuhu_weekday_2019.csv"}
#: Stops happen in the middle of a lane: a uniform point of [0.2, 0.8] of its length, except
#: the 10 % around its centre, where the stationary counter stands: SUMO's E1 loop counts a
#: person a second time when a stop stage ends on it (a new walk stage re-enters the loop).
STOP_SPAN = (0.2, 0.8)
STOP_CLEAR = 0.05
#: Walker columns written to walkers.csv (one row per person).
WALKER_COLUMNS = ("person", "group", "group_size", "route", "depart_s", "pace_factor",
                  "lateral_m", "stop_link", "stop_frac", "stop_s")


def read_count_table(name: str, base: Path | None = None) -> pd.DataFrame:
    """An hourly count table: ``hour`` (0..23, every hour once) and ``count`` (>= 0).

    Parameters
    ----------
    name : str
        A key of :data:`COUNT_TABLES`, or a CSV path (relative to ``base``).
    """
    if name in COUNT_TABLES:
        path = Path(str(resources.files("campus_scenario") / "profiles" / COUNT_TABLES[name]))
    else:
        path = Path(name)
        if not path.is_absolute() and base is not None:
            path = base / path
    if not path.is_file():
        known = ", ".join(COUNT_TABLES)
        raise InputError(f"demand.count_table: {path}: no such file (expected a CSV with "
                         f"columns hour, count, or one of: {known})")
    try:
        df = pd.read_csv(path, dtype=str)
    except (pd.errors.ParserError, UnicodeDecodeError, pd.errors.EmptyDataError) as exc:
        raise InputError(f"{path}: not a readable CSV ({type(exc).__name__})") from None
    for col in ("hour", "count"):
        if col not in df.columns:
            raise InputError(f"{path}: missing column {col!r} (expected hour, count)")
    out = {}
    for col in ("hour", "count"):
        v = pd.to_numeric(df[col].str.strip(), errors="coerce")
        bad = v.isna() | ~np.isfinite(v.to_numpy(float, na_value=np.nan))
        if bad.any():
            i = int(np.flatnonzero(bad.to_numpy())[0])
            raise InputError(f"{path}: row {i + 2}, field {col!r}: expected a number, got "
                             f"{df[col].iloc[i]!r}")
        out[col] = v.to_numpy(float)
    hours, counts = out["hour"], out["count"]
    if (counts < 0).any():
        i = int(np.flatnonzero(counts < 0)[0])
        raise InputError(f"{path}: row {i + 2}, field 'count': expected >= 0, got {counts[i]:g}")
    if sorted(hours.tolist()) != list(range(24)):
        missing = sorted(set(range(24)) - set(hours.astype(int).tolist()))
        raise InputError(f"{path}: field 'hour': expected each hour 0..23 once"
                         + (f"; missing {missing}" if missing else "; found repeats or "
                            "non-integer hours"))
    order = np.argsort(hours)
    return pd.DataFrame({"hour": hours[order].astype(int), "count": counts[order]})


def count_profile(demand: DemandConfig, duration_s: float, base: Path | None = None
                  ) -> tuple[ProfilePiece, ...]:
    """The piecewise-constant profile of ``demand.count_table`` over the run.

    Table hour ``count_start_hour + k`` (mod 24) becomes the piece starting at ``k x
    count_hour_s``; factors are the counts over their mean on the pieces the run covers (so
    the run's mean rate is ``rate_per_min``).
    """
    table = read_count_table(demand.count_table, base)
    n = max(1, int(np.ceil(duration_s / demand.count_hour_s - 1e-9)))
    hours = (demand.count_start_hour + np.arange(n)) % 24
    counts = table["count"].to_numpy()[hours]
    # weight the last piece by the part of it the run covers
    cover = np.minimum(demand.count_hour_s, duration_s - np.arange(n) * demand.count_hour_s)
    mean = float((counts * cover).sum() / cover.sum())
    if mean <= 0:
        raise InputError(f"demand.count_table: {demand.count_table}: no pedestrians counted "
                         "in the simulated hours")
    return tuple(ProfilePiece(start_s=k * demand.count_hour_s, factor=max(c / mean, 1e-6))
                 for k, c in enumerate(counts))


def draw_link_paces(net: PedestrianNetwork, walkers: WalkerConfig,
                    rng: np.random.Generator) -> np.ndarray:
    """Mean pace of every link (m/s), shape (L,): drawn, then the configured overrides."""
    w = walkers
    pace = np.full(len(net.link_ids), w.speed_mean_mps)
    if w.link_pace_classes_mps:
        pace = np.asarray(w.link_pace_classes_mps, float)[
            rng.integers(0, len(w.link_pace_classes_mps), size=len(pace))]
    elif w.link_pace_sd_mps > 0:
        pace = truncated_normal(rng, len(pace), w.speed_mean_mps, w.link_pace_sd_mps,
                                w.speed_min_mps, w.speed_max_mps)
    index = {lid: i for i, lid in enumerate(net.link_ids)}
    for lid, v in w.link_pace_mps.items():
        if lid not in index:
            raise InputError(f"walkers.link_pace_mps: {lid!r} is not a link of the network")
        pace[index[lid]] = float(v)
    return pace


def truncated_normal(rng: np.random.Generator, n: int, mean: float, sd: float, lo: float,
                     hi: float) -> np.ndarray:
    """``n`` draws of N(mean, sd) truncated to [lo, hi] (rejection; exact)."""
    out = np.empty(0)
    while len(out) < n:
        x = rng.normal(mean, sd, size=max(16, 2 * (n - len(out))))
        out = np.concatenate([out, x[(x >= lo) & (x <= hi)]])
    return out[:n]


@dataclass(frozen=True)
class Crowd:
    """The drawn walkers of one run.

    Attributes
    ----------
    persons : DataFrame
        Columns :data:`WALKER_COLUMNS`, in departure order (``depart_s`` in simulation time,
        warm-up included; ``stop_link`` -1 when the walker does not stop, ``stop_frac`` the
        stop's position as a fraction of that link's lane, ``stop_s`` its duration).
    link_pace_mps : ndarray, shape (L,)
        Mean pace of every link.
    """

    persons: pd.DataFrame
    link_pace_mps: np.ndarray

    def pace_factor(self) -> dict[str, float]:
        """Person id -> its pace factor ``f``."""
        return dict(zip(self.persons["person"], self.persons["pace_factor"], strict=True))


def draw_crowd(net: PedestrianNetwork, routes: list, demand: DemandConfig,
               walkers: WalkerConfig, duration_s: float, warmup_s: float,
               rng: np.random.Generator) -> Crowd:
    """Draw every walker of a run (see the module docstring).

    Parameters
    ----------
    routes : list of campus_scenario.demand.Route
    duration_s, warmup_s : float
        Measured time and warm-up (s); the warm-up runs at the first profile piece's rate.
    rng : numpy.random.Generator
    """
    w = walkers
    pace = draw_link_paces(net, w, rng)
    sizes = np.arange(1, len(w.group_size_probs) + 1)
    probs = np.asarray(w.group_size_probs, float) / sum(w.group_size_probs)
    index = {lid: i for i, lid in enumerate(net.link_ids)}
    pieces = profile_pieces(demand, duration_s)
    rows = []
    for ri, r in enumerate(routes):
        for pi, (b, e, f) in enumerate(pieces):
            t0 = 0.0 if pi == 0 else b + warmup_s
            t1 = e + warmup_s
            rate = r.rate_per_s * f / w.mean_group_size
            n = int(rng.poisson(rate * (t1 - t0)))
            times = np.sort(rng.uniform(t0, t1, size=n))
            k = rng.choice(sizes, size=n, p=probs)
            fac = truncated_normal(rng, n, w.speed_mean_mps, w.speed_sd_mps, w.speed_min_mps,
                                   w.speed_max_mps) / w.speed_mean_mps
            stops = rng.random(n) < w.stop_prob
            stop_k = rng.integers(0, len(r.links), size=n)
            stop_u = rng.uniform(STOP_SPAN[0], STOP_SPAN[1] - 2 * STOP_CLEAR, size=n)
            stop_u += np.where(stop_u >= 0.5 - STOP_CLEAR, 2 * STOP_CLEAR, 0.0)
            stop_s = rng.exponential(w.stop_mean_s, size=n) if w.stop_mean_s > 0 \
                else np.zeros(n)
            for g in range(n):
                gid = f"r{ri}p{pi}g{g}"
                lat = (np.arange(k[g]) - (k[g] - 1) / 2.0) * w.group_spacing_m
                link = index[r.links[stop_k[g]]] if stops[g] else -1
                for m in range(k[g]):
                    rows.append((f"{gid}.{m}", gid, int(k[g]), ri, float(times[g]),
                                 float(fac[g]), float(lat[m]), link,
                                 float(stop_u[g]) if stops[g] else np.nan,
                                 float(stop_s[g]) if stops[g] else 0.0))
    df = pd.DataFrame(rows, columns=list(WALKER_COLUMNS))
    df = df.sort_values(["depart_s", "person"], kind="stable").reset_index(drop=True)
    return Crowd(df, pace)


def person_speed(factor: float, pace_mps: float, walkers: WalkerConfig) -> float:
    """A walker's speed (m/s) on a link of mean pace ``pace_mps``."""
    return float(np.clip(factor * pace_mps, walkers.speed_min_mps, walkers.speed_max_mps))
