"""fmpy.simulate_fmu on the default scenario (the paper's well) with time-varying inputs."""

import json
import pathlib

import fmpy
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
RPM = np.pi / 30.0


def test_default_scenario_with_speed_ramp_and_wob_step(fmu_path):
    # Top drive 60 -> 66 rpm over the first second; WOB setpoint 100 -> 110 kN at 1 s.
    t = np.array([0.0, 1.0, 1.0, 3.0])
    table = np.array(
        list(zip(t, [60 * RPM, 66 * RPM, 66 * RPM, 66 * RPM], [100e3, 100e3, 110e3, 110e3])),
        dtype=[("time", float), ("top_drive_speed", float), ("wob_setpoint", float)],
    )
    r = fmpy.simulate_fmu(
        fmu_path,
        stop_time=3.0,
        output_interval=0.01,
        input=table,
        start_values={"block_velocity": 0.0035},
    )
    names = [n for n in r.dtype.names if n != "time"]
    for n in names:
        assert np.all(np.isfinite(r[n])), n

    # The bit turns with the top drive on average (the 6 km string's torsional wave needs 2 s to
    # bring the speed change down, and a WOB step winds the string up: within 15 %).
    top = np.interp(r["time"], t, table["top_drive_speed"])
    ratio = r["bit_angular_velocity"].mean() / top.mean()
    print("mean bit / top-drive speed", ratio)
    assert 0.85 < ratio < 1.15, ratio

    # The hook carries the string's weight (no mud in the default scenario) less the WOB.
    sc = json.loads((ROOT / "resources" / "default_scenario.json").read_text())
    weight = sum(s["mass_per_length"] * s["length"] for s in sc["string"]) * 9.80665
    hook, wob = r["hook_load"].mean(), r["weight_on_bit"].mean()
    assert abs(hook - (weight - wob)) < 0.01 * weight, (hook, weight, wob)
    # The WOB follows the setpoint and the bit law's undulation k_f x0 (1 - sin θ) in [0, 50 kN].
    late = r["time"] > 1.0
    assert 100e3 < r["weight_on_bit"][late].mean() < 160e3
    # The top drive overcomes the bit torque and the wall friction.
    assert r["surface_torque"].mean() > r["torque_on_bit"].mean() > 0
    # Bit on bottom at the scenario's depth; the bit law is a force, so the WOB step shortens
    # the string by about ΔW L/EA = 6 cm instead of drilling deeper.
    assert abs(r["bit_depth"][0] - sc["bit_depth"]) < 0.05
    assert abs(r["bit_depth"][-1] - r["bit_depth"][0]) < 0.2
