"""The paper's experiments (section V) as Monte Carlo studies: ``campus-mod experiment NAME``.

- ``network`` (Fig. 7): the default campus, every link 1.62 ped/min, 1 h, one shuttle,
  100 runs; per link the moving observer (both speed averages) vs the stationary counter vs
  truth with 90% CIs.
- ``visits`` (Fig. 8a): the 100 m link ``1->2`` of the loop map, observed about a third of
  the run; estimates vs the number of traversals.
- ``rates`` (Fig. 8b): the same link, 10 traversals, a range of true rates.
- ``roc`` (Fig. 4): DF vs MLF hit rate vs false tracks per minute (the ``fusion`` package).
- ``profile`` (Fig. 5): a noon peak over 1.5 h; 10-minute sliding-window estimates of the
  moving observer vs the stationary counter on 20->22, 22->20 and four more links.

Every experiment writes ``OUT/runs/`` (one file per run, resumable), ``OUT/results.csv``,
figures (PNG) and ``OUT/summary.md``; ``--quick`` shrinks runs and durations to CI size.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from campus_scenario.config import (
    DemandConfig,
    ProfilePiece,
    ScenarioConfig,
    load_scenario,
    replace,
)
from campus_scenario.outputs import estimate_stats, write_csv
from campus_scenario.runner import Task, collect, run_tasks
from sumo_net.errors import InputError

SPEED_AVERAGES = ("pooled", "paper")
#: Noon peak of the profile study: factor on the base rate per 10-minute piece (1.5 h).
NOON_PEAK = (0.6, 0.8, 1.0, 1.6, 2.4, 1.6, 1.0, 0.8, 0.6)
PROFILE_LINKS = ("20->22", "22->20", "5->11", "11->5", "14->15", "15->14")


# -- one simulated run -> rows ------------------------------------------------------------------
def simulate_and_estimate(cfg: ScenarioConfig, links: tuple[str, ...] = (),
                          extra: dict[str, Any] | None = None,
                          keep_profile: bool = False) -> pd.DataFrame | dict[str, pd.DataFrame]:
    """Simulate ``cfg`` and estimate every link by every method.

    Returns one row per (link, method, speed_average): the moving observer with each of
    :data:`SPEED_AVERAGES`, the stationary counter and the configured truth, with the run's
    seed, wall time and ``extra`` columns. ``links`` restricts the rows.
    """
    from campus_scenario.cosim import simulate
    from campus_scenario.outputs import method_rows
    from observer.estimate import estimate_from_logs
    from observer.geometry import link_geometry
    from sumo_net.network import load_network

    net = load_network(cfg.map_path())
    rng = np.random.default_rng(cfg.seed)
    sim_rng, _ = rng.spawn(2)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="campus-mod-") as tmp:
        sim = simulate(cfg, net, Path(tmp) / "sumo", sim_rng)
    t_sim = time.perf_counter() - t0
    geom = link_geometry(net)
    frames, profiles = [], []
    for avg in SPEED_AVERAGES:
        ocfg = dataclasses.replace(cfg.observer, speed_average=avg)
        res = estimate_from_logs(net, sim.tracks, sim.poses, ocfg, geometry=geom)
        frames.append(res.estimates.assign(speed_average=avg))
        if keep_profile:
            profiles.append(res.profile.assign(speed_average=avg))
    lk = list(net.links.values())
    T = np.full(len(lk), sim.measured_s)
    truth_n = sim.truth_counts()
    frames.append(method_rows(lk, "stationary_counter", sim.counter_count, T,
                              cfg.observer.confidence).assign(speed_average=""))
    frames.append(method_rows(lk, "ground_truth", truth_n, T, cfg.observer.confidence,
                              rate_per_s=sim.link_rate_per_s).assign(speed_average=""))
    df = pd.concat(frames, ignore_index=True)
    truth = dict(zip(net.link_ids, sim.link_rate_per_s * 60.0, strict=True))
    df["truth_per_min"] = df["link"].map(truth)
    df["traversals"] = df["link"].map(lambda x: sim.visits.get(x, 0))
    df["seed"] = cfg.seed
    df["wall_s"] = t_sim
    df["simulated_s"] = sim.measured_s
    for k, v in (extra or {}).items():
        df[k] = v
    if links:
        df = df[df["link"].isin(links)].reset_index(drop=True)
    if not keep_profile:
        return df
    per = pd.DataFrame(sim.counter_per_period, columns=np.arange(sim.counter_per_period.shape[1])
                       * sim.counter_period_s)
    per.insert(0, "link", net.link_ids)
    return {"estimates": df, "profile": pd.concat(profiles, ignore_index=True),
            "counters": per}


# -- experiment definitions --------------------------------------------------------------------
@dataclass(frozen=True)
class Experiment:
    """How to make the tasks of one experiment and what to do with their results."""

    name: str
    default_runs: int
    tasks: Callable[[int, bool], list[Task]]
    report: Callable[[pd.DataFrame, Path, list[Task], bool], str]


def _base_cfg(**changes: Any) -> ScenarioConfig:
    """The shipped default scenario with ``changes``."""
    cfg, _ = load_scenario()
    return replace(cfg, **changes)


@functools.lru_cache(maxsize=8)
def _loop_period_s(speed_mps: float) -> float:
    """Time (s) for the shuttle to go once round the loop map (edges + junction lanes)."""
    import sumolib

    from campus_scenario.config import MAPS_DIR

    net = sumolib.net.readNet(str(MAPS_DIR / "loop" / "loop.net.xml"), withInternal=True)
    order = ["1to2", "2to3", "3to1"]
    length = 0.0
    for a, b in zip(order, order[1:] + order[:1], strict=True):
        ea = net.getEdge(a)
        length += ea.getLength()
        conns = ea.getOutgoing()[net.getEdge(b)]
        via = conns[0].getViaLaneID()
        if via:
            length += net.getLane(via).getLength()
    return length / speed_mps


def _loop_cfg(seed: int, rate_per_min: float, traversals: int) -> ScenarioConfig:
    cfg, _ = load_scenario()
    period = _loop_period_s(cfg.shuttle.speed_mps)
    return replace(
        cfg, name="loop", map="loop", seed=seed,
        duration_s=round(traversals * period + 3.0, 1),
        demand=DemandConfig(rate_per_min=rate_per_min, links=("1->2", "2->1")),
        shuttle=replace(cfg.shuttle, start_links=("1->2",)),
    )


def _task(exp: str, i: int, cfg: ScenarioConfig, **params: Any) -> Task:
    tag = "_".join(f"{k}{v}" for k, v in params.items())
    return {"id": f"{exp}_{tag + '_' if tag else ''}run{i:03d}", "experiment": exp,
            "config": cfg, "params": params}


def network_tasks(runs: int, quick: bool) -> list[Task]:
    dur = 600.0 if quick else 3600.0
    return [_task("network", i, _base_cfg(duration_s=dur, seed=1000 + i))
            for i in range(runs)]


VISITS = (1, 2, 3, 5, 10, 20)
RATES = (0.5, 1.0, 1.62, 2.5, 4.0, 6.0)


def visits_tasks(runs: int, quick: bool) -> list[Task]:
    ks = (1, 5) if quick else VISITS
    return [_task("visits", i, _loop_cfg(2000 + 100 * i + k, 1.62, k), traversals=k)
            for k in ks for i in range(runs)]


def rates_tasks(runs: int, quick: bool) -> list[Task]:
    rs = (0.5, 4.0) if quick else RATES
    k = 3 if quick else 10
    return [_task("rates", i, _loop_cfg(3000 + 100 * i + int(r * 100), r, k), rate=r)
            for r in rs for i in range(runs)]


def profile_tasks(runs: int, quick: bool) -> list[Task]:
    piece_s = 120.0 if quick else 600.0
    prof = tuple(ProfilePiece(start_s=k * piece_s, factor=f) for k, f in enumerate(NOON_PEAK))
    dur = piece_s * len(NOON_PEAK)
    cfg0, _ = load_scenario()
    obs = replace(cfg0.observer, profile_window_s=600.0 if not quick else 240.0,
                  profile_step_s=60.0)
    return [_task("profile", i, _base_cfg(name="noon-peak", duration_s=dur,
                                          seed=4000 + i,
                                          demand=DemandConfig(rate_per_min=1.62, profile=prof),
                                          observer=obs))
            for i in range(runs)]


def experiment_task(task: Task) -> pd.DataFrame:
    """Run one task (top level: it is pickled to worker processes or Dask workers)."""
    exp = task["experiment"]
    cfg: ScenarioConfig = task["config"]
    if exp == "network":
        return simulate_and_estimate(cfg, extra={"run": task["id"]})
    if exp in ("visits", "rates"):
        return simulate_and_estimate(cfg, links=("1->2", "2->1"),
                                     extra={"run": task["id"], **task["params"]})
    if exp == "profile":
        out = simulate_and_estimate(cfg, keep_profile=True, extra={"run": task["id"]})
        assert isinstance(out, dict)
        return _profile_rows(out, cfg, task["id"])
    if exp == "roc":
        from campus_scenario.roc import roc_task

        return roc_task(task)
    raise ValueError(f"unknown experiment {exp!r}")


def _profile_rows(out: dict[str, pd.DataFrame], cfg: ScenarioConfig, run: str) -> pd.DataFrame:
    """Sliding-window profiles of the moving observer and the counter, and the truth."""
    from campus_scenario.demand import profile_pieces
    from observer.poisson import poisson_rate_interval

    prof = out["profile"]
    prof = prof[prof["link"].isin(PROFILE_LINKS)].assign(method="moving_observer")
    # every time of this table counts from the end of the warm-up (the profile's t = 0)
    prof = prof.assign(time_s=prof["time_s"] - cfg.warmup_s)
    per = out["counters"].set_index("link").loc[list(PROFILE_LINKS)]
    period = float(per.columns[1] - per.columns[0]) if per.shape[1] > 1 else 60.0
    w = round(cfg.observer.profile_window_s / period)
    rows = []
    times = np.asarray(per.columns, dtype=float) + period / 2
    for lid, counts in per.iterrows():
        c = counts.to_numpy(float)
        cs = np.concatenate([[0.0], np.cumsum(c)])
        for j, tc in enumerate(times):
            a, b = max(0, j - w // 2), min(len(c), j - w // 2 + w)
            n, expo = cs[b] - cs[a], (b - a) * period
            r, lo, hi = (x * 60 for x in poisson_rate_interval(n, expo, cfg.observer.confidence))
            rows.append((lid, tc, float(r), float(lo), float(hi), int(n), expo))
    sc = pd.DataFrame(rows, columns=["link", "time_s", "rate_per_min", "lower_per_min",
                                     "upper_per_min", "count", "exposure_s"])
    sc["method"] = "stationary_counter"
    sc["speed_average"] = ""
    pieces = profile_pieces(cfg.demand, cfg.duration_s)
    tt = np.arange(0.0, cfg.duration_s + 1e-9, 60.0)
    f = np.array([next((fa for b, e, fa in pieces if b <= t < e), pieces[-1][2]) for t in tt])
    truth = pd.concat([pd.DataFrame({"link": lid, "time_s": tt,
                                     "rate_per_min": cfg.demand.rate_per_min * f})
                       for lid in PROFILE_LINKS], ignore_index=True)
    truth["method"] = "ground_truth"
    truth["speed_average"] = ""
    df = pd.concat([prof, sc, truth], ignore_index=True)
    df["run"] = run
    return df


# -- reports ----------------------------------------------------------------------------------
def method_label(method: str, avg: str) -> str:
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
                    "ratio_se": st["ratio_se"], "rmse_per_min": st["rmse"],
                    "coverage_90": st["coverage"],
                    "mean_ci_width_per_min": st["mean_ci_width"]})
    return pd.DataFrame(out)


def _md_table(df: pd.DataFrame, floatfmt: str = "{:.3f}") -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        cells = [floatfmt.format(v) if isinstance(v, float) else str(v) for v in r]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> None:
    from campus_scenario.outputs import atomic_write

    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=130, format="png"))


def report_network(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    m = metrics(df)
    mo = m.set_index("method")
    width_ratio = (mo.loc["moving_observer (pooled)", "mean_ci_width_per_min"]
                   / mo.loc["stationary_counter", "mean_ci_width_per_min"])
    # Fig. 7: per link, the mean over runs of each method's estimate and CI bounds
    plt = _plt()
    links = list(dict.fromkeys(df["link"]))
    fig, ax = plt.subplots(figsize=(max(9, 0.2 * len(links)), 4.2))
    x = np.arange(len(links))
    for lab, (meth, avg), off, col in (("moving observer (pooled)", ("moving_observer",
                                                                      "pooled"), -0.25,
                                        "tab:blue"),
                                       ("moving observer (paper)", ("moving_observer", "paper"),
                                        0.0, "tab:cyan"),
                                       ("stationary counter", ("stationary_counter", ""), 0.25,
                                        "tab:red")):
        g = df[(df["method"] == meth) & (df["speed_average"].fillna("") == avg)]
        agg = g.groupby("link")[["rate_per_min", "lower_per_min", "upper_per_min"]].mean()
        agg = agg.reindex(links)
        r = agg["rate_per_min"].to_numpy()
        ax.errorbar(x + off, r, yerr=[r - agg["lower_per_min"], agg["upper_per_min"] - r],
                    fmt="o", ms=2.5, lw=0.8, capsize=1.5, color=col, label=lab)
    t = df[df["method"] == "ground_truth"].groupby("link")["rate_per_min"].mean().reindex(links)
    ax.scatter(x, t, marker="_", s=100, color="black", label="ground truth", zorder=3)
    ax.set_xticks(x, links, rotation=90, fontsize=6)
    ax.set_ylabel("arrival rate (ped/min)")
    ax.set_ylim(0, max(6, float(np.nanmax(t)) * 3))
    ax.legend(fontsize=7, ncol=4, loc="upper left")
    ax.set_title(f"network: {df['seed'].nunique()} runs x {df['simulated_s'].max() / 60:.0f} min;"
                 " mean estimate and mean 90% CI per link", fontsize=9)
    _save(fig, out / "network.png")
    plt.close(fig)
    walls = df.drop_duplicates("run")
    per_hour = float((walls["wall_s"] / (walls["simulated_s"] / 3600)).median())
    return "\n\n".join([
        f"## network (Fig. 7)\n\n{walls.shape[0]} runs of {walls['simulated_s'].max():.0f} s "
        f"on the default campus, every link {df['truth_per_min'].max():.2f} ped/min.",
        _md_table(m),
        f"Moving-observer / stationary-counter mean CI width ratio: {width_ratio:.2f}. "
        f"Wall time per simulated hour (one core, median over runs): {per_hour:.1f} s.",
        "![network](network.png)",
    ])


def _single_link_report(df: pd.DataFrame, out: Path, by: str, title: str, xlabel: str,
                        fig_name: str) -> str:
    d = df[df["link"] == "1->2"]
    m = metrics(d, by=[by])
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    xs = sorted(d[by].unique())
    xi = np.arange(len(xs))
    for lab, off, col in (("moving_observer (pooled)", -0.15, "tab:blue"),
                          ("moving_observer (paper)", 0.0, "tab:cyan"),
                          ("stationary_counter", 0.15, "tab:red")):
        g = m[m["method"] == lab].set_index(by).reindex(xs)
        meth, avg = (lab.split(" (")[0], lab.split("(")[1].rstrip(")")) if "(" in lab \
            else (lab, "")
        sub = d[(d["method"] == meth) & (d["speed_average"].fillna("") == avg)]
        bounds = sub.groupby(by)[["lower_per_min", "upper_per_min"]].mean().reindex(xs)
        r = g["mean_estimate_per_min"].to_numpy()
        ax.errorbar(xi + off, r, yerr=[r - bounds["lower_per_min"], bounds["upper_per_min"] - r],
                    fmt="o", ms=4, capsize=3, color=col, label=lab.replace("_", " "))
    truth = d[d["method"] == "ground_truth"].groupby(by)["truth_per_min"].mean().reindex(xs)
    ax.scatter(xi, truth, marker="_", s=300, color="black", label="ground truth", zorder=3)
    ax.set_xticks(xi, [f"{x:g}" for x in xs])
    ax.set_xlabel(xlabel)
    ax.set_ylabel("arrival rate of 1->2 (ped/min)")
    ax.legend(fontsize=7)
    per_point = int(d.groupby(by)["seed"].nunique().max())
    ax.set_title(title + f" ({per_point} runs per point; mean estimate, mean 90% CI)",
                 fontsize=8)
    _save(fig, out / fig_name)
    plt.close(fig)
    return "\n\n".join(["Link 1->2 of the loop map (100 m).", _md_table(m),
                        f"![{fig_name}]({fig_name})"])


def report_visits(df, out, tasks, quick) -> str:
    return "## visits (Fig. 8a)\n\n" + _single_link_report(
        df, out, "traversals_set", "estimates vs traversals", "traversals of the link",
        "visits.png")


def report_rates(df, out, tasks, quick) -> str:
    return "## rates (Fig. 8b)\n\n" + _single_link_report(
        df, out, "rate", "estimates vs true rate, 10 traversals" if not quick else
        "estimates vs true rate", "true rate (ped/min)", "rates.png")


def pooled_profile(df: pd.DataFrame, confidence: float = 0.9) -> pd.DataFrame:
    """Sliding-window profiles pooled over runs (like the paper's 20 days of data): per link,
    method and time, the summed counts over the summed exposures, with the exact interval."""
    from observer.poisson import poisson_rate_interval

    d = df[df["method"] != "ground_truth"].copy()
    d["speed_average"] = d["speed_average"].fillna("")
    g = (d.groupby(["link", "method", "speed_average", "time_s"], sort=False)
         [["count", "exposure_s"]].sum().reset_index())
    r, lo, hi = poisson_rate_interval(g["count"].to_numpy(float),
                                      g["exposure_s"].to_numpy(float), confidence)
    return g.assign(rate_per_min=r * 60, lower_per_min=lo * 60, upper_per_min=hi * 60)


def report_profile(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    plt = _plt()
    runs = df["run"].nunique()
    pooled = pooled_profile(df)
    truth_all = df[df["method"] == "ground_truth"]
    fig, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
    lines = []
    for ax, lid in zip(axes.ravel(), PROFILE_LINKS, strict=True):
        t = (truth_all[truth_all["link"] == lid].drop_duplicates("time_s")
             .sort_values("time_s"))
        row: dict[str, Any] = {"link": lid}
        for meth, avg, col in (("moving_observer", "pooled", "tab:blue"),
                               ("stationary_counter", "", "tab:red")):
            g = pooled[(pooled["link"] == lid) & (pooled["method"] == meth)
                       & (pooled["speed_average"] == avg)].sort_values("time_s")
            g = g[(g["time_s"] >= 0) & (g["time_s"] <= t["time_s"].max())]
            tm = g["time_s"] / 60
            ax.plot(tm, g["rate_per_min"], color=col, lw=1.2, label=meth.replace("_", " "))
            ax.fill_between(tm, g["lower_per_min"], g["upper_per_min"], color=col, alpha=0.15)
            # does the estimate follow the peak? correlation with the truth profile
            ok = g.dropna(subset=["rate_per_min"])
            ok = ok[(ok["time_s"] >= 0) & (ok["time_s"] <= t["time_s"].max())]
            tr = np.interp(ok["time_s"], t["time_s"], t["rate_per_min"])
            fine = len(ok) > 2 and np.std(ok["rate_per_min"]) > 0 and np.std(tr) > 0
            short = "moving" if meth == "moving_observer" else "counter"
            row[f"corr_{short}_vs_truth"] = (float(np.corrcoef(ok["rate_per_min"], tr)[0, 1])
                                             if fine else np.nan)
            row[f"{short}_peak_per_min"] = float(ok["rate_per_min"].max()) if len(ok) \
                else np.nan
        row["truth_peak_per_min"] = float(t["rate_per_min"].max())
        lines.append(row)
        ax.step(t["time_s"] / 60, t["rate_per_min"], where="post", color="black", lw=1,
                label="truth")
        ax.set_title(lid, fontsize=9)
        ax.set_ylim(0, 2.2 * float(t["rate_per_min"].max()))
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time since the measurement start (min)")
    for ax in axes[:, 0]:
        ax.set_ylabel("ped/min")
    fig.suptitle(f"noon-peak profile, {runs} run(s) pooled: 10-min sliding window, 90% CI "
                 "shaded", fontsize=9)
    _save(fig, out / "profile.png")
    plt.close(fig)
    return "\n\n".join(["## profile (Fig. 5)\n\nNoon peak: factors "
                        f"{', '.join(f'{f:g}' for f in NOON_PEAK)} on 1.62 ped/min per "
                        f"10-minute piece (1.5 h); {runs} run(s) (\"days\") pooled: per "
                        "window time, summed counts over summed exposures.",
                        _md_table(pd.DataFrame(lines)), "![profile](profile.png)"])


def roc_tasks(runs: int, quick: bool) -> list[Task]:
    from campus_scenario.roc import roc_tasks as _t

    return _t(runs, quick)


def report_roc(df, out, tasks, quick) -> str:
    from campus_scenario.roc import report_roc as _r

    return _r(df, out, tasks, quick)


def _visits_tasks_tagged(runs: int, quick: bool) -> list[Task]:
    tasks = visits_tasks(runs, quick)
    for t in tasks:
        t["params"] = {"traversals_set": t["params"]["traversals"]}
    return tasks


EXPERIMENTS: dict[str, Experiment] = {
    "network": Experiment("network", 100, network_tasks, report_network),
    "visits": Experiment("visits", 100, _visits_tasks_tagged, report_visits),
    "rates": Experiment("rates", 100, rates_tasks, report_rates),
    "roc": Experiment("roc", 3, roc_tasks, report_roc),
    "profile": Experiment("profile", 20, profile_tasks, report_profile),
}


def run_experiment(name: str, runs: int | None = None, workers: int | None = None,
                   scheduler: str | None = None, quick: bool = False,
                   out: Path | None = None, progress: bool | None = None) -> tuple[Path, Any]:
    """Run (or resume) one experiment and write its table, figures and summary."""
    exp = EXPERIMENTS[name]
    n = runs or (min(exp.default_runs, 3) if quick else exp.default_runs)
    out = out or Path("experiments") / (name + ("-quick" if quick else ""))
    tasks = exp.tasks(n, quick)
    report = run_tasks(experiment_task, tasks, out / "runs", workers=workers,
                       scheduler=scheduler, label=name, progress=progress)
    where = f"dask {scheduler}" if scheduler else f"{workers or os.cpu_count()} local workers"
    batches = _log_batch(out / "batches.csv", report, where)
    df = collect(out / "runs", tasks)
    if df.empty:
        raise InputError(f"{out / 'runs'}: no run finished (see the *.error.txt files)")
    write_csv(df, out / "results.csv")
    body = exp.report(df, out, tasks, quick)
    finished = df["run"].nunique() if "run" in df else len(tasks)
    worked = batches[(batches["runs_done"] > 0) | (batches["failed"] > 0)]
    parts = "; ".join(f"{r.runs_done} runs in {r.wall_s:.0f} s on {r.where}"
                      for r in worked.itertuples())
    head = (f"# experiment `{name}`{' (quick)' if quick else ''}\n\n"
            f"{finished} of {len(tasks)} runs finished; {len(report.failed)} failed this time. "
            f"Wall time {worked['wall_s'].sum():.0f} s in {len(worked)} invocation(s) "
            f"that ran something ({parts or 'none'}).")
    (out / "summary.md").write_text(head + "\n\n" + body + "\n")
    return out, report


def _log_batch(path: Path, report: Any, where: str) -> pd.DataFrame:
    """Append this invocation to ``batches.csv`` (runs done, failed, wall time) and return
    the whole log: a resumed study's wall time is the sum over its invocations."""
    row = pd.DataFrame([{"finished_at": time.strftime("%Y-%m-%dT%H:%M:%S"),
                         "runs_done": report.done, "failed": len(report.failed),
                         "skipped": report.skipped, "wall_s": round(report.wall_s, 1),
                         "where": where}])
    old = pd.read_csv(path) if path.is_file() else None
    log = pd.concat([old, row], ignore_index=True) if old is not None else row
    write_csv(log, path)
    return log


def experiment_command(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod experiment``."""
    out, report = run_experiment(args.name, runs=args.runs, workers=args.workers,
                                 scheduler=args.scheduler, quick=args.quick,
                                 out=Path(args.out) if args.out else None)
    print((out / "summary.md").read_text())
    if report.failed:
        print(f"campus-mod: {len(report.failed)} run(s) failed; errors in "
              f"{out / 'runs'}/*.error.txt; rerun the same command to retry them",
              file=__import__("sys").stderr)
        return 1
    return 130 if report.interrupted else 0
