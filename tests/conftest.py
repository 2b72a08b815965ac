"""Shared fixtures: paths of the shipped maps."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
MINI_NET = DATA / "mini" / "mini.net.xml"
CAMPUS_NET = ROOT / "sumo_net" / "maps" / "campus" / "campus.net.xml"


@pytest.fixture(scope="session")
def mini_net_path() -> Path:
    return MINI_NET


@pytest.fixture(scope="session")
def campus_net_path() -> Path:
    return CAMPUS_NET


@pytest.fixture(scope="session")
def mini_net():
    from sumo_net.net_reader import load_network

    return load_network(MINI_NET)


@pytest.fixture(scope="session")
def campus_net():
    from sumo_net.net_reader import load_network

    return load_network(CAMPUS_NET)


def run_cli(argv: list[str]) -> tuple[int, str]:
    """``campus-mod ARGV`` in this process: (exit code, what it wrote to stderr)."""
    import contextlib
    import io

    from campus_scenario.cli import main

    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            rc = main(argv)
        except SystemExit as exc:  # argparse's own exit path
            rc = int(exc.code or 0)
    return rc, err.getvalue()


@pytest.fixture(scope="session")
def cli():
    """:func:`run_cli` as a fixture."""
    return run_cli


@pytest.fixture
def fails(capsys):
    """``fails(argv, *fragments)``: ``campus-mod ARGV`` exits 2 with one line on stderr, no
    traceback, holding every fragment; returns that line."""
    from campus_scenario.cli import main

    def check(argv: list[str], *fragments: str) -> str:
        assert main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "Traceback" not in err, err
        for f in fragments:
            assert f in err, err
        return err

    return check
