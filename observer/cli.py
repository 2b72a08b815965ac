"""``campus-mod estimate``: the moving-observer estimator on logged tracks and poses."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from observer.config import ObserverConfig
from observer.estimate import estimate_from_logs
from observer.io import (
    write_estimates_csv,
    write_figures,
    write_observations_csv,
    write_profile_csv,
)
from observer.logs import read_table


def config_from_args(args: argparse.Namespace) -> ObserverConfig:
    """ObserverConfig from the parsed flags; flags the parser does not define keep defaults."""
    d = ObserverConfig()
    kw = {
        "range_m": getattr(args, "range_m", d.range_m),
        "fov_deg": getattr(args, "fov_deg", d.fov_deg),
        "confidence": getattr(args, "confidence", d.confidence),
        "obs_rate_hz": getattr(args, "obs_rate_hz", None) or d.obs_rate_hz,
        "speed_average": getattr(args, "speed_average", None) or d.speed_average,
        "occlusion": bool(getattr(args, "occlusion", d.occlusion)),
    }
    return ObserverConfig(**kw)


def run_estimate(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod estimate``; returns the exit status (InputError -> caller)."""
    from sumo_net.network import load_network

    cfg = config_from_args(args)
    quiet = bool(getattr(args, "quiet", False))
    t0 = time.perf_counter()
    net = load_network(args.net, getattr(args, "poly", None))
    tracks = read_table(args.tracks)
    poses = read_table(args.poses)
    res = estimate_from_logs(net, tracks, poses, cfg, tracks_name=str(args.tracks),
                             poses_name=str(args.poses))
    for note in res.notes:
        print(f"campus-mod: note: {note}", file=sys.stderr)
    out = Path(getattr(args, "out", "out") or "out")
    write_estimates_csv(res.estimates, out / "estimates.csv")
    write_observations_csv(res.observations, out / "observations.csv")
    write_profile_csv(res.profile, out / "profile.csv")
    if not getattr(args, "no_figures", False):
        write_figures(res.estimates, res.profile, out)
    if not quiet:
        e = res.estimates
        seen = int((e["exposure_s"] > 0).sum())
        print(f"estimated {seen}/{len(e)} links from {len(res.observations)} independent "
              f"windows ({res.candidates} candidates), pooled walking speed "
              f"{res.pooled_speed_mps:.2f} m/s, in {time.perf_counter() - t0:.1f} s; "
              f"wrote {out}/estimates.csv, observations.csv, profile.csv")
    return 0
