"""Map sources: the converters behind ``campus-mod net import``, one per input format.

A map source turns map files of one format into what every other part of the project reads:
a SUMO pedestrian network ``X.net.xml`` (:func:`sumo_net.net_reader.load_network`) and its
building occluders ``X.poly.xml`` beside it (:mod:`sumo_net.buildings`). ``net import`` picks
the source by the input's name: the registered suffix it ends in (the longest one when
several match, case-insensitive). Adding a format is one class with ``suffixes`` and
``convert`` (:class:`MapSource`) plus one registration line::

    from sumo_net.map_sources import MAP_SOURCES

    MAP_SOURCES.register("toy", ToyMapSource)   # or MAP_SOURCES.register("toy")(ToyMapSource)

The built-in sources are registered here by reference, so this module imports none of them
(``campus-mod --help`` lists them without loading their code).
"""

from __future__ import annotations

import argparse
import textwrap
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, Protocol

from campus_core import Registry
from sumo_net.errors import InputError


@dataclass(frozen=True)
class ImportOptions:
    """The options of ``net import`` a map source reads (each source uses those it has).

    Attributes
    ----------
    bbox : str or None
        ``"W,S,E,N"`` in degrees (WGS84): import only what lies in the box. A source whose
        input has no geographic coordinates raises :class:`~sumo_net.errors.InputError` when
        one is given.
    buildings : bool
        Also write the buildings' ``.poly.xml`` (when the input has any).
    """

    bbox: str | None = None
    buildings: bool = True


@dataclass(frozen=True)
class ConvertedMap:
    """What a map source wrote.

    Attributes
    ----------
    net : Path
        The SUMO network (``X.net.xml``).
    poly : Path or None
        The buildings (``X.poly.xml`` beside ``net``), or None when there are none.
    report : str
        Lines that ``net import`` prints before the network's summary (what was read, kept
        and dropped; may be empty).
    """

    net: Path
    poly: Path | None = None
    report: str = ""


class MapSource(Protocol):
    """Converts map files of one format into a SUMO pedestrian network and its buildings.

    A source is built without arguments and does no work until :meth:`convert`.
    """

    #: Input names the source reads, lower-case with the dot (``".osm.gz"``).
    suffixes: ClassVar[tuple[str, ...]]

    def convert(self, inputs: Sequence[Path], out: Path,
                options: ImportOptions) -> ConvertedMap:
        """Write the network (and buildings) of ``inputs``.

        Parameters
        ----------
        inputs : sequence of Path
            The map files, each ending in one of :attr:`suffixes`.
        out : Path
            A directory (``NAME.net.xml`` is written in it, NAME from the first input, see
            :func:`output_paths`) or the ``X.net.xml`` to write.
        options : ImportOptions

        Returns
        -------
        ConvertedMap

        Raises
        ------
        InputError
            Bad input, one line naming the file and what was expected; nothing is left
            behind.
        """
        ...


#: Map source name -> its class (any callable without arguments that returns a MapSource).
MAP_SOURCES: Registry[Callable[[], MapSource]] = Registry("map source", group="map_sources")
MAP_SOURCES.register(
    "osm", "sumo_net.osm:OsmMapSource",
    summary="OpenStreetMap extract: .osm, .osm.xml, .osm.gz, .osm.xml.gz, .osm.pbf (also "
            "other .xml, .gz, .pbf names); --bbox crops it")


def _matching_suffix(path: Path, suffixes: Sequence[str]) -> str | None:
    name = path.name.lower()
    return max((s for s in suffixes if name.endswith(s.lower())), key=len, default=None)


