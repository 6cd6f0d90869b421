"""The `drillstring` command: one subcommand per thing a user runs.

Every subcommand that runs the FMU takes the same --fmu (the Drillstring FMU), --out (the
directory it writes to) and --horizon (simulated seconds of each run). Bad input (an unknown
variable, a value outside its min/max, a missing FMU, an unreadable scenario) ends it with one
line and exit status 2, before any FMU or cluster starts; a run the FMU refuses, with one line
and status 1. Ctrl-C ends it with status 130; what finished is on disk.
"""

import argparse
import importlib
import sys

from .fmu import BadInput, Failed, Model

DESCRIPTION = "Drillstring.fmu's tools: runs, the paper's cases and study, sweeps, the rig."
NOT_YET = "not available yet: needs the real-wells importer (issue 24)"


def floats(text):
    return [float(x) for x in text.split(",")]


def names(text):
    return text.split(",")


START = [
    (
        "--start",
        dict(
            action="append",
            default=[],
            metavar="NAME=VALUE",
            help="a start value of any FMI input or parameter, in SI (repeatable)",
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
    ("--workers", dict(type=int, help="LocalCluster workers (default: the cores)")),
]

# fmt: off
# name: (module, one-line help, description, default --horizon (None: required), default --out,
#        its own options)
COMMANDS = {
    "run": ("run", "one run (the default scenario): CSV and plots",
            "One run of the FMU, by default its embedded scenario (the paper's well): "
            "OUT/default.csv with every output, OUT/*.png.", 5.0, "out",
            START + [("--interval", dict(type=float, default=0.01, help="output interval (s)"))]),
    "cases": ("paper_cases", "the paper's Cases I-III: plots, spectra, report",
              "The paper's Cases I-III: velocity histories and spectra at its depths and the bit, "
              "contact maxima along the string, the trajectory, a time-step study, "
              "OUT/report_numbers.md.", 20.0, "out/cases",
              START + CLUSTER + [
                  ("--interval", dict(type=float, default=2e-3, help="output interval (s)")),
                  ("--cases", dict(nargs="*", default=["I", "II", "III"], choices=["I", "II", "III"])),
                  ("--study", dict(type=float, default=8.0, help="horizon of the time-step study (s; 0: skip)")),
                  ("--bit-law", dict(choices=["formation", "detournay", "prescribed"], default="formation", help="the bit law (docs/drilling.md)"))]),
    "study": ("paper_study", "the study of docs/paper_cases.md (options x realizations)",
              "The study of docs/paper_cases.md: Cases I-III, the options on I and II, "
              "realizations; every number and figure of its tables.", 200.0, "out/paper_study",
              CLUSTER + [
                  ("--matrix-horizon", dict(type=float, help="horizon of the options and the further realizations (s; default: --horizon)")),
                  ("--realization-horizon", dict(type=float, help="horizon of the further realizations (s; default: --matrix-horizon)")),
                  ("--best", dict(help="the option that reproduces most of the paper's findings: run its realizations and put it beside the default")),
                  ("--only", dict(nargs="*", help="run only these run keys (CASE_OPTION_rK), then report on all found"))]),
    "sweep": ("sweep", "a grid of runs on Dask: stick-slip maps",
              "A grid of runs on Dask: OUT/sweep.csv, OUT/ssi_map.png (docs/sweeps.md).", None,
              "out/sweep",
              START + CLUSTER + [
                  ("--axis", dict(action="append", default=[], metavar="NAME=VALUES", help="v1,v2,... or start:stop:count of an input or parameter (repeatable)"))]),
    "rig": ("rig", "TopDrive.fmu turning the string: the controllers' SSI table",
            "The rig per top-drive controller through libcosim, fmpy.ssp or Ecos: the stick-slip "
            "table, OUT/rig.csv, OUT/rig.png (docs/rig.md).", 60.0, "out/rig",
            [("--rpm", dict(type=float, default=30.0, help="top-drive speed setpoint (rpm)")),
             ("--step", dict(type=float, default=0.01, help="communication step (s)")),
             ("--window", dict(type=float, default=20.0, help="SSI window at the end (s)")),
             ("--master", dict(choices=["libcosim", "fmpy", "ecos"], default="libcosim")),
             ("--controllers", dict(type=names, default=["stiff_pi", "soft_torque", "ztorque"], help="comma-separated")),
             ("--figure", dict(help="also save the figure here (e.g. docs/figures/rig.png)"))]),
    "soak": ("soak", "a long run or instantiate/free cycles, memory sampled",
             "Soak: one long run in one instance (the short test string by default), or --cycles "
             "instantiate/free cycles; VmRSS and the C heap sampled, every output checked for "
             "NaN. OUT/soak.csv: the samples.", 3600.0, "out/soak",
             START + [
                 ("--step", dict(type=float, default=0.01, help="communication step (s)")),
                 ("--period", dict(type=float, default=10.0, help="top-drive speed switch period (s)")),
                 ("--rpm", dict(type=float, nargs="+", default=[90.0, 120.0], help="top-drive speeds taken in turn")),
                 ("--cycles", dict(type=int, help="instantiate/free cycles instead of a long run"))]),
    "bench": ("bench", "the FMU's speed at several communication steps",
              "The FMU's speed (Case II by default): start-up, stepping in wall and CPU s per "
              "simulated s, fmpy.simulate_fmu in all. OUT/bench.csv.", 10.0, "out/bench",
              START + [("--steps", dict(type=floats, default=[0.001, 0.01], help="communication steps (s), comma-separated"))]),
    "import": (None, "real wells into scenarios (not available yet)",
               "Real wells into scenarios: " + NOT_YET + ".", None, "out/import", []),
}
# fmt: on


def parser():
    ap = argparse.ArgumentParser(prog="drillstring", description=DESCRIPTION)
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (_, short, description, horizon, out, options) in COMMANDS.items():
        p = sub.add_parser(name, help=short, description=description)
        p.add_argument(
            "--fmu", default="Drillstring.fmu", help="the Drillstring FMU (default: %(default)s)"
        )
        p.add_argument(
            "--out", default=out, help="directory for the results (default: %(default)s)"
        )
        p.add_argument(
            "--horizon",
            type=float,
            default=horizon,
            required=horizon is None and name != "import",
            help="simulated seconds of each run"
            + ("" if horizon is None else " (default: %(default)s)"),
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
    if args.command == "import":
        raise BadInput(NOT_YET)
    if args.horizon <= 0:
        raise BadInput(f"--horizon {args.horizon:g}: must be > 0 s")
    model = Model(args.fmu)
    if hasattr(args, "start"):
        args.start = model.parse_starts(args.start)
        if args.scenario:
            args.start["config_file"] = model.parse("config_file", args.scenario, "--scenario")
    if args.command == "sweep":
        from .sweep import parse_axis

        if not args.axis:
            raise BadInput("--axis: give at least one")
        args.axes = [parse_axis(model, s) for s in args.axis]
    if args.command == "rig":
        from .rig import OSP, SSP, TOPDRIVE

        for path in (TOPDRIVE, SSP, OSP):
            if not path.exists():
                raise BadInput(f"no {path} (build it: cargo run --release -p fmu)")
    if args.command == "bench" and not args.start:
        args.start = {"config_file": "case2.json"}  # the benchmark's case (docs/numerics.md)
    if args.command == "study":
        args.matrix_horizon = args.matrix_horizon or args.horizon
        args.realization_horizon = args.realization_horizon or args.matrix_horizon
    return args, model


def main(argv=None):
    args = parser().parse_args(argv)
    model = None
    try:
        args, model = checked(args)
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
