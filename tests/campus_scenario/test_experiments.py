"""Monte Carlo experiments: quick variants, resume, failures, and the Dask path."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from campus_scenario.experiments import get_experiment, run_experiment
from campus_scenario.task_batch import SCRATCH_PREFIX, _scratch, run_tasks

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


@pytest.mark.parametrize("name", ["network", "visits", "rates", "profile", "roc"])
def test_quick_experiment_writes_table_figures_summary(name, tmp_path):
    runs = 1 if name in ("profile", "roc") else 2
    out, report = run_experiment(name, quick=True, runs=runs,
                                 workers=2, out=tmp_path / name, progress=False)
    assert not report.failed
    assert (out / "results.csv").is_file() and (out / "summary.md").is_file()
    assert list(out.glob("*.png"))
    df = pd.read_csv(out / "results.csv")
    text = (out / "summary.md").read_text()
    if name == "roc":
        # raw-hit DF and gated MLF, plus the configured rule when it is another one
        from fusion.config import AssociationConfig

        assert {"df", "mlf", AssociationConfig().method} == set(df["method"])
        assert df["hit_rate"].between(0, 1).all() and (df["false_per_min"] >= 0).all()
        assert "hit_rate_at_1.5_per_min" in text
    else:
        assert {"moving_observer", "stationary_counter", "ground_truth"} <= set(df["method"])
        assert "coverage" in text or name == "profile"
    n_tasks = len(get_experiment(name).tasks(runs, True))
    assert len(list((out / "runs").glob("*.csv"))) == n_tasks


def test_quick_policy_study_compares_the_registered_policies(tmp_path):
    """``experiment policy --quick``: every registered policy (the built-ins least_visited and
    width_gain) on the same seeds, fleets of 1 and 2, estimated at every 5-minute checkpoint
    of the 15-minute runs."""
    out, report = run_experiment("policy", quick=True, runs=1, workers=2,
                                 out=tmp_path / "policy", progress=False)
    assert not report.failed
    df = pd.read_csv(out / "results.csv")
    assert set(df["policy"]) == {"least_visited", "width_gain"}
    assert set(df["vehicles"]) == {1, 2}
    assert sorted(df["checkpoint_min"].unique()) == [5, 10, 15]
    # paired: both policies drove the same seeds
    seeds = df.groupby("policy")["seed"].agg(lambda s: tuple(sorted(set(s))))
    assert seeds["least_visited"] == seeds["width_gain"]
    seen = df["exposure_s"] > 0  # a link not observed yet has no interval
    assert (df.loc[seen, "upper_per_min"] >= df.loc[seen, "lower_per_min"]).all()
    assert df.loc[~seen, "upper_per_min"].isna().all()
    # every link is estimated at every checkpoint of every run
    per = df.groupby(["policy", "vehicles", "checkpoint_min"])["link"].nunique()
    assert (per == df["link"].nunique()).all()
    text = (out / "summary.md").read_text()
    assert "## policy (active sensing)" in text and "max_width_15min" in text
    assert (out / "policy.png").is_file()
    n_tasks = len(get_experiment("policy").tasks(1, True))
    assert n_tasks == 4 and len(list((out / "runs").glob("*.csv"))) == n_tasks


def test_quick_network_metrics_have_both_speed_averages(tmp_path):
    out, _ = run_experiment("network", quick=True, runs=1, workers=1, out=tmp_path / "n",
                            progress=False)
    text = (out / "summary.md").read_text()
    for label in ("moving_observer (pooled)", "moving_observer (paper)", "stationary_counter"):
        assert label in text
    assert "CI width ratio" in text
    # every column of its tables is explained, and what n/a means (the counter's length_ratio)
    notes = text[text.index("**Columns**"):]
    for col in ("link_runs", "missing", "pooled_ratio", "length_ratio", "coverage_90"):
        assert f"- `{col}`: " in notes
    assert "- `n/a`: not defined" in notes
    counter = next(line for line in text.splitlines() if line.startswith("| stationary_counter"))
    assert " n/a " in counter and "nan" not in text


def test_column_notes_explain_only_the_columns_used():
    from campus_scenario.experiments.base import column_notes

    md = "| method | link_runs | made_up |\n|---|---|---|\n| x | 1 | 2 |"
    notes = column_notes(md)
    assert "- `method`: " in notes and "- `link_runs`: " in notes
    assert "made_up" not in notes and "pooled_ratio" not in notes
    assert column_notes("no table here") == ""


def _boom_on_second(task):
    if task["id"].endswith("1"):
        raise RuntimeError("deliberate failure")
    return pd.DataFrame({"run": [task["id"]], "x": [1.0]})


def test_failed_run_is_recorded_and_others_kept(tmp_path):
    tasks = [{"id": f"t{i}"} for i in range(3)]
    rep = run_tasks(_boom_on_second, tasks, tmp_path, workers=2, progress=False)
    assert rep.failed == ["t1"] and rep.done == 2
    assert "deliberate failure" in (tmp_path / "t1.error.txt").read_text()
    assert (tmp_path / "t0.csv").is_file() and (tmp_path / "t2.csv").is_file()
    # a rerun skips what exists and retries the failure
    rep2 = run_tasks(_boom_on_second, tasks, tmp_path, workers=1, progress=False)
    assert rep2.skipped == 2 and rep2.failed == ["t1"]


def test_resume_after_kill(tmp_path):
    out = tmp_path / "visits"
    cmd = [sys.executable, "-m", "campus_scenario.cli", "experiment", "visits", "--quick",
           "--runs", "3", "--workers", "1", "--out", str(out)]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    runs = out / "runs"
    deadline = time.time() + 240
    while time.time() < deadline and len(list(runs.glob("*.csv"))) < 1:
        time.sleep(0.2)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    # the killed batch's scratch (its running worker's SUMO files) is in the runs folder, not
    # in the system's temporary folder
    (left,) = runs.glob(f"{SCRATCH_PREFIX}*")
    assert left.name == f"{SCRATCH_PREFIX}{socket.gethostname()}-{p.pid}"
    first = {f.name: f.stat().st_mtime_ns for f in runs.glob("*.csv")}
    n_tasks = len(get_experiment("visits").tasks(3, True))
    assert 1 <= len(first) < n_tasks
    # nothing half-written: every run file is whole (a SIGKILL inside a write can leave only
    # the hidden temporary file it was writing, which no run reads)
    for f in runs.glob("*.csv"):
        df = pd.read_csv(f)
        assert len(df) > 0 and {"method", "seed"} <= set(df.columns), f
    assert all(t.name.startswith(".") for t in runs.glob("*.tmp"))
    r = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert f"{n_tasks} of {n_tasks} runs finished" in r.stdout
    for name, mtime in first.items():  # finished runs were not redone
        assert (runs / name).stat().st_mtime_ns == mtime
    assert not list(runs.glob(f"{SCRATCH_PREFIX}*"))  # the resume removed the stale scratch


def test_dask_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        out, report = run_experiment("rates", quick=True, runs=1,
                                     scheduler=cluster.scheduler_address,
                                     out=tmp_path / "rates", progress=False)
    assert not report.failed and report.done == len(get_experiment("rates").tasks(1, True))
    assert "dask" in (out / "summary.md").read_text()


def test_report_assembles_results_doc(tmp_path):
    from campus_scenario.report import build

    exp = tmp_path / "experiments"
    (exp / "rates").mkdir(parents=True)
    (exp / "rates" / "summary.md").write_text(
        "# experiment `rates`\n\n## rates\n\n![r](rates.png)\n")
    (exp / "rates" / "rates.png").write_bytes(b"png")
    doc = build(exp, tmp_path / "docs" / "results.md")
    text = doc.read_text()
    assert "](figures/rates/rates.png)" in text and "Not run yet" in text
    assert (tmp_path / "docs" / "figures" / "rates" / "rates.png").is_file()


def test_report_explains_the_columns_once(tmp_path):
    from campus_scenario.experiments.base import column_notes
    from campus_scenario.report import build

    exp = tmp_path / "experiments"
    table = "| method | link_runs | length_ratio |\n|---|---|---|\n| stationary_counter | 3 | n/a |"
    for name in ("rates", "visits"):
        (exp / name).mkdir(parents=True)
        (exp / name / "summary.md").write_text(
            f"# experiment `{name}`\n\n## {name}\n\n{table}\n\n{column_notes(table)}\n")
    text = build(exp, tmp_path / "results.md").read_text()
    assert text.count("**Columns**") == 1 and text.count("- `length_ratio`: ") == 1
    assert text.index("**Columns**") < text.index("## rates")


def _children(pid: int) -> list[int]:
    """Pids of the live processes whose parent is ``pid`` (from /proc)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] != "Z":
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _start_study(out: Path) -> tuple[subprocess.Popen, list[int]]:
    # full 1 h runs (10-20 s each): a signal a second after the workers start always finds
    # them running (two quick runs could finish first on a fast machine)
    cmd = [sys.executable, "-m", "campus_scenario.cli", "experiment", "network",
           "--runs", "2", "--workers", "2", "--out", str(out)]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p, _workers(p)