def source_for(path: str | Path) -> tuple[str, MapSource]:
    """The registered map source that reads ``path``: the one with the longest suffix the
    file's name ends in.

    Returns
    -------
    name : str
        The source's registered name.
    source : MapSource

    Raises
    ------
    InputError
        No source reads such names; the message lists every registered suffix.
    """
    path = Path(path)
    best: tuple[int, str, MapSource] | None = None
    every: list[str] = []
    for name in MAP_SOURCES.names():
        source = MAP_SOURCES.get(name)()
        every.extend(source.suffixes)
        hit = _matching_suffix(path, source.suffixes)
        if hit is not None and (best is None or len(hit) > best[0]):
            best = (len(hit), name, source)
    if best is None:
        raise InputError(f"{path}: no map source reads this file (expected a name ending in "
                         f"{', '.join(dict.fromkeys(every))}; sources: "
                         f"{', '.join(MAP_SOURCES.names())})")
    return best[1], best[2]


def output_paths(src: Path, out: Path, suffixes: Sequence[str]) -> tuple[Path, Path]:
    """Where a map source writes: ``(X.net.xml, X.poly.xml)``.

    Parameters
    ----------
    src : Path
        The (first) input.
    out : Path
        ``X.net.xml``, or a directory: then X is ``src``'s name without the longest of
        ``suffixes`` it ends in.
    suffixes : sequence of str
        The source's suffixes.

    Raises
    ------
    InputError
        ``out`` has a suffix other than ``.net.xml``.
    """
    if out.name.endswith(".net.xml"):
        net = out
    elif out.suffix:
        raise InputError(f"{out}: the output must be a directory or end in .net.xml")
    else:
        hit = _matching_suffix(src, suffixes)
        stem = src.name[: len(src.name) - len(hit)] if hit else src.name
        net = out / f"{stem or 'map'}.net.xml"
    return net, net.with_name(net.name.removesuffix(".net.xml") + ".poly.xml")


def import_map(inputs: Sequence[str | Path], out: str | Path,
               options: ImportOptions | None = None) -> ConvertedMap:
    """Convert map files with the source their names select (:func:`source_for`).

    Parameters
    ----------
    inputs : sequence of str or Path
        One or more files of one format.
    out : str or Path
        Directory or ``X.net.xml`` (see :meth:`MapSource.convert`).
    options : ImportOptions, optional

    Raises
    ------
    InputError
        No input, a name no source reads, inputs of different sources, or the source's own
        errors.
    """
    paths = [Path(p) for p in inputs]
    if not paths:
        raise InputError("net import: no map file given")
    name, source = source_for(paths[0])
    for p in paths[1:]:
        other, _ = source_for(p)
        if other != name:
            raise InputError(f"{p}: a {other} file among {name} inputs (give files of one "
                             "map source)")
    return source.convert(paths, Path(out), options or ImportOptions())


def import_description(width: int = 88) -> str:
    """The description of ``net import --help``: what it does and one entry per registered
    map source (its name and summary), wrapped to ``width`` characters."""
    intro = textwrap.fill(
        "Convert map files into a SUMO pedestrian network and its buildings (X.net.xml, "
        "X.poly.xml beside it), then print the network's net info summary. The suffix of the "
        "file name picks the map source:", width)
    rows = [textwrap.fill(e.summary, width, initial_indent=f"  {e.name:<10}",
                          subsequent_indent=" " * 12) for e in MAP_SOURCES.entries()]
    return "\n".join([intro, *rows])


def net_import_command(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod net import``: convert, then print what was written and the
    network's ``net info`` summary."""
    from sumo_net.info import format_summary, network_summary
    from sumo_net.net_reader import load_network, resolve_vclass
    from sumo_net.shared_paths import open_paths

    result = import_map(args.map, args.output, ImportOptions(bbox=args.bbox))
    if result.report:
        print(result.report)
    vclass = "auto"
    if getattr(args, "shuttle_drive", None) == "paths":
        # the shuttle's class on the roads as imported, then the paths opened to it in place
        vclass = resolve_vclass(result.net)
        opened = open_paths(result.net, result.net, vclass)
        print(f"shared paths: {len(opened.opened)} walkable edge(s) opened to {vclass!r} "
              f"({len(opened.added)} reverse edge(s) added for one-way footways)")
    net = load_network(result.net, node_rule=args.node_rule or "auto", vclass=vclass)
    print(format_summary(network_summary(net)))
    return 0
