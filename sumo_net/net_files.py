"""SUMO network and polygon files by name: plain or gzipped (``X.net.xml`` / ``X.net.xml.gz``,
``X.poly.xml`` / ``X.poly.xml.gz``), as SUMO itself reads them.

A file is gzipped when it starts with gzip's magic bytes, whatever its name; the names only
decide which buildings file belongs beside a network (:func:`poly_beside`).
"""

from __future__ import annotations

import gzip
from pathlib import Path
from typing import IO

#: Suffixes of a SUMO network file, longest first.
NET_SUFFIXES: tuple[str, ...] = (".net.xml.gz", ".net.xml")
#: Suffixes of a SUMO polygon (buildings) file, in the order :func:`poly_beside` tries them.
POLY_SUFFIXES: tuple[str, ...] = (".poly.xml", ".poly.xml.gz")

_GZIP_MAGIC = b"\x1f\x8b"


def is_gzip(path: Path) -> bool:
    """Whether ``path`` starts with gzip's magic bytes."""
    with open(path, "rb") as f:
        return f.read(2) == _GZIP_MAGIC


def open_xml(path: Path) -> IO[bytes]:
    """Open an XML file for reading, decompressing it when it is gzipped."""
    return gzip.open(path, "rb") if is_gzip(path) else open(path, "rb")


def net_stem(path: Path) -> str:
    """``X`` of ``X.net.xml`` or ``X.net.xml.gz`` (the name without its suffix otherwise)."""
    name = path.name
    for s in NET_SUFFIXES:
        if name.endswith(s):
            return name[: -len(s)]
    return path.stem


def is_net_name(name: str) -> bool:
    """Whether ``name`` ends like a SUMO network or any XML file (``.xml``, ``.xml.gz``)."""
    return name.endswith((".xml", ".xml.gz"))


def poly_beside(net_path: Path) -> Path | None:
    """The buildings file beside a network: ``X.poly.xml``, else ``X.poly.xml.gz``, else
    None."""
    for s in POLY_SUFFIXES:
        p = net_path.with_name(net_stem(net_path) + s)
        if p.is_file():
            return p
    return None
