"""One stand's drilling cycle and the broomstick chart (`drillstring cycle`, docs/drilling.md,
"A stand's cycle"), in the J-well the FMU ships (resources/j_well.json) under the stick law.

The cycle: drill on the autodriller; release it and pick up off bottom; rotate off bottom with
the block still (the autodriller's zero); stop rotation (the connection) and hold; restart;
engage the autodriller, which lowers the string until the bit tags and then drills. OUT/cycle.csv
and OUT/cycle.png: hook load, WOB, surface torque, bit speed and block position.

The broomstick chart (--broomstick): with the bit at several depths and μ = 0.1 to 0.4, the hook
load picking up and slacking off (not turning, 10 cm/s) and rotating off bottom, from the FMU
beside the soft-string model (Johancsik's torque-and-drag integral, written here).
OUT/broomstick.csv and OUT/broomstick.png.
"""

import json
import pathlib
import tempfile
import time

import matplotlib.pyplot as plt
import numpy as np

from . import plots, tables
from .signal import KN, RPM, rad_s

GRAVITY = 9.80665  # m/s², the FMU's
STEP = 0.01  # communication step (s)
RPM_DRILLING = 120.0  # the J-well drills smoothly here; at 60 rpm the stick law makes it stick-slip
# (phase, duration (s), top-drive speed (rpm) at its end, block velocity (m/s), autodriller)
CYCLE = [
    ("drill", 10.0, RPM_DRILLING, 0.0, True),
    ("pick up", 4.0, RPM_DRILLING, -0.05, False),
    ("rotate off bottom", 5.0, RPM_DRILLING, 0.0, False),
    ("stop rotation", 3.0, 0.0, 0.0, False),
    ("connection", 10.0, 0.0, 0.0, False),
    ("restart", 3.0, RPM_DRILLING, 0.0, False),
    ("off bottom", 5.0, RPM_DRILLING, 0.0, False),
    ("tag and drill", None, RPM_DRILLING, 0.0, True),  # the rest of --horizon
]
SIGNALS = ["hook_load", "weight_on_bit", "surface_torque", "bit_angular_velocity", "block_position"]
DEPTHS = [400.0, 520.0, 640.0, 752.3]  # bit depths of the broomstick chart (m)
FRICTIONS = [0.1, 0.2, 0.3, 0.4]
MOVE = 0.1  # pick-up and slack-off speed (m/s)


def before_drilling():
    """The cycle's duration (s) until the autodriller is engaged to tag and drill."""
    return sum(p[1] for p in CYCLE if p[1] is not None)


def j_well(model):
    """The J-well scenario the FMU ships."""
    return json.loads((model.unzipdir / "resources" / "j_well.json").read_text())


def at_depth(sc, depth):
    """The J-well with the bit at `depth`: the drill pipe shortened, the hole ending at the bit."""
    sc = json.loads(json.dumps(sc))
    bha = sum(s["length"] for s in sc["string"][1:])
    sc["string"][0]["length"] = depth - bha
    sc["hole"] = [{**h, "bottom": min(h["bottom"], depth)} for h in sc["hole"] if h["top"] < depth]
    sc["bit_depth"] = depth
    return sc


def write_scenario(sc, folder, name):
    path = pathlib.Path(folder) / f"{name}.json"
    path.write_text(json.dumps(sc))
    return str(path)


def run_cycle(model, scenario, horizon):
    """The cycle over `horizon` (s): its outputs at every communication point, and each
    phase's start time."""
    inst = model.instance("cycle")
    read = inst.reader(SIGNALS)
    rows, starts, t = [], [], 0.0
    try:
        inst.start({"config_file": scenario, "top_drive_speed": rad_s(RPM_DRILLING)})
        rows.append([t, *read()])
        speed = RPM_DRILLING
        for phase, duration, rpm, block, engaged in CYCLE:
            starts.append((phase, t))
            n = round((horizon - before_drilling() if duration is None else duration) / STEP)
            for k in range(1, n + 1):
                # Speeds ramp over a phase; the block and the autodriller switch at its start.
                now = speed + (rpm - speed) * k / n
                inst.set(
                    {
                        "top_drive_speed": rad_s(now),
                        "block_velocity": block,
                        "autodriller": engaged,
                    }
                )
                inst.step(t, STEP)
                t += STEP
                rows.append([t, *read()])
            speed = rpm
    finally:
        inst.close()
    r = np.array(rows)
    return {"time": r[:, 0], **{n: r[:, i + 1] for i, n in enumerate(SIGNALS)}}, starts


