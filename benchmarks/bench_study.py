"""``experiment network``: the study's wall time against the sum of its runs' SUMO stepping.

The baseline is measured inside the study itself: every run records the wall time spent in
SUMO's own steps (``sumo_step_s`` in its rows), the floor any run costs. With W workers the
study cannot finish before ``sum(sumo_step_s) / W``; the ratio printed is the study's wall
time over that floor (1.0 would mean no cost but SUMO's). SUMO's starts (loading the network
and the demand, ``sumo_start_s``) are the rest of SUMO's own cost: printed beside it, with the
ratio to starts and steps together. The study runs as one process from
this tree (``python -m campus_scenario.cli experiment network``), timed from outside:
interpreter start, imports, worker start-up, every run, the report and its figure. While it
runs, the resident memory of its process tree is sampled (psutil) for the peak of the
largest process and of the whole tree.

    python benchmarks/bench_study.py --runs 100 --workers 2     # the paper's study, 1 h runs
    python benchmarks/bench_study.py --runs 10 --quick          # 10-minute runs, a quick look
    python benchmarks/bench_study.py --runs 10 --repeats 3      # median of 3 studies
    python benchmarks/bench_study.py --runs 10 --tree ../other  # another checkout's code
    python benchmarks/bench_study.py --runs 100 --pedestrian-model nonInteracting \
        [--scenario campus_scenario/scenarios/realistic.toml]

On a machine shared with other jobs both sides of the ratio slow down (SUMO's step time is
wall time too), but not equally: quote medians, and say how loaded the machine was.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pandas as pd
import psutil

ROOT = Path(__file__).resolve().parents[1]


class TreeMemory:
    """Samples the resident set size of a process and its descendants every ``every_s``."""

    def __init__(self, pid: int, every_s: float = 0.2) -> None:
        self.proc = psutil.Process(pid)
        self.every_s = every_s
        self.peak_one_mb = 0.0
        self.peak_tree_mb = 0.0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                procs = [self.proc, *self.proc.children(recursive=True)]
            except psutil.Error:
                break
            rss = []
            for p in procs:
                try:
                    rss.append(p.memory_info().rss / 2**20)
                except psutil.Error:
                    pass
            if rss:
                self.peak_one_mb = max(self.peak_one_mb, max(rss))
                self.peak_tree_mb = max(self.peak_tree_mb, sum(rss))
            self._stop.wait(self.every_s)

    def __enter__(self) -> TreeMemory:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def study(runs: int, workers: int, quick: bool, out: Path, tree: Path = ROOT,
          extra: tuple[str, ...] = ()) -> dict:
    """One whole study; its wall time, the runs' SUMO stepping, batch wall, memory peaks
    (``extra``: more arguments, e.g. ``--pedestrian-model nonInteracting``)."""
    cmd = [sys.executable, "-m", "campus_scenario.cli", "experiment", "network",
           "--runs", str(runs), "--workers", str(workers), "--out", str(out), *extra]
    if quick:
        cmd.append("--quick")
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=tree, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         text=True)
    with TreeMemory(p.pid) as mem:
        _, err = p.communicate()
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise SystemExit(f"study failed (exit {p.returncode}): {err.strip()[-800:]}")
    df = pd.read_csv(out / "results.csv")
    per_run = df.drop_duplicates("run")
    batch = pd.read_csv(out / "batches.csv")["wall_s"].sum()
    # SUMO's start (loading its inputs), where the tree records it
    start = per_run["sumo_start_s"].sum() if "sumo_start_s" in per_run else float("nan")
    return {"wall": wall, "batch": float(batch), "step_sum": float(per_run["sumo_step_s"].sum()),
            "start_sum": float(start),
            "sim_sum": float(per_run["wall_s"].sum()), "runs": len(per_run),
            "simulated_s": float(per_run["simulated_s"].max()),
            "peak_one_mb": mem.peak_one_mb, "peak_tree_mb": mem.peak_tree_mb}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="10-minute runs instead of 1 h")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--tree", type=Path, default=ROOT,
                    help="run the study with the code of this checkout (e.g. an earlier commit "
                    "in a git worktree, for a before/after)")
    ap.add_argument("--pedestrian-model", choices=["striping", "nonInteracting"],
                    help="SUMO's pedestrian model (default: the scenario's)")
    ap.add_argument("--scenario", type=Path, help="the world to study (a scenario TOML)")
    a = ap.parse_args()
    extra: tuple[str, ...] = ()
    if a.pedestrian_model:
        extra += ("--pedestrian-model", a.pedestrian_model)
    if a.scenario:
        extra += ("--scenario", str(a.scenario.resolve()))
    res = []
    for k in range(a.repeats):
        with tempfile.TemporaryDirectory(prefix="bench-study-") as tmp:
            load = os.getloadavg()[0]
            r = study(a.runs, a.workers, a.quick, Path(tmp) / "study", a.tree.resolve(), extra)
            r["load"] = (load + os.getloadavg()[0]) / 2.0
        res.append(r)
        floor = r["step_sum"] / a.workers
        print(f"  study {k}: wall {r['wall']:.1f} s, SUMO stepping {r['step_sum']:.1f} s in "
              f"{r['runs']} runs (floor {floor:.1f} s on {a.workers} workers), ratio "
              f"{r['wall'] / floor:.3f}; load average ~{r['load']:.1f}", flush=True)
    med = {key: statistics.median(r[key] for r in res) for key in res[0]}
    floor = med["step_sum"] / a.workers
    n = med["runs"]
    print(f"experiment network {' '.join(extra)}, {n:.0f} runs x {med['simulated_s']:.0f} s "
          f"(+ warm-up) on {a.workers} workers; medians of {a.repeats}:")
    print(f"  study wall time (one process, end to end): {med['wall']:8.1f} s")
    print(f"  sum of the runs' SUMO stepping:            {med['step_sum']:8.1f} s "
          f"(/ {a.workers} workers = {floor:.1f} s)")
    print(f"  ratio wall / (stepping / workers):         {med['wall'] / floor:8.3f}")
    print(f"  ratio of the batch alone (runs, no start-up or report): "
          f"{med['batch'] / floor:.3f}")
    whole = (med["step_sum"] + med["start_sum"]) / a.workers
    print(f"  SUMO's starts (loading the inputs, expanding the personFlows): "
          f"{med['start_sum']:.1f} s; wall / ((starts + stepping) / workers): "
          f"{med['wall'] / whole:.3f}")
    print(f"  per run: SUMO stepping {med['step_sum'] / n:.2f} s, the run's simulation "
          f"{med['sim_sum'] / n:.2f} s, everything else "
          f"{(a.workers * med['batch'] - med['sim_sum']) / n:.2f} s")
    print(f"  peak RSS: largest process {med['peak_one_mb']:.0f} MB, whole process tree "
          f"{med['peak_tree_mb']:.0f} MB")


if __name__ == "__main__":
    main()
