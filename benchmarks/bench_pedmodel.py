"""SUMO's two pedestrian models side by side: a whole run, and the loop's own Python.

``run`` (default): ``campus-mod run --duration D --pedestrian-model M`` of the default campus,
each a fresh process from this tree (interpreter start, imports, SUMO, the loop, estimation,
every output and figure), alternating striping, nonInteracting, striping, ... Prints each
model's median wall time and CPU time (the child's user + system, which other jobs on a shared
machine disturb less), and the median of the per-pair ratios nonInteracting / striping.

``loop``: ``simulate()`` in-process under one model (default nonInteracting), where the CPU
time goes: SUMO's steps (the compiled stepper's own measure of the thread's CPU time inside
them), SUMO's start, the loop's Python per step, the rest. Variants, alternating: ``single``
(one call per SUMO step, as before the loop took quiet steps in one call) and ``batched``
(the loop's default: steps in which the loop has nothing to do taken in one call,
:meth:`campus_scenario.cosim.CoSimulation.step_compiled`).

    python benchmarks/bench_pedmodel.py run --duration 3600 --pairs 3
    python benchmarks/bench_pedmodel.py run --pairs 3 \
        --writers estimates,truth,tracks,observations,counters,sumo,summary   # no figures
    python benchmarks/bench_pedmodel.py loop --duration 3600 --repeats 3
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)

ROOT = Path(__file__).resolve().parents[1]
MODELS = ("striping", "nonInteracting")


def _child_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def one_run(model: str, duration: float, out: Path, extra: list[str]) -> tuple[float, float]:
    """Wall and CPU time (s) of one ``campus-mod run`` in a fresh process."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    cmd = [sys.executable, "-m", "campus_scenario.cli", "run", "--duration", f"{duration:g}",
           "--pedestrian-model", model, "--quiet", "--out", str(out), *extra]
    c0, t0 = _child_cpu(), time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, env=env, check=True, capture_output=True)
    return time.perf_counter() - t0, _child_cpu() - c0


def bench_runs(duration: float, pairs: int, extra: list[str]) -> None:
    wall: dict[str, list[float]] = {m: [] for m in MODELS}
    cpu: dict[str, list[float]] = {m: [] for m in MODELS}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(pairs):
            for m in MODELS:
                w, c = one_run(m, duration, Path(tmp) / f"{m}{k}", extra)
                wall[m].append(w)
                cpu[m].append(c)
            print(f"  pair {k}: striping {wall['striping'][-1]:.2f} s (CPU "
                  f"{cpu['striping'][-1]:.2f}), nonInteracting {wall['nonInteracting'][-1]:.2f}"
                  f" s (CPU {cpu['nonInteracting'][-1]:.2f})", flush=True)
    print(f"campus-mod run --duration {duration:g} (end to end, fresh process), medians of "
          f"{pairs} alternated pairs; load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores:")
    for m in MODELS:
        print(f"  {m:15s} wall {statistics.median(wall[m]):7.2f} s   CPU "
              f"{statistics.median(cpu[m]):7.2f} s")
    rw = [b / a for a, b in zip(wall["striping"], wall["nonInteracting"], strict=True)]
    rc = [b / a for a, b in zip(cpu["striping"], cpu["nonInteracting"], strict=True)]
    print(f"  ratio nonInteracting / striping: wall {statistics.median(rw):.3f} (median of "
          f"pairs), CPU {statistics.median(rc):.3f}")


