"""SUMO output reading by string search gives what an XML parser gives."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from sumo_net.output_reader import attributes

TEXT = """<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15 by Eclipse SUMO sumo Version 1.28.0
<configuration>
    <interval id="in the comment" begin="9"/>
</configuration>
-->

<detector xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <interval begin="0.00" end="60.00" id="a&amp;b" nVehContrib="3" flow="1.00"/>
    <interval begin="60.00" end="120.00" id="q&quot;x&lt;y" nVehContrib="0"/>
    <interval id="no_begin" nVehContrib="7" vid="not me"/>
    <interval
        begin="120.00"
        id="multi_line" nVehContrib="12"/>
    <intervals id="another tag" begin="1"/>
    <personinfo id="p0" depart="1.00"><walk depart="1.00" duration="10.00" routeLength="15.00"/>
    </personinfo>
</detector>
"""


def _parsed(path: Path, tag: str, names: tuple[str, ...]) -> list[tuple[str, ...]]:
    return [tuple(el.get(n, "") for n in names) for _ev, el in ET.iterparse(path)
            if el.tag == tag]


@pytest.mark.parametrize("tag,names", [("interval", ("id", "begin", "nVehContrib")),
                                       ("walk", ("duration", "routeLength", "missing"))])
def test_same_values_as_elementtree(tmp_path, tag, names):
    path = tmp_path / "out.xml"
    path.write_text(TEXT, encoding="utf-8")
    got = list(attributes(path, tag, names))
    assert got == _parsed(path, tag, names)
    assert got  # the file has such elements


def test_values_unescaped_and_comment_skipped(tmp_path):
    path = tmp_path / "out.xml"
    path.write_text(TEXT, encoding="utf-8")
    ids = [v[0] for v in attributes(path, "interval", ("id",))]
    assert ids == ["a&b", 'q"x<y', "no_begin", "multi_line"]
    assert [v[0] for v in attributes(path, "interval", ("begin",), "none")][2] == "none"


def test_missing_file_reads_nothing(tmp_path):
    assert list(attributes(tmp_path / "absent.xml", "walk", ("duration",))) == []
