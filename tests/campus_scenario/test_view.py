"""`campus-mod view` and the live page, in a real headless browser.

The browser is Debian's ``chromium`` driven by Playwright's Python package, launched by its
executable path with ``--headless --no-sandbox --disable-gpu`` (Playwright's own browser
downloads are never used). Browser tests skip, with the reason, only when Playwright or
chromium is not installed; ``.ci/run`` installs both.
"""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.view import (
    COLOUR_STEPS,
    build_view_data,
    colour_scale,
    counter_profile,
    live_page,
    render_html,
    trails_payload,
    write_view,
)
from observer.estimate import ESTIMATE_COLUMNS
from observer.poisson import poisson_rate_interval
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu"]
VIEWPORT = {"width": 1200, "height": 900}
#: the tooltip prints rates with 3 decimals: a printed value is within this of the CSV's
PRINT_TOL = 0.0005 + 1e-9


# -- browser plumbing -----------------------------------------------------------------------------
def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install -e '.[browser]')")
    exe = _chromium()
    if exe is None:
        pytest.skip("chromium is not installed (apt-get install chromium)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        yield b
        b.close()


class _Page:
    """A page that records console errors and uncaught exceptions."""

    def __init__(self, browser) -> None:
        self.page = browser.new_page(viewport=VIEWPORT)
        self.errors: list[str] = []
        self.page.on("console",
                     lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))

    def open(self, url: str) -> _Page:
        self.page.goto(url)
        self.page.wait_for_function("window.campusView && window.campusView.ready")
        return self

    def js(self, expr: str, arg=None):
        return self.page.evaluate(expr, arg)

    def hover(self, link: str) -> str:
        pt = self.js("id => campusView.linkScreenPoint(id)", link)
        self.page.mouse.move(pt["x"] - 40, pt["y"] - 40)
        self.page.mouse.move(pt["x"], pt["y"])
        return self.js("campusView.tooltipText()")

    def pixel(self, link: str) -> list[int]:
        pt = self.js("id => campusView.linkScreenPoint(id)", link)
        return self.js("p => campusView.pixel(p.x, p.y)", pt)


@pytest.fixture
def page(browser):
    p = _Page(browser)
    yield p
    p.page.close()


def _numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+\.\d+|-?\d+", text)]


def _interval(tip: str) -> tuple[float, float]:
    m = re.search(r"interval \[(-?[\d.]+), (-?[\d.]+)\] ped/min", tip)
    assert m, tip
    return float(m.group(1)), float(m.group(2))


def _expected_colour(rate: float, vmax: float, lut: list[str]) -> str | None:
    """The page's colour rule, restated: viridis bin of rate / vmax clipped to [0, 1]."""
    if not np.isfinite(rate):
        return None
    return lut[round(min(max(rate / vmax, 0.0), 1.0) * (len(lut) - 1))]


def _rgb(hexcol: str) -> list[int]:
    return [int(hexcol[i:i + 2], 16) for i in (1, 3, 5)]


