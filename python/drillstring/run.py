"""One run of Drillstring.fmu (`drillstring run`): the default scenario (the paper's well) unless
--start says otherwise; writes OUT/default.csv (every output at every communication point) and
plots."""

import pathlib
import time

import matplotlib.pyplot as plt
from fmpy.fmi1 import FMICallException
from tqdm import tqdm

from .fmu import Failed, write_csv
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


def plot(r, out, wob_setpoint, speed):
    t = r["time"]
    fig, ax = plt.subplots(6, 1, figsize=(9, 15), sharex=True)
    ax[0].plot(t, r["weight_on_bit"] * KN, label="weight on bit")
    ax[0].axhline(wob_setpoint * KN, color="k", lw=0.8, ls="--", label="setpoint")
    ax[0].set_ylabel("WOB (kN)")
    ax[1].plot(t, r["rop"] * M_PER_H, label="ROP (last revolution)")
    ax[1].plot(t, r["feed_velocity"] * M_PER_H, lw=0.8, label="block feed")
    ax[1].set_ylabel("ROP (m/h)")
    ax[2].plot(t, r["bit_angular_velocity"] * RPM, label="bit")
    ax[2].axhline(speed * RPM, color="k", lw=0.8, ls="--", label="top drive")
    ax[2].set_ylabel("speed (rpm)")
    ax[3].plot(t, r["stick_slip_index"])
    ax[3].set_ylabel("stick-slip index")
    ax[4].plot(t, r["bit_axial_velocity"] * MM)
    ax[4].set_ylabel("bit axial velocity (mm/s)")
    ax[5].plot(t, r["surface_torque"] * KN, label="surface torque")
    ax[5].plot(t, r["torque_on_bit"] * KN, label="torque on bit")
    ax[5].set_ylabel("torque (kN·m)")
    ax[5].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
        if a.get_legend_handles_labels()[0]:
            a.legend(loc="upper right")
    fig.suptitle(
        "Drillstring FMU (the default scenario: Li et al. 2026 well, Case I, formation "
        "law, autodriller, unless set otherwise)"
    )
    fig.tight_layout()
    fig.savefig(out / "default.png", dpi=120)
    plt.close(fig)
    for name, col, scale, unit in SIGNALS:
        f, a = plt.subplots(figsize=(8, 3))
        a.plot(t, r[col] * scale)
        a.set_xlabel("time (s)")
        a.set_ylabel(f"{name.replace('_', ' ')} ({unit})")
        a.grid(True, alpha=0.3)
        f.tight_layout()
        f.savefig(out / f"{name}.png", dpi=110)
        plt.close(f)


def main(args, model):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.time()
    start = args.start
    # The setpoints drawn as reference lines: the ones given, else the FMU's start values.
    setpoint = {
        n: float(start.get(n, model.variables[n].start))
        for n in ("wob_setpoint", "top_drive_speed")
    }
    print(
        f"simulating {args.fmu} for {args.horizon:g} s: WOB setpoint "
        f"{setpoint['wob_setpoint'] * KN:g} kN, {setpoint['top_drive_speed'] * RPM:g} rpm"
    )
    csv = out / "default.csv"
    inst = model.instance("run")
    bar = tqdm(total=round(args.horizon / args.interval), unit="step")
    try:
        inst.start(start)
        r = inst.record(
            model.outputs(), args.horizon, args.interval, each=lambda k, n: bar.update(1)
        )
    except KeyboardInterrupt:
        if inst.partial is not None:
            write_csv(csv, inst.partial)  # what was simulated, for a look
        raise
    except FMICallException as e:
        raise Failed(" | ".join([str(e)] + inst.errors()[-2:])) from None
    finally:
        bar.close()
        inst.close()
    write_csv(csv, r)
    plot(r, out, setpoint["wob_setpoint"], setpoint["top_drive_speed"])
    print(
        f"wrote {csv}, {out / 'default.png'} and per-signal plots in {out}/ "
        f"({time.time() - started:.1f} s wall)"
    )
    return 0
