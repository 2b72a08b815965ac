"""``network`` (paper Fig. 7): the default campus, every link 1.62 ped/min, 1 h, one shuttle,
100 runs; per link the moving observer (both speed averages) vs the stationary counter vs the
truth, with 90% intervals."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.config import ScenarioConfig
from campus_scenario.experiments.base import (
    Experiment,
    base_cfg,
    make_task,
    md_table,
    metrics,
    pyplot,
    save_figure,
    simulate_and_estimate,
    world_text,
)
from campus_scenario.task_batch import Task


def network_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None
                  ) -> list[Task]:
    """``runs`` seeds of the scenario (1 h; 10 min with ``quick``)."""
    dur = 600.0 if quick else 3600.0
    return [make_task("network", i, base_cfg(scenario, duration_s=dur, seed=1000 + i))
            for i in range(runs)]


def network_run(task: Task) -> pd.DataFrame:
    """Every link, every method, of one run."""
    return simulate_and_estimate(task["config"], extra={"run": task["id"]})


def report_network(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    """Metrics table and the per-link figure (mean estimate and mean 90% CI of each method)."""
    m = metrics(df)
    mo = m.set_index("method")
    width_ratio = (mo.loc["moving_observer (link)", "mean_ci_width_per_min"]
                   / mo.loc["stationary_counter", "mean_ci_width_per_min"])
    # Fig. 7: per link, the mean over runs of each method's estimate and CI bounds
    plt = pyplot()
    links = list(dict.fromkeys(df["link"]))
    fig, ax = plt.subplots(figsize=(max(9, 0.2 * len(links)), 4.2))
    x = np.arange(len(links))
    for lab, (meth, avg), off, col in (("moving observer (link, default)", ("moving_observer",
                                                                               "link"), -0.25,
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
    save_figure(fig, out / "network.png")
    plt.close(fig)
    walls = df.drop_duplicates("run")
    per_hour = float((walls["wall_s"] / (walls["simulated_s"] / 3600)).median())
    cfg = tasks[0]["config"]
    heading = "network (Fig. 7)" if cfg.name == "paper-network" else f"network-{cfg.name}"
    parts = [
        f"## {heading}\n\n{walls.shape[0]} runs of {walls['simulated_s'].max():.0f} s "
        f"of scenario `{cfg.name}` on map `{cfg.map}`: {world_text(cfg)}",
        md_table(m)]
    if "link_pace_mps" in df:
        parts += ["By the link's mean pace (m/s):", md_table(metrics(df, by=["link_pace_mps"])),
                  "By the share of the link's walkers in groups (above or below the median "
                  "over link-runs):",
                  md_table(metrics(df.assign(group_heavy=df["group_share"]
                                             > df["group_share"].median()),
                                   by=["group_heavy"]))]
    return "\n\n".join([
        *parts,
        f"Moving-observer / stationary-counter mean CI width ratio: {width_ratio:.2f}. "
        f"Wall time per simulated hour (one core, median over runs): {per_hour:.1f} s.",
        "![network](network.png)",
    ])



EXPERIMENT = Experiment("network", 100, network_tasks, network_run, report_network)
