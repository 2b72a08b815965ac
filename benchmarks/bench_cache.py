"""SUMO's own steps inside ``campus-mod run`` against the same steps with nothing between them,
counted by callgrind's cache simulation (instructions and L1 misses, not seconds).

The run (oracle perception, default campus) is simulated once to export its scenario
(``sumo/scenario.sumocfg``: the run replayed, shuttle included). Then, under ``valgrind
--tool=callgrind --cache-sim=yes``, side by side on the two cores:

- the run again (same seed, so the same simulation);
- libsumo stepping the exported scenario, with only the call of the step between two steps.

Both report ``libsumo::Simulation::step`` inclusive of what it calls: instructions (Ir), L1
instruction-cache misses (I1mr) and L1 data read misses (D1mr). Counts do not depend on the
machine's load, so one run of each says what a noisy minute cannot: how much more work SUMO
does in the run, and how much of its code and data the loop's Python evicts between steps.
callgrind's caches are a model (32 KB 8-way L1s of 64-byte lines here): its misses say where
the real ones are, not what they cost.

    python benchmarks/bench_cache.py [--duration 300]

Needs valgrind (Debian's ``valgrind``); takes about 7 minutes for 300 s on 2 cores.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)

ROOT = Path(__file__).resolve().parents[1]
#: callgrind's events, in its output's order, that this benchmark reports.
EVENTS = ("Ir", "I1mr", "D1mr")
#: The function whose inclusive cost is SUMO's step.
STEP = "libsumo::Simulation::step(double)"

#: libsumo stepping the exported scenario with nothing between its steps.
BARE = Path(__file__).with_name("_bare_step.py")


def step_costs(profile: Path) -> dict[str, int]:
    """Inclusive :data:`EVENTS` of :data:`STEP` in a callgrind profile."""
    out = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(profile)],
                         capture_output=True, text=True, check=True).stdout
    events = re.search(r"^Events shown:\s+(.+)$", out, re.M)
    if events is None:
        raise SystemExit(f"{profile}: callgrind_annotate printed no 'Events shown' line")
    names = events.group(1).split()
    for line in out.splitlines():
        if STEP in line:
            values = [int(v.replace(",", "")) for v in re.findall(r"([\d,]+) \(", line)]
            return {e: values[names.index(e)] for e in EVENTS}
    raise SystemExit(f"{profile}: no {STEP} in the profile (is libsumo built with symbols?)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=300.0, help="measured s")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        raise SystemExit("valgrind is not installed (Debian: apt-get install valgrind)")
    run = [sys.executable, "-m", "campus_scenario.cli", "run", "--duration", f"{a.duration:g}",
           "--seed", str(a.seed), "--quiet"]
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        subprocess.run([*run, "--out", str(t / "export")], cwd=ROOT, check=True,
                       stdout=subprocess.DEVNULL)
        grind = ["valgrind", "--tool=callgrind", "--cache-sim=yes"]
        procs = {
            "the run": subprocess.Popen(
                [*grind, f"--callgrind-out-file={t / 'run.cg'}", *run, "--out",
                 str(t / "again")], cwd=ROOT, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL),
            "libsumo stepping alone": subprocess.Popen(
                [*grind, f"--callgrind-out-file={t / 'bare.cg'}", sys.executable, str(BARE),
                 str(t / "export" / "sumo")],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL),
        }
        for name, p in procs.items():
            if p.wait() != 0:
                raise SystemExit(f"{name} under valgrind failed (exit {p.returncode})")
        run_c, bare_c = step_costs(t / "run.cg"), step_costs(t / "bare.cg")
    print(f"SUMO's steps ({STEP}, inclusive), {a.duration:g} s + warm-up, seed {a.seed}:")
    print(f"  {'':24s} {'the run':>16s} {'stepping alone':>16s} {'ratio':>7s}")
    for e, label in zip(EVENTS, ("instructions", "L1 instruction misses",
                                 "L1 data read misses"), strict=True):
        print(f"  {label:24s} {run_c[e]:16,d} {bare_c[e]:16,d} {run_c[e] / bare_c[e]:7.3f}")


if __name__ == "__main__":
    main()
