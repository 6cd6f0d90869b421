"""Parameter sweeps of Drillstring.fmu on Dask: one FMU run per grid point, stick-slip maps.

python python/sweep.py --fmu Drillstring.fmu --axis wob_setpoint=60e3:160e3:6 \
    --axis top_drive_speed=3.14:15.7:6 --horizon 40 --out out/sweep [--scheduler ADDRESS]

Axes (--axis NAME=v1,v2,... or NAME=start:stop:count) and fixed values (--start NAME=VALUE) are
any FMI input or parameter, in SI units, typed by the modelDescription. The grid is the product
of the axes, the first axis slowest. Points run on a LocalCluster (one single-threaded worker
per core) or on the cluster at --scheduler. The FMU and the config files named by config_file
travel to the workers inside a worker plugin (their bytes), never by a shared path; each worker
thread keeps one FMU instance and calls fmi2Reset between its points (a failed point's instance
is freed and replaced).

A run: fmi2SetupExperiment at t = 0, the parameters, fmi2EnterInitializationMode, the inputs,
fmi2ExitInitializationMode (the FMU starts in steady drilling at those inputs), then fmi2DoStep
in communication steps of DT = 0.01 s up to the horizon, reading the outputs after each step.
Results per point: stick_slip_index at the horizon (the FMU's own, over its last ssi_window),
the means of rop, surface_torque and weight_on_bit and the maximum of max_contact_force over
the samples in the last half of the horizon (t > horizon/2), and error: empty, or why the point
failed (the exception and the FMU's logged errors). A failed point never stops the sweep.

Writes DIR/sweep.csv (DIR/points_done.csv gets each point as it finishes, so an interrupted sweep
keeps what it had); DIR/ssi_map.png when two of the axes are wob_setpoint and top_drive_speed
(one panel per value of any further axes); DIR/sweep_NAME.png when there is one axis.
"""

import argparse
import csv
import ctypes
import hashlib
import json
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import time
import zipfile

import fmpy
import fmpy.logging
import matplotlib
import numpy as np
from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker
# Modules, not their ctypes objects: run as a script, this file's classes travel to the workers
# by value (cloudpickle), with the modules they use by name.
from fmpy import fmi1, fmi2
from tqdm import tqdm

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402

DT = 0.01
RESULTS = ["stick_slip_index", "mean_rop", "mean_surface_torque", "mean_weight_on_bit",
           "max_contact_force"]
COLUMNS = RESULTS + ["error"]
RECORDED = ["stick_slip_index", "rop", "surface_torque", "weight_on_bit", "max_contact_force"]
RPM = 30.0 / np.pi
MAP_AXES = ("wob_setpoint", "top_drive_speed")


# --- values by FMI type ---------------------------------------------------------------------

def variables(md):
    """The settable variables (inputs and parameters) by name."""
    return {v.name: v for v in md.modelVariables if v.causality in ("input", "parameter")}


def parse_value(var, text):
    """A command-line value as the variable's FMI type."""
    if var.type == "Real":
        return float(text)
    if var.type in ("Integer", "Enumeration"):
        return int(text)
    if var.type == "Boolean":
        t = text.strip().lower()
        if t in ("true", "1"):
            return True
        if t in ("false", "0"):
            return False
        raise ValueError(f"{var.name}: {text!r} is not a Boolean (true/false)")
    return text


def parse_axis(spec, settable):
    """NAME=v1,v2,... or NAME=start:stop:count (Real or Integer) -> (name, values)."""
    name, sep, rest = spec.partition("=")
    var = settable.get(name)
    if not sep or var is None:
        raise ValueError(f"--axis {spec!r}: expected NAME=VALUES with NAME an input or parameter")
    parts = rest.split(":")
    if var.type in ("Real", "Integer") and len(parts) == 3:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
        vals = np.linspace(lo, hi, n)
        return name, [float(v) for v in vals] if var.type == "Real" else [int(round(v)) for v in vals]
    return name, [parse_value(var, v) for v in rest.split(",")]


def format_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


def grid(axes):
    """The points of the product of the axes, the first axis slowest, as dicts."""
    points = [{}]
    for name, vals in axes:
        points = [dict(p, **{name: v}) for p in points for v in vals]
    return points


# --- one run --------------------------------------------------------------------------------

