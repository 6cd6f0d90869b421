"""The size budget (docs/guarantees.md): a scenario too big for the machine is refused at
fmi2ExitInitializationMode in seconds with a message, the host survives it, and a long start
logs its stages."""

import json
import re
import time

import pytest
from fmpy.fmi1 import FMICallException

from conftest import ROOT, SHORT, Slave, run_steps


def scenario_file(tmp_path, base, **mesh):
    sc = json.loads(base.read_text())
    sc["mesh"] = {**sc.get("mesh", {}), **mesh}
    path = tmp_path / "big.json"
    path.write_text(json.dumps(sc))
    return path


def refused(slave, scenario, budget=None):
    """Starts `scenario` and returns the error message and the seconds it took."""
    f = slave.fmu
    f.setupExperiment(startTime=0.0)
    f.setString([slave.vr["config_file"]], [str(scenario)])
    if budget is not None:
        f.setReal([slave.vr["memory_budget"]], [budget])
    f.enterInitializationMode()
    t = time.perf_counter()
    with pytest.raises(FMICallException) as e:
        f.exitInitializationMode()
    took = time.perf_counter() - t
    assert "status 3" in str(e.value), e.value
    return slave.text(), took


def clean_run(md, unzipped):
    s = Slave(md, unzipped)
    s.start()
    rows = run_steps(s, 20, 0.01)
    s.free()
    return rows


def test_centimetre_elements_are_refused_in_seconds_and_the_host_survives(md, unzipped, tmp_path):
    before = clean_run(md, unzipped)
    # The paper's well with 1 cm elements: 624 523 elements, about 20 GB.
    big = scenario_file(
        tmp_path,
        ROOT / "resources" / "default_scenario.json",
        max_element_length=0.01,
        max_frequency=0.0,
    )
    s = Slave(md, unzipped)
    text, took = refused(s, big)
    s.fmu.freeInstance()
    assert took < 5.0, f"refused after {took:.1f} s"
    for words in [
        "mesh.max_element_length 0.01 m",
        "elements",
        "unknowns",
        "contact points",
        "an estimated 17.9 GB",
        "memory_budget = 4.0 GB",
    ]:
        assert words in text, f"{words!r} not in: {text}"
    # The same process then runs a fresh default instance exactly as before.
    assert clean_run(md, unzipped) == before


def test_a_scenario_just_under_the_budget_initializes(md, unzipped, tmp_path):
    fine = scenario_file(tmp_path, SHORT, max_element_length=5.0)
    s = Slave(md, unzipped)
    text, _ = refused(s, fine, budget=1e6)
    s.fmu.freeInstance()
    need = float(re.search(r"an estimated ([0-9.]+) MB", text).group(1)) * 1e6
    assert "memory_budget = 1.0 MB" in text, text
    s = Slave(md, unzipped)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setString([s.vr["config_file"]], [str(fine)])
    # Just above the estimate (printed to 0.1 MB): it initializes and steps.
    s.fmu.setReal([s.vr["memory_budget"]], [need + 0.06e6])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.fmu.doStep(0.0, 0.01)
    s.free()


def test_the_start_logs_its_stages(md, unzipped):
    s = Slave(md, unzipped, logging=True)
    s.start()
    stages = [m for _, c, m in s.messages if c == "logEvents"]
    s.free()
    text = "\n".join(stages)
    for words in [
        "size: ",
        "elements",
        "an estimated",
        "statics: load 1.0000 of 1 converged",
        "started",
    ]:
        assert words in text, f"{words!r} not in:\n{text}"
