"""Arrival-rate estimation from pedestrian tracks and shuttle poses (paper section IV).

Public entry points: :func:`estimate_from_logs` (pure, used by ``campus-mod run`` and
``campus-mod estimate``), :class:`ObserverConfig`, :func:`poisson_rate_interval` and the
atomic CSV writers in :mod:`observer.io`. Nothing here imports SUMO.
"""

from observer.config import ObserverConfig
from observer.estimate import (
    ESTIMATE_COLUMNS,
    OBSERVATION_COLUMNS,
    PROFILE_COLUMNS,
    EstimateResult,
    MovingObserver,
    estimate_from_logs,
)
from observer.poisson import poisson_rate_interval

__all__ = [
    "ESTIMATE_COLUMNS",
    "OBSERVATION_COLUMNS",
    "PROFILE_COLUMNS",
    "EstimateResult",
    "MovingObserver",
    "ObserverConfig",
    "estimate_from_logs",
    "poisson_rate_interval",
]
