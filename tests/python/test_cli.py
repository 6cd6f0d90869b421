"""The `drillstring` command: its subcommands listed, one run equal to fmpy's, and bad input
ended with one line and a non-zero status before anything starts (an unknown variable with the
names it may have meant, a value outside the variable's min/max from modelDescription.xml, a
missing FMU, an unreadable scenario)."""

import csv
import signal
import subprocess
import time

import fmpy
import numpy as np
import pytest

from conftest import COMMAND, SHORT
from drillstring import cli

SUBCOMMANDS = ["run", "cases", "study", "sweep", "rig", "soak", "bench", "import", "modes"]
# The subcommands that take start values, with what else each needs to get as far as running.
STARTING = {
    "run": [],
    "cases": [],
    "sweep": ["--axis", "wob_setpoint=80e3,120e3"],
    "soak": [],
    "bench": [],
}


def drillstring(*args, timeout=120):
    return subprocess.run(
        [str(COMMAND), *map(str, args)], capture_output=True, text=True, timeout=timeout
    )


def refused(p, *words):
    """Exit status 2, one line on stderr naming the problem, no traceback, nothing on stdout."""
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert "Traceback" not in p.stderr and p.stdout == ""
    for w in words:
        assert w in lines[0], (w, lines[0])
    return lines[0]


def test_help_lists_the_subcommands():
    p = drillstring("--help")
    assert p.returncode == 0
    for name in SUBCOMMANDS:
        assert f"    {name} " in p.stdout, name
    # Each subcommand's help, from the parser itself (a process each would cost seconds).
    subparsers = cli.parser()._subparsers._group_actions[0].choices
    assert list(subparsers) == SUBCOMMANDS
    for name, sub in subparsers.items():
        if name != "modes":  # no FMU, no horizon: the modes of a 1D torsion model
            for option in ("--fmu", "--out", "--horizon"):
                assert option in sub.format_help(), (name, option)


def test_import_is_not_there_yet_and_says_so():
    refused(drillstring("import"), "not available yet", "issue 24")


def starting(command, fmu_path, *args):
    """`command` on the FMU as far as it would start running, with `args` added."""
    return drillstring(command, "--fmu", fmu_path, "--horizon", 1, *STARTING[command], *args)


# The kinds of bad start value: the value, what the line must say.
BAD_STARTS = {
    "unknown name": (
        "top_drive_sped=6",
        ["'top_drive_sped' is not a variable", "did you mean top_drive_speed?"],
    ),
    "out of range": (
        "friction_coefficient=-0.1",
        ["friction_coefficient = -0.1 is outside [0, 2]"],
    ),
    "not its type": ("autodriller=maybe", ["autodriller = 'maybe' is not a Boolean"]),
}


@pytest.mark.parametrize("kind", BAD_STARTS)
@pytest.mark.parametrize("command", STARTING)
def test_a_bad_start_value_is_refused(command, kind, fmu_path):
    value, words = BAD_STARTS[kind]
    refused(starting(command, fmu_path, "--start", value), "--start", *words)


def test_an_unknown_axis_names_the_nearest(fmu_path):
    p = drillstring("sweep", "--fmu", fmu_path, "--horizon", 1, "--axis", "wob_setpont=1,2")
    refused(p, "--axis", "'wob_setpont' is not a variable", "did you mean wob_setpoint?")


def test_an_axis_value_outside_its_range_is_refused(fmu_path):
    p = drillstring(
        "sweep", "--fmu", fmu_path, "--horizon", 1, "--axis", "friction_coefficient=0.15,-0.1,0.25"
    )
    refused(p, "--axis", "friction_coefficient = -0.1 is outside [0, 2]")
    p = drillstring("sweep", "--fmu", fmu_path, "--horizon", 1, "--axis", "ssi_window=0:10:3")
    refused(p, "ssi_window = 0 is outside [1e-3, 3600]")


@pytest.mark.parametrize("command", [c for c in SUBCOMMANDS if c not in ("import", "modes")])
def test_a_missing_fmu_is_refused(command, tmp_path):
    extra = ["--axis", "wob_setpoint=1"] if command == "sweep" else []
    p = drillstring(command, "--fmu", tmp_path / "nothing.fmu", "--horizon", 1, *extra)
    refused(p, f"no FMU at {tmp_path / 'nothing.fmu'}")


@pytest.mark.parametrize("command", STARTING)
def test_an_unreadable_scenario_is_refused(command, fmu_path, tmp_path):
    missing, broken = tmp_path / "missing.json", tmp_path / "broken.json"
    broken.write_text('{"survey": [')
    for scenario, words in [(missing, "no such file"), (broken, "is not JSON")]:
        refused(starting(command, fmu_path, "--scenario", scenario), f"scenario {scenario}", words)
    refused(
        starting(command, fmu_path, "--start", f"config_file={missing}"), "--start", "no such file"
    )


def test_run_writes_what_fmpy_simulates(fmu_path, tmp_path):
    """`drillstring run` on the short string: its CSV holds fmpy.simulate_fmu's outputs at the
    same points, bit for bit."""
    p = drillstring(
        "run",
        "--fmu",
        fmu_path,
        "--horizon",
        0.3,
        "--scenario",
        SHORT,
        "--start",
        "top_drive_speed=8",
        "--out",
        tmp_path,
    )
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "default.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    ref = fmpy.simulate_fmu(
        fmu_path,
        stop_time=0.3,
        output_interval=0.01,
        start_values={"config_file": str(SHORT), "top_drive_speed": 8.0},
    )
    assert len(rows) == len(ref) == 31
    for name in ("time", "bit_angular_velocity", "weight_on_bit", "surface_torque", "rop"):
        np.testing.assert_array_equal([float(r[name]) for r in rows], ref[name], err_msg=name)
    assert (tmp_path / "default.png").stat().st_size > 10_000


def test_ctrl_c_keeps_what_was_simulated(fmu_path, tmp_path):
    """SIGINT (Ctrl-C) during `drillstring run`: status 130, one line saying so, and the CSV
    holds the steps done so far, on the communication points."""
    p = subprocess.Popen(
        [str(COMMAND), "run", "--fmu", fmu_path, "--horizon", "600", "--scenario", str(SHORT),
         "--out", str(tmp_path)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    time.sleep(4)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert err.strip().splitlines()[-1].endswith(f"interrupted; what finished is in {tmp_path}")
    t = np.loadtxt(tmp_path / "default.csv", delimiter=",", skiprows=1, usecols=0, ndmin=1)
    assert len(t) > 10 and t[-1] < 600
    np.testing.assert_allclose(t, 0.01 * np.arange(len(t)), atol=1e-9)
