"""The co-simulation loop: SUMO walks and drives, Python steers the shuttles and perceives.

Per SUMO step the loop (1) records ground-truth link entries (event-driven, see
:mod:`campus_scenario.groundtruth`), (2) steers each shuttle by drive links with the policy
(its route always reaches beyond the drive link it is on, so it never arrives; if SUMO still
removes it, the run fails), (3) logs each shuttle's pose and
(4) asks perception for the tracks it sees, from a SUMO context subscription of the persons
near the shuttle. Where the session has the compiled stepper (:mod:`sumo_net.stepper`) and
perception takes steps in bulk (the oracle), a step is one call into C++ that steps SUMO and
reads what (1)-(4) need; the poses and the persons near each shuttle stay there until they are
handed over in bulk (:meth:`CoSimulation.drain`): the same values, so the same outputs, at a
fraction of the cost of libsumo's per-call Python API. Stationary counters are SUMO's own E1
loops, read after the run. What SUMO reads (routes, detectors, a ``.sumocfg``) is written into
``workdir`` by :mod:`campus_scenario.sumo_files`, and the result keeps what its replay needs
(:attr:`SimulationResult.replay`: the routes the shuttles drove), which the ``sumo`` output
writer adds there.

The shuttle policy, the perception and anything that collects while the run simulates (a live
view, an output writer with a ``collect`` hook, :class:`campus_scenario.writers.Collector`)
are components passed in; the defaults are built from the scenario.
"""

from __future__ import annotations

import gc
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import pandas as pd

from campus_scenario.config import ScenarioConfig, replace
from campus_scenario.counters import CounterLayout, read_counts
from campus_scenario.crowd import Crowd, count_profile, draw_crowd
from campus_scenario.demand import (
    PERSON_LENGTH_M,
    Route,
    check_demand_size,
    link_rates,
    resolve_routes,
)
from campus_scenario.groundtruth import TruthCounter, TruthRecorder
from campus_scenario.oracle import OraclePerception
from campus_scenario.policies import make_policy
from campus_scenario.policy import ShuttlePolicy
from campus_scenario.sensing import Perception
from campus_scenario.signals import StopRequest
from campus_scenario.sumo_files import (
    COUNTERS_OUTPUT,
    Replay,
    edge_lane_lengths,
    sumo_options,
    write_sumo_files,
)
from campus_scenario.time_profile import mean_factor
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork, natural_key
from sumo_net.output_reader import attributes
from sumo_net.session import SumoSession, angle_to_yaw
from sumo_net.session_api import Session

#: How often (simulated s) the loop reports progress.
PROGRESS_EVERY_S = 10.0
#: SUMO's --seed is drawn uniformly below this (SUMO reads it as a signed 32-bit int).
SUMO_SEED_BOUND = 2**31 - 1


