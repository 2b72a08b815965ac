"""Map sources: ``net import`` picks the converter by the input's suffix, and a user's own
source (one class, one registration line) works through the whole command line."""

from __future__ import annotations

import json
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import ClassVar

import pytest

from campus_scenario.cli import main
from sumo_net.build import build_network
from sumo_net.errors import InputError
from sumo_net.map_sources import (
    MAP_SOURCES,
    ConvertedMap,
    ImportOptions,
    import_map,
    output_paths,
    source_for,
)


class ToyMapSource:
    """Toy map: ``node ID X Y`` and ``path A B`` lines (m), via plain XML and netconvert."""

    suffixes: ClassVar[tuple[str, ...]] = (".toy",)

    def convert(self, inputs: Sequence[Path], out: Path,
                options: ImportOptions) -> ConvertedMap:
        if options.bbox:
            raise InputError(f"{inputs[0]}: a toy map has no geographic coordinates (--bbox)")
        net, _poly = output_paths(inputs[0], out, self.suffixes)
        nodes, paths = [], []
        for n, line in enumerate(inputs[0].read_text().splitlines(), 1):
            f = line.split()
            if f[:1] == ["node"] and len(f) == 4:
                nodes.append(f'<node id="{f[1]}" x="{float(f[2])}" y="{float(f[3])}"/>')
            elif f[:1] == ["path"] and len(f) == 3:
                # footpaths the shuttle may drive too (one way, in the file's direction)
                paths.append(f'<edge id="{f[1]}to{f[2]}" from="{f[1]}" to="{f[2]}" '
                             'allow="pedestrian delivery" width="3"/>')
            elif f and not f[0].startswith("#"):
                raise InputError(f"{inputs[0]}:{n}: expected 'node ID X Y' or 'path A B'")
        with tempfile.TemporaryDirectory() as tmp:
            (Path(tmp) / "toy.nod.xml").write_text(f"<nodes>{''.join(nodes)}</nodes>")
            (Path(tmp) / "toy.edg.xml").write_text(f"<edges>{''.join(paths)}</edges>")
            build_network([tmp], net)
        return ConvertedMap(net, None, f"toy map: {len(nodes)} nodes, {len(paths)} paths")


# a square ring the shuttle drives round, and a spoke to a dead end
TOY = """# toy campus
node a 0 0
node b 120 0
node c 120 120
node d 0 120
node e 200 0
path a b
path b c
path c d
path d a
path b e
"""


@pytest.fixture
def toy_source() -> Iterator[None]:
    MAP_SOURCES.register("toy", ToyMapSource)
    yield
    MAP_SOURCES.unregister("toy")


def test_osm_is_a_registered_source():
    from sumo_net.osm import OSM_SUFFIXES, OsmMapSource

    assert MAP_SOURCES.names()[0] == "osm"
    assert MAP_SOURCES.get("osm") is OsmMapSource
    summary = MAP_SOURCES.entries()[0].summary
    assert all(s in summary for s in OSM_SUFFIXES)  # the help lists what the source reads
    for name in ("a.osm", "a.OSM.GZ", "a.osm.xml.gz", "a.osm.pbf", "a.xml", "a.pbf"):
        assert source_for(Path(name))[0] == "osm"


def test_unknown_suffix_lists_the_sources(toy_source, fails, tmp_path):
    (tmp_path / "x.txt").write_text("hello")
    err = fails(["net", "import", str(tmp_path / "x.txt"), "-o", str(tmp_path)],
                "x.txt", "no map source", ".osm.pbf", ".toy", "sources: osm, toy")
    assert "Traceback" not in err
    with pytest.raises(InputError, match="a toy file among osm inputs"):
        import_map([tmp_path / "a.osm", tmp_path / "b.toy"], tmp_path)


def test_help_lists_the_registered_sources(toy_source, capsys):
    with pytest.raises(SystemExit):
        main(["net", "import", "--help"])
    out = capsys.readouterr().out
    assert "osm " in out and "OpenStreetMap" in out
    assert "toy " in out and "Toy map" in out


def test_output_paths(tmp_path):
    assert output_paths(Path("m/Site.Toy"), tmp_path, (".toy",)) == (
        tmp_path / "Site.net.xml", tmp_path / "Site.poly.xml")
    assert output_paths(Path("x.toy"), tmp_path / "n.net.xml", (".toy",))[0] == \
        tmp_path / "n.net.xml"
    with pytest.raises(InputError, match=r"directory or end in \.net\.xml"):
        output_paths(Path("x.toy"), tmp_path / "n.xml", (".toy",))


@pytest.mark.sumo
def test_a_toy_source_imports_and_runs_through_the_cli(toy_source, tmp_path, capsys):
    src = tmp_path / "campus.toy"
    src.write_text(TOY)
    out = tmp_path / "net"
    assert main(["net", "import", str(src), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "toy map: 5 nodes, 5 paths" in printed and "directed links     10" in printed
    net_file = out / "campus.net.xml"
    assert main(["net", "info", str(net_file), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert (info["nodes"], info["links"], info["paths"]) == (5, 10, 5)
    assert info["walker_strongly_connected"]
    assert info["drive_links"] == 4  # the ring, driven one way; the spoke is a dead end

    run_dir = tmp_path / "run"
    assert main(["run", "--net", str(net_file), "--duration", "60", "--seed", "3",
                 "--out", str(run_dir), "--quiet"]) == 0
    capsys.readouterr()
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["seed"] == 3
    assert (run_dir / "estimates.csv").read_text().count("\n") > 10


def test_a_toy_source_reports_bad_lines(toy_source, fails, tmp_path):
    src = tmp_path / "bad.toy"
    src.write_text("node a 0 0\nroad a b\n")
    fails(["net", "import", str(src), "-o", str(tmp_path)], "bad.toy:2", "'path A B'")
    fails(["net", "import", str(src), "--bbox", "1,2,3,4", "-o", str(tmp_path)], "--bbox")
    assert not list(tmp_path.glob("*.net.xml"))
