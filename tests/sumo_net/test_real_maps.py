"""Real maps as users bring them, read without a simulation: gzipped networks and polygons,
the shuttle's vehicle class chosen per map (and the error when none drives), the node rule
for maps with lanes too short to count on, shared paths opened at load time, and the
network's own projection.

Maps: tests/data/bologna (a hand-edited SUMO pedestrian network, .net.xml.gz),
tests/data/northwestern (an OpenStreetMap extract of a university campus), tests/data/mini.
"""

from __future__ import annotations

import gzip
import hashlib
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from campus_scenario.cli import main
from sumo_net.errors import InputError
from sumo_net.info import network_summary
from sumo_net.net_reader import load_network
from sumo_net.network import SHUTTLE_VCLASSES
from sumo_net.osm import import_osm
from sumo_net.shared_paths import MIN_PATH_WIDTH_M, open_paths

DATA = Path(__file__).resolve().parents[1] / "data"
BOLOGNA = DATA / "bologna" / "acosta_peds.net.xml.gz"
NORTHWESTERN = DATA / "northwestern" / "northwestern_campus.osm.gz"
MINI = DATA / "mini" / "mini.net.xml"


@pytest.fixture(scope="module")
def northwestern(tmp_path_factory):
    out = tmp_path_factory.mktemp("nu")
    return import_osm(NORTHWESTERN, out).net


@pytest.fixture(scope="module")
def bologna():
    return load_network(BOLOGNA, vclass="auto")


def _roads_only(tmp_path: Path, allow: str) -> Path:
    """The mini map with its road lanes (``disallow="pedestrian"``) given ``allow``."""
    text = MINI.read_text().replace('disallow="pedestrian"', f'allow="{allow}"')
    out = tmp_path / f"mini_{allow.replace(' ', '_') or 'none'}.net.xml"
    out.write_text(text)
    shutil.copyfile(MINI.with_name("mini.poly.xml"), out.with_name(
        out.name.removesuffix(".net.xml") + ".poly.xml"))
    return out


# -- .net.xml.gz and .poly.xml.gz -----------------------------------------------------------
def test_gzipped_network_reads_as_the_plain_file(tmp_path):
    """A .net.xml.gz gives the same network as the plain file (it used to be "malformed
    XML"), and a .poly.xml.gz beside it is its buildings."""
    gz = tmp_path / "mini.net.xml.gz"
    gz.write_bytes(gzip.compress(MINI.read_bytes()))
    (tmp_path / "mini.poly.xml.gz").write_bytes(
        gzip.compress(MINI.with_name("mini.poly.xml").read_bytes()))
    plain, packed = load_network(MINI), load_network(gz)
    assert packed.link_ids == plain.link_ids
    assert [lk.length_m for lk in packed.links.values()] == \
        [lk.length_m for lk in plain.links.values()]
    assert len(packed.buildings) == len(plain.buildings) > 0
    assert sorted(packed.drive_links) == sorted(plain.drive_links)


def test_gzipped_network_errors_are_the_plain_files(tmp_path, fails):
    bad = tmp_path / "bad.net.xml.gz"
    bad.write_bytes(gzip.compress(b"<additional/>"))
    fails(["net", "info", str(bad)], str(bad), "not a SUMO network", "<additional>")
    cut = tmp_path / "cut.net.xml.gz"
    cut.write_bytes(gzip.compress(MINI.read_bytes())[:200])
    fails(["net", "info", str(cut)], str(cut), "not a SUMO network")


def test_net_info_on_a_published_gzipped_network(capsys):
    assert main(["net", "info", str(BOLOGNA)]) == 0
    out = capsys.readouterr().out
    assert "node rule: decisions" in out and "directed links" in out


# -- the shuttle's vehicle class ----------------------------------------------------------------
def test_passenger_only_roads_choose_passenger(tmp_path):
    """Road lanes that allow only ``passenger`` (how authors restrict a road) used to leave
    the shuttle (class delivery) nowhere to drive; ``auto`` picks passenger."""
    net = load_network(_roads_only(tmp_path, "passenger"), vclass="auto")
    assert net.vclass == "passenger"
    assert len(net.drive_links) == 10 and net.drive_note == ""
    fixed = load_network(_roads_only(tmp_path, "passenger"), vclass="delivery")
    assert not fixed.drive_links
    assert "no lane allows it" in fixed.drive_note and "passenger" in fixed.drive_note


def test_auto_class_is_the_first_of_the_largest(tmp_path, bologna):
    """Equal drivable parts: the first class of the stated order; a larger part wins."""
    assert load_network(MINI, vclass="auto").vclass == SHUTTLE_VCLASSES[0]
    # Bologna's bus lanes make the bus's strongly connected part the largest
    assert bologna.vclass == "bus"
    assert network_summary(bologna)["drive_links"] == len(bologna.drive_links) > 100


def test_no_class_drives_names_the_allowed_classes(tmp_path):
    net = load_network(_roads_only(tmp_path, "bicycle"), vclass="auto")
    assert not net.drive_links
    note = net.drive_note
    assert "the map's lanes allow bicycle, pedestrian" in note
    assert all(f"{c}: no lane allows it" in note for c in SHUTTLE_VCLASSES)


