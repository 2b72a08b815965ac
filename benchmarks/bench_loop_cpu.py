"""Where a run's CPU time goes: SUMO's own steps, the loop's Python per step, the rest.

CPU time (``time.thread_time``) of one ``simulate()`` of the default campus (oracle
perception) split into SUMO's steps (``simulationStep`` alone), the loop's Python around them
(per step) and everything outside the loop (SUMO start, inputs, counters, tripinfo, oracle
batches). CPU time rather than wall time: on a machine shared with other jobs wall times
swing by a factor of two, CPU times by a few percent. Variants, alternating:

- ``full``: the run as it is, stepping through the compiled stepper (:mod:`sumo_net.stepper`;
  SUMO's share is the thread's CPU time inside its steps, measured by the stepper itself);
- ``python reads``: the run with the stepper off, every read through libsumo's Python API;
- ``no-perception``: the Python reads without the context subscription and perception (what
  the persons near the shuttle cost there: SUMO computing the subscription, libsumo
  converting it, the oracle keeping it);
- ``stepping``: the same SUMO inputs stepped alone (no shuttle, no controller), the baseline
  of ``bench_run.py``.

    python benchmarks/bench_loop_cpu.py [--duration 1800] [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)

import campus_scenario.cosim as cosim
import campus_scenario.sumo_files as sumo_files
import sumo_net.session as session
from campus_scenario.config import load_scenario, replace
from campus_scenario.oracle import OraclePerception
from campus_scenario.scenario_pipeline import run_pipeline
from sumo_net import stepper
from sumo_net.net_reader import load_network


class _Meter:
    """Accumulates the CPU time of SUMO's steps and of the loop while installed."""

    def __init__(self) -> None:
        self.step = 0.0
        self.loop = 0.0
        self.steps = 0

    def install(self, perception: bool = True) -> list:
        undo = []
        meter = self
        step, run = session.SumoSession.step, cosim.CoSimulation.run

        def timed_step(s):
            raw = s._step

            def inner(x, raw=raw):
                t0 = time.thread_time()
                r = raw(x)
                meter.step += time.thread_time() - t0
                meter.steps += 1
                return r

            s._step = inner
            try:
                return step(s)
            finally:
                s._step = raw

        def timed_run(loop, *a, **k):
            t0 = time.thread_time()
            try:
                return run(loop, *a, **k)
            finally:
                meter.loop += time.thread_time() - t0

        session.SumoSession.step = timed_step
        cosim.CoSimulation.run = timed_run
        undo += [(session.SumoSession, "step", step), (cosim.CoSimulation, "run", run)]
        if not perception:
            sub, near = session.SumoSession.subscribe_persons_near, session.SumoSession.persons_near
            obs = OraclePerception.observe
            session.SumoSession.subscribe_persons_near = lambda s, vid, r: None
            session.SumoSession.persons_near = lambda s, vid: session.NOBODY
            OraclePerception.observe = lambda p, t, vid, pose, persons: None
            undo += [(session.SumoSession, "subscribe_persons_near", sub),
                     (session.SumoSession, "persons_near", near),
                     (OraclePerception, "observe", obs)]
        return undo


def measure(cfg, net, variant: str, workdir: Path) -> dict:
    compiled = variant == "full"
    os.environ[stepper.SWITCH] = "on" if compiled else "off"
    mod = stepper.load() if compiled else None
    if compiled and mod is None:
        raise SystemExit(f"the compiled stepper is not available: {stepper.why_not}")
    m = _Meter()
    undo = m.install(perception=variant != "no-perception")
    if mod is not None:
        mod.measure_cpu(True)
    try:
        c0 = time.thread_time()
        sim = run_pipeline(cfg, workdir, net=net, observer_configs={}).sim
        total = time.thread_time() - c0
    finally:
        for obj, name, fn in undo:
            setattr(obj, name, fn)
        if mod is not None:
            mod.measure_cpu(False)
    assert sim.compiled_stepper == compiled
    if compiled:  # the stepper's own count of SUMO's steps (the session's reset it at start)
        m.step = mod.cpu_seconds()
        m.steps = round((cfg.warmup_s + cfg.duration_s) / cfg.step_s)
    return {"total": total, "step": m.step, "loop_py": m.loop - m.step,
            "outside": total - m.loop, "steps": m.steps}


def stepping(cfg, net, workdir: Path) -> dict:
    """SUMO stepping alone over the run's own inputs (CPU of the steps and of the start)."""
    routes = cosim.resolve_routes(net, cfg.demand)
    net_copy, rou, add, _ = sumo_files.write_sumo_files(cfg, net, routes, workdir, 12345)
    n = round((cfg.warmup_s + cfg.duration_s) / cfg.step_s)
    c0 = time.thread_time()
    with session.SumoSession(net_copy, routes=[rou], additional=[add], step_s=cfg.step_s,
                             seed=12345, options=[*sumo_files.SUMO_OPTIONS]) as s:
        c1 = time.thread_time()
        for _ in range(n):
            s._step(0.0)
        c2 = time.thread_time()
    return {"total": time.thread_time() - c0, "step": c2 - c1, "loop_py": 0.0,
            "outside": (c1 - c0) + (time.thread_time() - c2), "steps": n}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=1800.0, help="measured s")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=a.duration)
    net = load_network(cfg.map_path(base))
    variants = ("full", "python reads", "no-perception", "stepping")
    res: dict[str, list[dict]] = {v: [] for v in variants}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(a.repeats):
            for v in variants:
                wd = Path(tmp) / f"{v}{k}"
                res[v].append(stepping(cfg, net, wd) if v == "stepping"
                              else measure(cfg, net, v, wd))
    print(f"default campus, oracle, {a.duration:g} s (+{cfg.warmup_s:g} s warm-up); CPU s, "
          f"medians of {a.repeats} alternating repeats:")
    print(f"  {'variant':14s} {'total':>7s} {'SUMO steps':>10s} {'loop Python':>11s} "
          f"{'us/step':>8s} {'outside':>8s} {'total/stepping':>15s}")
    base_total = statistics.median(r["total"] for r in res["stepping"])
    for v in variants:
        med = {key: statistics.median(r[key] for r in res[v]) for key in res[v][0]}
        print(f"  {v:14s} {med['total']:7.2f} {med['step']:10.2f} {med['loop_py']:11.2f} "
              f"{med['loop_py'] / med['steps'] * 1e6:8.1f} {med['outside']:8.2f} "
              f"{med['total'] / base_total:15.2f}")
    print("  (loop Python includes about 1 us/step of this benchmark's own timing)")


if __name__ == "__main__":
    main()
