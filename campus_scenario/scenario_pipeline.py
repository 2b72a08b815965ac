"""One run, start to finish: scenario + seed -> generators -> perception -> simulation ->
moving-observer estimates beside the stationary counters and ground truth.

Every consumer runs this one pipeline: ``campus-mod run`` (which then writes the outputs),
every experiment, the Fig. 4 study and the benchmarks.

The seeding convention is written here once: the root generator is
``numpy.random.default_rng(cfg.seed)`` and its two children, by ``spawn(2)``, feed the
co-simulation (SUMO's seed, start links, policy tie-breaks: see
:func:`campus_scenario.cosim.simulate`) and the perception (clutter, sensor noise). Oracle
perception draws nothing; it still takes its child so that switching perception never
changes the simulated world.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.config import ScenarioConfig, replace
from campus_scenario.cosim import SimulationResult, Tick, simulate
from campus_scenario.counters import COUNTER_SOURCES
from campus_scenario.demand import cyclist_mask
from campus_scenario.perceptions import make_perception
from campus_scenario.policy import ShuttlePolicy
from campus_scenario.scenario_map import scenario_network
from campus_scenario.sensing import Perception
from campus_scenario.signals import StopRequest
from campus_scenario.writers import OutputWriter
from observer.config import ObserverConfig
from observer.detection_calibration import CalibrationCounts, calibrate_detection
from observer.estimate import (
    ESTIMATE_COLUMNS,
    METHOD,
    OBSERVATION_COLUMNS,
    PROFILE_COLUMNS,
    EstimateResult,
    estimate_many,
)
from observer.geometry import link_geometry
from observer.io import reads_back_unchanged, write_csv
from observer.logs import read_table
from observer.poisson import poisson_rate_interval
from observer.rows import reliable
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork


def generators(seed: int) -> tuple[np.random.Generator, np.random.Generator]:
    """The run's generators: (simulation, perception), children of ``default_rng(seed)``."""
    sim_rng, perception_rng = np.random.default_rng(seed).spawn(2)
    return sim_rng, perception_rng


#: Said once per process (on stderr): fusion perception of walkers of the non-interacting model.
FUSION_NON_INTERACTING = (
    "fusion perception under the nonInteracting pedestrian model: walkers walk on the lane's "
    "centre line and through one another, so two walkers passing are one LIDAR cluster until "
    "they part; detection measured here is not that of interacting walkers "
    "(docs/pedestrian-models.md)")
_WARNED: set[str] = set()


def warn_fusion_non_interacting() -> bool:
    """Say on stderr, once per process, that fusion sees non-interacting walkers merge
    laterally; True when it was said now."""
    if FUSION_NON_INTERACTING in _WARNED:
        return False
    _WARNED.add(FUSION_NON_INTERACTING)
    print(f"campus-mod: warning: {FUSION_NON_INTERACTING}", file=sys.stderr, flush=True)
    return True


def estimator_config(cfg: ScenarioConfig) -> ObserverConfig:
    """The moving observer's config of a run: ``cfg.observer``, with the scenario's detection
    calibration (``perception.detection``) when the perception is ``fusion``.

    The oracle sees every walker inside the sensing region, so a calibration is not applied
    to its tracks.
    """
    det = cfg.perception.detection
    if det is None or cfg.perception.mode != "fusion":
        return cfg.observer
    return replace(cfg.observer, detection=det)


def truth_tracks(perception: object) -> pd.DataFrame:
    """The true walkers each shuttle's fusion perception had in reach, as a tracks table.

    ``time_s, track_id, x_m, y_m, vehicle_id`` at the perception's step times, track ids
    ``VEHICLE:PERSON`` (a walker near two shuttles is one track per shuttle, as the fusion
    tracks are). Empty for a perception without a truth table (the oracle).
    """
    frames = []
    for vid, p in getattr(perception, "perceptions", {}).items():
        t = p.truth_table()
        t = t[~cyclist_mask(t["person_id"].to_numpy(str))]  # walkers only
        frames.append(pd.DataFrame({
            "time_s": t["time_s"].to_numpy(float),
            "track_id": (f"{vid}:" + t["person_id"].astype(str)).to_numpy(object),
            "x_m": t["x_m"].to_numpy(float), "y_m": t["y_m"].to_numpy(float),
            "vehicle_id": vid}))
    if not frames:
        return pd.DataFrame({c: [] for c in ("time_s", "track_id", "x_m", "y_m", "vehicle_id")})
    df = pd.concat(frames, ignore_index=True)
    return df.sort_values(["time_s", "track_id"], kind="stable").reset_index(drop=True)


def measure_detection(run: PipelineRun, cfg: ScenarioConfig) -> CalibrationCounts | None:
    """HITS/TOTAL of a fusion run's tracks against its true walkers
    (:func:`observer.detection_calibration.calibrate_detection`); None for other perceptions
    or when no shuttle drove."""
    sim = run.sim
    truth = truth_tracks(sim.perception)
    if len(truth) == 0 or len(sim.poses) == 0:
        return None
    ocfg = replace(cfg.observer, detection=None)
    return calibrate_detection(sim.net, sim.tracks, truth, sim.poses, ocfg)


