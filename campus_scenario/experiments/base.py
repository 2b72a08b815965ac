"""What every study shares: its definition, one simulated run -> rows, metrics and report
helpers (tables, figures)."""

from __future__ import annotations

import dataclasses
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from campus_scenario.accuracy import estimate_stats
from campus_scenario.config import ScenarioConfig, load_scenario, replace
from campus_scenario.cosim import SimulationResult
from campus_scenario.scenario_map import scenario_network
from campus_scenario.scenario_pipeline import estimator_config, run_pipeline
from campus_scenario.task_batch import Task
from observer.detection import Detection
from observer.io import atomic_write
from observer.rows import UNCORRECTED_COLUMNS
from sumo_net.net_files import net_stem, poly_beside
from sumo_net.network import PedestrianNetwork

#: The moving observer's exposure rules every rate study reports side by side: each link's own
#: speed (the default), one pooled speed, and the paper's harmonic mean of each window.
SPEED_AVERAGES = ("link", "pooled", "paper")


@dataclass(frozen=True)
class Experiment:
    """One study: how to make its tasks, run one, and report on all of them.

    Attributes
    ----------
    name : str
    default_runs : int
        Monte Carlo runs without ``--runs``.
    tasks : callable
        ``tasks(runs, quick, scenario) -> list of Task``; ``scenario`` is the base scenario
        (the shipped default when None): its world (map, demand, walkers) is what the study
        varies from.
    run : callable
        ``run(task) -> DataFrame``: one task's rows (runs in a worker process).
    report : callable
        ``report(results, out, tasks, quick) -> markdown``; writes the figures into ``out``.
    """

    name: str
    default_runs: int
    tasks: Callable[[int, bool, ScenarioConfig | None], list[Task]]
    run: Callable[[Task], pd.DataFrame]
    report: Callable[[pd.DataFrame, Path, list[Task], bool], str]


def make_task(exp: str, i: int, cfg: ScenarioConfig, **params: Any) -> Task:
    """A task of study ``exp``: run ``i`` of ``cfg``; ``params`` tag its rows and id."""
    tag = "_".join(f"{k}{v}" for k, v in params.items())
    return {"id": f"{exp}_{tag + '_' if tag else ''}run{i:03d}", "experiment": exp,
            "config": cfg, "params": params}


def base_cfg(scenario: ScenarioConfig | None = None, **changes: Any) -> ScenarioConfig:
    """``scenario`` (default: the shipped default scenario) with ``changes``."""
    cfg = scenario if scenario is not None else load_scenario()[0]
    return replace(cfg, **changes)


#: Networks loaded by this process, by file and its size and modification time: a worker
#: process runs many tasks on the same map, and a network is never changed by a run.
_NETWORKS: dict[tuple[str, ...], PedestrianNetwork] = {}


def worker_network(cfg: ScenarioConfig) -> PedestrianNetwork:
    """The network of ``cfg``, loaded once per process (what :func:`scenario_network` gives,
    reloaded when the file, or the buildings file beside it, changes)."""
    path = cfg.map_path().resolve()
    key: tuple[str, ...] = (str(path), cfg.node_rule, cfg.shuttle.vclass, cfg.shuttle.drive,
                            repr(cfg.shuttle.min_path_width_m))
    for f in (path, poly_beside(path) or path.with_name(net_stem(path) + ".poly.xml")):
        st = f.stat() if f.is_file() else None
        key += (f"{st.st_size}:{st.st_mtime_ns}" if st else "-",)
    if key not in _NETWORKS:
        _NETWORKS.clear()  # one map at a time is what studies use
        _NETWORKS[key] = scenario_network(cfg)
    return _NETWORKS[key]


#: speed_average label of the profile binned by observation time (:func:`simulate_and_estimate`)
OBSERVATION_TIME = "link, observation time"
#: speed_average label of the ``"link"`` rule corrected by the pooled HITS/TOTAL of a
#: calibration binned by stretch length (:func:`simulate_and_estimate`): the same runs under
#: the single-p model, for a paired comparison.
POOLED_DETECTION = "link, pooled detection"
#: speed_average label of the ``"link"`` rule without the observer's speed gate
#: (``max_speed_mps``), when the scenario sets one: what the cyclists it drops would add.
NO_SPEED_GATE = "link, no speed gate"


