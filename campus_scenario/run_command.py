"""``campus-mod run``: simulate a scenario and estimate every link three ways.

Outputs in ``--out DIR``:

- ``estimates.csv``: every link x {moving_observer, stationary_counter, ground_truth};
- ``truth.csv``: every link-entry event (person, link, time, speed) and whether the walker
  passed the link's stationary counter (the counting rule of :mod:`campus_scenario.counters`);
- ``tracks.csv``, ``poses.csv``: the perception output and shuttle poses, in the format
  ``campus-mod estimate`` reads (re-estimating them reproduces the moving_observer rows);
- ``observations.csv``, ``profile.csv``: accepted windows and the sliding-window profile;
- ``counters.csv``: stationary-counter counts per link and minute;
- ``walkers.csv``, ``paces.csv`` (realistic walkers only): every drawn walker (group, pace
  factor, stop) and every link's mean pace (:mod:`campus_scenario.crowd`);
- ``detection.txt`` (fusion perception only): ``HITS/TOTAL`` of this run's tracks measured
  against its true walkers by the observer's own windows
  (:func:`observer.detection_calibration.calibrate_detection`), the value for ``--detection`` or
  ``perception.detection`` of runs and logs of the same perception; ``detection.csv`` the
  same binned by the windows' stretch length (``min_length_m, hits, total``; the tables of
  several runs add up bin by bin), for ``--detection FILE`` or the inline table of
  ``perception.detection``;
- ``summary.json``: resolved config, seeds, versions, headline metrics, ``completed``, and
  ``detection`` (the calibration applied, if any, and the one measured);
- ``rates.png``, ``map.png``; and ``sumo/`` with a ``.sumocfg`` that replays the run (its
  walkers, counters and the shuttles on the routes they drove) for sumo-gui / ``sumo -c``.

Each of these is written by one output writer (:mod:`campus_scenario.writers`); the
scenario's ``[output] writers`` (or ``--writers``) selects them, and a writer registered in
``campus_scenario.writers.WRITERS`` (e.g. ``parquet``: the tables as ``NAME.parquet``) is
selected the same way.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import shapely

from campus_scenario.accuracy import estimate_stats
from campus_scenario.budget import check_budget, check_shuttle_count
from campus_scenario.config import OutputConfig, ScenarioConfig, load_scenario, replace
from campus_scenario.cosim import SimulationResult, check_scenario, configured_rates
from campus_scenario.counters import COUNTER_SOURCES
from campus_scenario.outdir import check_target, output_folder
from campus_scenario.progress import Progress
from campus_scenario.scenario_map import scenario_network
from campus_scenario.scenario_pipeline import estimator_config, measure_detection, run_pipeline
from campus_scenario.signals import StopRequest, graceful_stop
from campus_scenario.table_writers import LogWriter
from campus_scenario.versions import versions
from campus_scenario.writers import WRITERS, OutputWriter, RunRecord, RunSetup
from observer.estimate import EstimateResult
from observer.estimate_command import EXIT_NOTHING_OBSERVED, nothing_observed
from observer.rows import RELIABLE_EXPOSURE_S, UNCORRECTED_COLUMNS, reliable
from sumo_net import stepper
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork


@dataclass
class RunOutput:
    """A finished run: the simulation, the observer's result and the combined table."""

    sim: SimulationResult
    observer: EstimateResult
    estimates: pd.DataFrame
    summary: dict[str, Any]


