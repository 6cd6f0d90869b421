"""The rig's first step under fmpy.ssp: fmpy.ssp 0.3.32 starts every connector at 0, so without
rig.run_fmpy's feed the string's top is held still and the drive unloaded on the first step;
with it, each connected input takes its partner's output after initialization, and the first
step's torques are libcosim's. And `rig --wob`: the WOB setpoint reaches the string."""

import numpy as np
import pytest

from drillstring import rig
from drillstring.signal import rad_s

SPEED, STOP, STEP = rad_s(30), 0.05, 0.01


@pytest.fixture(scope="module")
def values(fmu_path, topdrive_path):
    assert rig.SSP.exists(), "build it first: cargo run --release -p fmu"
    return rig.point("stiff_pi", SPEED, rig.steady_surface_torque(SPEED))


@pytest.fixture(scope="module")
def libcosim(values):
    return rig.run_libcosim(STOP, STEP, values)


def test_fmpy_takes_libcosims_first_step(values, libcosim):
    r = rig.run_fmpy(STOP, STEP, values)
    for name in ("surface_torque", "motor_torque", "top_drive_speed", "bit_angular_velocity"):
        assert r[name][0] == pytest.approx(libcosim[name][0], rel=1e-9), name


def test_without_the_feed_fmpy_unloads_the_first_step(values, libcosim, monkeypatch):
    """fmpy.ssp's own first step (every input 0): the surface torque more than 10 % below the
    steady one (4.94 against 6.73 kN·m when this was written)."""
    monkeypatch.setattr(rig, "feed_inputs", lambda *args: None)
    r = rig.run_fmpy(STOP, STEP, values)
    assert r["surface_torque"][0] < 0.9 * libcosim["surface_torque"][0]


def test_the_wob_setpoint_reaches_the_string(values):
    """At 80 kN the steady torque is lower than at the FMU's 100 kN, and the rig's first step in
    libcosim carries the 80 kN one."""
    torque80 = rig.steady_surface_torque(SPEED, wob=80e3)
    assert torque80 < 0.95 * values["TopDrive.surface_torque"]
    point = rig.point("stiff_pi", SPEED, torque80, wob=80e3)
    assert point["Drillstring.wob_setpoint"] == 80e3
    r = rig.run_libcosim(STOP, STEP, point)
    assert r["surface_torque"][0] == pytest.approx(torque80, rel=1e-3)


def test_the_rig_command_writes_its_table_with_units(fmu_path, tmp_path, capsys):
    """`drillstring rig` over 0.1 s (shorter than the SSI's window): rig.parquet with each
    controller's signals in SI and the SSI NaN, the table's SSI columns NaN, rig.png."""
    from drillstring import cli, tables

    argv = ["rig", "--fmu", fmu_path, "--horizon", "0.1", "--controllers", "stiff_pi"]
    assert cli.main([*argv, "--wob", "90", "--format", "parquet", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "wob_setpoint = 90 kN → 90000 N" in out and "| stiff_pi | nan | nan |" in out
    columns, units, notes = tables.read(tmp_path / "rig.parquet")
    assert units["time"] == "s" and units["stiff_pi.bit_angular_velocity"] == "rad/s"
    assert units["stiff_pi.surface_torque"] == "N.m" and units["stiff_pi.motor_torque"] == "N.m"
    assert "NaN until t >= 20.1 s" in notes["stiff_pi.stick_slip_index"]
    assert len(columns["time"]) == 10 and np.all(np.isnan(columns["stiff_pi.stick_slip_index"]))
    # The WOB given reached the string: its first-step torque is the steady one at 90 kN.
    torque90 = rig.steady_surface_torque(SPEED, wob=90e3)
    assert columns["stiff_pi.surface_torque"][0] == pytest.approx(torque90, rel=1e-3)
    assert (tmp_path / "rig.png").stat().st_size > 10_000
