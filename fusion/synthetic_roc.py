"""The paper's ROC experiment (Fig. 4) on a synthetic scene: MLF vs DF under calibration error.

``python -m fusion.synthetic_roc [--seed N] [--duration S] [--out DIR]`` generates the
scene (:mod:`fusion.scene`), runs :class:`~fusion.perception.FusionPerception` once (the LIDAR,
static filter and Dynamic Means are shared; MLF and DF hits accumulate side by side on the
same clusters and boxes), and prints both curves' hit rate at 1.5 false tracks per minute.
For a SUMO run, call :func:`fusion.evaluation.evaluate_perception` on the run's
perception object instead.

Measured (seed 0, default ROC_SCENE: 22 min, 508 pedestrians generated, 237 in the GT set;
ROC_PERCEPTION: camera yaw errors 2 deg + N(0, 0.5 deg), 5 cm, 2 % focal), at 1.5 false
tracks per minute: DF 0.954 (226/237), MLF 0.321 (76/237), both 33 false tracks. Without
calibration error: DF 0.970, MLF 0.983. MLF loses because its alignment gate
(``fusion.mlf_gate_rad`` = 0.06 rad, summed over the three edges) is tighter than a 2 deg
error; widened to 0.12 rad it recovers (0.970) in this scene, while DF needs no retuning.
That comparison is one-sided (one method's parameter tuned, the other's not); the tuned,
held-out comparison of every reading on crowded scenes with a detector that has memory is
:mod:`fusion.comparison` (:data:`CROWD_SCENE`, :data:`CROWD_PERCEPTION`). Those numbers are
raw hit sums; with the default 4 s hit decay (``association.hit_decay_s``) the same run
gives DF 0.958, MLF 0.304 and the default confirming rule ``df_shared`` 0.975 (231/237,
threshold 23.65, the default ``hit_threshold``).
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from fusion.config import FusionPerceptionConfig
from fusion.evaluation import DEFAULT_RULE, MatchRule, RocCurve, evaluate_perception, plot_roc
from fusion.perception import FusionPerception
from fusion.scene import SceneConfig, make_scene


@dataclass(frozen=True)
class RocResult:
    """Curves and headline numbers of one ROC run."""

    curves: dict[str, RocCurve]
    n_truth: int
    duration_s: float
    n_pedestrians_generated: int
    wall_s: float
    summary: dict


#: The ROC scene's "realistic calibration error": every camera's extrinsic yaw off by about 2 deg
#: (fixed offsets plus the random 0.5 deg draw), 5 cm mount position, 2 % focal length.
ROC_PERCEPTION = replace(
    FusionPerceptionConfig(),
    camera=replace(FusionPerceptionConfig().camera, calib_yaw_offset_deg=(2.0, -2.0, 2.0),
                   calib_yaw_sigma_deg=0.5),
)
ROC_SCENE = replace(SceneConfig(), arrivals_per_min=9.0)

#: The crowded scene: the ROC scene's arrivals, 30 % of them pairs and 10 % triples walking
#: abreast 0.5-1.0 m apart, and cyclists on the sidewalks (0.5 per minute each way). 10 min.
CROWD_SCENE = replace(ROC_SCENE, duration_s=600.0, group_prob=0.3, triple_prob=0.1,
                      group_spacing_m=(0.5, 1.0), cyclists_per_min=0.5)

#: A detector with memory, and clustering sized for groups (all values our assumptions):
#: an agent enters a miss streak in 1 % of camera frames and stays in it with probability 0.9
#: (mean 10 frames = 0.33 s; 9 % of frames missed on top of the range model); a lookalike
#: fires in 3 % of frames as before, in streaks of 15 frames (0.5 s) on average; a cyclist
#: is taken for a person in 20 % of frames; Dynamic Means lambda = 0.2 m^2 (a point farther
#: than 0.45 m, about one body width, from every cluster starts a new one), so that walkers
#: side by side 0.5 m apart get clusters of their own.
CROWD_PERCEPTION = replace(
    ROC_PERCEPTION,
    camera=replace(ROC_PERCEPTION.camera, miss_enter_prob=0.01, miss_stay_prob=0.9,
                   lookalike_streak_frames=15.0, nonpedestrian_accept_prob=0.2),
    dynamic_means=replace(ROC_PERCEPTION.dynamic_means, lambda_m2=0.2),
)


def roc_experiment(
    seed: int = 0,
    scene: SceneConfig = ROC_SCENE,
    perception: FusionPerceptionConfig = ROC_PERCEPTION,
    rule: MatchRule = DEFAULT_RULE,
) -> RocResult:
    """Generate a scene, run perception, return the MLF and DF curves."""
    root = np.random.default_rng(seed)
    r_scene, r_perc = root.spawn(2)
    sc = make_scene(scene, r_scene)
    t = time.perf_counter()
    p = FusionPerception.from_config(perception, sc.buildings, sc.clutter, r_perc)
    p.process(sc.times_s, sc.poses, sc.person_ids, sc.person_xy, sc.person_vxy,
              sc.person_kind if sc.n_cyclists else None)
    wall = time.perf_counter() - t
    dur = float(sc.times_s[-1] - sc.times_s[0])
    curves, summary = evaluate_perception(p, dur, rule)
    summary.update({"seed": seed, "pedestrians_generated": sc.n_pedestrians, "wall_s": wall,
                    "realtime_ratio": dur / wall,
                    "calibration_yaw_err_deg": np.degrees(p.calibration.yaw_err_rad).tolist()})
    return RocResult(curves, summary["n_truth"], dur, sc.n_pedestrians, wall, summary)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m fusion.synthetic_roc",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--duration", type=float, default=SceneConfig().duration_s)
    ap.add_argument("--calib-deg", type=float, default=None,
                    help="fixed extrinsic yaw error of every camera (deg, alternating sign); "
                         "default: the ROC_PERCEPTION one (2 deg)")
    ap.add_argument("--crowd", choices=("groups", "realistic"), default=None,
                    help="groups: CROWD_SCENE without cyclists, ROC_PERCEPTION with "
                         "CROWD_PERCEPTION's clustering; realistic: CROWD_SCENE and "
                         "CROWD_PERCEPTION (both for --duration, default 22 min)")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args(argv)
    perc = ROC_PERCEPTION
    scene = ROC_SCENE
    if a.crowd == "groups":
        scene = replace(CROWD_SCENE, cyclists_per_min=0.0, duration_s=ROC_SCENE.duration_s)
        perc = replace(ROC_PERCEPTION, dynamic_means=CROWD_PERCEPTION.dynamic_means)
    elif a.crowd == "realistic":
        scene, perc = replace(CROWD_SCENE, duration_s=ROC_SCENE.duration_s), CROWD_PERCEPTION
    if a.calib_deg is not None:
        n = len(perc.camera.yaws_deg)
        off = tuple(a.calib_deg * (-1) ** i for i in range(n))
        perc = replace(perc, camera=replace(perc.camera, calib_yaw_offset_deg=off))
    res = roc_experiment(a.seed, replace(scene, duration_s=a.duration), perc)
    s = res.summary
    print(f"scene: {res.duration_s / 60:.1f} min, {res.n_truth} pedestrians in the GT set "
          f"({res.n_pedestrians_generated} generated), perception {res.wall_s:.1f} s "
          f"({s['realtime_ratio']:.0f}x real time)")
    for name in res.curves:
        m = s[name]
        print(f"{name.upper():>4}: hit rate {m['hit_rate']:.3f} ({m['detected']}/{res.n_truth}) "
              f"at {m['false_tracks']} false tracks "
              f"({m['false_tracks'] / (res.duration_s / 60):.2f}/min), "
              f"threshold {m['threshold']:.2f}; MOTA {m.get('mota', float('nan')):.3f} "
              f"IDF1 {m.get('idf1', float('nan')):.3f}; in the 20 m sector "
              f"{m['sector_tracks_per_person']:.3f} tracks per true walker, "
              f"{m['sector_coverage']:.3f} of walkers paired with a track")
    if a.out:
        a.out.mkdir(parents=True, exist_ok=True)
        plot_roc(res.curves, a.out / "roc.png", "MLF vs DF (synthetic scene)")
        (a.out / "roc.json").write_text(json.dumps(s, indent=2, default=float))
        for name, c in res.curves.items():
            np.savetxt(a.out / f"roc_{name}.csv",
                       np.c_[c.threshold, c.false_per_min, c.hit_rate], delimiter=",",
                       header="threshold,false_per_min,hit_rate", comments="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
