"""libsumo stepping an exported scenario with nothing between its steps: SUMO's own steps
without a run's work between them, the baseline of ``bench_e2e.py`` and ``bench_cache.py``.

Steps ``DIR/scenario.sumocfg`` from its begin to its end and prints the wall time of the steps
(s). Only libsumo is imported, so under valgrind the profile holds SUMO and the interpreter.

    python benchmarks/_bare_step.py DIR
"""

import os
import re
import sys
import time

import libsumo


def main() -> None:
    os.chdir(sys.argv[1])
    with open("scenario.sumocfg") as f:
        cfg = f.read()
    end = float(re.search(r'<end value="([^"]+)"', cfg).group(1))
    step_s = float(re.search(r'<step-length value="([^"]+)"', cfg).group(1))
    libsumo.start(["sumo", "-c", "scenario.sumocfg", "--no-step-log", "true"])
    step = libsumo._libsumo.simulation_step
    t0 = time.perf_counter()
    for _ in range(round(end / step_s)):
        step(0.0)
    print(time.perf_counter() - t0)
    libsumo.close()


if __name__ == "__main__":
    main()
