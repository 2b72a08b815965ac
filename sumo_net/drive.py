"""Driving distances on a SUMO network (sumolib stays inside ``sumo_net``)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path


def cycle_length_m(net_file: str | Path, edges: Sequence[str]) -> float:
    """Length (m) a vehicle drives once round a cycle of edges, junction lanes included.

    Parameters
    ----------
    net_file : str or Path
        The ``.net.xml``.
    edges : sequence of str
        Consecutive edge ids; the last connects back to the first.
    """
    import sumolib

    net = sumolib.net.readNet(str(net_file), withInternal=True)
    order = list(edges)
    length = 0.0
    for a, b in zip(order, order[1:] + order[:1], strict=True):
        ea = net.getEdge(a)
        length += ea.getLength()
        via = ea.getOutgoing()[net.getEdge(b)][0].getViaLaneID()
        if via:
            length += net.getLane(via).getLength()
    return length
