"""Everything that touches SUMO: map sources, the pedestrian network graph, the libsumo session.

Importing this package does not import libsumo; only :mod:`sumo_net.session` does, lazily.
"""

from typing import Any

from sumo_net.errors import InputError

__all__ = ["InputError", "Link", "PedestrianNetwork", "load_network"]


def __getattr__(name: str) -> Any:
    # the network types load shapely and networkx: only when asked for (keeps the command
    # line's start fast)
    if name in ("Link", "PedestrianNetwork"):
        from sumo_net import network

        return getattr(network, name)
    if name == "load_network":
        from sumo_net import net_reader

        return net_reader.load_network
    raise AttributeError(f"module 'sumo_net' has no attribute {name!r}")
