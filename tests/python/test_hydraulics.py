"""Hydraulics.fmu in fmpy: a pump start from rest to 2000 L/min settles at the steady standpipe
pressure computed here by hand (the sum of the choke, friction and nozzle drops over the
geometry of hydraulics/tests/data/vertical.json), and on the embedded default scenario at the
FMU's own steady start, every output finite on the way."""

import json
import math

import pytest

from conftest import ROOT
from drillstring import fmu as helper

VERTICAL = ROOT / "hydraulics" / "tests" / "data" / "vertical.json"
RATED = 2000 / 60_000  # m³/s
OUTPUTS = [
    "standpipe_pressure",
    "bottomhole_pressure",
    "ecd",
    "bit_flow_rate",
    "flow_out",
    "bit_pressure_drop",
    "choke_pressure",
]


@pytest.fixture(scope="module")
def model(hydraulics_path):
    m = helper.Model(hydraulics_path)
    yield m
    m.close()


def defaults(model):
    return {n: float(v.start) for n, v in model.variables.items() if v.type == "Real" and v.start}


def fanning(rho, mu, f, k, q, length, outer, inner):
    """2 f ρ v² L / D_h with f = max(k/Re, f_turbulent)."""
    area = math.pi / 4 * (outer**2 - inner**2)
    v, dh = q / area, outer - inner
    friction = max(k * mu / (rho * v * dh), f)
    return 2 * friction * rho * v * v * length / dh


def steady_standpipe_by_hand(p, q):
    """The vertical well's string bore and annulus (the bit a point), each stretch by hand."""
    sc = json.loads(VERTICAL.read_text())
    pipe, collar, _bit = sc["string"]
    casing, open_hole = sc["hole"]
    rho, mu = p["mud_density"], p["mud_viscosity"]
    bore = [(pipe["length"], pipe["id"], 0.0), (collar["length"], collar["id"], 0.0)]
    annulus = [
        (casing["bottom"], casing["diameter"], pipe["od"]),
        (pipe["length"] - casing["bottom"], open_hole["diameter"], pipe["od"]),
        (collar["length"], open_hole["diameter"], collar["od"]),
    ]
    string = sum(fanning(rho, mu, p["string_friction_factor"], 16, q, *s) for s in bore)
    ann = sum(fanning(rho, mu, p["annulus_friction_factor"], 24, q, *s) for s in annulus)
    bit = rho * q * q / (2 * (0.95 * p["bit_nozzle_area"]) ** 2)
    choke = rho / 2 * (q / p["choke_constant"]) ** 2
    return choke + string + ann + bit


def pump_start(model, values, horizon, dt):
    """A run started at rest, the pumps brought to 2000 L/min at once: the recorded outputs."""
    run = model.instance(name="mud")
    try:
        run.start(values)
        run.set({"pump_flow_rate": RATED})
        return run.record(OUTPUTS, horizon, dt)
    finally:
        run.free()


def test_pump_start_settles_at_the_hand_computed_standpipe_pressure(model):
    # The slow time constant here is C_d R ≈ 7 s: 200 s is 28 of them.
    rows = pump_start(model, {"config_file": str(VERTICAL)}, 200.0, 0.5)
    for name in OUTPUTS:
        assert all(math.isfinite(x) for x in rows[name]), name
    want = steady_standpipe_by_hand(defaults(model), RATED)
    got = rows["standpipe_pressure"][-1]
    print(f"standpipe after 200 s: {got / 1e6:.6f} MPa, by hand {want / 1e6:.6f} MPa")
    assert got == pytest.approx(want, rel=1e-6)
    assert rows["bit_flow_rate"][-1] == pytest.approx(RATED, rel=1e-6)
    assert rows["flow_out"][-1] == pytest.approx(RATED, rel=1e-6)
    # The pressure rises from rest without overshoot worth the name.
    assert rows["standpipe_pressure"][0] == 0.0
    assert max(rows["standpipe_pressure"]) < want * 1.01


def test_default_scenario_pump_start_reaches_its_steady_start(model):
    # The paper's 6.3 km string: C_d R ≈ 100 s; 1 s communication steps for 1000 s.
    rows = pump_start(model, {}, 1000.0, 1.0)
    for name in OUTPUTS:
        assert all(math.isfinite(x) for x in rows[name]), name
    steady = model.instance(name="steady")
    try:
        steady.start({"pump_flow_rate": RATED})
        want = dict(zip(OUTPUTS, steady.get(*OUTPUTS)))
    finally:
        steady.free()
    print(
        f"standpipe after 1000 s: {rows['standpipe_pressure'][-1] / 1e6:.4f} MPa, steady start "
        f"{want['standpipe_pressure'] / 1e6:.4f} MPa, ECD {want['ecd']:.1f} kg/m³"
    )
    assert rows["standpipe_pressure"][-1] == pytest.approx(want["standpipe_pressure"], rel=1e-3)
    assert rows["ecd"][-1] == pytest.approx(want["ecd"], rel=1e-4)
    # At rest the ECD is the mud's density.
    assert rows["ecd"][0] == pytest.approx(defaults(model)["mud_density"], rel=1e-12)
