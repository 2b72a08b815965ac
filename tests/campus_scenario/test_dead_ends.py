"""Dead ends on a real netconvert network: a two-way road ending at a junction (the shuttle turns
round there) and a one-way road ending at the map edge (outside the shuttle's strongly
connected network: it never starts or drives there)."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from campus_scenario.cli import main
from sumo_net.build import build_network
from sumo_net.net_reader import load_network

pytestmark = pytest.mark.sumo

MINI = Path(__file__).resolve().parents[1] / "data" / "mini"


@pytest.fixture(scope="module")
def dead_end_net(tmp_path_factory) -> Path:
    """The mini map plus a two-way road 3-6 ending at junction 6 and a one-way road 3 -> 7
    ending at junction 7 (both with sidewalks)."""
    src = tmp_path_factory.mktemp("deadend")
    nodes = (MINI / "mini.nod.xml").read_text().replace(
        "</nodes>", '    <node id="6" x="150.00" y="250.00"/>\n'
                    '    <node id="7" x="250.00" y="150.00"/>\n</nodes>')
    road = 'numLanes="1" speed="8.00" sidewalkWidth="2.00"'
    edges = (MINI / "mini.edg.xml").read_text().replace(
        "</edges>", f'    <edge id="3to6" from="3" to="6" {road}/>\n'
                    f'    <edge id="6to3" from="6" to="3" {road}/>\n'
                    f'    <edge id="3to7" from="3" to="7" {road}/>\n</edges>')
    (src / "dead.nod.xml").write_text(nodes)
    (src / "dead.edg.xml").write_text(edges)
    return build_network([src / "dead.nod.xml", src / "dead.edg.xml"], src / "dead.net.xml")


def test_the_one_way_dead_end_is_outside_the_shuttle_network(dead_end_net):
    net = load_network(dead_end_net)
    assert "3->7" in net.links and not net.link("3->7").drivable
    assert "3->7" not in net.drive_links
    assert all("3->7" not in succ for succ in net.drive_successors.values())
    # the two-way dead end is driven in and out: its only way on is the U-turn at 6
    assert net.drive_successors["3->6"] == ("6->3",)
    assert net.drive_reverse_id("3->6") == "6->3"


def test_a_start_on_the_one_way_dead_end_is_refused_in_one_line(dead_end_net, tmp_path,
                                                                capsys):
    scen = tmp_path / "s.toml"
    scen.write_text(f'[scenario]\nmap = "{dead_end_net}"\nduration_s = 60.0\n'
                    '[shuttle]\nstart_links = ["3->7"]\n')
    assert main(["run", str(scen), "--quiet", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err
    assert "shuttle.start_links: '3->7' is not a drive link" in err
    assert not (tmp_path / "o").exists()


def test_the_shuttle_turns_round_at_the_dead_end_and_drives_the_whole_run(dead_end_net,
                                                                          tmp_path):
    scen = tmp_path / "s.toml"
    scen.write_text(f'[scenario]\nmap = "{dead_end_net}"\n'
                    '[shuttle]\nstart_links = ["3->6"]\n')
    out = tmp_path / "o"
    assert main(["run", str(scen), "--duration", "600", "--seed", "2", "--quiet",
                 "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["completed"]
    visits = s["link_visits"]
    assert visits["6->3"] >= 1  # it started into the dead end, turned round and drove out
    assert all(v >= 1 for v in visits.values()) and len(visits) == 12  # and on everywhere
    assert "3->7" not in visits
    poses = pd.read_csv(out / "poses.csv")
    assert len(poses) == round(600 / s["scenario"]["step_s"])  # every step to the end
    # it reached the dead end: within a few metres of junction 6 (150, 250)
    d6 = ((poses["x_m"] - 150.0) ** 2 + (poses["y_m"] - 250.0) ** 2) ** 0.5
    assert d6.min() < 15.0


def test_a_turnaround_open_to_bicycles_only_is_no_way_on_for_the_shuttle(tmp_path):
    """netconvert on OpenStreetMap input restricts some connections to some classes (e.g. a
    turnaround for bicycles only); the shuttle's successors are the connections open to its
    class, so a dead end whose only turnaround is a bicycle's is outside its network (SUMO
    would refuse the route: "No connection between edge '3to6' and edge '6to3'")."""
    nodes = (MINI / "mini.nod.xml").read_text().replace(
        "</nodes>", '    <node id="6" x="150.00" y="250.00"/>\n</nodes>')
    road = 'numLanes="1" speed="8.00" sidewalkWidth="2.00"'
    edges = (MINI / "mini.edg.xml").read_text().replace(
        "</edges>", f'    <edge id="3to6" from="3" to="6" {road}/>\n'
                    f'    <edge id="6to3" from="6" to="3" {road}/>\n</edges>')
    (tmp_path / "d.nod.xml").write_text(nodes)
    (tmp_path / "d.edg.xml").write_text(edges)
    (tmp_path / "d.con.xml").write_text(
        '<connections><connection from="3to6" to="6to3" fromLane="1" toLane="1" '
        'allow="bicycle"/></connections>')
    net_path = build_network([tmp_path / f"d.{k}.xml" for k in ("nod", "edg", "con")],
                             tmp_path / "out" / "d.net.xml")
    assert 'from="3to6" to="6to3"' in net_path.read_text()  # the connection is there
    net = load_network(net_path)
    # into the dead end there is no way on; out of it, no way in: neither is driven
    assert "3->6" in net.links and {"3->6", "6->3"}.isdisjoint(net.drive_links)
    assert len(net.drive_links) == 10 and len(net.shuttle_components()) == 1