@dataclass
class SimulationResult:
    """What one co-simulation produced (all in SI units).

    Attributes
    ----------
    link_rate_per_s : ndarray, shape (L,)
        Configured (ground-truth) link rates, time-averaged over the run (1/s).
    truth : DataFrame
        Link-entry events: person, link, from_node, to_node, t_s, speed_mps, in_window
        (entries during the warm-up are kept: their walkers may pass a counter later).
    counter_count : ndarray of int, shape (L,)
        Stationary-counter counts per link.
    counter_per_period : ndarray of int, shape (L, P)
        Counts per ``counter_period_s``.
    tracks : DataFrame
        time_s, track_id, x_m, y_m, vx_mps, vy_mps (perception output).
    poses : DataFrame
        time_s, vehicle_id, x_m, y_m, yaw_rad.
    completed : bool
        False when the run was interrupted; ``sim_time_s`` then says how far it got.
    sumo_step_wall_s, sumo_start_wall_s : float
        Wall time spent inside SUMO's steps, and in SUMO's start (loading its inputs) (s).
    compiled_stepper : bool
        The loop stepped SUMO through the compiled stepper (:mod:`sumo_net.stepper`), not
        libsumo's Python API (the same results).
    replay : Replay or None
        The shuttles as they drove, for the replay of the run
        (:func:`campus_scenario.sumo_files.write_replay`).
    link_exits : DataFrame or None
        Link-exit events: person, link, t_s, passed (:meth:`TruthRecorder.exits_frame
        <campus_scenario.groundtruth.TruthRecorder.exits_frame>`); with ``truth``, each
        walker's time on each link.
    rule_per_period : ndarray of int or None, shape (L, P)
        The counting rule applied to the walkers, per link and counter period
        (:class:`campus_scenario.groundtruth.TruthCounter`): the counters under the
        non-interacting model, what SUMO's loops count beside them under striping.
    """

    net: PedestrianNetwork
    config: ScenarioConfig
    sumo_seed: int
    routes: list[Route]
    link_rate_per_s: np.ndarray
    truth: pd.DataFrame
    counter_count: np.ndarray
    counter_per_period: np.ndarray
    counter_period_s: float
    truth_passed_counter: np.ndarray
    warmup_s: float
    tracks: pd.DataFrame
    poses: pd.DataFrame
    completed: bool
    sim_time_s: float
    wall_s: float
    visits: dict[str, int] = field(default_factory=dict)
    person_of_track: dict[int, str] = field(default_factory=dict)
    perception: Any = None
    truth_polls: int = 0
    walk_speeds_mps: np.ndarray = field(default_factory=lambda: np.empty(0))
    crowd: Crowd | None = None
    sumo_step_wall_s: float = 0.0
    sumo_start_wall_s: float = 0.0
    compiled_stepper: bool = False
    replay: Replay | None = None
    link_exits: pd.DataFrame | None = None
    rule_per_period: np.ndarray | None = None

    @property
    def measured_s(self) -> float:
        """Length of the measurement window (after the warm-up) that was simulated (s)."""
        return max(0.0, self.sim_time_s - self.warmup_s)

    def truth_counts(self) -> np.ndarray:
        """Ground-truth link entries inside the measurement window, shape (L,)."""
        d = self.truth[self.truth["in_window"]]
        return d.groupby("link").size().reindex(self.net.link_ids, fill_value=0).to_numpy()


def check_scenario(cfg: ScenarioConfig, net: PedestrianNetwork
                   ) -> tuple[ScenarioConfig, list[Route]]:
    """Everything :func:`simulate` refuses before SUMO starts, without simulating: the count
    table, the demand's routes and size, the shuttle's configured start links.

    Returns
    -------
    cfg : ScenarioConfig
        With the count table's profile filled in (``demand.profile``) for this duration.
    routes : list of Route
    """
    if cfg.demand.count_table:
        cfg = replace(cfg, demand=replace(cfg.demand, profile=count_profile(
            cfg.demand, cfg.duration_s)))
    routes = resolve_routes(net, cfg.demand)
    check_demand_size(net, routes, cfg.demand, cfg.walkers)
    if cfg.shuttle.start_links or not net.drive_links:  # draws nothing: checks, or raises
        start_links(cfg, net, np.random.default_rng(0))
    return cfg, routes


def configured_rates(cfg: ScenarioConfig, net: PedestrianNetwork,
                     routes: list[Route] | None = None) -> np.ndarray:
    """Every link's configured (ground-truth) rate, time-averaged over the run, shape (L,),
    1/s (``cfg`` with its count profile resolved, as :func:`check_scenario` returns it)."""
    routes = resolve_routes(net, cfg.demand) if routes is None else routes
    return link_rates(net, routes) * mean_factor(cfg.demand, cfg.duration_s)


def start_links(cfg: ScenarioConfig, net: PedestrianNetwork,
                rng: np.random.Generator) -> list[str]:
    """The drive link each shuttle starts on (configured, or drawn without replacement).

    Drawn from :attr:`PedestrianNetwork.drive_links` (the largest strongly connected part of
    the shuttle's network, so it can drive on from anywhere it starts), in link-id order.

    Raises
    ------
    InputError
        No drive link, or a configured start that is not one.
    """
    drivable = sorted(net.drive_links, key=natural_key)
    if not drivable:
        src = net.source or "network"
        why = net.drive_note or (f"vehicle class {net.vclass!r}: no loop it can drive round")
        raise InputError(f"{src}: the shuttle can drive nowhere ({why})")
    if cfg.shuttle.start_links:
        for lid in cfg.shuttle.start_links:
            if lid not in net.drive_links:
                raise InputError(f"shuttle.start_links: {lid!r} is not a drive link of the "
                                 f"shuttle's strongly connected network (drive links look "
                                 f"like {drivable[0]!r}; `campus-mod net info` lists why "
                                 "some are left out)")
        return list(cfg.shuttle.start_links)
    k = cfg.shuttle.count
    idx = rng.choice(len(drivable), size=k, replace=k > len(drivable))
    return [drivable[i] for i in idx]


