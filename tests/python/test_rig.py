"""The rig: TopDrive.fmu's defaults derived from the paper's string, the rig in fmpy.ssp
(rig/rig.ssp) and in libcosimpy (rig/OspSystemStructure.xml) agreeing, and the shortened
stick-slip comparison of the controllers (the 60 s table is `drillstring rig`'s)."""

import json
import math

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT
from drillstring import rig
from drillstring.signal import rad_s, stick_slip_index

SCENARIO = json.loads((ROOT / "resources" / "default_scenario.json").read_text())


def starts(path):
    return {
        v.name: float(v.start)
        for v in read_model_description(path).modelVariables
        if v.start is not None and v.type == "Real"
    }


def shear_modulus():
    m = SCENARIO["material"]
    return m["youngs_modulus"] / (2 * (1 + m["poisson_ratio"]))


def lowest_torsional_frequency():
    """The string of the default scenario, clamped at the top and free at the bit: the lowest
    root of the bit torque of a unit top torque, the sections' transfer matrices multiplied
    (each uniform: θ'' + (ω/c)² θ = 0, T = GJ_p θ')."""
    g = shear_modulus()

    def bit_torque(w):
        theta, torque = 0.0, 1.0
        for s in SCENARIO["string"]:
            gj = g * math.pi * (s["od"] ** 4 - s["id"] ** 4) / 32
            k = w / math.sqrt(gj / s["inertia_per_length"])
            kl = k * s["length"]
            theta, torque = (
                theta * math.cos(kl) + torque / (gj * k) * math.sin(kl),
                -theta * gj * k * math.sin(kl) + torque * math.cos(kl),
            )
        return torque

    w = np.linspace(0.01, 1.5, 1500)
    t = np.array([bit_torque(x) for x in w])
    i = int(np.argmax(np.sign(t[:-1]) != np.sign(t[1:])))
    lo, hi = w[i], w[i + 1]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if np.sign(bit_torque(mid)) == np.sign(bit_torque(lo)) else (lo, mid)
    return 0.5 * (lo + hi)


def test_topdrive_defaults_are_the_papers_string(topdrive_path):
    s = starts(topdrive_path)
    # ζ = J_p √(Gρ) of the longest drill-pipe section.
    pipe = max(SCENARIO["string"], key=lambda x: x["length"])
    jp = math.pi * (pipe["od"] ** 4 - pipe["id"] ** 4) / 32
    zeta = jp * math.sqrt(shear_modulus() * SCENARIO["material"]["density"])
    assert (pipe["od"], pipe["id"]) == (0.1492, 0.1299)
    assert s["impedance"] == pytest.approx(zeta, rel=1e-3)
    # The design frequency: the string's lowest torsional frequency with the top clamped.
    assert s["stick_slip_frequency"] == pytest.approx(lowest_torsional_frequency(), rel=2e-3)


@pytest.fixture(scope="module")
def torque0(fmu_path):
    return rig.steady_surface_torque(rad_s(30))


@pytest.mark.parametrize("controller", ["stiff_pi", "ztorque"])
def test_fmpy_ssp_and_libcosim_agree(fmu_path, topdrive_path, torque0, controller):
    assert rig.SSP.exists(), "build it first: cargo run --release -p fmu"
    speed, stop, step = rad_s(30), 3.0, 0.01
    a = rig.run_fmpy(stop, step, rig.point(controller, speed, torque0))
    b = rig.run_libcosim(stop, step, rig.point(controller, speed, torque0))
    assert len(a["time"]) == len(b["time"]) == 300
    np.testing.assert_allclose(a["time"], b["time"], rtol=0, atol=1e-9)
    w_a, w_b = a["bit_angular_velocity"], b["bit_angular_velocity"]
    assert np.all(np.isfinite(w_a)) and np.ptp(w_b) > 0.01, "the bit speed moves"
    worst = np.max(np.abs(w_a - w_b)) / np.mean(np.abs(w_b))
    print(f"{controller}: largest bit-speed difference {worst:.2e} of the mean")
    assert worst < 1e-3
    for k in ("surface_torque", "top_drive_speed", "motor_torque"):
        assert np.max(np.abs(a[k] - b[k])) < 1e-3 * np.mean(np.abs(b[k])), k


def test_ztorque_at_least_halves_the_stick_slip_of_the_stiff_pi(torque0):
    """The shortened version of docs/rig.md's table: 30 rpm, 100 kN, 25 s, the SSI over the
    last 10 s, the FMU's own (ssi_window = 10 s) and that of the bit speed's running 1 s mean
    (the two agree on the converged mesh: no high-frequency vibration is left at the bit,
    docs/convergence.md). The FMU's SSI is also checked against the recorded bit speed's."""
    raw, mean = {}, {}
    for c in ("stiff_pi", "ztorque"):
        r = rig.run(c, rad_s(30), 25.0, 0.01, "libcosim", torque0, window=10.0)
        t, w = r["time"], r["bit_angular_velocity"]
        raw[c], mean[c] = rig.ssi(r, 10.0)
        # The FMU's index (over every internal step) is the recorded bit speed's (every 0.01 s):
        # 1.031 and 1.028 for stiff_pi, 0.0378 and 0.0378 for ztorque when this was written.
        assert raw[c] == pytest.approx(stick_slip_index(t, w, 10.0), rel=0.02), c
        # The FMU's index (every internal step) against the communication points' (0.01 s).
        assert raw[c] == pytest.approx(stick_slip_index(t, w, 10.0), rel=0.05)
    print("SSI", raw, "of the 1 s mean", mean)
    assert raw["stiff_pi"] > 0.5 and mean["stiff_pi"] > 0.5, (raw, mean)
    assert mean["ztorque"] < 0.5 * mean["stiff_pi"], mean
    assert raw["ztorque"] < 0.5 * raw["stiff_pi"], raw
