"""The rig: TopDrive.fmu turning Drillstring.fmu, one run per top-drive controller, through
libcosim (rig/OspSystemStructure.xml, the default) or fmpy.ssp (rig/rig.ssp). Prints the
stick-slip table and plots bit speed, surface torque and the stick-slip index per controller.

    .venv/bin/python python/rig.py [--rpm 30] [--stop 60] [--master libcosim|fmpy] [--out out/rig]

Build the FMUs and rig.ssp first: cargo run --release -p fmu.

The stick-slip index (SSI) is (ω_max − ω_min)/(2 ω_mean) of the bit speed over the last
`--window` seconds (20 s, the Drillstring FMU's own definition), from the samples at every
communication point. The table also gives it for the bit speed's running 1 s mean, which
leaves out the string's ~50 Hz torsional vibration at the bit (docs/rig.md) and keeps the
stick-slip (periods of 10 s and more).
"""

import argparse
import pathlib
import time

import numpy as np
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy import extract

ROOT = pathlib.Path(__file__).resolve().parents[1]
DRILLSTRING = ROOT / "Drillstring.fmu"
TOPDRIVE = ROOT / "TopDrive.fmu"
SSP = ROOT / "rig" / "rig.ssp"
OSP = ROOT / "rig" / "OspSystemStructure.xml"
CONTROLLERS = ["stiff_pi", "soft_torque", "ztorque"]
# The recorded signals and the FMU each comes from.
SIGNALS = {"bit_angular_velocity": "Drillstring", "surface_torque": "Drillstring",
           "stick_slip_index": "Drillstring", "top_drive_speed": "TopDrive", "motor_torque": "TopDrive"}


def rpm(x):
    return x * np.pi / 30.0


def vrs(fmu):
    return {v.name: v.valueReference for v in read_model_description(str(fmu)).modelVariables}


def steady_surface_torque(speed, fmu=DRILLSTRING):
    """The string's surface torque in its steady start at top-drive speed `speed` (rad/s): what
    the top drive carries at t = 0, so that the rig starts in steady drilling."""
    md = read_model_description(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="steady")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    v = vrs(fmu)
    slave.setReal([v["top_drive_speed"]], [speed])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    torque = slave.getReal([v["surface_torque"]])[0]
    slave.terminate()
    slave.freeInstance()
    return torque


def stick_slip_index(t, w, window=20.0):
    """(max − min)/(2 mean) of the bit speed w over the last `window` seconds of t."""
    m = t >= t[-1] - window + 1e-9
    return (w[m].max() - w[m].min()) / (2.0 * w[m].mean())


def running_mean(t, w, width=1.0):
    """The mean of w over the `width` seconds up to each sample (from the first full width on):
    (t, mean)."""
    n = int(round(width / (t[1] - t[0])))
    c = np.concatenate([[0.0], np.cumsum(w)])
    return t[n - 1:], (c[n:] - c[:-n]) / n


def run_fmpy(controller, speed, torque0, stop, step, ssp=SSP):
    """One rig run in fmpy.ssp from rig.ssp, its operating point set by its parameter set."""
    from fmpy.ssp import simulation as sim
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(ssp))
    params = ssd.system.parameterBindings[0].parameterValues[0]
    values = {"TopDrive.controller": controller, "TopDrive.speed_setpoint": speed,
              "TopDrive.surface_torque": torque0, "Drillstring.top_drive_speed": speed}
    for p in params.parameters:
        p.value = values.get(p.name, p.value)
    # fmpy.ssp 0.3.32 sets Real, Integer and Boolean parameters only; the controller is a String.
    set_value = sim.set_value

    def set_value_or_string(component, name, value):
        variable = component.variables[name]
        if variable.type == "String":
            component.fmu.setString([variable.valueReference], [str(value)])
        else:
            set_value(component, name, value)

    sim.set_value = set_value_or_string
    try:
        r = sim.simulate_ssp(str(ssp), stop_time=stop, step_size=step, parameter_set=params)
    finally:
        sim.set_value = set_value
    # fmpy.ssp's row at time t holds the outputs after the step from t; its loop, on a summed
    # time, may take one step more than stop/step.
    r = r[:int(round(stop / step))]
    out = {"time": r["time"] + step}
    out.update({name: np.array(r[f"{fmu}.{name}"]) for name, fmu in SIGNALS.items()})
    return out