def loop_once(model: str, duration: float, batched: bool, tmp: Path) -> dict[str, float]:
    """CPU time split of one simulate() (s), and its steps and loop calls."""
    import campus_scenario.cosim as cosim
    from campus_scenario.config import load_scenario, replace
    from campus_scenario.scenario_pipeline import run_pipeline
    from sumo_net import stepper as stepper_mod

    cfg = load_scenario()[0]
    cfg = replace(cfg, duration_s=duration, sumo=replace(cfg.sumo, pedestrian_model=model))
    mod = stepper_mod.load()
    if mod is None:
        raise SystemExit(f"no compiled stepper: {stepper_mod.why_not}")
    calls = {"n": 0, "loop": 0.0}
    run, quiet = cosim.CoSimulation.run, cosim.CoSimulation._quiet_steps

    def timed_run(self, *a, **k):
        c0 = time.thread_time()
        try:
            return run(self, *a, **k)
        finally:
            calls["loop"] += time.thread_time() - c0

    def counted_quiet(self, *a, **k):
        calls["n"] += 1
        return quiet(self, *a, **k) if batched else 1

    cosim.CoSimulation.run = timed_run
    cosim.CoSimulation._quiet_steps = counted_quiet
    mod.measure_cpu(True)
    try:
        c0 = time.thread_time()
        res = run_pipeline(cfg, tmp, observer_configs={}).sim
        total = time.thread_time() - c0
    finally:
        cosim.CoSimulation.run, cosim.CoSimulation._quiet_steps = run, quiet
        mod.measure_cpu(False)
    sumo = mod.cpu_seconds()
    steps = round((cfg.warmup_s + cfg.duration_s) / cfg.step_s)
    return {"total": total, "sumo_steps": sumo, "loop_python": calls["loop"] - sumo,
            "start_wall": res.sumo_start_wall_s, "rest": total - calls["loop"],
            "steps": steps, "calls": calls["n"]}


def bench_loop(model: str, duration: float, repeats: int) -> None:
    res: dict[str, list[dict[str, float]]] = {"single": [], "batched": []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeats):
            for v in res:
                res[v].append(loop_once(model, duration, v == "batched", Path(tmp) / f"{v}{k}"))
                r = res[v][-1]
                print(f"  {k} {v:8s} total {r['total']:.2f} s CPU: SUMO steps "
                      f"{r['sumo_steps']:.2f}, loop Python {r['loop_python']:.2f}, outside the "
                      f"loop {r['rest']:.2f}; {r['calls']} loop calls for {r['steps']} steps",
                      flush=True)
    print(f"simulate(), {model}, {duration:g} s + warm-up, CPU time (thread), medians of "
          f"{repeats}; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores:")
    med = {v: {key: statistics.median(r[key] for r in rs) for key in rs[0]}
           for v, rs in res.items()}
    for v, m in med.items():
        print(f"  {v:8s} SUMO steps {m['sumo_steps']:6.2f} s  loop Python {m['loop_python']:6.2f}"
              f" s ({1e6 * m['loop_python'] / m['steps']:5.1f} us/step; SUMO "
              f"{1e6 * m['sumo_steps'] / m['steps']:5.1f} us/step)  outside the loop "
              f"{m['rest']:5.2f} s  total {m['total']:6.2f} s  calls/step "
              f"{m['calls'] / m['steps']:.2f}")
    ratio = [b["loop_python"] / a["loop_python"]
             for a, b in zip(res["single"], res["batched"], strict=True)]
    print(f"  loop Python batched / single: {statistics.median(ratio):.3f} (median of pairs); "
          f"total {med['batched']['total'] / med['single']['total']:.3f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", nargs="?", choices=["run", "loop"], default="run")
    ap.add_argument("--duration", type=float, default=3600.0, help="simulated seconds")
    ap.add_argument("--pairs", type=int, default=3, help="run: alternated pairs")
    ap.add_argument("--repeats", type=int, default=3, help="loop: repeats of each variant")
    ap.add_argument("--model", choices=MODELS, default="nonInteracting", help="loop: model")
    ap.add_argument("--perception", choices=["oracle", "fusion"], default="oracle",
                    help="run: perception")
    ap.add_argument("--writers", metavar="NAME,...",
                    help="run: the output writers (default: every output, figures included)")
    a = ap.parse_args()
    if a.what == "run":
        extra = ["--perception", a.perception] + (["--writers", a.writers] if a.writers else [])
        bench_runs(a.duration, a.pairs, extra)
    else:
        bench_loop(a.model, a.duration, a.repeats)


if __name__ == "__main__":
    main()
