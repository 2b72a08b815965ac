"""On-vehicle perception (paper section III): LIDAR and camera emulation, static-map filter,
Dynamic Means clustering, MLF/DF fusion, the hit tracker, and their ROC evaluation.

Never imports SUMO or the other packages of the project: the co-simulation loop passes poses
and persons as arrays (see :mod:`fusion.perception` for the contract). Bad configuration
raises :class:`fusion.errors.FusionConfigError` (a ``ValueError``).
"""

from fusion.config import FusionPerceptionConfig, fusion_config_from_mapping
from fusion.errors import FusionConfigError
from fusion.perception import FusionPerception
from fusion.tracker import TRACK_COLUMNS, HitTracker, Tracks, confirmed_rows
from fusion.world import Clutter, place_clutter

__all__ = [
    "TRACK_COLUMNS",
    "Clutter",
    "FusionConfigError",
    "FusionPerception",
    "FusionPerceptionConfig",
    "HitTracker",
    "Tracks",
    "confirmed_rows",
    "fusion_config_from_mapping",
    "place_clutter",
]
