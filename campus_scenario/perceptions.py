"""The perception models a scenario (``perception.mode``) or ``run --perception`` can name.

:data:`PERCEPTIONS` maps a name to a factory ``(cfg: ScenarioConfig, net: PedestrianNetwork,
rng: numpy.random.Generator) -> Perception`` (:class:`campus_scenario.sensing.Perception`);
a class whose constructor takes ``(cfg, net, rng)`` is such a factory. ``rng`` is the run's
perception generator (:func:`campus_scenario.scenario_pipeline.generators`): a model that
draws (noise, clutter) draws from it only. The built-ins are registered by reference, so this
module imports none of them (the config's choices and ``--help`` stay free of the LIDAR and
camera kernels). A user's model is one class and one line, e.g. the oracle seeing 5 m only::

    from campus_scenario.config import replace
    from campus_scenario.oracle import OraclePerception
    from campus_scenario.perceptions import PERCEPTIONS

    @PERCEPTIONS.register("near_oracle")
    class NearOracle(OraclePerception):
        '''The oracle, seeing 5 m only.'''

        def __init__(self, cfg, net, rng):
            super().__init__(replace(cfg.observer, range_m=5.0),
                             cfg.perception.candidate_margin_m)

after which ``perception.mode = "near_oracle"`` (or ``run --perception near_oracle``, in a
process that imported the module registering it) builds it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from campus_core import Registry

if TYPE_CHECKING:
    import numpy as np

    from campus_scenario.config import ScenarioConfig
    from campus_scenario.sensing import Perception
    from sumo_net.network import PedestrianNetwork

#: A perception's factory: the scenario, the network and the perception generator -> a fresh
#: perception for one run.
PerceptionFactory = Callable[["ScenarioConfig", "PedestrianNetwork", "np.random.Generator"],
                             "Perception"]

#: Name -> perception factory; built-ins first.
PERCEPTIONS: Registry[PerceptionFactory] = Registry("perception model", group="perceptions")
PERCEPTIONS.register("oracle", "campus_scenario.oracle:OraclePerception.from_config",
                     summary="true persons inside the sensing region")
PERCEPTIONS.register("fusion", "campus_scenario.fusion_bridge:FusionBridge",
                     summary="emulated LIDAR + cameras -> clusters -> DF/MLF -> tracks")


def make_perception(cfg: ScenarioConfig, net: PedestrianNetwork,
                    rng: np.random.Generator) -> Perception:
    """The perception the scenario names (``perception.mode``), built for one run.

    Parameters
    ----------
    cfg : ScenarioConfig
    net : PedestrianNetwork
    rng : numpy.random.Generator
        The run's perception generator.

    Returns
    -------
    Perception
    """
    return PERCEPTIONS.get(cfg.perception.mode)(cfg, net, rng)