def plot_cycle(r, starts, path, title):
    t = r["time"]
    panels = [
        ("hook load (kN)", r["hook_load"] * KN, "kN"),
        ("WOB (kN)", r["weight_on_bit"] * KN, "kN"),
        ("surface torque (kN·m)", r["surface_torque"] * KN, "kN·m"),
        ("bit speed (rpm)", r["bit_angular_velocity"] * RPM, "rpm"),
        ("block position (m, down)", r["block_position"], None),
    ]
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 12), sharex=True)
    for ax, (label, y, unit) in zip(axes, panels):
        ax.plot(t, y)
        if unit is not None:
            plots.set_limits(ax, y, unit)
        ax.set_ylabel(label)
        for phase, t0 in starts:
            ax.axvline(t0, color="0.6", lw=0.6, ls=":")
        ax.grid(True, alpha=0.3)
    for phase, t0 in starts:
        axes[0].annotate(
            phase,
            (t0, 1.0),
            xycoords=("data", "axes fraction"),
            rotation=90,
            va="top",
            ha="right",
            fontsize=7,
        )
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def hook_loads(model, scenario, mu):
    """The FMU's hook load (N) picking up, slacking off and rotating off bottom, each the mean
    over the last 2 s of its move: the string started still on bottom, picked up 15 s at MOVE
    (the string stretches by up to a metre between slack-off and pick-up, so the bit must rise
    well clear), slacked off 6 s, then turned at 60 rpm 4 s with the block still. NaN where the
    bit touched bottom in those 2 s."""
    inst = model.instance("broomstick")
    read = inst.reader(["hook_load", "bit_on_bottom"])
    try:
        inst.start(
            {
                "config_file": scenario,
                "friction_coefficient": mu,
                "top_drive_speed": 0.0,
                "block_velocity": 0.0,
                "autodriller": False,
            }
        )
        t = 0.0

        def hold(seconds, **inputs):
            nonlocal t
            inst.set(inputs)
            rows = []
            for _ in range(round(seconds / STEP)):
                inst.step(t, STEP)
                t += STEP
                rows.append(read().copy())
            last = np.array(rows[-round(2.0 / STEP) :])
            return float(np.mean(last[:, 0])) if not last[:, 1].any() else float("nan")

        up = hold(15.0, block_velocity=-MOVE)
        down = hold(6.0, block_velocity=MOVE)
        turning = hold(4.0, block_velocity=0.0, top_drive_speed=rad_s(60.0))
    finally:
        inst.close()
    return up, down, turning


SOFT_CELL = 0.01  # the soft-string integrals' cell (m)


def soft_cells(sc):
    """The string's 1 cm cells from the bit up, as arrays: inclination θ, its rate θ′ and the
    azimuth's α′ along the MD (the survey interpolated linearly), the buoyed weight per length w
    (a section's mass per length, else steel of its OD and ID) and the pipe radius OD/2."""
    rho = sc.get("material", {}).get("density", 7850.0)
    mud = sc.get("mud", {}).get("density", 0.0)
    tops, md = [], 0.0
    for sec in sc["string"]:
        mass = sec.get("mass_per_length", rho * np.pi / 4.0 * (sec["od"] ** 2 - sec["id"] ** 2))
        tops.append((md, mass * GRAVITY * (1.0 - mud / rho), sec["od"] / 2.0))
        md += sec["length"]
    stations = sc["survey"]
    md_s = np.array([p["md"] for p in stations])
    inc = np.radians([p["inc_deg"] for p in stations])
    azi = np.unwrap(np.radians([p["azi_deg"] for p in stations]))
    s = np.arange(sc["bit_depth"] - SOFT_CELL / 2.0, 0.0, -SOFT_CELL)
    theta = np.interp(s, md_s, inc)
    rates = [np.gradient(theta, -SOFT_CELL), np.gradient(np.interp(s, md_s, azi), -SOFT_CELL)]
    section = [next(t for t in reversed(tops) if m >= t[0]) for m in s]
    return theta, *rates, np.array([t[1] for t in section]), np.array([t[2] for t in section])


def soft_string(sc, mu, direction):
    """The soft-string hook load (N) of the string moving along its planar survey, `direction`
    +1 up (pick-up), −1 down (slack-off), 0 rotating (no axial friction): dT/ds = w cos θ +
    direction μ |w sin θ − T dθ/ds| from the bit (T = 0) up, w the buoyed weight per length."""
    theta, kappa, _, weight, _ = soft_cells(sc)
    tension = 0.0
    for w, th, k in zip(weight, theta, kappa):
        tension += (w * np.cos(th) + direction * mu * abs(w * np.sin(th) - tension * k)) * SOFT_CELL
    return tension


