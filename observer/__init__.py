"""Arrival-rate estimation from pedestrian tracks and shuttle poses (paper section IV).

Public entry points: :class:`MovingObserver` (online: ``update(tracks, poses)`` -> current
estimates), :func:`estimate_from_logs` (the same on a whole log; used by ``campus-mod run``
and ``campus-mod estimate``), :class:`ObserverConfig`, :func:`poisson_rate_interval`,
:class:`ObserverInputError`, the atomic CSV writers in :mod:`observer.io`, and the registries
of the estimator's rules (:data:`SPEED_RULES`, :data:`INTERVAL_RULES`,
:data:`DISPERSION_RULES`: a new rule is one class and one registration line). Nothing here
imports SUMO; of ``sumo_net`` only the network types are used.
"""

from typing import Any

from observer.errors import ObserverInputError

#: public name -> the module that defines it (imported on first use: the estimator's modules
#: load scipy and pandas, which a command that only needs the error type should not pay for)
_HOME = {
    "ObserverConfig": "observer.config",
    "EstimateResult": "observer.estimate",
    "MovingObserver": "observer.estimate",
    "estimate_from_logs": "observer.estimate",
    "poisson_rate_interval": "observer.poisson",
    "SPEED_RULES": "observer.speed_rules",
    "INTERVAL_RULES": "observer.interval_rules",
    "DISPERSION_RULES": "observer.dispersion_rules",
    "ESTIMATE_COLUMNS": "observer.rows",
    "OBSERVATION_COLUMNS": "observer.rows",
    "PROFILE_COLUMNS": "observer.rows",
}

__all__ = [
    "DISPERSION_RULES",
    "ESTIMATE_COLUMNS",
    "INTERVAL_RULES",
    "OBSERVATION_COLUMNS",
    "PROFILE_COLUMNS",
    "SPEED_RULES",
    "EstimateResult",
    "MovingObserver",
    "ObserverConfig",
    "ObserverInputError",
    "estimate_from_logs",
    "poisson_rate_interval",
]


def __getattr__(name: str) -> Any:
    if name in _HOME:
        import importlib

        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module 'observer' has no attribute {name!r}")
