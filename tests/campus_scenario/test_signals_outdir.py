"""Signals at random moments keep a run's outputs; output folders are never mixed or clobbered.

Each signal trial starts a real ``campus-mod run`` of a 30-minute scenario in a subprocess and
sends SIGINT, SIGTERM or SIGHUP after a random delay (anywhere from start-up through the
warm-up and the loop); every trial must end with its outputs and ``summary.json`` saying
``completed = false`` (or ``true`` if the run beat the signal), with exit code 128 + the
signal. ``CAMPUS_SIGNAL_TRIALS`` sets the trials per signal (default 2; 20 for a full check).
"""

from __future__ import annotations

import json
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.outdir import output_folder
from sumo_net.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
TRIALS = int(os.environ.get("CAMPUS_SIGNAL_TRIALS", "2"))


def _start_run(out: Path, duration: str = "1800") -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "campus_scenario.cli", "run", "--duration",
                             duration, "--seed", "2", "--quiet", "--out", str(out)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for_handlers(p: subprocess.Popen, timeout_s: float = 60.0) -> None:
    """Until ``p`` catches SIGTERM and SIGHUP (its own handlers: the interpreter catches only
    SIGINT by itself), read from the caught-signals mask in /proc/PID/status."""
    want = (1 << (signal.SIGTERM - 1)) | (1 << (signal.SIGHUP - 1))
    deadline = time.time() + timeout_s
    while time.time() < deadline and p.poll() is None:
        for line in Path(f"/proc/{p.pid}/status").read_text().splitlines():
            if line.startswith("SigCgt:") and int(line.split()[1], 16) & want == want:
                return
        time.sleep(0.01)
    raise AssertionError("the run did not install its signal handlers")


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP],
                         ids=lambda s: s.name)
def test_signal_at_a_random_moment_keeps_the_outputs(tmp_path: Path, sig: signal.Signals
                                                     ) -> None:
    rng = np.random.default_rng(int(sig))
    for trial in range(TRIALS):
        out = tmp_path / f"run{trial}"
        p = _start_run(out)
        # once the command has installed its handlers (before that a signal has its default
        # effect), at a random moment through the warm-up into the loop
        _wait_for_handlers(p)
        time.sleep(float(rng.uniform(0.0, 5.7)))
        p.send_signal(sig)
        _, err = p.communicate(timeout=120)
        s = json.loads((out / "summary.json").read_text())
        est = pd.read_csv(out / "estimates.csv")
        assert len(est) == 74 * 3
        if p.returncode == 0 or (s["completed"] and p.returncode == -int(sig)):
            # finished before the signal arrived, or it arrived after the outputs were in
            # place, while the interpreter exits with the default handlers back
            assert s["completed"] is True
            continue
        assert p.returncode == 128 + int(sig), err
        assert s["completed"] is False
        assert err.count("\n") == 1 and "completed = false" in err and sig.name in err
        for f in ("truth.csv", "tracks.csv", "poses.csv", "counters.csv"):
            assert (out / f).is_file()


