"""The rig with mud (rig/rig_mud.ssp, docs/hydraulics.md "The mud rig"): its operating point is
steady, the motor's differential pressure reaches the standpipe, and it rises with the WOB: the
signal directional drillers steer by."""

import pytest

from conftest import DATA
from drillstring import mud, rig

SHORT_MOTOR = DATA / "short_motor.json"
# The connectors rig_mud.ssp records (fmpy.ssp reads connectors only).
RECORDED = ["standpipe_pressure", "ecd", "bit_angular_velocity", "motor_speed", "weight_on_bit"]
MPA = 1e-6


def test_the_operating_point_starts_every_fmu_steady():
    """The drive's torque and the circuit's motor pressure and ROP start at the string's steady
    values (1e-3), the string's flow at the pump's."""
    _, point = rig.operating_point(mud.MUD_SSP)
    steady = mud.steady_point(point)
    for name in (
        "TopDrive.surface_torque",
        "Hydraulics.motor_differential_pressure",
        "Hydraulics.rop",
    ):
        assert point[name] == pytest.approx(steady[name], rel=1e-3), name
    assert point["Drillstring.flow_rate"] == point["Hydraulics.pump_flow_rate"]


def short_rig(wob, seconds=3.0):
    """The mud rig on the short motor string at 1500 L/min and WOB setpoint `wob` (N)."""
    flow = 0.025
    values = {
        "Drillstring.config_file": str(SHORT_MOTOR),
        "Hydraulics.config_file": str(SHORT_MOTOR),
        "Drillstring.wob_setpoint": wob,
        "Drillstring.flow_rate": flow,
        "Hydraulics.pump_flow_rate": flow,
    }
    torque = rig.steady_surface_torque(
        2 * 3.141592653589793,
        extra={"config_file": str(SHORT_MOTOR), "wob_setpoint": wob, "flow_rate": flow},
    )
    values["TopDrive.surface_torque"] = torque
    r = mud.run(values, seconds, 0.01)
    return {k: v[-100:].mean() for k, v in r.items()}


def test_the_differential_pressure_rises_with_the_wob_and_reaches_the_standpipe():
    low, high = short_rig(60e3), short_rig(100e3)
    print(
        f"WOB {low['weight_on_bit']:.0f} → {high['weight_on_bit']:.0f} N: motor Δp "
        f"{low['motor_differential_pressure'] * MPA:.3f} → "
        f"{high['motor_differential_pressure'] * MPA:.3f} MPa, standpipe "
        f"{low['standpipe_pressure'] * MPA:.3f} → {high['standpipe_pressure'] * MPA:.3f} MPa"
    )
    rise = high["motor_differential_pressure"] - low["motor_differential_pressure"]
    assert rise > 0.2e6
    # The circuit adds the motor's Δp to the pump pressure: the standpipe rises by as much,
    # within 2 % (the bit flow and the friction stay the pump's).
    standpipe = high["standpipe_pressure"] - low["standpipe_pressure"]
    assert standpipe == pytest.approx(rise, rel=0.02)
    assert high["bit_flow_rate"] == pytest.approx(0.025, rel=1e-3)


def test_the_ssp_runs_in_fmpy_as_in_the_master_loop():
    """rig_mud.ssp through fmpy.ssp at its operating point: the same standpipe pressure, motor
    pressure and bit speed as the package's master loop after 0.5 s (the engines differ only in
    how they start the connected inputs)."""
    recorded = {k: v for k, v in mud.SIGNALS.items() if k in RECORDED}
    ssp = rig.run_fmpy(0.5, 0.01, ssp=mud.MUD_SSP, signals=recorded)
    loop = mud.run({}, 0.5, 0.01)
    for name in recorded:
        assert ssp[name][-1] == pytest.approx(loop[name][-1], rel=1e-3), name
