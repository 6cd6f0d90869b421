"""Parameter sweeps on the study engine: one FMU run per grid point, stick-slip maps.

Axes (NAME=v1,v2,... or NAME=start:stop:count) and fixed values are any FMI input or parameter,
in SI units, typed by the modelDescription. The grid is the product of the axes, the first axis
slowest. A run: the FMU started at the point's values (steady drilling at those inputs), then
steps of DT = 0.01 s to the horizon. Results per point: stick_slip_index at the horizon (the
FMU's own, over its last ssi_window), the means of rop, surface_torque and weight_on_bit, the
minimum of weight_on_bit (0: the bit left the bottom, bit bounce) and the maximum of
max_contact_force over the samples with t > horizon/2, and error: empty, or why the point
failed. A failed point never stops the sweep.

Writes DIR/sweep.csv (DIR/points_done.csv gets each point as it finishes; DIR/runs/ caches the
runs); DIR/ssi_map.png when two of the axes are wob_setpoint and top_drive_speed (one panel per
value of any further axes); DIR/sweep_NAME.png when there is one axis.
"""

import csv
import hashlib
import json
import os
import pathlib

import numpy as np

from . import plots, signal, study, tables
from .fmu import BadInput, Model, parse_assignment

DT = 0.01
RESULTS = [
    "stick_slip_index",
    "mean_rop",
    "mean_surface_torque",
    "mean_weight_on_bit",
    "min_weight_on_bit",
    "max_contact_force",
]
COLUMNS = RESULTS + ["error"]
RECORDED = ["stick_slip_index", "rop", "surface_torque", "weight_on_bit", "max_contact_force"]
# The results' units (SI, as the FMU's outputs) and what each is.
UNITS = {
    "stick_slip_index": "1",
    "mean_rop": "m/s",
    "mean_surface_torque": "N.m",
    "mean_weight_on_bit": "N",
    "min_weight_on_bit": "N",
    "max_contact_force": "N",
    "error": "",
}
MAP_AXES = ("wob_setpoint", "top_drive_speed")


def parse_axis(model, spec):
    """NAME=v1,v2,... or NAME=start:stop:count (Real or Integer) -> (name, values), each value
    checked against the variable's range; a Real's values may carry units (30rpm:150rpm:5)."""
    name, rest = parse_assignment(spec, "--axis")
    var = model.settable(name, "--axis")
    parts = rest.split(":")
    if var.type in ("Real", "Integer") and len(parts) == 3:
        try:
            n = int(parts[2])
        except ValueError:
            raise BadInput(f"--axis {spec!r}: expected start:stop:count") from None
        if n < 1:
            raise BadInput(f"--axis {spec!r}: the count must be >= 1")
        if var.type == "Real":
            lo, hi = (model.real(var, x, "--axis") for x in parts[:2])
            vals = [float(v) for v in np.linspace(lo, hi, n)]
        else:
            lo, hi = (model.parse(name, x, "--axis") for x in parts[:2])
            vals = [int(round(v)) for v in np.linspace(lo, hi, n)]
        for v in vals:
            model.check(name, v, "--axis")
        return name, vals
    return name, [model.parse(name, v, "--axis") for v in rest.split(",")]


def check_horizon(horizon):
    """A point's means are over its second half: at least two steps."""
    if round(horizon / DT) < 2:
        raise BadInput(f"--horizon {horizon:g} s: shorter than two steps of {DT} s")


def grid(axes):
    """The points of the product of the axes, the first axis slowest, as dicts."""
    points = [{}]
    for name, vals in axes:
        points = [dict(p, **{name: v}) for p in points for v in vals]
    return points


def point_key(values, horizon):
    text = json.dumps([sorted((k, tables.cell(v)) for k, v in values.items()), horizon])
    return "point-" + hashlib.sha256(text.encode()).hexdigest()[:16]


