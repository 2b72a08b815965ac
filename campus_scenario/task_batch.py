"""Monte Carlo runs in parallel processes or on a Dask cluster, resumable.

Each task is a small dict (experiment, run index, parameters, seed) handed to a top-level
function in a separate process: libsumo runs one simulation per process, so runs never share
one. As each run finishes, its table is written at once to ``RUNS/<task id>.csv`` (atomically);
a failed run writes ``RUNS/<task id>.error.txt`` with its error and loses no other run.
Rerunning the same command skips every task that has a result and retries failed ones.
Local workers keep their scratch files (each run's SUMO inputs and outputs) in
``RUNS/.scratch-<host>-<pid>``, removed when the batch ends, also when it is interrupted; the
scratch of a batch whose own process was killed is removed by the next batch on the same
machine in the same folder.
With ``scheduler`` set, tasks go to an existing ``dask.distributed`` cluster instead.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import shutil
import signal
import socket
import tempfile
import time
import traceback
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from campus_scenario.progress import Progress
from observer.io import atomic_write, write_csv

Task = dict[str, Any]
#: Local workers' scratch folder in the runs folder: this prefix, the machine's name and the
#: batch process's pid.
SCRATCH_PREFIX = ".scratch-"
#: How long to try to reach a Dask scheduler before giving up (s).
DASK_CONNECT_TIMEOUT_S = 10.0


@dataclass
class RunReport:
    """What a batch did: tasks done now, skipped (already had results), failed."""

    done: int
    skipped: int
    failed: list[str]
    wall_s: float
    interrupted: bool = False


def _guarded(fn: Callable[[Task], pd.DataFrame], task: Task) -> tuple[str, Any]:
    """Run one task; never raise (errors come back as text)."""
    try:
        return "ok", fn(task)
    except BaseException as exc:  # a failed run must not take the batch down
        return "error", f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"


def run_tasks(
    fn: Callable[[Task], pd.DataFrame],
    tasks: Sequence[Task],
    runs_dir: Path,
    workers: int | None = None,
    scheduler: str | None = None,
    label: str = "runs",
    progress: bool | None = None,
) -> RunReport:
    """Run every task that has no result yet, writing each result as it finishes.

    Parameters
    ----------
    fn : callable
        Top-level (picklable) function ``task -> DataFrame``.
    tasks : sequence of dict
        Each with a unique ``"id"`` (a file-name-safe string).
    runs_dir : Path
        Where ``<id>.csv`` / ``<id>.error.txt`` go.
    workers : int, optional
        Local processes (default: CPU count). 1 runs in a single child process.
    scheduler : str, optional
        Address of a ``dask.distributed`` scheduler; then ``workers`` is ignored.
    label : str
        Progress bar label.
    progress : bool, optional
        Show the bar (default: when stderr is a TTY).
    """
    runs_dir.mkdir(parents=True, exist_ok=True)
    todo = [t for t in tasks if not (runs_dir / f"{t['id']}.csv").is_file()]
    skipped = len(tasks) - len(todo)
    bar = Progress(f"{label}: {len(todo)} to run ({skipped} done before)", enabled=progress)
    t0 = time.perf_counter()
    failed: list[str] = []
    done = 0

    def finish(task: Task, status: str, value: Any) -> None:
        nonlocal done
        err = runs_dir / f"{task['id']}.error.txt"
        if status == "ok":
            write_csv(value, runs_dir / f"{task['id']}.csv", float_format="%.10g")
            err.unlink(missing_ok=True)
        else:
            failed.append(task["id"])
            atomic_write(err, lambda p: p.write_text(str(value)))
        done += 1
        bar(done, len(todo))

    interrupted = False
    try:
        if not todo:
            pass
        elif scheduler:
            _run_dask(fn, todo, scheduler, finish)
        else:
            with _scratch(runs_dir) as scratch:
                _run_local(fn, todo, workers or os.cpu_count() or 1, finish, scratch)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
    return RunReport(done - len(failed), skipped, failed, time.perf_counter() - t0, interrupted)


#: Linux prctl option: the signal a process gets when its parent dies.
_PR_SET_PDEATHSIG = 1


@contextlib.contextmanager
def _scratch(runs_dir: Path) -> Iterator[Path]:
    """This batch's scratch folder in ``runs_dir`` (removed afterwards), once the folders of
    this machine's batches whose process no longer exists are removed (a folder shared by
    several machines keeps the others')."""
    mine = f"{SCRATCH_PREFIX}{socket.gethostname()}-"
    for old in runs_dir.glob(f"{SCRATCH_PREFIX}*"):
        pid = old.name[len(mine):]
        if (old.name.startswith(mine) and old.is_dir() and pid.isdigit()
                and not _alive(int(pid))):
            shutil.rmtree(old, ignore_errors=True)
    path = runs_dir / f"{mine}{os.getpid()}"
    path.mkdir(exist_ok=True)
    try:
        yield path
    finally:
        shutil.rmtree(path, ignore_errors=True)


