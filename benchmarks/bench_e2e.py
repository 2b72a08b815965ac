"""``campus-mod run`` end to end vs plain ``sumo -c`` of the scenario it exported.

Both are whole processes timed from outside (start-up, imports, simulation, outputs): the run
(oracle perception, default campus) and SUMO itself running the exported ``.sumocfg``: the
run replayed, with the same walkers, detectors and duration and the shuttle on the route it
drove (SUMO moves both as the run did). Runs alternate, and the ratio of
medians is printed with both medians beside it. A third process steps that scenario through
libsumo with nothing between its steps, which tells how much slower SUMO's own steps are inside
the run.

The tree's modules are byte-compiled first (``compileall``), as an installed package's are and
as Python does itself on a first run: where ``PYTHONDONTWRITEBYTECODE`` is set (as on this
sandbox) every start would otherwise compile the project's sources again, about 0.1 s that an
installed copy does not pay. ``--no-compile`` measures that case.

    python benchmarks/bench_e2e.py [--duration 1800] [--repeats 3] [--no-compile]
        [--pedestrian-model nonInteracting] [--net FILE.net.xml]
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)

from sumo_net.build import sumo_binary

ROOT = Path(__file__).resolve().parents[1]
#: The project's packages (byte-compiled before the runs, see above).
PACKAGES = ("campus_scenario", "fusion", "observer", "sumo_net")
#: libsumo stepping the exported scenario with nothing between its steps (prints their wall
#: time, s).
BARE = Path(__file__).with_name("_bare_step.py")


def timed(cmd: list[str], cwd: Path) -> tuple[float, float]:
    """Wall time and CPU time (user + system, the process and every child it waited for) of
    one command (s)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=1800.0, help="measured s")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--tree", type=Path, default=ROOT,
                    help="run the code of this checkout (e.g. an earlier commit in a git "
                    "worktree, for a before/after)")
    ap.add_argument("--no-compile", action="store_true",
                    help="do not byte-compile the tree's modules first")
    ap.add_argument("--pedestrian-model", choices=["striping", "nonInteracting"],
                    help="SUMO's pedestrian model of the run (its exported scenario has it too)")
    ap.add_argument("--net", type=Path, metavar="FILE.net.xml",
                    help="run on this network instead of the campus")
    a = ap.parse_args()
    extra = []
    if a.pedestrian_model:
        extra += ["--pedestrian-model", a.pedestrian_model]
    if a.net:
        extra += ["--net", str(a.net.resolve())]
    if not a.no_compile:
        subprocess.run([sys.executable, "-m", "compileall", "-q",
                        *(str(a.tree.resolve() / pkg) for pkg in PACKAGES)], check=True)
    print(f"the tree's bytecode: {'not ' if a.no_compile else ''}compiled before the runs "
          f"(PYTHONDONTWRITEBYTECODE {'set' if sys.flags.dont_write_bytecode else 'not set'} "
          "here)")
    runs, sumos, inner, run_cpu, sumo_cpu, bare = [], [], [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        for _ in range(a.repeats):
            w, c = timed([sys.executable, "-m", "campus_scenario.cli", "run",
                          "--duration", f"{a.duration:g}", "--seed", str(a.seed),
                          "--quiet", "--out", str(out), *extra], a.tree.resolve())
            runs.append(w)
            run_cpu.append(c)
            inner.append(json.loads((out / "summary.json").read_text())["timing_s"])
            w, c = timed([str(sumo_binary("sumo")), "-c", "scenario.sumocfg",
                          "--no-step-log", "true"], out / "sumo")
            sumos.append(w)
            sumo_cpu.append(c)
            bare.append(float(subprocess.run([sys.executable, str(BARE), str(out / "sumo")],
                                             check=True, capture_output=True,
                                             text=True).stdout))
    r, s = statistics.median(runs), statistics.median(sumos)
    sim = statistics.median(t["simulation"] for t in inner)
    step = statistics.median(t["sumo_stepping"] for t in inner)
    print(f"campus-mod run --duration {a.duration:g} (end to end): median {r:.2f} s "
          f"({', '.join(f'{x:.2f}' for x in runs)})")
    print(f"sumo -c of its exported scenario:            median {s:.2f} s "
          f"({', '.join(f'{x:.2f}' for x in sumos)})")
    print(f"ratio end to end: {r / s:.2f}; median of the paired ratios (each run against the "
          f"sumo -c right after it): "
          f"{statistics.median(x / y for x, y in zip(runs, sumos, strict=True)):.2f}")
    rc, sc = statistics.median(run_cpu), statistics.median(sumo_cpu)
    print(f"CPU time (user + system, children included): run {rc:.2f} s, sumo -c {sc:.2f} s, "
          f"ratio {rc / sc:.2f}")
    print(f"inside the run: simulation {sim:.2f} s, of which SUMO's own steps {step:.2f} s "
          f"(loop / stepping {sim / step:.2f}); the rest is start-up, estimation, outputs")
    b = statistics.median(bare)
    paired = statistics.median(t["sumo_stepping"] / x for t, x in zip(inner, bare, strict=True))
    print(f"SUMO's steps in the run {step:.2f} s vs the same scenario stepped by libsumo with "
          f"nothing between its steps {b:.2f} s: {step / b:.2f}; median of the paired ratios "
          f"{paired:.2f}")
    start = statistics.median(t["sumo_start"] for t in inner)
    floor = start + step
    print(f"SUMO's own part of the run (its start {start:.2f} s + its steps, with the context "
          f"subscription and the tripinfo output that sumo -c has not): {floor:.2f} s = "
          f"{floor / s:.2f} x sumo -c; everything of Python's (interpreter start, imports, the "
          f"loop's Python, estimation, outputs) is the other {r - floor:.2f} s "
          f"= {(r - floor) / s:.2f} x sumo -c")


if __name__ == "__main__":
    main()