class Tick(Protocol):
    """Something the loop calls every ``every_s`` simulated seconds (it must not change the
    simulation: a live view reads the loop's state)."""

    every_s: float

    def __call__(self, loop: CoSimulation, s: Session, t_s: float) -> None: ...


#: The shuttle's route always reaches this many steps of driving beyond the end of the drive
#: link it is on: the loop steers only between steps, and a shuttle whose route ends within
#: one step's reach arrives (SUMO removes it). Two steps leave one step of margin.
ROUTE_AHEAD_STEPS = 2.0


@dataclass
class _Plan:
    """Where one shuttle is routed: the drive links of its SUMO route, in order.

    ``first[k]`` is the SUMO route index (passed edges included: SUMO keeps them) of the first
    edge of ``links[k]``; ``cur`` indexes the link it is on. Every planned link after the
    first was chosen by the policy after its predecessor.
    """

    links: list[str]
    first: list[int]
    cur: int = 0

    def end(self, net: PedestrianNetwork) -> int:
        """SUMO route length (edges) of the plan."""
        return self.first[-1] + len(net.drive_link(self.links[-1]).edges)

    def ahead_m(self, net: PedestrianNetwork) -> float:
        """Length of the planned links after the current one (m)."""
        return float(sum(net.drive_link(x).length_m for x in self.links[self.cur + 1:]))