def _workers(p: subprocess.Popen, n: int = 2) -> list[int]:
    """The ``n`` pool worker processes of ``p`` once started (the resource tracker is a
    child too, so children are picked by their command line)."""
    deadline = time.time() + 60
    workers: list[int] = []
    while time.time() < deadline and len(workers) < n:
        time.sleep(0.2)
        workers = [c for c in _children(p.pid)
                   if b"spawn_main" in Path(f"/proc/{c}/cmdline").read_bytes()]
    assert len(workers) == n, "the study's workers did not start"
    return workers


def _gone(pids: list[int], within_s: float = 30.0) -> bool:
    deadline = time.time() + within_s
    while time.time() < deadline:
        if not any(_alive(w) for w in pids):
            return True
        time.sleep(0.1)
    return False


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_interrupting_a_study_ends_its_workers_and_says_how_to_resume(tmp_path, sig):
    p, workers = _start_study(tmp_path / "net")
    time.sleep(1.0)
    p.send_signal(sig)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130
    assert "rerun the same command to resume" in err
    assert f"writing to {tmp_path / 'net'}/" in err
    assert _gone(workers)
    # the killed workers' scratch files went with them
    assert not list((tmp_path / "net" / "runs").glob(f"{SCRATCH_PREFIX}*"))


LONG_STUDY = """
import sys
from pathlib import Path
from campus_scenario.experiments import experiment_task
from campus_scenario.experiments.base import base_cfg, make_task
from campus_scenario.task_batch import run_tasks
# two day-long runs: a worker left behind would still be simulating long after the test
tasks = [make_task("network", i, base_cfg(duration_s=86400.0, seed=i)) for i in range(2)]
run_tasks(experiment_task, tasks, Path(sys.argv[1]), workers=2, progress=False)
"""


