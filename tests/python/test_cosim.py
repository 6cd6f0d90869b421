"""Closed loop with a controller FMU: a pythonfmu PI controller commands top_drive_speed from the
drillstring's bit_angular_velocity, run through fmpy.ssp (an .ssp made here) and libcosimpy;
both runs agree."""

import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp

HERE = pathlib.Path(__file__).resolve().parent
STEP, STOP = 0.01, 1.0

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="rig">
  <ssd:System name="rig">
    <ssd:Elements>
      <ssd:Component name="drillstring" source="resources/Drillstring.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="top_drive_speed" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="bit_angular_velocity" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="surface_torque" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="controller" source="resources/SpeedController.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="bit_speed" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="command" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="drillstring" startConnector="bit_angular_velocity" endElement="controller" endConnector="bit_speed"/>
      <ssd:Connection startElement="controller" startConnector="command" endElement="drillstring" endConnector="top_drive_speed"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"""


@pytest.fixture(scope="module")
def controller(tmp_path_factory):
    d = tmp_path_factory.mktemp("controller")
    pythonfmu = pathlib.Path(sys.executable).with_name("pythonfmu")
    subprocess.run(
        [str(pythonfmu), "build", "-f", str(HERE / "data" / "speed_controller.py"), "-d", str(d)],
        check=True,
        capture_output=True,
    )
    return d / "SpeedController.fmu"


def run_fmpy_ssp(fmu_path, controller, tmp_path):
    ssp = tmp_path / "rig.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.writestr("SystemStructure.ssd", SSD)
        z.write(fmu_path, "resources/Drillstring.fmu")
        z.write(controller, "resources/SpeedController.fmu")
    r = simulate_ssp(str(ssp), stop_time=STOP, step_size=STEP)
    return (
        r["drillstring.bit_angular_velocity"],
        r["drillstring.surface_torque"],
        r["controller.command"],
    )


def run_libcosim(fmu_path, controller):
    """The same loop in libcosim, its first step given what fmpy.ssp gives it: 0 on every
    connected input."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    def vr(path, name):
        return next(
            v.valueReference
            for v in read_model_description(str(path)).modelVariables
            if v.name == name
        )

    ex = CosimExecution.from_step_size(step_size=int(STEP * 1e9))
    ds = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="drillstring"))
    pi = ex.add_local_slave(CosimLocalSlave(fmu_path=str(controller), instance_name="controller"))
    speed, torque = vr(fmu_path, "bit_angular_velocity"), vr(fmu_path, "surface_torque")
    ex.connect_real_variables(ds, speed, pi, vr(controller, "bit_speed"))
    ex.connect_real_variables(pi, vr(controller, "command"), ds, vr(fmu_path, "top_drive_speed"))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    first = CosimManipulator.create_override()
    ex.add_manipulator(first)
    inputs = [(ds, vr(fmu_path, "top_drive_speed")), (pi, vr(controller, "bit_speed"))]
    for slave, ref in inputs:
        first.slave_real_values(slave, [ref], [0.0])
    rows = []
    for k in range(int(round(STOP / STEP))):
        assert ex.step()
        if k == 0:
            for slave, ref in inputs:
                first.reset_variables(slave, CosimVariableType.REAL, [ref])
        rows.append(
            (
                obs.last_real_values(ds, [speed])[0],
                obs.last_real_values(ds, [torque])[0],
                obs.last_real_values(pi, [vr(controller, "command")])[0],
            )
        )
    return [np.array(c) for c in zip(*rows)]


def test_closed_loop_in_fmpy_ssp_and_libcosim_agree(fmu_path, controller, tmp_path):
    a_speed, a_torque, a_cmd = run_fmpy_ssp(fmu_path, controller, tmp_path)
    b_speed, b_torque, b_cmd = run_libcosim(fmu_path, controller)
    n = min(len(a_speed), len(b_speed))
    a_speed, a_torque, a_cmd, b_speed, b_torque, b_cmd = (
        x[:n] for x in (a_speed, a_torque, a_cmd, b_speed, b_torque, b_cmd)
    )
    for x in (a_speed, a_torque, b_speed, b_torque):
        assert np.all(np.isfinite(x))
    # The loop is closed: the command moves with the measured bit speed.
    assert np.ptp(a_cmd) > 0.01 and np.ptp(b_cmd) > 0.01
    # libcosim is given fmpy.ssp's first step (0 on every connected input); after the loop has
    # closed the runs agree within 1 %.
    late = slice(n // 5, n)
    print(
        f"max |Δ bit speed| {np.max(np.abs(a_speed[late] - b_speed[late])):.3e} rad/s, max |Δ surface torque| {np.max(np.abs(a_torque[late] - b_torque[late])):.3e} N·m"
    )
    assert np.max(np.abs(a_speed[late] - b_speed[late])) < 0.01 * np.mean(np.abs(b_speed)), (
        a_speed[late][-5:],
        b_speed[late][-5:],
    )
    assert np.max(np.abs(a_torque[late] - b_torque[late])) < 0.01 * np.mean(np.abs(b_torque))