def apply_overrides(cfg: ScenarioConfig, args: argparse.Namespace) -> ScenarioConfig:
    """Command-line options over the scenario file."""
    if getattr(args, "net", None):
        cfg = replace(cfg, map=str(Path(args.net).resolve()))
    if getattr(args, "duration", None) is not None:
        cfg = replace(cfg, duration_s=float(args.duration))
    if getattr(args, "seed", None) is not None:
        cfg = replace(cfg, seed=int(args.seed))
    if getattr(args, "perception", None):
        cfg = replace(cfg, perception=replace(cfg.perception, mode=args.perception))
    if getattr(args, "policy", None):
        cfg = replace(cfg, shuttle=replace(cfg.shuttle, policy=args.policy))
    if getattr(args, "lookahead", None) is not None:
        cfg = replace(cfg, shuttle=replace(cfg.shuttle, lookahead_links=int(args.lookahead)))
    if getattr(args, "writers", None):
        names = tuple(n.strip() for n in args.writers.split(",") if n.strip())
        cfg = replace(cfg, output=replace(cfg.output, writers=names))
    if getattr(args, "pedestrian_model", None):
        cfg = replace(cfg, sumo=replace(cfg.sumo, pedestrian_model=args.pedestrian_model))
    if getattr(args, "shuttle_drive", None):
        cfg = replace(cfg, shuttle=replace(cfg.shuttle, drive=args.shuttle_drive))
    if getattr(args, "node_rule", None):
        cfg = replace(cfg, node_rule=args.node_rule)
    if getattr(args, "vehicles", None):
        cfg = replace(cfg, shuttle=replace(cfg.shuttle, count=int(args.vehicles),
                                           start_links=()))
    return cfg


def _versions() -> dict[str, str]:
    return versions()


def make_writers(output: OutputConfig, figures: bool | None = None) -> list[OutputWriter]:
    """One instance of each writer the output config selects (:meth:`OutputConfig.selected
    <campus_scenario.config.OutputConfig.selected>`), in its order; ``figures`` overrides
    ``output.figures``."""
    if figures is not None:
        output = replace(output, figures=figures)
    return [WRITERS.get(name)() for name in output.selected()]


def run_scenario(cfg: ScenarioConfig, base: Path, out: Path, quiet: bool = True,
                 figures: bool | None = None, stop: StopRequest | None = None,
                 shown_as: Path | None = None, live_port: int | None = None,
                 writers: Sequence[OutputWriter] | None = None,
                 net: PedestrianNetwork | None = None, publisher: Any = None) -> RunOutput:
    """Simulate, estimate and write every output of one run into ``out``.

    Parameters
    ----------
    cfg : ScenarioConfig
    base : Path
        Directory relative map paths refer to.
    out : Path
        Output directory (created).
    quiet : bool
        No progress bar.
    figures : bool, optional
        Override ``cfg.output.figures``.
    stop : StopRequest, optional
        Ends the simulation early when requested; the outputs are then written for what was
        simulated, with ``completed = false``.
    shown_as : Path, optional
        The folder named in messages and notes (default ``out``), when ``out`` is a temporary
        folder that will replace it.
    live_port : int, optional
        Serve the live page on this localhost port while the run simulates (0: any free
        port); see :mod:`campus_scenario.live_publisher`.
    writers : sequence of OutputWriter, optional
        The run's output writers, in the order they write (default: those of
        ``cfg.output``, :func:`make_writers`).
    net : PedestrianNetwork, optional
        The scenario's network, already loaded (default: loaded from ``cfg.map``).
    publisher : LivePublisher, optional
        A live view started by the caller (:func:`start_live`), which keeps its server open
        after the run; instead of ``live_port``.
    """
    net = scenario_network(cfg, base) if net is None else net
    out.mkdir(parents=True, exist_ok=True)
    writers = list(make_writers(cfg.output, figures) if writers is None else writers)
    bar = Progress(f"{cfg.name}: simulating", enabled=None if not quiet else False)
    with contextlib.ExitStack() as drawing:
        setup = RunSetup(cfg, net, out, drawing)
        for w in writers:  # first: the figures fork before SUMO and any server thread start
            w.start(setup)
        with contextlib.ExitStack() as stack:
            if publisher is None and live_port is not None:
                publisher = start_live(cfg, net, live_port, stack)
            # the observer estimates from tracks.csv and poses.csv, exactly as `estimate`
            # reads them; without their writer those files go to a scratch folder
            logs_dir = out if any(isinstance(w, LogWriter) for w in writers) else Path(
                stack.enter_context(tempfile.TemporaryDirectory(prefix="campus-mod-logs-")))
            try:
                run = run_pipeline(cfg, out / "sumo", net=net, progress=bar, logs_dir=logs_dir,
                                   logs_shown_as=shown_as or out, stop=stop, tick=publisher,
                                   defer_logs=True, writers=writers)
            finally:
                bar.close()
            if publisher is not None:
                publisher.finish(run.sim.sim_time_s, run.estimates())
                run.timing_s["live_snapshots"] = publisher.published
                run.timing_s["live_publishing"] = publisher.busy_s
            calibration = measure_detection(run, cfg)
        return _write_outputs(cfg, net, out, run, writers, calibration)


