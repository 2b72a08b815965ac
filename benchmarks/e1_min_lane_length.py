"""Shortest lane on which SUMO's E1 loop with ``detectPersons`` counts every walker.

Builds (netconvert) a footway A - B - C - D whose middle lane B->C is squeezed between the
walkingareas of two three-way junctions, for a range of junction spacings, sends Poisson walkers
A -> D over it (the project's default walker vType: N(1.5, 0.4) m/s truncated to
[0.75, 2.5]; striping model without dawdling; 0.1 s steps, as in a campus run) and compares
the loop's count (middle of the lane, walkForward) with the walkers that crossed the lane.
Prints one row per lane length.

    python benchmarks/e1_min_lane_length.py [--walkers 400] [--seed 1] [--step 0.1]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import _tree  # noqa: F401  (this tree's code first on sys.path)

from sumo_net.build import sumo_binary, sumo_env

SPACINGS_M = (3.05, 3.1, 3.15, 3.2, 3.25, 3.3, 3.35, 3.4, 3.45, 3.5, 3.6, 3.8, 4.0, 5.0, 8.0)


def build(tmp: Path, d: float) -> tuple[Path, float]:
    (tmp / "e.nod.xml").write_text(
        f"""<nodes><node id="A" x="0" y="0"/><node id="B" x="40" y="0"/>
<node id="C" x="{40 + d}" y="0"/><node id="D" x="{80 + d}" y="0"/>
<node id="S" x="40" y="-30"/><node id="N" x="{40 + d}" y="30"/></nodes>""")
    (tmp / "e.edg.xml").write_text(
        """<edges><edge id="AB" from="A" to="B" allow="pedestrian" width="3"/>
<edge id="BC" from="B" to="C" allow="pedestrian" width="3"/>
<edge id="CD" from="C" to="D" allow="pedestrian" width="3"/>
<edge id="BS" from="B" to="S" allow="pedestrian" width="3"/>
<edge id="CN" from="C" to="N" allow="pedestrian" width="3"/></edges>""")
    net = tmp / "e.net.xml"
    subprocess.run([str(sumo_binary("netconvert")), "-n", str(tmp / "e.nod.xml"), "-e",
                    str(tmp / "e.edg.xml"), "--walkingareas", "--no-warnings", "-o", str(net)],
                   check=True, capture_output=True, env=sumo_env())
    lane = next(el for el in ET.parse(net).getroot().iter("lane") if el.get("id") == "BC_0")
    return net, float(lane.get("length"))


def run(tmp: Path, net: Path, length: float, walkers: int, seed: int,
        step_s: float = 0.1) -> tuple[int, int]:
    import libsumo

    rate = 0.5  # walkers per second
    (tmp / "w.rou.xml").write_text(f"""<routes>
<vType id="walker" vClass="pedestrian" length="0.215" desiredMaxSpeed="1.5"
       speedFactor="normc(1,0.2667,0.5,1.6667)" maxSpeed="2.525"/>
<personFlow id="f" type="walker" begin="0" end="{walkers / rate:g}" period="exp({rate})">
  <walk edges="AB BC CD"/>
</personFlow></routes>""")
    (tmp / "d.add.xml").write_text(f"""<additional>
<inductionLoop id="e1" lane="BC_0" pos="{length / 2:.3f}" period="100000" file="e1.out.xml"
               detectPersons="walkForward"/></additional>""")
    libsumo.start(["sumo", "-n", str(net), "-r", str(tmp / "w.rou.xml"), "-a",
                   str(tmp / "d.add.xml"), "--step-length", f"{step_s:g}", "--seed", str(seed),
                   "--pedestrian.model", "striping", "--pedestrian.striping.dawdling", "0",
                   "--no-step-log", "--no-warnings", "--end", f"{walkers / rate + 200:g}"])
    crossed: set[str] = set()
    while libsumo.simulation.getMinExpectedNumber() > 0:
        libsumo.simulationStep()
        for pid in libsumo.person.getIDList():
            if libsumo.person.getRoadID(pid) in ("CD", ":C_w0"):
                crossed.add(pid)
    libsumo.close()
    counted = sum(int(el.get("nVehContrib", "0"))
                  for el in ET.parse(tmp / "e1.out.xml").getroot().iter("interval"))
    return counted, len(crossed)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--walkers", type=int, default=400)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--step", type=float, default=0.1, help="SUMO step (s)")
    ap.add_argument("--spacings", help="comma-separated junction spacings (m)")
    args = ap.parse_args()
    print(f"{'spacing_m':>9} {'lane_m':>7} {'counted':>7} {'crossed':>7} {'ratio':>6}")
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        spacings = ([float(x) for x in args.spacings.split(",")] if args.spacings
                    else SPACINGS_M)
        for d in spacings:
            net, length = build(tmp, d)
            counted, crossed = run(tmp, net, length, args.walkers, args.seed, args.step)
            print(f"{d:9.1f} {length:7.2f} {counted:7d} {crossed:7d} "
                  f"{counted / max(crossed, 1):6.3f}", flush=True)


if __name__ == "__main__":
    main()
