"""``profile`` (paper Fig. 5): a noon peak over 1.5 h; 10-minute sliding-window estimates of
the moving observer vs the stationary counter on 20->22, 22->20 and four more links, pooled
over runs like the paper's 20 days of data."""

from __future__ import annotations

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
from campus_scenario.crowd import count_profile
from campus_scenario.experiments.base import (
    OBSERVATION_TIME,
    Experiment,
    base_cfg,
    make_task,
    md_table,
    pyplot,
    save_figure,
    simulate_and_estimate,
)
from campus_scenario.task_batch import Task

#: Noon peak: factor on the base rate per 10-minute piece (1.5 h).
NOON_PEAK = (0.6, 0.8, 1.0, 1.6, 2.4, 1.6, 1.0, 0.8, 0.6)
#: Links whose profiles are reported: the paper's 20->22 and 22->20, and four more.
PROFILE_LINKS = ("20->22", "22->20", "5->11", "11->5", "14->15", "15->14")
#: Suffix of a task's scenario name when its demand is a count table's day (the table is
#: turned into a plain profile, so the name is what the report knows it by).
COUNTS_SUFFIX = "-counts"


def profile_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None
                  ) -> list[Task]:
    """``runs`` seeds of the noon peak on the default campus or, for a ``scenario`` whose
    demand follows a count table, of that scenario's day."""
    cfg0 = scenario if scenario is not None else load_scenario()[0]
    obs = replace(cfg0.observer, profile_window_s=600.0 if not quick else 240.0,
                  profile_step_s=60.0)
    if cfg0.demand.count_table:
        d = cfg0.demand
        if quick:
            d = replace(d, count_hour_s=d.count_hour_s / 5)
        dur = cfg0.duration_s / 5 if quick else cfg0.duration_s
        demand = replace(d, profile=count_profile(d, dur), count_table="")
        name = cfg0.name + COUNTS_SUFFIX
    else:
        piece_s = 120.0 if quick else 600.0
        prof = tuple(ProfilePiece(start_s=k * piece_s, factor=f)
                     for k, f in enumerate(NOON_PEAK))
        dur = piece_s * len(NOON_PEAK)
        demand = DemandConfig(rate_per_min=1.62, profile=prof)
        name = "noon-peak"
    return [make_task("profile", i, base_cfg(scenario, name=name, duration_s=dur,
                                          seed=4000 + i, demand=demand, observer=obs))
            for i in range(runs)]



def profile_run(task: Task) -> pd.DataFrame:
    """The profiles of one run."""
    out = simulate_and_estimate(task["config"], keep_profile=True, extra={"run": task["id"]},
                                observation_time_profile=True)
    assert isinstance(out, dict)
    return _profile_rows(out, task["config"], task["id"])


def _profile_rows(out: dict[str, pd.DataFrame], cfg: ScenarioConfig, run: str) -> pd.DataFrame:
    """Sliding-window profiles of the moving observer and the counter, and the truth."""
    from campus_scenario.time_profile import profile_pieces
    from observer.poisson import poisson_rate_interval
    from observer.profile import sliding_windows

    prof = out["profile"]
    prof = prof[prof["link"].isin(PROFILE_LINKS)].assign(method="moving_observer")
    # every time of this table counts from the end of the warm-up (the profile's t = 0)
    prof = prof.assign(time_s=prof["time_s"] - cfg.warmup_s)
    per = out["counters"].set_index("link").loc[list(PROFILE_LINKS)]
    period = float(per.columns[1] - per.columns[0]) if per.shape[1] > 1 else 60.0
    # the counter's per-period counts as windows of exposure `period`, slid like the
    # observer's profile (one home for sliding-window sums: observer.profile)
    counts = per.to_numpy(float)
    times = np.asarray(per.columns, dtype=float) + period / 2
    n_links, n_per = counts.shape
    sl = sliding_windows(np.repeat(np.arange(n_links), n_per), np.tile(times, n_links),
                         counts.ravel(), np.full(counts.size, period), n_links, times,
                         cfg.observer.profile_window_s)
    r, lo, hi = (x * 60 for x in poisson_rate_interval(
        sl.count.astype(float), sl.exposure_s, cfg.observer.confidence))
    rows = list(zip(np.asarray(PROFILE_LINKS)[sl.link], sl.centre_s, r, lo, hi,
                    sl.count.astype(int), sl.exposure_s, strict=True))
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