def start_live(cfg: ScenarioConfig, net, port: int, stack: contextlib.ExitStack,
               realtime: float | None = None):
    """Start the live page's server (closed by ``stack``) and its publisher (``realtime``:
    simulated seconds per wall second, :class:`campus_scenario.live_publisher.Pacer`)."""
    from campus_scenario.live_publisher import LivePublisher
    from campus_scenario.live_server import LiveServer
    from campus_scenario.view import live_page

    server = LiveServer(live_page(net, title=f"{cfg.name} (live)",
                                  confidence=cfg.observer.confidence),
                        port=port, n_links=len(net.link_ids)).start()
    stack.callback(server.close)
    print(f"campus-mod: live view at {server.url}", file=sys.stderr, flush=True)
    resolved, routes = check_scenario(cfg, net)
    truth = configured_rates(resolved, net, routes) * 60.0  # as estimates.csv's ground truth
    t_end = cfg.warmup_s + cfg.duration_s
    # the estimator of the run itself: corrected for detection under a fusion calibration
    return LivePublisher(net, estimator_config(cfg), server, truth, t_end, realtime=realtime,
                         warmup_s=cfg.warmup_s)


#: Name kept for callers of the earlier private helper.
_start_live = start_live


def linger(publisher, stop: StopRequest, linger_s: float | None) -> None:
    """After the run: keep serving the live page's final state until a stop signal (Ctrl-C)
    or ``linger_s`` seconds (None: until the signal)."""
    if linger_s is not None and linger_s <= 0:
        return
    until = "Ctrl-C" if linger_s is None else f"Ctrl-C or {linger_s:g} s"
    print(f"campus-mod: the run has ended; the live view at {publisher.server.url} shows its "
          f"final state until {until}", file=sys.stderr, flush=True)
    t0 = time.monotonic()
    while not stop.requested and (linger_s is None or time.monotonic() - t0 < linger_s):
        time.sleep(0.1)


def _write_outputs(cfg: ScenarioConfig, net, out: Path, run, writers: Sequence[OutputWriter],
                   calibration=None) -> RunOutput:
    """Every output of a finished (or stopped) run: one :class:`RunRecord
    <campus_scenario.writers.RunRecord>` handed to each writer in turn (``calibration``: the
    detection measured on the run, :func:`campus_scenario.scenario_pipeline.measure_detection`).
    The summary is built when a writer first reads it (the figures are drawn meanwhile) and
    settled after the last writer."""
    sim, obs = run.sim, run.observers[""]
    est = run.estimates()

    def build_summary() -> dict[str, Any]:
        extra = {k: round(v, 3) for k, v in run.timing_s.items() if k.startswith("live_")}
        summary = _summary(cfg, sim, obs, est, run.timing_s["simulation"],
                           run.timing_s["estimation"], extra)
        applied = obs.estimates.columns.isin(UNCORRECTED_COLUMNS).any()
        if applied or calibration is not None:
            summary["detection"] = detection_summary(cfg, est, sim, calibration, bool(applied))
        return summary

    record = RunRecord(cfg, net, out, run, est, build_summary, calibration)
    for w in writers:
        w.write(record)
    return RunOutput(sim, obs, est, record.settle())


#: Links with less exposure than this (s) are reported apart from the headline: the one
#: exposure rule of estimates.csv's ``reliable`` column (:data:`observer.rows.RELIABLE_EXPOSURE_S`).
MIN_HEADLINE_EXPOSURE_S = RELIABLE_EXPOSURE_S


