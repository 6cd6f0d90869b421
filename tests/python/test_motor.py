"""The mud motor and the autodriller modes through fmpy: the shipped resources/motor.json turns its
bit at the string's speed plus the rotor's, the rotor at the speed its torque leaves of the
no-load speed ([M1]-[M2], docs/physics.md "The mud motor"); bad motor input is refused naming it."""

import json
import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import ROOT, SHORT, Slave

MOTOR = json.loads((ROOT / "resources" / "motor.json").read_text())["string"][-2]["motor"]


@pytest.fixture
def slave(md, unzipped):
    s = Slave(md, unzipped)
    yield s
    s.fmu.freeInstance()


def test_the_motor_well_drills_with_its_rotor(slave):
    q = MOTOR["rated_flow"]
    slave.start("motor.json", {"flow_rate": q})
    for k in range(50):
        slave.step(0.01 * k, 0.01)
    names = ["motor_speed", "motor_differential_pressure", "mud_motor_torque", "torque_on_bit"]
    speed, dp, torque, tob = slave.get(*names)
    top, bit = slave.get("top_drive_speed", "bit_angular_velocity")
    v, eta_v, eta_t = (
        MOTOR["displacement"],
        MOTOR["volumetric_efficiency"],
        MOTOR["torque_efficiency"],
    )
    leak = eta_v * q / MOTOR["stall_pressure"]
    # [M2]: the torque of the pressure; [M1]: the speed the pressure leaves.
    assert torque == pytest.approx(eta_t * v * dp / (2 * math.pi), rel=1e-9)
    assert speed == pytest.approx(2 * math.pi / v * (eta_v * q - leak * dp), rel=1e-9)
    # Steady drilling: the motor carries the bit's torque, the bit turns faster by the rotor.
    assert torque == pytest.approx(tob, rel=0.01)
    assert bit == pytest.approx(top + speed, rel=0.02)
    assert 0 < speed < 2 * math.pi * eta_v * q / v


def expect_error(slave, call, *words):
    with pytest.raises(FMICallException):
        call()
    text = slave.text()
    for w in words:
        assert w in text, f"{w!r} not in log:\n{text}"
    slave.messages.clear()


def test_bad_motor_input_is_refused_naming_it(slave, md, unzipped, tmp_path):
    slave.start()
    expect_error(slave, lambda: slave.set({"flow_rate": -0.01}), "flow_rate")
    # The short string has no motor: the differential-pressure mode has nothing to hold.
    expect_error(slave, lambda: slave.set({"autodriller_mode": 4}), "autodriller_mode", "motor")
    slave.step(0.0, 0.01)
    sc = json.loads(SHORT.read_text())
    sc["string"][-2]["motor"] = {"displacement": 0.0146}
    bad = tmp_path / "no_motor_data.json"
    bad.write_text(json.dumps(sc))
    other = Slave(md, unzipped, name="other")
    try:
        expect_error(other, lambda: other.start(bad), "volumetric_efficiency")
    finally:
        other.fmu.freeInstance()
