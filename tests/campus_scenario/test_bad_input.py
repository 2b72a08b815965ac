"""Bad scenarios and options: one line on stderr naming the field, exit 2, nothing written.

Each case is refused before SUMO starts (a run that would hang or exhaust memory is refused by
estimating its size up front).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from campus_scenario.cli import main

TOML_CASES = {
    "non_utf8": (b"\xff\xfe[scenario]\n", "not a text file"),
    "binary": (bytes(range(256)) * 4, "not a text file"),
    "seed_negative": (b"[scenario]\nseed = -1\n",
                      "scenario.seed: expected an integer in [0, 9223372036854775807]"),
    "seed_huge": (b"[scenario]\nseed = 9223372036854775807\nduration_s = 1e9\n",
                  "duration_s: expected a number in"),
    "duration_inf": (b"[scenario]\nduration_s = inf\n", "duration_s: expected a finite number"),
    "duration_nan": (b"[scenario]\nduration_s = nan\n", "expected a finite number"),
    "duration_1e9": (b"[scenario]\nduration_s = 1e9\n",
                     "duration_s: expected a number in (0, 604800]"),
    "rate_inf": (b"[demand]\nrate_per_min = inf\n", "demand.rate_per_min: expected a finite"),
    "factor_inf": (b"[demand]\nprofile = [{start_s = 0, factor = inf}]\n",
                   "expected a finite number"),
    "rate_10000": (b"[demand]\nrate_per_min = 10000\n", "at most 20,000 are allowed"),
    "policy_name": (b"[shuttle]\npolicy = 'fastest'\n", "shuttle.policy: expected one of "
                    "'least_visited', 'width_gain', got 'fastest'"),
    "lookahead_0": (b"[shuttle]\nlookahead_links = 0\n", "shuttle.lookahead_links: expected an "
                    "integer in [1, 8]"),
    "peak_factor": (b"[demand]\nrate_per_min = 10\nprofile = [{start_s = 0, factor = 1},"
                    b" {start_s = 60, factor = 500}]\n", "walkers in the simulation at once"),
}


@pytest.mark.parametrize("case", sorted(TOML_CASES))
def test_bad_scenario_file(tmp_path: Path, capsys, case: str) -> None:
    content, message = TOML_CASES[case]
    f = tmp_path / "s.toml"
    f.write_bytes(content)
    out = tmp_path / "out"
    assert main(["run", str(f), "--quiet", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]  # nothing written


@pytest.mark.parametrize("args,message", [
    (["--seed", "-1"], "--seed: expected an integer in [0, 2**63 - 1]"),
    (["--seed", "x"], "--seed: expected an integer"),
    (["--duration", "inf"], "--duration: expected a finite positive number"),
    (["--duration", "nan"], "--duration: expected a finite positive number"),
    (["--duration", "1e9"], "duration_s: expected a number in (0, 604800]"),
    (["--vehicles", "0"], "--vehicles: expected an integer >= 1"),
    (["--policy", "fastest"], "--policy: invalid choice: 'fastest'"),
    (["--lookahead", "0"], "--lookahead: expected an integer in 1..8"),
    (["--lookahead", "-2"], "--lookahead: expected an integer in 1..8"),
])
def test_bad_run_option(tmp_path: Path, capsys, args: list[str], message: str) -> None:
    out = tmp_path / "out"
    assert _run(["run", *args, "--quiet", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()


def _run(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:  # argparse's own exit (the project's one-line parser error)
        return int(exc.code or 0)


@pytest.mark.parametrize("value,expected", [
    ("{ min_length_m = [0, 5], hits = [3, 9], total = [2, 10] }",
     "expected hits <= total in every stretch-length bin"),
    ("{ min_length_m = [1, 5], hits = [1, 9], total = [2, 10] }",
     "expected min_length_m from 0 m, increasing"),
    ("{ min_length_m = 0, hits = 1, total = 2 }", "expected lists min_length_m, hits, total"),
    ("'detection.csv'", "expected HITS/TOTAL"),
])
def test_bad_binned_detection_calibration(tmp_path: Path, capsys, value: str,
                                          expected: str) -> None:
    f = tmp_path / "s.toml"
    f.write_text(f"[perception]\nmode = 'fusion'\ndetection = {value}\n")
    assert main(["run", str(f), "--quiet", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert f"{f}: perception.detection: " in err and expected in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]


@pytest.mark.parametrize("value", ["'5/3'", "'0/0'", "'-1/4'", "'most'", "'3/'", "0.9",
                                   "[5, 3]"])
def test_bad_detection_calibration(tmp_path: Path, capsys, value: str) -> None:
    f = tmp_path / "s.toml"
    f.write_text(f"[perception]\nmode = 'fusion'\ndetection = {value}\n")
    out = tmp_path / "out"
    assert main(["run", str(f), "--quiet", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert f"{f}: perception.detection: expected HITS/TOTAL, two integers with 1 <= HITS <= " \
        "TOTAL" in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]  # nothing written