def detection_summary(cfg: ScenarioConfig, est: pd.DataFrame, sim: SimulationResult,
                      calibration, applied: bool) -> dict[str, Any]:
    """summary.json's ``detection``: the calibration applied to the moving observer (and its
    headline without the correction) and the one measured on this run."""
    out: dict[str, Any] = {"applied": None, "measured": None}
    det = cfg.perception.detection
    if applied and det is not None:
        mo = est["method"] == "moving_observer"
        raw = est.copy()
        for col in ("rate_per_min", "lower_per_min", "upper_per_min"):
            raw.loc[mo, col] = raw.loc[mo, f"uncorrected_{col}"]
        out["applied"] = {**det.as_dict(), "posterior_sd": det.posterior_sd(),
                          "uncorrected_metrics": headline(
                              raw, sim.link_rate_per_s * 60.0, cfg.observer.confidence,
                              methods=("moving_observer",))["moving_observer"]}
    if calibration is not None:
        out["measured"] = calibration.as_dict()
    return out


def headline(est: pd.DataFrame, truth_rate_per_min: np.ndarray, confidence: float,
             methods: tuple[str, ...] = ("moving_observer", "stationary_counter"),
             ) -> dict[str, dict[str, float]]:
    """Per method: the exposure-weighted (pooled) estimate / truth and the CI coverage over
    links with at least :data:`MIN_HEADLINE_EXPOSURE_S` of exposure, those links apart, and
    the per-link means over every estimated link (the unweighted view).

    The pooled ratio is the sum of ``rate x exposure`` (the count, divided by the detection
    probability when a calibration corrects the rates) over the sum of ``truth x exposure``.
    """
    out: dict[str, dict[str, float]] = {}
    truth = np.asarray(truth_rate_per_min, dtype=float)
    for method in methods:
        g = est[est["method"] == method]
        st = estimate_stats(g["rate_per_min"], g["lower_per_min"], g["upper_per_min"], truth)
        expo = g["exposure_s"].to_numpy(float)
        enough = reliable(expo)
        lo, hi = g["lower_per_min"].to_numpy(float), g["upper_per_min"].to_numpy(float)
        expected = float((truth[enough] * expo[enough] / 60.0).sum())
        counted = float(g["count"].to_numpy()[enough].sum())
        corrected = ("uncorrected_rate_per_min" in g.columns and method == "moving_observer"
                     and not np.array_equal(g["rate_per_min"], g["uncorrected_rate_per_min"],
                                            equal_nan=True))
        if corrected:  # the count over the detection probability
            counted = float((g["rate_per_min"].to_numpy(float)[enough]
                             * expo[enough] / 60.0).sum())
        out[method] = {
            "pooled_ratio_to_truth": (counted / expected if expected > 0 else float("nan")),
            f"ci{round(confidence * 100)}_coverage_enough_exposure": (
                float(((lo <= truth) & (truth <= hi))[enough].mean()) if enough.any()
                else float("nan")),
            "mean_ci_width_enough_exposure_per_min": (float((hi - lo)[enough].mean())
                                                      if enough.any() else float("nan")),
            "links_enough_exposure": int(enough.sum()),
            "links_low_exposure": int(((expo > 0) & ~enough).sum()),
            "links_unobserved": int((expo == 0).sum()),
            "min_headline_exposure_s": MIN_HEADLINE_EXPOSURE_S,
            "links_estimated": st["n"],
            "mean_rate_per_min": st["mean_estimate"],
            "mean_ratio_to_truth": st["mean_ratio"],
            "rmse_per_min": st["rmse"],
            f"ci{round(confidence * 100)}_coverage": st["coverage"],
            "mean_ci_width_per_min": st["mean_ci_width"],
            "total_count": int(g["count"].sum()),
            "total_exposure_s": float(g["exposure_s"].sum()),
        }
    return out


