"""Pedestrian demand: route rates -> link rates (paper eq. 2) and SUMO personFlows.

Pedestrians of a route arrive as a Poisson process (SUMO ``personFlow`` with
``period="exp(rate)"``) at the origin of the route's first link and walk its links in order.
Each link's arrivals are then the superposition of the routes through it, a Poisson process
with rate ``lambda_l = sum_r lambda_r I(l in r)`` (eq. 2): that is the ground truth a run
reports. A piecewise-constant time profile multiplies every route rate.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

import networkx as nx
import numpy as np

from campus_scenario.config import DemandConfig, RouteDemand, WalkerConfig
from campus_scenario.crowd import Crowd, person_speed
from campus_scenario.time_profile import mean_factor, profile_pieces
from sumo_net.errors import InputError
from sumo_net.network import SHUTTLE_VCLASS, PedestrianNetwork, lane_edge

#: Walker body length (m): SUMO's pedestrian default, written into the walkers' vType.
PERSON_LENGTH_M = 0.215
#: Cyclists' person ids begin with this (their flows are ``cyc_r<route>``); walkers' never do.
CYCLIST_PREFIX = "cyc_"
#: Length of a bicycle with its rider (m): SUMO's bicycle vClass default.
CYCLIST_LENGTH_M = 1.6


def is_cyclist(person_id: str) -> bool:
    """Whether a SUMO person id is one of the cyclists (:data:`CYCLIST_PREFIX`)."""
    return person_id.startswith(CYCLIST_PREFIX)


def cyclist_mask(person_ids: Sequence[str] | np.ndarray) -> np.ndarray:
    """:func:`is_cyclist` of many ids at once, a bool array."""
    return np.char.startswith(np.asarray(person_ids, dtype=str), CYCLIST_PREFIX)


def cyclist_lines(net: PedestrianNetwork, routes: list[Route], demand: DemandConfig,
                  walkers: WalkerConfig, duration_s: float, lane_lengths: dict[str, float],
                  warmup_s: float) -> list[str]:
    """The cyclists' vType and one personFlow per route (none when ``cyclist_share`` is 0):
    Poisson at ``cyclist_share`` x the route's mean walker rate from 0 to the run's end."""
    w = walkers
    if w.cyclist_share <= 0:
        return []
    lo, hi = w.cyclist_speed_mps
    mean = 0.5 * (lo + hi)
    lines = [f'    <vType id="cyclist" vClass="pedestrian" length="{CYCLIST_LENGTH_M:g}" '
             f'desiredMaxSpeed="{mean:.6g}" speedFactor="normc(1,{(hi - lo) / 4 / mean:.6g},'
             f'{lo / mean:.6g},{hi / mean:.6g})" maxSpeed="{hi * 1.01:.6g}"/>']
    f = mean_factor(demand, duration_s)
    for ri, r in enumerate(routes):
        edges, back_first, back_last = walk_edges(net, r)
        depart = lane_lengths[edges[0]] if back_first else 0.0
        arrive = 0.0 if back_last else lane_lengths[edges[-1]]
        rate = w.cyclist_share * r.rate_per_s * f
        lines.append(f'    <personFlow id="{CYCLIST_PREFIX}r{ri}" type="cyclist" begin="0" '
                     f'end="{duration_s + warmup_s:.6g}" period="exp({rate:.10g})" '
                     f'departPos="{depart:.4f}">')
        lines.append(f'        <walk edges="{" ".join(edges)}" arrivalPos="{arrive:.4f}"/>')
        lines.append("    </personFlow>")
    return lines
#: The shuttle's acceleration and deceleration (m/s^2): an assumption for a GEM low-speed
#: electric vehicle (SUMO's passenger defaults are 2.6 and 4.5); it drives at a constant speed
#: set by the loop, so these act only at insertion and around crossing pedestrians.
SHUTTLE_ACCEL_MPS2, SHUTTLE_DECEL_MPS2 = 1.5, 3.0


@dataclass(frozen=True)
class Route:
    """A resolved route: consecutive links and its base Poisson rate (1/s)."""

    links: tuple[str, ...]
    rate_per_s: float


def resolve_routes(net: PedestrianNetwork, demand: DemandConfig) -> list[Route]:
    """Turn the demand config into validated routes on ``net``.

    Uniform demand gives one one-link route per link (every link at ``rate_per_min``).
    Origin-destination pairs become the minimum-length route (networkx Dijkstra on link
    lengths). Every route is checked against the network before SUMO starts.

    Raises
    ------
    InputError
        Unknown links, non-consecutive links, unknown or unreachable origin/destination.
    """
    if not demand.routes:
        ids = list(demand.links) or net.link_ids
        for lid in ids:
            if lid not in net.links:
                raise InputError(f"demand.links: unknown link {lid!r} (links look like "
                                 f"{net.link_ids[0]!r})")
        return [Route((lid,), demand.rate_per_min / 60.0) for lid in ids]
    return [_resolve(net, r, i) for i, r in enumerate(demand.routes)]


def _resolve(net: PedestrianNetwork, r: RouteDemand, i: int) -> Route:
    where = f"demand.routes[{i}]"
    if r.links:
        for lid in r.links:
            if lid not in net.links:
                raise InputError(f"{where}.links: unknown link {lid!r}")
        for a, b in zip(r.links, r.links[1:], strict=False):
            if net.link(a).to_node != net.link(b).from_node:
                raise InputError(f"{where}.links: {a} does not lead to {b} (not consecutive)")
        return Route(tuple(r.links), r.rate_per_min / 60.0)
    for key, node in (("origin", r.origin), ("destination", r.destination)):
        if node not in net.nodes:
            raise InputError(f"{where}.{key}: unknown junction {node!r}")
    if r.origin == r.destination:
        raise InputError(f"{where}: origin and destination are the same junction {r.origin!r}")
    try:
        nodes = nx.shortest_path(net.graph, r.origin, r.destination, weight="length_m")
    except nx.NetworkXNoPath:
        raise InputError(
            f"{where}: destination {r.destination!r} is unreachable from origin {r.origin!r}"
        ) from None
    return Route(tuple(f"{a}->{b}" for a, b in itertools.pairwise(nodes)),
                 r.rate_per_min / 60.0)


#: Most walkers a scenario may keep in the simulation at once. SUMO's striping model costs about
#: 1 us per walker per 0.1 s step and the loop's bookkeeping a few hundred bytes per walker, so
#: this is about 0.2 s of SUMO time per simulated second; a scenario expecting more is refused
#: before SUMO starts (it would run for days or exhaust memory).
MAX_WALKERS_ALIVE = 20_000


def expected_walkers_alive(net: PedestrianNetwork, routes: list[Route], demand: DemandConfig,
                           walkers: WalkerConfig) -> float:
    """Walkers in the simulation at the busiest time, by Little's law: sum over routes of
    rate x peak profile factor x route length / the slowest configured speed."""
    peak = max((p.factor for p in demand.profile), default=1.0)
    length = {lk.id: lk.length_m for lk in net.links.values()}
    return float(sum(r.rate_per_s * peak * sum(length[x] for x in r.links)
                     for r in routes) / walkers.speed_min_mps)


def check_demand_size(net: PedestrianNetwork, routes: list[Route], demand: DemandConfig,
                      walkers: WalkerConfig) -> None:
    """Refuse demand that would keep more than :data:`MAX_WALKERS_ALIVE` walkers alive."""
    n = expected_walkers_alive(net, routes, demand, walkers)
    if n > MAX_WALKERS_ALIVE:
        raise InputError(f"demand: rates and profile factors would keep about {n:,.0f} walkers "
                         f"in the simulation at once; at most {MAX_WALKERS_ALIVE:,} are allowed "
                         "(lower demand.rate_per_min, the route rates or the profile factors)")


def link_rates(net: PedestrianNetwork, routes: list[Route]) -> np.ndarray:
    """Base link arrival rates by superposition (paper eq. 2), shape (L,), 1/s."""
    index = {lid: i for i, lid in enumerate(net.link_ids)}
    lam = np.zeros(len(index))
    for r in routes:
        for lid in r.links:
            lam[index[lid]] += r.rate_per_s
    return lam


def walk_edges(net: PedestrianNetwork, route: Route) -> tuple[list[str], bool, bool]:
    """SUMO edges a route walks, and whether its first/last edge is walked backward
    (:meth:`sumo_net.network.PedestrianNetwork.walk_edges`).

    Each link is walked along its chain of pieces, on each piece a pedestrian lane whose edge
    runs FROM->TO when there is one (on a road pair: the sidewalk on the right of the
    shuttle's lane), else backward along a footpath that runs TO->FROM; between two links
    that meet at different junctions of a node cluster, across the cluster's short glue edges.
    """
    return net.walk_edges(route.links)


def _person_lines(net: PedestrianNetwork, routes: list[Route], walkers: WalkerConfig,
                  lane_lengths: dict[str, float], crowd: Crowd) -> list[str]:
    """``<person>`` plans of a drawn crowd (departure order)."""
    plans = [walk_edges(net, r) for r in routes]
    # where each link of a route begins in its walk's edge list
    starts = [_link_starts(net, r) for r in routes]
    index = {lid: i for i, lid in enumerate(net.link_ids)}
    first_pace = [crowd.link_pace_mps[index[r.links[0]]] for r in routes]
    lines = []
    p = crowd.persons
    for row in zip(p["person"], p["route"], p["depart_s"], p["pace_factor"], p["lateral_m"],
                   p["stop_link"], p["stop_frac"], p["stop_s"], strict=True):
        pid, ri, t, f, lat, stop_link, stop_frac, stop_s = row
        edges, back_first, back_last = plans[ri]
        depart = lane_lengths[edges[0]] if back_first else 0.0
        arrive = 0.0 if back_last else lane_lengths[edges[-1]]
        sf = person_speed(f, first_pace[ri], walkers) / walkers.speed_mean_mps
        lines.append(f'    <person id={quoteattr(pid)} depart="{t:.3f}" type="walker" '
                     f'speedFactor="{sf:.6g}" departPos="{depart:.4f}">')
        lat_attr = f'departPosLat="{lat:.3f}"'
        if stop_link < 0:
            lines.append(f'        <walk edges="{" ".join(edges)}" {lat_attr} '
                         f'arrivalPos="{arrive:.4f}"/>')
        else:
            li = routes[ri].links.index(net.link_ids[stop_link])
            lane, j = _walk_lane(net, net.link_ids[stop_link], lane_lengths)
            k = starts[ri][li] + j
            x = _clear_of_loop(stop_frac * lane_lengths[edges[k]], lane_lengths[edges[k]])
            lines.append(f'        <walk edges="{" ".join(edges[:k + 1])}" {lat_attr} '
                         f'arrivalPos="{x:.4f}"/>')
            lines.append(f'        <stop lane="{lane}" startPos="{max(0.0, x - 0.5):.4f}" '
                         f'endPos="{x:.4f}" duration="{stop_s:.3f}" actType="stop"/>')
            lines.append(f'        <walk edges="{" ".join(edges[k:])}" '
                         f'arrivalPos="{arrive:.4f}"/>')
        lines.append("    </person>")
    return lines


#: A stop keeps a walker this far (m) from the middle of its lane, where a stationary counter
#: may stand: its body length plus 0.5 m, one 0.2 s step at the fastest walking speed
#: (2.5 m/s), so that it never passes the loop in the step in which its walk stage ends.
#: Measured on the Helsinki extract (2.1-2.9 m lanes, where 5 % of the lane is 0.1-0.15 m):
#: SUMO's E1 loop did not count walkers whose back passed it in the step their walk ended in.
STOP_CLEAR_M = PERSON_LENGTH_M + 0.5


def _clear_of_loop(x: float, length: float) -> float:
    """A stop position (m) on a lane of ``length`` moved, if needed, to :data:`STOP_CLEAR_M`
    from the lane's middle on its own side (and kept on the lane)."""
    mid = length / 2.0
    if abs(x - mid) < STOP_CLEAR_M:
        x = mid - STOP_CLEAR_M if x < mid else mid + STOP_CLEAR_M
    return min(max(x, 0.0), length)


def _link_starts(net: PedestrianNetwork, route: Route) -> list[int]:
    """Index, in the route's walk (:func:`walk_edges`), of each link's first edge."""
    out = []
    for i, lid in enumerate(route.links):
        before = len(net.walk_edges(route.links[:i + 1])[0])
        out.append(before - len(_walk_path(net, lid)))
    return out


def _walk_path(net: PedestrianNetwork, lid: str) -> tuple[tuple[str, bool], ...]:
    lk = net.link(lid)
    if lk.walk_path:
        return lk.walk_path
    k = lk.lane_forward.index(True) if True in lk.lane_forward else 0
    return ((lane_edge(lk.ped_lanes[k]), lk.lane_forward[k]),)


def _walk_lane(net: PedestrianNetwork, lid: str, lane_lengths: dict[str, float]
               ) -> tuple[str, int]:
    """Where a walker of link ``lid`` may stop: the pedestrian lane it walks on the link's
    longest piece (on a one-piece link, the lane :func:`walk_edges` walks), and that piece's
    position in the link's walk path.

    ``lane_lengths`` maps SUMO edge ids to the length of their pedestrian lane (m).
    """
    lk = net.link(lid)
    path = _walk_path(net, lid)
    j = max(range(len(path)), key=lambda i: (lane_lengths[path[i][0]], -i))
    edge = path[j][0]
    lane = next(x for x in lk.ped_lanes if lane_edge(x) == edge)
    return lane, j


def shuttle_vtype(vtype_id: str, length_m: float, max_speed_mps: float,
                  vclass: str = SHUTTLE_VCLASS) -> str:
    """The shuttle's ``<vType>`` line: a vehicle of ``vclass`` (the network's, default
    :data:`SHUTTLE_VCLASS`), ``length_m`` long (m), at most ``max_speed_mps`` (m/s), with
    :data:`SHUTTLE_ACCEL_MPS2` and :data:`SHUTTLE_DECEL_MPS2`, and no driver imperfection
    (``sigma="0"``)."""
    return (f'    <vType id="{vtype_id}" vClass="{vclass}" length="{length_m:.6g}" '
            f'maxSpeed="{max_speed_mps:.6g}" accel="{SHUTTLE_ACCEL_MPS2:g}" '
            f'decel="{SHUTTLE_DECEL_MPS2:g}" sigma="0" '
            'guiShape="passenger/hatchback" color="0,120,255"/>')


def write_routes_file(
    path, net: PedestrianNetwork, routes: list[Route], demand: DemandConfig,
    walkers: WalkerConfig, duration_s: float, shuttle_length_m: float,
    shuttle_speed_mps: float, lane_lengths: dict[str, float], warmup_s: float = 0.0,
    crowd: Crowd | None = None,
) -> None:
    """Write the SUMO route file: vTypes of walkers and shuttle, and one personFlow per
    route and profile piece (or, given a drawn ``crowd``, its persons one by one: see
    :mod:`campus_scenario.crowd`).

    Profile times count from the end of the warm-up; the warm-up runs at the first piece's
    rate. Walking speed: ``desiredMaxSpeed = mean`` with ``speedFactor = normc(1, sd/mean,
    min/mean, max/mean)``, i.e. a normal distribution truncated to [min, max] m/s.
    """
    w = walkers
    m = w.speed_mean_mps
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<!-- generated by campus-mod: Poisson pedestrians (personFlow period=exp(rate)) -->",
        "<routes>",
        f'    <vType id="walker" vClass="pedestrian" length="{PERSON_LENGTH_M}" '
        f'desiredMaxSpeed="{m:.6g}" '
        f'speedFactor="normc(1,{w.speed_sd_mps / m:.6g},{w.speed_min_mps / m:.6g},'
        f'{w.speed_max_mps / m:.6g})" maxSpeed="{w.speed_max_mps * 1.01:.6g}"/>',
        shuttle_vtype("gem", shuttle_length_m, max(shuttle_speed_mps, 1.0), net.vclass),
    ]
    # cyclists first: their flows begin at 0, before any walker
    lines += cyclist_lines(net, routes, demand, walkers, duration_s, lane_lengths, warmup_s)
    if crowd is not None:
        lines += _person_lines(net, routes, walkers, lane_lengths, crowd)
        lines.append("</routes>")
        path.write_text("\n".join(lines) + "\n")
        return
    flows = []
    for ri, r in enumerate(routes):
        edges, back_first, back_last = walk_edges(net, r)
        depart = lane_lengths[edges[0]] if back_first else 0.0
        arrive = 0.0 if back_last else lane_lengths[edges[-1]]
        for pi, (b, e, f) in enumerate(profile_pieces(demand, duration_s)):
            begin = 0.0 if pi == 0 else b + warmup_s
            flows.append((begin, ri, pi, edges, depart, arrive, r.rate_per_s * f,
                          e + warmup_s))
    for b, ri, pi, edges, depart, arrive, rate, e in sorted(flows, key=lambda x: x[:3]):
        fid = f"r{ri}p{pi}"
        lines.append(
            f'    <personFlow id={quoteattr(fid)} type="walker" begin="{b:.6g}" '
            f'end="{e:.6g}" period="exp({rate:.10g})" departPos="{depart:.4f}">'
        )
        lines.append(f'        <walk edges="{" ".join(edges)}" arrivalPos="{arrive:.4f}"/>')
        lines.append("    </personFlow>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
