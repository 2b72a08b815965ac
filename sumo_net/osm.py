"""OpenStreetMap extract -> SUMO pedestrian network and building occluders (``net import``).

The map source ``osm`` of :data:`sumo_net.map_sources.MAP_SOURCES` (:class:`OsmMapSource`).
Steps (each a function, :func:`import_osm` runs them all):

1. :func:`write_osm_xml` reads ``.osm``, ``.osm.gz`` or ``.osm.pbf`` (pbf through pyosmium,
   the optional extra ``campus-mod[osm]``) and writes the plain OSM XML that netconvert and
   polyconvert read, cropped to ``--bbox`` when one is given. Cropping keeps the nodes inside
   the box; an open way keeps its runs of inside nodes (a way that leaves and re-enters the box
   becomes one way per run, the later runs numbered ``id * 1000 + k``); a closed way (an area:
   building, square) that has a node inside is kept whole, so buildings at the edge of the box
   keep their real outline; relations keep their kept members.
2. netconvert with SUMO's OSM typemaps plus its pedestrian typemap (sidewalks on every road
   class that has them in cities) and the options SUMO documents for pedestrian imports:
   ``--osm.sidewalks`` (sidewalk tags), ``--osm.crossings`` (mapped crossings),
   ``--crossings.guess``, ``--walkingareas``; the defaults of SUMO's ``osmBuild.py``
   (``--geometry.remove --junctions.join --tls.guess-signals --tls.discard-simple --tls.join``)
   and ``--keep-edges.components 1 --remove-edges.isolated`` (one connected network).
   ``PROJ_DATA`` points at the wheel's ``data/proj``: without it the wheel's netconvert crashes
   (segmentation fault) on OSM input when it projects the coordinates.
3. polyconvert on the same extract with only the building types of SUMO's polygon typemap, so
   parks, land use and water are never sensor occluders; outlines with fewer than 3 distinct
   points or zero area (clipped or broken buildings) are dropped and counted.

The drive network is not cut: :func:`sumo_net.net_reader.load_network` restricts the shuttle to
the largest strongly connected component of the drivable links and ``net info`` reports it.
"""

from __future__ import annotations

import gzip
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, TextIO
from xml.sax.saxutils import quoteattr

from sumo_net.build import sumo_binary
from sumo_net.errors import InputError
from sumo_net.map_sources import ConvertedMap, ImportOptions

#: Input names the importer accepts.
OSM_SUFFIXES: tuple[str, ...] = (".osm", ".osm.xml", ".osm.gz", ".osm.xml.gz", ".osm.pbf")

#: SUMO typemaps (under ``SUMO_HOME/data/typemap``) for the network: the base OSM map and the
#: pedestrian one that adds sidewalks to the road classes of a city (SUMO's osmWebWizard
#: uses the same pair for pedestrians).
NET_TYPEMAPS: tuple[str, ...] = ("osmNetconvert.typ.xml", "osmNetconvertPedestrians.typ.xml")

#: netconvert options of a pedestrian OSM import (SUMO's documented pedestrian options plus
#: the defaults of its osmBuild.py tool).
IMPORT_OPTIONS: tuple[str, ...] = (
    "--osm.sidewalks",
    "--osm.crossings",
    "--crossings.guess",
    "--walkingareas",
    "--geometry.remove",
    "--junctions.join",
    "--tls.guess-signals",
    "--tls.discard-simple",
    "--tls.join",
    "--keep-edges.components", "1",
    "--remove-edges.isolated",
    "--output.original-names",
    "--output.street-names",
    "--no-warnings",
)

#: Ids of split way pieces: piece k >= 1 of way w gets ``w * SPLIT_ID_FACTOR + k``.
SPLIT_ID_FACTOR = 1000


@dataclass(frozen=True)
class BBox:
    """A geographic box in degrees (WGS84)."""

    west: float
    south: float
    east: float
    north: float

    @classmethod
    def parse(cls, text: str) -> BBox:
        """``"W,S,E,N"`` in degrees -> BBox (InputError naming the field otherwise)."""
        parts = [p.strip() for p in str(text).split(",")]
        try:
            w, s, e, n = (float(p) for p in parts)
        except ValueError:
            raise InputError(f"--bbox {text!r}: expected W,S,E,N as four numbers in degrees "
                             "(e.g. 24.946,60.171,24.951,60.174)") from None
        if not (-180 <= w < e <= 180 and -90 <= s < n <= 90):
            raise InputError(f"--bbox {text!r}: expected W < E within [-180, 180] and S < N "
                             "within [-90, 90] (degrees)")
        return cls(w, s, e, n)

    def contains(self, lon: float, lat: float) -> bool:
        """Whether a point (degrees) lies in the box (edges included)."""
        return self.west <= lon <= self.east and self.south <= lat <= self.north

    def __str__(self) -> str:
        return f"{self.west:g},{self.south:g},{self.east:g},{self.north:g}"