@pytest.mark.sumo
def test_a_failed_run_leaves_the_earlier_results_intact(tmp_path: Path) -> None:
    out = tmp_path / "o"
    assert main(["run", "--duration", "60", "--seed", "1", "--quiet", "--out", str(out)]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    bad = tmp_path / "bad.toml"
    bad.write_text('[shuttle]\nstart_links = ["no->such"]\n')
    assert main(["run", str(bad), "--duration", "60", "--quiet", "--out", str(out)]) == 2
    after = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    assert after == before
    assert not [p for p in tmp_path.iterdir() if ".partial-" in p.name]


@pytest.mark.sumo
def test_a_rerun_replaces_the_folder_whole(tmp_path: Path) -> None:
    out = tmp_path / "o"
    assert main(["run", "--duration", "60", "--seed", "1", "--quiet", "--out", str(out)]) == 0
    (out / "stale.png").write_text("from an earlier run")
    assert main(["run", "--duration", "60", "--seed", "1", "--quiet", "--out", str(out)]) == 0
    assert not (out / "stale.png").exists()
    mode = stat.S_IMODE((out / "estimates.csv").stat().st_mode)
    umask = os.umask(0)
    os.umask(umask)
    assert mode == 0o666 & ~umask


@pytest.mark.sumo
def test_the_next_run_removes_what_a_killed_run_left(tmp_path: Path) -> None:
    out = tmp_path / "o"
    assert main(["run", "--duration", "60", "--seed", "1", "--quiet", "--out", str(out)]) == 0
    p = subprocess.Popen([sys.executable, "-m", "campus_scenario.cli", "run", "--duration",
                          "3600", "--quiet", "--out", str(out)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while time.time() < deadline and not list(tmp_path.glob(".o.partial-*/sumo/*.net.xml")):
        time.sleep(0.1)
    p.kill()  # no handler runs: its temporary folder stays
    p.wait()
    (left,) = tmp_path.glob(".o.partial-*")
    assert main(["run", "--duration", "60", "--seed", "2", "--quiet", "--out", str(out)]) == 0
    assert not left.exists() and not list(tmp_path.glob(".o.partial-*"))
    assert json.loads((out / "summary.json").read_text())["seed"] == 2
    # without the target a left folder may hold the only results (a run killed between its
    # two renames): kept
    kept = tmp_path / ".n.partial-abcd1234"
    kept.mkdir()
    with output_folder(tmp_path / "n"):
        pass
    assert kept.is_dir()
    # nor are another target's, whose name begins like this one's
    (tmp_path / "o.partial-x").mkdir()
    other = tmp_path / ".o.partial-x.partial-abcd1234"
    other.mkdir()
    with output_folder(out):
        pass
    assert other.is_dir()


KILLED_WITH_A_CHILD = """
import os, sys, time
from pathlib import Path
from campus_scenario.outdir import close_inherited_locks, output_folder
with output_folder(Path(sys.argv[1])):
    if os.fork() == 0:  # a child that outlives the run by a while (as a dying one can)
        if sys.argv[2] == "1":
            close_inherited_locks()
        print(os.getpid(), flush=True)
        time.sleep(30)
        os._exit(0)
    time.sleep(0.5)
    os._exit(0)  # killed: no cleanup, the lock file stays
"""


@pytest.mark.parametrize("closes", [True, False])
def test_a_forked_child_does_not_keep_a_killed_runs_folder_locked(tmp_path: Path,
                                                                   closes: bool) -> None:
    """A child forked while a run holds its folder's lock (the figure process) closes its
    copy of the lock: once the run is killed the folder is free, though the child lives on
    (without closing it, its copy keeps the folder locked)."""
    out = tmp_path / "o"
    p = subprocess.Popen([sys.executable, "-c", KILLED_WITH_A_CHILD, str(out), str(int(closes))],
                         stdout=subprocess.PIPE, text=True)
    assert p.stdout is not None
    child = int(p.stdout.readline())
    p.wait()
    try:
        if closes:
            with output_folder(out):
                pass
        else:
            with pytest.raises(InputError, match="another campus-mod run is writing"):
                with output_folder(out):
                    pass
    finally:
        os.kill(child, signal.SIGKILL)


def test_a_second_writer_of_the_same_folder_refuses(tmp_path: Path) -> None:
    out = tmp_path / "o"
    with output_folder(out) as tmp:
        (tmp / "a.txt").write_text("first")
        with pytest.raises(InputError, match="another campus-mod run is writing"):
            with output_folder(out):
                pass
    assert (out / "a.txt").read_text() == "first"


@pytest.mark.sumo
def test_two_concurrent_runs_one_runs_one_refuses(tmp_path: Path) -> None:
    out = tmp_path / "o"
    # a simulated hour: it must still hold its lock when the second run (a fresh interpreter)
    # reaches its own check, also now that quiet steps are batched
    first = _start_run(out, "3600")
    # the lock file exists only while a run holds (or is taking) the lock; start-up on a cold
    # machine can take seconds, so wait for it rather than for a fixed time
    lock = out.parent / f".{out.name}.lock"
    deadline = time.monotonic() + 60.0
    while not lock.exists() and first.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert lock.exists(), "the first run never took its lock"
    time.sleep(0.2)  # from creating the file to holding the lock
    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--duration", "60",
                        "--quiet", "--out", str(out)], cwd=ROOT, capture_output=True,
                       text=True, check=False)
    assert r.returncode == 2 and "another campus-mod run is writing" in r.stderr
    assert r.stderr.count("\n") == 1
    assert first.wait(timeout=120) == 0
    assert json.loads((out / "summary.json").read_text())["completed"] is True


@pytest.mark.parametrize("make", ["file", "under_file"])
def test_unusable_output_folder_is_one_line_before_any_work(tmp_path: Path, make: str,
                                                            capsys) -> None:
    f = tmp_path / "f"
    f.write_text("x")
    out = f if make == "file" else f / "sub"
    assert main(["run", "--quiet", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(f) in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f"]  # nothing was started
