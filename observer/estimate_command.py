"""``campus-mod estimate``: the moving-observer estimator on logged tracks and poses."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from campus_core.registry import Registry
from observer.config import ObserverConfig
from observer.detection import Detection
from observer.errors import ObserverInputError
from observer.interval_rules import INTERVAL_RULES
from observer.speed_rules import SPEED_RULES

#: Exit status of a run or an estimate whose moving observer observed no link: the outputs are
#: written (every moving-observer rate empty) and one line on stderr says so.
EXIT_NOTHING_OBSERVED = 3


def check_out_dir(out: Path) -> Path:
    """``--out``: a folder or nothing yet, under a parent that exists or can be made; one
    clear error otherwise (checked before any log is read).

    Raises
    ------
    ObserverInputError
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ObserverInputError(f"{out}: exists and is not a folder (expected an output "
                                 "folder for --out)")
    for p in out.resolve().parents:
        if p.exists():
            if not p.is_dir():
                raise ObserverInputError(f"{out}: {p} is a file, not a folder (--out)")
            break
    return out


def nothing_observed(estimates) -> bool:
    """Whether the moving observer saw no link at all (every exposure 0)."""
    mo = estimates[estimates["method"] == "moving_observer"]
    return not bool((mo["exposure_s"].to_numpy(float) > 0).any())


def _choices_help(registry: Registry, default: str) -> str:
    """``default D; NAME = SUMMARY, ...`` of every registered rule (``%`` escaped for
    argparse)."""
    rules = ", ".join(f"{e.name} = {e.summary.removesuffix(' (default)')}" if e.summary
                      else e.name for e in registry.entries())
    return f"default {default}; {rules}".replace("%", "%%")


def add_estimator_arguments(parser: argparse.ArgumentParser) -> None:
    """The estimator's own flags (exposure rule, interval, old rules), for ``estimate``.

    Their defaults are None: an absent flag keeps :class:`ObserverConfig`'s default. The
    rules' choices are the names registered when the parser is built
    (:data:`observer.speed_rules.SPEED_RULES`, :data:`observer.interval_rules.INTERVAL_RULES`).
    """
    d = ObserverConfig()
    parser.add_argument("--speed-average", choices=list(SPEED_RULES.names()), default=None,
                        help="exposure rule: " + _choices_help(SPEED_RULES, d.speed_average))
    parser.add_argument("--interval", choices=list(INTERVAL_RULES.names()), default=None,
                        help="confidence interval: "
                        + _choices_help(INTERVAL_RULES, d.interval))
    parser.add_argument("--detection", metavar="HITS/TOTAL|FILE.csv", default=None,
                        help="detection calibration of the tracks' perception (e.g. 214/237, "
                        "or a fusion run's detection.csv, binned by stretch length): rates "
                        "divided by the detection probability, intervals widened for its "
                        "uncertainty; estimates.csv also keeps the uncorrected columns "
                        "(default: none, rates as counted)")
    parser.add_argument("--legacy", action="store_true",
                        help="the estimator's rules before per-link speeds, groups and "
                        "per-link bands (pooled, garwood, no groups, network band)")


def config_from_args(args: argparse.Namespace) -> ObserverConfig:
    """ObserverConfig from the parsed flags; flags the parser does not define keep defaults."""
    d = ObserverConfig()
    kw = {
        "range_m": getattr(args, "range_m", d.range_m),
        "fov_deg": getattr(args, "fov_deg", d.fov_deg),
        "confidence": getattr(args, "confidence", d.confidence),
        "obs_rate_hz": getattr(args, "obs_rate_hz", None) or d.obs_rate_hz,
        "occlusion": bool(getattr(args, "occlusion", d.occlusion)),
    }
    for name in ("speed_average", "interval"):
        v = getattr(args, name, None)
        if v is not None:
            kw[name] = v
    detection = getattr(args, "detection", None)
    if detection is not None:
        kw["detection"] = Detection.parse(detection, "--detection")
    if getattr(args, "legacy", False):
        return ObserverConfig.legacy(**kw)
    return ObserverConfig(**kw)


def run_estimate(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod estimate``; returns the exit status.

    Bad logs or config (:class:`ObserverInputError`) give one line on stderr and status 2;
    a bad network (the network reader's own error) is left to the caller. Logs that let the
    moving observer see no link write the outputs, say so in one line and return
    :data:`EXIT_NOTHING_OBSERVED`.
    """
    try:
        return _run(args)
    except ObserverInputError as exc:
        print(f"campus-mod: error: {exc}", file=sys.stderr)
        return 2


def _run(args: argparse.Namespace) -> int:
    # the estimator's modules load scipy and pandas: only once there is work to do
    from observer.estimate import estimate_from_logs
    from observer.estimate_figures import write_figures
    from observer.geojson import write_estimates_geojson
    from observer.io import write_estimates_csv, write_observations_csv, write_profile_csv
    from observer.logs import check_crs, lonlat_to_map, read_table
    from sumo_net.net_reader import load_network

    cfg = config_from_args(args)
    crs = check_crs(getattr(args, "crs", None))
    quiet = bool(getattr(args, "quiet", False))
    out = check_out_dir(Path(getattr(args, "out", "out") or "out"))
    t0 = time.perf_counter()
    net = load_network(args.net, getattr(args, "poly", None),
                       node_rule=getattr(args, "node_rule", None) or "auto")
    tracks = read_table(args.tracks)
    poses = read_table(args.poses)
    if crs == "EPSG:4326":
        proj = net.projection()
        tracks = lonlat_to_map(tracks, proj, str(args.tracks), has_yaw=False)
        poses = lonlat_to_map(poses, proj, str(args.poses), has_yaw=True)
    res = estimate_from_logs(net, tracks, poses, cfg, tracks_name=str(args.tracks),
                             poses_name=str(args.poses))
    for note in res.notes:
        print(f"campus-mod: note: {note}", file=sys.stderr)
    write_estimates_csv(res.estimates, out / "estimates.csv")
    write_estimates_geojson(net, res.estimates, out / "estimates.geojson")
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
              + (f"rates corrected for detection {cfg.detection.describe()}; "
                 if cfg.detection is not None else "") +
              f"wrote {out}/estimates.csv, estimates.geojson, observations.csv, profile.csv")
    if nothing_observed(res.estimates):
        print(f"campus-mod: the logs let the moving observer observe no link (no track point "
              f"inside the sensing region on a link); {out}/estimates.csv has every rate empty "
              f"(exit {EXIT_NOTHING_OBSERVED})", file=sys.stderr)
        return EXIT_NOTHING_OBSERVED
    return 0