def soft_string_torque(sc, mu):
    """The soft-string torque (N·m) the wall takes from a string rotating in its survey, the
    block still: the tension from the bit up without axial friction, dT/ds = w cos θ, the wall
    force per length N = √((T α′ sin θ)² + (w sin θ − T θ′)²) (Johancsik's, θ′ and α′ the
    inclination's and azimuth's rates), and the torque Σ μ N r_p ds, r_p the section's OD/2."""
    tension, torque = 0.0, 0.0
    for th, k, ka, w, rp in zip(*soft_cells(sc)):
        normal = np.hypot(tension * ka * np.sin(th), w * np.sin(th) - tension * k)
        torque += mu * normal * rp * SOFT_CELL
        tension += w * np.cos(th) * SOFT_CELL
    return torque


def broomstick(model, sc, folder):
    """Rows (depth, μ, pick-up, slack-off, rotating; the same three from the soft string)."""
    rows = []
    for depth in DEPTHS:
        at = at_depth(sc, depth)
        scenario = write_scenario(at, folder, f"j_well_{depth:g}")
        for mu in FRICTIONS:
            fmu = hook_loads(model, scenario, mu)
            soft = [soft_string(at, mu, d) for d in (1.0, -1.0, 0.0)]
            rows.append([depth, mu, *fmu, *soft])
            print(
                f"bit at {depth:g} m, μ {mu:g}: pick-up {fmu[0] * KN:.1f} kN "
                f"(soft string {soft[0] * KN:.1f}), slack-off {fmu[1] * KN:.1f} "
                f"({soft[1] * KN:.1f}), rotating {fmu[2] * KN:.1f} ({soft[2] * KN:.1f})"
            )
    return np.array(rows)


BROOMSTICK_COLUMNS = [
    "bit_depth", "friction", "pick_up", "slack_off", "rotating",
    "soft_pick_up", "soft_slack_off", "soft_rotating",
]  # fmt: skip
BROOMSTICK_UNITS = {"bit_depth": "m", "friction": "1"} | {c: "N" for c in BROOMSTICK_COLUMNS[2:]}


def plot_broomstick(rows, path, title):
    fig, ax = plt.subplots(figsize=(8, 7))
    depth = rows[:, 0]
    for j, mu in enumerate(FRICTIONS):
        pick = rows[:, 1] == mu
        color = f"C{j}"
        ax.plot(rows[pick, 2] * KN, depth[pick], "o-", color=color, label=f"pick-up μ {mu:g}")
        ax.plot(rows[pick, 3] * KN, depth[pick], "s--", color=color, label=f"slack-off μ {mu:g}")
        ax.plot(rows[pick, 5] * KN, depth[pick], ":", color=color, lw=0.8)
        ax.plot(rows[pick, 6] * KN, depth[pick], ":", color=color, lw=0.8)
    first = rows[:, 1] == FRICTIONS[0]
    ax.plot(rows[first, 4] * KN, depth[first], "k^-", label="rotating off bottom")
    ax.plot(rows[first, 7] * KN, depth[first], "k:", lw=0.8, label="soft string (dotted)")
    ax.invert_yaxis()
    ax.set_xlabel("hook load (kN)")
    ax.set_ylabel("bit depth (m MD)")
    ax.grid(True, alpha=0.3)
    plots.legend_outside(ax, fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(args, model):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.time()
    sc = j_well(model)
    with tempfile.TemporaryDirectory(prefix="drillstring-cycle-") as folder:
        stick = {**sc, "friction": {**sc.get("friction", {}), "law": "stick"}}
        r, starts = run_cycle(model, write_scenario(stick, folder, "j_well_stick"), args.horizon)
        units = tables.output_units(model, SIGNALS) | {"time": "s"}
        path = tables.write(out / "cycle", r, units, fmt=args.format)
        title = (
            f"One stand's cycle over {args.horizon:g} s: J-well, stick law, {RPM_DRILLING:g} rpm"
        )
        plot_cycle(r, starts, out / "cycle.png", title)
        print(f"wrote {path} and {out / 'cycle.png'}")
        if args.broomstick:
            rows = broomstick(model, sc, folder)
            columns = {c: rows[:, i] for i, c in enumerate(BROOMSTICK_COLUMNS)}
            path = tables.write(out / "broomstick", columns, BROOMSTICK_UNITS, fmt=args.format)
            plot_broomstick(
                rows, out / "broomstick.png", "Broomstick chart, J-well (FMU and soft string)"
            )
            print(f"wrote {path} and {out / 'broomstick.png'}")
    print(f"({time.time() - started:.1f} s wall)")
    return 0
