"""Everything that touches SUMO: map sources, the pedestrian network graph, the libsumo session.

Importing this package does not import libsumo; only :mod:`sumo_net.session` does, lazily.
"""

from sumo_net.errors import InputError
from sumo_net.network import Link, PedestrianNetwork, load_network

__all__ = ["InputError", "Link", "PedestrianNetwork", "load_network"]
