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
    blob = a.save()
    assert bytes(blob[:8]) == b"DSFMUST\0"
    expected = run_steps(a, 40, 0.004, t0=0.1)
    b = Slave(md, unzipped, name="b")
    b.start()
    b.restore(blob)
    got = run_steps(b, 40, 0.004, t0=0.1)
    assert got == expected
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


def test_sensor_outputs_and_contact_profile(md, unzipped, tmp_path):
    """A sensor placed at the bit reads the bit's velocities; the profile file lists every
    contact point with its maxima, consistent with the per-step maxima outputs."""
    import numpy as np

    s = Slave(md, unzipped)
    profile = tmp_path / "profile.csv"
    s.fmu.setString([s.vr["profile_file"]], [str(profile)])
    s.fmu.setReal([s.vr["sensor_depth_4"]], [752.3])
    s.fmu.setReal([s.vr["sensor_depth_1"]], [300.0])
    s.start()
    peak = 0.0
    t = 0.0
    for _ in range(40):
        s.fmu.doStep(t, 0.005)
        t += 0.005
        axial, spin, bit_axial, bit_spin, fc = s.get(
            "sensor4_axial_velocity",
            "sensor4_angular_velocity",
            "bit_axial_velocity",
            "bit_angular_velocity",
            "max_contact_force",
        )
        assert abs(axial - bit_axial) < 1e-9 and abs(spin - bit_spin) < 1e-9
        peak = max(peak, fc)
    lateral = s.get("sensor1_lateral_velocity_n1", "sensor1_lateral_velocity_n2")
    assert all(np.isfinite(lateral))
    s.free()
    rows = np.genfromtxt(profile, delimiter=",", names=True)
    assert len(rows) > 20 and np.all(np.diff(rows["md"]) > 0)
    # The profile records every internal step, the output only communication points.
    assert rows["max_contact_force"].max() >= peak - 1e-9 * max(peak, 1.0)