@dataclass
class PipelineRun:
    """What one pass of the pipeline produced.

    Attributes
    ----------
    sim : SimulationResult
    observers : dict of str -> EstimateResult
        The moving observer's result under each observer configuration asked for
        (key ``""``: the scenario's own).
    reference : DataFrame
        estimates.csv rows of the stationary counter and the ground truth.
    timing_s : dict
        Wall time of the simulation and of the estimation (s).
    pending_logs : dict of Path -> DataFrame
        Log files the pipeline was asked to leave to the caller (``defer_logs``), written
        by :meth:`write_logs`.
    """

    sim: SimulationResult
    observers: dict[str, EstimateResult]
    reference: pd.DataFrame
    timing_s: dict[str, float] = field(default_factory=dict)
    pending_logs: dict[Path, pd.DataFrame] = field(default_factory=dict)

    def write_logs(self) -> None:
        """Write the pending log files (full precision), once."""
        write_logs(self.pending_logs)
        self.pending_logs = {}

    @property
    def net(self) -> PedestrianNetwork:
        return self.sim.net

    def estimates(self, key: str = "") -> pd.DataFrame:
        """The three-method table: moving observer (under ``key``), counter, truth."""
        return pd.concat([self.observers[key].estimates, self.reference], ignore_index=True)


def method_rows(net_links: list, method: str, count: np.ndarray, exposure_s: np.ndarray,
                confidence: float, rate_per_s: np.ndarray | None = None,
                observations: np.ndarray | None = None) -> pd.DataFrame:
    """estimates.csv rows of one method for every link.

    Parameters
    ----------
    net_links : list of Link
        In network order.
    method : str
        ``stationary_counter`` or ``ground_truth`` (or the moving observer's, for the rows of
        a run that observed nothing).
    count : ndarray, shape (L,)
        Persons counted per link.
    exposure_s : ndarray, shape (L,)
        Time each link was observed (s).
    confidence : float
        Level of the exact Poisson interval.
    rate_per_s : ndarray, shape (L,), optional
        Given for ground truth: the configured rate (1/s; lower/upper then empty).
    observations : ndarray of int, shape (L,), optional
        The ``observations`` column (default: 1 per link).
    """
    if rate_per_s is None:
        r, lo, hi = poisson_rate_interval(count, exposure_s, confidence)
        r, lo, hi = r * 60, lo * 60, hi * 60
    else:
        r = rate_per_s * 60.0
        lo = hi = np.full(len(r), np.nan)
    return pd.DataFrame({
        "link": [lk.id for lk in net_links],
        "from_node": [lk.from_node for lk in net_links],
        "to_node": [lk.to_node for lk in net_links],
        "length_m": [lk.length_m for lk in net_links],
        "method": method,
        "rate_per_min": r, "lower_per_min": lo, "upper_per_min": hi,
        "count": np.asarray(count, dtype=np.int64), "exposure_s": exposure_s,
        "observations": observations if observations is not None
        else np.ones(len(net_links), dtype=np.int64),
        "reliable": reliable(exposure_s),
    }, columns=list(ESTIMATE_COLUMNS))


def unobserved(net: PedestrianNetwork, cfg: ObserverConfig) -> EstimateResult:
    """The moving observer's result when no shuttle drove: every link with count 0,
    exposure 0 and no estimate (NaN), no windows."""
    links = list(net.links.values())
    zero = np.zeros(len(links))
    rows = method_rows(links, METHOD, zero, zero, cfg.confidence,
                       observations=np.zeros(len(links), dtype=np.int64))
    rows[["rate_per_min", "lower_per_min", "upper_per_min"]] = np.nan
    return EstimateResult(rows, pd.DataFrame(columns=list(OBSERVATION_COLUMNS)),
                          pd.DataFrame(columns=list(PROFILE_COLUMNS)),
                          ["no shuttle pose: the run was stopped before the shuttles drove"])


def write_logs(frames: Mapping[Path, pd.DataFrame]) -> None:
    """Write tracks and poses tables as logs: CSV at full round-trip precision."""
    for path, df in frames.items():
        write_csv(df, path, float_format=None)


def reference_rows(sim: SimulationResult, confidence: float) -> pd.DataFrame:
    """Stationary-counter and ground-truth rows of every link over the measured time."""
    links = list(sim.net.links.values())
    T = np.full(len(links), sim.measured_s)
    counter = method_rows(links, "stationary_counter", sim.counter_count, T, confidence)
    truth = method_rows(links, "ground_truth", sim.truth_counts(), T, confidence,
                        rate_per_s=sim.link_rate_per_s)
    if not sim.config.sumo.interacting:
        # the counters are not SUMO's loops but the counting rule on the walkers: said in the
        # table itself (a column only such runs have)
        counter["notes"] = COUNTER_SOURCES[sim.config.sumo.pedestrian_model]
        truth["notes"] = ""
    return pd.concat([counter, truth], ignore_index=True)


