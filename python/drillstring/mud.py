"""`drillstring rig --mud`: the rig with mud (docs/hydraulics.md, "The mud rig"). TopDrive.fmu
turns the motor well's string, and Hydraulics.fmu pumps the mud through it: its bit flow turns
the mud motor, and the motor's differential pressure adds to the standpipe pressure. The run
stages the pumps up from half the motor's rated flow to all of it while drilling, then steps the
WOB setpoint up, and plots standpipe pressure, ECD, the motor's Δp and the bit speed.

rig/rig_mud.ssp holds the operating point and the connections. This module runs them in the
rig module's own master loop, because an SSP cannot change an input over time.
"""

import json
import pathlib
import time

import matplotlib.pyplot as plt
import numpy as np

from . import rig, tables
from .errors import BadInput
from .fmu import Model
from .signal import KN, RPM

MUD_SSP = rig.ROOT / "rig" / "rig_mud.ssp"
HYDRAULICS = rig.ROOT / "Hydraulics.fmu"
FMUS = {"TopDrive": rig.TOPDRIVE, "Drillstring": rig.DRILLSTRING, "Hydraulics": HYDRAULICS}
# The recorded signals and the FMU each comes from.
SIGNALS = {
    "standpipe_pressure": "Hydraulics",
    "bottomhole_pressure": "Hydraulics",
    "ecd": "Hydraulics",
    "bit_flow_rate": "Hydraulics",
    "motor_differential_pressure": "Drillstring",
    "motor_speed": "Drillstring",
    "bit_angular_velocity": "Drillstring",
    "weight_on_bit": "Drillstring",
    "surface_torque": "Drillstring",
    "top_drive_speed": "TopDrive",
}
LPM = 60_000.0  # (L/min) per (m³/s)
MPA = 1e-6


def connections(ssp=MUD_SSP):
    """The SSP's connections as the master loop takes them, (component, output, component,
    input)."""
    from fmpy.ssp.ssd import read_ssd

    return [
        (c.startElement, c.startConnector, c.endElement, c.endConnector)
        for c in read_ssd(str(ssp)).system.connections
    ]


def run(values, stop, step, schedule=None, label=None):
    """One run of the mud rig from its operating point, any of it replaced by `values`
    ({"Component.variable": value}), with `schedule(t)` setting inputs over time."""
    _, point = rig.operating_point(MUD_SSP)
    return rig.run_reference(
        {**point, **values},
        stop,
        step,
        label=label,
        fmus=FMUS,
        connections=connections(),
        signals=SIGNALS,
        schedule=schedule,
    )


def staged(low, high, ramp, wob_step):
    """The pumps from `low` to `high` (m³/s) over `ramp` = (start, end) (s), the WOB setpoint to
    `wob_step` = (time, N) after it."""
    (t0, t1), (tw, wob) = ramp, wob_step

    def schedule(t):
        flow = low + (high - low) * min(max((t - t0) / (t1 - t0), 0.0), 1.0)
        out = {"Hydraulics.pump_flow_rate": flow}
        if t >= tw:
            out["Drillstring.wob_setpoint"] = wob
        return out

    return schedule


def rated_flow(scenario):
    """The motor's rated flow (m³/s) in a scenario file (a path, or a name in the resources)."""
    path = pathlib.Path(scenario)
    if not path.exists():
        path = rig.ROOT / "resources" / scenario
    if not path.exists():
        raise BadInput(f"--mud {scenario}: no such file (here or in resources/)")
    sections = json.loads(path.read_text())["string"]
    motors = [s["motor"] for s in sections[-2:] if "motor" in s]
    if not motors:
        raise BadInput(f"{scenario}: no mud motor above the bit (string[i].motor)")
    return motors[0]["rated_flow"]


