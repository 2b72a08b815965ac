"""The ``campus-mod`` command line.

Every subcommand exits 0 on success and 2 on bad input, with one line on stderr that names
the file, the field and what was expected (:class:`sumo_net.errors.InputError`);
:data:`EXIT_NOTHING_OBSERVED` when a run or an estimate observed no link (its outputs are
written). Every ``--help`` shows each option's default. A standard output closed by its
reader (``campus-mod net info ... | head``) ends the command quietly with status 0.
Handlers are imported lazily so that ``campus-mod --help`` stays fast.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import sys
import typing
from collections.abc import Sequence

from campus_core import Registry
from campus_scenario.experiments.studies import STUDIES
from campus_scenario.perceptions import PERCEPTIONS
from campus_scenario.policies import POLICIES
from campus_scenario.versions import SUMO_PACKAGES, version_text
from observer.estimate_command import EXIT_NOTHING_OBSERVED
from sumo_net.errors import InputError


def _user_errors() -> tuple[type[Exception], ...]:
    """The packages' bad-input errors (each a ValueError subclass with a one-line message)."""
    from campus_core import PluginError
    from fusion.errors import FusionConfigError
    from observer.errors import ObserverInputError

    return (InputError, ObserverInputError, FusionConfigError, PluginError)


USER_ERRORS = _user_errors()

__all__ = ["EXIT_NOTHING_OBSERVED", "SUMO_PACKAGES", "USER_ERRORS", "build_parser", "main",
           "version_text"]


class _Version(argparse.Action):
    """``--version``: computed only when asked (reading the distributions' metadata)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS,
                 help="print the package's and SUMO's versions and exit"):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit(0)


class _Formatter(argparse.HelpFormatter):
    """Help that shows every option's default: ``(default: X)`` is appended where the help
    does not already say it; options whose default lives elsewhere (the scenario file, the
    study) say so in their own help."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        d = action.default
        if ("default" in text or d is None or d is False or d is argparse.SUPPRESS
                or action.option_strings == [] or action.nargs == 0):
            return text
        return f"{text} (default: %(default)s)"


class _RawFormatter(_Formatter, argparse.RawDescriptionHelpFormatter):
    """:class:`_Formatter` that keeps the description's line breaks."""


#: SUMO's pedestrian models (campus_scenario.config.PEDESTRIAN_MODELS; not imported: the
#: config module loads the packages, and ``--help`` stays fast without them).
PEDESTRIAN_MODELS = ("striping", "nonInteracting")
PEDESTRIAN_MODEL_HELP = ("SUMO's pedestrian model: striping (default; walkers interact, SUMO's "
                         "loops count them) or nonInteracting (about 10x cheaper; walkers pass "
                         "through each other, counters from the counting rule; see "
                         "docs/pedestrian-models.md)")


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected a finite positive number, got {text!r}")
    return v


