"""Stationary counters: SUMO's own E1 induction loops that count persons, one set per directed link.

Each directed link ``A->B`` gets a loop in the middle of every pedestrian lane of one *counter
piece* of its chain (:func:`counter_piece`: the path piece whose shortest pedestrian lane is the
longest; a one-piece link has only that piece). ``detectPersons="walkForward"`` counts persons
walking in the lane's direction and ``"walkBackward"`` those walking against it, so the loop on
lane ``A->B`` with walkForward plus the loop on lane ``B->A`` with walkBackward count exactly the
walkers of link ``A->B`` (SUMO 1.28 counts persons only with the striping model). Every walker
of a link walks every piece of its chain, on one of the piece's lanes, so it meets exactly one
of the link's loops. Loops report every ``period_s`` to an XML file parsed after the run.

Minimum lane length: a loop is placed only on lanes of at least :data:`MIN_E1_LANE_M`. Measured
(``python benchmarks/e1_min_lane_length.py``: netconvert footway squeezed between two
walkingareas, 378 Poisson walkers of the default vType, N(1.5, 0.4) m/s in [0.75, 2.5],
striping without dawdling): at 0.1 s steps the loop counted 72/378 on a 0.10 m lane, 153/378 on
0.25 m, 340/378 on 0.40 m and all 378 on every lane from 0.45 m to 5 m; at 0.2 s steps all 378
from 0.5 m on. 1.0 m is twice the longest inexact lane seen. A link whose pieces all have a
shorter lane gets no counter (:attr:`CounterLayout.uncounted`); on the shipped maps and on
"decisions" imports (whose links have a lane of at least the 1 m glue length) every link has one.

Under SUMO's non-interacting pedestrian model the loops count no persons (measured: 0 of
every walker), so the additional file keeps them as comments and the counts come from this
rule applied to the walkers (:class:`campus_scenario.groundtruth.TruthCounter`); under striping
the loops and the rule agree on every link of the campus (the validation study,
``docs/pedestrian-models.md``).

Counting rule (what the tests check): a walker who entered link l is counted by l's counter iff
it passed the middle of the lane of l's counter piece it walked (its back beyond the loop)
during the measurement window (after the warm-up, before the run ended).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sumo_net.network import Link, PedestrianNetwork
from sumo_net.output_reader import attributes

#: Shortest lane (m) that gets an E1 loop; see the module notes for the measurement.
MIN_E1_LANE_M = 1.0
#: How the counters counted, by the run's pedestrian model (summary.json's ``counter_source``;
#: under the non-interacting model also estimates.csv's ``notes`` of the counter rows).
COUNTER_SOURCES = {
    "striping": "SUMO E1 loops (detectPersons by direction, middle of the counter lane)",
    "nonInteracting": "truth rule: walkers whose back passed the middle of the counter lane "
                      "(SUMO's E1 loops count no persons under the nonInteracting model)",
}


def counter_piece(lk: Link, lane_lengths: dict[str, float],
                  min_lane_m: float = MIN_E1_LANE_M) -> int | None:
    """Index (into :attr:`Link.pieces`) of the piece that carries ``lk``'s loops, or None.

    The path piece whose shortest pedestrian lane is longest, if that lane is at least
    ``min_lane_m``; the first such piece on ties. A link without pieces (one piece) gives 0.
    """
    if not lk.pieces:
        ok = lk.ped_lanes and min(lane_lengths[x] for x in lk.ped_lanes) >= min_lane_m
        return 0 if ok else None
    best, best_len = None, -1.0
    for k in dict.fromkeys(lk.lane_piece):
        shortest = min(lane_lengths[x] for x, p in zip(lk.ped_lanes, lk.lane_piece, strict=True)
                       if p == k)
        if shortest > best_len:
            best, best_len = k, shortest
    return best if best_len >= min_lane_m else None


def counter_lanes(lk: Link, lane_lengths: dict[str, float],
                  min_lane_m: float = MIN_E1_LANE_M) -> list[tuple[str, bool]]:
    """``(lane id, walked forward)`` of every loop of link ``lk`` (empty: no counter)."""
    k = counter_piece(lk, lane_lengths, min_lane_m)
    if k is None:
        return []
    if not lk.pieces:
        return list(zip(lk.ped_lanes, lk.lane_forward, strict=True))
    return [(x, f) for x, f, p in zip(lk.ped_lanes, lk.lane_forward, lk.lane_piece, strict=True)
            if p == k]


@dataclass(frozen=True)
class CounterLayout:
    """Detector ids per link and the position of each (middle of its lane, m).

    ``uncounted`` lists the links without a counter (no lane of :data:`MIN_E1_LANE_M`); their
    counts read 0 and should be reported as missing.
    """

    detectors: dict[str, tuple[str, ...]]
    positions_m: dict[str, float]
    period_s: float
    uncounted: tuple[str, ...] = ()


def write_counters(path: Path, net: PedestrianNetwork, lane_lengths: dict[str, float],
                   output_name: str, period_s: float, vtypes: str = "",
                   loops: bool = True) -> CounterLayout:
    """Write the additional file with one E1 per (link, lane of its counter piece).

    Parameters
    ----------
    path : Path
        The ``.add.xml`` to write.
    net : PedestrianNetwork
    lane_lengths : dict
        SUMO lane id -> length (m).
    output_name : str
        Output file name, relative to ``path``'s directory (SUMO resolves it there).
    period_s : float
        Aggregation period of the loops (s).
    vtypes : str
        If given, the loops count only persons of these vTypes (SUMO's ``vTypes``; e.g. the
        walkers, not the cyclists on the same paths); empty: every person.
    loops : bool
        Write the loops (False: the same layout, each loop as an XML comment: SUMO's loops
        count no persons under the non-interacting model, where
        :class:`campus_scenario.groundtruth.TruthCounter` counts).
    """
    dets: dict[str, tuple[str, ...]] = {}
    pos: dict[str, float] = {}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- generated by campus-mod: stationary counters (E1, persons by direction) -->",
             "<additional>"]
    uncounted: list[str] = []
    for k, lk in enumerate(net.links.values()):
        ids = []
        lanes = counter_lanes(lk, lane_lengths)
        if not lanes:
            uncounted.append(lk.id)
        for j, (lane, fwd) in enumerate(lanes):
            did = f"sc{k}_{j}"
            p = lane_lengths[lane] / 2.0
            mode = "walkForward" if fwd else "walkBackward"
            only = f' vTypes="{vtypes}"' if vtypes else ""
            loop = (f'<inductionLoop id="{did}" lane="{lane}" pos="{p:.3f}" '
                    f'period="{period_s:g}" file="{output_name}" detectPersons="{mode}"'
                    f'{only}/>')
            lines.append(f"    {loop}" if loops else f"    <!-- {loop} -->")
            ids.append(did)
            pos[did] = p
        dets[lk.id] = tuple(ids)
    lines.append("</additional>")
    path.write_text("\n".join(lines) + "\n")
    return CounterLayout(dets, pos, period_s, tuple(uncounted))


def read_counts(output: Path, layout: CounterLayout, net: PedestrianNetwork,
                start_s: float, end_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-link counts from the loops' output, over the periods in [start_s, end_s).

    Returns
    -------
    total : ndarray of int, shape (L,)
        Persons counted over the whole run, per link (network order).
    per_period : ndarray of int, shape (L, P)
        Counts per aggregation period (P = ceil(duration / period)).
    """
    n_per = max(1, int(np.ceil((end_s - start_s) / layout.period_s - 1e-9)))
    det_link = {d: i for i, lid in enumerate(net.link_ids) for d in layout.detectors[lid]}
    per = np.zeros((len(net.links), n_per), dtype=np.int64)
    for did, begin, n in attributes(output, "interval", ("id", "begin", "nVehContrib")):
        i = det_link.get(did)
        if i is None:
            continue
        k = int((float(begin or "0") - start_s + 1e-6) // layout.period_s)
        if 0 <= k < n_per:
            per[i, k] += int(n or "0")
    return per.sum(axis=1), per
