"""Drillstring.fmu and TopDrive.fmu pass fmpy's validation and FMU Manipulation Toolbox's
checks."""

import pathlib
import subprocess
import sys

import pytest
from fmpy.validation import validate_fmu


@pytest.fixture(params=["Drillstring", "TopDrive"])
def any_fmu(request, fmu_path, topdrive_path):
    return {"Drillstring": fmu_path, "TopDrive": topdrive_path}[request.param]


def test_fmpy_validate_finds_no_problem(any_fmu):
    assert validate_fmu(any_fmu) == []


def test_fmutool_check_passes(any_fmu):
    fmutool = pathlib.Path(sys.executable).with_name("fmutool")
    r = subprocess.run([str(fmutool), "-input", any_fmu, "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out
    assert "ERROR" not in out, out


def test_model_structure_lists_every_output(md):
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert len(outputs) == 42
    assert [u.variable.name for u in md.outputs] == [v.name for v in outputs]
    assert [u.variable.name for u in md.initialUnknowns] == [v.name for v in outputs]
    units = {v.name: (v.unit, v.displayUnit) for v in md.modelVariables}
    assert units["top_drive_speed"] == ("rad/s", "rpm")
    assert units["surface_torque"] == ("N.m", "kN.m")
    assert units["hook_load"] == ("N", "kN")
    assert units["bit_rotation_angle"] == ("rad", "deg")
