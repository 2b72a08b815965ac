"""``campus-mod net info``: what a network holds and what is wrong with it."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from sumo_net.net_reader import load_network
from sumo_net.network import PedestrianNetwork


def network_summary(net: PedestrianNetwork) -> dict[str, Any]:
    """Counts, lengths, connectivity and warnings of a network, as plain data.

    Parameters
    ----------
    net : PedestrianNetwork

    Returns
    -------
    dict
        ``nodes``, ``links``, ``paths``, ``total_path_length_m``, ``path_length_m``
        (min/median/max), ``short_links`` (< 50 m), ``node_rule`` (which junctions are
        nodes, see :mod:`sumo_net.net_reader`), ``junction_clusters`` (nodes standing for
        several junctions), ``drive_links`` (the shuttle's links, in its largest strongly
        connected component), ``drivable_links`` (walking links it can drive along),
        ``walker_components``, ``shuttle_components``, ``buildings``, ``warnings``.
    """
    lengths = net.lengths_m
    walker = net.walker_components()
    shuttle = net.shuttle_components()
    undrivable = [lk.id for lk in net.links.values() if not lk.drivable]
    return {
        "file": str(net.source) if net.source else None,
        "nodes": len(net.nodes),
        "links": len(net.links),
        "paths": len({lk.path_id for lk in net.links.values()}),
        "total_path_length_m": round(net.total_path_length_m, 2),
        "path_length_m": {
            "min": round(float(lengths.min()), 2),
            "median": round(float(np.median(lengths)), 2),
            "max": round(float(lengths.max()), 2),
        },
        "short_links": int(np.sum(lengths < 50.0)),
        "node_rule": net.node_rule,
        "junction_clusters": sum(len(js) > 1 for js in net.node_junctions.values()),
        "drive_links": len(net.drive_links),
        "vclass": net.vclass,
        "drivable_links": len(net.links) - len(undrivable),
        "undrivable_links": undrivable,
        "walker_components": len(walker),
        "walker_strongly_connected": len(walker) == 1,
        "shuttle_components": len(shuttle),
        "shuttle_strongly_connected": len(shuttle) == 1,
        "buildings": len(net.buildings),
        "warnings": list(net.warnings) + _connectivity_warnings(net, walker, shuttle,
                                                                undrivable),
    }


def _connectivity_warnings(net: PedestrianNetwork, walker: list, shuttle: list,
                           undrivable: list[str]) -> list[str]:
    """What the connectivity means for a run, as warnings."""
    out = []
    if len(walker) > 1:
        sizes = sorted((len(c) for c in walker), reverse=True)
        out.append(f"the paths fall in {len(walker)} parts that walkers cannot pass between "
                   f"(nodes per part: {', '.join(map(str, sizes[:5]))}"
                   + (", ..." if len(sizes) > 5 else "") + "); routes must stay inside one")
    if not net.drive_links:
        why = net.drive_note or f"vehicle class {net.vclass!r}: no loop it can drive round"
        out.append(f"the shuttle can drive nowhere ({why}; a run would fail)")
    elif len(shuttle) > 1:
        out.append(f"the shuttle's roads fall in {len(shuttle)} strongly connected parts; it "
                   f"drives only the largest ({len(net.drive_links)} drive links)")
    if undrivable:
        shown = ", ".join(undrivable[:6]) + (", ..." if len(undrivable) > 6 else "")
        out.append(f"{len(undrivable)} of {len(net.links)} links cannot be driven along "
                   f"({shown}); the moving observer sees them only from nearby roads")
    return out


def format_summary(s: dict[str, Any]) -> str:
    """Human-readable text of :func:`network_summary`."""
    pl = s["path_length_m"]
    lines = [
        f"network            {s['file']}",
        f"nodes              {s['nodes']} (node rule: {s['node_rule']}"
        + (f"; {s['junction_clusters']} are junction clusters)" if s["junction_clusters"]
           else ")"),
        f"directed links     {s['links']} ({s['paths']} paths)",
        f"total path length  {s['total_path_length_m']:.1f} m",
        f"link length        min {pl['min']:.1f} m, median {pl['median']:.1f} m, "
        f"max {pl['max']:.1f} m; {s['short_links']} links under 50 m",
        f"drivable links     {s['drivable_links']} of {s['links']}",
        f"walkers            {s['walker_components']} strongly connected component(s)"
        + (" - strongly connected" if s["walker_strongly_connected"] else ""),
        f"shuttle            {s['drive_links']} drive links as {s['vclass']}, "
        f"{s['shuttle_components']} strongly connected component(s)"
        + (" - strongly connected" if s["shuttle_strongly_connected"] else ""),
        f"buildings          {s['buildings']}",
    ]
    if s["warnings"]:
        lines.append(f"warnings           {len(s['warnings'])}")
        lines.extend(f"  - {w}" for w in s["warnings"])
    else:
        lines.append("warnings           none")
    return "\n".join(lines)


def net_info_command(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod net info``."""
    net = load_network(args.net, poly_path=args.poly, vclass="auto",
                       node_rule=getattr(args, "node_rule", None) or "auto")
    s = network_summary(net)
    print(json.dumps(s, indent=2) if args.json else format_summary(s))
    return 0
