"""Score `perceive`'s pipeline on the real laser scans of the leg_tracker bags.

Tuning uses only positive_1..4 (the full sequences, scored on their extracted labelled scans)
and the first half of negative_2; the chosen config is then reported on the held-out
positive_6, positive_7 and the second half of negative_2. Run from the repository root:

    python benchmarks/leg_tracker_scores.py            # tune, then report held-out
    python benchmarks/leg_tracker_scores.py --no-tune  # report the shipped defaults

The grid below is the last of four rounds (the earlier ones: hit_threshold 5-60, t_q_frames
3-25, lambda 0.3/0.6, occupied_fraction 0.3-0.97, window_s inf/6), all on the training bags.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from scipy.stats import poisson

from fusion.background_grid import background_grids
from fusion.bag_reader import read_scans
from fusion.labelled_scans import false_tracks_per_min, pooled, read_labels, score_tracks
from fusion.recorded_lidar import RecordedPerceptionConfig, perceive_scans

ROOT = Path(__file__).resolve().parents[1] / "tests/data/rosbags/leg_tracker"
TRAIN = (1, 2, 3, 4)
HELD_OUT = (6, 7)
NEG_TOPIC = "/rear_scan"
FT_TARGET = 1.5


def full_topic(i: int) -> str:
    return "right_scan" if i <= 5 else "/rear_scan"


def load(root: Path):
    d = root / "training_scans_res=0.33"
    pos = {i: (read_scans([d / f"positive_not_extracted/positive_{i}.bag"], full_topic(i)),
               read_labels(d / f"positive_{i}_extracted.bag")) for i in TRAIN + HELD_OUT}
    neg = read_scans([d / "negative_2.bag"], NEG_TOPIC)
    mid = neg.t_s[0] + 0.5 * (neg.t_s[-1] - neg.t_s[0])
    halves = (neg.select(neg.t_s <= mid), neg.select(neg.t_s > mid))
    return pos, halves


_GRIDS: dict = {}


def _run(scans, cfg):
    """perceive_scans, the background grids learned once per (log, background config)."""
    key = (id(scans), cfg.background, cfg.max_range_m)
    if key not in _GRIDS:
        bg = replace(cfg.background, max_range_m=min(cfg.background.max_range_m,
                                                     cfg.max_range_m))
        _GRIDS[key] = background_grids(scans.t_s, scans.range_m, scans.angles_rad(),
                                       np.zeros((len(scans), 3)), bg)
    return perceive_scans(scans, cfg, background=_GRIDS[key])


def evaluate(cfg, pos, ids, neg):
    scores = [score_tracks(_run(pos[i][0], cfg).tracks, pos[i][1]) for i in ids]
    nt = _run(neg, cfg).tracks
    dur = neg.t_s[-1] - neg.t_s[0]
    return pooled(scores), scores, false_tracks_per_min(nt, dur), nt["track_id"].nunique(), dur


def grid():
    base = RecordedPerceptionConfig()
    for thr, alpha, frac, hr, tq in itertools.product(
            (25.0, 40.0), (0.5, 0.8), (0.5, 0.7, 0.9), (0, 1), (8.0,)):
        yield replace(base, hit_threshold=thr,
                      dynamic_means=replace(base.dynamic_means, t_q_frames=tq, alpha=alpha),
                      background=replace(base.background, occupied_fraction=frac,
                                         hit_radius_cells=hr))


def describe(cfg) -> dict:
    return {"hit_threshold": cfg.hit_threshold, "t_q_frames": cfg.dynamic_means.t_q_frames,
            "window_s": cfg.background.window_s,
            "occupied_fraction": cfg.background.occupied_fraction,
            "require_pair": cfg.detector.require_pair,
            "lambda_m2": cfg.dynamic_means.lambda_m2, "alpha": cfg.dynamic_means.alpha,
            "df_sigma_rad2": cfg.df_sigma_rad2,
            "hit_radius_cells": cfg.background.hit_radius_cells}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bags", type=Path, default=ROOT)
    ap.add_argument("--no-tune", action="store_true")
    ap.add_argument("--json", type=Path, help="write the result here")
    a = ap.parse_args(argv)
    t0 = time.time()
    pos, (neg_train, neg_test) = load(a.bags)
    best = RecordedPerceptionConfig()
    if not a.no_tune:
        rows = []
        for cfg in grid():
            sc, _, ft, _, _ = evaluate(cfg, pos, TRAIN, neg_train)
            rows.append((sc.matched_share, ft, cfg))
            print(f"train {describe(cfg)}: matched {sc.matched_share:.3f} "
                  f"median {sc.median_error_m:.3f} m, false {ft:.2f}/min", flush=True)
        # The best matched share among the configs whose false tracks on the tuning half are
        # consistent with the target rate: P(N >= n | 1.5/min over the half) >= 0.1 (the half
        # lasts under half a minute, so 0, 1 and 2 false tracks all fit 1.5/min; a rate
        # read off one such half, 2.08/min per track, is no test on its own).
        dur_min = (neg_train.t_s[-1] - neg_train.t_s[0]) / 60.0
        ok = [r for r in rows
              if poisson.sf(round(r[1] * dur_min) - 1, FT_TARGET * dur_min) >= 0.1]
        pick = max(ok or rows, key=lambda r: (r[0], -r[1]))
        best = pick[2]
        print(f"chosen on training: {describe(best)} (matched {pick[0]:.3f}, "
              f"false {pick[1]:.2f}/min)")
    tr, _, ft_tr, _, _ = evaluate(best, pos, TRAIN, neg_train)
    ho, per, ft, nft, dur = evaluate(best, pos, HELD_OUT, neg_test)
    out = {"config": describe(best),
           "train": {"matched_share": tr.matched_share, "median_error_m": tr.median_error_m,
                     "false_tracks_per_min": ft_tr},
           "held_out": {"matched_share": ho.matched_share, "n_person_scans": ho.n_persons,
                        "n_matched": ho.n_matched, "median_error_m": ho.median_error_m,
                        "per_bag": {f"positive_{i}": {"matched_share": s.matched_share,
                                                      "median_error_m": s.median_error_m,
                                                      "n_person_scans": s.n_persons}
                                    for i, s in zip(HELD_OUT, per, strict=True)},
                        "negative_2_second_half": {"false_tracks": nft, "duration_s": dur,
                                                   "false_tracks_per_min": ft}},
           "seconds": time.time() - t0}
    print(json.dumps(out, indent=1))
    if a.json:
        a.json.write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
