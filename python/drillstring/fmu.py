"""The one FMU helper: open an FMU, check start values against its modelDescription.xml, run an
instance (start values by name in SI, inputs, steps, outputs, saved states) with its log kept.

Every command and the FMU tests go through this module; fmpy's FMU2Slave is the binding.
"""

import ctypes
import json
import math
import pathlib
import shutil
import tempfile
import zipfile

import fmpy
import fmpy.logging
import numpy as np

# Modules, not their ctypes objects: the study engine sends this module's classes to remote
# workers by value (cloudpickle), with the modules they use by name.
from fmpy import fmi1, fmi2

from . import units
from .errors import BadInput, Failed, near  # noqa: F401 (the commands take them from here)

SETTABLE = ("input", "parameter")


def parse_assignment(text, option):
    """'NAME=VALUE' -> (NAME, VALUE as text)."""
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise BadInput(f"{option} {text!r}: expected NAME=VALUE")
    return name.strip(), value


class Model:
    """An FMU's modelDescription.xml, read once: variables by name, value checks, and (lazily)
    the unzipped FMU."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        if not self.path.is_file():
            raise BadInput(f"no FMU at {self.path} (build it: cargo run --release -p fmu)")
        try:
            self.md = fmpy.read_model_description(str(self.path))
        except Exception as e:  # a damaged zip or an XML fmpy refuses
            raise BadInput(f"{self.path} is not a readable FMU: {e}") from None
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.units = {u.name: units.Unit.of_fmi(u) for u in self.md.unitDefinitions}
        self.conversions = []  # "name = 100 kN → 100000 N" per value given with a unit
        self._unzipped = None

    @property
    def unzipdir(self):
        """The FMU extracted into a temporary directory (removed by close())."""
        if self._unzipped is None:
            self._unzipped = pathlib.Path(tempfile.mkdtemp(prefix="drillstring-fmu-"))
            with zipfile.ZipFile(self.path) as z:
                z.extractall(self._unzipped)
        return self._unzipped

    def close(self):
        if self._unzipped is not None:
            shutil.rmtree(self._unzipped, ignore_errors=True)
            self._unzipped = None

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def outputs(self):
        return self.names("output")

    def settable(self, name, option):
        """The input or parameter `name`, or BadInput naming the nearest names."""
        var = self.variables.get(name)
        if var is not None and var.causality in SETTABLE:
            return var
        known = [v.name for v in self.md.modelVariables if v.causality in SETTABLE]
        hint = near(name, known)
        what = f"is an {var.causality}, not settable" if var is not None else "is not a variable"
        raise BadInput(f"{option}: {name!r} {what} of {self.path.name}{hint}")

    def parse(self, name, text, option):
        """A value given as text, typed by the variable and checked against its min/max. A Real
        may carry a unit of the variable's dimension (`100kN`), a bare number is in the
        variable's unit; each conversion is kept in `conversions`."""
        var = self.settable(name, option)
        text = text.strip()
        if var.type == "Real":
            value = self.real(var, text, option)
            self.check(name, value, option)
            return value
        try:
            if var.type in ("Integer", "Enumeration"):
                value = int(text)
            elif var.type == "Boolean":
                value = {"true": True, "1": True, "false": False, "0": False}[text.lower()]
            else:
                value = text
        except (ValueError, KeyError):
            raise BadInput(f"{option}: {name} = {text!r} is not a {var.type}") from None
        self.check(name, value, option)
        return value

    def real(self, var, text, option):
        """A Real variable's value from text with or without a unit."""
        unit = self.units.get(var.unit) if var.unit else units.DIMENSIONLESS
        if unit is None:  # a unit without a BaseUnit: nothing to convert by
            try:
                return float(text)
            except ValueError:
                raise BadInput(
                    f"{option}: {var.name} = {text!r}: give a bare number in {var.unit}"
                ) from None
        value, read = units.convert(text, unit, unit, f"{option}: {var.name} =")
        if read:
            self.conversions.append(f"{var.name} = {read}")
        return value

    def check(self, name, value, option):
        """BadInput if `value` lies outside the variable's declared [min, max], or names a
        scenario that cannot be read."""
        var = self.settable(name, option)
        if var.type in ("Real", "Integer") and not isinstance(value, bool):
            lo = float(var.min) if var.min is not None else -math.inf
            hi = float(var.max) if var.max is not None else math.inf
            if not lo <= value <= hi:
                bounds = f"[{var.min or '-inf'}, {var.max or 'inf'}]"
                raise BadInput(
                    f"{option}: {name} = {value:g} is outside {bounds}"
                    f" ({self.path.name}'s modelDescription.xml)"
                )
        if name == "config_file":
            self.check_scenario(value, option)

    def check_scenario(self, value, option):
        """A scenario must be a readable JSON object: a file (relative to the working directory)
        or, as the FMU resolves names, one of its resources; '' is the embedded default."""
        if not value:
            return
        path = pathlib.Path(value)
        if path.is_file():
            try:
                text = path.read_text()
            except OSError as e:
                raise BadInput(f"{option}: scenario {value}: {e.strerror}") from None
        else:
            with zipfile.ZipFile(self.path) as z:
                try:
                    text = z.read(f"resources/{value}").decode()
                except KeyError:
                    raise BadInput(
                        f"{option}: scenario {value}: no such file (nor in "
                        f"{self.path.name}'s resources)"
                    ) from None
        try:
            scenario = json.loads(text)
        except ValueError as e:
            raise BadInput(f"{option}: scenario {value} is not JSON: {e}") from None
        if not isinstance(scenario, dict):
            raise BadInput(f"{option}: scenario {value} is not a JSON object")

    def parse_starts(self, specs, option="--start"):
        """['NAME=VALUE', ...] -> {NAME: value}, each checked."""
        return {
            name: self.parse(name, value, option)
            for name, value in (parse_assignment(s, option) for s in specs)
        }

    def instance(self, name="drillstring", **kwargs):
        return Instance(self.md, self.unzipdir, name=name, **kwargs)


