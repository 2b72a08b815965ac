"""The ``roc`` experiment (paper Fig. 4) on the SUMO campus: DF vs MLF under calibration error.

Each task simulates the default campus for 22 minutes with ``--perception fusion`` and
evaluates the shuttle's perception against SUMO's ground truth
(:func:`fusion.evaluation.evaluate_perception`: the GT set is the pedestrians the LIDAR
actually sensed; a track follows a pedestrian when it stays within 1 m of it for most of its
life). MLF and DF accumulate hits side by side on the same clusters and camera boxes, and
sweeping the hit threshold gives both ROC curves.

Calibration settings (the same SUMO world for each, seed by seed):

- ``calibrated``: no extrinsic error;
- ``yaw2deg``: every camera's extrinsic yaw off by about 2 deg (2, -2, 2 deg + N(0, 0.5 deg)),
  5 cm mount and 2 % focal-length error (``fusion.synthetic_roc.ROC_PERCEPTION``);
- ``yaw2deg_wide_mlf``: the same error with MLF's alignment gate doubled (0.06 -> 0.12 rad),
  to show how much of MLF's loss a retuned gate recovers.

Besides the raw-hit DF (``df``) and the gated MLF (``mlf``), the confirming rule of
``association.method`` is evaluated when it is another one (the default, ``df_shared``);
every reading is compared on synthetic scenes by :mod:`fusion.comparison`.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.config import ScenarioConfig, load_scenario, replace
from campus_scenario.experiments.base import Experiment, md_table, pyplot, save_figure
from campus_scenario.scenario_pipeline import run_pipeline
from campus_scenario.task_batch import Task
from fusion.config import FusionPerceptionConfig

SETTINGS = ("calibrated", "yaw2deg", "yaw2deg_wide_mlf")
ROC_RATE_PER_MIN = 2.0  # about 240 sensed pedestrians in 22 min, as in the paper
ROC_DURATION_S = 22 * 60.0


def _fusion_config(setting: str) -> FusionPerceptionConfig:
    """The pipeline of one calibration setting (see the module docstring)."""
    base = FusionPerceptionConfig()
    offsets, sigma = (0.0, 0.0, 0.0), 0.0
    if setting.startswith("yaw2deg"):
        from fusion.synthetic_roc import ROC_PERCEPTION

        cam = ROC_PERCEPTION.camera
        offsets, sigma = tuple(cam.calib_yaw_offset_deg), cam.calib_yaw_sigma_deg
    cfg = replace(base, camera=replace(base.camera, calib_yaw_offset_deg=offsets,
                                       calib_yaw_sigma_deg=sigma))
    if setting == "yaw2deg_wide_mlf":
        cfg = replace(cfg, association=replace(cfg.association, mlf_gate_rad=0.12))
    return cfg


def roc_tasks(runs: int, quick: bool, scenario: ScenarioConfig | None = None) -> list[Task]:
    """One task per (calibration setting, run), in the world of ``scenario`` (default: the
    shipped one)."""
    cfg0 = scenario if scenario is not None else load_scenario()[0]
    settings = ("yaw2deg",) if quick else SETTINGS
    out = []
    for setting in settings:
        for i in range(runs):
            perc = replace(cfg0.perception, mode="fusion", fusion=_fusion_config(setting))
            cfg = replace(cfg0, name="roc", seed=5000 + i,
                          duration_s=300.0 if quick else ROC_DURATION_S, perception=perc,
                          demand=replace(cfg0.demand, rate_per_min=ROC_RATE_PER_MIN))
            out.append({"id": f"roc_{setting}_run{i:03d}", "experiment": "roc",
                        "config": cfg, "params": {"setting": setting}})
    return out


def roc_run(task: Task) -> pd.DataFrame:
    """Simulate with fusion perception and return both ROC curves as rows."""
    from fusion.evaluation import evaluate_perception

    cfg = task["config"]
    with tempfile.TemporaryDirectory(prefix="campus-mod-roc-") as tmp:
        sim = run_pipeline(cfg, Path(tmp) / "sumo", observer_configs={}).sim
    perception = sim.perception
    (perc,) = perception.perceptions.values()
    # The shuttle starts after the warm-up: the measured time is the run length.
    curves, summary = evaluate_perception(perc, sim.measured_s)
    rows = []
    for name, c in curves.items():
        s = summary[name]
        rows.append(pd.DataFrame({
            "method": name, "threshold": c.threshold, "hit_rate": c.hit_rate,
            "false_per_min": c.false_per_min, "n_detected": c.n_detected,
            "n_false": c.n_false}).assign(
            n_truth=c.n_truth, duration_min=c.duration_min,
            hit_rate_at_1_5=s["hit_rate"], false_tracks_at_1_5=s["false_tracks"],
            threshold_at_1_5=s["threshold"], mota=s.get("mota", np.nan),
            idf1=s.get("idf1", np.nan)))
    df = pd.concat(rows, ignore_index=True)
    df["setting"] = task["params"]["setting"]
    df["run"] = task["id"]
    df["seed"] = cfg.seed
    df["wall_s"] = sim.wall_s
    df["simulated_s"] = sim.measured_s
    return df


def report_roc(df: pd.DataFrame, out: Path, tasks: list[Task], quick: bool) -> str:
    """ROC figure (one panel per calibration setting) and the 1.5 false/min operating point."""
    plt = pyplot()
    settings = [s for s in SETTINGS if s in set(df["setting"])]
    fig, axes = plt.subplots(1, len(settings), figsize=(4.2 * len(settings), 3.8),
                             squeeze=False)
    table = []
    for ax, setting in zip(axes[0], settings, strict=True):
        d = df[df["setting"] == setting]
        for (method, run), g in d.groupby(["method", "run"], sort=False):
            col = {"df": "tab:blue", "mlf": "tab:red"}.get(method, "tab:green")
            first = run == d["run"].iloc[0]
            ax.step(g["false_per_min"], g["hit_rate"], where="post", color=col, lw=1.2,
                    alpha=1.0 if first else 0.35,
                    label=method.upper() if first else None)
        ax.axvline(1.5, color="0.5", lw=0.8, ls="--")
        ax.set_xlim(0, 6)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("false tracks per minute")
        ax.set_title(setting, fontsize=9)
        ax.legend(fontsize=8, loc="lower right")
        for method, g in d.groupby("method", sort=False):
            per_run = g.drop_duplicates("run")
            table.append({"setting": setting, "method": method.upper(),
                          "runs": len(per_run),
                          "pedestrians_in_gt_set": float(per_run["n_truth"].mean()),
                          "hit_rate_at_1.5_per_min": float(per_run["hit_rate_at_1_5"].mean()),
                          "false_tracks": float(per_run["false_tracks_at_1_5"].mean()),
                          "mota": float(per_run["mota"].mean()),
                          "idf1": float(per_run["idf1"].mean())})
    axes[0, 0].set_ylabel("hit rate")
    fig.suptitle(f"DF vs MLF on the SUMO campus ({df['duration_min'].max():.0f} min per run)",
                 fontsize=9)
    save_figure(fig, out / "roc.png")
    plt.close(fig)
    det = write_detection(df, out / "detection.txt")
    return "\n\n".join([
        "## roc (Fig. 4)\n\nDefault campus at "
        f"{ROC_RATE_PER_MIN:g} ped/min per link, one shuttle, fusion perception (50 Hz LIDAR, "
        "3 cameras at 30 fps); hit rate at the best threshold with at most 1.5 false tracks "
        "per minute.", md_table(pd.DataFrame(table)), "![roc](roc.png)",
        "Pooled HITS/TOTAL at that operating point (`detection.txt`; TOTAL = the pedestrians "
        "of the ground-truth set, HITS = those a confirmed track follows): "
        + ", ".join(f"{k} {v}" for k, v in det.items()) + "."])


def write_detection(df: pd.DataFrame, path: Path) -> dict[str, str]:
    """Write HITS/TOTAL at the 1.5 false tracks/min operating point, pooled over the runs of
    each (setting, method), to ``path``; returns ``{"setting method": "HITS/TOTAL"}``.

    TOTAL is the ground-truth set of :func:`fusion.evaluation.ground_truth_set`: pedestrians
    sensed by at least 3 LIDAR returns within 20 m of the LIDAR, all around the shuttle, for
    at least 1 s; HITS those a confirmed track follows (:func:`fusion.evaluation.match_tracks`)
    at each run's best threshold with at most 1.5 false tracks per minute. That is a
    whole-pass, per-person rate at the study's threshold; the moving observer counts per
    window inside its 160 deg sector at the run's own threshold, which ``campus-mod run
    --perception fusion`` measures in its own ``detection.txt``.
    """
    per_run = df.drop_duplicates(["setting", "method", "run"])
    hits = np.rint(per_run["hit_rate_at_1_5"].to_numpy(float)
                   * per_run["n_truth"].to_numpy(float)).astype(np.int64)
    per_run = per_run.assign(hits=hits)
    out: dict[str, str] = {}
    lines = ["# HITS/TOTAL at <= 1.5 false tracks/min, pooled over runs (campus-mod experiment "
             "roc); TOTAL = pedestrians sensed by >= 3 LIDAR returns within 20 m for >= 1 s, "
             "HITS = those a confirmed track follows",
             "# setting method HITS/TOTAL mean_threshold"]
    for (setting, method), g in per_run.groupby(["setting", "method"], sort=False):
        text = f"{int(g['hits'].sum())}/{int(g['n_truth'].sum())}"
        out[f"{setting} {method}"] = text
        lines.append(f"{setting} {method} {text} {float(g['threshold_at_1_5'].mean()):.1f}")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out


EXPERIMENT = Experiment("roc", 3, roc_tasks, roc_run, report_roc)
