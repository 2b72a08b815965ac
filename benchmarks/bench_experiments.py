"""Monte Carlo throughput: the same batch of `network` runs with 1 and with 2 local workers.

Each run simulates the default campus (1 h by default) and estimates it with both speed
averages. Prints the wall time of each batch, the speed-up and the wall time per simulated
hour per core.

    python benchmarks/bench_experiments.py --runs 4 --duration 3600
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)

from campus_scenario.experiments.core import experiment_task
from campus_scenario.experiments.network_study import network_tasks
from campus_scenario.task_batch import run_tasks


def batch(workers: int, runs: int, duration_s: float) -> float:
    tasks = network_tasks(runs, quick=False)
    for t in tasks:
        from campus_scenario.config import replace

        t["config"] = replace(t["config"], duration_s=duration_s)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        rep = run_tasks(experiment_task, tasks, Path(tmp), workers=workers, progress=False)
        wall = time.perf_counter() - t0
    assert not rep.failed, rep.failed
    return wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--duration", type=float, default=3600.0, help="measured s per run")
    a = ap.parse_args()
    w1 = batch(1, a.runs, a.duration)
    w2 = batch(2, a.runs, a.duration)
    hours = a.runs * a.duration / 3600.0
    print(f"{a.runs} network runs of {a.duration:.0f} s (+300 s warm-up each)")
    print(f"  1 worker : {w1:7.1f} s   ({w1 / hours:5.1f} s per simulated hour per core)")
    print(f"  2 workers: {w2:7.1f} s   ({2 * w2 / hours:5.1f} s per simulated hour per core)")
    print(f"  speed-up 1 -> 2 workers: {w1 / w2:.2f}x")


if __name__ == "__main__":
    main()