@dataclass
class CropStats:
    """What :func:`write_osm_xml` kept."""

    nodes: int = 0
    ways: int = 0
    relations: int = 0
    ways_split: int = 0
    ways_dropped: int = 0


# -- reading OSM ---------------------------------------------------------------------------------
# Elements are plain tuples, the same from XML and from pbf:
#   ("node", id, lon, lat, tags), ("way", id, refs, tags), ("relation", id, members, tags)
# with tags a list of (key, value) and members a list of (type, ref, role).
Element = tuple[Any, ...]


def _osm_kind(path: Path) -> str:
    name = path.name.lower()
    if name.endswith(".osm.pbf") or name.endswith(".pbf"):
        return "pbf"
    if name.endswith(".gz"):
        return "gz"
    if name.endswith(".osm") or name.endswith(".xml"):
        return "xml"
    raise InputError(f"{path}: expected an OpenStreetMap file ending in "
                     f"{', '.join(OSM_SUFFIXES)}")


def _iter_xml(path: Path, kind: str) -> Iterator[Element]:
    opener = gzip.open if kind == "gz" else open
    try:
        with opener(path, "rb") as fh:
            tags: list[tuple[str, str]] = []
            refs: list[int] = []
            members: list[tuple[str, int, str]] = []
            root_seen = False
            for ev, el in ET.iterparse(fh, events=("start", "end")):
                if ev == "start":
                    if not root_seen:
                        root_seen = True
                        if el.tag != "osm":
                            raise InputError(f"{path}: not an OpenStreetMap file (root element "
                                             f"<{el.tag}>, expected <osm>)")
                    if el.tag in ("node", "way", "relation"):
                        tags, refs, members = [], [], []
                    continue
                tag = el.tag
                if tag == "tag":
                    tags.append((el.get("k", ""), el.get("v", "")))
                elif tag == "nd":
                    refs.append(int(el.get("ref", "0")))
                elif tag == "member":
                    members.append((el.get("type", ""), int(el.get("ref", "0")),
                                    el.get("role", "")))
                elif tag == "node":
                    yield ("node", int(el.get("id", "0")), float(el.get("lon", "nan")),
                           float(el.get("lat", "nan")), tags)
                    el.clear()
                elif tag == "way":
                    yield ("way", int(el.get("id", "0")), refs, tags)
                    el.clear()
                elif tag == "relation":
                    yield ("relation", int(el.get("id", "0")), members, tags)
                    el.clear()
    except ET.ParseError as exc:
        raise InputError(f"{path}: not a readable OpenStreetMap file (XML error: {exc})") from None
    except (OSError, EOFError) as exc:  # gzip: not a gzip file / truncated
        raise InputError(f"{path}: not a readable OpenStreetMap file ({exc})") from None
    except ValueError as exc:
        raise InputError(f"{path}: not a readable OpenStreetMap file (bad number: {exc})") \
            from None


_MEMBER_TYPES = {"n": "node", "w": "way", "r": "relation"}


def _iter_pbf(path: Path) -> Iterator[Element]:
    try:
        import osmium
    except ImportError:
        raise InputError(f"{path}: reading .osm.pbf needs pyosmium: pip install "
                         "'campus-mod[osm]' (or convert it to .osm first)") from None
    try:
        for obj in osmium.FileProcessor(str(path)):
            tags = [(t.k, t.v) for t in obj.tags]
            if obj.is_node():
                loc = obj.location
                if not loc.valid():
                    continue
                yield ("node", obj.id, loc.lon, loc.lat, tags)
            elif obj.is_way():
                yield ("way", obj.id, [n.ref for n in obj.nodes], tags)
            elif obj.is_relation():
                yield ("relation", obj.id, [(_MEMBER_TYPES.get(m.type, m.type), m.ref, m.role)
                                            for m in obj.members],
                       tags)
    except RuntimeError as exc:  # osmium's reader errors (not a pbf, truncated)
        raise InputError(f"{path}: not a readable OpenStreetMap pbf ({exc})") from None


