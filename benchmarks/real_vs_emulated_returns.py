"""Real laser returns of walking people against the emulated person model.

Per labelled person of the leg_tracker training bags (positive_1..4, 6, 7, extracted), at its
range from the scanner: the number of returns (scan points within RADIUS_M of one of its
labelled legs) and the cluster width (distance between its first and last return in scan
order). The emulator (:class:`fusion.lidar.Lidar`, no noise) casts the same scanner (0.3516
deg, 270 deg, 11 m) at persons at the same ranges, walking across and along the beam with
random gait phases, for the two person models of ``lidar.body``: ``circle`` (the default,
one 0.22 m body) and ``legs`` (two 0.07 m legs). Run from the repository root:

    python benchmarks/real_vs_emulated_returns.py [--markdown docs/x.md]
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

from fusion.bag_reader import read_scans
from fusion.config import LidarConfig
from fusion.labelled_scans import group_legs
from fusion.lidar import Lidar
from fusion.world import StaticWorld

ROOT = Path(__file__).resolve().parents[1] / "tests/data/rosbags/leg_tracker"
BAGS = (1, 2, 3, 4, 6, 7)
RADIUS_M = 0.2
BINS_M = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.0)


def real_rows(root: Path):
    from fusion.bag_reader import read_pose_arrays

    rows = []
    d = root / "training_scans_res=0.33"
    for i in BAGS:
        p = d / f"positive_{i}_extracted.bag"
        scans = read_scans([p], "/training_scan")
        legs = read_pose_arrays([p], "/leg_cluster_positions")
        xy, fr, _ = scans.points()
        for k, lg in enumerate(legs[:len(scans)]):
            q = xy[fr == k]
            for g in group_legs(lg):
                d2 = np.min(np.hypot(q[:, None, 0] - lg[g, 0], q[:, None, 1] - lg[g, 1]), 1)
                pts = q[d2 <= RADIUS_M]
                c = lg[g].mean(0)
                w = np.hypot(*(pts[-1] - pts[0])) if len(pts) > 1 else 0.0
                rows.append((np.hypot(*c), len(pts), w, len(g)))
    return np.array(rows)


def emulated_rows(body: str, ranges: np.ndarray, rng: np.random.Generator):
    cfg = LidarConfig(rate_hz=7.5, fov_deg=270.0, resolution_deg=0.3516, max_range_m=11.0,
                      range_sigma_m=0.0, dropout_prob=0.0, mount_x_m=0.0, body=body)
    lidar = Lidar(cfg)
    world = StaticWorld.build(())
    n = len(ranges)
    bearing = rng.uniform(-np.pi / 2, np.pi / 2, n)
    xy = np.c_[ranges * np.cos(bearing), ranges * np.sin(bearing)]
    heading = rng.uniform(0, 2 * np.pi, n)
    speed = 1.3
    vxy = speed * np.c_[np.cos(heading), np.sin(heading)]
    t = rng.uniform(0, 10, n)
    phase = rng.uniform(0, 2 * np.pi, n)
    # one frame per person (each alone in its scan)
    r, lab = lidar.measure(np.zeros((n, 2)), np.zeros(n), world, np.arange(n), xy, vxy, t,
                           noise=False, person_phase_rad=phase)
    ang = lidar.beam_angles_rad
    rows = []
    for k in range(n):
        hit = np.nonzero(lab[k] == k)[0]
        if len(hit) == 0:
            rows.append((ranges[k], 0, 0.0))
            continue
        pts = np.c_[r[k, hit] * np.cos(ang[hit]), r[k, hit] * np.sin(ang[hit])]
        rows.append((ranges[k], len(hit), np.hypot(*(pts[-1] - pts[0]))))
    return np.array(rows)


def table(real, circle, legs) -> str:
    lines = ["| range (m) | persons | real returns | circle returns | legs returns | "
             "real width (m) | circle width (m) | legs width (m) |",
             "|---|---|---|---|---|---|---|---|"]

    def q(v):
        if not len(v):
            return "-"
        a, m, b = np.percentile(v, [25, 50, 75])
        return f"{m:.3g} [{a:.3g}, {b:.3g}]"

    for lo, hi in itertools.pairwise(BINS_M):
        sel = [x[(x[:, 0] >= lo) & (x[:, 0] < hi)] for x in (real, circle, legs)]
        lines.append(f"| {lo:g}-{hi:g} | {len(sel[0])} | {q(sel[0][:, 1])} | {q(sel[1][:, 1])} "
                     f"| {q(sel[2][:, 1])} | {q(sel[0][:, 2])} | {q(sel[1][:, 2])} | "
                     f"{q(sel[2][:, 2])} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bags", type=Path, default=ROOT)
    ap.add_argument("--markdown", type=Path)
    a = ap.parse_args(argv)
    real = real_rows(a.bags)
    rng = np.random.default_rng(30)
    ranges = real[:, 0]
    circle = emulated_rows("circle", ranges, rng)
    legs = emulated_rows("legs", ranges, np.random.default_rng(31))
    text = ("Median [quartiles] per range bin; real: labelled persons of leg_tracker "
            f"positive_{{1,2,3,4,6,7}}_extracted ({len(real)} person-scans, "
            f"{int((real[:, 3] == 1).sum())} with one labelled leg); emulated: the same "
            "ranges, fusion.lidar.Lidar at 0.3516 deg, no noise.\n\n"
            + table(real, circle, legs))
    print(text)
    if a.markdown:
        a.markdown.write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