def run_libcosim(controller, speed, torque0, stop, step, osp=OSP, fmpy_start=False):
    """One rig run in libcosim from OspSystemStructure.xml. With `fmpy_start`, the first step
    sees the inputs fmpy.ssp gives it (every connected input 0), so the two masters run the
    same computation."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_osp_config_file(str(osp))
    ds = ex.slave_index_from_instance_name("Drillstring")
    td = ex.slave_index_from_instance_name("TopDrive")
    dv, tv = vrs(DRILLSTRING), vrs(TOPDRIVE)
    ex.string_initial_value(td, tv["controller"], controller)
    ex.real_initial_value(td, tv["speed_setpoint"], speed)
    ex.real_initial_value(td, tv["surface_torque"], torque0)
    ex.real_initial_value(ds, dv["top_drive_speed"], speed)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    manipulator = CosimManipulator.create_override()
    ex.add_manipulator(manipulator)
    n = int(round(stop / step))
    rows = []
    for k in range(n):
        if fmpy_start and k == 0:
            manipulator.slave_real_values(ds, [dv["top_drive_speed"]], [0.0])
            manipulator.slave_real_values(td, [tv["surface_torque"]], [0.0])
        assert ex.step(), f"libcosim step {k} failed"
        if fmpy_start and k == 0:
            manipulator.reset_variables(ds, CosimVariableType.REAL, [dv["top_drive_speed"]])
            manipulator.reset_variables(td, CosimVariableType.REAL, [tv["surface_torque"]])
        rows.append([obs.last_real_values(ds if fmu == "Drillstring" else td,
                                          [(dv if fmu == "Drillstring" else tv)[name]])[0]
                     for name, fmu in SIGNALS.items()])
    out = {"time": step * np.arange(1, n + 1)}
    out.update(dict(zip(SIGNALS, np.array(rows).T)))
    return out


def run(controller, rpm_value, stop, step, master, torque0=None):
    speed = rpm(rpm_value)
    if torque0 is None:
        torque0 = steady_surface_torque(speed)
    if master == "fmpy":
        return run_fmpy(controller, speed, torque0, stop, step)
    return run_libcosim(controller, speed, torque0, stop, step)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rpm", type=float, default=30.0, help="top-drive speed setpoint (rpm)")
    ap.add_argument("--stop", type=float, default=60.0, help="simulated time (s)")
    ap.add_argument("--step", type=float, default=0.01, help="communication step (s)")
    ap.add_argument("--window", type=float, default=20.0, help="SSI window at the end (s)")
    ap.add_argument("--master", choices=["libcosim", "fmpy"], default="libcosim")
    ap.add_argument("--controllers", default=",".join(CONTROLLERS))
    ap.add_argument("--out", default="out/rig", help="directory for rig.csv and rig.png")
    ap.add_argument("--figure", default=None, help="also save the figure here (e.g. docs/figures/rig.png)")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    torque0 = steady_surface_torque(rpm(a.rpm))
    print(f"rig: {a.rpm:g} rpm, default WOB setpoint, {a.stop:g} s, step {a.step:g} s, {a.master}; "
          f"steady surface torque {torque0 / 1e3:.3f} kN·m", flush=True)
    runs = {}
    for c in a.controllers.split(","):
        t0 = time.time()
        runs[c] = run(c, a.rpm, a.stop, a.step, a.master, torque0)
        runs[c]["wall"] = time.time() - t0
        print(f"  {c}: {runs[c]['wall']:.0f} s wall", flush=True)
    print(f"| controller | SSI, last {a.window:g} s | SSI of the 1 s mean | bit speed min–max (rpm) | "
          "surface torque mean, min–max (kN·m) | top speed min–max (rpm) | motor torque max (kN·m) | wall (s) |")
    print("|" + "---|" * 8)
    ssi = {}
    for c, r in runs.items():
        t, w = r["time"], r["bit_angular_velocity"]
        m = t >= t[-1] - a.window + 1e-9
        ssi[c] = (stick_slip_index(t, w, a.window), stick_slip_index(*running_mean(t, w), a.window))
        ts, top = r["surface_torque"][m], r["top_drive_speed"][m] * 30 / np.pi
        print(f"| {c} | {ssi[c][0]:.3f} | {ssi[c][1]:.3f} | {w[m].min() * 30 / np.pi:.1f}–{w[m].max() * 30 / np.pi:.1f} | "
              f"{ts.mean() / 1e3:.2f}, {ts.min() / 1e3:.2f}–{ts.max() / 1e3:.2f} | {top.min():.1f}–{top.max():.1f} | "
              f"{np.abs(r['motor_torque'][m]).max() / 1e3:.2f} | {r['wall']:.0f} |")
    for c in ssi:
        if "stiff_pi" in ssi and c != "stiff_pi":
            raw, mean = (ssi[c][k] / ssi["stiff_pi"][k] for k in (0, 1))
            print(f"{c}: SSI {raw:.3f} of stiff_pi's, of the 1 s mean {mean:.3f}")
    with open(out / "rig.csv", "w") as f:
        names = ["time"] + [f"{c}.{s}" for c in runs for s in SIGNALS]
        f.write(",".join(names) + "\n")
        t = next(iter(runs.values()))["time"]
        cols = [t] + [runs[c][s] for c in runs for s in SIGNALS]
        for row in zip(*cols):
            f.write(",".join(f"{x:.9g}" for x in row) + "\n")
    plot(runs, a, out / "rig.png", a.figure)


def plot(runs, a, path, extra):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for c, r in runs.items():
        t = r["time"]
        ax[0].plot(t, r["bit_angular_velocity"] * 30 / np.pi, lw=0.8, label=c)
        ax[1].plot(t, r["surface_torque"] / 1e3, lw=0.8, label=c)
        ax[2].plot(t, r["stick_slip_index"], lw=1.0, label=c)
    ax[0].set_ylabel("bit speed (rpm)")
    ax[1].set_ylabel("surface torque (kN·m)")
    ax[2].set_ylabel("stick-slip index (20 s)")
    ax[2].set_xlabel("time (s)")
    ax[0].set_title(f"The rig at {a.rpm:g} rpm, 100 kN WOB setpoint: TopDrive controllers ({a.master})")
    for x in ax:
        x.grid(alpha=0.3)
        x.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    if extra:
        fig.savefig(extra, dpi=110)
    print(f"wrote {path}" + (f" and {extra}" if extra else ""))


if __name__ == "__main__":
    main()
