"""A user's shuttle policy and perception model: one class and one registration line each,
then named on the command line (``run --policy``, ``run --perception``) and run end to end on
the shipped campus, with no other module touched."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import ClassVar

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.config import replace
from campus_scenario.oracle import OraclePerception
from campus_scenario.perceptions import PERCEPTIONS
from campus_scenario.policies import POLICIES

pytestmark = pytest.mark.sumo


def _line(net, did: str) -> np.ndarray:
    """The drive link's path as an (n, 2) array: its walking link's centre line, else its own
    geometry, else straight between its junctions."""
    if did in net.links:
        return np.asarray(net.link(did).geometry.coords)
    dl = net.drive_link(did)
    if dl.geometry is not None:
        return np.asarray(dl.geometry.coords)
    return np.array([net.node_xy(dl.from_node), net.node_xy(dl.to_node)])


def _heading(xy: np.ndarray, at_end: bool) -> float:
    """Heading (rad, counter-clockwise from +x) of a path's first or last segment."""
    a, b = (xy[-2], xy[-1]) if at_end else (xy[0], xy[1])
    return math.atan2(b[1] - a[1], b[0] - a[0])


class AlwaysRight:
    """Toy policy: always turn right (the option whose initial heading is the most clockwise
    from the current link's end heading; the way back only when there is nothing else)."""

    #: Every policy a run built, so the test can read what each was asked and answered.
    built: ClassVar[list[AlwaysRight]] = []

    def __init__(self, cfg, net) -> None:
        self.net = net
        self.visits: dict[str, int] = dict.fromkeys(net.drive_successors, 0)
        self.choices: list[tuple[str, str, tuple[str, ...], str]] = []
        self.entered: list[tuple[str, str]] = []
        AlwaysRight.built.append(self)

    def visited(self, vehicle: str, link: str) -> None:
        self.visits[link] = self.visits.get(link, 0) + 1
        self.entered.append((vehicle, link))

    def choose(self, vehicle: str, link: str, options: tuple[str, ...],
               rng: np.random.Generator) -> str:
        rev = self.net.drive_reverse_id(link)
        cand = [o for o in options if o != rev] or list(options)
        end = _heading(_line(self.net, link), at_end=True)
        # turn angle in (-pi, pi]: negative is clockwise (right)
        turn = [math.pi - (math.pi - _heading(_line(self.net, o), at_end=False) + end)
                % (2 * math.pi) for o in cand]
        pick = cand[int(np.argmin(turn))]
        self.choices.append((vehicle, link, options, pick))
        return pick


class ShortOracle:
    """Toy perception: the oracle with its sensing range cut to 5 m."""

    RANGE_M = 5.0
    built: ClassVar[list[ShortOracle]] = []

    def __init__(self, cfg, net, rng) -> None:
        near = replace(cfg.observer, range_m=self.RANGE_M)
        self.inner = OraclePerception(near, cfg.perception.candidate_margin_m)
        self.observed = 0
        ShortOracle.built.append(self)

    @property
    def candidate_radius_m(self) -> float:
        return self.inner.candidate_radius_m

    @property
    def person_of_track(self) -> dict[int, str]:
        return self.inner.person_of_track

    def observe(self, t_s, vehicle, pose, persons) -> None:
        self.observed += 1
        self.inner.observe(t_s, vehicle, pose, persons)

    def finish(self) -> pd.DataFrame:
        return self.inner.finish()


@pytest.fixture
def toys():
    POLICIES.register("always_right", AlwaysRight)
    PERCEPTIONS.register("short_oracle", ShortOracle)
    AlwaysRight.built.clear()
    ShortOracle.built.clear()
    yield
    POLICIES.unregister("always_right")
    PERCEPTIONS.unregister("short_oracle")


def _rightmost(net, link: str, options: tuple[str, ...]) -> str:
    """The rightmost option, computed another way than the policy does (cross and dot products
    of the unit directions)."""
    xy = _line(net, link)
    d = (xy[-1] - xy[-2]) / np.linalg.norm(xy[-1] - xy[-2])
    back = net.drive_reverse_id(link)
    cand = [o for o in options if o != back] or list(options)
    best, best_angle = cand[0], math.inf
    for o in cand:
        oxy = _line(net, o)
        e = (oxy[1] - oxy[0]) / np.linalg.norm(oxy[1] - oxy[0])
        angle = math.atan2(d[0] * e[1] - d[1] * e[0], float(d @ e))
        if angle < best_angle - 1e-9:
            best, best_angle = o, angle
    return best


def test_a_registered_policy_drives_the_shuttle(toys, tmp_path: Path, campus_net) -> None:
    out = tmp_path / "right"
    assert main(["run", "--policy", "always_right", "--duration", "120", "--seed", "5",
                 "--out", str(out), "--quiet"]) == 0
    (pol,) = AlwaysRight.built
    assert len(pol.choices) >= 3, "the policy was hardly consulted"
    # a real choice: somewhere the rightmost was one of several ways on, not the way back
    assert any(len(set(opts) - {campus_net.drive_reverse_id(lk)}) > 1
               for _, lk, opts, _ in pol.choices)
    for _, link, opts, pick in pol.choices:
        assert pick in opts and pick == _rightmost(campus_net, link, opts), (link, opts, pick)
    # the shuttle drove what the policy chose: every link it entered after its start link was
    # a choice, and summary.json reports the policy's own visit counts
    entered = [lk for _, lk in pol.entered]
    chosen = {pick for *_, pick in pol.choices}
    assert set(entered[1:]) - {entered[0]} <= chosen
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"]["shuttle"]["policy"] == "always_right"
    visits = summary["link_visits"]
    assert visits == pol.visits
    assert sum(visits.values()) == len(pol.entered)
    assert {k for k, v in visits.items() if v} == set(entered)


def test_a_registered_perception_makes_the_tracks(toys, tmp_path: Path) -> None:
    out = tmp_path / "short"
    rc = main(["run", "--perception", "short_oracle", "--duration", "120", "--seed", "5",
               "--out", str(out), "--quiet"])
    (perc,) = ShortOracle.built
    assert perc.observed > 0
    tracks = pd.read_csv(out / "tracks.csv")
    poses = pd.read_csv(out / "poses.csv")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"]["perception"]["mode"] == "short_oracle"
    assert rc == 0 and len(tracks) > 0
    # every tracked position lies within the toy's 5 m of the shuttle at that instant
    both = tracks.merge(poses, on="time_s", suffixes=("", "_shuttle"))
    assert len(both) == len(tracks)
    dist = np.hypot(both["x_m"] - both["x_m_shuttle"], both["y_m"] - both["y_m_shuttle"])
    assert dist.max() <= ShortOracle.RANGE_M + 1e-6


def test_unknown_names_list_the_registered_ones(toys, capsys) -> None:
    for flag, name in (("--policy", "always_right"), ("--perception", "short_oracle")):
        with pytest.raises(SystemExit) as exc:
            main(["run", flag, "nowhere"])
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert f"{flag}: invalid choice: 'nowhere'" in err and f"'{name}'" in err, err
