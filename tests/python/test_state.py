"""FMU state: get/set and serialize/deserialize reproduce the outputs bit for bit."""

from conftest import Slave, run_steps


def test_save_step_restore_step_is_identical(md, unzipped):
    s = Slave(md, unzipped)
    s.start()
    run_steps(s, 20, 0.005)
    state = s.fmu.getFMUstate()
    s.fmu.setReal([s.vr["top_drive_speed"]], [8.0])
    first = run_steps(s, 30, 0.005, t0=0.1)
    s.fmu.setFMUstate(state)
    s.fmu.setReal([s.vr["top_drive_speed"]], [8.0])
    again = run_steps(s, 30, 0.005, t0=0.1)
    assert first == again
    s.fmu.freeFMUstate(state)
    s.free()


def test_serialized_state_continues_identically_in_a_fresh_instance(md, unzipped):
    a = Slave(md, unzipped, name="a")
    a.start()
    run_steps(a, 25, 0.004)
    blob = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
    assert bytes(blob[:8]) == b"DSFMUST\0"
    expected = run_steps(a, 40, 0.004, t0=0.1)
    b = Slave(md, unzipped, name="b")
    b.start()
    state = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(state)
    got = run_steps(b, 40, 0.004, t0=0.1)
    assert got == expected
    b.fmu.freeFMUstate(state)
    # A corrupted blob is refused with a message.
    bad = bytearray(blob)
    bad[0:8] = b"NOTSTATE"
    try:
        b.fmu.deSerializeFMUstate(bytes(bad))
        raise AssertionError("accepted a corrupted state")
    except Exception:
        assert "not a serialized Drillstring state" in b.text()
    a.free()
    b.free()
