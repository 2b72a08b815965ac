"""campus-mod run (oracle perception) against SUMO stepping alone, side by side.

Baseline: the same generated SUMO inputs (net, Poisson demand, E1 counters) stepped by libsumo
with no controller work. Measured: ``simulate()`` of the same scenario, i.e. shuttle control,
event-driven ground truth, poses and oracle perception from a context subscription. Runs
alternate (baseline, run, baseline, run, ...) so machine noise hits both; medians are quoted,
and the median of the per-repeat ratios (each run against the baseline right before it).

    python benchmarks/bench_run.py --duration 3600 --repeats 3
    python benchmarks/bench_run.py --duration 3600 --repeats 3 --perception fusion
    python benchmarks/bench_run.py --duration 3600 --repeats 3 --net A.net.xml --net B.net.xml

With ``--net`` (repeatable) the scenario runs on each given network in turn (e.g. imported
OpenStreetMap extracts of growing size), and a last table shows how the wall time per
simulated hour of SUMO's stepping and of the run grows with the total path length.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)
import numpy as np

from campus_scenario.config import load_scenario, replace
from campus_scenario.demand import resolve_routes
from campus_scenario.scenario_map import scenario_network
from campus_scenario.scenario_pipeline import run_pipeline
from campus_scenario.sumo_files import sumo_options, write_sumo_files
from sumo_net.session import SumoSession


def stepping_only(cfg, net, workdir: Path, seed: int, detectors: bool = True) -> float:
    routes = resolve_routes(net, cfg.demand)
    net_copy, rou, add, _ = write_sumo_files(cfg, net, routes, workdir, seed)
    n = round((cfg.warmup_s + cfg.duration_s) / cfg.step_s)
    t0, c0 = time.perf_counter(), time.process_time()
    with SumoSession(net_copy, routes=[rou], additional=[add] if detectors else [],
                     step_s=cfg.step_s, seed=seed,
                     options=[*sumo_options(cfg.sumo.pedestrian_model), "--end",
                              f"{cfg.warmup_s + cfg.duration_s:g}"]) as s:
        for _ in range(n):
            s.step()
    return time.perf_counter() - t0, time.process_time() - c0


def full_run(cfg, net, workdir: Path) -> tuple[float, float, int, int]:
    """The pipeline's simulation (perception included), without estimation: wall and CPU
    time (s), track rows, truth polls."""
    t0, c0 = time.perf_counter(), time.process_time()
    res = run_pipeline(cfg, workdir, net=net, observer_configs={}).sim
    return (time.perf_counter() - t0, time.process_time() - c0, len(res.tracks),
            res.truth_polls)


def bench_net(cfg, net, repeats: int, tmp: Path, label: str) -> dict:
    """Medians of ``repeats`` alternating stepping-only / bare-stepping / run measurements."""
    base_t, bare_t, run_t, base_c, run_c = [], [], [], [], []
    for k in range(repeats):
        w, c = stepping_only(cfg, net, tmp / f"{label}b{k}", 12345)
        base_t.append(w)
        base_c.append(c)
        bare_t.append(stepping_only(cfg, net, tmp / f"{label}n{k}", 12345, detectors=False)[0])
        t, c, rows, polls = full_run(cfg, net, tmp / f"{label}r{k}")
        run_t.append(t)
        run_c.append(c)
        print(f"  repeat {k}: stepping {base_t[-1]:.2f} s (no detectors {bare_t[-1]:.2f} s), "
              f"campus-mod run {t:.2f} s ({rows} track rows, {polls} truth polls); CPU "
              f"stepping {base_c[-1]:.2f} s, run {run_c[-1]:.2f} s", flush=True)
    return {"stepping": statistics.median(base_t), "bare": statistics.median(bare_t),
            "run": statistics.median(run_t), "stepping_cpu": statistics.median(base_c),
            "run_cpu": statistics.median(run_c),
            "paired": statistics.median(r / b for r, b in zip(run_t, base_t, strict=True))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=1800.0, help="simulated seconds")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--perception", choices=["oracle", "fusion"], default="oracle")
    ap.add_argument("--pedestrian-model", choices=["striping", "nonInteracting"],
                    default="striping", help="SUMO's pedestrian model (both sides)")
    ap.add_argument("--net", action="append", type=Path, metavar="FILE.net.xml",
                    help="run the scenario on this network instead of its own (repeatable: "
                    "one block per network, then the scaling with total path length)")
    a = ap.parse_args()
    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=a.duration,
                  perception=replace(cfg.perception, mode=a.perception),
                  sumo=replace(cfg.sumo, pedestrian_model=a.pedestrian_model))
    nets = [(p.name, replace(cfg, map=str(p.resolve()))) for p in a.net] if a.net else \
        [(cfg.map, cfg)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (name, c) in enumerate(nets):
            net = scenario_network(c, base)
            print(f"{name}: {len(net.links)} links, total path length "
                  f"{net.total_path_length_m:.0f} m, {len(net.drive_links)} drive links",
                  flush=True)
            m = bench_net(c, net, a.repeats, Path(tmp), f"n{i}")
            rows.append((name, net, m))
            hours = (a.duration + c.warmup_s) / 3600.0
            print(f"{a.duration:.0f} measured s (+{c.warmup_s:.0f} s warm-up in both), "
                  f"{len(net.links)} links, step {c.step_s} s; medians of {a.repeats}:")
            print(f"  SUMO stepping alone (net + demand + E1 counters): {m['stepping']:7.2f} s")
            print(f"  SUMO stepping alone (net + demand, no detectors): {m['bare']:7.2f} s")
            print(f"  campus-mod run, {a.perception} perception:{' ' * (15 - len(a.perception))}"
                  f"{m['run']:7.2f} s")
            print(f"  ratio run / stepping: {m['run'] / m['stepping']:.2f}   (vs no detectors: "
                  f"{m['run'] / m['bare']:.2f})")
            print(f"  median of the paired ratios (each run against the stepping just before "
                  f"it, which the machine's slow and fast minutes hit alike): {m['paired']:.2f}")
            print(f"  CPU time (what other jobs on the machine disturb less): stepping "
                  f"{m['stepping_cpu']:.2f} s, run {m['run_cpu']:.2f} s, ratio "
                  f"{m['run_cpu'] / m['stepping_cpu']:.2f}")
            print(f"  per simulated hour: run {m['run'] / hours:.1f} s, stepping "
                  f"{m['stepping'] / hours:.1f} s")
            print(f"  real-time factor of the run: {(a.duration + c.warmup_s) / m['run']:.0f}x "
                  f"(perception runs only after the warm-up: {a.duration / m['run']:.0f}x per "
                  "measured s)\n", flush=True)
    if len(rows) > 1:
        hours = (a.duration + cfg.warmup_s) / 3600.0
        print("scaling with total path length (wall s per simulated hour):")
        print(f"  {'network':32s} {'path m':>8s} {'links':>6s} {'stepping':>9s} {'run':>8s} "
              f"{'run/step':>8s} {'run s/km':>9s}")
        for name, net, m in rows:
            km = net.total_path_length_m / 1000.0
            print(f"  {name:32s} {net.total_path_length_m:8.0f} {len(net.links):6d} "
                  f"{m['stepping'] / hours:9.1f} {m['run'] / hours:8.1f} "
                  f"{m['run'] / m['stepping']:8.2f} {m['run'] / hours / km:9.1f}")
        x = np.log([n.total_path_length_m for _, n, _ in rows])
        for key in ("stepping", "run"):
            y = np.log([m[key] for _, _, m in rows])
            print(f"  {key}: wall time ~ (path length)^{np.polyfit(x, y, 1)[0]:.2f}")


if __name__ == "__main__":
    main()