def _summary(cfg, sim: SimulationResult, obs: EstimateResult, est, t_sim, t_est,
             extra_timing: dict | None = None):
    extra_timing = extra_timing or {}
    truth = sim.link_rate_per_s * 60.0
    return {
        "scenario": cfg.to_dict(),
        "seed": cfg.seed,
        "sumo_seed": sim.sumo_seed,
        "network": str(sim.net.source),
        "links": len(sim.net.links),
        "completed": sim.completed,
        "simulated_s": sim.measured_s,
        "requested_s": cfg.duration_s,
        "measurement_window_s": [sim.warmup_s, sim.sim_time_s],
        "versions": _versions(),
        "metrics": headline(est, truth, cfg.observer.confidence),
        "walkers_entered": int(sim.truth["in_window"].sum()),
        "ground_truth": {
            "nominal_rate_per_min": float(np.mean(truth)),
            "realised_rate_per_min": (float(sim.truth_counts().sum())
                                      / (len(truth) * sim.measured_s / 60.0)
                                      if sim.measured_s > 0 else float("nan")),
        },
        "walks_finished": len(sim.walk_speeds_mps),
        "realised_walk_speed_mps": {
            "mean": float(np.mean(sim.walk_speeds_mps)) if len(sim.walk_speeds_mps) else None,
            "sd": float(np.std(sim.walk_speeds_mps)) if len(sim.walk_speeds_mps) else None,
        },
        "persons_counted": int(sim.counter_count.sum()),
        "counter_source": COUNTER_SOURCES[cfg.sumo.pedestrian_model],
        "track_rows": len(sim.tracks),
        "observations": len(obs.observations),
        "candidate_windows": obs.candidates,
        "pooled_speed_mps": obs.pooled_speed_mps,
        "link_visits": sim.visits,
        "node_rule": sim.net.node_rule,
        "shuttle_network": shuttle_coverage(sim.net, est, sim.visits, cfg.observer.range_m),
        "observer_notes": obs.notes,
        "timing_s": {"simulation": round(t_sim, 3), "estimation": round(t_est, 3),
                     "sumo_stepping": round(sim.sumo_step_wall_s, 3),
                     "sumo_start": round(sim.sumo_start_wall_s, 3), **extra_timing},
    }


def shuttle_coverage(net: PedestrianNetwork, est: pd.DataFrame, visits: dict[str, int],
                     range_m: float) -> dict[str, Any]:
    """What the shuttles could drive and what the moving observer saw (summary.json).

    Parameters
    ----------
    net : PedestrianNetwork
    est : DataFrame
        estimates.csv rows; a link is *observed* when its moving-observer exposure is > 0.
    visits : dict
        Drive link id -> entries (the policy's counts).
    range_m : float
        Sensing range (m): a link is *in reach* of the drive network when its centre line comes
        this close to where the shuttle can drive (:attr:`PedestrianNetwork.drive_lines`: its
        lanes and the junction interiors between them). Where the walking links are separate
        footways beside the roads, none is driven along, but those beside the roads are seen.

    Returns
    -------
    dict
        ``vclass``; ``drive_links`` (the shuttle's strongly connected network), how many were
        driven and their length (m); ``drivable_links`` (walking links driven along) and how
        many of them were observed; ``links_in_reach`` and how many of them were observed;
        ``observed_links`` of all ``links``.
    """
    mo = est[est["method"] == "moving_observer"]
    seen = dict(zip(mo["link"], mo["exposure_s"].to_numpy(float) > 0, strict=True))
    drivable = [lk.id for lk in net.drivable_links]
    lines = list(net.drive_lines) or [
        d.geometry if d.geometry is not None else net.link(d.link).geometry
        for d in net.drive_links.values() if d.geometry is not None or d.link in net.links]
    reach: list[str] = []
    if lines:
        # exact distances from a tree of the drive lines (buffering their union costs about
        # a second on a campus, and its polygon only approximates the round buffer)
        geoms = np.array([lk.geometry for lk in net.links.values()], dtype=object)
        hit = shapely.STRtree(lines).query(geoms, predicate="dwithin", distance=range_m)[0]
        near = np.zeros(len(geoms), dtype=bool)
        near[hit] = True
        reach = [lid for lid, n in zip(net.link_ids, near, strict=True) if n]
    return {
        "vclass": net.vclass,
        "drive_links": len(net.drive_links),
        "drive_links_driven": sum(1 for d in net.drive_links if visits.get(d, 0) > 0),
        "drive_length_m": round(sum(d.length_m for d in net.drive_links.values()), 3),
        "drivable_links": len(drivable),
        "observed_drivable_links": sum(1 for x in drivable if seen.get(x, False)),
        "links_in_reach": len(reach),
        "reach_m": range_m,
        "observed_links_in_reach": sum(1 for x in reach if seen.get(x, False)),
        "links": len(net.links),
        "observed_links": int(sum(seen.values())),
    }


