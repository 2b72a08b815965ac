"""On-vehicle perception (paper section III): LIDAR and camera emulation, static-map filter,
Dynamic Means clustering, MLF/DF fusion, the hit tracker, and their ROC evaluation.

Never imports SUMO or the other packages of the project: the co-simulation loop passes poses
and persons as arrays (see :mod:`fusion.perception` for the contract). Bad configuration
raises :class:`fusion.errors.FusionConfigError` (a ``ValueError``). The configuration is a
tree of frozen dataclasses (:mod:`fusion.config`); the scenario loader of ``campus_scenario``
builds it from TOML like every other section. The sensors are named in it and come from the
sensor registry :data:`fusion.sensors.SENSORS`: a user's sensor is one class that measures
(:class:`fusion.sensors.Sensor`) and one registration line.
"""

from typing import Any

from fusion.config import FusionPerceptionConfig
from fusion.errors import FusionConfigError

#: public name -> its module (imported on first use: the pipeline loads numba and shapely)
_HOME = {
    "TRACK_COLUMNS": "fusion.tracker", "HitTracker": "fusion.tracker",
    "Tracks": "fusion.tracker", "confirmed_rows": "fusion.tracker",
    "FusionPerception": "fusion.perception",
    "Clutter": "fusion.world", "place_clutter": "fusion.world",
    "SENSORS": "fusion.sensors", "Sensor": "fusion.sensors",
}

__all__ = [
    "SENSORS",
    "TRACK_COLUMNS",
    "Clutter",
    "FusionConfigError",
    "FusionPerception",
    "FusionPerceptionConfig",
    "HitTracker",
    "Sensor",
    "Tracks",
    "confirmed_rows",
    "place_clutter",
]


def __getattr__(name: str) -> Any:
    if name in _HOME:
        import importlib

        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module 'fusion' has no attribute {name!r}")
