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
    # one row per shown link: bounded by MAX_RATE_LINKS rows, not by the 3,248 links
    assert len(net.links) > 3000 and w < 2000 and h < 2000
    shown = figures.widest_links(est, figures.MAX_RATE_LINKS)
    width = (est[est.method == "moving_observer"].set_index("link").eval(
        "upper_per_min - lower_per_min"))
    assert set(shown) == set(width.sort_values(ascending=False).index[:figures.MAX_RATE_LINKS])


def _spy_colorbar(monkeypatch) -> dict:
    seen: dict = {}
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
    return seen


def _with_exposure(est: pd.DataFrame) -> pd.DataFrame:
    """The outlier (moving observer, first link) seen for 2 s; every other row for 600 s."""
    est = est.copy()
    est["exposure_s"] = 600.0
    est.loc[0, "exposure_s"] = 2.0
    return est


def test_colour_scale_is_the_quantile_of_the_reliable_rates(tmp_path, monkeypatch):
    from campus_scenario.certainty import colour_top
    from campus_scenario.view import colour_scale

    net = _net(4, spike=False)
    est = _with_exposure(_est(net))
    seen = _spy_colorbar(monkeypatch)
    figures.plot_rate_map(net, est, tmp_path / "m.png")
    sure = est[est["exposure_s"] >= 60.0]
    top = np.quantile(sure["rate_per_min"], figures.COLOR_QUANTILE)
    assert seen["clim"] == pytest.approx((0.0, top))
    # the 500 ped/min link seen for 2 s neither sets the scale nor counts as reliable
    assert seen["clim"][1] < 3.0 and seen["extend"] == "max"
    # the view computes its scale from the same rows by the same rule
    assert colour_scale(est["rate_per_min"].tolist(),
                        exposure_s=est["exposure_s"].tolist())["vmax"] == pytest.approx(top)
    assert colour_top(est["rate_per_min"], est["exposure_s"]) == pytest.approx(top)


def test_map_legend_states_the_exposure_rule_and_counts(tmp_path, monkeypatch):
    net = _net(4, spike=False)
    est = _with_exposure(_est(net))
    est.loc[(est["method"] == "moving_observer") & (est["link"] == net.link_ids[1]),
            ["rate_per_min", "exposure_s"]] = [np.nan, 0.0]
    labels: list[str] = []
    real = figures._plt

    def spy():
        plt = real()
        orig = plt.Axes.legend

        def legend(self, *a, **kw):
            labels.extend(h.get_label() for h in kw.get("handles", []))
            return orig(self, *a, **kw)

        monkeypatch.setattr(plt.Axes, "legend", legend)
        return plt

    monkeypatch.setattr(figures, "_plt", spy)
    figures.plot_rate_map(net, est, tmp_path / "m.png")
    n = len(net.link_ids)
    assert labels[:3] == [f"reliable: >= 60 s of exposure ({n - 2})",
                          "faded: < 60 s of exposure (not reliable) (1)",
                          "not observed (1)"]


def test_rate_figure_marks_unobserved_and_low_exposure_links(tmp_path, monkeypatch):
    net = _net(3, spike=False)
    est = _with_exposure(_est(net))
    est.loc[(est["method"] == "moving_observer") & (est["link"] == net.link_ids[1]),
            ["rate_per_min", "lower_per_min", "upper_per_min", "exposure_s"]] = [
                np.nan, np.nan, np.nan, 0.0]
    labels: list[str] = []
    real = figures._plt

    def spy():
        plt = real()
        orig = plt.Axes.legend

        def legend(self, *a, **kw):
            out = orig(self, *a, **kw)
            labels.extend(t.get_text() for t in out.get_texts())
            return out

        monkeypatch.setattr(plt.Axes, "legend", legend)
        return plt

    monkeypatch.setattr(figures, "_plt", spy)
    figures.plot_link_rates(est, tmp_path / "r.png")
    assert "moving observer: not observed" in labels
    assert "moving observer, faded: < 60 s of exposure (not reliable)" in labels


def test_rate_figure_is_readable_at_74_links(tmp_path):
    from PIL import Image

    net = _net(6, spike=False)  # 6 x 6 grid: 120 directed links; the first 74 drawn
    est = _est(net)
    keep = net.link_ids[:74]
    figures.plot_link_rates(est[est["link"].isin(keep)], tmp_path / "r.png")
    w, h = Image.open(tmp_path / "r.png").size
    # one row per link at 130 dpi: >= 20 px per label row, the figure taller than wide
    assert h / 74 >= 20 and w <= 1100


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


def test_estimate_figure_draws_reliable_faded_and_unobserved_links(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    from observer.estimate_figures import write_figures

    est = pd.DataFrame({"link": ["a->b", "b->a", "b->c"], "rate_per_min": [1.5, 9.0, np.nan],
                        "lower_per_min": [1.0, 2.0, np.nan], "upper_per_min": [2.0, 30.0, np.nan],
                        "exposure_s": [600.0, 5.0, 0.0], "observations": [10, 1, 0]})
    labels: list[str] = []
    orig = plt.Axes.legend

    def legend(self, *a, **kw):
        out = orig(self, *a, **kw)
        labels.extend(t.get_text() for t in out.get_texts())
        return out

    monkeypatch.setattr(plt.Axes, "legend", legend)
    paths = write_figures(est, pd.DataFrame(), tmp_path)
    assert [p.name for p in paths] == ["estimates.png", "profile.png"]
    assert set(labels) == {"moving observer, reliable (>= 60 s of exposure)",
                           "faded: < 60 s of exposure (not reliable)", "not observed"}