class Instance:
    """One FMU2Slave with the FMU's log captured; reset between runs."""

    def __init__(self, unzipdir, md, name="sweep"):
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append((status, message.decode("utf-8", "replace")))

        self._callbacks = fmi2.fmi2CallbackFunctions()
        self._callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(log)
        self._callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(fmi1.calloc)
        self._callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(fmi1.free)
        self._log = log
        fmpy.logging.addLoggerProxy(ctypes.byref(self._callbacks))
        self.fmu = fmi2.FMU2Slave(guid=md.guid, unzipDirectory=str(unzipdir),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=self._callbacks)
        self.used = False

    def set(self, name, value):
        var = self.vars[name]
        vr = [var.valueReference]
        setter = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
                  "Enumeration": self.fmu.setInteger, "Boolean": self.fmu.setBoolean,
                  "String": self.fmu.setString}[var.type]
        setter(vr, [value])

    def simulate(self, values, horizon, dt=DT):
        """Runs one point; returns the result columns (raises if the FMU fails)."""
        n = int(round(horizon / dt))
        if n < 2:
            raise ValueError(f"horizon {horizon} s is shorter than two steps of {dt} s")
        f = self.fmu
        if self.used:
            f.reset()
        self.used = True
        self.messages.clear()
        f.setupExperiment(startTime=0.0)
        params = sorted((k for k in values if self.vars[k].causality == "parameter"),
                        key=lambda k: k != "config_file")  # the scenario first
        for k in params:
            self.set(k, values[k])
        f.enterInitializationMode()
        for k in values:
            if self.vars[k].causality == "input":
                self.set(k, values[k])
        f.exitInitializationMode()
        vrs = [self.vars[k].valueReference for k in RECORDED]
        rec = np.empty((n, len(vrs)))
        for k in range(n):
            # communication points k·dt, steps between them (as fmpy.simulate_fmu steps)
            f.doStep(currentCommunicationPoint=k * dt, communicationStepSize=(k + 1) * dt - k * dt)
            rec[k] = f.getReal(vrs)
        self.last = rec  # the recorded outputs (RECORDED) at t = dt, 2 dt, ..., horizon
        last = rec[n // 2:]  # samples at t > horizon/2
        return {
            "stick_slip_index": float(rec[-1, 0]),
            "mean_rop": float(np.mean(last[:, 1])),
            "mean_surface_torque": float(np.mean(last[:, 2])),
            "mean_weight_on_bit": float(np.mean(last[:, 3])),
            "max_contact_force": float(np.max(last[:, 4])),
        }

    def errors(self):
        return [m for s, m in self.messages if s >= 2]  # Discard, Error, Fatal

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def run_point(inst, values, horizon, dt=DT):
    """One point's row (results and error); never raises."""
    try:
        row = inst.simulate(values, horizon, dt)
        row["error"] = ""
    except Exception as e:
        why = [f"{type(e).__name__}: {e}"] + inst.errors()[-3:]
        row = {k: float("nan") for k in RESULTS}
        row["error"] = " | ".join(w.replace("\n", " ") for w in why)
    return row


# --- the workers ----------------------------------------------------------------------------

def read_configs(values):
    """The config files named in the sweep, as {name: {relative path: bytes}} (the scenario
    as scenario.json, and its survey_csv beside it); names the client cannot read are left for
    the workers to read."""
    out = {}
    for v in values:
        p = pathlib.Path(v)
        if not v or not p.is_file():
            continue
        text = p.read_bytes()
        files = {"scenario.json": text}
        try:
            csv_name = json.loads(text).get("survey_csv")
        except (ValueError, AttributeError):
            csv_name = None
        if csv_name and not os.path.isabs(csv_name) and (p.parent / csv_name).is_file():
            files[csv_name] = (p.parent / csv_name).read_bytes()
        out[v] = files
    return out


class FMUPlugin(WorkerPlugin):
    """Carries the FMU and config files to each worker, extracts them into a temporary
    directory there, and keeps one Instance per worker thread."""

    def __init__(self, fmu_bytes, configs):
        self.fmu_bytes = fmu_bytes
        self.configs = configs

    def setup(self, worker):
        self.dir = pathlib.Path(tempfile.mkdtemp(prefix="drillstring-sweep-"))
        fmu = self.dir / "model.fmu"
        fmu.write_bytes(self.fmu_bytes)
        self.unzipdir = self.dir / "fmu"
        with zipfile.ZipFile(fmu) as z:
            z.extractall(self.unzipdir)
        self.md = fmpy.read_model_description(str(fmu))
        self.paths = {}
        for i, (name, files) in enumerate(self.configs.items()):
            for rel, data in files.items():
                p = self.dir / f"config{i}" / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_bytes(data)
            self.paths[name] = str(self.dir / f"config{i}" / "scenario.json")
        self.instances = {}
        self.lock = threading.Lock()

    def run(self, values, horizon):
        if "config_file" in values:
            values = dict(values, config_file=self.paths.get(values["config_file"],
                                                             values["config_file"]))
        key = threading.get_ident()
        with self.lock:
            inst = self.instances.get(key)
        if inst is None:
            inst = Instance(self.unzipdir, self.md)
            with self.lock:
                self.instances[key] = inst
        cpu = time.thread_time()
        row = run_point(inst, values, horizon)
        row["cpu_s"] = time.thread_time() - cpu  # for the summary, not a CSV column
        if row["error"]:  # a failed instance is not trusted again
            with self.lock:
                self.instances.pop(key, None)
            try:
                inst.close()
            except Exception:
                pass
        return row

    def teardown(self, worker):
        for inst in self.instances.values():
            try:
                inst.close()
            except Exception:
                pass
        self.instances.clear()
        shutil.rmtree(self.dir, ignore_errors=True)



def _task(plugin_name, values, horizon):
    return get_worker().plugins[plugin_name].run(values, horizon)


def sweep(fmu, axes, start, horizon, out, scheduler=None, workers=None, progress=True):
    """Runs the grid of `axes` ([(name, values)]) with the fixed `start` values on Dask and
    writes DIR/sweep.csv and the plots. Returns (rows, maps): rows are dicts with the axis
    values and COLUMNS, in grid order; maps are what ssi_map.png shows (see plot_map)."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    points = grid(axes)
    names = [n for n, _ in axes]
    runs = [dict(start, **p) for p in points]
    configs = read_configs({r["config_file"] for r in runs if "config_file" in r})
    fmu_bytes = pathlib.Path(fmu).read_bytes()
    digest = hashlib.sha256(fmu_bytes + repr(sorted(configs.items())).encode()).hexdigest()
    name = f"drillstring-sweep-{digest[:16]}"
    if scheduler:
        cluster, client = None, Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1,
                               processes=True, host="127.0.0.1", dashboard_address=":0")
        client = Client(cluster)
    rows = [None] * len(runs)
    t0 = time.time()
    try:
        client.register_plugin(FMUPlugin(fmu_bytes, configs), name=name)
        futures = {client.submit(_task, name, r, horizon, pure=False): i
                   for i, r in enumerate(runs)}
        bar = tqdm(total=len(runs), unit="point", disable=not progress, file=sys.stderr)
        cpu = 0.0
        # Each point as it finishes, so an interrupted sweep keeps the points it had.
        with open(out / "points_done.csv", "w", newline="") as done_file:
            done = csv.writer(done_file)
            done.writerow(names + COLUMNS)
            for fut in as_completed(futures):
                i = futures[fut]
                try:
                    row = fut.result()
                except Exception as e:  # the worker died or the task could not run
                    row = {k: float("nan") for k in RESULTS}
                    row["error"] = f"{type(e).__name__}: {e}".replace("\n", " ")
                cpu += row.pop("cpu_s", 0.0)
                rows[i] = dict(points[i], **row)
                done.writerow(csv_row(names, rows[i]))
                done_file.flush()
                bar.update(1)
        bar.close()
        wall = time.time() - t0
        if progress:
            print(f"{len(rows)} points, {sum(1 for r in rows if r['error'])} failed; "
                  f"{wall:.1f} s wall, {cpu:.1f} s CPU in the points "
                  f"(on average {cpu / wall:.2f} cores busy with points)")
        client.unregister_worker_plugin(name)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    write_csv(out / "sweep.csv", names, rows)
    maps = plot_map(axes, rows, out / "ssi_map.png")
    if len(axes) == 1:
        plot_line(axes[0][0], rows, out / f"sweep_{axes[0][0]}.png")
    return rows, maps


def write_csv(path, names, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names + COLUMNS)
        for r in rows:
            w.writerow(csv_row(names, r))


def csv_row(names, row):
    return [format_value(row[k]) for k in names + COLUMNS]


# --- plots ----------------------------------------------------------------------------------

def _label(name, value):
    if name == "config_file":
        return f"config_file = {os.path.basename(value) or '(embedded)'}"
    return f"{name} = {format_value(value)}"


def plot_map(axes, rows, path, titles=None):
    """The WOB × rpm stick-slip map when two axes are wob_setpoint and top_drive_speed: SSI as
    colour, the boundary SSI = 1 as a contour, one panel per value of the other axes. Returns
    [(panel title, rpm values, kN values, SSI grid [wob, rpm])] as plotted (NaN for a failed
    point), or [] without those axes."""
    names = [n for n, _ in axes]
    if not all(a in names for a in MAP_AXES):
        return []
    vals = dict(axes)
    wob = np.array(sorted(set(vals["wob_setpoint"])), dtype=float)
    tds = np.array(sorted(set(vals["top_drive_speed"])), dtype=float)
    others = [n for n in names if n not in MAP_AXES]
    panels = {}
    for r in rows:
        key = tuple(r[n] for n in others)
        z = panels.setdefault(key, np.full((len(wob), len(tds)), np.nan))
        i = np.searchsorted(wob, r["wob_setpoint"])
        j = np.searchsorted(tds, r["top_drive_speed"])
        z[i, j] = r["stick_slip_index"]
    finite = [z[np.isfinite(z)] for z in panels.values()]
    top = max([1.5] + [float(f.max()) for f in finite if f.size])
    norm = TwoSlopeNorm(vmin=0.0, vcenter=1.0, vmax=top)
    x, y = tds * RPM, wob / 1e3
    fig, axs = plt.subplots(1, len(panels), figsize=(5.2 * len(panels) + 0.8, 4.4), squeeze=False,
                            constrained_layout=True)
    maps = []
    for k, (key, z) in enumerate(panels.items()):
        ax = axs[0][k]
        title = (titles or {}).get(key) or (", ".join(_label(n, v) for n, v in zip(others, key))
                                            or "stick-slip map")
        mesh = ax.pcolormesh(x, y, np.ma.masked_invalid(z), shading="nearest", cmap="RdYlBu_r",
                             norm=norm)
        ok = np.isfinite(z)
        if len(x) > 1 and len(y) > 1 and ok.any() and z[ok].min() < 1.0 < z[ok].max():
            cs = ax.contour(x, y, np.ma.masked_invalid(z), levels=[1.0], colors="k",
                            linewidths=1.8)
            ax.clabel(cs, fmt="SSI = 1", fontsize=8)
        if z.size <= 150:
            for i in range(len(y)):
                for j in range(len(x)):
                    ax.text(x[j], y[i], "failed" if not ok[i, j] else f"{z[i, j]:.2f}",
                            ha="center", va="center", fontsize=7)
        ax.set_xlabel("top-drive speed (rpm)")
        ax.set_ylabel("WOB setpoint (kN)")
        ax.set_title(title, fontsize=10)
        maps.append((title, x, y, z))
    fig.colorbar(mesh, ax=axs[0].tolist(), label="stick-slip index (ω_max − ω_min)/(2 ω_mean)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return maps


def plot_line(name, rows, path):
    """The results against a single axis."""
    scale, unit = {"top_drive_speed": (RPM, "rpm"), "wob_setpoint": (1e-3, "kN")}.get(
        name, (1.0, ""))
    xs = [r[name] for r in rows]
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in xs)
    x = [v * scale for v in xs] if numeric else list(range(len(xs)))
    panels = [("stick_slip_index", 1.0, "SSI"), ("mean_rop", 3600.0, "mean ROP (m/h)"),
              ("mean_surface_torque", 1e-3, "mean surface torque (kN·m)"),
              ("mean_weight_on_bit", 1e-3, "mean WOB (kN)"),
              ("max_contact_force", 1e-3, "max contact force (kN)")]
    fig, axs = plt.subplots(1, len(panels), figsize=(19, 3.6), constrained_layout=True)
    for ax, (col, s, label) in zip(axs, panels):
        ax.plot(x, [r[col] * s for r in rows], "o-")
        ax.set_ylabel(label)
        ax.set_xlabel(f"{name} ({unit})" if unit else name)
        if not numeric:
            ax.set_xticks(x, [_label(name, v).split(" = ")[1] for v in xs], rotation=30)
        if col == "stick_slip_index":
            ax.axhline(1.0, color="k", lw=0.8, ls="--")
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --- command line ---------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default="Drillstring.fmu")
    ap.add_argument("--axis", action="append", default=[], metavar="NAME=VALUES",
                    help="v1,v2,... or start:stop:count; repeat for more axes")
    ap.add_argument("--start", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--horizon", type=float, required=True, help="simulated seconds per point")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler")
    ap.add_argument("--workers", type=int, help="LocalCluster workers (default: the cores)")
    a = ap.parse_args(argv)
    if not a.axis:
        ap.error("give at least one --axis")
    settable = variables(fmpy.read_model_description(a.fmu))
    try:
        axes = [parse_axis(s, settable) for s in a.axis]
        start = {}
        for s in a.start:
            n, sep, v = s.partition("=")
            if not sep or n not in settable:
                raise ValueError(f"--start {s!r}: expected NAME=VALUE with NAME an input or "
                                 "parameter")
            start[n] = parse_value(settable[n], v)
    except ValueError as e:
        ap.error(str(e))
    n = np.prod([len(v) for _, v in axes])
    print(f"{n} points × {a.horizon:g} s on "
          f"{a.scheduler or f'a LocalCluster, {a.workers or os.cpu_count()} worker(s)'}")
    t0 = time.time()
    sweep(a.fmu, axes, start, a.horizon, a.out, a.scheduler, a.workers)
    print(f"{time.time() - t0:.1f} s wall with the cluster's start; results in {a.out}/sweep.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
