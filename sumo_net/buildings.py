"""Building polygons of a SUMO ``.poly.xml``: the static occluders of the shuttle's sensors.

A polygon file (netedit's, polyconvert's from OpenStreetMap, or hand-written) may hold parks,
land use and water beside the buildings, and outlines that cannot occlude anything (fewer than
three distinct points, zero area). :func:`read_building_polygons` keeps the buildings as valid
shapely polygons (map frame, m) and reports what it dropped; :func:`clean_buildings` rewrites
a file with only those (``net import`` does, so the file on disk is what the run uses).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import shapely
from shapely.geometry import Polygon

from sumo_net.errors import InputError
from sumo_net.net_files import open_xml


def is_building_type(poly_type: str) -> bool:
    """Whether a SUMO polygon ``type`` is a building (an occluder).

    Untyped polygons (hand-written files) count as buildings; otherwise the type must be
    ``building`` or start with ``building.`` / ``building:`` (polyconvert's OSM types, e.g.
    ``building.university`` with ``--osm.keep-full-type``). Parks, land use, water ... are not.
    """
    t = poly_type.strip()
    return t == "" or t == "building" or t.startswith(("building.", "building:"))


@dataclass
class BuildingReport:
    """What :func:`read_building_polygons` kept and why it dropped the rest."""

    kept: list[Polygon] = field(default_factory=list)
    kept_ids: list[str] = field(default_factory=list)
    degenerate: list[str] = field(default_factory=list)
    not_buildings: int = 0

    def warnings(self, path: Path) -> list[str]:
        """Lines for ``net info``."""
        out = []
        if self.degenerate:
            ids = ", ".join(self.degenerate[:5]) + (" ..." if len(self.degenerate) > 5 else "")
            out.append(f"{path.name}: {len(self.degenerate)} degenerate building outline(s) "
                       f"dropped (< 3 distinct points or zero area: {ids})")
        if self.not_buildings:
            out.append(f"{path.name}: {self.not_buildings} polygon(s) that are not buildings "
                       "ignored (not occluders)")
        return out


def read_building_polygons(path: Path) -> BuildingReport:
    """Read the building polygons of a SUMO ``.poly.xml``, dropping what cannot occlude.

    Parameters
    ----------
    path : Path
        Additional file with ``<poly>`` elements (map frame, m).

    Returns
    -------
    BuildingReport
        Buildings (:func:`is_building_type`) with at least three distinct points and a
        positive area, as valid polygons (open outlines are closed, self-intersecting ones
        repaired by ``shapely.make_valid``); the ids of dropped degenerate outlines; how many
        other polygons (parks, land use) were skipped.

    Raises
    ------
    InputError
        Missing or unreadable file, a shape that is not ``x,y`` numbers.
    """
    if not path.is_file():
        raise InputError(f"{path}: no such file (expected a SUMO .poly.xml)")
    try:
        with open_xml(path) as f:
            root = ET.parse(f).getroot()
    except ET.ParseError as exc:
        raise InputError(f"{path}: unreadable polygon file (XML error: {exc})") from None
    except (OSError, EOFError) as exc:  # a truncated or corrupt gzip stream
        raise InputError(f"{path}: unreadable polygon file (gzip data: {exc})") from None
    if root.tag != "additional":
        raise InputError(
            f"{path}: not a SUMO polygon file (root element <{root.tag}>, expected <additional>)"
        )
    rep = BuildingReport()
    for el in root.iter("poly"):
        pid = el.get("id", "?")
        if not is_building_type(el.get("type", "")):
            rep.not_buildings += 1
            continue
        try:
            pts = [tuple(float(c) for c in p.split(",")[:2]) for p in el.get("shape", "").split()]
        except ValueError:
            raise InputError(
                f"{path}: poly {pid!r} field 'shape': expected 'x,y x,y ...' numbers"
            ) from None
        if len(set(pts)) < 3 or any(len(p) != 2 for p in pts):
            rep.degenerate.append(pid)
            continue
        poly = shapely.make_valid(Polygon(pts))
        parts = [poly] if poly.geom_type == "Polygon" else [
            g for g in getattr(poly, "geoms", []) if g.geom_type == "Polygon"]
        parts = [g for g in parts if not g.is_empty and g.area > 0.0]
        if not parts:
            rep.degenerate.append(pid)
            continue
        rep.kept.extend(parts)
        rep.kept_ids.extend([pid] * len(parts))
    return rep


def read_buildings(path: Path) -> list[Polygon]:
    """Building polygons of a SUMO ``.poly.xml`` (see :func:`read_building_polygons`)."""
    return read_building_polygons(path).kept


def clean_buildings(path: Path) -> tuple[int, int]:
    """Rewrite a ``.poly.xml`` in place with only its usable building polygons.

    Returns
    -------
    kept, dropped : int
        Building ``<poly>`` elements kept, and degenerate ones dropped (other polygon types are
        removed too but not counted as dropped buildings).
    """
    rep = read_building_polygons(path)
    tree = ET.parse(path)
    root = tree.getroot()
    bad = set(rep.degenerate)
    kept = 0
    for el in list(root):
        if el.tag != "poly":
            continue
        if el.get("id", "?") in bad or not is_building_type(el.get("type", "")):
            root.remove(el)
        else:
            kept += 1
    ET.indent(tree)
    tree.write(path, encoding="UTF-8", xml_declaration=True)
    return kept, len(rep.degenerate)

