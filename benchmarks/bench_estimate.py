"""Benchmark and study of the moving-observer estimator (`campus-mod estimate`).

    python benchmarks/bench_estimate.py            # 1 h, 10 Hz oracle-like logs, campus net
    python benchmarks/bench_estimate.py --study    # bias and coverage of both speed averages

The logs are synthetic (observer.synthetic.network_logs: Poisson walkers on all 74 links,
one shuttle at 3.5 m/s, tracks of walkers inside its sector at 10 Hz), so no SUMO is needed.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from observer.config import ObserverConfig
from observer.estimate import estimate_from_logs
from observer.geometry import link_geometry
from observer.logs import read_table
from observer.synthetic import estimator_study, network_logs

CAMPUS = Path(__file__).resolve().parents[1] / "sumo_net" / "maps" / "campus" / "campus.net.xml"


def bench(duration_s: float, vehicles: int, repeat: int) -> None:
    from sumo_net.network import load_network

    net = load_network(CAMPUS)
    t = time.perf_counter()
    logs = network_logs(np.random.default_rng(0), net, duration_s, vehicles=vehicles)
    print(f"network {net}; synthetic logs {duration_s:.0f} s, {vehicles} shuttle(s): "
          f"{len(logs.tracks)} track rows, {len(logs.poses)} pose rows "
          f"(generated in {time.perf_counter() - t:.1f} s)")
    with tempfile.TemporaryDirectory() as d:
        tp, pp = Path(d) / "tracks.csv", Path(d) / "poses.csv"
        logs.tracks.to_csv(tp, index=False)
        logs.poses.to_csv(pp, index=False)
        best_core, best_all = np.inf, np.inf
        for _ in range(repeat):
            t0 = time.perf_counter()
            tracks, poses = read_table(tp), read_table(pp)
            t1 = time.perf_counter()
            geom = link_geometry(net)
            res = estimate_from_logs(net, tracks, poses, ObserverConfig(), geometry=geom)
            t2 = time.perf_counter()
            best_core = min(best_core, t2 - t1)
            best_all = min(best_all, t2 - t0)
    seen = int((res.estimates["exposure_s"] > 0).sum())
    print(f"estimate_from_logs: {best_core:.3f} s (with CSV reading {best_all:.3f} s), best of "
          f"{repeat}; {res.candidates} candidate windows, {len(res.observations)} accepted, "
          f"{seen}/{len(res.estimates)} links observed")
    print(f"ratio to simulated time: {best_all / duration_s:.2e}")


def study(runs: int, seed: int) -> None:
    configs = {
        "pooled (default)": ObserverConfig(),
        "pooled, paper CI": ObserverConfig(ci_overdispersion=False),
        "paper": ObserverConfig(speed_average="paper"),
        "paper, paper CI": ObserverConfig(speed_average="paper", ci_overdispersion=False),
    }
    t = time.perf_counter()
    res = estimator_study(seed, runs, configs)
    n = len(next(iter(res.values())).ratio)
    print(f"{n} link-runs ({runs} runs x 40 links, 15 min, shuttle 3.5 m/s, walkers "
          f"N(1.5, 0.4) on [0.5, 2.5] m/s, 1.62/min), {time.perf_counter() - t:.0f} s")
    print(f"{'rule':<20} {'mean(l^/l)-1':>13} {'SE':>7} {'90% coverage':>13}")
    for k, r in res.items():
        print(f"{k:<20} {r.bias:>+13.4f} {r.bias_se:>7.4f} {r.coverage:>13.4f}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=3600.0)
    p.add_argument("--vehicles", type=int, default=1)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--study", action="store_true")
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    if a.study:
        study(a.runs, a.seed)
    else:
        bench(a.duration, a.vehicles, a.repeat)


if __name__ == "__main__":
    main()
