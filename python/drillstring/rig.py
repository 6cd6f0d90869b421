"""The rig (`drillstring rig`): TopDrive.fmu turning Drillstring.fmu, one run per top-drive
controller, through libcosim (rig/OspSystemStructure.xml, the default), fmpy.ssp or Ecos (both
rig/rig.ssp). Prints the stick-slip table and plots bit speed, surface torque and the stick-slip
index per controller.

Build the FMUs and rig.ssp first: cargo run --release -p fmu.

The stick-slip index (SSI) is the Drillstring FMU's own output at the end of the run, over its
last ssi_window (set to --window, 20 s by default). The table also gives the SSI of the bit
speed's running 1 s mean, which leaves out any torsional vibration at the bit faster than 1 Hz
(docs/rig.md) and keeps the stick-slip (periods of 10 s and more).
"""

import pathlib
import time
from xml.etree import ElementTree

import numpy as np
from tqdm import tqdm

from . import plots, tables
from .fmu import Model
from .signal import KN, RPM, running_mean, stick_slip_index

ROOT = pathlib.Path(__file__).resolve().parents[2]
DRILLSTRING = ROOT / "Drillstring.fmu"
TOPDRIVE = ROOT / "TopDrive.fmu"
SSP = ROOT / "rig" / "rig.ssp"
OSP = ROOT / "rig" / "OspSystemStructure.xml"
CONTROLLERS = ["stiff_pi", "soft_torque", "ztorque"]
# The recorded signals and the FMU each comes from.
SIGNALS = {
    "bit_angular_velocity": "Drillstring",
    "surface_torque": "Drillstring",
    "stick_slip_index": "Drillstring",
    "top_drive_speed": "TopDrive",
    "motor_torque": "TopDrive",
}
# The rig's connections, (component, output, component, input), for run_reference.
CONNECTIONS = [
    ("TopDrive", "top_drive_speed", "Drillstring", "top_drive_speed"),
    ("Drillstring", "surface_torque", "TopDrive", "surface_torque"),
]


def steady_surface_torque(speed, fmu=DRILLSTRING, wob=None, extra=None):
    """The string's surface torque in its steady start at top-drive speed `speed` (rad/s) and
    WOB setpoint `wob` (N; None: the FMU's), any other start values in `extra`: what the top
    drive carries at t = 0, so that the rig starts in steady drilling."""
    model = Model(fmu)
    inst = model.instance("steady")
    try:
        values = {"top_drive_speed": speed, **({} if wob is None else {"wob_setpoint": wob})}
        inst.start({**values, **(extra or {})})
        return inst.get("surface_torque")[0]
    finally:
        inst.free()
        model.close()


def steps(stop, step, label):
    """The step indices of a run, with a progress bar when `label` is given."""
    n = round(stop / step)
    return tqdm(range(n), desc=label, unit="step", leave=False) if label else range(n)


def point(controller, speed, torque0, wob=None):
    """An operating point as the runners take it: {"Component.variable": value}; `wob`: the
    Drillstring FMU's wob_setpoint (N), if not its default."""
    values = {
        "TopDrive.controller": controller,
        "TopDrive.speed_setpoint": speed,
        "TopDrive.surface_torque": torque0,
        "Drillstring.top_drive_speed": speed,
    }
    if wob is not None:
        values["Drillstring.wob_setpoint"] = wob
    return values


def operating_point(ssp=SSP):
    """rig.ssp's operating point as its Components bind it: the parameter set's name and the
    values, as point() gives them."""
    from fmpy.ssp.ssd import read_ssd

    names, values = set(), {}
    for c in read_ssd(str(ssp)).system.elements:
        for s in (s for b in c.parameterBindings for s in b.parameterValues):
            names.add(s.name)
            values.update(
                {
                    f"{c.name}.{p.name}": float(p.value) if p.type == "Real" else p.value
                    for p in s.parameters
                }
            )
    (name,) = names
    return name, values


def table(rows, step, signals=SIGNALS):
    """The recorded signals of the steps' end points: rows of `signals`' values, one per step."""
    out = {"time": step * np.arange(1, len(rows) + 1)}
    out.update(dict(zip(signals, np.array(rows).T)))
    return out


