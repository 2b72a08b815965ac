"""Running a study: resolve it from the registry, run its tasks, report (the
``campus-mod experiment`` command)."""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
import time
from pathlib import Path
from typing import Any

import pandas as pd

from campus_scenario.config import ScenarioConfig, load_scenario, replace
from campus_scenario.experiments.base import Experiment, column_notes
from campus_scenario.experiments.studies import STUDIES
from campus_scenario.task_batch import Task, collect, run_tasks
from observer.io import write_csv
from sumo_net.errors import InputError


def get_experiment(name: str) -> Experiment:
    """The study called ``name`` (see :data:`~campus_scenario.experiments.studies.STUDIES`)."""
    if name not in STUDIES:
        raise InputError(f"unknown experiment {name!r}; known: {', '.join(STUDIES)}")
    module, attr = STUDIES[name].split(":")
    return getattr(importlib.import_module(module), attr)


def default_out(name: str, quick: bool, scenario: ScenarioConfig | None = None,
                pedestrian_model: str | None = None) -> Path:
    """``experiments/NAME[-SCENARIO][-MODEL][-quick]`` (``MODEL``: a pedestrian model asked
    for on the command line other than striping, so that its runs never resume into, or
    mix with, those of the default model)."""
    tag = f"-{scenario.name}" if scenario is not None else ""
    if pedestrian_model and pedestrian_model != "striping":
        tag += f"-{pedestrian_model}"
    return Path("experiments") / (name + tag + ("-quick" if quick else ""))


def experiment_task(task: Task) -> pd.DataFrame:
    """Run one task (top level: it is pickled to worker processes or Dask workers)."""
    return get_experiment(task["experiment"]).run(task)


def run_experiment(name: str, runs: int | None = None, workers: int | None = None,
                   scheduler: str | None = None, quick: bool = False,
                   out: Path | None = None, progress: bool | None = None,
                   scenario: ScenarioConfig | None = None) -> tuple[Path, Any]:
    """Run (or resume) one experiment and write its table, figures and summary."""
    exp = get_experiment(name)
    n = runs or (min(exp.default_runs, 3) if quick else exp.default_runs)
    out = out or default_out(name, quick, scenario)
    tasks = exp.tasks(n, quick, scenario)
    report = run_tasks(experiment_task, tasks, out / "runs", workers=workers,
                       scheduler=scheduler, label=name, progress=progress)
    where = f"dask {scheduler}" if scheduler else f"{workers or os.cpu_count()} local workers"
    batches = _log_batch(out / "batches.csv", report, where)
    df = collect(out / "runs", tasks)
    if df.empty and report.interrupted:
        return out, report  # nothing to report on yet
    if df.empty:
        raise InputError(f"{out / 'runs'}: no run finished (see the *.error.txt files)")
    write_csv(df, out / "results.csv")
    body = exp.report(df, out, tasks, quick)
    finished = df["run"].nunique() if "run" in df else len(tasks)
    worked = batches[(batches["runs_done"] > 0) | (batches["failed"] > 0)]
    parts = "; ".join(f"{r.runs_done} runs in {r.wall_s:.0f} s on {r.where}"
                      for r in worked.itertuples())
    head = (f"# experiment `{name}`{' (quick)' if quick else ''}\n\n"
            f"{finished} of {len(tasks)} runs finished; {len(report.failed)} failed this time. "
            f"Wall time {worked['wall_s'].sum():.0f} s in {len(worked)} invocation(s) "
            f"that ran something ({parts or 'none'}).")
    notes = column_notes(body)
    (out / "summary.md").write_text(head + "\n\n" + body + ("\n\n" + notes if notes else "")
                                    + "\n")
    return out, report


def _log_batch(path: Path, report: Any, where: str) -> pd.DataFrame:
    """Append this invocation to ``batches.csv`` (runs done, failed, wall time) and return
    the whole log: a resumed study's wall time is the sum over its invocations."""
    row = pd.DataFrame([{"finished_at": time.strftime("%Y-%m-%dT%H:%M:%S"),
                         "runs_done": report.done, "failed": len(report.failed),
                         "skipped": report.skipped, "wall_s": round(report.wall_s, 1),
                         "where": where}])
    old = pd.read_csv(path) if path.is_file() else None
    log = pd.concat([old, row], ignore_index=True) if old is not None else row
    write_csv(log, path)
    return log




def _raise_interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def experiment_command(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod experiment``.

    SIGTERM and SIGHUP stop a study like Ctrl-C: running simulations are ended, every run
    already finished stays in ``OUT/runs/``, and rerunning the same command resumes.
    """
    scenario = None
    if getattr(args, "scenario", None):
        from campus_scenario.run_command import preflight

        scenario, base = load_scenario(args.scenario)
        preflight(scenario, base)  # the map, the scenario and the resource budget, up front
    model = getattr(args, "pedestrian_model", None)
    out = Path(args.out) if args.out else default_out(args.name, args.quick, scenario, model)
    if model:
        scenario = scenario if scenario is not None else load_scenario()[0]
        scenario = replace(scenario, sumo=replace(scenario.sumo, pedestrian_model=model))
    print(f"campus-mod: experiment {args.name}: writing to {out}/", file=sys.stderr,
          flush=True)
    saved = {s: signal.signal(s, _raise_interrupt) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        out, report = run_experiment(args.name, runs=args.runs, workers=args.workers,
                                     scheduler=args.scheduler, quick=args.quick, out=out,
                                     scenario=scenario)
    finally:
        for s, h in saved.items():
            signal.signal(s, h)
    if (out / "summary.md").is_file():
        print((out / "summary.md").read_text())
    if report.interrupted:
        print(f"campus-mod: interrupted; {report.done} run(s) finished this time are kept in "
              f"{out / 'runs'}/; rerun the same command to resume", file=sys.stderr)
        return 130
    if report.failed:
        print(f"campus-mod: {len(report.failed)} run(s) failed; errors in "
              f"{out / 'runs'}/*.error.txt; rerun the same command to retry them",
              file=sys.stderr)
        return 1
    return 0