def corr_and_lag(t_s: np.ndarray, est: np.ndarray, truth_t_s: np.ndarray,
                 truth: np.ndarray, max_lag_s: float = 600.0, step_s: float = 30.0
                 ) -> tuple[float, float]:
    """Correlation of an estimated profile with the (step) truth profile, and its lag.

    The truth is a step function (value from each time on); the estimate is compared with
    it at its own times within the truth's span. The lag (s) is the shift L in
    [-max_lag_s, max_lag_s] (grid ``step_s``) that maximises corr(est(t), truth(t - L)):
    positive when the estimate follows the truth late. NaN when either is constant.
    """
    def truth_at(tt: np.ndarray) -> np.ndarray:
        i = np.clip(np.searchsorted(truth_t_s, tt, side="right") - 1, 0, len(truth) - 1)
        return truth[i]

    inside = (t_s >= truth_t_s[0]) & (t_s <= truth_t_s[-1])
    t_s, est = t_s[inside], est[inside]
    if len(est) < 3 or np.std(est) == 0:
        return float("nan"), float("nan")

    def corr(lag: float) -> float:
        tr = truth_at(t_s - lag)
        return float(np.corrcoef(est, tr)[0, 1]) if np.std(tr) > 0 else float("nan")

    c0 = corr(0.0)
    lags = np.arange(-max_lag_s, max_lag_s + 1e-9, step_s)
    cs = np.array([corr(float(lag)) for lag in lags])
    best = float(lags[np.nanargmax(cs)]) if np.isfinite(cs).any() else float("nan")
    return c0, best


def report_profile(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    plt = pyplot()
    runs = df["run"].nunique()
    pooled = pooled_profile(df)
    truth_all = df[df["method"] == "ground_truth"]
    fig, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
    lines = []
    for ax, lid in zip(axes.ravel(), PROFILE_LINKS, strict=True):
        t = (truth_all[truth_all["link"] == lid].drop_duplicates("time_s")
             .sort_values("time_s"))
        row: dict[str, Any] = {"link": lid}
        for meth, avg, col in (("moving_observer", "link", "tab:blue"),
                               ("moving_observer", OBSERVATION_TIME, "tab:cyan"),
                               ("stationary_counter", "", "tab:red")):
            g = pooled[(pooled["link"] == lid) & (pooled["method"] == meth)
                       & (pooled["speed_average"] == avg)].sort_values("time_s")
            g = g[(g["time_s"] >= 0) & (g["time_s"] <= t["time_s"].max())]
            tm = g["time_s"] / 60
            label = meth.replace("_", " ") + (" (by observation time)"
                                              if avg == OBSERVATION_TIME else "")
            ax.plot(tm, g["rate_per_min"], color=col, lw=1.2, label=label)
            if avg != OBSERVATION_TIME:
                ax.fill_between(tm, g["lower_per_min"], g["upper_per_min"], color=col,
                                alpha=0.15)
            # does the estimate follow the peak? correlation with the truth profile, and
            # the shift of the truth that correlates best (the estimate's lag)
            ok = g.dropna(subset=["rate_per_min"])
            short = {"link": "moving", OBSERVATION_TIME: "moving_obs_time", "": "counter"}[avg]
            corr, lag = corr_and_lag(ok["time_s"].to_numpy(float),
                                     ok["rate_per_min"].to_numpy(float),
                                     t["time_s"].to_numpy(float),
                                     t["rate_per_min"].to_numpy(float))
            row[f"corr_{short}_vs_truth"] = corr
            row[f"lag_{short}_s"] = lag
            if avg != OBSERVATION_TIME:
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
    cfg0 = tasks[0]["config"] if tasks else None
    counts = cfg0 is not None and cfg0.name.endswith(COUNTS_SUFFIX)
    world = (f"`{cfg0.name}`: the hourly count profile of the scenario's table, "
             f"{cfg0.duration_s / 60:g} min" if counts else
             f"noon peak: factors {', '.join(f'{f:g}' for f in NOON_PEAK)} on 1.62 ped/min "
             "per 10-minute piece (1.5 h)")
    heading = (f"profile-{cfg0.name.removesuffix(COUNTS_SUFFIX)} (Fig. 5 on real counts)"
               if counts else "profile (Fig. 5)")
    fig.suptitle(f"{'count' if counts else 'noon-peak'} profile, {runs} run(s) pooled: "
                 "10-min sliding window, 90% CI shaded", fontsize=9)
    save_figure(fig, out / "profile.png")
    plt.close(fig)
    return "\n\n".join([
        f"## {heading}\n\n{world[0].upper() + world[1:]}; {runs} run(s) (\"days\") "
        "pooled: per window time, summed counts over summed exposures. `corr_*` is the "
        "correlation with the truth profile, `lag_*_s` the shift of the truth that "
        "correlates best (positive: the estimate is late); `moving` bins each window by its "
        "projected arrival time (the default), `moving_obs_time` by its observation time "
        "(the rule before).",
        md_table(pd.DataFrame(lines)), "![profile](profile.png)"])


EXPERIMENT = Experiment("profile", 20, profile_tasks, profile_run, report_profile)