def simulate_and_estimate(cfg: ScenarioConfig, links: tuple[str, ...] = (),
                          extra: dict[str, Any] | None = None,
                          keep_profile: bool = False,
                          observation_time_profile: bool = False,
                          link_columns: Callable[[SimulationResult], dict[str, Any]]
                          | None = None,
                          ) -> pd.DataFrame | dict[str, pd.DataFrame]:
    """Simulate ``cfg`` and estimate every link by every method.

    Returns one row per (link, method, speed_average): the moving observer with each of
    :data:`SPEED_AVERAGES`, the stationary counter and the configured truth, with the run's
    seed, wall time and ``extra`` columns. ``links`` restricts the rows. With
    ``keep_profile`` a dict: ``estimates`` (those rows), ``profile`` (the observer's
    sliding-window profile per speed average) and ``counters`` (counts per period);
    ``observation_time_profile`` adds the ``"link"`` rule's profile binned by observation
    time (speed_average ``"link, observation time"``), the rule before arrival binning.
    A calibration binned by stretch length adds the ``"link"`` rule under its pooled
    HITS/TOTAL (:data:`POOLED_DETECTION`), a speed gate the rule without it
    (:data:`NO_SPEED_GATE`). ``link_columns(sim)`` adds columns of the simulation itself:
    ``{name: {link id: value}}`` (a link missing from a mapping gets NaN) or ``{name: value}``.
    """
    ocfg = estimator_config(cfg)  # with the scenario's detection calibration, if any
    configs = {avg: dataclasses.replace(ocfg, speed_average=avg) for avg in SPEED_AVERAGES}
    rules = list(SPEED_AVERAGES)
    if ocfg.detection is not None and ocfg.detection.binned:
        pooled = Detection(ocfg.detection.hits, ocfg.detection.total)
        configs[POOLED_DETECTION] = dataclasses.replace(ocfg, speed_average="link",
                                                        detection=pooled)
        rules.append(POOLED_DETECTION)
    if ocfg.max_speed_mps is not None:
        configs[NO_SPEED_GATE] = dataclasses.replace(ocfg, speed_average="link",
                                                     max_speed_mps=None)
        rules.append(NO_SPEED_GATE)
    if observation_time_profile:
        configs[OBSERVATION_TIME] = dataclasses.replace(ocfg, speed_average="link",
                                                        profile_time="observation")
    with tempfile.TemporaryDirectory(prefix="campus-mod-") as tmp:
        run = run_pipeline(cfg, Path(tmp) / "sumo", net=worker_network(cfg),
                           observer_configs=configs)
    sim = run.sim
    frames = []
    for avg in rules:
        res = run.observers[avg]
        obs = res.observations
        seen = (obs["x1_m"] - obs["x2_m"]).groupby(obs["link"]).sum()
        est = res.estimates.assign(speed_average=avg,
                                   observed_m=res.estimates["link"].map(seen).fillna(0.0))
        if UNCORRECTED_COLUMNS[0] in est and avg == "link":
            # a detection calibration corrected the rates: the uncorrected ones beside them
            raw = est.assign(**{c: est[u] for c, u in zip(
                ("rate_per_min", "lower_per_min", "upper_per_min"), UNCORRECTED_COLUMNS,
                strict=True)}, speed_average=f"{avg}, uncorrected")
            est = pd.concat([est, raw], ignore_index=True)
        frames.append(est.drop(columns=[c for c in UNCORRECTED_COLUMNS if c in est]))
    frames.append(run.reference.assign(speed_average=""))
    df = pd.concat(frames, ignore_index=True)
    truth = dict(zip(sim.net.link_ids, sim.link_rate_per_s * 60.0, strict=True))
    df["truth_per_min"] = df["link"].map(truth)
    df["traversals"] = df["link"].map(lambda x: sim.visits.get(x, 0))
    df["seed"] = cfg.seed
    df["wall_s"] = run.timing_s["simulation"]
    df["sumo_step_s"] = sim.sumo_step_wall_s
    df["sumo_start_s"] = sim.sumo_start_wall_s
    df["simulated_s"] = sim.measured_s
    if sim.crowd is not None:  # the realistic world: each link's pace and group share
        df["link_pace_mps"] = df["link"].map(dict(zip(sim.net.link_ids,
                                                      sim.crowd.link_pace_mps, strict=True)))
        size = dict(zip(sim.crowd.persons["person"], sim.crowd.persons["group_size"],
                        strict=True))
        t = sim.truth[sim.truth["in_window"]]
        share = (t["person"].map(size) > 1).groupby(t["link"]).mean()
        df["group_share"] = df["link"].map(share)
    for k, v in (link_columns(sim) if link_columns is not None else {}).items():
        df[k] = df["link"].map(v) if isinstance(v, dict) else v
    for k, v in (extra or {}).items():
        df[k] = v
    if links:
        df = df[df["link"].isin(links)].reset_index(drop=True)
    if not keep_profile:
        return df
    per = pd.DataFrame(sim.counter_per_period, columns=np.arange(sim.counter_per_period.shape[1])
                       * sim.counter_period_s)
    per.insert(0, "link", sim.net.link_ids)
    profiles = [run.observers[avg].profile.assign(speed_average=avg) for avg in configs]
    return {"estimates": df, "profile": pd.concat(profiles, ignore_index=True),
            "counters": per}