def run_fmpy(stop, step, values=None, ssp=SSP, label=None, signals=SIGNALS):
    """One rig run in fmpy.ssp from `ssp` (rig.ssp): its operating point, any of it replaced by
    `values` (as point() gives them), recording `signals`."""
    from fmpy.ssp import simulation as sim
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    # fmpy.ssp 0.3.32 applies only the parameter set its caller passes, by dotted names, and none
    # of a Component's bindings; the set is built from those.
    name, bound = operating_point(ssp)
    values = {**bound, **(values or {})}
    params = ParameterSet(
        name=name, parameters=[Parameter(name=k, value=v) for k, v in values.items()]
    )
    # It sets Real, Integer and Boolean parameters only; the controller is a String.
    set_value, instantiate = sim.set_value, sim.instantiate_fmu

    def set_value_or_string(component, name, value):
        variable = component.variables[name]
        if variable.type == "String":
            component.fmu.setString([variable.valueReference], [str(value)])
        else:
            set_value(component, name, value)

    # It starts every connector at 0 and reads no start value for one, so its first step would
    # hold the string's top still and unload the drive (the 20 s bit-speed mean 12 % off). Before
    # the first step each connected input takes its partner's output after initialization
    # instead: what libcosim and Ecos pass during initialization.
    components, connections = {}, read_ssd(str(ssp)).system.connections
    do_step = sim.do_step

    def instantiate_kept(component, *args, **kwargs):
        instantiate(component, *args, **kwargs)
        components[component.name] = component

    def do_step_fed(component, time, step_size):
        if components:
            feed_inputs(components, connections, sim.get_value)
            components.clear()
        do_step(component, time, step_size)

    sim.set_value, sim.instantiate_fmu, sim.do_step = (
        set_value_or_string,
        instantiate_kept,
        do_step_fed,
    )
    try:
        r = sim.simulate_ssp(str(ssp), stop_time=stop, step_size=step, parameter_set=params)
    finally:
        sim.set_value, sim.instantiate_fmu, sim.do_step = set_value, instantiate, do_step
    # fmpy.ssp's row at time t holds the outputs after the step from t; its loop, on a summed
    # time, may take one step more than stop/step.
    r = r[: round(stop / step)]
    return table(np.array([r[f"{fmu}.{name}"] for name, fmu in signals.items()]).T, step, signals)


def feed_inputs(components, connections, get_value):
    """Each connection's input connector set to its output's value now (fmpy.ssp's components
    and connections, by element and connector name)."""
    for c in connections:
        end = components[c.endElement]
        (connector,) = (k for k in end.connectors if k.name == c.endConnector)
        connector.value = get_value(components[c.startElement], c.startConnector)


def osp_base_step(config):
    """The BaseStepSize (s) of an OspSystemStructure.xml: the step libcosim takes from it."""
    root = ElementTree.parse(config).getroot()
    found = [e.text for e in root.iter() if e.tag.rsplit("}", 1)[-1] == "BaseStepSize"]
    return float(found[0])