def iter_osm(path: str | Path) -> Iterator[Element]:
    """Nodes, ways and relations of an OSM file, in file order (see ``Element``)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file (expected an OpenStreetMap .osm/.osm.gz/.osm.pbf)")
    kind = _osm_kind(path)
    return _iter_pbf(path) if kind == "pbf" else _iter_xml(path, kind)


# -- writing cropped OSM XML ---------------------------------------------------------------------
def _tags_xml(tags: list[tuple[str, str]]) -> str:
    return "".join(f"\n    <tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags)


def _write_way(out: TextIO, wid: int, refs: list[int], tags: list[tuple[str, str]]) -> None:
    nds = "".join(f'\n    <nd ref="{r}"/>' for r in refs)
    out.write(f'  <way id="{wid}" version="1">{nds}{_tags_xml(tags)}\n  </way>\n')


def _runs(refs: list[int], inside: set[int]) -> list[list[int]]:
    runs: list[list[int]] = []
    cur: list[int] = []
    for r in refs:
        if r in inside:
            cur.append(r)
        elif cur:
            runs.append(cur)
            cur = []
    if cur:
        runs.append(cur)
    return [r for r in runs if len(r) >= 2]


def write_osm_xml(src: str | Path, dst: str | Path, bbox: BBox | None = None) -> CropStats:
    """Write ``src`` as plain OSM XML to ``dst``, cropped to ``bbox`` (see the module notes).

    Parameters
    ----------
    src : str or Path
        ``.osm``, ``.osm.gz`` or ``.osm.pbf``.
    dst : str or Path
        The ``.osm`` to write.
    bbox : BBox, optional
        Keep only what lies in the box.

    Returns
    -------
    CropStats
        Counts of what was written.

    Raises
    ------
    InputError
        Unreadable input, pbf without pyosmium, nothing inside the box.
    """
    src, dst = Path(src), Path(dst)
    inside: set[int] = set()
    keep_nodes: set[int] | None = None
    if bbox is not None:
        # pass 1: which nodes are inside, and the whole outline of every area that reaches in
        extra: set[int] = set()
        for el in iter_osm(src):
            if el[0] == "node":
                if bbox.contains(el[2], el[3]):
                    inside.add(el[1])
            elif el[0] == "way":
                refs = el[2]
                if len(refs) >= 4 and refs[0] == refs[-1] and any(r in inside for r in refs):
                    extra.update(refs)
            else:
                break
        if not inside:
            raise InputError(f"{src}: no node inside --bbox {bbox} (the extract covers "
                             "other coordinates?)")
        keep_nodes = inside | extra
    stats = CropStats()
    kept_ways: set[int] = set()
    with open(dst, "w", encoding="utf-8") as out:
        out.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                  '<osm version="0.6" generator="campus-mod net import">\n')
        if bbox is not None:
            out.write(f'  <bounds minlat="{bbox.south}" minlon="{bbox.west}" '
                      f'maxlat="{bbox.north}" maxlon="{bbox.east}"/>\n')
        for el in iter_osm(src):
            kind = el[0]
            if kind == "node":
                _, nid, lon, lat, tags = el
                if keep_nodes is not None and nid not in keep_nodes:
                    continue
                body = _tags_xml(tags)
                end = f">{body}\n  </node>\n" if body else "/>\n"
                out.write(f'  <node id="{nid}" version="1" lat="{lat:.7f}" lon="{lon:.7f}"{end}')
                stats.nodes += 1
            elif kind == "way":
                _, wid, refs, tags = el
                if keep_nodes is None:
                    pieces = [refs]
                elif len(refs) >= 4 and refs[0] == refs[-1]:
                    pieces = [refs] if any(r in inside for r in refs) else []
                else:
                    pieces = _runs(refs, inside)
                if not pieces:
                    stats.ways_dropped += keep_nodes is not None
                    continue
                if len(pieces) > SPLIT_ID_FACTOR - 1:
                    pieces = pieces[: SPLIT_ID_FACTOR - 1]
                stats.ways_split += len(pieces) > 1
                for k, piece in enumerate(pieces):
                    pid = wid if k == 0 else wid * SPLIT_ID_FACTOR + k
                    _write_way(out, pid, piece, tags)
                    kept_ways.add(pid)
                    stats.ways += 1
            else:
                _, rid, members, tags = el
                if keep_nodes is not None:
                    members = [m for m in members
                               if (m[0] == "way" and m[1] in kept_ways)
                               or (m[0] == "node" and m[1] in keep_nodes)]
                    if not members:
                        continue
                mem = "".join(f"\n    <member type={quoteattr(t)} ref=\"{r}\" "
                              f"role={quoteattr(role)}/>" for t, r, role in members)
                out.write(f'  <relation id="{rid}" version="1">{mem}{_tags_xml(tags)}\n'
                          "  </relation>\n")
                stats.relations += 1
        out.write("</osm>\n")
    return stats


# -- netconvert / polyconvert ----------------------------------------------------------------------
def _sumo_data_dir(*parts: str) -> Path:
    import sumo

    return Path(sumo.SUMO_HOME, "data", *parts)


def osm_env() -> dict[str, str]:
    """Environment for netconvert/polyconvert on OSM input: SUMO_HOME and PROJ_DATA (the
    wheel's proj database; without it the wheel's netconvert segfaults projecting OSM)."""
    import sumo

    env = dict(os.environ)
    env["SUMO_HOME"] = str(sumo.SUMO_HOME)
    proj = _sumo_data_dir("proj")
    env["PROJ_DATA"] = str(proj)
    env["PROJ_LIB"] = str(proj)  # the name older PROJ releases read
    return env


class _Crashed(InputError):
    """netconvert/polyconvert died from a signal (a crash, not an input error it reported)."""


def _run(cmd: list[str], what: Path, tool: str) -> None:
    res = subprocess.run(cmd, capture_output=True, text=True, env=osm_env(), check=False)
    if res.returncode < 0:
        raise _Crashed(f"{what}: {tool} crashed (signal {-res.returncode}); try a smaller "
                       "--bbox or another extract")
    if res.returncode != 0:
        errors = [ln.strip() for ln in (res.stderr + res.stdout).splitlines()
                  if ln.startswith("Error")]
        msg = " ".join(errors) or (res.stderr.strip().splitlines() or [f"exit "
                                                                      f"{res.returncode}"])[-1]
        raise InputError(f"{what}: {tool} failed: {msg}")


def building_typemap(dst: Path) -> Path:
    """Write a polyconvert typemap with only the building types of SUMO's OSM typemap."""
    src = _sumo_data_dir("typemap", "osmPolyconvert.typ.xml")
    root = ET.parse(src).getroot()
    keep = [el for el in root.iter("polygonType")
            if el.get("id", "").split(".")[0] in ("building", "building:part")]
    if not any(el.get("id") == "building" for el in keep):  # pragma: no cover - SUMO's file
        keep.append(ET.Element("polygonType", {"id": "building", "name": "building",
                                               "layer": "-1"}))
    out = ET.Element("polygonTypes")
    out.extend(keep)
    ET.ElementTree(out).write(dst, encoding="UTF-8", xml_declaration=True)
    return dst