class Instance:
    """One FMU instance with its log messages kept as (status, category, text).

    `fmu` is the fmpy FMU2Slave underneath, for the calls this class does not wrap."""

    def __init__(self, md, unzipdir, name="drillstring", guid=None, logging=False):
        self.md = md
        self.variables = {v.name: v for v in md.modelVariables}
        self.vr = {n: v.valueReference for n, v in self.variables.items()}
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode("utf-8", "replace")))

        self.callbacks = fmi2.fmi2CallbackFunctions()
        self.callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(fmi1.calloc)
        self.callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(fmi1.free)
        self._log = log  # the ctypes callback must outlive the instance
        # As fmpy's own callbacks: a C proxy formats the message (printf) before Python sees it.
        fmpy.logging.addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu = fmi2.FMU2Slave(
            guid=guid or md.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.logging = logging
        self.partial = None  # the rows recorded before a failed step (record)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging)
        self.started = False

    def reinstantiate(self):
        """Frees this instance and instantiates a new one on the library already loaded (what a
        soak of instantiate/free cycles wants: no dlopen per cycle)."""
        self.fmu.fmi2FreeInstance(self.fmu.component)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=self.logging)
        self.started = False

    def text(self):
        return "\n".join(m for _, _, m in self.messages)

    def errors(self):
        return [m for s, _, m in self.messages if s >= 2]  # Discard, Error, Fatal

    def set(self, values):
        """Sets {name: value} by each variable's type."""
        for name, value in values.items():
            var = self.variables[name]
            setter = {
                "Real": self.fmu.setReal,
                "Integer": self.fmu.setInteger,
                "Enumeration": self.fmu.setInteger,
                "Boolean": self.fmu.setBoolean,
                "String": self.fmu.setString,
            }[var.type]
            setter([var.valueReference], [value])

    def start(self, values=None, t0=0.0):
        """fmi2SetupExperiment, the parameters (config_file first: the scenario decides what the
        others apply to), fmi2EnterInitializationMode, the inputs, fmi2ExitInitializationMode:
        the FMU starts in steady drilling at those inputs."""
        values = values or {}
        self.started = True
        self.messages.clear()
        self.fmu.setupExperiment(startTime=t0)
        params = sorted(
            (k for k in values if self.variables[k].causality != "input"),
            key=lambda k: k != "config_file",
        )
        self.set({k: values[k] for k in params})
        self.fmu.enterInitializationMode()
        self.set({k: v for k, v in values.items() if self.variables[k].causality == "input"})
        self.fmu.exitInitializationMode()

    def reset(self):
        """fmi2Reset: the instance as freshly instantiated (parameters, inputs, scenario
        forgotten)."""
        self.fmu.reset()
        self.started = False

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def record(self, names, horizon, interval, t0=0.0, each=None):
        """Steps from t0 to t0 + horizon between the communication points t0 + k·interval (the
        steps fmpy.simulate_fmu takes), reading `names` at t0 and after each step. Returns
        {"time": ..., name: ...} arrays; if a step fails, `partial` holds the rows up to it.
        each(k, n) is called after step k of n (progress)."""
        n = round(horizon / interval)
        read = self.reader(names)
        rows = np.full((n + 1, len(names)), np.nan)
        rows[0] = read()
        done = 0  # the rows recorded: a Ctrl-C in the step, the read or the progress keeps them
        try:
            for k in range(n):
                self.step(t0 + k * interval, (k + 1) * interval - k * interval)
                rows[k + 1] = read()
                done = k + 1
                if each is not None:
                    each(k + 1, n)
        except BaseException:  # a failed step or Ctrl-C: keep what was recorded
            self.partial = table(names, rows[: done + 1], t0, interval)
            raise
        return table(names, rows, t0, interval)

    def reader(self, names):
        """A function reading `names` (Real, Integer or Boolean) as one row of floats: one call
        per type."""
        getters = {
            "Real": self.fmu.getReal,
            "Integer": self.fmu.getInteger,
            "Enumeration": self.fmu.getInteger,
            "Boolean": self.fmu.getBoolean,
        }
        groups = {}
        for i, n in enumerate(names):
            var = self.variables[n]
            idx, refs = groups.setdefault(var.type, ([], []))
            idx.append(i)
            refs.append(var.valueReference)
        row = np.empty(len(names))

        def read():
            for kind, (idx, refs) in groups.items():
                row[idx] = getters[kind](refs)
            return row

        return read

    def save(self):
        """The FMU state, serialized (bytes)."""
        state = self.fmu.getFMUstate()
        try:
            return self.fmu.serializeFMUstate(state)
        finally:
            self.fmu.freeFMUstate(state)

    def restore(self, blob):
        state = self.fmu.deSerializeFMUstate(blob)
        self.fmu.setFMUstate(state)
        self.fmu.freeFMUstate(state)

    def terminate(self):
        self.fmu.terminate()

    def free(self):
        """fmi2Terminate, then fmi2FreeInstance."""
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()

    def close(self):
        """Frees the instance whatever state it is in (a failed one may refuse fmi2Terminate)."""
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def table(names, rows, t0, interval):
    out = {"time": t0 + interval * np.arange(len(rows))}
    out.update(zip(names, np.asarray(rows).T))
    return out