def shuttle_line(sn: dict[str, Any]) -> str:
    """The table's shuttle line from summary.json's ``shuttle_network``: what it drove and
    what the moving observer saw, each subset named only where it differs from all links."""
    links = sn["links"]
    parts = [f"the moving observer saw {sn['observed_links']} of the {links} walking links"]
    if sn["drivable_links"] == 0:
        parts.append("the shuttle drives along none of them")
    elif sn["drivable_links"] != links:
        parts.append(f"{sn['observed_drivable_links']} of the {sn['drivable_links']} the "
                     "shuttle drives along")
    if sn["links_in_reach"] not in (links, sn["drivable_links"]):
        parts.append(f"{sn['observed_links_in_reach']} of the {sn['links_in_reach']} within "
                     f"{sn['reach_m']:g} m of its roads")
    if sn["drivable_links"] == links and sn["links_in_reach"] == links:
        parts[0] += " (the shuttle can drive along every one)"
    return (f"shuttle (SUMO vClass {sn['vclass']}): drove {sn['drive_links_driven']} of its "
            f"{sn['drive_links']} drive links; " + "; ".join(parts))


def format_table(summary: dict[str, Any]) -> str:
    """Headline numbers as a small text table (stdout)."""
    m = summary["metrics"]
    mo = m["moving_observer"]
    cov = next(k for k in mo if k.endswith("_coverage_enough_exposure"))
    keys = [("pooled_ratio_to_truth", "estimate / truth (pooled)", "{:.3f}"),
            (cov, f"CI coverage of truth ({cov[2:4]}%)", "{:.2f}"),
            ("mean_ci_width_enough_exposure_per_min", "mean CI width (ped/min)", "{:.3f}"),
            ("links_enough_exposure", "reliable links (rows above)", "{:.0f}"),
            ("total_count", "pedestrians counted", "{:.0f}"),
            ("total_exposure_s", "exposure (s, all links)", "{:.0f}")]
    lines = [f"{'':28s}{'moving observer':>16s}{'stationary':>12s}"]
    for k, label, fmt in keys:
        a, b = mo[k], m["stationary_counter"][k]
        lines.append(f"{label:28s}{fmt.format(a):>16s}{fmt.format(b):>12s}")
    lines.append(f"pooled = sum of counts / sum of truth x exposure over links with >= "
                 f"{mo['min_headline_exposure_s']:.0f} s of exposure; the moving observer saw "
                 f"{mo['links_low_exposure']} link(s) for less (left out above) and "
                 f"{mo['links_unobserved']} not at all")
    gt = summary["ground_truth"]
    lines.append(f"ground truth: nominal {gt['nominal_rate_per_min']:.3f} ped/min per link "
                 f"(the configured rate, estimates.csv), realised "
                 f"{gt['realised_rate_per_min']:.3f} (entries counted / measured time)")
    sn = summary.get("shuttle_network")
    if sn:
        lines.append(shuttle_line(sn))
    det = summary.get("detection") or {}
    if det.get("applied"):
        a = det["applied"]
        binned = f", in {len(a['bins'])} stretch-length bins" if a.get("bins") else ""
        lines.append(f"moving observer corrected for detection {a['hits']}/{a['total']} "
                     f"(p = {a['p']:.3f}{binned}); uncorrected estimate / truth (pooled) "
                     f"{a['uncorrected_metrics']['pooled_ratio_to_truth']:.3f}")
    if det.get("measured"):
        m = det["measured"]
        lines.append(f"detection measured on this run: {m['text']} (p = {m['p']:.3f}; "
                     "detection.txt; binned: detection.csv; for --detection / "
                     "perception.detection)")
    state = "complete" if summary["completed"] else "INCOMPLETE (stopped early)"
    lines.append(f"simulated {summary['simulated_s']:.0f} s ({state}); "
                 f"{summary['walkers_entered']} link entries; "
                 f"{summary['observations']} observation windows")
    return "\n".join(lines)


