"""`campus-mod net info|build` and their bad-input messages."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

from campus_scenario.cli import main


def test_net_info_campus(campus_net_path, capsys):
    assert main(["net", "info", str(campus_net_path)]) == 0
    out = capsys.readouterr().out
    assert "nodes              27" in out
    assert "directed links     74 (37 paths)" in out
    assert out.count("- strongly connected") == 2


def test_net_info_json(mini_net_path, capsys):
    assert main(["net", "info", str(mini_net_path), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert (s["nodes"], s["links"], s["drivable_links"]) == (5, 12, 10)
    assert s["walker_strongly_connected"] and s["shuttle_strongly_connected"]




def test_missing_file(fails, capsys, tmp_path):
    fails(["net", "info", str(tmp_path / "nope.net.xml")], "nope.net.xml", "no such file")


def test_not_a_net(fails, capsys, tmp_path):
    f = tmp_path / "x.net.xml"
    f.write_text("<routes><vType id='a'/></routes>")
    fails(["net", "info", str(f)], "x.net.xml", "not a SUMO network", "<routes>")
    g = tmp_path / "garbage.net.xml"
    g.write_text("this is not xml at all")
    fails(["net", "info", str(g)], "garbage.net.xml", "not a SUMO network")


@pytest.mark.sumo
def test_net_without_pedestrian_lanes(fails, capsys, tmp_path):
    (tmp_path / "r.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/></nodes>')
    (tmp_path / "r.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" numLanes="1" disallow="pedestrian"/></edges>')
    assert main(["net", "build", str(tmp_path), "-o", str(tmp_path / "out" / "r.net.xml")]) == 2
    err = capsys.readouterr().err
    assert "no pedestrian lanes" in err
    fails(["net", "info", str(tmp_path / "out" / "r.net.xml")], "no pedestrian lanes")


def test_unreadable_polygons(fails, capsys, mini_net_path, tmp_path):
    p = tmp_path / "b.poly.xml"
    p.write_text("<additional><poly id='a' shape='0,0 1,1'")
    fails(["net", "info", str(mini_net_path), "--poly", str(p)], "b.poly.xml",
           "unreadable polygon file")
    p.write_text("<additional><poly id='a' shape='0,0 x,1 2,2'/></additional>")
    fails(["net", "info", str(mini_net_path), "--poly", str(p)], "'shape'")


@pytest.mark.sumo
def test_build_errors_leave_nothing(fails, capsys, tmp_path):
    (tmp_path / "r.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/></nodes>')
    (tmp_path / "r.edg.xml").write_text('<edges><edge id="ab" from="a" to="zz"/></edges>')
    out = tmp_path / "out" / "r.net.xml"
    err = fails(["net", "build", str(tmp_path), "-o", str(out)], "netconvert failed")
    assert "zz" in err or "Error" in err
    assert not out.exists()


def test_console_script_exit_code(tmp_path):
    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "net", "info",
                        str(tmp_path / "none.net.xml")], capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


def test_usage_errors_are_one_line(capsys):
    with pytest.raises(SystemExit) as e:
        main(["run", "--duration", "-5"])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--duration" in err and "positive" in err


@pytest.mark.sumo
def test_net_info_warns_about_connectivity(tmp_path, mini_net_path, capsys):
    # two footpaths that share no junction: walkers cannot pass between them and the shuttle
    # has nothing to drive
    (tmp_path / "two.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/>'
        '<node id="c" x="0" y="200"/><node id="d" x="100" y="200"/></nodes>')
    (tmp_path / "two.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" allow="pedestrian" width="3"/>'
        '<edge id="cd" from="c" to="d" allow="pedestrian" width="3"/></edges>')
    out = tmp_path / "two.net.xml"
    assert main(["net", "build", str(tmp_path), "-o", str(out)]) == 0
    capsys.readouterr()
    assert main(["net", "info", str(out)]) == 0
    text = capsys.readouterr().out
    assert "the paths fall in 2 parts that walkers cannot pass between" in text
    assert "the shuttle can drive nowhere" in text
    assert main(["net", "info", str(mini_net_path)]) == 0
    assert "2 of 12 links cannot be driven along (2->5, 5->2)" in capsys.readouterr().out


@pytest.mark.parametrize("edit,message", [
    (lambda s: s.replace('<junction id="5"', '<junction id="5x"', 1),
     "edge '2to5' names junction '5' (to), which the file does not define"),
    (lambda s: re.sub(r'(<junction id="3"[^>]*?) x="[^"]*" y="[^"]*"', r"\1", s, count=1),
     "an element lacks the attribute 'x'"),
])
def test_malformed_net_is_one_line(tmp_path, mini_net_path, capsys, edit, message):
    bad = tmp_path / "bad.net.xml"
    bad.write_text(edit(mini_net_path.read_text()))
    for argv in (["net", "info", str(bad)], ["run", "--net", str(bad), "--quiet", "--out",
                                             str(tmp_path / "o")]):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and message in err, err
    assert not (tmp_path / "o").exists()
