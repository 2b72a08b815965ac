"""``pedestrian-models``: the same seeds under SUMO's striping and non-interacting pedestrian
models, side by side, oracle perception: does the cheap model change what the studies measure?

Each task is one seed of the scenario (the network study's seeds, 1 h) simulated twice, once
per model (:data:`MODELS`), with every link estimated by every method
(:func:`campus_scenario.experiments.base.simulate_and_estimate`), and per link the walkers'
mean time on it (``travel_time_s``, from their link entries and exits) and the counting rule
applied to them (``truth_rule_count``: the walkers whose back passed the middle of the counter
lane, what the stationary counter counts). The two runs of a seed draw the same walkers and
start the shuttle on the same link, so their difference on a link-run is the model's, with
much less of the walkers' own noise.

The report compares the models paired by seed: per method (the moving observer's default
``link`` rule, the stationary counter), the mean over link-runs of estimate / truth, of
coverage of the truth by the interval and of its width, and the non-interacting minus striping
difference of each with a 95% t-interval over seeds (per-seed means: the links of one run share
its shuttle, so seeds are the independent units). "No difference beyond Monte Carlo error"
means the interval contains 0. Per link: how many links' own interval excludes 0, against the
upper 95% bound of Binomial(links, 0.05), what chance alone gives. Travel times: per link the
ratio of mean times (non-interacting / striping) with its 95% interval over seeds. The counter
and the counting rule: the share of link-runs where SUMO's E1 loops (striping) count exactly
the rule's number. In a realistic world, the differences are also given per pace class.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from campus_scenario.config import ScenarioConfig, replace
from campus_scenario.cosim import SimulationResult
from campus_scenario.experiments.base import (
    Experiment,
    base_cfg,
    make_task,
    md_table,
    pyplot,
    save_figure,
    simulate_and_estimate,
    world_text,
)
from campus_scenario.run_command import MIN_HEADLINE_EXPOSURE_S
from campus_scenario.task_batch import Task

#: The two models compared: the reference first.
MODELS = ("striping", "nonInteracting")
#: The moving observer's rule compared (the default exposure rule).
RULE = "link"
#: Level of the paired intervals.
LEVEL = 0.95


def pedmodel_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None
                   ) -> list[Task]:
    """``runs`` seeds of the scenario (the network study's: 1000 + i; 1 h, 10 min with
    ``quick``), each run under both models by :func:`pedmodel_run`."""
    dur = 600.0 if quick else 3600.0
    return [make_task("pedestrian-models", i, base_cfg(scenario, duration_s=dur, seed=1000 + i))
            for i in range(runs)]


def link_travel_times(sim: SimulationResult) -> pd.DataFrame:
    """Per link: the mean time (s) walkers that entered it in the measurement window spent on
    it (entry to exit; a walker still on it at the end is left out) and how many did.

    Returns
    -------
    DataFrame
        Index link id; columns ``travel_time_s``, ``travel_n``.
    """
    ent = sim.truth[["person", "link", "t_s", "in_window"]].copy()
    ex = sim.link_exits if sim.link_exits is not None else pd.DataFrame(
        columns=["person", "link", "t_s", "passed"])
    # the k-th entry of a walker into a link ends at its k-th exit from it
    ent["k"] = ent.groupby(["person", "link"]).cumcount()
    ex = ex[["person", "link", "t_s"]].copy()
    ex["k"] = ex.groupby(["person", "link"]).cumcount()
    m = ent[ent["in_window"]].merge(ex, on=["person", "link", "k"], suffixes=("_in", "_out"))
    tt = (m["t_s_out"] - m["t_s_in"]).groupby(m["link"]).agg(["mean", "size"])
    return tt.rename(columns={"mean": "travel_time_s", "size": "travel_n"})


def model_columns(sim: SimulationResult) -> dict[str, Any]:
    """The per-link columns the comparison adds to a run's rows: travel times, the counting
    rule's count, the run's realised walking speed."""
    tt = link_travel_times(sim)
    rule = (pd.Series(sim.truth_passed_counter, dtype=np.int64)
            .groupby(sim.truth["link"].to_numpy()).sum())
    speeds = sim.walk_speeds_mps
    return {"travel_time_s": tt["travel_time_s"].to_dict(),
            "travel_n": tt["travel_n"].to_dict(),
            "truth_rule_count": {lid: int(rule.get(lid, 0)) for lid in sim.net.link_ids},
            "realised_walk_speed_mps": float(np.mean(speeds)) if len(speeds) else np.nan}


def pedmodel_run(task: Task) -> pd.DataFrame:
    """One seed under both models: every link, every method, tagged ``pedestrian_model``."""
    cfg = task["config"]
    frames = []
    for model in MODELS:
        mcfg = replace(cfg, sumo=replace(cfg.sumo, pedestrian_model=model))
        frames.append(simulate_and_estimate(mcfg, extra={"run": task["id"],
                                                         "pedestrian_model": model},
                                            link_columns=model_columns))
    return pd.concat(frames, ignore_index=True)


def t_interval(x: pd.Series | np.ndarray, level: float = LEVEL) -> tuple[float, float, float]:
    """Mean of ``x`` (NaN dropped) and its ``level`` t-interval: (mean, low, high)."""
    v = pd.Series(x, dtype=float).dropna().to_numpy()
    if len(v) < 2:
        return (float(v.mean()) if len(v) else np.nan), np.nan, np.nan
    half = stats.t.ppf(0.5 + level / 2, len(v) - 1) * v.std(ddof=1) / np.sqrt(len(v))
    return float(v.mean()), float(v.mean() - half), float(v.mean() + half)


def paired_rows(df: pd.DataFrame, method: str, rule: str = "") -> pd.DataFrame:
    """The (seed, link) rows of ``method`` (and speed average ``rule``) under both models side
    by side: columns ``*_st`` (striping) and ``*_ni`` (non-interacting), with estimate /
    truth (``ratio``), coverage of the truth (``cover``) and interval width (``width``);
    link-runs estimated under both models only."""
    g = df[(df["method"] == method) & (df["speed_average"].fillna("") == rule)].copy()
    g["ratio"] = g["rate_per_min"] / g["truth_per_min"]
    g["cover"] = ((g["lower_per_min"] <= g["truth_per_min"])
                  & (g["truth_per_min"] <= g["upper_per_min"])).astype(float)
    g["width"] = g["upper_per_min"] - g["lower_per_min"]
    keep = ["seed", "link", "ratio", "cover", "width", "count", "exposure_s", "travel_time_s",
            "truth_rule_count", "truth_per_min"]
    keep += [c for c in ("link_pace_mps",) if c in g]
    a = g[g["pedestrian_model"] == MODELS[0]][keep]
    b = g[g["pedestrian_model"] == MODELS[1]][keep]
    m = a.merge(b, on=["seed", "link"], suffixes=("_st", "_ni"))
    return m[m["ratio_st"].notna() & m["ratio_ni"].notna()].reset_index(drop=True)


def difference_table(m: pd.DataFrame, label: str) -> list[dict[str, Any]]:
    """Per metric: each model's mean over link-runs and the paired difference (non-interacting
    minus striping) with its interval over seeds; coverage and width also over the link-runs
    with at least :data:`MIN_HEADLINE_EXPOSURE_S` of exposure under both models (a mean width
    is dominated by the few links seen for seconds, whose exact interval for 0 or 1 walker is
    wide and changes with every tenth of a second of exposure), and the width's relative
    difference."""
    out = []
    enough = m[(m["exposure_s_st"] >= MIN_HEADLINE_EXPOSURE_S)
               & (m["exposure_s_ni"] >= MIN_HEADLINE_EXPOSURE_S)]
    rel = m.assign(relw_st=1.0, relw_ni=m["width_ni"] / m["width_st"])
    rel = rel[np.isfinite(rel["relw_ni"])]
    tag = f" (exposure >= {MIN_HEADLINE_EXPOSURE_S:g} s)"
    for metric, what, g in (("ratio", "estimate / truth", m),
                            ("cover", "coverage of truth", m),
                            ("width", "interval width (ped/min)", m),
                            ("cover", "coverage of truth" + tag, enough),
                            ("width", "interval width (ped/min)" + tag, enough),
                            ("relw", "interval width / striping's", rel),
                            ("exposure_s", "exposure (s)", m)):
        if g.empty:
            continue
        per_seed = (g[f"{metric}_ni"] - g[f"{metric}_st"]).groupby(g["seed"]).mean()
        d, lo, hi = t_interval(per_seed)
        out.append({"method": label, "metric": what, "link_runs": len(g),
                    "seeds": int(g["seed"].nunique()),
                    "striping": float(g[f"{metric}_st"].mean()),
                    "nonInteracting": float(g[f"{metric}_ni"].mean()),
                    "difference": d, "ci95_low": lo, "ci95_high": hi,
                    "within_mc_error": bool(lo <= 0 <= hi) if np.isfinite(lo) else None})
    return out


def per_link_differences(m: pd.DataFrame, metric: str = "ratio") -> pd.DataFrame:
    """Per link: the paired difference of ``metric`` over seeds with its 95% interval."""
    rows = []
    for lid, g in m.groupby("link", sort=False):
        d, lo, hi = t_interval(g[f"{metric}_ni"] - g[f"{metric}_st"])
        rows.append({"link": lid, "seeds": len(g), "difference": d, "low": lo, "high": hi})
    return pd.DataFrame(rows)


def excluding_zero(per_link: pd.DataFrame, level: float = LEVEL) -> tuple[int, int, int]:
    """Links whose interval excludes 0, links with an interval, and the upper 95% bound of
    Binomial(links, 1 - level): more than that many is beyond chance."""
    ok = per_link.dropna(subset=["low", "high"])
    n = len(ok)
    hits = int(((ok["low"] > 0) | (ok["high"] < 0)).sum())
    return hits, n, int(stats.binom.ppf(0.95, n, 1 - level)) if n else 0


def travel_time_table(df: pd.DataFrame) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Per link the mean travel time under each model and their ratio (non-interacting /
    striping, the geometric mean over seeds of the per-seed ratio) with its 95% interval; and
    the pooled view: the per-seed median over links of the log ratio."""
    g = df[df["method"] == "ground_truth"]
    a = g[g["pedestrian_model"] == MODELS[0]][["seed", "link", "travel_time_s"]]
    b = g[g["pedestrian_model"] == MODELS[1]][["seed", "link", "travel_time_s"]]
    m = a.merge(b, on=["seed", "link"], suffixes=("_st", "_ni")).dropna()
    m = m[(m["travel_time_s_st"] > 0) & (m["travel_time_s_ni"] > 0)]
    m["log_ratio"] = np.log(m["travel_time_s_ni"] / m["travel_time_s_st"])
    rows = []
    for lid, gl in m.groupby("link", sort=False):
        d, lo, hi = t_interval(gl["log_ratio"])
        rows.append({"link": lid, "striping_s": gl["travel_time_s_st"].mean(),
                     "nonInteracting_s": gl["travel_time_s_ni"].mean(),
                     "ratio": np.exp(d), "low": np.exp(lo), "high": np.exp(hi)})
    per_link = pd.DataFrame(rows)
    d, lo, hi = t_interval(m.groupby("seed")["log_ratio"].mean())
    hits, n, bound = excluding_zero(per_link.assign(low=np.log(per_link["low"]),
                                                    high=np.log(per_link["high"])))
    return per_link, {"ratio": np.exp(d), "low": np.exp(lo), "high": np.exp(hi),
                      "links_excluding_1": hits, "links": n, "chance_bound": bound}


