"""Output writers: every output of ``campus-mod run`` is one registered writer.

The run collects (the simulation's result, the observer's estimates, the summary), then hands
one :class:`RunRecord` to each configured writer in turn (``[output] writers`` of the
scenario, ``--writers`` on the command line), and each writes its files into the output
folder. A new output is a new writer, not an edit of the run (Mesa's ``DataCollector`` idea)::

    from campus_scenario.writers import WRITERS, Writer

    class LinkCount(Writer):
        def write(self, record):
            (record.out / "links.txt").write_text(f"{len(record.net.links)}\\n")

    WRITERS.register("link_count", LinkCount)

A writer is a class constructed without arguments (one instance per run) that follows
:class:`OutputWriter`: :meth:`~OutputWriter.start` before the simulation starts (most do
nothing; the figures fork their drawing process there), :meth:`~OutputWriter.write` once at
the end. A writer that must see the run as it happens also has ``every_s`` and
``collect(loop, session, t_s)`` (:class:`Collector`): the loop calls it every ``every_s``
simulated seconds (and then steps SUMO through libsumo's Python API rather than the compiled
stepper: the same results, slower).

This module imports none of the writers (each built-in is registered by its
``"module:attribute"`` reference), so the scenario config reads the names for its choices
without importing the code behind them.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from campus_core.registry import Registry

if TYPE_CHECKING:
    import pandas as pd

    from campus_scenario.config import ScenarioConfig
    from campus_scenario.cosim import CoSimulation, SimulationResult
    from campus_scenario.scenario_pipeline import PipelineRun
    from observer.detection import CalibrationCounts
    from observer.estimate import EstimateResult
    from sumo_net.network import PedestrianNetwork
    from sumo_net.session_api import Session


@dataclass
class RunSetup:
    """What a writer knows before the simulation starts.

    Attributes
    ----------
    cfg : ScenarioConfig
    net : PedestrianNetwork
    out : Path
        The output folder (it exists; a temporary one that replaces ``--out`` when the run
        is written).
    stack : contextlib.ExitStack
        Closed after every writer has written: a writer enters what it opens here.
    """

    cfg: ScenarioConfig
    net: PedestrianNetwork
    out: Path
    stack: ExitStack


@dataclass(frozen=True)
class Table:
    """One table of a run, as its CSV writer and the Parquet writer write it.

    Attributes
    ----------
    frame : DataFrame
    full_precision : bool
        Floats written at full round-trip precision (the logs ``campus-mod estimate``
        reads), not the default 9 significant digits (:data:`observer.io.FLOAT_FORMAT`).
    """

    frame: pd.DataFrame
    full_precision: bool = False


@dataclass
class RunRecord:
    """Everything a finished (or stopped) run produced, handed to every writer.

    Attributes
    ----------
    cfg : ScenarioConfig
    net : PedestrianNetwork
    out : Path
        The output folder; SUMO's files of the run are in ``out / "sumo"``.
    run : PipelineRun
        The simulation (``run.sim``) and the observer's results.
    estimates : DataFrame
        estimates.csv: every link x {moving_observer, stationary_counter, ground_truth}.
    build_summary : callable
        ``build_summary()`` -> summary.json's content; called the first time
        :attr:`summary` is read (so that it is computed while the figures are drawn).
    calibration : CalibrationCounts or None
        The detection measured on the run (fusion perception), or None.
    """

    cfg: ScenarioConfig
    net: PedestrianNetwork
    out: Path
    run: PipelineRun
    estimates: pd.DataFrame
    build_summary: Callable[[], dict[str, Any]] = field(repr=False)
    calibration: CalibrationCounts | None = None
    _pending: dict[str, Callable[[], Any]] = field(default_factory=dict, repr=False)

    @cached_property
    def summary(self) -> dict[str, Any]:
        """summary.json's content so far (entries deferred by writers: :meth:`settle`)."""
        return self.build_summary()

    @property
    def sim(self) -> SimulationResult:
        """The co-simulation's result."""
        return self.run.sim

    @property
    def observer(self) -> EstimateResult:
        """The moving observer's result under the scenario's own observer config."""
        return self.run.observers[""]

    @cached_property
    def tables(self) -> dict[str, Table]:
        """The run's tables by name (the CSV's name without ``.csv``): ``estimates``,
        ``truth``, ``tracks``, ``poses``, ``observations``, ``profile``, ``counters``, and
        with realistic walkers ``walkers`` and ``paces``. Built on first use."""
        import pandas as pd

        sim, obs, net = self.sim, self.observer, self.net
        # columns: start of each counting period in simulation time (s), like every other time
        per = pd.DataFrame(sim.counter_per_period, columns=[
            f"{sim.warmup_s + k * sim.counter_period_s:g}"
            for k in range(sim.counter_per_period.shape[1])])
        per.insert(0, "link", net.link_ids)
        out = {
            "estimates": Table(self.estimates),
            "truth": Table(sim.truth.assign(passed_counter=sim.truth_passed_counter)),
            "tracks": Table(sim.tracks, full_precision=True),
            "poses": Table(sim.poses, full_precision=True),
            "observations": Table(obs.observations),
            "profile": Table(obs.profile),
            "counters": Table(per),
        }
        if sim.crowd is not None:  # the drawn walkers and the links' paces
            out["walkers"] = Table(sim.crowd.persons)
            out["paces"] = Table(pd.DataFrame({"link": net.link_ids,
                                               "pace_mps": sim.crowd.link_pace_mps}))
        return out

    def defer_summary(self, key: str, get: Callable[[], Any]) -> None:
        """A summary entry known only once other writers have written (``get()``, called by
        :meth:`settle`), e.g. the figures' problems, drawn in parallel with the tables."""
        self._pending[key] = get

    def settle(self) -> dict[str, Any]:
        """The summary with every deferred entry filled in (each ``get`` called once, in the
        order deferred)."""
        while self._pending:
            key, get = next(iter(self._pending.items()))
            del self._pending[key]
            self.summary[key] = get()
        return self.summary

    @staticmethod
    def warn(message: str) -> None:
        """A warning of a writer, one line on stderr (the run's other outputs are written)."""
        print(f"campus-mod: warning: {message}", file=sys.stderr)