class CoSimulation:
    """The per-step logic of one co-simulation, over any :class:`Session`.

    Each step (:meth:`step`): ground truth records link entries; at the end of the warm-up
    the measurement begins (:meth:`begin_measurement`: ground truth's snapshot of who has
    passed each counter, then the shuttles start); then, for every running shuttle, its pose
    is logged (:attr:`poses`), its first step subscribes to the persons near it, and every
    later step steers it (:meth:`steer`) and hands the persons near it to perception
    (:meth:`Perception.observe <campus_scenario.sensing.Perception.observe>`).

    Steering is by drive links (:attr:`PedestrianNetwork.drive_links`, chains of SUMO edges):
    a shuttle's SUMO route is the whole drive link it is on plus at least the next one, and
    always reaches :data:`ROUTE_AHEAD_STEPS` steps of driving beyond the end of the current
    link, so that it cannot arrive even where it passes several short edges in one step.

    Parameters
    ----------
    net : PedestrianNetwork
    policy : ShuttlePolicy
    perception : Perception
    truth : TruthRecorder
    starts : list of str
        The drive link each shuttle starts on; shuttle ``k`` is ``gem{k}``.
    speed_mps : float
        Shuttle speed held by SUMO.
    policy_rng : numpy.random.Generator
        The policy's tie-breaks.
    warmup_steps : int
        Steps before the measurement starts (0: the shuttles start before the first step).
    """

    def __init__(self, net: PedestrianNetwork, policy: ShuttlePolicy, perception: Perception,
                 truth: TruthRecorder, starts: list[str], speed_mps: float,
                 policy_rng: np.random.Generator, warmup_steps: int) -> None:
        self.net = net
        self.policy = policy
        self.perception = perception
        self.truth = truth
        self.starts = list(starts)
        self.vehicles = [f"gem{k}" for k in range(len(starts))]
        self.speed_mps = float(speed_mps)
        self.policy_rng = policy_rng
        self.warmup_steps = int(warmup_steps)
        self.radius_m = float(perception.candidate_radius_m)
        self.ahead_m = ROUTE_AHEAD_STEPS * self.speed_mps * truth.step_s
        self.poses: list[tuple[float, str, float, float, float]] = []
        self.at_start: dict[tuple[str, int], bool] = {}
        self.plans: dict[str, _Plan] = {}
        self._index: dict[str, int] = {}
        self._subscribed: set[str] = set()
        self._k = 0
        self.counters: CounterLayout | None = None
        #: Poses the compiled stepper kept (:meth:`drain`), after :attr:`poses`.
        self.pose_chunks: list[pd.DataFrame] = []
        #: :meth:`run` steps through the compiled stepper.
        self.compiled = False
        #: When each shuttle was added (s): SUMO inserted it in the step that began then.
        self.departs_s: dict[str, float] = {}
        #: Counts the counters' periods where SUMO's loops count no persons (the
        #: non-interacting model): :meth:`run` snapshots it at every period boundary after
        #: the warm-up.
        self.truth_counter: TruthCounter | None = None

    def _choose_after(self, vid: str, did: str) -> str:
        options = self.net.drive_successors.get(did, ())
        if not options:
            raise InputError(f"{self.net.source or 'network'}: the shuttle has no drive link "
                             f"after {did!r} (a dead end outside its strongly connected "
                             "network)")
        return self.policy.choose(vid, did, options, self.policy_rng)

    def _extend(self, vid: str, plan: _Plan) -> bool:
        """Plan the current link's successor, and more until the route reaches far enough
        beyond the current link; True when links were added."""
        added = False
        while len(plan.links) == plan.cur + 1 or plan.ahead_m(self.net) < self.ahead_m:
            nxt = self._choose_after(vid, plan.links[-1])
            plan.first.append(plan.end(self.net))
            plan.links.append(nxt)
            added = True
        return added

    def _route(self, plan: _Plan, from_index: int) -> list[str]:
        edges = [e for x in plan.links for e in self.net.drive_link(x).edges]
        return edges[from_index - plan.first[0]:]

    def start_shuttles(self, s: Session) -> None:
        """Insert every shuttle on its start link, routed to the policy's first choice."""
        for vid, did in zip(self.vehicles, self.starts, strict=True):
            self.policy.visited(vid, did)
            plan = _Plan([did], [0])
            self._extend(vid, plan)
            self.plans[vid] = plan
            s.add_vehicle(vid, self._route(plan, 0), type_id="gem", speed_mps=self.speed_mps)
            # SUMO inserts it in the step that begins now, as it inserts a vehicle of a route
            # file that departs at this time
            self.departs_s[vid] = s.time_s

    def begin_measurement(self, s: Session) -> None:
        """The warm-up is over: note who has passed each counter, start the shuttles."""
        self.at_start = self.truth.passed_middle(s)
        self.start_shuttles(s)

    def step(self, s: Session) -> float:
        """Advance SUMO one step and do the loop's work; returns the new time (s).

        Raises
        ------
        InputError
            A shuttle left the simulation (SUMO let it arrive or removed it).
        """
        if self._k == 0 and self.warmup_steps == 0:
            self.start_shuttles(s)
        t = s.step()
        self._k += 1
        self.truth.step(s)
        if self._k == self.warmup_steps:
            self.begin_measurement(s)
        for vid in s.arrived_vehicle_ids():
            if vid in self.plans:
                self._left(vid, t)
        for vid in s.vehicle_id_list():
            pose = s.vehicle_pose(vid)
            self.poses.append((t, vid, *pose))  # poses.csv
            if vid not in self._subscribed:
                s.subscribe_persons_near(vid, self.radius_m)
                self._subscribed.add(vid)
                continue
            self.steer(s, vid)
            self.perception.observe(t, vid, pose, s.persons_near(vid))
        return t

    def step_compiled(self, s: SumoSession, stepper: Any, max_steps: int = 1) -> float:
        """:meth:`step` through the compiled stepper (:meth:`SumoSession.stepper
        <sumo_net.session.SumoSession.stepper>`): the same work on the same values, with the
        poses and the persons near each shuttle kept in the stepper until :meth:`drain`.

        With ``max_steps`` > 1 it advances up to that many steps in one call, ending after the
        first step in which the loop has something to do (a person departed or arrived, a
        shuttle left, entered an edge or appeared, a ground-truth poll is due): in the steps
        before it the loop would only have logged poses and persons near, which the stepper
        keeps for every step all the same. The caller bounds ``max_steps`` by the next step at
        which it acts itself (:meth:`_quiet_steps`)."""
        if self._k == 0 and self.warmup_steps == 0:
            self.start_shuttles(s)
        try:
            if max_steps > 1:
                t, departed, arrived, left, vehicles, index, n = stepper.step_until(
                    max_steps, self.truth.next_due_s())
            else:
                t, departed, arrived, left, vehicles, index = stepper.step()
                n = 1
        except stepper.Error as exc:
            raise s.failure(exc) from None
        s.stepped(t)
        self._k += n
        self.truth.step(s, arrived, departed)
        if self._k == self.warmup_steps:
            self.begin_measurement(s)
        for vid in left:
            if vid in self.plans:
                self._left(vid, t)
        for vid, idx in zip(vehicles, index, strict=True):
            if vid not in self._subscribed:
                s.subscribe_persons_near(vid, self.radius_m)
                stepper.watch(vid)
                self._subscribed.add(vid)
                continue
            self.steer(s, vid, idx)
        return t

    def drain(self, stepper: Any) -> None:
        """Hand what the stepper kept to perception (persons near) and :attr:`pose_chunks`."""
        # SUMO's doubles as they were, and their yaws as libsumo's reads give them
        # (sumo_net.session.angle_to_yaw)
        names, t, veh, x, y, angle, count, ids, px, py, speed, pangle = stepper.drain_near()
        if t:
            poses = np.column_stack([np.frombuffer(x), np.frombuffer(y),
                                     angle_to_yaw(np.frombuffer(angle))])
            self.perception.observe_many(
                np.frombuffer(t), np.array(names, dtype=object)[np.frombuffer(veh, np.int32)],
                poses, np.frombuffer(count, np.int64), ids,
                np.column_stack([np.frombuffer(px), np.frombuffer(py)]), np.frombuffer(speed),
                angle_to_yaw(np.frombuffer(pangle)))
        names, t, veh, x, y, angle = stepper.drain_poses()
        if t:
            self.pose_chunks.append(pd.DataFrame({
                "time_s": np.frombuffer(t),
                "vehicle_id": np.array(names, dtype=object)[np.frombuffer(veh, np.int32)],
                "x_m": np.frombuffer(x), "y_m": np.frombuffer(y),
                "yaw_rad": angle_to_yaw(np.frombuffer(angle))}))

    def poses_frame(self) -> pd.DataFrame:
        """poses.csv: time_s, vehicle_id, x_m, y_m, yaw_rad of every shuttle and step."""
        if not self.pose_chunks:
            return _poses_frame(self.poses)
        chunks = [_poses_frame(self.poses)] if self.poses else []
        return pd.concat([*chunks, *self.pose_chunks], ignore_index=True)

    def _left(self, vid: str, t_s: float) -> None:
        plan = self.plans[vid]
        raise InputError(
            f"{self.net.source or 'network'}: shuttle {vid} left the simulation at "
            f"t={t_s:.1f} s on drive link {plan.links[plan.cur]!r} (SUMO ended its route or "
            "removed it); nothing would be observed from then on")

    def steer(self, s: Session, vid: str, idx: int | None = None) -> None:
        """When a shuttle has entered a new edge of its route, tell the policy about every drive
        link it has entered since, and extend its route when it no longer reaches far enough.

        The first time a shuttle is steered it is planned afresh from the link it is on, as
        though it had just entered it (the policy is told again and chooses again): SUMO
        inserts a vehicle one step after it is added, and the loop sees it one step later.
        ``idx``: its route index after this step, when already read.
        """
        if idx is None:
            idx = s.vehicle_route_index(vid)
        plan = self.plans[vid]
        first = vid not in self._index
        if not first and idx == self._index[vid]:
            return
        self._index[vid] = idx
        while plan.cur + 1 < len(plan.links) and plan.first[plan.cur + 1] <= idx:
            plan.cur += 1
            self.policy.visited(vid, plan.links[plan.cur])
        if first:
            self.policy.visited(vid, plan.links[plan.cur])
            del plan.links[plan.cur + 1:], plan.first[plan.cur + 1:]
        if plan.cur > 0:  # forget the links behind
            del plan.links[:plan.cur], plan.first[:plan.cur]
            plan.cur = 0
        if self._extend(vid, plan) or first:
            s.set_route(vid, self._route(plan, idx))

    def run(self, s: Session, n_steps: int,
            progress: Callable[[float, float], None] | None = None,
            t_end_s: float = 0.0, stop: StopRequest | None = None,
            tick: Tick | None = None) -> bool:
        """Step ``n_steps`` times; False when stopped (``stop`` requested before a step, or
        Ctrl-C without a handler), True when done. ``tick(loop, session, t_s)`` is called
        every ``tick.every_s`` simulated seconds (e.g. a live view's publisher)."""
        report_every = max(1, round(PROGRESS_EVERY_S / self.truth.step_s))
        tick_every = max(1, round(tick.every_s / self.truth.step_s)) if tick else 0
        stepper = self._stepper(s, tick)
        self.compiled = stepper is not None
        multi = stepper is not None and hasattr(stepper, "step_until")
        advance = (partial(self.step_compiled, s, stepper) if stepper is not None
                   else partial(self.step, s))
        drain_every = DRAIN_EVERY_STEPS if stepper is not None else 0
        counter = self.truth_counter
        count_every = (max(1, round(counter.period_s / self.truth.step_s))
                       if counter is not None else 0)
        # steps at which the loop acts whatever SUMO does: hand-overs, progress
        every = [e for e in (drain_every, report_every if progress is not None else 0) if e]
        k0 = self._k
        k = 0
        try:
            while k < n_steps:
                if stop is not None and stop.signum:
                    return False
                t = advance(self._quiet_steps(k, n_steps, every, count_every)) if multi \
                    else advance()
                k = self._k - k0
                if drain_every and k % drain_every == 0:
                    self.drain(stepper)
                if (count_every and k > self.warmup_steps
                        and (k - self.warmup_steps) % count_every == 0):
                    counter.snapshot(s, t)
                if progress is not None and k % report_every == 0:
                    progress(t, t_end_s)
                if tick is not None and k % tick_every == 0:
                    tick(self, s, t)
        except KeyboardInterrupt:
            return False
        finally:
            if stepper is not None:
                self.drain(stepper)
        return True

    def _quiet_steps(self, k: int, n_steps: int, every: list[int], count_every: int) -> int:
        """How many steps from step ``k`` on the compiled stepper may take in one call: up to
        the next step at which the loop acts whatever SUMO does (the end of the run or of the
        warm-up, a multiple of one of ``every``, a counting period's end), and one while a
        shuttle waits for its first steering."""
        if any(v not in self._index for v in self._subscribed):
            return 1
        limit = n_steps - k
        for e in every:
            limit = min(limit, e - k % e)
        warm = self.warmup_steps
        if k < warm:
            limit = min(limit, warm - k)
        elif count_every:
            limit = min(limit, count_every - (k - warm) % count_every)
        return max(1, limit)

    def _stepper(self, s: Session, tick: Tick | None) -> Any:
        """The compiled stepper where it can do this run's steps: a SUMO session that has one,
        a perception that takes steps in bulk (``observe_many``), no tick (a live view reads
        the poses as they come)."""
        get = getattr(s, "stepper", None)
        if get is None or tick is not None or not hasattr(self.perception, "observe_many"):
            return None
        return get()


