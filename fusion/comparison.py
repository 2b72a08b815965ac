"""DF against MLF as the paper states them, on crowded scenes with a realistic detector.

``python -m fusion.comparison [--train N] [--test N] [--duration S] [--workers W] [--out DIR]``

Every reading of the association (:data:`READINGS`) runs side by side on one perception pass
per (condition, seed), so all of them see the same clusters and boxes:

- the paper's MLF (``mlf_nogate``: "the cluster most aligned ... receives a hit", no gate;
  nothing to tune);
- the tuned MLF (gate over :data:`MLF_GATES_RAD`, whose top is "no gate");
- DF in each reading of eq. 1 (:mod:`fusion.association`): width-aware or centre distance,
  raw or per-box shared hits, each with the raw hit sum and with a decayed sum (kernel width
  sigma over :data:`DF_SIGMAS_RAD2`, decay time constant over :data:`DECAY_S`, whose top is
  "no decay").

Conditions (:data:`CONDITIONS`): every camera's extrinsic yaw off by 0, 1, 2, 4 deg
(alternating sign), and, from 0 deg, each error model of :mod:`fusion.miscalibration` (yaw
drift, per-frame yaw jitter, a camera position error, a camera-LIDAR time offset).

Each reading's free parameters are tuned per condition on the training seeds (highest mean
hit rate at 1.5 false tracks per minute, :data:`AT_FALSE_PER_MIN`; ties go to the value nearest
the grid's middle) and scored on held-out seeds (disjoint, from :data:`TEST_SEED_BASE`). The
table gives the held-out mean with a 95 % Student-t interval across seeds and the paired
differences against the paper's MLF and the tuned MLF, each with its 95 % interval.

A tuned value at the end of its grid (other than an end that is the parameter's own limit:
sigma 0 of shared hits, no gate, no decay) means the grid stopped too early; :func:`tune` raises
:class:`GridEdgeError` naming the reading, the parameter and the grid.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from fusion.association import Associator, DistributedFusion, MaximumLikelihoodFusion
from fusion.config import FusionPerceptionConfig
from fusion.evaluation import DEFAULT_RULE, roc_curves
from fusion.miscalibration import MiscalibratedCamera, MiscalibrationConfig
from fusion.perception import FusionPerception
from fusion.scene import SceneConfig, make_scene
from fusion.synthetic_roc import CROWD_PERCEPTION, CROWD_SCENE, ROC_PERCEPTION
from fusion.tracker import HitTracker


@dataclass(frozen=True)
class Grid:
    """Values tried for one parameter.

    Attributes
    ----------
    name : str
        Parameter (a column of the run tables: ``sigma``, ``gate``, ``tau``).
    values : tuple of float
        Increasing.
    unit : str
    closed_lo, closed_hi : bool
        The first (last) value is the parameter's own limit (``0``: DF's shared hit to the
        best cluster; ``inf``: no gate, no decay), so choosing it is a finding, not a grid
        that stopped too early.
    """

    name: str
    values: tuple[float, ...]
    unit: str
    closed_lo: bool = False
    closed_hi: bool = False

    def __post_init__(self) -> None:
        if len(self.values) < 3 or list(self.values) != sorted(set(self.values)):
            raise ValueError(f"grid {self.name}: expected at least 3 increasing values, got "
                             f"{self.values}")


#: DF kernel widths tried (rad^2): factors of 2 around the config default 0.01.
DF_SIGMAS_RAD2 = Grid("sigma", tuple(0.0025 * 2.0**k for k in range(-10, 9)), "rad^2")
#: The same for DF with shared hits, whose sigma -> 0 limit is a rule of its own (each box's
#: hit to its best-aligned cluster within DF's gate: MLF with a 0.5 rad gate).
DF_SHARED_SIGMAS_RAD2 = Grid("sigma", (0.0, *DF_SIGMAS_RAD2.values), "rad^2", closed_lo=True)
#: MLF gates tried (rad); the last is no gate (the paper's MLF).
MLF_GATES_RAD = Grid("gate", (*(0.0075 * 2.0**k for k in range(9)), math.inf), "rad",
                     closed_hi=True)
#: Time constants of the decayed hit sum tried (s); the last is no decay (the raw sum).
DECAY_S = Grid("tau", (*(0.25 * 2.0**k for k in range(11)), math.inf), "s", closed_hi=True)
#: DF's speed cut-off (rad), as the config default.
DF_GATE_RAD = 0.5


@dataclass(frozen=True)
class Reading:
    """One association reading of the comparison.

    Attributes
    ----------
    name : str
    family : str
        ``"DF"`` or ``"MLF"``.
    grids : tuple of Grid
        Its tuned parameters (none for the paper's MLF).
    distance, share : str, bool
        DF's distance and hit sharing (:class:`fusion.association.DistributedFusion`).
    decay : bool
        The hit sum decays (``tau`` is tuned).
    """

    name: str
    family: str
    grids: tuple[Grid, ...]
    distance: str = "width"
    share: bool = False
    decay: bool = False


def _df_readings() -> list[Reading]:
    out = []
    for decay in (False, True):
        for distance, share in (("width", False), ("width", True), ("centre", False),
                                ("centre", True)):
            name = ("df" + ("_centre" if distance == "centre" else "")
                    + ("_shared" if share else "") + ("+decay" if decay else ""))
            sig = DF_SHARED_SIGMAS_RAD2 if share else DF_SIGMAS_RAD2
            grids = (sig, DECAY_S) if decay else (sig,)
            out.append(Reading(name, "DF", grids, distance, share, decay))
    return out


#: Every reading compared, in table order.
READINGS = (Reading("mlf_paper", "MLF", ()), Reading("mlf_tuned", "MLF", (MLF_GATES_RAD,)),
            *_df_readings())
#: The readings the others are paired with.
PAPER_MLF, TUNED_MLF = "mlf_paper", "mlf_tuned"

#: Calibration conditions: name -> (constant yaw error of every camera (deg, alternating
#: sign), further errors). The further errors' sizes are our assumptions
#: (:mod:`fusion.miscalibration`): a drift reaching 4 deg after the 10 min scene, 1 deg
#: per-frame jitter, every camera 0.2 m forward and 0.2 m left of where it is believed, images
#: taken 0.1 s before their time stamps.
CONDITIONS: dict[str, tuple[float, MiscalibrationConfig]] = {
    "yaw 0 deg": (0.0, MiscalibrationConfig()),
    "yaw 1 deg": (1.0, MiscalibrationConfig()),
    "yaw 2 deg": (2.0, MiscalibrationConfig()),
    "yaw 4 deg": (4.0, MiscalibrationConfig()),
    "yaw drift 0.4 deg/min": (0.0, MiscalibrationConfig(yaw_drift_deg_per_min=0.4)),
    "yaw jitter 1 deg": (0.0, MiscalibrationConfig(yaw_jitter_deg=1.0)),
    "position 0.2 m, 0.2 m": (0.0, MiscalibrationConfig(position_offset_m=(0.2, 0.2))),
    "time offset 0.1 s": (0.0, MiscalibrationConfig(time_offset_s=0.1)),
}
#: Operating point (false tracks per minute).
AT_FALSE_PER_MIN = 1.5
#: Training and held-out seeds are disjoint ranges.
TEST_SEED_BASE = 1000


class GridEdgeError(RuntimeError):
    """A tuned value sits at the end of its grid: widen the grid."""


def yaw_error_config(base: FusionPerceptionConfig, yaw_err_deg: float) -> FusionPerceptionConfig:
    """``base`` with every camera's yaw off by ``yaw_err_deg`` (alternating sign), no random
    yaw part, other calibration errors as configured."""
    n = len(base.camera.yaws_deg)
    off = tuple(yaw_err_deg * (-1) ** i for i in range(n))
    return replace(base, camera=replace(base.camera, calib_yaw_offset_deg=off,
                                        calib_yaw_sigma_deg=0.0))


def _key(x: float) -> str:
    return f"{x:g}"


def candidates(readings: Sequence[Reading] = READINGS) -> tuple[dict[str, Associator],
                                                                pd.DataFrame]:
    """The associators of the sweep and one row per candidate.

    Returns
    -------
    associators : dict of str to Associator
        One per distinct hit rule (``df:<distance>:<share>:<sigma>``, ``mlf:<gate>``).
    table : DataFrame
        ``method`` (the tracker's method name), ``source`` (its associator), ``reading``,
        ``sigma``, ``gate``, ``tau`` (NaN where not a parameter of the reading).
    """
    assoc: dict[str, Associator] = {}
    rows = []
    for r in readings:
        if r.family == "MLF":
            gates = r.grids[0].values if r.grids else (math.inf,)
            for g in gates:
                src = f"mlf:{_key(g)}"
                assoc.setdefault(src, MaximumLikelihoodFusion(g))
                rows.append({"method": f"{r.name}|{src}", "source": src, "reading": r.name,
                             "sigma": np.nan, "gate": g, "tau": np.nan})
            continue
        taus = DECAY_S.values if r.decay else (math.inf,)
        for s, tau in itertools.product(r.grids[0].values, taus):
            src = f"df:{r.distance}:{int(r.share)}:{_key(s)}"
            assoc.setdefault(src, DistributedFusion(s, DF_GATE_RAD, r.distance, r.share))
            rows.append({"method": f"{r.name}|{src}|{_key(tau)}", "source": src,
                         "reading": r.name, "sigma": s, "gate": np.nan, "tau": tau})
    return assoc, pd.DataFrame(rows)


def run_seed(seed: int, condition: str, scene: SceneConfig = CROWD_SCENE,
             perception: FusionPerceptionConfig = CROWD_PERCEPTION,
             readings: Sequence[Reading] = READINGS) -> pd.DataFrame:
    """One scene and perception pass with every candidate; one row per candidate.

    Columns ``seed, condition, reading, sigma, gate, tau, hit_rate, detected, n_truth,
    false_tracks, duration_min, threshold``.
    """
    yaw, mis = CONDITIONS[condition]
    root = np.random.default_rng(seed)
    r_scene, r_perc, r_mis = root.spawn(3)
    sc = make_scene(scene, r_scene)
    cfg = yaw_error_config(perception, yaw)
    assoc, cand = candidates(readings)
    p = FusionPerception.from_config(cfg, sc.buildings, sc.clutter, r_perc)
    if mis.any:
        i = list(cfg.sensors).index("camera")
        sensors = list(p.sensors)
        sensors[i] = MiscalibratedCamera(sensors[i], mis, r_mis)
        p.sensors = tuple(sensors)
    p.associators = assoc
    methods = cand["method"].tolist()
    decay = dict(zip(methods, cand["tau"].fillna(math.inf), strict=True))
    # Every candidate accumulates side by side; the confirming one does not matter (the ROC
    # sweeps every threshold of every candidate) and the history keeps no hit columns.
    p.tracker = HitTracker(methods, methods[0], cfg.association.hit_threshold,
                           compiled=p.tracker.compiled, decay_s=decay,
                           sources=dict(zip(methods, cand["source"], strict=True)),
                           history_methods=())
    p.process(sc.times_s, sc.poses, sc.person_ids, sc.person_xy, sc.person_vxy,
              sc.person_kind if sc.n_cyclists else None)
    dur = float(sc.times_s[-1] - sc.times_s[0])
    curves = roc_curves(p, dur, methods, DEFAULT_RULE)
    out = cand.drop(columns=["method", "source"]).copy()
    res = [curves[m].at_false_rate(AT_FALSE_PER_MIN) for m in methods]
    out["hit_rate"] = [r[0] for r in res]
    out["detected"] = [r[1] for r in res]
    out["false_tracks"] = [r[2] for r in res]
    out["threshold"] = [r[3] for r in res]
    out["n_truth"] = curves[methods[0]].n_truth
    out["duration_min"] = dur / 60.0
    out.insert(0, "condition", condition)
    out.insert(0, "seed", seed)
    return out


def _ci(x: np.ndarray, level: float = 0.95) -> tuple[float, float, float]:
    """Mean and Student-t interval across seeds."""
    x = np.asarray(x, float)
    m = float(x.mean())
    if len(x) < 2:
        return m, float("nan"), float("nan")
    h = float(stats.t.ppf(0.5 + level / 2, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x)))
    return m, m - h, m + h


def _params(reading: Reading) -> list[str]:
    return [g.name for g in reading.grids]


def tune(train: pd.DataFrame, reading: Reading, condition: str = "") -> dict[str, float]:
    """The parameters of ``reading`` with the highest mean training hit rate.

    Ties go to the tied value nearest the middle of the grid (in grid steps, summed over the
    parameters).

    Parameters
    ----------
    train : DataFrame
        Rows of :func:`run_seed` for this reading (one condition).
    reading : Reading
    condition : str
        For the error message.

    Returns
    -------
    dict of str to float
        Parameter name -> chosen value (empty for a reading without parameters).

    Raises
    ------
    GridEdgeError
        A chosen value is the first or last of its grid, other than an end that is the
        parameter's own limit (``Grid.closed_lo``, ``Grid.closed_hi``).
    """
    names = _params(reading)
    if not names:
        return {}
    score = train.groupby(names)["hit_rate"].mean()
    idx = score.index.to_frame(index=False)
    pos = np.zeros(len(idx))
    for g in reading.grids:
        v = np.asarray(g.values)
        i = np.searchsorted(v, idx[g.name].to_numpy())
        pos += np.abs(i - (len(v) - 1) / 2.0)
    s = score.to_numpy()
    tied = np.nonzero(s >= s.max() - 1e-12)[0]
    best = tied[np.argmin(pos[tied])]
    chosen = {n: float(idx[n].iloc[best]) for n in names}
    for g in reading.grids:
        v = chosen[g.name]
        at_lo = v == g.values[0] and not g.closed_lo
        at_hi = v == g.values[-1] and not g.closed_hi
        if at_lo or at_hi:
            raise GridEdgeError(
                f"{condition or 'comparison'}: {reading.name}'s tuned {g.name} = {v:g} "
                f"{g.unit} is the {'smallest' if at_lo else 'largest'} value of its grid "
                f"{[float(f'{x:.4g}') for x in g.values]}; widen the grid")
    return chosen


def compare(train: pd.DataFrame, test: pd.DataFrame,
            readings: Sequence[Reading] = READINGS) -> pd.DataFrame:
    """Tune on ``train`` (per condition and reading), score on ``test``.

    Returns
    -------
    DataFrame
        One row per (condition, reading): the tuned parameters (``sigma``, ``gate``, ``tau``),
        the training score, the held-out mean hit rate with its 95 % interval, the mean false
        tracks per minute and hit threshold there, and the paired differences against the
        paper's MLF (``minus_paper``) and the tuned MLF (``minus_tuned``), each with
        ``_lo``/``_hi``.
    """
    out = []
    conds = list(dict.fromkeys(train["condition"]))
    for c in conds:
        tr, te = train[train["condition"] == c], test[test["condition"] == c]
        per = {}
        rows = []
        for r in readings:
            chosen = tune(tr[tr["reading"] == r.name], r, c)
            sel_tr = tr["reading"] == r.name
            sel = te["reading"] == r.name
            for n, v in chosen.items():
                sel &= te[n] == v
                sel_tr &= tr[n] == v
            h = te[sel].sort_values("seed")
            per[r.name] = h["hit_rate"].to_numpy()
            m, lo, hi = _ci(per[r.name])
            rows.append({"condition": c, "reading": r.name, "family": r.family,
                         **{k: chosen.get(k, np.nan) for k in ("sigma", "gate", "tau")},
                         "train_hit_rate": float(tr[sel_tr]["hit_rate"].mean()),
                         "test_seeds": len(h), "hit_rate": m, "ci_lo": lo, "ci_hi": hi,
                         "false_per_min": float((h["false_tracks"] / h["duration_min"]).mean()),
                         "threshold": float(h["threshold"].mean())})
        for row in rows:
            for ref, col in ((PAPER_MLF, "minus_paper"), (TUNED_MLF, "minus_tuned")):
                if ref in per:
                    d = per[row["reading"]] - per[ref]
                    m, lo, hi = _ci(d)
                    row.update({col: m, f"{col}_lo": lo, f"{col}_hi": hi})
        out.extend(rows)
    return pd.DataFrame(out)


def compare_pooled(train: pd.DataFrame, test: pd.DataFrame,
                   readings: Sequence[Reading] = READINGS,
                   reference: str = TUNED_MLF) -> pd.DataFrame:
    """One parameter set per reading for every condition at once (what a default must be):
    tuned on the mean training hit rate over all conditions, scored on the held-out seeds.

    A held-out seed's score is its mean hit rate over the conditions (the conditions share
    the seed's scene, so they are not independent samples); the interval is a Student-t one
    across seeds, and the paired difference against ``reference`` (tuned the same way) is
    taken seed by seed.

    Returns
    -------
    DataFrame
        One row per reading: ``sigma``, ``gate``, ``tau``, ``hit_rate`` with ``ci_lo``,
        ``ci_hi``, the mean operating ``threshold`` on the training seeds, and
        ``minus_ref`` with ``minus_ref_lo``, ``minus_ref_hi``; sorted by ``hit_rate``.
    """
    n_cond = train["condition"].nunique()
    per, rows = {}, []
    for r in readings:
        tr = train[train["reading"] == r.name]
        chosen = tune(tr, r, "all conditions pooled")
        sel = test["reading"] == r.name
        sel_tr = train["reading"] == r.name
        for n, v in chosen.items():
            sel &= test[n] == v
            sel_tr &= train[n] == v
        h = test[sel]
        if h.groupby("seed").size().min() != n_cond:
            raise ValueError(f"{r.name}: held-out seeds miss a condition")
        per[r.name] = h.groupby("seed")["hit_rate"].mean().sort_index()
        m, lo, hi = _ci(per[r.name].to_numpy())
        rows.append({"reading": r.name, "family": r.family,
                     **{k: chosen.get(k, np.nan) for k in ("sigma", "gate", "tau")},
                     "test_seeds": len(per[r.name]), "hit_rate": m, "ci_lo": lo, "ci_hi": hi,
                     "threshold": float(train[sel_tr]["threshold"].mean())})
    for row in rows:
        if reference in per:
            d = per[row["reading"]].to_numpy() - per[reference].to_numpy()
            m, lo, hi = _ci(d)
            row.update({"minus_ref": m, "minus_ref_lo": lo, "minus_ref_hi": hi})
    return pd.DataFrame(rows).sort_values("hit_rate", ascending=False, ignore_index=True)


def _param_text(r: pd.Series) -> str:
    parts = []
    if r["sigma"] == r["sigma"]:
        parts.append(f"sigma {r['sigma']:.3g} rad^2")
    if r["gate"] == r["gate"] and r["reading"] != PAPER_MLF:
        parts.append(f"gate {r['gate']:.3g} rad" if np.isfinite(r["gate"]) else "no gate")
    if r["tau"] == r["tau"] and r["reading"].endswith("+decay"):
        parts.append(f"tau {r['tau']:.3g} s" if np.isfinite(r["tau"]) else "no decay")
    return ", ".join(parts) or "-"


def _diff(r: pd.Series, col: str) -> str:
    if col not in r or r[col] != r[col]:
        return "-"
    return f"{r[col]:+.3f} ({r[col + '_lo']:+.3f} to {r[col + '_hi']:+.3f})"


def markdown_table(table: pd.DataFrame, duration_min: float) -> str:
    """The comparison as a markdown table."""
    lines = ["| condition | reading | tuned on training seeds | held-out hit rate at 1.5 "
             "false/min (95% CI) | minus paper's MLF (95% paired CI) | minus tuned MLF (95% "
             "paired CI) |", "|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['condition']} | {r['reading']} | {_param_text(r)} | "
                     f"{r['hit_rate']:.3f} ({r['ci_lo']:.3f}-{r['ci_hi']:.3f}) | "
                     f"{_diff(r, 'minus_paper')} | {_diff(r, 'minus_tuned')} |")
    lines.append("")
    lines.append(f"Held-out seeds: {int(table['test_seeds'].iloc[0])} scenes of "
                 f"{duration_min:g} min each per condition.")
    return "\n".join(lines)


def pooled_markdown(table: pd.DataFrame, reference: str = TUNED_MLF) -> str:
    """:func:`compare_pooled` as a markdown table."""
    lines = [f"| reading | one setting for all conditions | held-out hit rate, mean over "
             f"conditions (95% CI) | minus {reference} (95% paired CI) | operating threshold "
             f"(training) |", "|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['reading']} | {_param_text(r)} | {r['hit_rate']:.3f} "
                     f"({r['ci_lo']:.3f}-{r['ci_hi']:.3f}) | "
                     f"{r['minus_ref']:+.3f} ({r['minus_ref_lo']:+.3f} to "
                     f"{r['minus_ref_hi']:+.3f}) | {r['threshold']:.1f} |")
    return "\n".join(lines)


def _task(args: tuple) -> pd.DataFrame:
    split, seed, cond, scene, perception = args
    df = run_seed(seed, cond, scene, perception)
    df.insert(0, "split", split)
    return df


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m fusion.comparison",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--train", type=int, default=4, help="training seeds per condition")
    ap.add_argument("--test", type=int, default=8, help="held-out seeds per condition")
    ap.add_argument("--duration", type=float, default=CROWD_SCENE.duration_s,
                    help="scene length (s)")
    ap.add_argument("--condition", nargs="*", default=list(CONDITIONS), choices=list(CONDITIONS))
    ap.add_argument("--groups-only", action="store_true",
                    help="groups without cyclists, and the ROC scene's memoryless detector "
                         "(only the clustering of CROWD_PERCEPTION)")
    ap.add_argument("--lambda-m2", type=float, default=None,
                    help="Dynamic Means lambda instead of CROWD_PERCEPTION's (m^2)")
    ap.add_argument("--workers", type=int, default=1, help="processes")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--table-from", type=Path, default=None,
                    help="only rebuild the table from the runs.csv of an earlier --out DIR")
    a = ap.parse_args(argv)
    if a.table_from:
        runs = pd.read_csv(a.table_from / "runs.csv")
    else:
        scene = replace(CROWD_SCENE, duration_s=a.duration)
        perception = CROWD_PERCEPTION
        if a.groups_only:
            scene = replace(scene, cyclists_per_min=0.0)
            perception = replace(ROC_PERCEPTION, dynamic_means=CROWD_PERCEPTION.dynamic_means)
        if a.lambda_m2 is not None:
            perception = replace(perception, dynamic_means=replace(perception.dynamic_means,
                                                                   lambda_m2=a.lambda_m2))
        t0 = time.perf_counter()
        tasks = [(split, s, c, scene, perception) for c in a.condition
                 for split, seeds in (("train", range(a.train)),
                                      ("test", range(TEST_SEED_BASE, TEST_SEED_BASE + a.test)))
                 for s in seeds]
        if a.workers > 1:
            with ProcessPoolExecutor(a.workers) as ex:
                parts = list(ex.map(_task, tasks))
        else:
            parts = [_task(t) for t in tasks]
        runs = pd.concat(parts, ignore_index=True)
        print(f"({time.perf_counter() - t0:.0f} s for {len(tasks)} scenes)")
        if a.out:
            a.out.mkdir(parents=True, exist_ok=True)
            runs.to_csv(a.out / "runs.csv", index=False)
            (a.out / "config.json").write_text(json.dumps(
                {"train_seeds": a.train, "test_seeds": a.test, "duration_s": a.duration,
                 "groups_only": a.groups_only, "conditions": a.condition,
                 "lambda_m2": perception.dynamic_means.lambda_m2,
                 "grids": {g.name: [str(v) for v in g.values]
                           for g in (DF_SIGMAS_RAD2, MLF_GATES_RAD, DECAY_S)}}, indent=2))
    train, test = runs[runs["split"] == "train"], runs[runs["split"] == "test"]
    table = compare(train, test)
    md = markdown_table(table, float(test["duration_min"].iloc[0]))
    pooled = compare_pooled(train, test)
    md += ("\n\nOne setting per reading for all conditions (tuned on the training seeds' mean "
           "over conditions):\n\n" + pooled_markdown(pooled))
    print(md)
    if a.out:
        a.out.mkdir(parents=True, exist_ok=True)
        table.to_csv(a.out / "comparison.csv", index=False)
        pooled.to_csv(a.out / "pooled.csv", index=False)
        (a.out / "comparison.md").write_text(md + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
