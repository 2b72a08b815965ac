"""The leg_tracker demo bag through `perceive`: distinct tracks and a plot over the scans.

    python benchmarks/demo_bag_tracks.py [-o docs/perceive_demo_tracks.png]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from fusion.bag_reader import read_scans
from fusion.recorded_lidar import perceive_scans

DEMO = (Path(__file__).resolve().parents[1]
        / "tests/data/rosbags/leg_tracker/demos/demo_stationary_simple_environment.bag")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path,
                    default=Path(__file__).resolve().parents[1] / "docs/perceive_demo_tracks.png")
    a = ap.parse_args(argv)
    scans = read_scans([DEMO], "/scan")
    res = perceive_scans(scans)
    tr = res.tracks
    n = tr["track_id"].nunique()
    xy, _, _ = scans.points()
    fig, ax = plt.subplots(figsize=(7, 6), dpi=110)
    sub = np.random.default_rng(0).choice(len(xy), min(len(xy), 60000), replace=False)
    ax.scatter(xy[sub, 0], xy[sub, 1], s=0.2, c="0.75", label="all returns (1,265 scans)")
    g = res.grids[0]
    jy, ix = np.nonzero(g.occupied)
    ax.scatter(g.origin_xy[0] + (ix + 0.5) * g.resolution_m,
               g.origin_xy[1] + (jy + 0.5) * g.resolution_m, s=0.5, c="0.35", marker="s",
               label="learned background")
    t0 = scans.t_s[0]
    for k, (tid, grp) in enumerate(tr.groupby("track_id")):
        c = plt.cm.tab10(k % 10)
        ax.plot(grp.x_m, grp.y_m, "-", lw=1.4, color=c,
                label=f"track {tid}: {grp.time_s.min() - t0:.0f}-{grp.time_s.max() - t0:.0f} s")
    ax.plot(0, 0, "k^", ms=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, scanner frame)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"leg_tracker demo_stationary_simple_environment: {n} tracks")
    ax.legend(fontsize=6, loc="upper left", markerscale=6)
    fig.tight_layout()
    fig.savefig(a.output)
    print(f"{n} distinct tracks over {len(scans)} scans ({scans.t_s[-1] - t0:.1f} s) -> "
          f"{a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
