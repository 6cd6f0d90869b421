"""The `drillstring` command: its subcommands listed, one run equal to fmpy's, and bad input
ended with one line and a non-zero status before anything starts (an unknown variable with the
names it may have meant, a value outside the variable's min/max from modelDescription.xml, a
missing FMU, an unreadable scenario)."""

import re
import signal
import subprocess
import time

import fmpy
import numpy as np
import pytest

from conftest import COMMAND, SHORT
from drillstring import cli, tables

SUBCOMMANDS = [
    "run", "cases", "study", "sweep", "rig", "soak", "bench", "cycle", "import", "modes"
]  # fmt: skip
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


def test_import_without_files_is_one_line():
    refused(drillstring("import"), "FILE")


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
    refused(p, "--axis", "'wob_setpont' is not a variable", "did you mean wob_setpoint or")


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
    columns, units, _ = tables.read(tmp_path / "default.csv")
    ref = fmpy.simulate_fmu(
        fmu_path,
        stop_time=0.3,
        output_interval=0.01,
        start_values={"config_file": str(SHORT), "top_drive_speed": 8.0},
    )
    assert len(columns["time"]) == len(ref) == 31
    for name in ("time", "bit_angular_velocity", "weight_on_bit", "surface_torque", "rop"):
        np.testing.assert_array_equal(columns[name], ref[name], err_msg=name)
    assert (units["time"], units["bit_angular_velocity"], units["surface_torque"]) == (
        "s",
        "rad/s",
        "N.m",
    )
    assert (tmp_path / "default.png").stat().st_size > 10_000


def steps_taken(stream, count, timeout=60):
    """Reads a command's stderr until its progress bar has passed `count` steps: the text."""
    text, deadline = "", time.monotonic() + timeout
    while time.monotonic() < deadline:
        text += stream.read(1)
        done = re.findall(r"(\d+)/60000", text[-40:])
        if done and int(done[-1]) >= count:
            return text
    raise AssertionError(f"no {count} steps within {timeout} s: {text!r}")


