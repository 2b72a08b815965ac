"""On-vehicle perception (paper section III): LIDAR and camera emulation, static-map filter,
Dynamic Means clustering, MLF/DF fusion, tracks, and their ROC evaluation.

Never imports SUMO: the co-simulation loop passes poses and persons as arrays
(see :mod:`fusion.perception` for the contract).
"""

from fusion.config import PerceptionConfig, perception_config_from_mapping
from fusion.perception import FusionPerception, Tracks, confirmed_rows
from fusion.world import Clutter, place_clutter

__all__ = [
    "Clutter",
    "FusionPerception",
    "PerceptionConfig",
    "Tracks",
    "confirmed_rows",
    "perception_config_from_mapping",
    "place_clutter",
]
