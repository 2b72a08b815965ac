"""campus-mod run (oracle perception) against SUMO stepping alone, side by side.

Baseline: the same generated SUMO inputs (net, Poisson demand, E1 counters) stepped by libsumo
with no controller work. Measured: ``simulate()`` of the same scenario, i.e. shuttle control,
event-driven ground truth, poses and oracle perception from a context subscription. Runs
alternate (baseline, run, baseline, run, ...) so machine noise hits both; medians are quoted.

    python benchmarks/bench_run.py --duration 3600 --repeats 3
    python benchmarks/bench_run.py --duration 3600 --repeats 3 --perception fusion
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from campus_scenario.config import load_scenario, replace
from campus_scenario.cosim import SUMO_OPTIONS, write_sumo_files
from campus_scenario.demand import resolve_routes
from campus_scenario.pipeline import run_pipeline
from sumo_net.network import load_network
from sumo_net.session import SumoSession


def stepping_only(cfg, net, workdir: Path, seed: int, detectors: bool = True) -> float:
    routes = resolve_routes(net, cfg.demand)
    net_copy, rou, add, _ = write_sumo_files(cfg, net, routes, workdir, seed)
    n = round((cfg.warmup_s + cfg.duration_s) / cfg.step_s)
    t0 = time.perf_counter()
    with SumoSession(net_copy, routes=[rou], additional=[add] if detectors else [],
                     step_s=cfg.step_s, seed=seed,
                     options=[*SUMO_OPTIONS, "--end",
                              f"{cfg.warmup_s + cfg.duration_s:g}"]) as s:
        for _ in range(n):
            s.step()
    return time.perf_counter() - t0


def full_run(cfg, net, workdir: Path) -> tuple[float, int, int]:
    """The pipeline's simulation (perception included), without estimation."""
    t0 = time.perf_counter()
    res = run_pipeline(cfg, workdir, net=net, observer_configs={}).sim
    return time.perf_counter() - t0, len(res.tracks), res.truth_polls


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=1800.0, help="simulated seconds")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--perception", choices=["oracle", "fusion"], default="oracle")
    a = ap.parse_args()
    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=a.duration,
                  perception=replace(cfg.perception, mode=a.perception))
    net = load_network(cfg.map_path(base))
    base_t, bare_t, run_t = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(a.repeats):
            base_t.append(stepping_only(cfg, net, Path(tmp) / f"b{k}", 12345))
            bare_t.append(stepping_only(cfg, net, Path(tmp) / f"n{k}", 12345, detectors=False))
            t, rows, polls = full_run(cfg, net, Path(tmp) / f"r{k}")
            run_t.append(t)
            print(f"repeat {k}: stepping {base_t[-1]:.2f} s (no detectors {bare_t[-1]:.2f} s), "
                  f"campus-mod run {t:.2f} s ({rows} track rows, {polls} truth polls)")
    mb, mn, mr = (statistics.median(x) for x in (base_t, bare_t, run_t))
    print(f"\n{a.duration:.0f} measured s (+{cfg.warmup_s:.0f} s warm-up in both), "
          f"{len(net.links)} links, step {cfg.step_s} s; medians of {a.repeats}:")
    print(f"  SUMO stepping alone (net + demand + E1 counters): {mb:7.2f} s")
    print(f"  SUMO stepping alone (net + demand, no detectors): {mn:7.2f} s")
    print(f"  campus-mod run, {a.perception} perception:{' ' * (15 - len(a.perception))}"
          f"{mr:7.2f} s")
    print(f"  ratio run / stepping: {mr / mb:.2f}   (vs no detectors: {mr / mn:.2f})")
    print(f"  real-time factor of the run: {(a.duration + cfg.warmup_s) / mr:.0f}x "
          f"(perception runs only after the warm-up: {a.duration / mr:.0f}x per measured s)")


if __name__ == "__main__":
    main()