def _non_negative_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (v >= 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected a finite number >= 0, got {text!r}")
    return v


def _seed(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
    if not 0 <= v <= 2**63 - 1:
        raise argparse.ArgumentTypeError(f"expected an integer in [0, 2**63 - 1], got {text!r}")
    return v


def _port(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a port number, got {text!r}") from None
    if not 0 <= v <= 65535:
        raise argparse.ArgumentTypeError(f"expected a port in 0..65535, got {text!r}")
    return v


def _lookahead(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
    if not 1 <= v <= 8:
        raise argparse.ArgumentTypeError(f"expected an integer in 1..8, got {text!r}")
    return v


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text!r}")
    return v


def _cmd_run(args: argparse.Namespace) -> int:
    from campus_scenario.run_command import run_command

    return run_command(args)


def _cmd_estimate(args: argparse.Namespace) -> int:
    from observer.estimate_command import run_estimate

    return run_estimate(args)


def _cmd_perceive(args: argparse.Namespace) -> int:
    from campus_scenario.perceive_command import perceive_command

    return perceive_command(args)


def _cmd_experiment(args: argparse.Namespace) -> int:
    from campus_scenario.experiments.core import experiment_command

    return experiment_command(args)


def _cmd_view(args: argparse.Namespace) -> int:
    from campus_scenario.view import view_command

    return view_command(args)


def _cmd_net_info(args: argparse.Namespace) -> int:
    from sumo_net.info import net_info_command

    return net_info_command(args)


def _cmd_net_build(args: argparse.Namespace) -> int:
    from sumo_net.build import build_network
    from sumo_net.net_reader import load_network

    out = build_network(args.sources, args.output)
    net = load_network(out)
    print(f"wrote {out}: {len(net.nodes)} nodes, {len(net.links)} directed links, "
          f"{len(net.buildings)} buildings")
    return 0


def _cmd_net_import(args: argparse.Namespace) -> int:
    from sumo_net.map_sources import net_import_command

    return net_import_command(args)


class _StudyRuns:
    """``network 100, visits 100, ...``: each study's default number of runs. It stands in the
    ``--runs`` action (as ``%(study_runs)s`` of its help) and is worked out only when that
    help is formatted, since it imports every study's module: building the parser, which
    every command does, does not pay for it."""

    def __str__(self) -> str:
        from campus_scenario.experiments.core import get_experiment

        return ", ".join(f"{name} {get_experiment(name).default_runs}" for name in STUDIES)


def _choices_help(what: str, registry: Registry) -> str:
    """``--help`` text listing a registry's names with their summaries (registration order),
    so a registered component shows up with no edit here."""
    text = f"{what}: " + "; ".join(f"{e.name} ({e.summary})" if e.summary else e.name
                                   for e in registry.entries())
    return text.replace("%", "%%")  # argparse formats help with %


class _Parser(argparse.ArgumentParser):
    """argparse with the project's error contract (one line on stderr, exit 2) and help that
    shows the defaults (:class:`_Formatter`), for the subcommands too."""

    def __init__(self, *args: typing.Any, **kwargs: typing.Any) -> None:
        kwargs.setdefault("formatter_class", _Formatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> typing.NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``campus-mod`` (all subcommands)."""
    p = _Parser(
        prog="campus-mod",
        description="Pedestrian arrival-rate estimation from campus shuttle sensors "
        "(SUMO co-simulation of the moving-observer method).",
    )
    p.add_argument("--version", action=_Version)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    r = sub.add_parser("run", help="simulate a scenario and estimate every link's arrival rate",
                       description="Simulate a campus scenario headless with libsumo and write "
                       "estimates.csv (moving observer, stationary counter, ground truth).")
    r.add_argument("scenario", nargs="?", help="scenario TOML (default: the shipped campus study, "
                   "campus_scenario/scenarios/default.toml)")
    r.add_argument("--net", help="SUMO .net.xml to use instead of the scenario's map "
                   "(default: the scenario's map; shipped: campus)")
    r.add_argument("--duration", type=_positive_float, metavar="S",
                   help="simulated seconds after the warm-up (default: the scenario's "
                   "duration_s; shipped: 3600)")
    r.add_argument("--seed", type=_seed, help="root random seed, an integer >= 0 (default: the "
                   "scenario's seed; shipped: 1)")
    r.add_argument("--perception", choices=list(PERCEPTIONS.names()),
                   help=_choices_help("perception model", PERCEPTIONS)
                   + " (default: the scenario's perception.mode; shipped: oracle)")
    r.add_argument("--vehicles", type=_positive_int, metavar="K",
                   help="number of shuttles (default: the scenario's shuttle.count; shipped: 1)")
    r.add_argument("--policy", choices=list(POLICIES.names()),
                   help=_choices_help("shuttle routing", POLICIES)
                   + " (default: the scenario's shuttle.policy; shipped: least_visited)")
    r.add_argument("--lookahead", type=_lookahead, metavar="N",
                   help="width_gain: links to plan ahead, 1..8 (default: the scenario's "
                   "shuttle.lookahead_links; shipped: 3)")
    r.add_argument("--pedestrian-model", choices=list(PEDESTRIAN_MODELS),
                   help=PEDESTRIAN_MODEL_HELP.replace("striping (default;", "striping (")
                   + " (default: the scenario's sumo.pedestrian_model; shipped: striping)")
    from sumo_net.net_reader import NODE_RULES
    from sumo_net.shared_paths import SHUTTLE_DRIVES

    r.add_argument("--shuttle-drive", choices=list(SHUTTLE_DRIVES),
                   help="roads: the lanes open to the shuttle; paths: also the walkable paths "
                   "at least shuttle.min_path_width_m wide, shared with walkers (default: the "
                   "scenario's shuttle.drive; shipped: roads)")
    r.add_argument("--node-rule", choices=["auto", *NODE_RULES],
                   help="which junctions are nodes; auto: decisions on OSM imports and maps "
                   "with pedestrian lanes under 1 m (default: the scenario's node_rule; "
                   "shipped: auto)")
    r.add_argument("--out", default="out", metavar="DIR", help="output directory")
    from campus_scenario.writers import WRITERS

    r.add_argument("--writers", metavar="NAME,...",
                   help="output writers to use instead of the scenario's [output] writers "
                   f"(comma-separated; known: {', '.join(WRITERS.names())}; default: the "
                   "scenario's [output] writers)")
    r.add_argument("--quiet", action="store_true", help="no progress bar or table")
    r.add_argument("--live", action="store_true",
                   help="serve a live map of the estimates on localhost while simulating")
    r.add_argument("--port", type=_port, default=8765, metavar="N",
                   help="--live: the localhost port (0: any free port)")
    r.add_argument("--realtime", type=_positive_float, nargs="?", const=1.0, metavar="FACTOR",
                   help="--live: pace the measured run to FACTOR simulated seconds per wall "
                   "second, one update a wall second (FACTOR omitted: 1, the wall clock; "
                   "default: as fast as it runs)")
    r.add_argument("--live-linger", type=_non_negative_float, metavar="S",
                   help="--live: after the run, serve its final state for S seconds (0: close "
                   "at once; default: until Ctrl-C)")
    r.add_argument("--check", action="store_true",
                   help="validate the scenario, map, resource budget and output folder; "
                   "simulate nothing")
    r.set_defaults(handler=_cmd_run)

    e = sub.add_parser("estimate", help="estimate arrival rates from logged tracks and poses",
                       description="Run the moving-observer estimator on logged pedestrian "
                       "tracks and shuttle poses (CSV or Parquet, map frame).")
    e.add_argument("--net", required=True, metavar="FILE.net.xml", help="SUMO network")
    e.add_argument("--tracks", required=True, metavar="TRACKS",
                   help="time_s, track_id, x_m, y_m [, vx_mps, vy_mps]")
    e.add_argument("--poses", required=True, metavar="POSES",
                   help="time_s, vehicle_id, x_m, y_m, yaw_rad")
    e.add_argument("--range-m", type=_positive_float, default=20.0, help="sensing range (m)")
    e.add_argument("--fov-deg", type=_positive_float, default=160.0,
                   help="sensing field of view (deg)")
    e.add_argument("--confidence", type=float, default=0.9, help="confidence level (0-1)")
    e.add_argument("--poly", metavar="FILE.poly.xml", help="buildings (default: beside the net)")
    e.add_argument("--node-rule", choices=["auto", *NODE_RULES],
                   help="which junctions are nodes (default auto, as run)")
    e.add_argument("--crs", metavar="EPSG:4326",
                   help="the logs' frame: EPSG:4326 = lon/lat degrees (columns lon_deg, "
                   "lat_deg; yaw_rad counter-clockwise from east), converted with the "
                   "network's own projection (default: the map frame, x_m, y_m)")
    e.add_argument("--obs-rate-hz", type=_positive_float, default=2.0,
                   help="observation instants per second")
    from observer.estimate_command import add_estimator_arguments

    add_estimator_arguments(e)
    e.add_argument("--occlusion", action="store_true",
                   help="subtract what buildings hide from the sensing region")
    e.add_argument("--no-figures", action="store_true", help="no estimates.png / profile.png")
    e.add_argument("--out", default="out", metavar="DIR", help="output directory")
    e.add_argument("--quiet", action="store_true", help="no progress output")
    e.set_defaults(handler=_cmd_estimate)

    pc = sub.add_parser("perceive", help="the perception pipeline on recorded ROS bags",
                        description="Track persons in recorded laser scans (ROS 1 or ROS 2 "
                        "bags) and write tracks.csv and poses.csv for estimate.")
    from campus_scenario.perceive_command import add_perceive_arguments

    add_perceive_arguments(pc)
    pc.set_defaults(handler=_cmd_perceive)

    x = sub.add_parser("experiment", help="run one of the paper's Monte Carlo studies",
                       description="Monte Carlo studies of the paper (section V), in parallel "
                       "processes or on a Dask cluster; rerunning resumes.")
    x.add_argument("name", choices=list(STUDIES))
    x.add_argument("--scenario", metavar="SCENARIO.toml",
                   help="the world to study (default: the shipped campus scenario), e.g. "
                   "campus_scenario/scenarios/realistic.toml")
    runs = x.add_argument("--runs", type=_positive_int,
                          help="Monte Carlo runs (default: the study's own: %(study_runs)s; "
                          "with --quick at most 3)")
    runs.study_runs = _StudyRuns()
    x.add_argument("--workers", type=_positive_int,
                   help="local worker processes (default: one per CPU)")
    x.add_argument("--scheduler", metavar="ADDRESS",
                   help="dask.distributed scheduler address (default: none, local processes)")
    x.add_argument("--quick", action="store_true", help="CI-sized runs and durations")
    x.add_argument("--pedestrian-model", choices=list(PEDESTRIAN_MODELS),
                   help=PEDESTRIAN_MODEL_HELP.replace("striping (default;", "striping (")
                   + " (default: the scenario's [sumo] table; shipped: striping)")
    x.add_argument("--out", metavar="DIR",
                   help="output directory (default: experiments/NAME[-SCENARIO][-MODEL][-quick])")
    x.set_defaults(handler=_cmd_experiment)

    v = sub.add_parser("view", help="an offline HTML map of a run's estimates",
                       description="Write one self-contained HTML file (works offline) that "
                       "draws the run's network coloured by estimated rate, with a method "
                       "switch, link intervals on hover, a time slider and shuttle trails.")
    v.add_argument("out_dir", metavar="OUT_DIR", help="output folder of campus-mod run")
    v.add_argument("-o", "--output", metavar="FILE.html", help="default: OUT_DIR/view.html")
    v.add_argument("--net", metavar="FILE.net.xml",
                   help="network (default: the one named in OUT_DIR/summary.json)")
    v.set_defaults(handler=_cmd_view)

    n = sub.add_parser("net", help="inspect or build SUMO networks")
    nsub = n.add_subparsers(dest="net_command", required=True, metavar="ACTION")
    ni = nsub.add_parser("info", help="nodes, links, connectivity and warnings of a network")
    ni.add_argument("net", metavar="FILE.net.xml")
    ni.add_argument("--poly", metavar="FILE.poly.xml", help="buildings (default: beside the net)")
    ni.add_argument("--json", action="store_true", help="machine-readable output")
    ni.set_defaults(handler=_cmd_net_info)
    nb = nsub.add_parser("build", help="plain-XML map sources -> .net.xml (netconvert)")
    nb.add_argument("sources", nargs="+", metavar="SOURCES",
                    help="a directory of *.nod.xml/*.edg.xml[/*.poly.xml] or the files")
    nb.add_argument("-o", "--output", required=True, metavar="FILE.net.xml")
    nb.set_defaults(handler=_cmd_net_build)
    from sumo_net.map_sources import MAP_SOURCES, import_description

    nm = nsub.add_parser(
        "import", help="a map (OpenStreetMap, ...) -> pedestrian .net.xml + buildings",
        description=import_description(), formatter_class=_RawFormatter)
    nm.add_argument("map", nargs="+", metavar="MAP",
                    help=f"map file(s) of one source ({', '.join(MAP_SOURCES.names())}), "
                    "e.g. MAP.osm, MAP.osm.gz, MAP.osm.pbf")
    nm.add_argument("--bbox", metavar="W,S,E,N",
                    help="crop to this box (degrees; default: the whole map)")
    nm.add_argument("-o", "--output", required=True, metavar="DIR|FILE.net.xml")
    nm.add_argument("--node-rule", choices=["auto", "junctions", "decisions"],
                    help="which junctions are nodes (default: auto, decisions for OSM imports)")
    nm.add_argument("--shuttle-drive", choices=list(SHUTTLE_DRIVES),
                    help="paths: also open the walkable paths (>= 1.9 m wide) to the shuttle's "
                    "vehicle class in the written network, for netedit and sumo -c "
                    "(default: roads)")
    nm.set_defaults(handler=_cmd_net_import)
    ni.add_argument("--node-rule", choices=["auto", "junctions", "decisions"],
                    help="which junctions are nodes (default: auto, decisions for OSM imports)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``campus-mod`` console script.

    Called without ``argv`` (as the script, or ``python -m campus_scenario.cli``), the
    process ends when it returns: every object is then frozen out of the garbage collector
    (:func:`gc.freeze`), so that the interpreter's exit does not search the heap it is about
    to drop for cycles (about 0.15 s after a run); exit handlers still run and every output
    is already closed.
    """
    as_script = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        try:
            if argv[:1] == ["run"]:
                # a run records SIGINT/SIGTERM/SIGHUP from its first moment (even while the
                # modules it needs are still being imported) and ends cleanly at the next step
                from campus_scenario.signals import graceful_stop

                with graceful_stop() as stop:
                    rc = _dispatch(argv, stop=stop)
            else:
                rc = _dispatch(argv)
        except SystemExit:  # --help, --version: what they printed is flushed here
            sys.stdout.flush()
            raise
        sys.stdout.flush()
    except BrokenPipeError:
        # the reader closed stdout (`| head`): what it wanted it has; nothing more to say
        _drop_stdout()
        rc = 0
    if as_script:
        gc.freeze()
    return rc


def _drop_stdout() -> None:
    """Point stdout at /dev/null, so that the interpreter's last flush at exit cannot fail
    again on the closed pipe."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):  # stdout is no file (a test's capture): nothing to flush
        pass


def _dispatch(argv: list[str], **extra: object) -> int:
    try:
        # the parser's choices read the registries, which import $CAMPUS_MOD_PLUGINS first
        args = build_parser().parse_args(argv)
        for k, v in extra.items():
            setattr(args, k, v)
        return int(args.handler(args) or 0)
    except USER_ERRORS as exc:
        print(f"campus-mod: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("campus-mod: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
