"""Arrival-rate estimation from pedestrian tracks and shuttle poses (paper section IV).

Public entry points: :class:`MovingObserver` (online: ``update(tracks, poses)`` -> current
estimates), :func:`estimate_from_logs` (the same on a whole log; used by ``campus-mod run``
and ``campus-mod estimate``), :class:`ObserverConfig`, :func:`poisson_rate_interval`,
:class:`ObserverInputError` and the atomic CSV writers in :mod:`observer.io`. Nothing here
imports SUMO; of ``sumo_net`` only the network types are used.
"""

from observer.config import ObserverConfig
from observer.errors import ObserverInputError
from observer.estimate import EstimateResult, MovingObserver, estimate_from_logs
from observer.poisson import poisson_rate_interval
from observer.rows import ESTIMATE_COLUMNS, OBSERVATION_COLUMNS, PROFILE_COLUMNS

__all__ = [
    "ESTIMATE_COLUMNS",
    "OBSERVATION_COLUMNS",
    "PROFILE_COLUMNS",
    "EstimateResult",
    "MovingObserver",
    "ObserverConfig",
    "ObserverInputError",
    "estimate_from_logs",
    "poisson_rate_interval",
]
