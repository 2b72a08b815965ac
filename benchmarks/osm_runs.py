"""Runs on an imported real map, seed after seed: does the shuttle drive the whole run, what
does it observe, and are the moving observer and the counters right?

Not a timing benchmark (wall time per simulated hour is printed, ``bench_run.py --net`` puts it
beside SUMO's own stepping). Each seed is one ``campus-mod run`` of the default scenario on
``--net`` (every link 1.62 ped/min, one shuttle, oracle perception); per seed and pooled over
the seeds it prints: whether the shuttle drove every step; the links it observed (exposure >
0) among the links it drives along, the links within sensing range of its roads and all links;
the moving observer's exposure-weighted estimate / truth and 90% interval coverage over links
with >= 60 s of exposure (the run's headline); the counters' count / ground-truth entries, and
whether every link's count equals the truth rule.

    python -m campus_scenario.cli net import tests/data/osm/helsinki_centre.osm.gz -o /tmp/hel
    python benchmarks/osm_runs.py --net /tmp/hel/helsinki_centre.net.xml --duration 3600 \\
        --seeds 1-10
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)
import numpy as np
import pandas as pd

from campus_scenario.config import load_scenario, replace
from campus_scenario.run_command import MIN_HEADLINE_EXPOSURE_S, run_scenario


def seeds(text: str) -> list[int]:
    """``"1-10"`` or ``"1,4,7"``."""
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(x) for x in text.split(",")]


def ratio(a: float, b: float) -> float:
    return a / b if b else float("nan")


def one_run(net: Path, duration_s: float, seed: int, out: Path) -> dict:
    cfg, base = load_scenario()
    cfg = replace(cfg, map=str(net.resolve()), duration_s=duration_s, seed=seed)
    t0 = time.perf_counter()
    run_scenario(cfg, base, out, quiet=True, figures=False)
    wall = time.perf_counter() - t0
    s = json.loads((out / "summary.json").read_text())
    est = pd.read_csv(out / "estimates.csv")
    truth = pd.read_csv(out / "truth.csv")
    poses = pd.read_csv(out / "poses.csv")
    mo = est[est["method"] == "moving_observer"].set_index("link")
    rate = est[est["method"] == "ground_truth"].set_index("link")["rate_per_min"]
    counter = est[est["method"] == "stationary_counter"].set_index("link")["count"]
    entered = est[est["method"] == "ground_truth"].set_index("link")["count"]
    rule = truth[truth["passed_counter"]].groupby("link").size().reindex(counter.index,
                                                                          fill_value=0)
    enough = mo["exposure_s"] >= MIN_HEADLINE_EXPOSURE_S
    covered = (mo["lower_per_min"] <= rate) & (rate <= mo["upper_per_min"])
    steps = round(duration_s / cfg.step_s)
    return {
        "seed": seed, "wall_s": wall, "sim_wall_s": s["timing_s"]["simulation"],
        "every_step": len(poses) == steps and bool(s["completed"]),
        "driven_m": float(np.hypot(*np.diff(poses[["x_m", "y_m"]].to_numpy(), axis=0).T).sum()),
        **{k: s["shuttle_network"][k] for k in (
            "drive_links", "drive_links_driven", "drivable_links", "observed_drivable_links",
            "links_in_reach", "observed_links_in_reach", "links", "observed_links")},
        "mo_count": float(mo["count"][enough].sum()),
        "mo_expected": float((rate[enough.index][enough] * mo["exposure_s"][enough]).sum() / 60),
        "mo_links": int(enough.sum()), "mo_covered": int(covered[enough].sum()),
        "counted": int(counter.sum()), "entered": int(entered.sum()),
        "rule_equal": bool((rule == counter).all()),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--net", type=Path, required=True, help="the imported .net.xml")
    ap.add_argument("--duration", type=float, default=3600.0, help="measured seconds per run")
    ap.add_argument("--seeds", type=seeds, default=seeds("1-10"), help="e.g. 1-10 or 1,2,5")
    ap.add_argument("--keep", type=Path, help="keep each run's outputs in KEEP/seedN")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="osm-runs-") as tmp:
        for sd in a.seeds:
            out = (a.keep or Path(tmp)) / f"seed{sd}"
            r = one_run(a.net, a.duration, sd, out)
            rows.append(r)
            print(f"seed {sd:3d}: every step {r['every_step']}, {r['driven_m']:.0f} m driven; "
                  f"observed {r['observed_drivable_links']}/{r['drivable_links']} driven-along, "
                  f"{r['observed_links_in_reach']}/{r['links_in_reach']} in reach, "
                  f"{r['observed_links']}/{r['links']} all; moving observer "
                  f"{ratio(r['mo_count'], r['mo_expected']):.3f} x truth, coverage "
                  f"{ratio(r['mo_covered'], r['mo_links']):.2f} ({r['mo_links']} links); "
                  f"counter {ratio(r['counted'], r['entered']):.4f} x entries, rule equal "
                  f"{r['rule_equal']}; "
                  f"wall {r['wall_s']:.1f} s", flush=True)
    d = pd.DataFrame(rows)
    hours = a.duration / 3600.0
    print(f"\n{len(d)} seeds x {a.duration:.0f} s on {a.net.name}:")
    print(f"  shuttle drove every step of every run: {bool(d['every_step'].all())} "
          f"(driven {d['driven_m'].mean():.0f} m per run on average)")
    print(f"  drive links driven: {d['drive_links_driven'].min()}-{d['drive_links_driven'].max()}"
          f" of {d['drive_links'].iloc[0]}")
    for k, lab in (("drivable_links", "links it drives along"),
                   ("links_in_reach", "links within sensing range of its roads"),
                   ("links", "all links")):
        obs = "observed_" + k if k != "links" else "observed_links"
        print(f"  observed {lab}: mean {d[obs].mean():.1f} of {d[k].iloc[0]} "
              f"({d[obs].mean() / d[k].iloc[0]:.1%}; min {d[obs].min()})")
    print(f"  moving observer, pooled over seeds: estimate / truth "
          f"{d['mo_count'].sum() / d['mo_expected'].sum():.4f} (per seed "
          f"{(d['mo_count'] / d['mo_expected']).min():.3f}-"
          f"{(d['mo_count'] / d['mo_expected']).max():.3f}); 90% CI coverage "
          f"{d['mo_covered'].sum() / d['mo_links'].sum():.3f} over {d['mo_links'].sum()} "
          f"link-runs with >= {MIN_HEADLINE_EXPOSURE_S:.0f} s of exposure")
    print(f"  counter / ground-truth entries: {d['counted'].sum() / d['entered'].sum():.4f} "
          f"(per seed {(d['counted'] / d['entered']).min():.4f}-"
          f"{(d['counted'] / d['entered']).max():.4f}); every link equal to the truth rule: "
          f"{bool(d['rule_equal'].all())}")
    print(f"  wall time per simulated hour: run {d['wall_s'].median() / hours:.1f} s "
          f"(simulation {d['sim_wall_s'].median() / hours:.1f} s), median of {len(d)}")


if __name__ == "__main__":
    main()
