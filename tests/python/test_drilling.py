"""The drilling process through the FMU: the bit-law, autodriller and rock parameters of every
FMI type, their bad values refused with a message naming the variable, and the depth-of-cut
law's delay buffer carried through a serialized state."""

import pytest
from test_errors import expect_error

from conftest import Slave, run_steps


@pytest.fixture
def slave(md, unzipped):
    s = Slave(md, unzipped)
    yield s
    s.fmu.freeInstance()


def test_bad_drilling_parameters_are_refused_by_name(slave):
    f, vr = slave.fmu, slave.vr
    expect_error(
        slave, lambda: f.setString([vr["bit_law"]], ["granite"]), "bit_law", "granite", "detournay"
    )
    expect_error(
        slave, lambda: f.setReal([vr["rock_specific_energy"]], [-1e6]), "rock_specific_energy"
    )
    expect_error(slave, lambda: f.setReal([vr["contact_stress"]], [-1.0]), "contact_stress")
    expect_error(slave, lambda: f.setReal([vr["wear_length"]], [-1e-3]), "wear_length")
    expect_error(slave, lambda: f.setInteger([vr["blades"]], [0]), "blades", "0")
    expect_error(slave, lambda: f.setReal([vr["max_block_velocity"]], [0.0]), "max_block_velocity")
    expect_error(
        slave, lambda: f.setReal([vr["max_block_velocity"]], [-0.01]), "max_block_velocity"
    )
    expect_error(slave, lambda: f.setInteger([vr["bit_law"]], [1]), "bit_law", "String")
    # The instance stays usable: good values are taken, read back and drilled with.
    f.setString([vr["bit_law"]], ["detournay"])
    f.setInteger([vr["blades"]], [5])
    f.setBoolean([vr["autodriller"]], [False])
    slave.start(inputs={"block_velocity": 0.004})
    assert f.getString([vr["bit_law"]]) == [b"detournay"]
    assert f.getInteger([vr["blades"]]) == [5]
    assert f.getBoolean([vr["autodriller"]]) == [False]
    run_steps(slave, 20, 0.01)
    assert f.getBoolean([vr["bit_on_bottom"]]) == [True]
    feed, rop = slave.get("feed_velocity", "rop")
    # Without the autodriller the block velocity is the feed, and the bit drills at that rate.
    assert feed == 0.004 and abs(rop - 0.004) < 0.05 * 0.004, (feed, rop)


def test_defaults_read_back(slave):
    f, vr = slave.fmu, slave.vr
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    assert f.getString([vr["bit_law"]]) == [b"formation"]
    assert f.getBoolean([vr["autodriller"]]) == [True]
    assert f.getInteger([vr["blades"]]) == [4]


def test_detournay_delay_buffer_survives_serialization(md, unzipped):
    a = Slave(md, unzipped, name="a")
    a.fmu.setString([a.vr["bit_law"]], ["detournay"])
    a.start()
    run_steps(a, 30, 0.01)
    blob = a.save()
    expected = run_steps(a, 30, 0.01, t0=0.3)
    b = Slave(md, unzipped, name="b")
    b.fmu.setString([b.vr["bit_law"]], ["detournay"])
    b.start()
    b.restore(blob)
    assert run_steps(b, 30, 0.01, t0=0.3) == expected
    a.free()
    b.free()
