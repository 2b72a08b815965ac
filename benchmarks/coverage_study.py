"""Coverage of a real campus by one shuttle: roads only vs shared paths, least_visited vs
width_gain, on the same seeds.

Not a timing benchmark (wall time per simulated hour is printed beside SUMO's own stepping).
Each (seed, drive, policy) is one ``campus-mod run`` of the default scenario on ``--net``
(every link 1.62 ped/min, one shuttle, oracle perception) for ``--duration`` seconds, in its
own process (``--jobs`` at a time). Per configuration, pooled over the seeds (mean and range
over seeds), it prints:

- ``seen_1h``: share of the walkable path length (directed links, by length) with any
  exposure in the first hour (from observations.csv: accepted windows with t <= warm-up +
  3600 s);
- ``seen60``: share with at least 60 s of exposure by the end of the run (estimates.csv);
- ``mo/truth``: the moving observer's estimate / configured rate over links with >= 60 s of
  exposure, length-weighted and exposure-weighted; ``cov90``: share of those links whose 90 %
  interval holds the configured rate;
- ``ctr/entries``: the counters' total / the walkers' own link entries in the window
  (truth.csv), and ``zero``: links entered early enough in the window to be passed (entry at
  least length / 0.75 m/s before its end) whose counter read zero;
- wall time of the simulation and SUMO's own stepping per simulated hour (summary.json).

    python -m campus_scenario.cli net import tests/data/northwestern/northwestern_campus.osm.gz \\
        -o /tmp/nu
    python benchmarks/coverage_study.py --net /tmp/nu/northwestern_campus.net.xml \\
        --seeds 1-10 --duration 7200 --jobs 2
"""

from __future__ import annotations

import argparse
import itertools
import json
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
#: Slowest walker of the default vType (m/s).
SLOWEST_MPS = 0.75
RELIABLE_S = 60.0


def seeds(text: str) -> list[int]:
    """``"1-10"`` or ``"1,4,7"``."""
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(x) for x in text.split(",")]


def one_run(net: Path, seed: int, drive: str, policy: str, duration: float, out: Path) -> dict:
    """Run one configuration and return its metrics."""
    cmd = [sys.executable, "-m", "campus_scenario.cli", "run", "--net", str(net), "--seed",
           str(seed), "--duration", f"{duration:g}", "--shuttle-drive", drive, "--policy",
           policy, "--writers", "estimates,truth,observations,summary", "--quiet",
           "--out", str(out)]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()[-400:]}")
    s = json.loads((out / "summary.json").read_text())
    est = pd.read_csv(out / "estimates.csv")
    mo = est[est["method"] == "moving_observer"].set_index("link")
    gt = est[est["method"] == "ground_truth"].set_index("link")["rate_per_min"]
    ctr = est[est["method"] == "stationary_counter"].set_index("link")["count"]
    length = mo["length_m"]
    obs = pd.read_csv(out / "observations.csv")
    warm = s["scenario"]["warmup_s"]
    first = obs[obs["t_s"] <= warm + 3600.0].groupby("link")["tau_s"].sum()
    seen_1h = length[first.reindex(length.index, fill_value=0) > 0].sum() / length.sum()
    rel = mo["exposure_s"] >= RELIABLE_S
    seen60 = length[rel].sum() / length.sum()
    r = mo[rel]
    truth = gt.reindex(r.index)
    w_len = (r["rate_per_min"] * r["length_m"]).sum() / (truth * r["length_m"]).sum()
    w_exp = (r["rate_per_min"] * r["exposure_s"]).sum() / (truth * r["exposure_s"]).sum()
    cov = float(((r["lower_per_min"] <= truth) & (truth <= r["upper_per_min"])).mean())
    t = pd.read_csv(out / "truth.csv")
    win = t[t["in_window"]]
    end = s["measurement_window_s"][1]
    early = win[win["t_s"] <= end - length.reindex(win["link"]).to_numpy() / SLOWEST_MPS]
    walked = early.groupby("link").size()
    zero = sum(1 for lid in walked.index if ctr.get(lid, 0) == 0)
    tm = s["timing_s"]
    hours = (s["simulated_s"] + warm) / 3600.0
    return {"seed": seed, "drive": drive, "policy": policy, "seen_1h": seen_1h,
            "seen60": seen60, "mo_len": w_len, "mo_exp": w_exp, "cov90": cov,
            "reliable_links": int(rel.sum()), "ctr_entries": ctr.sum() / max(len(win), 1),
            "zero": zero, "wall_per_h": tm["simulation"] / hours,
            "sumo_per_h": tm["sumo_stepping"] / hours,
            "drive_links": s["shuttle_network"]["drive_links"], "links": s["links"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--net", type=Path, required=True)
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--duration", type=float, default=7200.0)
    ap.add_argument("--drives", default="roads,paths")
    ap.add_argument("--policies", default="least_visited,width_gain")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--csv", type=Path, help="also write every run's row here")
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="coverage-"))
    combos = list(itertools.product(seeds(args.seeds), args.drives.split(","),
                                    args.policies.split(",")))
    rows = []
    with ThreadPoolExecutor(args.jobs) as ex:
        futs = [ex.submit(one_run, args.net.resolve(), c[0], c[1], c[2], args.duration,
                          tmp / f"{c[0]}-{c[1]}-{c[2]}") for c in combos]
        for f in as_completed(futs):
            rows.append(f.result())
            if args.csv:  # every finished run at once: a cut study keeps what it has
                pd.DataFrame(rows).to_csv(args.csv, index=False)
    df = pd.DataFrame(rows).sort_values(["drive", "policy", "seed"])
    print(f"{args.net.name}: {len(set(df['seed']))} seeds, {args.duration:g} s each "
          f"(+ warm-up), one shuttle, oracle perception")
    cols = ["seen_1h", "seen60", "mo_len", "mo_exp", "cov90", "ctr_entries"]
    for (drive, policy), g in df.groupby(["drive", "policy"], sort=False):
        parts = [f"{c} {g[c].mean():.3f} [{g[c].min():.3f}, {g[c].max():.3f}]" for c in cols]
        print(f"{drive:5s} {policy:13s} " + "  ".join(parts)
              + f"  zero {int(g['zero'].sum())}  reliable links {g['reliable_links'].mean():.0f}"
              f"/{g['links'].iloc[0]}  drive links {g['drive_links'].iloc[0]}"
              f"  wall/h {g['wall_per_h'].median():.1f} s (SUMO stepping "
              f"{g['sumo_per_h'].median():.1f} s)")


if __name__ == "__main__":
    main()
