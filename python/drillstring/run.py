"""One run of Drillstring.fmu (`drillstring run`): the default scenario (the paper's well) unless
--start says otherwise; writes OUT/default.csv (every output at every communication point) and
plots."""

import pathlib
import time

import matplotlib.pyplot as plt
from fmpy.fmi1 import FMICallException
from tqdm import tqdm

from . import plots, tables
from .fmu import Failed
from .signal import KN, M_PER_H, MM, RPM

# name of the plot, output, scale, unit
SIGNALS = [
    ("weight_on_bit", "weight_on_bit", KN, "kN"),
    ("rop", "rop", M_PER_H, "m/h"),
    ("stick_slip_index", "stick_slip_index", 1.0, "1"),
    ("bit_speed", "bit_angular_velocity", RPM, "rpm"),
    ("bit_axial_velocity", "bit_axial_velocity", MM, "mm/s"),
    ("surface_torque", "surface_torque", KN, "kN·m"),
    ("torque_on_bit", "torque_on_bit", KN, "kN·m"),
]


def draw_ssi(ax, t, ssi, window):
    """The stick-slip index where it is defined, the time its window fills shaded and said."""
    ax.plot(t, ssi)
    full = tables.ssi_full_at(window)
    ax.axvspan(t[0], min(full, t[-1]), color="0.85", label=f"{window:g} s window filling: NaN")
    ax.axhline(1.0, color="k", lw=0.8, ls=":", label="stick-slip boundary")
    ax.set_ylim(*plots.ssi_limits(ssi))


def plot(r, out, setpoint, window, title):
    """OUT/default.png (six panels) and one PNG per signal; `r` with the SSI made honest."""
    t = r["time"]
    fig, ax = plt.subplots(6, 1, figsize=(10, 15), sharex=True)
    ax[0].plot(t, r["weight_on_bit"] * KN, label="weight on bit")
    ax[0].axhline(setpoint["wob_setpoint"] * KN, color="k", lw=0.8, ls="--", label="setpoint")
    plots.set_limits(ax[0], r["weight_on_bit"] * KN, "kN")
    ax[0].set_ylabel("WOB (kN)")
    ax[1].plot(t, r["rop"] * M_PER_H, label="ROP (last revolution)")
    ax[1].plot(t, r["feed_velocity"] * M_PER_H, lw=0.8, label="block feed")
    plots.set_limits(ax[1], r["rop"] * M_PER_H, "m/h")
    ax[1].set_ylabel("ROP (m/h)")
    ax[2].plot(t, r["bit_angular_velocity"] * RPM, label="bit")
    ax[2].axhline(setpoint["top_drive_speed"] * RPM, color="k", lw=0.8, ls="--", label="top drive")
    plots.set_limits(ax[2], r["bit_angular_velocity"] * RPM, "rpm")
    ax[2].set_ylabel("speed (rpm)")
    draw_ssi(ax[3], t, r["stick_slip_index"], window)
    ax[3].set_ylabel("stick-slip index")
    ax[4].plot(t, r["bit_axial_velocity"] * MM)
    plots.set_limits(ax[4], r["bit_axial_velocity"] * MM, "mm/s")
    ax[4].set_ylabel("bit axial velocity (mm/s)")
    ax[5].plot(t, r["surface_torque"] * KN, label="surface torque")
    ax[5].plot(t, r["torque_on_bit"] * KN, label="torque on bit")
    plots.set_limits(ax[5], [*(r["surface_torque"] * KN), *(r["torque_on_bit"] * KN)], "kN·m")
    ax[5].set_ylabel("torque (kN·m)")
    ax[5].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
        plots.legend_outside(a, fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out / "default.png", dpi=120)
    plt.close(fig)
    for name, col, scale, unit in SIGNALS:
        f, a = plt.subplots(figsize=(9, 3.4))
        label = name.replace("_", " ")
        if col == tables.SSI:
            draw_ssi(a, t, r[col], window)
            plots.legend_outside(a, fontsize=8)
        else:
            a.plot(t, r[col] * scale)
            plots.set_limits(a, r[col] * scale, unit)
        a.set_title(f"{label}: {title}", fontsize=9)
        a.set_xlabel("time (s)")
        a.set_ylabel(f"{label} ({unit})")
        a.grid(True, alpha=0.3)
        f.tight_layout()
        f.savefig(out / f"{name}.png", dpi=110)
        plt.close(f)


def main(args, model):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.time()
    start = args.start
    window = tables.window_of(model, start)
    # The setpoints drawn as reference lines: the ones given, else the FMU's start values.
    setpoint = {
        n: float(start.get(n, model.variables[n].start))
        for n in ("wob_setpoint", "top_drive_speed")
    }
    print(
        f"simulating {args.fmu} for {args.horizon:g} s: WOB setpoint "
        f"{setpoint['wob_setpoint'] * KN:g} kN, {setpoint['top_drive_speed'] * RPM:g} rpm"
    )
    stem = out / "default"
    inst = model.instance("run")
    bar = tqdm(total=round(args.horizon / args.interval), unit="step")
    try:
        inst.start(start)
        r = inst.record(
            model.outputs(), args.horizon, args.interval, each=lambda k, n: bar.update(1)
        )
    except KeyboardInterrupt:
        if inst.partial is not None:
            tables.save_run(model, stem, inst.partial, window, args.format)  # what was simulated
        raise
    except FMICallException as e:
        raise Failed(" | ".join([str(e)] + inst.errors()[-2:])) from None
    finally:
        bar.close()
        inst.close()
    path = tables.save_run(model, stem, r, window, args.format)
    title = plots.title("Drillstring FMU", start, args.horizon)
    plot(tables.honest(r, window), out, setpoint, window, title)
    print(
        f"wrote {path}, {out / 'default.png'} and per-signal plots in {out}/ "
        f"({time.time() - started:.1f} s wall)"
    )
    return 0
