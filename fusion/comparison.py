"""A fair DF-vs-MLF comparison on crowded scenes with a realistic detector.

``python -m fusion.comparison [--train N] [--test N] [--duration S] [--out DIR]``

Each method's one free parameter is tuned on training seeds and the tuned method is evaluated
on held-out seeds, at each camera yaw calibration error, on the same scenes and sensor data:

- scene: :data:`CROWD_SCENE` (the ROC scene with 30 % pair and 10 % triple arrivals walking
  0.5-1.0 m apart, and cyclists);
- perception: :data:`CROWD_PERCEPTION` (miss streaks, false-positive sources firing in
  streaks, cyclists mostly rejected by the person detector, Dynamic Means lambda sized to one
  person) with every camera's extrinsic yaw off by ``e`` deg (alternating sign), ``e`` in
  :data:`YAW_ERRORS_DEG`;
- DF's kernel width ``sigma`` over :data:`DF_SIGMAS_RAD2`, MLF's gate over
  :data:`MLF_GATES_RAD` (the last one is no gate at all, as the paper describes MLF). All of
  them run side by side on one perception pass (they only turn the same alignment distances
  into hits), so every candidate sees the same clusters and boxes.
- score: hit rate at the best hit threshold with at most 1.5 false tracks per minute
  (:func:`fusion.evaluation.evaluate_perception`). The tuned parameter is the one with the
  highest mean score over the training seeds; the held-out seeds give the mean and a 95 %
  Student-t interval across seeds, and the paired DF - MLF difference with its interval.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from fusion.association import DistributedFusion, MaximumLikelihoodFusion
from fusion.config import FusionPerceptionConfig
from fusion.evaluation import DEFAULT_RULE, evaluate_perception
from fusion.perception import FusionPerception
from fusion.scene import SceneConfig, make_scene
from fusion.synthetic_roc import CROWD_PERCEPTION, CROWD_SCENE, ROC_PERCEPTION
from fusion.tracker import HitTracker

#: Camera yaw calibration errors compared (deg).
YAW_ERRORS_DEG = (0.0, 1.0, 2.0, 4.0)
#: DF kernel widths tried (rad^2); the config default is 0.01.
DF_SIGMAS_RAD2 = (0.0025, 0.005, 0.01, 0.02, 0.04, 0.08, 0.16)
#: MLF gates tried (rad); the config default is 0.06; inf: no gate.
MLF_GATES_RAD = (0.03, 0.06, 0.12, 0.24, float("inf"))
#: DF's speed cut-off (rad), as the config default.
DF_GATE_RAD = 0.5
#: Operating point (false tracks per minute).
AT_FALSE_PER_MIN = 1.5
#: Training and held-out seeds are disjoint ranges.
TEST_SEED_BASE = 1000


def yaw_error_config(base: FusionPerceptionConfig, yaw_err_deg: float) -> FusionPerceptionConfig:
    """``base`` with every camera's yaw off by ``yaw_err_deg`` (alternating sign), no random
    yaw part, other calibration errors as configured."""
    n = len(base.camera.yaws_deg)
    off = tuple(yaw_err_deg * (-1) ** i for i in range(n))
    return replace(base, camera=replace(base.camera, calib_yaw_offset_deg=off,
                                        calib_yaw_sigma_deg=0.0))


def candidates() -> dict:
    """Every associator of the sweep, by name (``df_<sigma>``, ``mlf_<gate>``)."""
    out = {}
    for s in DF_SIGMAS_RAD2:
        out[f"df_{s:g}"] = DistributedFusion(s, DF_GATE_RAD)
    for g in MLF_GATES_RAD:
        out[f"mlf_{g:g}"] = MaximumLikelihoodFusion(g)
    return out


def run_seed(seed: int, yaw_err_deg: float, scene: SceneConfig = CROWD_SCENE,
             perception: FusionPerceptionConfig = CROWD_PERCEPTION) -> pd.DataFrame:
    """One scene and perception pass with every candidate; one row per candidate.

    Columns ``seed, yaw_err_deg, method, param, hit_rate, detected, n_truth, false_tracks,
    threshold, tracks_per_person, coverage``.
    """
    root = np.random.default_rng(seed)
    r_scene, r_perc = root.spawn(2)
    sc = make_scene(scene, r_scene)
    cfg = yaw_error_config(perception, yaw_err_deg)
    assoc = candidates()
    p = FusionPerception.from_config(cfg, sc.buildings, sc.clutter, r_perc)
    # Every candidate accumulates hits side by side (the confirming one does not matter: the
    # evaluation sweeps every threshold of every candidate).
    p.associators = assoc
    p.tracker = HitTracker(list(assoc), next(iter(assoc)), cfg.association.hit_threshold,
                           compiled=p.tracker.compiled)
    p.process(sc.times_s, sc.poses, sc.person_ids, sc.person_xy, sc.person_vxy,
              sc.person_kind if sc.n_cyclists else None)
    dur = float(sc.times_s[-1] - sc.times_s[0])
    _, summary = evaluate_perception(p, dur, DEFAULT_RULE, AT_FALSE_PER_MIN, with_mot=False)
    rows = []
    for name in assoc:
        m = summary[name]
        method, param = name.split("_", 1)
        rows.append({"seed": seed, "yaw_err_deg": yaw_err_deg, "method": method.upper(),
                     "param": float(param), "hit_rate": m["hit_rate"], "detected": m["detected"],
                     "n_truth": summary["n_truth"], "false_tracks": m["false_tracks"],
                     "duration_min": dur / 60.0,
                     "threshold": m["threshold"],
                     "tracks_per_person": m["sector_tracks_per_person"],
                     "coverage": m["sector_coverage"]})
    return pd.DataFrame(rows)


def _ci(x: np.ndarray, level: float = 0.95) -> tuple[float, float, float]:
    """Mean and Student-t interval across seeds."""
    x = np.asarray(x, float)
    m = float(x.mean())
    if len(x) < 2:
        return m, float("nan"), float("nan")
    h = float(stats.t.ppf(0.5 + level / 2, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x)))
    return m, m - h, m + h


def compare(train: pd.DataFrame, test: pd.DataFrame) -> pd.DataFrame:
    """Tune on ``train`` (per yaw error and method), score on ``test``: one row per (yaw
    error, method) with the tuned parameter, held-out mean hit rate and its interval, the
    sector's tracks per true person, and the paired DF - MLF difference."""
    out = []
    for e, tr in train.groupby("yaw_err_deg"):
        te = test[test["yaw_err_deg"] == e]
        per_method = {}
        for method, g in tr.groupby("method"):
            score = g.groupby("param")["hit_rate"].mean()
            best = float(score.idxmax())
            h = te[(te["method"] == method) & (te["param"] == best)].sort_values("seed")
            per_method[method] = h
            m, lo, hi = _ci(h["hit_rate"].to_numpy())
            out.append({"yaw_err_deg": e, "method": method, "tuned_param": best,
                        "train_hit_rate": float(score.max()), "test_seeds": len(h),
                        "hit_rate": m, "ci_lo": lo, "ci_hi": hi,
                        "false_per_min": float((h["false_tracks"] / h["duration_min"]).mean()),
                        "tracks_per_person": float(h["tracks_per_person"].mean()),
                        "coverage": float(h["coverage"].mean())})
        d = (per_method["DF"]["hit_rate"].to_numpy() - per_method["MLF"]["hit_rate"].to_numpy())
        m, lo, hi = _ci(d)
        for r in out[-2:]:
            r.update({"df_minus_mlf": m, "diff_ci_lo": lo, "diff_ci_hi": hi})
    return pd.DataFrame(out)