def run_libcosim(stop, step, values=None, config=OSP, label=None):
    """One rig run in libcosim from `config`, OspSystemStructure.xml or rig.ssp: its operating
    point, any of it replaced by `values` (as point() gives them). libcosim takes the step from
    an OspSystemStructure.xml's BaseStepSize (0.01 s), not from its caller: for another `step`
    the rig is loaded from rig.ssp, whose step is given here (until 2026-12-24 such a run took
    the file's steps and its rows were labelled with `step`'s times)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    config = pathlib.Path(config)
    if config.suffix != ".ssp" and abs(osp_base_step(config) - step) > 1e-9 * step:
        config = SSP
    if config.suffix == ".ssp":
        # libcosimpy takes this step in integer nanoseconds (0.01 would be 0, and fail).
        ex = CosimExecution.from_ssp_file(str(config), round(step * 1e9))
    else:
        ex = CosimExecution.from_osp_config_file(str(config))
    index = {c: ex.slave_index_from_instance_name(c) for c in ("Drillstring", "TopDrive")}
    vr = {
        c: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for c, i in index.items()
    }
    for key, x in (values or {}).items():
        c, name = key.split(".")
        set_initial = ex.string_initial_value if isinstance(x, str) else ex.real_initial_value
        set_initial(index[c], vr[c][name], x)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    for k in steps(stop, step, label):
        assert ex.step(), f"libcosim step {k} failed"
        rows.append(
            [obs.last_real_values(index[fmu], [vr[fmu][name]])[0] for name, fmu in SIGNALS.items()]
        )
    # The rows are labelled k * step: the execution must have taken exactly those steps.
    end = ex.status().current_time * 1e-9
    if abs(end - len(rows) * step) > 1e-6:
        raise RuntimeError(f"libcosim ran to {end:g} s, not {len(rows) * step:g} s")
    return table(rows, step)


def run_ecos(stop, step, values=None, ssp=SSP, label=None):
    """One rig run in Ecos (ecospy) from rig.ssp: its operating point, any of it replaced by
    `values` (as point() gives them)."""
    from ecospy import EcosSimulation

    pset, bound = operating_point(ssp)
    rows = []
    with EcosSimulation(ssp_path=str(ssp), step_size=step) as sim:
        if values:
            # Ecos applies a parameter set at initialization, over any value set before it: the
            # whole point is set here instead.
            for key, x in {**bound, **values}.items():
                (sim.set_string if isinstance(x, str) else sim.set_real)(key.replace(".", "::"), x)
            sim.init()
        else:
            # Without the set's name Ecos applies none of the bindings: the FMUs' defaults, 60 rpm.
            sim.init(parameter_set=pset)
        for _ in steps(stop, step, label):
            sim.step()
            rows.append([sim.get_real(f"{fmu}::{name}") for name, fmu in SIGNALS.items()])
        sim.terminate()
    return table(rows, step)


def run_reference(
    values,
    stop,
    step,
    label=None,
    fmus=None,
    connections=CONNECTIONS,
    signals=SIGNALS,
    schedule=None,
):
    """One rig run in this module's own master loop, from `values` (as point() gives them) and
    no system file: each FMU started at its values, its connected inputs at the outputs of the
    FMUs started before it, then every step every FMU steps from t with
    the inputs their partners' outputs had at t (libcosim's and Ecos' fixed-step scheme).
    `schedule(t)`, if given, sets {"Component.input": value} before the step from t."""
    fmus = fmus or {"TopDrive": TOPDRIVE, "Drillstring": DRILLSTRING}
    models = {c: Model(path) for c, path in fmus.items()}
    slaves = {c: m.instance(c) for c, m in models.items()}

    def get(c, name):
        return slaves[c].get(name)[0]

    try:
        # In order, each FMU's connected inputs start at the outputs of those started before it:
        # what libcosim and Ecos pass during initialization.
        for i, (c, s) in enumerate(slaves.items()):
            before = list(slaves)[:i]
            fed = {y: get(a, x) for a, x, b, y in connections if b == c and a in before}
            own = {k.split(".")[1]: x for k, x in values.items() if k.split(".")[0] == c}
            s.start({**own, **fed})

        rows = []
        for k in steps(stop, step, label):
            inputs = [(b, y, get(a, x)) for a, x, b, y in connections]
            for b, y, x in inputs:
                slaves[b].set({y: x})
            for key, x in (schedule(k * step) if schedule else {}).items():
                c, name = key.split(".")
                slaves[c].set({name: x})
            for s in slaves.values():
                s.step(k * step, step)
            rows.append([get(fmu, name) for name, fmu in signals.items()])
    finally:
        for c, s in slaves.items():
            s.free()
            models[c].close()
    return table(rows, step, signals)


MASTERS = {"libcosim": run_libcosim, "fmpy": run_fmpy, "ecos": run_ecos}


def run(controller, speed, stop, step, master, torque0=None, window=None, label=None, wob=None):
    """One controller's run at top-drive speed `speed` (rad/s) and WOB setpoint `wob` (N; None:
    the FMU's); `window`: the FMU's ssi_window (s), if not its default."""
    if torque0 is None:
        torque0 = steady_surface_torque(speed, wob=wob)
    values = point(controller, speed, torque0, wob)
    if window is not None:
        values["Drillstring.ssi_window"] = window
    return MASTERS[master](stop, step, values, label=label)


def ssi(r, window):
    """(the FMU's SSI at the end, the SSI of the bit speed's running 1 s mean), both over the
    last `window` s; NaN when the run is too short for its window to be full."""
    t, w = r["time"], r["bit_angular_velocity"]
    fmu_ssi = tables.ssi_at(r["stick_slip_index"][-1], t[-1], window)
    return fmu_ssi, stick_slip_index(*running_mean(t, w), window)


def main(a, model):
    if a.mud:
        from . import mud

        return mud.main(a)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    speed, wob = a.top_drive_speed, a.wob_setpoint
    wob_used = float(model.variables["wob_setpoint"].start) if wob is None else wob
    torque0 = steady_surface_torque(speed, a.fmu, wob)
    print(
        f"rig: {speed * RPM:g} rpm, WOB setpoint {wob_used * KN:g} kN, {a.horizon:g} s, step "
        f"{a.step:g} s, {a.master}; steady surface torque {torque0 * KN:.3f} kN·m",
        flush=True,
    )
    runs = {}
    for c in a.controllers:
        t0 = time.time()
        r = run(c, speed, a.horizon, a.step, a.master, torque0, a.window, label=c, wob=wob)
        runs[c] = tables.honest(r, a.window)
        runs[c]["wall"] = time.time() - t0
        print(f"  {c}: {runs[c]['wall']:.0f} s wall", flush=True)
        path = save(out / "rig", runs, model, a.window, a.format)  # each controller as it ends
    print(
        f"| controller | SSI, last {a.window:g} s | SSI of the 1 s mean | bit speed min–max "
        "(rpm) | surface torque mean, min–max (kN·m) | top speed min–max (rpm) | motor torque "
        "max (kN·m) | wall (s) |"
    )
    print("|" + "---|" * 8)
    ssis = {}
    for c, r in runs.items():
        t, w = r["time"], r["bit_angular_velocity"] * RPM
        m = t >= t[-1] - a.window + 1e-9
        ssis[c] = ssi(r, a.window)
        ts, top = r["surface_torque"][m] * KN, r["top_drive_speed"][m] * RPM
        print(
            f"| {c} | {ssis[c][0]:.3f} | {ssis[c][1]:.3f} | {w[m].min():.1f}–{w[m].max():.1f} | "
            f"{ts.mean():.2f}, {ts.min():.2f}–{ts.max():.2f} | {top.min():.1f}–{top.max():.1f} | "
            f"{np.abs(r['motor_torque'][m]).max() * KN:.2f} | {r['wall']:.0f} |"
        )
    for c in ssis:
        if "stiff_pi" in ssis and c != "stiff_pi":
            raw, mean = (ssis[c][k] / ssis["stiff_pi"][k] for k in (0, 1))
            print(f"{c}: SSI {raw:.3f} of stiff_pi's, of the 1 s mean {mean:.3f}")
    title = (
        f"The rig at {speed * RPM:g} rpm, {wob_used * KN:g} kN WOB setpoint, {a.horizon:g} s: "
        f"TopDrive controllers ({a.master}; {plots.scenario_label({})})"
    )
    plot(runs, a.window, title, out / "rig.png", a.figure)
    print(f"wrote {path}")
    return 0


def save(stem, runs, model, window, fmt):
    """The runs' signals side by side, CONTROLLER.SIGNAL, with their units."""
    topdrive = Model(TOPDRIVE)
    units = {
        "time": "s",
        **tables.output_units(topdrive, [s for s, c in SIGNALS.items() if c == "TopDrive"]),
        **tables.output_units(model, [s for s, c in SIGNALS.items() if c == "Drillstring"]),
    }
    columns = {"time": next(iter(runs.values()))["time"]}
    columns.update({f"{c}.{s}": runs[c][s] for c in runs for s in SIGNALS})
    return tables.write(
        stem,
        columns,
        {k: units[k.rpartition(".")[2]] for k in columns},
        {f"{c}.{tables.SSI}": tables.ssi_note(window) for c in runs},
        fmt,
    )


