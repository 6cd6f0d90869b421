"""The `drillstring` command: one subcommand per thing a user runs.

Every subcommand that runs the FMU takes the same --fmu (the Drillstring FMU), --out (the
directory it writes to) and --horizon (simulated time of each run). Numbers may carry units
(units.py); each converted one is echoed as used. Bad input (an unknown name of any kind, with
the valid choices and the nearest, a value of the wrong dimension or outside its min/max, a
duration that is not positive, a step longer than the horizon, a missing FMU, an unreadable
scenario) ends it with one line and exit status 2, before any FMU, cluster or co-simulation
engine starts; a run the FMU refuses, with one line and status 1. Ctrl-C ends it with status
130; what finished is on disk.
"""

import argparse
import importlib
import pathlib
import re
import sys

from . import tables
from .cases import CASES as PAPER_CASES
from .errors import near, not_one_of
from .fmu import BadInput, Failed, Model
from .rig import CONTROLLERS
from .units import option

DESCRIPTION = (
    "Drillstring.fmu's tools: runs, the paper's cases and study, sweeps, the rig. A value may "
    "carry a unit (120rpm, 100kN, 25m/h, 1.2sg, 9.625in, 5min); a bare number is in the unit "
    "each option's help gives, SI for --start and --axis."
)
# fmpy.ssp 0.3.32 starts every connector at 0 and reads no start value for one (its SSD parser
# takes a Connector's name and kind only), so no rig file can set the first step's inputs.
FMPY_FIRST_STEP = (
    "fmpy.ssp feeds every connected input 0 on the first step (its connectors start at 0 and no "
    "file can say otherwise); `--master fmpy` starts each connected input at its partner's "
    "output after initialization instead, as libcosim and Ecos do, so all three masters take "
    "the same first step"
)


def one_of(choices):
    """An argparse type: one of `choices`, or a line naming them and the nearest."""

    def parse(text):
        if text not in choices:
            raise argparse.ArgumentTypeError(not_one_of(text, choices))
        return text

    return parse


def names_of(choices):
    """An argparse type: a comma-separated, non-empty list of `choices`."""
    single = one_of(choices)

    def parse(text):
        names = [n.strip() for n in text.split(",")]
        if not any(names):
            raise argparse.ArgumentTypeError(f"give at least one of {', '.join(choices)}")
        return [single(n) for n in names]

    return parse


def values_of(kind):
    """An argparse type: a comma-separated list of values of an option type."""

    def parse(text):
        return [kind(x) for x in text.split(",")]

    return parse


