"""Shared helpers for the FMU tests: the packaged FMU, a fast scenario, and an FMI 2.0 instance
(the package's FMU helper) whose log messages are captured."""

import pathlib
import sys

import pytest
from fmpy import extract, read_model_description

from drillstring import fmu as helper

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "Drillstring.fmu"
TOPDRIVE = ROOT / "TopDrive.fmu"
HYDRAULICS = ROOT / "Hydraulics.fmu"
DATA = pathlib.Path(__file__).resolve().parent / "data"
SHORT = DATA / "short_string.json"
# The console script of the package, in the venv that runs the tests.
COMMAND = pathlib.Path(sys.executable).parent / "drillstring"


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.exists(), "build it first: cargo run --release -p fmu"
    return str(FMU)


@pytest.fixture(scope="session")
def topdrive_path():
    assert TOPDRIVE.exists(), "build it first: cargo run --release -p fmu"
    return str(TOPDRIVE)


@pytest.fixture(scope="session")
def hydraulics_path():
    assert HYDRAULICS.exists(), "build it first: cargo run --release -p fmu"
    return str(HYDRAULICS)


@pytest.fixture(scope="session")
def unzipped(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    extract(fmu_path, str(d))
    return d


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path)


def vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


class Slave(helper.Instance):
    """The package's instance, started on the short string unless told otherwise."""

    def __init__(self, md, unzipdir, name="drill", guid=None, logging=False):
        super().__init__(md, unzipdir, name=name, guid=guid, logging=logging)

    def start(self, scenario=SHORT, inputs=None, t0=0.0):
        values = {} if scenario is None else {"config_file": str(scenario)}
        super().start({**values, **(inputs or {})}, t0)


OUTPUTS = [
    "bit_depth",
    "bit_axial_velocity",
    "bit_rotation_angle",
    "bit_angular_velocity",
    "bit_north",
    "bit_east",
    "bit_tvd",
    "weight_on_bit",
    "torque_on_bit",
    "surface_torque",
    "hook_load",
    "max_contact_force",
    "rop",
    "hole_depth",
    "depth_of_cut",
    "mse",
    "stick_slip_index",
    "feed_velocity",
]


def run_steps(slave, n, dt, t0=0.0):
    """Steps n times, returning the outputs after each step."""
    rows = []
    t = t0
    for _ in range(n):
        slave.step(t, dt)
        t += dt
        rows.append(slave.get(*OUTPUTS))
    return rows
