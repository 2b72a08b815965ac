"""Benchmark of the run figures on a large network: the new figures against the previous ones.

    python benchmarks/bench_figures.py [--links 3000] [--repeat 3] [--no-baseline]

The network is synthetic (a grid of straight two-way paths, about ``--links`` directed links,
12 buildings) with a few degenerate links (centre lines that double back on themselves);
estimates are drawn from a Poisson model. The baseline is the figure module before it was made
to scale (``git show 075402f:campus_scenario/figures.py``, run once: it takes tens of seconds);
it crashes on the degenerate links, so it gets the same network without them. Prints wall
seconds (median of ``--repeat`` for the new code) and the ratios.
"""

from __future__ import annotations

import argparse
import importlib.util
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from campus_scenario.figures import plot_link_rates, plot_rate_map  # noqa: E402
from sumo_net.network import PedestrianNetwork  # noqa: E402

BASELINE_COMMIT = "075402f"


def grid_network(n_links: int, degenerate: int = 3) -> PedestrianNetwork:
    """A k x k grid with ~n_links directed links (+ ``degenerate`` zero-length paths)."""
    from shapely.geometry import box

    k = max(2, round((1 + np.sqrt(1 + n_links)) / 2))  # 4 k (k - 1) directed links
    nodes = {f"{i}_{j}": (60.0 * i, 60.0 * j) for i in range(k) for j in range(k)}
    paths: list[tuple] = []
    for i in range(k):
        for j in range(k):
            if i + 1 < k:
                paths.append((f"{i}_{j}", f"{i + 1}_{j}"))
            if j + 1 < k:
                paths.append((f"{i}_{j}", f"{i}_{j + 1}"))
    for d in range(degenerate):
        # a path that doubles back on itself (a stub walked out and back across a junction
        # cluster): shapely's offset_curve turns it into a MultiLineString
        x0, y0 = nodes[f"0_{d}"]
        nodes[f"d{d}"] = (x0 + 10.0, y0)
        paths.append((f"0_{d}", f"d{d}", [(x0, y0), (x0 + 5, y0), (x0 + 5, y0 + 0.1),
                                          (x0 + 4, y0), (x0 + 10, y0)]))
    blds = [box(60 * i + 10, 60 * i + 10, 60 * i + 50, 60 * i + 50) for i in range(12)]
    return PedestrianNetwork.from_polylines(nodes, paths, buildings=blds)


def estimates(net: PedestrianNetwork, rng: np.random.Generator) -> pd.DataFrame:
    ids = net.link_ids
    truth = rng.uniform(0.5, 3.0, len(ids))
    expo = rng.exponential(120.0, len(ids))
    n = rng.poisson(truth / 60.0 * expo)
    rows = []
    for method, rate, lo, hi in (
            ("moving_observer", n / expo * 60, n / expo * 30, (n + 2) / expo * 90),
            ("stationary_counter", truth * 1.02, truth * 0.8, truth * 1.2),
            ("ground_truth", truth, np.full(len(ids), np.nan), np.full(len(ids), np.nan))):
        rows.append(pd.DataFrame({"link": ids, "method": method, "rate_per_min": rate,
                                  "lower_per_min": lo, "upper_per_min": hi}))
    return pd.concat(rows, ignore_index=True)


def timed(fn, repeat: int) -> float:
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=3000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-baseline", action="store_true")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    net = grid_network(args.links)
    est = estimates(net, rng)
    clean = grid_network(args.links, degenerate=0)
    est_clean = est[est["link"].isin(clean.link_ids)]
    print(f"network: {len(net.nodes)} nodes, {len(net.links)} links")
    with tempfile.TemporaryDirectory() as d:
        out = Path(d)
        new_map = timed(lambda: plot_rate_map(net, est, out / "map.png"), args.repeat)
        new_rates = timed(lambda: plot_link_rates(est, out / "rates.png"), args.repeat)
        from PIL import Image

        Image.MAX_IMAGE_PIXELS = None  # the baseline's rate figure is ~170,000 px wide

        size = Image.open(out / "rates.png").size
        print(f"new   map.png {new_map:6.2f} s   rates.png {new_rates:6.2f} s "
              f"({size[0]}x{size[1]} px)   [median of {args.repeat}]")
        if args.no_baseline:
            return
        src = subprocess.run(["git", "-C", str(ROOT), "show",
                              f"{BASELINE_COMMIT}:campus_scenario/figures.py"],
                             capture_output=True, text=True, check=True).stdout
        (out / "old_figures.py").write_text(src)
        spec = importlib.util.spec_from_file_location("old_figures", out / "old_figures.py")
        old = importlib.util.module_from_spec(spec)
        sys.modules["old_figures"] = old
        spec.loader.exec_module(old)
        try:
            old.plot_rate_map(net, est, out / "old_map.png")
            crash = "no crash"
        except Exception as exc:
            crash = f"crashes on the degenerate links: {type(exc).__name__}"
        old_map = timed(lambda: old.plot_rate_map(clean, est_clean, out / "old_map.png"), 1)
        old_rates = timed(lambda: old.plot_link_rates(est_clean, out / "old_rates.png"), 1)
        size = Image.open(out / "old_rates.png").size
        print(f"old   map.png {old_map:6.2f} s   rates.png {old_rates:6.2f} s "
              f"({size[0]}x{size[1]} px)   [1 run; old map {crash}]")
        print(f"ratio old/new  map {old_map / new_map:5.1f}x   rates {old_rates / new_rates:5.1f}x")


if __name__ == "__main__":
    main()