def plot(runs, window, title, path, extra):
    """Bit speed, surface torque and SSI per controller; one legend beside the panels."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for c, r in runs.items():
        t = r["time"]
        ax[0].plot(t, r["bit_angular_velocity"] * RPM, lw=0.8, label=c)
        ax[1].plot(t, r["surface_torque"] * KN, lw=0.8, label=c)
        ax[2].plot(t, r["stick_slip_index"], lw=1.0, label=c)
    every = lambda k: np.concatenate([r[k] for r in runs.values()])  # noqa: E731
    plots.set_limits(ax[0], every("bit_angular_velocity") * RPM, "rpm")
    plots.set_limits(ax[1], every("surface_torque") * KN, "kN·m")
    ax[2].set_ylim(*plots.ssi_limits(every("stick_slip_index")))
    ax[2].axvspan(
        0.0, min(tables.ssi_full_at(window), t[-1]), color="0.85", label="window filling: NaN"
    )
    ax[2].axhline(1.0, color="k", lw=0.8, ls=":", label="stick-slip boundary")
    ax[0].set_ylabel("bit speed (rpm)")
    ax[1].set_ylabel("surface torque (kN·m)")
    ax[2].set_ylabel(f"stick-slip index ({window:g} s)")
    ax[2].set_xlabel("time (s)")
    ax[0].set_title(title, fontsize=10)
    for x in ax:
        x.grid(alpha=0.3)
    plots.legend_outside(ax[0], fontsize=8)
    plots.legend_outside(ax[2], fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    if extra:
        fig.savefig(extra, dpi=110)
    plt.close(fig)
    print(f"wrote {path}" + (f" and {extra}" if extra else ""))