@dataclass
class ImportResult:
    """What :func:`import_osm` wrote and dropped."""

    net: Path
    poly: Path | None
    crop: CropStats
    buildings: int = 0
    buildings_dropped: int = 0
    warnings: list[str] = field(default_factory=list)


def _output_paths(src: Path, out: Path) -> tuple[Path, Path]:
    if out.name.endswith(".net.xml"):
        net = out
    elif out.suffix:
        raise InputError(f"{out}: the output must be a directory or end in .net.xml")
    else:
        stem = src.name
        for suf in sorted(OSM_SUFFIXES, key=len, reverse=True):
            if stem.lower().endswith(suf):
                stem = stem[: -len(suf)]
                break
        net = out / f"{stem or 'map'}.net.xml"
    return net, net.with_name(net.name.removesuffix(".net.xml") + ".poly.xml")


def import_osm(src: str | Path, out: str | Path, bbox: BBox | None = None,
               buildings: bool = True) -> ImportResult:
    """Import an OSM extract as a SUMO pedestrian network (+ building occluders).

    Parameters
    ----------
    src : str or Path
        ``.osm``, ``.osm.gz`` or ``.osm.pbf``.
    out : str or Path
        A directory (``NAME.net.xml`` is written in it, NAME from ``src``) or ``X.net.xml``.
        Buildings go to ``X.poly.xml`` beside the network, where :func:`load_network` finds
        them.
    bbox : BBox, optional
        Crop to this box first.
    buildings : bool
        Also write the buildings.

    Returns
    -------
    ImportResult

    Raises
    ------
    InputError
        Bad input, pbf without pyosmium, netconvert/polyconvert errors (one line each).
        Nothing is left behind on failure.
    """
    from sumo_net.buildings import clean_buildings

    src, out = Path(src), Path(out)
    _osm_kind(src)
    if not src.is_file():
        raise InputError(f"{src}: no such file (expected an OpenStreetMap .osm/.osm.gz/.osm.pbf)")
    net_path, poly_path = _output_paths(src, out)
    net_path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=net_path.parent, prefix=".import-") as tmp_s:
        tmp = Path(tmp_s)
        osm_xml = tmp / "extract.osm"
        crop = write_osm_xml(src, osm_xml, bbox)
        tmp_net = tmp / net_path.name
        typemaps = ",".join(str(_sumo_data_dir("typemap", t)) for t in NET_TYPEMAPS)
        cmd = [str(sumo_binary("netconvert")), "--osm-files", str(osm_xml), "--type-files",
               typemaps, *IMPORT_OPTIONS, "-o", str(tmp_net)]
        warnings: list[str] = []
        try:
            _run(cmd, src, "netconvert")
        except _Crashed:
            # netconvert 1.28 segfaults with --osm.crossings on some extracts: import without
            # the mapped crossing nodes (crossings are still guessed at every junction)
            _run([c for c in cmd if c != "--osm.crossings"], src, "netconvert")
            warnings.append("netconvert crashed importing OSM crossing nodes "
                            "(--osm.crossings); imported without them, crossings guessed")
        if not tmp_net.is_file():
            raise InputError(f"{src}: netconvert wrote no network (nothing walkable in the "
                             "extract?)")
        text = tmp_net.read_text()
        tmp_net.write_text(text.replace(str(tmp_net), net_path.name, 1)
                           .replace(str(osm_xml), src.name))
        result = ImportResult(net=net_path, poly=None, crop=crop, warnings=warnings)
        tmp_poly = tmp / poly_path.name
        if buildings:
            tm = building_typemap(tmp / "buildings.typ.xml")
            _run([str(sumo_binary("polyconvert")), "--osm-files", str(osm_xml), "-n",
                  str(tmp_net), "--type-file", str(tm), "--osm.keep-full-type",
                  "--no-warnings", "-o", str(tmp_poly)], src, "polyconvert")
            if tmp_poly.is_file():
                result.buildings, result.buildings_dropped = clean_buildings(tmp_poly)
        os.replace(tmp_net, net_path)
        if buildings and tmp_poly.is_file():
            os.replace(tmp_poly, poly_path)
            result.poly = poly_path
    return result


