"""The paper-level link graph of authored networks: parallel ways, pairs, buildings, drive SCC."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString

from sumo_net.build import build_network
from sumo_net.buildings import clean_buildings, read_building_polygons
from sumo_net.net_reader import load_network


def _write(tmp, nodes: str, edges: str, poly: str | None = None):
    (tmp / "m.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (tmp / "m.edg.xml").write_text(f"<edges>{edges}</edges>")
    if poly is not None:
        (tmp / "m.poly.xml").write_text(f"<additional>{poly}</additional>")
    return build_network([tmp], tmp / "out" / "m.net.xml")


@pytest.mark.sumo
def test_parallel_ways_between_two_junctions_stay_distinct(tmp_path):
    """Two footways A-B, one straight, one bowing 150 m north: two paths, not one averaged
    line 75 m from both (what merging every edge between two junctions did)."""
    net_path = _write(
        tmp_path,
        '<node id="A" x="0" y="0"/><node id="B" x="300" y="0"/><node id="C" x="-100" y="0"/>',
        '<edge id="ab" from="A" to="B" allow="pedestrian" width="2"/>'
        '<edge id="ab2" from="A" to="B" allow="pedestrian" width="2" '
        'shape="0,0 150,150 300,0"/>'
        '<edge id="ca" from="C" to="A" allow="pedestrian" width="2"/>')
    net = load_network(net_path)
    assert net.node_rule == "junctions"
    assert {lk.path_id for lk in net.links.values()} == {"A--B", "A--B~2", "A--C"}
    a, b = net.link("A->B"), net.link("A->B~2")
    assert a.ped_edges == ("ab",) and b.ped_edges == ("ab2",)
    assert a.length_m < b.length_m  # the shortest keeps the plain id
    assert b.geometry.hausdorff_distance(a.geometry) > 140.0
    assert net.link("B->A~2").reverse_id == "A->B~2"
    assert LineString(net.link("B->A~2").geometry.coords[::-1]).equals(b.geometry)
    assert net.graph.edges["A", "B"]["link"] is a
    assert net.walk_edges(["C->A", "A->B~2"])[0] == ["ca", "ab2"]


def test_campus_keeps_its_graph(campus_net):
    assert campus_net.node_rule == "junctions"
    assert (len(campus_net.nodes), len(campus_net.links)) == (27, 74)
    assert len({lk.path_id for lk in campus_net.links.values()}) == 37  # road pairs: one path
    for lk in campus_net.links.values():
        assert len(lk.pieces) == 1 and lk.pieces[0].length_m == lk.length_m
        assert lk.drive_edges == (lk.drive_edge,)
        assert campus_net.drive_link(lk.id).edges == (lk.drive_edge,)
    assert set(campus_net.drive_successors) == set(campus_net.links)


def test_degenerate_and_non_building_polygons(tmp_path):
    """A building clipped to 2 points, one of zero area and a park: the building file still
    loads, with only the good building as occluder (it used to reject the whole file)."""
    f = tmp_path / "b.poly.xml"
    f.write_text(
        '<additional>'
        '<poly id="ok" type="building.yes" shape="0,0 10,0 10,10 0,10"/>'
        '<poly id="cut" type="building" shape="0,0 10,0"/>'
        '<poly id="flat" type="building" shape="0,0 5,0 10,0 0,0"/>'
        '<poly id="dup" type="building" shape="1,1 1,1 2,2"/>'
        '<poly id="park" type="leisure.park" shape="20,20 40,20 40,40"/>'
        '</additional>')
    rep = read_building_polygons(f)
    assert rep.kept_ids == ["ok"] and rep.degenerate == ["cut", "flat", "dup"]
    assert rep.not_buildings == 1
    assert "3 degenerate building outline(s) dropped" in rep.warnings(f)[0]
    assert clean_buildings(f) == (1, 3)
    assert read_building_polygons(f).kept_ids == ["ok"]


@pytest.mark.sumo
def test_shuttle_keeps_to_its_largest_strongly_connected_component(tmp_path):
    """A two-way square of roads plus a one-way stub into a dead end: the stub is no drive
    link for the shuttle (it would leave the simulation there) and a warning names it."""
    sq = [("A", 0, 0), ("B", 100, 0), ("C", 100, 100), ("D", 0, 100), ("E", 200, 0)]
    nodes = "".join(f'<node id="{n}" x="{x}" y="{y}"/>' for n, x, y in sq)
    edges = ""
    for a, b in (("A", "B"), ("B", "C"), ("C", "D"), ("D", "A")):
        for f, t in ((a, b), (b, a)):
            edges += f'<edge id="{f}{t}" from="{f}" to="{t}" numLanes="1" sidewalkWidth="2"/>'
    edges += '<edge id="BE" from="B" to="E" numLanes="1" sidewalkWidth="2"/>'
    net = load_network(_write(tmp_path, nodes, edges))
    assert "B->E" in net.links and not net.link("B->E").drivable
    assert "B->E" not in net.drive_links
    assert len(net.shuttle_components()) == 1
    assert any("outside the shuttle's largest strongly connected" in w and "B->E" in w
               for w in net.warnings)
    assert all("B->E" not in s for s in net.drive_successors.values())
