"""The network a scenario runs on: its map read with the scenario's node rule, shuttle
vehicle class and drive (roads only, or the walkable paths shared with the walkers).

Every part of a run that needs the network (the run, ``run --check``, the studies' workers)
loads it here, so that all of them see the same drive links.
"""

from __future__ import annotations

from pathlib import Path

from campus_scenario.config import ScenarioConfig
from sumo_net.net_files import poly_beside
from sumo_net.net_reader import load_network, resolve_vclass
from sumo_net.network import PedestrianNetwork
from sumo_net.shared_paths import shared_paths_net


def scenario_network(cfg: ScenarioConfig, base: Path | None = None) -> PedestrianNetwork:
    """Load ``cfg``'s map as the run uses it.

    ``shuttle.drive = "roads"``: the map as it is. ``"paths"``: a copy whose walkable paths
    at least ``shuttle.min_path_width_m`` wide also allow the shuttle's class
    (:func:`sumo_net.shared_paths.shared_paths_net`, cached; the user's file is not changed);
    the buildings are those beside the map. With ``shuttle.vclass = "auto"`` the class is
    chosen on the map as given (:func:`sumo_net.net_reader.choose_vclass`).

    Parameters
    ----------
    cfg : ScenarioConfig
    base : Path, optional
        Directory that a relative map path is relative to.
    """
    src = cfg.map_path(base)
    sh = cfg.shuttle
    if sh.drive == "roads":
        return load_network(src, vclass=sh.vclass, node_rule=cfg.node_rule)
    vclass = resolve_vclass(src, sh.vclass)
    shared = shared_paths_net(src, vclass, sh.min_path_width_m)
    return load_network(shared.net, poly_path=poly_beside(src), vclass=vclass,
                        node_rule=cfg.node_rule)
