"""``visits`` (paper Fig. 8a) and ``rates`` (Fig. 8b): one 100 m link of the loop map.

- ``visits``: the link ``1->2``, observed about a third of the run; estimates against the
  number of traversals.
- ``rates``: the same link, 10 traversals, a range of true rates.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.config import MAPS_DIR, DemandConfig, ScenarioConfig, load_scenario, replace
from campus_scenario.experiments.base import (
    Experiment,
    make_task,
    md_table,
    metrics,
    pyplot,
    save_figure,
    simulate_and_estimate,
)
from campus_scenario.task_batch import Task
from sumo_net.drive import cycle_length_m

#: The studied link of the loop map and its reverse.
LINKS = ("1->2", "2->1")
#: Traversals of the link in the visits study.
VISITS = (1, 2, 3, 5, 10, 20)
#: True rates (ped/min) of the rates study.
RATES = (0.5, 1.0, 1.62, 2.5, 4.0, 6.0)


@functools.lru_cache(maxsize=8)
def loop_period_s(speed_mps: float) -> float:
    """Time (s) for the shuttle to go once round the loop map (edges + junction lanes)."""
    return cycle_length_m(MAPS_DIR / "loop" / "loop.net.xml", ["1to2", "2to3", "3to1"]) \
        / speed_mps


def loop_cfg(seed: int, rate_per_min: float, traversals: int,
             scenario: ScenarioConfig | None = None) -> ScenarioConfig:
    """The loop map with demand on ``1->2``/``2->1`` for ``traversals`` rounds (the walkers
    and shuttle of ``scenario``, default the shipped one)."""
    cfg = scenario if scenario is not None else load_scenario()[0]
    period = loop_period_s(cfg.shuttle.speed_mps)
    return replace(
        cfg, name="loop" if scenario is None else f"loop-{scenario.name}", map="loop",
        seed=seed,
        duration_s=round(traversals * period + 3.0, 1),
        demand=DemandConfig(rate_per_min=rate_per_min, links=LINKS),
        shuttle=replace(cfg.shuttle, start_links=("1->2",)),
    )


def visits_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None
                 ) -> list[Task]:
    """``runs`` seeds per number of traversals."""
    ks = (1, 5) if quick else VISITS
    tasks = [make_task("visits", i, loop_cfg(2000 + 100 * i + k, 1.62, k, scenario),
                       traversals=k)
             for k in ks for i in range(runs)]
    for t in tasks:  # the rows carry the planned traversals (``traversals``: the realised)
        t["params"] = {"traversals_set": t["params"]["traversals"]}
    return tasks


def rates_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None
                ) -> list[Task]:
    """``runs`` seeds per true rate."""
    rs = (0.5, 4.0) if quick else RATES
    k = 3 if quick else 10
    return [make_task("rates", i, loop_cfg(3000 + 100 * i + int(r * 100), r, k, scenario),
                      rate=r)
            for r in rs for i in range(runs)]


def single_link_run(task: Task) -> pd.DataFrame:
    """The studied link's rows of one run, tagged with the task's parameters."""
    return simulate_and_estimate(task["config"], links=LINKS,
                                 extra={"run": task["id"], **task["params"]})


def _single_link_report(df: pd.DataFrame, out: Path, by: str, title: str, xlabel: str,
                        fig_name: str) -> str:
    d = df[df["link"] == "1->2"]
    m = metrics(d, by=[by])
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    xs = sorted(d[by].unique())
    xi = np.arange(len(xs))
    for lab, off, col in (("moving_observer (link)", -0.15, "tab:blue"),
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
    save_figure(fig, out / fig_name)
    plt.close(fig)
    return "\n\n".join(["Link 1->2 of the loop map (100 m).", md_table(m),
                        f"![{fig_name}]({fig_name})"])


def _heading(study: str, figure: str, tasks: list[Task]) -> str:
    """``## rates (Fig. 8b)`` of the shipped walkers, ``## rates-NAME`` of scenario NAME's."""
    name = tasks[0]["config"].name if tasks else "loop"
    if name == "loop":
        return f"## {study} ({figure})\n\n"
    return f"## {study}-{name.removeprefix('loop-')} ({figure} with scenario " \
        f"`{name.removeprefix('loop-')}`)\n\n"


def report_visits(df, out, tasks, quick) -> str:
    return _heading("visits", "Fig. 8a", tasks) + _single_link_report(
        df, out, "traversals_set", "estimates vs traversals", "traversals of the link",
        "visits.png")


def report_rates(df, out, tasks, quick) -> str:
    return _heading("rates", "Fig. 8b", tasks) + _single_link_report(
        df, out, "rate", "estimates vs true rate, 10 traversals" if not quick else
        "estimates vs true rate", "true rate (ped/min)", "rates.png")



VISITS_EXPERIMENT = Experiment("visits", 100, visits_tasks, single_link_run, report_visits)
RATES_EXPERIMENT = Experiment("rates", 100, rates_tasks, single_link_run, report_rates)
