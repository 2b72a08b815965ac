"""The shuttle policies a scenario (``shuttle.policy``) or ``run --policy`` can name.

:data:`POLICIES` maps a name to a factory ``(cfg: ScenarioConfig, net: PedestrianNetwork)
-> ShuttlePolicy`` (:class:`campus_scenario.policy.ShuttlePolicy`); a class whose
constructor takes ``(cfg, net)`` is such a factory. The built-ins are registered by reference,
so this module imports none of them: :mod:`campus_scenario.config` reads the names for the
field's choices, and the CLI for ``--policy``, without importing the policies' code. A user's
policy is one class and one line::

    from campus_scenario.policies import POLICIES

    @POLICIES.register("random_turn")
    class RandomTurn:
        '''A uniformly random way on at the end of every link.'''

        def __init__(self, cfg, net):
            self.visits = dict.fromkeys(net.drive_successors, 0)  # summary.json's link_visits

        def visited(self, vehicle, link):
            self.visits[link] = self.visits.get(link, 0) + 1

        def choose(self, vehicle, link, options, rng):
            return options[int(rng.integers(len(options)))]

after which ``shuttle.policy = "random_turn"`` (or ``run --policy random_turn``, in a process
that imported the module registering it) drives the shuttles by it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from campus_core import Registry

if TYPE_CHECKING:
    from campus_scenario.config import ScenarioConfig
    from campus_scenario.policy import ShuttlePolicy
    from sumo_net.network import PedestrianNetwork

#: A policy's factory: the scenario and the network -> a fresh policy for one run.
PolicyFactory = Callable[["ScenarioConfig", "PedestrianNetwork"], "ShuttlePolicy"]

#: Name -> policy factory; built-ins first (the order of choices in the CLI and the docs).
POLICIES: Registry[PolicyFactory] = Registry("shuttle policy", group="policies")
POLICIES.register("least_visited", "campus_scenario.policy:LeastVisited.from_config",
                  summary="the paper's policy: the connecting link visited least so far")
POLICIES.register("width_gain", "campus_scenario.active_sensing:WidthGain.from_config",
                  summary="active sensing: the largest expected reduction of interval width "
                  "per second of driving, from exposure only")


def make_policy(cfg: ScenarioConfig, net: PedestrianNetwork) -> ShuttlePolicy:
    """The policy the scenario names (``shuttle.policy``), built for this network.

    Parameters
    ----------
    cfg : ScenarioConfig
    net : PedestrianNetwork

    Returns
    -------
    ShuttlePolicy
        A new policy (its visit counts start at zero).
    """
    return POLICIES.get(cfg.shuttle.policy)(cfg, net)