# -- a real run's outputs -------------------------------------------------------------------------
@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A 600 s default-campus run: long enough that the 600 s profile windows differ from the
    whole measurement (with 120 s every window holds the whole run and the slider could not
    change a colour)."""
    out = tmp_path_factory.mktemp("view") / "run"
    subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--duration", "600",
                    "--seed", "1", "--quiet", "--out", str(out)], check=True, cwd=ROOT,
                   stdout=subprocess.DEVNULL)
    assert main(["view", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def estimates(run_dir) -> pd.DataFrame:
    return pd.read_csv(run_dir / "estimates.csv", dtype={"link": str})


# -- no browser -----------------------------------------------------------------------------------
def _tiny_net() -> PedestrianNetwork:
    nodes = {"a": (0.0, 0.0), "b": (100.0, 0.0), "c": (100.0, 80.0)}
    bend = [(100.0, 0.0), (90.0, 40.0), (100.0, 80.0)]
    return PedestrianNetwork.from_polylines(nodes, [("a", "b"), ("b", "c", bend)])


def _tiny_estimates(net: PedestrianNetwork) -> pd.DataFrame:
    ids = net.link_ids
    rows = []
    for m, rate in (("moving_observer", [1.0, np.nan, 3.0, 0.5]),
                    ("stationary_counter", [1.5, 2.0, 2.5, 3.0])):
        rows.append(pd.DataFrame({"link": ids, "method": m, "rate_per_min": rate,
                                  "lower_per_min": np.array(rate) / 2,
                                  "upper_per_min": np.array(rate) * 2, "count": [1, 0, 3, 1],
                                  "exposure_s": [60.0, 0.0, 60.0, 120.0]}))
    return pd.concat(rows, ignore_index=True)


def test_view_of_a_folder_without_estimates_is_one_line_exit_2(tmp_path):
    for target, message in ((tmp_path, f"{tmp_path / 'estimates.csv'}: no such file"),
                            (tmp_path / "missing", f"{tmp_path / 'missing'}: no such folder")):
        r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "view", str(target)],
                           capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 2
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"campus-mod: error: {message}"), r.stderr
    assert not (tmp_path / "view.html").exists()


def test_bad_estimates_and_a_missing_network_are_one_line_naming_file_and_field(
        tmp_path, campus_net_path, capsys):
    (tmp_path / "estimates.csv").write_text("link,method\n1->2,moving_observer\n")
    assert main(["view", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"campus-mod: error: {tmp_path / 'estimates.csv'}: missing column(s) "
                   "rate_per_min, lower_per_min, upper_per_min, count, exposure_s (expected "
                   "link, method, rate_per_min, lower_per_min, upper_per_min, count, exposure_s)")
    # the columns of estimates.csv with no rows: every link is drawn as "no estimate"
    (tmp_path / "estimates.csv").write_text(",".join(ESTIMATE_COLUMNS) + "\n")
    assert main(["view", str(tmp_path)]) == 2  # `estimate` writes no summary.json
    assert "give --net" in capsys.readouterr().err
    (tmp_path / "summary.json").write_text(json.dumps({"network": "gone.net.xml"}))
    assert main(["view", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "summary.json: field 'network': gone.net.xml not found" in err
    assert main(["view", str(tmp_path), "--net", str(campus_net_path)]) == 0
    assert "74 links, 0 methods" in capsys.readouterr().out


def test_payload_holds_estimates_in_network_order_and_rejects_unknown_links():
    net = _tiny_net()
    est = _tiny_estimates(net)
    data = build_view_data(net, est.iloc[::-1])  # row order must not matter
    assert data["links"]["id"] == net.link_ids
    mo = data["methods"]["moving_observer"]
    assert mo["rate"] == [1.0, None, 3.0, 0.5]
    assert mo["exposure_s"] == [60.0, 0.0, 60.0, 120.0]
    assert data["method_names"] == ["moving_observer", "stationary_counter"]
    assert len(data["links"]["coords"][2]) == 2 * 3  # the polyline keeps its vertices
    bad = est.copy()
    bad.loc[0, "link"] = "x->y"
    with pytest.raises(InputError, match="'x->y' is not a link"):
        build_view_data(net, bad)
    with pytest.raises(InputError, match="appears twice"):
        build_view_data(net, pd.concat([est, est.iloc[:1]]))


def test_page_embeds_the_payload_verbatim_and_escapes_script_ends():
    net = _tiny_net()
    data = build_view_data(net, _tiny_estimates(net), title="a </script> title")
    html = render_html(data)
    assert "</script> title" not in html  # neither the JSON nor the <title> can end a script
    body = html.split('<script id="campus-data" type="application/json">', 1)[1]
    body = body.split("</script>", 1)[0]
    assert json.loads(body) == data
    assert "http://" not in html and "https://" not in html  # offline: nothing fetched


def test_colour_scale_clips_at_the_stated_quantile():
    v = np.arange(101, dtype=float)  # 0..100: the 95% quantile is 95 exactly
    cs = colour_scale([*v.tolist(), None, float("nan")])
    assert cs["vmax"] == 95.0 and cs["quantile"] == 0.95
    assert len(cs["lut"]) == COLOUR_STEPS
    assert cs["lut"][0] == "#440154" and cs["lut"][-1] == "#fde725"  # viridis ends
    assert colour_scale([])["vmax"] == 1.0


def test_counter_profile_is_the_poisson_interval_of_the_periods_inside_each_window():
    ids = ["a->b", "b->a"]
    counters = pd.DataFrame({"link": ids, "300": [2, 0], "360": [3, 1], "420": [4, 0]})
    prof = counter_profile(counters, ids, [330.0, 420.0, 600.0], window_s=120.0,
                           confidence=0.9, end_s=480.0)
    # t = 330: [270, 390) holds the period 300-360 only; t = 420: [360, 480) holds 360 and 420;
    # t = 600: [540, 660) holds none
    assert prof["count"] == [[2, 0], [7, 1], [0, 0]]
    assert prof["exposure_s"] == [[60.0, 60.0], [120.0, 120.0], [0.0, 0.0]]
    r, lo, hi = poisson_rate_interval(np.array([7, 1]), np.array([120.0, 120.0]), 0.9)
    assert prof["rate"][1] == pytest.approx(np.round(r * 60, 4).tolist())
    assert prof["lower"][1] == pytest.approx(np.round(lo * 60, 4).tolist())
    assert prof["upper"][1] == pytest.approx(np.round(hi * 60, 4).tolist())
    assert prof["rate"][2] == [None, None]


def test_trails_keep_the_first_pose_of_each_vehicle_and_second():
    t = np.round(np.arange(0, 50) * 0.1, 1)  # 5 s at 10 Hz
    poses = pd.concat([pd.DataFrame({"time_s": t, "vehicle_id": v, "x_m": t * k, "y_m": 0.0,
                                     "yaw_rad": 0.0}) for v, k in (("g1", 1.0), ("g0", 2.0))])
    tr = trails_payload(poses.sample(frac=1.0, random_state=0), step_s=1.0)
    assert [x["id"] for x in tr] == list(dict.fromkeys(poses.sample(
        frac=1.0, random_state=0)["vehicle_id"]))
    for x in tr:
        assert x["t"] == [0.0, 1.0, 2.0, 3.0, 4.0]
        k = 1.0 if x["id"] == "g1" else 2.0
        assert x["xy"][0::2] == [k * s for s in (0.0, 1.0, 2.0, 3.0, 4.0)]


@pytest.mark.sumo
@pytest.mark.slow
def test_view_file_is_the_same_bytes_twice(run_dir, tmp_path):
    a, _ = write_view(run_dir, tmp_path / "a.html")
    b, _ = write_view(run_dir, tmp_path / "b.html")
    assert a.read_bytes() == b.read_bytes() == (run_dir / "view.html").read_bytes()


# -- the offline page on a real run ---------------------------------------------------------------
@pytest.mark.sumo
@pytest.mark.slow
def test_page_loads_without_errors_and_draws_every_link(run_dir, estimates, page):
    page.open((run_dir / "view.html").as_uri())
    assert page.errors == []
    for method, g in estimates.groupby("method"):
        page.js("m => campusView.setMethod(m)", method)
        assert page.js("campusView.linkCount") == len(g)
        assert page.js("campusView.observedCount") == int(g["rate_per_min"].notna().sum())
    assert sorted(page.js("campusView.methods")) == sorted(estimates["method"].unique())
    assert page.errors == []


@pytest.mark.sumo
@pytest.mark.slow
def test_legend_states_the_exposure_rule_and_low_exposure_links_are_drawn_apart(
        run_dir, estimates, page):
    from campus_scenario.certainty import colour_top

    page.open((run_dir / "view.html").as_uri())
    legend = page.js("campusView.legendText()")
    assert "Reliable: >= 60 s of exposure" in legend
    assert "faded: < 60 s of exposure (not reliable)" in legend
    assert "reliable whole-window rates, all methods" in legend
    # the scale is the map's: the 95% quantile of the reliable rates of all methods
    assert page.js("campusView.vmax()") == pytest.approx(
        colour_top(estimates["rate_per_min"], estimates["exposure_s"]))
    mo = estimates[estimates["method"] == "moving_observer"].set_index("link")
    low = mo[mo["rate_per_min"].notna() & ~mo["reliable"]]
    assert len(low) > 0  # a 600 s run sees some links only briefly
    assert page.js("campusView.fadedCount") == len(low)
    flags = page.js("ids => ids.map(id => campusView.linkFaded(id))", list(mo.index))
    assert flags == [bool(r and e < 60.0) for r, e in
                     zip(mo["rate_per_min"].notna(), mo["exposure_s"], strict=True)]
    tip = page.hover(low.index[0])
    assert "not reliable: < 60 s of exposure" in tip
    assert page.errors == []


@pytest.mark.sumo
@pytest.mark.slow
def test_hovering_a_link_shows_its_interval_count_and_exposure(run_dir, estimates, page):
    page.open((run_dir / "view.html").as_uri())
    for method in ("moving_observer", "stationary_counter"):
        g = estimates[(estimates["method"] == method) & estimates["lower_per_min"].notna()]
        row = g.sort_values(["count", "link"]).iloc[-1]  # the best-observed link
        page.js("m => campusView.setMethod(m)", method)
        tip = page.hover(row["link"])
        assert tip.splitlines()[0].startswith(row["link"] + " "), tip
        lo, hi = _interval(tip)
        assert abs(lo - row["lower_per_min"]) <= PRINT_TOL
        assert abs(hi - row["upper_per_min"]) <= PRINT_TOL
        assert f"count {int(row['count'])}," in tip
        assert f"exposure {row['exposure_s']:.1f} s" in tip
    gt = estimates[estimates["method"] == "ground_truth"].iloc[0]
    page.js("campusView.setMethod('ground_truth')")
    tip = page.hover(gt["link"])
    assert f"rate {gt['rate_per_min']:.3f} ped/min" in tip and "none (configured rate)" in tip
    assert page.errors == []


@pytest.mark.sumo
@pytest.mark.slow
def test_time_slider_recolours_links_from_the_profile(run_dir, page, tmp_path):
    page.open((run_dir / "view.html").as_uri())
    page.js("campusView.setTrails(false)")  # compare link pixels, not the shuttle's trail
    prof = pd.read_csv(run_dir / "profile.csv", dtype={"link": str})
    times = page.js("campusView.times_s")
    assert times == sorted(prof["time_s"].unique().tolist())
    vmax = page.js("campusView.vmax()")
    lut = colour_scale([])["lut"]
    whole = page.js("campusView.linkColours()")
    est = pd.read_csv(run_dir / "estimates.csv", dtype={"link": str})
    mo = est[est["method"] == "moving_observer"].set_index("link")["rate_per_min"]
    ids = list(mo.index)
    faded = "ids => ids.map(id => campusView.linkFaded(id))"
    faded_whole = page.js(faded, ids)
    assert whole == [_expected_colour(mo[i], vmax, lut) for i in ids]
    k = 1  # the first profile time: its window holds only the first part of the run
    page.js("k => campusView.setTime(k)", k)
    at = page.js("campusView.linkColours()")
    p = prof[prof["time_s"] == times[k - 1]].set_index("link")["rate_per_min"]
    assert at == [_expected_colour(round(p[i], 4), vmax, lut) for i in ids]
    # a profile window with less than 60 s of exposure is faded like a whole-window row
    pe = prof[prof["time_s"] == times[k - 1]].set_index("link")["exposure_s"]
    faded_at = page.js(faded, ids)
    assert faded_at == [bool(np.isfinite(p[i]) and pe[i] < 60.0) for i in ids]
    changed = [i for i, (a, b) in enumerate(zip(whole, at, strict=True))
               if a is not None and b is not None and a != b
               and not faded_whole[i] and not faded_at[i]]
    assert changed, "the slider changed no colour of a reliable link"
    # the canvas shows it: a pixel on the link's centre line has the link's colour (a
    # reliable link is drawn opaque)
    link = ids[changed[0]]
    assert np.abs(np.subtract(page.pixel(link), _rgb(at[changed[0]]))).max() <= 2
    page.js("campusView.setTime(0)")
    assert np.abs(np.subtract(page.pixel(link), _rgb(whole[changed[0]]))).max() <= 2
    assert page.errors == []
    page.js("campusView.setTrails(true)")
    shot = tmp_path / "view-campus.png"
    page.page.screenshot(path=str(shot))
    from matplotlib.image import imread

    img = imread(shot)
    assert img.shape[:2] == (VIEWPORT["height"], VIEWPORT["width"])
    print(f"screenshot: {shot}")


# -- 3,024 links ----------------------------------------------------------------------------------
def _bench_view():
    spec = importlib.util.spec_from_file_location("bench_view", ROOT / "benchmarks" /
                                                  "bench_view.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.sumo
@pytest.mark.slow
def test_three_thousand_links_are_drawn_and_hoverable(tmp_path, page):
    out = _bench_view().synthetic_run(tmp_path / "grid")
    assert main(["view", str(out)]) == 0
    est = pd.read_csv(out / "estimates.csv", dtype={"link": str})
    page.open((out / "view.html").as_uri())
    n = int((est["method"] == "moving_observer").sum())
    assert n == 3024 and page.js("campusView.linkCount") == n
    row = est[est["lower_per_min"].notna()].iloc[len(est) // 7]
    page.js("m => campusView.setMethod(m)", row["method"])
    lo, hi = _interval(page.hover(row["link"]))
    assert abs(lo - row["lower_per_min"]) <= PRINT_TOL
    assert abs(hi - row["upper_per_min"]) <= PRINT_TOL
    print(f"3,024 links: {(out / 'view.html').stat().st_size / 1e6:.2f} MB, first draw "
          f"{page.js('campusView.loadMs'):.0f} ms after navigation")
    assert page.errors == []


# -- live page ------------------------------------------------------------------------------------
def _snapshots(n_links: int, k: int) -> dict:
    from campus_scenario.live_server import build_snapshot

    rate = np.full(n_links, np.nan)
    rate[: k % n_links + 1] = np.linspace(0.5, 3.0, k % n_links + 1)
    return build_snapshot(5.0 * k, min(1.0, k / 400), {
        "moving_observer": {"rate_per_min": rate, "lower_per_min": rate / 2,
                            "upper_per_min": rate * 2,
                            "count": np.nan_to_num(rate) * 3, "exposure_s": np.full(n_links, 60.0)},
    }, shuttles=[("gem0", 400.0 + k, 500.0, 0.0)], n_links=n_links)


def test_live_page_updates_while_published_and_survives_the_browser_closing(
        browser, campus_net):
    from campus_scenario.live_server import LiveServer

    n = len(campus_net.links)
    stop = threading.Event()
    errors: list[BaseException] = []
    with LiveServer(live_page(campus_net), port=0, n_links=n) as live:
        def publisher() -> None:
            k = 0
            try:
                while not stop.is_set():
                    live.publish(_snapshots(n, k))
                    k += 1
                    time.sleep(0.02)
            except BaseException as exc:  # surfaced by the assertion below
                errors.append(exc)

        th = threading.Thread(target=publisher)
        th.start()
        try:
            p = _Page(browser).open(live.url)
            p.page.wait_for_function("campusView.snapshots >= 3")
            t1, pos1 = p.js("campusView.simTime"), p.js("campusView.shuttles()")
            p.page.wait_for_function("t => campusView.simTime > t + 20", arg=t1)
            t2, pos2 = p.js("campusView.simTime"), p.js("campusView.shuttles()")
            assert t2 > t1 and pos2[0]["x_m"] > pos1[0]["x_m"]  # the shuttle moves
            # the page draws what was published: the published rates' colours, bin by bin
            # (one evaluate: a snapshot arriving between two calls cannot split them)
            got = p.js("({snap: campusView.lastSnapshot(), vmax: campusView.vmax(), "
                       "colours: campusView.linkColours()})")
            rates = got["snap"]["methods"]["moving_observer"]["rate_per_min"]
            lut = colour_scale([])["lut"]
            expect = [_expected_colour(np.nan if r is None else r, got["vmax"], lut)
                      for r in rates]
            assert got["colours"] == expect
            published = np.array([np.nan if r is None else r for r in rates])
            assert got["vmax"] == pytest.approx(np.quantile(published[np.isfinite(published)],
                                                            0.95))
            assert p.js("campusView.linkCount") == n
            assert p.errors == []
            before = live.published
            assert live.clients == 1
            p.page.close()  # the browser goes away mid-stream
            deadline = time.monotonic() + 10
            while (live.published < before + 20 or live.clients) and \
                    time.monotonic() < deadline:
                time.sleep(0.05)
            # the publisher went on, unharmed, and the server let the stream go
            assert live.published >= before + 20 and not errors
            assert live.clients == 0
        finally:
            stop.set()
            th.join()