def count(text):
    """An argparse type: a whole number >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"{n}: must be >= 1")
    return n


SECONDS = option("s", minimum=0.0)  # a duration > 0; a bare number is in s
CASES = list(PAPER_CASES)
BIT_LAWS = ["formation", "detournay", "prescribed"]  # the FMU's bit_law values
FORMATS = ["parquet", "csv"]


def table_format(default):
    return (
        "--format",
        dict(
            type=one_of(FORMATS),
            default=default,
            help=f"format of the tables: parquet or csv, each with the columns' units "
            f"(default: {default})",
        ),
    )


START = [
    (
        "--start",
        dict(
            action="append",
            default=[],
            metavar="NAME=VALUE",
            help="a start value of any FMI input or parameter (repeatable); a bare number is in "
            "the variable's SI unit, or give a unit: wob_setpoint=100kN, top_drive_speed=120rpm",
        ),
    ),
    (
        "--scenario",
        dict(
            metavar="FILE", help="a scenario JSON (docs/scenario.md), as --start config_file=FILE"
        ),
    ),
]
CLUSTER = [
    (
        "--scheduler",
        dict(metavar="ADDRESS", help="a Dask scheduler (tcp://HOST:8786); default: a LocalCluster"),
    ),
    ("--workers", dict(type=count, help="LocalCluster workers (default: the cores)")),
]

# fmt: off
# name: (module, one-line help, description, default --horizon (None: required), default --out,
#        its own options)
COMMANDS = {
    "run": ("run", "one run (the default scenario): CSV and plots",
            "One run of the FMU, by default its embedded scenario (the paper's well): "
            "OUT/default.csv (or .parquet) with every output, OUT/*.png.", 5.0, "out",
            START + [("--interval", dict(type=SECONDS, default=0.01, help="output interval (s; default: %(default)s)")),
                     table_format("csv")]),
    "cases": ("paper_cases", "the paper's Cases I-III: plots, spectra, report",
              "The paper's Cases I-III: velocity histories and spectra at its depths and the bit, "
              "contact maxima along the string, the trajectory, a time-step study, "
              "OUT/caseN.parquet (or .csv), OUT/report_numbers.md.", 20.0, "out/cases",
              START + CLUSTER + [
                  ("--interval", dict(type=SECONDS, default=2e-3, help="output interval (s; default: %(default)s)")),
                  ("--cases", dict(nargs="+", type=one_of(CASES), default=CASES, metavar="CASE", help="of I, II, III (default: all)")),
                  ("--study", dict(type=option("s", minimum=0.0, inclusive=True), default=8.0, help="horizon of the time-step study (s; 0: skip; default: %(default)s)")),
                  ("--bit-law", dict(type=one_of(BIT_LAWS), default="formation", help="formation, detournay or prescribed (docs/drilling.md; default: %(default)s)")),
                  table_format("parquet")]),
    "study": ("paper_study", "the study of docs/paper_cases.md (options x realizations)",
              "The study of docs/paper_cases.md: Cases I-III, the options on I and II, "
              "realizations; every number and figure of its tables.", 200.0, "out/paper_study",
              CLUSTER + [
                  ("--matrix-horizon", dict(type=SECONDS, help="horizon of the options and the further realizations (s; default: --horizon)")),
                  ("--realization-horizon", dict(type=SECONDS, help="horizon of the further realizations (s; default: --matrix-horizon)")),
                  ("--best", dict(metavar="OPTION", help="the option that reproduces most of the paper's findings (one of docs/paper_cases.md's options): run its realizations and put it beside the default")),
                  ("--only", dict(nargs="*", metavar="KEY", help="run only these run keys (CASE_OPTION_rK), then report on all found; with no keys, only report"))]),
    "sweep": ("sweep", "a grid of runs on Dask: stick-slip maps",
              "A grid of runs on Dask: OUT/sweep.parquet (or .csv), OUT/ssi_map.png "
              "(docs/sweeps.md).", None, "out/sweep",
              START + CLUSTER + [
                  ("--axis", dict(action="append", default=[], metavar="NAME=VALUES", help="v1,v2,... or start:stop:count of an input or parameter (repeatable); bare numbers in the variable's SI unit, or with units: top_drive_speed=30rpm:150rpm:5")),
                  table_format("parquet")]),
    "rig": ("rig", "TopDrive.fmu turning the string: the controllers' SSI table",
            "The rig per top-drive controller through libcosim, fmpy.ssp or Ecos: the stick-slip "
            "table, OUT/rig.csv (or .parquet), OUT/rig.png (docs/rig.md). " + FMPY_FIRST_STEP + ".",
            60.0, "out/rig",
            [("--rpm", dict(dest="top_drive_speed", type=option("rad/s", "rpm", minimum=0.0), default=option("rad/s", "rpm")("30"), metavar="SPEED", help="top-drive speed setpoint (a bare number in rpm; default: 30)")),
             ("--wob", dict(dest="wob_setpoint", type=option("N", "kN", minimum=0.0), metavar="FORCE", help="the autodriller's WOB setpoint (a bare number in kN; default: the FMU's, 100)")),
             ("--step", dict(type=SECONDS, default=0.01, help="communication step (s; default: %(default)s)")),
             ("--window", dict(type=SECONDS, default=20.0, help="SSI window at the end (s; default: %(default)s)")),
             ("--master", dict(type=one_of(["libcosim", "fmpy", "ecos"]), default="libcosim", help="libcosim, fmpy or ecos (default: %(default)s)")),
             ("--controllers", dict(type=names_of(CONTROLLERS), default=CONTROLLERS, help="comma-separated, of " + ", ".join(CONTROLLERS) + " (default: all)")),
             ("--figure", dict(help="also save the figure here (e.g. docs/figures/rig.png)")),
             ("--mud", dict(nargs="?", const="motor.json", metavar="SCENARIO", help="the rig with mud (rig/rig_mud.ssp, docs/hydraulics.md) on a scenario with a mud motor (default: the shipped motor.json): pumps staged up to the motor's rated flow, then a WOB step; OUT/mud_rig.csv, OUT/mud_rig.png")),
             table_format("csv")]),
    "soak": ("soak", "a long run or instantiate/free cycles, memory sampled",
             "Soak: one long run in one instance (the short test string by default), or --cycles "
             "instantiate/free cycles; VmRSS and the C heap sampled, every output checked for "
             "NaN. OUT/soak.csv: the samples.", 3600.0, "out/soak",
             START + [
                 ("--step", dict(type=SECONDS, default=0.01, help="communication step (s; default: %(default)s)")),
                 ("--period", dict(type=SECONDS, default=10.0, help="top-drive speed switch period (s; default: %(default)s)")),
                 ("--rpm", dict(dest="top_drive_speeds", type=option("rad/s", "rpm", minimum=0.0), nargs="+", default=[option("rad/s", "rpm")(x) for x in ("90", "120")], metavar="SPEED", help="top-drive speeds taken in turn (bare numbers in rpm; default: 90 120)")),
                 ("--cycles", dict(type=count, help="instantiate/free cycles instead of a long run"))]),
    "bench": ("bench", "the FMU's speed at several communication steps",
              "The FMU's speed (Case II by default): start-up, stepping in wall and CPU s per "
              "simulated s, fmpy.simulate_fmu in all. OUT/bench.csv.", 10.0, "out/bench",
              START + [("--steps", dict(type=values_of(SECONDS), default=[0.001, 0.01], help="communication steps (s), comma-separated (default: 0.001,0.01)"))]),
    "cycle": ("cycle", "one stand's drilling cycle (stick law) and the broomstick chart",
              "One stand's drilling cycle in the J-well the FMU ships, under the stick law: drill "
              "on the autodriller, pick up, rotate off bottom, stop rotation and hold, restart, "
              "engage the autodriller to tag and drill for the rest of --horizon "
              "(OUT/cycle.csv, OUT/cycle.png). --broomstick adds the hook loads against bit "
              "depth for μ 0.1-0.4 beside the soft-string model (OUT/broomstick.*; 16 "
              "runs, about 10 min). docs/drilling.md.", 60.0, "out/cycle",
              [("--broomstick", dict(action="store_true", help="also the broomstick chart")),
               table_format("csv")]),
    "import": ("importer", "real wells into a scenario: WITSML 2.x, OSDC JSON",
               "Real wells into a scenario: WITSML 2.0/2.1 Trajectory, Tubular (or a BhaRun "
               "and its Tubular) and WellboreGeometry files, OSDC Trajectory, DrillString and "
               "WellBoreArchitecture JSON, each's kind read from its content; --out the "
               "scenario (checked by the FMU) and beside it OUT.report.md, every value assumed "
               "and every unit converted "
               "(docs/scenario.md).", None, "scenario.json",
               [("files", dict(nargs="+", metavar="FILE", help="the well's files (any order)")),
                ("--bit-depth", dict(type=option("m", minimum=0.0), help="MD of the bit (default: the string's length)"))]),
}
# fmt: on


class Parser(argparse.ArgumentParser):
    """argparse, its errors as one line (no usage), an unknown choice with the nearest names."""

    def error(self, message):
        message = message.removeprefix("argument ")
        m = re.search(r"invalid choice: '([^']*)' \(choose from (.*)\)", message)
        if m:
            choices = re.findall(r"'([^']*)'", m.group(2))
            message = f"{message.split(':')[0]}: {not_one_of(m.group(1), choices)}"
        print(f"{self.prog}: {message}", file=sys.stderr)
        sys.exit(2)


def parser():
    ap = Parser(prog="drillstring", description=DESCRIPTION)
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (_, short, description, horizon, out, options) in COMMANDS.items():
        p = sub.add_parser(name, help=short, description=description)
        p.add_argument(
            "--fmu", default="Drillstring.fmu", help="the Drillstring FMU (default: %(default)s)"
        )
        what = "the scenario file to write" if name == "import" else "directory for the results"
        p.add_argument("--out", default=out, help=f"{what} (default: %(default)s)")
        p.add_argument(
            "--horizon",
            type=SECONDS,
            default=horizon,
            required=horizon is None and name != "import",
            help="simulated time of each run (s"
            + (")" if horizon is None else "; default: %(default)s)"),
        )
        for flag, kwargs in options:
            p.add_argument(flag, **kwargs)
    # Not an FMU tool: the 1D torsion model of the meshes behind docs/convergence.md's figure.
    p = sub.add_parser(
        "modes",
        help="the torsional modes of the meshes (docs/convergence.md)",
        description="Torsional modes, cut-offs and bit receptance of the default "
        "string per mesh (1D torsion; no FMU): OUT/report.txt and the figure.",
    )
    p.add_argument("--out", default="out/mesh_modes", help="directory for report.txt")
    p.add_argument(
        "--lengths",
        action="append",
        default=[],
        metavar="[LABEL=]FILE",
        help="a mesh: element lengths (m), one a line, top to bit (repeatable)",
    )
    p.add_argument("--figure", default="docs/figures/mesh_modes.png")
    return ap


def checked(args):
    """The arguments with every value checked against the FMU: BadInput before anything runs.
    Returns (args, the FMU's Model or None)."""
    if args.command == "modes":
        return args, None
    model = Model(args.fmu)
    if args.command == "import":
        for f in args.files:
            if not pathlib.Path(f).is_file():
                raise BadInput(f"{f}: no such file")
    if hasattr(args, "start"):
        args.start = model.parse_starts(args.start)
        if args.scenario:
            args.start["config_file"] = model.parse("config_file", args.scenario, "--scenario")
    CHECKS.get(args.command, lambda args, model: None)(args, model)
    return args, model


def within_horizon(args, name, value):
    """A step or an interval of a run must fit in its horizon."""
    if value > args.horizon:
        raise BadInput(
            f"--{name} {value:g} s is longer than --horizon {args.horizon:g} s: no step would run"
        )


def check_run(args, model):
    within_horizon(args, "interval", args.interval)


def check_cases(args, model):
    within_horizon(args, "interval", args.interval)


def check_study(args, model):
    from . import paper_study

    if args.best is not None and args.best not in paper_study.OPTIONS:
        raise BadInput(f"--best: {not_one_of(args.best, list(paper_study.OPTIONS))}")
    args.matrix_horizon = args.matrix_horizon or args.horizon
    args.realization_horizon = args.realization_horizon or args.matrix_horizon
    if args.only is not None:
        plan = paper_study.plan(
            args.horizon, args.matrix_horizon, args.realization_horizon, args.best
        )
        keys = [paper_study.key(c, o, r) for c, o, r, _ in plan]
        for k in args.only:
            if k not in keys:
                raise BadInput(f"--only: {not_one_of(k, keys)}")


def check_sweep(args, model):
    from .sweep import check_horizon, parse_axis

    check_horizon(args.horizon)
    if not args.axis:
        raise BadInput("--axis: give at least one (NAME=v1,v2,... or NAME=start:stop:count)")
    args.axes = [parse_axis(model, s) for s in args.axis]


def check_rig(args, model):
    from .mud import HYDRAULICS, MUD_SSP, rated_flow
    from .rig import OSP, SSP, TOPDRIVE

    within_horizon(args, "step", args.step)
    model.check("top_drive_speed", args.top_drive_speed, "--rpm")
    model.check("ssi_window", args.window, "--window")
    if args.wob_setpoint is not None:
        model.check("wob_setpoint", args.wob_setpoint, "--wob")
    for path in (TOPDRIVE, SSP, OSP) + ((HYDRAULICS, MUD_SSP) if args.mud else ()):
        if not path.exists():
            raise BadInput(f"no {path} (build it: cargo run --release -p fmu)")
    if args.mud:
        rated_flow(args.mud)


def check_soak(args, model):
    from .soak import WARMUP

    within_horizon(args, "step", args.step)
    if args.step > args.period:
        raise BadInput(f"--step {args.step:g} s is longer than --period {args.period:g} s")
    if args.cycles is None and args.horizon < WARMUP:
        raise BadInput(
            f"--horizon {args.horizon:g} s: shorter than the {WARMUP:g} s warm-up after which "
            "memory is sampled"
        )
    for w in args.top_drive_speeds:
        model.check("top_drive_speed", w, "--rpm")


def check_bench(args, model):
    for dt in args.steps:
        within_horizon(args, "steps", dt)
    if not args.start:
        args.start = {"config_file": "case2.json"}  # the benchmark's case (docs/numerics.md)


def check_cycle(args, model):
    from .cycle import before_drilling

    if args.horizon < before_drilling() + 5.0:
        raise BadInput(
            f"--horizon {args.horizon:g} s: the cycle takes {before_drilling():g} s before it "
            "tags bottom again; give at least 5 s more"
        )


CHECKS = {
    "cycle": check_cycle,
    "run": check_run,
    "cases": check_cases,
    "study": check_study,
    "sweep": check_sweep,
    "rig": check_rig,
    "soak": check_soak,
    "bench": check_bench,
}


def ssi_windows(args, model):
    """The stick-slip windows (s) of a command's runs: --window, the ssi_window given (an axis
    of them), else the FMU's."""
    if args.command == "rig":
        return [args.window]
    for name, values in getattr(args, "axes", []):
        if name == "ssi_window":
            return values
    return [tables.window_of(model, getattr(args, "start", {}))]


def warn_short_window(args, model):
    """A warning on stderr when a horizon ends before the SSI's window is full."""
    horizon = min(
        h
        for h in (
            args.horizon,
            getattr(args, "matrix_horizon", None),
            getattr(args, "realization_horizon", None),
        )
        if h
    )
    window = max(ssi_windows(args, model))
    if horizon < tables.ssi_full_at(window) - 1e-9:
        print(
            f"drillstring {args.command}: warning: a horizon of {horizon:g} s is shorter than "
            f"the stick-slip index's {window:g} s window (full at t = "
            f"{tables.ssi_full_at(window):g} s): the SSI is NaN in the tables and plots",
            file=sys.stderr,
        )


def conversions(args, model):
    """The lines echoing each value given in another unit than the one used: 'name = 100 kN →
    100000 N'."""
    lines = list(model.conversions) if model is not None else []
    for name, value in vars(args).items():
        for v in value if isinstance(value, list) else [value]:
            if getattr(v, "read", ""):
                lines.append(f"{name} = {v.read}")
    return lines


def parse(argv):
    """The command line parsed; an unknown option ends it with the nearest the command has."""
    ap = parser()
    args, extra = ap.parse_known_args(argv)
    if extra:
        sub = ap._subparsers._group_actions[0].choices[args.command]
        flags = [f for a in sub._actions for f in a.option_strings]
        unknown = extra[0].split("=")[0]
        sub.error(f"{unknown}: not an option of {args.command}{near(unknown, flags)}")
    return args


def main(argv=None):
    args = parse(argv)
    model = None
    try:
        args, model = checked(args)
        if args.command in ("run", "cases", "study", "sweep", "rig"):
            warn_short_window(args, model)
        for line in conversions(args, model):
            print(line)
        module = COMMANDS[args.command][0] if args.command in COMMANDS else "modes"
        return importlib.import_module(f".{module}", __package__).main(args, model)
    except BadInput as e:
        print(f"drillstring {args.command}: {e}", file=sys.stderr)
        return 2
    except Failed as e:
        print(f"drillstring {args.command}: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(
            f"drillstring {args.command}: interrupted; what finished is in {args.out}",
            file=sys.stderr,
        )
        return 130
    finally:
        if model is not None:
            model.close()


if __name__ == "__main__":
    sys.exit(main())