def row_of(result, horizon, window):
    """A point's result columns from its recorded outputs (NaN if it failed; the SSI NaN if the
    horizon is too short for its `window` s to be full)."""
    if result["error"]:
        return dict({k: float("nan") for k in RESULTS}, error=result["error"])
    n = round(horizon / DT)
    rec = {k: result[k][: n + 1] for k in RECORDED}  # a cached longer run, cut at the horizon
    last = slice(n // 2 + 1, n + 1)  # the samples at t > horizon/2
    return {
        "stick_slip_index": tables.ssi_at(float(rec["stick_slip_index"][n]), horizon, window),
        "mean_rop": float(np.mean(rec["rop"][last])),
        "mean_surface_torque": float(np.mean(rec["surface_torque"][last])),
        "mean_weight_on_bit": float(np.mean(rec["weight_on_bit"][last])),
        "min_weight_on_bit": float(np.min(rec["weight_on_bit"][last])),
        "max_contact_force": float(np.max(rec["max_contact_force"][last])),
        "error": "",
    }


def sweep(
    fmu, axes, start, horizon, out, scheduler=None, workers=None, progress=True, fmt="parquet"
):
    """Runs the grid of `axes` ([(name, values)]) with the fixed `start` values and writes
    DIR/sweep.parquet (or .csv, `fmt`) and the plots. Returns (rows, maps): rows are dicts with
    the axis values and COLUMNS, in grid order; maps are what ssi_map.png shows (see
    plot_map)."""
    check_horizon(horizon)
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    model = Model(fmu)
    points = grid(axes)
    names = [n for n, _ in axes]
    runs = [
        study.Run(
            point_key(dict(start, **p), horizon), dict(start, **p), horizon, DT, tuple(RECORDED)
        )
        for p in points
    ]
    windows = [tables.window_of(model, r.values) for r in runs]
    units, notes = columns_meta(model, names, horizon, windows)
    index = {r.key: i for i, r in enumerate(runs)}
    rows = [None] * len(runs)
    stats = {"cpu": 0.0}
    # Each point as it finishes, so an interrupted sweep keeps the points it had.
    with open(out / "points_done.csv", "w", newline="") as done_file:
        done = csv.writer(done_file)
        done.writerow(names + COLUMNS)
        done.writerow([tables.unit_cell(n, units, notes) for n in names + COLUMNS])

        def finished(run, result):
            i = index[run.key]
            rows[i] = dict(points[i], **row_of(result, horizon, windows[i]))
            stats["cpu"] += result["cpu"]
            done.writerow([tables.cell(rows[i][k]) for k in names + COLUMNS])
            done_file.flush()

        study.run_all(fmu, runs, out / "runs", scheduler, workers, progress, finished)
    if progress:
        print(
            f"{len(rows)} points, {sum(1 for r in rows if r['error'])} failed; "
            f"{stats['cpu']:.1f} s CPU in the points"
        )
    columns = {k: [r[k] for r in rows] for k in names + COLUMNS}
    path = tables.write(out / "sweep", columns, units, notes, fmt)
    # The scenario the titles name: the fixed one, or each panel's when it is an axis.
    fixed = dict(start, config_file="(per panel)") if "config_file" in names else start
    heading = plots.title("SSI at the horizon, WOB × rpm", fixed, horizon)
    maps = []
    if plots.map_kind(axes, MAP_AXES) == "map":
        maps = plot_map(axes, rows, out / "ssi_map.png", heading=heading)
    elif plots.map_kind(axes, MAP_AXES) == "line":
        # One value of speed or WOB: a map of it would be one empty row; the results as lines.
        varying = max(MAP_AXES, key=lambda a: len(set(dict(axes)[a])))
        others = [n for n in names if n != varying]
        plot_line(varying, rows, out / "ssi_map.png", others, plots.title("Sweep", fixed, horizon))
    if len(axes) == 1:
        plot_line(
            names[0], rows, out / f"sweep_{names[0]}.png", [], plots.title("Sweep", fixed, horizon)
        )
    if progress:
        print(f"results in {path}")
    return rows, maps


def columns_meta(model, names, horizon, windows):
    """The units of a sweep's columns (an axis in its variable's unit) and their notes."""
    units = {
        n: (model.variables[n].unit or "1") if model.variables[n].type == "Real" else ""
        for n in names
    }
    units.update(UNITS)
    notes = {
        "stick_slip_index": f"the FMU's at the horizon; {tables.ssi_note(max(windows))}",
        **{k: f"over t > horizon/2 = {horizon / 2:g} s" for k in RESULTS[1:]},
    }
    return units, notes


# --- plots ----------------------------------------------------------------------------------


# The axes shown in field units in the plots: (scale from SI, unit).
FIELD = {"top_drive_speed": (signal.RPM, "rpm"), "wob_setpoint": (signal.KN, "kN")}


def _label(name, value):
    if name == "config_file":
        return f"config_file = {os.path.basename(value) or '(embedded)'}"
    if name in FIELD and isinstance(value, float):
        scale, unit = FIELD[name]
        return f"{name} = {value * scale:.4g} {unit}"
    return f"{name} = {tables.cell(value)}"


def plot_map(axes, rows, path, titles=None, heading=None):
    """The WOB × rpm stick-slip map when two axes are wob_setpoint and top_drive_speed: SSI as
    colour, the boundary SSI = 1 as a contour, one panel per value of the other axes. Returns
    [(panel title, rpm values, kN values, SSI grid [wob, rpm])] as plotted (NaN for a failed
    point, or one whose horizon is shorter than its SSI window)."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import TwoSlopeNorm

    names = [n for n, _ in axes]
    vals = dict(axes)
    wob = np.array(sorted(set(vals["wob_setpoint"])), dtype=float)
    tds = np.array(sorted(set(vals["top_drive_speed"])), dtype=float)
    others = [n for n in names if n not in MAP_AXES]
    panels, failed = {}, {}
    for r in rows:
        key = tuple(r[n] for n in others)
        z = panels.setdefault(key, np.full((len(wob), len(tds)), np.nan))
        bad = failed.setdefault(key, np.zeros(z.shape, dtype=bool))
        i = np.searchsorted(wob, r["wob_setpoint"])
        j = np.searchsorted(tds, r["top_drive_speed"])
        z[i, j] = r["stick_slip_index"]
        bad[i, j] = bool(r["error"])
    finite = [z[np.isfinite(z)] for z in panels.values()]
    top = max([1.5] + [float(f.max()) for f in finite if f.size])
    norm = TwoSlopeNorm(vmin=0.0, vcenter=1.0, vmax=top)
    x, y = tds * signal.RPM, wob * signal.KN
    fig, axs = plt.subplots(
        1,
        len(panels),
        figsize=(5.2 * len(panels) + 0.8, 4.4),
        squeeze=False,
        constrained_layout=True,
    )
    maps = []
    for k, (key, z) in enumerate(panels.items()):
        ax = axs[0][k]
        title = (titles or {}).get(key) or (
            ", ".join(_label(n, v) for n, v in zip(others, key)) or "stick-slip map"
        )
        mesh = ax.pcolormesh(
            x, y, np.ma.masked_invalid(z), shading="nearest", cmap="RdYlBu_r", norm=norm
        )
        ok = np.isfinite(z)
        if len(x) > 1 and len(y) > 1 and ok.any() and z[ok].min() < 1.0 < z[ok].max():
            cs = ax.contour(x, y, np.ma.masked_invalid(z), levels=[1.0], colors="k", linewidths=1.8)
            ax.clabel(cs, fmt="SSI = 1", fontsize=8)
        if z.size <= 150:
            for i in range(len(y)):
                for j in range(len(x)):
                    ax.text(
                        x[j],
                        y[i],
                        cell_text(z[i, j], failed[key][i, j]),
                        ha="center",
                        va="center",
                        fontsize=7,
                    )
        ax.set_xlabel("top-drive speed (rpm)")
        ax.set_ylabel("WOB setpoint (kN)")
        ax.set_title(title, fontsize=10)
        maps.append((title, x, y, z))
    fig.colorbar(mesh, ax=axs[0].tolist(), label="stick-slip index (ω_max − ω_min)/(2 ω_mean)")
    if heading:
        fig.suptitle(heading)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return maps


def cell_text(ssi, failed):
    """A map cell's text: the SSI, or why there is none."""
    if failed:
        return "failed"
    return "n/a" if np.isnan(ssi) else f"{ssi:.2f}"


def plot_line(name, rows, path, group, heading):
    """The results against the axis `name`, one line per value of the axes in `group`."""
    import matplotlib.pyplot as plt

    scale, unit = FIELD.get(name, (1.0, ""))
    xs = [r[name] for r in rows]
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in xs)
    x = [v * scale for v in xs] if numeric else list(range(len(xs)))
    panels = [
        ("stick_slip_index", 1.0, "1", "SSI"),
        ("mean_rop", signal.M_PER_H, "m/h", "mean ROP (m/h)"),
        ("mean_surface_torque", signal.KN, "kN·m", "mean surface torque (kN·m)"),
        ("mean_weight_on_bit", signal.KN, "kN", "mean WOB (kN)"),
        ("max_contact_force", signal.KN, "kN", "max contact force (kN)"),
    ]
    lines = {}
    for k, r in enumerate(rows):
        lines.setdefault(tuple(r[n] for n in group), []).append(k)
    fig, axs = plt.subplots(1, len(panels), figsize=(19, 3.9), constrained_layout=True)
    for ax, (col, s, y_unit, label) in zip(axs, panels):
        for key, ks in lines.items():
            legend = ", ".join(_label(n, v) for n, v in zip(group, key))
            ax.plot([x[k] for k in ks], [rows[k][col] * s for k in ks], "o-", label=legend)
        plots.set_limits(ax, [r[col] * s for r in rows], y_unit)
        ax.set_ylabel(label)
        ax.set_xlabel(f"{name} ({unit})" if unit else name)
        if not numeric:
            ax.set_xticks(x, [_label(name, v).split(" = ")[1] for v in xs], rotation=30)
        if col == "stick_slip_index":
            ax.axhline(1.0, color="k", lw=0.8, ls="--")
            ax.set_ylim(*plots.ssi_limits([r[col] for r in rows]))
    if group:  # below the panels, where it covers no point
        fig.legend(*axs[0].get_legend_handles_labels(), loc="outside lower center", fontsize=8)
    fig.suptitle(heading)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(args, model=None):
    """Status 1 when every point failed (nothing was mapped), else 0: a failed point among
    others is a result (its row says why)."""
    rows, _ = sweep(
        args.fmu,
        args.axes,
        args.start,
        args.horizon,
        args.out,
        args.scheduler,
        args.workers,
        fmt=args.format,
    )
    return 1 if all(r["error"] for r in rows) else 0