def run_pipeline(
    cfg: ScenarioConfig,
    workdir: Path,
    *,
    base: Path | None = None,
    net: PedestrianNetwork | None = None,
    progress: Callable[[float, float], None] | None = None,
    logs_dir: Path | None = None,
    logs_shown_as: Path | None = None,
    observer_configs: Mapping[str, ObserverConfig] | None = None,
    stop: StopRequest | None = None,
    tick: Tick | None = None,
    defer_logs: bool = False,
    policy: ShuttlePolicy | None = None,
    perception: Perception | None = None,
    writers: Sequence[OutputWriter] = (),
) -> PipelineRun:
    """Simulate ``cfg`` and estimate every link by every method.

    Parameters
    ----------
    cfg : ScenarioConfig
    workdir : Path
        Where SUMO's inputs and outputs go (a ``.sumocfg`` that replays the scenario).
    base : Path, optional
        Directory relative map paths refer to.
    net : PedestrianNetwork, optional
        The loaded map (default: loaded from ``cfg.map_path(base)``).
    progress : callable, optional
        ``progress(sim_time_s, end_s)`` during the simulation.
    logs_dir : Path, optional
        If given, the tracks and poses are written there as ``tracks.csv`` and ``poses.csv``
        (full precision) and the observer estimates from what those files hold, exactly as
        ``campus-mod estimate`` reads logged data (from the frames in memory when they read
        back unchanged, :func:`observer.io.reads_back_unchanged`, else from the files);
        otherwise from memory.
    logs_shown_as : Path, optional
        The folder named in messages for those files (default ``logs_dir``), e.g. the final
        output folder when ``logs_dir`` is a temporary one.
    observer_configs : mapping of str -> ObserverConfig, optional
        Estimate once per configuration (default ``{"": estimator_config(cfg)}``: the
        scenario's observer, with its detection calibration under fusion perception; empty:
        simulate only, e.g. to evaluate perception).
    stop : StopRequest, optional
        Ends the simulation early when requested (see :mod:`campus_scenario.signals`).
    tick : Tick, optional
        Called every few simulated seconds (see :func:`campus_scenario.cosim.simulate`).
    defer_logs : bool
        With ``logs_dir``: leave the files of the frames estimated from memory to the caller
        (:attr:`PipelineRun.pending_logs`, :meth:`PipelineRun.write_logs`), e.g. to write them
        while figures are drawn.
    policy : ShuttlePolicy, optional
        Steers the shuttles (default: :func:`campus_scenario.policies.make_policy` of ``cfg``).
    perception : Perception, optional
        Default: :func:`make_perception` of ``cfg`` (its generator is drawn either way, so
        passing a perception never changes the simulated world).
    writers : sequence of OutputWriter, optional
        The run's output writers; those that collect during the run are called by the loop
        (:func:`campus_scenario.cosim.simulate`). Writing the outputs is the caller's
        (:func:`campus_scenario.run_command.run_scenario`).

    Raises
    ------
    InputError
        The simulation finished without a single shuttle pose (nothing could be observed).
    """
    net = net or scenario_network(cfg, base)
    if cfg.perception.mode == "fusion" and not cfg.sumo.interacting:
        warn_fusion_non_interacting()
    sim_rng, perception_rng = generators(cfg.seed)
    if perception is None:
        perception = make_perception(cfg, net, perception_rng)
    t0 = time.perf_counter()
    sim = simulate(cfg, net, workdir, sim_rng, perception=perception, progress=progress,
                   stop=stop, tick=tick, policy=policy, writers=writers)
    t_sim = time.perf_counter() - t0

    logs = {"tracks": sim.tracks, "poses": sim.poses}
    names = {"tracks_name": "tracks", "poses_name": "poses"}
    pending: dict[Path, pd.DataFrame] = {}
    if logs_dir is not None:
        # a frame that reads back unchanged is what its file holds (what campus-mod estimate
        # reads): estimated from memory, its file written now or, deferred, by the caller;
        # any other frame is estimated from its file
        for key, df in logs.items():
            path = logs_dir / f"{key}.csv"
            if reads_back_unchanged(df):
                pending[path] = df
            else:
                write_csv(df, path, float_format=None)
                logs[key] = read_table(path)
        if not defer_logs:
            write_logs(pending)
        shown = logs_shown_as or logs_dir
        names = {"tracks_name": str(shown / "tracks.csv"), "poses_name": str(shown / "poses.csv")}
    t1 = time.perf_counter()
    tracks, poses = logs["tracks"], logs["poses"]
    configs = dict({"": estimator_config(cfg)} if observer_configs is None
                   else observer_configs)
    if configs and len(poses) == 0:
        if sim.completed:
            raise InputError(f"{names['poses_name']}: the run ended before any shuttle pose")
        # stopped before the shuttles drove: nothing was observed, and the result says so
        observers = {key: unobserved(net, ocfg) for key, ocfg in configs.items()}
    else:
        geom = link_geometry(net) if len(configs) > 1 else None
        observers = estimate_many(net, tracks, poses, configs, geometry=geom, **names)
    t_est = time.perf_counter() - t1
    return PipelineRun(sim, observers, reference_rows(sim, cfg.observer.confidence),
                       {"simulation": t_sim, "estimation": t_est},
                       pending if defer_logs else {})