#: Steps between two hand-overs of what the compiled stepper keeps (poses, persons near): what
#: is held besides the results stays bounded however long the run.
DRAIN_EVERY_STEPS = 4096


#: Allocations between two collections of the youngest generation during the loop (Python's
#: default is 700): each step makes a few hundred short-lived containers and hardly any
#: reference cycles, so collecting that often only costs time.
LOOP_GC_THRESHOLD = 50_000


@contextmanager
def _loop_gc() -> Iterator[None]:
    """Garbage collection for the loop: everything alive before it (modules, the network, the
    scenario) is frozen out of the collector's passes, and young objects are collected every
    :data:`LOOP_GC_THRESHOLD` allocations; both are restored afterwards. Only when objects are
    freed changes, never what a run computes."""
    old = gc.get_threshold()
    gc.freeze()
    gc.set_threshold(max(old[0], LOOP_GC_THRESHOLD), *old[1:])
    try:
        yield
    finally:
        gc.set_threshold(*old)
        gc.unfreeze()


def simulate(
    cfg: ScenarioConfig,
    net: PedestrianNetwork,
    workdir: Path,
    rng: np.random.Generator,
    perception: Perception | None = None,
    progress: Callable[[float, float], None] | None = None,
    stop: StopRequest | None = None,
    tick: Tick | None = None,
    policy: ShuttlePolicy | None = None,
    writers: Sequence[Any] = (),
) -> SimulationResult:
    """Run one co-simulation.

    Parameters
    ----------
    cfg : ScenarioConfig
    net : PedestrianNetwork
        Must come from a ``.net.xml`` (``net.source``).
    workdir : Path
        Where SUMO's inputs and the counters' output are written.
    rng : numpy.random.Generator
        The run's generator; SUMO's seed, the start links and policy tie-breaks come from it.
    perception : Perception, optional
        Default: :class:`OraclePerception` over ``cfg.observer``'s sensing region.
    progress : callable, optional
        Called as ``progress(sim_time_s, duration_s)`` about once per simulated 10 s.
    stop : StopRequest, optional
        Checked before every step (see :mod:`campus_scenario.signals`).
    tick : Tick, optional
        Called every ``tick.every_s`` simulated seconds with the loop (``loop.counters``: the
        counter layout) and the session.
    policy : ShuttlePolicy, optional
        Steers the shuttles; default :func:`campus_scenario.policies.make_policy` of ``cfg``.
    writers : sequence of OutputWriter, optional
        The run's output writers (:mod:`campus_scenario.writers`): those that collect during
        the run (``every_s`` and ``collect(loop, session, t_s)``,
        :class:`campus_scenario.writers.Collector`) are called every ``every_s`` simulated
        seconds, like ``tick``; the others wait for the end of the run and are not called
        here. With a tick or a collecting writer the loop steps SUMO through libsumo's Python
        API (the same results, slower).

    Notes
    -----
    A stop request, or Ctrl-C (KeyboardInterrupt) without a handler, ends the run cleanly at
    a step boundary: the result holds what exists, with ``completed = False``.
    """
    cfg, routes = check_scenario(cfg, net)
    sumo_seed = int(rng.integers(0, SUMO_SEED_BOUND))
    policy_rng, start_rng = rng.spawn(2)
    starts = start_links(cfg, net, start_rng)
    crowd = None
    if cfg.walkers.realistic:  # walkers drawn here, one by one (the plain world: personFlows)
        (crowd_rng,) = rng.spawn(1)
        crowd = draw_crowd(net, routes, cfg.demand, cfg.walkers, cfg.duration_s, cfg.warmup_s,
                           crowd_rng)
    net_copy, rou, add, layout = write_sumo_files(cfg, net, routes, workdir, sumo_seed, crowd)
    lam = configured_rates(cfg, net, routes)
    perception = perception or OraclePerception(cfg.observer,
                                                cfg.perception.candidate_margin_m)
    policy = policy if policy is not None else make_policy(cfg, net)
    truth = TruthRecorder(net, edge_lane_lengths(net), cfg.step_s, cfg.walkers.speed_mean_mps,
                          PERSON_LENGTH_M, crowd=crowd, walkers=cfg.walkers)
    warm = round(cfg.warmup_s / cfg.step_s)
    n_steps = warm + round(cfg.duration_s / cfg.step_s)
    t_start = warm * cfg.step_s
    t_end = n_steps * cfg.step_s
    loop = CoSimulation(net, policy, perception, truth, starts, cfg.shuttle.speed_mps,
                        policy_rng, warm)
    # the counting rule on the walkers: the counters where SUMO's loops count no persons (the
    # non-interacting model), and beside the loops otherwise (only reads: SUMO is unchanged)
    loop.truth_counter = TruthCounter(truth, layout.period_s)
    wall0 = time.perf_counter()
    tripinfo = workdir / "tripinfo.out.xml"
    options = sumo_options(cfg.sumo.pedestrian_model)
    with SumoSession(net_copy, routes=[rou], additional=[add], step_s=cfg.step_s,
                     seed=sumo_seed, options=[*options, "--end", f"{t_end:g}",
                                              "--tripinfo-output", str(tripinfo)]) as s:
        loop.counters = layout
        with _loop_gc():
            completed = loop.run(s, n_steps, progress, t_end, stop,
                                 _ticks(tick, writers, cfg.step_s))
        sim_time = s.time_s
        at_end = truth.passed_middle(s)
        running = set(s.vehicle_id_list())
        driven = {vid: s.vehicle_route(vid) for vid in loop.departs_s if vid in running}
        sumo_wall, sumo_start = s.sumo_step_wall_s, s.sumo_start_wall_s
    wall = time.perf_counter() - wall0

    truth_df = truth.entries_frame()
    truth_df["in_window"] = (truth_df["t_s"] >= t_start) & (truth_df["t_s"] < sim_time)
    before = truth.passed_by(loop.at_start, t_start) if warm else set()
    after = truth.passed_by(at_end, sim_time)
    _, rule_per = loop.truth_counter.counts(before, after, t_start, max(sim_time, t_start),
                                            len(net.links))
    if cfg.sumo.interacting:
        counts, per = read_counts(workdir / COUNTERS_OUTPUT, layout, net, t_start,
                                  max(sim_time, t_start))
    else:
        counts, per = rule_per.sum(axis=1), rule_per
    index = {lid: i for i, lid in enumerate(net.link_ids)}
    passed = np.array([(p, index[lid]) in after and (p, index[lid]) not in before
                       for p, lid in zip(truth_df["person"].tolist(), truth_df["link"].tolist(),
                                         strict=True)], dtype=bool)
    return SimulationResult(
        net=net, config=cfg, sumo_seed=sumo_seed, routes=routes, link_rate_per_s=lam,
        truth=truth_df, counter_count=counts, counter_per_period=per,
        counter_period_s=layout.period_s, truth_passed_counter=passed, warmup_s=t_start,
        tracks=perception.finish(), poses=loop.poses_frame(), completed=completed,
        sim_time_s=sim_time, wall_s=wall, visits=dict(policy.visits),
        person_of_track=perception.person_of_track, truth_polls=truth.polls,
        walk_speeds_mps=realised_walk_speeds(tripinfo), perception=perception, crowd=crowd,
        sumo_step_wall_s=sumo_wall, sumo_start_wall_s=sumo_start,
        compiled_stepper=loop.compiled, link_exits=truth.exits_frame(),
        rule_per_period=rule_per,
        replay=Replay(workdir, net_copy.name, sumo_seed, dict(loop.departs_s), driven, sim_time),
    )


