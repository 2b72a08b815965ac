"""The files SUMO reads for a run, and the replay of the run: SUMO's side of a scenario.

Before the run, :func:`write_sumo_files` writes into the work folder a copy of the network, the
walkers' routes (:func:`campus_scenario.demand.write_routes_file`), the stationary counters
(:func:`campus_scenario.counters.write_counters`) and a ``scenario.sumocfg``; the loop then
starts SUMO on them. After the run, the ``sumo`` output writer (:class:`ReplayWriter`) adds
the shuttles on the routes they drove (:func:`write_replay`), so that the run opens in
sumo-gui or replays with ``sumo -c``.
"""

from __future__ import annotations

import shutil
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from campus_scenario.config import ScenarioConfig
from campus_scenario.counters import CounterLayout, write_counters
from campus_scenario.crowd import Crowd
from campus_scenario.demand import Route, shuttle_vtype, write_routes_file
from campus_scenario.writers import RunRecord, Writer
from sumo_net.network import SHUTTLE_VCLASS, PedestrianNetwork, lane_edge, natural_key

#: SUMO options of a run under the default pedestrian model: striping (E1 loops count persons
#: only with it) without dawdling, so the configured walking-speed distribution is what walkers
#: realise.
SUMO_OPTIONS: tuple[str, ...] = (
    "--pedestrian.model", "striping",
    "--pedestrian.striping.dawdling", "0",
    "--collision.action", "none",
)
#: SUMO options of a run under the non-interacting model (it has no dawdling: every walker
#: keeps its speed on each edge).
NON_INTERACTING_OPTIONS: tuple[str, ...] = (
    "--pedestrian.model", "nonInteracting",
    "--collision.action", "none",
)


def sumo_options(pedestrian_model: str = "striping") -> tuple[str, ...]:
    """SUMO's options of a run under ``pedestrian_model`` (``sumo.pedestrian_model``)."""
    return SUMO_OPTIONS if pedestrian_model == "striping" else NON_INTERACTING_OPTIONS
#: The scenario's files that SUMO reads, in the work folder (:func:`write_sumo_files`): the
#: walkers (and the shuttle's vType), the counters; and the shuttles as they drove, beside the
#: demand (:func:`write_replay`).
ROUTES_FILE, COUNTERS_FILE = "demand.rou.xml", "counters.add.xml"
SHUTTLES_FILE = "shuttles.rou.xml"
#: The shuttles' vType in :data:`SHUTTLES_FILE` (the demand's "gem" at the run's speed).
REPLAY_VTYPE = "gem_replay"
#: The counters' interval output SUMO writes in the work folder (read after the run).
COUNTERS_OUTPUT = "counters.out.xml"
#: Period of the stationary counters' interval output (s): per-minute counts (counters.csv).
COUNTER_PERIOD_S = 60.0


def edge_lane_lengths(net: PedestrianNetwork) -> dict[str, float]:
    """Length of each edge's lanes (m), by edge id (its lanes share one length)."""
    return {lane_edge(lane): length for lane, length in net.lane_lengths_m.items()}


def write_sumo_files(cfg: ScenarioConfig, net: PedestrianNetwork, routes: list[Route],
                     workdir: Path, sumo_seed: int, crowd: Crowd | None = None
                     ) -> tuple[Path, Path, Path, CounterLayout]:
    """Write net copy, routes, counters and a ``.sumocfg`` into ``workdir``.

    Returns
    -------
    net_path, routes_path, counters_path, layout
    """
    workdir.mkdir(parents=True, exist_ok=True)
    assert net.source is not None
    net_copy = workdir / net.source.name
    if net.source.resolve() != net_copy.resolve():
        shutil.copyfile(net.source, net_copy)
    lane_len = edge_lane_lengths(net)
    rou = workdir / ROUTES_FILE
    write_routes_file(rou, net, routes, cfg.demand, cfg.walkers, cfg.duration_s,
                      cfg.shuttle.length_m, cfg.shuttle.speed_mps, lane_len, cfg.warmup_s,
                      crowd=crowd)
    add = workdir / COUNTERS_FILE
    # SUMO's E1 loops count persons only under striping: under the non-interacting model the
    # counters are the counting rule applied to the walkers (campus_scenario.counters), and
    # the file keeps the layout as a comment only
    layout = write_counters(add, net, net.lane_lengths_m, COUNTERS_OUTPUT, COUNTER_PERIOD_S,
                            vtypes="walker" if cfg.walkers.cyclist_share > 0 else "",
                            loops=cfg.sumo.interacting)
    write_sumocfg(workdir, net_copy.name, [rou.name], add.name, cfg.warmup_s + cfg.duration_s,
                  cfg.step_s, sumo_seed, options=sumo_options(cfg.sumo.pedestrian_model))
    return net_copy, rou, add, layout