def world_text(cfg: ScenarioConfig) -> str:
    """One sentence on a scenario's demand and walkers."""
    d, w = cfg.demand, cfg.walkers
    demand = f"every link {d.rate_per_min:g} ped/min on average"
    if d.count_table:
        demand += (f", following the hourly counts `{Path(d.count_table).name}` from hour "
                   f"{d.count_start_hour} ({d.count_hour_s:g} s per hour)")
    elif d.profile:
        demand += f", a {len(d.profile)}-piece profile"
    if not w.realistic:
        return demand + "; walkers alone, one speed distribution, no stops."
    bits = []
    if len(w.group_size_probs) > 1:
        bits.append(f"groups of 1..{len(w.group_size_probs)} with probabilities "
                    f"{list(w.group_size_probs)}")
    if w.link_pace_classes_mps:
        bits.append(f"link paces drawn from {list(w.link_pace_classes_mps)} m/s")
    elif w.link_pace_sd_mps:
        bits.append(f"link paces ~ N({w.speed_mean_mps:g}, {w.link_pace_sd_mps:g}) m/s")
    if w.stop_prob:
        bits.append(f"{w.stop_prob:.0%} of groups stop once (mean {w.stop_mean_s:g} s)")
    return demand + "; " + "; ".join(bits) + "."


def method_label(method: str, avg: str) -> str:
    """``method (speed average)``, or the method alone."""
    return f"{method} ({avg})" if avg else method


def metrics(df: pd.DataFrame, by: list[str] | None = None) -> pd.DataFrame:
    """Bias, RMSE, CI coverage and width of each method over link-runs.

    ``df`` holds estimate rows with ``truth_per_min``; rows without an estimate (zero
    exposure) are counted in ``missing`` and left out of the rest.
    """
    by = by or []
    d = df[df["method"] != "ground_truth"].copy()
    d["label"] = [method_label(m, a if isinstance(a, str) else "")
                  for m, a in zip(d["method"], d["speed_average"].fillna(""), strict=True)]
    out = []
    for key, g in d.groupby([*by, "label"], sort=False):
        st = estimate_stats(g["rate_per_min"], g["lower_per_min"], g["upper_per_min"],
                            g["truth_per_min"])
        out.append({**dict(zip([*by, "method"], key if isinstance(key, tuple) else (key,),
                               strict=True)),
                    "link_runs": st["n"], "missing": st["missing"],
                    "mean_estimate_per_min": st["mean_estimate"],
                    "bias_per_min": st["bias"], "mean_ratio": st["mean_ratio"],
                    "pooled_ratio": _pooled_ratio(g),
                    "length_ratio": _length_ratio(g),
                    "ratio_se": st["ratio_se"], "rmse_per_min": st["rmse"],
                    "coverage_90": st["coverage"],
                    "mean_ci_width_per_min": st["mean_ci_width"]})
    return pd.DataFrame(out)


def _pooled_ratio(g: pd.DataFrame) -> float:
    """Sum of rate x exposure over the sum of truth x exposure: the exposure-weighted estimate /
    truth (short exposures weigh little, unlike in the per-link mean ratio). Rate x exposure
    is the count, or the count over the detection probability where a calibration corrects
    the rates (rows whose rate is not count / exposure)."""
    expo = g["exposure_s"].to_numpy(float)
    expected = float((g["truth_per_min"].to_numpy(float) * expo).sum() / 60.0)
    counted = np.where(expo > 0, g["rate_per_min"].to_numpy(float) * expo / 60.0, 0.0)
    count = g["count"].to_numpy(float)
    if np.allclose(counted, count, rtol=1e-9, atol=1e-9):
        counted = count  # uncorrected: the counts themselves, exactly
    return float(counted.sum()) / expected if expected > 0 else float("nan")


def _length_ratio(g: pd.DataFrame) -> float:
    """Sum of estimate x observed length over the sum of truth x observed length: the mean
    estimate / truth weighted by how much of each link was seen (m).

    Unlike :func:`_pooled_ratio`, whose weights are the *estimated* exposures, these weights
    do not depend on the estimated speed: a link seen with no walker (estimate 0 whatever
    its speed) gets exposure d / v_pool in the pooled ratio, too long on a fast link, and
    drags that ratio below 1 although every estimate is unbiased. NaN for methods without
    an observed length (the counter).
    """
    if "observed_m" not in g or g["observed_m"].isna().all():
        return float("nan")
    d = g["observed_m"].fillna(0.0)
    expected = float((g["truth_per_min"] * d).sum())
    return float((g["rate_per_min"].fillna(0.0) * d).sum()) / expected if expected > 0 \
        else float("nan")


