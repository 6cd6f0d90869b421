"""Bad input gets fmi2Error and a logged message naming the problem; the host survives."""

import json

import pytest
from fmpy.fmi1 import FMICallException

from conftest import SHORT, Slave

ERROR = 3


def expect_error(slave, call, *words):
    with pytest.raises(FMICallException) as e:
        call()
    assert "status 3" in str(e.value), e.value
    text = slave.text()
    for w in words:
        assert w in text, f"{w!r} not in log:\n{text}"
    assert any(s == ERROR for s, _, _ in slave.messages)
    slave.messages.clear()


@pytest.fixture
def slave(md, unzipped):
    s = Slave(md, unzipped)
    yield s
    s.fmu.freeInstance()


def test_nan_and_negative_inputs(slave):
    slave.start()
    vr = slave.vr
    expect_error(
        slave,
        lambda: slave.fmu.setReal([vr["top_drive_speed"]], [float("nan")]),
        "top_drive_speed",
        "finite",
    )
    expect_error(
        slave, lambda: slave.fmu.setReal([vr["wob_setpoint"]], [-5.0]), "wob_setpoint", "-5"
    )
    expect_error(
        slave, lambda: slave.fmu.setReal([vr["block_velocity"]], [float("inf")]), "block_velocity"
    )
    # A rejected call changes nothing: the instance still steps with the old inputs.
    slave.fmu.doStep(0.0, 0.01)
    assert slave.get("wob_setpoint")[0] == 100e3


def test_unknown_references_and_wrong_types(slave):
    expect_error(
        slave, lambda: slave.fmu.setString([slave.vr["hook_load"]], ["x"]), "hook_load", "Real"
    )
    slave.start()
    expect_error(slave, lambda: slave.fmu.getReal([9999]), "unknown value reference 9999")
    expect_error(slave, lambda: slave.fmu.setReal([9999], [1.0]), "9999")
    expect_error(
        slave, lambda: slave.fmu.getReal([slave.vr["config_file"]]), "config_file", "String"
    )
    expect_error(slave, lambda: slave.fmu.getInteger([1]), "Integer")
    expect_error(slave, lambda: slave.fmu.getBoolean([10]), "Boolean")
    expect_error(
        slave, lambda: slave.fmu.setReal([slave.vr["hook_load"]], [1.0]), "hook_load", "output"
    )


def test_out_of_range_parameter_and_fixed_parameter_after_init(slave):
    expect_error(
        slave,
        lambda: slave.fmu.setReal([slave.vr["friction_coefficient"]], [-0.1]),
        "friction_coefficient",
    )
    slave.start()
    expect_error(
        slave,
        lambda: slave.fmu.setReal([slave.vr["contact_stiffness"]], [1e6]),
        "contact_stiffness",
        "fixed",
    )


def test_wrong_guid(md, unzipped):
    with pytest.raises(Exception):
        Slave(md, unzipped, guid="{00000000-0000-0000-0000-000000000000}")


def test_missing_and_invalid_scenario_files(slave, tmp_path):
    cf = slave.vr["config_file"]
    slave.fmu.setupExperiment(startTime=0.0)
    expect_error(
        slave, lambda: slave.fmu.setString([cf], [str(tmp_path / "nowhere.json")]), "nowhere.json"
    )
    bad = json.loads(SHORT.read_text())
    bad["stirng"] = bad.pop("string")
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    expect_error(slave, lambda: slave.fmu.setString([cf], [str(tmp_path / "bad.json")]), "stirng")
    bad = json.loads(SHORT.read_text())
    bad["contact"] = {"points_per_element": 0}
    (tmp_path / "range.json").write_text(json.dumps(bad))
    expect_error(
        slave,
        lambda: slave.fmu.setString([cf], [str(tmp_path / "range.json")]),
        "contact.points_per_element",
    )
    (tmp_path / "garbage.json").write_text("{ this is not json")
    expect_error(
        slave, lambda: slave.fmu.setString([cf], [str(tmp_path / "garbage.json")]), "garbage.json"
    )
    # After all that, a good file still works.
    slave.fmu.setString([cf], [str(SHORT)])
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    slave.fmu.doStep(0.0, 0.01)


def test_calls_in_the_wrong_state(slave):
    expect_error(slave, lambda: slave.fmu.doStep(0.0, 0.01), "fmi2DoStep", "Instantiated")
    expect_error(slave, lambda: slave.fmu.exitInitializationMode(), "fmi2ExitInitializationMode")
    slave.start()
    expect_error(
        slave,
        lambda: slave.fmu.enterInitializationMode(),
        "fmi2EnterInitializationMode",
        "the state stepComplete",
    )
    expect_error(slave, lambda: slave.fmu.setupExperiment(startTime=0.0), "fmi2SetupExperiment")
    slave.fmu.terminate()
    expect_error(slave, lambda: slave.fmu.doStep(0.0, 0.01), "the state terminated")


def test_bad_communication_steps(slave):
    slave.start()
    expect_error(slave, lambda: slave.fmu.doStep(0.0, 0.0), "communication step 0")
    expect_error(slave, lambda: slave.fmu.doStep(0.0, -0.01), "-0.01")
    expect_error(slave, lambda: slave.fmu.doStep(0.0, float("nan")), "NaN")
    slave.fmu.doStep(0.0, 0.01)
    expect_error(slave, lambda: slave.fmu.doStep(0.5, 0.01), "communication point 0.5", "0.01")
    slave.fmu.doStep(0.01, 0.02)  # variable communication steps are fine


def test_unsupported_functions_answer_error(slave):
    slave.start()
    f = slave.fmu
    expect_error(
        slave,
        lambda: f.getDirectionalDerivative([10], [1], [1.0]),
        "fmi2GetDirectionalDerivative",
        "not supported",
    )
    expect_error(
        slave, lambda: f.setRealInputDerivatives([1], [1], [0.0]), "fmi2SetRealInputDerivatives"
    )
    expect_error(slave, lambda: f.cancelStep(), "fmi2CancelStep")


def test_percent_signs_in_messages_reach_the_log_intact(slave, tmp_path):
    name = tmp_path / "100%_missing.json"
    expect_error(
        slave,
        lambda: slave.fmu.setString([slave.vr["config_file"]], [str(name)]),
        "100%_missing.json",
    )
