"""Run figures: big networks, degenerate lines, robust colour scale, errors become warnings."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario import figures
from sumo_net.network import PedestrianNetwork


def _net(k: int, spike: bool = True) -> PedestrianNetwork:
    nodes = {f"{i}_{j}": (60.0 * i, 60.0 * j) for i in range(k) for j in range(k)}
    paths: list[tuple] = [(f"{i}_{j}", f"{i + 1}_{j}") for i in range(k - 1) for j in range(k)]
    paths += [(f"{i}_{j}", f"{i}_{j + 1}") for i in range(k) for j in range(k - 1)]
    if spike:  # a centre line that doubles back (shapely's offset_curve -> MultiLineString)
        nodes["s"] = (10.0, 0.0)
        paths.append(("0_0", "s", [(0, 0), (5, 0), (5, 0.1), (4, 0), (10, 0)]))
    return PedestrianNetwork.from_polylines(nodes, paths)


def _est(net: PedestrianNetwork, outlier: bool = True) -> pd.DataFrame:
    ids = net.link_ids
    r = np.linspace(0.5, 2.0, len(ids))
    mo = r.copy()
    if outlier:
        mo[0] = 500.0  # a link seen for a second
    rows = [pd.DataFrame({"link": ids, "method": m, "rate_per_min": v, "lower_per_min": lo,
                          "upper_per_min": hi})
            for m, v, lo, hi in (("moving_observer", mo, mo * 0.5, mo * 1.5 + np.arange(len(ids))),
                                 ("stationary_counter", r, r * 0.9, r * 1.1),
                                 ("ground_truth", r, np.nan, np.nan))]
    return pd.concat(rows, ignore_index=True)


def test_offset_right_handles_degenerate_lines():
    np.testing.assert_allclose(figures.offset_right(np.array([[0, 0], [10, 0]]), 2.5),
                               [[0, -2.5], [10, -2.5]])
    same = np.array([[3.0, 4.0], [3.0, 4.0]])
    np.testing.assert_array_equal(figures.offset_right(same, 2.5), same)
    spike = np.array([[0, 0], [5, 0], [5, 0.1], [4, 0], [10, 0]], dtype=float)
    assert figures.offset_right(spike, 2.5).shape == spike.shape


def test_map_with_a_doubling_back_link_is_drawn(tmp_path):
    net = _net(3)
    figures.plot_rate_map(net, _est(net), tmp_path / "map.png")
    assert (tmp_path / "map.png").stat().st_size > 0


def test_rate_figure_size_does_not_grow_with_the_network(tmp_path):
    from PIL import Image

    net = _net(29, spike=False)  # 3,248 links
    est = _est(net)
    figures.plot_link_rates(est, tmp_path / "r.png")
    w, h = Image.open(tmp_path / "r.png").size
    assert len(net.links) > 3000 and w < 4000 and h < 1000
    shown = figures.widest_links(est, figures.MAX_RATE_LINKS)
    width = (est[est.method == "moving_observer"].set_index("link").eval(
        "upper_per_min - lower_per_min"))
    assert set(shown) == set(width.sort_values(ascending=False).index[:figures.MAX_RATE_LINKS])


def test_colour_scale_is_clipped_at_the_quantile(tmp_path, monkeypatch):
    net = _net(4, spike=False)
    est = _est(net)
    seen = {}
    real = figures._plt

    def spy():
        plt = real()
        orig = plt.Figure.colorbar

        def colorbar(self, mappable, **kw):
            seen["clim"] = mappable.get_clim()
            seen["extend"] = kw.get("extend")
            return orig(self, mappable, **kw)

        monkeypatch.setattr(plt.Figure, "colorbar", colorbar)
        return plt

    monkeypatch.setattr(figures, "_plt", spy)
    figures.plot_rate_map(net, est, tmp_path / "m.png")
    mo = est[est.method == "moving_observer"].rate_per_min.to_numpy()
    assert seen["clim"] == pytest.approx((0.0, np.quantile(mo, figures.COLOR_QUANTILE)))
    assert seen["extend"] == "max" and seen["clim"][1] < 10.0


def test_a_failing_figure_only_warns(tmp_path, monkeypatch):
    net = _net(3)

    def boom(*a, **k):
        raise ValueError("broken geometry")

    monkeypatch.setattr(figures, "plot_rate_map", boom)
    with pytest.warns(RuntimeWarning, match="map.png not written: ValueError: broken geometry"):
        problems = figures.write_run_figures(net, _est(net), tmp_path, title="t")
    assert problems == ["map.png not written: ValueError: broken geometry"]
    assert (tmp_path / "rates.png").is_file() and not (tmp_path / "map.png").exists()


def test_figure_process_draws_what_the_run_would_draw_in_process(tmp_path):
    net = _net(3)
    est = _est(net)
    with figures.FigureProcess(net) as figs:
        assert len(figs._procs) == 1  # a child (drawing the second figure in a fork)
        figs.submit(est, tmp_path, title="t")
        assert figs.result() == []
    assert figs._procs == []  # closed with the block
    inline = tmp_path / "inline"
    inline.mkdir()
    assert figures.write_run_figures(net, est, inline, title="t") == []
    for name in ("rates.png", "map.png"):
        assert (tmp_path / name).stat().st_size > 0
        # the same bytes: the child's warm-up and the axes it built ahead change nothing
        assert (tmp_path / name).read_bytes() == (inline / name).read_bytes(), name


def test_figure_process_problems_and_a_dead_child(tmp_path, monkeypatch):
    net = _net(3)

    def boom(*_a, **_k):
        raise ValueError("no map today")

    monkeypatch.setattr(figures, "plot_rate_map", boom)  # before the fork: the child has it
    seen: list[str] = []
    with figures.FigureProcess(net) as figs:
        figs.submit(_est(net), tmp_path, title="t")
        assert figs.result(warn=seen.append) == ["map.png not written: ValueError: no map today"]
    assert seen == ["map.png not written: ValueError: no map today"]
    assert (tmp_path / "rates.png").is_file() and not (tmp_path / "map.png").exists()
    monkeypatch.undo()
    # a child that died before its job: the figures are drawn in this process instead
    out = tmp_path / "dead"
    out.mkdir()
    with figures.FigureProcess(net) as figs:
        for proc in figs._procs:
            proc.kill()
            proc.join()
        figs.submit(_est(net), out, title="t")
        assert figs.result() == []
    assert (out / "rates.png").is_file() and (out / "map.png").is_file()


def test_figure_children_end_when_the_run_is_killed(tmp_path):
    """SIGKILL of the run (nothing cleans up) still ends its figure children at once."""
    import os
    import signal
    import subprocess
    import sys
    import time

    code = ("import sys, time\n"
            "from tests.campus_scenario.test_figures import _net\n"
            "from campus_scenario import figures\n"
            "figs = figures.FigureProcess(_net(3)).__enter__()\n"
            "print(' '.join(str(p.pid) for p in figs._procs), flush=True)\n"
            "time.sleep(60)\n")
    root = Path(__file__).resolve().parents[2]
    run = subprocess.Popen([sys.executable, "-c", code], cwd=root, stdout=subprocess.PIPE,
                           text=True)
    pids = [int(x) for x in run.stdout.readline().split()]
    assert len(pids) == 1
    run.send_signal(signal.SIGKILL)
    run.wait()
    deadline = time.monotonic() + 10.0
    alive = pids
    while alive and time.monotonic() < deadline:
        time.sleep(0.05)
        alive = [p for p in alive if _running(p)]
    for p in alive:  # leave nothing behind, even when the check fails
        os.kill(p, signal.SIGKILL)
    assert alive == []


def _running(pid: int) -> bool:
    import os

    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"  # a zombie has ended
    except FileNotFoundError:
        return False
    except OSError:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        return True