def steady_point(values):
    """The start values that make the rig start steady at `values`: the drive's torque and the
    circuit's motor pressure and ROP at the string's steady start."""
    own = {k.split(".")[1]: v for k, v in values.items() if k.startswith("Drillstring.")}
    model = Model(rig.DRILLSTRING)
    inst = model.instance("steady")
    try:
        inst.start(own)
        torque, dp, rop = inst.get("surface_torque", "motor_differential_pressure", "rop")
    finally:
        inst.free()
        model.close()
    return {
        "TopDrive.surface_torque": torque,
        "Hydraulics.motor_differential_pressure": dp,
        "Hydraulics.rop": rop,
    }


def main(a):
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    high = rated_flow(a.mud)
    low, wob = high / 2, 70e3
    stop = max(a.horizon, 30.0)
    ramp, wob_at = (5.0, 15.0), stop * 4 / 9
    print(
        f"mud rig, {a.mud}: pumps staged {low * LPM:.0f} → {high * LPM:.0f} L/min over "
        f"{ramp[0]:g}–{ramp[1]:g} s, WOB setpoint 100 → {wob * KN:g} kN at {wob_at:g} s, "
        f"{stop:g} s, step {a.step:g} s (the rig's 60 rpm; --rpm is not used)",
        flush=True,
    )
    t0 = time.time()
    # The string and the circuit start steady together at the low flow.
    start = {
        "Drillstring.config_file": a.mud,
        "Hydraulics.config_file": a.mud,
        "Hydraulics.pump_flow_rate": low,
        "Drillstring.flow_rate": low,
    }
    _, point = rig.operating_point(MUD_SSP)
    start.update(steady_point({**point, **start}))
    r = run(start, stop, a.step, staged(low, high, ramp, (wob_at, wob)), label="mud rig")
    print(f"  {time.time() - t0:.0f} s wall", flush=True)
    for t in (ramp[0], ramp[1], wob_at, stop):
        k = min(np.searchsorted(r["time"], t - 1e-9), len(r["time"]) - 1)
        print(
            f"  t {r['time'][k]:6.1f} s: flow {r['bit_flow_rate'][k] * LPM:6.0f} L/min, standpipe "
            f"{r['standpipe_pressure'][k] * MPA:6.2f} MPa, ECD {r['ecd'][k]:7.1f} kg/m³, motor "
            f"Δp {r['motor_differential_pressure'][k] * MPA:5.2f} MPa, bit "
            f"{r['bit_angular_velocity'][k] * RPM:5.1f} rpm, WOB {r['weight_on_bit'][k] * KN:5.1f} kN"
        )
    path = tables.write(out / "mud_rig", r, units(), fmt=a.format)
    plot(r, out / "mud_rig.png", a.figure, (ramp, wob_at, wob), pathlib.Path(a.mud).name)
    print(f"wrote {path}, {out / 'mud_rig.png'}")
    return 0


def units():
    """Each recorded signal's unit, from its FMU's model description."""
    out = {"time": "s"}
    for component, path in FMUS.items():
        model = Model(path)
        try:
            names = [n for n, c in SIGNALS.items() if c == component]
            out.update(tables.output_units(model, names))
        finally:
            model.close()
    return out


def plot(r, path, extra, events, scenario):
    """Standpipe pressure, ECD, motor Δp, bit speed and WOB over the run."""
    (t0, t1), tw, wob = events
    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    t = r["time"]
    panels = [
        (r["standpipe_pressure"] * MPA, "standpipe pressure (MPa)"),
        (r["ecd"], "ECD (kg/m³)"),
        (r["motor_differential_pressure"] * MPA, "motor Δp (MPa)"),
        (r["bit_angular_velocity"] * RPM, "bit speed (rpm)"),
        (r["weight_on_bit"] * KN, "WOB (kN)"),
    ]
    for ax, (y, label) in zip(axes, panels):
        ax.plot(t, y, lw=0.8)
        ax.set_ylabel(label)
        ax.axvspan(t0, t1, color="0.9", lw=0)
        ax.axvline(tw, color="0.5", ls=":", lw=0.8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(
        f"The mud rig ({scenario}, 60 rpm): pumps staged up (grey), WOB setpoint to "
        f"{wob * KN:g} kN (dotted)"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    if extra:
        fig.savefig(extra, dpi=120)
    plt.close(fig)