@runtime_checkable
class OutputWriter(Protocol):
    """One output of a run (a file or a few that belong together)."""

    def start(self, setup: RunSetup) -> None:
        """Before the simulation starts (and before SUMO or any server thread)."""
        ...

    def write(self, record: RunRecord) -> None:
        """Write the output into ``record.out``, once, when the run has ended."""
        ...


@runtime_checkable
class Collector(Protocol):
    """A writer that records something while the run simulates (see the module docstring);
    it must not change the simulation."""

    every_s: float

    def collect(self, loop: CoSimulation, session: Session, t_s: float) -> None: ...


class Writer:
    """Base of writers that need nothing before the simulation (:meth:`start` does nothing);
    a subclass adds ``write(record)``."""

    def start(self, setup: RunSetup) -> None:
        """Nothing to prepare."""


#: Output writers by name: what ``[output] writers`` and ``--writers`` select.
WRITERS: Registry[type[OutputWriter]] = Registry("output writer", group="writers")

_BUILT_IN = (
    ("detection", "campus_scenario.table_writers:DetectionWriter",
     "detection.txt, detection.csv: HITS/TOTAL measured on a fusion run's tracks"),
    ("figures", "campus_scenario.figures:FigureWriter",
     "rates.png, map.png (output.figures = false leaves them out)"),
    ("tracks", "campus_scenario.table_writers:LogWriter",
     "tracks.csv, poses.csv: perception output and shuttle poses, as `estimate` reads them"),
    ("estimates", "campus_scenario.table_writers:EstimatesWriter",
     "estimates.csv: every link x {moving_observer, stationary_counter, ground_truth}"),
    ("geojson", "campus_scenario.geojson_writer:GeoJSONWriter",
     "estimates.geojson: every link's estimates with its geometry and SUMO edge ids (lon/lat "
     "when the network carries a projection, else the map frame)"),
    ("truth", "campus_scenario.table_writers:TruthWriter",
     "truth.csv: every link-entry event and whether it passed the link's counter"),
    ("observations", "campus_scenario.table_writers:ObservationsWriter",
     "observations.csv, profile.csv: accepted windows and the sliding-window profile"),
    ("counters", "campus_scenario.table_writers:CountersWriter",
     "counters.csv: stationary-counter counts per link and minute"),
    ("walkers", "campus_scenario.table_writers:WalkersWriter",
     "walkers.csv, paces.csv (realistic walkers): every drawn walker, every link's pace"),
    ("sumo", "campus_scenario.sumo_files:ReplayWriter",
     "sumo/: the shuttles as they drove, so that `sumo -c scenario.sumocfg` replays the run "
     "(output.sumo_config = false leaves them out)"),
    ("summary", "campus_scenario.table_writers:SummaryWriter",
     "summary.json: resolved config, seeds, versions, headline metrics (list it last: it "
     "holds what the writers before it add)"),
    ("parquet", "campus_scenario.table_writers:ParquetWriter",
     "every table above as NAME.parquet (pyarrow)"),
)
for _name, _ref, _summary in _BUILT_IN:
    WRITERS.register(_name, _ref, summary=_summary)

#: The writers of a run unless the scenario says otherwise: every file ``campus-mod run``
#: writes, in the order they are written (everything but ``parquet``).
DEFAULT_WRITERS: tuple[str, ...] = tuple(n for n, _, _ in _BUILT_IN if n != "parquet")
