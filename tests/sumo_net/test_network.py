"""The loader: SUMO .net.xml -> PedestrianNetwork, on the shipped maps and synthetic ones."""

from __future__ import annotations

import numpy as np
import pytest
import sumolib
from shapely.geometry import Point, Polygon

from sumo_net.net_reader import load_network
from sumo_net.network import PedestrianNetwork


def test_mini_map_counts(mini_net):
    assert len(mini_net.nodes) == 5
    assert len(mini_net.links) == 12  # 6 paths, two directions each
    assert len(mini_net.drivable_links) == 10  # the footpath 2-5 is walk-only
    assert {lk.id for lk in mini_net.links.values() if not lk.drivable} == {"2->5", "5->2"}
    assert len(mini_net.buildings) == 2
    assert len(mini_net.walker_components()) == 1
    assert len(mini_net.shuttle_components()) == 1


def test_links_are_oriented_from_to(mini_net):
    for lk in mini_net.links.values():
        start, end = np.asarray(lk.geometry.coords[0]), np.asarray(lk.geometry.coords[-1])
        a, b = mini_net.node_xy(lk.from_node), mini_net.node_xy(lk.to_node)
        # the link starts near FROM and ends near TO (trimmed by the junction's walkingarea)
        assert np.hypot(*(start - a)) < np.hypot(*(start - b))
        assert np.hypot(*(end - b)) < np.hypot(*(end - a))
        rev = mini_net.link(lk.reverse_id)
        assert rev.length_m == pytest.approx(lk.length_m)
        assert np.allclose(rev.geometry.coords[0], lk.geometry.coords[-1])


def test_lengths_match_sumo_lanes(mini_net, mini_net_path):
    net = sumolib.net.readNet(str(mini_net_path))
    for lk in mini_net.links.values():
        lane_lengths = [net.getLane(ln).getLength() for ln in lk.ped_lanes]
        assert lk.length_m == pytest.approx(np.mean(lane_lengths), rel=0.01)


def test_road_pair_gives_one_path_two_links(mini_net):
    lk = mini_net.link("1->2")
    assert set(lk.ped_edges) == {"1to2", "2to1"}
    assert lk.drive_edge == "1to2"
    assert mini_net.link("2->1").drive_edge == "2to1"
    assert lk.path_id == mini_net.link("2->1").path_id
    foot = mini_net.link("5->2")
    assert foot.ped_edges == ("2to5",) and foot.drive_edge is None


def test_no_internal_or_walkingarea_links(mini_net):
    for lk in mini_net.links.values():
        assert not any(e.startswith(":") for e in lk.ped_edges)
        assert ":" not in lk.id


def test_shuttle_successors_are_drivable_and_connected(mini_net):
    for lid, succ in mini_net.drive_successors.items():
        assert succ, f"shuttle stuck at the end of {lid}"
        for s in succ:
            assert mini_net.link(s).drivable
            assert mini_net.link(s).from_node == mini_net.link(lid).to_node


def test_campus_matches_the_paper(campus_net):
    assert len(campus_net.nodes) == 27
    assert len(campus_net.links) == 74
    assert len(campus_net.walker_components()) == 1
    assert len(campus_net.shuttle_components()) == 1
    assert len(campus_net.drivable_links) == 74
    assert "20->22" in campus_net.links and "22->20" in campus_net.links
    lengths = campus_net.lengths_m
    assert np.sum(lengths < 50) >= 4
    assert 25 < lengths.min() and lengths.max() < 260
    assert all(n.isdigit() for n in campus_net.nodes)


def test_campus_buildings_clear_of_paths(campus_net):
    assert len(campus_net.buildings) >= 10
    for b in campus_net.buildings:
        for lk in campus_net.links.values():
            assert b.distance(lk.geometry) > 4.0, (lk.id, b.bounds)


def test_from_polylines_synthetic():
    nodes = {"a": (0, 0), "b": (100, 0), "c": (100, 50)}
    net = PedestrianNetwork.from_polylines(
        nodes, [("a", "b"), ("b", "c", [(100, 0), (120, 25), (100, 50)])],
        drivable=[("a", "b"), ("b", "a")],
        buildings=[Polygon([(10, 10), (20, 10), (20, 20)])],
    )
    assert net.link_ids == ["a->b", "b->a", "b->c", "c->b"]
    assert net.link("b->c").length_m == pytest.approx(2 * np.hypot(20, 25))
    assert net.link("c->b").geometry.coords[0] == (100.0, 50.0)
    assert not net.link("b->c").drivable
    # a dead end for the shuttle: the U-turn is its only move
    assert net.drive_successors["a->b"] == ("b->a",)
    assert net.total_path_length_m == pytest.approx(100 + 2 * np.hypot(20, 25))


def test_buildings_read_beside_net(mini_net):
    assert all(b.is_valid and b.area > 0 for b in mini_net.buildings)
    # a building never covers a link's geometry
    for b in mini_net.buildings:
        assert not any(b.intersects(lk.geometry) for lk in mini_net.links.values())
    assert not Point(mini_net.node_xy("1")).within(mini_net.buildings[0])


def test_explicit_poly_path(mini_net_path, tmp_path):
    poly = tmp_path / "other.poly.xml"
    poly.write_text('<additional><poly id="x" shape="0,0 5,0 5,5 0,5"/></additional>')
    net = load_network(mini_net_path, poly_path=poly)
    assert len(net.buildings) == 1 and net.buildings[0].area == pytest.approx(25)