def preflight(cfg: ScenarioConfig, base: Path) -> tuple[PedestrianNetwork, list]:
    """Everything a run checks before any work: the shuttles' limit, the map, the scenario
    (:func:`campus_scenario.cosim.check_scenario`) and the resource budget
    (:func:`campus_scenario.budget.check_budget`); the network and the walkers' routes."""
    check_shuttle_count(cfg)
    net = scenario_network(cfg, base)
    resolved, routes = check_scenario(cfg, net)
    check_budget(resolved, net, routes)
    return net, routes


def check_command(cfg: ScenarioConfig, base: Path, out: Path) -> int:
    """``run --check``: validate the scenario, its map, demand, resource budget and the
    output folder, and say what would run, without simulating or writing anything."""
    check_target(out)
    net, routes = preflight(cfg, base)
    print(f"{cfg.name}: valid; {len(net.links)} links, {len(routes)} walker routes, "
          f"{cfg.shuttle.count} shuttle(s) ({cfg.shuttle.policy}), {cfg.perception.mode} "
          f"perception, {cfg.warmup_s:g} s warm-up + {cfg.duration_s:g} s; outputs to {out}/")
    return 0


def run_command(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod run``.

    The outputs are written into a temporary folder that replaces ``--out`` when they are
    complete (:mod:`campus_scenario.outdir`); SIGINT, SIGTERM and SIGHUP end the simulation at
    the next step and the outputs are written for what was simulated
    (:mod:`campus_scenario.signals`).
    """
    with contextlib.ExitStack() as stack:
        stop = getattr(args, "stop", None) or stack.enter_context(graceful_stop())
        cfg, base = load_scenario(args.scenario)
        cfg = apply_overrides(cfg, args)
        out = Path(args.out)
        if getattr(args, "check", False):
            return check_command(cfg, base, out)
        live = bool(getattr(args, "live", False))
        realtime = getattr(args, "realtime", None)
        if realtime is not None and not live:
            raise InputError(f"--realtime {realtime:g}: paces the live view (expected --live "
                             "with it)")
        if getattr(args, "live_linger", None) is not None and not live:
            raise InputError("--live-linger: keeps the live view open (expected --live with it)")
        check_target(out)
        net, _ = preflight(cfg, base)
        publisher = start_live(cfg, net, args.port, stack, realtime) if live else None
        with output_folder(out) as tmp:
            res = run_scenario(cfg, base, tmp, quiet=args.quiet, stop=stop, shown_as=out,
                               net=net, publisher=publisher)
        rc = _finish_run(args, cfg, out, res, stop)
        if publisher is not None and res.sim.completed:
            linger(publisher, stop, getattr(args, "live_linger", None))
    return rc


def _finish_run(args: argparse.Namespace, cfg: ScenarioConfig, out: Path, res: RunOutput,
                stop: StopRequest) -> int:
    """The table, the notes and the exit status of a finished (or stopped) run."""
    if not args.quiet:
        print(format_table(res.summary))
        print(f"outputs in {out}/")
    if not res.sim.compiled_stepper and stepper.why_not and stepper.enabled():
        print(f"campus-mod: note: stepped through libsumo's Python API, not the compiled "
              f"stepper ({stepper.why_not}); the same results, slower", file=sys.stderr)
    if not res.sim.completed:
        how = stop.name or "interrupt"
        print(f"campus-mod: stopped by {how} after {res.sim.measured_s:.0f} of "
              f"{cfg.duration_s:.0f} s; wrote what exists to {out}/ (summary.json: "
              "completed = false); rerun to simulate the whole duration", file=sys.stderr)
        return stop.exit_code or 130
    if nothing_observed(res.estimates):
        print(f"campus-mod: the moving observer observed no link in {res.sim.measured_s:.0f} s "
              f"(every moving_observer rate in {out}/estimates.csv is empty; the counters and "
              f"ground truth are written; exit {EXIT_NOTHING_OBSERVED})", file=sys.stderr)
        return EXIT_NOTHING_OBSERVED
    return 0

