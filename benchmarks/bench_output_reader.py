"""SUMO output reading: :func:`sumo_net.output_reader.attributes` against sumolib's parsers.

    python benchmarks/bench_output_reader.py [OUT_DIR] [--repeats N]

OUT_DIR is the output folder of ``campus-mod run`` (SUMO's files are in ``OUT_DIR/sumo``:
``tripinfo.out.xml`` and the E1 detectors' ``counters.out.xml``); without it the script first
runs ``campus-mod run --duration 600`` into a temporary folder. Each reader reads exactly what
the run reads (``campus_scenario.cosim.realised_walk_speeds``: ``walk`` duration and
routeLength; ``campus_scenario.counters.read_counts``: ``interval`` id, begin, nVehContrib);
the script checks that every reader returns the same values and prints the median wall time
of the repeats and its ratio to ``attributes``:

- ``sumolib.xml.parse_fast`` (``sumolib.output.parse_fast`` is the same function): a regular
  expression per line, attributes in the file's order, values not unescaped;
- ``sumolib.xml.parse``: ElementTree's iterparse, one compound object per element.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import _tree  # noqa: F401  (this tree's code first on sys.path)
import sumolib

from sumo_net.output_reader import attributes

Reader = Callable[[Path], list[tuple[str, ...]]]


def _walks_ours(path: Path) -> list[tuple[str, ...]]:
    return list(attributes(path, "walk", ("duration", "routeLength"), "0"))


def _walks_parse_fast(path: Path) -> list[tuple[str, ...]]:
    return [(r.duration, r.routeLength)
            for r in sumolib.xml.parse_fast(str(path), "walk", ["duration", "routeLength"])]


def _walks_parse(path: Path) -> list[tuple[str, ...]]:
    return [(w.duration or "0", w.routeLength or "0") for w in sumolib.xml.parse(str(path), "walk")]


def _intervals_ours(path: Path) -> list[tuple[str, ...]]:
    return list(attributes(path, "interval", ("id", "begin", "nVehContrib")))


def _intervals_parse_fast(path: Path) -> list[tuple[str, ...]]:
    # parse_fast wants the attributes in the order SUMO writes them (begin before id)
    return [(r.id, r.begin, r.nVehContrib) for r in
            sumolib.xml.parse_fast(str(path), "interval", ["begin", "id", "nVehContrib"])]


def _intervals_parse(path: Path) -> list[tuple[str, ...]]:
    return [(i.id or "", i.begin or "", i.nVehContrib or "")
            for i in sumolib.xml.parse(str(path), "interval")]


CASES: dict[str, tuple[str, dict[str, Reader]]] = {
    "tripinfo walk": ("tripinfo.out.xml", {
        "attributes": _walks_ours, "sumolib.xml.parse_fast": _walks_parse_fast,
        "sumolib.xml.parse": _walks_parse}),
    "E1 interval": ("counters.out.xml", {
        "attributes": _intervals_ours, "sumolib.xml.parse_fast": _intervals_parse_fast,
        "sumolib.xml.parse": _intervals_parse}),
}


def _median_s(reader: Reader, path: Path, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        reader(path)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir", nargs="?", type=Path, help="output folder of campus-mod run")
    ap.add_argument("--repeats", type=int, default=15, help="timed reads per reader")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out_dir
        if out is None:
            out = Path(tmp) / "run"
            subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--duration",
                            "600", "--out", str(out), "--quiet"], check=True,
                           cwd=Path(__file__).resolve().parents[1])
        for case, (name, readers) in CASES.items():
            path = out / "sumo" / name
            if not path.is_file():
                print(f"{path}: missing (not the output folder of campus-mod run?)")
                return 2
            values = {r: f(path) for r, f in readers.items()}
            ref = values["attributes"]
            for r, v in values.items():
                if v != ref:
                    print(f"{case}: {r} differs from attributes ({len(v)} vs {len(ref)} rows)")
                    return 1
            size = path.stat().st_size / 1e6
            print(f"{case}: {path.name}, {size:.2f} MB, {len(ref)} elements, identical values "
                  f"from all readers; median of {args.repeats}:")
            base = _median_s(readers["attributes"], path, args.repeats)
            for r, f in readers.items():
                t = base if r == "attributes" else _median_s(f, path, args.repeats)
                print(f"  {r:<24} {t * 1e3:8.1f} ms   x{t / base:5.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
