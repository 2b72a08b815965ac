"""netconvert builds and the netedit-style round trip."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_net.build import build_network, sumo_binary, write_plain
from sumo_net.net_reader import load_network

pytestmark = pytest.mark.sumo


def _same_graph(a, b):
    assert a.node_ids == b.node_ids
    assert a.link_ids == b.link_ids
    for lid in a.link_ids:
        la, lb = a.link(lid), b.link(lid)
        assert la.length_m == pytest.approx(lb.length_m, abs=0.02)
        assert la.drive_edge == lb.drive_edge
        assert set(la.ped_lanes) == set(lb.ped_lanes)
    for n in a.node_ids:
        assert np.allclose(a.node_xy(n), b.node_xy(n), atol=0.01)
    assert a.drive_successors == b.drive_successors


def test_netconvert_is_the_wheels():
    exe = sumo_binary("netconvert")
    assert (exe.is_file() and "site-packages" in str(exe)) or "sumo" in str(exe.parent.parent)


def test_build_from_sources_reproduces_shipped_mini(tmp_path, mini_net, mini_net_path):
    out = build_network([mini_net_path.parent], tmp_path / "mini.net.xml")
    assert (tmp_path / "mini.poly.xml").is_file()
    _same_graph(load_network(out), mini_net)


def test_netedit_round_trip(tmp_path, mini_net, mini_net_path):
    """Plain output of the built net (what netedit saves as plain XML), rebuilt: same graph."""
    files = write_plain(mini_net_path, tmp_path / "plain" / "p")
    assert any(f.name.endswith(".nod.xml") for f in files)
    (tmp_path / "plain" / "p.poly.xml").write_bytes(
        (mini_net_path.parent / "mini.poly.xml").read_bytes()
    )
    rebuilt = build_network([tmp_path / "plain"], tmp_path / "re" / "re.net.xml")
    _same_graph(load_network(rebuilt), mini_net)


@pytest.mark.slow
def test_campus_round_trip(tmp_path, campus_net, campus_net_path):
    write_plain(campus_net_path, tmp_path / "plain" / "c")
    rebuilt = build_network([tmp_path / "plain"], tmp_path / "re" / "c.net.xml")
    _same_graph(load_network(rebuilt), campus_net)
