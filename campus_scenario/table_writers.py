"""The built-in writers of a run's tables, detection files and summary (registered in
:mod:`campus_scenario.writers`), and atomic JSON writing.

Each CSV is written as :func:`observer.io.write_csv` writes it (pandas' bytes, atomically);
the logs (tracks, poses) at full round-trip precision, as ``campus-mod estimate`` reads them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from campus_scenario.writers import RunRecord, Writer
from observer.io import FLOAT_FORMAT, atomic_write, write_csv


def write_json(obj: Any, path: Path) -> None:
    """Atomically write JSON (sorted keys, 2-space indent; numpy scalars and arrays and paths
    as plain JSON)."""
    text = json.dumps(obj, indent=2, sort_keys=True, default=_json_default) + "\n"
    atomic_write(path, lambda p: p.write_text(text))


def _json_default(o: Any) -> Any:
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(type(o).__name__)


class TableWriter(Writer):
    """The CSV files of some of the run's tables (:attr:`RunRecord.tables`): ``NAME.csv`` for
    each name in :attr:`names` that the run has."""

    #: Tables written, by name.
    names: tuple[str, ...] = ()

    def write(self, record: RunRecord) -> None:
        tables = record.tables
        for name in self.names:
            if name in tables:
                t = tables[name]
                write_csv(t.frame, record.out / f"{name}.csv",
                          float_format=None if t.full_precision else FLOAT_FORMAT)


class EstimatesWriter(TableWriter):
    """estimates.csv: every link x {moving_observer, stationary_counter, ground_truth}."""

    names = ("estimates",)


class TruthWriter(TableWriter):
    """truth.csv: every link-entry event and whether its walker passed the link's counter."""

    names = ("truth",)


class ObservationsWriter(TableWriter):
    """observations.csv, profile.csv: accepted windows and the sliding-window profile."""

    names = ("observations", "profile")


class CountersWriter(TableWriter):
    """counters.csv: stationary-counter counts per link and counting period."""

    names = ("counters",)


class WalkersWriter(TableWriter):
    """walkers.csv, paces.csv (realistic walkers only): every drawn walker, every link's pace."""

    names = ("walkers", "paces")


class LogWriter(Writer):
    """tracks.csv, poses.csv: the perception output and shuttle poses as logs.

    The pipeline has already written any of the two that would not read back unchanged (the
    observer estimated from that file, :func:`campus_scenario.scenario_pipeline.run_pipeline`);
    this writes the others, which the observer estimated from memory."""

    def write(self, record: RunRecord) -> None:
        record.run.write_logs()


class DetectionWriter(Writer):
    """detection.txt (``HITS/TOTAL``) and detection.csv (binned by stretch length) of a
    fusion run's tracks against its true walkers; nothing for other runs."""

    def write(self, record: RunRecord) -> None:
        c = record.calibration
        if c is None:
            return
        (record.out / "detection.txt").write_text(f"{c.hits}/{c.total}\n", encoding="utf-8")
        if c.hits >= 1:
            (record.out / "detection.csv").write_text(c.table_text(), encoding="utf-8")


class SummaryWriter(Writer):
    """summary.json: resolved config, seeds, versions, headline metrics (after every entry
    other writers defer, :meth:`RunRecord.defer_summary`)."""

    def write(self, record: RunRecord) -> None:
        write_json(record.settle(), record.out / "summary.json")


class ParquetWriter(Writer):
    """Every table of the run (:attr:`RunRecord.tables`) as ``NAME.parquet``, columns and
    dtypes as in memory (full precision), written atomically."""

    def write(self, record: RunRecord) -> None:
        for name, t in record.tables.items():
            atomic_write(record.out / f"{name}.parquet",
                         lambda p, df=t.frame: df.to_parquet(p, engine="pyarrow", index=False))
