"""Soak of Drillstring.fmu (`drillstring soak`): one long run in one instance, or many
instantiate/free cycles, with the process's resident memory (VmRSS) and C heap sampled as it
goes.

The long run steps at --step (10 ms) with the top-drive speed switched between --rpm (90 and 120
rpm: the short string stick-slips at both) every --period (10 s) simulated seconds, checks every
output at every communication point for NaN and infinities, and prints the resident memory
after the warm-up and at the end. The FMU tests (tests/python/test_reliability.py) call the same
functions with shorter runs.
"""

import ctypes
import math
import pathlib
import time

from tqdm import tqdm

from . import tables
from .cases import SHORT
from .fmu import Instance
from .signal import RPM, rad_s

SPEEDS = (rad_s(90.0), rad_s(120.0))  # rad/s: the top drive's, taken in turn
WARMUP = 10.0  # s simulated before memory is sampled: the allocations of the first steps settle


def rss_kib():
    """The process's resident set size (kB), from /proc/self/status."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


class _MallInfo2(ctypes.Structure):
    _fields_ = [
        (n, ctypes.c_size_t)
        for n in "arena ordblks smblks hblks hblkhd usmblks fsmblks uordblks fordblks keepcost".split()
    ]


try:
    _mallinfo2 = ctypes.CDLL(None).mallinfo2
    _mallinfo2.restype = _MallInfo2
except (AttributeError, OSError):
    _mallinfo2 = None


def heap_kib():
    """The C heap in use (kB): glibc's mallinfo2, allocated chunks plus mmapped blocks; None
    without glibc 2.33. Unlike VmRSS it does not count pages first touched late or kept by the
    allocator, so it shows a leak of a few bytes per cycle sooner."""
    if _mallinfo2 is None:
        return None
    m = _mallinfo2()
    return (m.uordblks + m.hblkhd) // 1024


# Every Real output but the sensors': their depths (the paper's, by default) lie below the short
# string, where they read NaN by design.
OUTPUTS = [
    "bit_depth", "bit_axial_velocity", "bit_rotation_angle", "bit_angular_velocity",
    "bit_north", "bit_east", "bit_tvd", "weight_on_bit", "torque_on_bit",
    "surface_torque", "hook_load", "max_contact_force", "max_friction_force", "max_penetration",
    "rop", "hole_depth", "depth_of_cut", "mse", "stick_slip_index", "feed_velocity",
]  # fmt: skip


def long_run(
    md,
    unzipdir,
    seconds,
    step=0.01,
    period=10.0,
    warmup=WARMUP,
    sample=5.0,
    scenario=SHORT,
    speeds=SPEEDS,
    report=None,
    progress=False,
):
    """Runs one instance for `seconds` simulated seconds, the top drive at each of `speeds`
    (rad/s) in turn for `period` s. Returns a dict: rss (list of (t, VmRSS
    kB, C heap kB) from the end of the warm-up on, every `sample` s), nonfinite (count of
    NaN/inf outputs read), steps, wall (s), first and last (the outputs at the start and at the
    end, by name), steps_taken (internal integrator steps)."""
    inst = Instance(md, unzipdir, name="soak")
    names = OUTPUTS
    inst.start({"config_file": str(scenario)})
    first = dict(zip(names, inst.get(*names)))
    n = round(seconds / step)
    per_period, per_sample = round(period / step), round(sample / step)
    after_warmup = round(warmup / step)
    rss, nonfinite = [], 0
    started = time.time()
    for k in tqdm(range(n), unit="step", disable=not progress):
        if k % per_period == 0:
            inst.set({"top_drive_speed": speeds[(k // per_period) % len(speeds)]})
        inst.step(k * step, step)
        nonfinite += sum(1 for x in inst.get(*names) if not math.isfinite(x))
        if k + 1 >= after_warmup and (k + 1 - after_warmup) % per_sample == 0:
            rss.append(((k + 1) * step, rss_kib(), heap_kib()))
            if report:
                report((k + 1) * step, rss[-1][1], rss[-1][2], nonfinite, time.time() - started)
    last = dict(zip(names, inst.get(*names)))
    steps_taken = inst.get("steps_taken")[0]
    inst.free()
    return dict(
        rss=rss,
        nonfinite=nonfinite,
        steps=n,
        wall=time.time() - started,
        first=first,
        last=last,
        steps_taken=steps_taken,
    )


def cycles(
    md, unzipdir, count, warmup=50, sample=100, steps=1, step=0.001, scenario=SHORT, progress=False
):
    """`count` cycles of instantiate -> initialize -> `steps` steps -> terminate -> free on one
    loaded library. Returns rss (list of (cycle, VmRSS kB, C heap kB) from the end of the
    warm-up on, every `sample` cycles), the outputs after each cycle's last step (the distinct
    rows seen, with their counts) and wall (s)."""
    inst = Instance(md, unzipdir, name="cycle")
    names = OUTPUTS
    rss, rows = [], {}
    started = time.time()
    for k in tqdm(range(count), unit="cycle", disable=not progress):
        if k:
            inst.reinstantiate()
        inst.start({"config_file": str(scenario)})
        for i in range(steps):
            inst.step(i * step, step)
        row = tuple(inst.get(*names))
        rows[row] = rows.get(row, 0) + 1
        inst.terminate()
        if k + 1 >= warmup and (k + 1 - warmup) % sample == 0:
            rss.append((k + 1, rss_kib(), heap_kib()))
    if not rss or rss[-1][0] != count:
        rss.append((count, rss_kib(), heap_kib()))
    inst.fmu.freeInstance()
    return dict(rss=rss, rows=rows, wall=time.time() - started)


def growth(samples, unit):
    """A line on the memory samples (x, VmRSS, heap) after the warm-up."""
    (x0, rss0, heap0), (x1, rss1, heap1) = samples[0], samples[-1]
    top = max(s[1] for s in samples)
    line = (
        f"from {x0:g} to {x1:g} {unit}: VmRSS {rss0} -> {rss1} kB (growth {rss1 - rss0} "
        f"kB, peak {top - rss0} kB above the first sample)"
    )
    if heap0 is not None:
        line += f"; C heap in use {heap0} -> {heap1} kB (growth {heap1 - heap0} kB)"
    return line


def write_samples(out, at, samples):
    """The memory samples as OUT/soak.csv: `at` is "t" (simulated s) or "cycle"."""
    out.mkdir(parents=True, exist_ok=True)
    names = [at, "vmrss", "heap"]
    units = {at: "s" if at == "t" else "1", "vmrss": "KiB", "heap": "KiB"}
    tables.write(out / "soak", dict(zip(names, zip(*samples))), units)


def main(args, model):
    md, unzipdir = model.md, model.unzipdir
    out = pathlib.Path(args.out)
    scenario = args.start.get("config_file", str(SHORT))
    if args.cycles:
        r = cycles(md, unzipdir, args.cycles, scenario=scenario, progress=True)
        for k, kib, heap in r["rss"]:
            print(f"after {k:6d} cycles: VmRSS {kib} kB, C heap in use {heap} kB")
        print(
            f"{args.cycles} cycles in {r['wall']:.1f} s wall "
            f"({1e3 * r['wall'] / args.cycles:.1f} ms each); {len(r['rows'])} distinct "
            "result(s)"
        )
        print(growth(r["rss"], "cycles"))
        write_samples(out, "cycle", r["rss"])
        return 0 if len(r["rows"]) == 1 else 1
    seconds = args.horizon

    def report(t, kib, heap, nonfinite, wall):
        if round(t / args.step) % round(max(60.0, args.period) / args.step) == 0 or t == 10.0:
            tqdm.write(
                f"t = {t:8.1f} s  VmRSS {kib} kB  C heap {heap} kB  non-finite outputs "
                f"{nonfinite}  wall {wall:7.1f} s"
            )

    print(
        f"long run: {seconds:g} s simulated at {args.step} s steps, {scenario}, top drive at "
        f"{' / '.join(f'{x * RPM:g}' for x in args.top_drive_speeds)} rpm for {args.period:g} s "
        "each"
    )
    r = long_run(
        md,
        unzipdir,
        seconds,
        step=args.step,
        period=args.period,
        scenario=scenario,
        speeds=args.top_drive_speeds,
        report=report,
        progress=True,
    )
    print(
        f"{r['steps']} communication steps ({r['steps_taken']:.0f} internal steps) in "
        f"{r['wall']:.1f} s wall ({r['wall'] / seconds:.3f} wall s per simulated s)"
    )
    print(growth(r["rss"], "s"))
    write_samples(out, "t", r["rss"])
    print(f"non-finite outputs: {r['nonfinite']}")
    print(
        f"hole depth {r['first']['hole_depth']:.4f} m -> {r['last']['hole_depth']:.4f} m; "
        f"bit depth {r['first']['bit_depth']:.4f} m -> {r['last']['bit_depth']:.4f} m"
    )
    return 0 if r["nonfinite"] == 0 else 1
