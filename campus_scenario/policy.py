"""Shuttle policies: which drivable link to take at the end of a link.

A policy is anything with ``choose(vehicle, link, options, rng) -> link`` and
``visited(vehicle, link)``; the loop calls ``visited`` when a shuttle enters a link and
``choose`` right after, so an active-sensing policy (one that reads the estimates so far) can be
added without touching the loop.

The policies a scenario can name are registered in :data:`campus_scenario.policies.POLICIES`
(a factory ``(cfg, net) -> ShuttlePolicy`` per name); :func:`make_policy` builds the named one.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from campus_scenario.config import ScenarioConfig
from sumo_net.network import PedestrianNetwork

__all__ = ["LeastVisited", "ShuttlePolicy"]


class ShuttlePolicy(Protocol):
    """Chooses each shuttle's next drive link.

    Links are drive-link ids (:attr:`sumo_net.network.PedestrianNetwork.drive_links`; on a map
    whose roads carry their sidewalks, such as the shipped campus, the walking links' ids).
    Where a link is too short to be entered unplanned (tenths of a metre at an OpenStreetMap
    junction), ``choose`` for it comes before ``visited``.
    """

    #: Entries per link so far, fleet-wide (summary.json's ``link_visits``).
    visits: dict[str, int]

    def visited(self, vehicle: str, link: str) -> None:
        """Shuttle ``vehicle`` has entered drive link ``link``."""

    def choose(self, vehicle: str, link: str, options: tuple[str, ...],
               rng: np.random.Generator) -> str:
        """The next drive link among ``options`` (those the shuttle may take at the end of
        drive link ``link``)."""


class LeastVisited:
    """The paper's policy: take the connecting link visited least so far (fleet-wide counts).

    Ties are broken uniformly by the run's generator. A U-turn onto the way back
    (:meth:`~sumo_net.network.PedestrianNetwork.drive_reverse_id`) is taken only when it is the
    only option (SUMO builds turnarounds at most junctions, dead ends of two-way roads too).

    Parameters
    ----------
    net : PedestrianNetwork
    """

    def __init__(self, net: PedestrianNetwork) -> None:
        self.net = net
        self.visits: dict[str, int] = dict.fromkeys(net.drive_successors, 0)

    @classmethod
    def from_config(cls, cfg: ScenarioConfig, net: PedestrianNetwork) -> LeastVisited:
        """The policy's factory (:data:`campus_scenario.policies.POLICIES`): it reads
        nothing of the scenario but the network."""
        return cls(net)

    def visited(self, vehicle: str, link: str) -> None:
        self.visits[link] = self.visits.get(link, 0) + 1

    def choose(self, vehicle: str, link: str, options: tuple[str, ...],
               rng: np.random.Generator) -> str:
        if not options:
            raise ValueError(f"the shuttle has no drivable link after {link}")
        rev = self.net.drive_reverse_id(link)
        cand = [o for o in options if o != rev] or list(options)
        counts = np.array([self.visits.get(o, 0) for o in cand])
        best = [o for o, c in zip(cand, counts, strict=True) if c == counts.min()]
        return best[int(rng.integers(len(best)))] if len(best) > 1 else best[0]
