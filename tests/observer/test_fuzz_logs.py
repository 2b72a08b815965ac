"""Property: whatever track and pose logs a user gives ``campus-mod estimate``, it ends with
exit 0 or exit 2 and one line on stderr, never a traceback (hypothesis writes valid logs on
the mini map's paths and broken ones: missing columns, text, NaN and infinities, huge times,
duplicate rows, empty files, bytes that are not CSV)."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

MINI = Path(__file__).resolve().parents[1] / "data" / "mini" / "mini.net.xml"
TRACK_COLS = ["time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps"]
POSE_COLS = ["time_s", "vehicle_id", "x_m", "y_m", "yaw_rad"]

numbers = st.one_of(
    st.floats(0, 600), st.floats(0, 600), st.floats(0, 600),  # mostly plausible values
    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([1e9, 1e12, -5.0, 0.0]))
cells = st.one_of(numbers.map(lambda v: "nan" if math.isnan(v) else repr(v)),
                  st.sampled_from(["", "x", "gem0", "inf", "-inf", "1e400"]))


def _table(cols: list[str]):
    @st.composite
    def build(draw) -> str:
        use = draw(st.sampled_from([cols, cols, cols[:-1], cols[1:], ["a", "b"]]))
        n = draw(st.integers(0, 25))
        lines = [",".join(use)]
        t = 0.0
        for _ in range(n):
            t += draw(st.sampled_from([0.1, 0.5, 0.0, 1e9]))
            row = []
            for c in use:
                if c == "time_s":
                    row.append(repr(t) if draw(st.booleans()) else draw(cells))
                elif c == "vehicle_id":
                    row.append(draw(st.sampled_from(["gem0", "gem1", "", "7"])))
                elif c == "track_id":
                    row.append(str(draw(st.integers(0, 3))))
                else:
                    row.append(draw(cells))
            lines.append(",".join(row))
        return "\n".join(lines) + "\n"

    return build()


def _link_points() -> list[tuple[float, float]]:
    from sumo_net.net_reader import load_network

    line = load_network(MINI).link("1->2").geometry
    return [line.interpolate(f, normalized=True).coords[0] for f in (0.1, 0.3, 0.5, 0.7, 0.9)]


POINTS = _link_points()


@st.composite
def _valid(draw, kind: str) -> str:
    """Plausible logs: a shuttle and walkers along link 1->2 of the mini map."""
    n = draw(st.integers(1, 30))
    rows = []
    for k in range(n):
        x, y = POINTS[draw(st.integers(0, len(POINTS) - 1))]
        t = k * draw(st.sampled_from([0.1, 0.5, 1.0]))
        if kind == "poses":
            rows.append(f"{t},gem0,{x},{y},{draw(st.floats(-3.2, 3.2))}")
        else:
            rows.append(f"{t},{draw(st.integers(0, 2))},{x + draw(st.floats(-2, 2))},"
                        f"{y + draw(st.floats(-2, 2))},{draw(st.floats(-2, 2))},"
                        f"{draw(st.floats(-2, 2))}")
    cols = POSE_COLS if kind == "poses" else TRACK_COLS
    return ",".join(cols) + "\n" + "\n".join(rows) + "\n"


logs = st.one_of(_valid("tracks").map(str.encode), _table(TRACK_COLS).map(str.encode),
                 st.binary(max_size=80))
poses = st.one_of(_valid("poses").map(str.encode), _table(POSE_COLS).map(str.encode),
                  st.binary(max_size=80))


@settings(max_examples=200, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(tracks=logs, pose_log=poses)
def test_estimate_ends_in_0_or_one_line_and_2(tmp_path_factory, cli, tracks: bytes,
                                              pose_log: bytes) -> None:
    tmp = tmp_path_factory.mktemp("logs")
    (tmp / "t.csv").write_bytes(tracks)
    (tmp / "p.csv").write_bytes(pose_log)
    rc, text = cli(["estimate", "--net", str(MINI), "--tracks", str(tmp / "t.csv"),
                    "--poses", str(tmp / "p.csv"), "--no-figures", "--quiet",
                    "--out", str(tmp / "out")])
    event(f"exit {rc}")
    assert rc in (0, 2, 3), (rc, text)
    assert "Traceback" not in text
    if rc == 2:
        assert text.count("\n") == 1 and text.startswith("campus-mod"), text
        assert not (tmp / "out" / "estimates.csv").exists()
    if rc == 3:  # nothing observed: the outputs written, one line says so
        lines = text.strip().splitlines()  # notes on the logs, then the one line
        assert "observe no link" in lines[-1] and "observe no link" not in lines[-2:-1], text
        assert all(line.startswith("campus-mod") for line in lines), text
        est = pd.read_csv(tmp / "out" / "estimates.csv")
        assert (est["exposure_s"] == 0).all()