def test_ctrl_c_keeps_what_was_simulated(fmu_path, tmp_path):
    """SIGINT (Ctrl-C) during `drillstring run`: status 130, one line saying so, and the CSV
    holds the steps done so far, on the communication points."""
    p = subprocess.Popen(
        [str(COMMAND), "run", "--fmu", fmu_path, "--horizon", "600", "--scenario", str(SHORT),
         "--out", str(tmp_path)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    seen = steps_taken(p.stderr, 20)  # interrupted while stepping, not while starting up
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    err = seen + err
    assert p.returncode == 130, err
    assert err.strip().splitlines()[-1].endswith(f"interrupted; what finished is in {tmp_path}")
    t = tables.read(tmp_path / "default.csv")[0]["time"]
    assert len(t) > 10 and t[-1] < 600
    np.testing.assert_allclose(t, 0.01 * np.arange(len(t)), atol=1e-9)


# Bad command lines, each ended with one line naming the argument before anything starts:
# (arguments after the command's --fmu, what the line must say).
BAD = {
    "rig unknown controller": (
        ["rig", "--controllers", "pid"],
        ["--controllers", "'pid' is not one of stiff_pi, soft_torque, ztorque"],
    ),
    "rig misspelt controller": (
        ["rig", "--controllers", "stiff_pi,ztorqe"],
        ["--controllers", "did you mean ztorque?"],
    ),
    "rig negative horizon": (["rig", "--horizon", "-1"], ["--horizon", "must be > 0 s"]),
    "rig zero step": (["rig", "--step", "0"], ["--step", "must be > 0 s"]),
    "rig step past the horizon": (["rig", "--step", "100"], ["--step", "longer than --horizon"]),
    "rig window outside its range": (
        ["rig", "--window", "1e-4"],
        ["--window", "ssi_window = 0.0001 is outside [1e-3, 3600]"],
    ),
    "rig misspelt master": (["rig", "--master", "fmpi"], ["--master", "did you mean fmpy?"]),
    "rig WOB as a length": (
        ["rig", "--wob", "60m"],
        ["--wob: 60 m is a length, expected a force (e.g. 100kN)"],
    ),
    "rig speed as a frequency": (
        ["rig", "--rpm", "2Hz"],
        ["--rpm: 2 Hz is a frequency, expected an angular velocity"],
    ),
    "rig misspelt option": (["rig", "--wbo", "100"], ["--wbo", "did you mean --wob"]),
    "sweep negative horizon": (
        ["sweep", "--horizon", "-1", "--axis", "wob_setpoint=1"],
        ["--horizon", "must be > 0 s"],
    ),
    "sweep horizon under two steps": (
        ["sweep", "--horizon", "0.01", "--axis", "wob_setpoint=1"],
        ["--horizon", "shorter than two steps"],
    ),
    "sweep without an axis": (["sweep", "--horizon", "1"], ["--axis", "give at least one"]),
    "sweep axis of the wrong dimension": (
        ["sweep", "--horizon", "1", "--axis", "top_drive_speed=30rpm:2Hz:3"],
        ["--axis", "top_drive_speed = 2 Hz is a frequency"],
    ),
    "sweep empty count": (
        ["sweep", "--horizon", "1", "--axis", "wob_setpoint=60kN:100kN:0"],
        ["--axis", "count must be >= 1"],
    ),
    "cases unknown case": (
        ["cases", "--cases", "IV"],
        ["--cases", "'IV' is not one of I, II, III"],
    ),
    "cases misspelt bit law": (
        ["cases", "--bit-law", "detourney"],
        ["--bit-law", "did you mean detournay?"],
    ),
    "cases zero interval": (["cases", "--interval", "0"], ["--interval", "must be > 0 s"]),
    "cases negative study": (["cases", "--study", "-1"], ["--study", "must be >= 0 s"]),
    "cases no workers": (["cases", "--workers", "0"], ["--workers", "must be >= 1"]),
    "soak shorter than the warm-up": (["soak", "--horizon", "5"], ["--horizon", "warm-up"]),
    "soak no cycles": (["soak", "--cycles", "0"], ["--cycles", "must be >= 1"]),
    "soak no speeds": (["soak", "--rpm"], ["--rpm", "expected at least one argument"]),
    "soak step past the period": (
        ["soak", "--step", "20", "--period", "10"],
        ["--step", "longer than --period"],
    ),
    "bench negative step": (["bench", "--steps", "0.01,-1"], ["--steps", "must be > 0 s"]),
    "bench step past the horizon": (["bench", "--steps", "20"], ["--steps", "longer than"]),
    "study misspelt option": (["study", "--best", "stif"], ["--best", "did you mean stiff"]),
    "study unknown run key": (["study", "--only", "I_default_r7"], ["--only", "did you mean"]),
    "study zero matrix horizon": (
        ["study", "--matrix-horizon", "0"],
        ["--matrix-horizon", "must be > 0 s"],
    ),
    "run interval past the horizon": (
        ["run", "--interval", "10"],
        ["--interval 10 s is longer than --horizon 5 s"],
    ),
    "run horizon as a force": (
        ["run", "--horizon", "5kN"],
        ["--horizon", "is a force, expected a time"],
    ),
    "cycle too short to drill again": (
        ["cycle", "--horizon", "40"],
        ["--horizon 40 s", "before it tags bottom again"],
    ),
    "run start of the wrong dimension": (
        ["run", "--start", "wob_setpoint=60m"],
        ["--start: wob_setpoint = 60 m is a length, expected a force"],
    ),
}


@pytest.fixture
def nothing_starts(monkeypatch):
    """Every way a command starts an FMU or an engine made to fail the test."""
    from drillstring import bench, fmu, rig, soak, study

    def started(*args, **kwargs):
        raise AssertionError("started before the arguments were checked")

    monkeypatch.setattr(fmu.Model, "instance", started)
    monkeypatch.setattr(study, "run_all", started)
    monkeypatch.setattr(rig, "steady_surface_torque", started)
    monkeypatch.setattr(soak, "long_run", started)
    monkeypatch.setattr(soak, "cycles", started)
    monkeypatch.setattr(bench, "stepped", started)


def main_status(argv):
    """cli.main's exit status, argparse's own exits included."""
    try:
        return cli.main(argv)
    except SystemExit as e:
        return e.code


@pytest.mark.parametrize("case", BAD)
def test_a_bad_command_line_is_one_line_before_anything_starts(
    case, fmu_path, nothing_starts, capsys
):
    argv, words = BAD[case]
    status = main_status([argv[0], "--fmu", fmu_path, *argv[1:]])
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert status == 2, (status, out, err)
    assert len(lines) == 1 and out == "", (out, err)
    assert lines[0].startswith(f"drillstring {argv[0]}: "), lines[0]
    for w in words:
        assert w in lines[0], (w, lines[0])


def test_an_unknown_command_names_the_nearest(capsys):
    assert main_status(["rnu"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "'rnu' is not one of run, cases" in line and "did you mean run?" in line


def test_an_unknown_controller_never_reaches_libcosim(fmu_path):
    """The case that aborted the process (libcosim's cosim::error), as a separate process."""
    refused(
        drillstring("rig", "--fmu", fmu_path, "--controllers", "pid"),
        "drillstring rig: --controllers: 'pid' is not one of",
    )


def test_field_units_are_echoed_in_si_and_a_short_horizon_warned(fmu_path, tmp_path, capsys):
    """`run` with a WOB in kN and a speed in rpm: each echoed once in SI; the FMU started at
    them (its steady start: the WOB at t = 0 is the setpoint, the bit turns at the top drive's
    speed); a 0.2 s horizon is warned as shorter than the SSI's 20 s window, and the SSI column
    is NaN with the note in the units row."""
    argv = ["run", "--fmu", fmu_path, "--horizon", "0.2", "--scenario", str(SHORT)]
    argv += ["--start", "wob_setpoint=90kN", "--start", "top_drive_speed=80rpm"]
    assert cli.main([*argv, "--out", str(tmp_path)]) == 0
    out, err = capsys.readouterr()
    assert out.splitlines()[:2] == [
        "wob_setpoint = 90 kN → 90000 N",
        f"top_drive_speed = 80 rpm → {80 * np.pi / 30:.10g} rad/s",
    ]
    warning = [line for line in err.splitlines() if "warning" in line]
    assert len(warning) == 1 and "shorter than the stick-slip index's 20 s window" in warning[0]
    columns, _, notes = tables.read(tmp_path / "default.csv")
    assert columns["weight_on_bit"][0] == pytest.approx(90e3, rel=1e-3)
    assert columns["bit_angular_velocity"][0] == pytest.approx(80 * np.pi / 30, rel=1e-3)
    assert np.all(np.isnan(columns["stick_slip_index"]))
    assert notes["stick_slip_index"].startswith("NaN until t >= 20.1 s")


def test_help_says_the_bare_units_and_fmpy_first_step():
    subparsers = cli.parser()._subparsers._group_actions[0].choices
    rig_help = " ".join(subparsers["rig"].format_help().split())
    assert "a bare number in rpm" in rig_help and "a bare number in kN" in rig_help
    assert "fmpy.ssp feeds every connected input 0 on the first step" in rig_help
    assert "SI unit" in " ".join(subparsers["run"].format_help().split())


def test_a_sweep_whose_points_all_fail_exits_1(fmu_path, tmp_path, capsys):
    """A bit law the FMU refuses at every point (a String it checks itself): status 1."""
    argv = ["sweep", "--fmu", fmu_path, "--horizon", "0.05", "--scenario", str(SHORT)]
    argv += ["--axis", "bit_law=granite,basalt", "--workers", "1", "--out", str(tmp_path)]
    assert cli.main(argv) == 1
    columns, _, _ = tables.read(tmp_path / "sweep.parquet")
    assert all("is not one of" in e for e in columns["error"]), columns["error"]