def test_killing_the_parent_of_a_study_ends_its_workers(tmp_path):
    p = subprocess.Popen([sys.executable, "-c", LONG_STUDY, str(tmp_path / "runs")],
                         cwd=Path(__file__).resolve().parents[2])
    workers = _workers(p)
    time.sleep(2.0)  # they are simulating now
    p.kill()
    p.wait()
    assert _gone(workers)
    runs = tmp_path / "runs"
    (left,) = runs.glob(f"{SCRATCH_PREFIX}*")  # what the workers were simulating
    assert list(left.glob("campus-mod-*/sumo/*.net.xml"))
    other = runs / f"{SCRATCH_PREFIX}another-machine-{p.pid}"
    other.mkdir()  # a batch of another machine sharing the folder (its pid means nothing here)
    with _scratch(runs) as mine:  # the next batch on this machine removes the stale one
        assert sorted(d.name for d in runs.glob(f"{SCRATCH_PREFIX}*")) == sorted(
            [mine.name, other.name])
    assert [d.name for d in runs.glob(f"{SCRATCH_PREFIX}*")] == [other.name]


def test_a_worker_loads_each_network_once_and_again_when_it_changes(tmp_path, mini_net_path):
    import shutil

    from campus_scenario.experiments.base import base_cfg, worker_network
    from sumo_net.net_reader import load_network

    net_file = tmp_path / "m.net.xml"
    shutil.copyfile(mini_net_path, net_file)
    cfg = base_cfg(map=str(net_file))
    first = worker_network(cfg)
    assert worker_network(cfg) is first  # the second run of the worker reuses it
    assert first.link_ids == load_network(net_file).link_ids
    shutil.copyfile(mini_net_path.with_name("mini.poly.xml"), tmp_path / "m.poly.xml")
    with_buildings = worker_network(cfg)  # a buildings file appeared beside it
    assert with_buildings is not first and len(with_buildings.buildings) > 0
    assert len(first.buildings) == 0
