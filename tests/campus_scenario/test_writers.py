"""Output writers: a writer registered by a user runs through `campus-mod run` unchanged, the
Parquet tables hold what the CSVs hold, and the selection is validated."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.config import DEFAULT_SCENARIO, OutputConfig, load_scenario
from campus_scenario.writers import DEFAULT_WRITERS, WRITERS, RunRecord, Writer
from sumo_net.errors import InputError


class OneLine(Writer):
    """links.txt: one line, the number of links and of simulated seconds."""

    def write(self, record: RunRecord) -> None:
        (record.out / "links.txt").write_text(
            f"{len(record.net.links)} links, {record.sim.measured_s:.0f} s\n")


@pytest.fixture
def one_line():
    WRITERS.register("one_line", OneLine)
    yield "one_line"
    WRITERS.unregister("one_line")


def test_default_writers_are_every_built_in_but_parquet():
    assert OutputConfig().writers == DEFAULT_WRITERS
    assert set(WRITERS.names()) - set(DEFAULT_WRITERS) == {"parquet"}
    assert DEFAULT_WRITERS[-1] == "summary"  # after every writer that defers an entry


def test_selection_is_validated(tmp_path: Path):
    with pytest.raises(InputError, match=r"output\.writers: expected an array of one of"):
        OutputConfig(writers=("estimates", "no_such_writer"))
    with pytest.raises(InputError, match="at most once"):
        OutputConfig(writers=("estimates", "estimates"))
    assert OutputConfig(figures=False, sumo_config=False).selected() == tuple(
        w for w in DEFAULT_WRITERS if w not in ("figures", "sumo"))
    toml = tmp_path / "bad.toml"
    toml.write_text('[output]\nwriters = ["estimates", "nope"]\n')
    with pytest.raises(InputError, match=r"bad\.toml: output\.writers"):
        load_scenario(toml)


def test_unknown_writer_on_the_command_line_exits_2(tmp_path: Path, capsys):
    assert main(["run", "--writers", "estimates,nope", "--out", str(tmp_path / "o"),
                 "--check"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "output.writers" in err[0] and "nope" in err[0]


@pytest.mark.sumo
def test_a_registered_writer_runs_from_the_scenario_file(tmp_path: Path, one_line):
    """A toy writer, registered here and named in the scenario TOML, writes its file; no
    other module knows of it, and only the writers named write."""
    toml = tmp_path / "toy.toml"
    toml.write_text(DEFAULT_SCENARIO.read_text()
                    + f'\n[output]\nwriters = ["estimates", "{one_line}"]\n')
    out = tmp_path / "out"
    assert main(["run", str(toml), "--duration", "60", "--out", str(out), "--quiet"]) == 0
    assert (out / "links.txt").read_text() == "74 links, 60 s\n"
    assert sorted(p.name for p in out.iterdir()) == ["estimates.csv", "links.txt", "sumo"]
    assert len(pd.read_csv(out / "estimates.csv")) == 74 * 3


@pytest.mark.sumo
def test_parquet_tables_read_back_equal_to_the_csvs(tmp_path: Path):
    """Every table the Parquet writer writes holds what its CSV holds (the CSV at 9
    significant digits, the logs at full precision)."""
    out = tmp_path / "out"
    scenario = DEFAULT_SCENARIO.parent / "realistic.toml"  # with walkers.csv and paces.csv
    writers = ",".join([w for w in DEFAULT_WRITERS if w != "figures"] + ["parquet"])
    assert main(["run", str(scenario), "--duration", "120", "--out", str(out), "--quiet",
                 "--writers", writers]) == 0
    parquet = sorted(p.stem for p in out.glob("*.parquet"))
    assert parquet == sorted(["estimates", "truth", "tracks", "poses", "observations",
                              "profile", "counters", "walkers", "paces"])
    for name in parquet:
        csv = pd.read_csv(out / f"{name}.csv", keep_default_na=False, na_values=[""])
        pq = pd.read_parquet(out / f"{name}.parquet")
        assert list(pq.columns) == list(csv.columns), name
        assert len(pq) == len(csv), name
        for col in csv.columns:
            a, b = pq[col], csv[col]
            if pd.api.types.is_numeric_dtype(a) and not pd.api.types.is_bool_dtype(a):
                pd.testing.assert_series_equal(a.astype(float), b.astype(float), rtol=1e-8,
                                               check_names=False, obj=f"{name}.{col}")
            else:
                assert a.astype(str).tolist() == b.astype(str).tolist(), f"{name}.{col}"
    s = json.loads((out / "summary.json").read_text())
    assert s["scenario"]["output"]["writers"][-1] == "parquet"
    assert not (out / "rates.png").exists()


class Ticks(Writer):
    """Collects while the run simulates: the simulated times it was called at."""

    every_s = 30.0

    def __init__(self) -> None:
        self.times: list[float] = []

    def collect(self, loop, session, t_s: float) -> None:
        self.times.append(round(t_s, 6))

    def write(self, record: RunRecord) -> None:
        (record.out / "ticks.txt").write_text(" ".join(f"{t:g}" for t in self.times) + "\n")


class CountingPolicy:
    """The configured policy, passed in as a component, counting its choices."""

    def __init__(self, inner) -> None:
        self.inner, self.choices = inner, 0
        self.visits = inner.visits

    def visited(self, vehicle: str, link: str) -> None:
        self.inner.visited(vehicle, link)

    def choose(self, vehicle, link, options, rng):
        self.choices += 1
        return self.inner.choose(vehicle, link, options, rng)


@pytest.mark.sumo
def test_components_passed_in_change_nothing(tmp_path: Path):
    """A policy passed to the pipeline and a writer that collects during the run (which steps
    SUMO through libsumo's Python API) leave the outputs as the defaults make them."""
    from campus_scenario.config import replace
    from campus_scenario.policies import make_policy
    from campus_scenario.run_command import make_writers, run_scenario
    from campus_scenario.scenario_pipeline import run_pipeline
    from sumo_net.net_reader import load_network

    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=60.0)
    plain = run_scenario(cfg, base, tmp_path / "plain", writers=make_writers(
        replace(cfg.output, writers=("estimates",))))
    ticks = Ticks()
    collected = run_scenario(cfg, base, tmp_path / "ticks",
                             writers=[*make_writers(replace(cfg.output, writers=("estimates",))),
                                      ticks])
    assert not collected.sim.compiled_stepper
    assert ((tmp_path / "ticks" / "estimates.csv").read_bytes()
            == (tmp_path / "plain" / "estimates.csv").read_bytes())
    assert ticks.times == [30.0 * k for k in range(1, 13)]  # warm-up 300 s + 60 s
    assert (tmp_path / "ticks" / "ticks.txt").read_text().startswith("30 60 ")

    net = load_network(cfg.map_path(base))
    policy = CountingPolicy(make_policy(cfg, net))
    run = run_pipeline(cfg, tmp_path / "work", net=net, policy=policy)
    assert policy.choices > 0
    assert run.sim.visits == plain.sim.visits
    pd.testing.assert_frame_equal(run.estimates(), plain.estimates)