def format_import(result: ImportResult) -> str:
    """Text of what :func:`import_osm` wrote, before the ``net info`` summary."""
    c = result.crop
    lines = [
        f"wrote {result.net}" + (f" and {result.poly}" if result.poly else ""),
        f"extract            {c.nodes} nodes, {c.ways} ways, {c.relations} relations"
        + (f" ({c.ways_split} ways split at the box edge)" if c.ways_split else ""),
        f"buildings kept     {result.buildings} (degenerate dropped: {result.buildings_dropped})",
    ]
    lines.extend(f"import warning     {w}" for w in result.warnings)
    return "\n".join(lines)


class OsmMapSource:
    """OpenStreetMap extract (``.osm``, ``.osm.gz``, ``.osm.pbf``) -> pedestrian network and
    buildings, by :func:`import_osm`."""

    #: OSM_SUFFIXES, then the bare endings the reader also takes (OSM XML and pbf files are
    #: often saved without ``.osm``; a source registered for a longer suffix wins over these).
    suffixes: ClassVar[tuple[str, ...]] = (*OSM_SUFFIXES, ".xml", ".gz", ".pbf")

    def convert(self, inputs: Sequence[Path], out: Path,
                options: ImportOptions) -> ConvertedMap:
        """Import the one extract of ``inputs`` (see :func:`import_osm`), cropped to
        ``options.bbox`` when given."""
        bbox = BBox.parse(options.bbox) if options.bbox else None
        if len(inputs) != 1:
            raise InputError(f"{', '.join(map(str, inputs))}: give one OpenStreetMap extract "
                             f"(got {len(inputs)} files)")
        result = import_osm(inputs[0], out, bbox=bbox, buildings=options.buildings)
        return ConvertedMap(result.net, result.poly, format_import(result))
