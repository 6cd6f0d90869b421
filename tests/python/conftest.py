"""Shared helpers for the FMU tests: the packaged FMU, a fast scenario, and an FMI 2.0 slave
whose log messages are captured."""

import ctypes
import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi1 import calloc, free
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "Drillstring.fmu"
TOPDRIVE = ROOT / "TopDrive.fmu"
DATA = pathlib.Path(__file__).resolve().parent / "data"
SHORT = DATA / "short_string.json"


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.exists(), "build it first: cargo run --release -p fmu"
    return str(FMU)


@pytest.fixture(scope="session")
def topdrive_path():
    assert TOPDRIVE.exists(), "build it first: cargo run --release -p fmu"
    return str(TOPDRIVE)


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


class Slave:
    """An instance with captured log messages (status, category, text)."""

    def __init__(self, md, unzipdir, name="drill", guid=None, logging=False):
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._log = log
        # Like fmpy's own callbacks: a C proxy formats the message (printf) before Python sees it.
        addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu = FMU2Slave(
            guid=guid or md.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging)
        self.vr = vrs(md)

    def text(self):
        return "\n".join(m for _, _, m in self.messages)

    def start(self, scenario=SHORT, inputs=None, t0=0.0):
        f = self.fmu
        f.setupExperiment(startTime=t0)
        if scenario is not None:
            f.setString([self.vr["config_file"]], [str(scenario)])
        f.enterInitializationMode()
        for k, v in (inputs or {}).items():
            f.setReal([self.vr[k]], [v])
        f.exitInitializationMode()

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


OUTPUTS = [
    "bit_depth", "bit_axial_velocity", "bit_rotation_angle", "bit_angular_velocity",
    "bit_north", "bit_east", "bit_tvd", "weight_on_bit", "torque_on_bit",
    "surface_torque", "hook_load", "max_contact_force", "rop", "hole_depth", "depth_of_cut",
    "mse", "stick_slip_index", "feed_velocity",
]


def run_steps(slave, n, dt, t0=0.0):
    """Steps n times, returning the outputs after each step."""
    rows = []
    t = t0
    for _ in range(n):
        slave.fmu.doStep(t, dt)
        t += dt
        rows.append(slave.get(*OUTPUTS))
    return rows