def _alive(pid: int) -> bool:
    """Whether a process with this id exists (on this machine)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def _die_with_parent(parent_pid: int, scratch: str | None = None) -> None:
    """Worker initializer: end this worker when the parent process dies (Linux), so that
    killing a study never leaves simulations running; temporary files go to ``scratch``
    (the batch's scratch folder, which the parent removes)."""
    if scratch is not None:
        tempfile.tempdir = scratch
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):  # not Linux: the parent still ends workers on exit
        pass
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides; it ends the workers


def _run_local(fn, todo: list[Task], workers: int, finish, scratch: Path) -> None:
    ctx = mp.get_context("spawn")  # a fresh interpreter per worker: one libsumo each
    with ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=ctx,
                             initializer=_die_with_parent,
                             initargs=(os.getpid(), str(scratch.resolve()))) as ex:
        pending = {ex.submit(_guarded, fn, t): t for t in todo}
        try:
            while pending:
                ready, _ = wait(pending, return_when=FIRST_COMPLETED)
                for f in ready:
                    task = pending.pop(f)
                    try:
                        status, value = f.result()
                    except Exception as exc:  # the worker process died
                        status, value = "error", f"worker failed: {type(exc).__name__}: {exc}"
                    finish(task, status, value)
        except KeyboardInterrupt:
            # stop at once: queued runs are cancelled and running ones killed (their results
            # were not written, so a rerun does them again)
            procs = list(getattr(ex, "_processes", {}).values())
            for proc in procs:
                proc.kill()
            for proc in procs:  # gone before their scratch files are removed
                proc.join(timeout=10.0)
            ex.shutdown(wait=False, cancel_futures=True)
            raise


def _run_dask(fn, todo: list[Task], scheduler: str, finish) -> None:
    try:
        from distributed import Client, as_completed
    except ImportError:
        from sumo_net.errors import InputError

        raise InputError("--scheduler needs dask.distributed: pip install 'campus-mod[dask]'"
                         ) from None
    try:
        client = Client(scheduler, timeout=f"{DASK_CONNECT_TIMEOUT_S:g}s")
    except (OSError, TimeoutError) as exc:
        from sumo_net.errors import InputError

        raise InputError(f"--scheduler {scheduler}: cannot reach a Dask scheduler there within "
                         f"{DASK_CONNECT_TIMEOUT_S:g} s ({type(exc).__name__})") from None
    with client:
        futures = {}
        for t in todo:
            # pure=False: never merge two runs; a retry of a lost worker re-runs the task
            futures[client.submit(_guarded, fn, t, pure=False, key=f"campus-mod-{t['id']}")] = t
        for fut in as_completed(list(futures)):
            try:
                status, value = fut.result()
            except Exception as exc:
                status, value = "error", f"dask task failed: {type(exc).__name__}: {exc}"
            finish(futures[fut], status, value)


def collect(runs_dir: Path, tasks: Sequence[Task]) -> pd.DataFrame:
    """Concatenate the results of ``tasks`` that exist (in task order)."""
    frames = [pd.read_csv(runs_dir / f"{t['id']}.csv", dtype={"link": str, "from_node": str,
                                                              "to_node": str})
              for t in tasks if (runs_dir / f"{t['id']}.csv").is_file()]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
