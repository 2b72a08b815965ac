"""Benchmark and study of the moving-observer estimator (`campus-mod estimate`).

    python benchmarks/bench_estimate.py                 # 1 h, 10 Hz oracle-like logs, campus
    python benchmarks/bench_estimate.py --online        # cost of MovingObserver.update per chunk
    python benchmarks/bench_estimate.py --study [--world W] [--runs N] [--duration S]
                                                        # bias, coverage, width per rule x CI

The logs are synthetic (observer.synthetic), so no SUMO is needed. The study's worlds
(parallel 100 m paths, one shuttle per path at 3.5 m/s, walkers at 1.62 persons/min/link):

- ``uniform``: today's world, every walker alone at N(1.5, 0.4) on [0.5, 2.5] m/s;
- ``paces``: each path's mean pace 1.15, 1.5 or 1.85 m/s (sd 0.4, [0.5, 2.5]);
- ``groups``: on group-heavy paths persons arrive in groups of 1/2/3 with probabilities
  0.6/0.3/0.1 (E[S^2]/E[S] = 1.8), elsewhere alone;
- ``stops``: 30 % of walkers stop once for U(10, 60) s;
- ``realistic``: paces, groups and stops together.
Speed class of path p: p % 3 (slow, medium, fast); group-heavy: (p // 3) % 2 == 0.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)
import numpy as np
import pandas as pd

from observer.config import ObserverConfig
from observer.estimate import MovingObserver, estimate_from_logs
from observer.geometry import link_geometry
from observer.interval_rules import INTERVAL_RULES
from observer.logs import read_table
from observer.synthetic import estimator_study, network_logs

CAMPUS = Path(__file__).resolve().parents[1] / "sumo_net" / "maps" / "campus" / "campus.net.xml"
N_PATHS = 20
PACES = (1.15, 1.5, 1.85)
CLASSES = ("slow", "medium", "fast")
GROUP_PROBS = (0.6, 0.3, 0.1)


def _path_of_link(n_paths: int) -> np.ndarray:
    return np.arange(2 * n_paths) // 2


def world(name: str, n_paths: int = N_PATHS) -> dict:
    """Keyword arguments of :func:`observer.synthetic.synthetic_logs` for a world."""
    p = _path_of_link(n_paths)
    kw: dict = {"n_paths": n_paths}
    if name in ("paces", "realistic"):
        kw["link_speed_means_mps"] = np.array(PACES)[p % 3]
    if name in ("groups", "realistic"):
        heavy = (p // 3) % 2 == 0
        kw["group_size_probs"] = np.where(heavy[:, None], np.array(GROUP_PROBS),
                                          np.array([1.0, 0.0, 0.0]))
    if name in ("stops", "realistic"):
        kw["stop_prob"] = 0.3
        kw["stop_duration_s"] = (10.0, 60.0)
    if name not in ("uniform", "paces", "groups", "stops", "realistic"):
        raise SystemExit(f"unknown world {name!r}")
    return kw


def study_configs() -> dict[str, ObserverConfig]:
    """Every exposure rule x interval method (over-dispersion and groups on)."""
    out = {}
    for rule in ("paper", "pooled", "link"):
        for ci in INTERVAL_RULES.names():
            out[f"{rule}/{ci}"] = ObserverConfig(speed_average=rule, interval=ci)
    out["paper/garwood, no phi (the paper)"] = ObserverConfig(
        speed_average="paper", interval="garwood", ci_overdispersion=False, group_distance_m=0)
    out["link/jeffreys, no groups"] = ObserverConfig(interval="jeffreys", group_distance_m=0)
    return out


def study(world_name: str, runs: int, seed: int, duration_s: float, out: Path | None) -> None:
    kw = world(world_name)
    configs = study_configs()
    t = time.perf_counter()
    res = estimator_study(seed, runs, configs, duration_s=duration_s, **kw)
    wall = time.perf_counter() - t
    p = _path_of_link(N_PATHS)
    subsets = {"all": np.ones(2 * N_PATHS, bool)}
    if world_name in ("paces", "realistic"):
        for c, cname in enumerate(CLASSES):
            subsets[cname] = p % 3 == c
    if world_name in ("groups", "realistic"):
        subsets["group-heavy"] = (p // 3) % 2 == 0
        subsets["singles"] = (p // 3) % 2 == 1
    n = len(next(iter(res.values())))
    print(f"world {world_name}: {runs} runs x {2 * N_PATHS} links x {duration_s:.0f} s = {n} "
          f"link-runs, seed {seed}, {wall:.0f} s")
    print(f"{'config':<36} {'subset':<12} {'n':>5} {'bias':>8} {'+-SE':>7} {'coverage':>9} "
          f"{'+-SE':>6} {'width/lam':>10}")
    rows = []
    for name, r in res.items():
        for sname, mask in subsets.items():
            s = r.subset(mask)
            print(f"{name:<36} {sname:<12} {len(s):>5} {s.bias:>+8.4f} {s.bias_se:>7.4f} "
                  f"{s.coverage:>9.3f} {s.coverage_se:>6.3f} {s.mean_width:>10.3f}")
            rows.append({"world": world_name, "config": name, "subset": sname, "n": len(s),
                         "bias": s.bias, "bias_se": s.bias_se, "coverage": s.coverage,
                         "coverage_se": s.coverage_se, "width": s.mean_width})
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        pd.DataFrame(rows).to_csv(out, index=False)
        print(f"wrote {out}")


def bench(duration_s: float, vehicles: int, repeat: int) -> None:
    from sumo_net.net_reader import load_network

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
        core, full = [], []
        for _ in range(repeat):
            t0 = time.perf_counter()
            tracks, poses = read_table(tp), read_table(pp)
            t1 = time.perf_counter()
            geom = link_geometry(net)
            res = estimate_from_logs(net, tracks, poses, ObserverConfig(), geometry=geom)
            t2 = time.perf_counter()
            core.append(t2 - t1)
            full.append(t2 - t0)
    seen = int((res.estimates["exposure_s"] > 0).sum())
    print(f"estimate_from_logs: median {np.median(core):.3f} s (with CSV reading "
          f"{np.median(full):.3f} s) of {repeat}; {res.candidates} candidate windows, "
          f"{len(res.observations)} accepted, {seen}/{len(res.estimates)} links observed")
    print(f"ratio to simulated time: {np.median(full) / duration_s:.2e}")


def online(duration_s: float, chunk_s: float, repeat: int) -> None:
    """Median cost of one update() after t seconds of log, against a batch re-estimate."""
    from sumo_net.net_reader import load_network

    net = load_network(CAMPUS)
    logs = network_logs(np.random.default_rng(0), net, duration_s, vehicles=1)
    geom = link_geometry(net)
    tr, po = logs.tracks, logs.poses
    edges = np.arange(0.0, duration_s + chunk_s, chunk_s)
    obs = MovingObserver(net, geometry=geom)
    per_chunk = []
    for a, b in itertools.pairwise(edges):
        ct = tr[(tr["time_s"] >= a) & (tr["time_s"] < b)]
        cp = po[(po["time_s"] >= a) & (po["time_s"] < b)]
        t0 = time.perf_counter()
        obs.update(ct, cp)
        per_chunk.append((b, time.perf_counter() - t0))
    print(f"online: {len(per_chunk)} updates of {chunk_s:g} s over {duration_s:.0f} s "
          f"(campus, 1 shuttle, 10 Hz)")
    print(f"{'log so far':>12} {'update (median of 10)':>22} {'batch re-estimate':>18} "
          f"{'ratio':>7}")
    for frac in (0.1, 0.25, 0.5, 1.0):
        i = max(9, int(frac * len(per_chunk)) - 1)
        upd = float(np.median([c for _, c in per_chunk[i - 9:i + 1]]))
        end = per_chunk[i][0]
        bt = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            estimate_from_logs(net, tr[tr["time_s"] < end], po[po["time_s"] < end],
                               geometry=geom)
            bt.append(time.perf_counter() - t0)
        b = float(np.median(bt))
        print(f"{end:>10.0f} s {upd * 1e3:>19.1f} ms {b * 1e3:>15.1f} ms {b / upd:>7.1f}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=3600.0)
    p.add_argument("--vehicles", type=int, default=1)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--study", action="store_true")
    p.add_argument("--world", default="uniform")
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", type=Path, default=None, help="study table as CSV")
    p.add_argument("--online", action="store_true")
    p.add_argument("--chunk", type=float, default=1.0, help="online chunk length (s)")
    a = p.parse_args()
    if a.study:
        study(a.world, a.runs, a.seed, a.duration, a.out)
    elif a.online:
        online(a.duration, a.chunk, a.repeat)
    else:
        bench(a.duration, a.vehicles, a.repeat)
    sys.stdout.flush()


if __name__ == "__main__":
    main()