class _Collectors:
    """One tick for the loop that calls a tick and collectors, each every its own
    ``every_s`` (rounded to whole steps, as the loop rounds a tick's)."""

    def __init__(self, ticks: list[Tick], step_s: float) -> None:
        self.ticks = ticks
        self.every_s = step_s
        self._every = [max(1, round(t.every_s / step_s)) for t in ticks]
        self._k = 0

    def __call__(self, loop: CoSimulation, s: Session, t_s: float) -> None:
        self._k += 1
        for tick, every in zip(self.ticks, self._every, strict=True):
            if self._k % every == 0:
                tick(loop, s, t_s)


class _CollectHook:
    """A collector (``collect(loop, session, t_s)`` every ``every_s``) as a tick."""

    def __init__(self, collector: Any) -> None:
        self.collector = collector
        self.every_s = float(collector.every_s)

    def __call__(self, loop: CoSimulation, s: Session, t_s: float) -> None:
        self.collector.collect(loop, s, t_s)


def _ticks(tick: Tick | None, collectors: Sequence[Any], step_s: float) -> Tick | None:
    """The loop's tick: ``tick`` itself (or None) when nothing collects, else one that calls
    ``tick`` and every collector, each at its own interval."""
    hooks: list[Tick] = [tick] if tick is not None else []
    hooks += [_CollectHook(c) for c in collectors
              if callable(getattr(c, "collect", None)) and hasattr(c, "every_s")]
    if not hooks:
        return None
    if len(hooks) == 1 and hooks[0] is tick:
        return tick
    return _Collectors(hooks, step_s)


def realised_walk_speeds(tripinfo: Path) -> np.ndarray:
    """Walking speed each finished walk realised (route length / duration) from SUMO's
    tripinfo output, shape (n,), m/s."""
    out = []
    for duration, length in attributes(tripinfo, "walk", ("duration", "routeLength"), "0"):
        d = float(duration)
        if d > 0:
            out.append(float(length) / d)
    return np.asarray(out)


def _poses_frame(rows: list[tuple[float, str, float, float, float]]) -> pd.DataFrame:
    cols = ["time_s", "vehicle_id", "x_m", "y_m", "yaw_rad"]
    if not rows:
        return pd.DataFrame({c: [] for c in cols})
    return pd.DataFrame(rows, columns=cols)
