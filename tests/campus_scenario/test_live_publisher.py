"""``campus-mod run --live``: the page updates while a real simulation runs, the run's outputs
are the same as without ``--live``, and the browser going away never stops the run."""

from __future__ import annotations

import json
import re
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.campus_scenario.test_view import _Page, browser  # noqa: F401 (fixture)

ROOT = Path(__file__).resolve().parents[2]
OUTPUTS = ("estimates.csv", "tracks.csv", "poses.csv", "observations.csv", "truth.csv",
           "counters.csv", "profile.csv")

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


def _run(out: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "campus_scenario.cli", "run", "--duration",
                             "1200", "--seed", "4", "--quiet", "--out", str(out), *extra],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _url(p: subprocess.Popen) -> str:
    line = p.stderr.readline()
    m = re.search(r"live view at (http://127\.0\.0\.1:\d+/)", line)
    assert m, line
    return m.group(1)


def test_live_page_follows_the_run_and_the_outputs_do_not_change(tmp_path, browser):  # noqa: F811
    live = _run(tmp_path / "live", "--live", "--port", "0", "--live-linger", "0")
    url = _url(live)
    p = _Page(browser).open(url)
    p.page.wait_for_function("campusView.snapshots >= 2", timeout=60_000)
    t1 = p.js("campusView.simTime")
    # past the 300 s warm-up, when the shuttle drives
    p.page.wait_for_function("t => campusView.simTime > Math.max(t, 300) + 60", arg=t1,
                             timeout=120_000)
    got = p.js("({t: campusView.simTime, snap: campusView.lastSnapshot()})")
    assert got["t"] > t1 and set(got["snap"]["methods"]) >= {"ground_truth"}
    assert len(got["snap"]["shuttles"]) == 1
    assert p.js("campusView.linkCount") == 74
    assert p.errors == []
    p.page.screenshot(path=str(tmp_path / "live.png"))
    p.page.close()  # the browser goes away: the run goes on
    _, err = live.communicate(timeout=300)
    assert live.returncode == 0, err
    plain = _run(tmp_path / "plain")
    assert plain.wait(timeout=300) == 0
    for name in OUTPUTS:
        assert (tmp_path / "live" / name).read_bytes() == \
            (tmp_path / "plain" / name).read_bytes(), name
    s = json.loads((tmp_path / "live" / "summary.json").read_text())
    assert s["completed"] is True


def test_realtime_updates_once_a_wall_second_and_the_page_loads_after_the_run(
        tmp_path, browser):  # noqa: F811
    factor = 60.0
    p = subprocess.Popen([sys.executable, "-m", "campus_scenario.cli", "run", "--duration",
                          "300", "--seed", "2", "--quiet", "--out", str(tmp_path / "rt"),
                          "--live", "--port", "0", "--realtime", str(int(factor))],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = _url(p)
        page = _Page(browser).open(url)
        # the run ends: the process says so and keeps serving (no --live-linger: until Ctrl-C)
        line = p.stderr.readline()
        assert "the run has ended" in line and url in line and "until Ctrl-C" in line, line
        snaps = page.js("campusView.arrivals")
        measured = [a for a in snaps if a["t_s"] >= 300.0 and not a["done"]]
        # paced: one update every 60 simulated s, i.e. one a wall second at --realtime 60
        steps = np.diff([a["t_s"] for a in measured])
        assert len(measured) >= 3 and np.allclose(steps, factor), snaps
        # and they arrived paced: each is at least its simulated seconds / 60 after the first
        w = np.array([a["wall_s"] for a in measured])
        t = np.array([a["t_s"] for a in measured])
        assert (w[1:] - w[0] >= (t[1:] - t[0]) / factor - 0.05).all(), snaps
        # the trail follows the driven paths: points about a second of driving apart
        trail = np.array(page.js("campusView.liveTrail('gem0')")).reshape(-1, 2)
        assert len(trail) > 5 * len(measured)
        assert np.hypot(*np.diff(trail, axis=0).T).max() < 10.0
        page.page.close()
        # after the run a page opened now still loads and shows the final state
        late = _Page(browser).open(url)
        late.page.wait_for_function("campusView.snapshots >= 1")
        final = late.js("campusView.lastSnapshot()")
        assert final["done"] is True and final["t_s"] == pytest.approx(600.0)
        assert late.js("campusView.linkCount") == 74 and late.errors == []
        late.page.close()
        p.send_signal(signal.SIGINT)  # Ctrl-C ends the lingering page: a clean exit
        assert p.wait(timeout=60) == 0
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert json.loads((tmp_path / "rt" / "summary.json").read_text())["completed"] is True


def test_a_port_in_use_is_one_line(tmp_path):
    first = _run(tmp_path / "a", "--live", "--port", "0", "--live-linger", "0")
    port = _url(first).rsplit(":", 1)[1].strip("/")
    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--duration", "60",
                        "--quiet", "--live", "--port", port, "--out", str(tmp_path / "b")],
                       cwd=ROOT, capture_output=True, text=True, check=False, timeout=120)
    first.kill()
    first.wait()
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert f"--port {port}" in r.stderr and "already in use" in r.stderr
    assert not (tmp_path / "b").exists()


def test_live_estimates_use_the_runs_detection_calibration():
    """Under fusion with a calibration the live view shows the rates the run writes
    (corrected for detection), under the oracle the plain observer's."""
    import contextlib

    from campus_scenario.config import load_scenario, replace
    from campus_scenario.run_command import _start_live
    from sumo_net.net_reader import load_network

    cfg, base = load_scenario(ROOT / "campus_scenario" / "scenarios" / "realistic_fusion.toml")
    net = load_network(cfg.map_path(base))
    for mode, expected in (("fusion", cfg.perception.detection), ("oracle", None)):
        c = replace(cfg, perception=replace(cfg.perception, mode=mode))
        with contextlib.ExitStack() as stack:
            pub = _start_live(c, net, 0, stack)
            assert pub.observer.config.detection == expected
