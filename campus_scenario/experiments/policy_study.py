"""``policy``: where the shuttles drive, least-visited vs active sensing (width_gain), and
every other registered policy (:data:`campus_scenario.policies.POLICIES`).

For K = 1, 2 and 4 shuttles, each policy drives the same seeds of a scenario for 1 h; the
moving observer estimates every link from the logs up to 5, 10, ..., 60 minutes. Reported:
the mean and the max 90 % interval width over links after 15, 30 and 60 min, the time until
every link's interval is narrower than :data:`TARGET_WIDTH_PER_MIN`, and the estimator's bias
(exposure-weighted estimate / truth) and coverage at 60 min under both policies: routing from
exposure alone must not bias it (see :mod:`campus_scenario.active_sensing`).
"""

from __future__ import annotations

import itertools
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.config import ScenarioConfig, replace
from campus_scenario.experiments.base import (
    Experiment,
    base_cfg,
    make_task,
    md_table,
    pyplot,
    save_figure,
    world_text,
)
from campus_scenario.policies import POLICIES
from campus_scenario.scenario_pipeline import run_pipeline
from campus_scenario.task_batch import Task
from observer.estimate import estimate_from_logs
from observer.geometry import link_geometry

#: Line colours of the policies in the figure, in registration order (cycled past the end).
COLOURS = ("tab:red", "tab:blue", "tab:green", "tab:orange", "tab:purple", "tab:brown")
FLEETS = (1, 2, 4)
#: Minutes after the measurement start at which every link is estimated.
CHECKPOINTS_MIN = tuple(range(5, 61, 5))
#: The time-to-target uses this interval width (ped/min): about a counter's width in 10 min
#: at 1.62 ped/min, i.e. "every link known to +-1.5 ped/min".
TARGET_WIDTH_PER_MIN = 3.0


def policy_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None
                 ) -> list[Task]:
    """Every (fleet size, policy, seed) for every registered policy
    (:data:`campus_scenario.policies.POLICIES`, built-ins: least_visited and width_gain); all
    policies see the same seeds (paired). With a ``scenario``, only its fleet size
    (``shuttle.count``) is studied."""
    dur = 900.0 if quick else 3600.0
    fleets = (1, 2) if quick else FLEETS
    if scenario is not None:
        fleets = (scenario.shuttle.count,)
    tasks = []
    for k in fleets:
        for pol in POLICIES.names():
            for i in range(runs):
                cfg = base_cfg(scenario, duration_s=dur, seed=6000 + i)
                cfg = replace(cfg, shuttle=replace(cfg.shuttle, policy=pol, count=k,
                                                   start_links=()))
                tasks.append(make_task("policy", i, cfg, policy=pol, vehicles=k))
    return tasks


def policy_run(task: Task) -> pd.DataFrame:
    """Every link's estimate at every checkpoint of one run."""
    cfg: ScenarioConfig = task["config"]
    with tempfile.TemporaryDirectory(prefix="campus-mod-policy-") as tmp:
        sim = run_pipeline(cfg, Path(tmp) / "sumo", observer_configs={}).sim
    geom = link_geometry(sim.net)
    truth = sim.link_rate_per_s * 60.0
    t0 = sim.warmup_s
    frames = []
    for m in CHECKPOINTS_MIN:
        t_end = t0 + 60.0 * m
        if t_end > sim.sim_time_s + 1e-6:
            break
        tracks = sim.tracks[sim.tracks["time_s"] < t_end]
        poses = sim.poses[sim.poses["time_s"] < t_end]
        est = estimate_from_logs(sim.net, tracks, poses, cfg.observer, geometry=geom).estimates
        frames.append(est.assign(checkpoint_min=m, truth_per_min=truth))
    df = pd.concat(frames, ignore_index=True)
    df["policy"] = task["params"]["policy"]
    df["vehicles"] = task["params"]["vehicles"]
    df["seed"] = cfg.seed
    df["run"] = task["id"]
    df["wall_s"] = sim.wall_s
    df["simulated_s"] = sim.measured_s
    return df