def write_sumocfg(workdir: Path, net_name: str, route_names: Sequence[str], add_name: str,
                  end_s: float, step_s: float, sumo_seed: int, shuttles: bool = False,
                  options: Sequence[str] = SUMO_OPTIONS) -> Path:
    """Write ``workdir/scenario.sumocfg`` for the files named (relative to ``workdir``): the
    network, the route files, the counters; SUMO's options of the run (``options``, pairs of
    option and value: :func:`sumo_options`) from 0 to ``end_s`` (s) in steps of ``step_s`` (s)
    with ``sumo_seed``. ``shuttles``: the route files replay the shuttles too
    (:func:`write_replay`); the header says which."""
    opts = dict(zip(options[::2], options[1::2], strict=True))
    proc = "\n".join(f'        <{k.lstrip("-")} value="{v}"/>' for k, v in opts.items())
    what = ("the run replayed: its walkers, its counters and its shuttles on the routes they "
            "drove (where the run held a shuttle's speed or set a walker's pace online, the "
            "replay can differ)" if shuttles else
            "the scenario's walkers and counters; the shuttles are driven online by campus-mod "
            "and are added to this file when the run ends")
    path = workdir / "scenario.sumocfg"
    path.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- generated by campus-mod: {what}. Run: sumo -c scenario.sumocfg -->
<configuration>
    <input>
        <net-file value="{net_name}"/>
        <route-files value="{",".join(route_names)}"/>
        <additional-files value="{add_name}"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end_s:.10g}"/>
        <step-length value="{step_s:g}"/>
    </time>
    <random_number>
        <seed value="{sumo_seed}"/>
    </random_number>
    <processing>
{proc}
    </processing>
</configuration>
""")
    return path


def write_replay(workdir: Path, cfg: ScenarioConfig, net_name: str, sumo_seed: int,
                 departs_s: dict[str, float], routes: dict[str, Sequence[str]],
                 end_s: float, vclass: str = SHUTTLE_VCLASS) -> None:
    """Add the shuttles as they drove to the scenario in ``workdir``, so that ``sumo -c`` (or
    ``sumo-gui -c``) replays the run up to ``end_s`` (s, where it ended).

    Each shuttle becomes a vehicle of :data:`SHUTTLES_FILE` that departs when the run added it
    (``departs_s``, s: SUMO inserts both in the step that begins then) on the whole route it had
    at the end (``routes``: SUMO's route, the edges passed and those ahead; the policy's online
    choices are all in it). Its vType is the demand's shuttle at the run's speed, which the run
    held with ``setSpeed``. With the same seed SUMO then moves the shuttles and the walkers as
    in the run, except where the run did online what a route file cannot say: walkers whose
    pace changes from path to path take it in the run only, and a shuttle held at its speed by
    ``setSpeed`` can pass a junction where SUMO's own driver slows down a little (seen on an
    imported map, where the replayed shuttle then lagged by up to 0.5 m).
    """
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- generated by campus-mod: the shuttles on the routes they drove -->",
             "<routes>",
             shuttle_vtype(REPLAY_VTYPE, cfg.shuttle.length_m, cfg.shuttle.speed_mps, vclass)]
    for vid, depart in sorted(departs_s.items(), key=lambda kv: (kv[1], natural_key(kv[0]))):
        if vid in routes:
            lines.append(f'    <vehicle id="{vid}" type="{REPLAY_VTYPE}" depart="{depart:.10g}" '
                         f'departPos="0" departSpeed="0">')
            lines.append(f'        <route edges="{" ".join(routes[vid])}"/>')
            lines.append("    </vehicle>")
    lines.append("</routes>")
    (workdir / SHUTTLES_FILE).write_text("\n".join(lines) + "\n")
    write_sumocfg(workdir, net_name, [ROUTES_FILE, SHUTTLES_FILE], COUNTERS_FILE,
                  end_s, cfg.step_s, sumo_seed, shuttles=True,
                  options=sumo_options(cfg.sumo.pedestrian_model))


@dataclass(frozen=True)
class Replay:
    """What :func:`write_replay` needs of a finished run (:attr:`SimulationResult.replay
    <campus_scenario.cosim.SimulationResult.replay>`).

    Attributes
    ----------
    workdir : Path
        The run's SUMO folder (its inputs, as :func:`write_sumo_files` wrote them).
    net_name : str
        The network copy's file name in ``workdir``.
    sumo_seed : int
    departs_s : dict of str -> float
        When each shuttle was added (s).
    routes : dict of str -> list of str
        Each running shuttle's whole SUMO route at the end (edges passed and ahead).
    end_s : float
        Where the run ended (s).
    """

    workdir: Path
    net_name: str
    sumo_seed: int
    departs_s: dict[str, float]
    routes: dict[str, list[str]]
    end_s: float


class ReplayWriter(Writer):
    """``sumo/``: the shuttles as they drove, beside the run's SUMO inputs, and a
    ``scenario.sumocfg`` that replays the run (:func:`write_replay`)."""

    def write(self, record: RunRecord) -> None:
        r = record.sim.replay
        if r is None:
            return
        write_replay(r.workdir, record.cfg, r.net_name, r.sumo_seed, r.departs_s, r.routes,
                     r.end_s, record.net.vclass)
