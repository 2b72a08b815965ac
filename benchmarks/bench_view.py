"""Size and speed of `campus-mod view`: the default campus against a 3,000-link network.

    python benchmarks/bench_view.py                   # synthetic 3,024-link run vs a campus run
    python benchmarks/bench_view.py --campus OUT_DIR  # an existing `campus-mod run` folder
    python benchmarks/bench_view.py --repeat 5

The large case is a real SUMO network (netgenerate: a 28 x 28 grid of 60 m streets with
sidewalks, walkingareas and crossings, 784 junctions, 3,024 directed links) with synthetic
run outputs over 1 h: rates drawn per link, Poisson counts for the counter (60 s periods)
and the moving observer (random exposures, 30% of links never observed), a 61-point sliding-
window profile and two shuttles driving random routes at 3.5 m/s with poses at 10 Hz. The
campus case is `campus-mod run --seed 1 --quiet` (the paper's hour) unless a folder is
given.

Printed per case: the HTML file's size, the time `write_view` takes (read the outputs, build
the page), and the headless-browser load time (navigation to `campusView.ready`, and the
page's own `performance.now()` at the end of its first draw); medians of the repeats, and the
ratio large / campus.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from campus_scenario.view import write_view  # noqa: E402
from observer.poisson import poisson_rate_interval  # noqa: E402
from sumo_net.build import sumo_binary  # noqa: E402
from sumo_net.net_reader import load_network  # noqa: E402

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu"]


def grid_net(path: Path, n: int = 28, length_m: float = 60.0) -> Path:
    """A SUMO grid network with sidewalks (netgenerate), ``2 n (n - 1)`` paths."""
    subprocess.run([str(sumo_binary("netgenerate")), "--grid", "--grid.x-number", str(n),
                    "--grid.y-number", str(n), "--grid.length", str(length_m),
                    "--sidewalks.guess", "--default.sidewalk-width", "2", "--walkingareas",
                    "--crossings.guess", "--seed", "1",
                    "-o", str(path)], check=True, capture_output=True)
    return path


def _route_poses(net, rng: np.random.Generator, vid: str, duration_s: float,
                 speed_mps: float = 3.5, rate_hz: float = 10.0) -> pd.DataFrame:
    lk = net.links[rng.choice(net.link_ids)]
    pts = [np.asarray(lk.geometry.coords)]
    need = duration_s * speed_mps
    got = lk.length_m
    while got < need:
        nxt = [x for x in net.links_from(lk.to_node) if x.id != lk.reverse_id] or \
            net.links_from(lk.to_node)
        lk = nxt[rng.integers(len(nxt))]
        pts.append(np.asarray(lk.geometry.coords))
        got += lk.length_m
    xy = np.concatenate(pts)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    t = np.arange(0.0, duration_s, 1.0 / rate_hz)
    d = t * speed_mps
    x, y = np.interp(d, s, xy[:, 0]), np.interp(d, s, xy[:, 1])
    yaw = np.arctan2(np.gradient(y), np.gradient(x))
    return pd.DataFrame({"time_s": np.round(t + 300.0, 1), "vehicle_id": vid, "x_m": x,
                         "y_m": y, "yaw_rad": yaw})


def synthetic_run(out: Path, seed: int = 0, grid: int = 28, duration_s: float = 3600.0,
                  vehicles: int = 2) -> Path:
    """Write a `campus-mod run`-like output folder for a ``grid`` x ``grid`` SUMO grid.

    Returns
    -------
    Path
        ``out``, holding ``estimates.csv``, ``profile.csv``, ``counters.csv``, ``poses.csv``,
        ``summary.json`` and the network ``grid.net.xml``.
    """
    rng = np.random.default_rng(seed)
    out.mkdir(parents=True, exist_ok=True)
    net_path = grid_net(out / "grid.net.xml", grid)
    net = load_network(net_path)
    ids = net.link_ids
    n = len(ids)
    t0, t1 = 300.0, 300.0 + duration_s
    truth = rng.gamma(2.0, 0.8, n)  # ped/min
    # counters: 60 s periods
    periods = np.arange(t0, t1, 60.0)
    per = rng.poisson(truth[:, None], (n, len(periods)))
    counters = pd.DataFrame(per, columns=[f"{p:g}" for p in periods])
    counters.insert(0, "link", ids)
    c_count = per.sum(axis=1)
    c_expo = np.full(n, duration_s)
    # moving observer: random exposures, 30% of links never observed
    m_expo = np.where(rng.random(n) < 0.3, 0.0, rng.exponential(120.0, n))
    m_count = rng.poisson(truth / 60.0 * m_expo)
    rows = []
    for method, cnt, expo in (("moving_observer", m_count, m_expo),
                              ("stationary_counter", c_count, c_expo)):
        r, lo, hi = poisson_rate_interval(cnt, expo, 0.9)
        rows.append(pd.DataFrame({"link": ids, "method": method, "rate_per_min": r * 60,
                                  "lower_per_min": lo * 60, "upper_per_min": hi * 60,
                                  "count": cnt, "exposure_s": expo}))
    rows.append(pd.DataFrame({"link": ids, "method": "ground_truth", "rate_per_min": truth,
                              "lower_per_min": np.nan, "upper_per_min": np.nan,
                              "count": c_count, "exposure_s": c_expo}))
    est = pd.concat(rows, ignore_index=True)
    lk = net.links
    est.insert(1, "from_node", [lk[i].from_node for i in est["link"]])
    est.insert(2, "to_node", [lk[i].to_node for i in est["link"]])
    est.insert(3, "length_m", [lk[i].length_m for i in est["link"]])
    est["observations"] = 1
    est.to_csv(out / "estimates.csv", index=False)
    # profile: 61 centres, 600 s windows, exposures about 1/6 of the whole run's
    times = np.arange(t0, t1 + 1, 60.0)
    pe = np.where(m_expo[None, :] > 0, rng.exponential(1.0, (len(times), n)) * m_expo / 6, 0.0)
    pc = rng.poisson(truth[None, :] / 60.0 * pe)
    r, lo, hi = poisson_rate_interval(pc, pe, 0.9)
    pd.DataFrame({"link": np.tile(ids, len(times)), "time_s": np.repeat(times, n),
                  "rate_per_min": (r * 60).ravel(), "lower_per_min": (lo * 60).ravel(),
                  "upper_per_min": (hi * 60).ravel(), "count": pc.ravel(),
                  "exposure_s": pe.ravel(), "observations": 1}
                 ).to_csv(out / "profile.csv", index=False)
    poses = pd.concat([_route_poses(net, rng, f"gem{k}", duration_s) for k in range(vehicles)])
    poses.sort_values(["time_s", "vehicle_id"]).to_csv(out / "poses.csv", index=False)
    (out / "summary.json").write_text(json.dumps({
        "network": str(net_path), "seed": seed, "measurement_window_s": [t0, t1],
        "scenario": {"name": f"synthetic {n}-link grid",
                     "observer": {"confidence": 0.9, "profile_window_s": 600.0}}}))
    return out


def browser_load(html: Path, repeat: int) -> tuple[float, float]:
    """Median navigation-to-ready time (s) and median page-reported first-draw time (ms)."""
    from playwright.sync_api import sync_playwright

    exe = shutil.which("chromium")
    if exe is None:
        raise SystemExit("chromium not found (apt-get install chromium)")
    walls, pages = [], []
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        for _ in range(repeat):
            pg = b.new_page(viewport={"width": 1200, "height": 900})
            t = time.perf_counter()
            pg.goto(html.as_uri())
            pg.wait_for_function("window.campusView && window.campusView.ready")
            walls.append(time.perf_counter() - t)
            pages.append(pg.evaluate("campusView.loadMs"))
            pg.close()
        b.close()
    return statistics.median(walls), statistics.median(pages)


def measure(out_dir: Path, repeat: int) -> dict[str, float]:
    gens = []
    for _ in range(repeat):
        t = time.perf_counter()
        path, data = write_view(out_dir)
        gens.append(time.perf_counter() - t)
    wall, page_ms = browser_load(path, repeat)
    return {"links": len(data["links"]["id"]), "size_mb": path.stat().st_size / 1e6,
            "generate_s": statistics.median(gens), "load_s": wall, "first_draw_ms": page_ms,
            "path": str(path)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--campus", type=Path, help="an existing campus-mod run folder")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        camp = args.campus
        if camp is None:
            camp = Path(d) / "campus"
            subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--seed", "1",
                            "--quiet", "--out", str(camp)], check=True, cwd=ROOT,
                           stdout=subprocess.DEVNULL)
        t = time.perf_counter()
        big = synthetic_run(Path(d) / "grid")
        print(f"synthetic run written in {time.perf_counter() - t:.1f} s")
        res = {"campus": measure(camp, args.repeat), "grid": measure(big, args.repeat)}
        print(f"{'case':8s} {'links':>6s} {'size MB':>8s} {'generate s':>11s} {'load s':>7s} "
              f"{'first draw ms':>14s}")
        for k, r in res.items():
            print(f"{k:8s} {r['links']:6d} {r['size_mb']:8.2f} {r['generate_s']:11.2f} "
                  f"{r['load_s']:7.2f} {r['first_draw_ms']:14.0f}")
        c, g = res["campus"], res["grid"]
        print(f"ratio grid/campus: links {g['links'] / c['links']:.1f}x, size "
              f"{g['size_mb'] / c['size_mb']:.1f}x, "
              f"generate {g['generate_s'] / c['generate_s']:.1f}x, "
              f"load {g['load_s'] / c['load_s']:.1f}x, first draw "
              f"{g['first_draw_ms'] / c['first_draw_ms']:.1f}x  (medians of {args.repeat})")


if __name__ == "__main__":
    main()