def _per_run(df: pd.DataFrame) -> pd.DataFrame:
    """Per run and checkpoint: max and mean width over the observed links, the number not
    observed yet, pooled ratio and coverage."""
    d = df.assign(width=df["upper_per_min"] - df["lower_per_min"],
                  unobserved=df["exposure_s"] <= 0)
    d["covered"] = (d["lower_per_min"] <= d["truth_per_min"]) & (
        d["truth_per_min"] <= d["upper_per_min"])
    d["expected"] = d["truth_per_min"] * d["exposure_s"] / 60.0
    g = d.groupby(["vehicles", "policy", "run", "checkpoint_min"], sort=False)
    return g.agg(max_width=("width", "max"), mean_width=("width", "mean"),
                 unobserved=("unobserved", "sum"),
                 count=("count", "sum"), expected=("expected", "sum"),
                 coverage=("covered", "mean"), links=("link", "size")).reset_index()


def report_policy(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    """Width tables at 15/30/60 min, time to target, bias and coverage; the width figure."""
    r = _per_run(df)
    rows = []
    for (k, pol), g in r.groupby(["vehicles", "policy"], sort=True):
        row = {"vehicles": int(k), "policy": pol, "runs": g["run"].nunique()}
        for m in (15, 30, 60):
            gm = g[g["checkpoint_min"] == m]
            if len(gm):
                row[f"max_width_{m}min"] = float(np.median(gm["max_width"]))
                row[f"mean_width_{m}min"] = float(gm["mean_width"].mean())
                row[f"unobserved_{m}min"] = float(gm["unobserved"].mean())
        done = g[(g["max_width"] < TARGET_WIDTH_PER_MIN) & (g["unobserved"] == 0)]
        reach = done.groupby("run")["checkpoint_min"].min()
        row["runs_reaching_target"] = int(reach.notna().sum())
        row["median_min_to_target"] = float(reach.median()) if len(reach) else float("nan")
        last = g[g["checkpoint_min"] == g["checkpoint_min"].max()]
        row["pooled_ratio_end"] = float(last["count"].sum() / last["expected"].sum())
        row["coverage_end"] = float(last["coverage"].mean())
        rows.append(row)
    table = pd.DataFrame(rows)
    plt = pyplot()
    ks = sorted(r["vehicles"].unique())
    fig, axes = plt.subplots(1, len(ks), figsize=(4.2 * len(ks), 3.6), squeeze=False,
                             sharey=True)
    for ax, k in zip(axes[0], ks, strict=True):
        studied = [p for p in POLICIES.names() if p in set(r["policy"])]
        studied += sorted(set(r["policy"]) - set(studied))  # a policy since unregistered
        for pol, col in zip(studied, itertools.cycle(COLOURS)):
            g = r[(r["vehicles"] == k) & (r["policy"] == pol)]
            med = g.groupby("checkpoint_min")["max_width"].median()
            mean = g.groupby("checkpoint_min")["mean_width"].mean()
            ax.plot(med.index, med.to_numpy(), color=col, lw=1.5, label=f"{pol}: max")
            ax.plot(mean.index, mean.to_numpy(), color=col, lw=1, ls="--",
                    label=f"{pol}: mean")
        ax.axhline(TARGET_WIDTH_PER_MIN, color="0.5", lw=0.8, ls=":")
        ax.set_yscale("log")
        ax.set_xlabel("minutes of driving")
        ax.set_title(f"{k} shuttle(s)", fontsize=9)
    axes[0, 0].set_ylabel("90% interval width over links (ped/min)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("max (median over runs) and mean interval width; dotted: the target",
                 fontsize=9)
    save_figure(fig, out / "policy.png")
    plt.close(fig)
    cfg = tasks[0]["config"]
    return "\n\n".join([
        "## policy (active sensing)\n\n"
        f"Scenario `{cfg.name}`: {world_text(cfg)} Least-visited vs width_gain (lookahead "
        f"{cfg.shuttle.lookahead_links} links) on the same seeds; widths over all "
        f"{df['link'].nunique()} links observed so far (`unobserved`: mean links not yet "
        "seen); "
        f"max width = median over runs of the widest link; target "
        f"{TARGET_WIDTH_PER_MIN:g} ped/min; bias and coverage at the last checkpoint.",
        md_table(table), "![policy](policy.png)"])


EXPERIMENT = Experiment("policy", 40, policy_tasks, policy_run, report_policy)