def counter_rule_agreement(df: pd.DataFrame) -> pd.DataFrame:
    """Per model: the share of link-runs where the stationary counter's count equals the
    counting rule's (striping: SUMO's E1 loops; non-interacting: the rule itself)."""
    c = df[df["method"] == "stationary_counter"]
    rows = []
    for model, g in c.groupby("pedestrian_model", sort=False):
        eq = g["count"] == g["truth_rule_count"]
        rows.append({"pedestrian_model": model, "link_runs": len(g),
                     "equal": int(eq.sum()), "share_equal": float(eq.mean()),
                     "counted": int(g["count"].sum()),
                     "rule": int(g["truth_rule_count"].sum())})
    return pd.DataFrame(rows)


def report_pedmodels(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    """The paired comparison: differences with intervals, per link, per pace class, travel
    times, counter = rule, cost; and the per-link figure."""
    cfg = tasks[0]["config"]
    mo = paired_rows(df, "moving_observer", RULE)
    sc = paired_rows(df, "stationary_counter")
    diffs = pd.DataFrame(difference_table(mo, f"moving_observer ({RULE})")
                         + difference_table(sc, "stationary_counter"))
    per_link = per_link_differences(mo)
    hits, n_links, bound = excluding_zero(per_link)
    tt_links, tt = travel_time_table(df)
    agree = counter_rule_agreement(df)
    walls = df.drop_duplicates(["run", "pedestrian_model"])
    cost = walls.groupby("pedestrian_model", sort=False)[
        ["wall_s", "sumo_step_s", "sumo_start_s", "realised_walk_speed_mps"]].median()
    parts = [
        f"## pedestrian models ({cfg.name})\n\n{df['seed'].nunique()} seeds x "
        f"{df['simulated_s'].max():.0f} s of scenario `{cfg.name}` on map `{cfg.map}`, each "
        f"seed under both of SUMO's pedestrian models, oracle perception: {world_text(cfg)}",
        f"Paired differences (nonInteracting - striping), {LEVEL:.0%} t-intervals over seeds "
        "of the per-seed mean over links; within_mc_error: the interval contains 0.",
        md_table(diffs),
        f"Per link (moving observer, estimate / truth): {hits} of {n_links} links have a "
        f"{LEVEL:.0%} interval of the paired difference that excludes 0; chance alone gives "
        f"up to {bound} (upper 95% bound of Binomial({n_links}, {1 - LEVEL:.2f})).",
    ]
    if "link_pace_mps_st" in mo:
        rows = []
        for pace, g in mo.groupby("link_pace_mps_st"):
            rows += [{"link_pace_mps": pace, **r} for r in difference_table(
                g, f"moving_observer ({RULE})")]
        for pace, g in sc.groupby("link_pace_mps_st"):
            rows += [{"link_pace_mps": pace, **r} for r in difference_table(
                g, "stationary_counter")]
        parts += ["By the link's mean pace (m/s):", md_table(pd.DataFrame(rows))]
    parts += [
        f"Walkers' mean time on a link, nonInteracting / striping: {tt['ratio']:.4f} "
        f"({LEVEL:.0%} interval over seeds {tt['low']:.4f}-{tt['high']:.4f}); "
        f"{tt['links_excluding_1']} of {tt['links']} links have an interval excluding 1 "
        f"(chance: up to {tt['chance_bound']}). Largest per-link ratios:",
        md_table(tt_links.reindex(tt_links["ratio"].sub(1).abs().sort_values(
            ascending=False).index).head(8)),
        "Stationary counter against the counting rule (striping: SUMO's E1 loops; "
        "nonInteracting: the rule itself, by construction):",
        md_table(agree),
        "Cost per run (median over seeds, s) and the realised walking speed (m/s):",
        md_table(cost.reset_index()),
        "![pedestrian models](pedestrian-models.png)",
    ]
    _figure(mo, tt_links, out / "pedestrian-models.png")
    return "\n\n".join(parts)


def _figure(mo: pd.DataFrame, tt_links: pd.DataFrame, path: Path) -> None:
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    per = mo.groupby("link")[["ratio_st", "ratio_ni"]].mean()
    a1.scatter(per["ratio_st"], per["ratio_ni"], s=10)
    lim = [0, max(2.0, float(np.nanmax(per.to_numpy())) * 1.05)]
    a1.plot(lim, lim, color="black", lw=0.8)
    a1.set_xlabel("striping: mean estimate / truth")
    a1.set_ylabel("nonInteracting: mean estimate / truth")
    a1.set_title("moving observer per link", fontsize=9)
    a2.scatter(tt_links["striping_s"], tt_links["nonInteracting_s"], s=10)
    hi = float(np.nanmax(tt_links[["striping_s", "nonInteracting_s"]].to_numpy())) * 1.05
    a2.plot([0, hi], [0, hi], color="black", lw=0.8)
    a2.set_xlabel("striping: mean time on link (s)")
    a2.set_ylabel("nonInteracting: mean time on link (s)")
    a2.set_title("walkers' travel time per link", fontsize=9)
    save_figure(fig, path)
    plt.close(fig)


EXPERIMENT = Experiment("pedestrian-models", 100, pedmodel_tasks, pedmodel_run,
                        report_pedmodels)