#: What a study table's columns mean (units in the names: ``_per_min`` ped/min, ``_s``
#: seconds, ``_m`` metres, ``_mps`` m/s); :func:`column_notes` lists those a summary uses.
#: A *link-run* is one link in one run.
COLUMNS: dict[str, str] = {
    "method": "the estimator: `moving_observer (RULE)` with its exposure-speed rule (`link`, "
    "the default: each link's own walking speed; `pooled`; `paper`), or `stationary_counter` "
    "(SUMO's E1 loops)",
    "link_runs": "link-runs with an estimate",
    "missing": "link-runs without one: the moving observer never saw that link in that run "
    "(exposure 0); they are left out of every other column",
    "mean_estimate_per_min": "mean estimated rate (ped/min)",
    "bias_per_min": "mean of estimate - truth (ped/min)",
    "mean_ratio": "mean of estimate / truth over link-runs (unweighted: a link seen for "
    "seconds weighs as much as one seen for an hour)",
    "ratio_se": "standard error of `mean_ratio` over link-runs",
    "pooled_ratio": "sum of counts (over p where a detection calibration corrects them) / sum "
    "of truth x exposure: the exposure-weighted estimate / truth",
    "length_ratio": "estimate / truth weighted by each link-run's observed length (m), a "
    "weight the estimated speed does not set; n/a for the stationary counter, which observes "
    "no stretch",
    "rmse_per_min": "root mean square of estimate - truth (ped/min)",
    "coverage_90": "fraction of link-runs whose 90% interval holds the true rate (0.90 is "
    "the nominal level)",
    "mean_ci_width_per_min": "mean width of the 90% interval (ped/min)",
    "link_pace_mps": "the link's mean walking pace (m/s)",
    "group_heavy": "True: the link's share of walkers in groups is above the median over "
    "link-runs",
    "traversals_set": "traversals of the link the shuttle was set to make",
    "rate": "the link's configured arrival rate (ped/min)",
    "vehicles": "shuttles in the fleet",
    "policy": "the shuttles' routing policy",
    "runs": "runs in the row",
    "runs_reaching_target": "runs in which every link's interval got narrower than the target",
    "median_min_to_target": "median minutes until then (n/a: no run reached it)",
    "pooled_ratio_end": "`pooled_ratio` at the end of the run",
    "coverage_end": "`coverage_90` at the end of the run",
}
for _m in (15, 30, 60):
    COLUMNS[f"max_width_{_m}min"] = (f"the widest interval over the links after {_m} min "
                                     "(ped/min; median over runs)")
    COLUMNS[f"mean_width_{_m}min"] = f"mean interval width after {_m} min (ped/min)"
    COLUMNS[f"unobserved_{_m}min"] = f"links not yet observed after {_m} min (mean over runs)"

#: How a table shows a value that is not defined (no estimate, one link-run, no length).
NOT_DEFINED = "n/a"


def column_notes(markdown: str) -> str:
    """``**Columns.**`` and one line for each column of :data:`COLUMNS` that heads a table in
    ``markdown`` (in order of first use), and what ``n/a`` means; "" when none."""
    used: list[str] = []
    for line in markdown.splitlines():
        if line.startswith("| ") and not line.startswith("|---"):
            for cell in line.strip("| ").split(" | "):
                if cell in COLUMNS and cell not in used:
                    used.append(cell)
            continue
    if not used:
        return ""
    items = "\n".join(f"- `{c}`: {COLUMNS[c]}" for c in used)
    return (f"**Columns** (a link-run is one link in one run):\n\n{items}\n- `{NOT_DEFINED}`: "
            "not defined for that row (no estimate, fewer than two link-runs, or a quantity "
            "the method has not).")


def md_table(df: pd.DataFrame, floatfmt: str = "{:.3f}") -> str:
    """A DataFrame as a markdown table; NaN shows as :data:`NOT_DEFINED`."""
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        cells = [NOT_DEFINED if isinstance(v, float) and v != v
                 else floatfmt.format(v) if isinstance(v, float) else str(v) for v in r]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def pyplot() -> Any:
    """matplotlib.pyplot on the file-only Agg backend (imported only when a study reports)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: Any, path: Path) -> None:
    """Write a figure as PNG atomically."""
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=130, format="png"))
