"""One place per value (docs/fmi.md, "Parameters and the scenario file"): every declared min and
max is what fmi2Set* accepts, read from the model description; writing every parameter's start
value, as SSP tools and OMSimulator do, gives the same run as writing none; and a scenario file
that sets a model constant is refused with a message naming the key and its parameter."""

import json
import math

import pytest
from test_errors import expect_error

from conftest import OUTPUTS, SHORT, Slave, run_steps


def ranged(md):
    """The numeric inputs and parameters with a declared min or max."""
    return [
        v
        for v in md.modelVariables
        if v.causality in ("input", "parameter")
        and v.type in ("Real", "Integer")
        and (v.min is not None or v.max is not None)
    ]


def setter(slave, v):
    if v.type == "Real":
        return lambda x: slave.fmu.setReal([v.valueReference], [x])
    return lambda x: slave.fmu.setInteger([v.valueReference], [x])


def test_declared_bounds_are_accepted_and_values_just_outside_refused(md, unzipped):
    s = Slave(md, unzipped)
    variables = ranged(md)
    assert len(variables) > 20
    for v in variables:
        put = setter(s, v)
        num = float if v.type == "Real" else int
        if v.min is not None:
            lo = num(v.min)
            put(lo)
            outside = math.nextafter(lo, -math.inf) if v.type == "Real" else lo - 1
            expect_error(s, lambda: put(outside), v.name)
        if v.max is not None:
            hi = num(v.max)
            put(hi)
            outside = math.nextafter(hi, math.inf) if v.type == "Real" else hi + 1
            expect_error(s, lambda: put(outside), v.name)
    s.fmu.freeInstance()


def write_every_start(slave, md, config_file):
    """What an SSP tool does: every parameter's start value, the configured file for config_file."""
    f = slave.fmu
    for v in md.modelVariables:
        if v.causality != "parameter" or v.start is None:
            continue
        r = [v.valueReference]
        if v.name == "config_file":
            f.setString(r, [str(config_file)])
        elif v.type == "Real":
            f.setReal(r, [float(v.start)])
        elif v.type == "Integer":
            f.setInteger(r, [int(v.start)])
        elif v.type == "Boolean":
            f.setBoolean(r, [v.start in ("true", "1")])
        else:
            f.setString(r, [v.start])


def run(md, unzipped, write_starts):
    s = Slave(md, unzipped)
    s.fmu.setupExperiment(startTime=0.0)
    if write_starts:
        write_every_start(s, md, SHORT)
    else:
        s.fmu.setString([s.vr["config_file"]], [str(SHORT)])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    rows = run_steps(s, 50, 0.01)
    s.free()
    return rows


def test_writing_every_start_value_changes_nothing(md, unzipped):
    assert run(md, unzipped, write_starts=True) == run(md, unzipped, write_starts=False)


@pytest.mark.parametrize(
    "block, key, parameter, value",
    [
        ("friction", "coefficient", "friction_coefficient", 0.35),
        ("contact", "stiffness", "contact_stiffness", 1e7),
        ("bit", "law", "bit_law", "detournay"),
        ("solver", "internal_step", "internal_step", 1e-4),
        ("mud", "density", "mud_density", 1200.0),
    ],
)
def test_a_scenario_cannot_set_a_model_constant(
    md, unzipped, tmp_path, block, key, parameter, value
):
    sc = json.loads(SHORT.read_text())
    sc.setdefault(block, {})[key] = value
    path = tmp_path / "constants.json"
    path.write_text(json.dumps(sc))
    s = Slave(md, unzipped)
    s.fmu.setupExperiment(startTime=0.0)
    cf = s.vr["config_file"]
    expect_error(s, lambda: s.fmu.setString([cf], [str(path)]), f"{block}.{key}", parameter)
    s.fmu.freeInstance()


def test_the_parameter_sets_what_the_scenario_may_not(md, unzipped):
    """friction_coefficient 0.35 by parameter raises the surface torque over the default's."""
    start = float(next(v.start for v in md.modelVariables if v.name == "friction_coefficient"))
    torque = []
    for mu in (None, 0.35):
        s = Slave(md, unzipped)
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.setString([s.vr["config_file"]], [str(SHORT)])
        if mu is not None:
            s.fmu.setReal([s.vr["friction_coefficient"]], [mu])
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        rows = run_steps(s, 10, 0.01)
        torque.append(rows[-1][OUTPUTS.index("surface_torque")])
        assert s.fmu.getReal([s.vr["friction_coefficient"]])[0] == (start if mu is None else mu)
        s.free()
    assert torque[1] > torque[0]