def test_no_loop_is_not_blamed_on_the_class(tmp_path):
    """An allowed class on roads without a loop says so (it used to blame the class)."""
    text = MINI.read_text().replace('disallow="pedestrian"', 'allow="bicycle"')
    # one road lane open to passenger: a single one-way edge, no loop
    text = re.sub(r'(<lane id="1to2_1"[^>]*?)allow="bicycle"', r'\1allow="passenger"', text)
    p = tmp_path / "one.net.xml"
    p.write_text(text)
    note = load_network(p, vclass="passenger").drive_note
    assert "no loop" in note and "no lane allows it" not in note


# -- the node rule ----------------------------------------------------------------------------
def test_auto_node_rule_merges_lanes_too_short_to_count(bologna):
    """The authored map has pedestrian lanes of 0.2-0.33 m between junctions (no counter
    counts every walker on them): ``auto`` reads it with ``decisions``, whose links all have
    a lane of at least 1 m; the shipped maps and mini keep ``junctions``."""
    assert bologna.node_rule == "decisions"
    junctions = load_network(BOLOGNA, node_rule="junctions")
    assert min(junctions.lengths_m) < 0.5
    short = [lk for lk in junctions.links.values()
             if max(junctions.lane_lengths_m[x] for x in lk.ped_lanes) < 1.0]
    assert len(short) >= 18
    for lk in bologna.links.values():
        assert max(bologna.lane_lengths_m[x] for x in lk.ped_lanes) >= 1.0, lk.id
    assert load_network(MINI).node_rule == "junctions"


# -- shared paths ---------------------------------------------------------------------------------
def test_shared_paths_open_the_footways_and_leave_the_file(northwestern, tmp_path):
    before = hashlib.sha256(northwestern.read_bytes()).hexdigest()
    roads = load_network(northwestern)
    res = open_paths(northwestern, tmp_path / "nu.paths.net.xml", roads.vclass)
    assert hashlib.sha256(northwestern.read_bytes()).hexdigest() == before
    paths = load_network(res.net, vclass=roads.vclass)
    assert len(paths.links) == len(roads.links)
    assert abs(paths.total_path_length_m - roads.total_path_length_m) < 0.01 * \
        roads.total_path_length_m
    n_roads = sum(lk.drivable for lk in roads.links.values())
    n_paths = sum(lk.drivable for lk in paths.links.values())
    assert n_paths >= 2.5 * n_roads, (n_roads, n_paths)
    assert len(res.opened) > 100 and res.added  # one-way footway edges got their reverse
    # every opened lane is a pedestrian lane at least the minimum width, shared with walkers
    import sumolib

    sn = sumolib.net.readNet(str(res.net))
    for eid in res.opened:
        lanes = [ln for ln in sn.getEdge(eid).getLanes() if roads.vclass in ln.getPermissions()]
        assert lanes and all("pedestrian" in ln.getPermissions() and
                             ln.getWidth() >= MIN_PATH_WIDTH_M for ln in lanes)


def test_narrow_paths_stay_closed(northwestern, tmp_path):
    res = open_paths(northwestern, tmp_path / "n.net.xml", "delivery", min_width_m=2.5)
    assert not res.opened


def test_net_import_shuttle_drive_paths(tmp_path, capsys):
    assert main(["net", "import", str(NORTHWESTERN), "--shuttle-drive", "paths",
                 "-o", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "shared paths:" in out
    net = load_network(tmp_path / "northwestern_campus.net.xml")
    assert sum(lk.drivable for lk in net.links.values()) > 150


# -- the projection ------------------------------------------------------------------------------
def test_projection_is_sumolibs(bologna):
    import sumolib

    sn = sumolib.net.readNet(str(BOLOGNA))
    proj = bologna.projection()
    xy = np.array([[0.0, 0.0], [1234.5, 678.9]])
    lon, lat = proj.to_lonlat(xy[:, 0], xy[:, 1])
    for (x, y), a, b in zip(xy, lon, lat, strict=True):
        ea, eb = sn.convertXY2LonLat(x, y)
        assert a == pytest.approx(ea, abs=1e-9) and b == pytest.approx(eb, abs=1e-9)
    back = np.column_stack(proj.to_xy(lon, lat))
    assert np.allclose(back, xy, atol=1e-6)
    assert load_network(MINI).projection() is None


def test_bad_offset_is_one_line(tmp_path):
    text = BOLOGNA.read_bytes()
    p = tmp_path / "b.net.xml"
    p.write_bytes(re.sub(rb'netOffset="[^"]*"', b'netOffset="a,b"', gzip.decompress(text)))
    with pytest.raises(InputError, match="netOffset"):
        load_network(p).projection()


def test_net_info_says_why_the_shuttle_has_no_drive_link(tmp_path, capsys):
    """``net info`` used to print "0 drive links" and then warn about 4 drive links; it now
    names the classes the lanes allow and that the allowed class's roads form no loop."""
    text = MINI.read_text().replace('disallow="pedestrian"', 'allow="bicycle"')
    text = re.sub(r'(<lane id="1to2_1"[^>]*?)allow="bicycle"', r'\1allow="passenger"', text)
    p = tmp_path / "one.net.xml"
    p.write_text(text)
    assert main(["net", "info", str(p)]) == 0
    out = capsys.readouterr().out
    assert "shuttle            0 drive links" in out
    assert "drive link(s), none" not in out
    assert "the shuttle can drive nowhere (the map's lanes allow bicycle, passenger" in out
    assert "passenger: 1 edge(s), no loop it can drive round" in out