def markdown_table(table: pd.DataFrame, duration_min: float) -> str:
    """The comparison as a markdown table."""
    lines = ["| camera yaw error | method | tuned parameter | held-out hit rate at 1.5 false/min "
             "(95% CI) | DF - MLF (95% CI) | tracks / true walkers in 20 m sector | "
             "walkers tracked (one to one) in 20 m sector |",
             "|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        unit = "sigma = {:g} rad^2" if r["method"] == "DF" else "gate = {:g} rad"
        lines.append(
            f"| {r['yaw_err_deg']:g} deg | {r['method']} | {unit.format(r['tuned_param'])} | "
            f"{r['hit_rate']:.3f} ({r['ci_lo']:.3f}-{r['ci_hi']:.3f}) | "
            f"{r['df_minus_mlf']:+.3f} ({r['diff_ci_lo']:+.3f} to {r['diff_ci_hi']:+.3f}) | "
            f"{r['tracks_per_person']:.3f} | {r['coverage']:.3f} |")
    lines.append("")
    lines.append(f"Held-out seeds: {int(table['test_seeds'].iloc[0])} scenes of "
                 f"{duration_min:g} min each per yaw error.")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m fusion.comparison",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--train", type=int, default=3, help="training seeds per yaw error")
    ap.add_argument("--test", type=int, default=6, help="held-out seeds per yaw error")
    ap.add_argument("--duration", type=float, default=CROWD_SCENE.duration_s,
                    help="scene length (s)")
    ap.add_argument("--yaw", type=float, nargs="*", default=list(YAW_ERRORS_DEG))
    ap.add_argument("--groups-only", action="store_true",
                    help="groups without cyclists, and the ROC scene's memoryless detector "
                         "(only the clustering of CROWD_PERCEPTION)")
    ap.add_argument("--lambda-m2", type=float, default=None,
                    help="Dynamic Means lambda instead of CROWD_PERCEPTION's (m^2)")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--table-from", type=Path, default=None,
                    help="only rebuild the table from the train.csv and test.csv of an "
                         "earlier --out DIR")
    a = ap.parse_args(argv)
    if a.table_from:
        train = pd.read_csv(a.table_from / "train.csv")
        test = pd.read_csv(a.table_from / "test.csv")
        print(markdown_table(compare(train, test), float(test["duration_min"].iloc[0])))
        return 0
    scene = replace(CROWD_SCENE, duration_s=a.duration)
    perception = CROWD_PERCEPTION
    if a.groups_only:
        scene = replace(scene, cyclists_per_min=0.0)
        perception = replace(ROC_PERCEPTION, dynamic_means=CROWD_PERCEPTION.dynamic_means)
    if a.lambda_m2 is not None:
        perception = replace(perception, dynamic_means=replace(perception.dynamic_means,
                                                               lambda_m2=a.lambda_m2))
    t0 = time.perf_counter()
    rows = {"train": [], "test": []}
    for e in a.yaw:
        for split, seeds in (("train", range(a.train)),
                             ("test", range(TEST_SEED_BASE, TEST_SEED_BASE + a.test))):
            for s in seeds:
                rows[split].append(run_seed(s, e, scene, perception))
    train, test = pd.concat(rows["train"]), pd.concat(rows["test"])
    table = compare(train, test)
    md = markdown_table(table, a.duration / 60.0)
    print(md)
    print(f"({time.perf_counter() - t0:.0f} s)")
    if a.out:
        a.out.mkdir(parents=True, exist_ok=True)
        train.to_csv(a.out / "train.csv", index=False)
        test.to_csv(a.out / "test.csv", index=False)
        table.to_csv(a.out / "comparison.csv", index=False)
        (a.out / "comparison.md").write_text(md + "\n")
        (a.out / "config.json").write_text(json.dumps(
            {"train_seeds": a.train, "test_seeds": a.test, "duration_s": a.duration,
             "groups_only": a.groups_only,
             "lambda_m2": perception.dynamic_means.lambda_m2,
             "yaw_errors_deg": a.yaw, "df_sigmas_rad2": DF_SIGMAS_RAD2,
             "mlf_gates_rad": [str(g) for g in MLF_GATES_RAD]}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
