"""One resource budget, checked before a run does any work.

A scenario can ask for more than a machine holds: a billion shuttles, a week of thousands of
links, demand that keeps a city in the simulation. Each of those grows a table the run keeps
in memory (and writes), so each has one limit here, and :func:`check_budget` refuses the
first one exceeded with one line that names the field, its value and the limit, before SUMO
starts or any output folder is touched. It reads only the config, the network's size and the
demand's routes (no array is sized by the values it checks), so a refusal takes as long as
loading the network.

The limits, and what they bound (memory as the run holds it; the CSV files are about twice):

========================  =====================================================  ============
what                      grows                                                   limit
========================  =====================================================  ============
walkers alive at once     SUMO's persons and the loop's per-walker state          20,000
shuttles                  per-shuttle policy state, sensors, SUMO vehicles          100
shuttle steps             ``poses``: one row per shuttle and step (~40 B)           10,000,000
link-minutes              ``profile``/``counters``: one row per link and minute     10,000,000
link entries              ``truth``: one row per walker entering a link (~60 B)     20,000,000
========================  =====================================================  ============

The default campus for an hour uses 1 shuttle, 36,000 shuttle steps, 4,440 link-minutes and
about 7,200 link entries; the largest shipped study (4 shuttles, 1 h) stays far below every
limit. :data:`campus_scenario.demand.MAX_WALKERS_ALIVE` is the walkers' limit (checked by
:func:`campus_scenario.demand.check_demand_size`, the same rule the simulation applies).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from campus_scenario.config import ScenarioConfig
from campus_scenario.demand import (
    MAX_WALKERS_ALIVE,
    Route,
    check_demand_size,
    expected_walkers_alive,
)
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork

#: Most shuttles one run drives.
MAX_SHUTTLES = 100
#: Most shuttle steps (shuttles x duration_s / step_s): rows of the poses table.
MAX_SHUTTLE_STEPS = 10_000_000
#: Most link-minutes (links x duration_s / 60 s): rows of the profile and counter tables.
MAX_LINK_MINUTES = 10_000_000
#: Most expected link entries (sum of link rates x duration_s): rows of the truth table.
MAX_LINK_ENTRIES = 20_000_000


@dataclass(frozen=True)
class Usage:
    """What a scenario would use of each budgeted quantity (see the module's table)."""

    walkers_alive: float
    shuttles: int
    shuttle_steps: float
    link_minutes: float
    link_entries: float

    def within(self) -> bool:
        """Whether every quantity is within its limit."""
        return (self.walkers_alive <= MAX_WALKERS_ALIVE and self.shuttles <= MAX_SHUTTLES
                and self.shuttle_steps <= MAX_SHUTTLE_STEPS
                and self.link_minutes <= MAX_LINK_MINUTES
                and self.link_entries <= MAX_LINK_ENTRIES)


def usage(cfg: ScenarioConfig, net: PedestrianNetwork, routes: list[Route]) -> Usage:
    """The scenario's use of each budgeted quantity, from its config, network and routes."""
    peak = max((p.factor for p in cfg.demand.profile), default=1.0)
    entries = float(sum(r.rate_per_s * len(r.links) for r in routes)) * peak * cfg.duration_s
    return Usage(
        walkers_alive=expected_walkers_alive(net, routes, cfg.demand, cfg.walkers),
        shuttles=int(cfg.shuttle.count),
        shuttle_steps=float(cfg.shuttle.count) * np.ceil(cfg.duration_s / cfg.step_s),
        link_minutes=float(len(net.links)) * np.ceil(cfg.duration_s / 60.0),
        link_entries=entries,
    )


def check_shuttle_count(cfg: ScenarioConfig) -> None:
    """The shuttles' limit alone (it needs neither network nor routes, so it is checked before
    anything that sizes a per-shuttle table).

    Raises
    ------
    InputError
    """
    if cfg.shuttle.count > MAX_SHUTTLES:
        raise InputError(f"shuttle.count (or --vehicles) = {cfg.shuttle.count:,}: at most "
                         f"{MAX_SHUTTLES:,} shuttles in one run (the run's resource budget)")


def check_budget(cfg: ScenarioConfig, net: PedestrianNetwork, routes: list[Route]) -> Usage:
    """Refuse a scenario that exceeds the budget; return its :class:`Usage` otherwise.

    Raises
    ------
    InputError
        One line: the field(s), the value, the limit and what to change.
    """
    check_shuttle_count(cfg)
    u = usage(cfg, net, routes)
    check_demand_size(net, routes, cfg.demand, cfg.walkers)
    if u.shuttle_steps > MAX_SHUTTLE_STEPS:
        raise InputError(f"shuttle.count x scenario.duration_s / scenario.step_s = "
                         f"{u.shuttles:,} x {cfg.duration_s:g} s / {cfg.step_s:g} s = "
                         f"{u.shuttle_steps:,.0f} shuttle steps: at most "
                         f"{MAX_SHUTTLE_STEPS:,} (the poses table; fewer shuttles, a shorter "
                         "duration or a longer step)")
    if u.link_minutes > MAX_LINK_MINUTES:
        raise InputError(f"links x scenario.duration_s = {len(net.links):,} links x "
                         f"{cfg.duration_s:g} s = {u.link_minutes:,.0f} link-minutes: at most "
                         f"{MAX_LINK_MINUTES:,} (the profile and counter tables; a smaller map "
                         "or a shorter duration)")
    if u.link_entries > MAX_LINK_ENTRIES:
        raise InputError(f"demand x scenario.duration_s: about {u.link_entries:,.0f} link "
                         f"entries expected: at most {MAX_LINK_ENTRIES:,} (the truth table; "
                         "lower demand.rate_per_min or a shorter duration)")
    return u
